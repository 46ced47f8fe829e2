"""``python -m pushslider_cg.sweep``: Monte Carlo robustness sweeps of the FOM controller.

Many closed-loop runs of one scenario, each under its own sampled conditions: the
scripted perturbation, the initial offset, a plant that differs from the controller's
model (mu_p, mu_g, c), and the disturbances of ``disturbances.py`` (measurement noise,
actuation delay, random pushes).  Runs execute in parallel worker processes (each builds
its own controller and plant), local or on a Dask cluster (``sweep_engines.py``); the
result is one CSV row per run (runs.csv, appended as runs finish, so --resume can continue
a killed sweep; design.json holds what fixes the rows), an aggregate computed from
runs.csv (aggregate.json) and a figure (sweep.png).  Everything is reproducible from
--seed: run i's conditions and disturbance seed come from SeedSequence(seed) child i,
whatever the number of workers or the order they finish in.

Conditions (each factor is drawn uniformly from its range, or, with --design grid,
takes --levels evenly spaced values and the runs are the full factorial):
  * perturbation: each component in [-max, max] (--perturb-max X Y THETA_DEG P_Y); line:
    at x = perturb_at_x as in the paper; targets, poses: at a time drawn from --perturb-window.
  * initial offset x0: each component in [-max, max] (--x0-max).
  * mismatch: the plant's mu_p, mu_g, c are its configured value times (1 + f), f in
    [-F, F] (--mu-p-mismatch, --mu-g-mismatch, --c-mismatch); the controller keeps [model].
  * noise, delay, pushes (--noise-std, --delay-ticks, --pushes-rate-hz, --push-max): the
    same settings for every run, each run with its own seed.
  * targets: unless --fixed-targets, a random set of --n-targets targets "in reach": the
    first 0.15-0.30 m from the start at a bearing within +-30 deg of the slider's heading,
    each next one 0.08-0.22 m from the previous at a turn within +-150 deg of the previous
    leg's direction; poses: the same points, each with a heading uniform in +-180 deg.
    The reference (planned path or the paper's straight line) and the tolerances are base
    settings: --reference paper, --set scenario.tolerance=0.01.

A run succeeds as in ``simulate.summarize``: line, the slider settles after the
perturbation (|y| < 2 mm, |theta| < 2 deg to the end) and ends within 1 mm / 1 deg of the
reference without losing contact; targets and poses, every goal is reached (the row's
failed_goal says which was not, and what happened).
"""
from __future__ import annotations
import argparse
import json
import math
import sys
import time
from pathlib import Path
from . import config as config_mod
from . import user_input
from .sweeps import engines as sweep_engines
from .report.outputs import OutputDir, claim_output_dir, command_record, settings_changed
from .report.progress import ProgressBar
from .simulation.scenarios import SCENARIOS
from .report.sweep_plots import plot
from .sweeps.aggregate import _mm, aggregate, failure_story, format_aggregate
from .sweeps.design import (DEFAULT_PERTURB_MAX, GOAL_SCENARIOS, design_of, make_conditions,
                            run_config)
from .sweeps.rows import RowWriter, condition_row, error_row, read_rows, resume_state, sort_rows


EXAMPLES = """\
examples:
  python -m pushslider_cg.sweep --scenario line --runs 200 --workers 2 --seed 1 --out runs/sweep-line
  python -m pushslider_cg.sweep --scenario targets --runs 200 --workers 2 --seed 1
  python -m pushslider_cg.sweep --design grid --levels 5 --perturb-max 0 0.01 15 0 --mu-p-mismatch 0.5
  python -m pushslider_cg.sweep --noise-std 0 0.001 1 0 --delay-ticks 2 --pushes-rate-hz 0.3 --runs 100
  python -m pushslider_cg.sweep --runs 20000 --engine dask --scheduler tcp://HOST:8786 --out runs/big
  python -m pushslider_cg.sweep --runs 20000 --engine dask --scheduler tcp://HOST:8786 --out runs/big --resume
  python -m pushslider_cg.sweep --runs 20000 --engine dask --scheduler tls://HOST:8786 --tls-ca-file ca.pem \
      --tls-cert client.pem --tls-key client-key.pem --out runs/big
  python -m pushslider_cg.sweep --runs 200 --engine dask --tls-local       # a local cluster over TLS
"""


