"""Face planner: a route through the goals that pushes any face, off its centre, and moves the
pusher between faces.

Pushing face k with a force along its inward normal (no tangential force, so the contact
sticks whatever mu_p is) at the contact offset p_y gives the body twist V = (1, 0, -p_y/c^2)
up to scale in the face frame (``model.py``'s ellipsoidal limit surface; the planner takes
it from the compiled model, not from this formula): the slider's centre moves along the
face's inward normal psi_k while it turns about a point beside the centre, on a circle of
radius c^2 / |p_y|.  So face k makes the slider a Dubins car whose heading is theta + psi_k,
with three motions: straight (p_y = 0), left and right (p_y = -/+ delta_k, delta_k =
``turn_fraction`` of the contact range the controller may use on that face, USABLE of its
half width).  The speed of the centre is ``speed`` on every push: the pusher's normal speed is
raised on turns to keep it, up to 0.9 of v_n_max and v_t_max (slower where it cannot).

Between two pushes the slider rests while the pusher moves: along the face, to a new
contact offset (a slide at v_n = 0, ``slide_speed``, by default 0.9 v_t_max), or round the slider to another face
(``relocation_path``: out along the face's outward normal to a clearance, along the
slider's convex hull grown by the pusher radius and the clearance, and in to the new
contact, at ``relocation_speed``, by default v_n_max).  Both cost time.

The route is the minimum-time one over this discretisation, found exactly by dynamic
programming over the goals: the nodes of each goal are (candidate heading, face of the leg
that arrives, the contact offset it ends with); a leg is one face's Dubins word (every word
of the six is tried, its time including the slides between its segments) and the cost of
a node includes the relocation from the previous leg's face and offset.  What it
guarantees: optimal among routes that switch faces only at the goals (and the start), with
the candidate headings of point goals ``heading_samples`` apart and the three contact
offsets per face; not optimal over all pushing strategies (no switch within a leg, no
sliding while the slider moves, no friction-cone-edge turns).  The last goal is approached
along a straight of ``approach_length`` so that the feedback settles before the slider
stops there.

Units: metres, seconds, radians.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..dynamics.angles import wrap
from ..dynamics.model import NX
from ..dynamics.params import MPCSettings, SliderParams, check_finite, check_positive
from .planner import WORDS, Plan, PlanningError, _dubins_words, _endpoint, _sample, check_goals, flow

USABLE = 0.8  # fraction of a face's half width the controller may use (its p_y bound on that face)
# A word's arc shorter than this (0.1 mm: under 0.2 deg of turn) is no push: its two slides would
# cost 0.16 s, and its nominal never leaves the start (the MPC holds v_n ~ 0: MuJoCo lost the contact).
MIN_PUSH_M = 1e-4
# The straight first pushes tried when a route's first leg is a detour, m. One length: each costs one
# route per face (5 routes in all); (0.04, 0.08) made routes 5-9 % shorter and plans twice as long.
BACK_OFF_M = (0.05,)
DETOUR_S = 3.0  # a first leg this much longer than twice the straight line's time is a detour, s
LEVELS = ("R", "S", "L")  # contact offset levels of a face: +delta (turns right), 0, -delta (turns left)
_LEVEL_INDEX = {k: i for i, k in enumerate(LEVELS)}


@dataclass(frozen=True)
class FacePlannerSettings:
    """How the face planner shapes the route (the ``[scenario]`` keys of ``planner = "faces"``).

    speed: the slider centre's speed on every push, m/s.
    turn_fraction: fraction of the usable contact range (USABLE of a face's half width) the
        turns use, in (0, 1): more turns tighter and leaves less room for the feedback.
    approach_length: straight run-in to every goal, m.
    heading_samples: candidate headings at each point goal.
    relocation_speed: pusher speed when it moves round the slider, m/s (None: v_n_max).
    slide_speed: pusher speed along a face when it moves the contact point, m/s (None: 0.9 v_t_max).
    clearance: gap the pusher keeps from the slider when it moves round it, m.
    pusher_radius: m.
    """

    speed: float = 0.05
    turn_fraction: float = 0.6
    approach_length: float = 0.03
    heading_samples: int = 36
    relocation_speed: float | None = None
    slide_speed: float | None = None
    clearance: float = 0.003
    pusher_radius: float = 0.005

    def __post_init__(self):
        s = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen)
        s("speed", check_positive("planner.speed", self.speed))
        k = check_finite("planner.turn_fraction", self.turn_fraction)
        if not 0.0 < k < 1.0:
            raise ValueError(f"planner.turn_fraction must lie in (0, 1), got {self.turn_fraction!r}")
        s("turn_fraction", k)
        a = check_finite("planner.approach_length", self.approach_length)
        if not 0.0 <= a <= 1.0:
            raise ValueError(f"planner.approach_length must lie in [0, 1] m, got {self.approach_length!r}")
        s("approach_length", a)
        n = self.heading_samples
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 4 <= n <= 720:
            raise ValueError(f"planner.heading_samples must be an integer in [4, 720], got {n!r}")
        if self.relocation_speed is not None:
            s("relocation_speed", check_positive("planner.relocation_speed", self.relocation_speed))
        if self.slide_speed is not None:
            s("slide_speed", check_positive("planner.slide_speed", self.slide_speed))
        c = check_finite("planner.clearance", self.clearance)
        if not 0.0 <= c <= 0.1:
            raise ValueError(f"planner.clearance must lie in [0, 0.1] m, got {self.clearance!r}")
        s("clearance", c)
        s("pusher_radius", check_positive("planner.pusher_radius", self.pusher_radius))


# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class FaceMotion:
    """One face's three pushes: per level (R, S, L) the contact offset p_y (m), the input u
    (2,) in the face frame (m/s), the body twist V (3,) in the BODY frame (rotated by psi)."""

    face: int
    psi: float
    delta: float
    p_y: tuple
    u: tuple
    V: tuple
    J: tuple  # per level: (3, 2) body-frame twist per unit face-frame input while sticking
    radius: float  # turning radius of the centre, m
    speed: tuple = ()  # per level, the centre's speed, m/s


class _Twist:
    """The ``primitives`` of a push phase's Plan: a constant J (sticking at fixed p_y)."""

    def __init__(self, J: np.ndarray, kind: str, u: np.ndarray):
        self.J, self.u = J, {kind: u}

    def twist(self, u: np.ndarray) -> np.ndarray:
        return self.J @ u


def face_motions(shape, slider: SliderParams, mpc: MPCSettings, settings: FacePlannerSettings,
                 model=None) -> list[FaceMotion]:
    """The pushes of every face of ``shape``, from the compiled model (faces whose foot of the
    perpendicular from the centre lies off the face cannot be pushed straight: left out)."""
    from ..dynamics import native  # the compiled model

    f = (model or native.load()).fn["pscg_dynamics"]
    out = []
    for face in shape.faces:
        w = reachable_half_width(shape, face, settings.pusher_radius)
        if w <= 1e-4:  # no room to push straight (or the foot of the perpendicular off the face)
            continue
        delta = settings.turn_fraction * USABLE * w
        s = face.slider(slider).vector()
        c, sn = math.cos(face.psi), math.sin(face.psi)
        rot = np.array([[c, -sn, 0.0], [sn, c, 0.0], [0.0, 0.0, 1.0]])
        ps, us, Vs, Js = [], [], [], []
        for level in LEVELS:
            p = {"R": delta, "S": 0.0, "L": -delta}[level]
            cols = []
            for e in ((1.0, 0.0), (0.0, 1.0)):  # sticking: V linear in u, two evaluations give J
                F, _ = f([0.0, 0.0, 0.0, p], list(e), s)
                cols.append(np.asarray(F)[:3, 0])
            J = np.column_stack(cols)  # face-frame twist per unit input
            # the input whose twist has no sideways component: the force along the normal
            t = -J[1, 0] / J[1, 1]
            V1 = J @ np.array([1.0, t])
            # the centre moves at `speed`, or slower where that needs more than 0.9 of the input bounds
            # (a turn on a face close to the centre): the feedback keeps a tenth of them
            v_n = min(settings.speed / V1[0], 0.9 * mpc.v_n_max, 0.9 * mpc.v_t_max / max(abs(t), 1e-12))
            u = v_n * np.array([1.0, t])
            ps.append(p), us.append(u), Vs.append(rot @ (J @ u)), Js.append(rot @ J)
        om_L, om_R = Vs[2][2], Vs[0][2]
        if not (om_L > 0 > om_R and abs(Vs[1][2]) < 1e-12):
            raise PlanningError(f"face {face.index}: unexpected turn rates {om_L}, {om_R}")
        speeds = tuple(float(math.hypot(V[0], V[1])) for V in Vs)
        radius = speeds[2] / om_L
        out.append(FaceMotion(face.index, face.psi, delta, tuple(ps), tuple(us), tuple(Vs), tuple(Js), radius, speeds))
    if not out:
        raise PlanningError("the shape has no face that can be pushed")
    return out


# ---------------------------------------------------------------------------
# Pusher moves round the slider (body frame, centre of friction at the origin)
def _distance_to_polygon(p: np.ndarray, V: np.ndarray) -> float:
    a, b = V, np.roll(V, -1, axis=0)
    d = b - a
    f = np.clip(np.einsum("ij,ij->i", p - a, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)
    return float(np.min(np.hypot(*(a + f[:, None] * d - p).T)))


def reachable_half_width(shape, face, pusher_radius: float, samples: int = 200) -> float:
    """The largest w such that a pusher disc touching the face at any p_y in [-w, w] stays clear
    of the rest of the polygon (a contact next to an inner corner, as on the T's stem under its
    bar, is not reachable); 0 when the foot of the perpendicular lies off the face."""
    w = face.half_width
    if w <= 0:
        return 0.0
    n_out = -np.array([math.cos(face.psi), math.sin(face.psi)])
    ok = 0.0
    for p in np.linspace(0.0, w, samples + 1):
        clear = all(_distance_to_polygon(face.contact_point(q) + pusher_radius * n_out, shape.vertices)
                    >= pusher_radius * (1 - 1e-9) for q in (p, -p))
        if not clear:
            break
        ok = p
    return float(ok)


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull, CCW (monotone chain)."""
    pts = sorted(map(tuple, np.asarray(points, float)))
    if len(pts) < 3:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def grown_hull(vertices: np.ndarray, r: float, arc_step: float = math.radians(10)) -> np.ndarray:
    """The convex hull grown by r (its rounded corners as arcs), a closed CCW polyline (n, 2)
    whose every point lies at distance >= r from the hull (exactly r on edges and arcs)."""
    H = _hull(vertices)
    n = len(H)
    pts = []
    for i in range(n):
        prev, cur, nxt = H[i - 1], H[i], H[(i + 1) % n]
        e_in, e_out = cur - prev, nxt - cur
        n_in = np.array([e_in[1], -e_in[0]]) / np.hypot(*e_in)  # outward normal of a CCW edge
        n_out = np.array([e_out[1], -e_out[0]]) / np.hypot(*e_out)
        a0, a1 = math.atan2(n_in[1], n_in[0]), math.atan2(n_out[1], n_out[0])
        a1 = a0 + (a1 - a0) % (2 * math.pi)
        k = max(int(math.ceil((a1 - a0) / arc_step)), 1)
        # points on the arc at radius r / cos(half step): the chords stay outside the arc
        rr = r / math.cos(0.5 * (a1 - a0) / k)
        for j in range(k + 1):
            a = a0 + (a1 - a0) * j / k
            rad = r if j in (0, k) else rr
            pts.append(cur + rad * np.array([math.cos(a), math.sin(a)]))
    return np.array(pts)


def _project(poly: np.ndarray, p: np.ndarray) -> tuple[float, np.ndarray]:
    """Arc-length position on the closed polyline of the point nearest p, and that point."""
    a, b = poly, np.roll(poly, -1, axis=0)
    d = b - a
    L = np.hypot(d[:, 0], d[:, 1])
    f = np.clip(np.einsum("ij,ij->i", p - a, d) / np.maximum(L * L, 1e-300), 0.0, 1.0)
    q = a + f[:, None] * d
    i = int(np.argmin(np.hypot(*(q - p).T)))
    s0 = np.concatenate([[0.0], np.cumsum(L)])
    return float(s0[i] + f[i] * L[i]), q[i]


def _walk(poly: np.ndarray, s1: float, s2: float) -> np.ndarray:
    """The vertices of the closed polyline strictly between arc lengths s1 and s2, along the
    shorter way round."""
    a, b = poly, np.roll(poly, -1, axis=0)
    L = np.hypot(*(b - a).T)
    s0 = np.concatenate([[0.0], np.cumsum(L)])
    total = s0[-1]
    fwd = (s2 - s1) % total
    n = len(poly)
    if fwd <= total - fwd:
        idx = [i for i in range(n) if 0 < (s0[i] - s1) % total < fwd]
        idx.sort(key=lambda i: (s0[i] - s1) % total)
    else:
        idx = [i for i in range(n) if 0 < (s1 - s0[i]) % total < total - fwd]
        idx.sort(key=lambda i: (s1 - s0[i]) % total)
    return poly[idx]


def _exit_point(poly: np.ndarray, p: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Where the ray p + t n (t >= 0) leaves the closed polyline (p inside or on it): the
    farthest crossing of every edge (solved for all edges at once, Cramer's rule)."""
    a = poly
    d = np.roll(poly, -1, axis=0) - a
    det = -n[0] * d[:, 1] + d[:, 0] * n[1]  # det [[n, -d]]
    r = a - p
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (-r[:, 0] * d[:, 1] + d[:, 0] * r[:, 1]) / det
        s = (n[0] * r[:, 1] - n[1] * r[:, 0]) / det
    ok = (np.abs(det) > 1e-15) & (t >= -1e-12) & (s >= -1e-12) & (s <= 1 + 1e-12)
    return p + (float(t[ok].max()) if ok.any() else 0.0) * n


def relocation_path(shape, face_from, p_from: float, face_to, p_to: float, settings: FacePlannerSettings,
                    hull: np.ndarray | None = None) -> np.ndarray:
    """The pusher centre's path (n, 2), body frame, from touching face ``face_from`` at p_from to
    touching ``face_to`` at p_to: out along the outward normal to the grown hull, along it the
    shorter way, and in."""
    r_touch = settings.pusher_radius
    r_free = settings.pusher_radius + settings.clearance
    poly = grown_hull(shape.vertices, r_free) if hull is None else hull  # (a planner keeps its own)
    pts = []
    for face, p in ((face_from, p_from), (face_to, p_to)):
        n_out = -np.array([math.cos(face.psi), math.sin(face.psi)])
        touch = face.contact_point(p) + r_touch * n_out
        out = _exit_point(poly, face.contact_point(p) + r_free * n_out, n_out)
        pts.append((touch, out))
    (t1, o1), (t2, o2) = pts
    s1, _ = _project(poly, o1)
    s2, _ = _project(poly, o2)
    middle = _walk(poly, s1, s2)
    return np.vstack([t1, o1, *middle, o2, t2]) if len(middle) else np.vstack([t1, o1, o2, t2])


def path_length(path: np.ndarray) -> float:
    return float(np.sum(np.hypot(*np.diff(path, axis=0).T)))


# ---------------------------------------------------------------------------
@dataclass
class Push:
    """A push of face ``face`` at contact offset p_y: the centre travels ``length`` m along a
    straight (kind S) or a circle (L, R) in ``duration`` s, with the face-frame input u."""

    face: int
    p_y: float
    kind: str
    length: float
    duration: float
    u: np.ndarray
    J: np.ndarray  # body-frame twist per unit input
    start: np.ndarray = None  # planned world state at the start [x, y, theta, p_y]

    @property
    def twist(self) -> np.ndarray:
        return self.J @ self.u


@dataclass
class Relocate:
    """The slider rests while the pusher moves: along the face (``slide``, v_n = 0) or round the
    slider to another face (``switch``; ``path`` the pusher centre in the body frame)."""

    face_from: int
    p_from: float
    face_to: int
    p_to: float
    duration: float
    kind: str  # "slide" | "switch"
    path: np.ndarray | None = None
    start: np.ndarray = None  # world state of the slider while it rests


@dataclass
class FaceSchedule:
    """A face plan: phases (Push / Relocate) in order; ``goal_phases[i]``: the phase at whose end
    goal i is reached; ``headings``: the body heading at each goal, rad."""

    phases: list
    goal_phases: list
    headings: list
    total_time: float
    plan_time_s: float = 0.0
    motions: dict = field(default_factory=dict)  # face index -> FaceMotion
    psi: dict = field(default_factory=dict)  # face index -> psi

    def switches(self) -> int:
        return sum(1 for p in self.phases if isinstance(p, Relocate) and p.kind == "switch")

    def push_plan(self, i: int, h: float, rest_steps: int, start=None) -> Plan:
        """The world-frame nominal of push phase i (a standard Plan, ending at rest), from its
        planned start or from ``start`` (a measured pose; p_y is the phase's)."""
        ph = self.phases[i]
        x0 = np.array(ph.start if start is None else start, float)
        x0[3] = ph.p_y
        prim = _Twist(ph.J, ph.kind, ph.u)
        plan = _sample(x0, [(ph.kind, ph.length, ph.duration)], prim, h, rest_steps)
        plan.Xs[3] = ph.p_y  # (_sample starts every plan at the face's centre)
        plan.goal_times = []
        return plan

    def phase_times(self) -> np.ndarray:
        """Start time of each phase and the end of the last, s."""
        return np.concatenate([[0.0], np.cumsum([ph.duration for ph in self.phases])])

    def state_at(self, tau) -> np.ndarray:
        """Planned world states (4, n) at times tau (n,) along the route: the exact flow of each
        push, the slider at rest while the pusher relocates."""
        tau = np.clip(np.atleast_1d(np.asarray(tau, float)), 0.0, self.total_time)
        bounds = self.phase_times()
        k = np.clip(np.searchsorted(bounds, tau, side="right") - 1, 0, len(self.phases) - 1)
        out = np.empty((NX, tau.size))
        for i in np.unique(k):
            m = k == i
            ph = self.phases[i]
            if isinstance(ph, Push):
                out[:, m] = flow(np.repeat(ph.start[:, None], m.sum(), axis=1),
                                 np.repeat(ph.twist[:, None], m.sum(), axis=1), tau[m] - bounds[i])
            else:
                out[:, m] = ph.start[:, None]
        return out

    def pusher_paths(self) -> list:
        """(start time s, world-frame path (n, 2)) of every move of the pusher round the slider."""
        out, t = [], 0.0
        for ph in self.phases:
            if isinstance(ph, Relocate) and ph.path is not None:
                c, s_ = math.cos(ph.start[2]), math.sin(ph.start[2])
                R = np.array([[c, -s_], [s_, c]])
                out.append((t, ph.path @ R.T + ph.start[:2]))
            t += ph.duration
        return out

    def world_path(self, h: float = 0.05) -> np.ndarray:
        """The planned states (4, n) of the whole route (relocations as rests), for plots."""
        xs = []
        for i, ph in enumerate(self.phases):
            if isinstance(ph, Push):
                p = self.push_plan(i, h, 1)
                xs.append(p.Xs)
        return np.hstack(xs) if xs else np.zeros((NX, 0))


def _level_of(kinds: tuple, lengths: np.ndarray, which: str) -> np.ndarray:
    """Per element, the level index (LEVELS) of the first / last segment of non-zero length
    (a word of zero total length keeps its middle one)."""
    nz = lengths > 1e-9
    order = (0, 1, 2) if which == "first" else (2, 1, 0)
    out = np.full(lengths.shape[1:], _LEVEL_INDEX[kinds[1]], int)
    for i in reversed(order):
        out = np.where(nz[i], _LEVEL_INDEX[kinds[i]], out)
    return out


def _word_time(kinds, lengths, speed, delta, slide_speed):
    """Duration of a word: its segments at their level's ``speed`` (per level, LEVELS order) and
    the slides between segments of different levels (delta per level step)."""
    nz = lengths > 1e-9
    t = sum(lengths[i] / speed[_LEVEL_INDEX[k]] for i, k in enumerate(kinds))
    # transitions between consecutive non-zero segments (a zero middle segment is skipped)
    lv = [_LEVEL_INDEX[k] for k in kinds]
    pair = lambda i, j: np.abs(lv[i] - lv[j]) * delta / slide_speed  # noqa: E731
    t = t + np.where(nz[0] & nz[1], pair(0, 1), 0.0) + np.where(nz[1] & nz[2], pair(1, 2), 0.0)
    t = t + np.where(nz[0] & ~nz[1] & nz[2], pair(0, 2), 0.0)
    return t


class FacePlanner:
    """Plans FaceSchedules for one shape, model and settings (the relocation table is built once)."""

    def __init__(self, shape, slider: SliderParams, mpc: MPCSettings | None = None,
                 settings: FacePlannerSettings | None = None, model=None):
        self.shape, self.slider = shape, slider
        self.mpc = mpc or MPCSettings()
        self.settings = settings or FacePlannerSettings()
        self.motions = face_motions(shape, slider, self.mpc, self.settings, model)
        self.faces = {f.index: f for f in shape.faces}
        self.v_reloc = self.settings.relocation_speed or self.mpc.v_n_max
        self.v_slide = self.settings.slide_speed or 0.9 * self.mpc.v_t_max
        self.hull = grown_hull(shape.vertices, self.settings.pusher_radius + self.settings.clearance)
        F = len(self.motions)
        self.reloc = np.zeros((F, 3, F, 3))
        for a, ma in enumerate(self.motions):
            for ea in range(3):
                for b, mb in enumerate(self.motions):
                    for eb in range(3):
                        self.reloc[a, ea, b, eb] = self.relocation_time(ma.face, ma.p_y[ea], mb.face, mb.p_y[eb])

    def with_slider(self, slider: SliderParams, model=None) -> "FacePlanner":
        """The same planner for another model of the same shape (an adapted c): the pushes are
        computed again, the relocation table (geometry only) is kept."""
        new = object.__new__(FacePlanner)
        new.__dict__.update(self.__dict__)
        new.slider = slider
        new.motions = face_motions(self.shape, slider, self.mpc, self.settings, model)
        return new

    def relocation_time(self, face_a: int, p_a: float, face_b: int, p_b: float) -> float:
        if face_a == face_b:
            return abs(p_a - p_b) / self.v_slide
        path = relocation_path(self.shape, self.faces[face_a], p_a, self.faces[face_b], p_b, self.settings, self.hull)
        return path_length(path) / self.v_reloc

    # -----------------------------------------------------------------
    def plan(self, start, face: int, goals, back_off: bool = True) -> FaceSchedule:
        """The minimum-time schedule from world state ``start`` [x, y, theta, p_y] with the pusher
        on ``face`` through ``goals`` (Goal list, or [[x, y], ...] / [[x, y, theta_deg], ...]).

        The route over the goals (``_route``); when its first leg is a detour (longer than
        DETOUR_S plus twice the straight line's time: the slider near its next goal, or across
        from it, where the straight run-in needs a loop), also every route that begins with a
        straight push of BACK_OFF_M on any face, the switch at its end free: the fastest wins
        (``back_off=False``: the route alone, for the obstacle search's many candidate routes)."""
        t0 = time.perf_counter()
        sched = self._route(start, face, goals)
        if back_off and self._first_leg_is_detour(sched, start, goals):
            sched = min([sched, *self._backed_off(start, face, goals)], key=lambda s: s.total_time)
        sched.plan_time_s = time.perf_counter() - t0
        return sched

    def _first_leg_is_detour(self, sched: FaceSchedule, start, goals) -> bool:
        g = check_goals(goals)[0]
        t_first = float(sched.phase_times()[sched.goal_phases[0] + 1])
        straight = math.hypot(g.xy[0] - start[0], g.xy[1] - start[1]) / self.settings.speed
        return t_first > 2.0 * straight + DETOUR_S

    def _backed_off(self, start, face: int, goals) -> list:
        """The routes that begin with a straight push of each BACK_OFF_M on each face."""
        start = np.asarray(start, float)
        out = []
        for m in self.motions:
            p = float(m.p_y[1])  # the straight push: the face's centre
            for L in BACK_OFF_M:
                first = []
                if (m.face, p) != (face, float(start[3])):
                    kind = "slide" if m.face == face else "switch"
                    path = None if kind == "slide" else relocation_path(
                        self.shape, self.faces[face], float(start[3]), self.faces[m.face], p, self.settings, self.hull)
                    first.append(Relocate(face, float(start[3]), m.face, p, self.relocation_time(face, start[3], m.face, p),
                                          kind, path, start=start.copy()))
                x0 = np.r_[start[:3], p]
                first.append(Push(m.face, p, "S", L, L / m.speed[1], m.u[1], m.J[1], start=x0.copy()))
                x1 = flow(x0[:, None], m.V[1][:, None], L / m.speed[1])[:, 0]
                try:
                    rest = self._route(x1, m.face, goals)
                except PlanningError:
                    continue
                n = len(first)
                rest.phases = first + rest.phases
                rest.goal_phases = [gp + n for gp in rest.goal_phases]
                rest.total_time += sum(ph.duration for ph in first)
                out.append(rest)
        return out

    def _route(self, start, face: int, goals) -> FaceSchedule:
        """The minimum-time schedule over the goals, switches at the start and the goals only."""
        t0 = time.perf_counter()
        st = self.settings
        start = np.asarray(start, float).reshape(-1)
        if start.shape != (NX,) or not np.all(np.isfinite(start)):
            raise ValueError(f"start state must be 4 finite numbers [x, y, theta, p_y], got {start.tolist()}")
        start = start.copy()
        start[2] = wrap(start[2])
        goals = check_goals(goals)
        M = self.motions
        F = len(M)
        fidx = [m.face for m in M]
        if face not in fidx:
            raise PlanningError(f"the pusher's face {face} is not a face the planner can push")
        # start node: one heading, the pusher at (face, p_y); its relocation to every (face, level)
        reloc_start = np.array([[self.relocation_time(face, start[3], m.face, m.p_y[e]) for e in range(3)]
                                for m in M])  # (F, 3)
        prev_xy = start[:2]
        prev_th = np.array([start[2]])
        cost = None  # (n_prev, F, 3) after the first stage
        back = []
        for gi, g in enumerate(goals):
            last = True  # every goal has its run-in (a push ends at rest at each goal: the feedback settles first)
            th = np.array([g.theta]) if g.theta is not None else np.arange(st.heading_samples) * (2 * math.pi / st.heading_samples)
            n_prev, n_next = len(prev_th), len(th)
            new_cost = np.full((n_next, F, 3), np.inf)
            bp = np.zeros((n_next, F, 3, 4), int)  # (j_prev, word, k_prev, e_prev)
            for k, m in enumerate(M):
                # car k: heading theta + psi_k, radius m.radius
                a0 = prev_th[:, None] + m.psi
                a1 = np.broadcast_to(th[None, :] + m.psi, (n_prev, n_next))
                ex = g.xy[0] - (st.approach_length * np.cos(a1) if last else 0.0)
                ey = g.xy[1] - (st.approach_length * np.sin(a1) if last else 0.0)
                dx, dy = ex - prev_xy[0], ey - prev_xy[1]
                d = np.hypot(dx, dy) / m.radius
                chord = np.arctan2(dy, dx)
                words = _dubins_words(np.mod(a0 - chord, 2 * math.pi), np.mod(a1 - chord, 2 * math.pi), d)
                if cost is None:  # from the start: relocation from the pusher's contact
                    best_f = reloc_start[k][None, :]  # (1, 3)
                    arg_f = np.zeros((1, 3, 2), int)
                    arg_f[0, :, 0] = -1
                else:
                    tot = cost[:, :, :, None] + self.reloc[None, :, :, k, :]  # (n_prev, F, 3, 3 first)
                    flat = tot.reshape(n_prev, F * 3, 3)
                    am = np.argmin(flat, axis=1)  # (n_prev, 3)
                    best_f = np.take_along_axis(flat, am[:, None, :], 1)[:, 0, :]
                    arg_f = np.stack([am // 3, am % 3], axis=-1)  # (n_prev, 3, 2)
                for wi, w in enumerate(WORDS):
                    lengths = np.stack(np.broadcast_arrays(*words[w])) * m.radius  # (3, n_prev, n_next)
                    ok = np.all(np.isfinite(lengths), axis=0)
                    lengths = np.where(np.isfinite(lengths), lengths, 0.0)
                    tw = _word_time(w, lengths, m.speed, m.delta, self.v_slide)
                    first = _level_of(w, lengths, "first")
                    lastl = _level_of(w, lengths, "last")
                    if last:  # the straight run-in
                        tw = tw + st.approach_length / m.speed[1] + np.abs(lastl - 1) * m.delta / self.v_slide
                        lastl = np.ones_like(lastl)
                    c = np.take_along_axis(best_f, first, 1) if best_f.shape[0] == n_prev else best_f[0][first]
                    total = np.where(ok, c + tw, np.inf)  # (n_prev, n_next)
                    for e in range(3):
                        te = np.where(lastl == e, total, np.inf)
                        jp = np.argmin(te, axis=0)
                        val = te[jp, np.arange(n_next)]
                        better = val < new_cost[:, k, e]
                        if better.any():
                            new_cost[better, k, e] = val[better]
                            fsel = first[jp, np.arange(n_next)][better]
                            if cost is None:
                                kp, ep = np.full(fsel.shape, -1), np.full(fsel.shape, -1)
                            else:
                                kp = arg_f[jp[better], fsel, 0]
                                ep = arg_f[jp[better], fsel, 1]
                            bp[better, k, e] = np.stack([jp[better], np.full(fsel.shape, wi), kp, ep], axis=-1)
            back.append((g, th, bp))
            cost = new_cost
            prev_xy, prev_th = np.array(g.xy), th
        if not np.any(np.isfinite(cost)):
            raise PlanningError("no face route found through the goals")
        j, k, e = np.unravel_index(int(np.argmin(cost)), cost.shape)
        total_time = float(cost[j, k, e])
        legs = []  # (goal, heading, face k, word) from the last goal back
        for g, th, bp in reversed(back):
            jp, wi, kp, ep = bp[j, k, e]
            legs.append((g, float(th[j]), int(k), WORDS[int(wi)]))
            j, k, e = int(jp), int(kp), int(ep)
        legs.reverse()
        sched = self._phases(start, face, legs)
        sched.total_time = total_time
        sched.plan_time_s = time.perf_counter() - t0
        return sched

    def _phases(self, start, face, legs) -> FaceSchedule:
        """The phases of the chosen legs, each push's start state by the exact flow."""
        st = self.settings
        phases, goal_phases, headings = [], [], []
        x = np.array(start, float)
        cur_face, cur_p = face, float(start[3])
        for gi, (g, th_g, k, w) in enumerate(legs):
            m = self.motions[k]
            last = True  # as in plan(): every goal has its run-in
            a1 = th_g + m.psi
            ex = g.xy[0] - (st.approach_length * math.cos(a1) if last else 0.0)
            ey = g.xy[1] - (st.approach_length * math.sin(a1) if last else 0.0)
            dx, dy = ex - x[0], ey - x[1]
            d = math.hypot(dx, dy) / m.radius
            chord = math.atan2(dy, dx)
            a0 = x[2] + m.psi
            ws = _dubins_words(np.mod(np.array(a0 - chord), 2 * math.pi), np.mod(np.array(a1 - chord), 2 * math.pi),
                               np.array(d))
            lengths = [float(v) * m.radius for v in ws[w]]
            ex_, ey_, eth = _endpoint((x[0], x[1], a0), w, lengths, m.radius)
            miss = math.hypot(ex_ - ex, ey_ - ey) + abs(wrap(eth - a1)) * m.radius
            if not miss < 1e-6:
                raise PlanningError(f"face leg {w} to goal {gi + 1} misses its end by {miss:.2e}")
            segs = [(kind, L) for kind, L in zip(w, lengths) if L > MIN_PUSH_M]
            if last and st.approach_length > 0:
                segs.append(("S", st.approach_length))
            for kind, L in segs:
                e = _LEVEL_INDEX[kind]
                p = m.p_y[e]
                if (m.face, p) != (cur_face, cur_p):
                    kind_r = "slide" if m.face == cur_face else "switch"
                    path = None if kind_r == "slide" else relocation_path(
                        self.shape, self.faces[cur_face], cur_p, self.faces[m.face], p, st, self.hull)
                    phases.append(Relocate(cur_face, cur_p, m.face, p, self.relocation_time(cur_face, cur_p, m.face, p),
                                           kind_r, path, start=x.copy()))
                    cur_face, cur_p = m.face, p
                phases.append(Push(m.face, p, kind, L, L / m.speed[e], m.u[e], m.J[e], start=np.r_[x[:3], p]))
                x = flow(np.r_[x[:3], p][:, None], m.V[e][:, None], L / m.speed[e])[:, 0]  # the exact flow
            goal_phases.append(len(phases) - 1)
            headings.append(th_g)
        return FaceSchedule(phases, goal_phases, headings, 0.0,
                            motions={m.face: m for m in self.motions}, psi={f.index: f.psi for f in self.shape.faces})
