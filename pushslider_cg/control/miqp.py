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
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
import scipy.sparse as sp

from ..dynamics import native
from .families import paper_families, schedule_label
from .fom import ControlResult, FOMController, check_nominal, check_state
from ..dynamics.model import MODES, NMODES, NU, NX
from ..dynamics.params import MPCSettings, SliderParams, check_finite, check_positive, settings_from_dict, settings_to_dict
from .qp import HorizonData, QPTemplate, cost_matrix, parse_schedule, unpack
from .solvers import make_solver

TRIVIAL_COST = 1e-12  # a FOM cost this small is optimal to this absolute tolerance (J >= 0)
ALGORITHMS = ("B-BB", "B-OA", "B-QG", "B-Hyb", "B-Ecp", "B-iFP")
__all__ = ["MIQPSettings", "MIQPController", "MIQPProblem", "MIQPSolution", "bonmin_available",
           "require_bonmin", "ALGORITHMS"]


def bonmin_available() -> bool:
    return bool(ca.has_nlpsol("bonmin"))


def require_bonmin() -> None:
    """Raise RuntimeError with a clear message when CasADi has no Bonmin plugin."""
    if not bonmin_available():
        raise RuntimeError(
            f"the MIQP controller needs CasADi's Bonmin plugin, and this casadi {ca.__version__} "
            f"({ca.__file__}) has none (casadi.has_nlpsol('bonmin') is False); install a casadi "
            "build that ships Bonmin (the PyPI wheels do), or use --mode fom")


def _int(name, v, lo=1):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
        raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
    return int(v)


FORMULATIONS = ("offset", "paper")
MIQP_SOLVERS = ("bnb", "bonmin")
BLOCK_KEYWORDS = ("auto", "none")


