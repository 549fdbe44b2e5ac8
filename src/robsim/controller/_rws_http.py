"""RWS's HTTP layer: answers read within the deadline and a size bound, Digest authentication.

``parse_response`` reads an answer from bytes in memory the way a connection reads it from the
socket: ``http.client`` bounds the line length (64 KiB) and the header count (100), and
``MAX_RESPONSE`` the bytes of one answer; a malformed answer is a ``ProtocolError`` naming the
server and the rule.
"""

from __future__ import annotations

import hashlib
import http.client
import io
import json
import os
import re
import socket
import ssl
from dataclasses import dataclass, field
from typing import Any

from robsim.controller.common import Deadline, ProtocolError, connect_tcp, send_all, shown
from robsim.errors import ControllerError

__all__ = ["MAX_RESPONSE", "Response", "parse_response"]

MAX_RESPONSE = 16 << 20
"""Bytes of one HTTP answer, status line and headers included (a $HOME listing of 10 000 files is ~3 MB)."""


@dataclass
class Response:
    """An HTTP answer."""

    status: int
    reason: str
    headers: http.client.HTTPMessage
    data: bytes
    json: Any = None

    def error_text(self) -> str:
        """The controller's error message (RWS status ``msg``/``code``) or the body text."""
        j = self.json
        status = None
        if isinstance(j, dict):
            status = j.get("status") if isinstance(j.get("status"), dict) else None
            emb = j.get("_embedded")
            if status is None and isinstance(emb, dict) and isinstance(emb.get("status"), dict):
                status = emb["status"]
        if status and status.get("msg"):
            code = f" (code {shown(str(status['code']), 40)})" if "code" in status else ""
            return f"{shown(str(status['msg']))}{code}"
        text = re.sub(r"<[^>]+>", " ", self.data[:65536].decode("utf-8", "replace"))
        text = " ".join(text.split())
        return shown(text or self.reason)

    def states(self) -> list[dict[str, Any]]:
        """The state items: ``_embedded._state`` (1.0), ``state`` (2.0) or ``_embedded.resources``."""
        j = self.json if isinstance(self.json, dict) else {}
        emb = j.get("_embedded")
        if not isinstance(emb, dict):
            emb = {}
        for items in (emb.get("_state"), j.get("state"), emb.get("resources")):
            if isinstance(items, list):
                return [x for x in items if isinstance(x, dict)]
        return []


def _parse_challenge(header: str) -> dict[str, str]:
    params = dict((k.lower(), v1 if v1 else v2) for k, v1, v2 in re.findall(r'(\w+)=(?:"([^"]*)"|([^,\s]*))', header))
    return params


@dataclass
class _Digest:
    """Client side of HTTP Digest (RFC 2617/7616, MD5, qop=auth) with a running nonce count."""

    challenge: dict[str, str]
    nc: int = 0
    cnonce: str = field(default_factory=lambda: os.urandom(8).hex())

    def header(self, user: str, password: str, method: str, uri: str) -> str:
        c = self.challenge
        algorithm = c.get("algorithm", "MD5").upper()
        if algorithm not in ("MD5", "MD5-SESS"):
            raise ControllerError(
                f"the controller asks for Digest algorithm {shown(algorithm, 40)}, which RobSim does not speak."
            )

        def h(s: str) -> str:
            return hashlib.md5(s.encode("utf-8")).hexdigest()

        self.nc += 1
        nc = f"{self.nc:08x}"
        ha1 = h(f"{user}:{c.get('realm', '')}:{password}")
        if algorithm == "MD5-SESS":
            ha1 = h(f"{ha1}:{c.get('nonce', '')}:{self.cnonce}")
        ha2 = h(f"{method}:{uri}")
        qops = [q.strip() for q in c.get("qop", "").split(",") if q.strip()]
        fields = {
            "username": user,
            "realm": c.get("realm", ""),
            "nonce": c.get("nonce", ""),
            "uri": uri,
            "algorithm": algorithm,
        }
        if "auth" in qops:
            fields["response"] = h(f"{ha1}:{c.get('nonce', '')}:{nc}:{self.cnonce}:auth:{ha2}")
            extra = f', qop=auth, nc={nc}, cnonce="{self.cnonce}"'
        else:
            fields["response"] = h(f"{ha1}:{c.get('nonce', '')}:{ha2}")
            extra = ""
        if "opaque" in c:
            fields["opaque"] = c["opaque"]
        quoted = ", ".join(f'{k}="{_quoted(v)}"' if k != "algorithm" else f"{k}={v}" for k, v in fields.items())
        return f"Digest {quoted}{extra}"


def _quoted(v: str) -> str:
    """The inside of an HTTP quoted-string (RFC 9110 §5.6.4): backslash before '"' and '\\'."""
    return v.replace("\\", "\\\\").replace('"', '\\"')


class _TooLarge(Exception):
    """An answer passed MAX_RESPONSE bytes (not a ValueError: http.client turns those into IncompleteRead)."""


class _BoundedReader(io.RawIOBase):
    """Reads of one answer: each within the time left, all together at most MAX_RESPONSE bytes."""

    def __init__(self, owner: _BoundedSocket) -> None:
        self._owner, self._n = owner, 0

    def readable(self) -> bool:
        return True

    def readinto(self, buf: Any) -> int:
        if self._n >= MAX_RESPONSE:
            raise _TooLarge
        view = memoryview(buf).cast("B")[: MAX_RESPONSE - self._n + 1]
        sock = self._owner.sock
        sock.settimeout(self._owner.deadline.timeout())
        n = sock.recv_into(view)
        self._n += n
        return n

    def close(self) -> None:
        if not self.closed:
            self._owner.reader_closed()
        super().close()


