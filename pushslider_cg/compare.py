"""``python -m pushslider_cg.compare``: how far the Family of Modes is from the MIQP.

Runs a FOM closed loop (the paper's controller) on a scenario, samples every k-th tick,
and at each sampled tick solves, from the same measured state and the same nominal,
with the same horizon (the MIQP's N):

* the MIQP (``miqp.MIQPController``; ``--solver bnb``, the default: branch and bound over
  mode schedules, ``bnb.py``, proven optimal or stopped by its limits; ``--solver bonmin``:
  the big-M MIQP through Bonmin, its cost that of the QP of the schedule it chose,
  re-solved with Clarabel);
* with ``--check-against bonmin``, also Bonmin on the same tick: both optima side by side
  (a tick where Bonmin hit its time limit is reported as unchecked);
* each requested family set (``families.family_set``: "paper", "k5", "ud4", ...), all
  QPs with Clarabel, the lowest cost wins.

It reports per tick the gap (J_FOM - J_MIQP) / J_MIQP of each family set, the winning
schedules and the solve times; then the median and worst gap and the median solve
times; as a table on stdout and, with --json, in a file.  Progress goes to stderr.
A tick whose MIQP was not proven optimal (bnb at its node / time limit, Bonmin's
LIMIT_EXCEEDED) is listed as such and kept out of the gap statistics.

Ticks whose MIQP cost is below --j-floor (the slider on its nominal, J ~ 0) have no
meaningful relative gap and are counted as "trivial" instead.

``--closed-loop`` instead runs the scenario twice, under FOM and under the MIQP (bnb), and
reports the closed-loop difference: the accumulated stage cost, final errors, settle time,
target times and the tick times.

Every scenario with a nominal can be compared (line, targets, poses, track; "both" is line and
targets).  Each runs as the paper ran it (``scenarios.PAPER_SETTINGS``: targets and poses
straight to each goal), under the same layers as ``run``: ``--config FILE`` and ``--set
SECTION.KEY=VALUE`` ([scenario], [plant], [model], [mpc], [disturbance], [miqp]; the loop is
the plain FOM, so [adapt] does not apply), then this command's options (--duration, --loop-N,
--N, --blocks, --solver ...) on top.
"""
from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from pathlib import Path

from .mpc.families import family_set, label, schedule_label
from .dynamics.params import MPCSettings, SliderParams
from .report.outputs import command_record
from .simulation.scenarios import SCENARIOS

SCENARIO_CHOICES = (*SCENARIOS, "both")  # every scenario has a nominal; both = line and targets

EXAMPLES = """\
examples:
  python -m pushslider_cg.compare --scenario poses --set plant.mu_p=0.25 --every 10
  python -m pushslider_cg.compare --scenario track --config my.toml --every 20 --N 10
  python -m pushslider_cg.compare --scenario both --every 4 --check-against bonmin --json agree.json
  python -m pushslider_cg.compare --scenario both --closed-loop --json closed.json
  python -m pushslider_cg.compare --scenario line --every 5 --json line_gap.json
  python -m pushslider_cg.compare --scenario both --families paper,k5,ud4 --json gap.json
  python -m pushslider_cg.compare --scenario targets --N 10 --blocks 1,2,3,4 --time-limit 20
"""


class _Recorder:
    """Wraps the loop's controller; keeps (tick, t, x, nominal of the MIQP's horizon) every
    `every` ticks.  The nominal is built by the scenario at the tick itself (for targets it
    depends on the current target); when the MIQP's horizon is the loop's, it is the loop's own
    nominal of the tick, so a planned reference is not projected twice."""

    def __init__(self, inner, scenario, N: int, every: int):
        self.inner, self.scenario, self.N, self.every = inner, scenario, N, every
        self.settings = inner.settings
        self.slider = getattr(inner, "slider", None)  # a planned reference respects the model (run_closed_loop)
        self.k = 0
        self.samples: list = []

    def control(self, x, Xs, Us):
        k, h = self.k, self.settings.h
        self.k += 1
        if k % self.every == 0:
            if np.shape(Us)[1] == self.N:
                Xm, Um = np.array(Xs, float), np.array(Us, float)
            else:
                Xm, Um = self.scenario.nominal(k * h, x, self.N, h)
            self.samples.append((k, k * h, np.array(x, float), Xm, Um))
        return self.inner.control(x, Xs, Us)