# ----------------------------------------------------------------------------
# command line
# ----------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m pushslider_cg.sweep", description=__doc__.split("\n\n")[0].split(": ", 1)[1],
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    v4 = dict(nargs=4, type=float, metavar=("X", "Y", "THETA_DEG", "P_Y"))
    ap.add_argument("--scenario", default="line", help=f"one of {', '.join(SCENARIOS)} (default line)")
    ap.add_argument("--design", default="random", help="random (default) or grid")
    ap.add_argument("--runs", type=int, default=200,
                    help="number of runs of the random design (default 200; a grid has levels^factors x repeats)")
    ap.add_argument("--levels", type=int, default=3, help="grid: values per varied factor (default 3)")
    ap.add_argument("--repeats", type=int, default=1, help="grid: runs per grid point, with different seeds")
    ap.add_argument("--workers", type=int, default=2,
                    help="worker processes (default 2; with --engine processes 1 runs in this process)")
    ap.add_argument("--engine", default="processes",
                    help="processes (default: local worker processes) or dask (pip install 'pushslider_cg[dask]')")
    ap.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="dask: submit to the running Dask scheduler at ADDRESS (tls://host:port with the --tls-* "
                         "files; tcp://host:port is unauthenticated) instead of starting a LocalCluster of "
                         "--workers processes")
    ap.add_argument("--tls-ca-file", default=None, metavar="CA.pem",
                    help="dask, tls:// scheduler: the CA certificate the cluster's certificates are signed by")
    ap.add_argument("--tls-cert", default=None, metavar="CERT.pem", help="dask, tls:// scheduler: this client's certificate")
    ap.add_argument("--tls-key", default=None, metavar="KEY.pem",
                    help="dask, tls:// scheduler: this client's private key (unless it is in --tls-cert)")
    ap.add_argument("--tls-local", action="store_true",
                    help="dask, local cluster: run it over TLS with temporary certificates (needs cryptography)")
    ap.add_argument("--resume", action="store_true",
                    help="continue the sweep in --out: same design (checked against design.json), "
                         "only the runs missing from runs.csv")
    ap.add_argument("--seed", type=int, default=0, help="master seed (default 0)")
    ap.add_argument("--out", type=Path, default=None,
                    help="output folder (default runs/sweep-<scenario>-<solver>, e.g. runs/sweep-line-osqp, or the "
                         "first free of runs/sweep-line-osqp-2, -3, ... when it holds an earlier sweep)")
    ap.add_argument("--overwrite", action="store_true",
                    help="start a new sweep in an --out folder that already holds files (default: refused)")
    ap.add_argument("--perturb-max", default=DEFAULT_PERTURB_MAX, **v4,
                    help="perturbation range, each component in [-max, max] (default 0 0.02 30 0.01)")
    ap.add_argument("--perturb-window", nargs=2, type=float, default=(1.0, 8.0), metavar=("T0", "T1"),
                    help="targets: the perturbation happens at a time drawn from [T0, T1] s (default 1 8)")
    ap.add_argument("--x0-max", default=(0.0, 0.0, 0.0, 0.0), **v4,
                    help="initial offset range, each component in [-max, max] (default 0)")
    ap.add_argument("--mu-p-mismatch", type=float, default=0.3, metavar="F",
                    help="plant mu_p = configured mu_p * (1 + f), f in [-F, F] (default 0.3)")
    ap.add_argument("--mu-g-mismatch", type=float, default=0.0, metavar="F", help="same for mu_g (default 0)")
    ap.add_argument("--c-mismatch", type=float, default=0.0, metavar="F",
                    help="same for c = m_max / f_max, i.e. the pressure distribution (default 0)")
    ap.add_argument("--m-mismatch", type=float, default=0.0, metavar="F", help="same for the mass m (default 0)")
    ap.add_argument("--supports", default=None, metavar="S,S",
                    help="each run's plant support drawn from this list (uniform, corners; exact limit surface "
                         "and MuJoCo plants), e.g. corners,uniform (default: the configured one)")
    ap.add_argument("--noise-std", default=(0.0, 0.0, 0.0, 0.0), **v4, help="measurement noise std (default 0)")
    ap.add_argument("--delay-ticks", type=int, default=0, help="actuation delay in control periods (default 0)")
    ap.add_argument("--pushes-rate-hz", type=float, default=0.0, help="rate of random pushes (default 0)")
    ap.add_argument("--push-max", default=(0.0, 0.005, 5.0, 0.0), **v4,
                    help="push range, each component in [-max, max] (default 0 0.005 5 0)")
    ap.add_argument("--fixed-targets", action="store_true",
                    help="targets: keep the configured targets instead of a random set per run")
    ap.add_argument("--n-targets", type=int, default=3, help="targets, poses: goals per random set (default 3)")
    ap.add_argument("--reference", default=None,
                    help="targets, poses: path (default: the planned nominal) or paper (straight to the goal); "
                         "the same as --set scenario.reference=...")
    ap.add_argument("--config", type=Path, default=None, help="TOML base configuration (as for pushslider_cg.run)")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="override one base setting (repeatable)")
    ap.add_argument("--solver", default=None, help="QP solver: osqp (default) or clarabel")
    ap.add_argument("--no-plots", "--no-plot", dest="no_plot", action="store_true", help="skip sweep.png")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap


def _check_options(a) -> None:
    """ValueError naming the option and the value."""
    if isinstance(a.supports, str):
        from .simulation.plants import SUPPORTS

        a.supports = [s.strip() for s in a.supports.split(",") if s.strip()]
        bad = [s for s in a.supports if s not in SUPPORTS]
        if bad or not a.supports:
            raise ValueError(f"--supports takes a comma-separated list of {', '.join(SUPPORTS)}, got {bad or a.supports}")
    if a.scenario not in SCENARIOS:
        raise ValueError(f"unknown scenario {a.scenario!r}; choose one of {list(SCENARIOS)}")
    if a.design not in ("random", "grid"):
        raise ValueError(f"--design must be random or grid, got {a.design!r}")
    for name in ("runs", "levels", "repeats", "workers", "n_targets"):
        if getattr(a, name) < 1:
            raise ValueError(f"--{name.replace('_', '-')} must be >= 1, got {getattr(a, name)}")
    if a.design == "grid" and a.levels < 2:
        raise ValueError(f"--levels must be >= 2 for a grid, got {a.levels}")
    if a.seed < 0:
        raise ValueError(f"--seed must be >= 0, got {a.seed}")
    for name in ("perturb_max", "x0_max", "noise_std", "push_max"):
        for i, v in enumerate(getattr(a, name)):
            if not math.isfinite(v) or v < 0:
                raise ValueError(f"--{name.replace('_', '-')}[{i}] must be finite and >= 0, got {v}")
    for name in ("mu_p_mismatch", "mu_g_mismatch", "c_mismatch", "m_mismatch"):
        v = getattr(a, name)
        if not (math.isfinite(v) and 0 <= v < 1):
            raise ValueError(f"--{name.replace('_', '-')} must be a fraction in [0, 1), got {v}")
    t0, t1 = a.perturb_window
    if not (math.isfinite(t0) and math.isfinite(t1) and 0 <= t0 <= t1):
        raise ValueError(f"--perturb-window must be 0 <= T0 <= T1, got {list(a.perturb_window)}")
    if a.delay_ticks < 0:
        raise ValueError(f"--delay-ticks must be >= 0, got {a.delay_ticks}")
    if not (math.isfinite(a.pushes_rate_hz) and a.pushes_rate_hz >= 0):
        raise ValueError(f"--pushes-rate-hz must be >= 0, got {a.pushes_rate_hz}")


