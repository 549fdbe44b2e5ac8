"""Programs shared by the Yaskawa, Stäubli, Mitsubishi and Kawasaki post tests.

``reference_program`` is the reference weld of ``../shared/reference/controllers.md`` §0: tool
"Torch" = transl(0,0,250)·roty(-30°), work object "Table" = transl(800,0,300)·rotz(90°), targets
with the tool Z pointing down (rotx(180°)) at p10 (200,-100,150), p20 (200,-100,100), p30
(200,100,100), circle via (300,200,100) and end (400,100,100), retract (400,100,150); home joints
(0,-90,90,0,0,0)°; weld at 20 mm/s with a 1 mm blend, DO 1 = torch, wait 0.5 s.

The joint solutions attached to the targets are placeholders (the posts only copy them into
flags and precision points); the virtual-controller tests use real IK solutions instead.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

import _golden as golden
from robsim import spatial as sp
from robsim.program import (
    FINE,
    Comment,
    JointTarget,
    MoveC,
    MoveJ,
    MoveL,
    Program,
    SetDO,
    Speed,
    Target,
    Tool,
    WaitTime,
    WorkObject,
    Zone,
    move_table,
)

FLAGS = {"shoulder_bit": 0, "elbow_bit": 0, "wrist_bit": 0}
"""Arm bits as ``robot.brand_config`` gives them: front, elbow up, no flip."""


def reference_program(name: str = "WELD1", q_deg: tuple[float, ...] = (10, 20, 30, 0, -60, 0),
                      flags: dict[str, Any] | None = None) -> Program:
    """The reference weld program (see the module docstring)."""
    torch = Tool("Torch", sp.compose(sp.transl([0, 0, 0.25]), sp.pose(sp.rot_y(np.radians(-30)))), mass=2.5,
                 com=[0, 0, 0.12])
    table = WorkObject("Table", sp.compose(sp.transl([0.8, 0, 0.3]), sp.pose(sp.rot_z(np.radians(90)))))
    down = sp.rot_x(np.pi)
    cfg = dict(FLAGS if flags is None else flags)

    def T(x: float, y: float, z: float, tname: str) -> Target:
        return Target(sp.pose(down, np.array([x, y, z]) / 1000.0), np.radians(q_deg), dict(cfg), tname)

    p10, p20, p30 = T(200, -100, 150, "p10"), T(200, -100, 100, "p20"), T(200, 100, 100, "p30")
    via, end, ret = T(300, 200, 100, "pVia"), T(400, 100, 100, "pEnd"), T(400, 100, 150, "pRet")
    home = JointTarget(np.radians([0, -90, 90, 0, 0, 0]), "jHome")
    fast, app, weld = Speed(0.5, joint=0.2), Speed(0.1, joint=0.5), Speed(0.02)
    blend = Zone(0.001)
    ins = [Comment("Reference weld, controllers.md section 0"),
           MoveJ(home, fast, FINE, "Torch"),
           MoveJ(p10, app, Zone(0.01), "Torch", "Table"),
           MoveL(p20, app, FINE, "Torch", "Table"),
           SetDO(1, True),
           MoveL(p30, weld, blend, "Torch", "Table"),
           MoveC(via, end, weld, blend, "Torch", "Table"),
           SetDO(1, False),
           MoveL(ret, app, FINE, "Torch", "Table"),
           WaitTime(0.5),
           MoveJ(home, fast, FINE, "Torch")]
    return Program(name, ins, tools=[torch], work_objects=[table], comments=["OLP weld"], signals={1: "doTorch"})


def line_program(n: int, *, name: str = "LONG", q: np.ndarray | None = None, flags: dict[str, Any] | None = None,
                 seed: int = 0) -> Program:
    """A program of one joint move and ``n - 1`` linear moves over random poses in a work object."""
    rng = np.random.default_rng(seed)
    P = rng.uniform([-0.2, -0.2, 0.0], [0.2, 0.2, 0.2], size=(n, 3))
    rv = rng.normal(size=(n, 3)) * 0.4
    R = sp.rot_x(np.pi) @ sp.matrix_from_rotvec(rv)
    X = sp.pose(R, P)
    Q = np.tile(np.radians([10, 20, 30, 40, -50, 60]), (n, 1)) if q is None else q
    cfg = dict(FLAGS if flags is None else flags)
    tool = Tool("t1", sp.transl([0, 0, 0.1]))
    wobj = WorkObject("w1", sp.compose(sp.transl([0.6, 0.1, 0.2]), sp.pose(sp.rot_z(0.3))))
    sp1, sp2 = Speed(0.05, joint=0.3), Speed(0.25)
    z = Zone(0.002)
    ins: list[Any] = [MoveJ(Target(X[0], Q[0], dict(cfg)), sp1, FINE, "t1", "w1")]
    ins += [MoveL(Target(X[i], Q[i], dict(cfg)), sp2, z, "t1", "w1") for i in range(1, n)]
    return Program(name, ins, tools=[tool], work_objects=[wobj])


def assert_same_moves(a: Program, b: Program, *, pos_m: float = 0.9e-6, ang_rad: float = 2e-6,
                      q_rad: float = 2e-6, joint_as_pose: bool = False) -> None:
    """The moves of ``a`` and ``b`` (Calls expanded) agree to the format precision.

    Poses: 0.001 mm written with 3 decimals (half a unit per axis: 0.0005 mm, 0.00087 mm in
    space) and angles with 4 decimals; speeds and blend radii of the moves; joint targets.
    ``joint_as_pose`` lets a joint move to a Cartesian target of ``a`` come back as a joint
    target with the same joint values.
    """
    ma, mb = move_table(a.flat(), a.dof), move_table(b.flat(), b.dof)
    assert ma.kind.size == mb.kind.size
    ka, kb = ma.kind.copy(), mb.kind.copy()
    if joint_as_pose:
        ka[ka == 0] = np.where(kb[ka == 0] == 3, 3, 0)
    assert ka.tolist() == kb.tolist()
    cart = kb != 3
    Xa = np.concatenate([ma.X[cart], ma.X_via[ma.kind == 2]])
    Xb = np.concatenate([mb.X[cart], mb.X_via[mb.kind == 2]])
    assert np.max(sp.position_distance(Xa, Xb), initial=0.0) < pos_m
    assert np.max(sp.angle_distance(Xa, Xb), initial=0.0) < ang_rad
    jt = ~cart
    assert np.max(np.abs(ma.q[jt] - mb.q[jt]), initial=0.0) < q_rad
    for ia, ib, k in zip(ma.speed, mb.speed, ka, strict=True):
        sa, sb = ma.speeds[ia], mb.speeds[ib]
        if k in (0, 3):
            assert sb.joint == pytest.approx(sa.joint, abs=1e-4)
        else:
            assert sb.tcp == pytest.approx(sa.tcp, abs=1e-5)
    for ia, ib in zip(ma.zone, mb.zone, strict=True):
        assert mb.zones[ib].fine == ma.zones[ia].fine


def io_sequence(p: Program) -> list[tuple[str, Any]]:
    """The non-move instructions of ``p`` (Calls expanded) as (kind, value) pairs."""
    out: list[tuple[str, Any]] = []
    for ins in p.flat():
        cls = type(ins).__name__
        if cls == "SetDO":
            out.append((cls, (ins.port, ins.value)))
        elif cls == "WaitTime":
            out.append((cls, round(ins.seconds, 3)))
        elif cls == "WaitDI":
            out.append((cls, (ins.port, ins.value)))
    return out


def check_golden(out: dict[str, str], folder: Path) -> None:
    """``out`` (ASCII text) equals the files in ``folder`` byte for byte (``_golden.check_golden``)."""
    golden.check_golden({k: v.encode("ascii") for k, v in out.items()}, folder)
