"""Rigid transforms on batched arrays, quaternions, rotation vectors and vendor angle sets.

Conventions (see ARCHITECTURE.md):

* A pose is a float64 array of shape ``(..., 4, 4)``; ``X_AB`` is frame B expressed in frame A,
  so ``X_AC = X_AB @ X_BC``. A rotation is ``(..., 3, 3)``.
* Quaternions are ``(..., 4)`` in the order **(w, x, y, z)**. Functions that return quaternions
  return the canonical sign (``w >= 0``; for ``w == 0`` the first non-zero of x, y, z positive), so
  equal rotations give equal numbers.
* Angles are radians everywhere except in the vendor converters (``*_from_matrix`` /
  ``matrix_from_*`` for KUKA, Fanuc, Yaskawa, Stäubli, Kawasaki, Mitsubishi), which take and give
  **degrees** because that is how the controllers write them.

Euler angles
------------
``euler_from_matrix(R, "ZYX", intrinsic=True)`` returns (a, b, c) with
``R = R_Z(a) @ R_Y(b) @ R_X(c)`` (rotations about the moving axes, in order). Extrinsic sequences
rotate about the fixed axes: ``euler_from_matrix(R, "XYZ", intrinsic=False)`` gives (a, b, c) with
``R = R_Z(c) @ R_Y(b) @ R_X(a)``. Extraction goes through the quaternion (Bernardes and Viollet,
"Quaternion to Euler angles conversion: a direct, general and computationally efficient method",
PLoS ONE 17(11), 2022), which stays accurate next to gimbal lock. At gimbal lock only the sum or
difference of the outer angles is defined; RobSim then sets the *last* intrinsic angle (the first
extrinsic one) to zero and gives the whole rotation to the other outer angle. Middle angles lie in
[-90°, 90°] for Tait-Bryan sequences and [0°, 180°] for proper Euler sequences; outer angles in
(-180°, 180°].

Vendor angle sets (degrees)
---------------------------
========================  ===============================  =====================================
converter                 definition                       controllers
========================  ===============================  =====================================
``kuka_abc``              R = Rz(A) Ry(B) Rx(C)             KUKA KRL A,B,C; G-code (ISG/KUKA.CNC)
``fanuc_wpr``             R = Rz(R) Ry(P) Rx(W)             Fanuc W,P,R (fixed X, Y, Z)
``yaskawa_rxyz``          R = Rz(Rz) Ry(Ry) Rx(Rx)          Yaskawa INFORM Rx,Ry,Rz (as Fanuc)
``mitsubishi_abc``        R = Rz(C) Ry(B) Rx(A)             MELFA A,B,C (as Fanuc)
``staubli_rxyz``          R = Rx(rx) Ry(ry) Rz(rz)          Stäubli VAL3 rx,ry,rz (X, Y', Z'')
``kawasaki_oat``          R = Rz(O) Ry(A) Rz(T)             Kawasaki AS O,A,T (Z, Y', Z'')
``rpy``                   R = Rz(yaw) Ry(pitch) Rx(roll)    URDF / ROS roll-pitch-yaw (radians)
========================  ===============================  =====================================

Sources: each vendor's manual for its angle convention, checked against ``robodk.robomath`` and by
hand; the tests reproduce a table of reference poses.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robsim.errors import InputError

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

__all__ = [
    "as_poses",
    "pose",
    "rot_x",
    "rot_y",
    "rot_z",
    "transl",
    "compose",
    "invert",
    "interpolate",
    "position_distance",
    "angle_distance",
    "quat_from_matrix",
    "matrix_from_quat",
    "quat_multiply",
    "quat_conjugate",
    "quat_canonical",
    "quat_slerp",
    "rotvec_from_matrix",
    "matrix_from_rotvec",
    "euler_from_matrix",
    "matrix_from_euler",
    "rpy_from_matrix",
    "matrix_from_rpy",
    "kuka_abc_from_matrix",
    "matrix_from_kuka_abc",
    "fanuc_wpr_from_matrix",
    "matrix_from_fanuc_wpr",
    "yaskawa_rxyz_from_matrix",
    "matrix_from_yaskawa_rxyz",
    "mitsubishi_abc_from_matrix",
    "matrix_from_mitsubishi_abc",
    "staubli_rxyz_from_matrix",
    "matrix_from_staubli_rxyz",
    "kawasaki_oat_from_matrix",
    "matrix_from_kawasaki_oat",
    "circle_through",
    "circles_through",
    "ANGLE_SETS",
    "pose_from_vendor",
    "vendor_from_pose",
]

_AXIS = {"X": 0, "Y": 1, "Z": 2}


# --------------------------------------------------------------------------------------------
# validation and construction


def as_poses(X: ArrayLike, name: str = "pose") -> FloatArray:
    """Return ``X`` as a float64 ``(..., 4, 4)`` array of rigid transforms, or raise InputError.

    Checks shape, finiteness, the last row ``[0, 0, 0, 1]`` and orthonormality of the rotation
    block to 1e-6.
    """
    try:
        A = np.asarray(X, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be an array of 4x4 poses, got {type(X).__name__}.") from exc
    if A.ndim < 2 or A.shape[-2:] != (4, 4):
        raise InputError(f"{name} must have shape (..., 4, 4), got {A.shape}.")
    if not np.all(np.isfinite(A)):
        raise InputError(f"{name} contains NaN or infinite values.")
    if A.size and not np.allclose(A[..., 3, :], [0.0, 0.0, 0.0, 1.0], atol=1e-9):
        raise InputError(f"{name} must have the last row [0, 0, 0, 1].")
    R = A[..., :3, :3]
    if A.size:
        err = np.abs(R @ np.swapaxes(R, -1, -2) - np.eye(3)).max()
        if err > 1e-6 or np.any(np.linalg.det(R) < 0):
            raise InputError(f"{name} has a rotation block that is not a proper rotation (error {err:.2e}).")
    return A


def pose(R: ArrayLike | None = None, t: ArrayLike | None = None) -> FloatArray:
    """Build ``(..., 4, 4)`` poses from rotations ``(..., 3, 3)`` and translations ``(..., 3)``."""
    Ra = np.eye(3) if R is None else np.asarray(R, dtype=np.float64)
    ta = np.zeros(3) if t is None else np.asarray(t, dtype=np.float64)
    shape = np.broadcast_shapes(Ra.shape[:-2], ta.shape[:-1])
    X = np.zeros(shape + (4, 4))
    X[..., :3, :3] = Ra
    X[..., :3, 3] = ta
    X[..., 3, 3] = 1.0
    return X


def _rot(axis: int, angle: ArrayLike) -> FloatArray:
    a = np.asarray(angle, dtype=np.float64)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    return R


def rot_x(angle: ArrayLike) -> FloatArray:
    """Rotation matrices ``(..., 3, 3)`` about X by ``angle`` (rad)."""
    return _rot(0, angle)


def rot_y(angle: ArrayLike) -> FloatArray:
    """Rotation matrices ``(..., 3, 3)`` about Y by ``angle`` (rad)."""
    return _rot(1, angle)


def rot_z(angle: ArrayLike) -> FloatArray:
    """Rotation matrices ``(..., 3, 3)`` about Z by ``angle`` (rad)."""
    return _rot(2, angle)


def transl(t: ArrayLike) -> FloatArray:
    """Pure translations ``(..., 4, 4)`` from ``(..., 3)`` vectors (m)."""
    return pose(None, t)


def compose(*Xs: ArrayLike) -> FloatArray:
    """Product ``X0 @ X1 @ ...`` of broadcastable ``(..., 4, 4)`` poses."""
    if not Xs:
        return np.eye(4)
    out = np.asarray(Xs[0], dtype=np.float64)
    for X in Xs[1:]:
        out = out @ np.asarray(X, dtype=np.float64)
    return out


def invert(X: ArrayLike) -> FloatArray:
    """Inverse of rigid transforms ``(..., 4, 4)``: ``[R t] -> [R^T, -R^T t]`` (no general inverse)."""
    A = np.asarray(X, dtype=np.float64)
    Rt = np.swapaxes(A[..., :3, :3], -1, -2)
    out = np.zeros(A.shape)
    out[..., :3, :3] = Rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, A[..., :3, 3])
    out[..., 3, 3] = 1.0
    return out


def position_distance(X0: ArrayLike, X1: ArrayLike) -> FloatArray:
    """Euclidean distance ``(...)`` (m) between the origins of two pose batches."""
    A, B = np.asarray(X0, dtype=np.float64), np.asarray(X1, dtype=np.float64)
    return np.linalg.norm(A[..., :3, 3] - B[..., :3, 3], axis=-1)


def angle_distance(X0: ArrayLike, X1: ArrayLike) -> FloatArray:
    """Rotation angle ``(...)`` in [0, pi] (rad) of ``R0^T R1``; accepts poses or rotations.

    Computed from the quaternion of the relative rotation, which is accurate for small angles
    (the trace formula loses half the digits there).
    """
    A, B = np.asarray(X0, dtype=np.float64), np.asarray(X1, dtype=np.float64)
    R = np.swapaxes(A[..., :3, :3], -1, -2) @ B[..., :3, :3]
    q = quat_from_matrix(R)
    return 2.0 * np.arctan2(np.linalg.norm(q[..., 1:], axis=-1), np.abs(q[..., 0]))


# --------------------------------------------------------------------------------------------
# quaternions (w, x, y, z)


def quat_canonical(q: ArrayLike) -> FloatArray:
    """Normalise quaternions ``(..., 4)`` and pick the sign with ``w > 0`` (ties: first non-zero
    of x, y, z positive)."""
    Q = np.asarray(q, dtype=np.float64)
    Q = Q / np.linalg.norm(Q, axis=-1, keepdims=True)
    # the first component that is clearly non-zero decides the sign
    nz = np.abs(Q) > 1e-12
    first = np.argmax(nz, axis=-1)
    lead = np.take_along_axis(Q, first[..., None], axis=-1)
    return np.where(lead < 0, -Q, Q)


def quat_from_matrix(R: ArrayLike) -> FloatArray:
    """Quaternions ``(..., 4)`` (w, x, y, z), canonical sign, from rotations ``(..., 3, 3)``
    (or poses ``(..., 4, 4)``).

    Shepperd's method: the largest of the four diagonal combinations is used as the pivot, so no
    division by a small number happens anywhere.
    """
    A = np.asarray(R, dtype=np.float64)[..., :3, :3]
    m00, m01, m02 = A[..., 0, 0], A[..., 0, 1], A[..., 0, 2]
    m10, m11, m12 = A[..., 1, 0], A[..., 1, 1], A[..., 1, 2]
    m20, m21, m22 = A[..., 2, 0], A[..., 2, 1], A[..., 2, 2]
    cand = np.stack(
        [
            np.stack([1 + m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01], -1),
            np.stack([m21 - m12, 1 + m00 - m11 - m22, m01 + m10, m02 + m20], -1),
            np.stack([m02 - m20, m01 + m10, 1 - m00 + m11 - m22, m12 + m21], -1),
            np.stack([m10 - m01, m02 + m20, m12 + m21, 1 - m00 - m11 + m22], -1),
        ],
        -2,
    )
    diag = np.stack([1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22], -1)
    k = np.argmax(diag, axis=-1)
    q = np.take_along_axis(cand, k[..., None, None], axis=-2)[..., 0, :]
    return quat_canonical(q)


def matrix_from_quat(q: ArrayLike) -> FloatArray:
    """Rotations ``(..., 3, 3)`` from quaternions ``(..., 4)`` (w, x, y, z); normalises first."""
    Q = np.asarray(q, dtype=np.float64)
    n = np.linalg.norm(Q, axis=-1, keepdims=True)
    if np.any(~np.isfinite(n)) or np.any(n < 1e-12):
        raise InputError("a quaternion is zero or not finite.")
    w, x, y, z = np.moveaxis(Q / n, -1, 0)
    R = np.empty(Q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - w * z)
    R[..., 0, 2] = 2 * (x * z + w * y)
    R[..., 1, 0] = 2 * (x * y + w * z)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - w * x)
    R[..., 2, 0] = 2 * (x * z - w * y)
    R[..., 2, 1] = 2 * (y * z + w * x)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def quat_multiply(q1: ArrayLike, q2: ArrayLike) -> FloatArray:
    """Hamilton product ``q1 * q2`` of ``(..., 4)`` quaternions (w, x, y, z)."""
    a, b = np.asarray(q1, dtype=np.float64), np.asarray(q2, dtype=np.float64)
    w1, x1, y1, z1 = np.moveaxis(a, -1, 0)
    w2, x2, y2, z2 = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        -1,
    )


def quat_conjugate(q: ArrayLike) -> FloatArray:
    """Conjugate (inverse of a unit quaternion) of ``(..., 4)`` quaternions."""
    Q = np.array(q, dtype=np.float64)
    Q[..., 1:] *= -1
    return Q


def quat_slerp(q0: ArrayLike, q1: ArrayLike, s: ArrayLike) -> FloatArray:
    """Spherical linear interpolation along the shorter arc; ``s`` in [0, 1] broadcasts."""
    a = quat_canonical(q0)
    b = quat_canonical(q1)
    t = np.asarray(s, dtype=np.float64)
    dot = np.sum(a * b, axis=-1)
    b = np.where(dot[..., None] < 0, -b, b)
    dot = np.abs(dot)
    theta = np.arccos(np.clip(dot, -1.0, 1.0))
    sin_t = np.sin(theta)
    small = sin_t < 1e-9
    safe = np.where(small, 1.0, sin_t)
    w0 = np.where(small, 1.0 - t, np.sin((1.0 - t) * theta) / safe)
    w1 = np.where(small, t, np.sin(t * theta) / safe)
    q = w0[..., None] * a + w1[..., None] * b
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def interpolate(X0: ArrayLike, X1: ArrayLike, s: ArrayLike) -> FloatArray:
    """Interpolate poses: positions linearly, rotations by SLERP; ``s`` in [0, 1] broadcasts.

    ``interpolate(X0, X1, np.linspace(0, 1, n))`` with single poses gives ``(n, 4, 4)``.
    """
    A, B = np.asarray(X0, dtype=np.float64), np.asarray(X1, dtype=np.float64)
    t = np.asarray(s, dtype=np.float64)
    q = quat_slerp(quat_from_matrix(A), quat_from_matrix(B), t)
    p = A[..., :3, 3] + t[..., None] * (B[..., :3, 3] - A[..., :3, 3])
    return pose(matrix_from_quat(q), p)


# --------------------------------------------------------------------------------------------
# rotation vectors (axis * angle, rad; UR)


def rotvec_from_matrix(R: ArrayLike) -> FloatArray:
    """Rotation vectors ``(..., 3)`` (axis times angle in [0, pi], rad) from rotations/poses.

    For an angle of exactly pi both signs describe the rotation; the canonical quaternion decides.
    """
    q = quat_from_matrix(R)
    q = np.where(q[..., :1] < 0, -q, q)  # w >= 0 exactly, so the angle is in [0, pi]
    v = q[..., 1:]
    s = np.linalg.norm(v, axis=-1)
    w = q[..., 0]
    angle = 2.0 * np.arctan2(s, w)
    # angle / sin(angle / 2) -> 2 / w (1 + angle^2 / 24 ...) for small angles (there w ~ 1)
    small = s <= 1e-8
    scale = np.where(small, 2.0 / np.where(small, w, 1.0) * (1 + angle**2 / 24), angle / np.where(small, 1.0, s))
    return v * scale[..., None]


def matrix_from_rotvec(r: ArrayLike) -> FloatArray:
    """Rotations ``(..., 3, 3)`` from rotation vectors ``(..., 3)`` (rad), Rodrigues' formula."""
    v = np.asarray(r, dtype=np.float64)
    theta = np.linalg.norm(v, axis=-1)
    half = 0.5 * theta
    small = theta < 1e-8
    k = np.where(small, 0.5 - theta**2 / 48.0, np.sin(half) / np.where(small, 1.0, theta))
    q = np.concatenate([np.cos(half)[..., None], v * k[..., None]], axis=-1)
    return matrix_from_quat(q)


