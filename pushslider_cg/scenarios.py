"""The paper's closed-loop experiments: nominal trajectories and scripted events.

* ``line``: track x*(t) = [v t, 0, 0, 0], u* = [v, 0]; when the slider first
  reaches x = perturb_at_x its state jumps by ``perturbation``.
* ``targets``: push the slider through targets in turn; each tick the nominal is
  the straight line at speed v from the slider towards the current target
  (the paper's frame F_c, expressed here in world coordinates).  Optionally its
  state jumps by ``perturbation`` once, at time ``perturb_at_s`` (default: none).

``make_scenario`` is the validated entry point: unknown keys and bad values raise
ValueError naming the field and the value.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .params import check_finite, check_positive

SCENARIOS = ("line", "targets")
# The keys a user may set for each scenario ([scenario] section, make_scenario keywords).
SCENARIO_KEYS = {
    "line": ("perturbation", "perturb_at_x", "duration", "velocity", "x0"),
    "targets": ("targets", "tolerance", "duration", "velocity", "x0", "perturbation", "perturb_at_s"),
}


def _straight_nominal(start_xy, heading: float, v: float, N: int, h: float, t0: float = 0.0):
    """States (4, N+1) and inputs (2, N) of a straight push at speed v along `heading`."""
    s = v * (t0 + h * np.arange(N + 1))
    Xs = np.zeros((4, N + 1))
    Xs[0] = start_xy[0] + s * math.cos(heading)
    Xs[1] = start_xy[1] + s * math.sin(heading)
    Xs[2] = heading
    Us = np.zeros((2, N))
    Us[0] = v
    return Xs, Us


@dataclass
class LineScenario:
    name: str = "line"
    velocity: float = 0.05
    perturbation: tuple = (0.0, 0.01, 15.0, 0.0)  # [x m, y m, theta deg, p_y m]
    perturb_at_x: float = 0.075
    duration: float = 6.0
    x0: tuple = (0.0, 0.0, 0.0, 0.0)

    def __post_init__(self):
        self.velocity = check_positive("scenario.velocity", self.velocity)
        self.duration = check_positive("scenario.duration", self.duration)
        self.perturb_at_x = check_finite("scenario.perturb_at_x", self.perturb_at_x)
        self.perturbation = _vector("scenario.perturbation", self.perturbation, 4)
        self.x0 = _vector("scenario.x0", self.x0, 4)
        self.reset()

    def reset(self):
        self.perturbed_at: float | None = None

    def initial_state(self) -> np.ndarray:
        return np.array(self.x0, float)

    def delta(self) -> np.ndarray:
        d = np.array(self.perturbation, float)
        d[2] = math.radians(d[2])
        return d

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


@dataclass
class TargetsScenario:
    name: str = "targets"
    velocity: float = 0.05
    targets: tuple = ((0.23, -0.11), (0.23, 0.11), (0.3, 0.08))
    tolerance: float = 0.01
    duration: float = 60.0
    x0: tuple = (0.0, 0.0, 0.0, 0.0)
    perturbation: tuple = (0.0, 0.0, 0.0, 0.0)  # [x m, y m, theta deg, p_y m], applied once
    perturb_at_s: float = 0.0  # when (ignored while the perturbation is zero)
    reached: list = field(default_factory=list)

    def __post_init__(self):
        self.velocity = check_positive("scenario.velocity", self.velocity)
        self.duration = check_positive("scenario.duration", self.duration)
        self.tolerance = check_positive("scenario.tolerance", self.tolerance)
        if isinstance(self.targets, (str, bytes)) or not hasattr(self.targets, "__iter__"):
            raise ValueError(f"scenario.targets must be a list of [x, y], got {self.targets!r}")
        tg = [tuple(_vector(f"scenario.targets[{i}]", t, 2)) for i, t in enumerate(self.targets)]
        if not tg:
            raise ValueError("scenario.targets must not be empty")
        self.targets = tuple(tg)
        self.x0 = _vector("scenario.x0", self.x0, 4)
        self.perturbation = _vector("scenario.perturbation", self.perturbation, 4)
        self.perturb_at_s = check_finite("scenario.perturb_at_s", self.perturb_at_s)
        if self.perturb_at_s < 0:
            raise ValueError(f"scenario.perturb_at_s must be >= 0, got {self.perturb_at_s!r}")
        self.reset()

    def reset(self):
        self.current = 0
        self.reached = []
        self.perturbed_at: float | None = None

    def initial_state(self) -> np.ndarray:
        return np.array(self.x0, float)

    def delta(self) -> np.ndarray:
        d = np.array(self.perturbation, float)
        d[2] = math.radians(d[2])
        return d

    def before_tick(self, t: float, x: np.ndarray):
        event = None
        if self.perturbed_at is None and any(self.perturbation) and t >= self.perturb_at_s - 1e-12:
            self.perturbed_at = t
            x = x + self.delta()
            event = f"perturbation {list(self.perturbation)} at t = {t:.2f} s"
        while self.current < len(self.targets) and math.dist(x[:2], self.targets[self.current]) < self.tolerance:
            self.reached.append(t)
            event = f"target {self.current + 1} {list(self.targets[self.current])} reached at t = {t:.2f} s"
            self.current += 1
        return x, event

    def done(self) -> bool:
        return self.current >= len(self.targets)

    def heading(self, x: np.ndarray) -> float:
        """Direction to the target, unwrapped to the branch nearest the slider's theta."""
        tx, ty = self.targets[min(self.current, len(self.targets) - 1)]
        th = math.atan2(ty - x[1], tx - x[0])
        return th + 2 * math.pi * round((x[2] - th) / (2 * math.pi))

    def nominal(self, t: float, x: np.ndarray, N: int, h: float):
        return _straight_nominal(x[:2], self.heading(x), self.velocity, N, h)

    def reference(self, t: float) -> np.ndarray | None:
        return None


def _vector(name, v, n):
    if isinstance(v, (str, bytes, dict)) or not hasattr(v, "__iter__"):
        raise ValueError(f"{name} must be a list of {n} numbers, got {v!r}")
    vals = tuple(check_finite(f"{name}[{i}]", e) for i, e in enumerate(v))
    if len(vals) != n:
        raise ValueError(f"{name} must have {n} entries, got {len(vals)}: {list(v)!r}")
    return vals


def make_scenario(name: str, **kw):
    """The scenario ``name`` with the given settings (see SCENARIO_KEYS); ValueError on bad input."""
    if not isinstance(name, str) or name not in SCENARIOS:
        raise ValueError(f"unknown scenario {name!r}; choose one of {list(SCENARIOS)}")
    unknown = sorted(set(kw) - set(SCENARIO_KEYS[name]))
    if unknown:
        raise ValueError(f"[scenario] unknown key(s) {unknown} for scenario {name!r}; "
                         f"known: {sorted(SCENARIO_KEYS[name])}")
    return (LineScenario if name == "line" else TargetsScenario)(**kw)
