"""Universal Robots: dashboard server, primary interface state, secondary interface scripts.

- Dashboard server (TCP 29999, CB3/e-Series): one ASCII line per command, one reply line; a
  banner on connect. ``DashboardClient`` sends ``load``, ``play``, ``stop``, ``programState``,
  ``robotmode``, ``running``, ``PolyscopeVersion`` and ``is in remote control`` and checks each
  reply against the pattern UR documents; anything else is a ``ControllerError`` quoting the reply.
- Primary interface (TCP 30001): length-prefixed messages, ``int32 size`` (big-endian, includes
  the 5-byte header) + ``uint8 type``. Type 16 is the robot state, made of sub-packages
  ``int32 size`` + ``uint8 type``; sub-package 0 is the robot mode data with
  ``isProgramRunning``. Type 20 is a robot message (``uint64 timestamp, int8 source,
  uint8 robotMessageType``); robotMessageType 10 is a runtime exception (``int32 line,
  int32 column, text``) and 3 the version message. ``PrimaryMonitor`` reads them.
- Secondary interface (TCP 30002): takes URScript text. A ``def ... end`` program followed by a
  newline replaces whatever runs and starts at once, so sending it *is* starting motion.

URL: ``ur://host`` with options ``dashboard=``, ``primary=``, ``secondary=`` to override the
ports. Source: UR "Client interfaces" manual (primary/secondary message formats), UR dashboard
server documentation and the reply patterns of UR's client library; see shared reference §5.1.

Every read takes only the time the operation's deadline leaves (a server that drips bytes
cannot stretch it); a dashboard line is at most 64 KiB, a primary message at most 1 MiB, and
what breaks the message format is a ``ProtocolError``.

Limits: a program shorter than one state period (100 ms at 10 Hz) can start and end between two
state messages; it is then reported as not started. PolyScope X (no dashboard) is not covered.
"""

from __future__ import annotations

import re
import socket
import struct
from dataclasses import dataclass

from robsim.controller.common import (
    Deadline,
    Options,
    Payload,
    ProtocolError,
    RemoteFile,
    Target,
    Transport,
    UploadResult,
    confirm_motion,
    connect_tcp,
    describe_error,
    is_connection_error,
    recv_some,
    shown,
    with_retries,
)
from robsim.errors import ControllerError, InputError

TRANSPORT = Transport(
    module=__name__, serves="Universal Robots controllers (URScript to the secondary interface)",
    options={"dashboard": None, "primary": None, "secondary": None}, user="forbidden",
    no_user="the UR interfaces have no login.", password=False)

DASHBOARD_PORT = 29999
PRIMARY_PORT = 30001
SECONDARY_PORT = 30002

MESSAGE_TYPE_ROBOT_STATE = 16
MESSAGE_TYPE_ROBOT_MESSAGE = 20
PACKAGE_TYPE_ROBOT_MODE_DATA = 0
ROBOT_MESSAGE_VERSION = 3
ROBOT_MESSAGE_RUNTIME_EXCEPTION = 10

ROBOT_MODES = {
    -1: "NO_CONTROLLER",
    0: "DISCONNECTED",
    1: "CONFIRM_SAFETY",
    2: "BOOTING",
    3: "POWER_OFF",
    4: "POWER_ON",
    5: "IDLE",
    6: "BACKDRIVE",
    7: "RUNNING",
    8: "UPDATING_FIRMWARE",
}

BANNER = "Connected: Universal Robots Dashboard Server"
MAX_DASHBOARD_LINE = 65536
MAX_MESSAGE = 1 << 20
"""Bytes of one primary interface message (a robot state message is about 1.5 KB)."""
MAX_EXCEPTIONS = 8
"""Runtime exception messages kept (the first one stops the wait; the rest only fill memory)."""

# Robot mode data: uint64 timestamp, 7 x bool, uint8 robotMode, uint8 controlMode, 3 x double.
_MODE_DATA = struct.Struct(">Q7?bB3d")


# ---------------------------------------------------------------------------------------------
# Dashboard server
# ---------------------------------------------------------------------------------------------


