"""ABB Robot Web Services: upload RAPID modules, load them into a task and start them.

Two dialects (shared reference §5.2):

- **RWS 1.0** (IRC5, RobotWare 6, ``rws://user@host[:port]``): HTTP (port 80) with Digest
  authentication, JSON replies through ``?json=1`` (state under ``_embedded._state``), actions as
  ``?action=...``, RAPID mastership domain ``rapid``.
- **RWS 2.0** (OmniCore, RobotWare 7, ``rws2://user@host[:port]``): HTTPS (port 443) with Basic
  authentication, ``Accept: application/hal+json;v=2.0``, form posts as
  ``application/x-www-form-urlencoded;v=2.0``, uploads as ``text/plain;v=2.0``, actions as path
  segments, mastership domain ``edit``. Controllers use self-signed certificates: give
  ``?cafile=cert.pem`` to verify it; without it the certificate is not checked (logged).

Steps: open the session (``GET /rw/panel/opmode``, which checks the credentials before anything
changes); with ``start``, check AUTO mode, motors on and RAPID stopped; upload each file to
``$HOME`` under a temporary name, rename it into place and check its size in the directory
listing; request mastership, load ``.mod``/``.modx``/``.sys`` modules (``replace=true``) and
``.pgf`` programs into the task, reset the program pointer when starting, release mastership;
start; poll ``GET /rw/rapid/execution`` because a 2xx answer to start does not mean the controller
started. Session cookies are kept (RWS limits concurrent sessions) and the session ends with
``GET /logout``.

Options: ``task=T_ROB1`` (default), ``load=0`` to only copy the files, ``cafile=`` (RWS 2.0).

Answers are read through a socket that gives every read only the time the deadline leaves and
stops at ``MAX_RESPONSE`` bytes per answer; ``http.client`` bounds the line length (64 KiB) and
the header count (100). A malformed answer (not HTTP, too many headers, too large, bad JSON
nesting) is a ``ProtocolError`` naming the server and the rule (``parse_response`` is the same
reader over bytes in memory). The HTTP layer is ``_rws_http``.
"""

from __future__ import annotations

import base64
import http.client
import os
import re
import ssl
import time
from typing import Any
from urllib.parse import quote, urlencode

from robsim.controller._rws_http import MAX_RESPONSE as MAX_RESPONSE  # still readable here
from robsim.controller._rws_http import (
    Response,
    _Connection,
    _Digest,
    _malformed,
    _parse_challenge,
    _read_answer,
    _response,
    _TooLarge,
)
from robsim.controller._rws_http import parse_response as parse_response  # the same reader over bytes
from robsim.controller.common import (
    Options,
    Payload,
    ProtocolError,
    RemoteFile,
    Target,
    Transport,
    UploadResult,
    describe_error,
    is_connection_error,
    shown,
    with_retries,
)
from robsim.errors import ControllerError, InputError

TRANSPORT = Transport(
    module=__name__, serves="ABB controllers through Robot Web Services (RAPID modules)",
    options={"task": None, "load": ("1", "0")}, extra_schemes={"rws2": {"task": None, "load": ("1", "0"), "cafile": None}},
    user="required", user_example="Default%20User")

MODULE_SUFFIXES = (".mod", ".modx", ".sys", ".sysx")
PROGRAM_SUFFIXES = (".pgf",)
HOME = "$HOME"
START_FORM = {
    "regain": "continue",
    "execmode": "continue",
    "cycle": "once",
    "condition": "none",
    "stopatbp": "disabled",
    "alltaskbytsp": "false",
}
POLL_PERIOD = 0.05
MAX_COOKIES = 32
_COOKIE_NAME = re.compile(r"[!#$%&'*+\-.^_`|~0-9A-Za-z]{1,128}")
_COOKIE_VALUE = re.compile(r"[!#-+\--:<-\[\]-~]{0,4096}")  # RFC 6265 cookie-octets


def temp_name(name: str) -> str:
    """The temporary name a file is uploaded under before it is renamed into place."""
    return f"robsim-part-{name}"


