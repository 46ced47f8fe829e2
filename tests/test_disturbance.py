"""The model's error per push (mpc/disturbance.py) and the QP terms that use it (qp.py), against
plants with a known, injected motion error and a QP built from scratch (tests/independent.py).

Also the linearisation of steps n >= 1 at the measured contact point: without it a nominal at
rest makes every push at an off-centre contact look straight from step 1 on, and the QP postpones
the correction for ever."""
import math

import numpy as np
import pytest

import pushslider_cg as ps
from independent import curved_nominal, family_qp
from pushslider_cg.mpc.adaptation import CEstimator
from pushslider_cg.mpc.disturbance import PushErrorObserver
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.simulation.plant import Plant, VectorFieldPlant

H = 0.03


class DriftPlant(VectorFieldPlant):
    """The project's plant plus a known error per push, R(theta) D [v_n, v_t, v_n p_y] (rows along,
    across, turn in the slider's frame), while the pusher pushes."""

    def __init__(self, params, D):
        self.params, self.inner, self.D = params, Plant(params), np.asarray(D, float)

    def xdot(self, x, u):
        xd, mode = self.inner.xdot(x, u)
        if u[0] > 0 and mode != "separate":
            e = self.D @ np.array([u[0], u[1], u[0] * x[3]])
            c, s = math.cos(x[2]), math.sin(x[2])
            xd = xd + np.array([c * e[0] - s * e[1], s * e[0] + c * e[1], e[2], 0.0])
        return xd, mode


def curved_pushes(plant, n, seed=0):
    """(x_k, u_k, x_k+1): v_n and v_t varying in time (beyond the cone at times: the contact
    slides and p_y wanders), the heading turning both ways."""
    rng = np.random.default_rng(seed)
    x = np.array([0.0, 0.0, -3.09, 0.004])  # near the branch cut: the heading wraps on the way
    ph = rng.uniform(0, 2 * np.pi, 3)
    out = []
    for k in range(n):
        t = k * H
        u = np.array([0.04 + 0.015 * math.sin(0.9 * t + ph[0]),
                      0.04 * math.sin(1.3 * t + ph[1]) + 0.01 * math.sin(3.7 * t + ph[2])])
        step = plant.step(x, u, H)
        assert not step.left_face
        x1 = step.x
        x1[2] = math.remainder(x1[2], 2 * math.pi)  # a sensor's yaw in (-pi, pi]
        out.append((x, u, x1))
        x = x1
    return out


def observer(model, **kw):
    """As AdaptiveController builds it: the prediction one RK4 step of the compiled hybrid model
    (the plants here integrate in 10 substeps)."""
    est = CEstimator(model, H)
    return PushErrorObserver(lambda x, u: est.predict(x, u, est.c), H, 0.5 * model.b, warmup=5, **kw)


# a symmetric slider's error: along even in (v_t, p_y), across and turn odd
D_SYMMETRIC = np.array([[0.02, 0.0, 0.0], [0.0, -0.3, 4.0], [0.0, -6.0, 60.0]])


def test_the_observer_recovers_a_known_error_per_push():
    model = ps.SliderParams()
    obs = observer(model, time_s=3.0)
    n = 600
    data = curved_pushes(DriftPlant(model, D_SYMMETRIC), n)
    assert np.ptp([d[0][2] for d in data]) > 5.0  # the heading wrapped (the samples cross +-pi)
    assert np.ptp([d[0][3] for d in data]) > 5e-3  # the contact moved: v_n p_y apart from v_n
    for x0, u, x1 in data:
        obs.update(x0, u, x1)
    # RK4 of (model + error) against the model's RK4 plus the error: the same to O(h^2); the
    # v_n p_y column, the least excited, within 4 % (measured; the steady-input rule keeps a third
    # of the periods of these curves, 201 of 600)
    tol = 0.1 * np.abs(D_SYMMETRIC) + np.array([[2e-3], [2e-3], [0.05]]) * np.array([1.0, 1.0, 1 / 0.045])
    assert np.all(np.abs(obs.D - D_SYMMETRIC) <= tol), (obs.D, D_SYMMETRIC)
    # the periods that slide (D is the sticking motion's error) are not samples, nor the warm-up
    # and the windows' refills after them, nor the periods whose input moved
    assert obs.samples + obs.skipped == n and obs.samples > 0.3 * n
    assert 40 < obs.mode_mismatch < 300


