"""Branch and bound over mode schedules: the proven optimum of the MIQP (``miqp.py``) with
the project's own QP machinery, fast enough for the control loop.

The MIQP of a tick is "choose one mode per block, then solve that schedule's QP": with the
binaries fixed to a schedule it is exactly the FOM QP of that schedule (``qp.QPTemplate``),
so its optimum is the least cost over all 3^blocks schedules.  A node of the tree fixes the
modes of some blocks; the others are relaxed by the convex hull of their disjunction
(Marcucci & Tedrake, HSCC 2019), which, for a piecewise-affine system with a cost that does
not depend on the mode, is the tightest convex relaxation of each block:

* a relaxed block b gets one copy (X^j_n, U^j_n) of its states and inputs per mode j and a
  weight lambda_bj >= 0, sum_j lambda_bj = 1; x_bar_n = sum_j X^j_n, u_bar_n = sum_j U^j_n;
* mode j's rows are written on its copy, their constants multiplied by lambda_bj:
  within the block X^j_{n+1} = (I + h A_jn) X^j_n + h B_jn U^j_n + r_jn lambda_bj, and at its
  end x_bar_{n+1} = sum_j of the same; the motion cone E_jn X^j_n + D_jn U^j_n <= G_jn lambda_bj;
  the input bounds lo_n lambda_bj <= U^j_n <= hi_n lambda_bj; and a state box
  xlo_n lambda_bj <= X^j_n <= xhi_n lambda_bj (interval reachability over every mode: it
  holds for every point of every schedule, and makes a copy vanish with its weight);
* at lambda_b = e_k the copy k is the block's own trajectory and the others are zero: the
  QP of a node whose weights are all fixed is the schedule's QP.  Every schedule below a
  node is a feasible point of its relaxation (lambda = its modes), so the node's optimum is a
  lower bound of every leaf below it (``tests/test_bnb.py`` checks it on random nodes).

Two engines share this QP and the search:

* few blocks (3^blocks <= ``SMALL_TREE``, the default blocks [1, 1, N-2]: 27 schedules): the
  leaves are ``QPTemplate``s in one ``TemplateGroup`` with the ``FirstStepCheck`` (a mode at
  step 0 that cannot meet its first-step rows prunes its whole subtree), and each internal
  node is its own QP with the fixed blocks written as plain mode rows (only the relaxed
  blocks carry copies); every QP keeps its OSQP workspace across ticks (warm start).  The
  blocks are branched longest first, so the first level fixes the long tail (N - 2 steps),
  whose relaxation (two free single steps) costs about one leaf and prunes nine;
* many blocks (``blocks = "none"``): a node allows a set of modes per step and is bounded
  by the *perspective* relaxation (``perspective.py``, the default ``relaxation``): the same
  hull with each step's cost moved onto its copies as sum_j |Z^j|^2 / lambda_j, a
  second-order cone program (Clarabel).  The hull QP's cost on the aggregates lets a small
  weight of sliding pass almost for free; measured on 46 ticks at N = 10 its root bound is
  41-96 % of the optimum, the perspective's 98.3-100 %; in closed loop the search needs a
  median of 13-15 QPs and relaxations per tick (p95 43 after a push) instead of ~1000.  ``relaxation = "hull"`` keeps the hull QP (one OSQP
  workspace; a node fixes weights through the bounds of their rows, warm-started from its
  parent).  Leaves are the schedules' own QPs (QPTemplates, cached across ticks).
  Branching: on the earliest fractional step; near the incumbent s* ("first deviation": the
  steps F off a vertex each carry >= 1 - DEVIATION_FRAC of their weight on s*) into "the
  schedule first leaves s* at step k" for each k in F and "F at s*", else into the step's
  heaviest mode against the other two together.

Search: best first on the bound; the incumbent starts from seed schedules (the FOM paper
families and the previous tick's optimal schedule shifted by one step), each solved as a
leaf first (and the rounded root relaxation, many-block engine).  A node is pruned when its
bound is >= J_inc (1 - gap_rel) - GAP_ABS.

Accuracy.  Every bound is certified: weak duality over the column box (``ScaledOSQP``)
turns whatever multiplier OSQP returns into a valid lower bound, so the first solve of a
QP may be loose (eps 1e-4, 100-400 iterations) and still prune.  An incumbent's cost prunes
too, so every new incumbent is re-solved at eps 1e-9 at once (Clarabel if OSQP does not
converge in REFINE_MAX_ITER); a leaf whose certified bound does not clear the incumbent is
re-solved at 1e-6, then 1e-9.  "Proven" therefore means: no schedule is better than the
answer by more than gap_rel (default 1e-6) relative, up to the primal feasibility of the
answer's QP solution (eps 1e-9 in the QP's characteristic units); infeasibility comes
from the exact first-step test or from an OSQP / Clarabel certificate that is checked
against the box.  On the node or time limit the search stops, the incumbent is the answer
and the tick is "limit" with gap (J_inc - least open bound) / J_inc.
"""
from __future__ import annotations

