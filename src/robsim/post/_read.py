"""What the post readers share.

A reader reads a language in three steps: its **data** (the declared targets, frames, tools, speeds),
its **code** (which statements make which routine, which routine is the main one) and its
**instructions** (one small parser per instruction kind, found in a table by the statement's
keyword). This module holds what the languages have in common for those steps: numbers read in
bulk with one clear error, one object per distinct value (moves share their Speed, Zone and Target
objects, as the program builder makes them), the main routine as the one no other routine calls,
the tool a program sets piece by piece, and the errors for a statement outside the subset RobSim
writes and for a call of a routine no file defines, which name the file and the line.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable
from typing import Any, TypeVar

import numpy as np
from numpy.typing import NDArray

from robsim.errors import InputError
from robsim.program import Tool

__all__ = ["memo", "floats", "roots", "not_read", "unknown_routine", "ToolSetting"]

T = TypeVar("T")


def memo(table: dict[Any, T], key: Hashable, make: Callable[[], T]) -> T:
    """``table[key]``, made by ``make()`` the first time: one object per distinct value."""
    v = table.get(key)
    if v is None:
        v = table[key] = make()
    return v


def floats(tokens: str | Iterable[str], error: str, shape: tuple[int, ...] | None = None) -> NDArray[np.float64]:
    """The numbers of whitespace-separated text (or of tokens) as floats, in ``shape`` if given;
    InputError ``error`` if one is not a number or they do not fill the shape."""
    toks = tokens.split() if isinstance(tokens, str) else list(tokens)
    try:
        a = np.array(toks, dtype=np.float64)
        return a.reshape(shape) if shape is not None else a
    except ValueError:
        raise InputError(error) from None


def roots(order: Iterable[str], called: Iterable[str]) -> list[str]:
    """The routines of ``order`` that no routine calls (a program's main routine is the only one)."""
    c = set(called)
    return [r for r in order if r not in c]


def not_read(label: str, where: str, text: str, what: str = "statement") -> InputError:
    """The error for a ``what`` outside the subset RobSim writes, where it stands (``<file> line <n>``)."""
    return InputError(f"{label}: {where}: RobSim does not read the {what} {text[:80]!r}; it is outside the subset "
                      "RobSim writes.")


def unknown_routine(label: str, where: str, name: str) -> InputError:
    """The error for a call of a routine that none of the files read defines."""
    return InputError(f"{label}: {where}: call of {name!r}, a routine none of the files defines.")


class ToolSetting:
    """The tool a program sets statement by statement (TCP frame, load): one :class:`Tool` per
    setting, made at the first move after a change and named ``<prefix><k>``.

    Parameters
    ----------
    prefix : str
        Start of the tool names.
    missing : str
        The InputError of a move before any TCP frame.
    """

    def __init__(self, prefix: str, missing: str) -> None:
        self.prefix, self.missing = prefix, missing
        self.tools: list[Tool] = []
        self.X_FT: Any = None
        self.mass = 1.0
        self.com: NDArray[np.float64] = np.zeros(3)
        self.current: str | None = None

    def set(self, **fields: Any) -> None:
        """Change ``X_FT`` (4, 4) m, ``mass`` kg or ``com`` (3,) m; the next move gets a new tool."""
        for k, v in fields.items():
            setattr(self, k, v)
        self.current = None

    def name(self) -> str:
        """The name of the tool in force (made now if the setting changed)."""
        if self.current is None:
            if self.X_FT is None:
                raise InputError(self.missing)
            t = Tool(f"{self.prefix}{len(self.tools) + 1}", self.X_FT, self.mass, self.com)
            self.tools.append(t)
            self.current = t.name
        return self.current
