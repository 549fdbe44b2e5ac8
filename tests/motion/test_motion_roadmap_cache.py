"""The roadmap cache owns the roadmaps: one per world, reused, dropped with its world; the world
carries no roadmap attribute."""

from __future__ import annotations

import gc

import numpy as np
import pytest

import robsim.robots as robots
from robsim.collision import CollisionWorld, Obstacle
from robsim.motion.roadmap import RoadmapCache, plan_transition, roadmap_for
from robsim.spatial import transl

Q_START = np.radians([-40.0, 30.0, 0.0, 0.0, 40.0, 0.0])
Q_GOAL = np.radians([40.0, 30.0, 0.0, 0.0, 40.0, 0.0])


@pytest.fixture(scope="module")
def abb():
    return robots.load("abb_irb2400_10")


def _pillar_world(abb) -> CollisionWorld:
    return CollisionWorld(abb, fixtures=[Obstacle.box("pillar", (0.15, 0.15, 3.0), transl([1.0, 0.0, 1.5]))])


def test_a_passed_cache_owns_the_roadmap_and_drops_it_with_the_world(abb):
    w = _pillar_world(abb)
    cache = RoadmapCache()
    rm = roadmap_for(w, cache=cache, n_nodes=60, k=6)
    plan = plan_transition(w, Q_START, Q_GOAL, cache=cache)
    assert plan.ok and plan.method == "roadmap" and len(cache) == 1
    assert roadmap_for(w, cache=cache) is rm and len(rm.nodes) >= 60
    assert RoadmapCache().get(w, n_nodes=5, k=2) is not rm  # another owner, another roadmap
    assert not hasattr(w, "roadmap_cache")
    again = plan_transition(w, Q_START, Q_GOAL, cache=cache)  # the same roadmap: its edge checks are kept
    assert np.array_equal(again.waypoints, plan.waypoints) and again.edge_checks < plan.edge_checks
    del w, rm, plan, again
    gc.collect()
    assert len(cache) == 0


def test_the_cache_alone_keeps_no_world_alive(abb):
    cache = RoadmapCache()
    for _ in range(3):
        cache.get(_pillar_world(abb), n_nodes=20, k=3)
    gc.collect()
    assert len(cache) == 0
