"""The plant: the true hybrid quasi-static pusher-slider, simulated.

The mode at each instant is decided by the motion cone at the current state
(stick, slide up, slide down) or is separation when v_n <= 0.  The equations are
the model's (``pscg_hybrid``, compiled from ``model.py``); this module only
integrates them.
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from ..dynamics import native
from ..dynamics.model import MODE_CODES, NU, NX
from ..dynamics.params import SliderParams, check_vector

_DEFAULT = SliderParams()


def check_step(x, u, h, substeps) -> tuple:
    """The arguments of every plant's ``step``, checked: (x (4,), u (2,), h, substeps)."""
    x = check_vector("x", x, NX)
    u = check_vector("u", u, NU)
    if not (h > 0 and np.isfinite(h)):
        raise ValueError(f"h must be positive and finite, got {h!r}")
    if int(substeps) < 1:
        raise ValueError(f"substeps must be >= 1, got {substeps!r}")
    return x, u, h, int(substeps)


class VectorFieldPlant:
    """A plant given by its vector field ``xdot(x, u) -> (x_dot, mode)`` and ``params``; ``step``
    integrates it (the ellipsoidal ``Plant`` here, the exact limit surface's ``ExactPlant``)."""

    params: SliderParams

    def step(self, x, u, h: float, substeps: int = 10) -> "StepResult":
        """Advance x over h with u held, in `substeps` RK4 steps.

        Stops early (``left_face``) when the contact point leaves the face,
        |p_y| > b/2, or the state stops being finite (``diverged``).
        """
        x, u, h, substeps = check_step(x, u, h, substeps)
        dt = h / substeps
        modes: Counter = Counter()
        for _ in range(substeps):
            k1, mode = self.xdot(x, u)
            modes[mode] += 1
            k2, _ = self.xdot(x + 0.5 * dt * k1, u)
            k3, _ = self.xdot(x + 0.5 * dt * k2, u)
            k4, _ = self.xdot(x + dt * k3, u)
            x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
            if not np.all(np.isfinite(x)):
                return StepResult(x, modes, left_face=False, diverged=True)
            if abs(x[3]) > 0.5 * self.params.b:
                return StepResult(x, modes, left_face=True)
        return StepResult(x, modes)


class Plant(VectorFieldPlant):
    """The simulated slider: the hybrid quasi-static dynamics with fixed parameters.

    ``Plant(params=SliderParams())``.  State x, shape (4,): [x m, y m, theta rad, p_y m];
    input u, shape (2,): [v_n, v_t] m/s, the pusher velocity in the slider's body frame
    (normal to the pushed face, along it).  ``step(x, u, h, substeps=10) -> StepResult``
    integrates over h seconds with u held (``StepResult.x`` the new state, ``.mode`` the
    contact mode it spent most time in, ``.left_face`` / ``.diverged`` when it stopped
    early); ``xdot(x, u) -> (x_dot (4,), mode)``.  Evaluations reuse one buffer: one
    instance per thread.
    """

    def __init__(self, params: SliderParams | None = None):
        self.params = params or _DEFAULT
        self._f = native.load().buffered("pscg_hybrid")
        self._f.args[2][:] = self.params.vector()

    def xdot(self, x, u) -> tuple[np.ndarray, str]:
        self._f.args[0][:] = x
        self._f.args[1][:] = u
        self._f()
        return self._f.res[0].copy(), MODE_CODES[int(self._f.res[1][0])]

@dataclass
class StepResult:
    """One ``Plant.step``: x the state at the end (4,), modes the count of each contact mode
    over the RK4 sub-steps, left_face / diverged when the step stopped early; why_left: what ended
    the contact, in words, when it was not |p_y| past the face's end (an engine's lost contact)."""

    x: np.ndarray
    modes: Counter = field(default_factory=Counter)
    left_face: bool = False
    diverged: bool = False
    why_left: str = ""

    @property
    def mode(self) -> str:
        """The mode the plant spent most of the period in."""
        return self.modes.most_common(1)[0][0]


_plants: dict[SliderParams, Plant] = {}


def _plant(params: SliderParams | None) -> Plant:
    params = params or _DEFAULT
    if params not in _plants:
        _plants[params] = Plant(params)
    return _plants[params]


def xdot(x, u, params: SliderParams | None = None) -> tuple[np.ndarray, str]:
    """(x_dot, mode) of the hybrid plant; mode in {"stick", "slide_up", "slide_down", "separate"}."""
    return _plant(params).xdot(check_vector("x", x, NX), check_vector("u", u, NU))


def step(x, u, h: float, params: SliderParams | None = None, substeps: int = 10) -> StepResult:
    """Integrate the plant over one control period h with u held (RK4 sub-steps)."""
    return _plant(params).step(x, u, h, substeps)
