"""What a workpiece is made of, and what lies under a point or a ray: the data behind ``robsim cad``.

:func:`describe` lists every face (kind, area, centroid, outward normal at the centroid) and every
edge (kind, length, ends, adjacent faces, loops, free) of a :class:`~robsim.cad.Workpiece`;
:func:`pick` finds the nearest face and edge to a point, or the first face a ray hits and the
edge nearest that hit. Frame K (the workpiece's own). Inputs and results of both are in metres;
:func:`as_mm` turns a description into the millimetres of the CLI and the studio.

A *free* edge (a wire) bounds no face: STEP files carry annotation lines and construction
curves as wires (the NIST CTC-01 part has 78). :func:`pick` leaves them out unless asked.
"""

from __future__ import annotations

import weakref
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim.cad.workpiece import Edge, Face, Workpiece, conic_points
from robsim.errors import InputError

FloatArray = NDArray[np.float64]

__all__ = ["describe", "pick", "pick_args", "as_mm", "edge_polyline", "ray_triangles"]


def describe(wp: Workpiece) -> dict[str, list[dict[str, Any]]]:
    """Every face and edge of a workpiece, in metres (frame K).

    Returns
    -------
    dict with ``faces`` and ``edges``, lists ordered by id:

    - face: ``id``, ``kind``, ``area`` (m²), ``centroid`` (3,) m (the surface's centre of area,
      which need not lie on a curved face), ``normal`` (3,) the outward unit normal at the point of
      the face nearest its centroid, ``loops`` (edge ids per boundary loop, the outer loop first),
      ``part``;
    - edge: ``id``, ``kind``, ``length`` (m), ``start``, ``end`` (3,) m, ``faces`` (adjacent face ids),
      ``loops`` (``[face id, loop index]`` pairs; index 0 is that face's outer loop), ``free`` (bounds
      no face), ``seam``, ``closed``, ``part``.
    """
    if all(f.handle is not None for f in wp.faces):  # the kernel gives centroids and normals: no mesh needed
        V, T, fid = np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64)
    else:
        V, T = wp.mesh()
        fid = wp.mesh_face_ids()
    membership: dict[int, list[list[int]]] = {e.id: [] for e in wp.edges}
    for f in wp.faces:
        for k, loop in enumerate(f.loops):
            for eid in dict.fromkeys(loop):  # a seam runs twice through its loop: listed once
                membership[eid].append([f.id, k])
    faces = []
    for f in wp.faces:
        c, n = _face_centroid_normal(f, V, T[fid == f.id])
        faces.append({"id": f.id, "kind": f.kind, "area": float(f.area), "centroid": c, "normal": n,
                      "loops": [list(loop) for loop in f.loops], "part": f.part})
    edges = [{"id": e.id, "kind": e.kind, "length": float(e.length), "start": e.start.copy(), "end": e.end.copy(),
              "faces": list(e.faces), "loops": membership[e.id], "free": not e.faces, "seam": bool(e.seam),
              "closed": e.closed, "part": e.part} for e in wp.edges]
    return {"faces": faces, "edges": edges}


def pick(wp: Workpiece, at: FloatArray, direction: FloatArray | None = None, *,
         free: bool = False) -> dict[str, Any]:
    """The face and the edge nearest a point, or under a ray.

    Parameters
    ----------
    wp : the workpiece
    at : (3,) float, metres, frame K: the point, or the ray's origin
    direction : (3,) float, optional
        The ray's direction (any length). With it the face is the first one the ray hits in front of
        ``at`` (None when it hits nothing) and the edge is the one nearest that hit point.
    free : bool
        Include free edges (wires). Off by default: a click near a part should not pick an
        annotation line floating in front of it. A workpiece without faces (a drawing) always
        picks its edges.

    Returns
    -------
    dict with ``face`` and ``edge``, each None or ``{"id", "kind", "distance" (m), "point" (3,) m}``:
    the nearest point of that face or edge and its distance from ``at`` (for a ray, the face's
    distance is along the ray and ``hit`` holds the hit point).
    """
    p, d = pick_args(at, direction)
    out: dict[str, Any] = {"face": None, "edge": None}
    if d is not None:
        hit = _ray_hit(wp, p, d)
        if hit is None:
            return out
        face_id, t = hit
        q = p + t * d
        face = wp.faces[face_id]
        on = _on_face(face, q)[1] if face.handle is not None else q  # the exact surface under the triangle's hit
        out["face"] = {"id": face.id, "kind": face.kind, "distance": t, "point": on}
        out["hit"] = q
        target = q
    else:
        target = p
        tris: dict[int, FloatArray] = {}
        if any(f.handle is None for f in wp.faces):
            V, T = wp.mesh()
            fid = wp.mesh_face_ids()
            tris = {f.id: V[T[fid == f.id]] for f in wp.faces}
        best_face = _nearest(wp.faces, target, _face_distance, tris, _boxes(wp, "faces"))
        if best_face is not None:
            f, dist, q = best_face
            out["face"] = {"id": f.id, "kind": f.kind, "distance": dist, "point": q}
    free = free or not wp.faces  # a drawing (DXF) is all wires: they are the part
    keep = [i for i, e in enumerate(wp.edges) if free or e.faces]
    best_edge = _nearest([wp.edges[i] for i in keep], target, _edge_distance, {}, _boxes(wp, "edges")[keep])
    if best_edge is not None:
        e, dist, q = best_edge
        out["edge"] = {"id": e.id, "kind": e.kind, "distance": dist, "point": q}
    return out


