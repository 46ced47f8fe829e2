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
from . import user_input
from .dynamics.params import SOLVERS
from .report.outputs import claim_output_dir, command_record, settings_changed
from .report.progress import ProgressBar
from .simulation.scenarios import SCENARIOS

LONG_RUN_TICKS = 20_000  # warn before a run of more ticks than this

EXAMPLES = """\
examples:
  python -m pushslider_cg.run                                  # line, FOM, OSQP
  python -m pushslider_cg.run --scenario targets --solver clarabel
  python -m pushslider_cg.run --set plant.mu_p=0.2 --set mpc.N=20   # model mismatch, shorter horizon
  python -m pushslider_cg.run --set disturbance.noise_std=[0,0.001,1,0] --set disturbance.delay_ticks=2
  python -m pushslider_cg.run --set disturbance.pushes_rate_hz=0.5 --set disturbance.seed=7  # random pushes
  python -m pushslider_cg.run --config my.toml --print-config > all.toml   # every setting, as TOML
  python -m pushslider_cg.run --config all.toml                             # ... fed back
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
    ap.add_argument("--out", type=Path, default=None,
                    help="output folder (default runs/<scenario>-<mode>-<solver>, e.g. runs/line-fom-osqp, or "
                         "the first free of runs/line-fom-osqp-2, -3, ... when it holds an earlier run)")
    ap.add_argument("--overwrite", action="store_true",
                    help="write into an --out folder that already holds files (default: refused)")
    ap.add_argument("--print-config", nargs="?", const="toml", default=None, choices=("toml", "json"),
                    metavar="toml|json",
                    help="print every setting in force and exit: as TOML (default; --config reads it back) "
                         "or as JSON (the record in summary.json)")
    ap.add_argument("--no-plots", "--no-plot", dest="no_plots", action="store_true", help="skip the PNG plots")
    from .report.animation import AnimateOption  # checks the name, matplotlib and ffmpeg as it is read

    ap.add_argument("--animate", action=AnimateOption, default=None)
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap


class Progress(ProgressBar):
    """Closed-loop progress: simulated time and the slider's pose."""

    def __call__(self, k: int, n: int, t: float, x) -> None:
        self.draw(k, n, f"{100 * k / max(n, 1):5.1f}%  t = {t:5.2f} s  x = {x[0]:+.3f} y = {x[1]:+.3f} "
                        f"theta = {math.degrees(x[2]):+6.1f} deg  ({self.elapsed:.1f} s)")


def default_out(cfg: config_mod.RunConfig) -> Path:
    """runs/<scenario>-<mode>-<solver>: runs with another solver do not overwrite each other."""
    return Path("runs") / f"{cfg.scenario_name}-{cfg.mode}-{cfg.mpc_settings().solver}"


def long_run_warning(n_ticks: int, h: float, duration: float, limit: int = LONG_RUN_TICKS) -> str | None:
    """The warning before a run of more than ``limit`` ticks, or None."""
    if n_ticks <= limit:
        return None
    minutes = n_ticks * 1e-3 / 60  # the Python tick takes about 1 ms or more (README, Benchmark)
    return (f"{n_ticks:,} ticks (duration {duration:g} s / h = {h:g} s): this run takes at least "
            f"~{minutes:.0f} min at ~1 ms per tick; Ctrl-C stops it")


TESTED_HORIZON_S = 1.5  # N h of the tested horizons (N = 35 and 50 at h = 30 ms): docs/tuning.md


def long_horizon_warning(N: int, h: float, limit_s: float = TESTED_HORIZON_S) -> str | None:
    """The warning before a run whose horizon N h exceeds the tested ``limit_s``, or None.

    Not a defect but the tuning (docs/tuning.md): with the default weights a longer horizon
    converges to the infinite-horizon optimum of the stage cost, which corrects a lateral error
    with a time constant of about 3.7 s, and the paper's families hold the contact fixed after
    their first step for the whole horizon."""
    if N * h <= limit_s + 1e-9:
        return None
    return (f"horizon N h = {N} x {h:g} s = {N * h:.2f} s is longer than the tested {limit_s:g} s "
            f"(N <= {int(round(limit_s / h))} at this h): with the default weights the controller "
            f"corrects more slowly, not faster (line, N = 200: final |y| 5.5 mm after 6 s); "
            f"see docs/tuning.md")


def slow_tick_warning(summary: dict) -> str | None:
    """The warning after a run whose median controller time per tick exceeds the period."""
    med, h = summary["tick_ms"]["median"], summary.get("h_s")
    if med is None or h is None or med <= h * 1e3:
        return None
    return (f"median tick {med:.3g} ms exceeds the period h = {h * 1e3:g} ms: this controller could not run "
            f"in real time at this h")


