"""Bad input raises InputError naming the file or the value; nothing crashes the process."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import ezdxf
import numpy as np
import pytest

import robsim.cad
from _paths import ROOT
from robsim.errors import InputError

NIST = ROOT / "tests" / "data" / "nist"  # copies of the NIST parts, see tests/data/nist/SOURCES.txt
CTC01 = NIST / "nist_ctc_01_asme1_rd.stp"
DEMO = ROOT / "src" / "robsim" / "data" / "demo" / "cover.step"


def test_missing_empty_directory_and_unknown_type(tmp_path):
    with pytest.raises(InputError, match=r"nothere\.step does not exist"):
        robsim.cad.load(tmp_path / "nothere.step")
    (tmp_path / "empty.step").write_bytes(b"")
    with pytest.raises(InputError, match=r"empty\.step is empty"):
        robsim.cad.load(tmp_path / "empty.step")
    (tmp_path / "dir.stl").mkdir()
    with pytest.raises(InputError, match=r"dir\.stl is not a regular file \(it is a folder\)"):
        robsim.cad.load(tmp_path / "dir.stl")
    os.mkfifo(tmp_path / "pipe.step")  # reading a FIFO would block: it is refused before any read
    with pytest.raises(InputError, match=r"pipe\.step is not a regular file \(it is a FIFO\)"):
        robsim.cad.load(tmp_path / "pipe.step")
    (tmp_path / "part.stl").write_text("solid x\nendsolid x\n")
    with pytest.raises(InputError, match="unknown CAD reader option 'unit'"):
        robsim.cad.load(tmp_path / "part.stl", unit="mm")
    (tmp_path / "part.xyz").write_text("1 2 3")
    with pytest.raises(InputError, match=r"unknown extension '\.xyz'"):
        robsim.cad.load(tmp_path / "part.xyz")


def test_corrupt_and_truncated_step(tmp_path):
    text = CTC01.read_text(encoding="latin-1")
    lines = text.splitlines()
    cases = {
        "garbage.step": "ISO-10303-21;\nHEADER;\nthis is not step\n",
        "cut_bytes.stp": text[: len(text) // 3],
        "cut_lines.stp": "\n".join(lines[: len(lines) * 6 // 10]) + "\nENDSEC;\nEND-ISO-10303-21;\n",
        "no_data.stp": text[: text.index("DATA;") + 5] + "\nENDSEC;\nEND-ISO-10303-21;\n",
    }
    for name, body in cases.items():
        p = tmp_path / name
        p.write_text(body, encoding="latin-1")
        with pytest.raises(InputError, match=name.replace(".", r"\.")):
            robsim.cad.load(p)


def test_truncated_and_crashing_steps_do_not_crash_a_fresh_process(tmp_path):
    p = tmp_path / "half.stp"
    p.write_bytes(CTC01.read_bytes()[:120_000])
    # the repro: the kernel itself dies with SIGSEGV on this point (rc 139 before)
    q = tmp_path / "abc.step"
    q.write_text(DEMO.read_text(encoding="latin-1").replace("#25 = CARTESIAN_POINT('',(-170.,-150.,35.));",
                                                            "#25 = CARTESIAN_POINT('',(abc,def));"), encoding="latin-1")
    code = (
        "import sys, robsim.cad\n"
        "from robsim.errors import InputError\n"
        "for f in sys.argv[1:]:\n"
        "    for partial in (False, True):\n"
        "        try:\n            robsim.cad.load(f, allow_partial=partial)\n"
        "        except InputError as e:\n            print('INPUTERROR', e)\n"
    )
    r = subprocess.run([sys.executable, "-c", code, str(p), str(q)], capture_output=True, text=True, timeout=600,
                       env={"PYTHONPATH": str(ROOT / "src"), "PATH": "/usr/bin:/bin"})
    lines = r.stdout.splitlines()
    assert r.returncode == 0 and len(lines) == 4 and all(ln.startswith("INPUTERROR") for ln in lines), r
    assert "half.stp" in lines[0] and "line 37: entity #25 CARTESIAN_POINT is malformed" in lines[2]


def test_empty_and_broken_meshes(tmp_path):
    (tmp_path / "empty.stl").write_text("solid x\nendsolid x\n")
    with pytest.raises(InputError, match=r"empty\.stl: the mesh contains no triangles"):
        robsim.cad.load(tmp_path / "empty.stl")
    (tmp_path / "points.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\n")
    with pytest.raises(InputError, match=r"points\.obj"):
        robsim.cad.load(tmp_path / "points.obj")
    (tmp_path / "bad.glb").write_bytes(b"glTF\x02\x00\x00\x00garbage")
    with pytest.raises(InputError, match=r"bad\.glb"):
        robsim.cad.load(tmp_path / "bad.glb")
    with pytest.raises(InputError, match="units 'furlong'"):
        robsim.cad.load(tmp_path / "empty.stl", units="furlong")
    # a smooth closed mesh without sharp edges has nothing to follow
    import trimesh

    trimesh.creation.icosphere(subdivisions=3).export(tmp_path / "ball.stl")
    with pytest.raises(InputError, match="no feature or boundary edges"):
        robsim.cad.load(tmp_path / "ball.stl")
    ball = robsim.cad.load(tmp_path / "ball.stl", need_edges=False)  # a solid for collision only
    assert ball.edges == [] and len(ball.faces) == 1 and ball.mesh()[1].shape == (1280, 3)
    trimesh.creation.box().export(tmp_path / "box.stl")
    with pytest.raises(InputError, match="feature_angle"):
        robsim.cad.load(tmp_path / "box.stl", feature_angle=float("nan"))


def test_dxf_without_geometry_and_not_a_dxf(tmp_path):
    doc = ezdxf.new()
    doc.modelspace().add_text("no geometry here")
    doc.modelspace().add_point((1, 2))
    doc.saveas(tmp_path / "text.dxf")
    with pytest.raises(InputError, match=r"text\.dxf: the DXF file has no lines"):
        robsim.cad.load(tmp_path / "text.dxf")
    (tmp_path / "bad.dxf").write_text("not a dxf\n")
    with pytest.raises(InputError, match=r"bad\.dxf: not a readable DXF"):
        robsim.cad.load(tmp_path / "bad.dxf")
    # cut inside the header (found by tests/cli/test_cli_job_hostile.py): ezdxf raises StopIteration
    (tmp_path / "cut.dxf").write_bytes(b"  0\nSECTION\n  2\nHEADER\n  9\n$ACADVER\n  1\nAC1027\n  9")
    with pytest.raises(InputError, match=r"cut\.dxf: not a readable DXF file \(StopIteration\)"):
        robsim.cad.load(tmp_path / "cut.dxf")


def test_unknown_ids_empty_selection_and_bad_numbers():
    import robsim.path as rp

    wp = robsim.cad.load(NIST / "nist_ftc_11_asme1_rb.stp")
    with pytest.raises(InputError, match=r"unknown edge id 12 in nist_ftc_11_asme1_rb\.stp \(valid ids are 0 to 11\)"):
        wp.edge(12)
    with pytest.raises(InputError, match="unknown edge id -1"):
        rp.from_edges(wp, [-1])
    with pytest.raises(InputError, match="unknown face id 6"):
        wp.face(6)
    with pytest.raises(InputError, match="found no edges"):
        rp.select(wp, {"kind": "ellipse"})
    with pytest.raises(InputError, match="empty"):
        rp.from_selection(wp, [])
    for bad in (float("nan"), float("inf"), -1e-3, 0.0):
        with pytest.raises(InputError, match="tol"):
            rp.from_edges(wp, [0], tol=bad)
        with pytest.raises(InputError, match="chord_tol"):
            rp.from_edges(wp, [0], chord_tol=bad)
    with pytest.raises(InputError, match="deflection"):
        wp.mesh(deflection=float("nan"))
    with pytest.raises(InputError, match="step"):
        rp.sample_edges(wp, step=-1)
    assert np.isfinite(wp.bbox).all()


# ---- damaged STEP files: refused with the entity and its line, or read in part when allowed


def _damaged(tmp_path: Path, source: Path, old: str, new: str) -> Path:
    text = source.read_text(encoding="latin-1")
    assert text.count(old) == 1, old
    p = tmp_path / f"damaged_{source.name}"
    p.write_text(text.replace(old, new), encoding="latin-1")
    return p


def test_garbled_advanced_face_is_refused_unless_a_partial_model_is_allowed(tmp_path):
    from robsim.errors import DamagedFileError

    good = robsim.cad.load(DEMO)
    assert len(good.faces) == 27 and good.skipped == []
    p = _damaged(tmp_path, DEMO, "#553 = ADVANCED_FACE('',", "#553 = ADVANCED_FACE(#x,'',")
    with pytest.raises(DamagedFileError, match=r"line 641: entity #553 ADVANCED_FACE is malformed: '#x' is not a "
                                               r"number.*allow_partial=True") as exc:
        robsim.cad.load(p)
    assert len(exc.value.problems) == 1
    part = robsim.cad.load(p, allow_partial=True)
    assert len(part.faces) == 26 and len(part.edges) == 69  # the face is gone, so ids after it shift
    assert part.skipped[0].startswith("line 641: entity #553 ADVANCED_FACE is malformed")


def test_bare_words_in_a_point_never_crash_the_process(tmp_path):
    from robsim.cad import occ
    from robsim.errors import DamagedFileError

    # the kernel dies with SIGSEGV translating this point (rc 139 before RobSim read in a child)
    p = _damaged(tmp_path, DEMO, "#25 = CARTESIAN_POINT('',(-170.,-150.,35.));", "#25 = CARTESIAN_POINT('',(abc,def));")
    crash = occ._kernel_read(p, "step", None, translate_damaged=True)
    assert crash.error.startswith("the CAD kernel crashed (SIGSEGV)") and not crash.shape
    with pytest.raises(DamagedFileError, match=r"line 37: entity #25 CARTESIAN_POINT is malformed: 'abc' is not a"):
        robsim.cad.load(p)
    # allowed in part, the point is left out before the kernel sees it; its solid then fails
    with pytest.raises(DamagedFileError, match=r"#15 MANIFOLD_SOLID_BREP \(line 25\): .*nothing usable is left"):
        robsim.cad.load(p, allow_partial=True)


def test_damaged_nist_parts_name_the_entity_and_line(tmp_path):
    from robsim.errors import DamagedFileError

    ftc11 = NIST / "nist_ftc_11_asme1_rb.stp"
    assert len(robsim.cad.load(ftc11).faces) == 6
    cases = {
        # a parameter missing: well formed, but the kernel's parser rejects the instance
        ("#95=ADVANCED_FACE('',(#83,#94),#72,.F.);", "#95=ADVANCED_FACE('',(#83,#94),#72);"):
            r"#95 ADVANCED_FACE \(line 66\): Count of Parameters is not 4 for advanced_face",
        ("#95=ADVANCED_FACE('',(#83,#94),#72,.F.);", "#95=ADVANCED_FACE('',(#83,#94),#9999,.F.);"):
            r"line 66: entity #95 refers to #9999, which the file does not define",
        ("#68=CARTESIAN_POINT('',(0.0,0.0,-0.75));", "#68=CARTESIAN_POINT('',(0.0,0.0,-0.75);"):
            r"line 39: entity #68 CARTESIAN_POINT is malformed: its parentheses do not balance",
        ("#68=CARTESIAN_POINT('',(0.0,0.0,-0.75));", "#68=CARTESIAN_POINT('',(0.0,1.E400,-0.75));"):
            r"line 39: entity #68 holds the number 1.E400, which is beyond the range of a double",
    }
    for (old, new), message in cases.items():
        with pytest.raises(DamagedFileError, match=message):
            robsim.cad.load(_damaged(tmp_path, ftc11, old, new))
    text = ftc11.read_text(encoding="latin-1")
    (tmp_path / "cut.stp").write_text(text[: text.index("#95=")], encoding="latin-1")
    with pytest.raises(InputError, match=r"cut\.stp: ends before 'END-ISO-10303-21;' \(the file is truncated\)"):
        robsim.cad.load(tmp_path / "cut.stp")
    # one face of CTC-01 with a wrong parameter count: allowed in part, 138 of its 139 faces load
    p = _damaged(tmp_path, NIST / "nist_ctc_01_asme1_rd.stp", "#297=ADVANCED_FACE('',(#516,#517),#436,.T.);",
                 "#297=ADVANCED_FACE('',(#516,#517),#436);")
    part = robsim.cad.load(p, allow_partial=True)
    assert len(part.faces) == 138
    assert part.skipped[0].startswith("#297 ADVANCED_FACE (line 331): Count of Parameters is not 4")


def test_the_kernel_child_is_bounded_in_time_and_memory():
    from robsim.cad import _isolate

    def hang(send):
        send({"started": True})
        import time

        time.sleep(60)

    out = _isolate.run(hang, seconds=0.5, memory=2**30)
    assert out.timed_out and out.messages == [{"started": True}]

    def hog(send):
        send(bytes(4 * 2**30))  # 4 GiB against a 256 MiB allowance

    out = _isolate.run(hog, seconds=30, memory=2**28)
    assert out.messages == [{"error": "", "type": "MemoryError"}] and out.signal is None

    def crash(send):
        import ctypes

        send(b"partial")
        ctypes.string_at(0)

    out = _isolate.run(crash, seconds=30, memory=2**30)
    assert out.signal_name == "SIGSEGV" and out.messages == [b"partial"]
