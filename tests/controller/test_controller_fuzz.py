"""Fuzzing the controller URL parser and the transports' readers (hypothesis).

Properties, for every generated case:

- ``parse_url`` returns a Target or raises ``InputError`` with one line, and no message repeats a
  password that the URL carried (written plainly or percent-encoded).
- ``rws.parse_response`` returns a Response or raises ``ProtocolError``.
- Through a real socket on 127.0.0.1 (a server that sends the case's bytes on every connection),
  the FTP reply reader, the UR dashboard and primary readers and the whole ``upload`` end in a
  result or a ``RobSimError`` (never another exception), within the deadline plus 1.5 s.

``OUTCOMES`` counts how the cases ended (the report quotes it); ``test_outcome_classes_were_met``
checks that the generators reach more than one class, so that the fuzzing is not vacuous.
"""

from __future__ import annotations

import collections
import ftplib
import socket
import struct
import threading
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from _paths import ARTIFACTS
from robsim.controller import parse_url, upload
from robsim.controller.common import Deadline, ProtocolError
from robsim.controller.ftp import _FTP
from robsim.controller.rws import parse_response
from robsim.controller.ur import DashboardClient, PrimaryMonitor, parse_robot_message, parse_robot_mode_data, parse_robot_state
from robsim.errors import ControllerError, InputError, RobSimError

pytestmark = pytest.mark.xdist_group("controller_fuzz")  # one worker counts every outcome (--dist loadgroup)

OUTCOMES: collections.Counter[str] = collections.Counter()
EXAMPLES: dict[str, str] = {}
FAST = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
NET = settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


def _one_line(exc: BaseException, outcome: str = "") -> None:
    assert "\n" not in str(exc) and str(exc).strip(), repr(exc)
    EXAMPLES.setdefault(outcome, str(exc))


# -- URLs ------------------------------------------------------------------------------------------

_pieces = st.sampled_from(["%3A", "%3a", ":", "@", "[", "]", "/", "?", "#", "%", "%0D%0A", "%2F", "::1", "..", " ", "\t", "²",
                           "é", "\x00", "\x1b[31m", "=", "&", "0x15", "99999", "-1", "65535", ""])
_text = st.lists(st.one_of(_pieces, st.text(max_size=6)), max_size=6).map("".join)


@st.composite
def urls(draw) -> tuple[str, str]:
    """(url, secret): a URL built from grammar pieces, and the password it carries ('' for none)."""
    scheme = draw(st.sampled_from(["ftp", "ur", "rws", "rws2", "FTP", "http", "", "ftp:"]))
    user = draw(st.one_of(st.sampled_from(["robot", "Default%20User", "", "anonymous"]), _text))
    secret = draw(st.sampled_from(["", "", "", "hunter2xyz", "pa%40ss99", "se/cret9", "s#cret99"]))
    sep = draw(st.sampled_from([":", "%3A", "%3a"]))
    host = draw(st.one_of(st.sampled_from(["127.0.0.1", "[::1]", "[::1", "robot.local", "a..b", "", "h_st", "[fe80::1%eth0]"]),
                          _text))
    port = draw(st.sampled_from(["", "", ":21", ":0", ":99999", ":x", ":"]))
    path = draw(st.one_of(st.sampled_from(["", "MD", "%2Fusr/usrapp", "MD:/sub"]), _text))
    query = draw(st.sampled_from(["", "?mode=active", "?task=T_ROB1", "?task=a/b", "?dashboard=1", "?cafile=%00", "?x=1"]))
    userinfo = f"{user}{sep}{secret}@" if secret else (f"{user}@" if user else "")
    return f"{scheme}://{userinfo}{host}{port}/{path}{query}", secret


