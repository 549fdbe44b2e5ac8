"""Kawasaki AS: golden file, read-back, precision points and configuration commands, limits."""

from __future__ import annotations

import re

import numpy as np
import pytest

import _paths
from post2_programs import assert_same_moves, check_golden, io_sequence, line_program, reference_program
from robsim import post
from robsim.errors import InputError
from robsim.post import kawasaki
from robsim.program import JointTarget, MoveJ, Target

GOLDEN = _paths.GOLDEN / "kawasaki"


def _lines(out: dict[str, str]) -> list[str]:
    (text,) = out.values()
    return [ln.strip() for ln in text.split("\r\n")]


def test_golden_reference_program() -> None:
    check_golden(kawasaki.write(reference_program()), GOLDEN)


def test_reference_constructs() -> None:
    lines = _lines(kawasaki.write(reference_program()))
    assert lines[0] == ".PROGRAM weld1()" and ".TRANS" in lines and ".JOINTS" in lines
    assert "BASE TRANS(800.000,0.000,300.000,90.0000,0.0000,0.0000)" in lines
    assert "TOOL TRANS(0.000,0.000,250.000,180.0000,30.0000,180.0000)" in lines  # = roty(-30), §0 table
    i = lines.index("C1MOVE pvia")
    assert lines[i + 1] == "C2MOVE pend"
    assert "SIGNAL 1" in lines and "SIGNAL -1" in lines and "TWAIT 0.500" in lines
    assert "JMOVE #p10" in lines and "#p10 10.0000 20.0000 30.0000 0.0000 -60.0000 0.0000" in lines
    assert "SPEED 20.00 MM/S ALWAYS" in lines and "ACCURACY 1.000 ALWAYS" in lines


def test_read_back_equals_program() -> None:
    p = reference_program()
    r = post.read(kawasaki.write(p), "kawasaki")
    assert not r.planned and r.name == "weld1"
    assert_same_moves(p, r, joint_as_pose=True)
    assert io_sequence(r) == io_sequence(p)
    assert np.allclose(r.tools[0].X_FT, p.tools[0].X_FT, atol=1e-6)
    assert np.allclose(r.work_objects[0].X_BO, p.work_objects[0].X_BO, atol=1e-6)
    j = [m.target for m in r.moves() if type(m) is MoveJ]
    assert isinstance(j[1], JointTarget) and np.allclose(j[1].q, np.radians([10, 20, 30, 0, -60, 0]), atol=1e-6)


def test_configuration_commands() -> None:
    p = reference_program(flags={"shoulder_bit": 1, "elbow_bit": 1, "wrist_bit": 1})
    out = kawasaki.write(p, joint_moves="trans")
    lines = _lines(out)
    i = lines.index("JMOVE p10")
    assert lines[i - 3:i] == ["LEFTY", "BELOW", "DWRIST"]
    r = kawasaki.read(out)
    assert_same_moves(p, r)
    t = [m.target for m in r.moves() if type(m) is MoveJ][1]
    assert isinstance(t, Target) and t.config == {"shoulder": "LEFTY", "elbow": "BELOW", "wrist": "DWRIST"}


def test_split_names_and_injection() -> None:
    p = line_program(25, name="Weld\n.END\nHALT")
    out = kawasaki.write(p, max_moves=10)
    lines = _lines(out)
    progs = [ln for ln in lines if ln.startswith(".PROGRAM")]
    assert len(progs) == 4 and all(re.fullmatch(r"\.PROGRAM [a-z][a-z0-9_]{0,14}\(\)", x) for x in progs)
    assert "HALT" not in lines
    assert_same_moves(p, kawasaki.read(out), joint_as_pose=True)
    assert dict(out) == dict(kawasaki.write(p, max_moves=10))


def test_bad_input() -> None:
    with pytest.raises(InputError, match="configuration flags"):
        kawasaki.write(line_program(2, flags={}), joint_moves="trans")
    with pytest.raises(InputError, match="joint_moves"):
        kawasaki.write(reference_program(), joint_moves="auto")
    out = kawasaki.write(reference_program())
    (k,) = out
    with pytest.raises(InputError, match="does not read"):
        kawasaki.read({k: out[k].replace("TWAIT 0.500", "HOME")})
