"""One family's QP as HPIPM's stage-wise OCP QP: the gather tables of the C HPIPM tick.

The QP of :class:`~pushslider_cg.mpc.qp.QPTemplate` (z = [x_bar_1..x_bar_N, u_bar_0..u_bar_{N-1}],
in the characteristic units of ``QPUnits``) is already stage-wise; HPIPM sees it as

    stage k = 0:        nx = 0 (x_bar_0 is data: it sits in b_0), nu = 2
    stage k = 1..N-1:   nx = 4, nu = 2
    stage k = N:        nx = 4, nu = 0
    x_{k+1} = A_k x_k + B_k u_k + b_k                  the dynamics rows of step k
    lbu_k <= u_k <= ubu_k                               the input bounds (idxbu = [0, 1])
    lbx_k <= x_k[p_y] <= ubx_k          k >= 1          the contact bounds (idxbx = [3])
    C_k x_k + D_k u_k <= ug_k           ng_k rows       the motion cone of step k's mode
                                                        (lg_k masked: the rows are one-sided)
    cost 1/2 sum_k x_k' Q_k x_k + u_k' R_k u_k          Q_k, R_k diagonal, constant

Every number that changes per tick is one entry of a flat per-family stage-data array
``sd`` (stage by stage: A_k, B_k, b_k (column-major), C_k, D_k, ug_k, lbu_k, ubu_k, lbx_k,
ubx_k), written by the affine gather of the OSQP tick, times the unit scaling:
``sd[j] = (c0[j] + sum_t c[j, t] buf[i[j, t]]) s[j]``.  The tables are derived from
controller_codegen's ``_Tables`` (the same gathers, with h and the bounds as buffer terms),
the constant 1 coefficients of x_bar_{k+1} and of the bound rows are checked, and every
gathered A nonzero and bound is checked to land in exactly one slot.

``memory_bytes`` sizes the HPIPM objects of one family (dim, qp, sol, the partial condensing's
dim / qp / sol / arg / workspace, the IPM's arg and workspace) with HPIPM's own ``*_memsize``
through ctypes, the way pscg_fom_hpipm.c carves them from the family's memory at init.
"""
from __future__ import annotations

import ctypes as C
from dataclasses import dataclass

import numpy as np

from ..dynamics.model import MODE_CONE_ROWS, MODES, NU, NX
from ..mpc import qp

FIELDS = ("A", "B", "b", "C", "D", "ug", "lbu", "ubu", "lbx", "ubx")  # sd's order within a stage
IDXBX = 3  # p_y: the one bounded state
ALIGN = 64  # bytes: every HPIPM object starts on a cache line (pscg_fom_hpipm.c carve())
MODE_SPEED_ABS, MODE_SPEED = 0, 1  # enum hpipm_mode

# The iteration and accuracy rule of the C HPIPM tick (measured: see ccontroller's docstring).
# SPEED_ABS stops when the complementarity mu <= tol_comp (its other tolerances unused); the
# point is then checked against the primal residuals in pscg_fom_hpipm.c.
DEFAULTS = {"n_blocks": 5, "mode": MODE_SPEED_ABS, "iter_max": 30, "tol_comp": 1e-9, "tol_res": 1e-6, "warm_start": 0}


class HPIPMTableError(RuntimeError):
    """The template's QP does not have the stage-wise form this module writes."""


def stage_dims(t) -> dict:
    """Per stage 0..N: nx, nu, nbx, nbu, ng (numpy int32 arrays)."""
    N = t.N
    st = np.arange(N + 1)
    ng = np.zeros(N + 1, np.int32)
    for n, j in enumerate(t.schedule):
        ng[n] = len(MODE_CONE_ROWS[MODES[j]])
    return {"nx": np.where(st == 0, 0, NX).astype(np.int32), "nu": np.where(st < N, NU, 0).astype(np.int32),
            "nbx": np.where(st >= 1, 1, 0).astype(np.int32), "nbu": np.where(st < N, NU, 0).astype(np.int32),
            "ng": ng}


