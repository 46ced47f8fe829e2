"""gym-pusht's world in the project's units and frames, and the agent's PD servo.

Everything here is read off gym-pusht 0.1.8's source (``gym_pusht/envs/pusht.py``) and checked by
experiment in the env (tests/test_pusht.py; docs/pusht.md says how each was checked):

* Units and frames.  The env works in pixels in pymunk's frame: x right, y "up" in the
  physics (the rendering draws y downwards, a mirror image, which no control law sees), angles
  counter-clockwise from +x towards +y.  We use the same axes with 1 px = 1 mm (``PX``), so a
  rotation sign, a cross product and the model's turn direction are the env's.
* The block.  ``add_tee``: two boxes of unit 30 px, a 120 x 30 bar (body y in [0, 30]) and a
  30 x 90 stem (y in [30, 120]): the project's ``shape = "T"`` with ``scale = 0.03`` m, whose
  frame is the env's turned by 180 deg (our heading = the env's angle + pi).  Mass 1, moment
  1500 + 1500 = 3000 px^2 about its centre of gravity (``moment_for_poly`` of the bar about
  the body origin, added twice), which the env puts at the mean of the two boxes' centres,
  (0, 45) px: not the area centroid (0, 40.7).  The observation's block position is the body
  origin (the middle of the bar's outer edge), not that centre.
* Quasi-static, frictionless.  ``space.damping = 0`` multiplies every body's velocity by 0^dt = 0
  each sub-step: the block moves only while it is pushed, with the twist of the impulse that
  stops the pusher entering it, M^-1 J^T n: the ellipsoidal limit surface of c = sqrt(I / m)
  = 54.77 px about the centre of gravity (55.2 px as pymunk's solver turns it: ``C_PX``).
  ``friction = 1`` is set on the bodies, which pymunk ignores (friction is a shape's), so every shape keeps pymunk's default friction 0: the
  pusher-block contact is frictionless (mu_p = 0) and so is the block on the walls.
* The agent: a kinematic disc of radius 15 px, servoed each 0.01 s sub-step (10 per action)
  by a = k_p (target - x) - k_v v, k_p = 100, k_v = 20 (``AgentServo``); being kinematic it
  passes through the walls, which stop only the block.
* Walls: four segments of radius 2 along x, y = 5 and 506 px: the block stays in [7, 504]^2 px.
* Goal: the block's body origin at (256, 256) px, angle pi / 4; success: the block covers more
  than 95 % of the goal's area (``coverage``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..dynamics.geometry import make_shape
from ..dynamics.params import SliderParams

PX = 1e-3  # metres per pixel: 1 px = 1 mm, so the T's 120 px bar is a 12 cm slider
SCALE_PX = 30.0  # add_tee's unit
COG_PX = 45.0  # the centre of gravity, px from the body origin along the env's body +y (into the stem)
MASS = 1.0
MOMENT_PX2 = 3000.0  # about the centre of gravity
C_SOURCE_PX = math.sqrt(MOMENT_PX2 / MASS)  # the limit surface's c = sqrt(I / m) = 54.77 px, from the source
# The c the block turns with in the env: pymunk's contact solver (sequential impulses with a
# penetration bias) turns it ~1.5 % less per push than the mass matrix says; one-sub-step pushes
# on the bar at offsets 20 and 40 px measure c^2 = 3038-3053 px^2 (tests/test_pusht.py).  With
# the source's 54.77 every turn of the route ended 2-3 mm off (the same offset on every seed),
# outside the 95 % coverage; with this c, 99 of the 100 first seeds succeed (docs/pusht.md).
C_PX = math.sqrt(3045.0)
AGENT_RADIUS_PX = 15.0
WALL_INNER_PX = (7.0, 504.0)  # the walls' inner faces (segments at 5 and 506, radius 2)
GOAL_POSE = (256.0, 256.0, math.pi / 4)  # the env's goal: body origin (px) and angle
SUCCESS_COVERAGE = 0.95
K_P, K_V, DT, SUBSTEPS = 100.0, 20.0, 0.01, 10  # the agent's PD servo, per env step
STEP_S = DT * SUBSTEPS  # one env step (one action): 0.1 s
ACTION_RANGE_PX = (0.0, 512.0)
# The frictionless contact: the model's motion cone collapses to the normal force's line
# (model.py is exact at mu_p = 0; docs/pusht.md).
MU_P = 0.0


def t_shape(pusher_radius_m: float = AGENT_RADIUS_PX * PX):
    """The project's T at the env's size, its origin at the env's centre of gravity: in
    ``t_vertices``' frame (the env's turned by 180 deg) that centre is (0, -45) px."""
    return make_shape("T", scale=SCALE_PX * PX, pusher_radius=pusher_radius_m, centre=(0.0, -COG_PX * PX))


def slider_params() -> SliderParams:
    """The T as SliderParams: the limit surface's c (not the uniform-pressure one) and mu_p = 0.
    (mu_g, m, g only scale the forces, which a quasi-static frictionless motion never uses.)"""
    return SliderParams(mu_p=MU_P, c=C_PX * PX, shape="T", scale=SCALE_PX * PX)


# ---------------------------------------------------------------------------
# Frames: the env's observation <-> the project's state
def _rot(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


def block_state(obs) -> np.ndarray:
    """[x m, y m, theta rad] of the block's centre of gravity and our heading, from the env's
    observation [agent_x, agent_y, block_x, block_y, block_angle] (px, rad)."""
    obs = np.asarray(obs, float)
    origin, angle = obs[2:4], float(obs[4])
    cog = origin + _rot(angle) @ np.array([0.0, COG_PX])
    return np.array([cog[0] * PX, cog[1] * PX, math.remainder(angle + math.pi, 2 * math.pi)])


def env_pose(state) -> np.ndarray:
    """The inverse of ``block_state``: the env's [origin x px, origin y px, angle rad]."""
    angle = float(state[2]) - math.pi
    origin = np.asarray(state[:2], float) / PX - _rot(angle) @ np.array([0.0, COG_PX])
    return np.array([origin[0], origin[1], angle % (2 * math.pi)])


