"""Closed-form kinematics of ortho-parallel robots with a spherical wrist (OPW).

M. Brandstötter, A. Angerer, M. Hofbaur, "An Analytical Solution of the Inverse Kinematics
Problem of Industrial Serial Manipulators with an Ortho-parallel Basis and a Spherical Wrist",
Austrian Robotics Workshop 2014. Seven parameters (a1, a2, b, c1, c2, c3, c4, metres) describe
the arm; per-joint ``offsets`` and ``signs`` map the vendor's joint values to the paper's angles:
``theta = sign * q - offset`` (and back ``q = sign * (theta + offset)``), the convention of the
reference implementation opw_kinematics (``Jmeyer1292/opw_kinematics``, ``opw_kinematics_impl.h``).

Branch order (fixed): row ``b`` of the ``(..., 8, 6)`` output has

* shoulder = ``b >> 2 & 1``: 0 = wrist centre in front of axis 1, 1 = behind (over the top);
* elbow = ``b >> 1 & 1``: 0 = wrist centre in front of the line J2-J3 ("up"), 1 = behind;
* wrist = ``b & 1``: 0 = paper ``theta5 >= 0``, 1 = ``theta5 < 0`` (flipped: theta4 + pi,
  theta6 - pi).

These are the ABB cfx bits (4 * shoulder + 2 * elbow + wrist), so ``cfx == b`` for ABB robots.

Wrist singularity (``|sin theta5| < 1e-9``): only theta4 + theta6 (theta5 = 0) or theta4 - theta6
(theta5 = pi) is defined; theta4 is then kept at the value of ``near`` (0 without it) and theta6
takes the rest, so a path through the singularity does not spin J4.

IK runs in two numba-compiled passes (``cache=True``) around numpy's vectorised arctan2/arccos:
the first computes the arguments of every angle, numpy turns them into angles in one SIMD sweep,
the second assembles the eight rows; batches go through in chunks that stay in the cache.
"""

from __future__ import annotations

import math
from typing import Any

import numba as nb
import numpy as np

from robsim.spatial import FloatArray, IntArray

_TWO_PI = 2.0 * math.pi
_INV_TWO_PI = 1.0 / _TWO_PI
_SING = 1e-10


@nb.njit(cache=True, fastmath=False, nogil=True)
def _wrap_near(theta: float, near: float, lo: float, hi: float) -> float:
    """The 2*pi-equivalent of ``theta`` nearest ``near`` inside [lo, hi]; NaN if none."""
    x = theta + _TWO_PI * math.floor((near - theta) * _INV_TWO_PI + 0.5)
    if x >= lo - 1e-12 and x <= hi + 1e-12:
        return min(max(x, lo), hi)
    # the nearest representative is outside: the next one on the side of the range
    y = x + _TWO_PI if x < lo else x - _TWO_PI
    if y >= lo - 1e-12 and y <= hi + 1e-12:
        return min(max(y, lo), hi)
    return math.nan


@nb.njit(cache=True, inline="always", nogil=True)
def _model_angles(q, n, sgn, off):  # pragma: no cover - compiled
    """The six model angles ``sgn * q[n] - off`` (rad) of joint row ``n``: the controller's joint
    values turned into the kinematic model's (sign and zero offset per joint)."""
    return (sgn[0] * q[n, 0] - off[0], sgn[1] * q[n, 1] - off[1], sgn[2] * q[n, 2] - off[2],
            sgn[3] * q[n, 3] - off[3], sgn[4] * q[n, 4] - off[4], sgn[5] * q[n, 5] - off[5])


