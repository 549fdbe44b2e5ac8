"""Calibration: TCP, frames, base, CSV input, YAML write-back and the residual picture.

Ground truth is simulated: random TCPs and frames, Gaussian noise of 0.05 mm per axis on points
and flange positions (and 0.005 deg on joints when the robot library is available). Noisy checks
use fixed seeds; "within 3 sigma" is judged against the covariance for the true noise level.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from robsim import calibrate as cal
from robsim import spatial
from robsim.cell import Frame
from robsim.errors import InputError

SIGMA = 0.05e-3  # m, per axis


def _random_rotations(rng: np.random.Generator, n: int, scale: float = 0.6) -> np.ndarray:
    """Orientations spread around a tool-down mean, as a person would jog them."""
    R0 = spatial.rot_x(math.pi)
    return R0 @ spatial.matrix_from_rotvec(rng.normal(size=(n, 3)) * scale)


def _pivot_poses(rng: np.random.Generator, t_FT: np.ndarray, c_B: np.ndarray, n: int, scale: float = 0.6):
    R = _random_rotations(rng, n, scale)
    p = c_B - np.einsum("nij,j->ni", R, t_FT)
    return spatial.pose(R, p)


def _truth(rng: np.random.Generator):
    t_FT = rng.uniform([-0.1, -0.1, 0.05], [0.1, 0.1, 0.4])
    c_B = rng.uniform([0.6, -0.4, 0.1], [1.2, 0.4, 0.8])
    return t_FT, c_B


def _random_frame(rng: np.random.Generator) -> np.ndarray:
    return spatial.pose(spatial.matrix_from_rotvec(rng.normal(size=3)), rng.uniform(-1.5, 1.5, 3))


# --------------------------------------------------------------------------------------------
# TCP


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(4, 60))
def test_tcp_zero_noise_exact(seed: int, n: int) -> None:
    rng = np.random.default_rng(seed)
    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, n)
    r = cal.calibrate_tcp(X_BF, min_spread=1e-3)  # exactness, not the threshold, is tested here
    assert np.abs(r.t_FT - t_FT).max() < 1e-9
    assert np.abs(r.c_B - c_B).max() < 1e-9
    assert r.rms < 1e-9
    assert r.residuals.shape == (n, 3) and r.distances.shape == (n,)
    np.testing.assert_allclose(r.X_FT[:3, 3], r.t_FT)
    np.testing.assert_allclose(r.X_FT[:3, :3], np.eye(3))


def test_tcp_contract_returns_position_and_rms() -> None:
    rng = np.random.default_rng(3)
    t_FT, c_B = _truth(rng)
    t, rms = cal.tcp_from_poses(_pivot_poses(rng, t_FT, c_B, 8))
    assert isinstance(t, np.ndarray) and t.shape == (3,) and t.dtype == np.float64
    assert isinstance(rms, float)
    np.testing.assert_allclose(t, t_FT, atol=1e-12)


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4])
def test_tcp_noise_within_3_sigma_and_rms_matches_noise(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = 50
    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, n)
    X_BF[:, :3, 3] += rng.normal(scale=SIGMA, size=(n, 3))
    r = cal.calibrate_tcp(X_BF)
    std_true = np.sqrt(np.diag(r.covariance(SIGMA))[:3])
    assert np.all(np.abs(r.t_FT - t_FT) < 3 * std_true), (r.t_FT - t_FT) / std_true
    # the reported per-pose RMS is sqrt(3 (N - 2) / N) sigma for this noise; sigma is estimated
    expected_rms = SIGMA * math.sqrt(3 * (n - 2) / n)
    assert 0.8 < r.rms / expected_rms < 1.2
    assert 0.8 < r.sigma / SIGMA < 1.2
    np.testing.assert_allclose(r.std_t_FT, np.sqrt(np.diag(r.cov)[:3]))
    assert r.std_t_FT.max() < 0.05e-3  # 50 well spread poses pin the TCP to a fraction of the noise


def test_tcp_reported_uncertainty_is_calibrated() -> None:
    """Over many trials the errors, in units of the reported sigma, have unit variance."""
    rng = np.random.default_rng(11)
    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, 12)
    z = []
    for _ in range(300):
        Xn = X_BF.copy()
        Xn[:, :3, 3] += rng.normal(scale=SIGMA, size=(12, 3))
        r = cal.calibrate_tcp(Xn)
        z.append((r.t_FT - t_FT) / np.sqrt(np.diag(r.covariance(SIGMA))[:3]))
    var = np.var(np.asarray(z), axis=0)
    assert np.all((var > 0.8) & (var < 1.2)), var


def test_tcp_residual_per_pose_points_at_the_bad_pose() -> None:
    rng = np.random.default_rng(5)
    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, 10)
    X_BF[6, :3, 3] += [0.002, 0.0, 0.0]
    r = cal.calibrate_tcp(X_BF)
    assert int(np.argmax(r.distances)) == 6
    assert r.distances[6] > 3 * np.delete(r.distances, 6).max()


def test_tcp_refuses_rotations_about_one_axis_and_names_the_direction() -> None:
    rng = np.random.default_rng(6)
    t_FT, c_B = _truth(rng)
    R = spatial.rot_z(rng.uniform(-1.5, 1.5, 8))  # turned only about flange Z
    X_BF = spatial.pose(R, c_B - np.einsum("nij,j->ni", R, t_FT))
    with pytest.raises(InputError, match=r"too similar.*\(0\.00, 0\.00, [-]?1\.00\)"):
        cal.calibrate_tcp(X_BF)


def test_tcp_refuses_repeated_and_nearly_equal_poses() -> None:
    rng = np.random.default_rng(7)
    t_FT, c_B = _truth(rng)
    X = _pivot_poses(rng, t_FT, c_B, 1)
    with pytest.raises(InputError, match="too similar"):
        cal.calibrate_tcp(np.repeat(X, 6, axis=0))
    X_near = _pivot_poses(rng, t_FT, c_B, 6, scale=0.01)
    with pytest.raises(InputError, match=r"rotation spread 0\.0\d+ rad < 0\.05"):
        cal.calibrate_tcp(X_near)
    # the same poses pass with a looser threshold, and then say how poorly the TCP is known
    r = cal.calibrate_tcp(X_near, min_spread=1e-4)
    assert r.spread < 0.05


def test_tcp_degenerate_input_errors() -> None:
    rng = np.random.default_rng(8)
    t_FT, c_B = _truth(rng)
    X = _pivot_poses(rng, t_FT, c_B, 6)
    with pytest.raises(InputError, match="at least 4 poses, got 3"):
        cal.calibrate_tcp(X[:3])
    Xn = X.copy()
    Xn[2, 0, 3] = np.nan
    with pytest.raises(InputError, match="NaN or infinite values in pose 3"):
        cal.calibrate_tcp(Xn)
    with pytest.raises(InputError, match=r"shape \(\.\.\., 4, 4\)"):
        cal.calibrate_tcp(np.zeros((5, 3, 4)))
    Xb = X.copy()
    Xb[1, :3, :3] *= 1.1
    with pytest.raises(InputError, match="not a proper rotation"):
        cal.calibrate_tcp(Xb)


def _tool_moves(X_ref: np.ndarray, direction_B: np.ndarray, lengths) -> np.ndarray:
    M = np.repeat(X_ref[None], len(lengths), axis=0)
    M[:, :3, 3] += np.asarray(lengths)[:, None] * direction_B
    return M


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_tcp_z_and_zx_orientation_exact(seed: int) -> None:
    rng = np.random.default_rng(seed)
    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, 6)
    R_FT = spatial.matrix_from_rotvec(rng.normal(size=3))
    R_BT = X_BF[-1, :3, :3] @ R_FT
    Xz = _tool_moves(X_BF[-1], R_BT[:, 2], [0.05])
    Xx = _tool_moves(X_BF[-1], R_BT[:, 0], [0.03, 0.06])
    r = cal.calibrate_tcp(X_BF, X_BF_z=Xz[0], X_BF_x=Xx, min_spread=1e-3)
    assert r.method == "TCP&Z,X"
    np.testing.assert_allclose(r.X_FT[:3, :3], R_FT, atol=1e-9)
    np.testing.assert_allclose(r.X_FT[:3, 3], t_FT, atol=1e-9)
    assert abs(r.xz_angle - math.pi / 2) < 1e-9
    rz = cal.calibrate_tcp(X_BF, X_BF_z=Xz, min_spread=1e-3)
    assert rz.method == "TCP&Z"
    np.testing.assert_allclose(rz.X_FT[:3, 2], R_FT[:, 2], atol=1e-9)
    R = rz.X_FT[:3, :3]
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0)


def test_tcp_z_orientation_with_noise_within_3_sigma() -> None:
    rng = np.random.default_rng(21)
    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, 20)
    R_FT = spatial.matrix_from_rotvec([0.3, -0.2, 0.5])
    R_BT = X_BF[-1, :3, :3] @ R_FT
    L = 0.1
    Xz = _tool_moves(X_BF[-1], R_BT[:, 2], [L])
    Xx = _tool_moves(X_BF[-1], R_BT[:, 0], [L])
    for X in (X_BF, Xz, Xx):
        X[..., :3, 3] += rng.normal(scale=SIGMA, size=X[..., :3, 3].shape)
    r = cal.calibrate_tcp(X_BF, X_BF_z=Xz, X_BF_x=Xx)
    # a direction from two points L apart: each perpendicular component has sigma sqrt(2) sigma / L
    s_dir = math.sqrt(2) * SIGMA / L
    ang_z = math.acos(np.clip(r.X_FT[:3, 2] @ R_FT[:, 2], -1, 1))
    assert ang_z < 3 * s_dir * math.sqrt(2)  # 2-D error radius, 3 sigma
    ang = spatial.angle_distance(r.X_FT, spatial.pose(R_FT))
    assert ang < 3 * s_dir * math.sqrt(3)


def test_tcp_z_move_errors() -> None:
    rng = np.random.default_rng(9)
    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, 6)
    Xz = _tool_moves(X_BF[-1], X_BF[-1, :3, 2], [0.05])
    turned = Xz.copy()
    turned[0, :3, :3] = turned[0, :3, :3] @ spatial.rot_x(math.radians(2.0))
    with pytest.raises(InputError, match=r"X_BF_z \(role z\) move 1 turns the tool by 2\.000 deg"):
        cal.calibrate_tcp(X_BF, X_BF_z=turned)
    with pytest.raises(InputError, match=r"only 1\.000 mm long"):
        cal.calibrate_tcp(X_BF, X_BF_z=_tool_moves(X_BF[-1], X_BF[-1, :3, 2], [0.001]))
    with pytest.raises(InputError, match="needs moves along the tool Z"):
        cal.calibrate_tcp(X_BF, X_BF_x=Xz)
    with pytest.raises(InputError, match="perpendicular"):
        cal.calibrate_tcp(X_BF, X_BF_z=Xz, X_BF_x=Xz)


# --------------------------------------------------------------------------------------------
# frames from points


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(3, 80), planar=st.booleans())
def test_frame_fit_zero_noise_exact(seed: int, n: int, planar: bool) -> None:
    rng = np.random.default_rng(seed)
    X_true = _random_frame(rng)
    P = rng.uniform(-0.5, 0.5, (n, 3))
    if planar:  # coplanar points: the SVD alone may return a reflection; the guard must not
        P[:, 2] = 0.0
    Q = P @ X_true[:3, :3].T + X_true[:3, 3]
    f = cal.fit_frame(P, Q)
    assert np.abs(f.X - X_true).max() < 1e-9
    assert f.rms < 1e-9
    assert np.linalg.det(f.X[:3, :3]) == pytest.approx(1.0)
    assert not f.outliers.any()
    X, rms = cal.frame_from_points(P, Q)
    assert np.abs(X - X_true).max() < 1e-9 and rms < 1e-9


def test_frame_fit_never_returns_a_reflection() -> None:
    rng = np.random.default_rng(12)
    P = rng.uniform(-0.5, 0.5, (20, 3))
    Q = P * [1.0, 1.0, -1.0]  # a mirror image: no rotation maps P onto it
    f = cal.fit_frame(P, Q)
    assert np.linalg.det(f.X[:3, :3]) == pytest.approx(1.0)
    assert f.rms > 0.05


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_frame_fit_1000_points_noise(seed: int) -> None:
    rng = np.random.default_rng(seed)
    X_true = _random_frame(rng)
    n = 1000
    P = rng.uniform(-0.5, 0.5, (n, 3))
    Q = P @ X_true[:3, :3].T + X_true[:3, 3] + rng.normal(scale=SIGMA, size=(n, 3))
    f = cal.fit_frame(P, Q)
    err = np.concatenate([f.X[:3, 3] - X_true[:3, 3], spatial.rotvec_from_matrix(f.X[:3, :3] @ X_true[:3, :3].T)])
    std = np.sqrt(np.diag(f.covariance(SIGMA)))
    assert np.all(np.abs(err) < 3 * std), err / std
    assert 0.95 < f.sigma / SIGMA < 1.05
    assert 0.95 < f.rms / (SIGMA * math.sqrt(3)) < 1.05
    assert 0.9 < f.robust_sigma / SIGMA < 1.1
    np.testing.assert_allclose(f.residuals, Q - P @ f.X[:3, :3].T - f.X[:3, 3], atol=1e-15)
    assert f.outliers.sum() <= 1 and f.inliers.all()


def test_frame_fit_reported_uncertainty_is_calibrated() -> None:
    rng = np.random.default_rng(13)
    X_true = _random_frame(rng)
    P = rng.uniform(-0.3, 0.3, (8, 3)) + [0.4, 0.0, 0.0]  # off-centre: the origin has a lever arm
    z = []
    for _ in range(300):
        Q = P @ X_true[:3, :3].T + X_true[:3, 3] + rng.normal(scale=SIGMA, size=P.shape)
        f = cal.fit_frame(P, Q)
        e = np.concatenate([f.X[:3, 3] - X_true[:3, 3], spatial.rotvec_from_matrix(f.X[:3, :3] @ X_true[:3, :3].T)])
        z.append(e / np.sqrt(np.diag(f.covariance(SIGMA))))
    var = np.var(np.asarray(z), axis=0)
    assert np.all((var > 0.75) & (var < 1.25)), var


def test_frame_fit_outliers_flagged_and_rejected() -> None:
    rng = np.random.default_rng(14)
    X_true = _random_frame(rng)
    n = 100
    P = rng.uniform(-0.5, 0.5, (n, 3))
    Q = P @ X_true[:3, :3].T + X_true[:3, 3] + rng.normal(scale=SIGMA, size=(n, 3))
    bad = [5, 40, 77]
    Q[bad] += rng.normal(size=(3, 3)) * 0.003 + 0.002
    flagged = cal.fit_frame(P, Q)
    assert sorted(np.flatnonzero(flagged.outliers)) == bad
    assert flagged.inliers.all() and flagged.iterations == 1
    clean = cal.fit_frame(P, Q, reject_outliers=True)
    assert sorted(np.flatnonzero(~clean.inliers)) == bad
    assert 0.85 < clean.rms / (SIGMA * math.sqrt(3)) < 1.15
    assert clean.rms < flagged.rms / 3
    err = clean.X[:3, 3] - X_true[:3, 3]
    assert np.all(np.abs(err) < 3 * np.sqrt(np.diag(clean.covariance(SIGMA)))[:3])
    assert clean.rms_all > clean.rms


def test_frame_fit_with_weights_ignores_zero_weight_points() -> None:
    rng = np.random.default_rng(15)
    X_true = _random_frame(rng)
    P = rng.uniform(-0.5, 0.5, (10, 3))
    Q = P @ X_true[:3, :3].T + X_true[:3, 3]
    Q[0] += 0.01
    w = np.ones(10)
    w[0] = 0.0
    f = cal.fit_frame(P, Q, weights=w)
    assert np.abs(f.X - X_true).max() < 1e-12


def test_frame_fit_refuses_when_most_points_are_outliers() -> None:
    """15 exact points and 25 with errors from 0.01 to 100 mm: the rejection cascades past half."""
    rng = np.random.default_rng(16)
    P = rng.uniform(-0.5, 0.5, (40, 3))
    Q = P.copy()
    Q[15:] += rng.normal(size=(25, 3)) * np.geomspace(1e-5, 1e-1, 25)[:, None]
    with pytest.raises(InputError, match="of 40 points are outliers at 5 robust sigmas; check that nominal"):
        cal.fit_frame(P, Q, reject_outliers=True)
    assert cal.fit_frame(P, Q).outliers.sum() < 20  # flagging alone does not cascade


def test_frame_fit_degenerate_input_errors() -> None:
    rng = np.random.default_rng(17)
    line = np.outer(np.linspace(0, 1, 6), [1.0, 2.0, 3.0])
    with pytest.raises(InputError, match="the nominal points are collinear"):
        cal.fit_frame(line, line + 0.1)
    P3 = rng.uniform(size=(6, 3))
    with pytest.raises(InputError, match="the measured points are collinear"):
        cal.fit_frame(P3, line)
    with pytest.raises(InputError, match="the nominal points are all the same point"):
        cal.fit_frame(np.ones((5, 3)), P3[:5])
    P = rng.uniform(size=(5, 3))
    with pytest.raises(InputError, match="at least 3 points, got 2"):
        cal.fit_frame(P[:2], P[:2])
    with pytest.raises(InputError, match="5 nominal and 4 measured"):
        cal.fit_frame(P, P[:4])
    Q = P.copy()
    Q[3, 1] = np.nan
    with pytest.raises(InputError, match="measured points has NaN or infinite values in point 4"):
        cal.fit_frame(P, Q)
    with pytest.raises(InputError, match=r"shape \(N, 3\)"):
        cal.fit_frame(P[:, :2], P[:, :2])
    with pytest.raises(InputError, match="weights"):
        cal.fit_frame(P, P, weights=[1, 1, -1, 1, 1])


def test_three_point_frame_exact_and_errors() -> None:
    rng = np.random.default_rng(18)
    X_true = _random_frame(rng)
    o, ex, ey = X_true[:3, 3], X_true[:3, 0], X_true[:3, 1]
    r = cal.frame_from_three_points(o, o + 0.4 * ex, o + 0.1 * ex + 0.3 * ey)
    assert np.abs(r.X - X_true).max() < 1e-12
    assert r.x_length == pytest.approx(0.4) and r.y_distance == pytest.approx(0.3)
    with pytest.raises(InputError, match="collinear"):
        cal.frame_from_three_points(o, o + 0.4 * ex, o + 0.8 * ex + 1e-4 * ey)
    with pytest.raises(InputError, match="X point is 1.000 mm from the origin"):
        cal.frame_from_three_points(o, o + 0.001 * ex, o + 0.3 * ey)
    with pytest.raises(InputError, match="NaN"):
        cal.frame_from_three_points(o, [np.nan, 0, 0], o + 0.3 * ey)


def test_base_in_world_from_tracker_points() -> None:
    rng = np.random.default_rng(19)
    X_WB = _random_frame(rng)
    t_FT = np.array([0.01, -0.02, 0.25])
    # the robot reaches 30 points with its TCP; the tracker measures them in the world
    R = _random_rotations(rng, 30, 0.4)
    p_BT = rng.uniform([0.5, -0.6, 0.0], [1.3, 0.6, 1.0], (30, 3))
    X_BF = spatial.pose(R, p_BT - np.einsum("nij,j->ni", R, t_FT))
    P_B = cal.tcp_points(X_BF, t_FT)
    np.testing.assert_allclose(P_B, p_BT, atol=1e-12)
    P_W = P_B @ X_WB[:3, :3].T + X_WB[:3, 3] + rng.normal(scale=SIGMA, size=P_B.shape)
    f = cal.base_from_points(P_W, P_B)
    err = np.concatenate([f.X[:3, 3] - X_WB[:3, 3], spatial.rotvec_from_matrix(f.X[:3, :3] @ X_WB[:3, :3].T)])
    assert np.all(np.abs(err) < 3 * np.sqrt(np.diag(f.covariance(SIGMA))))
    assert 0.75 < f.sigma / SIGMA < 1.25


# --------------------------------------------------------------------------------------------
# robot joints: the controller's joint values through the robot's forward kinematics

JOINT_SIGMA = math.radians(0.005)
ROBOT_ID = "abb_irb2400_10"


def _joints_touching(robot, X_BF: np.ndarray) -> np.ndarray:
    """One IK branch per flange pose (the first that exists), poses without one dropped."""
    q = robot.ik(X_BF, near=np.radians([0, 20, 10, 0, 40, 0]))
    ok = np.all(np.isfinite(q), axis=-1)
    pick = np.argmax(ok, axis=1)
    return q[np.arange(len(q)), pick][ok.any(axis=1)]


def _tcp_point_noise(robot, q: np.ndarray, t_FT: np.ndarray) -> np.ndarray:
    """Mean squared TCP position error (m^2) per pose for joint noise JOINT_SIGMA (linearised)."""
    J = robot.jacobian(q)
    X = robot.fk(q)
    lever = np.einsum("nij,j->ni", X[:, :3, :3], t_FT)  # flange origin -> TCP, base frame
    S = np.zeros((len(q), 3, 3))
    S[:, 0, 1], S[:, 0, 2], S[:, 1, 2] = -lever[:, 2], lever[:, 1], -lever[:, 0]
    S[:, 1, 0], S[:, 2, 0], S[:, 2, 1] = lever[:, 2], -lever[:, 1], lever[:, 0]
    J_tcp = J[:, :3, :] - S @ J[:, 3:, :]  # v_TCP = v_F + omega x lever
    return JOINT_SIGMA**2 * np.einsum("nij,nij->n", J_tcp, J_tcp)


def test_tcp_from_joint_values_with_robot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from robsim import robots

    robot = robots.load(ROBOT_ID)
    rng = np.random.default_rng(20)
    t_FT = np.array([0.02, -0.01, 0.22])
    c_B = np.array([0.9, 0.1, 0.6])
    q = _joints_touching(robot, _pivot_poses(rng, t_FT, c_B, 40, scale=0.35))
    assert len(q) >= 30
    X = cal.flange_poses_from_joints(robot, q)
    r0 = cal.calibrate_tcp(X)
    assert np.abs(r0.t_FT - t_FT).max() < 1e-9 and r0.rms < 1e-9
    qn = q + rng.normal(scale=JOINT_SIGMA, size=q.shape)
    r = cal.calibrate_tcp(cal.flange_poses_from_joints(robot, qn))
    assert np.all(np.abs(r.t_FT - t_FT) < 3 * r.std_t_FT), (r.t_FT - t_FT) / r.std_t_FT
    # the RMS matches the TCP scatter that 0.005 deg per joint causes (minus the fitted 6 dof)
    n = len(q)
    expected = math.sqrt(np.mean(_tcp_point_noise(robot, q, t_FT)) * (3 * n - 6) / (3 * n))
    assert 0.75 < r.rms / expected < 1.25, (r.rms, expected)
    # a joint CSV in degrees goes the same way, also through the command line
    path = tmp_path / "joints.csv"
    cols = [f"j{i + 1}" for i in range(robot.dof)]
    path.write_text(",".join(cols) + "\n" + "\n".join(",".join(repr(float(v)) for v in row) for row in np.degrees(q)) + "\n")
    m = cal.read_measurements(path)
    assert m.kind == "joints"
    np.testing.assert_allclose(cal.flange_poses_from_joints(ROBOT_ID, m.q), X, atol=1e-12)
    with pytest.raises(InputError, match="the robot has 6 joints but the joint values have 3 columns"):
        cal.flange_poses_from_joints(robot, q[:, :3])

    from robsim.cli import main

    assert main(["calibrate", "tcp", str(path), "--robot", ROBOT_ID, "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(got["t_FT_mm"], t_FT * 1000, atol=1e-6)


def test_base_from_joint_values_and_tracker_points() -> None:
    """The robot reaches 25 points (joint noise 0.005 deg); a tracker measures them (0.05 mm)."""
    from robsim import robots

    robot = robots.load(ROBOT_ID)
    rng = np.random.default_rng(26)
    X_WB = _random_frame(rng)
    t_FT = np.array([0.0, 0.03, 0.18])
    p_BT = rng.uniform([0.7, -0.5, 0.2], [1.2, 0.5, 1.0], (25, 3))
    R = _random_rotations(rng, 25, 0.3)
    q = _joints_touching(robot, spatial.pose(R, p_BT - np.einsum("nij,j->ni", R, t_FT)))
    assert len(q) >= 20
    P_B_true = cal.tcp_points(robot.fk(q), t_FT)
    P_W = P_B_true @ X_WB[:3, :3].T + X_WB[:3, 3] + rng.normal(scale=SIGMA, size=P_B_true.shape)
    qn = q + rng.normal(scale=JOINT_SIGMA, size=q.shape)
    P_B = cal.tcp_points(cal.flange_poses_from_joints(robot, qn), t_FT)
    f = cal.base_from_points(P_W, P_B)
    err = np.concatenate([f.X[:3, 3] - X_WB[:3, 3], spatial.rotvec_from_matrix(f.X[:3, :3] @ X_WB[:3, :3].T)])
    std = np.sqrt(np.diag(f.cov))
    assert np.all(np.abs(err) < 3 * std), err / std
    # RMS: tracker noise plus the robot's TCP scatter, less the 6 fitted degrees of freedom
    n = len(q)
    expected = math.sqrt((3 * SIGMA**2 + np.mean(_tcp_point_noise(robot, q, t_FT))) * (3 * n - 6) / (3 * n))
    assert 0.75 < f.rms / expected < 1.25, (f.rms, expected)
    # zero noise: exact
    f0 = cal.base_from_points(P_B_true @ X_WB[:3, :3].T + X_WB[:3, 3], P_B_true)
    assert np.abs(f0.X - X_WB).max() < 1e-9 and f0.rms < 1e-9


# --------------------------------------------------------------------------------------------
# CSV input


def test_read_points_csv_mm_with_labels_comments_and_units(tmp_path: Path) -> None:
    path = tmp_path / "pts.csv"
    path.write_text("# measured 2026-12-12\nName, X [mm], Y [mm], Z [mm]\nP1, 100, 200, 300\nP2, -1.5, 0, 2e3\n")
    m = cal.read_points_csv(path)
    assert m.kind == "points" and m.labels == ["P1", "P2"]
    np.testing.assert_allclose(m.P, [[0.1, 0.2, 0.3], [-0.0015, 0.0, 2.0]])
    semi = tmp_path / "semi.csv"
    semi.write_text("px;py;pz\n1;2;3\n")
    np.testing.assert_allclose(cal.read_measurements(semi, columns=("px", "py", "pz")).P, [[0.001, 0.002, 0.003]])


def test_pair_points_by_name_and_errors() -> None:
    A = np.arange(12.0).reshape(4, 3)
    a, b, lab = cal.pair_points(A, A[[2, 0]], labels_nom=["a", "b", "c", "d"], labels_meas=["c", "a"])
    np.testing.assert_array_equal(a, A[[2, 0]])
    assert lab == ["c", "a"]
    with pytest.raises(InputError, match="point 'z' has no nominal point"):
        cal.pair_points(A, A[:1], labels_nom=list("abcd"), labels_meas=["z"])
    with pytest.raises(InputError, match=r"nominal points \(4\) and the measured points \(3\)"):
        cal.pair_points(A, A[:3])
    with pytest.raises(InputError, match="twice"):
        cal.pair_points(A, A[:2], labels_nom=list("abca"), labels_meas=["a", "b"])


@pytest.mark.parametrize(
    ("angle_set", "cols"),
    [
        ("kuka", "a,b,c"),
        ("fanuc", "w,p,r"),
        ("staubli", "rx,ry,rz"),
        ("kawasaki", "o,a,t"),
        ("rpy_deg", "roll,pitch,yaw"),
    ],
)
def test_read_flange_poses_with_vendor_angles(tmp_path: Path, angle_set: str, cols: str) -> None:
    rng = np.random.default_rng(22)
    X = spatial.pose(spatial.matrix_from_rotvec(rng.normal(size=(5, 3))), rng.uniform(-1, 1, (5, 3)))
    V = spatial.vendor_from_pose(X, angle_set)
    path = tmp_path / "poses.csv"
    path.write_text("x,y,z," + cols + "\n" + "\n".join(",".join(repr(float(v)) for v in row) for row in V) + "\n")
    needs_name = angle_set in ("kuka", "staubli")
    if needs_name:
        with pytest.raises(InputError, match="name the one meant"):
            cal.read_measurements(path)
    m = cal.read_measurements(path, angle_set=angle_set if needs_name else None)
    assert m.kind == "poses" and m.angle_set == angle_set
    # a pendant's poses are of its own flange; X_BF is tool0 (KUKA's $FLANGE has x out: X_BN = X_BF @ X_FN)
    X_FN = spatial.pose(spatial.rot_y(-math.pi / 2)) if angle_set == "kuka" else np.eye(4)
    np.testing.assert_allclose(m.X_FN, X_FN, atol=1e-15)
    np.testing.assert_allclose(m.X_BF @ X_FN, X, atol=1e-12)


def test_read_flange_poses_quaternions_and_roles(tmp_path: Path) -> None:
    rng = np.random.default_rng(23)
    X = spatial.pose(spatial.matrix_from_rotvec(rng.normal(size=(4, 3))), rng.uniform(-1, 1, (4, 3)))
    q = spatial.quat_from_matrix(X)
    rows = [
        ",".join([*(repr(float(v)) for v in X[i, :3, 3] * 1000), *(repr(float(v)) for v in q[i]), r])
        for i, r in enumerate(["", "pivot", "z", "x"])
    ]
    path = tmp_path / "abb.csv"
    path.write_text("x,y,z,q1,q2,q3,q4,role\n" + "\n".join(rows) + "\n")
    m = cal.read_measurements(path)
    np.testing.assert_allclose(m.X_BF, X, atol=1e-12)
    assert m.roles == ["pivot", "pivot", "z", "x"]


def test_read_csv_errors_name_file_line_and_column(tmp_path: Path) -> None:
    p = tmp_path / "bad.csv"
    p.write_text("x,y,z\n1,2,3\n4,oops,6\n")
    with pytest.raises(InputError, match=r"bad\.csv line 3, column 'y': 'oops' is not a number"):
        cal.read_measurements(p)
    p.write_text("x,y,z\n1,2,3\n4,5\n")
    with pytest.raises(InputError, match=r"line 3 has 2 values but the header has 3"):
        cal.read_measurements(p)
    p.write_text("x,y,z\n1,nan,3\n")
    with pytest.raises(InputError, match="not a finite number"):
        cal.read_measurements(p)
    p.write_text("u,v\n1,2\n")
    with pytest.raises(InputError, match="needs columns x, y, z"):
        cal.read_measurements(p)
    p.write_text("x,y,z,qw,qx,qy,qz\n0,0,0,1,1,0,0\n")
    with pytest.raises(InputError, match="norm 1.414214, not 1"):
        cal.read_measurements(p)
    p.write_text("x,y,z,role\n0,0,0,tip\n")
    with pytest.raises(InputError, match="role 'tip'"):
        cal.read_measurements(p)
    with pytest.raises(InputError, match="cannot read"):
        cal.read_measurements(tmp_path / "missing.csv")
    p.write_text("j1,j2,j4\n0,0,0\n")
    with pytest.raises(InputError, match="numbered 1..n"):
        cal.read_measurements(p)


def test_points_from_measurements_needs_tcp_for_poses(tmp_path: Path) -> None:
    p = tmp_path / "poses.csv"
    p.write_text("x,y,z,qw,qx,qy,qz\n100,0,0,1,0,0,0\n")
    m = cal.read_measurements(p)
    with pytest.raises(InputError, match="give the TCP"):
        cal.points_from_measurements(m)
    np.testing.assert_allclose(cal.points_from_measurements(m, t_FT=[0, 0, 0.2]), [[0.1, 0.0, 0.2]])
    j = tmp_path / "j.csv"
    j.write_text("j1,j2,j3,j4,j5,j6\n0,0,0,0,0,0\n")
    with pytest.raises(InputError, match="name the robot"):
        cal.points_from_measurements(cal.read_measurements(j), t_FT=[0, 0, 0])


# --------------------------------------------------------------------------------------------
# YAML write-back

CELL = """\
# RobSim cell: welding station 3
robot:
  id: abb_irb2400_10     # library id
  base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # x y z (mm), rpy (deg)

