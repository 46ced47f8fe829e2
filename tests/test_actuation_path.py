"""From the solver's answer to the plant: whatever a QP backend returns (NaN, inf, a huge or
negative input, no point, the wrong length, an exception), the input the actuator gets is
finite and inside [v_n_min, v_n_max] x [-v_t_max, v_t_max], or the run stops and says why.

Each guard on that path has a mutant in tools/mutants.py (`act_*`) that removes it; the
answers below are test doubles (no real solve), so the checks are exact and fast.  The
bounds are stated here from the settings (not from ``MPCSettings.u_lower``), a small
horizon keeps the controllers cheap.
"""
import dataclasses
import math

import numpy as np
import pytest

from conftest import FailingSolver, line_nominal
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.mpc.solvers import QPResult, make_solver
from pushslider_cg.simulation import simulate
from pushslider_cg.simulation.plant import Plant
from pushslider_cg.simulation.scenarios import LineScenario

N, H = 6, 0.03
S = MPCSettings(N=N, h=H, v_n_min=0.01, v_n_max=0.08, v_t_max=0.05)
NZ = 6 * N  # x_bar (4 per step) then u_bar (2 per step)


def in_bounds(u) -> bool:
    u = np.asarray(u, float)
    return (u.shape == (2,) and bool(np.all(np.isfinite(u))) and S.v_n_min <= u[0] <= S.v_n_max
            and -S.v_t_max <= u[1] <= S.v_t_max)


def z_with_u0(du):
    """A QP point whose first input perturbation is du (the rest zero)."""
    z = np.zeros(NZ)
    z[4 * N: 4 * N + 2] = du
    return z


class Answer(FailingSolver):
    """A backend that returns one fixed answer (a QPResult, or an exception to raise)."""

    answer = None

    def solve(self):
        if isinstance(self.answer, Exception):
            raise self.answer
        return self.answer


def answering(answer, index=None):
    """A solver factory: every family (or only the index-th) gets the fixed answer, the others OSQP."""
    made = []

    def factory():
        if index is None or len(made) == index:
            s = Answer()
            s.answer = answer
        else:
            s = make_solver("osqp", eps=1e-5)
        made.append(s)
        return s

    return factory


BAD_ANSWERS = {  # a lowest cost of all, so that an unguarded answer would win
    "nan point": QPResult(True, "solved", np.full(NZ, np.nan), -1e9, 1, 0.0),
    "inf in the point": QPResult(True, "solved", z_with_u0([np.inf, 0.0]), -1e9, 1, 0.0),
    "nan cost": QPResult(True, "solved", np.zeros(NZ), np.nan, 1, 0.0),
    "-inf cost": QPResult(True, "solved", np.zeros(NZ), -np.inf, 1, 0.0),
    "solved, no point": QPResult(True, "solved", None, -1e9, 1, 0.0),
    "point too short": QPResult(True, "solved", np.zeros(NZ - 2), -1e9, 1, 0.0),
    "raises": FloatingPointError("overflow (injected)"),
}


@pytest.mark.parametrize("what", list(BAD_ANSWERS))
@pytest.mark.parametrize("index", [None, 0])
def test_an_unusable_answer_never_wins_and_the_input_stays_in_bounds(what, index):
    ctrl = FOMController(settings=S, solver_factory=answering(BAD_ANSWERS[what], index))
    Xs, Us = line_nominal(0.0, N, H)
    res = ctrl.control([0, 0, 0, 0], Xs, Us)
    assert in_bounds(res.u), res.u
    liars = list(ctrl.families) if index is None else [list(ctrl.families)[0]]
    assert res.family not in liars and set(liars) <= set(res.failed)
    if index is None:  # every family unusable: the stated fallback, the slowest push straight on
        assert res.fallback == "v_n_min straight" and res.u.tolist() == [S.v_n_min, 0.0]


@pytest.mark.parametrize("du,expect", [
    ([1e6, 1e6], [0.08, 0.05]),  # huge: each component at its upper bound
    ([-1e6, -1e6], [0.01, -0.05]),  # hugely negative: v_n at v_n_min (never a pull), v_t at -v_t_max
    ([-0.1, 0.0], [0.01, 0.0]),  # v_n = 0.05 - 0.1 < 0: separation is not commanded
    ([0.01, -0.02], [0.06, -0.02]),  # inside: passed as is (nominal v_n 0.05)
])
def test_a_solved_input_outside_the_bounds_is_clipped_to_them(du, expect):
    ctrl = FOMController(settings=S, solver_factory=answering(QPResult(True, "solved", z_with_u0(du), 0.0, 1, 0.0)))
    Xs, Us = line_nominal(0.0, N, H)
    res = ctrl.control([0, 0, 0, 0], Xs, Us)
    assert res.fallback is None and res.u == pytest.approx(expect, abs=1e-15) and in_bounds(res.u)
    assert np.all(res.u_plan[0] >= S.v_n_min) and np.all(np.abs(res.u_plan[1]) <= S.v_t_max)


