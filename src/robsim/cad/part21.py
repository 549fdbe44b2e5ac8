"""A syntax check of STEP files (ISO 10303-21, "Part 21") for the damage the CAD kernel hides.

OpenCascade's STEP parser skips a malformed entity instance and carries on, so a damaged file
loads as a model that silently lacks a face; some damage crashes it outright
(``CARTESIAN_POINT('',(abc,def))``), and a coordinate of 1e300 makes it drop an edge without a
word. :func:`check` finds, with the file line of each:

* a broken envelope: no ``ISO-10303-21;`` start, no ``HEADER`` section, no
  ``END-ISO-10303-21;`` end (a truncated file);
* malformed entity instances: ``#id = KEYWORD(parameters);`` or a complex instance
  ``#id = (KEYWORD(...) KEYWORD(...));`` whose parameters are numbers, strings, ``#id``
  references, ``.ENUMS.``, ``$``, ``*``, binaries, typed parameters and (nested) lists, with
  balanced parentheses and at most ``MAX_DEPTH`` levels;
* ids defined twice, references to ids the file does not define, and numbers beyond
  ``MAX_NUMBER`` (file units) or beyond the range of a double.

:func:`huge_numbers` is the cheap always-on test for the last kind (numpy over the bytes); the
full check runs when the kernel or that test finds something. With a partial model allowed,
:attr:`Part21.repaired` is the text without the instances found bad, which the kernel then reads
meeting only dangling references (it reports those and survives them).
"""

from __future__ import annotations

import bisect
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["MAX_DEPTH", "MAX_NUMBER", "Part21", "Problem", "check", "huge_numbers"]

MAX_DEPTH = 32
"""Deepest nesting of parameter lists accepted (B-spline surfaces need 3)."""
MAX_NUMBER = 1e9
"""Largest magnitude of a number accepted, in the file's unit (1000 km in mm): the kernel
computes with squared coordinates, and far larger values make it lose geometry silently."""

_LEXEME = re.compile(r"'(?:[^']|'')*'|/\*.*?\*/", re.S)  # strings and comments
_NOT_NEWLINE = re.compile(r"[^\n]")
_ENVELOPE = re.compile(r"\s*ISO-10303-21\s*;\s*HEADER\s*;(?P<header>.*?)\bENDSEC\s*;(?P<data>.*)\bEND-ISO-10303-21\s*;",
                       re.S)
# atoms are replaced by one letter each, in this order (digits in keywords, dots in reals)
_STRING = re.compile(r"'[ \n]*'")
_ENUM = re.compile(r"\.[A-Za-z_][A-Za-z0-9_]*\.")
_KEYWORD = re.compile(r"[A-Za-z_!][A-Za-z0-9_]*\s*\(")
_REFERENCE = re.compile(r"#\d+")
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[Ee][-+]?\d+)?")
_OTHER = re.compile(r'[$*]|"[0-9A-Fa-f]*"')
_SPACE = re.compile(r"\s+")
_TYPED = re.compile(r"k\((?:[aer](?:,[aer])*)?\)")  # KEYWORD(...) -> e
_LIST = re.compile(r"(?<!k)\((?:[aer](?:,[aer])*)?\)")  # (...) -> a
_INSTANCE = re.compile(r"r=(?:e|\[e+\))")  # simple, or complex (its '(' marked '[')
_SECTION = re.compile(r"\s*(?:ENDSEC|DATA\s*(?:\(.*\))?)?\s*", re.S)  # section markers, trailing blanks
_DEFINITION = re.compile(r"(?:^|;)\s*#(\d+)\s*=\s*\(?\s*(!?[A-Za-z_][A-Za-z0-9_]*)?")
_ID = re.compile(r"\s*#(\d+)\s*=")
_REF_ID = re.compile(r"#(\d+)")
_BIG = re.compile(r"(?<![\w#.])[-+]?(?:\d{10,}\.?\d*(?:[Ee][-+]?\d+)?|(?:\d+\.?\d*|\.\d+)[Ee]\+?\d+)")
_TOKEN = re.compile(r"""\s*(?:(?P<kw>!?[A-Za-z_]\w*(?=\s*\())|(?P<enum>\.[A-Za-z_]\w*\.)|(?P<ref>\#\d+)
    |(?P<num>[-+]?(?:\d+\.?\d*|\.\d+)(?:[Ee][-+]?\d+)?)|(?P<str>'[\ \n]*')|(?P<other>[$*]|"[0-9A-Fa-f]*")
    |(?P<punct>[(),=])|(?P<bad>[^\s(),=;]+|.))""", re.X)


