"""Tool frames along edges: face normals, the industrial frame, the seam bisector and process angles.

The industrial frame at a path point P (``X_KP``, path point P in the workpiece frame K):

* Z points **into** the surface: the opposite of the chosen adjacent face's outward normal,
  evaluated at that point (so it follows curved faces);
* X along the direction of travel (the tangent, made orthogonal to Z);
* Y = Z x X completes the right-handed frame.

``bisector`` takes Z opposite the bisector of the two adjacent faces' normals (a fillet-weld seam).
Process angles (:func:`process_transform`) then tilt (work angle) about X, lead/lag (travel angle)
about Y, spin about Z, and offset the point laterally along Y and back along Z (stand-off).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from robsim.cad.normals import bspline_surface_normals, kernel_normals_on_edge, pcurve_uv, surface_normals
from robsim.cad.workpiece import Edge, Workpiece
from robsim.errors import InputError
from robsim.spatial import FloatArray

__all__ = ["face_normals", "frames_from_axes", "tool_frames", "process_transform", "FRAMES"]

FRAMES = ("industrial", "bisector", "paper")
_UP = np.array([0.0, 0.0, 1.0])


def _unit(v: FloatArray) -> FloatArray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


def fill_nan_rows(N: FloatArray) -> FloatArray:
    """Replace NaN rows (singular surface points) by the nearest valid row."""
    bad = ~np.isfinite(N).all(axis=1)
    if not bad.any():
        return N
    good = np.flatnonzero(~bad)
    if len(good) == 0:
        return np.broadcast_to(_UP, N.shape).copy()
    idx = np.arange(len(N))
    nearest = good[np.clip(np.searchsorted(good, idx), 0, len(good) - 1)]
    prev = good[np.clip(np.searchsorted(good, idx) - 1, 0, len(good) - 1)]
    pick = np.where(np.abs(prev - idx) < np.abs(nearest - idx), prev, nearest)
    out = N.copy()
    out[bad] = N[pick[bad]]
    return out


def face_normals(wp: Workpiece, edge: Edge, face_id: int | None, u: ArrayLike, P: FloatArray) -> FloatArray:
    """Outward unit normals of a face along an edge.

    Parameters
    ----------
    wp : Workpiece
    edge : Edge
    face_id : int or None
        An adjacent face of the edge; None for edges without faces, which use ``edge.normal``
        (DXF extrusion direction) or +Z of the workpiece frame K.
    u : (N,) float, edge parameters
    P : (N, 3) float, the edge's points at u, metres

    Returns
    -------
    (N, 3) float, unit outward normals in the workpiece frame K
    """
    u = np.asarray(u, dtype=float)
    if face_id is None:
        n = edge.normal if edge.normal is not None else _UP
        return np.broadcast_to(n, P.shape).copy()
    face = wp.faces[face_id]
    g = face.geom
    t = g["type"]
    if t == "kernel":
        return fill_nan_rows(kernel_normals_on_edge(face.handle, edge.handle, u, P))
    if t == "bsurf":
        # start from the pcurve sampled once per edge and interpolated, then exact by Gauss-Newton
        cache = g.setdefault("_uv", {})
        if edge.id not in cache:
            uk = np.linspace(edge.u0, edge.u1, 65)
            cache[edge.id] = (uk, pcurve_uv(face.handle, edge.handle, uk))
        uk, uvk = cache[edge.id]
        uv0 = np.column_stack([np.interp(u, uk, uvk[:, 0]), np.interp(u, uk, uvk[:, 1])])
        return fill_nan_rows(bspline_surface_normals(g, uv0, P))
    if t == "segments":
        seg_n = g["by_edge"][edge.id]
        cum = edge.geom["cum"]
        k = np.clip(np.searchsorted(cum, u, side="right") - 1, 0, len(cum) - 2)
        return seg_n[k]
    return fill_nan_rows(surface_normals(g, P))


def frames_from_axes(P: FloatArray, X: FloatArray, Z: FloatArray) -> FloatArray:
    """Right-handed frames from an approximate X and an exact Z.

    Parameters
    ----------
    P : (N, 3) float, origins, metres
    X : (N, 3) float, the wanted X direction (made orthogonal to Z; where it is parallel to Z, the
        world axis least aligned with Z is used instead)
    Z : (N, 3) float, the Z axis (normalised here)

    Returns
    -------
    (N, 4, 4) float poses
    """
    Z = _unit(Z)
    X = X - np.einsum("ij,ij->i", X, Z)[:, None] * Z
    size = np.linalg.norm(X, axis=1)
    bad = size < 1e-9
    if bad.any():  # travel along the tool axis (a wire edge along Z): any X perpendicular to Z
        Zb = Z[bad]
        ref = np.eye(3)[np.argmin(np.abs(Zb), axis=1)]
        X[bad] = ref - np.einsum("ij,ij->i", ref, Zb)[:, None] * Zb
        size[bad] = np.linalg.norm(X[bad], axis=1)
    X = X / size[:, None]
    Y = np.empty_like(X)  # Z x X, written out: np.cross costs more than the rest for short paths
    Y[:, 0] = Z[:, 1] * X[:, 2] - Z[:, 2] * X[:, 1]
    Y[:, 1] = Z[:, 2] * X[:, 0] - Z[:, 0] * X[:, 2]
    Y[:, 2] = Z[:, 0] * X[:, 1] - Z[:, 1] * X[:, 0]
    out = np.zeros((len(P), 4, 4))
    out[:, :3, 0] = X
    out[:, :3, 1] = Y
    out[:, :3, 2] = Z
    out[:, :3, 3] = P
    out[:, 3, 3] = 1.0
    return out


def tool_frames(
    wp: Workpiece,
    edge: Edge,
    u: ArrayLike,
    P: FloatArray,
    T: FloatArray,
    *,
    frame: str = "industrial",
    face: int | None = None,
) -> FloatArray:
    """Tool frames ``X_KP`` (N, 4, 4), workpiece frame K, at points of one edge.

    Parameters
    ----------
    wp, edge : the workpiece and the edge
    u : (N,) float, parameters; P : (N, 3) points; T : (N, 3) unit tangents in the direction of travel
    frame : ``"industrial"`` (Z into ``face``) or ``"bisector"`` (Z into the bisector of both faces)
    face : int or None
        The face whose normal gives Z (must be adjacent to the edge); None picks the first one.
    """
    if face is not None and face not in edge.faces:
        raise InputError(f"face {face} is not adjacent to edge {edge.id} (its faces are {list(edge.faces)})")
    if frame == "industrial":
        fid = face if face is not None else (edge.faces[0] if edge.faces else None)
        n = face_normals(wp, edge, fid, u, P)
    elif frame == "bisector":
        if len(edge.faces) >= 2:
            n = _unit(face_normals(wp, edge, edge.faces[0], u, P) + face_normals(wp, edge, edge.faces[1], u, P))
        else:
            n = face_normals(wp, edge, edge.faces[0] if edge.faces else None, u, P)
    else:
        raise InputError(f"frame {frame!r} is not one of {list(FRAMES)}")
    return frames_from_axes(P, T, -n)


def process_transform(
    *,
    tilt: float = 0.0,
    lead: float = 0.0,
    spin: float = 0.0,
    standoff: float = 0.0,
    lateral: float = 0.0,
) -> FloatArray:
    """(4, 4) float: ``X_PT``, the tool pose relative to a path point, from process values.

    ``X_PT = Trans(0, lateral, 0) @ Rx(tilt) @ Ry(lead) @ Rz(spin) @ Trans(0, 0, -standoff)``:
    the lateral offset moves the point sideways on the path frame's Y; the tool then tilts (work
    angle) about X, leads/lags (travel angle) about Y and spins about Z, all about the point; the
    stand-off backs the point away from the surface along the tilted tool axis. Radians, metres.
    """
    vals = {"tilt": tilt, "lead": lead, "spin": spin, "standoff": standoff, "lateral": lateral}
    for k, v in vals.items():
        if not np.isfinite(v):
            raise InputError(f"process value {k}={v!r} is not a finite number")
    from robsim.spatial import pose, rot_x, rot_y, rot_z

    R = rot_x(tilt) @ rot_y(lead) @ rot_z(spin)
    return pose(None, [0.0, lateral, 0.0]) @ pose(R) @ pose(None, [0.0, 0.0, -standoff])
