"""The report of real jobs: the demo (good), a cell out of reach (unreachable points, no trajectory)
and a forced run whose cell names are markup (a post in the way of one path). Each report is
opened in headless Chromium and read as a user would: the panel under the mouse, the tables,
the collision line, the plots and the banner, against the plan and summary.json."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from _paths import ROOT
from _viewer_pages import empty_spot, hover_point, move, open_report, point_panel
from robsim import pipeline
from robsim.dynamics import trajectory_torques
from robsim.program import brand_configs
from robsim.viewer.job import CLEARANCE_CAP, scene_from_job
from robsim.viewer.report import write_report
from robsim.viewer.scene import STATUSES

DEMO = ROOT / "src" / "robsim" / "data" / "demo" / "cell.yaml"
HOSTILE = "</script><img src=x onerror=alert(1)>"


@pytest.fixture(scope="module")
def job(demo_job):
    res, out = demo_job
    torques = trajectory_torques(res.robot, res.trajectory, payload_mass=res.cell.tool_mass, payload_com=res.cell.tool_com)
    scene = scene_from_job(res.cell, res.robot, res.plan, res.paths, program_files=res.program_text, summary=res.summary,
                           torques=torques)
    return res, scene, out


def _cell(folder: Path, name: str, *, base: tuple[float, float] = (0.0, 0.0), fixtures: str = "", paths: str = "",
          file: str = "cell.yaml") -> Path:
    """A cell like the demo's: the robot at ``base`` (x, y mm) on its 400 mm pedestal, the cover
    plate on the table, the rim as the default path; ``fixtures`` and ``paths`` are YAML lines."""
    demo = DEMO.parent
    part = json.dumps(str(demo / "cover.step"))
    text = f"""version: 1
