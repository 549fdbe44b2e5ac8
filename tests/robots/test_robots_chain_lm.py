"""The compiled numeric IK (robsim.robots.chain.lm through ChainKinematics.solve_near): near-seeded
path following and cold multi-start on a chain with no closed form, solved to 1e-9 m."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from _paths import DATA
from robsim import robots
from robsim.robots.base import Robot
from robsim.robots.description import expand


@pytest.fixture(scope="module")
def offset_irb2400(tmp_path_factory: pytest.TempPathFactory) -> Robot:
    """The ROS-I IRB 2400 with its J6 axis 20 mm off the wrist centre: no closed form."""
    text = expand(DATA / "ros_industrial/abb_irb2400_support/urdf/irb2400.xacro")
    p = Path(tmp_path_factory.mktemp("irb")) / "irb2400_j6_off.urdf"
    p.write_text(text.replace('xyz="0.085 0 0"', 'xyz="0.085 0.02 0"'))
    r = robots.load(p, require_meshes=False)
    assert r.kind == "chain"
    return r


def _errors(r: Robot, q: np.ndarray, X: np.ndarray) -> tuple[float, float]:
    Y = r.fk(q)
    dp = np.linalg.norm(Y[:, :3, 3] - X[:, :3, 3], axis=-1).max()
    dR = np.abs(Y[:, :3, :3] - X[:, :3, :3]).max()
    return float(dp), float(dR)


def test_near_seeded_path_following_stays_on_the_branch(offset_irb2400: Robot) -> None:
    r = offset_irb2400
    q = r.random_joints(500, seed=11, span=np.pi)
    X = r.fk(q)
    near = q + np.random.default_rng(12).normal(0.0, 0.05, q.shape)
    sol = r.kin.solve_near(X, near=near, limits=r.joint_limits)
    assert np.isfinite(sol).all()
    dp, dR = _errors(r, sol, X)
    assert dp < 1e-9 and dR < 1e-9
    assert np.all(r.within_limits(sol))
    assert np.mean(np.abs(sol - q).max(axis=-1) < 1e-6) >= 0.99  # the branch of the previous point


def test_cold_multistart_and_an_unreachable_target(offset_irb2400: Robot) -> None:
    r = offset_irb2400
    q = r.random_joints(300, seed=13, span=np.pi)
    X = r.fk(q)
    X[-1, :3, 3] = [5.0, 0.0, 0.0]  # 5 m out: beyond the reach
    sol = r.kin.solve_near(X, limits=r.joint_limits)
    ok = np.isfinite(sol[:, 0])
    assert not ok[-1] and ok[:-1].mean() >= 0.99
    dp, dR = _errors(r, sol[ok], X[ok])
    assert dp < 1e-9 and dR < 1e-9
    # the branch search (Robot.ik) finds several distinct branches of a reachable pose
    branches = r.ik(X[:20])
    found = np.isfinite(branches[..., 0]).sum(axis=1)
    assert found.min() >= 2 and found.max() <= 8


def test_a_path_batch_follows_each_branch_in_its_row(offset_irb2400: Robot) -> None:
    r = offset_irb2400
    q0 = np.array([0.1, 0.3, 0.2, 0.3, 0.8, 0.2])
    qs = q0 + np.linspace(0.0, 1.0, 120)[:, None] * np.array([0.5, 0.3, -0.2, 0.4, 0.3, 0.6])
    X = r.fk(qs)[:, None].repeat(3, axis=1)  # (points, spins, 4, 4) as the planner asks
    X[:, 1, :3, :3] = X[:, 1, :3, :3] @ np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    Q = r.ik(X)  # (120, 3, 8, 6)
    ok = np.isfinite(Q[..., 0])
    assert ok.sum(axis=-1).min() >= 2
    Xr = np.broadcast_to(X[:, :, None], Q.shape[:3] + (4, 4))
    assert np.abs(r.fk(Q[ok]) - Xr[ok]).max() < 1e-9
    # the row of the path's own joints keeps them all along (a branch does not hop between rows)
    row = np.argmin(np.nan_to_num(np.abs(Q[0, 0] - qs[0]).max(axis=-1), nan=np.inf))
    np.testing.assert_allclose(Q[:, 0, row], qs, atol=1e-8)