def test_the_fallback_after_a_plan_replays_its_next_input_in_bounds():
    """A plan whose second input was clipped; then every family fails: the clipped input."""
    z = np.zeros(NZ)
    z[4 * N + 2: 4 * N + 4] = [1e6, -1e6]  # u_bar at n = 1
    ctrl = FOMController(settings=S, solver_factory=Answer)
    for s in ctrl.solvers.values():
        s.answer = QPResult(True, "solved", z, 0.0, 1, 0.0)
    Xs, Us = line_nominal(0.0, N, H)
    ctrl.control([0, 0, 0, 0], Xs, Us)
    for s in ctrl.solvers.values():
        s.answer = QPResult(False, "primal infeasible (injected)", None, math.nan, 0, 0.0)
    res = ctrl.control([0, 0, 0, 0], Xs, Us)
    assert res.fallback == "previous plan" and res.u.tolist() == [S.v_n_max, -S.v_t_max]


class Commanding:
    """A controller that returns a fixed input from its third tick on (FOM before)."""

    def __init__(self, u):
        self.inner, self.u, self.n = FOMController(settings=S), u, 0
        self.settings = S

    def control(self, x0, Xs, Us):
        res = self.inner.control(x0, Xs, Us)
        self.n += 1
        if self.n >= 3:
            res = dataclasses.replace(res, u=np.asarray(self.u, float))
        return res


class NoteInputs(Plant):
    def __init__(self):
        super().__init__()
        self.inputs = []

    def step(self, x, u, h, substeps=10):
        self.inputs.append(np.array(u, float))
        return super().step(x, u, h, substeps)


@pytest.mark.parametrize("u", [[np.inf, 0.0], [0.05, -np.inf], [np.nan, np.nan], [0.05], [0.05, 0.0, 0.0]])
def test_a_non_finite_or_misshapen_input_stops_the_run_before_the_plant(u):
    plant = NoteInputs()
    log = simulate.run_closed_loop(LineScenario(duration=0.3), Commanding(u), plant, substeps=2)
    assert log.stop_code == "input_non_finite" and len(log.ticks) == 2 == len(plant.inputs)
    assert log.stop_reason.startswith("controller returned a non-finite input")
    assert all(in_bounds(v) for v in plant.inputs)


def test_the_miqp_clips_a_branch_and_bound_answer_outside_the_bounds():
    from pushslider_cg.miqp.controller import MIQPController
    from pushslider_cg.miqp.settings import MIQPSettings

    ctrl = MIQPController(settings=S, miqp=MIQPSettings(N=N, node_limit=20))
    Xs, Us = line_nominal(0.0, N, H)
    real = ctrl.bnb.solve
    ctrl.bnb.solve = lambda families, **kw: dataclasses.replace(real(families, **kw), z=z_with_u0([1e6, -1e6]))
    res = ctrl.control([0, 0, 0, 0], Xs, Us)
    assert res.fallback is None and res.u.tolist() == [S.v_n_max, -S.v_t_max]


def test_an_osqp_solve_stopped_by_its_iteration_limit_is_not_an_answer():
    import scipy.sparse as sp

    P, q = sp.csc_matrix(np.diag([1.0, 2.0])), np.array([-1.0, 3.0])
    A, lo, hi = sp.csc_matrix(np.array([[1.0, 1.0], [1.0, -1.0]])), np.array([1.0, -2.0]), np.array([1.0, 0.5])
    solver = make_solver("osqp", max_iter=1, polish=False)
    solver.setup(P, q, A, lo, hi)
    r = solver.solve()
    assert not r.ok and r.z is None and math.isnan(r.cost) and "solved" != r.status


def test_an_unknown_backend_name_is_refused_not_replaced():
    with pytest.raises(ValueError, match="unknown solver 'qpoases'"):
        make_solver("qpoases")


@pytest.mark.slow
def test_the_c_controller_keeps_every_input_of_a_line_run_inside_the_bounds():
    """The solver meets the input bounds to its tolerance only (measured on this run through the
    Python runtime: v_n down to 7e-14 m/s below v_n_min = 0, a pull); the C tick clips its plan, so
    the plant gets each bound exactly."""
    from pushslider_cg.embedded.ccontroller import CFOMController
    from pushslider_cg.simulation.scenarios import make_scenario

    settings = MPCSettings()
    log = simulate.run_closed_loop(make_scenario("line"), CFOMController(settings=settings), Plant())
    u = log.array("u")
    assert len(u) == 200 and log.stop_code == "duration"
    assert np.all(u[:, 0] >= settings.v_n_min) and np.all(u[:, 0] <= settings.v_n_max)
    assert np.all(np.abs(u[:, 1]) <= settings.v_t_max)
