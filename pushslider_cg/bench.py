"""``python -m pushslider_cg.bench``: solve time per control tick, part by part.

Replays the measured states and nominals of closed-loop runs of the paper's
scenarios and times, separately and together, the generated linearisation, the
QP data update, each family's solve and the whole tick, per solver; plus a
reference tick computed the straightforward way (plain ``casadi.Function``
calls, QPs set up from scratch every tick) in the same run.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

from .mpc.adaptation import AdaptiveController
from .mpc.fom import FOMController
from .dynamics.params import MPCSettings, SliderParams
from .simulation.plant import Plant
from .simulation.scenarios import make_scenario, paper_experiment
from .simulation.simulate import RecordingController, run_closed_loop

PARTS = ("linearize", "update", "solve", "tick", "learn")


def replay_states(scenario: str, settings: MPCSettings) -> list:
    rec = RecordingController(FOMController(settings=settings))
    run_closed_loop(paper_experiment(scenario), rec, Plant())  # the paper's runs, as the README table
    return rec.calls


def stats_us(samples_s) -> dict:
    a = np.asarray(samples_s, float) * 1e6
    return {"median_us": float(np.median(a)), "p95_us": float(np.percentile(a, 95)),
            "p99_us": float(np.percentile(a, 99)), "max_us": float(a.max()), "n": int(a.size)}


def machine() -> dict:
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return {"cpu": cpu, "cores": os.cpu_count(), "load_1_5_15": [round(v, 2) for v in load],
            "python": platform.python_version()}


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def bench_fom(name: str, make_ctrl, states, reps: int, warmup: int) -> tuple[list, list]:
    """Time linearize / update / per-family solve, and separately the whole tick.

    Two passes over the replayed ticks, each with a fresh controller, so that every
    solve is warm-started from the previous tick (as in closed loop), never from a
    second solve of the same data.
    """
    ctrl = make_ctrl()
    rec = {p: [] for p in PARTS}
    rec.update({f"solve:{k}": [] for k in ctrl.families})
    iters = []
    for rep in range(reps):  # pass 1: the parts
        for i, (x0, Xs, Us) in enumerate(states):
            keep = rep > 0 or i >= warmup
            dt_lin, _ = _timed(lambda: ctrl.data.fill(x0, Xs, Us))
            # the QP data update, with the first-step check that decides which families are solved
            dt_upd, possible = _timed(lambda: (ctrl._group.update(ctrl.data), ctrl.first_step_feasible())[1])
            per = {}
            for k, ok in zip(ctrl.families, possible):
                if not ok:  # infeasible first step: not solved (FOMController.control)
                    per[k] = 0.0
                    continue
                per[k], r = _timed(lambda k=k: ctrl.solve_family(k))
                if keep:
                    iters.append(r.iterations)
            if keep:
                rec["linearize"].append(dt_lin)
                rec["update"].append(dt_upd)
                rec["solve"].append(sum(per.values()))
                for k, v in per.items():
                    rec[f"solve:{k}"].append(v)
    ctrl, u0 = make_ctrl(), []
    for rep in range(reps):  # pass 2: the whole tick, as the closed loop calls it
        for i, (x0, Xs, Us) in enumerate(states):
            dt, res = _timed(lambda: ctrl.control(x0, Xs, Us))
            # an adapting controller learns from the period after its input is out (adaptation.py)
            dt_learn = _timed(ctrl.learn)[0] if hasattr(ctrl, "learn") else None
            if rep > 0 or i >= warmup:
                rec["tick"].append(dt)
                if dt_learn is not None:
                    rec["learn"].append(dt_learn)
            if rep == reps - 1:
                u0.append(res.u)
    rows = [{"name": name, "part": p, **stats_us(v)} for p, v in rec.items() if v]
    for r in rows:
        if r["part"] == "solve":
            r["iterations_median"] = float(np.median(iters))
    return rows, u0


def paired_ticks(make_plain, make_adapt, states, reps: int, warmup: int) -> dict:
    """The adapting controller's tick against the plain one's on the same replayed ticks, the two
    interleaved tick by tick (which runs first alternates), so that the machine's drifts hit both:
    the medians' ratio and the per-tick ratios' median.  The adapting one learns after each tick,
    untimed (its ``learn`` row in ``bench_fom`` times that)."""
    plain, adapt = make_plain(), make_adapt()
    tp, ta = [], []
    for rep in range(reps):
        for i, (x0, Xs, Us) in enumerate(states):
            order = ((plain, tp), (adapt, ta)) if (i + rep) % 2 == 0 else ((adapt, ta), (plain, tp))
            for ctrl, rec in order:
                dt = _timed(lambda ctrl=ctrl: ctrl.control(x0, Xs, Us))[0]
                if rep > 0 or i >= warmup:
                    rec.append(dt)
            adapt.learn()
    tp, ta = np.array(tp), np.array(ta)
    return {"a": "fom-osqp-adapt", "b": "fom-osqp", "ticks": int(tp.size),
            "median_ratio": float(np.median(ta) / np.median(tp)), "p95_ratio": float(np.percentile(ta, 95) / np.percentile(tp, 95)),
            "per_tick_ratio_p50": float(np.median(ta / tp)), "median_diff_us": float(np.median(ta - tp) * 1e6)}


def reference_tick(slider: SliderParams, settings: MPCSettings):
    """The straightforward tick: plain casadi.Function calls, QPs set up from scratch."""
    from .dynamics import model
    from .mpc.qp import HorizonData, QPTemplate
    from .mpc.families import paper_families
    from .mpc.fom import family_solver

    sx = model.functions()["pscg_linearize"].map("ref", "serial", settings.N, [2, 3], [])
    data = HorizonData(slider, settings)  # only its buffer layout is used
    s, eps = slider.vector(), settings.epsilon

    def tick(x0, Xs, Us):
        X = np.column_stack([x0, Xs[:, 1:settings.N]])
        outs = sx(X, Us, s, eps)  # numpy -> DM -> numpy, as a plain call does
        for key, o in zip("ABFEDG", outs):
            data.block(key)[:] = np.asarray(o).ravel(order="F")
        data.block("xbar0")[:] = x0 - Xs[:, 0]
        data.block("dxs")[:] = (Xs[:, 1:] - Xs[:, :-1]).ravel(order="F")
        data.block("us")[:] = Us.ravel(order="F")
        data.block("pys")[:] = Xs[3, 1:]
        best = None
        for name, sched in paper_families(settings.N).items():
            t = QPTemplate(sched, settings, data)  # pattern built from scratch
            t.update(data)
            solver = family_solver(settings, t)  # the same solver settings and units as the tick
            solver.setup(t.P, t.q, t.A(), t.l, t.u)
            r = solver.solve()
            if r.ok and (best is None or r.cost < best[1]):
                best = (name, r.cost, Us[:, 0] + r.z[4 * settings.N:4 * settings.N + 2])
        return best

    return tick


def call_overhead(N: int, calls: int = 2000) -> list:
    """One horizon linearisation (N steps, all modes) through each calling path."""
    from .dynamics import model, native

    slider = SliderParams().vector()
    X = np.zeros((4, N))
    X[0] = 0.05 * 0.03 * np.arange(N)
    U = np.tile([[0.05], [0.0]], (1, N))
    nm = native.load()
    ext = nm.linearize_horizon(N)
    sx = model.functions()["pscg_linearize"].map("sx", "serial", N, [2, 3], [])
    buf = native.Buffered(ext)
    buf.arg_mat[0][:], buf.arg_mat[1][:], buf.args[2][:], buf.args[3][0] = X, U, slider, 0.005
    paths = {
        "compiled, FunctionBuffer": buf,
        "compiled, numpy call": lambda: ext(X, U, slider, 0.005),
        "casadi.Function (SX), numpy call": lambda: sx(X, U, slider, 0.005),
    }
    rows = []
    for label, fn in paths.items():
        n = calls if "Buffer" in label else calls // 10
        for _ in range(20):
            fn()
        samples = []
        for _ in range(n):
            t0 = time.perf_counter()
            fn()
            samples.append(time.perf_counter() - t0)
        rows.append({"name": f"linearize N={N}: {label}", "part": "linearize", "scenario": "-", **stats_us(samples)})
    return rows


def _bench_miqp(slider, settings, states, n_ticks: int, scenario, progress) -> list:
    """The MIQP controller at its defaults: ``miqp-bnb`` (branch and bound, every replayed
    tick in order, as in closed loop), ``miqp-c-2t`` (the blocked MIQP as a C tick, 2
    threads, when the C controller builds; checked against miqp-bnb's optimum on every
    tick) and ``miqp-bonmin`` (Bonmin B-BB, n_ticks evenly sampled ticks)."""
    from . import miqp

    c_run = _run_miqp_c(slider, settings, states, scenario, progress)  # first: see _run_miqp_c
    optima = []
    rows = _bench_miqp_bnb(slider, settings, states, scenario, progress, optima)
    if c_run is not None:
        rows.append(_miqp_c_row(c_run, optima, settings, scenario))
    if not miqp.bonmin_available():
        progress(f"[{scenario}] miqp-bonmin skipped: CasADi has no Bonmin plugin")
        return rows
    return rows + _bench_miqp_bonmin(slider, settings, states, n_ticks, scenario, progress)


def _bench_miqp_bnb(slider, settings, states, scenario, progress, optima=None) -> list:
    """optima: a list to receive each tick's (cost, schedule label) of the bnb answer."""
    from . import miqp
    from .mpc.families import schedule_label

    ctrl = miqp.MIQPController(slider=slider, settings=settings, miqp=miqp.MIQPSettings(solver="bnb"))
    progress(f"[{scenario}] timing miqp-bnb on {len(states)} ticks ...")
    times, qps = [], []
    for x0, Xs, Us in states:
        dt, _ = _timed(lambda: ctrl.control(x0, Xs, Us))
        times.append(dt)
        qps.append(ctrl.last_bnb.nodes)
        if optima is not None:
            b = ctrl.last_bnb
            optima.append((b.cost, schedule_label(b.schedule) if b.ok else None))
    return [{"name": "miqp-bnb", "part": "tick", "scenario": scenario, **stats_us(times),
             "period_multiple": float(np.median(times)) / settings.h, "miqp_proven": ctrl.miqp_proven,
             "miqp_limited": ctrl.miqp_limited, "qp_solves_median": float(np.median(qps)),
             "qp_solves_max": int(max(qps))}]


