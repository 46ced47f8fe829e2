"""Family-of-Modes MPC (Hogan & Rodriguez 2016, Sec. "Family of Modes").

One QP per mode schedule in the family, all sharing one linearisation per tick;
the feasible family of lowest cost wins and u = u*_0 + u_bar_0 is applied.  When
every family fails the controller falls back to a safe input and says so.
"""
from __future__ import annotations

import functools
import threading
from dataclasses import dataclass, field

import numpy as np

from ..dynamics import native
from .families import paper_families
from ..dynamics.model import MODES, NU, NX
from ..dynamics.params import MPCSettings, SliderParams, check_vector
from .qp import FirstStepCheck, HorizonData, QPTemplate, TemplateGroup, unpack
from .solvers import QPResult, make_solver
from .solvers.base import QPSolver
from .solvers.scaled import ScaledSolver


@dataclass
class ControlResult:
    """What one ``FOMController.control`` tick decided (SI units).

    u: the input to apply, shape (2,), [v_n, v_t] m/s (pusher velocity in the slider's body
    frame: normal, tangential); family: the winning family's name, None on fallback;
    costs / statuses / solve_times_s (s) / iterations: per family; fallback: why and what
    when no family was usable ("previous plan", "v_n_min straight"), else None;
    x_bar (4, N): the winning plan's predicted state perturbations for n = 1..N
    ([x m, y m, theta rad, p_y m] from the nominal); u_bar (2, N): its input perturbations;
    u_plan (2, N): its absolute inputs; failed: the families whose QP failed.
    """

    u: np.ndarray  # applied input [v_n, v_t]
    family: str | None  # winning family, None on fallback
    costs: dict  # family -> cost (nan when it failed)
    statuses: dict  # family -> solver status string
    solve_times_s: dict  # family -> backend solve time
    iterations: dict
    fallback: str | None = None  # why and what, when no family was usable
    x_bar: np.ndarray | None = None  # winning plan, (4, N) for n = 1..N
    u_bar: np.ndarray | None = None  # (2, N)
    u_plan: np.ndarray | None = None  # absolute inputs of the plan, (2, N)
    failed: list = field(default_factory=list)


def check_state(name: str, x) -> np.ndarray:
    """A finite state [x, y, theta, p_y], or ValueError naming it."""
    return check_vector(f"{name} [x, y, theta, p_y]", x, NX)


def check_nominal(Xs, Us, N: int) -> tuple[np.ndarray, np.ndarray]:
    """Nominal states (4, N+1) and inputs (2, N) as finite arrays, or ValueError."""
    Xs, Us = np.asarray(Xs, float), np.asarray(Us, float)
    if Xs.shape != (NX, N + 1) or Us.shape != (NU, N):
        raise ValueError(f"nominal must be Xs (4, {N + 1}) and Us (2, {N}); got {Xs.shape}, {Us.shape}")
    if not (np.all(np.isfinite(Xs)) and np.all(np.isfinite(Us))):
        raise ValueError("nominal trajectory contains non-finite values")
    return Xs, Us


CONCURRENT_USE = "{}.control called from two threads at once: use one controller per thread"


def exclusive(control):
    """``control`` refused (RuntimeError, CONCURRENT_USE) while another thread is inside it on the same
    controller (``self._busy``, a threading.Lock): its buffers and solvers are one tick's state."""
    @functools.wraps(control)
    def wrapper(self, *args, **kwargs):
        if not self._busy.acquire(blocking=False):
            raise RuntimeError(CONCURRENT_USE.format(type(self).__name__))
        try:
            return control(self, *args, **kwargs)
        finally:
            self._busy.release()

    return wrapper

FIRST_STEP_INFEASIBLE = QPResult(False, "primal infeasible (first step, not solved)", None, float("nan"), 0, 0.0)


def osqp_options(settings: MPCSettings) -> dict:
    """OSQPSolver's options for these MPC settings (also what the generated C is set up with)."""
    return dict(eps=settings.osqp_eps, polish=settings.osqp_polish,
                scaling=0 if settings.osqp_scaling == "units" else 10)


def family_solver(settings: MPCSettings, template: QPTemplate) -> QPSolver:
    """The configured backend for one family's QP; OSQP with osqp_scaling = "units" sees the
    QP in the template's characteristic units."""
    if settings.solver != "osqp":
        return make_solver(settings.solver)
    solver = make_solver("osqp", **osqp_options(settings))
    return ScaledSolver(solver, template.units()) if settings.osqp_scaling == "units" else solver


