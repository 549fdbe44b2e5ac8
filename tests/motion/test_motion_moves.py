"""Moves: LIN, CIRC, approach/retract, blending, transitions and a whole timed job."""

from __future__ import annotations

import math

import numpy as np
import pytest

from _motion_cases import X_FT_STRAIGHT, X_FT_TORCH, circle, line_through_wrist_singularity
from _paths import ROOT
from robsim import robots, spatial
from robsim.errors import InputError
from robsim.motion import moves


@pytest.fixture(scope="module")
def irb2400():
    return robots.load("abb_irb2400_10")


def _R():
    return np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])


def test_lin_and_approach_retract():
    X0 = spatial.pose(_R(), [0.9, -0.2, 0.5])
    X1 = spatial.pose(_R() @ spatial.rot_z(0.5), [0.9, 0.3, 0.5])
    P = moves.lin(X0, X1, step=0.01)
    assert P.shape[0] == 51
    np.testing.assert_allclose(P[0], X0, atol=1e-15)
    np.testing.assert_allclose(P[-1], X1, atol=1e-12)
    assert np.abs(np.diff(moves.arc_length(P)) - 0.01).max() < 1e-12
    A = moves.approach(X0, 0.05, step=0.01)
    np.testing.assert_allclose(A[-1], X0, atol=1e-15)
    # tool Z points down, so 50 mm back along -Z is 50 mm up
    np.testing.assert_allclose(A[0][:3, 3], X0[:3, 3] + [0, 0, 0.05], atol=1e-12)
    Rt = moves.retract(X1, 0.05, step=0.01)
    np.testing.assert_allclose(Rt[-1][:3, 3], X1[:3, 3] + [0, 0, 0.05], atol=1e-12)


def test_circ_through_three_points():
    c, r = np.array([0.9, 0.0, 0.5]), 0.1
    pts = [c + r * np.array([math.cos(a), math.sin(a), 0.0]) for a in (0.0, 1.5, 3.0)]
    X = [spatial.pose(_R(), p) for p in pts]
    P = moves.circ(X[0], X[1], X[2], step=0.002)
    d = np.linalg.norm(P[:, :3, 3] - c, axis=1)
    assert np.abs(d - r).max() < 1e-12
    np.testing.assert_allclose(P[-1][:3, 3], pts[2], atol=1e-12)
    assert moves.arc_length(P)[-1] == pytest.approx(3.0 * r, rel=1e-3)
    with pytest.raises(InputError):
        moves.circ(X[0], spatial.pose(_R(), (pts[0] + pts[2]) / 2), X[2])


def test_blend_corners_stays_within_zone():
    a = np.array([0.8, -0.2, 0.5])
    b = np.array([0.8, 0.2, 0.5])
    c = np.array([1.1, 0.2, 0.5])
    P = np.concatenate([moves.lin(spatial.pose(_R(), a), spatial.pose(_R(), b), step=0.002),
                        moves.lin(spatial.pose(_R(), b), spatial.pose(_R(), c), step=0.002)[1:]])  # fmt: skip
    B = moves.blend_corners(P, 0.02)
    # the corner is cut: nothing is closer than ~zone*(1 - 1/sqrt(2))/... to b, the ends are kept
    dist_b = np.linalg.norm(B[:, :3, 3] - b, axis=1).min()
    assert 0.004 < dist_b < 0.02
    np.testing.assert_allclose(B[0], P[0]) and np.testing.assert_allclose(B[-1], P[-1])
    # points away from the corner are unchanged (distance to the polyline is zero there)
    far = np.linalg.norm(B[:, :3, 3] - b, axis=1) > 0.021
    on_line = np.minimum(np.abs(B[far, 0, 3] - 0.8), np.abs(B[far, 1, 3] - 0.2))
    assert on_line.max() < 1e-12
    assert moves.blend_corners(P, 0.0).shape == P.shape