class SetupError(ValueError):
    """A scenario that cannot be run as configured (no feasible plan): one line, exit 2."""


def compare_config(name: str, config_path=None, overrides=(), duration: float | None = None):
    """The configuration compare runs scenario ``name`` under: the paper's experiment
    (PAPER_SETTINGS) below the --config / --set layers, --duration on top; validated
    (ValueError naming the setting)."""
    from . import config as config_mod
    from .simulation.scenarios import PAPER_SETTINGS

    cfg = config_mod.load(config_path, list(overrides), scenario=name, mode="fom")
    if cfg.adapt:
        raise ValueError(f"compare runs the plain FOM (the paper's controller): [adapt] does not apply, "
                         f"got {', '.join('adapt.' + k for k in cfg.adapt)}")
    cfg.scenario = {**PAPER_SETTINGS.get(name, {}), **cfg.scenario}
    if duration:
        cfg.scenario["duration"] = duration
    return cfg.validate()


def _plant_and_model(cfg, slider: SliderParams | None):
    """(plant, substeps, model, disturbance) of a configuration; ``slider`` (the Python API's
    argument) is then both the plant's and the model's slider, as before the configuration."""
    from .simulation.plants import make_plant

    ps = cfg.plant_settings()
    model = slider or cfg.model_params()
    return make_plant(slider or cfg.plant_params(), ps), ps.substeps, model, cfg.disturbance_settings()


def _scenario(cfg, duration: float | None):
    """A fresh scenario of the configuration (its own goals, plan and log), --duration on top."""
    from .simulation.scenarios import make_scenario

    return make_scenario(cfg.scenario_name, **{**cfg.scenario, **({"duration": duration} if duration else {})})


def _plan(scenario, model, settings, progress) -> None:
    """Plan a planned reference (targets / poses "path", track) before the loop; SetupError
    (one line) when there is no feasible route."""
    from .simulation.track import plan_before_run

    try:
        notes = plan_before_run(scenario, model, settings)
    except ValueError as e:
        raise SetupError(f"{scenario.name}: {e}") from None
    for line in notes:
        if progress:
            progress(line)


def _mpc_settings(cfg, loop_N: int | None) -> MPCSettings:
    """The loop's MPC settings: the configuration's (line: the paper's; targets, poses: v_t up to
    0.3 m/s), with --loop-N."""
    s = cfg.mpc_settings()
    return s.with_(N=loop_N) if loop_N else s


def _stats(values) -> dict:
    v = np.array([x for x in values if x is not None and np.isfinite(x)], float)
    if v.size == 0:
        return {"n": 0, "median": None, "worst": None, "mean": None}
    return {"n": int(v.size), "median": float(np.median(v)), "worst": float(v.max()), "mean": float(v.mean())}


def _times(values) -> dict:
    v = np.array([x for x in values if x is not None and np.isfinite(x)], float)
    if v.size == 0:
        return {"median": None, "p95": None, "max": None}
    return {"median": float(np.median(v)), "p95": float(np.percentile(v, 95)), "max": float(v.max())}


def _proven(status: str) -> bool:
    """Was the MIQP of a tick solved to optimality?  bnb: "optimal"; Bonmin: SUCCESS (also
    after the cutoff was confirmed) or trivial; not on LIMIT_EXCEEDED or any failure."""
    st = str(status)
    return st == "optimal" or st.startswith("trivial") or (
        ("SUCCESS" in st or st.startswith("cutoff not beaten")) and "LIMIT" not in st)


def _status_word(status: str, ok: bool) -> str:
    """optimal / limit / failed (the JSON field miqp_status / bonmin_status)."""
    if not ok:
        return "failed"
    return "optimal" if _proven(status) else "limit"


