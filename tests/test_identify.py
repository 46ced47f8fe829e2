"""Identification of c and mu_p (simulation/identification.py, python -m pushslider_cg.identify)."""
import csv
import io
import math

import numpy as np
import pytest

from pushslider_cg import config as config_mod
from pushslider_cg import identify as cli
from pushslider_cg.dynamics.params import SliderParams
from pushslider_cg.simulation import identification as idf
from pushslider_cg.simulation.plant import Plant

TRUTH = SliderParams(c=0.047, mu_p=0.2)
NOISE = [2e-4, 2e-4, math.radians(0.2), 2e-4]


@pytest.fixture(scope="module")
def noisy_probe():
    return idf.probe_pushes(Plant(TRUTH), noise_std=NOISE, seed=3)


def test_one_step_model_is_the_plant():
    S, _ = idf.probe_pushes(Plant(TRUTH), p_y0s=(0.0, 0.02), v_ts=(0.0, 0.05), duration=0.3)
    m = idf.OneStepModel(TRUTH.a, 0.03)
    z = m.predict(S.x0, S.u, (TRUTH.c, TRUTH.mu_p), S.h)
    assert np.max(np.abs(z - S.x1)) < 1e-9
    # the Jacobian against a finite difference
    z0, J, _ = m.predict_jac(S.x0, S.u, (0.04, 0.25), S.h)
    dz = (m.predict(S.x0, S.u, (0.04 + 1e-7, 0.25), S.h) - z0) / 1e-7
    assert np.max(np.abs(dz - J[:, :, 0])) < 1e-4 * np.max(np.abs(J[:, :, 0]))


def test_recovers_known_c_and_mu_p_from_noisy_data(noisy_probe):
    S, _ = noisy_probe
    res = idf.identify(S, SliderParams(), bootstrap=30, seed=1)
    c, mu = res.estimates["c"], res.estimates["mu_p"]
    assert abs(c.value / TRUTH.c - 1) < 0.05
    assert abs(mu.value / TRUTH.mu_p - 1) < 0.05
    for e, truth in ((c, TRUTH.c), (mu, TRUTH.mu_p)):
        assert e.identified
        assert e.bootstrap_ci[0] <= truth <= e.bootstrap_ci[1]
        assert e.jacobian_ci[0] <= truth <= e.jacobian_ci[1]
    assert res.rms_after[2] < res.rms_before[2]  # theta increments explained better


def test_mu_p_not_identified_without_sliding():
    S, _ = idf.probe_pushes(Plant(TRUTH), p_y0s=(-0.01, 0.0, 0.01), v_ts=(0.0,), duration=1.0)
    res = idf.identify(S, SliderParams(), bootstrap=0)
    assert abs(res.estimates["c"].value / TRUTH.c - 1) < 1e-3
    assert not res.estimates["mu_p"].identified and res.estimates["mu_p"].value == 0.3
    assert "not identified" in "\n".join(res.lines())


def test_exact_limit_surface_gives_an_effective_c_that_predicts_better():
    from pushslider_cg.simulation.limit_surface import ExactPlant

    S, _ = idf.probe_pushes(ExactPlant(SliderParams(), support="corners"), p_y0s=(-0.02, 0.02),
                           v_ts=(-0.03, 0.0, 0.03), duration=0.6)
    prior = SliderParams()
    res = idf.identify(S, prior, fit=("c",), bootstrap=0)
    c = res.estimates["c"].value
    assert c > 1.2 * prior.c  # the corner-supported box turns slower: a larger effective c
    at_est = idf.open_loop_error(S, prior, [c])[0]
    at_default = idf.open_loop_error(S, prior, [prior.c])[0]
    assert at_est[0] < 0.5 * at_default[0] and at_est[1] < 0.5 * at_default[1]


def test_robot_log_round_trip():
    S, logs = idf.probe_pushes(Plant(TRUTH), p_y0s=(-0.02, 0.0, 0.02), v_ts=(-0.04, 0.0, 0.04), duration=0.6)
    text = idf.robot_log_csv(logs, TRUTH)
    R = idf.samples_from_csv(text, SliderParams())
    assert len(R) == len(S) and R.n_groups == 9
    assert np.max(np.abs(R.x0[:, 3] - S.x0[:, 3])) < 1e-8  # p_y from the pusher position
    assert np.max(np.abs(R.u - S.u)) < 1e-4  # u by finite differences (theta at the mid point)
    res = idf.identify(R, SliderParams(), bootstrap=0)
    assert abs(res.estimates["c"].value / TRUTH.c - 1) < 0.01


def _run_csv(logs, modes=True) -> str:
    out = io.StringIO()
    w = csv.writer(out)
    w.writerow(["t", "x", "y", "theta", "p_y", "v_n", "v_t", "family", "plant_mode", "tick_ms", "fallback"])
    t0 = 0.0
    for t, X in logs:
        for k in range(len(X) - 1):
            w.writerow([t0 + t[k], *X[k], 0.05, 0.0, "M1", "stick" if modes else "", 1.0, ""])
        t0 += t[-1] + 1.0  # a gap between pushes
    return out.getvalue()


