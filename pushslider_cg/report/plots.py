"""Figures of one closed-loop run: path, tracking errors, chosen families, timing.

``make_plots`` writes four PNGs with matplotlib's Agg canvas.  It builds each
figure as a ``matplotlib.figure.Figure`` and never touches ``pyplot``, so no
global state leaks between calls and no display is needed.  matplotlib is an
optional dependency (the ``plot`` extra) and is only imported here on use.
"""
from __future__ import annotations

import math
import pathlib

import numpy as np

from ..dynamics.angles import wrap
from ..dynamics.params import SliderParams
from ..mpc.families import label as family_label
from ..simulation.simulate import FINAL_THETA_DEG, FINAL_Y_M, SETTLE_THETA_DEG as _SETTLE_THETA_DEG, SETTLE_Y_M, RunLog
from .palette import EVENT_COLOR, FACE_SWITCH_COLOR, PUSHER_COLOR, family_color, goal_index_color, plant_mode_color
from .scene import RunArrays as _Run
from .scene import (break_at_wraps, body_to_world as _body_to_world, draw_goal, draw_relocation, face_count, goal_color,
                    goals_of, pusher_centre, pusher_radius, relocations, scene_span, slider_geometry as _slider_geometry,
                    slider_size, ARROW_FRACTION)
from ..dynamics.geometry import shape_of

__all__ = ["make_plots", "figures", "FIGURE_NAMES"]

DPI = 110
FIGURE_NAMES = ("path.png", "errors.png", "families.png", "timing.png")
SNAPSHOT_SPACING_A = 1.25  # outlines at least this many slider lengths a apart along the way (no smear)
MAX_SNAPSHOTS = 18  # long runs get a wider spacing so outlines stay readable
PLANT_MODES = ("stick", "slide_up", "slide_down", "separate")
SETTLE_Y_MM, SETTLE_THETA_DEG = SETTLE_Y_M * 1e3, _SETTLE_THETA_DEG  # the settle band of ``simulate.summarize``
SUCCESS_Y_MM, SUCCESS_THETA_DEG = FINAL_Y_M * 1e3, FINAL_THETA_DEG  # its success band for the final error


# ----------------------------------------------------------------------------
# public entry point
# ----------------------------------------------------------------------------
def make_plots(log: RunLog, summary: dict, scenario, slider: SliderParams,
               out_dir: pathlib.Path) -> list[pathlib.Path]:
    """Write path.png, errors.png, families.png and timing.png into out_dir; return their paths."""
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for name, fig in figures(log, summary, scenario, slider).items():
        path = out_dir / name
        fig.savefig(path, dpi=DPI)
        written.append(path)
    return written


def figures(log: RunLog, summary: dict, scenario, slider: SliderParams) -> dict:
    """The four figures by file name (matplotlib Figures on an Agg canvas, no pyplot)."""
    run = _Run.from_log(log, summary)
    return {
        "path.png": _path_figure(run, summary, scenario, slider),
        "errors.png": _errors_figure(run, summary, scenario, slider),
        "families.png": _families_figure(run, log, summary),
        "timing.png": _timing_figure(run, log, summary),
    }


# ----------------------------------------------------------------------------
# data helpers
# ----------------------------------------------------------------------------
def _title(summary: dict, what: str) -> str:
    """The figure's title: what, and the scenario, controller, solver and plant the summary names
    (a summary made from Python may not name the controller: that part is left out)."""
    parts = [f"scenario '{summary.get('scenario', '?')}'"]
    parts += [f"{k} {summary[k]}" for k in ("mode", "solver") if summary.get(k)]
    if summary.get("plant"):
        parts.append(f"plant: {summary['plant']}")
    return f"{what} — " + ", ".join(parts)


def _new_figure(figsize, nrows=1, sharex=True, height_ratios=None):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, 1, sharex=sharex, squeeze=False,
                        gridspec_kw={"height_ratios": height_ratios} if height_ratios else None)[:, 0]
    return fig, axes


def _snapshot_indices(run: "_Run", a: float, b: float | None = None) -> np.ndarray:
    """Indices of the states drawn as outlines, first and last included, spaced by the way
    travelled (the centre's distance plus the corners' sweep of a turn): at least
    SNAPSHOT_SPACING_A slider lengths apart, so that a slow straight push does not pile its
    outlines into a smear, and at most MAX_SNAPSHOTS of them."""
    n = len(run.t)
    if n == 0:
        return np.array([], int)
    corner = 0.5 * math.hypot(a, a if b is None else b)
    step = np.hypot(*np.diff(run.x[:, :2], axis=0).T) + corner * np.abs(np.diff(run.x[:, 2]))
    way = np.r_[0.0, np.cumsum(step)]
    spacing = max(SNAPSHOT_SPACING_A * a, way[-1] / MAX_SNAPSHOTS)
    idx = [0]
    for k in range(1, n):
        if way[k] - way[idx[-1]] >= spacing:
            idx.append(k)
    if way[-1] - way[idx[-1]] < spacing / 3:  # the end too close to the last outline: move it there
        if len(idx) > 1:
            idx[-1] = n - 1
    elif idx[-1] != n - 1:
        idx.append(n - 1)
    return np.array(idx, int)


