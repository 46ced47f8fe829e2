"""The pusher-slider equations, written once, symbolically (CasADi SX).

Everything else in the package derives from this module: the generated C
(``codegen.py``), the plant simulator (through the compiled functions) and the
QP data of the controllers.  Conventions (derivation and the paper's typos: docs/model.md):

* state ``x = [x, y, theta, p_y]``: slider centre and orientation in the world
  frame, and the contact point's tangential coordinate on the pushed face;
* input ``u = [v_n, v_t]``: the pusher's absolute velocity resolved in the body
  frame; the pusher touches the face ``p_x = -a/2`` and ``v_n > 0`` pushes;
* slider vector ``s = [c, mu_p, a]`` with ``c = m_max / f_max``.

The equations are derived here from the ellipsoidal limit surface rather than
copied from the paper's printed closed forms (which carry typos): the twist of
the slider is ``V = L G f`` for a contact force ``f = [f_n, f_t]`` with
``L = diag(1, 1, 1/c^2)`` (the limit-surface metric up to a positive scale) and
``G`` the map from contact force to body wrench.  The contact point moves with
``v_c = G^T V``.
"""
from __future__ import annotations

import casadi as ca

NX = 4
NU = 2
NS = 3  # slider vector [c, mu_p, a]
MODES = ("stick", "slide_up", "slide_down")
NMODES = len(MODES)
# Motion-cone inequality rows h(x, u) <= 0, in this order; which rows each mode uses.
CONE_ROWS = ("stick_upper", "stick_lower", "slide_up", "slide_down")
NCONE = len(CONE_ROWS)
MODE_CONE_ROWS = {"stick": (0, 1), "slide_up": (2,), "slide_down": (3,)}
# Codes returned by the hybrid dynamics.
MODE_CODES = {0: "separate", 1: "stick", 2: "slide_up", 3: "slide_down"}


def _unpack_slider(s):
    c, mu_p, a = s[0], s[1], s[2]
    return c, mu_p, -a / 2  # the pushed face is at p_x = -a/2


def _wrench_map(p_x, p_y):
    """G: contact force [f_n, f_t] at (p_x, p_y) -> body wrench [f_x, f_y, m]."""
    return ca.vertcat(ca.horzcat(1, 0), ca.horzcat(0, 1), ca.horzcat(-p_y, p_x))


def _limit_surface_metric(c):
    return ca.diag(ca.vertcat(1, 1, 1 / c**2))


def body_twist_from_contact_velocity(x, v_c, s):
    """Body twist [v_x, v_y, omega] of a slider whose contact point moves with v_c.

    Quasi-static, ellipsoidal limit surface: V = L G f and v_c = G^T V, so
    f = (G^T L G)^-1 v_c and V = L G (G^T L G)^-1 v_c.
    """
    c, _, p_x = _unpack_slider(s)
    G = _wrench_map(p_x, x[3])
    L = _limit_surface_metric(c)
    return L @ G @ ca.solve(G.T @ L @ G, v_c)


def motion_cone(x, s):
    """(gamma_t, gamma_b): the motion-cone edges are the contact velocities (1, gamma) in F_b.

    Each edge is the contact-point velocity produced by a force on an edge of the
    friction cone, f = [1, +mu_p] (upper) or [1, -mu_p] (lower).
    """
    c, mu_p, p_x = _unpack_slider(s)
    G = _wrench_map(p_x, x[3])
    M = G.T @ _limit_surface_metric(c) @ G  # contact compliance: v_c = M f
    v_top = M @ ca.vertcat(1, mu_p)
    v_bot = M @ ca.vertcat(1, -mu_p)
    return v_top[1] / v_top[0], v_bot[1] / v_bot[0]


def _rotation(theta):
    return ca.vertcat(ca.horzcat(ca.cos(theta), -ca.sin(theta)), ca.horzcat(ca.sin(theta), ca.cos(theta)))


def _state_derivative(x, v_c, p_y_dot, s):
    V = body_twist_from_contact_velocity(x, v_c, s)
    return ca.vertcat(_rotation(x[2]) @ V[0:2], V[2], p_y_dot)


def mode_dynamics(x, u, s):
    """[f_stick, f_slide_up, f_slide_down]: x_dot under each contact mode.

    Sticking: the contact point moves with the pusher, v_c = u, p_y' = 0.
    Sliding: the contact point moves along a motion-cone edge with the pusher's
    normal velocity, v_c = v_n (1, gamma), and the pusher slips along the face,
    p_y' = v_t - gamma v_n.
    """
    v_n, v_t = u[0], u[1]
    gamma_t, gamma_b = motion_cone(x, s)
    stick = _state_derivative(x, u, 0, s)
    up = _state_derivative(x, ca.vertcat(v_n, gamma_t * v_n), v_t - gamma_t * v_n, s)
    down = _state_derivative(x, ca.vertcat(v_n, gamma_b * v_n), v_t - gamma_b * v_n, s)
    return [stick, up, down]


