"""Margins: points near the wrist singularity or a joint limit have their own status, the planner
steers around the margin zones where it can, and the cell file holds the thresholds."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from _motion_cases import X_FT_TORCH, line_through_wrist_singularity
from robsim import cell as rcell
from robsim import robots, spatial
from robsim.errors import InputError
from robsim.motion import solve

X_FT_SPINDLE = spatial.transl([0.0, 0.0, 0.2])  # a straight tool: a spin about its axis leaves J5 alone


def _fanuc_line(robot, n: int = 401) -> np.ndarray:
    """A 400 mm line far out in front of a FANUC M-20iA, the tool pointing along the stretched
    forearm: every configuration passes within 10 deg of J5 = 0 (both elbows merge near the reach)."""
    X_mid = robot.fk(np.radians([0.0, 50.0, 10.0, 0.0, 9.0, 0.0])) @ X_FT_SPINDLE
    p = X_mid[:3, 3] + np.linspace(-0.2, 0.2, n)[:, None] * np.array([0.0, 1.0, 0.0])
    return spatial.pose(np.broadcast_to(X_mid[:3, :3], (n, 3, 3)), p)


def test_fanuc_line_near_the_wrist_singularity_is_near_singular():
    r = robots.load("fanuc_m20ia")
    X = _fanuc_line(r)
    Q = r.ik(X @ spatial.invert(X_FT_SPINDLE))  # (N, 8, 6): every branch that exists dips under 10 deg
    exists = np.all(np.isfinite(Q[..., 0]), axis=0)
    assert exists.sum() >= 4
    assert np.all(np.nanmin(np.abs(np.degrees(Q[:, exists, 4])), axis=0) < 10.0)

    # without a margin (as before) the line counts as all ok, "0 singular", although J4 and J6 swing
    old = solve.plan_path(r, X, X_FT=X_FT_SPINDLE, settings=solve.PlanSettings(wrist_margin=0.0, suggest=False))
    assert old.counts()["ok"] == len(X) and old.counts()["singular"] == 0
    q = np.degrees(old.q)
    assert 7.5 < np.abs(q[:, 4]).min() < 9.0
    assert np.ptp(q[:, 3]) > 90.0 and np.ptp(q[:, 5]) > 73.0

    plan = solve.plan_path(r, X, X_FT=X_FT_SPINDLE, settings=solve.PlanSettings(suggest=False))
    near = np.abs(np.degrees(plan.q[:, 4])) < 10.0
    assert near.sum() > 100
    assert np.all(plan.status[near] == "near_singular") and np.all(plan.status[~near] == "ok")
    assert plan.worst == "near_singular" and not plan.ok and plan.drivable
    np.testing.assert_allclose(plan.wrist_angle, np.abs(plan.q[:, 4]), atol=1e-12)
    # the reason names J5 and how far J4 and J6 turn over the near-singular run
    i = plan.first_bad
    run = np.flatnonzero(near)
    d4 = np.ptp(np.degrees(plan.q[max(run[0] - 1, 0):run[-1] + 2, 3]))
    assert f"J5 = {np.degrees(plan.q[i, 4]):.2f} deg" in plan.reason[i] and "margins.wrist_deg" in plan.reason[i]
    assert f"J4 turns {d4:.0f} deg" in plan.reason[i] and d4 > 60.0


def _near_singular_line(robot) -> np.ndarray:
    """The wrist-singularity line moved 100 mm up: with the spin locked, |J5| bottoms out at about
    7 deg, inside the 10 deg margin but outside the 1 deg hard zone."""
    return spatial.transl([0.0, 0.0, 0.1]) @ line_through_wrist_singularity(robot, 300)


def test_margin_fails_a_locked_spin_and_a_spin_range_passes_it():
    r = robots.load("abb_irb2400_10")
    X = _near_singular_line(r)
    locked = solve.plan_path(r, X, X_FT=X_FT_TORCH, spin_range=(0.0, 0.0))
    w = np.degrees(locked.wrist_angle)
    assert 1.0 < w.min() < 10.0 and locked.counts()["singular"] == 0
    assert locked.counts()["near_singular"] == int(np.sum(w < 10.0)) > 0
    (sug,) = locked.suggestions
    assert sug.verified and "spin_range" in sug.changes
    lo, hi = sug.changes["spin_range"]
    assert hi - lo < 360.0  # a range, not just "anything"
    fixed = solve.plan_path(r, X, X_FT=X_FT_TORCH, spin_range=(math.radians(lo), math.radians(hi)))
    assert fixed.ok and np.degrees(fixed.wrist_angle).min() >= 10.0
    # a 3 deg margin lets the locked spin through: the threshold is the cell's
    loose = solve.plan_path(r, X, X_FT=X_FT_TORCH, spin_range=(0.0, 0.0),
                            settings=solve.PlanSettings(wrist_margin=math.radians(min(w.min() - 0.5, 3.0))))
    assert loose.ok


def test_free_spin_steers_around_the_margin_where_it_can():
    r = robots.load("abb_irb2400_10")
    X = _near_singular_line(r)
    plan = solve.plan_path(r, X, X_FT=X_FT_TORCH, settings=solve.PlanSettings(suggest=False))
    assert plan.ok and np.degrees(plan.wrist_angle).min() >= 10.0
    assert np.degrees(plan.limit_margin).min() >= 5.0
    assert plan.margins == {"wrist": pytest.approx(math.radians(10.0)), "limit": pytest.approx(math.radians(5.0))}


def test_near_limit_uses_the_limits_space_of_fanuc_j3():
    # FANUC limits J3 + J2 (the decoupled angle). With J2 >= -60 and J3 + J2 <= 180 deg (a cell that
    # restricts the arm), only the two wrist branches of this pose remain, both with J3 + J2 = 177
    r = robots.load("fanuc_m20ia")
    lim = r.joint_limits.copy()
    lim[1], lim[2] = np.radians([-60.0, 160.0]), np.radians([-80.0, 180.0])
    r = dataclasses.replace(r, joint_limits=lim)
    q = np.radians([0.0, 40.0, 137.0, 0.0, -60.0, 0.0])
    assert np.degrees(r.limit_margin(q)) == pytest.approx([170.0, 100.0, 3.0, 200.0, 80.0, 270.0])
    X = (r.fk(q) @ X_FT_SPINDLE)[None]
    plan = solve.plan_path(r, X, X_FT=X_FT_SPINDLE, spin_range=(0.0, 0.0), start=q,
                           settings=solve.PlanSettings(suggest=False))  # fmt: skip
    assert plan.status[0] == "near_limit" and plan.limit_joint[0] == 2
    assert np.degrees(plan.limit_margin[0]) == pytest.approx(3.0, abs=1e-6)
    # in the controller's own J3 (137 deg) the limit looks 43 deg away: the margin is in the limits' space
    assert plan.reason[0].startswith("J3 is 3.0 deg from its upper limit (180 deg)")
    assert np.degrees(plan.limit_distance[0, 2]) == pytest.approx([257.0, 3.0])


def test_margins_key_in_the_cell_file(tmp_path):
    base = "version: 1\nrobot: {id: abb_irb2400_10}\n"
    c = rcell.loads(base + "margins: {wrist_deg: 12, limit_deg: '0.1 rad'}\n", check_files=False)
    assert c.spec.margins.wrist_deg == 12.0 and c.spec.margins.limit_deg == pytest.approx(math.degrees(0.1))
    assert rcell.loads(base, check_files=False).spec.margins.wrist_deg == 10.0
    for bad, key in (("margins: {wrist_deg: 90}", "margins.wrist_deg"), ("margins: {limit_deg: -1}", "margins.limit_deg"),
                     ("margins: {wrist_deg: .nan}", "margins.wrist_deg"), ("margins: {elbow: 3}", "margins.elbow"),
                     ("margins: {limit_deg: 3 kg}", "margins.limit_deg")):
        with pytest.raises(InputError) as exc:
            rcell.loads(base + bad + "\n", source="c.yaml", check_files=False)
        msg = str(exc.value)
        assert f"key '{key}'" in msg and "line 3" in msg and msg.count("\n") == 0
