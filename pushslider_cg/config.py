"""Run configuration: TOML file + ``--set SECTION.KEY=VALUE`` overrides, validated.

Sections (``section_keys`` lists the keys of each): ``[run]`` (scenario, mode),
``[scenario]`` (the keys of ``scenarios.SCENARIO_KEYS`` for the scenario; e.g. line:
perturbation and x0 [x m, y m, theta deg, p_y m], perturb_at_x, duration, velocity),
``[plant]`` and ``[model]`` (slider of the simulated plant and of the controller's
model: the same keys mu_p, mu_g, m, a, b, g, optional c; the plant also takes the
simulator's substeps; set them differently for a model mismatch), ``[mpc]`` (the fields
of MPCSettings), ``[disturbance]`` (noise_std [x m, y m, theta deg, p_y m], delay_ticks,
pushes_rate_hz, push_max [x m, y m, theta deg, p_y m], seed; see disturbances.py) and
``[miqp]`` (see miqp.MIQPSettings).  Angles are degrees here, radians in Python.

``RunConfig.to_toml()`` (``--print-config``) writes every setting in force as a TOML
file that ``load`` reads back to the same settings; ``resolved()`` is the JSON record
(with the derived c and c_overridden).

Every entry point (``load``, ``RunConfig.validate``) raises ValueError with one message
naming the bad field and its value (an unknown key with the closest known one, see
``user_input``); the command turns it into exit code 2.
"""
from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

from .mpc.adaptation import AdaptSettings
from .simulation.disturbances import DisturbanceSettings, check_pushes_rate
from .simulation.plants import PLANT_KEYS, PlantSettings, require_engine
from .dynamics.params import SLIDER_KEYS, MPCSettings, SliderParams, settings_from_dict
from .dynamics.ranges import Range, describe
from .simulation.scenarios import SCENARIO_KEYS, SCENARIOS, key_hints, make_scenario
from .user_input import check_choice, check_known, read_text_file

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

SECTIONS = ("scenario", "plant", "model", "mpc", "adapt", "disturbance", "miqp")
MODES = ("fom", "miqp")
RUN_KEYS = ("scenario", "mode")
PLANT_ONLY_KEYS = PLANT_KEYS  # settings of the simulator (engine, limit surface, support, substeps), not of a slider
# Keys that are printed for information (summary.json, --print-config json) but are not settings.
DERIVED_HINTS = {"c_overridden": "printed for information: set c to override the computed value",
                 "c_override": "it is called c in a configuration"}
# What a scenario changes from the MPC defaults unless the user sets it (paper: |v_t| <= 0.3).
_SCENARIO_MPC_DEFAULTS = {"targets": {"v_t_max": 0.3}, "poses": {"v_t_max": 0.3}, "track": {"v_t_max": 0.3}}
# Tracking a planned path (reference = "path") turns through every direction, so its position
# weights are the same in x and y (the paper's y weight), and the heading weight is 3x the
# paper's: with the paper's [10, 30] a residual contact offset p_y after a push drifted the
# slider ~3 mm off a long turn; with these the drift stays below 0.1 mm (probed on the sweep's
# random targets).
PATH_TRACKING_WEIGHTS = {"Q": [30.0, 30.0, 3.0, 0.0], "Q_N": [600.0, 600.0, 60.0, 0.0]}


