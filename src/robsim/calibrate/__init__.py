"""Calibration: make the simulated cell match the real one (the paper's Error Calibrator).

* :mod:`.tcp`: the tool centre point from flange poses touching one point (pivot, TCP&Z, TCP&Z,X).
* :mod:`.frames`: a work object or the robot base from points (N-point best fit, 3-point method).
* :mod:`.measurements`: measurement CSV files (points, pendant poses, joint values), bounded.
* :mod:`.cellfile`: a result written into its cell-file key, in that key's frame.
* :mod:`robsim.cell.yamledit` (re-exported as ``.yamledit``): the YAML round-trip editor that keeps every other byte of the file.
* :mod:`.figures`: the "nominal vs measured" data and HTML picture.

SI units (m, rad) in every function; files hold mm and deg. Methods and error figures:
``docs/calibration.md``.
"""

from __future__ import annotations

from robsim.calibrate.cellfile import (
    CELL_POSE_KEYS,
    MAX_CELL_BYTES,
    NOMINAL_FRAMES,
    CellWrite,
    calibration_record,
    cell_key_pose,
    cell_pose_key,
    check_fit_for_write,
    frame_value,
    key_parent_in_world,
    read_cell_for_write,
    write_cell_pose,
)
from robsim.calibrate.figures import ResidualData, residual_data, residual_figure, write_residual_html
from robsim.calibrate.frames import (
    FrameFit,
    ThreePointFrame,
    base_from_points,
    fit_frame,
    frame_from_points,
    frame_from_three_points,
)
from robsim.calibrate.measurements import (
    MAX_COLUMNS,
    MAX_CSV_BYTES,
    MAX_LINE,
    MAX_MAGNITUDE,
    MAX_ROWS,
    Measurements,
    angle_columns,
    native_flange,
    pair_points,
    points_from_measurements,
    read_measurements,
    read_points_csv,
    read_text_file,
)
from robsim.calibrate.tcp import TcpCalibration, calibrate_tcp, flange_poses_from_joints, tcp_from_poses, tcp_points
from robsim.cell.yamledit import pose_value_like, update_yaml_value, write_yaml_value, yaml_value

__all__ = [
    "tcp_from_poses",
    "frame_from_points",
    "TcpCalibration",
    "FrameFit",
    "ThreePointFrame",
    "Measurements",
    "ResidualData",
    "calibrate_tcp",
    "fit_frame",
    "frame_from_three_points",
    "base_from_points",
    "tcp_points",
    "flange_poses_from_joints",
    "read_measurements",
    "read_points_csv",
    "points_from_measurements",
    "pair_points",
    "update_yaml_value",
    "write_yaml_value",
    "yaml_value",
    "pose_value_like",
    "calibration_record",
    "native_flange",
    "angle_columns",
    "read_text_file",
    "CELL_POSE_KEYS",
    "NOMINAL_FRAMES",
    "CellWrite",
    "cell_pose_key",
    "key_parent_in_world",
    "cell_key_pose",
    "frame_value",
    "read_cell_for_write",
    "write_cell_pose",
    "check_fit_for_write",
    "MAX_CSV_BYTES",
    "MAX_ROWS",
    "MAX_COLUMNS",
    "MAX_LINE",
    "MAX_MAGNITUDE",
    "MAX_CELL_BYTES",
    "residual_data",
    "residual_figure",
    "write_residual_html",
]
