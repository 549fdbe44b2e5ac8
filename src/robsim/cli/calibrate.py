"""``robsim calibrate tcp|frame|three-point|base``: calibration from measurement CSV files (mm, deg).

A result is printed (or given as JSON), and with ``--write`` put into its cell-file key, checked
before anything is fitted so that a refusal writes nothing.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from robsim.cli.shell import app, console, err_console
from robsim.errors import InputError

if TYPE_CHECKING:
    from robsim.robots.base import Robot

calibrate_app = typer.Typer(
    no_args_is_help=True,
    help="Calibrate the tool (TCP), a work object or the robot base from measurements (CSV in mm/deg).",
)
app.add_typer(calibrate_app, name="calibrate")

_WriteOpt = Annotated[
    Path | None,
    typer.Option("--write", help="Cell file to write the result into (comments, key order and units kept; "
                                 "a symbolic link's target is written)."),
]
_MaxRmsOpt = Annotated[float, typer.Option("--max-rms", help="Refuse --write when the fit's RMS is over this (mm).")]
_ForceOpt = Annotated[bool, typer.Option("--force", help="Write even when the RMS is over --max-rms.")]
_HtmlOpt = Annotated[Path | None, typer.Option("--html", help="Write a nominal-vs-measured picture (HTML).")]
_AnglesOpt = Annotated[
    str | None,
    typer.Option("--angles", help="Angle set of pose CSV columns (kuka, fanuc, staubli, ...): the pendant they "
                                  "were read from, whose flange frame they are in (KUKA: $FLANGE, x out)."),
]
_EulerOpt = Annotated[str, typer.Option("--euler", help="Angle set for printing orientations (deg).")]
_RobotOpt = Annotated[
    str | None, typer.Option("--robot", help="Robot id or file, for CSV files of joint values (default: the cell's).")
]
_JointUnitsOpt = Annotated[str, typer.Option("--joint-units", help="Units of joint columns: deg or rad.")]
_TcpOpt = Annotated[
    str | None,
    typer.Option("--tcp", help="TCP in the flange (tool0, z out, as the cell's tool.tcp) as x,y,z (mm), for CSV "
                               "files of poses or joints."),
]
_MeasuredInOpt = Annotated[
    str | None,
    typer.Option("--measured-in", help="Frame of measured x,y,z points: robot (the robot's base, as its pendant "
                                       "shows it) or world (a tracker in the cell's world). Poses and joints are "
                                       "in the robot's base."),
]
_JsonOpt = Annotated[bool, typer.Option("--json", help="Print the result as JSON.")]
_TcpKeyOpt = Annotated[str | None, typer.Option("--key", help="Pose key to write: tool.tcp (the default).")]
_BaseKeyOpt = Annotated[str | None, typer.Option("--key", help="Pose key to write: robot.base (the default).")]
_WORK_KEYS = ("work_object.user_frame", "work_object.object_frame", "workpiece.placement", "fixtures.<i>.placement")
_WorkKeyOpt = Annotated[str | None, typer.Option("--key", help="Pose key to write: " + ", ".join(_WORK_KEYS) + ".")]


def _say(text: str) -> None:
    console.print(text, markup=False, highlight=False, soft_wrap=True)


def _parse_tcp(text: str | None) -> list[float] | None:
    if text is None:
        return None
    try:
        v = [float(x) for x in text.split(",")]
    except ValueError:
        v = []
    if len(v) != 3 or not all(abs(x) <= 1e6 for x in v):
        raise InputError(f"--tcp must be three finite numbers x,y,z in mm, got {text[:60]!r}.")
    return [x / 1000.0 for x in v]


class _Target:
    """Where a result is to be written: checked (cell valid, key allowed and present, limits) before
    anything is fitted, so that a refusal costs nothing and writes nothing."""

    def __init__(self, write: Path, key: str | None, *, default_key: str | None, allowed: tuple[str, ...],
                 max_rms: float, force: bool) -> None:
        import math

        from robsim import calibrate as cal

        if not (math.isfinite(max_rms) and max_rms > 0):
            raise InputError(f"--max-rms must be a positive number of mm, got {max_rms!r}.")
        if key is None and default_key is None:
            raise InputError(f"--write {write} needs --key, one of {', '.join(allowed)}.")
        self.path = write
        self.cell, self.text = cal.read_cell_for_write(write)
        self.key = cal.cell_pose_key(key or str(default_key), self.cell, allowed=allowed)
        self.max_rms, self.force = max_rms / 1000.0, force

    def write(self, X: Any, *, rms: float, how: str, sources: list[Path], position_only: bool = False,
              extra: str = "", as_json: bool = False) -> None:
        """Check the fit (finite, RMS) and write ``X`` (the key's value, m) into the cell."""
        from robsim import calibrate as cal

        cal.check_fit_for_write(rms, X, max_rms=self.max_rms, force=self.force)
        forced = self.force and rms > self.max_rms
        extra = ", ".join(s for s in (extra, f"FORCED over the {self.max_rms * 1e3:g} mm RMS limit" if forced else "") if s)
        record = cal.calibration_record(what=f"{self.key} ({how})", source=[str(s) for s in sources], rms=rms,
                                        extra=extra)
        w = cal.write_cell_pose(self.path, self.key, X, record=record, position_only=position_only,
                                expect_text=self.text)
        line = f"wrote {w.key} = {w.value} (in the {w.frame}) into {w.path}"
        if as_json:
            err_console.print(line, markup=False, highlight=False, soft_wrap=True)
        else:
            _say(line)


def _target(write: Path | None, key: str | None, *, default_key: str | None, allowed: tuple[str, ...],
            max_rms: float, force: bool) -> _Target | None:
    if write is None:
        if key is not None:
            raise InputError("--key needs --write CELL.yaml (the cell file to write the result into).")
        return None
    return _Target(write, key, default_key=default_key, allowed=allowed, max_rms=max_rms, force=force)


def _robot(robot: str | None, target: _Target | None) -> Any:
    """The robot the measurements came from: ``--robot``, else the cell's; with a cell they must agree."""
    if robot is None:
        return None if target is None else target.cell.robot
    import robsim.robots as rr

    r = rr.load(robot)
    if target is not None and r.id != target.cell.robot.id:
        raise InputError(f"--robot {robot} is not the robot of {target.path} ({target.cell.robot.id}); the cell's "
                         "frames are those of its own robot.")
    return r


def _measuring_frame(m: Any, measured_in: str | None) -> str | None:
    """``"robot"`` (the controller's base frame), ``"world"``, or None when a point file does not say."""
    if measured_in not in (None, "robot", "world"):
        raise InputError(f"--measured-in must be robot or world, got {measured_in!r}.")
    if m.kind == "joints":
        if measured_in == "world":
            raise InputError(f"{m.path} holds joint values; the points they give are in the robot's base, not the world.")
        return "robot"
    if m.kind == "poses":
        return measured_in or "robot"
    return measured_in


def _flange_poses(m: Any, robot: Robot | None) -> Any:
    """(N, 4, 4) flange poses of a Measurements object (poses, or joints through the robot)."""
    from robsim import calibrate as cal

    if m.kind == "poses":
        return m.X_BF
    if m.kind == "joints":
        if robot is None:
            raise InputError(f"{m.path} holds joint values; name the robot with --robot.")
        return cal.flange_poses_from_joints(robot, m.q)
    raise InputError(f"{m.path} holds points; TCP calibration needs flange poses or joint values.")


def _calib_pose_text(X: Any, euler: str) -> str:
    from robsim import spatial

    v = spatial.vendor_from_pose(X, euler)
    q = spatial.quat_from_matrix(X)
    return (
        f"x y z = {v[0]:.4f} {v[1]:.4f} {v[2]:.4f} mm; {euler} = {v[3]:.5f} {v[4]:.5f} {v[5]:.5f} deg; "
        f"quaternion (w x y z) = {q[0]:.8f} {q[1]:.8f} {q[2]:.8f} {q[3]:.8f}"
    )


def _print_residuals(data: Any, limit: int = 30) -> None:
    import numpy as np
    from rich.table import Table

    n = len(data.distance)
    order = np.arange(n) if n <= limit else np.argsort(-data.distance, kind="stable")[:10]
    title = "residuals (mm)" if n <= limit else f"the 10 largest of {n} residuals (mm)"
    table = Table(title=title)
    for col in ("point", "dx", "dy", "dz", "distance", ""):
        table.add_column(col, justify="right")
    for i in order:
        d = data.residual[i]
        flag = "outlier" if data.outlier[i] else ""
        table.add_row(data.labels[i], f"{d[0]:.4f}", f"{d[1]:.4f}", f"{d[2]:.4f}", f"{data.distance[i]:.4f}", flag)
    console.print(table)


@contextmanager
def _about(path: Path) -> Iterator[None]:
    """Name ``path`` in an InputError raised about its data (a fit refused, points unpaired)."""
    try:
        yield
    except InputError as exc:
        if str(exc).startswith(str(path)):
            raise
        raise InputError(f"{path}: {exc}") from None


def _emit_json(obj: dict[str, Any]) -> None:
    import json

    typer.echo(json.dumps(obj, indent=2, sort_keys=True))


@calibrate_app.command("tcp")
def calibrate_tcp_cmd(
    csv_file: Annotated[Path, typer.Argument(help="Flange poses (x,y,z mm + quaternion or angles) or joints.")],
    robot: _RobotOpt = None, angles: _AnglesOpt = None, joint_units: _JointUnitsOpt = "deg",
    min_spread: Annotated[float, typer.Option(help="Refuse poses whose rotation spread is below this (rad).")] = 0.05,
    euler: _EulerOpt = "rpy_deg", write: _WriteOpt = None, key: _TcpKeyOpt = None,
    max_rms: _MaxRmsOpt = 1.0, force: _ForceOpt = False, html: _HtmlOpt = None, as_json: _JsonOpt = False,
) -> None:
    """Tool centre point from N >= 4 poses touching one fixed point (pivot calibration).

    Rows with role z or x (moves along the tool's Z or X from the last pivot row, without turning)
    add the orientation (TCP&Z, TCP&Z,X). The result is in RobSim's flange frame (tool0, z out),
    whatever the pendant's flange convention (KUKA poses, --angles kuka, are in $FLANGE, x out).
    """
    import math

    import numpy as np

    from robsim import calibrate as cal
    from robsim import spatial

    if not (math.isfinite(min_spread) and min_spread >= 0):
        raise InputError(f"--min-spread must be a finite number >= 0 (rad), got {min_spread!r}.")
    target = _target(write, key, default_key="tool.tcp", allowed=("tool.tcp",), max_rms=max_rms, force=force)
    rob = _robot(robot, target)
    m = cal.read_measurements(csv_file, angle_set=angles, joint_units=joint_units, robot=rob)  # type: ignore[arg-type]
    X = _flange_poses(m, rob)
    roles = np.asarray(m.roles)
    piv = X[roles == "pivot"]
    z = X[roles == "z"]
    x = X[roles == "x"]
    if len(piv) < 4:
        raise InputError(f"{m.path} has {len(piv)} pivot row(s) (role pivot or empty) and {len(z) + len(x)} z/x "
                         "row(s); a TCP calibration needs at least 4 pivot rows.")
    with _about(csv_file):
        r = cal.calibrate_tcp(piv, X_BF_z=z if len(z) else None, X_BF_x=x if len(x) else None, min_spread=min_spread)
    # the pendant's flange: the file's (poses) or the robot's (joint values through its kinematics)
    X_FN, native_set = (m.X_FN, m.angle_set) if m.kind == "poses" or rob is None else (rob.X_FN, rob.brand)
    native = not np.allclose(X_FN, np.eye(4))
    X_NT = spatial.invert(X_FN) @ r.X_FT
    if as_json:
        out = {
            "method": r.method,
            "t_FT_mm": (r.t_FT * 1e3).tolist(),
            "std_t_FT_mm": (r.std_t_FT * 1e3).tolist(),
            "X_FT": r.X_FT.tolist(),
            "point_B_mm": (r.c_B * 1e3).tolist(),
            "rms_mm": r.rms * 1e3,
            "sigma_mm": r.sigma * 1e3,
            "spread_rad": r.spread,
            "residuals_mm": (r.residuals * 1e3).tolist(),
        }
        if native:
            out["X_NT"] = X_NT.tolist()
        _emit_json(out)
    else:
        s = r.std_t_FT * 1e3
        _say(f"TCP ({r.method}, {len(piv)} poses) in the flange (tool0, z out):")
        _say(f"  {_calib_pose_text(r.X_FT, euler)}")
        if native and native_set is not None and native_set in spatial.ANGLE_SETS:
            v = spatial.vendor_from_pose(X_NT, native_set)
            angles = (" (the pivot finds no orientation)" if r.method == "pivot"
                      else f", {v[3]:.5f} {v[4]:.5f} {v[5]:.5f} deg ({native_set} angles)")
            _say(f"  in the pendant's own flange frame ($TOOL): {v[0]:.4f} {v[1]:.4f} {v[2]:.4f} mm{angles}")
        _say(f"  +/- {s[0]:.4f} {s[1]:.4f} {s[2]:.4f} mm (1 sigma)")
        _say(
            f"  fixed point in the base: {r.c_B[0] * 1e3:.4f} {r.c_B[1] * 1e3:.4f} {r.c_B[2] * 1e3:.4f} mm; "
            f"RMS {r.rms * 1e3:.4f} mm, max {r.distances.max() * 1e3:.4f} mm, noise {r.sigma * 1e3:.4f} mm, "
            f"rotation spread {np.degrees(r.spread):.1f} deg",
        )
        if r.method != "pivot":
            extra = f"; X-Z angle {np.degrees(r.xz_angle):.3f} deg" if r.method == "TCP&Z,X" else ""
            turn = np.degrees(np.nanmax([r.z_skew, r.x_skew]))
            _say(f"  moves turned by at most {turn:.4f} deg{extra}")
        _print_residuals(cal.residual_data(r))
    if target is not None:
        target.write(r.X_FT, rms=r.rms, how=f"TCP, {r.method}", sources=[csv_file],
                     position_only=r.method == "pivot", as_json=as_json)
    if html is not None:
        cal.write_residual_html(html, r)


def _measure(path: Path, *, robot: Robot | None, angles: str | None, joint_units: str) -> Any:
    from robsim import calibrate as cal

    return cal.read_measurements(path, angle_set=angles, joint_units=joint_units, robot=robot)  # type: ignore[arg-type]


def _report_fit(f: Any, *, what: str, euler: str, as_json: bool) -> None:
    from robsim import calibrate as cal

    if as_json:
        _emit_json(
            {
                "X": f.X.tolist(),
                "rms_mm": f.rms * 1e3,
                "rms_all_mm": f.rms_all * 1e3,
                "max_mm": f.max_distance * 1e3,
                "sigma_mm": f.sigma * 1e3,
                "std_origin_mm": (f.std_origin * 1e3).tolist(),
                "std_angle_deg": [float(a) * 57.29577951308232 for a in f.std_angle],
                "outliers": [int(i) for i in f.outliers.nonzero()[0]],
                "inliers": int(f.inliers.sum()),
                "residuals_mm": (f.residuals * 1e3).tolist(),
                "labels": f.labels,
            }
        )
        return
    import numpy as np

    _say(f"{what} ({int(f.inliers.sum())} of {len(f.inliers)} points used):")
    _say(f"  {_calib_pose_text(f.X, euler)}")
    so, sa = f.std_origin * 1e3, np.degrees(f.std_angle)
    _say(
        f"  +/- {so[0]:.4f} {so[1]:.4f} {so[2]:.4f} mm, {sa[0]:.5f} {sa[1]:.5f} {sa[2]:.5f} deg (1 sigma); "
        f"RMS {f.rms * 1e3:.4f} mm, max {f.max_distance * 1e3:.4f} mm, noise {f.sigma * 1e3:.4f} mm; "
        f"{int(f.outliers.sum())} outlier(s)",
    )
    _print_residuals(cal.residual_data(f))


def _frame_of_measurements(target: _Target | None, m: Any, measured_in: str | None) -> Any:
    """``X_WM``, the measuring frame in the world (None without a target), or InputError when a
    result is to be written and the measuring frame is unknown."""
    import numpy as np

    frame = _measuring_frame(m, measured_in)
    if target is None:
        return None
    if frame is None:
        raise InputError(f"{m.path} holds plain x, y, z points in a frame it does not name; say --measured-in robot "
                         "(the robot's base, as its pendant shows it) or --measured-in world; nothing written.")
    return target.cell.X_WC if frame == "robot" else np.eye(4)


def _work_frame_write(target: _Target | None, X_WM: Any, X_MN: Any, *, nominal: str | None = None, **kw: Any) -> None:
    """Write a frame found in the measuring frame (``X_MN``) into a world-chain key of the cell."""
    if target is None:
        return
    from robsim import calibrate as cal

    target.write(cal.cell_key_pose(target.cell, target.key, X_WM @ X_MN, nominal=nominal), **kw)


@calibrate_app.command("frame")
def calibrate_frame_cmd(
    nominal: Annotated[Path, typer.Argument(help="Nominal (CAD) points, x,y,z mm in the frame being calibrated.")],
    measured: Annotated[Path, typer.Argument(help="Measured points (mm), or poses/joints touched with --tcp.")],
    tcp: _TcpOpt = None, robot: _RobotOpt = None, angles: _AnglesOpt = None, joint_units: _JointUnitsOpt = "deg",
    measured_in: _MeasuredInOpt = None,
    nominal_in: Annotated[
        str | None,
        typer.Option("--nominal-in", help="Frame of the nominal points when it lies below the key's: user, object "
                                          "or workpiece (the CAD frame); the cell's poses in between are kept."),
    ] = None,
    reject_outliers: Annotated[bool, typer.Option(help="Refit without the outliers.")] = False,
    outlier_k: Annotated[float, typer.Option(help="Outlier threshold in robust sigmas.")] = 5.0,
    euler: _EulerOpt = "rpy_deg", write: _WriteOpt = None, key: _WorkKeyOpt = None,
    max_rms: _MaxRmsOpt = 1.0, force: _ForceOpt = False, html: _HtmlOpt = None, as_json: _JsonOpt = False,
) -> None:
    """Work object from N >= 3 nominal points and the same points measured (best fit, SVD).

    Points pair by a name column when both files have one, else by order. With --write the
    result is mapped into the frame of the key (the robot's base is placed by the cell's
    robot.base).
    """
    import numpy as np

    from robsim import calibrate as cal

    target = _target(write, key, default_key=None, allowed=_WORK_KEYS, max_rms=max_rms, force=force)
    if nominal_in is not None and nominal_in not in cal.NOMINAL_FRAMES:
        raise InputError(f"--nominal-in must be one of {', '.join(cal.NOMINAL_FRAMES)}, got {nominal_in!r}.")
    if target is not None and nominal_in is not None:
        cal.cell_key_pose(target.cell, target.key, np.eye(4), nominal=nominal_in)  # refuse before the fit
    rob = _robot(robot, target)
    m_nom = _measure(nominal, robot=None, angles=None, joint_units="deg")
    if m_nom.kind != "points":
        raise InputError(f"{nominal} holds {m_nom.kind}; the nominal file holds x, y, z points (mm).")
    m_meas = _measure(measured, robot=rob, angles=angles, joint_units=joint_units)
    X_WM = _frame_of_measurements(target, m_meas, measured_in)
    P_meas = cal.points_from_measurements(m_meas, t_FT=_parse_tcp(tcp), robot=rob)
    with _about(measured):
        P_nom, P_meas, labels = cal.pair_points(m_nom.P, P_meas, labels_nom=m_nom.labels, labels_meas=m_meas.labels)
        f = cal.fit_frame(P_nom, P_meas, reject_outliers=reject_outliers, outlier_k=outlier_k, labels=labels)
    _report_fit(f, what="work object in the measuring frame", euler=euler, as_json=as_json)
    _work_frame_write(target, X_WM, f.X, nominal=nominal_in, rms=f.rms, how="best fit",
                      sources=[nominal, measured], extra=f"{int(f.outliers.sum())} outlier(s)", as_json=as_json)
    if html is not None:
        cal.write_residual_html(html, f)


@calibrate_app.command("three-point")
def calibrate_three_point_cmd(
    points: Annotated[Path, typer.Argument(help="3 rows: origin, a point on X, a point in the XY plane.")],
    tcp: _TcpOpt = None, robot: _RobotOpt = None, angles: _AnglesOpt = None, joint_units: _JointUnitsOpt = "deg",
    measured_in: _MeasuredInOpt = None,
    euler: _EulerOpt = "rpy_deg", write: _WriteOpt = None, key: _WorkKeyOpt = None, as_json: _JsonOpt = False,
) -> None:
    """Work object (user frame) by the 3-point method."""
    from robsim import calibrate as cal

    target = _target(write, key, default_key=None, allowed=_WORK_KEYS, max_rms=1.0, force=False)
    rob = _robot(robot, target)
    m = _measure(points, robot=rob, angles=angles, joint_units=joint_units)
    X_WM = _frame_of_measurements(target, m, measured_in)
    P = cal.points_from_measurements(m, t_FT=_parse_tcp(tcp), robot=rob)
    if len(P) != 3:
        raise InputError(f"{points} must hold exactly 3 points (origin, X, XY plane), got {len(P)}.")
    with _about(points):
        r = cal.frame_from_three_points(P[0], P[1], P[2])
    if as_json:
        _emit_json({"X": r.X.tolist(), "x_length_mm": r.x_length * 1e3, "y_distance_mm": r.y_distance * 1e3})
    else:
        _say("work object (3 points) in the measuring frame:")
        _say(f"  {_calib_pose_text(r.X, euler)}")
        _say(
            f"  X point {r.x_length * 1e3:.3f} mm from the origin, XY point {r.y_distance * 1e3:.3f} mm from the X axis",
        )
    _work_frame_write(target, X_WM, r.X, rms=0.0, how="3 points", sources=[points], as_json=as_json)


@calibrate_app.command("base")
def calibrate_base_cmd(
    world: Annotated[Path, typer.Argument(help="Points measured by a tracker/CMM in the world (mm).")],
    robot_points: Annotated[
        Path,
        typer.Argument(
            help="The same points reached by the robot: points in the base (mm), or flange poses / joints with --tcp."
        ),
    ],
    tcp: _TcpOpt = None, robot: _RobotOpt = None, angles: _AnglesOpt = None, joint_units: _JointUnitsOpt = "deg",
    reject_outliers: Annotated[bool, typer.Option(help="Refit without the outliers.")] = False,
    outlier_k: Annotated[float, typer.Option(help="Outlier threshold in robust sigmas.")] = 5.0,
    euler: _EulerOpt = "rpy_deg", write: _WriteOpt = None, key: _BaseKeyOpt = None,
    max_rms: _MaxRmsOpt = 1.0, force: _ForceOpt = False, html: _HtmlOpt = None, as_json: _JsonOpt = False,
) -> None:
    """Robot base in the world from tracker-measured points vs the same points reached by the robot.

    The fit places the robot's controller base frame (its pendant's base); --write turns it into
    robot.base, the robot's mounting face.
    """
    from robsim import calibrate as cal

    target = _target(write, key, default_key="robot.base", allowed=("robot.base",), max_rms=max_rms, force=force)
    rob = _robot(robot, target)
    m_w = _measure(world, robot=None, angles=None, joint_units="deg")
    if m_w.kind != "points":
        raise InputError(f"{world} holds {m_w.kind}; the world file holds x, y, z points (mm) from a tracker or CMM.")
    m_b = _measure(robot_points, robot=rob, angles=angles, joint_units=joint_units)
    P_B = cal.points_from_measurements(m_b, t_FT=_parse_tcp(tcp), robot=rob)
    with _about(robot_points):
        P_B, P_W, labels = cal.pair_points(P_B, m_w.P, labels_nom=m_b.labels, labels_meas=m_w.labels,
                                           names=("robot", "world"))
        f = cal.base_from_points(P_W, P_B, reject_outliers=reject_outliers, outlier_k=outlier_k, labels=labels)
    _report_fit(f, what="robot base (the controller's base frame) in the world", euler=euler, as_json=as_json)
    if target is not None:
        target.write(cal.cell_key_pose(target.cell, "robot.base", f.X), rms=f.rms, how="tracker fit",
                     sources=[world, robot_points], extra=f"{int(f.outliers.sum())} outlier(s)", as_json=as_json)
    if html is not None:
        cal.write_residual_html(html, f)

