"""The paper's two experiments, end to end, on the hybrid plant."""
import math

import numpy as np
import pytest

from pushslider_cg.simulation import plant, scenarios, simulate
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import MPCSettings


def run(name, solver="osqp", **kw):
    sc = scenarios.make_scenario(name, **kw)
    settings = MPCSettings(solver=solver, v_t_max=0.3 if name == "targets" else 0.1)
    log = simulate.run_closed_loop(sc, FOMController(settings=settings), plant.Plant())
    return log, simulate.summarize(log, sc, "fom", solver)


@pytest.mark.parametrize("solver", ["osqp", "clarabel"])
def test_line_recovers_from_the_papers_perturbation(solver):
    log, s = run("line", solver)
    assert not s["contact_lost"] and s["fallbacks"] == 0
    assert s["perturbed_at_s"] == pytest.approx(1.53, abs=0.031)  # x reaches 0.075 m at 0.05 m/s
    assert s["settle_time_s"] is not None and s["settle_time_s"] < 3.0
    assert abs(s["final_error"]["y"]) < 1e-3 and abs(s["final_error"]["theta_deg"]) < 1.0
    assert abs(s["final_error"]["x"]) < 5e-4  # on the nominal's clock too (measured 0.15 mm; v h = 1.5 mm)
    assert s["success"]
    # the perturbation really happened and was large
    ys = log.array("x")[:, 1]
    assert ys.max() > 0.009


def test_targets_are_all_reached_without_losing_contact():
    log, s = run("targets", reference="paper", tolerance=0.01)  # the paper's reference and tolerance
    assert s["success"] and s["targets_reached"] == 3 and not s["contact_lost"]
    final = log.final_state
    assert s["stop_code"] == "targets_reached"
    sc = scenarios.make_scenario("targets", reference="paper", tolerance=0.01)
    assert math.dist(final[:2], (0.3, 0.08)) < sc.tolerance  # the run ends where the last target is reached
    assert s["family_counts"].get("M1", 0) + s["family_counts"].get("M2", 0) > 0  # it does slide to turn


def test_settle_time_definition():
    log, s = run("line", duration=4.0)
    t0 = s["perturbed_at_s"]
    xs, ts = log.array("x"), log.array("t")
    ok = (np.abs(xs[:, 1]) < 0.002) & (np.abs(np.degrees(xs[:, 2])) < 2)
    k = np.searchsorted(ts, t0 + s["settle_time_s"] - 1e-9)
    assert ok[k:].all() and not ok[k - 1]


def test_unknown_scenario_is_rejected():
    with pytest.raises(ValueError, match="unknown scenario 'circle'"):
        scenarios.make_scenario("circle")
