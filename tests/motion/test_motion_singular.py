"""Path-level IK through the wrist singularity (allow_singular): J4 kept, J6 takes the rest."""

from __future__ import annotations

import math

import numpy as np
import pytest

from _motion_cases import X_FT_TORCH, line_through_wrist_singularity
from robsim import robots, spatial
from robsim.motion import solve


@pytest.fixture(scope="module")
def irb2400():
    return robots.load("abb_irb2400_10")


def _locked(robot, X_BT, allow: bool) -> solve.PathPlan:
    cfg = solve.PlanSettings(allow_singular=allow, suggest=False)
    return solve.plan_path(robot, X_BT, X_FT=X_FT_TORCH, spin_range=(0.0, 0.0), settings=cfg)


@pytest.mark.parametrize("n", [1001, 500])  # 1 mm: a point sits exactly at J5 = 0; 2 mm: J5 = 0 between points
def test_line_crosses_wrist_singularity_when_allowed(irb2400, n):
    X_BT = line_through_wrist_singularity(irb2400, n)
    # the direct IK of the path's branch crosses J5 = 0, and there J4 and J6 turn by half a turn
    Q0 = irb2400.ik(X_BT @ spatial.invert(X_FT_TORCH))[:, 0]
    assert np.nanmin(np.abs(np.degrees(Q0[:, 4]))) < 0.05
    assert np.degrees(np.nanmax(np.abs(np.diff(Q0[:, 3])))) > 80.0

    # not allowed (the default): the report names the first bad point, as before
    strict = _locked(irb2400, X_BT, False)
    i = strict.first_bad
    assert i is not None and strict.status[i] == "near_singular" and strict.counts()["singular"] > 0
    assert f"first bad point: {i} (near_singular)" in strict.report()

    plan = _locked(irb2400, X_BT, True)
    assert np.all(np.isfinite(plan.q))
    X_got = irb2400.fk(plan.q) @ X_FT_TORCH
    assert np.abs(X_got[:, :3, 3] - X_BT[:, :3, 3]).max() < 1e-9
    assert np.abs(X_got[:, :3, :3] - X_BT[:, :3, :3]).max() < 1e-9
    # continuous: no joint steps more than 2 deg per 1 mm (J4/J6 would spin by ~180 deg otherwise)
    step = np.degrees(np.abs(np.diff(plan.q, axis=0))).max(axis=0)
    assert step.max() < 2.0 * (1000.0 / (n - 1)), step
    assert np.degrees(np.ptp(plan.q[:, 3])) < 45.0 and np.degrees(np.ptp(plan.q[:, 5])) < 45.0  # no half turn
    # J5 changes sign, so the wrist branch changes once (b -> b ^ 1), at the crossing
    assert np.count_nonzero(np.diff(plan.branch)) == 1 and len(set((plan.branch >> 1).tolist())) == 1
    assert plan.q[0, 4] * plan.q[-1, 4] < 0.0
    # exactly the points inside the hard zone are "singular", with a reason naming J5; around them
    # the points inside the 10 deg margin are "near_singular", the rest ok
    zone = np.abs(plan.q[:, 4]) < solve.PlanSettings().wrist_singular
    near = ~zone & (np.abs(plan.q[:, 4]) < solve.PlanSettings().wrist_margin)
    assert 35.0 < zone.sum() * 1000.0 / (n - 1) < 50.0  # |J5| < 1 deg on ~43 mm of the line
    assert np.all(plan.status[zone] == "singular") and np.all(plan.status[near] == "near_singular")
    assert np.all(plan.status[~zone & ~near] == "ok") and near.sum() > zone.sum()
    assert all("J5 = " in plan.reason[k] and "wrist singularity" in plan.reason[k] for k in np.flatnonzero(zone))
    assert plan.first_bad == int(np.flatnonzero(near)[0]) == strict.first_bad
    assert strict.status[strict.first_bad] == "near_singular"


def test_exactly_singular_point_keeps_j4_of_the_previous_point(irb2400):
    X_BT = line_through_wrist_singularity(irb2400, 1001)
    plan = _locked(irb2400, X_BT, True)
    k = int(np.argmin(np.abs(plan.q[:, 4])))
    assert k == 500 and abs(math.sin(plan.q[k, 4])) < 1e-9
    # the IK alone puts J4 at 0 there; the planner keeps the J4 of point 499
    assert abs(irb2400.ik(X_BT[k] @ spatial.invert(X_FT_TORCH))[0, 3]) < 1e-12
    assert plan.q[k, 3] == pytest.approx(plan.q[k - 1, 3], abs=1e-12)
    assert abs(plan.q[k - 1, 3]) > math.radians(80.0)


def test_free_spin_still_avoids_the_singularity_when_allowed(irb2400):
    X_BT = line_through_wrist_singularity(irb2400, 500)
    cfg = solve.PlanSettings(allow_singular=True, suggest=False)
    plan = solve.plan_path(irb2400, X_BT, X_FT=X_FT_TORCH, settings=cfg)
    assert plan.ok, plan.report()
    assert np.degrees(np.abs(plan.q[:, 4]).min()) > 10.0
    assert len(set(plan.branch.tolist())) == 1