def test_a_turn_learnt_on_a_curve_predicts_none_on_a_straight_central_push():
    """The prior's symmetry: a steady curve cannot tell v_n from v_t (they keep their ratio);
    learnt there, the turn error must not be put on v_n, or a straight central push afterwards
    predicts a turn and the MPC counter-steers (a targets run stopped 2.3 mm beside its goal)."""
    model = ps.SliderParams()
    obs = observer(model)
    plant = DriftPlant(model, D_SYMMETRIC)
    x = np.array([0.0, 0.0, 0.0, 0.0])
    for _ in range(100):  # a steady sticking curve at the centre
        x1 = plant.step(x, [0.05, 0.012], H).x
        obs.update(x, [0.05, 0.012], x1)
        x = x1
    turn_per_v_t = obs.D[2, 1]
    # the curve's error, on v_t (shrunk by the prior at a 0.3 s memory: 10 %)
    assert turn_per_v_t == pytest.approx(D_SYMMETRIC[2, 1], rel=0.15)
    assert abs(obs.D[2, 0]) < 0.05 * abs(turn_per_v_t)  # not on v_n: a straight push turns no more


def test_an_asymmetric_error_is_learnt_against_the_prior():
    model = ps.SliderParams()
    D = D_SYMMETRIC.copy()
    D[2, 0] = 0.8  # a turn on a straight central push: a slider that is not symmetric
    obs = observer(model, time_s=3.0)
    for x0, u, x1 in curved_pushes(DriftPlant(model, D), 300, seed=1):
        obs.update(x0, u, x1)
    assert 0.4 < obs.D[2, 0] < 1.0  # most of the way against the tight prior (0.57 in 9 s)


def test_on_its_own_model_the_observer_sees_nothing():
    model = ps.SliderParams()
    obs = observer(model)
    for x0, u, x1 in curved_pushes(ps.Plant(model), 150, seed=3):
        obs.update(x0, u, x1)
    e = obs.D @ np.array([0.05, 0.02, 0.05 * 0.01])  # the error it would predict for a push, per second
    assert np.abs(e[:2]).max() < 5e-6 and abs(e[2]) < 5e-4, e  # one RK4 step against ten


def test_no_push_a_slow_push_and_hostile_samples_leave_the_estimate():
    model = ps.SliderParams()
    obs = observer(model, window=1, delay_ticks=0)  # each period its own sample (the rules below)
    obs.Dn[:] = 0.1
    x = np.zeros(4)
    before = obs.D.copy()
    obs.update(x, [0.0, 0.02], x + [0, 0, 0, 0.001])  # separation: the pusher slides along the face
    obs.update(x, [0.001, 0.0], x + [1e-4, 0, 0, 0])  # slower than min_push: mostly noise
    obs.update(x, [np.nan, 0.0], x)  # a broken input
    obs.warmup_left = 0
    obs.update(x, [0.05, 0.0], [np.nan, 0, 0, 0])  # a sensor dropout
    obs.update(x, [0.05, 0.0], x + [0.0, 0.05, 0.0, 0.0])  # 5 cm sideways in one period: a push
    # the contact slid 1 mm where the model sticks (a straight central push): another mode's error
    obs.update(x, [0.05, 0.0], x + [0.0015, 0.0, 0.002, 0.001])
    # the model slides (v_t beyond the cone) where the plant sticks: the friction cone's error
    obs.update(x, [0.05, 0.06], x + [0.0015, 0.0005, 0.01, 0.0])
    assert obs.mode_mismatch == 2
    np.testing.assert_array_equal(obs.D, before)
    for _ in range(1000):  # a long run of consistent but absurd samples: bounded
        obs.update(x, [0.05, 0.01], x + [0.0, 0.004, 0.04, 0.0])
    assert np.all(np.abs(obs.Dn) <= obs.bound + 1e-12)