@dataclass
class RunConfig:
    scenario_name: str = "line"
    mode: str = "fom"
    scenario: dict = field(default_factory=dict)
    plant: dict = field(default_factory=dict)
    model: dict = field(default_factory=dict)
    mpc: dict = field(default_factory=dict)
    disturbance: dict = field(default_factory=dict)
    miqp: dict = field(default_factory=dict)
    adapt: dict = field(default_factory=dict)

    # ---- resolved objects (each raises ValueError naming the bad field) ----
    def make_scenario(self):
        return make_scenario(self.scenario_name, **self.scenario)

    def plant_params(self) -> SliderParams:
        d = {k: v for k, v in self.plant.items() if k not in PLANT_KEYS}
        return SliderParams.from_dict(check_slider_ranges(d, "plant"), "plant")

    def plant_settings(self) -> PlantSettings:
        return PlantSettings.from_dict({k: v for k, v in self.plant.items() if k in PLANT_KEYS}, "plant")

    def plant_substeps(self) -> int:
        return self.plant_settings().substeps

    def model_params(self) -> SliderParams:
        return SliderParams.from_dict(check_slider_ranges(self.model, "model"), "model")

    def mpc_settings(self) -> MPCSettings:
        d = dict(_SCENARIO_MPC_DEFAULTS.get(self.scenario_name, {}))
        planned = self.scenario_name == "track" or (  # track: a planned reference too
            self.scenario_name in ("targets", "poses") and self.scenario.get("reference", "path") == "path")
        if planned:
            d.update(PATH_TRACKING_WEIGHTS)
        d.update(self.mpc)
        return settings_from_dict(MPCSettings, d, "mpc")

    def adapt_settings(self) -> AdaptSettings:
        return AdaptSettings.from_dict(self.adapt, "adapt")

    def disturbance_settings(self) -> DisturbanceSettings:
        return DisturbanceSettings.from_dict(self.disturbance, "disturbance")

    def validate(self) -> "RunConfig":
        check_choice("scenario", self.scenario_name, SCENARIOS)
        check_choice("mode", self.mode, MODES)
        for sec in SECTIONS:
            if not isinstance(getattr(self, sec), dict):
                raise ValueError(f"config: {sec} must be a section [{sec}], got {getattr(self, sec)!r}")
        check_keys(self)
        sc, plant, model, mpc = self.make_scenario(), self.plant_params(), self.model_params(), self.mpc_settings()
        require_engine(self.plant_settings()), self.disturbance_settings(), self.adapt_settings()
        if self.mode == "miqp" or self.miqp:
            from .miqp import MIQPSettings  # imported only when asked for

            ms = MIQPSettings.from_dict(self.miqp)
            ms.block_lengths(ms.N or mpc.N)  # miqp.blocks against the horizon the MIQP gets
        if model.mu_p == 0.0 and (getattr(sc, "planner", None) == "dubins" or self.scenario_name == "track"):
            # a frictionless contact pushes only along the face's normal: no sticking turn to plan with
            raise ValueError(f"model.mu_p = 0 (a frictionless contact) has no sticking turn at the face's centre for "
                             f"the {self.scenario_name} scenario's plan" + (
                                 ': use --set scenario.planner="faces" (it turns by pushing off the centre)'
                                 if self.scenario_name != "track" else ""))
        _check_consistent(sc, plant, model, mpc, self.disturbance_settings())
        if model.mu_p == 0.0 and self.mode == "fom" and self.adapt_settings().estimate_mu_p:
            raise ValueError("adapt.estimate_mu_p = true needs model.mu_p > 0 (0: a frictionless contact, whose "
                             "mu_p no push can raise): --set adapt.estimate_mu_p=false")
        if getattr(sc, "planner", None) == "faces":
            _check_faces(self, plant, model)
        if getattr(sc, "obstacles", ()) and model.shape != "rectangle":
            raise ValueError(f"scenario.obstacles need a rectangular slider (the clearance is the a x b footprint's); "
                             f"model.shape = {model.shape!r}")
        return self

    def resolved(self) -> dict:
        """Every setting in force, defaults included (what --print-config shows)."""
        sc = self.make_scenario()
        scen = {k: _plain(getattr(sc, k)) for k in sorted(SCENARIO_KEYS[self.scenario_name])}
        plant = self.plant_params().to_dict()
        plant.update(self.plant_settings().to_dict())
        out = {"run": {"scenario": self.scenario_name, "mode": self.mode}, "scenario": scen,
               "plant": plant, "model": self.model_params().to_dict(), "mpc": self.mpc_settings().to_dict(),
               "adapt": self.adapt_settings().to_dict(),
               "disturbance": self.disturbance_settings().to_dict()}
        if self.mode == "miqp" or self.miqp:
            from .miqp import MIQPSettings  # imported only when asked for

            out["miqp"] = MIQPSettings.from_dict(self.miqp).to_dict()
        return out

    def to_toml(self) -> str:
        """``resolved()`` as a TOML file that ``--config`` reads back to the same settings."""
        return resolved_to_toml(self.resolved())


def make_controller(cfg: RunConfig, slider: SliderParams | None = None, settings: MPCSettings | None = None,
                    face_switching: bool = False):
    """The controller the configuration names: the FOM (with the online estimates of c and of the
    model's error per push unless [adapt] says otherwise) or the MIQP; ``slider`` / ``settings``
    replace the configuration's model and MPC settings (one face's, in a face-switching run).

    ``face_switching``: a face's controller in a face-switching run, whose error per push is not
    estimated: its pushes are short, start at a face's end at the cone's limit, and predicted with
    the estimate the MuJoCo sweep lost the contact on 8 of its first 40 runs (none without)."""
    slider = slider or cfg.model_params()
    settings = settings or cfg.mpc_settings()
    if cfg.mode == "fom":
        from .mpc.fom import FOMController

        fom = FOMController(slider, settings)
        adapt = cfg.adapt_settings()
        if face_switching:
            adapt = replace(adapt, estimate_rate=False)
        if not adapt.active:
            return fom
        from .mpc.adaptation import AdaptiveController

        return AdaptiveController(fom, adapt)
    from . import miqp  # imported only when asked for

    ms = miqp.MIQPSettings.from_dict(cfg.miqp)
    if ms.solver == "bonmin":
        miqp.require_bonmin()
    return miqp.MIQPController(slider=slider, settings=settings, miqp=ms)



