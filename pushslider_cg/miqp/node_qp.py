"""The certified QPs of the branch and bound (``bnb.py``): the state box over every schedule
(``reach_box``), the QP of a node with relaxed blocks (``NodeQP``) and OSQP in characteristic units
returning with every solution a certified lower bound (``ScaledOSQP``)."""
from __future__ import annotations

from dataclasses import dataclass

import time

import numpy as np
import osqp
import scipy.sparse as sp

from ..dynamics.model import MODE_CONE_ROWS, MODES, NMODES, NU, NX
from ..dynamics.params import MPCSettings
from ..mpc.qp import INPUT_UNITS, LENGTH_UNIT, STATE_UNITS, VELOCITY_UNIT, HorizonData, _Builder, cost_matrix, iu, ix
from ..mpc.solvers.osqp_backend import interrupted


OSQP_EPS = 1e-4  # eps_abs = eps_rel of the first solve of every QP (bounds are certified at any accuracy)
OSQP_MAX_ITER = 150  # per first solve: a QP that needs more keeps the bound of its last multiplier
REFINE_EPS = 1e-9  # the re-solve of a leaf that may be optimal, and of the answer
REFINE_MAX_ITER = 2000  # then Clarabel
_SOLVED = int(osqp.SolverStatus.OSQP_SOLVED)
_INFEASIBLE = (int(osqp.SolverStatus.OSQP_PRIMAL_INFEASIBLE),)



# --------------------------------------------------------------------------- state box
class _ReachIndex:
    def __init__(self, data: HorizonData):
        N = data.N
        n, j, r, k = np.meshgrid(np.arange(N), np.arange(NMODES), np.arange(NX), np.arange(NX), indexing="ij")
        self.iA = np.vectorize(data.iA)(n, j, r, k)
        n, j, r, k = np.meshgrid(np.arange(N), np.arange(NMODES), np.arange(NX), np.arange(NU), indexing="ij")
        self.iB = np.vectorize(data.iB)(n, j, r, k)
        n, j, r = np.meshgrid(np.arange(N), np.arange(NMODES), np.arange(NX), indexing="ij")
        self.iF = np.vectorize(data.iF)(n, j, r)


def reach_box(data: HorizonData, settings: MPCSettings, index: _ReachIndex | None = None):
    """(lo, hi), each (N, 4): bounds of x_bar_1 .. x_bar_N over every schedule with inputs in
    their bounds (interval hull of the three modes' linearised steps, p_y clipped to its
    bound): every feasible point of every schedule lies in it.  Same construction as
    ``MIQPProblem.reach_box`` (which sizes the big-M's)."""
    index = index or _ReachIndex(data)
    buf, N, h = data.buf, data.N, data.h
    us = data.block("us").reshape(N, NU)
    ulo, uhi = settings.u_lower[None, :] - us, settings.u_upper[None, :] - us
    uc, ur = 0.5 * (ulo + uhi), 0.5 * (uhi - ulo)
    pys = data.block("pys")
    plo, phi = -settings.p_y_max - pys, settings.p_y_max - pys
    A, B, F = buf[index.iA], buf[index.iB], buf[index.iF]
    M = np.eye(NX) + h * A  # (N, 3, 4, 4)
    M[0] = np.eye(NX)  # step 0 starts from the measured state (x_bar_0 enters the offset)
    absM = np.abs(M)
    d = h * np.einsum("njrk,nk->njr", B, uc) + h * F - data.block("dxs").reshape(N, NX)[:, None, :]
    e = h * np.einsum("njrk,nk->njr", np.abs(B), ur)
    xc, xr = data.block("xbar0").copy(), np.zeros(NX)
    lo, hi = np.empty((N, NX)), np.empty((N, NX))
    for n in range(N):
        c = M[n] @ xc + d[n]
        r = absM[n] @ xr + e[n]
        lo_n, hi_n = (c - r).min(axis=0), (c + r).max(axis=0)
        lo_n[3], hi_n[3] = max(lo_n[3], plo[n]), min(hi_n[3], phi[n])
        if lo_n[3] > hi_n[3]:  # no p_y reachable within the bound: every schedule is infeasible
            lo_n[3] = hi_n[3] = 0.5 * (lo_n[3] + hi_n[3])
        lo[n], hi[n] = lo_n, hi_n
        xc, xr = 0.5 * (lo_n + hi_n), 0.5 * (hi_n - lo_n)
    pad = 1e-9 * (1.0 + max(np.abs(lo).max(), np.abs(hi).max()))  # round-off of the hull
    return lo - pad, hi + pad


