"""The part as the studio page draws and picks it: triangles grouped by face, edges as line runs, a camera.

Everything in metres, world frame W (the part placed by the cell), as float32/int32 arrays in
base64 (the page reads them into typed arrays). Triangles are sorted by face, so face ``f`` is the
run ``face_start[f] .. face_start[f] + face_count[f]`` of triangles; edge ``e`` is the run
``edge_start[e] .. + edge_count[e]`` of line-segment vertices. The camera is the page's orbit
camera (``RobSimGL.Camera``): it looks at ``target`` from ``dist`` metres, at azimuth ``yaw`` and
elevation ``pitch`` (rad), vertical field of view ``fovy`` (rad), z up; :func:`view_proj` is the same
matrix in Python.
"""

from __future__ import annotations

import base64
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

__all__ = ["part_scene", "fixture_meshes", "camera_for", "view_proj", "project", "eye"]

FOVY = 0.7
"""The page's vertical field of view, rad (as the report's renderer)."""


def _b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")


def _edge_points(e: Any) -> FloatArray:
    from robsim.cad import topology

    return topology.edge_polyline(e, 2 if e.kind == "line" else 65)


def part_scene(wp: Any, facts: dict[str, Any], X_WK: FloatArray) -> dict[str, Any]:
    """The workpiece's triangles and edges in the world, with the face and edge facts the page needs to
    highlight a loop or a chain without asking (ids, kinds, loops, faces, free)."""
    V, T = wp.mesh()
    fid = wp.mesh_face_ids()
    keep = fid >= 0
    order = np.argsort(fid[keep], kind="stable")
    T, fid = T[keep][order], fid[keep][order]
    n_faces = len(wp.faces)
    face_start = np.searchsorted(fid, np.arange(n_faces))
    face_count = np.searchsorted(fid, np.arange(n_faces), side="right") - face_start
    V_W = V @ X_WK[:3, :3].T + X_WK[:3, 3]
    runs, edge_start, edge_count, n = [], [], [], 0
    for e in wp.edges:
        P = _edge_points(e) @ X_WK[:3, :3].T + X_WK[:3, 3]
        seg = np.repeat(P, 2, axis=0)[1:-1]  # a polyline as GL_LINES pairs
        runs.append(seg)
        edge_start.append(n)
        edge_count.append(len(seg))
        n += len(seg)
    E = np.concatenate(runs) if runs else np.zeros((0, 3))
    on_faces = V_W[np.unique(T)] if len(T) else V_W
    lo, hi = (on_faces.min(axis=0), on_faces.max(axis=0)) if len(on_faces) else (np.zeros(3), np.zeros(3))
    return {
        "V": _b64(V_W.astype(np.float32)), "T": _b64(T.astype(np.int32)), "face_start": face_start.tolist(),
        "face_count": face_count.tolist(), "E": _b64(E.astype(np.float32)), "edge_start": edge_start,
        "edge_count": edge_count, "box": [lo.tolist(), hi.tolist()], "camera": camera_for(lo, hi),
        "faces": [{"id": f["id"], "kind": f["kind"], "loops": f["loops"]} for f in facts["faces"]],
        "edges": [{"id": e["id"], "kind": e["kind"], "faces": e["faces"], "loops": e["loops"], "free": e["free"]}
                  for e in facts["edges"]],
    }


def fixture_meshes(cell: Any) -> list[dict[str, Any]]:
    """The cell's fixtures as world-frame meshes (m) for display: ``name``, ``V`` float32, ``F`` int32 (base64)."""
    out = []
    for i, f in enumerate(cell.spec.fixtures):
        V, F = cell.fixture(i).mesh()
        X_WF = f.placement.matrix()
        out.append({"name": f.name, "V": _b64((V @ X_WF[:3, :3].T + X_WF[:3, 3]).astype(np.float32)),
                    "F": _b64(np.asarray(F).astype(np.int32))})
    return out


def camera_for(lo: FloatArray, hi: FloatArray) -> dict[str, Any]:
    """The camera the studio opens with: the part's box (free wires left out) in view, from above and aside."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    target = (lo + hi) / 2
    dist = 1.35 * max(float(np.linalg.norm(hi - lo)), 0.1)
    return {"target": target.tolist(), "dist": dist, "yaw": -0.9, "pitch": 0.75, "fovy": FOVY}


def _eye(cam: dict[str, Any]) -> FloatArray:
    cp = math.cos(cam["pitch"])
    t = np.asarray(cam["target"], dtype=float)
    return t + cam["dist"] * np.array([cp * math.cos(cam["yaw"]), cp * math.sin(cam["yaw"]), math.sin(cam["pitch"])])


def view_proj(cam: dict[str, Any], aspect: float) -> FloatArray:
    """(4, 4) the page's view-projection matrix (OpenGL clip space, z up) for ``cam`` and a width/height."""
    e, c = _eye(cam), np.asarray(cam["target"], dtype=float)
    z = (e - c) / np.linalg.norm(e - c)
    x = np.cross([0.0, 0.0, 1.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    V = np.eye(4)
    V[0, :3], V[1, :3], V[2, :3] = x, y, z
    V[:3, 3] = -V[:3, :3] @ e
    near, far = cam["dist"] / 50, cam["dist"] * 20
    f = 1 / math.tan(cam["fovy"] / 2)
    P = np.zeros((4, 4))
    P[0, 0], P[1, 1] = f / aspect, f
    P[2, 2], P[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    P[3, 2] = -1.0
    return P @ V


def project(cam: dict[str, Any], P_W: Any, width: float, height: float) -> FloatArray:
    """(N, 2) canvas pixel positions (from the top left) of world points ``P_W (N, 3)`` m (:func:`view_proj`)."""
    P = np.atleast_2d(np.asarray(P_W, dtype=float))
    c = np.c_[P, np.ones(len(P))] @ view_proj(cam, width / height).T
    return np.c_[(c[:, 0] / c[:, 3] + 1) / 2 * width, (1 - c[:, 1] / c[:, 3]) / 2 * height]


def eye(cam: dict[str, Any]) -> FloatArray:
    """(3,) the camera's eye in the world, m."""
    return _eye(cam)
