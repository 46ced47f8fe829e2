"""The symbolic model (model.py) against an independent first-principles computation.

Nothing here uses model.py's equations.  The slider motion is computed in plain numpy
from the ellipsoidal limit surface,

    V_b = lam * diag(1/f_max^2, 1/f_max^2, 1/m_max^2) w,   w = [f_n, f_t, p_x f_t - p_y f_n],

with f_max = mu_g m g and m_max = mu_g m g * mean|r| over the a x b footprint, the mean
obtained by numerical integration (scipy.integrate.dblquad).  The contact point of the
slider moves with v_c = [v_x - omega p_y, v_y + omega p_x] (body frame).  The contact
mode is decided by Coulomb's law: of the three candidate solutions (stick: v_c = u;
slide up / down: force on an edge of the friction cone, normal contact velocity = v_n)
exactly one is consistent (stick: f inside the cone; slide up: the pusher slips in +t
relative to the slider, so the friction on the slider is +t; slide down: the opposite).
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import dblquad

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pushslider_cg.dynamics import model  # noqa: E402
from pushslider_cg.dynamics.params import SliderParams, mean_radius_rectangle  # noqa: E402

ATOL = 1e-9          # velocities are ~0.1 m/s
MARGIN = 1e-7        # keep samples this far from a motion-cone boundary (mode ambiguous)
N_SLIDERS = 40
N_PER_SLIDER = 160   # 6400 contact samples before the boundary filter
N_SEPARATE = 60
G_EARTH = 9.81


# ----------------------------------------------------------------------------------
# Independent physics
def mean_radius_numeric(a: float, b: float) -> float:
    """(1/ab) * integral of |r| over [-a/2, a/2] x [-b/2, b/2], by dblquad on a quadrant."""
    A, B = 0.5 * a, 0.5 * b
    val, err = dblquad(lambda y, x: math.hypot(x, y), 0.0, A, 0.0, B,
                       epsabs=0.0, epsrel=1e-12)
    assert err <= 1e-9 * abs(val)  # quadpack estimate (conservative)
    return val / (A * B)


def twist(f_n, f_t, p_x, p_y, f_max, m_max):
    """Body twist (lam absorbed into the force) of the slider under a contact force."""
    w = np.stack([f_n, f_t, p_x * f_t - p_y * f_n])
    h = np.stack([1.0 / f_max**2 + 0 * f_n, 1.0 / f_max**2 + 0 * f_n, 1.0 / m_max**2 + 0 * f_n])
    return h * w


def contact_velocity(V, p_x, p_y):
    """Velocity of the slider's material point at (p_x, p_y), body frame."""
    return np.stack([V[0] - V[2] * p_y, V[1] + V[2] * p_x])


def world_xdot(theta, V, p_y_dot):
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([c * V[0] - s * V[1], s * V[0] + c * V[1], V[2], p_y_dot])


class Physics:
    """Independent solution of the three candidate contact modes for arrays of samples."""

    def __init__(self, theta, p_y, v_n, v_t, a, mu_p, f_max, m_max):
        self.theta, self.p_y, self.v_n, self.v_t = theta, p_y, v_n, v_t
        self.p_x = -0.5 * a
        self.mu_p, self.f_max, self.m_max = mu_p, f_max, m_max
        n = theta.size
        one, zero = np.ones(n), np.zeros(n)
        # Contact compliance matrix K (v_c = K f), built column by column from the physics.
        k_n = contact_velocity(self._tw(one, zero), self.p_x, p_y)
        k_t = contact_velocity(self._tw(zero, one), self.p_x, p_y)
        K = np.stack([k_n.T, k_t.T], axis=2)  # (n, 2, 2); K[i] @ f = v_c
        self.f_stick = np.linalg.solve(K, np.stack([v_n, v_t], axis=1)[..., None])[..., 0].T
        # Motion cone: contact velocities produced by forces on the friction-cone edges.
        self.k_up = contact_velocity(self._tw(one, mu_p), self.p_x, p_y)
        self.k_down = contact_velocity(self._tw(one, -mu_p), self.p_x, p_y)
        self.gamma_t = self.k_up[1] / self.k_up[0]
        self.gamma_b = self.k_down[1] / self.k_down[0]

    def _tw(self, f_n, f_t):
        return twist(f_n, f_t, self.p_x, self.p_y, self.f_max, self.m_max)

    def stick(self):
        f_n, f_t = self.f_stick
        V = self._tw(f_n, f_t)
        vc = contact_velocity(V, self.p_x, self.p_y)
        # the solve really reproduced the pusher velocity at the contact
        np.testing.assert_allclose(vc, np.stack([self.v_n, self.v_t]), rtol=0, atol=1e-13)
        consistent = (f_n > 0) & (np.abs(f_t) <= self.mu_p * f_n)
        return world_xdot(self.theta, V, np.zeros_like(f_n)), consistent

    def _slide(self, sign):
        k = self.k_up if sign > 0 else self.k_down
        f_n = self.v_n / k[0]                  # normal contact velocity equals v_n
        V = self._tw(f_n, sign * self.mu_p * f_n)
        vc = contact_velocity(V, self.p_x, self.p_y)
        np.testing.assert_allclose(vc[0], self.v_n, rtol=0, atol=1e-13)
        slip = self.v_t - vc[1]                # pusher velocity relative to the slider, along t
        consistent = (f_n > 0) & (sign * slip > 0)
        return world_xdot(self.theta, V, slip), consistent

    def slide_up(self):
        return self._slide(+1)

    def slide_down(self):
        return self._slide(-1)


