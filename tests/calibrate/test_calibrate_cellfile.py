"""Calibration results written into the user's cell file: the right frame, the whole pose, the
user's formatting, and a refusal (exit 2, file untouched) for everything that cannot be trusted.

The repro of issue 12: a robot on a 400 mm pedestal touches points of a work object whose user
frame is at z = 700 mm with a 1 deg yaw; the old code wrote the robot-base result (z = 300) into
the world key and dropped the yaw because the old value had no ``rpy``.
"""

from __future__ import annotations

import difflib
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from robsim import calibrate as cal
from robsim import robots
from robsim import spatial as sp
from robsim.cell import Frame
from robsim.cell import load as load_cell
from robsim.cli import main
from robsim.errors import InputError

ROBOT = "abb_irb2400_10"
T_FT = np.array([0.0, 0.0, 0.2])  # the probe: 200 mm along the flange z
X_WB = sp.pose(sp.matrix_from_rpy(np.radians([0.0, 0.0, 30.0])), [0.2, -0.1, 0.4])  # 400 mm pedestal, turned
X_WU = sp.pose(sp.matrix_from_rpy(np.radians([0.0, 0.0, 1.0])), [1.052, 0.003, 0.7])  # the truth of the repro

CELL = """\
# pedestal cell (issue 12 repro)
version: 1
name: pedestal
robot:
  id: abb_irb2400_10      # on the 400 mm pedestal
  base: {xyz: [200, -100, 400], rpy: [0, 0, 30]}
tool:
  name: probe
  tcp: {xyz: [0, 0, 200]}
work_object:
  user_frame: {xyz: [1052.0, 3.0, 300.0]}   # the value written by the old code
fixtures:
  - {name: table, file: table.stl, placement: {xyz: [1000, 0, 0]}}
"""

P_U = np.array([[0, 0, 0], [300, 0, 0], [300, 200, 0], [0, 200, 0], [150, 100, 40], [60, 170, 25]], float) / 1000.0


def _changed(old: str, new: str) -> tuple[list[str], list[str]]:
    sm = difflib.SequenceMatcher(a=old.splitlines(True), b=new.splitlines(True))
    gone, added = [], []
    for tag, i1, i2, j1, j2 in sm.get_opcodes():
        if tag != "equal":
            gone += old.splitlines(True)[i1:i2]
            added += new.splitlines(True)[j1:j2]
    return gone, added


def _joints_touching(P_C: np.ndarray, rng: np.random.Generator, robot: str = ROBOT) -> np.ndarray:
    """Joint values (deg) of the robot putting the probe on each point (controller base frame)."""
    r = robots.load(robot)
    R = sp.rot_x(math.pi) @ sp.matrix_from_rotvec(rng.normal(scale=0.2, size=(len(P_C), 3)))
    X_CF = sp.pose(R, P_C) @ sp.invert(sp.transl(T_FT))
    Q = r.ik(X_CF)
    q = np.stack([rows[np.flatnonzero(np.all(np.isfinite(rows), axis=1))[0]] for rows in Q])
    np.testing.assert_allclose(sp.pose(r.fk(q)[:, :3, :3], r.fk(q)[:, :3, 3]) @ sp.transl(T_FT), sp.pose(R, P_C), atol=1e-9)
    return np.degrees(q)


