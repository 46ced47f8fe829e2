"""The C Family-of-Modes controller (``controller_codegen``) called from Python via ctypes.

``CFOMController(slider, settings).control(x0, Xs, Us)`` has the interface of
:meth:`pushslider_cg.mpc.fom.FOMController.control` (it drops into ``simulate.run_closed_loop``)
but the whole tick runs in the generated C: linearisation, gathers, three OSQP solves,
polish, choice, fallback.  ``time_ticks`` measures the tick in C (clock_gettime around
each ``pscg_fom_tick``, no Python in the loop).

The C controller's OSQP workspaces are process globals (OSQP code generation), so each
instance loads its own copy of the shared library: instances are independent.

``CFOMController(..., n_threads=2)`` solves the three family QPs in parallel (a pool of
``n_threads - 1`` C worker threads, started once, plus the calling thread; the GIL is
released during the tick); results are bit-identical to ``n_threads=1``.  ``close()``
(also called by ``__del__`` and on leaving a ``with`` block) joins the workers.

``CFOMController(..., qp_solver="hpipm")`` is the same tick with HPIPM's engine: each family's
QP as a stage-wise OCP QP gathered straight from the linearisation (no sparse assembly),
partially condensed to 5 blocks and solved by HPIPM's interior point in SPEED_ABS mode, cold
started.  Its iteration and accuracy rule (``hpipm_codegen.DEFAULTS``): stop at
complementarity mu <= 1e-9, iter_max 30, and a SUCCESS is a solution only when its point
meets the dynamics and constraints to 1e-6 (1 + max |z_hat|) in the QP's units; anything else
fails the family.  Measured on the bench's replayed ticks (line 200, targets 407) and a
0.3 m circle against the Python FOM at OSQP eps 1e-9 + polish: every family's cost within
1.2e-7 (relative; 1e-9 floor at costs ~0), the same winning family on every tick, u0 within
2.3e-6 m/s; IPM iterations median 5, max 18.  Choices measured there: tol_comp 1e-8 breaks the
1e-6 rule on 19.5 % of the line's QPs; partial condensing to 3..7 blocks is within ~10 % of 5
blocks and about 25 % faster than none; HPIPM's warm start saves 1-2 iterations but with
SPEED_ABS's complementarity-only exit it stops early (3.5e-6 on the circle), so it is off.

``blocked_miqp_controller(slider, settings)`` is the exact blocked MIQP as a C tick: every
schedule of the MIQP's blocks (27 at [1, 1, N - 2]) as the family set.

    python -m pushslider_cg.bench_c                       # C tick vs Python tick on the paper's runs
"""
from __future__ import annotations

import ctypes
import hashlib
import os
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import controller_codegen
from ..dynamics import native
from ..mpc.fom import check_nominal, check_state, exclusive
from ..mpc.qp import check_push_error
from ..dynamics.model import NU, NX
from ..dynamics.params import MPCSettings, SliderParams

FALLBACKS = {0: None, 1: "previous plan", 2: "v_n_min straight"}
OSQP_STATUS = {1: "solved", 2: "solved inaccurate", 3: "primal infeasible", 4: "primal infeasible inaccurate",
               5: "dual infeasible", 6: "dual infeasible inaccurate", 7: "maximum iterations reached",
               8: "run time limit reached", 9: "problem non convex", 10: "interrupted", 11: "unsolved",
               -1: "bounds update rejected", -2: "matrix update rejected",
               -3: "primal infeasible (first step, not solved)"}
# the HPIPM engine's (pscg_fom.h PSCG_FOM_STATUS_HPIPM_*): 1 is "solved" for both engines
HPIPM_STATUS = {-11: "HPIPM: maximum iterations reached", -12: "HPIPM: minimum step length reached",
                -13: "HPIPM: NaN in the solution", -14: "HPIPM: inconsistent equality constraints",
                -15: "HPIPM: the point violates the constraints (residual check)"}
