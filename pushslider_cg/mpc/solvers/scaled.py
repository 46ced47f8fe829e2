"""A backend that sees the QP in characteristic units (qp.QPUnits).

    z = D z_hat,  rows scaled by E = 1 / row units,  cost by 1 / cost unit:
    min 1/2 z_hat' (D P D / c) z_hat + (D q / c)' z_hat   s.t.   E l <= (E A D) z_hat <= E u

The factors are fixed at setup, so a tick costs three element-wise products into
preallocated arrays; the solution and its cost are returned in the original units.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .base import QPResult, QPSolver


class ScaledSolver(QPSolver):
    def __init__(self, inner: QPSolver, units):
        self.inner, self.units = inner, units
        self.name = inner.name
        self._row = units.row_factors()
        self._col = np.asarray(units.col, float)
        self._Afac = self._Ax = self._l = self._u = None

    def scaled_problem(self, P, q, A, l, u):
        """(P_hat, q_hat, A_hat, l_hat, u_hat) for the given data, A in A's own pattern."""
        A = sp.csc_matrix(A)
        if A.shape != (self._row.size, self._col.size):
            raise ValueError(f"QP of shape {A.shape} does not match its units "
                             f"({self._row.size} rows, {self._col.size} columns)")
        self._Afac = self.units.a_factors(A)
        D = sp.diags(self._col)
        P_hat = sp.csc_matrix(D @ sp.csc_matrix(P) @ D / self.units.cost)
        q_hat = self._col * np.asarray(q, float) / self.units.cost
        A_hat = sp.csc_matrix((A.data * self._Afac, A.indices, A.indptr), shape=A.shape)
        self._Ax, self._l, self._u = np.empty(A.nnz), np.empty(A.shape[0]), np.empty(A.shape[0])
        return P_hat, q_hat, A_hat, self._row * l, self._row * u

    def setup(self, P, q, A, l, u):
        self.inner.setup(*self.scaled_problem(P, q, A, l, u))

    def update(self, Ax, l, u):
        np.multiply(Ax, self._Afac, out=self._Ax)
        np.multiply(l, self._row, out=self._l)
        np.multiply(u, self._row, out=self._u)
        self.inner.update(self._Ax, self._l, self._u)

    def solve(self) -> QPResult:
        r = self.inner.solve()
        z = None if r.z is None else r.z * self._col
        return QPResult(r.ok, r.status, z, r.cost * self.units.cost, r.iterations, r.solve_time_s)