class DashboardClient:
    """A dashboard server connection (port 29999).

    Parameters
    ----------
    host : str
        Controller address.
    port : int
        Dashboard port.
    timeout : float
        Seconds for connecting and for each reply (used when no ``deadline`` is given).
    deadline : Deadline, optional
        One deadline for everything this client does (``upload`` passes its own).
    """

    def __init__(self, host: str, port: int = DASHBOARD_PORT, *, timeout: float = 10.0,
                 deadline: Deadline | None = None) -> None:
        self.host, self.port = host, port
        self._timeout, self._deadline = timeout, deadline
        self._sock = connect_tcp(host, port, self._time())
        self._buf = b""
        try:
            banner = self._read_line(self._time(), limit=256)
        except ProtocolError:
            banner = "<binary data>"
        except BaseException:
            self.close()
            raise
        if not banner.startswith(BANNER):
            self.close()
            raise ProtocolError(f"{host}:{port} is not a UR dashboard server (it said {shown(banner, 80)!r}).")
        self.banner = banner

    def __enter__(self) -> DashboardClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        try:
            self._sock.close()
        except OSError:
            pass

    def _time(self) -> Deadline:
        return self._deadline if self._deadline is not None else Deadline(self._timeout)

    def _read_line(self, deadline: Deadline, limit: int = MAX_DASHBOARD_LINE) -> str:
        while b"\n" not in self._buf:
            if len(self._buf) > limit:
                raise ProtocolError(f"{self.host}:{self.port} sent more than {limit} bytes without a line end.")
            chunk = recv_some(self._sock, 4096, deadline)
            if not chunk:
                raise ConnectionResetError("dashboard server closed the connection")
            self._buf += chunk
        line, _, self._buf = self._buf.partition(b"\n")
        if len(line) > limit:
            raise ProtocolError(f"{self.host}:{self.port} sent more than {limit} bytes without a line end.")
        return line.decode("utf-8", "replace").rstrip("\r")

    def command(self, line: str) -> str:
        """Send one command line and return the reply line (without the newline)."""
        if not line.isprintable():  # a line break would send a second command
            raise InputError(f"dashboard command {shown(line, 80)!r} holds a control character.")
        deadline = self._time()
        self._sock.settimeout(deadline.timeout())
        self._sock.sendall(line.encode("utf-8") + b"\n")
        return self._read_line(deadline)

    def _expect(self, cmd: str, pattern: str) -> re.Match[str]:
        reply = self.command(cmd)
        m = re.fullmatch(pattern, reply, flags=re.IGNORECASE)
        if m is None:
            raise ControllerError(f"UR dashboard {self.host}: {cmd!r} failed: {shown(reply)!r}{_dashboard_hint(reply)}")
        return m

    def polyscope_version(self) -> str:
        """PolyScope version, e.g. ``"5.11.1.108318"``."""
        return shown(self._expect("PolyscopeVersion", r"URSoftware (\S+).*").group(1), 40)

    def is_in_remote_control(self) -> bool | None:
        """True in Remote Control, False in Local; None when the controller has no such command (CB3)."""
        reply = self.command("is in remote control").strip().lower()
        if reply in ("true", "false"):
            return reply == "true"
        return None

    def robot_mode(self) -> str:
        """Robot mode name, e.g. ``"RUNNING"``, ``"POWER_OFF"``."""
        return shown(self._expect("robotmode", r"Robotmode: (\w+)").group(1).upper(), 40)

    def program_state(self) -> tuple[str, str]:
        """(``"STOPPED"|"PLAYING"|"PAUSED"``, loaded program name)."""
        m = self._expect("programState", r"(STOPPED|PLAYING|PAUSED) ?(.*)")
        return m.group(1).upper(), shown(m.group(2), 120)

    def running(self) -> bool:
        """Whether a program runs (``running`` command)."""
        return self._expect("running", r"Program running: (true|false)").group(1).lower() == "true"

    def load(self, program: str) -> str:
        """Load a program already on the robot (e.g. ``/programs/weld.urp``); returns its path."""
        return shown(self._expect(f"load {program}", r"Loading program: (.+)").group(1), 200)

    def play(self) -> None:
        """Start the loaded program (starts motion: the caller confirms first)."""
        self._expect("play", r"Starting program")

    def stop(self) -> None:
        """Stop the running program."""
        self._expect("stop", r"Stopped")


def _dashboard_hint(reply: str) -> str:
    low = reply.lower()
    if "local control" in low or "remote control" in low:
        return "; the robot is in Local Control: switch it to Remote Control on the teach pendant."
    if low.startswith("file not found"):
        return "; the program is not on the robot (copy it to /programs first)."
    if low.startswith("error while loading"):
        return "; the program or its installation could not be loaded (safety checksum to confirm?)."
    if low.startswith("failed to execute"):
        return "; check that a program is loaded, the robot is powered on with brakes released, and no popup is open."
    if low.startswith("could not understand"):
        return "; this PolyScope version does not know the command."
    return "."