def _run_miqp_c(slider, settings, states, scenario, progress, repeats: int = 3):
    """``miqp-c-2t``: ccontroller.blocked_miqp_controller (every schedule of the MIQP's
    blocks as the C controller's families, 2 threads), timed in C over `repeats` replays of
    every tick; (replay results, family names, times) or None when it does not build.
    Timed before the Python MIQP runs: right after 200 bnb ticks the C tick's median was
    3.8 ms against 2.4 ms before them and 2 s later, and 2.3 ms right after them with
    OPENBLAS_NUM_THREADS=1 (most likely the Python process's BLAS threads, spinning a while
    after their last call, compete with the C tick's second thread on 2 cores)."""
    from .embedded import ccontroller
    from .dynamics import native

    progress(f"[{scenario}] timing miqp-c-2t on {len(states)} ticks (builds the controller in "
             f"{native.build_dir()}/controller-*/ if needed) ...")
    try:
        c = ccontroller.blocked_miqp_controller(slider, settings, n_threads=2)
    except Exception as e:  # noqa: BLE001 - no compiler, or a horizon the C build does not cover
        progress(f"[{scenario}] miqp-c-2t skipped: C controller unavailable: {e}")
        return None
    with c:
        rep = c.replay(states)
        t = c.time_ticks(states, repeats)
    return rep, list(c.families), t