# ----------------------------------------------------------------------------------
# Samples
@pytest.fixture(scope="module")
def funcs():
    return model.functions()


@pytest.fixture(scope="module")
def sliders():
    rng = np.random.default_rng(20161128)
    out = []
    for _ in range(N_SLIDERS):
        a, b = rng.uniform(0.05, 0.2, size=2)
        mu_p = rng.uniform(0.1, 0.8)
        mu_g = rng.uniform(0.1, 1.0)
        m = rng.uniform(0.2, 3.0)
        f_max = mu_g * m * G_EARTH
        m_max = f_max * mean_radius_numeric(a, b)
        params = SliderParams(mu_p=mu_p, mu_g=mu_g, m=m, a=a, b=b)
        out.append(dict(a=a, b=b, mu_p=mu_p, f_max=f_max, m_max=m_max, vec=params.vector()))
    return out


def _draw(rng, sliders, n_per, v_n_range):
    idx = np.repeat(np.arange(len(sliders)), n_per)
    n = idx.size
    a = np.array([sliders[i]["a"] for i in idx])
    b = np.array([sliders[i]["b"] for i in idx])
    mu_p = np.array([sliders[i]["mu_p"] for i in idx])
    f_max = np.array([sliders[i]["f_max"] for i in idx])
    m_max = np.array([sliders[i]["m_max"] for i in idx])
    S = np.stack([sliders[i]["vec"] for i in idx], axis=1)
    X = np.stack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n),
                  rng.uniform(-np.pi, np.pi, n), rng.uniform(-0.5, 0.5, n) * b])
    lo, hi = v_n_range
    v_n = hi - rng.uniform(0, 1, n) * (hi - lo)   # in (lo, hi]
    U = np.stack([v_n, rng.uniform(-0.3, 0.3, n)])
    phys = Physics(X[2], X[3], U[0], U[1], a, mu_p, f_max, m_max)
    return X, U, S, phys


@pytest.fixture(scope="module")
def contact_samples(sliders):
    rng = np.random.default_rng(1611)
    X, U, S, phys = _draw(rng, sliders, N_PER_SLIDER, (0.0, 0.2))
    keep = ((U[0] > 0)
            & (np.abs(U[1] - phys.gamma_t * U[0]) > MARGIN)
            & (np.abs(U[1] - phys.gamma_b * U[0]) > MARGIN))
    X, U, S = X[:, keep], U[:, keep], S[:, keep]
    # recompute the physics on the kept samples only
    sl = np.repeat(np.arange(N_SLIDERS), N_PER_SLIDER)[keep]
    phys = Physics(X[2], X[3], U[0], U[1],
                   np.array([sliders[i]["a"] for i in sl]),
                   np.array([sliders[i]["mu_p"] for i in sl]),
                   np.array([sliders[i]["f_max"] for i in sl]),
                   np.array([sliders[i]["m_max"] for i in sl]))
    assert X.shape[1] >= 5000
    return X, U, S, phys


def _call(f, n, *args):
    out = f.map(n)(*args)
    return [np.array(o) for o in out]


def _modes(F, n):
    """Mapped 4 x 3n output -> array [state, mode, sample]."""
    assert F.shape == (4, 3 * n)
    return F.reshape(4, n, 3).transpose(0, 2, 1)


def _expected(phys):
    """Independent x_dot and mode code, asserting that exactly one mode is consistent."""
    (xs, cs), (xu, cu), (xd, cd) = phys.stick(), phys.slide_up(), phys.slide_down()
    n_consistent = cs.astype(int) + cu.astype(int) + cd.astype(int)
    assert np.all(n_consistent == 1), "Coulomb's law must select exactly one mode"
    code = np.where(cs, 1, np.where(cu, 2, 3))
    xdot = np.where(cs, xs, np.where(cu, xu, xd))
    return xdot, code


