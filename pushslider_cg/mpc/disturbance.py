"""The motion the model lacks, estimated from the measured motion: integral action for the FOM.

The estimate of c (``adaptation.CEstimator``) fixes a wrong parameter; a wrong *shape* of the
limit surface it cannot fix.  A box resting on its four corners turns at a different rate than
the ellipsoid of any c predicts (more so off the face's centre), so on a steady turn the model's
prediction misses the measured motion by a steady amount, and an MPC without integral action
turns that into a steady tracking offset.  Offset-free MPC (Pannocchia & Rawlings 2003; Maeder,
Borrelli & Morari 2009) adds a disturbance to the prediction model, estimates it from the
measurements, and predicts with it; the offset goes.

The disturbance here is the model's error per push.  The motion is quasi-static, so the error
of a period is linear in the push (a nominal at rest must predict no drift), and it depends on
where the contact is.  In the slider's frame (rows: along the push, across it, the turn):

    e = D phi,   phi = [v_n, v_t, v_n p_y]                               (D: 3 x 3)

A slider symmetric about the pushing line (a rectangle on a symmetric support) pushed straight
at the face's centre goes straight in every plant and in the model: the across and turn errors
are odd in (v_t, p_y), the along error even.  The prior says so (the entries symmetry forbids
have a tight prior, ``symmetry_std``), so a turn learnt on a curve does not make a straight central
push predict one (with one error per metre pushed, a targets run counter-steered on its straight
run-in and stopped 2.3 mm beside its goal); data that contradict it (an asymmetric shape) move
them anyway.

``PushErrorObserver`` estimates D by recursive least squares, one row at a time (a 3 x 3
information matrix per row, solved together), from the body-frame difference between the measured motion of a
period and the model's prediction for the input applied (one RK4 period of the hybrid dynamics),
with forgetting over ``time_s`` pulled back towards the prior (as ``CEstimator``).  Periods
without a push (v_n below ``min_push``: separation, relocation) teach nothing; a residual above
``outlier`` characteristic units (a push, a re-contact) is skipped; so is a period whose contact
slid along the face by more than ``slip_max``, in the plant or in the model's prediction: D is the
error of the sticking motion (a sliding period's error is the friction cone's, mu_p's, and where
the plant slides and the model sticks another mode's: on MuJoCo a first push from a face's end
slid, its samples made D predict nonsense at the other end of the face, and the MPC lost the
contact);
the first ``warmup`` periods of a push (its dynamic transient) too; D is bounded (``bound``).  The FOM adds R(theta) D phi to
every mode's f over the horizon, in its value and in B (``HorizonData.set_disturbance``).

Real sensors are noisy and real actuators late; three rules keep either from being learnt as an
error of the model (with 0.3 mm / 0.3 deg of sensor noise and one tick of actuation delay, one
period's samples made the line sweep's runs end up to 11 mm and 66 deg off: a delay-induced
chatter in v_t, regressed on the input that was not yet applied, reads as a reversed turn per
v_t):
* a sample is the sum of ``window`` consecutive periods (5): the sensor's noise telescopes (the
  sum of the differences is the difference of two readings) while the motion adds up, and a late
  input's error enters only at the window's ends;
* a period counts only if its input is within ``steady`` x v_n of the ``delay_ticks`` inputs
  before it (2, 0.05): a plant that applies the input up to that late moved under the same one;
* each row's weight is the inverse of its innovation's running variance over ``noise_time_s``
  (2 s), never above ``1 / noise_std^2``: a noisy sensor makes the estimate lean on its prior.
With them the noisy, late line sweep (24 runs, seed 11) succeeds 24 / 24 as without the estimate
(3 / 12 before), and MuJoCo's circles stay below 0.7 mm RMS.

Not done: offset-free MPC's target calculation (the nominal's inputs and heading moved to where
the disturbed model follows the path, so that the cost does not trade a steady error against
the steady input): tried, it made the MPC cut the push (v_n = 0 on a third of the ticks) on the
model's plant at c = 0.047 m; the prior's small shrinkage and the cost's trade-off leave a
fraction of a millimetre.
"""
from __future__ import annotations

