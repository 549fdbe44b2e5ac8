"""Transcribe ../shared/data/robots.yaml into the robot library shipped with RobSim.

Run from the project root: ``python tools/import_robots.py [path/to/robots.yaml]`` (default
``../shared/data/robots.yaml``). Each selected entry becomes
``src/robsim/robots/library/<id>.yaml`` with every number's source carried over. Selected: the
ABB, KUKA, Fanuc, Yaskawa, Stäubli, Kawasaki and UR entries whose status is tested, official,
published or derived+FK-verified (issue 2), plus the DH reference and Mitsubishi models, which
load as generic chains once their status allows (kept out here: ``unverified``).

``tools/robot_datasheets.yaml`` (in this repository) adds the published values the shared data
lacks (joint limits, speeds, accelerations, payloads, corrections), each with its source; they
are merged over the shared entry. Every library file then states where the controller's base
frame lies in the mounting face (``controller_base_m``, the maker's rule of
``robsim.robots.CONTROLLER_BASE`` unless the data sheet overrides it) and which values are
published, inferred, estimated or stand-ins (``data_status``).
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / ".." / "shared" / "data" / "robots.yaml"
DATASHEETS = ROOT / "tools" / "robot_datasheets.yaml"
OUT = ROOT / "src" / "robsim" / "robots" / "library"

MITSUBISHI_OPW_NOTE = (
    "OPW parameters derived from the ARTE standard DH set (theta = [q1, q2 - pi/2, q3, q4, q5, q6]) as a1 = a_1, "
    "a2 = -a_3, b = 0, c1 = d_1, c2 = a_2, c3 = d_4, c4 = d_6, offsets [0, 0, -90, 0, 0, 180] deg, signs +1; "
    "the OPW FK equals that DH chain (frame 6 = tool0) to 1e-12 m (tools/import_robots.py checks it, "
    "tests/robots/test_robots.py repeats it). The ARTE numbers themselves are unverified."
)

BRANDS = {
    "ABB": "abb",
    "KUKA": "kuka",
    "FANUC": "fanuc",
    "Yaskawa Motoman": "yaskawa",
    "Kawasaki": "kawasaki",
    "Staubli": "staubli",
    "Universal Robots": "ur",
    "Mitsubishi Electric": "mitsubishi",
}
HOME = {
    "abb": [0, 0, 0, 0, 0, 0],
    "kuka": [0, -90, 90, 0, 0, 0],
    "fanuc": [0, 0, 0, 0, 0, 0],
    "yaskawa": [0, 0, 0, 0, 0, 0],
    "kawasaki": [0, 0, -90, 0, -90, 0],
    "staubli": [0, 0, 90, 0, 0, 0],
    "ur": [0, -90, 90, -90, -90, 0],
    "mitsubishi": [0, 0, 90, 0, 90, 0],
}
HOME_SOURCE = {
    "abb": "ABB calibration position (all axes 0)",
    "kuka": "KUKA HOME {A1 0, A2 -90, A3 90, A4 0, A5 0, A6 0} (kinematics.md 2.7)",
    "fanuc": "FANUC zero position (all axes 0)",
    "yaskawa": "Yaskawa zero position (all axes 0)",
    "kawasaki": "#home of the Kawasaki AS reference program (controllers.md 2.8)",
    "staubli": "forearm horizontal (Staubli zero is the arm straight up, an elbow singularity)",
    "ur": "UR home of the reference programs (controllers.md section 0)",
    "mitsubishi": "forearm horizontal, flange down (a common MELFA safe position)",
}


def selected(entry: dict) -> bool:
    status = entry["status"]
    ok = status.startswith(("tested", "official", "published", "derived+FK-verified"))
    if entry["maker"] == "Mitsubishi Electric":  # the only MELFA data: kept, with its status, as OPW
        return entry["kind"] == "dh"
    return entry["maker"] in BRANDS and ok and entry["kind"] in ("opw", "ur_dh")


def _dh_list(text: str) -> list[float]:
    return [float(v) for v in str(text).strip("[]").split()]


def mitsubishi_opw(e: dict) -> dict:
    """OPW parameters of an ARTE DH entry, checked against the DH chain (raises if they differ)."""
    import numpy as np

    d, a = _dh_list(e["parameters"]["d"]), _dh_list(e["parameters"]["a"])
    alpha = [-np.pi / 2, 0, -np.pi / 2, np.pi / 2, -np.pi / 2, 0]
    par = {"a1": a[0], "a2": -a[2], "b": 0.0, "c1": d[0], "c2": a[1], "c3": d[3], "c4": d[5]}
    sys.path.insert(0, str(ROOT / "src"))
    from robsim.robots.chain import chain_from_dh
    from robsim.robots.opw import OPWKinematics

    ch = chain_from_dh(d, a, alpha, [0, -np.pi / 2, 0, 0, 0, 0], convention="standard")
    kin = OPWKinematics(**par, offsets=np.radians([0, 0, -90, 0, 0, 180]), signs=np.ones(6))
    q = np.random.default_rng(0).uniform(-3, 3, (500, 6))
    err = np.abs(ch.fk(q) - kin.fk(q)).max()
    if err > 1e-12:
        raise SystemExit(f"{e['id']}: OPW from DH differs from the DH chain by {err:.2e}")
    return par


def convert(e: dict, sheet: dict) -> dict:
    """The library entry of shared entry ``e`` with the data-sheet values ``sheet`` merged over it."""
    sys.path.insert(0, str(ROOT / "src"))
    from robsim.robots import controller_base

    brand = BRANDS[e["maker"]]
    limits = sheet.get("joint_limits_deg", e.get("joint_limits_deg"))
    if limits is not None:
        if any(lim == "unlimited" for lim in limits):
            raise SystemExit(f"{e['id']}: an 'unlimited' joint needs a bound in {DATASHEETS.name}")
        limits = [[float(v) for v in lim] for lim in limits]
    sources = dict(e.get("sources", {}))
    sources.update(sheet.get("sources", {}))
    if e["kind"] == "dh":
        params = mitsubishi_opw(e)
        kind, offsets, signs = "opw", [0.0, 0.0, -90.0, 0.0, 0.0, 180.0], [1] * 6
        sources["parameters"] = f"{sources.get('all', '')}; {MITSUBISHI_OPW_NOTE}"
    else:
        params = {k: float(v) for k, v in sheet.get("parameters", e["parameters"]).items()}
        kind = e["kind"]
        offsets = [float(v) for v in e.get("offsets_deg", [0] * 6)]
        signs = [int(v) for v in e.get("sign_corrections", [1] * 6)]
    speed = sheet.get("max_speed_deg_s", e.get("max_speed_deg_s"))
    base, base_status, base_source = controller_base(brand, kind, params)
    base_sheet = sheet.get("controller_base", {})
    out = {
        "id": e["id"],
        "name": sheet.get("name", e["name"]),
        "maker": e["maker"],
        "brand": brand,
        "kind": kind,
        "parameters": params,
        "offsets_deg": offsets,
        "sign_corrections": signs,
        "joint_limits_deg": limits,
        "max_speed_deg_s": None if speed is None else [float(v) for v in speed],
        "home_deg": HOME[brand],
        "controller_base_m": base,
        "status": sheet.get("status", e["status"]),
        "sources": {**sources, "home": HOME_SOURCE[brand],
                    "controller_base": base_sheet.get("source", base_source),
                    "transcribed_from": "shared/data/robots.yaml and tools/robot_datasheets.yaml (RobSim project data, "
                                        "compiled from the sources above)"},
    }
    for key in ("max_accel_deg_s2", "payload_kg", "max_tcp_speed_m_s"):
        if key in sheet:
            out[key] = sheet[key]
    out["data_status"] = {"controller_base": base_sheet.get("status", base_status)}
    if brand == "mitsubishi":  # the ARTE limits and speeds carry ARTE's status (kinematics.md 1.4)
        out["data_status"].update(joint_limits="unverified", max_speed="unverified")
    for key in ("verified", "notes"):
        if key in e:
            out[key] = e[key]
    if "notes" in sheet:
        out["notes"] = sheet["notes"]
    return out


def main() -> int:
    src = Path(sys.argv[1]) if len(sys.argv) > 1 else SRC
    data = yaml.safe_load(src.read_text())
    sheets = yaml.safe_load(DATASHEETS.read_text())["robots"]
    OUT.mkdir(parents=True, exist_ok=True)
    for old in OUT.glob("*.yaml"):
        old.unlink()
    n = 0
    for e in data["robots"]:
        if not selected(e):
            continue
        text = "# Transcribed by tools/import_robots.py; every number's source is under `sources`.\n"
        text += yaml.safe_dump(convert(e, sheets.pop(e["id"], {})), sort_keys=False, width=120, allow_unicode=True)
        (OUT / f"{e['id']}.yaml").write_text(text)
        n += 1
    if sheets:
        raise SystemExit(f"{DATASHEETS.name} names robots that are not in the library: {', '.join(sheets)}")
    print(f"wrote {n} robots to {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
