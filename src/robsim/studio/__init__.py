"""RobSim Studio: author a job in the browser by pointing at the part (``robsim studio CELL.yaml``).

:class:`~robsim.studio.session.Session` is the whole model (no HTTP): the cell's text and its
edits, selections, plans, programs, undo and save. :mod:`robsim.studio.server` serves it and the
page (:mod:`robsim.studio.page`) on 127.0.0.1.
"""

from __future__ import annotations

from robsim.studio.session import MOVABLE, PATH_PARAMS, SELECT_MODES, Session

__all__ = ["Session", "PATH_PARAMS", "MOVABLE", "SELECT_MODES"]
