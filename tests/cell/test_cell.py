"""The cell file: typed models, units, line numbers in errors, round trip, the transform chain."""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

import robsim
from robsim import cell as rcell
from robsim import spatial
from robsim.errors import InputError

CELL = """\
version: 1
name: test cell
robot:
  id: abb_irb2400_10
  base: {xyz: [100, -200, 300], rpy: [0, 0, 90]}
  home: [0, 0, 0, 0, 30, 0]
tool:
  name: torch
  tcp: {xyz: [0, 0, "0.25 m"], rpy: [0, 30, 0]}
  mass: 2.5
  com: [0, 0, 120]
work_object:
  user_frame: {xyz: [1000, 0, 500]}
  object_frame: {xyz: [10, 20, 0], quat: [0.7071067811865476, 0, 0, 0.7071067811865476]}
workpiece:
  file: part.step
  placement: {xyz: [0, 0, 5]}
fixtures:
  - {name: table, file: table.stl, placement: {xyz: [1000, 0, 0]}}
safe_points:
  - [0, -10, 10, 0, 45, 0]
paths:
  - name: seam
    select: {edges: [3, 4]}
    speed: "1.2 m/min"
    spin_range: [-90, 90]
    spin_step: 15
    approach: 40
"""


@pytest.fixture()
def cell_dir(tmp_path):
    (tmp_path / "part.step").write_text("dummy")
    (tmp_path / "table.stl").write_text("dummy")
    p = tmp_path / "cell.yaml"
    p.write_text(CELL)
    return p


def test_load_units_and_poses(cell_dir):
    c = rcell.load(cell_dir)
    assert c.spec.tool.tcp.xyz == (0.0, 0.0, 250.0)
    assert c.spec.paths[0].speed == pytest.approx(20.0)  # 1.2 m/min = 20 mm/s
    np.testing.assert_allclose(c.X_FT[:3, 3], [0, 0, 0.25])
    np.testing.assert_allclose(c.X_FT[:3, :3], spatial.rot_y(math.radians(30)), atol=1e-15)
    np.testing.assert_allclose(c.X_WB[:3, 3], [0.1, -0.2, 0.3])
    np.testing.assert_allclose(c.X_WB[:3, 0], [0, 1, 0], atol=1e-15)
    X_WO = spatial.transl([1.0, 0, 0.5]) @ spatial.transl([0.01, 0.02, 0]) @ spatial.pose(spatial.rot_z(math.pi / 2))
    np.testing.assert_allclose(c.X_WO, X_WO, atol=1e-15)
    np.testing.assert_allclose(c.tool_com, [0, 0, 0.12])
    assert c.resolve("part.step") == cell_dir.parent / "part.step"
    np.testing.assert_allclose(np.degrees(c.spec.paths[0].spins()), np.arange(-90, 91, 15))
    np.testing.assert_allclose(c.safe_points, np.radians([[0, -10, 10, 0, 45, 0]]))


def test_spin_samples_defaults():
    ps = rcell.PathSpec(select={"edges": [1]})
    s = np.degrees(ps.spins())
    assert len(s) == 36 and s[0] == -180.0 and s[-1] == 170.0
    locked = rcell.PathSpec(select={"edges": [1]}, spin_range=(0, 0))
    assert locked.spins().tolist() == [0.0]
    odd = rcell.PathSpec(select={"edges": [1]}, spin_range=(-25, 25), spin_step=10)
    np.testing.assert_allclose(np.degrees(odd.spins()), [-25, -15, -5, 5, 15, 25])


def test_round_trip(cell_dir, tmp_path):
    c = rcell.load(cell_dir)
    out = tmp_path / "copy.yaml"
    c.save(out)
    c2 = rcell.load(out)
    assert c2.spec == c.spec
    np.testing.assert_allclose(c2.X_WO, c.X_WO, atol=1e-15)
    assert c2.to_yaml() == c.to_yaml()