def _miqp_c_row(c_run, optima, settings, scenario) -> dict:
    """The miqp-c-2t row: times, and agreement with the bnb optimum (optima: (cost, schedule
    label) per tick): the share of ticks with the same schedule and the relative cost
    difference (J_C - J_bnb) / J_bnb (negative: the C answer is below the proven optimum,
    i.e. within the QP tolerances of a near-tie)."""
    from .embedded import ccontroller

    rep, names, t = c_run
    fam = [names[f] if f >= 0 else None for f in rep["family"]]
    J = np.array([rep["cost"][i, f] if f >= 0 else np.nan for i, f in enumerate(rep["family"])])
    J_opt = np.array([o[0] for o in optima])
    same = np.array([a == o[1] for a, o in zip(fam, optima)])
    rel = (J - J_opt) / np.maximum(J_opt, 1e-12)
    worst = int(np.nanargmax(np.abs(rel))) if np.isfinite(rel).any() else 0
    return {"name": "miqp-c-2t", "part": "tick", "scenario": scenario, **stats_us(t),
            "period_multiple": float(np.median(t)) / settings.h, "n_threads": 2, "families": len(names),
            "osqp_eps": ccontroller.BLOCKED_MIQP_EPS, "polish_margin": ccontroller.BLOCKED_MIQP_POLISH_MARGIN,
            "same_schedule_share": float(same.mean()), "schedule_mismatches": int((~same).sum()),
            "max_abs_rel_cost_diff": float(np.nanmax(np.abs(rel))), "rel_cost_diff_at_worst": float(rel[worst]),
            "median_abs_rel_cost_diff": float(np.nanmedian(np.abs(rel))), "fallbacks": int((rep["family"] < 0).sum())}


