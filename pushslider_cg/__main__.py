"""``python -m pushslider_cg``: the list of commands (each is ``python -m pushslider_cg.<name>``)."""
from __future__ import annotations

import sys

COMMANDS = (
    ("run", "one closed-loop experiment (line, targets, ...): summary, trajectory.csv, plots"),
    ("sweep", "Monte Carlo robustness sweep of the FOM controller: runs.csv, aggregate.json, sweep.png"),
    ("compare", "FOM against the exact MIQP (branch and bound, or Bonmin): the cost gap, closed loops"),
    ("bench", "time per control tick, part by part, per QP backend and for the C controller"),
    ("identify", "estimate c and mu_p (with 95 % intervals) from a trajectory CSV or probe pushes: a [model] TOML"),
    ("pusht", "gym-pusht's Push-T from state: the face planner and FOM over seeded episodes (needs [pusht])"),
    ("build", "compile the model library (and --controller, --blocked-miqp: the C controllers) ahead of time"),
    ("control.ccontroller", "the generated C controller's tick against the Python one"),
)


def usage() -> str:
    width = max(len(n) for n, _ in COMMANDS)
    lines = ["pushslider_cg: pusher-slider Family-of-Modes MPC.  Commands:", ""]
    lines += [f"  python -m pushslider_cg.{n:<{width}}  {what}" for n, what in COMMANDS]
    lines += ["", "Each takes --help.  The Python API: docs/api.md (import pushslider_cg)."]
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv and argv[0] not in ("-h", "--help"):
        names = [n for n, _ in COMMANDS]
        if argv[0] in names:  # python -m pushslider_cg run ... runs the command
            import importlib

            return importlib.import_module(f"pushslider_cg.{argv[0]}").main(argv[1:])
        from .user_input import did_you_mean

        print(f"error: unknown command {argv[0]!r}{did_you_mean(argv[0], names)}; commands: {', '.join(names)}",
              file=sys.stderr)
        return 2
    print(usage())
    return 0


if __name__ == "__main__":
    sys.exit(main())
