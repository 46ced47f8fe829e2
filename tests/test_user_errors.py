"""Every mistake a new user makes, as they make it: one line, exit code 2, before any long work.

Covers output paths (run / sweep --out, compare / bench --json), config paths (folder,
binary, not UTF-8, unreadable), --print-config into a closed pipe, the --set key space
(what --print-config prints reads back; unknown keys suggest the closest known one), the
warnings before and after a run, the success rule in words, runs without matplotlib, the
progress output in logs, tick-count rounding and the default output folders.
"""
from __future__ import annotations

import io
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from pushslider_cg import config, run, user_input
from pushslider_cg.report.progress import ProgressBar
from in_process import main_in_process
from pushslider_cg.simulation.simulate import tick_count

REPO = Path(__file__).resolve().parent.parent
ROOT = hasattr(os, "geteuid") and os.geteuid() == 0  # root reads and writes everything


def cli(module: str, *args, cwd=None, code: str | None = None, timeout=120):
    """``python -m pushslider_cg.<module> args`` (or ``python -c code``) as a user runs it."""
    cmd = [sys.executable, "-c", code] if code else [sys.executable, "-m", f"pushslider_cg.{module}"]
    return subprocess.run([*cmd, *args], capture_output=True, text=True, cwd=cwd or REPO, timeout=timeout)


# The message checks run main_in_process (~0.6 s less each than an interpreter start, ~10 s in all);
# every command keeps one through a real process: run (test_unknown_key_from_the_command_line_has_no_traceback),
# sweep (test_sweep_out), compare (test_compare_json_...), bench (test_bench_json_...).
def one_line_error(p, *needles):
    """Exit 2, one line 'error: ...' on stderr naming every needle, no traceback, nothing on stdout."""
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr
    assert "Traceback" not in p.stderr and p.stdout == "", (p.stdout, p.stderr)
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


@pytest.fixture
def a_file(tmp_path):
    f = tmp_path / "existing.txt"
    f.write_text("not a folder\n")
    return f


# ---------------------------------------------------------------------------------------------
# output paths, checked before the run starts
# ---------------------------------------------------------------------------------------------
def test_run_out_that_cannot_be_created(tmp_path):
    one_line_error(main_in_process("run", "--out", "/proc/nope", "--quiet"), "--out", "'/proc/nope'",
                   "cannot create the folder")


def test_run_out_that_is_a_file(a_file):
    one_line_error(main_in_process("run", "--out", str(a_file), "--quiet"), "--out", repr(str(a_file)), "existing file")


def test_run_out_under_a_file(a_file):
    one_line_error(main_in_process("run", "--out", str(a_file / "sub"), "--quiet"), "--out", "cannot create the folder")


@pytest.mark.skipif(ROOT, reason="root may write into any folder")
def test_run_out_not_writable(tmp_path):
    d = tmp_path / "ro"
    d.mkdir()
    d.chmod(0o500)
    try:
        one_line_error(cli("run", "--out", str(d), "--quiet"), "not writable")
    finally:
        d.chmod(0o700)


def test_output_checks_in_process(tmp_path, a_file):
    """The shared helpers: a writable folder is created (and left without a probe file);
    a writable file path leaves no file behind; a folder is not a file."""
    d = user_input.check_output_dir(tmp_path / "a" / "b")
    assert d.is_dir() and list(d.iterdir()) == []
    f = user_input.check_output_file(tmp_path / "new" / "out.json")
    assert not f.exists() and f.parent.is_dir()
    assert user_input.check_output_file(a_file).read_text() == "not a folder\n"  # untouched
    with pytest.raises(ValueError, match="is a folder, not a file"):
        user_input.check_output_file(tmp_path, "--json")
    with pytest.raises(ValueError, match="is a file, not a folder"):
        user_input.check_output_file(a_file / "x.json", "--json")


def test_sweep_out(a_file):
    one_line_error(cli("sweep", "--runs", "1", "--workers", "1", "--out", "/proc/nope", "--quiet"),
                   "--out", "'/proc/nope'")
    one_line_error(main_in_process("sweep", "--runs", "1", "--workers", "1", "--out", str(a_file), "--quiet"),
                   "--out", "existing file")


