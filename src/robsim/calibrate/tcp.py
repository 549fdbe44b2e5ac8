"""Tool centre point calibration: pivot (TCP), TCP&Z and TCP&Z,X from flange poses.

Flange poses ``X_BF`` (N, 4, 4) are tool0 (z out) in the robot's base, metres; the TCP ``t_FT``
is in the flange frame, metres. The method, its error figures and the rotation spread are in
``docs/calibration.md``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from robsim import spatial
from robsim.errors import InputError
from robsim.spatial import FloatArray

if TYPE_CHECKING:
    from robsim.robots.base import Robot

__all__ = ["TcpCalibration", "calibrate_tcp", "tcp_from_poses", "tcp_points", "flange_poses_from_joints"]

_MIN_POSES = 4


@dataclass(frozen=True)
class TcpCalibration:
    """Result of :func:`calibrate_tcp`.

    Attributes
    ----------
    t_FT : (3,) float
        TCP position in the flange frame, m.
    X_FT : (4, 4) float
        TCP pose in the flange frame, m. The rotation is the identity unless ``method`` is
        ``"TCP&Z"`` or ``"TCP&Z,X"``.
    c_B : (3,) float
        The fixed reference point in the robot base frame, m.
    residuals : (N, 3) float
        Per pose ``X_BF_i @ t_FT - c_B`` in the base frame, m.
    distances : (N,) float
        Norms of ``residuals``, m.
    rms : float
        Root mean square of ``distances``, m.
    sigma : float
        Per-axis noise estimated from the residuals, m.
    std_t_FT : (3,) float
        One-sigma uncertainty of ``t_FT`` per flange axis, m.
    spread : float
        Rotation spread of the poses (``docs/calibration.md``), rad.
    method : str
        ``"pivot"``, ``"TCP&Z"`` or ``"TCP&Z,X"``.
    z_skew, x_skew : float
        For TCP&Z(,X): how far the extra moves were from a pure translation (largest rotation
        against the reference pose, rad). ``x_skew`` also carries nothing for plain TCP&Z.
    xz_angle : float
        For TCP&Z,X: the angle between the measured X and Z move directions, rad (pi/2 ideally);
        NaN otherwise.
    """

    t_FT: FloatArray
    X_FT: FloatArray
    c_B: FloatArray
    residuals: FloatArray
    distances: FloatArray
    rms: float
    sigma: float
    std_t_FT: FloatArray
    spread: float
    method: str
    z_skew: float = math.nan
    x_skew: float = math.nan
    xz_angle: float = math.nan
    cov: FloatArray = field(default_factory=lambda: np.full((6, 6), np.nan), repr=False)
    """(6, 6) covariance of ``(t_FT, c_B)`` in m^2, from ``sigma``."""

    def covariance(self, sigma: float | None = None) -> FloatArray:
        """(6, 6) covariance of ``(t_FT, c_B)`` (m^2) for per-axis noise ``sigma`` (m); default
        the estimated one."""
        if sigma is None:
            return self.cov
        return self.cov * (sigma / self.sigma) ** 2 if self.sigma > 0 else np.full((6, 6), np.nan)


def _poses(X: ArrayLike, name: str) -> FloatArray:
    A = np.asarray(X, dtype=np.float64) if not isinstance(X, np.ndarray) else X
    if A.ndim == 3 and A.shape[1:] == (4, 4):
        bad = ~np.all(np.isfinite(A.reshape(len(A), 16)), axis=1)
        if np.any(bad):
            raise InputError(f"{name} has NaN or infinite values in pose {int(np.argmax(bad)) + 1}.")
    A = spatial.as_poses(A, name)
    if A.ndim != 3:
        raise InputError(f"{name} must have shape (N, 4, 4), got {A.shape}.")
    return A


def _unit(v: FloatArray) -> FloatArray:
    return v / np.linalg.norm(v)


@dataclass(frozen=True)
class _Pivot:
    """The least-squares pivot solution (the position part of a :class:`TcpCalibration`)."""

    t_FT: FloatArray
    c_B: FloatArray
    residuals: FloatArray
    distances: FloatArray
    rms: float
    sigma: float
    cov: FloatArray
    spread: float


def _pivot(X: FloatArray, min_spread: float) -> _Pivot:
    """Solve ``R_i t_FT + p_i = c_B`` for poses ``X`` (N, 4, 4), refusing a spread below ``min_spread``."""
    n = len(X)
    R = X[:, :3, :3]
    p = X[:, :3, 3]
    Rm = R - R.mean(axis=0)
    A = Rm.reshape(3 * n, 3)
    _, s, Vt = np.linalg.svd(A, full_matrices=False)
    spread = float(s[-1] / math.sqrt(n))
    if not spread >= min_spread:
        d = Vt[-1]
        raise InputError(
            f"the {n} poses are too similar to determine the TCP: rotation spread {spread:.4f} rad "
            f"< {min_spread:g} rad, undetermined along flange direction ({d[0]:.2f}, {d[1]:.2f}, {d[2]:.2f}); "
            "touch the point again with the tool turned about a different axis."
        )
    b = -(p - p.mean(axis=0)).reshape(3 * n)
    # lstsq via the SVD already computed
    t_FT = Vt.T @ ((Vt @ (A.T @ b)) / s**2)
    c_B = (np.einsum("nij,j->ni", R, t_FT) + p).mean(axis=0)
    res = np.einsum("nij,j->ni", R, t_FT) + p - c_B
    dist = np.linalg.norm(res, axis=1)
    sigma = float(np.sqrt(np.sum(dist**2) / (3 * n - 6)))
    # covariance of (t_FT, c_B) for the full system [R_i, -I]
    J = np.concatenate([R, np.broadcast_to(-np.eye(3), (n, 3, 3))], axis=2).reshape(3 * n, 6)
    cov = sigma**2 * np.linalg.inv(J.T @ J)
    return _Pivot(t_FT, c_B, res, dist, float(np.sqrt(np.mean(dist**2))), sigma, cov, spread)


def calibrate_tcp(
    X_BF: ArrayLike,
    *,
    X_BF_z: ArrayLike | None = None,
    X_BF_x: ArrayLike | None = None,
    ref_index: int = -1,
    min_spread: float = 0.05,
    max_turn: float = math.radians(0.5),
    min_move: float = 0.005,
) -> TcpCalibration:
    """Calibrate a tool centre point from flange poses touching one fixed point.

    Parameters
    ----------
    X_BF : (N, 4, 4) float
        Flange in base, m, N >= 4 poses that all put the TCP on the same fixed point from
        different orientations.
    X_BF_z : (4, 4) or (M, 4, 4) float, optional
        TCP&Z: flange poses reached from the reference pose ``X_BF[ref_index]`` by moving the tool
        along its +Z direction without turning it. The move direction (a line fit through the
        reference and these positions when M > 1) becomes the tool Z axis.
    X_BF_x : (4, 4) or (M, 4, 4) float, optional
        TCP&Z,X: the same for the tool's +X direction (needs ``X_BF_z``). X is made orthogonal to
        Z; ``xz_angle`` reports how orthogonal the moves were. Without it (TCP&Z) the tool X is the
        flange X axis made orthogonal to Z (the flange Y axis when Z lies within 26 deg of flange X).
    ref_index : int
        Which pose of ``X_BF`` the extra moves start from.
    min_spread : float
        Refuse when the rotation spread of the poses is below this, rad (``docs/calibration.md``).
    max_turn : float
        Refuse extra moves that turn the tool by more than this against the reference pose, rad.
    min_move : float
        Refuse extra moves shorter than this, m.

    Returns
    -------
    TcpCalibration

    Raises
    ------
    InputError
        Fewer than 4 poses, NaN, poses too similar, extra moves that turn or are too short.
    """
    X = _poses(X_BF, "X_BF")
    n = len(X)
    if n < _MIN_POSES:
        raise InputError(f"TCP calibration needs at least {_MIN_POSES} poses, got {n}.")
    piv = _pivot(X, min_spread)
    X_FT = np.eye(4)
    X_FT[:3, 3] = piv.t_FT
    method = "pivot"
    z_skew = x_skew = xz_angle = math.nan
    if X_BF_x is not None and X_BF_z is None:
        raise InputError("TCP&Z,X needs moves along the tool Z (X_BF_z, CSV role z) as well as along X.")
    if X_BF_z is not None:
        if not -n <= ref_index < n:
            raise InputError(f"ref_index {ref_index} is not a pose index for {n} poses.")
        X_FT[:3, :3], method, z_skew, x_skew, xz_angle = _tool_axes(X[ref_index], X_BF_z, X_BF_x, max_turn, min_move)
    return TcpCalibration(
        t_FT=piv.t_FT,
        X_FT=X_FT,
        c_B=piv.c_B,
        residuals=piv.residuals,
        distances=piv.distances,
        rms=piv.rms,
        sigma=piv.sigma,
        std_t_FT=np.sqrt(np.diag(piv.cov)[:3]),
        spread=piv.spread,
        method=method,
        z_skew=float(z_skew),
        x_skew=float(x_skew),
        xz_angle=xz_angle,
        cov=piv.cov,
    )


def _tool_axes(
    X_ref: FloatArray, X_BF_z: ArrayLike, X_BF_x: ArrayLike | None, max_turn: float, min_move: float
) -> tuple[FloatArray, str, float, float, float]:
    """``(R_FT (3, 3), method, z_skew, x_skew, xz_angle)`` of TCP&Z(,X) from the moves off ``X_ref``."""
    R_ref = X_ref[:3, :3]
    x_skew = xz_angle = math.nan
    z_B, z_skew = _move_direction(X_ref, X_BF_z, "X_BF_z (role z)", max_turn, min_move)
    z_F = R_ref.T @ z_B
    if X_BF_x is not None:
        x_B, x_skew = _move_direction(X_ref, X_BF_x, "X_BF_x (role x)", max_turn, min_move)
        x_F = R_ref.T @ x_B
        xz_angle = float(np.arccos(np.clip(x_F @ z_F, -1.0, 1.0)))
        if abs(xz_angle - math.pi / 2) > math.radians(60.0):
            raise InputError(
                f"the X and Z moves are {math.degrees(xz_angle):.1f} deg apart; they must be roughly "
                "perpendicular to define the tool orientation."
            )
        method = "TCP&Z,X"
    else:
        axes = np.eye(3)
        x_F = axes[0] if abs(z_F[0]) < 0.9 else axes[1]
        method = "TCP&Z"
    x_F = _unit(x_F - (x_F @ z_F) * z_F)
    y_F = np.cross(z_F, x_F)
    return np.stack([x_F, y_F, z_F], axis=1), method, z_skew, x_skew, xz_angle


def _move_direction(
    X_ref: FloatArray, X_moves: ArrayLike, name: str, max_turn: float, min_move: float
) -> tuple[FloatArray, float]:
    """Unit direction (base frame) of pure translations from ``X_ref`` to ``X_moves``; also the
    largest rotation of a move against the reference (rad)."""
    M = np.asarray(X_moves, dtype=np.float64)
    if M.shape == (4, 4):
        M = M[None]
    M = _poses(M, name)
    turn = spatial.angle_distance(X_ref, M)
    worst = float(turn.max())
    if worst > max_turn:
        k = int(np.argmax(turn)) + 1
        raise InputError(
            f"{name} move {k} turns the tool by {math.degrees(worst):.3f} deg; the moves must keep the "
            f"orientation of the reference pose (limit {math.degrees(max_turn):.3f} deg)."
        )
    P = np.concatenate([X_ref[None, :3, 3], M[:, :3, 3]])
    moves = P[1:] - P[0]
    reach = float(np.linalg.norm(moves, axis=1).max())
    if reach < min_move:
        raise InputError(f"{name} moves are only {reach * 1e3:.3f} mm long; move at least {min_move * 1e3:g} mm.")
    if len(M) == 1:
        d = moves[0]
    else:
        _, _, Vt = np.linalg.svd(P - P.mean(axis=0))
        d = Vt[0]
        if d @ moves.mean(axis=0) < 0:
            d = -d
    return _unit(d), worst


def tcp_from_poses(X_BF: ArrayLike) -> tuple[FloatArray, float]:
    """TCP position from flange poses touching one fixed point (pivot calibration).

    Parameters
    ----------
    X_BF : (N, 4, 4) float
        Flange in base, m, N >= 4 poses from different orientations.

    Returns
    -------
    t_FT : (3,) float
        TCP in the flange frame, m.
    rms : float
        RMS of the per-pose distances to the common point, m.

    See :func:`calibrate_tcp` for residuals, uncertainty and orientation.
    """
    r = calibrate_tcp(X_BF)
    return r.t_FT, r.rms


def tcp_points(X_BF: ArrayLike, t_FT: ArrayLike) -> FloatArray:
    """TCP positions ``(N, 3)`` in the base (m) for flange poses ``(N, 4, 4)`` and TCP ``(3,)`` (m)."""
    X = np.asarray(X_BF, dtype=np.float64)
    t = np.asarray(t_FT, dtype=np.float64).reshape(3)
    return np.einsum("...ij,j->...i", X[..., :3, :3], t) + X[..., :3, 3]


def flange_poses_from_joints(robot: Robot | str | os.PathLike[str], q: ArrayLike) -> FloatArray:
    """Flange poses ``(N, 4, 4)`` in the base (m) from joint values ``(N, n)`` (rad).

    ``robot`` is a :mod:`robsim.robots` id or path (loaded with ``robsim.robots.load``) or an
    object with ``dof`` and ``fk``.
    """
    if isinstance(robot, (str, os.PathLike)):
        from robsim import robots

        robot = robots.load(robot if isinstance(robot, str) else Path(robot))
    Q = np.asarray(q, dtype=np.float64)
    if Q.ndim != 2:
        raise InputError(f"joint values must have shape (N, n), got {Q.shape}.")
    dof = int(robot.dof)
    if Q.shape[1] != dof:
        raise InputError(f"the robot has {dof} joints but the joint values have {Q.shape[1]} columns.")
    if not np.all(np.isfinite(Q)):
        raise InputError("the joint values contain NaN or infinite values.")
    return np.asarray(robot.fk(Q), dtype=np.float64)