@nb.njit(cache=True, fastmath=False, nogil=True)
def _opw_fk_kernel(q, par, off, sgn, out):  # pragma: no cover - compiled
    a1, a2, b, c1, c2, c3, c4 = par[0], par[1], par[2], par[3], par[4], par[5], par[6]
    psi3 = math.atan2(a2, c3)
    k = math.sqrt(a2 * a2 + c3 * c3)
    cpsi, spsi = math.cos(psi3), math.sin(psi3)
    r0 = np.empty((3, 3))
    for n in range(q.shape[0]):
        t1, t2, t3, t4, t5, t6 = _model_angles(q, n, sgn, off)
        s1, co1, s2, co2 = math.sin(t1), math.cos(t1), math.sin(t2), math.cos(t2)
        s23, c23 = math.sin(t2 + t3), math.cos(t2 + t3)
        s4, co4, s5, co5 = math.sin(t4), math.cos(t4), math.sin(t5), math.cos(t5)
        s6, co6 = math.sin(t6), math.cos(t6)
        sp = s23 * cpsi + c23 * spsi
        cp = c23 * cpsi - s23 * spsi
        cx1 = c2 * s2 + k * sp + a1
        cz1 = c2 * co2 + k * cp + c1
        cx = cx1 * co1 - b * s1
        cy = cx1 * s1 + b * co1
        # R0c = Rz(t1) Ry(t2 + t3); Rce = Rz(t4) Ry(t5) Rz(t6)
        r0[0, 0] = co1 * c23
        r0[0, 1] = -s1
        r0[0, 2] = co1 * s23
        r0[1, 0] = s1 * c23
        r0[1, 1] = co1
        r0[1, 2] = s1 * s23
        r0[2, 0] = -s23
        r0[2, 1] = 0.0
        r0[2, 2] = c23
        e00 = co4 * co5 * co6 - s4 * s6
        e01 = -co4 * co5 * s6 - s4 * co6
        e02 = co4 * s5
        e10 = s4 * co5 * co6 + co4 * s6
        e11 = -s4 * co5 * s6 + co4 * co6
        e12 = s4 * s5
        e20 = -s5 * co6
        e21 = s5 * s6
        e22 = co5
        for i in range(3):
            out[n, i, 0] = r0[i, 0] * e00 + r0[i, 1] * e10 + r0[i, 2] * e20
            out[n, i, 1] = r0[i, 0] * e01 + r0[i, 1] * e11 + r0[i, 2] * e21
            out[n, i, 2] = r0[i, 0] * e02 + r0[i, 1] * e12 + r0[i, 2] * e22
        out[n, 0, 3] = cx + c4 * out[n, 0, 2]
        out[n, 1, 3] = cy + c4 * out[n, 1, 2]
        out[n, 2, 3] = cz1 + c4 * out[n, 2, 2]
        out[n, 3, 0] = 0.0
        out[n, 3, 1] = 0.0
        out[n, 3, 2] = 0.0
        out[n, 3, 3] = 1.0


_NA = 16  # atan2 slots: tmp1, tmp2, base2 front/back, then (t4, t5, t6) per (shoulder, elbow)
_CHUNK = 4096  # poses per pass: the work arrays stay in the cache


