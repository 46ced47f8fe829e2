"""Branch and bound over mode schedules (bnb.py) against independent computations.

* its optimum against an exhaustive enumeration (one Clarabel QP per schedule, 3^N of them)
  on small unblocked horizons, and against every schedule of a blocked horizon;
* never worse than the best FOM family;
* each node's relaxation bound (the certified one, and the relaxation's exact optimum by
  Clarabel) never above the true optimum of its subtree, on random nodes;
* the state box contains every schedule's optimal trajectory;
* the node and time limits are respected and reported.
No Bonmin: the MIQP through Bonmin is the reference of tests/test_miqp*.py and of compare.
"""
from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from conftest import line_nominal
from pushslider_cg.miqp import bnb
from pushslider_cg.mpc.families import k_step_families, paper_families
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.mpc.qp import QPTemplate, parse_schedule
from pushslider_cg.miqp import MIQPController, MIQPSettings
from pushslider_cg.dynamics.model import MODES, NMODES
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.mpc.qp import QPTemplate
from pushslider_cg.mpc.solvers import make_solver

H = 0.03


def _states(seed: int, n: int, N: int, scale: float = 1.0):
    """Random measured states near a line nominal at random times (and the nominal)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        Xs, Us = line_nominal(rng.uniform(0.0, 4.0), N, H)
        d = scale * np.array([rng.normal(0, 2e-3), rng.normal(0, 5e-3), rng.normal(0, math.radians(6)),
                              np.clip(rng.normal(0, 4e-3), -0.012, 0.012)])
        out.append((Xs[:, 0] + d, Xs, Us))
    return out


class Enumeration:
    """Every schedule's QP (QPTemplate) solved by Clarabel: the exhaustive reference."""

    def __init__(self, settings, data, schedules):
        self.data = data
        self.templates = {s: QPTemplate(s, settings, data) for s in schedules}

    def costs(self) -> dict:
        out = {}
        for s, t in self.templates.items():
            t.update(self.data)
            solver = make_solver("clarabel")
            solver.setup(t.P, t.q, t.A(), t.l, t.u)
            r = solver.solve()
            out[s] = r.cost if r.ok else np.inf
        return out


def _setup(N, blocks, **kw):
    s = MPCSettings().with_(N=N)
    fom = FOMController(settings=s)
    return s, fom, bnb.BnBSolver(s, fom.data, blocks, **kw)


@pytest.mark.parametrize("N, seed, n", [(4, 1, 6), (5, 2, 3), (6, 3, 1)])
def test_optimum_equals_exhaustive_enumeration_unblocked(N, seed, n):
    s, fom, solver = _setup(N, (1,) * N)
    assert solver.engine == "universal" if NMODES ** N > bnb.SMALL_TREE else solver.engine == "small"
    enum = Enumeration(s, fom.data, list(itertools.product(range(NMODES), repeat=N)))
    nontrivial = 0
    for x0, Xs, Us in _states(seed, n, N, scale=1.5):
        fom.prepare(x0, Xs, Us)
        res = solver.solve(paper_families(N))
        costs = enum.costs()
        best = min(costs, key=costs.get)
        assert res.status == "optimal", res
        assert res.cost == pytest.approx(costs[best], rel=1e-6, abs=1e-12)
        # its schedule's own QP has that cost (the point is that schedule's optimum)
        assert costs[res.schedule] == pytest.approx(res.cost, rel=1e-6, abs=1e-12)
        assert res.bound <= costs[best] * (1 + 1e-9) + 1e-15
        nontrivial += costs[best] > 1e-8
        if N == 4:  # the universal engine on the same tree gives the same answer
            u = bnb.BnBSolver(s, fom.data, (1,) * N, engine="universal")
            ru = u.solve(paper_families(N))
            assert ru.status == "optimal" and ru.cost == pytest.approx(costs[best], rel=1e-6, abs=1e-12)
    assert nontrivial >= 1


