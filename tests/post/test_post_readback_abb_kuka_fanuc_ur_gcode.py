"""Read-back proof: plan -> post -> text -> reader -> virtual controller == plan.

For every language of this module (abb, kuka, fanuc, ur, gcode) and several planned paths (a
line, circles, a wrist near singularity, a target needing J6 beyond 180 deg, a target on another
IK branch than the nearest one) the TCP the virtual controller drives equals the planned TCP to
0.01 mm and 0.01 deg at every target, and every target resolves to the planner's joints.
The planner here is deliberately simple and independent of the VC: targets that must pin a
configuration are given by joint values (pose = fk), the others take the IK row of the previous
point's branch (each joint nearest the previous joints).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from robsim import post, robots, vc
from robsim import spatial as sp
from robsim.program import SetDO, Tool, WaitTime, WorkObject, program_from_plan

ROBOTS = {"abb": "abb_irb2400_10", "kuka": "kuka_kr16_2", "fanuc": "fanuc_m10ia", "ur": "ur_ur5e",
          "gcode": "kuka_kr16_2"}
NOMINAL_DEG = {  # a comfortable pose per robot (controller joint values); J4, J6 off the quadrant and
    # turn boundaries so that the flipped-wrist solution (J4 +- 180, J6 +- 180) is not on one either
    "abb_irb2400_10": [0, 10, 10, 10, 60, 20],
    "kuka_kr16_2": [0, -80, 100, 10, 60, 20],
    "fanuc_m10ia": [0, 10, -10, 10, -70, 20],
    "ur_ur5e": [0, -100, 100, -80, -90, 20],
}
TOOL = Tool("torch", sp.pose(sp.rot_y(math.radians(-20)), np.array([0.0, 0.02, 0.18])), 2.0, np.array([0, 0, 0.1]))
POS_TOL = 1e-5          # 0.01 mm
ANG_TOL = math.radians(0.01)


def _branch(robot, q):
    return int(robot.config(q)["branch"])


def _plan_point(robot, X_BT, q_prev):
    """Planner stand-in: the IK row with the previous branch, each joint nearest the previous."""
    Q = robot.ik(X_BT @ sp.invert(TOOL.X_FT), near=q_prev)
    b = _branch(robot, q_prev)
    q = Q[b]
    assert np.all(np.isfinite(q)), "test path must be reachable on the previous branch"
    return q


def _scenarios(robot):
    """name -> (motion codes, X_BT (N,4,4) list, q (N,n)) in the robot base."""
    qn = np.radians(NOMINAL_DEG[robot.id])
    X0 = robot.fk(qn) @ TOOL.X_FT
    out = {}

    def offset(X, d=(0, 0, 0), rz=0.0):
        Y = X.copy()
        Y[:3, 3] += np.asarray(d) / 1000.0
        Y[:3, :3] = Y[:3, :3] @ sp.rot_z(math.radians(rz))
        return Y

    def build(codes, spec):
        Xs, qs = [], []
        q = qn
        assert len(codes) == len(spec)
        for item in spec:
            if isinstance(item, str) and item == "home":
                Xs.append(X0)
                qs.append(qn)
                continue
            if isinstance(item, tuple) and item[0] == "q":
                q = np.asarray(item[1], dtype=float)
                Xs.append(robot.fk(q) @ TOOL.X_FT)
                qs.append(q)
                continue
            q = _plan_point(robot, item, q)
            Xs.append(item)
            qs.append(q)
        return codes, np.array(Xs), np.array(qs)

    out["line"] = build("AJLL", ["home", offset(X0, (0, 0, 40)), offset(X0, (0, 120, 40)), offset(X0, (60, 120, 0))])
    # circle in the base XY plane (G-code G17) and a tilted one (G-code segments)
    c = offset(X0, (0, 0, 0))
    out["circle"] = build("AJVCVC", ["home", offset(c, (50, 0, 0)), offset(c, (0, 50, 0)), offset(c, (-50, 0, 0)),
                                      offset(c, (0, -30, 30)), offset(c, (50, 0, 10), rz=20)])
    # wrist near singularity: joint 5 at 1.5 deg away from zero (sign as the nominal pose)
    qs = qn.copy()
    qs[4] = math.copysign(math.radians(1.5), qn[4])
    Xs = robot.fk(qs) @ TOOL.X_FT
    out["wrist"] = build("AJLL", ["home", ("q", qs), offset(Xs, (20, 0, 0)), offset(Xs, (20, 40, 0), rz=30)])
    # J6 beyond 180 deg: a joint move straight to J6 = 210 deg, then a linear move turning the tool 30 deg
    qj = qn.copy()
    qj[5] = math.radians(210.0)
    Xj = robot.fk(qj) @ TOOL.X_FT
    out["j6"] = build("AJL", ["home", ("q", qj), offset(Xj, (0, 20, 0), rz=30)])
    # another branch than the nearest: the wrist-flipped solution of a pose next to home
    Q = robot.ik(offset(X0, (0, 0, 30)) @ sp.invert(TOOL.X_FT), near=qn)
    b = _branch(robot, qn) ^ 1
    out["flip"] = build("AJ", ["home", ("q", Q[b])])
    return out


def _program(robot, codes, X_BT, q, name):
    wobj = WorkObject("fixture", sp.pose(sp.rot_z(math.radians(30)), np.array([0.05, -0.02, 0.01])))
    X_OT = sp.invert(wobj.X_BO) @ X_BT
    N = len(codes)
    return program_from_plan(name, X_OT, q, tool=TOOL, wobj=wobj, motion=codes,
                             speed=np.where(np.array(list(codes)) == "J", 0.25, 0.02),
                             zone=np.where(np.arange(N) == N - 1, 0.0, 0.002), robot=robot,
                             events=[(1, SetDO(1, True)), (N - 1, SetDO(1, False)), (N - 1, WaitTime(0.5))])


CASES = [(lang, sc) for lang in ROBOTS for sc in ("line", "circle", "wrist", "j6", "flip")]


@pytest.fixture(scope="module")
def loaded():
    return {rid: robots.load(rid) for rid in set(ROBOTS.values())}


def _dist_to_circle(P, A, B, C):
    """Distance (m) of point P from the circle through A, B, C."""
    from robsim.spatial import circle_through

    c, u, r, _ = circle_through(A, B, C)
    v = P - c
    h = float(np.dot(v, u))
    rho = float(np.linalg.norm(v - h * u))
    return math.hypot(h, rho - r)


@pytest.mark.parametrize("lang, scenario", CASES)
def test_readback_equals_plan(lang: str, scenario: str, loaded) -> None:
    robot = loaded[ROBOTS[lang]]
    codes, X_BT, q = _scenarios(robot)[scenario]
    prog = _program(robot, codes, X_BT, q, f"rb_{scenario}")
    files = post.write(prog, lang, robot=robot)
    back = post.read(dict(files), lang)
    res = vc.run(back, robot, q_start=q[0])
    assert all(s == "ok" for s in res.status), res.status
    # match every planned target (vias apart) to the VC row that programs it, in order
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
        if c == "C":  # the planned via lies on the arc the VC drove (start, any arc sample, end)
            mid = (start_row + row) // 2 if row - start_row > 1 else row
            arc = res.X_BT[[start_row, mid if mid != start_row else row, row], :3, 3]
            if row - start_row == 1:  # written as one arc: its via row is the VC's mid sample
                pytest.fail("an arc needs its via row")
            dd = _dist_to_circle(X_BT[k - 1, :3, 3], *arc)
            assert dd < POS_TOL, dd
        if k + 1 < len(codes) and codes[k + 1] == "V":
            start_row = row
    assert len(res.kind) >= len(codes)


def test_vc_honours_config_not_nearest(loaded) -> None:
    """The J6 = 210 deg target: the nearest solution to home (J6 = 20) is -150 deg; the VC must take 210."""
    robot = loaded["abb_irb2400_10"]
    codes, X_BT, q = _scenarios(robot)["j6"]
    prog = _program(robot, codes, X_BT, q, "j6")
    back = post.read(dict(post.write(prog, "abb")), "abb")
    res = vc.run(back, robot, q_start=q[0])
    assert math.degrees(res.q[1, 5]) == pytest.approx(210.0, abs=1e-3)
    # without the configuration data the nearest solution is another one
    back.instructions[1].target.config = {}
    res2 = vc.run(back, robot, q_start=q[0])
    assert math.degrees(res2.q[1, 5]) == pytest.approx(-150.0, abs=1e-3)


def test_vc_reports_unhonourable_config(loaded) -> None:
    robot = loaded["kuka_kr16_2"]
    codes, X_BT, q = _scenarios(robot)["line"]
    prog = _program(robot, codes, X_BT, q, "bad")
    back = post.read(dict(post.write(prog, "kuka")), "kuka")
    back.instructions[1].target.config = {"S": 7, "T": 63}  # overhead, wrist flipped, all axes negative
    res = vc.run(back, robot, q_start=q[0])
    assert res.status[1] == "config"


def test_vc_interpolated_path(loaded) -> None:
    robot = loaded["abb_irb2400_10"]
    codes, X_BT, q = _scenarios(robot)["circle"]
    prog = _program(robot, codes, X_BT, q, "arc")
    res = vc.run(post.read(dict(post.write(prog, "abb")), "abb"), robot, q_start=q[0], path=True, track_step=0.002)
    assert res.path_X_BT is not None and len(res.path_X_BT) > 50
    # the first arc lies on its circle: centre X0, radius 50 mm, in the base XY plane
    c = X_BT[0, :3, 3]
    P = res.path_X_BT[:, :3, 3]
    on = (np.abs(P[:, 2] - c[2]) < 1e-6) & (np.linalg.norm(P[:, :2] - c[:2], axis=1) > 0.01)  # 0.001 mm: rounding
    r = np.linalg.norm(P[on, :2] - c[:2], axis=1)
    assert on.sum() > 20 and np.abs(r - 0.05).max() < 1e-5