@FAST
@given(urls())
def test_url_parser(case: tuple[str, str]) -> None:
    url, secret = case
    try:
        t = parse_url(url)
    except InputError as exc:
        OUTCOMES["url: InputError (exit 2)"] += 1
        _one_line(exc, "url: InputError (exit 2)")
        for s in {secret, secret.replace("%40", "@")} - {""}:
            assert s not in str(exc), (url, str(exc))
        return
    OUTCOMES["url: parsed (exit 0)"] += 1
    assert not secret, f"{url!r} carries a password but was accepted as {t}"
    assert t.user is None or (":" not in t.user and t.user.isprintable())
    assert all(seg.isprintable() for seg in t.segments)


@FAST
@given(st.text(max_size=80))
def test_url_parser_on_any_text(url: str) -> None:
    try:
        parse_url(url)
        OUTCOMES["url: parsed (exit 0)"] += 1
    except InputError as exc:
        OUTCOMES["url: InputError (exit 2)"] += 1
        _one_line(exc, "url: InputError (exit 2)")


# -- HTTP answers in memory -------------------------------------------------------------------------

_status = st.one_of(st.sampled_from([b"HTTP/1.1 200 OK", b"HTTP/1.0 401 Unauthorized", b"HTTP/1.1 100 Continue", b"HTTP/2 200",
                                     b"HTTP/1.1 999 x", b"HTTP/1.1 20 short", b"SSH-2.0-x", b""]), st.binary(max_size=40))
_header = st.tuples(
    st.one_of(st.sampled_from([b"Content-Length", b"Transfer-Encoding", b"Content-Type", b"Set-Cookie", b"WWW-Authenticate",
                               b"Connection"]), st.binary(max_size=20)),
    st.one_of(st.sampled_from([b"chunked", b"-1", b"99999999999999999999", b"application/json", b"3", b"close",
                               b'Digest realm="x", nonce="y", algorithm=MD5-SESS, qop="auth"', b"a=b; path=/"]),
              st.binary(max_size=40)),
)
_body = st.one_of(st.binary(max_size=300), st.sampled_from([b"[" * 5000, b'{"_embedded": {"_state": [{"opmode": "AUTO"}]}}',
                                                            b"0\r\n\r\n", b"zz\r\n", b"5\r\nab"]))


@st.composite
def http_answers(draw) -> bytes:
    if draw(st.booleans()):
        return draw(st.binary(max_size=400))
    heads = draw(st.lists(_header, max_size=6))
    if draw(st.integers(0, 9)) == 0:
        heads = heads + [(b"X-Flood", b"1")] * 101
    head = b"".join(k + b": " + v + b"\r\n" for k, v in heads)
    return draw(_status) + b"\r\n" + head + b"\r\n" + draw(_body)


@FAST
@given(http_answers())
def test_http_answer_parser(data: bytes) -> None:
    try:
        r = parse_response(data, where="fuzz")
    except ProtocolError as exc:
        OUTCOMES["http: ProtocolError (exit 2)"] += 1
        _one_line(exc, "http: ProtocolError (exit 2)")
        return
    OUTCOMES["http: parsed (exit 0)"] += 1
    assert 100 <= r.status <= 999
    r.error_text(), r.states()  # noqa: B018 - the accessors a transport calls must not raise either


# -- UR binary messages in memory --------------------------------------------------------------------


@FAST
@given(st.binary(max_size=200))
def test_ur_message_parsers(data: bytes) -> None:
    for fn in (parse_robot_state, parse_robot_mode_data, parse_robot_message):
        try:
            fn(data)
            OUTCOMES["ur parse: parsed (exit 0)"] += 1
        except ProtocolError as exc:
            OUTCOMES["ur parse: ProtocolError (exit 2)"] += 1
            _one_line(exc, "ur parse: ProtocolError (exit 2)")


# -- through sockets ----------------------------------------------------------------------------------