class RwsClient:
    """One RWS session (keep-alive connection, cookies, authentication).

    Parameters
    ----------
    target : Target
        ``rws`` or ``rws2`` target.
    password : str
        The user's password (kept in memory only; never logged).
    opts : Options
        Timeouts, retries and the log.
    """

    def __init__(self, target: Target, password: str, opts: Options) -> None:
        self.target = target
        self.version = 2 if target.scheme == "rws2" else 1
        self.user = target.user or ""
        self._password = password
        self.opts = opts
        self.port = target.port or (443 if self.version == 2 else 80)
        self.cookies: dict[str, str] = {}
        self._digest: _Digest | None = None
        self._conn: _Connection | None = None
        self._ssl: ssl.SSLContext | None = None
        if self.version == 2:
            cafile = target.options.get("cafile")
            if cafile:
                if not os.path.isfile(cafile):
                    raise InputError(f"cafile {shown(cafile)!r} in the controller URL does not exist or is not a file.")
                try:
                    self._ssl = ssl.create_default_context(cafile=cafile)
                except (ssl.SSLError, OSError, ValueError):
                    raise InputError(f"cafile {shown(cafile)!r} in the controller URL holds no PEM certificate.") from None
            else:
                ctx = ssl.SSLContext(ssl.PROTOCOL_TLS_CLIENT)
                ctx.check_hostname = False
                ctx.verify_mode = ssl.CERT_NONE
                self._ssl = ctx
                opts.log(f"RWS 2.0 {target.host}: the certificate is not verified (add ?cafile=cert.pem to verify it)")

    @property
    def where(self) -> str:
        return f"{self.target.host}:{self.port}"

    # -- transport ------------------------------------------------------------------------------

    def _connection(self) -> _Connection:
        if self._conn is None:
            self._conn = _Connection(self.target.host, self.port, self.opts.deadline, self._ssl)
        return self._conn

    def drop(self) -> None:
        if self._conn is not None:
            try:
                self._conn.close()
            except Exception:
                pass
        self._conn = None

    def _send(self, method: str, uri: str, body: bytes | None, headers: dict[str, str]) -> Response:
        conn = self._connection()
        try:
            conn.request(method, uri, body=body, headers=headers)
            resp = conn.getresponse()
            data = _read_answer(resp, self.where)
        except ssl.SSLCertVerificationError as exc:
            self.drop()
            raise ControllerError(f"the certificate of {self.where} could not be verified: {exc.verify_message}.") from None
        except Exception as exc:
            self.drop()
            if is_connection_error(exc):
                raise
            if isinstance(exc, ssl.SSLError):
                reason = shown(str(exc), 80)
                raise ProtocolError(f"RWS 2.0 at {self.where} did not complete a TLS handshake ({reason}).") from None
            if isinstance(exc, (http.client.HTTPException, ValueError, _TooLarge)) and not isinstance(exc, ProtocolError):
                raise _malformed(exc, self.where) from None
            raise
        for cookie in (resp.headers.get_all("Set-Cookie") or [])[:MAX_COOKIES]:
            name, _, rest = cookie.partition("=")
            name, value = name.strip(), rest.split(";", 1)[0].strip()
            # Sent back in a header: only what RFC 6265 allows there, and only so many.
            if _COOKIE_NAME.fullmatch(name) and _COOKIE_VALUE.fullmatch(value) and (
                name in self.cookies or len(self.cookies) < MAX_COOKIES
            ):
                self.cookies[name] = value
        if resp.will_close:
            self.drop()
        return _response(resp, data, self.where)

    def request(
        self,
        method: str,
        path: str,
        *,
        query: dict[str, str] | None = None,
        form: dict[str, str] | None = None,
        body: bytes | None = None,
        content_type: str | None = None,
    ) -> Response:
        """One request with authentication and cookies; 401 after fresh credentials is a ControllerError.

        Connection errors propagate (OSError and friends) so that callers can retry.
        """
        q = dict(query or {})
        if self.version == 1:
            q["json"] = "1"
        uri = path + ("?" + urlencode(q) if q else "")
        headers = {"Accept": "application/hal+json;v=2.0" if self.version == 2 else "application/json"}
        if form is not None:
            body = urlencode(form).encode("ascii")
            content_type = "application/x-www-form-urlencoded" + (";v=2.0" if self.version == 2 else "")
        if content_type:
            headers["Content-Type"] = content_type
        if body is not None or method in ("POST", "PUT"):
            headers["Content-Length"] = str(len(body or b""))
        answered_fresh = False  # the last request carried credentials for the server's latest challenge
        for _ in range(3):
            h = dict(headers)
            if self.cookies:
                h["Cookie"] = "; ".join(f"{k}={v}" for k, v in self.cookies.items())
            if self.version == 2:
                token = base64.b64encode(f"{self.user}:{self._password}".encode()).decode("ascii")
                h["Authorization"] = f"Basic {token}"
            elif self._digest is not None:
                h["Authorization"] = self._digest.header(self.user, self._password, method, uri)
            resp = self._send(method, uri, body, h)
            if resp.status != 401:
                return resp
            challenge = resp.headers.get("WWW-Authenticate", "")
            if re.search(r"[\x00-\x1f\x7f]", challenge):
                raise ProtocolError(f"RWS at {self.where} sent an authentication challenge with control characters in it.")
            stale = "stale=true" in challenge.lower().replace('"', "")
            if self.version == 2 or (answered_fresh and not stale):
                raise ControllerError(
                    f"RWS at {self.where} rejected the credentials of user {self.user!r} (HTTP 401); "
                    "check the user name and ROBSIM_PASSWORD."
                )
            if not challenge.lower().startswith("digest"):
                scheme = shown(challenge.split(" ")[0], 40) or "unknown"
                raise ControllerError(
                    f"RWS at {self.where} asks for {scheme} authentication; RWS 1.0 uses Digest "
                    "(for an RWS 2.0 controller use rws2://)."
                )
            self._digest = _Digest(_parse_challenge(challenge))
            answered_fresh = True
        raise ControllerError(f"RWS at {self.where} kept asking for authentication.")

    def call(self, what: str, method: str, path: str, *, retry: bool = True, ok: tuple[int, ...] = (), **kw: Any) -> Response:
        """``request`` with retries on connection errors and a ControllerError for a rejection."""

        def once() -> Response:
            return self.request(method, path, **kw)

        resp = with_retries(f"{what} at {self.where}", once, self.opts) if retry else once()
        if resp.status >= 400 and resp.status not in ok:
            hint = ""
            if resp.status == 503:
                hint = " (too many RWS sessions open? close RobotStudio or other clients)"
            raise ControllerError(f"{what} was refused by {self.where}: HTTP {resp.status} {resp.error_text()}{hint}.")
        return resp

    # -- resources ------------------------------------------------------------------------------

    def _first_state(self, what: str, path: str, key: str) -> str:
        resp = self.call(what, "GET", path)
        for item in resp.states():
            if key in item and isinstance(item[key], (str, int, float)):
                return shown(str(item[key]), 40)
        raise ProtocolError(f"{what}: the answer of {self.where} has no {key!r}.")

    def opmode(self) -> str:
        """Operating mode: ``AUTO``, ``MANR``, ``MANF``, ..."""
        return self._first_state("reading the operating mode", "/rw/panel/opmode", "opmode").upper()

    def ctrlstate(self) -> str:
        """Controller state: ``motoron``, ``motoroff``, ``guardstop``, ..."""
        path = "/rw/panel/ctrl-state" if self.version == 2 else "/rw/panel/ctrlstate"
        return self._first_state("reading the controller state", path, "ctrlstate").lower()

    def execution_state(self) -> str:
        """RAPID execution state: ``running`` or ``stopped``."""
        return self._first_state("reading the RAPID execution state", "/rw/rapid/execution", "ctrlexecstate").lower()

    def _file_path(self, name: str) -> str:
        return f"/fileservice/{HOME}/{quote(name)}"

    def list_home(self) -> dict[str, int]:
        """Files in ``$HOME`` and their sizes."""
        resp = self.call("listing $HOME", "GET", f"/fileservice/{HOME}/")
        out: dict[str, int] = {}
        for item in resp.states():
            name = item.get("_title")
            size = item.get("fs-size")
            if isinstance(name, str) and re.fullmatch(r"[0-9]{1,18}", str(size)):
                out[name] = int(str(size))
        return out

    def put_file(self, item: Payload) -> RemoteFile:
        """Upload under a temporary name, rename into place, check the size in the listing."""
        tmp = temp_name(item.name)
        ctype = "text/plain;v=2.0" if self.version == 2 else "text/plain"
        self.call(f"uploading {item.name}", "PUT", self._file_path(tmp), body=item.data, content_type=ctype)
        self.call(f"removing the old {item.name}", "DELETE", self._file_path(item.name), ok=(404,))
        if self.version == 2:
            rename = self.call(
                f"renaming {tmp} to {item.name}",
                "POST",
                self._file_path(tmp) + "/rename",
                form={"fs-newname": item.name},
                ok=(404,),
            )
        else:
            rename = self.call(
                f"renaming {tmp} to {item.name}",
                "POST",
                self._file_path(tmp),
                form={"fs-action": "rename", "fs-newname": item.name},
                ok=(404,),
            )
        listing = self.list_home()
        if rename.status == 404 and item.name not in listing:
            raise ControllerError(f"{tmp} vanished on {self.where} before it could be renamed to {item.name}.")
        size = listing.get(item.name)
        if size is None:
            raise ControllerError(f"{item.name} is not in $HOME on {self.where} after the upload.")
        if size != len(item.data):
            raise ControllerError(f"{item.name} arrived at {self.where} with {size} bytes instead of {len(item.data)}.")
        return RemoteFile(local=item.path, remote=f"{HOME}/{item.name}", size=len(item.data), verified=True)

    def _action(self, path: str, action: str) -> tuple[str, dict[str, str]]:
        if self.version == 2:
            return f"{path}/{action}", {}
        return path, {"action": action}

    def mastership(self, request: bool) -> None:
        verb = "request" if request else "release"
        path, q = self._action("/rw/mastership/edit" if self.version == 2 else "/rw/mastership/rapid", verb)
        what = "requesting mastership" if request else "releasing mastership"
        resp = self.call(what, "POST", path, query=q, form={}, ok=(403, 409) if request else ())
        if request and resp.status == 409:
            raise ControllerError(
                f"mastership of {self.where} is held by another client ({resp.error_text()}); close RobotStudio, "
                "the FlexPendant program editor or other RWS clients and try again."
            )
        if request and resp.status == 403:
            raise ControllerError(
                f"mastership of {self.where} was refused ({resp.error_text()}); in manual mode grant remote access "
                "(RMMP) on the FlexPendant, otherwise another client holds it."
            )

    def load_module(self, task: str, name: str) -> None:
        path, q = self._action(f"/rw/rapid/tasks/{task}", "loadmod")
        form = {"modulepath": f"{HOME}/{name}", "replace": "true"}
        self.call(f"loading module {name} into {task}", "POST", path, query=q, form=form)

    def load_program(self, task: str, name: str) -> None:
        path, q = self._action(f"/rw/rapid/tasks/{task}/program", "loadprog")
        form = {"progpath": f"{HOME}/{name}", "loadmode": "replace"}
        self.call(f"loading program {name} into {task}", "POST", path, query=q, form=form)

    def reset_pp(self) -> None:
        path, q = self._action("/rw/rapid/execution", "resetpp")
        self.call("resetting the program pointer", "POST", path, query=q, form={})

    def start(self) -> None:
        path, q = self._action("/rw/rapid/execution", "start")
        if self.version == 2:
            q["mastership"] = "implicit"
        # Not retried: after a drop the state is unknown, so the caller polls instead of re-sending. A fresh
        # connection first, so that an idle keep-alive connection the controller closed cannot eat the request.
        self.drop()
        self.call("starting RAPID execution", "POST", path, query=q, form=dict(START_FORM), retry=False)

    def logout(self) -> None:
        with self.opts.deadline.cleanup():
            try:
                self.request("GET", "/logout")
            except Exception:
                pass
        self.drop()