def _check_faces(cfg: RunConfig, plant: SliderParams, model: SliderParams) -> None:
    """What a face-switching run needs: the FOM, a quasi-static plant, one shape in plant and model."""
    ps = cfg.plant_settings()
    if cfg.mode != "fom":
        raise ValueError('scenario.planner = "faces" runs with --mode fom (the MIQP pushes one face)')
    if ps.engine == "mujoco" and plant.shape != "rectangle":
        raise ValueError('scenario.planner = "faces" on MuJoCo needs a rectangle (its scene is a box); '
                         f"plant.shape = {plant.shape!r}")
    if (plant.shape, plant.vertices, plant.scale) != (model.shape, model.vertices, model.scale):
        raise ValueError('scenario.planner = "faces" needs the same shape in [plant] and [model] (their faces are '
                         f"matched by number): plant.shape = {plant.shape!r}, model.shape = {model.shape!r}")
    if ps.limit_surface == "exact" and plant.shape != "rectangle":
        raise ValueError('scenario.planner = "faces" with plant.limit_surface = "exact" needs a rectangle (the exact '
                         f"limit surface's support is the rectangle a x b); plant.shape = {plant.shape!r}")


def face_switching(cfg: RunConfig, scenario, controller, plant):
    """The controller and plant of a run: those given, or, for ``scenario.planner = "faces"``,
    one controller and one plant per face of the shapes, wired to the scenario's active face
    (``simulation/face_switching.py``); refused for the MIQP and the MuJoCo plant."""
    if getattr(scenario, "planner", None) != "faces":
        return controller, plant
    from .dynamics.geometry import shape_of
    from .simulation.face_switching import face_loop
    from .simulation.plants import make_plant

    ps = cfg.plant_settings()
    return face_loop(scenario, lambda s, m: make_controller(cfg, s, m, face_switching=True), lambda p: make_plant(p, ps),
                     cfg.model_params(), cfg.plant_params(), controller.settings, shape_of)


def section_keys(scenario_name: str = "line", with_miqp: bool = False) -> dict:
    """The keys a user may set, per section (``[run]`` included)."""
    keys = {"run": RUN_KEYS, "scenario": SCENARIO_KEYS.get(scenario_name, ()),
            "plant": SLIDER_KEYS + PLANT_ONLY_KEYS, "model": SLIDER_KEYS,
            "mpc": tuple(f.name for f in fields(MPCSettings)),
            "disturbance": tuple(f.name for f in fields(DisturbanceSettings)),
            "adapt": tuple(f.name for f in fields(AdaptSettings))}
    if with_miqp:
        from .miqp import MIQPSettings  # imported only when asked for

        keys["miqp"] = tuple(f.name for f in fields(MIQPSettings))
    return keys


def check_keys(cfg: "RunConfig") -> None:
    """Unknown keys of any section: one message with the closest known key, or the
    section(s) where the key does belong (``model.substeps``: a key of [plant])."""
    keys = section_keys(cfg.scenario_name, with_miqp=bool(cfg.miqp) or cfg.mode == "miqp")
    other_scenarios = key_hints(cfg.scenario_name)
    for sec in SECTIONS:
        if sec not in keys:
            continue
        hints = {}
        for k in set(getattr(cfg, sec)) - set(keys[sec]):
            homes = [f"[{o}]" for o in keys if o != sec and k in keys[o]]
            if sec in ("plant", "model") and k in DERIVED_HINTS:
                hints[k] = DERIVED_HINTS[k]
            elif homes:
                hints[k] = f"a key of {' and '.join(homes)}" + (" only" if k in PLANT_ONLY_KEYS else "")
            elif sec == "scenario" and k in other_scenarios:
                hints[k] = other_scenarios[k]
        context = f" for scenario {cfg.scenario_name!r}" if sec == "scenario" else ""
        check_known(sec, getattr(cfg, sec), keys[sec], context=context, hints=hints)


