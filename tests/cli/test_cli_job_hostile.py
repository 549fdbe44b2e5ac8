"""Hostile input through ``robsim run``: the issue's repro files, then generated and mutated cells
and CAD files (hypothesis). Every case runs the real command line (``robsim.cli.main``) in its
own process with a time and a memory limit and must end with exit 0, 2 or 3, no traceback, no
terminal control characters in its output, and (exit 2) one ``error:`` line and nothing new in
``--out``. Every case's ``--out`` starts with the complete outputs of an earlier good run (hard
links): after exit 0 or 3 none of them is left (all were removed or written anew); after exit 2
``--out`` is either exactly as the earlier run left it (refused before it was touched: a
consistent set with its own summary.json) or holds nothing of it.

Each case is a ``fork`` of this process after one warm-up run, so it costs its own work, not
the seconds of importing RobSim and compiling its kernels again. ``ROBSIM_FUZZ_EXAMPLES``
(default 6) sets the examples per generated class, ``ROBSIM_FUZZ_SECONDS`` (default 300) the
time limit of one case; the outcome of every case by class goes to
``tests/artifacts/fuzz_summary.json``.
"""

from __future__ import annotations

import json
import os
import re
import signal
import sys
import time
from collections import Counter
from pathlib import Path

import ezdxf
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from _paths import ROOT

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="the cases run in forked processes")

DATA = ROOT / "tests" / "data"
DEMO = ROOT / "src" / "robsim" / "data" / "demo"
EXAMPLES = int(os.environ.get("ROBSIM_FUZZ_EXAMPLES", "6"))
SECONDS = float(os.environ.get("ROBSIM_FUZZ_SECONDS", "300"))
MEMORY = 4 * 2**30  # bytes a case may add to this process's address space
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

# a small cell that plans in a second: a 30 mm arc on the NIST washer (FTC-11) in front of an ABB
BASE = {
    "version": 1,
    "name": "fuzz base",
    "robot": {"id": "abb_irb2400_10", "home": [0, 0, 0, 0, 60, 0]},
    "tool": {"name": "torch", "tcp": {"xyz": [0, 0, 200]}, "mass": 2},
    "work_object": {"user_frame": {"xyz": [900, 0, 400]}},
    "workpiece": {"file": "part.stp"},
    "paths": [{"name": "arc", "select": {"edges": [8]}, "step": 5, "speed": 20, "spin_range": [-180, 180],
               "spin_step": 30, "approach": 20, "retract": 20}],
}
CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f]")
OUTCOMES: Counter[tuple[str, str]] = Counter()


def _yaml(data: object) -> str:
    import yaml

    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


