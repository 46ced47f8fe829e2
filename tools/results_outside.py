"""The closed loops outside the controller's model, as a generated table.

    python tools/results_outside.py --out docs/results/outside_the_model.md [--workers 2]
        [--sweep DIR ...]

Runs line, the paper's targets, the default poses and the circle track on six plants (the model
itself; the model's plant with c = 0.047 m; the exact limit surface over uniform and corner
support; MuJoCo over uniform and corner support), each with four adaptations: none, the estimate
of the model's error per push alone (``[adapt] estimate_rate``, integral action), the
online estimate of c alone (``estimate_c``), and both (the default); the controller's model always the paper's
(c = 0.0344 m); then each MuJoCo plant again with the model's c set to what ``python -m
pushslider_cg.identify --probe --fit c`` finds on it (the default adaptation), each scenario at its
defaults and as the narrower cone asks (targets and poses planned over faces, the circle off the
face's centre: ``ID_VARIANTS``).  ``--sweep``
adds the aggregate of sweeps made with ``python -m pushslider_cg.sweep`` (their design.json names
how).  Everything in the file is computed; nothing is typed by hand.
"""
from __future__ import annotations

import argparse
import json

import numpy as np
import platform
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from datetime import date
from pathlib import Path

PLANTS = {
    "model (the controller's own)": {},
    "quasi-static, c = 0.047 m": {"c": 0.047},
    "exact limit surface, uniform": {"limit_surface": "exact", "support": "uniform"},
    "exact limit surface, corners": {"limit_surface": "exact", "support": "corners"},
    "MuJoCo, uniform": {"engine": "mujoco", "support": "uniform"},
    "MuJoCo, corners": {"engine": "mujoco", "support": "corners"},
}
SCENARIOS = {"line": {}, "targets": {}, "poses": {}, "track": {"reference": "circle"}}


ADAPTS = ((False, False), (False, True), (True, False), (True, True))  # (estimate_c, estimate_rate)
# With the identified c, each scenario also as the physics asks: the corner box's c of 50.8 mm narrows
# the cone at the face's centre (the tightest centred turn 20 cm, the 0.3 m circle has 15 cm), so the
# goals are planned over faces and the circle off the centre
ID_VARIANTS = {"line": ({},), "targets": ({}, {"planner": "faces"}), "poses": ({}, {"planner": "faces"}),
               "track": ({}, {"contact": "free"})}


def identified_c(plant_name: str) -> float:
    """c of the plant as ``python -m pushslider_cg.identify --probe --fit c`` finds it (m)."""
    import subprocess
    import tempfile
    import tomllib

    sets = [a for k, v in PLANTS[plant_name].items() for a in ("--set", f"plant.{k}={json.dumps(v)}")]
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "model.toml"
        subprocess.run([sys.executable, "-m", "pushslider_cg.identify", "--probe", "--fit", "c", "--quiet",
                        "--out", str(out), *sets], check=True, capture_output=True, text=True)
        return float(tomllib.loads(out.read_text())["model"]["c"])


def centred_radius_ellipsoid(c: float) -> float:
    """The tightest turn of the slider's centre with a centred sticking push at the cone's edge, by
    the model's ellipsoid at c (m)."""
    import casadi as ca

    from pushslider_cg.dynamics import model
    from pushslider_cg.dynamics.params import SliderParams

    s = ca.DM(SliderParams(c_override=c).vector())
    x = ca.DM([0, 0, 0, 0])
    gamma_t, _ = model.motion_cone(x, s)
    V = np.asarray(model.body_twist_from_contact_velocity(x, ca.DM([1.0, float(gamma_t)]), s)).ravel()
    return float(np.hypot(V[0], V[1]) / abs(V[2]))


def centred_radius_exact(support: str) -> float:
    """The same by the exact limit surface of the support: the sticking edge found by bisection on
    v_t / v_n (m)."""
    from pushslider_cg.dynamics.params import SliderParams
    from pushslider_cg.simulation.limit_surface import LimitSurface

    ls = LimitSurface(SliderParams(), support)
    lo, hi = 0.0, 3.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ls.solve_contact(0.0, np.array([1.0, mid])).mode == "stick" else (lo, mid)
    V = ls.solve_contact(0.0, np.array([1.0, lo])).V
    return float(np.hypot(V[0], V[1]) / abs(V[2]))