def cone_constraints(x, u, s, eps):
    """h(x, u) <= 0 rows, in CONE_ROWS order.

    Sticking: gamma_b v_n <= v_t <= gamma_t v_n.  Sliding up: v_t >= gamma_t v_n + eps.
    Sliding down: v_t <= gamma_b v_n - eps.  (eps makes the strict inequalities closed.)
    """
    v_n, v_t = u[0], u[1]
    gamma_t, gamma_b = motion_cone(x, s)
    return ca.vertcat(
        v_t - gamma_t * v_n,
        gamma_b * v_n - v_t,
        gamma_t * v_n - v_t + eps,
        v_t - gamma_b * v_n + eps,
    )


def hybrid_dynamics(x, u, s):
    """(x_dot, mode code) of the true hybrid system, the mode decided by the motion cone.

    Codes: 0 separate (v_n <= 0: the slider stays still, the pusher moves along
    the face line), 1 stick, 2 slide up, 3 slide down.
    """
    v_n, v_t = u[0], u[1]
    gamma_t, gamma_b = motion_cone(x, s)
    stick, up, down = mode_dynamics(x, u, s)
    separate = ca.vertcat(0, 0, 0, v_t)
    is_sep = v_n <= 0
    is_up = v_t > gamma_t * v_n
    is_down = v_t < gamma_b * v_n
    xdot = ca.if_else(is_sep, separate, ca.if_else(is_up, up, ca.if_else(is_down, down, stick)))
    code = ca.if_else(is_sep, 0, ca.if_else(is_up, 2, ca.if_else(is_down, 3, 1)))
    return xdot, code


def push_error(x, u, d):
    """The model's error per push in the world, R(theta) D [v_n, v_t, v_n p_y] (p_y's row 0).

    D (3 x 3; ``d`` its 9 entries column-major), rows along the push, across it and the turn in
    the slider's frame: what the model lacks and an observer estimates (offset-free MPC,
    ``mpc/disturbance.py``).  Linear in the push, as a quasi-static motion's error must be (a
    slider at rest does not drift), and in the contact point's offset.
    """
    D = ca.reshape(d, 3, 3)
    e = D @ ca.vertcat(u[0], u[1], u[0] * x[3])
    return ca.vertcat(_rotation(x[2]) @ e[0:2], e[2], 0)


# ---------------------------------------------------------------------------
# The functions that are generated as C.  Names carry the exported prefix.
PREFIX = "pscg_"


def _symbols():
    return ca.SX.sym("x", NX), ca.SX.sym("u", NU), ca.SX.sym("s", NS), ca.SX.sym("eps")


def linearization(x, u, s, eps):
    """Per-step linearisation data about (x, u), for all modes at once.

    A = [A_1 A_2 A_3] (4 x 12), B = [B_1 B_2 B_3] (4 x 6) exact Jacobians of f_j;
    F = [f_1 f_2 f_3] (4 x 3) the mode derivatives at (x, u);
    E (4 x 4), D (4 x 2), G (4 x 1): the linearised cone rows E dx + D du <= G,
    with E = dh/dx, D = dh/du and G = -h(x, u).
    """
    fs = mode_dynamics(x, u, s)
    h = cone_constraints(x, u, s, eps)
    A = ca.horzcat(*[ca.jacobian(f, x) for f in fs])
    B = ca.horzcat(*[ca.jacobian(f, u) for f in fs])
    F = ca.horzcat(*fs)
    return A, B, F, ca.jacobian(h, x), ca.jacobian(h, u), -h


def functions() -> dict[str, ca.Function]:
    """The model as CasADi Functions, keyed by exported C name (all SX, all dense)."""
    x, u, s, eps = _symbols()
    d = ca.SX.sym("D", 9)
    g = push_error(x, u, d)
    gamma_t, gamma_b = motion_cone(x, s)
    fs = mode_dynamics(x, u, s)
    xdot, code = hybrid_dynamics(x, u, s)
    lin = linearization(x, u, s, eps)
    fun = {
        "dynamics": ca.Function(
            PREFIX + "dynamics", [x, u, s], [ca.horzcat(*fs), ca.vertcat(gamma_t, gamma_b)],
            ["x", "u", "slider"], ["F", "gamma"]),
        "hybrid": ca.Function(
            PREFIX + "hybrid", [x, u, s], [xdot, code], ["x", "u", "slider"], ["xdot", "mode"]),
        "linearize": ca.Function(
            PREFIX + "linearize", [x, u, s, eps], list(lin),
            ["x", "u", "slider", "eps"], ["A", "B", "F", "E", "D", "G"]),
        "push_error": ca.Function(
            PREFIX + "push_error", [x, u, d], [g, ca.jacobian(g, x), ca.jacobian(g, u)],
            ["x", "u", "D"], ["g", "A", "B"]),
    }
    return {PREFIX + k: _densify(f) for k, f in fun.items()}


def _densify(f: ca.Function) -> ca.Function:
    """Same function with dense inputs/outputs, so every buffer has a fixed layout."""
    ins = [ca.SX.sym(f.name_in(i), f.size_in(i)) for i in range(f.n_in())]
    outs = [ca.densify(o) for o in f.call(ins)]
    return ca.Function(f.name(), ins, outs, f.name_in(), f.name_out())
