"""``robsim cad info`` and ``robsim cad pick``: a part's faces, edges and loops, and what lies under a point.

The headless twins of the studio's picking, for scripts and for people without a browser. Millimetres
and the part's own frame (K), as in the CAD file.
"""

from __future__ import annotations

import json
from typing import Annotated, Any

import typer

from robsim.cli.shell import NUMBER_ARGS, app, console

cad_app = typer.Typer(help="What a CAD part is made of: faces, edges, loops; picking by point or ray.",
                      no_args_is_help=True)
app.add_typer(cad_app, name="cad")

_UNITS = typer.Option(help="Length unit of a file that stores none (BREP, STL, OBJ; default mm).")


def _load(part: str, units: str | None) -> Any:
    from robsim import cad

    return cad.load(part, **({"units": units} if units else {}))


def _xyz(v: Any) -> str:
    return " ".join(f"{x:.3f}" for x in v)


@cad_app.command("info")
def info_cmd(
    part: Annotated[str, typer.Argument(help="CAD file: STEP, IGES, BREP, STL, OBJ, PLY, DXF.")],
    as_json: Annotated[bool, typer.Option("--json", help='Print {"faces": [...], "edges": [...]} as JSON.')] = False,
    units: Annotated[str | None, _UNITS] = None,
) -> None:
    """Every face (kind, area, centroid, normal, loops) and every edge (kind, length, ends, faces, loops, free)."""
    from robsim.cad import topology

    wp = _load(part, units)
    data = topology.as_mm(topology.describe(wp))
    if as_json:
        typer.echo(json.dumps(data, indent=1))
        return
    from rich.table import Table

    faces = Table("face", "kind", "area mm2", "centroid mm", "normal", "loops (edge ids, outer first)", box=None,
                  title=f"{wp.source.name}: {len(wp.faces)} faces", title_justify="left")
    for f in data["faces"]:
        loops = "; ".join(" ".join(map(str, loop)) for loop in f["loops"])
        faces.add_row(str(f["id"]), f["kind"], f"{f['area_mm2']:.3f}", _xyz(f["centroid"]),
                      " ".join(f"{x:.4f}" for x in f["normal"]), loops)
    free = sum(e["free"] for e in data["edges"])
    title = (f"{len(wp.edges)} edges (a drawing: no faces)" if not wp.faces else
             f"{len(wp.edges)} edges, {free} free (bound no face: annotation or construction wires)")
    edges = Table("edge", "kind", "length mm", "start mm", "end mm", "faces", "free", box=None, title=title,
                  title_justify="left")
    for e in data["edges"]:
        edges.add_row(str(e["id"]), e["kind"], f"{e['length_mm']:.3f}", _xyz(e["start"]), _xyz(e["end"]),
                      " ".join(map(str, e["faces"])) or "-", "free" if e["free"] else "")
    console.print(faces, markup=False, highlight=False)
    console.print(edges, markup=False, highlight=False)


@cad_app.command("pick", context_settings=NUMBER_ARGS)
def pick_cmd(
    part: Annotated[str, typer.Argument(help="CAD file: STEP, IGES, BREP, STL, OBJ, PLY, DXF.")],
    at: Annotated[tuple[float, float, float], typer.Option("--at", help="Point (or ray origin) X Y Z, mm, "
                                                           "in the part's frame.")],
    direction: Annotated[tuple[float, float, float] | None, typer.Option(
        "--dir", help="Ray direction DX DY DZ: pick the first face the ray hits and the edge nearest the hit.")] = None,
    free: Annotated[bool, typer.Option("--free", help="Let free wires (edges on no face) be picked.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON.")] = False,
    units: Annotated[str | None, _UNITS] = None,
) -> None:
    """The nearest face and edge to a point, or the face a ray hits first and the edge nearest the hit."""
    import numpy as np

    from robsim.cad import topology

    p, d = topology.pick_args(np.asarray(at, dtype=float) * 1e-3, direction)  # bad numbers fail before the read
    res = topology.as_mm(topology.pick(_load(part, units), p, d, free=free))
    if as_json:
        typer.echo(json.dumps(res, indent=1))
        return
    f, e = res["face"], res["edge"]
    how = "along the ray" if direction is not None else "from the point"
    if f is None:
        console.print("face: none (the ray hits no face)" if direction is not None else "face: none (the part has "
                      "no faces)", markup=False, highlight=False)
    else:
        console.print(f"face {f['id']} ({f['kind']}), {f['distance_mm']:.3f} mm {how}; nearest point "
                      f"{_xyz(f['point'])} mm", markup=False, highlight=False)
    if e is None:
        console.print("edge: none", markup=False, highlight=False)
    else:
        ref = "from the hit point" if direction is not None else "from the point"
        console.print(f"edge {e['id']} ({e['kind']}), {e['distance_mm']:.3f} mm {ref}; nearest point "
                      f"{_xyz(e['point'])} mm", markup=False, highlight=False)