def test_compare_json_is_checked_before_anything_runs(tmp_path):
    t0 = time.perf_counter()
    one_line_error(cli("compare", "--json", "/proc/nope/gap.json", "--quiet"), "--json", "'/proc/nope/gap.json'")
    one_line_error(main_in_process("compare", "--json", str(tmp_path), "--quiet"), "--json", "is a folder")
    assert time.perf_counter() - t0 < 30  # no closed loop, no Bonmin


def test_bench_json_is_checked_before_the_benchmark():
    t0 = time.perf_counter()
    one_line_error(cli("bench", "--json", "/proc/nope/b.json"), "--json", "'/proc/nope/b.json'",
                   "cannot create the folder '/proc/nope'")
    assert time.perf_counter() - t0 < 30  # the benchmark takes minutes


# ---------------------------------------------------------------------------------------------
# config paths
# ---------------------------------------------------------------------------------------------
def test_config_is_a_folder(tmp_path):
    one_line_error(main_in_process("run", "--config", str(tmp_path)), "--config", repr(str(tmp_path)), "is a folder")


def test_config_is_binary(tmp_path):
    f = tmp_path / "model.bin"
    f.write_bytes(bytes(range(256)) * 4)
    one_line_error(main_in_process("run", "--config", str(f)), repr(str(f)), "not a text file")


def test_config_is_not_utf8(tmp_path):
    f = tmp_path / "latin1.toml"
    f.write_bytes("[mpc]\n# r\xe9glage\nN = 20\n".encode("latin-1"))
    one_line_error(main_in_process("run", "--config", str(f)), repr(str(f)), "not UTF-8")


def test_config_missing(tmp_path):
    one_line_error(main_in_process("run", "--config", str(tmp_path / "none.toml")), "not found", "none.toml")


@pytest.mark.skipif(ROOT, reason="root reads unreadable files")
def test_config_unreadable_cli(tmp_path):
    f = tmp_path / "secret.toml"
    f.write_text("[mpc]\nN = 20\n")
    f.chmod(0)
    try:
        one_line_error(cli("run", "--config", str(f)), repr(str(f)), "permission denied")
    finally:
        f.chmod(0o600)


