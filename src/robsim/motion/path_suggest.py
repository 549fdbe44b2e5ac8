"""Suggestions for one path: a spin range, else a shift of the targets, each re-planned before it
is offered; and the cheap screens the job-level suggestions (:mod:`robsim.motion.suggest`) share.

Shifts are translations of every target in the robot base (m inside; the suggestion's
``shift_mm`` in mm); spin ranges are in degrees, on the path's spin step.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from robsim import spatial
from robsim.cell import spin_samples
from robsim.motion.dp import _TWO_PI
from robsim.motion.nodes import _joint_space, _node_features, _rz, _wrist_offset
from robsim.motion.plan import COLLISION_ROUNDS, _avoid_collisions, _plan
from robsim.motion.reasons import reach_shortfall
from robsim.motion.results import PathPlan, PlanSettings, Suggestion
from robsim.spatial import FloatArray

if TYPE_CHECKING:
    from robsim.robots.base import Robot

__all__ = ["quick_settings", "suggest_spin_range", "clean_under_shifts", "sample_points", "candidate_shifts"]


def quick_settings(cfg: PlanSettings) -> PlanSettings:
    """The settings of a feasibility re-plan: no smoothing and no suggestions (the statuses are the same)."""
    import dataclasses

    return dataclasses.replace(cfg, smooth=False, suggest=False)


def suggest_spin_range(
    robot: Robot, X_BT: FloatArray, *, X_FT: FloatArray, step_deg: float, current_deg: tuple[float, float],
    start: FloatArray, change_ok: NDArray[np.bool_], settings: PlanSettings,
) -> tuple[float, float] | None:  # fmt: skip
    """A spin range ``(lo, hi)`` in deg, on the path's spin step, with which the path re-plans ok.

    Plans the path with the full circle; when that is ok, tries the range the plan used (rounded
    out to the step), one step wider, and the full circle, and returns the first that re-plans ok.
    None when the current range is already the full circle or the full circle does not help.
    """
    if current_deg[1] - current_deg[0] >= 360.0 - 1e-9:
        return None
    step = float(step_deg)
    quick = quick_settings(settings)

    def ok(lo: float, hi: float) -> PathPlan:
        return _plan(robot, X_BT, X_FT, spin_samples(math.radians(lo), math.radians(hi), math.radians(step)), start,
                     change_ok, quick, details=False)  # fmt: skip

    full = ok(-180.0, 180.0)
    if not full.ok:
        return None
    used = np.degrees(np.unwrap(full.spin))
    lo, hi = math.floor(used.min() / step - 1e-9) * step, math.ceil(used.max() / step + 1e-9) * step
    turn = 360.0 * round(0.5 * (lo + hi) / 360.0)  # the centre of the range within +-180 deg
    lo, hi = lo - turn, hi - turn
    for a, b in ((lo, hi), (lo - step, hi + step)):
        if b - a >= 360.0 - 1e-9:
            break
        if ok(a, b).ok:
            return float(round(a, 6)), float(round(b, 6))
    return -180.0, 180.0


def clean_under_shifts(
    robot: Robot, X_BT: FloatArray, shifts: FloatArray, *, X_FT: FloatArray, spins: FloatArray,
    settings: PlanSettings, sample: NDArray[np.int64],
) -> NDArray[np.bool_]:  # fmt: skip
    """Cheap screen of target shifts: ``(C,)`` True where, with every target moved by ``shifts[c]``
    (m, base frame), each sampled point has a node that is usable and outside the margins in one
    common branch. No DP, no edges: a necessary condition for the path to re-plan ok.

    X_BT : (N, 4, 4) TCP targets; shifts : (C, 3); spins : (S,) rad; sample : indices of the points
    to test.
    """
    js = _joint_space(robot)
    d_wc = _wrist_offset(robot) if robot.dof >= 6 else 0.0
    X = np.asarray(X_BT, dtype=np.float64)[sample]  # (m, 4, 4)
    C, m, S = len(shifts), len(sample), len(spins)
    Xs = np.broadcast_to(X, (C, m, 4, 4)).copy()
    Xs[..., :3, 3] += np.asarray(shifts, dtype=np.float64)[:, None, :]
    X_BF = Xs[:, :, None] @ _rz(np.asarray(spins, dtype=np.float64)) @ spatial.invert(X_FT)  # (C, m, S, 4, 4)
    Qn = np.asarray(robot.ik(X_BF.reshape(C * m, S, 4, 4)), dtype=np.float64)  # (C m, S, B, n)
    f, u, _, _, _, _, inside = _node_features(Qn, X_BF.reshape(C * m, S, 4, 4), js, d_wc, settings)
    good = (u & ~inside).reshape(C, m, S, -1).any(axis=2)  # (C, m, B)
    return good.all(axis=1).any(axis=1)


def sample_points(status: NDArray[np.str_], k: int = 32) -> NDArray[np.int64]:
    """Up to ``k`` point indices for :func:`clean_under_shifts`: half spread over the bad points,
    the rest over the whole path."""
    N = len(status)
    bad = np.flatnonzero(status != "ok")
    pick = [np.linspace(0, N - 1, min(N, k - min(bad.size, k // 2))).round().astype(np.int64)]
    if bad.size:
        pick.append(bad[np.linspace(0, bad.size - 1, min(bad.size, k // 2)).round().astype(np.int64)])
    return np.unique(np.concatenate(pick))


def candidate_shifts(
    robot: Robot, X_BT: FloatArray, *, X_FT: FloatArray, spins: FloatArray, axes: FloatArray,
    steps: tuple[float, ...] = (0.05, 0.1, 0.2, 0.3),
) -> FloatArray:  # fmt: skip
    """Translations of the targets (m, base frame) worth screening, smallest first: along ``axes``
    (3, 3), each column a direction in the base (the world axes), both ways, by ``steps`` (m);
    and, when points are out of reach, horizontally (in the plane of the first two axes, as a part
    is moved on its table) toward the reach far enough to cover the largest shortfall plus 100 and
    200 mm (rounded to 10 mm along ``axes``; a move just to the edge of the reach leaves the arm
    stretched there)."""
    axes = np.asarray(axes, dtype=np.float64)
    cand = [sign * d * axes[:, j] for d in steps for j in range(3) for sign in (1.0, -1.0)]
    e, u = reach_shortfall(robot, X_BT, X_FT=X_FT, spins=spins)
    if np.any(e > 0):
        k = int(np.nanargmax(e))
        h = u[k] - (u[k] @ axes[:, 2]) * axes[:, 2]
        nh = float(np.linalg.norm(h))
        if nh > 0.3:  # a horizontal move does most of the work
            for extra in (0.1, 0.2):
                t = h / nh * (e[k] + extra) / nh  # its component along u covers the shortfall
                cand.append(axes @ (np.round(axes.T @ t / 0.01) * 0.01))
    return _sorted_shifts(np.asarray(cand))


def _sorted_shifts(shifts: FloatArray) -> FloatArray:
    out = np.unique(np.round(np.asarray(shifts, dtype=np.float64).reshape(-1, 3) * 1e6) / 1e6, axis=0) + 0.0
    return out[np.argsort(np.linalg.norm(out, axis=1), kind="stable")]


def _suggest(
    robot: Robot, X: FloatArray, X_FT: FloatArray, sp: FloatArray, q_start: FloatArray, change_ok: NDArray[np.bool_],
    cfg: PlanSettings, plan: PathPlan, free: Any,
) -> list[Suggestion]:  # fmt: skip
    """Path-level suggestions for :func:`plan_path`: a spin range, else a shift of the targets along
    the base axes, each re-planned (with ``free`` when given) before it is offered."""
    cause = plan.cause()
    N = len(X)
    step = math.degrees(float(np.min(np.diff(sp)))) if sp.size > 1 else 10.0
    current = (math.degrees(float(sp.min())), math.degrees(float(sp.max())))
    if sp.size > 1 and sp[-1] - sp[0] + np.min(np.diff(sp)) >= _TWO_PI - 1e-9:
        current = (-180.0, 180.0)
    quick = quick_settings(cfg)

    def replans_ok(X_try: FloatArray, spins: FloatArray) -> bool:
        if free is None:
            return _plan(robot, X_try, X_FT, spins, q_start, change_ok, quick, details=False).ok
        # as plan_path(..., settings=quick, free=free) plans it
        first = _plan(robot, X_try, X_FT, spins, q_start, change_ok, quick)
        return _avoid_collisions(robot, X_try, X_FT, spins, q_start, change_ok, quick, first, free,
                                 COLLISION_ROUNDS).ok

    rng = suggest_spin_range(robot, X, X_FT=X_FT, step_deg=step, current_deg=current, start=q_start,
                             change_ok=change_ok, settings=cfg)  # fmt: skip
    # suggest_spin_range re-planned it already; with collisions it is planned once more with them
    if rng is not None and (free is None or replans_ok(
            X, spin_samples(math.radians(rng[0]), math.radians(rng[1]), math.radians(step)))):
        return [Suggestion(f"{cause}. Allow a spin about tool Z of {rng[0]:g}..{rng[1]:g} deg (now {current[0]:g}.."
                           f"{current[1]:g} deg): re-planned, all {N} points are then ok.",
                           {"spin_range": [rng[0], rng[1]]}, True)]  # fmt: skip
    shifts = candidate_shifts(robot, X, X_FT=X_FT, spins=sp, axes=np.eye(3))
    shifts = shifts[clean_under_shifts(robot, X, shifts, X_FT=X_FT, spins=sp, settings=cfg,
                                       sample=sample_points(plan.status))]  # fmt: skip
    for t in shifts[:3]:
        if replans_ok(spatial.transl(t) @ X, sp):
            mm = [round(float(v) * 1000.0, 3) for v in t]
            return [Suggestion(f"{cause}. Shift every target by [{mm[0]:g}, {mm[1]:g}, {mm[2]:g}] mm in the robot "
                               f"base (move the work object or the robot): re-planned, all {N} points are then ok.",
                               {"shift_mm": mm}, True)]  # fmt: skip
    return [Suggestion(f"{cause}. No spin range and no shift of the targets up to 300 mm along the base axes makes "
                       "the path ok; change the tool, the robot placement or the path.")]  # fmt: skip
