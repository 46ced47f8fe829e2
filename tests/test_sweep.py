"""python -m pushslider_cg.sweep: conditions from the seed, parallel runs, rows, aggregate, plot."""
import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pushslider_cg import sweep
from pushslider_cg.sweeps import aggregate, design
from pushslider_cg.sweeps import rows as sweep_rows

REPO = Path(__file__).resolve().parent.parent
SHORT = ["--runs", "4", "--seed", "3", "--set", "scenario.duration=2.4", "--perturb-max", "0", "0.01", "15", "0.005",
         "--noise-std", "0", "0.0003", "0.3", "0", "--delay-ticks", "1"]


def deterministic(path):
    rows = list(csv.DictReader(path.open()))
    return [{k: v for k, v in r.items() if k not in sweep_rows.TIMING_FIELDS} for r in rows]


@pytest.mark.slow
def test_sweep_in_two_workers_matches_one_worker_and_writes_everything(tmp_path, capsys):
    p = subprocess.run([sys.executable, "-m", "pushslider_cg.sweep", *SHORT, "--workers", "2",
                        "--out", str(tmp_path / "two")], capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 0, p.stderr
    assert "4/4 runs" in p.stderr and "Traceback" not in p.stderr  # the progress bar
    assert "success" in p.stdout and "settle time" in p.stdout
    assert sweep.main([*SHORT, "--workers", "1", "--quiet", "--no-plot", "--out", str(tmp_path / "one")]) == 0
    two, one = deterministic(tmp_path / "two" / "runs.csv"), deterministic(tmp_path / "one" / "runs.csv")
    assert len(two) == 4 and two == one  # reproducible from the seed, whatever the workers
    assert [r["run"] for r in two] == ["0", "1", "2", "3"]
    assert all(r["error"] == "" and r["stop_code"] == "duration" for r in two)
    assert len({r["perturb_theta_deg"] for r in two}) == 4 and len({r["mu_p_mismatch"] for r in two}) == 4
    # each run's verdict is the line criterion applied to its own numbers (settled after the
    # perturbation, |y| < 1 mm, |theta| < 1 deg at the end, no contact loss) ...
    for r in two:
        ok = (r["settle_time_s"] != "" and abs(float(r["final_error_y_mm"])) < 1.0
              and abs(float(r["final_error_theta_deg"])) < 1.0 and r["contact_lost"] == "False")
        assert (r["success"] == "True") == ok, r
    # ... and these conditions give both verdicts (the perturbations differ by 10x)
    assert {r["success"] for r in two} == {"True", "False"}
    agg = json.loads((tmp_path / "two" / "aggregate.json").read_text())
    ok_rows = [r for r in two if r["success"] == "True"]
    assert agg["runs"] == 4 and agg["success"]["count"] == len(ok_rows) and agg["success"]["rate"] == len(ok_rows) / 4
    settle = [float(r["settle_time_s"]) for r in ok_rows]
    assert agg["settle_time_s"]["successful"]["p50"] == pytest.approx(float(np.median(settle)))
    assert agg["settle_time_s"]["successful"]["max"] == pytest.approx(max(settle))
    worst_y = max(abs(float(r["final_error_y_mm"])) for r in two)
    assert agg["final_error"]["abs_y_mm"]["all"]["max"] == pytest.approx(worst_y)
    assert agg["options"]["disturbance"] == {"noise_std": [0.0, 0.0003, 0.3, 0.0], "delay_ticks": 1}
    for key in ("settle_time_s", "final_error", "contact_losses", "runs_with_fallbacks", "fallback_ticks",
                "stop_codes", "by_mu_p_mismatch", "failures"):
        assert key in agg
    pytest.importorskip("matplotlib")
    assert (tmp_path / "two" / "sweep.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # another seed, other conditions
    a = sweep.build_parser().parse_args(SHORT)
    b = sweep.build_parser().parse_args([*SHORT, "--seed", "4"])
    assert sweep.make_conditions(a) == sweep.make_conditions(a) != sweep.make_conditions(b)


def test_random_design_draws_every_factor_within_its_range():
    a = sweep.build_parser().parse_args(["--runs", "300", "--x0-max", "0", "0.002", "3", "0.001",
                                         "--c-mismatch", "0.2"])
    conds = sweep.make_conditions(a)
    P = np.array([c["perturb"] for c in conds])
    X = np.array([c["x0"] for c in conds])
    assert np.all(P[:, 0] == 0) and np.all(np.abs(P) <= [0, 0.02, 30, 0.01])
    assert np.all(np.abs(P).max(axis=0)[1:] > 0.95 * np.array([0.02, 30, 0.01]))
    assert P[:, 1].min() < -0.019 and P[:, 1].max() > 0.019  # both signs
    assert np.all(np.abs(X) <= [0, 0.002, 3, 0.001])
    mu = np.array([c["mu_p_mismatch"] for c in conds])
    assert np.all(np.abs(mu) <= 0.3) and abs(mu.mean()) < 0.05
    assert all(c["mu_g_mismatch"] == 0 for c in conds) and max(abs(c["c_mismatch"]) for c in conds) > 0.18
    assert len({c["seed"] for c in conds}) == 300


def test_grid_design_is_the_full_factorial():
    a = sweep.build_parser().parse_args(["--design", "grid", "--levels", "3", "--repeats", "2",
                                         "--perturb-max", "0", "0.01", "10", "0"])
    conds = sweep.make_conditions(a)
    assert len(conds) == 3 ** 3 * 2  # y, theta, mu_p at 3 levels, twice
    pts = {(c["perturb"][1], c["perturb"][2], c["mu_p_mismatch"]) for c in conds}
    assert pts == {(y, t, m) for y in (-0.01, 0, 0.01) for t in (-10, 0, 10) for m in (-0.3, 0, 0.3)}
    assert len({c["seed"] for c in conds}) == len(conds)


def test_mismatch_scales_the_plant_and_leaves_the_model():
    a = sweep.build_parser().parse_args(["--runs", "1", "--mu-g-mismatch", "0.1", "--c-mismatch", "0.1"])
    cond = dict(sweep.make_conditions(a)[0], mu_p_mismatch=-0.3, mu_g_mismatch=0.1, c_mismatch=0.2)
    base = {"scenario": {}, "plant": {}, "model": {}, "mpc": {}, "disturbance": {}}
    cfg = sweep.run_config(base, "line", cond, {"delay_ticks": 2})
    plant, model = cfg.plant_params(), cfg.model_params()
    assert plant.mu_p == pytest.approx(0.21) and plant.mu_g == pytest.approx(0.385)
    assert plant.c == pytest.approx(1.2 * model.c) and model.mu_p == 0.3 and model.c_override is None
    d = cfg.disturbance_settings()
    assert d.delay_ticks == 2 and d.seed == cond["seed"]
    assert cfg.make_scenario().perturbation == tuple(cond["perturb"])


def test_random_targets_are_in_reach():
    rng = np.random.default_rng(0)
    for _ in range(200):
        pts = np.array(design.random_targets(rng, 3))
        legs = np.diff(np.vstack([[0, 0], pts]), axis=0)
        d = np.hypot(*legs.T)
        assert 0.15 - 1e-3 <= d[0] <= 0.30 + 1e-3 and np.all((d[1:] >= 0.08 - 1e-3) & (d[1:] <= 0.22 + 1e-3))
        head = np.degrees(np.arctan2(legs[:, 1], legs[:, 0]))
        assert abs(head[0]) <= 30.1
        turns = (np.diff(head) + 180) % 360 - 180
        assert np.all(np.abs(turns) <= 150.1)


def test_targets_conditions_carry_targets_and_a_perturbation_time():
    a = sweep.build_parser().parse_args(["--scenario", "targets", "--runs", "5", "--seed", "2"])
    conds = sweep.make_conditions(a)
    assert all(len(c["targets"]) == 3 and 1.0 <= c["perturb_at_s"] <= 8.0 for c in conds)
    base = {"scenario": {}, "plant": {}, "model": {}, "mpc": {}, "disturbance": {}}
    sc = sweep.run_config(base, "targets", conds[0], {}).make_scenario()
    assert [list(t) for t in sc.targets] == conds[0]["targets"] and sc.perturb_at_s == conds[0]["perturb_at_s"]
    fixed = sweep.build_parser().parse_args(["--scenario", "targets", "--runs", "2", "--fixed-targets"])
    assert all(c["targets"] is None for c in sweep.make_conditions(fixed))


def test_aggregate_numbers():
    rows = []
    for i in range(10):
        rows.append({"run": i, "success": i < 8, "stop_code": "duration" if i != 9 else "left_face",
                     "contact_lost": i == 9, "fallbacks": 3 if i == 8 else 0, "family_failures": 0,
                     "settle_time_s": float(i) if i < 9 else None, "final_error_y_mm": (-1) ** i * 0.1 * (i + 1),
                     "final_error_theta_deg": 0.01 * i, "mu_p_mismatch": -0.3 + 0.06 * i,
                     "perturb_y": 0.0, "perturb_theta_deg": 0.0, "perturb_p_y": 0.0, "error": ""})
    agg = sweep.aggregate(rows, "line", {"mu_p_mismatch": 0.3})
    assert agg["success"]["count"] == 8 and agg["success"]["rate"] == 0.8
    lo, hi = agg["success"]["ci95"]
    assert lo == pytest.approx(0.4902, abs=1e-3) and hi == pytest.approx(0.9433, abs=1e-3)
    st = agg["settle_time_s"]["successful"]
    assert st == {"n": 8, "p50": 3.5, "p90": pytest.approx(6.3), "max": 7.0}
    assert agg["final_error"]["abs_y_mm"]["all"]["max"] == pytest.approx(1.0)
    assert agg["contact_losses"] == 1 and agg["runs_with_fallbacks"] == 1 and agg["fallback_ticks"] == 3
    assert agg["stop_codes"] == {"duration": 9, "left_face": 1}
    assert sum(b["runs"] for b in agg["by_mu_p_mismatch"]) == 10
    assert [f["run"] for f in agg["failures"]] == [8, 9]


def test_a_run_that_raises_becomes_an_error_row():
    a = sweep.build_parser().parse_args(["--runs", "1"])
    cond = sweep.make_conditions(a)[0]
    row = sweep.run_one(({"scenario": {}}, "line", cond, {}))  # base sections missing: KeyError
    assert row["stop_code"] == "error" and row["success"] is False and row["error"].startswith("KeyError")


@pytest.mark.parametrize("args,needle", [
    (["--runs", "0"], "--runs must be >= 1, got 0"),
    (["--workers", "0"], "--workers must be >= 1, got 0"),
    (["--mu-p-mismatch", "1.5"], "--mu-p-mismatch must be a fraction in [0, 1), got 1.5"),
    (["--perturb-max", "0", "nan", "0", "0"], "--perturb-max[1] must be finite and >= 0, got nan"),
    (["--scenario", "circle"], "unknown scenario 'circle'"),
    (["--design", "lhs"], "--design must be random or grid, got 'lhs'"),
    (["--set", "mpc.N=0"], "mpc.N (horizon) must be an integer >= 1, got 0"),
    (["--noise-std", "0", "-1", "0", "0"], "--noise-std[1] must be finite and >= 0, got -1.0"),
])
def test_bad_sweep_options_exit_2_with_one_message(args, needle, capsys, tmp_path):
    assert sweep.main([*args, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1, err
    assert not (tmp_path / "o").exists()


def test_wilson_interval():
    assert aggregate.wilson(0, 0) == [None, None]
    lo, hi = aggregate.wilson(200, 200)
    assert hi == 1.0 and lo == pytest.approx(0.9812, abs=1e-3)
    assert math.isclose(sum(aggregate.wilson(5, 10)), 1.0)


def test_a_targets_sweep_runs_random_target_sets_and_aggregates_them(tmp_path):
    """The sweep's targets branches: random targets per run, a perturbation at a drawn
    time, the targets columns of the rows and the targets part of the aggregate."""
    out = tmp_path / "t"
    args = ["--scenario", "targets", "--runs", "3", "--seed", "5", "--n-targets", "1", "--workers", "1",
            "--set", "scenario.duration=9", "--set", "scenario.reference='paper'", "--set", "scenario.tolerance=0.01",
            "--perturb-max", "0", "0.004", "8", "0", "--perturb-window", "1", "2", "--quiet", "--no-plot",
            "--out", str(out)]
    assert sweep.main(args) == 0
    rows = list(csv.DictReader((out / "runs.csv").open()))
    conds = sweep.make_conditions(sweep.build_parser().parse_args(args))
    assert len(rows) == 3 and all(r["error"] == "" for r in rows)
    for r, c in zip(rows, conds):
        assert json.loads(r["targets"]) == [list(t) for t in c["targets"]] and r["n_targets"] == "1"
        assert 1.0 <= float(r["perturb_at_s"]) <= 2.0
        reached = int(r["targets_reached"])
        assert (r["success"] == "True") == (reached == 1 and r["contact_lost"] == "False")
        if reached:  # where the run stopped: within the tolerance of the target
            assert float(r["final_distance_mm"]) < 10.0 and r["stop_code"] == "targets_reached"
    assert sum(r["success"] == "True" for r in rows) >= 2
    agg = json.loads((out / "aggregate.json").read_text())
    assert agg["scenario"] == "targets" and agg["success"]["count"] == sum(r["success"] == "True" for r in rows)
    want = {}
    for r in rows:
        want[r["targets_reached"]] = want.get(r["targets_reached"], 0) + 1
    assert {str(k): v for k, v in agg["targets_reached"].items()} == want
    done = [float(r["completion_time_s"]) for r in rows if r["success"] == "True"]
    assert agg["completion_time_s"]["successful"]["max"] == pytest.approx(max(done))
