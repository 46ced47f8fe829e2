"""The perspective relaxation of the many-block MIQP tree (perspective.py) against
independent computations: every schedule's QP solved by Clarabel (the exhaustive
reference of tests/test_bnb.py).

* a node's certified bound is never above the least schedule cost of its subtree, on
  random nodes with single modes, mode sets and free steps;
* a node with every step fixed is exactly that schedule's QP (so the perspective cost is
  the schedule's cost, not a multiple of it);
* the bound is the relaxation's optimum to solver accuracy (the certificate is not loose)
  and, summed over the random nodes, above the hull relaxation's;
* the search on it gives the same optimum as the hull search, with fewer relaxations.
"""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from pushslider_cg.miqp import bnb
from pushslider_cg.mpc.families import paper_families
from pushslider_cg.miqp import MIQPSettings
from pushslider_cg.dynamics.model import NMODES
from pushslider_cg.dynamics.params import MPCSettings
from test_bnb import Enumeration, _setup, _states


def _allowed(k):
    return tuple(range(NMODES)) if k is None else ((k,) if isinstance(k, int) else tuple(k))


def _subtree_min(costs, key):
    sets = [_allowed(k) for k in key]
    return min((c for s, c in costs.items() if all(m in st for m, st in zip(s, sets))), default=np.inf)


def _random_key(rng, N):
    key = []
    for _ in range(N):
        r = rng.random()
        if r < 0.4:
            key.append(None)
        elif r < 0.75:
            key.append(int(rng.integers(0, NMODES)))
        else:
            pair = tuple(sorted(rng.choice(NMODES, 2, replace=False).tolist()))
            key.append(pair)
    return tuple(key)


@pytest.fixture(scope="module")
def n5():
    N = 5
    s, fom, uni = _setup(N, (1,) * N, engine="universal")  # 243 schedules: else the small engine
    assert uni.engine == "universal" and uni._persp is not None
    enum = Enumeration(s, fom.data, list(itertools.product(range(NMODES), repeat=N)))
    return N, s, fom, uni, enum


def test_bound_never_above_its_subtree_optimum_and_tighter_than_the_hull(n5):
    N, s, fom, uni, enum = n5
    rng = np.random.default_rng(3)
    checked = tight = 0
    sum_persp = sum_hull = 0.0
    loss = []  # 1 - certified bound / relaxation optimum
    for x0, Xs, Us in _states(21, 4, N, scale=1.5):
        fom.prepare(x0, Xs, Us)
        costs = enum.costs()
        uni.solve(paper_families(N))  # this tick's numbers
        lo, hi = uni.col_box(uni._uqp)
        for _ in range(10):
            key = _random_key(rng, N)
            true = _subtree_min(costs, key)
            out = uni._persp.solve(key, lo, hi, np.inf)
            assert out.lb <= true * (1 + 1e-9) + 1e-14, (key, out.lb, true)
            if out.status == "optimal":
                # the certificate is the optimum to solver accuracy, never above it
                assert out.lb <= out.value * (1 + 1e-7) + 1e-14
                if out.value > 1e-8:
                    loss.append(1 - out.lb / out.value)
                tight += np.isfinite(true) and true > 1e-8 and out.lb >= 0.9 * true
            if np.isfinite(true) and all(k is None or isinstance(k, int) for k in key) and true > 1e-8:
                h = uni._solve_universal(key, None, refine=True)  # the hull QP of the same node
                if h.status == "optimal":
                    sum_persp += min(out.lb, true) / true
                    sum_hull += min(h.lb, true) / true
            checked += 1
    assert checked == 40 and tight >= 8
    # the certificate loses ~1e-9 typically, <= 1.2e-5 where Clarabel stops at "almost solved"
    assert np.median(loss) < 1e-7 and max(loss) < 3e-5, (np.median(loss), max(loss))
    assert sum_persp > sum_hull > 0  # the perspective cost is what makes the bound tight


def test_a_node_with_every_step_fixed_is_that_schedules_qp(n5):
    N, s, fom, uni, enum = n5
    rng = np.random.default_rng(5)
    seen = 0
    for x0, Xs, Us in _states(8, 3, N, scale=1.5):
        fom.prepare(x0, Xs, Us)
        costs = enum.costs()
        uni.solve(paper_families(N))
        lo, hi = uni.col_box(uni._uqp)
        feasible = [sc for sc, c in costs.items() if np.isfinite(c) and c > 1e-8]
        for i in rng.choice(len(feasible), 4, replace=False):
            sc = feasible[int(i)]
            out = uni._persp.solve(tuple(sc), lo, hi, np.inf)
            assert out.status == "optimal"
            assert out.value == pytest.approx(costs[sc], rel=1e-6, abs=1e-12)
            assert out.lb == pytest.approx(costs[sc], rel=1e-5, abs=1e-12)
            seen += 1
    assert seen == 12


