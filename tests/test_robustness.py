"""Robustness of the closed loop: disturbances, states that leave the face or stop being
finite, solver faults (one family, all families, intermittent) and non-solved statuses."""
import csv
import json
import math

import numpy as np
import pytest

from conftest import FailingSolver, line_nominal
from pushslider_cg import run
from pushslider_cg.simulation import scenarios, simulate
from pushslider_cg.simulation.disturbances import DisturbanceSettings
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import SliderParams
from pushslider_cg.simulation.plant import Plant
from pushslider_cg.mpc.solvers import QPResult, make_solver
from pushslider_cg.mpc.solvers.base import QPSolver

H, N = 0.03, 35


class Recording:
    """A controller double: the real FOM controller, remembering every state it was shown."""

    def __init__(self, ctrl=None):
        self.ctrl = ctrl or FOMController()
        self.settings = self.ctrl.settings
        self.seen = []

    def control(self, x0, Xs, Us):
        self.seen.append(np.array(x0, float))
        return self.ctrl.control(x0, Xs, Us)


def line(**kw):
    return scenarios.make_scenario("line", **kw)


def run_line(ctrl=None, plant=None, disturbance=None, **kw):
    sc = line(**kw)
    log = simulate.run_closed_loop(sc, ctrl or FOMController(), plant or Plant(), disturbance=disturbance)
    return log, simulate.summarize(log, sc, "fom", "osqp")


# ---- disturbances ---------------------------------------------------------------------
def test_inactive_disturbance_is_exactly_the_default_loop():
    a, _ = run_line(duration=2.0)
    b, _ = run_line(duration=2.0, disturbance=DisturbanceSettings())
    assert len(a.ticks) == len(b.ticks) == 67
    for ka, kb in zip(a.ticks, b.ticks):
        assert np.array_equal(ka.x, kb.x) and np.array_equal(ka.u, kb.u)
        assert kb.x_meas is None and kb.u_cmd is None
    assert b.disturbance is None


def test_noise_corrupts_what_the_controller_sees_not_the_plant():
    std = np.array([0.0, 0.001, math.radians(1.0), 0.0])
    rec = Recording()
    plant = Plant()
    d = DisturbanceSettings(noise_std=[0, 0.001, 1.0, 0], seed=4)
    log, s = run_line(rec, plant, d, duration=3.0)
    xs, seen = log.array("x"), np.array(rec.seen)
    meas = np.array([k.x_meas for k in log.ticks])
    assert np.array_equal(seen, meas)  # the controller got the measurement ...
    err = (seen - xs) / np.where(std > 0, std, 1)
    assert np.all(err[:, [0, 3]] == 0)  # ... noisy only where asked
    assert abs(err[:, 1].mean()) < 0.25 and 0.8 < err[:, 1].std() < 1.2
    assert abs(err[:, 2].mean()) < 0.25 and 0.8 < err[:, 2].std() < 1.2
    # the plant integrates from the true state, not the measured one
    for k in (10, 40, 80):
        step = plant.step(log.ticks[k].x, log.ticks[k].u, H, 10)
        assert np.allclose(step.x, log.ticks[k + 1].x, atol=0, rtol=0)
    again, _ = run_line(disturbance=d, duration=3.0)
    other, _ = run_line(disturbance=DisturbanceSettings(noise_std=[0, 0.001, 1.0, 0], seed=5), duration=3.0)
    assert np.array_equal(again.array("x"), xs)  # seeded: the same run again
    assert not np.array_equal(other.array("x"), xs)
    assert s["disturbance"]["noise_std"] == [0.0, 0.001, 1.0, 0.0]


def test_delay_feeds_the_plant_the_input_of_k_ticks_ago():
    log, s = run_line(disturbance=DisturbanceSettings(delay_ticks=3), duration=2.0)
    u, cmd = log.array("u"), np.array([k.u_cmd for k in log.ticks])
    assert np.array_equal(u[:3], np.zeros((3, 2)))  # the robot is at rest until the first command arrives
    assert np.array_equal(u[3:], cmd[:-3])
    assert log.ticks[0].plant_mode == "separate" and np.array_equal(log.ticks[3].x, log.ticks[0].x)
    assert s["stop_code"] == "duration"