def agent_position(obs) -> np.ndarray:
    """The agent's centre, m."""
    return np.asarray(obs, float)[0:2] * PX


def goal_state() -> np.ndarray:
    """The env's goal as our [x m, y m, theta rad]."""
    return block_state([0.0, 0.0, *GOAL_POSE])


def contact_coordinates(face, state, agent_m) -> tuple[float, float]:
    """(p_y m, gap m) of the agent on ``face`` (a geometry.Face) of the block at ``state``: its
    centre's coordinate along the face from the foot of the perpendicular from the centre of
    gravity, and the distance between its rim and the face's line (negative: pressed in)."""
    R = _rot(float(state[2]) + face.psi)  # the face frame: x along the inward normal
    local = R.T @ (np.asarray(agent_m, float) - np.asarray(state[:2], float))
    return float(local[1]), float(-face.distance - local[0] - AGENT_RADIUS_PX * PX)


def to_world(state, body_points) -> np.ndarray:
    """Body-frame points (n, 2), m, of the block at ``state``, in the world."""
    return np.asarray(body_points, float) @ _rot(float(state[2])).T + np.asarray(state[:2], float)


def coverage(state_a, state_b, shape) -> float:
    """The fraction of the block at ``state_b`` covered by the block at ``state_a`` (the env's
    success measure with a = the block, b = the goal), by polygon clipping (shapely, which
    gym-pusht brings)."""
    import shapely.geometry as sg

    A, B = (sg.Polygon(to_world(s, shape.vertices)) for s in (state_a, state_b))
    return float(A.intersection(B).area / B.area)


# ---------------------------------------------------------------------------
# The env's rendering: ``_draw`` paints the 512 x 512 px world on a pygame surface at pixel
# (round(x), round(y)) (gym_pusht's ``to_pygame`` with ``positive_y_is_up = False``: no flip, so
# the picture is pymunk's frame seen with y downwards, a mirror image), and ``_get_img`` resizes
# it with cv2 (linear, pixel centres aligned) to the render size, 680 x 680 by default.
RENDER_WORLD_PX = 512


def render_pixels(points_m, width: int = 680, height: int = 680) -> np.ndarray:
    """World points (n, 2), m, as (column, row) pixel coordinates, floats, of the env's render of
    ``width`` x ``height``: the world's px at the surface's pixel centres, then cv2.resize's
    mapping of pixel centres ((p + 0.5) * scale - 0.5)."""
    P = np.atleast_2d(np.asarray(points_m, float)) / PX
    scale = np.array([width, height], float) / RENDER_WORLD_PX
    return (P + 0.5) * scale - 0.5


# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class ServoResponse:
    """One env step of the PD servo, per axis: x_end = ax x0 + bx v0 + cx target, v_end alike."""

    ax: float
    bx: float
    cx: float
    av: float
    bv: float
    cv: float


