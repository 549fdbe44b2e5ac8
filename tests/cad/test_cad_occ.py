"""STEP/IGES/BREP through OpenCascade on the NIST parts: ids, units, adjacency, loops, mesh, parts."""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

from _paths import ROOT

NIST = ROOT / "tests" / "data" / "nist"  # copies of the NIST parts, see tests/data/nist/SOURCES.txt


@pytest.fixture(scope="module")
def ctc04():
    import robsim.cad

    return robsim.cad.load(NIST / "nist_ctc_04_asme1_rd.stp")


@pytest.fixture(scope="module")
def ctc01():
    import robsim.cad

    return robsim.cad.load(NIST / "nist_ctc_01_asme1_rd.stp")


def test_ctc04_counts_and_kinds(ctc04):
    # the file has 1272 edges, 66 of them degenerate (no 3D curve: cone apexes, sphere poles)
    assert len(ctc04.edges) == 1272 - 66
    assert len(ctc04.faces) == 518
    kinds = Counter(e.kind for e in ctc04.edges)
    assert kinds["line"] == 627 and kinds["bspline"] == 13
    assert kinds["arc"] + kinds["circle"] == 566
    faces = Counter(f.kind for f in ctc04.faces)
    assert faces == {"cylinder": 238, "cone": 116, "plane": 113, "torus": 29, "sphere": 22}
    assert all(e.id == i for i, e in enumerate(ctc04.edges))
    assert all(f.id == i for i, f in enumerate(ctc04.faces))


def test_ids_are_stable_across_loads(ctc01):
    import robsim.cad

    again = robsim.cad.load(NIST / "nist_ctc_01_asme1_rd.stp")
    assert [(e.id, e.kind, e.faces) for e in again.edges] == [(e.id, e.kind, e.faces) for e in ctc01.edges]
    assert np.array_equal([e.length for e in again.edges], [e.length for e in ctc01.edges])
    assert np.array_equal(np.array([e.start for e in again.edges]), np.array([e.start for e in ctc01.edges]))
    assert [f.loops for f in again.faces] == [f.loops for f in ctc01.faces]


def test_units_are_metres(ctc01):
    assert ctc01.units == "mm"
    # the 800 x 450 x 150 mm plate; the annotation wires around it (to x = -0.59 m) are not in the box
    assert np.allclose(ctc01.bbox, [[-0.4, -0.225, -0.1], [0.4, 0.225, 0.05]], atol=1e-6)
    # the file's lines lie on a millimetre grid: a length of 25.566 mm becomes 0.025566 m
    assert max(e.length for e in ctc01.edges) < 1.2


def test_adjacency_is_symmetric_and_manifold(ctc04):
    for f in ctc04.faces:
        for eid in f.edges:
            assert f.id in ctc04.edges[eid].faces
    for e in ctc04.edges:
        for fid in e.faces:
            assert e.id in ctc04.faces[fid].edges
    # part 0 is a closed solid: every edge bounds two faces (part 1 is one open planar face)
    assert len(ctc04.parts) == 2 and ctc04.parts[1].faces == (517,)
    assert Counter(len(ctc04.edges[i].faces) for i in ctc04.parts[0].edges) == {2: len(ctc04.parts[0].edges)}
    assert [len(ctc04.edges[i].faces) for i in ctc04.parts[1].edges] == [1, 1]
    adj = ctc04.face_adjacency
    assert all(a in adj[b] for a, nb in adj.items() for b in nb)


def test_plane_loops_run_counter_clockwise_about_the_outward_normal(ctc01):
    from robsim.path import curves

    checked = 0
    for f in ctc01.faces:
        if f.kind != "plane":
            continue
        for k, (loop, rev) in enumerate(zip(f.loops, f.loop_reversed, strict=True)):
            pts = []
            for eid, r in zip(loop, rev, strict=True):
                e = ctc01.edges[eid]
                u = np.linspace(e.u0, e.u1, 33)
                pts.append(curves.points(e, u[::-1] if r else u)[:-1])
            P = np.concatenate(pts)
            area_vec = 0.5 * np.cross(P, np.roll(P, -1, axis=0)).sum(axis=0)  # Newell
            s = area_vec @ f.geom["n"]
            assert (s > 0) if k == 0 else (s < 0), (f, k, s)
            checked += 1
    assert checked > 80


