"""Identification of the limit-surface length c = m_max / f_max (and the pusher friction mu_p)
from data: the least-squares fit of the model's one-step prediction to observed next states.

Data are ``Samples``: (x_k, u_k, x_{k+1}, h_k) with a group (a push, or a block of a long
trajectory) per sample.  Three sources:

* the project's own ``trajectory.csv`` (``python -m pushslider_cg.run``): columns
  ``t, x, y, theta, p_y, v_n, v_t`` (more are ignored; ``plant_mode`` "separate" rows are
  dropped).  Row k holds the true state at t_k and the input held over [t_k, t_{k+1});
  sample k pairs it with row k + 1;
* a robot log (``ROBOT_COLUMNS``): ``t`` [s], the slider pose ``x, y`` [m] and ``theta`` [rad]
  (or ``theta_deg`` [deg]) in the world frame, and the pusher position ``pusher_x, pusher_y``
  [m] in the world frame (its centre or its contact point: the tangential coordinate is the
  same); optional ``contact`` (1 / 0: samples with 0 at either end are dropped) and ``push``
  (an experiment id; rows of one push are one group).  Converted by finite differences:
  p_y,k = (P_k - C_k) . e_y(theta_k), and the pusher velocity in the slider frame
  u_k = R(theta_mid)^T (P_{k+1} - P_k) / (t_{k+1} - t_k), theta_mid the mean of the two
  headings (the model holds u in the body frame while the body turns).  Samples with
  v_n <= 0 (not pushing) and time gaps (> 1.5 x the median period) are dropped;
* ``probe_pushes``: scripted pushes u = [v_n, v_t] held for ``duration`` from several p_y0 on
  any plant with ``step(x, u, h)`` (the quasi-static Plant, the ExactPlant, MuJoCo).

The fit (``identify``): the model's hybrid dynamics (``dynamics/model.py``, the motion cone
decides stick / slide) integrated over each h_k by RK4, as a CasADi function mapped over all
samples with its exact Jacobian in (c, mu_p).  Residuals x_{k+1} - x_hat_{k+1}(c, mu_p) of the
four state components, each divided by its scale (the RMS of that component's residual at a
first fit: a feasible weighted least squares), minimised by ``scipy.optimize.least_squares``
within bounds; samples whose residual is beyond ``OUTLIER_SIGMA`` robust standard deviations
(e.g. a scripted perturbation or a disturbance push between two ticks) are dropped and the fit
repeated.  Theta increments carry the information on c (the turn rate is V = L G f with
L = diag(1, 1, 1 / c^2)); only sliding samples carry mu_p (the cone edge sets the contact
velocity and the p_y drift): without samples that slide under the fitted model, mu_p is reported
as not identified and kept at the prior.

Intervals (95 %): from the Jacobian, sigma^2 (J'J)^-1 with sigma^2 the residual variance, which
assumes independent residuals, and from a bootstrap over groups (pushes resampled with
replacement, ``bootstrap`` refits, the 2.5 / 97.5 percentiles), which keeps the correlation of
residuals within a push and the push-to-push spread of a model that does not fit exactly: the
one to quote when the plant is not the model (the Jacobian interval is then far too narrow).
"""
from __future__ import annotations

import json

import csv
import io
import math
from dataclasses import dataclass, field

import numpy as np

from ..dynamics.params import SLIDER_KEYS, SliderParams

__all__ = ["RUN_COLUMNS", "ROBOT_COLUMNS", "MIN_SAMPLES", "IdentificationError", "Samples", "samples_from_csv",
           "probe_pushes", "OneStepModel", "Estimate", "Identification", "identify", "open_loop_error",
           "to_toml", "robot_log_csv"]

RUN_COLUMNS = ("t", "x", "y", "theta", "p_y", "v_n", "v_t")
ROBOT_COLUMNS = ("t", "x", "y", "theta", "pusher_x", "pusher_y")
MIN_SAMPLES = 20
OUTLIER_SIGMA = 8.0
PARAMS = ("c", "mu_p")
COMPONENTS = ("x", "y", "theta", "p_y")
_FLOOR = np.array([1e-7, 1e-7, 1e-6, 1e-7])  # smallest residual scales (m, m, rad, m)


class IdentificationError(ValueError):
    """A one-line reason why the data cannot be used (the command's exit 2)."""


