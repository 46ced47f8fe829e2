"""Closed loop: a controller around the hybrid plant, tick by tick, and its metrics."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from .plant import Plant


@dataclass
class Tick:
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


# Why a run stopped: RunLog.stop_code (stable, for tables) and stop_reason (for people).
STOP_CODES = ("duration", "targets_reached", "left_face", "diverged", "measurement_non_finite",
              "input_non_finite")


@dataclass
class RunLog:
    scenario: str
    ticks: list = field(default_factory=list)
    events: list = field(default_factory=list)  # (t, text)
    stop_reason: str = "duration"
    final_state: np.ndarray | None = None
    final_t: float = 0.0
    contact_lost: bool = False
    stop_code: str = "duration"
    disturbance: dict | None = None  # settings and the pushes applied, when disturbances are on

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


def _left_face(log: "RunLog", x: np.ndarray, t: float) -> None:
    log.contact_lost = True
    log.stop("left_face", f"contact left the face (|p_y| = {abs(x[3]):.4f} m > b/2)", t)


def run_closed_loop(scenario, controller, plant: Plant, substeps: int = 10, progress=None,
                    disturbance=None) -> RunLog:
    """Simulate until the scenario is done, contact is lost, or its duration ends.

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
    half_face = 0.5 * plant.params.b
    dist = None
    if disturbance is not None and getattr(disturbance, "active", True):
        dist = disturbance.start(h, scenario.duration)
    scenario.reset()
    x = scenario.initial_state()
    log = RunLog(scenario.name)
    n_ticks = int(round(scenario.duration / h))
    for k in range(n_ticks):
        t = k * h
        if dist is not None:
            x, pushes = dist.push(t, x)
            log.events.extend((t, e) for e in pushes)
        x, event = scenario.before_tick(t, x)
        if event:
            log.events.append((t, event))
        if scenario.done():
            log.stop("targets_reached", "all targets reached")
            break
        if abs(x[3]) > half_face:  # e.g. a push or the scripted perturbation moved it off
            _left_face(log, x, t)
            break
        x_meas = x if dist is None else dist.measure(x)
        if not np.all(np.isfinite(x_meas)):
            log.stop("measurement_non_finite", f"measured state is not finite: {_fmt(x_meas)}", t)
            break
        Xs, Us = scenario.nominal(t, x_meas, N, h)
        t0 = time.perf_counter()
        res = controller.control(x_meas, Xs, Us)
        tick_s = time.perf_counter() - t0
        u_cmd = np.asarray(res.u, float)
        if u_cmd.shape != (2,) or not np.all(np.isfinite(u_cmd)):
            log.stop("input_non_finite", f"controller returned a non-finite input: {u_cmd.tolist()}", t)
            break
        u = u_cmd if dist is None else dist.actuate(u_cmd)
        step = plant.step(x, u, h, substeps)
        log.ticks.append(Tick(t, x.copy(), u.copy(), res.family or "fallback", step.mode, tick_s,
                              res.costs, res.fallback,
                              None if dist is None else np.array(x_meas, float),
                              None if dist is None else u_cmd.copy()))
        x = step.x
        if progress:
            progress(k + 1, n_ticks, t + h, x)
        if step.diverged:
            log.stop("diverged", "state became non-finite", t + h)
            break
        if step.left_face:
            _left_face(log, x, t + h)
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


def summarize(log: RunLog, scenario, mode: str, solver: str, settle_y=0.002, settle_theta_deg=2.0) -> dict:
    xs = np.array([k.x for k in log.ticks] + [log.final_state])
    ts = np.array([k.t for k in log.ticks] + [log.final_t])
    s = {
        "scenario": scenario.name, "mode": mode, "solver": solver,
        "stop_reason": log.stop_reason, "stop_code": log.stop_code, "contact_lost": log.contact_lost,
        "ticks": len(log.ticks), "time_s": float(log.final_t),
        "tick_ms": _percentiles(log.array("tick_s")),
        "family_counts": _counts(k.family for k in log.ticks),
        "plant_mode_counts": _counts(k.plant_mode for k in log.ticks),
        "fallbacks": sum(1 for k in log.ticks if k.fallback),
        "events": [{"t": round(t, 4), "what": e} for t, e in log.events],
        "max_abs_p_y_m": _max_abs(xs[:, 3]),
    }
    if log.disturbance is not None:
        s["disturbance"] = log.disturbance
    if scenario.name == "line":
        ref = scenario.reference(log.final_t)
        err = log.final_state - ref
        s["final_error"] = {"x": float(err[0]), "y": float(err[1]), "theta_deg": math.degrees(err[2])}
        settle = None
        if scenario.perturbed_at is not None and ts[-1] > scenario.perturbed_at:
            after = ts > scenario.perturbed_at
            ok = (np.abs(xs[:, 1]) < settle_y) & (np.abs(np.degrees(xs[:, 2])) < settle_theta_deg)
            idx = np.where(after)[0]
            # first index after the perturbation from which ok holds to the end
            bad = idx[~ok[idx]]
            first = idx[0] if bad.size == 0 else bad[-1] + 1
            if first < len(ts) and after[first] and ok[first:].all():
                settle = float(ts[first] - scenario.perturbed_at)
        s["perturbed_at_s"] = scenario.perturbed_at
        s["settle_time_s"] = settle
        s["success"] = bool(not log.contact_lost and settle is not None and abs(err[1]) < 1e-3
                            and abs(math.degrees(err[2])) < 1.0 and log.stop_code == "duration")
    else:
        s["targets"] = [list(t) for t in scenario.targets]
        s["targets_reached"] = len(scenario.reached)
        s["targets_reached_at_s"] = [round(t, 4) for t in scenario.reached]
        s["perturbed_at_s"] = scenario.perturbed_at
        done = len(scenario.reached) == len(scenario.targets)
        s["completion_time_s"] = round(scenario.reached[-1], 4) if done else None
        # distance from where the run ended to the target it was heading for (or the last one)
        goal = scenario.targets[min(len(scenario.reached), len(scenario.targets) - 1)]
        s["final_distance_m"] = float(math.dist(log.final_state[:2], goal)) if np.all(
            np.isfinite(log.final_state[:2])) else None
        s["success"] = bool(not log.contact_lost and len(scenario.reached) == len(scenario.targets))
    return s
