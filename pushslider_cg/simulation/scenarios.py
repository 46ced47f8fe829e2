"""The paper's closed-loop experiments: nominal trajectories and scripted events.

* ``line``: track x*(t) = [v t, 0, 0, 0], u* = [v, 0]; when the slider first
  reaches x = perturb_at_x its state jumps by ``perturbation``.
* ``targets``: push the slider through points [x, y] in turn and stop at the last;
  ``poses``: the same through poses [x, y, theta_deg].  The default nominal
  (``reference = "path"``) is planned through all goals before the run and tracked
  along its own time; ``reference = "paper"`` is the paper's: each tick, the straight
  line at speed v from the slider towards the current target (the frame F_c, in
  world coordinates).  Optionally the state jumps by ``perturbation`` once, at time
  ``perturb_at_s`` (default: none).

``make_scenario`` is the validated entry point: unknown keys and bad values raise
ValueError naming the field and the value.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, fields

import numpy as np

from ..dynamics.params import check_finite, check_numbers, check_positive
from ..dynamics import ranges as rg
from ..dynamics.ranges import Range, check_count, check_entries
from ..planning.planner import PlannerSettings, check_goals, plan_path, primitives
from ..planning.tracking import PathTracker
from ..user_input import check_choice, check_known
from ..planning.obstacles import check_obstacles, plan_clear_route
from .track import TRACK_KEYS, TrackScenario
from ..planning.faces import FacePlanner, FacePlannerSettings
from .face_switching import FaceContact, FaceRoute, RoutePlan

SCENARIOS = ("line", "targets", "poses", "track")
# SCENARIO_KEYS (below the scenario classes, whose fields they are): the keys a user may set
# for each scenario ([scenario] section, make_scenario keywords).


def straight_nominal(start_xy, heading: float, v: float, N: int, h: float, t0: float = 0.0):
    """The nominal of a straight push, for ``FOMController.control(x0, Xs, Us)``.

    start_xy: (x, y) [m] where the push starts (at time 0); heading: direction of travel and
    the slider's orientation theta [rad]; v: pushing speed [m/s] (the nominal input is
    u* = [v, 0], straight on, contact at the face centre p_y = 0); N: horizon [steps];
    h: period [s]; t0: time [s] of the first nominal step (the line scenario's t).

    Returns Xs, shape (4, N+1), rows [x m, y m, theta rad, p_y m] at t0 + n h, n = 0..N,
    and Us, shape (2, N), rows [v_n m/s, v_t m/s].  ValueError on a bad argument.
    """
    if isinstance(N, bool) or not isinstance(N, (int, np.integer)) or N < 1:
        raise ValueError(f"N must be an integer >= 1, got {N!r}")
    check_positive("h", h)
    check_finite("v", v)
    check_finite("heading", heading)
    check_finite("t0", t0)
    if isinstance(start_xy, (str, bytes)) or len(start_xy) != 2:
        raise ValueError(f"start_xy must be (x, y), got {start_xy!r}")
    check_finite("start_xy[0]", start_xy[0]), check_finite("start_xy[1]", start_xy[1])
    s = v * (t0 + h * np.arange(N + 1))
    Xs = np.zeros((4, N + 1))
    Xs[0] = start_xy[0] + s * math.cos(heading)
    Xs[1] = start_xy[1] + s * math.sin(heading)
    Xs[2] = heading
    Us = np.zeros((2, N))
    Us[0] = v
    return Xs, Us


_straight_nominal = straight_nominal  # the former, private name


class _ConfiguredStart:
    """The start and the perturbation as configured ([x m, y m, theta deg, p_y m]) as states."""

    def initial_state(self) -> np.ndarray:
        """x0 of the configuration as a state (theta in rad)."""
        return _deg_to_rad_state(self.x0)

    def delta(self) -> np.ndarray:
        """The perturbation as a state difference (theta in rad)."""
        return _deg_to_rad_state(self.perturbation)


@dataclass
class LineScenario(_ConfiguredStart):
    name: str = "line"
    velocity: float = 0.05
    perturbation: tuple = (0.0, 0.01, 15.0, 0.0)  # [x m, y m, theta deg, p_y m]
    perturb_at_x: float = 0.075
    duration: float = 6.0
    x0: tuple = (0.0, 0.0, 0.0, 0.0)

    # a straight push at 0.1 mm/s to 1 m/s (within the MPC's input bounds: config._check_consistent)
    RANGES = {"velocity": Range(1e-4, 1.0, "m/s"), "perturbation": rg.JUMP, "perturb_at_x": rg.POSITION,
              "duration": rg.DURATION, "x0": rg.STATE}

    def __post_init__(self):
        r = self.RANGES
        for k in ("velocity", "duration", "perturb_at_x"):
            setattr(self, k, r[k].check(f"scenario.{k}", getattr(self, k)))
        for k in ("perturbation", "x0"):
            setattr(self, k, check_entries(f"scenario.{k}", check_numbers(f"scenario.{k}", getattr(self, k), 4), r[k]))
        self.reset()

    def reset(self):
        self.perturbed_at: float | None = None

    def before_tick(self, t: float, x: np.ndarray) -> tuple[np.ndarray, str | None]:
        """Apply the scripted perturbation; returns (state, event text or None)."""
        if self.perturbed_at is None and x[0] >= self.perturb_at_x:
            self.perturbed_at = t
            return x + self.delta(), f"perturbation {list(self.perturbation)} at t = {t:.2f} s"
        return x, None

    def nominal(self, t: float, x: np.ndarray, N: int, h: float):
        return _straight_nominal((0.0, 0.0), 0.0, self.velocity, N, h, t0=t)

    def reference(self, t: float) -> np.ndarray:
        return np.array([self.velocity * t, 0.0, 0.0, 0.0])

    def done(self) -> bool:
        return False


@dataclass(eq=False)
class _GoalScenario(_ConfiguredStart):
    """Shared by ``targets`` and ``poses``: a list of goals, reached in order.

    reference = "path" (default): a nominal planned through every goal before the run
    (``planner.plan_path``: sticking contact, |p_y| = 0, the turns within ``turn_fraction``
    of the motion cone), tracked along its own time (``tracking.PathTracker``), and planned
    again from the measured state when the slider is pushed more than ``replan_distance``
    (m) or ``replan_angle_deg`` off it, or when the nominal passes a goal that was not
    reached.  The slider comes to rest at the last goal and the run ends there.
    reference = "paper": each tick, the straight line from the slider towards the current
    goal at speed ``velocity`` (the paper's frame F_c); the heading of a pose is not steered.

    A goal counts as reached when the driven path (linear between ticks) comes within
    ``tolerance`` (m) of it, for poses with the heading within ``angle_tolerance_deg``
    at that moment: with the "path" reference at the closest approach inside the
    tolerance, with the "paper" reference (which switches goals there) on entering it.
    The last goal of the "path" reference counts when the slider is within them at rest.
    """

    # the settings shared by targets and poses ([scenario] keys, in this order; units in the
    # names or m, s, deg)
    tolerance: float = 0.002
    angle_tolerance_deg: float = 2.0  # poses only
    duration: float = 90.0
    velocity: float = 0.05
    x0: tuple = (0.0, 0.0, 0.0, 0.0)
    perturbation: tuple = (0.0, 0.0, 0.0, 0.0)  # [x m, y m, theta deg, p_y m], applied once
    perturb_at_s: float = 0.0  # when (ignored while the perturbation is zero)
    reference: str = "path"
    turn_fraction: float = 0.6
    approach_length: float = 0.03
    replan_distance: float = 0.03
    replan_angle_deg: float = 45.0
    obstacles: tuple = ()  # [[x m, y m, r m], ...] circles the footprint keeps clear of (obstacles.py)
    margin: float = 0.0  # m, extra clearance of the planned route
    planner: str = "dubins"  # "dubins": one face at its centre; "faces": any face, off-centre, switches (faces.py)

    with_heading = False

    # velocity, turn_fraction, approach_length: the planner's (PlannerSettings.RANGES); goals inside
    # the workspace, at most rg.MAX_GOALS of them (and as many obstacles); the plan's size for them
    # is bounded before planning (check_plan_size)
    RANGES = {"tolerance": Range(0.0, 1.0, "m", lo_open=True),
              "angle_tolerance_deg": Range(0.0, 180.0, "deg", lo_open=True), "duration": rg.DURATION,
              "velocity": PlannerSettings.RANGES["speed"], "x0": rg.STATE, "perturbation": rg.JUMP,
              "perturb_at_s": rg.START_TIME, "turn_fraction": PlannerSettings.RANGES["turn_fraction"],
              "approach_length": PlannerSettings.RANGES["approach_length"],
              "replan_distance": Range(0.0, 1.0, "m", lo_open=True),
              "replan_angle_deg": Range(0.0, 180.0, "deg", lo_open=True), "obstacles": rg.OBSTACLE,
              "margin": rg.MARGIN, "targets": (rg.POSITION, rg.POSITION),
              "poses": (rg.POSITION, rg.POSITION, rg.HEADING_DEG)}

    def _check_goal_ranges(self, key: str, goals) -> None:
        check_count(f"scenario.{key}", goals, rg.MAX_GOALS)
        for i, g in enumerate(goals):
            check_entries(f"scenario.{key}[{i}]", g, self.RANGES[key])

    def _validate_common(self):
        r = self.RANGES
        for k in ("velocity", "duration", "tolerance", "angle_tolerance_deg", "perturb_at_s", "replan_distance",
                  "replan_angle_deg"):
            setattr(self, k, r[k].check(f"scenario.{k}", getattr(self, k)))
        for k in ("x0", "perturbation"):
            setattr(self, k, check_entries(f"scenario.{k}", check_numbers(f"scenario.{k}", getattr(self, k), 4), r[k]))
        if self.reference not in REFERENCES:
            raise ValueError(f"scenario.reference must be one of {list(REFERENCES)}, got {self.reference!r}")
        try:
            self.planner_settings = PlannerSettings(speed=self.velocity, turn_fraction=self.turn_fraction,
                                                    approach_length=self.approach_length)
        except ValueError as e:
            raise ValueError(str(e).replace("planner.", "scenario.", 1)) from None
        self.obstacles, self.margin = check_obstacles(self.obstacles, self.margin)  # obstacles.py
        check_count("scenario.obstacles", self.obstacles, rg.MAX_OBSTACLES)
        for i, o in enumerate(self.obstacles):
            check_entries(f"scenario.obstacles[{i}]", o, r["obstacles"])
        self.margin = r["margin"].check("scenario.margin", self.margin)
        self.planner = check_choice("scenario.planner", self.planner, PLANNERS)
        if self.planner == "faces":
            if self.reference != "path":
                raise ValueError('scenario.planner = "faces" plans a path: it needs scenario.reference = "path"')
            self.face_settings = FacePlannerSettings(speed=self.velocity, turn_fraction=self.turn_fraction,
                                                     approach_length=self.approach_length)
        self.contact = FaceContact()  # the face the pusher is on (face_switching.py), shared with the wrappers
        self._face_planner = None
        self._slider, self._mpc, self._model_now = None, None, None
        self.reset()

    def check_with(self, plant, model, mpc) -> None:
        """The checks that need the slider and the MPC settings (config._check_consistent): the
        start clear of the obstacles; the planned nominal of a bounded size (a speed outside the
        input bounds is config's message, next)."""
        if self.obstacles:
            from ..planning.obstacles import check_start

            check_start(self.initial_state(), self.obstacles, 0.0, plant.a, plant.b)
        if self.reference != "path" or not mpc.v_n_min <= self.velocity <= mpc.v_n_max:
            return
        t, radius = self.plan_duration_bound(model, mpc)
        steps = t / mpc.h
        if steps > MAX_PLAN_SAMPLES:
            raise ValueError(f"the plan through the {len(self.goals)} goals could take up to {t:.4g} s "
                             f"({steps:,.0f} periods of mpc.h = {mpc.h:g} s; turning radius {radius:.3g} m at "
                             f"scenario.velocity = {self.velocity:g} m/s, scenario.turn_fraction = "
                             f"{self.turn_fraction:g}), more than the {MAX_PLAN_SAMPLES:,} periods a plan may hold: "
                             f"bring the goals closer or raise scenario.velocity, scenario.turn_fraction or mpc.h")

    def plan_duration_bound(self, slider, mpc) -> tuple[float, float]:
        """An upper bound (s) on the duration of the nominal the planner makes (the plan and its
        replans are sampled at mpc.h over their whole length), and the turning radius (m).

        A Dubins path between two poses is at most its chord plus 6 pi r (three full turns when
        the poses are within 4 r, else two turns and a straight of at most the chord + 2 r); the
        planner steers the point P, r_x ahead of the centre (2 r_x more per leg); then the approach
        straight, a replan after the scripted jump and a detour round each obstacle (its
        circumference, widened by the footprint and the margin), each with its own turns."""
        prim = primitives(slider, self.planner_settings, mpc)
        r, r_x = abs(prim.radius), abs(prim.r_x)
        per_leg = 6.0 * math.pi * r + 2.0 * r_x
        points = [self.initial_state()[:2]] + [np.asarray(g.xy, float) for g in self.goals]
        length = sum(math.dist(a, b) + per_leg for a, b in zip(points, points[1:]))
        length += 2.0 * self.approach_length + math.hypot(*self.perturbation[:2]) + per_leg
        foot = math.hypot(slider.a, slider.b)
        length += sum(2.0 * math.pi * (o[2] + foot + self.margin) + per_leg for o in self.obstacles)
        return length / prim.speed_p, r

    # ---- set-up -------------------------------------------------------
    def attach(self, slider, mpc, model_now=None) -> None:
        """The controller's model and MPC settings, which the planner must respect; ``model_now``
        (optional) returns the controller's model as it adapts (``adaptation.AdaptiveController``):
        replans use it, and a change of its c by more than MODEL_REPLAN_C is a reason to replan."""
        self._slider, self._mpc, self._model_now = slider, mpc, model_now

    def reset(self):
        self.current = 0
        self.reached: list = []  # times (s) at which goals were reached, in order
        self.goal_log: list = [None] * len(self.goals)  # per goal: (t, position error, angle error)
        self.perturbed_at: float | None = None
        self.replans: list = []  # (t s, planning time s, why)
        self.plan = None
        self.plans: list = []  # (t, Plan) of every plan, for the plots
        self.tracker = None
        self.initial_plan_s: float | None = None
        self._last_x = None
        self._last_t = None
        self._plan_first_goal = 0
        self._last_goal_pos = None  # distance to the last goal at the previous tick
        self.deviations: list = []  # (t, position m, heading rad) from the nominal, each tick
        self.route = None  # FaceRoute of planner = "faces"
        self._rest_missed_since = None  # when a face route ended at rest off its last goal
        if hasattr(self, "contact"):
            self.contact.face, self.contact.command = 0, None

    # ---- goals --------------------------------------------------------
    def _goal_error(self, x, i) -> tuple[float, float | None]:
        g = self.goals[i]
        pos = math.dist(x[:2], g.xy)
        if g.theta is None:
            return pos, None
        return pos, abs(math.degrees(float(np.angle(np.exp(1j * (x[2] - g.theta))))))

    def _within(self, pos, ang) -> bool:
        return pos < self.tolerance and (ang is None or ang < self.angle_tolerance_deg)

    def _closest_on_segment(self, a, b, i):
        """The point of the driven segment a -> b (linear between ticks) nearest goal i, as a
        state and the fraction along the segment."""
        g = np.array(self.goals[i].xy)
        d = b[:2] - a[:2]
        L2 = float(d @ d)
        f = 0.0 if L2 == 0 else float(np.clip((g - a[:2]) @ d / L2, 0.0, 1.0))
        return a + f * (b - a), f

    def _check_goals(self, t, x) -> str | None:
        event = None
        last = len(self.goals) - 1
        while self.current < len(self.goals):
            i = self.current
            if self.reference == "path" and i == last:
                # the last goal, where the slider comes to rest: within the tolerances once the
                # nominal has come to rest there, or near its end and no longer closing in (a
                # slider stopped a fraction of a millimetre short never projects onto the end)
                pos, ang = self._goal_error(x, i)
                closing = self._last_goal_pos is None or pos < self._last_goal_pos - 1e-6
                self._last_goal_pos = pos
                tr = self.tracker
                at_rest = self._last_x is None or (tr is not None and (
                    tr.at_end or (tr.tau > tr.plan.t_end - 1.0 and not closing)))
                if not (at_rest and self._within(pos, ang)):
                    break
                ts, xs = t, x
            else:
                a = x if self._last_x is None else self._last_x
                xs, f = self._closest_on_segment(a, x, i)
                pos, ang = self._goal_error(xs, i)
                if not self._within(pos, ang):
                    break
                if self.reference == "path" and f >= 1.0:
                    break  # still closing in: count the goal at its closest approach
                ts = t if self._last_t is None else self._last_t + f * (t - self._last_t)
            self.goal_log[i] = (ts, pos, ang)
            self.reached.append(ts)
            event = f"goal {i + 1} {self._goal_text(i)} reached at t = {ts:.2f} s ({pos * 1e3:.2f} mm" + (
                "" if ang is None else f", {ang:.2f} deg") + ")"
            self.current += 1
        return event

    def _goal_text(self, i) -> str:
        g = self.goals[i]
        xy = f"({g.xy[0]:.4g}, {g.xy[1]:.4g})"
        return xy if g.theta is None else f"{xy[:-1]}, {math.degrees(g.theta):.4g} deg)"

    def before_tick(self, t: float, x: np.ndarray):
        events = []
        e = self._check_goals(t, x)
        if e:
            events.append(e)
        asked = any(self.perturbation) or self.perturb_at_s > 0  # simulate.perturbation_requested
        if self.perturbed_at is None and asked and t >= self.perturb_at_s - 1e-12:
            self.perturbed_at = t
            x = x + self.delta()
            events.append(f"perturbation {list(self.perturbation)} at t = {t:.2f} s")
        if self.route is not None and not self.done():  # face plans: phase ends, relocations
            before = self.route.i
            x, e, started = self.route.advance(t, x)
            if e:
                events.append(e)
            missed = self._face_goal_missed(before, x) or self._last_goal_missed_at_rest(t, x)
            if missed:
                self._replan(t, x, missed)
            elif started and self.route.start_off_plan(x):
                self._replan(t, x, "off the next push's planned start")
            elif (started and self._model_now is not None and self._face_planner is not None
                  and self.route.i not in self.route.schedule.goal_phases):
                # not at a goal's run-in: a straight push at the face's centre, which c does not change,
                # begun where the plan puts it, so a plan made now is a loop back to the same run-in
                c_plan, c_now = self._face_planner.slider.c, self._model_now().c
                if abs(c_now / c_plan - 1.0) > MODEL_REPLAN_C:  # plan the pushes with the c seen now
                    self._replan(t, x, f"the adapted c ({c_now * 1e3:.1f} mm) differs from the plan's "
                                       f"({c_plan * 1e3:.1f} mm)")
            self.tracker = self.route.tracker
        self._last_x, self._last_t = np.array(x, float), t
        return x, ("; ".join(events) or None)

    def done(self) -> bool:
        return self.current >= len(self.goals)

    # ---- nominal ------------------------------------------------------
    def heading(self, x: np.ndarray) -> float:
        """Direction to the current goal, unwrapped to the branch nearest the slider's theta."""
        tx, ty = self.goals[min(self.current, len(self.goals) - 1)].xy
        th = math.atan2(ty - x[1], tx - x[0])
        return th + 2 * math.pi * round((x[2] - th) / (2 * math.pi))

    def nominal(self, t: float, x: np.ndarray, N: int, h: float):
        if self.reference == "paper":
            return straight_nominal(x[:2], self.heading(x), self.velocity, N, h)
        if self.planner == "faces":
            return self._face_nominal(t, x, N, h)
        if self.tracker is None:
            self._replan(t, x, "initial plan")
        self._now = t
        self.tracker.project(x)
        pos, ang = self.tracker.deviation(x)
        why = self._replan_reason(pos, ang)
        if why:
            self._replan(t, x, why)
            self.tracker.project(x)
            pos, ang = self.tracker.deviation(x)
        self.deviations.append((t, pos, ang))
        return self.tracker.window(N, h)

    def _replan_reason(self, pos: float, ang: float) -> str | None:
        """Why the nominal must be planned again, given the slider's distance (m) and heading
        error (rad) from it, or None."""
        if pos > self.replan_distance:
            return f"{pos * 1e3:.1f} mm off the nominal"
        if math.degrees(ang) > self.replan_angle_deg:
            return f"{math.degrees(ang):.1f} deg off the nominal"
        # stalled: the slider has not moved on along the nominal for STALL_S while the nominal
        # has not come to rest (the MPC can settle on u ~ 0 with the contact far off the
        # nominal's p_y* = 0, e.g. after a push); a plan from where it is gets it going again
        self._progress.append((self._now, self.tracker.tau))
        while self._progress and self._progress[0][0] < self._now - STALL_S - 1e-9:
            self._progress.popleft()
        t_old, tau_old = self._progress[0]
        if (self._now - t_old >= STALL_S - 1e-9 and self.tracker.tau - tau_old < 0.1 * STALL_S
                and not self.tracker.at_end):
            return f"stalled ({(self.tracker.tau - tau_old) * 1e3:.0f} ms of nominal in {STALL_S:g} s)"
        if self._model_now is not None:  # the plan's turns must stay inside the adapted model's cone
            use = self._cone_use(self._model_now())
            if use > MAX_CONE_USE:
                now = self._model_now()
                return (f"the plan's turns use {use:.0%} of the adapted motion cone (c {now.c * 1e3:.1f} mm, "
                        f"mu_p {now.mu_p:.3f})")
        times = self.plan.goal_times
        k = self.current - self._plan_first_goal  # the current goal's index within this plan
        if 0 <= k < len(times) - 1 and self.tracker.tau > times[k] + 1.0:
            return f"goal {self.current + 1} passed without reaching it"
        return None

    def _cone_use(self, model) -> float:
        """The plan's sharpest turn as a fraction of ``model``'s motion cone (at p_y = 0); computed
        again only when the model has moved by more than 1 % since the last time."""
        key = (round(math.log(model.c), 2), round(math.log(model.mu_p), 2))
        if self._cone_key != key:
            turn = abs(primitives(self._plan_slider, self._plan_settings, self._mpc).u["L"][1])
            gamma_now = primitives(model, self.planner_settings, self._mpc).gamma_t
            self._cone_key, self._cone_value = key, turn / (gamma_now * self.planner_settings.speed)
        return self._cone_value

    def _face_nominal(self, t, x, N, h):
        """The nominal of a face plan: the current push's window, or rest while the pusher moves."""
        if self.route is None:
            self._replan(t, x, "initial plan")
        pos, ang = self.route.deviation(x)
        if pos > self.replan_distance or math.degrees(ang) > self.replan_angle_deg:
            self._replan(t, x, f"{pos * 1e3:.1f} mm, {math.degrees(ang):.1f} deg off the nominal")
            pos, ang = self.route.deviation(x)
        self.deviations.append((t, pos, ang))
        Xs, Us = self.route.window(x, N, h)
        self.tracker = self.route.tracker
        return Xs, Us

    def _face_goal_missed(self, ended_before: int, x) -> str | None:
        """Why to plan again when the phases that ended this tick (from ``ended_before``) include
        the push that brings the slider to a goal it is not within the tolerances of: the route
        goes on to the next goal otherwise, and a goal is only ever counted in order."""
        sched = self.route.schedule
        for j, gp in enumerate(sched.goal_phases):
            goal = self._plan_first_goal + j
            if ended_before <= gp < self.route.i and goal >= self.current and goal < len(self.goals) - 1:
                pos, ang = self._goal_error(x, goal)
                if not self._within(pos, ang):
                    return (f"goal {goal + 1} missed at the end of its push ({pos * 1e3:.2f} mm"
                            + ("" if ang is None else f", {ang:.2f} deg") + ")")
        return None

    def _last_goal_missed_at_rest(self, t, x) -> str | None:
        """Why to plan again when the route's last push has ended off the last goal and the slider
        has had LAST_GOAL_SETTLE_S to settle there: the FOM cannot push it back or sideways, so a
        slider left a few mm short would rest there until the run's end (a sweep's run: 90 s)."""
        if not (self.route.finished and self.current == len(self.goals) - 1):
            self._rest_missed_since = None
            return None
        if self._rest_missed_since is None:
            self._rest_missed_since = t
        if t - self._rest_missed_since < LAST_GOAL_SETTLE_S - 1e-9:
            return None
        pos, ang = self._goal_error(x, self.current)
        if self._within(pos, ang):  # inside the tolerances, not yet at rest: it counts when it is
            return None
        self._rest_missed_since = None
        return (f"goal {self.current + 1} missed at rest after its push ({pos * 1e3:.2f} mm"
                + ("" if ang is None else f", {ang:.2f} deg") + ")")

    def _replan_faces(self, t, x) -> None:
        from ..dynamics.geometry import shape_of

        slider = self._slider if self._model_now is None else self._model_now()  # the adapted c, if any
        if self._face_planner is None:
            self._face_planner = FacePlanner(shape_of(slider), slider, self._mpc, self.face_settings)
            self.contact.psi = {f.index: f.psi for f in self._face_planner.shape.faces}
        elif self._face_planner.slider != slider:
            self._face_planner = self._face_planner.with_slider(slider)
        if self.route is None:
            self.route = FaceRoute(self._face_planner, self.contact, self._mpc.h, self._mpc.N)
        self.route.planner = self._face_planner
        if not self.obstacles:
            sched = self.route.replan(t, x, self.goals[self.current:])
            self.tracker = self.route.tracker
            return RoutePlan.of(sched, self._mpc.h)

        def route_of(start, seq):  # the face planner's route as a Plan, for the detour search
            # back_off=False: the search tries many routes; a detour's back-off candidates would cost 9 plans each
            p = RoutePlan.of(self._face_planner.plan(start, self.contact.face, seq, back_off=False), self._mpc.h)
            p.pusher_radius = self.face_settings.pusher_radius
            return p

        plan = plan_clear_route(x, self.goals[self.current:], slider, self._mpc, self.face_settings, self.obstacles,
                                self.margin, strict=self.plan is None, planner=route_of)  # in a run: never raises
        sched = plan.schedule
        sched.goal_phases = [gp for gp, real in zip(sched.goal_phases, plan.is_goal) if real]  # via points are not goals
        self.route.follow(t, x, sched)
        self.tracker = self.route.tracker
        return plan

    def _replan(self, t, x, why: str) -> None:
        remaining = self.goals[self.current:]
        if self.planner == "faces":
            plan = self._replan_faces(t, x)
            self._plan_first_goal = self.current
            self.plan = plan
            self.plans.append((t, plan))
            if self.initial_plan_s is None:
                self.initial_plan_s = plan.plan_time_s
            else:
                self.replans.append((t, plan.plan_time_s, why))
            return
        self._plan_slider = self._slider if self._model_now is None else self._model_now()
        self._cone_key = None
        # the same turn fraction of the adapted model's cone: at 0.85 instead of 0.6 the exact limit
        # surface's targets sweep fell from 98 to 91 %, MuJoCo's from 73 to 56 % (the same seeds)
        settings = self._plan_settings = self.planner_settings
        # a replan runs inside a control tick with the same heading search as the first plan:
        # a search every 30 deg instead of 10 made the paper targets' route 39 % longer and
        # saved little (the bench_planner command measures both)
        if self.obstacles:  # Dubins route with detours around the obstacles (obstacles.py)
            plan = plan_clear_route(x, remaining, self._plan_slider, self._mpc, settings, self.obstacles,
                                    self.margin, strict=self.plan is None)  # in a run: never raises
            if not plan.clear:
                why += "; no route clear of the obstacles found: the least-violating one"
        else:
            plan = plan_path(x, remaining, self._plan_slider, self._mpc, settings)
        self._plan_first_goal = self.current
        self.plan, self.tracker = plan, PathTracker(plan)
        self._progress = deque()  # (t, tau) over the last STALL_S, for the stall test
        self.plans.append((t, plan))
        if self.initial_plan_s is None:
            self.initial_plan_s = plan.plan_time_s
        else:
            self.replans.append((t, plan.plan_time_s, why))

    def prepare(self, x0) -> None:
        """Plan before the run starts (the "path" reference), so the first tick does not."""
        if self.reference == "path" and self.tracker is None:
            self._replan(0.0, np.asarray(x0, float), "initial plan")


REFERENCES = ("path", "paper")
# Control periods one planned nominal may hold (~100 MB of samples); the default targets plan
# holds ~850 and its bound (plan_duration_bound) ~7,900
MAX_PLAN_SAMPLES = 1_000_000
LAST_GOAL_SETTLE_S = 1.0  # a face route ended at rest off its last goal this long is planned again
MODEL_REPLAN_C = 0.03  # a face plan is made again at a push's start when the adapted c moved this much
PLANNERS = ("dubins", "faces")  # planner.py (one face, at its centre) or faces.py (any face, switches)
STALL_S = 0.6  # s without progress along the nominal that count as stalled
# Replan when the plan's turns use more than this of the adapted model's motion cone (a corner-supported
# box's cone is ~0.7 of the uniform one: the default plan's 0.6 then uses 0.86 of it, which tracks; with
# mu_p 30 % low too, it uses 1.2 and cannot)
MAX_CONE_USE = 1.0


@dataclass(eq=False)
class TargetsScenario(_GoalScenario):
    """Points [x, y] (m) with a free final heading; see _GoalScenario."""

    name: str = "targets"
    targets: tuple = ((0.23, -0.11), (0.23, 0.11), (0.3, 0.08))

    def __post_init__(self):
        self.goals = check_goals(self.targets, "scenario.targets", with_heading=False)
        self.targets = tuple(g.xy for g in self.goals)
        self._check_goal_ranges("targets", self.targets)
        self._validate_common()


@dataclass(eq=False)
class PosesScenario(_GoalScenario):
    """Poses [x m, y m, theta_deg] to pass through in turn, at rest at the last; see _GoalScenario."""

    name: str = "poses"
    # heading changes of 120, 140 and 145 deg from the start and between the poses
    poses: tuple = ((0.3, 0.0, 120.0), (0.0, 0.2, -100.0), (0.25, 0.3, 45.0))
    duration: float = 150.0

    with_heading = True

    def __post_init__(self):
        self.goals = check_goals(self.poses, "scenario.poses", with_heading=True)
        self.poses = tuple((g.xy[0], g.xy[1], round(math.degrees(g.theta), 9)) for g in self.goals)
        self._check_goal_ranges("poses", self.poses)
        self._validate_common()


_GOAL_KEYS = tuple(f.name for f in fields(_GoalScenario))
SCENARIO_KEYS = {
    "line": ("perturbation", "perturb_at_x", "duration", "velocity", "x0"),
    "targets": ("targets",) + tuple(k for k in _GOAL_KEYS if k != "angle_tolerance_deg"),
    "poses": ("poses",) + _GOAL_KEYS,
    "track": TRACK_KEYS,  # track.py: a user's reference, made feasible, tracked in time
}


def _deg_to_rad_state(v) -> np.ndarray:
    """[x m, y m, theta deg, p_y m] (configuration units) -> a state [x, y, theta rad, p_y]."""
    x = np.array(v, float)
    x[2] = math.radians(x[2])
    return x


def key_hints(name: str) -> dict:
    """For the unknown-key message: key -> which other scenarios take it."""
    homes: dict = {}
    for other, keys in SCENARIO_KEYS.items():
        for k in keys:
            if other != name and k not in SCENARIO_KEYS.get(name, ()):
                homes.setdefault(k, []).append(repr(other))
    return {k: f"a key of scenario {' and '.join(v)}" for k, v in homes.items()}


# The paper's experiments as it ran them (the benchmark and the FOM-vs-MIQP comparison replay
# these): targets on the straight-to-target nominal, switched within 1 cm, for 60 s.
PAPER_SETTINGS = {"line": {}, "targets": {"reference": "paper", "tolerance": 0.01, "duration": 60.0},
                  "poses": {"reference": "paper"}}


def paper_experiment(name: str, **kw):
    """The paper's experiment ``name`` (PAPER_SETTINGS), with any settings changed by ``kw``."""
    return make_scenario(name, **{**PAPER_SETTINGS.get(name, {}), **kw})


def make_scenario(name: str, **kw):
    """The scenario ``name`` (one of SCENARIOS) with the given settings, the keys of the
    ``[scenario]`` TOML section (SCENARIO_KEYS[name]); ValueError naming the key on bad input.

    Units as in the TOML file: positions m, speeds m/s, times s, and the perturbation (and
    x0) given as [x m, y m, theta deg, p_y m] -- degrees here, radians in every state the
    scenario hands to a controller.  E.g. ``make_scenario("line", duration=3.0,
    perturbation=[0, 0.01, 15, 0])``."""
    check_choice("scenario", name, SCENARIOS)
    check_known("scenario", kw, SCENARIO_KEYS[name], context=f" for scenario {name!r}", hints=key_hints(name))
    return {"line": LineScenario, "targets": TargetsScenario, "poses": PosesScenario,
            "track": TrackScenario}[name](**kw)