def test_search_on_it_equals_the_hull_search_with_fewer_relaxations():
    # N = 6 (729 schedules) is a real search and keeps the gap wide on each state (e.g. 23 nodes against
    # 192); N = 8 took ~5 s of the default run for the same verdicts
    N = 6
    s, fom, persp = _setup(N, (1,) * N)
    hull = bnb.BnBSolver(s, fom.data, (1,) * N, relaxation="hull")
    n_p = n_h = 0
    for x0, Xs, Us in _states(31, 4, N, scale=1.5):
        fom.prepare(x0, Xs, Us)
        rp = persp.solve(paper_families(N))
        rh = hull.solve(paper_families(N))
        assert rp.status == rh.status == "optimal"
        assert rp.cost == pytest.approx(rh.cost, rel=1e-6, abs=1e-12)
        n_p += rp.nodes
        n_h += rh.nodes
    assert n_p < n_h


def test_relaxation_choice_is_checked():
    s, fom, _ = _setup(4, (1,) * 4)
    with pytest.raises(ValueError, match="relaxation must be one of"):
        bnb.BnBSolver(s, fom.data, (1,) * 4, relaxation="cuts")


def test_branching_partitions_the_node_exactly():
    """Both rules (first deviation from the incumbent, heaviest mode against the rest): every
    schedule of the node is in exactly one child, none outside it (a gap would lose the
    optimum, an overlap only time); the first-step check drops step-0 modes it rules out."""
    rng = np.random.default_rng(9)
    N = 5
    for trial in range(200):
        key = _random_key(rng, N)
        sets = [_allowed(k) for k in key]
        free = [b for b in range(N) if len(sets[b]) > 1]
        if not free:
            continue
        lam = {b: rng.dirichlet(np.ones(NMODES)) * np.array([j in sets[b] for j in range(NMODES)]) for b in free}
        if trial % 3 == 0:  # near a vertex: the deviation rule
            inc_modes = [int(rng.choice(sets[b])) for b in range(N)]
            for b in free:
                lam[b] = np.full(NMODES, 0.0)
                lam[b][inc_modes[b]] = 0.9
                others = [j for j in sets[b] if j != inc_modes[b]]
                lam[b][others[0]] = 0.1
        else:
            inc_modes = [int(rng.choice(sets[b])) for b in range(N)] if rng.random() < 0.5 else None
        frac = {b: 1.0 - lam[b].max() for b in free}
        fs_ok = [True, rng.random() < 0.7, True]
        stats = {"fs": 0}
        kids = bnb.BnBSolver._children(key, sets, free, frac, lam, inc_modes, fs_ok, stats)
        kid_sets = [[_allowed(k) for k in ch] for ch, _ in kids]
        for sch in itertools.product(*sets):
            inside = sum(all(m in st for m, st in zip(sch, ks)) for ks in kid_sets)
            assert inside <= 1, (key, sch, kids)  # no overlap
            if fs_ok[sch[0]]:
                assert inside == 1, (key, sch, kids)  # no schedule the first step allows is lost
        for ks in kid_sets:  # children only narrow the node
            assert all(set(c) <= set(p) for c, p in zip(ks, sets))


def test_a_cold_leaf_that_needs_more_iterations_still_becomes_the_incumbent():
    """A tick of the paper's targets run (t = 5.16 s: heading 97 deg off the straight nominal
    to the next target, p_y just beyond its bound): the schedule QPs met for the first time
    do not converge in OSQP's first 150 iterations.  The search must still take the FOM
    family's point as its incumbent: without that it ran 9000 QPs in 20 s and returned a
    schedule 5 % worse than the FOM's.  Reference: the paper families by Clarabel."""
    from pushslider_cg.mpc.fom import FOMController
    from pushslider_cg.miqp import MIQPController
    from pushslider_cg.simulation.scenarios import straight_nominal
    from pushslider_cg.mpc.solvers import make_solver

    N = 10
    s = MPCSettings(v_t_max=0.3)
    x0 = np.array([0.22526692415117847, -0.1118467207638784, -0.1476139413865305, -0.022529669954286506])
    Xs, Us = straight_nominal(x0[:2], 1.5494646708726396, 0.05, N, s.h)
    mc = MIQPController(settings=s, miqp=MIQPSettings(N=N, blocks="none", time_limit_s=5.0))
    mc.control(x0, Xs, Us)
    res = mc.last_bnb
    fr = FOMController(settings=s.with_(N=N), families=paper_families(N),
                       solver_factory=lambda: make_solver("clarabel")).control(x0, Xs, Us)
    best = min(c for c in fr.costs.values() if np.isfinite(c))
    assert res.status == "optimal" and res.solve_time_s < 2.0, (res.status, res.solve_time_s)
    assert res.cost <= best * (1 + 1e-6)
    assert res.seed_costs["M1"] == pytest.approx(fr.costs["M1"], rel=1e-6)  # the cold seed was solved
    # Bonmin's point on this tick (MIQPSettings(solver="bonmin", time_limit_s=40): 49.2487044 at its limit,
    # schedule 1 2 2 2 2 2 2 2 0 2); the search's proven optimum is never above it (49.1601)
    assert res.cost <= 49.2487044 * (1 + 1e-6)