def _files(tmp_path: Path, *, noise: float = 0.0, seed: int = 0, robot: str = ROBOT) -> tuple[Path, Path, Path]:
    """The cell, the nominal points (user frame) and the joint values touching them."""
    rng = np.random.default_rng(seed)
    cell = tmp_path / "cell.yaml"
    cell.write_text(CELL.replace(ROBOT, robot))
    nom = tmp_path / "nominal.csv"
    nom.write_text("name,x,y,z\n" + "".join(f"p{i},{a:.6f},{b:.6f},{c:.6f}\n" for i, (a, b, c) in enumerate(P_U * 1e3)))
    P_W = P_U @ X_WU[:3, :3].T + X_WU[:3, 3]
    X_WC = load_cell(cell, check_files=False).X_WC  # the robot's measurements are in its controller base
    P_C = (P_W - X_WC[:3, 3]) @ X_WC[:3, :3] + rng.normal(scale=noise, size=P_W.shape)
    q = _joints_touching(P_C, rng, robot)
    joints = tmp_path / "touched.csv"
    joints.write_text("name,j1,j2,j3,j4,j5,j6\n" + "".join(f"p{i}," + ",".join(f"{v:.10f}" for v in row) + "\n"
                                                           for i, row in enumerate(q)))
    return cell, nom, joints


def _frame_cmd(cell: Path, nom: Path, joints: Path, *extra: str, robot: str = ROBOT) -> int:
    return main(["calibrate", "frame", str(nom), str(joints), "--robot", robot, "--tcp", "0,0,200",
                 "--write", str(cell), "--key", "work_object.user_frame", *extra])


@pytest.mark.parametrize("robot", [ROBOT, "fanuc_m20id25"])  # FANUC's World is not its mounting face
def test_pedestal_robot_touched_points_give_the_world_frame_to_0_01_mm(tmp_path: Path, capsys, robot: str) -> None:
    cell, nom, joints = _files(tmp_path, robot=robot)
    before = cell.read_text()
    assert _frame_cmd(cell, nom, joints, robot=robot) == 0, capsys.readouterr()
    out = capsys.readouterr().out
    assert "wrote work_object.user_frame" in out and "(in the world)" in out
    after = cell.read_text()
    X = load_cell(cell, check_files=False).spec.work_object.user_frame.matrix()
    # every touched point of the work object lands where it is, to 0.01 mm: z = 700, yaw 1 deg
    err = np.linalg.norm((P_U @ X[:3, :3].T + X[:3, 3]) - (P_U @ X_WU[:3, :3].T + X_WU[:3, 3]), axis=1)
    assert err.max() < 1e-5, err
    assert np.abs(X[:3, 3] - X_WU[:3, 3]).max() < 1e-5 and sp.angle_distance(X, X_WU) < 1e-7
    value = yaml.safe_load(after)["work_object"]["user_frame"]
    np.testing.assert_allclose(value["xyz"], [1052.0, 3.0, 700.0], atol=1e-5)
    np.testing.assert_allclose(value["rpy"], [0.0, 0.0, 1.0], atol=1e-6)  # the yaw is written although the old value had none
    gone, added = _changed(before, after)
    assert gone == ["  user_frame: {xyz: [1052.0, 3.0, 300.0]}   # the value written by the old code\n"], gone
    assert added[0].startswith("  # calibrated work_object.user_frame (best fit) ") and "RMS 0.0000 mm" in added[0]
    assert re.fullmatch(r"  user_frame: \{xyz: \[[^]]+\], rpy: \[[^]]+\]\}   # the value written by the old code\n",
                        added[1]), added
    assert len(added) == 2


