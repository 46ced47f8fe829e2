"""Independent references for the QP tests: curved nominals and each family's QP built
from scratch from the symbolic model.

Nothing here uses qp.py, model.MODE_CONE_ROWS, model.cone_constraints or
model.linearization: the Jacobians are CasADi's of the SX dynamics (``pscg_dynamics``:
the mode columns F and the motion-cone slopes gamma, both checked against the numpy
limit-surface physics in test_model_physics.py), and the cone rows are the definition
of each mode written in terms of gamma:

* stick: gamma_b v_n <= v_t <= gamma_t v_n (the pusher's velocity inside the motion cone);
* slide up: v_t >= gamma_t v_n + eps;  slide down: v_t <= gamma_b v_n - eps.

The QP follows the formulation documented in qp.py (decision vector, row order, the
exact first step at the measured state, the nominal's offsets), step by step, with
dense numpy matrices.
"""
from __future__ import annotations

import math

import casadi as ca
import numpy as np

from pushslider_cg.dynamics import model
from pushslider_cg.dynamics.params import MPCSettings, SliderParams

MODE_NAMES = ("stick", "slide_up", "slide_down")
_CACHE: dict = {}


def sx_functions() -> dict:
    if "sx" not in _CACHE:
        _CACHE["sx"] = model.functions()
    return _CACHE["sx"]


def _reference_linearization() -> ca.Function:
    """(x, u, s, eps) -> per mode j: A_j, B_j, f_j; and the cone rows of each mode
    r(x, u) <= 0 with their gradients, from pscg_dynamics only."""
    if "lin" in _CACHE:
        return _CACHE["lin"]
    dyn = sx_functions()["pscg_dynamics"]
    x, u, s, eps = ca.SX.sym("x", 4), ca.SX.sym("u", 2), ca.SX.sym("s", 3), ca.SX.sym("eps")
    F, gamma = dyn(x, u, s)
    v_n, v_t = u[0], u[1]
    g_t, g_b = gamma[0], gamma[1]
    rows = {  # r <= 0
        "stick": ca.vertcat(v_t - g_t * v_n, g_b * v_n - v_t),
        "slide_up": ca.vertcat(g_t * v_n + eps - v_t),
        "slide_down": ca.vertcat(v_t - (g_b * v_n - eps)),
    }
    outs = []
    for j, m in enumerate(MODE_NAMES):
        f = F[:, j]
        outs += [ca.jacobian(f, x), ca.jacobian(f, u), f, rows[m], ca.jacobian(rows[m], x), ca.jacobian(rows[m], u)]
    _CACHE["lin"] = ca.Function("reference_linearization", [x, u, s, eps], outs)
    return _CACHE["lin"]


def linearize(x, u, s, eps) -> dict:
    """{mode: (A, B, f, r, dr/dx, dr/du)} at (x, u) as numpy arrays."""
    out = [np.array(v) for v in _reference_linearization()(x, u, s, eps)]
    return {m: (out[6 * j], out[6 * j + 1], out[6 * j + 2].ravel(), out[6 * j + 3].ravel(), out[6 * j + 4],
                out[6 * j + 5]) for j, m in enumerate(MODE_NAMES)}


