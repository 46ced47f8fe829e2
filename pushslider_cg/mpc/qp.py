"""Fixed-pattern QP data of one mode schedule, filled each tick by gathers.

Decision vector z = [x_bar_1 .. x_bar_N, u_bar_0 .. u_bar_{N-1}] (6N entries).
For a schedule j_0 .. j_{N-1} the constraints l <= A z <= u are, in row order:

* dynamics (equalities), step n:
    n = 0:  x_bar_1 - h B_j(x_0) u_bar_0 = x_bar_0 + h f_j(x_0, u*_0) - (x*_1 - x*_0)
    n >= 1: x_bar_{n+1} - (I + h A_jn) x_bar_n - h B_jn u_bar_n = h f_j(x*_n, u*_n) - (x*_{n+1} - x*_n)
  (the first step is exact in u for the measured x_0, since f_j is linear in u;
  the affine term vanishes for sticking steps of a consistent nominal and is the
  sliding offset f_j - f_1 otherwise);
* motion cone rows of mode j_n: n = 0: D_j(x_0) u_bar_0 <= G_j(x_0, u*_0);
  n >= 1: E_jn x_bar_n + D_jn u_bar_n <= G_jn;
* input bounds on the total input: lo - u*_n <= u_bar_n <= hi - u*_n;
* contact bounds: -p_max - p*_n <= x_bar_n[p_y] <= p_max - p*_n, n = 1..N.

Here f_j, A_jn, B_jn and the cone rows of steps n >= 1 are evaluated at the nominal with the
measured contact offset carried along (p_y*_n + p_y(x_0) - p_y*_0; a sticking contact stays where
it is) and written about the nominal (f_j - A_jn dp e_p, G_jn + E_jn dp e_p): at a nominal at
rest (u* = 0) the Jacobian in p_y vanishes, and linearised at p_y* a push at an off-centre
contact would look straight from step 1 on.  An estimated disturbance D (the model's error per
push, ``set_disturbance``) adds R(theta) D [v_n, v_t, v_n p_y] to every mode's f_j, in its value
and its Jacobians (A and B; ``model.push_error``).

The numbers come from one call of the compiled horizon linearisation (evaluated
at x_0 for n = 0 and at the shifted nominal for n >= 1) written straight into a shared
data buffer; each matrix nonzero and bound is then ``c0 + sum_k c_k buf[i_k]``
with index arrays fixed at setup: a few numpy gathers per tick, no Python loop.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from ..dynamics import native
from ..dynamics.angles import state_near
from ..dynamics.model import MODE_CONE_ROWS, MODES, NCONE, NMODES, NU, NX
from ..dynamics.params import MPCSettings, SliderParams

NZ_PER_STEP = NX + NU

# Characteristic units of the QP's quantities.  In SI units the QP mixes errors of 1e-3 m
# with weights of 1e3, so a solver's absolute tolerance (OSQP's eps_abs = 1e-3) means
# "1 mm" for one row and "100 %" for another; OSQP's Ruiz equilibration repairs that but
# is recomputed on every matrix update (~70 us per QP here).  Expressed in these units
# (a centimetre, a tenth of a radian, the nominal 5 cm/s push) every variable and row is
# of order one and a fixed diagonal scaling does the same job once, at setup.
LENGTH_UNIT = 0.01  # m: x, y, p_y
ANGLE_UNIT = 0.1  # rad: theta
VELOCITY_UNIT = 0.05  # m/s: v_n, v_t and the motion-cone rows
STATE_UNITS = np.array([LENGTH_UNIT, LENGTH_UNIT, ANGLE_UNIT, LENGTH_UNIT])
INPUT_UNITS = np.array([VELOCITY_UNIT, VELOCITY_UNIT])


def check_push_error(D) -> np.ndarray:
    """The model's error per push D as a new (3, 3) float array; ValueError unless 3 x 3 and finite."""
    D = np.array(D, float)
    if D.shape != (3, 3) or not np.all(np.isfinite(D)):
        raise ValueError(f"the disturbance D is a 3 x 3 matrix of finite numbers, got {D!r}")
    return D


