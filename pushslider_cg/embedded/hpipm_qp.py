"""One stage-wise OCP QP solved by HPIPM from Python (ctypes on ``libpscg_hpipm.so``).

The QP, over x_0..x_N (x_k in R^nx) and u_0..u_{N-1} (u_k in R^nu), with x_0 fixed:

    min  sum_{k<N} ( 1/2 x_k'Q_k x_k + u_k'S_k x_k + 1/2 u_k'R_k u_k + q_k'x_k + r_k'u_k )
         + 1/2 x_N'Q_N x_N + q_N'x_N
    s.t. x_{k+1} = A_k x_k + B_k u_k + b_k                      k < N
         lbu_k <= u_k <= ubu_k                                   k < N
         lbx_k <= x_k <= ubx_k         (optional)                1 <= k <= N
         lg_k <= C_k x_k + D_k u_k <= ug_k  (optional, ng rows)  k < N

:class:`OCPQP` holds the data as stacked numpy arrays (``A[k]`` is A_k, S_k is nu x nx as in
HPIPM); infinite bounds are allowed (they become HPIPM masks, never large numbers).
:class:`HPIPMSolver` owns HPIPM's objects for one size (dim, qp, sol, ipm arg and workspace,
each in one buffer of HPIPM's ``*_memsize``; optionally the partial condensing to
``n_blocks`` stages) and solves any QP of that size; :func:`solve` is the one-shot form.

x_0 is eliminated before HPIPM sees the QP (stage 0 has nx = 0: b_0 <- A_0 x_0 + b_0,
r_0 <- r_0 + S_0 x_0, the stage-0 rows of C x + D u shifted by C_0 x_0), the usual
formulation for MPC and the smallest problem.  The objective reported is the QP's own
(x_0's constant terms included), evaluated on the returned solution.

Only a SUCCESS is returned as a solution: for any other status (MAX_ITER, MIN_STEP, NAN_SOL,
INCONSISTENT_EQ, HPIPM's INCONS_EQ) ``u``, ``x`` are None and the objective is nan, so an
infeasible or unfinished QP can never pass for an answer.  In the "speed_abs" mode HPIPM's
exit test is on complementarity alone (its defaults mark the residual tolerances "not used"),
so a SUCCESS there is also checked here against the primal residuals (dynamics and
constraints, within 100 max(tol_eq, tol_ineq) (1 + the largest |x|, |u|)); a point that
fails is reported as "INFEASIBLE_POINT".  The other modes stop only when HPIPM's own
residuals meet the tolerances.
"""
from __future__ import annotations

import ctypes as C
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..dynamics import native
from . import hpipm_build

STATUS = ("SUCCESS", "MAX_ITER", "MIN_STEP", "NAN_SOL", "INCONSISTENT_EQ")  # enum hpipm_status, in order
INFEASIBLE_POINT = "INFEASIBLE_POINT"  # ours: SUCCESS by complementarity, but the point violates the QP
MODES = {"speed_abs": 0, "speed": 1, "balance": 2, "robust": 3}  # enum hpipm_mode


# ---------------------------------------------------------------------------------- the library
class _PartCondArg(C.Structure):  # struct d_part_cond_qp_arg (hpipm_d_part_cond.h has no strsize)
    _fields_ = [("cond_arg", C.c_void_p), ("N2", C.c_int), ("memsize", C.c_size_t)]


class _PartCondWs(C.Structure):  # struct d_part_cond_qp_ws
    _fields_ = [("cond_workspace", C.c_void_p), ("memsize", C.c_size_t)]


