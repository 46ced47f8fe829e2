"""The big-M MIQP of Hogan & Rodriguez (2016), Sec. "Mixed-Integer Quadratic Program",
solved through CasADi's Bonmin interface: the exact answer to the hybrid MPC problem
that the Family of Modes approximates, as a controller and as FOM's yardstick.

Variables ``w = [z, e, delta]``: ``z = [x_bar_1 .. x_bar_N, u_bar_0 .. u_bar_{N-1}]``
exactly as in the FOM QP (``qp.py``); ``e_n`` (4 per step, "offset" formulation only);
binaries ``delta[b, j]`` (mode j = stick, slide up, slide down held over block b; one
block per step without mode blocking), ``sum_j delta[b, j] = 1``.  Cost: the FOM cost
``1/2 z'Pz`` (``qp.cost_matrix``).

Rows.  Mode j's rows are the FOM rows of the all-j schedule (``qp.QPTemplate``), so
every number comes from the compiled linearisation via ``HorizonData`` (n = 0 exact in
u at the measured x_0, the sliding offset of steps n >= 1 included); input and contact
bounds become variable bounds.  Each mode row is switched by big-M with its own M,
computed per row and per tick by interval arithmetic over the variable box (exact for
a linear row over a box, so the tightest M valid on that box):

* an equality ``c'w = r`` becomes ``L (1 - d) <= c'w - r <= U (1 - d)``, U = max c'w - r,
  L = min c'w - r over the box;
* a motion-cone row ``c'w <= g`` becomes ``c'w - g <= U (1 - d)``, U = max c'w - g.

"paper" formulation: the dynamics rows of every mode on x_bar_{n+1}, as printed.
"offset" (default): ``x_bar_{n+1} = sticking prediction + e_n`` always holds; the
sticking binary switches ``e_n = 0`` and a sliding binary ``e_n = sliding prediction -
sticking prediction``.  At integer binaries both are the same set; in the offset
form each M bounds a difference of two modes' one-step predictions instead of a whole
state, which makes B-BB about 3x faster at N = 35.

Box.  ``u_bar`` from the input bounds (v_n_min <= v_n, the FOM's own bounds), p_y
from ``|p_y| <= p_y_max`` (the FOM's), x, y, theta from interval reachability of the
linearised dynamics: from x_bar_0, the interval hull of ``(I + h A_jn) X_n + h B_jn U_n
+ offset_jn`` over the three modes, step by step; ``e_n`` from the hull of 0 and the
sliding offsets over that box.  Every point meeting the dynamics of *some* schedule
with inputs in bounds lies in the box, so it is implied by the constraints: it cuts
off no feasible point, and with the binaries fixed to a schedule the MIQP is that
schedule's FOM QP.  With a cost level (the cutoff below) the box is intersected with
the box of ``J <= level``, which is valid for every point that can beat it.

Solving.  Bonmin's default B-Hyb reported success 8-13 % above the optimum in
early probes (its absolute tolerances, e.g. cutoff_decr = 1e-5, against costs of
1e-4..1e-1); here the objective is scaled by a reference cost and variables and rows
by their box and largest coefficient, and the default algorithm is B-BB, exact.  By
default the FOM's paper families are solved first (milliseconds): their best cost J_F
gives Bonmin's cutoff J_F (1 + cutoff_rel) -- every family is a feasible point of the
MIQP, so the optimum is never pruned -- and when nothing beats it the FOM schedule is
the MIQP optimum (verified by a fixed-binary solve).  Bonmin's point is then polished:
the QP of its schedule is re-solved with Clarabel, giving the plan and the exact cost.
No feasible point within the time limit: the tick applies the FOM solution
(``miqp_fallbacks``).

Measured (2 cores, defaults N = 35, blocks [1, 1, 33]): 27 schedules, 2-4 s per
perturbed tick; B-BB on this relaxation visits about two NLPs per schedule (the big-M
relaxation lets the sticking dynamics run with inputs outside the sticking cone, so it
prunes little), so the time grows like 3^(number of blocks).
"""
from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np
import scipy.sparse as sp

from ..mpc.families import schedule_label
from ..dynamics.model import MODES, NMODES, NU, NX
from ..dynamics.params import MPCSettings
from ..mpc.qp import HorizonData, QPTemplate, cost_matrix, parse_schedule

from .settings import MIQPSettings