def test_face_areas_and_mesh_volume(ctc04):
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    V, T = ctc04.mesh(deflection=2e-4)
    assert V.shape[1] == 3 and T.shape[1] == 3 and T.min() >= 0 and T.max() < len(V)
    assert ctc04.mesh(deflection=2e-4)[0] is V  # cached
    lo, hi = ctc04.bbox
    assert (V >= lo - 1e-6).all() and (V <= hi + 1e-6).all()
    a, b, c = V[T[:, 0]], V[T[:, 1]], V[T[:, 2]]
    tri_area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum()
    assert tri_area == pytest.approx(sum(f.area for f in ctc04.faces), rel=0.01)
    vol_mesh = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0  # positive: outward triangles
    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(ctc04.shape, props)
    assert vol_mesh == pytest.approx(props.Mass(), rel=0.01)
    fid = ctc04.mesh_face_ids(2e-4)
    assert len(fid) == len(T) and set(np.unique(fid)) <= set(range(len(ctc04.faces)))


def test_assembly_keeps_parts_and_placements():
    import robsim.cad

    wp = robsim.cad.load(NIST / "as1-oc-214.stp")
    assert len(wp.parts) == 4
    assert sorted(i for p in wp.parts for i in p.edges) == list(range(len(wp.edges)))
    assert all(wp.edges[i].part == p.id for p in wp.parts for i in p.edges)
    placed = {p.name: tuple(np.round(p.X_OA[:3, 3], 6)) for p in wp.parts}
    assert placed == {
        "rod-assembly_1": (-0.01, 0.075, 0.06),
        "l-bracket-assembly_1": (0.005, 0.125, 0.02),
        "plate_1": (0.0, 0.0, 0.0),
        "l-bracket-assembly_2": (0.175, 0.025, 0.02),
    }
    # the two brackets are the same part placed twice: equal edge lengths, moved geometry
    b1, b2 = (next(p for p in wp.parts if p.name == n) for n in ("l-bracket-assembly_1", "l-bracket-assembly_2"))
    assert np.allclose([wp.edges[i].length for i in b1.edges], [wp.edges[i].length for i in b2.edges])


def _write_iges_and_brep(wp, tmp_path):
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.BRepTools import BRepTools
    from OCP.gp import gp_Pnt, gp_Trsf
    from OCP.IGESControl import IGESControl_Writer

    trsf = gp_Trsf()
    trsf.SetScale(gp_Pnt(0, 0, 0), 1000.0)
    mm = BRepBuilderAPI_Transform(wp.shape, trsf, True).Shape()
    brep = tmp_path / "part.brep"
    assert BRepTools.Write_s(mm, str(brep))
    iges = tmp_path / "part.igs"
    w = IGESControl_Writer("MM", 1)
    w.AddShape(mm)
    w.ComputeModel()
    assert w.Write(str(iges))
    return brep, iges


def test_brep_and_iges_round_trip(tmp_path):
    import robsim.cad

    wp = robsim.cad.load(NIST / "nist_ftc_11_asme1_rb.stp")
    brep, iges = _write_iges_and_brep(wp, tmp_path)
    b = robsim.cad.load(brep)  # BREP stores no unit: mm by default
    assert [e.kind for e in b.edges] == [e.kind for e in wp.edges]
    assert np.allclose([e.length for e in b.edges], [e.length for e in wp.edges], rtol=1e-9)
    assert np.allclose(b.bbox, wp.bbox, atol=1e-9)
    g = robsim.cad.load(iges)
    assert g.units == "mm"
    assert len(g.faces) == len(wp.faces)
    assert sum(e.length for e in g.edges) == pytest.approx(sum(e.length for e in wp.edges), rel=1e-6)
    assert np.allclose(g.bbox, wp.bbox, atol=1e-6)
    m = robsim.cad.load(brep, units="m")
    assert m.edges[0].length == pytest.approx(1000 * wp.edges[0].length, rel=1e-9)
