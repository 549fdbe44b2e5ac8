"""robsim.dynamics.trajectory_torques: the torques a job hands its report and its live view."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from robsim import dynamics, robots
from robsim.motion.trajectory import Trajectory


def test_trajectory_torques_are_inverse_dynamics_with_the_payload() -> None:
    r = robots.load("abb_irb2400_10")
    t = np.array([0.0, 0.1, 0.2])
    q = np.radians([[0.0, 10.0, 20.0, 0.0, 30.0, 0.0], [1.0, 11.0, 19.0, 1.0, 31.0, 1.0], [2.0, 12.0, 18.0, 2.0, 32.0, 2.0]])
    traj = Trajectory(t=t, q=q, qd=np.full((3, 6), 0.17), qdd=np.full((3, 6), 0.5))
    tq = dynamics.trajectory_torques(r, traj, payload_mass=3.0, payload_com=(0.05, 0.0, 0.2))
    model = dynamics.build_model(r, payload_mass=3.0, payload_com=(0.05, 0.0, 0.2))
    want = dynamics.inverse_dynamics(model, q, traj.qd, traj.qdd, t=t)
    assert tq is not None and tq.estimated == want.estimated and tq.limits is None
    np.testing.assert_array_equal(tq.t, t)
    np.testing.assert_array_equal(tq.tau, want.tau)
    # 3 kg more at the flange: a heavier J2 load (the arm reaches forward at q2 = 10 deg)
    bare = dynamics.trajectory_torques(r, traj)
    assert bare is not None and abs(tq.tau[0, 1]) > abs(bare.tau[0, 1]) + 3.0 * 9.8 * 0.5


def test_no_trajectory_no_torques() -> None:
    r = robots.load("abb_irb2400_10")
    assert dynamics.trajectory_torques(r, None) is None
    no_samples = SimpleNamespace(t=np.zeros(0), q=np.zeros((0, 6)), qd=np.zeros((0, 6)), qdd=np.zeros((0, 6)))
    assert dynamics.trajectory_torques(r, no_samples) is None  # read by attribute, as the viewer did