def test_blocked_optimum_is_the_best_schedule_and_never_worse_than_fom():
    N, blocks = 12, (1, 1, 10)
    s, fom, solver = _setup(N, blocks)
    enum = Enumeration(s, fom.data, bnb.block_schedules(blocks))
    fams = {**paper_families(N), **{k: v for k, v in k_step_families(N, 3).items()}}
    ref_fom = FOMController(settings=s, families=fams, solver_factory=lambda: make_solver("clarabel"))
    for x0, Xs, Us in _states(5, 4, N, scale=1.5):
        fom.prepare(x0, Xs, Us)
        res = solver.solve(paper_families(N))
        costs = enum.costs()
        assert res.status == "optimal"
        assert res.cost == pytest.approx(min(costs.values()), rel=1e-6, abs=1e-12)
        cold = bnb.BnBSolver(s, fom.data, blocks).solve({})  # no seed, no previous tick: no incumbent at first
        assert cold.status == "optimal" and cold.cost == pytest.approx(res.cost, rel=1e-6, abs=1e-12)
        fr = ref_fom.control(x0, Xs, Us)  # the FOM families (up to 3 sliding steps: some not in the blocks)
        assert res.cost <= fr.costs[fr.family] * (1 + 1e-6) + 1e-12 or not bnb.representable(
            [MODES.index(m) for m in fams[fr.family]], blocks)
        rep = [k for k, v in fams.items() if bnb.representable([MODES.index(m) for m in v], blocks)]
        assert res.cost <= min(fr.costs[k] for k in rep) * (1 + 1e-6) + 1e-12


def _subtree_min(costs, key):
    return min((c for s, c in costs.items() if all(m is None or m == sm for m, sm in zip(key, s))), default=np.inf)


def test_relaxation_bound_never_above_its_subtree_optimum():
    """Random nodes of both engines: the certified bound and the relaxation's exact value
    (Clarabel on the node QP) are <= the least leaf cost below the node."""
    rng = np.random.default_rng(7)
    N = 5
    s, fom, small = _setup(N, (1, 1, 3))
    uni = bnb.BnBSolver(s, fom.data, (1,) * N, engine="universal")
    enum_u = Enumeration(s, fom.data, list(itertools.product(range(NMODES), repeat=N)))
    enum_b = {sch: None for sch in bnb.block_schedules((1, 1, 3))}
    checked = tight = 0
    for x0, Xs, Us in _states(11, 4, N, scale=1.5):
        fom.prepare(x0, Xs, Us)
        costs = enum_u.costs()
        for solver in (small, uni):
            solver.solve(paper_families(N))  # fills the tick's numbers
            for _ in range(6):
                if solver is uni:
                    d = int(rng.integers(0, N))
                    key = tuple(int(m) for m in rng.integers(0, NMODES, d)) + (None,) * (N - d)
                    out = solver._solve_universal(key, None)
                    q, l, u = solver._uqp, solver._usolver.lh / solver._usolver.rf, solver._usolver.uh / solver._usolver.rf
                    ref = {sc: c for sc, c in costs.items()}
                else:
                    key = (None, None, int(rng.integers(0, NMODES))) if rng.random() < 0.5 else \
                        (int(rng.integers(0, NMODES)), None, int(rng.integers(0, NMODES)))
                    out = solver._solve_small(key, False)
                    q = solver._nodes[key][0]
                    l, u = q.l, q.u
                    ref = {sc: costs[sc] for sc in enum_b}
                    key = tuple(key[0:1]) + (key[1],) + (key[2],) * 3  # per step
                true = _subtree_min(ref, key)
                assert out.lb <= true * (1 + 1e-9) + 1e-14, (key, out.lb, true)
                # the relaxation's own optimum, by an independent solver, is a bound too
                cl = make_solver("clarabel")
                import scipy.sparse as sp

                cl.setup(sp.diags(q.P_diag, format="csc"), np.zeros(q.ncol), q.A(), l, u)
                r = cl.solve()
                if r.ok:
                    assert r.cost <= true * (1 + 1e-7) + 1e-12, (key, r.cost, true)
                    assert out.lb <= r.cost * (1 + 1e-6) + 1e-12
                    tight += np.isfinite(true) and true > 1e-8 and r.cost >= 0.5 * true
                else:
                    assert not np.isfinite(true)
                checked += 1
    assert checked >= 40 and tight >= 5


