"""Episodes of gym-pusht driven by ``PushTController``, and their statistics.

LeRobot's evaluation rule: ``reset(seed=i)``, at most 300 steps, success when the env reports it
(coverage > 95 %).  A failure is explained from what the controller did: the faces it pushed,
its replans and their reasons, and where the block ended.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..sweeps.aggregate import wilson
from . import adapter as ad

ENV_ID = "gym_pusht/PushT-v0"
MAX_STEPS = 300  # LeRobot's evaluation (and the env's own TimeLimit)


def make_env(render: bool = False):
    """The env (gym-pusht imported here: ImportError when it is missing)."""
    import gymnasium as gym
    import gym_pusht  # noqa: F401  (registers the env)

    return gym.make(ENV_ID, obs_type="state", render_mode="rgb_array", max_episode_steps=MAX_STEPS)


@dataclass
class Episode:
    """One episode: seed, success, the max coverage, the steps taken (to success, or all of
    them), the controller's time per step (s), the faces it pushed (from 1), its replans
    [(step, why)], the block's final error (mm, deg), why it failed ("" on success), and the
    frames when asked for."""

    seed: int
    success: bool
    max_coverage: float
    steps: int
    step_times_s: list
    faces: list
    replans: list
    final_error: tuple
    why_failed: str = ""
    frames: list = field(default_factory=list, repr=False)


def run_episode(env, controller, seed: int, max_steps: int = MAX_STEPS, record: bool = False) -> Episode:
    """One episode; ``record``: its frames, each the env's rendering of the state the controller
    acted on with the plan it acted with drawn over it (``render.overlay``), and a last frame."""
    obs, _ = env.reset(seed=seed)
    controller.reset()
    frames = []
    best, times, success, steps = 0.0, [], False, 0
    for steps in range(1, max_steps + 1):
        action = controller.act(obs)
        times.append(controller.info.time_s)
        if record:
            frames.append(_frame(env, controller, obs, seed, steps - 1))
        obs, _, terminated, truncated, info = env.step(action)
        best = max(best, float(info["coverage"]))
        if terminated or info.get("is_success"):
            success = True
            break
        if truncated:
            break
    if record:
        frames.append(_frame(env, controller, obs, seed, steps))
    x, g = ad.block_state(obs), controller.goal
    err = (1e3 * math.hypot(*(x[:2] - g[:2])), math.degrees(abs(math.remainder(x[2] - g[2], 2 * math.pi))))
    ep = Episode(seed, success, best, steps, times, list(controller.faces_used), list(controller.replans), err,
                 frames=frames)
    ep.why_failed = "" if success else why_failed(ep, controller)
    return ep


def _frame(env, controller, obs, seed: int, step: int):
    from .render import frame_for_gif, overlay

    cov = ad.coverage(ad.block_state(obs), controller.goal, controller.shape)
    return frame_for_gif(overlay(env.render(), controller.plan_view(obs), seed, step, cov))


def why_failed(ep: Episode, controller) -> str:
    """What went wrong, in one line: where the block ended, the faces, the replans."""
    faces = "-".join(map(str, ep.faces)) or "none"
    ended = [why for _, why in ep.replans if why.startswith("route ended")]
    if controller.schedule is None:
        head = "no route found"
    elif ended:
        head = f"{ep.steps} steps used; the route ended short of the goal {len(ended)} time(s) (first: {ended[0][12:]})"
    else:
        head = f"{ep.steps} steps used before the route's end"
    v = getattr(controller, "route_violation_m", 0.0)
    if controller.schedule is not None and v > 0.0:
        head += (f" (no route found keeps the block inside the walls and the agent within its action's reach: "
                 f"the one kept misses by {1e3 * v:.1f} mm)")
    reasons = sorted({why.split(" (")[0] if "off the nominal" not in why else "off the nominal"
                      for _, why in ep.replans if not why.startswith(("first plan", "route ended"))})
    fin = getattr(controller, "finisher", None)
    nudges = (f"; nudged on faces {'-'.join(str(f) for f, _ in fin.nudges)}" if fin is not None and fin.nudges
              else "")
    return (f"{head}; ended {ep.final_error[0]:.1f} mm, {ep.final_error[1]:.1f} deg from the goal "
            f"(max coverage {ep.max_coverage:.3f}); faces {faces}; {len(ep.replans)} plans"
            + (f" (replanned: {', '.join(reasons)})" if reasons else "") + nudges)


def summarize(episodes: list) -> dict:
    """summary.json's content: the success rate with its 95 % Wilson interval, the mean max
    coverage, steps to success (median, p90) and the controller's time per step."""
    n = len(episodes)
    k = sum(e.success for e in episodes)
    to_success = [e.steps for e in episodes if e.success]
    times = np.array([t for e in episodes for t in e.step_times_s], float)
    pct = lambda v, q: float(np.percentile(v, q)) if len(v) else None  # noqa: E731
    return {
        "env": ENV_ID, "episodes": n, "seeds": [episodes[0].seed, episodes[-1].seed] if n else [],
        "successes": k, "success_rate": k / n if n else None, "interval": wilson(k, n),
        "mean_max_coverage": float(np.mean([e.max_coverage for e in episodes])) if n else None,
        "steps_to_success": {"n": len(to_success), "median": pct(to_success, 50), "p90": pct(to_success, 90),
                             "max": max(to_success) if to_success else None},
        "step_time_s": {"mean": float(times.mean()) if times.size else None, "p50": pct(times, 50),
                        "p99": pct(times, 99), "max": float(times.max()) if times.size else None},
        "failures": [{"seed": e.seed, "why": e.why_failed} for e in episodes if not e.success],
    }
