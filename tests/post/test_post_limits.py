"""Each post checks its digital I/O numbers against the limits its LANGUAGE declares
(robsim.post._language.Limits): the first and the last number write, one past either is an
InputError that names the range."""

from __future__ import annotations

import re

import pytest

from post_fixtures import reference_program
from robsim import post
from robsim.errors import InputError
from robsim.program import SetDO, WaitDI

_RANGES = [(lang.name, kind, rng) for lang in post.languages()
           for kind, rng in (("outputs", lang.limits.outputs), ("inputs", lang.limits.inputs)) if rng is not None]


def _with_port(kind: str, port: int) -> object:
    p = reference_program()
    k = next(i for i, ins in enumerate(p.instructions) if isinstance(ins, SetDO))
    p.instructions[k] = SetDO(port, True) if kind == "outputs" else WaitDI(port, True)
    return p


def test_the_nine_languages_declare_their_io_numbers() -> None:
    assert sorted((n, k) for n, k, _ in _RANGES) == [
        ("fanuc", "inputs"), ("fanuc", "outputs"), ("kawasaki", "inputs"), ("kuka", "inputs"), ("kuka", "outputs"),
        ("ur", "inputs"), ("ur", "outputs")]


@pytest.mark.parametrize(("name", "kind", "rng"), _RANGES, ids=[f"{n}-{k}" for n, k, _ in _RANGES])
def test_io_numbers_are_checked_against_the_declared_limits(name: str, kind: str, rng: tuple[int, int]) -> None:
    lo, hi = rng
    for port in (lo, hi):
        assert post.write(_with_port(kind, port), name)  # the first and the last number are written
    for port in ([lo - 1] if lo > 0 else []) + [hi + 1]:  # a Program holds no negative port at all
        with pytest.raises(InputError, match=rf"must be {lo}\.\.{hi}\b.*got {port}\.$") as e:
            post.write(_with_port(kind, port), name)
        assert re.match(rf"^{re.escape(post.language(name).label)}: ", str(e.value))