# ----------------------------------------------------------------------------
# data
# ----------------------------------------------------------------------------
@dataclass
class Samples:
    """One-step samples: x0, x1 (n, 4) [x m, y m, theta rad, p_y m], u (n, 2) [v_n, v_t] m/s held
    over h (n,) s, group (n,) int (a push or a block), slide (n,) bool (the plant reported sliding,
    where known), source (what they came from)."""

    x0: np.ndarray
    u: np.ndarray
    x1: np.ndarray
    h: np.ndarray
    group: np.ndarray
    slide: np.ndarray | None = None
    source: str = ""

    def __len__(self) -> int:
        return len(self.h)

    @property
    def n_groups(self) -> int:
        return len(np.unique(self.group))

    def subset(self, keep) -> "Samples":
        keep = np.asarray(keep)
        return Samples(self.x0[keep], self.u[keep], self.x1[keep], self.h[keep], self.group[keep],
                       None if self.slide is None else self.slide[keep], self.source)

    def windows(self, horizon: int) -> "Samples":
        """Samples of ``horizon`` consecutive periods each (x0 of the first, x1 of the last, u (n, 2H),
        h (n, H)), every start k whose next horizon - 1 samples chain on (same group, x0 = the x1
        before); horizon 1: self."""
        H = int(horizon)
        if H <= 1:
            return self
        n = len(self)
        link = np.zeros(n, bool)  # sample i + 1 continues sample i
        link[:-1] = (self.group[1:] == self.group[:-1]) & np.all(self.x0[1:] == self.x1[:-1], axis=1)
        run = np.zeros(n + 1, int)  # number of links from i onwards
        for i in range(n - 1, -1, -1):
            run[i] = run[i + 1] + 1 if link[i] else 0
        starts = np.where(run[:n] >= H - 1)[0]
        idx = starts[:, None] + np.arange(H)[None, :]
        slide = None if self.slide is None else np.any(self.slide[idx], axis=1)
        return Samples(self.x0[starts], self.u[idx].reshape(len(starts), 2 * H), self.x1[idx[:, -1]],
                       self.h[idx], self.group[starts], slide, self.source)

    @staticmethod
    def concat(parts: list["Samples"], source: str = "") -> "Samples":
        off, groups = 0, []
        for p in parts:
            _, g = np.unique(p.group, return_inverse=True)
            groups.append(g + off)
            off += p.n_groups
        slide = None if any(p.slide is None for p in parts) else np.concatenate([p.slide for p in parts])
        return Samples(*(np.concatenate([getattr(p, k) for p in parts]) for k in ("x0", "u", "x1", "h")),
                       np.concatenate(groups), slide, source)


def _floats(rows, name: str, where: str) -> np.ndarray:
    out = np.empty(len(rows))
    for i, r in enumerate(rows):
        try:
            out[i] = float(r[name])
        except (TypeError, ValueError):
            raise IdentificationError(f"{where}: column {name!r}, data row {i + 1}: not a number: {r[name]!r}") from None
    return out


def _blocks(t: np.ndarray, block_s: float) -> np.ndarray:
    return np.floor((t - t[0]) / block_s + 1e-9).astype(int)


def samples_from_csv(text: str, slider: SliderParams | None = None, block_s: float = 1.0,
                     where: str = "CSV") -> Samples:
    """Samples from a trajectory CSV (the run's trajectory.csv or a robot log, told apart by
    their columns; see the module docstring).  IdentificationError on missing columns or
    values that are not numbers.  Long runs are cut into groups of ``block_s`` seconds."""
    slider = slider or SliderParams()
    reader = csv.DictReader(io.StringIO(text))
    if not reader.fieldnames:
        raise IdentificationError(f"{where}: empty file (no header row)")
    reader.fieldnames = [(f or "").strip().lower() for f in reader.fieldnames]
    cols = set(reader.fieldnames)
    rows = [r for r in reader if any((v or "").strip() for v in r.values() if isinstance(v, str))]
    if {"p_y", "v_n", "v_t"} <= cols or not ({"pusher_x", "pusher_y"} & cols):
        missing = [c for c in RUN_COLUMNS if c not in cols]
        if missing:
            raise IdentificationError(
                f"{where}: missing column(s) {', '.join(missing)}: a run's trajectory.csv needs "
                f"{', '.join(RUN_COLUMNS)}; a robot log needs {', '.join(ROBOT_COLUMNS)} (theta or theta_deg)")
        return _run_samples(rows, block_s, where)
    need = [c for c in ROBOT_COLUMNS if c not in cols and not (c == "theta" and "theta_deg" in cols)]
    if need:
        raise IdentificationError(f"{where}: missing column(s) {', '.join(need)} of a robot log "
                                  f"(needs {', '.join(ROBOT_COLUMNS)}; theta [rad] or theta_deg [deg])")
    return _robot_samples(rows, slider, block_s, where)