class HorizonData:
    """The per-tick numbers shared by every schedule: one linearisation call, one buffer."""

    def __init__(self, slider: SliderParams, settings: MPCSettings, model: native.NativeModel | None = None):
        self.N, self.h = settings.N, settings.h
        model = model or native.load()
        f = model.linearize_horizon(self.N)
        N = self.N
        sizes = {"A": NX * NX * NMODES * N, "B": NX * NU * NMODES * N, "F": NX * NMODES * N,
                 "E": NCONE * NX * N, "D": NCONE * NU * N, "G": NCONE * N,
                 "xbar0": NX, "dxs": NX * N, "us": NU * N, "pys": N, "zero": 1}
        self.offset, self._slices, total = {}, {}, 0
        for k, n in sizes.items():
            self.offset[k], self._slices[k] = total, slice(total, total + n)
            total += n
        self.buf = np.zeros(total)
        self._lin = native.Buffered(f, res=[self.block(k) for k in "ABFEDG"])
        self._lin.args[2][:] = slider.vector()
        self._lin.args[3][0] = settings.epsilon
        self._X = self._lin.arg_mat[0]
        self._U = self._lin.arg_mat[1]
        self._F = self.block("F").reshape(N, NMODES, NX)  # a view: F[n, j] = f_j at step n's point
        self._A = self.block("A").reshape(N, NMODES, NX, NX)  # A[n, j, k, r] = d f_j[r] / d x[k]
        self._B = self.block("B").reshape(N, NMODES, NU, NX)  # B[n, j, k, r] = d f_j[r] / d u[k]
        self._E = self.block("E").reshape(N, NX, NCONE)  # E[n, k, row]
        self._G = self.block("G").reshape(N, NCONE)
        self.disturbance = np.zeros((3, 3))  # the model's error per push (set_disturbance)
        self._err = native.Buffered(model.push_error_horizon(N))  # its value and Jacobians (model.push_error)
        self._err_X, self._err_U = self._err.arg_mat[0], self._err.arg_mat[1]

    def set_slider(self, slider: SliderParams) -> None:
        """The model's slider from the next ``fill`` on (its c, mu_p, a: e.g. an estimated c)."""
        self._lin.args[2][:] = slider.vector()

    def set_disturbance(self, D) -> None:
        """The model's error per push, added to every mode's f from the next ``fill`` on:
        f += R(theta) D [v_n, v_t, v_n p_y] (``model.push_error``: rows along, across, turn in the
        slider's frame, the position rows turned into the world by the step's heading), in value
        and exact Jacobians at each step's linearisation point.  D (3, 3), SI
        (``disturbance.PushErrorObserver.D`` estimates it: offset-free MPC); zeros: the model alone."""
        self.disturbance = D = check_push_error(D)
        self._err.args[2][:] = D.ravel(order="F")

    def _add_disturbance(self) -> None:
        if not self.disturbance.any():
            return
        self._err_X[:] = self._X
        self._err_U[:] = self._U
        g, A, B = self._err()
        N = self.N  # the same error in every mode: broadcast over the modes
        self._F += g.T[:, None, :]
        self._A += A.reshape(NX, N, NX).transpose(1, 2, 0)[:, None]  # A[:, 4n + k] -> [n, k, r]
        self._B += B.reshape(NX, N, NU).transpose(1, 2, 0)[:, None]

    def block(self, name: str) -> np.ndarray:
        """A view of one named block of the buffer."""
        return self.buf[self._slices[name]]

    # Index helpers into buf (column-major layouts of the linearisation outputs).
    def iA(self, n, j, r, k):
        return self.offset["A"] + (NX * NMODES * n + NX * j + k) * NX + r

    def iB(self, n, j, r, k):
        return self.offset["B"] + (NU * NMODES * n + NU * j + k) * NX + r

    def iF(self, n, j, r):
        return self.offset["F"] + (NMODES * n + j) * NX + r

    def iE(self, n, row, k):
        return self.offset["E"] + (NX * n + k) * NCONE + row

    def iD(self, n, row, k):
        return self.offset["D"] + (NU * n + k) * NCONE + row

    def iG(self, n, row):
        return self.offset["G"] + NCONE * n + row

    def fill(self, x0: np.ndarray, Xs: np.ndarray, Us: np.ndarray) -> None:
        """Evaluate the linearisation (at x0 for n = 0, the nominal after) and the offsets.

        Xs: nominal states, shape (4, N+1); Us: nominal inputs, shape (2, N).  The measured
        heading x0[2] is first moved by whole turns to the branch nearest the nominal's Xs[2, 0]
        (angles.nearest_branch): x_bar_0 is the error on the circle, whatever branch the sensor
        reports and however many turns the nominal has made.
        """
        x0 = state_near(x0, Xs[2, 0])
        self._X[:, 0] = x0
        self._X[:, 1:] = Xs[:, 1:self.N]
        # Steps n >= 1 are linearised at the measured contact point carried along the nominal (a
        # sticking contact stays where it is), not at the nominal's: where the nominal is at rest
        # (u* = 0) the Jacobian in p_y vanishes, and linearised at the nominal's p_y a push at an
        # off-centre contact would look straight from step 1 on, so the QP would postpone every
        # correction to step 1 (and the slider stop short of a track's end).
        dp = x0[3] - Xs[3, 0]
        self._X[3, 1:] += dp
        self._U[:] = Us
        self._lin()
        self._add_disturbance()
        if dp != 0.0:  # back to deviations from the nominal: f(x_lin) + A (x_bar - dp e_p), h likewise
            self._F[1:] -= self._A[1:, :, 3, :] * dp
            self._G[1:] += self._E[1:, 3, :] * dp
        self.block("xbar0")[:] = x0 - Xs[:, 0]
        self.block("dxs")[:] = (Xs[:, 1:] - Xs[:, :-1]).ravel(order="F")
        self.block("us")[:] = Us.ravel(order="F")
        self.block("pys")[:] = Xs[3, 1:]

    @property
    def zero(self) -> int:
        return self.offset["zero"]


