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

The numbers come from one call of the compiled horizon linearisation (evaluated
at x_0 for n = 0 and at the nominal for n >= 1) written straight into a shared
data buffer; each matrix nonzero and bound is then ``c0 + sum_k c_k buf[i_k]``
with index arrays fixed at setup: a few numpy gathers per tick, no Python loop.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from . import native
from .model import MODE_CONE_ROWS, MODES, NCONE, NMODES, NU, NX
from .params import MPCSettings, SliderParams

NZ_PER_STEP = NX + NU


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

        Xs: nominal states, shape (4, N+1); Us: nominal inputs, shape (2, N).
        """
        self._X[:, 0] = x0
        self._X[:, 1:] = Xs[:, 1:self.N]
        self._U[:] = Us
        self._lin()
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

    def update(self, data: HorizonData) -> None:
        """Recompute A's nonzeros and the bounds from the filled data buffer."""
        self._Aval.eval(data.buf, self.Ax)
        self._lo.eval(data.buf, self.l)
        self._up.eval(data.buf, self.u)

    def A(self) -> sp.csc_matrix:
        return sp.csc_matrix((self.Ax.copy(), self.A_indices, self.A_indptr), shape=(self.m, self.nz))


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
