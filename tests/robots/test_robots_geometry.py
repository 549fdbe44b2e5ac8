"""Generated robot link solids and the torch shape."""

from __future__ import annotations

import numpy as np
import pytest

import robsim
from robsim import spatial as sp
from robsim.robots import geometry


@pytest.mark.parametrize("rid", robsim.robots.names())
def test_every_library_robot_gets_solids_that_span_its_joints(rid):
    r = robsim.robots.load(rid)
    links = geometry.generate(r)
    assert len(links) == r.dof + 1
    q = r.random_joints(3, seed=1)
    L = r.link_poses(q)
    X = r.fk(q)
    for k in range(3):
        # the last link's solids reach the flange: the flange origin lies within 1 mm of them
        last = links[-1]
        V, _ = geometry.shapes_mesh(last.shapes, sections=12)
        W = V @ L[k, -1, :3, :3].T + L[k, -1, :3, 3]
        assert np.linalg.norm(W - X[k, :3, 3], axis=1).min() < geometry.robot_scale(r)
    for lk in links:
        for s in lk.shapes:
            assert np.all(np.isfinite(s.p0)) and s.radius >= 0
            if s.kind == "capsule":
                assert s.radius > 0.01


def test_torch_ends_just_before_the_tcp():
    X_FT = sp.pose(sp.rot_y(np.radians(25)), [0.095, 0.0, 0.38])
    V, F = geometry.shapes_mesh(geometry.torch_shapes(X_FT, stick_out=0.015), sections=48)
    assert F.max() < len(V)
    d = np.linalg.norm(V - X_FT[:3, 3], axis=1)
    assert d.min() == pytest.approx(0.015, abs=1e-4)  # the nozzle stops short of the TCP by the wire stick-out
    assert V[:, 2].min() >= -1e-9  # nothing behind the flange
