"""The finish: short corrective pushes ("nudges") that bring the block inside the 95 % coverage
when the route has ended a few mm from the goal.

Why.  The success rule is coverage > 0.95 of the T's 6300 px^2: 315 px^2 may be uncovered.  Measured
with the env's own ``_get_coverage`` (tests/test_pusht.py), a shift of the block by d along either
of its axes uncovers 120 d px^2 (the T is 120 px wide and 120 px tall), a turn uncovers 127 px^2
per degree; the shifts' losses add, a turn's adds at most its own:
coverage >= 1 - (|e_x| + |e_y| + 1.06 mm/deg |e_theta|) / 52.5 mm (equal without a turn).
So the budget is 2.62 mm of |e_x| + |e_y| (e in the block's frame), or 2.48 deg, or a mix: the
planner's route ends exactly at the goal, but the feedback ends it 1-2.5 mm to the side (the FOM
at mu_p = 0 turns the block back onto the path's heading, not onto its line: a turn that lags by
1 deg leaves the block 1-2 mm to the side, and a straight push cannot move it sideways).  A new
route to a goal 2.5 mm to the side is a loop of 10-15 s (the T pushed by its bar is a car with a
70 mm turning radius), longer than the episode has left.

What.  The block can be moved along either of its axes with (almost) no turn, by the four faces
whose normal passes (almost) through the centre of gravity: the bar's top and the stem's end
(the planner's faces 6 and 2) along the stem, and the stem's two sides along the bar, pushed
just below the shoulder, where a 15 px disc fits (FINISH_SHOULDER_M under the bar: the centre of
gravity's line itself is where the disc would touch the bar too; the offset turns the block
0.04 deg per mm pushed).  A nudge moves the agent round the block's grown hull to the face, closes
in at NUDGE_SPEED and pushes until the block's error along that axis is 0, measured each step;
then it backs off.  The next nudge is the one needed (error above FINISH_TOL_M) whose face the
agent reaches first.  Only small errors are finished so (FINISH_RADIUS_M, FINISH_ANGLE_DEG);
otherwise, or after MAX_NUDGES, the controller plans a route again.
"""
from __future__ import annotations

import math

import numpy as np

from ..planning.faces import _exit_point, _project, _walk, path_length
from . import adapter as ad

FINISH_TOL_M = 0.3e-3  # an axis is done within this (two of them: 0.6 mm of the 2.62 mm budget)
FINISH_RADIUS_M = 0.012  # finished by nudges when the block is this close to the goal...
FINISH_ANGLE_DEG = 1.5  # ... and this close in heading (the nudges do not turn it)
FINISH_SHOULDER_M = 0.002  # the stem's sides are pushed this far below the shoulder's reach
NUDGE_SPEED = 0.02  # m/s into the face and while pushing (the servo then overshoots < 0.1 mm)
STANDOFF_M = 0.003  # the agent arrives, and backs off, this far from the face
MAX_NUDGES = 8
NUDGE_TIMEOUT_S = 3.0  # a nudge's push still going after this long is ended (a move: this late, given up)
ARRIVED_M = 0.0005


def goal_error(x, goal) -> tuple[np.ndarray, float]:
    """The block's offset from the goal in its own frame (m, (2,)) and its heading error (rad)."""
    th = float(x[2])
    d = np.asarray(x[:2], float) - np.asarray(goal[:2], float)
    c, s = math.cos(th), math.sin(th)
    return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]]), math.remainder(th - float(goal[2]), 2 * math.pi)


def _edges(V):
    return [(V[i], V[(i + 1) % len(V)]) for i in range(len(V))]


def _segment_distance(p, a, b) -> float:
    ab = b - a
    t = float(np.clip((p - a) @ ab / max(ab @ ab, 1e-18), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + t * ab)))


def nudge_contacts(shape, r: float = ad.AGENT_RADIUS_PX * ad.PX, margin: float = FINISH_SHOULDER_M,
                   step: float = 2.5e-4) -> dict:
    """For each body axis direction (+x, -x, +y, -y): (face, p_y, body contact point) of the face
    whose inward normal is that direction, at the offset nearest its foot of the perpendicular
    where the disc touching it clears every other edge by ``margin``."""
    V = np.asarray(shape.vertices, float)
    out = {}
    for key, d in (("+x", (1, 0)), ("-x", (-1, 0)), ("+y", (0, 1)), ("-y", (0, -1))):
        best = None
        for f in shape.faces:
            if f.normal @ np.array(d, float) < 1.0 - 1e-9:
                continue
            on_face = lambda v: abs(f.normal @ v + f.distance) < 1e-9  # noqa: E731 (the face's own edge)
            others = [(a, b) for a, b in _edges(V) if not (on_face(a) and on_face(b))]
            for p in sorted(np.arange(f.lo, f.hi + 1e-12, step), key=abs):
                q = f.contact_point(p)
                centre = q - r * f.normal
                if min(_segment_distance(centre, a, b) for a, b in others) >= r + margin:
                    if best is None or abs(p) < abs(best[1]):
                        best = (f, float(p), q)
                    break
        if best is not None:
            out[key] = best
    return out


def path_to(x, agent, hull, point, n_out, end_gap: float, clearance: float,
            r: float = ad.AGENT_RADIUS_PX * ad.PX) -> np.ndarray:
    """The agent's path (world, m) from where it is to ``end_gap`` off the block at the body-frame
    contact ``point`` (outward normal ``n_out``): onto the grown hull, round it the shorter way,
    and in along the normal (``controller``'s switch paths)."""
    body = to_body(x, agent)
    stand = point + (r + end_gap) * n_out
    out_to = _exit_point(hull, point + (r + clearance) * n_out, n_out)
    s1, start = onto_hull(hull, body)
    s2, _ = _project(hull, out_to)
    return ad.to_world(x, np.array([body, start, *_walk(hull, s1, s2), out_to, stand]))