class Runner:
    """``robsim run`` cases in forked processes, each in a fresh folder."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.n = 0
        self.earlier: Path | None = None  # the out folder of a good run, seeded into each case's out

    def _seed(self, out: Path) -> dict[str, int]:
        """Hard-link the earlier run's outputs into ``out``; {relative path: inode}."""
        seeded: dict[str, int] = {}
        if self.earlier is None:
            return seeded
        for src in sorted(self.earlier.rglob("*")):
            rel = src.relative_to(self.earlier)
            if src.is_dir():
                (out / rel).mkdir(parents=True, exist_ok=True)
            else:
                (out / rel).parent.mkdir(parents=True, exist_ok=True)
                os.link(src, out / rel)
                seeded[str(rel)] = os.stat(out / rel).st_ino
        return seeded

    def folder(self, files: dict[str, bytes | str]) -> Path:
        self.n += 1
        d = self.root / f"case{self.n:04d}"
        d.mkdir()
        (d / "part.stp").write_bytes((DATA / "nist" / "nist_ftc_11_asme1_rb.stp").read_bytes())
        for name, body in files.items():
            (d / name).write_bytes(body.encode() if isinstance(body, str) else body)
        return d

    def run(self, cls: str, files: dict[str, bytes | str], *, cell: str = "cell.yaml") -> tuple[int, str]:
        """Run ``robsim run CELL --out out -q`` in folder of ``files``; check it and count its end."""
        d = self.folder(files)
        seeded = self._seed(d / "out")
        code, err, out = _fork_main(["run", str(d / cell), "--out", str(d / "out"), "-q"], d)
        now = {str(f.relative_to(d / "out")): os.stat(f).st_ino
               for f in (d / "out").rglob("*") if f.is_file()} if (d / "out").is_dir() else {}
        stale = sorted(rel for rel, ino in now.items() if seeded.get(rel) == ino)
        ending = {0: "ok (0)", 2: "refused (2)", 3: "unsafe (3)"}.get(code, f"FAILED ({code})")
        OUTCOMES[(cls, ending)] += 1
        assert code in (0, 2, 3), f"{cls}: exit {code} in {d}\n{err[-3000:]}"
        assert "Traceback" not in err + out, f"{cls}: a traceback in {d}\n{err[-3000:]}"
        assert not CONTROL.search(err + out.replace("\n", "").replace("\t", "")), f"{cls}: control characters in {d}"
        if code == 2:
            lines = err.strip().splitlines()
            assert len(lines) == 1 and lines[0].startswith("error: "), f"{cls}: not one error line in {d}: {err!r}"
            assert now == seeded or not stale, f"{cls}: exit 2 changed part of the earlier outputs in {d / 'out'}"
        else:
            assert not stale, f"{cls}: exit {code} left the earlier run's {stale[:5]} in {d / 'out'}"
        return code, err