def test_cad_points_written_into_the_user_frame_keep_object_frame_and_placement(tmp_path: Path, capsys) -> None:
    cell, nom, joints = _files(tmp_path)
    X_UO = sp.pose(sp.rot_z(0.3), [0.05, 0.02, 0.0])
    X_OK = sp.pose(sp.rot_x(0.1), [0.0, 0.01, 0.03])
    # the nominal file holds CAD points (workpiece frame K) of the same physical points
    P_K = (P_U - (X_UO @ X_OK)[:3, 3]) @ (X_UO @ X_OK)[:3, :3]
    nom.write_text("name,x,y,z\n" + "".join(f"p{i},{a:.9f},{b:.9f},{c:.9f}\n" for i, (a, b, c) in enumerate(P_K * 1e3)))
    text = CELL.replace("  user_frame: {xyz: [1052.0, 3.0, 300.0]}   # the value written by the old code\n",
                        "  user_frame: {xyz: [1052.0, 3.0, 300.0]}\n"
                        f"  object_frame: {Frame.from_matrix(X_UO).model_dump(exclude_none=True)}\n"
                        f"workpiece:\n  file: part.step\n  placement: {Frame.from_matrix(X_OK).model_dump(exclude_none=True)}\n")
    cell.write_text(text.replace("(", "[").replace(")", "]").replace("'", ""))
    assert _frame_cmd(cell, nom, joints, "--nominal-in", "workpiece") == 0, capsys.readouterr()
    c = load_cell(cell, check_files=False)
    assert np.abs(c.spec.work_object.user_frame.matrix()[:3, 3] - X_WU[:3, 3]).max() < 1e-5
    assert sp.angle_distance(c.spec.work_object.user_frame.matrix(), X_WU) < 1e-7
    np.testing.assert_allclose(c.spec.work_object.object_frame.matrix(), X_UO, atol=1e-9)
    capsys.readouterr()
    assert main(["calibrate", "frame", str(nom), str(joints), "--robot", ROBOT, "--tcp", "0,0,200", "--write", str(cell),
                 "--key", "workpiece.placement", "--nominal-in", "user"]) == 2
    assert "the nominal points are in the user frame, which workpiece.placement does not place" in capsys.readouterr().err


def test_base_from_tracker_points_on_a_pedestal(tmp_path: Path, capsys) -> None:
    cell, _, joints = _files(tmp_path, robot="fanuc_m20id25")
    cell.write_text(CELL.replace(ROBOT, "fanuc_m20id25").replace("base: {xyz: [200, -100, 400], rpy: [0, 0, 30]}",
                                                                  "base: {xyz: [0, 0, 0]}"))
    world = tmp_path / "tracker.csv"
    P_W = P_U @ X_WU[:3, :3].T + X_WU[:3, 3]
    world.write_text("name,x,y,z\n" + "".join(f"p{i},{a:.6f},{b:.6f},{c:.6f}\n" for i, (a, b, c) in enumerate(P_W * 1e3)))
    assert main(["calibrate", "base", str(world), str(joints), "--tcp", "0,0,200", "--write", str(cell)]) == 0
    assert "wrote robot.base" in capsys.readouterr().out
    X = load_cell(cell, check_files=False).X_WB
    assert np.abs(X[:3, 3] - X_WB[:3, 3]).max() < 1e-5 and sp.angle_distance(X, X_WB) < 1e-7


def test_three_point_from_the_pendant_in_the_robot_base(tmp_path: Path, capsys) -> None:
    cell, _, _ = _files(tmp_path)
    P_C = (P_U[:3] @ X_WU[:3, :3].T + X_WU[:3, 3] - X_WB[:3, 3]) @ X_WB[:3, :3]
    pts = tmp_path / "three.csv"
    pts.write_text("x,y,z\n" + "".join(f"{a:.6f},{b:.6f},{c:.6f}\n" for a, b, c in P_C * 1e3))
    args = ["calibrate", "three-point", str(pts), "--write", str(cell), "--key", "work_object.user_frame"]
    before = cell.read_bytes()
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "plain x, y, z points in a frame it does not name; say --measured-in robot" in err and err.count("\n") == 1
    assert cell.read_bytes() == before
    assert main([*args, "--measured-in", "robot"]) == 0
    X = load_cell(cell, check_files=False).spec.work_object.user_frame.matrix()
    assert np.abs(X[:3, 3] - X_WU[:3, 3]).max() < 1e-5 and sp.angle_distance(X, X_WU) < 1e-7


