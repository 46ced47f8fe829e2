"""Closed loop across face switches: the run of a face plan (``planning/faces.py``).

The model, the controllers and the plants keep their one-face form (``model.py``: the face
at p_x = -a/2, the state [x, y, theta, p_y]).  Face k enters as parameters: its slider
vector (``geometry.Face.slider``: a = 2 d_k, its width, the shape's c) and its direction
psi_k, by which the face frame's heading theta + psi_k differs from the body's.  Everything
outside the two wrappers here speaks the WORLD state [x, y, theta (the body's heading),
p_y (on the face the pusher is on)]: the log, the goals, the plots.

* ``FaceContact``: which face the pusher is on, and the pusher command while it relocates;
  shared by the scenario (which decides), the controller and the plant.
* ``FacePlant``: steps the active face's plant in its face frame.
* ``FaceController``: the active face's FOM in its face frame; while the pusher relocates it
  returns the relocation's input (v_n = 0: the slider rests) and says so.
* ``FaceRoute``: executes a ``FaceSchedule`` phase by phase: a push is tracked by the FOM
  along its own nominal (``PathTracker``), a slide moves the contact along the face at v_n = 0,
  a switch waits for the pusher's move round the slider and then puts the contact on the new
  face.  A push whose measured start is off its planned start by more than REPLAN_AT_START is
  planned again from where the slider is (so errors do not add up from leg to leg).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..mpc.fom import ControlResult
from ..planning.faces import FacePlanner, FaceSchedule, Push, Relocate
from ..planning.planner import Plan
from ..planning.tracking import PathTracker

REPLAN_AT_START = (0.003, math.radians(3.0))  # m, rad: a push starts from its plan or is planned again
PUSH_TIMEOUT_S = 2.0  # a push that has not ended this long after its planned duration is ended


class FaceContact:
    """The face the pusher is on (its index in the shape's faces) and the pusher command
    (face-frame [v_n, v_t], m/s) while it relocates, None while the FOM controls."""

    def __init__(self, psi: dict | None = None, face: int = 0):
        self.psi = dict(psi or {0: 0.0})
        self.face = face
        self.command: np.ndarray | None = None

    def to_face(self, x: np.ndarray) -> np.ndarray:
        out = np.array(x, float)
        out[..., 2] = out[..., 2] + self.psi[self.face]
        return out


class FacePlant:
    """The plant of the active face: each face's plant (``plants[k]``, built from the face's
    slider vector) is stepped in its face frame; states in and out are world states."""

    def __init__(self, contact: FaceContact, plants: dict):
        self.contact, self.plants = contact, plants

    @property
    def params(self):
        return self.plants[self.contact.face].params

    def step(self, x, u, h: float, substeps: int = 10):
        psi = self.contact.psi[self.contact.face]
        xf = np.array(x, float)
        xf[2] += psi
        plant = self.plants[self.contact.face]
        if hasattr(plant, "expect_separation"):  # MuJoCo: a relocation is no contact loss
            plant.expect_separation = self.contact.command is not None
        r = plant.step(xf, u, h, substeps)
        r.x = np.array(r.x, float)
        r.x[2] -= psi
        return r


class FaceController:
    """The FOM of the active face (``controllers[k]``, each with its face's slider vector and
    p_y bound), fed the world state and nominal turned into its face frame."""

    def __init__(self, contact: FaceContact, controllers: dict, slider):
        self.contact, self.controllers, self.slider = contact, controllers, slider
        self.settings = next(iter(controllers.values())).settings
        self._relocated = False  # a relocation ran since the active face's controller last ticked
        if all(hasattr(c, "model_now") for c in controllers.values()):
            self.model_now = self._model_now  # the scenario plans with the adapted c (adaptation.py)

    def _model_now(self):
        """The world model with the most certain confident estimate of c over the faces'
        controllers (the configured c until one is confident): c is the shape's, whichever face
        observes it. Not the active face's: two faces' estimates can both be confident and differ
        (a MuJoCo run: 34.5 and 39.4 mm), and a plan made with the active face's c that switches
        to the other face is made again there with the other's, and back, every switch."""
        sure = [(float(np.max(c.estimator.std[c.estimator.active])), k) for k, c in self.controllers.items()
                if c.estimator.confident]
        c = self.controllers[min(sure)[1]].model_now().c if sure else self.slider.c
        return self.slider if c == self.slider.c else self.slider.with_(c=c)

    @property
    def family_failures(self) -> dict:
        """Failed family QPs, summed over the faces' controllers."""
        out: dict = {}
        for c in self.controllers.values():
            for k, v in getattr(c, "family_failures", {}).items():
                out[k] = out.get(k, 0) + v
        return out

    def report(self) -> dict:
        """The active face's adaptation report (``AdaptiveController.report``), with ``faces``: each
        adapting face's own, numbered from 1."""
        if not all(hasattr(c, "report") for c in self.controllers.values()):
            return {}
        out = dict(self.controllers[self.contact.face].report())
        out["faces"] = {str(k + 1): c.report() for k, c in self.controllers.items()}
        return out

    def learn(self) -> None:
        """The active face's controller learns from its last period (``AdaptiveController.learn``)."""
        learn = getattr(self.controllers[self.contact.face], "learn", None)
        if learn is not None:
            learn()

    def control(self, x0, Xs, Us):
        if self.contact.command is not None:
            self._relocated = True
            return ControlResult(u=np.array(self.contact.command, float), family="relocate", costs={},
                                 statuses={}, solve_times_s={}, iterations={})
        ctrl = self.controllers[self.contact.face]
        if self._relocated and hasattr(ctrl, "reset"):
            # its last sample is from before the relocation: not one period's motion (adaptation.py)
            ctrl.reset()
        self._relocated = False
        return ctrl.control(self.contact.to_face(x0), self.contact.to_face(np.asarray(Xs, float).T).T, Us)