def _fork_main(args: list[str], d: Path) -> tuple[int, str, str]:
    """(exit code, stderr, stdout) of ``robsim.cli.main(args)`` in a child process.

    A child that outlives ``SECONDS`` is killed and reported as exit 124, one killed by a signal
    as 128 + its number (a segmentation fault is 139, as a shell shows it).
    """
    from robsim import cli

    out_path, err_path = d / "stdout", d / "stderr"
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        code = 99
        try:
            import resource

            soft, hard = resource.getrlimit(resource.RLIMIT_AS)
            with open("/proc/self/statm") as fh:
                size = int(fh.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
            resource.setrlimit(resource.RLIMIT_AS, (size + MEMORY, hard))
            fo, fe = open(out_path, "w"), open(err_path, "w")  # noqa: SIM115 - closed by os._exit
            os.dup2(fo.fileno(), 1)
            os.dup2(fe.fileno(), 2)
            sys.stdout, sys.stderr = fo, fe
            code = cli.main(args)
        except BaseException:  # an exception out of main() is a bug: leave its traceback
            import traceback

            traceback.print_exc()
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(code)
    deadline = time.monotonic() + SECONDS
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return 124, f"killed after {SECONDS:.0f} s (a hang?)", ""
        time.sleep(0.02)
    code = os.waitstatus_to_exitcode(status)
    return (128 - code if code < 0 else code), err_path.read_text(errors="replace"), out_path.read_text(errors="replace")


@pytest.fixture(scope="module")
def runner(tmp_path_factory: pytest.TempPathFactory) -> Runner:
    """A Runner after one complete run of the base cell in this process (kernels compiled once)."""
    from robsim import cli

    r = Runner(tmp_path_factory.mktemp("fuzz"))
    d = r.folder({"cell.yaml": _yaml(BASE)})
    assert cli.main(["run", str(d / "cell.yaml"), "--out", str(d / "out"), "-q"]) == 0
    assert (d / "out" / "summary.json").is_file() and any((d / "out" / "program").iterdir())
    r.earlier = d / "out"
    yield r
    artifacts = ROOT / "tests" / "artifacts"
    artifacts.mkdir(parents=True, exist_ok=True)
    table: dict[str, dict[str, int]] = {}
    for (cls, ending), n in sorted(OUTCOMES.items()):
        table.setdefault(cls, {})[ending] = n
    (artifacts / "fuzz_summary.json").write_text(json.dumps({"cases": sum(OUTCOMES.values()), "classes": table},
                                                            indent=2) + "\n")


# ---- the issue's repros, each with the end it must have


def _cell(**changes: object) -> str:
    data = json.loads(json.dumps(BASE))
    for dotted, value in changes.items():
        node = data
        keys = [int(k) if k.isdigit() else k for k in dotted.split(".")]
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value
    return _yaml(data)


def _bomb() -> str:
    text = _yaml(BASE) + 'lol: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n'
    for k, prev in zip("bcdefghi", "abcdefgh", strict=True):
        text += f"{k}: &{k} [{', '.join([f'*{prev}'] * 9)}]\n"
    return text


def _step(old: str, new: str, source: Path = DATA / "nist" / "nist_ftc_11_asme1_rb.stp") -> str:
    text = source.read_text(encoding="latin-1")
    assert old in text
    return text.replace(old, new, 1)


def _dxf_nan() -> str:
    import io

    doc = ezdxf.new()
    doc.modelspace().add_line((0, 0), (100, 0))
    buf = io.StringIO()
    doc.write(buf)
    text = buf.getvalue()
    i = text.index("AcDbLine")
    j = text.index("\n 11\n", i) + 5
    return text[:j] + "nan" + text[text.index("\n", j):]


def _smooth_ball() -> bytes:
    import trimesh

    return trimesh.creation.icosphere(subdivisions=2, radius=50).export(file_type="stl")


REPROS: dict[str, tuple[dict[str, bytes | str], int, str]] = {
    "billion laughs": ({"cell.yaml": _bomb()}, 2, r"expands to more than 100000 values"),
    "50 MB cell": ({"cell.yaml": _yaml(BASE) + "#" + "x" * 2_000_000 + "\n"}, 2, r"larger than 1000000 bytes"),
    "home 1e9": ({"cell.yaml": _cell(**{"robot.home": [1e9] * 6})}, 2, r"robot\.home\[0\]'.*out of range"),
    "home J6 1000 deg": ({"cell.yaml": _cell(**{"robot.home": [0, 0, 0, 0, 60, 1000]})}, 2,
                         r"J6 = 1000 deg is outside the joint limits"),
    "spin_step 1e-6": ({"cell.yaml": _cell(**{"paths.0.spin_step": 1e-6})}, 2, r"spin_step'.*out of range"),
    "safe point 1e300": ({"cell.yaml": _cell(safe_points=[[1e300] * 6])}, 2, r"safe_points\[0\]\[0\]'.*out of range"),
    "speed 1e9": ({"cell.yaml": _cell(**{"paths.0.speed": 1e9})}, 2, r"paths\[0\]\.speed'.*out of range"),
    "zone 5000 mm": ({"cell.yaml": _cell(**{"paths.0.zone": 5000})}, 2, r"paths\[0\]\.zone'.*out of range"),
    "non-UTF-8 cell": ({"cell.yaml": _yaml(BASE).encode().replace(b"fuzz base", b"fuzz \xff base")}, 2,
                       r"not UTF-8 text \(byte 0xff\)"),
    "deep nesting": ({"cell.yaml": _yaml(BASE) + "deep: " + "[" * 3000 + "]" * 3000 + "\n"}, 2, r"nest"),
    "duplicate key": ({"cell.yaml": _yaml(BASE) + "name: twice\n"}, 2, r"key 'name' is given twice"),
    "garbled ADVANCED_FACE": ({"cell.yaml": _yaml(BASE), "part.stp": _step(
        "#95=ADVANCED_FACE('',(#83,#94),#72,.F.);", "#95=ADVANCED_FACE(#x,'',(#83,#94),#72,.F.);")}, 2,
        r"workpiece\.file'.*is damaged: line 66: entity #95 ADVANCED_FACE is malformed"),
    "CARTESIAN_POINT(abc,def)": ({"cell.yaml": _cell(workpiece={"file": "demo.step"}), "demo.step": _step(
        "#25 = CARTESIAN_POINT('',(-170.,-150.,35.));", "#25 = CARTESIAN_POINT('',(abc,def));", DEMO / "cover.step")},
        2, r"line 37: entity #25 CARTESIAN_POINT is malformed"),
    "CARTESIAN_POINT(abc,def), partial allowed": ({"cell.yaml": _cell(workpiece={"file": "demo.step",
                                                                                   "allow_partial": True}),
                                                   "demo.step": _step("#25 = CARTESIAN_POINT('',(-170.,-150.,35.));",
                                                                      "#25 = CARTESIAN_POINT('',(abc,def));",
                                                                      DEMO / "cover.step")},
                                                  2, r"nothing usable is left"),
    "DXF with nan": ({"cell.yaml": _cell(workpiece={"file": "nan.dxf"}, **{"paths.0.select": {"edges": [0]}}),
                      "nan.dxf": _dxf_nan()}, 2, r"LINE entity .* not a finite number"),
    "smooth fixture mesh": ({"cell.yaml": _cell(fixtures=[{"name": "ball", "file": "ball.stl",
                                                           "placement": {"xyz": [0, 2500, 0]}}]),
                             "ball.stl": _smooth_ball()}, 0, r"^$"),
    "fixture with NaN": ({"cell.yaml": _cell(fixtures=[{"name": "bad", "file": "bad.stl"}]),
                          "bad.stl": "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\nvertex 1 0 0\n"
                                     "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n"}, 2, r"key 'fixtures\[0\]\.file'"),
}


@pytest.mark.parametrize("name", list(REPROS))
def test_issue_repros_end_as_they_must(runner: Runner, name: str) -> None:
    files, code, pattern = REPROS[name]
    got, err = runner.run(f"repro: {name}", files)
    assert got == code, f"{name}: exit {got}, expected {code}: {err}"
    assert re.search(pattern, err), f"{name}: {err!r} does not match {pattern!r}"


def test_not_regular_files_and_escape_characters_in_names(runner: Runner) -> None:
    d = runner.folder({})
    (d / "folder.yaml").mkdir()
    os.mkfifo(d / "fifo.yaml")
    os.mkfifo(d / "fifo.stp")
    (d / "pipe.yaml").write_text(_cell(workpiece={"file": "fifo.stp"}))
    for cell, pattern in [("folder.yaml", r"not a regular file \(it is a folder\)"),
                          ("fifo.yaml", r"not a regular file \(it is a FIFO\)"),
                          ("pipe.yaml", r"key 'workpiece\.file': .*fifo\.stp is not a regular file \(it is a FIFO\)")]:
        code, err, _ = _fork_main(["run", str(d / cell), "--out", str(d / "out"), "-q"], d)
        OUTCOMES[("repro: directory or FIFO", {2: "refused (2)"}.get(code, f"FAILED ({code})"))] += 1
        assert code == 2 and re.search(pattern, err), (cell, code, err)
    # a cell whose file name and name carry escape sequences: nothing reaches the terminal
    name = "\x1b[31mred\x1b]0;title\x07.yaml"
    code, err = runner.run("repro: escape characters in names", {name: _cell(name="\x1b[32mgreen", **{
        "paths.0.zone": 5000})}, cell=name)
    assert code == 2 and "\x1b" not in err and "red" in err


# ---- generated cells: values, types, units, sizes, nesting, aliases, unicode, control characters

_KEYS = ["version", "name", "robot.id", "robot.home", "robot.home.5", "robot.base", "robot.base.xyz",
         "tool.tcp.xyz", "tool.tcp.rpy", "tool.mass", "tool.com", "tool.mesh", "work_object.user_frame.xyz",
         "work_object.object_frame.quat", "workpiece.file", "workpiece.placement", "workpiece.allow_partial",
         "fixtures", "safe_points", "paths", "paths.0.name", "paths.0.select", "paths.0.select.edges",
         "paths.0.frame", "paths.0.step", "paths.0.tol", "paths.0.speed", "paths.0.tilt", "paths.0.lead",
         "paths.0.spin_range", "paths.0.spin_step", "paths.0.standoff", "paths.0.approach", "paths.0.zone"]
_TEXT = st.text(st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=40)
_SCALAR = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10**30), 10**30),
    st.sampled_from([0, -1, 1e-12, 1e9, 1e300, -1e300, 1.0e+9, 360, 3600.0001, 1000.5]),
    st.sampled_from(["5 m", "3 kg", "nan mm", "1e400 mm", "-0 deg", "12 furlong", "1e9", ".inf", "inf", "", "~",
                     "\x1b[31m", "\u202e", "x" * 5000, "../../etc/passwd", "/dev/zero", "part.stp"]),
    st.booleans(), st.none(), _TEXT,
)
_VALUE = st.recursive(_SCALAR, lambda inner: st.one_of(st.lists(inner, max_size=8),
                                                        st.dictionaries(_TEXT, inner, max_size=4)), max_leaves=20)


