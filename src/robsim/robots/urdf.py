"""URDF import without ROS: links, joints, inertials, geometry and the serial chain to a tip.

``load_urdf(path)`` parses a URDF file with ``xml.etree``, checks it (every malformed element
raises :class:`~robsim.errors.InputError` naming the file and the element), resolves mesh file
names (``package://pkg/...`` by looking for a folder ``pkg`` among the URDF's ancestors, their
children and ``ROS_PACKAGE_PATH``; ``file://`` and relative paths from the URDF's folder) and
extracts the serial chain from the root link to a tip:

* ``tip=None``: the link ``tool0`` when it exists, otherwise the end of the longest chain (most
  moving joints, then most joints, then the first name in alphabetical order);
* the flange is ``tool0`` when it hangs off the tip through fixed joints only, else the tip.

URDF "continuous" joints become revolute joints without limits (``UrdfModel.limits`` gives
them [-2*pi, 2*pi]). Inertials and geometry of links attached through fixed joints are folded
into the moving link they ride on, so ``inertias``, ``visuals`` and ``collisions`` hold one entry
per frame of :meth:`Chain.link_poses` (base link, then each moving link). Xacro files must be
expanded first (``xacro robot.urdf.xacro > robot.urdf``).
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Container
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np

from robsim.errors import InputError
from robsim.robots.chain import Chain, ChainKinematics, Joint
from robsim.spatial import FloatArray

if TYPE_CHECKING:
    from robsim.robots.base import Robot


__all__ = ["Geometry", "Inertial", "Link", "UrdfModel", "load_urdf", "robot_from_urdf"]

_URDF_JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")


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


@dataclass(frozen=True, eq=False)
class UrdfModel:
    """A parsed URDF and the serial chain chosen from it.

    Attributes
    ----------
    path : Path
        The URDF file.
    name : str
        ``<robot name>``.
    links : dict[str, Link]
        Every link of the file.
    joints : dict[str, Joint]
        Every revolute/continuous/prismatic/fixed joint of the file.
    joint_types : dict[str, str]
        The URDF type of every joint (including floating and planar ones).
    root, tip, flange : str
        Root link, tip link of the chain and flange (tool0) link.
    chain : Chain
        Root link to tip, with ``X_LF`` the tip -> flange transform.
    inertias : list of (mass, com (3,), I (3, 3))
        One per frame of ``chain.link_poses`` after the base (each moving link, with links fixed
        to it folded in), in that link frame; (0, zeros, zeros) where nothing has mass.
    base_inertia : (mass, com (3,), I (3, 3))
        The same for the base link (with the links fixed to it).
    visuals, collisions : list of list of Geometry
        One list per frame of ``chain.link_poses`` (base link first), shapes expressed in it.
    """

    path: Path
    name: str
    links: dict[str, Link]
    joints: dict[str, Joint]
    joint_types: dict[str, str]
    root: str
    tip: str
    flange: str
    chain: Chain
    inertias: list[tuple[float, FloatArray, FloatArray]]
    base_inertia: tuple[float, FloatArray, FloatArray]
    visuals: list[list[Geometry]]
    collisions: list[list[Geometry]]

    @property
    def dof(self) -> int:
        return self.chain.dof

    @property
    def joint_names(self) -> list[str]:
        return self.chain.joint_names

    @property
    def limits(self) -> FloatArray:
        """(n, 2) joint limits, rad or m (continuous joints: [-2*pi, 2*pi])."""
        return self.chain.limits

    @property
    def max_speed(self) -> FloatArray:
        """(n,) URDF ``velocity`` limits, rad/s or m/s (NaN where absent)."""
        return self.chain.max_speed

    @property
    def max_effort(self) -> FloatArray:
        """(n,) URDF ``effort`` limits, N m or N (NaN where absent)."""
        return self.chain.max_effort

    def kinematics(self, **options: int | float) -> ChainKinematics:
        """Numeric-IK kinematics of the chain (options as for :class:`ChainKinematics`)."""
        return ChainKinematics(self.chain, **options)  # type: ignore[arg-type]


# --------------------------------------------------------------------------------------------
# parsing helpers


class _Ctx:
    def __init__(self, path: Path) -> None:
        self.path = path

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
    base = ctx.path.parent
    candidates: list[Path] = []
    if uri.startswith("package://"):
        pkg, _, rel = uri[len("package://") :].partition("/")
        if not pkg or not rel:
            raise ctx.error(f"{where} mesh filename {uri!r} is not of the form package://PACKAGE/PATH.")
        for anc in (base, *base.parents):
            if anc.name == pkg:
                candidates.append(anc / rel)
            candidates.append(anc / pkg / rel)
        for d in filter(None, os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep)):
            candidates += [Path(d) / pkg / rel, Path(d) / rel] if Path(d).name != pkg else [Path(d) / rel]
    elif uri.startswith("file://"):
        p = Path(uri[len("file://") :])
        candidates.append(p if p.is_absolute() else base / p)
    else:
        p = Path(uri)
        candidates.append(p if p.is_absolute() else base / p)
    for c in candidates:
        if c.is_file():
            return c.resolve()
    if require:
        raise ctx.error(f"{where} mesh file {uri!r} not found (looked for {candidates[0]}).")
    return candidates[0]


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


# --------------------------------------------------------------------------------------------


def load_urdf(path: str | os.PathLike[str], *, tip: str | None = None, require_meshes: bool = True) -> UrdfModel:
    """Parse a URDF file and extract the serial chain from its root link to ``tip``.

    Parameters
    ----------
    path : path-like
        The ``.urdf`` file.
    tip : str, optional
        Tip link of the chain. Default: ``tool0`` if present, else the end of the longest chain.
    require_meshes : bool
        Raise when a mesh file cannot be found (default). With False the unresolved path is kept.

    Returns
    -------
    UrdfModel

    Raises
    ------
    InputError
        Unreadable file, bad XML, a missing or non-numeric attribute, an unknown joint type, a
        loop or several roots, a missing mesh, an unknown tip, or a chain through a floating,
        planar or mimic joint; the message names the file and the element.
    """
    p = Path(path)
    ctx = _Ctx(p)
    root_el = _read_root(ctx, p)
    links = _links(ctx, root_el, require_meshes)
    tree = _joints(ctx, root_el, links)
    root, order, path_to = _walk(ctx, links, tree)
    tip = _tip(ctx, links, tree, root, path_to, tip)
    chain_joints = path_to[tip]
    # the flange: tool0 when it hangs off the tip by fixed joints
    flange, X_LF = tip, np.eye(4)
    if tip != "tool0" and "tool0" in links:
        tail = path_to["tool0"]
        k = len(chain_joints)
        if tail[:k] == chain_joints and all(tree.types[j] == "fixed" for j in tail[k:]):
            flange = "tool0"
            for jn in tail[k:]:
                X_LF = X_LF @ tree.joints[jn].X_PJ
    try:
        chain = Chain([tree.joints[j] for j in chain_joints], X_LF)
    except InputError as exc:
        raise ctx.error(str(exc)) from None
    visuals, collisions, combined = _rigid_groups(tree, links, order, root, chain)
    return UrdfModel(
        path=p,
        name=root_el.get("name", p.stem),
        links=links,
        joints=tree.joints,
        joint_types=tree.types,
        root=root,
        tip=tip,
        flange=flange,
        chain=chain,
        inertias=combined[1:],
        base_inertia=combined[0],
        visuals=visuals,
        collisions=collisions,
    )


@dataclass
class _Tree:
    """The joints of a URDF file: ``joints`` (revolute, prismatic and fixed ones as chain joints),
    every joint's URDF ``types``, the ``mimic`` joints, ``parent_of`` (child link -> joint),
    ``children`` (link -> its joints) and ``ends`` (joint -> (parent link, child link))."""

    joints: dict[str, Joint] = field(default_factory=dict)
    types: dict[str, str] = field(default_factory=dict)
    mimic: set[str] = field(default_factory=set)
    parent_of: dict[str, str] = field(default_factory=dict)
    children: dict[str, list[str]] = field(default_factory=dict)
    ends: dict[str, tuple[str, str]] = field(default_factory=dict)


def _read_root(ctx: _Ctx, p: Path) -> ET.Element:
    """The ``<robot>`` element of an expanded URDF file."""
    try:
        text = p.read_bytes()
    except OSError as exc:
        raise InputError(f"{p}: cannot read the URDF file ({exc.strerror or exc}).") from None
    try:
        root_el = ET.fromstring(text)
    except ET.ParseError as exc:
        line, col = exc.position
        raise ctx.error(f"not valid XML (line {line}, column {col}).") from None
    if root_el.tag != "robot":
        raise ctx.error(f"the root element is <{root_el.tag}>, expected <robot>.")
    # expanded files often keep the xmlns:xacro declaration; only xacro elements mean "not expanded"
    if any(el.tag.startswith("{") and "xacro" in el.tag for el in root_el.iter()):
        raise ctx.error("is a xacro file; expand it with xacro first (xacro FILE > robot.urdf).")
    return root_el


def _element_name(ctx: _Ctx, el: ET.Element, tag: str, seen: Container[str]) -> tuple[str, str]:
    """The name of a ``<link>`` or ``<joint>`` and how messages call it; missing or repeated is an error."""
    name = el.get("name")
    if not name:
        raise ctx.error(f"a <{tag}> has no name.")
    if name in seen:
        raise ctx.error(f"{tag} {name!r} is defined twice.")
    return name, f"<{tag} name={name!r}>"


def _links(ctx: _Ctx, root_el: ET.Element, require_meshes: bool) -> dict[str, Link]:
    """Every ``<link>`` with its inertial and shapes."""
    links: dict[str, Link] = {}
    for el in root_el.findall("link"):
        name, where = _element_name(ctx, el, "link", links)
        inr_el = el.find("inertial")
        inertial = None if inr_el is None else _inertial(ctx, inr_el, where)
        vis = tuple(_geometry(ctx, v, name, f"{where} <visual>", require_meshes) for v in el.findall("visual"))
        col = tuple(_geometry(ctx, v, name, f"{where} <collision>", require_meshes) for v in el.findall("collision"))
        links[name] = Link(name, inertial, vis, col)
    if not links:
        raise ctx.error("has no <link> elements.")
    return links


def _joints(ctx: _Ctx, root_el: ET.Element, links: dict[str, Link]) -> _Tree:
    """Every ``<joint>``, checked: its type, its two links (a tree: one parent per link), its axis
    and limits."""
    tree = _Tree(children={name: [] for name in links})
    for el in root_el.findall("joint"):
        name, where = _element_name(ctx, el, "joint", tree.types)
        jtype = el.get("type")
        if jtype is None:
            raise ctx.error(f"{where} has no type.")
        if jtype not in _URDF_JOINT_TYPES:
            raise ctx.error(f"{where} has unknown type {jtype!r} (expected one of {', '.join(_URDF_JOINT_TYPES)}).")
        ends = []
        for tag in ("parent", "child"):
            e = el.find(tag)
            link = None if e is None else e.get("link")
            if not link:
                raise ctx.error(f"{where} has no <{tag} link=...>.")
            if link not in links:
                raise ctx.error(f"{where} names {tag} link {link!r}, which is not defined.")
            ends.append(link)
        parent, child = ends
        if child in tree.parent_of:
            first = tree.parent_of[child]
            raise ctx.error(
                f"{where} gives link {child!r} a second parent (joint {first!r} is the first); a URDF must be a tree."
            )
        if parent == child:
            raise ctx.error(f"{where} connects link {child!r} to itself.")
        tree.parent_of[child] = name
        tree.children[parent].append(name)
        tree.ends[name] = (parent, child)
        tree.types[name] = jtype
        if el.find("mimic") is not None:
            tree.mimic.add(name)
        X_PJ = _origin(ctx, el, where)
        axis_el = el.find("axis")
        axis = _floats(ctx, None if axis_el is None else axis_el.get("xyz"), 3, f"{where} <axis> xyz", (1.0, 0.0, 0.0))
        if jtype in ("revolute", "continuous", "prismatic") and np.linalg.norm(axis) < 1e-12:
            raise ctx.error(f"{where} <axis> is the zero vector.")
        if jtype in ("floating", "planar"):
            continue
        limits, speed, effort = _joint_limits(ctx, el, where, jtype)
        kind = {"continuous": "revolute"}.get(jtype, jtype)
        tree.joints[name] = Joint(
            name=name,
            kind=kind,  # type: ignore[arg-type]
            X_PJ=X_PJ,
            axis=axis if kind != "fixed" else np.array([1.0, 0.0, 0.0]),
            parent=parent,
            child=child,
            limits=limits,
            max_speed=speed,
            max_effort=effort,
        )
    return tree


def _joint_limits(ctx: _Ctx, el: ET.Element, where: str,
                  jtype: str) -> tuple[tuple[float, float] | None, float | None, float | None]:
    """A joint's ``<limit>``: (lower, upper) for revolute and prismatic joints, velocity and effort."""
    lim_el = el.find("limit")
    limits = speed = effort = None
    if jtype in ("revolute", "prismatic"):
        if lim_el is None:
            raise ctx.error(f"{where} of type {jtype} has no <limit>.")
        lo = _float(ctx, lim_el, "lower", f"{where} <limit>", 0.0)
        hi = _float(ctx, lim_el, "upper", f"{where} <limit>", 0.0)
        assert lo is not None and hi is not None
        if lo > hi:
            raise ctx.error(f"{where} <limit> lower {lo} is above upper {hi}.")
        limits = (lo, hi)
    if lim_el is not None and jtype != "fixed":
        speed = _float(ctx, lim_el, "velocity", f"{where} <limit>")
        effort = _float(ctx, lim_el, "effort", f"{where} <limit>")
        for key, v in (("velocity", speed), ("effort", effort)):
            if v is not None and v < 0:
                raise ctx.error(f"{where} <limit> {key} must not be negative, got {v}.")
    return limits, speed, effort