def one_identified(task):
    """A scenario on a plant with the model's c set to the plant's identified c, the default adaptation."""
    scenario, plant_name, c, extra = task
    from pushslider_cg import config
    from pushslider_cg.simulation.plants import make_plant
    from pushslider_cg.simulation.simulate import run_closed_loop, summarize

    from pushslider_cg.planning.planner import PlanningError

    cfg = config.RunConfig(scenario_name=scenario, plant=dict(PLANTS[plant_name]), model={"c": c},
                           scenario={**SCENARIOS[scenario], **extra}).validate()
    label = scenario + "".join(f", {k} = {v}" for k, v in extra.items())
    try:
        row = _row(cfg, scenario, plant_name, True, True, run_closed_loop, summarize, make_plant, config)
        row["scenario"] = label
        return row
    except PlanningError as e:  # the run command refuses it the same way (one line, exit 2)
        return {"scenario": label, "plant": plant_name, "adapt": True, "rate": True, "success": False,
                "wall_s": 0.0, "c_final_mm": None, "reached": "-", "detail": f"refused before the run: {e}", "unmet": ""}


def one(task):
    scenario, plant_name, (adapt, rate) = task
    from pushslider_cg import config
    from pushslider_cg.simulation.plants import make_plant
    from pushslider_cg.simulation.simulate import run_closed_loop, summarize

    cfg = config.RunConfig(scenario_name=scenario, plant=dict(PLANTS[plant_name]), scenario=dict(SCENARIOS[scenario]),
                           adapt={"estimate_c": adapt, "estimate_rate": rate}).validate()
    return _row(cfg, scenario, plant_name, adapt, rate, run_closed_loop, summarize, make_plant, config)


def _row(cfg, scenario, plant_name, adapt, rate, run_closed_loop, summarize, make_plant, config):
    ctrl = config.make_controller(cfg)
    sc = cfg.make_scenario()
    t0 = time.perf_counter()
    plant = make_plant(cfg.plant_params(), cfg.plant_settings())
    ctrl, plant = config.face_switching(cfg, sc, ctrl, plant)  # planner = "faces": one per face, as the run command
    log = run_closed_loop(sc, ctrl, plant, cfg.plant_substeps())
    s = summarize(log, sc, "fom", "osqp")
    row = {"scenario": scenario, "plant": plant_name, "adapt": adapt, "rate": rate, "success": s["success"],
           "wall_s": time.perf_counter() - t0, "c_final_mm": ctrl.report()["c_final_m"] * 1e3 if adapt else None,
           "unmet": "; ".join(s.get("success_unmet") or [])}
    if scenario in ("targets", "poses"):
        goals = s["goals"]
        row["reached"] = f"{sum(g['reached'] for g in goals)}/{len(goals)}"
        errs = [g["position_error_m"] for g in goals if g.get("reached")]
        row["detail"] = (f"max {max(errs) * 1e3:.2f} mm" if errs else "-") + (
            f", last goal at {s['time_s']:.1f} s" if s["success"] else "")
        if scenario == "poses":
            angs = [g["angle_error_deg"] for g in goals if g.get("reached") and g.get("angle_error_deg") is not None]
            if angs:
                row["detail"] += f", max {max(angs):.2f} deg"
    elif scenario == "line":
        e = s["final_error"]
        row["reached"] = "-"
        settle = s.get("settle_time_s")
        row["detail"] = (f"final abs(y) {abs(e['y']) * 1e3:.2f} mm, abs(theta) {abs(e['theta_deg']):.2f} deg"
                         + (f", settled {settle:.2f} s after the push" if settle is not None else ""))
    else:
        e = s["error_vs_reference"]
        row["reached"] = "-"
        row["detail"] = f"RMS {e['rms_m'] * 1e3:.2f} mm, max {e['max_m'] * 1e3:.2f} mm after 2 s"
    return row