def _current_target_index(t: np.ndarray, reached_at, n_targets: int) -> np.ndarray:
    """Target being pushed towards at each time (the scenario switches at the start of a tick)."""
    reached = np.asarray(reached_at, float)
    idx = np.searchsorted(reached, t + 1e-9, side="right")
    return np.minimum(idx, n_targets - 1)


def _events(summary: dict) -> list[tuple[float, str]]:
    """(time, short label) of the scripted events: perturbation or target switches."""
    if summary.get("scenario") == "line":
        tp = summary.get("perturbed_at_s")
        return [] if tp is None else [(float(tp), "perturbation")]
    return [(float(t), f"goal {i + 1}") for i, t in enumerate(_goal_reached_times(summary))]


def _mark_events(ax, events, t_end: float, label_axis=False):
    """Dashed vertical lines at the events; labelled just above the axes when asked
    (labels of close events are stacked in two rows so they do not overlap)."""
    last_frac, row = -1.0, 0
    for te, text in events:
        ax.axvline(te, color=EVENT_COLOR, ls="--", lw=1.0, alpha=0.8, zorder=1)
        if not label_axis:
            continue
        frac = te / t_end if t_end > 0 else 0.0
        row = 1 - row if frac - last_frac < 0.25 else 0
        last_frac = frac
        right = frac > 0.8
        ax.annotate(f"{text} ({te:.2f} s)", (te, 1.0), xycoords=("data", "axes fraction"),
                    xytext=(-3 if right else 3, 2 + 11 * row), textcoords="offset points",
                    ha="right" if right else "left", va="bottom", fontsize=8, color=EVENT_COLOR)


def _legend_right(ax, **kw):
    """Legend outside the axes on the right, so it never hides data."""
    if not ax.get_legend_handles_labels()[0] and "handles" not in kw:
        return
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, framealpha=0.9, **kw)


def _t_end(run: "_Run") -> float:
    return float(run.t[-1]) if run.t.size else 0.0


def _time_axis(ax, run: "_Run"):
    ax.set_xlabel("time t [s]")
    if _t_end(run) > 0:
        ax.set_xlim(0.0, _t_end(run))


# ----------------------------------------------------------------------------
# 1. path in the plane
# ----------------------------------------------------------------------------
def _path_figure(run: _Run, summary, scenario, slider: SliderParams):
    from matplotlib import colormaps, colors
    from matplotlib.cm import ScalarMappable
    from matplotlib.lines import Line2D

    fig, (ax,) = _new_figure((9.5, 6.0))
    cmap = colors.ListedColormap(colormaps["Blues"](np.linspace(0.3, 1.0, 256)))
    norm = colors.Normalize(vmin=0.0, vmax=max(float(run.t[-1]) if run.t.size else 1.0, 1e-9))
    k_pert = _perturbation_index(run, summary)

    if summary.get("scenario") == "line":
        handles = _draw_line_reference(ax, run)
    elif summary.get("scenario") == "track":  # the reference and its feasible plan (track_plots.py)
        from .track_plots import draw_reference

        handles = draw_reference(ax, scenario)
    else:
        span = scene_span(run.x[:, :2], goals_of(summary, scenario), getattr(scenario, "obstacles", ()), slider)
        handles = _draw_targets(ax, summary, scenario, ARROW_FRACTION * span)
    if getattr(scenario, "obstacles", ()):  # to scale, with the margin (track_plots.py)
        from .track_plots import draw_obstacles

        handles += draw_obstacles(ax, scenario, summary, slider)
    handles += _draw_centre_path(ax, run, scenario, k_pert)
    radius = pusher_radius(summary)
    _draw_snapshots(ax, run, slider, cmap, norm, radius)
    handles += [
        Line2D([], [], color=cmap(0.8), lw=1.2, label=f"slider outline {shape_label(slider)}\n"
                                                       "(pushed face bold, + = centre)"),
        Line2D([], [], ls="none", marker="o", mfc=PUSHER_COLOR, mec="black", ms=6,
               label=f"pusher, r = {radius * 1e3:g} mm (to scale)"),
    ]
    handles += _draw_relocations(ax, run, scenario, slider, radius)
    if k_pert is not None:
        handles += _draw_perturbation(ax, run, scenario, slider, k_pert, radius)
    if summary.get("goals"):
        _draw_last_goal_inset(ax, run, summary, scenario)

    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, framealpha=0.9)
    cb = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=ax, location="bottom", shrink=0.5,
                      aspect=40, pad=0.02)
    cb.set_label("time of outline [s] (lighter = earlier)")
    ax.set_title(_title(summary, "Slider path") + "\n" + _outcome(summary), fontsize=10)
    return fig


