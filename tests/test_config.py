"""Invalid input at every entry point: the command (--set and --config FILE) and the Python API.

Each class of bad input gives one message naming the field and the value, exit code 2
from the command, and no traceback.
"""
import subprocess
import sys
from pathlib import Path

import pytest

from pushslider_cg import config, run
from pushslider_cg.simulation import scenarios
from pushslider_cg.simulation.disturbances import DisturbanceSettings
from pushslider_cg.dynamics.params import MPCSettings, SliderParams

REPO = Path(__file__).resolve().parent.parent

# (class of bad input, --set arguments, the same as a TOML file, text the message must contain)
CASES = [
    ("unknown key [mpc]", ["mpc.frobnicate=1"], "[mpc]\nfrobnicate = 1\n", "[mpc] unknown key 'frobnicate'"),
    ("unknown key [plant]", ["plant.mu=0.3"], "[plant]\nmu = 0.3\n", "[plant] unknown key 'mu' (did you mean 'mu_p'?)"),
    ("unknown key [scenario]", ["scenario.tolerance=0.01"], "[scenario]\ntolerance = 0.01\n",
     "[scenario] unknown key 'tolerance' (a key of scenario 'targets'"),
    ("unknown key [disturbance]", ["disturbance.noise=0.1"], "[disturbance]\nnoise = 0.1\n",
     "[disturbance] unknown key 'noise'"),
    ("unknown section", ["physics.g=9.8"], "[physics]\ng = 9.8\n", "unknown section"),
    ("wrong type: horizon", ["mpc.N=2.5"], "[mpc]\nN = 2.5\n", "N (horizon) must be an integer >= 1, got 2.5"),
    ("wrong type: number", ["plant.mu_p=abc"], '[plant]\nmu_p = "abc"\n', "plant.mu_p must be a number, got 'abc'"),
    ("wrong type: vector", ["scenario.perturbation=5"], "[scenario]\nperturbation = 5\n",
     "scenario.perturbation must be a list of 4 numbers, got 5"),
    ("wrong type: weights", ["mpc.Q=[1,2,3]"], "[mpc]\nQ = [1, 2, 3]\n", "Q must have 4 diagonal weights, got 3"),
    ("wrong type: substeps", ["plant.substeps=2.5"], "[plant]\nsubsteps = 2.5\n",
     "plant.substeps must be an integer >= 1, got 2.5"),
    ("wrong type: delay", ["disturbance.delay_ticks=1.5"], "[disturbance]\ndelay_ticks = 1.5\n",
     "disturbance.delay_ticks must be an integer >= 0, got 1.5"),
    ("non-positive physical value", ["plant.mu_p=-0.3"], "[plant]\nmu_p = -0.3\n", "plant.mu_p must be >= 0 (0: a frictionless contact), got -0.3"),
    ("zero physical value", ["model.c=0"], "[model]\nc = 0\n", "model.c must be positive, got 0"),
    ("NaN physical value", ["model.a=nan"], "[model]\na = nan\n", "model.a must be finite, got nan"),
    ("non-positive speed", ["scenario.velocity=0"], "[scenario]\nvelocity = 0\n",
     "scenario.velocity must be positive, got 0"),
    ("negative noise", ["disturbance.noise_std=[0,-0.001,0,0]"], "[disturbance]\nnoise_std = [0, -0.001, 0, 0]\n",
     "disturbance.noise_std[1] must be >= 0, got -0.001"),
    ("NaN push rate", ["disturbance.pushes_rate_hz=nan"], "[disturbance]\npushes_rate_hz = nan\n",
     "disturbance.pushes_rate_hz must be finite, got nan"),
    ("horizon < 1", ["mpc.N=0"], "[mpc]\nN = 0\n", "mpc.N (horizon) must be an integer >= 1, got 0"),
    ("h <= 0", ["mpc.h=0"], "[mpc]\nh = 0\n", "mpc.h must be positive, got 0"),
    ("h negative", ["mpc.h=-0.03"], "[mpc]\nh = -0.03\n", "mpc.h must be positive, got -0.03"),
    ("bounds lower > upper", ["mpc.v_n_min=0.2"], "[mpc]\nv_n_min = 0.2\n",
     "v_n_min (0.2) must not exceed v_n_max (0.1)"),
    ("nominal speed outside the bounds", ["scenario.velocity=0.2"], "[scenario]\nvelocity = 0.2\n",
     "scenario.velocity (0.2 m/s) must lie within the input bounds [mpc.v_n_min, mpc.v_n_max] = [0.0, 0.1]"),
    ("p_y bound beyond the face", ["mpc.p_y_max=0.05"], "[mpc]\np_y_max = 0.05\n",
     "mpc.p_y_max (0.05 m) lies beyond the face: it must be <= model.b / 2 = 0.045 m"),
    ("p_y bound beyond a narrower face", ["model.b=0.04"], "[model]\nb = 0.04\n",
     "mpc.p_y_max (0.0225 m) lies beyond the face: it must be <= model.b / 2 = 0.02 m"),
    ("initial contact beyond the face", ["scenario.x0=[0,0,0,0.05]"], "[scenario]\nx0 = [0, 0, 0, 0.05]\n",
     "scenario.x0[3] (p_y = 0.05 m) lies beyond the face"),
    ("target not finite", ["scenario.targets=[[0.2,inf]]"], "[scenario]\ntargets = [[0.2, inf]]\n",
     "scenario.targets[0][1] must be finite, got inf"),
    ("target NaN", ["scenario.targets=[[nan,0.1]]"], "[scenario]\ntargets = [[nan, 0.1]]\n",
     "scenario.targets[0][0] must be finite, got nan"),
    ("perturbation not finite", ["scenario.perturbation=[0,inf,0,0]"], "[scenario]\nperturbation = [0, inf, 0, 0]\n",
     "scenario.perturbation[1] must be finite, got inf"),
    ("unknown solver", ["mpc.solver=gurobi"], '[mpc]\nsolver = "gurobi"\n', "solver must be one of ['osqp', 'clarabel'], got 'gurobi'"),
    ("unknown scenario", ["run.scenario=circle"], '[run]\nscenario = "circle"\n', "unknown scenario 'circle'"),
    ("duration shorter than a period", ["scenario.duration=0.01"], "[scenario]\nduration = 0.01\n",
     "scenario.duration (0.01 s) must be at least one control period mpc.h = 0.03 s"),
]
TARGETS = {"target not finite", "target NaN"}  # cases of the targets scenario
IDS = [c[0] for c in CASES]


