"""Circular obstacles: the slider footprint's clearance, and routes that keep it.

The footprint is the slider's a x b rectangle at its pose; an obstacle is a circle
[x, y, r] (m).  ``clearance`` is the signed distance between them (negative when they
overlap): the distance from the circle's centre to the rectangle, in the body frame,
minus r.  One rule for plans and runs: a route is clear when the clearance stays at least
``margin`` (>= 0) at every sample (``is_clear``), and a run collides when the clearance falls
below zero, the footprint overlapping the circle (``is_collision``); touching (clearance 0)
is clear at margin 0 and no collision.

For goals (targets, poses) ``plan_clear_route`` plans the Dubins route of ``planner``
through the goals, and where it comes within the margin inserts a via point (a point goal
with a free heading) taken from rings around the obstacle it hits and its neighbours (and,
on the first leg, around the start): every candidate is planned, the route with the least
violation (then the shortest) kept, and this repeated (at most ``MAX_DETOURS`` via points).
No clear route: ``PlanningError`` (the command says so in one line, exit 2, before the run;
a replan inside a run keeps the least-violating route and says so).  The track references
use the trajectory optimisation of ``references.py`` with a clearance constraint per
obstacle and step on ``cover_circles`` (four circles that cover the footprint; conservative).

The pusher itself is not part of the footprint.
"""
from __future__ import annotations

import math
import time

import numpy as np

from ..dynamics.params import check_finite

MAX_DETOURS = 4  # via points inserted at most
RING_ANGLES = 16  # candidate via points per ring
RING_GAPS = (0.01, 0.04, 0.08, 0.14)  # m: rings of via points this far beyond the footprint's reach
CHECK_DT = 0.05  # s: the clearance of a planned route is checked this often (and at every sample)


def is_clear(c, margin: float = 0.0):
    """Whether clearance(s) ``c`` (m) keep the margin: the rule of every planned route."""
    return np.asarray(c) >= margin


def is_collision(c):
    """Whether clearance(s) ``c`` (m) are a collision (an overlap): the rule of every run;
    ``not is_collision(c)`` is ``is_clear(c, 0)``."""
    return ~is_clear(c, 0.0)


def check_obstacles(obstacles, margin, name: str = "scenario.obstacles") -> tuple[tuple, float]:
    """[[x, y, r], ...] (m) and the margin (m, >= 0) as tuples; ValueError naming the bad
    entry (not a list of three numbers, not finite, r <= 0)."""
    if isinstance(obstacles, (str, bytes, dict)) or not hasattr(obstacles, "__iter__"):
        raise ValueError(f"{name} must be a list of [x, y, r] (m), got {obstacles!r}")
    out = []
    for i, o in enumerate(obstacles):
        if isinstance(o, (str, bytes, dict)) or not hasattr(o, "__iter__") or len(list(o)) != 3:
            raise ValueError(f"{name}[{i}] must be [x, y, r] (m), got {o!r}")
        x, y, r = (check_finite(f"{name}[{i}][{j}]", v) for j, v in enumerate(o))
        if r <= 0:
            raise ValueError(f"{name}[{i}] has radius r = {r!r}: it must be > 0")
        out.append((x, y, r))
    m = check_finite("scenario.margin", margin)
    if m < 0:
        raise ValueError(f"scenario.margin must be >= 0 (m), got {margin!r}")
    return tuple(out), m


def clearance(states, obstacles, a: float, b: float) -> np.ndarray:
    """Signed clearance (m) between the a x b footprint at each state (4 or 3, n) and each
    obstacle: shape (n_obstacles, n); negative where they overlap."""
    X = np.atleast_2d(np.asarray(states, float))
    if X.shape[0] not in (3, 4):
        X = X.T
    out = np.empty((len(obstacles), X.shape[1]))
    c, s = np.cos(X[2]), np.sin(X[2])
    for i, (ox, oy, r) in enumerate(obstacles):
        dx, dy = ox - X[0], oy - X[1]
        bx, by = np.abs(c * dx + s * dy) - a / 2, np.abs(-s * dx + c * dy) - b / 2  # centre in the body frame
        outside = np.hypot(np.maximum(bx, 0.0), np.maximum(by, 0.0))
        inside = np.minimum(np.maximum(bx, by), 0.0)  # <= 0: depth inside the rectangle
        out[i] = outside + inside - r
    return out


def min_clearance(states, obstacles, a: float, b: float) -> tuple[float, int, int]:
    """(smallest clearance m, obstacle index, sample index); (inf, -1, -1) without obstacles."""
    if not obstacles:
        return math.inf, -1, -1
    c = clearance(states, obstacles, a, b)
    i, k = np.unravel_index(int(np.argmin(c)), c.shape)
    return float(c[i, k]), int(i), int(k)


def cover_circles(slider) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Four circles (body-frame centres x, y and radii, m) whose union covers the a x b
    footprint: one per quarter, each through its quarter's corners."""
    a, b = slider.a, slider.b
    cx = np.array([-a / 4, a / 4, -a / 4, a / 4])
    cy = np.array([-b / 4, -b / 4, b / 4, b / 4])
    return cx, cy, np.full(4, math.hypot(a / 4, b / 4))


