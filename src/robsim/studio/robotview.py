"""The robot in the studio: its display meshes, its pose at typed joints (jog), and the job's timeline.

Meshes and poses are those of the report (:mod:`robsim.viewer.robot`): link ``i`` of the bodies
moves with pose ``i`` of :func:`robsim.viewer.robot.robot_link_poses` (base, links, flange). Poses go
to the page as float32 4x4 matrices in column-major order (WebGL's), world frame W, metres.
Joints come and go in degrees (mm for prismatic joints), as in the cell file.
"""

from __future__ import annotations

import base64
import math
from typing import Any

import numpy as np

from robsim.errors import InputError

__all__ = ["robot_scene", "robot_pose", "tcp_jog", "timeline", "MAX_FRAMES"]

MAX_FRAMES = 1500
"""Most timeline frames sent to the page (the trajectory is resampled evenly in time)."""


def _b64(a: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(a).tobytes()).decode("ascii")


def _revolute(robot: Any) -> np.ndarray:
    return np.asarray(getattr(robot.kin, "is_revolute", np.ones(robot.dof, dtype=bool)), dtype=bool)


def _to_file(robot: Any, q: np.ndarray) -> np.ndarray:
    return np.where(_revolute(robot), np.degrees(q), q * 1000.0)


def _gl(X: np.ndarray) -> np.ndarray:
    """(..., 4, 4) poses as float32 column-major runs of 16."""
    return np.swapaxes(X, -1, -2).astype(np.float32)


def robot_scene(cell: Any) -> dict[str, Any]:
    """The robot's and the tool's display meshes (link frames, m) and its joints: ``bodies`` [{``V``, ``F``,
    ``rgb``, ``link``}], ``home`` and ``limits`` (deg or mm), and the pose at home (:func:`robot_pose`)."""
    from robsim.viewer.robot import robot_bodies

    robot = cell.robot
    tool_wp = cell.tool_body()
    tool = None if tool_wp is None else tool_wp.mesh()
    bodies, _ = robot_bodies(robot, tool=tool, X_FT=cell.X_FT, tool_name=str(cell.spec.tool.name))
    limits = np.stack([_to_file(robot, np.asarray(robot.joint_limits)[:, k]) for k in (0, 1)], axis=1)
    home = _to_file(robot, cell.home)
    return {"bodies": [{"V": _b64(b.vertices.astype(np.float32)), "F": _b64(b.faces.astype(np.int32)),
                        "rgb": list(b.rgb), "link": b.link} for b in bodies],
            "home": [round(float(v), 4) for v in home], "limits": np.round(limits, 4).tolist(),
            "pose": robot_pose(cell, home.tolist())}


def robot_pose(cell: Any, joints: Any) -> dict[str, Any]:
    """The robot at ``joints`` (deg, mm for prismatic joints): ``X`` link poses (base64 float32, (n + 2) x 16
    column-major, world), ``tcp_W`` (mm) and ``rpy_W`` (deg) of the TCP, ``config`` flags, ``within_limits``."""
    from robsim import spatial
    from robsim.viewer.robot import robot_link_poses

    robot = cell.robot
    try:
        v = np.asarray(joints, dtype=float).reshape(robot.dof)
    except (TypeError, ValueError):
        raise InputError(f"jog needs {robot.dof} joint values (deg), not {joints!r}.") from None
    if not np.isfinite(v).all():
        raise InputError(f"jog joint values {v.tolist()} must be finite.")
    q = np.where(_revolute(robot), np.radians(v), v / 1000.0)
    X_WL = robot_link_poses(robot, q[None], cell.X_WC)[0]
    X_WT = X_WL[-1] @ cell.X_FT
    cfg = {k: int(np.asarray(x).reshape(-1)[0]) for k, x in robot.config(q).items()} if hasattr(robot, "config") else {}
    return {"X": _b64(_gl(X_WL)), "tcp_W": [round(float(x) * 1000.0, 4) for x in X_WT[:3, 3]],
            "rpy_W": [round(math.degrees(float(a)), 4) for a in spatial.rpy_from_matrix(X_WT[:3, :3])],
            "config": cfg, "within_limits": bool(np.all(robot.within_limits(q)))}


def tcp_jog(cell: Any, xyz: Any, rpy: Any, near: Any) -> dict[str, Any]:
    """The robot with its TCP at ``xyz`` (mm) and ``rpy`` (deg) in the world, by the closed-form IK: every
    branch's joints (deg; None where it has none within the limits) as ``branches``, the one nearest ``near``
    (deg) as ``chosen`` and its pose (:func:`robot_pose`); ``chosen`` None and ``reason`` when no branch reaches."""
    from robsim import spatial

    robot = cell.robot
    try:
        p = np.asarray(xyz, dtype=float).reshape(3)
        a = np.asarray(rpy, dtype=float).reshape(3)
        v_near = np.asarray(near, dtype=float).reshape(robot.dof)
    except (TypeError, ValueError):
        raise InputError("a TCP jog needs xyz (3 mm), rpy (3 deg) and near (the joints, deg).") from None
    if not (np.isfinite(p).all() and np.isfinite(a).all() and np.isfinite(v_near).all()):
        raise InputError("a TCP jog's values must be finite.")
    rev = _revolute(robot)
    q_near = np.where(rev, np.radians(v_near), v_near / 1000.0)
    X_WT = spatial.pose(spatial.matrix_from_rpy(np.radians(a)), p / 1000.0)
    X_CF = spatial.invert(cell.X_WC) @ X_WT @ spatial.invert(cell.X_FT)
    Q = np.asarray(robot.ik(X_CF, near=q_near))
    ok = np.isfinite(Q).all(axis=1)
    branches = [[round(float(x), 4) for x in _to_file(robot, q)] if good else None for q, good in zip(Q, ok, strict=True)]
    if not ok.any():
        return {"branches": branches, "chosen": None, "reason": "no IK branch reaches this pose within the joint limits"}
    k = int(np.flatnonzero(ok)[np.argmin(np.linalg.norm(Q[ok] - q_near, axis=1))])
    return {"branches": branches, "chosen": k, "reason": "", **robot_pose(cell, branches[k])}


def timeline(cell: Any, trajectory: Any, check: Any) -> dict[str, Any] | None:
    """The job's motion for the page's timeline: ``t`` (s) and ``X`` (base64 float32, frames x (n + 2) x 16 link
    poses), at most :data:`MAX_FRAMES` frames; ``events``: collisions and near misses (``kind``, ``t``, ``pair``,
    ``value_mm``). None without a timed trajectory."""
    from robsim.viewer.robot import robot_link_poses

    if trajectory is None or len(trajectory.t) == 0:
        return None
    t = np.asarray(trajectory.t, dtype=float)
    ts = np.linspace(t[0], t[-1], min(MAX_FRAMES, len(t)))
    k = np.clip(np.searchsorted(t, ts), 0, len(t) - 1)
    X = robot_link_poses(cell.robot, np.asarray(trajectory.q)[k], cell.X_WC)
    events = [] if check is None else [
        {"kind": e.kind, "t": round(float(e.t), 4), "pair": list(e.pair), "value_mm": round(float(e.value_m) * 1e3, 3)}
        for e in check.events]
    return {"t": np.round(t[k], 4).tolist(), "X": _b64(_gl(X)), "links": int(X.shape[1]), "events": events}
