"""Load each NIST part and sample all of its edges at 0.5 mm: load time, edges/s, poses/s.

Run: ``PYTHONPATH=src python benchmarks/bench_paths.py [STEP files...]``. The load column is
``robsim.cad.load`` (the kernel reads in a child process, see ``robsim.cad._isolate``); the
in-process column reads the same file with the kernel in this process, as RobSim did before, so
their difference is the cost of the isolation. Sampling includes the tool
frames (industrial: Z into the first adjacent face) and the arc length; the first pass over a part
builds the per-edge arc-length tables, so both the first and a repeated pass (best of three) are
printed. The
adaptive column samples every edge with chord_tol 0.01 mm, angle_tol 0.05 rad, max step 10 mm.
Targets (issue 3, ``targets.yaml``): the first pass over all parts at least 200,000 poses/s, and
nist_ctc_04 loaded in under 1 s; exit 1 when one is missed.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from _targets import Scorecard

ROOT = Path(__file__).resolve().parents[1]
NIST = ROOT / "tests" / "data" / "nist"


def _load_in_process(f: Path) -> object:
    """The kernel read without the child process (the STEP path of ``robsim.cad.occ`` before it)."""
    from OCP.STEPControl import STEPControl_Reader

    from robsim.cad import occ

    with occ._quiet_kernel():
        reader = STEPControl_Reader()
        reader.ReadFile(str(f))
        reader.SetSystemLengthUnit(1000.0)
        reader.TransferRoots()
        shape = reader.OneShape()
        names = occ._step_part_names(reader, shape)
    return occ.from_shape(shape, source=f, units=occ._step_unit(f), part_names=names)


def main(argv: list[str]) -> int:
    import OCP.STEPControl  # noqa: F401  (import cost is not load cost)
    import scipy.interpolate  # noqa: F401
    import scipy.spatial  # noqa: F401

    import robsim.cad
    import robsim.path

    card = Scorecard(__file__)
    files = [Path(a) for a in argv] or sorted(NIST.glob("*.stp"))
    if not files:
        print("no STEP files found (pass paths, or restore tests/data/nist)")
        return 1
    step = 0.0005
    # one-time costs (first calls into scipy's B-splines, numpy's einsum paths) on a throw-away part
    warm = robsim.cad.load(files[-1])
    robsim.path.sample_edges(warm, step=step)
    print(f"sampling every edge at {step * 1e3:g} mm with industrial frames")
    print(f"{'part':28s} {'edges':>6s} {'load s':>7s} {'in-proc':>7s} {'poses':>8s} {'1st pass':>9s} {'poses/s':>9s}"
          f" {'edges/s':>8s} {'warm pass':>9s} {'poses/s':>9s} {'adapt poses/s':>13s}")
    tot_p = tot_t = 0.0
    for f in files:
        t0 = time.perf_counter()
        wp = robsim.cad.load(f)
        t_load = time.perf_counter() - t0
        t0 = time.perf_counter()
        _load_in_process(f)
        t_inproc = time.perf_counter() - t0
        t0 = time.perf_counter()
        tps = robsim.path.sample_edges(wp, step=step)
        t1 = time.perf_counter() - t0
        n = sum(len(tp) for tp in tps)
        t2 = float("inf")
        for _ in range(3):  # best of three: the machine is shared
            t0 = time.perf_counter()
            robsim.path.sample_edges(wp, step=step)
            t2 = min(t2, time.perf_counter() - t0)
        t0 = time.perf_counter()
        na = 0
        from robsim.path.chain import Chain, Segment

        for e in wp.edges:
            na += len(robsim.path.from_chain(wp, Chain([Segment(e.id, e.u0, e.u1)], e.closed), step=0.01,
                                             chord_tol=1e-5, angle_tol=0.05))
        ta = time.perf_counter() - t0
        tot_p += n
        tot_t += t1
        if f.name.startswith("nist_ctc_04"):
            card.add("load_nist_ctc_04", t_load)
        print(f"{f.name:28s} {len(wp.edges):6d} {t_load:7.3f} {t_inproc:7.3f} {n:8d} {t1:8.3f}s {n / t1:9.0f}"
              f" {len(wp.edges) / t1:8.0f}"
              f" {t2:8.3f}s {n / t2:9.0f} {na / ta:13.0f}")
    print(f"{'all parts, first pass':28s} {'':6s} {'':7s} {'':7s} {int(tot_p):8d} {tot_t:8.3f}s {tot_p / tot_t:9.0f}")
    card.add("sampling", tot_p / tot_t, f"{len(files)} parts")
    return card.finish()


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