def _bench_miqp_bonmin(slider, settings, states, n_ticks: int, scenario, progress) -> list:
    from . import miqp

    ctrl = miqp.MIQPController(slider=slider, settings=settings, miqp=miqp.MIQPSettings(solver="bonmin"))
    idx = np.linspace(0, len(states) - 1, n_ticks).astype(int)
    progress(f"[{scenario}] timing miqp-bonmin on {len(idx)} sampled ticks (seconds each) ...")
    times = [_timed(lambda i=i: ctrl.control(*states[i]))[0] for i in idx]
    return [{"name": "miqp-bonmin", "part": "tick", "scenario": scenario, **stats_us(times),
             "period_multiple": float(np.median(times)) / settings.h, "miqp_fallbacks": ctrl.miqp_fallbacks}]


def run_benchmark(scenarios, solvers, N: int, reps: int, warmup: int, ref_ticks: int, progress=print,
                  miqp_ticks: int = 8) -> dict:
    slider = SliderParams()
    out = {"machine": machine(), "N": N, "h_s": 0.03, "repetitions": reps, "warmup_ticks": warmup,
           "results": [], "agreement": []}
    progress("timing one horizon linearisation through each calling path ...")
    out["call_overhead"] = call_overhead(N)
    for sc in scenarios:
        settings = MPCSettings(N=N, v_t_max=0.3 if sc == "targets" else 0.1)
        progress(f"[{sc}] recording closed-loop states (FOM, OSQP) ...")
        states = replay_states(sc, settings)
        progress(f"[{sc}] {len(states)} ticks to replay")
        u0s = {}
        for solver in solvers:
            if solver in ("c", "hpipm-c"):  # one interleaved run for both engines
                if solver == next(s for s in solvers if s in ("c", "hpipm-c")):
                    out["results"] += _bench_c(slider, settings, states, reps, warmup, sc, progress,
                                               osqp="c" in solvers, hpipm="hpipm-c" in solvers)
                continue
            if solver == "miqp":
                out["results"] += _bench_miqp(slider, settings, states, miqp_ticks, sc, progress)
                continue
            label, st = _solver_settings(solver, settings)
            progress(f"[{sc}] timing fom-{label} ...")
            r = reps if solver != "clarabel" else 1
            make = (lambda st=st: FOMController(slider, st)) if solver != "osqp-adapt" else (
                lambda st=st: AdaptiveController(FOMController(slider, st)))  # the run's default adaptation
            rows, u0s[label] = bench_fom(f"fom-{label}", make, states, r, warmup)
            for row in rows:
                row["scenario"] = sc
                row["period_multiple"] = row["median_us"] * 1e-6 / settings.h if row["part"] == "tick" else None
            out["results"] += rows
        if "osqp" in solvers and "osqp-adapt" in solvers:
            progress(f"[{sc}] timing fom-osqp-adapt against fom-osqp, tick by tick ...")
            out.setdefault("paired", []).append(
                {"scenario": sc, **paired_ticks(lambda: FOMController(slider, settings),
                                                lambda: AdaptiveController(FOMController(slider, settings)),
                                                states, reps, warmup)})
        progress(f"[{sc}] timing the reference tick on {min(ref_ticks, len(states))} ticks ...")
        ref = reference_tick(slider, settings)
        picks = np.linspace(min(warmup, len(states) - 1), len(states) - 1, min(ref_ticks, len(states))).astype(int)
        sample = [states[i] for i in picks]  # spread over the run, perturbation included
        ref_t = [_timed(lambda s=s: ref(*s))[0] for s in sample]
        out["results"].append({"name": "reference", "part": "tick", "scenario": sc, **stats_us(ref_t),
                               "period_multiple": float(np.median(ref_t)) / settings.h})
        base = "clarabel" if "clarabel" in u0s else next(iter(u0s), None)
        for label, us in u0s.items():
            if label == base:
                continue
            d = np.abs(np.array(us) - np.array(u0s[base])).max(axis=1)
            out["agreement"].append({"scenario": sc, "a": label, "b": base, "max_du0": float(d.max()),
                                     "median_du0": float(np.median(d)), "ticks": int(d.size)})
    out["ratios"] = _ratios(out["results"])
    return out