STATUS = {**OSQP_STATUS, **HPIPM_STATUS}
POLISH = {-1: "failed", 0: "not performed", 1: "success"}
ERRORS = {-1: "NULL argument", -2: "non-finite input", -3: "invalid settings", -4: "linearisation failed",
          -5: "OSQP workspace reset failed", -6: "another controller owns the OSQP workspaces",
          -7: "the worker threads could not be started", -8: "HPIPM's objects need more memory than generated in"}


class _Settings(ctypes.Structure):
    _fields_ = [("h", ctypes.c_double), ("v_n_min", ctypes.c_double), ("v_n_max", ctypes.c_double),
                ("v_t_max", ctypes.c_double), ("p_y_max", ctypes.c_double), ("epsilon", ctypes.c_double),
                ("slider", ctypes.c_double * 3), ("n_threads", ctypes.c_int), ("push_error", ctypes.c_double * 9)]


def _result_type(nfam: int):
    class _Result(ctypes.Structure):
        _fields_ = [("u", ctypes.c_double * NU), ("family", ctypes.c_int), ("fallback", ctypes.c_int),
                    ("cost", ctypes.c_double * nfam), ("status", ctypes.c_int * nfam),
                    ("iterations", ctypes.c_int * nfam), ("polish", ctypes.c_int * nfam)]
    return _Result


@dataclass
class CControlResult:
    u: np.ndarray
    family: str | None  # None on fallback
    costs: dict
    statuses: dict
    iterations: dict
    polish: dict
    fallback: str | None = None
    failed: list = field(default_factory=list)
    family_index: int = -1


def runtime_settings(slider: SliderParams, settings: MPCSettings, n_threads: int = 1) -> _Settings:
    s = _Settings(settings.h, settings.v_n_min, settings.v_n_max, settings.v_t_max, settings.p_y_max,
                  settings.epsilon)
    s.slider[:] = slider.vector().tolist()
    s.n_threads = n_threads
    return s