import collections
import heapq
import itertools
import time
from dataclasses import dataclass, field

import numpy as np

from ..dynamics.model import MODES, NMODES, NU, NX
from ..dynamics.params import MPCSettings
from ..mpc.qp import FirstStepCheck, HorizonData, QPTemplate, TemplateGroup


RELAXATIONS = ("perspective", "hull")  # the many-block engine's node bound (perspective.py, NodeQP)
INTEGRAL_TOL = 1e-6  # a relaxed weight this close to a vertex counts as the vertex
DEVIATION_FRAC = 0.25  # branch by "first deviation from the incumbent" when the relaxation is this near it
LEAF_CACHE = 256  # many-block engine: schedule QPs kept across ticks (~1.8 ms to set one up at N = 10)
SMALL_TREE = 243  # at most this many schedules: leaves as cached QPTemplates (engine "small")
MID_EPS = 1e-6  # first re-solve of a leaf whose bound does not clear the incumbent
UNIVERSAL_MAX_ITER = 400  # the one QP of the many-block engine (warm-started from the parent node)
NODE_MAX_ITER = 100  # relaxations: a few ADMM iterations already give a bound that prunes
LEAF_EXPAND = 3  # small engine: a node with at most this many leaves is enumerated, not bounded
GAP_ABS = 1e-12  # absolute slack of the pruning test (costs are >= 0)


from .node_qp import OSQP_MAX_ITER, NodeQP, QPOut, ScaledOSQP, _ReachIndex, reach_box

__all__ = ["BnBSolver", "BnBResult", "block_schedules", "expand", "representable", "shifted", "reach_box"]


# --------------------------------------------------------------------------- schedules
def expand(block_modes, blocks) -> tuple:
    """Mode per step from one mode per block."""
    return tuple(int(m) for m, L in zip(block_modes, blocks) for _ in range(L))


def block_schedules(blocks) -> list:
    """Every schedule of the blocks (mode per step), 3^len(blocks) of them."""
    return [expand(bm, blocks) for bm in itertools.product(range(NMODES), repeat=len(blocks))]


def to_blocks(schedule, blocks) -> tuple | None:
    """One mode per block, or None when the schedule is not constant over the blocks."""
    out, n = [], 0
    for L in blocks:
        ms = set(schedule[n:n + L])
        if len(ms) != 1:
            return None
        out.append(ms.pop())
        n += L
    return tuple(out)


def representable(schedule, blocks) -> bool:
    return to_blocks(tuple(schedule), blocks) is not None


def shifted(schedule, blocks) -> tuple | None:
    """The schedule one step later (its last mode held), as block modes, if representable."""
    s = tuple(schedule[1:]) + (schedule[-1],)
    return to_blocks(s, blocks)



