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
import csv
import itertools
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

from . import config as config_mod
from . import user_input
from . import sweep_engines
from .progress import ProgressBar
from .simulation.scenarios import SCENARIOS

EXAMPLES = """\
examples:
  python -m pushslider_cg.sweep --scenario line --runs 200 --workers 2 --seed 1 --out runs/sweep-line
  python -m pushslider_cg.sweep --scenario targets --runs 200 --workers 2 --seed 1
  python -m pushslider_cg.sweep --design grid --levels 5 --perturb-max 0 0.01 15 0 --mu-p-mismatch 0.5
  python -m pushslider_cg.sweep --noise-std 0 0.001 1 0 --delay-ticks 2 --pushes-rate-hz 0.3 --runs 100
  python -m pushslider_cg.sweep --runs 20000 --engine dask --scheduler tcp://HOST:8786 --out runs/big
  python -m pushslider_cg.sweep --runs 20000 --engine dask --scheduler tcp://HOST:8786 --out runs/big --resume
"""

DEFAULT_PERTURB_MAX = (0.0, 0.02, 30.0, 0.01)
NOMINAL_VECTOR_NAMES = ("x", "y", "theta_deg", "p_y")
MISMATCH_KEYS = (("mu_p", "mu_p_mismatch"), ("mu_g", "mu_g_mismatch"), ("c", "c_mismatch"))
GOAL_SCENARIOS = ("targets", "poses")  # goal lists drawn per run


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
                    help="dask: submit to the running Dask scheduler at ADDRESS (tcp://host:port) instead of "
                         "starting a LocalCluster of --workers processes")
    ap.add_argument("--resume", action="store_true",
                    help="continue the sweep in --out: same design (checked against design.json), "
                         "only the runs missing from runs.csv")
    ap.add_argument("--seed", type=int, default=0, help="master seed (default 0)")
    ap.add_argument("--out", type=Path, default=None,
                    help="output folder (default runs/sweep-<scenario>-<solver>, e.g. runs/sweep-line-osqp)")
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
    for name in ("mu_p_mismatch", "mu_g_mismatch", "c_mismatch"):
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


# ----------------------------------------------------------------------------
# conditions of each run
# ----------------------------------------------------------------------------
def random_targets(rng: np.random.Generator, n: int, start=(0.0, 0.0), heading: float = 0.0) -> list:
    """n targets in reach (see the module docstring), rounded to 0.1 mm."""
    pos, head, out = np.array(start, float), heading, []
    for k in range(n):
        d, turn = (rng.uniform(0.15, 0.30), rng.uniform(-30, 30)) if k == 0 else \
            (rng.uniform(0.08, 0.22), rng.uniform(-150, 150))
        head += math.radians(turn)
        pos = pos + d * np.array([math.cos(head), math.sin(head)])
        out.append([round(float(pos[0]), 4), round(float(pos[1]), 4)])
    return out


def _factors(a) -> dict:
    """Name -> half-range of every varied scalar factor."""
    f = {}
    for name, vec in (("perturb", a.perturb_max), ("x0", a.x0_max)):
        for comp, v in zip(NOMINAL_VECTOR_NAMES, vec):
            f[f"{name}_{comp}"] = v
    for _, opt in MISMATCH_KEYS:
        f[opt] = getattr(a, opt)
    return {k: v for k, v in f.items() if v > 0}


