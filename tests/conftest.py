import numpy as np
import pytest

from pushslider_cg import model
from pushslider_cg.params import SliderParams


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