def _walk(ctx: _Ctx, links: dict[str, Link], tree: _Tree) -> tuple[str, list[str], dict[str, list[str]]]:
    """The root link, every link in walk order from it, and the joints from the root to each link."""
    roots = sorted(name for name in links if name not in tree.parent_of)
    if not roots:
        raise ctx.error("has no root link: the joints form a loop.")
    if len(roots) > 1:
        raise ctx.error(f"has {len(roots)} root links ({', '.join(roots[:5])}); the links must form one tree.")
    root = roots[0]
    # walk the tree from the root (a loop would leave links unreached)
    path_to: dict[str, list[str]] = {root: []}
    order = [root]
    for link in order:
        for jn in tree.children[link]:
            child = tree.ends[jn][1]
            path_to[child] = path_to[link] + [jn]
            order.append(child)
    if len(order) != len(links):
        stray = sorted(set(links) - set(order))
        raise ctx.error(f"links {', '.join(stray[:5])} are not connected to the root {root!r} (a loop).")
    return root, order, path_to


def _tip(ctx: _Ctx, links: dict[str, Link], tree: _Tree, root: str, path_to: dict[str, list[str]],
         tip: str | None) -> str:
    """The chain's tip link (see the module docstring), checked: no floating, planar or mimic joint
    on the way and at least one moving joint."""

    def moving(jn: str) -> bool:
        return tree.types[jn] not in ("fixed",)

    if tip is None:
        if "tool0" in links:
            tip = "tool0"
        else:
            leaves = [name for name in links if not tree.children[name]]
            tip = min(leaves, key=lambda n: (-sum(moving(j) for j in path_to[n]), -len(path_to[n]), n))
    elif tip not in links:
        raise ctx.error(f"tip link {tip!r} is not defined.")
    for jn in path_to[tip]:
        if tree.types[jn] in ("floating", "planar"):
            raise ctx.error(f"the chain to {tip!r} passes through {tree.types[jn]} joint {jn!r}, which is not supported.")
        if jn in tree.mimic:
            raise ctx.error(f"the chain to {tip!r} passes through mimic joint {jn!r}, which is not supported.")
    if not any(moving(j) for j in path_to[tip]):
        raise ctx.error(f"the chain from {root!r} to {tip!r} has no moving joint.")
    return tip