def test_refusals_exit_2_and_leave_the_cell_untouched(tmp_path: Path, capsys) -> None:
    cell, nom, joints = _files(tmp_path, noise=2e-3, seed=3)  # 2 mm of noise per axis: RMS over 1 mm
    before = cell.read_bytes()

    def refused(args: list[str], message: str) -> None:
        assert main(args) == 2, args
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1 and "Traceback" not in err, err
        assert cell.read_bytes() == before

    refused(["calibrate", "frame", str(nom), str(joints), "--robot", ROBOT, "--tcp", "0,0,200", "--write", str(cell),
             "--key", "work_object.user_frame"], "mm limit; nothing written")
    base = ["calibrate", "frame", str(nom), str(joints), "--robot", ROBOT, "--tcp", "0,0,200", "--write", str(cell)]
    refused([*base, "--key", "robot.id"], "--key 'robot.id' is not one of the pose keys")
    refused([*base, "--key", "tool.tcp"], "is not one of the pose keys work_object.user_frame")
    refused([*base, "--key", "paths.0.speed"], "is not one of the pose keys")
    refused([*base, "--key", "fixtures.3.placement"], "has 1 fixture(s); there is no fixtures.3.placement")
    refused([*base, "--key", "workpiece.placement"], "has no workpiece")
    refused([*base[:-2], "--key", "work_object.user_frame"], "--key needs --write")
    refused([*base], "needs --key")
    refused([*base, "--key", "work_object.user_frame", "--max-rms", "nan"], "--max-rms must be a positive number")
    refused([*base, "--key", "work_object.user_frame", "--measured-in", "world"], "holds joint values; the points")
    refused(["calibrate", "frame", str(nom), str(joints), "--robot", "kuka_kr16_2", "--tcp", "0,0,200",
             "--write", str(cell), "--key", "work_object.user_frame"], "is not the robot of")
    refused(["calibrate", "tcp", str(joints), "--write", str(cell), "--key", "robot.base"],
            "is not one of the pose keys tool.tcp")
    refused(["calibrate", "base", str(nom), str(joints), "--tcp", "0,0,200", "--write", str(cell), "--key",
             "work_object.user_frame"], "is not one of the pose keys robot.base")
    # over the limit with --max-rms raised, or forced: written, and the record says so
    assert main([*base, "--key", "work_object.user_frame", "--force"]) == 0
    text = cell.read_text()
    assert "FORCED over the 1 mm RMS limit" in text
    rms = float(re.search(r"RMS (\d+\.\d+) mm", text).group(1))
    assert 2.0 < rms < 5.0
    cell.write_bytes(before)
    assert main([*base, "--key", "work_object.user_frame", "--max-rms", "6"]) == 0
    assert "FORCED" not in cell.read_text() and cell.read_bytes() != before
    capsys.readouterr()


def test_bad_cells_are_refused_before_anything_is_fitted(tmp_path: Path, capsys) -> None:
    cell, nom, joints = _files(tmp_path)
    args = ["calibrate", "frame", str(nom), str(joints), "--tcp", "0,0,200", "--write", str(cell), "--key",
            "work_object.user_frame"]
    for text, message in [
        (CELL.replace("  name: probe\n", "  name: probe\n  colour: red\n"), "line 9: key 'tool.colour': unknown key"),
        (CELL + "extra: &a [1, 2]\nmore: *a\n", "line 15: the YAML alias *a cannot be edited in place"),
        (CELL.replace("[1052.0, 3.0, 300.0]", "[1052.0, 3.0"), "not valid YAML"),
        ("", "a cell file must be a YAML mapping"),
        (CELL.replace("version: 1\n", "version: 1\n" + "a: " + "[" * 70 + "]" * 70 + "\n"), "nested deeper than 64 levels"),
    ]:
        cell.write_text(text)
        assert main(args) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
        assert cell.read_text() == text
    cell.write_bytes(CELL.encode().replace(b"pedestal cell", b"pedestal \xe9 cell"))
    assert main(args) == 2
    assert "line 1, column 12: byte 0xe9 is not UTF-8 text" in capsys.readouterr().err
    os.unlink(cell)
    cell.mkdir()
    assert main(args) == 2
    assert "it is a directory, not a regular file" in capsys.readouterr().err


