"""Obstacle clearance of footprints that are not square (a != b): the mutants of
tools/mutants.py (`obst_*`: a and b swapped, the rotation dropped or transposed, the
half-diagonal circle, the overlap depth with the wrong sign, ...) all look right on the
default 9 x 9 cm square, so every check here uses a 12 x 5 cm slider.

Independent check: the signed distance is recomputed by densely sampling the rotated
rectangle's boundary in the world frame (corners from the pose, 0.05 mm apart along the
edges), with the sign from a world-frame point-in-rectangle test (the projections on the
two edge directions), not the body-frame box distance of ``obstacles.clearance``.
"""
import math
from types import SimpleNamespace

import numpy as np
import pytest

from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.planning.obstacles import (clearance, clearance_summary, cover_circles, is_clear, is_collision,
                                              min_clearance, plan_clear_route)
from pushslider_cg.planning.planner import PlannerSettings, PlanningError, check_goals

A, B = 0.12, 0.05  # m: long along the pushing direction, narrow face
SLIDER = SliderParams(a=A, b=B)
STEP = 5e-5  # m between boundary samples: the sampled distance is within STEP / 2 of the exact one


def boundary_points(state, a=A, b=B):
    """World coordinates (2, n) of points every STEP along the a x b rectangle's edges at ``state``."""
    x, y, th = state[:3]
    u = np.arange(-a / 2, a / 2 + STEP / 2, STEP)
    v = np.arange(-b / 2, b / 2 + STEP / 2, STEP)
    body = np.hstack([np.vstack([u, np.full_like(u, -b / 2)]), np.vstack([u, np.full_like(u, b / 2)]),
                      np.vstack([np.full_like(v, -a / 2), v]), np.vstack([np.full_like(v, a / 2), v])])
    c, s = math.cos(th), math.sin(th)
    return np.vstack([x + c * body[0] - s * body[1], y + s * body[0] + c * body[1]])


def sampled_clearance(state, circle, a=A, b=B) -> float:
    """Signed distance from the circle to the rectangle: the nearest sampled boundary point,
    negative (and through the rectangle) when the centre is inside, minus the radius."""
    px, py, r = circle
    pts = boundary_points(state, a, b)
    d = float(np.min(np.hypot(pts[0] - px, pts[1] - py)))
    x, y, th = state[:3]
    along = (px - x) * math.cos(th) + (py - y) * math.sin(th)  # onto the long edge's direction
    across = -(px - x) * math.sin(th) + (py - y) * math.cos(th)
    inside = abs(along) < a / 2 and abs(across) < b / 2
    return (-d if inside else d) - r


def random_cases(n, seed):
    rng = np.random.default_rng(seed)
    states = np.vstack([rng.uniform(-0.08, 0.08, (2, n)), rng.uniform(-math.pi, math.pi, n), np.zeros(n)])
    circles = [(0.01, -0.005, 0.004), (0.05, 0.02, 0.01), (-0.03, 0.0, 0.002)]
    return states, circles


def test_clearance_of_a_12_x_5_footprint_agrees_with_the_sampled_boundary():
    states, circles = random_cases(120, 3)
    c = clearance(states, circles, A, B)
    ref = np.array([[sampled_clearance(states[:, k], o) for k in range(states.shape[1])] for o in circles])
    np.testing.assert_allclose(c, ref, atol=STEP)
    assert (c < -0.004).any() and (c > 0.01).any()  # deep overlaps and clear poses both drawn


@pytest.mark.parametrize("deg", [0.0, 30.0, 90.0, 135.0])
def test_a_circle_beside_the_long_side_is_near_and_beside_the_short_side_far(deg):
    """The rotation and the two extents: a circle 4 cm from the centre along the body's y axis is
    1.5 cm from the 5 cm face's long side, along the body's x axis it is inside (2 cm deep)."""
    th = math.radians(deg)
    ey, ex = (-math.sin(th), math.cos(th)), (math.cos(th), math.sin(th))
    r = 0.005
    on_y, on_x = (0.04 * ey[0], 0.04 * ey[1], r), (0.04 * ex[0], 0.04 * ex[1], r)
    c = clearance(np.array([[0.0], [0.0], [th]]), [on_y, on_x], A, B)[:, 0]
    assert c[0] == pytest.approx(0.04 - B / 2 - r, abs=1e-12)
    assert c[1] == pytest.approx(-(A / 2 - 0.04) - r, abs=1e-12)  # inside: minus the depth to the short side


