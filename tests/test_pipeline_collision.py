"""Collisions in the main job: the demo is collision-free; a fixture across a transition is avoided."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

import robsim
from robsim import pipeline
from robsim.collision import CollisionWorld

DEMO = Path(robsim.__file__).with_name("data") / "demo"


def _two_path_cell(tmp_path: Path, fixture: str = "") -> Path:
    text = (DEMO / "cell.yaml").read_text()
    head, paths = text.split("paths:\n")
    # transitions swing out through a safe point beside the robot, away from the part
    head = head.replace("safe_points:\n  - [0, 0, 0, 0, 60, 0]\n", "safe_points:\n  - [90, -20, 20, 0, 60, 0]\n")
    head = head.replace("file: cover.step", f"file: {DEMO / 'cover.step'}")
    head = head.replace("file: pedestal.stl", f"file: {DEMO / 'pedestal.stl'}").replace(
        "file: table.stl", f"file: {DEMO / 'table.stl'}")
    if fixture:
        head = head.replace("fixtures:\n", f"fixtures:\n{fixture}")
    rim, groove = paths.split("  - name: groove")[0], "  - name: groove" + paths.split("  - name: groove")[1]
    groove = groove.split("  - name: fillet_seam")[0]
    p = tmp_path / "cell.yaml"
    p.write_text(head + "paths:\n" + rim + groove)
    return p


def test_demo_is_collision_free_and_the_report_says_so(demo_job, browser):
    res, out = demo_job
    s = res.summary
    assert s["status"] == "ok" and s["collisions"] == []
    assert 0.001 < s["min_clearance_m"] < 0.2
    page = browser.new_page()
    page.goto((out / "report.html").as_uri())
    page.wait_for_function("window.robsim && (window.robsim.plotsReady || window.robsim.error)", timeout=120000)
    text = page.inner_text("#collision-table")
    page.close()
    assert f"minimum clearance along the whole trajectory is {s['min_clearance_m'] * 1000:.1f} mm" in text


def test_fixture_across_the_transition_is_avoided(tmp_path):
    (tmp_path / "a").mkdir()
    direct = pipeline.run(_two_path_cell(tmp_path / "a"), tmp_path / "a" / "out", report=False)
    assert direct.exit_code == 0
    seg = next(sg for sg in direct.plan.segments if sg.name == "to groove")
    assert len(seg.q) == 3  # without the obstacle: straight joint moves to the safe point and on
    # a 120 mm block where the flange passes half-way from the safe point to the groove
    r = direct.robot
    q_mid = 0.5 * (seg.q[1] + seg.q[2])
    p_mid = (direct.cell.X_WC @ r.fk(q_mid))[:3, 3]
    box = trimesh.creation.box(extents=[0.12, 0.12, 0.12])
    box.apply_scale(1000.0)
    box.export(tmp_path / "block.stl")
    fx = f"  - {{name: block, file: {tmp_path / 'block.stl'}, placement: {{xyz: {(p_mid * 1000).round(1).tolist()}}}}}\n"
    cell = _two_path_cell(tmp_path, fixture=fx)
    res = pipeline.run(cell, tmp_path / "out", report=False)
    assert res.exit_code == 0, res.messages
    seg2 = next(sg for sg in res.plan.segments if sg.name == "to groove")
    assert len(seg2.q) > 3  # the roadmap went around the block
    world = CollisionWorld.from_cell(res.cell)
    # the straight move would have hit it
    free, hits = world.motion_free(np.stack([seg.q[1], seg.q[2]]))
    assert not free and any("block" in pair for pair in hits)
    # re-checked at half the resolution (1 mm of TCP travel, 0.5 deg): no collision anywhere
    tc = world.check_trajectory(res.trajectory.t, res.trajectory.q, process=res.trajectory.process,
                                tcp_resolution=0.001, joint_resolution=np.radians(0.5))
    assert tc.ok and tc.collisions == []
    assert res.summary["min_clearance_m"] > 0