def test_every_row_with_a_disturbance_matches_the_qp_built_from_scratch():
    rng = np.random.default_rng(7)
    s = MPCSettings()
    ctrl = FOMController(settings=s)
    w = D_SYMMETRIC + np.array([[0, 0.01, 0.2], [0.01, 0, 0], [0.3, 0, 0]])  # every entry in use
    ctrl.set_disturbance(w)
    for sliding in (False, True):
        Xs, Us, _ = curved_nominal(rng, s.N, s.h, sliding=sliding)
        x0 = Xs[:, 0] + [1e-3, -2e-3, 0.05, 3e-3]
        ctrl.prepare(x0, Xs, Us)
        for name, t in ctrl.templates.items():
            P, A, lo, up = family_qp(ctrl.families[name], x0, Xs, Us, s, disturbance=w)
            np.testing.assert_allclose(t.A().toarray(), A, rtol=1e-11, atol=1e-13, err_msg=name)
            for got, want in ((t.l, lo), (t.u, up)):
                fin = np.isfinite(want)
                np.testing.assert_allclose(got[fin], want[fin], rtol=1e-11, atol=1e-13, err_msg=name)
            _, _, lo0, _ = family_qp(ctrl.families[name], x0, Xs, Us, s)  # the disturbance matters
            assert np.abs(lo0[:4 * s.N] - lo[:4 * s.N]).max() > 1e-5, name


def test_the_c_tick_linearises_at_the_measured_contact_and_predicts_with_the_push_error_too():
    """The generated C tick (its own fill) against the Python FOM on curved nominals measured with
    the contact off the nominal's by millimetres, without and with an error per push: the same
    family and input."""
    from pushslider_cg.embedded.ccontroller import CFOMController

    rng = np.random.default_rng(12)
    s = MPCSettings()
    py, c = FOMController(settings=s), CFOMController(settings=s)
    for _ in range(4):
        Xs, Us, _ = curved_nominal(rng, s.N, s.h, sliding=False)
        x0 = Xs[:, 0] + np.array([1e-3, -2e-3, 0.05, rng.choice([-1, 1]) * rng.uniform(2e-3, 6e-3)])
        a, b = py.control(x0, Xs, Us), c.control(x0, Xs, Us)
        assert a.family == b.family
        np.testing.assert_allclose(b.u, a.u, atol=2e-6)
    # with the model's error per push: the same again (the C tick's own add_push_error)
    w = D_SYMMETRIC + np.array([[0, 0.01, 0.2], [0.01, 0, 0], [0.3, 0, 0]])
    py.set_disturbance(w)
    c.set_disturbance(w)
    for _ in range(4):
        Xs, Us, _ = curved_nominal(rng, s.N, s.h, sliding=False)
        x0 = Xs[:, 0] + np.array([1e-3, -2e-3, 0.05, rng.choice([-1, 1]) * rng.uniform(2e-3, 6e-3)])
        a, b, plain = py.control(x0, Xs, Us), c.control(x0, Xs, Us), FOMController(settings=s).control(x0, Xs, Us)
        assert a.family == b.family
        np.testing.assert_allclose(b.u, a.u, atol=2e-6)
        assert np.abs(plain.u - a.u).max() > 1e-4  # the error per push changed the input
    with pytest.raises(ValueError, match="3 x 3 matrix of finite"):
        c.set_disturbance(np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match="3 x 3 matrix of finite"):
        py.set_disturbance(np.diag([0.0, np.inf, 0.0]))
    with pytest.raises(ValueError, match="3 x 3 matrix of finite"):
        py.set_disturbance([0.0, 0.0, 0.0])


def test_at_rest_an_off_centre_contact_does_not_postpone_the_push():
    """The end of a track: the nominal stands still, the slider 2.3 mm short, the contact 5.8 mm
    off the centre.  Linearised at the nominal's p_y = 0, a push from step 1 on looked straight
    and one at step 0 (exact, at the measured contact) turned: every tick planned to push at
    step 1 and applied u_0 = 0, and the slider stayed short."""
    ctrl = FOMController(ps.SliderParams().with_(c=0.0497), MPCSettings())
    N = ctrl.settings.N
    r = ctrl.control(np.array([-0.00227, 0.00165, 0.0, -0.0058]), np.zeros((4, N + 1)), np.zeros((2, N)))
    assert r.u[0] > 0.005, r.u


