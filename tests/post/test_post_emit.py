"""The shared instruction walk of the posts (robsim.post._emit) and the reader helpers (robsim.post._read),
on a toy language declared here: tool and frame statements only where they change, the wait before
I/O after a move, ports, waits, notes, calls and splitting."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from robsim import post
from robsim.errors import InputError
from robsim.post._common import collect_targets
from robsim.post._emit import Emitter, check_program, move_targets, nearest_turn, one_of, targets_of
from robsim.post._language import Limits
from robsim.post._read import ToolSetting, floats, memo, roots
from robsim.program import (
    FINE,
    Call,
    Comment,
    JointTarget,
    MoveC,
    MoveJ,
    MoveL,
    Program,
    Routine,
    SetDO,
    Speed,
    SyncMotion,
    Target,
    Tool,
    WaitDI,
    WaitTime,
    WorkObject,
    move_table,
)


class _Toy(Emitter):
    LABEL = "toy"
    INDENT = "  "
    CALL = "call {}"
    COMMENT = ("# {}", 12, "#")
    MODAL = ("wobj", "tool")
    WAIT = ("wait {}", 2)
    DELAY_NOTE = "toy: a delay is a wait"
    LIMITS = Limits(outputs=(1, 8), inputs=(1, 8))
    OUTPUT = ("out {0} {1}", ("off", "on"))
    INPUT = ("in {2} {1}\nthen", ("low", "high"))
    TIMEOUT_NOTE = "toy: no timeout"
    SYNC = "sync"
    SYNC_BEFORE = (SetDO, WaitTime, WaitDI, SyncMotion)
    SYNC_AT_END = True

    def tool(self, ins: Any) -> None:
        self.put(f"tool {ins.tool}")

    def wobj(self, ins: Any) -> None:
        self.put(f"wobj {ins.wobj}")

    def move(self, ins: Any, m: int) -> None:
        self.put(f"{type(ins).__name__} {m}")


def _T(x: float) -> Target:
    return Target(np.eye(4) + np.diag([0, 0, 0, 0]) * x, np.full(6, x), {})


def _program() -> Program:
    s = Speed(0.1)
    ins = [Comment("start # here, a long comment"),
           MoveJ(JointTarget(np.zeros(6)), s, FINE, "a"),
           MoveL(_T(1), s, FINE, "a"),
           MoveL(_T(2), s, FINE, "a", "w"),
           SetDO(3, True, 0.25),
           WaitTime(1.234),
           MoveC(_T(3), _T(4), s, FINE, "b", "w"),
           WaitDI(2, False, 5.0),
           WaitDI(2, True, 1.0),
           Call("sub"),
           SyncMotion(),
           MoveL(_T(5), s, FINE, "b", "w")]
    return Program("toy", ins, tools=[Tool("a"), Tool("b")], work_objects=[WorkObject("w")],
                   subprograms=[Routine("sub", [MoveL(_T(6), s, FINE, "a")])])


def test_the_walk_writes_each_instruction_with_the_statements_around_it() -> None:
    p = _program()
    notes: list[str] = []
    e = _Toy(p, None, notes)
    e.calls = {"sub": "SUB1"}
    lines = e.walk(p.instructions)
    assert lines == [
        "  # start here,",
        "  wobj None", "  tool a", "  MoveJ 0",
        "  MoveL 1",
        "  wobj w", "  MoveL 2",
        "  sync", "  wait 0.25", "  out 3 on",
        "  wait 1.23",
        "  tool b", "  MoveC 3",
        "  sync", "  in 2 low", "  then",
        "  in 2 high", "  then",
        "  call SUB1",
        "  MoveL 4",
        "  sync",
    ]
    # each note once, the comment's change named
    assert notes == ["toy: comment 'start # here, a long comment' written as 'start here,' (one line of plain "
                     "ASCII, at most 12 characters).", "toy: a delay is a wait", "toy: no timeout"]


def test_the_walk_starts_afresh_for_every_routine() -> None:
    p = _program()
    e = _Toy(p, None, [])
    e.calls = {"sub": "SUB1"}
    e.walk(p.instructions)
    assert e.walk(p.subprograms[0].instructions) == ["  wobj None", "  tool a", "  MoveL 0", "  sync"]


def test_ports_calls_and_splits() -> None:
    p = _program()
    e = _Toy(p, None, [])
    with pytest.raises(InputError, match=r"^toy: I/O number must be 1\.\.8, got 9\.$"):
        e.set_do(SetDO(9, True))
    with pytest.raises(InputError, match=r"^toy: call of unknown routine 'nowhere'\.$"):
        e.call(Call("nowhere"))
    parts = e.split("main", p.instructions, 2, lambda k: f"main_{k + 1}")
    assert [n for n, _ in parts] == ["main", "main_1", "main_2", "main_3"]
    assert [c.name for c in parts[0][1]] == ["main_1", "main_2", "main_3"]
    assert [sum(type(i) in (MoveJ, MoveL, MoveC) for i in ins) for _, ins in parts[1:]] == [2, 2, 1]
    assert sum(len(ins) for _, ins in parts[1:]) == len(p.instructions)  # nothing lost, nothing doubled
    assert e.called("main_2") == "main_2"
    notes: list[str] = []
    e = _Toy(p, None, notes)
    assert len(e.split_all([("a", p.instructions), ("b", p.subprograms[0].instructions)], 3,
                           lambda n, k: f"{n}{k}")) == 4
    assert notes == ["toy: program 'a' has more than 3 moves; split into 2 programs a0..a1 that a calls in order."]


def test_checks_before_writing() -> None:
    p = _program()
    with pytest.raises(InputError, match=r"^toy: unknown option\(s\) a, b\.$"):
        check_program("toy", p, {"b": 1, "a": 2})
    with pytest.raises(InputError, match="max_moves must be >= 1, got 0"):
        check_program("toy", p, {}, max_moves=0)
    p7 = Program("seven", [MoveJ(JointTarget(np.zeros(7)), Speed(0.1), FINE, "t")], tools=[Tool("t")], dof=7)
    with pytest.raises(InputError, match="6-axis robots, the program has 7 joints"):
        check_program("toy", p7, {})
    check_program("toy", p7, {}, six_axes=False)
    with pytest.raises(InputError, match=r"^toy: unit must be 'mm' or 'in', got 'm'\.$"):
        one_of("toy", "unit", "m", ("mm", "in"))


def test_targets_of_moves() -> None:
    p = _program()
    kinds = [(type(ins).__name__, type(t).__name__) for ins, t in targets_of(p.instructions)]
    assert kinds == [("MoveJ", "JointTarget"), ("MoveL", "Target"), ("MoveL", "Target"), ("MoveC", "Target"),
                     ("MoveC", "Target"), ("MoveL", "Target")]
    mt = move_table(p.instructions)
    ts = collect_targets(mt, 6)
    names = move_targets(mt, ts, [f"p{i}" for i in range(len(ts.cart))], ["j0"])
    assert names.tolist() == ["j0", "p0", "p1", "p2, p3", "p4"]
    assert nearest_turn(np.zeros(6), np.full(6, 3.0)) and not nearest_turn(np.zeros(6), np.full(6, 3.2))
    assert not nearest_turn(None, np.zeros(6))


def test_reader_helpers() -> None:
    table: dict[int, list[int]] = {}
    first = memo(table, 1, lambda: [1])
    assert memo(table, 1, lambda: [2]) is first
    assert floats("1 2.5 -3e1", "bad").tolist() == [1.0, 2.5, -30.0]
    assert floats(["1", "2", "3", "4"], "bad", (2, 2)).shape == (2, 2)
    with pytest.raises(InputError, match="^bad numbers$"):
        floats("1 x", "bad numbers")
    with pytest.raises(InputError, match="^bad rows$"):
        floats("1 2 3", "bad rows", (2, 2))
    assert roots(["main", "a", "b"], {"a", "b"}) == ["main"]
    tools = ToolSetting("T", "no tool yet")
    with pytest.raises(InputError, match="^no tool yet$"):
        tools.name()
    tools.set(X_FT=np.eye(4))
    assert tools.name() == tools.name() == "T1"
    tools.set(mass=2.0)
    assert tools.name() == "T2" and [t.mass for t in tools.tools] == [1.0, 2.0]


@pytest.mark.parametrize("lang", post.names())
def test_every_post_writes_through_the_walk(lang: str) -> None:
    """Each language's writer is an Emitter: the walk, not a chain of its own, writes the instructions."""
    mod = post.module(lang)
    writer = mod._Writer
    assert issubclass(writer, Emitter) and writer.LABEL
    for name in ("walk", "put"):
        assert getattr(writer, name) is getattr(Emitter, name), f"{lang} overrides Emitter.{name}"
