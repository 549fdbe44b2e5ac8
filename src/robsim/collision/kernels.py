"""Distance kernels: batched segment distances (numpy) and closed-form capsule-mesh distances (numba).

Coal's BVH traversal is exact too, but near a large mesh it tests many leaves through GJK at tens
of microseconds a query; the closed-form segment-triangle distance here, in a box tree of
Morton-ordered triangles (:class:`_MeshGrid`), takes a few. The clearance of a capsule is the
distance from its segment to the nearest triangle minus its radius: exact for any positive value;
when negative, minus the depth of the capsule's skin beyond the surface (at most the radius when
the segment crosses it). The broad-phase kernels bound placed pieces by capsules and boxes for all
states at once. Metres.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from robsim.spatial import FloatArray

__all__ = ["segment_distance"]


def segment_distance(p0: FloatArray, p1: FloatArray, q0: FloatArray, q1: FloatArray) -> FloatArray:
    """Distance between segments ``p0``-``p1`` and ``q0``-``q1`` (..., 3) -> (...), metres.

    Batched closest points of two segments (clamped parameters, degenerate segments handled).
    """
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a = np.einsum("...i,...i", d1, d1)
    e = np.einsum("...i,...i", d2, d2)
    f = np.einsum("...i,...i", d2, r)
    c = np.einsum("...i,...i", d1, r)
    b = np.einsum("...i,...i", d1, d2)
    eps = 1e-18
    denom = a * e - b * b
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(denom > eps * np.maximum(a * e, eps), np.clip((b * f - c * e) / denom, 0.0, 1.0), 0.0)
        s = np.where(a > eps, s, 0.0)
        t = np.where(e > eps, (b * s + f) / e, 0.0)
        s_lo = np.where(a > eps, np.clip(-c / a, 0.0, 1.0), 0.0)
        s_hi = np.where(a > eps, np.clip((b - c) / a, 0.0, 1.0), 0.0)
    s = np.where(t < 0.0, s_lo, np.where(t > 1.0, s_hi, s))
    t = np.clip(t, 0.0, 1.0)
    diff = (p0 + s[..., None] * d1) - (q0 + t[..., None] * d2)
    return np.sqrt(np.einsum("...i,...i", diff, diff))


@njit(cache=True, inline="always")
def _clamp01(x):  # noqa: ANN001, ANN202
    return 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)


@njit(cache=True)
def _seg_seg2(px, py, pz, qx, qy, qz, ax, ay, az, bx, by, bz):  # noqa: ANN001, ANN202, PLR0913
    """Squared distance between segments p-q and a-b (Ericson, Real-Time Collision Detection 5.1.9)."""
    d1x, d1y, d1z = qx - px, qy - py, qz - pz
    d2x, d2y, d2z = bx - ax, by - ay, bz - az
    rx, ry, rz = px - ax, py - ay, pz - az
    aa = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    eps = 1e-30
    if aa <= eps and e <= eps:
        return rx * rx + ry * ry + rz * rz
    if aa <= eps:
        s = 0.0
        t = _clamp01(f / e)
    else:
        c = d1x * rx + d1y * ry + d1z * rz
        if e <= eps:
            t = 0.0
            s = _clamp01(-c / aa)
        else:
            bb = d1x * d2x + d1y * d2y + d1z * d2z
            den = aa * e - bb * bb
            s = _clamp01((bb * f - c * e) / den) if den > eps * aa * e else 0.0
            t = (bb * s + f) / e
            if t < 0.0:
                t = 0.0
                s = _clamp01(-c / aa)
            elif t > 1.0:
                t = 1.0
                s = _clamp01((bb - c) / aa)
    wx = px + s * d1x - ax - t * d2x
    wy = py + s * d1y - ay - t * d2y
    wz = pz + s * d1z - az - t * d2z
    return wx * wx + wy * wy + wz * wz


@njit(cache=True, inline="always")
def _sq(x, y, z):  # noqa: ANN001, ANN202
    return x * x + y * y + z * z


@njit(cache=True, inline="always")
def _sq_along(x, y, z, s, ux, uy, uz):  # noqa: ANN001, ANN202
    """Squared length of (x, y, z) - s (ux, uy, uz)."""
    return _sq(x - s * ux, y - s * uy, z - s * uz)


@njit(cache=True, inline="always")
def _dots(x, y, z, ux, uy, uz, vx, vy, vz):  # noqa: ANN001, ANN202
    """(u . w, v . w) of w = (x, y, z)."""
    return ux * x + uy * y + uz * z, vx * x + vy * y + vz * z


@njit(cache=True)
def _pt_tri2(px, py, pz, T, t):  # noqa: ANN001, ANN202
    """Squared distance from point p to triangle t of T (Ericson 5.1.5: the Voronoi regions of the
    vertices a, b, c, then of the edges ab, ac, bc, then the face)."""
    ax, ay, az = T[t, 0], T[t, 1], T[t, 2]
    abx, aby, abz = T[t, 3] - ax, T[t, 4] - ay, T[t, 5] - az
    acx, acy, acz = T[t, 6] - ax, T[t, 7] - ay, T[t, 8] - az
    apx, apy, apz = px - ax, py - ay, pz - az
    bpx, bpy, bpz = px - T[t, 3], py - T[t, 4], pz - T[t, 5]
    cpx, cpy, cpz = px - T[t, 6], py - T[t, 7], pz - T[t, 8]
    d1, d2 = _dots(apx, apy, apz, abx, aby, abz, acx, acy, acz)
    d3, d4 = _dots(bpx, bpy, bpz, abx, aby, abz, acx, acy, acz)
    d5, d6 = _dots(cpx, cpy, cpz, abx, aby, abz, acx, acy, acz)
    if d1 <= 0.0 and d2 <= 0.0:
        return _sq(apx, apy, apz)
    if d3 >= 0.0 and d4 <= d3:
        return _sq(bpx, bpy, bpz)
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        return _sq_along(apx, apy, apz, d1 / (d1 - d3), abx, aby, abz)
    if d6 >= 0.0 and d5 <= d6:
        return _sq(cpx, cpy, cpz)
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        return _sq_along(apx, apy, apz, d2 / (d2 - d6), acx, acy, acz)
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return _sq_along(bpx, bpy, bpz, w, T[t, 6] - T[t, 3], T[t, 7] - T[t, 4], T[t, 8] - T[t, 5])
    den = 1.0 / (va + vb + vc)
    v = vb * den
    w = vc * den
    return _sq(apx - abx * v - acx * w, apy - aby * v - acy * w, apz - abz * v - acz * w)


@njit(cache=True)
def _seg_crosses_tri(px, py, pz, qx, qy, qz, T, t):  # noqa: ANN001, ANN202
    """Whether segment p-q meets triangle t (Moller-Trumbore with t in [0, 1])."""
    dx, dy, dz = qx - px, qy - py, qz - pz
    ax, ay, az = T[t, 0], T[t, 1], T[t, 2]
    e1x, e1y, e1z = T[t, 3] - ax, T[t, 4] - ay, T[t, 5] - az
    e2x, e2y, e2z = T[t, 6] - ax, T[t, 7] - ay, T[t, 8] - az
    hx, hy, hz = dy * e2z - dz * e2y, dz * e2x - dx * e2z, dx * e2y - dy * e2x
    det = e1x * hx + e1y * hy + e1z * hz
    if abs(det) < 1e-300:
        return False
    inv = 1.0 / det
    sx, sy, sz = px - ax, py - ay, pz - az
    u = inv * (sx * hx + sy * hy + sz * hz)
    if u < 0.0 or u > 1.0:
        return False
    qvx, qvy, qvz = sy * e1z - sz * e1y, sz * e1x - sx * e1z, sx * e1y - sy * e1x
    v = inv * (dx * qvx + dy * qvy + dz * qvz)
    if v < 0.0 or u + v > 1.0:
        return False
    tt = inv * (e2x * qvx + e2y * qvy + e2z * qvz)
    return 0.0 <= tt <= 1.0


@njit(cache=True)
def _seg_tri(px, py, pz, qx, qy, qz, T, t):  # noqa: ANN001, ANN202
    """Distance between segment p-q and triangle t: zero when they meet, else the nearest of the
    endpoints against the triangle and the segment against the three edges."""
    if _seg_crosses_tri(px, py, pz, qx, qy, qz, T, t):
        return 0.0
    d2 = min(_pt_tri2(px, py, pz, T, t), _pt_tri2(qx, qy, qz, T, t))
    for i, j in ((0, 3), (3, 6), (6, 0)):
        d2 = min(d2, _seg_seg2(px, py, pz, qx, qy, qz, T[t, i], T[t, i + 1], T[t, i + 2],
                               T[t, j], T[t, j + 1], T[t, j + 2]))
    return np.sqrt(d2)


@njit(cache=True)
def _pt_seg(x, y, z, px, py, pz, qx, qy, qz):  # noqa: ANN001, ANN202
    dx, dy, dz = qx - px, qy - py, qz - pz
    L = dx * dx + dy * dy + dz * dz
    t = 0.0 if L <= 1e-30 else _clamp01(((x - px) * dx + (y - py) * dy + (z - pz) * dz) / L)
    wx, wy, wz = x - px - t * dx, y - py - t * dy, z - pz - t * dz
    return np.sqrt(wx * wx + wy * wy + wz * wz)


@njit(cache=True)
def _box_seg_lb(lo, hi, node, px, py, pz, qx, qy, qz):  # noqa: ANN001, ANN202
    """Lower bound of the distance from segment p-q to the box of ``node``: the larger of the
    gap between the boxes and the segment's distance to the box's circumscribed sphere."""
    gx = max(lo[node, 0] - max(px, qx), min(px, qx) - hi[node, 0], 0.0)
    gy = max(lo[node, 1] - max(py, qy), min(py, qy) - hi[node, 1], 0.0)
    gz = max(lo[node, 2] - max(pz, qz), min(pz, qz) - hi[node, 2], 0.0)
    gap = np.sqrt(gx * gx + gy * gy + gz * gz)
    cx, cy, cz = 0.5 * (lo[node, 0] + hi[node, 0]), 0.5 * (lo[node, 1] + hi[node, 1]), 0.5 * (lo[node, 2] + hi[node, 2])
    ex, ey, ez = hi[node, 0] - cx, hi[node, 1] - cy, hi[node, 2] - cz
    sph = _pt_seg(cx, cy, cz, px, py, pz, qx, qy, qz) - np.sqrt(ex * ex + ey * ey + ez * ez)
    return max(gap, sph)


@njit(cache=True)
def _query(A, B, rad, reach, stop, T, cen, crad, lo, hi, n_leaf_base, leaf_size, n_tri):  # noqa: ANN001, ANN202
    """Clearance of each segment (A[k], B[k], radius rad[k]) to the mesh, exact below reach[k].

    Depth-first through the box tree (nearer child first), pruning boxes no closer than the best
    clearance so far. With stop[k] True the search ends at the first collision (clearance < 0).
    """
    K = A.shape[0]
    out = np.empty(K)
    stack = np.empty(128, np.int64)
    for k in range(K):
        px, py, pz = A[k, 0], A[k, 1], A[k, 2]
        qx, qy, qz = B[k, 0], B[k, 1], B[k, 2]
        r = rad[k]
        best = reach[k]
        top = 0
        stack[0] = 1
        top = 1
        while top > 0:
            top -= 1
            node = stack[top]
            if _box_seg_lb(lo, hi, node, px, py, pz, qx, qy, qz) - r >= best:
                continue
            if node >= n_leaf_base:
                first = (node - n_leaf_base) * leaf_size
                for t in range(first, min(first + leaf_size, n_tri)):
                    if _pt_seg(cen[t, 0], cen[t, 1], cen[t, 2], px, py, pz, qx, qy, qz) - crad[t] - r >= best:
                        continue
                    d = _seg_tri(px, py, pz, qx, qy, qz, T, t) - r
                    if d < best:
                        best = d
                if stop[k] and best < 0.0:
                    break
                continue
            a, b = 2 * node, 2 * node + 1
            la = _box_seg_lb(lo, hi, a, px, py, pz, qx, qy, qz)
            lb = _box_seg_lb(lo, hi, b, px, py, pz, qx, qy, qz)
            if la <= lb:
                stack[top] = b
                stack[top + 1] = a
            else:
                stack[top] = a
                stack[top + 1] = b
            top += 2
        out[k] = best
    return out


@njit(cache=True)
def _place_capsules(Xb, body, a, b):  # noqa: ANN001, ANN202
    """World endpoints (N, S, 3) of every piece's bounding segment from the body poses (N, nb, 4, 4)."""
    N, S = Xb.shape[0], body.shape[0]
    A = np.empty((N, S, 3))
    B = np.empty((N, S, 3))
    for n in range(N):
        for k in range(S):
            X = Xb[n, body[k]]
            for i in range(3):
                A[n, k, i] = X[i, 0] * a[k, 0] + X[i, 1] * a[k, 1] + X[i, 2] * a[k, 2] + X[i, 3]
                B[n, k, i] = X[i, 0] * b[k, 0] + X[i, 1] * b[k, 1] + X[i, 2] * b[k, 2] + X[i, 3]
    return A, B


