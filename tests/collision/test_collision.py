"""Collision checks with known answers (coal primitives and BVHs, the ACM, trajectories)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import trimesh

import robsim.robots as robots
from robsim.collision import (
    CollisionWorld,
    Obstacle,
    Tool,
    densify,
    distance_between,
    load_mesh,
    segment_distance,
)
from robsim.errors import InputError
from robsim.robots.geometry import Shape
from robsim.spatial import pose, rot_x, rot_z, transl


@pytest.fixture(scope="module")
def abb():
    return robots.load("abb_irb2400_10")


def box_mesh(extents, center=(0.0, 0.0, 0.0)):
    m = trimesh.creation.box(extents=extents)
    m.apply_translation(center)
    return np.asarray(m.vertices), np.asarray(m.faces)


# ----------------------------------------------------------------------------- two boxes


@pytest.mark.parametrize("gap", [0.1, 0.05, 0.0012345678, 2.0])
def test_two_boxes_distance_exact(gap):
    A = Shape("box", p0=(0.0, 0.0, 0.0), size=(1.0, 1.0, 1.0))
    B = Shape("box", p0=(0.0, 0.0, 0.0), size=(0.5, 0.5, 0.5))
    # B turned about z (its faces stay parallel), off-centre in y and z
    X_WB = pose(rot_z(np.pi / 2), [0.75 + gap, 0.1, -0.05])
    assert distance_between(A, np.eye(4), B, X_WB) == pytest.approx(gap, abs=1e-9)


def test_two_boxes_penetration_depth():
    A = Shape("box", p0=(0.0, 0.0, 0.0), size=(1.0, 1.0, 1.0))
    B = Shape("box", p0=(0.0, 0.0, 0.0), size=(0.5, 0.5, 0.5))
    d = distance_between(A, np.eye(4), B, transl([0.748, 0.1, -0.05]))
    assert d == pytest.approx(-0.002, abs=1e-9)


def test_open_mesh_distance_matches_the_box_where_faces_remain():
    V, F = box_mesh((1.0, 1.0, 1.0))
    normals = trimesh.Trimesh(V, F).face_normals
    open_F = F[np.abs(normals[:, 0] + 1.0) > 1e-9]  # the -x side removed: not watertight
    assert len(open_F) == 10 and not trimesh.Trimesh(V, open_F).is_watertight
    B = Shape("box", p0=(0.0, 0.0, 0.0), size=(0.5, 0.5, 0.5))
    assert distance_between((V, open_F), np.eye(4), B, transl([0.85, 0.1, -0.05])) == pytest.approx(0.1, abs=1e-9)
    # facing the hole the nearest triangles are the rim: from (-0.6, .., ..) to the edge at x = -0.5
    d = distance_between((V, open_F), np.eye(4), B, transl([-0.85, 0.1, -0.05]))
    assert d == pytest.approx(math.hypot(0.1, 0.15), abs=1e-9)


def test_segment_distance_against_brute_force():
    rng = np.random.default_rng(0)
    P = rng.normal(size=(150, 4, 3))
    P[:50, 1] = P[:50, 0]  # point against segment
    P[50:100, 1] = P[50:100, 0] + 2 * (P[50:100, 3] - P[50:100, 2])  # parallel segments
    d = segment_distance(P[:, 0], P[:, 1], P[:, 2], P[:, 3])
    s = np.linspace(0.0, 1.0, 201)
    A = P[:, 0, None] + s[:, None] * (P[:, 1] - P[:, 0])[:, None]
    B = P[:, 2, None] + s[:, None] * (P[:, 3] - P[:, 2])[:, None]
    brute = np.linalg.norm(A[:, :, None] - B[:, None], axis=-1).min(axis=(1, 2))
    assert np.all(d <= brute + 1e-12)
    assert np.all(brute - d < 2e-2)


# ----------------------------------------------------------------------------- robot and fixture


FOREARM_TOP = 1.455 + 0.0571  # ABB IRB 2400 at q = 0: link_4 capsule axis z = 1.455 m, radius ~57 mm


def forearm_world(robot, lift):
    """A box over the middle of the forearm, its underside ``lift`` above the capsule top."""
    w0 = CollisionWorld(robot)
    k = [i for i, p in enumerate(w0._pieces) if w0.body_names[w0._piece_body[i]] == "link_4" and p.rho < 0.06][0]
    Xb = w0._body_poses(np.zeros((1, 6)))[0, w0._piece_body[k]]
    a = Xb[:3, :3] @ w0._pieces[k].a + Xb[:3, 3]
    top = a[2] + w0._pieces[k].rho
    assert top == pytest.approx(FOREARM_TOP, abs=1e-3)
    box = Obstacle.box("clamp", (0.1, 0.2, 0.1), transl([0.5, 0.0, top + lift + 0.05]))
    return CollisionWorld(robot, fixtures=[box])


def test_forearm_penetrates_fixture_by_1mm(abb):
    w = forearm_world(abb, -0.001)
    res = w.check(np.zeros(6))
    assert bool(res.in_collision[0])
    hits = res.collisions(0)
    assert [(a, b) for a, b, _ in hits] == [("link_4", "clamp")]
    assert hits[0][2] == pytest.approx(0.001, abs=1e-6)
    assert not bool(w.is_free(np.zeros(6))[0])


def test_forearm_1mm_away_is_a_near_miss(abb):
    w = forearm_world(abb, +0.001)
    res = w.check(np.zeros(6))
    assert not bool(res.in_collision[0])
    assert bool(w.is_free(np.zeros(6))[0])
    near = res.near_misses(0)
    assert [(a, b) for a, b, _ in near] == [("link_4", "clamp")]
    assert near[0][2] == pytest.approx(0.001, abs=1e-6)
    assert w.clearance(np.zeros(6))[0] == pytest.approx(0.001, abs=1e-6)


def test_safety_margin_inflates_the_fixture(abb):
    w0 = forearm_world(abb, +0.001)
    box = w0.obstacles[0]
    w = CollisionWorld(abb, fixtures=[Obstacle("clamp", shapes=box.shapes, X_WO=box.X_WO, margin=0.002)])
    hits = w.check(np.zeros(6)).collisions(0)
    assert hits[0][:2] == ("link_4", "clamp") and hits[0][2] == pytest.approx(0.001, abs=1e-6)


def test_broad_phase_never_hides_a_near_pair(abb):
    """Clearances below the band equal the exact per-pair distance; above it they are lower bounds."""
    tool = Tool(shapes=[Shape("cylinder", p0=(0, 0, 0.075), axis=(0, 0, 1), radius=0.02, length=0.15)],
                X_FT=transl([0, 0, 0.15]))
    w = CollisionWorld(abb, tool=tool, workpiece=Obstacle("part", mesh=box_mesh((0.4, 0.4, 0.2), (1.0, 0.0, 0.1))),
                       fixtures=[Obstacle.box("post", (0.1, 0.1, 1.0), transl([0.0, 0.8, 0.5]))])
    q = abb.random_joints(120, seed=3)
    band = 0.05
    C = w.check(q, warn_distance=band).clearance
    E = np.array([[w.pair_distance(qi, p) for p in w.pairs] for qi in q])
    exact = C < band
    assert exact.sum() > 50 and (C < 0).sum() > 5
    assert np.max(np.abs(C[exact] - E[exact])) < 1e-9
    assert np.all(C[~exact] <= E[~exact] + 1e-9)
    assert np.all(exact[E < band])
    assert np.array_equal(w.is_free(q), ~np.any(E < 0, axis=1))


# ----------------------------------------------------------------------------- self-collision


def test_folded_arm_self_collision():
    ur = robots.load("ur_ur10")
    w = CollisionWorld(ur)
    folded = np.array([0.0, -np.pi / 2, 3.0, 0.0, np.pi / 2, 0.0])  # elbow closed onto the upper arm
    open_ = np.array([0.0, -np.pi / 2, 2.6, 0.0, np.pi / 2, 0.0])
    res = w.check(np.stack([folded, open_]))
    assert res.in_collision.tolist() == [True, False]
    pairs = {(a, b) for a, b, _ in res.collisions(0)}
    assert ("link_2", "link_4") in pairs  # upper arm against the wrist, not adjacent
    assert all(a.startswith(("base", "link")) and b.startswith("link") for a, b in pairs)
    # the adjacent pairs are never reported
    assert not pairs & {("link_2", "link_3"), ("link_3", "link_4")}


def test_acm_lists_adjacent_links_and_tool(abb):
    tool = Tool(shapes=[Shape("cylinder", p0=(0, 0, 0.05), axis=(0, 0, 1), radius=0.02, length=0.1)],
                X_FT=transl([0, 0, 0.1]))
    w = CollisionWorld(abb, tool=tool)
    for i in range(6):
        assert w.allowed[frozenset((w.body_names[i], w.body_names[i + 1]))] == "adjacent links"
    assert frozenset(("link_6", "tool")) in w.allowed
    assert ("link_1", "tool") in w.pairs and ("base", "tool") in w.pairs  # the tool against the robot


# ----------------------------------------------------------------------------- contact zone


def tool_down(robot):
    """A pose with the flange pointing down over the floor, a 150 mm pen tool, TCP at its tip."""
    tool = Tool(shapes=[Shape("cylinder", p0=(0, 0, 0.075), axis=(0, 0, 1), radius=0.015, length=0.15)],
                X_FT=transl([0, 0, 0.15]))
    X_BT = pose(rot_x(np.pi), [0.9, 0.0, 0.4])
    q = robot.ik(X_BT @ np.linalg.inv(tool.X_FT), near=np.zeros(6))
    q = q[np.all(np.isfinite(q), axis=1)][0]
    return tool, q, (robot.fk(q) @ tool.X_FT)[:3, 3]


def plate_world(robot, tool, tip, depth, zone=0.003):
    V, F = box_mesh((0.3, 0.3, 0.02), (tip[0], tip[1], tip[2] + depth - 0.01))  # top face depth above tip
    return CollisionWorld(robot, tool=tool, workpiece=Obstacle("plate", mesh=(V, F)), contact_zone=zone)


def test_tool_tip_in_contact_zone_is_allowed_in_process_moves(abb):
    tool, q, tip = tool_down(abb)
    w = plate_world(abb, tool, tip, 0.001)
    assert bool(w.is_free(q, process=True)[0])
    res = w.check(q, process=True)
    assert not bool(res.in_collision[0]) and res.near_misses(0) == []
    # the same contact outside a process move is a collision of about 1 mm
    res = w.check(q, process=False)
    assert res.collisions(0)[0][:2] == ("tool", "plate")
    assert res.collisions(0)[0][2] == pytest.approx(0.001, abs=1e-5)


def test_tool_deeper_than_contact_zone_collides(abb):
    tool, q, tip = tool_down(abb)
    w = plate_world(abb, tool, tip, 0.006)
    res = w.check(q, process=True)
    hits = res.collisions(0)
    assert hits[0][:2] == ("tool", "plate")
    assert hits[0][2] == pytest.approx(0.003, abs=1e-5)  # 6 mm deep, the first 3 mm allowed
    wide = plate_world(abb, tool, tip, 0.006, zone=0.008)  # a user-widened zone
    assert bool(wide.is_free(q, process=True)[0])


def test_ball_nose_capsule_tool(abb):
    """A capsule tip along the axis: its shank is the capsule rounded off at the contact zone."""
    tool0, q, tip = tool_down(abb)
    tool = Tool(shapes=[Shape("capsule", p0=(0, 0, 0.02), p1=(0, 0, 0.135), radius=0.015)], X_FT=tool0.X_FT)
    assert bool(plate_world(abb, tool, tip, 0.001).is_free(q, process=True)[0])
    hits = plate_world(abb, tool, tip, 0.006).check(q, process=True).collisions(0)
    assert hits[0][:2] == ("tool", "plate") and hits[0][2] == pytest.approx(0.003, abs=1e-6)
    hits = plate_world(abb, tool, tip, 0.001).check(q, process=False).collisions(0)
    assert hits[0][:2] == ("tool", "plate") and hits[0][2] == pytest.approx(0.001, abs=1e-6)


def test_clipped_mesh_tool(abb):
    """A mesh tool is cut at the contact zone the same way as primitives."""
    m = trimesh.creation.cylinder(radius=0.015, height=0.15, sections=32)
    m.apply_translation((0, 0, 0.075))
    tool0, q, tip = tool_down(abb)
    tool = Tool(mesh=(np.asarray(m.vertices), np.asarray(m.faces)), X_FT=tool0.X_FT)
    assert bool(plate_world(abb, tool, tip, 0.001).is_free(q, process=True)[0])
    assert not bool(plate_world(abb, tool, tip, 0.006).is_free(q, process=True)[0])
    # mesh against mesh: an intersection is a collision for check() too (depth unknown, reported ~0)
    w = plate_world(abb, tool, tip, 0.001)
    res = w.check(q, process=False)
    assert bool(res.in_collision[0]) and not bool(w.is_free(q, process=False)[0])
    assert res.collisions(0)[0][:2] == ("tool", "plate")


# ----------------------------------------------------------------------------- trajectories


def test_densify_respects_both_resolutions(abb):
    q = np.array([[0.0, 0.0, 0.0, 0.0, 0.3, 0.0], [1.0, 0.4, -0.2, 0.5, 0.8, 2.0], [1.0, 0.41, -0.2, 0.5, 0.8, 2.0]])
    qd, seg, s = densify(abb, q, tcp_resolution=0.002, joint_resolution=math.radians(1))
    assert np.max(np.abs(np.diff(qd, axis=0))) <= math.radians(1) + 1e-12
    p = abb.fk(qd)[:, :3, 3]
    assert np.max(np.linalg.norm(np.diff(p, axis=0), axis=1)) <= 0.002 + 1e-12
    assert np.allclose(qd[0], q[0]) and np.allclose(qd[-1], q[-1])
    assert seg.tolist() == sorted(seg.tolist()) and np.all((s >= 0) & (s < 1))


def test_trajectory_through_a_fixture_reports_when_and_what(abb):
    box = Obstacle.box("pillar", (0.2, 0.2, 2.0), transl([0.0, 1.0, 1.0]))
    w = CollisionWorld(abb, fixtures=[box])
    t = np.array([0.0, 1.0, 2.0])
    q = np.zeros((3, 6))
    q[:, 0] = np.radians([0.0, 90.0, 180.0])  # J1 sweeps the arm through the pillar at y = 1 m
    tc = w.check_trajectory(t, q, instruction=[10, 11, 12])
    assert not tc.ok
    fc = tc.first_collision
    assert fc is not None and fc.pair[1] == "pillar" and fc.instruction == 10 and fc.sample == 0
    # the wrist (reach ~0.94 m) meets the pillar's near face (0.9 m from J1) before J1 reaches 90 degrees
    assert 0.5 < fc.t_start < 1.0
    assert tc.min_clearance_m < 0
    assert tc.colliding_samples.tolist() == [True, True, False]
    assert set(tc.colliding_objects) == {0, 1} and "pillar" in tc.colliding_objects[0]
    d = json.loads(json.dumps(tc.to_dict()))
    assert d["ok"] is False and d["first_collision"]["pair"][1] == "pillar"
    free = w.check_trajectory(t[:1].repeat(2) + [0, 1], np.zeros((2, 6)))
    assert free.ok and free.first_collision is None and free.min_clearance_m > 0


def test_trajectory_min_clearance_is_exact_beyond_the_warning(abb):
    w = forearm_world(abb, +0.030)  # 30 mm over the forearm: no near miss with a 10 mm threshold
    q = np.zeros((2, 6))
    q[1, 0] = 0.2
    tc = w.check_trajectory([0.0, 1.0], q)
    assert tc.ok and tc.near_misses == []
    assert tc.pair_clearance["link_4|clamp"] == pytest.approx(0.030, abs=1e-6)
    clamp = [v for k, v in tc.pair_clearance.items() if "clamp" in k]
    assert min(clamp) == pytest.approx(0.030, abs=1e-6)  # the forearm is the nearest to the clamp
    assert tc.min_clearance_m == pytest.approx(min(tc.pair_clearance.values()), abs=1e-12)


# ----------------------------------------------------------------------------- bad input


def test_missing_mesh_file_is_input_error(abb, tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        load_mesh(tmp_path / "nope.stl")
    with pytest.raises(InputError, match="nope.stl"):
        CollisionWorld(abb, workpiece=Obstacle("part", mesh=str(tmp_path / "nope.stl")))
    with pytest.raises(InputError, match="link_9"):
        CollisionWorld(abb, link_meshes={"link_9": box_mesh((1, 1, 1))})


def test_mesh_file_round_trip(abb, tmp_path):
    V, F = box_mesh((0.1, 0.2, 0.1))
    path = tmp_path / "clamp.stl"
    trimesh.Trimesh(V, F).export(path)
    top = FOREARM_TOP
    w = CollisionWorld(abb, fixtures=[Obstacle("clamp", mesh=str(path), X_WO=transl([0.5, 0.0, top + 0.002 + 0.05]))])
    near = w.check(np.zeros(6)).near_misses(0)
    assert near[0][:2] == ("link_4", "clamp") and near[0][2] == pytest.approx(0.002, abs=2e-4)


def test_bad_margin_and_shapes(abb):
    with pytest.raises(InputError, match="margin"):
        CollisionWorld(abb, fixtures=[Obstacle.box("b", (1, 1, 1), margin=-0.1)])
    with pytest.raises(InputError, match="size"):
        Obstacle.box("b", (1, 0, 1))
    with pytest.raises(InputError, match="joint values"):
        CollisionWorld(abb).check(np.zeros(5))


def test_closed_form_capsule_mesh_distance_matches_coal():
    """The numba segment-triangle distances equal coal's capsule-BVH distances where positive."""
    import coal

    from robsim.collision.kernels import _MeshGrid
    from robsim.collision.pieces import _bvh, _frame_z

    u = np.linspace(-0.2, 0.2, 41)
    X, Y = np.meshgrid(u, u, indexing="ij")
    V = np.stack([X, Y, 0.02 * np.sin(12 * X) * np.cos(9 * Y)], -1).reshape(-1, 3)
    i = np.arange(40)
    a = (i[:, None] * 41 + i[None, :]).reshape(-1)
    F = np.concatenate([np.stack([a, a + 41, a + 1], 1), np.stack([a + 1, a + 41, a + 42], 1)])
    grid = _MeshGrid(V, F)
    sheet = coal.CollisionObject(_bvh(V, F), coal.Transform3s())
    rng = np.random.default_rng(5)
    K = 200
    A = np.column_stack([rng.uniform(-0.15, 0.15, (K, 2)), rng.uniform(0.03, 0.12, K)])
    d = rng.normal(size=(K, 3))
    B = A + 0.06 * d / np.linalg.norm(d, axis=1, keepdims=True)
    r = np.full(K, 0.01)
    got = grid.clearance(A, B, r, np.full(K, 1e9), np.zeros(K, dtype=bool))
    want = []
    for k in range(K):
        Xc = _frame_z(0.5 * (A[k] + B[k]), B[k] - A[k])
        cap = coal.CollisionObject(coal.Capsule(0.01, float(np.linalg.norm(B[k] - A[k]))),
                                   coal.Transform3s(Xc[:3, :3], Xc[:3, 3]))
        want.append(coal.distance(cap, sheet, coal.DistanceRequest(), coal.DistanceResult()))
    want = np.array(want)
    pos = want > 1e-4
    assert pos.sum() > 100
    assert np.max(np.abs(got[pos] - want[pos])) < 1e-7
    assert np.all(got[~pos] < 1e-4)
    # below the reach the answer is exact, above it the reach (a lower bound)
    capped = grid.clearance(A, B, r, np.full(K, 0.02), np.zeros(K, dtype=bool))
    assert np.allclose(capped, np.minimum(got, 0.02), atol=1e-12)


