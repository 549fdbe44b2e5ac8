"""Transports to real robot controllers: send the program and, when asked, run it.

``upload(files, url)`` picks the transport from the URL scheme:

==========================  ===============================================================
``ftp://user@host/dir``     FTP (Fanuc ``MD:``, KUKA/Stäubli folders, Yaskawa): binary, temp
                            name then rename, size checked. Cannot start programs.
``ur://host``               Universal Robots: dashboard checks, URScript to the secondary
                            interface (30002), run state from the primary interface (30001).
``rws://user@host``         ABB RWS 1.0 (RobotWare 6): HTTP + Digest.
``rws2://user@host``        ABB RWS 2.0 (RobotWare 7): HTTPS + Basic, ``hal+json;v=2.0``.
==========================  ===============================================================

Safety: nothing moves unless ``start=True``, and a start is confirmed first (``yes=True`` skips
the question; with no terminal and no ``yes`` the upload is refused). A password comes from the
``password`` argument, ``ROBSIM_PASSWORD`` or a prompt, never from the URL (also not written
``%3A``), and never appears in the log or an error. Connection errors are retried with
exponential backoff; rejected commands are not. ``timeout`` bounds the whole upload, retries
included; what a controller sends is bounded in size, and an answer that breaks the protocol is a
``ProtocolError`` (an ``InputError``: exit 2).

Each transport is one module of this package that declares ``TRANSPORT`` (``common.Transport``:
its URL schemes, their options and rules, what it serves); :func:`transports` finds them. This
package imports nothing of RobSim but ``robsim.errors``.
"""

from __future__ import annotations

import functools
import importlib
import os
import pkgutil
from collections.abc import Callable, Sequence

from robsim.controller import common
from robsim.controller.common import (
    DEFAULT_BACKOFF,
    DEFAULT_RETRIES,
    DEFAULT_TIMEOUT,
    PASSWORD_ENV,
    Options,
    ProtocolError,
    RemoteFile,
    SafeLog,
    Target,
    Transport,
    UploadResult,
    check_seconds,
    confirm_motion,
    describe_error,
    get_password,
    is_connection_error,
    read_payloads,
    redact,
)
from robsim.errors import ControllerError, InputError, RobSimError

__all__ = [
    "PASSWORD_ENV",
    "ProtocolError",
    "RemoteFile",
    "Target",
    "Transport",
    "UploadResult",
    "parse_url",
    "transports",
    "upload",
]


@functools.lru_cache(maxsize=1)
def transports() -> tuple[Transport, ...]:
    """The ``TRANSPORT`` declaration of every transport module of this package, by module name."""
    found = sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_") and m.name != "common")
    return tuple(importlib.import_module(f"{__name__}.{name}").TRANSPORT for name in found)


def parse_url(url: str) -> Target:
    """Parse and check a controller URL (see the module docstring and ``common.parse_url``)."""
    return common.parse_url(url, transports())


def upload(
    files: Sequence[str | os.PathLike[str]] | str | os.PathLike[str],
    url: str,
    *,
    dry_run: bool = False,
    start: bool = False,
    yes: bool = False,
    timeout: float = DEFAULT_TIMEOUT,
    password: str | None = None,
    log: Callable[[str], object] = print,
    wait: float | None = None,
    retries: int = DEFAULT_RETRIES,
    backoff: float = DEFAULT_BACKOFF,
    confirm: Callable[[str], bool] | None = None,
) -> UploadResult:
    """Send program files to a controller and optionally start them.

    Parameters
    ----------
    files : path or sequence of paths
        Program files to send (their names are kept on the controller).
    url : str
        Controller URL, see the module docstring.
    dry_run : bool
        Print what would be sent and do nothing (no connection, no password prompt).
    start : bool
        Start the program after the upload (UR: sending the script starts it). Confirmed first.
    yes : bool
        Skip the confirmation (scripts).
    timeout : float
        Seconds the whole upload may take: connecting, retries, sending, checking, loading and the
        controller's report that the program started (time spent on the confirmation question
        does not count). At most one day.
    password : str, optional
        Password; default ``ROBSIM_PASSWORD`` or a prompt.
    log : callable
        Receives one line per step (secrets masked).
    wait : float, optional
        After a confirmed start, seconds to wait for the program to end (``state="finished"``).
    retries, backoff : int, float
        Connection-error retries and the first backoff delay in seconds (doubling each time), as
        long as the timeout leaves time for them.
    confirm : callable, optional
        Answers the confirmation question instead of the terminal (returns True to go on).

    Returns
    -------
    UploadResult

    Raises
    ------
    InputError
        Bad URL or files, a password in the URL, a start that cannot be confirmed; a
        ``ProtocolError`` when what the controller sent breaks its protocol or a size bound.
    ControllerError
        The controller refused something, the connection failed after the retries, or the
        timeout ran out.
    """
    target = parse_url(url)
    items = read_payloads(files)
    timeout, wait, backoff = _checked(timeout, wait, retries, backoff)
    if start and target.transport is not None and target.transport.cannot_start:
        raise InputError(target.transport.cannot_start)
    lines: list[str] = []

    def _collect(line: str) -> None:
        lines.append(line)
        log(line)

    safe = SafeLog(_collect, [password] if password else [])
    opts = Options(
        dry_run=dry_run,
        start=start,
        yes=yes,
        timeout=timeout,
        retries=retries,
        backoff=backoff,
        wait=wait,
        log=safe,
        confirm=confirm,
    )
    try:
        result = _dispatch(target, items, opts, password, safe)
    except RobSimError as exc:
        masked = redact(str(exc), safe.secrets)
        if masked != str(exc):
            raise type(exc)(masked) from None
        raise
    except Exception as exc:
        # Every transport turns what it expects into a RobSimError; this is the net under them, so
        # that a dropped connection is one sentence and nothing unexpected can print a secret.
        what = describe_error(exc) if is_connection_error(exc) else f"{type(exc).__name__}: {exc}"
        raise ControllerError(redact(f"the upload to {target.display()} failed: {what}.", safe.secrets)) from None
    result.log = lines
    return result


def _checked(timeout: float, wait: float | None, retries: int, backoff: float) -> tuple[float, float | None, float]:
    """The timing options, checked: ``(timeout, wait, backoff)`` in seconds."""
    timeout = check_seconds("timeout", timeout)
    if wait is not None:
        wait = check_seconds("wait", wait, zero=True)
    if not (isinstance(retries, int) and 0 <= retries <= 100):
        raise InputError(f"retries must be a whole number from 0 to 100; got {retries!r}.")
    return timeout, wait, check_seconds("backoff", backoff, zero=True)


def _dispatch(target: Target, items: list, opts: Options, password: str | None, safe: SafeLog) -> UploadResult:
    transport = target.transport
    if transport is None:  # parse_url always sets it
        raise ControllerError(f"no transport for {target.scheme}://")
    module = importlib.import_module(transport.module)
    if not transport.password:  # the transport confirms a start itself, after its own checks
        return module.upload(target, items, opts)
    if opts.start and not opts.dry_run:
        # Asked before connecting, so that a refusal changes nothing on the controller.
        confirm_motion(f"Upload {', '.join(i.name for i in items)} to {target.display()} and start it.", opts)
    with opts.deadline.paused():  # a person may be typing it
        secret = "" if opts.dry_run else get_password(target, password)
    if secret:
        safe.secrets.append(secret)
    return module.upload(target, items, opts, secret)
