"""Stäubli VAL3: golden application, read-back, configuration, VAL3-only statements, limits."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import _paths
from post2_programs import assert_same_moves, check_golden, io_sequence, line_program, reference_program
from robsim import post
from robsim.errors import InputError
from robsim.post import staubli
from robsim.program import MoveJ, MoveL

GOLDEN = _paths.GOLDEN / "staubli"
_NOT_VAL3 = re.compile(r"WAIT FOR|TIMEOUT\s*=|OUT\[|\bMOVE\b|:=|;\s*$", re.MULTILINE)


def _code(text: str) -> str:
    return text.split("<![CDATA[", 1)[1].split("]]>", 1)[0]


def test_golden_reference_program() -> None:
    check_golden(staubli.write(reference_program()), GOLDEN)


def test_files_are_xml_and_only_val3() -> None:
    out = staubli.write(reference_program())
    assert sorted(out) == ["WELD1/WELD1.dtx", "WELD1/WELD1.pjx", "WELD1/start.pgx", "WELD1/stop.pgx"]
    for k, v in out.items():
        ET.fromstring(v)  # well-formed
        if k.endswith(".pgx"):
            code = _code(v)
            assert not _NOT_VAL3.search(code), k
            assert code.strip().startswith("begin") and code.strip().endswith("end")
    code = _code(out["WELD1/start.pgx"])
    # I/O only after the queued motion has been reached
    assert "waitEndMove()\n  doTorch=true" in code and "waitEndMove()\n  doTorch=false" in code
    assert "nTraj=movec(pVia,pEnd,tTorch,mDesc[3])" in code
    dtx = out["WELD1/WELD1.dtx"]
    assert ('x="200.000" y="-100.000" z="100.000" rx="180.0000" ry="0.0000" rz="0.0000" shoulder="righty" '
            'elbow="epositive" wrist="wnegative" fatherId="fTable[0]"') in dtx
    assert 'blend="Cartesian" leave="1.000" reach="1.000"' in dtx and 'tmax="20.000"' in dtx


def test_read_back_equals_program() -> None:
    p = reference_program()
    r = post.read(staubli.write(p), "staubli")
    assert not r.planned and r.name == "WELD1"
    assert_same_moves(p, r, joint_as_pose=True)
    assert io_sequence(r) == io_sequence(p)
    assert r.signals == {1: "doTorch"}
    assert np.allclose(r.tools[0].X_FT, p.tools[0].X_FT, atol=1e-6)
    assert np.allclose(r.work_objects[0].X_BO, p.work_objects[0].X_BO, atol=1e-6)
    t = next(m.target for m in r.moves() if type(m) is MoveL)
    assert t.config == {"shoulder": "righty", "elbow": "epositive", "wrist": "wnegative"} and t.name == "p20"
    j = [m.target for m in r.moves() if type(m) is MoveJ][1]  # the joint move to p10: its joint solution
    assert j.name == "p10" and np.allclose(j.q, np.radians([10, 20, 30, 0, -60, 0]), atol=1e-6)


def test_configs_from_joints_and_flags() -> None:
    q = np.radians([[0, 0, 10, 0, 20, 0], [0, 0, -10, 0, -20, 0]])
    assert staubli.configs(q, np.array([[0, 0, 0], [1, 1, 1]])) == [("righty", "epositive", "wpositive"),
                                                                    ("lefty", "enegative", "wnegative")]
    p = line_program(3, flags={"shoulder_bit": 1, "elbow_bit": 1, "wrist_bit": 0})
    dtx = staubli.write(p, joint_moves="point")["LONG/LONG.dtx"]
    # the first joint move has no previous joints to take the nearest turn from: it stays a jointRx
    assert dtx.count('shoulder="lefty"') == 2 and 'name="pPoint"' in dtx
    assert 'name="jJoint" access="public" xsi:type="array" type="jointRx"' in dtx


def test_deterministic_split_and_names() -> None:
    p = line_program(25, name="my app; DROP\n<x>")
    a, b = staubli.write(p, max_moves=10), staubli.write(p, max_moves=10)
    assert dict(a) == dict(b)
    (app,) = {k.split("/")[0] for k in a}
    assert re.fullmatch(r"[A-Za-z][A-Za-z0-9_]{0,14}", app)
    parts = [k for k in a if k.endswith(".pgx") and not k.endswith(("start.pgx", "stop.pgx"))]
    assert len(parts) == 3
    assert _code(a[f"{app}/start.pgx"]).count("call ") == 3
    for v in a.values():
        ET.fromstring(v)
    assert_same_moves(p, staubli.read(a), joint_as_pose=True)
    assert any("split" in n for n in a.notes) and any("application" in n for n in a.notes)


def test_comment_cannot_close_cdata() -> None:
    p = reference_program()
    p.instructions[0].text = "x ]]> <Program> begin"
    out = staubli.write(p)
    ET.fromstring(out["WELD1/start.pgx"])
    assert "]]>" not in _code(out["WELD1/start.pgx"])


def test_bad_input() -> None:
    with pytest.raises(InputError, match="configuration flags"):
        staubli.write(line_program(2, flags={}))
    with pytest.raises(InputError, match="joint_moves"):
        staubli.write(reference_program(), joint_moves="auto")
    with pytest.raises(InputError, match="version"):
        staubli.write(reference_program(), version="7")
    out = dict(staubli.write(reference_program()))
    out["WELD1/start.pgx"] = out["WELD1/start.pgx"].replace("delay(0.500)", "WAIT FOR di5==true")
    with pytest.raises(InputError, match="does not read"):
        staubli.read(out)
    out["WELD1/WELD1.dtx"] = "<Database"
    with pytest.raises(InputError, match="well-formed"):
        staubli.read(out)