def test_write_through_a_symlink_writes_its_target(tmp_path: Path, capsys) -> None:
    cell, nom, joints = _files(tmp_path)
    real = tmp_path / "cells" / "real.yaml"
    real.parent.mkdir()
    cell.rename(real)
    os.chmod(real, 0o640)
    link = tmp_path / "cell.yaml"
    link.symlink_to(Path("cells") / "real.yaml")
    assert _frame_cmd(link, nom, joints) == 0, capsys.readouterr()
    assert link.is_symlink() and os.readlink(link) == str(Path("cells") / "real.yaml")
    assert "700.0" in real.read_text() and (real.stat().st_mode & 0o777) == 0o640
    assert sorted(p.name for p in real.parent.iterdir()) == ["real.yaml"]  # no temporary file left
    assert f"into {real}" in capsys.readouterr().out


FORMATTED = """\
# four-space indentation, a list over two lines, units in strings
version: 1
robot:
    id: abb_irb2400_10
    base:
        xyz: ["0.2 m", -100, "40 cm"]   # measured 2024
        rpy: [0, 0, "0.5235987755982988 rad"]
    home: [0, 0, 0,
           0, 30, 0]
tool:
    tcp: {xyz: [0, 0, 200]}
work_object:
    user_frame:
        # the table corner
        xyz: [1052, 3, 300]
paths:
  -   name: seam
      select:
          edges: [3]
"""


def test_units_comments_indentation_and_key_order_are_kept(tmp_path: Path, capsys) -> None:
    """Why not ruamel.yaml: its round trip re-indents every block, joins the two-line list and moves
    the comments' columns (0.19.1, even with the indentation guessed); the splice editor changes the
    key's own lines only, and checks the whole document reads back."""
    cell, nom, joints = _files(tmp_path)
    cell.write_text(FORMATTED)
    assert _frame_cmd(cell, nom, joints) == 0, capsys.readouterr()
    new = cell.read_text()
    gone, added = _changed(FORMATTED, new)
    assert gone == ["        xyz: [1052, 3, 300]\n"]
    assert added[0].startswith("    # calibrated work_object.user_frame (best fit)")
    assert added[1].startswith("        xyz: [1052.0, 3.0, 700.0")
    assert added[2].startswith("        rpy: [0.0, 0.0, 1.0") and len(added) == 3
    assert new.index("    user_frame:\n") < new.index("        # the table corner\n") < new.index("        xyz: [1052")
    # the base: a robot base result written in the units the user wrote it in
    world = tmp_path / "tracker.csv"
    P_W = P_U @ X_WU[:3, :3].T + X_WU[:3, 3]
    world.write_text("name,x,y,z\n" + "".join(f"p{i},{a:.6f},{b:.6f},{c:.6f}\n" for i, (a, b, c) in enumerate(P_W * 1e3)))
    before = new
    assert main(["calibrate", "base", str(world), str(joints), "--tcp", "0,0,200", "--write", str(cell)]) == 0
    new = cell.read_text()
    gone, added = _changed(before, new)
    assert gone == ['        xyz: ["0.2 m", -100, "40 cm"]   # measured 2024\n',
                    '        rpy: [0, 0, "0.5235987755982988 rad"]\n']
    assert added[1] == "        xyz: [0.2 m, -100.0, 40.0 cm]   # measured 2024\n"
    assert added[2] == f"        rpy: [0.0, 0.0, {round(math.radians(30), 8)} rad]\n"
    assert load_cell(cell, check_files=False).spec.robot.base.xyz == pytest.approx((200.0, -100.0, 400.0), abs=1e-5)
    capsys.readouterr()


