"""The live viser viewer: serves on a local port, plays the job, picks edges; checked in headless Chromium."""

from __future__ import annotations

import io
import socket

import numpy as np
import pytest
import trimesh

from robsim.viewer.example import example_scene
from robsim.viewer.live import _decimate, _ray_hit, _sticks, pick_edge, serve
from robsim.viewer.scene import Edge


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _png(data: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"), dtype=np.float64)


@pytest.fixture(scope="module")
def viewer():
    v = serve(example_scene(), port=_free_port())
    yield v
    v.stop()


def test_pick_edge_nearest_within_tolerance():
    edges = [Edge(7, "line", np.array([[0.0, 0, 0], [1, 0, 0]])), Edge(9, "arc", np.array([[0.0, 1, 0], [1, 1, 0]]))]
    e, d = pick_edge(edges, np.array([0.5, 0.004, 0.0]))
    assert (e.id, e.kind) == (7, "line") and d == pytest.approx(0.004)
    assert pick_edge(edges, np.array([0.5, 0.5, 0.0]), tol=0.01) is None
    assert pick_edge(edges, np.array([0.5, 0.9, 0.0]), tol=0.2)[0].id == 9


def test_decimate_keeps_the_shape_within_budget():
    m = trimesh.creation.icosphere(subdivisions=5, radius=0.1)  # 20480 faces
    V, F = _decimate(m.vertices, m.faces, 2000)
    assert 300 < len(F) <= 2000 and V.dtype == np.float32 and F.dtype == np.uint32
    assert F.max() < len(V) and np.all((F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2]))
    r = np.linalg.norm(V, axis=1)
    assert np.all(np.abs(r - 0.1) < 0.01)  # within a cell of the sphere
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1).sum()
    assert area == pytest.approx(4 * np.pi * 0.1**2, rel=0.05)  # no holes torn into it
    V2, F2 = _decimate(m.vertices, m.faces, 30000)  # within budget: unchanged
    assert len(F2) == 20480 and np.allclose(V2, m.vertices, atol=1e-7)


def test_sticks_are_outward_prisms_and_needles_around_segments():
    seg = np.array([[[0.0, 0, 0], [0, 0, 0.02]], [[0.1, 0, 0], [0.1, 0.03, 0.0]], [[0, 0, 0], [-0.02, 0, 0]]])
    for needle, nv, nf in ((False, 6, 6), (True, 4, 3)):
        V, F = _sticks(seg, 0.001, needle=needle)
        assert V.shape == (nv * 3, 3) and F.shape == (nf * 3, 3)
        a, b = np.repeat(seg[:, 0], nv, axis=0), np.repeat(seg[:, 1], nv, axis=0)
        d = (b - a) / np.linalg.norm(b - a, axis=1, keepdims=True)
        off = (V - a) - np.einsum("ij,ij->i", V - a, d)[:, None] * d
        assert np.all(np.linalg.norm(off, axis=1) <= 0.001 + 1e-6)  # every vertex within the radius of its axis
        c = V[F].mean(axis=1)
        n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
        ia = np.repeat(np.arange(3), nf)
        out = (c - seg[ia, 0]) - np.einsum("ij,ij->i", c - seg[ia, 0], d[::nv][ia])[:, None] * d[::nv][ia]
        assert np.all(np.einsum("ij,ij->i", n, out) > 0)  # faces point away from the axis
    assert np.allclose(V[3::4], seg[:, 1], atol=1e-7)  # each needle ends at its segment's end


def test_ray_hits_the_workpiece_top_and_names_its_edge(viewer):
    s = viewer.scene
    wp = next(b for b in s.bodies if b.kind == "workpiece")
    e0 = s.edges[0].points  # first plate edge (a line along the plate's x)
    target = 0.5 * (e0[0] + e0[-1]) + np.array([0.0, 0.004, 0.0])  # 4 mm inside the plate
    hit = _ray_hit(np.asarray(wp.vertices), np.asarray(wp.faces), target + [0.0, 0.0, 1.0], np.array([0.0, 0.0, -1.0]))
    assert hit is not None and hit[2] == pytest.approx(target[2], abs=1e-6)
    e, d = pick_edge(s.edges, hit)
    assert (e.id, e.kind) == (0, "line") and d == pytest.approx(0.004, abs=1e-5)