def shape_label(slider: SliderParams) -> str:
    """The outline's legend text: a x b of a rectangle, the bounding box of another shape."""
    w, h = slider_size(slider)
    if shape_of(slider).kind == "rectangle":
        return f"{slider.a * 1e3:.0f} × {slider.b * 1e3:.0f} mm"
    return f"{shape_of(slider).kind} ({w * 1e3:.0f} × {h * 1e3:.0f} mm box)"


def relocation_handles(relocs) -> list:
    """Legend entries of the pusher's moves between faces (none when the run had none)."""
    from matplotlib.lines import Line2D

    if not relocs:
        return []
    handles = []
    if any(r.world_path is not None for r in relocs):
        handles.append(Line2D([], [], color=PUSHER_COLOR, ls="--", lw=1.1, label="pusher's path round the\n"
                                                                                   "slider (slider at rest)"))
    # short lines: the animation's legend has little room beside its axes
    handles.append(Line2D([], [], ls="none", marker="D", ms=5, mfc="white", mec=FACE_SWITCH_COLOR, mew=1.3,
                          label=f"face switch: the pusher\nlands on face k\n({len(relocs)} switch"
                                f"{'es' if len(relocs) > 1 else ''}; faces from 1)"))
    return handles


def _draw_relocations(ax, run: _Run, scenario, slider: SliderParams, radius: float) -> list:
    """Each face switch: the pusher's planned path round the resting slider and where it lands."""
    relocs = relocations(run, scenario)
    for r in relocs:
        draw_relocation(ax, r, slider, radius)
    return relocation_handles(relocs)


def draw_nominal(ax, run: _Run, summary, scenario) -> list:
    """The nominal alone (the line, the track's reference and plan, or the planned paths), for
    the animation; returns the legend handles."""
    if summary.get("scenario") == "line":
        return _draw_line_reference(ax, run)
    if summary.get("scenario") == "track":
        from .track_plots import draw_reference

        return draw_reference(ax, scenario)
    return _draw_plans(ax, scenario)


def _outcome(summary) -> str:
    reason = summary.get("stop_reason", "")
    if reason == "duration":
        reason = f"ran the full {summary.get('time_s', 0.0):.1f} s"
    return f"{reason} — {'success' if summary.get('success') else 'NOT successful'}"


def _perturbation_index(run: _Run, summary) -> int | None:
    """Index of the first state after the scripted jump of ``line``, if there was one."""
    tp = summary.get("perturbed_at_s") if summary.get("scenario") == "line" else None
    if tp is None or run.t.size == 0:
        return None
    k = int(np.argmin(np.abs(run.t - tp)))
    return k if k > 0 else None


def _pre_perturbation_state(run: _Run, k: int, scenario) -> np.ndarray:
    """The state just before the scripted jump at index k (the jump is not logged)."""
    delta = getattr(scenario, "delta", None)
    if callable(delta):
        return run.x[k] - np.asarray(delta(), float)
    return run.x[k - 1]


def _draw_centre_path(ax, run: _Run, scenario, k_pert):
    """The centre trajectory, broken at the scripted perturbation jump."""
    from matplotlib.lines import Line2D

    xy = run.x[:, :2]
    style = dict(color="black", lw=1.3, zorder=4)
    if k_pert is None:
        ax.plot(xy[:, 0], xy[:, 1], **style)
    else:
        pre = _pre_perturbation_state(run, k_pert, scenario)
        ax.plot(np.r_[xy[:k_pert, 0], pre[0]], np.r_[xy[:k_pert, 1], pre[1]], **style)
        ax.plot(xy[k_pert:, 0], xy[k_pert:, 1], **style)
    if len(xy):
        ax.plot(*xy[0], marker="o", ms=7, color="black", mfc="white", zorder=6)
        ax.plot(*xy[-1], marker="s", ms=6, color="black", zorder=6)
    return [Line2D([], [], color="black", lw=1.3, label="slider centre path"),
            Line2D([], [], ls="none", marker="o", mfc="white", mec="black", ms=7, label="start"),
            Line2D([], [], ls="none", marker="s", color="black", ms=6, label="end")]


def _draw_line_reference(ax, run: _Run):
    from matplotlib.lines import Line2D

    xs = np.r_[0.0, run.x[:, 0]]
    x0, x1 = float(xs.min()), float(xs.max())
    ax.plot([x0, x1], [0.0, 0.0], color="tab:green", ls="--", lw=1.3, zorder=3)
    return [Line2D([], [], color="tab:green", ls="--", lw=1.3, label="nominal line y = 0")]


