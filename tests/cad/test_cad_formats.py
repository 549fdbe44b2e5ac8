"""Mesh (trimesh) and DXF (ezdxf) readers: feature edges, regions, normals, units, geometry."""

from __future__ import annotations

import ezdxf
import numpy as np
import pytest
import trimesh


@pytest.fixture(scope="module")
def mesh_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("mesh")
    box = trimesh.creation.box((40.0, 20.0, 10.0))  # mm
    for ext in ("stl", "obj", "ply", "glb"):
        box.export(d / f"box.{ext}")
    trimesh.creation.cylinder(radius=10.0, height=20.0, sections=64).export(d / "cyl.stl")
    return d


@pytest.mark.parametrize("ext", ["stl", "obj", "ply", "glb"])
def test_box_mesh_has_twelve_straight_feature_edges(mesh_dir, ext):
    import robsim.cad

    wp = robsim.cad.load(mesh_dir / f"box.{ext}")
    assert len(wp.edges) == 12 and len(wp.faces) == 6
    assert sorted(round(e.length * 1e3, 9) for e in wp.edges) == [10.0] * 4 + [20.0] * 4 + [40.0] * 4
    assert all(e.kind == "line" and len(e.faces) == 2 for e in wp.edges)
    assert sorted(round(f.area * 1e6, 6) for f in wp.faces) == [200.0, 200.0, 400.0, 400.0, 800.0, 800.0]
    assert np.allclose(wp.bbox, [[-0.02, -0.01, -0.005], [0.02, 0.01, 0.005]])
    V, T = wp.mesh()
    assert len(T) == 12 and np.abs(V).max() == pytest.approx(0.02)


def test_box_face_loop_tool_axis_points_into_the_face(mesh_dir):
    import robsim.cad
    import robsim.path as rp

    wp = robsim.cad.load(mesh_dir / "box.stl")
    for f in wp.faces:
        tp = rp.from_selection(wp, {"face": f.id}, step=0.003)[0]
        assert tp.closed and tp.length == pytest.approx(sum(wp.edges[i].length for i in f.edges), rel=1e-12)
        Z = tp.X_KP[:, :3, 2]
        assert np.allclose(Z, Z[0], atol=1e-12)
        c = tp.points.mean(axis=0)
        assert Z[0] @ (0 - c) > 0  # the box centre is at the origin: into the material
        assert int(tp.corner.sum()) == 8  # four corners, two orientations each
        # the loop runs counter-clockwise about the face's outward normal (-Z)
        P = tp.points[:-1]
        assert 0.5 * np.cross(P, np.roll(P, -1, axis=0)).sum(axis=0) @ -Z[0] > 0
        assert len(f.loops) == 1 and len(f.loops[0]) == 4


def test_cylinder_mesh_rims_are_closed_polylines(mesh_dir):
    import robsim.cad
    import robsim.path as rp

    wp = robsim.cad.load(mesh_dir / "cyl.stl")
    assert len(wp.edges) == 2 and len(wp.faces) == 3
    for e in wp.edges:  # a 64-gon of radius 10 mm (STL stores float32: 1e-7 relative)
        assert e.closed and e.kind == "other"
        assert e.length == pytest.approx(2 * 64 * 0.010 * np.sin(np.pi / 64), rel=1e-6)
    side = max(wp.faces, key=lambda f: f.area)
    assert side.area == pytest.approx(64 * 0.020 * 2 * 0.010 * np.sin(np.pi / 64), rel=1e-6)
    tp = rp.from_edges(wp, [0], step=0.0005, face=side.id)
    # on the faceted side every point's Z is the inward normal of its facet: horizontal
    assert np.allclose(tp.X_KP[:, 2, 2], 0, atol=1e-12)
    cap = next(f for f in wp.faces if f.id != side.id and 0 in f.edges)
    tp = rp.from_edges(wp, [0], step=0.0005, face=cap.id)
    assert np.allclose(np.abs(tp.X_KP[:, 2, 2]), 1)
    # the side's two loops (the rims) run in opposite senses about the axis
    assert len(side.loops) == 2
    a, b = (rp.from_selection(wp, {"face_loop": {"face": side.id, "loop": k}}, step=0.001)[0] for k in (0, 1))
    turn = [np.cross(t.points[:-1], t.points[1:]).sum(axis=0)[2] for t in (a, b)]
    assert turn[0] * turn[1] < 0
    assert len(tp.corner) > 64 and np.all(np.abs(np.linalg.norm(tp.points[:, :2], axis=1) - 0.01) < 1e-3)