def test_live_viewer_in_the_browser(viewer, browser, artifacts):
    assert viewer.server.get_port() == viewer.port
    pg = browser.new_page(viewport={"width": 1280, "height": 900})
    errors: list[str] = []
    pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    pg.on("pageerror", lambda e: errors.append(str(e)))
    try:
        pg.goto(f"http://127.0.0.1:{viewer.port}")
        pg.get_by_role("button", name="Play").wait_for(timeout=60_000)  # the page is live (slow on a loaded machine)
        pg.wait_for_selector("canvas", timeout=60_000)
        pg.wait_for_selector(".uplot", timeout=60_000)
        pg.wait_for_timeout(1500)  # meshes streamed and drawn
        box = pg.locator("canvas").first.bounding_box()  # page clips: element shots wait for a still canvas
        a = _png(pg.screenshot(path=str(artifacts / "live_0.png"), clip=box))
        assert a.std(axis=(0, 1)).mean() > 10.0
        assert viewer.t == 0.0 and not viewer.playing
        pg.get_by_role("button", name="Play").click()
        pg.wait_for_timeout(1500)
        assert viewer.playing and viewer.t > 0.5
        pg.get_by_role("button", name="Pause").click(force=True)  # the panel re-renders while playing
        pg.wait_for_timeout(500)
        assert not viewer.playing
        b = _png(pg.screenshot(path=str(artifacts / "live_1.png"), clip=box))
        # the robot stands left of the panel; the frames differ there
        changed = np.abs(a - b).max(axis=-1) > 30
        assert changed[:, : int(0.65 * a.shape[1])].mean() > 0.002
        assert pg.locator(".uplot").count() >= 3  # position, velocity, acceleration (+ torque)
        assert pg.get_by_text("TCP speed").count() >= 1
        pg.screenshot(path=str(artifacts / "live_page.png"))
        # edge picking: look straight down at the middle of edge 0 and click the canvas centre
        e0 = viewer.scene.edges[0].points
        mid = 0.5 * (e0[0] + e0[-1]) + np.array([0.0, 0.01, 0.0])  # 10 mm inside the plate
        viewer.set_time(0.0)  # the robot away from the plate
        cam = next(iter(viewer.server.get_clients().values())).camera
        cam.position = mid + np.array([0.0, -0.05, 0.5])
        cam.look_at = mid
        pg.wait_for_timeout(1500)
        pg.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
        pg.wait_for_timeout(800)
        pg.screenshot(path=str(artifacts / "live_pick.png"))
        assert viewer.picked == (0, "line")
        assert pg.get_by_text("Edge 0").count() >= 1
        assert errors == []
    finally:
        pg.close()


def test_set_time_moves_links_and_marks_collisions(viewer):
    c = viewer.scene.collisions[0]
    viewer.set_time(c.t + 0.01)
    assert viewer.t == pytest.approx(c.t + 0.01)
    assert viewer.red == set(c.pair)
    viewer.set_time(0.0)
    assert viewer.red == set()
    viewer.set_time(1e9)
    assert viewer.t == pytest.approx(viewer.scene.duration)


# -- security: names are text, the listening address is checked ------------------------------


class _Witness:
    """A real HTTP server on 127.0.0.1 that records every request: an image or link that a name
    smuggled into the page would be fetched from here."""

    def __init__(self) -> None:
        import http.server
        import threading

        hits = self.hits = []

        class Handler(http.server.BaseHTTPRequestHandler):
            def do_GET(self) -> None:  # noqa: N802
                hits.append(self.path)
                self.send_response(204)
                self.end_headers()

            def log_message(self, *args) -> None:  # noqa: ANN002
                return

        self._srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.port = self._srv.server_address[1]
        self._thread = threading.Thread(target=self._srv.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)

    def __enter__(self) -> _Witness:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._srv.shutdown()
        self._srv.server_close()


def _small_scene():
    return example_scene(step=0.004, dome_subdivisions=2)


def _hostile_scene(port: int):
    import dataclasses

    from robsim.viewer.scene import CollisionEvent, PathView

    base = f"http://127.0.0.1:{port}"
    s = _small_scene()
    html_img = f'<img src="{base}/instr.png">'
    md = f"![md]({base}/md.png) [mdlink]({base}/md-link) {base}/autolink www.example.com <{base}/angle>"
    body_xss = "<img src=x onerror=alert(1)>"
    bodies = [dataclasses.replace(b, name=body_xss) if b.name == "table" else b for b in s.bodies]
    collisions = [CollisionEvent(c.t, tuple(body_xss if n == "table" else n for n in c.pair), c.depth, c.t_end)
                  for c in s.collisions]
    return dataclasses.replace(
        s,
        title=f'Job <img src="{base}/title.png"> **bold** <a href="{base}/title-link">t</a> {md}',
        bodies=bodies,
        collisions=collisions,
        paths=[PathView(f'<a href="{base}/path">{p.name}</a>', p.X_WT, p.status) for p in s.paths],
        instructions=[f"{txt} {html_img} `tick` {md} <script>fetch('{base}/script')</script>" for txt in s.instructions],
        joint_names=[f'J{i + 1}<img src="{base}/joint{i + 1}.png">' for i in range(len(s.joint_names))],
    ).validate(), html_img, body_xss


