"""Validated physical settings of a slider and its contact (the paper's Table 1).

Only settings live here.  The one derived quantity that is geometry rather than
dynamics, c = m_max / f_max, is computed from the exact integral of |r| over the
rectangular footprint under uniform pressure (the dynamics themselves live in
``model.py``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import ClassVar

import numpy as np

from ..user_input import check_finite, check_known, did_you_mean  # check_finite: exported here too
from .ranges import Range, check_entries
from . import geometry

__all__ = ["SliderParams", "MPCSettings", "SOLVERS", "SLIDER_KEYS", "check_vector", "check_numbers", "mean_radius_rectangle", "check_positive", "check_non_negative", "check_finite"]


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


def check_numbers(name: str, value, n: int) -> tuple:
    """``value`` as a tuple of n finite floats (a settings vector), or ValueError naming ``name``;
    a string is refused whole, never read one character at a time."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__"):
        raise ValueError(f"{name} must be a list of {n} numbers, got {value!r}")
    vals = tuple(check_finite(f"{name}[{i}]", e) for i, e in enumerate(value))
    if len(vals) != n:
        raise ValueError(f"{name} must have {n} entries, got {len(vals)}: {list(value)!r}")
    return vals


def check_positive(name: str, value) -> float:
    v = check_finite(name, value)
    if v <= 0.0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    return v


def check_non_negative(name: str, value, zero_means: str = "") -> float:
    v = check_finite(name, value)
    if v < 0.0:
        raise ValueError(f"{name} must be >= 0{zero_means}, got {value!r}")
    return v


# mu_p = 0 is a frictionless contact: the motion cone collapses to the line of the normal force,
# the contact slides whenever the pusher moves along the face otherwise (model.py, exact there)
FRICTIONLESS = " (0: a frictionless contact)"


def settings_from_dict(cls, d: dict | None, where: str):
    """Build the settings dataclass ``cls`` from a config section; unknown keys and invalid
    values give a ValueError naming the section and the field."""
    d = dict(d or {})
    check_known(where, d, [f.name for f in fields(cls)])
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


SLIDER_KEYS = ("mu_p", "mu_g", "m", "a", "b", "g", "c", "shape", "vertices", "scale")  # the [plant] / [model] keys