class Replay:
    """A TCP server on 127.0.0.1 that sends ``data`` on every connection, then closes it."""

    def __init__(self) -> None:
        self.data = b""
        self._srv = socket.socket()
        self._srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self._srv.bind(("127.0.0.1", 0))
        self._srv.listen(16)
        self._srv.settimeout(0.05)
        self.port = self._srv.getsockname()[1]
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                conn, _ = self._srv.accept()
            except OSError:
                continue
            threading.Thread(target=self._serve, args=(conn, self.data), daemon=True).start()

    @staticmethod
    def _serve(conn: socket.socket, data: bytes) -> None:
        try:
            conn.settimeout(2)
            conn.sendall(data)
            conn.shutdown(socket.SHUT_WR)
            while conn.recv(65536):  # read what the client sends until it closes
                pass
        except OSError:
            pass
        finally:
            conn.close()

    def close(self) -> None:
        self._stop.set()
        self._thread.join(1)
        self._srv.close()


@pytest.fixture(scope="module")
def replay():
    r = Replay()
    yield r
    r.close()


def _timed(fn, limit: float):  # noqa: ANN001, ANN202
    t0 = time.monotonic()
    try:
        return fn()
    finally:
        assert time.monotonic() - t0 < limit + 1.5


@st.composite
def ftp_streams(draw) -> bytes:
    if draw(st.integers(0, 4)) == 0:
        return draw(st.binary(max_size=300))
    lines = draw(st.lists(st.tuples(
        st.sampled_from(["220", "230", "331", "227", "213", "150", "226", "250", "350", "550", "421", "999", "22", " 220",
                         "2x0"]),
        st.sampled_from([" ", "-", ""]),
        st.one_of(st.text(max_size=30), st.sampled_from(["Entering Passive Mode (127,0,0,1,999,999)", "lots", "(|||99999|)"])),
    ), max_size=8))
    eol = draw(st.sampled_from(["\r\n", "\n", "\r"]))
    return "".join(f"{c}{s}{t}{eol}" for c, s, t in lines).encode("utf-8", "surrogatepass")


@NET
@given(data=ftp_streams())
def test_ftp_reply_reader(replay: Replay, data: bytes) -> None:
    replay.data = data
    ftp = _FTP(Deadline(0.5), "fuzz")
    try:
        _timed(lambda: ftp.connect("127.0.0.1", replay.port), 0.5)
        while True:
            _timed(ftp.getresp, 0.5)
    except ProtocolError as exc:
        OUTCOMES["ftp reader: ProtocolError (exit 2)"] += 1
        _one_line(exc, "ftp reader: ProtocolError (exit 2)")
    except (ftplib.error_temp, ftplib.error_perm):
        OUTCOMES["ftp reader: a 4xx/5xx refusal (exit 4)"] += 1
    except (EOFError, ConnectionError, TimeoutError):
        OUTCOMES["ftp reader: end of stream (exit 4 after the retries)"] += 1
    finally:
        ftp.close()


@st.composite
def ur_streams(draw) -> bytes:
    if draw(st.booleans()):
        return draw(st.binary(max_size=300))
    out = b""
    for _ in range(draw(st.integers(0, 4))):
        size = draw(st.one_of(st.integers(-5, 300), st.sampled_from([1 << 20, (1 << 20) + 1, 1 << 30])))
        out += struct.pack(">iB", size, draw(st.sampled_from([16, 20, 0, 255]))) + draw(st.binary(max_size=120))
    return out


@NET
@given(data=st.one_of(ur_streams(), st.binary(max_size=300)))
def test_ur_primary_reader(replay: Replay, data: bytes) -> None:
    replay.data = data
    try:
        mon = _timed(lambda: PrimaryMonitor("127.0.0.1", replay.port, timeout=0.5), 0.5)
        try:
            for _ in range(5):
                _timed(lambda: mon.poll(Deadline(0.5)), 0.5)
            OUTCOMES["ur primary: messages read (exit 0)"] += 1
        finally:
            mon.close()
    except ProtocolError as exc:
        OUTCOMES["ur primary: ProtocolError (exit 2)"] += 1
        _one_line(exc, "ur primary: ProtocolError (exit 2)")
    except (ConnectionError, TimeoutError):
        OUTCOMES["ur primary: end of stream (exit 4 after the retries)"] += 1


_replies = st.sampled_from([b"Robotmode: RUNNING\n", b"Robotmode: \n", b"robotmode: idle\r\n", b"x" * 70000, b"\xff\xfe\n", b""])


