"""The ``track`` scenario: follow a user's time-indexed reference, and how well it went.

``[scenario] reference = "eight" | "circle" | "ellipse" | "file"`` with its ``size`` (m),
``speed`` (m/s), ``laps``, and for "file" ``path`` (a waypoints CSV, ``references.py``).
Before the run the reference is made dynamically feasible (``references.feasible_plan``:
the nominal nearest it that the sticking slider can follow, clear of ``obstacles`` by
``margin``); where that nominal had to leave the reference by more than 1 mm the run says
where and by how much before it starts.

The nominal window of each tick is the plan at the wall-clock time (t + n h), not the
nearest point of ``tracking.PathTracker``: the reference is time-indexed, so falling behind
it is an error to correct (the MPC catches up within its input bounds) and to report as a
time lag, not something to hide by waiting.  The run lasts the reference and one second at
rest at its end (or ``duration``).

Summary (``track_summary``): RMS and max position error against the reference and max
heading error (against the reference's heading when the file gives one, else the plan's),
all after the first ``SETTLE_S`` = 2 s; the same against the plan; the time lag (the
reference time nearest the driven position, minus the clock); the smallest clearance to the
obstacles in closed loop (at every tick).  Success: max position error below ``tolerance``
after the first 2 s, the contact kept, no collision, the full duration run.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..planning import references as refs
from ..planning.free_contact import CONTACTS
from ..planning.obstacles import check_obstacles, check_start, clearance_summary, min_clearance
from ..dynamics.params import check_finite, check_numbers
from ..dynamics import ranges as rg
from ..dynamics.ranges import Range, check_count, check_entries

SETTLE_S = 2.0  # the errors are judged after this long (the start of the reference)
REST_S = 1.0  # the run lasts the reference and this long at rest at its end
LAG_WINDOW_S = 3.0  # the time lag is searched within +- this of the clock
# A run plans the reference it can use (its duration and one horizon), and at most this many
# control periods of it (IPOPT takes ~1.6 ms per period: 12,000 are ~20 s before the run starts)
MAX_PLAN_STEPS = 12_000
TRACK_KEYS = ("reference", "size", "speed", "path", "laps", "duration", "tolerance", "turn_fraction", "x0",
              "perturbation", "perturb_at_s", "obstacles", "margin", "contact")

# The share of the motion cone the nominal's sticking inputs may use, by contact.  Centred, the cone
# at p_y = 0 bounds the turn, so the plan may use most of it.  Free, the offset buys the turn and the
# sticking periods are kept off the cone's tilted edges softly (free_contact.edge_rows): measured on
# MuJoCo's box on its corners with its identified c (50.8 mm), the 0.3 m circle, error after 2 s:
# RMS 19.2 / 5.1 / 1.3 / 0.8 mm at 0.95 / 0.8 / 0.7 / 0.6; the figure-eight on the model: plan within
# 0.26 mm of the reference at 0.6 (0.12 at 0.95), closed-loop max 3.5 mm (3.6).
TURN_FRACTION = {"centre": 0.95, "free": 0.6}

_PLANS: dict = {}  # (reference, slider, mpc, ...) -> FeasibleReference: plan once per process


def _sliding_share(plan) -> float:
    """Share of the nominal's pushing periods whose contact slides (p_y changes)."""
    K = int(round(plan.t_end / plan.h))
    dp = np.abs(np.diff(plan.Xs[3, :K + 1]))
    return float(np.mean(dp > 1e-7)) if K else 0.0


