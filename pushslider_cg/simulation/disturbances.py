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

import numpy as np

from ..dynamics.params import check_finite, settings_from_dict, settings_to_dict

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


def _int(name: str, v, lo: int) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
        raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
    return int(v)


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

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        set_("noise_std", _nonneg_vector("noise_std", self.noise_std))
        set_("delay_ticks", _int("delay_ticks", self.delay_ticks, 0))
        rate = check_finite("pushes_rate_hz", self.pushes_rate_hz)
        if rate < 0:
            raise ValueError(f"pushes_rate_hz must be >= 0, got {self.pushes_rate_hz!r}")
        set_("pushes_rate_hz", rate)
        set_("push_max", _nonneg_vector("push_max", self.push_max))
        if rate > 0 and not any(self.push_max):
            raise ValueError(f"push_max must not be all zero when pushes_rate_hz > 0, got {list(self.push_max)}")
        set_("seed", _int("seed", self.seed, 0))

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


class Disturbance:
    """The disturbance process of one run: deterministic given the settings' seed.

    The closed loop calls, each tick, ``push(t, x)`` (true state -> true state, plus the
    pushes applied), ``measure(x)`` (true state -> what the controller sees) and
    ``actuate(u)`` (commanded input -> the input the plant gets now).
    """

    def __init__(self, settings: DisturbanceSettings, h: float, duration: float):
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
