"""Sub-sampling of a sampled motion for collision checks: no step larger than the resolutions.

Between two samples the motion is linear in joint space; the checked states divide it so that no
joint moves more than ``joint_resolution`` (rad) and the TCP no more than ``tcp_resolution`` (m).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from robsim.spatial import FloatArray

if TYPE_CHECKING:
    from robsim.robots.base import Robot

__all__ = ["DEFAULT_TCP_RESOLUTION", "DEFAULT_JOINT_RESOLUTION", "densify"]

DEFAULT_TCP_RESOLUTION = 0.002
DEFAULT_JOINT_RESOLUTION = math.radians(1.0)


def densify(robot: Robot, q: FloatArray, *, X_FT: FloatArray | None = None, tcp_resolution: float = DEFAULT_TCP_RESOLUTION,
            joint_resolution: float = DEFAULT_JOINT_RESOLUTION) -> tuple[FloatArray, np.ndarray, FloatArray]:
    """Joint-space sub-samples of a sampled motion so that no step exceeds the resolutions.

    Between samples ``q[i]`` and ``q[i+1]`` the motion is linear in joint space; it is divided so
    that no joint moves more than ``joint_resolution`` (rad) and the TCP moves no more than
    ``tcp_resolution`` (m, straight-line distance between consecutive checked states) per step.

    Returns
    -------
    q_dense : (M, n) the samples and sub-samples in order (the first and last sample included)
    seg : (M,) int, index i of the segment (sample at or before the state)
    s : (M,) float in [0, 1), fraction along the segment (the last state has seg N-1, s 0)
    """
    q = np.asarray(q, dtype=np.float64)
    N = len(q)
    if N == 1:
        return q.copy(), np.zeros(1, dtype=np.int64), np.zeros(1)
    X_FT = np.eye(4) if X_FT is None else X_FT
    dq = np.diff(q, axis=0)
    steps = np.maximum(np.ceil(np.max(np.abs(dq), axis=1) / joint_resolution), 1).astype(np.int64)

    def tcp(qs: FloatArray) -> FloatArray:
        return (robot.fk(qs) @ X_FT)[..., :3, 3]

    p = tcp(q)
    steps = np.maximum(steps, np.ceil(np.linalg.norm(np.diff(p, axis=0), axis=1) / tcp_resolution).astype(np.int64))
    for _ in range(6):
        seg = np.repeat(np.arange(N - 1), steps)
        s = (np.arange(len(seg)) - np.repeat(np.cumsum(steps) - steps, steps)) / steps[seg]
        qd = np.concatenate([q[seg] + s[:, None] * dq[seg], q[-1:]])
        pd = tcp(qd)
        hop = np.linalg.norm(np.diff(pd, axis=0), axis=1)
        worst = np.zeros(N - 1)
        np.maximum.at(worst, seg, hop)
        over = worst > tcp_resolution * (1 + 1e-9)
        if not np.any(over):
            break
        steps[over] = np.ceil(steps[over] * worst[over] / tcp_resolution * 1.05).astype(np.int64)
    seg = np.concatenate([seg, [N - 1]])
    s = np.concatenate([s, [0.0]])
    return qd, seg, s