@dataclass(eq=False)
class TrackScenario:
    name: str = "track"
    reference: str = "eight"
    size: object = None  # m; None: the reference's default (references.DEFAULT_SIZE)
    speed: float = 0.05
    path: str | None = None
    laps: int = 1
    duration: float | None = None  # s; None: the reference plus REST_S
    tolerance: float = 0.005
    turn_fraction: float | None = None  # share of the motion cone; None: TURN_FRACTION[contact]
    x0: tuple | None = None  # [x m, y m, theta deg, p_y m]; None: on the reference's start
    perturbation: tuple = (0.0, 0.0, 0.0, 0.0)
    perturb_at_s: float = 0.0
    obstacles: tuple = ()
    margin: float = 0.0
    contact: str = "centre"  # the nominal's contact: "centre" (p_y = 0, sticking) or "free" (planning/free_contact.py)

    # A reference of 1 cm to 10 m (its samples grow with size x laps: DENSE_PER_LAP per lap), at most
    # 100 laps; a speed down to 0.1 mm/s (how much of it is planned is bounded: MAX_PLAN_STEPS);
    # the rest as the other scenarios (dynamics/ranges.py)
    RANGES = {"size": Range(0.01, 10.0, "m"), "speed": Range(1e-4, 1.0, "m/s"),
              "laps": Range(1, 100, "laps", integer=True), "duration": rg.DURATION,
              "tolerance": Range(0.0, 1.0, "m", lo_open=True), "turn_fraction": Range(0.05, 0.99),
              "x0": rg.STATE, "perturbation": rg.JUMP, "perturb_at_s": rg.START_TIME, "obstacles": rg.OBSTACLE,
              "margin": rg.MARGIN}

    def __post_init__(self):
        from ..user_input import check_choice

        r = self.RANGES
        check_choice("scenario.reference", self.reference, refs.KINDS)
        check_choice("scenario.contact", self.contact, CONTACTS)
        for key in ("speed", "laps", "tolerance"):
            setattr(self, key, r[key].check(f"scenario.{key}", getattr(self, key)))
        if self.turn_fraction is None:
            self.turn_fraction = TURN_FRACTION[self.contact]
        k = check_finite("scenario.turn_fraction", self.turn_fraction)
        if not 0.0 < k < 1.0:
            raise ValueError(f"scenario.turn_fraction must lie in (0, 1), got {self.turn_fraction!r}")
        self.turn_fraction = r["turn_fraction"].check("scenario.turn_fraction", k)
        if self.size is not None and self.reference != "file":  # a number, or an ellipse's [width, height]
            sizes = self.size if isinstance(self.size, (list, tuple)) else [self.size]
            for i, v in enumerate(sizes):
                if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0:  # else refs.check_size says
                    r["size"].check("scenario.size" + (f"[{i}]" if sizes is self.size else ""), v)
        if self.reference == "file":
            if not isinstance(self.path, str) or not self.path:
                raise ValueError(f"scenario.path must name a waypoints CSV file for reference = \"file\", "
                                 f"got {self.path!r}")
            if self.size is not None:
                raise ValueError("scenario.size does not apply to reference = \"file\" (the file gives the path)")
            self.ref = refs.load_waypoints(self.path, self.speed, self.laps)
        else:
            if self.path is not None:
                raise ValueError(f"scenario.path applies to reference = \"file\" only, not {self.reference!r}")
            self.ref = refs.analytic_reference(self.reference, self.size, self.speed, self.laps)
        if self.ref.duration <= SETTLE_S:  # nothing of it would be judged (the errors count after SETTLE_S)
            raise ValueError(f"scenario.reference lasts {self.ref.duration:.2f} s ({self.ref.length:.3f} m at "
                             f"{self.speed:g} m/s): the errors are judged after the first {SETTLE_S:g} s, so it must "
                             f"last longer (a longer path or a lower scenario.speed)")
        # the run's length: the reference and REST_S at rest at its end, unless set (a derived one is
        # bounded by what check_with lets be planned: MAX_PLAN_STEPS)
        self.duration = self.ref.duration + REST_S if self.duration is None else \
            r["duration"].check("scenario.duration", self.duration)
        self.x0 = None if self.x0 is None else check_entries("scenario.x0", check_numbers("scenario.x0", self.x0, 4),
                                                             r["x0"])
        self.perturbation = check_entries("scenario.perturbation",
                                          check_numbers("scenario.perturbation", self.perturbation, 4),
                                          r["perturbation"])
        self.perturb_at_s = r["perturb_at_s"].check("scenario.perturb_at_s", self.perturb_at_s)
        self.obstacles, self.margin = check_obstacles(self.obstacles, self.margin)
        check_count("scenario.obstacles", self.obstacles, rg.MAX_OBSTACLES)
        for i, o in enumerate(self.obstacles):
            check_entries(f"scenario.obstacles[{i}]", o, r["obstacles"])
        self.margin = r["margin"].check("scenario.margin", self.margin)
        self._slider, self._mpc, self.feasible = None, None, None
        self.reset()

    # ---- what the run needs ---------------------------------------------
    @property
    def velocity(self) -> float:  # the name the configuration checks use
        return self.speed

    def check_with(self, plant, model, mpc) -> None:
        """The checks that need the slider and the MPC settings: the speed within the input
        bounds, the start clear of the obstacles."""
        if not mpc.v_n_min <= self.speed <= 0.9 * mpc.v_n_max:
            raise ValueError(f"scenario.speed ({self.speed} m/s) must lie within [mpc.v_n_min, 0.9 mpc.v_n_max] = "
                             f"[{mpc.v_n_min}, {0.9 * mpc.v_n_max:g}] m/s (the feedback needs room above it)")
        span = self.planned_span_s(mpc)
        steps = int(math.ceil(span / mpc.h - 1e-9))
        if steps > MAX_PLAN_STEPS:
            raise ValueError(f"the run would plan {span:.6g} s of the reference ({steps:,} periods of {mpc.h:g} s; "
                             f"the reference lasts {self.ref.duration:.6g} s at scenario.speed = {self.speed:g} m/s), "
                             f"more than the {MAX_PLAN_STEPS:,} periods planned at most before a run: set "
                             f"scenario.duration to run a part of it, or a higher speed")
        if self.obstacles:
            check_start(self.initial_state_guess(), self.obstacles, 0.0, plant.a, plant.b,
                        "the start" + (" x0" if self.x0 is not None else " of the reference"))

    def attach(self, slider, mpc, model_now=None) -> None:  # model_now: the reference is planned before the run
        self._slider, self._mpc = slider, mpc

    def planned_span_s(self, mpc) -> float:
        """How much of the reference a run plans (s): what it can use, its duration and one
        horizon beyond, and never more than the reference."""
        return min(self.ref.duration, self.duration + mpc.N * mpc.h)

    def reset(self):
        self.perturbed_at = None
        self.plans: list = []

    def initial_state_guess(self) -> np.ndarray:
        if self.x0 is not None:
            x = np.array(self.x0, float)
            x[2] = math.radians(x[2])
            return x
        return np.array([self.ref.xy[0, 0], self.ref.xy[1, 0], self.ref.tangent_heading(0.0), 0.0])

    def initial_state(self) -> np.ndarray:
        if self.x0 is not None:
            return self.initial_state_guess()
        return self.plan_now().plan.Xs[:, 0].copy()

    def plan_now(self):
        """The feasible nominal for the attached model and settings (planned once)."""
        from ..dynamics.params import MPCSettings, SliderParams

        slider, mpc = self._slider or SliderParams(), self._mpc or MPCSettings(v_t_max=0.3)
        span = self.planned_span_s(mpc)
        key = (self.reference, None if self.size is None else str(self.size), self.speed, self.path, self.laps,
               self.turn_fraction, self.x0, self.obstacles, self.margin, slider, mpc.h, mpc.N, mpc.v_n_min,
               mpc.v_n_max, mpc.v_t_max, mpc.p_y_max, span, self.contact)
        if self.reference == "file":
            key += (self.ref.t.tobytes(), self.ref.xy.tobytes())
        if key not in _PLANS:
            x0 = None if self.x0 is None else self.initial_state_guess()
            _PLANS[key] = refs.feasible_plan(self.ref.until(span), slider, mpc, self.turn_fraction, x0,
                                             self.obstacles, self.margin, contact=self.contact)
            if len(_PLANS) > 16:
                _PLANS.pop(next(iter(_PLANS)))
        self.feasible = _PLANS[key]
        return self.feasible

    def prepare(self, x0) -> None:
        fr = self.plan_now()
        self.plan = fr.plan
        self.plans = [(0.0, fr.plan)]

    def notes(self) -> list[str]:
        """What the run says before it starts: the plan, and where it had to leave the reference."""
        fr = self.plan_now()
        span = self.planned_span_s(self._mpc) if self._mpc is not None else self.ref.duration
        part = "" if span >= self.ref.duration else f" (planned: its first {span:.2f} s, what the run uses)"
        out = [f"track: {self.reference} reference, {self.ref.length:.3f} m in {self.ref.duration:.2f} s{part}; "
               f"feasible nominal in {fr.solve_s * 1e3:.0f} ms (IPOPT {fr.iterations} iterations), within "
               f"{fr.max_deviation_m * 1e3:.2f} mm of the reference"
               + ("" if self.contact == "centre" else
                  f"; the contact free: p_y from {fr.plan.Xs[3].min() * 1e3:.1f} to {fr.plan.Xs[3].max() * 1e3:.1f} mm, "
                  f"sliding {100 * _sliding_share(fr.plan):.0f} % of the time")]
        if fr.deviations:
            out.append(f"the reference is not feasible everywhere: the plan deviates from it by more than "
                       f"{refs.DEVIATION_REPORT_M * 1e3:g} mm on {len(fr.deviations)} stretch(es), at most "
                       f"{fr.max_deviation_m * 1e3:.1f} mm:")
            out += ["  " + d.text() for d in fr.deviations[:10]]
            if len(fr.deviations) > 10:
                out.append(f"  ... and {len(fr.deviations) - 10} more (summary.json)")
        hd = fr.heading_deviation_deg
        if hd is not None and hd.max() > 1.0:
            k = int(np.argmax(hd))
            out.append(f"the plan's heading differs from the file's theta_deg by up to {hd[k]:.1f} deg (at t = "
                       f"{fr.plan.t[k]:.2f} s); a sticking push ties the heading to the path")
        if self.obstacles:
            c, i, k = min_clearance(fr.plan.Xs, self.obstacles, self._slider.a, self._slider.b)
            out.append(f"planned clearance to the obstacles: at least {c * 1e3:.1f} mm (obstacle {i}, t = "
                       f"{fr.plan.t[k]:.2f} s)")
        return out

    # ---- per tick -------------------------------------------------------
    def delta(self) -> np.ndarray:
        d = np.array(self.perturbation, float)
        d[2] = math.radians(d[2])
        return d

    def before_tick(self, t: float, x: np.ndarray):
        asked = any(self.perturbation) or self.perturb_at_s > 0  # simulate.perturbation_requested
        if self.perturbed_at is None and asked and t >= self.perturb_at_s - 1e-12:
            self.perturbed_at = t
            return x + self.delta(), f"perturbation {list(self.perturbation)} at t = {t:.2f} s"
        return x, None

    def done(self) -> bool:
        return False

    def nominal(self, t: float, x: np.ndarray, N: int, h: float):
        return self.plan.window(t, N, h)


