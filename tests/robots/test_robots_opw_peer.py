"""The peer suite of rs-opw-kinematics (2048 FK/IK cases made with the C++ opw_kinematics)."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import robsim
from _paths import DATA
from robsim import spatial as sp

OPW_CASES = DATA / "opw" / "cases.yaml"  # see SOURCE.txt there

# reference solutions with J5 = +-180 deg that are wrong upstream (tests/data/opw/SOURCE.txt)
BAD_CASES = {84, 215, 505, 875, 1007, 1069, 1080, 1241, 1500, 1600, 1645, 1957, 2028}
ROBOT = {"Irb2400_10": "abb_irb2400_10", "KukaKR6_R700_sixx": "kuka_kr6_r700_sixx"}
NO_LIMITS = np.tile([-np.inf, np.inf], (6, 1))


@pytest.fixture(scope="module")
def cases():
    data = yaml.load(OPW_CASES.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))["cases"]  # libyaml: 5x faster
    assert len(data) == 2048
    return data


def _grouped(cases):
    out = {}
    for c in cases:
        out.setdefault(ROBOT[c["parameters"]], []).append(c)
    return out


def test_fk_matches_every_reference_pose(cases):
    for rid, group in _grouped(cases).items():
        kin = robsim.robots.load(rid).kin
        q = np.radians([c["joints"] for c in group])
        X = kin.fk(q)
        t = np.array([c["pose"]["translation"] for c in group])
        qxyzw = np.array([c["pose"]["quaternion"] for c in group])
        R = sp.matrix_from_quat(qxyzw[:, [3, 0, 1, 2]])
        assert np.abs(X[:, :3, 3] - t).max() < 1e-9
        assert sp.angle_distance(X[:, :3, :3], R).max() < 1e-9


def test_ik_contains_every_valid_reference_solution(cases):
    checked = 0
    for rid, group in _grouped(cases).items():
        kin = robsim.robots.load(rid).kin
        t = np.array([c["pose"]["translation"] for c in group])
        qxyzw = np.array([c["pose"]["quaternion"] for c in group])
        X = sp.pose(sp.matrix_from_quat(qxyzw[:, [3, 0, 1, 2]]), t)
        Q = kin.solve(X, np.zeros(6), NO_LIMITS)
        for c, sols in zip(group, Q, strict=True):
            for ref in c["solutions"]:
                ref = np.radians(ref)
                if c["id"] in BAD_CASES and np.isclose(abs(ref[4]), np.pi):
                    continue
                d = np.abs(np.angle(np.exp(1j * (sols - ref))))  # per-joint distance modulo 2 pi
                if abs(np.sin(ref[4])) < 1e-9:
                    # wrist singular: only J4 +- J6 is defined, RobSim keeps J4 at `near`; the
                    # arm joints and J5 must agree (the FK test below checks the pose)
                    d = d[:, [0, 1, 2, 4]]
                assert np.nanmin(d.max(axis=1)) < 1e-6, (c["id"], np.degrees(ref))
                checked += 1
    assert checked > 14000


def test_every_returned_solution_reaches_the_pose(cases):
    for rid, group in _grouped(cases).items():
        kin = robsim.robots.load(rid).kin
        q = np.radians([c["joints"] for c in group])
        X = kin.fk(q)
        Q = kin.solve(X, np.zeros(6), NO_LIMITS)
        ok = ~np.isnan(Q[..., 0])
        Xs = kin.fk(np.where(ok[..., None], Q, 0.0))
        dp = np.linalg.norm(Xs[..., :3, 3] - X[:, None, :3, 3], axis=-1)[ok]
        da = sp.angle_distance(Xs, np.broadcast_to(X[:, None], Xs.shape))[ok]
        assert dp.max() < 1e-9 and da.max() < 1e-9