@nb.njit(cache=True, nogil=True)
def _opw_ik_args(X, near, par, off, sgn, Y, Xa, C, flags):  # pragma: no cover - compiled
    """Pass 1: everything but the angles. The arguments of every atan2 (``Y``, ``Xa`` (N, 16)) and
    acos (``C`` (N, 4)) go to arrays that numpy's vectorised arctan2/arccos turn into angles in one
    SIMD sweep (a scalar libm call per angle is ~8x slower); sines and cosines of the arm angles
    come from complex products of the half-way quantities, so no angle is needed here. ``flags``
    bits: 0/1 shoulder branch unreachable, 2..5 wrist singular for (shoulder, elbow)."""
    a1, a2, b, c1, c2, c3, c4 = par[0], par[1], par[2], par[3], par[4], par[5], par[6]
    kappa2 = a2 * a2 + c3 * c3
    kk = math.sqrt(kappa2)
    zpsi_c = complex(c3 / kk, -a2 / kk)
    c2_2 = c2 * c2
    tmp9 = 2.0 * c2 * kk
    one_near = near.shape[0] == 1
    rce = np.empty((3, 3))
    for n in range(X.shape[0]):
        nn = 0 if one_near else n
        r02, r12, r22 = X[n, 0, 2], X[n, 1, 2], X[n, 2, 2]
        cx = X[n, 0, 3] - c4 * r02
        cy = X[n, 1, 3] - c4 * r12
        cz = X[n, 2, 3] - c4 * r22
        rho2 = cx * cx + cy * cy
        nx1 = math.sqrt(max(rho2 - b * b, 0.0)) - a1
        Y[n, 0], Xa[n, 0] = cy, cx
        Y[n, 1], Xa[n, 1] = b, nx1 + a1
        rho = math.sqrt(rho2)
        tmp3 = cz - c1
        s1_2 = nx1 * nx1 + tmp3 * tmp3
        tmp4 = nx1 + 2.0 * a1
        s2_2 = tmp4 * tmp4 + tmp3 * tmp3
        s1 = math.sqrt(s1_2)
        s2 = math.sqrt(s2_2)
        Y[n, 2], Xa[n, 2] = nx1, tmp3
        Y[n, 3], Xa[n, 3] = tmp4, tmp3
        flag = 0
        for sh in range(2):
            if sh == 0:
                arg2 = (s1_2 + c2_2 - kappa2) / (2.0 * s1 * c2) if s1 > 0.0 else 2.0
                zbase = complex(tmp3 / s1, nx1 / s1) if s1 > 0.0 else complex(1.0, 0.0)
                arg3 = (s1_2 - c2_2 - kappa2) / tmp9
            else:
                arg2 = (s2_2 + c2_2 - kappa2) / (2.0 * s2 * c2) if s2 > 0.0 else 2.0
                zbase = complex(tmp3 / s2, -tmp4 / s2) if s2 > 0.0 else complex(1.0, 0.0)
                arg3 = (s2_2 - c2_2 - kappa2) / tmp9
            if rho > 1e-12:
                zc = complex(cx / rho, cy / rho)
                zb = complex((nx1 + a1) / rho, b / rho)
                z1 = zc * zb.conjugate() if sh == 0 else -(zc * zb)
                ct1, st1 = z1.real, z1.imag
            else:
                t1 = math.atan2(cy, cx) + (-math.atan2(b, nx1 + a1) if sh == 0 else math.atan2(b, nx1 + a1) - math.pi)
                ct1, st1 = math.cos(t1), math.sin(t1)
            ok = abs(arg2) <= 1.0 + 1e-10 and abs(arg3) <= 1.0 + 1e-10
            arg2 = min(max(arg2, -1.0), 1.0)
            arg3 = min(max(arg3, -1.0), 1.0)
            C[n, 2 * sh] = arg2
            C[n, 2 * sh + 1] = arg3
            if not ok:
                flag |= 1 << sh
                for el in range(2):
                    base = 4 + (sh * 2 + el) * 3
                    for k in range(3):
                        Y[n, base + k], Xa[n, base + k] = 0.0, 1.0
                continue
            za2 = complex(arg2, math.sqrt(1.0 - arg2 * arg2))
            za3 = complex(arg3, math.sqrt(1.0 - arg3 * arg3))
            for el in range(2):
                if el == 0:
                    z23 = zbase * za2.conjugate() * za3 * zpsi_c
                else:
                    z23 = zbase * za2 * za3.conjugate() * zpsi_c
                c23, s23 = z23.real, z23.imag
                for j in range(3):
                    v0, v1, v2 = X[n, 0, j], X[n, 1, j], X[n, 2, j]
                    aa = ct1 * v0 + st1 * v1
                    rce[0, j] = c23 * aa - s23 * v2
                    rce[1, j] = -st1 * v0 + ct1 * v1
                    rce[2, j] = s23 * aa + c23 * v2
                s5 = math.sqrt(rce[0, 2] * rce[0, 2] + rce[1, 2] * rce[1, 2])
                base = 4 + (sh * 2 + el) * 3
                if s5 >= _SING:
                    c4_, s4 = rce[0, 2] / s5, rce[1, 2] / s5
                    Y[n, base], Xa[n, base] = rce[1, 2], rce[0, 2]
                else:
                    near4 = sgn[3] * near[nn, 3] - off[3]
                    c4_, s4 = math.cos(near4), math.sin(near4)
                    Y[n, base], Xa[n, base] = s4, c4_
                    flag |= 1 << (2 + sh * 2 + el)
                Y[n, base + 1], Xa[n, base + 1] = c4_ * rce[0, 2] + s4 * rce[1, 2], rce[2, 2]
                Y[n, base + 2] = -s4 * rce[0, 0] + c4_ * rce[1, 0]
                Xa[n, base + 2] = -s4 * rce[0, 1] + c4_ * rce[1, 1]
        flags[n] = flag