@dataclass
class _Affine:
    """values = c0 + sum_k c[:, k] * buf[idx[:, k]], i.e. the affine map c0 + M buf.

    (c0, c, idx) describe it term by term (what a C port copies); eval uses the
    equivalent sparse matrix M, one CSR mat-vec for the whole gather.
    """

    c0: np.ndarray
    c: np.ndarray
    idx: np.ndarray
    _M: sp.csr_matrix | None = field(default=None, init=False, repr=False, compare=False)

    def matrix(self, n_buf: int) -> sp.csr_matrix:
        rows = np.repeat(np.arange(self.c0.size), self.c.shape[1])
        M = sp.csr_matrix((self.c.ravel(), (rows, self.idx.ravel())), shape=(self.c0.size, n_buf))
        M.eliminate_zeros()
        return M

    def eval(self, buf: np.ndarray, out: np.ndarray) -> np.ndarray:
        if self._M is None or self._M.shape[1] != buf.size:
            self._M = self.matrix(buf.size)  # built once: the pattern never changes
        np.add(self._M @ buf, self.c0, out=out)
        return out


class _Builder:
    """Collects entries whose value is an affine gather of the data buffer."""

    def __init__(self, zero: int, terms: int):
        self.zero, self.terms = zero, terms
        self.c0, self.c, self.idx = [], [], []

    def add(self, c0: float, *terms):
        c = [t[0] for t in terms] + [0.0] * (self.terms - len(terms))
        i = [t[1] for t in terms] + [self.zero] * (self.terms - len(terms))
        self.c0.append(c0)
        self.c.append(c)
        self.idx.append(i)

    def build(self, order=None) -> _Affine:
        c0, c, idx = np.array(self.c0, float), np.array(self.c, float), np.array(self.idx, np.intp)
        if order is not None:
            c0, c, idx = c0[order], c[order], idx[order]
        return _Affine(c0, c.reshape(len(c0), self.terms), idx.reshape(len(c0), self.terms))


