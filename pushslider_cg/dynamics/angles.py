"""Headings on the circle.

A sensor (or a physics engine) reports yaw in (-pi, pi]; a nominal may be unwrapped (a plan
that turns through pi, or many turns).  Wherever a measured state meets a nominal the
heading error must be taken on the circle: the measured theta is moved by a whole number of
turns to the branch nearest the nominal's theta (``nearest_branch``), and the error formed
from that.  The C tick (embedded/csrc/pscg_fom.c, ``pscg_nearest_branch``) does the same
arithmetic, so Python and C agree to the bit.
"""
from __future__ import annotations

import math

import numpy as np

TWO_PI = 2.0 * math.pi


def nearest_branch(theta: float, ref: float) -> float:
    """theta moved by k * 2 pi (k a whole number) to the branch nearest ref: the result lies
    within pi of ref.  Returned unchanged (bit for bit) when it already does; k = floor((theta -
    ref) / 2 pi + 1/2), the same arithmetic as pscg_nearest_branch in C."""
    k = math.floor((theta - ref) / TWO_PI + 0.5)
    return theta if k == 0 else theta - k * TWO_PI


def state_near(x: np.ndarray, ref_theta: float) -> np.ndarray:
    """A copy of the state x [x, y, theta, p_y] with theta on the branch nearest ref_theta."""
    x = np.array(x, float)
    x[2] = nearest_branch(float(x[2]), float(ref_theta))
    return x


def wrap(a):
    """Angles (rad, scalar or array) wrapped to (-pi, pi]."""
    a = np.asarray(a, float)
    w = a - TWO_PI * np.floor((a + math.pi) / TWO_PI)  # [-pi, pi)
    w = np.where(w == -math.pi, math.pi, w)
    return float(w) if w.ndim == 0 else w


def angle_diff(a, b):
    """a - b on the circle, in (-pi, pi] (rad; scalars or arrays)."""
    return wrap(np.asarray(a, float) - np.asarray(b, float))