name: {json.dumps(name)}
robot: {{id: abb_irb2400_10, base: {{xyz: [{base[0]}, {base[1]}, 400]}}, home: [0, 0, 0, 0, 60, 0]}}
tool: {{name: torch, tcp: {{xyz: [95, 0, 380], rpy: [0, 25, 0]}}, mass: 3}}
work_object: {{user_frame: {{xyz: [1050, 0, 700]}}}}
workpiece: {{file: {part}}}
fixtures:
  - {{name: pedestal, file: {json.dumps(str(demo / "pedestal.stl"))}, placement: {{xyz: [{base[0]}, {base[1]}, 0]}}}}
{fixtures}paths:
{paths or '  - {name: rim, select: {face_loop: {face: 4, loop: outer}}, step: 10, speed: 20, approach: 40, retract: 40}'}
"""
    p = folder / file
    p.write_text(text)
    return p


@pytest.fixture(scope="module")
def unreachable(tmp_path_factory):
    """The robot 450 mm behind the demo's base: part of the rim is out of reach, some points break
    a joint limit, nothing is timed (exit 3)."""
    d = tmp_path_factory.mktemp("unreachable")
    res = pipeline.run(_cell(d, "rim out of reach", base=(-450.0, 0.0)), d / "out")
    assert res.exit_code == 3 and res.trajectory is None and res.summary["programs"] == []
    return res, d / "out" / "report.html"


@pytest.fixture(scope="module")
def forced(tmp_path_factory):
    """A post stands in the rim's way; the groove is fine. Forced, the groove's program is written.
    The job, path, fixture and file names are markup."""
    import trimesh

    d = tmp_path_factory.mktemp("forced")
    post = trimesh.creation.box(extents=[60, 60, 400])  # mm, as STL files are read
    post.apply_translation([0, 0, 200])
    post_file = d / "<svg onload=alert(2)>.stl"
    post.export(post_file)
    names = {"job": HOSTILE, "rim": f"rim {HOSTILE}", "groove": "groove <b>&amp;</b>", "post": "<img src=y onerror=alert(3)>"}
    cell = _cell(d, names["job"], file="<img src=z onerror=alert(4)>.yaml",
                 fixtures=f"  - {{name: {json.dumps(names['post'])}, file: {json.dumps(str(post_file))}, "
                          f"placement: {{xyz: [1150, -150, 700]}}}}\n",
                 paths=f"  - {{name: {json.dumps(names['groove'])}, select: {{shared: [24, 25]}}, frame: bisector, step: 10, "
                       "speed: 10, lead: 10, approach: 40, retract: 40}\n"
                       f"  - {{name: {json.dumps(names['rim'])}, select: {{face_loop: {{face: 4, loop: outer}}}}, step: 10, "
                       "speed: 20, approach: 40, retract: 40}")
    res = pipeline.run(cell, d / "out", force=True)
    s = res.summary
    assert s["forced"] and s["programs"] and [p["status"] for p in s["paths"]] == ["ok", "collision"]
    return res, d / "out" / "report.html", names


def _world_points(res) -> np.ndarray:  # noqa: ANN001
    """Every tool pose of the job in the world, paths one after the other (m)."""
    X_WC = res.cell.X_WC
    return np.concatenate([(X_WC @ pl.X_BT)[:, :3, 3] for pl in res.plan.plans])


def _config(res, q: np.ndarray) -> dict:  # noqa: ANN001
    return brand_configs(res.robot, q[None], "abb")[0]


# -- the scene ----------------------------------------------------------------------------------


def test_scene_is_in_the_world_frame(job):
    res, scene, _ = job
    X_WC = res.cell.X_WC  # the controller base: the frame of fk and of the plans
    assert [p.name for p in scene.paths] == [p.name for p in res.paths]
    for view, plan in zip(scene.paths, res.plan.plans, strict=True):
        assert np.allclose(view.X_WT, X_WC @ plan.X_BT, atol=1e-12)
        assert set(view.status) <= set(STATUSES)
        assert np.array_equal(view.q, plan.q) and view.reason == list(plan.reason)
    # the flange frame follows the trajectory: X_WF = X_WC @ fk(q) at the first frame
    assert scene.frame_t[0] == 0.0
    assert np.allclose(scene.X_WL[0, -1], X_WC @ res.robot.fk(res.trajectory.q[0]), atol=1e-9)
    assert scene.duration == pytest.approx(res.trajectory.duration, abs=1e-9)
    names = [b.name for b in scene.bodies]
    assert "workpiece" in names and res.cell.spec.tool.name in names and {"pedestal", "table"} <= set(names)
    wp = res.cell.workpiece()
    assert [e.id for e in scene.edges] == [e.id for e in wp.edges]
    # edge 0's polyline starts at the edge's start point, moved into the world
    X_WK = res.cell.X_WO @ res.cell.X_OK
    assert np.allclose(scene.edges[0].points[0], X_WK[:3, :3] @ wp.edges[0].start + X_WK[:3, 3], atol=1e-9)
    assert scene.torque is not None and scene.torque.shape == scene.q.shape
    assert scene.programs and all(isinstance(v, str) and v for v in scene.programs.values())
    # margins over time: J5 from its singularity (this robot's J5 is the OPW wrist angle), limits
    q = res.trajectory.q
    assert np.allclose(scene.wrist_margin, np.arcsin(np.abs(np.sin(q[:, 4]))), atol=1e-9)
    assert np.allclose(scene.limit_margin, np.minimum(q - res.robot.joint_limits[:, 0], res.robot.joint_limits[:, 1] - q))
    assert scene.thresholds == pytest.approx({"wrist": np.radians(10.0), "limit": np.radians(5.0)})


def test_summary_warnings_suggestions_and_collisions_reach_the_scene(job):
    """summary.json's job-level warnings, forced flag and suggestions (objects, or an older
    planner's plain strings) reach the scene; without a check its collision list stands in."""
    res, _, _ = job
    summary = dict(res.summary, warnings=["robot data: J4 speed is a placeholder"], forced=True,
                   suggestions=[{"text": "raise the table by 50 mm", "changes": {"fixtures.table.placement.xyz": [0, 0, 50]},
                                 "verified": True}, "an old suggestion"],
                   collisions=[{"kind": "collision", "pair": ["torch", "table"], "t": 2.0, "t_start": 1.5, "t_end": 2.5,
                                "depth_m": 0.004}])
    summary["paths"] = [dict(p, suggestions=["move the work object"]) for p in summary["paths"]]
    sc = scene_from_job(res.cell, res.robot, res.plan, res.paths, summary=summary)
    assert sc.warnings == ["robot data: J4 speed is a placeholder"] and sc.forced
    assert sc.suggestions == [{"text": "raise the table by 50 mm", "changes": {"fixtures.table.placement.xyz": [0, 0, 50]},
                               "verified": True}, {"text": "an old suggestion", "changes": {}, "verified": False}]
    assert sc.path_rows[0]["suggestions"] == [{"text": "move the work object", "changes": {}, "verified": False}]
    assert [(c.pair, c.t, c.t_end, c.depth) for c in sc.collisions] == [(("torch", "table"), 1.5, 2.5, 0.004)]
    assert sc.collision_check is None and sc.clearance is None  # not checked here


def test_job_report_is_small_and_deterministic(job, tmp_path):
    _, scene, out = job
    a = write_report(scene, tmp_path / "a.html").read_bytes()
    b = write_report(scene, tmp_path / "b.html").read_bytes()
    assert a == b and len(a) < 5_000_000
    assert (out / "report.html").stat().st_size < 5_000_000
    meta, _ = scene.encode()
    m = json.loads(meta)
    assert m["frame_t"]["n"] <= 3001
    assert [r["name"] for r in m["path_rows"]] == [p.name for p in scene.paths]