def _run_samples(rows, block_s: float, where: str) -> Samples:
    if len(rows) < 2:
        raise IdentificationError(f"{where}: {len(rows)} data row(s); at least {MIN_SAMPLES + 1} are needed")
    t = _floats(rows, "t", where)
    X = np.column_stack([_floats(rows, k, where) for k in ("x", "y", "theta", "p_y")])
    U = np.column_stack([_floats(rows, k, where) for k in ("v_n", "v_t")])
    mode = np.array([(r.get("plant_mode") or "").strip() for r in rows])
    dt = np.diff(t)
    ok = dt > 0
    if ok.any():
        ok &= dt < 1.5 * np.median(dt[dt > 0])
    ok &= U[:-1, 0] > 0
    ok &= mode[:-1] != "separate"
    ok &= np.all(np.isfinite(X[:-1]), axis=1) & np.all(np.isfinite(X[1:]), axis=1) & np.all(np.isfinite(U[:-1]), axis=1)
    slide = np.char.startswith(mode[:-1].astype(str), "slide") if any(mode) else None
    s = Samples(X[:-1], U[:-1], X[1:], dt, _blocks(t[:-1], block_s), slide, where)
    return s.subset(ok)


def _robot_samples(rows, slider: SliderParams, block_s: float, where: str) -> Samples:
    if len(rows) < 2:
        raise IdentificationError(f"{where}: {len(rows)} data row(s); at least {MIN_SAMPLES + 1} are needed")
    t = _floats(rows, "t", where)
    theta = _floats(rows, "theta", where) if "theta" in rows[0] else np.radians(_floats(rows, "theta_deg", where))
    C = np.column_stack([_floats(rows, "x", where), _floats(rows, "y", where)])
    P = np.column_stack([_floats(rows, "pusher_x", where), _floats(rows, "pusher_y", where)])
    push = _floats(rows, "push", where) if "push" in rows[0] else np.zeros(len(rows))
    contact = _floats(rows, "contact", where) > 0.5 if "contact" in rows[0] else np.ones(len(rows), bool)
    # unwrap theta within each push
    for p in np.unique(push):
        m = push == p
        theta[m] = np.unwrap(theta[m])
    ey = np.column_stack([-np.sin(theta), np.cos(theta)])
    p_y = np.einsum("ij,ij->i", P - C, ey)
    X = np.column_stack([C, theta, p_y])
    dt = np.diff(t)
    th_mid = 0.5 * (theta[:-1] + theta[1:])
    dP = np.diff(P, axis=0) / np.where(dt > 0, dt, np.inf)[:, None]
    cm, sm = np.cos(th_mid), np.sin(th_mid)
    U = np.column_stack([cm * dP[:, 0] + sm * dP[:, 1], -sm * dP[:, 0] + cm * dP[:, 1]])
    ok = (dt > 0) & (push[:-1] == push[1:]) & contact[:-1] & contact[1:]
    if ok.any():
        ok &= dt < 1.5 * np.median(dt[ok])
    ok &= U[:, 0] > 0
    ok &= np.all(np.isfinite(X[:-1]), axis=1) & np.all(np.isfinite(X[1:]), axis=1) & np.all(np.isfinite(U), axis=1)
    # groups: each push, cut into blocks of block_s
    _, pid = np.unique(push[:-1], return_inverse=True)
    blk = np.zeros(len(dt), int)
    for p in np.unique(pid):
        m = pid == p
        blk[m] = _blocks(t[:-1][m], block_s)
    group = pid * (int(blk.max()) + 1) + blk
    s = Samples(X[:-1], U, X[1:], dt, group, None, where)
    return s.subset(ok)