def test_trajectory_near_miss_event(abb):
    w = forearm_world(abb, +0.005)
    q = np.zeros((3, 6))
    q[:, 0] = [-0.4, 0.0, 0.4]  # J1 swings the forearm under the clamp and out again
    tc = w.check_trajectory([0.0, 1.0, 2.0], q, instruction=[4, 4, 5])
    assert tc.ok and len(tc.near_misses) == 1
    e = tc.near_misses[0]
    assert e.pair == ("link_4", "clamp") and e.value_m == pytest.approx(0.005, abs=1e-6)
    assert 0.3 < e.t_start < 1.0 < e.t_end < 1.7 and e.t_start <= e.t <= e.t_end and e.instruction == 4
    d = tc.to_dict()
    assert d["near_misses"][0]["distance_m"] == pytest.approx(0.005, abs=1e-6)
    assert d["min_clearance_m"] == pytest.approx(0.005, abs=1e-6)


def test_link_mesh_replaces_generated_solid(abb):
    """A link mesh (as from a URDF) is used through its convex hull."""
    w0 = forearm_world(abb, -0.001)
    clamp = w0.obstacles[0]
    # the forearm as a 60 x 120 x 120 mm bar along the link_4 frame's z axis (J4 axis), 0.1..0.8 m
    V, F = box_mesh((0.12, 0.12, 0.7), (0.0, 0.0, 0.45))
    w = CollisionWorld(abb, link_meshes={"link_4": (V, F)}, fixtures=[clamp])
    hits = w.check(np.zeros(6)).collisions(0)
    assert hits[0][:2] == ("link_4", "clamp")
    # the bar's top lies 0.06 m above the axis, the clamp 0.0571 - 0.001 m above it
    assert hits[0][2] == pytest.approx(0.06 - 0.0561, abs=2e-4)


