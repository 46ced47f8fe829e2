"""A track's nominal with the contact anywhere on the face: off its centre, sticking, and sliding
along the face while the slider moves (the track scenario's ``contact = "free"``).

The centred nominal (``references.feasible_plan`` with ``contact = "centre"``) ties the slider's
turning to the motion cone at p_y = 0: a centre radius of 9.2 cm at least for the paper's slider,
about 19 cm when c is 50 mm (MuJoCo's box on its corners), so tighter curves are cut.  Off the
centre the cone tilts and the slider turns tighter towards one side.  Here the contact offset p_y
is a state of the trajectory optimisation, and it changes only as the model lets it: by sliding.
While the contact slides up the contact point moves along the motion cone's upper edge,
v_c = v_n (1, gamma_t(p_y)), and the pusher slips along the face at p_y' = v_t - gamma_t v_n
(``model.mode_dynamics``); down likewise with gamma_b.

The optimisation's inputs per period are v_n, w (the contact point's tangential velocity, inside
the cone) and the slip rates s_up, s_down >= 0; the pusher's tangential velocity is
v_t = w + s_up - s_down.  A slip needs w on its cone edge: s_up (gamma_t v_n - w) = 0 and
s_down (w - gamma_b v_n) = 0, both factors >= 0, imposed as an exact penalty.  J (the body twist
per contact velocity) and the cone are taken at the period's mid offset, which makes a period's
motion second order in the slip.  The nominal the controller is given is not the optimisation's
states: it is the compiled hybrid model (``pscg_hybrid``, the plant's own equations) integrated
with the pusher's inputs, so it satisfies the model step by step whatever the optimisation's
residuals, and its distance from the reference is what the run reports.

Solved twice (``references._keep_off_the_edges``).  The first solve finds the smallest offset that
makes each turn, so its sticking periods ride the cone's edge, where a real contact creeps or slides.
The second starts from it, keeps its contact modes (its sticking periods' slips bounded to 0) and
penalises each sticking period's intrusion into the band (1 - k) / 2 of the cone's width inside
either edge (``edge_rows``; k = turn_fraction, 0.6 by default for a free contact: at p_y = 0 the
centred nominal's margin at that k), so the offset grows where the path allows.
"""
from __future__ import annotations

import numpy as np

CONTACTS = ("centre", "free")
P_Y_USE = 0.9  # |p_y| of the nominal within this fraction of mpc.p_y_max, the controller's bound: room for its feedback
# The penalty per (m/s)^2 of slip times gap, in the cost's mm^2.  Measured on the lemniscate (size 0.3 m):
# 1e3 gives the hybrid model's rollout within 0.12 mm of the reference in 60 IPOPT iterations; 1e2 leaves
# slips off their cone edge (the rollout 0.68 mm off); 1e4-1e6 reach the same 0.11 mm in 3-6 times the iterations.
COMPLEMENTARITY_WEIGHT = 1e3
OFFSET_WEIGHT = 1e-4  # per mm^2 of p_y per period: off the centre only where it buys position (1e-3: 0.28 mm at a bend)
SLIP_WEIGHT = 1e-4  # per (mm/s)^2 of slip per period
# The sticking contact kept off the cone's edges (edge_rows), softly, in a second solve started from
# the first (the margin in the first solve sent the lemniscate to a local optimum 68 mm off): per
# (mm/s)^2 of intrusion per period.  Why: the first solve rides the edge (the smallest offset that
# makes the turn), where a real contact creeps: MuJoCo's box on its corners at p_y = -6 mm slips
# 0.25 / 0.66 / 3.3 mm/s at v_t / v_n = -0.30 / -0.45 / -0.60 (exact limit surface: edge -0.66).
EDGE_WEIGHT = 1e-3


def contact_functions(slider):
    """CasADi Functions of the offset p (1x1): ``J(p)`` (3, 2), the body twist per contact-point
    velocity [v_n, v_t] while sticking at p, and ``cone(p)`` -> (gamma_t, gamma_b), from the model."""
    import casadi as ca

    from ..dynamics import model

    p = ca.SX.sym("p")
    x = ca.vertcat(0, 0, 0, p)
    s = ca.DM(slider.vector())
    J = ca.horzcat(*[model.body_twist_from_contact_velocity(x, ca.DM(e), s) for e in ([1, 0], [0, 1])])
    gamma_t, gamma_b = model.motion_cone(x, s)
    return ca.Function("J", [p], [J]), ca.Function("cone", [p], [gamma_t, gamma_b])


