"""Every family's QP on curved, time-varying nominals, against a QP built from scratch.

The nominals (tests/independent.py) are Euler steps of the hybrid SX dynamics with
varying inputs: the slider turns, p_y* starts off the centre and moves along sliding
segments.  On a straight nominal with p_y* = 0 and constant theta* every step looks the
same, so an index mix-up along the horizon (a step linearised at the wrong nominal
state, a bound shifted by one step) gives the same numbers; here it does not.
"""
import numpy as np
import pytest

from independent import curved_nominal, family_qp, solve_qp
from pushslider_cg.mpc.families import family_set, paper_families
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import MPCSettings


def measured(rng, Xs):
    return Xs[:, 0] + np.array([rng.normal(0, 2e-3), rng.normal(0, 4e-3), rng.normal(0, np.radians(5)),
                                rng.normal(0, 2e-3)])


@pytest.fixture(scope="module")
def cases():
    """(settings, families, ticks): the paper's families at N = 35 and the two-phase
    families (sliding at later steps too) at N = 12."""
    rng = np.random.default_rng(2016)
    out = []
    for N, fams, n in ((35, paper_families(35), 4), (12, family_set("ud3", 12), 4)):
        s = MPCSettings(N=N)
        ticks = []
        for i in range(n):
            Xs, Us, modes = curved_nominal(rng, N, s.h, sliding=i % 2 == 0)
            ticks.append((measured(rng, Xs), Xs, Us, modes))
        out.append((s, fams, ticks))
    return out


def test_the_nominals_are_curved(cases):
    """The property the other tests rely on: theta* turns, p_y* is off-centre and moves."""
    for s, _, ticks in cases:
        for x0, Xs, Us, modes in ticks:
            assert np.ptp(Xs[2]) > np.radians(3) and abs(Xs[3, 0]) > 2e-3
            assert np.all(np.abs(Xs[3]) < s.p_y_max)
        assert any(np.ptp(Xs[3]) > 2e-3 and {"slide_up", "slide_down"} & set(modes) for _, Xs, _, modes in ticks)
        assert any(set(modes) == {"stick"} for *_, modes in ticks)


def test_every_row_of_every_family_matches_the_qp_built_from_the_model(cases):
    for s, fams, ticks in cases:
        ctrl = FOMController(settings=s, families=fams)
        for x0, Xs, Us, _ in ticks:
            ctrl.prepare(x0, Xs, Us)
            for name, t in ctrl.templates.items():
                P, A, lo, up = family_qp(ctrl.families[name], x0, Xs, Us, s)
                assert t.m == A.shape[0], name
                np.testing.assert_allclose(t.P.toarray(), P, rtol=0, atol=0, err_msg=name)
                np.testing.assert_allclose(t.A().toarray(), A, rtol=1e-11, atol=1e-13, err_msg=name)
                for got, want in ((t.l, lo), (t.u, up)):
                    assert np.array_equal(np.isinf(got), np.isinf(want)), name
                    fin = np.isfinite(want)
                    np.testing.assert_allclose(got[fin], want[fin], rtol=1e-11, atol=1e-13, err_msg=name)


def test_solutions_are_the_optima_of_the_independent_qp(cases):
    """Each family's solution (Clarabel, through the controller) is feasible for the QP
    built from scratch and its cost is that QP's optimum (Clarabel called directly)."""
    for s, fams, ticks in cases[:1]:
        ctrl = FOMController(settings=s.with_(solver="clarabel"), families=fams)
        solved = 0
        for x0, Xs, Us, _ in ticks:
            res = ctrl.control(x0, Xs, Us)
            for name in fams:
                P, A, lo, up = family_qp(ctrl.families[name], x0, Xs, Us, s)
                ref = solve_qp(P, A, lo, up)
                r = ctrl.solve_family(name)
                assert r.ok == (ref is not None), (name, r.status)
                if ref is None:
                    continue
                Az = A @ r.z
                assert np.all(Az >= lo - 1e-7) and np.all(Az <= up + 1e-7), name
                assert r.cost == pytest.approx(ref[1], rel=1e-5, abs=1e-9), name
                assert res.costs[name] == pytest.approx(ref[1], rel=1e-5, abs=1e-9), name
                solved += 1
        assert solved >= 8


def test_c_tick_agrees_with_python_on_curved_nominals(cases):
    import shutil

    if shutil.which("gcc") is None:
        pytest.skip("gcc is needed to build the C controller")
    from pushslider_cg.embedded.ccontroller import CFOMController

    s, fams, ticks = cases[0]
    rng = np.random.default_rng(7)
    more = []
    for i in range(12):
        Xs, Us, _ = curved_nominal(rng, s.N, s.h, sliding=i % 2 == 1)
        more.append((measured(rng, Xs), Xs, Us))
    bound_active = 0
    for settings in (s, s.with_(p_y_max=0.01)):  # p_y_max is a run-time setting: the contact bounds bind
        py = FOMController(settings=settings)
        with CFOMController(settings=settings) as c:
            for x0, Xs, Us in [t[:3] for t in ticks] + more:
                a, b = py.control(x0, Xs, Us), c.control(x0, Xs, Us)
                assert a.family == b.family and a.fallback == b.fallback, (a.costs, b.costs)
                assert np.abs(a.u - b.u).max() <= 1e-5, (a.u, b.u)
                for k in py.families:
                    assert (a.statuses[k] == "solved") == (b.statuses[k] == "solved"), (k, a.statuses, b.statuses)
                    if a.statuses[k] == "solved":
                        assert b.costs[k] == pytest.approx(a.costs[k], rel=1e-4, abs=1e-9), k
                if a.x_bar is not None:
                    bound_active += np.any(np.abs(Xs[3, 1:] + a.x_bar[3]) > settings.p_y_max - 1e-6)
    assert bound_active >= 3, bound_active