@dataclass(frozen=True, init=False)
class SliderParams:
    """Slider and friction parameters (SI units).  Defaults: Table 1 of Hogan & Rodriguez (2016).

    ``SliderParams(mu_p=0.3, mu_g=0.35, m=1.05, a=0.09, b=0.09, g=9.81, c=None)``, the
    keys of the ``[plant]`` / ``[model]`` TOML sections:

    * mu_p: pusher-slider friction coefficient [-], >= 0 (0: frictionless, the motion cone
      collapses to the normal force's line and sticking needs v_t = gamma v_n exactly);
    * mu_g: slider-table friction coefficient [-];
    * m: mass [kg];
    * a: length along the pushing direction [m] (the pushed face is at p_x = -a/2);
    * b: width of the pushed face [m] (the contact must keep |p_y| <= b/2);
    * g: gravity [m/s^2];
    * c: the limit-surface length c = m_max / f_max [m]; None (default) computes it from
      the footprint under uniform pressure (the rectangle: ``mean_radius_rectangle``; other
      shapes: ``geometry``); a number overrides it (e.g. a non-uniform pressure distribution);
    * shape: "rectangle" (default, a x b), "triangle" (equilateral, side a), "hexagon"
      (regular, flat-to-flat width a), "T" (the Push-T, unit ``scale``) or "polygon";
    * vertices: the polygon's [[x, y], ...] [m] (any simple polygon; alone it implies
      shape = "polygon"); stored as a tuple of (x, y) tuples;
    * scale: the T's unit [m] (a 4 x 1 bar on a 1 x 3 stem).

    ``dynamics.geometry.shape_of(params)`` is the shape: its centre of friction, c and faces.
    For a shape other than the rectangle, ``vector()`` and ``p_x`` describe its face 0 (the
    push along the body's +x); b keeps bounding |p_y| as set.

    ``c_override=`` is the former name of ``c=`` and still accepted; the attribute
    ``c_override`` is the override (None when c is computed), the property ``c`` the value
    in force.  Every value is checked: ValueError naming the field on a non-positive (mu_p: negative),
    non-finite or non-numeric one.  Frozen (hashable): change with ``with_(mu_p=0.2)``.
    """

    mu_p: float = 0.3
    mu_g: float = 0.35
    m: float = 1.05
    a: float = 0.09
    b: float = 0.09
    g: float = 9.81
    c_override: float | None = field(default=None)
    shape: str = "rectangle"
    vertices: tuple | None = None
    scale: float = 0.025

    def __init__(self, mu_p: float = 0.3, mu_g: float = 0.35, m: float = 1.05, a: float = 0.09,
                 b: float = 0.09, g: float = 9.81, c: float | None = None, *, c_override: float | None = None,
                 shape: str = "rectangle", vertices=None, scale: float = 0.025):
        if c is not None and c_override is not None:
            raise ValueError(f"give c or c_override (its former name), not both: c = {c!r}, c_override = {c_override!r}")
        for k, v in (("mu_p", mu_p), ("mu_g", mu_g), ("m", m), ("a", a), ("b", b), ("g", g),
                     ("c_override", c if c is not None else c_override), ("shape", shape),
                     ("vertices", vertices), ("scale", scale)):
            object.__setattr__(self, k, v)
        self.__post_init__()

    def __post_init__(self):
        object.__setattr__(self, "mu_p", check_non_negative("mu_p", self.mu_p, FRICTIONLESS))
        for name in ("mu_g", "m", "a", "b", "g", "scale"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        if self.c_override is not None:
            object.__setattr__(self, "c_override", check_positive("c", self.c_override))
        if not isinstance(self.shape, str):
            raise ValueError(f"shape must be one of {', '.join(geometry.SHAPES)} (a string), got {self.shape!r}")
        if self.vertices is not None:  # hashable, and "vertices alone" means a polygon
            object.__setattr__(self, "vertices", geometry.parse_vertices(self.vertices))
            if self.shape == "rectangle":
                object.__setattr__(self, "shape", "polygon")
        if self.shape != "rectangle" or self.vertices is not None:
            geometry.shape_of(self)  # ValueError naming shape / vertices on a bad shape

    # Derived quantities -------------------------------------------------------
    @property
    def f_max(self) -> float:
        """Maximum friction force of the table on the slider, mu_g m g [N]."""
        return self.mu_g * self.m * self.g

    @property
    def m_max(self) -> float:
        """Maximum friction moment f_max c [N m]; consistent with c when c is overridden."""
        return self.f_max * self.c

    @property
    def c(self) -> float:
        """Limit-surface length c = m_max / f_max [m]: the override, or computed from the
        shape (the rectangle's closed form from a, b)."""
        if self.c_override is not None:
            return self.c_override
        if self.shape == "rectangle":
            return mean_radius_rectangle(self.a, self.b)
        return geometry.shape_of(self).c

    @property
    def p_x(self) -> float:
        """Normal coordinate of the pushed face in the body frame, -a/2 [m] (another shape:
        minus its face 0's distance)."""
        return -0.5 * self._pushed_a()

    def _pushed_a(self) -> float:
        """The model's a of the pushed face: a, or twice face 0's distance for another shape."""
        if self.shape == "rectangle":
            return self.a
        return 2.0 * geometry.shape_of(self).faces[0].distance

    def vector(self) -> np.ndarray:
        """The slider input of the generated functions: [c m, mu_p, a m], shape (3,)
        (another shape: a = 2 x its face 0's distance)."""
        return np.array([self.c, self.mu_p, self._pushed_a()], dtype=float)

    def with_(self, **changes) -> "SliderParams":
        """A copy with some fields changed (``c=`` sets the override)."""
        if "c" in changes:
            changes["c_override"] = changes.pop("c")
        return replace(self, **changes)

    @classmethod
    def from_dict(cls, d: dict, where: str = "slider") -> "SliderParams":
        """From a ``[plant]`` / ``[model]`` section (keys SLIDER_KEYS); ValueError naming
        ``where.key`` on a bad or unknown key."""
        check_known(where, d, SLIDER_KEYS, hints={
            "c_overridden": "printed for information: set c to override the computed value",
            "c_override": "it is called c in a configuration"})
        try:
            return cls(**d)
        except ValueError as e:
            raise ValueError(f"{where}.{e}") from None

    def to_dict(self) -> dict:
        """Every value in force (c computed or overridden) and ``c_overridden`` (bool):
        a record for summary.json; ``from_dict`` accepts the keys of SLIDER_KEYS."""
        d = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "c_override"}
        if self.vertices is not None:  # plain lists, as a configuration writes them
            d["vertices"] = [list(v) for v in self.vertices]
        d["c"] = self.c
        d["c_overridden"] = self.c_override is not None
        return d


SOLVERS = ("osqp", "clarabel")
# "units": the QP in characteristic units (qp.QPUnits), OSQP's own scaling off;
# "ruiz": SI units and OSQP's Ruiz equilibration (OSQP's default, redone on every update).
OSQP_SCALINGS = ("units", "ruiz")