# ----------------------------------------------------------------------------------
# Tests
def test_hybrid_matches_independent_physics(funcs, contact_samples):
    X, U, S, phys = contact_samples
    n = X.shape[1]
    xdot_ref, code_ref = _expected(phys)
    xdot, code = _call(funcs["pscg_hybrid"], n, X, U, S)
    code = code.ravel().astype(int)
    counts = {m: int(np.sum(code_ref == m)) for m in (1, 2, 3)}
    assert all(c >= 300 for c in counts.values()), counts
    bad = np.flatnonzero(code != code_ref)
    assert bad.size == 0, (
        f"{bad.size} mode mismatches; first: x={X[:, bad[0]]}, u={U[:, bad[0]]}, "
        f"slider={S[:, bad[0]]}, model={code[bad[0]]}, physics={code_ref[bad[0]]}")
    err = np.abs(xdot - xdot_ref)
    worst = np.unravel_index(np.argmax(err), err.shape)
    j = worst[1]
    assert err.max() <= ATOL, (
        f"max |xdot error| {err.max():.3e} at x={X[:, j]}, u={U[:, j]}, slider={S[:, j]}, "
        f"model={xdot[:, j]}, physics={xdot_ref[:, j]}")
    # the comparison is not vacuous: velocities of the expected size
    assert np.median(np.abs(xdot_ref[:2]).max(axis=0)) > 1e-2


