"""User references for the ``track`` scenario, and how they are made dynamically feasible.

A reference is a time-indexed path of the slider's centre, [x(t), y(t)] and optionally a
heading theta(t): a figure-eight, a circle or an ellipse of a given ``size`` run at a
constant ``speed``, or a waypoints file (columns x, y, optional theta_deg and t; without t
the speed sets the timing along the polyline).

A reference drawn by a user need not be a motion the pushed slider can make: with a
sticking contact at the middle of the face (p_y = 0), the body point P = centre + r_x *
heading moves like a car (forward only, turning radius bounded by the motion cone), so a
corner or a tight curl cannot be followed.  ``feasible_plan`` finds the nearest motion that
is: a trajectory optimisation (CasADi + IPOPT) over the zero-order-hold inputs at the
control period h, the states tied by the sticking motion at p_y = 0 (the body twist V = J u
from ``model.body_twist_from_contact_velocity``, linear in u, and the exact rigid-body flow
of a constant twist over each step), the inputs inside the motion cone with a margin
(``turn_fraction`` of it, through ``model.cone_constraints``), v_n between v_n_min and 90 %
of v_n_max, |v_t| <= v_t_max, optionally clear of circular obstacles (``obstacles.py``),
minimising the squared distance to the reference samples (and to the file's heading, when
it gives one), started from the reference itself pushed out of the obstacles.  Its inputs
are then re-integrated with the exact flow of the planner (``planner._integrate``), so the
nominal satisfies the sticking dynamics step by step (tests/test_track.py checks it against
RK4 of the compiled model), and the distance of that nominal from the reference is what the
report gives as the deviation ("where and by how much"), before the run.

Units: metres, seconds, radians (theta_deg in the file is degrees).
"""
from __future__ import annotations

import csv
import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..dynamics.params import check_positive

KINDS = ("eight", "circle", "ellipse", "file")
DENSE_PER_LAP = 4000  # parameter samples per lap of an analytic curve (arc length by chords)
CLOSED_TOL_M = 0.005  # a file path closes when its last point is this near its first
STICK_SLIP_M_S = 1e-5  # a free-contact period of the first solve with both slips below this sticks
DEVIATION_REPORT_M = 0.001  # stretches where the plan leaves the reference by more are reported
MERGE_GAP_S = 0.5  # ... as one stretch when less than this apart


# ---------------------------------------------------------------------------
# references
@dataclass
class Reference:
    """A time-indexed reference of the slider's centre: t (M,) s increasing, xy (2, M) m,
    theta (M,) rad (unwrapped) or None when the heading is free; linear between samples."""

    kind: str
    t: np.ndarray
    xy: np.ndarray
    theta: np.ndarray | None = None
    s: np.ndarray | None = None  # arc length at each sample, m

    def __post_init__(self):
        if self.s is None:
            self.s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(self.xy, axis=1)))])

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0])

    @property
    def length(self) -> float:
        return float(self.s[-1])

    def position(self, tau) -> np.ndarray:
        """Reference positions (2, n) at times tau (n,) (held at the ends)."""
        tau = np.atleast_1d(np.asarray(tau, float))
        return np.array([np.interp(tau, self.t, self.xy[0]), np.interp(tau, self.t, self.xy[1])])

    def heading(self, tau) -> np.ndarray | None:
        if self.theta is None:
            return None
        return np.interp(np.atleast_1d(np.asarray(tau, float)), self.t, self.theta)

    def arc_length(self, tau) -> np.ndarray:
        return np.interp(np.atleast_1d(np.asarray(tau, float)), self.t, self.s)

    def until(self, t_end: float) -> "Reference":
        """The reference up to time ``t_end`` (s; it starts at 0), ending at its point then:
        itself when it ends before (what a run that lasts less than the reference uses)."""
        if t_end >= self.t[-1] - 1e-12:
            return self
        keep = self.t < t_end - 1e-12
        t = np.append(self.t[keep], t_end)
        xy = np.column_stack([self.xy[:, keep], self.position(t_end)])
        theta = None if self.theta is None else np.append(self.theta[keep], self.heading(t_end))
        return Reference(self.kind, t, xy, theta)

    def tangent_heading(self, tau: float) -> float:
        """Direction of travel of the reference at tau (the first move after it), rad."""
        i = int(np.clip(np.searchsorted(self.t, tau, side="right") - 1, 0, len(self.t) - 2))
        while i < len(self.t) - 2 and np.hypot(*(self.xy[:, i + 1] - self.xy[:, i])) < 1e-12:
            i += 1
        d = self.xy[:, i + 1] - self.xy[:, i]
        return math.atan2(d[1], d[0])


