"""The paper's line, arc and Bezier formulas (its eqs. 1-4) against hand-worked numbers."""

from __future__ import annotations

import numpy as np
import pytest

from robsim.path import paper


def test_line_points_eq1():
    # p0 = (1, 2, 3), d = (m, n, p) = (2, 0, -1), t = 0, 0.5, 2 -> x = 1 + 2t, y = 2, z = 3 - t
    P = paper.line_points([1, 2, 3], [2, 0, -1], [0, 0.5, 2])
    assert np.allclose(P, [[1, 2, 3], [2, 2, 2.5], [5, 2, 1]])


def test_line_frame_matches_the_printed_matrix():
    # d = (1, 0, 0), n1 = (0, 0, 1): columns [d, n1 x d, n1] = [(1,0,0), (0,1,0), (0,0,1)]
    T = paper.line_frames([[4.0, 5.0, 6.0]], [1, 0, 0], [0, 0, 1])[0]
    assert np.allclose(T, [[1, 0, 0, 4], [0, 1, 0, 5], [0, 0, 1, 6], [0, 0, 0, 1]])
    # d = (m, n, p) = (0, 1, 0), n1 = (1, 0, 0): second column
    # (p v1 - n w1, m w1 - p u1, n u1 - m v1) = (0 - 0, 0 - 0, 1 - 0) = (0, 0, 1)
    T = paper.line_frames([[0.0, 0.0, 0.0]], [0, 1, 0], [1, 0, 0])[0]
    assert np.allclose(T[:3, 1], [0, 0, 1])
    assert np.linalg.det(T[:3, :3]) == pytest.approx(1.0)


def test_arc_points_eq2_hand_worked():
    # s = (1, 0, 0), e = (0, 1, 0), o = 0, R = 1, delta = 0.5: v = (0.5, 0.5, 0), kt = 1 / 0.70711 = 1.41421,
    # p = (0.70711, 0.70711, 0): the chord midpoint projected onto the circle
    P = paper.arc_points_paper([1, 0, 0], [0, 1, 0], [0, 0, 0], 1.0, [0.0, 0.5, 1.0])
    assert np.allclose(P, [[1, 0, 0], [np.sqrt(0.5), np.sqrt(0.5), 0], [0, 1, 0]])
    # delta = 0.25: v = (0.75, 0.25, 0), |v| = 0.790569, p = (0.948683, 0.316228, 0): angle 18.43 deg,
    # not the 22.5 deg of an even split; the uneven spacing the module docstring describes
    p = paper.arc_points_paper([1, 0, 0], [0, 1, 0], [0, 0, 0], 1.0, [0.25])[0]
    assert np.allclose(p, [0.948683298, 0.316227766, 0], atol=1e-9)
    assert np.degrees(np.arctan2(p[1], p[0])) == pytest.approx(18.4349488, abs=1e-6)
    # R = 2 about o = (1, 1, 0)
    p = paper.arc_points_paper([3, 1, 0], [1, 3, 0], [1, 1, 0], 2.0, [0.5])[0]
    assert np.allclose(p, [1 + np.sqrt(2), 1 + np.sqrt(2), 0])


def test_arc_frame():
    # p = (0, 2, 0) on a circle about o = 0 with n = (0, 0, 1): d = (0, 1, 0), n x d = (-1, 0, 0)
    T = paper.arc_frames([[0.0, 2.0, 0.0]], [0, 0, 0], [0, 0, 1])[0]
    assert np.allclose(T[:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    assert np.allclose(T[:3, 3], [0, 2, 0])


CTRL = [[0, 0, 0], [1, 2, 0], [3, 2, 0], [4, 0, 0]]


def test_bezier_points_eq3_hand_worked():
    # u = 0.5: weights 1/8, 3/8, 3/8, 1/8 -> (0 + 3/8 + 9/8 + 4/8, 0 + 6/8 + 6/8 + 0) = (2, 1.5)
    # u = 0.25: weights 27/64, 27/64, 9/64, 1/64 -> x = (27 + 27 + 4) / 64 = 0.90625, y = (54 + 18) / 64 = 1.125
    P = paper.bezier_points(CTRL, [0, 0.25, 0.5, 1])
    assert np.allclose(P, [[0, 0, 0], [0.90625, 1.125, 0], [2, 1.5, 0], [4, 0, 0]])


def test_bezier_derivative_eq4_corrected_hand_worked():
    # n = 3, differences (1, 2), (2, 0), (1, -2); u = 0.5: 3 (0.25 (1, 2) + 0.5 (2, 0) + 0.25 (1, -2)) = (4.5, 0)
    # u = 0: 3 (p1 - p0) = (3, 6); u = 1: 3 (p3 - p2) = (3, -6)
    D = paper.bezier_derivative(CTRL, [0, 0.5, 1])
    assert np.allclose(D, [[3, 6, 0], [4.5, 0, 0], [3, -6, 0]])
    # and it is the derivative of eq. 3 (central differences)
    u = np.linspace(0.05, 0.95, 7)
    h = 1e-6
    fd = (paper.bezier_points(CTRL, u + h) - paper.bezier_points(CTRL, u - h)) / (2 * h)
    assert np.allclose(paper.bezier_derivative(CTRL, u), fd, atol=1e-6)


def test_bezier_frames_are_right_handed_and_follow_the_rule():
    u = np.linspace(0, 1, 11)
    P = paper.bezier_points(CTRL, u)
    T = paper.bezier_derivative(CTRL, u)
    X = paper.bezier_frames(P, T)
    R = X[:, :3, :3]
    assert np.allclose(np.linalg.det(R), 1.0)
    # X is the chord to the next point; Z = n x t normalised: this arch turns clockwise seen from
    # +z, so the chord n lies clockwise of the tangent t and n x t points along +z (the last point,
    # which has no next point, keeps the Z before it)
    chord = np.diff(P, axis=0)
    assert np.allclose(X[:-1, :3, 0], chord / np.linalg.norm(chord, axis=1, keepdims=True))
    assert np.allclose(X[:, :3, 2], [0, 0, 1])


def test_bezier_frames_on_a_straight_stretch_fall_back():
    P = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float)
    X = paper.bezier_frames(P, np.tile([1.0, 0, 0], (3, 1)), fallback_z=[0, 0, 1])
    assert np.allclose(X[:, :3, 2], [0, 0, 1]) and np.allclose(X[:, :3, 0], [1, 0, 0])


def test_arc_eq2_cannot_reach_past_180_degrees():
    # a 270 degree counter-clockwise arc from (1, 0) to (0, -1): eq. 2 walks the chord, so every
    # point lands on the short 90 degree arc between them (the fourth quadrant), never beyond
    P = paper.arc_points_paper([1, 0, 0], [0, -1, 0], [0, 0, 0], 1.0, np.linspace(0, 1, 9))
    ang = np.degrees(np.arctan2(P[:, 1], P[:, 0]))
    assert np.all((ang <= 0) & (ang >= -90))
    assert np.allclose(np.linalg.norm(P, axis=1), 1.0)
    # and a half circle is undefined at its middle: the chord passes through the centre
    with np.errstate(divide="ignore", invalid="ignore"):
        mid = paper.arc_points_paper([1, 0, 0], [-1, 0, 0], [0, 0, 0], 1.0, [0.5])
    assert not np.isfinite(mid).all()
