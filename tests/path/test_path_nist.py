"""Proof on the NIST parts: exact points, kernel normals, adaptive chord error, all edges sampled."""

from __future__ import annotations

import numpy as np
import pytest

from _paths import ROOT

NIST = ROOT / "tests" / "data" / "nist"  # copies of the NIST parts, see tests/data/nist/SOURCES.txt
PARTS = sorted(p.name for p in NIST.glob("*.stp"))



@pytest.fixture(scope="module", params=PARTS)
def wp(request):
    import robsim.cad

    return robsim.cad.load(NIST / request.param)


def _kernel_points(edge, u):
    from OCP.BRepAdaptor import BRepAdaptor_Curve

    ad = BRepAdaptor_Curve(edge.handle)
    out = np.empty((len(u), 3))
    for i, ui in enumerate(u):
        p = ad.Value(float(ui))
        out[i] = (p.X(), p.Y(), p.Z())
    return out


def _kernel_normal(face_handle, P):
    """Outward kernel normals at the projections of P onto the face's surface; NaN where singular."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.BRepLProp import BRepLProp_SLProps
    from OCP.gp import gp_Pnt
    from OCP.ShapeAnalysis import ShapeAnalysis_Surface
    from OCP.TopAbs import TopAbs_REVERSED

    S = BRepAdaptor_Surface(face_handle, False)
    sas = ShapeAnalysis_Surface(BRep_Tool.Surface_s(face_handle))
    sign = -1.0 if face_handle.Orientation() == TopAbs_REVERSED else 1.0
    out = np.full((len(P), 3), np.nan)
    for i, p in enumerate(P):
        uv = sas.ValueOfUV(gp_Pnt(*p), 1e-10)
        pr = BRepLProp_SLProps(S, uv.X(), uv.Y(), 1, 1e-12)
        if pr.IsNormalDefined() and min(pr.D1U().Magnitude(), pr.D1V().Magnitude()) > 1e-9:
            n = pr.Normal()
            out[i] = sign * np.array([n.X(), n.Y(), n.Z()])
    return out


def test_every_edge_samples_on_the_kernel_curve_with_kernel_normals(wp):
    from robsim.path import from_chain
    from robsim.path.chain import Chain, Segment

    worst_p, worst_a, checked = 0.0, 0.0, 0
    for e in wp.edges:
        assert e.length > 0
        for fid in e.faces or (None,):
            tp = from_chain(wp, Chain([Segment(e.id, e.u0, e.u1)], e.closed), step=max(e.length / 12, 1e-6), face=fid)
            assert len(tp) >= 2 and np.isfinite(tp.X_KP).all()
            R = tp.X_KP[:, :3, :3]
            assert np.allclose(R @ R.transpose(0, 2, 1), np.eye(3), atol=1e-12)
            assert np.allclose(np.linalg.det(R), 1.0)
            assert abs(tp.length - e.length) <= 1e-9 * e.length
            worst_p = max(worst_p, float(np.abs(_kernel_points(e, tp.u) - tp.points).max()))
            if fid is None:  # a wire edge: Z is -Z of the workpiece frame
                assert np.allclose(tp.X_KP[:, :3, 2], [0, 0, -1])
                continue
            n = _kernel_normal(wp.faces[fid].handle, tp.points)
            ok = np.isfinite(n).all(axis=1)
            cosang = np.einsum("ij,ij->i", -n[ok], tp.X_KP[ok, :3, 2])
            if ok.any():
                worst_a = max(worst_a, float(np.arccos(np.clip(cosang, -1, 1)).max()))
            checked += int(ok.sum())
    assert worst_p <= 1e-7
    assert worst_a <= 1e-6
    assert checked > 10 * len(wp.edges) * 0.5


def test_adaptive_chord_error_never_exceeds_the_tolerance(wp):
    from robsim.path import from_chain
    from robsim.path.chain import Chain, Segment

    tol = 2e-5
    for e in (e for e in wp.edges if e.kind != "line"):
        tp = from_chain(wp, Chain([Segment(e.id, e.u0, e.u1)], e.closed), step=0.05, chord_tol=tol)
        u = tp.u
        # dense kernel samples inside every interval, distance to that interval's chord
        f = np.linspace(0, 1, 26)[1:-1]
        U = u[:-1, None] + np.diff(u)[:, None] * f
        Q = _kernel_points(e, U.ravel()).reshape(len(u) - 1, len(f), 3)
        A, B = tp.points[:-1], tp.points[1:]
        c = B - A
        t = np.clip(np.einsum("mkj,mj->mk", Q - A[:, None], c) / np.einsum("ij,ij->i", c, c)[:, None], 0, 1)
        d = np.linalg.norm(Q - A[:, None] - t[..., None] * c[:, None], axis=2)
        assert d.max() <= tol, (e, d.max())
        assert np.diff(tp.s).max() <= 0.05 * (1 + 1e-9)


def test_batched_sampling_equals_edge_by_edge(wp):
    import robsim.path as rp
    from robsim.path import batch
    from robsim.path.chain import Chain, Segment

    tps = rp.sample_edges(wp, step=0.002)
    assert len(tps) == len(wp.edges)
    n_batched = sum(batch.batchable(wp, e) for e in wp.edges)
    assert n_batched > 0.5 * len(wp.edges) or "as1" in wp.source.name
    for e, tp in zip(wp.edges, tps, strict=True):
        ref = rp.from_chain(wp, Chain([Segment(e.id, e.u0, e.u1)], e.closed), step=0.002)
        assert len(tp) == len(ref)
        assert np.abs(tp.X_KP - ref.X_KP).max() < 1e-12
        assert np.abs(tp.s - ref.s).max() < 1e-12 and np.abs(tp.u - ref.u).max() < 1e-12
        assert tp.meta["face"] == ref.meta["face"] and np.array_equal(tp.edge_id, ref.edge_id)