def _rigid_groups(tree: _Tree, links: dict[str, Link], order: list[str], root: str,
                  chain: Chain) -> tuple[list[list[Geometry]], list[list[Geometry]], list[tuple[float, FloatArray, FloatArray]]]:
    """Visuals, collisions and combined inertias per frame of ``link_poses`` (base, then each moving
    link): every link rides on the frame of the last chain joint before it (through fixed joints)."""
    active_index = {j.name: i for i, j in enumerate(chain.active)}
    group: dict[str, tuple[int, FloatArray] | None] = {root: (0, np.eye(4))}
    for link in order[1:]:
        jn = tree.parent_of[link]
        up = group[tree.ends[jn][0]]
        if jn in active_index:
            group[link] = (active_index[jn] + 1, np.eye(4))
        elif tree.types[jn] == "fixed" and up is not None:
            group[link] = (up[0], up[1] @ tree.joints[jn].X_PJ)
        else:
            group[link] = None  # behind a joint that is not part of the chain
    n = chain.dof
    visuals: list[list[Geometry]] = [[] for _ in range(n + 1)]
    collisions: list[list[Geometry]] = [[] for _ in range(n + 1)]
    masses: list[list[tuple[Inertial, FloatArray]]] = [[] for _ in range(n + 1)]
    for link in order:
        g = group[link]
        if g is None:
            continue
        k, X_KL = g
        visuals[k] += [v.moved(X_KL) for v in links[link].visuals]
        collisions[k] += [c.moved(X_KL) for c in links[link].collisions]
        if links[link].inertial is not None:
            masses[k].append((links[link].inertial, X_KL))  # type: ignore[arg-type]
    return visuals, collisions, [_combine(m) for m in masses]


