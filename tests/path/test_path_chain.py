"""Chaining: face loops become closed paths of the right length; gaps split; start and direction."""

from __future__ import annotations

import numpy as np
import pytest

from _paths import ROOT

NIST = ROOT / "tests" / "data" / "nist"  # copies of the NIST parts, see tests/data/nist/SOURCES.txt


@pytest.fixture(scope="module")
def wp():
    import robsim.cad

    return robsim.cad.load(NIST / "nist_ctc_01_asme1_rd.stp")


def test_every_outer_loop_is_one_closed_path_of_the_summed_length(wp):
    import robsim.path as rp

    n = 0
    for f in wp.faces:
        tps = rp.from_selection(wp, {"face_loop": {"face": f.id, "loop": "outer"}}, step=0.005)
        if any(wp.edges[i].seam for i in f.loops[0]):
            # a seamed face: without its seam the loop is two closed rims (cylinder) or one (cone)
            assert all(tp.closed for tp in tps) and len(tps) == (1 if f.kind == "cone" else 2)
            L = sum(wp.edges[i].length for i in set(f.loops[0]) if not wp.edges[i].seam)
            assert sum(tp.length for tp in tps) == pytest.approx(L, rel=1e-9)
            n += 1
            continue
        assert len(tps) == 1, (f, tps[0].meta["messages"])
        tp = tps[0]
        assert tp.closed
        L = sum(wp.edges[i].length for i in f.loops[0])
        assert abs(tp.length - L) <= 1e-9 * L
        assert np.allclose(tp.points[0], tp.points[-1], atol=1e-7)
        assert sorted(tp.meta["edges"]) == sorted(f.loops[0])
        assert np.all(np.diff(tp.s) >= 0) and np.diff(tp.s).max() <= 0.005 * (1 + 1e-9)
        # consecutive points never jump: the path is continuous
        assert np.linalg.norm(np.diff(tp.points, axis=0), axis=1).max() <= 0.005 + 1e-9
        # the tool axis points into this face: Z is minus its outward normal at every point
        if f.kind == "plane":
            assert np.allclose(tp.X_KP[:, :3, 2], -f.geom["n"], atol=1e-12)
        n += 1
    assert n == len(wp.faces)


def test_face_loop_runs_with_the_material_on_the_left(wp):
    import robsim.path as rp

    f = next(f for f in wp.faces if f.kind == "plane" and len(f.loops[0]) >= 4)
    tp = rp.from_selection(wp, {"face_loop": {"face": f.id}}, step=0.002)[0]
    P = tp.points[:-1]
    area_vec = 0.5 * np.cross(P, np.roll(P, -1, axis=0)).sum(axis=0)
    assert area_vec @ f.geom["n"] > 0
    # with Z into the face and X along travel, Y = Z x X points to the left of travel, i.e. inside
    # a counter-clockwise loop: towards the loop's centroid on average
    c = P.mean(axis=0)
    inward = np.einsum("ij,ij->i", tp.X_KP[:-1, :3, 1], c - P)
    assert (inward < 0).mean() > 0.5  # Y = Z x X with Z = -n points outward of a CCW loop
    rev = rp.from_selection(wp, {"face_loop": {"face": f.id}}, step=0.002, reverse=True)[0]
    assert rev.length == pytest.approx(tp.length, rel=1e-12)
    Pr = rev.points[:-1]
    assert 0.5 * np.cross(Pr, np.roll(Pr, -1, axis=0)).sum(axis=0) @ f.geom["n"] < 0


def test_order_and_direction_of_the_ids_do_not_matter(wp):
    import robsim.path as rp

    f = next(f for f in wp.faces if len(f.loops[0]) >= 5)
    ids = list(f.loops[0])
    a = rp.from_edges(wp, ids, step=0.003)
    b = rp.from_edges(wp, ids[::-1], step=0.003)
    rng = np.random.default_rng(1)
    c = rp.from_edges(wp, list(rng.permutation(ids)), step=0.003)
    assert np.array_equal(a.X_KP, b.X_KP) and np.array_equal(a.X_KP, c.X_KP)