# ---------------------------------------------------------------------------
def success_rule(tol: float) -> str:
    return (f"the max position error against the reference after the first {SETTLE_S:g} s is below "
            f"{tol * 1e3:g} mm, the contact stayed on the face, no obstacle was hit, and the run lasted its "
            f"full duration")


def track_summary(log, sc) -> dict:
    """The track part of the summary (see the module docstring)."""
    fr = sc.feasible
    ts = np.array([k.t for k in log.ticks] + [log.final_t])
    xs = np.array([k.x for k in log.ticks] + [log.final_state]).reshape(-1, 4)
    ok = np.all(np.isfinite(xs[:, :3]), axis=1)
    ts, xs = ts[ok], xs[ok]
    late = ts >= SETTLE_S - 1e-9
    ref_xy = sc.ref.position(ts)
    e_ref = np.hypot(xs[:, 0] - ref_xy[0], xs[:, 1] - ref_xy[1])
    plan_x = fr.plan.state_at(ts)
    e_plan = np.hypot(xs[:, 0] - plan_x[0], xs[:, 1] - plan_x[1])
    th_ref = sc.ref.heading(ts)
    th_target = plan_x[2] if th_ref is None else th_ref
    e_th = np.degrees(np.abs(np.angle(np.exp(1j * (xs[:, 2] - th_target)))))
    during = late & (ts <= sc.ref.t[-1] + 1e-9)  # after the end the reference stands still: no lag
    lag = _lag(sc.ref, ts[during], xs[during])

    def stats(e):
        e = e[late]
        if e.size == 0:
            return {"rms_m": None, "max_m": None}
        return {"rms_m": float(np.sqrt(np.mean(e**2))), "max_m": float(e.max())}

    out = {
        "reference": sc.reference, "reference_length_m": sc.ref.length, "reference_duration_s": sc.ref.duration,
        "speed_m_s": sc.speed, "laps": sc.laps, "tolerance_m": sc.tolerance, "judged_after_s": SETTLE_S,
        "plan": {"solve_ms": fr.solve_s * 1e3, "iterations": fr.iterations, "status": fr.solver_status,
                 "max_deviation_from_reference_m": fr.max_deviation_m,
                 "max_heading_deviation_deg": None if fr.heading_deviation_deg is None else
                 float(fr.heading_deviation_deg.max()),
                 "deviations": [d.to_dict() for d in fr.deviations]},
        "error_vs_reference": {**stats(e_ref), "max_heading_deg": float(e_th[late].max()) if late.any() else None,
                               "heading_against": "reference" if th_ref is not None else "plan"},
        "error_vs_plan": stats(e_plan),
        "time_lag_s": lag,
    }
    out.update(clearance_summary(xs, sc, fr.plan))
    unmet = []
    mx = out["error_vs_reference"]["max_m"]
    if mx is None or not mx < sc.tolerance:
        unmet.append("no tick after the first 2 s" if mx is None else
                     f"max position error {mx * 1e3:.2f} mm after {SETTLE_S:g} s, not < {sc.tolerance * 1e3:g} mm")
    if log.contact_lost:
        unmet.append("the contact left the face")
    elif log.stop_code != "duration":
        unmet.append(f"the run stopped early ({log.stop_reason})")
    if out.get("collided"):
        unmet.append(f"an obstacle was hit (clearance {out['min_clearance_m'] * 1e3:.1f} mm)")
    from .simulate import perturbation_part

    pert, pert_unmet = perturbation_part(log, sc)
    out.update(pert)
    unmet += pert_unmet
    out["success_rule"] = success_rule(sc.tolerance) + (
        ", and the perturbation asked for was applied" if pert["perturbation_requested"] else "")
    out["success_unmet"] = unmet
    out["success"] = not unmet
    return out