@nb.njit(cache=True, nogil=True)
def _opw_ik_assemble(A, Ac, flags, near, par, off, sgn, lo, hi, out):  # pragma: no cover - compiled
    """Pass 2: the eight rows from the angles, each joint wrapped nearest ``near`` into the limits."""
    a2, c3 = par[1], par[5]
    psi3 = math.atan2(a2, c3)
    one_near = near.shape[0] == 1
    for n in range(A.shape[0]):
        nn = 0 if one_near else n
        flag = flags[n]
        for sh in range(2):
            if flag & (1 << sh):
                for row in range(sh * 4, sh * 4 + 4):
                    for j in range(6):
                        out[n, row, j] = math.nan
                continue
            t1 = A[n, 0] - A[n, 1] if sh == 0 else A[n, 0] + A[n, 1] - math.pi
            base2 = A[n, 2] if sh == 0 else -A[n, 3]
            acos2 = Ac[n, 2 * sh]
            acos3 = Ac[n, 2 * sh + 1]
            w1 = _wrap_near(sgn[0] * (t1 + off[0]), near[nn, 0], lo[0], hi[0])
            for el in range(2):
                if el == 0:
                    t2 = base2 - acos2
                    t3 = acos3 - psi3
                else:
                    t2 = base2 + acos2
                    t3 = -acos3 - psi3
                base = 4 + (sh * 2 + el) * 3
                t4, t5, t6 = A[n, base], A[n, base + 1], A[n, base + 2]
                sing = (flag >> (2 + sh * 2 + el)) & 1
                w2 = _wrap_near(sgn[1] * (t2 + off[1]), near[nn, 1], lo[1], hi[1])
                w3 = _wrap_near(sgn[2] * (t3 + off[2]), near[nn, 2], lo[2], hi[2])
                arm_ok = not (math.isnan(w1) or math.isnan(w2) or math.isnan(w3))
                for wr in range(2):
                    row = sh * 4 + el * 2 + wr
                    if wr == 0:
                        u4, u5, u6 = t4, t5, t6
                    elif sing:
                        u4, u5, u6 = t4, -t5, t6
                    else:
                        u4, u5, u6 = t4 + math.pi, -t5, t6 - math.pi
                    w4 = _wrap_near(sgn[3] * (u4 + off[3]), near[nn, 3], lo[3], hi[3])
                    w5 = _wrap_near(sgn[4] * (u5 + off[4]), near[nn, 4], lo[4], hi[4])
                    w6 = _wrap_near(sgn[5] * (u6 + off[5]), near[nn, 5], lo[5], hi[5])
                    if arm_ok and not (math.isnan(w4) or math.isnan(w5) or math.isnan(w6)):
                        out[n, row, 0], out[n, row, 1], out[n, row, 2] = w1, w2, w3
                        out[n, row, 3], out[n, row, 4], out[n, row, 5] = w4, w5, w6
                    else:
                        for j in range(6):
                            out[n, row, j] = math.nan

def _near_rows(near: np.ndarray, batch: tuple[int, ...]) -> np.ndarray:
    """``near`` as ``(1, 6)`` (one seed for all) or ``(N, 6)`` rows matching the flat batch."""
    nr = np.asarray(near, dtype=np.float64)
    if nr.ndim == 1:
        return np.ascontiguousarray(nr.reshape(1, -1))
    return np.ascontiguousarray(np.broadcast_to(nr, batch + nr.shape[-1:])).reshape(-1, nr.shape[-1])