def field_sizes(d: dict) -> np.ndarray:
    """(N+1, len(FIELDS)): the entries of each field per stage."""
    nx, nu, nbx, nbu, ng = d["nx"], d["nu"], d["nbx"], d["nbu"], d["ng"]
    nxn = np.append(nx[1:], 0)
    return np.stack([nxn * nx, nxn * nu, nxn, ng * nx, ng * nu, ng, nbu, nbu, nbx, nbx], axis=1).astype(int)


@dataclass
class StageTables:
    """The gathers of one family's stage data (see the module docstring)."""
    dims: dict
    offsets: np.ndarray  # (N+1, len(FIELDS)): where each field of each stage starts in sd
    c0: np.ndarray  # (nsd,)
    c: np.ndarray  # (nsd, TERMS)
    idx: np.ndarray  # (nsd, TERMS)
    s: np.ndarray  # (nsd,): the unit scaling (and the sign of A_k, B_k)
    qdiag: np.ndarray  # (N, 4): Q_k's diagonal, k = 1..N
    rdiag: np.ndarray  # (N, 2): R_k's diagonal, k = 0..N-1
    fs_g: tuple  # the first step's coefficients in SI: (c0, c, idx) with 1 term, 2 K entries
    fs_b: tuple  # the first step's bound values in SI: (c0, c, idx) with TERMS terms, 2 K entries

    @property
    def n(self) -> int:
        return len(self.c0)

    def evaluate(self, cbuf: np.ndarray) -> np.ndarray:
        """sd for the C buffer cbuf (what pscg_fom_hpipm.c computes)."""
        p = self.c * cbuf[self.idx]
        return ((p[:, 0] + p[:, 2]) + p[:, 1] + self.c0) * self.s