def upload(target: Target, items: list[Payload], opts: Options, password: str) -> UploadResult:
    """Send RAPID files to an ABB controller over RWS; see the module docstring."""
    version = 2 if target.scheme == "rws2" else 1
    task = target.options.get("task", "T_ROB1")
    load = target.options.get("load", "1") == "1"
    modules = [it for it in items if it.path.suffix.lower() in MODULE_SUFFIXES]
    programs = [it for it in items if it.path.suffix.lower() in PROGRAM_SUFFIXES]
    if opts.start and not load:
        raise InputError("load=0 in the controller URL and --start contradict each other: a start needs loaded code.")
    if opts.start and not (modules or programs):
        raise InputError("nothing to start: none of the files is a RAPID module (.mod/.modx/.sys) or program (.pgf).")
    result = UploadResult(url=target.display(), dry_run=opts.dry_run)
    act = (lambda p, a: f"{p}/{a}") if version == 2 else (lambda p, a: f"{p}?action={a}")

    if opts.dry_run:
        scheme = "https" if version == 2 else "http"
        auth = "Basic" if version == 2 else "Digest"
        opts.log(
            f"[dry-run] {scheme}://{target.host}:{target.port or (443 if version == 2 else 80)} as "
            f"{target.user!r} ({auth} authentication)"
        )
        opts.log("[dry-run] GET /rw/panel/opmode")
        if opts.start:
            opts.log("[dry-run] check AUTO mode, motors on, RAPID stopped")
        for it in items:
            opts.log(f"[dry-run] PUT /fileservice/{HOME}/{temp_name(it.name)} <- {it.describe()}")
            opts.log(f"[dry-run] rename to {HOME}/{it.name}, check its size in GET /fileservice/{HOME}/")
            result.files.append(RemoteFile(it.path, f"{HOME}/{it.name}", len(it.data)))
        if load and (modules or programs):
            domain = "edit" if version == 2 else "rapid"
            opts.log(f"[dry-run] POST {act('/rw/mastership/' + domain, 'request')}")
            for it in modules:
                opts.log(f"[dry-run] POST {act('/rw/rapid/tasks/' + task, 'loadmod')} modulepath={HOME}/{it.name}")
            for it in programs:
                opts.log(f"[dry-run] POST {act('/rw/rapid/tasks/' + task + '/program', 'loadprog')} progpath={HOME}/{it.name}")
            if opts.start:
                opts.log(f"[dry-run] POST {act('/rw/rapid/execution', 'resetpp')}")
            opts.log(f"[dry-run] POST {act('/rw/mastership/' + domain, 'release')}")
        if opts.start:
            opts.log(f"[dry-run] POST {act('/rw/rapid/execution', 'start')}, then poll GET /rw/rapid/execution")
        opts.log("[dry-run] GET /logout")
        return result

    api = RwsClient(target, password, opts)
    try:
        mode = api.opmode()
        opts.log(f"RWS {api.where}: logged in as {api.user!r}, operating mode {mode}")
        if opts.start:
            if mode != "AUTO":
                raise ControllerError(f"{api.where} is in {mode} mode; a remote start needs AUTO mode.")
            ctrl = api.ctrlstate()
            if ctrl != "motoron":
                raise ControllerError(f"{api.where} motors are not on (controller state {ctrl}); switch them on first.")
            if api.execution_state() == "running":
                raise ControllerError(f"RAPID is running on {api.where}; stop it before uploading.")
        for it in items:
            try:
                rf = api.put_file(it)
            except ControllerError as exc:
                cause = exc.__cause__
                if isinstance(cause, Exception) and is_connection_error(cause):
                    raise ControllerError(
                        f"the connection to {api.where} dropped while sending {it.name} ({describe_error(cause)}); "
                        f"{it.name} was not written under its final name."
                    ) from cause
                raise
            opts.log(f"sent {it.describe()} to {HOME}/{it.name}; size in the listing matches")
            result.files.append(rf)
        if load and (modules or programs):
            api.mastership(True)
            try:
                for it in modules:
                    api.load_module(task, it.name)
                    opts.log(f"loaded module {it.name} into {task}")
                for it in programs:
                    api.load_program(task, it.name)
                    opts.log(f"loaded program {it.name} into {task}")
                if opts.start:
                    api.reset_pp()
            finally:
                with opts.deadline.cleanup():
                    try:
                        api.mastership(False)
                    except Exception as exc:  # the original error, if any, matters more
                        opts.log(f"could not release mastership of {api.where}: {exc}")
        if opts.start:
            _start_and_watch(api, opts, result)
    finally:
        api.logout()
    return result


