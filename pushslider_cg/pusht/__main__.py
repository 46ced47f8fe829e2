"""``python -m pushslider_cg.pusht``: the face planner and FOM on gym-pusht's Push-T, from state.

  python -m pushslider_cg.pusht --episodes 100 --seed 0 --out runs/pusht --gif 0,1

Runs reset(seed=i) for i = seed .. seed + episodes - 1, at most 300 steps each (LeRobot's
evaluation), and prints the success rate with its 95 % interval, the mean max coverage, the steps
to success, the controller's time per step and every failure explained.  --out DIR writes
episodes.csv and summary.json (and episode-<seed>.gif for --gif).  Needs gym-pusht:
pip install 'pushslider_cg[pusht]'.
"""
from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

MISSING = "error: gym-pusht is not installed: pip install 'pushslider_cg[pusht]'"


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2 (argparse would print the usage too)
        print(f"error: {message}", file=sys.stderr)
        raise SystemExit(2)


def parse(argv) -> argparse.Namespace:
    ap = _Parser(prog="python -m pushslider_cg.pusht", description=__doc__.split("\n\n")[0],
                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--episodes", type=int, default=100, help="number of episodes (default 100)")
    ap.add_argument("--seed", type=int, default=0, help="first seed (default 0)")
    ap.add_argument("--out", default=None, help="folder for episodes.csv, summary.json and the GIFs")
    ap.add_argument("--gif", default="", help="comma-separated seeds to render as GIFs (needs --out)")
    a = ap.parse_args(argv)
    if not 1 <= a.episodes <= 100_000:
        ap.error(f"--episodes must be an integer in [1, 100000], got {a.episodes}")
    if a.seed < 0:
        ap.error(f"--seed must be >= 0, got {a.seed}")
    try:
        a.gif_seeds = {int(s) for s in a.gif.split(",") if s.strip()}
    except ValueError:
        ap.error(f"--gif takes comma-separated seeds, e.g. 0,3; got {a.gif!r}")
    if a.gif_seeds and a.out is None:
        ap.error("--gif writes into the --out folder: give --out DIR")
    if a.gif_seeds and not _has_pillow():
        ap.error("--gif needs pillow: pip install pillow")
    if a.out is not None and Path(a.out).exists() and not Path(a.out).is_dir():
        ap.error(f"--out {a.out!r} is a file, not a folder")
    return a


def _has_pillow() -> bool:
    try:
        import PIL  # noqa: F401
    except ImportError:
        return False
    return True


def gym_pusht_missing() -> bool:
    try:
        import gym_pusht  # noqa: F401
    except ImportError:
        return True
    return False


def main(argv=None) -> int:
    try:
        args = parse(sys.argv[1:] if argv is None else list(argv))
    except SystemExit as e:
        return int(e.code or 0)
    if gym_pusht_missing():
        print(MISSING, file=sys.stderr)
        return 2
    try:
        return run(args)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


def run(args) -> int:
    from .controller import PushTController
    from .episode import make_env, run_episode, summarize

    env, ctrl = make_env(), PushTController()
    print(f"Push-T (gym-pusht, state), seeds {args.seed}..{args.seed + args.episodes - 1}, "
          f"at most 300 steps: face planner + FOM, mu_p = 0")
    episodes = []
    for seed in range(args.seed, args.seed + args.episodes):
        ep = run_episode(env, ctrl, seed, record=seed in args.gif_seeds)
        episodes.append(ep)
        print(f"  seed {seed:4d}  {'success' if ep.success else 'FAILED '}  steps {ep.steps:3d}  "
              f"max coverage {ep.max_coverage:.3f}  faces {'-'.join(map(str, ep.faces))}", flush=True)
        if args.out and ep.frames:
            _write_gif(Path(args.out) / f"episode-{seed}.gif", ep.frames)
            ep.frames = []
    s = summarize(episodes)
    print(report(s))
    if args.out:
        write_outputs(Path(args.out), episodes, s)
        print(f"  wrote episodes.csv, summary.json to {args.out}")
    return 0


def report(s: dict) -> str:
    lo, hi = s["interval"]
    st, tt = s["steps_to_success"], s["step_time_s"]
    lines = [f"  success        {s['successes']} / {s['episodes']} = {100 * s['success_rate']:.1f} % "
             f"(95 % Wilson interval {100 * lo:.1f} - {100 * hi:.1f} %)",
             f"  max coverage   mean {s['mean_max_coverage']:.3f}"]
    if st["n"]:
        lines.append(f"  steps to success  median {st['median']:.0f}, p90 {st['p90']:.0f}, max {st['max']} (of 300)")
    lines.append(f"  controller     {1e3 * tt['mean']:.1f} ms per env step (p99 {1e3 * tt['p99']:.1f} ms, "
                 f"max {1e3 * tt['max']:.0f} ms: replans)")
    for f in s["failures"]:
        lines.append(f"  failed seed {f['seed']}: {f['why']}")
    return "\n".join(lines)


def write_outputs(out: Path, episodes: list, summary: dict) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "episodes.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["seed", "success", "max_coverage", "steps", "why_failed"])
        for e in episodes:
            w.writerow([e.seed, int(e.success), f"{e.max_coverage:.4f}", e.steps, e.why_failed])
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")


def _write_gif(path: Path, frames: list) -> None:
    """The env's own rendering (goal in green, block, agent, the action's cross) with the plan
    drawn over it (``render.overlay``: the block's route, the agent's moves, the active face, a
    caption), 10 frames a second."""
    from PIL import Image  # pillow (checked by parse)

    path.parent.mkdir(parents=True, exist_ok=True)
    images = [f if isinstance(f, Image.Image) else Image.fromarray(f) for f in frames]
    images[0].save(path, save_all=True, append_images=images[1:], duration=100, loop=0)


if __name__ == "__main__":
    sys.exit(main())