# ---------------------------------------------------------------------------------------------
# Primary interface
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class RobotModeData:
    """Robot mode data (robot state sub-package 0)."""

    timestamp: int
    is_real_robot_connected: bool
    is_real_robot_enabled: bool
    is_robot_power_on: bool
    is_emergency_stopped: bool
    is_protective_stopped: bool
    is_program_running: bool
    is_program_paused: bool
    robot_mode: int
    control_mode: int
    target_speed_fraction: float
    speed_scaling: float
    target_speed_fraction_limit: float

    @property
    def robot_mode_name(self) -> str:
        return ROBOT_MODES.get(self.robot_mode, str(self.robot_mode))


@dataclass(frozen=True)
class RuntimeException:
    """A runtime exception robot message (the script stopped with an error)."""

    line: int
    column: int
    text: str


@dataclass(frozen=True)
class VersionMessage:
    """The version robot message sent on connect."""

    project: str
    major: int
    minor: int
    bugfix: int
    build: int


def parse_robot_state(payload: bytes) -> dict[int, bytes]:
    """Split a robot state message body (after the 5-byte header) into sub-packages by type."""
    out: dict[int, bytes] = {}
    i = 0
    while i + 5 <= len(payload):
        size, ptype = struct.unpack_from(">iB", payload, i)
        if size < 5 or i + size > len(payload):
            raise ProtocolError(f"malformed robot state sub-package (size {size} at offset {i}).")
        out[ptype] = payload[i + 5 : i + size]
        i += size
    return out


def parse_robot_mode_data(body: bytes) -> RobotModeData:
    """Decode sub-package 0 (body after its 5-byte header); extra trailing fields are ignored."""
    if len(body) < _MODE_DATA.size:
        raise ProtocolError(f"robot mode data too short ({len(body)} bytes).")
    return RobotModeData(*_MODE_DATA.unpack_from(body, 0))


def parse_robot_message(payload: bytes) -> RuntimeException | VersionMessage | None:
    """Decode a robot message body (type 20); None for kinds RobSim does not use."""
    if len(payload) < 10:
        return None
    _ts, _source, mtype = struct.unpack_from(">QbB", payload, 0)
    body = payload[10:]
    if mtype == ROBOT_MESSAGE_RUNTIME_EXCEPTION and len(body) >= 8:
        line, col = struct.unpack_from(">ii", body, 0)
        return RuntimeException(line, col, shown(body[8:].decode("utf-8", "replace"), 300))
    if mtype == ROBOT_MESSAGE_VERSION and len(body) >= 1:
        n = body[0]
        project = body[1 : 1 + n].decode("utf-8", "replace")
        rest = body[1 + n :]
        if len(rest) >= 10:
            major, minor, bugfix, build = struct.unpack_from(">BBii", rest, 0)
            return VersionMessage(project, major, minor, bugfix, build)
    return None


