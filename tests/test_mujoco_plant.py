"""The MuJoCo plant: readback of the state, Coulomb friction, contact loss, settings.

Checked against independent facts (geometry placed by hand, Coulomb's law f = mu_g m g,
kinematics of a pusher moving away), not against the quasi-static model."""
import math
from collections import Counter

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from pushslider_cg.dynamics.params import SliderParams  # noqa: E402
from pushslider_cg.simulation import mujoco_plant as mp  # noqa: E402
from pushslider_cg.simulation.mujoco_plant import MuJoCoPlant, MuJoCoSettings  # noqa: E402


def run(plant, x, u, T, h=0.03):
    modes, r = Counter(), None
    for _ in range(int(round(T / h))):
        r = plant.step(x, u, h)
        modes.update(r.modes)
        x = r.x
        if r.left_face or r.diverged:
            break
    return x, modes, r


def test_p_y_readback_on_a_rotated_non_square_slider():
    params = SliderParams(a=0.12, b=0.07)
    plant = MuJoCoPlant(params)
    x0 = np.array([0.3, -0.2, 2.5, 0.013])
    plant.reset(x0)
    r = plant.step(x0, [0.0, 0.0], 0.03)
    assert not r.left_face and not r.diverged
    assert r.x[3] == pytest.approx(0.013, abs=5e-4)
    assert r.x[:2] == pytest.approx(x0[:2], abs=5e-4)
    assert r.x[2] == pytest.approx(2.5, abs=1e-2)
    # independent of the readback: the pusher's world position is where the geometry puts it
    th = 2.5
    c = np.array([0.3, -0.2])
    bx = -0.06 - plant.settings.pusher_radius
    expect = c + np.array([math.cos(th) * bx - math.sin(th) * 0.013, math.sin(th) * bx + math.cos(th) * 0.013])
    assert plant.data.xpos[plant._b_pusher][:2] == pytest.approx(expect, abs=5e-4)


def test_theta_is_continuous_against_the_callers_state():
    plant = MuJoCoPlant()
    x0 = np.array([0.0, 0.0, 2 * math.pi + 0.3, 0.0])  # one turn plus 0.3 rad
    r = plant.step(x0, [0.0, 0.0], 0.01)
    assert r.x[2] == pytest.approx(x0[2], abs=1e-2)


@pytest.mark.parametrize("support", ["uniform", "corners"])
def test_straight_central_push_sticks_and_the_force_is_coulombs(support):
    params = SliderParams()
    plant = MuJoCoPlant(params, MuJoCoSettings(support=support))
    x = np.zeros(4)
    forces, modes = [], Counter()
    for k in range(34):  # 1.02 s
        r = plant.step(x, [0.05, 0.0], 0.03)
        x = r.x
        modes.update(r.modes)
        assert not r.left_face and not r.diverged
        if k >= 10:
            forces.append(plant.last_mean_force.copy())
    assert x[0] == pytest.approx(0.05 * 1.02, abs=3e-3)  # moves with the pusher, along its heading
    assert abs(x[1]) < 1e-3 and abs(x[2]) < math.radians(0.5) and abs(x[3]) < 5e-4
    assert modes["stick"] > 0.8 * sum(modes.values())
    f = np.mean(forces, axis=0)
    assert f[0] == pytest.approx(params.mu_g * params.m * params.g, rel=0.10)  # Coulomb: mu_g m g
    assert abs(f[1]) < 0.05 * f[0]
    # the actuators' horizontal force agrees (an independent read-out of the same push)
    assert plant.data.actuator_force.reshape(2, 2).sum(axis=0)[0] > 0


def test_pulling_away_loses_contact_within_the_step():
    plant = MuJoCoPlant()
    x = np.zeros(4)
    x, _, _ = run(plant, x, [0.05, 0.0], 0.09)
    r = plant.step(x, [-0.05, 0.0], 0.1)
    assert r.left_face or r.modes.most_common(1)[0][0] == "separate"
    assert r.left_face
    assert r.modes["separate"] >= 5  # ~5 ms of no contact before it is declared lost
    # the run's stop reason says why (not "|p_y| > b/2", which it is not: the pusher is behind the face)
    assert abs(r.x[3]) < 0.5 * plant.params.b
    assert "off the face (gap_max" in r.why_left or "no contact for" in r.why_left, r.why_left


def test_a_large_tangential_velocity_runs_off_the_face():
    plant = MuJoCoPlant()
    x, modes, r = run(plant, np.zeros(4), [0.05, 0.3], 1.0)
    assert r.left_face
    assert abs(x[3]) > 0.5 * plant.params.b or modes["separate"] > 0
    assert (r.why_left == "") == (abs(x[3]) > 0.5 * plant.params.b), r.why_left  # past the end: no other reason
    assert modes["slide_up"] > modes["stick"]  # p_y grew: sliding up, the model's sign


def test_editing_the_state_replaces_the_bodies():
    plant = MuJoCoPlant()
    x, _, _ = run(plant, np.zeros(4), [0.05, 0.0], 0.09)
    x2 = x.copy()
    x2[1] += 0.01  # a perturbation by the caller
    r = plant.step(x2, [0.0, 0.0], 0.003)
    assert r.x[1] == pytest.approx(x2[1], abs=5e-4)


def test_step_time_is_reported():
    plant = MuJoCoPlant()
    plant.step(np.zeros(4), [0.05, 0.0], 0.03)
    assert plant.steps == 30 and plant.step_time_s > 0


def test_xdot_is_not_a_vector_field():
    with pytest.raises(NotImplementedError, match="MuJoCo"):
        MuJoCoPlant().xdot(np.zeros(4), [0.05, 0.0])


def test_bad_settings_name_the_field_and_the_choices():
    with pytest.raises(ValueError, match=r"support.*'edges'.*uniform, corners"):
        MuJoCoSettings(support="edges")
    with pytest.raises(ValueError, match="timestep"):
        MuJoCoSettings(timestep=-1)
    with pytest.raises(ValueError, match="pusher_height"):
        MuJoCoSettings(pusher_height=1.5)
    with pytest.raises(ValueError, match="solref_timeconst"):
        MuJoCoSettings(timestep=0.01, solref_timeconst=0.01)


def test_scene_is_valid_mjcf_for_both_supports():
    for support, ngeom in (("uniform", 2 + 25 + 1), ("corners", 2 + 1)):
        m = mujoco.MjModel.from_xml_string(mp.scene_xml(SliderParams(), MuJoCoSettings(support=support)))
        assert m.ngeom == ngeom
        assert m.body("slider").mass[0] == pytest.approx(1.05)


def test_missing_mujoco_gives_one_line_import_error(monkeypatch):
    monkeypatch.setattr(mp, "_mujoco", None)
    with pytest.raises(ImportError) as e:
        MuJoCoPlant()
    assert str(e.value) == "MuJoCo is not installed: pip install 'pushslider_cg[mujoco]'"