# -- the good job in the browser ------------------------------------------------------------------


def test_good_job_report(job, browser, artifacts):
    """The demo: no collisions with the check's clearance, the clearance plot exact against coal's
    distances, a hovered point's joints equal the plan's."""
    from robsim.collision import CollisionWorld

    res, _, out = job
    s = res.summary
    pg = open_report(browser, out / "report.html")
    try:
        pg.screenshot(path=str(artifacts / "report_job_good.png"), full_page=True)
        assert pg.problems == [] and pg.requests == [] and pg.evaluate("window.robsim.error") is None
        # the robot data's estimates are the job's warnings (summary.json); it is not forced
        assert pg.locator("#banner .warnings li").all_inner_texts() == s["warnings"]
        assert pg.locator("#banner .forced").count() == 0
        line = pg.locator("#collision-summary").inner_text()
        assert line == (f"No collisions: the minimum clearance along the whole trajectory is "
                        f"{s['min_clearance_m'] * 1000:.1f} mm ({res.collisions.states_checked} states checked).")
        rows = pg.locator("#path-table tr.path-row")
        for i, p in enumerate(s["paths"]):
            cells = rows.nth(i).locator("td").all_inner_texts()
            assert cells[:3] == [p["name"], p["status"], str(p["points"])]
        ids = pg.evaluate("[...document.querySelectorAll('#plots .js-plotly-plot')].map((d) => d.id)")
        assert ids == ["plot-q", "plot-qd", "plot-qdd", "plot-torque", "plot-tcp", "plot-clearance", "plot-margins"]
        x, y = pg.evaluate("((d) => [Array.from(d.x), Array.from(d.y)])(document.getElementById('plot-clearance').data[0])")
        x, y = np.asarray(x), np.asarray(y)
        assert y.max() <= CLEARANCE_CAP * 1000 + 1e-3 and y.min() == pytest.approx(s["min_clearance_m"] * 1000, abs=0.01)
        # where the plot is between the check's warn distance and the cap it is the exact distance at
        # that sample: the smallest of coal's distances over the robot/tool - workpiece/fixture pairs
        world = CollisionWorld.from_cell(res.cell)
        traj = res.trajectory
        pairs = [p for p in world.pairs if p[1] in world.obstacle_names]
        for k in np.flatnonzero((y > 11.0) & (y < 49.0))[::97][:4]:
            i = int(np.argmin(np.abs(traj.t - traj.t[0] - x[k])))
            d = min(world.pair_distance(traj.q[i], p, process=bool(traj.process[i])) for p in pairs)
            assert y[k] == pytest.approx(d * 1000, abs=0.01)
        # a tool pose of the groove, under the mouse: status, joints and configuration of the plan
        plan, P = res.plan.plans[1], _world_points(res)
        off = len(res.plan.plans[0].status)
        k = len(plan.status) // 3
        hover_point(pg, P, off + k, zoom=0.15)
        shown = point_panel(pg)
        assert shown["path"] == "groove" and shown["index"] == k and shown["status"] == plan.status[k] == "ok"
        assert np.allclose(shown["joints"], np.degrees(plan.q[k]), atol=0.01)
        cfg = _config(res, plan.q[k])
        assert shown["config"].startswith(f"cf1 {cfg['cf1']}, cf4 {cfg['cf4']}, cf6 {cfg['cf6']}, cfx {cfg['cfx']} (")
        pg.locator("#gl").screenshot(path=str(artifacts / "report_job_good_point.png"))
    finally:
        pg.close()


# -- unreachable points ---------------------------------------------------------------------------


