"""Which plant a run simulates: the ``[plant]`` keys that are not a slider's (engine, limit surface,
support, sub-steps, the MuJoCo scene's height and pusher radius), validated, and ``make_plant``.

* engine "quasistatic" (default): the project's quasi-static plant; limit_surface "ellipsoid"
  (default, the model's own equations, ``plant.Plant``) or "exact" (the force-moment integral over
  the support, ``limit_surface.ExactPlant``): a plant the controller was not derived from;
* engine "mujoco": a rigid-body physics engine (``mujoco_plant.MuJoCoPlant``), the slider a box
  with ``support`` "corners" (MuJoCo's box-plane contact) or "uniform" (a grid of support points).

support applies to the exact limit surface and to MuJoCo; the ellipsoid has none (its c is the
slider's c).  Every plant has ``step(x, u, h, substeps) -> StepResult``.
"""
from __future__ import annotations

from dataclasses import dataclass, fields
from typing import ClassVar

from ..dynamics.params import SliderParams, settings_from_dict, settings_to_dict
from ..dynamics.ranges import Range
from ..user_input import did_you_mean

ENGINES = ("quasistatic", "mujoco")
LIMIT_SURFACES = ("ellipsoid", "exact")
SUPPORTS = ("uniform", "corners")
MUJOCO_MISSING = "MuJoCo is not installed: pip install 'pushslider_cg[mujoco]'"


@dataclass(frozen=True)
class PlantSettings:
    """The simulator's own ``[plant]`` keys (the slider's keys are ``SliderParams``).

    engine: "quasistatic" | "mujoco"; limit_surface: "ellipsoid" | "exact" (quasistatic only);
    support: "uniform" | "corners" (exact and MuJoCo); substeps: RK4 sub-steps per period
    (quasistatic; MuJoCo steps at its own timestep); height: the slider's height [m] and
    pusher_radius [m] (MuJoCo's scene); timestep: MuJoCo's step [s].
    """

    engine: str = "quasistatic"
    limit_surface: str = "ellipsoid"
    support: str = "uniform"
    substeps: int = 10
    height: float = 0.05
    pusher_radius: float = 0.005
    timestep: float = 0.001

    # RK4 sub-steps and MuJoCo steps per period stay countable (at most 1000 sub-steps, a MuJoCo
    # step no finer than 10 us: 1e5 steps per period of 1 s); a slider up to 1 m high, a pusher
    # up to 10 cm in radius; a MuJoCo step of at most 10 ms (contacts need fine steps).
    RANGES: ClassVar[dict] = {"substeps": Range(1, 1000, "sub-steps per period", integer=True),
                              "height": Range(0.0, 1.0, "m", lo_open=True),
                              "pusher_radius": Range(0.0, 0.1, "m", lo_open=True),
                              "timestep": Range(1e-5, 0.01, "s")}

    def __post_init__(self):
        for name, choices in (("engine", ENGINES), ("limit_surface", LIMIT_SURFACES), ("support", SUPPORTS)):
            value = getattr(self, name)
            if not (isinstance(value, str) and value in choices):  # "plant." is prefixed by from_dict
                raise ValueError(f"{name} must be one of {list(choices)}, got {value!r}{did_you_mean(value, choices)}")
        object.__setattr__(self, "substeps", self.RANGES["substeps"].check("substeps", self.substeps))
        top = self.RANGES["timestep"].hi
        if isinstance(self.timestep, (int, float)) and not isinstance(self.timestep, bool) and self.timestep > top:
            raise ValueError(f"timestep must be at most {top:g} s (contacts need fine steps), got {self.timestep!r}")
        for name in ("height", "pusher_radius", "timestep"):
            object.__setattr__(self, name, self.RANGES[name].check(name, getattr(self, name)))

    @classmethod
    def from_dict(cls, d: dict | None, where: str = "plant") -> "PlantSettings":
        return settings_from_dict(cls, d, where)

    def to_dict(self) -> dict:
        return settings_to_dict(self)

    @property
    def label(self) -> str:
        """What ran, for the summary and the figures: e.g. "mujoco (corners)"."""
        if self.engine == "mujoco":
            return f"mujoco ({self.support})"
        if self.limit_surface == "exact":
            return f"quasistatic, exact limit surface ({self.support})"
        return "quasistatic, ellipsoidal limit surface"


PLANT_KEYS = tuple(f.name for f in fields(PlantSettings))


def mujoco_available() -> bool:
    try:
        import mujoco  # noqa: F401
    except ImportError:
        return False
    return True


def require_engine(settings: PlantSettings) -> None:
    """ValueError with the one line to install it, before any long work, when the engine is missing."""
    if settings.engine == "mujoco" and not mujoco_available():
        raise ValueError(MUJOCO_MISSING)


def make_plant(params: SliderParams | None = None, settings: PlantSettings | None = None):
    """The plant that ``settings`` names, for the slider ``params``."""
    params = params or SliderParams()
    settings = settings or PlantSettings()
    require_engine(settings)
    if settings.engine == "mujoco":
        from .mujoco_plant import MuJoCoPlant, MuJoCoSettings

        return MuJoCoPlant(params, MuJoCoSettings(support=settings.support, height=settings.height,
                                                  pusher_radius=settings.pusher_radius, timestep=settings.timestep))
    if settings.limit_surface == "exact":
        from .limit_surface import ExactPlant

        return ExactPlant(params, support=settings.support)
    from .plant import Plant

    return Plant(params)
