"""``robsim view``: plan a cell and show it in the live web viewer."""

from __future__ import annotations

from typing import Annotated

import typer

from robsim.cli.job import demo_cell
from robsim.cli.shell import app


@app.command("view")
def view_cmd(
    cell: Annotated[str, typer.Argument(help="Cell file (YAML), or 'demo' for the built-in example.")],
    host: Annotated[str, typer.Option(help="Interface to listen on (this machine only unless --allow-remote).")] = "127.0.0.1",
    port: Annotated[int, typer.Option(help="Port (0: any free port; the one in use is printed).")] = 8080,
    allow_remote: Annotated[bool, typer.Option("--allow-remote", help="Allow a --host other than loopback. The viewer has "
                                               "no authentication: anyone who reaches it sees the cell.")] = False,
) -> None:
    """Plan the cell and show it in the web viewer (viser) until Ctrl-C."""
    import tempfile

    from robsim import dynamics, pipeline
    from robsim.viewer import scene_from_job, serve_scene_cli
    from robsim.viewer.live import check_address

    check_address(host, port, allow_remote=allow_remote)  # before planning: a busy port fails at once
    path = demo_cell() if cell == "demo" else cell
    with tempfile.TemporaryDirectory() as tmp:
        res = pipeline.run(path, tmp, report=False)
    torques = dynamics.trajectory_torques(res.robot, res.trajectory, payload_mass=res.cell.tool_mass,
                                          payload_com=res.cell.tool_com)
    scene = scene_from_job(res.cell, res.robot, res.plan, res.paths, program_files=res.program_text, summary=res.summary,
                           torques=torques)
    serve_scene_cli(scene, host, port, allow_remote=allow_remote)