def _bench_c(slider, settings, states, reps, warmup, scenario, progress, osqp: bool = True,
             hpipm: bool = False) -> list:
    """The whole tick in the generated C controller, timed in C: n_threads 1 and 2 (the
    family QPs solved in parallel by a pthread pool).  osqp (solver "c"): OSQP code
    generation with the
    project's OSQP settings (fom-osqp-c*: eps 1e-5, polish, unit-scaled QP), with OSQP's
    default tolerances (fom-osqp-loose-c*: eps 1e-3, no polish, unit-scaled QP) and with
    all of OSQP's defaults (fom-osqp-raw-c-2t: also OSQP's Ruiz scaling).  hpipm (solver
    "hpipm-c"): the HPIPM engine (fom-hpipm-c*: its default iteration / accuracy rule,
    controller_codegen.hpipm_config()), with the share of ticks whose winning family is
    fom-osqp-c's when both run.  One generated controller per configuration.  The replays of
    the variants are interleaved (one replay of each in turn, each from pscg_fom_init) so
    that load changes hit all alike.  Every row also gives the first-input
    difference to the Python FOMController with the project's settings on the same ticks
    (du0_vs_fom_osqp_*, m/s; both controllers fresh, one pass)."""
    from .embedded import ccontroller
    from .dynamics import native

    loose = _solver_settings("osqp-loose", settings)[1]
    variants = []
    if osqp:
        variants += [("fom-osqp-c", settings, 1, "osqp"), ("fom-osqp-c-2t", settings, 2, "osqp"),
                     ("fom-osqp-loose-c", loose, 1, "osqp"), ("fom-osqp-loose-c-2t", loose, 2, "osqp"),
                     ("fom-osqp-raw-c-2t", _solver_settings("osqp-raw", settings)[1], 2, "osqp")]
    if hpipm:
        variants += [("fom-hpipm-c", settings, 1, "hpipm"), ("fom-hpipm-c-2t", settings, 2, "hpipm")]
    progress(f"[{scenario}] timing {', '.join(v[0] for v in variants)} (the tick in C; builds the controllers in "
             f"{native.build_dir()}/controller*/ if needed) ...")
    ctrls = {}
    try:
        for name, st, nt, qs in variants:
            ctrls[name] = (ccontroller.CFOMController(slider, st, n_threads=nt, qp_solver=qs), st, nt)
    except Exception as e:  # noqa: BLE001 - no compiler, or a horizon the C build does not cover
        progress(f"[{scenario}] C controller unavailable: {e}")
        for c, _, _ in ctrls.values():
            c.close()
        return []
    py = FOMController(slider, settings)
    u_py = np.array([py.control(*s).u for s in states])
    replays = {name: c.replay(states) for name, (c, _, _) in ctrls.items()}
    du0 = {name: np.abs(r["u"] - u_py).max(axis=1) for name, r in replays.items()}
    times = {name: [] for name in ctrls}
    for _ in range(max(reps, 3)):
        for name, (c, _, _) in ctrls.items():
            times[name].append(c.time_ticks(states, 1)[0, warmup:])
    rows = []
    for name, (c, st, nt) in ctrls.items():
        t, du = np.concatenate(times[name]), du0[name]
        c.close()
        row = {"name": name, "part": "tick", "scenario": scenario, **stats_us(t),
               "period_multiple": float(np.median(t)) / settings.h, "n_threads": nt,
               "du0_vs_fom_osqp_max": float(du.max()), "du0_vs_fom_osqp_median": float(np.median(du))}
        if c.qp_solver == "osqp":
            row.update(osqp_eps=st.osqp_eps, osqp_polish=st.osqp_polish, osqp_scaling=st.osqp_scaling)
        else:
            from .embedded.controller_codegen import hpipm_config

            row.update(qp_solver="hpipm", hpipm=hpipm_config(), iterations_median=float(np.median(
                replays[name]["iterations"][replays[name]["status"] == 1])))
            if "fom-osqp-c" in replays:
                row["same_family_as_fom_osqp_c"] = float(np.mean(replays[name]["family"] ==
                                                               replays["fom-osqp-c"]["family"]))
        rows.append(row)
    return rows


