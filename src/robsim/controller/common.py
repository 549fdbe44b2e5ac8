"""Plumbing shared by every controller transport.

URLs, passwords, retries, timeouts, dry-run output, the confirmation before motion and the result
type live here so that each transport (``ftp``, ``ur``, ``rws``) only speaks its own protocol and
declares its URL rules (:class:`Transport`).

Rules every transport follows:

- A password comes from the caller, ``ROBSIM_PASSWORD`` or a getpass prompt, never from the URL,
  and never reaches a log line or an error message (``SafeLog`` and ``redact`` mask it).
- Connection errors (refused, reset, dropped, timed out) are retried with exponential backoff;
  an answer from the controller that rejects a command is never retried.
- One ``Deadline`` (``timeout``) bounds the whole operation: every connect, read and write gets
  only the time that is left, so a server that drips one byte a second cannot stretch it.
- What a controller sends is bounded in size (line length, lines per reply, bytes per answer); an
  answer that breaks its protocol or a bound is a ``ProtocolError`` (exit 2) and is not retried.
- Anything that starts motion is confirmed first (``confirm_motion``).
"""

from __future__ import annotations

import errno
import hashlib
import http.client
import ipaddress
import math
import os
import re
import socket
import ssl
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar
from urllib.parse import parse_qsl, quote, unquote, urlsplit

from robsim.errors import ControllerError, InputError

T = TypeVar("T")

PASSWORD_ENV = "ROBSIM_PASSWORD"
DEFAULT_TIMEOUT = 30.0
DEFAULT_RETRIES = 3
DEFAULT_BACKOFF = 0.5
MAX_SECONDS = 86400.0
"""Largest ``timeout`` and ``wait`` (s); socket timeouts must fit a C timeval."""
CLEANUP_GRACE = 1.0
"""Seconds past the deadline that closing steps (release mastership, log out, QUIT) may take."""
MAX_URL = 2048
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f]")
_LABEL = r"[A-Za-z0-9_](?:[A-Za-z0-9_-]{0,61}[A-Za-z0-9_])?"
_HOSTNAME = re.compile(rf"(?=.{{1,253}}$){_LABEL}(?:\.{_LABEL})*\.?")
_RAPID_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,31}")


class ProtocolError(ControllerError, InputError):
    """What a controller sent is not its protocol, or exceeds a size bound (never retried; exit 2).

    The message names the server and the rule that was broken, never the raw bytes unfiltered.
    """

_PORT_OPTIONS = {"dashboard", "primary", "secondary"}


@dataclass(frozen=True)
class Transport:
    """What a transport module declares about itself (``TRANSPORT``): its URL schemes and their rules.

    Attributes
    ----------
    module : str
        The transport module (``__name__``): its ``upload`` sends the files, and its own name is
        its URL scheme.
    extra_schemes : dict
        Further schemes the module serves (e.g. a second protocol version) -> their options.
    serves : str
        Which controllers and program files it is for (a sentence, for messages and help).
    options : dict
        Query options the URL of the module's own scheme may carry -> the values allowed (None:
        any value the option takes).
    user : str
        "optional", "required" or "forbidden" (the user name before ``@``).
    user_example : str
        A user name shown in the message when a required one is missing.
    no_user : str
        Why a user name is refused (when ``user`` is "forbidden").
    folders : bool
        The URL may name folders (a path).
    password : bool
        A password is needed (asked before connecting). A transport without one confirms a start
        itself, after its own checks.
    anonymous : str or None
        The password of the anonymous user, when the protocol has one.
    cannot_start : str
        Why it cannot start a program (empty when it can).
    """

    module: str
    serves: str
    options: dict[str, tuple[str, ...] | None]
    extra_schemes: dict[str, dict[str, tuple[str, ...] | None]] = field(default_factory=dict)
    user: str = "optional"
    user_example: str = ""
    no_user: str = ""
    folders: bool = False
    password: bool = True
    anonymous: str | None = None
    cannot_start: str = ""

    @property
    def schemes(self) -> tuple[str, ...]:
        """The URL schemes it serves: its module's name first."""
        return (self.module.rpartition(".")[2], *self.extra_schemes)

    def options_of(self, scheme: str) -> dict[str, tuple[str, ...] | None]:
        """The query options of one of its schemes."""
        return self.extra_schemes.get(scheme, self.options)


