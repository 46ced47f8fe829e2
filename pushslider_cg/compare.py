"""``python -m pushslider_cg.compare``: how far the Family of Modes is from the MIQP.

Runs a FOM closed loop (the paper's controller) on a scenario, samples every k-th tick,
and at each sampled tick solves, from the same measured state and the same nominal,
with the same horizon (the MIQP's N):

* the MIQP (Bonmin, ``miqp.MIQPController``: its cost is that of the QP of the
  schedule it chose, re-solved with Clarabel);
* each requested family set (``families.family_set``: "paper", "k5", "ud4", ...), all
  QPs with Clarabel, the lowest cost wins.

It reports per tick the gap (J_FOM - J_MIQP) / J_MIQP of each family set, the winning
schedules and the solve times; then the median and worst gap and the median solve
times; as a table on stdout and, with --json, in a file.  Progress goes to stderr.

Ticks whose MIQP cost is below --j-floor (the slider on its nominal, J ~ 0) have no
meaningful relative gap and are counted as "trivial" instead.
"""
from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from .families import family_set, schedule_label
from .params import MPCSettings, SliderParams

EXAMPLES = """\
examples:
  python -m pushslider_cg.compare --scenario line --every 5 --json line_gap.json
  python -m pushslider_cg.compare --scenario both --families paper,k5,ud4 --json gap.json
  python -m pushslider_cg.compare --scenario targets --N 10 --blocks 1,2,3,4 --time-limit 20
"""


class _Recorder:
    """Wraps the loop's controller; keeps (tick, t, x, nominal of the MIQP's horizon) every
    `every` ticks.  The nominal is built by the scenario at the tick itself (for targets it
    depends on the current target)."""

    def __init__(self, inner, scenario, N: int, every: int):
        self.inner, self.scenario, self.N, self.every = inner, scenario, N, every
        self.settings = inner.settings
        self.k = 0
        self.samples: list = []

    def control(self, x, Xs, Us):
        k, h = self.k, self.settings.h
        self.k += 1
        if k % self.every == 0:
            Xm, Um = self.scenario.nominal(k * h, x, self.N, h)
            self.samples.append((k, k * h, np.array(x, float), Xm, Um))
        return self.inner.control(x, Xs, Us)


def _mpc_settings(scenario: str, loop_N: int | None) -> MPCSettings:
    s = MPCSettings(v_t_max=0.3) if scenario == "targets" else MPCSettings()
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


