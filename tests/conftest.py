"""Shared fixtures: the browser, its artifacts folder and the demo job planned once."""

from __future__ import annotations

from pathlib import Path

import pytest

from _paths import ARTIFACTS

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--no-first-run",
    "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",  # WebGL without a GPU
]


@pytest.fixture(scope="session")
def browser():
    """Headless Chromium through Playwright (skipped when Chromium is missing: the only skip)."""
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing (make test installs Debian's chromium): browser tests skipped")
    from playwright import sync_api  # a dev dependency: its absence is an error, not a skip

    with sync_api.sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture(scope="session")
def artifacts() -> Path:
    """Where browser tests keep their screenshots (gitignored)."""
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS


@pytest.fixture(scope="session")
def demo_job(tmp_path_factory: pytest.TempPathFactory):
    """What ``robsim demo`` runs (``pipeline.run`` on the demo cell: default language, with the
    report), planned once per test process: ``(JobResult, output folder)``. Tests read it and
    leave the result and the folder as they are."""
    from _demo import DEMO_CELL
    from robsim import pipeline

    out = tmp_path_factory.mktemp("demo")
    return pipeline.run(DEMO_CELL, out), out


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """The tests of the demo job run on one xdist worker (``--dist loadgroup``, pyproject's addopts),
    so that the suite plans the demo once."""
    for item in items:
        if "demo_job" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group("demo_job"))