def test_pushes_are_a_seeded_poisson_process_independent_of_the_noise():
    d = DisturbanceSettings(pushes_rate_hz=2.0, push_max=[0.001, 0.004, 6.0, 0.002], seed=9)
    a, b = d.start(H, 500.0), d.start(H, 500.0)
    assert np.array_equal(a.push_times, b.push_times) and np.array_equal(a.push_jumps, b.push_jumps)
    n = len(a.push_times)
    assert abs(n - 1000) < 4 * math.sqrt(1000)  # Poisson(rate * duration)
    gaps = np.diff(np.r_[0.0, a.push_times])
    assert gaps.mean() == pytest.approx(0.5, rel=0.1) and gaps.std() == pytest.approx(0.5, rel=0.15)
    scale = np.array([0.001, 0.004, math.radians(6.0), 0.002])
    assert np.all(np.abs(a.push_jumps) <= scale) and np.all(np.abs(a.push_jumps).max(axis=0) > 0.95 * scale)
    noisy = DisturbanceSettings(pushes_rate_hz=2.0, push_max=[0.001, 0.004, 6.0, 0.002], seed=9,
                                noise_std=[0, 0.001, 1, 0]).start(H, 500.0)
    assert np.array_equal(noisy.push_times, a.push_times)
    assert not np.array_equal(DisturbanceSettings(pushes_rate_hz=2.0, seed=10).start(H, 500.0).push_times[:5],
                              a.push_times[:5])


def test_pushes_jump_the_plant_state_and_the_controller_recovers():
    d = DisturbanceSettings(pushes_rate_hz=0.5, push_max=[0.0, 0.004, 5.0, 0.002], seed=3)
    plant = Plant()
    log, s = run_line(plant=plant, disturbance=d, perturbation=[0, 0, 0, 0])
    pushes = s["disturbance"]["pushes"]
    assert s["disturbance"]["pushes_applied"] == len(pushes) >= 2
    assert sum("push" in e["what"] for e in s["events"]) == len(pushes)
    ticks = {round(k.t, 6): i for i, k in enumerate(log.ticks)}
    for p in pushes:  # the state at the push tick = the plant's step from the tick before + the jump
        i = ticks[round(p["t"], 6)]
        prev = log.ticks[i - 1]
        jump = np.array(p["jump"])
        jump[2] = math.radians(jump[2])
        assert np.allclose(log.ticks[i].x, plant.step(prev.x, prev.u, H, 10).x + jump, atol=1e-6)
    # after every push followed by >= 1.5 s of quiet, the slider is back on the line by the next one
    ts, xs = log.array("t"), log.array("x")
    times = [p["t"] for p in pushes] + [6.0]
    checked = 0
    for a, b in zip(times, times[1:]):
        if b - a >= 1.5:
            k = np.searchsorted(ts, b - 1e-9) - 1
            assert abs(xs[k, 1]) < 1e-3 and abs(math.degrees(xs[k, 2])) < 1.0, (a, b, xs[k])
            checked += 1
    assert checked >= 2
    assert not s["contact_lost"] and s["stop_code"] == "duration"


# ---- states that leave the face or stop being finite ----------------------------------
def test_a_perturbation_off_the_face_stops_before_the_controller_sees_it():
    rec = Recording()
    log, s = run_line(rec, perturbation=[0, 0, 0, 0.05], duration=3.0)
    assert s["stop_code"] == "left_face" and s["contact_lost"] and not s["success"]
    assert s["stop_reason"] == "contact left the face (|p_y| = 0.0500 m > b/2)"
    assert s["events"][-1]["what"] == s["stop_reason"]
    assert max(abs(x[3]) for x in rec.seen) <= 0.045
    assert s["time_s"] == pytest.approx(s["perturbed_at_s"])