def _draw_perturbation(ax, run: _Run, scenario, slider: SliderParams, k: int, radius: float):
    """Outline just before (dashed) and just after (solid) the jump, and an arrow between."""
    from matplotlib.lines import Line2D

    pre, post = _pre_perturbation_state(run, k, scenario), run.x[k]
    _draw_slider(ax, pre, slider, EVENT_COLOR, radius, ls="--", zorder=5, face=int(run.face[k - 1]))
    _draw_slider(ax, post, slider, EVENT_COLOR, radius, zorder=5, face=int(run.face[k]))
    ax.annotate("", post[:2], pre[:2], arrowprops=dict(arrowstyle="->", color=EVENT_COLOR, lw=1.6), zorder=6)
    ax.plot(*post[:2], marker="*", ms=12, color=EVENT_COLOR, mec="black", mew=0.5, zorder=7)
    return [Line2D([], [], color=EVENT_COLOR, ls="--", lw=1.4, label="just before perturbation"),
            Line2D([], [], color=EVENT_COLOR, ls="-", lw=1.4, marker="*", ms=10, mec="black", mew=0.5,
                   label=f"just after perturbation\n(t = {run.t[k]:.2f} s)")]


def _draw_targets(ax, summary, scenario, arrow_len: float):
    """Goals (targets or poses) with their tolerance circles, and the planned nominals."""
    from matplotlib.lines import Line2D

    goals = goals_of(summary, scenario)
    tol = float(summary.get("tolerance_m", getattr(scenario, "tolerance", 0.01)))
    handles = _draw_plans(ax, scenario)
    for i, g in enumerate(goals):
        draw_goal(ax, i + 1, g["goal"], tol, goal_color(g.get("reached")), arrow_len)
    kind = "pose (arrow: heading)" if goals and len(goals[0]["goal"]) == 3 else "target"
    ring = f"ring: where (not to scale);\nfilled: the tolerance r = {tol * 1e3:g} mm to scale"
    handles.append(Line2D([], [], ls="none", marker="o", ms=12, mfc="none", mec=goal_color(True), mew=1.4,
                          label=f"{kind} reached, numbered\n({ring})"))
    if not all(g.get("reached") for g in goals):
        handles.append(Line2D([], [], ls="none", marker="o", ms=12, mfc="none", mec=goal_color(False), mew=1.4,
                              label=f"{kind} not reached"))
    return handles


def _draw_last_goal_inset(ax, run: _Run, summary, scenario):
    """A zoom of +-1 cm around the last goal: the tolerance circle at scale, the planned and
    driven paths, and where the slider ended."""
    from matplotlib.patches import Circle

    g = summary["goals"][-1]
    gx, gy = g["goal"][:2]
    tol = float(summary.get("tolerance_m", 0.002))
    half = max(5 * tol, 0.01)
    # beside the axes, under the legend, so that it hides none of the path
    ins = ax.inset_axes([1.06, 0.0, 0.3, 0.36])
    for k, (t, plan) in enumerate(getattr(scenario, "plans", None) or []):
        ins.plot(plan.Xs[0], plan.Xs[1], color="tab:green" if k == 0 else "tab:purple", lw=4, alpha=0.35)
    ins.plot(run.x[:, 0], run.x[:, 1], color="black", lw=1.0)
    color = "tab:green" if g.get("reached") else "tab:orange"
    ins.add_patch(Circle((gx, gy), tol, fc=color, alpha=0.3, ec=color))
    ins.plot(gx, gy, marker="x", color=color, ms=6, mew=2)
    if len(run.x):
        ins.plot(*run.x[-1, :2], marker="s", ms=5, color="black")
    from matplotlib.ticker import FuncFormatter

    ins.set_xlim(gx - half, gx + half)
    ins.set_ylim(gy - half, gy + half)
    ins.set_aspect("equal")
    ins.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{(v - gx) * 1e3:+.0f}"))
    ins.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{(v - gy) * 1e3:+.0f}"))
    ins.yaxis.tick_right()
    ins.tick_params(labelsize=6)
    fe = summary.get("final_error") or {}
    txt = "last goal (offsets in mm)"
    if fe.get("position_m") is not None:
        txt += f"\nended {fe['position_m'] * 1e3:.2f} mm off"
    ins.set_title(txt, fontsize=7)


def _draw_plans(ax, scenario):
    """The planned nominal paths (reference = "path"): the first before the run, then each
    replan from where it was made."""
    from matplotlib.lines import Line2D

    plans = getattr(scenario, "plans", None) or []
    # wide and light, so that it shows beside and under the driven path it is tracked by
    for k, (t, plan) in enumerate(plans):
        ax.plot(plan.Xs[0], plan.Xs[1], color="tab:green" if k == 0 else "tab:purple", lw=5, alpha=0.35,
                solid_capstyle="round", zorder=2)
    handles = []
    if plans:
        handles.append(Line2D([], [], color="tab:green", lw=5, alpha=0.35, label="planned path (before the run)"))
    if len(plans) > 1:
        handles.append(Line2D([], [], color="tab:purple", lw=5, alpha=0.35,
                              label=f"replanned path ({len(plans) - 1} replans)"))
    return handles


def _draw_snapshots(ax, run: _Run, slider: SliderParams, cmap, norm, radius: float):
    """Rotated outlines of the slider's shape spaced along the way, shaded by time, each with its
    pusher on the face it was on."""
    for i in _snapshot_indices(run, *slider_size(slider)):
        _draw_slider(ax, run.x[i], slider, cmap(norm(run.t[i])), radius, gap=run.gap[i], face=int(run.face[i]))