def compare_scenario(name: str, *, miqp_settings, sets: list[str], every: int, loop_N: int | None = None,
                     slider: SliderParams | None = None, duration: float | None = None, j_floor: float = 1e-9,
                     check_against: str | None = None, progress=None, cfg=None) -> dict:
    """The per-tick comparison on scenario ``name``; ``cfg`` (``compare_config``) its configuration,
    default the paper's experiment."""
    from dataclasses import replace

    from .mpc.families import paper_families
    from .mpc.fom import FOMController
    from .miqp import MIQPController
    from .simulation.simulate import run_closed_loop
    from .mpc.solvers import make_solver

    cfg = cfg or compare_config(name)
    plant, substeps, slider, disturbance = _plant_and_model(cfg, slider)
    base = _mpc_settings(cfg, loop_N)
    scenario = _scenario(cfg, duration)
    _plan(scenario, slider, base, progress)
    mc = MIQPController(slider=slider, settings=base, miqp=miqp_settings)
    ref = None
    if check_against == "bonmin":
        ref = MIQPController(slider=slider, settings=base, miqp=replace(miqp_settings, solver="bonmin"))
    N = mc.settings.N
    fams = {s: FOMController(slider, mc.settings, families=family_set(s, N),
                             solver_factory=lambda: make_solver("clarabel")) for s in sets}
    paper = fams.get("paper") or FOMController(slider, mc.settings, families=paper_families(N),
                                               solver_factory=lambda: make_solver("clarabel"))
    representable = {s: all(mc.representable(f) for f in fams[s].families.values()) for s in sets}

    loop = FOMController(slider, base)
    rec = _Recorder(loop, scenario, N, every)
    t0 = time.perf_counter()
    log = run_closed_loop(scenario, rec, plant, substeps, disturbance=disturbance)
    loop_s = time.perf_counter() - t0
    if progress:
        progress(f"{name}: FOM closed loop (N = {base.N}) {len(log.ticks)} ticks in {loop_s:.1f} s "
                 f"({log.stop_reason}); {len(rec.samples)} sampled ticks, MIQP N = {N}, "
                 f"blocks {list(mc.blocks)}, solver {miqp_settings.solver}"
                 + (", checked against Bonmin" if ref else ""))
    rows = []
    for i, (k, t, x, Xm, Um) in enumerate(rec.samples):
        r = mc.control(x, Xm, Um)
        ok = r.fallback is None
        st = r.statuses["miqp"]
        proven = ok and _proven(st)
        Jm = r.costs["miqp"] if ok else float("nan")
        pr = paper.control(x, Xm, Um)
        row = {"tick": k, "t": round(t, 4), "scenario": name, "x": [float(v) for v in x],
               "fom_cost": pr.costs[pr.family] if pr.family else float("nan"),
               "miqp_cost": Jm, "miqp_status": _status_word(st, ok), "miqp_solver": miqp_settings.solver,
               "miqp_time_s": r.solve_times_s["miqp"],
               "miqp": {"ok": ok, "proven": proven, "cost": Jm, "cost_bonmin": r.costs.get("miqp_bonmin"),
                        "schedule": r.family if ok else None, "status": st,
                        "solve_time_s": r.solve_times_s["miqp"], "cutoff": mc.last.cutoff if mc.last else None}}
        if mc.last_bnb is not None:
            b = mc.last_bnb
            row["miqp"].update(bound=b.bound, gap=b.gap, qp_solves=b.nodes)
        if ref is not None:
            rr = ref.control(x, Xm, Um)
            rok = rr.fallback is None
            rst = rr.statuses["miqp"]
            Jr = rr.costs["miqp"] if rok else float("nan")
            checked = rok and _proven(rst) and proven
            both_trivial = checked and Jm < j_floor and Jr < j_floor  # J ~ 0: no relative difference
            diff = (Jm - Jr) / max(abs(Jr), 1e-300) if checked and not both_trivial else None
            row.update(bonmin_cost=Jr, bonmin_status=_status_word(rst, rok), bonmin_status_text=rst,
                       bonmin_time_s=rr.solve_times_s["miqp"], bonmin_schedule=rr.family if rok else None,
                       checked=checked, rel_diff=diff, both_trivial=both_trivial,
                       # the bnb optimum is never above Bonmin's point (any feasible point bounds it);
                       # None where Bonmin has no point (it failed or found none in time)
                       not_above_bonmin=(bool(ok and Jm <= Jr * (1 + 1e-6) + 1e-12)
                                         if rok and np.isfinite(Jr) else None))
        for s, fc in fams.items():
            fr = pr if fc is paper else fc.control(x, Xm, Um)
            Jf = fr.costs[fr.family] if fr.family else float("nan")
            if proven and Jm >= j_floor and np.isfinite(Jf):
                gap = (Jf - Jm) / Jm
            else:
                gap = None  # not proven optimal (time / node limit), failed, or trivial
            row[s] = {"cost": Jf, "family": fr.family,
                      "schedule": schedule_label(fc.families[fr.family]) if fr.family else None,
                      "gap": gap, "trivial": bool(ok and Jm < j_floor),
                      "solve_time_s": float(sum(v for v in fr.solve_times_s.values() if np.isfinite(v)))}
        rows.append(row)
        if progress:
            gaps = "  ".join(f"{s} {_fmt_gap(row[s]['gap'])}" for s in sets)
            chk = ""
            if ref is not None:
                chk = (f"  Bonmin J = {row['bonmin_cost']:.6g} ({row['bonmin_status']}, {row['bonmin_time_s']:.2f} s)"
                       + (" UNCHECKED" if not row["checked"] else " both trivial" if row["both_trivial"]
                          else f" rel diff {row['rel_diff']:+.1e}"))
            progress(f"  [{i + 1}/{len(rec.samples)}] t = {t:5.2f} s  MIQP {row['miqp']['schedule'] or 'FAILED'} "
                     f"J = {Jm:.6g} ({row['miqp_status']}) in {1e3 * row['miqp_time_s']:.1f} ms  gap: {gaps}{chk}")
    summary = {"scenario": name, "loop_N": base.N, "miqp_N": N, "blocks": list(mc.blocks),
               "miqp_solver": miqp_settings.solver,
               "miqp_settings": miqp_settings.to_dict(), "every": every, "sampled_ticks": len(rows),
               "loop_ticks": len(log.ticks), "loop_stop": log.stop_reason,
               "miqp_failures": sum(1 for r in rows if not r["miqp"]["ok"]),
               "miqp_not_proven": [r["t"] for r in rows if r["miqp"]["ok"] and not r["miqp"]["proven"]],
               "trivial_ticks": sum(1 for r in rows if r["miqp"]["ok"] and r["miqp"]["cost"] < j_floor),
               # solve times over the non-trivial ticks (trivial ones need no Bonmin call)
               "miqp_solve_s": _times(r["miqp"]["solve_time_s"] for r in rows if not _trivial(r, j_floor)),
               "sets": {}}
    if ref is not None:
        chk = [r for r in rows if r["checked"] and not r["both_trivial"]]
        diffs = [abs(r["rel_diff"]) for r in chk]
        summary["check"] = {
            "against": "bonmin", "checked": len(chk), "both_trivial": sum(1 for r in rows if r["both_trivial"]),
            "unchecked": sum(1 for r in rows if not r["checked"]),
            "unchecked_t": [r["t"] for r in rows if not r["checked"]],
            "agree_1e-6": sum(1 for d in diffs if d <= 1e-6),
            "disagree": [{"t": r["t"], "miqp_cost": r["miqp_cost"], "bonmin_cost": r["bonmin_cost"],
                          "rel_diff": r["rel_diff"], "miqp_schedule": r["miqp"]["schedule"],
                          "bonmin_schedule": r["bonmin_schedule"]} for r in chk if abs(r["rel_diff"]) > 1e-6],
            "max_abs_rel_diff": max(diffs) if diffs else None,
            "never_above_bonmin": all(r["not_above_bonmin"] for r in rows
                                      if r["miqp"]["ok"] and r["not_above_bonmin"] is not None),
            "bonmin_without_point": sum(r["not_above_bonmin"] is None for r in rows),
            "bonmin_solve_s": _times(r["bonmin_time_s"] for r in rows)}
    for s in sets:
        gaps = [r[s]["gap"] for r in rows]
        summary["sets"][s] = {
            "families": len(fams[s].families), "all_representable_in_miqp": representable[s],
            "gap": _stats(gaps), "trivial_ticks": sum(1 for r in rows if r[s]["trivial"]),
            "ticks_gap_over_1pct": sum(1 for g in gaps if g is not None and g > 0.01),
            "ticks_at_optimum": sum(1 for g in gaps if g is not None and g <= 1e-4),
            "solve_s": _times(r[s]["solve_time_s"] for r in rows if not _trivial(r, j_floor))}
    return {"summary": summary, "ticks": rows}


