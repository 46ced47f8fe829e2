"""Family-of-Modes QPs: constraints, costs, the exact first step, solver agreement, faults."""
import numpy as np
import pytest

from conftest import FailingSolver, line_nominal
from pushslider_cg.simulation import plant, scenarios, simulate
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.model import MODE_CONE_ROWS, MODES
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.mpc.solvers import QPResult

N, H = 35, 0.03


def perturbed_states(rng, n):
    for _ in range(n):
        yield np.array([rng.uniform(-0.01, 0.01), rng.uniform(-0.015, 0.015),
                        np.deg2rad(rng.uniform(-20, 20)), rng.uniform(-0.01, 0.01)])


def solve_all(ctrl, x0, Xs, Us):
    """Each family's own result, plus the controller's choice."""
    res = ctrl.control(x0, Xs, Us)
    return res, {k: ctrl.solvers[k].solve() for k in ctrl.families}  # re-solve warm: same answer


def check_family_solution(sx, slider, settings, schedule, z, x0, Xs, Us, tol=2e-5):
    """Recompute every constraint of the family from the SX model (not from the QP template)."""
    xb = z[:4 * N].reshape(N, 4).T
    ub = z[4 * N:].reshape(N, 2).T
    s, h, eps = slider.vector(), settings.h, settings.epsilon
    x_prev = x0 - Xs[:, 0]
    for n, mode in enumerate(schedule):
        j = MODES.index(mode)
        # steps n >= 1 linearised at the nominal with the measured contact offset carried along
        delta = np.array([0.0, 0.0, 0.0, x0[3] - Xs[3, 0]]) if n else np.zeros(4)
        at = x0 if n == 0 else Xs[:, n] + delta
        A, B, F, E, D, G = (np.array(v) for v in sx["pscg_linearize"](at, Us[:, n], s, eps))
        Aj, Bj, fj = A[:, 4 * j:4 * j + 4], B[:, 2 * j:2 * j + 2], F[:, j]
        dx_nom = Xs[:, n + 1] - Xs[:, n]
        if n == 0:
            pred = x0 + h * (Bj @ (Us[:, 0] + ub[:, 0])) - Xs[:, 1]
        else:
            pred = x_prev + h * (fj + Aj @ (x_prev - delta) + Bj @ ub[:, n]) - dx_nom
        assert np.allclose(xb[:, n], pred, atol=tol), (mode, n)
        for r in MODE_CONE_ROWS[mode]:
            lhs = D[r] @ ub[:, n] + (0 if n == 0 else E[r] @ (x_prev - delta))
            assert lhs <= G[r, 0] + tol, (mode, n, r)
        u = Us[:, n] + ub[:, n]
        assert np.all(u >= settings.u_lower - tol) and np.all(u <= settings.u_upper + tol)
        assert abs(Xs[3, n + 1] + xb[3, n]) <= settings.p_y_max + tol
        x_prev = xb[:, n]
    Q, QN, R = np.diag(settings.Q), np.diag(settings.Q_N), np.diag(settings.R)
    J = sum(xb[:, n] @ Q @ xb[:, n] + ub[:, n] @ R @ ub[:, n] for n in range(N)) + xb[:, -1] @ QN @ xb[:, -1]
    return J


@pytest.mark.parametrize("solver", ["osqp", "clarabel"])
def test_solutions_satisfy_their_family_and_the_cheapest_wins(sx, slider, solver):
    settings = MPCSettings(solver=solver)
    ctrl = FOMController(slider, settings)
    rng = np.random.default_rng(11)
    for x0 in perturbed_states(rng, 6):
        Xs, Us = line_nominal(0.0, N, H)
        res, per = solve_all(ctrl, x0, Xs, Us)
        for name, r in per.items():
            assert r.ok
            J = check_family_solution(sx, slider, settings, ctrl.families[name], r.z, x0, Xs, Us)
            assert J == pytest.approx(r.cost, rel=1e-4, abs=1e-7)
        assert res.family == min(res.costs, key=res.costs.get)
        assert res.costs[res.family] == pytest.approx(min(res.costs.values()))


def test_first_step_is_an_exact_euler_step_of_each_mode(sx, slider):
    ctrl = FOMController(slider, MPCSettings(solver="clarabel"))
    rng = np.random.default_rng(5)
    checked = 0
    for x0 in perturbed_states(rng, 8):
        Xs, Us = line_nominal(0.3, N, H)
        ctrl.control(x0, Xs, Us)
        for name, schedule in ctrl.families.items():
            r = ctrl.solvers[name].solve()
            xb1, u0 = r.z[:4], Us[:, 0] + r.z[4 * N:4 * N + 2]
            F, _ = sx["pscg_dynamics"](x0, u0, slider.vector())
            euler = x0 + H * np.array(F)[:, MODES.index(schedule[0])]
            assert np.allclose(xb1 + Xs[:, 1], euler, atol=1e-9), name
            # The plant's integrated step differs from Euler by its local error,
            # h^2/2 * x'' = h^2/2 * A_j f_j to leading order (while the mode holds).
            step = plant.step(x0, u0, H, substeps=50)
            if set(step.modes) != {schedule[0]}:
                continue
            A, _, F, *_ = (np.array(v) for v in sx["pscg_linearize"](x0, u0, slider.vector(), 0.005))
            j = MODES.index(schedule[0])
            second = 0.5 * H**2 * A[:, 4 * j:4 * j + 4] @ F[:, j]
            assert np.abs(step.x - euler - second).max() <= 0.2 * np.abs(second).max() + 1e-9, name
            checked += 1
    assert checked > 10


