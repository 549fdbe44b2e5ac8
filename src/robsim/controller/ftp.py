"""FTP upload for controllers that take program files that way.

Fanuc (``.ls``/``.tp`` to ``MD:``), KUKA and Stäubli folders, Yaskawa jobs. Files go in binary
mode (ASCII mode corrupts Fanuc binaries), under a temporary name first and are renamed into
place, so a dropped connection never leaves a half-written file under the real name. The size on
the server is checked afterwards with ``SIZE``, or a ``LIST`` line when ``SIZE`` is not offered.

URL: ``ftp://user@host[:port]/dir[/sub]`` with options ``mode=passive|active`` (default passive)
and ``rename=1|0`` (``0`` stores straight under the final name, for servers without
``RNFR``/``RNTO``). Path segments are relative to the login directory as in RFC 1738; ``%2F``
makes one absolute (``ftp://u@h/%2Fusr/usrapp``). FTP cannot start a program.

Replies are read by RobSim, not by ``ftplib``'s file reader: every read gets only the time the
deadline leaves, a line is at most ``MAX_LINE`` bytes, a reply at most ``MAX_REPLY_LINES`` lines
and a listing at most ``MAX_LISTING`` bytes. A reply that is not ``ddd text`` (RFC 959 §4.2) or
breaks a bound is a ``ProtocolError``.
"""

from __future__ import annotations

import ftplib
import functools
import re
import socket

from robsim.controller.common import (
    Deadline,
    Options,
    Payload,
    ProtocolError,
    RemoteFile,
    Target,
    Transport,
    UploadResult,
    describe_error,
    is_connection_error,
    recv_some,
    send_all,
    shown,
    with_retries,
)
from robsim.errors import ControllerError

TRANSPORT = Transport(
    module=__name__, serves="controllers that take program files over FTP (Fanuc MD:, KUKA and Staubli folders, "
    "Yaskawa jobs)", options={"mode": ("passive", "active"), "rename": ("1", "0")}, folders=True,
    anonymous="anonymous@", cannot_start="ftp:// cannot start a program (FTP has no run command); start it from the "
    "pendant, a PLC or the controller's own remote interface.")

DEFAULT_PORT = 21
MAX_LINE = 8192
"""Bytes in one reply line (ftplib's own bound)."""
MAX_REPLY_LINES = 500
"""Lines in one multi-line reply (a welcome banner or FEAT list has tens)."""
MAX_LISTING = 1 << 20
"""Bytes of a LIST answer (it names one file here)."""
BLOCK = 32768
_NOT_IMPLEMENTED = ("500", "502", "504")
_REPLY = re.compile(r"[1-5][0-9]{2}(?:[ -]|$)")


