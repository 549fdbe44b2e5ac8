"""The transform chain with a placed workpiece (issue 13, one frame alphabet): ToolPath.X_KP is in the
workpiece frame K, flange_targets takes the placement X_OK, and the old mistake (the path passed as
if it were in the work object O) warns instead of giving wrong targets silently."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

import robsim
from robsim import cell as rcell
from robsim.errors import InputError

DEMO = Path(robsim.__file__).with_name("data") / "demo"


def _rot(axis: int, deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R = np.eye(3)
    R[i, i] = R[j, j] = c
    R[i, j], R[j, i] = -s, s
    return R


def _hand(xyz_mm=(0.0, 0.0, 0.0), rpy_deg=(0.0, 0.0, 0.0)) -> np.ndarray:
    """A cell-file pose built by hand: R = Rz(yaw) Ry(pitch) Rx(roll), t in mm -> m."""
    X = np.eye(4)
    X[:3, :3] = _rot(2, rpy_deg[2]) @ _rot(1, rpy_deg[1]) @ _rot(0, rpy_deg[0])
    X[:3, 3] = np.asarray(xyz_mm, dtype=float) / 1000.0
    return X


def _inv(X: np.ndarray) -> np.ndarray:
    Y = np.eye(4)
    Y[:3, :3] = X[:3, :3].T
    Y[:3, 3] = -X[:3, :3].T @ X[:3, 3]
    return Y


def test_flange_targets_by_hand_numbers():
    """Work object at (1000, 0, 500) mm, workpiece placed 100 mm along x, 50 mm along y and turned
    90 deg about z, a path point 10 mm along the workpiece's x, the TCP 200 mm out of the flange:
    the flange is at (1.1, 0.06, 0.3) m turned 90 deg about z. The four-pose form, fed the path as
    if it were in the work object, warns and misses by the placement (0.1 m and 0.05 m)."""
    X_WB, X_WO, X_FT = np.eye(4), _hand((1000, 0, 500)), _hand((0, 0, 200))
    X_OK = _hand((100, 50, 0), (0, 0, 90))
    X_KP = _hand((10, 0, 0))[None]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the honest call warns about nothing
        X_BF = rcell.flange_targets(X_WB, X_WO, X_OK, X_KP, X_FT)
    assert X_BF.shape == (1, 4, 4)
    np.testing.assert_allclose(X_BF[0, :3, 3], [1.1, 0.06, 0.3], atol=1e-15)
    np.testing.assert_allclose(X_BF[0, :3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    with pytest.warns(DeprecationWarning, match=r"flange_targets\(X_WB, X_WO, X_OK, X_KP, X_FT\)"):
        old = rcell.flange_targets(X_WB, X_WO, X_KP, X_FT)
    np.testing.assert_allclose(old[0, :3, 3], [1.01, 0.0, 0.3], atol=1e-15)  # the placement is missing
    with pytest.raises(InputError, match="X_OK must have shape"):
        rcell.flange_targets(X_WB, X_WO, np.eye(3), X_KP, X_FT)


PLACED = f"""\
version: 1
name: placed workpiece
robot: {{id: fanuc_m20id25, base: {{xyz: [200, -100, 400], rpy: [0, 0, 30]}}}}
tool: {{name: torch, tcp: {{xyz: [95, 0, 380], rpy: [0, 25, 0]}}}}
work_object:
  user_frame: {{xyz: [1050, 0, 700], rpy: [0, 0, 15]}}
  object_frame: {{xyz: [20, 10, 0], rpy: [0, 0, -5]}}
workpiece:
  file: {DEMO / "cover.step"}
  placement: {{xyz: [40, -30, 12], rpy: [3, -2, 50]}}
paths:
  - {{name: rim, select: {{face_loop: {{face: 4, loop: outer}}}}, step: 20}}
  - {{name: rim2, select: {{face_loop: {{face: 4, loop: outer}}}}, step: 20, tilt: 20, lead: -10, standoff: 7}}
"""


@pytest.fixture(scope="module")
def placed():
    """The demo cover plate placed off the object frame's origin, and its rim path (161 points)."""
    c = rcell.loads(PLACED, check_files=False)
    (tp,) = c.tool_paths(0)
    return c, tp


