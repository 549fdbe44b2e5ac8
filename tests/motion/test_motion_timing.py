"""Timing (toppra process moves, ruckig PTP), the Trajectory: limits, TCP speed, CSV, plots."""

from __future__ import annotations

import math

import numpy as np
import pytest

from _motion_cases import X_FT_STRAIGHT, X_FT_TORCH, circle, line_through_wrist_singularity
from robsim import robots
from robsim.errors import InputError
from robsim.motion import moves, solve, timing
from robsim.motion.trajectory import Trajectory


@pytest.fixture(scope="module")
def irb2400():
    return robots.load("abb_irb2400_10")


@pytest.fixture(scope="module")
def line_traj(irb2400):
    X_BT = line_through_wrist_singularity(irb2400, n=1001)
    plan = solve.plan_path(irb2400, X_BT, X_FT=X_FT_TORCH)
    assert plan.ok
    arc = moves.arc_length(plan.X_BT)
    tr = timing.time_path(plan.q, max_speed=irb2400.max_speed, max_accel=irb2400.max_accel, arc=arc, tcp_speed=0.25)
    return tr.with_tcp(irb2400, X_FT_TORCH)


def _at_speed(tr: Trajectory, ramp: float = 0.2) -> np.ndarray:
    return (tr.t > tr.t[0] + ramp) & (tr.t < tr.t[-1] - ramp)


def test_process_move_holds_tcp_speed_within_limits(irb2400, line_traj):
    tr = line_traj
    v_ratio, a_ratio = tr.limit_ratios(irb2400.max_speed, irb2400.max_accel)
    assert v_ratio <= 1.005 and a_ratio <= 1.005
    mid = _at_speed(tr)
    assert mid.sum() > 100
    err = np.abs(tr.tcp_speed[mid] / 0.25 - 1.0).max()
    assert err < 0.01, err
    # 1 m at 250 mm/s: 4 s plus a short ramp at each end
    assert 4.0 < tr.duration < 4.3
    # the TCP follows the line: the robot's TCP position stays on the segment
    p = tr.X_BT[:, :3, 3]
    assert np.abs(p[:, 0] - p[0, 0]).max() < 1e-4 and np.abs(p[:, 2] - p[0, 2]).max() < 1e-4


def test_circle_at_speed_and_joint_limited_speed(irb2400):
    X_BT = circle(n=629)
    plan = solve.plan_path(irb2400, X_BT, X_FT=X_FT_STRAIGHT)
    assert plan.ok
    arc = moves.arc_length(plan.X_BT)
    tr = timing.time_path(plan.q, max_speed=irb2400.max_speed, max_accel=irb2400.max_accel, arc=arc, tcp_speed=0.1)
    tr = tr.with_tcp(irb2400, X_FT_STRAIGHT)
    v_ratio, a_ratio = tr.limit_ratios(irb2400.max_speed, irb2400.max_accel)
    assert v_ratio <= 1.005 and a_ratio <= 1.005
    assert np.abs(tr.tcp_speed[_at_speed(tr)] / 0.1 - 1.0).max() < 0.01
    # asking for 5 m/s: the joints limit the speed, and the limits still hold
    fast = timing.time_path(plan.q, max_speed=irb2400.max_speed, max_accel=irb2400.max_accel, arc=arc, tcp_speed=5.0)
    v_ratio, a_ratio = fast.limit_ratios(irb2400.max_speed, irb2400.max_accel)
    assert v_ratio <= 1.005 and a_ratio <= 1.005
    assert max(v_ratio, a_ratio) > 0.95  # some joint limit is active
    assert fast.tcp_speed.max() < 5.0


def test_ptp_is_time_optimal_and_within_limits(irb2400):
    q0 = np.zeros(6)
    q1 = np.radians([90.0, -30.0, 40.0, 180.0, 90.0, -200.0])
    v, a = irb2400.max_speed, irb2400.max_accel
    tr = timing.time_ptp(q0, q1, max_speed=v, max_accel=a)
    np.testing.assert_allclose(tr.q[0], q0, atol=1e-12)
    np.testing.assert_allclose(tr.q[-1], q1, atol=1e-9)
    v_ratio, a_ratio = tr.limit_ratios(v, a)
    assert v_ratio <= 1.005 and a_ratio <= 1.005
    # bound: each joint needs at least |dq|/v + v/a (trapezoid); jerk limits add a little
    lower = np.max(np.abs(q1 - q0) / v)
    assert lower < tr.duration < lower * 1.6
    # jerk-limited: acceleration changes at most by jmax*dt per sample
    jmax = timing.default_jerk(a)
    dacc = np.abs(np.diff(tr.qdd, axis=0)) / np.diff(tr.t)[:, None]
    assert np.all(dacc <= jmax * 1.01)
    with pytest.raises(InputError):
        timing.time_ptp(q0, q1, max_speed=-v, max_accel=a)


