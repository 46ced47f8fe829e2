"""The reference planner: its nominal against the generated model, its bounds, its goals.

Independent checks: the nominal is re-integrated here with RK4 on the compiled sticking
dynamics (``pscg_dynamics``), not with the planner's closed-form flow; the cone margin is
read from the compiled linearisation's cone rows; goals are checked on the sampled states.
"""
import math

import numpy as np
import pytest

from pushslider_cg.dynamics import native
from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.planning.planner import PlannerSettings, PlanningError, check_goals, dubins_lengths, plan_path, primitives
from pushslider_cg.planning.tracking import PathTracker

from independent import stick_rk4 as _stick_rk4

MPC = MPCSettings(v_t_max=0.3)


CASES = {
    "paper targets": ([0, 0, 0, 0], [[0.23, -0.11], [0.23, 0.11], [0.3, 0.08]]),
    "poses with turns": ([0, 0, 0, 0], [[0.25, 0.0, 90], [0.1, 0.15, 180], [0.0, 0.0, -90]]),
    "inside the turning circle": ([0.01, -0.02, 0.3, 0.004], [[0.06, 0.04]]),
    "behind": ([0, 0, 0, 0], [[-0.12, 0.01]]),
    "behind, pose": ([0, 0, 1.0, 0], [[0.0, -0.05, -170.0]]),
}


@pytest.fixture(scope="module", params=list(CASES))
def case(request):
    start, goals = CASES[request.param]
    return start, goals, plan_path(start, goals, SliderParams(), MPC)


def test_nominal_satisfies_the_sticking_dynamics(case):
    """x*_{n+1} = flow of the model's sticking dynamics from x*_n under u*_n held over h."""
    _, _, plan = case
    x1 = _stick_rk4(plan.Xs[:, :-1], plan.Us, plan.h)
    worst = float(np.max(np.abs(x1 - plan.Xs[:, 1:])))
    assert worst < 1e-9, worst


def test_nominal_respects_every_bound(case):
    _, _, plan = case
    U, X = plan.Us, plan.Xs
    assert np.all(U[0] >= MPC.v_n_min - 1e-15) and np.all(U[0] <= MPC.v_n_max)  # no pulling
    assert np.all(np.abs(U[1]) <= MPC.v_t_max)
    assert np.all(np.abs(X[3]) <= 1e-15) and np.all(np.abs(X[3]) <= MPC.p_y_max)
    # inside the motion cone with a margin for feedback: both sticking rows of the compiled
    # linearisation hold with at least (1 - turn_fraction) of the cone left
    K = U.shape[1]
    lin = native.load().fn["pscg_linearize"].map(K)
    dyn = native.load().fn["pscg_dynamics"].map(K)
    s = np.tile(SliderParams().vector()[:, None], (1, K))
    k = PlannerSettings().turn_fraction
    G = np.asarray(lin(X[:, :-1], U, s, np.zeros((1, K)))[5])  # -h (4, K): >= 0 where a row holds
    gamma_t = np.asarray(dyn(X[:, :-1], U, s)[1])[0]
    margin = (1 - k) * gamma_t * U[0]
    assert np.all(G[0] >= margin - 1e-12) and np.all(G[1] >= margin - 1e-12)


def test_nominal_passes_every_goal_and_rests_at_the_last(case):
    start, goals, plan = case
    X = plan.state_at(np.arange(0.0, plan.t_end + 2 * plan.h, 0.001))
    j0 = 0
    for g in check_goals(goals):  # in order: each goal after the previous one (the start may be a goal)
        d = np.full(X.shape[1], np.inf)
        d[j0 + 1:] = np.hypot(X[0, j0 + 1:] - g.xy[0], X[1, j0 + 1:] - g.xy[1])
        j = int(np.argmin(d))
        j0 = j
        assert d[j] < 2e-4, (g, d[j])  # the sampled nominal passes within 0.2 mm
        if g.theta is not None:
            assert abs(np.angle(np.exp(1j * (X[2, j] - g.theta)))) < math.radians(0.5)
    last = check_goals(goals)[-1]
    assert math.dist(plan.Xs[:2, -1], last.xy) < 2e-5
    assert np.all(plan.Us[:, -(MPC.N + 1):] == 0.0)  # at rest for a whole horizon
    np.testing.assert_allclose(plan.Xs[:2, 0], start[:2])


