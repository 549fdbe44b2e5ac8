"""Mitsubishi MELFA-BASIC: golden file, read-back, FL1/FL2, the arc (not a full circle), Base, limits."""

from __future__ import annotations

import re

import numpy as np
import pytest

import _paths
from post2_programs import assert_same_moves, check_golden, io_sequence, line_program, reference_program
from robsim import post
from robsim import spatial as sp
from robsim.errors import InputError
from robsim.post import mitsubishi
from robsim.program import Target

GOLDEN = _paths.GOLDEN / "mitsubishi"


def _steps(text: str) -> list[str]:
    return [ln.split(" ", 1)[1] for ln in text.split("\r\n") if re.match(r"\d+ ", ln)]


def test_golden_reference_program() -> None:
    check_golden(mitsubishi.write(reference_program()), GOLDEN)


def test_reference_constructs() -> None:
    text = mitsubishi.write(reference_program())["WELD1.prg"]
    steps = _steps(text)
    nums = [int(ln.split(" ")[0]) for ln in text.split("\r\n") if re.match(r"\d+ ", ln)]
    assert nums == list(range(1, len(nums) + 1)) and steps[-1] == "End"
    assert "Mvr P30,PVIA,PEND" in steps and not any(s.startswith("Mvc") for s in steps)
    assert "M_Out(1)=1" in steps and not any(s.startswith("OUT(") for s in steps)
    assert "Tool (0.000,0.000,250.000,0.0000,-30.0000,0.0000)" in steps
    # Base is the inverse of the work object: the robot base seen from Table
    assert "Base (0.000,800.000,-300.000,0.0000,0.0000,-90.0000)" in steps
    assert "P20=(200.000,-100.000,100.000,180.0000,0.0000,0.0000)(7,0)" in text.split("\r\n")
    assert "JHOME=(0.0000,-90.0000,90.0000,0.0000,0.0000,0.0000)" in text.split("\r\n")
    assert all(len(s) <= 127 for s in text.split("\r\n"))


def test_base_inverse_numbers() -> None:
    X_BO = reference_program().work_objects[0].X_BO
    v = np.array([0.0, 800.0, -300.0, 0.0, 0.0, -90.0])
    X_OB = sp.pose_from_vendor(v, "mitsubishi")
    assert np.allclose(X_OB @ X_BO, np.eye(4), atol=1e-12)


def test_read_back_equals_program() -> None:
    p = reference_program()
    r = post.read(mitsubishi.write(p), "mitsubishi")
    assert not r.planned and r.name == "WELD1"
    assert_same_moves(p, r)
    assert io_sequence(r) == io_sequence(p)
    assert np.allclose(r.tools[0].X_FT, p.tools[0].X_FT, atol=1e-6)
    assert np.allclose(r.work_objects[0].X_BO, p.work_objects[0].X_BO, atol=1e-6)
    t = next(m.target for m in r.moves() if type(getattr(m, "target", None)) is Target)
    assert t.config == {"fl1": 7, "fl2": 0}


def test_flags() -> None:
    q = np.radians([[0, 0, 90, 0, 90, 0], [0, 0, 90, 190, -10, -200], [0, 0, 0, 0, 5, 540]])
    f = mitsubishi.flags(q, np.array([[0, 0, 0], [1, 0, 1], [0, 1, 0]]))
    assert f[:, 0].tolist() == [7, 2, 5]
    # FL2: one nibble per axis, axis 1 lowest; J4 = 190 -> +1, J6 = -200 -> -1 (F), J6 = 540 -> 1 (540 = 180 + 360)
    assert f[1, 1] == (1 << 12) | (0xF << 20) and f[2, 1] == 1 << 20
    assert mitsubishi.turns(np.radians([180, 181, -179, -180])).tolist() == [0, 1, 0, -1]


def test_split_names_and_injection() -> None:
    p = line_program(30, name='cut "x"\nEnd')
    out = mitsubishi.write(p, max_moves=12)
    assert len(out) == 4
    main = next(k for k in out if not re.search(r"\d{3}\.prg$", k))
    assert re.fullmatch(r"[A-Z][A-Z0-9]{0,11}\.prg", main)
    steps = _steps(out[main])
    assert steps[-1] == "End" and sum(s.startswith('CallP "') for s in steps) == 3
    assert sum(s == "End" for s in steps) == 1
    assert_same_moves(p, mitsubishi.read(out))
    assert dict(out) == dict(mitsubishi.write(p, max_moves=12))


def test_bad_input() -> None:
    with pytest.raises(InputError, match="configuration flags"):
        mitsubishi.write(line_program(2, flags={}))
    with pytest.raises(InputError, match="override"):
        mitsubishi.write(reference_program(), override=0)
    out = dict(mitsubishi.write(reference_program()))
    out["WELD1.prg"] = out["WELD1.prg"].replace("Dly 0.50", "Mvc P30,PVIA,PEND")
    with pytest.raises(InputError, match="does not read"):
        mitsubishi.read(out)