def curved_nominal(rng, N: int, h: float, slider: SliderParams | None = None, sliding: bool = True,
                   turn: float | None = None):
    """A dynamically consistent nominal (Euler steps of the hybrid SX dynamics) with varying
    inputs: p_y* starting off the centre, the slider turning (sticking pushes off the
    face normal), and, with ``sliding``, segments where the pusher slides along the face
    (p_y* moving).  Returns (Xs (4, N+1), Us (2, N), plant modes)."""
    s = (slider or SliderParams()).vector()
    hyb, dyn = sx_functions()["pscg_hybrid"], sx_functions()["pscg_dynamics"]
    x = np.array([rng.uniform(-0.1, 0.3), rng.uniform(-0.1, 0.1), rng.uniform(-math.pi, math.pi),
                  rng.choice([-1, 1]) * rng.uniform(0.003, 0.012)])
    Xs, Us, modes = np.zeros((4, N + 1)), np.zeros((2, N)), []
    Xs[:, 0] = x
    k = np.arange(N)
    v_n = 0.05 + 0.015 * np.sin(rng.uniform(1, 4) * 2 * np.pi * k / N + rng.uniform(0, 2 * np.pi))
    # off the face normal on the side that turns the slider fastest for this contact
    frac = 0.5 + (turn if turn is not None else 0.35 * np.sign(x[3])) + 0.1 * np.sin(
        rng.uniform(1, 3) * 2 * np.pi * k / N)
    slide_at = set()
    if sliding:
        a = int(rng.integers(2, max(3, N // 2)))
        slide_at = set(range(a, min(N, a + max(3, N // 4))))
    for n in range(N):
        _, gamma = dyn(x, [v_n[n], 0.0], s)
        g_t, g_b = float(gamma[0]), float(gamma[1])
        if n in slide_at:  # slide towards the centre of the face, 3 cm/s beyond the cone
            v_t = g_t * v_n[n] + 0.03 if x[3] < 0 else g_b * v_n[n] - 0.03
        else:
            v_t = v_n[n] * (g_b + (g_t - g_b) * np.clip(frac[n], 0.05, 0.95))
        u = np.array([v_n[n], v_t])
        xdot, code = hyb(x, u, s)
        modes.append(model.MODE_CODES[int(code)])
        x = x + h * np.array(xdot).ravel()
        Xs[:, n + 1], Us[:, n] = x, u
    return Xs, Us, modes


def _push_error_jacobian_u(x, D) -> np.ndarray:
    """d/du of R(theta) D [v_n, v_t, v_n p_y] (4 x 2; the error is linear in u): numpy, not the model's."""
    th, py = x[2], x[3]
    Rot = np.array([[np.cos(th), -np.sin(th), 0.0], [np.sin(th), np.cos(th), 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])
    return Rot @ np.asarray(D, float) @ np.array([[1.0, 0.0], [0.0, 1.0], [py, 0.0]])


def _central_difference(fun, x, step=1e-6) -> np.ndarray:
    """d fun / d x by central differences (columns per x's entries)."""
    x = np.asarray(x, float)
    cols = []
    for k in range(x.size):
        e = np.zeros(x.size)
        e[k] = step
        cols.append((fun(x + e) - fun(x - e)) / (2 * step))
    return np.array(cols).T


def family_qp(schedule, x0, Xs, Us, settings: MPCSettings, slider: SliderParams | None = None, disturbance=None):
    """(P, A, l, u) of one schedule's QP, dense, in qp.py's documented variable and row order.

    Step 0 is linearised at the measured state, steps n >= 1 at the nominal with the measured
    contact offset carried along (p_y* + x0[3] - Xs[3, 0]); ``disturbance`` D (3 x 3, the model's
    error per push) adds R(theta) D [v_n, v_t, v_n p_y] to every mode's rate."""
    s = (slider or SliderParams()).vector()
    N, h, eps = settings.N, settings.h, settings.epsilon
    nz = 6 * N

    def ix(n):  # x_bar_n, n = 1..N
        return slice(4 * (n - 1), 4 * n)

    def iu(n):  # u_bar_n, n = 0..N-1
        return slice(4 * N + 2 * n, 4 * N + 2 * n + 2)

    dyn, cone, bounds = [], [], []
    xbar0 = np.asarray(x0, float) - Xs[:, 0]
    for n, mode in enumerate(schedule):
        mode = mode if isinstance(mode, str) else MODE_NAMES[mode]
        delta = np.zeros(4)  # the linearisation point minus the nominal
        if n >= 1:
            delta[3] = x0[3] - Xs[3, 0]
        at = x0 if n == 0 else Xs[:, n] + delta  # step 0 at the measured state
        A, B, f, r, Ex, Du = linearize(at, Us[:, n], s, eps)[mode]
        if disturbance is not None:  # + R(theta) D [v_n, v_t, v_n p_y] at the point, linear in u
            G = _push_error_jacobian_u(at, disturbance)
            f = f + G @ Us[:, n]
            B = B + G
            A = A + _central_difference(lambda x: _push_error_jacobian_u(x, disturbance) @ Us[:, n], at)
        f, r = f - A @ delta, r - Ex @ delta  # about the nominal: f(at) + A (x_bar - delta)
        rows = np.zeros((4, nz))
        rows[:, ix(n + 1)] = np.eye(4)
        rows[:, iu(n)] = -h * B
        rhs = h * f - (Xs[:, n + 1] - Xs[:, n])
        if n == 0:
            rhs = rhs + xbar0
        else:
            rows[:, ix(n)] = -(np.eye(4) + h * A)
        dyn += [(rows[i], rhs[i], rhs[i]) for i in range(4)]
        for i in range(r.size):  # r + Ex x_bar + Du u_bar <= 0
            row = np.zeros(nz)
            row[iu(n)] = Du[i]
            if n >= 1:
                row[ix(n)] = Ex[i]
            cone.append((row, -np.inf, -r[i]))
    for n in range(N):
        for k in range(2):
            row = np.zeros(nz)
            row[iu(n).start + k] = 1.0
            bounds.append((row, settings.u_lower[k] - Us[k, n], settings.u_upper[k] - Us[k, n]))
    for n in range(1, N + 1):
        row = np.zeros(nz)
        row[ix(n).start + 3] = 1.0
        bounds.append((row, -settings.p_y_max - Xs[3, n], settings.p_y_max - Xs[3, n]))
    allrows = dyn + cone + bounds
    A = np.array([r[0] for r in allrows])
    lo = np.array([r[1] for r in allrows])
    up = np.array([r[2] for r in allrows])
    w = np.concatenate([np.tile(settings.Q, N - 1), np.add(settings.Q, settings.Q_N), np.tile(settings.R, N)])
    return np.diag(2.0 * w), A, lo, up


def solve_qp(P, A, lo, up):
    """min 1/2 z'Pz s.t. lo <= Az <= up with Clarabel directly (no project code): (z, J) or None."""
    import clarabel
    import scipy.sparse as sp

    eq = lo == up
    fin_u, fin_l = ~eq & np.isfinite(up), ~eq & np.isfinite(lo)
    G = np.vstack([A[eq], A[fin_u], -A[fin_l]])
    b = np.concatenate([up[eq], up[fin_u], -lo[fin_l]])
    cones = [clarabel.ZeroConeT(int(eq.sum())), clarabel.NonnegativeConeT(int(fin_u.sum() + fin_l.sum()))]
    st = clarabel.DefaultSettings()
    st.verbose = False
    sol = clarabel.DefaultSolver(sp.csc_matrix(np.triu(P)), np.zeros(P.shape[0]), sp.csc_matrix(G), b, cones,
                                 st).solve()
    if str(sol.status) != "Solved":
        return None
    z = np.array(sol.x)
    return z, float(0.5 * z @ P @ z)


def stick_rk4(x, u, h, n=20):
    """RK4 of the compiled sticking dynamics, all steps at once: x (4, K) -> (4, K) after h,
    under inputs u (2, K) held over h (the check of every planned nominal)."""
    from pushslider_cg.dynamics import native
    from pushslider_cg.dynamics.params import SliderParams

    K = x.shape[1]
    f = native.load().fn["pscg_dynamics"].map(K)
    s = np.tile(SliderParams().vector()[:, None], (1, K))
    g = lambda x: np.asarray(f(x, u, s)[0])[:, 0::3]  # noqa: E731 - column 0 of each F: sticking
    dt = h / n
    for _ in range(n):
        k1 = g(x)
        k2 = g(x + dt / 2 * k1)
        k3 = g(x + dt / 2 * k2)
        k4 = g(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x
