"""Calibration speed: a 1,000-point best fit and a 50-pose TCP calibration (targets: < 10 ms each).

Run: ``PYTHONPATH=src python benchmarks/bench_calibrate.py``. Prints the median and best of
repeated runs of the full public calls (validation, fit, residuals, uncertainty included); the
medians are checked against ``targets.yaml`` (exit 1 when one is missed).
"""

from __future__ import annotations

import math
import time

import numpy as np

from _targets import Scorecard
from robsim import calibrate, spatial

SIGMA = 0.05e-3


def _timeit(fn, repeat: int = 200) -> tuple[float, float]:
    fn()  # warm-up
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), float(np.min(times))


def main() -> int:
    card = Scorecard(__file__)
    rng = np.random.default_rng(0)

    X_true = spatial.pose(spatial.matrix_from_rotvec(rng.normal(size=3)), rng.uniform(-1, 1, 3))
    P = rng.uniform(-0.5, 0.5, (1000, 3))
    Q = P @ X_true[:3, :3].T + X_true[:3, 3] + rng.normal(scale=SIGMA, size=P.shape)

    t_FT = np.array([0.02, -0.01, 0.25])
    c_B = np.array([0.9, 0.1, 0.4])
    R = spatial.rot_x(math.pi) @ spatial.matrix_from_rotvec(rng.normal(size=(50, 3)) * 0.6)
    X_BF = spatial.pose(R, c_B - np.einsum("nij,j->ni", R, t_FT))
    X_BF[:, :3, 3] += rng.normal(scale=SIGMA, size=(50, 3))

    rows = [
        ("best_fit_1000_points", "frame_from_points, 1000 points", lambda: calibrate.frame_from_points(P, Q)),
        ("best_fit_1000_points", "fit_frame, 1000 points, reject_outliers",
         lambda: calibrate.fit_frame(P, Q, reject_outliers=True)),
        ("tcp_50_poses", "tcp_from_poses, 50 poses", lambda: calibrate.tcp_from_poses(X_BF)),
        (
            "tcp_50_poses",
            "calibrate_tcp, 50 poses + TCP&Z,X",
            lambda: calibrate.calibrate_tcp(
                X_BF,
                X_BF_z=X_BF[-1] @ spatial.transl([0, 0, 0.05]),
                X_BF_x=X_BF[-1] @ spatial.transl([0.05, 0, 0]),
            ),
        ),
    ]
    print(f"{'case':45s} {'median ms':>10s} {'best ms':>10s}")
    for figure, name, fn in rows:
        med, best = _timeit(fn)
        print(f"{name:45s} {med * 1e3:10.3f} {best * 1e3:10.3f}")
        card.add(figure, med * 1e3, name.split(",")[0])
    return card.finish()


if __name__ == "__main__":
    raise SystemExit(main())
