"""``robsim upload``: send programs to a robot controller (FTP, UR, ABB RWS) and start them."""

from __future__ import annotations

from typing import Annotated

import typer

from robsim.cli.shell import app, console


@app.command("upload")
def upload_cmd(
    files: Annotated[list[str], typer.Argument(help="Program files to send.", show_default=False)],
    to: Annotated[
        str,
        typer.Option(
            "--to",
            help="Controller URL: ftp://user@host[:port]/dir, ur://host, rws://user@host (ABB RWS 1.0), "
            "rws2://user@host (RWS 2.0). The password comes from ROBSIM_PASSWORD or a prompt, never the URL.",
            show_default=False,
        ),
    ],
    dry_run: Annotated[bool, typer.Option("--dry-run", help="Print what would be sent; connect to nothing.")] = False,
    start: Annotated[bool, typer.Option("--start", help="Start the program after the upload (asks first).")] = False,
    yes: Annotated[bool, typer.Option("--yes", help="Do not ask before starting motion (scripts).")] = False,
    timeout: Annotated[
        float, typer.Option("--timeout", help="Seconds the whole upload may take (connect, retries, send, check, start).")
    ] = 30.0,
    wait: Annotated[
        float, typer.Option("--wait", help="After a start, seconds to wait for the program to end (0: do not wait).")
    ] = 0.0,
) -> None:
    """Send programs to a robot controller and, with --start, run them."""
    from robsim.controller import upload

    result = upload(
        files,
        to,
        dry_run=dry_run,
        start=start,
        yes=yes,
        timeout=timeout,
        wait=wait or None,
        log=lambda line: console.print(line, markup=False, highlight=False),
    )
    n = len(result.files)
    if result.dry_run:
        console.print(f"dry run: {n} file{'s' * (n != 1)} would go to {result.url}; nothing was sent", highlight=False)
        return
    checked = sum(f.verified for f in result.files)
    console.print(f"{n} file{'s' * (n != 1)} sent to {result.url} ({checked} checked on the controller)", highlight=False)
    if result.started:
        console.print(f"program {result.state}", highlight=False)