_JOINT_BOUND_RAD = np.radians(1080.0)  # the robot library's bound: three turns
_LENGTH_BOUND_M = 20.0
_SPEED_BOUND = 200.0  # rad/s or m/s


def _check_chain_bounds(model: UrdfModel, path: Path) -> None:
    """The robot library's ranges for a URDF chain: revolute limits within ±1080°, prismatic ones
    and every joint offset within 20 m, speeds finite and at most 200 rad/s or m/s."""
    for j, (lo, hi), v in zip(model.chain.active, model.limits, model.max_speed, strict=True):
        where = f"<joint name={j.name!r}>"
        bound = _JOINT_BOUND_RAD if j.kind == "revolute" else _LENGTH_BOUND_M
        if max(abs(lo), abs(hi)) > bound:
            unit = f"{np.degrees(bound):g} deg" if j.kind == "revolute" else f"{bound:g} m"
            raise InputError(f"{path}: {where} <limit> lower/upper must lie within ±{unit}, got {lo:g}, {hi:g}.")
        if np.isfinite(v) and v > _SPEED_BOUND:
            raise InputError(f"{path}: {where} <limit> velocity must be at most {_SPEED_BOUND:g}, got {v:g}.")
    for jn, j in model.joints.items():
        if np.abs(j.X_PJ[:3, 3]).max() > _LENGTH_BOUND_M:
            raise InputError(f"{path}: <joint name={jn!r}> <origin> xyz must lie within ±{_LENGTH_BOUND_M:g} m.")