def _draw_slider(ax, state, slider: SliderParams, color, radius: float, ls="-", zorder=2, gap=0.0, face=0):
    """One outline (the active face bold, centre '+') and the pusher: a disc of its radius, to
    scale, touching the active face ``face`` at p_y (or ``gap`` off it)."""
    from matplotlib.patches import Circle

    outline, face_ends = _slider_geometry(slider, face)
    w = _body_to_world(state, outline)
    ax.plot(w[:, 0], w[:, 1], color=color, ls=ls, lw=1.1, zorder=zorder)
    f = _body_to_world(state, face_ends)
    ax.plot(f[:, 0], f[:, 1], color=color, ls=ls, lw=2.8, zorder=zorder, solid_capstyle="butt")
    ax.plot(*state[:2], marker="+", ms=8, mew=1.2, color=color, zorder=5)
    ax.add_patch(Circle(pusher_centre(state, slider, radius, gap, face), radius, fc=PUSHER_COLOR, ec="black", lw=0.6,
                        zorder=7))


# ----------------------------------------------------------------------------
# 2. errors, contact and inputs over time
# ----------------------------------------------------------------------------
def is_face_run(run: _Run, summary) -> bool:
    """A run of the face planner, or one whose pusher was on another face than face 1."""
    return summary.get("planner") == "faces" or bool(np.any(run.face != 0))


def _errors_figure(run: _Run, summary, scenario, slider: SliderParams):
    poses = any(len(g["goal"]) == 3 for g in goals_of(summary, scenario)) and summary.get("scenario") != "track"
    faces = is_face_run(run, summary)
    rows = (5 if poses else 4) + faces
    ratios = None if not faces else [1.0] * (rows - 3) + [0.75, 1.0, 1.0]  # the face panel: a few levels only
    fig, axes = _new_figure((9.0, (11.5 if poses else 9.5) + 1.6 * faces), nrows=rows, height_ratios=ratios)
    events = _events(summary)
    if summary.get("scenario") == "line":
        _plot_line_errors(axes[0], axes[1], run, summary)
    elif summary.get("scenario") == "track":
        from .track_plots import plot_track_errors

        plot_track_errors(axes[0], axes[1], run, summary, scenario)
    else:
        _plot_target_errors(axes[0], axes[1], run, summary, scenario, axes[2] if poses else None)
    relocs = relocations(run, scenario) if faces else []
    if faces:
        _plot_faces(axes[-3], run, slider, relocs)
        _plot_face_contact(axes[-2], run, slider, scenario)
    else:
        _plot_contact(axes[-2], run, slider, summary.get("p_y_max_m"))
        if summary.get("scenario") == "track":
            from .track_plots import draw_planned_contact

            if draw_planned_contact(axes[-2], run, scenario):
                _legend_right(axes[-2])
    _plot_inputs(axes[-1], run)
    for i, ax in enumerate(axes):
        _mark_events(ax, events, _t_end(run), label_axis=(i == 0))
        if faces:
            mark_switches(ax, relocs, _t_end(run), label_axis=ax is axes[-3])
        ax.grid(True, alpha=0.3)
    _time_axis(axes[-1], run)
    fig.suptitle(_title(summary, "Tracking"), fontsize=11)
    return fig


def _plot_line_errors(ax_y, ax_th, run: _Run, summary):
    t, x = run.t, run.x
    tp, ts = summary.get("perturbed_at_s"), summary.get("settle_time_s")
    ax_y.axhspan(-SETTLE_Y_MM, SETTLE_Y_MM, color="tab:green", alpha=0.12,
                 label=f"settle band ±{SETTLE_Y_MM:g} mm")
    ax_y.axhspan(-SUCCESS_Y_MM, SUCCESS_Y_MM, color="tab:green", alpha=0.3,
                 label=f"success band ±{SUCCESS_Y_MM:g} mm\n(final error must end inside)")
    ax_y.plot(t, x[:, 1] * 1e3, color="tab:blue", label="y (nominal 0)")
    ax_y.set_ylabel("y error [mm]")
    ax_th.axhspan(-SETTLE_THETA_DEG, SETTLE_THETA_DEG, color="tab:green", alpha=0.12,
                  label=f"settle band ±{SETTLE_THETA_DEG:g}°")
    ax_th.axhspan(-SUCCESS_THETA_DEG, SUCCESS_THETA_DEG, color="tab:green", alpha=0.3,
                  label=f"success band ±{SUCCESS_THETA_DEG:g}°\n(final error must end inside)")
    ax_th.plot(t, np.degrees(x[:, 2]), color="tab:blue", label="θ (nominal 0)")
    ax_th.set_ylabel("θ error [deg]")
    fe = summary.get("final_error")
    if fe and t.size:  # the final error the success rule judges (against the reference at the end)
        for ax, v, band in ((ax_y, 1e3 * fe["y"], SUCCESS_Y_MM), (ax_th, fe["theta_deg"], SUCCESS_THETA_DEG)):
            inside = abs(v) < band
            ax.plot(t[-1], v, marker="o" if inside else "X", ms=8, color="tab:green" if inside else "tab:red",
                    mec="black", zorder=6, label=f"final error {v:+.2f} ({'inside' if inside else 'OUTSIDE'})")
    for ax in (ax_y, ax_th):
        if tp is not None and ts is not None:
            ax.axvline(tp + ts, color="tab:green", lw=1.5, label=f"settled at +{ts:.2f} s")
        ax.axhline(0.0, color="black", lw=0.6)
        _legend_right(ax)
    if tp is not None and ts is None:
        ax_y.annotate("did not settle", (0.99, 0.05), xycoords="axes fraction", ha="right", fontsize=9,
                      color="tab:red")
    if tp is None:
        ax_y.annotate("no perturbation happened", (0.99, 0.05), xycoords="axes fraction", ha="right",
                      fontsize=9, color="tab:red")