def _diag(name: str, values, n: int) -> tuple[float, ...]:
    """n diagonal weights (finite, >= 0); a string is refused whole, as by ``check_numbers``."""
    if isinstance(values, (str, bytes, dict)) or not hasattr(values, "__iter__"):
        raise ValueError(f"{name} must be a list of {n} diagonal weights, got {values!r}")
    vals = tuple(check_finite(f"{name}[{i}]", v) for i, v in enumerate(values))
    if len(vals) != n:
        raise ValueError(f"{name} must have {n} diagonal weights, got {len(vals)}: {list(vals)}")
    for i, v in enumerate(vals):
        if not math.isfinite(v) or v < 0:
            raise ValueError(f"{name}[{i}] must be finite and >= 0, got {v!r}")
    return vals


@dataclass(frozen=True)
class MPCSettings:
    """Settings of the Family-of-Modes MPC (the ``[mpc]`` TOML section, same keys; SI units).

    Defaults: the paper's Results section plus what the authors' code added
    (v_n >= v_n_min, |p_y| <= p_y_max, epsilon).

    * N: horizon [steps]; h: control period [s];
    * Q, Q_N (4 each), R (2): the diagonals of the weights of the cost
      J = x_N' Q_N x_N + sum_{n=0}^{N-1} (x_{n+1}' Q x_{n+1} + u_n' R u_n) on the
      perturbations x = [x m, y m, theta rad, p_y m], u = [v_n m/s, v_t m/s] from the nominal;
    * v_n_min <= v_n <= v_n_max, |v_t| <= v_t_max [m/s]: bounds on the total input
      u = u* + u_bar (pusher velocity in the slider's body frame, normal and tangential);
    * p_y_max [m]: bound on the predicted contact |p_y| (at most b/2);
    * epsilon [m/s]: margin of the strict sliding inequalities of the motion cone;
    * solver: "osqp" or "clarabel"; osqp_eps: OSQP eps_abs = eps_rel; osqp_polish: OSQP's
      solution polishing; osqp_scaling: "units" (the QP in characteristic units, OSQP's
      own scaling off) or "ruiz" (OSQP's Ruiz equilibration).

    Frozen; ``with_(N=20)`` gives a changed copy.  ValueError naming the field on bad input.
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

    # What a user could mean, and no more: a horizon whose QPs fit in memory and build in
    # seconds, a period from a 1 kHz loop to 1 s, pusher speeds of a table-top robot (a turn
    # capped by v_t_max below 1 mm/s makes the planner's turning circle kilometres wide), weights
    # far beyond any tuning, an OSQP tolerance it can meet.  v_n_min <= v_n_max and
    # p_y_max <= b / 2 need two values (here, config._check_consistent).
    RANGES: ClassVar[dict] = {
        "N": Range(1, 500, "steps", integer=True), "h": Range(1e-5, 1.0, "s"),
        "Q": (Range(0.0, 1e6),) * 4, "Q_N": (Range(0.0, 1e6),) * 4, "R": (Range(0.0, 1e6),) * 2,
        "v_n_min": Range(0.0, 1.0, "m/s"), "v_n_max": Range(0.001, 1.0, "m/s"),
        "v_t_max": Range(0.001, 1.0, "m/s"), "p_y_max": Range(0.0, 0.5, "m", lo_open=True),
        "epsilon": Range(0.0, 1.0, "m/s"), "osqp_eps": Range(1e-10, 0.1),
    }

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        r = self.RANGES
        set_("N", r["N"].check("N (horizon)", self.N))
        set_("h", r["h"].check("h", self.h))
        for k, n in (("Q", 4), ("Q_N", 4), ("R", 2)):
            set_(k, check_entries(k, _diag(k, getattr(self, k), n), r[k]))
        for k in ("v_n_min", "v_n_max"):  # v_n_min >= 0: the model cannot pull
            set_(k, r[k].check(k, getattr(self, k)))
        if self.v_n_min > self.v_n_max:
            raise ValueError(f"v_n_min ({self.v_n_min}) must not exceed v_n_max ({self.v_n_max})")
        for k in ("v_t_max", "p_y_max", "epsilon", "osqp_eps"):
            set_(k, r[k].check(k, getattr(self, k)))
        if not isinstance(self.osqp_polish, (bool, np.bool_)):
            raise ValueError(f"osqp_polish must be true or false, got {self.osqp_polish!r}")
        if self.osqp_scaling not in OSQP_SCALINGS:
            raise ValueError(f"osqp_scaling must be one of {list(OSQP_SCALINGS)}, got {self.osqp_scaling!r}"
                             + did_you_mean(self.osqp_scaling, OSQP_SCALINGS))
        if self.solver not in SOLVERS:
            raise ValueError(f"solver must be one of {list(SOLVERS)}, got {self.solver!r}"
                             + did_you_mean(self.solver, SOLVERS))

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