def test_transform_chain_vectorised():
    rng = np.random.default_rng(1)
    X_WB = spatial.transl([0.3, -0.1, 0.2]) @ spatial.pose(spatial.rot_z(0.4))
    X_WO = spatial.transl([1.1, 0.2, 0.4]) @ spatial.pose(spatial.rot_x(0.2))
    X_FT = spatial.transl([0.0, 0.05, 0.2]) @ spatial.pose(spatial.rot_y(0.5))
    X_OK = spatial.transl([0.05, -0.02, 0.01]) @ spatial.pose(spatial.rot_z(0.3))
    X_KP = spatial.transl(rng.normal(size=(7, 3))) @ spatial.pose(spatial.rot_z(rng.normal(size=7)))
    X_BF = rcell.flange_targets(X_WB, X_WO, X_OK, X_KP, X_FT)
    assert X_BF.shape == (7, 4, 4)
    for i in range(7):  # the chain closes: X_WB @ X_BF @ X_FT == X_WO @ X_OK @ X_KP
        np.testing.assert_allclose(X_WB @ X_BF[i] @ X_FT, X_WO @ X_OK @ X_KP[i], atol=1e-14)


def test_process_offset_standoff_along_minus_z():
    X = rcell.process_offset(tilt=0.0, lead=0.0, standoff=0.01)
    np.testing.assert_allclose(X[:3, 3], [0, 0, -0.01])
    X = rcell.process_offset(lead=math.radians(90), standoff=0.01)
    np.testing.assert_allclose(X[:3, 3], [-0.01, 0, 0], atol=1e-15)


def _bad(cell_dir, old, new):
    text = CELL.replace(old, new, 1)
    assert text != CELL
    cell_dir.write_text(text)
    with pytest.raises(InputError) as ei:
        rcell.load(cell_dir)
    return str(ei.value)


def test_unknown_key_names_key_and_line(cell_dir):
    msg = _bad(cell_dir, "  mass: 2.5", "  mass: 2.5\n  colour: red")
    assert "tool.colour" in msg and "line 11" in msg and "unknown key" in msg


def test_wrong_unit(cell_dir):
    msg = _bad(cell_dir, '"0.25 m"', '"0.25 kg"')
    assert "tool.tcp.xyz[2]" in msg and "line 9" in msg and "not a length unit" in msg


def test_missing_file(cell_dir):
    msg = _bad(cell_dir, "file: part.step", "file: nothere.step")
    assert "workpiece.file" in msg and "line 16" in msg and "nothere.step" in msg


def test_nan_tool(cell_dir):
    msg = _bad(cell_dir, "mass: 2.5", "mass: .nan")
    assert "tool.mass" in msg and "line 10" in msg


def test_empty_selector(cell_dir):
    msg = _bad(cell_dir, "select: {edges: [3, 4]}", "select: {edges: []}")
    assert "paths[0].select" in msg and "line 24" in msg and "empty" in msg