def test_config_unreadable(tmp_path, monkeypatch, capsys):
    f = tmp_path / "secret.toml"
    f.write_text("[mpc]\nN = 20\n")
    real = Path.read_bytes

    def denied(self):
        if self == f:
            raise PermissionError(13, "Permission denied", str(self))
        return real(self)

    monkeypatch.setattr(Path, "read_bytes", denied)
    assert run.main(["--config", str(f)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and repr(str(f)) in err and "cannot be read (permission denied)" in err


def test_config_section_typo_names_the_file(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text("[mcp]\nN = 20\n")
    one_line_error(main_in_process("run", "--config", str(f)), "unknown section 'mcp' (did you mean 'mpc'?)",
                   repr(str(f)))


# ---------------------------------------------------------------------------------------------
# --print-config
# ---------------------------------------------------------------------------------------------
def test_print_config_into_a_closed_pipe_exits_quietly():
    """``--print-config | head -0``: the reader is gone before anything is written."""
    p = subprocess.Popen([sys.executable, "-m", "pushslider_cg.run", "--print-config"], cwd=REPO,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()  # before the interpreter has even imported the package
    err = p.stderr.read().decode()
    assert p.wait(timeout=60) == 0 and err == "", err


def test_print_config_piped_to_head():
    p = subprocess.run(f"{sys.executable} -m pushslider_cg.run --print-config json | head -c 20", shell=True,
                       capture_output=True, text=True, cwd=REPO)
    assert p.stdout.startswith("{") and "Traceback" not in p.stderr and p.stderr == ""


@pytest.mark.parametrize("args", [[], ["--scenario", "targets"], ["--scenario", "poses"],
                                  ["--set", "plant.c=0.03", "--set", "model.mu_p=0.2", "--set", "plant.substeps=4",
                                   "--set", "disturbance.noise_std=[0,0.001,1,0]", "--solver", "clarabel"],
                                  ["--mode", "miqp", "--set", "miqp.time_limit_s=3"]])
def test_print_config_toml_reads_back_to_the_same_settings(args, tmp_path, capsys):
    if "poses" in args and "poses" not in config.SCENARIOS:
        pytest.skip("no poses scenario")
    assert run.main([*args, "--print-config"]) == 0
    toml = capsys.readouterr().out
    assert "c_overridden" not in toml  # a derived value, not a setting
    f = tmp_path / "all.toml"
    f.write_text(toml)
    assert run.main([*args, "--print-config", "json"]) == 0
    first = json.loads(capsys.readouterr().out)
    assert run.main(["--config", str(f), "--print-config", "json"]) == 0  # scenario and mode from the file
    assert json.loads(capsys.readouterr().out) == first


def test_every_printed_json_key_but_the_derived_one_is_accepted_by_set(capsys):
    assert run.main(["--print-config", "json", "--mode", "miqp"]) == 0
    printed = json.loads(capsys.readouterr().out)
    for sec, body in printed.items():
        for key, value in body.items():
            if key == "c_overridden" or value is None:
                continue
            config.load(None, [f"{sec}.{key}={json.dumps(value)}"], mode="miqp")  # no ValueError
    with pytest.raises(ValueError, match=r"\[plant\] unknown key 'c_overridden' \(printed for information"):
        config.load(None, ["plant.c_overridden=false"])


# ---------------------------------------------------------------------------------------------
# the --set key space: one format, a suggestion
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("args,needles", [
    (["--set", "mpc.Nn=3"], ["[mpc] unknown key 'Nn' (did you mean 'N'?); known keys: N, h,"]),
    (["--set", "model.substeps=3"], ["[model] unknown key 'substeps' (a key of [plant] only)"]),
    (["--set", "mpc.mu_p=0.2"], ["[mpc] unknown key 'mu_p' (a key of [plant] and [model])"]),
    (["--set", "plant.c_override=0.03"], ["[plant] unknown key 'c_override' (it is called c in a configuration)"]),
    (["--set", "physics.g=9.8"], ["--set 'physics.g=9.8': unknown section 'physics'", "known sections: run,"]),
    (["--set", "run.scenaro=line"], ["[run] unknown key 'scenaro' (did you mean 'scenario'?)"]),
    (["--set", "scenario.targets=[[0.2,0.1]]"], ["[scenario] unknown key 'targets' (a key of scenario 'targets'",
                                                 "for scenario 'line'"]),
    (["--set", "disturbance.noise=0.1"], ["[disturbance] unknown key 'noise' (did you mean 'noise_std'?)"]),
    (["--set", "miqp.time_limit=3"], ["[miqp] unknown key 'time_limit' (did you mean 'time_limit_s'?)"]),
    (["--scenario", "lnie"], ["unknown scenario 'lnie' (did you mean 'line'?); choose one of line,"]),
    (["--mode", "fmo"], ["unknown mode 'fmo' (did you mean 'fom'?); choose one of fom, miqp"]),
    (["--solver", "osq"], ["mpc.solver must be one of ['osqp', 'clarabel'], got 'osq' (did you mean 'osqp'?)"]),
])
def test_unknown_names_suggest_the_closest_known_one(args, needles, tmp_path, capsys):
    assert run.main([*args, "--quiet", "--no-plots", "--out", str(tmp_path / "o")]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and err.startswith("error: "), err
    for n in needles:
        assert n in err, (n, err)
    assert not (tmp_path / "o").exists()  # nothing was run, no folder made


def test_unknown_key_from_the_command_line_has_no_traceback(tmp_path):
    one_line_error(cli("run", "--set", "model.substeps=3", "--out", str(tmp_path / "o")),
                   "[model] unknown key 'substeps' (a key of [plant] only)")


def test_plant_and_model_take_the_same_slider_keys():
    cfg = config.load(None, ["plant.substeps=3", "plant.c=0.03", "model.c=0.031", "model.mu_p=0.2"])
    assert cfg.plant_substeps() == 3 and cfg.plant_params().c == 0.03 and cfg.model_params().c == 0.031


def test_python_api_messages_have_the_same_format():
    from pushslider_cg import DisturbanceSettings, MPCSettings, SliderParams, make_scenario
    from pushslider_cg.dynamics.params import settings_from_dict

    for make, needle in [
        (lambda: SliderParams.from_dict({"mu": 1}, "plant"), "[plant] unknown key 'mu' (did you mean 'mu_p'?)"),
        (lambda: settings_from_dict(MPCSettings, {"epsilom": 1}, "mpc"), "[mpc] unknown key 'epsilom' (did you mean 'epsilon'?)"),
        (lambda: DisturbanceSettings.from_dict({"seeed": 1}), "[disturbance] unknown key 'seeed' (did you mean 'seed'?)"),
        (lambda: make_scenario("line", duraton=3), "[scenario] unknown key 'duraton' (did you mean 'duration'?)"),
        (lambda: make_scenario("lin"), "unknown scenario 'lin' (did you mean 'line'?)"),
    ]:
        with pytest.raises(ValueError) as e:
            make()
        assert needle in str(e.value), str(e.value)


# ---------------------------------------------------------------------------------------------
# the other commands' options
# ---------------------------------------------------------------------------------------------
def test_bench_unknown_solver_lists_the_valid_ones():
    one_line_error(main_in_process("bench", "--solvers", "foo,osq"),
                   "unknown solvers 'foo', 'osq' (did you mean 'osqp'?)",
                   "known solvers: osqp, osqp-adapt, osqp-tight, osqp-loose, osqp-raw, clarabel, c, hpipm-c, miqp")


def test_bench_help_shows_the_defaults():
    p = main_in_process("bench", "--help")
    assert p.returncode == 0 and "(default: line,targets)" in p.stdout and "(default: 35)" in p.stdout


def test_sweep_accepts_no_plots_and_the_old_no_plot():
    from pushslider_cg import sweep

    assert sweep.build_parser().parse_args(["--no-plots"]).no_plot
    assert sweep.build_parser().parse_args(["--no-plot"]).no_plot
    assert run.build_parser().parse_args(["--no-plot"]).no_plots


def test_package_main_lists_the_commands():
    p = cli("", code="import runpy, sys; sys.argv = ['x']; runpy.run_module('pushslider_cg', run_name='__main__')")
    assert p.returncode == 0, p.stderr
    for name in ("run", "sweep", "compare", "bench", "build"):
        assert f"python -m pushslider_cg.{name}" in p.stdout
    p = subprocess.run([sys.executable, "-m", "pushslider_cg", "rnu"], capture_output=True, text=True, cwd=REPO)
    one_line_error(p, "unknown command 'rnu' (did you mean 'run'?)")


# ---------------------------------------------------------------------------------------------
# warnings before and after a run
# ---------------------------------------------------------------------------------------------
def test_long_run_warning_text():
    w = run.long_run_warning(tick_count(6.0, 1e-5), 1e-5, 6.0)
    assert w.startswith("600,000 ticks (duration 6 s / h = 1e-05 s)") and "min" in w
    assert run.long_run_warning(200, 0.03, 6.0) is None and run.long_run_warning(20_000, 0.0003, 6.0) is None


def test_long_run_is_announced_before_it_starts(monkeypatch, capsys, tmp_path):
    """``--set mpc.h=1e-5``: the warning is on stderr when the closed loop is entered."""
    from pushslider_cg.simulation import simulate

    class Started(Exception):
        pass

    def fake_loop(*a, **k):
        raise Started(capsys.readouterr().err)

    monkeypatch.setattr(simulate, "run_closed_loop", fake_loop)
    with pytest.raises(Started) as e:
        run.main(["--set", "mpc.h=1e-5", "--quiet", "--out", str(tmp_path / "o")])
    lines = str(e.value).splitlines()
    assert lines[0] == ("warning: 600,000 ticks (duration 6 s / h = 1e-05 s): this run takes at least ~10 min at "
                        "~1 ms per tick; Ctrl-C stops it"), lines


def test_slow_tick_warning_text():
    s = {"tick_ms": {"median": 1.5}, "h_s": 0.001}
    assert run.slow_tick_warning(s) == ("median tick 1.5 ms exceeds the period h = 1 ms: this controller could "
                                        "not run in real time at this h")
    assert run.slow_tick_warning({"tick_ms": {"median": 1.5}, "h_s": 0.03}) is None


def test_a_period_shorter_than_the_tick_warns_at_the_end(tmp_path):
    # h = 0.2 ms: no Python FOM tick is that fast (README: ~0.8 ms at best)
    p = main_in_process("run", "--set", "mpc.h=0.0002", "--set", "scenario.duration=0.01", "--no-plots", "--quiet",
            "--out", str(tmp_path / "o"))
    assert p.returncode == 0, p.stderr
    last = p.stderr.strip().splitlines()[-1]
    assert last.startswith("warning: median tick ") and "exceeds the period h = 0.2 ms" in last, p.stderr


# ---------------------------------------------------------------------------------------------
# the success rule; a run without its perturbation; tick rounding
# ---------------------------------------------------------------------------------------------
def test_a_run_whose_perturbation_never_happened_says_so(tmp_path):
    out = tmp_path / "short"
    # 1 s at 5 cm/s: the slider never reaches x = 0.075 m, where the perturbation would be
    p = main_in_process("run", "--set", "scenario.duration=1.0", "--no-plots", "--quiet", "--out", str(out))
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["perturbed_at_s"] is None and s["success"] is False
    assert s["success_unmet"] == ["the perturbation never happened (the slider never reached x = 0.075 m)"]
    assert "final error is |y| < 1 mm and |theta| < 1 deg" in s["success_rule"]
    assert "no perturbation happened" in p.stdout and "not settled" not in p.stdout
    assert "success rule" in p.stdout and "|y| < 2 mm" in p.stdout


def test_tick_count_covers_the_duration():
    assert tick_count(6.0, 0.03) == 200  # 6.0 / 0.03 = 200.00000000000003 in floating point
    assert tick_count(60.0, 0.03) == 2000
    assert tick_count(5.0, 0.03) == 167  # 5.01 s simulated
    assert tick_count(4.99, 0.03) == 167  # rounding would give 166 = 4.98 s, short of the duration
    assert tick_count(0.09, 0.03) == 3 and tick_count(0.03, 0.03) == 1
    for d, h in [(5.0, 0.03), (4.99, 0.03), (1.0, 0.007), (6.0, 1e-3)]:
        n = tick_count(d, h)
        assert n * h >= d - 1e-9 * d and (n - 1) * h < d


def test_rounded_duration_is_printed_as_simulated(tmp_path):
    out = tmp_path / "r"
    p = main_in_process("run", "--set", "scenario.duration=0.1", "--no-plots", "--quiet", "--out", str(out))
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["ticks"] == 4 and abs(s["time_s"] - 0.12) < 1e-12 and s["duration_s"] == 0.1
    assert "0.12 s, 4 ticks of 30 ms (duration 0.1 s rounded up to whole periods)" in p.stdout


def test_default_output_folders_name_the_solver():
    assert run.default_out(config.load(None)) == Path("runs/line-fom-osqp")
    assert run.default_out(config.load(None, solver="clarabel")) == Path("runs/line-fom-clarabel")
    assert run.default_out(config.load(None, scenario="targets")) == Path("runs/targets-fom-osqp")


def test_sweep_default_folder_names_the_solver(tmp_path):
    p = cli("sweep", "--runs", "1", "--workers", "1", "--quiet", "--no-plots", "--solver", "clarabel",
            "--set", "scenario.duration=0.3", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "runs" / "sweep-line-clarabel" / "runs.csv").exists()


# ---------------------------------------------------------------------------------------------
# without matplotlib
# ---------------------------------------------------------------------------------------------
NO_MPL = "import sys; sys.modules['matplotlib'] = None; from pushslider_cg import {mod}; sys.exit({mod}.main(sys.argv[1:]))"


def test_run_without_matplotlib_writes_the_rest_and_says_how_to_get_plots(tmp_path):
    out = tmp_path / "o"
    p = cli("", "--set", "scenario.duration=0.3", "--quiet", "--out", str(out), code=NO_MPL.format(mod="run"))
    assert p.returncode == 0, p.stderr
    assert sorted(f.name for f in out.iterdir()) == ["summary.json", "trajectory.csv"]
    hints = [ln for ln in p.stderr.splitlines() if "pip install 'pushslider_cg[plot]'" in ln]
    assert len(hints) == 1 and "Traceback" not in p.stderr, p.stderr
    assert "wrote summary.json, trajectory.csv to" in p.stdout
    # --no-plots: nothing to say
    p = cli("", "--set", "scenario.duration=0.3", "--quiet", "--no-plots", "--out", str(out), "--overwrite",
            code=NO_MPL.format(mod="run"))  # the same folder again: runs never overwrite unless asked
    assert p.returncode == 0 and "pushslider_cg[plot]" not in p.stderr


def test_sweep_without_matplotlib(tmp_path):
    out = tmp_path / "s"
    p = cli("", "--runs", "2", "--workers", "1", "--quiet", "--set", "scenario.duration=0.3", "--out", str(out),
            code=NO_MPL.format(mod="sweep"))
    assert p.returncode == 0, p.stderr
    assert (out / "runs.csv").exists() and (out / "aggregate.json").exists() and not (out / "sweep.png").exists()
    assert sum("pip install 'pushslider_cg[plot]'" in ln for ln in p.stderr.splitlines()) == 1
    assert "Traceback" not in p.stderr


def test_compare_needs_no_matplotlib():
    p = cli("", code="import sys; sys.modules['matplotlib'] = None; import pushslider_cg.compare, pushslider_cg.miqp; "
                     "print('ok')")
    assert p.returncode == 0 and p.stdout.strip() == "ok", p.stderr


# ---------------------------------------------------------------------------------------------
# progress output
# ---------------------------------------------------------------------------------------------
def test_progress_into_a_log_has_no_carriage_returns():
    buf = io.StringIO()  # not a terminal
    bar = ProgressBar("run", stream=buf)
    for k in range(1, 201):
        bar.draw(k, 200, f"{100 * k / 200:5.1f}%")
    bar.close()
    text = buf.getvalue()
    assert "\r" not in text
    lines = text.splitlines()
    assert 10 <= len(lines) <= 12 and lines[-1].endswith("100.0%"), lines  # one per tenth


def test_progress_closes_where_an_early_run_stopped():
    for tty in (True, False):
        buf = io.StringIO()
        bar = ProgressBar("run", stream=buf, tty=tty, every_s=1e9)  # only the first frame is drawn in time
        for k in range(1, 41):
            bar.draw(k, 200, f"{100 * k / 200:5.1f}%")
        bar.close("ended at t = 1.20 s: contact left the face")
        last = buf.getvalue().rstrip("\n").split("\r")[-1].splitlines()[-1]
        assert last.endswith("20.0%  -- ended at t = 1.20 s: contact left the face"), (tty, buf.getvalue())
        assert last.count("#") == 6  # 20 % of the 30-character bar


def test_run_log_output_is_plain_lines(tmp_path):
    p = main_in_process("run", "--set", "scenario.duration=0.6", "--no-plots", "--out", str(tmp_path / "o"))
    assert p.returncode == 0 and "\r" not in p.stderr and "100.0%" in p.stderr, p.stderr


# ---------------------------------------------------------------------------------------------
# the success rule and the period, drawn
# ---------------------------------------------------------------------------------------------
def _short_line_run():
    from pushslider_cg import FOMController, MPCSettings, Plant, make_scenario, run_closed_loop, summarize

    sc = make_scenario("line", duration=0.6, perturb_at_x=0.0)
    log = run_closed_loop(sc, FOMController(settings=MPCSettings(N=10)), Plant())
    s = summarize(log, sc, "fom", "osqp")
    s["h_s"] = 0.03
    return log, s, sc


def test_errors_figure_draws_the_success_band_beside_the_settle_band():
    pytest.importorskip("matplotlib")
    from pushslider_cg import SliderParams
    from pushslider_cg.report import plots

    log, s, sc = _short_line_run()
    fig = plots._errors_figure(plots._Run.from_log(log, s), s, sc, SliderParams())
    ax_y, ax_th = fig.axes[0], fig.axes[1]

    def data_spans(ax):
        """(low, high) in data units of each axhspan (a Rectangle, or a Polygon in older matplotlib)."""
        out = set()
        for p in ax.patches:
            if hasattr(p, "get_height"):
                lo, hi = p.get_y(), p.get_y() + p.get_height()
            else:
                ys = np.asarray(p.get_xy())[:, 1]
                lo, hi = ys.min(), ys.max()
            out.add((round(float(lo), 9), round(float(hi), 9)))
        return out

    assert {(-2.0, 2.0), (-1.0, 1.0)} <= data_spans(ax_y), data_spans(ax_y)
    assert {(-2.0, 2.0), (-1.0, 1.0)} <= data_spans(ax_th), data_spans(ax_th)
    labels = [t.get_text() for t in ax_y.get_legend().get_texts()]
    assert any(t.startswith("success band ±1 mm") for t in labels) and any("final error" in t for t in labels)


def test_timing_figure_labels_the_period_on_its_axis():
    pytest.importorskip("matplotlib")
    from pushslider_cg.report import plots

    log, s, _ = _short_line_run()
    fig = plots._timing_figure(plots._Run.from_log(log, s), log, s)
    ax = fig.axes[0]
    fig.canvas.draw()
    ticks = {round(v, 9): t.get_text() for v, t in zip(ax.get_yticks(), ax.get_yticklabels())}
    assert ticks.get(30.0) == "h = 30", ticks
