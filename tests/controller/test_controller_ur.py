"""UR transport against the protocol stand-in in tests/servers/ur_server.py."""

from __future__ import annotations

import struct
from pathlib import Path

import pytest

from robsim.controller import upload
from robsim.controller.common import Payload
from robsim.controller.ur import (
    DashboardClient,
    PrimaryMonitor,
    RuntimeException,
    VersionMessage,
    parse_robot_message,
    parse_robot_mode_data,
    parse_robot_state,
    prepare_script,
)
from robsim.errors import ControllerError, InputError
from servers.ur_server import URSimulator, robot_state_message, runtime_exception_message, version_message

SCRIPT = """def weld1():
  set_tcp(p[0.0, 0.0, 0.15, 0.0, 0.0, 0.0])
  movej([0.0, -1.57, 1.57, -1.57, -1.57, 0.0], a=1.2, v=0.25)
  movel(p[0.5, 0.1, 0.3, 3.1416, 0.0, 0.0], a=0.5, v=0.1)
end"""


@pytest.fixture
def sim():
    with URSimulator() as s:
        yield s


@pytest.fixture
def script(tmp_path: Path) -> Path:
    p = tmp_path / "weld1.script"
    p.write_text(SCRIPT)
    return p


def _kw(**extra):
    kw = dict(timeout=10.0, backoff=0.01, log=lambda line: None)  # the whole upload; the flows take well under 1 s
    kw.update(extra)
    return kw


def test_send_and_run_to_the_end(sim: URSimulator, script: Path) -> None:
    lines: list[str] = []
    res = upload([script], sim.url, start=True, yes=True, wait=3.0, **_kw(log=lines.append))
    assert res.started and res.state == "finished"
    assert sim.state.scripts == [SCRIPT + "\n"]  # trailing newline added, text unchanged
    assert res.files[0].size == len(SCRIPT) + 1 and res.files[0].verified
    assert sim.state.dashboard_log == ["PolyscopeVersion", "is in remote control", "robotmode", "programState"]
    assert any("PolyScope 5.11.1.108318, robot mode RUNNING" in line for line in lines)
    assert "UR 127.0.0.1: program finished" in lines


def test_return_while_running_without_wait(sim: URSimulator, script: Path) -> None:
    sim.state.run_time = 5.0
    res = upload([script], sim.url, start=True, yes=True, **_kw())
    assert res.started and res.state == "running"


def test_not_in_remote_control(sim: URSimulator, script: Path) -> None:
    sim.state.remote_control = False
    with pytest.raises(ControllerError, match="is in Local Control; switch it to Remote Control"):
        upload([script], sim.url, start=True, yes=True, **_kw())
    assert sim.state.scripts == []


def test_robot_powered_off(sim: URSimulator, script: Path) -> None:
    sim.state.robot_mode = "POWER_OFF"
    with pytest.raises(ControllerError, match="robot mode is POWER_OFF; power it on"):
        upload([script], sim.url, start=True, yes=True, **_kw())
    assert sim.state.scripts == []


def test_program_already_playing(sim: URSimulator, script: Path) -> None:
    sim.state.run_time = 5.0
    with DashboardClient("127.0.0.1", sim.port("dashboard"), timeout=2) as dash:
        dash.load("/programs/weld.urp")
        dash.play()
    with pytest.raises(ControllerError, match=r"is busy: program weld\.urp is PLAYING; stop it first"):
        upload([script], sim.url, start=True, yes=True, **_kw())


def test_runtime_exception_reported(sim: URSimulator, script: Path) -> None:
    sim.state.runtime_error = (3, 5, "movej: target out of reach")
    with pytest.raises(ControllerError, match="runtime error at line 3, column 5: movej: target out of reach"):
        upload([script], sim.url, start=True, yes=True, **_kw())


def test_program_that_never_starts(sim: URSimulator, tmp_path: Path) -> None:
    sim.state.runtime_error = None
    p = tmp_path / "bad.script"
    # nested defs with no top-level wrapper: RobSim wraps it; the stand-in then runs it. A script the
    # controller ignores is simulated by switching the mode after the dashboard check.
    p.write_text(SCRIPT)
    original = sim.dashboard_reply

    def reply(line: str) -> str:
        out = original(line)
        if line == "programState":
            sim.state.remote_control = False  # the operator takes local control meanwhile
        return out

    sim.dashboard_reply = reply  # type: ignore[method-assign]
    with pytest.raises(ControllerError, match=r"did not start bad\.script within the 0\.5 s timeout"):
        upload([p], sim.url, start=True, yes=True, **_kw(timeout=0.5))


def test_drop_while_sending_is_reported(sim: URSimulator, tmp_path: Path) -> None:
    sim.state.drop_script_after = 10_000
    p = tmp_path / "long.script"
    body = "\n".join(f"  movel(p[0.5, {i * 1e-4:.4f}, 0.3, 3.1416, 0.0, 0.0], a=0.5, v=0.1)" for i in range(200_000))
    p.write_text(f"def long_path():\n{body}\nend\n")
    with pytest.raises(ControllerError, match=r"dropped while sending long\.script \(\d+ of \d+ bytes sent") as ei:
        upload([p], sim.url, start=True, yes=True, **_kw())
    sent, total = map(int, __import__("re").search(r"\((\d+) of (\d+) bytes", str(ei.value)).groups())
    assert 10_000 <= sent < total
    assert not sim.state.running


def test_start_required_and_dry_run(sim: URSimulator, script: Path) -> None:
    with pytest.raises(InputError, match="runs a script the moment it is sent; add --start"):
        upload([script], sim.url, **_kw())
    lines: list[str] = []
    res = upload([script], sim.url, dry_run=True, log=lines.append)
    assert res.dry_run and not res.started
    assert sim.state.dashboard_log == [] and sim.state.scripts == []
    assert any(f"to 127.0.0.1:{sim.port('secondary')}; it runs at once" in line for line in lines)