make_controller = config_mod.make_controller  # the controller a configuration names (config.py)


def write_trajectory(path: Path, log) -> None:
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "x", "y", "theta", "p_y", "face", "v_n", "v_t", "family", "plant_mode", "tick_ms", "fallback"])
        for k in log.ticks:  # face: numbered from 1, as everything a user sees (Tick.face counts from 0)
            w.writerow([f"{k.t:.4f}", *(f"{v:.9g}" for v in k.x), k.face + 1, *(f"{v:.9g}" for v in k.u),
                        k.family, k.plant_mode, f"{k.tick_s * 1e3:.4f}", k.fallback or ""])


def format_summary(s: dict) -> str:
    success = str(s["success"])
    if s.get("success_unmet"):
        success += ": " + "; ".join(s["success_unmet"])
    rows = [("scenario", s["scenario"]), ("mode / solver", f"{s['mode']} / {s['solver']}"),
            ("success", success)]
    if s.get("success_rule"):
        rows.append(("success rule", s["success_rule"]))
    rows += [("stop", s["stop_reason"]), ("contact lost", s["contact_lost"]),
             ("simulated", _simulated(s))]
    if s["scenario"] == "line":
        e = s["final_error"]
        if s.get("perturbed_at_s") is None:
            settle = "no perturbation happened (the slider never reached perturb_at_x)"
        elif s["settle_time_s"] is None:
            settle = f"not settled after the perturbation at t = {s['perturbed_at_s']:.2f} s"
        else:
            settle = f"{s['settle_time_s']:.2f} s after the perturbation"
        rows += [("final error", f"x {e['x'] * 1e3:+.2f} mm, y {e['y'] * 1e3:+.2f} mm, theta {e['theta_deg']:+.2f} deg"),
                 ("settle time", settle)]
    elif s["scenario"] == "track":
        from .simulation.track import track_rows

        rows += track_rows(s)
    else:
        rows += goal_rows(s)
    if s.get("obstacles") and s["scenario"] != "track":
        rows.append(("clearance", f"min {s['min_clearance_m'] * 1e3:.1f} mm in closed loop (planned "
                                  f"{s['planned_min_clearance_m'] * 1e3:.1f} mm, margin {s['margin_m'] * 1e3:g} mm)"
                                  + (" COLLISION" if s["collided"] else "")))
    tm = s["tick_ms"]
    if tm["median"] is not None:
        rows.append(("tick time", f"median {tm['median']:.3f} ms, p95 {tm['p95']:.3f} ms, max {tm['max']:.3f} ms "
                                  f"(period {s['h_s'] * 1e3:.0f} ms)"))
    lm = s.get("learn_ms")
    if lm and lm["median"] is not None:
        rows.append(("learning", f"median {lm['median']:.3f} ms, max {lm['max']:.3f} ms per period, after the "
                                 f"input went out (the estimates' update, apart from the tick)"))
    if s.get("plant"):
        pm = s.get("plant_step_ms") or {}
        rows.append(("plant", s["plant"] + (f"; its step: median {pm['median']:.2f} ms per period, apart from "
                                            f"the tick" if pm.get("median") is not None else "")))
    if s.get("adapt"):
        ad = s["adapt"]
        if ad.get("estimate_c", True):
            rows.append(("c estimate", f"model {ad['c_model_m'] * 1e3:.1f} mm, final {ad['c_final_m'] * 1e3:.1f} mm "
                                       f"(range {ad['c_min_m'] * 1e3:.1f}-{ad['c_max_m'] * 1e3:.1f} mm, "
                                       f"{ad['samples']} samples)"))
        if ad.get("push_error_final") is not None:
            D = ad["push_error_final"]  # rows along, across, turn; columns per v_n, v_t, v_n p_y
            def signed(v):  # no "-0.0"
                return f"{round(v, 1) + 0.0:+.1f}"

            rows.append(("model error", f"estimated per m pushed at the end: turn {signed(math.degrees(D[2][1]))} deg and "
                                        f"across {signed(D[1][1] * 1e3)} mm along the face, turn "
                                        f"{signed(math.degrees(D[2][0]))} deg into it ({ad['push_error_samples']} samples; "
                                        f"the MPC predicts with it)"))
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
    if "miqp_proven" in s:
        rows.append(("MIQP ticks proven / limited", f"{s['miqp_proven']} / {s['miqp_limited']}"))
    width = max(len(r[0]) for r in rows)
    return "\n".join(f"  {k:<{width}}  {v}" for k, v in rows)