def ix(n: int) -> int:
    """Column of x_bar_n (n = 1..N) in z."""
    return NX * (n - 1)


def iu(N: int, n: int) -> int:
    """Column of u_bar_n (n = 0..N-1) in z."""
    return NX * N + NU * n


def parse_schedule(schedule, N: int) -> tuple[int, ...]:
    """Mode indices (0 stick, 1 slide up, 2 slide down) from names or indices."""
    out = []
    for m in schedule:
        if isinstance(m, str):
            if m not in MODES:
                raise ValueError(f"unknown mode {m!r}; modes are {list(MODES)}")
            m = MODES.index(m)
        if m not in range(NMODES):
            raise ValueError(f"mode index must be 0, 1 or 2, got {m!r}")
        out.append(int(m))
    if len(out) != N:
        raise ValueError(f"a schedule needs N = {N} modes, got {len(out)}")
    return tuple(out)


class QPTemplate:
    """One mode schedule's QP: constant P, fixed A pattern, gathers for A values, l, u."""

    def __init__(self, schedule, settings: MPCSettings, data: HorizonData):
        N, h = settings.N, settings.h
        self.schedule = parse_schedule(schedule, N)
        self.N, self.nz = N, NZ_PER_STEP * N
        z = data.zero
        rows, cols = [], []
        Aval = _Builder(z, 1)
        lo, up = _Builder(z, 3), _Builder(z, 3)
        INF = np.inf
        row = 0
        self.rows_dyn = slice(0, NX * N)

        def entry(r, col, c0, *terms):
            rows.append(r)
            cols.append(col)
            Aval.add(c0, *terms)

        for n, j in enumerate(self.schedule):  # dynamics
            for r in range(NX):
                entry(row + r, ix(n + 1) + r, 1.0)
                if n >= 1:
                    for k in range(NX):
                        entry(row + r, ix(n) + k, -float(r == k), (-h, data.iA(n, j, r, k)))
                for k in range(NU):
                    entry(row + r, iu(N, n) + k, 0.0, (-h, data.iB(n, j, r, k)))
                rhs = [(h, data.iF(n, j, r)), (-1.0, data.offset["dxs"] + NX * n + r)]
                if n == 0:
                    rhs.append((1.0, data.offset["xbar0"] + r))
                lo.add(0.0, *rhs)
                up.add(0.0, *rhs)
            row += NX
        cone_start = row
        self.cone_rows = []  # (row, step, cone row index) for checks
        for n, j in enumerate(self.schedule):  # motion cone
            for c in MODE_CONE_ROWS[MODES[j]]:
                if n >= 1:
                    for k in range(NX):
                        entry(row, ix(n) + k, 0.0, (1.0, data.iE(n, c, k)))
                for k in range(NU):
                    entry(row, iu(N, n) + k, 0.0, (1.0, data.iD(n, c, k)))
                lo.add(-INF)
                up.add(0.0, (1.0, data.iG(n, c)))
                self.cone_rows.append((row, n, c))
                row += 1
        self.rows_cone = slice(cone_start, row)
        bound_start = row
        for n in range(N):  # input bounds on u = u* + u_bar
            for k in range(NU):
                entry(row, iu(N, n) + k, 1.0)
                lo.add(float(settings.u_lower[k]), (-1.0, data.offset["us"] + NU * n + k))
                up.add(float(settings.u_upper[k]), (-1.0, data.offset["us"] + NU * n + k))
                row += 1
        for n in range(1, N + 1):  # contact stays on the face
            entry(row, ix(n) + 3, 1.0)
            lo.add(-settings.p_y_max, (-1.0, data.offset["pys"] + n - 1))
            up.add(settings.p_y_max, (-1.0, data.offset["pys"] + n - 1))
            row += 1
        self.rows_bounds = slice(bound_start, row)
        self.m = row

        rows, cols = np.array(rows), np.array(cols)
        order = np.lexsort((rows, cols))  # CSC order: by column, then row
        if np.any((np.diff(cols[order]) == 0) & (np.diff(rows[order]) == 0)):
            raise AssertionError("duplicate entries in the QP pattern")
        self.A_indices = rows[order].astype(np.int32)
        self.A_indptr = np.searchsorted(cols[order], np.arange(self.nz + 1)).astype(np.int32)
        self._Aval = Aval.build(order)
        self._lo, self._up = lo.build(), up.build()
        self.Ax = np.zeros(len(order))
        self.l = np.zeros(self.m)
        self.u = np.zeros(self.m)
        self.P = cost_matrix(settings)
        self.q = np.zeros(self.nz)

    def stage_layout(self) -> "StageLayout":
        """Where each step's variables and rows sit in z and in the rows (StageLayout)."""
        N, b = self.N, self.rows_bounds.start
        steps = np.arange(N)
        cone = np.array([(row, n) for row, n, _ in self.cone_rows], np.intp).reshape(-1, 2)
        return StageLayout(
            N=N, x_cols=ix(1) + NX * steps[:, None] + np.arange(NX),
            u_cols=iu(N, 0) + NU * steps[:, None] + np.arange(NU),
            dyn_rows=self.rows_dyn.start + NX * steps[:, None] + np.arange(NX),
            cone_rows=cone[:, 0], cone_steps=cone[:, 1],
            u_bound_rows=b + NU * steps[:, None] + np.arange(NU),
            x_bound_rows=b + NU * N + steps, x_bound_steps=steps + 1, x_bound_components=np.full(N, 3))

    def update(self, data: HorizonData) -> None:
        """Recompute A's nonzeros and the bounds from the filled data buffer."""
        self._Aval.eval(data.buf, self.Ax)
        self._lo.eval(data.buf, self.l)
        self._up.eval(data.buf, self.u)

    def A(self) -> sp.csc_matrix:
        return sp.csc_matrix((self.Ax.copy(), self.A_indices, self.A_indptr), shape=(self.m, self.nz))

    def units(self) -> "QPUnits":
        """The characteristic unit of each variable and row, and of the cost (see LENGTH_UNIT)."""
        N = self.N
        col = np.concatenate([np.tile(STATE_UNITS, N), np.tile(INPUT_UNITS, N)])
        row = np.empty(self.m)
        row[self.rows_dyn] = np.tile(STATE_UNITS, N)  # x_bar_{n+1} = ...: a state
        row[self.rows_cone] = VELOCITY_UNIT  # D u_bar (+ E x_bar) <= G: a velocity
        b = self.rows_bounds.start
        row[b:b + NU * N] = np.tile(INPUT_UNITS, N)
        row[b + NU * N:self.m] = LENGTH_UNIT  # p_y
        # the cost unit: the cost of a one-unit input on one step (the input weight is > 0
        # in every sensible setting; fall back to the state weights otherwise)
        Pdiag = self.P.diagonal() * col ** 2
        w = Pdiag[NX * N:].max() if Pdiag[NX * N:].max() > 0 else Pdiag.max()
        return QPUnits(row=row, col=col, cost=float(w) if w > 0 else 1.0)