def rows(slider, X, P, U, S, h: float, flow_sx, gaps):
    """The optimisation's dynamics and cone rows for states X (3, K+1), offsets P (1, K+1),
    inputs U = [v_n; w] (2, K) and slips S = [s_up; s_down] (2, K): (g, lbg, ubg, penalty,
    pusher v_t (1, K)).  ``flow_sx(X, V, h)``: the exact flow of constant body twists;
    ``gaps``: ``cone_gaps(slider, P, U)``, shared with ``edge_rows`` (the cone built once)."""
    import casadi as ca

    K = U.shape[1]
    up_gap, down_gap, _ = gaps
    J, _ = contact_functions(slider)
    pm = 0.5 * (P[:, :-1] + P[:, 1:])  # the period's mid offset
    Jk = J.map(K)(pm)  # (3, 2K): period k's J in columns 2k, 2k+1
    vx = Jk[0, 0::2] * U[0, :] + Jk[0, 1::2] * U[1, :]
    vy = Jk[1, 0::2] * U[0, :] + Jk[1, 1::2] * U[1, :]
    om = Jk[2, 0::2] * U[0, :] + Jk[2, 1::2] * U[1, :]
    V = ca.vertcat(vx, vy, om)
    g = [ca.vec(X[:, 1:] - flow_sx(X[:, :-1], V, h)),
         ca.vec(P[:, 1:] - P[:, :-1] - h * (S[0, :] - S[1, :])),
         ca.vec(up_gap), ca.vec(down_gap)]
    lbg = [np.zeros(3 * K), np.zeros(K), np.zeros(K), np.zeros(K)]
    ubg = [np.zeros(3 * K), np.zeros(K), np.full(K, np.inf), np.full(K, np.inf)]
    penalty = COMPLEMENTARITY_WEIGHT * (ca.dot(S[0, :], up_gap) + ca.dot(S[1, :], down_gap))
    penalty += OFFSET_WEIGHT * ca.sumsqr(P / 1e-3) + SLIP_WEIGHT * ca.sumsqr(S / 1e-3)
    v_t = U[1, :] + S[0, :] - S[1, :]
    return g, lbg, ubg, penalty, v_t


def cone_gaps(slider, P, U):
    """w's distances below the cone's upper and above its lower edge (v_n times the slopes'
    gaps, >= 0 inside), at each period's mid offset, and the cone's width there (all (1, K))."""
    K = U.shape[1]
    _, cone = contact_functions(slider)
    gt, gb = cone.map(K)(0.5 * (P[:, :-1] + P[:, 1:]))
    return gt * U[0, :] - U[1, :], U[1, :] - gb * U[0, :], (gt - gb) * U[0, :]


def edge_rows(gaps, E, turn_fraction: float):
    """Soft margin from the cone's edges: E = [e_up; e_down] (2, K) >= 0 the intrusions of w into
    the band (1 - k) / 2 of the cone's width below its upper and above its lower edge (k =
    turn_fraction; at p_y = 0 the band of the centred nominal's k, (1 - k) gamma v_n).  Returns
    (g, lbg, ubg, penalty): the rows gap - band + e >= 0 and EDGE_WEIGHT * sum(e^2) (mm/s).
    ``gaps``: ``cone_gaps``."""
    import casadi as ca

    up_gap, down_gap, width = gaps
    K = up_gap.shape[1]
    band = 0.5 * (1.0 - turn_fraction) * width
    g = [ca.vec(up_gap - band + E[0, :]), ca.vec(down_gap - band + E[1, :])]
    return g, [np.zeros(K), np.zeros(K)], [np.full(K, np.inf)] * 2, EDGE_WEIGHT * ca.sumsqr(E / 1e-3)


def rollout(slider, x0, Us, h: float, substeps: int = 10) -> np.ndarray:
    """States (4, n+1) of the compiled hybrid model (the plant's equations) from x0 under the
    pusher inputs Us (2, n), each held for h: RK4 in ``substeps`` steps per period."""
    from ..dynamics import native

    f = native.load().buffered("pscg_hybrid")
    f.args[2][:] = slider.vector()

    def xdot(x, u):
        f.args[0][:] = x
        f.args[1][:] = u
        f()
        return f.res[0].copy()

    n = Us.shape[1]
    out = np.empty((4, n + 1))
    x = np.array(x0, float)
    out[:, 0] = x
    dt = h / substeps
    for k in range(n):
        u = Us[:, k]
        for _ in range(substeps):
            k1 = xdot(x, u)
            k2 = xdot(x + 0.5 * dt * k1, u)
            k3 = xdot(x + 0.5 * dt * k2, u)
            k4 = xdot(x + dt * k3, u)
            x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        out[:, k + 1] = x
    return out
