"""The collision world of the built-in demo cell (needs robsim.cell and the demo data)."""

from __future__ import annotations

import numpy as np
import pytest

from _paths import ROOT
from robsim import cell as cell_mod
from robsim.collision import CollisionWorld

DEMO = ROOT / "src" / "robsim" / "data" / "demo" / "cell.yaml"


@pytest.fixture(scope="module")
def demo():
    cell = cell_mod.load(DEMO)
    return cell, CollisionWorld.from_cell(cell)


def test_demo_world_home_is_free(demo):
    cell, w = demo
    assert "workpiece" in w.obstacle_names and {"pedestal", "table"} <= set(w.obstacle_names)
    # the robot stands on the pedestal: a mounting contact, not a collision
    assert w.allowed[frozenset(("base", "pedestal"))] == "the robot base stands on it"
    res = w.check(cell.home)
    assert not bool(res.in_collision[0]), res.collisions(0)
    assert res.min_clearance[0] > 0.0


def test_demo_world_sees_the_table(demo):
    cell, w = demo
    # J2 far forward and J3 down drives the wrist into the table top (700 mm high, 1050 mm ahead)
    q = np.radians([0.0, 80.0, 40.0, 0.0, 60.0, 0.0])
    res = w.check(q)
    assert any(b in ("table", "workpiece") for _, b, _ in res.collisions(0))
