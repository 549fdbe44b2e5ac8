"""Why a point fails, with its figure: how far beyond the reach, where the face points, which
singularity, which joint by how much, which pair collides."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

import robsim
from robsim import cell as rcell
from robsim import robots, spatial
from robsim.motion import solve

DOWN = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # tool Z down, X along base y
X_FT = spatial.transl([0.0, 0.0, 0.15])
SPINS = solve.spin_samples(-math.pi, math.pi, math.radians(10.0))
QUIET = solve.PlanSettings(suggest=False)


def _reachable(robot, X_BT: np.ndarray) -> np.ndarray:
    """(N,) some spin has an IK solution with the joint limits opened."""
    free = dataclasses.replace(robot, joint_limits=np.tile([-100.0, 100.0], (robot.dof, 1)))
    X_BF = X_BT[:, None] @ spatial.pose(spatial.rot_z(SPINS)) @ spatial.invert(X_FT)
    return np.isfinite(free.ik(X_BF)[..., 0]).any(axis=(1, 2))


@pytest.mark.parametrize("rid", ["abb_irb2400_10", "kuka_kr16_2", "fanuc_m20ia", "staubli_tx2_160"])
def test_the_reach_figure_is_the_move_that_makes_the_point_reachable(rid):
    r = robots.load(rid)
    # points beyond the reach in several directions, tool down
    ang = np.radians([0.0, 35.0, -60.0, 120.0])
    rho = 1.25 * r.reach
    P = np.stack([rho * np.cos(ang), rho * np.sin(ang), np.array([0.3, 0.9, 0.5, 1.2])], axis=1)
    X = spatial.pose(np.broadcast_to(DOWN, (4, 3, 3)), P)
    e, u = solve.reach_shortfall(r, X, X_FT=X_FT, spins=SPINS)
    assert np.all(e > 0.05) and not _reachable(r, X).any()
    # moving each point by the figure along the direction: 3 mm short is still out, 3 mm more is in
    short = X.copy()
    short[:, :3, 3] += u * (e - 0.003)[:, None]
    more = X.copy()
    more[:, :3, 3] += u * (e + 0.003)[:, None]
    assert not _reachable(r, short).any() and _reachable(r, more).all()
    plan = solve.plan_path(r, X, X_FT=X_FT, settings=QUIET)
    for k in range(4):
        assert plan.status[k] == "unreachable"
        assert f"the point is {e[k] * 1000:.0f} mm beyond the reach" in plan.reason[k], plan.reason[k]


def test_a_face_that_points_away_from_the_robot_is_the_orientation():
    r = robots.load("abb_irb2400_10")
    p = [1.35, 0.0, 0.8]
    # the tool pointing back at the robot (its Z along -x): the face normal points away (+x)
    back = spatial.pose(np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]), p)
    down = spatial.pose(DOWN, p)
    plan = solve.plan_path(r, np.stack([back, down]), X_FT=X_FT, settings=QUIET, change_ok=[True])
    assert plan.status[0] == "unreachable" and plan.status[1] == "ok"  # the point itself is in reach
    e, _ = solve.reach_shortfall(r, back[None], X_FT=X_FT, spins=SPINS)
    why = plan.reason[0]
    assert why.startswith("orientation not reachable: the face points away from the robot")
    n_face = -back[:3, 2]
    d = (np.array([0.1, 0.0, 0.615]) - np.asarray(p))  # the IRB 2400 shoulder (a1, c1) facing the point
    ang = math.degrees(math.acos(float(n_face @ d / np.linalg.norm(d))))
    assert f"its normal is {ang:.0f} deg from the direction to the robot" in why
    assert f"the wrist would be {e[0] * 1000:.0f} mm beyond the reach" in why


def test_singularity_reasons_name_the_wrist_and_the_stretched_arm():
    r = robots.load("kuka_kr16_2")
    # wrist: J5 = 0 with a straight tool, so no spin moves the wrist out of it; J1 and J3 limited
    # (a cell that keeps the arm in front, elbow up) so that no other configuration avoids it
    q_w = np.radians([0.0, -80.0, 80.0, 0.0, 0.0, 0.0])
    lim = r.joint_limits.copy()
    lim[0] = np.radians([-90.0, 90.0])
    lim[2] = np.radians([50.0, 110.0])
    wrist_only = dataclasses.replace(r, joint_limits=lim)
    plan_w = solve.plan_path(wrist_only, (r.fk(q_w) @ X_FT)[None], X_FT=X_FT, settings=QUIET)
    assert plan_w.status[0] == "singular"
    assert plan_w.reason[0].startswith("wrist singularity: every solution for spin -180..170 deg has |J5| below 1 deg")
    # arm stretched: J3 (inside its limits) where the two elbow solutions meet
    q3 = np.linspace(*r.joint_limits[2], 20001)
    Q = np.zeros((q3.size, 6))
    Q[:, 2], Q[:, 4] = q3, math.radians(30.0)
    q_e = Q[int(np.argmin(r.singularity_measures(Q)["elbow"]))]
    plan = solve.plan_path(r, (r.fk(q_e) @ X_FT)[None], X_FT=X_FT, settings=QUIET)
    assert plan.status[0] == "singular"
    assert plan.reason[0].startswith("arm stretched (elbow singularity)") and "within 1 deg of straight" in plan.reason[0]


def test_a_joint_limit_reason_names_the_joint_and_by_how_much():
    r = robots.load("abb_irb2400_10")
    lim = r.joint_limits.copy()
    lim[0] = np.radians([-90.0, 90.0])
    narrow = dataclasses.replace(r, joint_limits=lim)
    X = spatial.pose(DOWN, [-0.9, 0.0, 0.6])[None]  # behind the robot: J1 = 180 (or 0 over the top)
    plan = solve.plan_path(narrow, X, X_FT=X_FT, settings=QUIET)
    assert plan.status[0] == "joint_limit"
    # the figure is that of the solution closest to fitting the limits, found here independently
    free = dataclasses.replace(r, joint_limits=np.tile([-100.0, 100.0], (6, 1)))
    sols = free.ik(X[:, None] @ spatial.pose(spatial.rot_z(SPINS)) @ spatial.invert(X_FT)).reshape(-1, 6)
    sols = sols[np.isfinite(sols).all(axis=1)]
    viol = np.maximum(np.maximum(lim[:, 0] - sols, sols - lim[:, 1]), 0.0)
    k = int(np.argmin(viol.max(axis=1)))
    j = int(np.argmax(viol[k]))
    assert viol[k, j] > math.radians(5.0)
    assert (f"every solution breaks a joint limit (closest: J{j + 1} {math.degrees(viol[k, j]):.1f} deg beyond "
            "its limit)") in plan.reason[0], plan.reason[0]


def test_a_collision_reason_names_the_pair_and_the_depth():
    from robsim import pipeline
    from robsim.collision import CollisionWorld

    demo = Path(robsim.__file__).with_name("data") / "demo" / "cell.yaml"
    c = rcell.load(demo)
    world = CollisionWorld.from_cell(c)
    # the torch 20 mm into the table top (z = 700 mm) beside the part, pointing down
    X_WT = spatial.pose(np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]), [1.30, 0.25, 0.68])
    X_BT = spatial.invert(c.X_WB) @ X_WT
    plan = solve.plan_path(c.robot, X_BT[None], X_FT=c.X_FT, settings=QUIET, free=pipeline._Free(world),
                           start=c.home)
    assert plan.status[0] == "collision", plan.reason[0]
    assert plan.reason[0].startswith("in collision: ") and "table" in plan.reason[0] and " mm" in plan.reason[0]
