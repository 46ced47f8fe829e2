"""Validated physical settings of a slider and its contact (the paper's Table 1).

Only settings live here.  The one derived quantity that is geometry rather than
dynamics, c = m_max / f_max, is computed from the exact integral of |r| over the
rectangular footprint under uniform pressure (the dynamics themselves live in
``model.py``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

import numpy as np

__all__ = ["SliderParams", "MPCSettings", "SOLVERS", "check_vector", "mean_radius_rectangle", "check_positive", "check_finite"]


def check_finite(name: str, value) -> float:
    """Return ``value`` as a float, or raise ValueError naming ``name``."""
    if isinstance(value, (bool, str, bytes)) or value is None:
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def check_vector(name: str, value, n: int) -> np.ndarray:
    """``value`` as a finite float array of n entries, or ValueError naming ``name``."""
    try:
        arr = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be {n} numbers, got {value!r}") from None
    if arr.shape != (n,):
        raise ValueError(f"{name} must have {n} entries, got shape {np.shape(value)}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr.tolist()}")
    return arr


def check_positive(name: str, value) -> float:
    v = check_finite(name, value)
    if v <= 0.0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    return v


def settings_from_dict(cls, d: dict | None, where: str):
    """Build the settings dataclass ``cls`` from a config section; unknown keys and invalid
    values give a ValueError naming the section and the field."""
    d = dict(d or {})
    known = {f.name for f in fields(cls)}
    unknown = sorted(set(d) - known)
    if unknown:
        raise ValueError(f"[{where}] unknown key(s) {unknown}; known: {sorted(known)}")
    try:
        return cls(**d)
    except ValueError as e:
        raise ValueError(f"{where}.{e}") from None
    except TypeError as e:  # e.g. a value of the wrong kind reaching a comparison
        raise ValueError(f"[{where}] {e}") from None


def settings_to_dict(obj) -> dict:
    """A settings dataclass as plain values (tuples as lists), for JSON and --print-config."""
    return {f.name: (list(v) if isinstance(v := getattr(obj, f.name), tuple) else v) for f in fields(obj)}


def mean_radius_rectangle(a: float, b: float) -> float:
    """Mean distance |r| from the centre over an a x b rectangle (uniform pressure).

    Closed form of (1/ab) * integral of sqrt(x^2 + y^2) over [-a/2, a/2] x [-b/2, b/2]:
    for one quadrant of half-sides A, B with diagonal d,
    int_0^A int_0^B |r| = (2 A B d + A^3 ln((B + d)/A) + B^3 ln((A + d)/B)) / 6.
    """
    A, B = 0.5 * a, 0.5 * b
    d = math.hypot(A, B)
    quadrant = (2.0 * A * B * d + A**3 * math.log((B + d) / A) + B**3 * math.log((A + d) / B)) / 6.0
    return quadrant / (A * B)


@dataclass(frozen=True)
class SliderParams:
    """Slider and friction parameters.  Defaults: Table 1 of Hogan & Rodriguez (2016).

    mu_p: pusher-slider friction, mu_g: slider-table friction, m: mass [kg],
    a: length along the pushing direction [m] (the pushed face is at p_x = -a/2),
    b: width of the pushed face [m], g: gravity [m/s^2],
    c_override: use this c [m] instead of the one computed from the footprint
    (e.g. a non-uniform pressure distribution).
    """

    mu_p: float = 0.3
    mu_g: float = 0.35
    m: float = 1.05
    a: float = 0.09
    b: float = 0.09
    g: float = 9.81
    c_override: float | None = field(default=None)

    def __post_init__(self):
        for f in fields(self):
            if f.name == "c_override":
                continue
            object.__setattr__(self, f.name, check_positive(f.name, getattr(self, f.name)))
        if self.c_override is not None:
            object.__setattr__(self, "c_override", check_positive("c", self.c_override))

    # Derived quantities -------------------------------------------------------
    @property
    def f_max(self) -> float:
        """Maximum friction force of the table on the slider [N]."""
        return self.mu_g * self.m * self.g

    @property
    def m_max(self) -> float:
        """Maximum friction moment [N m]; consistent with c when c is overridden."""
        return self.f_max * self.c

    @property
    def c(self) -> float:
        """Limit-surface length c = m_max / f_max [m]."""
        if self.c_override is not None:
            return self.c_override
        return mean_radius_rectangle(self.a, self.b)

    @property
    def p_x(self) -> float:
        """Normal coordinate of the pushed face in the body frame [m]."""
        return -0.5 * self.a

    def vector(self) -> np.ndarray:
        """The slider input of the generated functions: [c, mu_p, a]."""
        return np.array([self.c, self.mu_p, self.a], dtype=float)

    def with_(self, **changes) -> "SliderParams":
        if "c" in changes:
            changes["c_override"] = changes.pop("c")
        return replace(self, **changes)

    @classmethod
    def from_dict(cls, d: dict, where: str = "slider") -> "SliderParams":
        known = {"mu_p", "mu_g", "m", "a", "b", "g", "c"}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ValueError(f"{where}: unknown key(s) {unknown}; known keys are {sorted(known)}")
        kw = dict(d)
        if "c" in kw:
            kw["c_override"] = kw.pop("c")
        try:
            return cls(**kw)
        except ValueError as e:
            raise ValueError(f"{where}.{e}") from None

    def to_dict(self) -> dict:
        d = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "c_override"}
        d["c"] = self.c
        d["c_overridden"] = self.c_override is not None
        return d


SOLVERS = ("osqp", "clarabel")
# "units": the QP in characteristic units (qp.QPUnits), OSQP's own scaling off;
# "ruiz": SI units and OSQP's Ruiz equilibration (OSQP's default, redone on every update).
OSQP_SCALINGS = ("units", "ruiz")


def _diag(name: str, values, n: int) -> tuple[float, ...]:
    try:
        vals = tuple(float(v) for v in values)
    except TypeError:
        raise ValueError(f"{name} must be a list of {n} diagonal weights, got {values!r}") from None
    if len(vals) != n:
        raise ValueError(f"{name} must have {n} diagonal weights, got {len(vals)}: {list(vals)}")
    for i, v in enumerate(vals):
        if not math.isfinite(v) or v < 0:
            raise ValueError(f"{name}[{i}] must be finite and >= 0, got {v!r}")
    return vals


@dataclass(frozen=True)
class MPCSettings:
    """Settings of the Family-of-Modes MPC.  Defaults: the paper's Results section plus
    what the authors' code added (v_n >= v_n_min, |p_y| <= p_y_max, epsilon).

    Q, Q_N, R are the diagonals of the weights of the cost
    J = x_N' Q_N x_N + sum_{n=0}^{N-1} (x_{n+1}' Q x_{n+1} + u_n' R u_n) on perturbations.
    Bounds apply to the total input u = u* + u_bar: v_n_min <= v_n <= v_n_max,
    |v_t| <= v_t_max, and to the predicted contact |p_y| <= p_y_max.
    """

    N: int = 35
    h: float = 0.03
    Q: tuple = (10.0, 30.0, 1.0, 0.0)
    Q_N: tuple = (200.0, 600.0, 20.0, 0.0)
    R: tuple = (0.5, 0.5)
    v_n_min: float = 0.0
    v_n_max: float = 0.1
    v_t_max: float = 0.1
    p_y_max: float = 0.0225
    epsilon: float = 0.005
    solver: str = "osqp"
    osqp_eps: float = 1e-5
    osqp_polish: bool = True
    osqp_scaling: str = "units"

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        if isinstance(self.N, bool) or not isinstance(self.N, (int, np.integer)) or self.N < 1:
            raise ValueError(f"N (horizon) must be an integer >= 1, got {self.N!r}")
        set_("N", int(self.N))
        set_("h", check_positive("h", self.h))
        set_("Q", _diag("Q", self.Q, 4))
        set_("Q_N", _diag("Q_N", self.Q_N, 4))
        set_("R", _diag("R", self.R, 2))
        set_("v_n_min", check_finite("v_n_min", self.v_n_min))
        if self.v_n_min < 0:
            raise ValueError(f"v_n_min must be >= 0 (the model cannot pull), got {self.v_n_min!r}")
        set_("v_n_max", check_positive("v_n_max", self.v_n_max))
        if self.v_n_min > self.v_n_max:
            raise ValueError(f"v_n_min ({self.v_n_min}) must not exceed v_n_max ({self.v_n_max})")
        set_("v_t_max", check_positive("v_t_max", self.v_t_max))
        set_("p_y_max", check_positive("p_y_max", self.p_y_max))
        set_("epsilon", check_finite("epsilon", self.epsilon))
        if self.epsilon < 0:
            raise ValueError(f"epsilon must be >= 0, got {self.epsilon!r}")
        set_("osqp_eps", check_positive("osqp_eps", self.osqp_eps))
        if not isinstance(self.osqp_polish, (bool, np.bool_)):
            raise ValueError(f"osqp_polish must be true or false, got {self.osqp_polish!r}")
        if self.osqp_scaling not in OSQP_SCALINGS:
            raise ValueError(f"osqp_scaling must be one of {list(OSQP_SCALINGS)}, got {self.osqp_scaling!r}")
        if self.solver not in SOLVERS:
            raise ValueError(f"solver must be one of {list(SOLVERS)}, got {self.solver!r}")

    def with_(self, **changes) -> "MPCSettings":
        return replace(self, **changes)

    @property
    def u_lower(self) -> np.ndarray:
        return np.array([self.v_n_min, -self.v_t_max])

    @property
    def u_upper(self) -> np.ndarray:
        return np.array([self.v_n_max, self.v_t_max])

    def to_dict(self) -> dict:
        return settings_to_dict(self)
