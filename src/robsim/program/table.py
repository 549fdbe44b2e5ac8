"""A program's moves as arrays, one row per move, for the vectorised posts."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim.program.model import JointTarget, MoveC, MoveJ, MoveL
from robsim.program.settings import Speed, Zone
from robsim.spatial import FloatArray

__all__ = ["MOVE_J", "MOVE_L", "MOVE_C", "MOVE_A", "MoveTable", "move_table"]

_I4 = np.eye(4)

MOVE_J, MOVE_L, MOVE_C, MOVE_A = 0, 1, 2, 3
"""Move kinds in :class:`MoveTable`: joint move to a Cartesian target, linear, circular, joint move
to a :class:`JointTarget` (ABB MoveAbsJ, KUKA PTP axis)."""


@dataclass(slots=True)
class MoveTable:
    """One row per move of an instruction list, for vectorised formatting.

    Attributes
    ----------
    index : (M,) int
        Position of the move in the instruction list.
    kind : (M,) int
        MOVE_J, MOVE_L, MOVE_C or MOVE_A.
    X : (M, 4, 4) float
        End target pose X_OT (m); identity rows for MOVE_A.
    q : (M, n) float
        End target joint solution (rad); NaN where a target read back from text has none.
    X_via, q_via : (M, 4, 4), (M, n) float
        Circle via point; NaN for other kinds.
    speed, zone, tool, wobj : (M,) int
        Indices into ``speeds``, ``zones``, ``tools`` (names) and ``wobjs`` (names, ``None`` = base).
    speeds, zones : list
        The distinct Speed / Zone objects, in order of first use.
    tools, wobjs : list of str / (str or None)
        The distinct names, in order of first use.
    targets, vias : list
        The end / via target objects (``None`` where there is no via), for names and config.
    """

    index: NDArray[np.int64]
    kind: NDArray[np.int64]
    X: FloatArray
    q: FloatArray
    X_via: FloatArray
    q_via: FloatArray
    speed: NDArray[np.int64]
    zone: NDArray[np.int64]
    tool: NDArray[np.int64]
    wobj: NDArray[np.int64]
    speeds: list[Speed]
    zones: list[Zone]
    tools: list[str]
    wobjs: list[str | None]
    targets: list[Any]
    vias: list[Any]


def _first_use(keys: list[Any]) -> tuple[NDArray[np.int64], list[int]]:
    """Index of every key into the distinct keys in order of first use, and the first positions."""
    if not keys:
        return np.zeros(0, dtype=np.int64), []
    if keys.count(keys[0]) == len(keys):  # the common case: one speed, zone, tool, work object
        return np.zeros(len(keys), dtype=np.int64), [0]
    d: dict[Any, int] = {}
    inv = [d.setdefault(k, len(d)) for k in keys]
    first = np.zeros(len(d), dtype=np.int64)
    if d:
        ia = np.asarray(inv, dtype=np.int64)
        first[ia[::-1]] = np.arange(len(ia) - 1, -1, -1)
    return np.asarray(inv, dtype=np.int64), first.tolist()


def move_table(instructions: Sequence[Any], dof: int = 6) -> MoveTable:
    """Collect the moves of ``instructions`` (no Call expansion) into arrays, see :class:`MoveTable`."""
    mv_types = (MoveJ, MoveL, MoveC)
    idx = [k for k, ins in enumerate(instructions) if type(ins) in mv_types]
    moves = [instructions[k] for k in idx]
    M = len(moves)
    codes = {MoveJ: MOVE_J, MoveL: MOVE_L, MoveC: MOVE_C}
    kind = np.array([codes[type(m)] for m in moves], dtype=np.int64)
    targets = [m.end if type(m) is MoveC else m.target for m in moves]
    is_joint = np.array([type(t) is JointTarget for t in targets], dtype=bool)
    kind[is_joint] = MOVE_A
    circ = np.flatnonzero(kind == MOVE_C).tolist()
    vias: list[Any] = [None] * M
    for i in circ:
        vias[i] = moves[i].via
    nan4 = np.full((4, 4), np.nan)
    nanq = np.full(dof, np.nan)
    X = np.asarray([_I4 if j else t.X for t, j in zip(targets, is_joint.tolist(), strict=True)],
                   dtype=np.float64).reshape(M, 4, 4)
    qs = [t.q for t in targets]
    if any(v is None for v in qs):
        qs = [nanq if v is None else v for v in qs]
    Q = np.asarray(qs, dtype=np.float64).reshape(M, dof)
    X_via = np.full((M, 4, 4), np.nan)
    q_via = np.full((M, dof), np.nan)
    if circ:
        X_via[circ] = np.asarray([vias[i].X for i in circ], dtype=np.float64)
        q_via[circ] = np.asarray([nanq if vias[i].q is None else vias[i].q for i in circ], dtype=np.float64)
    sp_i, sp_first = _first_use([id(m.speed) for m in moves])
    zn_i, zn_first = _first_use([id(m.zone) for m in moves])
    tl_i, tl_first = _first_use([m.tool for m in moves])
    wo_i, wo_first = _first_use([m.wobj for m in moves])
    del nan4
    return MoveTable(
        index=np.asarray(idx, dtype=np.int64),
        kind=kind,
        X=X,
        q=Q,
        X_via=X_via,
        q_via=q_via,
        speed=sp_i,
        zone=zn_i,
        tool=tl_i,
        wobj=wo_i,
        speeds=[moves[i].speed for i in sp_first],
        zones=[moves[i].zone for i in zn_first],
        tools=[moves[i].tool for i in tl_first],
        wobjs=[moves[i].wobj for i in wo_first],
        targets=targets,
        vias=vias,
    )