# --------------------------------------------------------------------------- node QP
class NodeQP:
    """The QP of a node: blocks with a mode in ``fixed`` are plain mode rows (as QPTemplate),
    blocks with None are relaxed by the convex hull (module docstring).

    Variables: z = [x_bar_1..N, u_bar_0..N-1] (as the FOM QP, so P's leading block and the
    plan are the same), then the copies, then the weights lambda_bj.  Every number is an
    affine gather of ``src = [data.buf, box lo (4N), box hi (4N)]``.
    """

    def __init__(self, fixed, blocks, settings: MPCSettings, data: HorizonData):
        N, h = settings.N, settings.h
        self.fixed, self.blocks, self.N = tuple(fixed), tuple(blocks), N
        nbuf = data.buf.size
        self.n_src = nbuf + 2 * NX * N
        zero = data.zero

        def blo(n, c):  # src index of the box's lower bound of x_bar_n[c], n = 1..N
            return nbuf + NX * (n - 1) + c

        def bhi(n, c):
            return nbuf + NX * N + NX * (n - 1) + c

        ncol = (NX + NU) * N
        col_unit = [*np.tile(STATE_UNITS, N), *np.tile(INPUT_UNITS, N)]
        cX, cU, lam = {}, {}, {}
        copy_of = []  # per copy column: the column of z it is a copy of
        self.copy_groups = {}  # (step n, mode j) -> (block, its copy columns: X^j_n (n >= 1), U^j_n)
        starts = np.concatenate([[0], np.cumsum(blocks)])
        for b, m in enumerate(self.fixed):
            if m is not None:
                continue
            for j in range(NMODES):
                lam[(b, j)] = None
            for n in range(starts[b], starts[b + 1]):
                for j in range(NMODES):
                    if n >= 1:
                        cX[(n, j)] = ncol
                        ncol += NX
                        col_unit += list(STATE_UNITS)
                        copy_of += [ix(n) + c for c in range(NX)]
                    cU[(n, j)] = ncol
                    ncol += NU
                    col_unit += list(INPUT_UNITS)
                    copy_of += [iu(N, n) + k for k in range(NU)]
                    xs = list(range(cX[(n, j)], cX[(n, j)] + NX)) if n >= 1 else []
                    self.copy_groups[(n, j)] = (b, xs + list(range(cU[(n, j)], cU[(n, j)] + NU)))
        for key in lam:
            lam[key] = ncol
            ncol += 1
            col_unit.append(1.0)
        self.nz, self.ncol = NX * N + NU * N, ncol
        self.lam_col = lam
        self.copy_of, self.n_lam = np.array(copy_of, dtype=np.intp), len(lam)
        rows, cols = [], []
        Aval, lo, up = _Builder(zero, 3), _Builder(zero, 3), _Builder(zero, 3)
        row_unit = []
        INF = np.inf
        self.lam_rows = {}  # (b, j) -> row of 0 <= lambda <= 1 (the node fixes it here)
        r = 0

        def entry(col, c0, *terms):
            rows.append(r)
            cols.append(col)
            Aval.add(c0, *terms)

        tag = [""]  # what the next rows are (``row_tag``: the perspective relaxation drops some)
        row_tag = []

        def close(unit, l_c0, l_terms, u_c0, u_terms):
            nonlocal r
            lo.add(l_c0, *l_terms)
            up.add(u_c0, *u_terms)
            row_unit.append(unit)
            row_tag.append(tag[0])
            r += 1

        def rhs(n, j, c):  # r_jn[c] as gather terms (QPTemplate's dynamics right-hand side)
            t = [(h, data.iF(n, j, c)), (-1.0, data.offset["dxs"] + NX * n + c)]
            if n == 0:
                t.append((1.0, data.offset["xbar0"] + c))
            return t

        for b, m in enumerate(self.fixed):
            n0, n1 = int(starts[b]), int(starts[b + 1])
            for n in range(n0, n1):
                if m is not None:  # the mode's rows on x_bar, u_bar (QPTemplate)
                    for c in range(NX):
                        entry(ix(n + 1) + c, 1.0)
                        if n >= 1:
                            for k in range(NX):
                                entry(ix(n) + k, -float(c == k), (-h, data.iA(n, m, c, k)))
                        for k in range(NU):
                            entry(iu(N, n) + k, 0.0, (-h, data.iB(n, m, c, k)))
                        t = rhs(n, m, c)
                        close(STATE_UNITS[c], 0.0, t, 0.0, t)
                    for cr in MODE_CONE_ROWS[MODES[m]]:
                        if n >= 1:
                            for k in range(NX):
                                entry(ix(n) + k, 0.0, (1.0, data.iE(n, cr, k)))
                        for k in range(NU):
                            entry(iu(N, n) + k, 0.0, (1.0, data.iD(n, cr, k)))
                        close(VELOCITY_UNIT, -INF, (), 0.0, [(1.0, data.iG(n, cr))])
                    continue
                # relaxed: aggregates of the copies
                tag[0] = "aggregate"
                if n >= 1:
                    for c in range(NX):
                        entry(ix(n) + c, 1.0)
                        for j in range(NMODES):
                            entry(cX[(n, j)] + c, -1.0)
                        close(STATE_UNITS[c], 0.0, (), 0.0, ())
                for k in range(NU):
                    entry(iu(N, n) + k, 1.0)
                    for j in range(NMODES):
                        entry(cU[(n, j)] + k, -1.0)
                    close(INPUT_UNITS[k], 0.0, (), 0.0, ())
                tag[0] = ""
                # dynamics: on the next copy within the block, on x_bar at its end
                inner = n + 1 < n1
                for c in range(NX):
                    if not inner:
                        entry(ix(n + 1) + c, 1.0)
                    for j in range(NMODES):
                        if inner:
                            entry(cX[(n + 1, j)] + c, 1.0)
                        if n >= 1:
                            for k in range(NX):
                                entry(cX[(n, j)] + k, -float(c == k), (-h, data.iA(n, j, c, k)))
                        for k in range(NU):
                            entry(cU[(n, j)] + k, 0.0, (-h, data.iB(n, j, c, k)))
                        entry(lam[(b, j)], 0.0, *[(-coef, i) for coef, i in rhs(n, j, c)])
                        if inner:
                            close(STATE_UNITS[c], 0.0, (), 0.0, ())
                    if not inner:
                        close(STATE_UNITS[c], 0.0, (), 0.0, ())
                for j in range(NMODES):
                    for cr in MODE_CONE_ROWS[MODES[j]]:  # E X + D U - G lambda <= 0
                        if n >= 1:
                            for k in range(NX):
                                entry(cX[(n, j)] + k, 0.0, (1.0, data.iE(n, cr, k)))
                        for k in range(NU):
                            entry(cU[(n, j)] + k, 0.0, (1.0, data.iD(n, cr, k)))
                        entry(lam[(b, j)], 0.0, (-1.0, data.iG(n, cr)))
                        close(VELOCITY_UNIT, -INF, (), 0.0, ())
                    for k in range(NU):  # (lo - u*) lambda <= U <= (hi - u*) lambda
                        us = data.offset["us"] + NU * n + k
                        entry(cU[(n, j)] + k, 1.0)
                        entry(lam[(b, j)], -float(settings.u_lower[k]), (1.0, us))
                        close(INPUT_UNITS[k], 0.0, (), INF, ())
                        entry(cU[(n, j)] + k, 1.0)
                        entry(lam[(b, j)], -float(settings.u_upper[k]), (1.0, us))
                        close(INPUT_UNITS[k], -INF, (), 0.0, ())
                    if n >= 1:  # xlo lambda <= X <= xhi lambda
                        for c in range(NX):
                            tag[0] = f"copy box {c}"
                            entry(cX[(n, j)] + c, 1.0)
                            entry(lam[(b, j)], 0.0, (-1.0, blo(n, c)))
                            close(STATE_UNITS[c], 0.0, (), INF, ())
                            entry(cX[(n, j)] + c, 1.0)
                            entry(lam[(b, j)], 0.0, (-1.0, bhi(n, c)))
                            close(STATE_UNITS[c], -INF, (), 0.0, ())
                            tag[0] = ""
            if m is None:
                for j in range(NMODES):
                    entry(lam[(b, j)], 1.0)
                self.sum_row = r
                close(1.0, 1.0, (), 1.0, ())
                tag[0] = "weight bound"
                for j in range(NMODES):
                    entry(lam[(b, j)], 1.0)
                    self.lam_rows[(b, j)] = r
                    close(1.0, 0.0, (), 1.0, ())
                tag[0] = ""
        tag[0] = "aggregate input bound"
        for n in range(N):  # input bounds on u_bar (as QPTemplate)
            for k in range(NU):
                entry(iu(N, n) + k, 1.0)
                us = data.offset["us"] + NU * n + k
                close(INPUT_UNITS[k], float(settings.u_lower[k]), [(-1.0, us)], float(settings.u_upper[k]), [(-1.0, us)])
        for n in range(1, N + 1):  # contact bounds
            tag[0] = "aggregate p_y bound" if n < N else ""
            entry(ix(n) + 3, 1.0)
            p = data.offset["pys"] + n - 1
            close(LENGTH_UNIT, -settings.p_y_max, [(-1.0, p)], settings.p_y_max, [(-1.0, p)])
        tag[0] = ""
        self.m = r
        self.row_tag = np.array(row_tag)
        rows, cols = np.array(rows), np.array(cols)
        order = np.lexsort((rows, cols))
        if np.any((np.diff(cols[order]) == 0) & (np.diff(rows[order]) == 0)):
            raise AssertionError("duplicate entries in the node QP pattern")
        self.A_indices = rows[order].astype(np.int32)
        self.A_indptr = np.searchsorted(cols[order], np.arange(ncol + 1)).astype(np.int32)
        self._Aval, self._lo, self._up = Aval.build(order), lo.build(), up.build()
        self.Ax, self.l, self.u = np.zeros(len(order)), np.zeros(self.m), np.zeros(self.m)
        Pd = np.zeros(ncol)
        Pd[: self.nz] = cost_matrix(settings).diagonal()
        self.P_diag = Pd
        self.col_unit = np.array(col_unit, float)
        self.row_unit = np.array(row_unit, float)
        w = Pd[NX * N: self.nz] * self.col_unit[NX * N: self.nz] ** 2
        self.cost_unit = float(w.max()) if w.max() > 0 else 1.0

    def update(self, src: np.ndarray) -> None:
        self._Aval.eval(src, self.Ax)
        self._lo.eval(src, self.l)
        self._up.eval(src, self.u)

    def A(self) -> sp.csc_matrix:
        return sp.csc_matrix((self.Ax.copy(), self.A_indices, self.A_indptr), shape=(self.m, self.ncol))

    def lambdas(self, x: np.ndarray) -> dict:
        """{block: weights (3,)} of the relaxed blocks at a solution x."""
        out = {}
        for (b, j), c in self.lam_col.items():
            out.setdefault(b, np.zeros(NMODES))[j] = x[c]
        return out

