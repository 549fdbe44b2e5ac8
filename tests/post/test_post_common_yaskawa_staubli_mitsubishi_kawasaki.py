"""Properties shared by the Yaskawa, Stäubli, Mitsubishi and Kawasaki posts: sub-programs,
hostile names, determinism, the registry and notes for what a language cannot hold."""

from __future__ import annotations

import re

import numpy as np
import pytest

from post2_programs import FLAGS, assert_same_moves, io_sequence, reference_program
from robsim import post
from robsim import spatial as sp
from robsim.errors import InputError
from robsim.program import FINE, Call, MoveL, Program, Routine, SetDO, Speed, Target, Zone

LANGS = ["yaskawa", "staubli", "mitsubishi", "kawasaki"]
OPTS = {"yaskawa": {"pulses_per_degree": (1000.0,) * 6}}
HOSTILE = 'a"b\';c\nEND\r\n.END ]]> <x>'


def _with_subprogram(sub_name: str = "approach") -> Program:
    p = reference_program()
    q = np.radians([10, 20, 30, 0, -60, 0])

    def T(x: float) -> Target:
        return Target(sp.pose(sp.rot_x(np.pi), np.array([x, 0.0, 0.12])), q, dict(FLAGS))

    sub = Routine(sub_name, [MoveL(T(0.25), Speed(0.05), Zone(0.001), "Torch", "Table"),
                             SetDO(2, True), MoveL(T(0.26), Speed(0.05), FINE, "Torch", "Table")])
    ins = list(p.instructions)
    ins.insert(3, Call(sub_name))
    ins.insert(-1, Call(sub_name))
    return Program(p.name, ins, tools=p.tools, work_objects=p.work_objects, subprograms=[sub],
                   comments=p.comments, signals=p.signals)


@pytest.mark.parametrize("lang", LANGS)
def test_subprograms_read_back(lang: str) -> None:
    p = _with_subprogram()
    out = post.write(p, lang, **OPTS.get(lang, {}))
    r = post.read(dict(out), lang)
    assert len(r.subprograms) == 1 and sum(type(i) is Call for i in r.instructions) == 2
    assert_same_moves(p, r, joint_as_pose=True)
    assert io_sequence(r) == io_sequence(p)


def _renamed(name: str) -> Program:
    p = _with_subprogram(sub_name=name)
    p.name = name
    p.tools[0].name = name
    p.work_objects[0].name = name
    for ins in p.flat():
        if hasattr(ins, "tool"):
            ins.tool = name
            ins.wobj = name
    p.comments = [name]
    p.signals = {1: name}
    return p


@pytest.mark.parametrize("lang", LANGS)
def test_hostile_names_are_plain_identifiers(lang: str) -> None:
    """A name with quotes, newlines, ';', 'END', ']]>' changes no line of the program's structure:
    the text has the same lines, each starting with the same token, as with a plain name."""
    hostile = post.write(_renamed(HOSTILE), lang, **OPTS.get(lang, {}))
    plain = post.write(_renamed("plain"), lang, **OPTS.get(lang, {}))
    assert len(hostile) == len(plain)
    assert all("\n" not in k and '"' not in k and ";" not in k and "'" not in k for k in hostile)
    for th, tp in zip(hostile.values(), plain.values(), strict=True):
        lh, lp = th.splitlines(), tp.splitlines()
        assert len(lh) == len(lp)
        for a, b in zip(lh, lp, strict=True):
            ta, tb = re.split(r"[\s=(,\[]", a.strip())[0], re.split(r"[\s=(,\[]", b.strip())[0]
            assert ta == tb or "plain" in tb.lower(), (a, b)  # same statement, or a line that starts with a name
    assert any("written as" in n for n in hostile.notes)
    r = post.read(dict(hostile), lang)  # still a program RobSim reads
    assert_same_moves(_renamed("plain"), r, joint_as_pose=True)


@pytest.mark.parametrize("lang", LANGS)
def test_deterministic_and_notes(lang: str) -> None:
    a = post.write(reference_program(), lang, **OPTS.get(lang, {}))
    b = post.write(reference_program(), lang, **OPTS.get(lang, {}))
    assert dict(a) == dict(b) and a.notes == b.notes
    assert any("tool load" in n for n in a.notes)
    assert lang in post.names() and post.module(lang).NAME == lang


@pytest.mark.parametrize("lang", LANGS)
def test_unknown_option_and_missing_flags(lang: str) -> None:
    with pytest.raises(TypeError):
        post.write(reference_program(), lang, no_such_option=1)
    p = reference_program(flags={})
    opts = dict(OPTS.get(lang, {}))
    if lang in ("staubli", "kawasaki"):
        opts["joint_moves"] = "point" if lang == "staubli" else "trans"
    if lang != "kawasaki":  # kawasaki needs flags only for joint moves to transformation values
        with pytest.raises(InputError, match="configuration flags"):
            post.write(p, lang, **opts)


@pytest.mark.parametrize("lang", LANGS)
def test_read_program_writes_again(lang: str) -> None:
    """A program read back from text (no joint solutions, the language's own flags) is written again to
    the same moves: the posts use the flags the reader restored."""
    first = post.read(dict(post.write(reference_program(), lang, **OPTS.get(lang, {}))), lang)
    again = post.read(dict(post.write(first, lang, **OPTS.get(lang, {}))), lang)
    assert_same_moves(first, again)
    cart = [m for m in again.moves() if type(getattr(m, "target", None)) is Target]
    assert [m.target.config for m in cart] == [m.target.config for m in first.moves()
                                               if type(getattr(m, "target", None)) is Target]


@pytest.mark.parametrize("lang", LANGS)
def test_files_on_disk(lang: str, tmp_path) -> None:
    p = reference_program()
    paths = post.write_files(p, lang, tmp_path, **OPTS.get(lang, {}))
    assert paths and all(x.is_file() for x in paths)
    assert_same_moves(p, post.read_files(tmp_path, lang), joint_as_pose=True)