def table(rows) -> list[str]:
    out = ["| scenario | plant | estimate c | estimate rate | success | goals | result | c at the end |",
           "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        c = f"{r['c_final_mm']:.1f} mm" if r["c_final_mm"] is not None else "-"
        res = r["detail"] + ("" if r["success"] else f" ({r['unmet']})" if r["unmet"] else "")
        res = res.replace("|", "\\|")  # a table cell
        out.append(f"| {r['scenario']} | {r['plant']} | {'on' if r['adapt'] else 'off'} | {'on' if r['rate'] else 'off'} | "
                   f"{'yes' if r['success'] else '**no**'} | {r['reached']} | {res} | {c} |")
    return out


def sweep_block(d: Path) -> list[str]:
    agg = json.loads((d / "aggregate.json").read_text())
    design = json.loads((d / "design.json").read_text())
    plant = design.get("base_config", {}).get("plant", {})
    engine = plant.get("engine")
    engine += "" if engine == "mujoco" else f", limit surface {plant.get('limit_surface')}"
    planner = design.get("base_config", {}).get("scenario", {}).get("planner", "dubins")
    what = (f"{design.get('runs')} runs, seed {design.get('seed')}, {planner} planner, plant engine {engine}, "
            f"supports {design.get('supports')}, mu_p +-"
            f"{design.get('mu_p_mismatch')}, m +-{design.get('m_mismatch')}, perturbation {design.get('perturb_max')}")
    s = agg["success"]
    lines = [f"- `{d.name}`: {what}: success {s['count']} / {agg['runs']} "
             f"(95 % interval {100 * s['ci95'][0]:.1f}-{100 * s['ci95'][1]:.1f} %); stops {agg.get('stop_codes')}"]
    by = {}
    for row in _rows(d):
        key = row.get("plant_support") or "-"
        ok, n = by.get(key, (0, 0))
        by[key] = (ok + (row["success"] == "True"), n + 1)
    if by:
        lines.append("  - by support: " + ", ".join(f"{k} {ok} / {n}" for k, (ok, n) in sorted(by.items())))
    return lines


def _rows(d: Path):
    import csv

    with (d / "runs.csv").open(newline="") as f:
        yield from csv.DictReader(f)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--sweep", type=Path, action="append", default=[])
    a = ap.parse_args(argv)
    if a.workers < 1:
        print("error: --workers must be >= 1", file=sys.stderr)
        return 2
    for d in a.sweep:
        if not (d / "aggregate.json").is_file():
            print(f"error: --sweep {str(d)!r} has no aggregate.json", file=sys.stderr)
            return 2
    tasks = [(sc, p, ad) for sc in SCENARIOS for p in PLANTS for ad in ADAPTS]
    t0 = time.perf_counter()
    ident = {p: identified_c(p) for p in PLANTS if PLANTS[p].get("engine") == "mujoco"}
    id_tasks = [(sc, p, c, extra) for p, c in ident.items() for sc in SCENARIOS for extra in ID_VARIANTS[sc]]
    with ProcessPoolExecutor(a.workers) as ex:
        rows = list(ex.map(one, tasks))
        id_rows = list(ex.map(one_identified, id_tasks))
    for r in id_rows:
        r["plant"] += f" (model c = {ident[r['plant']] * 1e3:.1f} mm)"
    rows_all = rows + id_rows
    import mujoco

    lines = ["# Outside the model: closed loops on plants the controller was not derived from", "",
             "Generated by `python tools/results_outside.py --out docs/results/outside_the_model.md"
             + "".join(f" --sweep {d}" for d in a.sweep) + "`; do not edit by hand.",
             f"{date.today().isoformat()}, Python {platform.python_version()}, MuJoCo {mujoco.__version__}, "
             f"{len(rows_all)} runs in {time.perf_counter() - t0:.0f} s. The controller's model is the paper's slider "
             "(c = 34.4 mm, mu_p 0.3) in every row of the first table; the scenarios are the run command's defaults.", ""]
    lines += table(rows)
    counts = []
    for c, w in ADAPTS:
        sel = [r for r in rows if (r["adapt"], r["rate"]) == (c, w)]
        what = {(False, False): "without adaptation", (False, True): "with the rate estimate alone",
                (True, False): "with the estimate of c alone", (True, True): "with both (the default)"}[(c, w)]
        counts.append(f"{sum(r['success'] for r in sel)} / {len(sel)} runs {what}")
    lines += ["", "Success: " + ", ".join(counts) + "."]
    ident_c_corners = ident["MuJoCo, corners"]
    r_id, r_exact = centred_radius_ellipsoid(ident_c_corners), centred_radius_exact("corners")
    from pushslider_cg.dynamics.params import SliderParams

    r_paper = centred_radius_ellipsoid(SliderParams().c)
    lines += ["", "## With the identified c", "",
              "The controller's model with c as `python -m pushslider_cg.identify --probe --fit c` finds it on "
              "each MuJoCo plant, the default adaptation (both estimates); each scenario at the run command's defaults, "
              "and again planned over faces (`planner = \"faces\"`) or off the centre (`contact = \"free\"`). "
              f"The corner box's identified c ({ident_c_corners * 1e3:.1f} mm) narrows the cone at the face's centre: "
              f"the tightest turn of the centre with a centred sticking push is {r_id * 1e2:.1f} cm by that ellipsoid "
              f"and {r_exact * 1e2:.1f} cm by the exact limit surface of the 4 corners (the paper's c: "
              f"{r_paper * 1e2:.1f} cm), so a goal in another direction costs a wide loop and the 0.3 m circle "
              "(15 cm radius) is beyond a centred push (refused before the run, the message naming contact = \"free\"):", ""]
    lines += table(id_rows)
    if a.sweep:
        lines += ["", "## Sweeps", ""]
        for d in a.sweep:
            lines += sweep_block(d)
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out:
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
