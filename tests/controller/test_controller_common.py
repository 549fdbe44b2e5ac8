"""URL parsing, secrets, retries, timeouts and confirmation shared by the controller transports."""

from __future__ import annotations

import ast
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from _paths import ROOT
from robsim.controller import parse_url, upload
from robsim.controller.common import Options, SafeLog, confirm_motion, get_password, is_connection_error, with_retries
from robsim.errors import ControllerError, InputError


def test_parse_urls() -> None:
    t = parse_url("ftp://robot@10.1.2.3:2121/MD:/sub?mode=active&rename=0")
    assert (t.scheme, t.host, t.port, t.user, t.segments) == ("ftp", "10.1.2.3", 2121, "robot", ("MD:", "sub"))
    assert t.options == {"mode": "active", "rename": "0"}
    assert t.display() == "ftp://robot@10.1.2.3:2121/MD:/sub"
    t = parse_url("ftp://u@h/%2Fusr/usrapp")
    assert t.segments == ("/usr", "usrapp")
    t = parse_url("rws://Default%20User@192.168.125.1")
    assert (t.user, t.port, t.options) == ("Default User", None, {})
    assert t.display() == "rws://Default%20User@192.168.125.1"
    t = parse_url("rws2://admin@robot.local:8443?task=T_ROB2&cafile=/tmp/c.pem")
    assert t.options == {"task": "T_ROB2", "cafile": "/tmp/c.pem"}
    t = parse_url("UR://192.168.0.10?dashboard=1&primary=2&secondary=3")
    assert t.scheme == "ur" and t.options == {"dashboard": "1", "primary": "2", "secondary": "3"}


@pytest.mark.parametrize(
    "url, message",
    [
        ("ftp://robot:hunter2@h/MD", "contains a password"),
        ("rws://Default%20User:robotics@h", "contains a password"),
        ("ftp://robot:@h/MD", "contains a password"),
        ("http://h", "not supported"),
        ("ftp:///MD", "has no host"),
        ("ur://h/programs", "take no path"),
        ("ur://admin@h", "take no user name"),
        ("ur://h?dashboard=http", "is not a port number"),
        ("rws2://u@h?load=maybe", "must be one of 1, 0"),
        ("rws://u@h?cafile=x", "option 'cafile' is not known for rws://"),
        ("ftp://u@h:0x15/", "port in the controller URL is not a number from 1 to 65535"),
        ("ftp://u@h:0/", "port in the controller URL is not a number from 1 to 65535"),
        ("ftp://user%3Ahunter2@h/MD", "contains a password"),
        ("ftp://u@h/MD?mode=active&mode=passive", "option mode is given twice"),
    ],
)
def test_bad_urls(url: str, message: str) -> None:
    with pytest.raises(InputError, match=message) as ei:
        parse_url(url)
    assert "hunter2" not in str(ei.value) and "robotics" not in str(ei.value)


def test_password_sources(monkeypatch) -> None:
    t = parse_url("rws://Default%20User@h")
    monkeypatch.delenv("ROBSIM_PASSWORD", raising=False)
    assert get_password(t, "given") == "given"
    assert get_password(t, prompt=lambda q: "typed" if q == "Password for Default User@h: " else "?") == "typed"
    with pytest.raises(InputError, match="set ROBSIM_PASSWORD"):
        get_password(t)
    monkeypatch.setenv("ROBSIM_PASSWORD", "from-env")
    assert get_password(t) == "from-env"
    monkeypatch.delenv("ROBSIM_PASSWORD")
    assert get_password(parse_url("ftp://anonymous@h/MD")) == "anonymous@"
    assert get_password(parse_url("ftp://h/MD")) == "anonymous@"


def test_safe_log_masks_secrets() -> None:
    lines: list[str] = []
    log = SafeLog(lines.append, ["s3cr3t"])
    log("login with s3cr3t failed; s3cr3t again")
    assert lines == ["login with *** failed; *** again"]


def test_retries_back_off_for_connection_errors_only() -> None:
    delays: list[float] = []
    lines: list[str] = []
    opts = Options(retries=3, backoff=0.5, log=lines.append, sleep=delays.append)
    calls = []

    def flaky() -> str:
        calls.append(1)
        if len(calls) < 3:
            raise ConnectionResetError("reset")
        return "ok"

    assert with_retries("talking", flaky, opts) == "ok"
    assert delays == [0.5, 1.0]
    assert len(lines) == 2 and lines[0] == "talking: connection reset by the controller; retrying in 0.50 s (1/3)"

    delays.clear()
    with pytest.raises(ControllerError, match=r"talking failed: timed out \(4 attempts\)"):
        with_retries("talking", lambda: (_ for _ in ()).throw(TimeoutError()), opts)
    assert delays == [0.5, 1.0, 2.0]

    delays.clear()
    rejected = []

    def refuse() -> None:
        rejected.append(1)
        raise ControllerError("controller said no")

    with pytest.raises(ControllerError, match="controller said no"):
        with_retries("talking", refuse, opts)
    assert rejected == [1] and delays == []
    with pytest.raises(ValueError):
        with_retries("talking", lambda: int("x"), opts)
    assert delays == []