@dataclass
class RouteEvent:
    t: float
    text: str


class FaceRoute:
    """Executes FaceSchedules: ``replan`` from a state, then each tick ``advance`` (phase ends,
    relocations; may change the state's p_y at a switch) and ``window`` (the FOM's nominal)."""

    def __init__(self, planner: FacePlanner, contact: FaceContact, h: float, N: int):
        self.planner, self.contact, self.h, self.N = planner, contact, h, N
        self.schedule: FaceSchedule | None = None
        self.i = 0
        self.tracker: PathTracker | None = None
        self.phase_t0 = 0.0
        self.switches: list = []  # (t, from face, to face)
        self.faces: list = []  # (t, face) whenever the active face changes, from the start
        self._last = None

    # -----------------------------------------------------------------
    def replan(self, t: float, x: np.ndarray, goals) -> FaceSchedule:
        return self.follow(t, x, self.planner.plan(x, self.contact.face, goals))

    def follow(self, t: float, x: np.ndarray, schedule: FaceSchedule) -> FaceSchedule:
        """Execute ``schedule`` (planned from x, with the pusher on the active face) from now."""
        self.schedule = schedule
        self.i = -1
        self._next(t, x)
        return schedule

    @property
    def phase(self):
        s = self.schedule
        return None if s is None or not 0 <= self.i < len(s.phases) else s.phases[self.i]

    @property
    def finished(self) -> bool:
        return self.schedule is not None and self.i >= len(self.schedule.phases) - 1 and self._push_done()

    def _next(self, t: float, x) -> None:
        """Start the next phase (the last push stays in force after its end: at rest)."""
        if self.i + 1 >= len(self.schedule.phases):
            return
        self.i += 1
        self.phase_t0 = t
        ph = self.phase
        if isinstance(ph, Push):
            self.contact.command = None
            plan = self.schedule.push_plan(self.i, self.h, self.N + 1)
            self.tracker = PathTracker(plan)
            self._progress = []
        else:
            self.tracker = None
            self.contact.command = np.zeros(2)

    def start_off_plan(self, x) -> bool:
        """The push starting now begins off its planned start (position or heading)."""
        ph = self.phase
        if not isinstance(ph, Push):
            return False
        pos = math.hypot(x[0] - ph.start[0], x[1] - ph.start[1])
        ang = abs(math.remainder(x[2] - ph.start[2], 2 * math.pi))
        return pos > REPLAN_AT_START[0] or ang > REPLAN_AT_START[1]

    def _push_done(self) -> bool:
        tr = self.tracker
        if tr is None:
            return False
        return tr.at_end

    def advance(self, t: float, x: np.ndarray) -> tuple[np.ndarray, str | None, bool]:
        """Phase bookkeeping before a tick: (state, event text, whether a push has just started)."""
        ph = self.phase
        started = False
        event = None
        if isinstance(ph, Relocate):
            if ph.kind == "slide":
                rest = ph.p_to - x[3]
                if abs(rest) < 1e-7:
                    self.contact.command = None
                    self._next(t, x)
                    started = isinstance(self.phase, Push)
                else:
                    v = self.planner.v_slide
                    self.contact.command = np.array([0.0, float(np.clip(rest / self.h, -v, v))])
            elif t >= self.phase_t0 + ph.duration - 1e-9:
                x = np.array(x, float)
                x[3] = ph.p_to  # the pusher touches the new face there
                self.switches.append((t, ph.face_from, ph.face_to))
                self.contact.face = ph.face_to
                self.faces.append((t, ph.face_to))
                event = f"pusher on face {ph.face_to + 1} at p_y = {ph.p_to * 1e3:.1f} mm (moved from face {ph.face_from + 1})"
                self.contact.command = None
                self._next(t, x)
                started = isinstance(self.phase, Push)
        elif isinstance(ph, Push):
            timeout = t > self.phase_t0 + ph.duration + PUSH_TIMEOUT_S
            if (self._push_done() or timeout) and self.i + 1 < len(self.schedule.phases):
                self._next(t, x)
                started = isinstance(self.phase, Push)
                if isinstance(self.phase, Relocate) and self.phase.kind == "slide":
                    x, e2, started = self.advance(t, x)  # the slide's command from this tick on
                    event = event or e2
        return x, event, started

    def window(self, x: np.ndarray, N: int, h: float):
        """The FOM's nominal (world frame): the push's window, or rest where the slider is."""
        if isinstance(self.phase, Push) and self.contact.command is None:
            self.tracker.project(x)
            return self.tracker.window(N, h)
        Xs = np.repeat(np.asarray(x, float)[:, None], N + 1, axis=1)
        return Xs, np.zeros((2, N))

    def deviation(self, x) -> tuple[float, float]:
        if self.tracker is None or not isinstance(self.phase, Push):
            return 0.0, 0.0
        return self.tracker.deviation(x)