def test_transition_picks_the_best_safe_point(irb2400):
    q0, q1 = np.zeros(6), np.radians([90, 0, 0, 0, 30, 0])
    safe = np.radians([[0, -60, 60, 0, 0, 0], [45, -20, 20, 0, 15, 0]])
    W = moves.transition(q0, q1, safe, irb2400.max_speed)
    np.testing.assert_allclose(W[1], safe[1])
    assert moves.transition(q0, q1, None, irb2400.max_speed).shape == (2, 6)
    Q = moves.blend_joints(W, math.radians(10))
    np.testing.assert_allclose(Q[0], q0) and np.testing.assert_allclose(Q[-1], q1)
    assert np.abs(Q - safe[1]).max(axis=1).min() > math.radians(2)  # the via point is cut, not hit


def test_plan_sequence_end_to_end(irb2400):
    paths = [
        moves.ProcessPath("line", line_through_wrist_singularity(irb2400, n=401), speed=0.05,
                          spins=np.radians(np.arange(-180, 180, 10.0))),
        moves.ProcessPath("circle", circle(n=315), speed=0.02, spins=np.radians(np.arange(-180, 180, 10.0))),
    ]  # fmt: skip
    # the two paths need different tools in reality; one tool here keeps the test short
    job = moves.plan_sequence(irb2400, paths, X_FT=X_FT_TORCH, safe_points=np.radians([[0, -20, 20, 0, 45, 0]]))
    assert job.ok, job.report()
    tr = job.trajectory
    assert tr is not None
    names = list(tr.segment_times())
    assert names == ["to line", "line approach", "line", "line retract", "to circle", "circle approach", "circle",
                     "circle retract", "home"]  # fmt: skip
    v_ratio, a_ratio = tr.limit_ratios(irb2400.max_speed, irb2400.max_accel)
    assert v_ratio <= 1.005 and a_ratio <= 1.005
    st = tr.segment_times()
    assert st["line"] == pytest.approx(1.0 / 0.05, rel=0.02)
    assert st["circle"] == pytest.approx(0.2 * math.pi / 0.02, rel=0.02)
    assert job.cycle_time == pytest.approx(sum(st.values()), rel=1e-9)
    # process samples hold the commanded speed away from the ends of each process segment
    for k, v in ((2, 0.05), (6, 0.02)):
        idx = np.flatnonzero(tr.segment == k)
        t = tr.t[idx]
        mid = idx[(t > t[0] + 0.2) & (t < t[-1] - 0.2)]
        assert np.abs(tr.tcp_speed[mid] / v - 1).max() < 0.01
    assert "cycle time" in job.report()
    _ = X_FT_STRAIGHT


def test_square_with_toolpath_corners(irb2400):
    """A 200 mm square with ToolPath-style corners (two poses at each corner): fine points and blended."""
    c = np.array([0.9, 0.0, 0.5])
    pts = c + 0.1 * np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0], [-1, -1, 0]], dtype=float)
    poses, corner = [], []
    for k in range(4):
        d = pts[k + 1] - pts[k]
        x = d / np.linalg.norm(d)
        z = np.array([0.0, 0.0, -1.0])
        R = np.stack([x, np.cross(z, x), z], axis=1)
        seg = moves.lin(spatial.pose(R, pts[k]), spatial.pose(R, pts[k + 1]), step=0.005)
        poses.append(seg)
        corner += [True] + [False] * (len(seg) - 2) + [True]
    X = np.concatenate(poses)
    corner = np.array(corner)
    spins = np.radians(np.arange(-180, 180, 10.0))
    fine = moves.plan_sequence(irb2400, [moves.ProcessPath("square", X, speed=0.05, spins=spins, zone=0.0,
                                                           corners=corner)], X_FT=X_FT_STRAIGHT)  # fmt: skip
    assert fine.ok, fine.report()
    blended = moves.plan_sequence(irb2400, [moves.ProcessPath("square", X, speed=0.05, spins=spins, zone=0.01,
                                                              corners=corner)], X_FT=X_FT_STRAIGHT)  # fmt: skip
    assert blended.ok, blended.report()
    # blending saves time: no stop-and-turn at the corners
    assert blended.trajectory.segment_times()["square"] < fine.trajectory.segment_times()["square"]
    # outside the blend zones (and the start and stop ramps) the TCP holds 50 mm/s within 1 %
    tr = blended.trajectory
    k = tr.segment_names.index("square")
    idx = np.flatnonzero(tr.segment == k)
    p = tr.X_BT[idx, :3, 3]
    d_corner = np.linalg.norm(p[:, None, :] - pts[None, :4, :], axis=2).min(axis=1)
    t = tr.t[idx]
    outside = (d_corner > 0.0101) & (t > t[0] + 0.2) & (t < t[-1] - 0.2)
    assert outside.sum() > 2000
    assert np.abs(tr.tcp_speed[idx][outside] / 0.05 - 1.0).max() < 0.01
    v_ratio, a_ratio = tr.limit_ratios(irb2400.max_speed, irb2400.max_accel)
    assert v_ratio <= 1.005 and a_ratio <= 1.005
    i = int(np.flatnonzero(corner)[1])  # the corner pair i, i + 1: one point, a 90 deg turn
    D = moves.densify(X[[i, i + 1]], max_angle=math.radians(2.0))
    assert D.shape[0] == 46 and np.allclose(D[:, :3, 3], X[i, :3, 3])


