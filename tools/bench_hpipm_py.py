"""The Python FOM tick with HPIPM against the same tick with OSQP, on the recorded closed loops.

    python tools/bench_hpipm_py.py                 # timing: line and targets, 3 replays
    python tools/bench_hpipm_py.py --accuracy      # the accuracy rule's figures (hpipm_backend)
    python tools/bench_hpipm_py.py --accuracy --mode speed_abs --iter-max 15

The ticks are those of the paper's line and targets runs (bench.replay_states: FOM with OSQP
in closed loop).  Timing: one controller per solver, fed the same ticks in order (so OSQP
warm-starts as in closed loop); the two ticks of each replayed state run back to back, their
order alternating, so both see the same load; medians, p95 and the ratio of each pair.  Printed,
never asserted: the machine is shared.  Accuracy: every family's QP of every tick against
Clarabel at 1e-10 (both in characteristic units): the worst relative cost, the worst |u_0|
difference, HPIPM's iterations, and the ticks where HPIPM's and OSQP's controllers pick the same
family.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from pushslider_cg.bench import replay_states
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.embedded import hpipm_qp
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.mpc.qp import NU, NX
from pushslider_cg.mpc.solvers import make_solver
from pushslider_cg.mpc.solvers.hpipm_backend import DEFAULTS, solver_for
from pushslider_cg.mpc.solvers.scaled import ScaledSolver

SCENARIOS = ("line", "targets")


def timing(states: dict, makers: dict, reps: int) -> None:
    names = list(makers)
    print(f"{'scenario':8} {'solver':18} {'median us':>10} {'p95 us':>10}  (ticks x replays)")
    for sc, calls in states.items():
        ctrls = {n: make() for n, make in makers.items()}
        for c in ctrls.values():  # the first tick sets every solver up: not timed
            c.control(*calls[0])
        times = {n: [] for n in names}
        for rep in range(reps):
            for i, (x0, Xs, Us) in enumerate(calls):
                order = names if (i + rep) % 2 == 0 else names[::-1]
                for n in order:
                    t0 = time.perf_counter()
                    ctrls[n].control(x0, Xs, Us)
                    times[n].append(time.perf_counter() - t0)
        t = {n: 1e6 * np.array(v) for n, v in times.items()}
        for n in names:
            print(f"{sc:8} {n:18} {np.median(t[n]):10.0f} {np.percentile(t[n], 95):10.0f}  ({len(calls)} x {reps})")
        base = names[-1]
        for n in names[:-1]:
            pair = t[n] / t[base]
            print(f"{sc:8} {n + ' / ' + base:18} median of ratios {np.median(pair):.3f}, ratio of medians "
                  f"{np.median(t[n]) / np.median(t[base]):.3f}, "
                  f"of p95 {np.percentile(t[n], 95) / np.percentile(t[base], 95):.3f}")


def parts(states: dict, makers: dict) -> None:
    """Per QP: each backend's update (with ScaledSolver's products) and solve, interleaved."""
    names = list(makers)
    for sc, calls in states.items():
        ctrls = {n: make() for n, make in makers.items()}
        rec = {(n, p): [] for n in names for p in ("update", "solve")}
        for i, (x0, Xs, Us) in enumerate(calls):
            for c in ctrls.values():
                c.prepare(x0, Xs, Us)
            possible = ctrls[names[0]].first_step_feasible()
            for k, ok in zip(ctrls[names[0]].families, possible):
                if not ok:
                    continue
                for n in (names if i % 2 == 0 else names[::-1]):
                    c = ctrls[n]
                    t, solver = c.templates[k], c.solvers[k]
                    if k not in c._set_up:  # the first solve sets up: not timed
                        c.solve_family(k)
                        continue
                    t0 = time.perf_counter()
                    solver.update(t.Ax, t.l, t.u)
                    t1 = time.perf_counter()
                    solver.solve()
                    t2 = time.perf_counter()
                    rec[n, "update"].append(t1 - t0)
                    rec[n, "solve"].append(t2 - t1)
        for (n, p), v in rec.items():
            v = 1e6 * np.array(v)
            print(f"{sc:8} {n:18} per QP {p:6} median {np.median(v):6.0f} us, p95 {np.percentile(v, 95):6.0f} us "
                  f"({v.size} QPs)")


def accuracy(states: dict, settings: MPCSettings, options: dict) -> None:
    hp = FOMController(settings=settings, solver_for=solver_for(hpipm_qp, **options))
    os_ = FOMController(settings=settings)
    cl = {k: ScaledSolver(make_solver("clarabel", tol_gap_abs=1e-10, tol_gap_rel=1e-10, tol_feas=1e-10), t.units())
          for k, t in hp.templates.items()}
    N = settings.N
    for sc, calls in states.items():
        worst, du, same, iters, failed, qps = 0.0, 0.0, 0, [], 0, 0
        for x0, Xs, Us in calls:
            a, b = hp.control(x0, Xs, Us), os_.control(x0, Xs, Us)
            same += a.family == b.family
            for name, t in hp.templates.items():
                if a.statuses[name].startswith("primal infeasible (first step"):
                    continue
                cl[name].setup(t.P, t.q, t.A(), t.l, t.u)
                ref = cl[name].solve()
                if not ref.ok:
                    continue
                qps += 1
                r = hp.solve_family(name)  # the same QP again (no warm start: the same answer)
                if not r.ok:
                    failed += 1
                    continue
                worst = max(worst, abs(r.cost - ref.cost) / max(abs(ref.cost), 1e-12))
                du = max(du, float(np.abs(r.z[NX * N:NX * N + NU] - ref.z[NX * N:NX * N + NU]).max()))
                iters.append(r.iterations)
        print(f"{sc:8} {options}: {qps} QPs, {failed} not solved, worst relative cost {worst:.2e}, "
              f"worst |du_0| {du:.2e} m/s, iterations median {np.median(iters):.0f} max {max(iters)}, "
              f"same family as OSQP on {same} / {len(calls)} ticks")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=3, help="replays of the recorded ticks")
    ap.add_argument("--accuracy", action="store_true", help="the accuracy rule's figures instead of timing")
    ap.add_argument("--mode", default=DEFAULTS["mode"], choices=list(hpipm_qp.MODES), help="HPIPM's mode")
    ap.add_argument("--iter-max", type=int, default=DEFAULTS["iter_max"], help="HPIPM's iteration limit")
    ap.add_argument("--tol", type=float, default=DEFAULTS["tol"], help="HPIPM's four tolerances")
    ap.add_argument("--blocks", type=int, default=DEFAULTS["n_blocks"],
                    help="partial condensing into this many stages (also measured: none)")
    args = ap.parse_args(argv)
    base = MPCSettings()
    states = {sc: replay_states(sc, base) for sc in SCENARIOS}
    options = dict(mode=args.mode, iter_max=args.iter_max, tol=args.tol)
    if args.accuracy:
        for blocks in (args.blocks, 0):
            accuracy(states, base, {**options, "n_blocks": blocks})
        return 0

    def hpipm(blocks):
        return lambda: FOMController(settings=base, solver_for=solver_for(hpipm_qp, n_blocks=blocks, **options))

    makers = {"hpipm": hpipm(args.blocks), "hpipm (no cond.)": hpipm(0),
              "osqp": lambda: FOMController(settings=base)}
    timing(states, makers, args.reps)
    parts(states, makers)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