def test_hybrid_separation(funcs, sliders):
    rng = np.random.default_rng(7)
    X, U, S, _ = _draw(rng, sliders[:6], N_SEPARATE // 6, (-0.2, 0.0))
    U[0, :5] = 0.0  # v_n = 0 exactly belongs to separation
    n = X.shape[1]
    xdot, code = _call(funcs["pscg_hybrid"], n, X, U, S)
    assert np.all(code.ravel() == 0)
    expected = np.zeros((4, n))
    expected[3] = U[1]  # slider still, the pusher moves along the face line
    np.testing.assert_allclose(xdot, expected, rtol=0, atol=ATOL)


def test_motion_cone_gammas(funcs, contact_samples):
    X, U, S, phys = contact_samples
    n = X.shape[1]
    _, gamma = _call(funcs["pscg_dynamics"], n, X, U, S)
    np.testing.assert_allclose(gamma[0], phys.gamma_t, rtol=0, atol=1e-9)
    np.testing.assert_allclose(gamma[1], phys.gamma_b, rtol=0, atol=1e-9)
    assert np.all(phys.gamma_t > phys.gamma_b)


def test_mode_columns_forced(funcs, contact_samples, sliders):
    """Columns of F equal each mode's dynamics with the mode forced, everywhere."""
    X, U, S, phys = contact_samples
    n = X.shape[1]
    F, _ = _call(funcs["pscg_dynamics"], n, X, U, S)
    F = _modes(F, n)
    _, code_ref = _expected(phys)
    for j, (name, fn) in enumerate([("stick", phys.stick), ("slide_up", phys.slide_up),
                                    ("slide_down", phys.slide_down)]):
        ref, _ = fn()
        err = np.abs(F[:, j, :] - ref)
        inside = code_ref == j + 1
        assert inside.sum() >= 300
        assert err[:, inside].max() <= ATOL, f"{name} inside its region: {err[:, inside].max():.3e}"
        k = np.argmax(err.max(axis=0))
        assert err.max() <= ATOL, (
            f"{name} forced: {err.max():.3e} at x={X[:, k]}, u={U[:, k]}, "
            f"model={F[:, j, k]}, physics={ref[:, k]}")
    # also with v_n <= 0 (forced modes are still defined algebraically)
    rng = np.random.default_rng(99)
    X2, U2, S2, phys2 = _draw(rng, sliders[:10], 20, (-0.2, 0.2))
    F2, _ = _call(funcs["pscg_dynamics"], X2.shape[1], X2, U2, S2)
    F2 = _modes(F2, X2.shape[1])
    for j, fn in enumerate([phys2.stick, phys2.slide_up, phys2.slide_down]):
        ref, _ = fn()
        np.testing.assert_allclose(F2[:, j, :], ref, rtol=0, atol=ATOL)


def test_pushing_tangentially_turns_clockwise(funcs):
    p = SliderParams()
    f = funcs["pscg_hybrid"]
    c_num = mean_radius_numeric(p.a, p.b)
    for v_t in (0.005, 0.02, 0.1, 0.3):   # sticking and sliding up
        x = [0.0, 0.0, 0.3, 0.0]
        xdot, mode = f(x, [0.05, v_t], p.vector())
        assert float(xdot[2]) < 0, (v_t, xdot)
        xdot_m, _ = f(x, [0.05, -v_t], p.vector())
        assert float(xdot_m[2]) > 0, (v_t, xdot_m)
        ph = Physics(np.array([0.3]), np.array([0.0]), np.array([0.05]), np.array([v_t]),
                     np.array([p.a]), np.array([p.mu_p]), np.array([1.0]), np.array([c_num]))
        assert ph.stick()[0][2, 0] < 0
    # both a sticking and a sliding case were exercised
    modes = {int(f([0, 0, 0, 0], [0.05, v], p.vector())[1]) for v in (0.005, 0.3)}
    assert modes == {1, 2}


@pytest.mark.parametrize("a,b", [(0.09, 0.05), (0.05, 0.2), (0.2, 0.07), (0.13, 0.11),
                                 (1.0, 0.01), (0.01, 1.0), (0.09, 0.09)])
def test_mean_radius_rectangle_against_quadrature(a, b):
    ref = mean_radius_numeric(a, b)
    assert mean_radius_rectangle(a, b) == pytest.approx(ref, rel=1e-10, abs=0)


def test_default_c():
    p = SliderParams()
    assert p.c == pytest.approx(0.034434, abs=1e-6)
    assert mean_radius_numeric(0.09, 0.09) == pytest.approx(0.034434, abs=1e-6)
    assert p.vector()[0] == pytest.approx(mean_radius_numeric(p.a, p.b), rel=1e-12)


def _cone_rows(funcs, X, U, S, eps):
    """h(x, u) of each cone row (CONE_ROWS order) from the compiled-from-SX linearisation: G = -h."""
    n = X.shape[1]
    out = funcs["pscg_linearize"].map(n)(X, U, S, np.full((1, n), eps))
    return -np.array(out[5])  # (4, n)


def _satisfies(h, mode, tol=0.0):
    """Does each sample satisfy every cone row the code assigns to `mode`?"""
    return np.all(h[list(model.MODE_CONE_ROWS[mode]), :] <= tol, axis=0)


def test_the_cone_rows_of_each_mode_hold_exactly_where_the_physics_is_in_that_mode(funcs, contact_samples):
    """eps = 0: the mode of Coulomb's law (independent limit-surface solve) satisfies all
    of its cone rows and no other mode's rows all hold."""
    X, U, S, phys = contact_samples
    _, code = _expected(phys)
    h = _cone_rows(funcs, X, U, S, 0.0)
    for c, mode in ((1, "stick"), (2, "slide_up"), (3, "slide_down")):
        here = code == c
        assert here.sum() >= 300
        assert np.all(_satisfies(h, mode)[here]), mode
        assert not np.any(_satisfies(h, mode)[~here]), mode


def test_the_sliding_rows_demand_the_epsilon_margin(funcs, sliders):
    """eps > 0: a sliding row holds exactly when the pusher slides by at least eps (m/s of
    v_t beyond the physical motion-cone edge), never for the other sliding mode, and the
    sticking rows do not depend on eps."""
    eps = 0.005
    rng = np.random.default_rng(33)
    X, U, S, phys = _draw(rng, sliders, 40, (0.01, 0.2))
    # v_t at a controlled distance d (m/s) beyond one edge of the physical motion cone
    side = rng.choice([1, -1], X.shape[1])
    d = rng.uniform(-2 * eps, 3 * eps, X.shape[1])
    d = np.where(np.abs(np.abs(d) - eps) < 1e-6, d + 3e-6, d)  # away from the margin's edge
    d = np.where(np.abs(d) < 1e-6, 1e-5, d)
    d = np.maximum(d, -0.4 * (phys.gamma_t - phys.gamma_b) * U[0])  # inside: not past the other edge
    U[1] = np.where(side > 0, phys.gamma_t * U[0] + d, phys.gamma_b * U[0] - d)
    h = _cone_rows(funcs, X, U, S, eps)
    up, down, stick = _satisfies(h, "slide_up"), _satisfies(h, "slide_down"), _satisfies(h, "stick")
    beyond = d > eps
    assert np.array_equal(up, (side > 0) & beyond) and np.array_equal(down, (side < 0) & beyond)
    assert np.array_equal(stick, d < 0)  # inside the physical cone, whatever eps
    assert not np.any(up & down)
    assert ((d > 0) & (d < eps)).sum() >= 200 and beyond.sum() >= 200  # both sides of the margin