def make_conditions(a) -> list[dict]:
    """The conditions of every run, from the options and the seed alone."""
    factors = _factors(a)
    if a.design == "grid":
        names = list(factors)
        grid = list(itertools.product(*[np.linspace(-factors[k], factors[k], a.levels) for k in names]))
        points = [dict(zip(names, map(float, g))) for g in grid for _ in range(a.repeats)]
    else:
        points = [None] * a.runs
    children = np.random.SeedSequence(a.seed).spawn(len(points))
    conds = []
    for i, (pt, child) in enumerate(zip(points, children)):
        rng = np.random.default_rng(child)
        if pt is None:  # random design: each factor uniform in [-max, max]
            pt = {k: float(rng.uniform(-v, v)) for k, v in factors.items()}
        c = {"run": i, "seed": int(child.generate_state(1)[0] & 0x7FFFFFFF)}
        for name in ("perturb", "x0"):
            c[name] = [round(pt.get(f"{name}_{comp}", 0.0), 9) for comp in NOMINAL_VECTOR_NAMES]
        for _, opt in MISMATCH_KEYS:
            c[opt] = round(pt.get(opt, 0.0), 9)
        if a.scenario in GOAL_SCENARIOS:
            c["perturb_at_s"] = round(float(rng.uniform(*a.perturb_window)), 4)
            c["targets"] = None if a.fixed_targets else random_targets(rng, a.n_targets)
            if a.scenario == "poses" and c["targets"] is not None:  # each with a random heading
                c["targets"] = [[x, y, round(float(rng.uniform(-180.0, 180.0)), 1)] for x, y in c["targets"]]
        elif a.scenario == "track":  # the perturbation at a random time of the reference (track.py)
            c["perturb_at_s"] = round(float(rng.uniform(*a.perturb_window)), 4)
        conds.append(c)
    return conds


def run_config(base: dict, scenario: str, cond: dict, a_disturbance: dict) -> config_mod.RunConfig:
    """The validated RunConfig of one run: the base sections with the run's conditions."""
    sec = {k: dict(v) for k, v in base.items()}
    if scenario in GOAL_SCENARIOS:
        if cond.get("targets") is not None:
            sec["scenario"][scenario] = cond["targets"]  # the goal list: "targets" or "poses"
        if any(cond["perturb"]):
            sec["scenario"]["perturbation"] = cond["perturb"]
            sec["scenario"]["perturb_at_s"] = cond["perturb_at_s"]
    elif scenario == "track":
        if any(cond["perturb"]):
            sec["scenario"]["perturbation"] = cond["perturb"]
            sec["scenario"]["perturb_at_s"] = cond["perturb_at_s"]
    else:
        sec["scenario"]["perturbation"] = cond["perturb"]
    if any(cond["x0"]):
        base_x0 = sec["scenario"].get("x0", (0.0, 0.0, 0.0, 0.0))
        sec["scenario"]["x0"] = [float(b) + d for b, d in zip(base_x0, cond["x0"])]
    base_plant = config_mod.RunConfig(plant=dict(base["plant"])).plant_params()
    for key, opt in MISMATCH_KEYS:
        if cond[opt]:
            sec["plant"][key] = getattr(base_plant, key) * (1.0 + cond[opt])
    dist = dict(sec["disturbance"])
    dist.update(a_disturbance)
    if dist:
        dist["seed"] = cond["seed"]
    sec["disturbance"] = dist
    cfg = config_mod.RunConfig(scenario_name=scenario, mode="fom", **sec)
    return cfg.validate()


# ----------------------------------------------------------------------------
# one run (in a worker process)
# ----------------------------------------------------------------------------
ROW_FIELDS = (
    "run", "seed", "perturb_x", "perturb_y", "perturb_theta_deg", "perturb_p_y", "perturb_at_s",
    "x0_x", "x0_y", "x0_theta_deg", "x0_p_y", "mu_p_mismatch", "mu_g_mismatch", "c_mismatch", "plant_mu_p",
    "targets", "success", "stop_code", "stop_reason", "contact_lost", "time_s", "settle_time_s",
    "final_error_x_mm", "final_error_y_mm", "final_error_theta_deg", "targets_reached", "n_targets",
    "completion_time_s", "final_distance_mm", "max_abs_p_y_mm", "fallbacks", "family_failures",
    "pushes_applied", "reference", "goal_errors_mm", "replans", "failed_goal", "tick_ms_median", "tick_ms_max",
    "plan_ms", "replan_ms_max", "tick_nominal_ms_max", "ticks_over_period", "wall_s", "error",
    "track_rms_mm", "track_max_mm", "track_heading_max_deg", "track_lag_ms", "min_clearance_mm")
