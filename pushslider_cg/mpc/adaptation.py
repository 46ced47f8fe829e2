"""Online estimation of the limit surface's c (and, optionally, mu_p), and a controller that uses it.

Nobody knows c of their object in advance, and real tables do not press uniformly: a box on
its four corners turns about 25 % slower than the ellipsoid with the uniform-pressure c
predicts.  With c wrong, the FOM's linearisation is wrong, and a turn of the plan becomes a
steady offset that no tolerance of millimetres absorbs.  c is observable from what the
controller already sees: the measured state one period after an input.

``CEstimator`` is recursive least squares on (log c, log mu_p).  Each period it predicts the
slider's motion over h with the model's own hybrid dynamics (the compiled ``pscg_hybrid``, one
RK4 step) at the current estimate and at nearby values, and updates the estimate from the
difference between the measured and the predicted motion (body-frame lateral displacement,
heading change on the circle, the contact's drift along the face; in the QP's characteristic
units).  The sensitivity to c is zero for a straight central push, so a straight push teaches
nothing and changes nothing; a turn, or an off-centre contact, does.  Samples that no model
explains (a push or a scripted perturbation: a residual over ``outlier`` units) are skipped, and
so are the first ``warmup`` periods (the start of a push is a dynamic transient).  A prior on the
model's values keeps the estimate there until the data say otherwise; ``forgetting`` lets it
follow a change; bounds keep it within ratios of the model's values.

mu_p is off by default (``estimate_mu_p``): it is informed only by samples that slide, and on
MuJoCo's corner-supported box the micro-slip of a sticking contact read as sliding drove it to
0.16-0.24 where the probes identify 0.30 (``python -m pushslider_cg.identify``), which narrowed
the cone and lengthened every replan.

``AdaptiveController(inner, settings)`` wraps a ``FOMController`` (anything with
``set_model(slider)`` and ``control``): before each tick it feeds the estimator the last
measured state, the input it applied and the new measured state, and sets the inner
controller's model to the estimate, so the MPC's linearisation adapts every tick.
``model_now()`` is the model to plan with: the estimate once its standard deviation is below
``plan_std``, else the configured model; the goal scenarios replan with it when the plan's turns
leave the adapted model's motion cone (``scenarios.MAX_CONE_USE``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from ..dynamics import native
from ..dynamics.model import NU, NX
from ..dynamics.params import SliderParams, check_positive, settings_from_dict, settings_to_dict
from ..dynamics.ranges import Range
from .disturbance import PushErrorObserver
from .qp import ANGLE_UNIT, LENGTH_UNIT

# residual units: the QP's characteristic units for lateral motion and heading
_LENGTH, _ANGLE = LENGTH_UNIT, ANGLE_UNIT


@dataclass(frozen=True)
class AdaptSettings:
    """The ``[adapt]`` section: online estimation of the model's c (and mu_p).

    estimate_c: estimate c online (default true); estimate_mu_p: mu_p too (default false: see the
    module docstring); prior_std, mu_p_prior_std: the prior's standard deviations on log c and
    log mu_p (0.3: about +-30 %); noise_std: the residual's standard deviation per period in
    characteristic units (0.03: 0.3 mm, 3 mrad); forgetting: RLS forgetting factor per period
    (1: never forget); c_min_ratio, c_max_ratio, mu_p_min_ratio, mu_p_max_ratio: bounds of the
    estimates relative to the model's values; outlier: a residual above this many units is not a
    sample (a push); slide_min [m]: mu_p learns only from periods whose contact drifts more;
    warmup: periods skipped at the start; plan_std: the relative uncertainty below which planning
    uses the estimate; estimate_rate: estimate the model's error per push and predict with it
    (``disturbance.PushErrorObserver``: integral action, default true); rate_window [periods]: a
    sample of it sums this many consecutive periods (sensor noise telescopes); rate_delay_ticks
    [ticks]: the actuation delay it tolerates (a period is a sample only when the input was steady
    over this many periods before it; with one period per sample and no such rule, 0.3 mm /
    0.3 deg of sensor noise and one tick of delay were learnt as an error and a line sweep's runs
    ended up to 11 mm and 66 deg off); rate_time_s [s]: that estimate's time constant
    (its least squares' memory, 0.5 s: 17 periods for its three entries per row, so that
    MuJoCo's contact jitter averages out; at 0.3 s the circle on MuJoCo's uniform box was 1.00 mm
    RMS instead of 0.71, the model's plant at c = 0.047 m without the estimate of c 0.95 instead
    of 1.65).
    """

    estimate_c: bool = True
    estimate_mu_p: bool = False
    prior_std: float = 0.3
    mu_p_prior_std: float = 0.3
    noise_std: float = 0.03
    forgetting: float = 0.998
    c_min_ratio: float = 0.5
    c_max_ratio: float = 3.0
    mu_p_min_ratio: float = 0.3
    mu_p_max_ratio: float = 2.0
    outlier: float = 0.5
    slide_min: float = 2e-4
    warmup: int = 5
    plan_std: float = 0.05
    estimate_rate: bool = True
    rate_time_s: float = 0.5
    rate_window: int = 5
    rate_delay_ticks: int = 2

    # The estimator divides by the standard deviations and takes logs of the ratios: none may be
    # so small that 1 / std^2 overflows (a prior of 1e-4 already pins the estimate), none so large
    # that the estimate is unbounded; the ratio bounds bracket 1 (the model's own value) within a
    # factor of 100 either way.
    RANGES: ClassVar[dict] = {
        "prior_std": Range(1e-4, 10.0), "mu_p_prior_std": Range(1e-4, 10.0), "noise_std": Range(1e-6, 10.0),
        "forgetting": Range(0.5, 1.0), "c_min_ratio": Range(0.01, 1.0), "c_max_ratio": Range(1.0, 100.0),
        "mu_p_min_ratio": Range(0.01, 1.0), "mu_p_max_ratio": Range(1.0, 100.0), "outlier": Range(1e-6, 1e3),
        "slide_min": Range(1e-9, 0.1, "m"), "warmup": Range(0, 1_000_000, "periods", integer=True),
        "plan_std": Range(1e-6, 10.0), "rate_time_s": Range(1e-3, 1e3, "s"),
        "rate_window": Range(1, 1000, "periods", integer=True), "rate_delay_ticks": Range(0, 1000, "ticks", integer=True),
    }

    def __post_init__(self):
        for k in ("estimate_c", "estimate_mu_p", "estimate_rate"):
            if not isinstance(getattr(self, k), bool):
                raise ValueError(f"{k} must be true or false, got {getattr(self, k)!r}")
        ratios = ("c_min_ratio", "c_max_ratio", "mu_p_min_ratio", "mu_p_max_ratio")
        for k in ratios:
            object.__setattr__(self, k, check_positive(k, getattr(self, k)))
        for k in ("c", "mu_p"):  # the bounds bracket the model's own value (their ranges too)
            lo, hi = getattr(self, f"{k}_min_ratio"), getattr(self, f"{k}_max_ratio")
            if not lo <= 1.0 <= hi:
                raise ValueError(f"{k}_min_ratio <= 1 <= {k}_max_ratio must hold, got {lo}, {hi}")
        for k, r in self.RANGES.items():
            object.__setattr__(self, k, r.check(k, getattr(self, k)))

    @property
    def active(self) -> bool:
        return self.estimate_c or self.estimate_mu_p or self.estimate_rate

    @classmethod
    def from_dict(cls, d: dict | None, where: str = "adapt") -> "AdaptSettings":
        return settings_from_dict(cls, d, where)

    def to_dict(self) -> dict:
        return settings_to_dict(self)


def _rk4_map(f, h: float, substeps: int, n: int):
    """One period of RK4 on the compiled hybrid dynamics ``f``, for n slider vectors at once:
    (X0 (4, n) the same state in every column, u (2,), P (3, n)) -> X1 (4, n)."""
    import casadi as ca

    X, u, P = ca.MX.sym("X", 4, n), ca.MX.sym("u", 2), ca.MX.sym("P", 3, n)
    fm = f.map(n)
    U = ca.repmat(u, 1, n)
    dt = h / substeps
    x = X
    for _ in range(substeps):
        k1 = fm(x, U, P)[0]
        k2 = fm(x + 0.5 * dt * k1, U, P)[0]
        k3 = fm(x + 0.5 * dt * k2, U, P)[0]
        k4 = fm(x + dt * k3, U, P)[0]
        x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return ca.Function("pscg_rk4_period", [X, u, P], [x])


class CEstimator:
    """Recursive least squares on (log c, log mu_p) from one-period motions (the module docstring).

    c shapes the turn (lateral motion and heading change); mu_p only where the contact slides (the
    contact's drift along the face), so it moves only on samples that slide or that the model
    predicts near the cone's edge.  ``c``, ``mu_p``: the estimates; ``model``: the configured
    slider with them.
    """

    def __init__(self, slider: SliderParams, h: float, settings: AdaptSettings | None = None,
                 substeps: int = 1, model: native.NativeModel | None = None):
        self.slider, self.h = slider, check_positive("h", h)
        self.settings = s = settings or AdaptSettings()
        self.c0, self.mu_p0 = slider.c, slider.mu_p
        # a frictionless contact (mu_p = 0) has no log mu_p: it stays 0, and only c is estimated
        self.frictionless = self.mu_p0 == 0.0
        if self.frictionless and s.estimate_mu_p:
            raise ValueError("adapt.estimate_mu_p = true needs mu_p > 0 in the model (0: a frictionless contact, "
                             "whose mu_p no push can raise): set adapt.estimate_mu_p = false")
        self.theta0 = np.array([math.log(self.c0), 0.0 if self.frictionless else math.log(self.mu_p0)])
        self.theta = self.theta0.copy()
        self.active = np.array([s.estimate_c, s.estimate_mu_p])
        self.prior = np.diag([1.0 / s.prior_std ** 2, 1.0 / s.mu_p_prior_std ** 2])
        self.info = self.prior.copy()  # information on theta (inverse covariance)
        self._lo = self.theta0 + np.log([s.c_min_ratio, s.mu_p_min_ratio])
        self._hi = self.theta0 + np.log([s.c_max_ratio, s.mu_p_max_ratio])
        self._f = (model or native.load()).buffered("pscg_hybrid")
        self._params = slider.vector()  # [c, mu_p, a]
        self.substeps = substeps
        self._rk4 = native.Buffered(_rk4_map((model or native.load()).fn["pscg_hybrid"], h, substeps, 3))
        self.samples = 0
        self.skipped = 0
        self.warmup_left = s.warmup

    @property
    def c(self) -> float:
        return math.exp(self.theta[0])

    @property
    def mu_p(self) -> float:
        return 0.0 if self.frictionless else math.exp(self.theta[1])

    @property
    def model(self) -> SliderParams:
        return self.slider.with_(c=self.c, mu_p=self.mu_p)

    @property
    def std(self) -> np.ndarray:
        """Posterior standard deviations of (log c, log mu_p): ~ the relative uncertainty."""
        return np.sqrt(np.diag(np.linalg.inv(self.info)))

    @property
    def confident(self) -> bool:
        """Every estimated parameter known to ``plan_std`` (relative) or better; False when none is
        estimated (``[adapt]`` on for the rate estimate alone: there is no estimate to plan with)."""
        return bool(self.active.any() and np.all(self.std[self.active] < self.settings.plan_std))

    def _xdot(self, x, u, c, mu_p):
        f = self._f
        f.args[0][:] = x
        f.args[1][:] = u
        self._params[0], self._params[1] = c, mu_p
        f.args[2][:] = self._params
        f()
        return f.res[0].copy()

    def predict(self, x, u, c, mu_p=None) -> np.ndarray:
        """x after one period h with u held, by the model's hybrid dynamics at (c, mu_p) (RK4)."""
        mu_p = self.mu_p if mu_p is None else mu_p
        dt = self.h / self.substeps
        x = np.array(x, float)
        for _ in range(self.substeps):
            k1 = self._xdot(x, u, c, mu_p)
            k2 = self._xdot(x + 0.5 * dt * k1, u, c, mu_p)
            k3 = self._xdot(x + 0.5 * dt * k2, u, c, mu_p)
            k4 = self._xdot(x + dt * k3, u, c, mu_p)
            x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        return x

    @staticmethod
    def _features(x0, x1) -> np.ndarray:
        """The motion the model's parameters shape: lateral displacement in the starting body frame,
        heading change (on the circle), the contact's drift along the face."""
        th = x0[2]
        d = x1[:2] - x0[:2]
        lateral = -math.sin(th) * d[0] + math.cos(th) * d[1]
        dtheta = math.remainder(x1[2] - x0[2], 2.0 * math.pi)
        return np.array([lateral / _LENGTH, dtheta / _ANGLE, (x1[3] - x0[3]) / _LENGTH])

    def update(self, x_prev, u_prev, x_now) -> float:
        """One period's sample (measured state, applied input, measured state one period later);
        the estimate of c after it (``mu_p`` is updated too)."""
        s = self.settings
        x_prev, u_prev, x_now = (np.asarray(v, float) for v in (x_prev, u_prev, x_now))
        if u_prev.shape != (NU,) or x_prev.shape != (NX,) or x_now.shape != (NX,) or u_prev[0] <= 0.0:
            self.skipped += 1  # no push, no information (and separation is free of c and mu_p)
            return self.c
        if abs(u_prev[1]) < 1e-6 * u_prev[0] and abs(x_prev[3]) < 1e-6 and abs(x_now[3]) < 1e-6:
            return self.c  # a straight push at the centre: the motion does not depend on c or mu_p
        if self.warmup_left > 0:  # the start of a push: a dynamic transient the quasi-static model lacks
            self.warmup_left -= 1
            self.skipped += 1
            return self.c
        c, mu = self.c, self.mu_p
        step = 1e-3
        # one call: the period at (c, mu_p), (c (1 + step), mu_p) and (c, mu_p (1 + step))
        rk = self._rk4
        rk.args[0][:] = np.tile(x_prev, 3)
        rk.args[1][:] = u_prev
        P = rk.arg_mat[2]
        P[:, :] = self._params[:, None]
        P[0, :], P[1, :] = c, mu
        P[0, 1] *= 1 + step
        P[1, 2] *= 1 + step
        X1 = rk()[0]
        meas = self._features(x_prev, x_now)
        pred = self._features(x_prev, X1[:, 0])
        r = meas - pred
        if not np.all(np.isfinite(r)) or np.abs(r).max() > s.outlier:
            self.skipped += 1
            return c
        sens = np.zeros((3, 2))  # d features / d (log c, log mu_p)
        if self.active[0]:
            sens[:, 0] = (self._features(x_prev, X1[:, 1]) - pred) / step
        # mu_p only from samples that slide in the plant or the model (the contact's drift over the
        # period above slide_min): a physics engine's micro-slip under a sticking contact is not the
        # Coulomb cone's edge, and read as one it would shrink mu_p
        if self.active[1] and max(abs(meas[2]), abs(pred[2])) * _LENGTH > s.slide_min:
            sens[:, 1] = (self._features(x_prev, X1[:, 2]) - pred) / step
        w = 1.0 / s.noise_std ** 2
        # forgetting pulls the information back towards the prior's, never below it, and the
        # estimate towards the prior's mean in proportion to what it removed
        self.info = self.prior + s.forgetting * (self.info - self.prior) + w * sens.T @ sens
        pull = (1.0 - s.forgetting) * self.prior @ (self.theta0 - self.theta)
        self.theta = self.theta + np.linalg.solve(self.info, w * sens.T @ r + pull) * self.active
        self.theta = np.minimum(np.maximum(self.theta, self._lo), self._hi)
        self.samples += 1
        return self.c


class AdaptiveController:
    """A controller whose model's c follows ``CEstimator`` (the module docstring)."""

    def __init__(self, inner, settings: AdaptSettings | None = None, model: native.NativeModel | None = None):
        self.inner = inner
        self.adapt = settings or AdaptSettings()
        self.settings = inner.settings
        self.slider = inner.slider  # the configured model: the planner plans with it
        self.estimator = est = CEstimator(inner.slider, inner.settings.h, self.adapt, model=model)
        self.observer = None
        if self.adapt.estimate_rate:
            self.observer = PushErrorObserver(lambda x, u: est.predict(x, u, est.c), inner.settings.h,
                                              0.5 * inner.slider.b, self.adapt.rate_time_s, self.adapt.warmup,
                                              self.adapt.outlier, self.adapt.noise_std, slip_max=self.adapt.slide_min,
                                              window=self.adapt.rate_window, delay_ticks=self.adapt.rate_delay_ticks)
        self._last: tuple | None = None
        self._pending: tuple | None = None  # the last period, not learnt yet
        self.c_history: list = []
        self.mu_p_history: list = []

    def __getattr__(self, name):  # fallbacks, families, ... of the inner controller
        return getattr(self.__dict__["inner"], name)

    def reset(self) -> None:
        """No last sample (a new contact: the next tick's state is not one period after it). The
        estimate of c stays (the same object); the model's error per push starts again at zero: it
        was learnt at another contact point and push (a face-switching run on MuJoCo lost the
        contact on 8 of 36 runs pushing on with the last push's error)."""
        self._last = self._pending = None
        if self.observer is not None:
            self.observer.reset()
            self.inner.set_disturbance(self.observer.D)

    def model_now(self) -> SliderParams:
        """The model to plan with now: the estimate once it is known to ``plan_std``, else the configured
        model (a plan made on a guess of the first few samples would lock the guess in)."""
        return self.estimator.model if self.estimator.confident else self.slider

    def control(self, x0, Xs, Us):
        """The input for the measured state x0, with the estimates learnt from every period before
        the last one; the last period (the one that ended at x0) is learnt by ``learn``, after the
        input is out (the caller's idle time; acados' real-time iteration splits its tick the same
        way), or here before the next solve if the caller does not."""
        self.learn()
        res = self.inner.control(x0, Xs, Us)
        x0 = np.array(x0, float)
        if self._last is not None:
            self._pending = (self._last[0], self._last[1], x0)
        self._last = (x0, np.array(res.u, float))
        self.c_history.append(self.estimator.c)
        self.mu_p_history.append(self.estimator.mu_p)
        return res

    def learn(self) -> None:
        """Learn from the last period (its measured start, its input, its measured end), for the
        next tick's input; nothing when there is nothing new.  Off the latency path: call it after
        the input is sent."""
        if self._pending is None:
            return
        x_prev, u_prev, x_now = self._pending
        self._pending = None
        est = self.estimator
        obs = self.observer
        if obs is not None:  # with the c the MPC used over that period
            before = obs.samples
            D = obs.update(x_prev, u_prev, x_now)
            if obs.samples != before:  # D changes only with a sample
                self.inner.set_disturbance(D)
        if not est.active.any():  # the rate estimate alone: no RK4 of c's sensitivities each period
            return
        est.update(x_prev, u_prev, x_now)
        m = self.inner.slider
        # a change below 1e-4 (relative) moves no input measurably: the linearisation is not redone
        if abs(est.c / m.c - 1.0) > 1e-4 or abs(est.mu_p - m.mu_p) > 1e-4 * m.mu_p:
            self.inner.set_model(est.model)

    def report(self) -> dict:
        """For the summary: the model's c, the final estimate, and the samples used."""
        return {"c_model_m": self.estimator.c0, "c_final_m": self.estimator.c,
                "c_min_m": min(self.c_history, default=self.estimator.c0),
                "c_max_m": max(self.c_history, default=self.estimator.c0),
                "mu_p_model": self.estimator.mu_p0, "mu_p_final": self.estimator.mu_p,
                "mu_p_min": min(self.mu_p_history, default=self.estimator.mu_p0),
                "mu_p_max": max(self.mu_p_history, default=self.estimator.mu_p0),
                "samples": self.estimator.samples, "skipped": self.estimator.skipped,
                "estimate_c": self.adapt.estimate_c,
                "push_error_final": None if self.observer is None else self.observer.D.tolist(),
                "push_error_samples": 0 if self.observer is None else self.observer.samples}
