"""The settings of the exact hybrid MPC (the TOML section ``[miqp]``), validated."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from ..dynamics.params import MPCSettings, settings_from_dict, settings_to_dict
from ..dynamics.ranges import Range

ALGORITHMS = ("B-BB", "B-OA", "B-QG", "B-Hyb", "B-Ecp", "B-iFP")


FORMULATIONS = ("offset", "paper")
MIQP_SOLVERS = ("bnb", "bonmin")
BLOCK_KEYWORDS = ("auto", "none")


@dataclass(frozen=True)
class MIQPSettings:
    """Settings of the MIQP controller (the TOML section ``[miqp]``).

    N: horizon of the MIQP if it should differ from the MPCSettings' N; default None =
       the MPCSettings' N (35, the paper's): with horizons of 10-15 the closed loop (MIQP
       or FOM alike) keeps a y offset of 1-3 mm on ``line``.
    blocks: mode blocking: the lengths of the blocks over which the mode is held (sum N);
       "auto" (default) = [1, 1, N - 2]: 3 blocks, 9 binaries, 27 schedules (each of the
       first two steps free, then one mode for the rest); "none" = one block per step
       (3N binaries).  Bonmin's B-BB on this big-M relaxation explores close to every
       schedule (the relaxation lets the sticking dynamics run with inputs outside the
       sticking cone), so its solve time grows like 3^blocks: 27 schedules at N = 35 take
       ~2-3 s; bnb bounds the many-block tree by the perspective relaxation
       (``perspective.py``): N = 10 unblocked in ~20-30 ms per tick.
       Blocks whose first blocks are longer than 1 (e.g. [1, 4, 30]) make the closed
       loop procrastinate ("stick now, slide over steps 1-4", re-planned every tick) and
       leave a 5 mm offset; single steps first avoid that.  A first block of length 1
       keeps the paper's families feasible points of the MIQP.
    solver: "bnb" (default): branch and bound over mode schedules with the project's QPs
       (``bnb.py``): the proven optimum in milliseconds; "bonmin": the big-M MIQP through
       Bonmin (the independent reference, seconds per tick).
    node_limit: bnb: QP solves per tick at most; then the incumbent is applied and the tick
       counts as limited (``miqp_limited``), with its certified optimality gap.
    gap_rel: bnb: the relative optimality tolerance of "proven" (a node is pruned when its
       certified bound is >= J_inc (1 - gap_rel)).
    time_limit_s: bnb: the tick's deadline, wall clock from the controller's call (the
       linearisation, the search and every QP in it, the bookkeeping): at it the best point so
       far is applied (as node_limit), and a new incumbent whose exact re-solve the deadline
       cut keeps its eps 1e-4 point; Bonmin: its own CPU clock per solve (with no feasible
       point by then the tick applies the FOM solution, counted in miqp_fallbacks).
    algorithm: Bonmin's algorithm; B-BB (NLP-based branch and bound) is exact.
    fom_cutoff: pass the best paper-family FOM cost J_F (Clarabel) as Bonmin's cutoff
       J_F (1 + cutoff_rel) and tighten the variable box to J <= that level: every
       family is a feasible point of the MIQP, so no better point is lost.
    cutoff_rel: relative slack of that cutoff (QP solver tolerance).
    polish: re-solve the QP of the schedule Bonmin chose (Clarabel): exact cost, plan.
    formulation: "offset" (default): x_bar_{n+1} = sticking prediction + e_n, and e_n
       switched per mode (M's bound a difference of two modes' predictions, ~3x faster at
       N = 35); "paper": the paper's rows on x_bar_{n+1} directly.  Identical at integer
       binaries.
    options: further Bonmin/Ipopt options, passed verbatim, names without "bonmin.".
    """

    N: int | None = None
    blocks: object = "auto"
    solver: str = "bnb"
    node_limit: int = 100000
    gap_rel: float = 1e-6
    time_limit_s: float = 10.0
    algorithm: str = "B-BB"
    fom_cutoff: bool = True
    cutoff_rel: float = 1e-3
    polish: bool = True
    formulation: str = "offset"
    options: dict = field(default_factory=dict)

    # The MIQP's horizon as the MPC's (its QPs are the same size); a block no longer than that; a
    # node budget and time limit a tick can spend (an hour per solve at most); relative tolerances.
    RANGES: ClassVar[dict] = {
        "N": MPCSettings.RANGES["N"], "blocks": MPCSettings.RANGES["N"],  # blocks: each block's length
        "node_limit": Range(1, 10**9, "QP solves", integer=True), "gap_rel": Range(0.0, 1.0, hi_open=True),
        "time_limit_s": Range(0.0, 3600.0, "s", lo_open=True), "cutoff_rel": Range(0.0, 1.0),
    }

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        r = self.RANGES
        if self.N is not None:
            set_("N", r["N"].check("N (MIQP horizon)", self.N))
        if self.blocks is None:
            set_("blocks", "none")
        if isinstance(self.blocks, str):
            if self.blocks not in BLOCK_KEYWORDS:
                raise ValueError(f"blocks must be a list of block lengths or one of {list(BLOCK_KEYWORDS)}, "
                                 f"got {self.blocks!r}")
        else:
            if isinstance(self.blocks, bytes) or not hasattr(self.blocks, "__iter__"):
                raise ValueError(f"blocks must be a list of positive block lengths, got {self.blocks!r}")
            b = tuple(r["blocks"].check(f"blocks[{i}]", v) for i, v in enumerate(self.blocks))
            if not b:
                raise ValueError('blocks must not be empty (use "none" for one block per step)')
            if self.N is not None and sum(b) != self.N:
                raise ValueError(f"blocks must sum to N = {self.N}, got {list(b)} (sum {sum(b)})")
            set_("blocks", b)
        if self.solver not in MIQP_SOLVERS:
            raise ValueError(f"solver must be one of {list(MIQP_SOLVERS)}, got {self.solver!r}")
        for k in ("node_limit", "gap_rel", "time_limit_s"):
            set_(k, r[k].check(k, getattr(self, k)))
        if self.algorithm not in ALGORITHMS:
            raise ValueError(f"algorithm must be one of {list(ALGORITHMS)}, got {self.algorithm!r}")
        for k in ("fom_cutoff", "polish"):
            if not isinstance(getattr(self, k), bool):
                raise ValueError(f"{k} must be true or false, got {getattr(self, k)!r}")
        set_("cutoff_rel", r["cutoff_rel"].check("cutoff_rel", self.cutoff_rel))
        if self.formulation not in FORMULATIONS:
            raise ValueError(f"formulation must be one of {list(FORMULATIONS)}, got {self.formulation!r}")
        if not isinstance(self.options, dict) or not all(isinstance(k, str) for k in self.options):
            raise ValueError(f"options must be a table of Bonmin option names to values, got {self.options!r}")
        set_("options", dict(self.options))

    def block_lengths(self, N: int) -> tuple:
        """The block lengths for horizon N ("auto": [1, 1, N - 2]; "none": N ones)."""
        if self.blocks == "none":
            return (1,) * N
        if self.blocks == "auto":
            return (1,) * N if N <= 3 else (1, 1, N - 2)
        if sum(self.blocks) != N:
            raise ValueError(f"miqp.blocks must sum to the horizon N = {N}, got {list(self.blocks)}")
        return self.blocks

    @classmethod
    def from_dict(cls, d: dict | None, where: str = "miqp"):
        return settings_from_dict(cls, d, where)

    def to_dict(self) -> dict:
        return settings_to_dict(self)