TIMING_FIELDS = ("tick_ms_median", "tick_ms_max", "plan_ms", "replan_ms_max", "tick_nominal_ms_max",
                 "ticks_over_period", "wall_s")  # the only columns that vary between reruns


def condition_row(cond: dict) -> dict:
    """The columns of a row that the run's conditions alone fix."""
    row = {f"perturb_{c}": v for c, v in zip(NOMINAL_VECTOR_NAMES, cond["perturb"])}
    row.update({f"x0_{c}": v for c, v in zip(NOMINAL_VECTOR_NAMES, cond["x0"])})
    row.update(run=cond["run"], seed=cond["seed"], perturb_at_s=cond.get("perturb_at_s"),
               **{opt: cond[opt] for _, opt in MISMATCH_KEYS})
    return row


def error_row(task, message: str) -> dict:
    """The row of a run that gave no result: it raised, or the workers running it kept dying."""
    row = condition_row(task[2])
    row.update(success=False, stop_code="error", stop_reason=message, error=message)
    return row


def run_one(task) -> dict:
    """Run one closed loop and return its CSV row; never raises (an error is a row)."""
    base, scenario, cond, dist = task
    row = condition_row(cond)
    t0 = time.perf_counter()
    try:
        from .control.fom import FOMController
        from .simulation.plant import Plant
        from .simulation.simulate import run_closed_loop, summarize

        cfg = run_config(base, scenario, cond, dist)
        sc, plant_params, settings = cfg.make_scenario(), cfg.plant_params(), cfg.mpc_settings()
        ctrl = FOMController(cfg.model_params(), settings)
        log = run_closed_loop(sc, ctrl, Plant(plant_params), cfg.plant_substeps(),
                              disturbance=cfg.disturbance_settings())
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


def _mm(v):
    return None if v is None or not math.isfinite(v) else v * 1e3


def failure_story(s: dict) -> str:
    """Which goal a failed targets / poses run missed, and what happened ("" on success)."""
    if s["success"]:
        return ""
    missed = next((i for i, g in enumerate(s["goals"]) if not g["reached"]), None)
    if missed is None:
        return f"all goals reached, but {s['stop_reason']}"
    fe = s.get("final_error") or {}
    what = f"goal {missed + 1} {s['goals'][missed]['goal']} not reached ({s['stop_reason']}"
    if fe.get("position_m") is not None:
        what += f"; ended {fe['position_m'] * 1e3:.1f} mm from goal {fe['goal']}"
        if fe.get("angle_deg") is not None:
            what += f", {fe['angle_deg']:.1f} deg"
    if s.get("replans"):
        what += f"; {s['replans']} replans"
    return what + ")"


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


class RowWriter:
    """runs.csv written as runs finish, one flushed line per row: a killed sweep keeps every
    finished run.  ``append`` continues an existing file (--resume)."""

    def __init__(self, path: Path, append: bool = False):
        fresh = not append or not path.exists() or path.stat().st_size == 0
        self.file = path.open("w" if fresh else "a", newline="")
        self.writer = csv.DictWriter(self.file, fieldnames=ROW_FIELDS)
        if fresh:
            self.writer.writeheader()
            self.file.flush()

    def write(self, row: dict) -> None:
        self.writer.writerow({k: _cell(row.get(k)) for k in ROW_FIELDS})
        self.file.flush()

    def close(self) -> None:
        self.file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def write_rows(path: Path, rows) -> None:
    with RowWriter(path) as w:
        for r in rows:
            w.write(r)


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, list):
        return json.dumps(v)
    if isinstance(v, str):  # one row, one line: a resumed runs.csv is cut at its last complete line
        return v.replace("\r", " ").replace("\n", " ")
    return v