@dataclass(frozen=True)
class StageLayout:
    """A QPTemplate's QP seen stage by stage (what a Riccati-based solver such as HPIPM needs).

    Steps n = 0..N-1; x_bar_n is a variable for n = 1..N only (x_bar_0 is measured: step 0's
    dynamics rows have no x_bar_0 term, its value is in their right-hand side).  Arrays of indices:

    * x_cols (N, NX): z's column of x_bar_{n+1}[k] at [n, k]; u_cols (N, NU): of u_bar_n[k];
    * dyn_rows (N, NX): the equality row of step n for component k, with entries on
      x_bar_{n+1}[k] alone among x_bar_{n+1} (a diagonal coefficient: 1, or a unit's factor
      once scaled), on x_bar_n (n >= 1) and on u_bar_n;
    * cone_rows (K,), cone_steps (K,): the motion-cone rows and their step n (entries on
      x_bar_n, n >= 1, and u_bar_n; as many per step as its mode has: MODE_CONE_ROWS);
    * u_bound_rows (N, NU): the row on u_bar_n[k] alone (the input bounds);
    * x_bound_rows, x_bound_steps, x_bound_components (M,): the rows on x_bar_n[k] alone,
      their n (1..N) and k (the contact bound: k = 3, p_y).

    Every row of the QP is in exactly one of these groups, and P couples only the variables
    of one stage (x_bar_n with x_bar_n and u_bar_n, u_bar_n with u_bar_n).
    """

    N: int
    x_cols: np.ndarray
    u_cols: np.ndarray
    dyn_rows: np.ndarray
    cone_rows: np.ndarray
    cone_steps: np.ndarray
    u_bound_rows: np.ndarray
    x_bound_rows: np.ndarray
    x_bound_steps: np.ndarray
    x_bound_components: np.ndarray


