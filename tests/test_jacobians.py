"""pscg_linearize against central finite differences of pscg_dynamics.

A_j = df_j/dx and B_j = df_j/du are checked against central differences of the columns
of F from pscg_dynamics; E = dh/dx and D = dh/du against central differences of the
cone rows h(x, u) <= 0 built here from pscg_dynamics' gamma output and u:

    h = [v_t - gamma_t v_n, gamma_b v_n - v_t, gamma_t v_n - v_t + eps, v_t - gamma_b v_n + eps].

G must equal -h and F the dynamics output at the same point.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pushslider_cg.dynamics import model  # noqa: E402
from pushslider_cg.dynamics.params import SliderParams  # noqa: E402

N_POINTS = 200
REL_STEP = 1e-6
RTOL = 1e-6


@pytest.fixture(scope="module")
def funcs():
    return model.functions()


@pytest.fixture(scope="module")
def points():
    rng = np.random.default_rng(4242)
    S, B = [], []
    for _ in range(N_POINTS):
        a, b = rng.uniform(0.05, 0.2, size=2)
        p = SliderParams(mu_p=rng.uniform(0.1, 0.8), a=a, b=b)
        S.append(p.vector())
        B.append(b)
    S = np.array(S).T
    b = np.array(B)
    n = N_POINTS
    X = np.stack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n),
                  rng.uniform(-np.pi, np.pi, n), rng.uniform(-0.5, 0.5, n) * b])
    U = np.stack([rng.uniform(0.005, 0.2, n), rng.uniform(-0.3, 0.3, n)])
    eps = rng.uniform(0.0, 0.01, n)
    return X, U, S, eps


def _modes(F, n):
    """Mapped 4 x 3n output -> [state, mode, sample]."""
    assert F.shape == (4, 3 * n)
    return F.reshape(4, n, 3).transpose(0, 2, 1)


def _blocks(M, n, k):
    """Mapped 4 x (3k)n output of [M_1 M_2 M_3] -> [row, mode, col, sample]."""
    assert M.shape == (4, 3 * k * n)
    return M.reshape(4, n, 3, k).transpose(0, 2, 3, 1)


def _dynamics(funcs, X, U, S):
    n = X.shape[1]
    F, gamma = funcs["pscg_dynamics"].map(n)(X, U, S)
    return _modes(np.array(F), n), np.array(gamma)


def _cone_rows(gamma, U, eps):
    g_t, g_b = gamma
    v_n, v_t = U
    return np.stack([v_t - g_t * v_n, g_b * v_n - v_t, g_t * v_n - v_t + eps,
                     v_t - g_b * v_n + eps])


def _central_differences(funcs, X, U, S, eps, which):
    """d(F columns)/dz and dh/dz by central differences; z = x or u.

    Returns dF [state, mode, k, sample], dh [row, k, sample], step used.
    """
    Z = X if which == "x" else U
    k, n = Z.shape
    step = REL_STEP * np.maximum(1.0, np.abs(Z))
    Zp = np.repeat(Z[:, None, :], k, axis=1)   # [dim, k, n]
    Zm = Zp.copy()
    for i in range(k):
        Zp[i, i] += step[i]
        Zm[i, i] -= step[i]
    Zall = np.concatenate([Zp.reshape(k, k * n), Zm.reshape(k, k * n)], axis=1)
    rep = lambda A: np.tile(A, (1, 2 * k))
    if which == "x":
        Xa, Ua = Zall, rep(U)
    else:
        Xa, Ua = rep(X), Zall
    Sa, ea = rep(S), np.tile(eps, 2 * k)
    F, gamma = _dynamics(funcs, Xa, Ua, Sa)
    h = _cone_rows(gamma, Ua, ea)
    half = k * n
    dz = (2.0 * step).reshape(1, k, n)
    dF = (F[..., :half] - F[..., half:]).reshape(4, 3, k, n) / dz[None]
    dh = (h[:, :half] - h[:, half:]).reshape(4, k, n) / dz
    return dF, dh


@pytest.fixture(scope="module")
def linearized(funcs, points):
    X, U, S, eps = points
    n = X.shape[1]
    A, B, F, E, D, G = [np.array(o) for o in funcs["pscg_linearize"].map(n)(X, U, S, eps)]
    return dict(A=_blocks(A, n, 4), B=_blocks(B, n, 2), F=_modes(F, n),
                E=E.reshape(4, n, 4).transpose(0, 2, 1), D=D.reshape(4, n, 2).transpose(0, 2, 1),
                G=G)


def _assert_close(actual, expected, what):
    scale = np.max(np.abs(expected))
    atol = 1e-8 * max(scale, 1.0)
    err = np.abs(actual - expected)
    tol = atol + RTOL * np.abs(expected)
    bad = err > tol
    assert not bad.any(), (
        f"{what}: {bad.sum()} entries off; worst error {err.max():.3e} "
        f"(index {np.unravel_index(np.argmax(err - tol), err.shape)})")


def test_A_matches_finite_differences(funcs, points, linearized):
    X, U, S, eps = points
    dF, _ = _central_differences(funcs, X, U, S, eps, "x")
    A = linearized["A"]  # [row, mode, col, sample]
    assert np.abs(dF).max() > 1e-2  # not vacuous
    _assert_close(A, dF, "A")


def test_B_matches_finite_differences(funcs, points, linearized):
    X, U, S, eps = points
    dF, _ = _central_differences(funcs, X, U, S, eps, "u")
    assert np.abs(dF).max() > 1e-2
    _assert_close(linearized["B"], dF, "B")


def test_E_matches_finite_differences(funcs, points, linearized):
    X, U, S, eps = points
    _, dh = _central_differences(funcs, X, U, S, eps, "x")
    assert np.abs(dh).max() > 1e-3
    _assert_close(linearized["E"], dh, "E")


def test_D_matches_finite_differences(funcs, points, linearized):
    X, U, S, eps = points
    _, dh = _central_differences(funcs, X, U, S, eps, "u")
    assert np.abs(dh).max() > 1e-1
    _assert_close(linearized["D"], dh, "D")


def test_G_is_minus_h_and_F_is_dynamics(funcs, points, linearized):
    X, U, S, eps = points
    F, gamma = _dynamics(funcs, X, U, S)
    h = _cone_rows(gamma, U, eps)
    np.testing.assert_allclose(linearized["G"], -h, rtol=0, atol=1e-14)
    np.testing.assert_allclose(linearized["F"], F, rtol=0, atol=1e-14)
    # the points cover sticking and both sliding regions (h rows of either sign)
    assert (h[0] > 0).any() and (h[1] > 0).any() and ((h[0] <= 0) & (h[1] <= 0)).any()


def test_single_call_layout(funcs):
    """Unmapped call: the A/B block layout [A1 A2 A3] agrees with the mapped reshaping."""
    p = SliderParams()
    x, u = np.array([0.1, -0.2, 0.4, 0.01]), np.array([0.05, 0.02])
    A, B, F, E, D, G = [np.array(o) for o in funcs["pscg_linearize"](x, u, p.vector(), 0.005)]
    assert A.shape == (4, 12) and B.shape == (4, 6) and F.shape == (4, 3)
    assert E.shape == (4, 4) and D.shape == (4, 2) and G.shape in ((4, 1), (4,))
    dF, _ = _central_differences(funcs, x[:, None], u[:, None], p.vector()[:, None],
                                 np.array([0.005]), "x")
    for j in range(3):
        _assert_close(A[:, 4 * j:4 * j + 4], dF[:, j, :, 0], f"A_{j + 1}")
    dF, _ = _central_differences(funcs, x[:, None], u[:, None], p.vector()[:, None],
                                 np.array([0.005]), "u")
    for j in range(3):
        _assert_close(B[:, 2 * j:2 * j + 2], dF[:, j, :, 0], f"B_{j + 1}")
