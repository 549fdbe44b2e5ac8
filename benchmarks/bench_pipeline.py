"""The main job on the built-in example: wall time of `robsim demo` (Python start-up and CAD
loading included), the time of each stage, and the size of the outputs; and a failing job (the
demo with the robot 700 mm further back, every path out of reach): how long the suggestions take
against the planning they verify.

Plain script: ``.venv/bin/python benchmarks/bench_pipeline.py``. Targets (``targets.yaml``):
`robsim demo` under 10 s wall time on this machine (issue 6), the report under 5 MB; the
suggestions of a failing job no more than twice its planning time (issue 12: a failing 10 s job
must not become a minute); exit 1 when one is missed.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import robsim
from _targets import Scorecard
from robsim import pipeline


def main() -> int:
    card = Scorecard(__file__)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "demo"
        runs = []
        for _ in range(3):
            t = time.perf_counter()
            proc = subprocess.run([sys.executable, "-m", "robsim.cli", "demo", "--out", str(out)], capture_output=True,
                                  text=True)
            runs.append(time.perf_counter() - t)
            if proc.returncode != 0:
                print(proc.stdout, proc.stderr)
                raise SystemExit(f"robsim demo failed with exit code {proc.returncode}")
        print(f"robsim demo wall time: best {min(runs):.2f} s, runs {', '.join(f'{r:.2f}' for r in runs)} s "
              "(Python start-up, CAD loading, planning, timing, program, read-back, report)")
        card.add("demo_wall", min(runs))
        for line in proc.stdout.splitlines():
            if line.startswith("[") and " s] " in line:
                print("  stage", line)
        for f in sorted(out.rglob("*")):
            if f.is_file():
                print(f"  {f.relative_to(out)}: {f.stat().st_size / 1e6:.3f} MB")
        card.add("report_size", (out / "report.html").stat().st_size / 1e6)
        card.add("suggestions_over_planning", failing_job(Path(tmp)))
    return card.finish()


def failing_job(tmp: Path) -> float:
    """The demo cell with the robot base 700 mm back: planning vs suggestions, in one process."""
    demo = Path(robsim.__file__).with_name("data") / "demo"
    text = (demo / "cell.yaml").read_text().replace("base: {xyz: [0, 0, 400]}", "base: {xyz: [-700, 0, 400]}")
    for name in ("cover.step", "pedestal.stl", "table.stl"):
        text = text.replace(f"file: {name}", f"file: {demo / name}")
    cell = tmp / "far.yaml"
    cell.write_text(text)
    pipeline.run(demo / "cell.yaml", tmp / "warm", report=False)  # imports, compiled kernels, CAD caches
    stamps: list[tuple[str, float]] = []
    t0 = time.perf_counter()
    res = pipeline.run(cell, tmp / "far", report=False, step=lambda m: stamps.append((m, time.perf_counter())))
    total = time.perf_counter() - t0
    at = dict(stamps)
    plan_s = at["re-planning suggestions"] - at["planning the motion"]
    sug_s = (stamps[-1][1] if stamps[-1][0] != "re-planning suggestions" else t0 + total) - at["re-planning suggestions"]
    line = next(m for m in res.messages if m.startswith("suggestions:"))
    print(f"failing job (demo, robot 700 mm back, exit {res.exit_code}): planning {plan_s:.2f} s, suggestions "
          f"{sug_s:.2f} s ({sug_s / plan_s:.1f} x the planning; target <= 2 x), whole run {total:.2f} s; {line}; "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    return sug_s / plan_s


if __name__ == "__main__":
    raise SystemExit(main())