@st.composite
def _mutated_cell(draw: st.DrawFn) -> str:
    data = json.loads(json.dumps(BASE))
    for _ in range(draw(st.integers(1, 3))):
        keys = [int(k) if k.isdigit() else k for k in draw(st.sampled_from(_KEYS)).split(".")]
        node = data
        for k in keys[:-1]:
            if isinstance(node, dict):
                node = node.setdefault(k, {})
            elif isinstance(node, list) and isinstance(k, int) and k < len(node):
                node = node[k]
            else:
                break
        else:
            action = draw(st.sampled_from(["set", "set", "delete", "nest", "repeat"]))
            last = keys[-1]
            if isinstance(node, list) and not (isinstance(last, int) and last < len(node)):
                continue
            if not isinstance(node, (dict, list)):
                continue
            if action == "delete" and isinstance(node, dict):
                node.pop(last, None)
            elif action == "nest":
                v = node[last] if (isinstance(node, list) or last in node) else 1
                for _ in range(draw(st.integers(1, 40))):
                    v = [v]
                node[last] = v
            elif action == "repeat":
                node[last] = [node.get(last, 1) if isinstance(node, dict) else node[last]] * draw(st.integers(0, 5000))
            else:
                node[last] = draw(_VALUE)
    text = _yaml(data)
    if draw(st.booleans()):  # an unknown key with anchors and aliases
        text += "extra: &x [" + ", ".join(["1"] * draw(st.integers(1, 30))) + "]\nmore: [" + ", ".join(
            ["*x"] * draw(st.integers(1, 30))) + "]\n"
    return text