def two_pass_ik(X: np.ndarray, near: np.ndarray, limits: np.ndarray, n_atan2: int, n_acos: int,
                args: Any, assemble: Any) -> FloatArray:
    """Drive a two-pass closed-form IK over a batch in cache-sized chunks.

    ``args(X_k, near_k, Y, Xa, C, F)`` fills the arguments of ``n_atan2`` atan2 and ``n_acos``
    acos per pose and flags; numpy's vectorised arctan2/arccos turn them into angles;
    ``assemble(A, Ac, F, near_k, lo, hi, out_k)`` writes the eight rows. Used by the OPW and
    the UR solvers. ``X`` (..., 4, 4) -> (..., 8, 6).
    """
    Xc = np.ascontiguousarray(X, dtype=np.float64)
    flat = Xc.reshape(-1, 4, 4)
    nr = _near_rows(near, Xc.shape[:-2])
    N = flat.shape[0]
    out = np.empty((N, 8, 6))
    lo = np.ascontiguousarray(limits[:, 0], dtype=np.float64)
    hi = np.ascontiguousarray(limits[:, 1], dtype=np.float64)
    m = max(min(_CHUNK, N), 1)
    Y, Xa, A = np.empty((m, n_atan2)), np.empty((m, n_atan2)), np.empty((m, n_atan2))
    C, Ac, F = np.empty((m, n_acos)), np.empty((m, n_acos)), np.empty(m, dtype=np.int64)
    for s in range(0, N, _CHUNK):
        e = min(s + _CHUNK, N)
        k = e - s
        nrs = nr if nr.shape[0] == 1 else nr[s:e]
        args(flat[s:e], nrs, Y[:k], Xa[:k], C[:k], F[:k])
        np.arctan2(Y[:k], Xa[:k], out=A[:k])
        np.arccos(C[:k], out=Ac[:k])
        assemble(A[:k], Ac[:k], F[:k], nrs, lo, hi, out[s:e])
    return out.reshape(Xc.shape[:-2] + (8, 6))


