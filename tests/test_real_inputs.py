"""Issue 27, items 3-9: inputs real users give (strings for weights, perturbations after the
end, near and repeated goals, runs that cannot succeed, huge or special inputs, short
references, out-of-range options, an obstacle the route touches).  Each test failed before
its fix."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from in_process import main_in_process
from pushslider_cg import config as config_mod
from pushslider_cg.dynamics.params import MPCSettings, SliderParams

ROOT = Path(__file__).resolve().parents[1]


def _cli(*args, timeout=120):
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", *args], capture_output=True, text=True, timeout=timeout, env=env,
                          cwd=ROOT)


def _one_error_line(p, needle):
    assert p.returncode == 2, (p.returncode, p.stderr[-2000:])
    assert "Traceback" not in p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and needle in lines[0], p.stderr


# ---- 3: weights given as strings ------------------------------------------------------------
@pytest.mark.parametrize("kw", [{"R": "55"}, {"Q": "1234"}, {"Q_N": "1234"}])
def test_string_weights_are_refused_whole(kw):
    (name, value), = kw.items()
    with pytest.raises(ValueError, match=f"{name} must be a list of"):
        MPCSettings(**kw)


def test_string_weights_in_set_and_toml(tmp_path):
    with pytest.raises(ValueError, match=r"mpc\.R must be a list of 2"):
        config_mod.load(None, ['mpc.R="55"'])
    f = tmp_path / "r.toml"
    f.write_text('[mpc]\nQ = "1234"\n')
    with pytest.raises(ValueError, match=r"mpc\.Q must be a list of 4"):
        config_mod.load(f)


def test_malformed_set_value_names_the_key():
    with pytest.raises(ValueError) as e:
        config_mod.load(None, ["mpc.Q=[10,30,1,0"])
    msg = str(e.value)
    assert "mpc.Q" in msg and "not a valid TOML value" in msg and "could not convert" not in msg
    assert config_mod.parse_value("osqp") == "osqp"  # a bare word is still a string


# ---- 4: success only for what the run did ----------------------------------------------------
def _run(scenario, slider=None, mpc=None):
    from pushslider_cg.mpc.fom import FOMController
    from pushslider_cg.simulation.plant import Plant
    from pushslider_cg.simulation.simulate import run_closed_loop, summarize

    slider, mpc = slider or SliderParams(), mpc or MPCSettings(v_t_max=0.3)
    log = run_closed_loop(scenario, FOMController(slider, mpc), Plant(slider), 10)
    return summarize(log, scenario, "fom", "osqp")


def test_track_perturbation_never_applied_is_no_success():
    from pushslider_cg.simulation.scenarios import make_scenario
    from pushslider_cg.simulation.track import plan_before_run

    sc = make_scenario("track", reference="circle", duration=3.0, perturb_at_s=100.0)
    notes = plan_before_run(sc, SliderParams(), MPCSettings(v_t_max=0.3))
    assert any(n.startswith("warning: ") and "never applied" in n for n in notes)
    s = _run(sc)
    assert s["perturbation_applied"] is False and s["success"] is False
    assert any("never applied" in u for u in s["success_unmet"])


def test_goal_perturbation_never_applied_is_no_success():
    from pushslider_cg.simulation.scenarios import make_scenario

    s = _run(make_scenario("targets", targets=[[0.05, 0.0]], perturbation=[0, 0.005, 0, 0], perturb_at_s=50.0))
    assert s["goals_reached"] == 1 and s["perturbation_applied"] is False and s["success"] is False
    assert any("never applied" in u for u in s["success_unmet"])


def test_sweep_rows_say_whether_the_perturbation_was_applied():
    from pushslider_cg.sweeps.rows import ROW_FIELDS

    assert "perturbation_applied" in ROW_FIELDS


# ---- 5: near and repeated goals -------------------------------------------------------------
def test_near_goal_straight_ahead_is_no_loop():
    from pushslider_cg.planning.planner import plan_path

    mpc = MPCSettings(v_t_max=0.3)
    for d in (0.029, 0.031, 0.01):
        p = plan_path([0, 0, 0, 0], [[d, 0.0]], mpc=mpc)
        assert p.t_end == pytest.approx(d / 0.05, abs=0.05), (d, p.t_end)  # straight on, ~d / v


def test_repeated_goal_is_no_new_loop():
    from pushslider_cg.planning.planner import plan_path

    p = plan_path([0, 0, 0, 0], [[0.2, 0.0], [0.2, 0.0]], mpc=MPCSettings(v_t_max=0.3))
    assert p.goal_times[1] - p.goal_times[0] < 0.1 and p.t_end < 4.5
    p0 = plan_path([0, 0, 0, 0], [[0.0, 0.0]], mpc=MPCSettings(v_t_max=0.3))  # a goal already reached
    assert p0.t_end < 0.1


def test_far_goals_keep_the_full_run_in():
    from pushslider_cg.planning.planner import plan_path

    p = plan_path([0, 0, 0, 0], [[0.23, -0.11], [0.23, 0.11], [0.3, 0.08]], mpc=MPCSettings(v_t_max=0.3))
    assert p.segments[-1][0] == "S" and p.segments[-1][1] >= 0.03 - 1e-9


# ---- 6: runs that cannot succeed say so, before and after -----------------------------------
def test_warning_before_a_plan_longer_than_the_duration():
    from pushslider_cg.simulation.scenarios import make_scenario
    from pushslider_cg.simulation.track import plan_before_run

    slider = SliderParams(b=0.2)
    notes = plan_before_run(make_scenario("targets"), slider, MPCSettings(v_t_max=0.3))
    assert any(n.startswith("warning: ") and "longer than scenario.duration = 90 s" in n for n in notes), notes


def test_a_failed_goal_run_says_why():
    from pushslider_cg.run import format_summary
    from pushslider_cg.simulation.scenarios import make_scenario

    s = _run(make_scenario("targets", targets=[[0.3, 0.0]], duration=1.0))
    assert s["success"] is False and s["success_unmet"] and "goal 1 (0.3, 0) not reached" in s["success_unmet"][0]
    s.update(h_s=0.03, duration_s=1.0)
    assert any(line.split()[:3] == ["success", "False:", "goal"] for line in format_summary(s).splitlines())


# ---- 7: hangs: plans bounded by the run, special files refused --------------------------------
def test_track_plan_is_bounded_by_the_duration(tmp_path):
    from pushslider_cg.simulation.scenarios import make_scenario

    f = tmp_path / "long.csv"
    f.write_text("x,y\n" + "".join(f"{x:.3f},0\n" for x in np.linspace(0, 5, 101)))  # 5 m: 100 s
    sc = make_scenario("track", reference="file", path=str(f), duration=3.0)
    mpc = MPCSettings(v_t_max=0.3)
    sc.attach(SliderParams(), mpc)
    fr = sc.plan_now()
    assert fr.plan.t_end <= 3.0 + mpc.N * mpc.h + mpc.h


def test_a_reference_too_long_to_plan_is_refused():
    with pytest.raises(ValueError, match="planned at most before a run"):
        config_mod.load(None, ['scenario.reference="circle"', "scenario.speed=0.0001"], scenario="track")


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs")
@pytest.mark.parametrize("how", ["config", "path", "bench-json"])
def test_a_fifo_is_refused_not_read(tmp_path, how):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    args = {"config": ("pushslider_cg.run", "--config", str(fifo)),
            "path": ("pushslider_cg.run", "--scenario", "track", "--set", 'scenario.reference="file"',
                     "--set", f'scenario.path="{fifo}"'),
            "bench-json": ("pushslider_cg.bench", "--json", str(fifo))}[how]
    _one_error_line(_cli(*args, timeout=60), "named pipe (FIFO), not a regular file")


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="no /dev/zero")
def test_a_device_is_refused_not_read():
    from pushslider_cg.user_input import read_text_file

    with pytest.raises(ValueError, match="character device, not a regular file"):
        read_text_file("/dev/zero", "--config")


# ---- 8: no tracebacks: short references, blocks, options out of range -------------------------
@pytest.mark.parametrize("kw", [{"reference": "circle", "size": 0.03}, {"reference": "file"}])
def test_a_reference_of_two_seconds_or_less_is_refused(tmp_path, kw):
    from pushslider_cg.simulation.scenarios import make_scenario

    if kw["reference"] == "file":
        (tmp_path / "s.csv").write_text("x,y\n0,0\n0.1,0\n")
        kw = {**kw, "path": str(tmp_path / "s.csv")}
    with pytest.raises(ValueError, match="judged after the first 2 s"):
        make_scenario("track", **kw)


def test_track_rows_without_a_lag():
    from pushslider_cg.simulation.track import track_rows

    s = {"reference": "file", "reference_length_m": 0.1, "speed_m_s": 0.05, "reference_duration_s": 2.0, "laps": 1,
         "plan": {"max_deviation_from_reference_m": 0.0, "solve_ms": 1.0, "deviations": []},
         "error_vs_reference": {"rms_m": 1e-4, "max_m": 1e-4, "max_heading_deg": 0.1, "heading_against": "plan"},
         "error_vs_plan": {"rms_m": 1e-4, "max_m": 1e-4}, "judged_after_s": 2.0, "tolerance_m": 0.005,
         "time_lag_s": {"median_s": None, "max_abs_s": None}}
    assert not any(r[0] == "time lag" for r in track_rows(s))


def test_miqp_blocks_that_do_not_sum_to_the_horizon():
    with pytest.raises(ValueError, match="must sum to the horizon N = 35"):
        config_mod.load(None, ["miqp.blocks=[1,1]"], mode="miqp")


@pytest.mark.parametrize("args, needle", [
    (("--blocks", "1,1"), "--blocks: miqp.blocks must sum to the horizon N = 35"),
    (("--duration", "-1"), "--duration must be > 0"),
    (("--loop-N", "0"), "--loop-N must be >= 1"),
])
def test_compare_options_out_of_range(args, needle, capsys):
    from pushslider_cg import compare

    assert compare.main(list(args)) == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("args, needle", [
    (("pushslider_cg.bench", "--scenarios", "line", "--solvers", "osqp", "--reps", "1", "--ref-ticks", "0"),
     "--ref-ticks must be >= 1"),
    (("pushslider_cg.bench", "--scenarios", "line", "--solvers", "osqp", "--reps", "1", "--miqp-ticks", "0"),
     "--miqp-ticks must be >= 1"),
    (("pushslider_cg.bench_c", "--c-repeats", "0"), "--c-repeats must be >= 1"),
    (("pushslider_cg.bench_c", "--threads", "0"), "--threads must be >= 1"),
    (("pushslider_cg.bench_planner", "--seed", "-1"), "--seed must be >= 0"),
])
def test_bench_options_out_of_range(args, needle):
    # one real process per command (bench's is test_bench's and test_user_errors'); the other cases run
    # main() in-process: the same message without an interpreter start (~0.6 s) each
    if args[1] in ("--c-repeats", "--seed"):  # bench_c, bench_planner
        _one_error_line(_cli(*args, timeout=120), needle)
    else:
        _one_error_line(main_in_process(args[0].removeprefix("pushslider_cg."), *args[1:], cwd=ROOT), needle)


# ---- 9: one clearance rule for plans and runs -----------------------------------------------------
def test_a_route_that_touches_is_clear_and_no_collision():
    from pushslider_cg.planning.obstacles import clearance_summary, is_clear, is_collision

    assert bool(is_clear(0.0, 0.0)) and not bool(is_collision(0.0)) and bool(is_collision(-1e-9))
    sc = SimpleNamespace(obstacles=((0.2, 0.075, 0.03),), _slider=SliderParams(), margin=0.0)
    xs = np.column_stack([np.linspace(0, 0.4, 41), np.zeros(41), np.zeros(41), np.zeros(41)])
    out = clearance_summary(xs, sc)
    assert out["min_clearance_m"] == pytest.approx(0.0, abs=1e-12) and out["collided"] is False


def test_sweep_counts_collisions_by_the_same_rule():
    from pushslider_cg.sweeps import aggregate

    from pushslider_cg.sweeps.rows import ROW_FIELDS

    rows = [{**dict.fromkeys(ROW_FIELDS), "run": i, "success": False, "stop_code": "targets_reached",
             "min_clearance_mm": c} for i, c in enumerate((0.0, 1.5, -0.2))]
    assert aggregate.aggregate(rows, "targets", {})["collisions"] == 1  # the overlap, not the touch