class _BoundedSocket:
    """The socket as http.client uses it (sendall, makefile, close), kept to the deadline and size bound.

    Like a socket's own ``makefile``, an open reader keeps the socket open after ``close()``: an
    answer that ends the connection is read after http.client has let go of it.
    """

    def __init__(self, sock: socket.socket | ssl.SSLSocket, deadline: Deadline) -> None:
        self.sock, self.deadline = sock, deadline
        self._readers, self._closed = 0, False

    def sendall(self, data: bytes) -> None:
        send_all(self.sock, data, self.deadline)

    def makefile(self, mode: str = "rb", *args: Any, **kw: Any) -> io.BufferedReader:
        self._readers += 1
        return io.BufferedReader(_BoundedReader(self), 65536)

    def reader_closed(self) -> None:
        self._readers -= 1
        if self._closed and self._readers <= 0:
            self.sock.close()

    def close(self) -> None:
        self._closed = True
        if self._readers <= 0:
            self.sock.close()


class _BytesSocket:
    """A finished byte stream as a socket for http.client (``parse_response``)."""

    def __init__(self, data: bytes) -> None:
        self._data = data

    def makefile(self, mode: str = "rb", *args: Any, **kw: Any) -> io.BytesIO:
        return io.BytesIO(self._data)


class _Connection(http.client.HTTPConnection):
    """HTTP or HTTPS (``tls``) whose socket keeps the deadline: connect, TLS handshake, reads, writes."""

    def __init__(self, host: str, port: int, deadline: Deadline, tls: ssl.SSLContext | None) -> None:
        super().__init__(host, port, timeout=max(deadline.left(), 1e-3))
        self._deadline, self._tls = deadline, tls

    def connect(self) -> None:
        sock = connect_tcp(self.host, self.port, self._deadline)
        try:
            sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            if self._tls is not None:
                sock.settimeout(self._deadline.timeout())  # the handshake as a whole (CPython's ssl keeps one deadline)
                sock = self._tls.wrap_socket(sock, server_hostname=self.host)
        except BaseException:
            sock.close()
            raise
        self.sock = _BoundedSocket(sock, self._deadline)


def _read_answer(resp: http.client.HTTPResponse, where: str) -> bytes:
    """The body of ``resp``, begun; in blocks, so that no announced length allocates memory up front."""
    if resp.length is not None and resp.length > MAX_RESPONSE:
        raise ProtocolError(f"RWS at {where} announced an answer of {resp.length} bytes; RobSim reads at most {MAX_RESPONSE}.")
    parts, n = [], 0
    while block := resp.read(65536):
        n += len(block)
        if n > MAX_RESPONSE:
            raise _TooLarge
        parts.append(block)
    if resp.length:  # http.client returns b"" for a body cut short; that is a dropped connection
        raise http.client.IncompleteRead(b"".join(parts), resp.length)
    return b"".join(parts)


def _malformed(exc: BaseException, where: str) -> ProtocolError:
    """The ProtocolError for an answer http.client could not parse or RobSim would not read."""
    if isinstance(exc, _TooLarge):
        return ProtocolError(f"RWS at {where} sent an answer larger than {MAX_RESPONSE} bytes; RobSim reads no more.")
    if isinstance(exc, http.client.LineTooLong):
        return ProtocolError(f"RWS at {where} sent an HTTP {exc.args[0] if exc.args else 'line'} longer than 65536 bytes.")
    text = str(exc)
    if "more than" in text and "headers" in text:
        return ProtocolError(f"RWS at {where} sent more than 100 HTTP headers in one answer, more than an HTTP client reads.")
    if isinstance(exc, (http.client.BadStatusLine, http.client.UnknownProtocol)):
        return ProtocolError(f"RWS at {where} answered with {shown(text.strip(), 60)!r}, which is not an HTTP status line.")
    return ProtocolError(f"RWS at {where} sent a malformed HTTP answer ({type(exc).__name__}: {shown(text, 80)}).")


def _response(resp: http.client.HTTPResponse, data: bytes, where: str) -> Response:
    parsed = None
    ctype = resp.headers.get("Content-Type", "")
    if data and "json" in ctype:
        try:
            parsed = json.loads(data.decode("utf-8"))
        except (ValueError, RecursionError):  # RecursionError: nesting deeper than Python's stack
            parsed = None
    return Response(resp.status, shown(resp.reason or "", 80), resp.headers, data, parsed)


def parse_response(data: bytes, *, method: str = "GET", where: str = "the controller") -> Response:
    """Parse one complete HTTP answer held in memory, with the bounds of a live read.

    The parser ``RwsClient`` uses on the wire, over bytes (tests and fuzzing). An answer that ends
    early is a ``ProtocolError`` here (on the wire it is a dropped connection and is retried).

    Raises
    ------
    ProtocolError
        Not HTTP, more than 100 headers, a line over 64 KiB, an answer over MAX_RESPONSE bytes,
        or cut short.
    """
    resp = http.client.HTTPResponse(_BytesSocket(data[: MAX_RESPONSE + 1]), method=method)  # type: ignore[arg-type]
    try:
        if len(data) > MAX_RESPONSE:
            raise _TooLarge
        resp.begin()
        return _response(resp, _read_answer(resp, where), where)
    except (http.client.IncompleteRead, http.client.RemoteDisconnected, EOFError):
        raise ProtocolError(f"the answer of RWS at {where} ends before it is complete.") from None
    except ProtocolError:
        raise
    except (http.client.HTTPException, ValueError, _TooLarge) as exc:
        raise _malformed(exc, where) from None
