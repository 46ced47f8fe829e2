"""OSQP: set up once per schedule, then numeric updates and warm-started solves.

Defaults (MPCSettings.osqp_eps = 1e-5) with solution polishing on.  Polishing
solves the KKT system of the identified active set, which makes u_0 exact to
~1e-7 m/s where eps 1e-3 alone leaves errors of up to 3e-2 m/s on some ticks of
the paper's scenarios (measured; see README "Benchmark").
"""
from __future__ import annotations

import numpy as np
import osqp

from .base import QPResult, QPSolver

_SOLVED = int(osqp.SolverStatus.OSQP_SOLVED)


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
        info = res.info
        ok = info.status_val == _SOLVED
        z = np.array(res.x) if ok else None
        return QPResult(ok, str(info.status), z, float(info.obj_val) if ok else float("nan"),
                        int(info.iter), float(info.run_time))
