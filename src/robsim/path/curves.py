"""Exact, batched evaluation of edge curves: points, derivatives, unit tangents, curvature, arc length.

Lines, circles and ellipses are evaluated in closed form, Bezier and B-spline/NURBS curves with
``scipy.interpolate.BSpline`` on the kernel's own poles, weights and knots (rational curves through
homogeneous coordinates), polylines piecewise linearly; any other kernel curve (hyperbola, parabola,
offset curve) point by point through OpenCascade's ``BRepAdaptor_Curve``. The parameter ``u`` is the
kernel's curve parameter (for a line: the distance along it, for a circle: the angle).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robsim.cad.workpiece import Edge
from robsim.spatial import FloatArray

__all__ = ["evaluate", "points", "tangents", "curvature", "speed", "arc_length", "param_at_length", "length"]

# 8-point Gauss-Legendre nodes and weights on [0, 1]
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)
_GL_X = 0.5 * (_GL_X + 1.0)
_GL_W = 0.5 * _GL_W


def _spline(g: dict[str, Any]) -> Any:
    sp = g.get("_spline")
    if sp is None:
        from scipy.interpolate import BSpline

        P = g["poles"]
        if g["weights"] is not None:
            w = g["weights"]
            P = np.column_stack([P * w[:, None], w])
        sp = g["_spline"] = BSpline(g["knots"], P, g["degree"], extrapolate=False)
    return sp


def evaluate(edge: Edge, u: ArrayLike, nderiv: int = 1) -> tuple[FloatArray, ...]:
    """Point and derivatives of an edge's curve.

    Parameters
    ----------
    edge : Edge
    u : (N,) float, curve parameters in [edge.u0, edge.u1]
    nderiv : 0, 1 or 2

    Returns
    -------
    (P,) or (P, D1) or (P, D1, D2), each (N, 3) float: the point (metres) and its derivatives
    with respect to u, in the workpiece frame K.
    """
    u = np.asarray(u, dtype=float).reshape(-1)
    g = edge.geom
    t = g["type"]
    if t == "line":
        P = g["p"] + u[:, None] * g["d"]
        D = [np.broadcast_to(g["d"], P.shape), np.zeros_like(P)]
    elif t in ("circle", "ellipse"):
        a = g["r"] if t == "circle" else g["a"]
        b = g["r"] if t == "circle" else g["b"]
        c, s = np.cos(u)[:, None], np.sin(u)[:, None]
        ax, by = a * g["x"], b * g["y"]
        P = g["c"] + c * ax + s * by
        D = [-s * ax + c * by, -(c * ax + s * by)]
    elif t == "bspline":
        sp = _spline(g)
        uc = np.clip(u, g["knots"][0], g["knots"][-1])
        # derivatives by evaluation (nu=...), which also works across repeated interior knots
        H = [sp(uc, nu) if nu <= g["degree"] else np.zeros((len(uc), sp.c.shape[1])) for nu in range(nderiv + 1)]
        if g["weights"] is None:
            P, D = H[0], H[1:]
        else:
            w = H[0][:, 3:4]
            P = H[0][:, :3] / w
            D = []
            if nderiv >= 1:
                w1 = H[1][:, 3:4]
                D1 = (H[1][:, :3] - w1 * P) / w
                D.append(D1)
            if nderiv >= 2:
                w2 = H[2][:, 3:4]
                D.append((H[2][:, :3] - 2 * w1 * D1 - w2 * P) / w)
    elif t == "polyline":
        pts = g["points"]
        cum = g["cum"]
        k = np.clip(np.searchsorted(cum, u, side="right") - 1, 0, len(cum) - 2)
        seg = pts[k + 1] - pts[k]
        seglen = (cum[k + 1] - cum[k])[:, None]
        d = seg / np.where(seglen > 0, seglen, 1.0)
        P = pts[k] + (u - cum[k])[:, None] * d
        D = [d, np.zeros_like(P)]
    else:
        return _kernel_evaluate(edge, u, nderiv)
    out = (P,) + tuple(np.ascontiguousarray(x) for x in D[:nderiv])
    return out


def _kernel_evaluate(edge: Edge, u: FloatArray, nderiv: int) -> tuple[FloatArray, ...]:
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.gp import gp_Pnt, gp_Vec

    ad = edge.geom.get("_adaptor")
    if ad is None:
        ad = edge.geom["_adaptor"] = BRepAdaptor_Curve(edge.handle)
    out = np.zeros((3, len(u), 3))
    p, v1, v2 = gp_Pnt(), gp_Vec(), gp_Vec()
    for i, ui in enumerate(u):
        ad.D2(float(ui), p, v1, v2)
        out[0, i] = (p.X(), p.Y(), p.Z())
        out[1, i] = (v1.X(), v1.Y(), v1.Z())
        out[2, i] = (v2.X(), v2.Y(), v2.Z())
    return tuple(out[k] for k in range(nderiv + 1))


def points(edge: Edge, u: ArrayLike) -> FloatArray:
    """(N, 3) float: points of the edge at parameters u, metres."""
    return evaluate(edge, u, 0)[0]


def tangents(edge: Edge, u: ArrayLike) -> FloatArray:
    """(N, 3) float: unit tangents in the edge's own direction (increasing u)."""
    D1 = evaluate(edge, u, 1)[1]
    return D1 / np.linalg.norm(D1, axis=1, keepdims=True)