@dataclass(frozen=True)
class QPUnits:
    """Row and column units of a QP and its cost unit: the solver sees the QP in them,
    z = col * z_hat, rows / row, cost / cost (so every quantity is of order one)."""

    row: np.ndarray
    col: np.ndarray
    cost: float

    def row_factors(self) -> np.ndarray:
        """What each row (l, u and A's rows) is multiplied by: 1 / row unit."""
        return 1.0 / np.asarray(self.row, float)

    def a_factors(self, A: sp.csc_matrix) -> np.ndarray:
        """What each nonzero of A (CSC order) is multiplied by: col unit / row unit."""
        cols = np.repeat(np.arange(A.shape[1]), np.diff(A.indptr))
        return self.row_factors()[A.indices] * np.asarray(self.col, float)[cols]


class TemplateGroup:
    """Several templates on one HorizonData, updated by a single gather.

    Their A values and bounds become views of one output array, so a tick costs
    one einsum for all families instead of three per family.
    """

    def __init__(self, templates: list[QPTemplate]):
        parts = []
        for t in templates:
            parts += [t._Aval, t._lo, t._up]
        K = max(p.c.shape[1] for p in parts)

        def pad(a, fill):
            return np.hstack([a, np.full((a.shape[0], K - a.shape[1]), fill, a.dtype)])

        self._all = _Affine(np.concatenate([p.c0 for p in parts]),
                            np.vstack([pad(p.c, 0.0) for p in parts]),
                            np.vstack([pad(p.idx, 0) for p in parts]))  # padded terms: coefficient 0
        self.out = np.zeros(self._all.c0.size)
        start = 0
        for t in templates:
            for attr in ("Ax", "l", "u"):
                n = getattr(t, attr).size
                setattr(t, attr, self.out[start:start + n])
                start += n

    def update(self, data: HorizonData) -> None:
        self._all.eval(data.buf, self.out)


def cost_matrix(settings: MPCSettings) -> sp.csc_matrix:
    """Upper-triangular P with J = 1/2 z' P z (so P = 2 blockdiag(Q, .., Q + Q_N, R, .., R))."""
    N = settings.N
    q = np.array(settings.Q)
    diag = np.concatenate([np.tile(q, N - 1), q + np.array(settings.Q_N), np.tile(settings.R, N)])
    return sp.diags(2.0 * diag, format="csc")