def test_write_cell_pose_api(tmp_path: Path) -> None:
    cell = tmp_path / "cell.yaml"
    cell.write_text("version: 1\nrobot: {id: abb_irb2400_10}\n")
    X = sp.pose(sp.matrix_from_quat([0.9, 0.1, -0.3, 0.2] / np.linalg.norm([0.9, 0.1, -0.3, 0.2])), [0.01, 0.02, 0.3])
    w = cal.write_cell_pose(cell, "tool.tcp", X, record="r")
    assert w.frame == "flange" and w.key == "tool.tcp"
    assert cell.read_text().startswith(
        "version: 1\nrobot: {id: abb_irb2400_10}\ntool:\n  # r\n  tcp:\n    xyz: [10.0, 20.0, 300.0]\n")
    np.testing.assert_allclose(load_cell(cell, check_files=False).X_FT, X, atol=1e-9)
    cell.write_text("version: 1\nrobot: {id: abb_irb2400_10}\ntool:\n  tcp: {xyz: [0, 0, 1], quat: [1, 0, 0, 0]}\n")
    cal.write_cell_pose(cell, "tool.tcp", X)
    assert "quat: [" in cell.read_text() and "rpy" not in cell.read_text()  # the quaternion stays a quaternion
    np.testing.assert_allclose(load_cell(cell, check_files=False).X_FT, X, atol=1e-9)
    cal.write_cell_pose(cell, "tool.tcp", sp.transl([0.0, 0.0, 0.25]), position_only=True)
    np.testing.assert_allclose(load_cell(cell, check_files=False).X_FT[:3, :3], X[:3, :3], atol=1e-9)
    before = cell.read_bytes()
    with pytest.raises(InputError, match="not a finite 4x4 pose"):
        cal.write_cell_pose(cell, "tool.tcp", np.full((4, 4), np.nan))
    with pytest.raises(InputError, match="changed while the calibration ran"):
        cal.write_cell_pose(cell, "tool.tcp", X, expect_text="version: 1\n")
    assert cell.read_bytes() == before
    with pytest.raises(InputError, match="not finite"):
        cal.check_fit_for_write(math.nan, np.eye(4))
    with pytest.raises(InputError, match="not finite"):
        cal.check_fit_for_write(0.0, np.full((4, 4), np.inf))
    with pytest.raises(InputError, match="over the 1 mm limit"):
        cal.check_fit_for_write(1.5e-3, np.eye(4))
    cal.check_fit_for_write(1.5e-3, np.eye(4), force=True)
    assert cal.cell_pose_key("fixtures[2].placement") == "fixtures.2.placement"


KUKA_CELL = """\
version: 1
robot:
  id: kuka_kr16_2
tool:
  name: spindle
  tcp: {xyz: [0, 0, 100]}   # a guess, before calibration
"""


def _kuka_pendant_csv(path: Path, X_FT: np.ndarray, X_FN: np.ndarray, rng: np.random.Generator) -> None:
    """What a KUKA pendant shows with $TOOL = $NULLFRAME ($FLANGE in the base, X Y Z A B C) for 8
    poses of a TCP on one point, then moves from the last one along the tool's Z and X."""
    c_B = np.array([1.2, 0.1, 0.6])
    R_BT = sp.rot_x(math.pi) @ sp.matrix_from_rotvec(rng.normal(scale=0.5, size=(8, 3)))
    X_BF = sp.pose(R_BT, c_B) @ sp.invert(X_FT)
    ref = X_BF[-1]
    R_ref = ref[:3, :3] @ X_FT[:3, :3]
    moves = [sp.transl(R_ref[:, k] * 0.05) @ ref for k in (2, 0)]
    X_BN = np.concatenate([X_BF, np.stack(moves)]) @ X_FN
    V = sp.vendor_from_pose(X_BN, "kuka")
    roles = ["pivot"] * 8 + ["z", "x"]
    path.write_text("X,Y,Z,A,B,C,role\n" + "".join(",".join(f"{v:.9f}" for v in row) + f",{role}\n"
                                                  for row, role in zip(V, roles, strict=True)))