def robot_log_csv(samples_per_push: list, slider: SliderParams, pusher_radius: float = 0.0) -> str:
    """A robot log (``ROBOT_COLUMNS`` + push, contact) of pushes given as (t (K,), X (K, 4)) arrays:
    the pusher position is the contact point the state's p_y puts on the face (r = 0); r > 0 puts
    a centre rigidly r off the face, whose velocity is then not the model's u (by omega r)."""
    out = io.StringIO()
    w = csv.writer(out)
    w.writerow([*ROBOT_COLUMNS, "contact", "push"])
    for i, (t, X) in enumerate(samples_per_push):
        for tk, x in zip(t, X):
            c, s = math.cos(x[2]), math.sin(x[2])
            bx, by = -0.5 * slider.a - pusher_radius, x[3]
            w.writerow([f"{tk:.6f}", f"{x[0]:.9g}", f"{x[1]:.9g}", f"{x[2]:.9g}",
                        f"{x[0] + c * bx - s * by:.9g}", f"{x[1] + s * bx + c * by:.9g}", 1, i])
    return out.getvalue()


def probe_pushes(plant, p_y0s=(-0.02, 0.0, 0.02), v_ts=(-0.05, -0.025, 0.0, 0.025, 0.05), v_n: float = 0.05,
                 duration: float = 1.0, h: float = 0.03, substeps: int = 10, noise_std=None, seed: int = 0,
                 progress=None) -> tuple[Samples, list]:
    """Scripted pushes u = [v_n, v_t] held for ``duration`` s from x0 = [0, 0, 0, p_y0] on ``plant``
    (``reset(x)`` first when it has one: each push starts at rest), every combination of p_y0s and
    v_ts; the measured state every h.  ``noise_std`` (4,) [m, m, rad, m] adds Gaussian measurement
    noise.  Returns (Samples, [(t (K,), X (K, 4)) per push]).  A push ends early when the contact
    leaves the face or is lost."""
    rng = np.random.default_rng(seed)
    noise = None if noise_std is None else np.asarray(noise_std, float)
    parts, logs = [], []
    n_steps = max(1, int(round(duration / h)))
    combos = [(p, v) for p in p_y0s for v in v_ts]
    for i, (p_y0, v_t) in enumerate(combos):
        x = np.array([0.0, 0.0, 0.0, float(p_y0)])
        u = np.array([float(v_n), float(v_t)])
        if hasattr(plant, "reset"):
            plant.reset(x)
        X, slide = [x.copy()], []
        for _ in range(n_steps):
            r = plant.step(x, u, h, substeps)
            if r.diverged or r.left_face or r.mode == "separate":
                break
            x = r.x
            X.append(x.copy())
            slide.append(r.mode.startswith("slide"))
        X = np.array(X)
        if noise is not None:
            X = X + rng.normal(size=X.shape) * noise
        t = h * np.arange(len(X))
        logs.append((t, X))
        k = len(X) - 1
        if k > 0:
            parts.append(Samples(X[:-1], np.tile(u, (k, 1)), X[1:], np.full(k, h), np.full(k, i), np.array(slide)))
        if progress:
            progress(i + 1, len(combos))
    if not parts:
        raise IdentificationError("no probe push produced a sample (every push lost the contact at once)")
    return Samples.concat(parts, "probe pushes"), logs


