"""The web viewer (viser, live) and the static HTML report of a job.

Both draw a :class:`~robsim.viewer.scene.Scene`: :func:`scene_from_job` fills one from a planned job
(:mod:`.job`), ``write_report`` turns it into ``DIR/report.html`` and ``serve`` shows it live on
http://127.0.0.1:8080. Importing this package is light; viser and plotly load only when used.
"""

from __future__ import annotations

from robsim.viewer.job import scene_from_job
from robsim.viewer.scene import STATUSES, Body, CollisionEvent, Edge, PathView, Scene

__all__ = ["Scene", "Body", "PathView", "Edge", "CollisionEvent", "STATUSES", "scene_from_job", "write_report", "serve",
           "serve_scene_cli"]


def write_report(scene: Scene, path, **kw):  # noqa: ANN001, ANN201 - see robsim.viewer.report.write_report
    """Write ``scene`` as one self-contained HTML file (:func:`robsim.viewer.report.write_report`)."""
    from robsim.viewer.report import write_report as _w

    return _w(scene, path, **kw)


def serve(scene: Scene, host: str = "127.0.0.1", port: int = 8080, **kw):  # noqa: ANN003, ANN201
    """Start the live viewer (:func:`robsim.viewer.live.serve`); returns its handle."""
    from robsim.viewer.live import serve as _s

    return _s(scene, host=host, port=port, **kw)


def serve_scene_cli(scene: Scene, host: str = "127.0.0.1", port: int = 8080, *, allow_remote: bool = False) -> None:
    """Serve ``scene`` live and block until Ctrl-C (the body of ``robsim view``); see ``serve`` for ``allow_remote``."""
    from robsim.viewer.live import serve_forever

    serve_forever(scene, host=host, port=port, allow_remote=allow_remote)
