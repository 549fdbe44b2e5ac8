"""Run every benchmark (``make bench``), then print all their figures beside their targets.

Plain script: ``.venv/bin/python benchmarks/run.py [bench_x.py ...]`` (default: every
``benchmarks/bench_*.py``, one after the other). Exit 1 when a figure misses its target
(``benchmarks/targets.yaml``), a target was not measured, or a script fails.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from _targets import FIGURES_ENV, Row, table

HERE = Path(__file__).resolve().parent


def main(argv: list[str]) -> int:
    scripts = [HERE / a for a in argv] or sorted(HERE.glob("bench_*.py"))
    failed: list[str] = []
    with tempfile.TemporaryDirectory() as tmp:
        figures = Path(tmp) / "figures.jsonl"
        for script in scripts:
            print(f"== {script.relative_to(HERE.parent)}", flush=True)
            code = subprocess.run([sys.executable, str(script)], env={**os.environ, FIGURES_ENV: str(figures)}).returncode
            if code:
                failed.append(f"{script.name} (exit {code})")
        rows = [Row(**json.loads(line)) for line in figures.read_text().splitlines()] if figures.exists() else []
    print(f"\nall figures ({len(rows)}), load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(table(rows))
    missed = [r for r in rows if not r.ok]
    if missed or failed:
        print(f"make bench: {len(missed)} figure(s) missed or not measured; scripts that did not exit 0: "
              f"{', '.join(failed) or 'none'}")
        return 1
    print("make bench: every target met")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
