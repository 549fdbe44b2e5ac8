"""The "nominal vs measured" picture of a calibration: per-point data (mm) and a plotly figure.

Points are in the measuring frame of the fit (the robot base for a TCP or a work object touched by
the robot, the world for a tracker), in millimetres.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robsim._io import write_atomic
from robsim.calibrate.frames import FrameFit
from robsim.calibrate.tcp import TcpCalibration
from robsim.errors import InputError
from robsim.spatial import FloatArray

__all__ = ["ResidualData", "residual_data", "residual_figure", "write_residual_html"]


@dataclass(frozen=True)
class ResidualData:
    """Data of a "nominal vs measured" picture (:func:`residual_data`), millimetres.

    Attributes
    ----------
    nominal : (N, 3) float
        Where the calibrated model puts each point, in the measuring frame, mm.
    measured : (N, 3) float
        Where each point was measured, mm.
    residual : (N, 3) float
        ``measured - nominal``, mm.
    distance : (N,) float
        Norms of ``residual``, mm.
    labels : list of str
        A name per point (the input labels, or ``"1"``, ``"2"``, ...).
    outlier : (N,) bool
    rms : float
        mm.
    title : str
    """

    nominal: FloatArray
    measured: FloatArray
    residual: FloatArray
    distance: FloatArray
    labels: list[str]
    outlier: NDArray[np.bool_]
    rms: float
    title: str


def residual_data(result: FrameFit | TcpCalibration, *, title: str | None = None) -> ResidualData:
    """Per-point data of a "nominal vs measured" picture, in mm.

    For a :class:`FrameFit` the nominal points are ``X @ P_nom`` and the measured points
    ``P_meas`` (measuring frame). For a :class:`TcpCalibration` the nominal point of every pose is
    the fitted fixed point ``c_B`` and the measured one is where that pose puts the TCP.
    """
    if isinstance(result, FrameFit):
        nominal = result.P_nom @ result.X[:3, :3].T + result.X[:3, 3]
        measured = result.P_meas
        outlier = result.outliers.copy()
        labels = result.labels or [str(i + 1) for i in range(len(measured))]
        title = title or "Frame fit: nominal vs measured points"
    elif isinstance(result, TcpCalibration):
        nominal = np.broadcast_to(result.c_B, result.residuals.shape).copy()
        measured = result.c_B + result.residuals
        outlier = np.zeros(len(measured), dtype=bool)
        labels = [f"pose {i + 1}" for i in range(len(measured))]
        title = title or f"TCP calibration ({result.method}): TCP of each pose vs the fixed point"
    else:
        raise InputError(f"residual_data takes a FrameFit or a TcpCalibration, got {type(result).__name__}.")
    res = measured - nominal
    return ResidualData(
        nominal=nominal * 1e3,
        measured=measured * 1e3,
        residual=res * 1e3,
        distance=np.linalg.norm(res, axis=1) * 1e3,
        labels=list(labels),
        outlier=outlier,
        rms=result.rms * 1e3,
        title=title,
    )


def residual_figure(data: ResidualData, *, scale: float | None = None) -> Any:
    """A plotly 3-D figure: nominal and measured points and residual arrows magnified by ``scale``
    (default: the largest residual drawn at 10 % of the point cloud's size, at least 1x)."""
    import plotly.graph_objects as go

    nom, res = data.nominal, data.residual
    if scale is None:
        size = float(np.ptp(np.concatenate([nom, data.measured]), axis=0).max()) if len(nom) > 1 else 1.0
        big = float(data.distance.max()) if len(nom) else 0.0
        scale = max(1.0, 0.1 * size / big) if big > 0 else 1.0
    tip = nom + scale * res
    seg = np.full((3 * len(nom), 3), np.nan)
    seg[0::3], seg[1::3] = nom, tip
    hover = [
        f"{lab}: {d:.4f} mm" + (" (outlier)" if o else "")
        for lab, d, o in zip(data.labels, data.distance, data.outlier, strict=True)
    ]
    ok = ~data.outlier

    def markers(P: FloatArray, name: str, marker: dict[str, Any], text: list[str]) -> Any:
        return go.Scatter3d(x=P[:, 0], y=P[:, 1], z=P[:, 2], mode="markers", name=name, marker=marker, text=text,
                            hoverinfo="text")

    fig = go.Figure()
    fig.add_trace(markers(nom, "nominal", {"size": 3, "color": "#1f77b4"}, data.labels))
    fig.add_trace(markers(tip[ok], f"measured (residual x{scale:.3g})", {"size": 3, "color": "#d62728"},
                          [h for h, k in zip(hover, ok, strict=True) if k]))
    if np.any(data.outlier):
        o = data.outlier
        fig.add_trace(markers(tip[o], "outlier", {"size": 5, "color": "#ff7f0e", "symbol": "x"},
                              [h for h, k in zip(hover, o, strict=True) if k]))
    fig.add_trace(go.Scatter3d(x=seg[:, 0], y=seg[:, 1], z=seg[:, 2], mode="lines", name="residual",
                               line={"color": "#7f7f7f", "width": 3}, hoverinfo="skip"))
    fig.update_layout(
        title=f"{data.title} - RMS {data.rms:.4f} mm, max {float(data.distance.max()):.4f} mm",
        scene={"aspectmode": "data", "xaxis_title": "x (mm)", "yaxis_title": "y (mm)", "zaxis_title": "z (mm)"},
        legend={"x": 0.0, "y": 1.0},
        margin={"l": 0, "r": 0, "t": 40, "b": 0},
    )
    return fig


def write_residual_html(
    path: str | os.PathLike[str],
    result: FrameFit | TcpCalibration | ResidualData,
    *,
    scale: float | None = None,
    include_plotlyjs: bool | str = True,
) -> Path:
    """Write the nominal-vs-measured picture as a self-contained HTML file (atomically).

    ``include_plotlyjs=True`` embeds plotly.js (works offline, ~4 MB); ``"cdn"`` links it.
    The output is deterministic for the same result.
    """
    data = result if isinstance(result, ResidualData) else residual_data(result)
    fig = residual_figure(data, scale=scale)
    html = fig.to_html(full_html=True, include_plotlyjs=include_plotlyjs, div_id="robsim-calibration")
    p = Path(path)
    try:
        write_atomic(p, html)
    except OSError as exc:
        raise InputError(f"cannot write {p}: {exc.strerror or exc}.") from None
    return p