def test_connection_error_classes() -> None:
    import errno
    import ssl

    assert is_connection_error(ConnectionRefusedError())
    assert is_connection_error(BrokenPipeError())
    assert is_connection_error(EOFError())
    assert is_connection_error(OSError(errno.EHOSTUNREACH, "No route to host"))
    assert is_connection_error(ssl.SSLEOFError())
    assert not is_connection_error(ssl.SSLCertVerificationError())
    assert not is_connection_error(OSError(errno.ENOENT, "No such file"))
    assert not is_connection_error(socket.gaierror(-2, "Name or service not known"))
    assert not is_connection_error(ValueError())


def test_confirm_motion() -> None:
    confirm_motion("x.", Options(yes=True))
    confirm_motion("x.", Options(confirm=lambda q: True))
    with pytest.raises(ControllerError, match="not confirmed"):
        confirm_motion("x.", Options(confirm=lambda q: False))
    with pytest.raises(InputError, match="no terminal to ask on, so pass --yes"):
        confirm_motion("Start x.", Options())


def test_silent_server_times_out(tmp_path: Path) -> None:
    """A listener that accepts and never says a word: the dashboard banner never comes. The timeout is
    the whole operation's deadline, so the first attempt uses it up and no retry follows."""
    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(8)
    held: list[socket.socket] = []
    stop = threading.Event()

    def accept() -> None:
        srv.settimeout(0.05)
        while not stop.is_set():
            try:
                held.append(srv.accept()[0])
            except OSError:
                pass

    th = threading.Thread(target=accept, daemon=True)
    th.start()
    p = tmp_path / "a.script"
    p.write_text("def a():\n  sleep(0.1)\nend\n")
    port = srv.getsockname()[1]
    lines: list[str] = []
    try:
        with pytest.raises(
            ControllerError,
            match=r"UR dashboard at 127.0.0.1:\d+ failed: timed out; the 0.4 s timeout of the whole operation ran out "
            r"\(1 attempt\)",
        ):
            upload([p], f"ur://127.0.0.1?dashboard={port}", start=True, yes=True, timeout=0.4, retries=3, backoff=0.01,
                   log=lines.append)
    finally:
        stop.set()
        th.join(1)
        for s in held:
            s.close()
        srv.close()
    assert len(held) == 1 and lines == []


def test_retry_only_while_the_deadline_allows() -> None:
    """A refused connection is retried with backoff, but a retry whose backoff would outlast the deadline is
    not made: the error then names the timeout."""
    delays: list[float] = []
    opts = Options(timeout=1.0, retries=5, backoff=0.4, log=lambda line: None, sleep=delays.append)
    with pytest.raises(ControllerError, match=r"talking failed: connection refused; the 1 s timeout .* \(1 attempt\)"):
        opts.deadline._end -= 0.7  # 0.3 s left: less than the first backoff
        with_retries("talking", lambda: (_ for _ in ()).throw(ConnectionRefusedError()), opts)
    assert delays == []


def test_deadline_pause_grace_and_restart() -> None:
    from robsim.controller.common import CLEANUP_GRACE, Deadline

    d = Deadline(0.2)
    with d.paused():
        time.sleep(0.3)
    assert 0.1 < d.left() <= 0.2  # the pause did not count
    d._end -= 1.0
    assert d.expired
    with pytest.raises(TimeoutError):
        d.timeout()
    with d.cleanup():
        assert CLEANUP_GRACE - 1.0 < d.left() <= CLEANUP_GRACE
    assert d.expired
    d.restart(5.0)
    assert 4.9 < d.left() <= 5.0 and d.seconds == 5.0


@pytest.mark.parametrize(
    "kw, message",
    [
        ({"timeout": float("nan")}, "timeout must be more than 0 and at most 86400 seconds"),
        ({"timeout": float("inf")}, "timeout must be more than 0"),
        ({"timeout": 0}, "timeout must be more than 0"),
        ({"timeout": 1e300}, "timeout must be more than 0"),
        ({"wait": -1.0}, "wait must be zero or more"),
        ({"retries": -1}, "retries must be a whole number from 0 to 100"),
        ({"backoff": float("nan")}, "backoff must be zero or more"),
    ],
)
def test_bad_numbers(tmp_path: Path, kw: dict, message: str) -> None:
    p = tmp_path / "a.ls"
    p.write_text("x")
    with pytest.raises(InputError, match=message):
        upload([p], "ftp://u@127.0.0.1/MD", dry_run=True, log=lambda line: None, **kw)


def test_file_names_with_control_characters_are_refused(tmp_path: Path) -> None:
    p = tmp_path / "a\r\nDELE b.ls"
    p.write_text("x")
    with pytest.raises(InputError, match="has a control character or undecodable bytes in its name"):
        upload([p], "ftp://u@127.0.0.1/MD", dry_run=True, log=lambda line: None)


def test_package_imports_only_errors_from_robsim() -> None:
    code = (
        "import sys; import robsim.controller, robsim.controller.ftp, robsim.controller.ur, robsim.controller.rws; "
        "print(sorted(m for m in sys.modules if m.startswith('robsim')))"
    )
    src = ROOT / "src"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, env={"PYTHONPATH": str(src), "PATH": ""}
    ).stdout
    mods = ast.literal_eval(out)
    assert set(mods) == {
        "robsim",
        "robsim.errors",
        "robsim.controller",
        "robsim.controller.common",
        "robsim.controller.ftp",
        "robsim.controller.ur",
        "robsim.controller.rws",
        "robsim.controller._rws_http",
    }