def test_start_point_on_a_closed_loop_splits_an_edge(wp):
    import robsim.path as rp
    from robsim.path import curves

    f = next(f for f in wp.faces if f.kind == "plane" and len(f.loops[0]) >= 4)
    e = max((wp.edges[i] for i in f.loops[0]), key=lambda e: e.length)
    mid = curves.points(e, [0.5 * (e.u0 + e.u1)])[0]
    tp = rp.from_edges(wp, f.loops[0], step=0.002, start=mid + 1e-4 * f.geom["n"])
    assert np.linalg.norm(tp.points[0] - mid) < 1e-6
    assert np.linalg.norm(tp.points[-1] - mid) < 1e-6
    assert tp.closed
    assert tp.length == pytest.approx(sum(wp.edges[i].length for i in f.loops[0]), rel=1e-9)
    assert tp.edge_id[0] == e.id and tp.edge_id[-1] == e.id


def test_open_chain_start_and_reverse(wp):
    import robsim.path as rp

    f = next(f for f in wp.faces if len(f.loops[0]) >= 4)
    ids = list(f.loops[0][:3])
    tp = rp.from_edges(wp, ids, step=0.002)
    assert not tp.closed
    rev = rp.from_edges(wp, ids, step=0.002, reverse=True)
    assert np.allclose(rev.points[0], tp.points[-1]) and np.allclose(rev.points[-1], tp.points[0])
    assert rev.length == pytest.approx(tp.length, rel=1e-12)
    # start picks the end nearest to the point, whatever reverse says
    near_end = rp.from_edges(wp, ids, step=0.002, start=tp.points[-1] + 1e-3)
    assert np.allclose(near_end.points[0], tp.points[-1])


def test_corners_are_exact_and_flagged(wp):
    import robsim.path as rp

    f = next(f for f in wp.faces if f.kind == "plane" and all(wp.edges[i].kind == "line" for i in f.loops[0])
             and len(f.loops[0]) >= 4)
    tp = rp.from_edges(wp, f.loops[0], step=0.004)
    k = np.flatnonzero(tp.corner)
    # every vertex of a polygon is a corner with two points (one per orientation)
    assert len(k) == 2 * len(f.loops[0])
    corner_pts = {tuple(np.round(p, 9)) for p in tp.points[k]}
    vertices = {tuple(np.round(p, 9)) for i in f.loops[0] for p in (wp.edges[i].start, wp.edges[i].end)}
    assert corner_pts == vertices


def test_gaps_split_the_selection_and_say_so(wp):
    import robsim.path as rp
    from robsim.errors import InputError

    a, b = wp.faces[0].loops[0][0], wp.faces[0].loops[0][2]  # two edges of a loop that do not touch
    tps = rp.from_selection(wp, {"edges": [a, b]}, step=0.005)
    assert len(tps) == 2
    assert "2 separate paths" in tps[0].meta["messages"][-1]
    with pytest.raises(InputError, match="separate paths"):
        rp.from_edges(wp, [a, b])
    # with a tolerance larger than the gap they join
    gap = min(np.linalg.norm(p - q) for p in (wp.edges[a].start, wp.edges[a].end)
              for q in (wp.edges[b].start, wp.edges[b].end))
    assert len(rp.chain_edges(wp, [a, b], tol=gap * 1.01)) == 1


def test_three_edges_at_a_vertex_split_at_the_branch(wp):
    import robsim.path as rp

    # every vertex of a solid has at least three edges: take all edges at one vertex
    def at(v):
        return [e.id for e in wp.edges if min(np.linalg.norm(e.start - v), np.linalg.norm(e.end - v)) < 1e-7]

    ids = next(ids for e in wp.edges if e.faces and len(ids := at(e.start)) >= 3)
    chains = rp.chain_edges(wp, ids)
    assert len(chains) == len(ids)
    assert "branch point" in chains[0].messages[-1]
