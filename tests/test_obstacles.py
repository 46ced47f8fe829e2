"""Obstacles: the footprint clearance, routes around obstacles for goals and track references,
the closed-loop clearance, and the mistakes a user can make with obstacles.

Independent check: the clearance of the slider's footprint is recomputed here as a
polygon-circle distance (the rotated rectangle's corners in the world, point-in-polygon by
edge cross products, else the nearest edge by point-segment distance), not the body-frame
box distance of ``obstacles.clearance``.
"""
import math
import subprocess
import sys

import numpy as np
import pytest

from pushslider_cg import config as config_mod
from pushslider_cg.planning import references as refs
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.planning.obstacles import clearance, plan_clear_route
from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.planning.planner import PlannerSettings, PlanningError, check_goals, plan_path
from pushslider_cg.simulation.plant import Plant
from pushslider_cg.simulation.simulate import run_closed_loop, summarize

MPC = MPCSettings(v_t_max=0.3)
SLIDER = SliderParams()
FIELD = [[0.3, 0.0, 0.03], [0.3, 0.1, 0.03], [0.3, -0.1, 0.03]]  # a wall across the straight route
POSES = [[0.6, 0.0, 0.0], [0.3, 0.35, 180.0]]


def polygon_circle_clearance(state, circle, a, b) -> float:
    """Distance from the circle to the a x b rectangle at ``state`` (0 when the centre is
    inside), minus the radius: a polygon computation in the world frame."""
    x, y, th = state[:3]
    c, s = math.cos(th), math.sin(th)
    corners = [(x + c * u - s * v, y + s * u + c * v) for u, v in
               ((-a / 2, -b / 2), (a / 2, -b / 2), (a / 2, b / 2), (-a / 2, b / 2))]
    px, py, r = circle
    inside = True
    best = math.inf
    for (x1, y1), (x2, y2) in zip(corners, corners[1:] + corners[:1]):
        ex, ey = x2 - x1, y2 - y1
        if ex * (py - y1) - ey * (px - x1) < 0:  # counter-clockwise corners: outside this edge
            inside = False
        f = min(max(((px - x1) * ex + (py - y1) * ey) / (ex * ex + ey * ey), 0.0), 1.0)
        best = min(best, math.hypot(px - x1 - f * ex, py - y1 - f * ey))
    return (0.0 if inside else best) - r


def _assert_clear(states, obstacles, margin):
    worst = min(polygon_circle_clearance(states[:, k], o, SLIDER.a, SLIDER.b)
                for k in range(states.shape[1]) for o in obstacles)
    assert worst >= margin - 1e-9, worst
    return worst


def test_clearance_agrees_with_a_polygon_distance():
    rng = np.random.default_rng(5)
    states = np.vstack([rng.uniform(-0.1, 0.1, (2, 400)), rng.uniform(-4, 4, 400), np.zeros(400)])
    obstacles = [(0.02, -0.03, 0.01), (0.0, 0.0, 0.005), (0.1, 0.05, 0.04)]
    c = clearance(states, obstacles, SLIDER.a, SLIDER.b)
    for i, o in enumerate(obstacles):
        ref = np.array([polygon_circle_clearance(states[:, k], o, SLIDER.a, SLIDER.b) for k in range(400)])
        out = ref > -o[2]  # outside the rectangle both are the same distance; inside both are negative
        np.testing.assert_allclose(c[i, out], ref[out], atol=1e-12)
        assert np.all(c[i, ~out] <= -o[2] + 1e-12)
    assert (c < 0).any() and (c > 0).any()


@pytest.fixture(scope="module")
def field_route():
    return plan_clear_route([0, 0, 0, 0], check_goals(POSES), SLIDER, MPC, PlannerSettings(), FIELD, 0.01)


def test_the_field_blocks_the_direct_route():
    direct = plan_path([0, 0, 0, 0], POSES, SLIDER, MPC)
    c = [polygon_circle_clearance(direct.Xs[:, k], o, SLIDER.a, SLIDER.b)
         for k in range(direct.Xs.shape[1]) for o in FIELD]
    assert min(c) < 0


def test_route_around_obstacles_is_clear_at_every_sample(field_route):
    plan = field_route
    _assert_clear(plan.Xs, FIELD, 0.01)
    _assert_clear(plan.state_at(np.arange(0.0, plan.t[-1], 0.01)), FIELD, 0.01)  # between samples too
    # and it still passes every pose in order, and rests at the last
    X = plan.state_at(np.arange(0.0, plan.t_end + 0.1, 0.001))
    j0 = 0
    for g in check_goals(POSES):
        d = np.full(X.shape[1], np.inf)
        d[j0 + 1:] = np.hypot(X[0, j0 + 1:] - g.xy[0], X[1, j0 + 1:] - g.xy[1])
        j0 = int(np.argmin(d))
        assert d[j0] < 2e-4 and abs(np.angle(np.exp(1j * (X[2, j0] - g.theta)))) < math.radians(0.5)
    assert len(plan.goal_times) == len(POSES) and plan.via_points  # the detours are not goals