def test_missing_required_and_bad_yaml(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("robot:\n  base: {xyz: [0, 0, 0]}\n")
    with pytest.raises(InputError, match=r"line 1: key 'robot.id': required key is missing"):
        rcell.load(p)
    p.write_text("robot: [\n")
    with pytest.raises(InputError, match="not valid YAML"):
        rcell.load(p)
    with pytest.raises(InputError, match=r"cell file .*absent\.yaml does not exist"):
        rcell.load(tmp_path / "absent.yaml")


def test_bad_quaternion_and_rotation_twice(cell_dir):
    msg = _bad(cell_dir, "quat: [0.7071067811865476, 0, 0, 0.7071067811865476]", "quat: [1, 1, 0, 0]")
    assert "work_object.object_frame" in msg and "unit quaternion" in msg
    msg = _bad(cell_dir, "{xyz: [1000, 0, 500]}", "{xyz: [1000, 0, 500], rpy: [0, 0, 0], quat: [1, 0, 0, 0]}")
    assert "either rpy or quat" in msg


def test_cli_exit_code_2(cell_dir, capsys):
    from robsim.cli import app, main

    cell_dir.write_text(CELL.replace("  mass: 2.5", "  mass: 2.5\n  colour: red"))

    @app.command("check-cell-test", hidden=True)
    def _check(path: str) -> None:
        rcell.load(path)

    try:
        assert main(["check-cell-test", str(cell_dir)]) == 2
    finally:
        app.registered_commands.pop()
    err = capsys.readouterr().err
    assert "tool.colour" in err and "Traceback" not in err


def test_cell_chain_through_the_planner(cell_dir):
    """Cell poses -> TCP targets -> path plan: the robot's TCP lands on the path points in the world."""
    from robsim.motion import solve

    c = rcell.load(cell_dir)
    # 200 mm line in the workpiece frame, Z into the surface (down), X along travel
    n = 101
    R = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
    X_KP = spatial.pose(np.broadcast_to(R, (n, 3, 3)), np.stack([np.linspace(-0.1, 0.1, n), np.zeros(n), np.zeros(n)], 1))
    c.spec.tool.tcp = rcell.Frame(xyz=(0, 0, 200))
    c.spec.paths[0].standoff = 5.0
    X_BT = c.tcp_targets(0, X_KP)
    plan = solve.plan_path(c.robot, X_BT, X_FT=c.X_FT, spins=c.spec.paths[0].spins(), start=c.home)
    assert plan.ok, plan.report()
    X_WT = c.X_WC @ c.robot.fk(plan.q) @ c.X_FT
    # the TCP is 5 mm back along the tool axis from the path point, in the world
    X_WP = c.X_WO @ c.X_OK @ X_KP
    P_expected = X_WP[:, :3, 3] - 0.005 * X_WP[:, :3, 2]
    assert np.abs(X_WT[:, :3, 3] - P_expected).max() < 1e-9
    assert np.abs(X_WT[:, :3, 2] - X_WP[:, :3, 2]).max() < 1e-9
    np.testing.assert_allclose(c.flange_targets(0, X_KP), X_BT @ spatial.invert(c.X_FT), atol=1e-15)


def test_robot_id_and_home_are_checked(cell_dir):
    msg = _bad(cell_dir, "id: abb_irb2400_10", "id: abb_irb9999")
    assert "robot.id" in msg and "line 4" in msg
    msg = _bad(cell_dir, "home: [0, 0, 0, 0, 30, 0]", "home: [0, 0, 0, 30, 0]")
    assert "robot.home" in msg and "line 6" in msg and "6 joint values" in msg
    msg = _bad(cell_dir, "  - [0, -10, 10, 0, 45, 0]", "  - [0, -10, 10, 0, 45]")
    assert "safe_points[0]" in msg and "line 21" in msg


# ---- hostile cell files: bombs, sizes, encodings, bounds (exit 2 with the key and the line)

DEMO = Path(robsim.__file__).with_name("data") / "demo"
DEMO_CELL = (DEMO / "cell.yaml").read_text()


def _demo_cell(tmp_path, old="", new="", *, text=None):
    """The demo cell in ``tmp_path`` (its files by absolute name) with ``old`` replaced by ``new``."""
    body = DEMO_CELL if text is None else text
    for name in ("cover.step", "pedestal.stl", "table.stl"):
        body = body.replace(f"file: {name}", f"file: {DEMO / name}")
    if old:
        assert old in body, old
        body = body.replace(old, new, 1)
    p = tmp_path / "cell.yaml"
    p.write_text(body)
    return p


def _refused(p, pattern):
    with pytest.raises(InputError, match=pattern) as ei:
        rcell.load(p)
    msg = str(ei.value)
    assert msg.count(", line ") <= 1 and "\n" not in msg  # one location, one line
    return msg


def test_yaml_bombs_deep_nesting_and_duplicate_keys(tmp_path):
    p = tmp_path / "bomb.yaml"
    lol = 'version: 1\nrobot: {id: abb_irb2400_10}\nname: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n'
    prev = "a"
    for k in "bcdefghi":  # 8^9 = 134 million strings once expanded
        lol += f"{k}: &{k} [{', '.join([f'*{prev}'] * 8)}]\n"
        prev = k
    p.write_text(lol)
    _refused(p, r"bomb\.yaml, line 8: the file expands to more than 100000 values")
    p.write_text("version: 1\nrobot: &r {id: abb_irb2400_10, base: *r}\n")
    _refused(p, r"line 2: the alias \*r is inside the node it refers to")
    import yaml

    for loader in (yaml.SafeLoader, getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # both parsers
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(rcell.parse, "_yaml_loader", lambda loader=loader: loader)
            p.write_text("version: 1\nrobot: {id: abb_irb2400_10}\nname: " + "[" * 5000 + "]" * 5000 + "\n")
            _refused(p, r"line 3: (the YAML nests deeper than 32 levels|not valid YAML \(exceeded maximum nesting)")
    p.write_text("version: 1\nname: a\nrobot: {id: abb_irb2400_10}\nname: b\n")
    _refused(p, r"line 4: key 'name' is given twice in one mapping \(also on line 2\)")
    # anchors within the bounds are fine: a merge key shares path settings
    p = _demo_cell(tmp_path, "    step: 2\n    speed: 15", "    step: &weld 2\n    speed: 15")
    p.write_text(p.read_text().replace("    step: 2\n    speed: 10", "    step: *weld\n    speed: 10"))
    assert rcell.load(p).spec.paths[1].step == 2.0


def test_size_encoding_and_not_regular_cell_files(tmp_path):
    p = tmp_path / "big.yaml"
    with open(p, "w") as fh:
        fh.write(DEMO_CELL + "#" + "x" * 2_000_000 + "\n")
    _refused(p, r"big\.yaml: the cell file is larger than 1000000 bytes")
    p.write_bytes(DEMO_CELL.encode().replace(b"demo cover", b"demo \xff cover"))
    _refused(p, r"big\.yaml, line 4: the cell file is not UTF-8 text \(byte 0xff\)")
    (tmp_path / "folder.yaml").mkdir()
    _refused(tmp_path / "folder.yaml", r"cell file .*folder\.yaml is not a regular file \(it is a folder\)")
    os.mkfifo(tmp_path / "fifo.yaml")  # reading would block for ever
    _refused(tmp_path / "fifo.yaml", r"fifo\.yaml is not a regular file \(it is a FIFO\)")
    (tmp_path / "stl").mkdir()
    p = _demo_cell(tmp_path, f"file: {DEMO / 'table.stl'}", f"file: {tmp_path / 'stl'}")
    _refused(p, r"line 22: key 'fixtures\[1\]\.file': file .*stl is not a regular file \(it is a folder\)")


def test_joint_values_steps_and_samples_are_bounded(tmp_path):
    home = "home: [0, 0, 0, 0, 60, 0]"
    _refused(_demo_cell(tmp_path, home, "home: [1.0e+9, 0, 0, 0, 60, 0]"),
             r"line 8: key 'robot\.home\[0\]': 1e\+09 deg is out of range: it must be at most 100000 deg")
    _refused(_demo_cell(tmp_path, home, "home: [0, 0, 0, 0, 60, 1000]"),
             r"line 8: key 'robot\.home\[5\]': J6 = 1000 deg is outside the joint limits \[-400, 400\] deg")
    _refused(_demo_cell(tmp_path, "  - [0, 0, 0, 0, 60, 0]", "  - [1e300, 1e300, 1e300, 1e300, 1e300, 1e300]"),
             r"line 24: key 'safe_points\[0\]\[0\]': '1e300' is out of range: it must be at most 100000 deg")
    _refused(_demo_cell(tmp_path, "  - [0, 0, 0, 0, 60, 0]", "  - [0, 0, 0, 0, 60, 0, 0]"),
             r"key 'safe_points\[0\]': needs 6 joint values \(deg\), got 7")
    _refused(_demo_cell(tmp_path, "    tilt: 0\n", "    tilt: 0\n    spin_step: 1e-6\n"),
             r"line 31: key 'paths\[0\]\.spin_step': 1e-06 deg is out of range: it must be at least 0\.1 deg")
    _refused(_demo_cell(tmp_path, "    tilt: 0\n", "    tilt: 0\n    spin_step: 0.5\n"),
             r"key 'paths\[0\]\.spin_step': 0\.5 deg over the spin_range \[-180, 180\] deg gives 720 spin samples")
    for key, value, pattern in [("zone: 1\n", "zone: 5000\n", r"paths\[0\]\.zone': 5000 mm is out of range"),
                                ("lead: 10\n", "lead: 135\n", r"paths\[0\]\.lead': 135 deg is out of range"),
                                ("approach: 40\n", "approach: 1.0e+6\n", r"paths\[0\]\.approach': 1e\+06 mm"),
                                ("speed: 15\n", "speed: 1.0e+9\n", r"paths\[0\]\.speed': 1e\+09 mm/s is out of range"),
                                ("mass: 3.5\n", "mass: 1e5\n", r"tool\.mass': 100000 kg is out of range"),
                                ("{xyz: [0, 0, 400]}", "{xyz: [0, 0, 4.0e+9]}", r"robot\.base\.xyz\[2\]': 4e\+09 mm")]:
        _refused(_demo_cell(tmp_path, key, value), pattern)
    # within the bounds but faster than the robot: refused against its max_tcp_speed
    c = rcell.load(_demo_cell(tmp_path), check_files=False)
    vmax = c.robot.max_tcp_speed * 1000
    assert 1000 < vmax < 10_000
    _refused(_demo_cell(tmp_path, "speed: 15\n", f"speed: {vmax + 100:.0f}\n"),
             rf"line 29: key 'paths\[0\]\.speed': {vmax + 100:.0f} mm/s is above the maximum TCP speed of "
             rf"abb_irb2400_10, {vmax:.0f} mm/s")
    # a step that would sample the path into more points than the planner takes
    c = rcell.load(_demo_cell(tmp_path, "    step: 2\n    speed: 15", "    step: 0.01\n    speed: 15"))
    with pytest.raises(InputError, match=r"line 28: key 'paths\[0\]\.step': 0\.01 mm along this path gives 134850 "
                                         r"points, more than the planner takes"):
        c.tool_paths(0)


def test_fixtures_need_no_edges_and_their_errors_name_the_key(tmp_path):
    import trimesh

    trimesh.creation.icosphere(subdivisions=2, radius=50).export(tmp_path / "ball.stl")
    c = rcell.load(_demo_cell(tmp_path, f"file: {DEMO / 'table.stl'}", f"file: {tmp_path / 'ball.stl'}"))
    ball = c.fixture(1)
    assert ball.edges == [] and ball.mesh()[1].shape == (320, 3)
    from robsim.collision import CollisionWorld

    world = CollisionWorld.from_cell(c)
    assert world.obstacle_names == ["workpiece", "pedestal", "table"]
    assert len(world.obstacles[2].mesh[1]) == 320
    (tmp_path / "bad.stl").write_bytes(b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n")
    c = rcell.load(_demo_cell(tmp_path, f"file: {DEMO / 'table.stl'}", f"file: {tmp_path / 'bad.stl'}"))
    with pytest.raises(InputError, match=r"line 22: key 'fixtures\[1\]\.file': .*bad\.stl"):
        c.fixture(1)


def test_a_damaged_workpiece_needs_allow_partial_and_becomes_a_warning(tmp_path):
    text = (DEMO / "cover.step").read_text(encoding="latin-1")
    (tmp_path / "cover.step").write_text(text.replace("#553 = ADVANCED_FACE('',", "#553 = ADVANCED_FACE(#x,'',"),
                                         encoding="latin-1")
    p = _demo_cell(tmp_path, f"file: {DEMO / 'cover.step'}", f"file: {tmp_path / 'cover.step'}")
    c = rcell.load(p)
    with pytest.raises(InputError, match=r"line 18: key 'workpiece\.file': .*cover\.step is damaged: line 641: entity "
                                         r"#553 ADVANCED_FACE is malformed.*set workpiece\.allow_partial: true"):
        c.workpiece()
    p.write_text(p.read_text().replace("  placement: {xyz: [0, 0, 0]}\nfixtures",
                                       "  placement: {xyz: [0, 0, 0]}\n  allow_partial: true\nfixtures"))
    c = rcell.load(p)
    assert len(c.workpiece().faces) == 26
    head = f"workpiece.file: {tmp_path / 'cover.step'} was read without a damaged part: "
    assert c.warnings == [  # the entity left out, then the kernel's note that its shell lost a face
        head + "line 641: entity #553 ADVANCED_FACE is malformed: '#x' is not a number, string, #reference or .ENUM. "
               "(\"#553 = ADVANCED_FACE(#x,'',(#554,#674),#72,.T.);\")",
        head + "Face is not of FaceSurface Type; not mapped to TopoDS"]
