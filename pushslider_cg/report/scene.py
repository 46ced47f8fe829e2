"""The plane at one instant, shared by path.png (``plots.py``) and the animation: a run's
states as arrays (with the face the pusher is on), the slider's real outline (any shape:
``dynamics/geometry``) and the pusher disc on its active face in the world, the pusher's
moves round the slider between faces and the switches they end in, goals with their
tolerance rings and heading arrows, sized for the scale of the figure.  matplotlib is
imported by the caller."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..dynamics.angles import wrap
from ..dynamics.geometry import shape_of
from ..dynamics.params import SliderParams
from ..simulation.simulate import RunLog
from .palette import FACE_SWITCH_COLOR, GOAL_PENDING_COLOR, GOAL_REACHED_COLOR, PUSHER_COLOR

DEFAULT_PUSHER_RADIUS = 0.005  # m: PlantSettings' default (the MuJoCo scene's pusher)
ARROW_FRACTION = 0.06  # a goal's heading arrow: this fraction of the scene's span
RING_POINTS = 16  # the tolerance ring's marker size [pt]: readable whatever the true circle's size


class RunArrays:
    """Time and state arrays of a run, with the final state appended; ``gap`` [m] is how far
    the pusher is off the face at each state (it backs away while the plant is in
    ``separate``; the quasi-static plant keeps no gap, so it is back on the face whenever it
    pushes again)."""

    def __init__(self, t, x, u, tick_t, h, gap=None, face=None):
        self.t, self.x, self.u, self.tick_t, self.h = t, x, u, tick_t, h
        self.gap = np.zeros(len(t)) if gap is None else gap
        # the face each state's p_y is measured on (index from 0; the final state: the last tick's)
        self.face = np.zeros(len(t), int) if face is None else np.asarray(face, int)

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
        face = [int(getattr(k, "face", 0)) for k in log.ticks]
        face = (face + face[-1:] * (len(ts) - len(face)))[: len(ts)] if face else [0] * len(ts)
        return cls(np.array(ts, float), x, u, tick_t, h, gap, face)

    def heading_deg(self) -> np.ndarray:
        """theta wrapped to (-180, 180] deg."""
        return np.degrees(wrap(self.x[:, 2])) if len(self.x) else np.zeros(0)

    def switches(self) -> list[tuple[int, float, int, int]]:
        """(state index, time, face before, face after) of each change of the active face: the
        first state with the new face (its p_y is on the new face)."""
        ks = np.flatnonzero(np.diff(self.face)) + 1
        return [(int(k), float(self.t[k]), int(self.face[k - 1]), int(self.face[k])) for k in ks]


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


def slider_geometry(slider: SliderParams, face: int = 0):
    """Body-frame outline (closed polygon of the slider's shape, centroid origin) and the
    active face (its two ends) of the slider."""
    shape = shape_of(slider)
    f = shape.faces[face]
    return shape.outline(), np.array([f.contact_point(f.lo), f.contact_point(f.hi)])


def slider_size(slider: SliderParams) -> tuple[float, float]:
    """Width and height of the shape's body-frame bounding box (a x b for the rectangle): the
    scale outlines are spaced by."""
    v = shape_of(slider).vertices
    return float(np.ptp(v[:, 0])), float(np.ptp(v[:, 1]))


def slider_reach(slider: SliderParams) -> float:
    """The farthest vertex from the centre: what a slider adds around its path at any heading."""
    return float(np.max(np.hypot(*shape_of(slider).vertices.T)))


def face_count(slider: SliderParams) -> int:
    return len(shape_of(slider).faces)


def pusher_body_point(slider: SliderParams, face: int, p_y: float, radius: float, gap: float = 0.0) -> np.ndarray:
    """Body-frame centre of a pusher disc touching face ``face`` at p_y (``gap`` further out
    along the outward normal when it has backed away)."""
    f = shape_of(slider).faces[face]
    return f.contact_point(p_y) - (radius + gap) * f.normal


def pusher_centre(state, slider: SliderParams, radius: float, gap: float = 0.0, face: int = 0) -> np.ndarray:
    """World centre of the pusher disc touching the active face ``face`` at p_y = state[3]."""
    return body_to_world(state, [pusher_body_point(slider, face, state[3], radius, gap)])[0]


def outward_normal(slider: SliderParams, face: int) -> np.ndarray:
    """The face's outward normal, body frame (where the pusher's shaft comes from)."""
    return -shape_of(slider).faces[face].normal


@dataclass
class Relocation:
    """One move of the pusher round the resting slider that ends on another face: it runs over
    [t_start, t_switch] (the plan's duration of the move, ending at the switch), ``rest`` is
    the slider's world state meanwhile, ``world_path`` the pusher centre's path (None when no
    plan held the move: a folder planned again without the run's replans)."""

    index: int  # the state at which the pusher is on the new face
    t_start: float
    t_switch: float
    face_from: int
    face_to: int
    rest: np.ndarray
    world_path: np.ndarray | None

    def pusher_at(self, t: float) -> np.ndarray | None:
        """The pusher centre on its path at time t (by arc length, uniform in time)."""
        if self.world_path is None or len(self.world_path) < 2:
            return None
        seg = np.hypot(*np.diff(self.world_path, axis=0).T)
        s = np.r_[0.0, np.cumsum(seg)]
        dur = self.t_switch - self.t_start
        frac = 1.0 if dur <= 0 else float(np.clip((t - self.t_start) / dur, 0.0, 1.0))
        return np.array([np.interp(frac * s[-1], s, self.world_path[:, i]) for i in (0, 1)])


def relocations(run: RunArrays, scenario) -> list[Relocation]:
    """The run's face switches with the planned move that led to each: the latest plan made
    before the switch (a face plan's ``schedule``), its first unused relocation between the
    same two faces.  The move's path is placed on the slider as it rested at the switch."""
    plans = [(float(t), getattr(p, "schedule", None)) for t, p in (getattr(scenario, "plans", None) or [])]
    used, out = set(), []
    for k, t_s, f_from, f_to in run.switches():
        phase = None
        made = [sched for t_plan, sched in plans if t_plan < t_s - 1e-9 and sched is not None]
        for ph in (made[-1].phases if made else []):
            if (getattr(ph, "kind", None) == "switch" and id(ph) not in used
                    and (ph.face_from, ph.face_to) == (f_from, f_to)):
                phase = ph
                used.add(id(ph))
                break
        rest = np.asarray(run.x[k], float)
        path = None if phase is None or phase.path is None else body_to_world(rest, phase.path)
        t_start = t_s - (float(phase.duration) if phase is not None else 0.0)
        out.append(Relocation(k, max(t_start, 0.0), t_s, f_from, f_to, rest, path))
    return out


def draw_relocation(ax, reloc: Relocation, slider: SliderParams, radius: float) -> list:
    """The pusher's path round the slider (dashed, the pusher's colour) and the switch marker:
    a small diamond where the pusher lands on the new face, with the face's number (from 1).
    Returns the artists (the animation shows them from their time on)."""
    from matplotlib import patheffects

    arts = []
    if reloc.world_path is not None:
        arts += ax.plot(reloc.world_path[:, 0], reloc.world_path[:, 1], color=PUSHER_COLOR, ls="--", lw=1.1,
                        alpha=0.9, zorder=6)
    landing = pusher_centre(reloc.rest, slider, radius, face=reloc.face_to)
    arts += ax.plot(*landing, ls="none", marker="D", ms=5, mfc="white", mec=FACE_SWITCH_COLOR, mew=1.3, zorder=9)
    away = landing - reloc.rest[:2]
    nx, ny = away / (np.linalg.norm(away) or 1.0)  # the label outside the slider, away from its centre
    arts.append(ax.annotate(f"face {reloc.face_to + 1}", landing, xytext=(9 * nx, 9 * ny), textcoords="offset points",
                            ha="left" if nx >= 0 else "right", va="bottom" if ny >= 0 else "top", fontsize=7,
                            color=FACE_SWITCH_COLOR, zorder=9,
                            path_effects=[patheffects.withStroke(linewidth=2.5, foreground="white")]))
    return arts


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
    return float(max(np.ptp(p[:, 0]), np.ptp(p[:, 1])) + 2 * slider_reach(slider))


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