def closed_loop_track(plant, adapt):
    from pushslider_cg import config
    from pushslider_cg.simulation.simulate import run_closed_loop, summarize

    cfg = config.RunConfig(scenario_name="track", scenario={"reference": "circle"},
                           adapt={"estimate_c": False, "estimate_rate": True, **adapt}).validate()
    ctrl, sc = config.make_controller(cfg), cfg.make_scenario()
    log = run_closed_loop(sc, ctrl, plant, cfg.plant_substeps())
    return summarize(log, sc, "fom", "osqp")["error_vs_reference"]


@pytest.mark.slow
def test_the_observer_removes_the_offset_of_an_injected_motion_error():
    """The circle on the model's plant with the turn per v_t ~20 % weaker and a sideways drift: the
    MPC without integral action keeps an offset (RMS 3.07 mm after 2 s), with the observer 1.25 mm
    at the default tolerance of 2 ticks of actuation delay, 0.83 mm with none tolerated
    (``rate_delay_ticks = 0``: the periods whose input just changed, the ones that tell the columns
    of D apart on a steady circle, are samples too; measured).  (Where the plant turns more than
    the model, -3 rad/m, the observer gains little: the nominal's heading cannot be followed with
    its path and the cost's heading weight keeps the slider beside the path; the target
    calculation that would move the nominal is not done.)"""
    model = ps.SliderParams()
    plant = DriftPlant(model, [[0.0, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 3.0, 0.0]])
    off = closed_loop_track(plant, {"estimate_rate": False})
    on = closed_loop_track(plant, {"estimate_rate": True})
    prompt = closed_loop_track(plant, {"estimate_rate": True, "rate_delay_ticks": 0})
    assert off["rms_m"] > 2.5e-3, off
    assert on["rms_m"] < 1.5e-3 and on["max_m"] < 3.0e-3, on
    assert prompt["rms_m"] < 1.0e-3 and prompt["max_m"] < 2.5e-3, prompt


def late_pushes(plant, n, chatter):
    """(x_k, u_k, x_k+1) where the plant applies u_k one period late (u_k-1 moves it): a slow curve
    in v_t plus an alternating chatter of amplitude ``chatter`` (m/s), as an MPC behind a delay."""
    x, prev, out = np.array([0.0, 0.0, 0.3, 0.0]), None, []
    for k in range(n):
        u = np.array([0.05, 0.01 * math.sin(1.1 * k * H) + chatter * (-1) ** k])
        x1 = plant.step(x, u if prev is None else prev, H).x
        out.append((x, u, x1))
        x, prev = x1, u
    return out


def finite_difference_turn(plant, u, du):
    """The plant's turn over a period per unit of du pushed (rad/m), by finite differences."""
    x = np.zeros(4)
    a, b = plant.step(x, u, H).x[2], plant.step(x, np.add(u, du), H).x[2]
    return (b - a) / (H * np.linalg.norm(du))


def test_a_late_actuator_is_not_learnt_as_a_model_error():
    """One tick of actuation delay and a chattering v_t: one period regressed on the input not yet
    applied reads as a reversed turn per v_t (the model's own plant; measured: +17 rad/m against the
    plant's -14); the steady-input rule takes none of those periods, and a slow input late by a
    tick teaches (almost) nothing."""
    model = ps.SliderParams()
    plant = ps.Plant(model)
    turn_per_vt = finite_difference_turn(plant, [0.05, 0.0], [0.0, 0.005])
    assert -20 < turn_per_vt < -8  # the premise: the model's own sensitivity
    chatter = late_pushes(plant, 300, 0.006)
    per_period = observer(model, window=1, delay_ticks=0)
    for d in chatter:
        per_period.update(*d)
    assert per_period.D[2, 1] > 0.5 * abs(turn_per_vt)  # the failure without the rules
    obs = observer(model)
    for d in chatter:
        obs.update(*d)
    assert obs.samples == 0 and np.all(obs.D == 0)
    obs = observer(model)
    for d in late_pushes(plant, 300, 0.0):  # a slow curve, late by a period
        obs.update(*d)
    assert obs.samples > 250 and abs(obs.D[2, 1]) < 0.02 * abs(turn_per_vt), obs.D