def curvature(edge: Edge, u: ArrayLike) -> FloatArray:
    """(N,) float: curvature |C' x C''| / |C'|^3, 1/m (0 on lines and polylines)."""
    _, D1, D2 = evaluate(edge, u, 2)
    sp = np.linalg.norm(D1, axis=1)
    return np.linalg.norm(np.cross(D1, D2), axis=1) / np.maximum(sp, 1e-300) ** 3


def speed(edge: Edge, u: ArrayLike) -> FloatArray:
    """(N,) float: |dC/du|, metres per unit of parameter."""
    u = np.asarray(u, dtype=float).reshape(-1)
    g = edge.geom
    if g["type"] == "bspline" and g["weights"] is None:
        sp = _spline(g)
        return np.sqrt(np.einsum("ij,ij->i", d := sp(np.clip(u, g["knots"][0], g["knots"][-1]), 1), d))
    D1 = evaluate(edge, u, 1)[1]
    return np.sqrt(np.einsum("ij,ij->i", D1, D1))


def _table(edge: Edge) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Piece boundaries (u), the cumulative arc length and the speed at them (numeric arc length)."""
    g = edge.geom
    tab = g.get("_table")
    if tab is None:
        if g["type"] == "bspline":
            kn = np.unique(g["knots"])
            kn = kn[(kn > edge.u0) & (kn < edge.u1)]
            spans = np.concatenate([[edge.u0], kn, [edge.u1]])
            sub = 16
        else:
            spans = np.array([edge.u0, edge.u1])
            sub = 64
        f = np.linspace(0.0, 1.0, sub + 1)[:-1]
        a = (spans[:-1, None] + np.diff(spans)[:, None] * f).ravel()
        ub = np.concatenate([a, [edge.u1]])
        h = np.diff(ub)
        x = ub[:-1, None] + h[:, None] * _GL_X
        sp = speed(edge, np.concatenate([x.ravel(), ub]))
        cum = np.concatenate([[0.0], np.cumsum((sp[: x.size].reshape(x.shape) * _GL_W).sum(axis=1) * h)])
        tab = g["_table"] = (ub, cum, sp[x.size :])
    return tab


def _is_uniform(edge: Edge) -> float | None:
    """ds/du when it is constant (lines, circles, polylines), else None."""
    t = edge.geom["type"]
    if t in ("line", "polyline"):
        return 1.0
    if t == "circle":
        return float(edge.geom["r"])
    return None


def arc_length(edge: Edge, u: ArrayLike) -> FloatArray:
    """(N,) float: arc length from ``edge.u0`` to each u, metres (Gauss-Legendre, ~1e-13 relative)."""
    u = np.asarray(u, dtype=float).reshape(-1)
    k = _is_uniform(edge)
    if k is not None:
        return k * (u - edge.u0)
    ub, cum, _ = _table(edge)
    i = np.clip(np.searchsorted(ub, u, side="right") - 1, 0, len(ub) - 2)
    h = u - ub[i]
    x = ub[i][:, None] + h[:, None] * _GL_X
    sp = speed(edge, x.ravel()).reshape(x.shape)
    return cum[i] + (sp * _GL_W).sum(axis=1) * h


def length(edge: Edge, ua: float | None = None, ub: float | None = None) -> float:
    """Arc length between two parameters (default the whole edge), metres, always >= 0."""
    ua = edge.u0 if ua is None else ua
    ub = edge.u1 if ub is None else ub
    s = arc_length(edge, [ua, ub])
    return float(abs(s[1] - s[0]))


def param_at_length(edge: Edge, s: ArrayLike) -> FloatArray:
    """(N,) float: the parameters where the arc length from u0 equals s (Newton on the table)."""
    s = np.asarray(s, dtype=float).reshape(-1)
    k = _is_uniform(edge)
    if k is not None:
        return edge.u0 + s / k
    ub, cum, sp_b = _table(edge)
    # cubic Hermite guess of u(s) on the table (du/ds = 1 / speed at its nodes), then Newton
    i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(cum) - 2)
    hs = cum[i + 1] - cum[i]
    t = (s - cum[i]) / np.where(hs > 0, hs, 1.0)
    m0 = hs / np.maximum(sp_b[i], 1e-300)
    m1 = hs / np.maximum(sp_b[i + 1], 1e-300)
    t2, t3 = t * t, t * t * t
    u = (2 * t3 - 3 * t2 + 1) * ub[i] + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * ub[i + 1] + (t3 - t2) * m1
    u = np.clip(u, edge.u0, edge.u1)
    tol = 1e-14 * max(float(cum[-1]), 1e-6)
    for _ in range(6):
        err = arc_length(edge, u) - s
        if np.max(np.abs(err), initial=0.0) <= tol:
            break
        u = np.clip(u - err / np.maximum(speed(edge, u), 1e-300), edge.u0, edge.u1)
    return u
