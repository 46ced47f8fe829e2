"""The targets scenario (the paper's straight-to-target reference) in closed loop around
a loop of targets: the slider turns through more than 180 deg in total, so the heading
must be unwrapped, and a perturbation given in degrees is applied on the way."""
import math

import numpy as np
import pytest

from pushslider_cg.simulation import plant, scenarios, simulate
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import MPCSettings

# counter-clockwise, 45 deg per leg: headings 0, 45, 90, 135, 180, 225 deg
LOOP = ((0.12, 0.0), (0.2, 0.08), (0.2, 0.18), (0.12, 0.26), (0.02, 0.26), (-0.06, 0.18))
PERTURBATION = (0.0, 0.004, 12.0, 0.0)  # [x m, y m, theta deg, p_y m]
PERTURB_AT = 3.0


@pytest.fixture(scope="module")
def loop_run():
    sc = scenarios.make_scenario("targets", reference="paper", targets=LOOP, tolerance=0.01, duration=30.0,
                                 perturbation=PERTURBATION, perturb_at_s=PERTURB_AT)
    settings = MPCSettings(v_t_max=0.3)
    p = plant.Plant()
    log = simulate.run_closed_loop(sc, FOMController(settings=settings), p)
    return sc, log, simulate.summarize(log, sc, "fom", "osqp"), p, settings


def test_every_target_of_the_loop_is_reached(loop_run):
    sc, log, s, _, _ = loop_run
    assert s["success"] and s["targets_reached"] == len(LOOP) and not s["contact_lost"], s["stop_reason"]
    assert s["stop_code"] == "targets_reached" and s["fallbacks"] == 0
    assert math.dist(log.final_state[:2], LOOP[-1]) < 0.01
    assert np.all(np.diff(s["targets_reached_at_s"]) > 0)


def test_the_slider_turns_beyond_180_degrees_without_wrapping(loop_run):
    _, log, _, _, _ = loop_run
    theta = np.degrees(log.array("x")[:, 2])
    assert theta.max() > 200  # cumulative turn, in the state itself
    assert np.all(np.abs(np.diff(theta)) < 15)  # no 360 deg jumps anywhere (the perturbation: 12 deg)
    final_heading = math.degrees(math.atan2(LOOP[-1][1] - LOOP[-2][1], LOOP[-1][0] - LOOP[-2][0])) % 360
    assert abs(math.degrees(log.final_state[2]) - final_heading) < 20  # 225 deg, not -135


def test_the_perturbation_is_applied_once_in_degrees(loop_run):
    sc, log, s, p, settings = loop_run
    assert s["perturbed_at_s"] == pytest.approx(PERTURB_AT)
    k = next(i for i, t in enumerate(log.array("t")) if t >= PERTURB_AT - 1e-9)
    before = p.step(log.ticks[k - 1].x, log.ticks[k - 1].u, settings.h, 10).x
    jump = log.ticks[k].x - before
    want = np.array(PERTURBATION, float)
    want[2] = math.radians(want[2])
    np.testing.assert_allclose(jump, want, atol=1e-12)
    assert sum("perturbation" in e["what"] for e in s["events"]) == 1


def test_heading_is_unwrapped_towards_the_slider():
    sc = scenarios.make_scenario("targets", reference="paper", targets=((-1.0, -0.001),))
    for turns in (-2, -1, 0, 1, 3):
        theta = math.pi + 2 * math.pi * turns  # facing -x, after whole turns
        h = sc.heading(np.array([0.0, 0.0, theta + 0.1, 0.0]))
        assert abs(h - theta) < 0.01, (turns, h, theta)  # the target is straight ahead: -pi + 2 pi k nearest
    Xs, Us = sc.nominal(0.0, np.array([0.0, 0.0, 3 * math.pi, 0.0]), 5, 0.03)
    assert np.allclose(Xs[2], sc.heading(np.array([0.0, 0.0, 3 * math.pi, 0.0])))
    assert abs(Xs[2, 0] - 3 * math.pi) < 0.01
