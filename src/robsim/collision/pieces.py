"""Coal pieces: the geometry of every body and obstacle as coal objects with bounding capsules.

* Primitives (capsules, cylinders, boxes) become coal primitives: exact and fast.
* Meshes become a BVH of their triangles (a mesh need not be watertight: distances are to its
  triangles; a body wholly inside a closed mesh without touching a triangle is not seen), or their
  convex hull (conservative: the hull contains the mesh; used for robot link meshes).
* Each piece carries a bounding capsule in its body frame for the broad phase.
* The tool in process states is the tool without its tip (:func:`_clip_tool_pieces`).

Metres; ``X_BS`` is a piece's frame S in its body frame B.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robsim.collision.shapes import _mesh_arrays
from robsim.errors import InputError
from robsim.robots.geometry import Shape, shape_mesh
from robsim.spatial import FloatArray, as_poses

__all__ = ["distance_between"]


@dataclass
class _Piece:
    """One coal geometry fixed to a body: ``X_BS`` its frame in the body frame, a bounding capsule
    (segment ``a``-``b`` in the body frame, radius ``rho``) for the broad phase; ``swept`` when
    that capsule is the shape itself (capsules, spheres), whose distances are then closed-form;
    ``mesh`` the (V, F) of a BVH piece."""

    geom: Any
    X_BS: FloatArray
    a: FloatArray
    b: FloatArray
    rho: float
    bvh: bool
    swept: bool = False
    mesh: tuple[FloatArray, np.ndarray] | None = None


def _frame_z(p: np.ndarray, d: np.ndarray) -> FloatArray:
    """A frame at ``p`` whose z axis is ``d`` (coal capsules and cylinders lie along z)."""
    z = np.asarray(d, dtype=np.float64)
    z = z / max(float(np.linalg.norm(z)), 1e-15)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    X = np.eye(4)
    X[:3, :3] = np.stack([x, np.cross(z, x), z], axis=1)
    X[:3, 3] = p
    return X


def _box_capsule(lo: np.ndarray, hi: np.ndarray, X: FloatArray) -> tuple[FloatArray, FloatArray, float]:
    """Bounding capsule (in the frame of ``X``) of the box [lo, hi] given in the frame ``X``."""
    c, h = 0.5 * (lo + hi), 0.5 * (hi - lo)
    k = int(np.argmax(h))
    e = np.zeros(3)
    e[k] = h[k]
    rho = float(np.sqrt(np.sum(np.delete(h, k) ** 2)))
    a, b = c - e, c + e
    return X[:3, :3] @ a + X[:3, 3], X[:3, :3] @ b + X[:3, 3], rho


def _shape_piece(s: Shape) -> _Piece:
    """A coal primitive for a geometry Shape given in a body frame."""
    import coal

    if s.kind == "capsule":
        p0, p1 = np.asarray(s.p0, float), np.asarray(s.p1, float)
        L = float(np.linalg.norm(p1 - p0))
        X = _frame_z(0.5 * (p0 + p1), p1 - p0 if L > 1e-12 else np.array([0.0, 0.0, 1.0]))
        return _Piece(coal.Capsule(s.radius, L), X, p0, p1, float(s.radius), False, swept=True)
    if s.kind == "cylinder":
        c, ax = np.asarray(s.p0, float), np.asarray(s.axis, float)
        X = _frame_z(c, ax)
        z = X[:3, 2] * 0.5 * s.length
        return _Piece(coal.Cylinder(s.radius, s.length), X, c - z, c + z, float(s.radius), False)
    if s.kind == "box":
        size = np.asarray(s.size, float)
        X = np.eye(4)
        X[:3, 3] = s.p0
        a, b, rho = _box_capsule(-0.5 * size, 0.5 * size, X)
        return _Piece(coal.Box(*size), X, a, b, rho, False)
    raise InputError(f"unknown shape kind {s.kind!r} (expected capsule, cylinder or box).")


def _bvh(V: np.ndarray, F: np.ndarray) -> Any:
    import coal

    m = coal.BVHModelOBBRSS()
    m.beginModel(len(F), len(V))
    m.addVertices(np.ascontiguousarray(V, dtype=np.float64))
    m.addTriangles(np.ascontiguousarray(F, dtype=np.int64))
    m.endModel()
    return m


def _hull(V: np.ndarray) -> Any:
    import coal

    pts = coal.StdVec_Vec3s()
    pts.extend(list(np.ascontiguousarray(V, dtype=np.float64)))
    return coal.Convex.convexHull(pts, True, "Qt")


def _mesh_piece(V: np.ndarray, F: np.ndarray, *, hull: bool) -> _Piece:
    used = V[np.unique(F)]
    lo, hi = used.min(axis=0), used.max(axis=0)
    a, b, rho = _box_capsule(lo, hi, np.eye(4))
    geom = _hull(used) if hull else _bvh(V, F)
    return _Piece(geom, np.eye(4), a, b, rho, not hull, mesh=None if hull else (V, F))


def _clip_tool_pieces(tool_shapes: list[Shape], mesh: tuple[np.ndarray, np.ndarray] | None,
                      X_FT: FloatArray, zone: float) -> list[_Piece]:
    """The tool without its tip: everything farther than ``zone`` behind the TCP along the tool axis.

    Primitives along the tool axis are cut at the plane: a cylinder is shortened, a capsule is
    shortened so that its rounded end touches the plane. Other primitives and meshes are tessellated
    and sliced by the plane, left open at the cut: a BVH of triangles, which meets every
    workpiece surface that crosses the shank's skin.
    """
    z_F = X_FT[:3, 2]
    # cut plane: points x with z_F . (x - o) <= 0 are kept (the shank side)
    o = X_FT[:3, 3] - zone * z_F
    pieces: list[_Piece] = []

    def keep_span(p: np.ndarray, d: np.ndarray, h0: float, h1: float) -> tuple[float, float] | None:
        # axis parameter interval [h0, h1] along unit d from p; keep the part with z_F.(x-o) <= 0
        s = float(z_F @ d)
        off = float(z_F @ (p - o))
        if s > 0:
            h1 = min(h1, -off / s)
        else:
            h0 = max(h0, -off / s)
        return (h0, h1) if h1 > h0 + 1e-9 else None

    rest: list[Shape] = []
    for s in tool_shapes:
        whole = _shape_piece(s)
        h_a, h_b = float(z_F @ (whole.a - o)), float(z_F @ (whole.b - o))
        if max(h_a, h_b) + whole.rho <= 0.0:  # wholly behind the cut: kept as it is
            pieces.append(whole)
            continue
        if min(h_a, h_b) - whole.rho >= 0.0:  # wholly in the tip zone
            continue
        if s.kind in ("capsule", "cylinder"):
            if s.kind == "capsule":
                p0, p1 = np.asarray(s.p0, float), np.asarray(s.p1, float)
                L = float(np.linalg.norm(p1 - p0))
                d = (p1 - p0) / L if L > 1e-12 else z_F
                c, h0, h1 = p0, 0.0, L
            else:
                d = np.asarray(s.axis, float) / np.linalg.norm(s.axis)
                c, h0, h1 = np.asarray(s.p0, float), -0.5 * s.length, 0.5 * s.length
            if abs(abs(float(d @ z_F)) - 1.0) > 1e-9:
                rest.append(s)
                continue
            if s.kind == "capsule":
                # the capsule shortened so that its rounded end lies on the cut plane: it stays a
                # capsule (closed-form distances); at the rim the allowed tip region reaches up to
                # one radius farther back than on the axis
                span = keep_span(c, d, h0 - s.radius, h1 + s.radius)
                if span is None:
                    continue
                lo_h, hi_h = span
                seg_lo, seg_hi = lo_h + s.radius, hi_h - s.radius
                if seg_hi < seg_lo:  # less than a ball left: a ball touching the cut plane
                    seg_lo = seg_hi = 0.5 * (lo_h + hi_h)
                    rad = 0.5 * (hi_h - lo_h)
                else:
                    rad = s.radius
                pieces.append(_shape_piece(Shape("capsule", p0=tuple(c + seg_lo * d), p1=tuple(c + seg_hi * d), radius=rad)))
            else:
                span = keep_span(c, d, h0, h1)
                if span is None:
                    continue
                lo_h, hi_h = span
                pieces.append(_shape_piece(Shape("cylinder", p0=tuple(c + 0.5 * (lo_h + hi_h) * d), axis=tuple(d),
                                                 radius=s.radius, length=hi_h - lo_h)))
        else:
            rest.append(s)
    meshes = [shape_mesh(s) for s in rest]
    if mesh is not None:
        meshes.append(mesh)
    for V, F in meshes:
        cut_V, cut_F = _clip_triangles(V, F, z_F, o)
        if len(cut_F):
            pieces.append(_mesh_piece(cut_V, cut_F, hull=False))
    return pieces


def _clip_triangles(V: np.ndarray, F: np.ndarray, n: np.ndarray, o: np.ndarray) -> tuple[FloatArray, np.ndarray]:
    """The part of a triangle soup with ``n . (x - o) <= 0`` (straddling triangles cut at the plane)."""
    T = V[F]  # (F, 3, 3)
    h = (T - o) @ n  # (F, 3)
    inside = h <= 0
    full = inside.all(axis=1)
    tris = [T[full]]
    for tri, hh in zip(T[inside.any(axis=1) & ~full], h[inside.any(axis=1) & ~full], strict=True):
        poly = []
        for i in range(3):
            j = (i + 1) % 3
            if hh[i] <= 0:
                poly.append(tri[i])
            if (hh[i] <= 0) != (hh[j] <= 0):
                poly.append(tri[i] + hh[i] / (hh[i] - hh[j]) * (tri[j] - tri[i]))
        tris.extend(np.stack([poly[0], poly[k], poly[k + 1]])[None] for k in range(1, len(poly) - 1))
    allt = np.concatenate(tris) if tris else np.zeros((0, 3, 3))
    return allt.reshape(-1, 3), np.arange(3 * len(allt), dtype=np.int64).reshape(-1, 3)


def distance_between(a: Shape | Any, X_WA: ArrayLike, b: Shape | Any, X_WB: ArrayLike) -> float:
    """Signed distance (m) between two objects placed in the world.

    ``a`` and ``b`` are each a :class:`~robsim.robots.geometry.Shape` or a triangle mesh (path or
    ``(V, F)``, used as a BVH of its triangles, so it need not be watertight); ``X_WA``, ``X_WB``
    place their frames. Negative values are penetration depths.
    """
    import coal

    objs = []
    for g, X, what in ((a, X_WA, "first object"), (b, X_WB, "second object")):
        piece = _shape_piece(g) if isinstance(g, Shape) else _mesh_piece(*_mesh_arrays(g, what), hull=False)
        X_WS = as_poses(X, what).reshape(4, 4) @ piece.X_BS
        objs.append(coal.CollisionObject(piece.geom, coal.Transform3s(X_WS[:3, :3].copy(), X_WS[:3, 3].copy())))
    return float(coal.distance(objs[0], objs[1], coal.DistanceRequest(), coal.DistanceResult()))