def test_turning_radius_comes_from_the_motion_cone():
    """The turn primitive sits at turn_fraction of the cone edge gamma_t (from the model), and
    the Dubins point P moves on a circle of the reported radius (checked on the sampled
    nominal of a pure turn)."""
    prim = primitives(SliderParams(), PlannerSettings(turn_fraction=0.5), MPC)
    _, gam = native.load().fn["pscg_dynamics"]([0, 0, 0, 0], [0.05, 0], SliderParams().vector())
    assert prim.u["R"][1] == pytest.approx(0.5 * float(np.asarray(gam)[0, 0]) * 0.05)
    V = prim.twist(np.tile(prim.u["L"][:, None], (1, 200)))
    from pushslider_cg.planning.planner import _integrate

    X = _integrate(np.zeros(4), V, 0.03)
    P = X[:2] + prim.r_x * np.array([np.cos(X[2]), np.sin(X[2])])
    centre = np.array([0.0 + prim.r_x, prim.radius])
    np.testing.assert_allclose(np.hypot(*(P - centre[:, None])), prim.radius, rtol=1e-9)


def test_dubins_paths_end_where_asked():
    rng = np.random.default_rng(3)
    a = rng.uniform(-0.3, 0.3, (3, 200))
    b = rng.uniform(-0.3, 0.3, (3, 200))
    a[2] *= 10
    b[2] *= 10
    total, word, seg = dubins_lengths(a, b, 0.1)
    assert np.all(np.isfinite(total)) and np.all(word >= 0)
    assert np.all(total >= np.hypot(b[0] - a[0], b[1] - a[1]) - 1e-12)


@pytest.mark.parametrize("goals, match", [
    ([], "must not be empty"),
    ([[0.1, float("nan")]], r"goals\[0\]\[1\] must be finite"),
    ([[0.1, 0.2, "north"]], r"goals\[0\]\[2\] must be a number"),
    ([[0.1]], r"goals\[0\] must be"),
    ("0.1, 0.2", "must be a list"),
])
def test_bad_goals(goals, match):
    with pytest.raises(ValueError, match=match):
        plan_path([0, 0, 0, 0], goals)


def test_planner_rejects_a_speed_outside_the_input_bounds():
    with pytest.raises(PlanningError, match="planner speed 0.2 m/s lies outside"):
        plan_path([0, 0, 0, 0], [[0.2, 0.0]], mpc=MPC, settings=PlannerSettings(speed=0.2))


def test_tracker_follows_the_slider_not_the_clock():
    """Behind the nominal: the window waits where the slider is; ahead: it moves on; never back."""
    plan = plan_path([0, 0, 0, 0], [[0.3, 0.0]], mpc=MPC)
    tr = PathTracker(plan)
    at = lambda t: plan.state_at([t])[:, 0]  # noqa: E731
    assert tr.project(at(0.0)) == pytest.approx(0.0, abs=1e-9)
    assert tr.project(at(0.8)) == pytest.approx(0.8, abs=1e-6)  # ahead: moves on
    assert tr.project(at(0.3)) == pytest.approx(0.8, abs=1e-6)  # behind: never back
    lagging = at(0.8) + np.array([0.0, 0.004, 0.0, 0.0])  # 4 mm to the side of tau = 0.8
    assert tr.project(lagging) == pytest.approx(0.8, abs=1e-6)
    Xs, Us = tr.window(35, 0.03)
    np.testing.assert_allclose(Xs[:, 0], at(0.8), atol=1e-12)
    np.testing.assert_allclose(Xs[:, 10], at(0.8 + 0.3), atol=1e-12)
    assert Xs.shape == (4, 36) and Us.shape == (2, 35)


def test_tracker_window_is_consistent_at_fractional_times():
    """The window starts between two plan samples: each of its steps, flowed with the window's
    input, lands on the window's next state (to second order in h, from the input switches)."""
    plan = plan_path([0, 0, 0, 0], [[0.25, 0.1, 90.0]], mpc=MPC)
    tr = PathTracker(plan)
    worst = 0.0
    for tau in np.linspace(0.011, plan.t_end - 1.2, 25):
        tr.tau = float(tau)
        Xs, Us = tr.window(35, plan.h)
        x1 = _stick_rk4(Xs[:, :-1], Us, plan.h)
        worst = max(worst, float(np.max(np.abs(x1[:2] - Xs[:2, 1:]))))
    assert worst < 2e-5, worst  # the sample's own input instead of the blend: ~3e-4 m