@dataclass(frozen=True)
class MIQPSettings:
    """Settings of the MIQP controller (the TOML section ``[miqp]``).

    N: horizon of the MIQP if it should differ from the MPCSettings' N; default None =
       the MPCSettings' N (35, the paper's): with horizons of 10-15 the closed loop (MIQP
       or FOM alike) keeps a y offset of 1-3 mm on ``line``.
    blocks: mode blocking: the lengths of the blocks over which the mode is held (sum N);
       "auto" (default) = [1, 1, N - 2]: 3 blocks, 9 binaries, 27 schedules (each of the
       first two steps free, then one mode for the rest); "none" = one block per step
       (3N binaries).  Bonmin's B-BB on this big-M relaxation explores close to every
       schedule (the relaxation lets the sticking dynamics run with inputs outside the
       sticking cone), so its solve time grows like 3^blocks: 27 schedules at N = 35 take
       ~2-3 s; bnb bounds the many-block tree by the perspective relaxation
       (``perspective.py``): N = 10 unblocked in ~20-30 ms per tick.
       Blocks whose first blocks are longer than 1 (e.g. [1, 4, 30]) make the closed
       loop procrastinate ("stick now, slide over steps 1-4", re-planned every tick) and
       leave a 5 mm offset; single steps first avoid that.  A first block of length 1
       keeps the paper's families feasible points of the MIQP.
    solver: "bnb" (default): branch and bound over mode schedules with the project's QPs
       (``bnb.py``): the proven optimum in milliseconds; "bonmin": the big-M MIQP through
       Bonmin (the independent reference, seconds per tick).
    node_limit: bnb: QP solves per tick at most; then the incumbent is applied and the tick
       counts as limited (``miqp_limited``), with its certified optimality gap.
    gap_rel: bnb: the relative optimality tolerance of "proven" (a node is pruned when its
       certified bound is >= J_inc (1 - gap_rel)).
    time_limit_s: the time limit per solve: bnb's wall clock (then as node_limit), Bonmin's
       own CPU clock (with no feasible point by then the tick applies the FOM solution,
       counted in miqp_fallbacks).
    algorithm: Bonmin's algorithm; B-BB (NLP-based branch and bound) is exact.
    fom_cutoff: pass the best paper-family FOM cost J_F (Clarabel) as Bonmin's cutoff
       J_F (1 + cutoff_rel) and tighten the variable box to J <= that level: every
       family is a feasible point of the MIQP, so no better point is lost.
    cutoff_rel: relative slack of that cutoff (QP solver tolerance).
    polish: re-solve the QP of the schedule Bonmin chose (Clarabel): exact cost, plan.
    formulation: "offset" (default): x_bar_{n+1} = sticking prediction + e_n, and e_n
       switched per mode (M's bound a difference of two modes' predictions, ~3x faster at
       N = 35); "paper": the paper's rows on x_bar_{n+1} directly.  Identical at integer
       binaries.
    options: further Bonmin/Ipopt options, passed verbatim, names without "bonmin.".
    """

    N: int | None = None
    blocks: object = "auto"
    solver: str = "bnb"
    node_limit: int = 100000
    gap_rel: float = 1e-6
    time_limit_s: float = 10.0
    algorithm: str = "B-BB"
    fom_cutoff: bool = True
    cutoff_rel: float = 1e-3
    polish: bool = True
    formulation: str = "offset"
    options: dict = field(default_factory=dict)

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        if self.N is not None:
            set_("N", _int("N (MIQP horizon)", self.N))
        if self.blocks is None:
            set_("blocks", "none")
        if isinstance(self.blocks, str):
            if self.blocks not in BLOCK_KEYWORDS:
                raise ValueError(f"blocks must be a list of block lengths or one of {list(BLOCK_KEYWORDS)}, "
                                 f"got {self.blocks!r}")
        else:
            if isinstance(self.blocks, bytes) or not hasattr(self.blocks, "__iter__"):
                raise ValueError(f"blocks must be a list of positive block lengths, got {self.blocks!r}")
            b = tuple(_int(f"blocks[{i}]", v) for i, v in enumerate(self.blocks))
            if not b:
                raise ValueError('blocks must not be empty (use "none" for one block per step)')
            if self.N is not None and sum(b) != self.N:
                raise ValueError(f"blocks must sum to N = {self.N}, got {list(b)} (sum {sum(b)})")
            set_("blocks", b)
        if self.solver not in MIQP_SOLVERS:
            raise ValueError(f"solver must be one of {list(MIQP_SOLVERS)}, got {self.solver!r}")
        set_("node_limit", _int("node_limit", self.node_limit))
        g = check_finite("gap_rel", self.gap_rel)
        if not 0 <= g < 1:
            raise ValueError(f"gap_rel must be in [0, 1), got {self.gap_rel!r}")
        set_("gap_rel", g)
        set_("time_limit_s", check_positive("time_limit_s", self.time_limit_s))
        if self.algorithm not in ALGORITHMS:
            raise ValueError(f"algorithm must be one of {list(ALGORITHMS)}, got {self.algorithm!r}")
        for k in ("fom_cutoff", "polish"):
            if not isinstance(getattr(self, k), bool):
                raise ValueError(f"{k} must be true or false, got {getattr(self, k)!r}")
        c = check_finite("cutoff_rel", self.cutoff_rel)
        if c < 0:
            raise ValueError(f"cutoff_rel must be >= 0, got {self.cutoff_rel!r}")
        set_("cutoff_rel", c)
        if self.formulation not in FORMULATIONS:
            raise ValueError(f"formulation must be one of {list(FORMULATIONS)}, got {self.formulation!r}")
        if not isinstance(self.options, dict) or not all(isinstance(k, str) for k in self.options):
            raise ValueError(f"options must be a table of Bonmin option names to values, got {self.options!r}")
        set_("options", dict(self.options))

    def block_lengths(self, N: int) -> tuple:
        """The block lengths for horizon N ("auto": [1, 1, N - 2]; "none": N ones)."""
        if self.blocks == "none":
            return (1,) * N
        if self.blocks == "auto":
            return (1,) * N if N <= 3 else (1, 1, N - 2)
        if sum(self.blocks) != N:
            raise ValueError(f"miqp.blocks must sum to the horizon N = {N}, got {list(self.blocks)}")
        return self.blocks

    @classmethod
    def from_dict(cls, d: dict | None, where: str = "miqp"):
        return settings_from_dict(cls, d, where)

    def to_dict(self) -> dict:
        return settings_to_dict(self)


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


