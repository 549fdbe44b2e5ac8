"""Curve evaluation against the kernel on built edges: Bezier, rational and periodic B-splines,
kernel-only curves; curvature, tangents, arc length and its inverse."""

from __future__ import annotations

import numpy as np
import pytest


def _workpiece(curves_and_ranges):
    from OCP.BRep import BRep_Builder
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.TopoDS import TopoDS_Compound

    from robsim.cad.occ import from_shape

    comp = TopoDS_Compound()
    b = BRep_Builder()
    b.MakeCompound(comp)
    for c, rng in curves_and_ranges:
        b.Add(comp, (BRepBuilderAPI_MakeEdge(c, *rng) if rng else BRepBuilderAPI_MakeEdge(c)).Edge())
    return from_shape(comp, source="built")


@pytest.fixture(scope="module")
def wp():
    from OCP.collections import Array1_gp_Pnt
    from OCP.Geom import Geom_BezierCurve, Geom_Circle, Geom_Ellipse, Geom_Hyperbola, Geom_OffsetCurve
    from OCP.GeomConvert import GeomConvert
    from OCP.gp import gp_Ax2, gp_Circ, gp_Dir, gp_Elips, gp_Hypr, gp_Pnt

    a = Array1_gp_Pnt(1, 4)
    for i, p in enumerate([(0, 0, 0), (0.1, 0.2, 0), (0.3, 0.2, 0.1), (0.4, 0, 0)]):
        a.SetValue(i + 1, gp_Pnt(*p))
    ax = gp_Ax2(gp_Pnt(0.1, 0.2, 0.3), gp_Dir(0.0, 0.6, 0.8))
    circle = Geom_Circle(gp_Circ(ax, 0.03))
    nurbs_circle = GeomConvert.CurveToBSplineCurve_s(circle)  # rational, periodic
    return _workpiece([
        (Geom_BezierCurve(a), None),
        (nurbs_circle, None),
        (Geom_Ellipse(gp_Elips(ax, 0.05, 0.02)), (0.3, 2.5)),
        (Geom_Hyperbola(gp_Hypr(ax, 0.02, 0.01)), (-1.0, 1.2)),
        (Geom_OffsetCurve(circle, 0.01, gp_Dir(0.0, 0.6, 0.8)), (0.0, 2.0)),
        (circle, (1.0, 2.5)),
    ])


def _kernel(edge, u):
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.BRepLProp import BRepLProp_CLProps
    from OCP.gp import gp_Dir

    ad = BRepAdaptor_Curve(edge.handle)
    P, T, K = [], [], []
    for x in u:
        pr = BRepLProp_CLProps(ad, float(x), 2, 1e-12)
        p = pr.Value()
        d = gp_Dir()
        pr.Tangent(d)
        P.append((p.X(), p.Y(), p.Z()))
        T.append((d.X(), d.Y(), d.Z()))
        K.append(pr.Curvature())
    return np.array(P), np.array(T), np.array(K)


def test_kinds(wp):
    assert [e.kind for e in wp.edges] == ["bezier", "bspline", "ellipse", "other", "other", "arc"]
    assert wp.edges[1].geom["weights"] is not None  # rational
    assert wp.edges[1].closed and not wp.edges[0].closed


def test_points_tangents_curvature_match_the_kernel(wp):
    from robsim.path import curves

    for e in wp.edges:
        u = np.linspace(e.u0, e.u1, 37)
        P, T, K = _kernel(e, u)
        assert np.abs(curves.points(e, u) - P).max() < 1e-12, e
        assert np.abs(curves.tangents(e, u) - T).max() < 1e-9, e
        assert np.allclose(curves.curvature(e, u), K, rtol=1e-7, atol=1e-9), e
    # closed forms: the circle's curvature is 1/r, the rational B-spline circle's too
    assert np.allclose(curves.curvature(wp.edges[5], [1.3, 2.0]), 1 / 0.03)
    assert np.allclose(curves.curvature(wp.edges[1], np.linspace(wp.edges[1].u0, wp.edges[1].u1, 9)), 1 / 0.03)
    assert np.allclose(np.linalg.norm(curves.points(wp.edges[1], np.linspace(0, 1, 5)) - [0.1, 0.2, 0.3], axis=1), 0.03)