def run_one(task) -> dict:
    """Run one closed loop and return its CSV row; never raises (an error is a row)."""
    base, scenario, cond, dist = task
    row = condition_row(cond)
    t0 = time.perf_counter()
    try:
        from .simulation.plants import make_plant
        from .simulation.simulate import run_closed_loop, summarize

        cfg = run_config(base, scenario, cond, dist)
        sc, plant_params, settings = cfg.make_scenario(), cfg.plant_params(), cfg.mpc_settings()
        plant_settings = cfg.plant_settings()
        cfg.mode = "fom"  # a sweep runs the FOM
        ctrl, plant = config_mod.face_switching(cfg, sc, config_mod.make_controller(cfg),
                                                make_plant(plant_params, plant_settings))
        log = run_closed_loop(sc, ctrl, plant, plant_settings.substeps, disturbance=cfg.disturbance_settings())
        s = summarize(log, sc, "fom", settings.solver)
    except Exception as e:  # noqa: BLE001 - one broken run must not end the sweep
        row.update(success=False, stop_code="error", stop_reason=f"{type(e).__name__}: {e}",
                   error=f"{type(e).__name__}: {e}", wall_s=round(time.perf_counter() - t0, 3))
        return row
    row.update(plant_mu_p=plant_params.mu_p, success=s["success"], stop_code=s["stop_code"],
               stop_reason=s["stop_reason"], contact_lost=s["contact_lost"], time_s=s["time_s"],
               max_abs_p_y_mm=_mm(s["max_abs_p_y_m"]), fallbacks=s["fallbacks"],
               family_failures=sum(ctrl.family_failures.values()),
               pushes_applied=s.get("disturbance", {}).get("pushes_applied", 0),
               tick_ms_median=s["tick_ms"]["median"], tick_ms_max=s["tick_ms"]["max"],
               perturbation_applied=s.get("perturbation_applied"), plant=plant_settings.label,
               c_final_mm=_mm(ctrl.report()["c_final_m"]) if hasattr(ctrl, "report") else None,
               wall_s=round(time.perf_counter() - t0, 3), error="")
    if s.get("min_clearance_m") is not None:  # obstacles (obstacles.py)
        row.update(min_clearance_mm=_mm(s["min_clearance_m"]))
    if scenario == "track":  # errors against the reference after the first 2 s (track.py)
        e = s["error_vs_reference"]
        row.update(track_rms_mm=_mm(e["rms_m"]), track_max_mm=_mm(e["max_m"]),
                   track_heading_max_deg=e["max_heading_deg"], final_distance_mm=_mm(e["max_m"]),
                   track_lag_ms=None if s["time_lag_s"]["median_s"] is None else s["time_lag_s"]["median_s"] * 1e3,
                   plan_ms=s["plan"]["solve_ms"], failed_goal="; ".join(s["success_unmet"]))
    elif scenario == "line":
        e = s["final_error"]
        row.update(settle_time_s=s["settle_time_s"], final_error_x_mm=_mm(e["x"]), final_error_y_mm=_mm(e["y"]),
                   final_error_theta_deg=e["theta_deg"] if math.isfinite(e["theta_deg"]) else None)
    else:
        goals = [g["goal"] for g in s["goals"]]
        row.update(targets=json.dumps(goals), targets_reached=s["goals_reached"],
                   n_targets=len(goals), completion_time_s=s["completion_time_s"],
                   final_distance_mm=_mm(s["final_distance_m"]), reference=s["reference"], replans=s["replans"],
                   goal_errors_mm=json.dumps([None if g["position_error_m"] is None else round(g["position_error_m"] * 1e3, 3)
                                              for g in s["goals"]]),
                   failed_goal=failure_story(s))
        if s["reference"] == "path":
            row.update(plan_ms=s["planning_ms"]["initial"], replan_ms_max=s["planning_ms"]["replan_max"],
                       tick_nominal_ms_max=s["tick_with_nominal_ms"]["max"], ticks_over_period=s["ticks_over_period"])
    return row


# ----------------------------------------------------------------------------
# running many
# ----------------------------------------------------------------------------
class Progress(ProgressBar):
    """Sweep progress: runs done of the total, failures so far, elapsed time and ETA."""

    def __init__(self, label: str, n: int, enabled: bool = True, stream=None, done: int = 0, failed: int = 0):
        super().__init__(label, enabled, stream, every_s=0.1)
        self.n, self.done, self.failed, self.errors = n, done, failed, 0
        self._done_before = done  # runs found by --resume: not part of this session's rate

    def update(self, row: dict) -> None:
        self.done += 1
        self.failed += not row.get("success")
        self.errors += bool(row.get("error"))
        eta = self.elapsed / (self.done - self._done_before) * (self.n - self.done)
        errors = f" ({self.errors} errors)" if self.errors else ""
        self.draw(self.done, self.n, f"{self.done}/{self.n} runs, {self.failed} failed{errors}  "
                                     f"({self.elapsed:.0f} s, ETA {eta:.0f} s) ")