class _FTP(ftplib.FTP):
    """ftplib's command layer on a reply reader that keeps a deadline and size bounds.

    Only the reading of replies and the data-connection setup are replaced; commands, login and the
    reply-code checks stay ftplib's.
    """

    def __init__(self, deadline: Deadline, where: str) -> None:
        super().__init__(timeout=deadline.left(), encoding="utf-8")
        self.deadline = deadline
        self.where = where
        self._buf = b""

    def connect(self, host: str = "", port: int = 0, timeout: float = -999, source_address=None) -> str:  # noqa: ANN001
        self.timeout = self.deadline.timeout()
        return super().connect(host, port)

    def getline(self) -> str:
        while b"\n" not in self._buf:
            if len(self._buf) > MAX_LINE:
                raise ProtocolError(f"FTP server {self.where} sent a reply line longer than {MAX_LINE} bytes.")
            if self.sock is None:  # closed: what ftplib's own getline meets as end of file
                raise EOFError
            chunk = recv_some(self.sock, 4096, self.deadline)
            if not chunk:
                raise EOFError
            self._buf += chunk
        raw, _, self._buf = self._buf.partition(b"\n")
        if len(raw) > MAX_LINE:
            raise ProtocolError(f"FTP server {self.where} sent a reply line longer than {MAX_LINE} bytes.")
        return raw.rstrip(b"\r").decode(self.encoding, "replace")

    def getmultiline(self) -> str:
        line = self.getline()
        if not _REPLY.match(line):
            raise ProtocolError(
                f"FTP server {self.where} sent {shown(line, 60)!r}, which is not an FTP reply "
                "(RFC 959: three digits, then a space or '-')."
            )
        if line[3:4] != "-":
            return line
        code, lines = line[:3], [line]
        while True:
            nxt = self.getline()
            lines.append(nxt)
            if nxt[:3] == code and nxt[3:4] != "-":
                return "\n".join(lines)
            if len(lines) >= MAX_REPLY_LINES:
                raise ProtocolError(
                    f"FTP server {self.where} sent more than {MAX_REPLY_LINES} lines in one {code} reply without ending it."
                )

    def makepasv(self) -> tuple[str, int]:
        try:
            host, port = super().makepasv()
        except (ftplib.error_proto, ValueError, IndexError):
            raise ProtocolError(f"FTP server {self.where} answered PASV/EPSV without a usable address.") from None
        if not 0 < port < 65536:
            raise ProtocolError(f"FTP server {self.where} offered data port {port}, which does not exist.")
        return host, port

    def ntransfercmd(self, cmd: str, rest=None):  # noqa: ANN001, ANN201
        self.timeout = self.deadline.timeout()
        return super().ntransfercmd(cmd, rest)


def _store(ftp: _FTP, name: str, data: bytes) -> None:
    """STOR ``data`` as ``name`` in binary blocks, each within the time left; then the final reply."""
    conn = ftp.transfercmd(f"STOR {name}")
    try:
        for i in range(0, len(data), BLOCK):
            send_all(conn, data[i : i + BLOCK], ftp.deadline)
    finally:
        conn.close()
    ftp.voidresp()


def _listing(ftp: _FTP, name: str) -> list[str]:
    """The lines of ``LIST name``, at most MAX_LISTING bytes, within the time left."""
    conn = ftp.transfercmd(f"LIST {name}")
    data = b""
    try:
        while chunk := recv_some(conn, 65536, ftp.deadline):
            data += chunk
            if len(data) > MAX_LISTING:
                raise ProtocolError(f"FTP server {ftp.where} sent a listing of {name} larger than {MAX_LISTING} bytes.")
    finally:
        conn.close()
    ftp.voidresp()
    return data.decode(ftp.encoding, "replace").splitlines()


def temp_name(name: str) -> str:
    """The temporary name a file is stored under before the rename."""
    return f".{name}.robsim-part"


class _Session:
    """One FTP control connection, re-opened after a drop."""

    def __init__(self, target: Target, password: str, opts: Options) -> None:
        self.target = target
        self.password = password
        self.opts = opts
        self.ftp: _FTP | None = None

    @property
    def where(self) -> str:
        return f"{self.target.host}:{self.target.port or DEFAULT_PORT}"

    def open(self) -> _FTP:
        if self.ftp is not None:
            return self.ftp
        t = self.target
        ftp = _FTP(self.opts.deadline, self.where)
        try:
            try:
                ftp.connect(t.host, t.port or DEFAULT_PORT)
            except socket.gaierror as exc:
                raise ControllerError(f"cannot resolve FTP host {t.host!r}: {exc.strerror}.") from None
            except ftplib.Error as exc:
                raise ControllerError(f"FTP server {self.where} refused the connection: {_reply(exc)}.") from None
            user = t.user or "anonymous"
            try:
                ftp.login(user, self.password)
            except ftplib.Error as exc:
                raise ControllerError(f"FTP login as {user!r} at {self.where} was refused: {_reply(exc)}.") from None
            ftp.set_pasv(t.options.get("mode", "passive") == "passive")
            try:
                ftp.voidcmd("TYPE I")
            except ftplib.Error as exc:
                raise ControllerError(f"FTP server {self.where} refused binary mode (TYPE I): {_reply(exc)}.") from None
            for seg in t.segments:
                try:
                    ftp.cwd(seg)
                except ftplib.Error as exc:
                    raise ControllerError(
                        f"FTP directory {shown(seg, 80)!r} at {self.where} is not usable: {_reply(exc)}."
                    ) from None
        except BaseException:
            _close(ftp)
            raise
        self.ftp = ftp
        return ftp

    def drop(self) -> None:
        if self.ftp is not None:
            _close(self.ftp)
        self.ftp = None

    def close(self) -> None:
        if self.ftp is not None:
            with self.opts.deadline.cleanup():
                try:
                    self.ftp.quit()
                except Exception:
                    pass
        self.drop()


