"""Suggestions for a job whose plan is not safe: cell-file changes that make the failing paths ok,
each re-planned with the whole job before it is offered.

The candidates are a move of the part (as a work-object or a robot-base move) and a spin range
per path; the re-plans are counted (at most ``k + 2`` for k failing paths, never more than
:data:`MAX_REPLANS`), so the same cell gives the same suggestions. The order and the rules are
in ``docs/motion-planner.md`` in the repository. Moves in the cell file's mm, spins in degrees.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robsim import spatial
from robsim.motion.path_suggest import (
    _sorted_shifts,
    candidate_shifts,
    clean_under_shifts,
    quick_settings,
    sample_points,
    suggest_spin_range,
)
from robsim.motion.results import STATUS_ORDER, PlanSettings, Suggestion
from robsim.motion.solve import plan_path

__all__ = ["JobSuggestions", "suggest_job", "MAX_REPLANS"]

Replan = Callable[[Any, Callable[[int, Any], bool]], Any]
"""``replan(changed_cell, stop) -> SequencePlan``: the whole job planned again (see :func:`suggest_job`)."""

MAX_REPLANS = 5
"""Whole-job re-plans spent on verifying suggestions, at most."""

_MOVES_TRIED = 3  # screened moves re-planned for a path alone before giving up on moves for it
_COMMON_TRIED = 2  # screened moves for every path at once verified before the per-path search


@dataclass
class JobSuggestions:
    """Per-path suggestions (one list per planned path), the job-level ones, and the re-plans spent."""

    paths: list[list[Suggestion]]
    job: list[Suggestion] = field(default_factory=list)
    replans: int = 0


@dataclass
class _Outcome:
    worst: list[str]
    transitions: int
    stopped: bool  # the re-plan stopped early (a path got worse, or one was not ok where all had to be)


@dataclass
class _Candidate:
    changes: dict[str, Any]
    text: str


def _vector_text(t_mm: np.ndarray) -> str:
    return ", ".join(f"{t_mm[j]:+g} mm along world {'xyz'[j]}" for j in range(3) if abs(t_mm[j]) > 1e-6)


class _Search:
    """The candidates of one job, computed when first needed."""

    def __init__(self, cell: Any, seq: Any, paths: list[Any], settings: PlanSettings) -> None:
        self.cell, self.seq, self.paths, self.settings = cell, seq, paths, settings
        self.robot = cell.robot
        self.R_WB = np.asarray(cell.X_WB, dtype=np.float64)[:3, :3]
        self.quick = quick_settings(settings)
        self.failing = [k for k, p in enumerate(seq.plans) if not p.ok]
        self._shifts: np.ndarray | None = None
        self._clean: np.ndarray | None = None

    def _replans_ok(self, k: int, t_B: np.ndarray) -> bool:
        """Path k alone, every target moved by ``t_B`` (m, base), re-plans ok (no collisions)."""
        X = self.seq.targets[k]
        p = plan_path(self.robot, spatial.transl(t_B) @ X, X_FT=self.cell.X_FT, spins=self.paths[k].spins,
                      start=self.seq.starts[k], change_ok=np.zeros(max(len(X) - 1, 0), dtype=bool),
                      settings=self.quick)  # fmt: skip
        return p.ok

    def screen(self) -> tuple[np.ndarray, np.ndarray]:
        """Moves (C, 3) m in the base and which paths each leaves clean (C, n_paths), screened once."""
        if self._shifts is None:
            shifts = np.concatenate([candidate_shifts(self.robot, self.seq.targets[k], X_FT=self.cell.X_FT,
                                                      spins=self.paths[k].spins, axes=self.R_WB.T)
                                     for k in self.failing])  # fmt: skip
            shifts = _sorted_shifts(shifts)
            clean = np.stack([clean_under_shifts(self.robot, self.seq.targets[j], shifts, X_FT=self.cell.X_FT,
                                                 spins=self.paths[j].spins, settings=self.settings,
                                                 sample=sample_points(self.seq.plans[j].status))
                              for j in range(len(self.paths))], axis=1)  # fmt: skip
            ok_now = np.array([p.ok for p in self.seq.plans])
            keeps = clean[:, ok_now].all(axis=1)  # a move may not spoil a path that is ok now
            self._shifts, self._clean = shifts[keeps], clean[keeps]
        assert self._clean is not None
        return self._shifts, self._clean

    def common_moves(self) -> list[np.ndarray]:
        """The smallest screened moves that leave every path clean (verified directly: the whole-job
        re-plan stops at the first path that is not ok, so a miss costs little)."""
        shifts, clean = self.screen()
        return [shifts[c] for c in np.flatnonzero(clean.all(axis=1))[:_COMMON_TRIED]]

    def own_move(self, k: int) -> np.ndarray | None:
        """The smallest screened move that path k alone re-plans ok with, if any."""
        shifts, clean = self.screen()
        for c in np.flatnonzero(clean[:, k])[:_MOVES_TRIED]:
            if self._replans_ok(k, shifts[c]):
                return shifts[c]
        return None

    def spin(self, k: int) -> _Candidate | None:
        si = self.paths[k].spec_index
        if si is None:
            return None
        ps = self.cell.spec.paths[si]
        X = self.seq.targets[k]
        rng = suggest_spin_range(self.robot, X, X_FT=self.cell.X_FT, step_deg=ps.spin_step,
                                 current_deg=tuple(ps.spin_range), start=self.seq.starts[k],
                                 change_ok=np.zeros(max(len(X) - 1, 0), dtype=bool), settings=self.settings)  # fmt: skip
        if rng is None:
            return None
        return _Candidate({f"paths[{si}].spin_range": [rng[0], rng[1]]},
                          f"allow a spin about tool Z of {rng[0]:g}..{rng[1]:g} deg (paths[{si}].spin_range, now "
                          f"{ps.spin_range[0]:g}..{ps.spin_range[1]:g} deg)")  # fmt: skip

    def moves(self, t_B: np.ndarray) -> list[_Candidate]:
        """The move ``t_B`` (m, base) as a work-object move and as a robot-base move, in file units."""
        t_mm = np.round(self.R_WB @ t_B * 1000.0, 3) + 0.0
        uf = np.asarray(self.cell.spec.work_object.user_frame.xyz, dtype=np.float64) + t_mm
        base = np.asarray(self.cell.spec.robot.base.xyz, dtype=np.float64) - t_mm
        uf_l = [round(float(v), 3) + 0.0 for v in uf]
        base_l = [round(float(v), 3) + 0.0 for v in base]
        return [
            _Candidate({"work_object.user_frame.xyz": uf_l},
                       f"move the work object by {_vector_text(t_mm)}, to {uf_l} mm (work_object.user_frame.xyz)"),
            _Candidate({"robot.base.xyz": base_l},
                       f"move the robot base by {_vector_text(-t_mm)}, to {base_l} mm (robot.base.xyz)"),
        ]


def _merge(cands: list[_Candidate]) -> _Candidate | None:
    """One change from several (distinct keys only; at most one placement move)."""
    changes: dict[str, Any] = {}
    texts: list[str] = []
    for c in cands:
        moves = {k for k in changes if not k.endswith(".spin_range")}
        new_moves = {k for k in c.changes if not k.endswith(".spin_range")}
        if set(c.changes) & set(changes) or (moves and new_moves):
            continue
        changes.update(c.changes)
        texts.append(c.text)
    return _Candidate(changes, "; ".join(texts)) if len(texts) > 1 else None


class _Verifier:
    """Whole-job re-plans of candidates, cached and counted against the budget, and what they verified:
    per-path suggestions, the first verified change of each failing path and the job-level change."""

    def __init__(self, cell: Any, seq: Any, paths: list[Any], failing: list[int], replan: Replan, budget: int,
                 result: JobSuggestions) -> None:
        self.cell, self.seq, self.failing, self.replan = cell, seq, failing, replan
        self.budget, self.result = budget, result
        self.before = [p.worst for p in seq.plans]
        self.trans_before = len(seq.transition_problems)
        self.names = [p.name for p in paths]
        self.outcomes: dict[str, _Outcome] = {}
        self.job: list[_Candidate] = []
        self.fixed_by: dict[int, _Candidate] = {}  # the first verified change of each failing path

    def _outcome(self, c: _Candidate, all_or_nothing: bool, target: int | None) -> _Outcome | None:
        """The job re-planned with ``c`` (cached); None when the budget is spent. The re-plan stops
        at the first path that got worse, at path ``target`` when that is not ok, or with
        ``all_or_nothing`` at the first path not ok."""
        key = json.dumps(c.changes, sort_keys=True)
        if key not in self.outcomes:
            if self.result.replans >= self.budget:
                return None
            self.result.replans += 1
            fired: list[bool] = []
            before = self.before

            def worse(k: int, plan: Any) -> bool:
                must_be_ok = all_or_nothing or k == target
                if STATUS_ORDER[plan.worst] > STATUS_ORDER[before[k]] or (must_be_ok and not plan.ok):
                    fired.append(True)
                return bool(fired)

            seq2 = self.replan(self.cell.with_changes(c.changes), worse)
            worst = [p.worst for p in seq2.plans]
            worst += ["unreachable"] * (len(before) - len(worst))  # stopped early: not planned, not ok
            self.outcomes[key] = _Outcome(worst, len(seq2.transition_problems), bool(fired))
        return self.outcomes[key]

    def verify(self, c: _Candidate, *, all_or_nothing: bool = False, target: int | None = None) -> _Outcome | None:
        """Re-plan the whole job with ``c``; offer it to every failing path it fixes."""
        o = self._outcome(c, all_or_nothing, target)
        if o is None:
            return None
        res, seq, names = self.result, self.seq, self.names
        no_worse = not o.stopped and all(STATUS_ORDER[a] <= STATUS_ORDER[b]
                                         for a, b in zip(o.worst, self.before, strict=True))  # fmt: skip
        for j in self.failing:
            if o.worst[j] == "ok" and no_worse and o.transitions <= self.trans_before and \
                    all(s.changes != c.changes for s in res.paths[j]):
                res.paths[j].append(Suggestion(
                    f"{names[j]}: {seq.plans[j].cause()}. Fix: {c.text}; re-planned with it, all "
                    f"{len(seq.plans[j].status)} points of {names[j]} are ok and no other path is worse.",
                    dict(c.changes), True))  # fmt: skip
                self.fixed_by.setdefault(j, c)
        if not self.job and not o.stopped and all(w == "ok" for w in o.worst) and o.transitions == 0:
            self.job.append(c)
        return o


def suggest_job(cell: Any, seq: Any, paths: list[Any], *, settings: PlanSettings,
                replan: Replan, max_replans: int | None = None) -> JobSuggestions:
    """Verified suggestions for the failing paths of a planned job (see the module docstring).

    Parameters
    ----------
    cell : robsim.cell.Cell — the job's cell.
    seq : SequencePlan — its plan (``plans``, ``targets``, ``starts``, ``transition_problems``).
    paths : list of ProcessPath — the planned paths (``spec_index`` says which ``paths[i]``).
    settings : PlanSettings — the planner settings of the job (margins included).
    replan : callable — ``replan(changed_cell, stop) -> SequencePlan``: the whole job planned
        again (collisions and transitions, no timing), ``stop`` passed to ``plan_sequence``.
    max_replans : int, optional — the budget of ``replan`` calls (default ``k + 2`` for k
        failing paths, at most MAX_REPLANS).
    """
    search = _Search(cell, seq, paths, settings)
    failing = search.failing
    result = JobSuggestions(paths=[[] for _ in paths])
    if not failing:
        return result
    budget = min(len(failing) + 2, MAX_REPLANS) if max_replans is None else int(max_replans)
    v = _Verifier(cell, seq, paths, failing, replan, budget, result)
    _try_candidates(search, v)
    names = v.names
    if v.job:
        c = v.job[0]
        result.job.append(Suggestion(
            f"One change for every failing path ({', '.join(names[k] for k in failing)}): {c.text}; re-planned "
            "with it, every path is ok.", dict(c.changes), True))  # fmt: skip
    for k in failing:
        if not result.paths[k]:
            result.paths[k].append(Suggestion(
                f"{names[k]}: {seq.plans[k].cause()}. No spin range and no move of the part up to 300 mm along the "
                f"world axes (or by its reach shortfall) was verified to make it ok ({result.replans} whole-job "
                "re-plans); change the tool, the robot placement or the path.", {}, False))  # fmt: skip
    return result


def _try_candidates(search: _Search, v: _Verifier) -> None:
    """The candidates in the module docstring's order, each verified, until the budget is spent."""
    failing, paths = v.failing, v.result.paths
    for t_B in search.common_moves():
        v.verify(search.moves(t_B)[0], all_or_nothing=True)  # as a work-object move
        if v.job:
            break
    pending = [k for k in failing if not paths[k]]  # a common move fixes all or none
    spins = {k: search.spin(k) for k in pending}
    found = [c for c in (spins[k] for k in pending) if c is not None]
    if len(pending) > 1 and len(found) == len(pending):
        merged = _merge(found)
        if merged is not None:
            v.verify(merged)
    for k in pending:
        if paths[k]:
            continue
        spin = spins[k]
        if spin is not None and v.verify(spin, target=k) is None:
            break  # out of re-plans
        if paths[k]:
            continue
        own = search.own_move(k)  # only now: it re-plans the path alone
        for c in [] if own is None else search.moves(own):
            if paths[k] or v.verify(c, target=k) is None:
                break
    if not v.job and len(failing) > 1:
        merged = _merge([v.fixed_by[k] for k in failing if k in v.fixed_by])
        if merged is not None:
            v.verify(merged)
