"""A kernel shape (OpenCascade, in metres) to a :class:`Workpiece`: its topology (edges, faces, parts,
adjacency), the exact description of every curve and surface, its triangulation and its box.

Ids are the 1-based indices of the kernel's ``TopExp::MapShapes`` exploration minus one, which is
deterministic for the same file; degenerate edges (collapsed seams at cone apexes and sphere poles)
have no 3D curve and are left out, so edge ids are dense. Lengths come from the kernel
(``GCPnts_AbscissaPoint`` at 1e-10 relative tolerance) or in closed form for lines and circles.
The workpiece gets its mesher (:func:`triangulate`) and its box (:func:`shape_bbox`) from here.
"""

from __future__ import annotations

import math
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim.cad.workpiece import Edge, Face, Mesh, Part, Workpiece
from robsim.errors import InputError
from robsim.spatial import FloatArray

__all__ = ["from_shape", "triangulate", "shape_bbox"]


def _xyz(p: Any) -> FloatArray:
    return np.array([p.X(), p.Y(), p.Z()])


def _trsf_matrix(trsf: Any) -> FloatArray:
    X = np.eye(4)
    for i in range(3):
        for j in range(4):
            X[i, j] = trsf.Value(i + 1, j + 1)
    return X


def _axes(ax: Any) -> dict[str, FloatArray]:
    """A conic's centre ``c`` and its in-plane unit axes ``x``, ``y`` from its ``gp_Ax2``."""
    return {"c": _xyz(ax.Location()), "x": _xyz(ax.XDirection()), "y": _xyz(ax.YDirection())}


def _curve_geom(adaptor: Any) -> tuple[str, dict[str, Any], FloatArray]:
    """(kind, geom, breaks) of one edge from its BRepAdaptor_Curve (location applied)."""
    from OCP.GeomAbs import (
        GeomAbs_BezierCurve,
        GeomAbs_BSplineCurve,
        GeomAbs_Circle,
        GeomAbs_Ellipse,
        GeomAbs_Line,
    )

    t = adaptor.GetType()
    u0, u1 = adaptor.FirstParameter(), adaptor.LastParameter()
    no_breaks = np.zeros(0)
    if t == GeomAbs_Line:
        lin = adaptor.Line()
        return "line", {"type": "line", "p": _xyz(lin.Location()), "d": _xyz(lin.Direction())}, no_breaks
    if t == GeomAbs_Circle:
        c = adaptor.Circle()
        ax = c.Position()
        kind = "circle" if abs((u1 - u0) - 2 * math.pi) < 1e-9 else "arc"
        geom = {"type": "circle", **_axes(ax), "r": c.Radius()}
        return kind, geom, no_breaks
    if t == GeomAbs_Ellipse:
        el = adaptor.Ellipse()
        ax = el.Position()
        geom = {"type": "ellipse", **_axes(ax), "a": el.MajorRadius(), "b": el.MinorRadius()}
        return "ellipse", geom, no_breaks
    if t in (GeomAbs_BSplineCurve, GeomAbs_BezierCurve):
        if t == GeomAbs_BezierCurve:
            bz = adaptor.Bezier()
            p = bz.Degree()
            n = bz.NbPoles()
            poles = np.array([_xyz(bz.Pole(i)) for i in range(1, n + 1)])
            weights = np.array([bz.Weight(i) for i in range(1, n + 1)]) if bz.IsRational() else None
            knots = np.r_[np.zeros(p + 1), np.ones(p + 1)]
            kind, breaks = "bezier", no_breaks
        else:
            bs = adaptor.BSpline()
            if bs.IsPeriodic():
                bs = bs.Copy()
                bs.SetNotPeriodic()
            p = bs.Degree()
            n = bs.NbPoles()
            poles = np.array([_xyz(bs.Pole(i)) for i in range(1, n + 1)])
            weights = np.array([bs.Weight(i) for i in range(1, n + 1)]) if bs.IsRational() else None
            knots = np.array([bs.Knot(i) for i in range(1, bs.NbKnots() + 1)])
            mults = np.array([bs.Multiplicity(i) for i in range(1, bs.NbKnots() + 1)])
            full = np.repeat(knots, mults)
            breaks = knots[(mults >= p) & (knots > u0 + 1e-12) & (knots < u1 - 1e-12)]
            knots = full
            kind = "bspline"
        if weights is not None and np.ptp(weights) < 1e-15:
            weights = None  # uniform weights: a polynomial curve
        return kind, {"type": "bspline", "degree": p, "knots": knots, "poles": poles, "weights": weights}, breaks
    return "other", {"type": "kernel"}, no_breaks


