"""Timing: process moves at a TCP speed within joint limits (toppra), PTP moves with ruckig.

* :func:`time_path` parameterises a joint path that follows a tool path. The path is a cubic
  spline ``q(s)`` over a strictly increasing parameter; toppra (TOPP-RA, Pham and Pham 2018)
  finds the fastest ``s(t)`` under joint velocity and acceleration limits and under a TCP-speed
  limit. The TCP speed enters as one extra path coordinate, the TCP arc length, whose
  "velocity limit" is the commanded speed: ``d(arc)/dt <= v_tcp``. Where the joints allow it the
  TCP therefore moves at exactly the commanded speed; elsewhere (starts, stops, sharp
  re-orientations) the joints limit it and the report says so.
* :func:`time_ptp` makes a time-optimal, jerk-limited, rest-to-rest joint move with ruckig.

Limits are scaled by ``margin`` (default 0.99) before they are handed to the solvers so that
sampling and interpolation never push the result past the true limits.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robsim.errors import InputError, PlanningError
from robsim.motion.trajectory import Trajectory
from robsim.spatial import FloatArray

__all__ = ["time_path", "time_ptp", "default_jerk"]


def default_jerk(max_accel: ArrayLike) -> FloatArray:
    """Jerk limit (rad/s^3) used when a robot publishes none: ``max_accel / 0.05 s`` (an estimate)."""
    return np.asarray(max_accel, dtype=np.float64) / 0.05


def _limits(n: int, vmax: ArrayLike, amax: ArrayLike, margin: float) -> tuple[FloatArray, FloatArray]:
    v = np.broadcast_to(np.asarray(vmax, dtype=np.float64), (n,)) * margin
    a = np.broadcast_to(np.asarray(amax, dtype=np.float64), (n,)) * margin
    if not (np.all(np.isfinite(v)) and np.all(v > 0) and np.all(np.isfinite(a)) and np.all(a > 0)):
        raise InputError("joint velocity and acceleration limits must be positive and finite.")
    return v, a


def time_path(
    q: ArrayLike,
    *,
    max_speed: ArrayLike,
    max_accel: ArrayLike,
    arc: ArrayLike | None = None,
    tcp_speed: float | None = None,
    dt: float = 0.004,
    margin: float = 0.99,
    gridpoints: int | None = None,
    name: str = "path",
) -> Trajectory:
    """Time a joint path, rest to rest, as fast as the limits allow.

    Parameters
    ----------
    q : (N, n) float — joints along the path, rad (N >= 2).
    max_speed, max_accel : (n,) float — joint limits, rad/s and rad/s^2.
    arc : (N,) float, optional — TCP arc length at each point, m (non-decreasing). Needed with
        ``tcp_speed``.
    tcp_speed : float, optional — TCP speed limit, m/s; the process speed.
    dt : float — sample period of the returned trajectory, s.
    margin : float — fraction of the limits handed to toppra.
    gridpoints : int, optional — largest number of toppra grid points (default 8000; the grid
        has two points per path interval up to that).
    name : str — segment name.

    Returns
    -------
    Trajectory — samples every ``dt`` (plus the end), ``instruction`` = index of the path point
    last passed, ``process`` True, ``tcp_speed_cmd`` = ``tcp_speed``. ``tcp_speed`` of the
    trajectory is the rate of the arc-length coordinate (exact along the spline); use
    ``Trajectory.with_tcp`` for the speed from the robot's kinematics.
    """
    Q = np.asarray(q, dtype=np.float64)
    if Q.ndim != 2 or Q.shape[0] < 2 or not np.all(np.isfinite(Q)):
        raise InputError(f"time_path needs an (N >= 2, n) array of finite joints, got shape {Q.shape}.")
    N, n = Q.shape
    v, a = _limits(n, max_speed, max_accel, margin)
    if tcp_speed is not None:
        if arc is None:
            raise InputError("time_path: tcp_speed needs the TCP arc length 'arc' of every point.")
        if not (np.isfinite(tcp_speed) and tcp_speed > 0):
            raise InputError(f"TCP speed must be positive, got {tcp_speed} m/s.")
    arc_a = None if arc is None else np.asarray(arc, dtype=np.float64).reshape(N)
    knots = _path_knots(Q, arc_a, tcp_speed)
    if knots is None:
        return _standstill(Q[0], name, tcp_speed)
    idx, ss, ways = knots
    jt, inst, t, X, Xd, Xdd = _toppra(ss, ways, n, v, a, tcp_speed, dt, margin, gridpoints, name)
    # which path point was passed last: invert s(t) through the arc coordinate or the joints
    s_t = _param_of_time(jt, t, inst)
    instruction = idx[np.clip(np.searchsorted(ss, s_t + 1e-12, side="right") - 1, 0, len(idx) - 1)]
    tcp = np.abs(Xd[:, n]) if X.shape[1] > n else None
    return Trajectory(
        t=t,
        q=X[:, :n],
        qd=Xd[:, :n],
        qdd=Xdd[:, :n],
        tcp_speed=tcp,
        instruction=instruction.astype(np.int64),
        segment_names=[name],
        process=np.ones(t.size, dtype=bool),
        tcp_speed_cmd=np.full(t.size, np.nan if tcp_speed is None else float(tcp_speed)),
    )


def _path_knots(Q: FloatArray, arc: FloatArray | None,
                tcp_speed: float | None) -> tuple[NDArray[np.int64], FloatArray, FloatArray] | None:
    """The spline's knots: the indices of the points kept, the path parameter at each (strictly
    increasing) and the waypoints (joints, plus the TCP arc length when the TCP speed is limited);
    None when nothing moves."""
    N = len(Q)
    # path parameter: TCP arc length, but strictly increasing also where only the joints move
    dq = np.abs(np.diff(Q, axis=0)).max(axis=1)
    darc = np.zeros(N - 1) if arc is None else np.maximum(np.diff(arc), 0.0)
    ds = darc + 1e-3 * dq  # smooth in both; 1 rad of joint motion adds 1 mm where the TCP stands still
    keep = np.concatenate([[True], ds > 1e-12])
    if keep.sum() < 2:
        return None
    ds = ds[keep[1:]]
    idx = np.flatnonzero(keep)
    ss = np.concatenate([[0.0], np.cumsum(ds)])
    ways = Q[idx]
    if tcp_speed is not None and arc is not None:
        ways = np.hstack([ways, (arc[idx] - arc[0])[:, None]])
    return idx, ss, ways


def _toppra(ss: FloatArray, ways: FloatArray, n: int, v: FloatArray, a: FloatArray, tcp_speed: float | None,
            dt: float, margin: float, gridpoints: int | None, name: str) -> tuple[Any, ...]:
    """The fastest parameterisation of the spline through ``ways`` at ``ss`` under the joint limits
    ``v``, ``a`` (already scaled by ``margin``) and the TCP speed, tightened until the samples keep
    the true limits. Returns toppra's trajectory and instance, the sample times and the samples'
    positions, velocities and accelerations."""
    import toppra as ta
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    path = ta.SplineInterpolator(ss, ways, bc_type="not-a-knot")
    npts = len(ss)
    limit = 8000 if gridpoints is None else int(gridpoints)
    # constraints hold exactly at grid points; a grid twice as fine as the knots keeps the
    # spline's curvature changes between knots from pushing accelerations past the limits
    m_grid = min(limit, 2 * npts - 1)
    grid = np.interp(np.linspace(0, npts - 1, m_grid), np.arange(npts), ss)
    v_true, a_true = v / margin, a / margin
    for _ in range(4):
        vlim = np.stack([-v, v], axis=1)
        alim = np.stack([-a, a], axis=1)
        if ways.shape[1] > n and tcp_speed is not None:  # the arc-length coordinate
            vlim = np.vstack([vlim, [-tcp_speed, tcp_speed]])
            alim = np.vstack([alim, [-1e9, 1e9]])
        inst = algo.TOPPRA(
            [constraint.JointVelocityConstraint(vlim), constraint.JointAccelerationConstraint(alim)],
            path,
            gridpoints=grid,
            parametrizer="ParametrizeConstAccel",
        )
        jt = inst.compute_trajectory(0.0, 0.0)
        if jt is None:
            raise PlanningError(f"{name}: toppra found no feasible time parameterisation (path too sharp for the limits).")
        t = _sample_times(float(jt.duration), dt)
        X = np.asarray(jt(t))
        Xd = np.asarray(jt(t, 1))
        Xdd = np.asarray(jt(t, 2))
        # between grid points the spline's curvature can still push a joint over; tighten and redo
        rv = float((np.abs(Xd[:, :n]) / v_true).max())
        ra = float((np.abs(Xdd[:, :n]) / a_true).max())
        if rv <= 1.0 and ra <= 1.0:
            break
        v = v / max(rv, 1.0) * 0.995
        a = a / max(ra, 1.0) * 0.995
    return jt, inst, t, X, Xd, Xdd


def _sample_times(T: float, dt: float) -> FloatArray:
    """0, dt, 2 dt, ... and the end time T itself."""
    t = dt * np.arange(int(np.floor(T / dt + 1e-9)) + 1, dtype=np.float64)
    return t if t[-1] >= T - 1e-12 else np.append(t, T)


def _param_of_time(jt: Any, t: FloatArray, inst: Any) -> FloatArray:
    """Path parameter s at times t from the toppra parameterisation (grid of s and sd)."""
    ss = np.asarray(inst.problem_data.gridpoints)
    sd = np.maximum(np.asarray(inst.problem_data.sd_vec, dtype=np.float64), 0.0)
    # constant acceleration between grid points: dt_i = 2 ds / (sd_i + sd_{i+1})
    dts = 2.0 * np.diff(ss) / np.maximum(sd[:-1] + sd[1:], 1e-12)
    tg = np.concatenate([[0.0], np.cumsum(dts)])
    return np.interp(t, tg, ss)


def _standstill(q0: FloatArray, name: str, tcp_speed: float | None) -> Trajectory:
    z = np.zeros((1, q0.size))
    return Trajectory(
        t=np.zeros(1), q=q0[None], qd=z, qdd=z, tcp_speed=np.zeros(1), instruction=np.zeros(1, dtype=np.int64),
        segment_names=[name], process=np.ones(1, dtype=bool),
        tcp_speed_cmd=np.full(1, np.nan if tcp_speed is None else float(tcp_speed)),
    )  # fmt: skip


def time_ptp(
    q0: ArrayLike,
    q1: ArrayLike,
    *,
    max_speed: ArrayLike,
    max_accel: ArrayLike,
    max_jerk: ArrayLike | None = None,
    dt: float = 0.004,
    margin: float = 0.99,
    speed_scale: float = 1.0,
    name: str = "ptp",
) -> Trajectory:
    """Time-optimal, jerk-limited, rest-to-rest joint move from ``q0`` to ``q1`` (ruckig).

    Parameters
    ----------
    q0, q1 : (n,) float — start and end joints, rad.
    max_speed, max_accel : (n,) float — rad/s, rad/s^2.
    max_jerk : (n,) float, optional — rad/s^3; :func:`default_jerk` when omitted.
    dt : float — sample period, s.
    speed_scale : float — fraction (0, 1] of the velocity limits (a PTP speed override).
    """
    from ruckig import InputParameter, Result, Ruckig
    from ruckig import Trajectory as RuckigTrajectory

    a0 = np.asarray(q0, dtype=np.float64).ravel()
    a1 = np.asarray(q1, dtype=np.float64).ravel()
    if a0.shape != a1.shape or not (np.all(np.isfinite(a0)) and np.all(np.isfinite(a1))):
        raise InputError(f"time_ptp needs two finite joint vectors of the same length, got {a0.shape}, {a1.shape}.")
    if not 0 < speed_scale <= 1:
        raise InputError(f"speed_scale must be in (0, 1], got {speed_scale}.")
    n = a0.size
    v, a = _limits(n, max_speed, max_accel, margin)
    j = default_jerk(a) if max_jerk is None else np.broadcast_to(np.asarray(max_jerk, dtype=np.float64), (n,)) * margin
    if np.allclose(a0, a1, atol=1e-12, rtol=0):
        return _standstill(a0, name, None)
    inp = InputParameter(n)
    inp.current_position = a0.tolist()
    inp.current_velocity = [0.0] * n
    inp.current_acceleration = [0.0] * n
    inp.target_position = a1.tolist()
    inp.target_velocity = [0.0] * n
    inp.target_acceleration = [0.0] * n
    inp.max_velocity = (v * speed_scale).tolist()
    inp.max_acceleration = a.tolist()
    inp.max_jerk = j.tolist()
    traj = RuckigTrajectory(n)
    res = Ruckig(n).calculate(inp, traj)
    if res not in (Result.Working, Result.Finished):
        raise PlanningError(f"{name}: ruckig could not compute the move ({res}).")
    T = float(traj.duration)
    t = _sample_times(T, dt)
    P = np.empty((t.size, n))
    V = np.empty((t.size, n))
    A = np.empty((t.size, n))
    for k, tk in enumerate(t):
        p_, v_, a_ = traj.at_time(float(tk))
        P[k], V[k], A[k] = p_, v_, a_
    return Trajectory(
        t=t, q=P, qd=V, qdd=A, instruction=np.zeros(t.size, dtype=np.int64), segment_names=[name],
        process=np.zeros(t.size, dtype=bool),
    )  # fmt: skip
