"""The figure of a sweep (sweep.png): success and errors against the sampled conditions."""
from __future__ import annotations
from pathlib import Path
import numpy as np


# ----------------------------------------------------------------------------
# figure
# ----------------------------------------------------------------------------
def error_bars(bins: list[dict]) -> tuple[list, list]:
    """The lengths [%] below and above each bin's success rate to its 95 % interval's ends (0 for an
    empty bin).  Never negative, which matplotlib refuses, even for rows written by a version whose
    interval could miss its own rate by a rounding error."""
    lo, hi = [], []
    for b in bins:
        if not b["runs"] or b["success_rate"] is None or None in b["ci95"]:
            lo.append(0.0), hi.append(0.0)
            continue
        lo.append(max(0.0, 100 * (b["success_rate"] - b["ci95"][0])))
        hi.append(max(0.0, 100 * (b["ci95"][1] - b["success_rate"])))
    return lo, hi


def plot(rows: list[dict], agg: dict, path: Path) -> Path:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    scenario = agg["scenario"]
    fig = Figure(figsize=(11, 8), layout="constrained")
    FigureCanvasAgg(fig)
    (a1, a2), (a3, a4) = fig.subplots(2, 2)
    rate = agg["success"]["rate"]
    fig.suptitle(f"FOM robustness sweep, scenario '{scenario}': {agg['success']['count']} / {agg['runs']} runs "
                 f"succeeded ({100 * rate:.1f} %)", fontsize=12)
    ok = np.array([bool(r["success"]) for r in rows])
    mis = np.array([100 * r["mu_p_mismatch"] for r in rows])

    bins = agg["by_mu_p_mismatch"]
    if bins:
        centres = [50 * (b["range"][0] + b["range"][1]) for b in bins]
        width = 100 * (bins[0]["range"][1] - bins[0]["range"][0]) * 0.85
        rates = [100 * (b["success_rate"] or 0) for b in bins]
        lo, hi = error_bars(bins)
        a1.bar(centres, rates, width=width, color="tab:green", alpha=0.7, yerr=[lo, hi], capsize=3,
               label="success rate (95 % Wilson interval)")
        for c, b, r in zip(centres, bins, rates):
            a1.text(c, 2, f"n={b['runs']}", ha="center", va="bottom", fontsize=8)
        a1.set_xlabel("plant mu_p mismatch [%] (controller's model: configured mu_p)")
    else:
        a1.bar([0], [100 * rate], color="tab:green", alpha=0.7)
        a1.set_xlabel("(mu_p not varied)")
    a1.set_ylim(0, 105)
    a1.set_ylabel("success [%]")
    a1.set_title("Success against mu_p mismatch", fontsize=10)

    tkey, tlabel = (("settle_time_s", "settle time after the perturbation [s]") if scenario == "line"
                    else ("completion_time_s", "time to reach all targets [s]"))
    t = np.array([r.get(tkey) if r.get(tkey) is not None else np.nan for r in rows], float)
    a2.scatter(mis[ok], t[ok], s=12, color="tab:blue", label="succeeded")
    if (~ok).any():
        top = 1.08 * np.nanmax(t) if np.isfinite(t).any() else 1.0
        a2.scatter(mis[~ok], np.where(np.isfinite(t[~ok]), t[~ok], top), marker="x", color="tab:red",
                   label="failed (at the top when never settled / finished)")
    a2.set_xlabel("plant mu_p mismatch [%]")
    a2.set_ylabel(tlabel)
    a2.legend(fontsize=8)
    a2.set_title(tlabel.split(" [")[0].capitalize(), fontsize=10)

    py = np.array([r["perturb_y"] * 1e3 for r in rows])
    pth = np.array([r["perturb_theta_deg"] for r in rows])
    ppy = np.array([r["perturb_p_y"] * 1e3 for r in rows])
    lim = max(float(np.abs(ppy).max()), 1e-3)
    style = dict(c=None, cmap="coolwarm", vmin=-lim, vmax=lim)
    sc = a3.scatter(py[ok], pth[ok], **{**style, "c": ppy[ok]}, s=14, marker="o", label="succeeded")
    if (~ok).any():
        a3.scatter(py[~ok], pth[~ok], **{**style, "c": ppy[~ok]}, s=70, marker="X", edgecolors="k",
                   linewidths=0.8, label="failed")
    fig.colorbar(sc, ax=a3, label="perturbation p_y [mm]")
    a3.set_xlabel("perturbation y [mm]")
    a3.set_ylabel("perturbation theta [deg]")
    a3.legend(fontsize=8)
    a3.set_title("Perturbations (each run)", fontsize=10)

    if scenario == "line":
        e = np.array([abs(r["final_error_y_mm"]) if r.get("final_error_y_mm") is not None else np.nan
                      for r in rows])
        elabel, limit, limit_label = "|final y error| [mm]", 1.0, "success needs < 1 mm (and |theta| < 1 deg)"
    else:
        e = np.array([r["final_distance_mm"] if r.get("final_distance_mm") is not None else np.nan for r in rows])
        elabel = "final distance to the current target [mm]"
        limit = 1e3 * agg["options"]["base_config"]["scenario"]["tolerance"]
        limit_label = f"target tolerance {limit:g} mm"
    fin = np.isfinite(e)
    order = np.argsort(np.where(fin, e, np.inf))
    ev = np.maximum(e[order], 1e-3)
    frac = np.arange(1, len(rows) + 1) / len(rows)
    a4.step(ev[fin[order]], frac[fin[order]], where="post", color="tab:blue", label="all runs")
    bad = ~ok[order] & fin[order]
    if bad.any():
        a4.scatter(ev[bad], frac[bad], marker="x", color="tab:red", zorder=3, label=f"failed ({(~ok).sum()})")
    a4.axvline(limit, color="0.4", ls="--", lw=1, label=limit_label)
    a4.set_xscale("log")
    a4.set_xlabel(elabel + " (log)")
    a4.set_ylabel("fraction of all runs")
    a4.legend(fontsize=8)
    a4.set_title("Final error, cumulative", fontsize=10)
    fig.savefig(path, dpi=110)
    return path
