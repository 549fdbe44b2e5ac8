"""The workpiece: edges, faces, adjacency and a triangulation, in metres, for every CAD format.

A :class:`Workpiece` is plain data that the readers fill and :mod:`robsim.path` consumes. Each edge
carries an exact description of its curve in ``Edge.geom`` (a small dict of numpy arrays, one
layout per ``geom["type"]``: line, circle, ellipse, bspline, polyline, kernel) and each face a
description of its outward normal in ``Face.geom``; the layouts are listed in
``docs/cad-geometry.md`` in the repository. The readers hand it its triangulation. Frame K (the
workpiece's own), metres.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
from numpy.typing import NDArray

from robsim.errors import InputError
from robsim.spatial import FloatArray

EDGE_KINDS = ("line", "arc", "circle", "ellipse", "bezier", "bspline", "other")

Mesh = tuple[FloatArray, NDArray[np.int64], NDArray[np.int64]]
"""A triangulation: vertices (V, 3) m, triangles (T, 3) int, the face id of every triangle (T,) (-1: none)."""

__all__ = ["EDGE_KINDS", "Edge", "Face", "Part", "Workpiece", "Mesh"]


@dataclass(eq=False)
class Edge:
    """One edge of the workpiece.

    Attributes
    ----------
    id : int
        Stable id: the same file gives the same ids every time (index in the kernel's exploration
        order, degenerate edges left out).
    kind : str
        One of ``EDGE_KINDS``. Full circles are ``"circle"``, partial ones ``"arc"``; mesh feature
        polylines and kernel-only curves are ``"other"``.
    length : float
        Arc length, metres.
    faces : tuple of int
        Ids of the adjacent faces (0 for wire edges, 1 on open boundaries, 2 for a manifold edge).
    u0, u1 : float
        Parameter range of the edge, ``u0 < u1``; the edge's own direction runs from u0 to u1.
    geom : dict
        Exact curve description (see the module docstring).
    start, end : (3,) float
        Points at u0 and u1, metres.
    breaks : (k,) float
        Interior parameters where the curve is only C0 (polyline vertices, full-multiplicity
        knots); sampling always keeps them.
    normal : (3,) float or None
        For edges without faces (DXF), the outward normal of the plane they lie in.
    handle : object
        The kernel's edge (OpenCascade ``TopoDS_Edge``), or None for mesh and DXF edges.
    part : int
        Index into ``Workpiece.parts``.
    seam : bool
        True for a seam: an edge that bounds the same face on both sides (the closing line of a
        cylinder or cone), an artefact of the surface's parametrisation rather than a real edge.
    """

    id: int
    kind: str
    length: float
    faces: tuple[int, ...]
    u0: float
    u1: float
    geom: dict[str, Any]
    start: FloatArray
    end: FloatArray
    breaks: FloatArray = field(default_factory=lambda: np.zeros(0))
    normal: FloatArray | None = None
    handle: Any = None
    part: int = 0
    seam: bool = False

    @property
    def closed(self) -> bool:
        """True when the edge ends where it starts (full circles, closed splines)."""
        return bool(np.linalg.norm(self.end - self.start) <= 1e-9 * max(1.0, self.length))

    def __repr__(self) -> str:
        return f"Edge(id={self.id}, kind={self.kind!r}, length={self.length:.6g} m, faces={self.faces})"


@dataclass(eq=False)
class Face:
    """One face of the workpiece.

    Attributes
    ----------
    id : int
        Stable id (kernel exploration order).
    kind : str
        ``"plane"``, ``"cylinder"``, ``"cone"``, ``"sphere"``, ``"torus"``, ``"bspline"``,
        ``"bezier"``, ``"revolution"``, ``"extrusion"``, ``"offset"``, ``"mesh"`` or ``"other"``.
    area : float
        Square metres.
    edges : tuple of int
        Ids of all its edges (seam edges once).
    loops : tuple of tuple of int
        Edge ids of each boundary loop in wire order, the outer loop first.
    loop_reversed : tuple of tuple of bool
        For each loop edge, True when the loop runs against the edge's own direction. Seen along
        the outward normal the material is always on the left: the outer loop runs
        counter-clockwise, inner loops (holes) clockwise.
    geom : dict
        Outward-normal description (see the module docstring).
    handle : object
        The kernel's face, or None.
    part : int
        Index into ``Workpiece.parts``.
    """

    id: int
    kind: str
    area: float
    edges: tuple[int, ...]
    loops: tuple[tuple[int, ...], ...]
    loop_reversed: tuple[tuple[bool, ...], ...]
    geom: dict[str, Any]
    handle: Any = None
    part: int = 0

    def __repr__(self) -> str:
        return f"Face(id={self.id}, kind={self.kind!r}, area={self.area:.6g} m2, loops={len(self.loops)})"


@dataclass(eq=False)
class Part:
    """One part of an assembly (a single-part file has one).

    ``X_OA`` (4, 4) is the part's placement in the workpiece frame (metres); ``edges`` and ``faces``
    are the ids that belong to it.
    """

    id: int
    name: str
    X_OA: FloatArray
    edges: tuple[int, ...]
    faces: tuple[int, ...]

    def __repr__(self) -> str:
        return f"Part(id={self.id}, name={self.name!r}, {len(self.edges)} edges, {len(self.faces)} faces)"


class Workpiece:
    """Edges, faces, adjacency and triangulation of one CAD file, in metres, frame K (the CAD model's own).

    Attributes
    ----------
    edges : list of Edge
        ``edges[i].id == i``.
    faces : list of Face
        ``faces[i].id == i``.
    parts : list of Part
    source : Path
        The file it was read from.
    units : str
        The file's length unit as read (``"mm"``, ``"m"``, ``"inch"``, ...).
    skipped : list of str
        What the reader left out of a damaged file read with ``allow_partial`` (one phrase
        each: line, entity, why); empty for a complete model.

    A reader of exact geometry (a CAD kernel) hands the workpiece its ``mesher``
    (``mesher(deflection) -> Mesh``, called once per deflection) and its ``bounds`` (``bounds() ->
    (2, 3)``, the tight box); a mesh file hands it its own triangles (``mesh_data``).
    """

    def __init__(
        self,
        edges: list[Edge],
        faces: list[Face],
        *,
        source: str | Path,
        units: str = "m",
        parts: list[Part] | None = None,
        shape: Any = None,
        mesh_data: tuple[FloatArray, NDArray[np.int64]] | Mesh | None = None,
        skipped: list[str] | None = None,
        mesher: Callable[[float], Mesh] | None = None,
        bounds: Callable[[], FloatArray] | None = None,
    ) -> None:
        self.edges = edges
        self.faces = faces
        self.source = Path(source)
        self.units = units
        self.parts = parts if parts is not None else [
            Part(0, self.source.stem, np.eye(4), tuple(e.id for e in edges), tuple(f.id for f in faces))
        ]
        self.shape = shape
        self.skipped = list(skipped or [])
        self._mesher = mesher
        self._bounds = bounds
        self._mesh_cache: dict[float, Mesh] = {}
        # a mesh file's own triangles: (V, T) or (V, T, face id per triangle)
        self._fixed_mesh: Mesh | None = None
        if mesh_data is not None:
            V, T = mesh_data[0], mesh_data[1]
            fid = mesh_data[2] if len(mesh_data) > 2 else np.full(len(T), -1, dtype=np.int64)
            self._fixed_mesh = (V, T, fid)

    def __repr__(self) -> str:
        return f"Workpiece({self.source.name!r}, {len(self.edges)} edges, {len(self.faces)} faces)"

    # -- lookups --------------------------------------------------------------------------------

    def edge(self, edge_id: int) -> Edge:
        """The edge with this id; InputError naming the id if there is none."""
        return _by_id(self.edges, edge_id, "edge", self.source.name)

    def face(self, face_id: int) -> Face:
        """The face with this id; InputError naming the id if there is none."""
        return _by_id(self.faces, face_id, "face", self.source.name)

    @property
    def adjacency(self) -> dict[int, tuple[int, ...]]:
        """Edge id -> ids of its adjacent faces."""
        return {e.id: e.faces for e in self.edges}

    @property
    def face_adjacency(self) -> dict[int, tuple[int, ...]]:
        """Face id -> ids of the faces that share an edge with it (sorted)."""
        out: dict[int, set[int]] = {f.id: set() for f in self.faces}
        for e in self.edges:
            for a in e.faces:
                out[a].update(b for b in e.faces if b != a)
        return {k: tuple(sorted(v)) for k, v in out.items()}

    @property
    def bbox(self) -> FloatArray:
        """(2, 3) float: min and max corner, metres (frame K): the kernel's tight box of the faces for CAD
        solids (free wires such as annotation lines left out), the vertices for meshes, the edges
        (B-splines by their control polygons) for drawings."""
        if not hasattr(self, "_bbox"):
            if self._bounds is not None:
                self._bbox = self._bounds()
                return self._bbox.copy()
            if self._fixed_mesh is not None and len(self._fixed_mesh[0]):
                pts = self._fixed_mesh[0]
            elif self.edges:
                pts = np.concatenate([_edge_extent_points(e) for e in self.edges])
            else:
                pts = np.zeros((1, 3))
            self._bbox = np.stack([pts.min(axis=0), pts.max(axis=0)])
        return self._bbox.copy()

    # -- triangulation ----------------------------------------------------------------------------

    def mesh(self, deflection: float = 0.0005) -> tuple[FloatArray, NDArray[np.int64]]:
        """Triangulation for display and collision, cached per deflection.

        Parameters
        ----------
        deflection : float
            Maximum distance between the triangles and the exact surface, metres (kernel parts);
            ignored for mesh files, whose own triangles are returned.

        Returns
        -------
        vertices : (V, 3) float, metres, frame K
        triangles : (T, 3) int, counter-clockwise about the outward normal
        """
        V, T, _ = self._mesh_full(deflection)
        return V, T

    def mesh_face_ids(self, deflection: float = 0.0005) -> NDArray[np.int64]:
        """(T,) int: the face id of every triangle of ``mesh(deflection)`` (-1 when unknown)."""
        return self._mesh_full(deflection)[2]

    def _mesh_full(self, deflection: float) -> Mesh:
        if self._fixed_mesh is not None:
            return self._fixed_mesh
        if not (np.isfinite(deflection) and deflection > 0):
            raise InputError(f"mesh deflection {deflection!r} must be a positive number of metres")
        key = float(deflection)
        if key not in self._mesh_cache:
            if self._mesher is None:
                self._mesh_cache[key] = (np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), np.zeros(0, np.int64))
            else:
                self._mesh_cache[key] = self._mesher(key)
        return self._mesh_cache[key]


_Item = TypeVar("_Item", Edge, Face)


def _by_id(items: Sequence[_Item], item_id: Any, what: str, source: str) -> _Item:
    """``items[item_id]`` for an integer id in range; InputError naming the id otherwise."""
    try:
        i = int(item_id)
    except (TypeError, ValueError):
        raise InputError(f"{what} id {item_id!r} is not an integer") from None
    if i != item_id or not 0 <= i < len(items):
        raise InputError(f"unknown {what} id {item_id!r} in {source} (valid ids are 0 to {len(items) - 1})")
    return items[i]


def _edge_extent_points(e: Edge) -> FloatArray:
    g = e.geom
    if g["type"] == "polyline":
        return g["points"]
    if g["type"] == "bspline":
        return g["poles"]  # the convex hull property bounds the curve; tight enough for a box
    pts = conic_points(e, 65)
    return pts if pts is not None else np.stack([e.start, e.end])


def conic_points(e: Edge, n: int) -> FloatArray | None:
    """(n, 3) float, metres: n points evenly spaced in parameter along a line, circle or ellipse edge
    (its exact ``geom``); None for any other curve type."""
    g = e.geom
    u = np.linspace(e.u0, e.u1, n)
    if g["type"] == "line":
        return np.asarray(g["p"] + np.outer(u, g["d"]), dtype=np.float64)
    if g["type"] == "circle":
        return np.asarray(g["c"] + g["r"] * (np.outer(np.cos(u), g["x"]) + np.outer(np.sin(u), g["y"])), dtype=np.float64)
    if g["type"] == "ellipse":
        return np.asarray(g["c"] + g["a"] * np.outer(np.cos(u), g["x"]) + g["b"] * np.outer(np.sin(u), g["y"]),
                          dtype=np.float64)
    return None