def _start_and_watch(api: RwsClient, opts: Options, result: UploadResult) -> None:
    unanswered = False
    try:
        api.start()
    except ControllerError:
        raise
    except Exception as exc:
        if not is_connection_error(exc):
            raise
        opts.log(f"the start request to {api.where} got no answer ({describe_error(exc)}); polling the state")
        unanswered = True
    state = _poll(api, opts, "running", "stopped")
    if state != "running":
        said = "got no answer to the start request" if unanswered else "accepted the start request"
        raise ControllerError(
            f"{api.where} {said} but RAPID execution is still {state!r} when the {opts.timeout:g} s timeout ran out "
            "(see the controller's event log: motors off, program pointer, RAPID error)."
        )
    result.started = True
    result.state = "running"
    opts.log(f"RWS {api.where}: RAPID running")
    if opts.wait:
        opts.deadline.restart(opts.wait)
        if _poll(api, opts, "stopped", "running") == "stopped":
            result.state = "finished"
            opts.log(f"RWS {api.where}: RAPID stopped (program finished)")
            return
        opts.log(f"RWS {api.where}: RAPID still running after {opts.wait:g} s")


def _poll(api: RwsClient, opts: Options, until: str, state: str) -> str:
    """Poll the RAPID execution state until it is ``until`` or the deadline runs out; the last
    state read (``state`` when none could be read)."""
    while not opts.deadline.expired:
        try:
            state = api.execution_state()
        except ControllerError:
            if opts.deadline.expired:
                break
            raise
        if state == until:
            break
        time.sleep(min(POLL_PERIOD, max(opts.deadline.left(), 0.0)))
    return state