def _simulated(s: dict) -> str:
    text = f"{s['time_s']:.2f} s, {s['ticks']} ticks"
    h, duration = s.get("h_s"), s.get("duration_s")
    if h is not None:
        text += f" of {h * 1e3:g} ms"
        if duration is not None and s["stop_code"] == "duration" and abs(s["ticks"] * h - duration) > 1e-9 * duration:
            text += f" (duration {duration:g} s rounded up to whole periods)"
    return text


def goal_rows(s: dict) -> list:
    """Summary rows of the targets / poses scenarios: each goal, the rest error, planning."""
    kind = "targets" if s["scenario"] == "targets" else "poses"
    tol = f"{s['tolerance_m'] * 1e3:g} mm" + (f" / {s['angle_tolerance_deg']:g} deg" if kind == "poses" else "")
    rows = [(f"{kind} reached", f"{s['goals_reached']} / {len(s['goals'])} within {tol} "
                                f"(reference: {s['reference']})")]
    for i, g in enumerate(s["goals"]):
        where = ", ".join(f"{v:g}" for v in g["goal"])
        if g["reached"]:
            what = f"reached at {g['t_s']:.2f} s, {g['position_error_m'] * 1e3:.2f} mm"
            if g.get("angle_error_deg") is not None:
                what += f", {g['angle_error_deg']:.2f} deg"
        else:
            what = "NOT reached"
        rows.append((f"  goal {i + 1} ({where})", what))
    fe = s.get("final_error")
    if fe:
        state = "at rest at the last goal" if fe["at_rest"] else f"heading for goal {fe['goal']}"
        rows.append(("final error", f"{fe['position_m'] * 1e3:.2f} mm" +
                     ("" if fe["angle_deg"] is None else f", {fe['angle_deg']:.2f} deg") + f" ({state})"))
    if s["reference"] == "path":
        pm = s["planning_ms"]
        text = f"initial plan {pm['initial']:.1f} ms; {s['replans']} replans"
        if s["replans"]:
            text += f" (median {pm['replan_median']:.1f} ms, max {pm['replan_max']:.1f} ms, at " + \
                ", ".join(f"{e['t_s']:.2f} s" for e in s["replan_events"]) + ")"
        rows.append(("planning", text))
        te = s["tracking_error_mm"]
        if te["max"] is not None:
            rows.append(("off the nominal", f"median {te['median']:.2f} mm, p95 {te['p95']:.2f} mm, max {te['max']:.2f} mm"))
        tn = s["tick_with_nominal_ms"]
        if tn["max"] is not None:
            rows.append(("tick + nominal", f"median {tn['median']:.3f} ms, max {tn['max']:.3f} ms; "
                                           f"{s['ticks_over_period']} ticks over the period"))
    return rows


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        cfg = config_mod.load(args.config, args.overrides, scenario=args.scenario, mode=args.mode, solver=args.solver)
        if args.print_config:
            text = _config_text(cfg, args.print_config)  # all of it, before one byte is printed
    except ValueError as e:
        # --print-config > all.toml: the shell has made all.toml already; say that it stays empty
        nothing = "; nothing was printed" if args.print_config else ""
        print(f"error: {e}{nothing}", file=sys.stderr)
        return 2
    if args.print_config:
        return _print_config(text)
    try:
        from .dynamics import native

        native.check_cache()  # an unsafe build folder: one line, exit 2, before anything is made
        claimed = claim_output_dir(args.out, default_out(cfg), args.overwrite)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    record = {"command": command_record(argv, "pushslider_cg.run"), "settings_changed": settings_changed(cfg)}
    try:
        return _run(cfg, args, claimed, record)
    finally:
        claimed.release()


def _config_text(cfg, fmt: str) -> str:
    """Every setting in force as TOML or JSON; ValueError (nothing printed yet) on any that cannot be written."""
    return cfg.to_toml() if fmt == "toml" else json.dumps(cfg.resolved(), indent=2) + "\n"


def _print_config(text: str) -> int:
    try:
        sys.stdout.write(text)
        sys.stdout.flush()
    except BrokenPipeError:  # e.g. --print-config | head: the reader has all it wanted
        return user_input.stdout_closed_quietly()
    return 0