# --------------------------------------------------------------------------------------------
# Euler angles, any of the 12 sequences


def _parse_seq(seq: str) -> tuple[int, int, int]:
    s = seq.upper()
    if len(s) != 3 or any(ch not in _AXIS for ch in s) or s[0] == s[1] or s[1] == s[2]:
        raise InputError(f"Euler sequence {seq!r} is not one of the 12 valid sequences such as 'ZYX' or 'ZYZ'.")
    return _AXIS[s[0]], _AXIS[s[1]], _AXIS[s[2]]


def matrix_from_euler(angles: ArrayLike, seq: str, *, intrinsic: bool = True) -> FloatArray:
    """Rotations ``(..., 3, 3)`` from Euler angles ``(..., 3)`` (rad).

    Intrinsic ``seq = "ZYX"``: ``R = R_Z(a) @ R_Y(b) @ R_X(c)``. Extrinsic ``seq = "XYZ"``:
    ``R = R_Z(c) @ R_Y(b) @ R_X(a)`` (the first angle is applied first, about the fixed axis).
    """
    i, j, k = _parse_seq(seq)
    A = np.asarray(angles, dtype=np.float64)
    if A.shape[-1:] != (3,):
        raise InputError(f"Euler angles must have shape (..., 3), got {A.shape}.")
    R1, R2, R3 = _rot(i, A[..., 0]), _rot(j, A[..., 1]), _rot(k, A[..., 2])
    return R1 @ R2 @ R3 if intrinsic else R3 @ R2 @ R1


