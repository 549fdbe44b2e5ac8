"""Generated link solids for robots without meshes: display and collision geometry.

Any robot whose kinematics give joint axes and link frames gets a body per link, sized from its
own kinematic parameters: a cylinder along each joint axis (the motor housing) and a capsule from
that joint to the next one (the link), a base column down to the floor and a flange disc. The
shapes are primitives (capsules, cylinders), which collision checks handle exactly and fast; the
same shapes are tessellated for display. URDF robots with meshes use their meshes instead
(``urdf.py``).

Every shape is given in its **link frame** (the frame that ``Robot.link_poses`` returns for that
link), so placing a link at joint values ``q`` is ``link_poses(q)[i] @ X_LS``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from robsim.robots import brands
from robsim.spatial import FloatArray, invert


@dataclass(frozen=True)
class Shape:
    """One primitive in a link frame.

    ``kind`` is "capsule" (segment ``p0`` -> ``p1`` with ``radius``), "cylinder" (centre ``p0``,
    unit ``axis``, ``radius``, ``length``) or "box" (centre ``p0``, ``size`` (3,) along the
    link frame axes). Lengths in metres.
    """

    kind: str
    p0: tuple[float, float, float]
    p1: tuple[float, float, float] = (0.0, 0.0, 0.0)
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    radius: float = 0.0
    length: float = 0.0
    size: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass
class LinkGeometry:
    """The shapes of one link (``index`` 0 is the fixed base) and its display colour (RGB 0..1)."""

    index: int
    name: str
    shapes: list[Shape] = field(default_factory=list)
    color: tuple[float, float, float] = (0.93, 0.55, 0.13)


def robot_scale(robot) -> float:  # noqa: ANN001 - Robot, kept import-free
    """A characteristic radius (m) for generated links: 5.5 % of the reach, within 25..200 mm."""
    return float(np.clip(0.055 * robot.reach, 0.025, 0.2))


def generate(robot, *, floor_z: float | None = None) -> list[LinkGeometry]:  # noqa: ANN001
    """Link solids for ``robot`` from its joint axes and link frames at the zero position.

    Parameters
    ----------
    robot : Robot
        Any robot of the library (OPW, UR or chain kinematics).
    floor_z : float, optional
        Height (m, controller base frame) the base column stands on; default the mounting face
        (``inv(robot.X_BC)``: c1 below the controller base for FANUC, Yaskawa, Staubli and
        Kawasaki, whose base frame is at the J2 height).
    """
    q0 = np.zeros(robot.dof)
    L = robot.link_poses(q0)  # (n + 1, 4, 4)
    pts, dirs = _axes(robot, q0)
    X_F = robot.fk(q0)
    r = robot_scale(robot)
    n = robot.dof
    if floor_z is None:
        floor_z = float(invert(np.asarray(robot.X_BC, dtype=np.float64))[2, 3])
    links: list[LinkGeometry] = []
    grey = (0.30, 0.32, 0.36)
    body = brands.info(robot.brand).color  # the maker's colour (robots/brands.yaml)

    # base column: floor to a little below the first joint's housing, around the J1 axis
    p1_axis = pts[0]
    top = p1_axis[2] + 0.35 * max(float(L[2, 2, 3] - p1_axis[2]), 2 * r) if n > 1 else p1_axis[2] + r
    base = LinkGeometry(0, "base", color=grey)
    X_L0B = invert(L[0])  # shapes live in the base link's frame, which need not be the base frame
    c_B = np.array([p1_axis[0], p1_axis[1], (floor_z + top) / 2])
    base.shapes.append(
        Shape("cylinder", p0=_t(X_L0B[:3, :3] @ c_B + X_L0B[:3, 3]), axis=_t(X_L0B[:3, :3] @ np.array([0.0, 0.0, 1.0])),
              radius=1.5 * r, length=max(top - floor_z, 0.02))
    )
    links.append(base)

    z_F, p_F = X_F[:3, 2], X_F[:3, 3]

    def behind_flange(e_B: np.ndarray, radius: float) -> np.ndarray:
        """Pull a point back so a solid of ``radius`` around it stays behind the flange plane
        (the tool lives in front of it; a link bulging past the flange would touch the tool)."""
        d = float((e_B - p_F) @ z_F)
        return e_B - (d + radius) * z_F if d > -radius else e_B

    for i in range(n):
        X_BL = L[i + 1]
        X_LB = invert(X_BL)
        here = pts[i]
        nxt = pts[i + 1] if i + 1 < n else p_F
        last = i == n - 1
        lk = LinkGeometry(i + 1, f"link_{i + 1}", color=body if not last else grey)
        rr = r * (1.0 if i < 3 else 0.75)
        a_L = X_LB[:3, :3] @ dirs[i]
        if not last:  # the motor housing on the joint axis (the flange's own axis has none)
            c_B = behind_flange(here, rr) if i >= n - 2 else here
            c_L = X_LB[:3, :3] @ c_B + X_LB[:3, 3]
            lk.shapes.append(Shape("cylinder", p0=_t(c_L), axis=_t(a_L), radius=rr, length=2.2 * rr))
        if last:  # the flange disc, its face on the flange plane
            t_disc = 0.1 * rr
            d_L = X_LB[:3, :3] @ (p_F - 0.5 * t_disc * z_F) + X_LB[:3, 3]
            lk.shapes.append(Shape("cylinder", p0=_t(d_L), axis=_t(X_LB[:3, :3] @ z_F), radius=0.8 * rr,
                                   length=t_disc))
            s_B = behind_flange(here, 0.6 * rr)
            e_B = p_F - (t_disc + 0.6 * rr) * z_F
            if float((e_B - s_B) @ z_F) > 1e-6:
                lk.shapes.append(Shape("capsule", p0=_t(X_LB[:3, :3] @ s_B + X_LB[:3, 3]),
                                       p1=_t(X_LB[:3, :3] @ e_B + X_LB[:3, 3]), radius=0.6 * rr))
        else:
            s_B, e_B = here, nxt
            if i >= n - 2:
                s_B, e_B = behind_flange(s_B, 0.85 * rr), behind_flange(e_B, 0.85 * rr)
            if np.linalg.norm(e_B - s_B) > 1e-6:
                lk.shapes.append(Shape("capsule", p0=_t(X_LB[:3, :3] @ s_B + X_LB[:3, 3]),
                                       p1=_t(X_LB[:3, :3] @ e_B + X_LB[:3, 3]), radius=0.85 * rr))
        links.append(lk)
    return links


def _axes(robot, q0: np.ndarray) -> tuple[FloatArray, FloatArray]:  # noqa: ANN001
    """Points on and directions of the joint axes in the base frame at ``q0``."""
    kin = robot.kin
    p, z = kin.joint_axes(robot._to_kin(q0))
    if not robot._identity_base:
        R, t = robot.X_CD[:3, :3], robot.X_CD[:3, 3]
        p = p @ R.T + t
        z = z @ R.T
    return p, z / np.linalg.norm(z, axis=-1, keepdims=True)


def _t(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def shape_mesh(shape: Shape, *, sections: int = 24) -> tuple[FloatArray, np.ndarray]:
    """Triangle mesh of a shape in its link frame: ``(vertices (V, 3) m, faces (F, 3) int)``."""
    import trimesh

    if shape.kind == "capsule":
        p0, p1 = np.asarray(shape.p0), np.asarray(shape.p1)
        h = float(np.linalg.norm(p1 - p0))
        m = trimesh.creation.capsule(height=h, radius=shape.radius, count=[sections, sections])
        m.apply_transform(_frame_along(0.5 * (p0 + p1), p1 - p0))  # trimesh primitives are centred
    elif shape.kind == "cylinder":
        m = trimesh.creation.cylinder(radius=shape.radius, height=shape.length, sections=sections)
        m.apply_transform(_frame_along(np.asarray(shape.p0), np.asarray(shape.axis)))
    elif shape.kind == "box":
        m = trimesh.creation.box(extents=shape.size)
        m.apply_translation(shape.p0)
    else:
        raise ValueError(f"unknown shape kind {shape.kind!r}")
    return np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64)


def _frame_along(p: np.ndarray, d: np.ndarray) -> FloatArray:
    """A transform whose z axis is ``d`` and origin ``p`` (trimesh builds primitives along z)."""
    z = d / max(float(np.linalg.norm(d)), 1e-12)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, :3] = np.stack([x, y, z], axis=1)
    T[:3, 3] = p
    return T


def link_meshes(robot, *, sections: int = 24) -> list[tuple[str, FloatArray, np.ndarray, tuple[float, float, float]]]:  # noqa: ANN001
    """One merged mesh per link: ``[(name, vertices (V, 3) in the link frame, faces, colour)]``."""
    out = []
    for lk in generate(robot):
        V, F = shapes_mesh(lk.shapes, sections=sections)
        out.append((lk.name, V, F, lk.color))
    return out


def torch_shapes(X_FT: np.ndarray, *, radius: float = 0.022, nozzle_radius: float = 0.010,
                 nozzle_length: float = 0.06, stick_out: float = 0.018) -> list[Shape]:
    """A generated MIG/MAG welding torch in the flange frame for a TCP ``X_FT`` (m).

    A mounting flange and a straight body (``radius``) leave the flange along its z axis, bend
    once, and the neck runs along the tool z axis into the gas nozzle (``nozzle_radius``, the
    last ``nozzle_length``), which ends ``stick_out`` before the TCP (the wire's free length), so
    a TCP on the seam leaves the nozzle clear of the part. Sizes are those of a common 350-500 A
    torch: a 20 mm nozzle, 18 mm stick-out.
    """
    X = np.asarray(X_FT, dtype=np.float64)
    tcp, z_t = X[:3, 3], X[:3, 2]
    nozzle_end = tcp - stick_out * z_t
    nozzle_start = nozzle_end - nozzle_length * z_t
    # the bend lies on the flange axis, level with the neck's start
    neck_len = max(0.3 * float(np.linalg.norm(tcp)), 0.05)
    bend = nozzle_start - neck_len * z_t
    bend_on_axis = np.array([0.0, 0.0, max(float(bend[2]), 0.03)])
    neck_r = 0.5 * (radius + nozzle_radius)
    return [
        Shape("cylinder", p0=(0.0, 0.0, 0.02), axis=(0.0, 0.0, 1.0), radius=1.6 * radius, length=0.04),
        Shape("capsule", p0=(0.0, 0.0, 0.04), p1=_t(bend_on_axis), radius=radius),
        Shape("capsule", p0=_t(bend_on_axis), p1=_t(nozzle_start), radius=neck_r),
        # the capsule's rounded end finishes exactly at the nozzle's end
        Shape("capsule", p0=_t(nozzle_start), p1=_t(nozzle_end - nozzle_radius * z_t), radius=nozzle_radius),
    ]


def shapes_mesh(shapes: list[Shape], *, sections: int = 24) -> tuple[FloatArray, np.ndarray]:
    """One merged triangle mesh ``(V, 3), (F, 3)`` of several shapes (same frame)."""
    verts, faces, off = [], [], 0
    for s in shapes:
        v, f = shape_mesh(s, sections=sections)
        verts.append(v)
        faces.append(f + off)
        off += len(v)
    return np.concatenate(verts), np.concatenate(faces)
