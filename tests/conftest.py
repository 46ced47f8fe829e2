import numpy as np
import pytest

from pushslider_cg.dynamics import model
from pushslider_cg.dynamics.params import SliderParams
from pushslider_cg.mpc.solvers import QPResult
from pushslider_cg.mpc.solvers.base import QPSolver


@pytest.fixture(scope="session")
def sx():
    """The symbolic (SX) model functions: the reference the runtime is checked against."""
    return model.functions()


@pytest.fixture(scope="session")
def slider():
    return SliderParams()


def line_nominal(t0: float, N: int, h: float, v: float = 0.05):
    ts = t0 + h * np.arange(N + 1)
    Xs = np.zeros((4, N + 1))
    Xs[0] = v * ts
    Us = np.zeros((2, N))
    Us[0] = v
    return Xs, Us


class FailingSolver(QPSolver):
    """A test double: reports every solve as failed."""

    def setup(self, *a):
        pass

    def update(self, *a):
        pass

    def solve(self):
        return QPResult(False, "primal infeasible (injected)", None, float("nan"), 0, 0.0)