# ----------------------------------------------------------------------------
# TOML output (--print-config): plain values, lists, inline tables
# ----------------------------------------------------------------------------
def _toml_key(k: str) -> str:
    return k if k and all(ch.isalnum() or ch in "_-" for ch in k) else json.dumps(k)


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("nan" if math.isnan(v) else ("inf" if v > 0 else "-inf"))
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(e) for e in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_toml_key(str(k))} = {_toml_value(e)}" for k, e in v.items()) + "}"
    if hasattr(v, "item"):  # numpy scalars
        return _toml_value(v.item())
    raise ValueError(f"cannot write {v!r} as TOML")


def resolved_to_toml(resolved: dict) -> str:
    """The resolved settings as TOML.  Derived values (the computed c, ``c_overridden``) and
    unset optional ones become comments, so the file reads back to the same settings."""
    lines = ["# pushslider_cg settings in force (python -m pushslider_cg.run --print-config);",
             "# run them again with --config FILE.  Units: m, s, kg; angles in degrees."]
    for sec, body in resolved.items():
        lines += ["", f"[{sec}]"]
        overridden = body.get("c_overridden")
        for k, v in body.items():
            if sec in ("plant", "model") and k == "c_overridden":
                continue
            if sec in ("plant", "model") and k == "c" and overridden is False:
                lines.append(f"# c = {_toml_value(v)}  (computed from a and b, uniform pressure; set c to override)")
                continue
            if v is None:
                lines.append(f"# {_toml_key(k)} = (not set: the default applies)")
                continue
            lines.append(f"{_toml_key(k)} = {_toml_value(v)}")
    return "\n".join(lines) + "\n"


# The slider's ranges ([plant] / [model]): a 5 mm to 2 m footprint, friction coefficients a table
# could have, a gram to a tonne, gravity from a small moon to 10 g.  (SliderParams' own validation
# is another change's; they sit here until they move into its __post_init__.)
SLIDER_RANGES = {"mu_p": Range(0.01, 2.0), "mu_g": Range(0.01, 2.0), "m": Range(0.001, 1000.0, "kg"),
                 "a": Range(0.005, 2.0, "m"), "b": Range(0.005, 2.0, "m"), "g": Range(0.1, 100.0, "m/s^2"),
                 "c": Range(1e-4, 2.0, "m"), "scale": Range(0.001, 1.0, "m")}
MAX_TICKS = 1_000_000  # control periods of one run (scenario.duration / mpc.h): ~17 min at 1 ms a tick


def check_slider_ranges(d: dict, where: str) -> dict:
    """``d`` (a [plant] / [model] section's slider keys) when each number lies in SLIDER_RANGES;
    a value that is not a number is left to SliderParams' own message."""
    for k, r in SLIDER_RANGES.items():
        v = d.get(k)
        if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0:
            r.check(f"{where}.{k}", v)
    return d


def setting_ranges(scenario_name: str = "line") -> dict:
    """Every numeric setting's range, per section, as text (for docs/configuration.md): the
    RANGES tables next to each settings class's validation, then the rules between sections."""
    from .miqp import MIQPSettings  # imported only when asked for
    from .simulation.scenarios import MAX_PLAN_SAMPLES, LineScenario, PosesScenario, TargetsScenario
    from .simulation.track import MAX_PLAN_STEPS, TrackScenario

    scen = {"line": LineScenario, "targets": TargetsScenario, "poses": PosesScenario, "track": TrackScenario}
    out = {"scenario": scen[scenario_name].RANGES, "plant": {**SLIDER_RANGES, **PlantSettings.RANGES},
           "model": SLIDER_RANGES, "mpc": MPCSettings.RANGES, "adapt": AdaptSettings.RANGES,
           "disturbance": DisturbanceSettings.RANGES, "miqp": MIQPSettings.RANGES}
    keys = section_keys(scenario_name, with_miqp=True)
    table = {sec: {k: describe(r) for k, r in body.items() if k in keys[sec]} for sec, body in out.items()}
    table["between sections"] = {
        "mpc.v_n_min": "<= mpc.v_n_max", "mpc.p_y_max": "<= model.b / 2",
        "scenario.x0[3]": "|p_y| <= plant.b / 2",
        "scenario.velocity": "in [mpc.v_n_min, mpc.v_n_max] (track: scenario.speed <= 0.9 mpc.v_n_max)",
        "scenario.duration": f"in [mpc.h, {MAX_TICKS:,} mpc.h]", "disturbance.pushes_rate_hz": "<= 1 / mpc.h",
        "targets / poses": f"the plan's duration bound <= {MAX_PLAN_SAMPLES:,} mpc.h (scenarios.check_with)",
        "track": f"the planned part of the reference <= {MAX_PLAN_STEPS:,} mpc.h (track.check_with)"}
    return table