def _close(ftp: ftplib.FTP) -> None:
    try:
        ftp.close()
    except Exception:
        pass


def _reply(exc: ftplib.Error) -> str:
    return shown(str(exc).strip()) or type(exc).__name__


def _remote_size(ftp: _FTP, name: str) -> int | None:
    """Size of ``name`` in the current directory: SIZE, else the LIST line's size column."""
    try:
        resp = ftp.sendcmd(f"SIZE {name}")
        if resp[:3] == "213":
            m = re.fullmatch(r"213 +([0-9]{1,18}) *", resp)
            if m is None:
                raise ProtocolError(f"FTP server {ftp.where} answered SIZE with {shown(resp, 60)!r}, not '213 <bytes>'.")
            return int(m.group(1))
    except ftplib.error_perm as exc:
        if not str(exc).startswith(_NOT_IMPLEMENTED):
            return None
    except ftplib.error_temp:
        return None
    try:
        lines = _listing(ftp, name)
    except (ftplib.error_perm, ftplib.error_temp, ftplib.error_reply):
        return None
    for line in lines:
        if len(line) > 1024:  # a line for one file; longer ones would only feed the regexes
            continue
        # Unix style: perms links owner group size month day time|year name
        m = re.match(r"^[-dl][rwxsStT-]{9}\S*\s+\d+\s+\S+\s+\S+\s+(\d+)\s+\w+\s+\d+\s+[\d:]+\s+(.+)$", line)
        if m and m.group(2) == name:
            return int(m.group(1))
        # DOS style: date time size name
        m = re.match(r"^\S+\s+\S+\s+(\d+)\s+(.+)$", line)
        if m and m.group(2) == name:
            return int(m.group(1))
    return None


def _pending_reply(ftp: _FTP) -> ftplib.Error | None:
    """The error reply waiting on the control connection after a data connection broke, if any."""
    if ftp.sock is None:
        return None
    try:
        ftp.getresp()
    except ftplib.Error as exc:
        return exc
    except Exception:
        return None
    return None


def _delete_quietly(ftp: _FTP, name: str) -> None:
    try:
        ftp.delete(name)
    except Exception:
        pass


