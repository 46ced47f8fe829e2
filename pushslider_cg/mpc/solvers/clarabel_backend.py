"""Clarabel (interior point): a second, independent backend.

Clarabel takes  A z + s = b, s in K;  the two-sided rows l <= A z <= u are split
into equalities (l == u: zero cone) and one-sided rows (nonnegative cone).  It has
no warm start, so each solve sets the problem up anew.
"""
from __future__ import annotations

import time

import clarabel
import numpy as np
import scipy.sparse as sp

from .base import QPResult, QPSolver


class ClarabelSolver(QPSolver):
    name = "clarabel"

    def __init__(self, **settings):
        self.settings = clarabel.DefaultSettings()
        self.settings.verbose = False
        for k, v in settings.items():
            setattr(self.settings, k, v)

    def setup(self, P, q, A, l, u):
        self.P, self.q = sp.triu(P, format="csc"), np.asarray(q, float)
        self._pattern = A.copy().tocsc()
        self.update(A.data, l, u)

    def update(self, Ax, l, u):
        self._pattern.data[:] = Ax
        self.l, self.u = np.asarray(l, float), np.asarray(u, float)

    def solve(self) -> QPResult:
        A, l, u = self._pattern, self.l, self.u
        eq = np.isfinite(l) & np.isfinite(u) & (l == u)
        upper = np.isfinite(u) & ~eq
        lower = np.isfinite(l) & ~eq
        Acl = sp.vstack([A[eq], A[upper], -A[lower]], format="csc")
        b = np.concatenate([u[eq], u[upper], -l[lower]])
        cones = [clarabel.ZeroConeT(int(eq.sum())), clarabel.NonnegativeConeT(int(upper.sum() + lower.sum()))]
        t0 = time.perf_counter()
        sol = clarabel.DefaultSolver(self.P, self.q, Acl, b, cones, self.settings).solve()
        dt = time.perf_counter() - t0
        ok = sol.status == clarabel.SolverStatus.Solved
        z = np.array(sol.x) if ok else None
        return QPResult(ok, str(sol.status), z, float(sol.obj_val) if ok else float("nan"),
                        int(sol.iterations), dt)