def _scenario_args(name):
    return ["--scenario", "targets"] if name in TARGETS else []


def _command_line_args(name, sets, tmp_path):
    return [a for s in sets for a in ("--set", s)] + _scenario_args(name) + [
        "--no-plots", "--quiet", "--out", str(tmp_path / "out")]


# Every case runs run.main in-process: the checks are those on the process (exit code 2, one
# "error: " line, nothing on stdout, no output folder), and an uncaught exception fails the test as a
# traceback would; the subprocess below checks, for one case, that `python -m` hands main's 2 to the
# shell. One interpreter start per case (31 of them) took ~25 s of the default run.
@pytest.mark.parametrize("name,sets,toml,needle", CASES, ids=IDS)
def test_bad_setting_on_the_command_line_exits_2_with_one_message(name, sets, toml, needle, tmp_path, capsys,
                                                                   monkeypatch):
    monkeypatch.chdir(REPO)
    assert run.main(_command_line_args(name, sets, tmp_path)) == 2
    p = capsys.readouterr()
    assert needle in p.err, p.err
    assert "Traceback" not in p.err and p.out == ""
    assert len(p.err.strip().splitlines()) == 1 and p.err.startswith("error: ")
    assert not (tmp_path / "out").exists()  # nothing was run


def test_bad_setting_through_python_m_exits_2_with_one_line_and_no_traceback(tmp_path):
    name, sets, _, needle = CASES[0]
    p = subprocess.run([sys.executable, "-m", "pushslider_cg.run", *_command_line_args(name, sets, tmp_path)],
                       capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert needle in p.stderr and "Traceback" not in p.stderr and p.stdout == ""
    assert len(p.stderr.strip().splitlines()) == 1 and p.stderr.startswith("error: ")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("name,sets,toml,needle", CASES, ids=IDS)
def test_bad_setting_in_a_toml_file_exits_2_with_one_message(name, sets, toml, needle, tmp_path, capsys):
    f = tmp_path / "bad.toml"
    f.write_text(toml)
    assert run.main(["--config", str(f), "--no-plots", "--quiet", *_scenario_args(name)]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1, err


def test_malformed_toml_and_missing_file(tmp_path, capsys):
    f = tmp_path / "broken.toml"
    f.write_text("[mpc\nN = 3\n")
    assert run.main(["--config", str(f)]) == 2
    assert f"config file {str(f)!r}" in capsys.readouterr().err
    assert run.main(["--config", str(tmp_path / "none.toml")]) == 2
    assert "not found" in capsys.readouterr().err
    f.write_text("scenario = 3\n")
    assert run.main(["--config", str(f)]) == 2
    assert "scenario must be a section [scenario], got 3" in capsys.readouterr().err


def test_bad_set_syntax_and_unknown_mode(capsys):
    assert run.main(["--set", "mpcN=3"]) == 2
    assert "--set expects SECTION.KEY=VALUE, got 'mpcN=3'" in capsys.readouterr().err
    assert run.main(["--mode", "pid"]) == 2
    assert "unknown mode 'pid'" in capsys.readouterr().err


def test_disturbance_section_is_resolved_and_printed(capsys):
    assert run.main(["--set", "disturbance.noise_std=[0,0.001,1,0]", "--set", "disturbance.delay_ticks=2",
                     "--print-config", "json"]) == 0
    import json

    d = json.loads(capsys.readouterr().out)["disturbance"]
    assert d == {"noise_std": [0.0, 0.001, 1.0, 0.0], "delay_ticks": 2, "pushes_rate_hz": 0.0,
                 "push_max": [0.0, 0.005, 5.0, 0.0], "seed": 0}


# ---- the Python API: the same classes, the same messages --------------------------------
@pytest.mark.parametrize("make,needle", [
    (lambda: SliderParams(mu_p=-0.1), "mu_p must be >= 0 (0: a frictionless contact), got -0.1"),
    (lambda: SliderParams(mu_g=0), "mu_g must be positive, got 0"),
    (lambda: SliderParams(b=float("nan")), "b must be finite, got nan"),
    (lambda: SliderParams(m="1"), "m must be a number, got '1'"),
    (lambda: SliderParams.from_dict({"mu": 1}), "unknown key 'mu' (did you mean 'mu_p'?)"),
    (lambda: MPCSettings(N=0), "N (horizon) must be an integer >= 1, got 0"),
    (lambda: MPCSettings(N=True), "N (horizon) must be an integer >= 1, got True"),
    (lambda: MPCSettings(h=-1), "h must be positive, got -1"),
    (lambda: MPCSettings(v_n_min=0.2, v_n_max=0.1), "v_n_min (0.2) must not exceed v_n_max (0.1)"),
    (lambda: MPCSettings(solver="gurobi"), "solver must be one of"),
    (lambda: scenarios.make_scenario("circle"), "unknown scenario 'circle'"),
    (lambda: scenarios.make_scenario("line", speed=1), "[scenario] unknown key 'speed'"),
    (lambda: scenarios.make_scenario("targets", targets=[[0.1, float("inf")]]), "targets[0][1] must be finite"),
    (lambda: scenarios.make_scenario("targets", targets=[]), "scenario.targets must not be empty"),
    (lambda: scenarios.make_scenario("targets", targets=5), "scenario.targets must be a list of [x, y], got 5"),
    (lambda: scenarios.make_scenario("targets", perturb_at_s=-1), "perturb_at_s must be >= 0, got -1"),
    (lambda: scenarios.make_scenario("line", x0=[0, 0, 0]), "scenario.x0 must have 4 entries, got 3"),
    (lambda: DisturbanceSettings(noise_std=[0, 0, -1, 0]), "noise_std[2] must be >= 0, got -1"),
    (lambda: DisturbanceSettings(delay_ticks=-1), "delay_ticks must be an integer >= 0, got -1"),
    (lambda: DisturbanceSettings(seed=1.5), "seed must be an integer >= 0, got 1.5"),
    (lambda: DisturbanceSettings(pushes_rate_hz=1, push_max=[0, 0, 0, 0]), "push_max must not be all zero"),
    (lambda: DisturbanceSettings.from_dict({"delay": 1}), "[disturbance] unknown key 'delay'"),
    (lambda: config.RunConfig(mpc={"p_y_max": 0.05}).validate(), "mpc.p_y_max (0.05 m) lies beyond the face"),
    (lambda: config.RunConfig(scenario_name="circle").validate(), "unknown scenario 'circle'"),
    (lambda: config.RunConfig(plant={"substeps": 0}).validate(), "plant.substeps must be an integer >= 1, got 0"),
])
def test_python_api_rejects_bad_input_naming_the_field(make, needle):
    with pytest.raises(ValueError) as e:
        make()
    assert needle in str(e.value)


def test_controller_rejects_a_p_y_bound_beyond_the_face():
    from pushslider_cg.mpc.fom import FOMController

    with pytest.raises(ValueError, match=r"mpc.p_y_max \(0.03 m\) lies beyond the face"):
        FOMController(SliderParams(b=0.05), MPCSettings(p_y_max=0.03))