_SURFACE_KINDS = {
    "GeomAbs_Plane": "plane",
    "GeomAbs_Cylinder": "cylinder",
    "GeomAbs_Cone": "cone",
    "GeomAbs_Sphere": "sphere",
    "GeomAbs_Torus": "torus",
    "GeomAbs_BezierSurface": "bezier",
    "GeomAbs_BSplineSurface": "bspline",
    "GeomAbs_SurfaceOfRevolution": "revolution",
    "GeomAbs_SurfaceOfExtrusion": "extrusion",
    "GeomAbs_OffsetSurface": "offset",
}


def _face_geom(face: Any) -> tuple[str, dict[str, Any]]:
    """(kind, outward-normal description) of a face; the sign is checked against the kernel."""
    from OCP.BRepAdaptor import BRepAdaptor_Surface
    from OCP.BRepLProp import BRepLProp_SLProps
    from OCP.TopAbs import TopAbs_REVERSED

    s = BRepAdaptor_Surface(face, True)
    kind = _SURFACE_KINDS.get(str(s.GetType()).split(".")[-1], "other")
    if kind in ("bspline", "bezier"):
        return kind, _bspline_surface_geom(s, face)
    if kind not in ("plane", "cylinder", "cone", "sphere", "torus"):
        return kind, {"type": "kernel"}
    um = 0.5 * (s.FirstUParameter() + s.LastUParameter())
    vm = 0.5 * (s.FirstVParameter() + s.LastVParameter())
    props = BRepLProp_SLProps(s, um, vm, 1, 1e-12)
    sign = -1.0 if face.Orientation() == TopAbs_REVERSED else 1.0
    if not props.IsNormalDefined():
        return kind, {"type": "kernel"}
    n_ref = sign * _xyz(props.Normal())
    p_ref = _xyz(s.Value(um, vm))
    if kind == "plane":
        ax = s.Plane().Position()
        geom: dict[str, Any] = {"type": "plane", "n": _xyz(ax.Direction()), "o": _xyz(ax.Location())}
    elif kind == "cylinder":
        ax = s.Cylinder().Position()
        geom = {"type": "cylinder", "o": _xyz(ax.Location()), "a": _xyz(ax.Direction())}
    elif kind == "cone":
        cone = s.Cone()
        ax = cone.Position()
        geom = {"type": "cone", "o": _xyz(ax.Location()), "a": _xyz(ax.Direction()), "semi": cone.SemiAngle()}
    elif kind == "sphere":
        geom = {"type": "sphere", "c": _xyz(s.Sphere().Position().Location())}
    else:
        tor = s.Torus()
        ax = tor.Position()
        geom = {"type": "torus", "o": _xyz(ax.Location()), "a": _xyz(ax.Direction()), "R": tor.MajorRadius()}
    geom["sign"] = 1.0
    from robsim.cad.normals import surface_normals  # analytic unsigned form, shared with robsim.path

    n_formula = surface_normals(geom, p_ref[None, :])[0]
    geom["sign"] = 1.0 if float(n_formula @ n_ref) >= 0 else -1.0
    if kind == "plane":
        geom["n"] = geom["n"] * geom["sign"]
        geom["sign"] = 1.0
    return kind, geom


