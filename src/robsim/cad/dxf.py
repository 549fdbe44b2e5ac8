"""DXF drawings through ezdxf into a :class:`Workpiece` of wire edges (no faces).

Lines, arcs, circles, ellipses, splines and LW/2D/3D polylines (exploded into their lines and
arcs) of the model space, and those inside block references, become edges in file order. The
outward normal of every edge is its entity's extrusion direction, so the default tool Z points
against it. The unit comes from the header's ``$INSUNITS``; drawings without one use ``units``
(default ``"mm"``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from robsim.cad.workpiece import Edge, Workpiece
from robsim.errors import InputError
from robsim.spatial import FloatArray

__all__ = ["read"]

_INSUNITS = {1: "inch", 2: "ft", 4: "mm", 5: "cm", 6: "m", 13: "um"}
_UNIT_SCALE = {"mm": 1e-3, "cm": 1e-2, "m": 1.0, "inch": 0.0254, "in": 0.0254, "ft": 0.3048, "um": 1e-6}
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


def _v(p: Any) -> FloatArray:
    return np.array([float(p[0]), float(p[1]), float(p[2]) if len(p) > 2 else 0.0])


def _unit(v: FloatArray) -> FloatArray:
    return v / np.linalg.norm(v)


def _ellipse_length(a: float, b: float, t0: float, t1: float) -> float:
    """Arc length of x = a cos t, y = b sin t (a >= b) from t0 to t1, exact (incomplete elliptic E)."""
    from scipy.special import ellipeinc

    m = 1.0 - (b / a) ** 2
    return float(a * (ellipeinc(np.pi / 2 - t0, m) - ellipeinc(np.pi / 2 - t1, m)))


def _spline_length(knots: FloatArray, poles: FloatArray, weights: FloatArray | None, p: int) -> float:
    from scipy.interpolate import BSpline

    H = poles if weights is None else np.column_stack([poles * weights[:, None], weights])
    b = BSpline(knots, H, p)
    d = b.derivative(1)
    kn = np.unique(knots[p : len(knots) - p])
    a, h = kn[:-1], np.diff(kn)
    x = (a[:, None] + h[:, None] * 0.5 * (_GL_X + 1)).ravel()
    if weights is None:
        sp = np.linalg.norm(d(x), axis=1)
    else:
        Hx, Dx = b(x), d(x)
        w = Hx[:, 3:4]
        sp = np.linalg.norm((Dx[:, :3] - Dx[:, 3:4] * Hx[:, :3] / w) / w, axis=1)
    return float((sp.reshape(len(a), -1) * 0.5 * _GL_W).sum(axis=1) @ h)


def _flatten(entities: Any, depth: int = 0) -> list[Any]:
    out = []
    for e in entities:
        t = e.dxftype()
        if t == "INSERT" and depth < 8:
            out.extend(_flatten(e.virtual_entities(), depth + 1))
        elif t in ("LWPOLYLINE", "POLYLINE"):
            out.extend(_flatten(e.virtual_entities(), depth + 1))
        elif t in ("LINE", "ARC", "CIRCLE", "ELLIPSE", "SPLINE"):
            out.append(e)
    return out


def read(path: str | Path, *, units: str | None = None, **_: Any) -> Workpiece:
    """Read a DXF file (see the module docstring)."""
    import ezdxf
    from ezdxf.math import OCS

    path = Path(path)
    try:
        doc = ezdxf.readfile(str(path))
    except Exception as exc:  # ezdxf raises many types on broken files (DXFError, StopIteration, ValueError)
        detail = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
        raise InputError(f"{path}: not a readable DXF file ({detail})") from None
    file_units = _INSUNITS.get(int(doc.header.get("$INSUNITS", 0)), None)
    units = file_units or units or "mm"
    if units not in _UNIT_SCALE:
        raise InputError(f"units {units!r} for {path} is not one of {sorted(_UNIT_SCALE)}")
    k = _UNIT_SCALE[units]
    edges: list[Edge] = []
    for ent in _flatten(doc.modelspace()):
        t = ent.dxftype()
        ext = _unit(_v(ent.dxf.get("extrusion", (0.0, 0.0, 1.0))))
        if t == "LINE":
            p0, p1 = _v(ent.dxf.start) * k, _v(ent.dxf.end) * k
            L = float(np.linalg.norm(p1 - p0))
            if L <= 0:
                continue
            geom: dict[str, Any] = {"type": "line", "p": p0, "d": (p1 - p0) / L}
            kind, u0, u1, length = "line", 0.0, L, L
        elif t in ("ARC", "CIRCLE"):
            ocs = OCS(ext)
            c = _v(ocs.to_wcs(ent.dxf.center)) * k
            r = float(ent.dxf.radius) * k
            if r <= 0:
                continue
            if t == "CIRCLE":
                u0, u1, kind = 0.0, 2 * np.pi, "circle"
            else:
                u0 = np.radians(float(ent.dxf.start_angle)) % (2 * np.pi)
                u1 = np.radians(float(ent.dxf.end_angle)) % (2 * np.pi)
                if u1 <= u0:
                    u1 += 2 * np.pi
                kind = "arc"
            geom = {"type": "circle", "c": c, "x": _v(ocs.ux), "y": _v(ocs.uy), "r": r}
            length = r * (u1 - u0)
        elif t == "ELLIPSE":
            c = _v(ent.dxf.center) * k
            major = _v(ent.dxf.major_axis) * k
            a = float(np.linalg.norm(major))
            b = a * float(ent.dxf.ratio)
            x = major / a
            y = _unit(np.cross(ext, x))
            u0, u1 = float(ent.dxf.start_param), float(ent.dxf.end_param)
            if u1 <= u0:
                u1 += 2 * np.pi
            geom = {"type": "ellipse", "c": c, "x": x, "y": y, "a": a, "b": b}
            kind = "ellipse"
            length = _ellipse_length(a, b, u0, u1)
        else:  # SPLINE
            try:
                bs = ent.construction_tool()
            except Exception as exc:  # ezdxf raises on splines without usable data
                raise InputError(f"{path}: spline {ent.dxf.handle} cannot be evaluated ({exc})") from None
            p = int(bs.degree)
            poles = np.array([_v(q) for q in bs.control_points]) * k
            knots = np.asarray(bs.knots(), float)
            w = np.asarray(bs.weights(), float) if bs.is_rational else None
            if w is not None and np.ptp(w) < 1e-15:
                w = None
            geom = {"type": "bspline", "degree": p, "knots": knots, "poles": poles, "weights": w}
            kind = "bspline"
            u0, u1 = float(knots[p]), float(knots[len(knots) - p - 1])
            length = _spline_length(knots, poles, w, p)
            ext = _unit(_v(ent.dxf.get("extrusion", (0.0, 0.0, 1.0))))
        start, end = _endpoints(geom, u0, u1)
        numbers: list[Any] = [length, u0, u1, start, end, ext, *(v for v in geom.values() if isinstance(v, (float, np.ndarray)))]
        if not all(np.isfinite(v).all() for v in numbers):
            raise InputError(f"{path}: {t} entity {ent.dxf.handle} has a coordinate or size that is not a finite number")
        if length <= 0:
            continue
        edges.append(
            Edge(id=len(edges), kind=kind, length=float(length), faces=(), u0=u0, u1=u1, geom=geom,
                 start=start, end=end, normal=ext)
        )
    if not edges:
        raise InputError(f"{path}: the DXF file has no lines, arcs, circles, ellipses, splines or polylines")
    return Workpiece(edges, [], source=path, units=units)


def _endpoints(g: dict[str, Any], u0: float, u1: float) -> tuple[FloatArray, FloatArray]:
    if g["type"] == "line":
        return g["p"] + u0 * g["d"], g["p"] + u1 * g["d"]
    if g["type"] in ("circle", "ellipse"):
        a = g.get("r", g.get("a"))
        b = g.get("r", g.get("b"))
        f = lambda u: g["c"] + a * np.cos(u) * g["x"] + b * np.sin(u) * g["y"]  # noqa: E731
        return f(u0), f(u1)
    from scipy.interpolate import BSpline

    H = g["poles"] if g["weights"] is None else np.column_stack([g["poles"] * g["weights"][:, None], g["weights"]])
    P = BSpline(g["knots"], H, g["degree"])(np.array([u0, u1]))
    if g["weights"] is not None:
        P = P[:, :3] / P[:, 3:4]
    return P[0], P[1]
