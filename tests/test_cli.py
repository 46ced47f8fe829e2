"""python -m pushslider_cg.run as a user runs it."""
import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "pushslider_cg.run", *args], capture_output=True, text=True,
                          cwd=cwd or REPO)


def test_line_run_writes_summary_trajectory_and_plots(tmp_path):
    out = tmp_path / "line"
    p = run_cli("--mode", "fom", "--scenario", "line", "--out", str(out))
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    for key in ("scenario", "mode", "solver", "success", "contact_lost", "final_error", "settle_time_s",
                "tick_ms", "family_counts", "plant_mode_counts", "fallbacks"):
        assert key in s
    assert s["success"] and s["scenario"] == "line" and s["solver"] == "osqp"
    rows = list(csv.DictReader((out / "trajectory.csv").open()))
    assert len(rows) == 200 and set(rows[0]) >= {"t", "x", "y", "theta", "p_y", "v_n", "v_t", "family",
                                                 "plant_mode", "tick_ms"}
    assert "success" in p.stdout and "%" in p.stderr  # summary table and progress
    pytest.importorskip("matplotlib")
    for name in ("path.png", "errors.png", "families.png", "timing.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_same_inputs_give_the_same_trajectory(tmp_path):
    cols = ["t", "x", "y", "theta", "p_y", "v_n", "v_t", "family", "plant_mode"]
    runs = []
    for i in range(2):
        out = tmp_path / str(i)
        assert run_cli("--no-plots", "--quiet", "--set", "scenario.duration=3", "--out", str(out)).returncode == 0
        runs.append([[r[c] for c in cols] for r in csv.DictReader((out / "trajectory.csv").open())])
    assert runs[0] == runs[1]


def test_config_file_and_overrides(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('[scenario]\nduration = 2.0\nperturbation = [0, 0.005, 5, 0]\n[mpc]\nN = 20\n[plant]\nmu_p = 0.25\n')
    p = run_cli("--config", str(cfg), "--set", "mpc.N=15", "--print-config", "json")
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout)
    assert r["mpc"]["N"] == 15 and r["scenario"]["duration"] == 2.0 and r["plant"]["mu_p"] == 0.25
    assert r["model"]["mu_p"] == 0.3 and r["scenario"]["perturbation"] == [0, 0.005, 5, 0]
    p = run_cli("--print-config", "json", "--scenario", "targets")
    assert json.loads(p.stdout)["mpc"]["v_t_max"] == 0.3  # the paper's target-tracking bound


@pytest.mark.parametrize("args,needle", [
    (["--set", "mpc.N=0"], "N (horizon) must be an integer >= 1, got 0"),
    (["--solver", "gurobi"], "'gurobi'"),
    (["--scenario", "circle"], "unknown scenario 'circle'"),
    (["--set", "plant.mu_p=-0.3"], "plant.mu_p must be >= 0 (0: a frictionless contact), got -0.3"),
    (["--set", "model.a=nan"], "model.a must be finite"),
    (["--set", "mpc.h=0"], "h must be positive, got 0"),
    (["--set", "mpc.v_n_min=0.2"], "v_n_min (0.2) must not exceed v_n_max"),
    (["--set", "mpc.frobnicate=1"], "[mpc] unknown key 'frobnicate'"),
    (["--set", "scenario.targets=[[0.2, inf]]", "--scenario", "targets"], "scenario.targets[0][1] must be finite"),
    (["--config", "/no/such.toml"], "not found"),
])
def test_bad_input_gives_one_clear_message_and_exit_2(args, needle, capsys, monkeypatch):
    # run.main in-process (an uncaught exception fails the test as a traceback would); one `python -m`
    # start per case took ~6 s in all: test_bad_input_through_python_m_exits_2 checks the shell's side
    from pushslider_cg import run

    monkeypatch.chdir(REPO)
    assert run.main([*args, "--no-plots", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert needle in err and "Traceback" not in err


def test_bad_input_through_python_m_exits_2():
    p = run_cli("--config", "/no/such.toml", "--no-plots", "--quiet")
    assert p.returncode == 2
    assert "not found" in p.stderr and "Traceback" not in p.stderr


def test_help_explains_the_options():
    p = run_cli("--help")
    assert p.returncode == 0
    for word in ("--mode", "--scenario", "--solver", "--config", "--set", "--out", "--print-config"):
        assert word in p.stdout
