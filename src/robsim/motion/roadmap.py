"""Collision-free joint-space transitions: the straight segment first, else a roadmap (lazy PRM).

A transition (approach, retract, a move between paths or to home) is first tried as the straight
joint-space segment, checked at the trajectory resolutions. When it collides, a probabilistic
roadmap of the cell answers: collision-free joint samples (deterministic seed) joined to their k
nearest neighbours, with each edge checked at the resolutions only when a search wants to use it
(lazy PRM: Bohlin and Kavraki, "Path planning using lazy PRM", ICRA 2000). The roadmap is built once
per collision world and reused by every query; the edge checks it has made are kept. A
:class:`RoadmapCache` owns the roadmaps (this module keeps a default one; a caller may pass its
own): each is dropped with its world. The path found by A* is then shortened (greedy shortcuts,
each again checked at the resolutions).

When no plan exists the result says which pair blocks the straight segment most often.
"""

from __future__ import annotations

import heapq
import math
import weakref
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robsim.collision import DEFAULT_JOINT_RESOLUTION, DEFAULT_TCP_RESOLUTION, CollisionWorld, densify
from robsim.errors import InputError
from robsim.spatial import FloatArray

__all__ = ["TransitionPlan", "Roadmap", "RoadmapCache", "plan_transition", "roadmap_for"]


@dataclass
class TransitionPlan:
    """Result of a transition query.

    Attributes
    ----------
    ok : bool
    waypoints : (M, n) rad
        Start, intermediate joint waypoints and goal (the motion is linear in joint space between
        them); empty (0, n) when ``ok`` is False.
    method : str
        "direct" (the straight segment is free), "roadmap" or "failed".
    blocked_by : (str, str) or None
        The pair most often in collision on the straight segment (None when it is free).
    reason : str
        One sentence for the report.
    """

    ok: bool
    waypoints: FloatArray
    method: str
    blocked_by: tuple[str, str] | None = None
    reason: str = ""
    edge_checks: int = 0

    def to_dict(self) -> dict[str, Any]:
        return {"ok": self.ok, "method": self.method, "waypoints": self.waypoints.tolist(),
                "blocked_by": None if self.blocked_by is None else list(self.blocked_by), "reason": self.reason}


def _van_der_corput(n: int) -> np.ndarray:
    """An order of 0..n-1 that visits coarse positions first (bisection order)."""
    if n <= 2:
        return np.arange(n)
    bits = max(1, math.ceil(math.log2(n)))
    i = np.arange(1 << bits)
    r = np.zeros_like(i)
    for b in range(bits):
        r |= ((i >> b) & 1) << (bits - 1 - b)
    return r[r < n]


