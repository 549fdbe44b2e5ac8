"""Numeric inverse kinematics of a serial chain (:class:`ChainKinematics`), compiled (numba, one
problem at a time with an analytic Jacobian: ``chain/lm.py``).

* Levenberg-Marquardt (damped least squares, Nielsen's gain-ratio damping update) on the flange
  error (position, rotation vector), the orientation weighted by a length of about a third of
  the chain's reach; converged when both errors are below 1e-10 m / 1e-10 rad, then one
  Gauss-Newton step more (errors end near 1e-15).
* Seeds: ``near`` first, then a deterministic Halton sequence inside the limits (one turn at most
  per revolute joint).
* Joint limits: a first pass iterates freely, except that a revolute joint leaving its range is
  moved back by a multiple of 2*pi when that fits (the pose is unchanged), and keeps the
  solutions inside the limits. This converges from far more seeds than clipping every iterate.
  Where it found nothing inside the limits for the ``near`` seed, or nothing at all for a target,
  those seeds run again with every iterate projected into the limits (box clipping).
* Output: each revolute joint moved to its 2*pi-equivalent nearest ``near`` inside the limits,
  duplicates (closer than 1e-6 rad) removed, the ``near`` solution first, the others by distance
  to ``near``, NaN rows where there are fewer solutions than ``n_branches``.
* :meth:`ChainKinematics.solve_near`: one solution per target, from ``near`` (the previous path
  point) or else the first Halton seed that converges, for path following.

Units: metres and radians; targets are flange poses in the base frame.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robsim.errors import InputError
from robsim.robots.chain.serial import _BLOCK, _TWO_PI, Chain
from robsim.spatial import FloatArray, as_poses

__all__ = ["ChainKinematics"]

_CLOSE_M = 0.05  # targets this close (and within _CLOSE_RAD) follow the previous target's branches
_CLOSE_RAD = 0.35


def _primes(n: int) -> list[int]:
    out: list[int] = []
    k = 2
    while len(out) < n:
        if all(k % p for p in out if p * p <= k):
            out.append(k)
        k += 1
    return out


def _halton(count: int, dim: int) -> FloatArray:
    """The first ``count`` points (index 1 on) of the Halton sequence in [0, 1)^dim."""
    out = np.empty((count, dim))
    idx = np.arange(1, count + 1)
    for j, base in enumerate(_primes(dim)):
        f = np.ones(count)
        r = np.zeros(count)
        i = idx.copy()
        while np.any(i > 0):
            f = f / base
            r = r + f * (i % base)
            i = i // base
        out[:, j] = r
    return out


class ChainKinematics:
    """Numeric-IK kinematics of a :class:`Chain`, with the solver protocol the Robot class wraps.

    Parameters
    ----------
    chain : Chain
    n_seeds : int
        Starting points per target: the ``near`` seed, then ``n_seeds - 1`` Halton points inside
        the limits.
    n_branches : int
        Maximum number of distinct solutions returned per target (rows of :meth:`solve`).
    max_iter : int
        Levenberg-Marquardt iterations per seed and phase (free, then projected into the limits
        where needed).
    tol_position, tol_angle : float
        Convergence tolerances on the flange position (m) and orientation (rad).
    rotation_weight : float, optional
        Metres per radian of orientation error in the least-squares cost; default 0.3 times
        the summed link offsets of the chain (about a third of its reach), which converges from
        more seeds than weighting metres and radians alike.
    """

    def __init__(
        self,
        chain: Chain,
        *,
        n_seeds: int = 16,
        n_branches: int = 8,
        max_iter: int = 50,
        tol_position: float = 1e-10,
        tol_angle: float = 1e-10,
        rotation_weight: float | None = None,
    ) -> None:
        if n_seeds < 1 or n_branches < 1 or max_iter < 1:
            raise InputError("n_seeds, n_branches and max_iter must be >= 1.")
        self.chain = chain
        self.n_seeds = int(n_seeds)
        self.n_branches = int(n_branches)
        self.max_iter = int(max_iter)
        self.tol_position = float(tol_position)
        self.tol_angle = float(tol_angle)
        if rotation_weight is None:
            lengths = np.linalg.norm(chain._X_pre[:, :3, 3], axis=-1).sum() + np.linalg.norm(chain._tail[:, 3])
            rotation_weight = float(np.clip(0.3 * lengths, 0.01, 10.0))
        self.rotation_weight = float(rotation_weight)
        self._halton = _halton(max(self.n_seeds - 1, 0), chain.dof)
        from robsim.robots.chain.lm import pack

        self._packed = pack(chain)

    @property
    def dof(self) -> int:
        return self.chain.dof

    def fk(self, q: ArrayLike) -> FloatArray:
        """``(..., dof) -> (..., 4, 4)`` flange in base, see :meth:`Chain.fk`."""
        return self.chain.fk(q)

    def link_poses(self, q: ArrayLike) -> FloatArray:
        """``(..., dof) -> (..., dof + 1, 4, 4)``, see :meth:`Chain.link_poses`."""
        return self.chain.link_poses(q)

    def jacobian(self, q: ArrayLike) -> FloatArray:
        """``(..., dof) -> (..., 6, dof)`` base frame, rows (v, omega), see :meth:`Chain.jacobian`."""
        return self.chain.jacobian(q)

    def joint_axes(self, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """``(..., dof) -> ((..., dof, 3), (..., dof, 3))`` joint origins and unit axes in the base,
        see :meth:`Chain.joint_axes`."""
        return self.chain.joint_axes(q)

    # ----------------------------------------------------------------------------------------

    def _check_limits(self, limits: ArrayLike | None) -> FloatArray:
        n = self.dof
        if limits is None:
            return self.chain.limits
        try:
            L = np.array(limits, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise InputError("joint limits must be numbers.") from exc
        if L.shape != (n, 2):
            raise InputError(f"joint limits must have shape ({n}, 2), got {L.shape}.")
        if np.any(np.isnan(L)) or np.any(L[:, 0] > L[:, 1]):
            raise InputError(f"joint limits must be lower <= upper without NaN, got {L.tolist()}.")
        return L

    def _project(self, q: FloatArray, lo: FloatArray, hi: FloatArray, clip: bool) -> FloatArray:
        """Bring joints into [lo, hi]: revolute ones by a multiple of 2*pi when that fits, then
        clip (``clip``) or leave the rest as they are."""
        rev = self.chain._is_rev
        if np.any(rev):
            over = np.ceil((q - hi) / _TWO_PI)
            under = np.ceil((lo - q) / _TWO_PI)
            shift = np.where(q > hi, -over, np.where(q < lo, under, 0.0)) * _TWO_PI
            q = np.where(rev, q + shift, q)
        return np.clip(q, lo, hi) if clip else q

    def _nearest_equivalent(self, q: FloatArray, ref: FloatArray, lo: FloatArray, hi: FloatArray) -> FloatArray:
        """Per revolute joint, the 2*pi-equivalent of ``q`` inside [lo, hi] nearest to ``ref``."""
        rev = self.chain._is_rev
        k = np.round((ref - q) / _TWO_PI)
        cand = q[..., None] + (k[..., None] + np.array([-1.0, 0.0, 1.0])) * _TWO_PI
        cand = np.concatenate([cand, q[..., None]], axis=-1)
        inside = (cand >= lo[:, None] - 1e-12) & (cand <= hi[:, None] + 1e-12)
        dist = np.where(inside, np.abs(cand - ref[..., None]), np.inf)
        best = np.take_along_axis(cand, np.argmin(dist, axis=-1)[..., None], axis=-1)[..., 0]
        return np.where(rev, best, q)

    def _flat(self, X_BF: ArrayLike, near: ArrayLike | None,
              limits: ArrayLike | None) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, tuple[int, ...]]:
        """Checked inputs of :meth:`solve`: flat targets ``(P, 4, 4)``, references ``(P, n)``,
        the limits ``lo, hi (n,)`` and the batch shape."""
        n = self.dof
        X = as_poses(X_BF, "X_BF")
        L = self._check_limits(limits)
        ref: FloatArray
        if near is None:
            ref = np.zeros(X.shape[:-2] + (n,))
        else:
            try:
                ref = np.asarray(near, dtype=np.float64)
            except (TypeError, ValueError) as exc:
                raise InputError("near must be an array of joint values.") from exc
            if ref.ndim == 0 or ref.shape[-1] != n or not np.all(np.isfinite(ref)):
                raise InputError(f"near must be finite joint values of shape (..., {n}), got shape {ref.shape}.")
        batch = np.broadcast_shapes(X.shape[:-2], ref.shape[:-1])
        Xf = np.ascontiguousarray(np.broadcast_to(X, batch + (4, 4)).reshape(-1, 4, 4))
        ref_f = np.broadcast_to(ref, batch + (n,)).reshape(-1, n)
        return Xf, ref_f, L[:, 0], L[:, 1], batch

    def _run(self, Xf: FloatArray, seeds: FloatArray, lo: FloatArray, hi: FloatArray,
             want: int) -> tuple[FloatArray, NDArray[np.bool_]]:
        """The compiled LM (``chain/lm.py``) from ``seeds (P, S, n)`` until ``want`` converged per
        target: ``(q (P, S, n), ok (P, S))``; little damping from the near seed (usually close to
        a solution), more from the spread-out ones."""
        from robsim.robots.chain.lm import solve_batch

        P, S, n = seeds.shape
        q = np.empty((P, S, n))
        ok = np.empty((P, S), dtype=np.bool_)
        solve_batch(np.ascontiguousarray(Xf), np.ascontiguousarray(seeds), np.ascontiguousarray(lo, dtype=np.float64),
                    np.ascontiguousarray(hi, dtype=np.float64), *self._packed, self.rotation_weight,
                    self.tol_position, self.tol_angle, self.max_iter, 1e-4, 0.1, int(want), q, ok)
        return q, ok

    def _seeds(self, ref_f: FloatArray, lo: FloatArray, hi: FloatArray) -> FloatArray:
        """``(P, S, n)``: ``near`` first, then Halton points in the limits (one turn at most per joint)."""
        P, S, n = ref_f.shape[0], self.n_seeds, self.dof
        s_lo = np.where(self.chain._is_rev, np.maximum(lo, -np.pi), np.maximum(lo, -1.0))
        s_hi = np.where(self.chain._is_rev, np.minimum(hi, np.pi), np.minimum(hi, 1.0))
        bad = s_lo > s_hi
        s_lo, s_hi = np.where(bad, lo, s_lo), np.where(bad, hi, s_hi)
        seeds = np.empty((P, S, n))
        seeds[:, 0] = ref_f
        if S > 1:
            seeds[:, 1:] = s_lo + (s_hi - s_lo) * self._halton
        return seeds

    def _follow(self, Xf: FloatArray, ref: FloatArray, lo: FloatArray, hi: FloatArray,
                batch: tuple[int, ...]) -> FloatArray:
        """:meth:`solve` for many targets and one ``near``: the branches followed along the batch's
        first axis (``chain/lm.py`` ``solve_path``), ``(P, n_branches, n)``."""
        from robsim.robots.chain.lm import solve_path

        stride = int(np.prod(batch[1:])) if len(batch) > 1 else 1
        seeds = np.ascontiguousarray(self._seeds(ref[None], lo, hi)[0])
        q = np.empty((Xf.shape[0], self.n_branches, self.dof))
        count = np.zeros(Xf.shape[0], dtype=np.int64)
        solve_path(Xf, seeds, stride, np.ascontiguousarray(lo, dtype=np.float64),
                   np.ascontiguousarray(hi, dtype=np.float64), *self._packed, self.rotation_weight,
                   self.tol_position, self.tol_angle, self.max_iter, _CLOSE_M, _CLOSE_RAD, q, count)
        return self._nearest_equivalent(q, ref, lo, hi)

    def _solve_flat(self, Xf: FloatArray, ref_f: FloatArray, lo: FloatArray, hi: FloatArray) -> FloatArray:
        """:meth:`solve` on flat targets ``Xf (P, 4, 4)`` and references ``ref_f (P, n)``."""
        P, n, S = Xf.shape[0], self.dof, self.n_seeds
        seeds = self._seeds(ref_f, lo, hi)
        q, ok = self._run(Xf, seeds, lo, hi, S)
        q = self._nearest_equivalent(q, ref_f[:, None, :], lo, hi)

        # order: the near seed first, then by distance to near; drop duplicates of earlier rows
        dist = np.linalg.norm(q - ref_f[:, None, :], axis=-1)
        dist[:, 0] = -1.0
        dist[~ok] = np.inf
        order = np.argsort(dist, axis=1, kind="stable")
        q = np.take_along_axis(q, order[:, :, None], axis=1)
        ok = np.take_along_axis(ok, order, axis=1)
        close = np.max(np.abs(q[:, :, None, :] - q[:, None, :, :]), axis=-1) < 1e-6  # (P, S, S)
        earlier = np.tri(S, S, -1, dtype=bool)  # [i, j] True for j < i
        dup = np.any(close & earlier & ok[:, None, :], axis=-1)
        keep = ok & ~dup
        rank = np.argsort(~keep, axis=1, kind="stable")[:, : self.n_branches]
        out = np.take_along_axis(q, rank[:, :, None], axis=1)
        valid = np.take_along_axis(keep, rank, axis=1)
        out[~valid] = np.nan
        if out.shape[1] < self.n_branches:
            pad = np.full((P, self.n_branches - out.shape[1], n), np.nan)
            out = np.concatenate([out, pad], axis=1)
        return out

    def solve(self, X_BF: ArrayLike, near: ArrayLike | None = None, limits: ArrayLike | None = None) -> FloatArray:
        """Numeric inverse kinematics: up to ``n_branches`` distinct solutions per target.

        Parameters
        ----------
        X_BF : (..., 4, 4) float
            Flange targets in the base frame, metres.
        near : (..., n) float, optional
            Preferred joints (rad/m), broadcast against the batch: the first seed, and the
            reference for choosing 2*pi-equivalents. Default: zero (moved into the limits).
        limits : (n, 2) float, optional
            Joint limits; default the chain's limits.

        Returns
        -------
        q : (..., n_branches, n) float
            Row 0 is the solution reached from ``near`` when that converged; the other rows hold
            the further distinct solutions (closer than 1e-6 rad counts as the same) sorted by
            distance to ``near``. Each revolute joint is the 2*pi-equivalent nearest ``near``
            inside the limits. Rows without a solution are NaN. Every solution reproduces the
            target to ``tol_position`` / ``tol_angle`` and lies inside the limits.

            With one ``near`` for many targets (None or ``(n,)``: a path), the batch's first axis
            is followed instead: a target within 5 cm and 0.35 rad of the one before it on that
            axis starts from that one's branches, each keeping its row (a branch search where
            none followed and at every 16th point, its new solutions in free rows);
            row 0 of the first target is still the one reached from ``near``.
        """
        n = self.dof
        Xf, ref_f, lo, hi, batch = self._flat(X_BF, near, limits)
        one_near = near is None or np.ndim(near) == 1
        if one_near and Xf.shape[0] > 1:
            return self._follow(Xf, ref_f[0], lo, hi, batch).reshape(batch + (self.n_branches, n))
        out = np.empty((Xf.shape[0], self.n_branches, n))
        # blocks of about 4096 seeds keep the working arrays in cache (3x faster than one block)
        step = max(1, _BLOCK // self.n_seeds)
        for k in range(0, Xf.shape[0], step):
            out[k : k + step] = self._solve_flat(Xf[k : k + step], ref_f[k : k + step], lo, hi)
        return out.reshape(batch + (self.n_branches, n))

    def solve_near(self, X_BF: ArrayLike, near: ArrayLike | None = None, limits: ArrayLike | None = None) -> FloatArray:
        """One solution per target, the one reached from ``near`` (path following: the previous
        point's joints), else from the first Halton seed that converges (multi-start).

        Parameters and units as for :meth:`solve`. Returns ``q (..., n)``: each revolute joint
        the 2*pi-equivalent nearest ``near`` inside the limits; NaN where no seed converged.
        """
        Xf, ref_f, lo, hi, batch = self._flat(X_BF, near, limits)
        q, ok = self._run(Xf, self._seeds(ref_f, lo, hi), lo, hi, 1)
        first = np.argmax(ok, axis=1)
        out = q[np.arange(q.shape[0]), first]
        out = self._nearest_equivalent(out, ref_f, lo, hi)
        out[~ok.any(axis=1)] = np.nan
        return out.reshape(batch + (self.dof,))
