"""Write and read back a 100,000-point program in every language; print points/s each direction.

Target (issue 5, ``targets.yaml``): >= 200,000 points/s for writing and for reading in every
language; exit 1 when one is missed. Run:

    PYTHONPATH=src python benchmarks/bench_post.py [N] [lang ...]

The program is built with ``program_from_plan`` (no robot: configuration flags of every brand are
given as arrays), one joint move then linear moves along a zig-zag with a circle every 100 points,
blending 1 mm, a torch on/off pair. Building the program is timed separately. Times are the best of
three runs in CPU seconds of this process (``time.process_time``), because the machine is shared.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from _targets import Scorecard
from robsim import post
from robsim import spatial as sp
from robsim.program import SetDO, Speed, Tool, WorkObject, program_from_plan

REPEAT = 3


def plan(N: int) -> tuple[np.ndarray, np.ndarray, str, dict[str, np.ndarray]]:
    k = np.arange(N)
    X = np.broadcast_to(sp.pose(sp.rot_x(np.pi)), (N, 4, 4)).copy()
    X[:, 0, 3] = 0.2 + 0.0001 * k
    X[:, 1, 3] = 0.05 * np.sin(k / 50.0)
    X[:, 2, 3] = 0.1 + 0.01 * np.cos(k / 70.0)
    X[:, :3, :3] = X[:, :3, :3] @ sp.rot_z(0.2 * np.sin(k / 300.0))
    q = np.tile(np.radians([10.0, 20.0, 15.0, 5.0, 40.0, 30.0]), (N, 1)) + 1e-5 * k[:, None]
    codes = np.full(N, "L")
    codes[0] = "J"
    codes[99::100] = "V"
    codes[100::100] = "C"
    codes[-1] = "L"
    if codes[-2] == "V":
        codes[-2] = "L"
    z = np.zeros(N, dtype=np.int64)
    cfg = {"cf1": z, "cf4": z, "cf6": z, "cfx": z, "S": np.full(N, 2), "T": z,
           "config": np.full(N, "N U T, 0, 0, 0"),
           "shoulder_bit": z, "elbow_bit": z, "wrist_bit": z}  # yaskawa, staubli, mitsubishi, kawasaki derive theirs
    return X, q, "".join(codes.tolist()), cfg


def main() -> int:
    card = Scorecard(__file__)
    N = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    langs = sys.argv[2:] or post.names()
    X, q, codes, cfg = plan(N)
    t0 = time.process_time()
    prog = program_from_plan("BENCH", X, q, tool=Tool("torch", sp.pose(t=[0, 0, 0.2]), 2.0),
                             wobj=WorkObject("table", sp.pose(sp.rot_z(0.5), [0.8, 0, 0.3])), motion=codes,
                             speed=Speed(0.02), zone=np.full(N, 0.001), configs=cfg,
                             events=[(1, SetDO(1, True)), (N - 2, SetDO(1, False))])
    t_build = time.process_time() - t0
    print(f"program_from_plan: {N} points in {t_build:.3f} s ({N / t_build:,.0f} points/s)")
    print(f"{'lang':8s} {'write s':>8s} {'write pts/s':>12s} {'read s':>8s} {'read pts/s':>12s} {'MB':>6s}")
    for lang in langs:
        mod = post.module(lang)
        tw = tr = float("inf")
        for _ in range(REPEAT):  # best of REPEAT, CPU time of this process (the machine is shared)
            t0 = time.process_time()
            out = mod.write(prog)
            tw = min(tw, time.process_time() - t0)
            files = dict(out)
            t0 = time.process_time()
            back = mod.read(files)
            tr = min(tr, time.process_time() - t0)
        mb = sum(len(t) for t in files.values()) / 1e6
        n_back = sum(1 for _ in back.moves())
        print(f"{lang:8s} {tw:8.3f} {N / tw:12,.0f} {tr:8.3f} {N / tr:12,.0f} {mb:6.1f}  ({len(files)} files, "
              f"{n_back} moves read)")
        card.add("write", N / tw, lang)
        card.add("read", N / tr, lang)
    return card.finish()


if __name__ == "__main__":
    raise SystemExit(main())