# ----------------------------------------------------------------------------
# the model's one-step prediction
# ----------------------------------------------------------------------------
class OneStepModel:
    """x_{k+H} = Phi(x_k, u_k..u_{k+H-1}, h_k..; c, mu_p): RK4 over each h of the model's hybrid
    dynamics (``model.hybrid_dynamics``), ``ceil(h / max_dt)`` sub-steps, H = ``horizon`` periods
    (1: the one-step prediction), and its Jacobian in (c, mu_p); mapped over many samples by
    CasADi.  ``a`` is the slider's length (p_x = -a/2).  Inputs: U (n, 2H), periods (n, H)."""

    def __init__(self, a: float, h: float, max_dt: float = 0.0075, horizon: int = 1):
        import casadi as ca

        from ..dynamics import model

        self.a = float(a)
        self.horizon = int(horizon)
        self.substeps = max(1, int(math.ceil(h / max_dt - 1e-9)))
        H = self.horizon
        x, u, p, hh = ca.SX.sym("x", 4), ca.SX.sym("u", 2 * H), ca.SX.sym("p", 2), ca.SX.sym("h", H)
        s = ca.vertcat(p[0], p[1], self.a)
        z = x
        for j in range(H):
            uj = u[2 * j:2 * j + 2]
            f = lambda zz: model.hybrid_dynamics(zz, uj, s)[0]  # noqa: E731
            dt = hh[j] / self.substeps
            for _ in range(self.substeps):
                k1 = f(z)
                k2 = f(z + 0.5 * dt * k1)
                k3 = f(z + 0.5 * dt * k2)
                k4 = f(z + dt * k3)
                z = z + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        code = model.hybrid_dynamics(x, u[0:2], s)[1]
        self._f = ca.Function("phi", [x, u, p, hh], [z])
        self._fj = ca.Function("phi_jac", [x, u, p, hh], [z, ca.jacobian(z, p), code])
        self._maps: dict = {}

    def _mapped(self, n: int, jac: bool):
        key = (n, jac)
        if key not in self._maps:
            self._maps[key] = (self._fj if jac else self._f).map(n)
        return self._maps[key]

    def predict(self, X0, U, p, H):
        """x_hat (n, 4) for states X0 (n, 4), inputs U (n, 2), parameters p = (c, mu_p), periods H (n,)."""
        n = len(H)
        r = self._mapped(n, False)(np.asarray(X0).T, np.asarray(U).T, np.asarray(p, float),
                                   np.asarray(H, float).reshape(n, -1).T)
        return np.asarray(r).T

    def predict_jac(self, X0, U, p, H):
        """(x_hat (n, 4), d x_hat / d(c, mu_p) (n, 4, 2), model mode code at x0 (n,): 1 stick, 2-3 slide)."""
        n = len(H)
        z, J, code = self._mapped(n, True)(np.asarray(X0).T, np.asarray(U).T, np.asarray(p, float),
                                           np.asarray(H, float).reshape(n, -1).T)
        J = np.asarray(J).reshape(4, n, 2).transpose(1, 0, 2)
        return np.asarray(z).T, J, np.asarray(code).ravel()


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def _residuals(model: OneStepModel, S: Samples, p, jac: bool = False):
    if jac:
        z, J, code = model.predict_jac(S.x0, S.u, p, S.h)
    else:
        z = model.predict(S.x0, S.u, p, S.h)
    r = S.x1 - z
    r[:, 2] = _wrap(r[:, 2])
    return (r, -J, code) if jac else r


# ----------------------------------------------------------------------------
# the fit
# ----------------------------------------------------------------------------
@dataclass
class Estimate:
    """One parameter: value, the Jacobian 95 % interval, the bootstrap 95 % interval (or None),
    whether the data identified it (else the prior was kept) and why not."""

    name: str
    value: float
    prior: float
    jacobian_ci: tuple | None = None
    bootstrap_ci: tuple | None = None
    identified: bool = True
    note: str = ""

    @property
    def ci(self) -> tuple | None:
        """The interval to quote: the bootstrap's when there is one, else the Jacobian's."""
        return self.bootstrap_ci or self.jacobian_ci


