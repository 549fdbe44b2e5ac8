"""The RobSim paper's path formulas (its Section III, equations 1 to 4), implemented as printed
where they are right and corrected where they are not.

Source: "A Robotic Off-line Programming System Based on SolidWorks", Section
III "Mathematical basis": A. Line, B. Arc, C. Bezier curve.

Departures from the text, each on purpose:

* **Arc points (eq. 2)** interpolate the chord from s to e by ``delta`` and project each chord
  point radially onto the circle. That spaces the points unevenly (dense at the ends, sparse in
  the middle) and cannot describe an arc of 180 degrees or more (the chord passes through or
  beyond the centre). :func:`arc_points_paper` is eq. 2 as printed, for reference and tests;
  ``frame="paper"`` paths place their points at equal arc length like every other RobSim path.
* **Arc frame**: the text says only that d follows from "the relationship between p_i and the
  centre O"; RobSim takes d as the unit vector from O to p_i (radial, outward), Z the arc's
  normal n and Y = n x d, the right-handed completion the matrix prints.
* **Bezier derivative (eq. 4)** is misprinted (a stray factor p_i and the wrong blending
  functions); RobSim uses the standard form dp/du = n * sum_i B_{i,n-1}(u) (p_{i+1} - p_i).
* **Bezier frame**: the printed matrix [n, n x d, d] with d = n x t is left-handed (n x (n x d)
  = -d); RobSim keeps X = n (towards the next point) and Z = d / |d| and takes Y = Z x X so the
  frame is a rotation. Where the curve is straight n x t vanishes; RobSim then keeps the last
  well-defined Z (or the face normal if there is none).
* The paper's Z for lines (its n_1) is the face normal itself, pointing out of the material; the
  paper frame keeps that, unlike RobSim's industrial frame whose Z points into the surface.
"""

from __future__ import annotations

from math import comb

import numpy as np
from numpy.typing import ArrayLike

from robsim.spatial import FloatArray

__all__ = [
    "line_points",
    "line_frames",
    "arc_points_paper",
    "arc_frames",
    "bezier_points",
    "bezier_derivative",
    "bezier_frames",
]


def _unit(v: FloatArray) -> FloatArray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


def _poses(P: FloatArray, X: FloatArray, Y: FloatArray, Z: FloatArray) -> FloatArray:
    out = np.zeros((len(P), 4, 4))
    out[:, :3, 0], out[:, :3, 1], out[:, :3, 2], out[:, :3, 3] = X, Y, Z, P
    out[:, 3, 3] = 1.0
    return out


def line_points(p0: ArrayLike, d: ArrayLike, t: ArrayLike) -> FloatArray:
    """Eq. 1: p_i = p_0 + t_i d. ``p0`` (3,), ``d`` (3,), ``t`` (N,) -> (N, 3)."""
    return np.asarray(p0, float) + np.outer(np.asarray(t, float), np.asarray(d, float))


def line_frames(P: ArrayLike, d: ArrayLike, n1: ArrayLike) -> FloatArray:
    """The line frame T_i = [d, n1 x d, n1, p_i]. ``P`` (N, 3), ``d`` and ``n1`` (3,) or (N, 3) unit."""
    P = np.atleast_2d(np.asarray(P, float))
    d = np.broadcast_to(_unit(np.asarray(d, float)), P.shape)
    n1 = np.broadcast_to(_unit(np.asarray(n1, float)), P.shape)
    return _poses(P, d, np.cross(n1, d), n1)


def arc_points_paper(s: ArrayLike, e: ArrayLike, o: ArrayLike, R: float, delta: ArrayLike) -> FloatArray:
    """Eq. 2 as printed: chord point s + delta (e - s), projected from o onto the circle of radius R.

    ``s``, ``e``, ``o`` (3,), ``delta`` (N,) in [0, 1] -> (N, 3). Uneven spacing; only for arcs
    shorter than 180 degrees (see the module docstring).
    """
    s, e, o = (np.asarray(x, float) for x in (s, e, o))
    v = (s - o) + np.outer(np.asarray(delta, float), e - s)
    kt = R / np.linalg.norm(v, axis=1)
    return o + kt[:, None] * v


