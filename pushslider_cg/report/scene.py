"""The plane at one instant, shared by path.png (``plots.py``) and the animation: a run's
states as arrays, the slider's outline and the pusher disc in the world, goals with their
tolerance rings and heading arrows, sized for the scale of the figure.  matplotlib is
imported by the caller."""
from __future__ import annotations

import math

import numpy as np

from ..dynamics.angles import wrap
from ..dynamics.params import SliderParams
from ..simulation.simulate import RunLog
from .palette import GOAL_PENDING_COLOR, GOAL_REACHED_COLOR

DEFAULT_PUSHER_RADIUS = 0.005  # m: PlantSettings' default (the MuJoCo scene's pusher)
ARROW_FRACTION = 0.06  # a goal's heading arrow: this fraction of the scene's span
RING_POINTS = 16  # the tolerance ring's marker size [pt]: readable whatever the true circle's size


class RunArrays:
    """Time and state arrays of a run, with the final state appended; ``gap`` [m] is how far
    the pusher is off the face at each state (it backs away while the plant is in
    ``separate``; the quasi-static plant keeps no gap, so it is back on the face whenever it
    pushes again)."""

    def __init__(self, t, x, u, tick_t, h, gap=None):
        self.t, self.x, self.u, self.tick_t, self.h = t, x, u, tick_t, h
        self.gap = np.zeros(len(t)) if gap is None else gap

    @classmethod
    def from_log(cls, log: RunLog, summary: dict) -> "RunArrays":
        h = float(summary.get("h_s", 0.03))
        tick_t = np.array([k.t for k in log.ticks], float)
        xs = [k.x for k in log.ticks]
        ts = list(tick_t)
        if log.final_state is not None:
            xs.append(np.asarray(log.final_state, float))
            ts.append(float(log.final_t))
        x = np.array(xs, float).reshape(-1, 4)
        u = np.array([k.u for k in log.ticks], float).reshape(-1, 2)
        gap = np.zeros(len(ts))
        for k, tick in enumerate(log.ticks[: len(ts) - 1]):  # the mode of tick k moves state k -> k + 1
            gap[k + 1] = gap[k] + max(-float(tick.u[0]), 0.0) * h if tick.plant_mode == "separate" else 0.0
        return cls(np.array(ts, float), x, u, tick_t, h, gap)

    def heading_deg(self) -> np.ndarray:
        """theta wrapped to (-180, 180] deg."""
        return np.degrees(wrap(self.x[:, 2])) if len(self.x) else np.zeros(0)


def break_at_wraps(t, deg):
    """(t, deg) with a NaN where a wrapped angle jumps by more than half a turn, so that a
    line plot does not draw a vertical stroke across the axes at each wrap."""
    t, deg = np.asarray(t, float), np.asarray(deg, float)
    jumps = np.flatnonzero(np.abs(np.diff(deg)) > 180.0) + 1
    return np.insert(t, jumps, np.nan), np.insert(deg, jumps, np.nan)


def body_to_world(pose, pts):
    """Map body-frame points (n, 2) to the world for pose (x, y, theta)."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    R = np.array([[c, -s], [s, c]])
    return np.asarray(pts, float) @ R.T + np.asarray(pose[:2], float)


def slider_geometry(slider: SliderParams):
    """Body-frame outline (closed polygon) and pushed face (x = -a/2) of the slider."""
    a, b = slider.a, slider.b
    outline = np.array([[-a / 2, -b / 2], [a / 2, -b / 2], [a / 2, b / 2], [-a / 2, b / 2], [-a / 2, -b / 2]])
    face = np.array([[-a / 2, -b / 2], [-a / 2, b / 2]])
    return outline, face


def pusher_centre(state, slider: SliderParams, radius: float, gap: float = 0.0) -> np.ndarray:
    """World centre of the pusher disc: touching the pushed face at p_y (body (-a/2 - r, p_y)),
    ``gap`` further out when it has backed away."""
    return body_to_world(state, [[-slider.a / 2 - radius - gap, state[3]]])[0]


def pusher_radius(summary: dict) -> float:
    """The plant settings' pusher radius recorded in the summary, else the default 5 mm."""
    r = ((summary.get("config") or {}).get("plant") or {}).get("pusher_radius")
    return float(r) if r else DEFAULT_PUSHER_RADIUS


def goals_of(summary: dict, scenario) -> list[dict]:
    """The goals as the summary records them ({"goal": [x, y] or [x, y, theta_deg], "reached",
    "t_s"}), or the scenario's targets when the summary has none."""
    return summary.get("goals") or [{"goal": list(t), "reached": False} for t in getattr(scenario, "targets", ())]


def scene_span(xy, goals, obstacles, slider: SliderParams) -> float:
    """The larger side of the box holding the path, the goals, the obstacles and a slider
    around each: what the axes show."""
    pts = [np.asarray(xy, float).reshape(-1, 2)]
    pts += [np.array([g["goal"][:2] for g in goals], float).reshape(-1, 2)]
    for x, y, r in obstacles or ():
        pts.append(np.array([[x - r, y - r], [x + r, y + r]]))
    p = np.vstack(pts)
    if not len(p):
        return 1.0
    half = 0.5 * math.hypot(slider.a, slider.b)
    return float(max(np.ptp(p[:, 0]), np.ptp(p[:, 1])) + 2 * half)


def draw_goal(ax, number: int, goal, tol: float, color: str, arrow_len: float) -> list:
    """One goal: the true tolerance circle (to scale), a ring of readable size around it (not
    to scale), a cross, the heading arrow of a pose (``arrow_len`` m) and its number.  Returns
    the artists, so that the animation can recolour them when the goal is reached."""
    from matplotlib.patches import Circle

    tx, ty = goal[:2]
    arts = [ax.add_patch(Circle((tx, ty), tol, fc=color, ec=color, alpha=0.35, lw=0.8, zorder=3)),
            *ax.plot(tx, ty, ls="none", marker="o", ms=RING_POINTS, mfc="none", mec=color, mew=1.4, zorder=3),
            *ax.plot(tx, ty, ls="none", marker="x", color=color, ms=7, mew=2, zorder=3)]
    if len(goal) == 3:
        th = math.radians(goal[2])
        arts.append(ax.annotate("", (tx + arrow_len * math.cos(th), ty + arrow_len * math.sin(th)), (tx, ty),
                                arrowprops=dict(arrowstyle="-|>,head_length=0.7,head_width=0.35", color=color,
                                                lw=2.2, shrinkA=0, shrinkB=0), zorder=8))
    from matplotlib import patheffects

    arts.append(ax.annotate(str(number), (tx, ty), xytext=(-10, 7), textcoords="offset points", ha="right",
                            fontsize=12, fontweight="bold", color=color, zorder=9,
                            path_effects=[patheffects.withStroke(linewidth=3, foreground="white")]))
    return arts


def recolor(artists, color: str) -> None:
    """Give draw_goal's artists another colour (a goal reached during the animation)."""
    for a in artists:
        if hasattr(a, "arrow_patch") and a.arrow_patch is not None:
            a.arrow_patch.set_color(color)
        if hasattr(a, "set_markeredgecolor"):
            a.set_markeredgecolor(color)
            a.set_color(color)
        elif hasattr(a, "set_facecolor"):
            a.set_facecolor(color)
            a.set_edgecolor(color)
        elif hasattr(a, "set_color"):
            a.set_color(color)


def goal_color(reached: bool) -> str:
    return GOAL_REACHED_COLOR if reached else GOAL_PENDING_COLOR