def _goal_reached_times(summary) -> list:
    goals = summary.get("goals")
    if goals is None:
        return list(summary.get("targets_reached_at_s") or [])
    return [g["t_s"] for g in goals if g.get("reached")]


def _plot_target_errors(ax_d, ax_th, run: _Run, summary, scenario, ax_err=None):
    """Distance to the current goal (log), the heading wrapped to (-180, 180] with each pose's
    heading over the time it is the current goal, and (poses, ``ax_err``) the heading error to
    the current goal with the +-angle_tolerance_deg band."""
    goals = goals_of(summary, scenario)
    pts = np.array([g["goal"][:2] for g in goals], float).reshape(-1, 2)
    tol = float(summary.get("tolerance_m", getattr(scenario, "tolerance", 0.01)))
    t, x = run.t, run.x
    cur = _current_target_index(t, _goal_reached_times(summary), len(pts))
    dist = np.maximum(np.hypot(x[:, 0] - pts[cur, 0], x[:, 1] - pts[cur, 1]), 1e-5)
    heading = run.heading_deg()
    for j in np.unique(cur):  # one segment per goal, so switches are not joined by a line
        m = cur == j
        color = goal_index_color(j)
        ax_d.plot(t[m], dist[m], color=color, label=f"to goal {j + 1}")
        if len(goals[j]["goal"]) == 3:
            goal_deg = float(np.degrees(wrap(np.radians(goals[j]["goal"][2]))))
            k = np.flatnonzero(m)  # its own time span: until the next goal's first state
            span = (t[k[0]], t[min(k[-1] + 1, len(t) - 1)])
            ax_th.plot(span, (goal_deg, goal_deg), color=color, ls="--", lw=1.6,
                       label=f"goal {j + 1} heading {goal_deg:+.0f}°")
            if ax_err is not None:
                err = np.degrees(wrap(x[m, 2] - np.radians(goal_deg)))
                ax_err.plot(*break_at_wraps(t[m], err), color=color, label=f"to goal {j + 1}")
    ax_d.axhline(tol, color="tab:green", lw=1.0, ls=":", label=f"tolerance {tol * 1e3:g} mm")
    ax_d.set_yscale("log")
    ax_d.set_ylabel("distance to\ncurrent goal [m]")
    _legend_right(ax_d)
    ax_th.plot(*break_at_wraps(t, heading), color="tab:blue", label="θ, wrapped to (-180°, 180°]")
    ax_th.set_ylim(-190, 190)
    ax_th.set_yticks(range(-180, 181, 90))
    ax_th.set_ylabel("heading θ [deg]")
    _legend_right(ax_th)
    if ax_err is not None:
        atol = float(summary.get("angle_tolerance_deg", getattr(scenario, "angle_tolerance_deg", 2.0)))
        ax_err.axhspan(-atol, atol, color="tab:green", alpha=0.3, label=f"tolerance ±{atol:g}°")
        ax_err.axhline(0.0, color="black", lw=0.6)
        # linear inside the tolerance, logarithmic beyond: the band and a 180° error both readable
        ax_err.set_yscale("symlog", linthresh=atol)
        ax_err.set_ylim(-200, 200)
        ticks = sorted({0.0, atol, -atol, 10.0, -10.0, 45.0, -45.0, 180.0, -180.0})
        ax_err.set_yticks(ticks, [f"{v:+g}" if v else "0" for v in ticks])
        ax_err.minorticks_off()
        ax_err.set_ylabel("heading error to\ncurrent goal [deg]")
        _legend_right(ax_err)


def mark_switches(ax, relocs, t_end: float, label_axis=False):
    """Dash-dotted lines in the pusher's colour at the face switches; labelled just above the axes
    when asked ("→ face 2 (1.11 s)", faces from 1; close labels stacked in two rows)."""
    last_frac, row = -1.0, 0
    for r in relocs:
        ax.axvline(r.t_switch, color=FACE_SWITCH_COLOR, ls="-.", lw=1.0, alpha=0.8, zorder=1)
        if not label_axis:
            continue
        frac = r.t_switch / t_end if t_end > 0 else 0.0
        row = 1 - row if frac - last_frac < 0.25 else 0
        last_frac = frac
        right = frac > 0.8
        ax.annotate(f"→ face {r.face_to + 1} ({r.t_switch:.2f} s)", (r.t_switch, 1.0),
                    xycoords=("data", "axes fraction"), xytext=(-3 if right else 3, 2 + 11 * row),
                    textcoords="offset points", ha="right" if right else "left", va="bottom", fontsize=8,
                    color=FACE_SWITCH_COLOR)