def test_unreachable_job_report(unreachable, browser, artifacts):
    """Out of reach: the path's status, reason and suggestions are shown; the first bad point and an
    ok point under the mouse match the plan; no plots, and the collision line says nothing was checked."""
    res, report = unreachable
    sp = res.summary["paths"][0]
    plan = res.plan.plans[0]
    pg = open_report(browser, report)
    try:
        pg.screenshot(path=str(artifacts / "report_job_unreachable.png"), full_page=True)
        assert pg.problems == [] and pg.requests == []
        row = pg.locator("#path-table tr.path-row").nth(0).locator("td").all_inner_texts()
        assert row[:3] == ["rim", sp["status"], str(sp["points"])]
        heads = pg.locator("#path-table tr").nth(0).locator("th").all_inner_texts()
        shown = {h: int(v) for h, v in zip(heads[5:], row[5:], strict=True)}
        assert shown == {k.replace("_", " "): v for k, v in sp["status_counts"].items()}
        detail = pg.locator("#path-table tr.path-detail").inner_text()
        assert f"first bad point #{sp['first_bad_point']}: {sp['reason']}" in detail
        items = pg.locator("#path-table .suggestions li").all_inner_texts()
        assert len(items) == len(sp["suggestions"])
        for item, sg in zip(items, sp["suggestions"], strict=True):
            text, verified = (sg["text"], sg["verified"]) if isinstance(sg, dict) else (sg, False)
            assert text in item and item.endswith("verified by re-planning" if verified else "not verified")
        assert not pg.locator("#plots-section").is_visible() and not pg.locator("#controls").is_visible()
        assert pg.locator("#no-plots").is_visible()
        line = pg.locator("#collision-summary").inner_text()
        assert line == "The trajectory was not checked for collisions: nothing was timed."
        # the first bad point, under the mouse and then clicked (pinned): summary.json's reason
        k = sp["first_bad_point"]
        x, y = hover_point(pg, _world_points(res), k, zoom=0.3)
        shown = point_panel(pg)
        assert shown["index"] == k and not shown["pinned"] and shown["status"] == plan.status[k] != "ok"
        assert shown["reason"] == sp["reason"] == plan.reason[k]
        q = plan.q[k]
        assert np.allclose(shown["joints"], np.degrees(q), atol=0.01) if np.isfinite(q).all() else shown["joints"] == []
        move(pg, x, y, click=True)
        assert point_panel(pg)["pinned"] and point_panel(pg)["index"] == k
        away = empty_spot(pg, _world_points(res))
        move(pg, *away, click=True)  # away from the points: released
        assert point_panel(pg)["index"] is None
        pg.locator("#path-table button.linkish").click()  # the reason's button pins it too
        shown = point_panel(pg)
        assert shown["index"] == k and shown["pinned"] and shown["reason"] == sp["reason"]
        move(pg, *away, click=True)
        # an ok point, hovered: the plan's joints
        ok = np.flatnonzero(plan.status == "ok")
        j = int(ok[len(ok) // 2])
        hover_point(pg, _world_points(res), j, zoom=0.3)
        shown = point_panel(pg)
        assert shown["index"] == j and shown["status"] == "ok" and shown["reason"] == ""
        assert np.allclose(shown["joints"], np.degrees(plan.q[j]), atol=0.01)
        assert f"cfx {_config(res, plan.q[j])['cfx']}" in shown["config"]
        pg.locator("#gl").screenshot(path=str(artifacts / "report_job_unreachable_point.png"))
    finally:
        pg.close()


# -- a forced run with markup in every name -------------------------------------------------------


def test_forced_job_report_is_red_and_names_are_text(forced, browser, artifacts):
    """Forced: a red banner. The collision line counts the planner's collision points and never says
    "No collisions". Every name is text: nothing fetched, no dialog. A collision point under the
    mouse shows its reason (naming the post) and the plan's joints."""
    res, report, names = forced
    s = res.summary
    plan = res.plan.plans[1]
    raw = report.read_text()
    assert "<img" not in raw and "<svg" not in raw
    pg = open_report(browser, report)
    try:
        pg.screenshot(path=str(artifacts / "report_job_forced.png"), full_page=True)
        assert pg.dialogs == [] and pg.requests == [] and pg.problems == []
        assert pg.locator("img").count() == 0 and pg.locator("#title").inner_text() == names["job"]
        banner = pg.locator("#banner .forced")
        assert banner.is_visible() and banner.inner_text().startswith("Forced run: the programs were written although")
        assert banner.evaluate("(e) => getComputedStyle(e).backgroundColor") == "rgb(192, 38, 29)"
        assert pg.locator("#path-table tr.path-row td:first-child").all_inner_texts() == [names["groove"], names["rim"]]
        assert pg.locator("#summary").inner_text().count("<img src=z onerror=alert(4)>.yaml") == 1
        n = s["paths"][1]["status_counts"]["collision"]
        line = pg.locator("#collision-summary").inner_text()
        assert line.startswith(f"{n} path points are in collision at the planned tool pose ({names['rim']}: {n}).")
        assert "not checked" in line and "No collisions" not in line
        k = int(np.flatnonzero(plan.status == "collision")[n // 2])
        off = len(res.plan.plans[0].status)
        hover_point(pg, _world_points(res), off + k, zoom=0.3)
        shown = point_panel(pg)
        assert shown["path"] == names["rim"] and shown["index"] == k and shown["status"] == "collision"
        assert shown["reason"] == plan.reason[k] and names["post"] in shown["reason"]
        assert np.allclose(shown["joints"], np.degrees(plan.q[k]), atol=0.01)
        pg.locator("#gl").screenshot(path=str(artifacts / "report_job_forced_point.png"))
        assert pg.dialogs == [] and pg.requests == [] and pg.locator("img").count() == 0
    finally:
        pg.close()