class PrimaryMonitor:
    """Reads the primary interface's message stream.

    Parameters
    ----------
    host, port : str, int
        Primary interface address (port 30001).
    timeout : float
        Seconds for connecting and for each message (used when no ``deadline`` is given).
    deadline : Deadline, optional
        One deadline for every read (``upload`` passes its own).
    """

    def __init__(self, host: str, port: int = PRIMARY_PORT, *, timeout: float = 10.0,
                 deadline: Deadline | None = None) -> None:
        self.host, self.port = host, port
        self._timeout, self._deadline = timeout, deadline
        self._sock = connect_tcp(host, port, self._time())
        self.mode: RobotModeData | None = None
        self.version: VersionMessage | None = None
        self.exceptions: list[RuntimeException] = []

    def _time(self) -> Deadline:
        return self._deadline if self._deadline is not None else Deadline(self._timeout)

    def close(self) -> None:
        try:
            self._sock.close()
        except OSError:
            pass

    def _recv_exact(self, n: int, deadline: Deadline) -> bytes:
        buf = bytearray()
        while len(buf) < n:
            chunk = recv_some(self._sock, min(n - len(buf), 65536), deadline)
            if not chunk:
                raise ConnectionResetError("primary interface closed the connection")
            buf += chunk
        return bytes(buf)

    def read_message(self, deadline: Deadline | None = None) -> tuple[int, bytes]:
        """One message: (type, body after the 5-byte header), read within ``deadline``."""
        deadline = deadline or self._time()
        size, mtype = struct.unpack(">iB", self._recv_exact(5, deadline))
        if size < 5 or size > MAX_MESSAGE:
            raise ProtocolError(f"{self.host}:{self.port} sent a primary interface message of size {size}, "
                                f"outside 5..{MAX_MESSAGE} bytes.")
        return mtype, self._recv_exact(size - 5, deadline)

    def poll(self, deadline: Deadline | None = None) -> None:
        """Read one message and update ``mode``, ``version`` and ``exceptions``."""
        mtype, body = self.read_message(deadline)
        if mtype == MESSAGE_TYPE_ROBOT_STATE:
            packages = parse_robot_state(body)
            if PACKAGE_TYPE_ROBOT_MODE_DATA in packages:
                self.mode = parse_robot_mode_data(packages[PACKAGE_TYPE_ROBOT_MODE_DATA])
        elif mtype == MESSAGE_TYPE_ROBOT_MESSAGE:
            msg = parse_robot_message(body)
            if isinstance(msg, RuntimeException) and len(self.exceptions) < MAX_EXCEPTIONS:
                self.exceptions.append(msg)
            elif isinstance(msg, VersionMessage):
                self.version = msg

    def wait_state(self, seconds: float | Deadline) -> RobotModeData:
        """The first robot mode data that arrives within ``seconds`` (or a deadline)."""
        until = seconds if isinstance(seconds, Deadline) else Deadline(seconds)
        self.mode = None
        while self.mode is None:
            try:
                self.poll(until)
            except TimeoutError:
                raise ControllerError(
                    f"no robot state from {self.host}:{self.port} before the {until.seconds:g} s timeout ran out."
                ) from None
        return self.mode

    def wait_running(self, running: bool, seconds: float | Deadline) -> bool:
        """Read until ``is_program_running == running`` (True) or the time is up (False).

        Raises ControllerError as soon as a runtime exception arrives.
        """
        until = seconds if isinstance(seconds, Deadline) else Deadline(seconds)
        while not until.expired:
            try:
                self.poll(until)
            except TimeoutError:
                return False
            if self.exceptions:
                e = self.exceptions[0]
                raise ControllerError(f"the program stopped with a runtime error at line {e.line}, column {e.column}: {e.text}")
            if self.mode is not None and self.mode.is_program_running == running:
                return True
        return False


