"""``python -m pushslider_cg.bench_c``: the generated C Family-of-Modes tick against the Python tick, on the
same ticks of the same closed-loop runs (median, p95, p99 in ms, the speed-up, and the largest input
difference)."""
from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from .dynamics.params import MPCSettings, SliderParams
from .embedded.ccontroller import CFOMController


def closed_loop_ticks(scenario_name: str, slider: SliderParams | None = None, settings: MPCSettings | None = None,
                      controller=None):
    """(settings, ticks [(x0, Xs, Us)], summary) of a closed-loop run of a scenario with the
    Python FOMController (or `controller`), recording exactly what the controller was given."""
    from .simulation import plant, scenarios, simulate
    from .mpc.fom import FOMController

    slider = slider or SliderParams()
    sc = scenarios.paper_experiment(scenario_name)
    settings = settings or (MPCSettings(v_t_max=0.3) if scenario_name == "targets" else MPCSettings())
    rec = simulate.RecordingController(controller or FOMController(slider, settings))
    log = simulate.run_closed_loop(sc, rec, plant.Plant(slider))
    summary = simulate.summarize(log, sc, "fom", settings.solver)
    return settings, rec.calls, summary


def python_tick_times(ticks, slider, settings, repeats: int = 3) -> np.ndarray:
    """FOMController.control timed per tick (perf_counter), each replay from a fresh controller."""
    from .mpc.fom import FOMController

    out = np.zeros((repeats, len(ticks)))
    for r in range(repeats):
        ctrl = FOMController(slider, settings)
        for k, (x0, Xs, Us) in enumerate(ticks):
            t0 = time.perf_counter()
            ctrl.control(x0, Xs, Us)
            out[r, k] = time.perf_counter() - t0
    return out


def stats_ms(t: np.ndarray) -> dict:
    ms = np.asarray(t).ravel() * 1e3
    return {"median": float(np.median(ms)), "p95": float(np.percentile(ms, 95)), "p99": float(np.percentile(ms, 99)),
            "max": float(ms.max()), "samples": int(ms.size)}


def benchmark(scenarios=("line", "targets"), c_repeats: int = 10, py_repeats: int = 3, threads=(1, 2)) -> dict:
    """C tick (per thread count) vs Python tick (median, p95, p99, ms) on the ticks of each
    scenario's Python run; du0: max |u_0(C) - u_0(Python)| over the ticks (m/s)."""
    out = {}
    slider = SliderParams()
    for name in scenarios:
        settings, ticks, _ = closed_loop_ticks(name, slider)
        py_t = python_tick_times(ticks, slider, settings, py_repeats)
        from .mpc.fom import FOMController

        py = FOMController(slider, settings)
        u_py = np.array([py.control(*tk).u for tk in ticks])
        c_rows = {}
        for nt in threads:
            with CFOMController(slider, settings, n_threads=nt) as c:
                c_t = c.time_ticks(ticks, c_repeats)
                du = float(np.abs(c.replay(ticks)["u"] - u_py).max())
            c_rows[nt] = {**stats_ms(c_t), "du0": du}
        out[name] = {"ticks": len(ticks), "c_ms": c_rows, "python_ms": stats_ms(py_t)}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="C Family-of-Modes tick vs the Python tick, same ticks, same run")
    ap.add_argument("--scenario", action="append", choices=["line", "targets"], help="default: both")
    ap.add_argument("--c-repeats", type=int, default=10)
    ap.add_argument("--py-repeats", type=int, default=3)
    ap.add_argument("--threads", default="1,2", help="comma-separated n_threads of the C controller (default 1,2)")
    args = ap.parse_args(argv)
    from .user_input import check_option

    try:
        check_option("--c-repeats", args.c_repeats, 1)
        check_option("--py-repeats", args.py_repeats, 1)
        try:
            threads = tuple(int(v) for v in args.threads.split(",") if v.strip())
        except ValueError:
            raise ValueError(f"--threads expects comma-separated integers, got {args.threads!r}") from None
        if not threads:
            raise ValueError(f"--threads names no thread count, got {args.threads!r}")
        for nt in threads:
            check_option("--threads", nt, 1)
        from .dynamics import native

        native.check_cache()  # an unsafe build folder: one line, exit 2, nothing loaded
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    res = benchmark(tuple(args.scenario or ("line", "targets")), args.c_repeats, args.py_repeats, threads)
    print(f"{'scenario':10} {'ticks':>6} {'what':>10} {'median':>9} {'p95':>9} {'p99':>9} {'speed-up':>9} "
          f"{'du0 m/s':>9}  (ms)")
    for name, r in res.items():
        p = r["python_ms"]
        print(f"{name:10} {r['ticks']:6d} {'Python':>10} {p['median']:9.3f} {p['p95']:9.3f} {p['p99']:9.3f}")
        for nt, c in r["c_ms"].items():
            print(f"{name:10} {r['ticks']:6d} {f'C {nt}t':>10} {c['median']:9.3f} {c['p95']:9.3f} {c['p99']:9.3f} "
                  f"{p['median'] / c['median']:8.1f}x {c['du0']:9.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