@dataclass(frozen=True)
class Target:
    """A parsed controller URL (never holds a password).

    Attributes
    ----------
    scheme : str
        The URL scheme, one of a transport's ``schemes`` (e.g. ``rws2`` for ABB RWS 2.0).
    host : str
        Host name or IP address.
    port : int or None
        Port from the URL, ``None`` for the protocol's default.
    user : str or None
        User name from the URL (percent-decoded).
    segments : tuple of str
        Decoded path segments (FTP directories, RFC 1738 style: relative to the login directory;
        ``%2F`` makes a segment absolute).
    options : dict
        Query options, validated per scheme.
    transport : Transport or None
        The transport that serves the scheme.
    """

    scheme: str
    host: str
    port: int | None
    user: str | None
    segments: tuple[str, ...] = ()
    options: dict[str, str] = field(default_factory=dict)
    transport: Transport | None = field(default=None, compare=False, repr=False)

    def display(self) -> str:
        """The URL as it may appear in logs: no password, options left out."""
        user = f"{quote(self.user)}@" if self.user else ""
        host = f"[{self.host}]" if ":" in self.host else self.host
        port = f":{self.port}" if self.port else ""
        path = "".join("/" + s for s in self.segments)
        return f"{self.scheme}://{user}{host}{port}{path}"


