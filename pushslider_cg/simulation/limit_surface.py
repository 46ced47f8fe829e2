"""An exact quasi-static limit-surface plant (Goyal, Ruina & Papadopoulos; Lynch & Mason).

The plant in ``plant.py`` uses the ellipsoidal approximation of the limit surface.  This
module computes the slider's motion from the support pressure itself: the table touches
the slider at support points r_i (body frame, about the centre) carrying normal forces
p_i.  For a body twist V = (v_x, v_y, omega) the point r_i slides with
v_i = (v_x - omega y_i, v_y + omega x_i) and the table pushes back with
f_i = -mu_g p_i v_i / |v_i|, so the table's wrench on the slider is

    W(V) = -sum_i mu_g p_i (v_hat_i, r_i x v_hat_i) = -grad D(V),
    D(V) = sum_i mu_g p_i |v_i|     (the frictional power, convex, 1-homogeneous).

Quasi-static motion: the pusher's wrench balances it, G f = grad D(V), with G the map
from the contact force f = (f_n, f_t) at (p_x, p_y) = (-a/2, p_y) to a body wrench
(f_n, f_t, p_x f_t - p_y f_n), exactly as in ``model.py``.

How it is solved (no wrench -> twist inversion is needed):

* Sticking, slider contact point moving with the pusher, G^T V = u: V minimises D on
  the line {G^T V = u} = {(v_n, v_t, 0) + omega (p_y, -p_x, 1)} (the principle of minimum
  dissipation; the Lagrange multiplier of the constraint is the contact force).  The
  derivative of D along the line is the friction moment about the contact point, a
  monotone function of omega: a 1-D root found by Newton's method kept inside a bracket
  (bisection when Newton leaves it).  No smoothing of |v|.
* Sliding (the sticking force is outside the friction cone on the side s = +1 / -1):
  the force is on the cone edge, f ~ (1, s mu_p).  The contact-point velocity direction
  (cos psi, sin psi) is the unknown; for each psi the sticking solve gives a force whose
  angle phi(psi) increases monotonically with psi (the gradient of a convex,
  1-homogeneous function of the contact velocity); an outer bracketed Newton on psi
  (derivative by implicit differentiation of the inner solution) finds phi = atan(s mu_p).
  The twist is then scaled so that the normal contact velocity equals v_n, and
  p_y' = v_t - (slider contact-point tangential velocity).
* Separation: v_n <= 0, the slider stays still and p_y' = v_t (as ``model.py``).

Instantaneous centre on a support point (every point support has one: the limit surface
has a flat facet there, so a whole range of wrenches gives the rotation about that point).
|v_i| = 0 is taken literally: that point's friction is any force of magnitude <= mu_g p_i
(the subdifferential of D).  The 1-D bracket converges onto the jump of the derivative;
the force is then completed exactly: for sliding, by solving the 3x3 linear system
"sum of the other points' friction + the pivot's friction (|f_k| <= mu_g p_k) = lambda
G (1, s mu_p)", tested first for the previous solution's pivot, and for the nearest
support point(s) when the outer iteration converges slowly or closes on a jump (for a
support of <= 16 points all of them, nearest first: with mu_p = 1 on the 4 corners, over
half the sliding solutions are such rotations); for sticking (a measure-zero set of
inputs) the force is not unique (the pivot friction may slide along a segment): the one
nearest the minimum-norm pivot friction that keeps the pusher force in its friction cone
is taken.  No NaN arises: a support point with |v_i| = 0 contributes no direction
and no curvature to the smooth terms.

Units: internally lengths are divided by L = half the diagonal of the footprint (omega
and moments scaled by L), so the twist components are of one size.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..dynamics.params import SliderParams
from ..user_input import did_you_mean
from .plant import VectorFieldPlant

__all__ = ["SUPPORTS", "support_points", "friction_wrench", "dissipation", "LimitSurface",
           "ContactSolution", "ExactPlant"]

SUPPORTS = ("uniform", "corners")
_DEFAULT = SliderParams()
_TOL = 1e-13          # bracket / step tolerance on the (scaled, unit-speed) unknowns
_ZERO_SPEED = 1e-14   # |v_i| below this (unit-speed scaled twist): the point is the pivot


def support_points(a: float, b: float, support: str = "uniform", n: int = 24, *,
                   total: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Support points of an a x b footprint and their normal forces.

    Returns (points (K, 2) [m] in the body frame about the centre, pressures (K,) summing
    to ``total`` — pass ``total=m*g`` for forces in newtons).

    * "uniform": uniform pressure, an n x n grid of equal cells, each cell's force at its
      centre (the midpoint rule; n = 24 gives the mean radius to ~1e-4 relative);
    * "corners": the four corners, total / 4 each (what MuJoCo's box-plane contact gives).
    """
    if support not in SUPPORTS:
        raise ValueError(f"support must be one of {list(SUPPORTS)}, got {support!r}"
                         + did_you_mean(str(support), SUPPORTS))
    a, b, total = float(a), float(b), float(total)
    if not (a > 0 and b > 0 and math.isfinite(a) and math.isfinite(b)):
        raise ValueError(f"a and b must be positive and finite, got a = {a!r}, b = {b!r}")
    if support == "corners":
        pts = 0.5 * np.array([[a, b], [-a, b], [-a, -b], [a, -b]])
        return pts, np.full(4, total / 4.0)
    n = int(n)
    if n < 1:
        raise ValueError(f"n must be >= 1, got {n!r}")
    xs = (np.arange(n) + 0.5) / n * a - 0.5 * a
    ys = (np.arange(n) + 0.5) / n * b - 0.5 * b
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    pts = np.column_stack([X.ravel(), Y.ravel()])
    return pts, np.full(n * n, total / (n * n))