def euler_from_matrix(R: ArrayLike, seq: str, *, intrinsic: bool = True) -> FloatArray:
    """Euler angles ``(..., 3)`` (rad) of rotations ``(..., 3, 3)``; inverse of ``matrix_from_euler``.

    Gimbal lock: the last intrinsic (first extrinsic) angle is set to zero (module docstring).
    """
    i0, j0, k0 = _parse_seq(seq)
    if intrinsic:  # an intrinsic sequence is the reversed extrinsic one with the angles reversed
        i0, k0 = k0, i0
    A = np.asarray(R, dtype=np.float64)[..., :3, :3]
    q = quat_from_matrix(A)
    proper = i0 == k0
    i, j, k = i0, j0, (3 - i0 - j0 if proper else k0)
    eps = (i - j) * (j - k) * (k - i) / 2.0  # sign of the permutation (i, j, k)
    w = q[..., 0]
    qi, qj, qk = q[..., 1 + i], q[..., 1 + j], q[..., 1 + k] * eps
    if proper:
        a, b, c, d = w, qi, qj, qk
    else:
        a, b, c, d = w - qj, qi + qk, qj + w, qk - qi
    t2 = 2.0 * np.arctan2(np.hypot(c, d), np.hypot(a, b))
    lock = (np.abs(t2) < 1e-13) | (np.abs(t2 - np.pi) < 1e-13)
    tp = np.arctan2(b, a)
    tm = np.arctan2(d, c)
    t1 = tp - tm
    t3 = tp + tm
    if not proper:
        t3 = eps * t3
        t2 = t2 - np.pi / 2.0
    if np.any(lock):
        # R = R_k0(t3) R_j0(t2) R_i0(0): the remaining rotation about k0 carries everything
        M = A @ np.swapaxes(_rot(j0, t2), -1, -2)
        k1, k2 = (k0 + 1) % 3, (k0 + 2) % 3
        t1 = np.where(lock, 0.0, t1)
        t3 = np.where(lock, np.arctan2(M[..., k2, k1], M[..., k1, k1]), t3)
    out = np.stack([t1, t2, t3], axis=-1)
    out = np.mod(out + np.pi, 2.0 * np.pi) - np.pi
    out = np.where(out <= -np.pi + 1e-15, out + 2.0 * np.pi, out)  # (-pi, pi]
    if intrinsic:
        out = out[..., ::-1]
    return out


