"""FTP transport against a real pyftpdlib server on 127.0.0.1."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from robsim.controller import upload
from robsim.controller.ftp import temp_name
from robsim.errors import ControllerError, InputError
from servers.ftp_server import FtpServer

PASSWORD = "correct-pw"


def _files(tmp_path: Path) -> list[Path]:
    src = tmp_path / "src"
    src.mkdir()
    ls = src / "WELD1.LS"
    # CR/LF and a NUL byte: an ASCII-mode transfer would change these, a binary one must not.
    ls.write_bytes(b"/PROG  WELD1\r\n/ATTR\r\nOWNER = MNEDITOR;\r\n/MN\r\n   1:J P[1] 100% FINE ;\r\n/END\r\n\x00\xff")
    big = src / "big.bin"
    big.write_bytes(os.urandom(300_000))
    return [ls, big]


@pytest.fixture
def server(tmp_path: Path):
    root = tmp_path / "root"
    (root / "MD").mkdir(parents=True)
    with FtpServer(root, password=PASSWORD) as srv:
        yield srv


def _quiet(lines: list[str]):
    return lines.append


@pytest.mark.parametrize("mode", ["passive", "active"])
def test_upload_byte_identical_and_listed(server: FtpServer, tmp_path: Path, mode: str) -> None:
    files = _files(tmp_path)
    lines: list[str] = []
    res = upload(files, server.url(path="MD", query=f"mode={mode}"), password=PASSWORD, log=lines.append, timeout=10)
    for f in files:
        assert (server.root / "MD" / f.name).read_bytes() == f.read_bytes()
        assert not (server.root / "MD" / temp_name(f.name)).exists()
    assert [rf.size for rf in res.files] == [f.stat().st_size for f in files]
    assert all(rf.verified for rf in res.files)
    assert [rf.remote for rf in res.files] == ["MD/WELD1.LS", "MD/big.bin"]
    assert not res.started and res.state is None
    # listing back through an independent client
    import ftplib

    with ftplib.FTP() as ftp:
        ftp.connect("127.0.0.1", server.port, timeout=10)
        ftp.login("robot", PASSWORD)
        ftp.cwd("MD")
        names = sorted(ftp.nlst())
        ftp.voidcmd("TYPE I")
        sizes = {n: ftp.size(n) for n in names}
    assert names == ["WELD1.LS", "big.bin"]
    assert sizes == {f.name: f.stat().st_size for f in files}
    assert not any(PASSWORD in line for line in lines)


def test_overwrite_existing_file(server: FtpServer, tmp_path: Path) -> None:
    (server.root / "MD" / "WELD1.LS").write_bytes(b"old content that is longer than the new one" * 10)
    files = _files(tmp_path)[:1]
    upload(files, server.url(path="MD"), password=PASSWORD, log=_quiet([]), timeout=10)
    assert (server.root / "MD" / "WELD1.LS").read_bytes() == files[0].read_bytes()


def test_server_without_rename_falls_back_to_direct_store(server: FtpServer, tmp_path: Path) -> None:
    server.state.no_rename = True
    files = _files(tmp_path)[:1]
    lines: list[str] = []
    res = upload(files, server.url(path="MD"), password=PASSWORD, log=lines.append, timeout=10)
    assert (server.root / "MD" / "WELD1.LS").read_bytes() == files[0].read_bytes()
    assert not (server.root / "MD" / temp_name("WELD1.LS")).exists()
    assert res.files[0].verified
    assert any("no rename" in line for line in lines)


def test_size_checked_from_listing_without_size_command(server: FtpServer, tmp_path: Path) -> None:
    server.state.no_size = True
    files = _files(tmp_path)
    lines: list[str] = []
    res = upload(files, server.url(path="MD"), password=PASSWORD, log=lines.append, timeout=10)
    assert all(rf.verified for rf in res.files)
    assert sum("size on the server matches" in line for line in lines) == 2


def test_refused_login(server: FtpServer, tmp_path: Path) -> None:
    with pytest.raises(ControllerError, match=r"FTP login as 'robot' .* refused: 530") as ei:
        upload(_files(tmp_path), server.url(path="MD"), password="wrong-secret", log=_quiet([]), timeout=10)
    assert "wrong-secret" not in str(ei.value)
    assert os.listdir(server.root / "MD") == []


def test_missing_directory(server: FtpServer, tmp_path: Path) -> None:
    with pytest.raises(ControllerError, match=r"FTP directory 'UD1' .* not usable: 550"):
        upload(_files(tmp_path), server.url(path="UD1"), password=PASSWORD, log=_quiet([]), timeout=10)


def test_full_disk_enospc(server: FtpServer, tmp_path: Path) -> None:
    server.state.disk_limit = 100_000
    files = _files(tmp_path)
    with pytest.raises(ControllerError, match=r"refused big\.bin: 452 No space left on device.*disk is full") as ei:
        upload(files, server.url(path="MD"), password=PASSWORD, log=_quiet([]), timeout=10, backoff=0.01)
    assert "attempt" not in str(ei.value)  # a rejection is not retried
    # the small file made it, the big one left nothing behind
    assert (server.root / "MD" / "WELD1.LS").read_bytes() == files[0].read_bytes()
    assert sorted(os.listdir(server.root / "MD")) == ["WELD1.LS"]


def test_full_disk_452(server: FtpServer, tmp_path: Path) -> None:
    server.state.reply_452 = True
    with pytest.raises(ControllerError, match=r"refused WELD1\.LS: 452 Insufficient storage space.*disk is full"):
        upload(_files(tmp_path), server.url(path="MD"), password=PASSWORD, log=_quiet([]), timeout=10, backoff=0.01)
    assert server.state.stors == 1  # not retried
    assert os.listdir(server.root / "MD") == []


def test_drop_mid_upload_is_retried(server: FtpServer, tmp_path: Path) -> None:
    server.state.drop_after = 50_000
    server.state.drops_left = 1
    files = _files(tmp_path)
    lines: list[str] = []
    res = upload(files, server.url(path="MD"), password=PASSWORD, log=lines.append, timeout=10, backoff=0.01)
    assert (server.root / "MD" / "big.bin").read_bytes() == files[1].read_bytes()
    assert sorted(os.listdir(server.root / "MD")) == ["WELD1.LS", "big.bin"]
    assert any("retrying" in line for line in lines)
    assert res.files[1].verified


def test_drop_mid_upload_reported(server: FtpServer, tmp_path: Path) -> None:
    server.state.drop_after = 50_000
    server.state.drops_left = 100
    files = _files(tmp_path)
    with pytest.raises(ControllerError, match=r"dropped while sending big\.bin .*not written under its final name"):
        upload(files, server.url(path="MD"), password=PASSWORD, log=_quiet([]), timeout=5, retries=2, backoff=0.01)
    assert server.state.drops_left == 100 - 3  # first try plus two retries
    assert sorted(os.listdir(server.root / "MD")) == ["WELD1.LS"]  # no half file, temp cleaned up


def test_dry_run_sends_nothing(server: FtpServer, tmp_path: Path) -> None:
    lines: list[str] = []
    res = upload(_files(tmp_path), server.url(path="MD"), dry_run=True, log=lines.append)
    assert res.dry_run and len(res.files) == 2
    assert os.listdir(server.root / "MD") == []
    assert server.state.stors == 0
    assert lines[0].startswith("[dry-run] connect to 127.0.0.1")
    assert "[dry-run] STOR .WELD1.LS.robsim-part <- WELD1.LS (" in "\n".join(lines)


def test_password_from_environment(server: FtpServer, tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("ROBSIM_PASSWORD", PASSWORD)
    res = upload(_files(tmp_path)[:1], server.url(path="MD"), log=_quiet([]), timeout=10)
    assert res.files[0].verified


def test_no_password_and_no_terminal(server: FtpServer, tmp_path: Path, monkeypatch) -> None:
    monkeypatch.delenv("ROBSIM_PASSWORD", raising=False)
    with pytest.raises(InputError, match="no password for robot@127.0.0.1: set ROBSIM_PASSWORD"):
        upload(_files(tmp_path)[:1], server.url(path="MD"), log=_quiet([]), timeout=10)


def test_ftp_cannot_start(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="ftp:// cannot start a program"):
        upload(_files(tmp_path), "ftp://robot@127.0.0.1/MD", start=True, yes=True)


def test_connection_refused_retried_then_reported(tmp_path: Path) -> None:
    import socket

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    lines: list[str] = []
    with pytest.raises(
        ControllerError, match=r"connecting to FTP server 127.0.0.1:\d+ failed: connection refused \(3 attempts\)"
    ):
        upload(
            _files(tmp_path),
            f"ftp://robot@127.0.0.1:{port}/MD",
            password="x",
            log=lines.append,
            retries=2,
            backoff=0.01,
            timeout=2,
        )
    assert sum("retrying" in line for line in lines) == 2