# The figure-eight is the lemniscate of Gerono the peer NMPC (sliding_pack's
# ``generate_traj_eight(side_length)``) ships, x = a sin s, y = a sin s cos s with a = ``size``:
# 2a wide (x), a high (y), starting at the crossing heading 45 deg, the right lobe clockwise.
# Its curvature is not bounded by anything the slider can do: at a = 0.3 m its tightest radius
# is 6.26 cm (at s = 0.900 rad, four times a lap), tighter than the 9.2 cm the slider's centre
# can turn with a centred sticking contact at the edge of the motion cone, so the feasible plan
# cuts those four bends (reported before the run).
DEFAULT_SIZE = {"eight": 0.3, "circle": 0.3, "ellipse": (0.36, 0.3)}


def check_size(size, kind: str) -> tuple[float, float]:
    """``size`` (m) as (width, height): the eight's amplitude a (a number: the eight is 2a
    wide and a high), the circle's diameter (a number), the ellipse's [width, height] (a
    number: a circle)."""
    if size is None:
        size = DEFAULT_SIZE.get(kind, 0.3)
    if isinstance(size, (list, tuple)):
        if kind != "ellipse" or len(size) != 2:
            raise ValueError(f"scenario.size must be a number (m){' or [width, height]' if kind == 'ellipse' else ''}"
                             f" for reference {kind!r}, got {list(size)!r}")
        return (check_positive("scenario.size[0]", size[0]), check_positive("scenario.size[1]", size[1]))
    w = check_positive("scenario.size", size)
    return w, w


def analytic_reference(kind: str, size, speed: float, laps: int) -> Reference:
    """The figure-eight (the lemniscate of Gerono above, starting at the origin heading 45
    deg), the circle or the ellipse (counter-clockwise, starting at the origin heading along
    +x), run at constant speed (by arc length) for ``laps`` laps."""
    w, h = check_size(size, kind)
    n = DENSE_PER_LAP * laps
    u = np.linspace(0.0, 2 * math.pi * laps, n + 1)
    if kind == "eight":
        xy = np.array([w * np.sin(u), w * np.sin(u) * np.cos(u)])
    elif kind in ("circle", "ellipse"):
        xy = np.array([w / 2 * np.sin(u), h / 2 * (1 - np.cos(u))])
    else:
        raise ValueError(f"scenario.reference must be one of {list(KINDS)}, got {kind!r}")
    ref = Reference(kind, np.zeros(u.size), xy)
    ref.t = ref.s / speed
    return ref


