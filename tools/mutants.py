#!/usr/bin/env python3
"""Mutation probe: does the test suite catch plausible bugs?

Each mutant is one small, plausible bug (a text replacement that must match exactly once
in the current sources).  For each: the repository is copied to a temporary folder, the
bug applied there (and, for model.py, generated/ regenerated from the mutated model, so
the bug is consistent everywhere), and pytest run in the copy with its own build folder
(PUSHSLIDER_CG_BUILD: seeded from one baseline build, so compiled C is rebuilt exactly
when the mutant changes what it is built from).  First the test files mapped to the
mutant, with -x; only if they all pass, the rest of the suite.  A mutant is "caught"
by the first failing test, or "survived".

    python tools/mutants.py                   # all mutants; prints the table and the score
    python tools/mutants.py --only qp_ --list # select by id prefix / show the list
    python tools/mutants.py --out mutants.md  # also write the table (markdown)

Not part of CI: a run takes ~12 min on 2 busy cores (2026-12-15: the baseline suite 5.5 min,
then 33 mutants, each caught by its mapped files in 1-30 s; a survivor costs a whole suite
run).  The baseline (unmutated) suite runs first; tests failing there are deselected for
the mutants (and reported).
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PY = sys.executable
IGNORE = shutil.ignore_patterns(".git", ".venv*", "build", "runs", "__pycache__", "*.egg-info", ".pytest_cache",
                                "*.so", "*.o")


@dataclass
class Mutant:
    id: str
    file: str
    edits: list  # [(old, new)], each old must occur exactly once
    why: str
    tests: list = field(default_factory=list)  # test files run first (-x)


def M(id, file, old, new, why, tests, *more):
    return Mutant(id, file, [(old, new), *more], why, tests)


MUTANTS = [
    # ---- the reference planner and its tracking (issue 11) ---------------------------
    M("planner_rx_sign", "pushslider_cg/planning/planner.py",
      "    r_x = -VL[1] / VL[2]", "    r_x = VL[1] / VL[2]",
      "the Dubins point P on the wrong side of the centre", ["tests/test_planner.py"]),
    M("planner_turns_swapped", "pushslider_cg/planning/planner.py",
      'u = {"S": np.array([v, 0.0]), "L": np.array([v, -vt]), "R": np.array([v, vt])}',
      'u = {"S": np.array([v, 0.0]), "L": np.array([v, vt]), "R": np.array([v, -vt])}',
      "left and right turn inputs swapped", ["tests/test_planner.py"]),
    M("planner_flow_short", "pushslider_cg/planning/planner.py",
      "    body = flow(np.zeros((NX, K)), V, h)", "    body = flow(np.zeros((NX, K)), V, 0.99 * h)",
      "nominal samples 1 % short of the step's flow", ["tests/test_planner.py"]),
    # (not listed: dropping the max() in PathTracker.project is equivalent, since the search
    # grid starts at the previous tau)
    M("tracking_window_input", "pushslider_cg/planning/planner.py",
      "(1.0 - f) * self.Us[:, i0] + f * self.Us[:, i1]", "self.Us[:, i0]",
      "window input not blended at fractional tau", ["tests/test_planner.py"]),
    M("goals_counted_on_entry", "pushslider_cg/simulation/scenarios.py",
      "                if self.reference == \"path\" and f >= 1.0:\n                    break",
      "                if False:\n                    break",
      "path goals counted on entering the tolerance, not at the closest approach", ["tests/test_poses.py"]),
    M("goals_no_stall_replan", "pushslider_cg/simulation/scenarios.py",
      "            return f\"stalled (", "            return None and f\"stalled (",
      "no replan when the slider stalls", ["tests/test_poses.py"]),
    M("goals_last_needs_end", "pushslider_cg/simulation/scenarios.py",
      "                    tr.at_end or (tr.tau > tr.plan.t_end - 1.0 and not closing)))",
      "                    tr.at_end))",
      "last goal only counted once tau reaches the end of the nominal", ["tests/test_poses.py"]),
    # ---- the seven of issue 15 -------------------------------------------------------
    M("qp_lin_next_state", "pushslider_cg/mpc/qp.py",
      "self._X[:, 1:] = Xs[:, 1:self.N]", "self._X[:, 1:] = Xs[:, 2:self.N + 1]",
      "step n linearised at the nominal state of step n+1", ["tests/test_curved_qp.py", "tests/test_fom.py"]),
    M("qp_pys_shift", "pushslider_cg/mpc/qp.py",
      'self.block("pys")[:] = Xs[3, 1:]', 'self.block("pys")[:] = Xs[3, :-1]',
      "contact bounds use the p_y nominal of the previous step", ["tests/test_curved_qp.py", "tests/test_fom.py"]),
    M("targets_perturb_deg", "pushslider_cg/simulation/scenarios.py",
      "        d[2] = math.radians(d[2])\n        return d\n\n    # ---- goals",
      "        return d\n\n    # ---- goals",
      "targets perturbation applied without converting theta from degrees", ["tests/test_targets_loop.py"]),
    M("targets_heading_raw", "pushslider_cg/simulation/scenarios.py",
      "        th = math.atan2(ty - x[1], tx - x[0])\n        return th + 2 * math.pi * round((x[2] - th) / (2 * math.pi))",
      "        th = math.atan2(ty - x[1], tx - x[0])\n        return th",
      "targets heading not unwrapped (raw atan2)", ["tests/test_targets_loop.py"]),
    M("sim_no_stop_after_step", "pushslider_cg/simulation/simulate.py",
      "        if step.left_face:\n            _left_face(log, x, t + h)\n            break\n", "",
      "no stop after a plant step that leaves the face", ["tests/test_robustness.py"]),
    M("model_cone_rows_swapped", "pushslider_cg/dynamics/model.py",
      '"slide_up": (2,), "slide_down": (3,)', '"slide_up": (3,), "slide_down": (2,)',
      "slide-up and slide-down entries of MODE_CONE_ROWS swapped", ["tests/test_model_physics.py",
                                                                    "tests/test_curved_qp.py"]),
    Mutant("model_no_epsilon", "pushslider_cg/dynamics/model.py",
           [("        gamma_t * v_n - v_t + eps,\n", "        gamma_t * v_n - v_t,\n"),
            ("        v_t - gamma_b * v_n + eps,\n", "        v_t - gamma_b * v_n,\n")],
           "epsilon margin of the sliding rows dropped", ["tests/test_model_physics.py", "tests/test_curved_qp.py"]),
    # ---- model -----------------------------------------------------------------------
    M("model_metric_c", "pushslider_cg/dynamics/model.py",
      "ca.diag(ca.vertcat(1, 1, 1 / c**2))", "ca.diag(ca.vertcat(1, 1, 1 / c))",
      "limit-surface metric with 1/c instead of 1/c^2", ["tests/test_model_physics.py"]),
    M("model_slip_sign", "pushslider_cg/dynamics/model.py",
      "ca.vertcat(v_n, gamma_t * v_n), v_t - gamma_t * v_n, s)", "ca.vertcat(v_n, gamma_t * v_n), gamma_t * v_n - v_t, s)",
      "sliding up: p_y' with the wrong sign", ["tests/test_model_physics.py"]),
    M("model_separation_boundary", "pushslider_cg/dynamics/model.py",
      "is_sep = v_n <= 0", "is_sep = v_n < 0",
      "v_n = 0 counted as contact, not separation", ["tests/test_model_physics.py", "tests/test_plant.py"]),
    M("model_cone_edge_friction", "pushslider_cg/dynamics/model.py",
      "v_bot = M @ ca.vertcat(1, -mu_p)", "v_bot = M @ ca.vertcat(1, -0.9 * mu_p)",
      "lower motion-cone edge from a 10 % smaller friction coefficient", ["tests/test_model_physics.py"]),
    # ---- qp --------------------------------------------------------------------------
    M("qp_dyn_sign", "pushslider_cg/mpc/qp.py",
      "entry(row + r, ix(n) + k, -float(r == k), (-h, data.iA(n, j, r, k)))",
      "entry(row + r, ix(n) + k, -float(r == k), (h, data.iA(n, j, r, k)))",
      "dynamics rows: +h A instead of -h A", ["tests/test_curved_qp.py"]),
    M("qp_xbar0_sign", "pushslider_cg/mpc/qp.py",
      'rhs.append((1.0, data.offset["xbar0"] + r))', 'rhs.append((-1.0, data.offset["xbar0"] + r))',
      "first step from -x_bar_0", ["tests/test_curved_qp.py"]),
    M("qp_terminal_weight", "pushslider_cg/mpc/qp.py",
      "q + np.array(settings.Q_N)", "np.array(settings.Q_N)",
      "terminal weight without the stage weight", ["tests/test_curved_qp.py", "tests/test_fom.py"]),
    M("qp_contact_upper_sign", "pushslider_cg/mpc/qp.py",
      'up.add(settings.p_y_max, (-1.0, data.offset["pys"] + n - 1))',
      'up.add(settings.p_y_max, (1.0, data.offset["pys"] + n - 1))',
      "upper contact bound adds p_y* instead of subtracting it", ["tests/test_curved_qp.py"]),
    M("qp_cone_step0_state", "pushslider_cg/mpc/qp.py",
      "            for c in MODE_CONE_ROWS[MODES[j]]:\n                if n >= 1:",
      "            for c in MODE_CONE_ROWS[MODES[j]]:\n                if n >= 2:",
      "cone rows of step 1 lose their state term", ["tests/test_curved_qp.py"]),
    M("qp_first_step_py_sign", "pushslider_cg/mpc/qp.py",
      "out.append((-1.0, a, [(1.0, m + py), (-1.0, dyn)]))  # rhs - a.u <= hi",
      "out.append((1.0, a, [(1.0, m + py), (-1.0, dyn)]))  # rhs - a.u <= hi",
      "first-step check: the p_y half-plane flipped", ["tests/test_first_step.py"]),
    # ---- fom -------------------------------------------------------------------------
    M("fom_max_cost", "pushslider_cg/mpc/fom.py",
      "best = min(ok, key=lambda k: ok[k].cost)", "best = max(ok, key=lambda k: ok[k].cost)",
      "the most expensive family wins", ["tests/test_fom.py"]),
    M("fom_fallback_same_step", "pushslider_cg/mpc/fom.py",
      "        self._plan_step += 1\n", "",
      "fallback replays the plan's first input, not the next one", ["tests/test_fom.py"]),
    M("fom_skip_first_step_check", "pushslider_cg/mpc/fom.py",
      "results = {k: self.solve_family(k) if possible[k] else FIRST_STEP_INFEASIBLE for k in self.families}",
      "results = {k: self.solve_family(k) for k in self.families}",
      "first-step check ignored (every family solved)", ["tests/test_first_step.py"]),
    # ---- scenarios / simulate --------------------------------------------------------
    M("line_nominal_ahead", "pushslider_cg/simulation/scenarios.py",
      "self.velocity, N, h, t0=t)", "self.velocity, N, h, t0=t + h)",
      "line nominal one step ahead of the clock", ["tests/test_scenarios.py"]),
    M("line_perturb_no_deg", "pushslider_cg/simulation/scenarios.py",
      "        d[2] = math.radians(d[2])\n        return d\n\n    def before_tick",
      "        return d\n\n    def before_tick",
      "line perturbation without converting theta from degrees", ["tests/test_scenarios.py"]),
    M("sim_success_threshold", "pushslider_cg/simulation/simulate.py",
      "if not abs(err[1]) < FINAL_Y_M:", "if not abs(err[1]) < 10 * FINAL_Y_M:",
      "line success with a 1 cm instead of 1 mm final y error", ["tests/test_sweep.py", "tests/test_scenarios.py"]),
    M("sim_final_time", "pushslider_cg/simulation/simulate.py",
      "log.final_state, log.final_t = x, (len(log.ticks)) * h",
      "log.final_state, log.final_t = x, (len(log.ticks) - 1) * h",
      "final time one period early", ["tests/test_robustness.py", "tests/test_scenarios.py"]),
    M("plant_rk4_weights", "pushslider_cg/simulation/plant.py",
      "x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)", "x = x + dt / 6.0 * (k1 + 2 * k2 + k3 + 2 * k4)",
      "RK4 with the weights of k3 and k4 swapped", ["tests/test_plant.py"]),
    # ---- miqp ------------------------------------------------------------------------
    M("miqp_cone_not_switched", "pushslider_cg/miqp/bonmin.py",
      '                i = new_row("le", j, n, [(usrc(j, r), 1.0)])',
      '                i = new_row("on", j, n, [(usrc(j, r), 1.0)])',
      "motion-cone rows of every mode always on (not switched by their binary)",
      ["tests/test_miqp_independent.py", "tests/test_miqp.py"]),
    M("miqp_cutoff_sign", "pushslider_cg/miqp/controller.py",
      "self.problem.update(level=Jc * (1.0 + self.miqp.cutoff_rel))",
      "self.problem.update(level=Jc * (1.0 - 0.5))",
      "the FOM cutoff's box cut at half the FOM cost", ["tests/test_miqp.py"]),
    # ---- families / the C build -----------------------------------------------------
    M("families_m1_m2_swapped", "pushslider_cg/mpc/families.py",
      '"M1": ("slide_up",) + stick, "M2": ("slide_down",) + stick',
      '"M1": ("slide_down",) + stick, "M2": ("slide_up",) + stick',
      "the paper's M1 and M2 swapped (M1 slides down)", ["tests/test_fom.py", "tests/test_robustness.py"]),
    M("codegen_key_without_tables", "pushslider_cg/embedded/controller_codegen.py",
      '        "tables_sha256": _tables_digest(settings, families),\n', "",
      "C build key without the digest of the tables (issue 15's stale build)", ["tests/test_build_key.py"]),
    # ---- csrc (the C tick) -----------------------------------------------------------
    M("c_lin_next_state", "pushslider_cg/embedded/csrc/pscg_fom.c",
      "for (i = NX; i < NX * N; ++i) c->X[i] = Xs[i];", "for (i = NX; i < NX * N; ++i) c->X[i] = Xs[i + NX];",
      "C: step n linearised at the nominal state of step n+1", ["tests/test_curved_qp.py"]),
    M("c_pys_shift", "pushslider_cg/embedded/csrc/pscg_fom.c",
      "b[PSCG_FOM_OFF_PYS + n] = Xs[NX * (n + 1) + 3];", "b[PSCG_FOM_OFF_PYS + n] = Xs[NX * n + 3];",
      "C: contact bounds use the p_y nominal of the previous step", ["tests/test_curved_qp.py"]),
    M("c_best_family", "pushslider_cg/embedded/csrc/pscg_fom.c",
      "if (best < 0 || r->cost[f] < r->cost[best]) best = f;", "if (best < 0 || r->cost[f] > r->cost[best]) best = f;",
      "C: the most expensive family wins", ["tests/test_ccontroller.py"]),
    M("c_fallback_step", "pushslider_cg/embedded/csrc/pscg_fom.c",
      "  c->fallbacks++;\n  c->plan_step++;\n", "  c->fallbacks++;\n",
      "C: fallback replays the plan's first input", ["tests/test_ccontroller.py"]),
]


def copy_repo(dst: Path) -> None:
    shutil.copytree(REPO, dst, ignore=IGNORE, symlinks=True)


def apply(m: Mutant, root: Path) -> None:
    path = root / m.file
    text = path.read_text()
    for old, new in m.edits:
        n = text.count(old)
        if n != 1:
            raise ValueError(f"{m.id}: pattern occurs {n} times in {m.file}: {old[:60]!r}")
        text = text.replace(old, new)
    path.write_text(text)


def env_for(root: Path, build: Path) -> dict:
    env = dict(os.environ)
    env.update(PYTHONPATH=str(root), PUSHSLIDER_CG_BUILD=str(build), PUSHSLIDER_CG_GENERATED=str(root / "generated"),
               PYTHONDONTWRITEBYTECODE="1", MPLBACKEND="Agg")
    return env


def pytest(root: Path, env: dict, args: list, timeout: float) -> tuple[int, str, float]:
    t0 = time.perf_counter()
    try:
        # every test, the slow ones too (the default run leaves them out; some catch mutants)
        p = subprocess.run([PY, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-rfE", "-m", "slow or not slow", *args],
                           cwd=root, env=env,
                           capture_output=True, text=True, timeout=timeout)
        out, rc = p.stdout + p.stderr, p.returncode
    except subprocess.TimeoutExpired as e:
        out, rc = (e.stdout or "") if isinstance(e.stdout, str) else "", -9
    return rc, out, time.perf_counter() - t0


def first_failure(out: str) -> str | None:
    m = re.search(r"^(?:FAILED|ERROR) (\S+)", out, re.M)
    return m.group(1) if m else None


def regenerate(root: Path, env: dict) -> None:
    p = subprocess.run([PY, "build_codegen.py", "--no-compile"], cwd=root, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"build_codegen failed: {p.stderr[-500:]}")


def all_test_files(root: Path) -> list:
    return sorted(str(p.relative_to(root)) for p in (root / "tests").glob("test_*.py"))


def run_mutant(m: Mutant, base_build: Path, deselect: list, timeout: float, first_only: bool = False) -> dict:
    with tempfile.TemporaryDirectory(prefix=f"mutant-{m.id}-") as tmp:
        root, build = Path(tmp) / "repo", Path(tmp) / "build"
        copy_repo(root)
        shutil.copytree(base_build, build, symlinks=True)
        try:
            apply(m, root)
        except ValueError as e:
            return {"id": m.id, "result": "not applied", "test": str(e), "seconds": 0.0}
        env = env_for(root, build)
        if m.file.endswith("model.py"):
            regenerate(root, env)
        desel = [a for d in deselect for a in ("--deselect", d)]
        first = [t for t in m.tests if (root / t).exists()]
        total = 0.0
        rest = [] if first_only else [t for t in all_test_files(root) if t not in first]
        for stage in (first, rest):
            if not stage:
                continue
            rc, out, dt = pytest(root, env, ["-x", *desel, *stage], timeout)
            total += dt
            if rc == -9:
                return {"id": m.id, "result": "caught", "test": "timeout", "seconds": total}
            if rc not in (0, 5):
                return {"id": m.id, "result": "caught", "test": first_failure(out) or f"pytest exit {rc}",
                        "seconds": total, "stage": 1 if stage is first else 2}
        return {"id": m.id, "result": "survived", "test": "", "seconds": total}


def baseline(base_build: Path, timeout: float) -> tuple[list, float, str]:
    """Run the unmutated suite in a copy (building the C once); returns (failing tests, seconds, tail)."""
    with tempfile.TemporaryDirectory(prefix="mutant-baseline-") as tmp:
        root = Path(tmp) / "repo"
        copy_repo(root)
        rc, out, dt = pytest(root, env_for(root, base_build), [], timeout)
        fails = re.findall(r"^(?:FAILED|ERROR) (\S+)", out, re.M)
        return fails, dt, out.strip().splitlines()[-1] if out.strip() else ""


def table(rows: list, mutants: dict) -> str:
    lines = ["| mutant | bug | result | caught by |", "| --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| `{r['id']}` | {mutants[r['id']].why} ({mutants[r['id']].file.split('/')[-1]}) | "
                     f"{r['result']} | {r['test'] and '`' + r['test'] + '`'} |")
    applied = [r for r in rows if r["result"] != "not applied"]
    caught = sum(r["result"] == "caught" for r in applied)
    lines.append("")
    lines.append(f"score: {caught} / {len(applied)} caught = {100.0 * caught / max(len(applied), 1):.1f} %")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", nargs="*", default=None, help="run the mutants whose id starts with one of these")
    ap.add_argument("--list", action="store_true", help="list the mutants and exit")
    ap.add_argument("--no-baseline", action="store_true", help="skip the unmutated suite run")
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds per pytest run (default 900)")
    ap.add_argument("--first-only", action="store_true",
                    help="run only each mutant's mapped test files (a quick look; survivors may be caught later)")
    ap.add_argument("--out", type=Path, default=None, help="also write the table here (markdown)")
    a = ap.parse_args(argv)
    sel = [m for m in MUTANTS if a.only is None or any(m.id.startswith(p) for p in a.only)]
    if a.list:
        for m in sel:
            print(f"{m.id:28s} {m.file:34s} {m.why}")
        return 0
    with tempfile.TemporaryDirectory(prefix="mutant-build-") as bb:
        base_build = Path(bb)
        deselect = []
        if not a.no_baseline:
            deselect, dt, tail = baseline(base_build, a.timeout)
            print(f"baseline suite: {tail} ({dt:.0f} s); failing there, deselected: {deselect or 'none'}", flush=True)
        rows = []
        for m in sel:
            r = run_mutant(m, base_build, deselect, a.timeout, a.first_only)
            rows.append(r)
            print(f"{r['id']:28s} {r['result']:11s} {r['test']} ({r['seconds']:.0f} s)", flush=True)
    text = table(rows, {m.id: m for m in MUTANTS})
    print("\n" + text)
    if a.out:
        a.out.write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