@st.composite
def _mutated_text(draw: st.DrawFn) -> bytes:
    raw = _yaml(BASE).encode()
    kind = draw(st.sampled_from(["truncate", "insert", "flip", "duplicate line", "encoding", "bom", "tabs"]))
    if kind == "truncate":
        return raw[: draw(st.integers(0, len(raw)))]
    if kind == "insert":
        i = draw(st.integers(0, len(raw)))
        return raw[:i] + draw(st.sampled_from([b"\x00", b"\x1b[2J", b"\xff\xfe", b": :", b"&a *a", b"{", b"]", b"\t",
                                               "\u2028".encode(), b"!!python/object:os.system [ls]", b"<<: *z"]))
    if kind == "flip":
        b = bytearray(raw)
        for i in draw(st.lists(st.integers(0, len(raw) - 1), min_size=1, max_size=8)):
            b[i] = draw(st.integers(0, 255))
        return bytes(b)
    if kind == "duplicate line":
        lines = raw.splitlines(keepends=True)
        i = draw(st.integers(0, len(lines) - 1))
        return b"".join(lines[: i + 1] + lines[i:])
    if kind == "encoding":
        return raw.decode().encode(draw(st.sampled_from(["utf-16", "utf-32", "cp1252"])))
    if kind == "bom":
        return b"\xef\xbb\xbf" + raw
    return raw.replace(b"  ", b"\t")


@FUZZ
@given(text=_mutated_cell())
def test_generated_cells(runner: Runner, text: str) -> None:
    runner.run("generated cell values", {"cell.yaml": text})


@FUZZ
@given(raw=_mutated_text())
def test_mutated_cell_bytes(runner: Runner, raw: bytes) -> None:
    runner.run("mutated cell bytes", {"cell.yaml": raw})


