"""``python -m pushslider_cg.run``: the paper's closed-loop experiments from one command.

Runs a controller (Family of Modes, or the MIQP) around the hybrid plant
simulator on the ``line`` or ``targets`` scenario, shows progress, prints a
summary table and writes summary.json, trajectory.csv and PNG plots to --out.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from pathlib import Path

from . import config as config_mod
from .params import SOLVERS
from .progress import ProgressBar
from .scenarios import SCENARIOS

EXAMPLES = """\
examples:
  python -m pushslider_cg.run                                  # line, FOM, OSQP
  python -m pushslider_cg.run --scenario targets --solver clarabel
  python -m pushslider_cg.run --set plant.mu_p=0.2 --set mpc.N=20   # model mismatch, shorter horizon
  python -m pushslider_cg.run --set disturbance.noise_std=[0,0.001,1,0] --set disturbance.delay_ticks=2
  python -m pushslider_cg.run --set disturbance.pushes_rate_hz=0.5 --set disturbance.seed=7  # random pushes
  python -m pushslider_cg.run --config my.toml --print-config
"""


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m pushslider_cg.run", description=__doc__.splitlines()[0].split(": ", 1)[1],
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mode", default=None, help="controller: fom (default) or miqp")
    ap.add_argument("--scenario", default=None, help=f"one of {', '.join(SCENARIOS)} (default line)")
    ap.add_argument("--solver", default=None, help=f"QP solver for FOM: {', '.join(SOLVERS)} (default osqp)")
    ap.add_argument("--config", type=Path, default=None,
                    help="TOML file with [scenario] [plant] [model] [mpc] [disturbance] [miqp]")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="override one setting (repeatable), e.g. --set mpc.N=20 --set plant.mu_p=0.25")
    ap.add_argument("--out", type=Path, default=None, help="output folder (default runs/<scenario>-<mode>)")
    ap.add_argument("--print-config", action="store_true", help="print the resolved configuration and exit")
    ap.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap


class Progress(ProgressBar):
    """Closed-loop progress: simulated time and the slider's pose."""

    def __call__(self, k: int, n: int, t: float, x) -> None:
        self.draw(k, n, f"{100 * k / max(n, 1):5.1f}%  t = {t:5.2f} s  x = {x[0]:+.3f} y = {x[1]:+.3f} "
                        f"theta = {math.degrees(x[2]):+6.1f} deg  ({self.elapsed:.1f} s)")


def make_controller(cfg: config_mod.RunConfig):
    slider, settings = cfg.model_params(), cfg.mpc_settings()
    if cfg.mode == "fom":
        from .fom import FOMController

        return FOMController(slider, settings)
    from . import miqp  # imported only when asked for

    miqp.require_bonmin()
    return miqp.MIQPController(slider=slider, settings=settings, miqp=miqp.MIQPSettings.from_dict(cfg.miqp))


def write_trajectory(path: Path, log) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "x", "y", "theta", "p_y", "v_n", "v_t", "family", "plant_mode", "tick_ms", "fallback"])
        for k in log.ticks:
            w.writerow([f"{k.t:.4f}", *(f"{v:.9g}" for v in k.x), *(f"{v:.9g}" for v in k.u),
                        k.family, k.plant_mode, f"{k.tick_s * 1e3:.4f}", k.fallback or ""])