def test_leaf_of_the_node_qp_is_the_schedule_qp():
    """All weights fixed: the hull QP (copies of the unchosen modes pinned to 0) has exactly
    the schedule's QP optimum (Clarabel on the QPTemplate)."""
    N = 6
    s, fom, uni = _setup(N, (1,) * N)
    rng = np.random.default_rng(3)
    for x0, Xs, Us in _states(4, 3, N):
        fom.prepare(x0, Xs, Us)
        uni.solve(paper_families(N))
        for _ in range(3):
            sched = tuple(int(m) for m in rng.choice(NMODES, N, p=[0.7, 0.15, 0.15]))
            out = uni._solve_universal(sched, None, refine=True)
            r = _schedule_qp_by_clarabel(sched, s, fom.data)
            if r.ok:
                assert out.status == "optimal" and out.cost == pytest.approx(r.cost, rel=1e-6, abs=1e-12)
                assert out.lb <= r.cost * (1 + 1e-9) + 1e-15
            else:
                assert out.status != "optimal"


def _schedule_qp_by_clarabel(sched, settings, data):
    """One schedule's QP at this tick's data, solved by Clarabel (the exact reference)."""
    t = QPTemplate(sched, settings, data)
    t.update(data)
    cl = make_solver("clarabel")
    cl.setup(t.P, t.q, t.A(), t.l, t.u)
    return cl.solve()


def test_reach_box_holds_every_schedule_trajectory():
    N = 8
    s = MPCSettings().with_(N=N)
    fom = FOMController(settings=s)
    rng = np.random.default_rng(9)
    for x0, Xs, Us in _states(21, 3, N, scale=1.5):
        fom.prepare(x0, Xs, Us)
        lo, hi = bnb.reach_box(fom.data, s)
        for _ in range(8):
            sched = tuple(int(m) for m in rng.integers(0, NMODES, N))
            r = _schedule_qp_by_clarabel(sched, s, fom.data)
            if r.ok:
                x = r.z[: 4 * N].reshape(N, 4)
                assert np.all(x >= lo - 1e-7) and np.all(x <= hi + 1e-7)


@pytest.mark.slow
def test_limits_are_respected_and_reported():
    N = 10
    s, fom, solver = _setup(N, (1,) * N, node_limit=5)
    x0, Xs, Us = _states(31, 1, N, scale=2.0)[0]
    fom.prepare(x0, Xs, Us)
    res = solver.solve(paper_families(N))
    assert res.status == "limit"
    assert res.nodes <= 5 + 2  # the limit, then the incumbent's refinement
    assert res.ok and np.isfinite(res.cost) and 0 <= res.bound <= res.cost and 0 < res.gap <= 1
    # the same tick without limit: proven, and no better than the incumbent found
    full = bnb.BnBSolver(s, fom.data, (1,) * N).solve(paper_families(N))
    assert full.status == "optimal" and full.cost <= res.cost * (1 + 1e-9)
    assert full.cost >= res.bound * (1 - 1e-9)
    quick = bnb.BnBSolver(s, fom.data, (1,) * N, time_limit_s=1e-6).solve(paper_families(N))
    assert quick.status == "limit" and quick.solve_time_s < 0.5


def test_controller_counts_proven_ticks_and_settings_are_checked():
    ctl = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=8))  # solver "bnb" by default
    assert ctl.miqp.solver == "bnb" and ctl.blocks == (1, 1, 6)
    for x0, Xs, Us in _states(41, 3, 8):
        r = ctl.control(x0, Xs, Us)
        assert r.fallback is None and r.statuses["miqp"] == "optimal"
        assert r.costs["miqp"] <= min(v for k, v in r.costs.items() if k.startswith("fom:")) * (1 + 1e-6) + 1e-12
    assert ctl.miqp_proven == 3 and ctl.miqp_limited == 0
    for bad, match in [({"solver": "gurobi"}, "solver"), ({"node_limit": 0}, "node_limit"),
                       ({"gap_rel": 1.5}, "gap_rel")]:
        with pytest.raises(ValueError, match=match):
            MIQPSettings(**bad)