def arc_frames(P: ArrayLike, o: ArrayLike, n: ArrayLike) -> FloatArray:
    """The arc frame T_i = [d, n x d, n, p_i] with d = (p_i - o) / |p_i - o|. (N, 3) -> (N, 4, 4)."""
    P = np.atleast_2d(np.asarray(P, float))
    d = _unit(P - np.asarray(o, float))
    nn = np.broadcast_to(_unit(np.asarray(n, float)), P.shape)
    return _poses(P, d, np.cross(nn, d), nn)


def _bernstein(n: int, u: FloatArray) -> FloatArray:
    i = np.arange(n + 1)
    c = np.array([comb(n, k) for k in i], float)
    return c * u[:, None] ** i * (1.0 - u[:, None]) ** (n - i)


def bezier_points(ctrl: ArrayLike, u: ArrayLike) -> FloatArray:
    """Eq. 3: p(u) = sum_i C(n, i) u^i (1 - u)^(n - i) p_i. ``ctrl`` (n+1, 3), ``u`` (N,) -> (N, 3)."""
    C = np.asarray(ctrl, float)
    return _bernstein(len(C) - 1, np.asarray(u, float).reshape(-1)) @ C


def bezier_derivative(ctrl: ArrayLike, u: ArrayLike) -> FloatArray:
    """Eq. 4 corrected: dp/du = n sum_{i=0}^{n-1} B_{i,n-1}(u) (p_{i+1} - p_i). -> (N, 3)."""
    C = np.asarray(ctrl, float)
    n = len(C) - 1
    if n == 0:
        return np.zeros((np.size(u), C.shape[1]))
    return n * (_bernstein(n - 1, np.asarray(u, float).reshape(-1)) @ np.diff(C, axis=0))


def bezier_frames(P: ArrayLike, T: ArrayLike, fallback_z: ArrayLike | None = None) -> FloatArray:
    """The Bezier-section frame at consecutive points P with tangents T (the curve's own rule).

    X = n, the unit vector from p_i to p_(i+1) (the last point uses the vector from p_(i-1));
    Z = (n x t) / |n x t| with t the unit tangent (the last point keeps the Z before it: its
    backward chord would flip the sign); Y = Z x X (right-handed; see the module docstring).
    Where n x t vanishes (a straight stretch) the last defined Z is kept, else
    ``fallback_z`` (3,) or (N, 3), else +Z.

    Parameters
    ----------
    P : (N, 3) points in order of travel, N >= 2; T : (N, 3) tangents
    """
    P = np.atleast_2d(np.asarray(P, float))
    T = _unit(np.atleast_2d(np.asarray(T, float)))
    chord = np.diff(P, axis=0)
    nvec = _unit(np.vstack([chord, chord[-1:]]))
    d = np.cross(nvec, T)
    if len(P) >= 2:  # the last point has no next point: the backward chord would flip Z, keep the one before
        d[-1] = d[-2]
    size = np.linalg.norm(d, axis=1)
    ok = size > 1e-9
    Z = np.where(ok[:, None], d / np.where(ok, size, 1.0)[:, None], np.nan)
    if not ok.all():
        fb = np.array([0.0, 0.0, 1.0]) if fallback_z is None else np.asarray(fallback_z, float)
        fb = np.broadcast_to(fb, P.shape)
        idx = np.where(ok, np.arange(len(P)), -1)
        last = np.maximum.accumulate(idx)
        Z = np.where((last >= 0)[:, None], Z[np.maximum(last, 0)], fb)
        first_ok = np.flatnonzero(ok)
        if len(first_ok):  # before the first defined Z, use it rather than the fallback
            Z[: first_ok[0]] = Z[first_ok[0]]
    X = _unit(nvec - np.einsum("ij,ij->i", nvec, Z)[:, None] * Z)
    return _poses(P, X, np.cross(Z, X), Z)