def onto_hull(hull, p) -> tuple[float, np.ndarray]:
    """The arc length and point of the grown hull the agent (body frame) goes to first: the
    nearest one when it is outside the hull (the segment to it stays outside), else straight
    out along the outward normal of the nearest hull edge."""
    from ..dynamics.geometry import _contains

    s, q = _project(hull, p)
    if _contains(hull, np.asarray(p, float)):
        d = q - p
        n = d / max(np.linalg.norm(d), 1e-12)
        q = _exit_point(hull, p, n)
        s, q = _project(hull, q)
    return s, q


def to_body(x, p) -> np.ndarray:
    c, s = math.cos(x[2]), math.sin(x[2])
    d = np.asarray(p, float) - x[:2]
    return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])


def point_at(path: np.ndarray, s: float) -> np.ndarray:
    seg = np.hypot(*np.diff(path, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    k = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1))
    f = 0.0 if seg[k] <= 0 else (s - cum[k]) / seg[k]
    return path[k] + min(max(f, 0.0), 1.0) * (path[k + 1] - path[k])


class Finisher:
    """Nudges the block onto the goal (the module's doc).  ``step(x, agent)`` gives the agent's
    end point for this env step and the direction it must not overshoot along (as the
    controller's ``_agent_end``); ``gave_up`` says the errors are not a nudge's to finish (plan
    a route again); ``nudges`` lists the faces pushed (from 1) and the axis, ``stage`` what it
    does now."""

    def __init__(self, shape, hull, goal, clearance: float, move_speed: float, h: float = ad.STEP_S):
        self.shape, self.hull, self.goal = shape, hull, np.asarray(goal, float)
        self.clearance, self.move_speed, self.h = clearance, move_speed, h
        self.contacts = nudge_contacts(shape)
        self.nudges: list = []
        self.gave_up = False
        self.done = False
        self.stage = "choose"
        self._target = None  # (axis key, face, p_y, point, inward normal body)
        self._path = None
        self._s = 0.0
        self._t = 0

    @staticmethod
    def eligible(x, goal) -> bool:
        e, eth = goal_error(x, goal)
        return float(np.linalg.norm(e)) <= FINISH_RADIUS_M and abs(math.degrees(eth)) <= FINISH_ANGLE_DEG

    def _needed(self, x) -> list:
        e, _ = goal_error(x, self.goal)
        need = []
        for axis, err in ((0, e[0]), (1, e[1])):
            if abs(err) > FINISH_TOL_M:
                key = ("+" if err < 0 else "-") + "xy"[axis]  # the block must move against its error
                if key in self.contacts:
                    need.append(key)
        return need

    def _choose(self, x, agent) -> None:
        if not self.eligible(x, self.goal) or len(self.nudges) >= MAX_NUDGES:
            self.gave_up = True
            return
        need = self._needed(x)
        if not need:
            self.done = True
            self.stage = "hold"
            return
        self.done = False
        best = None
        for key in need:
            f, p, q = self.contacts[key]
            path = path_to(x, agent, self.hull, q, -f.normal, STANDOFF_M, self.clearance)
            if best is None or path_length(path) < best[0]:
                best = (path_length(path), key, path)
        _, key, path = best
        f, p, q = self.contacts[key]
        self._target = (key, f, p, q, f.normal)
        self.nudges.append((f.index + 1, key))
        self._path, self._s, self.stage, self._t = path, 0.0, "move", 0

    def step(self, x, agent):
        """(end m world, no-overshoot direction or None) for this step."""
        if self.stage in ("choose", "hold"):
            if self.stage == "hold" and self._needed(x):
                self.stage = "choose"
            if self.stage == "choose":
                self._choose(x, agent)
            if self.gave_up or self.stage == "hold":
                return agent, None
        key, f, p, q, n_in = self._target
        c, s = math.cos(x[2]), math.sin(x[2])
        n_w = np.array([c * n_in[0] - s * n_in[1], s * n_in[0] + c * n_in[1]])
        if self.stage == "move":
            L = path_length(self._path)
            self._t += 1
            if self._t * self.h > L / self.move_speed + NUDGE_TIMEOUT_S:  # it cannot get there
                self.gave_up = True
                return agent, None
            self._s = min(self._s + self.move_speed * self.h, L)
            if self._s >= L and np.linalg.norm(agent - self._path[-1]) < ARRIVED_M:
                self.stage, self._t = "push", 0
            else:
                end = point_at(self._path, self._s)
                d = end - agent
                return end, (d / np.linalg.norm(d) if np.linalg.norm(d) > 1e-9 else None)
        if self.stage == "push":
            self._t += 1
            e, _ = goal_error(x, self.goal)
            axis = "xy".index(key[1])
            remaining = abs(e[axis]) if (e[axis] < 0) == (key[0] == "+") else 0.0  # still to push along n
            _, gap = ad.contact_coordinates(f, x, agent)
            if remaining > FINISH_TOL_M / 3 and self._t * self.h < NUDGE_TIMEOUT_S:
                # in at NUDGE_SPEED at most, and into the block by no more than the error left (the
                # gap is the agent's distance to the face: < 0 when it has sunk in)
                return agent + min(NUDGE_SPEED * self.h, gap + remaining) * n_w, n_w
            self.stage = "back"
        # back off, then choose the next nudge
        self.stage = "choose"
        return agent - STANDOFF_M * n_w, None