class FOMController:
    """The Family-of-Modes MPC of Hogan & Rodriguez (2016): one QP per mode schedule.

    ``FOMController(slider=SliderParams(), settings=MPCSettings())``: slider is the
    controller's model of the slider (a plant may differ: model mismatch), settings the
    horizon, weights, bounds and QP backend.  ``families`` (name -> mode schedule, default
    the paper's three: stick / slide up then stick / slide down then stick) and
    ``solver_factory`` (a zero-argument callable returning a ``solvers.QPSolver``) are
    for experiments; ``solver_for`` (a callable taking a family's QPTemplate and returning its
    QPSolver) is for a backend that needs the QP's structure, e.g. HPIPM's
    (``solvers.hpipm_backend.solver_for(embedded.hpipm_qp)``); ``model`` a loaded
    ``native.NativeModel`` (default: the compiled model library, built from the generated C
    on first use).

    ``control(x0, Xs, Us) -> ControlResult`` is one tick: x0 the measured state, shape (4,),
    [x m, y m, theta rad, p_y m] (world position and orientation of the slider, contact
    point on the pushed face); Xs (4, N+1) and Us (2, N) the nominal trajectory from the
    current time on (e.g. ``scenarios.straight_nominal``), Us rows [v_n, v_t] m/s.
    Returns the input to hold over the next period h (``ControlResult.u``).  When every
    family fails, it falls back (the previous plan's next input, else v_n = v_n_min
    straight on) and says so in ``ControlResult.fallback``; ``fallbacks`` and
    ``family_failures`` count them.  ValueError on a state or nominal of the wrong shape or
    with non-finite values.  One instance per control loop: a call of ``control`` while another
    thread is inside it raises RuntimeError (never a wrong input).
    """

    def __init__(self, slider: SliderParams | None = None, settings: MPCSettings | None = None,
                 families: dict | None = None, solver_factory=None,
                 model: native.NativeModel | None = None, solver_for=None):
        self.slider = slider or SliderParams()
        self.settings = settings or MPCSettings()
        N = self.settings.N
        if self.settings.p_y_max > 0.5 * self.slider.b:
            raise ValueError(f"mpc.p_y_max ({self.settings.p_y_max} m) lies beyond the face: it must be "
                             f"<= b/2 = {0.5 * self.slider.b} m")
        self.families = dict(families or paper_families(N))
        if not self.families:
            raise ValueError("families must name at least one mode schedule")
        self.data = HorizonData(self.slider, self.settings, model)
        self.templates = {k: QPTemplate(s, self.settings, self.data) for k, s in self.families.items()}
        self._group = TemplateGroup(list(self.templates.values()))
        self._first_step = FirstStepCheck(list(self.templates.values()), self._group)
        if solver_factory is not None and solver_for is not None:
            raise ValueError("give solver_factory or solver_for, not both")
        if solver_for is not None:
            self.solvers = {k: solver_for(t) for k, t in self.templates.items()}
        elif solver_factory is None:
            self.solvers = {k: family_solver(self.settings, t) for k, t in self.templates.items()}
        else:
            self.solvers = {k: solver_factory() for k in self.families}
        self._set_up: set = set()
        self._last_plan: np.ndarray | None = None  # absolute inputs of the last plan, (2, N)
        self._plan_step = 0
        self.fallbacks = 0
        self.family_failures = {k: 0 for k in self.families}
        self._busy = threading.Lock()  # held by the thread inside control(): concurrent use refused

    # ------------------------------------------------------------------
    def set_model(self, slider: SliderParams) -> None:
        """Linearise about ``slider`` from the next tick on: the same face (a, b), another c or mu_p
        (an online estimate, ``adaptation.AdaptiveController``); the QP patterns do not change."""
        if (slider.a, slider.b) != (self.slider.a, self.slider.b):
            raise ValueError(f"set_model keeps the face: a, b = {self.slider.a}, {self.slider.b}, "
                             f"got {slider.a}, {slider.b}")
        self.slider = slider
        self.data.set_slider(slider)

    def set_disturbance(self, D) -> None:
        """Predict with the model's error per push D (3 x 3: f += R(theta) D [v_n, v_t, v_n p_y]) from
        the next tick on (``HorizonData.set_disturbance``; zeros: the model alone)."""
        self.data.set_disturbance(D)

    def prepare(self, x0, Xs, Us) -> None:
        """Fill every family's QP numbers for this tick (linearisation + gathers)."""
        self.data.fill(x0, Xs, Us)
        self._group.update(self.data)

    def first_step_feasible(self) -> np.ndarray:
        """Per family (in order): can the constraints on u_bar_0 alone hold (exact test)?"""
        return self._first_step.feasible()

    def solve_family(self, name: str) -> QPResult:
        """Solve one family's QP; a backend that raises is reported as failed, not propagated."""
        t, solver = self.templates[name], self.solvers[name]
        try:
            if name not in self._set_up:
                solver.setup(t.P, t.q, t.A(), t.l, t.u)  # once: the pattern never changes
                self._set_up.add(name)
            else:
                solver.update(t.Ax, t.l, t.u)
            r = solver.solve()
        except Exception as e:  # noqa: BLE001 - any backend fault becomes a failed family
            return QPResult(False, f"solver error: {type(e).__name__}: {e}", None, float("nan"), 0, 0.0)
        if r.ok and not (r.z is not None and np.all(np.isfinite(r.z)) and np.isfinite(r.cost)):
            return QPResult(False, f"{r.status} but non-finite solution", None, float("nan"), r.iterations,
                            r.solve_time_s)
        if r.ok and np.shape(r.z) != (t.nz,):  # a backend fault, not an answer: unpack would raise in control()
            return QPResult(False, f"{r.status} but a point of shape {np.shape(r.z)}, not ({t.nz},)", None,
                            float("nan"), r.iterations, r.solve_time_s)
        return r

    @exclusive
    def control(self, x0, Xs, Us) -> ControlResult:
        """One tick: measured state x0, nominal states Xs (4, N+1), nominal inputs Us (2, N).

        RuntimeError when another thread is inside control() of this controller: one controller
        per thread."""
        N = self.settings.N
        x0 = check_state("x0 (measured state)", x0)
        Xs, Us = check_nominal(Xs, Us, N)
        self.prepare(x0, Xs, Us)
        # A family whose first step cannot meet its constraints (e.g. sliding up with the
        # contact at the top of the face) is infeasible as a whole: skip its solve, which
        # is where OSQP at loose tolerances runs to max_iter instead of certifying it.
        possible = dict(zip(self.families, self.first_step_feasible()))
        results = {k: self.solve_family(k) if possible[k] else FIRST_STEP_INFEASIBLE for k in self.families}
        ok = {k: r for k, r in results.items() if r.ok}
        for k in results:
            if k not in ok:
                self.family_failures[k] += 1
        common = dict(costs={k: r.cost for k, r in results.items()},
                      statuses={k: r.status for k, r in results.items()},
                      solve_times_s={k: r.solve_time_s for k, r in results.items()},
                      iterations={k: r.iterations for k, r in results.items()},
                      failed=[k for k in results if k not in ok])
        if not ok:
            return self._fallback(common)
        best = min(ok, key=lambda k: ok[k].cost)
        x_bar, u_bar = unpack(ok[best].z, N)
        # The solver meets the input bounds to its tolerance; the actuator gets them exactly
        # (e.g. v_n = -1e-12 would otherwise read as separation).
        u_plan = np.clip(Us + u_bar, self.settings.u_lower[:, None], self.settings.u_upper[:, None])
        self._last_plan, self._plan_step = u_plan, 0
        return ControlResult(u=u_plan[:, 0].copy(), family=best, x_bar=x_bar, u_bar=u_bar,
                             u_plan=u_plan, **common)

    def _fallback(self, common) -> ControlResult:
        """No family solved: the previous plan's next input if it is within bounds, else
        the slowest allowed push straight on (v_n = v_n_min, v_t = 0)."""
        self.fallbacks += 1
        s = self.settings
        lo, hi = s.u_lower, s.u_upper
        self._plan_step += 1
        if self._last_plan is not None and self._plan_step < self._last_plan.shape[1]:
            u = self._last_plan[:, self._plan_step]
            if np.all(u >= lo - 1e-12) and np.all(u <= hi + 1e-12):
                return ControlResult(u=u.copy(), family=None, fallback="previous plan", **common)
        return ControlResult(u=np.array([s.v_n_min, 0.0]), family=None, fallback="v_n_min straight", **common)


__all__ = ["FOMController", "ControlResult", "paper_families", "MODES"]