def test_a_push_off_the_face_stops_the_run():
    d = DisturbanceSettings(pushes_rate_hz=2.0, push_max=[0, 0, 0, 0.3], seed=1)
    log, s = run_line(disturbance=d, duration=3.0)
    assert s["stop_code"] == "left_face" and s["contact_lost"]
    last = s["disturbance"]["pushes"][-1]  # the push that knocked the contact off, before any control
    assert s["time_s"] == pytest.approx(last["t"]) and abs(log.final_state[3]) > 0.045
    assert s["stop_reason"] == f"contact left the face (|p_y| = {abs(log.final_state[3]):.4f} m > b/2)"


class OffTheFacePlant(Plant):
    """A plant double whose step number `at` ends with the contact off the face."""

    def __init__(self, at):
        super().__init__()
        self.at, self.calls = at, 0

    def step(self, x, u, h, substeps=10):
        self.calls += 1
        r = super().step(x, u, h, substeps)
        if self.calls == self.at:
            self.leave(r)
        return r

    def leave(self, r):
        r.x = r.x.copy()
        r.x[3], r.left_face = 0.05, True


class PushBackOnTheFace:
    """A disturbance double: from tick `at` on, every tick puts the contact back at p_y = 0."""

    active = True

    def __init__(self, at):
        self.at, self.k = at, 0

    def start(self, h, duration):
        return self

    def push(self, t, x):
        self.k += 1
        if self.k > self.at:
            x = x.copy()
            x[3] = 0.0
            return x, ["push back onto the face"]
        return x, []

    def measure(self, x):
        return x

    def actuate(self, u):
        return u

    def report(self):
        return {"noise_std": [], "delay_ticks": 0, "pushes_applied": 0, "seed": 0}


def test_a_step_that_leaves_the_face_on_the_last_tick_stops_the_run():
    log, s = run_line(plant=OffTheFacePlant(at=10), duration=10 * H)
    assert s["stop_code"] == "left_face" and s["contact_lost"] and not s["success"]
    assert s["ticks"] == 10 and s["time_s"] == pytest.approx(10 * H) and log.final_state[3] == 0.05
    assert s["events"][-1] == {"t": round(10 * H, 4), "what": "contact left the face (|p_y| = 0.0500 m > b/2)"}


class LostContactPlant(OffTheFacePlant):
    """A plant double whose step number `at` loses the contact with p_y on the face, as a physics
    engine does when the pusher falls behind (MuJoCoPlant's gap or no-contact time)."""

    def leave(self, r):
        r.left_face, r.why_left = True, "no contact for 0.21 s (contact_loss_s 0.2 s)"


def test_a_lost_contact_on_the_face_is_stopped_with_the_plants_reason():
    log, s = run_line(plant=LostContactPlant(at=7), duration=1.0)
    assert s["stop_code"] == "left_face" and s["contact_lost"] and abs(log.final_state[3]) < 0.045
    assert s["stop_reason"] == "contact left the face (no contact for 0.21 s (contact_loss_s 0.2 s))"


def test_a_step_that_leaves_the_face_stops_the_run_even_if_a_push_puts_it_back():
    rec = Recording()
    log, s = run_line(rec, plant=OffTheFacePlant(at=5), disturbance=PushBackOnTheFace(at=5), duration=1.0)
    assert s["stop_code"] == "left_face" and s["contact_lost"]
    assert s["ticks"] == 5 and len(rec.seen) == 5 and s["time_s"] == pytest.approx(5 * H)
    assert not any("push back" in e["what"] for e in s["events"])


class NaNSensor:
    """A disturbance double: the pose sensor returns NaN from t = 0.3 s on."""

    active = True

    def start(self, h, duration):
        return self

    def push(self, t, x):
        self.t = t
        return x, []

    def measure(self, x):
        return x + (np.nan if self.t >= 0.3 else 0.0)

    def actuate(self, u):
        return u

    def report(self):
        return {"noise_std": [], "delay_ticks": 0, "pushes_applied": 0, "seed": 0}


def test_a_non_finite_measurement_stops_the_run_with_the_reason():
    rec = Recording()
    log, s = run_line(rec, disturbance=NaNSensor(), duration=3.0)
    assert s["stop_code"] == "measurement_non_finite" and not s["success"]
    assert s["stop_reason"] == "measured state is not finite: [nan, nan, nan, nan]"
    assert len(rec.seen) == 10 and all(np.all(np.isfinite(x)) for x in rec.seen)
    assert np.all(np.isfinite(log.final_state))