def _lag(ref, ts, xs) -> dict:
    """Time lag of the driven path behind the reference: for each tick, the clock minus the
    reference time (within +-LAG_WINDOW_S) whose position is nearest (positive: behind)."""
    if ts.size == 0:
        return {"median_s": None, "max_abs_s": None}
    off = np.arange(-LAG_WINDOW_S, LAG_WINDOW_S + 1e-9, 0.005)
    lags = np.empty(ts.size)
    for j0 in range(0, ts.size, 256):  # in blocks: bounded memory
        tt = np.clip(ts[j0:j0 + 256, None] + off[None, :], ref.t[0], ref.t[-1])
        P = ref.position(tt.ravel()).reshape(2, *tt.shape)
        d2 = (P[0] - xs[j0:j0 + 256, 0, None]) ** 2 + (P[1] - xs[j0:j0 + 256, 1, None]) ** 2
        lags[j0:j0 + 256] = -off[np.argmin(d2, axis=1)]
    return {"median_s": float(np.median(lags)), "max_abs_s": float(np.abs(lags).max())}


def track_rows(s: dict) -> list:
    """Rows of the printed summary."""
    e, p = s["error_vs_reference"], s["error_vs_plan"]
    rows = [("reference", f"{s['reference']}, {s['reference_length_m']:.3f} m at {s['speed_m_s']:g} m/s "
                          f"({s['reference_duration_s']:.2f} s, {s['laps']} lap(s))")]
    pl = s["plan"]
    dev_mm = pl["max_deviation_from_reference_m"] * 1e3
    rows.append(("feasible plan", f"{pl['solve_ms']:.0f} ms, within {dev_mm:.2f} mm of the reference "
                                  f"({len(pl['deviations'])} stretches over 1 mm)"))
    if e["rms_m"] is not None:
        rows.append((f"error after {s['judged_after_s']:g} s", f"vs reference RMS {e['rms_m'] * 1e3:.3f} mm, max "
                     f"{e['max_m'] * 1e3:.3f} mm (tolerance {s['tolerance_m'] * 1e3:g} mm); heading max "
                     f"{e['max_heading_deg']:.2f} deg (vs {e['heading_against']})"))
        rows.append(("  vs the plan", f"RMS {p['rms_m'] * 1e3:.3f} mm, max {p['max_m'] * 1e3:.3f} mm"))
        lag = s["time_lag_s"]
        if lag["median_s"] is not None:
            rows.append(("time lag", f"median {lag['median_s'] * 1e3:+.0f} ms, max |lag| "
                                     f"{lag['max_abs_s'] * 1e3:.0f} ms"))
    if s.get("obstacles"):
        rows.append(("clearance", f"min {s['min_clearance_m'] * 1e3:.1f} mm in closed loop (planned "
                                  f"{s['planned_min_clearance_m'] * 1e3:.1f} mm, margin {s['margin_m'] * 1e3:g} mm)"
                                  + (" COLLISION" if s["collided"] else "")))
    return rows