def unpack(z: np.ndarray, N: int) -> tuple[np.ndarray, np.ndarray]:
    """(x_bar (4, N) for n = 1..N, u_bar (2, N) for n = 0..N-1) from z."""
    return z[: NX * N].reshape(N, NX).T, z[NX * N:].reshape(N, NU).T


# --------------------------------------------------------------------------- first step
FIRST_STEP_ROWS = 8  # half-planes on u_bar_0 per family (padded): cone, input box, p_y at n = 1
FIRST_STEP_TOL = 1e-9  # m/s: how far outside a half-plane (unit normal) a vertex may lie


def first_step_halfplanes(t: QPTemplate):
    """The constraints of t that involve u_bar_0 alone, as half-planes s * (a . u_bar_0) <= h.

    Rows: the motion cone at n = 0, the input bounds of u_bar_0, and the contact bound on
    p_y at n = 1 with x_bar_1[p_y] substituted from its dynamics row (x_bar_1[p_y] =
    rhs + (h B_j0 u_bar_0)[p_y], exact: step 0 is linear in u_bar_0).  If these cannot all
    hold, the family's QP is infeasible, whatever the later steps.

    Returns a list of (s, (pos_0, pos_1), h_terms): s = +-1, pos_k the position in t.Ax of
    the row's coefficient on u_bar_0[k] (-1: structurally zero) and h = sum c * bound[i]
    over h_terms (c, i), bound = concatenate([t.l, t.u]).
    """
    N, m = t.N, t.m
    u0 = (iu(N, 0), iu(N, 0) + 1)
    pos = {}
    for col in range(t.nz):
        for p in range(t.A_indptr[col], t.A_indptr[col + 1]):
            pos[(int(t.A_indices[p]), col)] = p

    def at(row, col):
        return pos.get((row, col), -1)

    def check_unit(row, col):  # a constant 1 coefficient (the pattern of QPTemplate)
        p = at(row, col)
        if p < 0 or t._Aval.c0[p] != 1.0 or np.any(t._Aval.c[p] != 0.0):
            raise AssertionError(f"row {row}: expected a constant 1 at column {col}")

    out = []
    for row, n, _ in t.cone_rows:  # D u_bar_0 <= G (the lower side is -inf)
        if n == 0:
            out.append((1.0, (at(row, u0[0]), at(row, u0[1])), [(1.0, m + row)]))
    b = t.rows_bounds.start
    for k in range(NU):  # l <= u_bar_0[k] <= u
        row = b + k
        out.append((1.0, (at(row, u0[0]), at(row, u0[1])), [(1.0, m + row)]))
        out.append((-1.0, (at(row, u0[0]), at(row, u0[1])), [(-1.0, row)]))
    dyn, py = NX - 1, b + NU * N  # x_bar_1[p_y] - (h B u_bar_0)[p_y] = rhs;  lo <= x_bar_1[p_y] <= hi
    check_unit(dyn, ix(1) + 3)
    check_unit(py, ix(1) + 3)
    a = (at(dyn, u0[0]), at(dyn, u0[1]))  # holds -(h B)[p_y, :]
    out.append((-1.0, a, [(1.0, m + py), (-1.0, dyn)]))  # rhs - a.u <= hi
    out.append((1.0, a, [(1.0, dyn), (-1.0, py)]))  # lo <= rhs - a.u
    if len(out) > FIRST_STEP_ROWS:
        raise AssertionError(f"{len(out)} first-step half-planes, more than {FIRST_STEP_ROWS}")
    return out