@dataclass
class Identification:
    """What ``identify`` found: estimates (c, mu_p), residual RMS per state component before (the
    prior model) and after (the fit), and the counts behind them."""

    estimates: dict
    prior: SliderParams
    rms_before: np.ndarray
    rms_after: np.ndarray
    n_samples: int
    n_groups: int
    n_outliers: int
    n_slide_observed: int | None
    n_slide_model: int
    bootstrap: int
    scales: np.ndarray
    source: str = ""
    boot_values: np.ndarray | None = field(default=None, repr=False)
    horizon: int = 1

    def params(self) -> SliderParams:
        """The prior slider with the estimates in force."""
        return self.prior.with_(**{k: e.value for k, e in self.estimates.items()})

    def lines(self) -> list[str]:
        win = "samples" if self.horizon == 1 else f"windows of {self.horizon} periods"
        out = [f"data: {self.source}: {self.n_samples} {win} in {self.n_groups} groups"
               + (f", {self.n_outliers} outlier(s) dropped" if self.n_outliers else "")
               + (f"; sliding: {self.n_slide_observed} observed, {self.n_slide_model} by the fitted model"
                  if self.n_slide_observed is not None else f"; sliding by the fitted model: {self.n_slide_model}")]
        for k, e in self.estimates.items():
            unit = " m" if k == "c" else ""
            if not e.identified:
                out.append(f"{k:5s} = {e.value:.5g}{unit}  not identified ({e.note}); the prior is kept")
                continue
            parts = []
            if e.bootstrap_ci:
                parts.append(f"bootstrap [{e.bootstrap_ci[0]:.5g}, {e.bootstrap_ci[1]:.5g}]")
            if e.jacobian_ci:
                parts.append(f"Jacobian [{e.jacobian_ci[0]:.5g}, {e.jacobian_ci[1]:.5g}]")
            out.append(f"{k:5s} = {e.value:.5g}{unit}  95 %: {', '.join(parts)}  (prior {e.prior:.5g}{unit})"
                       + (f"; {e.note}" if e.note else ""))
        fmt = lambda r: (f"x {r[0] * 1e3:.4f} mm, y {r[1] * 1e3:.4f} mm, theta {math.degrees(r[2]):.4f} deg, "  # noqa: E731
                         f"p_y {r[3] * 1e3:.4f} mm")
        what = "one-step" if self.horizon == 1 else f"{self.horizon}-step"
        out.append(f"{what} residual RMS, prior model: {fmt(self.rms_before)}")
        out.append(f"{what} residual RMS, fitted:      {fmt(self.rms_after)}")
        return out


def _rms(r, w=None):
    if w is None:
        return np.sqrt(np.mean(r**2, axis=0))
    return np.sqrt(np.sum(w[:, None] * r**2, axis=0) / np.sum(w))


def _solve(model, S, p0, free, scales, bounds, weights=None, tol=1e-10):
    """least_squares over the free parameters (mask over PARAMS) with per-sample weights."""
    from scipy.optimize import least_squares

    p_full = np.array(p0, float)
    sw = np.ones(len(S)) if weights is None else np.sqrt(weights)
    cache: dict = {}

    def evaluate(q):
        key = q.tobytes()
        if key not in cache:
            cache.clear()
            p = p_full.copy()
            p[free] = q
            r, J, code = _residuals(model, S, p, jac=True)
            rr = (r / scales) * sw[:, None]
            JJ = (J[:, :, free] / scales[None, :, None]) * sw[:, None, None]
            cache[key] = (rr.ravel(), JJ.reshape(-1, int(free.sum())), code)
        return cache[key]

    lo, hi = bounds[0][free], bounds[1][free]
    q0 = np.clip(p_full[free], lo + 1e-9, hi - 1e-9)
    res = least_squares(lambda q: evaluate(q)[0], q0, jac=lambda q: evaluate(q)[1], bounds=(lo, hi),
                        x_scale=np.abs(q0), method="trf", xtol=tol, ftol=tol, gtol=tol, max_nfev=100)
    p = p_full.copy()
    p[free] = res.x
    r, J, code = evaluate(res.x)
    return p, r, J, code


