"""Run configuration: TOML file + ``--set SECTION.KEY=VALUE`` overrides, validated.

Sections: ``[scenario]`` (line: perturbation [x, y, theta_deg, p_y], perturb_at_x,
duration, velocity, x0; targets: targets [[x, y], ...], tolerance, duration, velocity,
x0, perturbation, perturb_at_s), ``[plant]`` and ``[model]`` (slider of the simulated
plant and of the controller's model: mu_p, mu_g, m, a, b, g, optional c; plant also
takes substeps; set them differently for a model mismatch), ``[mpc]`` (the fields of
MPCSettings), ``[disturbance]`` (noise_std [x m, y m, theta deg, p_y m], delay_ticks,
pushes_rate_hz, push_max [x m, y m, theta deg, p_y m], seed; see disturbances.py) and
``[miqp]`` (see miqp.MIQPSettings).

Every entry point (``load``, ``RunConfig.validate``) raises ValueError with one message
naming the bad field and its value; the command turns it into exit code 2.
"""
from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path

from .disturbances import DisturbanceSettings
from .params import MPCSettings, SliderParams, settings_from_dict
from .scenarios import SCENARIO_KEYS, SCENARIOS, make_scenario

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

SECTIONS = ("scenario", "plant", "model", "mpc", "disturbance", "miqp")
MODES = ("fom", "miqp")
# What a scenario changes from the MPC defaults unless the user sets it (paper: |v_t| <= 0.3).
_SCENARIO_MPC_DEFAULTS = {"targets": {"v_t_max": 0.3}}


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

    # ---- resolved objects (each raises ValueError naming the bad field) ----
    def make_scenario(self):
        return make_scenario(self.scenario_name, **self.scenario)

    def plant_params(self) -> SliderParams:
        return SliderParams.from_dict({k: v for k, v in self.plant.items() if k != "substeps"}, "plant")

    def plant_substeps(self) -> int:
        n = self.plant.get("substeps", 10)
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:  # TOML integers are int
            raise ValueError(f"plant.substeps must be an integer >= 1, got {n!r}")
        return n

    def model_params(self) -> SliderParams:
        return SliderParams.from_dict(self.model, "model")

    def mpc_settings(self) -> MPCSettings:
        d = dict(_SCENARIO_MPC_DEFAULTS.get(self.scenario_name, {}))
        d.update(self.mpc)
        return settings_from_dict(MPCSettings, d, "mpc")

    def disturbance_settings(self) -> DisturbanceSettings:
        return DisturbanceSettings.from_dict(self.disturbance, "disturbance")

    def validate(self) -> "RunConfig":
        if not isinstance(self.scenario_name, str) or self.scenario_name not in SCENARIOS:
            raise ValueError(f"unknown scenario {self.scenario_name!r}; choose one of {list(SCENARIOS)}")
        if not isinstance(self.mode, str) or self.mode not in MODES:
            raise ValueError(f"unknown mode {self.mode!r}; choose one of {list(MODES)}")
        for sec in SECTIONS:
            if not isinstance(getattr(self, sec), dict):
                raise ValueError(f"config: {sec} must be a section [{sec}], got {getattr(self, sec)!r}")
        sc, plant, model, mpc = self.make_scenario(), self.plant_params(), self.model_params(), self.mpc_settings()
        self.plant_substeps(), self.disturbance_settings()
        if self.mode == "miqp" or self.miqp:
            from .miqp import MIQPSettings  # imported only when asked for

            MIQPSettings.from_dict(self.miqp)
        _check_consistent(sc, plant, model, mpc)
        return self

    def resolved(self) -> dict:
        """Every setting in force, defaults included (what --print-config shows)."""
        sc = self.make_scenario()
        scen = {k: _plain(getattr(sc, k)) for k in sorted(SCENARIO_KEYS[self.scenario_name])}
        plant = self.plant_params().to_dict()
        plant["substeps"] = self.plant_substeps()
        out = {"run": {"scenario": self.scenario_name, "mode": self.mode}, "scenario": scen,
               "plant": plant, "model": self.model_params().to_dict(), "mpc": self.mpc_settings().to_dict(),
               "disturbance": self.disturbance_settings().to_dict()}
        if self.mode == "miqp" or self.miqp:
            out["miqp"] = dict(self.miqp)
        return out


def _check_consistent(sc, plant: SliderParams, model: SliderParams, mpc: MPCSettings) -> None:
    """The checks that need two sections at once."""
    if mpc.p_y_max > 0.5 * model.b:
        raise ValueError(f"mpc.p_y_max ({mpc.p_y_max} m) lies beyond the face: it must be <= model.b / 2 "
                         f"= {0.5 * model.b} m")
    if abs(sc.x0[3]) > 0.5 * plant.b:
        raise ValueError(f"scenario.x0[3] (p_y = {sc.x0[3]} m) lies beyond the face: |p_y| must be <= "
                         f"plant.b / 2 = {0.5 * plant.b} m")
    if not mpc.v_n_min <= sc.velocity <= mpc.v_n_max:
        raise ValueError(f"scenario.velocity ({sc.velocity} m/s) must lie within the input bounds "
                         f"[mpc.v_n_min, mpc.v_n_max] = [{mpc.v_n_min}, {mpc.v_n_max}] m/s")
    if sc.duration < mpc.h:
        raise ValueError(f"scenario.duration ({sc.duration} s) must be at least one control period "
                         f"mpc.h = {mpc.h} s")


def _plain(v):
    if isinstance(v, tuple):
        return [_plain(e) for e in v]
    return v


def parse_value(text: str):
    """A TOML value (number, bool, array, quoted string); bare words are strings."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def load(path: Path | None, overrides: list[str] = (), scenario: str | None = None,
         mode: str | None = None, solver: str | None = None) -> RunConfig:
    data: dict = {}
    if path is not None:
        path = Path(path)
        if not path.exists():
            raise ValueError(f"config file {str(path)!r} not found")
        try:
            data = tomllib.loads(path.read_text())
        except tomllib.TOMLDecodeError as e:
            raise ValueError(f"config file {str(path)!r}: {e}") from None
    for sec in data:
        if sec not in SECTIONS and sec != "run":
            raise ValueError(f"config: unknown section [{sec}]; sections are {list(SECTIONS)}")
        if not isinstance(data[sec], dict):
            raise ValueError(f"config: {sec} must be a section [{sec}], got {data[sec]!r}")
    for item in overrides:
        key, sep, value = item.partition("=")
        sec, dot, name = key.strip().partition(".")
        if not sep or not dot or not name:
            raise ValueError(f"--set expects SECTION.KEY=VALUE, got {item!r}")
        if sec not in SECTIONS and sec != "run":
            raise ValueError(f"--set {item!r}: unknown section {sec!r}; sections are {list(SECTIONS)}")
        data.setdefault(sec, {})[name] = parse_value(value.strip())
    run = data.pop("run", {})
    unknown = sorted(set(run) - {"scenario", "mode"})
    if unknown:
        raise ValueError(f"[run] unknown key(s) {unknown}; known: ['mode', 'scenario']")
    cfg = RunConfig(scenario_name=scenario or run.get("scenario", "line"), mode=mode or run.get("mode", "fom"),
                    **{s: dict(data.get(s, {})) for s in SECTIONS})
    if solver is not None:
        cfg.mpc["solver"] = solver
    return cfg.validate()
