"""TOY: a tenth controller language that lives outside the package (``tests/post/test_post_registry.py``).

It shows what a new language needs: one module with a ``LANGUAGE`` declaration, ``write`` and
``read``, plus the flag rule of its maker, registered with ``robsim.post.register`` and
``robsim.robots.flags.register``; no other RobSim file changes.

A TOY program is one text file, one instruction per line, millimetres and degrees::

    TOY <program>
    ; <header comment>
    TOOL <name> <x y z mm> <qw qx qy qz> <mass kg>
    WOBJ <name> <x y z mm> <qw qx qy qz>              # the work object in the robot base
    SPEED <name> <tcp mm/s> <ori deg/s> <joint %>
    ZONE <name> <radius mm>
    MOVEJ <speed> <zone> <tool> <wobj|-> J <name|-> <joints deg>
    MOVEJ|MOVEL <speed> <zone> <tool> <wobj|-> P <name|-> <x y z mm> <qw qx qy qz> ARM <n> SIGNS <n>
    DO <port> <0|1> <delay s>
    WAIT <s>
    DI <port> <0|1> <timeout s>
    ; <comment>
    END

Configuration (brand ``toyco``): ``ARM`` is the IK branch ``4 shoulder + 2 elbow + wrist`` and
``SIGNS`` has bit i set when joint i + 1 is negative.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim import spatial as sp
from robsim.errors import InputError
from robsim.post import Language, Limits, PostOutput
from robsim.program import (
    Comment,
    JointTarget,
    MoveJ,
    MoveL,
    Program,
    SetDO,
    Speed,
    Target,
    Tool,
    WaitDI,
    WaitTime,
    WorkObject,
    Zone,
)
from robsim.robots.flags import sign_bits

BRAND = "toyco"

LANGUAGE = Language(name="toy", label="TOY", extensions=(".toy",), brand=BRAND, default_for=(BRAND,),
                    limits=Limits(name_length=16), module=__name__)


def flag_rule(Q: NDArray[np.float64], bits: NDArray[np.int64]) -> dict[str, NDArray]:
    """The toyco maker's configuration data: ``arm`` (the IK branch) and ``signs`` (joint sign bits)."""
    return {"arm": bits @ np.array([4, 2, 1]), "signs": sign_bits(Q)}


def _name(text: str | None) -> str:
    if not text:
        return "-"
    out = re.sub(r"[^A-Za-z0-9_]", "_", text.strip())[: LANGUAGE.limits.name_length]
    return out if out and out[0].isalpha() else "n" + out[:-1]


def _pose(X: NDArray[np.float64]) -> str:
    p, q = X[:3, 3] * 1000.0, sp.quat_from_matrix(X[:3, :3])
    return " ".join(f"{v:.4f}" for v in p) + " " + " ".join(f"{v:.9f}" for v in q)


def _flags(t: Target, robot: Any) -> dict[str, Any]:
    c = t.config or {}
    if "arm" in c and "signs" in c:
        return c
    if robot is None or t.q is None:
        raise InputError(f"TOY: target {t.name!r} has no ARM/SIGNS flags; pass robot= to derive them.")
    return robot.brand_config(np.asarray(t.q), brand=BRAND)