def _solver_settings(solver: str, settings: MPCSettings):
    if solver in ("osqp", "osqp-adapt"):
        return solver, settings
    if solver == "osqp-tight":
        return "osqp-tight", settings.with_(osqp_eps=1e-7)
    if solver == "osqp-loose":  # OSQP's default tolerances on the unit-scaled QP
        return "osqp-loose", settings.with_(osqp_eps=1e-3, osqp_polish=False)
    if solver == "osqp-raw":  # every OSQP default, its Ruiz scaling included
        return "osqp-raw", settings.with_(osqp_eps=1e-3, osqp_polish=False, osqp_scaling="ruiz")
    return solver, settings.with_(solver=solver)


def _ratios(results) -> list:
    out = []
    for sc in sorted({r["scenario"] for r in results}):
        ref = [r for r in results if r["scenario"] == sc and r["name"] == "reference"]
        for r in results:
            if r["scenario"] == sc and r["part"] == "tick" and r["name"] != "reference" and ref:
                out.append({"scenario": sc, "name": r["name"],
                            "speedup_vs_reference_median": ref[0]["median_us"] / r["median_us"]})
    return out


def format_table(out: dict) -> str:
    m = out["machine"]
    lines = [f"machine: {m['cpu']}, {m['cores']} cores, load {m['load_1_5_15']}; N = {out['N']}, "
             f"h = {out['h_s'] * 1e3:.0f} ms; {out['repetitions']} repetitions, warm-up excluded",
             f"{'scenario':<8} {'name':<18} {'part':<10} {'median':>9} {'p95':>9} {'p99':>9} {'max':>9} "
             f"{'n':>6} {'iters':>6} {'x period':>9}",
             "-" * 104]
    for r in out["results"]:
        it = r.get("iterations_median")
        pm = r.get("period_multiple")
        lines.append(f"{r['scenario']:<8} {r['name']:<18} {r['part']:<10} {r['median_us']:9.1f} {r['p95_us']:9.1f} "
                     f"{r['p99_us']:9.1f} {r['max_us']:9.1f} {r['n']:6d} {'' if it is None else f'{it:6.0f}':>6} "
                     f"{'' if pm is None else f'{pm:9.4f}':>9}")
    lines.append("(times in microseconds; 'x period' = median tick / control period)")
    for r in out.get("call_overhead", []):
        lines.append(f"{r['name']:<58} median {r['median_us']:8.2f} us, p99 {r['p99_us']:8.2f} us (n = {r['n']})")
    for a in out["agreement"]:
        lines.append(f"{a['scenario']}: |u0({a['a']}) - u0({a['b']})| max {a['max_du0']:.2e} m/s, "
                     f"median {a['median_du0']:.2e} m/s over {a['ticks']} ticks")
    for r in out["results"]:
        if r["name"] == "miqp-c-2t":
            share = 100 * r["same_schedule_share"]
            lines.append(f"{r['scenario']}: miqp-c-2t vs miqp-bnb: same schedule on {share:.1f} % of the ticks "
                         f"({r['schedule_mismatches']} differ), |J_C - J_bnb| / J_bnb max "
                         f"{r['max_abs_rel_cost_diff']:.1e}, median {r['median_abs_rel_cost_diff']:.1e}")
    for sc in sorted({r["scenario"] for r in out["results"]}):
        tick = {r["name"]: r for r in out["results"] if r["scenario"] == sc and r["part"] == "tick"}
        for sfx in ("", "-2t"):  # the HPIPM engine against OSQP's, same run, interleaved
            a, b = tick.get(f"fom-hpipm-c{sfx}"), tick.get(f"fom-osqp-c{sfx}")
            if a and b:
                lines.append(f"{sc}: fom-osqp-c{sfx} / fom-hpipm-c{sfx}: medians {b['median_us'] / a['median_us']:.2f}x, "
                             f"p95 {b['p95_us'] / a['p95_us']:.2f}x, p99 {b['p99_us'] / a['p99_us']:.2f}x, max "
                             f"{b['max_us'] / a['max_us']:.2f}x; same winning family on "
                             f"{100 * a.get('same_family_as_fom_osqp_c', float('nan')):.1f} % of the ticks")
        if "fom-osqp" in tick and "fom-osqp-adapt" in tick:
            a, b = tick["fom-osqp-adapt"], tick["fom-osqp"]
            learn = next((r for r in out["results"] if r["scenario"] == sc and r["name"] == "fom-osqp-adapt"
                          and r["part"] == "learn"), None)
            lines.append(f"{sc}: the online estimates (c and the error per push) cost {a['median_us'] - b['median_us']:+.1f} us "
                         f"per tick (fom-osqp-adapt / fom-osqp medians {a['median_us'] / b['median_us']:.3f}, p95 "
                         f"{a['p95_us'] / b['p95_us']:.3f})"
                         + (f"; their learning, after the input is out, median {learn['median_us']:.0f} us, "
                            f"p95 {learn['p95_us']:.0f} us" if learn else ""))
    for p in out.get("paired", []):
        lines.append(f"{p['scenario']}: paired, tick by tick: {p['a']} / {p['b']} medians {p['median_ratio']:.3f}, "
                     f"p95 {p['p95_ratio']:.3f}, per-tick ratio p50 {p['per_tick_ratio_p50']:.3f} "
                     f"(difference p50 {p['median_diff_us']:+.1f} us over {p['ticks']} ticks)")
    for r in out["ratios"]:
        k = r["speedup_vs_reference_median"]
        lines.append(f"{r['scenario']}: {r['name']} tick is "
                     + (f"{k:.1f}x faster" if k >= 1 else f"{1 / k:.1f}x slower") + " than the reference (medians)")
    return "\n".join(lines)


