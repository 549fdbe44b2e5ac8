"""Golden files: outputs compared byte for byte with the files pinned under ``tests/golden/``.

One switch for every golden test: with ``ROBSIM_UPDATE_GOLDEN=1`` a golden test writes its files,
removes the pinned files it no longer produces, and is skipped with a message naming what it wrote,
so a run with the switch never passes as if it had compared. Without the switch it compares and
fails with the first differing line of every file that differs. ``README.md`` files beside the
pinned files are notes written by hand: never compared, never rewritten.

A large output can be pinned by its digest instead of a copy (``digest=``): ``<name>.digest`` holds
the SHA-256, size and line count of the whole file, and the first 16 hex digits of the SHA-256 of
every block of :data:`BLOCK_LINES` lines, so that a failure still names the first lines that differ.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Collection, Mapping
from pathlib import Path

import pytest

import _paths

SWITCH = "ROBSIM_UPDATE_GOLDEN"
GOLDEN = _paths.GOLDEN
NOTES = "README.md"
BLOCK_LINES = 256
DIGEST_SUFFIX = ".digest"
_SHOW = 160  # characters of a differing line shown in a failure


def updating() -> bool:
    """True when the switch is set: golden tests write their files instead of comparing."""
    return os.environ.get(SWITCH, "") not in ("", "0")


def check_golden(out: Mapping[str, bytes], folder: Path, *, digest: Collection[str] = ()) -> None:
    """Compare ``out`` with the golden files in ``folder``, or write them when the switch is set.

    Parameters
    ----------
    out : file name relative to ``folder`` (``/`` separated) -> the bytes an output holds.
    folder : the golden folder; every file in it but ``README.md`` is one of ``out``.
    digest : names in ``out`` pinned by ``<name>.digest`` (see the module docstring).
    """
    check_golden_folders({folder: out}, digest=digest)


def check_golden_folders(outs: Mapping[Path, Mapping[str, bytes]], *, digest: Collection[str] = ()) -> None:
    """:func:`check_golden` on several folders at once: one skip naming everything written, or one
    failure naming every difference in every folder."""
    wants = {folder: _wanted(out, digest) for folder, out in outs.items()}
    if updating():
        pytest.skip(f"{SWITCH} is set: " + "; ".join(_write(folder, want) for folder, want in wants.items())
                    + "; nothing was compared")
    problems = [f"{_rel(folder)}/{p}" for folder, want in wants.items()
                for p in _differences(want, _pinned(folder), outs[folder], digest)]
    if problems:
        pytest.fail(f"{len(problems)} difference(s) from the golden files:\n" + "\n".join(problems)
                    + f"\n(after a reviewed change, {SWITCH}=1 rewrites them; name the change in the commit)",
                    pytrace=False)


def _wanted(out: Mapping[str, bytes], digest: Collection[str]) -> dict[str, bytes]:
    """The golden files of ``out``: copies, and ``<name>.digest`` for the names in ``digest``."""
    return {(name + DIGEST_SUFFIX if name in digest else name): (file_digest(data) if name in digest else data)
            for name, data in out.items()}


def _differences(want: Mapping[str, bytes], have: Mapping[str, bytes], out: Mapping[str, bytes],
                 digest: Collection[str]) -> list[str]:
    """One line (or a few) per golden file that is missing, left over or different."""
    problems = [f"{name}: no golden file" for name in sorted(set(want) - set(have))]
    problems += [f"{name}: a golden file that the test no longer writes" for name in sorted(set(have) - set(want))]
    for name in sorted(set(want) & set(have)):
        if want[name] != have[name]:
            source = name[: -len(DIGEST_SUFFIX)]
            if name.endswith(DIGEST_SUFFIX) and source in digest:
                problems.append(_digest_difference(name, have[name], out[source]))
            else:
                problems.append(_text_difference(name, have[name], want[name]))
    return problems


def file_digest(data: bytes) -> bytes:
    """The ``.digest`` text of ``data``: whole-file SHA-256, bytes and lines, then one short digest a block."""
    lines = data.splitlines(keepends=True)
    rows = [f"sha256 {hashlib.sha256(data).hexdigest()} bytes {len(data)} lines {len(lines)}"]
    for i in range(0, len(lines), BLOCK_LINES):
        block = b"".join(lines[i: i + BLOCK_LINES])
        rows.append(f"lines {i + 1}-{min(i + BLOCK_LINES, len(lines))} {hashlib.sha256(block).hexdigest()[:16]}")
    return ("\n".join(rows) + "\n").encode("ascii")


def _pinned(folder: Path) -> dict[str, bytes]:
    if not folder.is_dir():
        return {}
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.name != NOTES}


def _write(folder: Path, want: Mapping[str, bytes]) -> str:
    """Write the golden files, remove pinned files not in ``want`` (and folders left empty); say what."""
    removed = sorted(set(_pinned(folder)) - set(want))
    for name in removed:
        (folder / name).unlink()
    for d in sorted(folder.rglob("*"), reverse=True):
        if d.is_dir() and not any(d.iterdir()):
            d.rmdir()
    for name, data in want.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_bytes(data)
    gone = f", removed {', '.join(removed)}" if removed else ""
    return f"wrote {len(want)} golden file(s) in {_rel(folder)} ({', '.join(sorted(want))}){gone}"


def _show(line: bytes) -> str:
    text = repr(line.decode("utf-8", errors="replace"))
    return text if len(text) <= _SHOW else text[:_SHOW] + "..."


def _first(a: list, b: list) -> int:
    """Index of the first item where the lists differ (the shorter one's length if one ends first)."""
    return next((k for k, (x, y) in enumerate(zip(a, b, strict=False)) if x != y), min(len(a), len(b)))


def _text_difference(name: str, golden: bytes, now: bytes) -> str:
    """``name``: the first line where ``now`` differs from ``golden``."""
    a, b = golden.splitlines(keepends=True), now.splitlines(keepends=True)
    i = _first(a, b)
    if i < min(len(a), len(b)):
        return f"{name}: line {i + 1} differs\n  golden: {_show(a[i])}\n  now:    {_show(b[i])}"
    longer, which = (a, "golden file") if len(a) > len(b) else (b, "output")
    return (f"{name}: the golden file has {len(a)} lines, the output {len(b)}; line {i + 1}, only in the {which}: "
            f"{_show(longer[i])}")


def _digest_difference(name: str, golden: bytes, now: bytes) -> str:
    """``name``: the first block of lines whose digest differs, with the output's first line there."""
    a = golden.decode("ascii", errors="replace").splitlines() or [""]
    b = file_digest(now).decode("ascii").splitlines()
    head = f"{name}: differs\n  golden: {a[0]}\n  now:    {b[0]}"
    a, b = a[1:], b[1:]
    k = _first(a, b)
    if k == min(len(a), len(b)):
        return head + "\n  the blocks agree as far as both go (the line counts differ)"
    span = b[k].split()[1]
    first = int(span.split("-")[0])
    return (f"{head}\n  first differing block: lines {span}; the output's line {first} there: "
            f"{_show(now.splitlines(keepends=True)[first - 1])}")


def _rel(folder: Path) -> str:
    try:
        return folder.relative_to(GOLDEN.parent.parent).as_posix()
    except ValueError:
        return str(folder)