# --------------------------------------------------------------------------- search
@dataclass
class BnBResult:
    status: str  # "optimal" (proven to gap_rel), "limit" (node/time limit), "infeasible"
    cost: float
    z: np.ndarray | None  # [x_bar, u_bar] of the optimum (6N)
    schedule: tuple | None  # mode per step
    bound: float  # certified lower bound of the MIQP optimum
    gap: float  # (cost - bound) / cost
    nodes: int  # QPs solved (leaves, relaxations, refinements)
    leaves: int
    solve_time_s: float
    pruned_first_step: int = 0
    refined: int = 0  # tight re-solves (uncertified leaves, the final answer)
    seed_costs: dict = field(default_factory=dict)  # seed label -> its leaf cost

    @property
    def ok(self) -> bool:
        return self.z is not None


def _solver_for(q, max_iter=OSQP_MAX_ITER) -> ScaledOSQP:
    return ScaledOSQP(q.P_diag, q.A(), q.l, q.u, q.row_unit, q.col_unit, q.cost_unit, max_iter=max_iter)


class _Leaf:
    """Small engine: one schedule's FOM QP (QPTemplate) with its own OSQP workspace."""

    def __init__(self, t: QPTemplate):
        self.t = t
        u = t.units()
        self.P_diag, self.row_unit, self.col_unit, self.cost_unit = t.P.diagonal(), u.row, u.col, u.cost
        self.solver = None

    def A(self):
        return self.t.A()

    @property
    def l(self):
        return self.t.l

    @property
    def u(self):
        return self.t.u


