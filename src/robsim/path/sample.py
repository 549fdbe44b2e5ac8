"""Sampling of edge segments: by fixed step, or adaptively by chordal deviation, angular deviation
of the tool axis and a maximum step, whichever is tightest. The ends of every segment and the C0
points inside it (polyline vertices, full-multiplicity knots) are always samples.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from robsim.cad.workpiece import Edge
from robsim.errors import InputError
from robsim.path import curves
from robsim.spatial import FloatArray

__all__ = ["fixed", "fixed_s", "adaptive", "pieces", "MAX_POINTS", "MAX_ADAPTIVE"]

MAX_POINTS = 20_000_000  # per edge: beyond this a step or tolerance is a typo, not a plan


def pieces(edge: Edge, ua: float, ub: float) -> FloatArray:
    """Parameters from ua to ub (either order) with the edge's C0 breaks in between, in travel order."""
    lo, hi = min(ua, ub), max(ua, ub)
    br = edge.breaks[(edge.breaks > lo) & (edge.breaks < hi)] if len(edge.breaks) else edge.breaks
    out = np.concatenate([[lo], br, [hi]])
    return out if ub >= ua else out[::-1]


def fixed(edge: Edge, ua: float, ub: float, step: float) -> FloatArray:
    """Parameters at (nearly) equal arc length, no farther apart than ``step`` metres (see fixed_s)."""
    return fixed_s(edge, ua, ub, step)[0]


