"""URDF parsing pieces: the shapes and mass properties of links, and the checked readers of
``<origin>``, ``<geometry>`` and ``<inertial>`` elements (every malformed element raises an
:class:`~robsim.errors.InputError` naming the file and the element).

Mesh file names resolve as ``package://pkg/...`` through :func:`robsim.robots.description.find_package`
(the cell's ``robot.packages``, the folders above the URDF, ``ROS_PACKAGE_PATH``,
``AMENT_PREFIX_PATH``), ``file://`` and relative paths from the URDF's folder.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

import numpy as np

from robsim.errors import InputError
from robsim.robots.description import find_package, searched
from robsim.spatial import FloatArray

__all__ = ["Geometry", "Inertial", "Link"]

@dataclass(frozen=True, eq=False)
class Geometry:
    """One visual or collision shape.

    Attributes
    ----------
    kind : {"mesh", "box", "cylinder", "sphere"}
    X_LG : (4, 4) float
        Shape frame in the frame it is listed under (its own link in ``UrdfModel.links``, the
        moving link in ``UrdfModel.visuals`` / ``collisions``), metres.
    link : str
        The URDF link the shape belongs to.
    filename : Path or None
        Resolved mesh file (meshes only).
    scale : (3,) float
        Mesh scale (ones unless given).
    size : (3,) float or None
        Box edge lengths, m.
    radius, length : float or None
        Cylinder (axis along z, centred) and sphere dimensions, m.
    """

    kind: Literal["mesh", "box", "cylinder", "sphere"]
    X_LG: FloatArray
    link: str
    filename: Path | None = None
    scale: FloatArray = field(default_factory=lambda: np.ones(3))
    size: FloatArray | None = None
    radius: float | None = None
    length: float | None = None

    def moved(self, X_AL: FloatArray) -> Geometry:
        """The same shape with its pose expressed in frame A (``X_AG = X_AL @ X_LG``)."""
        return replace(self, X_LG=X_AL @ self.X_LG)


@dataclass(frozen=True, eq=False)
class Inertial:
    """Mass properties of one link: mass (kg), centre of mass ``com`` (3,) m in the link frame,
    inertia ``I`` (3, 3) kg m^2 about the centre of mass in link-frame axes."""

    mass: float
    com: FloatArray
    I: FloatArray


@dataclass(frozen=True, eq=False)
class Link:
    """A URDF link with its inertial (None when absent) and shapes in its own frame."""

    name: str
    inertial: Inertial | None
    visuals: tuple[Geometry, ...]
    collisions: tuple[Geometry, ...]



class _Ctx:
    """The file being read (for messages) and the extra package folders of its mesh names."""

    def __init__(self, path: Path, packages: Sequence[str | os.PathLike[str]] = ()) -> None:
        self.path = path
        self.packages = tuple(packages)

    def error(self, what: str) -> InputError:
        return InputError(f"{self.path}: {what}")


def _describe(el: ET.Element) -> str:
    name = el.get("name")
    return f"<{el.tag} name={name!r}>" if name is not None else f"<{el.tag}>"


def _floats(ctx: _Ctx, text: str | None, n: int, where: str, default: tuple[float, ...] | None = None) -> FloatArray:
    if text is None:
        if default is None:
            raise ctx.error(f"{where} is missing.")
        return np.array(default, dtype=np.float64)
    parts = text.split()
    try:
        vals = np.array([float(p) for p in parts], dtype=np.float64)
    except ValueError:
        raise ctx.error(f"{where} must be {n} numbers, got {text!r}.") from None
    if vals.size != n or not np.all(np.isfinite(vals)):
        raise ctx.error(f"{where} must be {n} finite numbers, got {text!r}.")
    return vals


def _float(ctx: _Ctx, el: ET.Element, key: str, where: str, default: float | None = None) -> float | None:
    text = el.get(key)
    if text is None:
        return default
    return float(_floats(ctx, text, 1, f"{where} {key}")[0])


def _origin(ctx: _Ctx, parent: ET.Element, where: str) -> FloatArray:
    from robsim.spatial import matrix_from_rpy

    el = parent.find("origin")
    X = np.eye(4)
    if el is None:
        return X
    xyz = _floats(ctx, el.get("xyz"), 3, f"{where} <origin> xyz", (0.0, 0.0, 0.0))
    rpy = _floats(ctx, el.get("rpy"), 3, f"{where} <origin> rpy", (0.0, 0.0, 0.0))
    X[:3, :3] = matrix_from_rpy(rpy)
    X[:3, 3] = xyz
    return X


def _resolve_mesh(ctx: _Ctx, uri: str, where: str, require: bool) -> Path:
    base = ctx.path.parent.resolve()
    if uri.startswith("package://"):
        pkg, _, rel = uri[len("package://") :].partition("/")
        if not pkg or not rel:
            raise ctx.error(f"{where} mesh filename {uri!r} is not of the form package://PACKAGE/PATH.")
        folder = find_package(pkg, base, ctx.packages)
        if folder is None:
            if require:
                raise ctx.error(f"{where} mesh file {uri!r} not found: package {pkg!r} is not in "
                                f"{searched(base, ctx.packages)}.")
            return Path(pkg) / rel
        candidate = folder / rel
    elif uri.startswith("file://"):
        p = Path(uri[len("file://") :])
        candidate = p if p.is_absolute() else base / p
    else:
        p = Path(uri)
        candidate = p if p.is_absolute() else base / p
    if candidate.is_file():
        return candidate.resolve()
    if require:
        raise ctx.error(f"{where} mesh file {uri!r} not found (looked for {candidate}).")
    return candidate


def _geometry(ctx: _Ctx, el: ET.Element, link: str, where: str, require_meshes: bool) -> Geometry:
    X = _origin(ctx, el, where)
    g = el.find("geometry")
    if g is None or len(g) == 0:
        raise ctx.error(f"{where} has no <geometry> shape.")
    shape = g[0]
    w = f"{where} <{shape.tag}>"
    if shape.tag == "mesh":
        uri = shape.get("filename")
        if not uri:
            raise ctx.error(f"{w} has no filename.")
        path = _resolve_mesh(ctx, uri, where, require_meshes)
        scale = _floats(ctx, shape.get("scale"), 3, f"{w} scale", (1.0, 1.0, 1.0))
        return Geometry("mesh", X, link, filename=path, scale=scale)
    if shape.tag == "box":
        size = _floats(ctx, shape.get("size"), 3, f"{w} size")
        if np.any(size < 0):
            raise ctx.error(f"{w} size must not be negative.")
        return Geometry("box", X, link, size=size)
    if shape.tag == "cylinder":
        r, length = _float(ctx, shape, "radius", w), _float(ctx, shape, "length", w)
        if r is None or length is None or r < 0 or length < 0:
            raise ctx.error(f"{w} needs radius and length >= 0.")
        return Geometry("cylinder", X, link, radius=r, length=length)
    if shape.tag == "sphere":
        r = _float(ctx, shape, "radius", w)
        if r is None or r < 0:
            raise ctx.error(f"{w} needs a radius >= 0.")
        return Geometry("sphere", X, link, radius=r)
    raise ctx.error(f"{where} has unknown geometry <{shape.tag}> (expected mesh, box, cylinder or sphere).")


def _inertial(ctx: _Ctx, el: ET.Element, where: str) -> Inertial:
    w = f"{where} <inertial>"
    X = _origin(ctx, el, w)
    m_el = el.find("mass")
    if m_el is None:
        raise ctx.error(f"{w} has no <mass>.")
    mass = _float(ctx, m_el, "value", f"{w} <mass>")
    if mass is None or mass < 0:
        raise ctx.error(f"{w} <mass> needs a value >= 0.")
    i_el = el.find("inertia")
    if i_el is None:
        raise ctx.error(f"{w} has no <inertia>.")
    keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
    v = {}
    for k in keys:
        val = _float(ctx, i_el, k, f"{w} <inertia>")
        if val is None:
            raise ctx.error(f"{w} <inertia> is missing {k}.")
        v[k] = val
    I_C = np.array([[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]], [v["ixz"], v["iyz"], v["izz"]]])
    R = X[:3, :3]
    return Inertial(float(mass), X[:3, 3].copy(), R @ I_C @ R.T)


def _combine(parts: list[tuple[Inertial, FloatArray]]) -> tuple[float, FloatArray, FloatArray]:
    """Total mass, centre of mass and inertia about it of inertials placed at X_AL in frame A."""
    m = sum(inr.mass for inr, _ in parts)
    if m <= 0:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    coms = [X[:3, :3] @ inr.com + X[:3, 3] for inr, X in parts]
    c = sum(inr.mass * p for (inr, _), p in zip(parts, coms, strict=True)) / m
    I = np.zeros((3, 3))
    for (inr, X), p in zip(parts, coms, strict=True):
        R = X[:3, :3]
        d = p - c
        I += R @ inr.I @ R.T + inr.mass * (d @ d * np.eye(3) - np.outer(d, d))
    return float(m), np.asarray(c, dtype=np.float64), I


