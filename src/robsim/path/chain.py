"""Chaining: a selection of edges becomes continuous paths whose ends meet within a tolerance.

Order and direction are found from the edge ends; a node where more than two selected edges meet
ends the paths there, and gaps larger than the tolerance split the selection. Each result says so
in its messages.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robsim.cad.workpiece import Workpiece
from robsim.errors import InputError
from robsim.path import curves
from robsim.spatial import FloatArray

__all__ = ["Segment", "Chain", "chain_edges"]


@dataclass(frozen=True)
class Segment:
    """A piece of one edge travelled from parameter ``ua`` to ``ub`` (``ub < ua`` runs backwards)."""

    edge: int
    ua: float
    ub: float

    @property
    def forward(self) -> bool:
        return self.ub >= self.ua

    def reversed(self) -> Segment:
        return Segment(self.edge, self.ub, self.ua)


@dataclass
class Chain:
    """Segments in order of travel; ``closed`` when the last one ends where the first begins."""

    segments: list[Segment]
    closed: bool
    messages: list[str] = field(default_factory=list)

    @property
    def edges(self) -> list[int]:
        return [s.edge for s in self.segments]

    def reversed(self) -> Chain:
        return Chain([s.reversed() for s in reversed(self.segments)], self.closed, list(self.messages))


def _ends(wp: Workpiece, seg: Segment) -> tuple[FloatArray, FloatArray]:
    e = wp.edges[seg.edge]
    a = e.start if seg.ua == e.u0 else (e.end if seg.ua == e.u1 else curves.points(e, [seg.ua])[0])
    b = e.end if seg.ub == e.u1 else (e.start if seg.ub == e.u0 else curves.points(e, [seg.ub])[0])
    return a, b


def _nearest_on_edge(wp: Workpiece, eid: int, p: FloatArray, n: int = 2001) -> tuple[float, float]:
    """(parameter, distance) of the point of an edge nearest to p (dense search, then golden polish)."""
    e = wp.edges[eid]
    u = np.linspace(e.u0, e.u1, n)
    d = np.linalg.norm(curves.points(e, u) - p, axis=1)
    k = int(np.argmin(d))
    lo, hi = u[max(k - 1, 0)], u[min(k + 1, n - 1)]
    g = (np.sqrt(5) - 1) / 2
    for _ in range(40):
        a, b = hi - g * (hi - lo), lo + g * (hi - lo)
        da, db = (np.linalg.norm(curves.points(e, [x])[0] - p) for x in (a, b))
        if da < db:
            hi = b
        else:
            lo = a
    um = 0.5 * (lo + hi)
    dm = float(np.linalg.norm(curves.points(e, [um])[0] - p))
    if dm > d[k]:
        return float(u[k]), float(d[k])
    return float(um), dm


def chain_edges(
    wp: Workpiece,
    ids: Sequence[int],
    *,
    tol: float = 1e-5,
    start: ArrayLike | None = None,
    reverse: bool = False,
    prefer: Mapping[int, bool] | None = None,
) -> list[Chain]:
    """Chain edges into continuous paths.

    Parameters
    ----------
    wp : Workpiece
    ids : edge ids (order and direction do not matter; duplicates are ignored)
    tol : float
        Distance in metres within which two edge ends are the same point.
    start : (3,) float, optional
        Point (metres, the workpiece frame K) to start from: an open path starts at its end nearest
        to it, a closed loop at its point nearest to it (an edge is split there if needed).
    reverse : bool
        Travel every path the other way (applied before ``start`` picks the end of an open path).
    prefer : mapping edge id -> bool, optional
        Preferred sense of travel (True: against the edge's own direction), e.g. from a face loop;
        the default runs the lowest-id edge of each path in its own direction.

    Returns
    -------
    list of Chain, ordered by their lowest edge id; each carries messages on splits and gaps.
    """
    if not (isinstance(tol, (int, float)) and np.isfinite(tol) and tol > 0):
        raise InputError(f"chaining tolerance tol={tol!r} must be a positive finite number of metres")
    ids = list(dict.fromkeys(int(wp.edge(i).id) for i in ids))
    if not ids:
        raise InputError("the selection is empty: there are no edges to chain")
    starts = np.array([wp.edges[i].start for i in ids])
    ends = np.array([wp.edges[i].end for i in ids])
    pts = np.vstack([starts, ends])
    node = _nodes(pts, tol)
    n = len(ids)
    raw, degree = _trails(node[:n], node[n:])
    chains = [_oriented(wp, ids, path, closed, prefer, reverse) for path, closed in raw]
    if start is not None:
        p = np.asarray(start, dtype=float).reshape(-1)
        if p.shape != (3,) or not np.isfinite(p).all():
            raise InputError(f"start point {start!r} must be three finite numbers (metres)")
        chains = [_start_at(wp, ch, p, tol) for ch in chains]

    chains.sort(key=lambda c: min(c.edges))
    if len(chains) > 1:
        msg = (
            f"the {n} selected edges form {len(chains)} separate paths "
            f"(ends farther apart than tol={tol * 1e3:.4g} mm, or more than two edges meeting at a point)"
        )
        branch = [v for v, d in degree.items() if d > 2]
        if branch:
            p = pts[branch[0]] * 1e3
            msg += f"; {len(branch)} branch point(s), e.g. at ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) mm"
        for c in chains:
            c.messages.append(msg)
        logging.getLogger("robsim.path").info(msg)
    return chains


def _nodes(pts: FloatArray, tol: float) -> NDArray[np.int64]:
    """The node of every edge end ``pts (2n, 3)``: ends within ``tol`` (m) are one node (union-find
    on the pairs within tol); a node is named by its lowest end index."""
    from scipy.spatial import cKDTree

    parent = np.arange(len(pts))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return int(i)

    for a, b in sorted(cKDTree(pts).query_pairs(tol)):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    return np.array([find(i) for i in range(len(pts))])


def _trails(na: NDArray[np.int64], nb: NDArray[np.int64]) -> tuple[list[tuple[list[tuple[int, bool]], bool]],
                                                                  dict[int, int]]:
    """Edges k (from node ``na[k]`` to ``nb[k]``) walked into trails: ``[(k, forward), ...]`` and
    whether each is closed; and the degree of every node. Open trails start at nodes of degree != 2;
    self-loops (closed single edges) stand alone; what is left forms cycles through nodes of degree 2."""
    n = len(na)
    incident: dict[int, list[int]] = {}
    for k in range(n):
        incident.setdefault(int(na[k]), []).append(k)
        incident.setdefault(int(nb[k]), []).append(k)
    degree = {v: len(ks) for v, ks in incident.items()}
    used = np.zeros(n, dtype=bool)
    raw: list[tuple[list[tuple[int, bool]], bool]] = []  # [(k, forward)], closed

    def walk(k: int, fwd: bool) -> list[tuple[int, bool]]:
        path = [(k, fwd)]
        used[k] = True
        v = int(nb[k] if fwd else na[k])
        while degree[v] == 2:
            nxt = [j for j in incident[v] if not used[j]]
            if not nxt:
                break
            j = nxt[0]
            fwd_j = int(na[j]) == v
            path.append((j, fwd_j))
            used[j] = True
            v = int(nb[j] if fwd_j else na[j])
        return path

    for k in range(n):
        if na[k] == nb[k] and not used[k]:
            used[k] = True
            raw.append(([(k, True)], True))
    for v in sorted(incident):
        if degree[v] == 2:
            continue
        for k in incident[v]:
            if not used[k]:
                raw.append((walk(k, int(na[k]) == v), False))
    for k in range(n):
        if not used[k]:
            path = walk(k, True)
            last_k, last_f = path[-1]
            closed = int(nb[last_k] if last_f else na[last_k]) == int(na[k])
            raw.append((path, closed))
    return raw, degree


def _oriented(wp: Workpiece, ids: list[int], path: list[tuple[int, bool]], closed: bool,
              prefer: Mapping[int, bool] | None, reverse: bool) -> Chain:
    """A trail as a Chain of segments, in the preferred sense (default: its lowest-id edge runs its
    own way), reversed when asked; a loop starts where its lowest-id edge starts."""
    segs = []
    for k, fwd in path:
        e = wp.edges[ids[k]]
        segs.append(Segment(e.id, e.u0, e.u1) if fwd else Segment(e.id, e.u1, e.u0))
    ch = Chain(segs, closed)
    lead = min(ch.segments, key=lambda s: s.edge)
    want_back = bool(prefer.get(lead.edge, False)) if prefer else False
    if lead.forward == want_back:
        ch = ch.reversed()
    if reverse:
        ch = ch.reversed()
    if closed:  # a loop starts where its lowest-id edge starts, whatever order the ids came in
        i0 = min(range(len(ch.segments)), key=lambda i: ch.segments[i].edge)
        ch = Chain(ch.segments[i0:] + ch.segments[:i0], True, ch.messages)
    return ch


def _start_at(wp: Workpiece, ch: Chain, p: FloatArray, tol: float) -> Chain:
    first, _ = _ends(wp, ch.segments[0])
    _, last = _ends(wp, ch.segments[-1])
    if not ch.closed:
        return ch.reversed() if np.linalg.norm(last - p) < np.linalg.norm(first - p) else ch
    best = min(
        ((i, *_nearest_on_edge(wp, s.edge, p)) for i, s in enumerate(ch.segments)), key=lambda t: t[2]
    )
    i, u, _ = best
    seg = ch.segments[i]
    e = wp.edges[seg.edge]
    lo, hi = min(seg.ua, seg.ub), max(seg.ua, seg.ub)
    u = float(np.clip(u, lo, hi))
    pa, pb = _ends(wp, seg)
    here = curves.points(e, [u])[0]
    if np.linalg.norm(here - pa) <= tol:
        segs = ch.segments[i:] + ch.segments[:i]
    elif np.linalg.norm(here - pb) <= tol:
        segs = ch.segments[i + 1 :] + ch.segments[: i + 1]
    else:
        head, tail = Segment(seg.edge, u, seg.ub), Segment(seg.edge, seg.ua, u)
        segs = [head] + ch.segments[i + 1 :] + ch.segments[:i] + [tail]
    return Chain(segs, True, list(ch.messages))