def test_placed_workpiece_targets_equal_the_hand_built_product(placed):
    """A FANUC (World 425 mm above its mounting face) on a turned pedestal, a turned user and object
    frame and a placed, turned workpiece: Cell.flange_targets and flange_targets(X_WC, X_WO, X_OK,
    tp.X_KP, X_FT) equal the product built by hand from the file's numbers, point by point."""
    c, tp = placed
    assert len(tp) == 161
    X_WB = _hand((200, -100, 400), (0, 0, 30))
    X_WC = X_WB @ _hand((0, 0, 425))  # FANUC World on J1 at the J2 height, c1 = 425 mm
    X_WO = _hand((1050, 0, 700), (0, 0, 15)) @ _hand((20, 10, 0), (0, 0, -5))
    X_OK = _hand((40, -30, 12), (3, -2, 50))
    X_FT = _hand((95, 0, 380), (0, 25, 0))
    hand = _inv(X_WC) @ X_WO @ X_OK @ tp.X_KP @ _inv(X_FT)
    for got, want in ((c.X_WC, X_WC), (c.X_WO, X_WO), (c.X_OK, X_OK), (c.X_FT, X_FT), (c.X_WK, X_WO @ X_OK)):
        np.testing.assert_allclose(got, want, atol=1e-12)
    np.testing.assert_allclose(c.flange_targets(0, tp.X_KP), hand, atol=1e-12)
    np.testing.assert_allclose(rcell.flange_targets(c.X_WC, c.X_WO, c.X_OK, tp.X_KP, c.X_FT), hand, atol=1e-12)
    # the path's tilt (about X), lead (about Y) and standoff (back along Z) come after the point
    X_PT = _hand((0, 0, 0), (0, -10, 0)) @ _hand((0, 0, 0), (20, 0, 0)) @ _hand((0, 0, -7))
    np.testing.assert_allclose(c.tcp_targets(1, tp.X_KP), _inv(X_WC) @ X_WO @ X_OK @ tp.X_KP @ X_PT, atol=1e-12)


def test_the_path_passed_as_if_in_the_work_object_is_loud(placed):
    """The mistake of issue 13: tp.X_OP handed to the four-pose flange_targets with a placed
    workpiece. Both steps warn (an error under -W error), and the warnings name the honest call;
    the result it gives is off by the placement (100 to 302 mm here), which is why it warns."""
    c, tp = placed
    right = c.flange_targets(0, tp.X_KP)
    with pytest.warns(DeprecationWarning) as record:
        X_OP = tp.X_OP
        wrong = rcell.flange_targets(c.X_WC, c.X_WO, X_OP, c.X_FT)
    said = [str(w.message) for w in record]
    assert len(said) == 2
    assert "ToolPath.X_OP is deprecated" in said[0] and "ToolPath.X_KP" in said[0]
    assert "flange_targets(X_WB, X_WO, X_OK, X_KP, X_FT)" in said[1]
    assert all(w.filename == __file__ for w in record)  # the warnings point at the caller's line
    assert X_OP is tp.X_KP  # the deprecated name is the same array, as before issue 13
    miss = np.linalg.norm(wrong[:, :3, 3] - right[:, :3, 3], axis=1)
    assert 0.100 < miss.min() and miss.max() < 0.302
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(DeprecationWarning):
            _ = tp.X_OP
        np.testing.assert_array_equal(c.flange_targets(0, tp.X_KP), right)  # the honest call stays quiet


def test_every_name_of_the_old_module_stays_importable():
    """robsim.cell was one module before issue 13; every public name it had is still there."""
    old = ["Angle", "Cell", "CellFile", "FixtureSpec", "Frame", "Joint", "Length", "MAX_CELL_BYTES", "MAX_DEPTH",
           "MAX_FIXTURES", "MAX_JOINT", "MAX_JOINTS", "MAX_MASS", "MAX_NAME", "MAX_OFFSET", "MAX_PATHS",
           "MAX_PATH_NAME", "MAX_PATH_POINTS", "MAX_PATH_SAMPLES", "MAX_POSITION", "MAX_SAFE_POINTS", "MAX_SPEED",
           "MAX_SPIN_SAMPLES", "MAX_VALUES", "MAX_ZONE", "MarginsSpec", "Mass", "Name", "PathSpec", "Position",
           "RobotSpec", "Rotation", "Speed", "ToolSpec", "WorkObjectSpec", "WorkpieceSpec", "flange_targets", "load",
           "loads", "process_offset", "set_dotted", "spin_samples", "write_bytes_atomic", "write_text_atomic"]
    missing = [n for n in old if not hasattr(rcell, n)]
    assert missing == []
    assert rcell.MAX_PATH_SAMPLES == 500_000 and rcell.Cell.__module__ == "robsim.cell.cell"