def _substep(k_p: float, k_v: float, dt: float) -> np.ndarray:
    """One sub-step on (x, v, target): the velocity update, then the position update with the new v."""
    velocity_update = np.array([[1.0, 0.0, 0.0], [-dt * k_p, 1.0 - dt * k_v, dt * k_p], [0.0, 0.0, 1.0]])
    position_update = np.array([[1.0, dt, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    return position_update @ velocity_update


def servo_response(k_p: float = K_P, k_v: float = K_V, dt: float = DT, substeps: int = SUBSTEPS) -> ServoResponse:
    """The env's sub-steps exactly (semi-implicit Euler: v += dt (k_p (target - x) - k_v v), then
    x += dt v, as ``PushTEnv.step`` and pymunk's kinematic body do), composed over an env step."""
    M = np.linalg.matrix_power(_substep(k_p, k_v, dt), substeps)
    return ServoResponse(M[0, 0], M[0, 1], M[0, 2], M[1, 0], M[1, 1], M[1, 2])


def servo_substeps(k_p: float = K_P, k_v: float = K_V, dt: float = DT, substeps: int = SUBSTEPS) -> np.ndarray:
    """(substeps, 3): the agent's position after each sub-step of an env step, per axis,
    x_k = P[k] . (x0, v0, target); the last row is ``servo_response``'s (ax, bx, cx)."""
    S, M, rows = _substep(k_p, k_v, dt), np.eye(3), []
    for _ in range(substeps):
        M = S @ M
        rows.append(M[0].copy())
    return np.array(rows)


class AgentServo:
    """The agent's velocity, which the observation leaves out, kept by running the servo's exact
    model on the actions sent; ``action_to_reach`` inverts it: the target that puts the agent at
    a given point at the end of the next env step (its velocity then dies out within the step
    after: the coefficient of v0 in v_end is -0.007)."""

    def __init__(self, response: ServoResponse | None = None):
        self.r = response or servo_response()
        self.sub = servo_substeps()
        self.position: np.ndarray | None = None  # px
        self.velocity = np.zeros(2)  # px/s

    def observe(self, agent_px) -> None:
        """The measured position; a jump the model did not predict (a reset, a user's own
        action) restarts the velocity at 0, as the env's reset leaves it."""
        agent_px = np.asarray(agent_px, float)
        if self.position is None or np.linalg.norm(agent_px - self.position) > 0.5:
            self.velocity = np.zeros(2)
        self.position = agent_px

    def action_to_reach(self, end_px, no_overshoot=None) -> np.ndarray:
        """The action (target, px) after which the agent is at ``end_px``; its predicted velocity
        and position are kept for the next ``observe``.

        ``no_overshoot`` (a unit vector): along it, the agent goes no further than ``end_px``
        within the step either.  The servo stops from speed in about a step, so an agent sent to
        a point it arrives at fast runs past it and back (0.7 mm from 50 mm/s); against the block
        that excursion is a push, which the quasi-static block keeps: the block goes where the
        agent's furthest point took it.  Along the direction, the target is then the largest whose
        sub-step positions all stay at or short of the point (each is linear and increasing in
        the target, so it is the least of their solutions); the agent ends short of the point,
        and the next step carries on from there."""
        r, x0, v0 = self.r, self.position, self.velocity
        end_px = np.asarray(end_px, float)
        target = (end_px - r.ax * x0 - r.bx * v0) / r.cx
        if no_overshoot is not None:
            n = np.asarray(no_overshoot, float)
            D, xn, vn = float(n @ end_px), float(n @ x0), float(n @ v0)
            if D > xn:  # the agent advances along n (a retreat is left to the end rule)
                P = self.sub
                t_peak = float(np.min((D - P[:, 0] * xn - P[:, 1] * vn) / P[:, 2]))
                # but it brakes no harder than to end the step where it began: stopping from speed
                # in the first sub-steps takes a target tens of px behind, and the agent flies back
                t_floor = (xn - r.ax * xn - r.bx * vn) / r.cx
                excess = float(n @ target) - max(t_peak, t_floor)
                if excess > 0.0:
                    target = target - excess * n
        target = np.clip(target, *ACTION_RANGE_PX)  # the env's action space
        self.velocity = r.av * x0 + r.bv * v0 + r.cv * target
        self.position = r.ax * x0 + r.bx * v0 + r.cx * target
        return target.astype(np.float32)
