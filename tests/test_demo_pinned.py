"""Every output of ``robsim demo`` in every controller language, pinned byte for byte.

The demo cell is planned once: ``pipeline.run`` writes the default language (``robsim demo``), and
every language (``robsim demo --brand <lang>``) is then written from that one plan the way
``pipeline._job`` writes a language. The plan, the trajectory and the collision check do not
depend on the language. What is pinned, and why two files are pinned by digest, is in
``tests/golden/demo/README.md``; ``ROBSIM_UPDATE_GOLDEN=1`` rewrites the pins (``_golden``).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import robsim
from _golden import GOLDEN, check_golden_folders
from robsim import pipeline, post

if TYPE_CHECKING:
    from robsim.collision import CollisionWorld

DEMO_CELL = Path(robsim.__file__).with_name("data") / "demo" / "cell.yaml"
PINS = GOLDEN / "demo"
DIGESTED = ("report.html", "trajectory.csv")
"""Outputs of megabytes (3.3 MB report, 8.5 MB trajectory) pinned by digest, not by copy."""


def _tree(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _write_language(job: pipeline.JobResult, lang: str, out: Path, world: CollisionWorld) -> dict[str, bytes]:
    """What ``robsim demo --brand <lang>`` writes, from ``job``'s plan: the language half of
    ``pipeline._job``, step for step (keep the two alike: the test compares them on the default
    language). The trajectory is the job's: no language changes it."""
    from robsim import dynamics
    from robsim.viewer import job as vjob
    from robsim.viewer import report

    s = job.summary
    program, _notes = pipeline._program_from_plan(job.cell, job.robot, job.plan, job.paths, lang=lang)
    written = dict(post.write(program, lang, robot=job.robot))
    files = post.save(written, out / "program")
    readback = pipeline._readback(program, written, lang, job.robot)
    summary = pipeline._summary(
        cell_file=DEMO_CELL, cell=job.cell, robot=job.robot, seq=job.plan, paths=job.paths, lang=lang, out=out,
        files=files, readback=readback, worst=s["status"], force=False, version=robsim.__version__,
        check=job.collisions, report=True, warnings=list(s["warnings"]), job_suggestions=[],
        settings=pipeline.plan_settings(job.cell))
    torques = dynamics.trajectory_torques(job.robot, job.plan.trajectory, payload_mass=job.cell.tool_mass,
                                          payload_com=job.cell.tool_com)
    sc = vjob.scene_from_job(job.cell, job.robot, job.plan, job.paths, program_files=written, summary=summary,
                             check=job.collisions, torques=torques, world=world, brand=post.language(lang).brand)
    report.write_report(sc, out / "report.html")
    (out / "summary.json").write_bytes((json.dumps(summary, indent=2, sort_keys=True) + "\n").encode())
    return _tree(out)


def test_demo_outputs_are_pinned(tmp_path: Path) -> None:
    """Every language's outputs equal their pins; the default language's equal ``pipeline.run``'s.

    One test, so that a run on several workers (pytest-xdist) plans the demo once."""
    from robsim.collision import CollisionWorld

    job = pipeline.run(DEMO_CELL, tmp_path / "run")  # what robsim demo runs: no brand, no force, with the report
    # _write_language's shortcuts hold for a safe plan with no suggestions (its summary says so)
    assert job.exit_code == 0 and job.summary["status"] == "ok" and not job.summary["suggestions"]
    run = _tree(tmp_path / "run")
    assert sorted(run) == job.summary["files"]  # the pins cover every output the run lists
    world = CollisionWorld.from_cell(job.cell)
    outputs = {lang: {**_write_language(job, lang, tmp_path / lang, world), "trajectory.csv": run["trajectory.csv"]}
               for lang in post.names()}
    mine = outputs[job.language]
    assert sorted(mine) == sorted(run)
    assert [name for name in run if mine[name] != run[name]] == [], "_write_language no longer writes as pipeline.run"
    check_golden_folders({PINS / lang: out for lang, out in outputs.items()}, digest=DIGESTED)


def test_every_language_is_pinned() -> None:
    assert sorted(p.name for p in PINS.iterdir() if p.is_dir()) == sorted(post.names())
