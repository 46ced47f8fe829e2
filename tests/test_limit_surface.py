"""The exact limit-surface plant (simulation/limit_surface.py), checked against independent
computations: closed forms, scipy quadrature over the rectangle, scipy minimisation of the
dissipation, the ellipsoidal plant, and the quasi-static power balance."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import dblquad
from scipy.optimize import minimize_scalar

from pushslider_cg.dynamics.params import SliderParams, mean_radius_rectangle
from pushslider_cg.simulation.limit_surface import (
    ExactPlant, LimitSurface, dissipation, friction_wrench, support_points)
from pushslider_cg.simulation.plant import Plant

P = SliderParams()
PX = -0.5 * P.a


def _table_wrench(V, pts, pr, mu_g):
    """Independent re-statement of the definition, point by point (no vectorisation)."""
    F = np.zeros(3)
    for (x, y), p in zip(pts, pr):
        v = np.array([V[0] - V[2] * y, V[1] + V[2] * x])
        n = np.linalg.norm(v)
        if n == 0:
            continue
        f = -mu_g * p * v / n
        F += [f[0], f[1], x * f[1] - y * f[0]]
    return F


def _pusher_wrench(f, p_y):
    return np.array([f[0], f[1], PX * f[1] - p_y * f[0]])


def _contact_velocity(V, p_y):
    return np.array([V[0] - V[2] * p_y, V[1] + V[2] * PX])


# -- support ---------------------------------------------------------------------------
def test_support_points():
    pts, pr = support_points(0.09, 0.06, "uniform", 10, total=3.0)
    assert pts.shape == (100, 2) and pr.shape == (100,)
    assert pr.sum() == pytest.approx(3.0) and np.allclose(pr, 0.03)
    assert np.abs(pts[:, 0]).max() == pytest.approx(0.045 - 0.0045)
    assert np.abs(pts[:, 1]).max() == pytest.approx(0.03 - 0.003)
    pts, pr = support_points(0.09, 0.06, "corners", total=4.0)
    assert sorted(map(tuple, np.abs(pts))) == [(0.045, 0.03)] * 4 and np.allclose(pr, 1.0)
    with pytest.raises(ValueError, match=r"support.*'uniform', 'corners'.*'triangle'"):
        support_points(0.09, 0.09, "triangle")
    with pytest.raises(ValueError, match="support"):
        ExactPlant(P, support="corner")


# -- the friction wrench -------------------------------------------------------------------
@pytest.mark.parametrize("n, tol", [(24, 1e-3), (96, 1e-4)])
def test_pure_rotation_moment_is_mean_radius(n, tol):
    pts, pr = support_points(P.a, P.b, "uniform", n, total=P.m * P.g)
    W = friction_wrench([0, 0, 2.0], pts, pr, P.mu_g)
    expected = -P.mu_g * P.m * P.g * mean_radius_rectangle(P.a, P.b)  # opposes the rotation
    assert W[2] == pytest.approx(expected, rel=tol)
    assert np.abs(W[:2]).max() < 1e-12
    # a rectangle too
    pts, pr = support_points(0.12, 0.05, "uniform", n, total=1.0)
    W = friction_wrench([0, 0, -1.0], pts, pr, 1.0)
    assert W[2] == pytest.approx(mean_radius_rectangle(0.12, 0.05), rel=tol)


def test_pure_translation_force():
    pts, pr = support_points(P.a, P.b, "uniform", 24, total=P.m * P.g)
    for d in ([1, 0], [0.3, -0.7], [-2, 1]):
        d = np.array(d, float)
        W = friction_wrench([d[0], d[1], 0.0], pts, pr, P.mu_g)
        assert W[:2] == pytest.approx(-P.mu_g * P.m * P.g * d / np.linalg.norm(d), rel=1e-12)
        assert abs(W[2]) < 1e-12


@pytest.mark.parametrize("V", [(0.03, -0.01, 0.8), (0.05, 0.02, -0.3), (0.0, 0.01, 2.0)])
def test_wrench_vs_quadrature(V):
    """Grid wrench vs scipy.dblquad over the continuous rectangle (uniform pressure)."""
    a, b = P.a, P.b
    q = P.mu_g * P.m * P.g / (a * b)  # friction per unit area

    def comp(i):
        def integrand(y, x):
            v = np.array([V[0] - V[2] * y, V[1] + V[2] * x])
            f = -q * v / np.linalg.norm(v)
            return (f[0], f[1], x * f[1] - y * f[0])[i]
        # epsabs 1e-7, epsrel 1e-5: the reference moves by < 2e-9 f_max from the 1e-10 / 1e-8 one, six
        # orders below the 2e-3 f_max asserted, and the quadrature round the twist's centre takes half as long
        return dblquad(integrand, -a / 2, a / 2, -b / 2, b / 2, epsabs=1e-7, epsrel=1e-5)[0]

    ref = np.array([comp(i) for i in range(3)])
    pts, pr = support_points(a, b, "uniform", 24, total=P.m * P.g)
    W = friction_wrench(V, pts, pr, P.mu_g)
    f_max = P.mu_g * P.m * P.g
    assert np.abs(W[:2] - ref[:2]).max() < 2e-3 * f_max
    assert abs(W[2] - ref[2]) < 2e-3 * f_max * P.a
    assert np.allclose(W, _table_wrench(V, pts, pr, P.mu_g), atol=1e-12)


def test_pivot_on_a_corner_gives_no_nan():
    """A twist whose instantaneous centre is exactly a corner support point."""
    pts, pr = support_points(P.a, P.b, "corners", total=P.m * P.g)
    xk, yk = pts[0]
    V = np.array([2.0 * yk, -2.0 * xk, 2.0])  # rotation about (xk, yk)
    W = friction_wrench(V, pts, pr, P.mu_g)
    assert np.all(np.isfinite(W))
    assert np.allclose(W, _table_wrench(V, pts, pr, P.mu_g), atol=1e-12)  # pivot contributes 0
    assert math.isfinite(dissipation(V, pts, pr, P.mu_g))


# -- ellipsoid vs exact ---------------------------------------------------------------------
def test_limits_agree_with_ellipsoid():
    ls = LimitSurface(P, "uniform")
    # pure rotation: the ellipsoid's c is the exact m_max / f_max (to the grid's accuracy)
    rot, trans = ls.dissipation([0, 0, 1.0]), ls.dissipation([1.0, 0, 0])
    assert trans == pytest.approx(P.f_max, rel=1e-12)
    assert rot / trans == pytest.approx(P.c, rel=1e-3)
    # pure translation: a central push sticks and translates, in both
    sol = ls.solve_contact(0.0, [0.05, 0.0])
    assert sol.mode == "stick"
    assert sol.V == pytest.approx([0.05, 0.0, 0.0], abs=1e-12)
    xe, me = Plant(P).xdot(np.zeros(4), [0.05, 0.0])
    assert me == "stick" and xe == pytest.approx([0.05, 0, 0, 0], abs=1e-12)


def _turn_rates(support, p_y, u):
    x = np.array([0, 0, 0, p_y])
    xe, me = ExactPlant(P, support).xdot(x, u)
    xp, mp = Plant(P).xdot(x, u)
    return xe[2], xp[2], me, mp


def test_uniform_turns_faster_than_ellipsoid():
    # sticking off-centre push: the exact LS turns ~16 % faster
    we, wp, me, mp = _turn_rates("uniform", 0.0, [0.05, 0.03])
    assert me == mp == "stick"
    assert we < 0 and wp < 0
    assert 1.05 < we / wp < 1.30
    # pushing straight at p_y = 0.02: the ellipsoid sticks, the exact LS slides down and turns faster
    we, wp, me, mp = _turn_rates("uniform", 0.02, [0.05, 0.0])
    assert (me, mp) == ("slide_down", "stick")
    assert 1.2 < we / wp < 1.6


def test_corners_turn_slower_than_ellipsoid():
    for p_y, u in ((0.02, [0.05, 0.0]), (0.0, [0.05, 0.03])):
        we, wp, _, _ = _turn_rates("corners", p_y, u)
        assert we < 0 and wp < 0
        assert 0.6 < we / wp < 0.9  # ~21 % and ~27 % slower


def test_signs_match_ellipsoid_plant():
    rng = np.random.default_rng(3)
    ex, el = ExactPlant(P, "uniform"), Plant(P)
    agree = 0
    for _ in range(200):
        x = np.array([*rng.uniform(-0.1, 0.1, 2), rng.uniform(-3, 3), rng.uniform(-0.04, 0.04)])
        u = np.array([rng.uniform(0.005, 0.1), rng.uniform(-0.1, 0.1)])
        xe, me = ex.xdot(x, u)
        xp, mp = el.xdot(x, u)
        # the heading rate and the body-frame velocity agree in sign when they are not tiny
        if abs(xp[2]) > 0.1 and abs(xe[2]) > 0.1:
            assert np.sign(xe[2]) == np.sign(xp[2])
        assert np.linalg.norm(xe[:2] - xp[:2]) < 0.5 * np.linalg.norm(u)
        agree += me == mp
    assert agree > 120  # same mode away from the cone edges


# -- sticking -------------------------------------------------------------------------
@pytest.mark.parametrize("support", ["uniform", "corners"])
@pytest.mark.parametrize("p_y, u", [(0.0, [0.05, 0.03]), (0.015, [0.05, -0.01]), (-0.01, [0.08, 0.0])])
def test_sticking(support, p_y, u):
    ls = LimitSurface(P.with_(mu_p=0.6), support)
    sol = ls.solve_contact(p_y, u)
    assert sol.mode == "stick"
    V, f = sol.V, sol.f
    assert _contact_velocity(V, p_y) == pytest.approx(u, abs=1e-12)
    assert f[0] > 0 and abs(f[1]) <= 0.6 * f[0]
    pts, pr = ls.points, ls.pressures
    # balance: table wrench + pusher wrench = 0
    assert _table_wrench(V, pts, pr, P.mu_g) + _pusher_wrench(f, p_y) == pytest.approx(np.zeros(3), abs=1e-9)
    # power: the pusher's power equals the table's dissipation
    D = sum(P.mu_g * p * math.hypot(V[0] - V[2] * y, V[1] + V[2] * x) for (x, y), p in zip(pts, pr))
    assert f @ np.asarray(u) == pytest.approx(D, rel=1e-10)
    # minimum dissipation over the twists with this contact velocity, by scipy
    def Dline(w):
        Vw = np.array([u[0] + w * p_y, u[1] - w * PX, w])
        return dissipation(Vw, pts, pr, P.mu_g)
    r = minimize_scalar(Dline, bracket=(-3.0, 3.0), tol=1e-12)
    assert V[2] == pytest.approx(r.x, abs=1e-5)


# -- sliding and separation -------------------------------------------------------------
@pytest.mark.parametrize("support", ["uniform", "corners"])
@pytest.mark.parametrize("v_t, mode", [(0.2, "slide_up"), (-0.2, "slide_down")])
def test_sliding(support, v_t, mode):
    ls = LimitSurface(P, support)
    p_y, u = 0.01, np.array([0.05, v_t])
    sol = ls.solve_contact(p_y, u)
    assert sol.mode == mode
    V, f = sol.V, sol.f
    vc = _contact_velocity(V, p_y)
    assert vc[0] == pytest.approx(0.05, abs=1e-12)
    assert sol.p_y_dot == pytest.approx(v_t - vc[1], abs=1e-12)
    assert np.sign(sol.p_y_dot) == np.sign(v_t)  # the pusher slips in the direction it pushes
    assert f[0] > 0 and f[1] == pytest.approx(np.sign(v_t) * P.mu_p * f[0], rel=1e-10)
    assert _table_wrench(V, ls.points, ls.pressures, P.mu_g) + _pusher_wrench(f, p_y) == pytest.approx(
        np.zeros(3), abs=1e-9)
    # the sliding twist is the motion-cone edge: the same for any u on that side (scaled by v_n)
    sol2 = ls.solve_contact(p_y, [0.1, 3 * v_t])
    assert sol2.V == pytest.approx(2 * V, rel=1e-9, abs=1e-12)


def test_separation():
    ex = ExactPlant(P)
    for u in ([0.0, 0.03], [-0.02, -0.01]):
        xd, mode = ex.xdot(np.array([0.1, 0.2, 0.3, 0.01]), u)
        assert mode == "separate"
        assert xd == pytest.approx([0, 0, 0, u[1]], abs=0)


# -- the plant ----------------------------------------------------------------------
def test_xdot_rotates_the_body_twist():
    ex = ExactPlant(P)
    u = np.array([0.05, 0.02])
    x0, m0 = ex.xdot(np.array([0, 0, 0.0, 0.01]), u)
    th = 0.7
    x1, m1 = ex.xdot(np.array([0.3, -0.2, th, 0.01]), u)
    R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    assert m0 == m1 and x1[:2] == pytest.approx(R @ x0[:2], abs=1e-14) and x1[2:] == pytest.approx(x0[2:])


@pytest.mark.parametrize("support", ["uniform", "corners"])
def test_step_consistent_with_xdot(support):
    ex = ExactPlant(P, support)
    x = np.array([0.0, 0.0, 0.1, 0.005])
    u = np.array([0.05, 0.01])
    h = 1e-4
    xd, _ = ex.xdot(x, u)
    r = ex.step(x, u, h, substeps=2)
    assert (r.x - x) / h == pytest.approx(xd, rel=1e-3, abs=1e-6)
    # a curved, time-varying input sequence: finite, and RK4 converges with the sub-steps
    def run(substeps):
        xs = x.copy()
        for k in range(60):
            t = 0.03 * k
            uk = np.array([0.05 + 0.02 * math.sin(2 * t), 0.04 * math.sin(3 * t)])
            res = ex.step(xs, uk, 0.03, substeps=substeps)
            assert not res.diverged and not res.left_face
            xs = res.x
        return xs
    coarse, fine = run(4), run(16)
    assert np.all(np.isfinite(coarse)) and abs(coarse[2]) > 0.05  # it turned
    assert coarse == pytest.approx(fine, abs=2e-4)


def test_step_left_face_and_validation():
    ex = ExactPlant(P)
    r = ex.step(np.array([0, 0, 0, 0.04]), np.array([0.05, 0.3]), 0.1)
    assert r.left_face and r.x[3] > P.b / 2 and r.mode == "slide_up"
    with pytest.raises(ValueError, match="h"):
        ex.step(np.zeros(4), [0.05, 0], 0.0)
    with pytest.raises(ValueError, match="u"):
        ex.step(np.zeros(4), [0.05, math.nan], 0.03)


# -- hostile values -------------------------------------------------------------------
@pytest.mark.parametrize("mu_p", [0.3, 1.0, 2.0])
def test_corner_pivots(mu_p):
    """Inputs whose kinematics make the instantaneous centre a corner support point, and a
    contact exactly on a corner: finite results, and the balance holds with the pivot's
    friction inside its disk."""
    params = P.with_(mu_p=mu_p)
    ex = ExactPlant(params, "corners")
    ls = ex.limit_surface
    pts, pr = ls.points, ls.pressures
    cases = []
    for p_y in (0.02, -0.01, 0.0):
        for xk, yk in pts:
            for om in (-1.0, 1.0):
                u = om * np.array([yk - p_y, PX - xk])  # contact velocity of the rotation about k
                if u[0] > 0:
                    cases.append((p_y, u))
    cases += [(P.b / 2, np.array([0.05, 0.0])), (-P.b / 2, np.array([0.05, 0.04]))]
    for p_y, u in cases:
        xd, mode = ex.xdot(np.array([0, 0, 0, p_y]), u)
        assert np.all(np.isfinite(xd)) and mode in ("stick", "slide_up", "slide_down")
        sol = ls.solve_contact(p_y, u)
        V, f = sol.V, sol.f
        assert f[0] > 0 and abs(f[1]) <= mu_p * f[0] * (1 + 1e-9)
        # residual = friction the pivot (if any) must supply, at most mu_g p_k
        speeds = np.hypot(V[0] - V[2] * pts[:, 1], V[1] + V[2] * pts[:, 0])
        k = int(np.argmin(speeds))
        others = speeds > 1e-12
        res = _table_wrench(V, pts[others], pr[others], P.mu_g) + _pusher_wrench(f, p_y)
        if others.all():
            assert res == pytest.approx(np.zeros(3), abs=1e-9)
        else:
            fk = -res[:2]
            assert np.linalg.norm(fk) <= P.mu_g * pr[k] * (1 + 1e-9)
            assert -res[2] == pytest.approx(pts[k, 0] * fk[1] - pts[k, 1] * fk[0], abs=1e-9)
