"""The interface every QP backend implements.

A backend solves   min 1/2 z'Pz + q'z   s.t.   l <= A z <= u   for one fixed
sparsity pattern of P and A: ``setup`` once with the pattern and the first
numbers, then per tick ``update(Ax, l, u)`` and ``solve()``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

SOLVER_NAMES = ("osqp", "clarabel")


@dataclass
class QPResult:
    ok: bool  # True only when the backend reports the problem solved
    status: str
    z: np.ndarray | None
    cost: float  # 1/2 z'Pz + q'z; nan when not ok
    iterations: int
    solve_time_s: float


class QPSolver:
    name = "base"

    def setup(self, P: sp.csc_matrix, q: np.ndarray, A: sp.csc_matrix, l: np.ndarray, u: np.ndarray) -> None:
        raise NotImplementedError

    def update(self, Ax: np.ndarray, l: np.ndarray, u: np.ndarray) -> None:
        raise NotImplementedError

    def solve(self) -> QPResult:
        raise NotImplementedError


def make_solver(name: str, **options) -> QPSolver:
    if name == "osqp":
        from .osqp_backend import OSQPSolver

        return OSQPSolver(**options)
    if name == "clarabel":
        from .clarabel_backend import ClarabelSolver

        return ClarabelSolver(**options)
    raise ValueError(f"unknown solver {name!r}; choose one of {list(SOLVER_NAMES)}")
