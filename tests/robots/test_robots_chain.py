"""Generic serial chains: DH against the Puma 560 vectors, Jacobian against finite differences,
numeric IK (6 and 7 DoF, prismatic joints) and input validation."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robsim.errors import InputError
from robsim.robots.chain import Chain, ChainKinematics, Joint, chain_from_dh
from robsim.robots.chain.lm import _error
from robsim.spatial import angle_distance, matrix_from_rotvec, pose, position_distance, rot_x, rot_z

PI = np.pi

# Puma 560, standard DH, no pedestal: petercorke/robotics-toolbox-matlab mdl_puma560 as quoted in
# ../shared/reference/kinematics.md section 2.5 (unit_test/SerialLinkTest.m).
PUMA_D = [0.0, 0.0, 0.15005, 0.4318, 0.0, 0.0]
PUMA_A = [0.0, 0.4318, 0.0203, 0.0, 0.0, 0.0]
PUMA_ALPHA = [PI / 2, 0.0, -PI / 2, PI / 2, -PI / 2, 0.0]
# limits: petercorke/robotics-toolbox-python models/DH/Puma560.py (robots.yaml puma560_matlab)
PUMA_LIMITS = np.deg2rad([[-160, 160], [-110, 110], [-135, 135], [-266, 266], [-100, 100], [-266, 266]])

# a 7-DoF arm with a spherical shoulder and wrist (the LBR iiwa 14 layout, standard DH)
ARM7_D = [0.36, 0.0, 0.42, 0.0, 0.4, 0.0, 0.126]
ARM7_ALPHA = [-PI / 2, PI / 2, PI / 2, -PI / 2, -PI / 2, PI / 2, 0.0]
ARM7_LIMITS = np.deg2rad([[-170, 170], [-120, 120], [-170, 170], [-120, 120], [-170, 170], [-120, 120], [-175, 175]])


def _log_rotation(R: np.ndarray) -> np.ndarray:
    """Rotation vectors ``(N, 3)`` of ``R (N, 3, 3)`` as the compiled IK's error term computes them
    (``log(R_t R^T)`` with the target ``R_t = R`` and the flange at identity)."""
    out = np.empty((R.shape[0], 3))
    e, D = np.empty(6), np.empty((3, 3))
    for k in range(R.shape[0]):
        _error(np.ascontiguousarray(R[k]), np.zeros(3), np.eye(3), np.zeros(3), 1.0, e, D)
        out[k] = e[3:]
    return out


@pytest.fixture(scope="module")
def puma() -> Chain:
    return chain_from_dh(PUMA_D, PUMA_A, PUMA_ALPHA, np.zeros(6), limits=PUMA_LIMITS)


@pytest.fixture(scope="module")
def arm7() -> Chain:
    return chain_from_dh(ARM7_D, np.zeros(7), ARM7_ALPHA, limits=ARM7_LIMITS)


def _scara() -> Chain:
    """RRPR SCARA (prismatic joint 3 along -z), with a tool offset and a base transform."""
    X_BF0 = pose(rot_z(0.3), [0.1, -0.2, 0.5])
    X_LF = pose(rot_x(0.2), [0.0, 0.01, 0.05])
    return chain_from_dh(
        [0.4, 0.0, 0.1, 0.05],
        [0.35, 0.3, 0.0, 0.0],
        [0.0, PI, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
        sigma=[0, 0, 1, 0],
        X_BF0=X_BF0,
        X_LF=X_LF,
        limits=[[-2.5, 2.5], [-2.5, 2.5], [0.0, 0.3], [-PI, PI]],
    )


def _fd_jacobian(chain: Chain, q: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """Central differences of FK: rows (dp/dq, omega) in the base frame."""
    J = np.empty((6, chain.dof))
    for i in range(chain.dof):
        dq = np.zeros(chain.dof)
        dq[i] = h
        Xp, Xm = chain.fk(q + dq), chain.fk(q - dq)
        J[:3, i] = (Xp[:3, 3] - Xm[:3, 3]) / (2 * h)
        dR = Xp[:3, :3] @ Xm[:3, :3].T
        J[3:, i] = _log_rotation(dR[None])[0] / (2 * h)
    return J


def _dh_product(d, a, alpha, q, offset=None) -> np.ndarray:
    """Reference standard-DH product Rz(theta) Tz(d) Tx(a) Rx(alpha), built from 4x4 factors."""
    X = np.eye(4)
    offset = np.zeros(len(d)) if offset is None else offset
    for di, ai, al, qi, oi in zip(d, a, alpha, q, offset, strict=True):
        X = X @ pose(rot_z(qi + oi)) @ pose(None, [0, 0, di]) @ pose(None, [ai, 0, 0]) @ pose(rot_x(al))
    return X


def _in_limits(q: np.ndarray, limits: np.ndarray, tol: float = 1e-12) -> np.ndarray:
    return np.all((q >= limits[:, 0] - tol) & (q <= limits[:, 1] + tol), axis=-1)


def _check_solutions(chain: Chain, sols: np.ndarray, X: np.ndarray, limits: np.ndarray) -> np.ndarray:
    """Every finite row FK-matches its target to 1e-9 m / 1e-9 rad and lies in the limits;
    returns the number of solutions per target."""
    ok = np.all(np.isfinite(sols), axis=-1)
    assert np.array_equal(ok, np.any(np.isfinite(sols), axis=-1)), "rows are either all NaN or all finite"
    X_sol = chain.fk(np.where(ok[..., None], sols, 0.0))
    X_t = np.broadcast_to(X[..., None, :, :], X_sol.shape)
    assert position_distance(X_sol, X_t)[ok].max(initial=0.0) < 1e-9
    assert angle_distance(X_sol, X_t)[ok].max(initial=0.0) < 1e-9
    assert np.all(_in_limits(sols[ok], limits))
    # distinct within a target
    for row, valid in zip(sols.reshape(-1, *sols.shape[-2:]), ok.reshape(-1, ok.shape[-1]), strict=True):
        good = row[valid]
        if len(good) > 1:
            diff = np.abs(good[:, None] - good[None]).max(-1) + np.eye(len(good))
            assert diff.min() > 1e-6
    return ok.sum(-1)


# --------------------------------------------------------------------------------------------
# DH and the Puma 560 reference vectors


def test_puma_fkine_zero(puma: Chain) -> None:
    # kinematics.md 2.5: fkine(zeros) = [[1,0,0,0.4521],[0,1,0,-0.15005],[0,0,1,0.4318]]
    expected = np.array([[1, 0, 0, 0.4521], [0, 1, 0, -0.15005], [0, 0, 1, 0.4318], [0, 0, 0, 1]])
    np.testing.assert_allclose(puma.fk(np.zeros(6)), expected, atol=1e-12)


def test_puma_jacob0_qz_qn(puma: Chain) -> None:
    # SerialLinkTest.m: "qz" = [0 1 0 0 2 0], "qn" = [0 pi/4 -pi 1 pi/4 0], values to 4 decimals
    qz = np.array([0, 1, 0, 0, 2, 0.0])
    qn = np.array([0, PI / 4, -PI, 1, PI / 4, 0])
    J_qz = [
        [0.1501, -0.6137, -0.2504, 0, 0, 0],
        [-0.1191, 0, 0, 0, 0, 0],
        [0, -0.1191, -0.3524, 0, 0, 0],
        [0, 0, 0, -0.8415, 0, -0.1411],
        [0, -1, -1, 0, -1, 0],
        [1, 0, 0, 0.5403, 0, -0.9900],
    ]
    J_qn = [
        [0.1501, 0.0144, 0.3197, 0, 0, 0],
        [0.5963, 0, 0, 0, 0, 0],
        [0, 0.5963, 0.2910, 0, 0, 0],
        [0, 0, 0, 0.7071, -0.5950, 0.7702],
        [0, -1, -1, 0, -0.5403, -0.5950],
        [1, 0, 0, -0.7071, -0.5950, -0.2298],
    ]
    np.testing.assert_allclose(puma.jacobian(qz), J_qz, atol=1e-4)
    np.testing.assert_allclose(puma.jacobian(qn), J_qn, atol=1e-4)
    J = puma.jacobian(np.stack([qz, qn]))
    np.testing.assert_allclose(J, [J_qz, J_qn], atol=1e-4)


def test_puma_rtb_python_fkine() -> None:
    # RTB-python DH.Puma560 (d1 = 0.67183 m pedestal), kinematics.md 2.5, RTB 1.5.0 outputs
    d = [0.67183, *PUMA_D[1:]]
    ch = chain_from_dh(d, PUMA_A, PUMA_ALPHA)
    cases = {
        (0, 0, 0, 0, 0, 0): ((0.4521, -0.15005, 1.10363), np.eye(3)),
        (0, PI / 2, -PI / 2, 0, 0, 0): ((0.0203, -0.15005, 1.53543), np.eye(3)),
        (0, PI / 4, PI, 0, PI / 4, 0): ((0.5963, -0.15005, 0.65748), [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]),
    }
    q = np.array(list(cases))
    X = ch.fk(q)
    for X_i, (t, R) in zip(X, cases.values(), strict=True):
        np.testing.assert_allclose(X_i[:3, 3], t, atol=1e-4)
        np.testing.assert_allclose(X_i[:3, :3], R, atol=1e-4)


def test_dh_matches_reference_product_and_link_frames(puma: Chain) -> None:
    rng = np.random.default_rng(1)
    off = rng.uniform(-1, 1, 6)
    ch = chain_from_dh(PUMA_D, PUMA_A, PUMA_ALPHA, off)
    q = rng.uniform(-3, 3, (20, 6))
    X = ch.fk(q)
    L = ch.link_poses(q)
    assert L.shape == (20, 7, 4, 4)
    for k in range(20):
        np.testing.assert_allclose(X[k], _dh_product(PUMA_D, PUMA_A, PUMA_ALPHA, q[k], off), atol=1e-14)
        np.testing.assert_allclose(L[k, 0], np.eye(4), atol=0)
        for i in range(1, 7):  # link poses are the DH frames
            ref = _dh_product(PUMA_D[:i], PUMA_A[:i], PUMA_ALPHA[:i], q[k, :i], off[:i])
            np.testing.assert_allclose(L[k, i], ref, atol=1e-14)
    assert ch.link_names == ["base_link", *(f"link_{i}" for i in range(1, 7))]
    assert ch.joint_names == [f"j{i}" for i in range(1, 7)]


def test_modified_dh_equals_shifted_standard_dh() -> None:
    # standard (d_i, a_i, alpha_i) == modified with (a, alpha) shifted by one, times Tx(a_n) Rx(alpha_n)
    rng = np.random.default_rng(2)
    d, a, al, off = (rng.uniform(-0.5, 0.5, 6) for _ in range(4))
    std = chain_from_dh(d, a, al, off)
    mod = chain_from_dh(
        d,
        np.r_[0.0, a[:-1]],
        np.r_[0.0, al[:-1]],
        off,
        convention="modified",
        X_LF=pose(None, [a[-1], 0, 0]) @ pose(rot_x(al[-1])),
    )
    q = rng.uniform(-PI, PI, (50, 6))
    np.testing.assert_allclose(mod.fk(q), std.fk(q), atol=1e-14)
    np.testing.assert_allclose(mod.jacobian(q), std.jacobian(q), atol=1e-13)
    # modified-DH link frames: frame i = frame i-1 Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)
    L = mod.link_poses(q[0])
    X = np.eye(4)
    for i in range(6):
        X = X @ pose(rot_x(np.r_[0.0, al[:-1]][i]), [np.r_[0.0, a[:-1]][i], 0, 0])
        X = X @ pose(rot_z(q[0, i] + off[i]), [0, 0, d[i]])
        np.testing.assert_allclose(L[i + 1], X, atol=1e-14)


def test_prismatic_dh_chain() -> None:
    ch = _scara()
    q = np.array([0.3, -0.4, 0.12, 0.7])
    X_ref = (
        pose(rot_z(0.3), [0.1, -0.2, 0.5])
        @ _dh_product([0.4, 0.0], [0.35, 0.3], [0.0, PI], q[:2])
        @ pose(None, [0, 0, 0.1 + q[2]])
        @ _dh_product([0.05], [0.0], [0.0], q[3:])
        @ pose(rot_x(0.2), [0.0, 0.01, 0.05])
    )
    np.testing.assert_allclose(ch.fk(q), X_ref, atol=1e-14)
    assert ch.is_revolute.tolist() == [True, True, False, True]
    # the prismatic column: linear velocity along the joint axis, no rotation
    J = ch.jacobian(q)
    np.testing.assert_allclose(J[3:, 2], 0.0, atol=0)
    np.testing.assert_allclose(np.linalg.norm(J[:3, 2]), 1.0, atol=1e-14)


def test_fk_batch_shapes(puma: Chain) -> None:
    rng = np.random.default_rng(3)
    q = rng.uniform(-2, 2, (2, 3, 6))
    X = puma.fk(q)
    J = puma.jacobian(q)
    L = puma.link_poses(q)
    X2, J2 = puma.fk_and_jacobian(q)
    assert X.shape == (2, 3, 4, 4) and J.shape == (2, 3, 6, 6) and L.shape == (2, 3, 7, 4, 4)
    np.testing.assert_array_equal(X, X2)
    np.testing.assert_array_equal(J, J2)
    for idx in np.ndindex(2, 3):
        np.testing.assert_allclose(puma.fk(q[idx]), X[idx], atol=0)
        np.testing.assert_allclose(puma.jacobian(q[idx]), J[idx], atol=0)
    # the flange is the last link frame times the constant tail (identity for this Puma model)
    np.testing.assert_allclose(L[..., -1, :, :], X, atol=1e-15)
    assert puma.fk(np.zeros((0, 6))).shape == (0, 4, 4)


@pytest.mark.parametrize("which", ["puma", "arm7", "scara"])
def test_jacobian_equals_finite_differences(which: str, puma: Chain, arm7: Chain) -> None:
    chain = {"puma": puma, "arm7": arm7, "scara": _scara()}[which]
    rng = np.random.default_rng(4)
    lim = chain.limits
    for q in rng.uniform(lim[:, 0], lim[:, 1], (10, chain.dof)):
        np.testing.assert_allclose(chain.jacobian(q), _fd_jacobian(chain, q), atol=1e-6)


# --------------------------------------------------------------------------------------------
# URDF-style joints


def _urdf_style_chain() -> Chain:
    """Joints with arbitrary origins and axes, fixed joints in the middle and at the end."""
    rng = np.random.default_rng(5)

    def rand_pose():
        return pose(matrix_from_rotvec(rng.normal(size=3)), rng.uniform(-0.3, 0.3, 3))

    kinds = ["revolute", "fixed", "revolute", "prismatic", "revolute", "fixed", "revolute", "revolute", "fixed"]
    joints = []
    for i, k in enumerate(kinds):
        joints.append(
            Joint(f"j{i}", k, rand_pose(), rng.normal(size=3), f"l{i}", f"l{i + 1}", limits=(-2.0, 2.0))  # type: ignore[arg-type]
        )
    return Chain(joints, X_LF=rand_pose())


def test_urdf_style_chain_matches_reference_composition() -> None:
    ch = _urdf_style_chain()
    assert ch.dof == 6
    assert ch.joint_names == ["j0", "j2", "j3", "j4", "j6", "j7"]
    assert ch.link_names == ["l0", "l1", "l3", "l4", "l5", "l7", "l8"]
    rng = np.random.default_rng(6)
    for q in rng.uniform(-2, 2, (10, 6)):
        X = np.eye(4)
        frames = [np.eye(4)]
        k = 0
        for j in ch.joints:
            X = X @ j.X_PJ
            if j.kind == "revolute":
                X = X @ pose(matrix_from_rotvec(j.axis * q[k]))
                k += 1
                frames.append(X)
            elif j.kind == "prismatic":
                X = X @ pose(None, j.axis * q[k])
                k += 1
                frames.append(X)
        np.testing.assert_allclose(ch.fk(q), X @ ch.X_LF, atol=1e-14)
        np.testing.assert_allclose(ch.link_poses(q), np.stack(frames), atol=1e-14)
        np.testing.assert_allclose(ch.jacobian(q), _fd_jacobian(ch, q), atol=1e-6)


# --------------------------------------------------------------------------------------------
# numeric IK


def test_puma_ik_random_targets(puma: Chain) -> None:
    kin = ChainKinematics(puma)
    rng = np.random.default_rng(7)
    q = rng.uniform(PUMA_LIMITS[:, 0], PUMA_LIMITS[:, 1], (60, 6))
    X = puma.fk(q)
    sols = kin.solve(X, None, PUMA_LIMITS)
    assert sols.shape == (60, 8, 6)
    count = _check_solutions(puma, sols, X, PUMA_LIMITS)
    # every target is reachable inside the limits; the seeds find at least one solution nearly always
    assert (count >= 1).mean() >= 0.95
    assert count.mean() >= 2.5  # Puma targets in these limits have 2, 4 or 6 solutions (3.4 on average)

    # near = q: row 0 is q itself
    sols_n = kin.solve(X, q, PUMA_LIMITS)
    _check_solutions(puma, sols_n, X, PUMA_LIMITS)
    np.testing.assert_allclose(sols_n[:, 0], q, atol=1e-9)
    # the other rows are sorted by distance to near
    dist = np.linalg.norm(sols_n - q[:, None], axis=-1)
    dist = np.where(np.isnan(dist), 1e9, dist)
    assert np.all(np.diff(dist[:, 1:], axis=-1) >= 0)


def test_ik_near_seed_and_wrapping(puma: Chain) -> None:
    kin = ChainKinematics(puma)
    q = np.array([0.4, -0.5, 0.6, 2.0, 0.7, 2.5])
    X = puma.fk(q)
    # near differs from q by 2 pi in J4 and J6 (both have +-266 deg): the solution follows near
    near = q + np.array([0, 0, 0, -2 * PI, 0, -2 * PI]) + 0.01
    sol = kin.solve(X, near, PUMA_LIMITS)
    np.testing.assert_allclose(sol[0], q + np.array([0, 0, 0, -2 * PI, 0, -2 * PI]), atol=1e-9)
    # default near = 0: J4/J6 are the 2 pi-equivalents nearest zero
    sol0 = kin.solve(X, None, PUMA_LIMITS)
    ok = np.isfinite(sol0[:, 0])
    assert np.all(np.abs(sol0[ok][:, [3, 5]]) <= PI + 1e-12)
    # a broadcast near over a batch of targets, and several batch dimensions
    Xb = np.broadcast_to(X, (2, 3, 4, 4))
    solb = kin.solve(Xb, q, PUMA_LIMITS)
    assert solb.shape == (2, 3, 8, 6)
    np.testing.assert_allclose(solb[..., 0, :], np.broadcast_to(q, (2, 3, 6)), atol=1e-9)


def test_ik_unreachable_is_nan(puma: Chain) -> None:
    kin = ChainKinematics(puma, n_seeds=4, max_iter=30)
    X = pose(None, [3.0, 0.0, 0.0])
    sol = kin.solve(X, None, PUMA_LIMITS)
    assert sol.shape == (8, 6) and np.all(np.isnan(sol))


def test_ik_respects_tight_limits(puma: Chain) -> None:
    # limits that exclude most branches; the solutions must still lie inside them
    lim = PUMA_LIMITS.copy()
    lim[1] = [-0.8, 0.2]
    lim[4] = [0.1, 1.5]
    rng = np.random.default_rng(8)
    q = rng.uniform(lim[:, 0], lim[:, 1], (30, 6))
    X = puma.fk(q)
    sols = ChainKinematics(puma).solve(X, None, lim)
    count = _check_solutions(puma, sols, X, lim)
    assert (count >= 1).mean() >= 0.9


def test_ik_redundant_7dof_near(arm7: Chain) -> None:
    kin = ChainKinematics(arm7)
    rng = np.random.default_rng(9)
    lim = ARM7_LIMITS * 0.9
    q = rng.uniform(lim[:, 0], lim[:, 1], (30, 7))
    X = arm7.fk(q)
    near = q + rng.normal(scale=0.05, size=q.shape)
    sols = kin.solve(X, near, ARM7_LIMITS)
    assert sols.shape == (30, 8, 7)
    _check_solutions(arm7, sols, X, ARM7_LIMITS)
    # the first row is the solution reached from near: close to it (a redundant arm has a
    # continuum of solutions, so it need not be q itself)
    assert np.all(np.isfinite(sols[:, 0, 0]))
    assert np.all(np.linalg.norm(sols[:, 0] - near, axis=-1) < 0.3)
    # with near = q exactly, the solver returns q
    np.testing.assert_allclose(kin.solve(X, q, ARM7_LIMITS)[:, 0], q, atol=1e-9)
    # without near there are solutions too (several distinct points of the self-motion)
    free = kin.solve(X[:5], None, ARM7_LIMITS)
    assert np.all(_check_solutions(arm7, free, X[:5], ARM7_LIMITS) >= 2)


def test_ik_prismatic_chain() -> None:
    ch = _scara()
    lim = ch.limits
    rng = np.random.default_rng(10)
    q = rng.uniform(lim[:, 0], lim[:, 1], (20, 4))
    X = ch.fk(q)
    kin = ChainKinematics(ch)
    sols = kin.solve(X, q)  # limits default to the chain's
    _check_solutions(ch, sols, X, lim)
    np.testing.assert_allclose(sols[:, 0], q, atol=1e-9)
    # a SCARA reaching a pose has elbow-left and elbow-right solutions
    free = kin.solve(X, None)
    assert np.mean(_check_solutions(ch, free, X, lim) >= 2) >= 0.8


def test_ik_solutions_reach_machine_precision(puma: Chain) -> None:
    rng = np.random.default_rng(11)
    q = rng.uniform(PUMA_LIMITS[:, 0], PUMA_LIMITS[:, 1], (20, 6))
    X = puma.fk(q)
    sols = ChainKinematics(puma).solve(X, np.zeros(6), PUMA_LIMITS)
    ok = np.isfinite(sols[..., 0])
    X_sol = puma.fk(np.where(ok[..., None], sols, 0.0))
    assert position_distance(X_sol, X[:, None])[ok].max() < 1e-10
    assert angle_distance(X_sol, X[:, None])[ok].max() < 1e-10


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.floats(0.0, 1.0), min_size=6, max_size=6))
def test_property_puma_fk_ik(puma: Chain, u: list[float]) -> None:
    q = PUMA_LIMITS[:, 0] + (PUMA_LIMITS[:, 1] - PUMA_LIMITS[:, 0]) * np.array(u)
    X = puma.fk(q)
    np.testing.assert_allclose(X, _dh_product(PUMA_D, PUMA_A, PUMA_ALPHA, q), atol=1e-14)
    np.testing.assert_allclose(puma.jacobian(q), _fd_jacobian(puma, q), atol=1e-6)
    sols = ChainKinematics(puma, n_seeds=6).solve(X, q, PUMA_LIMITS)
    _check_solutions(puma, sols[None], X[None], PUMA_LIMITS)
    np.testing.assert_allclose(sols[0], q, atol=1e-9)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(-10.0, 10.0), min_size=3, max_size=3))
def test_property_log_rotation(r: list[float]) -> None:
    v = np.array(r)
    R = matrix_from_rotvec(v)
    e = _log_rotation(R[None])[0]
    # same rotation, angle in [0, pi]
    np.testing.assert_allclose(matrix_from_rotvec(e), R, atol=1e-9)
    assert np.linalg.norm(e) <= PI + 1e-12


def test_log_rotation_near_pi() -> None:
    axis = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    for ang in (PI, PI - 1e-9, PI - 1e-4, 3.0):
        R = matrix_from_rotvec(axis * ang)
        e = _log_rotation(R[None])[0]
        np.testing.assert_allclose(matrix_from_rotvec(e), R, atol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(e), ang, atol=1e-7)


# --------------------------------------------------------------------------------------------
# validation


def test_bad_inputs_raise_input_error(puma: Chain) -> None:
    kin = ChainKinematics(puma)
    with pytest.raises(InputError, match=r"\(\.\.\., 6\)"):
        puma.fk(np.zeros(5))
    with pytest.raises(InputError, match="NaN"):
        puma.jacobian([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(InputError):
        kin.solve(np.eye(3), None, PUMA_LIMITS)
    with pytest.raises(InputError, match="limits"):
        kin.solve(np.eye(4), None, PUMA_LIMITS[:5])
    with pytest.raises(InputError, match="near"):
        kin.solve(np.eye(4), np.zeros(4), PUMA_LIMITS)
    with pytest.raises(InputError, match="equal length"):
        chain_from_dh([0, 0], [0], [0, 0])
    with pytest.raises(InputError, match="sigma"):
        chain_from_dh([0, 0], [0, 0], [0, 0], sigma=[0, 2])
    with pytest.raises(InputError, match="axis"):
        Joint("j", "revolute", np.eye(4), [0, 0, 0], "a", "b")
    with pytest.raises(InputError, match="kind"):
        Joint("j", "screw", np.eye(4), [0, 0, 1], "a", "b")  # type: ignore[arg-type]
    with pytest.raises(InputError, match="X_PJ has a rotation block that is not a proper rotation"):
        Joint("j", "revolute", np.diag([2.0, 1, 1, 1]), [0, 0, 1], "a", "b")
    with pytest.raises(InputError, match="limits"):
        Joint("j", "revolute", np.eye(4), [0, 0, 1], "a", "b", limits=(1.0, -1.0))
    j1 = Joint("j1", "revolute", np.eye(4), [0, 0, 1], "a", "b")
    j2 = Joint("j2", "revolute", np.eye(4), [0, 0, 1], "c", "d")
    with pytest.raises(InputError, match="serial chain"):
        Chain([j1, j2])
    with pytest.raises(InputError, match="at least one revolute"):
        Chain([Joint("f", "fixed", np.eye(4), [1, 0, 0], "a", "b")])


def test_joint_normalises_axis_and_chain_limits() -> None:
    j = Joint("j", "revolute", np.eye(4), [0, 0, 2.0], "a", "b")
    np.testing.assert_array_equal(j.axis, [0, 0, 1])
    p = Joint("p", "prismatic", np.eye(4), [1.0, 0, 0], "b", "c", max_speed=0.5)
    ch = Chain([j, p])
    np.testing.assert_array_equal(ch.limits, [[-2 * PI, 2 * PI], [-np.inf, np.inf]])
    np.testing.assert_array_equal(ch.max_speed, [np.nan, 0.5])