def _trivial(row, j_floor) -> bool:
    return bool(row["miqp"]["ok"] and row["miqp"]["cost"] < j_floor)


def _fmt_gap(g) -> str:
    return "   -   " if g is None else f"{100 * g:6.2f}%"


def format_table(res: dict, sets: list[str]) -> str:
    s, rows = res["summary"], res["ticks"]
    out = [f"scenario {s['scenario']}: FOM loop N = {s['loop_N']}, {s['loop_ticks']} ticks ({s['loop_stop']}); "
           f"MIQP ({s['miqp_solver']}) N = {s['miqp_N']}, blocks {s['blocks']}, every {s['every']} ticks: "
           f"{s['sampled_ticks']} samples"]
    check = "check" in s
    head = f"{'t [s]':>6}  {'MIQP schedule':<24} {'J_MIQP':>10} {'status':>7} {'t ms':>8}"
    if check:
        head += f"  | {'J_Bonmin':>10} {'status':>7} {'t s':>6} {'rel diff':>9}"
    for name in sets:
        head += f"  | {name + ' winner':<18} {'gap':>7} {'t_QP ms':>8}"
    out.append(head)
    for r in rows:
        m = r["miqp"]
        line = (f"{r['t']:6.2f}  {(m['schedule'] or 'FAILED ' + m['status'])[:24]:<24} {m['cost']:10.4g} "
                f"{r['miqp_status']:>7} {1e3 * m['solve_time_s']:8.2f}")
        if check:
            d = "unchecked" if not r["checked"] else "trivial" if r["both_trivial"] else f"{r['rel_diff']:+9.1e}"
            line += f"  | {r['bonmin_cost']:10.4g} {r['bonmin_status']:>7} {r['bonmin_time_s']:6.2f} {d:>9}"
        for name in sets:
            e = r[name]
            line += f"  | {(e['schedule'] or '-')[:18]:<18} {_fmt_gap(e['gap']):>7} {1e3 * e['solve_time_s']:8.2f}"
        out.append(line)
    out.append("")
    # the run-length names of the table in words, as the figures name them (families.label)
    names = sorted({n for r in rows for n in [r["miqp"]["schedule"]] + [r[k]["schedule"] for k in sets] if n})
    if names:
        out.append("schedules: " + "; ".join(f"{n} = {label(n)}" for n in names))
    ms = s["miqp_solve_s"]
    if ms["median"] is not None:
        out.append(f"MIQP solve time ({s['miqp_solver']}, non-trivial ticks): median {1e3 * ms['median']:.2f} ms, "
                   f"p95 {1e3 * ms['p95']:.2f} ms, max {1e3 * ms['max']:.2f} ms; failures (no feasible point) "
                   f"{s['miqp_failures']}; trivial ticks {s['trivial_ticks']}")
    if s["miqp_not_proven"]:
        out.append(f"NOT PROVEN optimal (time / node limit) at t = {s['miqp_not_proven']} s: "
                   f"{len(s['miqp_not_proven'])} ticks, kept out of the gap statistics")
    if check:
        c = s["check"]
        bt = c["bonmin_solve_s"]
        mx = "-" if c["max_abs_rel_diff"] is None else f"{c['max_abs_rel_diff']:.1e}"
        out.append(f"check against Bonmin: {c['checked']} ticks checked, {c['agree_1e-6']} agree to 1e-6 relative "
                   f"(max |rel diff| {mx}), {c['both_trivial']} both at J < j_floor, "
                   f"{c['unchecked']} unchecked (Bonmin or the MIQP not proven)"
                   + (f" at t = {c['unchecked_t']}" if c["unchecked"] else "")
                   + f"; MIQP never above Bonmin's point: {c['never_above_bonmin']}"
                   + (f" (Bonmin without a point on {c['bonmin_without_point']})" if c.get("bonmin_without_point") else "")
                   + "; Bonmin time median "
                   + (f"{bt['median']:.2f} s, max {bt['max']:.2f} s" if bt["median"] is not None else "-"))
        for d in c["disagree"]:
            out.append(f"  disagree at t = {d['t']}: MIQP {d['miqp_cost']:.9g} ({d['miqp_schedule']}), "
                       f"Bonmin {d['bonmin_cost']:.9g} ({d['bonmin_schedule']}), rel diff {d['rel_diff']:+.1e}")
    for name in sets:
        e = s["sets"][name]
        g, t = e["gap"], e["solve_s"]
        med = "-" if g["median"] is None else f"{100 * g['median']:.3f} %"
        worst = "-" if g["worst"] is None else f"{100 * g['worst']:.3f} %"
        qp = "-" if t["median"] is None else f"{1e3 * t['median']:.2f} ms"
        rep = "" if e["all_representable_in_miqp"] else ", NOT all representable with these blocks"
        out.append(f"{name:>6} ({e['families']} families{rep}): gap median {med}, worst {worst} over {g['n']} ticks "
                   f"({e['ticks_at_optimum']} at the optimum, {e['ticks_gap_over_1pct']} over 1 %, "
                   f"{e['trivial_ticks']} trivial); QP time median {qp}")
    return "\n".join(out)


