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
    x: np.ndarray  # state at the start of the tick (after scripted events)
    u: np.ndarray
    family: str  # winning family or "fallback"
    plant_mode: str
    tick_s: float  # controller time for this tick
    costs: dict
    fallback: str | None = None


@dataclass
class RunLog:
    scenario: str
    ticks: list = field(default_factory=list)
    events: list = field(default_factory=list)  # (t, text)
    stop_reason: str = "duration"
    final_state: np.ndarray | None = None
    final_t: float = 0.0
    contact_lost: bool = False

    def array(self, attr: str) -> np.ndarray:
        return np.array([getattr(k, attr) for k in self.ticks])


def run_closed_loop(scenario, controller, plant: Plant, substeps: int = 10, progress=None) -> RunLog:
    """Simulate until the scenario is done, contact is lost, or its duration ends."""
    h, N = controller.settings.h, controller.settings.N
    scenario.reset()
    x = scenario.initial_state()
    log = RunLog(scenario.name)
    n_ticks = int(round(scenario.duration / h))
    for k in range(n_ticks):
        t = k * h
        x, event = scenario.before_tick(t, x)
        if event:
            log.events.append((t, event))
        if scenario.done():
            log.stop_reason = "all targets reached"
            break
        Xs, Us = scenario.nominal(t, x, N, h)
        t0 = time.perf_counter()
        res = controller.control(x, Xs, Us)
        tick_s = time.perf_counter() - t0
        step = plant.step(x, res.u, h, substeps)
        log.ticks.append(Tick(t, x.copy(), res.u.copy(), res.family or "fallback", step.mode, tick_s,
                              res.costs, res.fallback))
        x = step.x
        if progress:
            progress(k + 1, n_ticks, t + h, x)
        if step.diverged:
            log.stop_reason = "state became non-finite"
            break
        if step.left_face:
            log.contact_lost = True
            log.stop_reason = f"contact left the face (|p_y| = {abs(x[3]):.4f} m > b/2)"
            log.events.append((t + h, log.stop_reason))
            break
    log.final_state, log.final_t = x, (len(log.ticks)) * h
    return log


def _percentiles(values_s: np.ndarray) -> dict:
    if values_s.size == 0:
        return {"median": None, "p95": None, "max": None}
    ms = values_s * 1e3
    return {"median": float(np.median(ms)), "p95": float(np.percentile(ms, 95)), "max": float(ms.max())}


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
        "stop_reason": log.stop_reason, "contact_lost": log.contact_lost,
        "ticks": len(log.ticks), "time_s": float(log.final_t),
        "tick_ms": _percentiles(log.array("tick_s")),
        "family_counts": _counts(k.family for k in log.ticks),
        "plant_mode_counts": _counts(k.plant_mode for k in log.ticks),
        "fallbacks": sum(1 for k in log.ticks if k.fallback),
        "events": [{"t": round(t, 4), "what": e} for t, e in log.events],
    }
    if scenario.name == "line":
        ref = scenario.reference(log.final_t)
        err = log.final_state - ref
        s["final_error"] = {"x": float(err[0]), "y": float(err[1]), "theta_deg": math.degrees(err[2])}
        settle = None
        if scenario.perturbed_at is not None:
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
                            and abs(math.degrees(err[2])) < 1.0 and log.stop_reason == "duration")
    else:
        s["targets"] = [list(t) for t in scenario.targets]
        s["targets_reached"] = len(scenario.reached)
        s["targets_reached_at_s"] = [round(t, 4) for t in scenario.reached]
        s["success"] = bool(not log.contact_lost and len(scenario.reached) == len(scenario.targets))
    return s