def parse_url(url: str, transports: Sequence[Transport]) -> Target:
    """Parse and check a controller URL against the ``transports`` (``robsim.controller.parse_url``
    passes every transport of the package).

    Accepted forms: ``ftp://user@host[:port]/dir``, ``ur://host``, ``rws://user@host[:port]``,
    ``rws2://user@host[:port]``, each with optional ``?key=value`` options (see the transports).
    The user name is percent-decoded before it is checked, so ``user%3Asecret@host`` is a password
    in the URL too. No message repeats what stands before the ``@``.

    Raises
    ------
    InputError
        Unknown scheme, a bad host, missing user, a password in the URL, a bad port or option.
    """
    if not isinstance(url, str) or "://" not in url:
        raise InputError("the controller URL is not a URL; use e.g. ftp://user@host/dir or ur://host.")
    if len(url) > MAX_URL:
        raise InputError(f"the controller URL is {len(url)} characters long; at most {MAX_URL} are accepted.")
    try:
        parts = urlsplit(url)
    except ValueError:
        # Python's own message may quote the netloc, and with it a password: say it in our words.
        if "[" in url.split("://", 1)[1].split("/", 1)[0]:
            raise InputError("the controller URL has an IPv6 host without its closing ']' (write it as [::1]).") from None
        raise InputError("the controller URL cannot be parsed (its host part holds characters a URL does not allow).") from None
    scheme = parts.scheme.lower()
    by_scheme = {sch: t for t in transports for sch in t.schemes}
    if scheme not in by_scheme:
        raise InputError(f"controller URL scheme {shown(parts.scheme, 20)!r} is not supported; use one of "
                         f"{', '.join(by_scheme)}.")
    transport = by_scheme[scheme]
    userinfo, at, _hostport = parts.netloc.rpartition("@")
    user = unquote(userinfo) if at else None
    if ":" in userinfo or (user is not None and ":" in user):
        raise InputError(
            "the controller URL contains a password (a ':' in the user name, also when written %3A); remove it and set "
            f"{PASSWORD_ENV} or enter it at the prompt."
        )
    if "#" in url:
        raise InputError("the controller URL has a '#' part, which no transport uses; remove it.")
    if "@" in parts.path or "@" in parts.query:
        # A '/' or '?' in a password moves it out of the netloc; then nothing after the host is repeated either.
        raise InputError("the controller URL has an '@' after its host (write a folder with '@' as %40); the user name goes "
                         "before the host and a password never goes into the URL.")
    try:
        host = parts.hostname
        port = parts.port
    except ValueError:
        raise InputError("the port in the controller URL is not a number from 1 to 65535.") from None
    if port == 0:
        raise InputError("the port in the controller URL is not a number from 1 to 65535.")
    if not host:
        raise InputError(f"controller URL {scheme}://... has no host.")
    _check_host(host)
    if user is not None and (not user or not user.isprintable()):
        raise InputError("the user name in the controller URL is empty or holds a control or unprintable character.")
    if transport.user == "required" and not user:
        raise InputError(f"{scheme}:// URLs need a user name, e.g. {scheme}://{transport.user_example}@{host}.")
    if transport.user == "forbidden" and user:
        raise InputError(f"{scheme}:// URLs take no user name; {transport.no_user}")
    segments = tuple(unquote(s) for s in parts.path.split("/") if s)
    if not transport.folders and segments:
        raise InputError(f"{scheme}:// URLs take no path; got {shown(parts.path, 60)!r}.")
    for seg in segments:
        if not seg.isprintable():
            raise InputError(f"the folder {shown(seg, 60)!r} in the controller URL holds a control or unprintable character.")
    options: dict[str, str] = {}
    allowed = transport.options_of(scheme)
    for key, value in parse_qsl(parts.query, keep_blank_values=True):
        if key not in allowed:
            names = ", ".join(sorted(allowed)) or "none"
            raise InputError(f"controller URL option {shown(key, 40)!r} is not known for {scheme}://; known: {names}.")
        if key in options:
            raise InputError(f"controller URL option {key} is given twice.")
        choices = allowed[key]
        if choices is not None and value not in choices:
            raise InputError(f"controller URL option {key}={shown(value, 40)!r} must be one of {', '.join(choices)}.")
        if key in _PORT_OPTIONS and not (re.fullmatch(r"[0-9]{1,5}", value) and 0 < int(value) < 65536):
            raise InputError(f"controller URL option {key}={shown(value, 40)!r} is not a port number.")
        if key == "task" and not _RAPID_NAME.fullmatch(value):
            raise InputError(f"controller URL option task={shown(value, 40)!r} is not a RAPID task name (a letter, then up "
                             "to 31 letters, digits or '_').")
        if key == "cafile" and (not value or _CONTROL.search(value)):
            raise InputError("cafile in the controller URL is empty or holds a control character.")
        options[key] = value
    return Target(scheme=scheme, host=host, port=port, user=user, segments=segments, options=options,
                  transport=transport)


def _check_host(host: str) -> None:
    """InputError unless ``host`` is an IP address or an ASCII host name (RFC 1123 labels)."""
    try:
        ipaddress.ip_address(host)
        return
    except ValueError:
        pass
    if not _HOSTNAME.fullmatch(host):
        raise InputError(f"the controller host {shown(host, 80)!r} is neither an IP address nor a host name "
                         "(letters, digits, '-' and '.').")


def shown(text: str, limit: int = 200) -> str:
    """``text`` safe to print: control and other non-printable characters as '?', at most ``limit`` characters.

    For what a controller or a URL says, which may carry terminal escape sequences.
    """
    text = "".join(c if c.isprintable() else "?" for c in text[: limit + 1])
    return text if len(text) <= limit else text[: limit - 3] + "..."


