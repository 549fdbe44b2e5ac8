"""robsim.calibrate.measurements: the angle-set columns and the pendant flange come from the
converters and the robot, not from brand names in calibrate."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from _structure import breaches_in
from robsim import calibrate as cal
from robsim import robots, spatial
from robsim.errors import InputError


def test_angle_columns_follow_spatial_angle_sets() -> None:
    cols = cal.angle_columns()
    # every set, in the order errors list them, by its vendor's name (which ANGLE_SETS takes as well)
    assert list(cols) == [n if n == "rpy_deg" else n.partition("_")[0] for n in spatial.ANGLE_SETS]
    assert all(name in spatial.ANGLE_SETS for name in cols)
    assert cols == {"kuka": ("a", "b", "c"), "fanuc": ("w", "p", "r"), "yaskawa": ("rx", "ry", "rz"),
                    "mitsubishi": ("a", "b", "c"), "staubli": ("rx", "ry", "rz"), "kawasaki": ("o", "a", "t"),
                    "rpy_deg": ("roll", "pitch", "yaw")}


def test_native_flange_is_the_robots_own_else_the_pendants_convention() -> None:
    kuka, abb = robots.load("kuka_kr16_2"), robots.load("abb_irb2400_10")
    X_FN = spatial.pose(spatial.rot_y(-math.pi / 2))  # KUKA $FLANGE: x out of the flange
    np.testing.assert_allclose(cal.native_flange("kuka"), X_FN, atol=1e-15)
    np.testing.assert_array_equal(cal.native_flange("kuka", kuka), kuka.X_FN)
    np.testing.assert_allclose(cal.native_flange("kuka", abb), X_FN, atol=1e-15)  # another maker's robot: the pendant's
    for brand in ("fanuc", "abb", "rpy_deg", None, "bogus"):
        np.testing.assert_array_equal(cal.native_flange(brand), np.eye(4))
    assert cal.native_flange("kuka") is not cal.native_flange("kuka")  # a copy each time


def test_kuka_pendant_poses_become_tool0_through_the_robots_flange(tmp_path: Path) -> None:
    kuka = robots.load("kuka_kr16_2")
    X_BF = spatial.pose(spatial.matrix_from_rpy(np.radians([[10.0, -20.0, 30.0], [0.0, 45.0, 90.0]])),
                        [[0.8, 0.1, 0.9], [0.7, -0.2, 1.1]])
    V = spatial.vendor_from_pose(X_BF @ kuka.X_FN, "kuka")  # what the KUKA pendant shows: $FLANGE poses
    path = tmp_path / "poses.csv"
    path.write_text("x,y,z,a,b,c\n" + "\n".join(",".join(f"{v:.9f}" for v in row) for row in V) + "\n")
    m = cal.read_measurements(path, robot=kuka)  # a, b, c: KUKA or MELFA, settled by the robot's brand
    assert m.kind == "poses" and m.angle_set == "kuka"
    np.testing.assert_allclose(m.X_BF, X_BF, atol=1e-9)
    with pytest.raises(InputError, match="fit the angle sets kuka and mitsubishi"):
        cal.read_measurements(path)


def test_calibrate_meets_the_structure_rules() -> None:
    """No file over 700 lines, no function over 100, no language name as a literal."""
    assert breaches_in("src/robsim/calibrate") == []