BENCH_SOLVERS = ("osqp", "osqp-adapt", "osqp-tight", "osqp-loose", "osqp-raw", "clarabel", "c", "hpipm-c", "miqp")


def main(argv=None) -> int:
    from .user_input import check_option, check_output_file, unknown_message

    ap = argparse.ArgumentParser(prog="python -m pushslider_cg.bench", description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--scenarios", default="line,targets", help="comma-separated")
    ap.add_argument("--solvers", default=",".join(BENCH_SOLVERS),
                    help="comma-separated: osqp (our defaults: eps 1e-5, polish, unit-scaled QP), osqp-adapt (the same "
                         "with the online estimate of c, as run uses by default), "
                         "osqp-loose (OSQP's default tolerances: eps 1e-3, no polish, unit-scaled QP), "
                         "osqp-tight (eps 1e-7), osqp-raw (every OSQP default: also its Ruiz scaling), "
                         "clarabel, c (the whole tick in the generated C controller), hpipm-c (the same with the "
                         "HPIPM engine; timed interleaved with c's rows when both are asked for), "
                         "miqp (miqp-bnb on every tick; miqp-c-2t, the blocked MIQP as a C tick with 2 threads, "
                         "on every tick when the C controller builds; miqp-bonmin at its defaults on --miqp-ticks "
                         "sampled ticks)")
    ap.add_argument("--miqp-ticks", type=int, default=8, help="ticks timed for miqp")
    ap.add_argument("--N", type=int, default=35, help="horizon")
    ap.add_argument("--reps", type=int, default=3, help="replays of the recorded ticks per solver")
    ap.add_argument("--warmup", type=int, default=5, help="ticks excluded at the start")
    ap.add_argument("--ref-ticks", type=int, default=40, help="ticks of the reference implementation")
    ap.add_argument("--json", type=Path, default=None, help="write the results as JSON to this file")
    args = ap.parse_args(argv)
    scen = [s.strip() for s in args.scenarios.split(",") if s.strip()]
    solvers = [s.strip() for s in args.solvers.split(",") if s.strip()]
    try:
        for s in scen:
            make_scenario(s)
        bad = [s for s in solvers if s not in BENCH_SOLVERS]
        if bad:
            raise ValueError("--solvers: " + unknown_message("", bad, BENCH_SOLVERS, what="solver"))
        MPCSettings(N=args.N)
        if args.reps < 1 or args.warmup < 0:
            raise ValueError(f"--reps must be >= 1 and --warmup >= 0, got {args.reps} and {args.warmup}")
        check_option("--ref-ticks", args.ref_ticks, 1)
        check_option("--miqp-ticks", args.miqp_ticks, 1)
        if args.json is not None:  # before the long work
            check_output_file(args.json, "--json")
        from .dynamics import native

        native.check_cache()  # an unsafe build folder: one line, exit 2, nothing loaded
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    try:
        out = run_benchmark(scen, solvers, args.N, args.reps, args.warmup, args.ref_ticks,
                            progress=lambda s: print(s, file=sys.stderr, flush=True), miqp_ticks=args.miqp_ticks)
    except KeyboardInterrupt:  # Ctrl-C: one line, no traceback
        print("interrupted (Ctrl-C): no table printed" + (f", {args.json} not written" if args.json else ""),
              file=sys.stderr)
        return 130
    print(format_table(out))
    if args.json:
        args.json.write_text(json.dumps(out, indent=2) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
