"""Each transport declares its URL schemes and rules; parse_url and upload read the declarations."""

from __future__ import annotations

import pytest

from robsim.controller import parse_url, transports, upload
from robsim.errors import InputError


def test_the_transports_declare_their_schemes() -> None:
    found = {t.module.rpartition(".")[2]: t for t in transports()}
    assert [t.schemes for t in transports()] == [("ftp",), ("rws", "rws2"), ("ur",)]
    assert found["ftp"].folders and found["ftp"].anonymous == "anonymous@" and found["ftp"].cannot_start
    assert found["ur"].user == "forbidden" and not found["ur"].password and not found["ur"].cannot_start
    assert found["rws"].user == "required" and "cafile" in found["rws"].options_of("rws2")
    assert "cafile" not in found["rws"].options_of("rws")
    assert all(t.serves for t in transports())


def test_a_parsed_url_carries_its_transport() -> None:
    t = parse_url("rws2://admin@robot.local:8443?task=T_ROB2")
    assert t.transport is not None and t.transport.module == "robsim.controller.rws"
    assert parse_url("ftp://robot@10.0.0.1/MD:").transport.module == "robsim.controller.ftp"
    with pytest.raises(InputError, match="use one of ftp, rws, rws2, ur"):
        parse_url("sftp://robot@10.0.0.1/MD:")


def test_a_transport_that_cannot_start_says_why(tmp_path) -> None:
    f = tmp_path / "a.ls"
    f.write_text("/PROG A\n/END\n")
    with pytest.raises(InputError, match=r"^ftp:// cannot start a program \(FTP has no run command\)"):
        upload([f], "ftp://robot@127.0.0.1/MD:", start=True, dry_run=True)