@pytest.fixture(scope="module")
def dxf_file(tmp_path_factory):
    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 4  # mm
    msp = doc.modelspace()
    msp.add_line((0, 0, 0), (100, 0, 0))
    msp.add_arc((100, 50), 50, -90, 90)
    msp.add_circle((0, 0), 10)
    msp.add_ellipse((0, 0, 0), (20, 0, 0), 0.5, 0, np.pi)
    msp.add_spline([(0, 0), (10, 20), (30, 20), (40, 0)])
    msp.add_lwpolyline([(0, 100), (50, 100, 0, 0, 0.5), (100, 100)], format="xyseb")
    msp.add_arc((0, 0), 5, 0, 90, dxfattribs={"extrusion": (0, 0, -1)})
    path = tmp_path_factory.mktemp("dxf") / "shapes.dxf"
    doc.saveas(path)
    return path


def test_dxf_entities_become_exact_edges(dxf_file):
    import ezdxf

    import robsim.cad
    from robsim.path import curves

    wp = robsim.cad.load(dxf_file)
    kinds = [e.kind for e in wp.edges]
    assert kinds == ["line", "arc", "circle", "ellipse", "bspline", "line", "arc", "arc"]
    L = [e.length * 1e3 for e in wp.edges]
    assert L[0] == pytest.approx(100.0) and L[1] == pytest.approx(50 * np.pi) and L[2] == pytest.approx(20 * np.pi)
    t = np.linspace(0, np.pi, 200001)
    ell = np.trapezoid(np.hypot(20 * np.sin(t), 10 * np.cos(t)), t)
    assert L[3] == pytest.approx(ell, rel=1e-9)
    assert all(not e.faces and np.allclose(e.normal, [0, 0, 1]) for e in wp.edges[:7])
    # against ezdxf's own evaluation of each entity (mm)
    doc = ezdxf.readfile(dxf_file)
    ents = list(doc.modelspace())
    sp = ents[4].construction_tool()
    u = np.linspace(wp.edges[4].u0, wp.edges[4].u1, 9)
    assert np.allclose(curves.points(wp.edges[4], u) * 1e3, [list(sp.point(x)) for x in u], atol=1e-9)
    flat = np.array([list(v) for v in sp.flattening(1e-6)])
    assert L[4] == pytest.approx(np.linalg.norm(np.diff(flat, axis=0), axis=1).sum(), rel=1e-6)
    arc = ents[6]
    assert np.allclose(wp.edges[7].start * 1e3, list(arc.start_point), atol=1e-9)
    assert np.allclose(wp.edges[7].end * 1e3, list(arc.end_point), atol=1e-9)
    assert np.allclose(wp.edges[7].normal, [0, 0, -1])


def test_dxf_paths_and_units(dxf_file, tmp_path):
    import ezdxf

    import robsim.cad
    import robsim.path as rp

    wp = robsim.cad.load(dxf_file)
    tp = rp.from_edges(wp, [0], step=0.01)
    assert np.allclose(tp.X_KP[:, :3, 2], [0, 0, -1]) and np.allclose(tp.X_KP[:, :3, 0], [1, 0, 0])
    tp = rp.from_edges(wp, [7], step=0.001)  # extrusion -Z: the tool points up, +Z
    assert np.allclose(tp.X_KP[:, :3, 2], [0, 0, 1])
    assert np.allclose(np.linalg.norm(tp.points, axis=1), 0.005)
    # the LW polyline's straight segment and its bulge arc chain into one open path
    tps = rp.from_selection(wp, {"edges": [5, 6]}, step=0.002)
    assert len(tps) == 1 and not tps[0].closed
    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 1  # inch
    doc.modelspace().add_line((0, 0), (1, 0))
    doc.saveas(tmp_path / "inch.dxf")
    assert robsim.cad.load(tmp_path / "inch.dxf").edges[0].length == pytest.approx(0.0254)
    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 0  # unitless: the units option decides
    doc.modelspace().add_line((0, 0), (1, 0))
    doc.saveas(tmp_path / "nounit.dxf")
    assert robsim.cad.load(tmp_path / "nounit.dxf").edges[0].length == pytest.approx(0.001)
    assert robsim.cad.load(tmp_path / "nounit.dxf", units="m").edges[0].length == pytest.approx(1.0)


