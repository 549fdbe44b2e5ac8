"""The studio's robot: a pose at typed joints, the TCP jog by the closed-form IK (every branch), refusals."""

from __future__ import annotations

import numpy as np
import pytest

from _paths import DATA
from robsim import cell as cellmod
from robsim import spatial
from robsim.errors import InputError
from robsim.studio.robotview import robot_pose, tcp_jog, timeline


@pytest.fixture(scope="module")
def cell() -> cellmod.Cell:
    return cellmod.load(DATA / "nist_cell" / "cell.yaml")


def test_pose_and_tcp_jog_round_trip(cell: cellmod.Cell) -> None:
    joints = [10.0, -80.0, 80.0, 5.0, 30.0, -20.0]
    p = robot_pose(cell, joints)
    q = np.radians(joints)
    X_WT = cell.X_WC @ cell.robot.fk(q) @ cell.X_FT
    assert p["tcp_W"] == pytest.approx(X_WT[:3, 3] * 1000.0, abs=1e-3)
    assert p["within_limits"] and set(p["config"]) >= {"shoulder", "elbow", "wrist"}
    X = np.frombuffer(__import__("base64").b64decode(p["X"]), dtype=np.float32).reshape(-1, 4, 4)
    assert len(X) == cell.robot.dof + 2  # base, links, flange
    assert np.allclose(X[-1].T, cell.X_WC @ cell.robot.fk(q), atol=1e-5)  # column-major flange pose

    got = tcp_jog(cell, p["tcp_W"], p["rpy_W"], [0, -90, 90, 0, 0, 0])
    assert got["branches"][got["chosen"]] == pytest.approx(joints, abs=1e-3)
    assert sum(b is not None for b in got["branches"]) >= 2  # the other branches are listed too
    for b in got["branches"]:
        if b is not None:  # every branch listed reaches the same TCP pose
            Xb = cell.X_WC @ cell.robot.fk(np.radians(b)) @ cell.X_FT
            assert np.allclose(Xb[:3, 3] * 1000.0, p["tcp_W"], atol=1e-2)
            assert np.allclose(Xb[:3, :3], spatial.matrix_from_rpy(np.radians(p["rpy_W"])), atol=1e-5)


def test_refusals(cell: cellmod.Cell) -> None:
    far = tcp_jog(cell, [5000, 0, 0], [0, 0, 0], [0] * 6)
    assert far["chosen"] is None and "no IK branch" in far["reason"]
    with pytest.raises(InputError, match="6 joint values"):
        robot_pose(cell, [1, 2, 3])
    with pytest.raises(InputError, match="finite"):
        robot_pose(cell, [0, 0, float("inf"), 0, 0, 0])
    with pytest.raises(InputError, match="TCP jog"):
        tcp_jog(cell, [1, 2], [0, 0, 0], [0] * 6)
    assert timeline(cell, None, None) is None