def bonmin_available() -> bool:
    return bool(ca.has_nlpsol("bonmin"))


def require_bonmin() -> None:
    """Raise RuntimeError with a clear message when CasADi has no Bonmin plugin."""
    if not bonmin_available():
        raise RuntimeError(
            f"the MIQP controller needs CasADi's Bonmin plugin, and this casadi {ca.__version__} "
            f"({ca.__file__}) has none (casadi.has_nlpsol('bonmin') is False); install a casadi "
            "build that ships Bonmin (the PyPI wheels do), or use --mode fom")



class _Null:
    """A stdout sink: Bonmin prints node logs through Python's stdout whatever its log levels."""

    def write(self, s):
        return len(s)

    def flush(self):
        pass


_NULL = _Null()


@dataclass
class MIQPSolution:
    ok: bool  # a verified feasible point (integral binaries, rows within tolerance)
    status: str  # Bonmin's return status (plus what was done about it)
    cost: float  # J = 1/2 z'Pz of Bonmin's point (nan when not ok)
    z: np.ndarray | None
    schedule: tuple | None  # mode index per step
    solve_time_s: float  # wall time of the Bonmin call
    violation: float = float("nan")  # max row / bound violation of Bonmin's point
    integrality: float = float("nan")  # max |delta - round(delta)|
    cutoff: float | None = None  # the cost cutoff used, if any
    w: np.ndarray | None = None  # Bonmin's full point [z, e, delta]


class _Gather:
    """Entries whose values are c0 + sum_k coef_k * src[i_k], evaluated as c0 + G @ src."""

    def __init__(self):
        self.keys: dict = {}  # (row, col) -> entry number
        self.c0: list = []
        self.terms: list = []  # per entry: {src index: coef}

    def add(self, row: int, col: int, c0: float = 0.0, terms=()):
        k = self.keys.get((row, col))
        if k is None:
            k = self.keys[(row, col)] = len(self.c0)
            self.c0.append(0.0)
            self.terms.append({})
        self.c0[k] += c0
        for i, c in terms:
            self.terms[k][i] = self.terms[k].get(i, 0.0) + c

    def finish(self, n_src: int, drop_constant_zeros=True):
        """Freeze: returns (rows, cols) in column-major order and sets c0, G."""
        keep = [k for k in range(len(self.c0))
                if not (drop_constant_zeros and self.c0[k] == 0.0 and not any(self.terms[k].values()))]
        rc = np.array([key for key in self.keys], dtype=np.int64).reshape(-1, 2)[keep]
        order = np.lexsort((rc[:, 0], rc[:, 1]))
        keep = np.array(keep, dtype=np.int64)[order]
        self.rows, self.cols = rc[order, 0], rc[order, 1]
        self.c0v = np.array(self.c0)[keep]
        r, c, v = [], [], []
        for e, k in enumerate(keep):
            for i, coef in self.terms[k].items():
                if coef != 0.0:
                    r.append(e), c.append(i), v.append(coef)
        self.G = sp.csr_matrix((v, (r, c)), shape=(len(keep), n_src))
        return self.rows, self.cols

    def eval(self, src: np.ndarray) -> np.ndarray:
        return self.c0v + self.G @ src


