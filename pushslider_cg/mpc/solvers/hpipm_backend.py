"""HPIPM (interior point, Riccati recursion) on a family's QP, through embedded.hpipm_qp.

The engine (``pushslider_cg.embedded.hpipm_qp``, or anything with its OCPQP and HPIPMSolver) is
passed in, not imported: mpc sits below embedded in the package's layers (docs/architecture.md),
where the engine lives beside the C tick.  So ``MPCSettings.solver`` has no "hpipm" yet: the
layer that builds a controller gives it ``solver_for(hpipm_qp)``:

    FOMController(settings, solver_for=hpipm_backend.solver_for(hpipm_qp, n_blocks=5))

The sparse QP  min 1/2 z'Pz + q'z  s.t.  l <= Az <= u  of a QPTemplate is split stage by
stage with the template's StageLayout (qp.StageLayout):

* x_k = x_bar_k (k = 1..N), u_k = u_bar_k; x_0 = 0 (x_bar_0 is not a variable: step 0's
  dynamics rows carry the measured x_bar_0 in their right-hand side), which hpipm_qp
  eliminates (stage 0 has no x);
* dynamics row of step n, component r:  d x_{n+1}[r] + a'x_n + c'u_n = rhs, with d the
  (diagonal) coefficient of x_{n+1}: divided through by d, A_n = -a/d, B_n = -c/d, b_n = rhs/d;
* motion-cone rows of step n: C_n x_n + D_n u_n in [lg_n, ug_n] (ng = the most rows any step
  has; a step with fewer gets zero rows with infinite sides, which HPIPM masks off; rows
  with l == u would be equalities lg = ug);
* input and contact bounds (rows on one variable, coefficient a): the box
  [l/a, u/a] (sides swapped when a < 0) on u_n and x_n;
* P's blocks: Q_k (x_k), R_k (u_k), S_k (u_k with x_k); P is fixed, so they are set once.

``setup`` works out, from A's pattern (CSC order) and the layout, where every nonzero and
every bound goes; ``update`` is then two scatters into one flat buffer that the stage-wise
arrays view.  The solution is mapped back to z, and its cost is 1/2 z'Pz + q'z of the sparse
QP (what OSQP and Clarabel report), so families compare exactly as with the other backends.
Only HPIPM's SUCCESS is ok; anything else (MAX_ITER, MIN_STEP, NAN_SOL, INCONSISTENT_EQ,
hpipm_qp's INFEASIBLE_POINT) is QPResult(ok=False) with no point, and the FOM's fallback
takes over.  No warm start: hpipm_qp has no way to pass one, so it is not measured.

Options (DEFAULTS): mode (HPIPM's), iter_max, tol (tol_stat = tol_eq = tol_ineq = tol_comp),
n_blocks (partial condensing of the N stages into that many; 0 or None: none), chosen by the
rule below.

The rule: on every QP of the line's (200 ticks) and the targets' (426 ticks) closed loops
(bench.replay_states, FOM with OSQP), every family's cost within 1e-6 (relative) of Clarabel
at 1e-10, no QP unsolved that Clarabel solves, and the same winning family as OSQP's
controller on >= 99.9 % of ticks; iter_max about twice the most iterations any of those QPs
needed.  Measured (``python tools/bench_hpipm_py.py --accuracy [--mode M] [--iter-max N]``;
600 + 1278 QPs; blocks 5 / none):

    mode, iter_max, tol   worst rel. cost    worst |du_0| m/s   unsolved   same family   iterations max
    balance, 30, 1e-8     1.0e-8 / 8.7e-9    1.7e-7 / 1.5e-7    0 / 0      626 / 626     16 / 17
    balance, 15, 1e-8     1.0e-8 / 8.7e-9    1.7e-7 / 1.5e-7    41 / 42    611 / 608     (MAX_ITER)
    speed, 100, 1e-8      9.0e-9 / 7.5e-9    1.5e-7 / 1.9e-7    6 / 11     624 / 624     99 / 34
    speed_abs, 30, 1e-8   2.4e-6 / 1.9e-6    1.7e-5 / 1.6e-5    0 / 0      626 / 626     14 / 14

speed_abs stops on complementarity alone and misses the cost rule (2.4e-6, on the line);
speed stalls on a few targets QPs (MAX_ITER, MIN_STEP; at iter_max 30 and at 100); balance meets the rule with a
factor 100 to spare on the cost, and needs at most 17 iterations (median 5): iter_max = 30.
tests/test_hpipm_backend.py checks the rule on the closed loops (slow) and against OSQP and
Clarabel on curved nominals.

Time (tools/bench_hpipm_py.py: the FOM tick interleaved with OSQP's, 3 replays; three runs on a
shared 2-core machine at load 2.6 to 4.8): HPIPM's tick / OSQP's, ratio of medians, line 0.88,
1.11, 1.13, targets 0.87, 1.02, 0.85 (medians of the per-tick ratios 0.92 to 1.03); without
condensing 1.02 to 1.34.  So no gain yet in Python: hpipm_qp's Python side costs more than
HPIPM itself.  Per QP (targets, blocks 5, one run): update 28 us (with ScaledSolver's products
49 us); hpipm_qp's solve 464 us, of which HPIPM's condensing, solve and expansion (timed once
by calling them directly) 215 us and hpipm_qp's _fill 98 us; OSQP's update and solve 662 us.
"""
from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sp

