"""The hybrid plant: the model's hybrid equations, integrated with RK4 sub-steps."""
import numpy as np
import pytest

from pushslider_cg.simulation import plant
from pushslider_cg.dynamics.params import SliderParams


def test_xdot_is_the_models_hybrid_dynamics(sx, slider):
    rng = np.random.default_rng(3)
    seen = set()
    for _ in range(300):
        x = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3), rng.uniform(-0.04, 0.04)])
        u = np.array([rng.uniform(-0.02, 0.1), rng.uniform(-0.1, 0.1)])
        xd, mode = plant.xdot(x, u)
        ref, code = sx["pscg_hybrid"](x, u, slider.vector())
        assert xd.shape == (4,)
        assert np.allclose(xd, np.array(ref).ravel(), atol=1e-13)
        assert mode == {0: "separate", 1: "stick", 2: "slide_up", 3: "slide_down"}[int(code)]
        seen.add(mode)
    assert seen == {"separate", "stick", "slide_up", "slide_down"}


def test_separation_leaves_the_slider_still():
    xd, mode = plant.xdot([0.1, 0.2, 0.3, 0.01], [-0.05, 0.02])
    assert mode == "separate"
    assert np.allclose(xd[:3], 0) and xd[3] == pytest.approx(0.02)


def test_rk4_converges_at_fourth_order():
    x0, u = np.array([0.0, 0.0, 0.2, 0.01]), np.array([0.06, 0.09])  # sliding up, p_y moving
    ref = plant.step(x0, u, 0.03, substeps=400).x
    e1 = np.abs(plant.step(x0, u, 0.03, substeps=2).x - ref).max()
    e2 = np.abs(plant.step(x0, u, 0.03, substeps=4).x - ref).max()
    assert e1 > 0
    assert e2 < e1 / 8  # fourth order: 16x; allow for the mode switch


def test_contact_leaving_the_face_is_reported():
    s = SliderParams()
    r = plant.step([0, 0, 0, 0.04], [0.01, 0.3], 0.03, params=s)
    assert r.left_face and abs(r.x[3]) > s.b / 2
    assert not plant.step([0, 0, 0, 0], [0.05, 0.0], 0.03).left_face


def test_straight_push_moves_straight():
    r = plant.step([0, 0, 0, 0], [0.05, 0.0], 0.03)
    assert r.mode == "stick"
    assert np.allclose(r.x, [0.05 * 0.03, 0, 0, 0], atol=1e-15)


@pytest.mark.parametrize("x,u,name", [([0, 0, np.nan, 0], [0.05, 0], "x"), ([0, 0, 0, 0], [np.inf, 0], "u"),
                                      ([0, 0, 0], [0.05, 0], "x")])
def test_bad_input_is_a_clear_error(x, u, name):
    with pytest.raises(ValueError, match=f"^{name} must"):
        plant.step(x, u, 0.03)


def test_plant_uses_its_own_parameters():
    # a slider that is harder to turn (larger c) rotates less under the same push
    x0, u = [0, 0, 0, 0.01], [0.05, 0.0]
    w_small = plant.xdot(x0, u, SliderParams(c_override=0.02))[0][2]
    w_large = plant.xdot(x0, u, SliderParams(c_override=0.08))[0][2]
    assert abs(w_large) < abs(w_small)
