"""Program model: validation at the door and the array builder."""

from __future__ import annotations

import numpy as np
import pytest

from robsim import spatial as sp
from robsim.errors import InputError
from robsim.program import (
    FINE,
    Call,
    MoveC,
    MoveJ,
    MoveL,
    Program,
    Routine,
    SetDO,
    Speed,
    Target,
    Tool,
    WaitTime,
    WorkObject,
    Zone,
    move_table,
    program_from_plan,
)


def _poses(n: int) -> np.ndarray:
    X = np.broadcast_to(sp.pose(sp.rot_x(np.pi)), (n, 4, 4)).copy()
    X[:, 0, 3] = np.linspace(0.1, 0.3, n)
    return X


def test_builder_makes_moves_circles_and_events() -> None:
    X = _poses(6)
    q = np.tile(np.radians([0, -10, 20, 0, 30, 0]), (6, 1))
    p = program_from_plan("demo", X, q, tool=Tool("torch", mass=2.0), wobj=WorkObject("table"),
                          motion="AJLVCL", speed=np.array([0.5, 0.5, 0.1, 0.02, 0.02, 0.1]),
                          zone=np.array([0, 0.002, 0, 0.001, 0.001, 0]), configs={"cf1": np.zeros(6, int)},
                          events=[(2, SetDO(1, True)), (4, SetDO(1, False)), (5, WaitTime(0.5))])
    kinds = [type(i).__name__ for i in p.instructions]
    assert kinds == ["MoveJ", "MoveJ", "MoveL", "SetDO", "MoveC", "SetDO", "MoveL", "WaitTime"]
    mc = p.instructions[4]
    assert isinstance(mc, MoveC)
    assert mc.via.X[0, 3] == pytest.approx(X[3, 0, 3]) and mc.end.X[0, 3] == pytest.approx(X[4, 0, 3])
    assert mc.speed.tcp == pytest.approx(0.02) and mc.zone.radius == pytest.approx(0.001)
    assert p.instructions[1].target.config == {"cf1": 0}
    mt = move_table(p.instructions)
    assert mt.kind.tolist() == [3, 0, 1, 2, 1]
    assert len(mt.speeds) == 3 and np.isnan(mt.X_via[0]).all() and mt.X_via[3, 0, 3] == pytest.approx(X[3, 0, 3])


@pytest.mark.parametrize("bad, msg", [
    (dict(speed=np.array([0.1, 0.0, 0.1])), "speed tcp"),
    (dict(speed=np.array([0.1, np.nan, 0.1])), "speed tcp"),
    (dict(zone=np.array([0.0, -1.0, 0.0])), "zone radius"),
    (dict(motion="LCL"), "no via point"),
    (dict(motion="LLV"), "via point"),
])
def test_builder_rejects_bad_input(bad: dict, msg: str) -> None:
    q = np.zeros((3, 6))
    with pytest.raises(InputError, match=msg):
        program_from_plan("d", _poses(3), q, tool=Tool("t"), **bad)


def test_builder_rejects_missing_joint_solution() -> None:
    q = np.zeros((3, 6))
    q[1, 2] = np.nan
    with pytest.raises(InputError, match="point 1 has no joint solution"):
        program_from_plan("d", _poses(3), q, tool=Tool("t"))


def test_program_validation() -> None:
    t = Tool("t")
    with pytest.raises(InputError, match="no moves"):
        Program("x", [SetDO(1, True)], tools=[t])
    with pytest.raises(InputError, match="no joint solution"):
        Program("x", [MoveL(Target(np.eye(4), None), Speed(1.0), FINE, "t")], tools=[t])
    with pytest.raises(InputError, match="unknown tool"):
        Program("x", [MoveL(Target(np.eye(4), np.zeros(6)), Speed(1.0), FINE, "u")], tools=[t])
    with pytest.raises(InputError, match="finite"):
        Speed(float("nan"))
    with pytest.raises(InputError, match="finite"):
        Speed(0.0)
    sp_ = Speed(1.0)
    sp_.tcp = 0.0  # edited after construction: caught by the program check
    with pytest.raises(InputError, match="speed tcp"):
        Program("x", [MoveL(Target(np.eye(4), np.zeros(6)), sp_, FINE, "t")], tools=[t])
    with pytest.raises(InputError, match="mass"):
        Tool("t", mass=0.0)


def test_subprograms_flatten_in_order() -> None:
    t = Tool("t")
    mv = [MoveJ(Target(np.eye(4), np.full(6, k / 10)), Speed(1.0), Zone(0.001), "t") for k in range(3)]
    p = Program("x", [mv[0], Call("a"), mv[2]], tools=[t], subprograms=[Routine("a", [mv[1]])])
    assert [m.target.q[0] for m in p.moves()] == pytest.approx([0.0, 0.1, 0.2])
    with pytest.raises(InputError, match="calls itself"):
        Program("y", [mv[0], Call("a")], tools=[t], subprograms=[Routine("a", [Call("a")])])


@pytest.mark.parametrize("rid", ["abb_irb2400_10", "kuka_kr16_2", "fanuc_m10ia", "ur_ur5e", "yaskawa_gp8",
                                 "staubli_tx2_140", "kawasaki_rs007n"])
def test_brand_configs_equal_per_point_brand_config(rid: str) -> None:
    from robsim import robots
    from robsim.program import brand_configs

    r = robots.load(rid)
    rng = np.random.default_rng(3)
    lim = np.asarray(r.joint_limits)
    Q = rng.uniform(lim[:, 0], lim[:, 1], size=(300, r.dof))
    Q[:50] = np.round(Q[:50] / (np.pi / 2)) * (np.pi / 2)  # on quadrant boundaries
    got = brand_configs(r, Q)
    for q, c in zip(Q, got, strict=True):
        assert c == r.brand_config(q)
