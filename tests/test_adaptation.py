"""The online estimate of c (mpc/adaptation.py) against plants whose c is known or independent:
the project's plant at another c, the exact limit surface over corner supports, MuJoCo."""
import math

import numpy as np
import pytest

import pushslider_cg as ps
from pushslider_cg import config as config_mod
from pushslider_cg.mpc.adaptation import AdaptiveController, AdaptSettings, CEstimator
from pushslider_cg.simulation.plants import make_plant
from pushslider_cg.simulation.simulate import run_closed_loop, summarize

H = 0.03


def curved_pushes(plant, n=150, seed=0, heading=0.3):
    """(x_k, u_k, x_k+1) of a curved, time-varying push sequence on ``plant``: v_t a sum of sines,
    the contact wandering over the face, the heading turning both ways."""
    rng = np.random.default_rng(seed)
    x = np.array([0.0, 0.0, heading, 0.0])
    out = []
    phase = rng.uniform(0, 2 * np.pi, 2)
    for k in range(n):
        t = k * H
        u = np.array([0.05, 0.02 * math.sin(1.3 * t + phase[0]) + 0.008 * math.sin(3.1 * t + phase[1])])
        step = plant.step(x, u, H)
        assert not step.left_face
        out.append((x, u, step.x))
        x = step.x
    return out


@pytest.mark.parametrize("c_true", [0.025, 0.047, 0.06])
def test_estimate_recovers_a_known_c(c_true):
    model = ps.SliderParams()
    plant = ps.Plant(model.with_(c=c_true))
    est = CEstimator(model, H, AdaptSettings(c_max_ratio=3.0))
    for x0, u, x1 in curved_pushes(plant, n=300):
        est.update(x0, u, x1)
    assert est.c == pytest.approx(c_true, rel=0.02), (est.c, c_true)
    assert est.samples == 300 - est.settings.warmup and est.skipped == est.settings.warmup
    assert est.confident and est.std[0] < 0.05


def test_a_straight_central_push_teaches_nothing():
    """No rotation, no lateral motion: the data do not depend on c, and the estimate stays."""
    model = ps.SliderParams()
    plant = ps.Plant(model.with_(c=0.06))
    est = CEstimator(model, H)
    x = np.zeros(4)
    for _ in range(50):
        x1 = plant.step(x, [0.05, 0.0], H).x
        est.update(x, [0.05, 0.0], x1)
        x = x1
    assert est.c == pytest.approx(model.c, rel=1e-9)


def test_a_push_is_not_a_sample_and_no_push_is_no_information():
    model = ps.SliderParams()
    est = CEstimator(model, H)
    x0 = np.array([0.0, 0.0, 0.0, 0.0])
    jumped = np.array([0.0015, 0.01, math.radians(15), 0.0])  # a scripted perturbation between ticks
    est.warmup_left = 0
    assert est.update(x0, [0.05, 0.01], jumped) == model.c and est.skipped == 1
    assert est.update(x0, [0.0, 0.02], x0 + [0, 0, 0.01, 0.0006]) == model.c and est.skipped == 2  # separation


def test_hostile_data_keep_the_estimate_finite_and_within_its_bounds():
    model = ps.SliderParams()
    s = AdaptSettings(c_min_ratio=0.5, c_max_ratio=2.0, outlier=100.0)
    est = CEstimator(model, H, s)
    rng = np.random.default_rng(3)
    for _ in range(300):
        x0 = rng.normal(0, [0.1, 0.1, 3.0, 0.02])
        u = np.array([rng.uniform(0.0, 0.1), rng.uniform(-0.1, 0.1)])
        x1 = x0 + rng.normal(0, [0.005, 0.005, 0.2, 0.005])
        c = est.update(x0, u, x1)
        assert math.isfinite(c) and 0.5 * model.c - 1e-12 <= c <= 2.0 * model.c + 1e-12


def test_heading_wraps_between_samples_are_not_turns():
    """A sensor reports yaw in (-pi, pi]: a sample across the wrap is the same small turn."""
    model = ps.SliderParams()
    plant = ps.Plant(model.with_(c=0.047))
    a, b = CEstimator(model, H), CEstimator(model, H)
    crossed = 0
    for x0, u, x1 in curved_pushes(plant, heading=math.pi - 0.02):  # turns through +-pi
        w0, w1 = x0.copy(), x1.copy()
        w0[2], w1[2] = math.remainder(w0[2], 2 * math.pi), math.remainder(w1[2], 2 * math.pi)
        crossed += abs(w1[2] - w0[2]) > math.pi
        a.update(x0, u, x1)
        b.update(w0, u, w1)
    assert crossed >= 1
    assert b.c == pytest.approx(a.c, rel=1e-6) and a.c == pytest.approx(0.047, rel=0.02)


def test_settings_are_validated():
    with pytest.raises(ValueError, match="forgetting"):
        AdaptSettings(forgetting=1.5)
    with pytest.raises(ValueError, match="estimate_c must be true or false"):
        AdaptSettings(estimate_c="yes")
    with pytest.raises(ValueError, match="c_min_ratio <= 1 <= c_max_ratio"):
        AdaptSettings(c_min_ratio=1.2)
    with pytest.raises(ValueError, match=r"adapt\.noise_std"):
        config_mod.load(None, ["adapt.noise_std=-1"])


