"""The HPIPM backend (mpc/solvers/hpipm_backend.py) on the FOM's own QPs, against OSQP and Clarabel.

The QPs are every family's on curved, time-varying nominals (tests/independent.curved_nominal:
the slider turns, p_y* starts off the centre and slides), on a nominal at rest (u* = 0: the
degenerate QPs with u* on the v_n >= 0 bound), with and without partial condensing.  The
references are OSQP at eps 1e-9 with polish and Clarabel at 1e-10, both on the same QP in
characteristic units.  The closed loops' accuracy rule (line and targets, every tick) is the
slow test.
"""
from __future__ import annotations

import shutil

import numpy as np
import pytest
import scipy.sparse as sp

from independent import curved_nominal
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.embedded import hpipm_qp
from pushslider_cg.mpc.families import family_set, paper_families
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.mpc.qp import NU, NX
from pushslider_cg.mpc.solvers import make_solver
from pushslider_cg.mpc.solvers.hpipm_backend import HPIPMQPSolver, solver_for
from pushslider_cg.mpc.solvers.scaled import ScaledSolver

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None,
                                reason="HPIPM is built with a C compiler")
COST_REL, U0_ABS = 1e-6, 1e-6  # the accuracy rule (relative cost) and u_0 in m/s
BLOCKS = [5, 0]  # partial condensing to 5 stages; none


def hpipm_controller(settings, families=None, blocks=5):
    return FOMController(settings=settings, families=families, solver_for=solver_for(hpipm_qp, n_blocks=blocks))


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-12)


def measured(rng, Xs):
    return Xs[:, 0] + np.array([rng.normal(0, 2e-3), rng.normal(0, 4e-3), rng.normal(0, np.radians(5)),
                                rng.normal(0, 2e-3)])


@pytest.fixture(scope="module")
def cases():
    """(settings, families, ticks): the paper's families at N = 35 (curved nominals, sliding and
    not, and one at rest) and the two-phase families (sliding at later steps too) at N = 12."""
    rng = np.random.default_rng(24)
    out = []
    for N, fams, n in ((35, paper_families(35), 4), (12, family_set("ud3", 12), 3)):
        s = MPCSettings(N=N)
        ticks = []
        for i in range(n):
            Xs, Us, _ = curved_nominal(rng, N, s.h, sliding=i % 2 == 0)
            ticks.append((measured(rng, Xs), Xs, Us))
        if N == 35:  # at rest, off the centre: u* = 0 sits on v_n >= 0
            Xs, Us = np.tile([[0.1], [0.0], [0.3], [0.008]], (1, N + 1)), np.zeros((2, N))
            ticks.append((Xs[:, 0] + [0.0, 0.002, 0.02, 0.0], Xs, Us))
        out.append((s, fams, ticks))
    return out


def references(t):
    """(OSQP eps 1e-9 + polish, Clarabel 1e-10), each on t's QP in characteristic units."""
    osqp = make_solver("osqp", eps=1e-9, polish=True, max_iter=200000, scaling=0)
    cl = make_solver("clarabel", tol_gap_abs=1e-10, tol_gap_rel=1e-10, tol_feas=1e-10)
    out = []
    for s in (osqp, cl):
        s = ScaledSolver(s, t.units())
        s.setup(t.P, t.q, t.A(), t.l, t.u)
        out.append(s.solve())
    return out


def u0(z, N):
    return z[NX * N:NX * N + NU]


@pytest.mark.parametrize("blocks", BLOCKS)
def test_every_family_matches_osqp_and_clarabel_on_curved_nominals(cases, blocks):
    compared = 0
    for s, fams, ticks in cases:
        ctrl = hpipm_controller(s, fams, blocks)
        for x0, Xs, Us in ticks:
            ctrl.prepare(x0, Xs, Us)
            for name, t in ctrl.templates.items():
                r = ctrl.solve_family(name)
                for ref in references(t):
                    assert r.ok == ref.ok, (name, r.status, ref.status)
                    if not ref.ok:
                        continue
                    assert rel(r.cost, ref.cost) < COST_REL, (name, r.cost, ref.cost)
                    np.testing.assert_allclose(u0(r.z, s.N), u0(ref.z, s.N), rtol=0, atol=U0_ABS, err_msg=name)
                    compared += 1
    assert compared >= 2 * (5 * 3 + 3 * len(family_set("ud3", 12))) - 6  # (nearly) every QP is feasible


@pytest.mark.parametrize("blocks", BLOCKS)
def test_the_controller_picks_osqps_family_and_input(cases, blocks):
    for s, fams, ticks in cases:
        hp = hpipm_controller(s, fams, blocks)
        os_ = FOMController(settings=s, families=fams)
        for x0, Xs, Us in ticks:
            a, b = hp.control(x0, Xs, Us), os_.control(x0, Xs, Us)
            assert a.family == b.family and a.fallback is None and b.fallback is None
            np.testing.assert_allclose(a.u, b.u, rtol=0, atol=U0_ABS)
            assert a.statuses[a.family] == "SUCCESS"


def test_a_qp_whose_bounds_contradict_is_not_ok(cases):
    s, fams, ticks = cases[0]
    ctrl = hpipm_controller(s, fams)
    x0, Xs, Us = ticks[0]
    ctrl.prepare(x0, Xs, Us)
    for name, t in ctrl.templates.items():
        assert ctrl.solve_family(name).ok  # the pattern is set up, the QP feasible
        lo = t.l.copy()
        row = t.stage_layout().u_bound_rows[5, 1]
        lo[row] = t.u[row] + 0.01  # v_t of step 5 above its upper bound
        solver = ctrl.solvers[name]
        solver.update(t.Ax, lo, t.u)
        r = solver.solve()
        assert not r.ok and r.z is None and np.isnan(r.cost), (name, r.status)
        solver.update(t.Ax, t.l, t.u)
        assert solver.solve().ok  # and the next tick's QP is solved again