def test_sensor_noise_leans_the_estimate_on_its_prior():
    """0.3 mm / 0.3 deg of noise on every reading of the model's own plant: the windowed samples
    and the innovation's variance keep the learnt turn per v_n p_y to a few per cent of the
    plant's own (measured 3.5 %; 12 % with one period per sample and the fixed noise level)."""
    model = ps.SliderParams()
    plant = ps.Plant(model)
    x = np.array([0.0, 0.0, 0.0, 0.01])
    turn_per_py = abs(plant.step(x, [0.05, 0.0], H).x[2] - plant.step(x * 0, [0.05, 0.0], H).x[2]) / (H * 0.05 * 0.01)
    assert turn_per_py > 100  # the premise (rad per m pushed per m of offset)
    data = curved_pushes(plant, 400, seed=4)
    rng = np.random.default_rng(5)
    sigma = np.array([3e-4, 3e-4, math.radians(0.3), 0.0])
    meas = [d[0] + rng.normal(0.0, 1.0, 4) * sigma for d in data] + [data[-1][2] + rng.normal(0.0, 1.0, 4) * sigma]
    learnt = {}
    for name, kw in (("default", {}), ("per period", {"window": 1, "delay_ticks": 0, "noise_time_s": 1e9})):
        obs = observer(model, **kw)
        for k, (_, u, _) in enumerate(data):
            obs.update(meas[k], u, meas[k + 1])
        learnt[name] = abs(obs.D[2, 2])
    assert learnt["default"] < 0.06 * turn_per_py < learnt["per period"], learnt


def test_the_error_per_push_is_on_by_default_and_off_in_a_face_switching_run():
    """Its faces' controllers push briefly from a face's end at the cone's limit; with the estimate
    the MuJoCo faces sweep lost the contact on 8 of its first 40 runs (none without): off there,
    on for the single-face loop."""
    from pushslider_cg import config

    cfg = config.RunConfig(scenario_name="poses", scenario={"planner": "faces"}).validate()
    assert config.make_controller(cfg, face_switching=True).observer is None
    assert config.make_controller(cfg).observer is not None
    default = config.RunConfig(scenario_name="line").validate()
    assert config.make_controller(default).observer is not None  # on by default
    off = config.RunConfig(scenario_name="line", adapt={"estimate_rate": False}).validate()
    assert config.make_controller(off).observer is None
    sc = cfg.make_scenario()
    ctrl = config.make_controller(cfg)
    faces_ctrl, _ = config.face_switching(cfg, sc, ctrl, ps.Plant(cfg.plant_params()))
    assert all(c.observer is None for c in faces_ctrl.controllers.values())


def test_learning_after_the_input_gives_the_inputs_of_learning_before_the_next_tick():
    """``AdaptiveController.learn`` moves the estimates' update off the measurement-to-input path;
    a caller that never calls it gets the same inputs (the update then runs at the next tick's
    start). Each period is learnt once, for the tick after the one that measured its end."""
    from pushslider_cg.mpc.adaptation import AdaptiveController

    model = ps.SliderParams()
    plant = DriftPlant(model, D_SYMMETRIC)
    s = MPCSettings()
    Us = np.tile([[0.05], [0.0]], s.N)

    def line(k):  # the nominal: straight on at 5 cm/s from tick k
        X = np.zeros((4, s.N + 1))
        X[0] = 0.05 * s.h * (k + np.arange(s.N + 1))
        return X

    runs = {}
    for call_learn in (True, False):
        ctrl = AdaptiveController(FOMController(model, s))
        x, us, samples = np.array([0.0, 0.002, 0.02, 0.003]), [], []
        for k in range(40):
            u = ctrl.control(x, line(k), Us).u
            if call_learn:
                before = ctrl.observer.samples + ctrl.observer.skipped
                ctrl.learn()
                ctrl.learn()  # nothing new: nothing learnt twice
                samples.append(ctrl.observer.samples + ctrl.observer.skipped - before)
            us.append(u)
            x = plant.step(x, u, s.h).x
        runs[call_learn] = (np.array(us), ctrl.observer.D)
        if call_learn:
            assert samples[0] == 0 and all(n == 1 for n in samples[1:])  # the first tick has no period behind it
    np.testing.assert_array_equal(runs[True][0], runs[False][0])
    assert np.abs(runs[True][1]).max() > 0  # it learnt something (the plant's error)
