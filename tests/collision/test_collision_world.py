"""The collision package after its cut: every public name where it was, the model and the world
apart, and a trajectory check built from its states' clearances."""

from __future__ import annotations

import importlib

import numpy as np
import pytest

import robsim.robots as robots
from robsim.collision.results import TrajectoryCheck

PUBLIC = ["Tool", "Obstacle", "CollisionWorld", "CheckResult", "TrajectoryCheck", "Event", "load_mesh",
          "distance_between", "densify", "segment_distance", "DEFAULT_WARN_DISTANCE", "DEFAULT_CONTACT_ZONE",
          "DEFAULT_TCP_RESOLUTION", "DEFAULT_JOINT_RESOLUTION"]


def test_every_public_name_stays_in_robsim_collision():
    collision = importlib.import_module("robsim.collision")
    assert set(PUBLIC) <= set(collision.__all__)
    for name in PUBLIC:
        assert getattr(collision, name) is not None
    assert collision.DEFAULT_WARN_DISTANCE == 0.010 and collision.DEFAULT_CONTACT_ZONE == 0.003
    assert collision.DEFAULT_TCP_RESOLUTION == 0.002 and collision.DEFAULT_JOINT_RESOLUTION == pytest.approx(np.pi / 180)


def test_the_world_is_the_model_plus_queries():
    from robsim.collision import CollisionWorld
    from robsim.collision.model import CollisionModel

    w = CollisionWorld(robots.load("abb_irb2400_10"))
    assert isinstance(w, CollisionModel) and not hasattr(w, "roadmap_cache")
    assert w.allowed[frozenset(("link_4", "link_6"))] == "wrist links kept apart by the J5 limits (generated solids)"
    assert len(w.pairs) == w._n_self_pairs and w.pair_margin.shape == (len(w.pairs),)


def test_trajectory_check_from_states_numbers():
    pairs = [("link_2", "link_5"), ("link_4", "table"), ("tool", "table")]
    # 3 samples, 6 checked states: seg is the sample at or before each state
    seg = np.array([0, 0, 1, 1, 1, 2])
    t = np.array([0.0, 0.5, 1.0, 1.25, 1.5, 2.0])
    C = np.array([
        [0.30, 0.050, 0.020],
        [0.30, 0.004, 0.010],
        [0.30, -0.002, 0.008],
        [0.30, -0.003, 0.009],
        [0.30, 0.006, 0.020],
        [0.30, 0.040, 0.030],
    ])
    pair_min = C.min(axis=0)
    tc = TrajectoryCheck.from_states(pairs, C, pair_min, t, seg, np.array([7, 8, 9]), 3, 1, 0.010)
    assert not tc.ok and tc.states_checked == 6 and tc.min_clearance_m == pytest.approx(-0.003)
    [hit] = tc.collisions
    assert hit.pair == ("link_4", "table") and hit.value_m == pytest.approx(0.003)
    assert (hit.t, hit.t_start, hit.t_end, hit.sample, hit.instruction) == (1.25, 1.0, 1.25, 1, 8)
    near = [(e.pair[0], e.t_start, e.t_end, round(e.value_m, 6)) for e in tc.near_misses]
    assert near == [("link_4", 0.5, 0.5, 0.004), ("tool", 1.0, 1.25, 0.008), ("link_4", 1.5, 1.5, 0.006)]
    assert tc.colliding_samples.tolist() == [False, True, False]
    assert tc.colliding_objects == {1: ["link_4", "table"]}
    # obstacle pairs only (the first pair is a self pair): per sample the smallest over its states
    assert tc.sample_clearance.tolist() == pytest.approx([0.004, -0.003, 0.030])
    assert tc.pair_clearance == pytest.approx({"link_2|link_5": 0.30, "link_4|table": -0.003, "tool|table": 0.008})