class OPWKinematics:
    """Closed-form OPW kinematics for one robot (the Robot class wraps it).

    Parameters
    ----------
    a1, a2, b, c1, c2, c3, c4 : float
        The seven OPW parameters in metres.
    offsets, signs : (6,) float
        ``theta_paper = sign * q - offset`` (offsets in rad).
    """

    dof = 6
    n_branches = 8

    def __init__(self, a1: float, a2: float, b: float, c1: float, c2: float, c3: float, c4: float,
                 offsets: np.ndarray, signs: np.ndarray) -> None:
        self.par = np.array([a1, a2, b, c1, c2, c3, c4], dtype=np.float64)
        self.offsets = np.asarray(offsets, dtype=np.float64).copy()
        self.signs = np.asarray(signs, dtype=np.float64).copy()

    # -- closed forms ---------------------------------------------------------------------------

    def fk(self, q: np.ndarray) -> FloatArray:
        """``(..., 6)`` rad -> ``(..., 4, 4)`` flange in base (m)."""
        Q = np.ascontiguousarray(q, dtype=np.float64)
        flat = Q.reshape(-1, 6)
        out = np.empty((flat.shape[0], 4, 4))
        _opw_fk_kernel(flat, self.par, self.offsets, self.signs, out)
        return out.reshape(Q.shape[:-1] + (4, 4))

    def solve(self, X: np.ndarray, near: np.ndarray, limits: np.ndarray) -> FloatArray:
        """``(..., 4, 4)`` -> ``(..., 8, 6)``: branch rows, joints nearest ``near`` inside ``limits``."""
        return two_pass_ik(
            X, near, limits, _NA, 4,
            lambda Xk, nk, Y, Xa, C, F: _opw_ik_args(Xk, nk, self.par, self.offsets, self.signs, Y, Xa, C, F),
            lambda A, Ac, F, nk, lo, hi, out: _opw_ik_assemble(A, Ac, F, nk, self.par, self.offsets, self.signs,
                                                               lo, hi, out),
        )

    # -- geometry ------------------------------------------------------------------------------

    def paper_angles(self, q: np.ndarray) -> FloatArray:
        """Paper angles ``theta = sign * q - offset`` ``(..., 6)`` rad."""
        return self.signs * np.asarray(q, dtype=np.float64) - self.offsets

    def wrist_centre_arm(self, q: np.ndarray) -> tuple[FloatArray, FloatArray]:
        """Wrist centre in the arm plane of the A1 frame: ``(x, z)`` (m), each ``(...)``."""
        a1, a2, _b, c1, c2, c3, _c4 = self.par
        t = self.paper_angles(q)
        psi3 = np.arctan2(a2, c3)
        k = np.hypot(a2, c3)
        x = c2 * np.sin(t[..., 1]) + k * np.sin(t[..., 1] + t[..., 2] + psi3) + a1
        z = c2 * np.cos(t[..., 1]) + k * np.cos(t[..., 1] + t[..., 2] + psi3) + c1
        return x, z

    def config_bits(self, q: np.ndarray) -> tuple[IntArray, IntArray, IntArray]:
        """Shoulder, elbow and wrist bits ``(...)`` (int) as in the module docstring."""
        a2, c3 = self.par[1], self.par[5]
        t = self.paper_angles(q)
        x, _ = self.wrist_centre_arm(q)
        shoulder = (x < 0).astype(np.int64)
        elbow = (np.sin(t[..., 2] + np.arctan2(a2, c3)) < 0).astype(np.int64)
        wrist = (np.sin(t[..., 4]) < 0).astype(np.int64)
        return shoulder, elbow, wrist

    def singularity_measures(self, q: np.ndarray) -> dict[str, FloatArray]:
        """Distances to the three singularities ``(...)``: ``wrist`` = |sin theta5|, ``shoulder``
        = wrist-centre distance from the J1 axis (m), ``elbow`` = |sin(theta3 + psi3)|."""
        a1, a2, b, c1, c2, c3, c4 = self.par
        t = self.paper_angles(q)
        x, _ = self.wrist_centre_arm(q)
        return {
            "wrist": np.abs(np.sin(t[..., 4])),
            "shoulder": np.hypot(x, b),
            "elbow": np.abs(np.sin(t[..., 2] + np.arctan2(a2, c3))),
        }

    def link_poses(self, q: np.ndarray) -> FloatArray:
        """Frames of the base and the six moving links ``(..., 7, 4, 4)`` in the OPW base (m).

        Link i's frame sits on joint i's axis: J1 at the base origin, J2 at the shoulder, J3 at
        the elbow, J4 on the forearm axis level with the elbow, J5 at the wrist centre, J6 at
        the flange; at the paper zero all frames are parallel to the base (arm straight up).
        """
        a1, a2, b, c1, c2, c3, c4 = self.par
        t = self.paper_angles(q)
        shape = t.shape[:-1]
        out = np.zeros(shape + (7, 4, 4))
        out[..., 0, :, :] = np.eye(4)
        steps = [
            (np.array([0.0, 0.0, 0.0]), 2),
            (np.array([a1, b, c1]), 1),
            (np.array([0.0, 0.0, c2]), 1),
            (np.array([a2, 0.0, 0.0]), 2),
            (np.array([0.0, 0.0, c3]), 1),
            (np.array([0.0, 0.0, c4]), 2),
        ]
        from robsim.spatial import rot_y, rot_z

        T = np.broadcast_to(np.eye(4), shape + (4, 4)).copy()
        for i, (offset, axis) in enumerate(steps):
            Tj = np.zeros(shape + (4, 4))
            Tj[..., :3, :3] = rot_z(t[..., i]) if axis == 2 else rot_y(t[..., i])
            Tj[..., :3, 3] = offset
            Tj[..., 3, 3] = 1.0
            T = T @ Tj
            out[..., i + 1, :, :] = T
        return out

    def joint_axes(self, q: np.ndarray) -> tuple[FloatArray, FloatArray]:
        """Points on and unit directions of the six joint axes ``(..., 6, 3)`` in the OPW base,
        with the vendor's positive sense (the sign corrections applied)."""
        L = self.link_poses(q)
        idx = np.array([2, 1, 1, 2, 1, 2])
        dirs = np.stack([L[..., i + 1, :3, idx[i]] for i in range(6)], axis=-2) * self.signs[:, None]
        return L[..., 1:, :3, 3], dirs