@njit(cache=True)
def _self_bounds(A, B, ia, ib, rsum):  # noqa: ANN001, ANN202
    """(N, Q) capsule clearances of piece pairs (ia[q], ib[q]) minus rsum[q] (radii and margin)."""
    N, Q = A.shape[0], ia.shape[0]
    out = np.empty((N, Q))
    for n in range(N):
        for j in range(Q):
            p, q = A[n, ia[j]], B[n, ia[j]]
            u, v = A[n, ib[j]], B[n, ib[j]]
            out[n, j] = np.sqrt(_seg_seg2(p[0], p[1], p[2], q[0], q[1], q[2], u[0], u[1], u[2], v[0], v[1], v[2])) - rsum[j]
    return out


@njit(cache=True)
def _box_bounds(A, B, ia, r, lo, hi, margin):  # noqa: ANN001, ANN202
    """(N, Q) gaps between the boxes of capsules ia[q] (radius r[q]) and obstacle boxes, minus margin."""
    N, Q = A.shape[0], ia.shape[0]
    out = np.empty((N, Q))
    for n in range(N):
        for j in range(Q):
            k = ia[j]
            g2 = 0.0
            for i in range(3):
                a_lo = min(A[n, k, i], B[n, k, i]) - r[j]
                a_hi = max(A[n, k, i], B[n, k, i]) + r[j]
                g = max(lo[j, i] - a_hi, a_lo - hi[j, i], 0.0)
                g2 += g * g
            out[n, j] = np.sqrt(g2) - margin[j]
    return out


