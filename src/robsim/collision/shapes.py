"""What a collision world is made of: the tool, obstacles and mesh files (inputs, validated).

The tool is given in the **flange** frame F (primitives or a triangle mesh, ``X_FT`` the TCP);
obstacles, the workpiece and fixtures, in their own frame placed in the world by ``X_WO``; meshes
as a file or a ``(vertices (V, 3), faces (F, 3))`` pair. Safety margins (m) inflate an object.
Metres throughout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robsim.errors import InputError
from robsim.robots.geometry import Shape
from robsim.spatial import FloatArray

__all__ = ["Tool", "Obstacle", "load_mesh"]


def load_mesh(path: str | Path, *, scale: float = 1.0, what: str = "mesh") -> tuple[FloatArray, np.ndarray]:
    """Read a triangle mesh file (STL, OBJ, PLY, GLB, ...) with trimesh.

    Returns ``(vertices (V, 3) in the file's frame times ``scale`` (to metres), faces (F, 3))``.
    A missing or unreadable file, or one without triangles, is an :class:`InputError`.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{what}: mesh file '{p}' does not exist.")
    import trimesh

    try:
        m = trimesh.load(str(p), force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds
        raise InputError(f"{what}: mesh file '{p}' cannot be read ({exc}).") from None
    V = np.asarray(getattr(m, "vertices", np.zeros((0, 3))), dtype=np.float64) * float(scale)
    F = np.asarray(getattr(m, "faces", np.zeros((0, 3))), dtype=np.int64)
    if len(F) == 0:
        raise InputError(f"{what}: mesh file '{p}' has no triangles.")
    return V, F


def _mesh_arrays(mesh: Any, what: str) -> tuple[FloatArray, np.ndarray]:
    """``(V, F)`` from a path, a ``(V, F)`` pair or a trimesh-like object, validated."""
    if isinstance(mesh, (str, Path)):
        return load_mesh(mesh, what=what)
    if hasattr(mesh, "vertices") and hasattr(mesh, "faces"):
        V, F = mesh.vertices, mesh.faces
    else:
        try:
            V, F = mesh
        except (TypeError, ValueError):
            raise InputError(f"{what}: a mesh must be a file path or a (vertices, faces) pair.") from None
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F)
    if V.ndim != 2 or V.shape[1] != 3 or not np.all(np.isfinite(V)):
        raise InputError(f"{what}: mesh vertices must be a finite (V, 3) array, got shape {V.shape}.")
    if F.ndim != 2 or F.shape[1] != 3 or len(F) == 0 or not np.issubdtype(F.dtype, np.integer):
        raise InputError(f"{what}: mesh faces must be a non-empty integer (F, 3) array, got shape {F.shape}.")
    if F.min() < 0 or F.max() >= len(V):
        raise InputError(f"{what}: mesh faces index vertices outside 0..{len(V) - 1}.")
    return V, F.astype(np.int64)


def _margin(value: float, what: str) -> float:
    m = float(value)
    if not math.isfinite(m) or m < 0:
        raise InputError(f"{what}: safety margin must be a finite number >= 0 m, got {value!r}.")
    return m


@dataclass
class Tool:
    """The tool on the flange.

    Parameters
    ----------
    shapes : list of Shape
        Primitives in the flange frame F (metres), or
    mesh : path or (vertices (V, 3), faces (F, 3))
        a triangle mesh in the flange frame.
    X_FT : (4, 4)
        The TCP in the flange frame; its z axis is the tool axis (pointing out of the tool).
    margin : float
        Safety margin (m).
    """

    shapes: list[Shape] = field(default_factory=list)
    mesh: Any = None
    X_FT: ArrayLike = field(default_factory=lambda: np.eye(4))
    margin: float = 0.0
    name: str = "tool"


@dataclass
class Obstacle:
    """A static object of the cell: the workpiece or a fixture.

    ``shapes`` (primitives) or ``mesh`` (path or ``(V, F)``) in the object's own frame, placed in
    the world by ``X_WO``; ``margin`` (m) inflates it; ``workpiece=True`` marks the object the tool
    works on (the contact zone applies to it during process states).
    """

    name: str
    shapes: list[Shape] = field(default_factory=list)
    mesh: Any = None
    X_WO: ArrayLike = field(default_factory=lambda: np.eye(4))
    margin: float = 0.0
    workpiece: bool = False

    @classmethod
    def box(cls, name: str, size: ArrayLike, X_WO: ArrayLike | None = None, *, margin: float = 0.0) -> Obstacle:
        """A box of ``size`` (3,) m centred at the origin of ``X_WO``."""
        s = np.asarray(size, dtype=np.float64)
        if s.shape != (3,) or not np.all(s > 0):
            raise InputError(f"fixture '{name}': box size must be three positive lengths in m, got {size!r}.")
        return cls(name, shapes=[Shape("box", p0=(0.0, 0.0, 0.0), size=(float(s[0]), float(s[1]), float(s[2])))],
                   X_WO=np.eye(4) if X_WO is None else X_WO, margin=margin)
