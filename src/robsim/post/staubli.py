"""Stäubli VAL3 applications (CS8 / CS9, SRS): writer and reader.

Points in mm and degrees (rx, ry, rz about X, Y', Z'') in their frame (the work object in the world,
``fatherId``), joints in degrees, speeds in mm/s and deg/s. What is written, the manual sections
behind it and the choices made: ``docs/post/staubli.md``.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping
from typing import Any
from xml.sax.saxutils import quoteattr

import numpy as np
from numpy.typing import NDArray

from robsim import program as pg
from robsim import spatial
from robsim.errors import InputError
from robsim.post import PostOutput
from robsim.post._common import Namer, Num, Str, given_or_derived, no_gc, table
from robsim.post._emit import Emitter, nearest_turn
from robsim.post._language import Language, Limits
from robsim.post._read import not_read, unknown_routine
from robsim.robots import flags

_MAX_NAME = 15
_MAX_MOVES = 2000
LANGUAGE = Language(name="staubli", label="staubli", extensions=(".pjx", ".dtx", ".pgx"), brand="staubli",
                    default_for=("staubli",), limits=Limits(name_length=_MAX_NAME, moves=_MAX_MOVES), module=__name__)
NAME, EXTENSIONS = LANGUAGE.name, LANGUAGE.extensions

_NS_PJX = "http://www.staubli.com/robotics/VAL3/Project/3"
_NS_DTX = "http://www.staubli.com/robotics/VAL3/Data/2"
_NS_PGX = "http://www.staubli.com/robotics/VAL3/Program/2"
_XSI = "http://www.w3.org/2001/XMLSchema-instance"
_RESERVED = (
    "begin end if then else endIf while do until endWhile for to step endFor switch case default endSwitch "
    "call return and or xor not true false num bool string dio aio sio point joint tool frame trsf config mdesc "
    "pointRx jointRx world flange start stop movej movel movec delay wait watch waitEndMove resetMotion stopMove "
    "restartMove open close here herej appro compose position distance abs sqrt sin cos tan min max "
    "nTraj mNom pPoint jJoint mDesc"  # RobSim's own data names, taken before any user name
).split()
_MAX_NUM = 99999.0

def configs(Q: NDArray[np.float64], bits: NDArray[np.int64]) -> list[tuple[str, str, str]]:
    """(shoulder, elbow, wrist) VAL3 config of joint solutions ``Q`` (M, n) rad and arm bits (M, 3).

    ``righty`` for a wrist centre in front of the J1 axis (shoulder bit 0), as
    ``robsim.robots.flags`` (the open RoboDK VAL3 post maps it the other way round);
    ``epositive`` / ``wpositive`` for joint 3 / joint 5 >= 0.
    """
    f = flags.compute(LANGUAGE.brand, Q, bits)
    return list(zip(f["shoulder"].tolist(), f["elbow"].tolist(), f["wrist"].tolist(), strict=True))


def _target_configs(targets: list[pg.Target], Q: NDArray[np.float64], robot: Any) -> list[tuple[str, str, str]]:
    """(shoulder, elbow, wrist) of Cartesian targets: their own words, else from q and the arm bits."""
    def given(i: int, t: pg.Target) -> tuple[str, str, str] | None:
        c = t.config or {}
        if c.get("shoulder") in ("lefty", "righty") and c.get("elbow") in ("epositive", "enegative") \
                and c.get("wrist") in ("wpositive", "wnegative"):
            return c["shoulder"], c["elbow"], c["wrist"]
        return None

    return list(given_or_derived(targets, Q, robot, NAME, "shoulder", given, configs))


def _xml_header(root: str, ns: str, xsi: bool) -> str:
    x = f' xmlns:xsi="{_XSI}"' if xsi else ""
    return f'<?xml version="1.0" encoding="utf-8" ?>\n<{root}{x} xmlns="{ns}">\n'


def _code_safe(text: str) -> str:
    return text.replace("]]>", "] ]>")


@no_gc
def write(program: pg.Program, *, robot: Any = None, max_moves: int = _MAX_MOVES, version: str = "s7.3.1",
          dio_links: Mapping[int, str] | None = None, din_links: Mapping[int, str] | None = None,
          accel: float = 100.0, joint_moves: str = "joint") -> PostOutput:
    """Write ``program`` as a VAL3 application folder: ``{"<APP>/<file>": text}`` plus notes.

    Parameters
    ----------
    program : Program
    robot : robsim.robots.Robot, optional
        Gives the shoulder word of a point whose target lacks it (its arm bits).
    max_moves : int
        Longest program (moves); ``start`` calls the sub-programs of a longer one in order.
    version : str
        ``Parameters version`` of the project (VAL3 version of the controller).
    dio_links, din_links : mapping port -> link, optional
        Physical I/O a ``dio`` is linked to (default ``BasicIO-1\\%Q<port-1>`` / ``\\%I<port-1>``).
    accel : float
        ``accel`` and ``decel`` of every mdesc, % of the nominal values.
    joint_moves : {"joint", "point"}
        Write joint moves to Cartesian targets to jointRx positions (the planner's solution, default)
        or to pointRx points with their shoulder/elbow/wrist config (still jointRx where the planned
        joints are not the turn nearest the previous ones).
    """
    program.check_values()
    if int(max_moves) < 1:
        raise InputError(f"staubli: max_moves must be >= 1, got {max_moves!r}.")
    if not re.fullmatch(r"s\d+(\.\d+)*", version):
        raise InputError(f"staubli: version must read like 's7.3.1', got {version!r}.")
    if joint_moves not in ("joint", "point"):
        raise InputError(f"staubli: joint_moves must be 'joint' or 'point', got {joint_moves!r}.")
    if not (0 < accel <= 100):
        raise InputError(f"staubli: accel must be in (0, 100] %, got {accel!r}.")
    notes: list[str] = []
    w = _Writer(program, robot, notes)
    split = w.split_all([("start", program.instructions), *((w.calls[r.name], r.instructions)
                                                            for r in program.subprograms)],
                        max_moves, lambda name, k: w.namer.legal(f"{name[:10]}_{k + 1}", "program"))
    w.targets(split, joint_moves)
    w.name_targets()
    pgx = {pname: _pgx(pname, w.code(pname, instrs)) for pname, instrs in split}
    pgx.setdefault("stop", _pgx("stop", "begin\nend"))
    dtx = w.data(accel, dio_links, din_links)
    progs = ["start", "stop"] + [p for p in pgx if p not in ("start", "stop")]
    pjx = (_xml_header("Project", _NS_PJX, False)
           + f'  <Parameters version="{version}" stackSize="5000" millimeterUnit="true" />\n  <Programs>\n'
           + "".join(f'    <Program file="{p}.pgx" />\n' for p in progs)
           + f'  </Programs>\n  <Database>\n    <Data file="{w.app}.dtx" />\n  </Database>\n'
           + "  <Libraries>\n  </Libraries>\n</Project>\n")
    files = {f"{w.app}/{w.app}.pjx": pjx, f"{w.app}/{w.app}.dtx": dtx}
    files.update({f"{w.app}/{p}.pgx": pgx[p] for p in progs})
    if program.tools:
        notes.append("staubli: tool load (mass, centre of mass) is not part of the program; set it on the "
                     "controller.")
    return PostOutput(files, notes)


def _pgx(name: str, code: str) -> str:
    return (_xml_header("Programs", _NS_PGX, True)
            + f'  <Program name="{name}" access="public">\n    <Code><![CDATA[\n{code}\n]]></Code>\n'
            + "  </Program>\n</Programs>\n")


class _Writer(Emitter):
    """VAL3 programs and their data: targets batched, one method per instruction, ``waitEndMove()``
    before I/O (motion commands only queue the motion)."""

    LABEL, LIMITS = LANGUAGE.label, LANGUAGE.limits
    INDENT = "  "
    CALL = "call {}()"
    COMMENT = ("// {}", 120, "")
    WAIT = ("delay({})", 3)
    SYNC = "waitEndMove()"
    SYNC_BEFORE = (pg.SetDO, pg.WaitTime, pg.WaitDI)
    SYNC_AT_END = True

    def __init__(self, program: pg.Program, robot: Any, notes: list[str]) -> None:
        super().__init__(program, robot, notes)
        self.namer = namer = Namer(NAME, _MAX_NAME, _RESERVED, case_insensitive=False, notes=notes)
        self.app = namer.legal(program.name, "application")
        self.tool_n = {t.name: namer.legal("t" + t.name, "tool") for t in program.tools}
        self.frame_n = {w.name: namer.legal("f" + w.name, "frame") for w in program.work_objects}
        self.calls = {r.name: namer.legal(r.name, "program") for r in program.subprograms}
        self.mdesc: dict[tuple[int, int, bool], int] = {}  # one mdesc per distinct (speed, zone, joint move?)
        self.mrows: list[tuple[pg.Speed, pg.Zone, bool]] = []
        self.dio: dict[tuple[str, int], str] = {}

    def targets(self, split: list[tuple[str, list[Any]]], joint_moves: str) -> None:
        """Every target of the program once (by identity): Cartesian ones as points, joint ones and joint
        moves to Cartesian targets (``joint_moves="joint"``, or another turn than the nearest) as joints."""
        self.cart: list[pg.Target] = []
        self.cart_w: list[str | None] = []
        self.joint: list[pg.JointTarget] = []
        self.ref: dict[tuple[int, bool], int] = {}  # (target id, as joint) -> index into joint / cart

        def add(t: Any, wobj: str | None, as_joint: bool) -> None:
            key = (id(t), as_joint)
            if key in self.ref:
                return
            if as_joint:
                self.ref[key] = len(self.joint)
                self.joint.append(t)
            else:
                self.ref[key] = len(self.cart)
                self.cart.append(t)
                self.cart_w.append(wobj)

        n_jcart = 0
        for _, instrs in split:
            q_prev = None
            for ins in instrs:
                cls = type(ins)
                if cls is pg.MoveC:
                    add(ins.via, ins.wobj, False)
                    add(ins.end, ins.wobj, False)
                    q_prev = ins.end.q
                elif cls is pg.MoveL:
                    add(ins.target, ins.wobj, False)
                    q_prev = ins.target.q
                elif cls is pg.MoveJ:
                    t = ins.target
                    as_joint = type(t) is pg.JointTarget or (t.q is not None and (
                        joint_moves == "joint" or not nearest_turn(t.q, q_prev)))
                    n_jcart += as_joint and type(t) is pg.Target
                    add(t, ins.wobj, as_joint)
                    q_prev = t.q
        if n_jcart:
            self.notes.append(f"staubli: {n_jcart} joint moves to Cartesian targets are written to jointRx positions "
                              "(the planner's joint solution): a pointRx config holds no turn of joints 4 and 6, so "
                              "movej to a point takes the turn nearest the current joints.")

    def name_targets(self) -> None:
        """Named targets get their own data, the others live in the arrays pPoint / jJoint."""
        self.pname_of = [self.namer.legal(t.name, "point", prefix="p", key=id(t)) if t.name is not None else ""
                         for t in self.cart]  # one name per point
        un = [i for i, t in enumerate(self.cart) if t.name is None]
        for k, i in enumerate(un):
            self.pname_of[i] = f"pPoint[{k}]"
        self.jname_of = [self.namer.legal(t.name, "joint", prefix="j", key=id(t)) if t.name is not None else ""
                         for t in self.joint]
        un = [i for i, t in enumerate(self.joint) if t.name is None]
        for k, i in enumerate(un):
            self.jname_of[i] = f"jJoint[{k}]"

    def md(self, ins: Any) -> str:
        key = (id(ins.speed), id(ins.zone), type(ins) is pg.MoveJ)
        k = self.mdesc.get(key)
        if k is None:
            k = self.mdesc[key] = len(self.mrows)
            self.mrows.append((ins.speed, ins.zone, type(ins) is pg.MoveJ))
        return f"mDesc[{k}]"

    def io(self, kind: str, port: int) -> str:
        if port < 1:
            raise InputError(f"staubli: I/O port must be >= 1, got {port}.")
        key = (kind, int(port))
        nm = self.dio.get(key)
        if nm is None:
            user = self.program.signals.get(int(port)) if kind == "o" else None
            nm = self.dio[key] = self.namer.legal(user or f"d{'o' if kind == 'o' else 'i'}{port}", "signal",
                                                  prefix="d")
        return nm

    def code(self, pname: str, instrs: list[Any]) -> str:
        """The VAL3 code of one program."""
        lines = ["begin"]
        if pname == "start":
            lines += ["  // " + self.text(c, 120) for c in self.program.comments]
        lines += self.walk(instrs)
        lines.append("end")
        return _code_safe("\n".join(lines))

    def move(self, ins: Any, m: int) -> None:
        if type(ins) is pg.MoveC:
            v = self.pname_of[self.ref[(id(ins.via), False)]]
            e = self.pname_of[self.ref[(id(ins.end), False)]]
            self.put(f"nTraj=movec({v},{e},{self.tool_n[ins.tool]},{self.md(ins)})")
            return
        t, is_j = ins.target, type(ins) is pg.MoveJ
        r = self.ref.get((id(t), True)) if is_j else None
        tgt = self.jname_of[r] if r is not None else self.pname_of[self.ref[(id(t), False)]]
        if not is_j and type(t) is pg.JointTarget:  # pragma: no cover - Program rejects it
            raise InputError("staubli: a linear move needs a Cartesian target.")
        self.put(f"nTraj={'movej' if is_j else 'movel'}({tgt},{self.tool_n[ins.tool]},{self.md(ins)})")

    def output(self, port: int, value: bool) -> str:
        return f"{self.io('o', port)}={'true' if value else 'false'}"

    def wait_di(self, ins: pg.WaitDI) -> None:
        if ins.timeout > 0:
            self.notes.append(f"staubli: wait for input {ins.port} written without its {ins.timeout:g} s timeout "
                              f"(VAL3 wait() has none).")
        self.put(f"wait({self.io('i', ins.port)}=={'true' if ins.value else 'false'})")

    def data(self, accel: float, dio_links: Mapping[int, str] | None, din_links: Mapping[int, str] | None) -> str:
        """The ``.dtx`` database: frames, tools, points, joints, mdesc, dio and nTraj."""
        data: list[str] = []

        def single(name: str, typ: str, attrs: str) -> None:
            data.append(f'    <Data name="{name}" access="public" xsi:type="array" type="{typ}" size="1">\n'
                        f'      <Value key="0" {attrs} />\n    </Data>\n')

        for w in self.program.work_objects:
            v = spatial.vendor_from_pose(w.X_BO, "staubli")
            single(self.frame_n[w.name], "frame", _xyz(v) + ' fatherId="world[0]"')
        for t in self.program.tools:
            v = spatial.vendor_from_pose(t.X_FT, "staubli")
            single(self.tool_n[t.name], "tool", _xyz(v) + ' fatherId="flange[0]" ioLink="valve1"')
        if self.cart:
            data += self._points()
        if self.joint:
            data += self._joints()
        if self.mrows:
            data.append(self._mdescs(accel))
        for (kind, port), nm in sorted(self.dio.items(), key=lambda kv: (kv[0][0], kv[0][1])):
            links = (dio_links if kind == "o" else din_links) or {}
            link = links.get(port, f"BasicIO-1\\%{'Q' if kind == 'o' else 'I'}{port - 1}")
            data.append(f'    <Data name="{nm}" access="public" xsi:type="array" type="dio" size="1">\n'
                        f'      <Value key="0" link={quoteattr(str(link))} />\n    </Data>\n')
        if self.dio:
            desc = []
            for (k, p), nm in sorted(self.dio.items()):
                default = f"BasicIO-1\\%{'Q' if k == 'o' else 'I'}{p - 1}"
                desc.append(f"{nm} = {((dio_links if k == 'o' else din_links) or {}).get(p, default)}")
            self.notes.append("staubli: digital I/O are dio data linked to " + ", ".join(desc)
                              + "; check the links against the controller's I/O configuration.")
        data.append('    <Data name="nTraj" access="public" xsi:type="array" type="num" size="1" />\n')
        return _xml_header("Database", _NS_DTX, True) + "  <Datas>\n" + "".join(data) + "  </Datas>\n</Database>\n"

    def _points(self) -> list[str]:
        cart = self.cart
        XC = np.asarray([t.X for t in cart], dtype=np.float64)
        nan = np.full(self.program.dof, np.nan)  # read-back targets have no joint solution: their flags are used
        QC = np.asarray([nan if t.q is None else t.q for t in cart], dtype=np.float64)
        V = spatial.vendor_from_pose(XC, "staubli")
        cfg = _target_configs(cart, QC, self.robot)
        father = [f"{self.frame_n[w]}[0]" if w is not None else "world[0]" for w in self.cart_w]
        sh, el, wr = (list(x) for x in zip(*cfg, strict=True))
        rows = table('      <Value key="', Str(["0" if t.name is not None else "" for t in cart]), '" x="',
                     Num(V[:, 0], 3), '" y="', Num(V[:, 1], 3), '" z="', Num(V[:, 2], 3), '" rx="',
                     Num(V[:, 3], 4), '" ry="', Num(V[:, 4], 4), '" rz="', Num(V[:, 5], 4), '" shoulder="',
                     Str(sh), '" elbow="', Str(el), '" wrist="', Str(wr), '" fatherId="', Str(father),
                     '" />\n').splitlines(keepends=True)
        return _arrays(rows, self.pname_of, [t.name is None for t in cart], "pPoint", "pointRx")

    def _joints(self) -> list[str]:
        joint = self.joint
        D = np.degrees(np.asarray([t.q for t in joint], dtype=np.float64))
        cols: list[Any] = ['      <Value key="', Str(["0" if t.name is not None else "" for t in joint]), '"']
        for j in range(D.shape[1]):
            cols += [f' j{j + 1}="', Num(D[:, j], 4), '"']
        cols.append(" />\n")
        rows = table(*cols).splitlines(keepends=True)
        return _arrays(rows, self.jname_of, [t.name is None for t in joint], "jJoint", "jointRx")

    def _mdescs(self, accel: float) -> str:
        body = []
        for k, (s, z, is_j) in enumerate(self.mrows):
            vel = min(max(s.joint * 100.0, 0.01), 100.0) if is_j else 100.0
            tmax = _MAX_NUM if is_j else s.tcp * 1000.0
            rmax = _MAX_NUM if is_j else math.degrees(s.ori)
            blend = "off" if z.fine else ("joint" if is_j else "Cartesian")
            r = z.radius * 1000.0
            a = table(Num(np.array([accel]), 1))
            body.append(f'      <Value key="{k}" accel="{a}" vel="{table(Num(np.array([vel]), 2))}" decel="{a}" '
                        f'tmax="{table(Num(np.array([tmax]), 3))}" rmax="{table(Num(np.array([rmax]), 3))}" '
                        f'blend="{blend}" leave="{table(Num(np.array([r]), 3))}" '
                        f'reach="{table(Num(np.array([r]), 3))}" />\n')
        return (f'    <Data name="mDesc" access="public" xsi:type="array" type="mdesc" size="{len(self.mrows)}">\n'
                + "".join(body) + "    </Data>\n")


def _arrays(rows: list[str], names: list[str], unnamed: list[bool], array: str, typ: str) -> list[str]:
    """Data elements of point or joint rows: one for every named target, one array of the unnamed ones."""
    data = [f'    <Data name="{names[i]}" access="public" xsi:type="array" type="{typ}" size="1">\n{rows[i]}'
            "    </Data>\n" for i in range(len(rows)) if not unnamed[i]]
    un = [i for i in range(len(rows)) if unnamed[i]]
    if un:
        body = "".join(rows[i].replace('key=""', f'key="{k}"', 1) for k, i in enumerate(un))
        data.append(f'    <Data name="{array}" access="public" xsi:type="array" type="{typ}" '
                    f'size="{len(un)}">\n{body}    </Data>\n')
    return data


def _xyz(v: NDArray[np.float64]) -> str:
    return table('x="', Num(v[0:1], 3), '" y="', Num(v[1:2], 3), '" z="', Num(v[2:3], 3), '" rx="', Num(v[3:4], 4),
                 '" ry="', Num(v[4:5], 4), '" rz="', Num(v[5:6], 4), '"')


# --------------------------------------------------------------------------------------------
# reader

_FAST = re.compile(r"nTraj=(movej|movel)\(([A-Za-z]\w*)(?:\[(\d+)\])?,([A-Za-z]\w*(?:\[\d+\])?),"
                   r"([A-Za-z]\w*\[\d+\])\)$")
_REF = re.compile(r"([A-Za-z][A-Za-z0-9_]*)(?:\[(\d+)\])?$")


_DATA = re.compile(r"<Data\s+([^>]*?)(/?)>")
_ATTR = re.compile(r'([A-Za-z_][\w.:-]*)="([^"]*)"')
_PVAL = re.compile(r'<Value key="(\d+)" x="([^"]*)" y="([^"]*)" z="([^"]*)" rx="([^"]*)" ry="([^"]*)" rz="([^"]*)" '
                   r'shoulder="([^"]*)" elbow="([^"]*)" wrist="([^"]*)" fatherId="([^"]*)" />')
_PKEYS = ("key", "x", "y", "z", "rx", "ry", "rz", "shoulder", "elbow", "wrist", "fatherId")


def _datas(text: str, fname: str) -> tuple[dict[str, tuple[str, list[dict[str, str]]]], dict[str, list[tuple[str, ...]]]]:
    """``name -> (type, values sorted by key)`` of a .dtx, and ``name -> rows`` of the point arrays in
    RobSim's attribute layout (read by one regular expression, kept as tuples in ``_PKEYS`` order)."""
    out: dict[str, tuple[str, list[dict[str, str]]]] = {}
    fast: dict[str, list[tuple[str, ...]]] = {}
    heads = list(_DATA.finditer(text))
    for i, m in enumerate(heads):
        attrs = dict(_ATTR.findall(m.group(1)))
        name, typ = attrs.get("name", ""), attrs.get("type", "")
        if not name:
            raise InputError(f"staubli: {fname!r} has a Data element without a name.")
        if m.group(2):
            out[name] = (typ, [])
            continue
        end = text.find("</Data>", m.end())
        if end < 0 or (i + 1 < len(heads) and end > heads[i + 1].start()):
            raise InputError(f"staubli: {fname!r}: Data {name!r} is not closed.")
        body = text[m.end():end]
        if typ == "pointRx":
            rows = _PVAL.findall(body)
            if len(rows) == body.count("<Value"):
                if any(int(r[0]) != i for i, r in enumerate(rows)):
                    rows.sort(key=lambda r: int(r[0]))
                fast[name] = rows
                out[name] = (typ, [])
                continue
        vals = [dict(_ATTR.findall(v)) for v in re.findall(r"<Value\s+([^>]*?)/?>", body)]
        try:
            vals.sort(key=lambda a: int(a.get("key", "0")))
        except ValueError:
            raise InputError(f"staubli: {fname!r}: Data {name!r} has a value key that is not a number.") from None
        out[name] = (typ, vals)
    return out, fast


@no_gc
def read(files: Mapping[str, str]) -> pg.Program:
    """Parse a VAL3 application written by :func:`write` back into a Program (``planned=False``).

    Points carry ``config={"shoulder", "elbow", "wrist"}`` in VAL3 words; their joint solution is
    resolved by the virtual controller.
    """
    pjx = [k for k in files if k.lower().endswith(".pjx")]
    if len(pjx) != 1:
        raise InputError(f"staubli: expected one .pjx project among the files, found {len(pjx)}.")
    folder = pjx[0].rsplit("/", 1)[0] + "/" if "/" in pjx[0] else ""
    try:
        proj = ET.fromstring(files[pjx[0]])
    except ET.ParseError as e:
        raise InputError(f"staubli: {pjx[0]!r} is not well-formed XML ({e}).") from None
    app = pjx[0].rsplit("/", 1)[-1][:-4]
    dfile = proj.find("p:Database/p:Data", _NS)
    if dfile is None:
        raise InputError(f"staubli: {pjx[0]!r} names no data file.")
    dname = folder + dfile.get("file", "")
    if dname not in files:
        raise InputError(f"staubli: data file {dname!r} is missing.")
    dtx = files[dname]
    if len(dtx) < 2_000_000:  # a full XML check where it is cheap; large files are read by the fast path only
        try:
            ET.fromstring(dtx)
        except ET.ParseError as e:
            raise InputError(f"staubli: {dname!r} is not well-formed XML ({e}).") from None
    r = _Reader(*_datas(dtx, dname))
    main: list[Any] = []
    subs: list[pg.Routine] = []
    comments: list[str] = []
    codes = [_code_of(files, folder, p.get("file", "")) for p in proj.iterfind("p:Programs/p:Program", _NS)]
    r.programs = {c[0] for c in codes}
    for pname, lines, where in codes:
        ins = r.routine(lines, pname, where)
        if pname == "start":
            while ins and type(ins[0]) is pg.Comment and not main:
                comments.append(ins.pop(0).text)
            main = ins
        elif pname != "stop":
            subs.append(pg.Routine(pname, ins))
    signals = {_port(r.links, n, "Q"): n for n in r.links if "%Q" in r.links[n]}
    return pg.Program(name=app, instructions=main, tools=list(r.tools.values()), work_objects=list(r.frames.values()),
                      subprograms=subs, brand=NAME, comments=comments, signals=signals, planned=False)


_NS = {"p": _NS_PJX, "d": _NS_DTX, "g": _NS_PGX}


def _code_of(files: Mapping[str, str], folder: str, fname: str) -> tuple[str, list[str], list[str]]:
    """The name, the code lines and where each stands (``<file> line <n>``) of one ``.pgx`` program."""
    text = files.get(folder + fname)
    if text is None:
        raise InputError(f"staubli: program file {folder + fname!r} is missing.")
    try:
        root = ET.fromstring(text)
    except ET.ParseError as e:
        raise InputError(f"staubli: {fname!r} is not well-formed XML ({e}).") from None
    pr = root.find("g:Program", _NS)
    code = pr.find("g:Code", _NS) if pr is not None else None
    if pr is None or code is None or code.text is None:
        raise InputError(f"staubli: {fname!r} has no program code.")
    start = text.find("<![CDATA[")
    first = text.count("\n", 0, start if start >= 0 else max(text.find("<Code"), 0)) + 1  # the line the code starts on
    lines = [(n, ln.strip()) for n, ln in enumerate(code.text.splitlines(), first) if ln.strip()]
    return pr.get("name", fname[:-4]), [ln for _, ln in lines], [f"{folder + fname} line {n}" for n, _ in lines]


class _Reader:
    """The data of a VAL3 application (tools, frames, points, mdesc, dio) and one parser per statement."""

    def __init__(self, values: dict[str, tuple[str, list[dict[str, str]]]], fast: dict[str, list[tuple[str, ...]]]
                 ) -> None:
        self.values, self.fast = values, fast
        self.tools = {n: pg.Tool(n, self.pose(v[0])) for n, (t, v) in values.items() if t == "tool" and v}
        self.frames = {n: pg.WorkObject(n, self.pose(v[0])) for n, (t, v) in values.items() if t == "frame" and v}
        self.links = {n: v[0].get("link", "") for n, (t, v) in values.items() if t == "dio" and v}
        self.arrays: dict[str, Any] = {}  # point / joint data converted at once on first use
        self.built: dict[str, list[tuple[Any, str | None]]] = {}
        self.speeds: dict[tuple[int, bool], pg.Speed] = {}
        self.zones: dict[int, pg.Zone] = {}
        self.programs: set[str] = set()  # the names a call may give
        self.where = ""

    @staticmethod
    def num(a: dict[str, str], k: str) -> float:
        try:
            return float(a[k])
        except (KeyError, ValueError):
            raise InputError(f"staubli: data value {a!r} has no number {k!r}.") from None

    def pose(self, a: dict[str, str]) -> NDArray[np.float64]:
        return spatial.pose_from_vendor(np.array([self.num(a, k) for k in ("x", "y", "z", "rx", "ry", "rz")]), "staubli")

    def array(self, n: str) -> Any:
        arr = self.arrays.get(n)
        if arr is None:
            typ, vals = self.values[n]
            if typ == "pointRx":
                try:
                    if n in self.fast:
                        V = np.array([r[1:7] for r in self.fast[n]], dtype=np.float64)
                    else:
                        V = np.array([[a["x"], a["y"], a["z"], a["rx"], a["ry"], a["rz"]] for a in vals],
                                     dtype=np.float64)
                except (KeyError, ValueError):
                    raise InputError(f"staubli: a value of {n!r} is not a point (x, y, z, rx, ry, rz).") from None
                arr = self.arrays[n] = spatial.pose_from_vendor(V.reshape(-1, 6), "staubli")
            else:
                js = sorted((k for k in vals[0] if re.fullmatch(r"j\d+", k)), key=lambda s: int(s[1:])) if vals else []
                try:
                    arr = self.arrays[n] = np.radians(np.array([[a[j] for j in js] for a in vals], dtype=np.float64))
                except (KeyError, ValueError):
                    raise InputError(f"staubli: a value of {n!r} is not a joint position.") from None
        return arr

    def build(self, n: str) -> list[tuple[Any, str | None]]:
        """Every target of data ``n`` at once (poses converted in one batch), with its work object."""
        typ, vals = self.values[n]
        A = self.array(n)
        if typ == "jointRx":
            nm = n if n != "jJoint" else None
            return [(pg.JointTarget(q, nm), None) for q in A]
        if typ != "pointRx":
            raise InputError(f"staubli: {n!r} is a {typ}, not a point or joint position.")
        nm = n if n != "pPoint" else None
        if n in self.fast:  # rows: key, x, y, z, rx, ry, rz, shoulder, elbow, wrist, fatherId
            return [(pg.Target(X, None, {"shoulder": r[7], "elbow": r[8], "wrist": r[9]}, nm),
                     None if r[10].startswith("world[") else r[10].split("[")[0]) for X, r in zip(A, self.fast[n],
                                                                                             strict=True)]
        out = []
        for X, a in zip(A, vals, strict=True):
            father = a.get("fatherId", "world[0]").split("[")[0]
            cfg = {"shoulder": a.get("shoulder", "ssame"), "elbow": a.get("elbow", "esame"),
                   "wrist": a.get("wrist", "wsame")}
            out.append((pg.Target(X, None, cfg, nm), father if father != "world" else None))
        return out

    def target(self, ref: str) -> tuple[Any, str | None]:
        m = _REF.match(ref.strip())
        if not m:
            raise InputError(f"staubli: cannot read the target {ref!r}.")
        return self.target_nk(m.group(1), int(m.group(2) or 0))

    def target_nk(self, n: str, k: int) -> tuple[Any, str | None]:
        b = self.built.get(n)
        if b is None:
            if n not in self.values:
                raise InputError(f"staubli: target {n!r} is not in the data file.")
            b = self.built[n] = self.build(n)
        if k >= len(b):
            raise InputError(f"staubli: {n}[{k}] is outside the data array.")
        return b[k]

    def mdesc(self, ref: str, is_j: bool) -> tuple[pg.Speed, pg.Zone]:
        m = _REF.match(ref.strip())
        if not m or m.group(1) not in self.values:
            raise InputError(f"staubli: unknown mdesc {ref!r}.")
        k = int(m.group(2) or 0)
        a = self.values[m.group(1)][1][k]
        sk = (k, is_j)
        if sk not in self.speeds:
            self.speeds[sk] = (pg.Speed(0.1, joint=self.num(a, "vel") / 100.0) if is_j
                               else pg.Speed(self.num(a, "tmax") / 1000.0, ori=math.radians(self.num(a, "rmax"))))
        if k not in self.zones:
            self.zones[k] = pg.FINE if a.get("blend", "off") == "off" else pg.Zone(self.num(a, "leave") / 1000.0)
        return self.speeds[sk], self.zones[k]

    def tool(self, ref: str) -> str:
        n = _REF.match(ref.strip())
        name = n.group(1) if n else ref
        if name not in self.tools:
            raise InputError(f"staubli: tool {ref!r} is not in the data file.")
        return name

    def routine(self, lines: list[str], pname: str, where: list[str]) -> list[Any]:
        """The instructions of one program's code, each statement read by the parser its pattern names."""
        out: list[Any] = []
        if not lines or lines[0] != "begin" or lines[-1] != "end":
            raise InputError(f"staubli: program {pname!r} must be 'begin' ... 'end'.")
        built = self.built
        cache: dict[tuple[str, str, str], tuple[Any, pg.Speed, pg.Zone, str]] = {}
        self.fast_cache = cache
        for k, ln in enumerate(lines[1:-1], 1):
            f = _FAST.match(ln)
            if f is not None:  # nTraj=movel(pPoint[12],tTool,mDesc[3]): one match, no splitting
                op, tn, ti, tool_ref, md_ref = f.groups()
                b = built.get(tn)
                i = int(ti) if ti is not None else 0
                t, wo = b[i] if b is not None and i < len(b) else self.target_nk(tn, i)
                c = cache.get((op, md_ref, tool_ref)) or self.move_kind(op, md_ref, tool_ref)
                out.append(c[0](t, c[1], c[2], c[3], wo))
                continue
            self.where = where[k]
            for rx, parse in _PARSERS:
                m = rx.fullmatch(ln)
                if m is not None:
                    ins = parse(self, m, ln)
                    if ins is not None:
                        out.append(ins)
                    break
            else:
                raise not_read(NAME, where[k], ln)
        return out

    def call(self, name: str) -> pg.Call:
        if name not in self.programs:
            raise unknown_routine(NAME, self.where, name)
        return pg.Call(name)

    def move_kind(self, op: str, md_ref: str, tool_ref: str) -> tuple[Any, pg.Speed, pg.Zone, str]:
        """The class, speed, zone and tool of the moves ``op(..., tool_ref, md_ref)`` (kept for the next ones)."""
        is_j = op == "movej"
        sz = self.mdesc(md_ref, is_j)
        c = self.fast_cache[(op, md_ref, tool_ref)] = (pg.MoveJ if is_j else pg.MoveL, sz[0], sz[1], self.tool(tool_ref))
        return c

    def move(self, m: re.Match[str], ln: str) -> Any:
        args = [s.strip() for s in re.split(r",(?![^\[]*\])", m.group(2))]
        op = m.group(1)
        if op == "movec":
            if len(args) != 4:
                raise InputError(f"staubli: {ln!r} needs via, end, tool, mdesc.")
            via, wo = self.target(args[0])
            end, _ = self.target(args[1])
            s, z = self.mdesc(args[3], False)
            return pg.MoveC(via, end, s, z, self.tool(args[2]), wo)
        if len(args) != 3:
            raise InputError(f"staubli: {ln!r} needs target, tool, mdesc.")
        t, wo = self.target(args[0])
        s, z = self.mdesc(args[2], op == "movej")
        return (pg.MoveJ if op == "movej" else pg.MoveL)(t, s, z, self.tool(args[1]), wo)


_PARSERS: tuple[tuple[re.Pattern[str], Callable[[_Reader, re.Match[str], str], Any]], ...] = (
    (re.compile(r"nTraj=(movej|movel|movec)\(([^)]*)\)"), _Reader.move),
    (re.compile(r"waitEndMove\(\)"), lambda r, m, ln: None),
    (re.compile(r"//.*"), lambda r, m, ln: pg.Comment(ln[2:].strip())),
    (re.compile(r"delay\(([-+0-9.]+)\)"), lambda r, m, ln: pg.WaitTime(float(m.group(1)))),
    (re.compile(r"wait\(([A-Za-z][A-Za-z0-9_]*)==(true|false)\)"),
     lambda r, m, ln: pg.WaitDI(_port(r.links, m.group(1), "I"), m.group(2) == "true")),
    (re.compile(r"([A-Za-z][A-Za-z0-9_]*)=(true|false)"),
     lambda r, m, ln: pg.SetDO(_port(r.links, m.group(1), "Q"), m.group(2) == "true")),
    (re.compile(r"call ([A-Za-z][A-Za-z0-9_]*)\(\)"), lambda r, m, ln: r.call(m.group(1))),
)
"""Statement pattern (the whole line) -> parser, tried in order."""


def _port(links: dict[str, str], name: str, kind: str) -> int:
    link = links.get(name)
    m = re.search(rf"%{kind}(\d+)$", link or "")
    if not m:
        raise InputError(f"staubli: dio {name!r} has no link RobSim can map to a port ({link!r}).")
    return int(m.group(1)) + 1


__all__ = ["NAME", "EXTENSIONS", "write", "read", "configs"]
