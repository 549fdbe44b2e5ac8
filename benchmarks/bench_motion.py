"""Motion planning speed: path-level IK (graph + DP) and timing, against the IK batch of the same poses.

Targets (issue 4, ``targets.yaml``): a 1,000-point path with 36 spin samples and 8 branches
(288,000 IK solutions) planned in under 0.5 s on one core; a 10,000-point path planned and timed in
under 3 s; exit 1 when one is missed.
Reference: ROS-I Descartes does the same graph with about 3.6 million IK calls; at IKFast's
~5 us per call that is ~18 s (kinematics.md section 3).

Run: PYTHONPATH=src python benchmarks/bench_motion.py
"""

from __future__ import annotations

import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))

from _motion_cases import X_FT_STRAIGHT, X_FT_TORCH, circle, line_through_wrist_singularity  # noqa: E402
from _targets import Scorecard  # noqa: E402
from robsim import robots, spatial  # noqa: E402
from robsim.motion import moves, solve, timing  # noqa: E402


def best_of(fn, repeat: int = 3) -> tuple[float, object]:
    best, out = math.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def ik_batch_time(robot, X_BT, X_FT, spins) -> float:
    X_BF = X_BT[:, None] @ spatial.pose(spatial.rot_z(spins))[None] @ spatial.invert(X_FT)
    t, _ = best_of(lambda: robot.ik(X_BF))
    return t


def main() -> int:
    card = Scorecard(__file__)
    r = robots.load("abb_irb2400_10")
    spins = solve.spin_samples(-math.pi, math.pi, math.radians(10.0))
    settings = solve.PlanSettings(suggest=False)
    print(f"robot {r.id}, {spins.size} spin samples, {r.n_branches} branches, numpy {np.__version__}, "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")  # fmt: skip
    # warm up the numba IK kernel and the imports
    solve.plan_path(r, line_through_wrist_singularity(r, n=20), X_FT=X_FT_TORCH, spins=spins, settings=settings)
    timing.time_path(np.zeros((3, 6)) + np.arange(3)[:, None] * 0.01, max_speed=r.max_speed, max_accel=r.max_accel)

    for name, X_BT, X_FT in (
        ("1 m line, 1,000 points", line_through_wrist_singularity(r, n=1000), X_FT_TORCH),
        ("200 mm circle, 1,000 points", circle(n=1000), X_FT_STRAIGHT),
    ):
        t_plan, plan = best_of(lambda X_BT=X_BT, X_FT=X_FT: solve.plan_path(r, X_BT, X_FT=X_FT, spins=spins,
                                                                          settings=settings))  # fmt: skip
        t_ik = ik_batch_time(r, X_BT, X_FT, spins)
        n_ik = X_BT.shape[0] * spins.size * r.n_branches
        print(f"{name}: plan {t_plan * 1e3:.0f} ms for {n_ik:,} IK solutions; "
              f"IK batch alone {t_ik * 1e3:.0f} ms; plan / IK = {t_plan / t_ik:.1f}; status {plan.worst}")  # fmt: skip
        card.add("plan_1000_points", t_plan, name.split(",")[0])

    for name, X_BT, X_FT, v in (
        ("1 m line, 10,000 points", line_through_wrist_singularity(r, n=10000), X_FT_TORCH, 0.1),
        ("200 mm circle, 10,000 points", circle(n=10000), X_FT_STRAIGHT, 0.05),
    ):

        def job(X_BT=X_BT, X_FT=X_FT, v=v):
            t0 = time.perf_counter()
            plan = solve.plan_path(r, X_BT, X_FT=X_FT, spins=spins, settings=settings)
            t1 = time.perf_counter()
            tr = timing.time_path(plan.q, max_speed=r.max_speed, max_accel=r.max_accel,
                                  arc=moves.arc_length(plan.X_BT), tcp_speed=v)  # fmt: skip
            return plan, tr, t1 - t0, time.perf_counter() - t1

        runs = [job() for _ in range(2)]
        plan, tr, t_plan, t_time = min(runs, key=lambda r: r[2] + r[3])
        t_all = t_plan + t_time
        t_ik = ik_batch_time(r, X_BT, X_FT, spins)
        vr, ar = tr.limit_ratios(r.max_speed, r.max_accel)
        print(f"{name}: plan + time {t_all:.2f} s: plan {t_plan:.2f} s, toppra {t_time:.2f} s; "
              f"IK batch alone {t_ik:.2f} s; total / IK = {t_all / t_ik:.1f}; cycle {tr.duration:.2f} s, "
              f"peak |qd|/vmax {vr:.3f}, |qdd|/amax {ar:.3f}; status {plan.worst}")  # fmt: skip
        card.add("plan_and_time_10000_points", t_all, name.split(",")[0])
    return card.finish()


if __name__ == "__main__":
    raise SystemExit(main())