@dataclass(frozen=True)
class Problem:
    """One damaged spot: the instance id (None outside an instance), its line and what is wrong."""

    id: int | None
    line: int
    reason: str

    def __str__(self) -> str:
        what = f"entity #{self.id}" if self.id is not None else "the file"
        return f"line {self.line}: {what} {self.reason}"


@dataclass
class Part21:
    """The result of :func:`check`.

    Attributes
    ----------
    text : str
        The file as read (latin-1, which maps every byte).
    ids : list of int
        Instance ids in file order (the kernel numbers its entities in this order).
    types : dict
        Instance id -> entity type name (the first one of a complex instance).
    problems : list of Problem
        What is damaged, by line; empty for a sound file.
    repaired : str or None
        The text without the instances found bad (None when no instance is).
    """

    text: str
    ids: list[int] = field(default_factory=list)
    types: dict[int, str] = field(default_factory=dict)
    problems: list[Problem] = field(default_factory=list)
    repaired: str | None = None
    _lines: dict[int, int] = field(default_factory=dict, repr=False)

    def line_of(self, instance_id: int) -> int | None:
        """1-based line where instance ``#instance_id`` is defined (None if it is not)."""
        return self._lines.get(instance_id)


def check(path: str | Path, data: bytes | None = None) -> Part21:
    """Check a STEP file (see the module docstring); ``data`` are its bytes when already read.

    Messages leave naming the file to the caller. A file without the Part 21 envelope gets one
    problem and no ids.
    """
    text = (Path(path).read_bytes() if data is None else data).decode("latin-1")
    # strings and comments blanked to the same length (newlines kept): offsets and lines stay
    s = _LEXEME.sub(lambda m: _blank(m.group(0)), text)
    out = Part21(text=text)
    env = _ENVELOPE.match(s)
    if env is None:
        out.problems.append(Problem(None, 1, _envelope_problem(s)))
        return out
    start = env.start("data")
    body = s[start:env.end("data")]
    newlines = [m.start() for m in re.finditer("\n", text)]
    # record i spans body[bounds[i]:bounds[i + 1]], its ';' included
    bounds = [0, *(m.end() for m in re.finditer(";", body))]
    if bounds[-1] < len(body):
        bounds.append(len(body))

    def record(offset: int) -> int:
        return bisect.bisect_right(bounds, offset) - 1

    def report(i: int, reason: str, offset: int | None = None) -> None:
        lo = bounds[i]
        rec = body[lo:bounds[i + 1]]
        at = lo + len(rec) - len(rec.lstrip()) if offset is None else offset
        m = _ID.match(body, lo)
        out.problems.append(Problem(int(m.group(1)) if m else None, bisect.bisect_right(newlines, start + at - 1) + 1,
                                    reason))

    bad: set[int] = set()
    for i, r in enumerate(_reduce(body).split(";")[: len(bounds) - 1]):
        rec = body[bounds[i]:bounds[i + 1]]
        if not _INSTANCE.fullmatch(r) and not _SECTION.fullmatch(rec.rstrip(";")):
            bad.add(i)
            report(i, _why(rec, text[start + bounds[i]:start + bounds[i + 1]]))
    for m in _BIG.finditer(body):
        v = float(m.group(0))
        if not abs(v) <= MAX_NUMBER and record(m.start()) not in bad:
            bad.add(record(m.start()))
            report(record(m.start()), f"holds the number {m.group(0)}, " + (
                "which is beyond the range of a double" if math.isinf(v) else f"which is beyond +-{MAX_NUMBER:g}"),
                   m.start())

    defs = [(m.group(1), m.group(2), m.start(1)) for m in _DEFINITION.finditer(body)]
    out.types = {int(k): t for k, t, _ in defs if t}
    out.ids = [int(k) for k, _, _ in defs]
    out._lines = {int(k): bisect.bisect_right(newlines, start + at - 1) + 1 for k, _, at in reversed(defs)}
    known = set(out.ids)
    if len(known) != len(out.ids):
        seen: set[int] = set()
        twice = 0
        for twice in out.ids:
            if twice in seen:
                break
            seen.add(twice)
        out.problems.append(Problem(twice, out.line_of(twice) or 1, "is defined more than once"))
    dangling = {int(k) for k in _REF_ID.findall(body)} - known
    if dangling:
        first = min(dangling)
        at = re.search(rf"#0*{first}(?!\d)", body).start()  # type: ignore[union-attr]
        more = f" (and {len(dangling) - 1} more undefined ids)" if len(dangling) > 1 else ""
        report(record(at), f"refers to #{first}, which the file does not define{more}", at)
    out.problems.sort(key=lambda p: p.line)
    if bad:
        kept = [text[start + bounds[i]:start + bounds[i + 1]] for i in range(len(bounds) - 1) if i not in bad]
        out.repaired = text[:start] + "".join(kept) + text[start + bounds[-1]:]
    return out