def test_arc_length_matches_the_kernel_and_inverts(wp):
    from robsim.path import curves

    for e in wp.edges:
        L = curves.length(e)
        assert L == pytest.approx(e.length, rel=1e-9), e
        s = np.linspace(0, L, 11)
        u = curves.param_at_length(e, s)
        assert np.allclose(curves.arc_length(e, u), s, atol=1e-12), e
        assert u[0] == pytest.approx(e.u0) and u[-1] == pytest.approx(e.u1)
    assert wp.edges[1].length == pytest.approx(2 * np.pi * 0.03, rel=1e-12)
    assert wp.edges[5].length == pytest.approx(1.5 * 0.03, rel=1e-15)


def test_fixed_sampling_is_even_in_arc_length(wp):
    import robsim.path as rp

    for e in wp.edges:
        tp = rp.from_edges(wp, [e.id], step=0.002)
        ds = np.diff(tp.s)
        assert np.ptp(ds) < 1e-9 and ds.max() <= 0.002 + 1e-12
        assert tp.s[-1] == pytest.approx(e.length, rel=1e-9)
        assert np.allclose(np.linalg.norm(np.diff(tp.points, axis=0), axis=1), ds, rtol=0.01)


def _spline_edge():
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.collections import Array1_gp_Pnt
    from OCP.GeomAPI import GeomAPI_PointsToBSpline
    from OCP.gp import gp_Pnt

    a = Array1_gp_Pnt(1, 5)
    for i, p in enumerate([(0.05, 0, 0), (0.06, 0, 0.01), (0.055, 0, 0.02), (0.07, 0, 0.03), (0.065, 0, 0.04)]):
        a.SetValue(i + 1, gp_Pnt(*p))
    return BRepBuilderAPI_MakeEdge(GeomAPI_PointsToBSpline(a).Curve()).Edge()


@pytest.mark.parametrize("how", ["revolution", "extrusion"])
def test_kernel_surfaces_give_kernel_normals(how):
    """Faces of revolution and extrusion go through the kernel along each edge's pcurve."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.BRepLProp import BRepLProp_SLProps
    from OCP.BRepPrimAPI import BRepPrimAPI_MakePrism, BRepPrimAPI_MakeRevol
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt, gp_Vec
    from OCP.ShapeAnalysis import ShapeAnalysis_Surface
    from OCP.TopAbs import TopAbs_REVERSED

    import robsim.path as rp
    from robsim.cad.occ import from_shape

    e = _spline_edge()
    if how == "revolution":
        shape = BRepPrimAPI_MakeRevol(e, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0).Shape()
    else:
        shape = BRepPrimAPI_MakePrism(e, gp_Vec(0.0, 0.03, 0.01)).Shape()
    wp = from_shape(shape, source=how)
    (face,) = wp.faces
    assert face.kind == how and face.geom["type"] == "kernel"
    S = BRepAdaptor_Surface(face.handle, False)
    sas = ShapeAnalysis_Surface(BRep_Tool.Surface_s(face.handle))
    sign = -1.0 if face.handle.Orientation() == TopAbs_REVERSED else 1.0
    for edge in wp.edges:
        tp = rp.from_edges(wp, [edge.id], step=edge.length / 15)
        for p, Z in zip(tp.points, tp.X_KP[:, :3, 2], strict=True):
            uv = sas.ValueOfUV(gp_Pnt(*p), 1e-10)
            pr = BRepLProp_SLProps(S, uv.X(), uv.Y(), 1, 1e-12)
            n = pr.Normal()
            assert np.arccos(np.clip(-sign * np.array([n.X(), n.Y(), n.Z()]) @ Z, -1, 1)) < 1e-6
