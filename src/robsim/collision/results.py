"""Collision results: the state of a batch of joint states and the check of a whole trajectory.

Clearances are distances minus the pair's safety margin, metres: negative is a collision (its
magnitude the penetration depth), below the warning distance a near miss.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robsim.spatial import FloatArray

__all__ = ["CheckResult", "Event", "TrajectoryCheck"]


@dataclass
class CheckResult:
    """Collision state of a batch of N joint states.

    Attributes
    ----------
    pairs : list of (str, str)
        The P checked pairs (body, object), in a fixed order.
    clearance : (N, P) float
        Distance minus the pair's safety margin, m. Negative: in collision, the value is minus the
        penetration depth. Exact where below ``band``; at or above it a lower bound. ``inf`` where
        the pair is not checked in that state (the tool tip working the workpiece).
    band : float
        The distance (m) below which clearances are exact (the near-miss threshold of the query).
    """

    pairs: list[tuple[str, str]]
    clearance: FloatArray
    band: float

    @property
    def in_collision(self) -> np.ndarray:
        """(N,) bool: any pair in collision."""
        return np.any(self.clearance < 0.0, axis=1)

    @property
    def min_clearance(self) -> FloatArray:
        """(N,) the smallest clearance over all pairs (m; exact below ``band``)."""
        return np.min(self.clearance, axis=1) if self.clearance.shape[1] else np.full(len(self.clearance), np.inf)

    def collisions(self, i: int) -> list[tuple[str, str, float]]:
        """Colliding pairs of state ``i`` with their penetration depth (m), deepest first."""
        c = self.clearance[i]
        idx = np.flatnonzero(c < 0.0)
        return [(*self.pairs[k], float(-c[k])) for k in idx[np.argsort(c[idx])]]

    def near_misses(self, i: int, warn_distance: float | None = None) -> list[tuple[str, str, float]]:
        """Pairs of state ``i`` closer than ``warn_distance`` (default ``band``) without colliding."""
        w = self.band if warn_distance is None else warn_distance
        c = self.clearance[i]
        idx = np.flatnonzero((c >= 0.0) & (c < w))
        return [(*self.pairs[k], float(c[k])) for k in idx[np.argsort(c[idx])]]


def _num(x: float) -> float | None:
    return None if not math.isfinite(x) else float(x)


@dataclass
class Event:
    """A collision or near miss along a trajectory (one run of consecutive checked states).

    ``t`` is the time of the deepest (or closest) state, ``t_start``/``t_end`` the run; ``sample``
    the index of the trajectory sample at or before the start of the run; ``instruction`` that
    sample's instruction index when the trajectory carries them; ``value_m`` the largest
    penetration depth (collision) or the smallest clearance (near miss) of the run.
    """

    kind: str
    pair: tuple[str, str]
    t: float
    t_start: float
    t_end: float
    sample: int
    instruction: int | None
    value_m: float

    def to_dict(self) -> dict[str, Any]:
        key = "depth_m" if self.kind == "collision" else "distance_m"
        return {"kind": self.kind, "pair": list(self.pair), "t": self.t, "t_start": self.t_start, "t_end": self.t_end,
                "sample": self.sample, "instruction": self.instruction, key: self.value_m}


@dataclass
class TrajectoryCheck:
    """Collision check of a whole trajectory.

    Attributes
    ----------
    ok : bool
        No collision anywhere (near misses allowed).
    min_clearance_m : float
        Smallest clearance over all pairs and the whole motion (m); ``inf`` when nothing is checked.
    pair_clearance : dict
        ``"body|object" -> min clearance (m)`` per checked pair: exact below ``exact_below`` of
        the check, a lower bound above it.
    events : list of Event
        Collisions then near misses, each in time order.
    states_checked : int
        Number of states checked (samples and sub-samples).
    warn_distance : float
    colliding_samples : (N,) bool
        Trajectory samples from which the motion to the next sample collides somewhere.
    colliding_objects : dict
        ``sample index -> sorted names`` of the links, tool and obstacles in collision on that
        stretch (what a viewer colours red at that time).
    sample_clearance : (N,) float
        Smallest clearance (m) between the robot or tool and the workpiece or fixtures on the
        stretch from each sample to the next (its checked states): exact below ``warn_distance``,
        a lower bound at or above it; ``inf`` where no such pair is checked.
    """

    ok: bool
    min_clearance_m: float
    pair_clearance: dict[str, float]
    events: list[Event]
    states_checked: int
    warn_distance: float
    colliding_samples: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0, dtype=bool))
    colliding_objects: dict[int, list[str]] = field(repr=False, default_factory=dict)
    sample_clearance: FloatArray = field(repr=False, default_factory=lambda: np.zeros(0))

    @property
    def collisions(self) -> list[Event]:
        return [e for e in self.events if e.kind == "collision"]

    @property
    def near_misses(self) -> list[Event]:
        return [e for e in self.events if e.kind == "near_miss"]

    @property
    def first_collision(self) -> Event | None:
        """The earliest collision event, or None."""
        c = self.collisions
        return min(c, key=lambda e: e.t_start) if c else None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (infinite distances as null)."""
        fc = self.first_collision
        return {
            "ok": self.ok,
            "min_clearance_m": _num(self.min_clearance_m),
            "warn_distance_m": self.warn_distance,
            "states_checked": self.states_checked,
            "first_collision": None if fc is None else fc.to_dict(),
            "collisions": [e.to_dict() for e in self.collisions],
            "near_misses": [e.to_dict() for e in self.near_misses],
            "pair_clearance_m": {k: _num(v) for k, v in self.pair_clearance.items()},
            "colliding_objects": {str(k): v for k, v in sorted(self.colliding_objects.items())},
        }

    @classmethod
    def from_states(cls, pairs: list[tuple[str, str]], C: FloatArray, pair_min: FloatArray, t: FloatArray,
                    seg: np.ndarray, instruction: np.ndarray | None, n_samples: int, n_self_pairs: int,
                    band: float) -> TrajectoryCheck:
        """The check of a trajectory from the clearances of its checked states.

        Parameters
        ----------
        pairs : the P checked pairs, the ``n_self_pairs`` self pairs first, then the obstacle pairs.
        C : (M, P) clearances of the M checked states, m (exact below ``band``).
        pair_min : (P,) the smallest clearance of each pair over the motion, m.
        t : (M,) s, the time of each checked state; seg : (M,) int, the sample at or before it.
        instruction : (n_samples,) int, optional — the instruction index of every sample.
        band : float — the near-miss threshold, m.
        """
        events: list[Event] = []
        for kind, mask_all in (("collision", C < 0.0), ("near_miss", (C >= 0.0) & (C < band))):
            for k in range(len(pairs)):
                for a, b in _runs(mask_all[:, k]):
                    i = a + int(np.argmin(C[a:b, k]))
                    val = float(-C[i, k] if kind == "collision" else C[i, k])
                    events.append(Event(kind, pairs[k], float(t[i]), float(t[a]), float(t[b - 1]), int(seg[a]),
                                        None if instruction is None else int(instruction[seg[a]]), val))
        events.sort(key=lambda e: (e.kind != "collision", e.t_start, e.pair))
        colliding = np.zeros(n_samples, dtype=bool)
        hit = np.any(C < 0.0, axis=1)
        colliding[np.unique(seg[hit])] = True
        objects: dict[int, set[str]] = {}
        for i, k in zip(*np.nonzero(C < 0.0), strict=True):
            objects.setdefault(int(seg[i]), set()).update(pairs[k])
        total = float(pair_min.min()) if len(pair_min) else math.inf
        obs = C[:, n_self_pairs:]
        per_sample = np.full(n_samples, np.inf)
        if obs.shape[1]:
            np.minimum.at(per_sample, seg, obs.min(axis=1))
        return cls(
            ok=not bool(hit.any()),
            min_clearance_m=total,
            pair_clearance={f"{a}|{b}": float(v) for (a, b), v in zip(pairs, pair_min, strict=True)},
            events=events,
            states_checked=len(C),
            warn_distance=band,
            colliding_samples=colliding,
            colliding_objects={k: sorted(v) for k, v in objects.items()},
            sample_clearance=per_sample,
        )


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, end) index runs of True in a 1-D mask."""
    if not mask.any():
        return []
    d = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(d == 1).tolist(), np.flatnonzero(d == -1).tolist(), strict=True))