def robot_from_urdf(
    path: str | os.PathLike[str], *, tip: str | None = None, require_meshes: bool = True, **options: int | float
) -> Robot:
    """A :class:`~robsim.robots.base.Robot` with numeric-IK kinematics from a URDF file.

    Joint limits and speeds come from the URDF ``<limit>`` elements (continuous joints:
    [-2*pi, 2*pi]; a missing velocity: a 100 deg/s placeholder, named in ``sources``); max
    accelerations are estimated as full speed in 0.25 s. The brand is "generic", the home
    position zero moved into the limits. The parsed :class:`UrdfModel` (meshes, inertias) is
    ``robot.kin.urdf``. ``options`` go to :class:`ChainKinematics` (``n_seeds``, ...).
    """
    # the library's rules for unpublished speeds and accelerations
    from robsim.robots import _ACCEL_TIME_S, _PLACEHOLDER_SPEED_DEG_S
    from robsim.robots.base import Robot

    p = Path(path)
    model = load_urdf(p, tip=tip, require_meshes=require_meshes)
    _check_chain_bounds(model, p)
    kin = model.kinematics(**options)
    kin.urdf = model  # type: ignore[attr-defined]
    limits = model.limits
    speed = model.max_speed
    sources = {
        "kinematics": f"URDF {p.name}: chain {model.root} -> {model.tip}, flange {model.flange}",
        "limits": f"URDF {p.name} <limit> lower/upper (continuous joints: ±360°)",
        "max_speed": f"URDF {p.name} <limit> velocity",
        "max_accel": f"estimate: max speed reached in {_ACCEL_TIME_S} s (no published value)",
    }
    status = {"joint_limits": "published", "max_speed": "published", "max_accel": "estimate", "payload": "unknown",
              "max_tcp_speed": "estimate", "controller_base": "unverified", "inertias": "estimate"}
    sources.update(payload="a URDF carries no rated payload",
                   max_tcp_speed="no published figure: the largest flange speed RobSim finds with every joint at its "
                                 "maximum speed, over 4096 joint vectors inside the limits",
                   controller_base=f"URDF root link {model.root!r} taken as the mounting face and the controller base",
                   inertias="dynamics uses solid cylinders between the joint axes, not the URDF <inertial> data")
    missing = ~np.isfinite(speed) | (speed <= 0)
    if np.any(missing):
        names = ", ".join(n for n, m in zip(model.joint_names, missing, strict=True) if m)
        speed = np.where(missing, np.radians(_PLACEHOLDER_SPEED_DEG_S), speed)
        sources["max_speed"] += f"; {names}: no velocity, {_PLACEHOLDER_SPEED_DEG_S:g}°/s placeholder"
        status["max_speed"] = "placeholder"
    return Robot(
        id=p.stem,
        name=model.name,
        maker="",
        brand="generic",
        kin=kin,
        joint_limits=limits,
        max_speed=speed,
        max_accel=speed / _ACCEL_TIME_S,
        home=np.clip(0.0, limits[:, 0], limits[:, 1]),
        sources=sources,
        status="URDF",
        kind="urdf",
        data_status=status,
    )
