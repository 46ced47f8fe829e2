"""The first-step check (qp.FirstStepCheck): a family whose u_bar_0 cannot meet the
constraints on it alone is infeasible as a whole and is not solved.

Checked against independent computations: the polygon test against an LP (scipy's
HiGHS), the family verdicts against an LP feasibility solve of the whole QP, and the C
controller's verdicts against Python's.
"""
import numpy as np
from scipy.optimize import linprog

from conftest import line_nominal
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.mpc.qp import polygons_nonempty
from pushslider_cg.mpc.solvers import make_solver
from pushslider_cg.mpc.solvers.base import QPSolver


def chebyshev_margin(G, h):
    """max t s.t. g_k . v + t |g_k| <= h_k, v in the box of G's last four rows (an LP)."""
    norm = np.linalg.norm(G, axis=1)
    res = linprog(c=[0, 0, -1], A_ub=np.column_stack([G, norm]), b_ub=h, bounds=[(None, None)] * 2 + [(None, 1.0)],
                  method="highs")
    assert res.status == 0, res.message
    return -res.fun


def random_polygon(rng):
    """Two to four random half-planes inside a random box: feasible, infeasible or in between."""
    lo, hi = -rng.uniform(0.0, 1.0, 2), rng.uniform(0.0, 1.0, 2)
    k = rng.integers(2, 5)
    G = rng.normal(size=(k, 2))
    h = rng.normal(scale=0.5, size=k)
    box_G = np.array([[1.0, 0], [-1.0, 0], [0, 1.0], [0, -1.0]])
    box_h = np.array([hi[0], -lo[0], hi[1], -lo[1]])
    return np.vstack([G, box_G]), np.concatenate([h, box_h])


def test_polygon_test_agrees_with_an_lp():
    rng = np.random.default_rng(7)
    verdicts = {True: 0, False: 0}
    for _ in range(400):
        G, h = random_polygon(rng)
        pad = 8 - len(h)
        Gp = np.vstack([G, np.zeros((pad, 2))])[None]
        hp = np.concatenate([h, np.ones(pad)])[None]
        got = bool(polygons_nonempty(Gp, hp)[0])
        margin = chebyshev_margin(G, h)
        if abs(margin) > 1e-7:  # away from the tolerance band the answer is unambiguous
            assert got == (margin > 0), (G, h, margin)
            verdicts[got] += 1
    assert verdicts[True] > 50 and verdicts[False] > 50  # both answers were exercised


def test_a_zero_row_is_a_constant_condition():
    G = np.zeros((1, 8, 2))
    G[0, :4] = [[1, 0], [-1, 0], [0, 1], [0, -1]]
    h = np.ones((1, 8))
    assert polygons_nonempty(G, h)[0]
    h[0, 7] = -1.0  # 0 . v <= -1: never
    assert not polygons_nonempty(G, h)[0]


def near_bound_ticks(n, seed=3):
    """Line ticks with the contact near the top or bottom of the face and the slider
    turned: sliding towards the near edge is then impossible on the first step."""
    rng = np.random.default_rng(seed)
    s = MPCSettings()
    out = []
    for _ in range(n):
        Xs, Us = line_nominal(rng.uniform(0, 3), s.N, s.h)
        py = rng.choice([-1, 1]) * rng.uniform(0.0221, s.p_y_max)  # 1.5e-4 m: h * epsilon
        x0 = Xs[:, 0] + np.array([0.0, rng.uniform(-0.01, 0.01), np.radians(rng.uniform(-20, 20)), py])
        out.append((x0, Xs, Us))
    return out


def qp_feasible(t):
    """Is {z : l <= A z <= u} non-empty?  An LP feasibility problem for HiGHS."""
    A = t.A().toarray()
    eq = t.l == t.u
    up, lo = ~eq & np.isfinite(t.u), ~eq & np.isfinite(t.l)
    res = linprog(np.zeros(t.nz), A_ub=np.vstack([A[up], -A[lo]]), b_ub=np.concatenate([t.u[up], -t.l[lo]]),
                  A_eq=A[eq], b_eq=t.u[eq], bounds=[(None, None)] * t.nz, method="highs")
    assert res.status in (0, 2), res.message  # 0 feasible, 2 infeasible
    return res.status == 0


def test_first_step_verdicts_agree_with_an_lp_on_the_whole_qp():
    """Infeasible first step => the whole QP is infeasible (HiGHS): a feasible family is
    never discarded.  On these ticks every infeasible family is also caught."""
    ctrl = FOMController()
    verdicts = {True: 0, False: 0}
    for x0, Xs, Us in near_bound_ticks(60):
        ctrl.prepare(x0, Xs, Us)
        for (name, t), possible in zip(ctrl.templates.items(), ctrl.first_step_feasible()):
            assert bool(possible) == qp_feasible(t), (name, x0)
            verdicts[bool(possible)] += 1
    assert verdicts[False] >= 20 and verdicts[True] >= 20


class CountingSolver(QPSolver):
    def __init__(self):
        self.inner, self.solves = make_solver("clarabel"), 0

    def setup(self, *a):
        self.inner.setup(*a)

    def update(self, *a):
        self.inner.update(*a)

    def solve(self):
        self.solves += 1
        return self.inner.solve()


def test_controller_reports_and_skips_infeasible_first_steps():
    ctrl = FOMController(solver_factory=CountingSolver)
    n_skipped = 0
    for x0, Xs, Us in near_bound_ticks(20):
        before = {k: s.solves for k, s in ctrl.solvers.items()}
        res = ctrl.control(x0, Xs, Us)
        verdicts = dict(zip(ctrl.families, ctrl.first_step_feasible()))
        for k, s in ctrl.solvers.items():
            skipped = res.statuses[k] == "primal infeasible (first step, not solved)"
            assert (s.solves == before[k]) == skipped
            assert skipped == (not verdicts[k])  # skipped exactly when the first step is infeasible
            if skipped:
                assert k in res.failed and np.isnan(res.costs[k])
            n_skipped += skipped
    assert n_skipped >= 5  # these ticks do have infeasible first steps (test above: 1 in 3)


def test_c_controller_gives_the_same_verdicts():
    from pushslider_cg.embedded.ccontroller import CFOMController

    ticks = near_bound_ticks(40, seed=11)
    py = FOMController()
    want = np.array([py.first_step_feasible() for x0, Xs, Us in ticks if py.prepare(x0, Xs, Us) is None])
    with CFOMController() as c:
        rep = c.replay(ticks)
    got = rep["status"] != -3
    assert np.array_equal(got, want)
    assert (~want).sum() >= 10