def fixed_s(edge: Edge, ua: float, ub: float, step: float) -> tuple[FloatArray, FloatArray]:
    """Parameters at (nearly) equal arc length, no farther apart than ``step`` metres.

    Each smooth piece between breaks is divided into ``ceil(length / step)`` equal arc lengths.

    Returns
    -------
    u : (N,) float, parameters in travel order, ``N >= 2``, first ``ua`` and last ``ub``
    s : (N,) float, arc length of each from ``edge.u0`` (decreasing when travelling backwards)
    """
    br = pieces(edge, ua, ub)
    s_br = curves.arc_length(edge, br)
    ds = np.abs(np.diff(s_br))
    if ds.sum() / step > MAX_POINTS:
        raise InputError(
            f"step={step!r} m would put {ds.sum() / step:.3g} points on edge {edge.id} (at most {MAX_POINTS:.0e})"
        )
    n = np.maximum(np.ceil(ds / step - 1e-9).astype(np.int64), 1)
    # equal arc-length fractions inside each piece, then one inversion for all of them
    idx = np.repeat(np.arange(len(n)), n)
    frac = (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
    s = s_br[idx] + frac * (s_br[idx + 1] - s_br[idx])
    u = curves.param_at_length(edge, s)
    starts = np.concatenate([[0], np.cumsum(n)[:-1]])
    u[starts] = br[:-1]  # the piece starts exactly
    s[starts] = s_br[:-1]
    return np.concatenate([u, br[-1:]]), np.concatenate([s, s_br[-1:]])


def _chord_dev(P0: FloatArray, P1: FloatArray, Q: FloatArray) -> FloatArray:
    """Largest distance of points Q (M, K, 3) from the chords P0-P1 (M, 3) -> (M,)."""
    c = P1 - P0
    L2 = np.einsum("ij,ij->i", c, c)
    w = Q - P0[:, None, :]
    t = np.einsum("mkj,mj->mk", w, c) / np.where(L2 > 0, L2, 1.0)[:, None]
    t = np.clip(t, 0.0, 1.0)
    d = w - t[..., None] * c[:, None, :]
    return np.sqrt(np.einsum("mkj,mkj->mk", d, d)).max(axis=1)


_K = 15  # interior test points per interval: the sampled maximum is within 0.4 % of the true one
_FR = np.arange(1, _K + 1) / (_K + 1)
_FR2 = np.concatenate([[0.0], _FR, [1.0]])
_CHUNK = 20_000  # intervals evaluated at once: bounds the memory of one bisection level
MAX_ADAPTIVE = 2_000_000  # adaptive points per edge


def _needs_split(
    edge: Edge,
    a: FloatArray,
    b: FloatArray,
    chord_tol: float | None,
    angle_tol: float | None,
    max_step: float | None,
    axis: Callable[[FloatArray, FloatArray], FloatArray] | None,
) -> NDArray[np.bool_]:
    """Which intervals [a, b] break a criterion (evaluated at their ends and _K interior points)."""
    U = a[:, None] + (b - a)[:, None] * _FR2
    P = curves.points(edge, U.ravel()).reshape(len(a), _K + 2, 3)
    split = np.zeros(len(a), dtype=bool)
    if chord_tol is not None:
        split |= _chord_dev(P[:, 0], P[:, -1], P[:, 1:-1]) > 0.99 * chord_tol
    if max_step is not None:
        s = curves.arc_length(edge, np.concatenate([a, b]))
        split |= np.abs(s[len(a) :] - s[: len(a)]) > max_step * (1 + 1e-9)
    if angle_tol is not None and axis is not None:
        Z = axis(U.ravel(), P.reshape(-1, 3)).reshape(len(a), _K + 2, 3)
        cosang = np.einsum("mkj,mj->mk", Z[:, 1:], Z[:, 0])
        split |= np.arccos(np.clip(cosang, -1.0, 1.0)).max(axis=1) > angle_tol
    return split


def adaptive(
    edge: Edge,
    ua: float,
    ub: float,
    *,
    chord_tol: float | None,
    angle_tol: float | None,
    max_step: float,
    axis: Callable[[FloatArray, FloatArray], FloatArray] | None = None,
    max_levels: int = 40,
) -> FloatArray:
    """Parameters chosen by bisection until every interval meets every criterion.

    Parameters
    ----------
    edge : Edge
    ua, ub : travel from ua to ub
    chord_tol : float or None
        Largest distance (m) between the curve and the chord of an interval.
    angle_tol : float or None
        Largest angle (rad) between the tool axis at an interval's start and anywhere in it.
    max_step : float
        Largest arc length (m) of an interval.
    axis : callable (u (M,), P (M, 3)) -> (M, 3) unit tool axes; needed with ``angle_tol``.

    Returns
    -------
    (N,) float, parameters in travel order from ua to ub.
    """
    br = pieces(edge, ua, ub)
    lo, hi = br[:-1], br[1:]
    # start from pieces no longer than a quarter turn for circles and one knot span for splines
    g = edge.geom
    if g["type"] in ("circle", "ellipse"):
        k = np.maximum(np.ceil(np.abs(hi - lo) / (np.pi / 4)), 1).astype(int)
    elif g["type"] == "bspline":
        kn = np.unique(g["knots"])
        inner = [int(((kn > min(a, b)) & (kn < max(a, b))).sum()) for a, b in zip(lo, hi, strict=True)]
        k = np.maximum(np.array(inner) + 1, 2)
    else:
        k = np.full(len(lo), 2)
    fr = np.concatenate([np.arange(m) / m for m in k])
    rep = np.repeat(np.arange(len(lo)), k)
    a = lo[rep] + fr * (hi[rep] - lo[rep])
    b = np.concatenate([a[1:], hi[-1:]])
    b[np.cumsum(k) - 1] = hi
    done_a: list[FloatArray] = []
    n_done = 0
    tiny = 1e-10 * max(abs(ub - ua), 1e-300)  # below this the curve is a point for any tolerance
    for _ in range(max_levels):
        if len(a) == 0:
            break
        if len(a) + n_done > MAX_ADAPTIVE:
            raise InputError(
                f"chord_tol={chord_tol!r} / angle_tol={angle_tol!r} need more than {MAX_ADAPTIVE:.0e} points "
                f"on edge {edge.id}"
            )
        split = np.concatenate([
            _needs_split(edge, a[i : i + _CHUNK], b[i : i + _CHUNK], chord_tol, angle_tol, max_step, axis)
            for i in range(0, len(a), _CHUNK)
        ])
        split &= np.abs(b - a) > tiny
        done_a.append(a[~split])
        n_done += int((~split).sum())
        m = 0.5 * (a[split] + b[split])
        a, b = np.concatenate([a[split], m]), np.concatenate([m, b[split]])
    if len(a):
        done_a.append(a)
    u = np.concatenate(done_a + [np.array([ub])])
    return np.sort(u) if ub >= ua else np.sort(u)[::-1]
