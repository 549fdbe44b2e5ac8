"""Read-back proof for Yaskawa, Stäubli, Mitsubishi and Kawasaki: plan -> text -> reader -> VC == plan.

For several planned paths (a line, circles, a wrist near singularity, a joint move to a target
needing J6 = 200 deg, a target on another IK branch than the nearest one) the TCP the virtual
controller drives equals the planned TCP to 0.01 mm and 0.01 deg at every target, and every
target resolves to the planner's joints (0.01 deg).

The planner stand-in is independent of the VC and of the posts: targets that pin a configuration
are given by joint values (pose = fk); the others take the IK row of the previous point's branch.

The library has no Mitsubishi robot (only DH tables, which are not loaded); the Mitsubishi cases
run on a Mitsubishi-branded copy of the Yaskawa GP7 geometry (``robots.from_dict``), which
exercises the MELFA text, its FL1/FL2 flags and the VC with an OPW arm; it is not an RV robot.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from robsim import post, robots, vc
from robsim import spatial as sp
from robsim.program import SetDO, Tool, WaitTime, WorkObject, program_from_plan

ROBOTS = {"yaskawa": "yaskawa_gp7", "staubli": "staubli_tx2_140", "mitsubishi": "mitsubishi_as_gp7",
          "kawasaki": "kawasaki_rs007n"}
NOMINAL_DEG = {  # a comfortable pose per robot (controller joint values)
    "yaskawa_gp7": [0, 10, -10, 0, -60, 0],
    "staubli_tx2_140": [0, 20, 90, 0, 50, 0],
    "mitsubishi_as_gp7": [0, 10, -10, 0, -60, 0],
    "kawasaki_rs007n": [0, 20, -80, 0, -60, 0],
}
OPTIONS = {"yaskawa": {"pulses_per_degree": (2000.0,) * 6}, "staubli": {}, "mitsubishi": {}, "kawasaki": {},
           "kawasaki-trans": {"joint_moves": "trans"}, "staubli-point": {"joint_moves": "point"}}
"""Yaskawa: placeholder pulses per degree (joint targets here are whole degrees, so pulses are exact)."""
TOOL = Tool("torch", sp.pose(sp.rot_y(math.radians(-20)), np.array([0.0, 0.02, 0.18])), 2.0, np.array([0, 0, 0.1]))
POS_TOL = 1e-5  # 0.01 mm
ANG_TOL = math.radians(0.01)


def _robot(rid: str) -> robots.Robot:
    if rid == "mitsubishi_as_gp7":
        lib = Path(robots.__file__).resolve().parent / "library" / "yaskawa_gp7.yaml"
        d = yaml.safe_load(lib.read_text())
        d.update(id=rid, brand="mitsubishi", maker="(test) Mitsubishi-branded GP7 geometry")
        return robots.from_dict(d, where="test robot")
    return robots.load(rid)


@pytest.fixture(scope="module")
def loaded() -> dict[str, robots.Robot]:
    return {rid: _robot(rid) for rid in set(ROBOTS.values())}


def _plan_point(robot: robots.Robot, X_BT: np.ndarray, q_prev: np.ndarray) -> np.ndarray:
    Q = robot.ik(X_BT @ sp.invert(TOOL.X_FT), near=q_prev)
    q = Q[int(robot.config(q_prev)["branch"])]
    assert np.all(np.isfinite(q)), "test path must be reachable on the previous branch"
    return q


def _scenario(robot: robots.Robot, name: str) -> tuple[str, np.ndarray, np.ndarray]:
    qn = np.radians(NOMINAL_DEG[robot.id])
    X0 = robot.fk(qn) @ TOOL.X_FT

    def offset(X: np.ndarray, d: tuple[float, ...] = (0, 0, 0), rz: float = 0.0) -> np.ndarray:
        Y = X.copy()
        Y[:3, 3] += np.asarray(d) / 1000.0
        Y[:3, :3] = Y[:3, :3] @ sp.rot_z(math.radians(rz))
        return Y

    def build(codes: str, spec: list) -> tuple[str, np.ndarray, np.ndarray]:
        Xs, qs = [], []
        q = qn
        for item in spec:
            if isinstance(item, str):
                Xs.append(X0)
                qs.append(qn)
            elif isinstance(item, tuple):
                q = np.asarray(item[1], dtype=float)
                Xs.append(robot.fk(q) @ TOOL.X_FT)
                qs.append(q)
            else:
                q = _plan_point(robot, item, q)
                Xs.append(item)
                qs.append(q)
        return codes, np.array(Xs), np.array(qs)

    if name == "line":
        return build("AJLL", ["home", offset(X0, (0, 0, 40)), offset(X0, (0, 120, 40)), offset(X0, (60, 120, 0))])
    if name == "circle":
        return build("AJVCVC", ["home", offset(X0, (50, 0, 0)), offset(X0, (0, 50, 0)), offset(X0, (-50, 0, 0)),
                                offset(X0, (0, -30, 30)), offset(X0, (50, 0, 10), rz=20)])
    if name == "wrist":  # joint 5 at 1.5 deg from the singularity
        qs = qn.copy()
        qs[4] = math.copysign(math.radians(1.5), qn[4])
        Xs = robot.fk(qs) @ TOOL.X_FT
        return build("AJLL", ["home", ("q", qs), offset(Xs, (20, 0, 0)), offset(Xs, (20, 40, 0), rz=30)])
    if name == "j6":  # a joint move straight to J6 = 200 deg (the nearest solution is -160), then a line to 230
        qj = qn.copy()
        qj[5] = math.radians(200.0)
        Xj = robot.fk(qj) @ TOOL.X_FT
        return build("AJL", ["home", ("q", qj), offset(Xj, (0, 20, 0), rz=30)])
    # another branch than the nearest one: the wrist-flipped solution of a pose next to home (J4 = 25 deg
    # there, so the flipped J4 is not at the +-180 deg boundary where turn flags cannot tell the two turns)
    qb = qn.copy()
    qb[3] = math.radians(25.0)
    Q = robot.ik(offset(robot.fk(qb) @ TOOL.X_FT, (0, 0, 30)) @ sp.invert(TOOL.X_FT), near=qb)
    q_flip = Q[int(robot.config(qb)["branch"]) ^ 1]
    assert np.all(np.isfinite(q_flip)) and robot.within_limits(q_flip)
    return build("AJ", ["home", ("q", q_flip)])


def _program(robot: robots.Robot, codes: str, X_BT: np.ndarray, q: np.ndarray, name: str):
    wobj = WorkObject("fixture", sp.pose(sp.rot_z(math.radians(30)), np.array([0.05, -0.02, 0.01])))
    X_OT = sp.invert(wobj.X_BO) @ X_BT
    N = len(codes)
    return program_from_plan(name, X_OT, q, tool=TOOL, wobj=wobj, motion=codes,
                             speed=np.where(np.array(list(codes)) == "J", 0.25, 0.02),
                             zone=np.where(np.arange(N) == N - 1, 0.0, 0.002), robot=robot,
                             events=[(1, SetDO(1, True)), (N - 1, SetDO(1, False)), (N - 1, WaitTime(0.5))])


def _dist_to_circle(P: np.ndarray, A: np.ndarray, B: np.ndarray, C: np.ndarray) -> float:
    from robsim.spatial import circle_through

    c, u, r, _ = circle_through(A, B, C)
    v = P - c
    h = float(np.dot(v, u))
    return math.hypot(h, float(np.linalg.norm(v - h * u)) - r)


CASES = [(lang, sc) for lang in OPTIONS for sc in ("line", "circle", "wrist", "j6", "flip")]


@pytest.mark.parametrize("variant, scenario", CASES)
def test_readback_equals_plan(variant: str, scenario: str, loaded) -> None:
    lang = variant.split("-")[0]
    robot = loaded[ROBOTS[lang]]
    codes, X_BT, q = _scenario(robot, scenario)
    prog = _program(robot, codes, X_BT, q, f"rb_{scenario}")
    files = post.write(prog, lang, **OPTIONS[variant])
    back = post.read(dict(files), lang)
    res = vc.run(back, robot, q_start=q[0])
    assert all(s == "ok" for s in res.status), res.status
    row = -1
    start_row = -1
    for k, c in enumerate(codes):
        if c == "V":
            continue
        d = sp.position_distance(res.X_BT_programmed[row + 1:], X_BT[k])
        hits = np.flatnonzero(d < POS_TOL)
        assert hits.size, f"planned target {k} is not a target of the {lang} program"
        row = row + 1 + int(hits[0])
        assert sp.position_distance(res.X_BT[row], X_BT[k]) < POS_TOL
        assert sp.angle_distance(res.X_BT[row], X_BT[k]) < ANG_TOL
        assert np.abs(res.q[row] - q[k]).max() < math.radians(0.01), (k, np.degrees(res.q[row] - q[k]))
        if c == "C":  # the planned via lies on the arc the VC drove
            assert row - start_row > 1, "an arc needs its via row"
            mid = (start_row + row) // 2
            arc = res.X_BT[[start_row, mid, row], :3, 3]
            assert _dist_to_circle(X_BT[k - 1, :3, 3], *arc) < POS_TOL
        if k + 1 < len(codes) and codes[k + 1] == "V":
            start_row = row
    assert [type(e).__name__ for _, e in res.events] == ["SetDO", "SetDO", "WaitTime"]


def test_flags_written_are_the_robots(loaded) -> None:
    """The configuration the posts write for the flipped target equals robot.brand_config of the plan."""
    for lang in ("yaskawa", "mitsubishi"):
        robot = loaded[ROBOTS[lang]]
        codes, X_BT, q = _scenario(robot, "flip")
        back = post.read(dict(post.write(_program(robot, codes, X_BT, q, "f"), lang, **OPTIONS[lang])), lang)
        t = back.instructions[1].target
        bc = robot.brand_config(q[1])
        if lang == "yaskawa":
            assert t.config["rconf"] == bc["rconf"]
        else:
            assert (t.config["fl1"], t.config["fl2"]) == (bc["fl1"], bc["fl2"])


def test_j6_needs_the_written_turn(loaded) -> None:
    """Without the written flags the VC would take J6 = -160 deg: the written RCONF makes it 200."""
    robot = loaded["yaskawa_gp7"]
    codes, X_BT, q = _scenario(robot, "j6")
    back = post.read(dict(post.write(_program(robot, codes, X_BT, q, "j6"), "yaskawa", **OPTIONS["yaskawa"])),
                     "yaskawa")
    assert back.instructions[1].target.config["rconf"][4] == 1  # T >= 180
    assert math.degrees(vc.run(back, robot, q_start=q[0]).q[1, 5]) == pytest.approx(200.0, abs=1e-3)
    back.instructions[1].target.config = {}
    assert math.degrees(vc.run(back, robot, q_start=q[0]).q[1, 5]) == pytest.approx(-160.0, abs=1e-3)