def test_deep_inside_the_clearance_is_minus_the_depth_to_the_nearest_side():
    """The centre inside: -(distance to the nearest side) - r, never a positive number."""
    x0 = np.array([[0.2], [-0.1], [0.7]])
    th = 0.7
    for u, v in ((0.0, 0.0), (0.05, 0.0), (0.0, 0.02), (-0.03, -0.01)):
        px, py = 0.2 + math.cos(th) * u - math.sin(th) * v, -0.1 + math.sin(th) * u + math.cos(th) * v
        depth = min(A / 2 - abs(u), B / 2 - abs(v))
        assert clearance(x0, [(px, py, 0.001)], A, B)[0, 0] == pytest.approx(-depth - 0.001, abs=1e-12)


def test_the_half_diagonal_circle_is_not_the_footprint():
    """Off a corner's diagonal the rectangle is far smaller than its circumscribed circle."""
    th = 0.3
    state = np.array([0.0, 0.0, th, 0.0])
    circle = (0.045 * -math.sin(th), 0.045 * math.cos(th), 0.002)  # 4.5 cm along the body's y
    c = clearance(state[:, None], [circle], A, B)[0, 0]
    assert c == pytest.approx(sampled_clearance(state, circle), abs=STEP)
    assert c > 0.015  # a circle of radius hypot(a, b)/2 = 6.5 cm would call this an overlap


def test_touching_is_clear_and_no_collision_any_overlap_is_one():
    assert is_clear(0.0) and not is_collision(0.0)
    assert is_collision(-1e-12) and not is_clear(-1e-12, 0.0) and not is_clear(0.0099, 0.01)
    np.testing.assert_array_equal(is_collision(np.array([-0.001, 0.0, 0.001])), [True, False, False])


def test_min_clearance_names_the_nearest_obstacle_and_sample():
    states = np.array([[0.0, 0.1, 0.2], [0.0, 0.0, 0.0], [0.0, math.pi / 2, 0.0]])
    obstacles = [(0.1, 0.05, 0.005), (0.3, 0.0, 0.01)]
    c, i, k = min_clearance(states, obstacles, A, B)
    # the pose at x = 0.1 turned by 90 deg puts its 12 cm side along y: the circle at (0.1, 0.05) is 1 cm in
    assert (i, k) == (0, 1) and c == pytest.approx(-(A / 2 - 0.05) - 0.005, abs=1e-12)


def test_the_four_cover_circles_cover_the_footprint():
    cx, cy, cr = cover_circles(SLIDER)
    u, v = np.meshgrid(np.linspace(-A / 2, A / 2, 61), np.linspace(-B / 2, B / 2, 26))
    d = np.hypot(u.ravel()[:, None] - cx, v.ravel()[:, None] - cy) - cr
    assert np.all(d.min(axis=1) <= 1e-12)


def test_the_summary_uses_the_sliders_own_a_and_b():
    xs = np.array([[0.0, 0.0, math.pi / 2, 0.0], [0.01, 0.0, math.pi / 2, 0.0]])
    obstacles = [(0.0, 0.07, 0.005)]  # 7 cm along y: 1 cm beyond the turned 12 cm side
    sc = SimpleNamespace(obstacles=obstacles, margin=0.0, _slider=SLIDER)
    s = clearance_summary(xs, sc)
    ref = min(sampled_clearance(x, obstacles[0]) for x in xs)
    assert s["min_clearance_m"] == pytest.approx(ref, abs=STEP) and not s["collided"]
    assert ref == pytest.approx(0.07 - A / 2 - 0.005, abs=STEP)


def test_a_point_goal_no_heading_can_clear_is_refused_before_planning():
    """Within r + b/2 of a circle every heading of a 12 x 5 footprint overlaps it."""
    goals = check_goals([[0.3, 0.0]])
    with pytest.raises(PlanningError, match="goal 1"):
        plan_clear_route([0, 0, 0, 0], goals, SLIDER, MPCSettings(p_y_max=0.02, v_t_max=0.3), PlannerSettings(),
                         [(0.3, 0.03, 0.01)], 0.0)