def test_ptp_target_picks_the_nearest_solution(irb2400):
    from robsim.errors import UnreachableError

    q_goal = np.radians([30.0, 20.0, 10.0, 40.0, 50.0, 60.0])
    X_BT = irb2400.fk(q_goal) @ X_FT_STRAIGHT
    q = moves.ptp_target(irb2400, q_goal + 0.05, X_BT, X_FT=X_FT_STRAIGHT)
    np.testing.assert_allclose(q, q_goal, atol=1e-9)
    b = int(irb2400.config(q_goal)["branch"]) ^ 1  # the wrist-flipped configuration of the same pose
    qf = moves.ptp_target(irb2400, q_goal, X_BT, X_FT=X_FT_STRAIGHT, branch=b)
    np.testing.assert_allclose(irb2400.fk(qf) @ X_FT_STRAIGHT, X_BT, atol=1e-9)
    assert np.sign(qf[4]) != np.sign(q_goal[4])
    with pytest.raises(UnreachableError):
        moves.ptp_target(irb2400, q_goal, spatial.transl([5.0, 0, 0]), X_FT=X_FT_STRAIGHT)


def test_plan_cell_with_the_demo_part(tmp_path):
    """Cell file -> CAD -> tool paths -> plan -> timing, on the shipped demo part."""
    import shutil

    from robsim import cell as rcell

    part = ROOT / "src" / "robsim" / "data" / "demo" / "cover.step"
    shutil.copy(part, tmp_path / "cover.step")
    (tmp_path / "cell.yaml").write_text(
        "robot: {id: abb_irb2400_10, home: [0, 0, 0, 0, 30, 0]}\n"
        "tool: {tcp: {xyz: [0, 0, 250], rpy: [0, 30, 0]}, mass: 2.5}\n"
        "work_object: {user_frame: {xyz: [900, 0, 300]}}\n"
        "workpiece: {file: cover.step}\n"
        "paths:\n  - {name: groove, select: {kind: bspline}, step: 2, speed: 20, zone: 2}\n"
    )
    c = rcell.load(tmp_path / "cell.yaml")
    job = moves.plan_cell(c)
    assert job.ok, job.report()
    tr = job.trajectory
    v_ratio, a_ratio = tr.limit_ratios(c.robot.max_speed, c.robot.max_accel)
    assert v_ratio <= 1.005 and a_ratio <= 1.005
    for plan in job.plans:  # the planned TCP is on the requested poses (with the spin it chose)
        X_goal = plan.X_BT
        np.testing.assert_allclose(c.robot.fk(plan.q) @ c.X_FT, X_goal, atol=1e-9)


def test_sequence_with_a_bad_path_is_not_timed_and_says_why(irb2400):
    bad = line_through_wrist_singularity(irb2400, n=101)
    job = moves.plan_sequence(irb2400, [moves.ProcessPath("seam", bad, speed=0.02, spins=np.zeros(1))], X_FT=X_FT_TORCH)
    assert not job.ok and job.trajectory is None and job.worst == "singular"
    (msg,) = job.problems()
    # the first bad point is where |J5| enters the 10 deg margin, before the singularity itself
    assert msg.startswith("seam: ") and "(near_singular)" in msg and "first is point" in msg
    plan = job.plans[0]
    i = plan.first_bad
    assert abs(np.degrees(plan.q[i, 4])) < 10.0 <= abs(np.degrees(plan.q[i - 1, 4]))
    assert plan.counts()["singular"] > 0