def test_confirmation(sim: URSimulator, script: Path) -> None:
    # pytest's stdin is not a terminal: without --yes the start is refused before anything is sent
    with pytest.raises(InputError, match="refusing to start motion without confirmation.*pass --yes"):
        upload([script], sim.url, start=True, **_kw())
    assert sim.state.scripts == []
    asked: list[str] = []

    def say_no(q: str) -> bool:
        asked.append(q)
        return False

    with pytest.raises(ControllerError, match="start not confirmed"):
        upload([script], sim.url, start=True, confirm=say_no, **_kw())
    assert asked and "The robot may move" in asked[0]
    assert sim.state.scripts == []
    res = upload([script], sim.url, start=True, confirm=lambda q: True, **_kw())
    assert res.started


def test_one_script_only(sim: URSimulator, script: Path, tmp_path: Path) -> None:
    other = tmp_path / "b.script"
    other.write_text(SCRIPT)
    with pytest.raises(InputError, match="one URScript program at a time; got 2 files"):
        upload([script, other], sim.url, start=True, yes=True)
    urp = tmp_path / "weld.urp"
    urp.write_bytes(b"\x1f\x8b")
    with pytest.raises(InputError, match=r"weld\.urp is a PolyScope \.urp"):
        upload([urp], sim.url, start=True, yes=True)


def test_dashboard_replies(sim: URSimulator) -> None:
    with DashboardClient("127.0.0.1", sim.port("dashboard"), timeout=2) as dash:
        assert dash.banner == "Connected: Universal Robots Dashboard Server"
        assert dash.polyscope_version() == "5.11.1.108318"
        assert dash.is_in_remote_control() is True
        assert dash.robot_mode() == "RUNNING"
        assert dash.program_state() == ("STOPPED", "<unnamed>")
        with pytest.raises(
            ControllerError,
            match=r"'load /programs/nope\.urp' failed: 'File not found: "
            r"/programs/nope\.urp'; the program is not on the robot",
        ):
            dash.load("/programs/nope.urp")
        with pytest.raises(ControllerError, match=r"'play' failed: 'Failed to execute: play'"):
            dash.play()
        assert dash.load("/programs/weld.urp") == "/programs/weld.urp"
        dash.play()
        assert dash.running() is True
        assert dash.program_state() == ("PLAYING", "weld.urp")
        dash.stop()
        assert dash.running() is False
        sim.state.remote_control = False
        assert dash.is_in_remote_control() is False
        with pytest.raises(ControllerError, match="Command is not allowed in Local Control.*switch it to Remote Control"):
            dash.play()
    sim.state.polyscope = "3.15.7.106331"  # CB3: no remote-control query
    with DashboardClient("127.0.0.1", sim.port("dashboard"), timeout=2) as dash:
        assert dash.is_in_remote_control() is None


def test_not_a_dashboard(sim: URSimulator) -> None:
    with pytest.raises(ControllerError, match="is not a UR dashboard server"):
        DashboardClient("127.0.0.1", sim.port("primary"), timeout=2)


def test_primary_monitor_reads_state_and_version(sim: URSimulator) -> None:
    mon = PrimaryMonitor("127.0.0.1", sim.port("primary"), timeout=2)
    try:
        mode = mon.wait_state(2)
        assert mon.version == VersionMessage("URControl", 5, 11, 1, 1)
        assert mode.robot_mode_name == "RUNNING" and mode.is_robot_power_on and not mode.is_program_running
        sim.state.run_time = 0.3
        with DashboardClient("127.0.0.1", sim.port("dashboard"), timeout=2) as dash:
            dash.load("/programs/weld.urp")
            dash.play()
        assert mon.wait_running(True, 1.0)
        assert mon.wait_running(False, 2.0)
    finally:
        mon.close()


def test_packet_codecs() -> None:
    from servers.ur_server import URState

    st = URState(robot_mode="IDLE")
    msg = robot_state_message(st)
    size, mtype = struct.unpack_from(">iB", msg)
    assert size == len(msg) and mtype == 16
    packages = parse_robot_state(msg[5:])
    assert sorted(packages) == [0, 1]
    assert len(packages[1]) == 6 * 41
    mode = parse_robot_mode_data(packages[0])
    assert mode.robot_mode == 5 and mode.robot_mode_name == "IDLE" and mode.speed_scaling == 1.0
    rex = parse_robot_message(runtime_exception_message(7, 2, "socket_open failed")[5:])
    assert rex == RuntimeException(7, 2, "socket_open failed")
    assert parse_robot_message(version_message("URControl", 3, 15, 7, 9)[5:]) == VersionMessage("URControl", 3, 15, 7, 9)
    with pytest.raises(ControllerError, match="malformed robot state sub-package"):
        parse_robot_state(struct.pack(">iB", 99, 0) + b"\x00" * 10)


def test_prepare_script_wraps_loose_statements(tmp_path: Path) -> None:
    loose = Payload(tmp_path / "a.script", b"movej([0,0,0,0,0,0])\r\nsleep(1)")
    assert prepare_script(loose) == b"def robsim_program():\n  movej([0,0,0,0,0,0])\n  sleep(1)\nend\n"
    prog = Payload(tmp_path / "b.script", SCRIPT.encode())
    assert prepare_script(prog) == (SCRIPT + "\n").encode()
    with pytest.raises(InputError, match="not URScript text"):
        prepare_script(Payload(tmp_path / "c.script", b"\xff\xfe\x00"))