def build(t, tb, zero: int, units) -> StageTables:
    """The stage tables of template t from its C gathers tb (controller_codegen._Tables); zero:
    the buffer's zero slot (unused terms read it); units: t.units() (QPs in characteristic units)."""
    from .controller_codegen import OSQP_INFTY, TERMS

    if units is None:
        raise HPIPMTableError("the HPIPM tick needs the unit-scaled QP (settings.osqp_scaling = 'units')")
    N, m = t.N, t.m
    d = stage_dims(t)
    sizes = field_sizes(d)
    offsets = np.concatenate([[0], np.cumsum(sizes.ravel())])[:-1].reshape(sizes.shape)
    nsd = int(sizes.sum())
    c0, c = np.zeros(nsd), np.zeros((nsd, TERMS))
    idx, s = np.full((nsd, TERMS), zero, int), np.ones(nsd)
    filled = np.zeros(nsd, bool)
    F = {name: i for i, name in enumerate(FIELDS)}

    def put(k, field, pos, g0, gc, gi, scale):
        j = offsets[k, F[field]] + pos
        if filled[j]:
            raise HPIPMTableError(f"stage {k} {field}[{pos}] is written twice")
        filled[j] = True
        c0[j], s[j] = g0, scale
        c[j, :len(gc)], idx[j, :len(gi)] = gc, gi

    def unit_coefficient(p, what):
        if tb.a_c0[p] != 1.0 or tb.a_c[p] != 0.0 or abs(tb.a_s[p] - 1.0) > 4e-16:
            raise HPIPMTableError(f"{what}: expected a constant 1 coefficient")

    cone_of_row, cone_count = {}, np.zeros(N + 1, int)
    for row, n, _ in t.cone_rows:  # the rows of step n, in order: C_n, D_n, ug_n's row index
        cone_of_row[row] = (n, cone_count[n])
        cone_count[n] += 1
    if not np.array_equal(cone_count, d["ng"]):
        raise HPIPMTableError(f"cone rows per step {cone_count} differ from the modes' {d['ng']}")
    b0 = t.rows_bounds.start
    cols = np.repeat(np.arange(t.nz), np.diff(t.A_indptr))
    for p, (row, col) in enumerate(zip(t.A_indices, cols)):
        g = (tb.a_c0[p], [tb.a_c[p]], [tb.a_i[p]])
        # the column's variable: (stage, component) of x_bar (xk) or of u_bar (uk)
        xk = divmod(col, NX) if col < NX * N else (None, None)
        xk = (xk[0] + 1, xk[1]) if xk[0] is not None else xk  # x_bar_1 is z's first block
        uk = divmod(col - NX * N, NU) if col >= NX * N else (None, None)
        if row < NX * N:  # dynamics of step n: x_bar_{n+1} - A x_bar_n - B u_bar_n = b
            n, r = divmod(row, NX)
            if xk[0] == n + 1:
                if xk[1] != r:
                    raise HPIPMTableError(f"row {row}: x_bar_{n + 1} enters off the diagonal")
                unit_coefficient(p, f"dynamics row {row}")
            elif xk[0] == n:
                put(n, "A", r + NX * xk[1], *g, -tb.a_s[p])  # column-major nx x nx
            elif uk[0] == n:
                put(n, "B", r + NX * uk[1], *g, -tb.a_s[p])
            else:
                raise HPIPMTableError(f"dynamics row {row} couples step {n} to column {col}")
        elif row in cone_of_row:
            n, gr = cone_of_row[row]
            ng = d["ng"][n]
            if xk[0] == n:
                put(n, "C", gr + ng * xk[1], *g, tb.a_s[p])
            elif uk[0] == n:
                put(n, "D", gr + ng * uk[1], *g, tb.a_s[p])
            else:
                raise HPIPMTableError(f"cone row {row} couples step {n} to column {col}")
        elif b0 <= row < m:
            unit_coefficient(p, f"bound row {row}")
            i = row - b0
            want = qp.iu(N, i // NU) + i % NU if i < NU * N else qp.ix(i - NU * N + 1) + IDXBX
            if col != want:
                raise HPIPMTableError(f"bound row {row} bounds column {col}, expected {want}")
        else:
            raise HPIPMTableError(f"row {row} is of no known kind")

    (l0, lc, li), (u0, uc, ui) = tb.bounds["l"], tb.bounds["u"]
    for row in range(m):
        lo, up, sc = (l0[row], lc[row], li[row]), (u0[row], uc[row], ui[row]), tb.r[row]
        if row < NX * N:
            n, r = divmod(row, NX)
            if not (lo[0] == up[0] and np.array_equal(lo[1], up[1]) and np.array_equal(lo[2], up[2])):
                raise HPIPMTableError(f"dynamics row {row} is not an equality")
            put(n, "b", r, *up, sc)
        elif row in cone_of_row:
            n, gr = cone_of_row[row]
            if lo[0] != -OSQP_INFTY or np.any(lo[1] != 0):
                raise HPIPMTableError(f"cone row {row} has a lower bound")
            put(n, "ug", gr, *up, sc)
        else:
            i = row - b0
            if i < NU * N:
                n, k = divmod(i, NU)
                put(n, "lbu", k, *lo, sc)
                put(n, "ubu", k, *up, sc)
            else:
                n = i - NU * N + 1
                put(n, "lbx", 0, *lo, sc)
                put(n, "ubx", 0, *up, sc)
    if not filled.all():
        raise HPIPMTableError(f"{int((~filled).sum())} stage-data entries have no source")
    if np.any(np.abs(c0) >= OSQP_INFTY):
        raise HPIPMTableError("an infinite bound reached the stage data (only the cone's lower sides may be)")

    Pd = t.P.diagonal() * units.col ** 2 / units.cost  # P_hat = diag: J_hat = 1/2 z_hat' P_hat z_hat
    if sp_offdiag(t.P):
        raise HPIPMTableError("the cost matrix is not diagonal")
    qdiag, rdiag = Pd[:NX * N].reshape(N, NX), Pd[NX * N:].reshape(N, NU)

    # the first step's half-planes (qp.first_step_table) in SI: the coefficients Ax[gpos] / a_s
    # and the bounds [l, u][hidx] / r, as gathers of their own
    fs = qp.first_step_table(t)
    K2 = fs["gpos"].size
    g0, gcf, gix = np.zeros(K2), np.zeros((K2, 1)), np.full((K2, 1), zero, int)
    for e, p in enumerate(fs["gpos"].ravel()):
        if p >= 0:
            g0[e], gcf[e, 0], gix[e, 0] = tb.a_c0[p], tb.a_c[p], tb.a_i[p]
    h0, hcf, hix = np.zeros(K2), np.zeros((K2, TERMS)), np.full((K2, TERMS), zero, int)
    for e, b in enumerate(fs["hidx"].ravel()):
        if b >= 0:
            side, row = ("l", b) if b < m else ("u", b - m)
            bc0, bc, bi = tb.bounds[side]
            h0[e], hcf[e], hix[e] = bc0[row], bc[row], bi[row]
    if np.any(np.abs(h0) >= OSQP_INFTY):
        raise HPIPMTableError("an infinite bound in the first step's half-planes")
    return StageTables(d, offsets, c0, c, idx, s, qdiag, rdiag, (g0, gcf, gix), (h0, hcf, hix))


def sp_offdiag(P) -> bool:
    P = P.tocoo()
    return bool(np.any((P.row != P.col) & (P.data != 0)))


def check_against_template(st: StageTables, t, tb, cbuf: np.ndarray) -> float:
    """Rebuild the scaled OSQP-form QP (A_hat, l_hat, u_hat) from the stage data of cbuf and
    return its largest difference to the C gathers' (tb.evaluate): the tables are a
    re-arrangement of the same numbers, so this is rounding (the sign flips are exact)."""
    from .controller_codegen import OSQP_INFTY

    sd = st.evaluate(cbuf)
    Ax, l, u = tb.evaluate(cbuf)
    N, d, off = t.N, st.dims, st.offsets
    F = {name: i for i, name in enumerate(FIELDS)}
    A = np.zeros((t.m, t.nz))
    lo, up = np.full(t.m, -np.inf), np.full(t.m, np.inf)

    def get(k, field, size):
        o = off[k, F[field]]
        return sd[o:o + size]

    cone = {}
    for row, n, _ in t.cone_rows:
        cone.setdefault(n, []).append(row)
    for k in range(N + 1):
        nx, nu, ng = d["nx"][k], d["nu"][k], d["ng"][k]
        if k < N:
            rows = slice(NX * k, NX * k + NX)
            A[rows, qp.ix(k + 1):qp.ix(k + 1) + NX] = np.eye(NX)
            if nx:
                A[rows, qp.ix(k):qp.ix(k) + NX] = -get(k, "A", NX * nx).reshape(nx, NX).T
            A[rows, qp.iu(N, k):qp.iu(N, k) + NU] = -get(k, "B", NX * nu).reshape(nu, NX).T
            lo[rows] = up[rows] = get(k, "b", NX)
            for gr, row in enumerate(cone.get(k, [])):
                if nx:
                    A[row, qp.ix(k):qp.ix(k) + NX] = get(k, "C", ng * nx).reshape(nx, ng).T[gr]
                A[row, qp.iu(N, k):qp.iu(N, k) + NU] = get(k, "D", ng * nu).reshape(nu, ng).T[gr]
                up[row] = get(k, "ug", ng)[gr]
            b = t.rows_bounds.start + NU * k
            A[b:b + NU, qp.iu(N, k):qp.iu(N, k) + NU] = np.eye(NU)
            lo[b:b + NU], up[b:b + NU] = get(k, "lbu", NU), get(k, "ubu", NU)
        if k >= 1:
            row = t.rows_bounds.start + NU * N + k - 1
            A[row, qp.ix(k) + IDXBX] = 1.0
            lo[row], up[row] = get(k, "lbx", 1)[0], get(k, "ubx", 1)[0]
    cols = np.repeat(np.arange(t.nz), np.diff(t.A_indptr))
    want = np.zeros((t.m, t.nz))
    want[t.A_indices, cols] = Ax
    lo = np.clip(lo, -OSQP_INFTY, OSQP_INFTY)
    return float(max(np.abs(A - want).max(), np.abs(lo - l).max(), np.abs(up - u).max()))


# ---------------------------------------------------------------------------------- memory
def _al(n: int) -> int:
    return (int(n) + ALIGN - 1) // ALIGN * ALIGN


class _PartCondArg(C.Structure):  # struct d_part_cond_qp_arg
    _fields_ = [("cond_arg", C.c_void_p), ("N2", C.c_int), ("memsize", C.c_size_t)]


class _PartCondWs(C.Structure):  # struct d_part_cond_qp_ws
    _fields_ = [("cond_workspace", C.c_void_p), ("memsize", C.c_size_t)]


def memory_bytes(dims: dict, n_blocks: int | None, mode: int, iter_max: int, target: str | None = None) -> int:
    """Bytes of one family's HPIPM memory, carved as pscg_fom_hpipm.c carves it: each struct and
    each memory block at a 64-byte boundary, plus one alignment of slack for the start."""
    from . import hpipm_qp

    lib = hpipm_qp.library(target)
    N = len(dims["nx"]) - 1
    keep = []

    def buf(n):
        a = np.zeros(max(int(n), 1) + ALIGN, np.uint8)
        keep.append(a)
        return (a.ctypes.data + ALIGN - 1) // ALIGN * ALIGN

    total = ALIGN

    def take(n):
        nonlocal total
        total += _al(n)

    ns = np.zeros(N + 1, np.int32)
    arrays = [np.ascontiguousarray(dims[k], np.int32) for k in ("nx", "nu", "nbx", "nbu", "ng")] + [ns]
    take(lib.d_ocp_qp_dim_strsize())
    dsz = lib.d_ocp_qp_dim_memsize(N)
    take(dsz)
    dim = buf(lib.d_ocp_qp_dim_strsize())
    lib.d_ocp_qp_dim_create(N, dim, buf(dsz))
    lib.d_ocp_qp_dim_set_all(*(a.ctypes.data for a in arrays), dim)
    for kind in ("", "_sol"):
        take(getattr(lib, f"d_ocp_qp{kind}_strsize")())
        take(getattr(lib, f"d_ocp_qp{kind}_memsize")(dim))
    solve_dim = dim
    if n_blocks is not None and n_blocks < N:
        N2 = int(n_blocks)
        block = (C.c_int * (N2 + 1))()
        lib.d_part_cond_qp_compute_block_size(N, N2, block)
        take(C.sizeof(C.c_int) * (N2 + 1))
        take(lib.d_ocp_qp_dim_strsize())
        d2sz = lib.d_ocp_qp_dim_memsize(N2)
        take(d2sz)
        dim2 = buf(lib.d_ocp_qp_dim_strsize())
        lib.d_ocp_qp_dim_create(N2, dim2, buf(d2sz))
        lib.d_part_cond_qp_compute_dim(dim, block, dim2)
        for kind in ("", "_sol"):
            take(getattr(lib, f"d_ocp_qp{kind}_strsize")())
            take(getattr(lib, f"d_ocp_qp{kind}_memsize")(dim2))
        pcarg, pcws = _PartCondArg(), _PartCondWs()
        take(C.sizeof(_PartCondArg))
        asz = lib.d_part_cond_qp_arg_memsize(N2)
        take(asz)
        lib.d_part_cond_qp_arg_create(N2, C.addressof(pcarg), buf(asz))
        lib.d_part_cond_qp_arg_set_default(C.addressof(pcarg))
        take(C.sizeof(_PartCondWs))
        take(lib.d_part_cond_qp_ws_memsize(dim, block, dim2, C.addressof(pcarg)))
        keep.append((pcarg, pcws, block))
        solve_dim = dim2
    take(lib.d_ocp_qp_ipm_arg_strsize())
    amem = lib.d_ocp_qp_ipm_arg_memsize(solve_dim)
    take(amem)
    arg = buf(lib.d_ocp_qp_ipm_arg_strsize())
    lib.d_ocp_qp_ipm_arg_create(solve_dim, arg, buf(amem))
    lib.d_ocp_qp_ipm_arg_set_default(mode, arg)
    lib.d_ocp_qp_ipm_arg_set_iter_max(C.byref(C.c_int(int(iter_max))), arg)  # sizes the statistics
    take(lib.d_ocp_qp_ipm_ws_strsize())
    take(lib.d_ocp_qp_ipm_ws_memsize(solve_dim, arg))
    return total


__all__ = ["StageTables", "build", "check_against_template", "memory_bytes", "stage_dims", "field_sizes", "FIELDS",
           "DEFAULTS", "HPIPMTableError"]