def test_tool_checked_against_its_own_robot(abb):
    tool = Tool(shapes=[Shape("capsule", p0=(0, 0, 0.05), p1=(0, 0, 0.4), radius=0.03)], X_FT=transl([0, 0, 0.43]))
    w = CollisionWorld(abb, tool=tool)
    assert frozenset(("link_5", "tool")) not in w.allowed
    q = abb.random_joints(1500, seed=0)
    res = w.check(q)
    hits = [(i, a) for i in np.flatnonzero(res.in_collision) for a, b, _ in res.collisions(i) if b == "tool"]
    arm_hits = [(i, a) for i, a in hits if a in ("base", "link_1", "link_2", "link_3")]
    assert len(arm_hits) > 5  # the tool swung back into the arm
    for i, a in arm_hits[:5]:
        assert w.pair_distance(q[i], (a, "tool")) < 0


def test_open_sheet_fixture_near_miss_and_collision(abb):
    """Two triangles (no volume at all) work as a fixture: distance and penetration of the forearm."""
    V = np.array([[0.4, -0.1, 0.0], [0.6, -0.1, 0.0], [0.6, 0.1, 0.0], [0.4, 0.1, 0.0]])
    F = np.array([[0, 1, 2], [0, 2, 3]])
    for lift, kind in ((0.003, "near"), (-0.002, "hit")):
        w = CollisionWorld(abb, fixtures=[Obstacle("sheet", mesh=(V, F), X_WO=transl([0, 0, FOREARM_TOP + lift]))])
        res = w.check(np.zeros(6))
        top = w._pieces[[i for i, p in enumerate(w._pieces) if w.body_names[w._piece_body[i]] == "link_4"][1]]
        expect = lift + (FOREARM_TOP - 1.455 - top.rho)  # FOREARM_TOP is rounded to 0.1 mm
        if kind == "near":
            assert res.near_misses(0)[0][:2] == ("link_4", "sheet")
            assert res.near_misses(0)[0][2] == pytest.approx(expect, abs=1e-9)
        else:
            assert res.collisions(0)[0][:2] == ("link_4", "sheet")
            assert res.collisions(0)[0][2] == pytest.approx(-expect, abs=1e-9)


def test_pedestal_mounting_is_allowed_but_the_arm_is_checked(abb):
    # a 400 mm pedestal whose top is the base plane; the generated base column and the J1
    # housing reach into it at every J1 angle
    w = CollisionWorld(abb, X_WB=transl([0, 0, 0.4]), fixtures=[Obstacle.box("pedestal", (0.5, 0.5, 0.4), transl([0, 0, 0.2]))])
    assert w.allowed[frozenset(("base", "pedestal"))] == "the robot base stands on it"
    assert "every J1 angle" in w.allowed[frozenset(("link_1", "pedestal"))]
    assert ("link_3", "pedestal") in w.pairs
    assert bool(w.is_free(np.zeros(6))[0])
    # the arm folded down into the pedestal is still a collision
    q = np.radians([0.0, 105.0, 50.0, 0.0, 90.0, 0.0])
    hits = {a: d for a, b, d in w.check(q).collisions(0) if b == "pedestal"}
    assert hits["link_4"] == pytest.approx(0.066, abs=0.002)
