"""ABB RWS transport against the RWS 1.0 (HTTP, Digest) and 2.0 (HTTPS, Basic) stand-ins."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from robsim.controller import upload
from robsim.controller.rws import temp_name
from robsim.errors import ControllerError, InputError
from servers.certs import self_signed
from servers.rws_server import RwsServer

PASSWORD = "robotics"
MODULE = b"""%%%
  VERSION:1
  LANGUAGE:ENGLISH
%%%
MODULE WeldDemo
  CONST robtarget p10 := [[600,0,400],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];
  PROC main()
    MoveJ p10, v100, fine, tool0;
  ENDPROC
ENDMODULE
"""


@pytest.fixture(scope="module")
def cert(tmp_path_factory) -> tuple[Path, Path]:
    made = self_signed(tmp_path_factory.mktemp("tls"))
    if made is None:
        pytest.skip("neither the cryptography package nor the openssl CLI is available to make a test certificate")
    return made


@pytest.fixture(params=[1, 2], ids=["rws1", "rws2"])
def rws(request):
    if request.param == 2:
        cert = request.getfixturevalue("cert")
        srv = RwsServer(2, certfile=str(cert[0]), keyfile=str(cert[1]))
    else:
        srv = RwsServer(1)
    with srv:
        yield srv


def _module(tmp_path: Path) -> Path:
    # the %%% header is not RAPID; the stand-in checks the first RAPID line, so keep a plain module too
    p = tmp_path / "WeldDemo.mod"
    p.write_bytes(MODULE.split(b"%%%\n", 2)[2])
    return p


def _kw(**extra):
    kw = dict(password=PASSWORD, timeout=10.0, backoff=0.01, log=lambda line: None)  # the whole upload
    kw.update(extra)
    return kw


def test_upload_load_start_and_finish(rws: RwsServer, tmp_path: Path) -> None:
    mod = _module(tmp_path)
    extra = tmp_path / "weld.cfg"
    extra.write_bytes(os.urandom(20_000))
    lines: list[str] = []
    res = upload([mod, extra], rws.url(), start=True, yes=True, wait=3.0, **_kw(log=lines.append))
    st = rws.state
    assert st.home == {"WeldDemo.mod": mod.read_bytes(), "weld.cfg": extra.read_bytes()}
    assert st.modules["T_ROB1"] == ["BASE", "user", "WeldDemo"]
    assert res.started and res.state == "finished"
    assert [f.remote for f in res.files] == ["$HOME/WeldDemo.mod", "$HOME/weld.cfg"]
    assert all(f.verified for f in res.files)
    assert not st.mastership_mine  # released
    paths = [p for _m, p in st.requests]
    if rws.version == 1:
        assert any(p.startswith("/rw/mastership/rapid?action=request") for p in paths)
        assert any(p.startswith("/rw/rapid/tasks/T_ROB1?action=loadmod") for p in paths)
        assert any(p.startswith("/rw/rapid/execution?action=start") for p in paths)
        # one Digest handshake, then the session cookie
        digests = [h for h in st.auth_headers if h.startswith("Digest ")]
        assert len(digests) == 1
    else:
        assert "/rw/mastership/edit/request" in paths
        assert "/rw/rapid/tasks/T_ROB1/loadmod" in paths
        assert "/rw/rapid/execution/start?mastership=implicit" in paths
        assert any("certificate is not verified" in line for line in lines)
    assert paths[-1].split("?")[0] == "/logout"
    assert not any(PASSWORD in line for line in lines)


def test_upload_only_without_start(rws: RwsServer, tmp_path: Path) -> None:
    mod = _module(tmp_path)
    res = upload([mod], rws.url(), **_kw())
    assert not res.started and rws.state.starts == 0
    assert rws.state.modules["T_ROB1"][-1] == "WeldDemo"
    res = upload([mod], rws.url(query="load=0"), **_kw())
    assert rws.state.home["WeldDemo.mod"] == mod.read_bytes()


def test_wrong_credentials(rws: RwsServer, tmp_path: Path) -> None:
    with pytest.raises(ControllerError, match=r"rejected the credentials of user 'Default User' \(HTTP 401\)") as ei:
        upload([_module(tmp_path)], rws.url(), **_kw(password="not-the-password"))
    assert "not-the-password" not in str(ei.value)
    assert rws.state.home == {}
    assert not any(m == "PUT" for m, _p in rws.state.requests)


def test_mastership_held(rws: RwsServer, tmp_path: Path) -> None:
    rws.state.mastership_held = True
    with pytest.raises(ControllerError, match="mastership of 127.0.0.1:\\d+ is held by another client"):
        upload([_module(tmp_path)], rws.url(), start=True, yes=True, **_kw())
    assert rws.state.starts == 0 and "WeldDemo" not in rws.state.modules["T_ROB1"]


def test_module_not_found_and_syntax_error(rws: RwsServer, tmp_path: Path) -> None:
    bad = tmp_path / "Broken.mod"
    bad.write_bytes(b"PROC main()\nENDPROC\n")
    with pytest.raises(
        ControllerError,
        match=r"loading module Broken\.mod into T_ROB1 was refused by .*HTTP 400 "
        r"Syntax error in Broken\.mod",
    ):
        upload([bad], rws.url(), **_kw())
    assert not rws.state.mastership_mine
    with pytest.raises(ControllerError, match=r"HTTP 400 task T_ROB9 not found"):
        upload([_module(tmp_path)], rws.url(query="task=T_ROB9"), **_kw())


def test_load_of_a_missing_file_reported(rws: RwsServer) -> None:
    from robsim.controller import parse_url
    from robsim.controller.common import Options
    from robsim.controller.rws import RwsClient

    api = RwsClient(parse_url(rws.url()), PASSWORD, Options(timeout=10.0, backoff=0.01, log=lambda line: None))
    try:
        api.mastership(True)
        with pytest.raises(
            ControllerError,
            match=r"loading module Nope\.mod into T_ROB1 was refused .*HTTP 400 "
            r"File not found: \$HOME/Nope\.mod",
        ):
            api.load_module("T_ROB1", "Nope.mod")
        api.mastership(False)
        assert api.execution_state() == "stopped" and api.opmode() == "AUTO" and api.ctrlstate() == "motoron"
    finally:
        api.logout()


def test_not_in_auto_mode(rws: RwsServer, tmp_path: Path) -> None:
    rws.state.opmode = "MANR"
    with pytest.raises(ControllerError, match="is in MANR mode; a remote start needs AUTO mode"):
        upload([_module(tmp_path)], rws.url(), start=True, yes=True, **_kw())
    assert rws.state.home == {}  # checked before anything changed


def test_motors_off(rws: RwsServer, tmp_path: Path) -> None:
    rws.state.ctrlstate = "motoroff"
    with pytest.raises(ControllerError, match=r"motors are not on \(controller state motoroff\)"):
        upload([_module(tmp_path)], rws.url(), start=True, yes=True, **_kw())


def test_start_accepted_but_not_running(rws: RwsServer, tmp_path: Path) -> None:
    rws.state.start_silently_fails = True
    with pytest.raises(ControllerError, match="accepted the start request but RAPID execution is still 'stopped'"):
        upload([_module(tmp_path)], rws.url(), start=True, yes=True, **_kw(timeout=3.0))
    assert rws.state.starts == 1  # the start itself is never re-sent


def test_lost_start_answer_is_not_resent(rws: RwsServer, tmp_path: Path) -> None:
    rws.state.drop_start_answer = True
    rws.state.run_time = 2.0
    lines: list[str] = []
    res = upload([_module(tmp_path)], rws.url(), start=True, yes=True, **_kw(log=lines.append))
    assert res.started and res.state == "running"
    assert rws.state.starts == 1
    assert any("got no answer" in line and "polling the state" in line for line in lines)


def test_drop_mid_upload_retried(rws: RwsServer, tmp_path: Path) -> None:
    big = tmp_path / "Big.mod"
    big.write_bytes(
        b"MODULE Big\n" + b"".join(b"  ! %07d padding line for a long module\n" % i for i in range(40_000)) + b"ENDMODULE\n"
    )
    rws.state.drop_upload_after = 100_000
    rws.state.drops_left = 1
    lines: list[str] = []
    res = upload([big], rws.url(), **_kw(log=lines.append))
    assert rws.state.home["Big.mod"] == big.read_bytes()
    assert temp_name("Big.mod") not in rws.state.home
    assert res.files[0].verified
    assert any("retrying" in line for line in lines)


def test_drop_mid_upload_reported(rws: RwsServer, tmp_path: Path) -> None:
    big = tmp_path / "Big.mod"
    big.write_bytes(b"MODULE Big\n" + b"  ! padding\n" * 200_000 + b"ENDMODULE\n")
    rws.state.drop_upload_after = 100_000
    rws.state.drops_left = 100
    with pytest.raises(ControllerError, match=r"dropped while sending Big\.mod .*not written under its final name"):
        upload([big], rws.url(), **_kw(retries=2))
    assert rws.state.drops_left == 97
    assert "Big.mod" not in rws.state.home  # only the partial temporary file exists
    assert len(rws.state.home[temp_name("Big.mod")]) == 100_000


def test_dry_run_sends_nothing(rws: RwsServer, tmp_path: Path) -> None:
    lines: list[str] = []
    res = upload([_module(tmp_path)], rws.url(), dry_run=True, start=True, log=lines.append)
    assert res.dry_run and rws.state.requests == []
    text = "\n".join(lines)
    assert "PUT /fileservice/$HOME/robsim-part-WeldDemo.mod <- WeldDemo.mod (" in text
    if rws.version == 1:
        assert "POST /rw/rapid/tasks/T_ROB1?action=loadmod modulepath=$HOME/WeldDemo.mod" in text
    else:
        assert "POST /rw/rapid/tasks/T_ROB1/loadmod modulepath=$HOME/WeldDemo.mod" in text


def test_start_needs_confirmation(rws: RwsServer, tmp_path: Path) -> None:
    with pytest.raises(InputError, match="refusing to start motion without confirmation"):
        upload([_module(tmp_path)], rws.url(), start=True, **_kw())
    assert rws.state.requests == []


def test_rws2_verified_certificate(cert, tmp_path: Path) -> None:
    with RwsServer(2, certfile=str(cert[0]), keyfile=str(cert[1])) as srv:
        lines: list[str] = []
        res = upload([_module(tmp_path)], srv.url(query=f"cafile={cert[0]}"), **_kw(log=lines.append))
        assert res.files[0].verified
        assert not any("not verified" in line for line in lines)
        other = self_signed(tmp_path)
        assert other is not None
        with pytest.raises(ControllerError, match="certificate of 127.0.0.1:\\d+ could not be verified"):
            upload([_module(tmp_path)], srv.url(query=f"cafile={other[0]}"), **_kw())


def test_rws1_url_against_rws2_server(cert, tmp_path: Path) -> None:
    with RwsServer(2, certfile=str(cert[0]), keyfile=str(cert[1])) as srv:
        url = f"rws://Default%20User@127.0.0.1:{srv.port}"
        with pytest.raises(ControllerError):
            upload([_module(tmp_path)], url, **_kw(retries=0))