def identify(samples: Samples, prior: SliderParams | None = None, fit=PARAMS, bootstrap: int = 200,
             seed: int = 0, min_slide: int = 5, progress=None, horizon: int = 1) -> Identification:
    """Fit ``fit`` (a subset of ("c", "mu_p")) to the samples; the rest of the slider, and the
    start and the fixed values, from ``prior``.  ``horizon`` H > 1 fits the H-step prediction
    (every window of H chained samples) instead of the one-step one: it averages the plant's
    fast ringing out of the regressors.  IdentificationError when there are too few samples."""
    prior = prior or SliderParams()
    fit = tuple(fit)
    bad = [k for k in fit if k not in PARAMS]
    if bad or not fit:
        raise IdentificationError(f"can fit {' and '.join(PARAMS)}, got {list(fit)!r}")
    if len(samples) < MIN_SAMPLES:
        raise IdentificationError(f"too few samples: {len(samples)} usable (pushing, in contact); "
                                  f"at least {MIN_SAMPLES} are needed")
    n_one_step = len(samples)
    samples = samples.windows(horizon)
    if len(samples) < MIN_SAMPLES:
        raise IdentificationError(f"too few samples: {len(samples)} windows of {horizon} chained periods "
                                  f"(from {n_one_step} samples); at least {MIN_SAMPLES} are needed")
    model = OneStepModel(prior.a, float(np.max(samples.h)), horizon=horizon)
    p_prior = np.array([prior.c, prior.mu_p])
    L = 0.5 * math.hypot(prior.a, prior.b)
    bounds = (np.array([0.05 * L, 0.01]), np.array([2.0 * L, 3.0]))
    free = np.array([k in fit for k in PARAMS])

    r0 = _residuals(model, samples, p_prior)
    rms_before = _rms(r0)
    scales = np.maximum(rms_before, _FLOOR)
    S = samples
    # 1: a first fit with the prior's residual scales; 2: the scales of its residuals, outliers out
    # mu_p moves the prediction only where the model slides: start also from lower values of it
    starts = [p_prior] + ([p_prior * [1.0, f] for f in (0.6, 0.35)] if free[1] else [])
    p, r = min((_solve(model, S, p0, free, scales, bounds)[:2] for p0 in starts), key=lambda pr: float(pr[1] @ pr[1]))
    raw = _residuals(model, S, p)
    med = np.median(raw, axis=0)
    mad = np.maximum(1.4826 * np.median(np.abs(raw - med), axis=0), _FLOOR)
    outlier = np.any(np.abs(raw - med) > OUTLIER_SIGMA * mad, axis=1)
    if outlier.mean() > 0.2:  # a model that does not fit: no sample is an outlier
        outlier[:] = False
    S = samples.subset(~outlier)
    if len(S) < MIN_SAMPLES:
        raise IdentificationError(f"too few samples: {len(S)} left after dropping outliers")
    scales = np.maximum(_rms(_residuals(model, S, p)), _FLOOR)
    p, r, J, code = _solve(model, S, p, free, scales, bounds)

    notes = {k: "" for k in PARAMS}
    identified = {k: k in fit for k in PARAMS}
    n_slide_model = int(np.sum(code >= 2))
    if free[1] and n_slide_model < min_slide:  # mu_p: only sliding carries it
        free = free.copy()
        free[1] = False
        identified["mu_p"] = False
        notes["mu_p"] = f"{n_slide_model} sample(s) slide under the fitted model, fewer than {min_slide}"
        p[1] = p_prior[1]
        if free.any():
            p, r, J, code = _solve(model, S, p, free, scales, bounds)
            n_slide_model = int(np.sum(code >= 2))
    raw = _residuals(model, S, p)
    rms_after = _rms(raw)

    # Jacobian interval: sigma^2 (J'J)^-1 on the weighted residuals
    jac_ci = {}
    if free.any():
        dof = max(r.size - int(free.sum()), 1)
        s2 = float(r @ r) / dof
        try:
            cov = s2 * np.linalg.inv(J.T @ J)
            sd = np.sqrt(np.maximum(np.diag(cov), 0.0))
        except np.linalg.LinAlgError:
            sd = np.full(int(free.sum()), np.inf)
        for j, k in enumerate(np.array(PARAMS)[free]):
            i = PARAMS.index(k)
            jac_ci[k] = (p[i] - 1.96 * sd[j], p[i] + 1.96 * sd[j])

    # bootstrap over groups
    boot_ci, boot = {}, None
    G = np.unique(S.group)
    n_boot = int(bootstrap) if free.any() else 0
    if n_boot > 0 and len(G) >= 5:
        rng = np.random.default_rng(seed)
        gi = np.searchsorted(G, S.group)
        boot = np.empty((n_boot, len(PARAMS)))
        for b in range(n_boot):
            counts = np.bincount(rng.integers(0, len(G), len(G)), minlength=len(G))
            w = counts[gi].astype(float)
            keep = w > 0
            pb, *_ = _solve(model, S.subset(keep), p, free, scales, bounds, w[keep], tol=1e-7)
            boot[b] = pb
            if progress:
                progress(b + 1, n_boot)
        for k in np.array(PARAMS)[free]:
            i = PARAMS.index(k)
            boot_ci[k] = tuple(float(v) for v in np.percentile(boot[:, i], [2.5, 97.5]))
    elif n_boot > 0:
        for k in np.array(PARAMS)[free]:
            notes[k] = f"no bootstrap: {len(G)} group(s), at least 5 are needed"

    estimates = {}
    for i, k in enumerate(PARAMS):
        if k not in fit:
            continue
        note = notes[k]
        if identified[k] and (np.isclose(p[i], bounds[0][i]) or np.isclose(p[i], bounds[1][i])):
            note = (note + "; " if note else "") + f"at the bound of the search [{bounds[0][i]:.3g}, {bounds[1][i]:.3g}]"
        estimates[k] = Estimate(k, float(p[i]), float(p_prior[i]), jac_ci.get(k), boot_ci.get(k), identified[k], note)
    n_slide_obs = None if S.slide is None else int(np.sum(S.slide))
    return Identification(estimates, prior, rms_before, rms_after, len(S), S.n_groups, int(outlier.sum()),
                          n_slide_obs, n_slide_model, n_boot if boot is not None else 0, scales,
                          samples.source, boot, int(horizon))


