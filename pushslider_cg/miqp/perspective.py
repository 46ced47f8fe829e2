"""The perspective relaxation of a node of the many-block MIQP tree (``bnb.py``, blocks
"none"): the convex hull of each relaxed step's disjunction (``bnb.NodeQP``) with the stage
cost moved onto the copies in its perspective form, a second-order cone program solved by
Clarabel, and a certified lower bound from its multipliers.

Why.  The hull QP keeps the cost on the aggregates, l(x_bar_n, u_bar_n) = sum_i w_i z_i^2 (P
diagonal), and that lets a sliding copy take a small weight lambda with an input copy
U^j = lambda (u_edge - u*): its cost is quadratic in lambda, its effect on the dynamics
linear, so the relaxation buys a little sliding almost for free.  Measured on 46 ticks of the
line and targets runs at N = 10: the hull bound is 41-96 % of the optimum at the root, which
is why the hull search visits ~1000 nodes after a push.  Here the cost of step n is
sum_j t_nj with t_nj lambda_nj >= sum_i w_i (Z^j_i)^2 (a rotated second-order cone per step
and mode: the perspective of l on copy j; Marcucci & Tedrake, HSCC 2019, sec. 4).  At
integral weights it is the schedule's cost (copy k is the trajectory, the others are 0); at
any point of the hull it is >= l(sum_j Z^j) (Jensen), so every schedule below the node is a
point of it at its own cost: the optimum is a lower bound of the subtree, and a tighter one
(98.3-100 % of the optimum at the root on the same ticks; the search needs 1-49 nodes).
The state x_bar_N (no copies) keeps its terminal cost on the aggregate.

The node fixes the weights of some steps: their unchosen copies, weights and cones are
removed (substituted by 0), the chosen weight by 1, so the cone program has no empty
interior (an interior-point method needs one).

Certified bound.  For the multipliers z of any point (inequalities clipped to >= 0, each
cone's z projected into the cone), weak duality over the column box
  J* >= min_{lo <= x <= hi} (1/2 x' P x + q' x + z' (A x - b)),
separable for diagonal P; the box is the hull QP's (``BnBSolver.col_box``) and
0 <= t <= T, T = the incumbent's cost (a point better than it has every t below it); each
cone's multiplier is scaled so that z0 + z1 <= 1, which makes t's reduced cost >= 0, so
the t's cost nothing in the bound even without an incumbent.  So the bound holds whatever
Clarabel's accuracy; at tolerance 1e-10 it lies a median 5e-10 (at most 1.2e-5, where
Clarabel stops "almost solved") below the relaxation's optimum (tests/test_perspective.py).
"""
from __future__ import annotations

import collections
import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..dynamics.model import NMODES

TOL = 1e-10  # Clarabel's gap and feasibility tolerances (the bound is certified anyway)
LOOSE_TOL = 1e-4  # for a node expected far above the incumbent: its bound needs no more
MAX_ITER = 60
# rows the relaxation drops: implied by the copies' rows (the aggregate input and p_y bounds),
# or made unnecessary by the perspective cost, which already makes the weighted copies vanish
# with their weight (the copies' boxes of x, y, theta: ~15 % of the solve time, the same bounds
# on the ticks measured)
DROP_TAGS = ("aggregate input bound", "aggregate p_y bound", "copy box 0", "copy box 1", "copy box 2")


@dataclass
class RelaxOut:
    status: str  # "optimal" | "infeasible" | "failed"
    lb: float  # certified lower bound of the node (true cost units); inf when infeasible
    value: float  # the relaxation's optimum as Clarabel reports it (nan unless optimal)
    lam: dict  # {step: weights (NMODES,)} of the free steps at the solution
    iterations: int = 0
    solve_s: float = 0.0


def allowed_modes(k) -> tuple:
    """The modes a node allows at a block: None = all, an int = that one, else the tuple."""
    if k is None:
        return tuple(range(NMODES))
    if isinstance(k, (int, np.integer)):
        return (int(k),)
    return tuple(k)


def _terms(Pd, c, lo, hi) -> np.ndarray:
    """min over [lo, hi] of 1/2 P x^2 + c x, per column."""
    xs = np.where(Pd > 0, np.clip(-c / np.where(Pd > 0, Pd, 1.0), lo, hi), np.where(c > 0, lo, hi))
    return 0.5 * Pd * xs * xs + c * xs