@pytest.mark.parametrize("say_angles", [True, False])
def test_kuka_pendant_tcp_is_written_in_tool0_and_krl_gets_the_pendants_tool(tmp_path: Path, capsys, say_angles) -> None:
    from robsim import program as pg
    from robsim.post import kuka

    robot = robots.load("kuka_kr16_2")
    np.testing.assert_allclose(cal.native_flange("kuka"), robot.X_FN, atol=0)
    np.testing.assert_allclose(cal.native_flange("kuka"), kuka.X_FN, atol=0)
    X_FT = sp.pose(sp.matrix_from_rpy(np.radians([5.0, 35.0, 10.0])), [0.012, -0.005, 0.230])  # the truth, tool0
    poses = tmp_path / "pendant.csv"
    _kuka_pendant_csv(poses, X_FT, robot.X_FN, np.random.default_rng(40))
    cell = tmp_path / "cell.yaml"
    cell.write_text(KUKA_CELL)
    args = ["calibrate", "tcp", str(poses), "--write", str(cell)] + (["--angles", "kuka"] if say_angles else [])
    assert main(args) == 0, capsys.readouterr()
    out = capsys.readouterr().out
    c = load_cell(cell, check_files=False)
    assert np.abs(c.X_FT[:3, 3] - X_FT[:3, 3]).max() < 1e-9  # 1e-6 mm
    assert sp.angle_distance(c.X_FT, X_FT) < 5e-8
    # the controller's own numbers: $TOOL is the TCP in KUKA's $FLANGE (x out of the flange)
    tool_kuka = sp.vendor_from_pose(sp.invert(robot.X_FN) @ X_FT, "kuka")
    shown = re.search(r"own flange frame \(\$TOOL\): (\S+) (\S+) (\S+) mm, (\S+) (\S+) (\S+) deg", out)
    np.testing.assert_allclose([float(v) for v in shown.groups()], tool_kuka, atol=1e-4)
    assert tool_kuka[0] > 200  # KUKA's tool points along its flange x
    # a KRL program of that cell, with the tool as the pipeline builds it
    tool = pg.Tool(c.spec.tool.name, X_FT=c.X_FT, mass=1.0, com=c.tool_com)
    prog = pg.Program("CAL", [pg.MoveJ(pg.JointTarget(np.radians([0, -90, 90, 0, 30, 0]), "jHome"), pg.Speed(0.5),
                                       pg.FINE, tool.name)], tools=[tool], robot_id=robot.id, brand="kuka")
    files = dict(kuka.write(prog, robot=robot))
    krl = next(t for n, t in files.items() if n.endswith(".src"))
    m = re.search(r"\$TOOL = \{X (\S+), Y (\S+), Z (\S+), A (\S+), B (\S+), C (\S+)\}", krl)
    np.testing.assert_allclose([float(v) for v in m.groups()], tool_kuka, atol=1e-3)
    np.testing.assert_allclose(kuka.read(files).tools[0].X_FT, X_FT, atol=1e-5)


def test_robot_base_is_the_mounting_face_when_the_controller_frame_sits_above_it() -> None:
    """The cell's X_WC = X_WB @ X_BC (a FANUC's World is at J2 height, c1 above its mounting face):
    a tracker fit finds X_WC, and robot.base must get X_WC @ inv(X_BC), not X_WC."""
    from types import SimpleNamespace

    X_BC = sp.transl([0.0, 0.0, 0.525])
    cell = SimpleNamespace(X_WB=X_WB, X_WC=X_WB @ X_BC)
    X_WC_fit = sp.pose(sp.rot_z(0.2), [1.0, 2.0, 0.9])
    np.testing.assert_allclose(cal.cell_key_pose(cell, "robot.base", X_WC_fit), X_WC_fit @ sp.invert(X_BC), atol=1e-15)
