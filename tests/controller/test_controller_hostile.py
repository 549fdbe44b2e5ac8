"""``robsim upload`` against hostile servers on 127.0.0.1: secrets in URLs, drip, endless replies, floods.

Every case runs the real command (``robsim.cli.main``) against a real server from ``tests/servers``
and checks the exit code, that stderr is one sentence, and that the whole command ends within
``--timeout`` + 2 s (``--timeout`` bounds the whole operation, not each read).
"""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pytest

from robsim.cli import main
from servers.certs import self_signed
from servers.ftp_server import FtpServer
from servers.rws_server import RwsServer
from servers.ur_server import URSimulator

SECRET = "s3cret-Pa55"


def _upload(capsys, files: list[Path], url: str, timeout: float, *extra: str) -> tuple[int, str, str, float]:
    """Run ``robsim upload`` in a thread; (exit code, stdout, stderr, seconds). Fails if it is still running
    ``timeout`` + 10 s later, so that a regression shows as a failure, not as a hung test run."""
    out: dict[str, object] = {}

    def run() -> None:
        out["rc"] = main(["upload", *map(str, files), "--to", url, "--timeout", str(timeout), *extra])

    t0 = time.monotonic()
    th = threading.Thread(target=run, daemon=True)
    th.start()
    th.join(timeout + 10)
    elapsed = time.monotonic() - t0
    assert not th.is_alive(), f"robsim upload still running after {elapsed:.1f} s (--timeout {timeout})"
    cap = capsys.readouterr()
    return int(out["rc"]), cap.out, cap.err, elapsed  # type: ignore[call-overload]


def _one_sentence(err: str) -> str:
    assert err.count("\n") == 1 and err.startswith("error: ") and "Traceback" not in err and "internal error" not in err, err
    return err


@pytest.fixture
def program(tmp_path: Path) -> Path:
    p = tmp_path / "WELD1.LS"
    p.write_bytes(b"/PROG  WELD1\r\n/MN\r\n   1:J P[1] 100% FINE ;\r\n/END\r\n")
    return p


@pytest.fixture
def module(tmp_path: Path) -> Path:
    p = tmp_path / "WeldDemo.mod"
    p.write_bytes(b"MODULE WeldDemo\n  PROC main()\n  ENDPROC\nENDMODULE\n")
    return p


@pytest.fixture
def script(tmp_path: Path) -> Path:
    p = tmp_path / "weld1.script"
    p.write_text("def weld1():\n  sleep(0.1)\nend\n")
    return p


@pytest.fixture
def ftp(tmp_path: Path):
    root = tmp_path / "root"
    (root / "MD").mkdir(parents=True)
    with FtpServer(root, password=SECRET) as srv:
        yield srv


# -- secrets --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "userinfo",
    ["user%3Asecret", "user%3asecret", "user:secret", "user%3A", "Default%20User%3Asecret"],
)
def test_password_in_the_url_is_refused_and_never_echoed(ftp: FtpServer, program: Path, capsys, userinfo: str) -> None:
    url = f"ftp://{userinfo}@127.0.0.1:{ftp.port}/MD"
    rc, out, err, _ = _upload(capsys, [program], url, 3)
    assert rc == 2
    assert _one_sentence(err) == (
        "error: the controller URL contains a password (a ':' in the user name, also when written %3A); remove it and "
        "set ROBSIM_PASSWORD or enter it at the prompt.\n"
    )
    assert "secret" not in out + err and "%3A" not in err.replace("written %3A", "")
    assert ftp.state.connections == 0 and not any("secret" in line for line in ftp.state.log)


def test_run_upload_refuses_a_password_before_planning(program: Path, capsys) -> None:
    """``run --upload`` checks the URL before planning: the cell does not even exist here."""
    rc = main(["run", "missing-cell.yaml", "--upload", "ftp://robot%3Asecret@127.0.0.1/MD"])
    err = capsys.readouterr().err
    assert rc == 2 and "contains a password" in _one_sentence(err) and "secret" not in err


