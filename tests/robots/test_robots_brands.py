"""Maker conventions as data (robots/brands.yaml) and the kinematic model base X_CD."""

from __future__ import annotations

import numpy as np

import robsim.robots as rr
from robsim import spatial as sp
from robsim.robots import brands


def test_every_flag_brand_has_its_conventions() -> None:
    assert set(brands.names()) == set(rr.BRANDS)
    assert brands.info("nobody").name == "generic"
    assert brands.info("fanuc").base_at == "J2 height" and brands.info("abb").base_at == "mounting face"
    assert rr.CONTROLLER_BASE["kawasaki"][:2] == ("J2 height", "unverified")


def test_fanuc_coupling_and_the_kuka_native_flange_come_from_the_data() -> None:
    fanuc = rr.load("fanuc_m20id25")
    M = np.eye(6)
    M[2, 1] = 1.0  # J3_kin = J3 + J2
    assert np.array_equal(fanuc.joint_coupling, M) and np.array_equal(fanuc.X_FN, np.eye(4))
    kuka = rr.load("kuka_kr16_2")
    assert np.allclose(kuka.X_FN, sp.pose(sp.rot_y(-np.pi / 2))) and kuka.joint_coupling is None
    # the native flange's x is tool0's z (out of the flange)
    assert np.allclose(kuka.X_FN[:3, 0], [0, 0, 1])


def test_the_model_base_is_X_CD_and_X_BK_stays_readable() -> None:
    r = rr.load("fanuc_m20id25")
    c1 = r.parameters["c1"]
    assert np.allclose(r.X_CD, sp.transl([0, 0, -c1])) and np.allclose(r.X_BC @ r.X_CD, np.eye(4))
    assert r.X_BK is r.X_CD
    # fk is in C: the flange at q = 0 is c1 lower than in the model base D
    assert np.isclose(r.fk(np.zeros(6))[2, 3], r.kin.fk(np.zeros(6))[2, 3] - c1)
