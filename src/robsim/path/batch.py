"""Batched sampling of many edges at once: every line and circle of a part in one set of array
operations, with their faces' closed-form normals. Used by :func:`robsim.path.sample_edges`; the
result equals sampling each edge on its own (the tests check it) and other curves or kernel-only
faces go through the per-edge path.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim.cad.normals import surface_normals
from robsim.cad.workpiece import Edge, Workpiece
from robsim.errors import InputError
from robsim.path.frames import fill_nan_rows, frames_from_axes
from robsim.path.sample import MAX_POINTS
from robsim.spatial import FloatArray

__all__ = ["batchable", "sample_fixed_batch"]

_FACE_TYPES = ("plane", "cylinder", "cone", "sphere", "torus", "constant")


def batchable(wp: Workpiece, e: Edge) -> bool:
    """True when an edge can go through :func:`sample_fixed_batch` (line or circle, closed-form normal)."""
    if e.geom["type"] not in ("line", "circle") or len(e.breaks):
        return False
    if not e.faces:
        return True
    return wp.faces[e.faces[0]].geom["type"] in _FACE_TYPES


def _gather(rows: list[dict[str, Any]], key: str, idx: NDArray[np.int64], width: int = 3) -> FloatArray:
    table = np.array([r.get(key, np.zeros(width) if width > 1 else 0.0) for r in rows], dtype=float)
    return table[idx]


def _normals(wp: Workpiece, edges: list[Edge], offsets: NDArray[np.int64], P: FloatArray) -> FloatArray:
    """Outward normals of each edge's first face at its points, one closed-form call per face."""
    N = np.empty_like(P)
    up = np.array([0.0, 0.0, 1.0])
    fid = np.array([e.faces[0] if e.faces else -1 for e in edges])
    cnt = np.diff(offsets)
    pt_face = np.repeat(fid, cnt)
    order = np.argsort(pt_face, kind="stable")
    faces_sorted = pt_face[order]
    bounds = np.flatnonzero(np.diff(faces_sorted)) + 1
    for group in np.split(order, bounds):
        f = int(pt_face[group[0]])
        if f < 0:  # wire edges: their own normal (DXF extrusion) or +Z
            which = np.repeat(np.arange(len(edges)), cnt)[group]
            N[group] = [edges[k].normal if edges[k].normal is not None else up for k in which]
        else:
            N[group] = surface_normals(wp.faces[f].geom, P[group])
    bad = ~np.isfinite(N).all(axis=1)
    if bad.any():  # singular points take their neighbour's normal along the same edge
        for k in np.unique(np.searchsorted(offsets, np.flatnonzero(bad), side="right") - 1):
            a, b = offsets[k], offsets[k + 1]
            N[a:b] = fill_nan_rows(N[a:b])
    return N


def sample_fixed_batch(
    wp: Workpiece, edges: list[Edge], step: float
) -> tuple[list[NDArray[np.int64]], FloatArray, FloatArray, FloatArray, NDArray[np.int64]]:
    """Sample lines and circles at a fixed step with industrial frames, all at once.

    Returns
    -------
    offsets : start index of each edge's points in the arrays below (len(edges) + 1 entries)
    X_KP : (N, 4, 4) float (workpiece frame K); u : (N,) float; s : (N,) float (from each edge's start); which : (N,) int
    """
    u0 = np.array([e.u0 for e in edges])
    u1 = np.array([e.u1 for e in edges])
    L = np.array([e.length if e.geom["type"] == "line" else e.geom["r"] * (e.u1 - e.u0) for e in edges])
    if (L / step).max(initial=0.0) > MAX_POINTS:
        k = int(np.argmax(L))
        raise InputError(
            f"step={step!r} m would put {L[k] / step:.3g} points on edge {edges[k].id} (at most {MAX_POINTS:.0e})"
        )
    n = np.maximum(np.ceil(L / step - 1e-9).astype(np.int64), 1)
    cnt = n + 1
    offsets = np.r_[0, np.cumsum(cnt)]
    which = np.repeat(np.arange(len(edges)), cnt)
    local = np.arange(offsets[-1]) - offsets[:-1][which]
    frac = local / n[which]
    s = frac * L[which]
    is_line = np.array([e.geom["type"] == "line" for e in edges])
    # the same arithmetic as the per-edge path: u = u0 + s / (ds/du)
    dsdu = np.where(is_line, 1.0, [e.geom.get("r", 1.0) for e in edges])
    u = u0[which] + s / dsdu[which]
    last = offsets[1:] - 1
    u[last] = u1
    P = np.empty((len(u), 3))
    D = np.empty((len(u), 3))
    lm = is_line[which]
    if lm.any():
        rows = [e.geom for e in edges]
        idx = which[lm]
        d = _gather(rows, "d", idx)
        P[lm] = _gather(rows, "p", idx) + u[lm, None] * d
        D[lm] = d
    cm = ~lm
    if cm.any():
        rows = [e.geom for e in edges]
        idx = which[cm]
        r = _gather(rows, "r", idx, 1)[:, None]
        c, sn = np.cos(u[cm])[:, None], np.sin(u[cm])[:, None]
        ax, by = r * _gather(rows, "x", idx), r * _gather(rows, "y", idx)
        P[cm] = _gather(rows, "c", idx) + c * ax + sn * by
        D[cm] = -sn * ax + c * by
    T = D / np.sqrt(np.einsum("ij,ij->i", D, D))[:, None]
    N = _normals(wp, edges, offsets, P)
    return list(offsets), frames_from_axes(P, T, -N), u, s, which
