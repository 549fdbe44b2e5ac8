"""Selectors in Python and in the declarative form, with their messages and failures."""

from __future__ import annotations

import numpy as np
import pytest

from _paths import ROOT
from robsim.errors import InputError

NIST = ROOT / "tests" / "data" / "nist"  # copies of the NIST parts, see tests/data/nist/SOURCES.txt


@pytest.fixture(scope="module")
def wp():
    import robsim.cad

    return robsim.cad.load(NIST / "nist_ctc_01_asme1_rd.stp")


def test_edges_and_face(wp):
    from robsim.path import select

    s = select(wp, {"edges": [3, 1, 2]})
    assert list(s) == [3, 1, 2] and "3 edges" in s.message
    f = wp.faces[0]
    s = select(wp, {"face": 0})
    assert sorted(s) == sorted(f.edges) and s.message.startswith("face 0")


def test_face_loops(wp):
    from robsim.path import select

    f = wp.faces[0]
    assert len(f.loops) == 2
    assert list(select(wp, {"face_loop": {"face": 0, "loop": "outer"}})) == list(f.loops[0])
    assert list(select(wp, {"face_loop": {"face": 0, "loop": "inner"}})) == list(f.loops[1])
    assert list(select(wp, {"face_loop": {"face": 0, "loop": 1}})) == list(f.loops[1])
    one = next(g for g in wp.faces if len(g.loops) == 1)
    with pytest.raises(InputError, match="no inner loops"):
        select(wp, {"face_loop": {"face": one.id, "loop": "inner"}})
    with pytest.raises(InputError, match="loop 7"):
        select(wp, {"face_loop": {"face": 0, "loop": 7}})


def test_kind(wp):
    from robsim.path import select

    s = select(wp, {"kind": "ellipse"})
    assert len(s) == 10 and all(wp.edges[i].kind == "ellipse" for i in s)
    s2 = select(wp, {"kind": ["arc", "circle"]})
    assert set(s2) == {e.id for e in wp.edges if e.kind in ("arc", "circle")}
    with pytest.raises(InputError, match="'spline'"):
        select(wp, {"kind": "spline"})
    with pytest.raises(InputError, match="found no edges"):
        select(wp, {"kind": "bezier"})


def test_nearest_in_metres_and_millimetres(wp):
    from robsim.path import curves, select

    e = wp.edges[40]
    p = curves.points(e, [0.3 * e.u0 + 0.7 * e.u1])[0]
    s = select(wp, {"nearest": list(p + [0, 0, 1e-7])})
    assert list(s) == [40] or np.linalg.norm(wp.edges[s[0]].start - p) < 1e-6
    assert list(select(wp, {"nearest": list(p * 1e3), "units": "mm"})) == list(s)
    assert "mm" in s.message


def test_shared_is_the_seam_between_two_faces(wp):
    from robsim.path import select

    e = next(e for e in wp.edges if len(e.faces) == 2)
    s = select(wp, {"shared": list(e.faces)})
    assert e.id in s and all(set(wp.edges[i].faces) == set(e.faces) for i in s)
    a = wp.faces[0]
    far = next(f for f in wp.faces if f.id not in wp.face_adjacency[a.id] and f.id != a.id)
    with pytest.raises(InputError, match="found no edges"):
        select(wp, {"shared": [a.id, far.id]})


def test_plane(wp):
    from robsim.path import select

    f = wp.faces[0]
    n = f.geom["n"]
    p0 = wp.edges[f.loops[0][0]].start
    s = select(wp, {"plane": {"point": list(p0), "normal": list(n)}})
    assert set(f.edges) <= set(s)
    for i in s:
        e = wp.edges[i]
        assert abs((e.start - p0) @ n) < 1e-6 and abs((e.end - p0) @ n) < 1e-6
    s_mm = select(wp, {"plane": {"point": list(p0 * 1e3), "normal": list(n), "tol": 0.001}, "units": "mm"})
    assert list(s_mm) == list(s)