def plan_before_run(scenario, slider, mpc) -> list[str]:
    """Plan before the run (the command calls this before it starts): the lines to print.
    Raises ValueError (planner.PlanningError) when there is no feasible route."""
    if hasattr(scenario, "attach"):
        scenario.attach(slider, mpc)
    out = scenario.notes() if hasattr(scenario, "notes") else []
    out += [f"warning: {w}" for w in cannot_succeed(scenario)]
    if getattr(scenario, "obstacles", ()) and getattr(scenario, "reference", None) == "path":
        plan = scenario.plan
        c, i, k = min_clearance(plan.Xs, scenario.obstacles, slider.a, slider.b)
        vias = getattr(plan, "via_points", [])
        out.insert(0, f"{scenario.name}: route clear of {len(scenario.obstacles)} obstacles by at least "
                      f"{c * 1e3:.1f} mm ({len(vias)} detour via points; planned in {plan.plan_time_s * 1e3:.0f} ms)")
    return out


def cannot_succeed(scenario) -> list[str]:
    """Why a run of ``scenario`` cannot succeed, known before it starts (its model and MPC
    attached): a plan through the goals longer than the duration, a perturbation asked for
    after the run's end.  Plans a targets / poses scenario's "path" nominal (``prepare``)."""
    why = []
    name, duration = getattr(scenario, "name", ""), scenario.duration
    if name in ("targets", "poses", "track") and (any(scenario.perturbation) or scenario.perturb_at_s > 0) \
            and scenario.perturb_at_s >= duration:
        why.append(f"scenario.perturb_at_s = {scenario.perturb_at_s:g} s is not before the end of the run "
                   f"(scenario.duration {duration:g} s): the perturbation asked for is never applied, so the run "
                   f"cannot succeed")
    if name in ("targets", "poses") and scenario.reference == "path":
        scenario.reset()
        scenario.prepare(scenario.initial_state())
        t_end = scenario.plan.t_end
        if t_end > duration:
            why.append(f"the plan through the {len(scenario.goals)} goals takes {t_end:.1f} s, longer than "
                       f"scenario.duration = {duration:g} s: the run cannot reach them all (raise scenario.duration)")
    elif name in ("targets", "poses"):  # the paper's straight lines: at least the distance at the speed
        pts = [scenario.initial_state()[:2]] + [np.asarray(g.xy) for g in scenario.goals]
        t_min = sum(math.dist(a, b) for a, b in zip(pts, pts[1:])) / scenario.velocity
        if t_min > duration:
            why.append(f"the goals lie {t_min * scenario.velocity:.3f} m apart along straight lines, at least "
                       f"{t_min:.1f} s at scenario.velocity = {scenario.velocity:g} m/s, longer than "
                       f"scenario.duration = {duration:g} s: the run cannot reach them all")
    return why
