"""Joint-space transitions around obstacles (straight segment, lazy PRM, shortcuts)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import robsim.robots as robots
from robsim.collision import CollisionWorld, Obstacle
from robsim.errors import InputError
from robsim.motion.roadmap import Roadmap, plan_transition, roadmap_for
from robsim.spatial import transl

Q_START = np.radians([-40.0, 30.0, 0.0, 0.0, 40.0, 0.0])
Q_GOAL = np.radians([40.0, 30.0, 0.0, 0.0, 40.0, 0.0])


@pytest.fixture(scope="module")
def abb():
    return robots.load("abb_irb2400_10")


@pytest.fixture(scope="module")
def pillar_world(abb):
    # a floor-to-ceiling pillar 1 m in front of the robot, across the direct J1 sweep
    return CollisionWorld(abb, fixtures=[Obstacle.box("pillar", (0.15, 0.15, 3.0), transl([1.0, 0.0, 1.5]))])


def test_free_transition_is_the_straight_segment(abb):
    w = CollisionWorld(abb, fixtures=[Obstacle.box("pillar", (0.15, 0.15, 3.0), transl([-1.0, 0.0, 1.5]))])
    plan = plan_transition(w, Q_START, Q_GOAL)
    assert plan.ok and plan.method == "direct" and plan.blocked_by is None
    assert np.array_equal(plan.waypoints, np.stack([Q_START, Q_GOAL]))


def test_plan_goes_around_the_fixture(pillar_world):
    w = pillar_world
    free, hits = w.motion_free(np.stack([Q_START, Q_GOAL]))
    assert not free and max(hits, key=hits.get)[1] == "pillar"
    plan = plan_transition(w, Q_START, Q_GOAL, roadmap=Roadmap(w, seed=0))
    assert plan.ok and plan.method == "roadmap"
    assert plan.blocked_by is not None and plan.blocked_by[1] == "pillar"
    wp = plan.waypoints
    assert np.array_equal(wp[0], Q_START) and np.array_equal(wp[-1], Q_GOAL) and len(wp) >= 3
    # re-checked at half the resolutions: no collision anywhere on the motion
    tc = w.check_trajectory(np.arange(len(wp), dtype=float), wp, tcp_resolution=0.001, joint_resolution=math.radians(0.5))
    assert tc.ok and tc.collisions == [] and tc.min_clearance_m > 0
    assert tc.states_checked > 1000
    json.dumps(plan.to_dict())


def test_roadmap_is_deterministic_and_reused(pillar_world):
    w = pillar_world
    a = plan_transition(w, Q_START, Q_GOAL, roadmap=Roadmap(w, seed=3))
    b = plan_transition(w, Q_START, Q_GOAL, roadmap=Roadmap(w, seed=3))
    assert np.array_equal(a.waypoints, b.waypoints)
    rm = roadmap_for(w)
    assert roadmap_for(w) is rm
    first = plan_transition(w, Q_START, Q_GOAL)
    again = plan_transition(w, Q_START, Q_GOAL)  # edges already checked are not checked again
    assert np.array_equal(first.waypoints, again.waypoints) and again.edge_checks < first.edge_checks


def test_failure_names_the_blocking_obstacle(pillar_world):
    w = pillar_world
    tiny = Roadmap(w, n_nodes=3, k=1, max_nodes=3, seed=0)
    plan = plan_transition(w, Q_START, Q_GOAL, roadmap=tiny)
    assert not plan.ok and plan.method == "failed" and plan.waypoints.shape == (0, 6)
    assert plan.blocked_by[1] == "pillar" and "pillar" in plan.reason


def test_goal_in_collision_is_reported(pillar_world):
    goal = np.radians([0.0, 30.0, 0.0, 0.0, 40.0, 0.0])  # the wrist inside the pillar
    plan = plan_transition(pillar_world, Q_START, goal)
    assert not plan.ok and "goal configuration is in collision" in plan.reason and plan.blocked_by[1] == "pillar"


def test_bad_input(pillar_world):
    with pytest.raises(InputError):
        plan_transition(pillar_world, Q_START[:5], Q_GOAL)
    with pytest.raises(InputError):
        Roadmap(pillar_world, limits=np.zeros((6, 2)))
