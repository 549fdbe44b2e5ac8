"""Selectors: name the edges a welder would point at, in Python or in a small declarative form.

Declarative specs (a dict with one key, or a list of such dicts whose results are joined)::

    {"edges": [1, 2, 3]}                          edges by id
    {"face": 5}                                   all edges of face 5
    {"face_loop": {"face": 12, "loop": "outer"}}  a face's outer loop; "inner" (all inner loops),
                                                  or an int (0 = outer, 1.. = inner loops)
    {"kind": "bspline"}  /  {"kind": ["arc", "circle"]}
    {"nearest": [x, y, z]}                        the edge nearest to a point
    {"shared": [3, 7]}                            the edges shared by faces 3 and 7
    {"chain": 12}  /  {"chain": {"edge": 12, "angle_deg": 5}}
                                                  edge 12 and the edges that continue it without a
                                                  corner (tangents within angle_deg, default 5)
    {"plane": {"point": [x, y, z], "normal": [nx, ny, nz], "tol": 1e-6}}
                                                  edges lying in a plane (within tol)

Lengths are metres unless the spec has ``"units": "mm"`` next to its key (for cell files, which
are in millimetres), e.g. ``{"nearest": [120, 40, 0], "units": "mm"}``. Every selector returns a
:class:`Selection` (a list of edge ids with a ``message`` saying what it found) and raises
InputError when it finds nothing.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robsim.cad.workpiece import EDGE_KINDS, Workpiece
from robsim.errors import InputError
from robsim.path import curves

__all__ = [
    "Selection",
    "select",
    "by_ids",
    "face_edges",
    "face_loop",
    "by_kind",
    "nearest",
    "shared",
    "on_plane",
    "tangent_chain",
    "SPEC_KEYS",
]

SPEC_KEYS = ("edges", "face", "face_loop", "kind", "nearest", "shared", "plane", "chain")
_UNITS = {"m": 1.0, "mm": 1e-3}


class Selection(list):
    """A list of edge ids, plus ``message`` (what was found) and ``prefer`` (loop senses)."""

    def __init__(self, ids: Iterable[int], message: str, prefer: dict[int, bool] | None = None) -> None:
        super().__init__(int(i) for i in ids)
        self.message = message
        self.prefer = prefer or {}

    def __repr__(self) -> str:
        return f"Selection({list(self)!r}, message={self.message!r})"


def _done(ids: Sequence[int], what: str, wp: Workpiece, prefer: dict[int, bool] | None = None) -> Selection:
    ids = list(dict.fromkeys(ids))
    if not ids:
        raise InputError(f"the selection {what} found no edges in {wp.source.name}")
    return Selection(ids, f"{what}: {len(ids)} edge{'s' if len(ids) != 1 else ''} ({_short(ids)})", prefer)


def _short(ids: Sequence[int]) -> str:
    return ", ".join(map(str, ids[:8])) + (", ..." if len(ids) > 8 else "")


def _vec3(v: Any, name: str, scale: float = 1.0) -> np.ndarray:
    try:
        a = np.asarray(v, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InputError(f"{name} {v!r} must be three numbers") from None
    if a.shape != (3,) or not np.isfinite(a).all():
        raise InputError(f"{name} {v!r} must be three finite numbers")
    return a * scale


def by_ids(wp: Workpiece, ids: Iterable[int]) -> Selection:
    """Edges by id (each checked)."""
    ids = [wp.edge(i).id for i in ids]
    return _done(ids, f"edges {_short(ids)}", wp)


def _no_seams(wp: Workpiece, ids: Sequence[int], what: str) -> tuple[list[int], str]:
    keep = [i for i in ids if not wp.edges[i].seam]
    n = len(set(ids)) - len(set(keep))
    return keep, (f"{what} (seam edges left out: {n})" if n else what)


def face_edges(wp: Workpiece, face: int) -> Selection:
    """All edges of a face, in loop order, without its seam edges."""
    f = wp.face(face)
    ids, what = _no_seams(wp, f.edges, f"face {f.id}")
    return _done(ids, what, wp, _prefer(wp, f.id, range(len(f.loops))))


def _prefer(wp: Workpiece, face: int, loops: Iterable[int]) -> dict[int, bool]:
    f = wp.faces[face]
    out: dict[int, bool] = {}
    for k in loops:
        out.update(zip(f.loops[k], f.loop_reversed[k], strict=False))
    return out


def face_loop(wp: Workpiece, face: int, loop: str | int = "outer") -> Selection:
    """The edges of one boundary loop of a face: ``"outer"``, ``"inner"`` (all inner loops) or an index.

    The selection prefers the loop's own sense (counter-clockwise about the outward normal). Seam
    edges (the closing line of a cylinder or cone, bounding the face on both sides) are left out, so
    the loop of a cylinder's side gives its two rims.
    """
    f = wp.face(face)
    if loop == "outer":
        ks = [0]
    elif loop == "inner":
        ks = list(range(1, len(f.loops)))
        if not ks:
            raise InputError(f"face {f.id} of {wp.source.name} has no inner loops")
    elif isinstance(loop, (int, np.integer)) and not isinstance(loop, bool) and 0 <= loop < len(f.loops):
        ks = [int(loop)]
    else:
        raise InputError(
            f"loop {loop!r} of face {f.id} must be 'outer', 'inner' or an index 0..{len(f.loops) - 1}"
        )
    ids, what = _no_seams(wp, [e for k in ks for e in f.loops[k]], f"face {f.id} loop {loop}")
    return _done(ids, what, wp, _prefer(wp, f.id, ks))


def by_kind(wp: Workpiece, kind: str | Sequence[str]) -> Selection:
    """Edges of one or more kinds (``EDGE_KINDS``)."""
    kinds = [kind] if isinstance(kind, str) else list(kind)
    bad = [k for k in kinds if k not in EDGE_KINDS]
    if bad:
        raise InputError(f"edge kind {bad[0]!r} is not one of {list(EDGE_KINDS)}")
    return _done([e.id for e in wp.edges if e.kind in kinds], f"kind {'/'.join(kinds)}", wp)


def nearest(wp: Workpiece, point: ArrayLike) -> Selection:
    """The edge nearest to a point (metres, workpiece frame K); the message gives the distance."""
    p = _vec3(point, "nearest point")
    from robsim.path.chain import _nearest_on_edge

    # coarse pass on every edge, exact pass on the few closest
    coarse = np.array([np.min(np.linalg.norm(curves.points(e, np.linspace(e.u0, e.u1, 33)) - p, axis=1))
                       for e in wp.edges])
    cand = np.argsort(coarse)[: min(8, len(coarse))]
    best = min(((int(k), _nearest_on_edge(wp, int(k), p, 257)[1]) for k in cand), key=lambda t: (t[1], t[0]))
    sel = _done([best[0]], f"nearest to ({p[0]:.6g}, {p[1]:.6g}, {p[2]:.6g}) m", wp)
    sel.message += f" at {best[1] * 1e3:.4g} mm"
    return sel


def shared(wp: Workpiece, face_a: int, face_b: int) -> Selection:
    """The edges shared by two faces (the seam between them)."""
    fa, fb = wp.face(face_a), wp.face(face_b)
    ids = [e for e in fa.edges if e in set(fb.edges)]
    return _done(ids, f"shared by faces {fa.id} and {fb.id}", wp)


def on_plane(wp: Workpiece, point: ArrayLike, normal: ArrayLike, tol: float = 1e-6) -> Selection:
    """Edges that lie in a plane: every one of 17 points along the edge within ``tol`` metres of it."""
    p = _vec3(point, "plane point")
    n = _vec3(normal, "plane normal")
    if np.linalg.norm(n) == 0:
        raise InputError("plane normal must not be zero")
    if not (np.isfinite(tol) and tol > 0):
        raise InputError(f"plane tolerance tol={tol!r} must be a positive finite number of metres")
    n = n / np.linalg.norm(n)
    ids = [e.id for e in wp.edges
           if np.abs((curves.points(e, np.linspace(e.u0, e.u1, 17)) - p) @ n).max() <= tol]
    return _done(ids, f"on the plane through ({p[0]:.6g}, {p[1]:.6g}, {p[2]:.6g}) m", wp)


def tangent_chain(wp: Workpiece, edge: int, angle: float = np.radians(5.0), tol: float = 1e-6) -> Selection:
    """An edge and every edge that continues it without a corner, in travel order.

    From each end of the chain the walk goes on to the one edge that starts there (within ``tol``
    metres) with a tangent within ``angle`` radians of the chain's; it stops at a corner, at a fork
    (two such edges) and where the chain closes. Seam edges are never followed; wires (edges on no face)
    only from a wire, and part edges only from a part edge.
    """
    start = wp.edge(edge)
    if not (np.isfinite(angle) and 0 <= angle < np.pi / 2):
        raise InputError(f"chain angle {np.degrees(angle)!r} deg must be between 0 and 90")
    free = not start.faces
    pool = [e for e in wp.edges if not e.seam and (not e.faces) == free and e.id != start.id]
    ends = np.array([[e.start, e.end] for e in pool]).reshape(-1, 2, 3)
    tangents: dict[int, np.ndarray] = {}  # only the edges met at the chain's ends are evaluated

    def t_end(k: int, at_start: bool) -> np.ndarray:
        if k not in tangents:
            tangents[k] = curves.tangents(pool[k], [pool[k].u0, pool[k].u1])
        return tangents[k][0 if at_start else 1]

    used = {start.id}
    cos_max = np.cos(angle)

    def walk(p: np.ndarray, t: np.ndarray) -> list[int]:
        """Edge ids leaving point p along direction t, until a corner, a fork or a used edge."""
        out: list[int] = []
        while True:
            hits: list[tuple[int, bool]] = []
            for k in map(int, np.flatnonzero(np.linalg.norm(ends - p, axis=2).min(axis=1) <= tol)):
                at_start = bool(np.linalg.norm(ends[k, 0] - p) <= tol)
                te = t_end(k, True) if at_start else -t_end(k, False)
                if pool[k].id not in used and float(te @ t) >= cos_max:
                    hits.append((k, at_start))
            if len(hits) != 1:
                return out
            k, at_start = hits[0]
            used.add(pool[k].id)
            out.append(pool[k].id)
            p, t = (ends[k, 1], t_end(k, False)) if at_start else (ends[k, 0], -t_end(k, True))

    t0, t1 = curves.tangents(start, [start.u0, start.u1])
    ahead = walk(start.end, t1)
    behind = walk(start.start, -t0) if not start.closed else []
    ids = behind[::-1] + [start.id] + ahead
    return _done(ids, f"chain from edge {start.id}", wp)


def select(wp: Workpiece, spec: Mapping[str, Any] | Sequence[Mapping[str, Any]]) -> Selection:
    """Edge ids from a declarative spec (see the module docstring for the keys)."""
    if isinstance(spec, (list, tuple)):
        if not spec:
            raise InputError("the selection list is empty")
        parts = [select(wp, s) for s in spec]
        prefer: dict[int, bool] = {}
        for s in parts:
            prefer.update(s.prefer)
        ids = list(dict.fromkeys(i for s in parts for i in s))
        return Selection(ids, "; ".join(s.message for s in parts), prefer)
    if not isinstance(spec, Mapping):
        raise InputError(f"a selection must be a mapping such as {{'edges': [1, 2]}}, not {spec!r}")
    spec = dict(spec)
    units = spec.pop("units", "m")
    if units not in _UNITS:
        raise InputError(f"selection units {units!r} must be 'm' or 'mm'")
    scale = _UNITS[units]
    keys = [k for k in spec if k in SPEC_KEYS]
    unknown = [k for k in spec if k not in SPEC_KEYS]
    if unknown:
        raise InputError(f"unknown selection key {unknown[0]!r}; use one of {list(SPEC_KEYS)}")
    if len(keys) != 1:
        raise InputError(f"a selection needs exactly one of {list(SPEC_KEYS)}, got {keys}")
    key = keys[0]
    val = spec[key]
    if key == "edges":
        if not isinstance(val, (list, tuple)):
            raise InputError(f"selection 'edges' must be a list of edge ids, not {val!r}")
        return by_ids(wp, val)
    if key == "face":
        return face_edges(wp, val)
    if key == "face_loop":
        if not isinstance(val, Mapping) or "face" not in val:
            raise InputError(f"selection 'face_loop' needs {{'face': id, 'loop': 'outer'}}, not {val!r}")
        extra = set(val) - {"face", "loop"}
        if extra:
            raise InputError(f"unknown key {sorted(extra)[0]!r} in selection 'face_loop' (use 'face', 'loop')")
        return face_loop(wp, val["face"], val.get("loop", "outer"))
    if key == "kind":
        return by_kind(wp, val)
    if key == "nearest":
        return nearest(wp, _vec3(val, "nearest point", scale))
    if key == "chain":
        if isinstance(val, Mapping):
            extra = set(val) - {"edge", "angle_deg"}
            if extra or "edge" not in val:
                raise InputError(f"selection 'chain' needs {{'edge': id, 'angle_deg': 5}}, not {val!r}")
            try:
                angle = float(val.get("angle_deg", 5.0))
            except (TypeError, ValueError):
                raise InputError(f"chain angle_deg {val.get('angle_deg')!r} must be a number") from None
            return tangent_chain(wp, val["edge"], np.radians(angle))
        return tangent_chain(wp, val)
    if key == "shared":
        if not isinstance(val, (list, tuple)) or len(val) != 2:
            raise InputError(f"selection 'shared' needs two face ids, not {val!r}")
        return shared(wp, val[0], val[1])
    # plane
    if not isinstance(val, Mapping) or "point" not in val or "normal" not in val:
        raise InputError(f"selection 'plane' needs {{'point': [x, y, z], 'normal': [nx, ny, nz]}}, not {val!r}")
    extra = set(val) - {"point", "normal", "tol"}
    if extra:
        raise InputError(f"unknown key {sorted(extra)[0]!r} in selection 'plane' (use 'point', 'normal', 'tol')")
    tol = val.get("tol", 1e-6 / scale)
    try:
        tol = float(tol) * scale
    except (TypeError, ValueError):
        raise InputError(f"plane tolerance {val.get('tol')!r} must be a number") from None
    return on_plane(wp, _vec3(val["point"], "plane point", scale), val["normal"], tol)