def prepare_script(item: Payload) -> bytes:
    """The script as sent: one ``def ... end`` program ending with a newline.

    A script that is not already a single top-level ``def`` program is wrapped in
    ``def robsim_program(): ... end``.
    """
    try:
        text = item.data.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError(f"{item.name} is not URScript text (not UTF-8).") from None
    text = text.replace("\r\n", "\n")
    lines = [ln for ln in text.split("\n") if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise InputError(f"{item.name} holds no URScript statements.")
    top_defs = [ln for ln in lines if re.match(r"def\s+\w+\s*\(", ln)]
    wrapped = lines[0].startswith("def ") and lines[-1].strip() == "end" and len(top_defs) == 1
    if not wrapped:
        body = "\n".join("  " + ln if ln.strip() else ln for ln in text.rstrip("\n").split("\n"))
        text = f"def robsim_program():\n{body}\nend\n"
    if not text.endswith("\n"):
        text += "\n"
    return text.encode("utf-8")


def upload(target: Target, items: list[Payload], opts: Options) -> UploadResult:
    """Send one URScript program to a UR controller and watch it run.

    Steps: dashboard checks (PolyScope version, Remote Control on e-Series, robot mode RUNNING,
    no program playing), confirmation, connect to the primary interface, send the script to the
    secondary interface, wait for ``isProgramRunning`` while ``opts.deadline`` allows, then (when
    ``opts.wait`` is set) up to ``opts.wait`` s for it to end.
    """
    if len(items) != 1:
        raise InputError(f"ur:// runs one URScript program at a time; got {len(items)} files.")
    item = items[0]
    if item.path.suffix.lower() == ".urp":
        raise InputError(
            f"{item.name} is a PolyScope .urp; ur:// sends URScript text. Copy .urp files to /programs over SFTP and "
            "load them with the dashboard."
        )
    with opts.deadline.paused():  # local work on a long script is not the controller's time
        script = prepare_script(item)
    host = target.host
    dport = int(target.options.get("dashboard", DASHBOARD_PORT))
    pport = int(target.options.get("primary", PRIMARY_PORT))
    sport = int(target.options.get("secondary", SECONDARY_PORT))
    result = UploadResult(url=target.display(), dry_run=opts.dry_run)
    remote = f"{host}:{sport}"

    if opts.dry_run:
        opts.log(f"[dry-run] dashboard {host}:{dport}: PolyscopeVersion, is in remote control, robotmode, programState")
        opts.log(f"[dry-run] watch robot state on the primary interface {host}:{pport}")
        opts.log(f"[dry-run] send {item.describe()} as {len(script)} bytes of URScript to {remote}; it runs at once")
        result.files.append(RemoteFile(item.path, remote, len(script)))
        return result
    if not opts.start:
        raise InputError(
            "ur:// runs a script the moment it is sent; add --start (start=True) to send and run it, or use --dry-run."
        )

    def dashboard_checks() -> None:
        with DashboardClient(host, dport, deadline=opts.deadline) as dash:
            version = dash.polyscope_version()
            remote_ctl = dash.is_in_remote_control()
            mode = dash.robot_mode()
            state, loaded = dash.program_state()
        opts.log(f"UR {host}: PolyScope {version}, robot mode {mode}, program {state} {loaded}".rstrip())
        if remote_ctl is False:
            raise ControllerError(
                f"UR {host} is in Local Control; switch it to Remote Control on the teach pendant to accept programs."
            )
        if mode != "RUNNING":
            raise ControllerError(f"UR {host} robot mode is {mode}; power it on and release the brakes first.")
        if state != "STOPPED":
            raise ControllerError(f"UR {host} is busy: program {loaded or ''} is {state}; stop it first.")

    with_retries(f"connecting to the UR dashboard at {host}:{dport}", dashboard_checks, opts)
    confirm_motion(f"Send {item.name} to {host} and run it now.", opts)

    monitor = with_retries(
        f"connecting to the UR primary interface at {host}:{pport}",
        lambda: PrimaryMonitor(host, pport, deadline=opts.deadline),
        opts,
    )
    try:
        before = monitor.wait_state(opts.deadline)
        if before.is_program_running:
            raise ControllerError(f"UR {host} started running a program meanwhile; not sending {item.name}.")
        try:
            with_retries(
                f"connecting to the UR secondary interface at {remote}",
                lambda: _send_checked(host, sport, script, opts.deadline),
                opts,
            )
        except _SendDropped as exc:
            raise ControllerError(
                f"the connection to {remote} dropped while sending {item.name} ({exc.sent} of {len(script)} bytes "
                f"sent: {describe_error(exc.cause)}); an incomplete program does not run, nothing was retried."
            ) from exc.cause
        opts.log(f"sent {item.describe()} to {remote}")
        result.files.append(RemoteFile(item.path, remote, len(script), verified=False))
        if not monitor.wait_running(True, opts.deadline):
            raise ControllerError(
                f"UR {host} did not start {item.name} within the {opts.timeout:g} s timeout (check the pendant's log: "
                "syntax error, protective stop or not in Remote Control)."
            )
        result.files[-1].verified = True
        result.started = True
        result.state = "running"
        opts.log(f"UR {host}: program running")
        if opts.wait:
            opts.deadline.restart(opts.wait)
            if monitor.wait_running(False, opts.deadline):
                result.state = "finished"
                opts.log(f"UR {host}: program finished")
            else:
                opts.log(f"UR {host}: program still running after {opts.wait:g} s")
    except OSError as exc:
        if is_connection_error(exc):
            raise ControllerError(f"lost the UR primary interface at {host}:{pport}: {describe_error(exc)}.") from exc
        raise
    finally:
        monitor.close()
    return result


class _SendDropped(ControllerError):
    def __init__(self, sent: int, cause: BaseException) -> None:
        super().__init__("send dropped")
        self.sent, self.cause = sent, cause


def _send_checked(host: str, port: int, script: bytes, deadline: Deadline) -> None:
    """Connect (connection errors propagate for retry), then send; a drop mid-send is final."""
    sock = connect_tcp(host, port, deadline)
    sent = 0
    try:
        view = memoryview(script)
        try:
            while sent < len(script):
                sock.settimeout(deadline.timeout())
                sent += sock.send(view[sent : sent + 65536])
            sock.shutdown(socket.SHUT_WR)
        except OSError as exc:
            if is_connection_error(exc):
                raise _SendDropped(sent, exc) from exc
            raise
    finally:
        sock.close()
