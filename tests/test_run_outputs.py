"""What the commands write and where (issue 23, items 1, 7, 9, 14): runs never overwrite each
other, the run folder records the command line and the settings it changed, --print-config
prints nothing on a mistake, compare takes the configuration layers of run and every scenario,
and a sweep's figure never ends the sweep in a traceback."""
import json
import math
import shlex
import subprocess
import sys
import threading

import numpy as np
import pytest

from pushslider_cg import compare, run, sweep
from pushslider_cg.sweeps.aggregate import aggregate, wilson

SHORT = ["--set", "scenario.duration=0.1", "--no-plots", "--quiet"]  # 4 ticks of 30 ms


def one_line(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


# ---------------------------------------------------------------------------------------------
# 1. runs never overwrite
# ---------------------------------------------------------------------------------------------
def test_a_second_run_goes_to_a_new_folder_and_the_first_is_kept(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert run.main(SHORT) == 0
    first = tmp_path / "runs" / "line-fom-osqp"
    kept = (first / "summary.json").read_bytes()
    capsys.readouterr()
    assert run.main([*SHORT, "--set", "plant.a=0.12"]) == 0
    err = capsys.readouterr().err
    assert "writing to runs/line-fom-osqp-2/" in err
    assert (first / "summary.json").read_bytes() == kept  # the first run's results are untouched
    second = json.loads((tmp_path / "runs" / "line-fom-osqp-2" / "summary.json").read_text())
    assert second["config"]["plant"]["a"] == 0.12
    assert run.main(SHORT) == 0
    assert sorted(p.name for p in (tmp_path / "runs").iterdir()) == ["line-fom-osqp", "line-fom-osqp-2",
                                                                     "line-fom-osqp-3"]
    # the claim's marker is gone once the run is done: the folder holds the run's files only
    assert sorted(p.name for p in first.iterdir()) == ["summary.json", "trajectory.csv"]


def test_an_explicit_out_that_holds_files_is_refused_before_any_work(tmp_path, capsys):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("keep me")
    assert run.main([*SHORT, "--out", str(out)]) == 2
    line = one_line(capsys.readouterr().err)
    assert line.startswith("error: --out ") and str(out) in line and "--overwrite" in line
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]  # nothing was written
    assert run.main([*SHORT, "--out", str(out), "--overwrite"]) == 0
    assert (out / "summary.json").exists() and (out / "notes.txt").read_text() == "keep me"
    # a fresh --out (as .ci/run passes "$TMP/line") and an empty existing one are simply used
    assert run.main([*SHORT, "--out", str(tmp_path / "fresh" / "line")]) == 0
    (tmp_path / "empty").mkdir()
    assert run.main([*SHORT, "--out", str(tmp_path / "empty")]) == 0
    assert (tmp_path / "fresh" / "line" / "summary.json").exists() and (tmp_path / "empty" / "summary.json").exists()


def test_claims_are_race_safe_and_skip_what_is_in_the_way(tmp_path):
    from pushslider_cg.report.outputs import MARKER, claim_output_dir

    default = tmp_path / "runs" / "x"
    default.mkdir(parents=True)
    (default / "summary.json").write_text("{}")  # an earlier run
    (tmp_path / "runs" / "x-2").write_text("a file, not a folder")
    (tmp_path / "runs" / "x-3").mkdir()  # empty: free
    assert claim_output_dir(None, default).path == tmp_path / "runs" / "x-3"  # its marker keeps it ours
    barrier, got, errors = threading.Barrier(8), [], []

    def claim():
        barrier.wait()
        try:
            got.append(claim_output_dir(None, default).path)
        except Exception as e:  # noqa: BLE001 - collected, asserted below
            errors.append(e)

    threads = [threading.Thread(target=claim) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors and len(set(got)) == 8  # eight commands at once: eight folders
    assert {p.name for p in got} == {f"x-{i}" for i in range(4, 12)}
    assert all((p / MARKER).exists() for p in got)  # claimed, not yet released


def test_summary_records_the_command_line_and_the_changed_settings(tmp_path, capsys):
    cfg = tmp_path / "my.toml"
    cfg.write_text("[mpc]\nN = 30\n[plant]\nmu_p = 0.3\n")  # plant.mu_p = 0.3 is the default: not a change
    argv = ["--config", str(cfg), *SHORT, "--set", "plant.a=0.12", "--set", "mpc.h=0.03", "--solver", "clarabel",
            "--out", str(tmp_path / "r")]
    assert run.main(argv) == 0
    s = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert s["command"]["argv"] == ["python", "-m", "pushslider_cg.run", *argv]
    assert shlex.split(s["command"]["shell"]) == s["command"]["argv"]
    assert s["settings_changed"] == {"mpc.N": 30, "plant.a": 0.12, "scenario.duration": 0.1,
                                     "mpc.solver": "clarabel"}


def test_sweeps_never_overwrite_and_record_the_command(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    args = ["--runs", "1", "--workers", "1", "--quiet", "--no-plots", "--set", "scenario.duration=0.3"]
    assert sweep.main(args) == 0
    assert sweep.main(args) == 0
    assert "writing to runs/sweep-line-osqp-2/" in capsys.readouterr().err
    first = tmp_path / "runs" / "sweep-line-osqp"
    agg = json.loads((first / "aggregate.json").read_text())
    assert agg["command"]["argv"] == ["python", "-m", "pushslider_cg.sweep", *args]
    assert agg["settings_changed"] == {"scenario.duration": 0.3}
    assert sweep.main([*args, "--out", str(first)]) == 2  # explicit and full: refused, --resume suggested
    line = one_line(capsys.readouterr().err)
    assert "--overwrite" in line and "--resume" in line
    assert sweep.main([*args, "--out", str(first), "--resume"]) == 0  # continuing it is what --resume is for


def test_a_run_whose_figures_fail_warns_and_keeps_its_results(tmp_path, monkeypatch, capsys):
    pytest.importorskip("matplotlib")
    from pushslider_cg.report import plots

    def broken(*a, **k):
        raise ValueError("'yerr' must not contain negative values")

    monkeypatch.setattr(plots, "make_plots", broken)
    assert run.main(["--set", "scenario.duration=0.1", "--quiet", "--out", str(tmp_path / "r")]) == 0
    err = capsys.readouterr().err
    warnings = [ln for ln in err.splitlines() if ln.startswith("warning:")]
    assert len(warnings) == 1 and "figures were not drawn (ValueError: 'yerr'" in warnings[0], err
    assert (tmp_path / "r" / "summary.json").exists() and "Traceback" not in err


# ---------------------------------------------------------------------------------------------
# 7. --print-config prints nothing on a mistake
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("args, needle", [
    (["--config", "my.toml"], "--config file 'my.toml' not found"),
    (["--set", "mpc.N=0"], "mpc.N"),
])
def test_print_config_fails_in_one_line_and_prints_nothing(tmp_path, args, needle):
    p = subprocess.run([sys.executable, "-m", "pushslider_cg.run", *args, "--print-config"], cwd=tmp_path,
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and p.stdout == ""
    line = one_line(p.stderr)
    assert line.startswith("error: ") and needle in line and "nothing was printed" in line


def test_print_config_writes_all_of_it_or_nothing(monkeypatch, capsys):
    from pushslider_cg import config

    def half_written(self):  # a setting that cannot be written as TOML, found half-way through
        raise ValueError("cannot write {1, 2} as TOML")

    monkeypatch.setattr(config.RunConfig, "to_toml", half_written)
    assert run.main(["--print-config"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and "cannot write {1, 2} as TOML; nothing was printed" in one_line(err)


# ---------------------------------------------------------------------------------------------
# 9. compare: the layers of run, every scenario
# ---------------------------------------------------------------------------------------------
FAST_COMPARE = ["--every", "20", "--N", "4", "--blocks", "none", "--families", "paper", "--quiet"]


@pytest.mark.parametrize("scenario", ["poses", "track"])
def test_compare_takes_set_and_every_scenario(scenario, tmp_path, capsys):
    out = tmp_path / "c.json"
    assert compare.main(["--scenario", scenario, *FAST_COMPARE, "--set", "scenario.duration=1.2",
                         "--set", "plant.mu_p=0.25", "--json", str(out)]) == 0
    res = json.loads(out.read_text())
    s = res[scenario]["summary"]
    assert s["loop_ticks"] == math.ceil(1.2 / 0.03 - 1e-9) == 40  # the --set duration is the loop's
    assert s["miqp_N"] == 4 and s["sampled_ticks"] == 2 and s["miqp_failures"] == 0
    assert res["settings_changed"][scenario] == {"scenario.duration": 1.2, "plant.mu_p": 0.25}
    assert res["command"]["argv"][:3] == ["python", "-m", "pushslider_cg.compare"]


def test_compare_config_file_layer_and_default_unchanged(tmp_path, capsys):
    cfg = tmp_path / "c.toml"
    cfg.write_text("[scenario]\nduration = 0.9\n[miqp]\nN = 4\nblocks = \"none\"\n")
    out = tmp_path / "c.json"
    assert compare.main(["--config", str(cfg), "--every", "20", "--families", "paper", "--quiet",
                         "--json", str(out)]) == 0
    s = json.loads(out.read_text())["line"]["summary"]
    assert s["loop_ticks"] == 30 and s["miqp_N"] == 4 and s["blocks"] == [1] * 4
    # without layers: the paper's experiment, as compare ran it before it took them
    c = compare.compare_config("targets")
    sc = c.make_scenario()
    assert (sc.reference, sc.tolerance, sc.duration, c.mpc_settings().v_t_max) == ("paper", 0.01, 60.0, 0.3)


@pytest.mark.parametrize("args, needle", [
    (["--scenario", "circle"], "unknown scenario 'circle'"),
    (["--set", "scenario.nope=1"], "'nope'"),
    (["--set", "adapt.estimate_c=false"], "[adapt] does not apply"),
    (["--config", "missing.toml"], "'missing.toml' not found"),
])
def test_compare_layer_mistakes_are_one_line(args, needle, capsys):
    assert compare.main([*args, "--quiet"]) == 2
    line = one_line(capsys.readouterr().err)
    assert line.startswith("error: ") and needle in line


# ---------------------------------------------------------------------------------------------
# 14. a sweep's figure never ends it in a traceback
# ---------------------------------------------------------------------------------------------
def test_wilson_interval_holds_its_rate_and_solves_the_score_equation():
    z = 1.96
    for n in range(1, 120):
        for k in range(n + 1):
            lo, hi = wilson(k, n)
            p = k / n
            assert 0.0 <= lo <= p <= hi <= 1.0, (k, n, lo, hi)
            for end in (lo, hi):  # each end solves (p - q)^2 = z^2 q (1 - q) / n (the score test)
                assert abs((p - end) ** 2 - z * z * end * (1 - end) / n) < 1e-12, (k, n, end)


def line_rows(successes) -> list[dict]:
    """Rows of a line sweep as runs.csv holds them: one mismatch bin per entry of
    ``successes`` (a list of True / False per run)."""
    rows, rng = [], np.random.default_rng(0)
    edges = np.linspace(-0.3, 0.3, len(successes) + 1)
    for b, runs in enumerate(successes):
        for ok in runs:
            rows.append({"run": len(rows), "success": ok, "stop_code": "duration",
                         "mu_p_mismatch": float(rng.uniform(edges[b], edges[b + 1])),
                         "perturb_y": float(rng.uniform(-0.02, 0.02)), "perturb_theta_deg": float(rng.uniform(-30, 30)),
                         "perturb_p_y": float(rng.uniform(-0.01, 0.01)), "settle_time_s": 1.5 if ok else None,
                         "final_error_y_mm": 0.2 if ok else 3.0, "final_error_theta_deg": 0.1 if ok else 2.0})
    return rows


@pytest.mark.slow  # ~5 s: matplotlib draws the whole figure
def test_sweep_figure_draws_a_bin_where_every_run_succeeded(tmp_path):
    pytest.importorskip("matplotlib")
    from pushslider_cg.report.sweep_plots import plot

    # 6 / 6 in a bin: the interval's top was 0.9999999999999999, below the rate 1 (the 30-run
    # sweep); 0 / 11: its bottom was 2.8e-17, above the rate 0; an empty bin
    rows = line_rows([[True] * 6, [True] * 5 + [False], [True] * 6, [False] * 11, [True] * 2, []])
    agg = aggregate(rows, "line", {"mu_p_mismatch": 0.3})
    assert [b["runs"] for b in agg["by_mu_p_mismatch"]] == [6, 6, 6, 11, 2, 0]
    assert plot(rows, agg, tmp_path / "sweep.png").stat().st_size > 10_000


def test_sweep_error_bars_are_never_negative_for_any_bin_counts():
    from pushslider_cg.report.sweep_plots import error_bars

    for n in range(1, 200):
        bins = [{"runs": n, "succeeded": k, "success_rate": k / n, "ci95": wilson(k, n)} for k in range(n + 1)]
        lo, hi = error_bars(bins)
        assert min(lo + hi) >= 0, n
    # an empty bin has no bar; rows of an earlier version, whose interval missed its rate by a rounding
    # error, no negative one
    assert error_bars([{"runs": 0, "succeeded": 0, "success_rate": None, "ci95": [None, None]}]) == ([0.0], [0.0])
    assert error_bars([{"runs": 6, "success_rate": 1.0, "ci95": [0.61, 0.9999999999999999]}]) == ([39.0], [0.0])


def test_a_figure_that_fails_after_the_work_is_one_warning(tmp_path, monkeypatch, capsys):
    pytest.importorskip("matplotlib")

    def broken(rows, agg, path):
        raise ValueError("'yerr' must not contain negative values")

    monkeypatch.setattr(sweep, "plot", broken)
    out = tmp_path / "s"
    assert sweep.main(["--runs", "1", "--workers", "1", "--quiet", "--set", "scenario.duration=0.3",
                       "--out", str(out)]) == 0
    err = capsys.readouterr().err
    warnings = [ln for ln in err.splitlines() if ln.startswith("warning:")]
    assert len(warnings) == 1 and "sweep.png not drawn (ValueError: 'yerr'" in warnings[0], err
    assert "Traceback" not in err and (out / "runs.csv").exists() and (out / "aggregate.json").exists()


@pytest.mark.slow
@pytest.mark.parametrize("runs, seed", [(1, 3), (2, 11), (3, 5), (7, 7)])
def test_random_small_sweeps_never_end_in_a_traceback(runs, seed, tmp_path, capsys):
    pytest.importorskip("matplotlib")
    out = tmp_path / "s"
    assert sweep.main(["--scenario", "line", "--runs", str(runs), "--seed", str(seed), "--workers", "1",
                       "--quiet", "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "Traceback" not in err and "not drawn" not in err, err
    assert (out / "sweep.png").exists() and len((out / "runs.csv").read_text().splitlines()) == runs + 1