def _put_one(session: _Session, item: Payload) -> RemoteFile:
    """Store one file (one attempt). Connection errors propagate for the retry loop."""
    opts = session.opts
    ftp = session.open()
    use_rename = session.target.options.get("rename", "1") == "1"
    name = item.name
    stored_as = temp_name(name) if use_rename else name
    try:
        try:
            _store(ftp, stored_as, item.data)
        except ftplib.Error as exc:
            if use_rename:
                _delete_quietly(ftp, stored_as)
            raise ControllerError(f"FTP server {session.where} refused {name}: {_reply(exc)}{_hint(exc)}") from None
        if use_rename:
            try:
                ftp.rename(stored_as, name)
            except ftplib.error_perm as exc:
                if str(exc).startswith(_NOT_IMPLEMENTED):
                    opts.log(f"{session.where} has no rename ({_reply(exc)}); storing {name} directly")
                    _delete_quietly(ftp, stored_as)
                    try:
                        _store(ftp, name, item.data)
                    except ftplib.Error as exc2:
                        raise ControllerError(f"FTP server {session.where} refused {name}: {_reply(exc2)}") from None
                else:
                    # Some servers do not rename onto an existing file: remove it and try once more.
                    _delete_quietly(ftp, name)
                    try:
                        ftp.rename(stored_as, name)
                    except ftplib.Error as exc2:
                        _delete_quietly(ftp, stored_as)
                        raise ControllerError(
                            f"FTP server {session.where} would not rename {stored_as} to {name}: {_reply(exc2)}"
                        ) from None
        size = _remote_size(ftp, name)
    except ControllerError:
        raise
    except Exception as exc:
        if is_connection_error(exc):
            # The server may have aborted the data connection on purpose and said why on the control
            # connection (disk full, quota): that is a rejection, not a drop.
            reply = _pending_reply(ftp)
            if reply is not None:
                if use_rename:
                    _delete_quietly(ftp, stored_as)
                raise ControllerError(f"FTP server {session.where} refused {name}: {_reply(reply)}{_hint(reply)}") from None
            session.drop()
        raise
    if size is not None and size != len(item.data):
        raise ControllerError(
            f"{name} arrived at {session.where} with {size} bytes instead of {len(item.data)}; the transfer is incomplete."
        )
    where = "/".join((*session.target.segments, name))
    if size is None:
        opts.log(f"sent {item.describe()} to {where}; the server reports no size to check it")
    else:
        opts.log(f"sent {item.describe()} to {where}; size on the server matches")
    return RemoteFile(local=item.path, remote=where, size=len(item.data), verified=size is not None)


def _hint(exc: ftplib.Error) -> str:
    text = str(exc).lower()
    if str(exc).startswith("452") or "no space" in text or "storage" in text or "quota" in text:
        return " (the controller's disk is full)."
    return "."


def upload(target: Target, items: list[Payload], opts: Options, password: str) -> UploadResult:
    """Send ``items`` to ``target`` over FTP; see the module docstring."""
    result = UploadResult(url=target.display(), dry_run=opts.dry_run)
    port = target.port or DEFAULT_PORT
    mode = target.options.get("mode", "passive")
    use_rename = target.options.get("rename", "1") == "1"
    if opts.dry_run:
        opts.log(f"[dry-run] connect to {target.host}:{port}, log in as {target.user or 'anonymous'}, TYPE I, {mode} mode")
        for seg in target.segments:
            opts.log(f"[dry-run] CWD {seg}")
        for item in items:
            if use_rename:
                opts.log(f"[dry-run] STOR {temp_name(item.name)} <- {item.describe()}")
                opts.log(f"[dry-run] RNFR {temp_name(item.name)} / RNTO {item.name}")
            else:
                opts.log(f"[dry-run] STOR {item.name} <- {item.describe()}")
            opts.log(f"[dry-run] SIZE {item.name} (expect {len(item.data)})")
            remote = "/".join((*target.segments, item.name))
            result.files.append(RemoteFile(local=item.path, remote=remote, size=len(item.data)))
        return result

    session = _Session(target, password, opts)
    try:
        with_retries(f"connecting to FTP server {target.host}:{port}", session.open, opts)
        for item in items:
            try:
                put = functools.partial(_put_one, session, item)
                rf = with_retries(f"sending {item.name} to {target.host}:{port}", put, opts)
            except ControllerError as exc:
                if isinstance(exc.__cause__, Exception) and is_connection_error(exc.__cause__):
                    _cleanup_after_drop(session, item)
                    left = (
                        f"{item.name} was not written under its final name"
                        if use_rename
                        else "the file on the server may be incomplete"
                    )
                    raise ControllerError(
                        f"the connection to {target.host}:{port} dropped while sending {item.name} "
                        f"({describe_error(exc.__cause__)}); {left}."
                    ) from exc.__cause__
                raise
            result.files.append(rf)
    finally:
        session.close()
    return result


def _cleanup_after_drop(session: _Session, item: Payload) -> None:
    """Best effort: remove the temporary file a dropped transfer left behind."""
    if session.target.options.get("rename", "1") != "1":
        return
    session.drop()
    with session.opts.deadline.cleanup():
        try:
            ftp = session.open()
            _delete_quietly(ftp, temp_name(item.name))
        except Exception:
            pass