# ---- mutated CAD files: truncation, garbled records, NaN and huge coordinates, flipped bytes


def _sources() -> dict[str, bytes]:
    import io

    import ezdxf
    import trimesh

    box = trimesh.creation.box(extents=(60, 40, 20))
    doc = ezdxf.new()
    msp = doc.modelspace()
    msp.add_line((0, 0), (60, 0))
    msp.add_arc((0, 0), 30, 0, 90)
    msp.add_lwpolyline([(0, 0), (20, 10), (40, 0)])
    buf = io.StringIO()
    doc.write(buf)
    def raw(x: str | bytes) -> bytes:
        return x.encode() if isinstance(x, str) else x

    return {
        "stp": (DATA / "nist" / "nist_ftc_11_asme1_rb.stp").read_bytes(),
        "stl": raw(box.export(file_type="stl_ascii")),
        "bin.stl": raw(box.export(file_type="stl")),
        "obj": raw(box.export(file_type="obj")),
        "dxf": raw(buf.getvalue()),
    }


SOURCES = _sources()
_NUMBER = re.compile(rb"-?\d+\.\d*(?:[Ee][-+]?\d+)?")
_RECORD = re.compile(rb"#\d+=[A-Z_0-9]+\([^;]*\);")


@st.composite
def _mutated_cad(draw: st.DrawFn) -> tuple[str, bytes, bool]:
    fmt = draw(st.sampled_from(sorted(SOURCES)))
    raw = SOURCES[fmt]
    kind = draw(st.sampled_from(["truncate", "number", "number", "record", "flip", "chunk"]))
    if kind == "truncate":
        raw = raw[: draw(st.integers(0, len(raw)))]
    elif kind == "number" and fmt != "bin.stl":
        spots = list(_NUMBER.finditer(raw))
        m = spots[draw(st.integers(0, len(spots) - 1))]
        bad = draw(st.sampled_from([b"nan", b"NaN", b"inf", b"-inf", b"1e999", b"1.E300", b"1e12", b"abc", b"", b"--1",
                                    b"1.0.0", b"0x10"]))
        raw = raw[: m.start()] + bad + raw[m.end():]
    elif kind == "record" and fmt == "stp":
        recs = list(_RECORD.finditer(raw))
        m = recs[draw(st.integers(0, len(recs) - 1))]
        head = m.group(0).split(b"(", 1)[0]
        body = draw(st.sampled_from([b"('',(abc,def));", b"(#999999);", b"('',(1.,2.,3.);", b"();", b"('',#1,#1,#1,#1);",
                                     b"((((((((((((((((((((((((((((((((((((1))))))))))))))))))))))))))))))))))));"]))
        raw = raw[: m.start()] + head + body + raw[m.end():]
    elif kind == "chunk":
        i, j = sorted(draw(st.lists(st.integers(0, len(raw)), min_size=2, max_size=2)))
        raw = raw[:i] + raw[i:j] * draw(st.integers(0, 3)) + raw[j:]
    else:
        b = bytearray(raw)
        for i in draw(st.lists(st.integers(0, max(len(raw) - 1, 0)), min_size=1, max_size=6)):
            if b:
                b[i] = draw(st.integers(0, 255))
        raw = bytes(b)
    return fmt, raw, draw(st.booleans())


@FUZZ
@given(case=_mutated_cad())
def test_mutated_cad_files(runner: Runner, case: tuple[str, bytes, bool]) -> None:
    fmt, raw, as_fixture = case
    name = f"mutated.{fmt}"
    if as_fixture:  # the same bytes as a fixture: read for collision only
        cell = _cell(fixtures=[{"name": "mutated", "file": name, "placement": {"xyz": [0, 2500, 0]}}])
    else:
        cell = _cell(workpiece={"file": name, "allow_partial": fmt == "stp"}, **{"paths.0.select": {"edges": [0]},
                                                                               "paths.0.step": 20})
    runner.run(f"mutated {fmt} {'fixture' if as_fixture else 'workpiece'}", {"cell.yaml": cell, name: raw})