@NET
@given(banner=st.booleans(), data=st.one_of(_replies, st.binary(max_size=300)))
def test_ur_dashboard_reader(replay: Replay, banner: bool, data: bytes) -> None:
    replay.data = (b"Connected: Universal Robots Dashboard Server\n" if banner else b"") + data
    try:
        with _timed(lambda: DashboardClient("127.0.0.1", replay.port, timeout=0.5), 0.5) as dash:
            _timed(dash.robot_mode, 0.5)
        OUTCOMES["ur dashboard: reply read (exit 0)"] += 1
    except ProtocolError as exc:
        OUTCOMES["ur dashboard: ProtocolError (exit 2)"] += 1
        _one_line(exc, "ur dashboard: ProtocolError (exit 2)")
    except ControllerError as exc:
        OUTCOMES["ur dashboard: reply refused (exit 4)"] += 1
        _one_line(exc, "ur dashboard: reply refused (exit 4)")
    except (ConnectionError, TimeoutError):
        OUTCOMES["ur dashboard: end of stream (exit 4 after the retries)"] += 1


@NET
@given(scheme=st.sampled_from(["ftp", "rws", "ur"]), data=st.one_of(http_answers(), ftp_streams(), ur_streams()))
def test_whole_upload_against_replayed_bytes(replay: Replay, tmp_path_factory, scheme: str, data: bytes) -> None:
    """The whole ``upload`` against a server that sends the same bytes on every connection."""
    replay.data = data
    p = tmp_path_factory.getbasetemp() / "fuzz.mod"
    if not p.exists():
        p.write_bytes(b"MODULE Fuzz\nENDMODULE\n")
    port = replay.port
    url = {"ftp": f"ftp://robot@127.0.0.1:{port}/MD", "rws": f"rws://u@127.0.0.1:{port}",
           "ur": f"ur://127.0.0.1?dashboard={port}&primary={port}&secondary={port}"}[scheme]
    try:
        _timed(lambda: upload([p], url, password="fuzz-secret", start=scheme == "ur", yes=True, timeout=0.5, retries=1,
                              backoff=0.01, log=lambda line: None), 0.5)
        OUTCOMES[f"upload {scheme}: done (exit 0)"] += 1
    except InputError as exc:  # ProtocolError included
        OUTCOMES[f"upload {scheme}: InputError/ProtocolError (exit 2)"] += 1
        _one_line(exc, f"upload {scheme}: InputError/ProtocolError (exit 2)")
        assert "fuzz-secret" not in str(exc)
    except RobSimError as exc:
        OUTCOMES[f"upload {scheme}: ControllerError (exit 4)"] += 1
        _one_line(exc, f"upload {scheme}: ControllerError (exit 4)")
        assert "fuzz-secret" not in str(exc)


def test_outcome_classes_were_met(request: pytest.FixtureRequest) -> None:
    """The generators reach more than one outcome per target. The fuzz tests above count them; a
    target whose test has not run in this process (this test alone, another xdist worker) runs here."""
    fuzz = {"url": lambda: (test_url_parser(), test_url_parser_on_any_text()), "http": test_http_answer_parser,
            "ftp reader": lambda: test_ftp_reply_reader(replay=request.getfixturevalue("replay")),
            "ur primary": lambda: test_ur_primary_reader(replay=request.getfixturevalue("replay")),
            "ur dashboard": lambda: test_ur_dashboard_reader(replay=request.getfixturevalue("replay"))}
    for target, run in fuzz.items():
        if not any(k.startswith(target + ":") for k in OUTCOMES):
            run()
    for target in fuzz:
        assert sum(1 for k in OUTCOMES if k.startswith(target + ":")) >= 2, dict(OUTCOMES)
    report = ARTIFACTS / "controller_fuzz_outcomes.txt"
    report.parent.mkdir(exist_ok=True)
    report.write_text("".join(f"{v:6d}  {k}\n        e.g. {EXAMPLES.get(k, '-')}\n" for k, v in sorted(OUTCOMES.items())))