def _run(cfg, args, claimed, record: dict) -> int:
    out = claimed.path
    from .simulation.plants import make_plant
    from .simulation.simulate import run_closed_loop, summarize, tick_count

    scenario, plant_params = cfg.make_scenario(), cfg.plant_params()
    settings = cfg.mpc_settings()
    warning = long_run_warning(tick_count(scenario.duration, settings.h), settings.h, scenario.duration)
    if warning:
        user_input.warn(warning)
    warning = long_horizon_warning(settings.N, settings.h) if cfg.mode == "fom" else None
    if warning:
        user_input.warn(warning)
    plots = not args.no_plots and user_input.have_matplotlib()
    try:
        controller = make_controller(cfg)
    except ValueError as e:  # e.g. an unsafe build folder (native.UnsafeBuildFolder): nothing was loaded
        print(f"error: {e}", file=sys.stderr)
        return 2
    except RuntimeError as e:  # e.g. the MIQP solver plugin is not available
        print(f"error: {e}", file=sys.stderr)
        return 1
    settings = controller.settings
    try:  # a planned reference with obstacles, or a track reference: planned (and reported) before the run
        from .simulation.track import plan_before_run

        notes = plan_before_run(scenario, cfg.model_params(), settings)
    except ValueError as e:  # no feasible route (planner.PlanningError)
        print(f"error: {e}", file=sys.stderr)
        return 2
    for line in notes:
        print(line, file=sys.stderr)
    plant_settings = cfg.plant_settings()
    plant = make_plant(plant_params, plant_settings)
    controller, plant = config_mod.face_switching(cfg, scenario, controller, plant)  # planner = "faces": per face
    print(f"{cfg.scenario_name} scenario, {cfg.mode} controller ({settings.solver}), N = {settings.N}, "
          f"h = {settings.h} s, plant: {plant_settings.label}; writing to {out}/"
          + (f" ({claimed.note})" if claimed.note else ""), file=sys.stderr)
    progress = Progress(f"{cfg.scenario_name}/{cfg.mode}", enabled=not args.quiet)
    try:
        log = run_closed_loop(scenario, controller, plant, plant_settings.substeps, progress,
                              disturbance=cfg.disturbance_settings())
    except KeyboardInterrupt:  # Ctrl-C: say so in one line, no traceback
        progress.close("interrupted")
        print(f"interrupted (Ctrl-C) after {progress.elapsed:.1f} s; nothing written to {out}/", file=sys.stderr)
        return 130
    progress.close(None if log.stop_code == "duration" else f"ended at t = {log.final_t:.2f} s: {log.stop_reason}")
    # the MIQP is solved by Bonmin; its FOM fallback (and the QP polish) use settings.solver
    solver = settings.solver if cfg.mode == "fom" else (
        f"{controller.miqp.solver} (QPs: osqp)" if controller.miqp.solver == "bnb"
        else f"bonmin (FOM fallback: {settings.solver})")
    summary = summarize(log, scenario, cfg.mode, solver)
    summary["plant"] = plant_settings.label
    if hasattr(controller, "estimator"):
        summary["adapt"] = controller.report()
    summary["h_s"] = settings.h
    summary["duration_s"] = scenario.duration
    summary["p_y_max_m"] = settings.p_y_max
    if hasattr(controller, "miqp_fallbacks"):
        summary["miqp_fallbacks"] = controller.miqp_fallbacks
    if getattr(controller, "bnb", None) is not None:
        summary["miqp_proven"] = controller.miqp_proven
        summary["miqp_limited"] = controller.miqp_limited
    summary["config"] = cfg.resolved()
    summary.update(record)  # the command line and the settings it changed: which run this folder holds
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    write_trajectory(out / "trajectory.csv", log)
    written = ["summary.json", "trajectory.csv"]
    if plots:
        written += _plots(log, summary, scenario, plant_params, out)
    if args.animate:  # checked before the run (AnimateOption)
        from .report.animation import animate_run

        written.append(animate_run(args.animate, out, log, summary, scenario, plant_params))
    print(format_summary(summary))
    print(f"  wrote {', '.join(written)} to {out}/")
    if not args.no_plots and not plots:
        print(f"note: {user_input.PLOT_HINT}", file=sys.stderr)
    warning = slow_tick_warning(summary)
    if warning:
        user_input.warn(warning)
    return 0  # the run completed; whether the controller succeeded is in the summary


def _plots(log, summary, scenario, slider, out) -> list[str]:
    from .report.plots import make_plots

    try:
        return [p.name for p in make_plots(log, summary, scenario, slider, out)]
    except Exception as e:  # noqa: BLE001 - the run is done and written: a figure must not lose it
        user_input.warn(f"the figures were not drawn ({type(e).__name__}: {e}); summary.json and "
                        f"trajectory.csv are written")
        return []


if __name__ == "__main__":
    sys.exit(main())
