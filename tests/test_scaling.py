"""The unit-scaled QP (qp.QPUnits, solvers.scaled.ScaledSolver) is the same QP.

Checked against an independent solve of the unscaled QP (Clarabel, interior point, SI
units) and against the scaling written out as dense matrices.
"""
import numpy as np
import pytest

from conftest import line_nominal
from pushslider_cg.mpc.fom import FOMController, family_solver
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.mpc.solvers import make_solver
from pushslider_cg.mpc.solvers.scaled import ScaledSolver


@pytest.fixture(scope="module")
def perturbed_tick():
    """A tick after the paper's line perturbation: every family active, bounds touched."""
    s = MPCSettings()
    ctrl = FOMController(settings=s)
    Xs, Us = line_nominal(1.5, s.N, s.h)
    x0 = Xs[:, 0] + np.array([0.0, 0.01, np.radians(15.0), 0.004])
    ctrl.prepare(x0, Xs, Us)
    return ctrl


def test_units_are_positive_and_cover_every_row_and_column(perturbed_tick):
    for t in perturbed_tick.templates.values():
        un = t.units()
        assert un.row.shape == (t.m,) and un.col.shape == (t.nz,)
        assert np.all(un.row > 0) and np.all(un.col > 0) and un.cost > 0


def test_scaled_problem_is_E_A_D(perturbed_tick):
    t = perturbed_tick.templates["M1"]
    un = t.units()
    sc = ScaledSolver(make_solver("osqp"), un)
    P, q, A, l, u = sc.scaled_problem(t.P, t.q, t.A(), t.l, t.u)
    E, D = np.diag(1.0 / un.row), np.diag(un.col)
    np.testing.assert_allclose(A.toarray(), E @ t.A().toarray() @ D, rtol=1e-15, atol=0)
    np.testing.assert_allclose(P.toarray(), D @ t.P.toarray() @ D / un.cost, rtol=1e-15, atol=0)
    np.testing.assert_allclose(l, t.l / un.row, rtol=1e-15)
    np.testing.assert_allclose(u, t.u / un.row, rtol=1e-15)
    # the largest input weight is one unit of cost
    assert np.isclose(P.diagonal()[4 * t.N:].max(), 1.0)


@pytest.mark.parametrize("family", ["M1", "M2", "M3"])
def test_scaled_osqp_solves_the_unscaled_qp(perturbed_tick, family):
    """OSQP on the unit-scaled QP against Clarabel on the QP in SI units."""
    t = perturbed_tick.templates[family]
    scaled = ScaledSolver(make_solver("osqp", eps=1e-9, polish=True, scaling=0, max_iter=20000), t.units())
    scaled.setup(t.P, t.q, t.A(), t.l, t.u)
    ref = make_solver("clarabel")
    ref.setup(t.P, t.q, t.A(), t.l, t.u)
    a, b = scaled.solve(), ref.solve()
    assert a.ok and b.ok, (a.status, b.status)
    assert abs(a.cost - b.cost) <= 1e-6 * abs(b.cost)
    n_u = 2 * t.N
    np.testing.assert_allclose(a.z[-n_u:], b.z[-n_u:], atol=1e-6)  # inputs, m/s
    Az = t.A() @ a.z  # the SI-unit constraints hold at the returned (unscaled) solution
    assert np.all(Az >= t.l - 1e-7) and np.all(Az <= t.u + 1e-7)


def test_update_path_equals_setup_path(perturbed_tick):
    """Per-tick updates scale the new numbers exactly as a fresh setup would."""
    ctrl = perturbed_tick
    t = ctrl.templates["M3"]
    first = family_solver(ctrl.settings, t)
    first.setup(t.P, t.q, t.A(), t.l, t.u)
    first.solve()
    s = ctrl.settings
    Xs, Us = line_nominal(2.0, s.N, s.h)
    ctrl.prepare(Xs[:, 0] + np.array([0.0, -0.004, np.radians(-5.0), -0.002]), Xs, Us)
    first.update(t.Ax, t.l, t.u)
    fresh = family_solver(ctrl.settings, t)
    fresh.setup(t.P, t.q, t.A(), t.l, t.u)
    np.testing.assert_array_equal(first._Ax, fresh.scaled_problem(t.P, t.q, t.A(), t.l, t.u)[2].data)
    np.testing.assert_array_equal(first._l, first._row * t.l)
    ra, rb = first.solve(), fresh.solve()
    assert ra.ok and rb.ok
    assert abs(ra.cost - rb.cost) <= 1e-3 * abs(rb.cost)  # warm against cold start, eps 1e-5


def test_mismatched_units_are_refused(perturbed_tick):
    t1, t3 = perturbed_tick.templates["M1"], perturbed_tick.templates["M3"]
    s = ScaledSolver(make_solver("osqp"), t1.units())
    assert t1.m == t3.m - 1  # M1 has one cone row at step 0, M3 two
    with pytest.raises(ValueError, match="does not match its units"):
        s.setup(t3.P, t3.q, t3.A(), t3.l, t3.u)
    s.setup(t1.P, t1.q, t1.A(), t1.l, t1.u)  # its own QP is accepted


def test_osqp_scaling_setting_is_validated():
    with pytest.raises(ValueError, match="osqp_scaling must be one of .*'equilibrate'"):
        MPCSettings(osqp_scaling="equilibrate")


def test_ruiz_and_units_pick_the_same_inputs():
    """The two scalings are two routes to one QP: on a perturbed line tick sequence the
    applied inputs agree to the solver tolerance."""
    s = MPCSettings(osqp_eps=1e-7)
    a, b = FOMController(settings=s), FOMController(settings=s.with_(osqp_scaling="ruiz"))
    for k in range(15):
        Xs, Us = line_nominal(1.5 + k * s.h, s.N, s.h)
        x0 = Xs[:, 0] + np.array([0.0, 0.008 - 0.0004 * k, np.radians(12.0 - 0.6 * k), 0.001])
        ra, rb = a.control(x0, Xs, Us), b.control(x0, Xs, Us)
        assert ra.family == rb.family
        assert np.abs(ra.u - rb.u).max() < 1e-5, (k, ra.u, rb.u)