def _bspline_surface_geom(s: Any, face: Any) -> dict[str, Any]:
    """Poles, weights and knots of a B-spline (or Bezier) face, location applied."""
    from OCP.TopAbs import TopAbs_REVERSED

    bs = s.BSpline()
    periods = [None, None]
    if bs.IsUPeriodic() or bs.IsVPeriodic():
        periods = [bs.UPeriod() if bs.IsUPeriodic() else None, bs.VPeriod() if bs.IsVPeriodic() else None]
        bs = bs.Copy()
        if bs.IsUPeriodic():
            bs.SetUNotPeriodic()
        if bs.IsVPeriodic():
            bs.SetVNotPeriodic()
    nu, nv = bs.NbUPoles(), bs.NbVPoles()
    poles = np.array([[_xyz(bs.Pole(i, j)) for j in range(1, nv + 1)] for i in range(1, nu + 1)])
    rational = bs.IsURational() or bs.IsVRational()
    weights = (
        np.array([[bs.Weight(i, j) for j in range(1, nv + 1)] for i in range(1, nu + 1)]) if rational else None
    )

    def full(n: int, knot: Any, mult: Any) -> FloatArray:
        return np.repeat([knot(i) for i in range(1, n + 1)], [mult(i) for i in range(1, n + 1)])

    return {
        "type": "bsurf",
        "pu": bs.UDegree(),
        "pv": bs.VDegree(),
        "tu": full(bs.NbUKnots(), bs.UKnot, bs.UMultiplicity),
        "tv": full(bs.NbVKnots(), bs.VKnot, bs.VMultiplicity),
        "poles": poles,
        "weights": weights,
        "periods": periods,
        "sign": -1.0 if face.Orientation() == TopAbs_REVERSED else 1.0,
    }


def from_shape(
    shape: Any, *, source: str | Path = "<shape>", units: str = "m", part_names: list[str | None] | None = None,
    skipped: list[str] | None = None, need_edges: bool = True,
) -> Workpiece:
    """Build a Workpiece from a kernel shape already in metres.

    ``part_names`` names the top-level children of a compound (the parts of an assembly); parts
    without a name are called ``<file stem>:<index>``. ``skipped`` is what the reader left out
    (``Workpiece.skipped``); ``need_edges=False`` accepts a shape without edges.
    """
    from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as IMap
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp

    emap, fmap = IMap(), IMap()
    TopExp.MapShapes_s(shape, TopAbs_EDGE, emap)
    TopExp.MapShapes_s(shape, TopAbs_FACE, fmap)
    if emap.Size() == 0 and need_edges:
        raise InputError(f"{source}: the file contains no edges (is it truncated, or only annotations?)")
    edge_id, occ_edges = _curved_edges(emap)
    if not occ_edges and need_edges:
        raise InputError(f"{source}: the file contains no edges with a 3D curve")
    parts, edge_part, face_part = _parts(shape, emap, fmap, edge_id, len(occ_edges), source, part_names)
    faces, edge_faces, seams = _faces(fmap, emap, edge_id, len(occ_edges), face_part)
    edges = [_edge(k, e, edge_faces[k], int(edge_part[k]), k in seams) for k, e in enumerate(occ_edges)]
    return Workpiece(edges, faces, source=source, units=units, parts=parts, shape=shape, skipped=skipped,
                     mesher=partial(triangulate, shape, [f.handle for f in faces]), bounds=partial(shape_bbox, shape))


def _curved_edges(emap: Any) -> tuple[NDArray[np.int64], list[Any]]:
    """The edges with a 3D curve: kernel map index -> edge id (-1 for the degenerate ones) and the edges."""
    from OCP.BRep import BRep_Tool
    from OCP.TopoDS import TopoDS

    edge_id = np.full(emap.Size() + 1, -1, dtype=np.int64)
    occ_edges: list[Any] = []
    for i in range(1, emap.Size() + 1):
        e = TopoDS.Edge(emap.FindKey(i))
        if BRep_Tool.Degenerated_s(e) or not BRep_Tool.IsGeometric_s(e):
            continue
        edge_id[i] = len(occ_edges)
        occ_edges.append(e)
    return edge_id, occ_edges