def pick_args(at: Any, direction: Any = None) -> tuple[FloatArray, FloatArray | None]:
    """A pick's point (3,) and unit direction (3,) or None, checked: InputError for anything but finite numbers
    and a non-zero direction."""
    p = _point(at, "point")
    if direction is None:
        return p, None
    d = _point(direction, "direction")
    n = float(np.linalg.norm(d))
    if not n > 0:
        raise InputError("the pick direction must not be zero")
    return p, d / n


def as_mm(data: Any) -> Any:
    """A :func:`describe` or :func:`pick` result in millimetres, as plain JSON-ready lists.

    Lengths become mm (keys ``length``, ``distance`` → ``length_mm``, ``distance_mm``), areas mm²
    (``area`` → ``area_mm2``), points mm; unit vectors (``normal``) stay unit vectors.
    """
    if isinstance(data, list):
        return [as_mm(v) for v in data]
    if not isinstance(data, dict):
        return data
    out: dict[str, Any] = {}
    for k, v in data.items():
        if k == "area":
            out["area_mm2"] = round(float(v) * 1e6, 6)
        elif k in ("length", "distance"):
            out[f"{k}_mm"] = round(float(v) * 1e3, 6)
        elif k in ("centroid", "start", "end", "point", "hit"):
            out[k] = [round(float(x) * 1e3, 6) for x in v]
        elif k == "normal":
            out[k] = [round(float(x), 9) + 0.0 for x in v]
        else:
            out[k] = as_mm(v)
    return out


def edge_polyline(e: Edge, n: int = 257) -> FloatArray:
    """(M, 3) float, metres: points along an edge, its own polyline where it has one."""
    if e.geom["type"] == "polyline":
        return np.asarray(e.geom["points"], dtype=float)
    if e.handle is not None:
        from OCP.BRepAdaptor import BRepAdaptor_Curve

        ad = BRepAdaptor_Curve(e.handle)
        return np.array([_xyz(ad.Value(float(x))) for x in np.linspace(e.u0, e.u1, n)])
    pts = conic_points(e, n)
    return pts if pts is not None else np.stack([e.start, e.end])


def ray_triangles(V: FloatArray, T: NDArray[np.int64], origin: FloatArray,
                  direction: FloatArray) -> tuple[int, float] | None:
    """The first triangle a ray crosses in front of its origin (Möller–Trumbore, all triangles at once).

    Parameters
    ----------
    V : (V, 3) float, vertices; T : (T, 3) int, triangles
    origin : (3,) float; direction : (3,) float, unit length

    Returns
    -------
    (triangle index, distance along the ray in V's units), or None when the ray misses every triangle
    """
    if len(T) == 0:
        return None
    a, b, c = V[T[:, 0]], V[T[:, 1]], V[T[:, 2]]
    e1, e2 = b - a, c - a
    h = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(det) > 1e-18
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = origin - a
    u = inv * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    v = inv * (q @ direction)
    t = inv * np.einsum("ij,ij->i", e2, q)
    hit = ok & (u >= -1e-9) & (v >= -1e-9) & (u + v <= 1 + 1e-9) & (t > 1e-12)
    if not hit.any():
        return None
    k = int(np.flatnonzero(hit)[np.argmin(t[hit])])
    return k, float(t[k])


# -- faces ------------------------------------------------------------------------------------------