class DivergingPlant(Plant):
    """A plant double whose state becomes NaN on the 5th step."""

    calls = 0

    def step(self, x, u, h, substeps=10):
        self.calls += 1
        r = super().step(x, u, h, substeps)
        if self.calls == 5:
            r.x, r.diverged = np.full(4, np.nan), True
        return r


def test_a_plant_state_that_becomes_nan_stops_the_run_with_the_reason():
    log, s = run_line(plant=DivergingPlant(), duration=3.0)
    assert s["stop_code"] == "diverged" and s["stop_reason"] == "state became non-finite" and not s["success"]
    assert s["ticks"] == 5 and not s["contact_lost"]
    json.dumps(s)  # the summary is still writable


class NaNController(Recording):
    def control(self, x0, Xs, Us):
        res = super().control(x0, Xs, Us)
        if len(self.seen) == 3:
            res.u = np.array([np.nan, 0.0])
        return res


def test_a_non_finite_input_never_reaches_the_plant():
    log, s = run_line(NaNController(), duration=3.0)
    assert s["stop_code"] == "input_non_finite" and s["ticks"] == 2
    assert "controller returned a non-finite input: [nan, 0.0]" == s["stop_reason"]


def test_substeps_must_be_a_positive_integer():
    with pytest.raises(ValueError, match="substeps must be an integer >= 1, got 2.5"):
        simulate.run_closed_loop(line(duration=0.1), FOMController(), Plant(), substeps=2.5)


# ---- solver faults ----------------------------------------------------------------------
class NotSolvedButTempting(FailingSolver):
    """Returns a point and the lowest cost of all, with a status other than solved."""

    def solve(self):
        return QPResult(False, "solved inaccurate", np.zeros(6 * N), -1e9, 4000, 0.0)


class SolvedButNaN(FailingSolver):
    """Claims success with a non-finite solution."""

    def solve(self):
        return QPResult(True, "solved", np.full(6 * N, np.nan), -1e9, 10, 0.0)


def family_is(double, index=0):
    """A solver factory: the family built index-th (M1, M2, M3) gets the double, the others OSQP."""
    made = []

    def factory():
        made.append(double() if len(made) == index else make_solver("osqp", eps=1e-5))
        return made[-1]

    return factory


@pytest.mark.parametrize("index,name", [(0, "M1"), (2, "M3")])
def test_one_family_failing_all_run_long_is_skipped_and_counted(index, name):
    ctrl = FOMController(solver_factory=family_is(FailingSolver, index))
    log, s = run_line(ctrl)
    assert name not in s["family_counts"] and s["fallbacks"] == 0 and s["stop_code"] == "duration"
    assert ctrl.family_failures == {k: (s["ticks"] if k == name else 0) for k in ("M1", "M2", "M3")}
    assert all(k.costs[name] != k.costs[name] for k in log.ticks)  # nan: never a usable cost
    if name == "M3":  # sliding up and down suffice to recover from the paper's perturbation
        assert s["success"] and not s["contact_lost"]
    else:  # without M1 (slide up) the run goes on but does not recover from +15 deg (measured: 15 mm)
        assert not s["success"] and not s["contact_lost"] and abs(s["final_error"]["y"]) > 5e-3


def test_all_families_failing_falls_back_every_tick_without_an_exception():
    ctrl = FOMController(solver_factory=FailingSolver)
    log, s = run_line(ctrl, duration=0.99)
    assert s["fallbacks"] == s["ticks"] == 33 and s["family_counts"] == {"fallback": 33}
    assert {k.fallback for k in log.ticks} == {"v_n_min straight"}
    assert np.all(log.array("u") == [0.0, 0.0]) and not s["success"] and s["stop_code"] == "duration"
    assert ctrl.fallbacks == 33 and set(ctrl.family_failures.values()) == {33}


