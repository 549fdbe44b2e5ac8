"""The HTML report: self-contained, deterministic, small; plays in headless Chromium from file://."""

from __future__ import annotations

import dataclasses
import io
import json
import re

import numpy as np
import pytest

from _paths import DATA
from _viewer_pages import empty_spot, hover_point, move, open_report, point_panel
from robsim.errors import InputError
from robsim.spatial import pose, rot_y
from robsim.viewer.example import example_scene
from robsim.viewer.report import write_report
from robsim.viewer.robot import ROBOT_FACES
from robsim.viewer.scene import STATUSES, UNKNOWN_STATUS_RGB, CollisionEvent, Scene


@pytest.fixture(scope="module")
def scene() -> Scene:
    return example_scene()


@pytest.fixture(scope="module")
def report(scene, tmp_path_factory):
    return write_report(scene, tmp_path_factory.mktemp("report") / "report.html")


def _png(data: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"), dtype=np.float64)


# -- without a browser ------------------------------------------------------------------------


def test_report_is_deterministic_small_and_offline(scene, report, tmp_path):
    again = write_report(scene, tmp_path / "again.html")
    data = report.read_bytes()
    assert again.read_bytes() == data
    assert len(data) < 5_000_000
    text = data.decode("utf-8")
    assert not re.search(r"<script[^>]+src=|<link[^>]+stylesheet|<img[^>]+src=\"?http", text)
    assert not list(tmp_path.glob(".*.tmp"))  # the temporary file was renamed away


def test_encoding_thins_frames_and_keeps_statuses(scene):
    meta, blob = scene.encode(fps=25.0, max_samples=1000)
    m = json.loads(meta)
    T = m["frame_t"]["n"]
    assert T <= scene.duration * 25 + 2
    assert m["t"]["n"] <= 1001
    assert m["X_WL"]["s"] == [T, len(scene.link_names), 3, 4]
    for p, mp in zip(scene.paths, m["paths"], strict=True):
        st = np.frombuffer(blob, np.uint8, mp["status"]["n"], mp["status"]["o"])
        assert mp["status"]["n"] == len(p.status)
        assert np.array_equal(np.array(m["statuses"])[st], p.status)
        X = np.frombuffer(blob, "<f4", mp["X_WT"]["n"], mp["X_WT"]["o"]).reshape(-1, 3, 4)
        assert np.abs(X - p.X_WT[:, :3]).max() < 2e-5
    # a link pose survives the float32 rounding to 10 micrometres
    X = np.frombuffer(blob, "<f4", m["X_WL"]["n"], m["X_WL"]["o"]).reshape(T, -1, 3, 4)
    assert np.abs(X[0] - scene.X_WL[0, :, :3]).max() < 2e-5


def test_scene_validation_names_the_field(scene):
    with pytest.raises(InputError, match="X_WL"):
        dataclasses.replace(scene, X_WL=scene.X_WL[:-1]).validate()
    with pytest.raises(InputError, match="status 'Not a status!'"):
        bad = dataclasses.replace(scene.paths[0], status=np.array(["Not a status!"] * len(scene.paths[0].status)))
        dataclasses.replace(scene, paths=[bad]).validate()
    with pytest.raises(InputError, match="qd"):
        dataclasses.replace(scene, qd=scene.qd[:, :2]).validate()
    with pytest.raises(InputError, match="q must have shape"):
        dataclasses.replace(scene, paths=[dataclasses.replace(scene.paths[0], q=scene.paths[0].q[:, :3])]).validate()
    with pytest.raises(InputError, match="reason needs"):
        dataclasses.replace(scene, paths=[dataclasses.replace(scene.paths[0], reason=["x"])]).validate()


def test_a_status_the_views_do_not_know_gets_the_warning_colour(scene):
    """New planner statuses show: listed after the known ones, in the neutral warning colour."""
    st = scene.paths[0].status.astype("<U32")
    st[:7] = "near_collision"
    meta, blob = dataclasses.replace(scene, paths=[dataclasses.replace(scene.paths[0], status=st)]).encode()
    m = json.loads(meta)
    assert m["statuses"][: len(STATUSES)] == list(STATUSES) and m["statuses"][-1] == "near_collision"
    assert m["status_rgb"]["near_collision"] == list(UNKNOWN_STATUS_RGB)
    code = np.frombuffer(blob, np.uint8, m["paths"][0]["status"]["n"], m["paths"][0]["status"]["o"])
    assert (code == len(STATUSES)).sum() == 7 and np.array_equal(np.array(m["statuses"])[code], st)


def test_title_is_escaped(scene, tmp_path):
    p = write_report(dataclasses.replace(scene, title="<script>alert(1)</script> & co"), tmp_path / "r.html")
    text = p.read_text()
    assert "&lt;script&gt;alert(1)&lt;/script&gt; &amp; co" in text
    assert "<script>alert(1)" not in text


# -- in the browser ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def page(browser, report):
    pg = browser.new_page(viewport={"width": 1280, "height": 900})
    problems: list[str] = []
    pg.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
    pg.on("pageerror", lambda e: problems.append(str(e)))
    local = ("file:", "data:", "blob:")
    pg.on("request", lambda r: problems.append(f"network request {r.url}") if not r.url.startswith(local) else None)
    pg.goto(report.as_uri())
    pg.wait_for_function("window.robsim && (window.robsim.plotsReady || window.robsim.error)", timeout=120_000)
    pg.problems = problems
    yield pg
    pg.close()


def test_report_opens_without_errors(page, artifacts):
    page.screenshot(path=str(artifacts / "report_full.png"), full_page=True)
    assert page.evaluate("window.robsim.error") is None
    assert page.problems == []
    assert page.evaluate("window.robsim.ready") is True


def test_canvas_is_not_blank(page, artifacts):
    img = _png(page.locator("#gl").screenshot(path=str(artifacts / "report_canvas.png")))
    assert img.std(axis=(0, 1)).mean() > 10.0  # a blank canvas has variance 0
    # the robot's orange links are there
    orange = (img[..., 0] > 150) & (img[..., 1] < 120) & (img[..., 2] < 80)
    assert orange.mean() > 0.005


def test_play_moves_the_robot(page, artifacts):
    page.evaluate("window.robsim.pause(); window.robsim.setTime(0)")
    page.wait_for_timeout(100)
    box0 = page.evaluate("window.robsim.robotBox()")
    a = _png(page.locator("#gl").screenshot(path=str(artifacts / "report_play_0.png")))
    page.select_option("#speed", "4")
    page.click("#play")
    page.wait_for_timeout(700)
    page.click("#play")  # pause
    t = page.evaluate("window.robsim.state.t")
    box1 = page.evaluate("window.robsim.robotBox()")
    b = _png(page.locator("#gl").screenshot(path=str(artifacts / "report_play_1.png")))
    assert t > 0.5
    assert page.locator("#play").inner_text() == "Play"
    x0, x1 = int(max(0, min(box0["x0"], box1["x0"]) - 40)), int(max(box0["x1"], box1["x1"]) + 40)
    y0, y1 = int(max(0, min(box0["y0"], box1["y0"]) - 40)), int(max(box0["y1"], box1["y1"]) + 40)
    changed = np.abs(a[y0:y1, x0:x1] - b[y0:y1, x0:x1]).max(axis=-1) > 30
    assert changed.mean() > 0.01
    joints = page.locator("#joints td.num").all_inner_texts()
    assert len(joints) == 6 and all(j.endswith("\u00b0") for j in joints)
    assert page.locator("#instr").inner_text().startswith("Move")
    page.select_option("#speed", "1")


def test_collision_marks_and_red_links(page, scene, artifacts):
    assert page.locator("#marks .mark").count() == len(scene.collisions)
    c = scene.collisions[0]
    page.evaluate(f"window.robsim.setTime({c.t + 0.05})")
    page.wait_for_timeout(100)
    red = {b["name"] for b in page.evaluate("window.robsim.bodies()") if b["red"]}
    assert red == set(c.pair)
    assert "tool" in page.locator("#contacts").inner_text()
    page.locator("#gl").screenshot(path=str(artifacts / "report_collision.png"))
    page.evaluate("window.robsim.setTime(0.0)")
    page.wait_for_timeout(100)
    assert not any(b["red"] for b in page.evaluate("window.robsim.bodies()"))


def test_plots_render_with_limits(page, scene):
    plots = page.locator("#plots .js-plotly-plot")
    assert plots.count() == 6  # position, velocity, acceleration, torque, TCP speed, margins (no clearance here)
    # the margin plot: the wrist angle and six limit distances in degrees, the thresholds dashed
    data = page.evaluate("document.getElementById('plot-margins').data.map((d) => [d.name, Array.from(d.y)])")
    names = [d[0] for d in data]
    assert names[0] == "wrist (|J5|)" and [n for n in names if n.endswith(" to limit")] == [f"J{j} to limit" for j in range(1, 7)]
    th = dict(data)
    assert th["wrist threshold"] == pytest.approx([10.0, 10.0]) and th["limit threshold"] == pytest.approx([5.0, 5.0])
    k = len(data[0][1]) // 2  # a sample in the middle, on the plot's own (thinned) time axis
    t = page.evaluate("document.getElementById('plot-margins').data[0].x")[k]
    i = int(np.argmin(np.abs(scene.t - t)))
    assert data[0][1][k] == pytest.approx(np.degrees(scene.wrist_margin[i]), abs=1e-3)
    assert th["J2 to limit"][k] == pytest.approx(np.degrees(scene.limit_margin[i, 1]), abs=1e-3)
    assert page.locator("#plot-q svg.main-svg").count() >= 1
    # 6 joint traces + 6 dashed limit traces in the position plot
    assert page.locator("#plot-q g.trace.scatter").count() == 12
    assert page.locator("#plot-q path.js-line[style*='dash']").count() >= 6


def test_tables_and_program_text(page, scene):
    rows = page.locator("#path-table tr.path-row")
    assert rows.count() == len(scene.path_rows)
    first = rows.nth(0).locator("td").all_inner_texts()
    assert first[0] == "plate_loop" and first[1] == "singular" and first[2] == str(scene.path_rows[0]["points"])
    # each path's reason follows its row, with its first bad point
    detail = page.locator("#path-table tr.path-detail").nth(0).inner_text()
    r = scene.path_rows[0]
    assert f"first bad point #{r['first_bad_point']}: {r['reason']}" in detail
    # the collision line agrees with the point statuses and the (failed) trajectory check
    line = page.locator("#collision-summary").inner_text()
    n = scene.path_rows[1]["status_counts"]["collision"]
    assert f"{n} path points are in collision" in line and "The timed trajectory collides: 2 contacts" in line
    assert "No collisions" not in line
    assert page.locator("#prog-text").text_content() == scene.programs["Example.mod"]
    page.select_option("#prog-select", "notes.txt")
    assert page.locator("#prog-text").inner_text().startswith("generated by")


def test_a_scene_with_only_a_robot_pose_shows_no_plots(browser, tmp_path):
    """The pipeline may leave out what it does not have: no trajectory, paths, plots or programs.
    Without a trajectory there are no play controls and no empty plot axes, and the collision
    line says the trajectory was not checked."""
    from robsim import robots
    from robsim.viewer.robot import robot_bodies, robot_link_poses

    r = robots.load("ur_ur5")
    bodies, names = robot_bodies(r)
    q = np.zeros((1, r.dof))
    bare = Scene(title="bare", bodies=bodies, link_names=names, frame_t=np.zeros(1), X_WL=robot_link_poses(r, q),
                 t=np.zeros(0), q=np.zeros((0, r.dof)))
    path = write_report(bare, tmp_path / "bare.html")
    pg = browser.new_page(viewport={"width": 900, "height": 700})
    problems: list[str] = []
    pg.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
    pg.on("pageerror", lambda e: problems.append(str(e)))
    try:
        pg.goto(path.as_uri())
        pg.wait_for_function("window.robsim && (window.robsim.plotsReady || window.robsim.error)", timeout=120_000)
        img = _png(pg.locator("#gl").screenshot())
        assert problems == [] and pg.evaluate("window.robsim.error") is None
        assert img.std(axis=(0, 1)).mean() > 5.0
        assert pg.locator("#prog-text").inner_text() == "No program files."
        assert not pg.locator("#controls").is_visible() and not pg.locator("#plots-section").is_visible()
        assert pg.locator("#plots .js-plotly-plot").count() == 0 and pg.evaluate("window.Plotly === undefined")
        assert "No trajectory was timed" in pg.locator("#no-plots").inner_text()
        line = pg.locator("#collision-summary").inner_text()
        assert line == "The trajectory was not checked for collisions: nothing was timed."
    finally:
        pg.close()


def test_panel_shows_the_trajectory_at_the_slider_time(page, scene):
    t = 9.237
    page.evaluate(f"window.robsim.pause(); window.robsim.setTime({t})")
    page.wait_for_timeout(150)
    shown = [float(x.rstrip("\u00b0")) for x in page.locator("#joints td.num").all_inner_texts()]
    expect = [np.degrees(np.interp(t, scene.t, scene.q[:, j])) for j in range(scene.q.shape[1])]
    assert np.allclose(shown, expect, atol=0.02)
    k = int(np.searchsorted(scene.t, t))
    assert page.locator("#instr").inner_text() == scene.instructions[scene.instruction[k]]
    assert float(page.locator("#tcp").inner_text().split()[0]) == pytest.approx(scene.tcp_speed[k] * 1000, abs=1.0)
    assert float(page.locator("#slider").input_value()) == pytest.approx(t, abs=0.02)


# -- points, escaping, the robot model ----------------------------------------------------------


def test_hover_and_click_a_point_show_its_status_reason_joints_and_configuration(page, scene):
    """Real pointer events at a tool pose's projected screen position: hovering shows the point,
    a click pins it, a click away from every point releases it."""
    P = np.concatenate([p.X_WT[:, :3, 3] for p in scene.paths])
    view = scene.paths[0]
    k = int(np.flatnonzero(view.status == "singular")[3])
    x, y = hover_point(page, P, k, zoom=0.12)
    shown = point_panel(page)
    assert shown["path"] == "plate_loop" and shown["index"] == k and not shown["pinned"]
    assert shown["status"] == "singular" and shown["reason"] == view.reason[k]
    assert np.allclose(shown["joints"], np.degrees(view.q[k]), atol=0.01)
    assert shown["config"] == view.config[k]
    move(page, x, y, click=True)
    move(page, x + 300, y + 200)  # hovering elsewhere leaves a pinned point alone
    assert point_panel(page)["pinned"] and point_panel(page)["index"] == k
    move(page, *empty_spot(page, P), click=True)  # no point there
    assert point_panel(page)["index"] is None
    # an unreachable point of the second path: no joints, and it says so
    j = len(scene.paths[0].status) + int(np.flatnonzero(scene.paths[1].status == "unreachable")[6])
    hover_point(page, P, j, zoom=0.12)
    shown = point_panel(page)
    assert shown["path"] == "boss_circle" and shown["status"] == "unreachable" and shown["joints"] == []
    assert "no joint solution" in page.locator("#point").inner_text()
    page.evaluate("window.robsim.focus('cell')")


HOSTILE = "</script><img src=x onerror=alert(1)>"
EXAMPLE_X_FT = pose(rot_y(np.radians(35.0)), [0.06, 0.0, 0.14])  # robsim.viewer.example's bent torch


def test_every_user_string_is_text_in_the_page(scene, browser, tmp_path, artifacts):
    """Job, path, instruction, fixture and file names, reasons, warnings and suggestions hold markup:
    it renders as text, nothing is fetched and no dialog opens."""
    h = [f"{HOSTILE}#{i}" for i in range(12)]
    bodies = [dataclasses.replace(b, name=h[0]) if b.name == "table" else b for b in scene.bodies]
    paths = [dataclasses.replace(p, name=h[1 + i], reason=[h[3]] * len(p.status), config=[h[4]] * len(p.status))
             for i, p in enumerate(scene.paths)]
    rows = [dict(r, name=h[1 + i], reason=h[3], first_bad_point=0,
                 suggestions=[{"text": h[5], "changes": {h[6]: h[7]}, "verified": True}])
            for i, r in enumerate(scene.path_rows)]
    evil = dataclasses.replace(
        scene, title=h[8], bodies=bodies, paths=paths, path_rows=rows, instructions=[h[9]] * len(scene.instructions),
        programs={h[10]: h[11], "ok.mod": "MODULE ok\nENDMODULE\n"}, warnings=[h[2]], forced=True,
        collisions=[CollisionEvent(1.0, (h[0], "tool"), 0.001, 1.5)], summary={"cell": h[10], "status": h[3]},
        suggestions=[{"text": h[5], "changes": {}, "verified": False}])
    path = write_report(evil, tmp_path / "evil.html")
    raw = path.read_text()
    assert "<img" not in raw and h[8].replace("<", "&lt;").replace(">", "&gt;") in raw
    pg = open_report(browser, path)
    try:
        assert pg.locator("#title").inner_text() == h[8]
        assert pg.locator("#path-table tr.path-row td").nth(0).inner_text() == h[1]
        assert h[3] in pg.locator("#path-table tr.path-detail").nth(0).inner_text()
        sg = pg.locator("#path-table .suggestions li").nth(0).inner_text()
        assert h[5] in sg and h[6] in sg and "verified by re-planning" in sg
        assert pg.locator("#banner .warnings li").inner_text() == h[2]
        assert pg.locator("#summary").inner_text().count(h[10]) == 1
        n = pg.evaluate("window.robsim.setTime(1.2), window.robsim.draws")
        pg.wait_for_function(f"window.robsim.draws > {n}")
        assert pg.locator("#instr").inner_text() == h[9]
        assert h[0] in pg.locator("#contacts").inner_text() and h[0] in pg.locator("#collision-table").inner_text()
        pg.select_option("#prog-select", h[10])
        assert pg.locator("#prog-text").text_content() == h[11]
        pg.locator("#path-table button.linkish").nth(0).click()  # pin the first bad point
        shown = point_panel(pg)
        assert shown["path"] == h[1] and shown["reason"] == h[3] and shown["config"] == h[4]
        pg.screenshot(path=str(artifacts / "report_hostile.png"), full_page=True)
        assert pg.locator("img").count() == 0
        handlers = "[...document.querySelectorAll('*')].some((e) => [...e.attributes].some((a) => a.name.startsWith('on')))"
        assert not pg.evaluate(handlers)
        assert pg.dialogs == [] and pg.requests == [] and pg.problems == []
    finally:
        pg.close()


def test_the_live_viewer_draws_the_reports_robot(scene):
    """One source for the robot's display geometry: the live viewer gets the report's triangles,
    colours and link frames for every link and the tool, and the tool is the collision check's torch."""
    import socket

    from robsim.robots import geometry
    from robsim.viewer.live import serve

    meta, blob = scene.encode()
    m = json.loads(meta)
    robot = [b for b in m["bodies"] if b["link"] >= 0]
    assert [b["name"] for b in robot] == ["base", *[f"link_{i}" for i in range(1, 7)], "tool"]
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    v = serve(scene, port=port)
    try:
        for b in robot:
            V = np.frombuffer(blob, "<f4", b["vertices"]["n"], b["vertices"]["o"]).reshape(-1, 3)
            F = np.frombuffer(blob, "<i4", b["faces"]["n"], b["faces"]["o"]).reshape(-1, 3)
            h = v.meshes[b["name"]]
            assert len(F) <= (2 if b["name"] == "tool" else 1) * ROBOT_FACES
            assert np.array_equal(np.asarray(h.vertices, np.float32), V) and np.array_equal(np.asarray(h.faces), F)
            assert tuple(np.asarray(h.color).reshape(-1)) == tuple(int(round(255 * c)) for c in b["rgb"])
            assert v.scene.link_names[b["link"]] == m["link_names"][b["link"]]
        assert np.array_equal(v.scene.X_WL, scene.prepared().X_WL)  # both place the links by the same frames
    finally:
        v.stop()
    tool = next(b for b in scene.bodies if b.kind == "tool")
    Vt, Ft = geometry.shapes_mesh(geometry.torch_shapes(EXAMPLE_X_FT), sections=12)
    assert np.allclose(tool.vertices, Vt, atol=1e-6) and np.array_equal(tool.faces, Ft)


def test_a_urdf_robot_is_drawn_with_its_visual_meshes():
    """A URDF robot is drawn with its own meshes (in its link frames), the same bodies in both views."""
    import trimesh

    from robsim import robots
    from robsim.robots.urdf import load_urdf
    from robsim.viewer.robot import robot_bodies

    urdf = DATA / "kr6_r700_sixx" / "urdf" / "kr6_r700_sixx.urdf"
    r = robots.load(str(urdf))
    bodies, names = robot_bodies(r)
    model = load_urdf(urdf)
    assert len(names) == r.dof + 2 and [b.link for b in bodies] == list(range(r.dof + 1)) + [r.dof + 1]
    for b, shapes in zip(bodies[:-1], model.visuals, strict=True):
        parts = []
        for g in shapes:
            mesh = trimesh.load(str(g.filename), force="mesh") if g.kind == "mesh" else trimesh.creation.box(extents=g.size)
            parts.append(mesh.apply_transform(g.X_LG))
        want = trimesh.util.concatenate(parts)
        assert len(b.faces) == len(want.faces)
        assert np.allclose(np.asarray(b.vertices).min(0), want.bounds[0], atol=1e-6)
        assert np.allclose(np.asarray(b.vertices).max(0), want.bounds[1], atol=1e-6)