def closed_loop_states(scenario_name, every=7):
    sc = scenarios.paper_experiment(scenario_name)
    settings = MPCSettings(v_t_max=0.3) if scenario_name == "targets" else MPCSettings()
    log = simulate.run_closed_loop(sc, FOMController(settings=settings), plant.Plant())
    sc.reset()
    states = []
    for k in log.ticks[::every]:
        sc.before_tick(k.t, k.x)
        states.append((k.t, k.x, sc.nominal(k.t, k.x, settings.N, settings.h)))
    return settings, states


@pytest.mark.parametrize("scenario", ["line", "targets"])
def test_osqp_and_clarabel_agree_on_u0(scenario):
    settings, states = closed_loop_states(scenario)
    a = FOMController(settings=settings.with_(solver="osqp"))
    b = FOMController(settings=settings.with_(solver="clarabel"))
    worst = 0.0
    for t, x, (Xs, Us) in states:
        ra, rb = a.control(x, Xs, Us), b.control(x, Xs, Us)
        if ra.family == rb.family:
            worst = max(worst, np.abs(ra.u - rb.u).max())
            assert np.abs(ra.u - rb.u).max() < 1e-4, (t, ra.u, rb.u)
        else:  # near-ties between families are allowed to differ; their costs must agree
            assert ra.costs[ra.family] == pytest.approx(rb.costs[rb.family], rel=1e-3)
    assert len(states) > 20


def test_one_failing_family_is_skipped_and_counted():
    from pushslider_cg.mpc.solvers import make_solver

    made = []

    def factory():
        made.append(FailingSolver() if not made else make_solver("osqp"))
        return made[-1]

    ctrl = FOMController(solver_factory=factory)  # the first family (M1) always fails
    Xs, Us = line_nominal(0.0, N, H)
    res = ctrl.control([0, 0.005, 0.1, 0], Xs, Us)
    assert res.family in ("M2", "M3") and res.fallback is None
    assert res.failed == ["M1"] and ctrl.family_failures["M1"] == 1
    assert np.isnan(res.costs["M1"])


def test_all_families_failing_falls_back_to_a_safe_input():
    ctrl = FOMController(solver_factory=FailingSolver)
    Xs, Us = line_nominal(0.0, N, H)
    res = ctrl.control([0, 0, 0, 0], Xs, Us)
    assert res.family is None and res.fallback == "v_n_min straight"
    assert np.array_equal(res.u, [ctrl.settings.v_n_min, 0.0]) and ctrl.fallbacks == 1


def test_fallback_uses_the_previous_plan_when_it_is_within_bounds():
    good = FOMController()
    Xs, Us = line_nominal(0.0, N, H)
    plan = good.control([0, 0.005, 0.1, 0], Xs, Us).u_plan
    for s in good.solvers.values():  # every solver now fails
        s.solve = FailingSolver().solve
    res = good.control([0, 0.005, 0.1, 0], Xs, Us)
    assert res.fallback == "previous plan" and np.allclose(res.u, plan[:, 1])
    res = good.control([0, 0.005, 0.1, 0], Xs, Us)
    assert np.allclose(res.u, plan[:, 2]) and good.fallbacks == 2


@pytest.mark.parametrize("x0,match", [([0, 0, np.nan, 0], "finite"), ([0, 0, 0], "4 entries")])
def test_bad_states_are_rejected(x0, match):
    ctrl = FOMController(settings=MPCSettings(N=5))
    Xs, Us = line_nominal(0.0, 5, H)
    with pytest.raises(ValueError, match=match):
        ctrl.control(x0, Xs, Us)


def test_p_y_bound_beyond_the_face_is_rejected():
    with pytest.raises(ValueError, match="p_y_max"):
        FOMController(settings=MPCSettings(p_y_max=0.05))


class RaisingSolver(FailingSolver):
    def solve(self):
        raise RuntimeError("segfault avoided (injected)")


class LyingSolver(FailingSolver):
    """Claims success but returns NaN: must not be used."""

    def solve(self):
        return QPResult(True, "solved", np.full(6 * N, np.nan), 0.0, 1, 0.0)


@pytest.mark.parametrize("double", [RaisingSolver, LyingSolver])
def test_broken_backends_are_failures_not_answers(double):
    ctrl = FOMController(solver_factory=double)
    Xs, Us = line_nominal(0.0, N, H)
    res = ctrl.control([0, 0, 0, 0], Xs, Us)
    assert res.family is None and res.fallback and np.all(np.isfinite(res.u))
    assert all(v != "solved" or double is LyingSolver for v in res.statuses.values())


def test_each_paper_family_first_input_is_in_its_mode_by_the_physics():
    """M1 slides up, M2 slides down, M3 sticks (the paper's names): each family's first
    input, applied at the measured state, puts the plant (the motion cone of the hybrid
    dynamics, checked against the limit-surface physics) in that mode."""
    ctrl = FOMController(settings=MPCSettings(solver="clarabel"))
    want = {"M1": "slide_up", "M2": "slide_down", "M3": "stick"}
    checked = 0
    for x0 in perturbed_states(np.random.default_rng(8), 6):
        Xs, Us = line_nominal(0.5, N, H)
        ctrl.control(x0, Xs, Us)
        for name, mode in want.items():
            r = ctrl.solve_family(name)
            if not r.ok:
                continue
            u0 = Us[:, 0] + r.z[4 * N:4 * N + 2]
            assert plant.xdot(x0, u0)[1] == mode, (name, x0, u0)
            checked += 1
    assert checked >= 15
