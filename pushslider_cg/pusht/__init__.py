"""Push-T (gym-pusht's ``gym_pusht/PushT-v0``, ``obs_type="state"``) solved by the face planner and
the FOM: ``adapter`` (the env's units, frames and derived parameters; the agent's servo),
``controller`` (``PushTController``: obs -> action), ``episode`` (episodes and their statistics),
``__main__`` (``python -m pushslider_cg.pusht``).  docs/pusht.md."""
from .controller import PushTController, PushTSettings

__all__ = ["PushTController", "PushTSettings", "main"]


def main(argv=None) -> int:
    """``python -m pushslider_cg pusht ...``: the command of ``__main__``."""
    from .__main__ import main as command

    return command(argv)