def test_trajectory_csv_of_the_run_format():
    _, logs = idf.probe_pushes(Plant(TRUTH), p_y0s=(-0.02, 0.0, 0.02), v_ts=(0.0,), duration=1.0)
    S = idf.samples_from_csv(_run_csv(logs))
    assert len(S) == sum(len(X) - 2 for _, X in logs)  # the last row of a push has no successor here
    assert S.slide is not None and S.slide.sum() == 0  # the plant_mode column as written
    res = idf.identify(S, SliderParams(), bootstrap=0)  # the off-centre pushes slide: mu_p too
    assert abs(res.estimates["c"].value / TRUTH.c - 1) < 1e-3
    assert abs(res.estimates["mu_p"].value / TRUTH.mu_p - 1) < 1e-3


# ---------------------------------------------------------------- the command
def _err(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    return err


def test_cli_missing_file(tmp_path, capsys):
    assert cli.main([str(tmp_path / "nope.csv"), "--quiet"]) == 2
    err = _err(capsys)
    assert len(err) == 1 and "not found" in err[0] and "Traceback" not in err[0]


def test_cli_missing_column(tmp_path, capsys):
    p = tmp_path / "log.csv"
    p.write_text("t,x,y,theta,pusher_x\n0,0,0,0,0\n")
    assert cli.main([str(p), "--quiet"]) == 2
    err = _err(capsys)
    assert len(err) == 1 and "pusher_y" in err[0]


def test_cli_too_few_samples(tmp_path, capsys):
    _, logs = idf.probe_pushes(Plant(TRUTH), p_y0s=(0.0,), v_ts=(0.0,), duration=0.2)
    p = tmp_path / "traj.csv"
    p.write_text(_run_csv(logs))
    assert cli.main([str(p), "--quiet"]) == 2
    err = _err(capsys)
    assert len(err) == 1 and "too few samples" in err[0]


def test_cli_existing_out_needs_force(tmp_path, capsys):
    out = tmp_path / "model.toml"
    out.write_text("# mine\n")
    assert cli.main(["--probe", "--out", str(out), "--quiet", "--bootstrap", "0"]) == 2
    err = _err(capsys)
    assert len(err) == 1 and "--force" in err[0]
    assert out.read_text() == "# mine\n"


def test_cli_mujoco_missing(monkeypatch, capsys):
    from pushslider_cg.simulation import plants

    monkeypatch.setattr(plants, "mujoco_available", lambda: False)
    assert cli.main(["--probe", "--set", "plant.engine=mujoco", "--quiet"]) == 2
    err = _err(capsys)
    assert len(err) == 1 and "MuJoCo is not installed" in err[0]


def test_cli_writes_toml_that_run_reads(tmp_path, capsys):
    from pushslider_cg import run

    out = tmp_path / "model.toml"
    rc = cli.main(["--probe", "--set", "plant.c=0.047", "--set", "plant.mu_p=0.2", "--p-y0=0,0.02",
                   "--v-t=-0.05,0,0.05", "--bootstrap", "20", "--out", str(out), "--quiet"])
    assert rc == 0
    text = capsys.readouterr().out
    assert "c     = 0.047" in text and "95 %" in text and "residual RMS" in text
    cfg = config_mod.load(out)
    assert abs(cfg.model_params().c - 0.047) < 1e-6 and abs(cfg.model_params().mu_p - 0.2) < 1e-6
    assert run.main(["--config", str(out), "--print-config"]) == 0
    assert "\nc = 0.047\n" in capsys.readouterr().out


@pytest.mark.slow
def test_closed_loop_trajectory_of_a_run(tmp_path, capsys):
    """The run's own trajectory.csv (closed loop, plant c = 0.047, model c = 0.034): c within 5 %."""
    from pushslider_cg import run

    assert run.main(["--scenario", "targets", "--set", "plant.c=0.047", "--out", str(tmp_path),
                     "--no-plots", "--quiet"]) == 0
    S = idf.samples_from_csv((tmp_path / "trajectory.csv").read_text())
    res = idf.identify(S, SliderParams(), bootstrap=50)
    c = res.estimates["c"]
    assert abs(c.value / 0.047 - 1) < 0.05
    assert c.ci[0] <= 0.047 <= c.ci[1]


@pytest.mark.slow
@pytest.mark.parametrize("support", ["corners", "uniform"])
def test_mujoco_box_interval_covers_the_best_open_loop_c(support):
    from pushslider_cg.simulation.plants import PlantSettings, make_plant, mujoco_available

    if not mujoco_available():
        pytest.skip("MuJoCo is not installed")
    plant = make_plant(SliderParams(), PlantSettings(engine="mujoco", support=support))
    S, _ = idf.probe_pushes(plant)
    res = idf.identify(S, SliderParams(), bootstrap=100)
    c = res.estimates["c"]
    cs = np.linspace(0.8 * c.value, 1.2 * c.value, 41)
    err = idf.open_loop_error(S, SliderParams(), cs, res.estimates["mu_p"].value)
    best = cs[np.argmin(err[:, 0])]  # the open-loop position error
    assert c.bootstrap_ci[0] - (cs[1] - cs[0]) <= best <= c.bootstrap_ci[1] + (cs[1] - cs[0])