# --------------------------------------------------------------------------- QP backend
@dataclass
class QPOut:
    status: str  # "optimal" | "infeasible" (certified) | "failed"
    cost: float  # J of the returned point (nan unless optimal)
    lb: float  # certified lower bound of the QP's optimum (weak duality over the column box)
    z: np.ndarray | None  # the point, original units (all columns)
    iterations: int = 0
    xy: tuple | None = None  # scaled (x, y), for warm starts


class ScaledOSQP:
    """OSQP on a QP with diagonal P, in characteristic units (its Ruiz scaling off, no
    polishing), returning with every solution a *certified* lower bound of the optimum.

    The bound is weak duality over a box that contains every point that matters (the column
    box: ``reach_box``, the input bounds, [0, 1] for the weights): for any multiplier y,
      J* >= sum_i min_{lo_i <= z_i <= hi_i} (1/2 P_ii z_i^2 + (A'y)_i z_i) - y+' u + y-' l,
    (y+ where u is finite, y- where l is finite), exact arithmetic aside; with OSQP's y at
    eps 1e-9 it lies within ~1e-10 relative of the optimum here (1e-5..1e-3 at eps 1e-4).  An infeasibility
    certificate y is accepted only when the same expression without P is > 0 for it.
    """

    def __init__(self, P_diag, A: sp.csc_matrix, l, u, row_unit, col_unit, cost_unit, eps=OSQP_EPS,
                 max_iter=OSQP_MAX_ITER):
        self.Pd = np.asarray(P_diag, float)
        self.rf, self.cf, self.c = 1.0 / np.asarray(row_unit, float), np.asarray(col_unit, float), float(cost_unit)
        cols = np.repeat(np.arange(A.shape[1]), np.diff(A.indptr))
        self.af = self.rf[A.indices] * self.cf[cols]
        self.Ph = self.Pd * self.cf ** 2 / self.c
        self.Ah = sp.csc_matrix((A.data * self.af, A.indices, A.indptr), shape=A.shape)
        self.AhT = self.Ah.T.tocsr()  # same pattern every tick: its data is a permutation of Ah's
        self._tperm = sp.csc_matrix((np.arange(self.Ah.nnz, dtype=float), self.Ah.indices, self.Ah.indptr),
                                    shape=A.shape).T.tocsr().data.astype(np.intp)
        self.lh, self.uh = self.rf * l, self.rf * u
        self.eps, self.max_iter = eps, max_iter
        self.deadline: float | None = None  # time.perf_counter() by which every solve returns (the tick's)
        self._time_limited = False
        self.solver = osqp.OSQP()
        self.solver.setup(P=sp.diags(self.Ph, format="csc"), q=np.zeros(A.shape[1]), A=self.Ah, l=self.lh,
                          u=self.uh, eps_abs=eps, eps_rel=eps, max_iter=max_iter, polishing=False, scaling=0,
                          warm_starting=True, verbose=False)

    def update(self, Ax=None, l=None, u=None):
        kw = {}
        if Ax is not None:
            self.Ah.data[:] = Ax * self.af
            self.AhT.data[:] = self.Ah.data[self._tperm]
            kw["Ax"] = self.Ah.data
        if l is not None:
            self.lh = self.rf * l
            kw["l"] = self.lh
        if u is not None:
            self.uh = self.rf * u
            kw["u"] = self.uh
        self.solver.update(**kw)

    def warm_start(self, xy):
        self.solver.warm_start(x=xy[0], y=xy[1])

    def _support(self, y, lo, hi, with_P: bool) -> float:
        fu, fl = np.isfinite(self.uh), np.isfinite(self.lh)
        yp = np.where(fu, np.maximum(y, 0.0), 0.0)
        ym = np.where(fl, np.maximum(-y, 0.0), 0.0)
        c = self.AhT @ (yp - ym)
        if with_P:
            p = self.Ph
            zs = np.where(p > 0, np.clip(-c / np.where(p > 0, p, 1.0), lo, hi), np.where(c > 0, lo, hi))
            val = float(np.dot(0.5 * p * zs + c, zs))
        else:
            val = float(np.sum(np.minimum(c * lo, c * hi)))
        return val - float(np.dot(yp, np.where(fu, self.uh, 0.0))) + float(np.dot(ym, np.where(fl, self.lh, 0.0)))

    def solve(self, col_lo, col_hi) -> QPOut:
        """Solve; col_lo / col_hi: the column box (original units), finite.  The bound comes
        from whatever multiplier OSQP ends with (valid for any y), also at max_iter and at the
        deadline (``deadline``: OSQP's time limit is what is left of it)."""
        if self.deadline is not None:
            self.solver.update_settings(time_limit=max(self.deadline - time.perf_counter(), 1e-5))
            self._time_limited = True
        elif self._time_limited:
            self.solver.update_settings(time_limit=1e10)  # OSQP's default: none
            self._time_limited = False
        res = self.solver.solve(raise_error=False)
        while interrupted(res.info.status_val):  # Ctrl-C: KeyboardInterrupt (or solved again in a
            res = self.solver.solve(raise_error=False)  # process that ignores it); never used
        st = int(res.info.status_val)
        lo, hi = col_lo / self.cf, col_hi / self.cf
        it = int(res.info.iter)
        if st in _INFEASIBLE and self._support(np.array(res.prim_inf_cert), lo, hi, False) > 0:
            return QPOut("infeasible", np.nan, np.inf, None, it)
        y = np.array(res.y)
        lb = self.c * self._support(y, lo, hi, True) if np.all(np.isfinite(y)) else 0.0
        lb = max(0.0, lb) if np.isfinite(lb) else 0.0
        if st == _SOLVED:
            z = np.array(res.x) * self.cf
            cost = float(0.5 * np.dot(self.Pd * z, z))
            return QPOut("optimal", cost, min(lb, cost), z, it, (np.array(res.x), y))
        xy = (np.array(res.x), y) if np.all(np.isfinite(res.x)) and np.all(np.isfinite(y)) else None
        return QPOut("failed", np.nan, lb, None, it, xy)

    def refine(self, col_lo, col_hi, eps=REFINE_EPS) -> QPOut:
        """The same QP solved tightly: OSQP at eps (warm), and if it does not converge within
        REFINE_MAX_ITER, Clarabel (interior point) with its multipliers for the bound."""
        self.solver.update_settings(eps_abs=eps, eps_rel=eps, max_iter=REFINE_MAX_ITER)
        try:
            out = self.solve(col_lo, col_hi)
        finally:
            self.solver.update_settings(eps_abs=self.eps, eps_rel=self.eps, max_iter=self.max_iter)
        if out.status == "failed" and (self.deadline is None or time.perf_counter() < self.deadline):
            out2 = self.clarabel(col_lo, col_hi)
            if out2.status != "failed":
                out2.iterations += out.iterations
                return out2
        return out

    def clarabel(self, col_lo, col_hi) -> QPOut:
        """Clarabel on the same scaled QP; its cone multipliers become OSQP's y for the bound."""
        import clarabel

        A, l, u = self.Ah, self.lh, self.uh
        eq = np.isfinite(l) & np.isfinite(u) & (l == u)
        up = np.isfinite(u) & ~eq
        lw = np.isfinite(l) & ~eq
        Acl = sp.vstack([A[eq], A[up], -A[lw]], format="csc")
        b = np.concatenate([u[eq], u[up], -l[lw]])
        cones = [clarabel.ZeroConeT(int(eq.sum())), clarabel.NonnegativeConeT(int(up.sum() + lw.sum()))]
        st = clarabel.DefaultSettings()
        st.verbose = False
        if self.deadline is not None:
            st.time_limit = max(self.deadline - time.perf_counter(), 1e-5)
        sol = clarabel.DefaultSolver(sp.diags(self.Ph, format="csc"), np.zeros(A.shape[1]), Acl, b, cones, st).solve()
        lo, hi = col_lo / self.cf, col_hi / self.cf
        zc = np.array(sol.z)
        ne, nu = int(eq.sum()), int(up.sum())
        y = np.zeros(A.shape[0])
        y[eq] = zc[:ne]
        y[up] += zc[ne:ne + nu]
        y[lw] -= zc[ne + nu:]
        if sol.status == clarabel.SolverStatus.Solved:
            x = np.array(sol.x)
            z = x * self.cf
            cost = float(0.5 * np.dot(self.Pd * z, z))
            lb = max(0.0, self.c * self._support(y, lo, hi, True))
            self.solver.warm_start(x=x, y=y)
            return QPOut("optimal", cost, min(lb, cost), z, int(sol.iterations), (x, y))
        if sol.status == clarabel.SolverStatus.PrimalInfeasible and self._support(y, lo, hi, False) > 0:
            return QPOut("infeasible", np.nan, np.inf, None, int(sol.iterations))
        return QPOut("failed", np.nan, 0.0, None, int(sol.iterations))

