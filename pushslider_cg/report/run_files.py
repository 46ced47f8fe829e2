"""A run as its figures need it, from what a user holds: a ``RunLog`` and the scenario it ran
(the Python API), or a run folder (summary.json and trajectory.csv, as ``python -m
pushslider_cg.run`` writes them); and ``plot_run``, the run command's figures from Python.

A folder's scenario is made again from the settings summary.json records, and its nominal
planned again before the run as the command did (deterministic), so path.png shows the
same plan; replans made during the run are not in the folder and are not drawn.  The CSV
holds the state at each tick, not the one after the last tick: the path ends one period
earlier than the run's own figures.  The ``face`` column (numbered from 1, as printed) says
which face each row's p_y is on; a folder written before it existed reads as face 1 throughout.
"""
from __future__ import annotations

import csv
import json
import math
import pathlib
import re
from dataclasses import dataclass

import numpy as np

from ..dynamics.geometry import shape_of
from ..dynamics.params import SLIDER_KEYS, MPCSettings, SliderParams, settings_from_dict
from ..simulation.simulate import RunLog, Tick, summarize

__all__ = ["plot_run", "RunRecord", "record_of", "require_matplotlib", "MATPLOTLIB_MISSING"]

MATPLOTLIB_MISSING = "matplotlib is not installed: pip install 'pushslider_cg[plot]' to draw figures and animations"
PLANNED = ("targets", "poses", "track")  # scenarios whose nominal is planned before the run


def require_matplotlib() -> None:
    """ModuleNotFoundError with one line saying how to install it, when matplotlib is missing."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise ModuleNotFoundError(MATPLOTLIB_MISSING, name="matplotlib") from None


@dataclass
class RunRecord:
    """What the figures of a run are drawn from."""

    log: RunLog
    summary: dict
    scenario: object
    slider: SliderParams


def record_of(run, scenario=None, slider: SliderParams | None = None, summary: dict | None = None) -> RunRecord:
    """A RunRecord from a RunLog (with the scenario it ran; slider defaults to SliderParams(),
    summary to ``summarize(log, scenario, ...)``) or from a run folder's path."""
    if isinstance(run, RunLog):
        if scenario is None:
            raise ValueError("a RunLog needs the scenario it ran: pass scenario=... (the one given to run_closed_loop)")
        return _from_log(run, scenario, slider, summary)
    if isinstance(run, (str, pathlib.Path)):
        return _from_folder(pathlib.Path(run))
    raise ValueError(f"expected a RunLog or a run folder's path, got {type(run).__name__}")


def _from_log(log: RunLog, scenario, slider, summary) -> RunRecord:
    summary = dict(summary) if summary is not None else summarize(log, scenario, "", "")
    if "h_s" not in summary:  # the command records the period; from Python: the ticks' spacing
        dt = np.diff([k.t for k in log.ticks])
        summary["h_s"] = float(np.median(dt)) if dt.size else 0.03
    return RunRecord(log, summary, scenario, slider or SliderParams())


def _from_folder(folder: pathlib.Path) -> RunRecord:
    if not folder.is_dir():
        raise ValueError(f"run folder {str(folder)!r} does not exist or is not a folder")
    summary = _read_summary(folder / "summary.json")
    config = summary.get("config") or {}
    name = (config.get("run") or {}).get("scenario") or summary.get("scenario")
    from ..simulation.scenarios import make_scenario

    try:
        scenario = make_scenario(name, **(config.get("scenario") or {}))
        plant, model = _slider(config.get("plant") or {}), _slider(config.get("model") or config.get("plant") or {})
    except (ValueError, TypeError) as e:
        raise ValueError(f"{folder / 'summary.json'}: its settings do not make a scenario ({e})") from None
    if name in PLANNED:
        _plan_again(scenario, model, config.get("mpc") or {})
    log = _read_trajectory(folder / "trajectory.csv", name, summary)
    faces = len(shape_of(plant).faces)
    for row, tick in enumerate(log.ticks, start=2):
        if not 0 <= tick.face < faces:
            raise ValueError(f"{folder / 'trajectory.csv'}: face {tick.face + 1} in row {row}, but the slider has "
                             f"{faces} faces (1 to {faces})")
    return RunRecord(log, summary, scenario, plant)


def _read_summary(path: pathlib.Path) -> dict:
    try:
        summary = json.loads(path.read_text())
    except FileNotFoundError:
        raise ValueError(f"{path} is missing: not a folder written by python -m pushslider_cg.run") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ValueError(f"{path} cannot be read as JSON ({e})") from None
    if not isinstance(summary, dict) or "scenario" not in summary:
        raise ValueError(f"{path} is not a run's summary (no 'scenario' key)")
    return summary


def _slider(section: dict) -> SliderParams:
    keys = {k: v for k, v in section.items() if k in SLIDER_KEYS and v is not None}
    if not section.get("c_overridden"):
        keys.pop("c", None)  # computed from a and b, as the run did
    return SliderParams.from_dict(keys, "plant")


