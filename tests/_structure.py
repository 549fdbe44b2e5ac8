"""``tools/structure.py`` loaded as a module (the tools folder is not a package).

One measurement of the source tree per test process: the tests only read ``src/``, and several
modules ask for their part of it.
"""

from __future__ import annotations

import functools
import importlib.util
import sys

from _paths import ROOT

_PATH = ROOT / "tools" / "structure.py"
_spec = importlib.util.spec_from_file_location("robsim_tools_structure", _PATH)
assert _spec is not None and _spec.loader is not None
structure = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = structure  # its dataclasses look their module up
_spec.loader.exec_module(structure)


@functools.cache
def _breaches() -> tuple[structure.Breach, ...]:
    return tuple(structure.check())


@functools.cache
def _cycles() -> tuple[tuple[str, ...], ...]:
    return tuple(tuple(g) for g in structure.import_cycles())


def breaches_in(*prefixes: str) -> list[str]:
    """Every breach of the structure rules whose place is under one of ``prefixes`` (``src/robsim/...``)."""
    return [str(b) for b in _breaches() if any(b.where.startswith(p) for p in prefixes)]


def cycles_touching(*packages: str) -> list[list[str]]:
    """The import cycles with a module of one of ``packages`` (``robsim.viewer``, ...) in them."""
    return [list(g) for g in _cycles() if any(m == p or m.startswith(p + ".") for m in g for p in packages)]
