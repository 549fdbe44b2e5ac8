"""ToolPath: path-point poses in the workpiece frame K plus metadata, process angles, CSV and JSON export.

``X_KP`` is each path point P in the workpiece (CAD) frame K, metres; the cell places K in the work
object O (``Cell.X_OK``), so ``X_OP = X_OK @ X_KP`` (``docs/frames.md``). Files are in mm and deg.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim._io import plain, write_atomic
from robsim.errors import InputError
from robsim.spatial import FloatArray

__all__ = ["ToolPath", "apply_process", "CONVENTION"]

CONVENTION = (
    "RobSim ToolPath: pose X_KP of each path point P in the workpiece (CAD) frame K; "
    "x,y,z in mm; a,b,c in deg with R = Rz(a) Ry(b) Rx(c) (intrinsic Z-Y'-X'', as KUKA A,B,C); "
    "qw,qx,qy,qz the same rotation as a unit quaternion (w first); tool Z points into the surface "
    "(industrial frame) unless the frame says otherwise; s = arc length in mm; "
    "edge = edge id, u = edge parameter (kernel units: m or rad); corner = 1 at exact corner points"
)


@dataclass
class ToolPath:
    """A sampled tool path.

    Attributes
    ----------
    X_KP : (N, 4, 4) float
        Path-point poses in the workpiece (CAD) frame K, metres. The cell places K in the work
        object: ``X_OP = Cell.X_OK @ X_KP``.
    s : (N,) float
        Arc length along the path from its first point, metres (non-decreasing; a corner has two
        points at the same s, one per orientation).
    edge_id : (N,) int
        The edge every point lies on.
    u : (N,) float
        The edge parameter of every point.
    corner : (N,) bool
        True at the exact points where the tangent or the frame jumps (edge junctions).
    closed : bool
        True when the path is a closed loop (its last point repeats the first).
    meta : dict
        ``source``, ``edges``, ``segments`` ([edge, ua, ub] in travel order), ``frame``,
        ``sampling``, ``messages``, ``process``.
    """

    X_KP: FloatArray
    s: FloatArray
    edge_id: NDArray[np.int64]
    u: FloatArray
    corner: NDArray[np.bool_]
    closed: bool = False
    meta: dict[str, Any] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.s)

    def __repr__(self) -> str:
        kind = "closed" if self.closed else "open"
        return f"ToolPath({len(self)} poses, {kind}, length {self.length * 1e3:.3f} mm, edges {self.meta.get('edges')})"

    @property
    def length(self) -> float:
        """Path length, metres."""
        return float(self.s[-1]) if len(self.s) else 0.0

    @property
    def points(self) -> FloatArray:
        """(N, 3) float: path-point positions, metres, frame K."""
        return self.X_KP[:, :3, 3]

    @property
    def X_OP(self) -> FloatArray:
        """Deprecated name of :attr:`X_KP` (the same array, in the workpiece frame K).

        O is the work object; a path knows no placement, so ``X_OP`` would be ``Cell.X_OK @ X_KP``.
        Reading it warns (``DeprecationWarning``) and returns ``X_KP`` as before.
        """
        warnings.warn("ToolPath.X_OP is deprecated: the poses are in the workpiece frame K, so use "
                      "ToolPath.X_KP; in the work object they are Cell.X_OK @ X_KP", DeprecationWarning, stacklevel=2)
        return self.X_KP

    # -- export ---------------------------------------------------------------------------------

    def _columns(self) -> dict[str, FloatArray]:
        from robsim.spatial import euler_from_matrix, quat_from_matrix

        R = self.X_KP[:, :3, :3]
        abc = np.degrees(euler_from_matrix(R, "ZYX", intrinsic=True))
        q = quat_from_matrix(R)
        p = self.X_KP[:, :3, 3] * 1e3
        return {
            "s": self.s * 1e3,
            "x": p[:, 0],
            "y": p[:, 1],
            "z": p[:, 2],
            "a": abc[:, 0],
            "b": abc[:, 1],
            "c": abc[:, 2],
            "qw": q[:, 0],
            "qx": q[:, 1],
            "qy": q[:, 2],
            "qz": q[:, 3],
            "edge": self.edge_id.astype(float),
            "u": self.u,
            "corner": self.corner.astype(float),
        }

    def to_csv(self, path: str | Path) -> Path:
        """Write one row per point: ``s,x,y,z,a,b,c,qw,qx,qy,qz,edge,u,corner`` (mm, deg).

        The first line is a ``#`` comment naming the convention and this path's frame. Written
        atomically.
        """
        import io

        cols = self._columns()
        fmt = {"edge": "%.0f", "corner": "%.0f", "u": "%.12g"}
        buf = io.StringIO()
        frame = self.meta.get("frame", "industrial")
        buf.write(f"# {CONVENTION}; this path: frame={frame}, closed={int(self.closed)}\n{','.join(cols)}\n")
        np.savetxt(buf, np.column_stack(list(cols.values())), fmt=[fmt.get(k, "%.9f") for k in cols], delimiter=",")
        return _atomic_write(Path(path), buf.getvalue())

    def to_json(self, path: str | Path) -> Path:
        """Write the path as JSON: ``convention``, ``closed``, ``meta`` and one array per column."""
        cols = self._columns()
        doc = {
            "convention": CONVENTION,
            "units": {"length": "mm", "angle": "deg"},
            "closed": self.closed,
            "meta": plain(self.meta, lambda v: str(v) if isinstance(v, Path) else v),
            "columns": {k: (v.astype(int).tolist() if k in ("edge", "corner") else v.round(9).tolist())
                        for k, v in cols.items()},
        }
        return _atomic_write(Path(path), json.dumps(doc, indent=1) + "\n")


def _atomic_write(path: Path, text: str) -> Path:
    path = Path(path)
    if not path.parent.exists():
        raise InputError(f"cannot write {path}: the folder {path.parent} does not exist")
    return write_atomic(path, text, parents=False)


def apply_process(
    tp: ToolPath,
    *,
    tilt: float = 0.0,
    lead: float = 0.0,
    spin: float = 0.0,
    standoff: float = 0.0,
    lateral: float = 0.0,
) -> ToolPath:
    """A new ToolPath with process angles and offsets applied to every pose.

    ``X_KT = X_KP @ X_PT`` (the new path's ``X_KP`` holds these TCP poses, still in the workpiece
    frame K) with ``X_PT`` from :func:`robsim.path.frames.process_transform`: lateral offset along
    the path's Y, tilt (work angle) about X, lead/lag (travel angle) about Y (positive turns the tool
    Z towards X, the direction of travel: the tool points ahead, a push angle), spin about Z, then
    the stand-off backs off along the tilted tool Z.

    Parameters
    ----------
    tp : ToolPath
    tilt, lead, spin : float, radians
    standoff, lateral : float, metres
    """
    from robsim.path.frames import process_transform

    X_PT = process_transform(tilt=tilt, lead=lead, spin=spin, standoff=standoff, lateral=lateral)
    meta = dict(tp.meta)
    meta["process"] = {"tilt": tilt, "lead": lead, "spin": spin, "standoff": standoff, "lateral": lateral}
    return replace(tp, X_KP=tp.X_KP @ X_PT, meta=meta)
