"""Frames from points: the N-point best fit, the 3-point work-object method, the robot base.

Points are (N, 3) metres. :func:`fit_frame` returns ``X`` with ``P_meas ~ X @ P_nom``: the nominal
frame in the measuring frame (``X_BO`` for a work object touched by the robot, ``X_WB`` for the
robot base measured by a tracker). Error figures: ``docs/calibration.md``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robsim.errors import InputError
from robsim.spatial import FloatArray

__all__ = ["FrameFit", "ThreePointFrame", "fit_frame", "frame_from_points", "frame_from_three_points",
           "base_from_points"]

_OUTLIER_FLOOR = 1e-6  # m: a residual below 1 micrometre is never called an outlier
_MAD_TO_SIGMA = 1.482602218505602  # 1 / Phi^-1(3/4): MAD of a normal sample -> its sigma


@dataclass(frozen=True)
class FrameFit:
    """Result of :func:`fit_frame`: ``P_meas ~ X @ P_nom``.

    Attributes
    ----------
    X : (4, 4) float
        The fitted rigid transform: the nominal frame expressed in the measuring frame, m. For a
        work object measured in the robot base this is ``X_BO``; for the robot base measured by a
        tracker in the world it is ``X_WB``.
    residuals : (N, 3) float
        ``P_meas - X @ P_nom`` for every point (outliers included), in the measuring frame, m.
    distances : (N,) float
        Norms of ``residuals``, m.
    inliers : (N,) bool
        Points used for the final fit.
    outliers : (N,) bool
        Points whose residual exceeds ``outlier_k`` robust sigmas (flagged whether or not they
        were rejected).
    rms : float
        RMS of the inlier distances, m.
    rms_all : float
        RMS of all distances, m.
    max_distance : float
        Largest inlier distance, m.
    sigma : float
        Per-axis noise estimated from the inlier residuals (with weights: of a point of the mean
        weight), m.
    robust_sigma : float
        Per-axis noise from the median absolute residual component (MAD based), m.
    std_origin : (3,) float
        One-sigma uncertainty of the origin ``X[:3, 3]`` per axis of the measuring frame, m.
    std_angle : (3,) float
        One-sigma uncertainty of the rotation (small rotation vector about the measuring frame's
        axes), rad.
    iterations : int
        Number of fits done (1 without outlier rejection).
    labels : list of str or None
        Point names, when the inputs had them.
    """

    X: FloatArray
    residuals: FloatArray
    distances: FloatArray
    inliers: NDArray[np.bool_]
    outliers: NDArray[np.bool_]
    rms: float
    rms_all: float
    max_distance: float
    sigma: float
    robust_sigma: float
    std_origin: FloatArray
    std_angle: FloatArray
    iterations: int
    P_nom: FloatArray = field(repr=False, default_factory=lambda: np.zeros((0, 3)))
    P_meas: FloatArray = field(repr=False, default_factory=lambda: np.zeros((0, 3)))
    labels: list[str] | None = None
    cov: FloatArray = field(default_factory=lambda: np.full((6, 6), np.nan), repr=False)
    """(6, 6) covariance of (origin, rotation vector) in m^2 / m rad / rad^2, from ``sigma``."""
    weights: FloatArray | None = field(default=None, repr=False)
    """(N,) the weights given, scaled to a mean of 1 over the inliers, or None."""

    def covariance(self, sigma: float | None = None) -> FloatArray:
        """(6, 6) covariance of (origin (m), rotation vector (rad)) in the measuring frame for
        per-axis noise ``sigma`` (m); default the estimated one."""
        if sigma is None:
            return self.cov
        w = None if self.weights is None else self.weights[self.inliers]
        return _frame_covariance(self.X, self.P_nom[self.inliers], sigma, w)


@dataclass(frozen=True)
class ThreePointFrame:
    """Result of :func:`frame_from_three_points`.

    Attributes
    ----------
    X : (4, 4) float
        The frame in the measuring frame, m: origin at the first point, X towards the second,
        Y in the plane of the third (towards it), Z = X x Y.
    x_length : float
        Distance origin -> X point, m.
    y_distance : float
        Distance of the XY-plane point from the X axis, m (the lever of the rotation about X).
    """

    X: FloatArray
    x_length: float
    y_distance: float


def _points(P: ArrayLike, name: str) -> FloatArray:
    try:
        A = np.asarray(P, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be an (N, 3) array of points, got {type(P).__name__}.") from exc
    if A.ndim != 2 or A.shape[1] != 3:
        raise InputError(f"{name} must have shape (N, 3), got {A.shape}.")
    bad = ~np.all(np.isfinite(A), axis=1)
    if np.any(bad):
        raise InputError(f"{name} has NaN or infinite values in point {int(np.argmax(bad)) + 1}.")
    return A


def _kabsch(P: FloatArray, Q: FloatArray, w: FloatArray | None) -> FloatArray:
    """Rigid ``X`` minimising ``sum w |Q - X P|^2`` (reflection guarded)."""
    if w is None:
        cp, cq = P.mean(axis=0), Q.mean(axis=0)
        H = (P - cp).T @ (Q - cq)
    else:
        ws = w / w.sum()
        cp, cq = ws @ P, ws @ Q
        H = (P - cp).T @ ((Q - cq) * ws[:, None])
    U, _, Vt = np.linalg.svd(H)
    d = 1.0 if np.linalg.det(Vt.T @ U.T) >= 0 else -1.0
    Rm = Vt.T @ np.diag([1.0, 1.0, d]) @ U.T
    X = np.eye(4)
    X[:3, :3] = Rm
    X[:3, 3] = cq - Rm @ cp
    return X


def _frame_covariance(X: FloatArray, P_nom: FloatArray, sigma: float, w: FloatArray | None = None) -> FloatArray:
    """(6, 6) covariance of (origin, rotation vector) for ``Q = X P + noise(sigma)``."""
    q = P_nom @ X[:3, :3].T  # R p_i, lever arms about the measuring frame's origin
    n = len(q)
    w = np.ones(n) if w is None else w
    Sx = np.zeros((n, 3, 3))
    Sx[:, 0, 1], Sx[:, 0, 2], Sx[:, 1, 2] = -q[:, 2], q[:, 1], -q[:, 0]
    Sx[:, 1, 0], Sx[:, 2, 0], Sx[:, 2, 1] = q[:, 2], -q[:, 1], q[:, 0]
    J = np.concatenate([np.broadcast_to(np.eye(3), (n, 3, 3)), -Sx], axis=2)  # d(Q)/d(t, theta)
    JtJ = np.einsum("n,nki,nkj->ij", w, J, J)
    return sigma**2 * np.linalg.inv(JtJ)


def _check_not_collinear(P: FloatArray, name: str, min_width: float) -> None:
    s = np.linalg.svd(P - P.mean(axis=0), compute_uv=False)
    if not s[0] / math.sqrt(len(P)) > min_width:
        raise InputError(f"{name} are all the same point (spread {s[0] / math.sqrt(len(P)) * 1e3:.4g} mm).")
    width = s[1] / math.sqrt(len(P))
    if not width > min_width:
        raise InputError(
            f"{name} are collinear (spread across their line {width * 1e3:.4g} mm); the rotation about "
            "that line is undetermined: use points that span a plane."
        )


def _fit_inputs(P_nom: ArrayLike, P_meas: ArrayLike, weights: ArrayLike | None, labels: Sequence[str] | None,
                outlier_k: float, min_width: float) -> tuple[FloatArray, FloatArray, FloatArray | None]:
    """``(P, Q, w)`` checked at the door of :func:`fit_frame`."""
    P = _points(P_nom, "the nominal points")
    Q = _points(P_meas, "the measured points")
    n = len(P)
    if len(Q) != n:
        raise InputError(f"the point counts do not match: {n} nominal and {len(Q)} measured points.")
    if n < 3:
        raise InputError(f"a frame fit needs at least 3 points, got {n}.")
    _check_not_collinear(P, "the nominal points", min_width)
    _check_not_collinear(Q, "the measured points", min_width)
    w = None
    if weights is not None:
        w = np.asarray(weights, dtype=np.float64)
        if w.shape != (n,) or not np.all(np.isfinite(w)) or np.any(w < 0) or np.count_nonzero(w) < 3:
            raise InputError(f"weights must be {n} finite non-negative numbers with at least 3 above zero.")
    if labels is not None and len(labels) != n:
        raise InputError(f"got {len(labels)} labels for {n} points.")
    if not outlier_k > 0:
        raise InputError(f"outlier_k must be positive, got {outlier_k}.")
    return P, Q, w


def fit_frame(
    P_nom: ArrayLike,
    P_meas: ArrayLike,
    *,
    weights: ArrayLike | None = None,
    reject_outliers: bool = False,
    outlier_k: float = 5.0,
    max_iter: int = 10,
    min_width: float = 1e-4,
    labels: Sequence[str] | None = None,
) -> FrameFit:
    """Best-fit rigid transform ``X`` with ``P_meas ~ X @ P_nom`` (Kabsch, SVD, no reflection).

    Parameters
    ----------
    P_nom : (N, 3) float
        Nominal points (e.g. CAD points in the work-object frame), m, N >= 3 and not collinear.
    P_meas : (N, 3) float
        The same points measured (e.g. touched by the TCP, in the base), m, same order.
    weights : (N,) float, optional
        Non-negative weights (``1 / sigma_i^2`` up to a factor).
    reject_outliers : bool
        Refit without the flagged outliers until the set is stable (at most ``max_iter`` fits).
        Without it the outliers are only flagged.
    outlier_k : float
        A point is an outlier when its residual distance exceeds ``outlier_k`` robust sigmas
        (``1.4826 * median |residual component|``) and 1 micrometre. For clean Gaussian data
        k = 5 flags about 1 point in 65,000 (chi-square, 3 degrees of freedom).
    max_iter : int
        Cap of the rejection loop.
    min_width : float
        Points whose RMS spread across their best line is below this (m) count as collinear.
    labels : sequence of str, optional
        Point names, kept in the result for reports.

    Returns
    -------
    FrameFit

    Raises
    ------
    InputError
        Shapes, NaN, mismatched counts, fewer than 3 points, collinear points, bad weights, or
        more than half the points flagged as outliers.
    """
    P, Q, w = _fit_inputs(P_nom, P_meas, weights, labels, outlier_k, min_width)
    n = len(P)
    inl = np.ones(n, dtype=bool)
    it = 0
    while True:
        it += 1
        X = _kabsch(P[inl], Q[inl], None if w is None else w[inl])
        res = Q - P @ X[:3, :3].T - X[:3, 3]
        dist = np.linalg.norm(res, axis=1)
        robust = float(_MAD_TO_SIGMA * np.median(np.abs(res[inl])))
        out = dist > max(outlier_k * robust, _OUTLIER_FLOOR)
        if not reject_outliers or it >= max_iter or np.array_equal(~out, inl):
            break
        if np.count_nonzero(out) * 2 > n:
            raise InputError(
                f"{np.count_nonzero(out)} of {n} points are outliers at {outlier_k:g} robust sigmas; "
                "check that nominal and measured points are paired in the same order."
            )
        inl = ~out
        if np.count_nonzero(inl) < 3:
            raise InputError("outlier rejection left fewer than 3 points.")
        _check_not_collinear(P[inl], "the points left after outlier rejection", min_width)
    d_in = dist[inl]
    m = len(d_in)
    wi = None if w is None else w[inl]
    ss = float(np.sum(d_in**2)) if wi is None else float(np.sum(wi * d_in**2) / np.mean(wi))
    sigma = float(np.sqrt(ss / (3 * m - 6))) if m > 2 else math.nan
    cov = _frame_covariance(X, P[inl], sigma, None if wi is None else wi / np.mean(wi))
    std = np.sqrt(np.diag(cov))
    return FrameFit(
        X=X, residuals=res, distances=dist, inliers=inl, outliers=out,
        rms=float(np.sqrt(np.mean(d_in**2))), rms_all=float(np.sqrt(np.mean(dist**2))), max_distance=float(d_in.max()),
        sigma=sigma, robust_sigma=robust, std_origin=std[:3], std_angle=std[3:], iterations=it, P_nom=P, P_meas=Q,
        labels=list(labels) if labels is not None else None, cov=cov,
        weights=None if w is None else w / np.mean(w[inl]),
    )


def frame_from_points(P_nom: ArrayLike, P_meas: ArrayLike) -> tuple[FloatArray, float]:
    """Best-fit rigid transform of nominal to measured points (all points, no rejection).

    Parameters
    ----------
    P_nom : (N, 3) float
        Nominal points, m.
    P_meas : (N, 3) float
        Measured points, m, paired by order.

    Returns
    -------
    X : (4, 4) float
        ``P_meas ~ X @ P_nom``, m.
    rms : float
        RMS of the residual distances, m.

    See :func:`fit_frame` for residuals, outliers and uncertainty.
    """
    r = fit_frame(P_nom, P_meas)
    return r.X, r.rms


def frame_from_three_points(
    p_origin: ArrayLike,
    p_x: ArrayLike,
    p_xy: ArrayLike,
    *,
    min_distance: float = 0.005,
) -> ThreePointFrame:
    """The 3-point work-object (user frame) method.

    Parameters
    ----------
    p_origin : (3,) float
        The frame's origin, m.
    p_x : (3,) float
        A point on the +X axis, m.
    p_xy : (3,) float
        A point in the XY plane on the +Y side, m.
    min_distance : float
        Refuse when the X point is closer than this to the origin, or the XY point closer than
        this to the X axis, m.

    Returns
    -------
    ThreePointFrame
        ``X`` is the frame in the measuring frame of the points.
    """
    P = _points(np.stack([np.asarray(v, dtype=np.float64).reshape(-1) for v in (p_origin, p_x, p_xy)]), "the 3 points")
    o, px, pxy = P
    ex = px - o
    L = float(np.linalg.norm(ex))
    if L < min_distance:
        raise InputError(f"the X point is {L * 1e3:.3f} mm from the origin; it must be at least {min_distance * 1e3:g} mm away.")
    x = ex / L
    v = pxy - o
    perp = v - (v @ x) * x
    h = float(np.linalg.norm(perp))
    if h < min_distance:
        raise InputError(
            f"the 3 points are collinear: the XY point is {h * 1e3:.3f} mm from the X axis "
            f"(needs at least {min_distance * 1e3:g} mm)."
        )
    y = perp / h
    z = np.cross(x, y)
    X = np.eye(4)
    X[:3, :3] = np.stack([x, y, z], axis=1)
    X[:3, 3] = o
    return ThreePointFrame(X=X, x_length=L, y_distance=h)


def base_from_points(P_W: ArrayLike, P_B: ArrayLike, **fit_options: Any) -> FrameFit:
    """Robot base in the world from the same points measured externally and reached by the robot.

    Parameters
    ----------
    P_W : (N, 3) float
        Points measured by a laser tracker / CMM in the world (or cell) frame, m.
    P_B : (N, 3) float
        The same points as reached by the robot's TCP, in the robot base, m (see
        :func:`robsim.calibrate.tcp_points` and :func:`robsim.calibrate.flange_poses_from_joints`).
    **fit_options
        Keyword options of :func:`fit_frame`.

    Returns
    -------
    FrameFit
        ``X`` is ``X_WB``, the robot base in the world.
    """
    return fit_frame(P_B, P_W, **fit_options)