def test_resample_and_csv(line_traj, tmp_path):
    tr = line_traj
    r = tr.resample(50.0)
    assert r.t[1] - r.t[0] == pytest.approx(0.02)
    assert r.t[-1] == pytest.approx(tr.t[-1])
    # resampled joints agree with the original at the original's own times
    back = r.resample(t=tr.t[::7])
    np.testing.assert_allclose(back.q, tr.q[::7], atol=1e-4)  # 20 ms cubic Hermite
    up = tr.resample(dt=0.001)
    np.testing.assert_allclose(up.resample(t=tr.t).q, tr.q, atol=1e-9)
    p = r.to_csv(tmp_path / "trajectory.csv")
    lines = p.read_text().splitlines()
    assert lines[0] == "t,j1,j2,j3,j4,j5,j6"
    data = np.loadtxt(p, delimiter=",", skiprows=1)
    np.testing.assert_allclose(data[:, 0], r.t)
    np.testing.assert_allclose(data[:, 1:], r.q, rtol=0, atol=0)
    p2 = r.to_csv(tmp_path / "trajectory_deg.csv", units="mm_deg", full=True)
    head = p2.read_text().splitlines()[0].split(",")
    assert head[:2] == ["t_s", "j1_deg"] and "tcp_mm_s" in head and head[-1] == "instruction"
    d2 = np.loadtxt(p2, delimiter=",", skiprows=1)
    np.testing.assert_allclose(d2[:, 1:7], np.degrees(r.q))
    np.testing.assert_allclose(d2[:, head.index("tcp_mm_s")], r.tcp_speed * 1000)
    with pytest.raises(InputError):
        r.to_csv(tmp_path / "x.csv", units="furlongs")
    with pytest.raises(InputError):
        r.resample()


def test_profile_plots(irb2400, line_traj, tmp_path):
    out = line_traj.resample(100.0).plot(
        html=tmp_path / "profiles.html", png=tmp_path / "profiles.png", max_speed=irb2400.max_speed,
        max_accel=irb2400.max_accel, joint_limits=irb2400.joint_limits,
    )  # fmt: skip
    html = out["html"].read_text()
    assert 'id="robsim-profiles"' in html and "J6 limit" in html and "TCP speed" in html
    assert out["png"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # deterministic: the same input gives the same file
    again = line_traj.resample(100.0).plot(html=tmp_path / "again.html", max_speed=irb2400.max_speed)
    first = line_traj.resample(100.0).plot(html=tmp_path / "first.html", max_speed=irb2400.max_speed)
    assert again["html"].read_bytes() == first["html"].read_bytes()


def test_concatenate_and_segment_times(irb2400):
    v, a = irb2400.max_speed, irb2400.max_accel
    t1 = timing.time_ptp(np.zeros(6), np.full(6, 0.5), max_speed=v, max_accel=a, name="first")
    t2 = timing.time_ptp(np.full(6, 0.5), np.zeros(6), max_speed=v, max_accel=a, name="second")
    tr = Trajectory.concatenate([t1, t2])
    assert tr.segment_names == ["first", "second"]
    assert tr.duration == pytest.approx(t1.duration + t2.duration)
    st = tr.segment_times()
    assert st["first"] == pytest.approx(t1.duration) and st["second"] == pytest.approx(t2.duration)
    assert np.all(np.diff(tr.t) > 0)
    assert math.isclose(tr.t[-1], tr.duration)


def test_instruction_index_follows_the_path(irb2400, line_traj):
    ins = line_traj.instruction
    assert ins[0] == 0 and ins[-1] == 1000
    assert np.all(np.diff(ins) >= 0)
    # at constant speed the point index grows linearly with time: 1 mm per 4 ms at 250 mm/s
    mid = _at_speed(line_traj)
    rate = np.polyfit(line_traj.t[mid], ins[mid], 1)[0]
    assert rate == pytest.approx(250.0, rel=0.01)