def compare_scenario(name: str, *, miqp_settings, sets: list[str], every: int, loop_N: int | None = None,
                     slider: SliderParams | None = None, duration: float | None = None, j_floor: float = 1e-9,
                     progress=None) -> dict:
    from .fom import FOMController
    from .miqp import MIQPController
    from .plant import Plant
    from .scenarios import make_scenario
    from .simulate import run_closed_loop
    from .solvers import make_solver

    slider = slider or SliderParams()
    base = _mpc_settings(name, loop_N)
    kw = {"duration": duration} if duration else {}
    scenario = make_scenario(name, **kw)
    mc = MIQPController(slider=slider, settings=base, miqp=miqp_settings)
    N = mc.settings.N
    fams = {s: FOMController(slider, mc.settings, families=family_set(s, N),
                             solver_factory=lambda: make_solver("clarabel")) for s in sets}
    representable = {s: all(mc.problem.representable(f) for f in fams[s].families.values()) for s in sets}

    loop = FOMController(slider, base)
    rec = _Recorder(loop, scenario, N, every)
    t0 = time.perf_counter()
    log = run_closed_loop(scenario, rec, Plant(slider))
    loop_s = time.perf_counter() - t0
    if progress:
        progress(f"{name}: FOM closed loop (N = {base.N}) {len(log.ticks)} ticks in {loop_s:.1f} s "
                 f"({log.stop_reason}); {len(rec.samples)} sampled ticks, MIQP N = {N}, "
                 f"blocks {list(mc.problem.blocks)}")
    rows = []
    for i, (k, t, x, Xm, Um) in enumerate(rec.samples):
        r = mc.control(x, Xm, Um)
        ok = r.fallback is None
        Jm = r.costs["miqp"] if ok else float("nan")
        row = {"tick": k, "t": round(t, 4), "x": [float(v) for v in x],
               "miqp": {"ok": ok, "cost": Jm, "cost_bonmin": r.costs.get("miqp_bonmin"),
                        "schedule": r.family if ok else None, "status": r.statuses["miqp"],
                        "solve_time_s": r.solve_times_s["miqp"], "cutoff": mc.last.cutoff}}
        for s, fc in fams.items():
            fr = fc.control(x, Xm, Um)
            Jf = fr.costs[fr.family] if fr.family else float("nan")
            if ok and Jm >= j_floor and np.isfinite(Jf):
                gap = (Jf - Jm) / Jm
            else:
                gap = None
            row[s] = {"cost": Jf, "family": fr.family,
                      "schedule": schedule_label(fc.families[fr.family]) if fr.family else None,
                      "gap": gap, "trivial": bool(ok and Jm < j_floor),
                      "solve_time_s": float(sum(v for v in fr.solve_times_s.values() if np.isfinite(v)))}
        rows.append(row)
        if progress:
            gaps = "  ".join(f"{s} {_fmt_gap(row[s]['gap'])}" for s in sets)
            progress(f"  [{i + 1}/{len(rec.samples)}] t = {t:5.2f} s  MIQP {row['miqp']['schedule'] or 'FAILED'} "
                     f"J = {Jm:.4g} in {row['miqp']['solve_time_s']:.2f} s  gap: {gaps}")
    summary = {"scenario": name, "loop_N": base.N, "miqp_N": N, "blocks": list(mc.problem.blocks),
               "miqp_settings": miqp_settings.to_dict(), "every": every, "sampled_ticks": len(rows),
               "loop_ticks": len(log.ticks), "loop_stop": log.stop_reason,
               "miqp_failures": sum(1 for r in rows if not r["miqp"]["ok"]),
               "trivial_ticks": sum(1 for r in rows if r["miqp"]["ok"] and r["miqp"]["cost"] < j_floor),
               # solve times over the non-trivial ticks (trivial ones need no Bonmin call)
               "miqp_solve_s": _times(r["miqp"]["solve_time_s"] for r in rows if not _trivial(r, j_floor)),
               "sets": {}}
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
           f"MIQP N = {s['miqp_N']}, blocks {s['blocks']}, every {s['every']} ticks: {s['sampled_ticks']} samples"]
    head = f"{'t [s]':>6}  {'MIQP schedule':<24} {'J_MIQP':>10} {'t_MIQP':>7}"
    for name in sets:
        head += f"  | {name + ' winner':<18} {'gap':>7} {'t_QP ms':>8}"
    out.append(head)
    for r in rows:
        m = r["miqp"]
        line = f"{r['t']:6.2f}  {(m['schedule'] or 'FAILED ' + m['status'])[:24]:<24} {m['cost']:10.4g} {m['solve_time_s']:7.2f}"
        for name in sets:
            e = r[name]
            line += f"  | {(e['schedule'] or '-')[:18]:<18} {_fmt_gap(e['gap']):>7} {1e3 * e['solve_time_s']:8.2f}"
        out.append(line)
    out.append("")
    ms = s["miqp_solve_s"]
    if ms["median"] is not None:
        out.append(f"MIQP solve time (non-trivial ticks): median {ms['median']:.2f} s, p95 {ms['p95']:.2f} s, "
                   f"max {ms['max']:.2f} s; failures (no feasible point in time) {s['miqp_failures']}; "
                   f"trivial ticks {s['trivial_ticks']}")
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


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m pushslider_cg.compare", description=__doc__.splitlines()[0].split(": ", 1)[1],
                                 epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenario", default="line", choices=["line", "targets", "both"])
    ap.add_argument("--every", type=int, default=5, help="sample every k-th tick of the FOM loop (default 5)")
    ap.add_argument("--families", default="paper,k5", help="comma-separated family sets (default paper,k5)")
    ap.add_argument("--N", type=int, default=None, help="MIQP (and comparison) horizon (default: the loop's, 35)")
    ap.add_argument("--blocks", default=None,
                    help="mode blocks, e.g. 1,1,1,1,1,5, 'none' (one per step) or 'auto' (default: [1, 1, N-2])")
    ap.add_argument("--time-limit", type=float, default=None, help="Bonmin time limit per solve [s]")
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

    try:
        miqp.require_bonmin()
    except RuntimeError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    d = {}
    if args.N is not None:
        d["N"] = args.N
    if args.blocks is not None:
        try:
            b = args.blocks.strip().lower()
            d["blocks"] = b if b in ("none", "auto") else [int(v) for v in b.split(",")]
        except ValueError:
            print(f"error: --blocks expects comma-separated integers or 'none', got {args.blocks!r}", file=sys.stderr)
            return 2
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
        if args.every < 1:
            raise ValueError(f"--every must be >= 1, got {args.every}")
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    names = ["line", "targets"] if args.scenario == "both" else [args.scenario]
    prog = None if args.quiet else (lambda msg: print(msg, file=sys.stderr, flush=True))
    results = {}
    for name in names:
        res = compare_scenario(name, miqp_settings=ms, sets=sets, every=args.every, loop_N=args.loop_N,
                               duration=args.duration, j_floor=args.j_floor, progress=prog)
        results[name] = res
        print(format_table(res, sets))
        print()
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1, default=_json_default)
            f.write("\n")
        print(f"wrote {args.json}")
    return 0


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    return str(o)


if __name__ == "__main__":
    sys.exit(main())
