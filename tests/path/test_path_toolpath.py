"""ToolPath: export, process angles, frame options, adaptive angle criterion, bad numbers."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from _paths import ROOT
from robsim.errors import InputError

NIST = ROOT / "tests" / "data" / "nist"  # copies of the NIST parts, see tests/data/nist/SOURCES.txt


@pytest.fixture(scope="module")
def wp():
    import robsim.cad

    return robsim.cad.load(NIST / "nist_ctc_01_asme1_rd.stp")


@pytest.fixture(scope="module")
def loop_path(wp):
    import robsim.path as rp

    return rp.from_selection(wp, {"face_loop": {"face": 0}}, step=0.004)[0]


def test_csv_and_json_in_mm_and_deg(tmp_path, loop_path):
    from robsim.spatial import matrix_from_euler, matrix_from_quat

    tp = loop_path
    out = tp.to_csv(tmp_path / "p.csv")
    lines = out.read_text().splitlines()
    assert lines[0].startswith("# RobSim ToolPath") and "mm" in lines[0] and "Rz(a) Ry(b) Rx(c)" in lines[0]
    rows = list(csv.DictReader(lines[1:]))
    assert len(rows) == len(tp)
    assert list(rows[0]) == ["s", "x", "y", "z", "a", "b", "c", "qw", "qx", "qy", "qz", "edge", "u", "corner"]
    xyz = np.array([[float(r[k]) for k in "xyz"] for r in rows])
    assert np.allclose(xyz, tp.points * 1e3, atol=1e-8)
    abc = np.radians([[float(r[k]) for k in "abc"] for r in rows])
    assert np.allclose(matrix_from_euler(abc, "ZYX"), tp.X_KP[:, :3, :3], atol=1e-8)
    q = np.array([[float(r[k]) for k in ("qw", "qx", "qy", "qz")] for r in rows])
    assert np.allclose(matrix_from_quat(q), tp.X_KP[:, :3, :3], atol=1e-8)
    assert [int(r["edge"]) for r in rows] == tp.edge_id.tolist()
    assert float(rows[-1]["s"]) == pytest.approx(tp.length * 1e3, abs=1e-8)

    doc = json.loads(tp.to_json(tmp_path / "p.json").read_text())
    assert doc["units"] == {"length": "mm", "angle": "deg"} and doc["closed"] is True
    assert np.allclose(doc["columns"]["x"], tp.points[:, 0] * 1e3, atol=1e-8)
    assert doc["columns"]["corner"] == tp.corner.astype(int).tolist()
    assert doc["meta"]["edges"] == tp.meta["edges"]
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temp files left
    with pytest.raises(InputError, match="does not exist"):
        tp.to_csv(tmp_path / "missing" / "p.csv")


def test_process_angles_and_offsets(loop_path):
    import robsim.path as rp

    tp = loop_path
    X0 = tp.X_KP
    t = rp.apply_process(tp, standoff=0.015)
    assert np.allclose(t.points, tp.points - 0.015 * X0[:, :3, 2])  # backed off against the tool Z
    t = rp.apply_process(tp, lateral=0.002)
    assert np.allclose(t.points, tp.points + 0.002 * X0[:, :3, 1])
    a = np.radians(30)
    t = rp.apply_process(tp, tilt=a)
    assert np.allclose(t.points, tp.points)
    assert np.allclose(np.einsum("ij,ij->i", t.X_KP[:, :3, 2], X0[:, :3, 2]), np.cos(a))
    assert np.allclose(t.X_KP[:, :3, 0], X0[:, :3, 0])  # about X: X stays
    t = rp.apply_process(tp, lead=a)  # about Y: Z leans towards the travel direction X
    assert np.allclose(np.einsum("ij,ij->i", t.X_KP[:, :3, 2], X0[:, :3, 0]), np.sin(a))
    t = rp.apply_process(tp, spin=a)
    assert np.allclose(t.X_KP[:, :3, 2], X0[:, :3, 2])
    t = rp.apply_process(tp, tilt=a, standoff=0.01)
    assert np.allclose(np.linalg.norm(t.points - tp.points, axis=1), 0.01)
    assert t.meta["process"]["standoff"] == 0.01 and "process" not in tp.meta
    with pytest.raises(InputError, match="tilt"):
        rp.apply_process(tp, tilt=float("inf"))


def test_bisector_and_paper_frames(wp):
    import robsim.path as rp

    e = next(e for e in wp.edges if e.kind == "line" and len(e.faces) == 2
             and all(wp.faces[f].kind == "plane" for f in e.faces)
             and abs(wp.faces[e.faces[0]].geom["n"] @ wp.faces[e.faces[1]].geom["n"]) < 1e-9)
    n1, n2 = (wp.faces[f].geom["n"] for f in e.faces)
    tp = rp.from_edges(wp, [e.id], step=0.01, frame="bisector")
    assert np.allclose(tp.X_KP[:, :3, 2], -(n1 + n2) / np.linalg.norm(n1 + n2))
    from robsim.path import curves, frames

    P, D = curves.evaluate(e, tp.u, 1)
    T = D / np.linalg.norm(D, axis=1, keepdims=True)
    assert np.allclose(frames.tool_frames(wp, e, tp.u, P, T, frame="bisector"), tp.X_KP)
    X2 = frames.tool_frames(wp, e, tp.u, P, T, face=e.faces[1])
    assert np.allclose(X2[:, :3, 2], -n2)
    with pytest.raises(InputError, match="not adjacent"):
        frames.tool_frames(wp, e, tp.u, P, T, face=next(f.id for f in wp.faces if f.id not in e.faces))
    # the paper's line frame: Z is the first face's normal itself (out of the material), X along d
    tp = rp.from_edges(wp, [e.id], step=0.01, frame="paper")
    assert np.allclose(tp.X_KP[:, :3, 2], n1) and np.allclose(tp.X_KP[:, :3, 0], e.geom["d"])
    assert np.allclose(np.linalg.det(tp.X_KP[:, :3, :3]), 1)
    arc = next(e for e in wp.edges if e.kind == "arc")
    tp = rp.from_edges(wp, [arc.id], step=0.001, frame="paper")
    radial = (tp.points - arc.geom["c"]) / arc.geom["r"]
    assert np.allclose(tp.X_KP[:, :3, 0], radial)
    assert np.allclose(tp.X_KP[:, :3, 2], np.cross(arc.geom["x"], arc.geom["y"]))
    # even spacing along the arc (RobSim's departure from eq. 2)
    d = np.linalg.norm(np.diff(tp.points, axis=0), axis=1)
    assert np.ptp(d) < 1e-12
    bs = next(e for e in wp.edges if e.kind == "bspline")
    tp = rp.from_edges(wp, [bs.id], step=0.001, frame="paper")
    assert np.allclose(np.linalg.det(tp.X_KP[:, :3, :3]), 1)


def test_adaptive_angle_criterion_on_a_curved_face(wp):
    import robsim.path as rp

    # a circle on a cylinder with its axis normal to the circle's plane would keep Z constant; take
    # an edge whose cylinder face's normal turns along it (a straight line does not turn either)
    for e in wp.edges:
        f = next((wp.faces[i] for i in e.faces if wp.faces[i].kind == "cylinder"), None)
        if f is None or e.kind not in ("arc", "circle"):
            continue
        tp = rp.from_edges(wp, [e.id], step=1.0, angle_tol=np.radians(5), face=f.id)
        Z = tp.X_KP[:, :3, 2]
        turn = np.arccos(np.clip(np.einsum("ij,ij->i", Z[:-1], Z[1:]), -1, 1))
        if turn.sum() > np.radians(20):
            assert turn.max() <= np.radians(5) + 1e-12
            # bisection: no more than twice the points an ideal even split would need
            assert len(tp) - 1 <= 2 * int(np.ceil(turn.sum() / np.radians(5)))
            return
    pytest.fail("no arc on a cylinder whose normal turns")


def test_bad_numbers_and_ids(wp):
    import robsim.path as rp

    for kw, msg in [
        ({"step": 0}, "step"),
        ({"step": float("nan")}, "step"),
        ({"tol": float("inf")}, "tol"),
        ({"tol": -1.0}, "tol"),
        ({"chord_tol": float("nan")}, "chord_tol"),
        ({"angle_tol": 0.0}, "angle_tol"),
        ({"frame": "vertical"}, "frame 'vertical'"),
        ({"face": 10_000}, "unknown face id 10000"),
        ({"start": [0, 0]}, "start point"),
    ]:
        with pytest.raises(InputError, match=msg):
            rp.from_edges(wp, [1], **kw)
    long_edge = max(wp.edges, key=lambda e: e.length)
    with pytest.raises(InputError, match="would put"):
        rp.from_edges(wp, [long_edge.id], step=1e-12)
    with pytest.raises(InputError, match="would put"):
        rp.sample_edges(wp, step=1e-12)
    with pytest.raises(InputError, match="below the 1e-9 m"):
        rp.from_edges(wp, [long_edge.id], chord_tol=1e-300)
    arc = max((e for e in wp.edges if e.kind == "arc"), key=lambda e: e.length)
    assert len(rp.from_edges(wp, [arc.id], step=1.0, chord_tol=1e-9)) == 4097  # r = 50 mm, 90 degrees
    from robsim.path import sample

    cap = sample.MAX_ADAPTIVE
    sample.MAX_ADAPTIVE = 1000  # the cap that keeps a typo from filling the memory
    try:
        with pytest.raises(InputError, match="need more than"):
            rp.from_edges(wp, [arc.id], step=1.0, chord_tol=1e-9)
    finally:
        sample.MAX_ADAPTIVE = cap
    with pytest.raises(InputError, match="unknown edge id 100000"):
        rp.from_edges(wp, [100000])
    with pytest.raises(InputError, match="empty"):
        rp.from_edges(wp, [])
    with pytest.raises(InputError, match="not an integer"):
        rp.from_edges(wp, ["one"])
