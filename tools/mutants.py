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

    python tools/mutants.py --no-baseline --seed-build ~/.cache/pushslider_cg --first-only --only obst_ act_
                                              # the issue-23 paths: 23 mutants, ~2.5 min

Every module of pushslider_cg has at least one mutant (the ``# ---- one per module`` block); the
``__init__`` files that only import are the exception.  NEEDS lists the mutants of modules that need
an optional package (reported "not run" without it, and not scored).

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
    # (targets_perturb_deg and line_perturb_no_deg of issue 15 are now one: every scenario's
    # perturbation and x0 go through scenarios._deg_to_rad_state)
    M("scenario_perturb_deg", "pushslider_cg/simulation/scenarios.py",
      "    x = np.array(v, float)\n    x[2] = math.radians(x[2])\n    return x",
      "    x = np.array(v, float)\n    return x",
      "perturbation and x0 theta not converted from degrees", ["tests/test_scenarios.py", "tests/test_targets_loop.py"]),
    M("targets_heading_raw", "pushslider_cg/simulation/scenarios.py",
      "        th = math.atan2(ty - x[1], tx - x[0])\n        return th + 2 * math.pi * round((x[2] - th) / (2 * math.pi))",
      "        th = math.atan2(ty - x[1], tx - x[0])\n        return th",
      "targets heading not unwrapped (raw atan2)", ["tests/test_targets_loop.py"]),
    M("sim_no_stop_after_step", "pushslider_cg/simulation/simulate.py",
      "        if step.left_face:\n            _left_face(log, x, t + h, step.why_left)\n            break\n", "",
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
    # ---- obstacle geometry, footprints that are not square (issue 23) -----------------
    M("obst_ab_swapped", "pushslider_cg/planning/obstacles.py",
      "np.abs(c * dx + s * dy) - a / 2, np.abs(-s * dx + c * dy) - b / 2",
      "np.abs(c * dx + s * dy) - b / 2, np.abs(-s * dx + c * dy) - a / 2",
      "clearance with a and b swapped", ["tests/test_obstacle_footprints.py"]),
    M("obst_no_rotation", "pushslider_cg/planning/obstacles.py",
      "    c, s = np.cos(X[2]), np.sin(X[2])\n    for i, (ox",
      "    c, s = np.ones_like(X[2]), np.zeros_like(X[2])\n    for i, (ox",
      "clearance of the footprint at theta = 0 whatever the heading", ["tests/test_obstacle_footprints.py"]),
    M("obst_rotation_transposed", "pushslider_cg/planning/obstacles.py",
      "np.abs(c * dx + s * dy) - a / 2, np.abs(-s * dx + c * dy) - b / 2",
      "np.abs(c * dx - s * dy) - a / 2, np.abs(s * dx + c * dy) - b / 2",
      "obstacle centre rotated into the body frame by +theta instead of -theta", ["tests/test_obstacle_footprints.py"]),
    M("obst_half_diagonal_circle", "pushslider_cg/planning/obstacles.py",
      "        out[i] = outside + inside - r", "        out[i] = np.hypot(dx, dy) - 0.5 * math.hypot(a, b) - r",
      "footprint taken as its circumscribed circle (half-diagonal radius)", ["tests/test_obstacle_footprints.py"]),
    M("obst_inside_sign", "pushslider_cg/planning/obstacles.py",
      "inside = np.minimum(np.maximum(bx, by), 0.0)", "inside = -np.minimum(np.maximum(bx, by), 0.0)",
      "depth inside the footprint counted as clearance (an overlap looks clear)", ["tests/test_obstacle_footprints.py"]),
    M("obst_inside_far_side", "pushslider_cg/planning/obstacles.py",
      "inside = np.minimum(np.maximum(bx, by), 0.0)", "inside = np.minimum(np.minimum(bx, by), 0.0)",
      "overlap depth to the farther side, not the nearest", ["tests/test_obstacle_footprints.py"]),
    M("obst_touch_is_collision", "pushslider_cg/planning/obstacles.py",
      "    return np.asarray(c) >= margin", "    return np.asarray(c) > margin",
      "touching (clearance = margin) counted as a violation", ["tests/test_obstacle_footprints.py"]),
    M("obst_cover_ab_swapped", "pushslider_cg/planning/obstacles.py",
      "    cx = np.array([-a / 4, a / 4, -a / 4, a / 4])\n    cy = np.array([-b / 4, -b / 4, b / 4, b / 4])",
      "    cx = np.array([-b / 4, b / 4, -b / 4, b / 4])\n    cy = np.array([-a / 4, -a / 4, a / 4, a / 4])",
      "cover circles of a b x a footprint", ["tests/test_obstacle_footprints.py"]),
    M("obst_summary_ab_swapped", "pushslider_cg/planning/obstacles.py",
      "    a, b = sc._slider.a, sc._slider.b", "    b, a = sc._slider.a, sc._slider.b",
      "run summary's clearance with a and b swapped", ["tests/test_obstacle_footprints.py"]),
    M("obst_point_goal_no_footprint", "pushslider_cg/planning/obstacles.py",
      "- r - min(a, b) / 2 for ox, oy, r in obstacles)", "- r for ox, oy, r in obstacles)",
      "a point goal checked without the footprint's inner circle", ["tests/test_obstacle_footprints.py"]),
    # ---- from the solver's answer to the plant (issue 23) ------------------------------
    # (not listed: dropping the bounds test of FOMController._fallback's "previous plan" is
    # equivalent, since every stored plan was clipped to the same bounds; likewise in C)
    M("act_no_clip", "pushslider_cg/mpc/fom.py",
      "        u_plan = np.clip(Us + u_bar, self.settings.u_lower[:, None], self.settings.u_upper[:, None])\n"
      "        self._last_plan",
      "        u_plan = Us + u_bar\n        self._last_plan",
      "the solved plan reaches the actuator unclipped", ["tests/test_actuation_path.py"]),
    M("act_clip_v_n_at_zero", "pushslider_cg/mpc/fom.py",
      "        u_plan = np.clip(Us + u_bar, self.settings.u_lower[:, None], self.settings.u_upper[:, None])\n"
      "        self._last_plan",
      "        u_plan = np.clip(Us + u_bar, [[0.0], [-self.settings.v_t_max]], self.settings.u_upper[:, None])\n"
      "        self._last_plan",
      "the plan clipped at v_n >= 0, not v_n_min", ["tests/test_actuation_path.py"]),
    M("act_nonfinite_point_used", "pushslider_cg/mpc/fom.py",
      "if r.ok and not (r.z is not None and np.all(np.isfinite(r.z)) and np.isfinite(r.cost)):",
      "if r.ok and not (r.z is not None and np.isfinite(r.cost)):",
      "a solved answer with a non-finite point is used", ["tests/test_actuation_path.py"]),
    M("act_nonfinite_cost_used", "pushslider_cg/mpc/fom.py",
      "if r.ok and not (r.z is not None and np.all(np.isfinite(r.z)) and np.isfinite(r.cost)):",
      "if r.ok and not (r.z is not None and np.all(np.isfinite(r.z))):",
      "a solved answer with a non-finite cost competes (and -inf wins)", ["tests/test_actuation_path.py"]),
    M("act_point_shape_unchecked", "pushslider_cg/mpc/fom.py",
      "        if r.ok and np.shape(r.z) != (t.nz,):", "        if False:",
      "a point of the wrong length reaches unpack (an exception out of control)", ["tests/test_actuation_path.py"]),
    M("act_backend_exception_escapes", "pushslider_cg/mpc/fom.py",
      "        except Exception as e:  # noqa: BLE001 - any backend fault becomes a failed family",
      "        except NotImplementedError as e:",
      "a backend's exception escapes control()", ["tests/test_actuation_path.py"]),
    M("act_fallback_zero_push", "pushslider_cg/mpc/fom.py",
      'u=np.array([s.v_n_min, 0.0]), family=None, fallback="v_n_min straight"',
      'u=np.array([0.0, 0.0]), family=None, fallback="v_n_min straight"',
      "the last-resort fallback commands v_n = 0, below v_n_min", ["tests/test_actuation_path.py"]),
    M("act_loop_no_input_check", "pushslider_cg/simulation/simulate.py",
      "        if u_cmd.shape != (2,) or not np.all(np.isfinite(u_cmd)):",
      "        if False:",
      "the run loop passes a non-finite input to the plant", ["tests/test_actuation_path.py"]),
    M("act_loop_no_shape_check", "pushslider_cg/simulation/simulate.py",
      "        if u_cmd.shape != (2,) or not np.all(np.isfinite(u_cmd)):",
      "        if not np.all(np.isfinite(u_cmd)):",
      "the run loop passes an input of the wrong shape to the plant", ["tests/test_actuation_path.py"]),
    M("act_miqp_bnb_no_clip", "pushslider_cg/miqp/controller.py",
      "        x_bar, u_bar = unpack(res.z, N)\n"
      "        u_plan = np.clip(Us + u_bar, self.settings.u_lower[:, None], self.settings.u_upper[:, None])",
      "        x_bar, u_bar = unpack(res.z, N)\n        u_plan = Us + u_bar",
      "the MIQP's branch-and-bound plan reaches the actuator unclipped", ["tests/test_actuation_path.py"]),
    M("act_c_no_clip", "pushslider_cg/embedded/csrc/pscg_fom.c",
      "c->plan[NU * n + k] = v < lo[k] ? lo[k] : (v > hi[k] ? hi[k] : v);", "c->plan[NU * n + k] = v;",
      "C: the solved plan reaches the actuator unclipped", ["tests/test_actuation_path.py"]),
    # ---- one per module (issue 23): the module, its plausible bug, the tests that should kill it
    M('angles_minus_pi', 'pushslider_cg/dynamics/angles.py',
      '    w = np.where(w == -math.pi, math.pi, w)\n',
      '',
      'wrap returns -pi, not pi (the half-open end)', ["tests/test_angle_wrap.py"]),
    M('ranges_open_low', 'pushslider_cg/dynamics/ranges.py',
      'above = x > self.lo if self.lo_open else x >= self.lo',
      'above = x >= self.lo',
      'an open lower end accepts its bound', ["tests/test_setting_ranges.py"]),
    M('trusted_group_writable', 'pushslider_cg/dynamics/trusted_build.py',
      '    if st.st_mode & (stat.S_IWGRP | stat.S_IWOTH):',
      '    if st.st_mode & stat.S_IWOTH:',
      'a group-writable library is trusted', ["tests/test_security.py"]),
    M('params_mean_radius_unit', 'pushslider_cg/dynamics/params.py',
      '    return quadrant / (A * B)',
      '    return quadrant / (a * b)',
      'mean radius over the full sides, not the half sides (c 4x small)', ["tests/test_module_mutants.py"]),
    M('geometry_area_twice', 'pushslider_cg/dynamics/geometry.py',
      '    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))',
      '    return float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))',
      'polygon area without the 1/2', ["tests/test_geometry.py"]),
    M('native_stamp_unchecked', 'pushslider_cg/dynamics/native.py',
      '    return words[:2] == _expected_stamp(gen_dir).split() and len(words) == 3 and \\\n        words[2] == trusted_build.file_sha256(lib)',
      '    return words[:2] == _expected_stamp(gen_dir).split() and len(words) == 3',
      'a library whose bytes changed since its build is loaded', ["tests/test_security.py"]),
    M('codegen_no_rewrite', 'pushslider_cg/dynamics/codegen.py',
      '        if not path.exists() or path.read_text() != f.text:',
      '        if not path.exists():',
      'a stale generated file is not rewritten', ["tests/test_module_mutants.py"]),
    M('cctl_fallback_names_swapped', 'pushslider_cg/embedded/ccontroller.py',
      'FALLBACKS = {0: None, 1: "previous plan", 2: "v_n_min straight"}',
      'FALLBACKS = {0: None, 1: "v_n_min straight", 2: "previous plan"}',
      'C fallback codes named the wrong way round', ["tests/test_ccontroller.py"]),
    M('miqp_auto_blocks', 'pushslider_cg/miqp/settings.py',
      '            return (1,) * N if N <= 3 else (1, 1, N - 2)',
      '            return (1,) * N if N <= 3 else (1, N - 1)',
      'auto blocks [1, N-1] instead of [1, 1, N-2]', ["tests/test_bnb.py"]),
    M('bnb_prune_strict', 'pushslider_cg/miqp/bnb.py',
      '            if lb >= threshold():\n                continue\n            sets',
      '            if lb > threshold() + 1.0:\n                continue\n            sets',
      'nodes pruned only when their bound exceeds the incumbent by 1 (no pruning)', ["tests/test_bnb.py", "tests/test_module_mutants.py"]),
    M('node_qp_step0_box', 'pushslider_cg/miqp/node_qp.py',
      '    M[0] = np.eye(NX)  # step 0 starts from the measured state (x_bar_0 enters the offset)\n',
      '',
      'reach box of step 0 through the linearisation of step 0', ["tests/test_bnb.py"]),
    M('perspective_box_min', 'pushslider_cg/miqp/perspective.py',
      'np.clip(-c / np.where(Pd > 0, Pd, 1.0), lo, hi), np.where(c > 0, lo, hi))',
      'np.clip(-c / np.where(Pd > 0, Pd, 1.0), lo, hi), np.where(c > 0, hi, lo))',
      'certified bound: linear term minimised at the wrong end of the box', ["tests/test_perspective.py"]),
    M('adapt_separation_used', 'pushslider_cg/mpc/adaptation.py',
      'or x_now.shape != (NX,) or u_prev[0] <= 0.0:',
      'or x_now.shape != (NX,) or u_prev[0] < 0.0:',
      'a tick at v_n = 0 (no push) used to estimate c', ["tests/test_adaptation.py"]),
    M('disturbance_world_frame', 'pushslider_cg/mpc/disturbance.py',
      '        return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], dth]) / _SCALE',
      '        return np.array([d[0], d[1], dth]) / _SCALE',
      'the residual in the world frame, not the slider\'s', ["tests/test_disturbance.py"]),
    M('disturbance_no_symmetry_prior', 'pushslider_cg/mpc/disturbance.py',
      'std = np.where(_SYMMETRIC_ZERO, check_positive("symmetry_std", symmetry_std), check_positive("prior_std", prior_std))',
      'std = np.where(_SYMMETRIC_ZERO, check_positive("prior_std", prior_std), check_positive("prior_std", prior_std))',
      'no symmetry in the prior: a turn learnt on a curve is put on v_n too', ["tests/test_disturbance.py"]),
    M('qp_disturbance_not_in_B', 'pushslider_cg/mpc/qp.py',
      '        self._B += B.reshape(NX, N, NU).transpose(1, 2, 0)[:, None]\n',
      '',
      'the disturbance in f at u* only, not in B', ["tests/test_disturbance.py"]),
    M('qp_disturbance_not_in_A', 'pushslider_cg/mpc/qp.py',
      '        self._A += A.reshape(NX, N, NX).transpose(1, 2, 0)[:, None]  # A[:, 4n + k] -> [n, k, r]\n',
      '',
      'the disturbance\'s change with the state (heading, contact) left out of A', ["tests/test_disturbance.py"]),
    M('qp_disturbance_after_shift', 'pushslider_cg/mpc/qp.py',
      '        self._lin()\n        self._add_disturbance()\n        if dp != 0.0:',
      '        self._lin()\n        if dp != 0.0:',
      'the disturbance added after the shift back to the nominal (its A not in the shift)',
      ["tests/test_disturbance.py"]),
    M('bnb_qp_no_deadline', 'pushslider_cg/miqp/bnb.py',
      '        s.deadline = None if self._no_point else self._deadline',
      '        s.deadline = None',
      'the QPs of the search not limited by the tick\'s deadline', ["tests/test_bnb.py"]),
    M('bnb_deadline_ignored', 'pushslider_cg/miqp/bnb.py',
      '        deadline = t0 + self.time_limit_s if deadline is None else float(deadline)',
      '        deadline = t0 + self.time_limit_s',
      'the tick\'s deadline ignored: the search has time_limit_s from its own start', ["tests/test_bnb.py"]),
    M('node_qp_time_limit_ignored', 'pushslider_cg/miqp/node_qp.py',
      '            self.solver.update_settings(time_limit=max(self.deadline - time.perf_counter(), 1e-5))\n',
      '',
      'a QP runs past the deadline (OSQP not given what is left of it)', ["tests/test_bnb.py"]),
    M('model_push_error_body_frame', 'pushslider_cg/dynamics/model.py',
      '    return ca.vertcat(_rotation(x[2]) @ e[0:2], e[2], 0)',
      '    return ca.vertcat(e[0:2], e[2], 0)',
      'the error per push not turned into the world frame', ["tests/test_disturbance.py"]),
    M('ccontroller_push_error_ignored', 'pushslider_cg/embedded/csrc/pscg_fom.c',
      '  if (add_push_error(c) != PSCG_FOM_OK) return PSCG_FOM_EMODEL;\n',
      '',
      'the C tick ignores settings.push_error', ["tests/test_disturbance.py"]),
    M('disturbance_no_steady_gate', 'pushslider_cg/mpc/disturbance.py',
      '        if not steady:\n            return self._skip()',
      '        if False:\n            return self._skip()',
      'periods whose input just changed are samples (a late actuator is learnt)', ["tests/test_disturbance.py"]),
    M('disturbance_no_window', 'pushslider_cg/mpc/disturbance.py',
      '        r = sum(w[0] for w in self._window)\n        phi = sum(w[1] for w in self._window)',
      '        r = self._window[-1][0]\n        phi = self._window[-1][1]',
      'one period per sample (sensor noise does not telescope)', ["tests/test_disturbance.py"]),
    M('disturbance_fixed_noise', 'pushslider_cg/mpc/disturbance.py',
      '        self.var += self.var_gain * (e * e - self.var)\n',
      '',
      'the residual weighed by the configured noise, never by its own variance', ["tests/test_disturbance.py"]),
    M('adapt_learn_before_solve', 'pushslider_cg/mpc/adaptation.py',
      '            self._pending = (self._last[0], self._last[1], x0)\n',
      '            self._pending = (self._last[0], self._last[1], x0)\n            self.learn()\n',
      'the period learnt inside control (the input then depends on whether learn is called)',
      ["tests/test_disturbance.py"]),
    M('qp_contact_at_nominal', 'pushslider_cg/mpc/qp.py',
      '        self._X[3, 1:] += dp\n',
      '',
      'steps n >= 1 linearised at the nominal contact (with the correction for the shifted one)',
      ["tests/test_disturbance.py", "tests/test_curved_qp.py"]),
    M('qp_contact_no_correction', 'pushslider_cg/mpc/qp.py',
      '            self._F[1:] -= self._A[1:, :, 3, :] * dp\n',
      '',
      'the shifted linearisation point not written back about the nominal', ["tests/test_curved_qp.py", "tests/test_fom.py"]),
    M('ccontroller_contact_at_nominal', 'pushslider_cg/embedded/csrc/pscg_fom.c',
      '  for (n = 1; n < N; ++n) c->X[NX * n + 3] += dp;\n',
      '',
      'the C tick linearises steps n >= 1 at the nominal contact', ["tests/test_ccontroller.py", "tests/test_disturbance.py"]),
    M('solvers_unknown_is_osqp', 'pushslider_cg/mpc/solvers/base.py',
      '    if name == "osqp":\n        from .osqp_backend',
      '    if name != "clarabel":\n        from .osqp_backend',
      'an unknown solver name silently gives OSQP', ["tests/test_actuation_path.py"]),
    M('osqp_any_status_ok', 'pushslider_cg/mpc/solvers/osqp_backend.py',
      '        ok = info.status_val == _SOLVED',
      '        ok = True',
      'an OSQP answer at max_iter used as solved', ["tests/test_actuation_path.py"]),
    M('clarabel_any_status_ok', 'pushslider_cg/mpc/solvers/clarabel_backend.py',
      '        ok = sol.status == clarabel.SolverStatus.Solved',
      '        ok = True',
      'a Clarabel answer at max_iter used as solved', ["tests/test_actuation_path.py", "tests/test_module_mutants.py"]),
    M('scaled_unscale_inverse', 'pushslider_cg/mpc/solvers/scaled.py',
      '        z = None if r.z is None else r.z * self._col',
      '        z = None if r.z is None else r.z / self._col',
      'scaled solution divided by the column units', ["tests/test_scaling.py"]),
    M('faces_segment_unclipped', 'pushslider_cg/planning/faces.py',
      'f = np.clip(np.einsum("ij,ij->i", p - a, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)',
      'f = np.einsum("ij,ij->i", p - a, d) / np.einsum("ij,ij->i", d, d)',
      'point-segment distance to the whole line', ["tests/test_faces.py"]),
    M('references_repeated_t', 'pushslider_cg/planning/references.py',
      '        bad = np.nonzero(np.diff(t) <= 0)[0]',
      '        bad = np.nonzero(np.diff(t) < 0)[0]',
      'a waypoint file with a repeated time accepted', ["tests/test_track.py"]),
    M('tracking_projection_unclipped', 'pushslider_cg/planning/tracking.py',
      '            f = float(np.clip((x[:2] - S[:2, a]) @ seg / L2, 0.0, 1.0))',
      '            f = float((x[:2] - S[:2, a]) @ seg / L2)',
      "path projection beyond the segment's ends", ["tests/test_planner.py", "tests/test_module_mutants.py"]),
    M('palette_off_by_one', 'pushslider_cg/report/palette.py',
      '    k = (steps or 1) - 1 + 2 * (len(parts) - 2)',
      '    k = (steps or 1) + 2 * (len(parts) - 2)',
      'family colour index off by one', ["tests/test_plots.py", "tests/test_module_mutants.py"]),
    M('progress_unclamped', 'pushslider_cg/report/progress.py',
      '        frac = min(max(done / max(total, 1), 0.0), 1.0)',
      '        frac = done / max(total, 1)',
      'progress bar beyond 100 %', ["tests/test_cli.py", "tests/test_module_mutants.py"]),
    M('outputs_suffix_off_by_one', 'pushslider_cg/report/outputs.py',
      'default.with_name(f"{default.name}-{i}")',
      'default.with_name(f"{default.name}-{i - 1}")',
      "second run's folder numbered -1, not -2", ["tests/test_run_outputs.py"]),
    M('run_files_face_from_1', 'pushslider_cg/report/run_files.py',
      '        return int(v) - 1\n',
      '        return int(v)\n',
      'faces read back from ticks.csv not renumbered from 0', ["tests/test_run_outputs.py", "tests/test_module_mutants.py"]),
    M('scene_heading_unwrapped', 'pushslider_cg/report/scene.py',
      '        return np.degrees(wrap(self.x[:, 2])) if len(self.x) else np.zeros(0)',
      '        return np.degrees(self.x[:, 2]) if len(self.x) else np.zeros(0)',
      'drawn heading not wrapped', ["tests/test_plots.py"]),
    M('sweep_plots_err_upper', 'pushslider_cg/report/sweep_plots.py',
      'lo.append(max(0.0, 100 * (b["success_rate"] - b["ci95"][0])))',
      'lo.append(100 * (b["success_rate"] - b["ci95"][1]))',
      'lower error bar from the upper end (negative yerr)', ["tests/test_run_outputs.py"]),
    M('track_plots_metres', 'pushslider_cg/report/track_plots.py',
      '    ax_d.plot(t, 1e3 * np.hypot(x[:, 0] - ref_xy[0]',
      '    ax_d.plot(t, np.hypot(x[:, 0] - ref_xy[0]',
      'distance to the reference drawn in m on a mm axis', ["tests/test_track.py", "tests/test_module_mutants.py"]),
    M('animation_no_last_frame', 'pushslider_cg/report/animation.py',
      '    times = np.arange(int(math.floor(t_end * fps + 1e-9)) + 1) / fps',
      '    times = np.arange(int(math.floor(t_end * fps + 1e-9))) / fps',
      'frames one short', ["tests/test_animation.py"]),
    M('plots_success_band_m', 'pushslider_cg/report/plots.py',
      'SUCCESS_Y_MM, SUCCESS_THETA_DEG = FINAL_Y_M * 1e3, FINAL_THETA_DEG',
      'SUCCESS_Y_MM, SUCCESS_THETA_DEG = FINAL_Y_M, FINAL_THETA_DEG',
      'success band in m on a mm axis', ["tests/test_plots.py", "tests/test_module_mutants.py"]),
    M('disturbance_push_deg', 'pushslider_cg/simulation/disturbances.py',
      '    a = np.array(v, float)\n    a[2] = math.radians(a[2])\n    return a',
      '    a = np.array(v, float)\n    return a',
      'push / noise theta not converted from degrees', ["tests/test_robustness.py"]),
    M('face_switch_move_unclipped', 'pushslider_cg/simulation/face_switching.py',
      'np.array([0.0, float(np.clip(rest / self.h, -v, v))])',
      'np.array([0.0, float(rest / self.h)])',
      'pusher relocation along a face faster than v_t_max', ["tests/test_faces.py", "tests/test_module_mutants.py"]),
    M('ident_gap_rule', 'pushslider_cg/simulation/identification.py',
      '        ok &= dt < 1.5 * np.median(dt[dt > 0])',
      '        ok &= dt < 15 * np.median(dt[dt > 0])',
      'time gaps of up to 15 periods kept', ["tests/test_identify.py", "tests/test_module_mutants.py"]),
    M('limit_surface_mu_p', 'pushslider_cg/simulation/limit_surface.py',
      '        self._W = params.mu_g * pr',
      '        self._W = params.mu_p * pr',
      "support friction from the pusher's mu_p", ["tests/test_limit_surface.py"]),
    M('mujoco_solimp_order', 'pushslider_cg/simulation/mujoco_plant.py',
      'not (0 < si[0] <= si[1] < 1)',
      'not (0 < si[0] < 1)',
      'solimp d0 > dwidth accepted', ["tests/test_mujoco_plant.py", "tests/test_module_mutants.py"]),
    M('plants_choice_unchecked', 'pushslider_cg/simulation/plants.py',
      '            if not (isinstance(value, str) and value in choices):',
      '            if not isinstance(value, str):',
      'unknown plant engine / limit surface / support accepted', ["tests/test_plants.py"]),
    M('track_speed_margin', 'pushslider_cg/simulation/track.py',
      '        if not mpc.v_n_min <= self.speed <= 0.9 * mpc.v_n_max:',
      '        if not mpc.v_n_min <= self.speed <= mpc.v_n_max:',
      'track speed up to v_n_max (no margin to correct)', ["tests/test_track.py"]),
    M('aggregate_wilson_centre', 'pushslider_cg/sweeps/aggregate.py',
      '    c = (p + z * z / (2 * n)) / d\n',
      '    c = p\n',
      'Wilson interval centred on p', ["tests/test_sweep.py"]),
    M('design_turn_deg', 'pushslider_cg/sweeps/design.py',
      '        head += math.radians(turn)',
      '        head += turn',
      "random targets' turns in degrees used as radians", ["tests/test_sweep.py"]),
    M('engines_extra_attempt', 'pushslider_cg/sweeps/engines.py',
      '                    if attempts[n] >= self.max_attempts:',
      '                    if attempts[n] > self.max_attempts:',
      'a failing run retried once more than max_attempts', ["tests/test_sweep_engines.py"]),
    M('rows_resume_cut', 'pushslider_cg/sweeps/rows.py',
      '                pos = start + i + 1\n',
      '                pos = start + i\n',
      'resume keeps the newline of the last whole row (a blank row)', ["tests/test_sweep.py", "tests/test_module_mutants.py"]),
    M('bench_warmup_kept', 'pushslider_cg/bench.py',
      '            keep = rep > 0 or i >= warmup',
      '            keep = True',
      'warm-up ticks counted in the benchmark', ["tests/test_bench.py", "tests/test_module_mutants.py"]),
    M('bench_c_units', 'pushslider_cg/bench_c.py',
      '    ms = np.asarray(t).ravel() * 1e3',
      '    ms = np.asarray(t).ravel() * 1e6',
      'C tick times in us labelled ms', ["tests/test_ccontroller.py", "tests/test_module_mutants.py"]),
    M('bench_planner_units', 'pushslider_cg/bench_planner.py',
      '    a = np.asarray(v) * 1e3',
      '    a = np.asarray(v) * 1e6',
      'planning times in us labelled ms', ["tests/test_real_inputs.py", "tests/test_module_mutants.py"]),
    M('build_path_swapped', 'pushslider_cg/build.py',
      '        if args.path == "generated":',
      '        if args.path == "model":',
      "build --path generated prints the model's path", ["tests/test_build_key.py", "tests/test_module_mutants.py"]),
    M('compare_worst_min', 'pushslider_cg/compare.py',
      '"worst": float(v.max()), "mean"',
      '"worst": float(v.min()), "mean"',
      "compare's worst gap is the smallest", ["tests/test_miqp.py", "tests/test_module_mutants.py"]),
    M('config_track_not_planned', 'pushslider_cg/config.py',
      '        planned = self.scenario_name == "track" or (',
      '        planned = self.scenario_name == "line" or (',
      "the track's planned reference not checked before the run", ["tests/test_config.py", "tests/test_module_mutants.py"]),
    M('identify_noise_deg', 'pushslider_cg/identify.py',
      '        noise = [n[0], n[1], math.radians(n[2]), n[3]]',
      '        noise = [n[0], n[1], n[2], n[3]]',
      'identification noise theta not converted from degrees', ["tests/test_identify.py", "tests/test_module_mutants.py"]),
    M('run_realtime_warning_unit', 'pushslider_cg/run.py',
      '    if med is None or h is None or med <= h * 1e3:',
      '    if med is None or h is None or med <= h:',
      'real-time warning compares ms with s', ["tests/test_run_outputs.py"]),
    M('sweep_mismatch_one', 'pushslider_cg/sweep.py',
      '        if not (math.isfinite(v) and 0 <= v < 1):',
      '        if not (math.isfinite(v) and 0 <= v <= 1):',
      'a mismatch of 100 % (a zero parameter) accepted', ["tests/test_user_errors.py", "tests/test_module_mutants.py"]),
    M('user_input_strict_ignored', 'pushslider_cg/user_input.py',
      '(value <= minimum if strict else value < minimum)',
      '(value < minimum)',
      'a strict option minimum accepted (--duration 0)', ["tests/test_user_errors.py", "tests/test_module_mutants.py"]),
    M('main_unknown_exit_1', 'pushslider_cg/__main__.py',
      '              file=sys.stderr)\n        return 2',
      '              file=sys.stderr)\n        return 1',
      'an unknown command exits 1, not 2', ["tests/test_cli.py", "tests/test_module_mutants.py"]),
    M("harness_rk4_half_step", "pushslider_cg/embedded/csrc/pscg_fom_harness.c",
      "    for (i = 0; i < 4; ++i) t[i] = x[i] + 0.5 * dt * k2[i];",
      "    for (i = 0; i < 4; ++i) t[i] = x[i] + 0.5 * dt * k1[i];",
      "C plant: RK4's third stage from k1, not k2", ["tests/test_ccontroller.py", "tests/test_module_mutants.py"]),
    M("cbench_results_every_repeat", "pushslider_cg/embedded/csrc/pscg_fom_bench.c",
      "      if (results && rep == 0) results[k] = r;", "      if (results && rep == 1) results[k] = r;",
      "C tick timing keeps the results of the second replay (none with one)", ["tests/test_ccontroller.py"]),
    M("free_contact_rides_the_edge", "pushslider_cg/planning/references.py",
      "    if free and turn_fraction < 1.0 and _converged(stats):",
      "    if False and free and turn_fraction < 1.0 and _converged(stats):",
      "the free contact's nominal without its second solve: sticking pushes on the cone's edge",
      ["tests/test_track.py"]),
    M("free_contact_margin_both_edges_one", "pushslider_cg/planning/free_contact.py",
      "    g = [ca.vec(up_gap - band + E[0, :]), ca.vec(down_gap - band + E[1, :])]",
      "    g = [ca.vec(up_gap - band + E[0, :]), ca.vec(down_gap + E[1, :])]",
      "the free contact's margin kept from the upper edge only", ["tests/test_track.py"]),
    M('init_lazy_not_renamed', 'pushslider_cg/__init__.py',
      '_RENAMED.get(name, name))',
      'name)',
      'the lazy API loses its renamed names', ["tests/test_api.py"]),
]


# mutants of modules that need an optional package: not run (and not scored) without it
NEEDS = {"clarabel_any_status_ok": "clarabel", "mujoco_solimp_order": "mujoco"}


def missing_package(m: Mutant) -> str | None:
    import importlib.util

    pkg = NEEDS.get(m.id)
    return pkg if pkg and importlib.util.find_spec(pkg) is None else None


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
    if missing_package(m):
        return {"id": m.id, "result": "not run", "test": f"needs {missing_package(m)}", "seconds": 0.0}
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
    applied = [r for r in rows if r["result"] not in ("not applied", "not run")]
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
    ap.add_argument("--seed-build", type=Path, default=None,
                    help="with --no-baseline: copy this build cache (e.g. ~/.cache/pushslider_cg) as the mutants' "
                         "starting build, so that an unmutated C library is not compiled again per mutant")
    a = ap.parse_args(argv)
    sel = [m for m in MUTANTS if a.only is None or any(m.id.startswith(p) for p in a.only)]
    if a.list:
        for m in sel:
            print(f"{m.id:30s} {m.file:46s} {m.why}  [{', '.join(m.tests)}]")
        return 0
    with tempfile.TemporaryDirectory(prefix="mutant-build-") as bb:
        base_build = Path(bb)
        deselect = []
        if a.seed_build is not None:
            if not a.seed_build.is_dir():
                print(f"error: --seed-build {a.seed_build}: not a folder", file=sys.stderr)
                return 2
            shutil.copytree(a.seed_build, base_build, symlinks=True, dirs_exist_ok=True)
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
