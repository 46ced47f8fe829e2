"""Arriving at goals in closed loop: targets and poses on the planned reference, replans,
the paper's reference, and the mistakes a user can make with goals."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from in_process import main_in_process
from pushslider_cg import config as config_mod
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.simulation.plant import Plant
from pushslider_cg.simulation.simulate import run_closed_loop, summarize


def _run(name, **kw):
    cfg = config_mod.RunConfig(scenario_name=name, scenario=kw).validate()
    sc = cfg.make_scenario()
    log = run_closed_loop(sc, FOMController(cfg.model_params(), cfg.mpc_settings()), Plant(cfg.plant_params()))
    return sc, log, summarize(log, sc, "fom", "osqp")


def _assert_arrived(s, tol=0.002, ang=None):
    assert s["success"] and not s["contact_lost"] and s["stop_code"] == "targets_reached", s["stop_reason"]
    for g in s["goals"]:
        assert g["reached"] and g["position_error_m"] < tol
        if ang is not None:
            assert g["angle_error_deg"] < ang
    fe = s["final_error"]
    assert fe["at_rest"] and fe["position_m"] < tol


@pytest.fixture(scope="module")
def paper_targets():
    return _run("targets")


def test_paper_targets_reached_at_2mm(paper_targets):
    sc, log, s = paper_targets
    _assert_arrived(s)
    assert s["targets_reached"] == 3 and s["goals_reached"] == 3
    # counted at the closest approach, not on entering the 2 mm circle
    assert all(g["position_error_m"] < 0.001 for g in s["goals"])
    # the pusher slows to rest at the end: the last input is the nominal's final partial step
    assert log.ticks[-1].u[0] < 0.1 * sc.velocity and log.ticks[-40].u[0] > 0.5 * sc.velocity
    # the driven path stays on the planned one (no replan was needed)
    assert s["replans"] == 0
    dev = np.array([d[1] for d in sc.deviations])
    assert dev.max() < 1e-3


@pytest.mark.slow
def test_poses_with_sharp_turns_reached_within_2mm_2deg():
    poses = [[0.3, 0.0, 120.0], [0.0, 0.2, -100.0], [0.25, 0.3, 45.0]]  # heading changes 120, 140, 145 deg
    sc, log, s = _run("poses", poses=poses)
    _assert_arrived(s, 0.002, 2.0)
    assert s["final_error"]["angle_deg"] < 2.0
    # the heading really turned through more than 90 deg between consecutive poses
    th = np.unwrap(np.array([k.x[2] for k in log.ticks]))
    assert np.ptp(th) > math.radians(180)


@pytest.mark.parametrize("goal, x0", [
    ([[0.06, 0.04]], (0.0, 0.0, 0.0, 0.0)),  # inside the turning circle (radius ~0.15 m)
    ([[-0.1, 0.02]], (0.0, 0.0, 0.0, 0.0)),  # behind the slider
])
def test_awkward_goals_are_reached(goal, x0):
    sc, log, s = _run("targets", targets=goal, x0=list(x0))
    _assert_arrived(s)


def test_a_big_push_replans_and_still_arrives():
    """A perturbation of 5 cm and 60 deg is more than tracking should absorb: the run replans
    from where the slider is, inside a tick, and says so.  (How long a replan takes is
    measured by the benchmark, not asserted here: the machine is shared.)"""
    sc, log, s = _run("targets", targets=[[0.2, 0.0], [0.3, 0.1]], perturbation=[0.0, 0.05, 60.0, 0.0],
                      perturb_at_s=2.0)
    _assert_arrived(s)
    assert s["replans"] >= 1 and "off the nominal" in s["replan_events"][0]["why"]
    assert s["replan_events"][0]["t_s"] == pytest.approx(2.0, abs=0.031)
    assert s["planning_ms"]["replan_max"] > 0 and isinstance(s["ticks_over_period"], int)


def test_paper_reference_unchanged(paper_targets):
    """reference = "paper": the straight-to-target nominal, goals counted on entering the 1 cm
    circle (the paper's rule); it switches at each target and gets there sooner but looser."""
    sc, log, s = _run("targets", reference="paper", tolerance=0.01)
    assert s["success"] and s["reference"] == "paper" and s["replans"] == 0
    assert all(0.005 < g["position_error_m"] < 0.01 for g in s["goals"])
    assert s["completion_time_s"] < paper_targets[2]["completion_time_s"]


def test_goal_summary_is_written_with_units():
    sc, log, s = _run("poses", poses=[[0.12, 0.0, 0.0]], duration=20)
    row = s["goals"][0]
    assert set(row) == {"goal", "reached", "t_s", "position_error_m", "angle_error_deg"}
    assert s["angle_tolerance_deg"] == 2.0 and s["tolerance_m"] == 0.002
    json.dumps(s)  # plain JSON


@pytest.mark.parametrize("args, needle", [
    (["--scenario", "poses", "--set", 'scenario.poses=[[0.1, 0.2, "north"]]'], "scenario.poses[0][2] must be a number"),
    (["--scenario", "poses", "--set", "scenario.poses=[]"], "scenario.poses must not be empty"),
    (["--scenario", "poses", "--set", "scenario.poses=[[0.1, 0.2]]"], "scenario.poses[0] must be [x, y, theta_deg]"),
    (["--scenario", "targets", "--set", "scenario.targets=[[0.1, nan]]"], "scenario.targets[0][1] must be finite"),
    (["--scenario", "targets", "--set", "scenario.tolerance=0"], "scenario.tolerance must be positive"),
    (["--scenario", "poses", "--set", "scenario.angle_tolerance_deg=-1"], "scenario.angle_tolerance_deg must be positive"),
    (["--scenario", "targets", "--set", "scenario.reference=straight"], "scenario.reference must be one of"),
    (["--scenario", "targets", "--set", "scenario.turn_fraction=1.2"], "scenario.turn_fraction must lie in (0, 1)"),
])
def test_bad_goals_on_the_command_line(args, needle, tmp_path, capsys):
    # run.main in-process: the exit code and stderr of `python -m` (whose wiring to the shell test_config
    # checks) without an interpreter start (~0.6 s) per case; an uncaught exception fails the test
    from pushslider_cg import run

    code = run.main([*args, "--out", str(tmp_path / "o"), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], err
    assert "Traceback" not in err and not (tmp_path / "o").exists()


def test_arrive_example_runs_and_arrives(tmp_path):
    """The documented Python example (docs/api.md) plans, tracks and comes to rest at the pose."""
    from pathlib import Path

    ex = Path(__file__).resolve().parent.parent / "examples" / "arrive_example.py"
    p = subprocess.run([sys.executable, str(ex)], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    last = p.stdout.strip().splitlines()[-1]
    mm, deg = float(last.split(": ")[1].split(" mm")[0]), float(last.split(" and ")[1].split(" deg")[0])
    assert mm < 2.0 and deg < 2.0, last


def test_sweep_draws_poses_with_headings_and_passes_the_reference():
    from pushslider_cg import sweep

    a = sweep.build_parser().parse_args(["--scenario", "poses", "--runs", "3", "--seed", "4", "--reference", "paper"])
    conds = sweep.make_conditions(a)
    assert all(len(c["targets"]) == 3 and all(len(g) == 3 and -180 <= g[2] <= 180 for g in c["targets"])
               for c in conds)
    assert len({json.dumps(c["targets"]) for c in conds}) == 3  # a fresh set per run
    base = {s: {} for s in config_mod.SECTIONS if s != "miqp"}
    base["scenario"]["reference"] = "paper"
    sc = sweep.run_config(base, "poses", conds[1], {}).make_scenario()
    np.testing.assert_allclose(np.array(sc.poses), np.array(conds[1]["targets"]), atol=1e-12)
    assert sc.reference == "paper"
    # the same seed gives the same goal sets whatever the reference
    b = sweep.build_parser().parse_args(["--scenario", "poses", "--runs", "3", "--seed", "4"])
    assert [c["targets"] for c in sweep.make_conditions(b)] == [c["targets"] for c in conds]


def test_sweep_reference_option_is_checked_before_any_run(tmp_path):
    p = subprocess.run([sys.executable, "-m", "pushslider_cg.sweep", "--scenario", "line", "--reference", "paper",
                        "--runs", "1", "--out", str(tmp_path / "s")], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "--reference applies to the scenarios" in p.stderr and "Traceback" not in p.stderr
    # the second mistake through sweep.main in-process: the same message without another interpreter start
    p = main_in_process("sweep", "--scenario", "targets", "--reference", "papr", "--runs", "1",
                        "--out", str(tmp_path / "s"))
    assert p.returncode == 2 and "scenario.reference must be one of" in p.stderr, p.stderr


def test_failure_story_names_the_goal_and_what_happened():
    from pushslider_cg.sweep import failure_story

    s = {"success": False, "stop_reason": "ran the full duration", "replans": 2,
         "goals": [{"goal": [0.2, 0.0], "reached": True}, {"goal": [0.3, 0.1], "reached": False}],
         "final_error": {"goal": 2, "position_m": 0.0031, "angle_deg": None}}
    assert failure_story(s) == ("goal 2 [0.3, 0.1] not reached (ran the full duration; ended 3.1 mm from goal 2; "
                                "2 replans)")
    assert failure_story({"success": True}) == ""


def _attached(name, **kw):
    cfg = config_mod.RunConfig(scenario_name=name, scenario=kw).validate()
    sc = cfg.make_scenario()
    sc.attach(cfg.model_params(), cfg.mpc_settings())
    sc.reset()
    sc.prepare(sc.initial_state())
    return sc, cfg.mpc_settings()


def test_a_stalled_slider_gets_a_new_plan():
    """The slider does not move (the MPC settled on u ~ 0): after STALL_S the scenario replans
    from where it is, and only then."""
    from pushslider_cg.simulation.scenarios import STALL_S

    sc, mpc = _attached("targets", targets=[[0.2, 0.0]])
    x = np.array([0.01, 0.012, 0.1, 0.015])  # 12 mm beside the path, contact off-centre: not far enough to replan
    n = int(round(STALL_S / mpc.h))
    for k in range(n):
        sc.nominal(k * mpc.h, x, mpc.N, mpc.h)
    assert sc.replans == []
    sc.nominal(n * mpc.h, x, mpc.N, mpc.h)
    assert len(sc.replans) == 1 and sc.replans[0][2].startswith("stalled")
    np.testing.assert_allclose(sc.plan.Xs[:3, 0], x[:3])  # the new plan starts at the slider


def test_last_goal_counts_when_the_slider_stops_just_short():
    """At rest a fraction of a millimetre before the end of the nominal, within the tolerance:
    the last goal is reached (the slider no longer closes in), though tau never reaches t_end."""
    sc, mpc = _attached("targets", targets=[[0.2, 0.0]])
    end = sc.plan.Xs[:, -1]
    x = end - np.array([0.0008, 0.0, 0.0, 0.0])  # 0.8 mm short, on the line
    sc.before_tick(0.0, sc.initial_state())  # the run's first tick, at the start
    assert not sc.done()
    sc.tracker.tau = sc.plan.t_end - 0.3  # it has tracked the nominal to near its end
    t = sc.plan.t_end
    for k in range(3):
        x_out, event = sc.before_tick(t + k * mpc.h, x)
        if sc.done():
            break
        sc.nominal(t + k * mpc.h, x, mpc.N, mpc.h)
    assert sc.done() and sc.goal_log[0][1] == pytest.approx(0.0008, abs=2e-5)
    assert not sc.tracker.at_end  # it counted without tau reaching the end
