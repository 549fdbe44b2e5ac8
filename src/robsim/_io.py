"""File output: every file RobSim writes goes through here, and its data is made plain first.

A file is written to a temporary name in its own folder and renamed into place, so a failure
never leaves a half-written output. New files get the usual mode under the umask (``mkstemp``
alone would leave them 0600); a file that is replaced keeps its mode. :func:`plain` turns numpy
arrays and scalars in nested data into the Python values JSON and YAML writers take. This module
imports nothing from RobSim, so any module may use it, as it may use ``spatial`` and ``errors``.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np


def plain(x: Any, leaf: Callable[[Any], Any] | None = None) -> Any:
    """``x`` as plain Python data: dicts with ``str`` keys, lists for lists, tuples and numpy arrays,
    Python numbers for numpy scalars; every other value (and each number) through ``leaf``, if given."""
    if isinstance(x, dict):
        return {str(k): plain(v, leaf) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [plain(v, leaf) for v in x]
    if isinstance(x, np.ndarray):
        return plain(x.tolist(), leaf)
    if isinstance(x, np.generic):
        x = x.item()
    return x if leaf is None else leaf(x)


def stage(path: str | os.PathLike[str], data: str | bytes) -> Path:
    """Write ``data`` (text as UTF-8, no newline translation) to a temporary file beside
    ``path`` with the mode ``path`` will have; return the temporary path (rename it yourself)."""
    p = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent if str(p.parent) else ".")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(raw)
        if p.exists():
            os.chmod(tmp, p.stat().st_mode & 0o7777)
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return Path(tmp)


def write_atomic(path: str | os.PathLike[str], data: str | bytes, *, parents: bool = True) -> Path:
    """Write ``data`` to ``path`` atomically (see the module docstring); ``parents`` creates the
    folder when missing. Returns ``path``."""
    p = Path(path)
    if parents:
        p.parent.mkdir(parents=True, exist_ok=True)
    tmp = stage(p, data)
    try:
        os.replace(tmp, p)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return p


def write_text_atomic(path: str | os.PathLike[str], text: str) -> Path:
    """Write ``text`` to ``path`` through a temporary file in the same folder and ``os.replace``."""
    return write_bytes_atomic(path, text.encode("utf-8"))


def write_bytes_atomic(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` through a temporary file in the same folder and ``os.replace``."""
    return write_atomic(path, data)