@pytest.mark.parametrize(
    "url, message",
    [
        ("ftp://user:se/cret@127.0.0.1/MD", "the controller URL has an '@' after its host"),
        ("ftp://user:se?cret@127.0.0.1/MD", "the controller URL has an '@' after its host"),
        ("ftp://user:secret9/@127.0.0.1/MD", "the controller URL has an '@' after its host"),
        ("ftp://robot@127.0.0.1:x/MD", "the port in the controller URL is not a number from 1 to 65535."),
        ("ftp://user:se#cret@127.0.0.1/MD", "has a '#' part"),
        ("ftp:/user:secret@127.0.0.1/MD", "the controller URL is not a URL"),
        ("ftp://user@[::1/", "the controller URL has an IPv6 host without its closing ']'"),
        ("ftp://user@[::1/MD?mode=active", "the controller URL has an IPv6 host without its closing ']'"),
        ("ftp://us%0D%0ADELE%20x@127.0.0.1/MD", "the user name in the controller URL is empty or holds a control or"),
        ("ftp://robot@127.0.0.1/MD%0D%0ADELE%20x", "holds a control or unprintable character"),
        ("ftp://robot%E2%80%AE@127.0.0.1/MD", "holds a control or unprintable character"),
        ("ftp://robot@exa mple/MD", "is neither an IP address nor a host name"),
        ("ftp://robot@a..b/MD", "is neither an IP address nor a host name"),
        ("ftp://robot@127.0.0.1/MD#secret", "has a '#' part"),
        ("rws://u@127.0.0.1?task=../x", "is not a RAPID task name"),
        ("ur://127.0.0.1?dashboard=²", "is not a port number"),
    ],
)
def test_malformed_urls_are_one_sentence(program: Path, capsys, url: str, message: str) -> None:
    rc, out, err, _ = _upload(capsys, [program], url, 3)
    assert rc == 2 and message in _one_sentence(err)
    assert "secret" not in err and "cret" not in err


def test_a_server_that_echoes_the_password_is_masked(ftp: FtpServer, program: Path, monkeypatch, capsys) -> None:
    ftp.state.echo_password = True
    monkeypatch.setenv("ROBSIM_PASSWORD", SECRET)
    rc, out, err, _ = _upload(capsys, [program], ftp.url(path="MD"), 3)
    assert rc == 4
    assert _one_sentence(err).startswith("error: FTP login as 'robot' at 127.0.0.1:") and "password *** is wrong" in err
    assert SECRET not in out + err and not any(SECRET in line for line in ftp.state.log)


def test_a_password_with_a_line_break_is_refused(ftp: FtpServer, program: Path, monkeypatch, capsys) -> None:
    monkeypatch.setenv("ROBSIM_PASSWORD", SECRET + "\r\nDELE WELD1.LS")
    rc, out, err, _ = _upload(capsys, [program], ftp.url(path="MD"), 3)
    assert rc == 2 and "ROBSIM_PASSWORD holds a line break" in _one_sentence(err)
    assert SECRET not in out + err and ftp.state.connections == 0


# -- FTP: drip, endless replies, bad replies --------------------------------------------------------


@pytest.mark.parametrize(
    "hostile, timeout, rc, message",
    [
        ("drip", 3, 4, "failed: timed out; the 3 s timeout of the whole operation ran out (1 attempt)."),
        ("slow_endless", 3, 4, "failed: timed out; the 3 s timeout of the whole operation ran out (1 attempt)."),
        ("endless", 3, 2, "sent more than 500 lines in one 220 reply without ending it."),
        ("long_line", 3, 2, "sent a reply line longer than 8192 bytes."),
        ("garbage", 3, 2, "sent 'SSH-2.0-OpenSSH_9.2p1 Debian-2', which is not an FTP reply"),
        ("bad_pasv", 3, 2, "offered data port 256743, which does not exist."),
        ("bad_size", 3, 2, "answered SIZE with '213 lots', not '213 <bytes>'."),
    ],
)
def test_hostile_ftp_server(ftp: FtpServer, program: Path, monkeypatch, capsys, hostile, timeout, rc, message) -> None:
    ftp.state.hostile = hostile
    ftp.state.drip_interval = 0.5
    monkeypatch.setenv("ROBSIM_PASSWORD", SECRET)
    code, out, err, elapsed = _upload(capsys, [program], ftp.url(path="MD"), timeout)
    assert code == rc and message in _one_sentence(err)
    assert elapsed < timeout + 2.0
    assert SECRET not in out + err
    # nothing half-written is left: no temporary file, and the program only where it arrived whole
    assert sorted(p.name for p in (ftp.root / "MD").iterdir()) == (["WELD1.LS"] if hostile == "bad_size" else [])
    if hostile == "bad_size":
        assert (ftp.root / "MD" / "WELD1.LS").read_bytes() == program.read_bytes()