class _MeshGrid:
    """A static triangle mesh in the world frame in a box tree (Morton-ordered leaves of 8 triangles)."""

    def __init__(self, V_W: FloatArray, F: np.ndarray, *, leaf_size: int = 8) -> None:
        T = np.asarray(V_W, dtype=np.float64)[np.asarray(F)]  # (F, 3, 3)
        tlo, thi = T.min(axis=1), T.max(axis=1)
        c = 0.5 * (tlo + thi)
        lo, hi = c.min(axis=0), c.max(axis=0)
        qn = np.clip(((c - lo) / np.maximum(hi - lo, 1e-12) * 1023).astype(np.int64), 0, 1023)
        order = np.argsort(_morton(qn), kind="stable")
        T, tlo, thi = T[order], tlo[order], thi[order]
        self.T = np.ascontiguousarray(T.reshape(-1, 9))
        self.cen = np.ascontiguousarray(T.mean(axis=1))
        self.crad = np.sqrt(np.max(np.sum((T - self.cen[:, None]) ** 2, axis=-1), axis=1))
        n = len(T)
        n_leaves = -(-n // leaf_size)
        base = 1 << max(int(np.ceil(np.log2(max(n_leaves, 1)))), 0)
        box_lo = np.full((2 * base, 3), np.inf)
        box_hi = np.full((2 * base, 3), -np.inf)
        starts = np.arange(0, n, leaf_size)
        box_lo[base:base + n_leaves] = np.minimum.reduceat(tlo, starts, axis=0)
        box_hi[base:base + n_leaves] = np.maximum.reduceat(thi, starts, axis=0)
        i = base
        while i > 1:
            par = np.arange(i // 2, i)
            box_lo[par] = np.minimum(box_lo[2 * par], box_lo[2 * par + 1])
            box_hi[par] = np.maximum(box_hi[2 * par], box_hi[2 * par + 1])
            i //= 2
        # empty boxes (padding) never come closer than anything
        empty = ~np.isfinite(box_lo[:, 0])
        box_lo[empty] = 1e30
        box_hi[empty] = 1e30
        self.lo, self.hi = box_lo, box_hi
        self.base, self.leaf_size, self.n = base, leaf_size, n

    def clearance(self, A: FloatArray, B: FloatArray, rad: FloatArray, reach: FloatArray,
                  stop: np.ndarray) -> FloatArray:
        """(K,) clearances of segments A[k]-B[k] with radii rad[k] (m), exact below reach[k]."""
        if len(A) == 0:
            return np.zeros(0)
        return _query(np.ascontiguousarray(A, dtype=np.float64), np.ascontiguousarray(B, dtype=np.float64),
                      np.ascontiguousarray(rad, dtype=np.float64), np.ascontiguousarray(reach, dtype=np.float64),
                      np.ascontiguousarray(stop, dtype=np.bool_), self.T, self.cen, self.crad, self.lo, self.hi,
                      self.base, self.leaf_size, self.n)


def _morton(q: np.ndarray) -> np.ndarray:
    """30-bit Morton codes of (n, 3) integer coordinates in 0..1023."""
    def spread(v: np.ndarray) -> np.ndarray:
        v = v & 0x3FF
        v = (v | (v << 16)) & 0x030000FF
        v = (v | (v << 8)) & 0x0300F00F
        v = (v | (v << 4)) & 0x030C30C3
        v = (v | (v << 2)) & 0x09249249
        return v

    return (spread(q[:, 0]) << 2) | (spread(q[:, 1]) << 1) | spread(q[:, 2])