def _plot_faces(ax, run: _Run, slider: SliderParams, relocs):
    """The face the pusher is on over time (a step, faces numbered from 1 as printed), and the
    pusher's moves round the resting slider as bands in the pusher's colour."""
    n = face_count(slider)
    if run.t.size:
        ax.step(run.t, run.face + 1, where="post", color="tab:blue", lw=1.6, label="face the pusher is on")
    for i, r in enumerate(relocs):
        if r.t_switch > r.t_start:
            ax.axvspan(r.t_start, r.t_switch, color=PUSHER_COLOR, alpha=0.15, lw=0,
                       label="pusher moving round the\nslider (slider at rest)" if i == 0 else None)
    if relocs:
        ax.plot([], [], color=FACE_SWITCH_COLOR, ls="-.", lw=1.0, label=f"face switch ({len(relocs)})")
    used = sorted(set((run.face + 1).tolist())) or [1]
    ticks = list(range(1, n + 1)) if n <= 10 else used  # every face of a small shape, else those used
    ax.set_yticks(ticks, [str(k) for k in ticks])
    ax.set_ylim(min(ticks) - 0.5, max(ticks) + 0.5)
    ax.set_ylabel("face\n(from 1)")
    _legend_right(ax)


def _plot_face_contact(ax, run: _Run, slider: SliderParams, scenario):
    """p_y on the active face (broken at each switch: another face's coordinate), the active
    face's ends and the controller's bound on it (0.8 of the half width the pusher reaches)."""
    from ..planning.faces import USABLE, reachable_half_width

    shape = shape_of(slider)
    radius = getattr(getattr(scenario, "face_settings", None), "pusher_radius", 0.005)
    breaks = np.flatnonzero(np.diff(run.face)) + 1
    t = np.insert(run.t, breaks, np.nan)
    ax.plot(t, np.insert(run.x[:, 3] * 1e3, breaks, np.nan), color="tab:blue", label="p_y on the active face")
    if run.t.size:
        lo = np.array([shape.faces[f].lo for f in run.face]) * 1e3
        hi = np.array([shape.faces[f].hi for f in run.face]) * 1e3
        bound = np.array([USABLE * reachable_half_width(shape, f, radius) for f in shape.faces]) * 1e3
        ax.step(run.t, hi, where="post", color="black", ls=":", lw=1.0, label="the active face's ends")
        ax.step(run.t, lo, where="post", color="black", ls=":", lw=1.0)
        b = bound[run.face]
        ax.step(run.t, b, where="post", color="tab:gray", ls="-.", lw=1.0, label="MPC bound on that face")
        ax.step(run.t, -b, where="post", color="tab:gray", ls="-.", lw=1.0)
    ax.axhline(0.0, color="black", lw=0.6)
    ax.set_ylabel("contact p_y [mm]\n(on the active face)")
    _legend_right(ax)


def _plot_contact(ax, run: _Run, slider: SliderParams, p_y_max=None):
    ax.plot(run.t, run.x[:, 3] * 1e3, color="tab:blue", label="p_y")
    face = shape_of(slider).faces[0]  # the face every controller but the face planner's pushes
    ends = (face.lo * 1e3, face.hi * 1e3)
    rect = shape_of(slider).kind == "rectangle"
    for s, end in zip((-1, 1), ends):
        ax.axhline(end, color="black", ls=":", lw=1.0, label=(None if s < 0 else f"face edges ±b/2 = ±{ends[1]:.0f} mm"
                                                              if rect else f"face ends {ends[0]:.0f}, {ends[1]:.0f} mm"))
        if p_y_max is not None:
            ax.axhline(s * p_y_max * 1e3, color="tab:gray", ls="-.", lw=1.0,
                       label=f"MPC bound ±{p_y_max * 1e3:.1f} mm" if s > 0 else None)
    ax.axhline(0.0, color="black", lw=0.6)
    ax.set_ylabel("contact p_y [mm]")
    _legend_right(ax)


def _plot_inputs(ax, run: _Run):
    tt = run.tick_t
    if tt.size:  # zero-order hold: u is held over [t, t + h)
        tt = np.r_[tt, tt[-1] + run.h]
        u = np.vstack([run.u, run.u[-1:]])
        ax.step(tt, u[:, 0], where="post", color="tab:blue", label="v_n (normal)")
        ax.step(tt, u[:, 1], where="post", color="tab:orange", label="v_t (tangential)")
    ax.axhline(0.0, color="black", lw=0.6)
    ax.set_ylabel("pusher input [m/s]")
    _legend_right(ax)