def write(program: Program, *, robot: Any = None, **options: Any) -> PostOutput:
    """The program as one ``<name>.toy`` file."""
    if options:
        raise InputError(f"TOY: unknown option(s) {', '.join(sorted(options))}.")
    lines = [f"TOY {_name(program.name)}", *(f"; {c}" for c in program.comments)]
    lines += [f"TOOL {_name(t.name)} {_pose(t.X_FT)} {t.mass:.4f}" for t in program.tools]
    lines += [f"WOBJ {_name(w.name)} {_pose(w.X_BO)}" for w in program.work_objects]
    speeds: dict[str, Speed] = {}
    zones: dict[str, Zone] = {}
    body: list[str] = []
    for ins in program.flat():
        cls = type(ins)
        if cls in (MoveJ, MoveL):
            sn, zn = _name(ins.speed.name or f"v{len(speeds)}"), _name(ins.zone.name or f"z{len(zones)}")
            speeds.setdefault(sn, ins.speed)
            zones.setdefault(zn, ins.zone)
            head = f"{'MOVEJ' if cls is MoveJ else 'MOVEL'} {sn} {zn} {_name(ins.tool)} {_name(ins.wobj)}"
            t = ins.target
            if type(t) is JointTarget:
                body.append(f"{head} J {_name(t.name)} " + " ".join(f"{v:.6f}" for v in np.degrees(t.q)))
            else:
                f = _flags(t, robot)
                body.append(f"{head} P {_name(t.name)} {_pose(t.X)} ARM {int(f['arm'])} SIGNS {int(f['signs'])}")
        elif cls is SetDO:
            body.append(f"DO {int(ins.port)} {int(bool(ins.value))} {ins.delay:.4f}")
        elif cls is WaitTime:
            body.append(f"WAIT {ins.seconds:.4f}")
        elif cls is WaitDI:
            body.append(f"DI {int(ins.port)} {int(bool(ins.value))} {ins.timeout:.4f}")
        elif cls is Comment:
            body.append(f"; {' '.join(ins.text.split())}")
        else:
            raise InputError(f"TOY: {cls.__name__} is not part of the TOY language.")
    lines += [f"SPEED {n} {s.tcp * 1000.0:.4f} {np.degrees(s.ori):.4f} {s.joint * 100.0:.4f}" for n, s in speeds.items()]
    lines += [f"ZONE {n} {z.radius * 1000.0:.4f}" for n, z in zones.items()]
    return PostOutput({f"{_name(program.name)}.toy": "\n".join([*lines, *body, "END"]) + "\n"})


def _X(v: list[str]) -> NDArray[np.float64]:
    a = np.array(v, dtype=np.float64)
    return sp.pose(sp.matrix_from_quat(a[3:7]), a[:3] / 1000.0)


def read(files: Mapping[str, str]) -> Program:
    """Parse a ``.toy`` file back into a Program (poses and flags; the VC resolves the joints)."""
    (fname, text), = files.items()
    lines = text.splitlines()
    if not lines or not lines[0].startswith("TOY "):
        raise InputError(f"TOY: {fname}: the first line must be 'TOY <name>'.")
    tools, wobjs, speeds, zones = {}, {}, {}, {}
    instructions: list[Any] = []
    comments: list[str] = []
    dof = 6
    for n, line in enumerate(lines[1:], start=2):
        w = line.split()
        try:
            if not w or w[0] == "END":
                continue
            if w[0] == ";":  # before the first instruction: a header comment
                if instructions:
                    instructions.append(Comment(line[2:]))
                else:
                    comments.append(line[2:])
            elif w[0] == "TOOL":
                tools[w[1]] = Tool(w[1], X_FT=_X(w[2:9]), mass=float(w[9]))
            elif w[0] == "WOBJ":
                wobjs[w[1]] = WorkObject(w[1], X_BU=_X(w[2:9]))
            elif w[0] == "SPEED":
                speeds[w[1]] = Speed(float(w[2]) / 1000.0, np.radians(float(w[3])), float(w[4]) / 100.0, w[1])
            elif w[0] == "ZONE":
                zones[w[1]] = Zone(float(w[2]) / 1000.0, w[1])
            elif w[0] in ("MOVEJ", "MOVEL"):
                name = None if w[6] == "-" else w[6]
                if w[5] == "J":
                    q = np.radians(np.array(w[7:], dtype=np.float64))
                    dof, target = len(q), JointTarget(q, name)
                else:
                    target = Target(_X(w[7:14]), None, {"arm": int(w[15]), "signs": int(w[17])}, name)
                cls = MoveJ if w[0] == "MOVEJ" else MoveL
                instructions.append(cls(target, speeds[w[1]], zones[w[2]], w[3], None if w[4] == "-" else w[4]))
            elif w[0] == "DO":
                instructions.append(SetDO(int(w[1]), w[2] == "1", float(w[3])))
            elif w[0] == "WAIT":
                instructions.append(WaitTime(float(w[1])))
            elif w[0] == "DI":
                instructions.append(WaitDI(int(w[1]), w[2] == "1", float(w[3])))
            else:
                raise InputError(f"TOY: {fname} line {n}: unknown instruction {w[0]!r}.")
        except (IndexError, KeyError, ValueError) as e:
            raise InputError(f"TOY: {fname} line {n}: cannot read {line!r} ({e}).") from None
    return Program(lines[0][4:], instructions, tools=list(tools.values()), work_objects=list(wobjs.values()),
                   brand=LANGUAGE.name, dof=dof, comments=comments, planned=False)
