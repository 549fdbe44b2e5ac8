"""A calibration written into a cell file: the pose keys of the cell schema, each in its own frame.

Frames (ARCHITECTURE.md): W world, B robot base (mounting face), C the robot's controller base
(``Cell.X_WC``, the frame of its measurements), U user frame, O object frame, K workpiece. The file
holds mm and deg; poses here are (4, 4) metres. The text is edited in place (:mod:`.yamledit`),
validated as a cell before an atomic replace.
"""

from __future__ import annotations

import datetime as _dt
import math
import os
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from robsim import spatial
from robsim._io import write_atomic
from robsim.calibrate.measurements import read_text_file
from robsim.cell.yamledit import (
    check_plain_yaml,
    format_scalar,
    insert_comment,
    node_at,
    printable,
    update_yaml_value,
    yaml_value,
)
from robsim.errors import InputError, RobSimError
from robsim.spatial import FloatArray

__all__ = ["CELL_POSE_KEYS", "NOMINAL_FRAMES", "MAX_CELL_BYTES", "CellWrite", "cell_pose_key", "key_parent_in_world",
           "cell_key_pose", "frame_value", "read_cell_for_write", "write_cell_pose", "check_fit_for_write",
           "calibration_record"]

CELL_POSE_KEYS: dict[str, str] = {
    "robot.base": "world",
    "work_object.user_frame": "world",
    "work_object.object_frame": "user frame",
    "workpiece.placement": "object frame",
    "fixtures.<i>.placement": "world",
    "tool.tcp": "flange",
}
"""The pose keys of the cell schema (:mod:`robsim.cell`) and the frame each is expressed in."""

MAX_CELL_BYTES = 2 * 2**20
"""Largest cell file that a calibration is written into, bytes."""

_CHAIN = ("work_object.user_frame", "work_object.object_frame", "workpiece.placement")  # W -> U -> O -> K
NOMINAL_FRAMES = {"user": "work_object.user_frame", "object": "work_object.object_frame", "workpiece": "workpiece.placement"}
"""Frames nominal points may be given in, below a work-object key, and the key that places each."""

_FIXTURE_KEY = re.compile(r"^fixtures(?:\.(\d+)|\[(\d+)\])\.placement$")
_UNIT_TEXT = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([A-Za-z/]+)\s*$")


def calibration_record(
    *,
    what: str,
    source: str | os.PathLike[str] | Sequence[str | os.PathLike[str]],
    rms: float,
    when: _dt.datetime | None = None,
    extra: str = "",
) -> str:
    """One-line record ``calibrated <what> <UTC time> from <source>, RMS <mm> mm<extra>``."""
    t = (when or _dt.datetime.now(_dt.timezone.utc)).astimezone(_dt.timezone.utc)
    src = [source] if isinstance(source, (str, os.PathLike)) else list(source)
    s = f"calibrated {what} {t.strftime('%Y-%m-%dT%H:%M:%SZ')} from {', '.join(str(x) for x in src)}, "
    s += f"RMS {rms * 1e3:.4f} mm"
    return printable(s + (f", {extra}" if extra else ""))


def cell_pose_key(key: str, cell: Any = None, *, allowed: Sequence[str] | None = None) -> str:
    """The canonical spelling of a pose key of the cell schema (``fixtures[1].placement`` ->
    ``fixtures.1.placement``), or InputError.

    Parameters
    ----------
    key : str
        A key of :data:`CELL_POSE_KEYS`; ``fixtures.<i>.placement`` with an index.
    cell : robsim.cell.Cell, optional
        When given, the key must exist in it (a fixture of that index, a workpiece).
    allowed : sequence of str, optional
        The keys of :data:`CELL_POSE_KEYS` a caller accepts (a TCP is not a work object).
    """
    m = _FIXTURE_KEY.match(key)
    canon = f"fixtures.{m.group(1) or m.group(2)}.placement" if m else key
    pattern = "fixtures.<i>.placement" if m else key
    ok = list(CELL_POSE_KEYS) if allowed is None else list(allowed)
    if pattern not in ok:
        shown = printable(key)[:80]
        raise InputError(f"--key {shown!r} is not one of the pose keys {', '.join(ok)} that this result can be written to.")
    if cell is not None:
        spec = cell.spec
        if m and int(canon.split(".")[1]) >= len(spec.fixtures):
            raise InputError(f"{cell.source} has {len(spec.fixtures)} fixture(s); there is no {canon}.")
        if canon == "workpiece.placement" and spec.workpiece is None:
            raise InputError(f"{cell.source} has no workpiece, so it has no workpiece.placement.")
    return canon