def run_all(tasks, engine, sink, progress: Progress | None = None) -> int:
    """Run every task on the engine (``sweep_engines``); each row goes to ``sink(row)`` the
    moment its run finishes, in finish order.  Returns the number of rows."""
    n = 0
    for row in engine.imap_unordered(run_one, tasks, error_row):
        sink(row)
        n += 1
        progress and progress.update(row)
    return n


# ----------------------------------------------------------------------------
def main(argv=None) -> int:
    a = build_parser().parse_args(argv)
    try:
        _check_options(a)
        overrides = list(a.overrides)
        if a.reference is not None:
            if a.scenario not in GOAL_SCENARIOS:
                raise ValueError(f"--reference applies to the scenarios {list(GOAL_SCENARIOS)}, not {a.scenario!r}")
            overrides.append(f'scenario.reference="{a.reference}"')
        base_cfg = config_mod.load(a.config, overrides, scenario=a.scenario, mode="fom", solver=a.solver)
        base = {s: dict(getattr(base_cfg, s)) for s in config_mod.SECTIONS if s != "miqp"}
        dist = {}
        if any(a.noise_std):
            dist["noise_std"] = list(a.noise_std)
        if a.delay_ticks:
            dist["delay_ticks"] = a.delay_ticks
        if a.pushes_rate_hz:
            dist["pushes_rate_hz"], dist["push_max"] = a.pushes_rate_hz, list(a.push_max)
        conds = make_conditions(a)
        for c in conds:  # every run's configuration is valid before any runs
            run_config(base, a.scenario, c, dist)
        default_out = Path("runs") / f"sweep-{a.scenario}-{base_cfg.mpc_settings().solver}"
        out = a.out or default_out  # --resume continues this folder; a new sweep claims a free one below
        options = {"design": a.design, "runs": len(conds), "seed": a.seed, "workers": a.workers,
                   "perturb_max": list(a.perturb_max), "x0_max": list(a.x0_max),
                   "mu_p_mismatch": a.mu_p_mismatch, "mu_g_mismatch": a.mu_g_mismatch, "c_mismatch": a.c_mismatch,
                   "m_mismatch": a.m_mismatch, "supports": a.supports,
                   "disturbance": dist, "base_config": base_cfg.resolved()}
        if a.design == "grid":
            options.update(levels=a.levels, repeats=a.repeats)
        if a.scenario in GOAL_SCENARIOS:
            options.update(perturb_window_s=list(a.perturb_window),
                           targets="fixed" if a.fixed_targets else f"random sets of {a.n_targets} in reach"
                           + (", random headings" if a.scenario == "poses" else ""))
        design = design_of(a.scenario, options)
        done, failed = resume_state(out, design, len(conds)) if a.resume else (set(), 0)
        todo = [c for c in conds if c["run"] not in done]
        tls = {"ca_file": a.tls_ca_file, "cert": a.tls_cert, "key": a.tls_key, "local": a.tls_local}
        if a.engine != "dask" and any(tls.values()):
            raise ValueError("the --tls-* options need --engine dask")
        security = sweep_engines.dask_security(a.scheduler, **tls) if a.engine == "dask" else None
        engine = sweep_engines.make_engine(a.engine, min(a.workers, max(1, len(todo))), a.scheduler, security)
        from .dynamics import native

        native.check_cache()  # an unsafe build folder: one line, exit 2, before any run
        if a.resume:
            claimed = claim_resumed(out)
        else:
            claimed = claim_output_dir(a.out, default_out, a.overwrite,
                                       holds_hint="to continue the sweep in it, pass --resume")
        out = claimed.path
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    # the record of how this sweep was asked (aggregate.json): not in design.json, which --resume compares
    record = {"command": command_record(argv, "pushslider_cg.sweep"), "settings_changed": settings_changed(base_cfg)}
    try:
        return _run_sweep(a, engine, design, options, record, conds, done, failed, todo, base, dist, claimed)
    finally:
        claimed.release()


