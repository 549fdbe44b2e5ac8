"""robsim.cad.topology and ``robsim cad info / pick``: checked against OpenCascade's own topology."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import robsim.cad
from _paths import DATA
from robsim import cli
from robsim.cad import topology
from robsim.cad.mesh import from_arrays

NIST = DATA / "nist"  # see tests/data/nist/SOURCES.txt
PARTS = sorted(p.name for p in NIST.glob("*.stp"))


def _kernel_topology(path: Path) -> tuple[int, list, list[bool]]:
    """Straight from OCP (read in metres, as RobSim asks the translator to, so that its healing works at the
    same tolerances): face count, the edges with a 3D curve (no degenerated ones) in
    exploration order, and for each whether it bounds no face."""
    from OCP.BRep import BRep_Tool
    from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as IMap
    from OCP.IFSelect import IFSelect_RetDone
    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS

    reader = STEPControl_Reader()
    assert reader.ReadFile(str(path)) == IFSelect_RetDone
    reader.SetSystemLengthUnit(1000.0)
    reader.TransferRoots()
    shape = reader.OneShape()
    fmap, emap, on_faces = IMap(), IMap(), IMap()
    TopExp.MapShapes_s(shape, TopAbs_FACE, fmap)
    TopExp.MapShapes_s(shape, TopAbs_EDGE, emap)
    for i in range(1, fmap.Size() + 1):
        TopExp.MapShapes_s(fmap.FindKey(i), TopAbs_EDGE, on_faces)  # every edge that bounds a face
    edges, free = [], []
    for i in range(1, emap.Size() + 1):
        e = TopoDS.Edge(emap.FindKey(i))
        if BRep_Tool.Degenerated_s(e) or BRep_Tool.Curve_s(e, 0.0, 1.0) is None:
            continue
        edges.append(e)
        free.append(not on_faces.Contains(e))
    return fmap.Size(), edges, free


def _length_m(edge) -> float:
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.GCPnts import GCPnts_AbscissaPoint

    return GCPnts_AbscissaPoint.Length_s(BRepAdaptor_Curve(edge), 1e-10)


def _distance_m(edge, p_mm: list[float]) -> float:
    """Distance in metres from a point given in mm to a kernel edge's curve over the edge's range.

    Not BRepExtrema: at the ends of the range it measures to the edge's vertex, which may sit off the curve by
    the vertex tolerance (2.8e-7 m on CTC-05)."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
    from OCP.gp import gp_Pnt

    p = gp_Pnt(*(1e-3 * x for x in p_mm))
    ad = BRepAdaptor_Curve(edge)
    lo, hi = ad.FirstParameter(), ad.LastParameter()
    best = min(p.Distance(ad.Value(lo)), p.Distance(ad.Value(hi)))
    proj = GeomAPI_ProjectPointOnCurve(p, BRep_Tool.Curve_s(edge, lo, hi))
    for k in range(1, proj.NbPoints() + 1):
        if lo - 1e-12 <= proj.Parameter(k) <= hi + 1e-12:
            best = min(best, proj.Distance(k))
    return best


@pytest.mark.parametrize("name", PARTS)
def test_cad_info_json_matches_the_kernels_topology(name: str) -> None:
    """Face and edge counts, free wires, and every edge's ends on the kernel's own edge to 1e-7 m."""
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert cli.main(["cad", "info", str(NIST / name), "--json"]) == 0
    data = json.loads(buf.getvalue())
    n_faces, edges, free = _kernel_topology(NIST / name)
    assert len(data["faces"]) == n_faces
    assert len(data["edges"]) == len(edges)
    assert sum(e["free"] for e in data["edges"]) == sum(free)
    assert set(data["faces"][0]) >= {"id", "kind", "area_mm2", "centroid", "normal"}
    assert set(data["edges"][0]) >= {"id", "kind", "length_mm", "start", "end", "faces", "loops", "free"}
    for k, e in zip(edges, data["edges"], strict=True):  # same exploration order: edge i is the kernel's i-th edge
        assert max(_distance_m(k, e["start"]), _distance_m(k, e["end"])) <= 1e-7
        assert abs(e["length_mm"] - 1e3 * _length_m(k)) <= 1e-6 * max(1.0, e["length_mm"])
    assert [e["free"] for e in data["edges"]] == free
    for e in data["edges"]:
        assert e["free"] == (e["faces"] == []) and (e["loops"] == []) == e["free"]
        for fid, k in e["loops"]:
            assert e["id"] in data["faces"][fid]["loops"][k]
    for f in data["faces"]:
        assert abs(np.linalg.norm(f["normal"]) - 1) < 1e-6 and f["area_mm2"] > 0


@pytest.fixture(scope="module")
def ctc01():
    return robsim.cad.load(NIST / "nist_ctc_01_asme1_rd.stp")