def _spec_frame(cell: Any, key: str) -> Any:
    """The ``robsim.cell.Frame`` at a canonical pose key."""
    s = cell.spec
    if key.startswith("fixtures."):
        return s.fixtures[int(key.split(".")[1])].placement
    section, name = key.split(".")
    if section == "workpiece":
        return s.workpiece.placement
    return getattr(getattr(s, section), name)


def key_parent_in_world(cell: Any, key: str) -> FloatArray:
    """``(4, 4)`` pose (m) in the world of the frame a world-chain pose key is expressed in
    (:data:`CELL_POSE_KEYS`): the world itself, the user frame ``X_WU`` or the object frame ``X_WO``."""
    if key == "work_object.object_frame":
        return cell.spec.work_object.user_frame.matrix()
    if key == "workpiece.placement":
        return cell.X_WO
    if key == "tool.tcp":
        raise InputError("tool.tcp is expressed in the flange, not in a frame of the world.")
    return np.eye(4)


def cell_key_pose(cell: Any, key: str, X_WN: ArrayLike, *, nominal: str | None = None) -> FloatArray:
    """The value of a world-chain pose key that puts a frame at ``X_WN`` in the world.

    Parameters
    ----------
    cell : robsim.cell.Cell
        The cell as it is now; the poses above the key and between it and ``nominal`` are kept.
    key : str
        A canonical key of :data:`CELL_POSE_KEYS` other than ``tool.tcp``.
    X_WN : (4, 4) float
        The calibrated frame in the world, m. For ``robot.base`` it is the robot's controller base
        frame ``X_WC`` (the frame of its measurements), which sits ``X_BC`` above the mounting face.
    nominal : str, optional
        A key of :data:`NOMINAL_FRAMES` (``"user"``, ``"object"``, ``"workpiece"``) when
        ``X_WN`` is a frame below the key's own (CAD points of the workpiece written into the
        user frame, say); default: the key's own frame.

    Returns
    -------
    (4, 4) float
        The pose of the key's frame in the frame the key is expressed in, m.
    """
    X = np.asarray(X_WN, dtype=np.float64)
    if key == "robot.base":
        X_BC = spatial.invert(cell.X_WB) @ cell.X_WC  # a property of the robot, whatever its base
        return X @ spatial.invert(X_BC)
    X_PW = spatial.invert(key_parent_in_world(cell, key))
    X_KN = np.eye(4)  # the key's frame -> the nominal frame, through the cell's keys in between
    if nominal is not None and NOMINAL_FRAMES[nominal] != key:
        below = NOMINAL_FRAMES[nominal]
        if key not in _CHAIN or _CHAIN.index(below) < _CHAIN.index(key):
            raise InputError(f"the nominal points are in the {nominal} frame, which {key} does not place; "
                             f"write {below} or a key above it.")
        if below == "workpiece.placement" and cell.spec.workpiece is None:
            raise InputError(f"{cell.source} has no workpiece, so points in the workpiece frame cannot be placed.")
        for k in _CHAIN[_CHAIN.index(key) + 1 : _CHAIN.index(below) + 1]:
            X_KN = X_KN @ _spec_frame(cell, k).matrix()
    return X_PW @ X @ spatial.invert(X_KN)


def _like(old: Any, value: float, kind: Literal["length", "angle"], decimals: int) -> float | str:
    """``value`` (mm or deg) written as ``old`` was: bare, or a string in the unit ``old`` used."""
    if isinstance(old, str) and (m := _UNIT_TEXT.match(old)):
        from robsim.cell import Frame

        unit = m.group(2)
        one = Frame.model_validate({"xyz" if kind == "length" else "rpy": (f"1 {unit}", 0.0, 0.0)})
        per_unit = one.xyz[0] if kind == "length" else one.rpy[0]  # type: ignore[index]
        d = decimals + max(0, math.ceil(math.log10(per_unit)))
        return f"{format_scalar(round(value / per_unit, d) + 0.0)} {unit}"
    return round(float(value), decimals) + 0.0