def _unit_velocities(V, points, eps):
    V = np.asarray(V, dtype=float).reshape(3)
    vx = V[0] - V[2] * points[:, 1]
    vy = V[1] + V[2] * points[:, 0]
    s = np.sqrt(vx * vx + vy * vy + eps * eps)
    inv = np.divide(1.0, s, out=np.zeros_like(s), where=s > 0)
    return vx, vy, s, vx * inv, vy * inv


def friction_wrench(V, points, pressures, mu_g: float, eps: float = 0.0) -> np.ndarray:
    """The table's wrench on the slider [f_x N, f_y N, moment N m] for the body twist
    V = (v_x m/s, v_y m/s, omega rad/s): -sum mu_g p_i v_i/|v_i| and its moment about the
    centre.  A point with v_i = 0 (the instantaneous centre on it) contributes nothing
    (eps = 0) or |v| is smoothed to sqrt(|v|^2 + eps^2) (eps > 0, m/s)."""
    points = np.asarray(points, dtype=float)
    w = mu_g * np.asarray(pressures, dtype=float)
    _, _, _, ux, uy = _unit_velocities(V, points, eps)
    fx, fy = -w * ux, -w * uy
    return np.array([fx.sum(), fy.sum(), (points[:, 0] * fy - points[:, 1] * fx).sum()])


def dissipation(V, points, pressures, mu_g: float) -> float:
    """Frictional power of the table, sum mu_g p_i |v_i| [W], for the body twist V."""
    _, _, s, _, _ = _unit_velocities(V, np.asarray(points, dtype=float), 0.0)
    return float(mu_g * np.dot(np.asarray(pressures, dtype=float), s))


@dataclass
class ContactSolution:
    """The quasi-static solution at one (p_y, u): mode in {"stick", "slide_up",
    "slide_down", "separate"}, V the body twist (v_x m/s, v_y m/s, omega rad/s), f the
    pusher's contact force (f_n, f_t) [N], p_y_dot the pusher's slip along the face [m/s]."""

    mode: str
    V: np.ndarray
    f: np.ndarray
    p_y_dot: float


@dataclass
class _Inner:
    w: float          # scaled omega of the unit-contact-speed solution
    F: np.ndarray     # grad D (3,), scaled moment: the pusher wrench (f_n, f_t, M/L)
    pivot: int        # support point the instantaneous centre sits on, -1 if none
    H: np.ndarray | None = None  # Hessian of D (smooth part) at the solution


