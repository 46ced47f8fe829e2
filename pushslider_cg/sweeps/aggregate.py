"""The statistics of a sweep: success with its Wilson interval, error percentiles, failures
explained, from the rows alone."""
from __future__ import annotations
import math
import numpy as np

from ..planning.obstacles import is_collision


def _mm(v):
    return None if v is None or not math.isfinite(v) else v * 1e3


def failure_story(s: dict) -> str:
    """Which goal a failed targets / poses run missed, and what happened ("" on success)."""
    if s["success"]:
        return ""
    missed = next((i for i, g in enumerate(s["goals"]) if not g["reached"]), None)
    if missed is None:  # e.g. an obstacle hit, the perturbation asked for never applied
        return "all goals reached, but " + ("; ".join(s.get("success_unmet") or []) or s["stop_reason"])
    fe = s.get("final_error") or {}
    what = f"goal {missed + 1} {s['goals'][missed]['goal']} not reached ({s['stop_reason']}"
    if fe.get("position_m") is not None:
        what += f"; ended {fe['position_m'] * 1e3:.1f} mm from goal {fe['goal']}"
        if fe.get("angle_deg") is not None:
            what += f", {fe['angle_deg']:.1f} deg"
    if s.get("replans"):
        what += f"; {s['replans']} replans"
    return what + ")"


# ----------------------------------------------------------------------------
# aggregate
# ----------------------------------------------------------------------------
def _pct(values) -> dict:
    v = np.array([x for x in values if x is not None and math.isfinite(x)], float)
    if v.size == 0:
        return {"n": 0, "p50": None, "p90": None, "max": None}
    return {"n": int(v.size), "p50": float(np.percentile(v, 50)), "p90": float(np.percentile(v, 90)),
            "max": float(v.max())}


def wilson(k: int, n: int, z: float = 1.96) -> list:
    """95 % Wilson score interval of a success rate k / n; it always contains k / n."""
    if n == 0:
        return [None, None]
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    w = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    # exact arithmetic puts p inside [c - w, c + w] (the ends are 0 and 1 at k = 0 and k = n), but
    # rounding gives e.g. c + w = 0.9999999999999999 for 6 / 6: an interval that excludes its own
    # point estimate (and a negative error bar in sweep.png), so the ends are held to p
    return [min(p, max(0.0, c - w)), max(p, min(1.0, c + w))]


def _bins(rows, key: str, half: float, n_bins: int = 6) -> list:
    if half <= 0:
        return []
    edges = np.linspace(-half, half, n_bins + 1)
    out = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = [r for r in rows if lo <= r[key] < hi or (hi == edges[-1] and r[key] == hi)]
        k = sum(bool(r["success"]) for r in sel)
        out.append({"range": [float(lo), float(hi)], "runs": len(sel), "succeeded": k,
                    "success_rate": k / len(sel) if sel else None, "ci95": wilson(k, len(sel))})
    return out


FAILURE_FIELDS = ("run", "perturb_y", "perturb_theta_deg", "perturb_p_y", "perturb_at_s", "mu_p_mismatch",
                  "stop_code", "stop_reason", "settle_time_s", "final_error_y_mm", "final_error_theta_deg",
                  "targets_reached", "final_distance_mm", "max_abs_p_y_mm", "fallbacks", "targets", "goal_errors_mm",
                  "replans", "failed_goal", "error")