# -- RWS: drip, header flood, oversized answers ----------------------------------------------------


@pytest.fixture(scope="module")
def cert(tmp_path_factory) -> tuple[Path, Path]:
    made = self_signed(tmp_path_factory.mktemp("tls"))
    if made is None:
        pytest.skip("neither the cryptography package nor the openssl CLI is available to make a test certificate")
    return made


def _rws(version: int, cert) -> RwsServer:  # noqa: ANN001
    return RwsServer(2, certfile=str(cert[0]), keyfile=str(cert[1])) if version == 2 else RwsServer(1)


@pytest.mark.parametrize(
    "version, hostile, timeout, rc, message",
    [
        (1, "drip", 3, 4, "failed: timed out; the 3 s timeout of the whole operation ran out (1 attempt)."),
        (2, "drip", 3, 4, "failed: timed out; the 3 s timeout of the whole operation ran out (1 attempt)."),
        (1, "header_flood", 3, 2, "sent more than 100 HTTP headers in one answer"),
        (2, "header_flood", 3, 2, "sent more than 100 HTTP headers in one answer"),
        (1, "huge_length", 3, 2, "announced an answer of 1000000000000 bytes; RobSim reads at most 16777216."),
        (1, "oversized_body", 3, 2, "sent an answer larger than 16777216 bytes; RobSim reads no more."),
        # http.client parses each "100 Continue" in Python: the deadline ends it before the byte bound
        (1, "endless_continue", 1.5, 4, "failed: timed out; the 1.5 s timeout of the whole operation ran out (1 attempt)."),
        (1, "garbage", 3, 2, "answered with 'SSH-2.0-OpenSSH_9.2p1 Debian-2', which is not an HTTP status line."),
        (1, "deep_json", 3, 2, "reading the operating mode: the answer of 127.0.0.1:"),
    ],
)
def test_hostile_rws_server(module: Path, cert, monkeypatch, capsys, version, hostile, timeout, rc, message) -> None:
    monkeypatch.setenv("ROBSIM_PASSWORD", SECRET)
    with _rws(version, cert) as srv:
        srv.state.hostile = hostile
        srv.state.drip_interval = 0.5
        code, out, err, elapsed = _upload(capsys, [module], srv.url(), timeout)
    assert code == rc and message in _one_sentence(err)
    assert elapsed < timeout + 2.0
    assert SECRET not in out + err


# -- UR: drip and floods on the dashboard and the primary interface ----------------------------------


@pytest.mark.parametrize(
    "hostile, timeout, rc, message",
    [
        ("drip_banner", 1.5, 4, "failed: timed out; the 1.5 s timeout of the whole operation ran out (1 attempt)."),
        ("endless_line", 1.5, 2, "is not a UR dashboard server (it said '<binary data>')."),
        ("drip_primary", 1.5, 4, "before the 1.5 s timeout ran out."),
        ("huge_message", 1.5, 2, "sent a primary interface message of size 1073741824, outside 5..1048576 bytes."),
        ("exception_flood", 1.5, 4, "before the 1.5 s timeout ran out."),
    ],
)
def test_hostile_ur_controller(script: Path, capsys, hostile, timeout, rc, message) -> None:
    with URSimulator() as sim:
        sim.state.hostile = hostile
        sim.state.drip_interval = 0.5
        code, out, err, elapsed = _upload(capsys, [script], sim.url, timeout, "--start", "--yes")
        assert sim.state.scripts == []  # nothing was sent to run
    assert code == rc and message in _one_sentence(err)
    assert elapsed < timeout + 2.0