class BnBSolver:
    """The exact blocked / unblocked MIQP of one tick on a filled HorizonData."""

    def __init__(self, settings: MPCSettings, data: HorizonData, blocks, *, time_limit_s: float = 10.0,
                 node_limit: int = 100000, gap_rel: float = 1e-6, engine: str | None = None,
                 relaxation: str = "perspective"):
        if data.N != settings.N or sum(blocks) != settings.N:
            raise ValueError(f"blocks {list(blocks)} and HorizonData N = {data.N} must match N = {settings.N}")
        self.settings, self.data, self.blocks = settings, data, tuple(int(b) for b in blocks)
        self.nb, self.N = len(self.blocks), settings.N
        self.time_limit_s, self.node_limit, self.gap_rel = float(time_limit_s), int(node_limit), float(gap_rel)
        self.engine = engine or ("small" if NMODES ** self.nb <= SMALL_TREE else "universal")
        if self.engine not in ("small", "universal"):
            raise ValueError(f"engine must be 'small' or 'universal', got {self.engine!r}")
        if relaxation not in RELAXATIONS:
            raise ValueError(f"relaxation must be one of {list(RELAXATIONS)}, got {relaxation!r}")
        self.relaxation = relaxation
        # branching order: longest block first (the tail of [1, 1, N-2]), then in time
        self.order = tuple(sorted(range(self.nb), key=lambda b: (-self.blocks[b], b)))
        self._rindex = _ReachIndex(data)
        self._src = np.zeros(data.buf.size + 2 * NX * self.N)
        # first-step feasibility of each mode at step 0 (the all-j templates decide it)
        self._fs_templates = [QPTemplate((m,) * self.N, settings, data) for m in range(NMODES)]
        self._fs_group = TemplateGroup(self._fs_templates)
        self._fs = FirstStepCheck(self._fs_templates, self._fs_group)
        self._nodes: dict = {}  # small engine: node key -> [NodeQP, ScaledOSQP]
        self._leaves: dict = {}  # small engine: block modes -> _Leaf
        if self.engine == "small":
            for bm in itertools.product(range(NMODES), repeat=self.nb):
                self._leaves[bm] = _Leaf(QPTemplate(expand(bm, self.blocks), settings, data))
            self._leaf_group = TemplateGroup([v.t for v in self._leaves.values()])
            # every QP is set up here, on the pattern (numbers come with the first tick), so
            # the first tick costs what the others do: the leaves and the first level's nodes
            for v in self._leaves.values():
                v.solver = _solver_for(v)
            if NMODES ** (self.nb - 1) > LEAF_EXPAND:
                for m in range(NMODES):
                    key = tuple(m if b == self.order[0] else None for b in range(self.nb))
                    q = NodeQP(key, self.blocks, settings, data)
                    self._nodes[key] = [q, _solver_for(q, NODE_MAX_ITER)]
        else:
            self._uqp = NodeQP((None,) * self.nb, self.blocks, settings, data)
            self._usolver = _solver_for(self._uqp, UNIVERSAL_MAX_ITER)
        self._persp = None
        if self.engine == "universal" and relaxation == "perspective":
            from .perspective import PerspectiveRelaxation

            self._persp = PerspectiveRelaxation(self._uqp, self._usolver)
        self._leaf_cache: dict = {}  # many-block engine: block modes -> _Leaf (LRU)
        self._tick = 0
        self.last_schedule: tuple | None = None  # block modes of the last optimum (for the shifted seed)
        self._deadline: float | None = None
        self._no_point = True  # this tick's search has no feasible point yet
        self._leaf_setups = collections.deque(maxlen=8)  # the last new leaves' setup times (s): 6-20 ms

    # ------------------------------------------------------------ per tick numbers
    def _fill(self):
        lo, hi = reach_box(self.data, self.settings, self._rindex)
        nbuf, N = self.data.buf.size, self.N
        self._src[:nbuf] = self.data.buf
        self._src[nbuf:nbuf + lo.size] = lo.ravel()
        self._src[nbuf + lo.size:] = hi.ravel()
        us = self.data.block("us").reshape(N, NU)
        self.zlo = np.concatenate([lo.ravel(), (self.settings.u_lower[None, :] - us).ravel()])
        self.zhi = np.concatenate([hi.ravel(), (self.settings.u_upper[None, :] - us).ravel()])

    def col_box(self, q, key=None):
        """(lo, hi) of every column of a NodeQP (or leaf) at a node fixing the weights in key."""
        if isinstance(q, _Leaf):
            return self.zlo, self.zhi
        lo = np.concatenate([self.zlo, np.minimum(self.zlo[q.copy_of], 0.0), np.zeros(q.n_lam)])
        hi = np.concatenate([self.zhi, np.maximum(self.zhi[q.copy_of], 0.0), np.ones(q.n_lam)])
        if key is not None:
            for b, m in enumerate(key):
                if m is not None and (b, 0) in q.lam_col:
                    for j in range(NMODES):
                        lo[q.lam_col[(b, j)]] = hi[q.lam_col[(b, j)]] = float(j == m)
        return lo, hi

    def _solve_small(self, key, leaf: bool, refine=False) -> QPOut:
        if leaf:
            q = self._leaves[key]
            if not refine:
                q.solver.update(q.t.Ax, q.t.l, q.t.u)
            s = q.solver
        else:
            entry = self._nodes.get(key)
            if entry is None:  # deeper levels of trees with more blocks: set up on first use
                q = NodeQP(key, self.blocks, self.settings, self.data)
                entry = self._nodes[key] = [q, _solver_for(q, NODE_MAX_ITER)]
            entry[0].update(self._src)
            entry[1].update(entry[0].Ax, entry[0].l, entry[0].u)
            q, s = entry
        lo, hi = self.col_box(q)
        return self._refine_or_solve(s, lo, hi, refine)

    def _refine_or_solve(self, s, lo, hi, refine):
        # no QP runs past the tick's deadline, but those that look for the tick's first point
        # (without one the tick falls back on the FOM, which costs as much)
        s.deadline = None if self._no_point else self._deadline
        if refine is True:
            return s.refine(lo, hi)
        if refine:
            return s.refine(lo, hi, eps=float(refine))
        return s.solve(lo, hi)

    def _solve_universal(self, key, warm, refine=False) -> QPOut:
        q, s = self._uqp, self._usolver
        l, u = q.l.copy(), q.u.copy()
        for b, m in enumerate(key):
            if m is not None:
                for j in range(NMODES):
                    l[q.lam_rows[(b, j)]] = u[q.lam_rows[(b, j)]] = float(j == m)
        s.update(l=l, u=u)
        if warm is not None:
            s.warm_start(warm)
        lo, hi = self.col_box(q, key)
        return self._refine_or_solve(s, lo, hi, refine)

    def _solve_cached_leaf(self, key, refine=False) -> QPOut:
        """Many-block engine: a schedule's own QP (a QPTemplate, ~6x smaller than the node QP
        with its weights fixed), kept across ticks for the schedules met (LEAF_CACHE)."""
        q = self._leaf_cache.pop(key, None)
        if q is None:
            t0 = time.perf_counter()
            q = _Leaf(QPTemplate(expand(key, self.blocks), self.settings, self.data))
            q.solver = _solver_for(q)
            q.tick = -1
            self._leaf_setups.append(time.perf_counter() - t0)  # the recent ones' (_leaf_fits)
        self._leaf_cache[key] = q  # most recent last
        while len(self._leaf_cache) > LEAF_CACHE:
            self._leaf_cache.pop(next(iter(self._leaf_cache)))
        if q.tick != self._tick:
            q.t.update(self.data)
            q.solver.update(q.t.Ax, q.t.l, q.t.u)
            q.tick = self._tick
        return self._refine_or_solve(q.solver, self.zlo, self.zhi, refine)

    def _left(self) -> float | None:
        return None if self._deadline is None else self._deadline - time.perf_counter()

    def _leaf_fits(self, key) -> bool:
        """Is there time before the deadline for this leaf: a schedule met for the first time is set
        up first (a QPTemplate and an OSQP factorisation, not covered by OSQP's time limit)."""
        left = self._left()
        if left is None or self.engine == "small" or key in self._leaf_cache:
            return True
        return left > max(self._leaf_setups, default=0.0)

    def _relaxation_time(self) -> float | None:
        """Clarabel's time limit for a relaxation: what is left of the deadline after its setup."""
        left = self._left()
        if left is None or self._no_point:
            return None if left is None else max(left, 1e-4)
        return max(left - max(self._persp.setups, default=0.0), 1e-4)

    def _relaxation_fits(self) -> bool:
        """Is there time before the deadline for one relaxation's setup (its Clarabel time limit
        covers the iterations only; the recent ones' setups measured, 5-10 ms for N = 35)?"""
        left = self._left()
        return left is None or self._no_point or left > max(self._persp.setups, default=0.0)

    def _qp(self, key, leaf, warm=None, refine=False) -> QPOut:
        if self.engine == "small":
            return self._solve_small(key, leaf, refine)
        if leaf:
            return self._solve_cached_leaf(key, refine)
        return self._solve_universal(key, warm, refine)

    def _skip_relaxation(self, key, inc_modes) -> bool:
        """Small engine: a node whose fixed modes agree with the incumbent's schedule has a
        bound <= J_inc (the incumbent is a point of it), and a node with at most
        ``LEAF_EXPAND`` leaves below costs about as much to bound as to enumerate."""
        if self.engine != "small":  # universal: every node is solved, its point warm-starts its children
            return False
        if inc_modes is not None and all(m is None or m == im for m, im in zip(key, inc_modes)):
            return True
        free = sum(1 for m in key if m is None)
        return NMODES ** free <= LEAF_EXPAND

    # ------------------------------------------------------------ search
    def _perspective_search(self, heap, counter, leaf, threshold, over_limit, fs_ok, stats, inc) -> bool:
        """Best first over nodes bounded by the perspective relaxation (``perspective.py``).
        A node allows a set of modes per step and is split by ``_children``; a child that
        deviates from the incumbent is bounded at LOOSE_TOL first (solved tightly only if
        that does not prune it).  A node whose weights sit on a
        vertex, and the root (rounded), give a schedule solved as a leaf (an exact
        incumbent).  Returns True when a limit stopped the search."""
        from .perspective import LOOSE_TOL, allowed_modes

        lo, hi = self.col_box(self._uqp)
        while heap:
            lb, negd, _, key, far = heapq.heappop(heap)
            if lb >= threshold():
                continue
            sets = [allowed_modes(k) for k in key]
            free = [b for b in range(self.nb) if len(sets[b]) > 1]
            if not free:
                leaf(tuple(st[0] for st in sets), node_lb=lb)
                continue
            if over_limit() or not self._relaxation_fits():
                heapq.heappush(heap, (lb, negd, next(counter), key, None))
                return True
            out = None
            if far:  # a deviation from a near-tight incumbent: usually far above it, loosely
                out = self._persp.solve(key, lo, hi, inc[0], self._relaxation_time(), tol=LOOSE_TOL)
                stats["nodes"] += 1
                if max(lb, out.lb) < threshold() and out.status != "infeasible":
                    out = None  # not pruned: the branching needs the tight point
            if out is None:
                if not self._relaxation_fits():
                    heapq.heappush(heap, (lb, negd, next(counter), key, None))
                    return True
                out = self._persp.solve(key, lo, hi, inc[0], self._relaxation_time())
                stats["nodes"] += 1
            clb = max(lb, out.lb)
            if out.status == "infeasible" or clb >= threshold():
                continue
            if out.status != "optimal":  # no point to branch on: split the first free step
                lam = {b: np.array([1.0 if j in sets[b] else 0.0 for j in range(NMODES)]) for b in free}
                frac = {b: 1.0 for b in free}
            else:
                lam = out.lam
                frac = {b: 1.0 - float(np.max(lam[b])) for b in free}
                if max(frac.values()) < INTEGRAL_TOL or len(free) == self.nb:
                    # the relaxation sits on a schedule (or the root: its rounding), an incumbent
                    rounded = tuple(st[0] if len(st) == 1 else int(np.argmax(lam[b])) for b, st in enumerate(sets))
                    if fs_ok[rounded[0]]:
                        leaf(rounded, node_lb=lb)
                    if clb >= threshold():
                        continue
            for ch, far in self._children(key, sets, free, frac, lam, inc[2], fs_ok, stats):
                heapq.heappush(heap, (clb, negd - 1, next(counter), ch, far))
        return False

    @staticmethod
    def _children(key, sets, free, frac, lam, incumbent, fs_ok, stats) -> list:
        """The partition of a node, over its fractional steps F (time order; the most
        fractional free step when none is), as (key, expected far above the incumbent).

        * Near the incumbent s* (every step of F allows s*_b and carries at least
          1 - DEVIATION_FRAC of its weight on it): "the first step of F where the schedule
          leaves s* is k" for each k of F (the steps of F before k fixed to s*, step k any
          other allowed mode), and "F all at s*": F.size + 1 children, each schedule in
          exactly one.  A relaxation that spreads a few per cent of sliding over many
          steps is closed in one sweep (each deviation child is far above J*, the last
          child is tight), where fixing step by step would take three relaxations a step.
        * Otherwise: the earliest step of F, its heaviest mode alone against the other
          modes together (split again only if that node survives).
        """
        F = [i for i in free if frac[i] >= INTEGRAL_TOL] or [max(free, key=lambda i: (frac[i], -i))]

        def fix(ch, b, modes):
            if b == 0:
                modes = tuple(j for j in modes if fs_ok[j])
                if not modes:
                    stats["fs"] += 1
                    return False
            ch[b] = modes[0] if len(modes) == 1 else tuple(modes)
            return True

        out = []
        if incumbent is not None and all(incumbent[b] in sets[b] and lam[b][incumbent[b]] >= 1 - DEVIATION_FRAC
                                         for b in F):
            base = list(key)
            for b in F:
                ch = list(base)
                if fix(ch, b, tuple(j for j in sets[b] if j != incumbent[b])):
                    out.append((tuple(ch), True))
                if not fix(base, b, (incumbent[b],)):
                    return out
            return out + [(tuple(base), False)]
        b = F[0]
        best = max(sets[b], key=lambda j: lam[b][j])
        for part in ((best,), tuple(j for j in sets[b] if j != best)):
            ch = list(key)
            if fix(ch, b, part):
                out.append((tuple(ch), False))
        return out

    def solve(self, seeds: dict | None = None, refine_final: bool = True, deadline: float | None = None) -> BnBResult:
        """Seeds: {label: schedule (mode per step)}; those not constant over the blocks are
        ignored.  The previous optimum, shifted by one step, is added.  refine_final: re-solve
        every new incumbent's QP at eps 1e-9 at once (its cost, which prunes, and the plan
        exact to ~1e-9); False only for experiments.  deadline: the ``time.perf_counter()`` by
        which the search returns, every QP in it included (default: ``time_limit_s`` from now);
        at it the best point so far is returned with status "limit"."""
        t0 = time.perf_counter()
        deadline = t0 + self.time_limit_s if deadline is None else float(deadline)
        self._deadline = deadline
        self._tick += 1
        self._fs_group.update(self.data)
        fs_ok = self._fs.feasible()  # per mode at step 0
        self._fill()
        if self.engine == "small":
            self._leaf_group.update(self.data)
        else:
            q = self._uqp
            q.update(self._src)
            self._usolver.update(Ax=q.Ax, l=q.l, u=q.u)
            if self._persp is not None:
                self._persp.new_tick()
        stats = {"nodes": 0, "leaves": 0, "fs": 0, "refined": 0, "cut": False, "cut_lb": np.inf}
        inc = [np.inf, None, None]  # cost, z, block modes
        leaf_lb: dict = {}  # block modes -> certified bound of the leaf (inf: infeasible)
        seed_costs = {}

        def over_limit():
            return stats["nodes"] >= self.node_limit or time.perf_counter() > deadline

        self._no_point = True

        def take(bm, out):
            if out.status == "optimal" and out.cost < inc[0]:
                inc[:] = [out.cost, out.z[: (NX + NU) * self.N].copy(), bm]
                self._no_point = False
            leaf_lb[bm] = out.lb

        def leaf(bm, warm=None, node_lb=0.0) -> float:
            if bm in leaf_lb:
                return leaf_lb[bm]
            if not fs_ok[bm[0]]:
                stats["fs"] += 1
                leaf_lb[bm] = np.inf
                return np.inf
            if not self._no_point and (over_limit() or not self._leaf_fits(bm)):
                stats["cut"] = True  # at the deadline with a point: this leaf stays unknown,
                stats["cut_lb"] = min(stats["cut_lb"], node_lb)  # bounded by its node's bound only
                return np.inf
            out = self._qp(bm, True, warm)
            stats["nodes"] += 1
            stats["leaves"] += 1
            if out.status == "failed" and self.engine == "universal":
                # a schedule QP met for the first time starts cold and may need more than
                # OSQP_MAX_ITER: without its point the search has no incumbent to prune with
                # (a paper targets tick ran 9000 QPs in 20 s so), so solve it tightly now
                out = self._qp(bm, True, refine=True)
                stats["nodes"] += 1
                stats["refined"] += 1
            if refine_final and out.status == "optimal" and out.cost < inc[0]:
                # a new incumbent: its cost prunes, so it must be exact (the first solve's point
                # is feasible only to eps 1e-4 and its cost may lie below the optimum)
                first = out
                out = self._qp(bm, True, refine=True)
                stats["nodes"] += 1
                stats["refined"] += 1
                if out.status != "optimal" and over_limit():
                    out = first  # the deadline cut the refinement: the eps 1e-4 point, not proven
            take(bm, out)
            return out.cost if out.status == "optimal" else np.inf

        seed_list = {}
        if self.last_schedule is not None:  # first: in closed loop it is usually the optimum,
            sh = shifted(expand(self.last_schedule, self.blocks), self.blocks)  # so the seeds
            if sh is not None:  # after it rarely improve on it (each improvement is re-solved)
                seed_list["shifted"] = expand(sh, self.blocks)
        seed_list.update({k: v for k, v in (seeds or {}).items() if k != "shifted"})
        seeds_cut = False
        for label, s in seed_list.items():
            if inc[1] is not None and over_limit():  # at the deadline with a point: no more seeds
                seeds_cut = True
                break
            bm = to_blocks(tuple(int(MODES.index(m)) if isinstance(m, str) else int(m) for m in s), self.blocks)
            if bm is not None:
                seed_costs[label] = leaf(bm)

        def threshold():  # a node whose bound is at least this cannot hold a better point
            return inc[0] - self.gap_rel * inc[0] - GAP_ABS if np.isfinite(inc[0]) else np.inf

        counter = itertools.count()
        heap = [(0.0, 0, next(counter), (), None)]  # (bound, -depth, tie, prefix in branching order, warm)
        limited = seeds_cut or over_limit()
        if self._persp is not None:
            heap = [(0.0, 0, next(counter), (None,) * self.nb, None)]  # (bound, -depth, tie, key, -)
            if not limited:
                limited = self._perspective_search(heap, counter, leaf, threshold, over_limit, fs_ok, stats, inc)
        while heap and not limited and self._persp is None:
            lb, negd, _, pre, warm = heapq.heappop(heap)
            if lb >= threshold():
                continue
            d = len(pre)
            b = self.order[d]
            for m in range(NMODES):
                ch = pre + (m,)
                if b == 0 and not fs_ok[m]:
                    stats["fs"] += 1
                    continue
                key = [None] * self.nb
                for i, mm in enumerate(ch):
                    key[self.order[i]] = mm
                key = tuple(key)
                if len(ch) == self.nb and key in leaf_lb:
                    continue
                if over_limit():
                    heapq.heappush(heap, (lb, -(d + 1), next(counter), ch, warm))
                    limited = True
                    continue
                if len(ch) == self.nb:
                    leaf(key, warm, node_lb=lb)
                    continue
                if self._skip_relaxation(key, inc[2]):
                    # its bound cannot prune it (it holds the incumbent) or it costs about as
                    # much as the few leaves below it: expand without solving it
                    heapq.heappush(heap, (lb, -(d + 1), next(counter), ch, warm))
                    continue
                out = self._qp(key, False, warm)
                stats["nodes"] += 1
                clb = max(lb, out.lb)
                if clb < threshold():
                    heapq.heappush(heap, (clb, -(d + 1), next(counter), ch, out.xy if out.xy else warm))
        # leaves whose certified bound does not clear the incumbent: re-solve tightly
        # (until none is left: a refined leaf may become the incumbent and expose the old one)
        refined: set = set()
        while not limited:
            todo = sorted((k for k, v in leaf_lb.items() if v < threshold() and k != inc[2] and k not in refined),
                          key=leaf_lb.get)  # the most promising first: a better incumbent prunes the rest
            if not todo:
                break
            for bm in todo:
                if leaf_lb[bm] >= threshold():
                    continue
                if over_limit():
                    limited = True
                    break
                # a moderate tolerance first: its bound usually clears the incumbent already
                out = self._qp(bm, True, refine=MID_EPS)
                if out.lb < threshold() and not over_limit():
                    out = self._qp(bm, True, refine=True)
                refined.add(bm)
                stats["nodes"] += 1
                stats["refined"] += 1
                if out.status == "optimal" and out.cost < inc[0] and out.lb < out.cost * (1 - 1e-9):
                    out = self._qp(bm, True, refine=True)  # a new incumbent: exact
                take(bm, out)
        limited = limited or stats["cut"]
        dt = time.perf_counter() - t0
        thr = threshold()
        open_lb = min([h[0] for h in heap if h[0] < thr] + [v for k, v in leaf_lb.items() if k != inc[2] and v < thr]
                      + [stats["cut_lb"]], default=np.inf)
        if inc[1] is None:
            status = "limit" if limited or open_lb < np.inf else "infeasible"
            return BnBResult(status, np.nan, None, None, open_lb, np.nan, stats["nodes"], stats["leaves"], dt,
                             stats["fs"], stats["refined"], seed_costs)
        J = inc[0]
        bound = min(J, open_lb, leaf_lb.get(inc[2], J))
        status = "optimal" if (not limited and open_lb == np.inf) else "limit"
        gap = (J - bound) / J if J > 0 else 0.0
        self.last_schedule = inc[2]
        return BnBResult(status, J, inc[1], expand(inc[2], self.blocks), bound, gap, stats["nodes"],
                         stats["leaves"], dt, stats["fs"], stats["refined"], seed_costs)