def frame_value(old: Any, X: ArrayLike, *, position_only: bool = False) -> dict[str, Any]:
    """A pose (m) as the value of a cell-file frame (``{xyz: mm, rpy: deg}`` or ``{xyz, quat}``).

    The whole pose is written: ``xyz`` and ``rpy`` (``quat`` when ``old`` used a quaternion),
    added when ``old`` lacked them; every other entry and the key order of ``old`` are kept, and
    each number is written in the unit its old value was written in (``"25 cm"`` stays in cm).
    Millimetres and degrees get 6 decimals, quaternions 10. ``position_only`` writes ``xyz`` and
    keeps the old orientation (a pivot calibration finds no orientation).
    """
    A = np.asarray(X, dtype=np.float64)
    base = dict(old) if isinstance(old, dict) else {}
    new: dict[str, Any] = dict(base)

    def parts(v: Any, n: int) -> list[Any]:
        return list(v) if isinstance(v, (list, tuple)) and len(v) == n else [None] * n

    old_xyz = parts(base.get("xyz"), 3)
    new["xyz"] = [_like(o, float(c), "length", 6) for o, c in zip(old_xyz, A[:3, 3] * 1000.0, strict=True)]
    if position_only:
        return new
    if base.get("quat") is not None:
        new["quat"] = [round(float(c), 10) + 0.0 for c in spatial.quat_from_matrix(A[:3, :3])]
    else:
        old_rpy = parts(base.get("rpy"), 3)
        rpy = np.degrees(spatial.rpy_from_matrix(A[:3, :3]))
        new["rpy"] = [_like(o, float(c), "angle", 6) for o, c in zip(old_rpy, rpy, strict=True)]
    return new


def _edit_frame(text: str, key: str, value: dict[str, Any], old: Any, source_name: str) -> str:
    """``text`` with the frame at ``key`` set to ``value``: entry by entry inside a block mapping
    (its comments stay), the whole value otherwise; missing sections are added."""
    import yaml

    parts = key.split(".")
    if yaml_value(text, parts[0], source_name=source_name) is None:  # no such section yet
        nested: Any = value
        for p in reversed(parts[1:]):
            nested = {p: nested}
        return update_yaml_value(text, parts[0], nested, source_name=source_name)
    _, node = node_at(text, key)
    if isinstance(old, dict) and isinstance(node, yaml.MappingNode) and not node.flow_style:
        for k, v in value.items():
            if old.get(k) != v:
                text = update_yaml_value(text, f"{key}.{k}", v, source_name=source_name)
        return text
    if node is None:  # a new key: a flow-style parent is rewritten with it, a block one gets a line
        parent, name = key.rsplit(".", 1)
        _, pnode = node_at(text, parent)
        if isinstance(pnode, yaml.MappingNode) and pnode.flow_style:
            merged = dict(yaml_value(text, parent, source_name=source_name) or {})
            merged[name] = value
            return update_yaml_value(text, parent, merged, source_name=source_name)
    return update_yaml_value(text, key, value, source_name=source_name)


@dataclass(frozen=True)
class CellWrite:
    """What :func:`write_cell_pose` wrote.

    Attributes
    ----------
    path : Path
        The file written (the target of a symbolic link).
    key : str
        The canonical pose key.
    value : dict
        The value written, in file units (mm, deg, or the units the old value used).
    frame : str
        The frame the key is expressed in (:data:`CELL_POSE_KEYS`).
    """

    path: Path
    key: str
    value: dict[str, Any]
    frame: str


def read_cell_for_write(path: str | os.PathLike[str]) -> tuple[Any, str]:
    """``(Cell, text)`` of a cell file that a calibration is to be written into.

    Reads at most :data:`MAX_CELL_BYTES` of UTF-8 from a regular file (through a symbolic link),
    refuses YAML aliases and deep nesting, and validates it as a cell (referenced files are not
    checked; the robot is loaded when its frames are needed).
    """
    from robsim import cell as rcell

    p = Path(path)
    text = read_text_file(p, what="cell file", max_bytes=MAX_CELL_BYTES)
    check_plain_yaml(text, str(p))
    return rcell.loads(text, folder=Path(os.path.realpath(p)).parent, source=str(p), check_files=False), text


