"""Mitsubishi MELFA-BASIC V / VI programs (``.prg``, CR750 / CR800, RT ToolBox): writer and reader.

Positions in mm and degrees (A, B, C about the fixed X, Y, Z), joints in degrees; the work object as
``Base`` (its inverse). What is written, the manual sections behind it and the choices made:
``docs/post/mitsubishi.md``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim import program as pg
from robsim import spatial
from robsim.errors import InputError
from robsim.post import PostOutput
from robsim.post._common import Namer, Num, Str, given_or_derived, no_gc, safe_text, table
from robsim.post._emit import Emitter
from robsim.post._language import Language, Limits
from robsim.post._read import floats, memo, not_read, roots, unknown_routine
from robsim.robots import flags as robot_flags

_VAR_LEN = 8
_MAX_MOVES = 2000
LANGUAGE = Language(name="mitsubishi", label="mitsubishi", extensions=(".prg",), brand="mitsubishi",
                    default_for=("mitsubishi",), limits=Limits(name_length=_VAR_LEN, moves=_MAX_MOVES), module=__name__)
NAME, EXTENSIONS = LANGUAGE.name, LANGUAGE.extensions

_MAX_STEP = 32767
_STEP_LEN = 127
_TEXT_LEN = _STEP_LEN - len(f"{_MAX_STEP} ' ")  # comment text of a step, whatever its number
_HEAD = " - RobSim"
_PROG_LEN = 12
_RESERVED = ("MOV MVS MVR MVR2 MVR3 MVC MVA SPD OVRD JOVRD CNT FINE DLY WAIT END TOOL BASE HLT CALLP GOTO GOSUB "
             "RETURN IF THEN ELSE FOR NEXT DEF REM ACCEL OADL HOPEN HCLOSE WTH WTHIF INV FRAM DIST PI "
             "P_CURR P_NBASE M_OUT M_IN").split()

def turns(q: NDArray[np.float64]) -> NDArray[np.int64]:
    """Turn number per joint (rad in, int out): k for ``-180 + 360 k < J <= 180 + 360 k`` (deg)."""
    return robot_flags.turn(np.degrees(q))


def flags(Q: NDArray[np.float64], bits: NDArray[np.int64]) -> NDArray[np.int64]:
    """(M, 2) FL1, FL2 of joint solutions ``Q`` (M, n) rad and arm bits ``(M, 3)``.

    FL1 = 4 RIGHT (shoulder bit 0) + 2 ABOVE (elbow bit 0) + 1 NONFLIP (wrist bit 0); FL2 one
    signed 4-bit turn count per axis, axis 1 in the lowest nibble. The rule of
    ``robsim.robots.flags`` (the one ``Robot.brand_config`` uses).
    """
    f = robot_flags.compute(LANGUAGE.brand, Q, bits)
    return np.stack([f["fl1"], f["fl2"]], axis=1)


def _target_flags(targets: list[pg.Target], Q: NDArray[np.float64], robot: Any) -> NDArray[np.int64]:
    """(M, 2) FL1, FL2 of Cartesian targets: their ``config['fl1'/'fl2']``, else from q and the arm bits."""
    def given(i: int, t: pg.Target) -> tuple[int, int] | None:
        c = t.config or {}
        return (int(c["fl1"]), int(c["fl2"])) if "fl1" in c and "fl2" in c else None

    got = given_or_derived(targets, Q, robot, NAME, "fl1", given, flags)
    return np.asarray(got, dtype=np.int64).reshape(len(targets), 2)


def _vals(V: NDArray[np.float64]) -> str:
    return table(Num(V[0:1], 3), ",", Num(V[1:2], 3), ",", Num(V[2:3], 3), ",", Num(V[3:4], 4), ",",
                 Num(V[4:5], 4), ",", Num(V[5:6], 4))


@no_gc
def write(program: pg.Program, *, robot: Any = None, max_moves: int = _MAX_MOVES, override: float = 100.0) -> PostOutput:
    """Write ``program`` as MELFA-BASIC programs: ``{"<NAME>.prg": text, ...}`` plus notes.

    Parameters
    ----------
    program : Program
    robot : robsim.robots.Robot, optional
        For configuration flags missing on targets.
    max_moves : int
        Moves per program before it is split into sub-programs run with ``CallP``.
    override : float
        ``Ovrd`` written at the start, % (1..100).
    """
    program.check_values()
    if int(max_moves) < 1:
        raise InputError(f"mitsubishi: max_moves must be >= 1, got {max_moves!r}.")
    if not (0 < override <= 100):
        raise InputError(f"mitsubishi: override must be in (0, 100] %, got {override!r}.")
    notes: list[str] = []
    w = _Writer(program, robot, notes, override)
    pnamer = Namer(NAME, _PROG_LEN, upper=True, allow_underscore=False, notes=notes)
    main = pnamer.legal(program.name, "program", prefix="P")
    w.calls = {r.name: pnamer.legal(r.name, "sub-program", prefix="P") for r in program.subprograms}
    split = w.split_all([(main, program.instructions), *((w.calls[r.name], r.instructions)
                                                         for r in program.subprograms)], max_moves,
                        lambda name, k: pnamer.legal(f"{name[: _PROG_LEN - 3]}{k + 1:03d}", "sub-program", prefix="P"),
                        runs="runs with CallP")
    files = {f"{pname}.prg": w.program_text(pname, instrs, pname == main) for pname, instrs in split}
    if program.tools:
        notes.append("mitsubishi: tool load (mass, centre of mass) is not part of the program; set it on the "
                     "controller; orientation speed (Speed.ori) is not written: Spd is the TCP speed.")
    return PostOutput(files, notes)


class _Writer(Emitter):
    """MELFA-BASIC programs: numbered steps, one method per instruction, the position variables after ``End``."""

    LABEL, LIMITS = LANGUAGE.label, LANGUAGE.limits
    CALL = 'CallP "{}"'
    COMMENT = ("' {}", _TEXT_LEN, "")
    WAIT = ("Dly {}", 2)
    OUTPUT = ("M_Out({2})={1}", ("0", "1"))
    INPUT = ("Wait M_In({2})={1}", ("0", "1"))
    MODAL = ("tool", "wobj")

    def __init__(self, program: pg.Program, robot: Any, notes: list[str], override: float) -> None:
        super().__init__(program, robot, notes)
        self.override = override
        self.vnamer = Namer(NAME, _VAR_LEN, _RESERVED, upper=True, allow_underscore=False, notes=notes)
        self.tools = {t.name: t for t in program.tools}
        self.wobjs = {w.name: w for w in program.work_objects}

    def _variables(self, instrs: list[Any]) -> tuple[list[pg.Target], list[pg.JointTarget]]:
        """The targets of one program (by identity) and their variable names."""
        cart: list[pg.Target] = []
        joint: list[pg.JointTarget] = []
        self.ref: dict[int, int] = {}
        for ins in instrs:
            ts = (ins.via, ins.end) if type(ins) is pg.MoveC else ((ins.target,) if type(ins) in (pg.MoveJ, pg.MoveL) else ())
            for t in ts:
                if id(t) not in self.ref:
                    if type(t) is pg.JointTarget:
                        self.ref[id(t)] = len(joint)
                        joint.append(t)
                    else:
                        self.ref[id(t)] = len(cart)
                        cart.append(t)
        local = Namer(NAME, _VAR_LEN, _RESERVED, upper=True, allow_underscore=False, notes=self.notes)
        local.used = set(self.vnamer.used)
        local._memo = dict(self.vnamer._memo)  # the same user name gets the same variable in every part
        self.pn = [self._var(local, t, "P", "position variable") for t in cart]
        self.jn = [self._var(local, t, "J", "joint variable") for t in joint]
        return cart, joint

    @staticmethod
    def _var(namer: Namer, t: Any, letter: str, what: str) -> str:
        if t.name is None:
            return namer.next(letter)
        u = t.name.upper()  # MELFA reads names in upper case: no note for case alone
        # one variable per point, even if two share a name
        return namer.legal(u if u.startswith(letter) else letter + u, what, prefix=letter, key=id(t))

    def var(self, t: Any) -> str:
        return self.jn[self.ref[id(t)]] if type(t) is pg.JointTarget else self.pn[self.ref[id(t)]]

    def program_text(self, pname: str, instrs: list[Any], is_main: bool) -> str:
        cart, joint = self._variables(instrs)
        steps: list[str] = []
        if is_main:
            steps.append("' " + safe_text(self.program.name, max_len=_TEXT_LEN - len(_HEAD)) + _HEAD)
            steps += ["' " + self.text(c, _TEXT_LEN) for c in self.program.comments]
        steps.append("Ovrd " + table(Num(np.array([self.override]), 0)))
        self.base_set = False
        self.prev: Any = None
        steps += self.walk(instrs)
        if self.base_set and self.modal.get("wobj") is not None:
            steps.append("Base P_NBase")
        steps.append("End")
        if len(steps) > _MAX_STEP:
            raise InputError(f"mitsubishi: program {pname!r} needs {len(steps)} steps, more than {_MAX_STEP}; "
                             f"lower max_moves.")
        body = table(Num(np.arange(1, len(steps) + 1), 0), " ", Str(steps), "\n") if steps else ""
        longest = max(range(len(steps)), key=lambda i: len(str(i + 1)) + 1 + len(steps[i]))
        n_chars = len(str(longest + 1)) + 1 + len(steps[longest])
        if n_chars > _STEP_LEN:
            raise InputError(f"mitsubishi: step {longest + 1} of {pname!r} has {n_chars} characters, more than the "
                             f"{_STEP_LEN} a MELFA step holds: {steps[longest][:40]!r}...")
        return (body + self._positions(cart, joint)).replace("\n", "\r\n")

    def _positions(self, cart: list[pg.Target], joint: list[pg.JointTarget]) -> str:
        """The position and joint variables after ``End``, as RT ToolBox saves them."""
        tail = ""
        if cart:
            XC = np.asarray([t.X for t in cart], dtype=np.float64)
            nan = np.full(self.program.dof, np.nan)  # read-back targets have no joint solution: their flags are used
            QC = np.asarray([nan if t.q is None else t.q for t in cart], dtype=np.float64)
            V = spatial.vendor_from_pose(XC, "mitsubishi")
            F = _target_flags(cart, QC, self.robot)
            tail += table(Str(self.pn), "=(", Num(V[:, 0], 3), ",", Num(V[:, 1], 3), ",", Num(V[:, 2], 3), ",",
                          Num(V[:, 3], 4), ",", Num(V[:, 4], 4), ",", Num(V[:, 5], 4), ")(", Num(F[:, 0], 0), ",",
                          Num(F[:, 1], 0), ")\n")
        if joint:
            D = np.degrees(np.asarray([t.q for t in joint], dtype=np.float64))
            cols: list[Any] = [Str(self.jn), "=("]
            for j in range(D.shape[1]):
                cols += [Num(D[:, j], 4), "," if j < D.shape[1] - 1 else ")\n"]
            tail += table(*cols)
        return tail

    def tool(self, ins: Any) -> None:
        self.put(f"Tool ({_vals(spatial.vendor_from_pose(self.tools[ins.tool].X_FT, 'mitsubishi'))})")

    def wobj(self, ins: Any) -> None:
        if ins.wobj is None:
            self.put("Base P_NBase")
            return
        v = spatial.vendor_from_pose(spatial.invert(self.wobjs[ins.wobj].X_BO), "mitsubishi")
        self.put(f"Base ({_vals(v)})")
        self.base_set = True

    def move(self, ins: Any, m: int) -> None:
        cls = type(ins)
        if cls is pg.MoveJ:
            j = min(max(ins.speed.joint * 100.0, 0.01), 100.0)
            if self.changed("jovrd", j):
                self.put("JOvrd " + table(Num(np.array([j]), 2)))
        else:
            v = ins.speed.tcp * 1000.0
            if self.changed("spd", v):
                self.put("Spd " + table(Num(np.array([v]), 2)))
        r = ins.zone.radius * 1000.0
        if self.changed("cnt", r):
            self.put("Cnt 0" if ins.zone.fine else f"Cnt 1,{table(Num(np.array([r]), 3))},{table(Num(np.array([r]), 3))}")
        if cls is pg.MoveC:
            if self.prev is None or type(self.prev) is pg.JointTarget:
                raise InputError("mitsubishi: an Mvr arc needs a Cartesian start position; the move before the "
                                 "circle must end at a Cartesian target.")
            self.put(f"Mvr {self.var(self.prev)},{self.var(ins.via)},{self.var(ins.end)}")
            self.prev = ins.end
        else:
            self.put(f"{'Mov' if cls is pg.MoveJ else 'Mvs'} {self.var(ins.target)}")
            self.prev = ins.target

    def port(self, port: int, out: bool) -> None:
        if out and port < 0:
            raise InputError(f"mitsubishi: output port must be >= 0, got {port}.")

    def timeout(self, ins: pg.WaitDI) -> None:
        self.notes.append(f"mitsubishi: wait for input {ins.port} written without its {ins.timeout:g} s timeout.")


# --------------------------------------------------------------------------------------------
# reader

_STEP = re.compile(r"(\d+) (.*)$")
_PDEF = re.compile(r"(P[A-Z0-9]*)=\(([^)]*)\)\((\d+),(\d+)\)$")
_JDEF = re.compile(r"(J[A-Z0-9]*)=\(([^)]*)\)$")


@no_gc
def read(files: Mapping[str, str]) -> pg.Program:
    """Parse MELFA-BASIC programs written by :func:`write` back into a Program (``planned=False``).

    Positions carry ``config={"fl1": ..., "fl2": ...}``; their joint solution is resolved by the
    virtual controller. The main program is the one no other program runs with ``CallP``.
    """
    progs = {fname.rsplit("/", 1)[-1][:-4]: _program(fname, text) for fname, text in sorted(files.items())
             if fname.lower().endswith(".prg")}
    if not progs:
        raise InputError("mitsubishi: no .prg program among the files.")
    called = {s[7:-1] for st, *_ in progs.values() for s in st if s.startswith('CallP "')}
    mains = roots(progs, called)
    if len(mains) != 1:
        raise InputError(f"mitsubishi: cannot tell the main program: {', '.join(mains) or 'every program is called'}.")
    jsizes = {d[1].size for _, defs, _ in progs.values() for d in defs.values() if d[0] == "J"}
    r = _Reader(set(progs))
    main = r.routine(mains[0], *progs[mains[0]], header=True)
    subs = [pg.Routine(p, r.routine(p, *progs[p])) for p in progs if p != mains[0]]
    return pg.Program(name=mains[0], instructions=main, tools=list(r.tools.values()), work_objects=list(r.wobjs.values()),
                      subprograms=subs, brand=NAME, dof=jsizes.pop() if len(jsizes) == 1 else 6,
                      comments=[c for c in r.comments if c], planned=False)


def _program(fname: str, text: str) -> tuple[list[str], dict[str, Any], list[str]]:
    """The steps of one ``.prg`` file (numbers dropped), its position and joint variables, and where
    every step stands (``<file> line <n>``)."""
    steps: list[str] = []
    where: list[str] = []
    pdefs: list[tuple[str, ...]] = []
    jdefs: list[tuple[str, ...]] = []
    last = 0
    for n, ln in enumerate(text.splitlines(), 1):
        if ln[:1] == "P":
            m = _PDEF.match(ln.strip())
            if m is None:
                raise InputError(f"mitsubishi: {fname!r}: cannot read the position {ln!r}.")
            pdefs.append(m.groups())
            continue
        ln = ln.strip()
        if not ln:
            continue
        m = _STEP.match(ln)
        if m and ln[:1].isdigit():
            k = int(m.group(1))
            if k <= last:
                raise InputError(f"mitsubishi: {fname!r}: step numbers must increase ({k} after {last}).")
            last = k
            steps.append(m.group(2).strip())
            where.append(f"{fname} line {n}")
            continue
        m = _JDEF.match(ln)
        if not m:
            raise InputError(f"mitsubishi: {fname!r}: cannot read the line {ln!r}.")
        jdefs.append(m.groups())
    # positions and joints converted at once
    defs: dict[str, Any] = {}
    if pdefs:
        V = floats(",".join(",".join(d[1].split(",")[:6]) for d in pdefs).split(","),
                   f"mitsubishi: {fname!r}: a position is not (X,Y,Z,A,B,C).", (len(pdefs), 6))
        XP = spatial.pose_from_vendor(V, "mitsubishi")
        for k, d in enumerate(pdefs):
            defs[d[0]] = ("P", XP[k], int(d[2]), int(d[3]))
    for nm, vals in jdefs:
        defs[nm] = ("J", np.radians(floats(vals.split(","), f"mitsubishi: {fname!r}: joint variable {nm} is not numbers.")))
    return steps, defs, where


def _nums(s: str) -> NDArray[np.float64]:
    m = re.fullmatch(r"\(([^)]*)\)", s.strip())
    if not m:
        raise InputError(f"mitsubishi: expected a position constant, got {s!r}.")
    return np.array(m.group(1).split(","), dtype=np.float64)


class _Reader:
    """The state MELFA steps set (Tool, Base, JOvrd, Spd, Cnt) and one parser per command."""

    def __init__(self, programs: set[str]) -> None:
        self.programs = programs  # the names a CallP may give
        self.tools: dict[tuple[float, ...], pg.Tool] = {}
        self.wobjs: dict[tuple[float, ...], pg.WorkObject] = {}
        self.speeds: dict[tuple[str, float], pg.Speed] = {}
        self.zones: dict[float, pg.Zone] = {0.0: pg.FINE}
        self.comments: list[str] = []
        self.cache: dict[str, pg.Target | pg.JointTarget] = {}

    def target(self, nm: str) -> Any:
        t = self.cache.get(nm)
        if t is None:
            d = self.defs.get(nm)
            if d is None:
                raise InputError(f"mitsubishi: program {self.pname!r} uses {nm!r}, which is not defined after End.")
            t = pg.JointTarget(d[1], nm) if d[0] == "J" else pg.Target(d[1], None, {"fl1": d[2], "fl2": d[3]}, nm)
            self.cache[nm] = t
        return t

    def routine(self, pname: str, steps: list[str], defs: dict[str, Any], where: list[str], header: bool = False
                ) -> list[Any]:
        """The instructions of one program's steps, each read by the parser of its command
        (``header``: the main program, whose leading comments are the program's)."""
        self.pname, self.defs, self.cache = pname, defs, {}
        self.st: dict[str, Any] = {"tool": None, "wobj": None, "jovrd": 100.0, "spd": 100.0, "cnt": 0.0}
        out: list[Any] = []
        for s, w in zip(steps, where, strict=True):
            self.where = w
            cmd, _, arg = s.partition(" ")
            if s.startswith("'"):
                if not header:
                    out.append(pg.Comment(s[1:].strip()))
                elif not s.endswith(" - RobSim"):
                    self.comments.append(s[1:].strip())
                continue
            header = False
            if cmd == "End":
                break
            parse = _PARSERS.get(cmd)
            if parse is None and (m := re.fullmatch(r"M_Out\((\d+)\)=([01])", s)) is not None:
                out.append(pg.SetDO(int(m.group(1)), m.group(2) == "1"))
                continue
            ins = parse(self, s, arg) if parse is not None else False
            if ins is False:
                raise not_read(NAME, self.where, s, "step")
            if ins is not None:
                out.append(ins)
        return out

    def call(self, name: str) -> pg.Call:
        if name not in self.programs:
            raise unknown_routine(NAME, self.where, name)
        return pg.Call(name)

    def tool(self, s: str, arg: str) -> None:
        v = _nums(arg)
        t = memo(self.tools, tuple(np.round(v, 6)),
                 lambda: pg.Tool(f"tool{len(self.tools) + 1}", spatial.pose_from_vendor(v, "mitsubishi")))
        self.st["tool"] = t.name

    def base(self, s: str, arg: str) -> None:
        if arg.strip() == "P_NBase":
            self.st["wobj"] = None
            return
        v = _nums(arg)
        w = memo(self.wobjs, tuple(np.round(v, 6)), lambda: pg.WorkObject(
            f"work{len(self.wobjs) + 1}", spatial.invert(spatial.pose_from_vendor(v, "mitsubishi"))))
        self.st["wobj"] = w.name

    def set(self, s: str, arg: str) -> None:
        """JOvrd, Spd: the joint override or the TCP speed of the moves that follow."""
        self.st["jovrd" if s.startswith("JOvrd") else "spd"] = float(arg)

    def cnt(self, s: str, arg: str) -> None:
        a = arg.split(",")
        self.st["cnt"] = 0.0 if int(a[0]) == 0 else float(a[1])

    def move(self, s: str, arg: str) -> Any:
        st = self.st
        if st["tool"] is None:
            key = (0.0,) * 6
            self.tools.setdefault(key, pg.Tool("tool0"))
            st["tool"] = self.tools[key].name
        z = self.zones.get(st["cnt"]) or self.zones.setdefault(st["cnt"], pg.Zone(st["cnt"] / 1000.0))
        cmd = s.partition(" ")[0]
        if cmd == "Mov":
            k = ("J", st["jovrd"])
            sp = self.speeds.get(k) or self.speeds.setdefault(k, pg.Speed(0.1, joint=st["jovrd"] / 100.0))
            return pg.MoveJ(self.target(arg.strip()), sp, z, st["tool"], st["wobj"])
        k = ("L", st["spd"])
        sp = self.speeds.get(k) or self.speeds.setdefault(k, pg.Speed(st["spd"] / 1000.0))
        if cmd == "Mvs":
            return pg.MoveL(self.target(arg.strip()), sp, z, st["tool"], st["wobj"])
        a = [x.strip() for x in arg.split(",")]
        if len(a) != 3:
            raise InputError(f"mitsubishi: {s!r}: Mvr needs start, via and end.")
        return pg.MoveC(self.target(a[1]), self.target(a[2]), sp, z, st["tool"], st["wobj"])

    def wait(self, s: str, arg: str) -> pg.WaitDI | bool:
        m = re.fullmatch(r"Wait M_In\((\d+)\)=([01])", s)
        return pg.WaitDI(int(m.group(1)), m.group(2) == "1") if m is not None else False


_PARSERS: dict[str, Callable[[_Reader, str, str], Any]] = {
    "Tool": _Reader.tool, "Base": _Reader.base, "Ovrd": lambda r, s, arg: None, "JOvrd": _Reader.set,
    "Spd": _Reader.set, "Cnt": _Reader.cnt, "Mov": _Reader.move, "Mvs": _Reader.move, "Mvr": _Reader.move,
    "Dly": lambda r, s, arg: pg.WaitTime(float(arg)), "Wait": _Reader.wait,
    "CallP": lambda r, s, arg: r.call(arg.strip().strip('"')),
}
"""Command -> parser (None: a setting, False: not the form this post writes); ``M_Out(n)=v`` is read apart."""


__all__ = ["NAME", "EXTENSIONS", "write", "read", "flags", "turns"]
