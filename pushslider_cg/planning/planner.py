"""Reference planner: a dynamically feasible nominal trajectory through a list of goals.

The nominal pushes with a sticking contact at the middle of the face (p_y* = 0, so
p_y' = 0 and the |p_y| bound holds with its whole margin left for feedback).  At
p_y = 0 the sticking body twist is linear in the pusher velocity, V = J u, and the
model (``model.py``, through the compiled ``pscg_dynamics``) gives J and the motion
cone gamma.  Three motion primitives follow, each with a constant body twist:

* straight: u = v (1, 0);
* turn left / right: u = v (1, -/+ k gamma_t), k = ``turn_fraction`` < 1 of the motion
  cone, so the feedback keeps room to steer both ways while sticking.

A constant twist moves the slider on a circle about a body-fixed instantaneous centre.
That centre lies straight beside the body point P = centre + R(theta) (r_x, 0) with
r_x = -v_y / omega, the same for both turn directions (the cone is symmetric at
p_y = 0), and P moves along the body x axis in every primitive.  So P is exactly a
Dubins car: forward only, speed v_x, minimum turning radius r = v_x / |omega|.  A goal
for the slider's centre is a goal for P, and the shortest path is a Dubins word
(LSL, RSR, LSR, RSL, RLR, LRL), which handles goals behind the slider and inside its
turning circle.  Point goals leave the heading free: headings are sampled at each goal
and dynamic programming over the goal sequence picks the shortest total path.  The
last goal is approached along a straight of ``approach_length`` (shortened where it does not
fit: a near or repeated last goal is no reason for a loop) so that the feedback
settles before the slider stops there (the pusher comes to rest: u* = 0 afterwards).

Sampling at the control period h keeps the input constant over each step (the
time-average of the primitives inside the step; exact, since V is linear in u), and
each next sample is the exact flow of that constant twist: the nominal satisfies the
model's sticking dynamics step by step under a zero-order hold.

Units: metres, seconds, radians (goal headings are radians here; the TOML and the
command line take degrees).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ..dynamics.angles import wrap
from ..dynamics.model import NU, NX
from ..dynamics.params import MPCSettings, SliderParams, check_finite, check_positive
from ..dynamics.ranges import Range

TWO_PI = 2.0 * math.pi
WORDS = ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL")
# turn direction of each primitive: +1 counter-clockwise (left), -1 clockwise, 0 straight
_TURN = {"L": 1.0, "R": -1.0, "S": 0.0}


class PlanningError(ValueError):
    """No feasible nominal for these goals and settings (the message says why)."""


@dataclass(frozen=True)
class PlannerSettings:
    """How the reference planner shapes the nominal.

    speed: pusher normal speed along the nominal, m/s (the scenario's ``velocity``).
    turn_fraction: fraction k of the motion cone used by the nominal's turns (0 < k < 1);
        smaller turns wider and leaves more room for feedback.
    approach_length: straight run-in to the last goal, m.
    heading_samples: candidate headings at each point goal (free heading).
    """

    speed: float = 0.05
    turn_fraction: float = 0.6
    approach_length: float = 0.03
    heading_samples: int = 36

    # The plan is sampled at the control period over its whole length, and its turning radius
    # grows as 1 / (turn_fraction x the cone): at 0.05 the radius is ~1.8 m (default slider), 12x
    # the default's; a slower speed only stretches the same path in time.  (The plan's size for
    # given goals is bounded before planning: scenarios.check_plan_size.)
    RANGES: ClassVar[dict] = {"speed": Range(0.001, 1.0, "m/s"), "turn_fraction": Range(0.05, 0.99),
                              "approach_length": Range(0.0, 1.0, "m"),
                              "heading_samples": Range(4, 360, "headings", integer=True)}

    def __post_init__(self):
        r = self.RANGES
        object.__setattr__(self, "speed", r["speed"].check("planner.speed", self.speed))
        k = check_finite("planner.turn_fraction", self.turn_fraction)
        if not 0.0 < k < 1.0:
            raise ValueError(f"planner.turn_fraction must lie in (0, 1), got {self.turn_fraction!r}")
        object.__setattr__(self, "turn_fraction", r["turn_fraction"].check("planner.turn_fraction", k))
        object.__setattr__(self, "approach_length", r["approach_length"].check("planner.approach_length",
                                                                                self.approach_length))
        r["heading_samples"].check("planner.heading_samples", self.heading_samples)


@dataclass(frozen=True)
class Primitives:
    """The three constant-twist motions at p_y = 0, from the model."""

    J: np.ndarray  # (3, 2): body twist [v_x, v_y, omega] per unit input [v_n, v_t]
    gamma_t: float  # motion-cone slope at p_y = 0 (gamma_b = -gamma_t)
    u: dict  # "S", "L", "R" -> input [v_n, v_t] (m/s)
    radius: float  # Dubins radius of P, m
    r_x: float  # P's offset ahead of the centre along the body x axis, m
    speed_p: float  # P's speed, m/s (the same in every primitive)

    def twist(self, u: np.ndarray) -> np.ndarray:
        """Body twists (3, n) of inputs u (2, n)."""
        return self.J @ u


_PRIMITIVES: dict = {}  # (slider, settings, bounds) -> Primitives: a replan in a tick skips the model calls


def primitives(slider: SliderParams, settings: PlannerSettings, mpc: MPCSettings | None = None,
               model=None) -> Primitives:
    """The straight and turning primitives, from the compiled model at p_y = 0."""
    key = (slider, settings, None if mpc is None else (mpc.v_n_min, mpc.v_n_max, mpc.v_t_max), id(model))
    if key not in _PRIMITIVES:
        _PRIMITIVES[key] = _primitives(slider, settings, mpc, model)
    return _PRIMITIVES[key]


def _primitives(slider, settings, mpc, model) -> Primitives:
    from ..dynamics import native  # the compiled model; imported here so that geometry stays testable

    f = (model or native.load()).fn["pscg_dynamics"]
    s = slider.vector()
    cols = []
    for u in ((1.0, 0.0), (0.0, 1.0)):  # V is linear in u while sticking: two evaluations give J
        F, _ = f([0.0, 0.0, 0.0, 0.0], list(u), s)
        cols.append(np.asarray(F)[:3, 0])
    J = np.column_stack(cols)
    _, gamma = f([0.0, 0.0, 0.0, 0.0], [1.0, 0.0], s)
    gamma_t, gamma_b = (float(g) for g in np.asarray(gamma).ravel())
    if abs(gamma_t + gamma_b) > 1e-9 * abs(gamma_t):
        raise PlanningError(f"motion cone not symmetric at p_y = 0 (gamma_t {gamma_t}, gamma_b {gamma_b})")
    v, k = settings.speed, settings.turn_fraction
    vt = k * gamma_t * v
    if mpc is not None:
        if not mpc.v_n_min <= v <= mpc.v_n_max:
            raise PlanningError(f"planner speed {v} m/s lies outside [v_n_min, v_n_max] = "
                                f"[{mpc.v_n_min}, {mpc.v_n_max}] m/s")
        vt = min(vt, 0.9 * mpc.v_t_max)  # a v_t bound tighter than the cone caps the turn
    u = {"S": np.array([v, 0.0]), "L": np.array([v, -vt]), "R": np.array([v, vt])}
    VL, VR, VS = J @ u["L"], J @ u["R"], J @ u["S"]
    if not (VL[2] > 0 > VR[2] and abs(VS[1]) < 1e-12 * v and abs(VS[2]) < 1e-12 * v):
        raise PlanningError(f"unexpected primitive twists: straight {VS}, left {VL}, right {VR}")
    r_x = -VL[1] / VL[2]
    return Primitives(J=J, gamma_t=gamma_t, u=u, radius=VL[0] / VL[2], r_x=r_x, speed_p=VL[0])


# ---------------------------------------------------------------------------
# Dubins paths of P (vectorised over arrays of start and end poses)
def _mod2pi(a):
    return a - TWO_PI * np.floor(a * (1.0 / TWO_PI))  # as np.mod, several times faster


def _dubins_words(alpha, beta, d):
    """Normalised (unit radius) segment lengths (t, p, q) of each Dubins word; nan where the
    word does not exist.  alpha, beta: start/end headings relative to the chord; d: chord
    length / radius.  Shkel & Lumelsky's closed forms; every candidate is also checked by
    forward integration in ``_endpoint`` before it is used."""
    sa, sb, ca_, cb = np.sin(alpha), np.sin(beta), np.cos(alpha), np.cos(beta)
    cab = np.cos(alpha - beta)
    out = {}
    with np.errstate(invalid="ignore"):
        p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb)
        tmp = np.arctan2(cb - ca_, d + sa - sb)
        out["LSL"] = (_mod2pi(-alpha + tmp), np.where(p2 >= 0, np.sqrt(np.abs(p2)), np.nan), _mod2pi(beta - tmp))
        p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa)
        tmp = np.arctan2(ca_ - cb, d - sa + sb)
        out["RSR"] = (_mod2pi(alpha - tmp), np.where(p2 >= 0, np.sqrt(np.abs(p2)), np.nan), _mod2pi(-beta + tmp))
        p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb)
        p = np.where(p2 >= 0, np.sqrt(np.abs(p2)), np.nan)
        tmp = np.arctan2(-ca_ - cb, d + sa + sb) - np.arctan2(-2.0, p)
        out["LSR"] = (_mod2pi(-alpha + tmp), p, _mod2pi(-beta + tmp))
        p2 = d * d - 2 + 2 * cab - 2 * d * (sa + sb)
        p = np.where(p2 >= 0, np.sqrt(np.abs(p2)), np.nan)
        tmp = np.arctan2(ca_ + cb, d - sa - sb) - np.arctan2(2.0, p)
        out["RSL"] = (_mod2pi(alpha - tmp), p, _mod2pi(beta - tmp))
        c = (6 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8
        p = np.where(np.abs(c) <= 1, _mod2pi(TWO_PI - np.arccos(np.clip(c, -1, 1))), np.nan)
        t = _mod2pi(alpha - np.arctan2(ca_ - cb, d - sa + sb) + p / 2)
        out["RLR"] = (t, p, _mod2pi(alpha - beta - t + p))
        c = (6 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8
        p = np.where(np.abs(c) <= 1, _mod2pi(TWO_PI - np.arccos(np.clip(c, -1, 1))), np.nan)
        t = _mod2pi(-alpha - np.arctan2(ca_ - cb, d + sa - sb) + p / 2)
        out["LRL"] = (t, p, _mod2pi(-alpha + beta - t + p))
    return out


def _advance(x, y, th, kind: str, length, r):
    """Pose of a Dubins car (radius r) after one segment of path length ``length``."""
    turn = _TURN[kind]
    if turn == 0.0:
        return x + length * np.cos(th), y + length * np.sin(th), th
    dth = turn * length / r
    return (x + turn * r * (np.sin(th + dth) - np.sin(th)),
            y - turn * r * (np.cos(th + dth) - np.cos(th)), th + dth)


def _endpoint(start, word: str, lengths, r):
    x, y, th = start
    for kind, length in zip(word, lengths):
        x, y, th = _advance(x, y, th, kind, length, r)
    return x, y, th


def dubins_lengths(start, end, r: float):
    """Shortest Dubins path length between pose arrays start (3, ...) and end (3, ...) with
    radius r, and the index of its word in WORDS and its segment lengths (3, ...) in m.

    The closed forms give each word's lengths; the shortest is then checked by forward
    integration (``_endpoint``), and a word whose path would not end at ``end`` is dropped
    and the next shortest taken (a guard: the tests find none)."""
    start = [np.asarray(v, float) for v in start]
    end = [np.asarray(v, float) for v in end]
    dx, dy = end[0] - start[0], end[1] - start[1]
    d = np.hypot(dx, dy) / r
    chord = np.arctan2(dy, dx)
    alpha, beta = _mod2pi(start[2] - chord), _mod2pi(end[2] - chord)
    words = _dubins_words(alpha, beta, d)
    shape = np.broadcast(d, alpha, beta).shape
    segs = np.stack([np.stack(np.broadcast_arrays(*words[w])) for w in WORDS]) * r  # (6, 3, ...)
    totals = segs.sum(axis=1)
    totals = np.where(np.isfinite(totals), totals, np.inf)
    for _ in range(len(WORDS)):
        best_w = np.argmin(totals, axis=0)
        best = np.take_along_axis(totals, best_w[None], 0)[0]
        best_seg = np.take_along_axis(segs, best_w[None, None], 0)[0]
        bad = np.zeros(shape, bool)
        for iw, w in enumerate(WORDS):
            m = (best_w == iw) & np.isfinite(best)
            if not m.any():
                continue
            st = [np.broadcast_to(v, shape)[m] for v in start]
            en = [np.broadcast_to(v, shape)[m] for v in end]
            ex, ey, eth = _endpoint(st, w, best_seg[:, m], r)
            miss = np.hypot(ex - en[0], ey - en[1]) + np.abs(np.angle(np.exp(1j * (eth - en[2])))) * r
            bad[m] = ~(miss < 1e-7 + 1e-9 * best[m])
        if not bad.any():
            break
        np.put_along_axis(totals, best_w[None], np.where(bad, np.inf, best)[None], 0)
    best_w = np.where(np.isfinite(best), best_w, -1)
    return best, best_w, best_seg


# ---------------------------------------------------------------------------
@dataclass
class Goal:
    """A goal for the slider's centre: position (m) and optional heading (rad)."""

    xy: tuple
    theta: float | None = None


def check_goals(goals, name: str = "goals", with_heading: bool | None = None) -> list[Goal]:
    """Goals as [[x, y], ...] (free heading) or [[x, y, theta_deg], ...] (poses, degrees),
    or Goal objects; ValueError naming the first bad entry."""
    want = "[x, y, theta_deg]" if with_heading else "[x, y]" if with_heading is False else "[x, y] or [x, y, theta_deg]"
    if isinstance(goals, (str, bytes, dict)) or not hasattr(goals, "__iter__"):
        raise ValueError(f"{name} must be a list of {want}, got {goals!r}")
    out = []
    for i, g in enumerate(goals):
        if isinstance(g, Goal):
            out.append(g)
            continue
        if isinstance(g, (str, bytes, dict)) or not hasattr(g, "__iter__"):
            raise ValueError(f"{name}[{i}] must be a list of numbers, got {g!r}")
        g = list(g)
        n = 3 if with_heading else 2 if with_heading is False else len(g)
        if len(g) != n or n not in (2, 3):
            raise ValueError(f"{name}[{i}] must be {want}, got {g!r}")
        vals = [check_finite(f"{name}[{i}][{j}]", v) for j, v in enumerate(g)]
        out.append(Goal((vals[0], vals[1]), math.radians(vals[2]) if n == 3 else None))
    if not out:
        raise ValueError(f"{name} must not be empty")
    return out


@dataclass
class Plan:
    """A nominal trajectory sampled at the control period.

    t: (K+1,) s; Xs: (4, K+1) states [x m, y m, theta rad, p_y m]; Us: (2, K) inputs
    [v_n, v_t] m/s, Us[:, n] held over [t_n, t_n+1]; the trajectory ends at rest at
    ``t_end`` (u* = 0 after it).  ``goal_times``: when the nominal passes each goal (s).
    """

    t: np.ndarray
    Xs: np.ndarray
    Us: np.ndarray
    h: float
    t_end: float
    goal_times: list
    segments: list  # (kind "L"/"S"/"R", length of P's path m, duration s)
    primitives: Primitives
    plan_time_s: float = 0.0
    headings: list = field(default_factory=list)  # chosen heading at each goal, rad

    def state_at(self, tau) -> np.ndarray:
        """Nominal states (4, n) at times tau (n,), s: the exact flow within each step."""
        tau = np.clip(np.atleast_1d(np.asarray(tau, float)), 0.0, self.t[-1])
        k = np.minimum((tau / self.h).astype(int), self.Us.shape[1] - 1)
        dt = tau - self.t[k]
        return flow(self.Xs[:, k], self.primitives.twist(self.Us[:, k]), dt)

    def input_at(self, tau) -> np.ndarray:
        """Nominal inputs (2, n) held at times tau (n,)."""
        tau = np.clip(np.atleast_1d(np.asarray(tau, float)), 0.0, self.t[-1])
        k = np.minimum((tau / self.h + 1e-9).astype(int), self.Us.shape[1] - 1)
        return self.Us[:, k]

    def window(self, tau: float, N: int, h: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """The nominal from time tau (s) for a controller: states (4, N+1) at tau + n h and
        inputs (2, N).  Each window step straddles two plan steps when tau falls between
        samples: its input is their time-weighted one (the twist is linear in the input, so
        this is the step's average twist)."""
        h = self.h if h is None else h
        k = int(tau / self.h + 1e-9)
        f = min(max(tau / self.h - k, 0.0), 1.0)
        last = self.Us.shape[1] - 1
        i0 = np.minimum(k + np.arange(N), last)
        i1 = np.minimum(i0 + 1, last)
        return self.state_at(tau + h * np.arange(N + 1)), (1.0 - f) * self.Us[:, i0] + f * self.Us[:, i1]


def flow(X: np.ndarray, V: np.ndarray, dt) -> np.ndarray:
    """Exact flow of constant body twists V (3, n) for times dt from states X (4, n)."""
    X, V = np.atleast_2d(X), np.atleast_2d(V)
    dt = np.broadcast_to(np.asarray(dt, float), X.shape[1:])
    vx, vy, om = V
    a = om * dt
    small = np.abs(a) < 1e-9
    safe = np.where(small, 1.0, om)
    s = np.where(small, dt - om * om * dt**3 / 6, np.sin(a) / safe)  # sin(a)/om
    c = np.where(small, om * dt * dt / 2, (1 - np.cos(a)) / safe)  # (1 - cos a)/om
    bx, by = s * vx - c * vy, c * vx + s * vy
    th = X[2]
    out = X.copy()
    out[0] += np.cos(th) * bx - np.sin(th) * by
    out[1] += np.sin(th) * bx + np.cos(th) * by
    out[2] += a
    return out


def _p_pose(x, y, th, r_x):
    return x + r_x * np.cos(th), y + r_x * np.sin(th), th


def plan_path(start, goals, slider: SliderParams | None = None, mpc: MPCSettings | None = None,
              settings: PlannerSettings | None = None, model=None, rest_steps: int | None = None) -> Plan:
    """Plan a dynamically feasible nominal from ``start`` through ``goals``.

    start: state [x m, y m, theta rad, p_y m] (the nominal starts at p_y* = 0 from its pose).
    goals: list of Goal, or [[x, y], ...] / [[x, y, theta_deg], ...] (degrees, as in TOML).
    slider, mpc: the controller's model and MPC settings (bounds, h, N).
    rest_steps: samples at rest after the last goal (default: the horizon N + 1).
    Returns a Plan; raises PlanningError when no path exists, ValueError on bad input.
    """
    t0 = time.perf_counter()
    slider, mpc = slider or SliderParams(), mpc or MPCSettings()
    settings = settings or PlannerSettings()
    start = np.asarray(start, float).reshape(-1)
    if start.shape != (NX,) or not np.all(np.isfinite(start)):
        raise ValueError(f"start state must be 4 finite numbers [x, y, theta, p_y], got {start.tolist()}")
    start = start.copy()
    start[2] = wrap(start[2])  # a heading of 2 pi + 0.1 plans like 0.1 (the plan starts in (-pi, pi])
    goals = check_goals(goals)
    prim = primitives(slider, settings, mpc, model)
    segments, headings, goal_times = _route_with_run_in(start, goals, prim, settings)
    plan = _sample(start, segments, prim, mpc.h, mpc.N + 1 if rest_steps is None else rest_steps)
    plan.headings, plan.goal_times = headings, goal_times
    plan.plan_time_s = time.perf_counter() - t0
    return plan


def _candidate_headings(goal: Goal, n: int) -> np.ndarray:
    if goal.theta is not None:
        return np.array([goal.theta])
    return np.arange(n) * (TWO_PI / n)


RUN_IN_FRACTIONS = (1.0, 0.5)  # of approach_length, tried in turn until one fits (each one more DP)


def _route_with_run_in(start, goals, prim: Primitives, settings: PlannerSettings):
    """The shortest route through the goals with the longest straight run-in to the last goal,
    up to ``approach_length``, that fits: a run-in fits when the route with it is at most its
    own length longer than the route without one.  A last goal nearer than the run-in (29 mm
    straight ahead), or the same point as the goal before it, would otherwise need a loop to
    line the run-in up; there the run-in is shortened (to none at all for a repeated goal)."""
    app = settings.approach_length
    if app <= 0:
        return _shortest_route(start, goals, prim, settings, 0.0)
    direct = _shortest_route(start, goals, prim, settings, 0.0)
    base = sum(L for _, L, _ in direct[0])
    for frac in RUN_IN_FRACTIONS:
        route = _shortest_route(start, goals, prim, settings, frac * app)
        if sum(L for _, L, _ in route[0]) <= base + frac * app + 1e-9:
            return route
    return direct


def _shortest_route(start, goals, prim: Primitives, settings: PlannerSettings, app: float):
    """Segments (kind, length, duration) of the shortest Dubins route of P through the goals
    ending with a straight run-in of ``app`` (m) to the last, by dynamic programming over the
    candidate headings at each goal."""
    r, r_x = prim.radius, prim.r_x
    # nodes of each stage: P poses (3, n_k) at the goals; the last goal's approach point too
    stages = []
    for i, g in enumerate(goals):
        th = _candidate_headings(g, settings.heading_samples)
        px, py, _ = _p_pose(g.xy[0], g.xy[1], th, r_x)
        if i == len(goals) - 1 and app > 0:
            stages.append(("approach", np.array([px - app * np.cos(th), py - app * np.sin(th), th])))
        stages.append(("goal", np.array([px, py, th])))
    prev = np.array(_p_pose(start[0], start[1], start[2], r_x))[:, None]
    cost = np.zeros(1)
    back = []
    for kind, nodes in stages:
        if kind == "goal" and back and back[-1][0] == "approach":
            # approach -> goal: the straight run-in along the same heading, one to one
            L = np.full(nodes.shape[1], app)
            back.append((kind, nodes, np.arange(nodes.shape[1]), None, L))
            cost = cost + L
            prev = nodes
            continue
        total, word, segs = dubins_lengths(prev[:, :, None], nodes[:, None, :], r)  # (n_prev, n_next)
        with np.errstate(invalid="ignore"):
            c = cost[:, None] + total
        arg = np.argmin(c, axis=0)
        cols = np.arange(nodes.shape[1])
        cost = c[arg, cols]
        back.append((kind, nodes, arg, word[arg, cols], segs[:, arg, cols]))
        prev = nodes
    if not np.any(np.isfinite(cost)):
        raise PlanningError("no Dubins path found through the goals")
    j = int(np.argmin(cost))
    legs, headings = [], []
    for kind, nodes, arg, word, segs in reversed(back):
        if word is None:
            legs.append((kind, [("S", float(segs[j]))]))
        else:
            legs.append((kind, list(zip(WORDS[int(word[j])], (float(v) for v in segs[:, j])))))
        if kind == "goal":
            headings.append(float(nodes[2, j]))
        j = int(arg[j])
    legs.reverse()
    headings.reverse()
    segments, goal_times = [], []
    for kind, leg in legs:
        for k, L in leg:
            if L <= 1e-12:
                continue
            if segments and segments[-1][0] == k:  # a leg may end with the turn the next begins with
                L += segments.pop()[1]
            segments.append((k, L, L / prim.speed_p))
        t = sum(d for _, _, d in segments)
        if kind == "goal":
            goal_times.append(t)
    return segments, headings, goal_times


def _sample(start, segments, prim: Primitives, h: float, rest_steps: int) -> Plan:
    """Zero-order-hold samples of the segment sequence at period h, then rest."""
    bounds = np.concatenate([[0.0], np.cumsum([d for _, _, d in segments])])
    t_end = float(bounds[-1])
    K_move = int(math.ceil(t_end / h - 1e-9))
    K = K_move + max(int(rest_steps), 1)
    t = h * np.arange(K + 1)
    # the integral of the piecewise-constant input is piecewise linear: its increments over
    # each step are h times the step's time-averaged input
    u_seg = np.array([prim.u[kind] for kind, _, _ in segments]).T if segments else np.zeros((NU, 0))
    u_int = np.concatenate([np.zeros((NU, 1)), np.cumsum(u_seg * np.diff(bounds), axis=1)], axis=1)
    U_cum = np.array([np.interp(t, bounds, u_int[i]) for i in range(NU)])
    Us = np.diff(U_cum, axis=1) / h
    Xs = _integrate(np.array([start[0], start[1], start[2], 0.0]), prim.twist(Us), h)
    return Plan(t=t, Xs=Xs, Us=Us, h=h, t_end=t_end, goal_times=[], segments=list(segments), primitives=prim)


def _integrate(x0: np.ndarray, V: np.ndarray, h: float) -> np.ndarray:
    """States (4, K+1) from x0 under the body twists V (3, K), each held for h: the exact
    flow, vectorised (heading by cumulative sum, then each step's body displacement rotated
    by the heading at its start)."""
    K = V.shape[1]
    th = x0[2] + np.concatenate([[0.0], np.cumsum(V[2] * h)])
    body = flow(np.zeros((NX, K)), V, h)  # each step's displacement in its own start frame
    c, s = np.cos(th[:-1]), np.sin(th[:-1])
    dx, dy = c * body[0] - s * body[1], s * body[0] + c * body[1]
    X = np.zeros((NX, K + 1))
    X[0] = x0[0] + np.concatenate([[0.0], np.cumsum(dx)])
    X[1] = x0[1] + np.concatenate([[0.0], np.cumsum(dy)])
    X[2] = th
    X[3] = x0[3]
    return X