def test_dxf_adaptive_sampling_meets_the_chord_tolerance(dxf_file):
    import ezdxf

    import robsim.cad
    import robsim.path as rp

    wp = robsim.cad.load(dxf_file)
    sp = list(ezdxf.readfile(dxf_file).modelspace())[4].construction_tool()
    tol = 1e-5
    for eid in (1, 3, 4):  # arc, ellipse, spline
        tp = rp.from_edges(wp, [eid], step=0.05, chord_tol=tol)
        e = wp.edges[eid]
        u = tp.u
        f = np.linspace(0, 1, 33)[1:-1]
        U = (u[:-1, None] + np.diff(u)[:, None] * f).ravel()
        if eid == 4:  # the spline checked against ezdxf's own evaluation
            Q = np.array([list(sp.point(x)) for x in U]) * 1e-3
        elif eid == 3:
            g = e.geom
            Q = g["c"] + g["a"] * np.outer(np.cos(U), g["x"]) + g["b"] * np.outer(np.sin(U), g["y"])
        else:
            g = e.geom
            Q = g["c"] + g["r"] * (np.outer(np.cos(U), g["x"]) + np.outer(np.sin(U), g["y"]))
        Q = Q.reshape(len(u) - 1, len(f), 3)
        A, B = tp.points[:-1], tp.points[1:]
        c = B - A
        t = np.clip(np.einsum("mkj,mj->mk", Q - A[:, None], c) / np.einsum("ij,ij->i", c, c)[:, None], 0, 1)
        d = np.linalg.norm(Q - A[:, None] - t[..., None] * c[:, None], axis=2)
        assert d.max() <= tol
        assert d.max() > 0.2 * tol  # and it is not wastefully dense


def test_open_mesh_boundary_is_one_closed_loop_and_ids_are_stable(tmp_path):
    import robsim.cad
    import robsim.path as rp

    # a 30 x 20 mm sheet of 6 x 4 squares, bent up by 45 degrees along x = 10 mm
    xs, ys = np.linspace(0, 30, 7), np.linspace(0, 20, 5)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    Z = np.where(X > 10, (X - 10), 0.0)
    X = np.where(X > 10, 10 + (X - 10), X)
    V = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    idx = np.arange(len(V)).reshape(7, 5)
    T = np.concatenate([np.column_stack([idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel()]),
                        np.column_stack([idx[:-1, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()])])
    trimesh.Trimesh(V, T).export(tmp_path / "sheet.ply")
    wp = robsim.cad.load(tmp_path / "sheet.ply")
    again = robsim.cad.load(tmp_path / "sheet.ply")
    assert [(e.faces, e.length) for e in wp.edges] == [(e.faces, e.length) for e in again.edges]
    assert len(wp.faces) == 2  # the flat part and the bent part, split at the 45 degree bend
    bend = [e for e in wp.edges if len(e.faces) == 2]
    assert len(bend) == 1 and bend[0].length == pytest.approx(0.020)
    boundary = [e.id for e in wp.edges if len(e.faces) == 1]
    tps = rp.from_selection(wp, {"edges": boundary}, step=0.002)
    assert len(tps) == 1 and tps[0].closed
    assert tps[0].length == pytest.approx(2 * 0.020 + 2 * (0.010 + 0.020 * np.sqrt(2)), rel=1e-9)
    # the bisector on the bend: the tool axis halfway between the two sheets' normals
    tp = rp.from_edges(wp, [bend[0].id], step=0.005, frame="bisector")
    n = -tp.X_KP[0, :3, 2]
    assert np.degrees(np.arccos(abs(n @ [0, 0, 1]))) == pytest.approx(22.5)


def test_dxf_3d_polyline(tmp_path):
    import robsim.cad
    import robsim.path as rp

    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 6  # metres
    doc.modelspace().add_polyline3d([(0, 0, 0), (1, 0, 0), (1, 1, 1), (0, 1, 1)], close=True)
    doc.saveas(tmp_path / "poly3d.dxf")
    wp = robsim.cad.load(tmp_path / "poly3d.dxf")
    assert [e.kind for e in wp.edges] == ["line"] * 4
    tp = rp.from_edges(wp, [0, 1, 2, 3], step=0.1)
    assert tp.closed and tp.length == pytest.approx(2 + 2 * np.sqrt(2))