def test_free_wires_are_flagged_left_out_of_the_box_and_unpickable(ctc01) -> None:
    d = topology.describe(ctc01)
    wires = [e for e in d["edges"] if e["free"]]
    assert len(wires) == 78  # the annotation lines of CTC-01
    lo, hi = ctc01.bbox
    assert np.allclose([lo, hi], [[-0.4, -0.225, -0.1], [0.4, 0.225, 0.05]], atol=1e-6)  # the plate, not its notes
    floating = 0
    for w in wires:
        line = topology.edge_polyline(ctc01.edges[w["id"]])
        mid = line[len(line) // 2]
        on = topology.pick(ctc01, mid, free=True)["edge"]
        assert on["distance"] < 1e-9  # with free=True the wire itself (or a part edge it lies on) is found
        off = topology.pick(ctc01, mid)["edge"]
        assert ctc01.edges[off["id"]].faces  # never a wire by default
        if off["distance"] > 1e-3:  # a wire away from the part: only free=True picks it
            floating += 1
            assert ctc01.edges[on["id"]].faces == ()
    assert floating == 20  # of the 78 wires of CTC-01, 20 run more than 1 mm away from every edge of the part


def _on_plane_points(wp, face_id: int) -> np.ndarray:
    """Centroids of the face's own triangles: points on a planar face, inside its boundary."""
    V, T = wp.mesh()
    tri = V[T[wp.mesh_face_ids() == face_id]]
    return tri.mean(axis=1)


def test_pick_by_point_and_by_ray_names_the_face_and_its_nearest_edge(ctc01) -> None:
    d = topology.describe(ctc01)
    planes = [f for f in d["faces"] if f["kind"] == "plane" and f["area"] > 1e-3]
    assert len(planes) >= 5
    hits = 0
    for f in planes:
        n = f["normal"]
        c = _on_plane_points(ctc01, f["id"])[0]
        near = topology.pick(ctc01, c + 0.0005 * n)
        assert abs(near["face"]["distance"] - 0.0005) < 1e-9 and np.allclose(near["face"]["point"], c, atol=1e-9)
        ray = topology.pick(ctc01, c + 0.2 * n, -n)
        if ray["face"]["id"] == f["id"]:  # another face may stand in front of this one along its normal
            hits += 1
            assert abs(ray["face"]["distance"] - 0.2) < 1e-9 and np.allclose(ray["hit"], c, atol=1e-9)
            assert ray["edge"]["id"] == topology.pick(ctc01, c)["edge"]["id"]
    assert hits >= len(planes) // 2
    miss = topology.pick(ctc01, [0.0, 0.0, 1.0], [0.0, 0.0, 1.0])
    assert miss["face"] is None and miss["edge"] is None


def test_pick_on_a_mesh_part_uses_its_triangles() -> None:
    import trimesh

    box = trimesh.creation.box(extents=[0.2, 0.1, 0.05])
    wp = from_arrays(np.asarray(box.vertices), np.asarray(box.faces, dtype=np.int64), source="box.stl")
    assert len(wp.faces) == 6
    top = topology.pick(wp, [0.03, 0.01, 0.045])
    assert abs(top["face"]["distance"] - 0.02) < 1e-12 and np.allclose(top["face"]["point"], [0.03, 0.01, 0.025])
    assert np.allclose(topology.describe(wp)["faces"][top["face"]["id"]]["normal"], [0, 0, 1])
    assert abs(top["edge"]["distance"] - np.hypot(0.02, 0.04)) < 1e-9  # to the long top edge at y = 0.05
    ray = topology.pick(wp, [0.3, 0.0, 0.0], [-1.0, 0.0, 0.0])
    assert abs(ray["face"]["distance"] - 0.2) < 1e-12


def test_cad_pick_cli_prints_mm_and_refuses_bad_input(capsys) -> None:
    part = str(NIST / "as1-oc-214.stp")
    c = _on_plane_points(robsim.cad.load(part), 0)[0] * 1e3  # face 0: the plane x = 178 mm, normal +x
    assert cli.main(["cad", "pick", part, "--at", str(c[0] + 1), str(c[1]), str(c[2]), "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["face"]["id"] == 0 and abs(res["face"]["distance_mm"] - 1.0) < 1e-6
    assert cli.main(["cad", "pick", part, "--at", "178", "75", "nan"]) == 2
    assert "must be finite" in capsys.readouterr().err
    assert cli.main(["cad", "pick", part, "--at", "0", "0", "100", "--dir", "0", "0", "0"]) == 2
    assert cli.main(["cad", "info", str(NIST / "missing.stp")]) == 2
    assert "missing.stp" in capsys.readouterr().err
    assert cli.main(["cad", "pick", part, "--at", "-5", "75", "60"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("face ") and " mm from the point" in out


def test_a_drawing_picks_its_edges(tmp_path) -> None:
    import ezdxf

    doc = ezdxf.new(units=4)  # mm
    doc.modelspace().add_line((0, 0), (100, 0))
    doc.modelspace().add_circle((50, 40), 10)
    doc.saveas(tmp_path / "plate.dxf")
    wp = robsim.cad.load(tmp_path / "plate.dxf")
    res = topology.pick(wp, [0.05, 0.065, 0.0])
    assert res["face"] is None and res["edge"]["kind"] == "circle" and abs(res["edge"]["distance"] - 0.015) < 1e-9
    assert all(e["free"] for e in topology.describe(wp)["edges"])