_P, _I, _SZ = C.c_void_p, C.c_int, C.c_size_t
_IP, _DP = C.POINTER(C.c_int), C.POINTER(C.c_double)
_SIGNATURES = {  # name: (restype, argtypes)
    "blasfeo_processor_cpu_features": (_I, [_IP]),
    "d_ocp_qp_dim_strsize": (_SZ, []), "d_ocp_qp_dim_memsize": (_SZ, [_I]),
    "d_ocp_qp_dim_create": (None, [_I, _P, _P]), "d_ocp_qp_dim_set_all": (None, [_P] * 7),
    "d_ocp_qp_strsize": (_SZ, []), "d_ocp_qp_memsize": (_SZ, [_P]), "d_ocp_qp_create": (None, [_P, _P, _P]),
    "d_ocp_qp_set_all": (None, [_P] * 27),
    "d_ocp_qp_set_lb_mask": (None, [_I, _P, _P]), "d_ocp_qp_set_ub_mask": (None, [_I, _P, _P]),
    "d_ocp_qp_set_lg_mask": (None, [_I, _P, _P]), "d_ocp_qp_set_ug_mask": (None, [_I, _P, _P]),
    "d_ocp_qp_sol_strsize": (_SZ, []), "d_ocp_qp_sol_memsize": (_SZ, [_P]),
    "d_ocp_qp_sol_create": (None, [_P, _P, _P]), "d_ocp_qp_sol_get_all": (None, [_P] * 12),
    "d_ocp_qp_ipm_arg_strsize": (_SZ, []), "d_ocp_qp_ipm_arg_memsize": (_SZ, [_P]),
    "d_ocp_qp_ipm_arg_create": (None, [_P, _P, _P]), "d_ocp_qp_ipm_arg_set_default": (None, [_I, _P]),
    "d_ocp_qp_ipm_arg_set_iter_max": (None, [_IP, _P]), "d_ocp_qp_ipm_arg_set_mu0": (None, [_DP, _P]),
    "d_ocp_qp_ipm_arg_set_tol_stat": (None, [_DP, _P]), "d_ocp_qp_ipm_arg_set_tol_eq": (None, [_DP, _P]),
    "d_ocp_qp_ipm_arg_set_tol_ineq": (None, [_DP, _P]), "d_ocp_qp_ipm_arg_set_tol_comp": (None, [_DP, _P]),
    "d_ocp_qp_ipm_ws_strsize": (_SZ, []), "d_ocp_qp_ipm_ws_memsize": (_SZ, [_P, _P]),
    "d_ocp_qp_ipm_ws_create": (None, [_P, _P, _P, _P]), "d_ocp_qp_ipm_solve": (None, [_P, _P, _P, _P]),
    "d_ocp_qp_ipm_get_status": (None, [_P, _IP]), "d_ocp_qp_ipm_get_iter": (None, [_P, _IP]),
    "d_part_cond_qp_compute_block_size": (None, [_I, _I, _IP]),
    "d_part_cond_qp_compute_dim": (None, [_P, _IP, _P]),
    "d_part_cond_qp_arg_memsize": (_SZ, [_I]), "d_part_cond_qp_arg_create": (None, [_I, _P, _P]),
    "d_part_cond_qp_arg_set_default": (None, [_P]),
    "d_part_cond_qp_ws_memsize": (_SZ, [_P, _IP, _P, _P]),
    "d_part_cond_qp_ws_create": (None, [_P, _IP, _P, _P, _P, _P]),
    "d_part_cond_qp_cond": (None, [_P, _P, _P, _P]), "d_part_cond_qp_expand_sol": (None, [_P, _P, _P, _P, _P]),
}


@lru_cache(maxsize=None)
def _load(path: str) -> C.CDLL:
    native.check_folder(Path(path))  # nothing is loaded from a folder another user could write
    lib = C.CDLL(path)
    for name, (res, args) in _SIGNATURES.items():
        f = getattr(lib, name)
        f.restype, f.argtypes = res, args
    features = C.c_int(0)
    if not lib.blasfeo_processor_cpu_features(C.byref(features)):
        raise hpipm_build.HPIPMBuildError(f"{path} was built for CPU features this CPU lacks: set "
                                          f"${hpipm_build.ENV_TARGET}=generic")
    return lib


