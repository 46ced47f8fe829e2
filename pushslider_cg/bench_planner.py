"""``python -m pushslider_cg.bench_planner``: how long the reference planner takes.

Plans random goal sets (the sweep's: 3 goals in reach, turns up to +-150 deg; poses with
random headings) from the start, as before a run, and again from states part-way along
each plan with the goals still ahead, as a replan inside a control tick does.  With
``--heading-samples`` the search at point goals is coarser or finer (default 36).  Prints the
median, p95 and max of each, in milliseconds, beside the control period; ``--json`` writes
them.  Warm: the compiled model is loaded before timing.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from .dynamics.params import MPCSettings, SliderParams
from .planning.planner import PlannerSettings, plan_path


def _goal_sets(rng, n_sets: int, poses: bool) -> list:
    from .sweeps.design import random_targets  # the sweep's goal sets

    out = []
    for _ in range(n_sets):
        pts = random_targets(rng, 3)
        out.append([[x, y, float(rng.uniform(-180, 180))] for x, y in pts] if poses else pts)
    return out


def measure(n_sets: int = 100, seed: int = 0, mpc: MPCSettings | None = None,
            settings: PlannerSettings | None = None) -> dict:
    """Planning times (s) per kind: initial (from the start) and replan (from mid-plan)."""
    mpc = mpc or MPCSettings(v_t_max=0.3)
    slider = SliderParams()
    rng = np.random.default_rng(seed)
    plan_path([0, 0, 0, 0], [[0.2, 0.0]], slider, mpc)  # warm-up: loads the compiled model
    out = {}
    for kind in ("targets", "poses"):
        first, again = [], []
        for goals in _goal_sets(rng, n_sets, kind == "poses"):
            t0 = time.perf_counter()
            plan = plan_path([0, 0, 0, 0], goals, slider, mpc, settings)
            first.append(time.perf_counter() - t0)
            # a replan from a perturbed state part-way to the first goal, all goals still ahead
            tau = rng.uniform(0.2, 0.9) * plan.goal_times[0]
            x = plan.state_at([tau])[:, 0] + np.array([0.0, rng.uniform(-0.03, 0.03), rng.uniform(-0.8, 0.8),
                                                      rng.uniform(-0.01, 0.01)])
            t0 = time.perf_counter()
            plan_path(x, goals, slider, mpc, settings)
            again.append(time.perf_counter() - t0)
        out[kind] = {"initial": first, "replan": again}
    return out


def _stats_ms(v) -> dict:
    a = np.asarray(v) * 1e3
    return {"median_ms": float(np.median(a)), "p95_ms": float(np.percentile(a, 95)), "max_ms": float(a.max()),
            "n": int(a.size)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pushslider_cg.bench_planner", description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--sets", type=int, default=100, help="random goal sets per kind")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--heading-samples", type=int, default=PlannerSettings().heading_samples,
                    help="candidate headings at each point goal")
    ap.add_argument("--json", type=Path, default=None, help="write the figures here")
    a = ap.parse_args(argv)
    if a.sets < 1 or a.seed < 0:
        print(f"error: --sets must be >= 1, got {a.sets}" if a.sets < 1 else f"error: --seed must be >= 0, got {a.seed}",
              file=sys.stderr)
        return 2
    if a.json is not None:
        from .user_input import check_output_file

        try:
            check_output_file(a.json, "--json")
        except ValueError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    mpc = MPCSettings(v_t_max=0.3)
    try:
        settings = PlannerSettings(heading_samples=a.heading_samples)
    except ValueError as e:
        print(f"error: --heading-samples: {e}", file=sys.stderr)
        return 2
    res = measure(a.sets, a.seed, mpc, settings)
    table = {k: {w: _stats_ms(v) for w, v in d.items()} for k, d in res.items()}
    print(f"reference planner, 3 goals per set, {a.sets} sets per kind, warm (period h = {mpc.h * 1e3:.0f} ms)")
    print(f"  {'goals':<8} {'plan':<8} {'median':>8} {'p95':>8} {'max':>8}  ms")
    for k, d in table.items():
        for w, st in d.items():
            print(f"  {k:<8} {w:<8} {st['median_ms']:8.2f} {st['p95_ms']:8.2f} {st['max_ms']:8.2f}")
    if a.json is not None:
        a.json.write_text(json.dumps({"period_ms": mpc.h * 1e3, "planning": table}, indent=2) + "\n")
        print(f"  wrote {a.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