def check_start(x0, obstacles, margin: float, a: float, b: float, what: str = "the start x0") -> None:
    """ValueError when the footprint at x0 overlaps an obstacle (or lies within the margin)."""
    c, i, _ = min_clearance(np.asarray(x0, float)[:3, None], obstacles, a, b)
    if not is_clear(c, margin):
        o = obstacles[i]
        where = "overlaps" if c < 0 else f"lies within the margin {margin * 1e3:g} mm of"
        raise ValueError(f"scenario.obstacles[{i}] {list(o)} {where} the slider at {what} "
                         f"(clearance {c * 1e3:.1f} mm)")


def clearance_summary(xs: np.ndarray, sc, plan=None) -> dict:
    """The summary's obstacle part: the smallest clearance of the driven states xs (n, 4)
    (every tick) and of the plan to the scenario's obstacles, and whether one was hit."""
    if not sc.obstacles:
        return {"obstacles": [], "min_clearance_m": None, "collided": False}
    a, b = sc._slider.a, sc._slider.b
    c, i, k = min_clearance(xs.T, sc.obstacles, a, b)
    out = {"obstacles": [list(o) for o in sc.obstacles], "margin_m": sc.margin, "min_clearance_m": c,
           "min_clearance_obstacle": i, "collided": bool(is_collision(c))}
    if plan is not None:
        out["planned_min_clearance_m"] = min_clearance(plan.Xs, sc.obstacles, a, b)[0]
    return out


# ---------------------------------------------------------------------------
# routes for goals
def route_clearance(plan, obstacles, a: float, b: float) -> tuple[float, float]:
    """(smallest clearance m, time s where it is reached) of a Plan's footprint, checked at
    every sample and every CHECK_DT in between (the exact flow)."""
    tau = np.union1d(plan.t, np.arange(0.0, plan.t[-1], CHECK_DT))
    c = clearance(plan.state_at(tau), obstacles, a, b).min(axis=0)
    k = int(np.argmin(c))
    return float(c[k]), float(tau[k])


def _violation(plan, obstacles, margin, a, b):
    """(integral over time of the clearance missing below the margin, m s; time s and
    obstacle index of the first sample below it, or None when the route is clear)."""
    tau = np.union1d(plan.t, np.arange(0.0, plan.t[-1], CHECK_DT))
    c = clearance(plan.state_at(tau), obstacles, a, b)
    short = np.maximum(margin - c, 0.0).max(axis=0)
    bad = np.nonzero(~is_clear(c, margin).all(axis=0))[0]
    if bad.size == 0:
        return 0.0, None
    k = int(bad[0])
    dt = np.diff(tau, append=tau[-1])
    return float(np.sum(short * dt)), (float(tau[k]), int(np.argmin(c[:, k])))


def _pusher_violation(plan, obstacles, margin):
    """The same for the pusher disc on its moves round the slider (a face plan's), or (0, None)."""
    if not hasattr(plan, "pusher_clearance"):
        return 0.0, None
    c, t, j = plan.pusher_clearance(obstacles, plan.pusher_radius)
    if is_clear(c, margin):
        return 0.0, None
    return float(margin - c) * 0.1, (t, j)  # weighted as a tenth of a second of footprint violation


def _route_violation(plan, obstacles, margin, a, b):
    """Footprint and pusher together: the summed violation and the first hit in time."""
    v1, h1 = _violation(plan, obstacles, margin, a, b)
    v2, h2 = _pusher_violation(plan, obstacles, margin)
    hits = [h for h in (h1, h2) if h is not None]
    return v1 + v2, (min(hits) if hits else None)


_ROUTES: dict = {}  # a route planned before the run (the check) is not planned again by the run


