"""``PushTController``: the face planner and the per-face FOM driving gym-pusht's agent.

One object a user drops into a gymnasium loop: ``act(obs) -> action``.  Each env step (0.1 s,
the MPC's period h) it reads the block's pose and the agent's position (``adapter``), and:

* plans (``FacePlanner``, the T about its centre of gravity, mu_p = 0) a route of pushes and
  pusher moves to the goal when it has none, when a push is about to start more than
  REPLAN_AT_START off its planned start, when the block is ``replan_distance`` / ``replan_angle``
  off the nominal, or when the route has ended with the block short of the goal and the finish
  cannot take it there; the planner knows no walls, so the route kept is one whose block stays
  inside them and whose agent stays within its action's reach (direct, through a via point, or
  after a first push away from a wall: ``_route_inside_walls``);
* during a push: runs the active face's FOM on the face-frame state, whose p_y is measured from
  the agent (the frictionless contact slides freely), against the push's exact nominal
  (``PushNominal``; the route's last push slows to rest over STOP_RAMP_S), and turns its pusher
  velocity into the agent's position one step later, pressed against the face by any gap the
  measurement shows;
* while the pusher moves (a switch round the block, a slide along a face): walks the agent
  along the planner's path round the grown hull, from wherever it is, at ``relocation_speed``;
* when the route has ended a few mm off the goal: nudges the block onto it (``finish``).

The agent's target for the next step comes from ``AgentServo``: the PD servo inverted, so the
agent ends each step where the controller asked (and, along a push, runs no further within it).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ..dynamics.params import MPCSettings
from ..mpc.fom import FOMController
from ..planning.faces import (LEVELS, USABLE, FacePlanner, FacePlannerSettings, FaceSchedule, Push, Relocate,
                              grown_hull, path_length, reachable_half_width, relocation_path, _exit_point, _project,
                              _walk)
from ..planning.planner import PlanningError, flow
from ..planning.tracking import PathTracker
from ..simulation.face_switching import REPLAN_AT_START
from . import adapter as ad
from .finish import Finisher, onto_hull, point_at, to_body

# the route's last push stays in force, at rest at the goal, this long after its planned end: the
# FOM settles the block there before the route counts as ended (face_switching's LAST_GOAL_SETTLE_S)
SETTLE_S = 1.0
# the route's last push slows to rest over this long (its nominal; PushNominal): the agent's servo
# cannot stop from speed within a step, and its run past the stop pushes the block on
STOP_RAMP_S = 0.5
# a push that is not the route's last ends when the block is this close to the line through its
# planned end (across the direction of travel there): the feedback brings the block onto the very
# end only asymptotically, and a block beside the path never is nearest to its end (with the
# tracker's end alone, long turns ran into PUSH_TIMEOUT_S); the next push's FOM takes the rest
PUSH_END_M = 0.0005
PUSH_TIMEOUT_S = 2.0  # a push still going this long after its planned end is ended (face_switching's rule)
SLIDE_GAP_M = 0.002  # the agent slides along a face this far off it: touching would nudge the block
ARRIVED_M = 0.0015  # the agent is at the end of its path within this
# Via points (px) tried when the direct route would push the block into a wall: the middle of
# the arena and four points round it (the goal is at its middle)
VIA_PX = ((256.0, 256.0), (176.0, 256.0), (336.0, 256.0), (256.0, 176.0), (256.0, 336.0))
WALL_MARGIN_M = 0.004  # a planned block keeps this far from the walls
REACH_MARGIN_M = 0.002  # ... and its agent this far inside its action's reach
FIRST_PUSH_S = (0.5, 1.0, 1.5, 2.0)  # first pushes tried when no route keeps inside the walls, s


@dataclass(frozen=True)
class PushTSettings:
    """How the controller pushes the T (SI units: the adapter's 1 px = 1 mm).

    speed: the block's speed on pushes, m/s; turn_fraction, approach_length: the face planner's
    (``FacePlannerSettings``); relocation_speed: the agent's speed round the block, m/s;
    clearance: the gap it keeps from the block's hull there, m; N: the FOM's horizon (its period
    is the env's step, 0.1 s); v_n_max, v_t_max: the FOM's input bounds, m/s (above ~0.11 m/s
    pymunk lets the agent sink into the block); replan_distance (m), replan_angle_deg: how far off
    its nominal the block may get before the route is planned again."""

    speed: float = 0.07
    turn_fraction: float = 0.9  # of the bar's usable half width: turns of radius 70 mm (0.7: 15 episodes ran out of steps)
    approach_length: float = 0.03
    relocation_speed: float = 0.15
    clearance: float = 0.006
    N: int = 12
    v_n_max: float = 0.1
    v_t_max: float = 0.15
    replan_distance: float = 0.03
    replan_angle_deg: float = 45.0
    Q: tuple = (10.0, 30.0, 1.0, 0.0)
    Q_N: tuple = (200.0, 600.0, 20.0, 0.0)

    def mpc(self) -> MPCSettings:
        return MPCSettings(N=self.N, h=ad.STEP_S, v_n_max=self.v_n_max, v_t_max=self.v_t_max, Q=self.Q, Q_N=self.Q_N)

    def planner(self) -> FacePlannerSettings:
        return FacePlannerSettings(speed=self.speed, turn_fraction=self.turn_fraction,
                                   approach_length=self.approach_length, relocation_speed=self.relocation_speed,
                                   clearance=self.clearance, pusher_radius=ad.AGENT_RADIUS_PX * ad.PX)


@dataclass
class PlanView:
    """What the controller has planned, for drawing (``render.overlay``), all world, m: the block's
    state now, the current route's planned centre path (n, 2; empty without a route), the planned
    moves of the agent between faces (each (n, 2), about the block's planned rest there), the path
    the agent walks now (a move or a nudge's approach; None while it pushes), the active face
    (number from 1 and its two world end points at the block's pose now, or None), the phase."""

    block: np.ndarray
    route: np.ndarray
    agent_moves: list
    agent_path: np.ndarray | None
    face: tuple | None
    phase: str


@dataclass
class StepInfo:
    """What the last ``act`` did: the phase ("push", "switch", "slide", "finish" (the nudges),
    "done"), the face (numbered from 1), the FOM's family, the controller's time (s), and an
    event (a replan's reason, or the finish's start)."""

    phase: str = ""
    face: int | None = None
    family: str | None = None
    time_s: float = 0.0
    event: str | None = None


class PushTController:
    """The face planner and FOM for ``gym_pusht/PushT-v0`` with ``obs_type="state"``.

    ``ctrl = PushTController(); ctrl.reset(); action = ctrl.act(obs)`` each step (``reset`` at
    each episode's start).  ``goal`` is our [x m, y m, theta rad] (default: the env's goal,
    ``adapter.goal_state``).  ``faces_used`` (from 1), ``replans`` ([(step, why)]), ``info``
    (the last step's ``StepInfo``) and ``finisher`` (its ``nudges``) say what it did;
    ``plan_view(obs)`` what it has planned."""

    def __init__(self, settings: PushTSettings | None = None, goal=None):
        self.settings = settings or PushTSettings()
        self.shape = ad.t_shape()
        self.slider = ad.slider_params()
        self.mpc = self.settings.mpc()
        self.planner = FacePlanner(self.shape, self.slider, self.mpc, self.settings.planner())
        self.faces = {m.face: self.shape.faces[m.face] for m in self.planner.motions}
        self.hull = grown_hull(self.shape.vertices, ad.AGENT_RADIUS_PX * ad.PX + self.settings.clearance)
        self.goal = ad.goal_state() if goal is None else np.asarray(goal, float)
        self.reset()

    def _face_mpc(self, face) -> MPCSettings:
        w = reachable_half_width(self.shape, face, ad.AGENT_RADIUS_PX * ad.PX)
        return self.mpc.with_(p_y_max=USABLE * w)

    def reset(self) -> None:
        """A new episode: the route, the servo's model and the FOMs start afresh (the FOMs' QP
        solvers warm-start from their last solution: kept across episodes, an episode's outcome
        depended on the episodes before it, and seed 75 failed in a run of seeds 0-99 that
        succeeds alone)."""
        self.foms = {k: FOMController(f.slider(self.slider), self._face_mpc(f)) for k, f in self.faces.items()}
        self.servo = ad.AgentServo()
        self.schedule = None
        self.i = 0
        self.step = 0
        self.replans: list = []
        self.faces_used: list = []
        self.info = StepInfo()
        self._phase_start = 0
        self._tracker: PathTracker | None = None
        self._path: np.ndarray | None = None
        self._s = 0.0
        self.finisher: Finisher | None = None  # the nudges once the route has ended near the goal
        self.route_violation_m = 0.0  # how far the last route kept leaves the arena or the agent's reach

    # ------------------------------------------------------------------
    def act(self, obs) -> np.ndarray:
        """The action (the agent's target, px, float32 (2,)) for observation ``obs``."""
        t0 = time.perf_counter()
        x = ad.block_state(obs)
        agent = ad.agent_position(obs)
        self.servo.observe(np.asarray(obs, float)[:2])
        self.info = StepInfo()
        why = self._replan_reason(x, agent)
        if why:
            self._replan(x, agent, why)
        end, along = self._agent_end(x, agent)
        action = self.servo.action_to_reach(end / ad.PX, no_overshoot=along)
        self.info.time_s = time.perf_counter() - t0
        self.step += 1
        return action

    def plan_view(self, obs) -> PlanView:
        """The plan in force after the last ``act`` (call it with that step's observation)."""
        x = ad.block_state(obs)
        s = self.schedule
        route, moves = np.zeros((0, 2)), []
        if s is not None and s.phases:
            tau = np.append(np.arange(0.0, s.total_time, 0.05), s.total_time)
            route = s.state_at(tau)[:2].T  # the exact flow of each push
            moves = [p for _, p in s.pusher_paths()]
        ph, face, path = self.phase, None, self._path
        if isinstance(ph, Push):
            face = self.shape.faces[ph.face]
        elif ph is not None:
            face = self.shape.faces[ph.face_to]
        elif self.finisher is not None and self.finisher._target is not None:
            face = self.finisher._target[1]
            path = self.finisher._path if self.finisher.stage == "move" else None
        ends = None
        if face is not None:
            ends = (face.index + 1, ad.to_world(x, [face.contact_point(face.lo), face.contact_point(face.hi)]))
        return PlanView(x, route, moves, path, ends, self.info.phase)

    # ------------------------------------------------------------------
    def _replan_reason(self, x, agent) -> str | None:
        if self.schedule is None:
            return "first plan"
        ph = self.phase
        if isinstance(ph, Push) and self._tracker is not None:
            pos, ang = self._tracker.deviation(np.r_[x, 0.0])
            if pos > self.settings.replan_distance or math.degrees(ang) > self.settings.replan_angle_deg:
                return f"{pos * 1e3:.1f} mm, {math.degrees(ang):.1f} deg off the nominal"
        if ph is None:  # the route has ended and the episode goes on: the block is short of the goal
            if self.finisher is None and Finisher.eligible(x, self.goal):
                self.finisher = Finisher(self.shape, self.hull, self.goal, self.settings.clearance,
                                         self.settings.relocation_speed, self.mpc.h)
                self.info.event = "finish: nudges"
            if self.finisher is not None and not self.finisher.gave_up:
                return None
            pos = math.hypot(*(x[:2] - self.goal[:2]))
            ang = math.degrees(abs(math.remainder(x[2] - self.goal[2], 2 * math.pi)))
            return f"route ended {pos * 1e3:.1f} mm, {ang:.1f} deg from the goal"
        return None

    def _replan(self, x, agent, why: str) -> None:
        self.finisher = None
        face, p_y = self._nearest_face(x, agent)
        self.schedule = self._route_inside_walls(np.r_[x, p_y], face)
        if self.schedule is None:
            self.info.event = "no plan found"
            return
        self.replans.append((self.step, why))
        self.info.event = why
        self.i = -1
        self._next_phase(x, agent)

    def _route_inside_walls(self, start, face):
        """The fastest of the face planner's routes whose block stays inside the walls (the
        planner knows no walls; a block pushed into one stalls there): straight to the goal, or
        through a via point (``VIA_PX``, any heading there); when none stays inside, also each of
        those after a first push (``FIRST_PUSH_S`` long, on either face, straight or turning),
        which takes a block near a wall away from it; when still none does, the one that leaves
        the arena least (then the fastest)."""
        candidates = []

        def consider(sched) -> bool:
            v = self._wall_violation(sched)
            candidates.append((v, sched.total_time, len(candidates), sched))
            return v <= 0.0

        def routes(x0, f, first=(), back_off=True) -> None:
            for via in (None, *VIA_PX):
                goals = [self._goal_entry()] if via is None else [[via[0] * ad.PX, via[1] * ad.PX], self._goal_entry()]
                try:
                    rest = self.planner.plan(x0, f, goals, back_off=back_off)
                except PlanningError:
                    continue
                if consider(_prefixed(first, rest)) and via is None:
                    return  # the direct route is the fastest of these (a via point adds a goal)

        routes(start, face)
        if not any(v <= 0.0 for v, *_ in candidates):
            for first, x1, f in self._first_pushes(start, face):
                routes(x1, f, first, back_off=False)
        if not candidates:
            return None
        inside = [c for c in candidates if c[0] <= 0.0]
        best = min(inside, key=lambda c: c[1:3]) if inside else min(candidates, key=lambda c: c[:3])
        self.route_violation_m = best[0]
        return best[3]

    def _first_pushes(self, start, face):
        """(phases, end state, face) of each first push: the pusher to (face, level), then a push
        of each FIRST_PUSH_S that keeps the block inside the walls."""
        start = np.asarray(start, float)
        for m in self.planner.motions:
            for e in range(3):
                p = float(m.p_y[e])
                reloc = []
                if (m.face, p) != (face, float(start[3])):
                    kind = "slide" if m.face == face else "switch"
                    path = None if kind == "slide" else relocation_path(
                        self.shape, self.shape.faces[face], float(start[3]), self.shape.faces[m.face], p,
                        self.planner.settings, self.planner.hull)
                    reloc = [Relocate(face, float(start[3]), m.face, p,
                                      self.planner.relocation_time(face, start[3], m.face, p), kind, path,
                                      start=start.copy())]
                x0 = np.r_[start[:3], p]
                for T in FIRST_PUSH_S:
                    push = Push(m.face, p, LEVELS[e], T * m.speed[e], T, m.u[e], m.J[e], start=x0.copy())
                    first = [*reloc, push]
                    if self._wall_violation(FaceSchedule(first, [], [], T)) > 0.0:
                        break  # longer ones go further in
                    yield first, flow(x0[:, None], m.V[e][:, None], T)[:, 0], m.face

    def _wall_violation(self, sched) -> float:
        """How far (m) the planned block comes inside WALL_MARGIN_M of a wall, or beyond it, or
        the agent's planned centre (on its faces, along its moves) beyond the reach of its
        action, [0, 512] px less REACH_MARGIN_M: the agent passes over the walls, but a face
        that needs it further out cannot be pushed (0: the route keeps both everywhere)."""
        lo, hi = (w * ad.PX for w in ad.WALL_INNER_PX)
        a_lo, a_hi = (v * ad.PX for v in ad.ACTION_RANGE_PX)
        r = ad.AGENT_RADIUS_PX * ad.PX

        def inside(X) -> float:
            V = ad.to_world(X[:3], self.shape.vertices)
            return max(lo + WALL_MARGIN_M - V.min(), V.max() - (hi - WALL_MARGIN_M))

        # a block that starts nearer a wall than the margin (the env's reset can leave it pressed
        # 9 px into one) violates only by going further: it slides along the frictionless walls
        start = sched.phases[0].start if sched.phases else None
        worst = 0.0 if start is None else max(inside(np.asarray(start, float)), 0.0)
        floor = worst

        def reach(P) -> float:
            P = np.atleast_2d(P)
            return max(a_lo + REACH_MARGIN_M - P.min(), P.max() - (a_hi - REACH_MARGIN_M))

        for i, ph in enumerate(sched.phases):
            if isinstance(ph, Push):
                X = sched.push_plan(i, 0.1, 1).Xs
                f = self.shape.faces[ph.face]
                pusher = f.contact_point(ph.p_y) - r * f.normal
                for k in range(X.shape[1]):
                    worst = max(worst, inside(X[:, k]), floor + reach(ad.to_world(X[:3, k], [pusher])))
            else:
                fa, fb = self.shape.faces[ph.face_from], self.shape.faces[ph.face_to]
                pts = [fa.contact_point(ph.p_from) - r * fa.normal, fb.contact_point(ph.p_to) - r * fb.normal]
                if ph.path is not None:
                    pts = [*pts, *ph.path]
                worst = max(worst, floor + reach(ad.to_world(ph.start[:3], np.array(pts))))
        return worst - floor

    def _inside_walls(self, sched) -> bool:
        return self._wall_violation(sched) <= 0.0

    def _goal_entry(self) -> list:
        g = self.goal
        return [float(g[0]), float(g[1]), math.degrees(float(g[2]))]

    def _nearest_face(self, x, agent) -> tuple[int, float]:
        """The pushable face the agent is nearest to touching, and its p_y there (clipped to the
        face): the planner's start; the agent's actual path starts where it is."""
        best = None
        for k, f in self.faces.items():
            p_y, gap = ad.contact_coordinates(f, x, agent)
            w = reachable_half_width(self.shape, f, ad.AGENT_RADIUS_PX * ad.PX) * USABLE
            off = max(abs(p_y) - w, 0.0)
            d = math.hypot(max(gap, 0.0), off) + (1.0 if gap < -ad.AGENT_RADIUS_PX * ad.PX else 0.0)
            if best is None or d < best[0]:
                best = (d, k, float(np.clip(p_y, -w, w)))
        return best[1], best[2]

    @property
    def phase(self):
        s = self.schedule
        return None if s is None or not 0 <= self.i < len(s.phases) else s.phases[self.i]

    def _next_phase(self, x, agent) -> None:
        self.i += 1
        self._phase_start = self.step
        ph = self.phase
        self._tracker = None
        self._path = None
        if ph is None:
            return
        if isinstance(ph, Push):
            if self.i > 0 and self._off_start(ph, x):
                self._replan(x, agent, "off the next push's planned start")
                return
            # the planned nominal, not one from the measured start: the FOM brings the block back onto
            # it, so the last push ends at the goal (from its measured start it ended 2-3 mm off)
            last = self.i == len(self.schedule.phases) - 1
            self._tracker = PathTracker(PushNominal(ph, ramp_s=STOP_RAMP_S if last else 0.0))
            if not self.faces_used or self.faces_used[-1] != ph.face + 1:
                self.faces_used.append(ph.face + 1)
        else:
            self._path = self._agent_path(x, agent, ph)
            self._s = 0.0

    @staticmethod
    def _off_start(ph, x) -> bool:
        pos = math.hypot(x[0] - ph.start[0], x[1] - ph.start[1])
        ang = abs(math.remainder(x[2] - ph.start[2], 2 * math.pi))
        return pos > REPLAN_AT_START[0] or ang > REPLAN_AT_START[1]

    # ------------------------------------------------------------------
    def _agent_end(self, x, agent) -> tuple[np.ndarray, np.ndarray | None]:
        """Where the agent should be at the end of this step (m, world), and the direction
        (a unit vector, or None) along which it must not run past that point within the step
        (``AgentServo.action_to_reach``): a push's normal, a nudge's direction of travel."""
        ph = self.phase
        if ph is None and self.finisher is not None and not self.finisher.gave_up:
            end = self.finisher.step(x, agent)
            self.info.phase = "finish"
            if self.finisher._target is not None:
                self.info.face = self.finisher._target[1].index + 1
            return end
        if ph is None:  # no plan (the planner found none): hold still
            self.info.phase = "done"
            return agent, None
        if isinstance(ph, Push):
            return self._push_step(x, agent, ph)
        return self._move_step(x, agent, ph)

    def _push_step(self, x, agent, ph) -> tuple[np.ndarray, np.ndarray | None]:
        face = self.faces[ph.face]
        tr = self._tracker
        elapsed = (self.step - self._phase_start) * self.mpc.h
        last = self.i == len(self.schedule.phases) - 1
        end = tr.plan.state_at([tr.plan.t_end])[:, 0]  # the push's planned end: has the block reached its line?
        a_end = end[2] + face.psi  # the centre's direction of travel there (the face's inward normal)
        done = tr.at_end or (tr.plan.t_end - tr.tau < 2 * self.mpc.h and  # (a long turn passes that line early)
                             (x[0] - end[0]) * math.cos(a_end) + (x[1] - end[1]) * math.sin(a_end) >= -PUSH_END_M)
        if (done and not last) or elapsed > tr.plan.t_end + (SETTLE_S if last else PUSH_TIMEOUT_S):
            self._next_phase(x, agent)
            return self._agent_end(x, agent) if self.phase is not ph else (agent, None)
        p_y, gap = ad.contact_coordinates(face, x, agent)
        xw = np.r_[x, p_y]
        tr.project(xw)
        Xs, Us = tr.window(self.mpc.N, self.mpc.h)
        psi = face.psi
        Xf, x0f = np.array(Xs, float), xw.copy()
        Xf[2] += psi
        x0f[2] += psi
        r = self.foms[ph.face].control(x0f, Xf, Us)
        self.info.phase, self.info.face, self.info.family = "push", ph.face + 1, r.family
        c, s = math.cos(x0f[2]), math.sin(x0f[2])
        v_world = np.array([c * r.u[0] - s * r.u[1], s * r.u[0] + c * r.u[1]])
        normal = np.array([c, s])  # the face's inward normal in the world
        # the gap the measurement shows is closed this step too (the model assumes contact), and
        # an agent sunk into the face (pymunk lets it in by ~0.5 mm at speed) is drawn back by
        # as much: the block then moves as the FOM asked, not by that depth more when the agent stops
        return agent + self.mpc.h * v_world + max(gap, 0.0) * normal, normal

    def _move_step(self, x, agent, ph) -> tuple[np.ndarray, np.ndarray | None]:
        self.info.phase = ph.kind
        self.info.face = ph.face_to + 1
        L = path_length(self._path)
        self._s = min(self._s + self.settings.relocation_speed * self.mpc.h, L)
        end = point_at(self._path, self._s)
        if self._s >= L and math.hypot(*(agent - self._path[-1])) < ARRIVED_M:
            self._next_phase(x, agent)
            if isinstance(self.phase, Push):
                return self._push_step(x, agent, self.phase)
            return self._agent_end(x, agent)
        return end, None

    def _agent_path(self, x, agent, ph) -> np.ndarray:
        """The agent's path (world, m) from where it is to touching ``ph.face_to`` at ``ph.p_to``:
        for a slide from the face, along it SLIDE_GAP_M off it; otherwise out to the grown hull,
        round it the shorter way, and in (the planner's ``relocation_path``, begun at the agent)."""
        to = self.faces[ph.face_to]
        r = ad.AGENT_RADIUS_PX * ad.PX
        n_out = -to.normal
        touch = to.contact_point(ph.p_to) + r * n_out
        body = to_body(x, agent)
        p_now, gap = ad.contact_coordinates(to, x, agent)
        # a slide from where the agent is: only when it is at the face already (the route's first
        # move begins wherever the agent is; straight in from elsewhere it crossed the block)
        at_face = to.lo <= p_now <= to.hi and -r < gap < self.settings.clearance + SLIDE_GAP_M
        if ph.kind == "slide" and at_face:
            off = to.contact_point(p_now) + (r + SLIDE_GAP_M) * n_out
            pts = [body, off, touch + SLIDE_GAP_M * n_out, touch]
        else:
            out_to = _exit_point(self.hull, to.contact_point(ph.p_to) + (r + self.settings.clearance) * n_out, n_out)
            s1, start = onto_hull(self.hull, body)
            s2, _ = _project(self.hull, out_to)
            pts = [body, start, *_walk(self.hull, s1, s2), out_to, touch]
        return ad.to_world(x, np.array(pts))


class PushNominal:
    """The nominal of one push for ``PathTracker``: the exact flow of its constant twist from its
    planned start, then rest at its planned end, at any time; with ``ramp_s`` > 0 its speed falls
    linearly to 0 over its last ramp_s seconds (the same path, ramp_s / 2 longer).

    (The push's sampled ``Plan`` (``FaceSchedule.push_plan``) holds, within a step of h, that
    step's time-averaged input: exact at the samples, but short of the flow between them.  A
    push ends inside a step (0.03 m at 0.07 m/s: 0.43 s), so the tracker, which stops at t_end,
    saw the route's end up to 1.75 mm short of the goal, and the FOM was given, each step after
    it, the last fraction of the push again: the block overshot the goal along the push by
    1-1.5 mm, half the 95 % coverage's budget (docs/pusht.md).)"""

    def __init__(self, ph: Push, h: float = ad.STEP_S, ramp_s: float = 0.0):
        self.h = h
        self.T = float(ph.duration)  # at full speed
        self.ramp = min(float(ramp_s), 2.0 * self.T)  # a push shorter than half the ramp: ramp all of it
        self.t_end = self.T + self.ramp / 2.0
        self.x0 = np.r_[np.asarray(ph.start, float)[:3], ph.p_y]
        self.u = np.asarray(ph.u, float)
        self.V = np.asarray(ph.twist, float)

    def _sigma(self, t) -> np.ndarray:
        """The time at full speed that has passed at time t (the push's progress)."""
        t = np.clip(np.asarray(t, float), 0.0, self.t_end)
        if self.ramp <= 0.0:
            return t
        t1 = self.T - self.ramp / 2.0  # the ramp's start (>= 0: ramp <= 2 T); the speed falls from 1 there to 0
        tt = np.clip(t - t1, 0.0, None)
        return np.minimum(t, t1) + tt - tt * tt / (2.0 * self.ramp)

    def state_at(self, tau) -> np.ndarray:
        sig = np.atleast_1d(self._sigma(tau))
        n = sig.size
        return flow(np.repeat(self.x0[:, None], n, 1), np.repeat(self.V[:, None], n, 1), sig)

    def window(self, tau: float, N: int, h: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """States (4, N+1) at tau + n h and inputs (2, N), each step's time-averaged one."""
        h = self.h if h is None else h
        t = tau + h * np.arange(N + 1)
        sig = self._sigma(t)
        return self.state_at(t), self.u[:, None] * (np.diff(sig) / h)[None, :]


def _prefixed(first: list, rest):
    """The schedule ``rest`` after the phases ``first``."""
    if not first:
        return rest
    n = len(first)
    rest.phases = [*first, *rest.phases]
    rest.goal_phases = [g + n for g in rest.goal_phases]
    rest.total_time += sum(ph.duration for ph in first)
    return rest
