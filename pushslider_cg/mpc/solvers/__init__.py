"""QP backends behind one interface: set up once, update numbers, solve warm."""
from .base import QPResult, QPSolver, make_solver, SOLVER_NAMES

__all__ = ["QPResult", "QPSolver", "make_solver", "SOLVER_NAMES"]
