"""The track scenario's and the obstacles' parts of the figures of ``plots.py``: the
reference, the obstacles to scale (with the margin and where the clearance was smallest),
and the errors against the reference over time.  matplotlib is imported by the caller."""
from __future__ import annotations

import numpy as np

OBSTACLE_COLOR = "tab:brown"


def draw_reference(ax, scenario):
    """The user's reference (dashed) and the feasible plan made from it (wide, light)."""
    from matplotlib.lines import Line2D

    ref = scenario.ref
    ax.plot(ref.xy[0], ref.xy[1], color="tab:orange", ls="--", lw=1.4, zorder=3)
    handles = [Line2D([], [], color="tab:orange", ls="--", lw=1.4, label=f"reference ({scenario.reference})")]
    plans = getattr(scenario, "plans", None) or []
    for _, plan in plans:
        ax.plot(plan.Xs[0], plan.Xs[1], color="tab:green", lw=5, alpha=0.35, solid_capstyle="round", zorder=2)
    if plans:
        handles.append(Line2D([], [], color="tab:green", lw=5, alpha=0.35, label="planned (feasible) path"))
    fr = getattr(scenario, "feasible", None)
    for d in (fr.deviations if fr is not None else [])[:10]:
        ax.plot(*d.xy, marker="D", ms=7, mfc="none", mec="tab:red", mew=1.5, zorder=8)
        ax.annotate(f"{d.max_m * 1e3:.1f} mm", d.xy, xytext=(6, -10), textcoords="offset points", fontsize=8,
                    color="tab:red")
    if fr is not None and fr.deviations:
        handles.append(Line2D([], [], ls="none", marker="D", mfc="none", mec="tab:red", mew=1.5,
                              label="plan leaves the reference\n(max deviation)"))
    return handles


def draw_obstacles(ax, scenario, summary, slider):
    """Obstacles as filled circles to scale, the margin as a dashed ring, and the driven
    footprint where the clearance was smallest."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle

    obstacles = getattr(scenario, "obstacles", ()) or ()
    if not obstacles:
        return []
    margin = float(getattr(scenario, "margin", 0.0))
    for i, (x, y, r) in enumerate(obstacles):
        ax.add_patch(Circle((x, y), r, fc=OBSTACLE_COLOR, ec="black", alpha=0.45, lw=1.0, zorder=2))
        if margin > 0:
            ax.add_patch(Circle((x, y), r + margin, fc="none", ec=OBSTACLE_COLOR, ls=":", lw=1.0, zorder=2))
        ax.annotate(f"O{i + 1}", (x, y), ha="center", va="center", fontsize=8, zorder=3)  # from 1, as the goals
    handles = [Line2D([], [], ls="none", marker="o", ms=12, mfc=OBSTACLE_COLOR, alpha=0.45, mec="black",
                      label=f"obstacle O1, O2, ... (to scale){', margin ring' if margin > 0 else ''}")]
    c = summary.get("min_clearance_m")
    if c is not None:
        handles.append(Line2D([], [], color="none", label=f"min clearance {c * 1e3:.1f} mm"
                              + (" (COLLISION)" if summary.get("collided") else "")))
    return handles


def plot_track_errors(ax_d, ax_th, run, summary, scenario):
    """Position error against the reference and the plan (mm), and the heading error (deg)."""
    t, x = run.t, run.x
    ref_xy = scenario.ref.position(t)
    ax_d.plot(t, 1e3 * np.hypot(x[:, 0] - ref_xy[0], x[:, 1] - ref_xy[1]), color="tab:blue",
              label="vs reference")
    plan = scenario.plans[0][1] if getattr(scenario, "plans", None) else None
    if plan is not None:
        px = plan.state_at(t)
        ax_d.plot(t, 1e3 * np.hypot(x[:, 0] - px[0], x[:, 1] - px[1]), color="tab:green", lw=1.0,
                  label="vs plan")
        th_ref = scenario.ref.heading(t)
        target = px[2] if th_ref is None else th_ref
        ax_th.plot(t, np.degrees(np.angle(np.exp(1j * (x[:, 2] - target)))), color="tab:blue",
                   label="heading error (vs " + ("plan" if th_ref is None else "reference") + ")")
    tol = float(summary.get("tolerance_m", 0.005)) * 1e3
    ax_d.axhline(tol, color="tab:red", ls=":", label=f"tolerance {tol:g} mm")
    ax_d.axvspan(0.0, float(summary.get("judged_after_s", 2.0)), color="0.85", alpha=0.5,
                 label="not judged (first 2 s)")
    ax_d.set_ylabel("position error [mm]")
    ax_th.set_ylabel("heading error [deg]")
    for ax in (ax_d, ax_th):
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, framealpha=0.9)


def draw_planned_contact(ax, run, scenario) -> bool:
    """The plan's p_y (mm) on the contact axis, when it leaves the centre (``contact = "free"``):
    where the plan slides the contact along the face, beside where the run's contact went."""
    plan = scenario.plans[0][1] if getattr(scenario, "plans", None) else None
    if plan is None or not np.any(np.abs(plan.Xs[3]) > 1e-9):
        return False
    ax.plot(run.t, 1e3 * plan.state_at(run.t)[3], color="tab:green", lw=1.0, label="p_y of the plan")
    return True