@dataclass
class Roadmap:
    """A lazy probabilistic roadmap in joint space for one :class:`CollisionWorld`.

    Parameters
    ----------
    world : CollisionWorld
    n_nodes : int
        Free samples per growth step (more are added, up to ``max_nodes``, when a query fails).
    k : int
        Neighbours joined to each node.
    seed : int
        Seed of the sampler (the roadmap and every result are deterministic).
    tcp_resolution, joint_resolution : float
        Resolutions (m, rad) of every edge check.
    limits : (n, 2) rad, optional
        Sampling box; default the robot's joint limits, each clipped to one turn about zero.
    """

    world: CollisionWorld
    n_nodes: int = 300
    k: int = 10
    seed: int = 0
    tcp_resolution: float = DEFAULT_TCP_RESOLUTION
    joint_resolution: float = DEFAULT_JOINT_RESOLUTION
    max_nodes: int = 2400
    limits: FloatArray | None = None
    nodes: FloatArray = field(init=False, repr=False)
    edge_checks: int = field(init=False, default=0)

    def __post_init__(self) -> None:
        robot = self.world.robot
        lim = np.asarray(robot.joint_limits if self.limits is None else self.limits, dtype=np.float64)
        if lim.shape != (robot.dof, 2) or np.any(lim[:, 1] <= lim[:, 0]):
            raise InputError(f"roadmap limits must be ({robot.dof}, 2) with lower < upper, got shape {lim.shape}.")
        if self.limits is None:
            lim = np.stack([np.maximum(lim[:, 0], -math.pi), np.minimum(lim[:, 1], math.pi)], axis=1)
        self.limits = lim
        self._rng = np.random.default_rng(self.seed)
        self.nodes = np.zeros((0, robot.dof))
        self._adj: dict[int, set[int]] = {}
        self._edge_ok: dict[tuple[int, int], bool] = {}
        self._grow()

    # ------------------------------------------------------------------ construction

    def _grow(self) -> None:
        """Add ``n_nodes`` free samples and join every node to its k nearest neighbours."""
        from scipy.spatial import cKDTree

        n = self.world.robot.dof
        assert self.limits is not None  # set in __post_init__
        lo, hi = self.limits[:, 0], self.limits[:, 1]
        new: list[FloatArray] = []
        count = 0
        for _ in range(20):
            cand = lo + (hi - lo) * self._rng.random((2 * self.n_nodes, n))
            ok = self.world.robot.within_limits(cand) & self.world.is_free(cand)
            new.append(cand[ok])
            count += int(ok.sum())
            if count >= self.n_nodes:
                break
        add = np.concatenate(new)[: self.n_nodes] if new else np.zeros((0, n))
        self.nodes = np.concatenate([self.nodes, add])
        tree = cKDTree(self.nodes)
        kk = min(self.k + 1, len(self.nodes))
        _, nb = tree.query(self.nodes, k=kk)
        nb = np.asarray(nb).reshape(len(self.nodes), kk)
        for i in range(len(self.nodes)):
            for j in nb[i, 1:].tolist():
                if j != i:
                    self._adj.setdefault(i, set()).add(j)
                    self._adj.setdefault(j, set()).add(i)

    # ------------------------------------------------------------------ checks

    def segment_free(self, qa: FloatArray, qb: FloatArray) -> bool:
        """Whether the straight joint segment qa -> qb is free at the resolutions (early exit)."""
        self.edge_checks += 1
        qd, _, _ = densify(self.world.robot, np.stack([qa, qb]), X_FT=self.world.X_FT,
                           tcp_resolution=self.tcp_resolution, joint_resolution=self.joint_resolution)
        order = _van_der_corput(len(qd))
        for c in range(0, len(order), 64):
            if not np.all(self.world.is_free(qd[order[c:c + 64]])):
                return False
        return True

    def _edge(self, i: int, j: int, pts: FloatArray) -> bool:
        key = (min(i, j), max(i, j))
        ok = self._edge_ok.get(key)
        if ok is None:
            ok = self.segment_free(pts[i], pts[j])
            if key[0] < len(self.nodes) and key[1] < len(self.nodes):
                self._edge_ok[key] = ok
        return ok

    # ------------------------------------------------------------------ query

    def query(self, q_start: ArrayLike, q_goal: ArrayLike) -> FloatArray | None:
        """A free joint path start -> goal through the roadmap ((M, n) rad), or None."""
        from scipy.spatial import cKDTree

        qs, qg = np.asarray(q_start, dtype=np.float64), np.asarray(q_goal, dtype=np.float64)
        while True:
            N = len(self.nodes)
            pts = np.concatenate([self.nodes, qs[None], qg[None]])
            S, G = N, N + 1
            tree = cKDTree(self.nodes)
            kk = min(self.k, N)
            extra: dict[int, set[int]] = {S: set(), G: set()}
            for t, q in ((S, qs), (G, qg)):
                _, nb = tree.query(q, k=kk)
                extra[t] = {int(j) for j in np.atleast_1d(nb)}
            tmp_ok: dict[tuple[int, int], bool] = {}
            path = self._search(pts, S, G, extra, tmp_ok)
            if path is not None:
                return pts[path]
            if N >= self.max_nodes:
                return None
            self._grow()

    def _search(self, pts: FloatArray, S: int, G: int, extra: dict[int, set[int]],
                tmp_ok: dict[tuple[int, int], bool]) -> list[int] | None:
        """Lazy A*: search, check the path's unchecked edges, drop bad ones, repeat."""
        bad: set[tuple[int, int]] = {k for k, v in self._edge_ok.items() if not v}
        while True:
            path = self._astar(pts, S, G, extra, bad)
            if path is None:
                return None
            for a, b in zip(path[:-1], path[1:], strict=True):
                key = (min(a, b), max(a, b))
                if key in self._edge_ok:
                    ok = self._edge_ok[key]
                elif key in tmp_ok:
                    ok = tmp_ok[key]
                else:
                    ok = self._edge(a, b, pts)
                    tmp_ok[key] = ok
                if not ok:
                    bad.add(key)
                    break
            else:
                return path

    def _astar(self, pts: FloatArray, S: int, G: int, extra: dict[int, set[int]],
               bad: set[tuple[int, int]]) -> list[int] | None:
        def neighbours(u: int) -> set[int]:
            out = set(self._adj.get(u, set())) if u < len(self.nodes) else set(extra.get(u, set()))
            for t, nb in extra.items():
                if u in nb:
                    out.add(t)
            return out

        goal = pts[G]
        dist = {S: 0.0}
        prev: dict[int, int] = {}
        heap = [(float(np.linalg.norm(pts[S] - goal)), 0.0, S)]
        done: set[int] = set()
        while heap:
            _, g, u = heapq.heappop(heap)
            if u in done:
                continue
            if u == G:
                path = [G]
                while path[-1] != S:
                    path.append(prev[path[-1]])
                return path[::-1]
            done.add(u)
            for v in sorted(neighbours(u)):
                if (min(u, v), max(u, v)) in bad or v in done:
                    continue
                nd = g + float(np.linalg.norm(pts[u] - pts[v]))
                if nd < dist.get(v, math.inf):
                    dist[v] = nd
                    prev[v] = u
                    heapq.heappush(heap, (nd + float(np.linalg.norm(pts[v] - goal)), nd, v))
        return None

    def shortcut(self, path: FloatArray) -> FloatArray:
        """Greedy shortcuts: from each kept waypoint jump to the farthest one reachable in a line."""
        keep = [0]
        i = 0
        M = len(path)
        while i < M - 1:
            j = M - 1
            while j > i + 1 and not self.segment_free(path[i], path[j]):
                j -= 1
            keep.append(j)
            i = j
        return path[keep]


