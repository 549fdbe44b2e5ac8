"""Suggestions are true: each is re-planned with the whole job before it is offered, and applying
its changes to the cell file makes the path ok without making another path worse."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

import robsim
from robsim import cell as rcell
from robsim import pipeline
from robsim.motion.solve import STATUS_ORDER

DEMO = Path(robsim.__file__).with_name("data") / "demo"

RIM = "{name: rim, select: {face_loop: {face: 4, loop: outer}}, step: 10, speed: 100"
FILLET = "{name: fillet, select: {face_loop: {face: 22, loop: outer}}, frame: bisector, step: 10, speed: 100"


def _cell(folder: Path, name: str, paths: list[str], *, base: str = "[0, 0, 400]") -> Path:
    text = f"""version: 1
name: suggest
robot: {{id: abb_irb2400_10, base: {{xyz: {base}}}}}
tool: {{name: torch, tcp: {{xyz: [95, 0, 380], rpy: [0, 25, 0]}}, mass: 3}}
work_object: {{user_frame: {{xyz: [1050, 0, 700]}}}}
workpiece: {{file: {DEMO / "cover.step"}}}
paths:
""" + "".join(f"  - {p}}}\n" for p in paths)
    p = folder / name
    p.write_text(text)
    return p


def _apply(cell: Path, changes: dict, name: str) -> Path:
    """The cell file with the changes written into it, as a user would (dotted keys, file units)."""
    data = yaml.safe_load(cell.read_text())
    for key, value in changes.items():
        rcell.set_dotted(data, key, value)
    out = cell.with_name(name)
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    return out


def _statuses(summary: dict) -> list[str]:
    return [p["status"] for p in summary["paths"]]


def test_an_out_of_reach_part_gets_a_move_that_re_plans_ok(tmp_path):
    cell = _cell(tmp_path, "far.yaml", [RIM], base="[-1000, 0, 400]")
    res = pipeline.run(cell, tmp_path / "a", report=False)
    s = res.summary
    assert res.exit_code == 3 and _statuses(s) == ["unreachable"]
    (sug,) = s["paths"][0]["suggestions"]
    assert sug["verified"] and set(sug["changes"]) <= {"work_object.user_frame.xyz", "robot.base.xyz"}
    # the wording names the cause with its figure
    assert "out of reach" in sug["text"] and "mm beyond the reach" in sug["text"]
    key = next(iter(sug["changes"]))
    assert key in sug["text"] and str(sug["changes"][key]) in sug["text"]
    (job,) = s["suggestions"]
    assert job["verified"] and job["changes"] == sug["changes"]
    # apply it to the cell file and run again: the path is ok, and so is the whole job (the
    # trajectory collision check included), with a program
    fixed = pipeline.run(_apply(cell, sug["changes"], "fixed.yaml"), tmp_path / "b", report=False)
    assert fixed.exit_code == 0 and _statuses(fixed.summary) == ["ok"] and fixed.summary["programs"]


def test_two_paths_get_one_combined_change_and_no_path_gets_worse(tmp_path):
    # both paths with a locked spin run J6 into its limit; each needs its own spin range
    cell = _cell(tmp_path, "locked.yaml", [RIM + ", spin_range: [30, 30]", FILLET + ", spin_range: [0, 0]"])
    res = pipeline.run(cell, tmp_path / "a", report=False)
    s = res.summary
    before = _statuses(s)
    assert res.exit_code == 3 and all(st != "ok" for st in before)
    assert "J6 runs into its limit" in " ".join(p["reason"] + " ".join(x["text"] for x in p["suggestions"])
                                              for p in s["paths"])
    (job,) = s["suggestions"]
    assert job["verified"] and set(job["changes"]) == {"paths[0].spin_range", "paths[1].spin_range"}
    for lo, hi in job["changes"].values():
        assert -360.0 <= lo < hi <= 360.0 and hi - lo <= 360.0
    done = pipeline.run(_apply(cell, job["changes"], "job.yaml"), tmp_path / "b", report=False)
    assert done.exit_code == 0 and _statuses(done.summary) == ["ok", "ok"]
    # every per-path suggestion holds what it says: that path ok, no other path worse
    assert all(p["suggestions"] for p in s["paths"])  # each path has its own (the loop below checks something)
    checked = set()
    for k, p in enumerate(s["paths"]):
        for sug in p["suggestions"]:
            assert sug["verified"]
            key = str(sorted(sug["changes"].items()))
            if key in checked:
                continue
            checked.add(key)
            again = pipeline.run(_apply(cell, sug["changes"], f"p{k}.yaml"), tmp_path / f"p{k}", report=False)
            after = _statuses(again.summary)
            assert after[k] == "ok"
            assert all(STATUS_ORDER[a] <= STATUS_ORDER[b] for a, b in zip(after, before, strict=True))


def test_with_changes_validates_like_the_file(tmp_path):
    cell = _cell(tmp_path, "c.yaml", [RIM])
    c = rcell.load(cell)
    moved = c.with_changes({"work_object.user_frame.xyz": [900.0, 10.0, 700.0], "paths[0].spin_range": [-90, 90]})
    assert moved.spec.work_object.user_frame.xyz == (900.0, 10.0, 700.0)
    assert moved.spec.paths[0].spin_range == (-90.0, 90.0) and moved.robot is c.robot
    assert c.spec.work_object.user_frame.xyz == (1050.0, 0.0, 700.0)  # the original is unchanged
    with pytest.raises(robsim.errors.InputError, match="paths.0..spin_range"):
        c.with_changes({"paths[0].spin_range": [90, -90]})
    with pytest.raises(robsim.errors.InputError, match="no item 3"):
        c.with_changes({"paths[3].spin_range": [0, 0]})