def _value(text: str):
    """A runs.csv cell back as the value it was written from (floats at 6 significant digits)."""
    if text == "":
        return None
    if text in ("True", "False"):
        return text == "True"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def read_rows(path: Path) -> list[dict]:
    """The rows of runs.csv, typed, for the aggregate and the figure."""
    with path.open(newline="") as f:
        return [{k: _value(v) for k, v in r.items()} for r in csv.DictReader(f)]


def drop_partial_line(path: Path) -> None:
    """Cut runs.csv after its last complete line (a sweep killed while writing a row)."""
    with path.open("r+b") as f:
        end = f.seek(0, 2)
        pos = end
        while pos > 0:
            start = max(0, pos - 65536)
            f.seek(start)
            chunk = f.read(pos - start)
            i = chunk.rfind(b"\n")
            if i >= 0:
                pos = start + i + 1
                break
            pos = start
        if pos < end:
            f.truncate(pos)


def finished_runs(path: Path, n_runs: int) -> tuple[set, int]:
    """Run ids already in runs.csv and how many of them failed (--resume); ValueError when the
    file is not rows of this sweep."""
    if not path.exists():
        return set(), 0
    drop_partial_line(path)
    done, failed = set(), 0
    with path.open(newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            return done, failed
        if header != list(ROW_FIELDS):
            raise ValueError(f"--resume: {path} has other columns than this version writes; "
                             f"start the sweep in a new --out folder")
        ok_col = ROW_FIELDS.index("success")
        for rec in reader:
            if len(rec) != len(ROW_FIELDS) or not rec[0].isdigit() or int(rec[0]) >= n_runs:
                raise ValueError(f"--resume: line {reader.line_num} of {path} is not a row of this sweep "
                                 f"({n_runs} runs): {','.join(rec)[:60]!r}")
            if int(rec[0]) not in done:
                done.add(int(rec[0]))
                failed += rec[ok_col] != "True"
    return done, failed


def sort_rows(path: Path) -> None:
    """Rewrite runs.csv in run order (rows arrive in finish order), one row per run id; it
    holds only each row's offset, not the rows."""
    index: dict[int, tuple[int, int]] = {}
    rows = 0
    with path.open("rb") as f:
        header = f.readline()
        while True:
            offset, line = f.tell(), f.readline()
            if not line:
                break
            rows += 1
            index.setdefault(int(line.split(b",", 1)[0]), (offset, len(line)))
        order = sorted(index)
        if rows == len(index) and order == list(index):
            return
        tmp = path.with_name(path.name + ".tmp")
        with tmp.open("wb") as g:
            g.write(header)
            for run in order:
                offset, size = index[run]
                f.seek(offset)
                g.write(f.read(size))
    os.replace(tmp, path)


# ----------------------------------------------------------------------------
# aggregate
# ----------------------------------------------------------------------------
def _pct(values) -> dict:
    v = np.array([x for x in values if x is not None and math.isfinite(x)], float)
    if v.size == 0:
        return {"n": 0, "p50": None, "p90": None, "max": None}
    return {"n": int(v.size), "p50": float(np.percentile(v, 50)), "p90": float(np.percentile(v, 90)),
            "max": float(v.max())}


def wilson(k: int, n: int, z: float = 1.96) -> list:
    """95 % Wilson score interval of a success rate k / n."""
    if n == 0:
        return [None, None]
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    w = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return [max(0.0, c - w), min(1.0, c + w)]


def _bins(rows, key: str, half: float, n_bins: int = 6) -> list:
    if half <= 0:
        return []
    edges = np.linspace(-half, half, n_bins + 1)
    out = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = [r for r in rows if lo <= r[key] < hi or (hi == edges[-1] and r[key] == hi)]
        k = sum(bool(r["success"]) for r in sel)
        out.append({"range": [float(lo), float(hi)], "runs": len(sel), "succeeded": k,
                    "success_rate": k / len(sel) if sel else None, "ci95": wilson(k, len(sel))})
    return out


FAILURE_FIELDS = ("run", "perturb_y", "perturb_theta_deg", "perturb_p_y", "perturb_at_s", "mu_p_mismatch",
                  "stop_code", "stop_reason", "settle_time_s", "final_error_y_mm", "final_error_theta_deg",
                  "targets_reached", "final_distance_mm", "max_abs_p_y_mm", "fallbacks", "targets", "goal_errors_mm",
                  "replans", "failed_goal", "error")


def aggregate(rows: list[dict], scenario: str, options: dict) -> dict:
    n = len(rows)
    ok = [r for r in rows if r["success"]]
    agg = {
        "scenario": scenario, "runs": n, "options": options,
        "success": {"count": len(ok), "rate": len(ok) / n if n else None, "ci95": wilson(len(ok), n)},
        "contact_losses": sum(bool(r.get("contact_lost")) for r in rows),
        "runs_with_fallbacks": sum(bool(r.get("fallbacks")) for r in rows),
        "fallback_ticks": sum(int(r.get("fallbacks") or 0) for r in rows),
        "family_failures": sum(int(r.get("family_failures") or 0) for r in rows),
        "errors": sum(bool(r.get("error")) for r in rows),
        "stop_codes": dict(sorted(_count(r["stop_code"] for r in rows).items())),
    }
    if scenario == "line":
        agg["settle_time_s"] = {"successful": _pct(r["settle_time_s"] for r in ok),
                                "all_settled": _pct(r.get("settle_time_s") for r in rows)}
        agg["final_error"] = {
            "abs_y_mm": {"successful": _pct(abs(r["final_error_y_mm"]) for r in ok),
                         "all": _pct(_abs(r.get("final_error_y_mm")) for r in rows)},
            "abs_theta_deg": {"successful": _pct(abs(r["final_error_theta_deg"]) for r in ok),
                              "all": _pct(_abs(r.get("final_error_theta_deg")) for r in rows)},
        }
    elif scenario == "track":
        agg["track"] = {"rms_mm": _pct(r.get("track_rms_mm") for r in rows),
                        "max_mm": _pct(r.get("track_max_mm") for r in rows),
                        "heading_max_deg": _pct(r.get("track_heading_max_deg") for r in rows),
                        "lag_ms": _pct(_abs(r.get("track_lag_ms")) for r in rows),
                        "min_clearance_mm": _pct(r.get("min_clearance_mm") for r in rows),
                        "plan_ms": _pct(r.get("plan_ms") for r in rows)}
        agg["final_distance_mm"] = {"all": _pct(r.get("track_max_mm") for r in rows)}
    else:
        agg["completion_time_s"] = {"successful": _pct(r["completion_time_s"] for r in ok)}
        agg["final_distance_mm"] = {"successful": _pct(r["final_distance_mm"] for r in ok),
                                    "all": _pct(r.get("final_distance_mm") for r in rows)}
        agg["targets_reached"] = dict(sorted(_count(r.get("targets_reached") for r in rows).items(),
                                             key=lambda kv: (kv[0] is None, kv[0] or 0)))
        planned = [r for r in rows if r.get("reference") == "path"]
        if planned:
            agg["planning"] = {
                "replans": sum(int(r.get("replans") or 0) for r in planned),
                "runs_with_replans": sum(bool(r.get("replans")) for r in planned),
                "plan_ms": _pct(r.get("plan_ms") for r in planned),
                "replan_ms_max": _pct(r.get("replan_ms_max") for r in planned),
                "tick_with_nominal_ms_max": _pct(r.get("tick_nominal_ms_max") for r in planned),
                "ticks_over_period": sum(int(r.get("ticks_over_period") or 0) for r in planned)}
    if any(r.get("min_clearance_mm") is not None for r in rows):  # obstacles: the smallest clearance of each run
        clear = [r["min_clearance_mm"] for r in rows if r.get("min_clearance_mm") is not None]
        agg["min_clearance_mm"] = {**_pct(clear), "min": min(clear)}
        agg["collisions"] = sum(c <= 0 for c in clear)
    agg["by_mu_p_mismatch"] = _bins(rows, "mu_p_mismatch", options.get("mu_p_mismatch", 0.0))
    agg["failures"] = [{k: r.get(k) for k in FAILURE_FIELDS if r.get(k) not in (None, "")}
                       for r in rows if not r["success"]][:40]
    return agg


def _abs(v):
    return None if v is None else abs(v)


def _count(values) -> dict:
    out: dict = {}
    for v in values:
        out[v] = out.get(v, 0) + 1
    return out


# ----------------------------------------------------------------------------
# figure
# ----------------------------------------------------------------------------
def plot(rows: list[dict], agg: dict, path: Path) -> Path:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    scenario = agg["scenario"]
    fig = Figure(figsize=(11, 8), layout="constrained")
    FigureCanvasAgg(fig)
    (a1, a2), (a3, a4) = fig.subplots(2, 2)
    rate = agg["success"]["rate"]
    fig.suptitle(f"FOM robustness sweep, scenario '{scenario}': {agg['success']['count']} / {agg['runs']} runs "
                 f"succeeded ({100 * rate:.1f} %)", fontsize=12)
    ok = np.array([bool(r["success"]) for r in rows])
    mis = np.array([100 * r["mu_p_mismatch"] for r in rows])

    bins = agg["by_mu_p_mismatch"]
    if bins:
        centres = [50 * (b["range"][0] + b["range"][1]) for b in bins]
        width = 100 * (bins[0]["range"][1] - bins[0]["range"][0]) * 0.85
        rates = [100 * (b["success_rate"] or 0) for b in bins]
        lo = [100 * (b["success_rate"] - b["ci95"][0]) if b["runs"] else 0 for b in bins]
        hi = [100 * (b["ci95"][1] - b["success_rate"]) if b["runs"] else 0 for b in bins]
        a1.bar(centres, rates, width=width, color="tab:green", alpha=0.7, yerr=[lo, hi], capsize=3,
               label="success rate (95 % Wilson interval)")
        for c, b, r in zip(centres, bins, rates):
            a1.text(c, 2, f"n={b['runs']}", ha="center", va="bottom", fontsize=8)
        a1.set_xlabel("plant mu_p mismatch [%] (controller's model: configured mu_p)")
    else:
        a1.bar([0], [100 * rate], color="tab:green", alpha=0.7)
        a1.set_xlabel("(mu_p not varied)")
    a1.set_ylim(0, 105)
    a1.set_ylabel("success [%]")
    a1.set_title("Success against mu_p mismatch", fontsize=10)

    tkey, tlabel = (("settle_time_s", "settle time after the perturbation [s]") if scenario == "line"
                    else ("completion_time_s", "time to reach all targets [s]"))
    t = np.array([r.get(tkey) if r.get(tkey) is not None else np.nan for r in rows], float)
    a2.scatter(mis[ok], t[ok], s=12, color="tab:blue", label="succeeded")
    if (~ok).any():
        top = 1.08 * np.nanmax(t) if np.isfinite(t).any() else 1.0
        a2.scatter(mis[~ok], np.where(np.isfinite(t[~ok]), t[~ok], top), marker="x", color="tab:red",
                   label="failed (at the top when never settled / finished)")
    a2.set_xlabel("plant mu_p mismatch [%]")
    a2.set_ylabel(tlabel)
    a2.legend(fontsize=8)
    a2.set_title(tlabel.split(" [")[0].capitalize(), fontsize=10)

    py = np.array([r["perturb_y"] * 1e3 for r in rows])
    pth = np.array([r["perturb_theta_deg"] for r in rows])
    ppy = np.array([r["perturb_p_y"] * 1e3 for r in rows])
    lim = max(float(np.abs(ppy).max()), 1e-3)
    style = dict(c=None, cmap="coolwarm", vmin=-lim, vmax=lim)
    sc = a3.scatter(py[ok], pth[ok], **{**style, "c": ppy[ok]}, s=14, marker="o", label="succeeded")
    if (~ok).any():
        a3.scatter(py[~ok], pth[~ok], **{**style, "c": ppy[~ok]}, s=70, marker="X", edgecolors="k",
                   linewidths=0.8, label="failed")
    fig.colorbar(sc, ax=a3, label="perturbation p_y [mm]")
    a3.set_xlabel("perturbation y [mm]")
    a3.set_ylabel("perturbation theta [deg]")
    a3.legend(fontsize=8)
    a3.set_title("Perturbations (each run)", fontsize=10)

    if scenario == "line":
        e = np.array([abs(r["final_error_y_mm"]) if r.get("final_error_y_mm") is not None else np.nan
                      for r in rows])
        elabel, limit, limit_label = "|final y error| [mm]", 1.0, "success needs < 1 mm (and |theta| < 1 deg)"
    else:
        e = np.array([r["final_distance_mm"] if r.get("final_distance_mm") is not None else np.nan for r in rows])
        elabel = "final distance to the current target [mm]"
        limit = 1e3 * agg["options"]["base_config"]["scenario"]["tolerance"]
        limit_label = f"target tolerance {limit:g} mm"
    fin = np.isfinite(e)
    order = np.argsort(np.where(fin, e, np.inf))
    ev = np.maximum(e[order], 1e-3)
    frac = np.arange(1, len(rows) + 1) / len(rows)
    a4.step(ev[fin[order]], frac[fin[order]], where="post", color="tab:blue", label="all runs")
    bad = ~ok[order] & fin[order]
    if bad.any():
        a4.scatter(ev[bad], frac[bad], marker="x", color="tab:red", zorder=3, label=f"failed ({(~ok).sum()})")
    a4.axvline(limit, color="0.4", ls="--", lw=1, label=limit_label)
    a4.set_xscale("log")
    a4.set_xlabel(elabel + " (log)")
    a4.set_ylabel("fraction of all runs")
    a4.legend(fontsize=8)
    a4.set_title("Final error, cumulative", fontsize=10)
    fig.savefig(path, dpi=110)
    return path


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
        out = a.out or Path("runs") / f"sweep-{a.scenario}-{base_cfg.mpc_settings().solver}"
        options = {"design": a.design, "runs": len(conds), "seed": a.seed, "workers": a.workers,
                   "perturb_max": list(a.perturb_max), "x0_max": list(a.x0_max),
                   "mu_p_mismatch": a.mu_p_mismatch, "mu_g_mismatch": a.mu_g_mismatch, "c_mismatch": a.c_mismatch,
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
        engine = sweep_engines.make_engine(a.engine, min(a.workers, max(1, len(todo))), a.scheduler)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    try:
        user_input.check_output_dir(out, "--out")
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    plots = not a.no_plot and user_input.have_matplotlib()
    if not a.resume:
        (out / "design.json").write_text(json.dumps(design, indent=2) + "\n")
    options["engine"] = a.engine
    again = f" ({len(done)} already in runs.csv)" if a.resume else ""
    print(f"{a.scenario} sweep: {len(conds)} runs{again}, seed {a.seed}; writing to {out}/", file=sys.stderr)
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
    (out / "aggregate.json").write_text(json.dumps(agg, indent=2) + "\n")
    written = ["runs.csv", "aggregate.json"]
    if plots:
        plot(rows, agg, out / "sweep.png")
        written.append("sweep.png")
    print(format_aggregate(agg))
    print(f"  wrote {', '.join(written)} to {out}/")
    if not a.no_plot and not plots:
        print(f"note: {user_input.PLOT_HINT}", file=sys.stderr)
    return 0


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


DESIGN_EXCLUDED = ("workers", "engine")  # how a sweep runs, not which runs it has


def design_of(scenario: str, options: dict) -> dict:
    """What fixes the rows of a sweep (design.json; --resume checks it), as JSON values."""
    design = {"scenario": scenario, **{k: v for k, v in options.items() if k not in DESIGN_EXCLUDED}}
    return json.loads(json.dumps(design))


def design_differences(old: dict, new: dict, prefix: str = "") -> list[str]:
    """'key new (the sweep has old)' for every setting that differs, nested keys as a.b."""
    out = []
    for k in sorted(set(old) | set(new), key=str):
        o, n = old.get(k, "(none)"), new.get(k, "(none)")
        if isinstance(o, dict) and isinstance(n, dict):
            out += design_differences(o, n, f"{prefix}{k}.")
        elif o != n:
            out.append(f"{prefix}{k} {json.dumps(n)} (the sweep has {json.dumps(o)})")
    return out


def resume_state(out: Path, design: dict, n_runs: int) -> tuple[set, int]:
    """The runs already done in ``out`` and how many failed; ValueError when ``out`` holds no
    sweep or another design."""
    path = out / "design.json"
    if not path.exists():
        raise ValueError(f"--resume: {out} holds no sweep to continue (no design.json)")
    try:
        stored = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ValueError(f"--resume: {path} is not JSON ({e})") from None
    diffs = design_differences(stored, design)
    if diffs:
        more = f"; and {len(diffs) - 2} more" if len(diffs) > 2 else ""
        raise ValueError(f"--resume: the options differ from the sweep in {out}: {'; '.join(diffs[:2])}{more}")
    return finished_runs(out / "runs.csv", n_runs)


def format_aggregate(agg: dict) -> str:
    s = agg["success"]
    lo, hi = s["ci95"]
    lines = [f"  runs           {agg['runs']}",
             f"  success        {s['count']} / {agg['runs']} = {100 * s['rate']:.1f} % "
             f"(95 % interval {100 * lo:.1f}-{100 * hi:.1f} %)"]

    def p(d, unit):
        return "none" if not d["n"] else f"p50 {d['p50']:.3g}, p90 {d['p90']:.3g}, max {d['max']:.3g} {unit} (n = {d['n']})"

    if agg["scenario"] == "line":
        lines += [f"  settle time    {p(agg['settle_time_s']['successful'], 's')}",
                  f"  final |y|      {p(agg['final_error']['abs_y_mm']['all'], 'mm')}",
                  f"  final |theta|  {p(agg['final_error']['abs_theta_deg']['all'], 'deg')}"]
    elif agg["scenario"] == "track":
        tr = agg["track"]
        lines += [f"  RMS error      {p(tr['rms_mm'], 'mm')} (vs the reference, after 2 s)",
                  f"  max error      {p(tr['max_mm'], 'mm')}",
                  f"  heading max    {p(tr['heading_max_deg'], 'deg')}",
                  f"  |time lag|     {p(tr['lag_ms'], 'ms')}"]
    else:
        lines += [f"  completion     {p(agg['completion_time_s']['successful'], 's')}",
                  f"  final dist.    {p(agg['final_distance_mm']['all'], 'mm')}",
                  f"  targets hit    {agg['targets_reached']}"]
    if "min_clearance_mm" in agg:
        mc = agg["min_clearance_mm"]
        lines.append(f"  min clearance  smallest {mc['min']:.3g} mm; {p(mc, 'mm')}; {agg['collisions']} runs hit one")
    lines += [f"  contact losses {agg['contact_losses']}",
              f"  fallbacks      {agg['fallback_ticks']} ticks in {agg['runs_with_fallbacks']} runs",
              f"  stops          {agg['stop_codes']}",
              f"  errors         {agg['errors']}"]
    return "\n".join(lines)


if __name__ == "__main__":
    from pushslider_cg import sweep as _sweep  # the importable module, so workers can unpickle run_one

    sys.exit(_sweep.main())