def _parts(shape: Any, emap: Any, fmap: Any, edge_id: NDArray[np.int64], n_edges: int, source: str | Path,
           part_names: list[str | None] | None) -> tuple[list[Part], NDArray[np.int64], NDArray[np.int64]]:
    """The parts (the children of a top-level compound, else the whole shape) and the part of every
    edge and face."""
    from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as IMap
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS_Iterator

    part_shapes = []
    if shape.ShapeType().name == "TopAbs_COMPOUND":
        it = TopoDS_Iterator(shape)
        while it.More():
            part_shapes.append(it.Value())
            it.Next()
    if len(part_shapes) < 2:
        part_shapes = [shape]
    edge_part = np.zeros(n_edges, dtype=np.int64)
    face_part = np.zeros(fmap.Size(), dtype=np.int64)
    parts = []
    stem = Path(str(source)).stem
    for k, ps in enumerate(part_shapes):
        pe, pf = IMap(), IMap()
        TopExp.MapShapes_s(ps, TopAbs_EDGE, pe)
        TopExp.MapShapes_s(ps, TopAbs_FACE, pf)
        eids = sorted({int(edge_id[emap.FindIndex(pe.FindKey(j))]) for j in range(1, pe.Size() + 1)} - {-1})
        fids = sorted(fmap.FindIndex(pf.FindKey(j)) - 1 for j in range(1, pf.Size() + 1))
        edge_part[eids] = k
        face_part[fids] = k
        X_OA = _trsf_matrix(ps.Location().Transformation())
        name = part_names[k] if part_names and k < len(part_names) and len(part_shapes) > 1 else None
        if name is None:
            name = f"{stem}:{k}" if len(part_shapes) > 1 else stem
        parts.append(Part(k, name, X_OA, tuple(eids), tuple(fids)))
    return parts, edge_part, face_part


def _faces(fmap: Any, emap: Any, edge_id: NDArray[np.int64], n_edges: int,
           face_part: NDArray[np.int64]) -> tuple[list[Face], list[list[int]], set[int]]:
    """The faces with their loops (the outer wire first), the faces of every edge (in face id
    order) and the seam edges (met twice in one loop)."""
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps
    from OCP.TopoDS import TopoDS

    faces: list[Face] = []
    edge_faces: list[list[int]] = [[] for _ in range(n_edges)]
    seams: set[int] = set()
    for i in range(1, fmap.Size() + 1):
        f = TopoDS.Face(fmap.FindKey(i))
        kind, geom = _face_geom(f)
        props = GProp_GProps()
        BRepGProp.SurfaceProperties_s(f, props)
        loops, loop_rev = _loops(f, emap, edge_id, seams)
        all_edges = [eid for loop in loops for eid in loop]
        for eid in dict.fromkeys(all_edges):
            edge_faces[eid].append(i - 1)
        faces.append(
            Face(
                id=i - 1,
                kind=kind,
                area=float(props.Mass()),
                edges=tuple(dict.fromkeys(all_edges)),
                loops=tuple(loops),
                loop_reversed=tuple(loop_rev),
                geom=geom,
                handle=f,
                part=int(face_part[i - 1]),
            )
        )
    return faces, edge_faces, seams


