"""STL, OBJ, PLY, GLB/GLTF and OFF meshes through trimesh into a :class:`Workpiece`.

Feature edges (mesh edges whose dihedral angle exceeds ``feature_angle``, and boundary edges) are
joined into polylines; the triangles between feature edges form the faces (smooth regions). Each
polyline edge carries, per face, the normals of its adjacent triangles segment by segment. Mesh
files carry no unit: ``units`` (default ``"mm"``) says what they are in.

Ids follow the mesh's own vertex and triangle order after trimesh merges duplicate vertices, so
the same file gives the same ids every time. A region's loops follow its boundary with the region
on the left (triangles wind counter-clockwise about their outward normal); the longest loop is
taken as the outer one.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim.cad.workpiece import Edge, Face, Workpiece
from robsim.errors import InputError
from robsim.spatial import FloatArray

__all__ = ["read", "from_arrays"]

_UNIT_SCALE = {"mm": 1e-3, "cm": 1e-2, "m": 1.0, "inch": 0.0254, "in": 0.0254, "ft": 0.3048, "um": 1e-6}


def _loops(
    eids: tuple[int, ...], rev: dict[int, bool], ends: list[tuple[int, int]], lengths: list[float]
) -> tuple[tuple[tuple[int, ...], ...], tuple[tuple[bool, ...], ...]]:
    """A region's boundary loops, each run with the region on its left; the longest loop first."""
    start_of: dict[int, list[int]] = {}
    for e in eids:
        a, b = ends[e][::-1] if rev[e] else ends[e]
        start_of.setdefault(a, []).append(e)
    used: set[int] = set()
    loops = []
    for e0 in eids:
        if e0 in used:
            continue
        loop: list[int] = []
        cur: int | None = e0
        while cur is not None and cur not in used:
            used.add(cur)
            loop.append(cur)
            end = ends[cur][0] if rev[cur] else ends[cur][1]
            cur = next((x for x in start_of.get(end, []) if x not in used), None)
        loops.append(tuple(loop))
    loops.sort(key=lambda lp: (-sum(lengths[e] for e in lp), lp[0]))
    return tuple(loops), tuple(tuple(rev[e] for e in lp) for lp in loops)