# ----------------------------------------------------------------------------
# open-loop check and output
# ----------------------------------------------------------------------------
def open_loop_error(samples: Samples, prior: SliderParams, c_values, mu_p: float | None = None) -> np.ndarray:
    """For each c: the open-loop prediction error of the groups (each simulated from its first
    state with its recorded inputs, the model at (c, mu_p)), as rows [position RMS m, theta RMS
    rad, final position error m (mean over groups), final theta error rad (mean)].  For pushes
    (a group is cut where its samples do not chain), e.g. ``probe_pushes``."""
    mu_p = prior.mu_p if mu_p is None else mu_p
    model = OneStepModel(prior.a, float(np.max(samples.h)))
    # chains of contiguous samples (x0 of one is x1 of the one before) within a group
    new = np.ones(len(samples), bool)
    new[1:] = (samples.group[1:] != samples.group[:-1]) | np.any(samples.x0[1:] != samples.x1[:-1], axis=1)
    chain = np.cumsum(new)
    G = np.unique(chain)
    idx = [np.where(chain == g)[0] for g in G]
    K = max(len(i) for i in idx)
    out = []
    for c in np.atleast_1d(c_values):
        Z = np.array([samples.x0[i[0]] for i in idx])
        sq_pos, sq_th, n = 0.0, 0.0, 0
        final_pos, final_th = np.zeros(len(G)), np.zeros(len(G))
        for k in range(K):
            act = np.array([k < len(i) for i in idx])
            rows = np.array([i[k] for i, a in zip(idx, act) if a])
            Z[act] = model.predict(Z[act], samples.u[rows], (c, mu_p), samples.h[rows])
            e = samples.x1[rows] - Z[act]
            e[:, 2] = _wrap(e[:, 2])
            sq_pos += float(np.sum(e[:, 0] ** 2 + e[:, 1] ** 2))
            sq_th += float(np.sum(e[:, 2] ** 2))
            n += len(rows)
            final_pos[act] = np.hypot(e[:, 0], e[:, 1])
            final_th[act] = np.abs(e[:, 2])
        out.append([math.sqrt(sq_pos / n), math.sqrt(sq_th / n), final_pos.mean(), final_th.mean()])
    return np.array(out)


def to_toml(result: Identification, command: str = "") -> str:
    """A ``[model]`` section (the slider keys, the estimates in force) that ``--config`` reads,
    with the intervals and the data as comments."""
    lines = ["# the model's slider identified from data by python -m pushslider_cg.identify"
             + (f":\n#   {command}" if command else "")]
    lines += [f"# {line}" for line in result.lines()]
    lines += ["", "[model]"]
    params = result.params()
    for k in SLIDER_KEYS:
        v = getattr(params, k)
        e = result.estimates.get(k)
        if e is not None and e.identified:
            ci = e.ci
            lines.append(f"{k} = {float(f'{v:.6g}')!r}"
                         + (f"  # identified, 95 % [{ci[0]:.5g}, {ci[1]:.5g}]" if ci else "  # identified"))
        elif e is not None:
            lines.append(f"{k} = {v!r}  # not identified ({e.note}): the prior")
        elif v is None:  # an unset optional key (the vertices of a named shape): its default applies
            continue
        else:
            lines.append(f"{k} = {json.dumps(v) if isinstance(v, (str, tuple, list)) else repr(v)}  # assumed")
    return "\n".join(lines) + "\n"