def write_cell_pose(
    path: str | os.PathLike[str],
    key: str,
    X: ArrayLike,
    *,
    record: str | None = None,
    position_only: bool = False,
    expect_text: str | None = None,
) -> CellWrite:
    """Write a pose into a cell file, keeping every other byte.

    Parameters
    ----------
    path : path-like
        The cell file; a symbolic link is followed and its target written.
    key : str
        A pose key of :data:`CELL_POSE_KEYS`.
    X : (4, 4) float
        The key's pose in the frame it is expressed in, m (see :func:`cell_key_pose`).
    record : str, optional
        One comment line put above the key (:func:`calibration_record`).
    position_only : bool
        Write the position only and keep the orientation (see :func:`frame_value`).
    expect_text : str, optional
        The text the result was computed from (:func:`read_cell_for_write`); the file is left
        alone when it has changed since.

    Raises
    ------
    InputError
        Not a pose key, a non-finite pose, a cell file that is not valid, changed meanwhile, or
        cannot be written. The file is replaced atomically and only after the new text has been
        validated as a cell that holds the pose; on any error it is unchanged.
    """
    A = np.asarray(X, dtype=np.float64)
    if A.shape != (4, 4) or not np.all(np.isfinite(A)):
        raise InputError(f"the pose for {key} is not a finite 4x4 pose; nothing written.")
    A = spatial.as_poses(A, f"the pose for {key}")
    real = Path(os.path.realpath(path))
    cell, text = read_cell_for_write(path)
    if expect_text is not None and text != expect_text:
        raise InputError(f"{path} changed while the calibration ran; nothing written, run it again.")
    canon = cell_pose_key(key, cell)
    src = str(path)
    old: Any = yaml_value(text, canon.split(".")[0], source_name=src)  # None where a section is missing
    for part in canon.split(".")[1:]:
        old = old[int(part)] if isinstance(old, list) else old.get(part) if isinstance(old, dict) else None
    value = frame_value(old, A, position_only=position_only)
    new = _edit_frame(text, canon, value, old, src)
    if record:
        new = insert_comment(new, canon, record)
    _check_written(new, real.parent, src, canon, cell, A, position_only)
    try:
        write_atomic(real, new, parents=False)
    except OSError as exc:
        raise InputError(f"cannot write {src}: {exc.strerror or exc}; the file is unchanged.") from None
    frame = CELL_POSE_KEYS["fixtures.<i>.placement" if canon.startswith("fixtures.") else canon]
    return CellWrite(path=real, key=canon, value=value, frame=frame)


def _check_written(new: str, folder: Path, src: str, canon: str, cell: Any, A: FloatArray, position_only: bool) -> None:
    """Refuse new cell text that is not a valid cell or does not hold the calibrated pose."""
    from robsim import cell as rcell

    try:
        got = _spec_frame(rcell.loads(new, folder=folder, source=src, check_files=False), canon).matrix()
    except InputError as exc:
        raise InputError(f"writing {canon} would make {src} invalid ({str(exc).rstrip('.')}); nothing written.") from None
    want = A.copy()
    if position_only:
        want[:3, :3] = _spec_frame(cell, canon).matrix()[:3, :3]
    if not (np.abs(got[:3, 3] - want[:3, 3]).max() < 1e-8 and spatial.angle_distance(got, want) < 1e-7):
        raise RobSimError(f"{canon} did not read back as the calibrated pose; {src} left unchanged.")  # pragma: no cover


def check_fit_for_write(rms: float, X: ArrayLike, *, max_rms: float = 1e-3, force: bool = False) -> None:
    """Refuse to write a fit that is not finite, or whose RMS (m) is over ``max_rms`` (m) unless
    ``force``."""
    if not (isinstance(max_rms, (int, float)) and math.isfinite(max_rms) and max_rms > 0):
        raise InputError(f"--max-rms must be a positive number of mm, got {max_rms * 1e3!r}.")
    A = np.asarray(X, dtype=np.float64)
    if not (math.isfinite(rms) and np.all(np.isfinite(A))):
        raise InputError("the fit is not finite (NaN or infinite numbers); nothing written.")
    if rms > max_rms and not force:
        raise InputError(
            f"the fit's RMS {rms * 1e3:.4f} mm is over the {max_rms * 1e3:g} mm limit; nothing written "
            "(check the measurements, raise --max-rms, or --force)."
        )