def format_summary(s: dict) -> str:
    rows = [("scenario", s["scenario"]), ("mode / solver", f"{s['mode']} / {s['solver']}"),
            ("success", s["success"]), ("stop", s["stop_reason"]), ("contact lost", s["contact_lost"]),
            ("simulated", f"{s['time_s']:.2f} s, {s['ticks']} ticks")]
    if s["scenario"] == "line":
        e = s["final_error"]
        rows += [("final error", f"x {e['x'] * 1e3:+.2f} mm, y {e['y'] * 1e3:+.2f} mm, theta {e['theta_deg']:+.2f} deg"),
                 ("settle time", "not settled" if s["settle_time_s"] is None else f"{s['settle_time_s']:.2f} s after the perturbation")]
    else:
        rows += [("targets reached", f"{s['targets_reached']} / {len(s['targets'])} at {s['targets_reached_at_s']} s")]
    tm = s["tick_ms"]
    if tm["median"] is not None:
        rows.append(("tick time", f"median {tm['median']:.3f} ms, p95 {tm['p95']:.3f} ms, max {tm['max']:.3f} ms "
                                  f"(period {s['h_s'] * 1e3:.0f} ms)"))
    rows += [("families", ", ".join(f"{k} {v}" for k, v in s["family_counts"].items())),
             ("plant modes", ", ".join(f"{k} {v}" for k, v in s["plant_mode_counts"].items())),
             ("fallbacks", s["fallbacks"])]
    plant, model = s.get("config", {}).get("plant", {}), s.get("config", {}).get("model", {})
    mismatch = [f"{k} {plant[k]:.4g} vs {model[k]:.4g}" for k in ("mu_p", "mu_g", "m", "a", "b", "g", "c")
                if k in plant and k in model and plant[k] != model[k]]
    if mismatch:
        rows.append(("plant vs model", ", ".join(mismatch)))
    if "disturbance" in s:
        d = s["disturbance"]
        rows.append(("disturbance", f"noise std {d['noise_std']}, delay {d['delay_ticks']} ticks, "
                                    f"{d['pushes_applied']} pushes (seed {d['seed']})"))
    if "miqp_fallbacks" in s:
        rows.append(("MIQP -> FOM fallbacks", s["miqp_fallbacks"]))
    width = max(len(r[0]) for r in rows)
    return "\n".join(f"  {k:<{width}}  {v}" for k, v in rows)


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        cfg = config_mod.load(args.config, args.overrides, scenario=args.scenario, mode=args.mode, solver=args.solver)
        if args.print_config:
            print(json.dumps(cfg.resolved(), indent=2))
            return 0
        return _run(cfg, args)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


def _run(cfg, args) -> int:
    from .plant import Plant
    from .simulate import run_closed_loop, summarize

    try:
        controller = make_controller(cfg)
    except RuntimeError as e:  # e.g. the MIQP solver plugin is not available
        print(f"error: {e}", file=sys.stderr)
        return 1
    scenario, plant_params = cfg.make_scenario(), cfg.plant_params()
    out = args.out or Path("runs") / f"{cfg.scenario_name}-{cfg.mode}"
    out.mkdir(parents=True, exist_ok=True)
    settings = controller.settings
    print(f"{cfg.scenario_name} scenario, {cfg.mode} controller ({settings.solver}), N = {settings.N}, "
          f"h = {settings.h} s; writing to {out}/", file=sys.stderr)
    progress = Progress(f"{cfg.scenario_name}/{cfg.mode}", enabled=not args.quiet)
    log = run_closed_loop(scenario, controller, Plant(plant_params), cfg.plant_substeps(), progress,
                          disturbance=cfg.disturbance_settings())
    progress.close()
    # the MIQP is solved by Bonmin; its FOM fallback (and the QP polish) use settings.solver
    solver = settings.solver if cfg.mode == "fom" else f"bonmin (FOM fallback: {settings.solver})"
    summary = summarize(log, scenario, cfg.mode, solver)
    summary["h_s"] = settings.h
    summary["p_y_max_m"] = settings.p_y_max
    if hasattr(controller, "miqp_fallbacks"):
        summary["miqp_fallbacks"] = controller.miqp_fallbacks
    summary["config"] = cfg.resolved()
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    write_trajectory(out / "trajectory.csv", log)
    written = ["summary.json", "trajectory.csv"]
    if not args.no_plots:
        written += _plots(log, summary, scenario, plant_params, out)
    print(format_summary(summary))
    print(f"  wrote {', '.join(written)} to {out}/")
    return 0  # the run completed; whether the controller succeeded is in the summary


def _plots(log, summary, scenario, slider, out) -> list[str]:
    try:
        from .plots import make_plots
    except ImportError as e:
        print(f"  (no plots: {e}; install with pip install '.[plot]')", file=sys.stderr)
        return []
    return [p.name for p in make_plots(log, summary, scenario, slider, out)]


if __name__ == "__main__":
    sys.exit(main())