def aggregate(rows: list[dict], scenario: str, options: dict) -> dict:
    n = len(rows)
    ok = [r for r in rows if r["success"]]
    agg = {
        "scenario": scenario, "runs": n, "options": options,
        "success": {"count": len(ok), "rate": len(ok) / n if n else None, "ci95": wilson(len(ok), n)},
        "contact_losses": sum(bool(r.get("contact_lost")) for r in rows),
        "runs_with_fallbacks": sum(bool(r.get("fallbacks")) for r in rows),
        "fallback_ticks": sum(int(r.get("fallbacks") or 0) for r in rows),
        "family_failures": sum(int(r.get("family_failures") or 0) for r in rows),
        "errors": sum(bool(r.get("error")) for r in rows),
        "stop_codes": dict(sorted(_count(r["stop_code"] for r in rows).items())),
    }
    if scenario == "line":
        agg["settle_time_s"] = {"successful": _pct(r["settle_time_s"] for r in ok),
                                "all_settled": _pct(r.get("settle_time_s") for r in rows)}
        agg["final_error"] = {
            "abs_y_mm": {"successful": _pct(abs(r["final_error_y_mm"]) for r in ok),
                         "all": _pct(_abs(r.get("final_error_y_mm")) for r in rows)},
            "abs_theta_deg": {"successful": _pct(abs(r["final_error_theta_deg"]) for r in ok),
                              "all": _pct(_abs(r.get("final_error_theta_deg")) for r in rows)},
        }
    elif scenario == "track":
        agg["track"] = {"rms_mm": _pct(r.get("track_rms_mm") for r in rows),
                        "max_mm": _pct(r.get("track_max_mm") for r in rows),
                        "heading_max_deg": _pct(r.get("track_heading_max_deg") for r in rows),
                        "lag_ms": _pct(_abs(r.get("track_lag_ms")) for r in rows),
                        "min_clearance_mm": _pct(r.get("min_clearance_mm") for r in rows),
                        "plan_ms": _pct(r.get("plan_ms") for r in rows)}
        agg["final_distance_mm"] = {"all": _pct(r.get("track_max_mm") for r in rows)}
    else:
        agg["completion_time_s"] = {"successful": _pct(r["completion_time_s"] for r in ok)}
        agg["final_distance_mm"] = {"successful": _pct(r["final_distance_mm"] for r in ok),
                                    "all": _pct(r.get("final_distance_mm") for r in rows)}
        agg["targets_reached"] = dict(sorted(_count(r.get("targets_reached") for r in rows).items(),
                                             key=lambda kv: (kv[0] is None, kv[0] or 0)))
        planned = [r for r in rows if r.get("reference") == "path"]
        if planned:
            agg["planning"] = {
                "replans": sum(int(r.get("replans") or 0) for r in planned),
                "runs_with_replans": sum(bool(r.get("replans")) for r in planned),
                "plan_ms": _pct(r.get("plan_ms") for r in planned),
                "replan_ms_max": _pct(r.get("replan_ms_max") for r in planned),
                "tick_with_nominal_ms_max": _pct(r.get("tick_nominal_ms_max") for r in planned),
                "ticks_over_period": sum(int(r.get("ticks_over_period") or 0) for r in planned)}
    if any(r.get("min_clearance_mm") is not None for r in rows):  # obstacles: the smallest clearance of each run
        clear = [r["min_clearance_mm"] for r in rows if r.get("min_clearance_mm") is not None]
        agg["min_clearance_mm"] = {**_pct(clear), "min": min(clear)}
        agg["collisions"] = sum(bool(is_collision(c)) for c in clear)  # the run's rule (obstacles.py)
    agg["by_mu_p_mismatch"] = _bins(rows, "mu_p_mismatch", options.get("mu_p_mismatch", 0.0))
    agg["failures"] = [{k: r.get(k) for k in FAILURE_FIELDS if r.get(k) not in (None, "")}
                       for r in rows if not r["success"]][:40]
    return agg


def _abs(v):
    return None if v is None else abs(v)


def _count(values) -> dict:
    out: dict = {}
    for v in values:
        out[v] = out.get(v, 0) + 1
    return out


def format_aggregate(agg: dict) -> str:
    s = agg["success"]
    lo, hi = s["ci95"]
    lines = [f"  runs           {agg['runs']}",
             f"  success        {s['count']} / {agg['runs']} = {100 * s['rate']:.1f} % "
             f"(95 % interval {100 * lo:.1f}-{100 * hi:.1f} %)"]

    def p(d, unit):
        return "none" if not d["n"] else f"p50 {d['p50']:.3g}, p90 {d['p90']:.3g}, max {d['max']:.3g} {unit} (n = {d['n']})"

    if agg["scenario"] == "line":
        lines += [f"  settle time    {p(agg['settle_time_s']['successful'], 's')}",
                  f"  final |y|      {p(agg['final_error']['abs_y_mm']['all'], 'mm')}",
                  f"  final |theta|  {p(agg['final_error']['abs_theta_deg']['all'], 'deg')}"]
    elif agg["scenario"] == "track":
        tr = agg["track"]
        lines += [f"  RMS error      {p(tr['rms_mm'], 'mm')} (vs the reference, after 2 s)",
                  f"  max error      {p(tr['max_mm'], 'mm')}",
                  f"  heading max    {p(tr['heading_max_deg'], 'deg')}",
                  f"  |time lag|     {p(tr['lag_ms'], 'ms')}"]
    else:
        lines += [f"  completion     {p(agg['completion_time_s']['successful'], 's')}",
                  f"  final dist.    {p(agg['final_distance_mm']['all'], 'mm')}",
                  f"  targets hit    {agg['targets_reached']}"]
    if "min_clearance_mm" in agg:
        mc = agg["min_clearance_mm"]
        lines.append(f"  min clearance  smallest {mc['min']:.3g} mm; {p(mc, 'mm')}; {agg['collisions']} runs hit one")
    lines += [f"  contact losses {agg['contact_losses']}",
              f"  fallbacks      {agg['fallback_ticks']} ticks in {agg['runs_with_fallbacks']} runs",
              f"  stops          {agg['stop_codes']}",
              f"  errors         {agg['errors']}"]
    return "\n".join(lines)
