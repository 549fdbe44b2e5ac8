"""The studio's re-plan time: from an edit of a path to its recoloured points, for a ~500-point path.

The NIST CTC 01 part in the studio's test cell (a KUKA KR 16-2); the hexagon face's 6 edges at a
1.4 mm step with the 50 mm approach and retract give a path of about 500 planned points. After one
warm-up plan, the path's tilt is changed five times (5, 10, 15, 10, 5 deg; six in the page), and the median is taken of:

- ``replan_500_points``: ``Session.set_param`` (the YAML edit, the cell validated again) and
  ``Session.plan`` (tool poses, path-level IK with the 36 spin samples, collision checks) in Python;
- ``edit_to_recolour_500_points``: the same edit typed into the page in headless Chromium (a real key
  press), until the page has drawn the path in its new status colours (the HTTP round trip and the
  redraw included).

Run: ``PYTHONPATH=src python benchmarks/bench_studio.py``. Target (issue 14, ``targets.yaml``): under 1 s.
"""

from __future__ import annotations

import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from _targets import Scorecard

ROOT = Path(__file__).resolve().parents[1]
CELL = ROOT / "tests" / "data" / "studio" / "cell.yaml"
PART = ROOT / "tests" / "data" / "nist" / "nist_ctc_01_asme1_rd.stp"
CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run",
        "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
TILTS = (5, 10, 15, 10, 5)
PAGE_TILTS = (0, 10, 5, 15, 10, 0)  # each differs from the one before: the page's input sends a change


def main() -> int:
    from robsim.studio import Session

    card = Scorecard(__file__)
    with tempfile.TemporaryDirectory() as tmp:
        shutil.copy(CELL, Path(tmp) / "cell.yaml")
        os.symlink(PART, Path(tmp) / PART.name)
        s = Session(Path(tmp) / "cell.yaml")
        i = s.add_path({"face": 67}, name="hexagon", step=1.4)
        t0 = time.perf_counter()
        n = s.plan(i)["n"]
        print(f"path of {n} planned points; first plan (cold: tool poses, JIT-compiled collision kernels) "
              f"{time.perf_counter() - t0:.2f} s")
        times = []
        for tilt in TILTS:
            t0 = time.perf_counter()
            s.set_param(i, "tilt", tilt)
            worst = s.plan(i)["worst"]
            times.append(time.perf_counter() - t0)
            print(f"  tilt {tilt:>2} deg: {times[-1]:.3f} s ({worst})")
        card.add("replan_500_points", statistics.median(times), f"{n} points")
        if Path(CHROMIUM).exists():
            card.add("edit_to_recolour_500_points", _browser(s, i), f"{n} points")
        else:
            print("bench_studio: /usr/bin/chromium is missing, the browser figure is not measured")
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    return card.finish()


def _browser(s: Any, i: int) -> float:
    from playwright.sync_api import sync_playwright

    from robsim.studio.server import serve

    srv = serve(s, "127.0.0.1", 0)
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            page = browser.new_page(viewport={"width": 1400, "height": 900}, bypass_csp=True)
            page.goto(srv.url)
            page.wait_for_function("window.studio.ready || window.studio.error", timeout=300_000)
            page.select_option("#path-select", str(i))
            times = []
            for tilt in PAGE_TILTS:
                n = page.evaluate("window.studio.draws")
                t0 = time.perf_counter()
                page.fill("#param-tilt", str(tilt))
                page.keyboard.press("Tab")
                page.wait_for_function(f"window.studio.draws > {n} && window.studio.busy === 0", timeout=60_000)
                times.append(time.perf_counter() - t0)
            browser.close()
    finally:
        srv.stop()
    for tilt, t in zip(PAGE_TILTS, times, strict=True):
        print(f"  page, tilt {tilt:>2} deg: {t:.3f} s")
    return statistics.median(times)


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "src"))
    raise SystemExit(main())