@lru_cache(maxsize=None)
def _library(target: str, cache_root: str) -> C.CDLL:  # cache_root: a new $PUSHSLIDER_CG_BUILD is a new library
    return _load(str(hpipm_build.ensure(target)["library"]))


def library(target: str | None = None) -> C.CDLL:
    """The loaded HPIPM library for target (hpipm_build.ensure: built on first use; checked,
    hashed and loaded once per process and target)."""
    return _library(hpipm_build.resolve_target(target), str(native.cache_root()))


# ---------------------------------------------------------------------------------- the data
def _mv(M, v):
    """Stage-wise matrix-vector products: M[k] @ v[k] for every k."""
    return np.einsum("kij,kj->ki", M, v)


def _arr(a, shape, what):
    a = np.asarray(a, dtype=float)
    if a.shape != shape:
        raise ValueError(f"{what} has shape {a.shape}, expected {shape}")
    return a


@dataclass
class OCPQP:
    """The QP of the module docstring; arrays are stacked by stage (shapes checked on creation)."""
    A: np.ndarray  # (N, nx, nx)
    B: np.ndarray  # (N, nx, nu)
    b: np.ndarray  # (N, nx)
    Q: np.ndarray  # (N+1, nx, nx)
    S: np.ndarray  # (N, nu, nx)
    R: np.ndarray  # (N, nu, nu)
    q: np.ndarray  # (N+1, nx)
    r: np.ndarray  # (N, nu)
    x0: np.ndarray  # (nx,)
    lbu: np.ndarray  # (N, nu), -inf allowed
    ubu: np.ndarray  # (N, nu), +inf allowed
    lbx: np.ndarray | None = None  # (N, nx): bounds on x_1..x_N
    ubx: np.ndarray | None = None
    C: np.ndarray | None = None  # (N, ng, nx)
    D: np.ndarray | None = None  # (N, ng, nu)
    lg: np.ndarray | None = None  # (N, ng)
    ug: np.ndarray | None = None

    def __post_init__(self):
        N, nx, nu = np.shape(self.B)
        self.A, self.B = _arr(self.A, (N, nx, nx), "A"), _arr(self.B, (N, nx, nu), "B")
        self.b = _arr(self.b, (N, nx), "b")
        self.Q, self.S, self.R = (_arr(self.Q, (N + 1, nx, nx), "Q"), _arr(self.S, (N, nu, nx), "S"),
                                  _arr(self.R, (N, nu, nu), "R"))
        self.q, self.r, self.x0 = _arr(self.q, (N + 1, nx), "q"), _arr(self.r, (N, nu), "r"), _arr(self.x0, (nx,), "x0")
        self.lbu, self.ubu = _arr(self.lbu, (N, nu), "lbu"), _arr(self.ubu, (N, nu), "ubu")
        if (self.lbx is None) != (self.ubx is None):
            raise ValueError("lbx and ubx come together")
        if self.lbx is not None:
            self.lbx, self.ubx = _arr(self.lbx, (N, nx), "lbx"), _arr(self.ubx, (N, nx), "ubx")
        given = [v is not None for v in (self.C, self.D, self.lg, self.ug)]
        if any(given) and not all(given):
            raise ValueError("C, D, lg and ug come together")
        if all(given):
            ng = np.shape(self.lg)[1]
            self.C, self.D = _arr(self.C, (N, ng, nx), "C"), _arr(self.D, (N, ng, nu), "D")
            self.lg, self.ug = _arr(self.lg, (N, ng), "lg"), _arr(self.ug, (N, ng), "ug")

    @property
    def dims(self) -> tuple[int, int, int, int, bool]:
        """(N, nx, nu, ng, has x bounds): what an HPIPMSolver is sized for."""
        N, nx, nu = self.B.shape
        return N, nx, nu, 0 if self.lg is None else self.lg.shape[1], self.lbx is not None

    def objective(self, x: np.ndarray, u: np.ndarray) -> float:
        """The cost of (x (N+1, nx), u (N, nu))."""
        xs = x[:-1]
        Qx, Sx, Ru = _mv(self.Q[:-1], xs), _mv(self.S, xs), _mv(self.R, u)
        J = np.sum(xs * (0.5 * Qx + self.q[:-1])) + np.sum(u * (Sx + 0.5 * Ru + self.r))
        return float(J + 0.5 * x[-1] @ self.Q[-1] @ x[-1] + self.q[-1] @ x[-1])