class _StageCost:
    """Wraps a controller; accumulates the MPC stage cost of the applied step,
    (x - x*)' Q (x - x*) + (u - u*)' R (u - u*) against the nominal of each tick."""

    def __init__(self, inner):
        self.inner, self.settings = inner, inner.settings
        self.slider = getattr(inner, "slider", None)  # a planned reference respects the model (run_closed_loop)
        self.Q, self.R = np.array(inner.settings.Q, float), np.array(inner.settings.R, float)
        self.total = 0.0

    def control(self, x, Xs, Us):
        r = self.inner.control(x, Xs, Us)
        ex, eu = np.asarray(x, float) - Xs[:, 0], np.asarray(r.u, float) - Us[:, 0]
        self.total += float(ex @ (self.Q * ex) + eu @ (self.R * eu))
        return r


def closed_loop(name: str, *, miqp_settings, loop_N: int | None = None, duration: float | None = None,
                slider: SliderParams | None = None, progress=None, cfg=None) -> dict:
    """FOM and the MIQP, each in closed loop on the same scenario: the difference.  ``cfg``
    (``compare_config``): the scenario's configuration, default the paper's experiment."""
    from .mpc.fom import FOMController
    from .miqp import MIQPController
    from .simulation.simulate import run_closed_loop, summarize

    cfg = cfg or compare_config(name)
    base = _mpc_settings(cfg, loop_N)
    out = {"scenario": name}
    for mode in ("fom", "miqp"):
        plant, substeps, slider_m, disturbance = _plant_and_model(cfg, slider)  # a fresh plant per loop
        scenario = _scenario(cfg, duration)
        _plan(scenario, slider_m, base, progress if mode == "fom" else None)
        ctrl = FOMController(slider_m, base) if mode == "fom" else MIQPController(slider=slider_m, settings=base,
                                                                                   miqp=miqp_settings)
        wrapped = _StageCost(ctrl)
        t0 = time.perf_counter()
        log = run_closed_loop(scenario, wrapped, plant, substeps, disturbance=disturbance)
        wall = time.perf_counter() - t0
        label = "osqp" if mode == "fom" else miqp_settings.solver
        sm = summarize(log, scenario, mode, label)
        res = {"stage_cost_sum": wrapped.total, "ticks": sm["ticks"], "tick_ms": sm["tick_ms"],
               "stop_reason": sm["stop_reason"], "success": sm.get("success"), "wall_s": wall,
               "fallbacks": sm["fallbacks"]}
        for k in ("final_error", "settle_time_s", "targets_reached", "targets_reached_at_s"):
            if k in sm:
                res[k] = sm[k]
        if mode == "miqp":
            res.update(miqp_proven=getattr(ctrl, "miqp_proven", None), miqp_limited=getattr(ctrl, "miqp_limited", None),
                       miqp_fallbacks=ctrl.miqp_fallbacks, miqp_N=ctrl.settings.N, blocks=list(ctrl.blocks))
        out[mode] = res
        if progress:
            progress(f"{name}/{mode}: {sm['ticks']} ticks, stage cost sum {wrapped.total:.6g}, "
                     f"tick median {sm['tick_ms']['median']:.2f} ms, max {sm['tick_ms']['max']:.2f} ms")
    f, m = out["fom"]["stage_cost_sum"], out["miqp"]["stage_cost_sum"]
    out["stage_cost_rel_diff"] = (f - m) / m if m > 0 else None  # > 0: FOM accumulates more
    return out