def test_user_names_are_shown_as_text_and_fetch_nothing(browser):
    """HTML, markdown and bare-URL payloads in the job, path, instruction, joint and body names: the
    page shows them literally, creates no link or image from them and requests nothing from the
    witness server; a trusted markdown image on the same page is fetched (the witness works)."""
    with _Witness() as witness:
        scene, html_img, body_xss = _hostile_scene(witness.port)
        v = serve(scene, port=0)
        pg = browser.new_page(viewport={"width": 1280, "height": 900})
        dialogs: list[str] = []
        pg.on("dialog", lambda d: (dialogs.append(d.message), d.dismiss()))
        try:
            pg.goto(f"http://127.0.0.1:{v.port}")
            pg.get_by_role("button", name="Play").wait_for(timeout=60_000)
            pg.wait_for_selector(".uplot", timeout=60_000)
            table_hit = next(c for c in scene.collisions if body_xss in c.pair)
            v.set_time(table_hit.t)  # the contacts line names the renamed body, the panel the instruction there
            pg.get_by_text("Contacts").first.wait_for(timeout=30_000)
            pg.wait_for_timeout(1500)
            text = pg.locator("body").inner_text()
            found = pg.evaluate(
                """port => ({
                    links: [...document.querySelectorAll('a')].filter(a => (a.href || '').includes(':' + port)).length,
                    autolinks: [...document.querySelectorAll('a')].filter(a => /example\\.com/.test(a.href || '')).length,
                    images: [...document.querySelectorAll('img')].filter(i => (i.src || '').includes(':' + port)
                                                                           || i.getAttribute('src') === 'x').length,
                    scripts: [...document.querySelectorAll('script')].filter(s => s.textContent.includes(':' + port)).length,
                })""",
                witness.port,
            )
            assert found == {"links": 0, "autolinks": 0, "images": 0, "scripts": 0}
            assert witness.hits == [] and dialogs == []
            assert html_img in text and "**bold**" in text and "`tick`" in text  # shown as typed
            assert f"[mdlink](http://127.0.0.1:{witness.port}/md-link)" in text
            assert body_xss in text and f'J1<img src="http://127.0.0.1:{witness.port}/joint1.png">' in text
            # the control: the same page does fetch an image that trusted markdown puts there
            v.server.gui.add_markdown(f"![control](http://127.0.0.1:{witness.port}/control.png)")
            pg.wait_for_timeout(1500)
            assert witness.hits == ["/control.png"]
        finally:
            pg.close()
            v.stop()


def test_listening_address_is_checked(capsys):
    from robsim.errors import InputError
    from robsim.viewer.live import check_address, is_loopback

    assert is_loopback("127.0.0.1") and is_loopback("127.3.4.5") and is_loopback("::1") and is_loopback("localhost")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.10") and not is_loopback("")
    with pytest.raises(InputError, match=r"no authentication.*--host 0\.0\.0\.0 would open it.*--allow-remote"):
        check_address("0.0.0.0", 0)
    check_address("0.0.0.0", 0, allow_remote=True)
    with pytest.raises(InputError, match="viewer port 70000 is not a number from 0 to 65535"):
        check_address("127.0.0.1", 70000)
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen(1)
        port = busy.getsockname()[1]
        with pytest.raises(InputError, match=rf"^port {port} on 127\.0\.0\.1 is in use by another program; choose"):
            serve(_small_scene(), port=port)
    v = serve(_small_scene(), host="0.0.0.0", port=0, allow_remote=True)
    try:
        assert v.port > 0
        err = capsys.readouterr().err
        assert f"warning: the viewer on http://0.0.0.0:{v.port} has no authentication" in err
    finally:
        v.stop()


def test_view_command_refuses_before_planning(capsys):
    """``robsim view``: a busy port or a remote host without --allow-remote is exit 2 and one
    sentence, at once (the cell is not planned: 'nope.yaml' does not even exist)."""
    from robsim.cli import main

    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen(1)
        port = busy.getsockname()[1]
        assert main(["view", "nope.yaml", "--port", str(port)]) == 2
        err = capsys.readouterr().err
        assert err.strip() == (f"error: port {port} on 127.0.0.1 is in use by another program; choose another with --port "
                               "(--port 0 picks a free one).")
    assert main(["view", "nope.yaml", "--host", "0.0.0.0", "--port", "0"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--allow-remote" in err