class LimitSurface:
    """The exact limit surface of a slider on its support, and the pusher contact.

    ``LimitSurface(params, support="uniform", n=24)``.  ``wrench(V)``, ``dissipation(V)``:
    the table's wrench on the slider and its power for a body twist (SI units);
    ``solve_contact(p_y, u) -> ContactSolution``; ``c``: m_max / f_max of this support
    (the ellipsoid's length).  Keeps warm starts between calls: one instance per thread.
    """

    def __init__(self, params: SliderParams | None = None, support: str = "uniform", n: int = 24):
        self.params = params = params or _DEFAULT
        self.support = support
        pts, pr = support_points(params.a, params.b, support, n, total=params.m * params.g)
        self.points, self.pressures = pts, pr
        self.L = L = 0.5 * math.hypot(params.a, params.b)
        self._X, self._Y = pts[:, 0] / L, pts[:, 1] / L
        self._W = params.mu_g * pr
        self._px = -0.5 * params.a / L
        self.f_max = float(self._W.sum())
        self.m_max = float(self._W @ np.hypot(pts[:, 0], pts[:, 1]))
        self.c = self.m_max / self.f_max
        self._test_all_pivots = len(pr) <= 16
        self._warm_w: float | None = None
        self._warm_psi = {1: None, -1: None}
        self._warm_pivot = {1: -1, -1: -1}

    # -- the wrench --------------------------------------------------------------
    def wrench(self, V) -> np.ndarray:
        """The table's wrench on the slider [N, N, N m] for the body twist V (SI)."""
        return friction_wrench(V, self.points, self.pressures, self.params.mu_g)

    def dissipation(self, V) -> float:
        """The table's frictional power [W] for the body twist V (SI)."""
        return dissipation(V, self.points, self.pressures, self.params.mu_g)

    # -- the 1-D sticking solve (scaled units, unit contact speed) ----------------
    def _ellipsoid_w(self, py, cn, ct):
        """Scaled omega of the ellipsoidal model with this support's c (a start)."""
        c2 = (self.c / self.L) ** 2
        px = self._px
        # V = L G (G^T L G)^-1 v_c with L = diag(1, 1, 1/c^2)
        M = np.array([[1 + py * py / c2, -py * px / c2], [-py * px / c2, 1 + px * px / c2]])
        f = np.linalg.solve(M, [cn, ct])
        return (px * f[1] - py * f[0]) / c2

    def _inner(self, py, cn, ct, w0, hessian=False) -> _Inner:
        """Minimise D along {contact velocity = (cn, ct)}: omega with zero friction moment
        about the contact point (monotone in omega; bracketed Newton)."""
        X, Y, W = self._X, self._Y, self._W
        dX, dY = X - self._px, Y - py
        lo, hi = -math.inf, math.inf

        def moment(w):
            """Support speeds, unit velocities, 1 / speed, and the friction moment about the contact at omega w."""
            vx = cn - w * dY
            vy = ct + w * dX
            s = np.sqrt(vx * vx + vy * vy)
            inv = np.divide(1.0, s, out=np.zeros_like(s), where=s > _ZERO_SPEED)
            ux, uy = vx * inv, vy * inv
            return s, ux, uy, inv, float(W @ (dX * uy - dY * ux))

        w, step = float(w0), 1.0
        g = 0.0
        for _ in range(200):
            s, ux, uy, inv, g = moment(w)
            if g > 0:
                hi = w
            elif g < 0:
                lo = w
            else:
                break
            q = dX * ux + dY * uy
            gp = float((W * inv) @ (q * q))
            wn = w - g / gp if gp > 0 else math.nan
            if abs(wn - w) <= _TOL * (1 + abs(w)) and lo <= wn <= hi:
                w = wn
                break
            if not (lo < wn < hi):
                if math.isfinite(lo) and math.isfinite(hi):
                    wn = 0.5 * (lo + hi)
                elif math.isfinite(hi):
                    wn, step = hi - step, 2 * step
                else:
                    wn, step = lo + step, 2 * step
            if abs(wn - w) <= _TOL * (1 + abs(w)) or hi - lo <= _TOL * (1 + abs(w)):
                w = wn if lo <= wn <= hi else w
                break
            w = wn
        s, ux, uy, inv, g = moment(w)
        gscale = float(W @ np.hypot(dX, dY))
        pivot = -1
        if abs(g) > 1e-9 * gscale or not np.all(s > _ZERO_SPEED):
            # converged onto the jump of the derivative: the centre sits on a support point
            k = int(np.argmin(s))
            pivot = k
            gk = g - W[k] * (dX[k] * uy[k] - dY[k] * ux[k])
            d2 = dX[k] ** 2 + dY[k] ** 2
            # the pivot's friction (|f_k| <= 1 in units of mu_g p_k) making the moment about
            # the contact zero: a segment fk0 + t d_k/|d_k|; fk0 the one of minimum norm
            fk = -(gk / (W[k] * d2)) * np.array([-dY[k], dX[k]])
            nk = math.hypot(*fk)
            if nk > 1.0:  # not a kink after all (should not happen): keep the direction
                fk /= nk
            elif d2 > 0:
                fk = fk + self._in_cone_shift(ux, uy, k, fk, dX[k], dY[k], math.sqrt(max(0.0, 1 - nk * nk)))
            ux, uy = ux.copy(), uy.copy()
            ux[k], uy[k] = fk
            inv[k] = 0.0
        F = np.array([W @ ux, W @ uy, W @ (X * uy - Y * ux)])
        H = None
        if hessian:
            A = np.column_stack([-uy, ux, X * ux + Y * uy])
            H = (A * (W * inv)[:, None]).T @ A
        return _Inner(w, F, pivot, H)

    def _in_cone_shift(self, ux, uy, k, fk0, dXk, dYk, tmax):
        """The contact force at a sticking pivot is not unique (the pivot's friction slides
        along d_k): the shift t d_k/|d_k|, |t| <= tmax, nearest 0 that puts the pusher's
        force inside the friction cone (0 when fk0 already does, or when none does)."""
        W, mu = self._W, self.params.mu_p
        dn = math.hypot(dXk, dYk)
        e = np.array([dXk, dYk]) / dn
        base = np.array([W @ ux - W[k] * ux[k], W @ uy - W[k] * uy[k]]) + W[k] * fk0
        de = W[k] * e  # force change per unit t
        lo, hi = -tmax, tmax
        for sg in (1.0, -1.0):  # sg f_t - mu f_n <= 0, linear in t
            c0 = sg * base[1] - mu * base[0]
            c1 = sg * de[1] - mu * de[0]
            if abs(c1) < 1e-300:
                if c0 > 0:
                    return np.zeros(2)
            elif c1 > 0:
                hi = min(hi, -c0 / c1)
            else:
                lo = max(lo, -c0 / c1)
        if lo > hi:
            return np.zeros(2)
        return min(max(0.0, lo), hi) * e

    # -- the sliding solve -----------------------------------------------------------
    def _pivot_test(self, py, sgn, k):
        """Is the rotation about support point k the sliding twist for the cone edge
        sgn?  Returns (psi, w, F) or None.  Exact: a 3x3 linear solve."""
        X, Y, W = self._X, self._Y, self._W
        dXk, dYk = X[k] - self._px, Y[k] - py
        dk = math.hypot(dXk, dYk)
        if abs(dYk) <= 1e-12 * max(dk, 1e-300):
            return None
        w = math.copysign(1.0 / dk, dYk)           # unit contact speed, positive normal part
        cn, ct = w * dYk, -w * dXk                  # contact velocity of the rotation about k
        vx = w * (Y[k] - Y)
        vy = w * (X - X[k])
        s = np.sqrt(vx * vx + vy * vy)
        inv = np.divide(1.0, s, out=np.zeros_like(s), where=s > _ZERO_SPEED)
        inv[k] = 0.0
        ux, uy = vx * inv, vy * inv
        g = np.array([W @ ux, W @ uy, W @ (X * uy - Y * ux)])
        mu = self.params.mu_p
        ws = np.array([1.0, sgn * mu, self._px * sgn * mu - py])
        A = np.array([[W[k], 0.0, -ws[0]], [0.0, W[k], -ws[1]], [-W[k] * Y[k], W[k] * X[k], -ws[2]]])
        try:
            fx, fy, lam = np.linalg.solve(A, -g)
        except np.linalg.LinAlgError:
            return None
        if lam > 0 and math.hypot(fx, fy) <= 1.0 + 1e-12:
            return math.atan2(ct, cn), w, lam * ws
        return None

    def _slide(self, py, sgn):
        """(psi, scaled omega, grad D) of the sliding twist on the cone edge sgn (unit
        contact speed, contact velocity (cos psi, sin psi))."""
        mu = self.params.mu_p
        phi_s = math.atan(sgn * mu)
        # pivot candidates first: the previous pivot, or every point of a small support
        for k in ([self._warm_pivot[sgn]] if self._warm_pivot[sgn] >= 0 else []):
            r = self._pivot_test(py, sgn, k)
            if r is not None:
                self._warm_pivot[sgn] = k
                self._warm_psi[sgn] = r[0]
                self._warm_w = None
                return r
        self._warm_pivot[sgn] = -1
        psi = self._warm_psi[sgn]
        if psi is None:
            # the ellipsoid's motion-cone edge with this support's c
            c2 = (self.c / self.L) ** 2
            px = self._px
            M = np.array([[1 + py * py / c2, -py * px / c2], [-py * px / c2, 1 + px * px / c2]])
            vc = M @ np.array([1.0, sgn * mu])
            psi = math.atan2(vc[1], vc[0])
        lo, hi = -0.5 * math.pi, 0.5 * math.pi
        w = None
        e = np.array([py, -self._px, 1.0])
        inner = None
        for it in range(200):
            cn, ct = math.cos(psi), math.sin(psi)
            w0 = w if w is not None else self._ellipsoid_w(py, cn, ct)
            inner = self._inner(py, cn, ct, w0, hessian=True)
            w = inner.w
            F = inner.F
            r = math.remainder(math.atan2(F[1], F[0]) - phi_s, 2 * math.pi)
            if r > 0:
                hi = psi
            elif r < 0:
                lo = psi
            else:
                break
            H = inner.H
            tp = np.array([-ct, cn, 0.0])  # d(contact velocity)/dpsi, as a twist
            eHe = e @ H @ e
            psin = math.nan
            if eHe > 0 and inner.pivot < 0:
                dV = tp - (e @ H @ tp) / eHe * e
                dF = H @ dV
                dphi = (F[0] * dF[1] - F[1] * dF[0]) / (F[0] ** 2 + F[1] ** 2)
                if dphi > 0:
                    psin = psi - r / dphi
            if abs(psin - psi) <= _TOL and lo <= psin <= hi:
                psi = psin
                break
            if not (lo < psin < hi):
                psin = 0.5 * (lo + hi)
            if abs(psin - psi) <= _TOL or hi - lo <= _TOL:
                break
            if it in (3, 10, 30, 100) or inner.pivot >= 0:
                # slow convergence or a pivot: the centre is probably on a support point
                if self._test_all_pivots:
                    cands = np.argsort(self._speeds(py, cn, ct, w))
                else:
                    cands = [inner.pivot if inner.pivot >= 0 else self._nearest(py, cn, ct, w)]
                for k in cands:
                    res = self._pivot_test(py, sgn, int(k))
                    if res is not None:
                        self._warm_pivot[sgn] = int(k)
                        self._warm_psi[sgn] = res[0]
                        return res
            psi = psin
        if abs(r) > 1e-9:  # the bracket closed on a jump: a pivot
            for k in np.argsort(self._speeds(py, math.cos(psi), math.sin(psi), w))[:4]:
                res = self._pivot_test(py, sgn, int(k))
                if res is not None:
                    self._warm_pivot[sgn] = int(k)
                    self._warm_psi[sgn] = res[0]
                    return res
        self._warm_psi[sgn] = psi
        return psi, w, inner.F

    def _speeds(self, py, cn, ct, w):
        vx = cn - w * (self._Y - py)
        vy = ct + w * (self._X - self._px)
        return vx * vx + vy * vy

    def _nearest(self, py, cn, ct, w):
        return int(np.argmin(self._speeds(py, cn, ct, w)))

    # -- the contact -------------------------------------------------------------
    def solve_contact(self, p_y: float, u) -> ContactSolution:
        """The quasi-static solution with the pusher at (-a/2, p_y) moving with
        u = (v_n, v_t) [m/s] (absolute, in the body frame)."""
        v_n, v_t = float(u[0]), float(u[1])
        if not v_n > 0:
            return ContactSolution("separate", np.zeros(3), np.zeros(2), v_t)
        L, mu = self.L, self.params.mu_p
        py = float(p_y) / L
        speed = math.hypot(v_n, v_t)
        cn, ct = v_n / speed, v_t / speed
        psi_u = math.atan2(ct, cn)
        # when the last solution slid, the cone edge decides without a sticking solve
        for sgn in (1, -1):
            if self._last_mode == sgn:
                res = self._slide(py, sgn)
                if sgn * (psi_u - res[0]) > 0:
                    return self._sliding_solution(res, sgn, py, v_n, v_t)
        w0 = self._warm_w if self._warm_w is not None else self._ellipsoid_w(py, cn, ct)
        inner = self._inner(py, cn, ct, w0)
        F = inner.F
        f_n, f_t = F[0], F[1]
        if f_n > 0 and abs(f_t) <= mu * f_n:
            self._warm_w = inner.w
            self._last_mode = 0
            V = speed * np.array([cn + inner.w * py, ct - inner.w * self._px, inner.w / L])
            return ContactSolution("stick", V, F[:2].copy(), 0.0)
        self._warm_w = None
        sgn = 1 if f_t > 0 else -1
        return self._sliding_solution(self._slide(py, sgn), sgn, py, v_n, v_t)

    _last_mode = 0  # 0 stick (or none yet), +1 / -1 the cone edge of the last sliding solution

    def _sliding_solution(self, res, sgn, py, v_n, v_t):
        psi, w, F = res
        cn, ct = math.cos(psi), math.sin(psi)
        if not cn > 0:  # the cone edge has no normal velocity: cannot push (degenerate)
            self._last_mode = 0
            return ContactSolution("separate", np.zeros(3), np.zeros(2), v_t)
        self._last_mode = sgn
        scale = v_n / cn  # contact speed making the normal contact velocity v_n
        # twist from the contact velocity (cn, ct) and scaled omega w
        V = scale * np.array([cn + w * py, ct - w * self._px, w / self.L])
        return ContactSolution("slide_up" if sgn > 0 else "slide_down", V,
                               np.array(F[:2], dtype=float), v_t - scale * ct)


class ExactPlant(VectorFieldPlant):
    """The slider on the exact limit surface of its support, with the interface of
    ``plant.Plant``.

    ``ExactPlant(params=SliderParams(), support="uniform", n=24)``; ``xdot(x, u) ->
    (x_dot (4,), mode)`` with mode in {"stick", "slide_up", "slide_down", "separate"};
    ``step(x, u, h, substeps=10) -> StepResult`` (RK4, stops early on left_face /
    diverged).  ``limit_surface`` (``LimitSurface``) and ``contact(x, u)`` expose the
    solution (twist, contact force).  Keeps warm starts: one instance per thread.
    """

    def __init__(self, params: SliderParams | None = None, support: str = "uniform", n: int = 24):
        self.params = params or _DEFAULT
        self.support = support
        self.limit_surface = LimitSurface(self.params, support, n)

    def contact(self, x, u) -> ContactSolution:
        return self.limit_surface.solve_contact(x[3], u)

    def xdot(self, x, u) -> tuple[np.ndarray, str]:
        sol = self.contact(x, u)
        c, s = math.cos(x[2]), math.sin(x[2])
        V = sol.V
        return np.array([c * V[0] - s * V[1], s * V[0] + c * V[1], V[2], sol.p_y_dot]), sol.mode

