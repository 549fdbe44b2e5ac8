"""The path planner after its cut: plan_path's names stay in robsim.motion.solve, the named steps of
one plan compose to plan_path's result, and a suggestion's collision re-plan is plan_path's."""

from __future__ import annotations

import math

import numpy as np
import pytest

from _motion_cases import X_FT_TORCH, line_through_wrist_singularity
from robsim import robots
from robsim.motion import plan as steps
from robsim.motion import solve
from robsim.motion.path_suggest import _suggest

NAMES = ["PlanSettings", "PathPlan", "Suggestion", "plan_path", "spin_samples", "STATUSES", "STATUS_ORDER", "DRIVABLE",
         "reach_shortfall", "quick_settings", "suggest_spin_range", "clean_under_shifts", "sample_points",
         "candidate_shifts"]


@pytest.fixture(scope="module")
def irb2400():
    return robots.load("abb_irb2400_10")


def test_solve_keeps_its_names():
    assert set(NAMES) <= set(solve.__all__)
    assert all(callable(getattr(solve, n)) or n in ("STATUSES", "STATUS_ORDER", "DRIVABLE") for n in NAMES)
    assert solve.STATUS_ORDER["unreachable"] == 7 and solve.DRIVABLE == {"ok", "near_limit", "near_singular"}


def test_the_steps_compose_to_plan_path(irb2400):
    X = line_through_wrist_singularity(irb2400, n=30)
    cfg = solve.PlanSettings(smooth=False, suggest=False)
    plan = solve.plan_path(irb2400, X, X_FT=X_FT_TORCH, settings=cfg)
    sp = solve.spin_samples(-math.pi, math.pi, math.radians(10.0))
    g = steps._nodes(irb2400, X, X_FT_TORCH, sp, irb2400.home, cfg, None)
    assert g.Q.shape == (30, 8, 36, 6) and g.node_cost.shape == (30, 8, 36) and g.circular
    res = steps._search(g, np.zeros(29, dtype=bool), cfg)
    path = steps._chosen(g, res)
    assert res.cost == plan.cost and np.array_equal(path.q, plan.q) and np.array_equal(path.b_idx, plan.branch)
    assert len(path.pieces) == 1 and path.pieces[0].tolist() == list(range(30))
    status, reason = steps._statuses(irb2400, g, res, path, cfg, details=True)
    assert (status == "ok").all() and reason == [""] * 30 and plan.ok


def test_a_suggestion_with_collisions_is_replanned_as_plan_path_plans(irb2400):
    """With ``free``, _suggest verifies its spin range by _plan and _avoid_collisions: the plan_path
    of that range with ``free`` agrees (both ok), here with a free that allows every state."""
    X = line_through_wrist_singularity(irb2400, n=80)
    sp = np.zeros(1)
    calls: list[int] = []

    def free(q: np.ndarray) -> np.ndarray:
        calls.append(len(q))
        return np.ones(len(q), dtype=bool)

    plan = solve.plan_path(irb2400, X, X_FT=X_FT_TORCH, spins=sp, free=free,
                           settings=solve.PlanSettings(suggest=False))  # fmt: skip
    assert not plan.ok
    (sug,) = _suggest(irb2400, X, X_FT_TORCH, sp, irb2400.home, np.zeros(79, dtype=bool), solve.PlanSettings(),
                      plan, free)  # fmt: skip
    assert sug.verified and "spin_range" in sug.changes and calls
    lo, hi = np.radians(sug.changes["spin_range"])
    again = solve.plan_path(irb2400, X, X_FT=X_FT_TORCH, spin_range=(lo, hi), free=free)
    assert again.ok, again.report()
