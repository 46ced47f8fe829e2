"""OSQP: set up once per schedule, then numeric updates and warm-started solves.

Defaults (MPCSettings.osqp_eps = 1e-5) with solution polishing on.  Polishing
solves the KKT system of the identified active set, which makes u_0 exact to
~1e-7 m/s where eps 1e-3 alone leaves errors of up to 3e-2 m/s on some ticks of
the paper's scenarios (measured; see README "Benchmark").
"""
from __future__ import annotations

import ctypes
import signal

import numpy as np
import osqp

from .base import QPResult, QPSolver

_SOLVED = int(osqp.SolverStatus.OSQP_SOLVED)
_SIGINT = int(osqp.SolverStatus.OSQP_SIGINT)


def _interrupt_flag():
    """OSQP's own "a SIGINT came during this solve" flag (osqp_is_interrupted of the loaded
    extension, the same library and so the same flag), or None where it is not exported."""
    try:
        from osqp import ext_builtin

        f = ctypes.CDLL(ext_builtin.__file__).osqp_is_interrupted
    except (ImportError, OSError, AttributeError):
        return None
    f.argtypes, f.restype = [], ctypes.c_int
    return f


_OSQP_INTERRUPTED = _interrupt_flag()


def interrupted(status_val) -> bool:
    """Whether the OSQP solve just finished must be solved again: True when a SIGINT came
    during it in a process that ignores SIGINT (a sweep's worker: the sweep itself stops);
    KeyboardInterrupt when it came in any other process (``raise_if_interrupted``); else False."""
    try:
        raise_if_interrupted(status_val)
    except KeyboardInterrupt:
        if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
            return True
        raise
    return False


def raise_if_interrupted(status_val) -> None:
    """KeyboardInterrupt when a SIGINT came during the OSQP solve just finished.

    OSQP (built with interrupts, as its wheels are) installs its own SIGINT handler for the
    length of each solve, and there is no setting to switch it off: a Ctrl-C then never
    reaches Python.  Caught in the iterations, the solve stops with status "interrupted" (the
    numbers of an unfinished iteration); caught during the polish or the last iteration, the
    status says solved and the Ctrl-C is simply lost.  Every caller of ``OSQP.solve`` passes
    the status here; the status and OSQP's flag (reset by OSQP at the start of each solve)
    turn the interrupt into Python's KeyboardInterrupt, and that solve is never used.
    """
    if int(status_val) == _SIGINT or (_OSQP_INTERRUPTED is not None and _OSQP_INTERRUPTED()):
        raise KeyboardInterrupt("OSQP solve interrupted (SIGINT)")


class OSQPSolver(QPSolver):
    name = "osqp"

    def __init__(self, eps: float = 1e-3, max_iter: int = 4000, polish: bool = True, **extra):
        self.settings = dict(eps_abs=eps, eps_rel=eps, max_iter=max_iter, polishing=polish,
                             verbose=False, warm_starting=True, **extra)
        self._solver = None

    def setup(self, P, q, A, l, u):
        self._solver = osqp.OSQP()
        self._solver.setup(P=P, q=q, A=A, l=l, u=u, **self.settings)

    def update(self, Ax, l, u):
        self._solver.update(Ax=Ax, l=l, u=u)

    def solve(self) -> QPResult:
        res = self._solver.solve(raise_error=False)
        while interrupted(res.info.status_val):  # never a result of an interrupted solve
            res = self._solver.solve(raise_error=False)
        info = res.info
        ok = info.status_val == _SOLVED
        z = np.array(res.x) if ok else None
        return QPResult(ok, str(info.status), z, float(info.obj_val) if ok else float("nan"),
                        int(info.iter), float(info.run_time))