class PerspectiveRelaxation:
    """Built once per BnBSolver on the universal NodeQP (every block relaxed) and its
    ScaledOSQP (whose scaled matrix, bounds and cost it reads each tick)."""

    def __init__(self, q, s):
        self.q, self.s = q, s
        self.setups = collections.deque(maxlen=8)  # the last solves' setup times (s), beyond Clarabel's limit
        self.solve_s = 0.0
        agg = q.copy_of
        self.groups = []  # (block, mode, copy columns, their aggregate columns)
        for (n, j), (b, cols) in sorted(q.copy_groups.items()):
            cols = np.array(cols, dtype=np.intp)
            self.groups.append((b, j, cols, agg[cols - q.nz]))
        covered = np.unique(np.concatenate([g[3] for g in self.groups]))
        self.P_aggregate = np.ones(q.ncol, bool)
        self.P_aggregate[covered] = False  # the aggregates whose cost moves onto the copies
        self.ncol, self.ng = q.ncol, len(self.groups)
        self.lam_cols = {b: np.array([q.lam_col[(b, j)] for j in range(NMODES)]) for b in
                         sorted({b for b, _ in q.lam_col})}
        self._Asoc, self._sizes = self._soc_rows(s.Ph)  # the units (and so Ph) are fixed at setup
        start = np.concatenate([[0], np.cumsum(self._sizes)])
        self._group_rows = [np.arange(start[g], start[g + 1]) for g in range(self.ng)]
        # The covered aggregates are eliminated: x_bar_n = sum_j X^j_n and u_bar_n = sum_j U^j_n
        # are substituted into the rows that use them (the dynamics), and their defining rows
        # go (the cost is on the copies already).  A's pattern is fixed, so this is an index map.
        copies = {}
        for _, _, cc, aa in self.groups:
            for c, a in zip(cc, aa):
                copies.setdefault(int(a), []).append(int(c))
        A = s.Ah.tocoo()
        gone = np.isin(q.row_tag, ("aggregate",) + DROP_TAGS)
        on_cov = np.isin(A.col, covered)
        self._keep_entry = ~on_cov & ~gone[A.row]
        src = np.flatnonzero(on_cov & ~gone[A.row])
        self._rep_src = np.repeat(src, [len(copies[int(a)]) for a in A.col[src]])
        self._rep_col = np.array([c for a in A.col[src] for c in copies[int(a)]], dtype=np.intp)
        self._gone_rows = gone
        self.covered = covered
        # per group, as arrays: its block, mode, weight column and copy columns (-1 padded)
        self._g_block = np.array([g[0] for g in self.groups], dtype=np.intp)
        self._g_mode = np.array([g[1] for g in self.groups], dtype=np.intp)
        self._g_lam = np.array([q.lam_col[(g[0], g[1])] for g in self.groups], dtype=np.intp)
        width = max(len(g[2]) for g in self.groups)
        self._g_cols = np.full((self.ng, width), -1, np.intp)
        for i, g in enumerate(self.groups):
            self._g_cols[i, :len(g[2])] = g[2]
        self._soc_group = np.repeat(np.arange(self.ng), self._sizes)  # the group of each cone row
        self._fixed0 = np.zeros(self.ncol + self.ng, bool)
        self._fixed0[covered] = True
        self._P0 = np.concatenate([np.where(self.P_aggregate, s.Ph, 0.0), np.zeros(self.ng)])
        self._q0 = np.concatenate([np.zeros(self.ncol), np.ones(self.ng)])
        self.new_tick()

    def new_tick(self) -> None:
        """Read this tick's scaled matrix and bounds (after the ScaledOSQP update), as the
        entries (row, column, value) of [A 0; cone rows] that every node selects from."""
        A = self.s.Ah.tocoo()
        C = self._Asoc.tocoo()
        m_lin = A.shape[0]
        k, r = self._keep_entry, self._rep_src
        self._R = np.concatenate([A.row[k], A.row[r], C.row + m_lin]).astype(np.intp)
        self._C = np.concatenate([A.col[k], self._rep_col, C.col]).astype(np.intp)
        self._V = np.concatenate([A.data[k], A.data[r], C.data])
        # rows with no finite bound are not passed on: the eliminated and the redundant ones
        self._lh = np.where(self._gone_rows, -np.inf, self.s.rf * self.q.l)
        self._uh = np.where(self._gone_rows, np.inf, self.s.rf * self.q.u)
        # lambda <= 1 follows from lambda >= 0 and their sum = 1
        self._uh = np.where(self.q.row_tag == "weight bound", np.inf, self._uh)
        self._m_lin, self._m = m_lin, m_lin + C.shape[0]

    def _soc_rows(self, Ph):
        """The cone rows of every group on [x, t] (s = b - A x, b = 0 before substitution):
        (t + lambda, t - lambda, 2 sqrt(Ph_a / 2) w)."""
        rows, cols, vals, sizes = [], [], [], []
        r = 0
        for g, (b, j, cc, aa) in enumerate(self.groups):
            lam, tcol = self.q.lam_col[(b, j)], self.ncol + g
            rows += [r, r, r + 1, r + 1]
            cols += [tcol, lam, tcol, lam]
            vals += [-1.0, -1.0, -1.0, 1.0]
            k = 0
            for c, a in zip(cc, aa):
                if Ph[a] > 0:  # a weight-0 column (p_y) has no row in the cone
                    rows.append(r + 2 + k)
                    cols.append(c)
                    vals.append(-2.0 * np.sqrt(0.5 * Ph[a]))
                    k += 1
            sizes.append(2 + k)
            r += 2 + k
        return sp.csc_matrix((vals, (rows, cols)), shape=(r, self.ncol + self.ng)), np.array(sizes)

    def solve(self, key, col_lo, col_hi, T: float, time_limit_s: float | None = None,
              tol: float = TOL) -> RelaxOut:
        """The node of ``key``: per block None (every mode), a mode, or a tuple of the modes
        still allowed (the others' weights are 0); col_lo / col_hi: the column box in
        original units (``BnBSolver.col_box``); T: the incumbent's cost (inf when none)."""
        import clarabel

        t0 = time.perf_counter()
        s = self.s
        lh, uh = self._lh, self._uh
        c_unit = s.c
        # per group: is its mode allowed, and is it the only one of its step
        allow = np.array([[j in allowed_modes(k) for j in range(NMODES)] for k in key])
        g_allowed = allow[self._g_block, self._g_mode]
        g_single = g_allowed & (allow.sum(axis=1)[self._g_block] == 1)
        dead_group = ~g_allowed
        fixed = self._fixed0.copy()  # the eliminated aggregates (their value is the copies' sum)
        val = np.zeros(self.ncol + self.ng)
        fixed[self._g_lam[dead_group | g_single]] = True
        val[self._g_lam[g_single]] = 1.0
        dc = self._g_cols[dead_group].ravel()
        fixed[dc[dc >= 0]] = True
        fixed[self.ncol + np.flatnonzero(dead_group)] = True
        keep = np.flatnonzero(~fixed)
        R, C, V, m_lin = self._R, self._C, self._V, self._m_lin
        fe = fixed[C]
        shift = np.bincount(R[fe], V[fe] * val[C[fe]], minlength=self._m)
        ke = ~fe
        Rk, Ck, Vk = R[ke], C[ke], V[ke]
        live = np.bincount(Rk, minlength=self._m) > 0
        l_lin, u_lin = lh - shift[:m_lin], uh - shift[:m_lin]
        dead = ~live[:m_lin]
        if np.any(l_lin[dead] > 1e-9) or np.any(u_lin[dead] < -1e-9):
            return RelaxOut("infeasible", np.inf, np.nan, {}, 0, time.perf_counter() - t0)
        eq = live[:m_lin] & np.isfinite(l_lin) & np.isfinite(u_lin) & (l_lin == u_lin)
        up = live[:m_lin] & np.isfinite(u_lin) & ~eq
        lw = live[:m_lin] & np.isfinite(l_lin) & ~eq
        soc_rows = np.flatnonzero(~dead_group[self._soc_group]) + m_lin
        # new rows: [eq, up, -lw, cones]; a two-sided row is in up and in lw
        i_eq, i_up, i_lw = np.flatnonzero(eq), np.flatnonzero(up), np.flatnonzero(lw)
        n_eq, n_in = i_eq.size, i_up.size + i_lw.size
        first = np.full(self._m, -1, np.intp)
        first[i_eq] = np.arange(n_eq)
        first[i_up] = n_eq + np.arange(i_up.size)
        first[soc_rows] = n_eq + n_in + np.arange(soc_rows.size)
        second = np.full(self._m, -1, np.intp)
        second[i_lw] = n_eq + i_up.size + np.arange(i_lw.size)
        colmap = np.cumsum(~fixed) - 1
        e1, e2 = first[Rk] >= 0, second[Rk] >= 0
        Acl = sp.csc_matrix((np.concatenate([Vk[e1], -Vk[e2]]),
                             (np.concatenate([first[Rk[e1]], second[Rk[e2]]]),
                              np.concatenate([colmap[Ck[e1]], colmap[Ck[e2]]]))),
                            shape=(n_eq + n_in + soc_rows.size, keep.size))
        bcl = np.concatenate([u_lin[i_eq], u_lin[i_up], -l_lin[i_lw], -shift[soc_rows]])
        live_sizes = self._sizes[~dead_group]
        cones = [clarabel.ZeroConeT(n_eq), clarabel.NonnegativeConeT(n_in)]
        cones += [clarabel.SecondOrderConeT(int(d)) for d in live_sizes]
        Pdiag = self._P0[keep]
        qvec = self._q0[keep]
        nk = keep.size
        Pm = sp.csc_matrix((Pdiag, np.arange(nk), np.arange(nk + 1)), shape=(nk, nk))
        st = clarabel.DefaultSettings()
        st.verbose = False
        st.tol_gap_abs = st.tol_gap_rel = st.tol_feas = tol
        st.max_iter = MAX_ITER
        if time_limit_s is not None:
            st.time_limit = max(float(time_limit_s), 1e-4)
        sol = clarabel.DefaultSolver(Pm, qvec, Acl, bcl, cones, st).solve()
        it, status = int(sol.iterations), sol.status
        self.solve_s = float(sol.solve_time)
        self.setups.append(max(0.0, time.perf_counter() - t0 - self.solve_s))  # what its time limit does not cover
        # the column box of the kept columns (scaled), the t's in [0, T]
        lo_all = np.concatenate([col_lo / s.cf, np.zeros(self.ng)])
        hi_all = np.concatenate([col_hi / s.cf, np.full(self.ng, T / c_unit if np.isfinite(T) else 1e12)])
        lo, hi = lo_all[keep], hi_all[keep]
        z = np.array(sol.z)
        if status == clarabel.SolverStatus.PrimalInfeasible:
            if self._infeasibility_certified(Acl, bcl, z, n_eq, n_in, live_sizes, lo, hi):
                return RelaxOut("infeasible", np.inf, np.nan, {}, it, time.perf_counter() - t0)
        zp = self._project(z, n_eq, n_in, live_sizes)
        cvec = qvec + Acl.T @ zp
        terms = _terms(Pdiag, cvec, lo, hi)
        base = float(terms.sum() - zp @ bcl)
        lb = c_unit * base
        lb = max(0.0, lb) if np.isfinite(lb) else 0.0
        if status not in (clarabel.SolverStatus.Solved, clarabel.SolverStatus.AlmostSolved):
            st_word = "limit" if status == clarabel.SolverStatus.MaxIterations else "failed"
            return RelaxOut(st_word, lb, np.nan, {}, it, time.perf_counter() - t0)
        x = np.zeros(self.ncol + self.ng)
        x[keep] = np.array(sol.x)
        x[fixed] = val[fixed]
        lam = {b: x[cols] for b, cols in self.lam_cols.items() if len(allowed_modes(key[b])) > 1}
        return RelaxOut("optimal", lb, c_unit * float(sol.obj_val), lam, it, time.perf_counter() - t0)

    @staticmethod
    def _project(z, n_eq, n_in, sizes):
        """z with its inequality part clipped to >= 0 and each cone's head raised to the
        norm of its tail: a point of the dual cone."""
        z = z.copy()
        z[n_eq:n_eq + n_in] = np.maximum(z[n_eq:n_eq + n_in], 0.0)
        if len(sizes):
            heads = n_eq + n_in + np.concatenate([[0], np.cumsum(sizes)[:-1]])
            soc = z[n_eq + n_in:]
            tail = soc * soc
            tail[heads - n_eq - n_in] = 0.0
            nrm = np.sqrt(np.add.reduceat(tail, heads - n_eq - n_in))
            z[heads] = np.maximum(z[heads], nrm)
            # t enters its cone's first two rows with -1 and the cost with +1: scaling the
            # cone's multiplier down to z0 + z1 <= 1 keeps it in the cone and makes t's
            # reduced cost >= 0, so the bound does not depend on an upper bound of t
            tot = z[heads] + z[heads + 1]
            z[n_eq + n_in:] *= np.repeat(np.where(tot > 1.0, 1.0 / np.where(tot > 1.0, tot, 1.0), 1.0), sizes)
        return z

    def _infeasibility_certified(self, A, b, z, n_eq, n_in, sizes, lo, hi) -> bool:
        """z (projected into the dual cone) proves that no x in the box satisfies the
        constraints when min_{x in box} z' (A x - b) > 0."""
        z = self._project(z, n_eq, n_in, sizes)
        c = A.T @ z
        return float(np.sum(np.minimum(c * lo, c * hi)) - z @ b) > 0
