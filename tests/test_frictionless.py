"""mu_p = 0: the frictionless contact (gym-pusht's), in the model, the settings and the FOM.

The independent computation: a frictionless point contact on an ellipsoidal limit surface
transmits only a normal force, so the slider's twist is the limit-surface map applied to the
normal wrench, V = k L G e_n with L = diag(1, 1, 1/c^2), and k is fixed by the contact's normal
velocity equalling the pusher's, v_n.  For the face at p_x = -a/2 and the contact at p_y:
V = v_n (c^2, 0, -p_y) / (c^2 + p_y^2), and the contact slides at p_y' = v_t - omega p_x.  Written
here by hand, not taken from model.py.
"""
import math

import numpy as np
import pytest

from pushslider_cg.dynamics import native
from pushslider_cg.dynamics.params import MPCSettings, SliderParams


def frictionless_xdot(x, u, c, a):
    """x_dot of the slider [x, y, theta, p_y] under a frictionless push u = [v_n, v_t] (by hand)."""
    _, _, th, p_y = x
    v_n, v_t = u
    p_x = -a / 2
    k = v_n / (c * c + p_y * p_y)
    vx, vy, om = k * c * c, 0.0, -k * p_y
    return np.array([math.cos(th) * vx - math.sin(th) * vy, math.sin(th) * vx + math.cos(th) * vy, om,
                     v_t - om * p_x])


def test_the_model_at_mu_p_0_is_the_frictionless_contact():
    hybrid = native.load().fn["pscg_hybrid"]
    rng = np.random.default_rng(7)
    for _ in range(200):
        c, a = rng.uniform(0.02, 0.08), rng.uniform(0.03, 0.15)
        x = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-math.pi, math.pi),
                      rng.uniform(-0.4, 0.4) * a])
        u = np.array([rng.uniform(0.001, 0.1), rng.uniform(-0.1, 0.1)])  # any tangential motion
        xdot, mode = hybrid(x, u, SliderParams(mu_p=0.0, a=a, b=a, c=c).vector())
        np.testing.assert_allclose(np.asarray(xdot).ravel(), frictionless_xdot(x, u, c, a), rtol=1e-9, atol=1e-12)
        assert int(mode) in (1, 2, 3)  # stick only on the line v_t = gamma v_n, else a slide


def test_the_motion_cone_collapses_continuously_to_the_normal_line():
    f = native.load().fn["pscg_dynamics"]
    x, u = [0.0, 0.0, 0.0, 0.02], [0.05, 0.0]
    widths = []
    for mu in (1e-2, 1e-4, 1e-6, 0.0):
        _, gamma = f(x, u, SliderParams(mu_p=mu).vector())
        g_t, g_b = np.asarray(gamma).ravel()
        widths.append(g_t - g_b)
    assert widths[-1] == 0.0
    # the width is linear in mu_p (the edges are M (1, +-mu_p)): 100x smaller mu_p, 100x narrower
    assert widths[1] / widths[0] == pytest.approx(1e-2, rel=1e-3)
    assert widths[2] / widths[0] == pytest.approx(1e-4, rel=1e-3)


def test_mu_p_0_is_accepted_and_negative_refused():
    assert SliderParams(mu_p=0).mu_p == 0.0
    with pytest.raises(ValueError, match=r"mu_p must be >= 0 \(0: a frictionless contact\), got -0.1"):
        SliderParams(mu_p=-0.1)


def test_the_fom_at_mu_p_0_stays_feasible_and_on_its_line():
    """The FOM at mu_p = 0 on its own frictionless plant, 5 mm off a straight nominal: every tick
    solves (no fallback: the stick rows are the equality v_t = gamma v_n, the slides keep eps off
    it), and the block keeps its heading and does not drift further off.  What it does NOT do is
    correct the offset (5.0 -> 4.9 mm in 4.5 s): a frictionless contact turns only by sliding to
    another p_y, and the paper's families slide at the first step only, then hold p_y, so a turn
    the QP could plan is never undone within the horizon.  The Push-T adapter gets its turns
    from the face planner's nominal instead (docs/pusht.md)."""
    from pushslider_cg.mpc.fom import FOMController
    from pushslider_cg.simulation.plant import Plant
    from pushslider_cg.simulation.scenarios import straight_nominal

    slider = SliderParams(mu_p=0.0)
    mpc = MPCSettings()
    ctrl, plant = FOMController(slider, mpc), Plant(slider)
    x = np.array([0.0, 0.005, 0.0, 0.0])
    for _ in range(150):  # 4.5 s
        Xs, Us = straight_nominal((x[0], 0.0), 0.0, 0.05, mpc.N, mpc.h)  # the line y = 0, heading 0
        r = ctrl.control(x, Xs, Us)
        assert r.fallback is None and r.u[0] > 0
        x = plant.step(x, r.u, mpc.h).x
    assert x[0] > 0.2 and 0.004 < x[1] <= 0.005 and abs(x[2]) < math.radians(0.1)