def load_waypoints(path, speed: float, laps: int = 1) -> Reference:
    """A waypoints CSV file (header row; columns x, y [m], optional theta_deg, t [s]) as a
    Reference.  ValueError with one line naming the file, the row and the column on a
    missing file or column, a value that is not a finite number, t not strictly increasing,
    fewer than two points, or laps > 1 of a path that does not close."""
    from ..user_input import read_text_file

    name = str(path)
    text = read_text_file(path, "scenario.path")
    rows = list(csv.reader(line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#")))
    if not rows:
        raise ValueError(f"scenario.path {name!r} is empty (it needs a header row with x, y)")
    header = [c.strip() for c in rows[0]]
    for col in ("x", "y"):
        if col not in header:
            raise ValueError(f"scenario.path {name!r}: missing column {col!r} (columns: {', '.join(header)}; "
                             f"needed: x, y, optional theta_deg, t)")
    unknown = [c for c in header if c not in ("x", "y", "theta_deg", "t")]
    if unknown:
        raise ValueError(f"scenario.path {name!r}: unknown column {unknown[0]!r} (known: x, y, theta_deg, t)")
    cols = {c: [] for c in header}
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ValueError(f"scenario.path {name!r}: row {r} has {len(row)} values, the header {len(header)}")
        for c, v in zip(header, row):
            try:
                f = float(v)
            except ValueError:
                f = float("nan")
            if not math.isfinite(f):
                raise ValueError(f"scenario.path {name!r}: row {r}, column {c} is not a finite number ({v.strip()!r})")
            cols[c].append(f)
    if len(cols["x"]) < 2:
        raise ValueError(f"scenario.path {name!r}: needs at least 2 waypoints, got {len(cols['x'])}")
    xy = np.array([cols["x"], cols["y"]])
    if "t" in cols:
        t = np.array(cols["t"])
        bad = np.nonzero(np.diff(t) <= 0)[0]
        if bad.size:
            i = int(bad[0])
            raise ValueError(f"scenario.path {name!r}: t must increase strictly, but row {i + 3} has t = {t[i + 1]:g} "
                             f"after t = {t[i]:g}")
        t = t - t[0]
    else:
        t = None
    theta = np.unwrap(np.radians(cols["theta_deg"])) if "theta_deg" in cols else None
    if laps > 1:
        gap = float(np.hypot(*(xy[:, -1] - xy[:, 0])))
        if gap > CLOSED_TOL_M:
            raise ValueError(f"scenario.laps = {laps} needs a closed path, but the last waypoint of {name!r} is "
                             f"{gap * 1e3:.1f} mm from the first")
        n = xy.shape[1]
        period = None if t is None else t[-1] + (t[1] - t[0])
        xy = np.hstack([xy] + [xy[:, 1:]] * (laps - 1))
        if t is not None:
            t = np.concatenate([t] + [t[1:] + k * (period - (t[1] - t[0])) for k in range(1, laps)])
        if theta is not None:
            turn = theta[-1] - theta[0]
            theta = np.concatenate([theta] + [theta[1:] + k * turn for k in range(1, laps)])
        assert xy.shape[1] == 1 + laps * (n - 1)
    ref = Reference("file", np.zeros(xy.shape[1]) if t is None else t, xy, theta)
    if t is None:
        if ref.length <= 0:
            raise ValueError(f"scenario.path {name!r}: the waypoints do not move (path length 0)")
        keep = np.concatenate([[True], np.diff(ref.s) > 0])  # repeated points would make t repeat
        ref = Reference("file", ref.s[keep] / speed, xy[:, keep], None if theta is None else theta[keep], ref.s[keep])
    return ref


# ---------------------------------------------------------------------------
# feasibility
@dataclass
class Deviation:
    """A stretch of the plan farther than DEVIATION_REPORT_M from the reference."""

    t_start: float
    t_end: float
    t_peak: float
    arc_length: float  # of the reference at the peak, m
    xy: tuple  # reference position at the peak, m
    max_m: float

    def text(self) -> str:
        return (f"t = {self.t_start:.2f}-{self.t_end:.2f} s: up to {self.max_m * 1e3:.1f} mm "
                f"at t = {self.t_peak:.2f} s "
                f"(arc length {self.arc_length:.3f} m, reference ({self.xy[0]:.3f}, {self.xy[1]:.3f}) m)")

    def to_dict(self) -> dict:
        return {"t_start_s": round(self.t_start, 4), "t_end_s": round(self.t_end, 4), "t_peak_s": round(self.t_peak, 4),
                "arc_length_m": round(self.arc_length, 5), "xy_m": [round(v, 5) for v in self.xy],
                "max_deviation_m": self.max_m}


@dataclass
class FeasibleReference:
    """The outcome of ``feasible_plan``: the nominal (a planner.Plan), how far it is from the
    reference at each sample, the stretches where it had to deviate, and the solve."""

    plan: object
    deviation_m: np.ndarray  # (K+1,) distance of the nominal from the reference at each sample
    deviations: list = field(default_factory=list)  # Deviation stretches
    solve_s: float = 0.0
    solver_status: str = ""
    iterations: int = 0
    heading_deviation_deg: np.ndarray | None = None  # (K+1,) |plan - reference| heading, when it has one

    @property
    def max_deviation_m(self) -> float:
        return float(self.deviation_m.max()) if self.deviation_m.size else 0.0


def _sticking_map(slider) -> np.ndarray:
    """J (3, 2): the body twist per unit input [v_n, v_t] of a sticking contact at p_y = 0,
    from the model (``model.body_twist_from_contact_velocity``, linear in the input)."""
    import casadi as ca

    from ..dynamics import model

    x, s = ca.DM([0, 0, 0, 0]), ca.DM(slider.vector())
    return np.column_stack([np.asarray(ca.evalf(model.body_twist_from_contact_velocity(x, ca.DM(e), s))).ravel()
                            for e in ([1, 0], [0, 1])])


def _flow_sx(X, V, h: float):
    """States (3, K) after h from X (3, K) under constant body twists V (3, K): the exact
    rigid-body flow (the same closed form as ``planner.flow``), as CasADi expressions."""
    import casadi as ca

    vx, vy, om = V[0, :], V[1, :], V[2, :]
    a = om * h
    # sin(a)/om and (1 - cos a)/om by their series: |a| <= 0.5 rad here, 1e-12 relative
    s = h * (1 - a**2 / 6 + a**4 / 120 - a**6 / 5040 + a**8 / 362880)
    c = h * (a / 2 - a**3 / 24 + a**5 / 720 - a**7 / 40320 + a**9 / 3628800)
    bx, by = s * vx - c * vy, c * vx + s * vy
    th = X[2, :]
    return ca.vertcat(X[0, :] + ca.cos(th) * bx - ca.sin(th) * by, X[1, :] + ca.sin(th) * bx + ca.cos(th) * by,
                      th + a)


def _cone_rows(slider, k: float):
    """(u) -> the two sticking cone rows of the model with a margin: <= 0 keeps |v_t| within
    the fraction k of the motion cone at p_y = 0."""
    import casadi as ca

    from ..dynamics import model

    u = ca.SX.sym("u", 2)
    x = ca.DM([0, 0, 0, 0])
    s = ca.DM(slider.vector())
    rows = model.cone_constraints(x, u, s, 0)[:2]
    gamma_t, _ = model.motion_cone(x, s)
    return ca.Function("cone", [u], [rows + (1 - k) * gamma_t * u[0]])


def feasible_plan(ref: Reference, slider, mpc, turn_fraction: float = 0.8, x0=None, obstacles=(),
                  margin: float = 0.0, rest_steps: int | None = None, max_iter: int = 400,
                  contact: str = "centre") -> FeasibleReference:
    """The dynamically feasible nominal nearest the reference (see the module docstring).

    ref: the reference; slider, mpc: the controller's model and MPC settings (h, N, input
    bounds); turn_fraction: share of the motion cone the nominal may use (0 < k < 1);
    x0: start state [x, y, theta rad, p_y] (default: at the reference's start, heading
    free); obstacles: list of (x, y, r) circles the footprint (plus ``margin``) must clear;
    contact: "centre" (sticking at p_y = 0) or "free" (off the centre and sliding along the
    face: ``free_contact.py``: solved twice, the second time with its sticking periods kept
    within turn_fraction of the cone, softly; ``_keep_off_the_edges``).
    Raises planner.PlanningError when IPOPT finds no feasible nominal (the message says
    why, e.g. an obstacle on the start)."""
    import casadi as ca

    from . import free_contact
    from .obstacles import cover_circles
    from .planner import Plan, PlannerSettings, PlanningError, _integrate, primitives

    t0 = time.perf_counter()
    h = mpc.h
    K = max(int(math.ceil(ref.duration / h - 1e-9)), 1)
    tk = h * np.arange(K + 1)
    R = ref.position(tk)
    prim = primitives(slider, PlannerSettings(speed=float(np.clip(ref.length / max(ref.duration, 1e-9),
                                                                  max(mpc.v_n_min, 1e-6), mpc.v_n_max)),
                                              turn_fraction=turn_fraction), mpc)
    Jm = _sticking_map(slider)
    X = ca.SX.sym("X", 3, K + 1)
    U = ca.SX.sym("U", 2, K)
    # cost in millimetres: the distance to the reference samples, a small heading term when
    # the reference has one, and a small smoothness term on the inputs
    ex = (X[0, :] - R[0][None, :]) / 1e-3
    ey = (X[1, :] - R[1][None, :]) / 1e-3
    J = ca.sumsqr(ex) + ca.sumsqr(ey)
    th_ref = ref.heading(tk)
    if th_ref is not None:
        J += ca.sumsqr((X[2, :] - th_ref[None, :]) / math.radians(1.0)) * 0.1
    dU = (U[:, 1:] - U[:, :-1]) / 1e-3
    J += 1e-4 * ca.sumsqr(dU)
    free = contact == "free"
    if free:  # the offset a state, changed by slips (free_contact.py)
        P = ca.SX.sym("P", 1, K + 1)
        S = ca.SX.sym("S", 2, K)
        E = ca.SX.sym("E", 2, K)  # intrusions into the cone's edge bands
        edge_on = ca.SX.sym("edge_on")  # 0 in the first solve, 1 in the second
        gaps = free_contact.cone_gaps(slider, P, U)
        g, lbg, ubg, penalty, v_t = free_contact.rows(slider, X, P, U, S, h, _flow_sx, gaps)
        ge, lbge, ubge, edge_penalty = free_contact.edge_rows(gaps, E, turn_fraction)
        J += penalty + edge_on * edge_penalty
        g.append(ca.vec(v_t))  # the pusher's own v_t within its bound
        lbg.append(np.full(K, -mpc.v_t_max))
        ubg.append(np.full(K, mpc.v_t_max))
    else:
        V = ca.mtimes(ca.DM(Jm), U)
        cone = _cone_rows(slider, turn_fraction).map(K)
        g = [ca.vec(X[:, 1:] - _flow_sx(X[:, :-1], V, h)), ca.vec(cone(U))]
        lbg = [np.zeros(3 * K), -np.inf * np.ones(2 * K)]
        ubg = [np.zeros(3 * K), np.zeros(2 * K)]
    if obstacles:
        cx, cy, cr = cover_circles(slider)
        for ox, oy, r in obstacles:
            for bx, by, br in zip(cx, cy, cr):
                c, s_ = ca.cos(X[2, :]), ca.sin(X[2, :])
                px = X[0, :] + c * bx - s_ * by - ox
                py = X[1, :] + s_ * bx + c * by - oy
                g.append(ca.vec(px**2 + py**2))
                lbg.append(np.full(K + 1, (r + br + margin) ** 2))
                ubg.append(np.full(K + 1, np.inf))
    # bounds: the start, the inputs
    lbx_X = np.full((3, K + 1), -np.inf)
    ubx_X = np.full((3, K + 1), np.inf)
    G = _push_out(R, obstacles, margin + 0.5 * math.hypot(slider.a, slider.b) + 0.005)  # guess: around them
    guess_th = _guess_heading(ref, tk, G, prim.r_x)
    if x0 is not None:
        lbx_X[:, 0] = ubx_X[:, 0] = x0[:3]
        guess_th += 2 * math.pi * round((x0[2] - guess_th[0]) / (2 * math.pi))
    else:
        lbx_X[:2, 0] = ubx_X[:2, 0] = R[:, 0]
    vmax = 0.9 * mpc.v_n_max
    lbx_U = np.tile(np.array([[max(mpc.v_n_min, 0.0)], [-mpc.v_t_max]]), (1, K))
    ubx_U = np.tile(np.array([[vmax], [mpc.v_t_max]]), (1, K))
    X_guess = np.vstack([G, guess_th])
    if x0 is not None:
        X_guess[:, 0] = x0[:3]
    U_guess = _guess_inputs(X_guess, prim, h, vmax)
    variables = [X, U]
    guess = [X_guess.ravel(order="F"), U_guess.ravel(order="F")]
    lbx = [lbx_X.ravel(order="F"), lbx_U.ravel(order="F")]
    ubx = [ubx_X.ravel(order="F"), ubx_U.ravel(order="F")]
    if free:
        p_max = free_contact.P_Y_USE * mpc.p_y_max
        lbP, ubP = np.full(K + 1, -p_max), np.full(K + 1, p_max)
        if x0 is not None:
            lbP[0] = ubP[0] = float(np.clip(x0[3], -p_max, p_max))
        variables += [P, S, E]
        guess += [np.zeros(K + 1) if x0 is None else np.full(K + 1, lbP[0]), np.zeros(2 * K), np.zeros(2 * K)]
        lbx += [lbP, np.zeros(2 * K), np.zeros(2 * K)]
        ubx += [ubP, np.full(2 * K, mpc.v_t_max), np.full(2 * K, np.inf)]
    if free:  # the edge rows last (the second solve's start reads them there)
        g, lbg, ubg = g + ge, lbg + lbge, ubg + ubge
    nlp = {"x": ca.veccat(*variables), "f": J, "g": ca.vertcat(*g)}
    if free:
        nlp["p"] = edge_on
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.max_iter": max_iter, "ipopt.tol": 1e-8,
            "ipopt.acceptable_tol": 1e-6, "ipopt.sb": "yes"}
    solver = ca.nlpsol("track_ref", "ipopt", nlp, opts)
    bounds = dict(lbx=np.concatenate(lbx), ubx=np.concatenate(ubx), lbg=np.concatenate(lbg), ubg=np.concatenate(ubg))
    first, x_start = dict(bounds), np.concatenate(guess)
    if free:  # the first solve without the margin: E fixed far above any band (IPOPT drops fixed
        # variables; left free at no cost they made its KKT systems near singular: 37 s instead of 2.5)
        first["lbx"], first["ubx"] = first["lbx"].copy(), first["ubx"].copy()
        first["lbx"][-2 * K:] = first["ubx"][-2 * K:] = x_start[-2 * K:] = mpc.v_n_max + mpc.v_t_max
        first["p"] = 0.0
    res = solver(x0=x_start, **first)
    stats = solver.stats()
    status = str(stats.get("return_status", ""))
    iterations = int(stats.get("iter_count", 0))
    if free and turn_fraction < 1.0 and _converged(stats):
        res, stats, status, iterations = _keep_off_the_edges(solver, res, stats, status, iterations, bounds, K, mpc)
    if not _converged(stats):
        why = "infeasible" if "Infeasible" in status else status
        clear = f" clear of the {len(obstacles)} obstacles by {margin * 1e3:g} mm" if obstacles else ""
        hint = "" if free or obstacles else (
            "; a reference that turns tighter than the motion cone at the face's centre allows (c = "
            f"{slider.c * 1e3:.1f} mm) can be followed off the centre: scenario.contact = \"free\"")
        raise PlanningError(f"no dynamically feasible nominal near the reference{clear} (IPOPT: {why}, "
                            f"{stats.get('iter_count', '?')} iterations){hint}")
    w = np.asarray(res["x"]).ravel()
    Xo = w[:3 * (K + 1)].reshape((3, K + 1), order="F")
    Us = w[3 * (K + 1):3 * (K + 1) + 2 * K].reshape((2, K), order="F")
    Us[0] = np.clip(Us[0], lbx_U[0], ubx_U[0])  # IPOPT's interior point may sit 1e-9 outside
    Us[1] = np.clip(Us[1], lbx_U[1], ubx_U[1])
    n_rest = mpc.N + 1 if rest_steps is None else rest_steps
    if free:
        Po = w[5 * K + 3:6 * K + 4]
        So = np.clip(w[6 * K + 4:8 * K + 4].reshape((2, K), order="F"), 0.0, mpc.v_t_max)
        Us[1] = np.clip(Us[1] + So[0] - So[1], -mpc.v_t_max, mpc.v_t_max)  # the pusher's v_t
        Us = np.hstack([Us, np.zeros((2, n_rest))])
        start = np.array([Xo[0, 0], Xo[1, 0], Xo[2, 0], float(Po[0])])
        Xs = free_contact.rollout(slider, start, Us, h)  # the hybrid model: the nominal the MPC is given
    else:
        Us = np.hstack([Us, np.zeros((2, n_rest))])
        start = np.array([Xo[0, 0], Xo[1, 0], Xo[2, 0], 0.0])
        Xs = _integrate(start, prim.twist(Us), h)  # the exact flow: the nominal the MPC is given
    t = h * np.arange(Xs.shape[1])
    plan = Plan(t=t, Xs=Xs, Us=Us, h=h, t_end=K * h, goal_times=[], segments=[], primitives=prim)
    plan.plan_time_s = time.perf_counter() - t0
    dev = np.hypot(*(Xs[:2, :K + 1] - R))
    out = FeasibleReference(plan, dev, _stretches(ref, tk, dev, R), plan.plan_time_s, status, iterations)
    if th_ref is not None:
        out.heading_deviation_deg = np.degrees(np.abs(np.angle(np.exp(1j * (Xs[2, :K + 1] - th_ref)))))
    return out


def _keep_off_the_edges(solver, res, stats, status, iterations, bounds, K, mpc):
    """The free-contact nominal's second solve (free_contact.EDGE_WEIGHT): the first solve's
    sticking periods kept sticking (their slips bounded to 0) and off the cone's edges (their
    intrusions E penalised), its slipping periods as they were (a slip needs w on an edge),
    started from the first solution.  Returns the second solution when it converges, else the
    first (res, stats, status, iterations).  Variables: [X, U, P, S, E], S and E (2, K) last."""
    w1 = np.array(res["x"]).ravel()
    s0, e0 = 6 * K + 4, 8 * K + 4  # where S and E start
    S1 = w1[s0:e0].reshape((2, K), order="F")
    sticking = np.all(S1 < STICK_SLIP_M_S, axis=0)
    gaps = np.array(res["g"]).ravel()[-2 * K:].reshape((2, K)) - w1[e0:].reshape((2, K), order="F")
    lbx, ubx = bounds["lbx"].copy(), bounds["ubx"].copy()
    S_ub = ubx[s0:e0].reshape((2, K), order="F")
    S_ub[:, sticking] = 0.0
    ubx[s0:e0] = S_ub.ravel(order="F")
    E0 = np.maximum(0.0, -gaps)
    E_lb = np.zeros((2, K))
    E0[:, ~sticking] = E_lb[:, ~sticking] = mpc.v_n_max + mpc.v_t_max  # no margin where it slips
    E_ub = np.where(sticking, np.inf, E_lb)
    lbx[e0:], ubx[e0:] = E_lb.ravel(order="F"), E_ub.ravel(order="F")
    w1[s0:e0] = np.where(np.repeat(sticking[None, :], 2, 0), 0.0, S1).ravel(order="F")
    w1[e0:] = E0.ravel(order="F")
    res2 = solver(x0=w1, p=1.0, lbx=lbx, ubx=ubx, lbg=bounds["lbg"], ubg=bounds["ubg"])
    stats2 = solver.stats()
    iterations += int(stats2.get("iter_count", 0))
    if not _converged(stats2):
        return res, stats, status, iterations
    return res2, stats2, str(stats2.get("return_status", "")), iterations


def _converged(stats) -> bool:
    return bool(stats.get("success", False)) or str(stats.get("return_status", "")) == "Solved_To_Acceptable_Level"


def _push_out(R, obstacles, reach: float) -> np.ndarray:
    """The reference positions (2, n), each moved radially out of any obstacle it is nearer
    than r + reach to (the initial guess of a route around them)."""
    G = np.array(R, float)
    for ox, oy, r in obstacles:
        d = np.hypot(G[0] - ox, G[1] - oy)
        near = d < r + reach
        scale = (r + reach) / np.maximum(d[near], 1e-9)
        G[0, near] = ox + (G[0, near] - ox) * scale
        G[1, near] = oy + (G[1, near] - oy) * scale
    return G


def _guess_heading(ref: Reference, tk, R, r_x: float) -> np.ndarray:
    """Headings of the initial guess: the direction of travel of the guessed path, unwrapped."""
    if ref.theta is not None:
        return ref.heading(tk)
    d = np.gradient(R, axis=1)
    th = np.arctan2(d[1], d[0])
    still = np.hypot(d[0], d[1]) < 1e-12
    if still.any():  # hold the last direction where the reference stops
        idx = np.where(~still, np.arange(th.size), 0)
        th = th[np.maximum.accumulate(idx)]
    return np.unwrap(th)


def _guess_inputs(X, prim, h: float, vmax: float) -> np.ndarray:
    """Inputs of the initial guess: the least-squares inputs of the body twist that would
    carry each guessed state to the next (J is the sticking map at p_y = 0)."""
    d = np.diff(X, axis=1) / h
    c, s = np.cos(X[2, :-1]), np.sin(X[2, :-1])
    V = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]])
    U = np.linalg.lstsq(prim.J, V, rcond=None)[0]
    U[0] = np.clip(U[0], 0.0, vmax)
    return U


def _stretches(ref: Reference, tk, dev, R) -> list:
    """Contiguous stretches where the plan is farther than DEVIATION_REPORT_M from the
    reference, each with its worst point."""
    out = []
    over = dev > DEVIATION_REPORT_M
    k = 0
    while k < over.size:
        if not over[k]:
            k += 1
            continue
        j = k
        while j + 1 < over.size and over[j + 1]:
            j += 1
        if out and tk[k] - tk[out[-1][1]] <= MERGE_GAP_S:  # the plan crossing the reference near one corner
            k = out.pop()[0]
        out.append((k, j))
        k = j + 1
    devs = []
    for k, j in out:
        p = k + int(np.argmax(dev[k:j + 1]))
        devs.append(Deviation(float(tk[k]), float(tk[j]), float(tk[p]), float(ref.arc_length(tk[p])[0]),
                              (float(R[0, p]), float(R[1, p])), float(dev[p])))
    return devs
