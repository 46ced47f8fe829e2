"""Regenerate docs/results/faces.md: the face planner against the Dubins planner on the same goals.

    python tools/faces_results.py --out docs/results/faces.md

Each row is two closed-loop runs of the project's run command on the quasi-static plant
(``--scenario poses|targets``, ``scenario.planner = "dubins"`` and ``"faces"``), read back from
their summary.json: success, the time to the last goal (completion_time_s), face switches,
the initial planning time and the replans.
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

CASES = [  # (label, scenario, --set overrides)
    ("default poses", "poses", []),
    ("rotation in place [0, 0, 180]", "poses", ["scenario.poses=[[0,0,180]]"]),
    ("sideways shift [0, 0.15, 0]", "poses", ["scenario.poses=[[0,0.15,0]]"]),
    ("paper targets (2 mm)", "targets", []),
    ("default poses, triangle", "poses", ['plant.shape="triangle"', 'model.shape="triangle"']),
    ("default poses, hexagon", "poses", ['plant.shape="hexagon"', 'model.shape="hexagon"']),
    ("default poses, T", "poses", ['plant.shape="T"', 'model.shape="T"']),
    ("obstacles: a pose behind a wall of two", "poses",
     ["scenario.poses=[[0.3,0,0]]", "scenario.obstacles=[[0.15,-0.045,0.045],[0.15,0.045,0.045]]"]),
    ("obstacles: a pose between two 1.44 widths apart", "poses",
     ["scenario.poses=[[0.25,0,90]]", "scenario.obstacles=[[0.25,-0.085,0.02],[0.25,0.085,0.02]]"]),
    ("obstacles: the start boxed on three sides", "poses",
     ["scenario.poses=[[0.3,0,0]]", "scenario.obstacles=[[0.1,0,0.03],[0,0.11,0.03],[0,-0.11,0.03]]"]),
]
EXACT = ['plant.limit_surface="exact"']  # the exact limit surface over the footprint: not the model's plant
MUJOCO = ['plant.engine="mujoco"', 'plant.support="corners"']  # MuJoCo's box resting on its corners


def run(scenario: str, sets: list, planner: str, folder: Path) -> dict:
    cmd = [sys.executable, "-m", "pushslider_cg.run", "--scenario", scenario, "--no-plots", "--quiet",
           "--out", str(folder), "--set", f'scenario.planner="{planner}"']
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        last = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else f"exit {r.returncode}"
        last = last.removeprefix("error: ")
        return {"error": last[:110] + ("..." if len(last) > 110 else "")}
    return json.loads((folder / "summary.json").read_text())


def have_mujoco() -> bool:
    import importlib.util

    return importlib.util.find_spec("mujoco") is not None


def cell(s: dict) -> str:
    if "error" in s:
        return f"refused: {s['error'].removeprefix('error: ')}"
    t = s.get("completion_time_s")
    ok = "yes" if s.get("success") else "**no**"
    t_txt = "-" if t is None else f"{t:.1f} s"
    return f"{ok}, {t_txt}"


SAME_RUN = ("targets", "plant_mu_p", "m_mismatch", "plant_support", "perturb_y", "perturb_at_s")  # a pair's run conditions


def _planner_of(agg: dict) -> str:
    sc = agg.get("options", {}).get("base_config", {}).get("scenario", {})
    return sc.get("planner", "dubins")


def _rows(d: Path) -> dict:
    import csv

    with open(d / "runs.csv", newline="") as f:
        return {int(r["run"]): r for r in csv.DictReader(f)}


def sweep_section(dirs: list) -> list:
    """Each sweep's success (Wilson interval), time to the last goal and planning time; for a faces
    and a Dubins sweep of the same scenario and seed, the time ratio on the runs both finished."""
    if not dirs:
        return []
    out = ["", "## Sweeps", "",
           "| sweep | planner | plant | runs | success (95 % interval) | time to the last goal p50 / p90 | "
           "plan ms p50 / p90 / max | replan ms (max per run) p50 / p90 / max |",
           "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    aggs = {}
    for d in dirs:
        a = json.loads((d / "aggregate.json").read_text())
        aggs[d] = a
        s, c, pl = a["success"], a["completion_time_s"]["successful"], a["planning"]
        plant = a["options"]["base_config"]["plant"]
        pname = plant.get("engine", "quasistatic") + ("" if plant.get("engine") == "mujoco" else
                                                      f", {plant.get('limit_surface', 'ellipsoid')}")
        if a["options"].get("supports"):
            pname += f", supports {'/'.join(a['options']['supports'])}"
        ci = s["ci95"]
        pm, rm = pl.get("plan_ms", {}), pl.get("replan_ms_max", {})
        fmt3 = lambda m: "-" if not m.get("n") else f"{m['p50']:.0f} / {m['p90']:.0f} / {m['max']:.0f}"  # noqa: E731
        out.append(f"| `{d.name}` | {_planner_of(a)} | {pname} | {a['runs']} | {s['count']} / {a['runs']} = "
                   f"{100 * s['rate']:.1f} % ({100 * ci[0]:.1f}-{100 * ci[1]:.1f} %) | "
                   f"{c.get('p50', float('nan')):.1f} / {c.get('p90', float('nan')):.1f} s | {fmt3(pm)} | {fmt3(rm)} |")
    def plant_of(a):
        p = a["options"]["base_config"]["plant"]
        return p.get("engine"), p.get("limit_surface"), p.get("support")

    pairs = [(f, d) for f in dirs for d in dirs if _planner_of(aggs[f]) == "faces" and _planner_of(aggs[d]) == "dubins"
             and aggs[f]["scenario"] == aggs[d]["scenario"] and aggs[f]["options"]["seed"] == aggs[d]["options"]["seed"]
             and plant_of(aggs[f]) == plant_of(aggs[d])]
    for f, d in pairs:
        rf, rd = _rows(f), _rows(d)
        same = [k for k in rf if k in rd and all(rf[k].get(c) == rd[k].get(c) for c in SAME_RUN)]
        if not same:  # the same seed under another version's design: other goals, nothing to pair
            continue
        both = [k for k in same if rf[k]["success"] == "True" and rd[k]["success"] == "True"]
        ratio = np.array([float(rf[k]["completion_time_s"]) / float(rd[k]["completion_time_s"]) for k in both])
        tf = np.array([float(rf[k]["completion_time_s"]) for k in both])
        td = np.array([float(rd[k]["completion_time_s"]) for k in both])
        only_d = sum(1 for k in same if rd[k]["success"] != "True" and rf[k]["success"] == "True")
        only_f = sum(1 for k in same if rf[k]["success"] != "True" and rd[k]["success"] == "True")
        out += ["", f"Run by run, `{f.name}` against `{d.name}` ({len(same)} runs with the same goals, mismatches and "
                    f"pushes): {len(both)} runs both reached; time to the last goal faces / Dubins p50 "
                    f"{np.median(tf):.1f} / {np.median(td):.1f} s, p90 {np.percentile(tf, 90):.1f} / "
                    f"{np.percentile(td, 90):.1f} s; the ratio per run p50 {np.median(ratio):.2f}, p90 "
                    f"{np.percentile(ratio, 90):.2f}, max {ratio.max():.2f}; reached only with faces {only_d}, only "
                    f"with Dubins {only_f}."]
    out += ["", "Sweep folders: " + ", ".join(f"`{d}`" for d in dirs) + ". Planning times were measured with "
            "the sweep's two workers and other jobs sharing the 2-core machine."]
    for d in dirs:
        cmd = aggs[d].get("command", {}).get("shell")
        if cmd:
            out.append(f"- `{d.name}`: `{cmd}`")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("docs/results/faces.md"))
    ap.add_argument("--sweep", type=Path, action="append", default=[],
                    help="a sweep folder (runs.csv, aggregate.json) to report; repeat; a faces sweep and a Dubins "
                         "sweep of the same seed are also compared run by run")
    ap.add_argument("--no-runs", action="store_true", help="only the sweeps (keep the table of closed loops out)")
    ap.add_argument("--cache", type=Path, help="a JSON file of the closed loops' summaries: read when it exists, "
                                               "else written (to add sweeps without running the loops again)")
    args = ap.parse_args(argv)
    for d in args.sweep:
        if not (d / "aggregate.json").is_file() or not (d / "runs.csv").is_file():
            print(f"error: --sweep {d}: no aggregate.json / runs.csv there", file=sys.stderr)
            return 2
    rows = []
    if args.cache is not None and args.cache.is_file():
        rows = [tuple(r) for r in json.loads(args.cache.read_text())]
    with tempfile.TemporaryDirectory() as tmp:
        for i, (label, scenario, sets) in enumerate([] if args.no_runs or rows else CASES):
            d = run(scenario, sets, "dubins", Path(tmp) / f"d{i}")
            f = run(scenario, sets, "faces", Path(tmp) / f"f{i}")
            rectangle = not any("shape" in s for s in sets)
            e = run(scenario, sets + EXACT, "faces", Path(tmp) / f"e{i}") if rectangle else {"error": "n/a"}
            mj = run(scenario, sets + MUJOCO, "faces", Path(tmp) / f"m{i}") if rectangle and have_mujoco() \
                else {"error": "n/a"}
            rows.append((label, d, f, e, mj))
            print(f"{label}: dubins {cell(d)}; faces {cell(f)}; exact {cell(e)}; mujoco {cell(mj)}", file=sys.stderr)
    if args.cache is not None and not args.cache.is_file() and rows:
        args.cache.write_text(json.dumps(rows))
    cpu = platform.processor() or platform.machine()
    lines = [
        "# The face planner against the Dubins planner",
        "",
        f"Generated by `python tools/faces_results.py --out docs/results/faces.md"
        + "".join(f" --sweep {d}" for d in args.sweep) + f"` on {datetime.date.today()}, "
        f"{platform.system()} {platform.machine()} ({cpu}), {os.cpu_count()} cores, Python {platform.python_version()}.",
        "",
        "Closed loops on the quasi-static plant (ellipsoidal limit surface, and the exact one in the last column), "
        "FOM controller with OSQP, the run "
        "command's defaults (2 mm and 2 deg, v = 0.05 m/s, v_n_max = 0.1 m/s); only `scenario.planner` differs. "
        "Time: `completion_time_s`, the time the last goal was reached.",
        "",
        "| goals | dubins: success, time | faces: success, time | faces: switches | faces: final error | "
        "faces: initial plan | faces: replans | faces, exact limit surface | faces, MuJoCo (box on its corners) |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for label, d, f, e, mj in rows:
        ex = "-" if e.get("error") == "n/a" else cell(e)
        mx = "-" if mj.get("error") == "n/a" else cell(mj)
        if "error" in f:
            lines.append(f"| {label} | {cell(d)} | {cell(f)} | | | | | {ex} | {mx} |")
            continue
        fe = f.get("final_error") or {}
        err = f"{fe.get('position_m', float('nan')) * 1e3:.2f} mm" + (
            f", {fe['angle_deg']:.2f} deg" if fe.get("angle_deg") is not None else "")
        pm = (f.get("planning_ms") or {}).get("initial")
        lines.append(f"| {label} | {cell(d)} | {cell(f)} | {f.get('face_switches', '-')} | {err} | "
                     f"{'-' if pm is None else f'{pm:.0f} ms'} | {f.get('replans', 0)} | {ex} | {mx} |")
    lines += ["", "The exact limit surface (`plant.limit_surface = \"exact\"`, rectangles only) integrates the "
              "friction over the footprint's support points: a plant the controller was not derived from; the "
              "controller's estimate of c adapts (`[adapt]`), and the face plan is made again with it. MuJoCo: "
              "`plant.engine = \"mujoco\"`, `plant.support = \"corners\"` (the box on its four corners, "
              "docs/results/outside_the_model.md); at a switch the pusher is placed at its new contact with the "
              "slider at rest.",
              "", "Faces are numbered from 1 in the run's events and summary (`faces_used`); face 1 is the one "
              "the pusher starts on (the rectangle's face at x = -a/2).", ""]
    lines += sweep_section(args.sweep)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