def get_password(target: Target, password: str | None = None, *, prompt: Callable[[str], str] | None = None) -> str:
    """The password for ``target.user``: the argument, ``ROBSIM_PASSWORD``, or a prompt.

    Raises
    ------
    InputError
        No password given, none in the environment and no terminal to ask on.
    """
    if password is not None:
        return _checked_password(password, "the password")
    env = os.environ.get(PASSWORD_ENV)
    if env is not None:
        return _checked_password(env, PASSWORD_ENV)
    anonymous = target.transport.anonymous if target.transport is not None else None
    if anonymous is not None and (target.user or "anonymous") == "anonymous":
        return anonymous
    question = f"Password for {target.user}@{target.host}: "
    if prompt is not None:
        return _checked_password(prompt(question), "the password typed")
    if sys.stdin is not None and sys.stdin.isatty():
        import getpass

        return _checked_password(getpass.getpass(question), "the password typed")
    raise InputError(f"no password for {target.user}@{target.host}: set {PASSWORD_ENV} (there is no terminal to ask on).")


def _checked_password(password: str, where: str) -> str:
    # A line break would end the FTP PASS command early and start another one.
    if _CONTROL.search(password):
        raise InputError(f"{where} holds a line break or another control character, which no controller login accepts.")
    return password


def redact(text: str, secrets: Sequence[str]) -> str:
    """``text`` with every non-trivial secret replaced by ``***``."""
    for s in secrets:
        if s and len(s) >= 3:
            text = text.replace(s, "***")
    return text


class SafeLog:
    """A log callable that masks secrets before passing a line on."""

    def __init__(self, log: Callable[[str], object], secrets: Sequence[str] = ()) -> None:
        self._log = log
        self.secrets: list[str] = [s for s in secrets if s]

    def __call__(self, line: str) -> None:
        self._log(redact(line, self.secrets))


@dataclass
class RemoteFile:
    """One file as it arrived on the controller.

    Attributes
    ----------
    local : Path
        The file that was sent.
    remote : str
        Where it is on the controller (its own path syntax).
    size : int
        Bytes sent.
    verified : bool
        True when the controller reported the same size back (listing or SIZE).
    """

    local: Path
    remote: str
    size: int
    verified: bool = False


@dataclass
class UploadResult:
    """What an upload did.

    Attributes
    ----------
    url : str
        The target without secrets.
    files : list of RemoteFile
        Files sent (planned files in a dry run, with ``verified`` False).
    dry_run : bool
        Nothing was sent.
    started : bool
        The controller confirmed that the program runs (or ran).
    state : str or None
        Last program state seen: ``"running"``, ``"finished"``, ``"stopped"`` or None.
    log : list of str
        The lines logged during the upload (secrets masked).
    """

    url: str
    files: list[RemoteFile] = field(default_factory=list)
    dry_run: bool = False
    started: bool = False
    state: str | None = None
    log: list[str] = field(default_factory=list)


class Deadline:
    """The time left for a whole operation: ``seconds`` from now, shared by every step.

    Each blocking call takes the time left as its socket timeout (``timeout()``), so the sum of all
    waits stays within the deadline however a controller paces its bytes.

    Parameters
    ----------
    seconds : float
        Seconds from now (finite, positive).
    """

    def __init__(self, seconds: float) -> None:
        self.seconds = float(seconds)
        self._end = time.monotonic() + self.seconds
        self._grace = 0.0

    def left(self) -> float:
        """Seconds left (zero or negative once passed)."""
        return self._end + self._grace - time.monotonic()

    @property
    def expired(self) -> bool:
        return self.left() <= 0.0

    def timeout(self) -> float:
        """The socket timeout for the next blocking call: the time left.

        Raises
        ------
        TimeoutError
            Nothing is left (a connection error: the retry loop then reports the deadline).
        """
        left = self.left()
        if left <= 0.0:
            raise TimeoutError("the deadline has passed")
        return left

    def restart(self, seconds: float) -> None:
        """A new window of ``seconds`` from now (the ``wait`` for a started program to end)."""
        self.seconds = float(seconds)
        self._end = time.monotonic() + self.seconds

    @contextmanager
    def paused(self) -> Iterator[None]:
        """The time spent inside (a person answering a question) does not count."""
        t0 = time.monotonic()
        try:
            yield
        finally:
            self._end += time.monotonic() - t0

    @contextmanager
    def cleanup(self) -> Iterator[None]:
        """Closing steps inside may run ``CLEANUP_GRACE`` seconds past the deadline."""
        self._grace = CLEANUP_GRACE
        try:
            yield
        finally:
            self._grace = 0.0


