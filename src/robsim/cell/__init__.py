"""The robot cell: world, robot base, tool (TCP), work object, workpiece, fixtures and process paths.

The cell is static data (what exists and where); planning maps a cell and targets to a trajectory.

* :mod:`robsim.cell.model`: the typed model of the **cell file** (YAML; mm, deg, mm/s, kg), every
  key, its unit and its bounds;
* :mod:`robsim.cell.parse`: bounded YAML reading with the line of every key, one-sentence errors;
* :mod:`robsim.cell.cell`: :class:`Cell` (its poses in SI and its lazily loaded parts),
  :func:`load` and :func:`loads`;
* :mod:`robsim.cell.targets`: :func:`flange_targets`, the paper's equation 5 over a path,
  ``X_BF = inv(X_WB) @ X_WO @ X_OK @ X_KP @ inv(X_FT)``.

Frames are named as in ``docs/frames.md``: W world, B mounting face, C controller base, F flange,
T TCP, U user frame, O work object, K workpiece (CAD), P path point.
"""

from __future__ import annotations

from robsim.cell.cell import Cell, load, loads, write_bytes_atomic, write_text_atomic
from robsim.cell.model import (
    MAX_CELL_BYTES,
    MAX_DEPTH,
    MAX_FIXTURES,
    MAX_JOINT,
    MAX_JOINTS,
    MAX_MASS,
    MAX_NAME,
    MAX_OFFSET,
    MAX_PATH_NAME,
    MAX_PATH_POINTS,
    MAX_PATH_SAMPLES,
    MAX_PATHS,
    MAX_POSITION,
    MAX_SAFE_POINTS,
    MAX_SPEED,
    MAX_SPIN_SAMPLES,
    MAX_VALUES,
    MAX_ZONE,
    Angle,
    CellFile,
    FixtureSpec,
    FloatArray,
    Frame,
    Joint,
    Length,
    MarginsSpec,
    Mass,
    Name,
    PathSpec,
    Position,
    RobotSpec,
    Rotation,
    Speed,
    ToolSpec,
    WorkObjectSpec,
    WorkpieceSpec,
    spin_samples,
)
from robsim.cell.parse import set_dotted
from robsim.cell.targets import flange_targets, process_offset

__all__ = [
    "MAX_CELL_BYTES", "MAX_DEPTH", "MAX_FIXTURES", "MAX_JOINT", "MAX_JOINTS", "MAX_MASS", "MAX_NAME", "MAX_OFFSET",
    "MAX_PATHS", "MAX_PATH_NAME", "MAX_PATH_POINTS", "MAX_PATH_SAMPLES", "MAX_POSITION", "MAX_SAFE_POINTS",
    "MAX_SPEED", "MAX_SPIN_SAMPLES", "MAX_VALUES", "MAX_ZONE",
    "Angle", "Cell", "CellFile", "FixtureSpec", "FloatArray", "Frame", "Joint", "Length", "MarginsSpec", "Mass",
    "Name", "PathSpec", "Position", "RobotSpec", "Rotation", "Speed", "ToolSpec", "WorkObjectSpec",
    "WorkpieceSpec", "flange_targets", "load", "loads", "process_offset", "set_dotted", "spin_samples",
    "write_bytes_atomic", "write_text_atomic",
]