@dataclass
class Solution:
    status: str  # one of STATUS or INFEASIBLE_POINT
    iterations: int
    u: np.ndarray | None  # (N, nu), None unless status == "SUCCESS"
    x: np.ndarray | None  # (N+1, nx) with x[0] = x0, None unless SUCCESS
    objective: float  # nan unless SUCCESS

    @property
    def ok(self) -> bool:
        return self.status == "SUCCESS"


# ---------------------------------------------------------------------------------- the solver
class _Stagewise:
    """One flat float64 (or int32) buffer for a field of all stages, and HPIPM's array of
    per-stage pointers into it (stages of size 0 point at a valid spare element)."""

    def __init__(self, sizes, dtype=np.float64):
        offs = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.buf = np.zeros(offs[-1] + 1, dtype=dtype)
        base, item = self.buf.ctypes.data, self.buf.itemsize
        self.ptr = (C.c_void_p * len(sizes))(*[base + item * int(o) for o in offs[:-1]])
        self.offs = offs


def _obj(lib, kind: str, dim_ptr, keep: list) -> int:
    """Struct + memory of one HPIPM object (dim-sized), created; returns the struct's address."""
    struct = np.zeros(getattr(lib, f"d_ocp_qp{kind}_strsize")(), np.uint8)
    mem = np.zeros(getattr(lib, f"d_ocp_qp{kind}_memsize")(dim_ptr), np.uint8)
    getattr(lib, f"d_ocp_qp{kind}_create")(dim_ptr, struct.ctypes.data, mem.ctypes.data)
    keep += [struct, mem]
    return struct.ctypes.data


