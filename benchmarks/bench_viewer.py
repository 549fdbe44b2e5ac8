"""Playback frame rate of the report (and the live viewer) in headless Chromium.

The example job (robsim.viewer.example: 7 robot links + tool, a ~20k-triangle workpiece, ~1,800
tool frames) plays at 1x while requestAnimationFrame timestamps are recorded for a few seconds;
fps = frames / elapsed. Chromium renders WebGL in software here (SwiftShader), so the numbers are
a floor for a machine with a GPU. Run: ``PYTHONPATH=src python benchmarks/bench_viewer.py``.
Target (issue 6, ``targets.yaml``): 30 fps playback, report and live viewer, at both window sizes;
exit 1 when one is missed or cannot be measured (no Chromium).
"""

from __future__ import annotations

import socket
import sys
import tempfile
import time
from pathlib import Path

from _targets import Scorecard

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run",
        "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
SECONDS = 4.0

RAF_FPS = """(ms) => new Promise((done) => {
  const ts = [];
  function f(t) { ts.push(t); if (t - ts[0] < ms) requestAnimationFrame(f); else done({frames: ts.length - 1,
    seconds: (ts[ts.length - 1] - ts[0]) / 1000, worst_ms: Math.max(...ts.slice(1).map((x, i) => x - ts[i]))}); }
  requestAnimationFrame(f);
})"""


def main() -> int:
    card = Scorecard(__file__)
    if not Path(CHROMIUM).exists():
        print("bench_viewer: /usr/bin/chromium is missing, nothing measured")
        return card.finish()
    from playwright.sync_api import sync_playwright

    from robsim.viewer.example import example_scene
    from robsim.viewer.report import write_report

    t0 = time.perf_counter()
    scene = example_scene()
    t1 = time.perf_counter()
    tris = sum(len(b.faces) for b in scene.bodies)
    frames = sum(len(p.status) for p in scene.paths)
    with tempfile.TemporaryDirectory() as tmp:
        path = write_report(scene, Path(tmp) / "report.html")
        t2 = time.perf_counter()
        print(f"example job: {len(scene.link_names)} link frames, {tris} triangles, {frames} tool frames, "
              f"{scene.duration:.1f} s of motion")
        print(f"scene build {t1 - t0:.2f} s, report write {t2 - t1:.2f} s, report size {path.stat().st_size / 1e6:.2f} MB")
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            for w, h in ((1280, 900), (1920, 1080)):
                page = browser.new_page(viewport={"width": w, "height": h})
                t3 = time.perf_counter()
                page.goto(path.as_uri())
                page.wait_for_function("window.robsim && window.robsim.ready", timeout=30_000)
                t4 = time.perf_counter()
                page.wait_for_function("window.robsim.plotsReady", timeout=30_000)
                t5 = time.perf_counter()
                page.evaluate("window.robsim.play()")
                r = page.evaluate(RAF_FPS, SECONDS * 1000)
                ms = page.evaluate("window.robsim.renderMs")
                page.close()
                print(f"report {w}x{h}: 3D ready {t4 - t3:.2f} s, plots ready {t5 - t3:.2f} s; playback "
                      f"{r['frames'] / r['seconds']:.1f} fps over {r['seconds']:.1f} s (worst frame {r['worst_ms']:.0f} ms, "
                      f"last draw call {ms:.1f} ms)")
                card.add("report_fps", r["frames"] / r["seconds"], f"{w}x{h}")
            if "--no-live" not in sys.argv:
                _live(browser, scene, card)
            browser.close()
    return card.finish()


def _live(browser, scene, card: Scorecard) -> None:  # noqa: ANN001
    from robsim.viewer.live import serve

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    viewer = serve(scene, port=port)
    try:
        for w, h in ((1280, 900), (1920, 1080)):
            page = browser.new_page(viewport={"width": w, "height": h})
            t0 = time.perf_counter()
            page.goto(f"http://127.0.0.1:{port}")
            page.get_by_role("button", name="Play").wait_for(timeout=30_000)
            page.wait_for_selector(".uplot", timeout=30_000)
            page.evaluate(RAF_FPS, 1000)  # let the first frames with all meshes go through
            t1 = time.perf_counter()
            t_start = viewer.t
            page.get_by_role("button", name="Play").click()
            r = page.evaluate(RAF_FPS, SECONDS * 1000)
            page.get_by_role("button", name="Pause").click(force=True)
            print(f"live viewer {w}x{h}: ready {t1 - t0:.2f} s; playback {r['frames'] / r['seconds']:.1f} fps over "
                  f"{r['seconds']:.1f} s (worst frame {r['worst_ms']:.0f} ms); server side t advanced "
                  f"{viewer.t - t_start:.2f} s")
            card.add("live_fps", r["frames"] / r["seconds"], f"{w}x{h}")
            page.close()
            viewer.set_time(0.0)
    finally:
        viewer.stop()


if __name__ == "__main__":
    sys.exit(main())