from .base import QPResult, QPSolver
from .scaled import ScaledSolver

DEFAULTS = dict(mode="balance", iter_max=30, tol=1e-8, n_blocks=5)  # the rule of the module docstring


class HPIPMQPSolver(QPSolver):
    """A QPSolver for QPs of one QPTemplate's layout (``layout``: its ``stage_layout()``).

    engine: hpipm_qp (the module docstring).  mode, iter_max, tol: HPIPM's (tol for all four
    of its tolerances); n_blocks: partial condensing into that many stages (0 or None, or
    >= N: none)."""

    name = "hpipm"

    def __init__(self, layout, engine, mode: str = DEFAULTS["mode"], iter_max: int = DEFAULTS["iter_max"],
                 tol: float = DEFAULTS["tol"], n_blocks: int | None = DEFAULTS["n_blocks"]):
        if layout is None:
            raise ValueError("the HPIPM backend needs the QP's stage layout (QPTemplate.stage_layout())")
        if not (hasattr(engine, "OCPQP") and hasattr(engine, "HPIPMSolver")):
            raise ValueError(f"the HPIPM engine must offer OCPQP and HPIPMSolver (embedded.hpipm_qp), got {engine!r}")
        self.layout, self.engine = layout, engine
        self.options = dict(mode=mode, iter_max=int(iter_max), tol_stat=tol, tol_eq=tol, tol_ineq=tol, tol_comp=tol,
                            n_blocks=int(n_blocks) if n_blocks else None)
        self._solver = None

    # ------------------------------------------------------------------ setup: the index maps
    def setup(self, P, q, A, l, u):
        L, engine = self.layout, self.engine
        N, nx, nu = L.N, L.x_cols.shape[1], L.u_cols.shape[1]
        A = sp.csc_matrix(A)
        m, nz = A.shape
        if nz != N * (nx + nu):
            raise ValueError(f"QP with {nz} variables, layout of {N * (nx + nu)}")
        # every column: its kind (0: x, 1: u), stage and component
        ckind, cstage, ccomp = np.full(nz, -1), np.full(nz, -1), np.full(nz, -1)
        steps = np.arange(N)[:, None]
        ckind[L.x_cols], cstage[L.x_cols], ccomp[L.x_cols] = 0, steps + 1, np.arange(nx)
        ckind[L.u_cols], cstage[L.u_cols], ccomp[L.u_cols] = 1, steps, np.arange(nu)
        if (ckind < 0).any():
            raise ValueError("the layout leaves columns of z unassigned")
        # every row: its group (0 dynamics, 1 cone, 2 u bound, 3 x bound), stage, index in it
        rkind, rstage, ridx = np.full(m, -1), np.full(m, -1), np.full(m, -1)
        cone_slot = np.zeros(len(L.cone_rows), int)
        for n in range(N):  # the cone rows' slot within their step (setup only)
            at = np.flatnonzero(L.cone_steps == n)
            cone_slot[at] = np.arange(at.size)
        ng = int(cone_slot.max()) + 1 if cone_slot.size else 0
        for kind, rows, stage, idx in ((0, L.dyn_rows, np.broadcast_to(steps, L.dyn_rows.shape),
                                        np.broadcast_to(np.arange(nx), L.dyn_rows.shape)),
                                       (1, L.cone_rows, L.cone_steps, cone_slot),
                                       (2, L.u_bound_rows, np.broadcast_to(steps, L.u_bound_rows.shape),
                                        np.broadcast_to(np.arange(nu), L.u_bound_rows.shape)),
                                       (3, L.x_bound_rows, L.x_bound_steps, L.x_bound_components)):
            rows = np.ravel(rows)
            if (rkind[rows] >= 0).any():
                raise ValueError("the layout puts a row in two groups")
            rkind[rows], rstage[rows], ridx[rows] = kind, np.ravel(stage), np.ravel(idx)
        if (rkind < 0).any():
            raise ValueError("the layout leaves rows of the QP unassigned")
        # every nonzero of A (CSC order)
        prow = A.indices.astype(np.intp)
        pcol = np.repeat(np.arange(nz), np.diff(A.indptr))
        k_r, s_r, i_r = rkind[prow], rstage[prow], ridx[prow]
        k_c, s_c, i_c = ckind[pcol], cstage[pcol], ccomp[pcol]
        nnz = prow.size
        placed = np.zeros(nnz, bool)

        # The stage-wise arrays that change per tick are views of one flat buffer, so a tick
        # is two scatters into it: the matrices' entries, ext[src] * sign / ext[den] with
        # ext = [Ax, 1], and the right-hand sides and bounds, lu[src] / ext[den] with lu = [l, u].
        ONE = nnz
        x_bounds = bool((rkind == 3).any())
        shapes = {"A": (N, nx, nx), "B": (N, nx, nu), "b": (N, nx), "lbu": (N, nu), "ubu": (N, nu)}
        if ng:
            shapes.update(C=(N, ng, nx), D=(N, ng, nu), lg=(N, ng), ug=(N, ng))
        if x_bounds:
            shapes.update(lbx=(N, nx), ubx=(N, nx))
        off, start = {}, 0
        for name, shape in shapes.items():
            off[name], start = start, start + int(np.prod(shape))
        self._data = np.zeros(start)
        view = {name: self._data[off[name]:off[name] + int(np.prod(sh))].reshape(sh) for name, sh in shapes.items()}
        for lo, hi in (("lbu", "ubu"), ("lbx", "ubx"), ("lg", "ug")):  # sides without a row stay infinite
            if lo in view:  # (HPIPM masks them off)
                view[lo][:], view[hi][:] = -np.inf, np.inf
        mat, bnd = [], []  # (dst, src, den, sign) and (dst, src, den)

        # dynamics: the diagonal of x_{n+1}, then x_n (A_n) and u_n (B_n), divided by it
        dyn = k_r == 0
        diag = dyn & (k_c == 0) & (s_c == s_r + 1)
        if (diag & (i_c != i_r)).any():
            raise ValueError("a dynamics row couples x_{n+1} across components")
        dpos = np.full((N, nx), -1, np.intp)
        dpos[s_r[diag], i_r[diag]] = np.flatnonzero(diag)
        if (dpos < 0).any():
            raise ValueError("a dynamics row has no x_{n+1} entry")
        placed |= diag
        for name, var, cond in (("A", 0, s_r >= 1), ("B", 1, True)):
            sel = dyn & (k_c == var) & (s_c == s_r) & cond
            dst = off[name] + np.ravel_multi_index((s_r[sel], i_r[sel], i_c[sel]), shapes[name])
            mat.append((dst, np.flatnonzero(sel), dpos[s_r[sel], i_r[sel]], -1.0))
            placed |= sel
        self._dyn_rows = np.ravel(L.dyn_rows)  # (N, nx) in C order: b[n, r]
        bnd.append((off["b"] + np.arange(N * nx), m + self._dyn_rows, dpos.ravel()))

        # cone rows: C_n (x_n, n >= 1) and D_n (u_n); their sides as they are
        cone = k_r == 1
        for name, var in (("C", 0), ("D", 1)):
            sel = cone & (k_c == var) & (s_c == s_r)
            if ng:
                dst = off[name] + np.ravel_multi_index((s_r[sel], i_r[sel], i_c[sel]), shapes[name])
                mat.append((dst, np.flatnonzero(sel), np.full(sel.sum(), ONE), 1.0))
            placed |= sel
        if ng:
            slot = np.ravel_multi_index((np.asarray(L.cone_steps), cone_slot), (N, ng))
            rows = np.asarray(L.cone_rows, np.intp)
            ones = np.full(rows.size, ONE)
            bnd += [(off["lg"] + slot, rows, ones), (off["ug"] + slot, m + rows, ones)]

        # bounds: one variable, one coefficient a each: [l/a, u/a], sides swapped when a < 0
        box_den, box_sign = [], []
        for kind, var, lo, hi in ((2, 1, "lbu", "ubu"), (3, 0, "lbx", "ubx")):
            sel = (k_r == kind) & (k_c == var) & (s_c == s_r) & (i_c == i_r)
            rows = prow[sel]
            if np.unique(rows).size != rows.size or rows.size != (rkind == kind).sum():
                raise ValueError("a bound row must have exactly one entry, on its own variable")
            placed |= sel
            if not rows.size:
                continue
            stage = s_r[sel] - (1 if var == 0 else 0)  # x bounds: x_1..x_N at index 0..N-1
            dst = np.ravel_multi_index((stage, i_r[sel]), shapes[lo])
            if np.unique(dst).size != dst.size:
                raise ValueError("two bound rows on one variable")
            src, sign = np.flatnonzero(sel), np.sign(A.data[sel])
            if (sign == 0).any():
                raise ValueError("a bound row with a zero coefficient")
            neg = sign < 0
            bnd += [(off[lo] + dst, np.where(neg, m + rows, rows), src),
                    (off[hi] + dst, np.where(neg, rows, m + rows), src)]
            box_den.append(src)
            box_sign.append(sign)
        if not placed.all():
            bad = np.flatnonzero(~placed)[0]
            raise ValueError(f"A[{prow[bad]}, {pcol[bad]}] is not stage-wise (row of step {s_r[bad]}, column of "
                             f"stage {s_c[bad]})")
        cat = lambda parts, i: np.concatenate([np.broadcast_to(p[i], p[0].shape) for p in parts])  # noqa: E731
        self._mat = tuple(cat(mat, i) for i in range(4))
        self._bnd = tuple(cat(bnd, i) for i in range(3))
        self._box_den = np.concatenate(box_den) if box_den else np.zeros(0, np.intp)
        self._box_sign = np.concatenate(box_sign) if box_sign else np.zeros(0)
        self._ext, self._lu = np.ones(nnz + 1), np.empty(2 * m)

        # the cost: Q_k, R_k, S_k from P (upper triangle taken as the symmetric matrix)
        Pu = sp.triu(sp.csc_matrix(P)).tocoo()
        Q, R, S = np.zeros((N + 1, nx, nx)), np.zeros((N, nu, nu)), np.zeros((N, nu, nx))
        for i, j, v in zip(Pu.row, Pu.col, Pu.data):  # setup only
            (ki, si, ci), (kj, sj, cj) = (ckind[i], cstage[i], ccomp[i]), (ckind[j], cstage[j], ccomp[j])
            if si != sj:
                raise ValueError(f"P[{i}, {j}] couples stages {si} and {sj}")
            if ki == kj == 0:
                Q[si, ci, cj] = Q[si, cj, ci] = v
            elif ki == kj == 1:
                R[si, ci, cj] = R[si, cj, ci] = v
            else:
                xu = (ci, cj) if ki == 0 else (cj, ci)
                S[si, xu[1], xu[0]] = v
        q = np.asarray(q, float)
        qx, qu = np.zeros((N + 1, nx)), q[L.u_cols].copy()
        qx[1:] = q[L.x_cols]
        self._P_sym = sp.csr_matrix(sp.triu(P) + sp.triu(P, 1).T)
        self._q = q
        self._N, self._nx, self._nu, self._nnz, self._m = N, nx, nu, nnz, m
        self._qp = engine.OCPQP(Q=Q, S=S, R=R, q=qx, r=qu, x0=np.zeros(nx), **view)
        if any(getattr(self._qp, k) is not v for k, v in view.items()):
            raise AssertionError("OCPQP copied the stage-wise arrays: the flat buffer would not reach it")
        self._solver = engine.HPIPMSolver(N, nx, nu, ng, x_bounds, **self.options)
        self.update(A.data, l, u)

    # ------------------------------------------------------------------ per tick: two scatters
    def update(self, Ax, l, u):
        if np.shape(Ax) != (self._nnz,) or np.shape(l) != (self._m,) or np.shape(u) != (self._m,):
            raise ValueError(f"update with {np.shape(Ax)}, {np.shape(l)}, {np.shape(u)}: the pattern has "
                             f"{self._nnz} nonzeros and {self._m} rows")
        ext, lu, m = self._ext, self._lu, self._m
        ext[:-1] = Ax
        lu[:m], lu[m:] = l, u
        if not np.array_equal(lu[self._dyn_rows], lu[m + self._dyn_rows]):
            raise ValueError("a dynamics row is not an equality (l != u)")
        if (ext[self._box_den] * self._box_sign <= 0).any():
            raise ValueError("a bound row's coefficient changed sign since setup")
        dst, src, den, sign = self._mat
        self._data[dst] = ext[src] * sign / ext[den]
        dst, src, den = self._bnd
        self._data[dst] = lu[src] / ext[den]

    def solve(self) -> QPResult:
        t0 = time.perf_counter()
        sol = self._solver.solve(self._qp)
        dt = time.perf_counter() - t0
        if not sol.ok:
            return QPResult(False, sol.status, None, float("nan"), sol.iterations, dt)
        L = self.layout
        z = np.empty(self._N * (self._nx + self._nu))
        z[L.x_cols] = sol.x[1:]
        z[L.u_cols] = sol.u
        cost = float(0.5 * z @ (self._P_sym @ z) + self._q @ z)
        return QPResult(True, sol.status, z, cost, sol.iterations, dt)


def solver_for(engine, **options):
    """FOMController's ``solver_for``: each family's QP solved by HPIPM in characteristic units
    (ScaledSolver: in SI, issue 24's study measured more iterations and up to 1.7e-2 relative
    cost error).  engine: hpipm_qp; options: HPIPMQPSolver's."""
    def make(template) -> QPSolver:
        return ScaledSolver(HPIPMQPSolver(template.stage_layout(), engine, **options), template.units())

    return make