def _loops(f: Any, emap: Any, edge_id: NDArray[np.int64],
           seams: set[int]) -> tuple[list[tuple[int, ...]], list[tuple[bool, ...]]]:
    """A face's loops of edge ids (the outer wire first) and whether each edge runs reversed in
    it; edges met twice in a loop are added to ``seams``."""
    from OCP.BRepTools import BRepTools, BRepTools_WireExplorer
    from OCP.TopAbs import TopAbs_FORWARD, TopAbs_REVERSED, TopAbs_WIRE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    outer = BRepTools.OuterWire_s(f)
    wires: list[Any] = []
    ex = TopExp_Explorer(f, TopAbs_WIRE)
    while ex.More():
        w = TopoDS.Wire(ex.Current())
        (wires.insert(0, w) if w.IsSame(outer) else wires.append(w))
        ex.Next()
    loops, loop_rev = [], []
    for w in wires:
        ids, rev = [], []
        wx = BRepTools_WireExplorer(w, f)
        while wx.More():
            eid = int(edge_id[emap.FindIndex(wx.Current())])
            if eid >= 0:
                ori = wx.Current().Orientation()
                ids.append(eid)
                rev.append(ori == TopAbs_REVERSED)
                if ori not in (TopAbs_FORWARD, TopAbs_REVERSED):
                    rev[-1] = False
            wx.Next()
        for eid in ids:
            if ids.count(eid) > 1:
                seams.add(eid)
        if ids:
            loops.append(tuple(ids))
            loop_rev.append(tuple(rev))
    return loops, loop_rev


def _edge(k: int, e: Any, faces: list[int], part: int, seam: bool) -> Edge:
    """Edge ``k``: its kind, exact curve, length (closed form for lines and circles) and ends."""
    from OCP.BRepAdaptor import BRepAdaptor_Curve
    from OCP.GCPnts import GCPnts_AbscissaPoint

    ad = BRepAdaptor_Curve(e)
    kind, geom, breaks = _curve_geom(ad)
    u0, u1 = ad.FirstParameter(), ad.LastParameter()
    if geom["type"] == "line":
        length = u1 - u0
    elif geom["type"] == "circle":
        length = geom["r"] * (u1 - u0)
    else:
        length = GCPnts_AbscissaPoint.Length_s(ad, 1e-10)
    return Edge(id=k, kind=kind, length=float(length), faces=tuple(faces), u0=u0, u1=u1, geom=geom,
                start=_xyz(ad.Value(u0)), end=_xyz(ad.Value(u1)), breaks=breaks, handle=e, part=part, seam=seam)


def shape_bbox(shape: Any) -> FloatArray:
    """(2, 3) float, metres: the tight box of the shape's faces, free wires (annotation lines, construction
    curves) left out; of its edges when it has no face."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer

    box = Bnd_Box()
    ex = TopExp_Explorer(shape, TopAbs_FACE)
    while ex.More():
        BRepBndLib.AddOptimal_s(ex.Current(), box, False, False)
        ex.Next()
    if box.IsVoid():
        BRepBndLib.AddOptimal_s(shape, box, False, False)
    return np.array([_xyz(box.CornerMin()), _xyz(box.CornerMax())])


def triangulate(shape: Any, faces: list[Any], deflection: float) -> Mesh:
    """Triangulate a shape with BRepMesh: (vertices (V, 3) m, triangles (T, 3), face id per triangle)."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepMesh import BRepMesh_IncrementalMesh
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_REVERSED
    from OCP.TopLoc import TopLoc_Location

    BRepTools.Clean_s(shape)
    BRepMesh_IncrementalMesh(shape, deflection, False, 0.5, False)
    Vs, Ts, Fs = [], [], []
    base = 0
    for fid, f in enumerate(faces):
        loc = TopLoc_Location()
        tri = BRep_Tool.Triangulation_s(f, loc)
        if tri is None:
            continue
        n = tri.NbNodes()
        V = np.array([_xyz(tri.Node(i)) for i in range(1, n + 1)]).reshape(-1, 3)
        if not loc.IsIdentity():
            X = _trsf_matrix(loc.Transformation())
            V = V @ X[:3, :3].T + X[:3, 3]
        T = np.array([tri.Triangle(i).Get() for i in range(1, tri.NbTriangles() + 1)], dtype=np.int64) - 1
        if f.Orientation() == TopAbs_REVERSED:
            T = T[:, ::-1]
        Vs.append(V)
        Ts.append(T.reshape(-1, 3) + base)
        Fs.append(np.full(len(T), fid, dtype=np.int64))
        base += n
    if not Vs:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.concatenate(Vs), np.concatenate(Ts), np.concatenate(Fs)