class Flaky(QPSolver):
    """The real OSQP, except that every solve of the ticks in `bad` fails (for all families)."""

    tick = {"n": 0}

    def __init__(self, bad):
        self.inner, self.bad = make_solver("osqp", eps=1e-5), bad

    def setup(self, *a):
        self.inner.setup(*a)

    def update(self, *a):
        self.inner.update(*a)

    def solve(self):
        r = self.inner.solve()
        if self.tick["n"] in self.bad:
            return QPResult(False, "primal infeasible (injected)", None, float("nan"), 0, 0.0)
        return r


def test_intermittent_failure_of_all_families_uses_the_previous_plan_and_recovers():
    bad = set(range(60, 120, 4)) | {150, 151, 152}  # around and after the perturbation (t = 1.53 s)
    ctrl = FOMController(solver_factory=lambda: Flaky(bad))

    class Ticking(Recording):
        def control(self, x0, Xs, Us):
            Flaky.tick["n"] = len(self.seen)
            return super().control(x0, Xs, Us)

    Flaky.tick["n"] = 0
    log, s = run_line(Ticking(ctrl))
    fb = [i for i, k in enumerate(log.ticks) if k.fallback]
    assert fb == sorted(bad) and s["fallbacks"] == len(bad)
    assert {log.ticks[i].fallback for i in fb} == {"previous plan"}
    assert s["success"]


def test_a_status_other_than_solved_is_never_used():
    Xs, Us = line_nominal(0.0, N, H)
    for double in (NotSolvedButTempting, SolvedButNaN):
        ctrl = FOMController(solver_factory=family_is(double))
        res = ctrl.control([0, 0.005, 0.1, 0], Xs, Us)
        assert res.family in ("M2", "M3") and res.failed == ["M1"], double.__name__
        assert np.all(np.isfinite(res.u))
        ctrl = FOMController(solver_factory=double)
        res = ctrl.control([0, 0.005, 0.1, 0], Xs, Us)
        assert res.family is None and res.fallback == "v_n_min straight", double.__name__


@pytest.mark.parametrize("solver,options,status", [("osqp", {"max_iter": 1}, "maximum iterations"),
                                                   ("clarabel", {"max_iter": 1}, "MaxIterations")])
def test_real_backends_stopped_early_are_reported_failed(solver, options, status):
    ctrl = FOMController(solver_factory=lambda: make_solver(solver, **options))
    Xs, Us = line_nominal(0.0, N, H)
    res = ctrl.control([0, 0.01, 0.2, 0.005], Xs, Us)
    assert all(status in st for st in res.statuses.values()), res.statuses
    assert res.family is None and res.fallback is not None and res.failed == ["M1", "M2", "M3"]


# ---- model mismatch ---------------------------------------------------------------------
@pytest.mark.parametrize("plant_params", [SliderParams(mu_p=0.21), SliderParams(c_override=1.3 * SliderParams().c)],
                         ids=["mu_p-30%", "c+30%"])
def test_model_mismatch_is_recovered(plant_params):
    log, s = run_line(plant=Plant(plant_params))
    assert s["success"], (s["stop_reason"], s["final_error"], s["settle_time_s"])


# ---- the command ------------------------------------------------------------------------
def test_command_runs_with_disturbances_and_reports_them(tmp_path, capsys):
    args = ["--no-plots", "--quiet", "--set", "scenario.duration=3", "--set", "plant.mu_p=0.25",
            "--set", "disturbance.noise_std=[0,0.0005,0.5,0]", "--set", "disturbance.delay_ticks=1",
            "--set", "disturbance.pushes_rate_hz=1.0"]
    traj = []
    for i, seed in enumerate((1, 1, 2)):
        out = tmp_path / str(i)
        assert run.main([*args, "--set", f"disturbance.seed={seed}", "--out", str(out)]) == 0
        text = capsys.readouterr().out
        assert "disturbance" in text and "delay 1 ticks" in text and "plant vs model  mu_p 0.25 vs 0.3" in text
        s = json.loads((out / "summary.json").read_text())
        assert s["disturbance"]["seed"] == seed and s["disturbance"]["pushes_applied"] >= 1
        assert s["config"]["disturbance"]["delay_ticks"] == 1
        traj.append([r["y"] for r in csv.DictReader((out / "trajectory.csv").open())])
    assert traj[0] == traj[1] and traj[0] != traj[2]