def _load_private_copy(lib: Path) -> ctypes.CDLL:
    """dlopen a private copy (its own OSQP workspaces); the file is unlinked at once.

    Only a library we built: its folder chain must be trusted (native.check_folder) and the
    bytes copied must be the ones its build.stamp records; the copy is a 0600 file in the
    same (0700) folder, so nobody else can swap it before it is loaded."""
    native.check_folder(lib)
    data = lib.read_bytes()
    want = controller_codegen.library_sha256(lib.parent)
    if want is None or hashlib.sha256(data).hexdigest() != want:
        raise controller_codegen.ControllerBuildError(
            f"{lib}: its bytes differ from the sha256 in its build.stamp; not loaded (delete the folder "
            f"{lib.parent} and it is rebuilt)")
    fd, tmp = tempfile.mkstemp(prefix=".pscg_fom_", suffix=".so", dir=lib.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        return ctypes.CDLL(tmp, mode=os.RTLD_LOCAL if hasattr(os, "RTLD_LOCAL") else 0)
    finally:
        os.unlink(tmp)


class CFOMController:
    """The generated C controller for (slider, settings); builds it on first use.

    n_threads: threads solving the family QPs (1 = serial, the default; 2..number of
    families = in parallel, bit-identical results).  The OSQP settings (and N, the
    weights, the families) are generated in: another configuration than the project's
    is built in its own folder (controller_codegen.default_dir).  polish_margin (generated
    in too): None polishes every solved family, as the Python runtime; a margin >= 0
    only the families whose ADMM cost is within J_min (1 + margin) of the least one.

    qp_solver: "osqp" (the default: OSQP code generation, as above) or "hpipm": each family's
    QP solved by HPIPM's stage-wise interior point (partial condensing, cold start;
    controller_codegen.hpipm_config(hpipm_options) is the iteration / accuracy rule, see
    hpipm_codegen.DEFAULTS), the same tick, results and fallback otherwise; its statuses are
    HPIPM_STATUS when a family fails, "solved" when it solves."""

    _lib = None

    def __init__(self, slider: SliderParams | None = None, settings: MPCSettings | None = None,
                 families: dict | None = None, build_dir: Path | None = None, n_threads: int = 1,
                 polish_margin: float | None = None, qp_solver: str = "osqp", hpipm_options: dict | None = None):
        self.qp_solver = controller_codegen.check_qp_solver(qp_solver)
        self.slider = slider or SliderParams()
        self.settings = settings or MPCSettings()
        self._closed = True
        self._busy = threading.Lock()  # held by the thread inside control(): concurrent use refused
        if self.settings.p_y_max > 0.5 * self.slider.b:
            raise ValueError(f"mpc.p_y_max ({self.settings.p_y_max} m) lies beyond the face: it must be "
                             f"<= b/2 = {0.5 * self.slider.b} m")
        self.folder = controller_codegen.ensure(self.slider, self.settings, families, build_dir, polish_margin,
                                                self.qp_solver, hpipm_options)
        lib = self._lib = _load_private_copy(self.folder / controller_codegen.LIBRARY)
        N, nfam, nz = ctypes.c_int(), ctypes.c_int(), ctypes.c_int()
        lib.pscg_fom_dims(ctypes.byref(N), ctypes.byref(nfam), ctypes.byref(nz))
        if N.value != self.settings.N:
            raise controller_codegen.ControllerBuildError(f"{self.folder}: built for N = {N.value}, not {self.settings.N}")
        self.N, self.nfam = N.value, nfam.value
        if not (isinstance(n_threads, (int, np.integer)) and 1 <= n_threads <= self.nfam):
            raise ValueError(f"n_threads must be an integer in 1..{self.nfam} (one thread per family at most), "
                             f"not {n_threads!r}")
        self.n_threads = int(n_threads)
        self._Result = _result_type(self.nfam)
        lib.pscg_fom_sizeof.restype = ctypes.c_ulong
        lib.pscg_fom_family_name.restype = ctypes.c_char_p
        lib.pscg_fom_family_schedule.restype = ctypes.c_char_p
        P = ctypes.POINTER(ctypes.c_double)
        lib.pscg_fom_tick.argtypes = [ctypes.c_void_p, P, P, P, ctypes.POINTER(self._Result)]
        lib.pscg_fom_init.argtypes = [ctypes.c_void_p, ctypes.POINTER(_Settings)]
        lib.pscg_fom_set_settings.argtypes = [ctypes.c_void_p, ctypes.POINTER(_Settings)]
        lib.pscg_fom_plan.argtypes = [ctypes.c_void_p, P]
        lib.pscg_fom_free.argtypes = [ctypes.c_void_p]
        lib.pscg_fom_time_ticks.argtypes = [ctypes.c_void_p, ctypes.POINTER(_Settings), ctypes.c_int, P, P, P,
                                            ctypes.c_int, P, ctypes.c_void_p]
        self.families = [lib.pscg_fom_family_name(i).decode() for i in range(self.nfam)]
        self.schedules = {k: lib.pscg_fom_family_schedule(i).decode() for i, k in enumerate(self.families)}
        self.struct_bytes = int(lib.pscg_fom_sizeof())
        self._mem = ctypes.create_string_buffer(self.struct_bytes)
        self._csettings = runtime_settings(self.slider, self.settings, self.n_threads)
        self._res = self._Result()
        self._x0 = np.zeros(NX)
        self._Xs = np.zeros(NX * (self.N + 1))
        self._Us = np.zeros(NU * self.N)
        self.reset()

    def _check(self, rc: int, what: str):
        if rc != 0:
            raise RuntimeError(f"{what}: {ERRORS.get(rc, rc)}")

    def reset(self) -> None:
        """Back to the state of a fresh controller (cold OSQP workspaces, no plan; to
        rounding, see replay); reopens a closed controller."""
        self._check(self._lib.pscg_fom_init(self._mem, ctypes.byref(self._csettings)), "pscg_fom_init")
        self._closed = False

    def close(self) -> None:
        """pscg_fom_free: join the worker threads and release the workspaces (idempotent;
        reset() reopens)."""
        if not self._closed and self._lib is not None:
            self._closed = True
            self._lib.pscg_fom_free(self._mem)

    def __del__(self):
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _require_open(self):
        if self._closed:
            raise RuntimeError("the C controller is closed (reset() reopens it)")

    @staticmethod
    def _ptr(a: np.ndarray):
        return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    @exclusive
    def control(self, x0, Xs, Us) -> CControlResult:
        """One tick: measured state x0, nominal states Xs (4, N+1), nominal inputs Us (2, N).

        RuntimeError when another thread is inside control() of this controller (the C struct
        and the argument buffers are one tick's state): one controller per thread."""
        N = self.N
        self._require_open()
        x0 = check_state("x0 (measured state)", x0)
        Xs, Us = check_nominal(Xs, Us, N)
        self._x0[:] = x0
        self._Xs[:] = Xs.ravel(order="F")
        self._Us[:] = Us.ravel(order="F")
        r = self._res
        self._check(self._lib.pscg_fom_tick(self._mem, self._ptr(self._x0), self._ptr(self._Xs), self._ptr(self._Us),
                                            ctypes.byref(r)), "pscg_fom_tick")
        names = self.families
        fam = names[r.family] if r.family >= 0 else None
        return CControlResult(
            u=np.array(r.u[:]), family=fam, family_index=r.family,
            costs={k: float(r.cost[i]) for i, k in enumerate(names)},
            statuses={k: STATUS.get(r.status[i], str(r.status[i])) for i, k in enumerate(names)},
            iterations={k: int(r.iterations[i]) for i, k in enumerate(names)},
            polish={k: POLISH.get(r.polish[i], str(r.polish[i])) for i, k in enumerate(names)},
            fallback=FALLBACKS[r.fallback], failed=[k for i, k in enumerate(names) if r.status[i] != 1])

    def set_disturbance(self, D) -> None:
        """The model's error per push from the next tick on (``FOMController.set_disturbance``; the
        C struct's ``settings.push_error``): D (3, 3) SI, zeros: the model alone."""
        D = check_push_error(D)
        self._require_open()
        self._csettings.push_error[:] = D.ravel(order="F").tolist()
        self._check(self._lib.pscg_fom_set_settings(self._mem, ctypes.byref(self._csettings)), "pscg_fom_set_settings")

    def plan(self) -> np.ndarray | None:
        """The last plan's absolute inputs (2, N), or None."""
        self._require_open()
        out = np.zeros(NU * self.N)
        if self._lib.pscg_fom_plan(self._mem, self._ptr(out)) != 0:
            return None
        return out.reshape((NU, self.N), order="F")

    def time_ticks(self, ticks, repeats: int = 20) -> np.ndarray:
        """Each tick's time in C (s), shape (repeats, len(ticks)): the ticks [(x0, Xs, Us)]
        replayed `repeats` times, each replay from a fresh controller.  Resets afterwards."""
        self._require_open()
        x0s, Xss, Uss = pack_ticks(ticks, self.N)
        out = np.zeros(repeats * len(ticks))
        rc = self._lib.pscg_fom_time_ticks(self._mem, ctypes.byref(self._csettings), len(ticks), self._ptr(x0s),
                                           self._ptr(Xss), self._ptr(Uss), repeats, self._ptr(out), None)
        self.reset()
        self._check(rc, "pscg_fom_time_ticks")
        return out.reshape(repeats, len(ticks))

    def replay(self, ticks) -> dict:
        """The ticks [(x0, Xs, Us)] from pscg_fom_init, in C (pscg_fom_time_ticks with
        results): arrays u (n, 2), family (n,), fallback (n,), cost / status / iterations /
        polish (n, nfam), and the final plan (2, N) or None.  Resets afterwards.  The first
        replay of a new instance is that of a fresh program; later ones agree with it to
        rounding, not bit for bit (OSQP keeps the rounding of its rescaled data across init;
        docs/embedding.md)."""
        self._require_open()
        x0s, Xss, Uss = pack_ticks(ticks, self.N)
        res = (self._Result * max(len(ticks), 1))()
        rc = self._lib.pscg_fom_time_ticks(self._mem, ctypes.byref(self._csettings), len(ticks), self._ptr(x0s),
                                           self._ptr(Xss), self._ptr(Uss), 1, None, res)
        plan = self.plan()
        self.reset()
        self._check(rc, "pscg_fom_time_ticks")
        res = res[:len(ticks)]
        return {"u": np.array([r.u[:] for r in res]).reshape(-1, NU), "family": np.array([r.family for r in res]),
                "fallback": np.array([r.fallback for r in res]),
                "cost": np.array([r.cost[:] for r in res]).reshape(-1, self.nfam),
                "status": np.array([r.status[:] for r in res]).reshape(-1, self.nfam),
                "iterations": np.array([r.iterations[:] for r in res]).reshape(-1, self.nfam),
                "polish": np.array([r.polish[:] for r in res]).reshape(-1, self.nfam), "plan": plan}


# --------------------------------------------------------------------------- blocked MIQP
BLOCKED_MIQP_EPS = 1e-4  # OSQP eps of the 27 family QPs (the answer is polished: exact active set)
BLOCKED_MIQP_POLISH_MARGIN = 0.01  # polish the families within 1 % of the least ADMM cost


def blocked_miqp_controller(slider: SliderParams | None = None, settings: MPCSettings | None = None,
                            blocks=None, n_threads: int = 2, eps: float = BLOCKED_MIQP_EPS,
                            polish_margin: float = BLOCKED_MIQP_POLISH_MARGIN) -> CFOMController:
    """The exact blocked MIQP of ``miqp.MIQPController`` (solver "bnb", blocks [1, 1, N - 2]
    by default) as one C tick: the C Family-of-Modes controller with every schedule of the
    blocks as its family set (``families.blocked_families``: 27 at the default blocks), so
    its least-cost family is the MIQP optimum (enumeration; a mode at step 0 whose first
    step is infeasible is not solved).  Generated with OSQP at ``eps`` (settings.osqp_eps
    and osqp_polish are replaced: eps, polishing on) and polishing only the families whose
    ADMM cost is within ``polish_margin`` of the least one; the run-time settings (h,
    bounds, epsilon, slider) are those of ``settings``.  ``control`` returns the winning
    schedule's label as ``family``."""
    from ..mpc.families import blocked_families

    settings = (settings or MPCSettings()).with_(osqp_eps=eps, osqp_polish=True)
    return CFOMController(slider, settings, families=blocked_families(settings.N, blocks), n_threads=n_threads,
                          polish_margin=polish_margin)


def pack_ticks(ticks, N: int):
    x0s = np.ascontiguousarray(np.concatenate([np.asarray(x, float).reshape(NX) for x, _, _ in ticks] or [[]]))
    Xss = np.ascontiguousarray(np.concatenate([np.asarray(X, float).ravel(order="F") for _, X, _ in ticks] or [[]]))
    Uss = np.ascontiguousarray(np.concatenate([np.asarray(U, float).ravel(order="F") for _, _, U in ticks] or [[]]))
    if x0s.size != NX * len(ticks) or Xss.size != NX * (N + 1) * len(ticks) or Uss.size != NU * N * len(ticks):
        raise ValueError(f"ticks must be (x0 (4,), Xs (4, {N + 1}), Us (2, {N}))")
    return x0s, Xss, Uss


def write_ticks(path: Path, ticks, slider: SliderParams, settings: MPCSettings) -> Path:
    """The harness's input file (see pscg_fom_harness.c): settings, then one tick per line."""
    N = settings.N
    s = runtime_settings(slider, settings)
    vals = [s.h, s.v_n_min, s.v_n_max, s.v_t_max, s.p_y_max, s.epsilon, *s.slider]
    lines = [f"pscg_fom_ticks {N} {len(ticks)}", "settings " + " ".join(repr(float(v)) for v in vals)]
    for x0, Xs, Us in ticks:
        nums = np.concatenate([np.asarray(x0, float).reshape(NX), np.asarray(Xs, float).ravel(order="F"),
                               np.asarray(Us, float).ravel(order="F")])
        lines.append(" ".join(repr(float(v)) for v in nums))
    Path(path).write_text("\n".join(lines) + "\n")
    return Path(path)