def check_seconds(name: str, value: float, *, zero: bool = False) -> float:
    """``value`` as a float when it is finite and in (0, MAX_SECONDS] ([0, ...] with ``zero``); else InputError."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number of seconds; got {value!r}.") from None
    if not math.isfinite(v) or v < 0 or (v == 0 and not zero) or v > MAX_SECONDS:
        low = "zero or more" if zero else "more than 0"
        raise InputError(f"{name} must be {low} and at most {MAX_SECONDS:g} seconds; got {value!r}.")
    return v


@dataclass
class Options:
    """Settings shared by all transports (built by ``robsim.controller.upload``).

    ``deadline`` bounds the whole operation; unless given it starts when the Options are made,
    ``timeout`` seconds long.
    """

    dry_run: bool = False
    start: bool = False
    yes: bool = False
    timeout: float = DEFAULT_TIMEOUT
    retries: int = DEFAULT_RETRIES
    backoff: float = DEFAULT_BACKOFF
    wait: float | None = None
    log: Callable[[str], None] = print
    confirm: Callable[[str], bool] | None = None
    sleep: Callable[[float], None] = time.sleep
    deadline: Deadline = None  # type: ignore[assignment]  # made in __post_init__

    def __post_init__(self) -> None:
        if self.deadline is None:
            self.deadline = Deadline(self.timeout)


@dataclass(frozen=True)
class Payload:
    """A file to send, read once."""

    path: Path
    data: bytes

    @property
    def name(self) -> str:
        return self.path.name

    def describe(self) -> str:
        digest = hashlib.sha256(self.data).hexdigest()[:16]
        return f"{self.name} ({len(self.data)} bytes, sha256 {digest})"


def read_payloads(files: Sequence[str | os.PathLike[str]] | str | os.PathLike[str]) -> list[Payload]:
    """Read the files to send; InputError names the first one that cannot be read."""
    if isinstance(files, (str, os.PathLike)):
        files = [files]
    if not files:
        raise InputError("no files to upload.")
    out: list[Payload] = []
    seen: set[str] = set()
    for f in files:
        p = Path(f)
        if not p.is_file():
            raise InputError(f"file to upload {shown(str(p))!r} does not exist or is not a file.")
        if not p.name.isprintable():
            # The name goes into FTP and HTTP commands as it is; a line break there starts another command.
            raise InputError(f"file to upload {shown(str(p))!r} has a control character or undecodable bytes in its name.")
        if p.name in seen:
            raise InputError(f"two files to upload have the same name {shown(p.name)!r}.")
        seen.add(p.name)
        try:
            out.append(Payload(p, p.read_bytes()))
        except OSError as exc:
            raise InputError(f"file to upload {shown(str(p))!r} cannot be read: {exc.strerror}.") from None
    return out


_CONN_ERRNOS = {
    errno.ECONNREFUSED,
    errno.ECONNRESET,
    errno.ECONNABORTED,
    errno.EPIPE,
    errno.ETIMEDOUT,
    errno.EHOSTUNREACH,
    errno.ENETUNREACH,
    errno.ENETDOWN,
    errno.EHOSTDOWN,
}


def is_connection_error(exc: BaseException) -> bool:
    """True for a failure of the connection itself (worth a retry), not for a rejected command."""
    if isinstance(exc, (ssl.SSLEOFError, ssl.SSLZeroReturnError)):
        return True
    if isinstance(exc, ssl.SSLError):  # certificate or TLS protocol problems do not heal by retrying
        return False
    if isinstance(exc, (ConnectionError, TimeoutError, EOFError, http.client.IncompleteRead)):
        return True
    if isinstance(exc, socket.gaierror):
        return False
    return isinstance(exc, OSError) and exc.errno in _CONN_ERRNOS


def describe_error(exc: BaseException) -> str:
    """A short human description of a low-level exception."""
    if isinstance(exc, TimeoutError):
        return "timed out"
    if isinstance(exc, ConnectionRefusedError):
        return "connection refused"
    if isinstance(exc, http.client.RemoteDisconnected):
        return "connection closed by the controller without an answer"
    if isinstance(exc, ConnectionResetError):
        return "connection reset by the controller"
    if isinstance(exc, BrokenPipeError):
        return "connection dropped by the controller"
    if isinstance(exc, EOFError):
        return "connection closed by the controller"
    if isinstance(exc, OSError) and exc.strerror:
        return exc.strerror
    return str(exc) or type(exc).__name__


def with_retries(what: str, fn: Callable[[], T], opts: Options) -> T:
    """Run ``fn``; on a connection error retry it with exponential backoff while the deadline allows.

    ``ControllerError`` (a rejected command, a ``ProtocolError``) and any other exception pass
    through at once. After ``opts.retries`` retries, or when the deadline leaves no time for the
    next one, a ``ControllerError`` says what failed and why.
    """
    attempt = 0
    while True:
        try:
            return fn()
        except ControllerError:
            raise
        except Exception as exc:
            if not is_connection_error(exc):
                raise
            tries = attempt + 1
            counted = f"{tries} attempt{'s' if tries > 1 else ''}"
            delay = opts.backoff * (2**attempt)
            if opts.deadline.expired or (attempt < opts.retries and opts.deadline.left() <= delay):
                raise ControllerError(
                    f"{what} failed: {describe_error(exc)}; the {opts.deadline.seconds:g} s timeout of the whole operation "
                    f"ran out ({counted})."
                ) from exc
            if attempt >= opts.retries:
                raise ControllerError(f"{what} failed: {describe_error(exc)} ({counted}).") from exc
            opts.log(f"{what}: {describe_error(exc)}; retrying in {delay:.2f} s ({attempt + 1}/{opts.retries})")
            opts.sleep(delay)
            attempt += 1


def connect_tcp(host: str, port: int, deadline: Deadline) -> socket.socket:
    """A TCP connection made within the time ``deadline`` leaves (later calls set their own timeouts)."""
    try:
        return socket.create_connection((host, port), timeout=deadline.timeout())
    except socket.gaierror as exc:
        raise ControllerError(f"cannot resolve controller host {host!r}: {exc.strerror}.") from None


def recv_some(sock: socket.socket, n: int, deadline: Deadline) -> bytes:
    """Up to ``n`` bytes from ``sock`` within the time left (b"" at the end of the stream)."""
    sock.settimeout(deadline.timeout())
    return sock.recv(n)


def send_all(sock: socket.socket, data: bytes, deadline: Deadline) -> None:
    """All of ``data`` within the time left (``sendall``'s timeout covers the whole call)."""
    sock.settimeout(deadline.timeout())
    sock.sendall(data)


def confirm_motion(what: str, opts: Options) -> None:
    """Ask before starting motion.

    ``opts.yes`` skips the question; ``opts.confirm`` answers it (tests, GUIs); otherwise the user is
    asked on the terminal.

    Raises
    ------
    InputError
        No ``yes``, no ``confirm`` callback and no terminal: nothing can confirm.
    ControllerError
        The user said no.
    """
    if opts.yes:
        return
    question = f"{what} The robot may move. Continue?"
    if opts.confirm is not None:
        with opts.deadline.paused():
            ok = bool(opts.confirm(question))
    elif sys.stdin is not None and sys.stdin.isatty():
        with opts.deadline.paused():
            ok = input(question + " [y/N] ").strip().lower() in ("y", "yes")
    else:
        raise InputError(
            f"refusing to start motion without confirmation ({what.rstrip('.')}); there is no terminal to ask on, "
            "so pass --yes (yes=True) to confirm."
        )
    if not ok:
        raise ControllerError("start not confirmed; nothing was sent or started.")