def claim_resumed(out: Path) -> OutputDir:
    """--resume: the folder of the sweep to continue (it holds it, so it is not claimed anew)."""
    return OutputDir(user_input.check_output_dir(out, "--out"), created=False)


def _run_sweep(a, engine, design, options, record, conds, done, failed, todo, base, dist, claimed) -> int:
    """Run the missing runs into the claimed folder, then aggregate.json and sweep.png."""
    out = claimed.path
    for w in getattr(engine, "link_warnings", []):  # before anything is sent over the link
        user_input.warn(w)
    plots = not a.no_plot and user_input.have_matplotlib()
    if not a.resume:
        (out / "design.json").write_text(json.dumps(design, indent=2) + "\n")
    options["engine"] = a.engine
    again = f" ({len(done)} already in runs.csv)" if a.resume else ""
    print(f"{a.scenario} sweep: {len(conds)} runs{again}, seed {a.seed}; writing to {out}/"
          + (f" ({claimed.note})" if claimed.note else ""), file=sys.stderr)
    t0 = time.perf_counter()
    if todo:
        status = execute(engine, [(base, a.scenario, c, dist) for c in todo], out / "runs.csv", a.resume,
                         Progress(f"sweep/{a.scenario}", len(conds), enabled=not a.quiet, done=len(done),
                                  failed=failed))
        if status:
            return status
    sort_rows(out / "runs.csv")
    rows = read_rows(out / "runs.csv")
    agg = aggregate(rows, a.scenario, options)
    agg["wall_s"] = round(time.perf_counter() - t0, 2)
    agg = {**record, **agg}  # at the top, as in run's summary.json
    (out / "aggregate.json").write_text(json.dumps(agg, indent=2) + "\n")
    written = ["runs.csv", "aggregate.json"]
    if plots and draw_figure(rows, agg, out / "sweep.png"):
        written.append("sweep.png")
    print(format_aggregate(agg))
    print(f"  wrote {', '.join(written)} to {out}/")
    if not a.no_plot and not plots:
        print(f"note: {user_input.PLOT_HINT}", file=sys.stderr)
    return 0


def draw_figure(rows: list, agg: dict, path: Path) -> bool:
    """sweep.png; a figure that fails is one warning line, never a traceback after the sweep's work
    (runs.csv and aggregate.json are written by then)."""
    try:
        plot(rows, agg, path)
    except Exception as e:  # noqa: BLE001 - the rows are safe on disk: say what failed and go on
        user_input.warn(f"{path.name} not drawn ({type(e).__name__}: {e}); runs.csv and aggregate.json are written")
        return False
    return True


def execute(engine, tasks: list, csv_path: Path, append: bool, progress: Progress) -> int:
    """Run the tasks on the engine, appending rows to runs.csv as they finish; 0, or the exit
    status of a sweep that could not start (2) or was interrupted (130)."""
    try:
        engine.__enter__()  # starts the pool or the cluster, checks the workers
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"  on {engine.describe()}", file=sys.stderr)
    progress.t0 = time.perf_counter()  # the ETA is the runs' rate, not the cluster's start
    for w in getattr(engine, "warnings", list)():
        print(f"  warning: {w}", file=sys.stderr)
    finished = False
    try:
        with RowWriter(csv_path, append=append) as writer:
            run_all(tasks, engine, writer.write, progress)
        finished = True
    except KeyboardInterrupt:
        progress.close()
        print(f"interrupted: {progress.done} of {progress.n} runs are in {csv_path}; "
              f"continue with the same options and --resume", file=sys.stderr)
        return 130
    except sweep_engines.EngineLost as e:
        progress.close()
        print(f"error: {e}; {progress.done} of {progress.n} runs are in {csv_path}; "
              f"continue with the same options and --resume", file=sys.stderr)
        return 1
    finally:
        engine.__exit__(None if finished else KeyboardInterrupt, None, None)
    progress.close()
    if engine.resubmitted:
        print(f"  {engine.resubmitted} runs resubmitted after a worker process died", file=sys.stderr)
    return 0


if __name__ == "__main__":
    from pushslider_cg import sweep as _sweep  # the importable module, so workers can unpickle run_one

    sys.exit(_sweep.main())