def rpy_from_matrix(R: ArrayLike) -> FloatArray:
    """Roll, pitch, yaw ``(..., 3)`` (rad) with ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (URDF)."""
    return euler_from_matrix(R, "XYZ", intrinsic=False)


def matrix_from_rpy(rpy: ArrayLike) -> FloatArray:
    """Rotations from roll, pitch, yaw ``(..., 3)`` (rad): ``Rz(yaw) Ry(pitch) Rx(roll)``."""
    return matrix_from_euler(rpy, "XYZ", intrinsic=False)


# --------------------------------------------------------------------------------------------
# circles


def circle_through(P0: np.ndarray, P1: np.ndarray, P2: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Centre (3,), unit normal (3,), radius and swept angle (rad, > 0 about the normal) of the
    circle from ``P0`` through ``P1`` to ``P2`` (m). InputError if the points are collinear."""
    a, b = P1 - P0, P2 - P0
    n = np.cross(a, b)
    nn = float(np.linalg.norm(n))
    if nn < 1e-12 * max(1.0, float(np.linalg.norm(a) * np.linalg.norm(b))):
        raise InputError("circle: start, via and end points are collinear.")
    # centre = P0 + (|a|^2 (b x n) + |b|^2 (n x a)) / (2 |n|^2)
    c = P0 + (np.dot(a, a) * np.cross(b, n) + np.dot(b, b) * np.cross(n, a)) / (2.0 * nn * nn)
    u = n / nn
    r = float(np.linalg.norm(P0 - c))

    def ang(P: np.ndarray) -> float:
        v0, v = P0 - c, P - c
        return math.atan2(float(np.dot(np.cross(v0, v), u)), float(np.dot(v0, v))) % (2 * math.pi)

    return c, u, r, ang(P2)


def circles_through(P0: np.ndarray, P1: np.ndarray, P2: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Batched :func:`circle_through`: (K, 3) points -> centres (K, 3), normals (K, 3), radii (K,),
    swept angles (K,). InputError if any triple is collinear."""
    a, b = P1 - P0, P2 - P0
    n = np.cross(a, b)
    nn = np.linalg.norm(n, axis=1)
    scale = np.maximum(1.0, np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
    if np.any(nn < 1e-12 * scale):
        raise InputError("circle: start, via and end points are collinear.")
    c = P0 + (np.sum(a * a, axis=1)[:, None] * np.cross(b, n) + np.sum(b * b, axis=1)[:, None] * np.cross(n, a)) / (
        2.0 * nn * nn)[:, None]
    u = n / nn[:, None]
    r = np.linalg.norm(P0 - c, axis=1)
    v0, v2 = P0 - c, P2 - c
    ang = np.arctan2(np.sum(np.cross(v0, v2) * u, axis=1), np.sum(v0 * v2, axis=1)) % (2 * math.pi)
    return c, u, r, ang


# --------------------------------------------------------------------------------------------
# vendor angle sets, degrees


def kuka_abc_from_matrix(R: ArrayLike) -> FloatArray:
    """KUKA A, B, C ``(..., 3)`` in deg: ``R = Rz(A) Ry(B) Rx(C)`` (Z, Y', X'')."""
    return np.degrees(euler_from_matrix(R, "ZYX"))


def matrix_from_kuka_abc(abc_deg: ArrayLike) -> FloatArray:
    """Rotations from KUKA A, B, C ``(..., 3)`` in deg."""
    return matrix_from_euler(np.radians(abc_deg), "ZYX")


def fanuc_wpr_from_matrix(R: ArrayLike) -> FloatArray:
    """Fanuc W, P, R ``(..., 3)`` in deg: rotations about the fixed X, Y, Z, ``R = Rz(R) Ry(P) Rx(W)``."""
    return np.degrees(euler_from_matrix(R, "XYZ", intrinsic=False))


def matrix_from_fanuc_wpr(wpr_deg: ArrayLike) -> FloatArray:
    """Rotations from Fanuc W, P, R ``(..., 3)`` in deg."""
    return matrix_from_euler(np.radians(wpr_deg), "XYZ", intrinsic=False)


def yaskawa_rxyz_from_matrix(R: ArrayLike) -> FloatArray:
    """Yaskawa Rx, Ry, Rz ``(..., 3)`` in deg: fixed X, Y, Z as Fanuc, ``R = Rz Ry Rx``."""
    return fanuc_wpr_from_matrix(R)


def matrix_from_yaskawa_rxyz(rxyz_deg: ArrayLike) -> FloatArray:
    """Rotations from Yaskawa Rx, Ry, Rz ``(..., 3)`` in deg."""
    return matrix_from_fanuc_wpr(rxyz_deg)


def mitsubishi_abc_from_matrix(R: ArrayLike) -> FloatArray:
    """Mitsubishi MELFA A, B, C ``(..., 3)`` in deg: fixed X, Y, Z, ``R = Rz(C) Ry(B) Rx(A)``."""
    return fanuc_wpr_from_matrix(R)


def matrix_from_mitsubishi_abc(abc_deg: ArrayLike) -> FloatArray:
    """Rotations from MELFA A, B, C ``(..., 3)`` in deg."""
    return matrix_from_fanuc_wpr(abc_deg)


def staubli_rxyz_from_matrix(R: ArrayLike) -> FloatArray:
    """Stäubli rx, ry, rz ``(..., 3)`` in deg: ``R = Rx(rx) Ry(ry) Rz(rz)`` (X, Y', Z'')."""
    return np.degrees(euler_from_matrix(R, "XYZ"))


def matrix_from_staubli_rxyz(rxyz_deg: ArrayLike) -> FloatArray:
    """Rotations from Stäubli rx, ry, rz ``(..., 3)`` in deg."""
    return matrix_from_euler(np.radians(rxyz_deg), "XYZ")


def kawasaki_oat_from_matrix(R: ArrayLike) -> FloatArray:
    """Kawasaki O, A, T ``(..., 3)`` in deg: ``R = Rz(O) Ry(A) Rz(T)`` (Z, Y', Z''), A in [0, 180]."""
    return np.degrees(euler_from_matrix(R, "ZYZ"))


def matrix_from_kawasaki_oat(oat_deg: ArrayLike) -> FloatArray:
    """Rotations from Kawasaki O, A, T ``(..., 3)`` in deg."""
    return matrix_from_euler(np.radians(oat_deg), "ZYZ")


AngleSet = tuple[Callable[[ArrayLike], FloatArray], Callable[[ArrayLike], FloatArray]]
"""``(angles_deg_from_matrix, matrix_from_angles_deg)``."""


class _AngleSets(Mapping[str, AngleSet]):
    """Vendor angle sets by name ``<vendor>_<angles>`` (the converters' names); a vendor's name alone
    stands for its one set (``"staubli"`` for ``"staubli_rxyz"``)."""

    def __init__(self, sets: dict[str, AngleSet]) -> None:
        self._sets = sets

    def _key(self, name: object) -> str | None:
        if not isinstance(name, str):
            return None
        if name in self._sets:
            return name
        found = [k for k in self._sets if k.partition("_")[0] == name]
        return found[0] if len(found) == 1 else None

    def __getitem__(self, name: str) -> AngleSet:
        key = self._key(name)
        if key is None:
            raise KeyError(name)
        return self._sets[key]

    def __contains__(self, name: object) -> bool:
        return self._key(name) is not None

    def __iter__(self) -> Iterator[str]:
        return iter(self._sets)

    def __len__(self) -> int:
        return len(self._sets)

    def register(self, name: str, to_angles: Callable[[ArrayLike], FloatArray],
                 from_angles: Callable[[ArrayLike], FloatArray]) -> None:
        """Add the angle set ``name`` (``<vendor>_<angles>``) of a vendor outside RobSim."""
        self._sets[name] = (to_angles, from_angles)


ANGLE_SETS = _AngleSets({
    "kuka_abc": (kuka_abc_from_matrix, matrix_from_kuka_abc),
    "fanuc_wpr": (fanuc_wpr_from_matrix, matrix_from_fanuc_wpr),
    "yaskawa_rxyz": (yaskawa_rxyz_from_matrix, matrix_from_yaskawa_rxyz),
    "mitsubishi_abc": (mitsubishi_abc_from_matrix, matrix_from_mitsubishi_abc),
    "staubli_rxyz": (staubli_rxyz_from_matrix, matrix_from_staubli_rxyz),
    "kawasaki_oat": (kawasaki_oat_from_matrix, matrix_from_kawasaki_oat),
    "rpy_deg": (lambda R: np.degrees(rpy_from_matrix(R)), lambda a: matrix_from_rpy(np.radians(a))),
})
"""Vendor angle sets by name: ``(angles_deg_from_matrix, matrix_from_angles_deg)``; a vendor's name
alone (``"kuka"``) selects its set."""


def _angle_set(name: str) -> AngleSet:
    try:
        return ANGLE_SETS[name]
    except KeyError:
        raise InputError(f"unknown angle set {name!r}; known: {', '.join(ANGLE_SETS)}.") from None


def vendor_from_pose(X: ArrayLike, angle_set: str) -> FloatArray:
    """``(..., 6)`` rows ``x, y, z`` (mm) and three angles (deg) of ``angle_set`` from poses (m)."""
    to_angles, _ = _angle_set(angle_set)
    A = np.asarray(X, dtype=np.float64)
    return np.concatenate([A[..., :3, 3] * 1000.0, to_angles(A)], axis=-1)


def pose_from_vendor(v: ArrayLike, angle_set: str) -> FloatArray:
    """Poses ``(..., 4, 4)`` (m) from ``(..., 6)`` rows ``x, y, z`` (mm) and angles (deg)."""
    _, from_angles = _angle_set(angle_set)
    V = np.asarray(v, dtype=np.float64)
    if V.shape[-1:] != (6,):
        raise InputError(f"a vendor pose must have 6 values (x, y, z, three angles), got shape {V.shape}.")
    return pose(from_angles(V[..., 3:]), V[..., :3] / 1000.0)