class RoadmapCache:
    """The roadmaps of collision worlds, one per world, built on first use and dropped with the world.

    A cached roadmap holds its world through a weak proxy, so the cache alone keeps no world alive.
    """

    def __init__(self) -> None:
        self._maps: weakref.WeakKeyDictionary[CollisionWorld, Roadmap] = weakref.WeakKeyDictionary()

    def get(self, world: CollisionWorld, **kwargs: Any) -> Roadmap:
        """The roadmap of ``world`` (``kwargs`` go to :class:`Roadmap` when it is built)."""
        rm = self._maps.get(world)
        if rm is None:
            rm = Roadmap(weakref.proxy(world), **kwargs)
            self._maps[world] = rm
        return rm

    def __len__(self) -> int:
        return len(self._maps)


_ROADMAPS = RoadmapCache()


def roadmap_for(world: CollisionWorld, *, cache: RoadmapCache | None = None, **kwargs: Any) -> Roadmap:
    """The roadmap of ``world`` in ``cache`` (default: this module's), built on first use and reused
    afterwards (``kwargs`` on first use)."""
    return (_ROADMAPS if cache is None else cache).get(world, **kwargs)


def plan_transition(world: CollisionWorld, q_start: ArrayLike, q_goal: ArrayLike, *, roadmap: Roadmap | None = None,
                    cache: RoadmapCache | None = None, tcp_resolution: float = DEFAULT_TCP_RESOLUTION,
                    joint_resolution: float = DEFAULT_JOINT_RESOLUTION) -> TransitionPlan:
    """A collision-free joint motion from ``q_start`` to ``q_goal`` ((n,) rad each).

    The straight joint segment when it is free at the resolutions; else a roadmap path (the
    world's roadmap in ``cache``, default this module's, unless one is given), shortened. Failures
    are results naming the pair that blocks the straight segment most often.
    """
    n = world.robot.dof
    qs = np.asarray(q_start, dtype=np.float64).reshape(-1)
    qg = np.asarray(q_goal, dtype=np.float64).reshape(-1)
    if qs.shape != (n,) or qg.shape != (n,) or not (np.all(np.isfinite(qs)) and np.all(np.isfinite(qg))):
        raise InputError(f"transition start and goal must be {n} finite joint values each.")
    empty = np.zeros((0, n))
    free, hits = world.motion_free(np.stack([qs, qg]), tcp_resolution=tcp_resolution, joint_resolution=joint_resolution)
    if free:
        return TransitionPlan(True, np.stack([qs, qg]), "direct", reason="the straight joint motion is free")
    blocker = max(sorted(hits), key=lambda p: hits[p])
    for name, q in (("start", qs), ("goal", qg)):
        res = world.check(q, warn_distance=0.0)
        if res.in_collision[0]:
            a, b, depth = res.collisions(0)[0]
            return TransitionPlan(False, empty, "failed", (a, b),
                                  f"the {name} configuration is in collision: {a} with {b} by {depth * 1e3:.1f} mm", 0)
    rm = roadmap if roadmap is not None else roadmap_for(world, cache=cache, tcp_resolution=tcp_resolution,
                                                         joint_resolution=joint_resolution)
    before = rm.edge_checks
    path = rm.query(qs, qg)
    if path is None:
        return TransitionPlan(False, empty, "failed", blocker,
                              f"no collision-free transition found; {blocker[0]} against {blocker[1]} blocks the direct motion",
                              rm.edge_checks - before)
    path = rm.shortcut(path)
    return TransitionPlan(True, path, "roadmap", blocker,
                          f"the direct motion is blocked by {blocker[0]} against {blocker[1]}; planned around it",
                          rm.edge_checks - before)