import math
from collections import deque

import numpy as np

from ..dynamics.model import NU, NX
from ..dynamics.params import check_positive
from .qp import ANGLE_UNIT, LENGTH_UNIT

# residual units: the QP's characteristic units for position and heading
_LENGTH, _ANGLE = LENGTH_UNIT, ANGLE_UNIT
_SCALE = np.array([_LENGTH, _LENGTH, _ANGLE])
# which entries of D a symmetric slider pushed at the centre leaves at zero: the along row's v_t
# and v_n p_y columns, the across and turn rows' v_n column (the error is odd in v_t and p_y)
_SYMMETRIC_ZERO = np.array([[False, True, True], [True, False, False], [True, False, False]])


class PushErrorObserver:
    """Recursive least squares on D (module docstring): the model's error per push in the slider's
    frame, e = D [v_n, v_t, v_n p_y].

    ``predict(x, u)``: the model's state one period h later; ``half_face`` [m]: b / 2 (p_y's scale
    in the regressor); ``time_s``: the forgetting's memory; ``noise_std``: the floor of a sample's
    residual standard deviation in characteristic units (0.3 mm, 3 mrad at 0.03), the residual's
    own running variance over ``noise_time_s`` above it; ``prior_std``: the prior's standard
    deviation of D's entries in per-metre-pushed units of the characteristic units (m/m for
    position, 0.1 rad/m for the turn); ``symmetry_std``: the same for the entries a symmetric
    slider leaves at zero; ``min_push`` [m/s]: slower pushes are not samples; ``bound``: |D| per
    entry in those units; ``slip_max`` [m]: a period whose contact slides by more than this,
    measured or predicted, is not a sample; ``window`` [periods]: a sample is the sum of this many
    consecutive periods' residuals and regressors; ``delay_ticks`` [periods] and ``steady``: a
    period is a sample only if its input is within ``steady`` x v_n of each of the
    ``delay_ticks`` inputs before it.
    """

    def __init__(self, predict, h: float, half_face: float, time_s: float = 0.5, warmup: int = 5,
                 outlier: float = 0.5, noise_std: float = 0.03, prior_std: float = 1.0, symmetry_std: float = 0.05,
                 min_push: float = 0.005, bound: float = 5.0, slip_max: float = 2e-4, window: int = 5,
                 delay_ticks: int = 2, steady: float = 0.05, noise_time_s: float = 2.0):
        self.predict, self.h = predict, check_positive("h", h)
        self.half_face = check_positive("half_face", half_face)
        self.forgetting = max(0.0, 1.0 - self.h / check_positive("time_s", time_s))
        self.warmup, self.outlier, self.min_push, self.bound = int(warmup), float(outlier), float(min_push), float(bound)
        self.noise_var = check_positive("noise_std", noise_std) ** 2
        self.var_gain = min(1.0, self.h / check_positive("noise_time_s", noise_time_s))
        std = np.where(_SYMMETRIC_ZERO, check_positive("symmetry_std", symmetry_std), check_positive("prior_std", prior_std))
        self.prior = np.stack([np.diag(1.0 / std[i] ** 2) for i in range(3)])  # (row, 3, 3), normalised entries
        self.slip_max = check_positive("slip_max", slip_max)
        self.window, self.delay_ticks = max(1, int(window)), max(0, int(delay_ticks))
        self.steady = check_positive("steady", steady)
        self.samples = self.skipped = self.mode_mismatch = 0
        self.reset()

    @property
    def D(self) -> np.ndarray:
        """D in SI: rows [along m, across m, turn rad], columns per [v_n, v_t, v_n p_y] integrated
        over time (m pushed, m pushed, m pushed x m of offset)."""
        return self.Dn * _SCALE[:, None] / _LENGTH / np.array([1.0, 1.0, self.half_face])

    def regressor(self, u, p_y) -> np.ndarray:
        """phi over one period, in pushed length units: h [v_n, v_t, v_n p_y / half_face] / L."""
        return self.h * np.array([u[0], u[1], u[0] * p_y / self.half_face]) / _LENGTH

    def residual(self, x_prev, u_prev, x_now) -> tuple[np.ndarray, float]:
        """Measured minus predicted motion over one period, in the frame of x_prev, in
        characteristic units; and the contact's drift along the face over the period, the larger of the
        measured and the predicted one (m)."""
        pred = self.predict(x_prev, u_prev)
        c, s = math.cos(x_prev[2]), math.sin(x_prev[2])
        d = x_now[:2] - pred[:2]
        dth = math.remainder(x_now[2] - x_prev[2], 2.0 * math.pi) - (pred[2] - x_prev[2])
        slip = max(abs(x_now[3] - x_prev[3]), abs(pred[3] - x_prev[3]))
        return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], dth]) / _SCALE, float(slip)

    def _steady(self, u) -> bool:
        """The input is within ``steady`` x v_n of the ``delay_ticks`` inputs before it: a plant
        that applies it up to that many periods late moved under (nearly) the same input."""
        tol = self.steady * u[0]
        return len(self._inputs) == self.delay_ticks and all(
            abs(u[0] - q[0]) <= tol and abs(u[1] - q[1]) <= tol for q in self._inputs)

    def _skip(self, restart: bool = False) -> np.ndarray:
        self.skipped += 1
        self._window.clear()  # the window holds consecutive periods only
        if restart:  # no push: the next push starts with its transient and its own inputs
            self.warmup_left = self.warmup
            self._inputs.clear()
        return self.D

    def update(self, x_prev, u_prev, x_now) -> np.ndarray:
        """One period's sample (measured state, applied input, measured state one period later);
        D after it."""
        x_prev, u_prev, x_now = (np.asarray(v, float) for v in (x_prev, u_prev, x_now))
        if u_prev.shape != (NU,) or x_prev.shape != (NX,) or x_now.shape != (NX,) or not u_prev[0] >= self.min_push:
            return self._skip(restart=True)
        steady = self._steady(u_prev)
        self._inputs.append(u_prev)
        if self.warmup_left > 0:
            self.warmup_left -= 1
            return self._skip()
        if not steady:
            return self._skip()
        r, slip = self.residual(x_prev, u_prev, x_now)
        phi = self.regressor(u_prev, x_prev[3])
        if not (np.all(np.isfinite(r)) and np.all(np.isfinite(phi))) or np.abs(r).max() > self.outlier:
            return self._skip()
        if not slip <= self.slip_max:  # a sliding contact, in the plant or the model: not this error
            self.mode_mismatch += 1
            return self._skip()
        self._window.append((r, phi))
        if len(self._window) < self.window:
            self.skipped += 1
            return self.D
        # the window's sums: a sensor's noise telescopes (its mean over the window is the
        # difference of two readings), and a late input's error only enters at the window's ends
        r = sum(w[0] for w in self._window)
        phi = sum(w[1] for w in self._window)
        e = r - self.Dn @ phi
        # the innovation's running variance per row: a noisy or late sensor weighs less
        self.var += self.var_gain * (e * e - self.var)
        # overlapping windows count each period `window` times; each row weighs its own noise
        w = 1.0 / (np.maximum(self.var, self.noise_var) * self.window)
        lam = self.forgetting
        # all three rows at once; forgetting pulls the information back to the prior's, the estimate to 0
        self.info = self.prior + lam * (self.info - self.prior) + w[:, None, None] * np.outer(phi, phi)
        rhs = w[:, None] * e[:, None] * phi[None, :] - (1.0 - lam) * np.einsum("rij,rj->ri", self.prior, self.Dn)
        self.Dn = np.clip(self.Dn + np.linalg.solve(self.info, rhs[..., None])[..., 0], -self.bound, self.bound)
        self.samples += 1
        return self.D

    def reset(self) -> None:
        """Forget the estimate."""
        self.Dn = np.zeros((3, 3))  # normalised: residual units per (pushed length unit, ..., x p_y / half face)
        self.info = self.prior.copy()
        self.var = np.full(3, self.noise_var)
        self.warmup_left = self.warmup
        self._window = deque(maxlen=self.window)
        self._inputs = deque(maxlen=self.delay_ticks)
