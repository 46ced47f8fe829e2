"""The design of a sweep: each run's conditions (perturbation, start offset, plant mismatch, goal sets)
drawn reproducibly from the seed, or a full-factorial grid, and the run configuration they make."""
from __future__ import annotations
import itertools
import json
import math
import numpy as np
from .. import config as config_mod


DEFAULT_PERTURB_MAX = (0.0, 0.02, 30.0, 0.01)


NOMINAL_VECTOR_NAMES = ("x", "y", "theta_deg", "p_y")


MISMATCH_KEYS = (("mu_p", "mu_p_mismatch"), ("mu_g", "mu_g_mismatch"), ("c", "c_mismatch"), ("m", "m_mismatch"))


GOAL_SCENARIOS = ("targets", "poses")  # goal lists drawn per run


# ----------------------------------------------------------------------------
# conditions of each run
# ----------------------------------------------------------------------------
def random_targets(rng: np.random.Generator, n: int, start=(0.0, 0.0), heading: float = 0.0) -> list:
    """n targets in reach (see the module docstring), rounded to 0.1 mm."""
    pos, head, out = np.array(start, float), heading, []
    for k in range(n):
        d, turn = (rng.uniform(0.15, 0.30), rng.uniform(-30, 30)) if k == 0 else \
            (rng.uniform(0.08, 0.22), rng.uniform(-150, 150))
        head += math.radians(turn)
        pos = pos + d * np.array([math.cos(head), math.sin(head)])
        out.append([round(float(pos[0]), 4), round(float(pos[1]), 4)])
    return out


def _factors(a) -> dict:
    """Name -> half-range of every varied scalar factor."""
    f = {}
    for name, vec in (("perturb", a.perturb_max), ("x0", a.x0_max)):
        for comp, v in zip(NOMINAL_VECTOR_NAMES, vec):
            f[f"{name}_{comp}"] = v
    for _, opt in MISMATCH_KEYS:
        f[opt] = getattr(a, opt)
    return {k: v for k, v in f.items() if v > 0}


def make_conditions(a) -> list[dict]:
    """The conditions of every run, from the options and the seed alone."""
    factors = _factors(a)
    if a.design == "grid":
        names = list(factors)
        grid = list(itertools.product(*[np.linspace(-factors[k], factors[k], a.levels) for k in names]))
        points = [dict(zip(names, map(float, g))) for g in grid for _ in range(a.repeats)]
    else:
        points = [None] * a.runs
    children = np.random.SeedSequence(a.seed).spawn(len(points))
    conds = []
    for i, (pt, child) in enumerate(zip(points, children)):
        rng = np.random.default_rng(child)
        if pt is None:  # random design: each factor uniform in [-max, max]
            pt = {k: float(rng.uniform(-v, v)) for k, v in factors.items()}
        c = {"run": i, "seed": int(child.generate_state(1)[0] & 0x7FFFFFFF)}
        for name in ("perturb", "x0"):
            c[name] = [round(pt.get(f"{name}_{comp}", 0.0), 9) for comp in NOMINAL_VECTOR_NAMES]
        for _, opt in MISMATCH_KEYS:
            c[opt] = round(pt.get(opt, 0.0), 9)
        if a.scenario in GOAL_SCENARIOS:
            c["perturb_at_s"] = round(float(rng.uniform(*a.perturb_window)), 4)
            c["targets"] = None if a.fixed_targets else random_targets(rng, a.n_targets)
            if a.scenario == "poses" and c["targets"] is not None:  # each with a random heading
                c["targets"] = [[x, y, round(float(rng.uniform(-180.0, 180.0)), 1)] for x, y in c["targets"]]
        elif a.scenario == "track":  # the perturbation at a random time of the reference (track.py)
            c["perturb_at_s"] = round(float(rng.uniform(*a.perturb_window)), 4)
        if getattr(a, "supports", None):  # drawn last: the other draws stay those of the seed
            c["plant_support"] = str(a.supports[int(rng.integers(len(a.supports)))])
        conds.append(c)
    return conds


def run_config(base: dict, scenario: str, cond: dict, a_disturbance: dict) -> config_mod.RunConfig:
    """The validated RunConfig of one run: the base sections with the run's conditions."""
    sec = {k: dict(v) for k, v in base.items()}
    if scenario in GOAL_SCENARIOS:
        if cond.get("targets") is not None:
            sec["scenario"][scenario] = cond["targets"]  # the goal list: "targets" or "poses"
        if any(cond["perturb"]):
            sec["scenario"]["perturbation"] = cond["perturb"]
            sec["scenario"]["perturb_at_s"] = cond["perturb_at_s"]
    elif scenario == "track":
        if any(cond["perturb"]):
            sec["scenario"]["perturbation"] = cond["perturb"]
            sec["scenario"]["perturb_at_s"] = cond["perturb_at_s"]
    else:
        sec["scenario"]["perturbation"] = cond["perturb"]
    if any(cond["x0"]):
        base_x0 = sec["scenario"].get("x0", (0.0, 0.0, 0.0, 0.0))
        sec["scenario"]["x0"] = [float(b) + d for b, d in zip(base_x0, cond["x0"])]
    base_plant = config_mod.RunConfig(plant=dict(base["plant"])).plant_params()
    if cond.get("plant_support"):
        sec["plant"]["support"] = cond["plant_support"]
    for key, opt in MISMATCH_KEYS:
        if cond.get(opt):
            sec["plant"][key] = getattr(base_plant, key) * (1.0 + cond[opt])
    dist = dict(sec["disturbance"])
    dist.update(a_disturbance)
    if dist:
        dist["seed"] = cond["seed"]
    sec["disturbance"] = dist
    cfg = config_mod.RunConfig(scenario_name=scenario, mode="fom", **sec)
    return cfg.validate()


DESIGN_EXCLUDED = ("workers", "engine")  # how a sweep runs, not which runs it has


def design_of(scenario: str, options: dict) -> dict:
    """What fixes the rows of a sweep (design.json; --resume checks it), as JSON values."""
    design = {"scenario": scenario, **{k: v for k, v in options.items() if k not in DESIGN_EXCLUDED}}
    return json.loads(json.dumps(design))


def design_differences(old: dict, new: dict, prefix: str = "") -> list[str]:
    """'key new (the sweep has old)' for every setting that differs, nested keys as a.b."""
    out = []
    for k in sorted(set(old) | set(new), key=str):
        o, n = old.get(k, "(none)"), new.get(k, "(none)")
        if isinstance(o, dict) and isinstance(n, dict):
            out += design_differences(o, n, f"{prefix}{k}.")
        elif o != n:
            out.append(f"{prefix}{k} {json.dumps(n)} (the sweep has {json.dumps(o)})")
    return out