class RoutePlan(Plan):
    """A FaceSchedule as a Plan for the summaries and plots: the planned states of its pushes
    (relocations as rests), its duration ``t_end`` and the times it reaches each goal."""

    @classmethod
    def of(cls, schedule: FaceSchedule, h: float) -> "RoutePlan":
        Xs = schedule.world_path(h)
        t, times, goal_times = 0.0, [], []
        for i, ph in enumerate(schedule.phases):
            t += ph.duration
            times.append(t)
            if i in schedule.goal_phases:
                goal_times.append(t)
        n = Xs.shape[1]
        plan = cls(t=np.linspace(0.0, schedule.total_time, max(n, 1)), Xs=Xs, Us=np.zeros((2, max(n - 1, 0))),
                   h=h, t_end=float(schedule.total_time), goal_times=goal_times, segments=[], primitives=None,
                   plan_time_s=schedule.plan_time_s, headings=list(schedule.headings))
        plan.schedule = schedule
        plan.pusher_radius = None
        return plan

    def state_at(self, tau) -> np.ndarray:
        return self.schedule.state_at(tau)

    def pusher_clearance(self, obstacles, radius: float) -> tuple[float, float, int]:
        """(smallest clearance m of the pusher disc to the obstacles over its moves round the
        slider, the move's start time s, the obstacle index); (inf, 0, -1) without moves."""
        best = (math.inf, 0.0, -1)
        for t0, path in self.schedule.pusher_paths():
            seg = np.vstack([a + np.linspace(0, 1, 20)[:, None] * (b - a) for a, b in zip(path[:-1], path[1:])])
            for j, (ox, oy, r) in enumerate(obstacles):
                c = float(np.min(np.hypot(seg[:, 0] - ox, seg[:, 1] - oy))) - r - radius
                if c < best[0]:
                    best = (c, t0, j)
        return best


def face_loop(scenario, make_controller, make_plant, model_params, plant_params, mpc, shape_of):
    """The controller and plant of a face-switching run: per face, ``make_controller(slider,
    mpc)`` and ``make_plant(params)`` with the face's slider vector; wired to the scenario's
    FaceContact.  ``shape_of(params)``: the shape of a slider's parameters (geometry)."""
    from ..planning.faces import USABLE, reachable_half_width

    shape_m, shape_p = shape_of(model_params), shape_of(plant_params)
    contact = scenario.contact
    contact.psi = {f.index: f.psi for f in shape_m.faces}
    controllers, plants = {}, {}
    radius = scenario.face_settings.pusher_radius
    for f in shape_m.faces:
        w = reachable_half_width(shape_m, f, radius)
        if w <= 1e-4:
            continue
        s = f.slider(model_params)
        controllers[f.index] = make_controller(s, mpc.with_(p_y_max=USABLE * w))
    for f in shape_p.faces:
        if f.index in controllers:
            plants[f.index] = make_plant(f.slider(plant_params))
    return FaceController(contact, controllers, model_params), FacePlant(contact, plants)
