"""robsim.cell.yamledit: the round-trip editor on its own (it knows YAML and poses only)."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

from robsim import spatial
from robsim.cell import yamledit
from robsim.errors import InputError

SRC = Path(yamledit.__file__)


def test_the_editor_imports_nothing_of_calibration() -> None:
    """It lives beside the cell-file code and knows YAML and poses only."""
    tree = ast.parse(SRC.read_text())
    mods = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)} | {
        a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    assert not [m for m in mods if m and m.startswith("robsim.calibrate")]
    assert {m for m in mods if m and m.startswith("robsim")} == {"robsim", "robsim._io", "robsim.errors"}


def test_the_old_calibrate_path_still_imports_the_editor() -> None:
    from robsim.calibrate import yamledit as old

    assert old.__all__ and all(getattr(old, n) is getattr(yamledit, n) for n in old.__all__)
    assert len(old.__all__) == 9


def test_replace_append_and_record_keep_every_other_byte() -> None:
    text = ("# shop cell\r\ntool:\r\n  name: torch   # the torch\r\n  tcp: [1, 2,\r\n        3]  # mm\r\n"
            "paths:\r\n  - {name: rim}\r\n")
    new = yamledit.update_yaml_value(text, "tool.tcp", [4.5, 0.0, 1e-05], record="calibrated tool.tcp")
    assert new == ("# shop cell\r\ntool:\r\n  name: torch   # the torch\r\n  # calibrated tool.tcp\r\n"
                   "  tcp: [4.5, 0.0, 0.00001]  # mm\r\npaths:\r\n  - {name: rim}\r\n")
    added = yamledit.update_yaml_value(new, "tool.mass", 2.5)
    assert added == new.replace("  # mm\r\n", "  # mm\r\n  mass: 2.5\r\n")
    assert yamledit.yaml_value(added, "tool.mass") == 2.5 and yamledit.yaml_value(added, "tool.com") is None
    with pytest.raises(InputError, match=r"^the YAML text has no key 'robot'\.$"):
        yamledit.update_yaml_value(text, "robot.base", [0, 0, 0])


def test_insert_comment_is_printable_and_indented() -> None:
    text = "work_object:\n  user_frame: {xyz: [1, 2, 3]}\n"
    out = yamledit.insert_comment(text, "work_object.user_frame", "from a.csv\x1b[31m\u2028, RMS 0.1 mm")
    assert out == "work_object:\n  # from a.csv?[31m?, RMS 0.1 mm\n  user_frame: {xyz: [1, 2, 3]}\n"


def test_pose_value_like_keeps_the_old_shape() -> None:
    X = spatial.pose(spatial.matrix_from_rpy(np.radians([0.0, 0.0, 90.0])), [0.1, 0.2, 0.3])
    assert yamledit.pose_value_like([0, 0, 0, 0, 0, 0], X) == [100.0, 200.0, 300.0, 0.0, 0.0, 90.0]
    assert yamledit.pose_value_like({"xyz": [0, 0, 0], "note": "n"}, X) == {"xyz": [100.0, 200.0, 300.0], "note": "n",
                                                                           "rpy": [0.0, 0.0, 90.0]}
    assert yamledit.pose_value_like([0, 0, 0], X, position_only=True) == [100.0, 200.0, 300.0]
