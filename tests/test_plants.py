"""Which plant a run simulates ([plant] engine, limit_surface, support): settings, the factory,
the user's mistakes (one line, exit 2), and a MuJoCo closed loop."""
import json
import subprocess
import sys

import pytest

import pushslider_cg as ps
from pushslider_cg import config as config_mod
from pushslider_cg.simulation import plants
from pushslider_cg.simulation.limit_surface import ExactPlant
from pushslider_cg.simulation.plant import Plant


def test_factory_builds_the_plant_the_settings_name():
    params = ps.SliderParams(a=0.12, b=0.07)
    assert type(plants.make_plant(params)) is Plant
    exact = plants.make_plant(params, plants.PlantSettings(limit_surface="exact", support="corners"))
    assert isinstance(exact, ExactPlant) and exact.params == params
    if plants.mujoco_available():
        from pushslider_cg.simulation.mujoco_plant import MuJoCoPlant

        mj = plants.make_plant(params, plants.PlantSettings(engine="mujoco", support="corners", height=0.03))
        assert isinstance(mj, MuJoCoPlant) and mj.settings.support == "corners" and mj.settings.height == 0.03


@pytest.mark.parametrize("key, value, needle", [
    ("engine", "mujoc", "plant.engine must be one of ['quasistatic', 'mujoco'], got 'mujoc' (did you mean 'mujoco'?)"),
    ("support", "edges", "plant.support must be one of ['uniform', 'corners']"),
    ("limit_surface", "ellipse", "plant.limit_surface must be one of"),
    ("timestep", "0.05", "plant.timestep must be at most 0.01 s"),
    ("height", "-1", "plant.height must be positive"),
])
def test_bad_plant_settings_are_one_line_before_any_work(key, value, needle):
    r = subprocess.run([sys.executable, "-m", "pushslider_cg.run", "--set", f"plant.{key}={value}"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_missing_mujoco_is_one_line_naming_the_install(monkeypatch):
    monkeypatch.setattr(plants, "mujoco_available", lambda: False)
    with pytest.raises(ValueError) as e:
        config_mod.load(None, ["plant.engine=mujoco"])
    assert str(e.value) == "MuJoCo is not installed: pip install 'pushslider_cg[mujoco]'"
    from pushslider_cg import run

    assert run.main(["--set", "plant.engine=mujoco", "--quiet"]) == 2


def test_print_config_names_the_plant_and_reads_back(tmp_path):
    cfg = config_mod.load(None, ["plant.engine=mujoco", "plant.support=corners", "adapt.estimate_c=false"])
    f = tmp_path / "all.toml"
    f.write_text(cfg.to_toml())
    again = config_mod.load(f)
    assert again.plant_settings() == cfg.plant_settings() == plants.PlantSettings(engine="mujoco", support="corners")
    assert again.adapt_settings().estimate_c is False
    assert plants.PlantSettings(engine="mujoco", support="corners").label == "mujoco (corners)"


@pytest.mark.slow
def test_mujoco_line_from_the_command_line(tmp_path):
    pytest.importorskip("mujoco")
    out = tmp_path / "line"
    r = subprocess.run([sys.executable, "-m", "pushslider_cg.run", "--scenario", "line", "--quiet", "--no-plots",
                        "--set", "plant.engine=mujoco", "--set", "plant.support=corners", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["plant"] == "mujoco (corners)" and s["success"], s["success_unmet"]
    assert s["plant_step_ms"]["median"] > 0 and s["adapt"]["c_final_m"] > s["adapt"]["c_model_m"]
    assert "plant          mujoco (corners)" in r.stdout