tool:
  name: torch
  tcp:                   # flange -> torch tip
    xyz: [0.0, 0.0, 350.0]
    rpy: [0.0, 0.0, 0.0]
work_object:
  # measured by hand in 2025
  frame:
    - 800.0
    - 0.0
    - 300.0
  note: |
    keep the fixture clamped
fixtures: []
"""


def _changed_lines(old: str, new: str) -> tuple[list[str], list[str]]:
    import difflib

    sm = difflib.SequenceMatcher(a=old.splitlines(True), b=new.splitlines(True))
    gone, added = [], []
    for tag, i1, i2, j1, j2 in sm.get_opcodes():
        if tag != "equal":
            gone += old.splitlines(True)[i1:i2]
            added += new.splitlines(True)[j1:j2]
    return gone, added


def test_yaml_update_flow_value_keeps_everything_else() -> None:
    rec = cal.calibration_record(what="robot base", source="tracker.csv", rms=4.2e-5)
    new = cal.update_yaml_value(CELL, "robot.base", [1.5, -2.25, 0.0, 0.0, 0.0, 90.0], record=rec)
    gone, added = _changed_lines(CELL, new)
    assert gone == ["  base: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # x y z (mm), rpy (deg)\n"]
    assert added == [
        f"  # {rec}\n",
        "  base: [1.5, -2.25, 0.0, 0.0, 0.0, 90.0]   # x y z (mm), rpy (deg)\n",
    ]
    assert "from tracker.csv, RMS 0.0420 mm" in rec
    data = yaml.safe_load(new)
    assert data["robot"]["base"] == [1.5, -2.25, 0.0, 0.0, 0.0, 90.0]


def test_yaml_update_nested_and_block_values() -> None:
    new = cal.update_yaml_value(CELL, "tool.tcp.xyz", [1.0, 2.0, 351.5])
    gone, added = _changed_lines(CELL, new)
    assert gone == ["    xyz: [0.0, 0.0, 350.0]\n"] and added == ["    xyz: [1.0, 2.0, 351.5]\n"]
    new = cal.update_yaml_value(CELL, "work_object.frame", [801.0, -0.5, 299.0], record="r")
    gone, added = _changed_lines(CELL, new)
    assert gone == ["    - 800.0\n", "    - 0.0\n", "    - 300.0\n"]
    assert added == ["  # r\n", "    - 801.0\n", "    - -0.5\n", "    - 299.0\n"]
    assert "  # measured by hand in 2025\n" in new
    new = cal.update_yaml_value(CELL, "tool.tcp", {"xyz": [1.0, 2.0, 3.0], "rpy": [0.0, 0.0, 45.0]})
    assert "  tcp:                   # flange -> torch tip\n    xyz: [1.0, 2.0, 3.0]\n    rpy: [0.0, 0.0, 45.0]\n" in new
    new = cal.update_yaml_value(CELL, "work_object.frame.1", 7.5)
    assert yaml.safe_load(new)["work_object"]["frame"] == [800.0, 7.5, 300.0]
    new = cal.update_yaml_value(CELL, "work_object.note", "re-clamped")
    assert yaml.safe_load(new)["work_object"]["note"] == "re-clamped"
    assert new.endswith("fixtures: []\n")


def test_yaml_update_appends_new_key_and_keeps_history() -> None:
    new = cal.update_yaml_value(CELL, "tool.X_FT", [0.0, 0.0, 350.0, 0.0, 0.0, 0.0], record="first")
    new = cal.update_yaml_value(new, "tool.X_FT", [0.1, 0.0, 350.0, 0.0, 0.0, 0.0], record="second")
    lines = new.splitlines()
    i = lines.index("  X_FT: [0.1, 0.0, 350.0, 0.0, 0.0, 0.0]")
    assert lines[i - 2 : i] == ["  # first", "  # second"]
    assert yaml.safe_load(new)["tool"]["tcp"] == {"xyz": [0.0, 0.0, 350.0], "rpy": [0.0, 0.0, 0.0]}


def test_yaml_update_errors() -> None:
    with pytest.raises(InputError, match="has no key 'robot.flange'"):
        cal.update_yaml_value(CELL, "robot.flange.x", 1)
    with pytest.raises(InputError, match="robot.id is a single value"):
        cal.update_yaml_value(CELL, "robot.id.x", 1)
    with pytest.raises(InputError, match="list of 3; '7' is not an index"):
        cal.update_yaml_value(CELL, "work_object.frame.7", 1)
    with pytest.raises(InputError, match="not valid YAML"):
        cal.update_yaml_value("a: [1, 2\n", "a", 1)
    with pytest.raises(InputError, match="one line"):
        cal.update_yaml_value(CELL, "robot.base", [0], record="a\nb")


@settings(max_examples=60, deadline=None)
@given(
    value=st.lists(st.floats(allow_nan=False, width=64), min_size=0, max_size=7)
    | st.dictionaries(st.sampled_from(["x", "y", "z", "rx", "frame"]), st.floats(allow_nan=False) | st.integers()),
    key=st.sampled_from(["robot.base", "tool.tcp", "tool.tcp.rpy", "work_object.frame", "work_object.note", "fixtures"]),
)
def test_yaml_update_reads_back_and_keeps_other_lines(value, key: str) -> None:
    new = cal.update_yaml_value(CELL, key, value, record="calibrated")
    data, old = yaml.safe_load(new), yaml.safe_load(CELL)
    parts = key.split(".")
    cur = data
    for p in parts:
        cur = cur[p]
    assert cur == value
    # every top-level section not on the path is unchanged, as are all comment lines
    for top in old:
        if top != parts[0]:
            assert data[top] == old[top]
    comments = [ln for ln in CELL.splitlines() if ln.lstrip().startswith("#")]
    new_comments = [ln for ln in new.splitlines() if ln.lstrip().startswith("#")]
    assert [c for c in new_comments if c.strip() != "# calibrated"] == comments


def test_yaml_update_keeps_crlf_and_writes_file_atomically(tmp_path: Path) -> None:
    path = tmp_path / "cell.yaml"
    path.write_bytes(CELL.replace("\n", "\r\n").encode())
    os.chmod(path, 0o640)
    cal.write_yaml_value(path, "robot.base", [1.0, 2.0, 3.0, 0.0, 0.0, 0.0], record="rec")
    raw = path.read_bytes()
    assert b"\r\n" in raw and b"\n" not in raw.replace(b"\r\n", b"")
    assert b"  # rec\r\n  base: [1.0, 2.0, 3.0, 0.0, 0.0, 0.0]   # x y z (mm), rpy (deg)\r\n" in raw
    assert (path.stat().st_mode & 0o777) == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cell.yaml"]
    with pytest.raises(InputError, match="cannot read"):
        cal.write_yaml_value(tmp_path / "none.yaml", "a", 1)


# --------------------------------------------------------------------------------------------
# residual picture


def test_residual_data_frame_and_tcp() -> None:
    rng = np.random.default_rng(24)
    X_true = _random_frame(rng)
    P = rng.uniform(-0.5, 0.5, (12, 3))
    Q = P @ X_true[:3, :3].T + X_true[:3, 3] + rng.normal(scale=SIGMA, size=P.shape)
    Q[3] += 0.004
    f = cal.fit_frame(P, Q, labels=[f"p{i}" for i in range(12)])
    d = cal.residual_data(f)
    np.testing.assert_allclose(d.residual, f.residuals * 1e3, atol=1e-12)
    np.testing.assert_allclose(d.measured - d.nominal, d.residual, atol=1e-9)
    np.testing.assert_allclose(d.distance, f.distances * 1e3, atol=1e-12)
    assert d.labels[3] == "p3" and d.outlier[3] and d.outlier.sum() == 1
    assert d.rms == pytest.approx(f.rms * 1e3)

    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, 6)
    X_BF[:, :3, 3] += rng.normal(scale=SIGMA, size=(6, 3))
    r = cal.calibrate_tcp(X_BF)
    dt = cal.residual_data(r)
    np.testing.assert_allclose(dt.nominal, np.broadcast_to(r.c_B * 1e3, (6, 3)))
    np.testing.assert_allclose(dt.residual, r.residuals * 1e3, atol=1e-12)
    assert dt.labels[0] == "pose 1"


def test_write_residual_html_is_atomic_and_deterministic(tmp_path: Path) -> None:
    rng = np.random.default_rng(25)
    P = rng.uniform(-0.5, 0.5, (10, 3))
    Q = P + rng.normal(scale=SIGMA, size=P.shape)
    Q[2] += 0.01
    f = cal.fit_frame(P, Q)
    out = cal.write_residual_html(tmp_path / "fit.html", f, include_plotlyjs="cdn")
    a = out.read_bytes()
    cal.write_residual_html(tmp_path / "fit.html", f, include_plotlyjs="cdn")
    assert out.read_bytes() == a
    text = a.decode()
    assert 'id="robsim-calibration"' in text and "outlier" in text and "RMS" in text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fit.html"]


def test_pose_value_like_keeps_the_shape_of_the_old_value() -> None:
    X = spatial.pose(spatial.matrix_from_rpy(np.radians([10.0, -20.0, 30.0])), [0.1, -0.2, 0.35])
    assert cal.pose_value_like([0, 0, 0], X, position_only=True) == [100.0, -200.0, 350.0]
    with pytest.raises(InputError, match="holds a position only"):
        cal.pose_value_like([0, 0, 0], X)
    six = cal.pose_value_like([0, 0, 0, 1, 2, 3], X)
    np.testing.assert_allclose(six, [100.0, -200.0, 350.0, 10.0, -20.0, 30.0], atol=1e-9)
    assert cal.pose_value_like([0, 0, 0, 1, 2, 3], X, position_only=True) == [100.0, -200.0, 350.0, 1, 2, 3]
    seven = cal.pose_value_like([0, 0, 0, 1, 0, 0, 0], X)
    np.testing.assert_allclose(seven[3:], spatial.quat_from_matrix(X), atol=1e-9)
    kuka = cal.pose_value_like(None, X, angle_set="kuka")
    np.testing.assert_allclose(spatial.pose_from_vendor(kuka, "kuka"), X, atol=1e-8)
    m = cal.pose_value_like({"xyz": [0, 0, 0], "rpy": [0, 0, 0], "name": "gun"}, X, position_only=True)
    assert m == {"xyz": [100.0, -200.0, 350.0], "rpy": [0, 0, 0], "name": "gun"}
    m = cal.pose_value_like({"xyz": [0, 0, 0]}, X)  # the rotation is written although the old value had none
    np.testing.assert_allclose(m["rpy"], [10.0, -20.0, 30.0], atol=1e-9)
    m = cal.pose_value_like({"x": 0, "y": 0, "z": 0, "quat": [1, 0, 0, 0]}, X)
    assert (m["x"], m["y"], m["z"]) == (100.0, -200.0, 350.0)
    M = cal.pose_value_like(np.eye(4).tolist(), X)
    np.testing.assert_allclose(np.asarray(M)[:3, 3], [100.0, -200.0, 350.0])
    np.testing.assert_allclose(np.asarray(M)[:3, :3], X[:3, :3], atol=1e-9)
    with pytest.raises(InputError, match="cannot tell how to write a pose"):
        cal.pose_value_like("gun", X)
    assert cal.yaml_value(CELL, "tool.tcp.xyz") == [0.0, 0.0, 350.0]
    assert cal.yaml_value(CELL, "tool.nothing") is None
    with pytest.raises(InputError, match="no key 'tool.a'"):
        cal.yaml_value(CELL, "tool.a.b")


# --------------------------------------------------------------------------------------------
# command line


CELL_FILE = """\
# RobSim cell: welding station 3
version: 1
robot:
  id: abb_irb2400_10     # library id
  base: {xyz: [0, 0, 0]}   # on the floor
