"""robsim.program.build: program_from_plan's walk over the planned points, event by event."""

from __future__ import annotations

import numpy as np
import pytest

from _structure import breaches_in
from robsim import spatial as sp
from robsim.errors import InputError
from robsim.program import Comment, JointTarget, MoveC, MoveJ, MoveL, SetDO, Target, Tool, WaitDI, program_from_plan


def _plan(n: int) -> tuple[np.ndarray, np.ndarray]:
    X = np.broadcast_to(sp.pose(sp.rot_x(np.pi)), (n, 4, 4)).copy()
    X[:, 1, 3] = np.arange(n) * 0.01
    q = np.radians(np.arange(n)[:, None] + np.array([0.0, -10.0, 20.0, 0.0, 30.0, 0.0]))
    return X, q


def test_events_before_the_first_move_and_after_each_point() -> None:
    X, q = _plan(5)
    p = program_from_plan("p", X, q, tool=Tool("t"), motion="AJVCL", names=["a", "b", "c", "d", "e"],
                          events=[(-1, Comment("start")), (1, SetDO(2, True)), (-1, WaitDI(1, True)), (4, SetDO(2, False))])
    kinds = [type(i) for i in p.instructions]
    assert kinds == [Comment, WaitDI, MoveJ, MoveJ, SetDO, MoveC, MoveL, SetDO]
    first, second, circle, last = (p.instructions[k] for k in (2, 3, 5, 6))
    assert type(first.target) is JointTarget and first.target.name == "a" and np.array_equal(first.target.q, q[0])
    assert type(second.target) is Target and second.target.name == "b" and second.target.X[1, 3] == pytest.approx(0.01)
    assert (circle.via.name, circle.end.name) == ("c", "d") and circle.end.X[1, 3] == pytest.approx(0.03)
    assert last.target.name == "e" and np.array_equal(last.target.q, q[4])
    assert all(m.tool == "t" and m.wobj is None for m in p.instructions if type(m) in (MoveJ, MoveL, MoveC))


@pytest.mark.parametrize("kw, msg", [
    (dict(motion="LVCL", events=[(1, SetDO(1, True))]), "event after via point 1 would split the circle"),
    (dict(events=[(4, SetDO(1, True))]), r"event index 4 is outside -1\.\.3"),
    (dict(names=["a"]), "names needs 4 entries, got 1"),
    (dict(motion="LL"), "motion needs 4 codes"),
])
def test_walk_refusals(kw: dict, msg: str) -> None:
    X, q = _plan(4)
    with pytest.raises(InputError, match=msg):
        program_from_plan("p", X, q, tool=Tool("t"), **kw)


def test_a_bad_pose_is_named_before_the_names() -> None:
    X, q = _plan(4)
    X[2, 0, 3] = np.nan
    with pytest.raises(InputError, match="pose of point 2 is not finite"):
        program_from_plan("p", X, q, tool=Tool("t"), names=["a"])
    assert len(program_from_plan("p", X, q, tool=Tool("t"), motion="LLAL").instructions) == 4  # no pose needed at 'A'


def test_program_meets_the_structure_rules() -> None:
    assert breaches_in("src/robsim/program") == []