def polygons_nonempty(G: np.ndarray, h: np.ndarray, tol: float = FIRST_STEP_TOL) -> np.ndarray:
    """For each f: is {v in R^2 : G[f] v <= h[f]} non-empty?  G (F, K, 2), h (F, K).

    Each set must be bounded (here: the input box).  A non-empty bounded polygon has a
    vertex, the intersection of two of its edges: every pair's intersection is tested
    against every half-plane, the violation measured along the unit normal (a zero row
    0 <= h: by -h).
    """
    K = G.shape[1]
    i, j = _PAIRS.get(K) or _PAIRS.setdefault(K, np.triu_indices(K, 1))
    norm = np.sqrt(G[..., 0] ** 2 + G[..., 1] ** 2)
    Ln = np.concatenate([G, -h[..., None]], axis=2) / np.where(norm > 0, norm, 1.0)[..., None]
    a0, a1, ah = Ln[:, i, 0], Ln[:, i, 1], Ln[:, i, 2]
    b0, b1, bh = Ln[:, j, 0], Ln[:, j, 1], Ln[:, j, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_det = 1.0 / (a0 * b1 - a1 * b0)  # parallel pairs: inf, and nan points below
        pts = np.stack([(a1 * bh - ah * b1) * inv_det, (ah * b0 - a0 * bh) * inv_det,
                        np.ones_like(a0)], axis=2)  # (F, P, 3): the vertices, homogeneous
        viol = (pts @ Ln.transpose(0, 2, 1)).max(axis=2)
    return (viol <= tol).any(axis=1)


_PAIRS: dict = {}


def first_step_table(t: QPTemplate) -> dict:
    """first_step_halfplanes(t) padded to FIRST_STEP_ROWS rows, as arrays: gpos (K, 2)
    positions in t.Ax (-1 none), sign (K,), hidx (K, 2) indices into [t.l, t.u] (-1 none),
    hcoef (K, 2), hpad (K,) (1 on padding rows: 0 . v <= 1).  Python's check and the
    C controller's tables are both made from it."""
    K = FIRST_STEP_ROWS
    gpos, hidx = -np.ones((K, 2), np.intp), -np.ones((K, 2), np.intp)
    sign, hcoef, hpad = np.zeros(K), np.zeros((K, 2)), np.ones(K)
    for k, (s, ps, hterms) in enumerate(first_step_halfplanes(t)):
        sign[k], hpad[k], gpos[k] = s, 0.0, ps
        for c, (coef, i) in enumerate(hterms):
            hidx[k, c], hcoef[k, c] = i, coef
    return {"gpos": gpos, "sign": sign, "hidx": hidx, "hcoef": hcoef, "hpad": hpad}


class FirstStepCheck:
    """Which families' first steps are feasible, for templates sharing a TemplateGroup.

    One batch of gathers and one vectorised polygon test per tick for all families.
    """

    def __init__(self, templates: list[QPTemplate], group: TemplateGroup):
        out = group.out
        base = out.__array_interface__["data"][0]

        def offset(view):  # where a template's Ax / l / u view starts in group.out
            return (view.__array_interface__["data"][0] - base) // out.itemsize

        tables = [first_step_table(t) for t in templates]
        self.zero_slot = out.size  # index of an appended 0: the "none" entries read it
        self.sign = np.stack([tb["sign"] for tb in tables])
        self.hcoef = np.stack([tb["hcoef"] for tb in tables])
        self.hpad = np.stack([tb["hpad"] for tb in tables])
        gpos, hidx = [], []
        for t, tb in zip(templates, tables):  # template-local indices -> group.out indices
            ax, lo, up = offset(t.Ax), offset(t.l), offset(t.u)
            g, hi = tb["gpos"], tb["hidx"]
            gpos.append(np.where(g >= 0, ax + g, self.zero_slot))
            hidx.append(np.where(hi < 0, self.zero_slot, np.where(hi < t.m, lo + hi, up + hi - t.m)))
        self.gpos, self.hidx = np.stack(gpos), np.stack(hidx)
        self._group = group
        self._ext = np.zeros(out.size + 1)

    def feasible(self) -> np.ndarray:
        """Boolean per template: can the first step's constraints all hold?"""
        v = self._ext
        v[:-1] = self._group.out
        G = self.sign[..., None] * v[self.gpos]
        h = (self.hcoef * v[self.hidx]).sum(axis=2) + self.hpad
        return polygons_nonempty(G, h)