def _face_centroid_normal(f: Face, V: FloatArray, T: NDArray[np.int64]) -> tuple[FloatArray, FloatArray]:
    """The centre of area (kernel's, else the triangles') and the outward normal nearest it."""
    if f.handle is not None:
        from OCP.BRepGProp import BRepGProp
        from OCP.GProp import GProp_GProps

        props = GProp_GProps()
        BRepGProp.SurfaceProperties_s(f.handle, props)
        c = _xyz(props.CentreOfMass())
        return c, _on_face(f, c)[2]
    if len(T) == 0:
        return np.full(3, np.nan), np.full(3, np.nan)
    a, b, cc = V[T[:, 0]], V[T[:, 1]], V[T[:, 2]]
    cross = np.cross(b - a, cc - a)
    w = np.linalg.norm(cross, axis=1)
    c = ((a + b + cc) / 3.0 * w[:, None]).sum(axis=0) / max(w.sum(), 1e-300)
    k = int(np.argmin(np.linalg.norm((a + b + cc) / 3.0 - c, axis=1)))
    return c, cross[k] / max(w[k], 1e-300)


def _on_face(f: Face, p: FloatArray) -> tuple[float, FloatArray, FloatArray]:
    """Distance from p to a kernel face, the nearest point on it, and the outward normal there."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.BRepExtrema import BRepExtrema_DistShapeShape, BRepExtrema_IsInFace
    from OCP.BRepLProp import BRepLProp_SLProps
    from OCP.gp import gp_Pnt
    from OCP.TopAbs import TopAbs_REVERSED

    v = BRepBuilderAPI_MakeVertex(gp_Pnt(*map(float, p))).Vertex()
    ext = BRepExtrema_DistShapeShape(v, f.handle)
    if not ext.IsDone() or ext.NbSolution() == 0:
        return float("inf"), np.full(3, np.nan), np.full(3, np.nan)
    q = _xyz(ext.PointOnShape2(1))
    if ext.SupportTypeShape2(1) == BRepExtrema_IsInFace:
        u, w = ext.ParOnFaceS2(1)
    else:  # nearest on the boundary: the surface parameters of that point
        from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf

        proj = GeomAPI_ProjectPointOnSurf(gp_Pnt(*map(float, q)), BRep_Tool.Surface_s(f.handle))
        u, w = proj.LowerDistanceParameters()
    props = BRepLProp_SLProps(BRepAdaptor_Surface(f.handle), u, w, 1, 1e-9)
    n = _xyz(props.Normal()) if props.IsNormalDefined() else np.full(3, np.nan)
    if f.handle.Orientation() == TopAbs_REVERSED:
        n = -n
    return float(ext.Value()), q, n


def _face_distance(wp_face: Face, p: FloatArray, tris: dict[int, FloatArray]) -> tuple[float, FloatArray]:
    if wp_face.handle is not None:
        d, q, _ = _on_face(wp_face, p)
        return d, q
    tri = tris.get(wp_face.id)
    if tri is None or len(tri) == 0:
        return float("inf"), np.full(3, np.nan)
    q = _closest_on_triangles(p, tri)
    return float(np.linalg.norm(q - p)), q


def _ray_hit(wp: Workpiece, p: FloatArray, d: FloatArray) -> tuple[int, float] | None:
    """The face id and distance of the first face triangle the ray p + t d (t > 0) crosses."""
    V, T = wp.mesh()
    fid = wp.mesh_face_ids()
    keep = fid >= 0
    hit = ray_triangles(V, T[keep], p, d)
    return None if hit is None else (int(fid[keep][hit[0]]), hit[1])


# -- edges ------------------------------------------------------------------------------------------

def _edge_distance(e: Edge, p: FloatArray, _: dict[int, FloatArray]) -> tuple[float, FloatArray]:
    if e.handle is not None:
        from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
        from OCP.BRepExtrema import BRepExtrema_DistShapeShape
        from OCP.gp import gp_Pnt

        v = BRepBuilderAPI_MakeVertex(gp_Pnt(*map(float, p))).Vertex()
        ext = BRepExtrema_DistShapeShape(v, e.handle)
        if ext.IsDone() and ext.NbSolution() > 0:
            return float(ext.Value()), _xyz(ext.PointOnShape2(1))
    P = edge_polyline(e)
    a, b = P[:-1], P[1:]
    ab = b - a
    L2 = np.einsum("ij,ij->i", ab, ab)
    s = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.where(L2 > 0, L2, 1.0), 0.0, 1.0)
    Q = a + s[:, None] * ab
    if len(Q) == 0:
        Q = P
    k = int(np.argmin(np.linalg.norm(Q - p, axis=1)))
    return float(np.linalg.norm(Q[k] - p)), Q[k]


# -- helpers ----------------------------------------------------------------------------------------

def _nearest(items: list[Any], p: FloatArray, dist: Any, tris: dict[int, FloatArray],
             boxes: FloatArray) -> tuple[Any, float, FloatArray] | None:
    """The item with the smallest ``dist(item, p, tris)``, its distance and nearest point; None if none is finite.

    Items are tried nearest box first (``boxes`` (n, 2, 3), their bounding boxes); the search stops at the first
    box farther than the best distance found, so a pick measures a handful of items, not all of them."""
    lower = np.linalg.norm(np.maximum(np.maximum(boxes[:, 0] - p, p - boxes[:, 1]), 0.0), axis=1)
    best: tuple[Any, float, FloatArray] | None = None
    for k in np.argsort(lower, kind="stable"):
        if best is not None and lower[k] > best[1]:
            break
        d, q = dist(items[k], p, tris)
        if best is None or d < best[1]:
            best = (items[k], d, q)
    return best if best is not None and np.isfinite(best[1]) else None


_BOXES: weakref.WeakKeyDictionary[Workpiece, dict[str, FloatArray]] = weakref.WeakKeyDictionary()


def _boxes(wp: Workpiece, what: str) -> FloatArray:
    """(n, 2, 3) float, metres: bounding boxes of the workpiece's faces or edges, computed once per workpiece."""
    cache = _BOXES.setdefault(wp, {})
    if what not in cache:
        if what == "faces":
            V, T = wp.mesh()
            fid = wp.mesh_face_ids()
            boxes = [_box_of(f.handle, V[T[fid == f.id]].reshape(-1, 3)) for f in wp.faces]
        else:
            boxes = [_box_of(e.handle, edge_polyline(e, 65) if e.handle is None else None) for e in wp.edges]
        cache[what] = np.array(boxes).reshape(-1, 2, 3)
    return cache[what]