def huge_numbers(data: bytes) -> bool:
    """True when ``data`` may hold a number beyond ``MAX_NUMBER`` outside its strings.

    A screening test in numpy (milliseconds for a 1 MB file): integer parts of 10 or more
    digits, and exponents of 9 or more. :func:`check` decides exactly.
    """
    a = np.frombuffer(data, dtype=np.uint8)
    if a.size == 0:
        return False
    outside = (np.cumsum(a == 39) & 1) == 0  # after an even number of quotes ('' escapes count twice)
    digit = (a >= 48) & (a <= 57)
    lower = a | 32
    # a character that a number cannot start after: digits, letters, '_', '#' (ids), '.' (fractions)
    inword = digit | ((lower >= 97) & (lower <= 122)) | (a == 95) | (a == 35) | (a == 46)
    edges = np.diff(np.concatenate([[0], digit.view(np.int8), [0]]))
    lo, hi = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    after = np.concatenate([[False], inword[:-1]])
    if np.any((hi - lo >= 10) & ~after[lo] & outside[lo]):
        return True
    mantissa_end = np.concatenate([[False], digit[:-1] | (a[:-1] == 46)])
    e = np.flatnonzero((lower == 101) & mantissa_end & outside)
    if e.size == 0:
        return False
    pad = np.concatenate([a, np.zeros(4, dtype=np.uint8)])
    j = e + 1 + (pad[e + 1] == 43)  # skip a '+'; a '-' makes the exponent negative, which is harmless
    value = np.zeros(e.size, dtype=np.int64)
    valid = np.ones(e.size, dtype=bool)
    for k in range(3):  # 3 exponent digits reach past the range of a double
        d = pad[j + k].astype(np.int64) - 48
        valid &= (d >= 0) & (d <= 9)
        value = np.where(valid, value * 10 + d, value)
    return bool(np.any(value >= 9))


def _blank(lexeme: str) -> str:
    inner = lexeme[1:-1] if lexeme[0] == "'" else lexeme
    blank = " " * len(inner) if "\n" not in inner else _NOT_NEWLINE.sub(" ", inner)
    return f"'{blank}'" if lexeme[0] == "'" else blank


def _reduce(body: str) -> str:
    """Each record reduced to ``r=e`` (simple) or ``r=[ee...)`` (complex) when it is well formed."""
    x = _STRING.sub("a", body)
    x = _ENUM.sub("a", x)
    x = _KEYWORD.sub("k(", x)
    x = _REFERENCE.sub("r", x)
    x = _NUMBER.sub("a", x)
    x = _OTHER.sub("a", x)
    x = _SPACE.sub("", x).replace("=(", "=[")
    for _ in range(MAX_DEPTH + 1):
        y = _LIST.sub("a", _TYPED.sub("e", x))
        if y == x:
            break
        x = y
    return x


def _why(rec: str, original: str) -> str:
    """What is wrong with a malformed record (``rec`` blanked, ``original`` as written)."""
    snippet = " ".join(original.split())
    snippet = snippet if len(snippet) <= 70 else snippet[:67] + "..."
    rec = rec.rstrip().removesuffix(";")
    m = re.match(r"\s*#\d+\s*=\s*\(?\s*(!?[A-Za-z_]\w*)", rec)
    kind = f"{m.group(1)} " if m else ""
    if not re.match(r"\s*#\d+\s*=", rec):
        return f"is missing: the record does not start with '#id =' ({snippet!r})"
    depth = deepest = 0
    for t in _TOKEN.finditer(rec):
        if t.lastgroup == "bad":
            return f"{kind}is malformed: {t.group('bad')!r} is not a number, string, #reference or .ENUM. ({snippet!r})"
        c = t.group(t.lastgroup or 0)
        depth += (c == "(") - (c == ")")
        deepest = max(deepest, depth)
        if depth < 0:
            break
    if depth != 0:
        return f"{kind}is malformed: its parentheses do not balance ({snippet!r})"
    if deepest > MAX_DEPTH:
        return f"{kind}nests its parameters more than {MAX_DEPTH} levels deep"
    return f"{kind}is malformed ({snippet!r})"


def _envelope_problem(s: str) -> str:
    if not re.match(r"\s*ISO-10303-21\s*;", s):
        return "does not start with 'ISO-10303-21;' (not a STEP Part 21 file)"
    if not re.search(r"\bEND-ISO-10303-21\s*;", s):
        return "ends before 'END-ISO-10303-21;' (the file is truncated)"
    if not re.search(r"\bHEADER\s*;", s):
        return "has no HEADER section"
    return "has no 'ENDSEC;' after its HEADER section"
