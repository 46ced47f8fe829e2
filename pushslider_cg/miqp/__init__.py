"""The exact hybrid MPC: the mixed-integer problem that the Family of Modes approximates.

settings (``[miqp]``), controller (``MIQPController``: one tick), bnb (the branch and bound over mode
schedules, the default engine), node_qp (its certified node relaxations), perspective (the
perspective relaxation of the many-block tree), bonmin (the big-M MIQP through CasADi's Bonmin).
"""
from .bonmin import MIQPProblem, MIQPSolution, bonmin_available, require_bonmin
from .controller import TRIVIAL_COST, MIQPController
from .settings import ALGORITHMS, BLOCK_KEYWORDS, FORMULATIONS, MIQP_SOLVERS, MIQPSettings

__all__ = ["MIQPSettings", "MIQPController", "MIQPProblem", "MIQPSolution", "bonmin_available",
           "require_bonmin", "ALGORITHMS"]