@pytest.mark.slow
def test_poses_through_the_field_in_closed_loop():
    cfg = config_mod.RunConfig(scenario_name="poses", scenario={"poses": POSES, "obstacles": FIELD,
                                                                "margin": 0.01}).validate()
    sc = cfg.make_scenario()
    log = run_closed_loop(sc, FOMController(cfg.model_params(), cfg.mpc_settings()), Plant(cfg.plant_params()))
    s = summarize(log, sc, "fom", "osqp")
    assert s["success"] and not s["collided"], s["stop_reason"]
    for g in s["goals"]:
        assert g["reached"] and g["position_error_m"] < 0.002 and g["angle_error_deg"] < 2.0
    xs = np.array([k.x for k in log.ticks]).T
    worst = _assert_clear(xs, FIELD, 0.0)
    assert s["min_clearance_m"] == pytest.approx(worst, abs=1e-9)


def test_track_reference_around_an_obstacle():
    """An obstacle on the circle: the feasible nominal leaves the reference around it (and
    says where), keeping the margin at every sample."""
    ref = refs.analytic_reference("circle", 0.3, 0.08, 1)
    obs = [(0.15, 0.15, 0.02)]  # on the circle's right-hand side
    fr = refs.feasible_plan(ref, SLIDER, MPC, 0.8, obstacles=obs, margin=0.005)
    _assert_clear(fr.plan.Xs, obs, 0.005)
    assert fr.deviations and math.dist(fr.deviations[0].xy, (0.15, 0.15)) < 0.08
    assert fr.max_deviation_m > 0.02


def _cli(args, tmp_path):
    return subprocess.run([sys.executable, "-m", "pushslider_cg.run", *args, "--out", str(tmp_path / "o"), "--quiet",
                           "--no-plots"], capture_output=True, text=True, timeout=120)


@pytest.mark.slow
def test_no_route_is_reported_in_one_line_before_the_run(tmp_path):
    """A pose walled in by obstacles: no route, one line, exit 2, nothing run."""
    ring = [[0.4 + 0.13 * math.cos(a), 0.13 * math.sin(a), 0.045] for a in np.arange(8) * math.pi / 4]
    r = _cli(["--scenario", "poses", "--set", "scenario.poses=[[0.4, 0.0, 0.0]]",
              "--set", f"scenario.obstacles={ring}"], tmp_path)
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and "no collision-free route" in lines[0], r.stderr
    assert not (tmp_path / "o" / "summary.json").exists()
    with pytest.raises(PlanningError, match="no collision-free route"):
        plan_clear_route([0, 0, 0, 0], [[0.4, 0.0, 0.0]], SLIDER, MPC, PlannerSettings(), ring, 0.0)
    # inside a run (a replan) it does not raise: the least-violating route, marked as not clear
    plan = plan_clear_route([0, 0, 0, 0], [[0.4, 0.0, 0.0]], SLIDER, MPC, PlannerSettings(), ring, 0.0, strict=False)
    assert plan.clear is False and min(polygon_circle_clearance(plan.Xs[:, k], o, SLIDER.a, SLIDER.b)
                                       for k in range(plan.Xs.shape[1]) for o in ring) < 0


@pytest.mark.parametrize("scenario, obstacles, needle", [
    ("poses", "[[0.3, 0.0, 0.0]]", "scenario.obstacles[0] has radius r = 0.0: it must be > 0"),
    ("targets", "[[0.3, 0.0, -0.02]]", "scenario.obstacles[0] has radius r = -0.02"),
    ("poses", "[[0.02, 0.0, 0.01]]", "scenario.obstacles[0] [0.02, 0.0, 0.01] overlaps the slider at the start"),
    ("track", "[[0.0, 0.0, 0.01]]", "overlaps the slider at the start of the reference"),
    ("targets", "[[0.3, 0.0]]", "scenario.obstacles[0] must be [x, y, r]"),
    ("track", "[[0.3, nan, 0.1]]", "scenario.obstacles[0][1] must be finite"),
])
def test_bad_obstacles(scenario, obstacles, needle, tmp_path, capsys):
    # run.main in-process: the same exit code and stderr as `python -m` (whose wiring to the shell
    # test_config checks), without an interpreter start (~0.6 s) per case
    from pushslider_cg import run

    code = run.main(["--scenario", scenario, "--set", f"scenario.obstacles={obstacles}", "--out", str(tmp_path / "o"),
                     "--quiet", "--no-plots"])
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and needle in lines[0], err
    assert "Traceback" not in err and not (tmp_path / "o").exists()


def test_bad_margin():
    with pytest.raises(ValueError, match=r"scenario.margin must be >= 0"):
        config_mod.RunConfig(scenario_name="targets", scenario={"obstacles": FIELD, "margin": -0.01}).validate()