class HPIPMSolver:
    """HPIPM's objects for QPs of one size, reused by every solve.

    N, nx, nu, ng, x_bounds: the QP's size (OCPQP.dims).  n_blocks: partially condense the N
    stages into this many (HPIPM's d_part_cond_qp; None or >= N: no condensing).  mode: one of
    MODES.  iter_max and the tolerances go to d_ocp_qp_ipm_arg after its defaults for the mode;
    mu0 (the initial barrier) too when given.  target: hpipm_build.resolve_target's."""

    def __init__(self, N: int, nx: int, nu: int, ng: int = 0, x_bounds: bool = False, *, n_blocks: int | None = None,
                 mode: str = "speed_abs", iter_max: int = 50, tol_stat: float = 1e-8, tol_eq: float = 1e-8,
                 tol_ineq: float = 1e-8, tol_comp: float = 1e-8, mu0: float | None = None, target: str | None = None):
        if mode not in MODES:
            raise ValueError(f"mode {mode!r}: use one of {', '.join(MODES)}")
        if N < 1 or nx < 1 or nu < 1 or ng < 0:
            raise ValueError(f"N, nx, nu must be >= 1 and ng >= 0 (got {N}, {nx}, {nu}, {ng})")
        self.lib = lib = library(target)
        self.N, self.nx, self.nu, self.ng, self.x_bounds = N, nx, nu, ng, bool(x_bounds)
        self.mode, self.tol_eq, self.tol_ineq = mode, tol_eq, tol_ineq
        self._keep: list = []
        st = np.arange(N + 1)
        # stage k: nx_k (0 at k = 0: x0 eliminated), nu_k (0 at N), bounds [u; x], ng rows below N
        self._nx = np.where(st == 0, 0, nx).astype(np.int32)
        self._nu = np.where(st < N, nu, 0).astype(np.int32)
        self._nbx = np.where(st >= 1, nx if x_bounds else 0, 0).astype(np.int32)
        self._nbu = self._nu.copy()
        self._ng = np.where(st < N, ng, 0).astype(np.int32)
        self._ns = np.zeros(N + 1, np.int32)
        dim = np.zeros(lib.d_ocp_qp_dim_strsize(), np.uint8)
        dmem = np.zeros(lib.d_ocp_qp_dim_memsize(N), np.uint8)
        lib.d_ocp_qp_dim_create(N, dim.ctypes.data, dmem.ctypes.data)
        lib.d_ocp_qp_dim_set_all(*(a.ctypes.data for a in (self._nx, self._nu, self._nbx, self._nbu, self._ng,
                                                            self._ns)), dim.ctypes.data)
        self._keep += [dim, dmem]
        self._dim = dim.ctypes.data
        self._qp = _obj(lib, "", self._dim, self._keep)
        self._sol = _obj(lib, "_sol", self._dim, self._keep)
        self.n_blocks = None if n_blocks is None or n_blocks >= N else int(n_blocks)
        solve_dim = self._dim
        if self.n_blocks is not None:
            if self.n_blocks < 1:
                raise ValueError(f"n_blocks must be >= 1 (got {n_blocks})")
            N2 = self.n_blocks
            self._block = (C.c_int * (N2 + 1))()
            lib.d_part_cond_qp_compute_block_size(N, N2, self._block)
            dim2 = np.zeros(lib.d_ocp_qp_dim_strsize(), np.uint8)
            dmem2 = np.zeros(lib.d_ocp_qp_dim_memsize(N2), np.uint8)
            lib.d_ocp_qp_dim_create(N2, dim2.ctypes.data, dmem2.ctypes.data)
            lib.d_part_cond_qp_compute_dim(self._dim, self._block, dim2.ctypes.data)
            self._pcarg, self._pcws = _PartCondArg(), _PartCondWs()
            amem = np.zeros(lib.d_part_cond_qp_arg_memsize(N2), np.uint8)
            lib.d_part_cond_qp_arg_create(N2, C.addressof(self._pcarg), amem.ctypes.data)
            lib.d_part_cond_qp_arg_set_default(C.addressof(self._pcarg))
            wmem = np.zeros(lib.d_part_cond_qp_ws_memsize(self._dim, self._block, dim2.ctypes.data,
                                                         C.addressof(self._pcarg)), np.uint8)
            lib.d_part_cond_qp_ws_create(self._dim, self._block, dim2.ctypes.data, C.addressof(self._pcarg),
                                         C.addressof(self._pcws), wmem.ctypes.data)
            self._keep += [dim2, dmem2, amem, wmem]
            solve_dim = dim2.ctypes.data
            self._qp2 = _obj(lib, "", solve_dim, self._keep)
            self._sol2 = _obj(lib, "_sol", solve_dim, self._keep)
        arg = np.zeros(lib.d_ocp_qp_ipm_arg_strsize(), np.uint8)
        amem = np.zeros(lib.d_ocp_qp_ipm_arg_memsize(solve_dim), np.uint8)
        lib.d_ocp_qp_ipm_arg_create(solve_dim, arg.ctypes.data, amem.ctypes.data)
        lib.d_ocp_qp_ipm_arg_set_default(MODES[mode], arg.ctypes.data)
        lib.d_ocp_qp_ipm_arg_set_iter_max(C.byref(C.c_int(int(iter_max))), arg.ctypes.data)
        for name, v in (("tol_stat", tol_stat), ("tol_eq", tol_eq), ("tol_ineq", tol_ineq), ("tol_comp", tol_comp),
                        ("mu0", mu0)):
            if v is not None:
                getattr(lib, f"d_ocp_qp_ipm_arg_set_{name}")(C.byref(C.c_double(float(v))), arg.ctypes.data)
        ws = np.zeros(lib.d_ocp_qp_ipm_ws_strsize(), np.uint8)
        wmem = np.zeros(lib.d_ocp_qp_ipm_ws_memsize(solve_dim, arg.ctypes.data), np.uint8)
        lib.d_ocp_qp_ipm_ws_create(solve_dim, arg.ctypes.data, ws.ctypes.data, wmem.ctypes.data)
        self._keep += [arg, amem, ws, wmem]
        self._arg, self._ws = arg.ctypes.data, ws.ctypes.data
        self._buffers()

    def _buffers(self):
        """The stage-wise data and solution buffers, the argument tuples of set_all / get_all,
        and numpy views of the buffers shaped as the stacked OCPQP arrays (one copy per field)."""
        N, nx, nu, ng = self.N, self._nx, self._nu, self._ng
        nxn = np.append(nx[1:], 0)  # nx_{k+1}
        nb = self._nbu + self._nbx
        f = self._f = {name: _Stagewise(sizes) for name, sizes in (
            ("A", nxn * nx), ("B", nxn * nu), ("b", nxn), ("Q", nx * nx), ("S", nu * nx), ("R", nu * nu),
            ("q", nx), ("r", nu), ("lbx", self._nbx), ("ubx", self._nbx), ("lbu", self._nbu), ("ubu", self._nbu),
            ("C", ng * nx), ("D", ng * nu), ("lg", ng), ("ug", ng),
            ("u", nu), ("x", nx), ("pi", nxn), ("lam_lb", nb), ("lam_ub", nb), ("lam_lg", ng), ("lam_ug", ng),
            ("lb_mask", nb), ("ub_mask", nb), ("lg_mask", ng), ("ug_mask", ng))}
        self._idxbx, self._idxbu = _Stagewise(self._nbx, np.int32), _Stagewise(self._nbu, np.int32)
        for k in range(N + 1):  # every component bounded (masks switch the infinite sides off)
            self._idxbx.buf[self._idxbx.offs[k]:self._idxbx.offs[k + 1]] = np.arange(self._nbx[k])
            self._idxbu.buf[self._idxbu.offs[k]:self._idxbu.offs[k + 1]] = np.arange(self._nbu[k])
        p = lambda n: f[n].ptr  # noqa: E731
        self._set_args = (p("A"), p("B"), p("b"), p("Q"), p("S"), p("R"), p("q"), p("r"),
                          self._idxbx.ptr, p("lbx"), p("ubx"), self._idxbu.ptr, p("lbu"), p("ubu"),
                          p("C"), p("D"), p("lg"), p("ug"), None, None, None, None, None, None, None, None, self._qp)
        self._get_args = (self._sol, p("u"), p("x"), None, None, p("pi"), p("lam_lb"), p("lam_ub"), p("lam_lg"),
                          p("lam_ug"), None, None)
        # Views: stage 0 has no x (and so no A, Q, S, C, q), stage N no u; a column-major r x c
        # matrix is the C-order (c, r) array of its transpose.
        n, m, g = self.nx, self.nu, self.ng
        v = lambda name, *shape: f[name].buf[:-1].reshape(shape)  # noqa: E731
        self._v = {"A": v("A", N - 1, n, n), "B": v("B", N, m, n), "b": v("b", N, n), "Q": v("Q", N, n, n),
                   "S": v("S", N - 1, n, m), "R": v("R", N, m, m), "q": v("q", N, n), "r": v("r", N, m),
                   "lbu": v("lbu", N, m), "ubu": v("ubu", N, m), "u": v("u", N, m), "x": v("x", N, n)}
        if self.x_bounds:
            self._v.update(lbx=v("lbx", N, n), ubx=v("ubx", N, n))
        if g:
            self._v.update(C=v("C", N - 1, n, g), D=v("D", N, m, g), lg=v("lg", N, g), ug=v("ug", N, g))
        # where each bounded component's mask sits in the flat mask buffers, and each element's
        # stage (HPIPM's qp starts with every mask 1, as do these buffers)
        lb, lgm = f["lb_mask"], f["lg_mask"]

        def at(sw, first, count, stages):
            return (sw.offs[stages][:, None] + first + np.arange(count)).ravel()

        self._pos = {"u": at(lb, 0, m, np.arange(N)), "g": at(lgm, 0, g, np.arange(N)),
                     "x": at(lb, self._nbu[1:, None], n, np.arange(1, N + 1)) if self.x_bounds else None}
        self._stage_b = np.append(np.repeat(np.arange(N + 1), nb), -1)
        self._stage_g = np.append(np.repeat(np.arange(N + 1), ng), -1)
        for name in ("lb_mask", "ub_mask", "lg_mask", "ug_mask"):
            f[name].buf[:] = 1.0
        self._masks_on = False  # whether some mask in HPIPM's qp is 0

    # -- one solve
    def _fill(self, qp: OCPQP) -> list[int]:
        """Write qp into the buffers (x0 eliminated, infinite bounds zeroed); returns the stages
        whose masks changed since the last solve."""
        v, x0 = self._v, qp.x0
        np.copyto(v["A"], qp.A[1:].transpose(0, 2, 1))
        np.copyto(v["B"], qp.B.transpose(0, 2, 1))
        np.copyto(v["b"], qp.b)
        v["b"][0] += qp.A[0] @ x0
        np.copyto(v["Q"], qp.Q[1:].transpose(0, 2, 1))
        np.copyto(v["S"], qp.S[1:].transpose(0, 2, 1))
        np.copyto(v["R"], qp.R.transpose(0, 2, 1))
        np.copyto(v["q"], qp.q[1:])
        np.copyto(v["r"], qp.r)
        v["r"][0] += qp.S[0] @ x0
        bounds = [("lbu", qp.lbu), ("ubu", qp.ubu)]
        if self.x_bounds:
            bounds += [("lbx", qp.lbx), ("ubx", qp.ubx)]
        if self.ng:
            np.copyto(v["C"], qp.C[1:].transpose(0, 2, 1))
            np.copyto(v["D"], qp.D.transpose(0, 2, 1))
            bounds += [("lg", qp.lg), ("ug", qp.ug)]
        finite = {}
        for name, val in bounds:
            np.copyto(v[name], val)
            fin = np.isfinite(val)
            if not fin.all():
                v[name][~fin] = 0.0
                finite[name] = fin
        if self.ng:
            shift = qp.C[0] @ x0  # stage 0's rows: D_0 u_0 in [lg_0 - C_0 x0, ug_0 - C_0 x0]
            v["lg"][0] -= shift
            v["ug"][0] -= shift
        if not finite and not self._masks_on:
            return []
        # Masks: HPIPM's switch for an infinite side.  They live in HPIPM's qp, which set_all
        # leaves alone, so only the stages whose masks changed are written (none, in a run of
        # QPs with the same infinite bounds).
        f, pos, changed = self._f, self._pos, []
        for mask, parts, stage in (("lb_mask", (("u", "lbu"), ("x", "lbx")), self._stage_b),
                                   ("ub_mask", (("u", "ubu"), ("x", "ubx")), self._stage_b),
                                   ("lg_mask", (("g", "lg"),), self._stage_g),
                                   ("ug_mask", (("g", "ug"),), self._stage_g)):
            new = np.ones_like(f[mask].buf)
            for where, name in parts:
                if name in finite:
                    new[pos[where]] = finite[name].ravel()
            changed.append(stage[new != f[mask].buf])
            f[mask].buf[:] = new
        self._masks_on = bool(finite)
        return np.unique(np.concatenate(changed)).tolist()

    def _write_masks(self, stages: list[int]):
        lib, f = self.lib, self._f
        for k in stages:
            lib.d_ocp_qp_set_lb_mask(k, f["lb_mask"].ptr[k], self._qp)
            lib.d_ocp_qp_set_ub_mask(k, f["ub_mask"].ptr[k], self._qp)
            if self._ng[k]:
                lib.d_ocp_qp_set_lg_mask(k, f["lg_mask"].ptr[k], self._qp)
                lib.d_ocp_qp_set_ug_mask(k, f["ug_mask"].ptr[k], self._qp)

    def solve(self, qp: OCPQP) -> Solution:
        """Solve qp (of this solver's dims); only a SUCCESS carries u, x and the objective."""
        if qp.dims != (self.N, self.nx, self.nu, self.ng, self.x_bounds):
            raise ValueError(f"QP of dims {qp.dims}, solver of {(self.N, self.nx, self.nu, self.ng, self.x_bounds)}")
        lib = self.lib
        changed = self._fill(qp)
        lib.d_ocp_qp_set_all(*self._set_args)
        self._write_masks(changed)
        status, it = C.c_int(-1), C.c_int(0)
        if self.n_blocks is None:
            lib.d_ocp_qp_ipm_solve(self._qp, self._sol, self._arg, self._ws)
        else:
            pa, pw = C.addressof(self._pcarg), C.addressof(self._pcws)
            lib.d_part_cond_qp_cond(self._qp, self._qp2, pa, pw)
            lib.d_ocp_qp_ipm_solve(self._qp2, self._sol2, self._arg, self._ws)
        lib.d_ocp_qp_ipm_get_status(self._ws, C.byref(status))
        lib.d_ocp_qp_ipm_get_iter(self._ws, C.byref(it))
        name = STATUS[status.value] if 0 <= status.value < len(STATUS) else f"UNKNOWN_{status.value}"
        if name != "SUCCESS":
            return Solution(name, it.value, None, None, float("nan"))
        if self.n_blocks is not None:
            lib.d_part_cond_qp_expand_sol(self._qp, self._sol2, self._sol, pa, pw)
        lib.d_ocp_qp_sol_get_all(*self._get_args)
        u = self._v["u"].copy()
        x = np.vstack([qp.x0, self._v["x"]])
        if not (np.isfinite(u).all() and np.isfinite(x).all()):
            return Solution("NAN_SOL", it.value, None, None, float("nan"))
        # speed_abs stops on complementarity alone: its point's primal residuals are checked here
        # (the other modes stop only when HPIPM's own residuals meet tol_eq and tol_ineq)
        if self.mode == "speed_abs" and _violation(qp, x, u) > \
                1e2 * max(self.tol_eq, self.tol_ineq) * (1.0 + max(np.abs(x).max(), np.abs(u).max())):
            return Solution(INFEASIBLE_POINT, it.value, None, None, float("nan"))
        return Solution(name, it.value, u, x, qp.objective(x, u))


def _violation(qp: OCPQP, x: np.ndarray, u: np.ndarray) -> float:
    """The largest violation of the dynamics and the constraints by (x, u) (inf-norm)."""
    xs = x[:-1]
    dyn = x[1:] - _mv(qp.A, xs) - _mv(qp.B, u) - qp.b
    v = [np.abs(dyn).max(), (qp.lbu - u).max(), (u - qp.ubu).max()]
    if qp.lbx is not None:
        v += [(qp.lbx - x[1:]).max(), (x[1:] - qp.ubx).max()]
    if qp.lg is not None and qp.lg.size:
        g = _mv(qp.C, xs) + _mv(qp.D, u)
        v += [(qp.lg - g).max(), (g - qp.ug).max()]
    return max(0.0, *map(float, v))


def solve(qp: OCPQP, **options) -> Solution:
    """One-shot: HPIPMSolver(*qp.dims, **options).solve(qp)."""
    return HPIPMSolver(*qp.dims, **options).solve(qp)


__all__ = ["OCPQP", "Solution", "HPIPMSolver", "solve", "library", "STATUS", "MODES", "INFEASIBLE_POINT"]