def _plan_again(scenario, model: SliderParams, mpc: dict) -> None:
    """The nominal planned before the run, as the run command planned it."""
    from ..simulation.track import plan_before_run

    try:
        plan_before_run(scenario, model, settings_from_dict(MPCSettings, mpc, "mpc"))
    except ValueError:  # settings that no longer plan (another version): figures without the plan
        pass


def _column(header: list[str], name: str) -> tuple[int | None, float]:
    """Index of the column called ``name`` (also with a unit: "theta_rad", "theta [deg]") and
    the factor to SI units and radians."""
    for i, h in enumerate(header):
        m = re.fullmatch(rf"\s*{re.escape(name)}(?:[_ ]*[\[(]?\s*([a-z/]+)\s*[\])]?)?\s*", h.lower())
        if m:
            unit = m.group(1) or ""
            return i, {"deg": math.pi / 180, "mm": 1e-3, "ms": 1.0}.get(unit, 1.0)
    return None, 1.0


def _read_trajectory(path: pathlib.Path, scenario: str, summary: dict) -> RunLog:
    try:
        with path.open(newline="") as f:
            rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    except FileNotFoundError:
        raise ValueError(f"{path} is missing: not a folder written by python -m pushslider_cg.run") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ValueError(f"{path} cannot be read ({e})") from None
    header, rows = (rows[0], rows[1:]) if rows else ([], [])
    cols = {n: _column(header, n) for n in ("t", "x", "y", "theta", "p_y", "face", "v_n", "v_t", "family",
                                            "plant_mode", "tick_ms", "fallback")}
    missing = [n for n in ("t", "x", "y", "theta", "p_y", "v_n", "v_t") if cols[n][0] is None]
    if missing:
        raise ValueError(f"{path}: no column {', '.join(missing)} (header: {','.join(header)})")

    def number(row, n, default=0.0):
        i, factor = cols[n]
        return default if i is None or i >= len(row) or row[i] == "" else float(row[i]) * factor

    def face(row):  # numbered from 1 in the file, from 0 in a Tick; absent (older folders): face 1
        v = number(row, "face", 1.0)
        if v != int(v):
            raise ValueError(f"face {v:g} is not a whole number")
        return int(v) - 1

    def text(row, n, default=""):
        i = cols[n][0]
        return default if i is None or i >= len(row) else row[i]

    log = RunLog(scenario, stop_reason=summary.get("stop_reason", "duration"),
                 stop_code=summary.get("stop_code", "duration"))
    try:
        for r in rows:
            log.ticks.append(Tick(t=number(r, "t"), x=np.array([number(r, n) for n in ("x", "y", "theta", "p_y")]),
                                  u=np.array([number(r, "v_n"), number(r, "v_t")]), family=text(r, "family", "?"),
                                  plant_mode=text(r, "plant_mode", "stick"), tick_s=number(r, "tick_ms") * 1e-3,
                                  costs={}, fallback=text(r, "fallback") or None, face=face(r)))
    except ValueError as e:
        raise ValueError(f"{path}: not a number in row {len(log.ticks) + 2} ({e})") from None
    if log.ticks:
        log.final_t = log.ticks[-1].t
    return log


def plot_run(run, out_dir=None, show: bool = False, *, scenario=None, slider: SliderParams | None = None,
             summary: dict | None = None):
    """The figures of a run, as ``python -m pushslider_cg.run`` draws them (path.png,
    errors.png, families.png, timing.png).

    ``run``: a ``RunLog`` (then ``scenario=`` the scenario it ran; ``slider=`` the plant's
    SliderParams, default SliderParams(); ``summary=`` a ``summarize`` result, else made here)
    or a run folder (summary.json + trajectory.csv).  ``out_dir``: where to write them; by
    default a run folder's own, and nothing for a RunLog.  ``show``: also open them in
    matplotlib's windows (pyplot).  Returns the written paths, or the figures by file name when
    nothing is written.  ValueError on a bad folder or a RunLog without its scenario;
    ModuleNotFoundError (one line) without matplotlib."""
    require_matplotlib()
    rec = record_of(run, scenario, slider, summary)
    from .plots import figures, make_plots

    if out_dir is None and not isinstance(run, RunLog):
        out_dir = run
    if out_dir is None:
        figs = figures(rec.log, rec.summary, rec.scenario, rec.slider)
        result = figs
    else:
        result = make_plots(rec.log, rec.summary, rec.scenario, rec.slider, pathlib.Path(out_dir))
        figs = None
    if show:
        _show(figs or figures(rec.log, rec.summary, rec.scenario, rec.slider))
    return result


def _show(figs: dict) -> None:
    """Open Agg figures in pyplot's windows (only here is pyplot imported)."""
    import matplotlib.pyplot as plt

    for name, fig in figs.items():
        manager = plt.figure(num=name).canvas.manager  # a window, then our figure in it
        manager.canvas.figure = fig
        fig.set_canvas(manager.canvas)
        fig.set_label(name)
    plt.show()