def read(path: str | Path, *, units: str = "mm", feature_angle: float = np.radians(30.0), need_edges: bool = True,
         **_: Any) -> Workpiece:
    """Read a mesh file (see the module docstring). ``feature_angle`` in radians; ``need_edges=False``
    accepts a mesh without feature or boundary edges (a smooth solid for collision or display)."""
    import trimesh

    path = Path(path)
    if units not in _UNIT_SCALE:
        raise InputError(f"units {units!r} for {path} is not one of {sorted(_UNIT_SCALE)}")
    try:
        mesh = trimesh.load(str(path), force="mesh", process=True)
    except Exception as exc:  # trimesh raises many types on broken files
        raise InputError(f"{path}: not a readable mesh file ({type(exc).__name__}: {exc})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise InputError(f"{path}: the mesh contains no triangles")
    return from_arrays(
        np.asarray(mesh.vertices, float) * _UNIT_SCALE[units],
        np.asarray(mesh.faces, np.int64),
        source=path,
        units=units,
        feature_angle=feature_angle,
        need_edges=need_edges,
    )


def from_arrays(
    V: FloatArray,
    T: NDArray[np.int64],
    *,
    source: str | Path = "<mesh>",
    units: str = "m",
    feature_angle: float = np.radians(30.0),
    need_edges: bool = True,
) -> Workpiece:
    """Build a Workpiece from vertices (V, 3) in metres and triangles (T, 3)."""
    import trimesh

    if not (np.isfinite(feature_angle) and 0 < feature_angle < np.pi):
        raise InputError(f"feature_angle={feature_angle!r} must be between 0 and pi radians")
    if not np.isfinite(V).all():
        raise InputError(f"{source}: the mesh has vertex coordinates that are not finite numbers (NaN or infinite)")
    mesh = trimesh.Trimesh(V, T, process=True)
    if len(mesh.faces) == 0:
        raise InputError(f"{source}: the mesh contains no triangles")
    V = np.asarray(mesh.vertices, float)
    T = np.asarray(mesh.faces, np.int64)
    sharp = np.asarray(mesh.face_adjacency_angles, float) > feature_angle
    labels, comps = _regions(mesh, sharp)
    seg = _feature_segments(mesh, sharp, labels)
    polylines = _polylines(seg)
    edges, by_region, sense, ends = _edges(V, T, np.asarray(mesh.face_normals, float), labels, len(comps), seg,
                                           polylines)  # fmt: skip
    if not edges and need_edges:
        raise InputError(f"{source}: the mesh has no feature or boundary edges (no sharp edges to follow)")
    area = np.asarray(mesh.area_faces, float)
    faces = []
    for r, c in enumerate(comps):
        eids = tuple(sorted(by_region[r]))
        loops, revs = _loops(eids, sense[r], ends, [e.length for e in edges])
        faces.append(
            Face(
                id=r,
                kind="mesh",
                area=float(area[c].sum()),
                edges=eids,
                loops=loops,
                loop_reversed=revs,
                geom={"type": "segments", "by_edge": by_region[r]},
            )
        )
    return Workpiece(edges, faces, source=source, units=units, mesh_data=(V, T, labels))


def _regions(mesh: Any, sharp: NDArray[np.bool_]) -> tuple[NDArray[np.int64], list[NDArray[np.int64]]]:
    """The faces of a mesh: triangles connected across non-feature edges (a label per triangle, and
    each region's sorted triangles, ordered by their first triangle)."""
    import trimesh

    nT = len(mesh.faces)
    adj = np.asarray(mesh.face_adjacency, np.int64)
    labels = np.full(nT, -1, dtype=np.int64)
    comps = trimesh.graph.connected_components(adj[~sharp], nodes=np.arange(nT), min_len=1)
    comps = sorted((np.sort(c) for c in comps), key=lambda c: int(c[0]))
    for r, c in enumerate(comps):
        labels[c] = r
    return labels, comps


@dataclass
class _Segments:
    """The feature segments of a mesh (feature and boundary edges): their two vertices ``v`` (K, 2),
    their adjacent triangles ``tris`` and the regions they border ``regions`` (sorted)."""

    v: NDArray[np.int64]
    tris: list[NDArray[np.int64]]
    regions: list[tuple[int, ...]]


def _feature_segments(mesh: Any, sharp: NDArray[np.bool_], labels: NDArray[np.int64]) -> _Segments:
    """Every mesh edge whose dihedral angle is sharp, and every boundary edge."""
    nV = len(mesh.vertices)
    nT = len(mesh.faces)
    adj_e = np.sort(np.asarray(mesh.face_adjacency_edges, np.int64), axis=1)
    # every mesh edge (sorted vertex pair) -> adjacent triangles
    e_all = np.sort(np.asarray(mesh.edges, np.int64), axis=1)
    tri_of = np.repeat(np.arange(nT), 3)
    key = e_all[:, 0] * (nV + 1) + e_all[:, 1]
    order = np.argsort(key, kind="stable")
    uk, start, count = np.unique(key[order], return_index=True, return_counts=True)
    boundary = uk[count == 1]
    feat_keys = np.r_[adj_e[sharp, 0] * (nV + 1) + adj_e[sharp, 1], boundary]
    feat_keys = np.unique(feat_keys)
    pos = np.searchsorted(uk, feat_keys)
    seg_tris = [tri_of[order[start[p]:start[p] + count[p]]] for p in pos]
    seg_v = np.column_stack([feat_keys // (nV + 1), feat_keys % (nV + 1)])
    seg_regions = [tuple(sorted({int(labels[t]) for t in ts})) for ts in seg_tris]
    return _Segments(seg_v, seg_tris, seg_regions)


def _polylines(seg: _Segments) -> list[tuple[list[int], list[int]]]:
    """Feature segments joined into polylines (vertex chain, segment chain) at vertices of degree 2
    with the same regions on both sides."""
    seg_v, seg_regions = seg.v, seg.regions
    inc: dict[int, list[int]] = {}
    for k, (a, b) in enumerate(seg_v):
        inc.setdefault(int(a), []).append(k)
        inc.setdefault(int(b), []).append(k)
    used = np.zeros(len(seg_v), dtype=bool)
    polylines: list[tuple[list[int], list[int]]] = []

    def through(v: int, k: int) -> int | None:
        ks = inc[v]
        if len(ks) != 2:
            return None
        j = ks[0] if ks[1] == k else ks[1]
        return None if used[j] or seg_regions[j] != seg_regions[k] else j

    def walk(k: int, v0: int) -> tuple[list[int], list[int]]:
        verts, segs = [v0], [k]
        used[k] = True
        v = int(seg_v[k, 1] if seg_v[k, 0] == v0 else seg_v[k, 0])
        verts.append(v)
        while (j := through(v, segs[-1])) is not None:
            used[j] = True
            segs.append(j)
            v = int(seg_v[j, 1] if seg_v[j, 0] == v else seg_v[j, 0])
            verts.append(v)
        return verts, segs

    def is_end(v: int) -> bool:
        ks = inc[v]
        return len(ks) != 2 or seg_regions[ks[0]] != seg_regions[ks[1]]

    for v in sorted(inc):
        if is_end(v):
            for k in inc[v]:
                if not used[k]:
                    polylines.append(walk(k, v))
    for k in range(len(seg_v)):
        if not used[k]:
            polylines.append(walk(k, int(seg_v[k, 0])))
    return polylines


def _edges(V: FloatArray, T: NDArray[np.int64], fn: FloatArray, labels: NDArray[np.int64], n_regions: int,
           seg: _Segments, polylines: list[tuple[list[int], list[int]]]) -> tuple[Any, ...]:
    """The polyline edges, per region the normals along each of its edges (``by_region[r][eid]``,
    one per segment) and the sense of travel with the region on the left (``sense[r][eid]``), and
    every edge's end vertices."""
    seg_tris = seg.tris
    edges: list[Edge] = []
    by_region: dict[int, dict[int, FloatArray]] = {r: {} for r in range(n_regions)}
    # sense[r][eid]: True when region r lies on the right of the polyline's own direction, i.e.
    # its triangle runs the first segment backwards (triangles wind counter-clockwise)
    sense: dict[int, dict[int, bool]] = {r: {} for r in range(n_regions)}
    ends: list[tuple[int, int]] = []
    for verts, segs in polylines:
        pts = V[verts]
        cum = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))]
        regions = seg.regions[segs[0]]
        eid = len(edges)
        for r in regions:
            n = np.array([next((fn[t] for t in seg_tris[s] if labels[t] == r), fn[seg_tris[s][0]]) for s in segs])
            by_region[r][eid] = n
            tri = next((t for t in seg_tris[segs[0]] if labels[t] == r), seg_tris[segs[0]][0])
            w = list(T[tri])
            i = w.index(verts[0])
            sense[r][eid] = w[(i + 1) % 3] != verts[1]
        ends.append((verts[0], verts[-1]))
        edges.append(
            Edge(
                id=eid,
                kind="line" if len(pts) == 2 else "other",
                length=float(cum[-1]),
                faces=regions,
                u0=0.0,
                u1=float(cum[-1]),
                geom={"type": "polyline", "points": pts, "cum": cum},
                start=pts[0].copy(),
                end=pts[-1].copy(),
                breaks=cum[1:-1].copy(),
            )
        )
    return edges, by_region, sense, ends