def _targets(plant_keys: dict, adapt: bool, sets=(), rate: bool | None = None):
    """The paper's targets; ``adapt``: the estimate of c; ``rate``: the estimate of the model's error
    per push (mpc/disturbance.py), default: as ``adapt``."""
    rate = adapt if rate is None else rate
    cfg = config_mod.load(None, [f"plant.{k}={v}" for k, v in plant_keys.items()] + [f"adapt.estimate_c={str(adapt).lower()}",
                          f"adapt.estimate_rate={str(rate).lower()}"] + list(sets), scenario="targets")
    ctrl = config_mod.make_controller(cfg)
    sc = cfg.make_scenario()
    log = run_closed_loop(sc, ctrl, make_plant(cfg.plant_params(), cfg.plant_settings()), cfg.plant_substeps())
    return summarize(log, sc, "fom", "osqp"), ctrl


def test_on_its_own_model_the_estimate_stays_and_the_run_is_the_same():
    """The plant is the model: the estimate stays at the model's c to 1e-3, and the paper's
    targets are reached as without adaptation (errors within 0.05 mm of each other)."""
    # the first of the paper's targets only (a turn and 5 s of estimation): the three took ~6 s of the
    # default run; the slow tests below run all three with a wrong c
    first = ["scenario.targets=[[0.23,-0.11]]"]
    with_adapt, ctrl = _targets({}, True, first)
    without, _ = _targets({}, False, first)
    assert len(with_adapt["goals"]) == 1
    assert isinstance(ctrl, AdaptiveController)
    assert ctrl.estimator.c == pytest.approx(ps.SliderParams().c, rel=1e-3)
    assert with_adapt["success"] and without["success"]
    for g1, g2 in zip(with_adapt["goals"], without["goals"]):
        assert abs(g1["position_error_m"] - g2["position_error_m"]) < 5e-5


@pytest.mark.slow
@pytest.mark.parametrize("plant_keys", [{"c": 0.047}, {"limit_surface": "exact", "support": "corners"}],
                         ids=["c-wrong", "exact-corners"])
def test_targets_are_reached_when_c_is_wrong_only_with_adaptation(plant_keys):
    """The issue's reproduction: the model keeps c = 0.034; 0 / 3 without the estimate, 3 / 3 with it."""
    without, _ = _targets(plant_keys, False)
    with_adapt, ctrl = _targets(plant_keys, True)
    assert not without["success"]
    assert with_adapt["success"] and with_adapt["time_s"] < 45.0, with_adapt["success_unmet"]
    assert ctrl.estimator.c > 1.25 * ps.SliderParams().c


@pytest.mark.slow
def test_mujoco_corner_box_reaches_the_paper_targets_at_the_paper_c():
    """The issue's bar at the paper's c, no identification: the rate estimate alone (26.2 s
    measured). (With the estimate of c on as well, this run reaches 2 / 3 in 90 s: c overshoots to
    58 mm in its first 3 s and the replan with it is a loop; docs/results/outside_the_model.md.)"""
    pytest.importorskip("mujoco")
    s, ctrl = _targets({"engine": "mujoco", "support": "corners"}, False, rate=True)
    assert s["success"], s["success_unmet"]
    assert all(g["position_error_m"] < 0.002 for g in s["goals"])
    assert s["time_s"] < 45.0


def test_a_frictionless_model_estimates_c_and_keeps_mu_p_at_zero():
    """mu_p = 0 (gym-pusht's contact) has no log mu_p: c is still estimated, mu_p stays 0, and asking
    to estimate mu_p from 0 is refused in one line."""
    model = ps.SliderParams(mu_p=0.0)
    plant = ps.Plant(model.with_(c=0.047))
    est = CEstimator(model, H)
    for x0, u, x1 in curved_pushes(plant, n=300):
        est.update(x0, u, x1)
    assert est.c == pytest.approx(0.047, rel=0.03) and est.mu_p == 0.0
    assert est.model.mu_p == 0.0
    with pytest.raises(ValueError, match="estimate_mu_p = true needs mu_p > 0"):
        CEstimator(model, H, AdaptSettings(estimate_mu_p=True))



def test_with_the_rate_estimate_alone_the_c_estimator_does_no_work(monkeypatch):
    """estimate_c = estimate_mu_p = false: the c estimator's RK4 of its sensitivities (~30-50 us a
    period, off the latency path) is not run at all, while the rate estimate learns."""
    cfg = config_mod.RunConfig(scenario_name="line", scenario={"duration": 1.5},
                               adapt={"estimate_c": False, "estimate_rate": True}).validate()
    ctrl, sc = config_mod.make_controller(cfg), cfg.make_scenario()
    calls = []
    monkeypatch.setattr(ctrl.estimator, "update", lambda *a: calls.append(a))
    run_closed_loop(sc, ctrl, make_plant(cfg.plant_params(), cfg.plant_settings()), cfg.plant_substeps())
    assert not calls and ctrl.observer.samples > 0 and ctrl.report()["c_final_m"] == ctrl.estimator.c0
