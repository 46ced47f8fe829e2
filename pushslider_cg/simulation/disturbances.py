"""Disturbances of the closed loop: what the paper's controller faced and its model leaves out.

* ``noise_std``: Gaussian noise on the pose the controller measures (not on the plant),
  [x m, y m, theta deg, p_y m], drawn afresh each tick;
* ``delay_ticks``: actuation delay; the plant gets the input the controller computed
  ``delay_ticks`` periods earlier (a FIFO; the robot is at rest, u = [0, 0], before the
  first command arrives);
* ``pushes_rate_hz``, ``push_max``: a hand-held poker; pushes arrive as a Poisson process
  of that rate from t = 0 on; each acts at the first control tick after it arrives and
  makes the plant state jump by a vector drawn uniformly from [-push_max, push_max] per
  component ([x m, y m, theta deg, p_y m]);
* ``seed``: everything random is drawn from numpy Generators seeded from it (noise and
  pushes from independent streams, so switching on noise leaves the pushes unchanged).

A mismatch between the plant and the controller's model is not a disturbance here: set
the ``[plant]`` and ``[model]`` sections of the configuration differently.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from ..dynamics.params import check_finite, settings_from_dict, settings_to_dict
from ..dynamics.ranges import Range, check_entries

__all__ = ["DisturbanceSettings", "Disturbance"]

_ZERO_INPUT = np.zeros(2)


def _nonneg_vector(name: str, v, n: int = 4) -> tuple[float, ...]:
    if isinstance(v, (str, bytes, dict)) or not hasattr(v, "__iter__"):
        raise ValueError(f"{name} must be a list of {n} numbers [x m, y m, theta deg, p_y m], got {v!r}")
    vals = tuple(check_finite(f"{name}[{i}]", e) for i, e in enumerate(v))
    if len(vals) != n:
        raise ValueError(f"{name} must have {n} entries [x m, y m, theta deg, p_y m], got {len(vals)}: {list(v)!r}")
    for i, e in enumerate(vals):
        if e < 0:
            raise ValueError(f"{name}[{i}] must be >= 0, got {e!r}")
    return vals


def _deg_to_rad(v) -> np.ndarray:
    a = np.array(v, float)
    a[2] = math.radians(a[2])
    return a


@dataclass(frozen=True)
class DisturbanceSettings:
    """Validated disturbance settings (the ``[disturbance]`` section); all off by default."""

    noise_std: tuple = (0.0, 0.0, 0.0, 0.0)  # [x m, y m, theta deg, p_y m]
    delay_ticks: int = 0
    pushes_rate_hz: float = 0.0
    push_max: tuple = (0.0, 0.005, 5.0, 0.0)  # [x m, y m, theta deg, p_y m]
    seed: int = 0

    # Measurement noise of at most 10 cm / 90 deg std (a planned run replans from the measured pose:
    # noise of metres would plan routes from far outside the workspace every tick); pushes of up
    # to a metre / half a turn; a delay of up to 1000 periods (a FIFO of that many inputs); pushes
    # at most 1000 Hz and at most one per control period (config._check_consistent:
    # pushes_rate_hz <= 1 / mpc.h), so that the pushes drawn up front stay bounded; any seed a
    # TOML integer can hold.
    RANGES: ClassVar[dict] = {
        "noise_std": (Range(0.0, 0.1, "m"), Range(0.0, 0.1, "m"), Range(0.0, 90.0, "deg"), Range(0.0, 0.1, "m")),
        "delay_ticks": Range(0, 1000, "ticks", integer=True), "pushes_rate_hz": Range(0.0, 1000.0, "Hz"),
        "push_max": (Range(0.0, 1.0, "m"), Range(0.0, 1.0, "m"), Range(0.0, 180.0, "deg"), Range(0.0, 0.5, "m")),
        "seed": Range(0, 2**63 - 1, integer=True)}

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        r = self.RANGES
        set_("noise_std", check_entries("noise_std", _nonneg_vector("noise_std", self.noise_std), r["noise_std"]))
        set_("delay_ticks", r["delay_ticks"].check("delay_ticks", self.delay_ticks))
        rate = r["pushes_rate_hz"].check("pushes_rate_hz", self.pushes_rate_hz)
        set_("pushes_rate_hz", rate)
        set_("push_max", check_entries("push_max", _nonneg_vector("push_max", self.push_max), r["push_max"]))
        if rate > 0 and not any(self.push_max):
            raise ValueError(f"push_max must not be all zero when pushes_rate_hz > 0, got {list(self.push_max)}")
        set_("seed", r["seed"].check("seed", self.seed))

    @property
    def active(self) -> bool:
        return bool(any(self.noise_std) or self.delay_ticks or self.pushes_rate_hz)

    @classmethod
    def from_dict(cls, d: dict | None, where: str = "disturbance"):
        return settings_from_dict(cls, d, where)

    def to_dict(self) -> dict:
        return settings_to_dict(self)

    def start(self, h: float, duration: float) -> "Disturbance":
        """A fresh disturbance process for one run of the given period and duration."""
        return Disturbance(self, h, duration)


def check_pushes_rate(rate_hz: float, h: float, where: str = "disturbance.pushes_rate_hz") -> None:
    """At most one push per control period: ValueError naming the key, the value and the bound.
    (A push acts at the next tick anyway, so a faster rate only piles up jumps in one tick; at
    1e308 Hz drawing the pushes up front would never end.)"""
    if rate_hz > 1.0 / h:
        raise ValueError(f"{where} must be in [0, 1 / mpc.h] = [0, {1.0 / h:g}] Hz (at most one push per "
                         f"control period), got {rate_hz!r}")


class Disturbance:
    """The disturbance process of one run: deterministic given the settings' seed.

    The closed loop calls, each tick, ``push(t, x)`` (true state -> true state, plus the
    pushes applied), ``measure(x)`` (true state -> what the controller sees) and
    ``actuate(u)`` (commanded input -> the input the plant gets now).
    """

    def __init__(self, settings: DisturbanceSettings, h: float, duration: float):
        check_pushes_rate(settings.pushes_rate_hz, h)  # the pushes drawn below stay bounded
        self.settings, self.h = settings, float(h)
        noise_seq, push_seq = np.random.SeedSequence(settings.seed).spawn(2)
        self._noise_rng = np.random.default_rng(noise_seq)
        self._noise_std = _deg_to_rad(settings.noise_std)
        self._noisy = bool(any(settings.noise_std))
        self._fifo = deque([_ZERO_INPUT.copy() for _ in range(settings.delay_ticks)])
        # The pushes are drawn once, up front, so they do not depend on the run's course.
        times, jumps = [], []
        if settings.pushes_rate_hz > 0:
            rng = np.random.default_rng(push_seq)
            scale = _deg_to_rad(settings.push_max)
            t = rng.exponential(1.0 / settings.pushes_rate_hz)
            while t < duration:
                times.append(t)
                jumps.append(rng.uniform(-1.0, 1.0, 4) * scale)
                t += rng.exponential(1.0 / settings.pushes_rate_hz)
        self.push_times = np.array(times, float)
        self.push_jumps = np.array(jumps, float).reshape(-1, 4)
        self._next_push = 0
        self.applied: list[tuple[float, list]] = []  # (tick time, jump [x, y, theta deg, p_y])

    def push(self, t: float, x: np.ndarray) -> tuple[np.ndarray, list[str]]:
        """Apply the pushes that arrived by time t (each acts at the first tick at or after it)."""
        events = []
        while self._next_push < len(self.push_times) and self.push_times[self._next_push] <= t + 1e-12:
            d = self.push_jumps[self._next_push]
            x = x + d
            shown = [float(d[0]), float(d[1]), math.degrees(d[2]), float(d[3])]
            self.applied.append((t, shown))
            events.append(f"push [{', '.join(f'{v:+.4g}' for v in shown)}] at t = {t:.2f} s")
            self._next_push += 1
        return x, events

    def measure(self, x: np.ndarray) -> np.ndarray:
        if not self._noisy:
            return x
        return x + self._noise_std * self._noise_rng.standard_normal(4)

    def actuate(self, u: np.ndarray) -> np.ndarray:
        if not self._fifo:
            return u
        self._fifo.append(np.array(u, float))
        return self._fifo.popleft()

    def report(self) -> dict:
        return {**self.settings.to_dict(), "pushes_applied": len(self.applied),
                "pushes": [{"t": round(t, 4), "jump": [round(v, 6) for v in d]} for t, d in self.applied]}
