"""Path-level IK: graph + DP over (point x spin x branch), statuses, suggestions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from _motion_cases import X_FT_STRAIGHT, X_FT_TORCH, circle, line_through_wrist_singularity, with_j6_limit
from robsim import robots, spatial
from robsim.errors import InputError
from robsim.motion import dp, solve


@pytest.fixture(scope="module")
def irb2400():
    return robots.load("abb_irb2400_10")


def _assert_on_target(robot, plan, X_BT, X_FT):
    """fk(q) @ X_FT equals the target rotated by the chosen spin (independent of plan.X_BT)."""
    ok = np.all(np.isfinite(plan.q), axis=1)
    X_goal = X_BT[ok] @ spatial.pose(spatial.rot_z(plan.spin[ok]))
    X_got = robot.fk(plan.q[ok]) @ X_FT
    assert np.abs(X_got[:, :3, 3] - X_goal[:, :3, 3]).max() < 1e-9
    assert np.abs(X_got[:, :3, :3] - X_goal[:, :3, :3]).max() < 1e-9
    # the spin is about tool Z: the tool axis itself is the requested one
    assert np.abs(X_got[:, :3, 2] - X_BT[ok][:, :3, 2]).max() < 1e-9


def test_viterbi_on_synthetic_costs():
    # 4 points, 2 branches, 3 spins; joints 1-D so the costs are easy to read
    N, B, S = 4, 2, 3
    Qs = np.zeros((N, B, S, 1))
    Qs[:, 0, :, 0] = [[0.0, 1.0, 2.0]] * N  # branch 0: spin s sits at joint value s
    Qs[:, 1, :, 0] = 10.0
    Qs[2, 0, 0, 0] = np.nan  # point 2 spin 0 missing in branch 0
    node = np.zeros((N, B, S))
    node[:, 1, :] = 0.5  # branch 1 costs a little per point
    node = np.where(np.isnan(Qs[..., 0]), np.inf, node)
    nb, dspin, _ = dp._neighbours(np.radians([0.0, 10.0, 20.0]), math.radians(45.0))
    C = dp._edge_costs(Qs, np.isfinite(Qs[..., 0]), nb, np.ones(1), np.zeros(1, dtype=bool), 5.0)
    assert C.shape == (N - 1, B, S, nb.shape[1])
    res = dp._viterbi(node, lambda a, b: C[a:b], nb, 0.0 * dspin, np.zeros(N - 1, dtype=bool), None)
    # best: stay in branch 0 at spin 1 or 2 (spin 0 is missing at point 2) -> cost 0 joint motion
    assert res.cost == pytest.approx(0.0, abs=1e-12)
    k = res.node
    assert np.all(k // S == 0) and np.all(k % S != 0) and len(set(k % S)) == 1
    # a jump larger than 5 makes every edge into point 2 infeasible -> a new piece starts there
    Qs2 = Qs.copy()
    Qs2[2:, 0, :, 0] += 7.0
    node2 = np.where(np.isnan(Qs2[..., 0]), np.inf, node)
    node2[:, 1, :] = np.inf
    C2 = dp._edge_costs(Qs2, np.isfinite(Qs2[..., 0]), nb, np.ones(1), np.zeros(1, dtype=bool), 5.0)
    res2 = dp._viterbi(node2, lambda a, b: C2[a:b], nb, 0.0 * dspin, np.zeros(N - 1, dtype=bool), None)
    assert res2.restart.tolist() == [True, False, True, False]
    assert np.all(res2.node >= 0)


def test_wrap_joint_costs_modulo_a_turn():
    Qs = np.zeros((2, 1, 1, 1))
    Qs[0, 0, 0, 0] = 0.1
    Qs[1, 0, 0, 0] = 2 * math.pi - 0.1
    nb, _, _ = dp._neighbours(np.zeros(1), 1.0)
    C = dp._edge_costs(Qs, np.ones((2, 1, 1), dtype=bool), nb, np.ones(1), np.ones(1, dtype=bool), 1.0)
    assert C[0, 0, 0, 0] == pytest.approx(0.2, abs=1e-6)


def test_line_avoids_wrist_singularity_with_spin(irb2400):
    X_BT = line_through_wrist_singularity(irb2400)
    # the direct solution (spin 0, the branch the path starts in) crosses J5 = 0
    Q0 = irb2400.ik(X_BT @ spatial.invert(X_FT_TORCH))[:, 0, 4]
    assert np.nanmin(np.abs(Q0)) < math.radians(0.5)
    plan = solve.plan_path(irb2400, X_BT, X_FT=X_FT_TORCH)
    assert plan.ok, plan.report()
    assert np.degrees(np.abs(plan.q[:, 4]).min()) > 10.0
    assert len(set(plan.branch.tolist())) == 1  # one configuration for the whole line
    _assert_on_target(irb2400, plan, X_BT, X_FT_TORCH)
    used = np.degrees(plan.spin[0])
    assert abs(used) >= 10.0
    assert f"spin {used:.1f} deg" in plan.report()
    # per-point data
    assert plan.manipulability.min() > 0 and np.all(plan.limit_distance > 0)
    assert plan.config["branch"].tolist() == plan.branch.tolist()
    cf = plan.brand_config(0)
    assert set(cf) >= {"cf1", "cf4", "cf6", "cfx"}


def test_line_with_spin_locked_names_first_bad_point(irb2400):
    X_BT = line_through_wrist_singularity(irb2400)
    plan = solve.plan_path(irb2400, X_BT, X_FT=X_FT_TORCH, spin_range=(0.0, 0.0))
    assert not plan.ok
    sing = np.flatnonzero(plan.status == "singular")
    assert sing.size and 200 < sing[0] < 250  # the crossing is at point 249.5
    # before it the wrist enters the 10 deg margin: those points are near_singular, the first bad ones
    i = plan.first_bad
    assert plan.status[i] == "near_singular" and i < sing[0]
    assert f"first bad point: {i} (near_singular)" in plan.report()
    assert abs(np.degrees(plan.q[i, 4])) < 10.0 and f"J5 = {np.degrees(plan.q[i, 4]):.2f} deg" in plan.reason[i]
    near = plan.status == "near_singular"
    assert np.all(np.degrees(plan.wrist_angle[near]) < 10.0)
    assert np.all(np.degrees(plan.wrist_angle[plan.status == "ok"]) >= 10.0)
    # it does not stop there: the far end of the line is planned again
    assert plan.status[-1] == "ok" and np.all(np.isfinite(plan.q[-1]))
    # and it says what would fix it, re-planned: a spin range that makes the whole line ok
    (sug,) = plan.suggestions
    assert sug.verified and "Allow a spin about tool Z" in sug.text and "wrist singularity" in sug.text
    lo, hi = sug.changes["spin_range"]
    again = solve.plan_path(irb2400, X_BT, X_FT=X_FT_TORCH, spin_range=(np.radians(lo), np.radians(hi)))
    assert again.ok, again.report()
    assert np.degrees(np.nanmin(again.wrist_angle)) >= 10.0


def test_circle_avoids_j6_limit_with_spin(irb2400):
    robot = with_j6_limit(irb2400, 180.0)
    X_BT = circle()
    locked = solve.plan_path(robot, X_BT, X_FT=X_FT_STRAIGHT, spin_range=(0.0, 0.0))
    assert not locked.ok
    i = locked.first_bad
    # J6 comes within the 5 deg margin of its limit first, then runs into it
    assert locked.status[i] == "near_limit" and "J6 is" in locked.reason[i] and "margins.limit_deg" in locked.reason[i]
    assert np.degrees(locked.limit_margin[i]) < 5.0 and locked.limit_joint[i] == 5
    k = int(np.flatnonzero(locked.status == "joint_limit")[0])
    assert k > i and "J6" in locked.reason[k]
    assert "Allow a spin" in locked.suggestions[0].text and locked.suggestions[0].verified
    free = solve.plan_path(robot, X_BT, X_FT=X_FT_STRAIGHT)
    assert free.ok, free.report()
    assert np.all(np.abs(free.q[:, 5]) <= math.pi + 1e-12)
    assert np.degrees(np.abs(np.diff(free.q, axis=0)).max()) < 10.0
    # the free spin turns the tool against the path: the flange (J6) hardly moves
    assert np.degrees(np.ptp(free.q[:, 5])) < 30.0
    assert np.degrees(np.ptp(np.unwrap(free.spin))) > 300.0
    _assert_on_target(robot, free, X_BT, X_FT_STRAIGHT)


def test_unreachable_and_joint_limit_points_are_reported(irb2400):
    # a line that runs out of reach in the middle and back
    n = 200
    y = np.linspace(-0.3, 0.3, n)
    x = 0.9 + 1.6 * np.exp(-((y / 0.05) ** 2))
    R = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    X_BT = spatial.pose(np.broadcast_to(R, (n, 3, 3)), np.stack([x, y, np.full(n, 0.6)], axis=1))
    plan = solve.plan_path(irb2400, X_BT, X_FT=X_FT_STRAIGHT, settings=solve.PlanSettings(suggest=False))
    bad = plan.status != "ok"
    assert bad[n // 2] and plan.status[n // 2] == "unreachable" and "reach" in plan.reason[n // 2]
    assert plan.status[0] == "ok" and plan.status[-1] == "ok"
    assert np.all(np.isnan(plan.q[bad & (plan.status == "unreachable")]))
    # a pose behind the robot that only a J1 beyond its limit reaches
    lim = irb2400.joint_limits.copy()
    lim[0] = np.radians([-90.0, 90.0])
    import dataclasses

    narrow = dataclasses.replace(irb2400, joint_limits=lim)
    X_back = spatial.pose(R, [-0.9, 0.0, 0.6])[None]
    p2 = solve.plan_path(narrow, X_back, X_FT=X_FT_STRAIGHT, settings=solve.PlanSettings(suggest=False))
    assert p2.status[0] == "joint_limit" and "beyond its limit" in p2.reason[0]


def test_bad_input(irb2400):
    with pytest.raises(InputError):
        solve.plan_path(irb2400, np.full((3, 4, 4), np.nan))
    with pytest.raises(InputError):
        solve.plan_path(irb2400, np.eye(4)[None], spins=[])
    with pytest.raises(InputError):
        solve.plan_path(irb2400, np.tile(np.eye(4), (3, 1, 1)), change_ok=[True])


def test_spin_samples():
    s = np.degrees(solve.spin_samples(-math.pi, math.pi, math.radians(10)))
    assert s.size == 36 and s[0] == pytest.approx(-180) and s[-1] == pytest.approx(170)
    assert solve.spin_samples(0.0, 0.0, 0.1).tolist() == [0.0]


def test_out_of_reach_path_suggests_a_placement(irb2400):
    n = 50
    R = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    X_BT = spatial.pose(np.broadcast_to(R, (n, 3, 3)), np.stack([np.full(n, 1.55), np.linspace(-0.1, 0.1, n),
                                                                np.full(n, 0.9)], axis=1))  # fmt: skip
    plan = solve.plan_path(irb2400, X_BT, X_FT=X_FT_STRAIGHT)
    assert plan.counts()["unreachable"] == n and plan.worst == "unreachable"
    e, _ = solve.reach_shortfall(irb2400, X_BT, X_FT=X_FT_STRAIGHT, spins=plan.spins)
    assert f"{e[0] * 1000:.0f} mm beyond the reach" in plan.reason[0] and 0.05 < e[0] < 0.1
    (sug,) = plan.suggestions
    assert sug.verified and set(sug.changes) == {"shift_mm"}
    assert f"{e[0] * 1000:.0f} mm beyond the reach" in sug.text
    # and the suggestion is right: the shifted path plans ok, with the margins
    moved = solve.plan_path(irb2400, spatial.transl(np.asarray(sug.changes["shift_mm"]) / 1000.0) @ X_BT,
                            X_FT=X_FT_STRAIGHT)  # fmt: skip
    assert moved.ok, moved.report()


def test_no_change_found_is_advice_not_a_verified_suggestion(irb2400):
    # a 4 m line: longer than the arm spans, so no spin and no shift fits it
    n = 41
    R = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    X_BT = spatial.pose(np.broadcast_to(R, (n, 3, 3)), np.stack([np.full(n, 1.0), np.linspace(-2.0, 2.0, n),
                                                                np.full(n, 0.6)], axis=1))  # fmt: skip
    plan = solve.plan_path(irb2400, X_BT, X_FT=X_FT_STRAIGHT)
    (sug,) = plan.suggestions
    assert not sug.verified and sug.changes == {} and "beyond the reach" in sug.text and "No spin range" in sug.text