def test_bounds_prune_the_tree():
    """N = 6 unblocked (729 schedules), the universal engine from the paper's families: the
    optimum is proven with a few dozen QPs at most (measured 8-10, 3-4 leaves): the bounds prune
    the tree (test_module_mutants.py checks the rule node by node)."""
    N = 6
    s, fom, solver = _setup(N, (1,) * N, engine="universal")
    for x0, Xs, Us in _states(3, 3, N, scale=1.5):
        fom.prepare(x0, Xs, Us)
        r = solver.solve(paper_families(N))
        assert r.status == "optimal" and r.nodes < 60 and r.leaves < 30, (r.nodes, r.leaves)


def test_at_its_deadline_the_search_returns_the_best_point_it_has():
    """time_limit_s is a deadline for the whole search, every QP in it included: a deadline
    already past leaves the first seed's point (not proven; the QPs that look for a first point
    are not cut, or the tick would fall back on the FOM), one seed QP and its cut re-solve;
    a later deadline, the search proven as without one."""
    import time

    N = 12
    s, fom, solver = _setup(N, (1,) * N)
    x0, Xs, Us = _states(31, 1, N, scale=2.0)[0]
    fom.prepare(x0, Xs, Us)
    seeds = paper_families(N)
    res = solver.solve(seeds, deadline=time.perf_counter())
    assert res.status == "limit" and res.ok and res.nodes <= 2, res
    first = next(iter(seeds.values()))
    assert tuple(res.schedule) == tuple(parse_schedule(first, N))
    full = bnb.BnBSolver(s, fom.data, (1,) * N).solve(seeds)
    assert full.status == "optimal" and full.cost <= res.cost * (1 + 1e-9)
    search = bnb.BnBSolver(s, fom.data, (1,) * N)
    d = time.perf_counter() + 60.0
    later = search.solve(seeds, deadline=d)
    assert later.status == "optimal" and later.cost == pytest.approx(full.cost, rel=1e-9)
    # every QP solver the search used after its first point had the deadline
    used = [q.solver for q in list(search._leaf_cache.values()) + list(getattr(search, "_leaves", {}).values())
            if getattr(q, "solver", None) is not None] + [getattr(search, "_usolver", None)]
    used = [u for u in used if u is not None and hasattr(u, "deadline")]
    assert used and any(u.deadline == d for u in used) and all(u.deadline in (d, None) for u in used)


def test_a_qp_at_its_deadline_stops_at_once():
    """ScaledOSQP gives OSQP what is left of the deadline: a QP that needs hundreds of iterations
    returns after a few once the deadline has passed (status failed, its bound still certified)."""
    import time

    N = 12
    s, fom, search = _setup(N, (1,) * N)
    x0, Xs, Us = _states(31, 1, N, scale=2.0)[0]
    fom.prepare(x0, Xs, Us)
    t = QPTemplate(parse_schedule(next(iter(paper_families(N).values())), N), s, fom.data)
    t.update(fom.data)
    search.solve(paper_families(N))  # this tick's column box (reach_box)
    leaf = bnb._Leaf(t)
    q = bnb._solver_for(leaf)
    lo, hi = search.col_box(leaf)
    free = q.refine(lo, hi)
    assert free.status == "optimal" and free.iterations > 50
    q2 = bnb._solver_for(bnb._Leaf(t))
    q2.deadline = time.perf_counter() - 1.0
    cut = q2.refine(lo, hi)  # and no Clarabel after it: the deadline has passed
    assert cut.status == "failed" and cut.iterations < 0.2 * free.iterations and cut.lb <= free.cost
    q2.deadline = None  # no deadline: OSQP's time limit lifted again
    assert q2.refine(lo, hi).status == "optimal"