def format_closed_loop(res: dict) -> str:
    lines = [f"scenario {res['scenario']}: closed loop, FOM (paper families) against the MIQP "
             f"(N = {res['miqp']['miqp_N']}, blocks {res['miqp']['blocks']})"]
    for mode in ("fom", "miqp"):
        r = res[mode]
        tm = r["tick_ms"]
        parts = [f"stage cost sum {r['stage_cost_sum']:.6g}", f"{r['ticks']} ticks ({r['stop_reason']})",
                 f"tick median {tm['median']:.2f} ms, p95 {tm['p95']:.2f} ms, max {tm['max']:.2f} ms"]
        e = r.get("final_error")
        if isinstance(e, dict) and "x" in e:  # line: against the reference
            parts.append(f"final error x {1e3 * e['x']:+.2f} mm, y {1e3 * e['y']:+.2f} mm, theta {e['theta_deg']:+.2f} deg")
            st = r.get("settle_time_s")
            parts.append("not settled" if st is None else f"settled {st:.2f} s after the perturbation")
        elif e is not None:
            parts.append(f"final error {e}")
        if "targets_reached_at_s" in r:
            parts.append(f"targets reached {r.get('targets_reached')} at {r['targets_reached_at_s']} s")
        if mode == "miqp" and r.get("miqp_proven") is not None:
            parts.append(f"proven {r['miqp_proven']}, limited {r['miqp_limited']}, fallbacks {r['miqp_fallbacks']}")
        lines.append(f"  {mode:>4}: " + "; ".join(parts))
    d = res["stage_cost_rel_diff"]
    if d is not None:
        lines.append(f"  FOM accumulates {100 * d:+.2f} % stage cost against the MIQP")
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m pushslider_cg.compare", description=__doc__.splitlines()[0].split(": ", 1)[1],
                                 epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", default=None, metavar="|".join(SCENARIO_CHOICES),
                    help="a scenario with a nominal, or both (line and targets); default: [run] scenario of "
                         "--config, else line")
    ap.add_argument("--config", type=Path, default=None,
                    help="TOML file as for pushslider_cg.run ([scenario] [plant] [model] [mpc] [disturbance] [miqp])")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="override one setting (repeatable), e.g. --set plant.mu_p=0.25 --set scenario.duration=3")
    ap.add_argument("--every", type=int, default=5, help="sample every k-th tick of the FOM loop (default 5)")
    ap.add_argument("--families", default="paper,k5", help="comma-separated family sets (default paper,k5)")
    ap.add_argument("--N", type=int, default=None, help="MIQP (and comparison) horizon (default: the loop's, 35)")
    ap.add_argument("--blocks", default=None,
                    help="mode blocks, e.g. 1,1,1,1,1,5, 'none' (one per step) or 'auto' (default: [1, 1, N-2])")
    ap.add_argument("--solver", default=None, choices=["bnb", "bonmin"],
                    help="MIQP solver (default: miqp.solver of the configuration, bnb)")
    ap.add_argument("--check-against", default=None, choices=["bonmin"],
                    help="also solve every sampled tick with Bonmin and compare the optima")
    ap.add_argument("--closed-loop", action="store_true",
                    help="run FOM and the MIQP each in closed loop and report the difference")
    ap.add_argument("--time-limit", type=float, default=None, help="MIQP time limit per solve [s] (both solvers)")
    ap.add_argument("--node-limit", type=int, default=None, help="bnb: QP solves per tick at most")
    ap.add_argument("--algorithm", default=None, help="Bonmin algorithm (default B-BB)")
    ap.add_argument("--no-cutoff", action="store_true", help="do not pass the paper-FOM cost as Bonmin's cutoff")
    ap.add_argument("--loop-N", type=int, default=None, help="horizon of the FOM closed loop (default 35)")
    ap.add_argument("--duration", type=float, default=None, help="scenario duration [s]")
    ap.add_argument("--j-floor", type=float, default=1e-9, help="MIQP costs below this are 'trivial' (no gap)")
    ap.add_argument("--json", type=str, default=None, help="write the per-tick results and summary here")
    ap.add_argument("--quiet", action="store_true", help="no progress on stderr")
    return ap


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    from . import miqp
    from .user_input import check_output_file

    if args.json is not None:  # before the long work: an unwritable path is a mistake, exit 2
        try:
            check_output_file(args.json, "--json")
        except ValueError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    try:  # this command's numbers, then the --config / --set layers of every scenario compared
        from .user_input import check_option

        if args.every < 1:
            raise ValueError(f"--every must be >= 1, got {args.every}")
        check_option("--loop-N", args.loop_N, 1)
        check_option("--duration", args.duration, 0, strict=True)
        check_option("--j-floor", args.j_floor, 0)
        names = scenario_names(args.scenario, args.config)
        cfgs = {name: compare_config(name, args.config, args.overrides, args.duration) for name in names}
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    layer_miqp = dict(cfgs[names[0]].miqp)  # [miqp] of the layers: the same for every scenario
    if args.solver is None:
        args.solver = layer_miqp.get("solver", "bnb")
    if args.solver == "bonmin" or args.check_against == "bonmin":
        try:
            miqp.require_bonmin()
        except RuntimeError as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
    d = layer_miqp  # the layers' [miqp], then this command's options on top
    if args.N is not None:
        d["N"] = args.N
    if args.blocks is not None:
        try:
            b = args.blocks.strip().lower()
            d["blocks"] = b if b in ("none", "auto") else [int(v) for v in b.split(",")]
        except ValueError:
            print(f"error: --blocks expects comma-separated integers or 'none', got {args.blocks!r}", file=sys.stderr)
            return 2
    d["solver"] = args.solver
    if args.node_limit is not None:
        d["node_limit"] = args.node_limit
    if args.time_limit is not None:
        d["time_limit_s"] = args.time_limit
    if args.algorithm is not None:
        d["algorithm"] = args.algorithm
    if args.no_cutoff:
        d["fom_cutoff"] = False
    sets = [s.strip() for s in args.families.split(",") if s.strip()]
    try:
        ms = miqp.MIQPSettings.from_dict(d)
        for s in sets:
            family_set(s, 10)
        try:  # --blocks against the horizon the MIQP gets
            ms.block_lengths(ms.N or _mpc_settings(cfgs[names[0]], args.loop_N).N)
        except ValueError as e:
            raise ValueError(f"--blocks: {e}") from None
        from .dynamics import native

        native.check_cache()  # an unsafe build folder: one line, exit 2, nothing loaded
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    prog = None if args.quiet else (lambda msg: print(msg, file=sys.stderr, flush=True))
    results = {}
    try:
        for name in names:
            if args.closed_loop:
                res = closed_loop(name, miqp_settings=ms, loop_N=args.loop_N, duration=args.duration, progress=prog,
                                  cfg=cfgs[name])
                print(format_closed_loop(res))
            else:
                res = compare_scenario(name, miqp_settings=ms, sets=sets, every=args.every, loop_N=args.loop_N,
                                       duration=args.duration, j_floor=args.j_floor,
                                       check_against=args.check_against, progress=prog, cfg=cfgs[name])
                print(format_table(res, sets))
            results[name] = res
            print()
    except SetupError as e:  # e.g. no feasible plan through the configured goals
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # Ctrl-C: one line, no traceback
        done = f" ({', '.join(results)}: printed above)" if results else ""
        print(f"interrupted (Ctrl-C): {len(results)} of {len(names)} scenarios compared{done}"
              + (f"; {args.json} not written" if args.json else ""), file=sys.stderr)
        return 130
    if args.json:
        # how the comparison was asked, beside the scenarios' results (as run's summary.json)
        results["command"] = command_record(argv, "pushslider_cg.compare")
        results["settings_changed"] = {name: changed_from_paper(name, args) for name in names}
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1, default=_json_default)
            f.write("\n")
        print(f"wrote {args.json}")
    return 0


def scenario_names(choice: str | None, config_path) -> list[str]:
    """The scenarios --scenario names (both: line and targets); none given: [run] scenario of
    --config, else line.  ValueError naming an unknown one."""
    from .user_input import check_choice

    if choice is None:
        from . import config as config_mod

        choice = config_mod.load(config_path).scenario_name if config_path is not None else "line"
    check_choice("scenario", choice, SCENARIO_CHOICES)
    return ["line", "targets"] if choice == "both" else [choice]


def changed_from_paper(name: str, args) -> dict:
    """The settings of the --config / --set layers that differ from the paper's experiment
    ``name`` (compare's default), as ``{"section.key": value}``."""
    from . import config as config_mod
    from .report.outputs import settings_changed

    layers = config_mod.load(args.config, list(args.overrides), scenario=name, mode="fom")
    given = {sec: getattr(layers, sec) for sec in config_mod.SECTIONS}
    return settings_changed(compare_config(name, args.config, args.overrides, args.duration),
                            defaults=compare_config(name), given=given)


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    return str(o)


if __name__ == "__main__":
    sys.exit(main())
