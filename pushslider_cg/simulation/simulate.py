"""Closed loop: a controller around the hybrid plant, tick by tick, and its metrics."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..dynamics.angles import angle_diff
from .plant import Plant


@dataclass
class Tick:
    """One control period of a run: time t [s], true state x (4,) [x m, y m, theta rad, p_y m],
    input u (2,) [v_n, v_t] m/s held over [t, t + h), winning family, plant mode, controller
    time tick_s [s], per-family costs, fallback; x_meas, u_cmd with disturbances on."""

    t: float
    x: np.ndarray  # true state at the start of the tick (after pushes and scripted events)
    u: np.ndarray  # input the plant got over the tick
    family: str  # winning family or "fallback"
    plant_mode: str
    tick_s: float  # controller time for this tick
    costs: dict
    fallback: str | None = None
    x_meas: np.ndarray | None = None  # what the controller saw, when disturbances are on
    u_cmd: np.ndarray | None = None  # what the controller commanded, when disturbances are on
    nominal_s: float = 0.0  # time to make this tick's nominal (tracking, and any replan)
    face: int = 0  # the face the pusher is on (its index in the shape's faces; p_y is on it)
    learn_s: float = 0.0  # the controller's learning after the input went out (``learn``), apart from tick_s


# Why a run stopped: RunLog.stop_code (stable, for tables) and stop_reason (for people).
STOP_CODES = ("duration", "targets_reached", "left_face", "diverged", "measurement_non_finite",
              "input_non_finite")


@dataclass
class RunLog:
    """A closed-loop run (``run_closed_loop``): ticks (list of Tick), events [(t s, text)],
    stop_code / stop_reason (why it ended: STOP_CODES), final_state (4,) and final_t [s],
    contact_lost; ``array("tick_s")`` gathers one Tick attribute over the run."""

    scenario: str
    ticks: list = field(default_factory=list)
    events: list = field(default_factory=list)  # (t, text)
    stop_reason: str = "duration"
    final_state: np.ndarray | None = None
    final_t: float = 0.0
    contact_lost: bool = False
    stop_code: str = "duration"
    disturbance: dict | None = None  # settings and the pushes applied, when disturbances are on
    plant_s: list = field(default_factory=list)  # wall time of each plant.step (the simulator, apart from the tick)
    plant: str = ""  # which plant ran (PlantSettings.label), set by the caller

    def array(self, attr: str) -> np.ndarray:
        return np.array([getattr(k, attr) for k in self.ticks])

    def stop(self, code: str, reason: str, t: float | None = None) -> None:
        self.stop_code, self.stop_reason = code, reason
        if t is not None:
            self.events.append((t, reason))


def _fmt(v) -> str:
    return "[" + ", ".join(f"{e:.4g}" for e in np.asarray(v, float)) + "]"


class RecordingController:
    """Wraps a controller and keeps every (x0, Xs, Us) it was asked about, so that the
    ticks of a closed-loop run can be replayed (benchmarks, agreement tests)."""

    def __init__(self, inner):
        self.inner, self.settings, self.calls = inner, inner.settings, []

    def control(self, x0, Xs, Us):
        self.calls.append((np.array(x0, float), np.array(Xs, float), np.array(Us, float)))
        return self.inner.control(x0, Xs, Us)


def tick_count(duration: float, h: float) -> int:
    """Control ticks of a run of ``duration`` s at period ``h`` s: enough whole periods to
    cover the duration (5.0 s at 30 ms: 167 ticks, 5.01 s simulated); a duration that is a
    whole number of periods up to rounding (6.0 s at 30 ms) gives exactly that number."""
    n = duration / h
    return max(1, int(math.ceil(n - 1e-9 * max(1.0, n))))


def _left_face(log: "RunLog", x: np.ndarray, t: float, why: str = "") -> None:
    log.contact_lost = True
    log.stop("left_face", f"contact left the face ({why or f'|p_y| = {abs(x[3]):.4f} m > b/2'})", t)


def run_closed_loop(scenario, controller, plant: Plant, substeps: int = 10, progress=None,
                    disturbance=None) -> RunLog:
    """Simulate until the scenario is done, contact is lost, or its duration ends.

    scenario: from ``make_scenario``; controller: anything with ``settings`` (N, h) and
    ``control(x0 (4,), Xs (4, N+1), Us (2, N))`` returning an object with ``u`` (2,) m/s
    (``FOMController``, ``CFOMController``, the MIQP); plant: a ``Plant`` (its params may
    differ from the controller's model); substeps: RK4 sub-steps per period h; progress:
    called as ``progress(k, n_ticks, t, x)`` after each tick.  The run has
    ``tick_count(duration, h)`` ticks at most.  Returns a ``RunLog``: ``ticks`` (one
    ``Tick`` per period: time t s, state x (4,) [x m, y m, theta rad, p_y m], input u (2,)
    m/s, winning family, plant mode, controller time tick_s), ``events``, ``stop_code`` /
    ``stop_reason``, ``final_state`` (4,) and ``final_t`` s.

    ``disturbance``: a ``disturbances.DisturbanceSettings`` (measurement noise, actuation
    delay, random pushes; deterministic given its seed) or None.  The run stops, with
    the reason in ``RunLog.stop_reason`` / ``stop_code``, when the contact leaves the face
    (|p_y| > b/2 of the plant, also after a push or scripted perturbation), the plant
    state stops being finite, the measured state is not finite, or the controller
    returns a non-finite input: no such state or input ever reaches the controller or
    the plant.
    """
    if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or substeps < 1:
        raise ValueError(f"substeps must be an integer >= 1, got {substeps!r}")
    h, N = controller.settings.h, controller.settings.N
    dist = None
    if disturbance is not None and getattr(disturbance, "active", True):
        dist = disturbance.start(h, scenario.duration)
    if hasattr(scenario, "attach"):  # a planned reference must respect the controller's model
        scenario.attach(getattr(controller, "slider", None), controller.settings, getattr(controller, "model_now", None))
    scenario.reset()
    x = scenario.initial_state()
    if hasattr(scenario, "prepare"):
        scenario.prepare(x)  # plan before the first tick
    log = RunLog(scenario.name)
    learn = getattr(controller, "learn", None)  # an adapting controller's estimate update (adaptation.py)
    n_ticks = tick_count(scenario.duration, h)
    for k in range(n_ticks):
        t = k * h
        if dist is not None:
            x, pushes = dist.push(t, x)
            log.events.extend((t, e) for e in pushes)
        x, event = scenario.before_tick(t, x)
        if event:
            log.events.append((t, event))
        if scenario.done():
            log.stop("targets_reached", "all goals reached")
            break
        if abs(x[3]) > 0.5 * plant.params.b:  # (the active face's, in a face-switching run) e.g. a push or the scripted perturbation moved it off
            _left_face(log, x, t)
            break
        x_meas = x if dist is None else dist.measure(x)
        if not np.all(np.isfinite(x_meas)):
            log.stop("measurement_non_finite", f"measured state is not finite: {_fmt(x_meas)}", t)
            break
        t_nom = time.perf_counter()
        Xs, Us = scenario.nominal(t, x_meas, N, h)
        t0 = time.perf_counter()
        res = controller.control(x_meas, Xs, Us)
        tick_s = time.perf_counter() - t0
        nominal_s = t0 - t_nom
        u_cmd = np.asarray(res.u, float)
        if u_cmd.shape != (2,) or not np.all(np.isfinite(u_cmd)):
            log.stop("input_non_finite", f"controller returned a non-finite input: {u_cmd.tolist()}", t)
            break
        u = u_cmd if dist is None else dist.actuate(u_cmd)
        t_plant = time.perf_counter()
        step = plant.step(x, u, h, substeps)
        log.plant_s.append(time.perf_counter() - t_plant)
        learn_s = 0.0
        if learn is not None:  # while the plant moves: off the measurement-to-input path
            t_learn = time.perf_counter()
            learn()
            learn_s = time.perf_counter() - t_learn
        log.ticks.append(Tick(t, x.copy(), u.copy(), res.family or "fallback", step.mode, tick_s,
                              res.costs, res.fallback,
                              None if dist is None else np.array(x_meas, float),
                              None if dist is None else u_cmd.copy(), nominal_s,
                              getattr(getattr(plant, "contact", None), "face", 0), learn_s))
        x = step.x
        if progress:
            progress(k + 1, n_ticks, t + h, x)
        if step.diverged:
            log.stop("diverged", "state became non-finite", t + h)
            break
        if step.left_face:
            _left_face(log, x, t + h, step.why_left)
            break
    log.final_state, log.final_t = x, (len(log.ticks)) * h
    if dist is not None:
        log.disturbance = dist.report()
    return log


def _percentiles(values_s: np.ndarray) -> dict:
    if values_s.size == 0:
        return {"median": None, "p95": None, "max": None}
    ms = values_s * 1e3
    return {"median": float(np.median(ms)), "p95": float(np.percentile(ms, 95)), "max": float(ms.max())}


def _max_abs(v: np.ndarray) -> float | None:
    v = np.abs(v[np.isfinite(v)])
    return float(v.max()) if v.size else None


def _counts(values) -> dict:
    out: dict = {}
    for v in values:
        out[v] = out.get(v, 0) + 1
    return dict(sorted(out.items()))


# The line scenario's success rule (``summarize``; drawn in errors.png by ``plots``).
SETTLE_Y_M, SETTLE_THETA_DEG = 0.002, 2.0  # settled: within this band from some time on
FINAL_Y_M, FINAL_THETA_DEG = 0.001, 1.0  # success: the final error within this band


def line_success_rule(settle_y=SETTLE_Y_M, settle_theta_deg=SETTLE_THETA_DEG) -> str:
    return (f"the perturbation happened and the slider settled after it (|y| < {settle_y * 1e3:g} mm and "
            f"|theta| < {settle_theta_deg:g} deg from some time on to the end), the final error is "
            f"|y| < {FINAL_Y_M * 1e3:g} mm and |theta| < {FINAL_THETA_DEG:g} deg, the contact stayed on the face "
            f"and the run lasted its full duration")


def summarize(log: RunLog, scenario, mode: str, solver: str, settle_y=SETTLE_Y_M,
              settle_theta_deg=SETTLE_THETA_DEG) -> dict:
    """The metrics of a run as a JSON-ready dict (what ``run`` writes to summary.json).

    log: the ``RunLog`` of ``run_closed_loop``; scenario: the scenario it ran; mode, solver:
    labels.  Common keys: stop_reason / stop_code, contact_lost, ticks, time_s (simulated, s),
    tick_ms (controller time per tick, measurement to input: median, p95, max, ms), learn_ms
    (an adapting controller's estimate update after the input, the same percentiles), family_counts,
    plant_mode_counts, fallbacks, events, max_abs_p_y_m, success.  Line: final_error
    (x m, y m, theta_deg against the reference [v t, 0, 0, 0]), perturbed_at_s,
    settle_time_s (after the perturbation; None if it never settled or never happened),
    success_rule (in words) and success_unmet (the parts of the rule that failed).
    """
    xs = np.array([k.x for k in log.ticks] + [log.final_state])
    ts = np.array([k.t for k in log.ticks] + [log.final_t])
    s = {
        "scenario": scenario.name, "mode": mode, "solver": solver,
        "stop_reason": log.stop_reason, "stop_code": log.stop_code, "contact_lost": log.contact_lost,
        "ticks": len(log.ticks), "time_s": float(log.final_t),
        "tick_ms": _percentiles(log.array("tick_s")),
        "plant_step_ms": _percentiles(np.asarray(log.plant_s)),  # the simulator's time per period, apart from the tick
        "family_counts": _counts(k.family for k in log.ticks),
        "plant_mode_counts": _counts(k.plant_mode for k in log.ticks),
        "fallbacks": sum(1 for k in log.ticks if k.fallback),
        "events": [{"t": round(t, 4), "what": e} for t, e in log.events],
        "max_abs_p_y_m": _max_abs(xs[:, 3]),
    }
    learn = log.array("learn_s") if log.ticks else np.zeros(0)
    if learn.any():  # an adapting controller: its estimate's update, after the input went out
        s["learn_ms"] = _percentiles(learn)
    if log.disturbance is not None:
        s["disturbance"] = log.disturbance
    if scenario.name == "line":
        ref = scenario.reference(log.final_t)
        err = log.final_state - ref
        err[2] = angle_diff(log.final_state[2], ref[2])  # on the circle: 360 deg is no error
        s["final_error"] = {"x": float(err[0]), "y": float(err[1]), "theta_deg": math.degrees(err[2])}
        settle = None
        if scenario.perturbed_at is not None and ts[-1] > scenario.perturbed_at:
            after = ts > scenario.perturbed_at
            ok = (np.abs(xs[:, 1]) < settle_y) & (np.abs(np.degrees(angle_diff(xs[:, 2], ref[2]))) < settle_theta_deg)
            idx = np.where(after)[0]
            # first index after the perturbation from which ok holds to the end
            bad = idx[~ok[idx]]
            first = idx[0] if bad.size == 0 else bad[-1] + 1
            if first < len(ts) and after[first] and ok[first:].all():
                settle = float(ts[first] - scenario.perturbed_at)
        s["perturbed_at_s"] = scenario.perturbed_at
        s["perturbation_applied"] = scenario.perturbed_at is not None
        s["settle_time_s"] = settle
        unmet = []
        if scenario.perturbed_at is None:
            unmet.append(f"the perturbation never happened (the slider never reached x = "
                         f"{scenario.perturb_at_x:g} m)")
        elif settle is None:
            unmet.append("the slider did not settle after the perturbation")
        if not abs(err[1]) < FINAL_Y_M:
            unmet.append(f"final |y| = {abs(err[1]) * 1e3:.3g} mm, not < {FINAL_Y_M * 1e3:g} mm")
        if not abs(math.degrees(err[2])) < FINAL_THETA_DEG:
            unmet.append(f"final |theta| = {abs(math.degrees(err[2])):.3g} deg, not < {FINAL_THETA_DEG:g} deg")
        if log.contact_lost:
            unmet.append("the contact left the face")
        elif log.stop_code != "duration":
            unmet.append(f"the run stopped early ({log.stop_reason})")
        s["success_rule"] = line_success_rule(settle_y, settle_theta_deg)
        s["success_unmet"] = unmet
        s["success"] = not unmet
    elif scenario.name == "track":  # a user's reference: errors against it, lag, clearance (track.py)
        from .track import track_summary

        s.update(track_summary(log, scenario))
    else:
        s.update(goal_summary(log, scenario))
    return s


def perturbation_requested(scenario) -> bool:
    """Whether the configuration of a targets / poses / track scenario asks for its scripted
    perturbation: a non-zero jump, or a time ``perturb_at_s`` > 0 set for it."""
    return bool(any(scenario.perturbation)) or scenario.perturb_at_s > 0


def perturbation_part(log: RunLog, scenario) -> tuple[dict, list]:
    """The summary's perturbation fields (``perturbation_applied`` among them) and, when the
    perturbation asked for never happened, the unmet part of the success rule."""
    requested, applied = perturbation_requested(scenario), scenario.perturbed_at is not None
    unmet = []
    if requested and not applied:
        unmet.append(f"the perturbation asked for at perturb_at_s = {scenario.perturb_at_s:g} s was never applied "
                     f"(the run ended at t = {log.final_t:.2f} s)")
    return {"perturbation_requested": requested, "perturbation_applied": applied,
            "perturbed_at_s": scenario.perturbed_at}, unmet


def _plan_finish(scenario, t_end: float) -> str:
    """``; its plan reaches the last goal at t = 109.6 s`` when the last plan ends after t_end."""
    if not getattr(scenario, "plans", None):
        return ""
    t0, plan = scenario.plans[-1]
    finish = t0 + plan.t_end
    return f"; its plan reaches the last goal at t = {finish:.1f} s" if finish > t_end + 1e-9 else ""


def goal_success_rule(scenario) -> str:
    tol = f"{scenario.tolerance * 1e3:g} mm" + (
        f" and {scenario.angle_tolerance_deg:g} deg" if scenario.name == "poses" else "")
    return (f"every goal reached in order within {tol} (the last at rest), the contact stayed on the face, "
            f"no obstacle was hit" + (", the perturbation asked for was applied" if perturbation_requested(scenario)
                                      else ""))


def goal_summary(log: RunLog, scenario) -> dict:
    """The targets / poses part of the summary: each goal, the planning, the rest error."""
    goals = scenario.goals
    rows = []
    for i, g in enumerate(goals):
        rec = scenario.goal_log[i]
        row = {"goal": [g.xy[0], g.xy[1]] + ([] if g.theta is None else [math.degrees(g.theta)]),
               "reached": rec is not None, "t_s": None if rec is None else round(rec[0], 4),
               "position_error_m": None if rec is None else rec[1]}
        if g.theta is not None:
            row["angle_error_deg"] = None if rec is None else rec[2]
        rows.append(row)
    n_done = len(scenario.reached)
    out = {"reference": scenario.reference, "goals": rows, "goals_reached": n_done,
           "tolerance_m": scenario.tolerance, "perturbed_at_s": scenario.perturbed_at,
           "completion_time_s": round(scenario.reached[-1], 4) if n_done == len(goals) else None}
    if scenario.name == "targets":
        out["targets"] = [list(t) for t in scenario.targets]
        out["targets_reached"] = n_done
        out["targets_reached_at_s"] = [round(t, 4) for t in scenario.reached]
    else:
        out["poses"] = [list(p) for p in scenario.poses]
        out["angle_tolerance_deg"] = scenario.angle_tolerance_deg
    # where the run ended, against the goal it was heading for (the last one when all were reached)
    i = min(n_done, len(goals) - 1)
    xf = log.final_state
    if xf is not None and np.all(np.isfinite(xf[:3])):
        pos, ang = scenario._goal_error(xf, i)
        out["final_distance_m"] = float(pos)
        out["final_error"] = {"goal": i + 1, "position_m": float(pos), "angle_deg": ang,
                              "at_rest": bool(n_done == len(goals))}
    else:
        out["final_distance_m"], out["final_error"] = None, None
    out.update(planning_summary(log, scenario))
    route = getattr(scenario, "route", None)
    if route is not None:  # planner = "faces": the face switches made (faces numbered from 1, as printed)
        out["planner"] = "faces"
        out["face_switches"] = len(route.switches)
        out["faces_used"] = sorted({f + 1 for _, f in route.faces} | {1})
        out["switch_times_s"] = [round(t, 4) for t, _, _ in route.switches]
    if getattr(scenario, "obstacles", ()):  # the smallest clearance reached; a hit is a failure (obstacles.py)
        from ..planning.obstacles import clearance_summary

        xs = np.array([k.x for k in log.ticks] + [log.final_state]).reshape(-1, 4)
        out.update(clearance_summary(xs[np.all(np.isfinite(xs[:, :3]), axis=1)], scenario,
                                     scenario.plans[0][1] if scenario.plans else None))
    pert, unmet = perturbation_part(log, scenario)
    out.update(pert)
    if n_done < len(goals):
        missed = rows[n_done]["goal"]
        unmet.insert(0, f"goal {n_done + 1} ({', '.join(f'{v:g}' for v in missed)}) not reached: {n_done} / "
                        f"{len(goals)} goals by the end at t = {log.final_t:.2f} s ({log.stop_reason})"
                        + _plan_finish(scenario, log.final_t))
    if log.contact_lost:
        unmet.append("the contact left the face")
    if out.get("collided"):
        unmet.append(f"an obstacle was hit (clearance {out['min_clearance_m'] * 1e3:.1f} mm)")
    out["success_rule"] = goal_success_rule(scenario)
    out["success_unmet"] = unmet
    out["success"] = not unmet
    return out


def _mm_stats(values_m) -> dict:
    v = np.asarray(values_m, float) * 1e3
    if v.size == 0:
        return {"median": None, "p95": None, "max": None}
    return {"median": float(np.median(v)), "p95": float(np.percentile(v, 95)), "max": float(v.max())}


def planning_summary(log: RunLog, scenario) -> dict:
    """Planning times (the initial plan before the run, each replan inside a tick) and the
    tick time with the nominal's preparation included, against the period."""
    if getattr(scenario, "reference", None) != "path":
        return {"replans": 0}
    re_ms = np.array([p[1] for p in scenario.replans]) * 1e3
    whole = log.array("tick_s") + log.array("nominal_s") if log.ticks else np.zeros(0)
    h = log.ticks[1].t - log.ticks[0].t if len(log.ticks) > 1 else None
    return {
        "replans": len(scenario.replans),
        "replan_events": [{"t_s": round(t, 4), "plan_ms": round(d * 1e3, 3), "why": why}
                          for t, d, why in scenario.replans],
        "planning_ms": {"initial": None if scenario.initial_plan_s is None else scenario.initial_plan_s * 1e3,
                        "replan_median": float(np.median(re_ms)) if re_ms.size else None,
                        "replan_max": float(re_ms.max()) if re_ms.size else None},
        "tick_with_nominal_ms": _percentiles(whole),
        # distance of the slider from the nominal point it was tracking, every tick (after replans)
        "tracking_error_mm": _mm_stats([d[1] for d in getattr(scenario, "deviations", [])]),
        "ticks_over_period": None if h is None else int(np.sum(whole > h)),
    }
