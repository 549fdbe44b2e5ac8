"""Helpers shared by the post modules: legal names, safe text, vectorised number formatting.

Formatting
----------
:func:`table` renders N lines at once from a template of literal pieces and columns, without a
Python loop over the points: every column is turned into a ``(N, width)`` byte matrix (numbers by
integer arithmetic on their rounded digits, names as fixed-width byte strings) padded with NUL
bytes, the blocks are concatenated and the padding is dropped in one mask operation. Numbers are
written in fixed point, ``-`` for negatives, never ``-0.000``, never exponent notation::

    table("p", Int(idx), " := [", Num(x, 3), ", ", Num(y, 3), "];\\n")

Rounding is ``rint(|v| * 10**d)`` (ties to even on the scaled value), so the text reads back to
the value within half a unit of the last digit.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from robsim.errors import InputError
from robsim.post._language import registry
from robsim.program import no_gc  # the posts pause the GC the way the program builder does

__all__ = ["no_gc", "Num", "Int", "Str", "table", "fmt", "Namer", "safe_text", "parse_floats", "check_range", "given_or_derived",
           "target_configs", "arm_bits"]


# --------------------------------------------------------------------------------------------
# bulk work


# --------------------------------------------------------------------------------------------
# vectorised formatting


@dataclass(frozen=True, slots=True)
class Num:
    """A float column (N,) written with ``decimals`` digits after the point."""

    values: ArrayLike
    decimals: int = 3


@dataclass(frozen=True, slots=True)
class Int:
    """An integer column (N,)."""

    values: ArrayLike


@dataclass(frozen=True, slots=True)
class Str:
    """A column of N ASCII strings (legal names: no NUL bytes)."""

    values: Sequence[str] | NDArray[Any]


def _digits(k: NDArray[np.int64], neg: NDArray[np.bool_], decimals: int) -> NDArray[np.uint8]:
    """(N, W) bytes of ``±k / 10**decimals`` in fixed point, NUL-padded on the left."""
    N = k.shape[0]
    kmax = int(k.max()) if N else 0
    ndig = max(decimals + 1, len(str(kmax)))
    pw = 10 ** np.arange(ndig - 1, -1, -1, dtype=np.int64)
    dig = (k[:, None] // pw[None, :]) % 10
    ch = (dig + 48).astype(np.uint8)
    n_int = ndig - decimals
    if n_int > 1:
        lead = np.cumsum(dig[:, : n_int - 1] != 0, axis=1) == 0
        ch[:, : n_int - 1][lead] = 0
    sign = np.where(neg, 45, 0).astype(np.uint8)[:, None]
    if decimals == 0:
        return np.concatenate([sign, ch], axis=1)
    dot = np.full((N, 1), 46, dtype=np.uint8)
    return np.concatenate([sign, ch[:, :n_int], dot, ch[:, n_int:]], axis=1)


def _num_block(values: ArrayLike, decimals: int) -> NDArray[np.uint8]:
    v = np.asarray(values, dtype=np.float64).reshape(-1)
    if not np.all(np.isfinite(v)):
        raise InputError("a value to write is not finite (NaN or infinity).")
    scaled = np.rint(np.abs(v) * (10.0 ** decimals))
    if scaled.size and scaled.max() >= 9e18:
        raise InputError(f"a value to write is too large for fixed point: {float(np.abs(v).max())!r}.")
    k = scaled.astype(np.int64)
    return _digits(k, (v < 0) & (k != 0), decimals)


def _int_block(values: ArrayLike) -> NDArray[np.uint8]:
    v = np.asarray(values).reshape(-1).astype(np.int64)
    return _digits(np.abs(v), v < 0, 0)


def _str_block(values: Sequence[str] | NDArray[Any], N: int) -> NDArray[np.uint8]:
    a = np.asarray(values, dtype="S") if not (isinstance(values, np.ndarray) and values.dtype.kind == "S") else values
    if a.shape != (N,):
        raise InputError(f"a text column has {a.shape[0] if a.ndim else 1} entries, expected {N}.")
    w = a.dtype.itemsize
    return np.frombuffer(a.tobytes(), dtype=np.uint8).reshape(N, w) if w else np.zeros((N, 0), np.uint8)


def table(*parts: str | Num | Int | Str, n: int | None = None) -> str:
    """Render N lines from literal strings and columns; see the module docstring.

    ``n`` gives N when no part is a column (then every line is the literal text).
    """
    N = n
    for p in parts:
        if isinstance(p, (Num, Int)):
            N = int(np.size(p.values))
            break
        if isinstance(p, Str):
            N = len(p.values)
            break
    if N is None:
        raise InputError("table() needs at least one column or n=.")
    if N == 0:
        return ""
    blocks: list[NDArray[np.uint8]] = []
    for p in parts:
        if isinstance(p, str):
            if p:
                b = np.frombuffer(p.encode("ascii"), dtype=np.uint8)
                blocks.append(np.broadcast_to(b, (N, b.size)))
        elif isinstance(p, Num):
            blocks.append(_num_block(p.values, p.decimals))
        elif isinstance(p, Int):
            blocks.append(_int_block(p.values))
        else:
            blocks.append(_str_block(p.values, N))
    M = np.concatenate(blocks, axis=1).ravel()
    return M[M != 0].tobytes().decode("ascii")


def fmt(v: float, decimals: int = 3) -> str:
    """One number in the same fixed-point format as :class:`Num` (for header lines)."""
    return table(Num(np.array([v]), decimals))


# --------------------------------------------------------------------------------------------
# names and text

_NOT_ID = re.compile(r"[^A-Za-z0-9_]+")


class Namer:
    """Makes user names legal identifiers for one controller, unique, and reports each change.

    Parameters
    ----------
    lang : str
        Language name used in the notes.
    max_len : int
        Maximum identifier length.
    reserved : iterable of str
        Reserved words (compared case-insensitively when ``case_insensitive``).
    case_insensitive : bool
        Whether the language treats ``Foo`` and ``FOO`` as the same name.
    upper : bool
        Write names in upper case (Fanuc program names, JBI jobs).
    extra : str
        Characters legal besides letters, digits and ``_`` (e.g. ``$`` in KRL is *not* offered:
        ``$`` names are system variables).
    notes : list of str
        Where the changes are reported.
    """

    def __init__(self, lang: str, max_len: int, reserved: Iterable[str] = (), *, case_insensitive: bool = True,
                 upper: bool = False, allow_underscore: bool = True, notes: list[str] | None = None) -> None:
        self.lang = lang
        self.max_len = max_len
        self.ci = case_insensitive
        self.upper = upper
        self.allow_us = allow_underscore
        self.reserved = {r.lower() if case_insensitive else r for r in reserved}
        self.used: set[str] = set()
        self.notes = notes if notes is not None else []
        self._memo: dict[tuple[str, str], str] = {}
        self.counters: dict[str, int] = {}

    def _key(self, s: str) -> str:
        return s.lower() if self.ci else s

    def reserve(self, *names: str) -> None:
        """Mark names as taken (names the post itself writes)."""
        for s in names:
            self.used.add(self._key(s))

    def next(self, prefix: str) -> str:
        """The first free ``<prefix><k>`` after the last one this namer gave for ``prefix``; now taken."""
        k, used, ci = self.counters.get(prefix, 0) + 1, self.used, self.ci
        s = f"{prefix}{k}"
        while (s.lower() if ci else s) in used:
            k += 1
            s = f"{prefix}{k}"
        self.counters[prefix] = k
        used.add(s.lower() if ci else s)
        return s

    def legal(self, name: str, what: str, *, prefix: str = "x", key: Any = None) -> str:
        """The legal, unique identifier for ``name``.

        The same name and kind give the same answer, unless ``key`` tells the objects apart: two
        different objects with one user name (two speeds both called ``vMove``, two targets both
        called ``p``) get two identifiers, because a controller refuses two declarations of one name.
        """
        mkey = (what, name if key is None else key)
        memo = self._memo.get(mkey)
        if memo is not None:
            return memo
        s = _NOT_ID.sub("_", name.encode("ascii", "replace").decode("ascii").replace("?", "_"))
        if not self.allow_us:
            s = s.replace("_", "")
        s = s.strip("_") if self.allow_us else s
        if not s or not s[0].isalpha():
            s = prefix + ("_" if self.allow_us and s else "") + s
        if self.upper:
            s = s.upper()
        s = s[: self.max_len]
        base = s
        k = 1
        while self._key(s) in self.reserved or self._key(s) in self.used:
            k += 1
            tail = ("_" if self.allow_us else "") + str(k)
            s = base[: self.max_len - len(tail)] + tail
        self.used.add(self._key(s))
        if s != name:
            self.notes.append(f"{self.lang}: {what} name {name!r} written as {s!r} (identifier rules: "
                              f"letter first, letters/digits{'/_' if self.allow_us else ''}, "
                              f"at most {self.max_len} characters, no reserved words, unique).")
        self._memo[mkey] = s
        return s


def safe_text(text: str, *, max_len: int, forbid: str = "", lang: str = "", notes: list[str] | None = None,
              what: str = "comment") -> str:
    """One line of printable ASCII: newlines and ``forbid`` characters become spaces, cut to ``max_len``."""
    s = text.encode("ascii", "replace").decode("ascii")
    s = "".join(" " if (c in forbid or not c.isprintable()) else c for c in s)
    s = " ".join(s.split())
    if len(s) > max_len:
        s = s[:max_len].rstrip()
    if s != text and notes is not None:
        notes.append(f"{lang}: {what} {text!r} written as {s!r} (one line of plain ASCII, "
                     f"at most {max_len} characters).")
    return s


# --------------------------------------------------------------------------------------------
# parsing and checks


def parse_floats(text: str, what: str, count: int | None = None) -> NDArray[np.float64]:
    """All numbers of ``text`` (separated by whitespace) as a float array; InputError if one is bad."""
    if not text.strip():
        a = np.zeros(0)
    else:
        try:
            a = np.array(text.split(), dtype=np.float64)
        except ValueError as e:
            raise InputError(f"{what}: not a number ({e}).") from None
    if count is not None and a.size != count:
        raise InputError(f"{what}: expected {count} numbers, found {a.size}.")
    return a


def check_range(values: ArrayLike, lo: float, hi: float, what: str) -> None:
    """InputError if any value is outside [lo, hi]."""
    v = np.asarray(values, dtype=np.float64)
    if v.size and (v.min() < lo or v.max() > hi):
        raise InputError(f"{what} must lie in [{lo}, {hi}], got {float(v.min())}..{float(v.max())}.")


def target_configs(targets: Sequence[Any], Q: ArrayLike, keys: Sequence[str], robot: Any, lang: str
                   ) -> list[dict[str, Any]]:
    """Configuration flags for every target: its own ``config`` if it has all ``keys``, else derived.

    Derived flags come from ``robot.brand_config(q)`` (which also gives the geometric
    ``shoulder_bit``, ``elbow_bit``, ``wrist_bit`` and ``branch``) for the targets that lack them.
    Without a robot a missing flag is an InputError naming the target.

    Parameters
    ----------
    targets : sequence of Target
    Q : (M, n) float
        Their joint solutions, rad.
    keys : sequence of str
        The flags the language writes.
    robot : robsim.robots.Robot or None
    lang : str
        The language's label (``Language.label``): the error messages name it, and the registry
        tells whose flags it writes.
    """
    out: list[dict[str, Any]] = [t.config for t in targets]
    kset = set(keys)
    missing = [i for i, c in enumerate(out) if not kset <= c.keys()]
    if not missing:
        return out
    if robot is None:
        t = targets[missing[0]]
        raise InputError(f"{lang}: target {t.name or missing[0]!r} has no configuration flags "
                         f"{', '.join(keys)}; pass robot= so the post can derive them from the joint solution.")
    Qm = np.asarray(Q, dtype=np.float64)[missing]
    f = getattr(robot, "brand_config", None)
    if f is None:
        raise InputError(f"{lang}: robot {getattr(robot, 'id', robot)!r} has no brand_config().")
    language = registry.find(lambda x: x.label == lang)
    brand = language.brand if language is not None else None  # the language's maker, whatever robot runs it
    for j, i in enumerate(missing):
        c = dict(out[i])
        flags = f(Qm[j], brand=brand) if brand is not None else f(Qm[j])  # brand_config takes one pose
        for k, v in flags.items():
            c.setdefault(k, v)
        out[i] = c
    still = [i for i in missing if any(k not in out[i] for k in keys)]
    if still:
        raise InputError(f"{lang}: cannot derive configuration flags {', '.join(keys)} for target {still[0]} "
                         f"from robot {getattr(robot, 'id', robot)!r}.")
    return out


# --------------------------------------------------------------------------------------------
# targets of an instruction list


@dataclass(slots=True)
class TargetSet:
    """The distinct targets of an instruction list, in order of first use.

    Attributes
    ----------
    cart : list of Target
        Distinct Cartesian targets (ends and vias), deduplicated by identity.
    X, Q : (K, 4, 4), (K, n) float
        Their poses X_OT (m) and joint solutions (rad; NaN where a read-back target has none).
    joint : list of JointTarget
        Distinct joint targets.
    QJ : (L, n) float
        Their joint values (rad).
    end, via : (M,) int
        Per move row of the MoveTable: index of the end target (into ``cart`` or, for MOVE_A, into
        ``joint``) and of the via target (-1 if none).
    """

    cart: list[Any]
    X: NDArray[np.float64]
    Q: NDArray[np.float64]
    joint: list[Any]
    QJ: NDArray[np.float64]
    end: NDArray[np.int64]
    via: NDArray[np.int64]


def collect_targets(mt: Any, dof: int) -> TargetSet:
    """Distinct targets of a :class:`robsim.program.MoveTable` (see :class:`TargetSet`)."""
    M = len(mt.targets)
    isa = mt.kind == 3
    circ = np.flatnonzero(mt.kind == 2)
    # Cartesian entries in order of appearance: a circle's via comes before its end
    order_objs: list[Any] = []
    cart_rows = np.flatnonzero(~isa)
    has_via = np.zeros(M, dtype=bool)
    has_via[circ] = True
    if len(circ) == 0:
        order_objs = [mt.targets[r] for r in cart_rows.tolist()]
        rows = cart_rows
        which = np.ones(len(rows), dtype=np.int64)
    else:
        rows_l: list[int] = []
        which_l: list[int] = []
        hv = has_via.tolist()
        for r in cart_rows.tolist():
            if hv[r]:
                order_objs.append(mt.vias[r])
                rows_l.append(r)
                which_l.append(0)
            order_objs.append(mt.targets[r])
            rows_l.append(r)
            which_l.append(1)
        rows = np.asarray(rows_l, dtype=np.int64)
        which = np.asarray(which_l, dtype=np.int64)
    d: dict[int, int] = {}
    inv = np.asarray([d.setdefault(id(t), len(d)) for t in order_objs], dtype=np.int64)
    K = len(d)
    first = np.zeros(K, dtype=np.int64)
    if K:
        first[inv[::-1]] = np.arange(len(inv) - 1, -1, -1)
    cart = [order_objs[i] for i in first.tolist()]
    end = np.full(M, -1, dtype=np.int64)
    via = np.full(M, -1, dtype=np.int64)
    e = which == 1
    end[rows[e]] = inv[e]
    via[rows[~e]] = inv[~e]
    # positions and joints of the distinct targets, from the table's arrays
    fr, fw = rows[first], which[first]
    X = np.where((fw == 1)[:, None, None], mt.X[fr], mt.X_via[fr]) if K else np.zeros((0, 4, 4))
    Q = np.where((fw == 1)[:, None], mt.q[fr], mt.q_via[fr]) if K else np.zeros((0, dof))
    # joint targets
    jrows = np.flatnonzero(isa)
    dj: dict[int, int] = {}
    jinv = np.asarray([dj.setdefault(id(mt.targets[r]), len(dj)) for r in jrows.tolist()], dtype=np.int64)
    L = len(dj)
    jfirst = np.zeros(L, dtype=np.int64)
    if L:
        jfirst[jinv[::-1]] = np.arange(len(jinv) - 1, -1, -1)
    joint = [mt.targets[jrows[i]] for i in jfirst.tolist()]
    end[jrows] = jinv
    QJ = mt.q[jrows[jfirst]] if L else np.zeros((0, dof))
    return TargetSet(cart, np.asarray(X, dtype=np.float64).reshape(K, 4, 4),
                     np.asarray(Q, dtype=np.float64).reshape(K, dof), joint,
                     np.asarray(QJ, dtype=np.float64).reshape(L, dof), end, via)


def target_names(targets: Sequence[Any], namer: Namer, prefix: str, what: str = "target") -> list[str]:
    """Legal names for targets: user names through ``namer``, unnamed ones ``<prefix><k>``.

    The counter ``k`` continues across calls with the same namer and prefix (part modules).
    """
    res: list[str | None] = [None if t.name is None else namer.legal(t.name, what, prefix=prefix, key=id(t))
                             for t in targets]
    counters = namer.counters
    k = counters.get(prefix, 0)
    used = namer.used
    ci = namer.ci
    pre = prefix.lower() if ci else prefix
    n_auto = res.count(None)
    if n_auto:
        autos: list[str] = []
        while len(autos) < n_auto:
            cand = [f"{prefix}{j}" for j in range(k + 1, k + 1 + (n_auto - len(autos)))]
            k += len(cand)
            autos.extend(c for c in cand if (pre + c[len(prefix):]) not in used)
        counters[prefix] = k
        it = iter(autos)
        res = [next(it) if r is None else r for r in res]
        used.update((a.lower() if ci else a) for a in autos)
    return res  # type: ignore[return-value]


def chunks(instructions: Sequence[Any], max_moves: int) -> list[list[Any]]:
    """Split an instruction list into consecutive parts with at most ``max_moves`` moves each."""
    from robsim.program import MoveC, MoveJ, MoveL

    parts: list[list[Any]] = [[]]
    n = 0
    for ins in instructions:
        if type(ins) in (MoveJ, MoveL, MoveC):
            if n == max_moves:
                parts.append([])
                n = 0
            n += 1
        parts[-1].append(ins)
    return parts


def given_or_derived(targets: Sequence[Any], Q: NDArray[np.float64], robot: Any, lang: str, key: str,
                     given: Callable[[int, Any], Any], derive: Callable[[NDArray[np.float64], NDArray[np.int64]], Any]
                     ) -> Any:
    """The configuration flags a language writes for each target, in the target order.

    ``given(i, target)`` reads the flags a target carries (None where it has none); the flags of
    the others come from one ``derive(Q, bits)`` call with their joint values ``Q`` (K, n) rad and
    their :func:`arm_bits` (K, 3). When no target has ``config[key]``, ``derive``'s result for all
    of them is returned as it is; otherwise a list.
    """
    if not any(key in (t.config or {}) for t in targets):  # the usual case: flags to derive for every target
        return derive(Q, arm_bits(targets, Q, robot, lang))
    out = [given(i, t) for i, t in enumerate(targets)]
    need = [i for i, v in enumerate(out) if v is None]
    if need:
        got = derive(Q[need], arm_bits([targets[i] for i in need], Q[need], robot, lang))
        for i, g in zip(need, got, strict=True):
            out[i] = g
    return out


def arm_bits(targets: Sequence[Any], Q: NDArray[np.float64], robot: Any, lang: str) -> NDArray[np.int64]:
    """(M, 3) shoulder, elbow, wrist bits (0 front / up / no flip) of targets lacking brand flags.

    From the targets' ``shoulder_bit``, ``elbow_bit``, ``wrist_bit`` (what ``robot.brand_config``
    gives), else from ``robot.config(Q)`` for all of them at once.
    """
    keys = ("shoulder_bit", "elbow_bit", "wrist_bit")
    try:  # the usual case: every target carries the bits (one pass, no per-target branching)
        return np.array([(c["shoulder_bit"], c["elbow_bit"], c["wrist_bit"]) for c in (t.config for t in targets)],
                        dtype=np.int64).reshape(len(targets), 3)
    except (KeyError, TypeError):
        pass
    out = np.zeros((len(targets), 3), dtype=np.int64)
    need = []
    for i, t in enumerate(targets):
        c = t.config or {}
        if all(k in c for k in keys):
            out[i] = [int(c[k]) for k in keys]
        else:
            need.append(i)
    if need:
        if robot is None or not hasattr(robot, "config"):
            t = targets[need[0]]
            raise InputError(f"{lang}: target {t.name or need[0]!r} has no configuration flags; pass robot= so the "
                             f"post can derive them from the joint solution.")
        if np.isnan(Q[need]).any():
            raise InputError(f"{lang}: a target without configuration flags has no joint solution either.")
        c = robot.config(Q[need])
        out[need] = np.stack([np.asarray(c[k], dtype=np.int64) for k in ("shoulder", "elbow", "wrist")], axis=1)
    return out