def test_a_hostile_nominal_is_reported_infeasible_and_the_controller_falls_back():
    """Contact beyond p_y_max by more than one step can move it: no family is feasible."""
    s = MPCSettings()
    ctrl = hpipm_controller(s)
    Xs, Us = np.zeros((4, s.N + 1)), np.zeros((2, s.N))
    Xs[0], Us[0] = 0.05 * s.h * np.arange(s.N + 1), 0.05
    x0 = np.array([0.0, 0.0, 0.0, 0.04])  # p_y_max = 0.0225; |v_t| h <= 3 mm per step
    ctrl.prepare(x0, Xs, Us)
    for name in ctrl.families:
        r = ctrl.solve_family(name)
        assert not r.ok and r.z is None, (name, r.status)
    res = ctrl.control(x0, Xs, Us)
    assert res.family is None and res.fallback is not None


def test_the_layout_covers_every_row_and_column_once(cases):
    for s, fams, ticks in cases:
        ctrl = FOMController(settings=s, families=fams)
        ctrl.prepare(*ticks[0])
        for t in ctrl.templates.values():
            L = t.stage_layout()
            rows = np.concatenate([L.dyn_rows.ravel(), L.cone_rows, L.u_bound_rows.ravel(), L.x_bound_rows])
            assert np.array_equal(np.sort(rows), np.arange(t.m))
            assert np.array_equal(np.sort(np.concatenate([L.x_cols.ravel(), L.u_cols.ravel()])), np.arange(t.nz))
            A = t.A().tocsr()
            for n in range(s.N):  # x_bar_{n+1}'s coefficient in step n's dynamics: a diagonal of ones
                block = A[L.dyn_rows[n]][:, L.x_cols[n]].toarray()
                np.testing.assert_array_equal(block, np.eye(NX))
            assert set(L.cone_steps) == set(range(s.N))


def test_a_qp_that_is_not_stage_wise_is_refused(cases):
    s, fams, ticks = cases[0]
    ctrl = FOMController(settings=s, families=fams)
    ctrl.prepare(*ticks[0])
    t = ctrl.templates["M1"]
    L = t.stage_layout()
    P = t.P.tolil()
    P[L.x_cols[0, 0], L.x_cols[3, 0]] = 1.0  # x_bar_1 with x_bar_4
    with pytest.raises(ValueError, match="couples stages"):
        HPIPMQPSolver(L, hpipm_qp).setup(P.tocsc(), t.q, t.A(), t.l, t.u)
    A = t.A().tolil()
    A[L.dyn_rows[2, 0], L.u_cols[5, 0]] = 1.0  # step 2's dynamics on u_bar_5
    with pytest.raises(ValueError, match="not stage-wise"):
        HPIPMQPSolver(L, hpipm_qp).setup(t.P, t.q, sp.csc_matrix(A), t.l, t.u)
    with pytest.raises(ValueError, match="stage layout"):
        HPIPMQPSolver(None, hpipm_qp)
    with pytest.raises(ValueError, match="OCPQP and HPIPMSolver"):
        HPIPMQPSolver(L, object())
    with pytest.raises(ValueError, match="solver_factory or solver_for"):
        FOMController(settings=s, families=fams, solver_factory=lambda: None, solver_for=solver_for(hpipm_qp))


# --------------------------------------------------------------------------- the closed loops
@pytest.fixture(scope="module")
def closed_loops():
    from pushslider_cg.bench import replay_states

    return {sc: replay_states(sc, MPCSettings()) for sc in ("line", "targets")}


@pytest.mark.slow
@pytest.mark.parametrize("blocks", BLOCKS)
def test_the_accuracy_rule_on_the_closed_loops(closed_loops, blocks):
    """Every QP of the line's and the targets' closed loops (recorded with OSQP): the cost
    within 1e-6 of Clarabel at 1e-10, never a failure where Clarabel solves, and the same
    winning family as OSQP (the controller's defaults) on >= 99.9 % of the ticks."""
    s = MPCSettings()
    hp = hpipm_controller(s, blocks=blocks)
    os_ = FOMController(settings=s)
    cl = {k: ScaledSolver(make_solver("clarabel", tol_gap_abs=1e-10, tol_gap_rel=1e-10, tol_feas=1e-10), t.units())
          for k, t in hp.templates.items()}
    worst, same, ticks, iters = 0.0, 0, 0, []
    for calls in closed_loops.values():
        for x0, Xs, Us in calls:
            a, b = hp.control(x0, Xs, Us), os_.control(x0, Xs, Us)
            ticks += 1
            same += a.family == b.family
            for name, t in hp.templates.items():
                if a.statuses[name].startswith("primal infeasible (first step"):
                    continue
                cl[name].setup(t.P, t.q, t.A(), t.l, t.u)
                ref = cl[name].solve()
                if ref.ok:
                    assert a.statuses[name] == "SUCCESS", (name, a.statuses[name])
                    worst = max(worst, rel(a.costs[name], ref.cost))
                    iters.append(a.iterations[name])
    print(f"\n{ticks} ticks, n_blocks = {blocks}: worst relative cost {worst:.2e}, same family {same}, "
          f"iterations median {np.median(iters):.0f} max {max(iters)}")
    assert worst < COST_REL
    assert same >= 0.999 * ticks