def _box_of(handle: Any, pts: FloatArray | None) -> FloatArray:
    if handle is not None:
        from OCP.Bnd import Bnd_Box
        from OCP.BRepBndLib import BRepBndLib

        box = Bnd_Box()
        BRepBndLib.Add_s(handle, box, False)  # the exact geometry, enlarged by its tolerance: a safe bound
        if not box.IsVoid():
            return np.array([_xyz(box.CornerMin()), _xyz(box.CornerMax())])
        return np.array([[-np.inf] * 3, [np.inf] * 3])
    if pts is None or len(pts) == 0:
        return np.array([[-np.inf] * 3, [np.inf] * 3])
    return np.stack([pts.min(axis=0), pts.max(axis=0)])


def _closest_on_triangles(p: FloatArray, tri: FloatArray) -> FloatArray:
    """The nearest point to p on a set of triangles (K, 3, 3), by the Voronoi regions of each triangle."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    n = np.cross(b - a, c - a)
    nn = np.einsum("ij,ij->i", n, n)
    q = p - (np.einsum("ij,ij->i", p - a, n) / np.where(nn > 0, nn, 1.0))[:, None] * n
    # barycentric test of the projection; outside, the nearest point of the three sides
    inside = _inside(q, a, b, c) & (nn > 0)
    cands = [np.where(inside[:, None], q, np.nan)]
    for u, v in ((a, b), (b, c), (c, a)):
        uv = v - u
        L2 = np.einsum("ij,ij->i", uv, uv)
        s = np.clip(np.einsum("ij,ij->i", p - u, uv) / np.where(L2 > 0, L2, 1.0), 0.0, 1.0)
        cands.append(u + s[:, None] * uv)
    C = np.concatenate(cands)
    dist = np.linalg.norm(C - p, axis=1)
    return C[int(np.nanargmin(dist))]


def _inside(q: FloatArray, a: FloatArray, b: FloatArray, c: FloatArray) -> NDArray[np.bool_]:
    v0, v1, v2 = c - a, b - a, q - a
    d00 = np.einsum("ij,ij->i", v0, v0)
    d01 = np.einsum("ij,ij->i", v0, v1)
    d02 = np.einsum("ij,ij->i", v0, v2)
    d11 = np.einsum("ij,ij->i", v1, v1)
    d12 = np.einsum("ij,ij->i", v1, v2)
    den = d00 * d11 - d01 * d01
    den = np.where(den != 0, den, 1.0)
    u = (d11 * d02 - d01 * d12) / den
    v = (d00 * d12 - d01 * d02) / den
    return (u >= 0) & (v >= 0) & (u + v <= 1)


def _point(v: Any, what: str) -> FloatArray:
    try:
        p = np.asarray(v, dtype=float).reshape(3)
    except (TypeError, ValueError):
        raise InputError(f"the pick {what} must be three numbers, not {v!r}") from None
    if not np.isfinite(p).all():
        raise InputError(f"the pick {what} {p.tolist()} must be finite")
    return p


def _xyz(p: Any) -> FloatArray:
    return np.array([p.X(), p.Y(), p.Z()])
