"""RobSim: robot off-line programming from CAD to controller programs.

The public API (ARCHITECTURE.md, "The public contract")::

    import robsim
    robsim.robots.names()
    r = robsim.robots.load("abb_irb2400_10")
    wp = robsim.cad.load("part.step")
    tp = robsim.path.from_edges(wp, ids, step=0.001)
    robsim.calibrate.tcp_from_poses(X_BF)

Subpackages are imported on first use, so ``import robsim`` stays light and heavy libraries
(OpenCascade, pinocchio, coal, viser) load only in the modules that need them.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from robsim.errors import InputError, RobSimError

if TYPE_CHECKING:  # the type checker sees every submodule; at run time they load on first use
    from robsim import (
        cad,
        calibrate,
        cell,
        collision,
        controller,
        dynamics,
        errors,
        motion,
        path,
        pipeline,
        post,
        program,
        robots,
        spatial,
        vc,
        viewer,
    )

__version__ = "0.1.0"

__all__ = [
    "InputError",
    "RobSimError",
    "__version__",
    "cad",
    "calibrate",
    "cell",
    "collision",
    "controller",
    "dynamics",
    "errors",
    "motion",
    "path",
    "pipeline",
    "post",
    "program",
    "robots",
    "spatial",
    "vc",
    "viewer",
]

_SUBMODULES = frozenset(__all__[3:])


def __getattr__(name: str) -> Any:
    if name in _SUBMODULES:
        return importlib.import_module(f"robsim.{name}")
    raise AttributeError(f"module 'robsim' has no attribute {name!r}")