class MIQPProblem:
    """The MIQP as one CasADi/Bonmin problem with fixed structure; per tick only numbers.

    Parameters of the CasADi problem: the nonzeros of the constraint matrix (the FOM
    rows' coefficients and the big-M's) and the objective scale; the bounds
    (lbx/ubx/lbg/ubg) are call arguments.

    Variables: w = [z (6N), e (4N, "offset" formulation only), delta (3 per block)].
    """

    def __init__(self, settings: MPCSettings, data: HorizonData, miqp: MIQPSettings):
        require_bonmin()
        N = settings.N
        if data.N != N:
            raise ValueError(f"HorizonData has N = {data.N}, settings N = {N}")
        self.settings, self.data, self.miqp, self.N, self.h = settings, data, miqp, N, settings.h
        self.formulation = miqp.formulation
        self.blocks = miqp.block_lengths(N)
        self.nb = len(self.blocks)
        self.block_of_step = np.repeat(np.arange(self.nb), self.blocks)
        self.nz = (NX + NU) * N
        self.ne = NX * N if self.formulation == "offset" else 0
        self.nc = self.nz + self.ne  # continuous variables
        self.nd = NMODES * self.nb
        self.nw = self.nc + self.nd
        self.templates = [QPTemplate((m,) * N, settings, data) for m in MODES]
        self.P_diag = cost_matrix(settings).diagonal()
        self._index_arrays()
        self._build_rows()
        self._build_solvers()
        self._ready = False

    # ---------------------------------------------------------------- structure
    def delta_col(self, b: int, j: int) -> int:
        return self.nc + NMODES * b + j

    def e_col(self, n: int, r: int) -> int:
        return self.nz + NX * n + r

    def _index_arrays(self):
        d, N = self.data, self.N
        n, j, r, k = np.meshgrid(np.arange(N), np.arange(NMODES), np.arange(NX), np.arange(NX), indexing="ij")
        self._iA = np.vectorize(d.iA)(n, j, r, k)  # (N, 3, 4, 4): A_j[r, k] at step n
        n, j, r, k = np.meshgrid(np.arange(N), np.arange(NMODES), np.arange(NX), np.arange(NU), indexing="ij")
        self._iB = np.vectorize(d.iB)(n, j, r, k)  # (N, 3, 4, 2)
        n, j, r = np.meshgrid(np.arange(N), np.arange(NMODES), np.arange(NX), indexing="ij")
        self._iF = np.vectorize(d.iF)(n, j, r)  # (N, 3, 4)
        t0 = self.templates[0]
        b = np.arange(t0.rows_bounds.start, t0.rows_bounds.stop)
        self._rows_u = b[: NU * N]  # u_bar_n[k] bound rows, order (n, k)
        self._rows_py = b[NU * N:]  # x_bar_n[p_y] bound rows, n = 1..N

    def _template_rows(self):
        """Per template: {row: [(col, Ax index)]} for its dynamics and cone rows."""
        out = []
        for t in self.templates:
            cols = np.repeat(np.arange(t.nz), np.diff(t.A_indptr))
            rows: dict = {}
            for k, (r, c) in enumerate(zip(t.A_indices, cols)):
                if r < t.rows_cone.stop:
                    rows.setdefault(int(r), []).append((int(c), k))
            out.append(rows)
        return out

    def _build_rows(self):
        """Logical rows (continuous part C w_c, right-hand side r, kind, mode, step):
        kind "on" (always: C w = r), "eq" (switched equality), "le" (switched C w <= r).

        paper:  dynamics of mode j at step n, a_j' z = r_j, switched by delta_jn;
        offset: x_bar_{n+1} = (sticking prediction) + e_n always on; e_n = 0 switched by the
                sticking binary; e_n = (sliding prediction - sticking prediction) switched by
                the sliding binary.  Same rows at integer binaries, but each M now bounds a
                difference of two modes' one-step predictions instead of a whole state.
        Cone rows of mode j: E x_bar_n + D u_bar_n <= G, switched by delta_jn (both)."""
        trows = self._template_rows()
        nAx = [len(t.Ax) for t in self.templates]
        ax_off = np.concatenate([[0], np.cumsum(nAx)])[:-1]
        nl = [t.m for t in self.templates]
        r_off_l = np.concatenate([[0], np.cumsum([2 * m for m in nl])])[:-1]  # rsrc = [l_0, u_0, l_1, ...]
        C = _Gather()
        rhs_c0, rhs_terms, kinds, modes, steps, erow = [], [], [], [], [], []

        def new_row(kind, j, n, r_terms, e_index=-1):
            kinds.append(kind), modes.append(j), steps.append(n)
            rhs_c0.append(0.0), rhs_terms.append(r_terms), erow.append(e_index)
            return len(kinds) - 1

        def lsrc(j, r):  # l_j[r]
            return int(r_off_l[j] + r)

        def usrc(j, r):  # u_j[r]
            return int(r_off_l[j] + nl[j] + r)

        for j, t in enumerate(self.templates):
            for r in range(t.rows_dyn.stop):
                n, comp = divmod(r, NX)
                if self.formulation == "paper":
                    i = new_row("eq", j, n, [(lsrc(j, r), 1.0)])
                    for c, k in trows[j][r]:
                        C.add(i, c, terms=[(ax_off[j] + k, 1.0)])
                elif j == 0:
                    i = new_row("on", 0, n, [(lsrc(0, r), 1.0)])
                    for c, k in trows[0][r]:
                        C.add(i, c, terms=[(ax_off[0] + k, 1.0)])
                    C.add(i, self.e_col(n, comp), c0=-1.0)
                    i = new_row("eq", 0, n, [], e_index=NX * n + comp)  # e_n = 0 when sticking
                    C.add(i, self.e_col(n, comp), c0=1.0)
                else:  # e_n - (a_0 - a_j)' z = r_j - r_0 when sliding in mode j
                    i = new_row("eq", j, n, [(lsrc(j, r), 1.0), (lsrc(0, r), -1.0)], e_index=NX * n + comp)
                    C.add(i, self.e_col(n, comp), c0=1.0)
                    xnext = NX * n + comp  # column of x_bar_{n+1}[comp]: coefficient 1 in every mode
                    for c, k in trows[j][r]:
                        if c != xnext:
                            C.add(i, c, terms=[(ax_off[j] + k, 1.0)])
                    for c, k in trows[0][r]:
                        if c != xnext:
                            C.add(i, c, terms=[(ax_off[0] + k, -1.0)])
            for (r, n, _c) in t.cone_rows:
                i = new_row("le", j, n, [(usrc(j, r), 1.0)])
                for c, k in trows[j][r]:
                    C.add(i, c, terms=[(ax_off[j] + k, 1.0)])
        self.nlrow = len(kinds)
        self._C = C
        C.finish(int(sum(nAx)))
        self._xnext_check = [(j, [k for r in range(t.rows_dyn.stop) for c, k in trows[j][r]
                                  if c == NX * (r // NX) + r % NX]) for j, t in enumerate(self.templates)]
        # right-hand sides
        R = _Gather()
        for i, terms in enumerate(rhs_terms):
            R.add(i, 0, c0=rhs_c0[i], terms=terms)
        R.finish(int(sum(2 * m for m in nl)), drop_constant_zeros=False)
        self._R, self._R_order = R, R.rows  # rows of R's entries (one per logical row)
        self.kinds = np.array(kinds)
        self.lmode = np.array(modes)
        self.lstep = np.array(steps)
        self.lerow = np.array(erow)
        # MIQP rows: "on" -> 1, "eq" -> 2 (upper, lower), "le" -> 1; then one row per block
        Cc = sp.csc_matrix((np.arange(1, len(C.rows) + 1, dtype=float), (C.rows, C.cols)),
                           shape=(self.nlrow, self.nc)).tocsr()
        entries_r, entries_c, entries_s = [], [], []  # source: C value k (>= 0), M value -(m+1), one: None
        mrow = 0
        self.row_of = []  # (logical row, side) per MIQP row; side 0 on/upper, 1 lower
        n_M = 0
        self._M_of = []  # per switched MIQP row: (mrow, logical row, side)
        for i in range(self.nlrow):
            sides = (0, 1) if kinds[i] == "eq" else (0,)
            start, stop = Cc.indptr[i], Cc.indptr[i + 1]
            for side in sides:
                for c, s in zip(Cc.indices[start:stop], Cc.data[start:stop]):
                    entries_r.append(mrow), entries_c.append(c), entries_s.append(int(s) - 1)
                if kinds[i] != "on":
                    entries_r.append(mrow), entries_c.append(self.delta_col(self.block_of_step[steps[i]], modes[i]))
                    entries_s.append(-(n_M + 1))
                    self._M_of.append((mrow, i, side))
                    n_M += 1
                self.row_of.append((i, side))
                mrow += 1
        self.n_switched = n_M
        self.n_logical_miqp = mrow
        for b in range(self.nb):
            for j in range(NMODES):
                entries_r.append(mrow), entries_c.append(self.delta_col(b, j)), entries_s.append(None)
            mrow += 1
        self.m = mrow
        er, ec = np.array(entries_r), np.array(entries_c)
        order = np.lexsort((er, ec))
        er, ec = er[order], ec[order]
        if np.any((np.diff(ec) == 0) & (np.diff(er) == 0)):
            raise AssertionError("duplicate entries in the MIQP pattern")
        srcs = [entries_s[k] for k in order]
        nC = len(C.rows)
        # values = vsrc[perm], vsrc = [C values, M values, 1]
        self.perm = np.array([nC + n_M if s is None else (s if s >= 0 else nC - s - 1) for s in srcs], dtype=np.int64)
        self.indices = er.astype(np.int64)
        self.indptr = np.searchsorted(ec, np.arange(self.nw + 1)).astype(np.int64)
        self._vsrc = np.zeros(nC + n_M + 1)
        self._vsrc[-1] = 1.0
        self._M_rows = np.array([m for m, _, _ in self._M_of], dtype=np.int64)
        self._M_lrow = np.array([i for _, i, _ in self._M_of], dtype=np.int64)
        self._M_side = np.array([s for _, _, s in self._M_of], dtype=np.int64)
        on = [k for k, (i, _) in enumerate(self.row_of) if kinds[i] == "on"]
        self._on_rows = np.array(on, dtype=np.int64)
        self._on_lrow = np.array([self.row_of[k][0] for k in on], dtype=np.int64)
        self.p = np.zeros(len(self.perm) + 1)
        self.lbg = np.full(self.m, -np.inf)
        self.ubg = np.full(self.m, np.inf)
        self.lbg[self.n_logical_miqp:] = self.ubg[self.n_logical_miqp:] = 1.0
        self.lbx = np.zeros(self.nw)
        self.ubx = np.ones(self.nw)

    def _build_solvers(self):
        # Bonmin sees scaled variables and rows (w = sw * omega, rows divided by rs, both
        # per tick): parameters = [matrix nonzeros, objective weights (nz), objective scale].
        w = ca.SX.sym("w", self.nw)
        a = ca.SX.sym("a", len(self.perm))
        pw = ca.SX.sym("pw", self.nz)
        scale = ca.SX.sym("scale")
        A = ca.SX(ca.Sparsity(self.m, self.nw, self.indptr.tolist(), self.indices.tolist()), a)
        z = w[: self.nz]
        f = scale * 0.5 * ca.dot(pw * z, z)
        nlp = {"x": w, "p": ca.vertcat(a, pw, scale), "f": f, "g": ca.mtimes(A, w)}
        self._nz_col = np.repeat(np.arange(self.nw), np.diff(self.indptr))
        s = self.miqp
        opts = {f"bonmin.{k}": v for k, v in {
            "algorithm": s.algorithm, "time_limit": s.time_limit_s,
            "bb_log_level": 0, "nlp_log_level": 0, "lp_log_level": 0, "milp_log_level": 0,
            "oa_log_level": 0, "fp_log_level": 0, "print_level": 0, "sb": "yes",
            "hessian_constant": "yes", "jac_c_constant": "yes", "jac_d_constant": "yes",
            "cutoff_decr": 1e-9,  # on the scaled objective: an incumbent must improve by 1e-9 relative
        }.items()}
        opts.update({f"bonmin.{k}": v for k, v in s.options.items()})
        base = {"discrete": [False] * self.nc + [True] * self.nd, "print_time": False, **opts}
        self.solver = ca.nlpsol("miqp", "bonmin", nlp, base)
        self.cut_solver = ca.nlpsol("miqp_cut", "bonmin", nlp, {**base, "bonmin.cutoff": 1.0 + s.cutoff_rel})
        self._nlp, self._base_opts = nlp, base
        self._accurate = None  # built on first use: Ipopt bounds not relaxed (fixed-binary checks)

    def accurate_solver(self):
        if self._accurate is None:
            self._accurate = ca.nlpsol("miqp_accurate", "bonmin", self._nlp,
                                       {**self._base_opts, "bonmin.bound_relax_factor": 1e-10})
        return self._accurate

    # ---------------------------------------------------------------- numbers
    def level_box(self, level: float | None) -> tuple[np.ndarray, np.ndarray]:
        """Bounds on z implied by J(z) <= level: every term of J is <= J, so
        |x_bar_n[i]| <= sqrt(level / Q_ii) (Q + Q_N at n = N) and |u_bar_n[k]| <= sqrt(level / R_kk);
        unbounded where the weight is 0 (p_y) or without a level."""
        if level is None or not np.isfinite(level):
            return np.full(self.nz, -np.inf), np.full(self.nz, np.inf)
        with np.errstate(divide="ignore"):
            r = np.sqrt(max(level, 0.0) / (0.5 * self.P_diag))  # P = 2 diag(weights)
        return -r, r

    def reach_box(self, level: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) of z: u_bar from the input bounds, x_bar by interval reachability over
        all modes, p_y clipped to its bound; with ``level``, intersected with the box of
        J <= level at every step (valid for every point that can beat that cost).
        Needs the templates updated (for the bounds)."""
        buf, N, h = self.data.buf, self.N, self.h
        t0 = self.templates[0]
        llo, lhi = self.level_box(level)
        ulo = np.maximum(t0.l[self._rows_u], llo[NX * N:]).reshape(N, NU)
        uhi = np.minimum(t0.u[self._rows_u], lhi[NX * N:]).reshape(N, NU)
        bad = ulo > uhi  # the level excludes every input: keep the nearest bound (infeasible anyway)
        ulo[bad] = uhi[bad] = np.where(np.abs(ulo[bad]) < np.abs(uhi[bad]), ulo[bad], uhi[bad])
        xlo = llo[: NX * N].reshape(N, NX).copy()
        xhi = lhi[: NX * N].reshape(N, NX).copy()
        xlo[:, 3] = np.maximum(xlo[:, 3], t0.l[self._rows_py])
        xhi[:, 3] = np.minimum(xhi[:, 3], t0.u[self._rows_py])
        A, B, F = buf[self._iA], buf[self._iB], buf[self._iF]
        dxs = self.data.block("dxs").reshape(N, NX)
        xc, xr = self.data.block("xbar0").copy(), np.zeros(NX)
        lo, hi = np.empty((N, NX)), np.empty((N, NX))
        eye = np.eye(NX)
        for n in range(N):
            uc, ur = 0.5 * (ulo[n] + uhi[n]), 0.5 * (uhi[n] - ulo[n])
            M = np.broadcast_to(eye, (NMODES, NX, NX)) if n == 0 else eye + h * A[n]
            c = M @ xc + h * (B[n] @ uc) + h * F[n] - dxs[n]
            r = np.abs(M) @ xr + h * (np.abs(B[n]) @ ur)
            lo[n] = np.maximum((c - r).min(axis=0), xlo[n])
            hi[n] = np.minimum((c + r).max(axis=0), xhi[n])
            empty = lo[n] > hi[n]  # nothing reachable within the bounds: the MIQP is infeasible
            lo[n, empty] = hi[n, empty] = np.clip(0.5 * (lo[n, empty] + hi[n, empty]), xlo[n, empty], xhi[n, empty])
            xc, xr = 0.5 * (lo[n] + hi[n]), 0.5 * (hi[n] - lo[n])
        pad = 1e-9 * (1.0 + np.abs(np.concatenate([lo, hi])).max())  # round-off of the hull
        zlo = np.concatenate([(lo - pad).ravel(), ulo.ravel()])
        zhi = np.concatenate([(hi + pad).ravel(), uhi.ravel()])
        return zlo, zhi

    def update(self, level: float | None = None) -> None:
        """Fill every number of this tick from the (already filled) HorizonData.

        level: a cost bound J <= level that the solutions sought must meet (the cutoff);
        it tightens the variable box, hence the M's.  Points above it may be cut off."""
        for t in self.templates:
            t.update(self.data)
        if not self._ready:
            for j, ks in self._xnext_check:
                if not np.all(self.templates[j].Ax[ks] == 1.0):
                    raise AssertionError("QP layout changed: x_bar_{n+1} coefficient is not 1")
        src = np.concatenate([t.Ax for t in self.templates])
        rsrc = np.concatenate([np.concatenate([t.l, t.u]) for t in self.templates])
        cvals = self._C.eval(src)
        rhs = np.empty(self.nlrow)
        rhs[self._R_order] = self._R.eval(rsrc)
        Cm = sp.csc_matrix((cvals, (self._C.rows, self._C.cols)), shape=(self.nlrow, self.nc))
        Cp, Cn = Cm.maximum(0.0).tocsr(), Cm.minimum(0.0).tocsr()
        zlo, zhi = self.reach_box(level)
        self.level = level
        wlo, whi = np.concatenate([zlo, np.zeros(self.ne)]), np.concatenate([zhi, np.zeros(self.ne)])
        if self.ne:
            # e box: hull of 0 (sticking) and of each sliding mode's offset over the z box
            amax0, amin0 = Cp @ whi + Cn @ wlo, Cp @ wlo + Cn @ whi
            sel = (self.lerow >= 0) & (self.lmode > 0)
            elo, ehi = np.zeros(self.ne), np.zeros(self.ne)
            np.minimum.at(elo, self.lerow[sel], rhs[sel] - amax0[sel])
            np.maximum.at(ehi, self.lerow[sel], rhs[sel] - amin0[sel])
            pad = 1e-9 * (1.0 + np.abs(np.concatenate([elo, ehi])).max())
            wlo[self.nz:], whi[self.nz:] = elo - pad, ehi + pad
        amax, amin = Cp @ whi + Cn @ wlo, Cp @ wlo + Cn @ whi
        U, L = amax - rhs, amin - rhs
        U = U + 1e-9 * (1.0 + np.abs(U))  # a hair of slack for the round-off of the sums
        L = L - 1e-9 * (1.0 + np.abs(L))
        # MIQP rows
        nC = len(cvals)
        Mv = np.where(self._M_side == 0, U[self._M_lrow], L[self._M_lrow])
        self._vsrc[:nC], self._vsrc[nC:-1] = cvals, Mv
        self.p[:-1] = self._vsrc[self.perm]
        up = self._M_side == 0
        self.lbg[: self.n_logical_miqp] = -np.inf
        self.ubg[: self.n_logical_miqp] = np.inf
        self.ubg[self._M_rows[up]] = rhs[self._M_lrow[up]] + Mv[up]
        self.lbg[self._M_rows[~up]] = rhs[self._M_lrow[~up]] + Mv[~up]
        self.lbg[self._on_rows] = self.ubg[self._on_rows] = rhs[self._on_lrow]
        self.lbx[: self.nc], self.ubx[: self.nc] = wlo, whi
        self.lbx[self.nc:], self.ubx[self.nc:] = 0.0, 1.0
        self.zlo, self.zhi, self.wlo, self.whi = zlo, zhi, wlo, whi
        self._U, self._L, self._rhs = U, L, rhs
        self._ready = True

    @property
    def switched_rows(self) -> np.ndarray:
        """Indices of the big-M rows (each switched by one binary)."""
        return self._M_rows

    def matrix(self) -> sp.csc_matrix:
        """The constraint matrix of this tick (for checks)."""
        return sp.csc_matrix((self.p[:-1].copy(), self.indices, self.indptr), shape=(self.m, self.nw))

    def big_m(self) -> dict:
        """This tick's M's: {mode: {"upper": U, "lower": L}} over its switched rows
        (L is nan for inequality rows)."""
        out = {}
        for j, name in enumerate(MODES):
            sel = (self.lmode == j) & (self.kinds != "on")
            out[name] = {"upper": self._U[sel].copy(),
                         "lower": np.where(self.kinds[sel] == "eq", self._L[sel], np.nan)}
        return out

    # ---------------------------------------------------------------- schedules
    def binaries(self, schedule) -> np.ndarray:
        """The delta vector of a schedule; ValueError if the schedule is not constant over
        the blocks (it is then no point of the blocked MIQP)."""
        sched = parse_schedule(schedule, self.N)
        d = np.zeros(self.nd)
        for b in range(self.nb):
            ms = {sched[n] for n in np.flatnonzero(self.block_of_step == b)}
            if len(ms) != 1:
                raise ValueError(f"schedule {schedule_label(sched)} is not constant over the blocks "
                                 f"{list(self.blocks)} (block {b} mixes modes)")
            d[NMODES * b + ms.pop()] = 1.0
        return d

    def representable(self, schedule) -> bool:
        try:
            self.binaries(schedule)
            return True
        except ValueError:
            return False

    def schedule_of(self, delta: np.ndarray) -> tuple:
        per_block = np.asarray(delta).reshape(self.nb, NMODES).argmax(axis=1)
        return tuple(int(m) for m in per_block[self.block_of_step])

    def point(self, z: np.ndarray, schedule) -> np.ndarray:
        """The MIQP point w of a FOM solution z of ``schedule`` (e from the dynamics rows)."""
        w = np.zeros(self.nw)
        w[: self.nz] = z
        if self.ne:
            on = self.kinds == "on"
            Cm = sp.csc_matrix((self._C.eval(np.concatenate([t.Ax for t in self.templates])),
                                (self._C.rows, self._C.cols)), shape=(self.nlrow, self.nc)).tocsr()
            # "on" rows: a_0' z - e = r_0  ->  e = a_0' z - r_0
            az = Cm[:, : self.nz] @ z
            idx = np.flatnonzero(on)  # created in the order of the sticking dynamics rows r = 4n + comp
            e = az[idx] - self._rhs[idx]
            w[self.nz: self.nc] = e
        w[self.nc:] = self.binaries(schedule)
        return w

    # ---------------------------------------------------------------- solving
    def solve(self, scale: float = 1.0, cutoff: bool = False, fixed=None, x0=None,
              accurate: bool = False) -> MIQPSolution:
        """Solve the MIQP of the current numbers (``update`` first).

        scale: objective scale (Bonmin minimises scale * J; J is reported unscaled);
        cutoff: use the instance whose cutoff is (1 + cutoff_rel) / scale on J;
        fixed: a schedule to fix the binaries to (the MIQP reduces to one QP);
        accurate: Ipopt with (almost) unrelaxed bounds: ~1e-8 relative on J instead of ~1e-6.
        """
        if not self._ready:
            raise RuntimeError("MIQPProblem.update() must run before solve()")
        lbx, ubx = self.lbx.copy(), self.ubx.copy()
        if fixed is not None:
            lbx[self.nc:] = ubx[self.nc:] = self.binaries(fixed)
        if x0 is None:
            x0 = np.concatenate([0.5 * (lbx[: self.nc] + ubx[: self.nc]), np.full(self.nd, 1.0 / NMODES)])
            if fixed is not None:
                x0[self.nc:] = lbx[self.nc:]
        # scaling: each continuous variable by its box, each row by its largest coefficient
        sw = np.ones(self.nw)
        sw[: self.nc] = np.maximum(np.maximum(np.abs(lbx[: self.nc]), np.abs(ubx[: self.nc])), 1e-12)
        vals = self.p[:-1] * sw[self._nz_col]
        rs = np.zeros(self.m)
        np.maximum.at(rs, self.indices, np.abs(vals))
        rs = np.where(rs > 0, rs, 1.0)
        ps = np.concatenate([vals / rs[self.indices], self.P_diag * sw[: self.nz] ** 2, [scale]])
        if accurate:
            if cutoff:
                raise ValueError("accurate solves have no cutoff")
            solver = self.accurate_solver()
        else:
            solver = self.cut_solver if cutoff else self.solver
        t0 = time.perf_counter()
        try:
            with contextlib.redirect_stdout(_NULL):
                r = solver(x0=x0 / sw, p=ps, lbx=lbx / sw, ubx=ubx / sw, lbg=self.lbg / rs, ubg=self.ubg / rs)
            status = str(solver.stats().get("return_status", "unknown"))
        except RuntimeError as e:  # CasADi wraps Bonmin errors
            return MIQPSolution(False, f"error: {e}".splitlines()[0][:200], float("nan"), None, None,
                                time.perf_counter() - t0)
        dt = time.perf_counter() - t0
        w = np.array(r["x"], dtype=float).ravel() * sw
        cut = (1.0 + self.miqp.cutoff_rel) / scale if cutoff else None
        ok, viol, integ = self.check(w, lbx, ubx)
        if not ok:
            return MIQPSolution(False, status, float("nan"), None, None, dt, viol, integ, cut)
        z = w[: self.nz]
        J = float(0.5 * np.dot(self.P_diag * z, z))
        return MIQPSolution(True, status, J, z.copy(), self.schedule_of(w[self.nc:]), dt, viol, integ, cut, w)

    def check(self, w, lbx=None, ubx=None, tol=1e-6, int_tol=1e-4) -> tuple[bool, float, float]:
        """(feasible, max violation, max integrality error) of a point of the MIQP."""
        lbx = self.lbx if lbx is None else lbx
        ubx = self.ubx if ubx is None else ubx
        if w.shape != (self.nw,) or not np.all(np.isfinite(w)):
            return False, float("inf"), float("inf")
        g = self.matrix() @ w
        scale_g = 1.0 + np.maximum(np.abs(np.where(np.isfinite(self.lbg), self.lbg, 0)),
                                   np.abs(np.where(np.isfinite(self.ubg), self.ubg, 0)))
        vg = np.maximum(self.lbg - g, g - self.ubg) / scale_g
        vx = np.maximum(lbx - w, w - ubx)
        viol = float(max(vg.max(initial=0.0), vx.max(initial=0.0)))
        d = w[self.nc:].reshape(self.nb, NMODES)
        integ = float(np.abs(d - np.round(d)).max())
        ok = viol <= tol and integ <= int_tol and np.all(np.round(d).sum(axis=1) == 1)
        return bool(ok), viol, integ


