"""Yaskawa INFORM (.JBI): golden file, read-back, configuration flags, limits and bad input."""

from __future__ import annotations

import re

import numpy as np
import pytest

import _paths
from post2_programs import assert_same_moves, check_golden, io_sequence, line_program, reference_program
from robsim import post
from robsim.errors import InputError
from robsim.post import yaskawa
from robsim.program import JointTarget, MoveJ, Program, Speed, Target, Tool

GOLDEN = _paths.GOLDEN / "yaskawa"
PPD = (1000.0, 1000.0, 1000.0, 500.0, 500.0, 250.0)
"""Placeholder pulses per degree for the golden file (not a real robot's numbers)."""


def test_golden_reference_program() -> None:
    out = yaskawa.write(reference_program(), pulses_per_degree=PPD, date="2026/12/12 12:00")
    check_golden(out, GOLDEN)


def test_reference_constructs() -> None:
    text = yaskawa.write(reference_program(), pulses_per_degree=PPD)["WELD1.JBI"]
    lines = text.split("\r\n")
    assert lines[:4] == ["/JOB", "//NAME WELD1", "//POS", "///NPOS 7,0,0,0,0,0"]
    # home (0,-90,90,0,0,0) deg in pulses; RCONF 24 fields; angles with 4 decimals
    assert "C00000=0,-90000,90000,0,0,0" in lines
    assert "///RCONF 1,0,0,0,0,0" + ",0" * 18 in lines
    assert "C00002=200.000,-100.000,100.000,180.0000,0.0000,0.0000" in lines
    # circle: the start point again, then via and end
    i = lines.index("MOVL C00003 V=20.0 PL=1")
    assert lines[i + 1:i + 4] == ["MOVC C00003 V=20.0", "MOVC C00004 V=20.0", "MOVC C00005 V=20.0 PL=1"]
    assert "DOUT OT#(1) ON" in lines and "TIMER T=0.50" in lines and lines[-2] == "END"
    assert "///ATTR SC,RW,RJ" in lines and "///FRAME USER 1" in lines


def test_deterministic_and_registered() -> None:
    a = post.write(reference_program(), "yaskawa", pulses_per_degree=PPD)
    b = post.write(reference_program(), "yaskawa", pulses_per_degree=PPD)
    assert dict(a) == dict(b)
    assert post.module("yaskawa") is yaskawa


def test_read_back_equals_program() -> None:
    p = reference_program()
    out = yaskawa.write(p, pulses_per_degree=PPD)
    r = post.read(out, "yaskawa")
    assert not r.planned and r.name == "WELD1"
    assert_same_moves(p, r, q_rad=np.radians(1 / 250))  # pulses: 1/ppd deg resolution
    assert io_sequence(r) == io_sequence(p)
    assert [t.name for t in r.tools] == ["Torch"] and [w.name for w in r.work_objects] == ["Table"]
    assert np.allclose(r.tools[0].X_FT, p.tools[0].X_FT, atol=1e-6)
    assert np.allclose(r.work_objects[0].X_BU, p.work_objects[0].X_BO, atol=1e-6)
    first = next(r.moves())
    assert isinstance(first.target, JointTarget)
    cart = [m.target for m in r.moves() if type(getattr(m, "target", None)) is Target]
    assert cart[0].config == {"rconf": (1, 0, 0, 0, 0, 0)}


def test_rconf_flags() -> None:
    q = np.radians([[0, 0, 0, 0, -90, 0],        # home pose, B < 0: No-flip
                    [0, 0, 0, 0, 30, 0],         # B > 0: Flip
                    [-200, 0, 0, 190, 10, -185]])  # S, R, T beyond 180
    bits = np.array([[0, 0, 0], [1, 0, 1], [0, 1, 0]])  # shoulder, elbow, wrist as robot.config gives them
    rc = yaskawa.rconf(q, bits)
    assert rc.tolist() == [[1, 0, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0], [1, 1, 0, 1, 1, 1]]


def test_j6_beyond_180_and_flags_from_targets() -> None:
    n = 4
    q = np.tile(np.radians([0, 10, 20, 30, 40, 200]), (n, 1))
    p = line_program(n, q=q, flags={"shoulder_bit": 1, "elbow_bit": 1, "wrist_bit": 0})
    text = yaskawa.write(p)["LONG.JBI"]
    assert "///RCONF 1,1,1,0,1,0" + ",0" * 18 in text
    assert "///ATTR SC,RW,RJ" in text


def test_nx100_limits_and_name_rules() -> None:
    p = reference_program(name='we"ld;\nCALL JOB:X')
    out = yaskawa.write(p, pulses_per_degree=PPD, controller="NX100")
    (fname,) = out
    job = fname[:-4]
    assert re.fullmatch(r"[A-Z][A-Z0-9_]{0,7}", job)
    text = out[fname]
    assert "///RCONF 1,0,0,0,0,0\r\n" in text  # 6 fields on the NX100
    assert not any(ln.startswith("CALL") for ln in text.split("\r\n"))
    assert any("job name" in n for n in out.notes)


def test_long_job_is_split_and_reads_back() -> None:
    p = line_program(60)
    out = yaskawa.write(p, max_lines=25)
    assert len(out) == 4  # main job + 3 parts
    main = out["LONG.JBI"]
    assert main.count("CALL JOB:") == 3 and "MOVL" not in main
    r = yaskawa.read(out)
    assert_same_moves(p, r)
    assert any("split" in n for n in out.notes)


def test_pl_levels_and_speed_units() -> None:
    p = line_program(3)
    text = yaskawa.write(p, pl_radius_mm=(0.5, 1, 3, 6, 12, 25, 50, 100), speed_unit="cm/min")["LONG.JBI"]
    assert "MOVL C00001 V=1500.0 PL=3" in text  # 0.25 m/s = 1500 cm/min; 2 mm blend -> PL3 (3 mm)


def test_cartesian_as_pulses() -> None:
    p = line_program(3)
    text = yaskawa.write(p, cartesian="pulse", pulses_per_degree=PPD)["LONG.JBI"]
    assert "///RECTAN" not in text and "///ATTR SC,RW\r\n" in text
    assert "C00001=10000,20000,30000,20000,-25000,15000" in text


def test_bad_input() -> None:
    p = reference_program()
    with pytest.raises(InputError, match="pulses per degree"):
        yaskawa.write(p)
    with pytest.raises(InputError, match="pulses_per_degree"):
        yaskawa.write(p, pulses_per_degree=(1, 2, 3))
    with pytest.raises(InputError, match="controller"):
        yaskawa.write(p, pulses_per_degree=PPD, controller="XRC9")
    with pytest.raises(InputError, match="configuration flags"):
        yaskawa.write(line_program(2, flags={}))
    with pytest.raises(InputError):
        Program("x", [MoveJ(JointTarget(np.zeros(6)), Speed(float("nan")), None, "t")], tools=[Tool("t")])
    with pytest.raises(InputError, match="no .JBI"):
        yaskawa.read({"a.txt": ""})
    bad = dict(yaskawa.write(p, pulses_per_degree=PPD))
    bad["WELD1.JBI"] = bad["WELD1.JBI"].replace("TIMER T=0.50", "SPEED 12")
    with pytest.raises(InputError, match="does not read"):
        yaskawa.read(bad)


def test_cm_per_min_reads_back() -> None:
    p = line_program(3)
    out = yaskawa.write(p, speed_unit="cm/min")
    assert "'UNIT V=cm/min" in out["LONG.JBI"]
    assert_same_moves(p, yaskawa.read(out))