# ----------------------------------------------------------------------------
# 3. chosen family and plant mode
# ----------------------------------------------------------------------------
def _families_figure(run: _Run, log: RunLog, summary):
    fig, (ax_f, ax_m) = _new_figure((9.0, 5.5), nrows=2)
    fams = [k.family for k in log.ticks]
    fam_names = sorted({f for f in fams if f != "fallback"}) + ["fallback"]
    # named by their mode schedules (mpc/families.label), the name in the logs in brackets
    fam_text = {n: "fallback: no family's QP solved" if n == "fallback" else f"{family_label(n)} [{n}]"
                for n in fam_names}
    _categorical(ax_f, run.tick_t, fams, fam_names, "chosen family\n(its mode schedule)", fam_text, family_color)
    modes = [k.plant_mode for k in log.ticks]
    mode_names = list(PLANT_MODES) + sorted(set(modes) - set(PLANT_MODES))
    _categorical(ax_m, run.tick_t, modes, mode_names, "plant contact mode", {n: n.replace("_", " ") for n in mode_names},
                 plant_mode_color)
    events = _events(summary)
    for i, ax in enumerate((ax_f, ax_m)):
        _mark_events(ax, events, _t_end(run), label_axis=(i == 0))
    _time_axis(ax_m, run)
    fig.suptitle(_title(summary, "Family of Modes") + "\nfamily: the contact modes it assumes over the horizon "
                 "(the first step is applied); plant: the mode the slider was in", fontsize=10)
    return fig


def _categorical(ax, t, values, names, ylabel, text, color_of):
    """Step line + coloured dots of a categorical per-tick signal; each value has its colour
    (``color_of``, the same in every figure) and its tick label ``text[name]`` with its count."""
    index = {n: i for i, n in enumerate(names)}
    y = np.array([index[v] for v in values], float)
    if y.size:
        ax.step(t, y, where="post", color="lightgray", lw=0.8, zorder=1)
        for n, i in index.items():
            m = y == i
            if m.any():
                ax.scatter(t[m], y[m], s=10, color=color_of(n), zorder=2)
    counts = {n: sum(1 for v in values if v == n) for n in names}
    ax.set_yticks(range(len(names)), [f"{text[n]} ({counts[n]})" for n in names], fontsize=8)
    for tick, n in zip(ax.get_yticklabels(), names):  # the label in its value's colour too
        tick.set_color(color_of(n))
    ax.set_ylim(-0.5, len(names) - 0.5)
    ax.set_ylabel(ylabel)
    ax.grid(True, axis="x", alpha=0.3)


# ----------------------------------------------------------------------------
# 4. controller time per tick
# ----------------------------------------------------------------------------
def _timing_figure(run: _Run, log: RunLog, summary):
    fig, (ax,) = _new_figure((9.0, 4.5))
    ms = np.array([k.tick_s for k in log.ticks], float) * 1e3
    h_ms = run.h * 1e3
    if ms.size:
        ax.plot(run.tick_t, ms, ls="none", marker=".", ms=4, color="tab:blue", label="controller time\nper tick")
        med, p95 = float(np.median(ms)), float(np.percentile(ms, 95))
        ax.axhline(med, color="tab:green", lw=1.2, label=f"median {med:.2f} ms")
        ax.axhline(p95, color="tab:orange", lw=1.2, ls="--", label=f"p95 {p95:.2f} ms")
        over = int(np.sum(ms > h_ms))
    else:
        over = 0
    ax.axhline(h_ms, color="tab:red", lw=1.5, ls=":", label=f"control period h = {h_ms:.0f} ms")
    _log_ms_axis(ax, period_ms=h_ms)
    _mark_events(ax, _events(summary), _t_end(run), label_axis=True)
    _time_axis(ax, run)
    ax.set_ylabel("controller time [ms] (log)")
    ax.grid(True, which="both", alpha=0.3)
    _legend_right(ax)
    fig.suptitle(_title(summary, "Controller timing")
                 + f"\ncontrol period h = {h_ms:.0f} ms; {over} of {ms.size} ticks took longer than h", fontsize=10)
    return fig


def _log_ms_axis(ax, period_ms: float | None = None):
    """Log y axis with plain-number ticks at 1-2-5 steps, plus a labelled tick at the
    control period when given ("h = 30")."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    class _WithPeriod(LogLocator):
        def tick_values(self, vmin, vmax):
            ticks = super().tick_values(vmin, vmax)
            if period_ms is None:
                return ticks
            return np.unique(np.r_[ticks[~np.isclose(ticks, period_ms, rtol=0.25)], period_ms])

    def label(v, _):
        if period_ms is not None and math.isclose(v, period_ms, rel_tol=1e-9):
            return f"h = {v:g}"
        return f"{v:g}"

    ax.set_yscale("log")
    ax.yaxis.set_major_locator(_WithPeriod(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(label))
    ax.yaxis.set_minor_formatter(NullFormatter())