def _check_consistent(sc, plant: SliderParams, model: SliderParams, mpc: MPCSettings, disturbance=None) -> None:
    """The checks that need two sections at once."""
    if mpc.p_y_max > 0.5 * model.b:
        raise ValueError(f"mpc.p_y_max ({mpc.p_y_max} m) lies beyond the face: it must be <= model.b / 2 "
                         f"= {0.5 * model.b} m")
    if getattr(sc, "check_with", None) is not None:  # e.g. track: the speed, obstacles on the start
        sc.check_with(plant, model, mpc)
    elif getattr(sc, "obstacles", ()):  # targets, poses: the start clear of the obstacles (obstacles.py)
        from .planning.obstacles import check_start

        check_start(sc.initial_state(), sc.obstacles, 0.0, plant.a, plant.b)
    if sc.x0 is not None and abs(sc.x0[3]) > 0.5 * plant.b:
        raise ValueError(f"scenario.x0[3] (p_y = {sc.x0[3]} m) lies beyond the face: |p_y| must be <= "
                         f"plant.b / 2 = {0.5 * plant.b} m")
    if not mpc.v_n_min <= sc.velocity <= mpc.v_n_max:
        raise ValueError(f"scenario.velocity ({sc.velocity} m/s) must lie within the input bounds "
                         f"[mpc.v_n_min, mpc.v_n_max] = [{mpc.v_n_min}, {mpc.v_n_max}] m/s")
    if sc.duration < mpc.h:
        raise ValueError(f"scenario.duration ({sc.duration} s) must be at least one control period "
                         f"mpc.h = {mpc.h} s")
    if sc.duration > MAX_TICKS * mpc.h:
        raise ValueError(f"scenario.duration ({sc.duration:g} s) must be at most {MAX_TICKS:,} control periods "
                         f"of mpc.h = {mpc.h:g} s ({MAX_TICKS * mpc.h:g} s); raise mpc.h or shorten the run")
    if disturbance is not None:
        check_pushes_rate(disturbance.pushes_rate_hz, mpc.h)


def _plain(v):
    if isinstance(v, tuple):
        return [_plain(e) for e in v]
    return v


def parse_value(text: str, key: str | None = None):
    """A TOML value (number, bool, array, inline table, quoted string); bare words are strings.
    A value that begins like an array, a table or a quoted string but is not valid TOML
    (``[10,30,1,0``) is a ValueError naming ``key``, never a string read further on."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError as e:
        if text.lstrip()[:1] in ("[", "{", '"', "'"):
            where = f"--set {key}" if key else "--set"
            raise ValueError(f"{where}: {text!r} is not a valid TOML value ({e})") from None
        return text


def load(path: Path | None, overrides: list[str] = (), scenario: str | None = None,
         mode: str | None = None, solver: str | None = None) -> RunConfig:
    """The validated configuration: the TOML file ``path`` (or none), then the ``--set``
    overrides, then the command's --scenario / --mode / --solver.  ValueError with one
    message naming the file, section, key or value on any mistake."""
    data: dict = {}
    known_sections = ("run",) + SECTIONS
    if path is not None:
        text = read_text_file(path, "--config")
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise ValueError(f"config file {str(path)!r}: {e}") from None
    check_known("", data, known_sections, what="section", context=f" in {str(path)!r}" if path is not None else "")
    for sec in data:
        if not isinstance(data[sec], dict):
            raise ValueError(f"config: {sec} must be a section [{sec}], got {data[sec]!r}")
    for item in overrides:
        key, sep, value = item.partition("=")
        sec, dot, name = key.strip().partition(".")
        if not sep or not dot or not name:
            raise ValueError(f"--set expects SECTION.KEY=VALUE, got {item!r}")
        try:
            check_known("", [sec], known_sections, what="section")
        except ValueError as e:
            raise ValueError(f"--set {item!r}: {e}") from None
        data.setdefault(sec, {})[name] = parse_value(value.strip(), key.strip())
    run = data.pop("run", {})
    check_known("run", run, RUN_KEYS)
    cfg = RunConfig(scenario_name=scenario or run.get("scenario", "line"), mode=mode or run.get("mode", "fom"),
                    **{s: dict(data.get(s, {})) for s in SECTIONS})
    if solver is not None:
        cfg.mpc["solver"] = solver
    return cfg.validate()
