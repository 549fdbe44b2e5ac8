"""Serial chains from Denavit-Hartenberg parameters, standard or modified (Craig).

Metres and radians; the chain's link frames are the DH frames.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from robsim.errors import InputError
from robsim.robots.chain.serial import Chain, Joint, _check_matrix
from robsim.spatial import FloatArray

__all__ = ["chain_from_dh"]


def _dh_standard(theta: float, d: float, a: float, alpha: float) -> FloatArray:
    """Rz(theta) Tz(d) Tx(a) Rx(alpha)."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0.0, sa, ca, d], [0.0, 0.0, 0.0, 1.0]])


def _dh_modified(theta: float, d: float, a: float, alpha: float) -> FloatArray:
    """Rx(alpha) Tx(a) Rz(theta) Tz(d) (Craig)."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st, 0.0, a], [st * ca, ct * ca, -sa, -d * sa], [st * sa, ct * sa, ca, d * ca], [0.0, 0.0, 0.0, 1.0]])


def chain_from_dh(
    d: ArrayLike,
    a: ArrayLike,
    alpha: ArrayLike,
    theta_offset: ArrayLike | None = None,
    *,
    convention: Literal["standard", "modified"] = "standard",
    sigma: ArrayLike | None = None,
    X_BF0: ArrayLike | None = None,
    X_LF: ArrayLike | None = None,
    limits: ArrayLike | None = None,
    names: Sequence[str] | None = None,
) -> Chain:
    """Build a :class:`Chain` from Denavit-Hartenberg parameters.

    Standard DH: ``X_{i-1,i} = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``. Modified (Craig) DH:
    ``X_{i-1,i} = Rx(alpha_i) Tx(a_i) Rz(theta_i) Tz(d_i)`` where ``a_i, alpha_i`` are the values
    *before* joint i in Craig's numbering (``a_{i-1}, alpha_{i-1}``). A revolute joint has
    ``theta_i = q_i + theta_offset_i``; a prismatic one ``d_i + q_i`` (``theta_offset`` still
    applies). The flange pose is ``X_BF = X_BF0 @ X_01 @ ... @ X_{n-1,n} @ X_LF``, and
    :meth:`Chain.link_poses` reports the DH frames ``X_BF0 @ X_01 @ ... @ X_{i-1,i}``.

    Parameters
    ----------
    d, a, alpha, theta_offset : (n,) float
        Metres and radians. ``theta_offset`` defaults to zeros.
    convention : {"standard", "modified"}
    sigma : (n,) int, optional
        0 revolute (default), 1 prismatic.
    X_BF0 : (4, 4) float, optional
        Frame 0 in the robot base frame (identity by default).
    X_LF : (4, 4) float, optional
        Flange in frame n (identity by default).
    limits : (n, 2) float, optional
        Joint limits (rad or m); unlimited by default.
    names : sequence of str, optional
        Joint names (default ``j1..jn``); link i is called ``link_i``, the base ``base_link``.
    """
    cols = []
    for key, v in (("d", d), ("a", a), ("alpha", alpha)):
        arr = np.asarray(v, dtype=np.float64).reshape(-1)
        if not np.all(np.isfinite(arr)):
            raise InputError(f"DH {key} contains NaN or infinite values.")
        cols.append(arr)
    n = cols[0].size
    off = np.zeros(n) if theta_offset is None else np.asarray(theta_offset, dtype=np.float64).reshape(-1)
    sig = np.zeros(n, dtype=int) if sigma is None else np.asarray(sigma).reshape(-1).astype(int)
    if n == 0 or any(c.size != n for c in (*cols, off, sig)):
        raise InputError(
            f"DH parameter lists must be non-empty and of equal length, got d {cols[0].size}, a {cols[1].size}, "
            f"alpha {cols[2].size}, theta_offset {off.size}, sigma {sig.size}."
        )
    if not np.all(np.isfinite(off)):
        raise InputError("DH theta_offset contains NaN or infinite values.")
    if not np.all(np.isin(sig, (0, 1))):
        raise InputError(f"DH sigma must hold 0 (revolute) or 1 (prismatic), got {sig.tolist()}.")
    if convention not in ("standard", "modified"):
        raise InputError(f"DH convention must be 'standard' or 'modified', got {convention!r}.")
    lim = None
    if limits is not None:
        lim = np.asarray(limits, dtype=np.float64)
        if lim.shape != (n, 2):
            raise InputError(f"DH limits must have shape ({n}, 2), got {lim.shape}.")
    if names is None:
        names = [f"j{i + 1}" for i in range(n)]
    if len(names) != n:
        raise InputError(f"DH names must have {n} entries, got {len(names)}.")
    dd, aa, al = cols
    X_0 = np.eye(4) if X_BF0 is None else _check_matrix(X_BF0, "X_BF0")
    links = ["base_link", *(f"link_{i + 1}" for i in range(n))]
    joints: list[Joint] = []
    offsets = []
    prev_post = X_0
    z = np.array([0.0, 0.0, 1.0])
    for i in range(n):
        if convention == "standard":
            # the motion (Rz(q) or Tz(q)) comes first, the rest of the DH step follows it
            pre, post = np.eye(4), _dh_standard(off[i], dd[i], aa[i], al[i])
        else:
            pre, post = _dh_modified(off[i], dd[i], aa[i], al[i]), np.eye(4)
        joints.append(
            Joint(
                name=names[i],
                kind="prismatic" if sig[i] else "revolute",
                X_PJ=prev_post @ pre,
                axis=z,
                parent=links[i],
                child=links[i + 1],
                limits=None if lim is None else (float(lim[i, 0]), float(lim[i, 1])),
            )
        )
        offsets.append(post)
        prev_post = post
    X_tail = prev_post @ (np.eye(4) if X_LF is None else _check_matrix(X_LF, "X_LF"))
    return Chain(joints, X_tail, link_offsets=np.stack(offsets))