def plan_clear_route(start, goals, slider, mpc, settings, obstacles, margin: float, strict: bool = True,
                     planner=None):
    """A planner.Plan through ``goals`` whose footprint keeps ``margin`` from every obstacle
    (see the module docstring); its goal_times are the real goals' (via points dropped).
    ``planner(start, goals) -> Plan`` replaces the Dubins planner (the face planner's route,
    whose pusher moves round the slider keep the margin too; not cached: it depends on the
    pusher's face); ``plan.is_goal`` marks the real goals among the route's.
    A start already nearer an obstacle than the margin (a push moved it there) asks only
    that the route keep the start's clearance less 1 mm.  No clear route: PlanningError
    when ``strict`` (the plan before the run), else the route found with the least
    violation, marked ``plan.clear = False`` (a replan inside a run: the run goes on and
    its clearance is reported)."""
    from .planner import Goal, PlanningError, check_goals, plan_path

    t0 = time.perf_counter()
    goals = check_goals(goals)
    obstacles = tuple(tuple(float(v) for v in o) for o in obstacles)
    key = (tuple(np.round(np.asarray(start, float), 12)), tuple((g.xy, g.theta) for g in goals), slider, mpc,
           settings, obstacles, margin)
    if planner is None and key in _ROUTES:
        return _ROUTES[key]
    a, b = slider.a, slider.b
    c0 = min_clearance(np.asarray(start, float)[:3, None], obstacles, a, b)[0]
    margin = max(min(margin, c0 - 1e-3), 0.0)
    for i, g in enumerate(goals):
        pose = np.array([[g.xy[0]], [g.xy[1]], [0.0 if g.theta is None else g.theta]])
        if g.theta is None:  # a point goal: clear at some heading? the footprint's inner circle must be
            c = min(math.hypot(g.xy[0] - ox, g.xy[1] - oy) - r - min(a, b) / 2 for ox, oy, r in obstacles)
        else:
            c = float(clearance(pose, obstacles, a, b).min())
        if c < margin and strict:
            raise PlanningError(f"no collision-free route: goal {i + 1} {_fmt_goal(g)} lies within "
                                f"{margin * 1e3:g} mm of an obstacle (clearance {c * 1e3:.1f} mm)")
    is_goal = [True] * len(goals)
    seq = list(goals)

    def plan_of(seq):
        try:
            return plan_path(start, seq, slider, mpc, settings) if planner is None else planner(start, seq)
        except PlanningError:
            return None

    best = plan_of(seq)
    if best is None:
        raise PlanningError("no route through the goals" + (" (Dubins)" if planner is None else ""))
    viol, hit = _route_violation(best, obstacles, margin, a, b)
    foot = 0.5 * math.hypot(a, b)
    tried = 0
    for tried in range(1, MAX_DETOURS + 1):
        if hit is None:
            break
        t_hit, j = hit
        leg = min(int(np.searchsorted(np.asarray(best.goal_times), t_hit)), len(seq) - 1)  # the goal after the hit
        cands = []
        # a face route costs ~10x a Dubins route to plan: half the angles, the two nearest rings
        rings = (RING_ANGLES, RING_GAPS) if planner is None else (RING_ANGLES // 2, RING_GAPS[:2])
        for via in _via_points(obstacles, j, margin + foot, start if leg == 0 else None, *rings):
            if min(math.hypot(via[0] - ox, via[1] - oy) - r for ox, oy, r in obstacles) < margin + foot:
                continue  # a via point the footprint cannot stand on
            trial = seq[:leg] + [Goal(via, None)] + seq[leg:]
            p = plan_of(trial)
            if p is not None:
                v, h2 = _route_violation(p, obstacles, margin, a, b)
                cands.append((v, p.t_end, trial, p, h2))
        if not cands:
            break
        v, _, trial, p, h2 = min(cands, key=lambda c: (c[0], c[1]))
        if v >= viol:  # no via point on this obstacle's rings makes it better
            break
        viol, seq, best, hit = v, trial, p, h2
    is_goal = [any(g is q for q in goals) for g in seq]
    best.clear = hit is None
    if hit is not None and strict:
        where = f" (the best route found still comes within the margin of obstacle {hit[1]} " \
                f"{list(obstacles[hit[1]])} at t = {hit[0]:.1f} s)"
        raise PlanningError(f"no collision-free route through the goals with margin {margin * 1e3:g} mm found "
                            f"(searched {tried} detour via point(s) of at most {MAX_DETOURS}; the search is "
                            f"local: a route around the whole field may need goals placed as via points){where}")
    best.goal_times = [t for t, g in zip(best.goal_times, is_goal) if g]
    best.headings = [hd for hd, g in zip(best.headings, is_goal) if g]
    best.via_points = [list(g.xy) for g, real in zip(seq, is_goal) if not real]
    best.is_goal = is_goal
    best.plan_time_s = time.perf_counter() - t0
    if best.clear and planner is None:  # (a least-violating route is not kept: a strict call must not find it)
        _ROUTES[key] = best
    if len(_ROUTES) > 64:
        _ROUTES.pop(next(iter(_ROUTES)))
    return best


def _via_points(obstacles, hit: int, reach: float, start=None, n_angles: int = RING_ANGLES,
                gaps: tuple = RING_GAPS) -> list:
    """Candidate via points: rings (RING_GAPS beyond ``reach``, RING_ANGLES each) around the
    obstacle hit and every obstacle within 0.3 m of it (a field is passed around as a whole),
    and, on the first leg, a ring around the start (room to turn away from a wall)."""
    hx, hy, hr = obstacles[hit]
    out = []
    angles = np.arange(n_angles) * (2 * math.pi / n_angles)
    for ox, oy, r in obstacles:
        if math.hypot(ox - hx, oy - hy) - r - hr > 0.3:
            continue
        for extra in gaps:
            ring = r + reach + extra
            out += [(ox + ring * math.cos(t), oy + ring * math.sin(t)) for t in angles]
    if start is not None:
        for ring in (0.12, 0.2):
            out += [(start[0] + ring * math.cos(t), start[1] + ring * math.sin(t)) for t in angles]
    return out


def _fmt_goal(g) -> str:
    xy = f"({g.xy[0]:.4g}, {g.xy[1]:.4g}"
    return xy + (")" if g.theta is None else f", {math.degrees(g.theta):.4g} deg)")