tool:
  name: torch
  tcp:                   # flange -> torch tip
    xyz: [0.0, 0.0, 350.0]
    rpy: [0.0, 0.0, 0.0]
work_object:
  # measured by hand in 2025
  user_frame: {xyz: [800.0, 0.0, 300.0]}
"""


def _write_pose_csv(path: Path, X: np.ndarray, roles: list[str]) -> None:
    q = spatial.quat_from_matrix(X)
    rows = [
        ",".join([*(f"{float(v):.6f}" for v in X[i, :3, 3] * 1000), *(f"{float(v):.9f}" for v in q[i]), roles[i]])
        for i in range(len(X))
    ]
    path.write_text("x,y,z,qw,qx,qy,qz,role\n" + "\n".join(rows) + "\n")


def test_cli_calibrate_tcp_writes_cell(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from robsim.cli import main

    rng = np.random.default_rng(30)
    t_FT, c_B = _truth(rng)
    X_BF = _pivot_poses(rng, t_FT, c_B, 8)
    R_FT = spatial.rot_y(0.4)
    R_BT = X_BF[-1, :3, :3] @ R_FT
    Xz = _tool_moves(X_BF[-1], R_BT[:, 2], [0.05])
    Xx = _tool_moves(X_BF[-1], R_BT[:, 0], [0.05])
    csv_path = tmp_path / "tcp.csv"
    _write_pose_csv(csv_path, np.concatenate([X_BF, Xz, Xx]), ["pivot"] * 8 + ["z", "x"])
    cell = tmp_path / "cell.yaml"
    cell.write_text(CELL_FILE)
    html = tmp_path / "tcp.html"
    rc = main(["calibrate", "tcp", str(csv_path), "--write", str(cell), "--key", "tool.tcp", "--html", str(html)])
    out = capsys.readouterr().out
    assert rc == 0, out
    assert "TCP (TCP&Z,X, 8 poses)" in out and "RMS" in out
    tcp = yaml.safe_load(cell.read_text())["tool"]["tcp"]
    # 1e-6 mm in the CSV: the recovered TCP is good to a few micrometres
    np.testing.assert_allclose(tcp["xyz"], t_FT * 1000, atol=5e-3)
    np.testing.assert_allclose(tcp["rpy"], [0.0, math.degrees(0.4), 0.0], atol=1e-3)
    assert "# calibrated tool.tcp (TCP, TCP&Z,X)" in cell.read_text() and "from " + str(csv_path) in cell.read_text()
    assert html.stat().st_size > 1000
    rc = main(["calibrate", "tcp", str(csv_path), "--json"])
    got = json.loads(capsys.readouterr().out)
    assert rc == 0 and got["method"] == "TCP&Z,X"
    np.testing.assert_allclose(got["t_FT_mm"], t_FT * 1000, atol=5e-3)


def test_cli_calibrate_errors_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from robsim.cli import main

    rng = np.random.default_rng(31)
    t_FT, c_B = _truth(rng)
    X = _pivot_poses(rng, t_FT, c_B, 1)
    same = tmp_path / "same.csv"
    _write_pose_csv(same, np.repeat(X, 5, axis=0), ["pivot"] * 5)
    assert main(["calibrate", "tcp", str(same)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {same}: the 5 poses are too similar") and "Traceback" not in err
    assert main(["calibrate", "tcp", str(tmp_path / "nope.csv")]) == 2
    assert "cannot read" in capsys.readouterr().err
    j = tmp_path / "j.csv"
    j.write_text("j1,j2,j3,j4,j5,j6\n" + "0,0,0,0,0,0\n" * 5)
    assert main(["calibrate", "tcp", str(j)]) == 2
    assert "name the robot with --robot" in capsys.readouterr().err
    pts = tmp_path / "p.csv"
    pts.write_text("x,y,z\n0,0,0\n100,0,0\n")
    assert main(["calibrate", "frame", str(pts), str(pts)]) == 2
    assert "at least 3 points, got 2" in capsys.readouterr().err
    assert main(["calibrate", "frame", str(pts), str(pts), "--write", str(tmp_path / "c.yaml")]) == 2
    capsys.readouterr()


def test_cli_calibrate_frame_base_and_three_point(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from robsim.cli import main

    rng = np.random.default_rng(32)
    X_true = _random_frame(rng)
    P = rng.uniform(-0.3, 0.3, (10, 3))
    Q = P @ X_true[:3, :3].T + X_true[:3, 3]
    Q[7] += 0.005
    nom, meas = tmp_path / "nom.csv", tmp_path / "meas.csv"
    nom.write_text("name,x,y,z\n" + "".join(f"p{i},{a:.6f},{b:.6f},{c:.6f}\n" for i, (a, b, c) in enumerate(P * 1e3)))
    order = rng.permutation(10)
    meas.write_text(
        "name,x,y,z\n" + "".join(f"p{i},{a:.6f},{b:.6f},{c:.6f}\n" for i, (a, b, c) in zip(order, Q[order] * 1e3, strict=True))
    )
    cell = tmp_path / "cell.yaml"
    cell.write_text(CELL_FILE)
    rc = main(
        [
            "calibrate",
            "frame",
            str(nom),
            str(meas),
            "--reject-outliers",
            "--write",
            str(cell),
            "--key",
            "work_object.user_frame",
            "--measured-in",
            "world",
            "--euler",
            "kuka",
        ]
    )
    out = capsys.readouterr().out
    assert rc == 0, out
    assert "(9 of 10 points used)" in out and "outlier" in out
    frame = yaml.safe_load(cell.read_text())["work_object"]["user_frame"]
    np.testing.assert_allclose(Frame(**frame).matrix(), X_true, atol=1e-8)
    # the base: the same points, the robot's side as flange poses through a TCP
    t_FT = np.array([0.0, 0.0, 0.2])
    R = _random_rotations(rng, 10)
    X_BF = spatial.pose(R, P - np.einsum("nij,j->ni", R, t_FT))
    robot_csv = tmp_path / "robot.csv"
    _write_pose_csv(robot_csv, X_BF, ["pivot"] * 10)
    world = tmp_path / "world.csv"
    world.write_text("x,y,z\n" + "".join(f"{a:.6f},{b:.6f},{c:.6f}\n" for a, b, c in Q * 1e3))
    rc = main(["calibrate", "base", str(world), str(robot_csv), "--tcp", "0,0,200", "--json", "--reject-outliers"])
    got = json.loads(capsys.readouterr().out)
    assert rc == 0 and got["outliers"] == [7]
    np.testing.assert_allclose(got["X"], X_true, atol=1e-6)
    assert main(["calibrate", "base", str(world), str(robot_csv)]) == 2
    assert "give the TCP (--tcp)" in capsys.readouterr().err
    three = tmp_path / "three.csv"
    o, ex, ey = X_true[:3, 3], X_true[:3, 0], X_true[:3, 1]
    pts3 = np.stack([o, o + 0.3 * ex, o + 0.2 * ey]) * 1e3
    three.write_text("x,y,z\n" + "".join(f"{a:.6f},{b:.6f},{c:.6f}\n" for a, b, c in pts3))
    rc = main(["calibrate", "three-point", str(three), "--json"])
    got = json.loads(capsys.readouterr().out)
    assert rc == 0
    np.testing.assert_allclose(got["X"], X_true, atol=1e-6)
