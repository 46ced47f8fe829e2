"""Tracking a time-indexed nominal that the slider may fall behind or run ahead of.

A perturbation costs time: after it, the nominal's clock and the slider disagree.  A
controller fed the nominal at the wall-clock time chases a point that ran away (or
waits for one behind it).  Here the nominal window of each tick starts at the
nominal's own time ``tau`` whose state is nearest the measured one (position, plus a
small heading term that separates the passes of a path that comes back near itself),
searched forward only, from the previous ``tau`` over a bounded look-ahead: tau never
moves backwards, and it moves forward as far as the slider did.  The window's states
are the plan's exact flow at tau + n h, so the nominal stays dynamically consistent at
fractional times.
"""
from __future__ import annotations

import math

import numpy as np

from .planner import Plan


class PathTracker:
    """The nominal window of each tick along a Plan.

    look_ahead_s: how far ahead of the previous tau the nearest point is searched, s.
    heading_weight: metres per radian of heading difference in the nearest-point metric.
    """

    def __init__(self, plan: Plan, look_ahead_s: float = 1.5, heading_weight: float = 0.02):
        self.plan = plan
        self.tau = 0.0
        self.look_ahead_s = look_ahead_s
        self.heading_weight = heading_weight

    @property
    def at_end(self) -> bool:
        """The nominal has come to rest (its last goal)."""
        return self.tau >= self.plan.t_end - 1e-9

    def project(self, x: np.ndarray) -> float:
        """Advance tau to the nominal time nearest x (never backwards); returns it."""
        p, h = self.plan, self.plan.h
        n = max(int(math.ceil(self.look_ahead_s / h)), 1)
        taus = np.minimum(self.tau + h * np.arange(n + 1), p.t_end)
        S = p.state_at(taus)
        d2 = self._dist2(S, x)
        j = int(np.argmin(d2))
        best_tau, best = taus[j], d2[j]
        # refine between the neighbouring samples (positions are nearly linear over h)
        for a, b in ((j - 1, j), (j, j + 1)):
            if a < 0 or b > n or taus[b] <= taus[a]:
                continue
            seg = S[:2, b] - S[:2, a]
            L2 = float(seg @ seg)
            if L2 <= 0:
                continue
            f = float(np.clip((x[:2] - S[:2, a]) @ seg / L2, 0.0, 1.0))
            tau = taus[a] + f * (taus[b] - taus[a])
            d = self._dist2(p.state_at([tau]), x)[0]
            if d < best:
                best_tau, best = tau, d
        self.tau = max(self.tau, float(best_tau))
        return self.tau

    def _dist2(self, S: np.ndarray, x: np.ndarray) -> np.ndarray:
        dth = np.angle(np.exp(1j * (S[2] - x[2])))
        return (S[0] - x[0]) ** 2 + (S[1] - x[1]) ** 2 + (self.heading_weight * dth) ** 2

    def window(self, N: int, h: float) -> tuple[np.ndarray, np.ndarray]:
        """Nominal states (4, N+1) and inputs (2, N) from the current tau, one step of h apart."""
        return self.plan.window(self.tau, N, h)

    def deviation(self, x: np.ndarray) -> tuple[float, float]:
        """(position error m, heading error rad) of x from the nominal at tau."""
        s = self.plan.state_at([self.tau])[:, 0]
        return float(math.hypot(x[0] - s[0], x[1] - s[1])), float(abs(np.angle(np.exp(1j * (x[2] - s[2])))))
