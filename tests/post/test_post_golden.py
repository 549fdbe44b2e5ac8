"""Golden files: the section 0 reference program in every language of this module, byte for byte.

Regenerate after a reviewed change with ``ROBSIM_UPDATE_GOLDEN=1 pytest tests/post/test_post_golden.py`` (``_golden``).
Each ``tests/golden/<lang>/README.md`` names the manual section behind every construct.
"""

from __future__ import annotations

import numpy as np
import pytest

from _golden import GOLDEN, check_golden
from post_fixtures import reference_program
from robsim import post
from robsim.program import JointTarget, MoveC, Program

LANGS = ["abb", "kuka", "fanuc", "ur", "gcode"]


def _files(lang: str) -> dict[str, str]:
    return dict(post.write(reference_program(joint_home=lang != "gcode"), lang))


@pytest.mark.parametrize("lang", LANGS)
def test_golden(lang: str) -> None:
    assert (GOLDEN / lang / "README.md").is_file()
    check_golden({name: text.encode("utf-8") for name, text in _files(lang).items()}, GOLDEN / lang)


def _points(p: Program) -> list[tuple[str, np.ndarray]]:
    """(move kind, pose in the base (4, 4) or joints (n,)) of every target, vias included, in order."""
    out = []
    for m in p.moves():
        wobj = p.work_object(m.wobj)
        for t in ([m.via, m.end] if type(m) is MoveC else [m.target]):
            if type(t) is JointTarget:
                out.append((type(m).__name__, np.asarray(t.q)))
            else:
                out.append((type(m).__name__, t.X if wobj is None else wobj.X_BO @ t.X))
    return out


@pytest.mark.parametrize("lang", LANGS)
def test_golden_reads_back_to_the_same_text(lang: str) -> None:
    """Reading the golden files and writing them again gives the same numbers (text may rename)."""
    d = GOLDEN / lang
    files = {p.name: p.read_text(encoding="utf-8") for p in d.iterdir() if p.name != "README.md"}
    prog = post.read(files, lang)
    again = post.read(dict(post.write(prog, lang)), lang)
    a, b = _points(prog), _points(again)
    assert len(a) == len(b) == sum(1 for _ in reference_program(joint_home=lang != "gcode").moves()) + 1  # + the via
    assert [k for k, _ in a] == [k for k, _ in b]
    # the same written numbers: at most one unit of the last digit (0.001 mm, 1e-6 of a rotation element)
    assert max(float(np.abs(x - y).max()) for (_, x), (_, y) in zip(a, b, strict=True)) < 1e-6