class MIQPController:
    """MPC by the MIQP: the same interface as FOMController.

    ``settings`` is the MPCSettings in force, with N = the MIQP horizon (the run loop
    builds nominals of that length).  solver "bnb" (default): each tick is the branch and
    bound of ``bnb.BnBSolver`` seeded with the FOM families (paper, same N) and the previous
    optimum shifted; ``miqp_proven`` / ``miqp_limited`` count the ticks proven optimal and
    those stopped by the node or time limit (the incumbent applied).  solver "bonmin": the
    internal FOM is solved first (its cost is the cutoff and its solution the fallback),
    then Bonmin.  ``fallbacks`` (= ``miqp_fallbacks``) counts ticks where the solver gave no
    feasible point and the FOM solution was applied.
    """

    def __init__(self, slider: SliderParams | None = None, settings: MPCSettings | None = None,
                 miqp: MIQPSettings | None = None, families: dict | None = None,
                 model: native.NativeModel | None = None):
        self.slider = slider or SliderParams()
        self.miqp = miqp or MIQPSettings()
        if self.miqp.solver == "bonmin":
            require_bonmin()
        base = settings or MPCSettings()
        N = self.miqp.N or base.N
        self.settings = base.with_(N=N)
        # The FOM with the same settings (and QP solver); its cost is the cutoff: cutoff_rel
        # covers the solver's tolerance (OSQP at eps 1e-5 is ~1e-6 relative after polishing).
        self.fom = FOMController(self.slider, self.settings, families=families or paper_families(N), model=model)
        self.data = self.fom.data  # one linearisation per tick, shared
        self.blocks = self.miqp.block_lengths(N)
        self._problem = MIQPProblem(self.settings, self.data, self.miqp) if self.miqp.solver == "bonmin" else None
        self._cut_families = [k for k, s in self.fom.families.items() if self.representable(s)]
        self.bnb = None
        if self.miqp.solver == "bnb":
            from .bnb import BnBSolver

            self.bnb = BnBSolver(self.settings, self.data, self.blocks, time_limit_s=self.miqp.time_limit_s,
                                 node_limit=self.miqp.node_limit, gap_rel=self.miqp.gap_rel)
        self.miqp_proven = 0  # bnb: ticks proven optimal (to gap_rel)
        self.miqp_limited = 0  # bnb: ticks stopped by the node / time limit (incumbent applied)
        self.last_bnb = None
        self._polish: dict = {}  # schedule -> (QPTemplate, solver, set up?)
        self.miqp_fallbacks = 0
        self.cutoff_confirmations = 0  # ticks where nothing beat the FOM cutoff (FOM schedule optimal)
        self.trivial_ticks = 0  # ticks where a FOM family had J <= TRIVIAL_COST (optimal, no Bonmin call)
        self.ticks = 0
        self.last: MIQPSolution | None = None

    @property
    def fallbacks(self) -> int:
        return self.miqp_fallbacks

    @property
    def problem(self) -> MIQPProblem:
        """The big-M MIQP through Bonmin (built on first use with solver "bnb")."""
        if self._problem is None:
            self._problem = MIQPProblem(self.settings, self.data, self.miqp)
        return self._problem

    def representable(self, schedule) -> bool:
        """Is the schedule constant over the blocks (a point of the blocked MIQP)?"""
        from .bnb import representable

        return representable(parse_schedule(schedule, self.settings.N), self.blocks)

    # ------------------------------------------------------------------
    def _check(self, x0, Xs, Us):
        N = self.settings.N
        x0 = check_state("x0 (measured state)", x0)
        Xs, Us = check_nominal(Xs, Us, N)
        return x0, Xs, Us

    def prepare(self, x0, Xs, Us) -> None:
        """Fill this tick's numbers (linearisation, FOM QPs and the MIQP) without solving."""
        x0, Xs, Us = self._check(x0, Xs, Us)
        self.fom.prepare(x0, Xs, Us)
        if self._problem is not None:
            self._problem.update()

    def _ref_cost(self) -> float:
        xb = self.data.block("xbar0")
        s = self.settings
        return float(xb @ ((np.array(s.Q) + np.array(s.Q_N)) * xb)) + 1e-12

    def solve_miqp(self, fom_res: ControlResult | None = None) -> MIQPSolution:
        """Fill the MIQP numbers of the prepared tick (``fom.prepare`` or ``fom.control`` done)
        and solve it; with ``fom_res`` (and fom_cutoff) its best representable family's cost
        J_F gives Bonmin's cutoff J_F (1 + cutoff_rel) and the box of J <= that level."""
        cands = {}
        if fom_res is not None and self.miqp.fom_cutoff:
            cands = {k: fom_res.costs[k] for k in self._cut_families if np.isfinite(fom_res.costs.get(k, np.nan))}
        if not cands:
            self.problem.update()
            return self.problem.solve(scale=1.0 / max(self._ref_cost(), 1e-14))
        best = min(cands, key=cands.get)
        if cands[best] <= TRIVIAL_COST:
            # J >= 0 everywhere: a family at J ~ 0 (the slider on its nominal) is optimal.
            sol = self._fom_point(best, fom_res)
            if sol is not None:
                self.trivial_ticks += 1
                return sol
        Jc = max(cands[best], 1e-14)
        self.problem.update(level=Jc * (1.0 + self.miqp.cutoff_rel))
        sol = self.problem.solve(scale=1.0 / Jc, cutoff=True)
        if not sol.ok and sol.status == "INFEASIBLE":
            # Nothing beats the FOM family by cutoff_rel: that family's schedule is optimal
            # (to cutoff_rel).  Solve the MIQP with its binaries fixed for the exact point.
            fixed = self.problem.solve(scale=1.0 / Jc, fixed=self.fom.families[best])
            fixed.solve_time_s += sol.solve_time_s
            fixed.status = f"cutoff not beaten ({best} optimal); fixed: {fixed.status}"
            fixed.cutoff = sol.cutoff
            if fixed.ok:
                self.cutoff_confirmations += 1
            return fixed
        return sol

    def _fom_point(self, fam: str, fom_res: ControlResult) -> MIQPSolution | None:
        """The MIQP point of the FOM family ``fam`` (winner of fom_res), verified."""
        if fom_res.family != fam or fom_res.x_bar is None:
            return None
        self.problem.update()
        z = np.concatenate([fom_res.x_bar.T.ravel(), fom_res.u_bar.T.ravel()])
        w = self.problem.point(z, self.fom.families[fam])
        ok, viol, integ = self.problem.check(w)
        if not ok:
            return None
        J = float(0.5 * np.dot(self.problem.P_diag * z, z))
        return MIQPSolution(True, f"trivial: FOM {fam} cost {J:.1e} <= {TRIVIAL_COST:g} (J >= 0)", J, z,
                            self.problem.schedule_of(w[self.problem.nc:]), 0.0, viol, integ, None, w)

    def solve_fixed(self, x0, Xs, Us, schedule) -> MIQPSolution:
        """The MIQP with its binaries fixed to ``schedule`` (must be constant over the
        blocks): equals that schedule's FOM QP."""
        self.prepare(x0, Xs, Us)
        self.problem.update()
        return self.problem.solve(scale=1.0 / max(self._ref_cost(), 1e-14), fixed=schedule, accurate=True)

    def polish(self, schedule) -> tuple:
        """(QPResult, template) of the FOM QP of ``schedule`` on this tick's data (Clarabel)."""
        key = tuple(schedule)
        if key not in self._polish:
            if len(self._polish) > 256:
                self._polish.clear()
            self._polish[key] = [QPTemplate(key, self.settings, self.data), make_solver("clarabel"), False]
        entry = self._polish[key]
        t, solver, ready = entry
        t.update(self.data)
        if not ready:
            solver.setup(t.P, t.q, t.A(), t.l, t.u)
            entry[2] = True
        else:
            solver.update(t.Ax, t.l, t.u)
        return solver.solve(), t

    def control(self, x0, Xs, Us) -> ControlResult:
        """One tick: measured state x0, nominal states Xs (4, N+1), nominal inputs Us (2, N)."""
        N = self.settings.N
        x0, Xs, Us = self._check(x0, Xs, Us)
        self.ticks += 1
        if self.bnb is not None:
            return self._control_bnb(x0, Xs, Us)
        fom_res = self.fom.control(x0, Xs, Us)  # fills self.data
        sol = self.solve_miqp(fom_res)
        self.last = sol
        costs = {"miqp": sol.cost, **{f"fom:{k}": v for k, v in fom_res.costs.items()}}
        statuses = {"miqp": sol.status, **{f"fom:{k}": v for k, v in fom_res.statuses.items()}}
        times = {"miqp": sol.solve_time_s, **{f"fom:{k}": v for k, v in fom_res.solve_times_s.items()}}
        iters = {f"fom:{k}": v for k, v in fom_res.iterations.items()}
        if not sol.ok:
            self.miqp_fallbacks += 1
            why = f"FOM {fom_res.family or fom_res.fallback} (MIQP: {sol.status}, no feasible point)"
            fam = f"fom:{fom_res.family}" if fom_res.family else None
            return ControlResult(u=fom_res.u, family=fam, costs=costs, statuses=statuses,
                                 solve_times_s=times, iterations=iters, fallback=why, x_bar=fom_res.x_bar,
                                 u_bar=fom_res.u_bar, u_plan=fom_res.u_plan, failed=["miqp"])
        z = sol.z
        if self.miqp.polish:
            qp, _ = self.polish(sol.schedule)
            times["polish"] = qp.solve_time_s
            statuses["polish"] = qp.status
            if qp.ok:
                costs["miqp_bonmin"] = sol.cost
                costs["miqp"] = qp.cost
                z = qp.z
        x_bar, u_bar = unpack(z, N)
        u_plan = np.clip(Us + u_bar, self.settings.u_lower[:, None], self.settings.u_upper[:, None])
        return ControlResult(u=u_plan[:, 0].copy(), family=schedule_label(sol.schedule), costs=costs,
                             statuses=statuses, solve_times_s=times, iterations=iters,
                             x_bar=x_bar, u_bar=u_bar, u_plan=u_plan)

    def _control_bnb(self, x0, Xs, Us) -> ControlResult:
        """One tick by branch and bound (``bnb.py``); the FOM only when it finds no point."""
        N = self.settings.N
        self.fom.prepare(x0, Xs, Us)
        res = self.bnb.solve(self.fom.families)
        self.last_bnb = res
        if res.status == "optimal":
            self.miqp_proven += 1
            status = "optimal"
        elif res.status == "limit":
            self.miqp_limited += 1
            status = f"limit (gap {res.gap:.2e}, {res.nodes} QPs, {res.solve_time_s * 1e3:.1f} ms)"
        else:
            status = res.status
        self.last = MIQPSolution(res.ok, status, res.cost, res.z, res.schedule, res.solve_time_s)
        costs = {"miqp": res.cost, **{f"fom:{k}": v for k, v in res.seed_costs.items() if k in self.fom.families}}
        statuses, times, iters = {"miqp": status}, {"miqp": res.solve_time_s}, {"miqp": res.nodes}
        if not res.ok:
            self.miqp_fallbacks += 1
            fr = self.fom.control(x0, Xs, Us)
            why = f"FOM {fr.family or fr.fallback} (MIQP: {status}, no feasible point)"
            return ControlResult(u=fr.u, family=f"fom:{fr.family}" if fr.family else None, costs=costs,
                                 statuses=statuses, solve_times_s=times, iterations=iters, fallback=why,
                                 x_bar=fr.x_bar, u_bar=fr.u_bar, u_plan=fr.u_plan, failed=["miqp"])
        x_bar, u_bar = unpack(res.z, N)
        u_plan = np.clip(Us + u_bar, self.settings.u_lower[:, None], self.settings.u_upper[:, None])
        return ControlResult(u=u_plan[:, 0].copy(), family=schedule_label(res.schedule), costs=costs,
                             statuses=statuses, solve_times_s=times, iterations=iters,
                             x_bar=x_bar, u_bar=u_bar, u_plan=u_plan)