def test_union_and_bad_specs(wp):
    from robsim.path import select

    s = select(wp, [{"edges": [1]}, {"edges": [2, 1]}])
    assert list(s) == [1, 2]
    for bad, msg in [
        ({}, "exactly one"),
        ({"edges": [1], "face": 2}, "exactly one"),
        ({"edge": [1]}, "unknown selection key 'edge'"),
        ({"edges": [99999]}, "unknown edge id 99999"),
        ({"edges": []}, "found no edges"),
        ({"face": 1.5}, "unknown face id 1.5"),
        ({"nearest": [1, 2]}, "three"),
        ({"nearest": [0, 0, float("nan")]}, "finite"),
        ({"plane": {"point": [0, 0, 0]}}, "'normal'"),
        ({"plane": {"point": [0, 0, 0], "normal": [0, 0, 0]}}, "zero"),
        ({"face_loop": {"face": 0, "side": "outer"}}, "'side'"),
        ({"edges": [1], "units": "inch"}, "units"),
        ([], "empty"),
        ("face 3", "mapping"),
    ]:
        with pytest.raises(InputError, match=msg):
            select(wp, bad)


def test_from_selection_gives_one_path_per_piece(wp):
    import robsim.path as rp

    tps = rp.from_selection(wp, {"kind": "ellipse"}, step=0.002)
    assert len(tps) >= 1
    expected = sum(wp.edges[i].length for i in rp.select(wp, {"kind": "ellipse"}))
    assert sum(tp.length for tp in tps) == pytest.approx(expected, rel=1e-9)
    assert all(tp.meta["messages"][0].startswith("kind ellipse: 10 edges") for tp in tps)
    assert rp.from_selection(wp, [5, 6], step=0.01)[0].meta["edges"] in ([5], [6], [5, 6], [6, 5])


def _end_tangents(e):
    from robsim.path import curves

    t = curves.tangents(e, [e.u0, e.u1])
    return {"start": (e.start, t[0]), "end": (e.end, t[1])}


def test_chain_follows_tangent_edges_and_stops_at_corners(wp):
    """Edge 75 of CTC-01 continues without a corner through 13 edges; each joint is within 5 deg, each
    end of the chain meets its neighbours at a corner (or at none)."""
    from robsim.path.select import select

    sel = select(wp, {"chain": 75})
    assert len(sel) == 13 and sel[-1] == 75 and "chain from edge 75" in sel.message
    edges = [wp.edges[i] for i in sel]
    for a, b in zip(edges, edges[1:], strict=False):  # consecutive edges share an end, tangent there
        best = min(((np.linalg.norm(pa - pb), abs(float(ta @ tb)))
                    for pa, ta in _end_tangents(a).values() for pb, tb in _end_tangents(b).values()),
                   key=lambda x: x[0])
        assert best[0] < 1e-6 and best[1] > np.cos(np.radians(5))
    chain_ends = [p for e in edges for p, _ in _end_tangents(e).values()]
    for e in wp.edges:  # every other part edge touching the chain makes a corner with it
        if e.id in sel or e.seam or not e.faces:
            continue
        for p, t in _end_tangents(e).values():
            for q in chain_ends:
                if np.linalg.norm(p - q) < 1e-6:
                    near = [tt for ee in edges for pp, tt in _end_tangents(ee).values() if np.linalg.norm(pp - p) < 1e-6]
                    assert all(abs(float(t @ tt)) < np.cos(np.radians(5)) for tt in near)
    tight = select(wp, {"chain": {"edge": 75, "angle_deg": 0.0}})
    assert 75 in tight and len(tight) <= 13


def test_chain_is_the_same_from_any_of_its_edges_and_refuses_bad_specs(wp):
    from robsim.path.select import select

    assert set(select(wp, {"chain": 80})) == set(select(wp, {"chain": 75}))
    with pytest.raises(InputError, match="chain angle"):
        select(wp, {"chain": {"edge": 75, "angle_deg": 95}})
    with pytest.raises(InputError, match="selection 'chain' needs"):
        select(wp, {"chain": {"edges": 3}})
    with pytest.raises(InputError, match="unknown edge id"):
        select(wp, {"chain": 10**6})
