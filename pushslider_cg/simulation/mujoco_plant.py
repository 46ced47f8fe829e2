"""A MuJoCo pusher-slider with the interface of the quasi-static ``Plant``.

``MuJoCoPlant(params, settings).step(x, u, h)`` integrates a 3-D rigid-body scene
(a box on a table, pushed by a small sphere) with MuJoCo and returns the measured
state ``[x, y, theta, p_y]`` in a ``StepResult``, so that it can stand in for
``plant.Plant`` in ``simulate.run_closed_loop``.  The scene is generated from
``SliderParams`` (a, b, m, mu_g, mu_p, g) and ``MuJoCoSettings`` as MJCF
(``scene_xml``).  mujoco is optional: importing this module never needs it, constructing
a ``MuJoCoPlant`` without it raises ImportError.

Conventions (those of ``dynamics/model.py``)
--------------------------------------------
* Body frame: x along a (the pushing direction), y along the pushed face; the pushed
  face is at p_x = -a/2, the contact at (-a/2, p_y).
* ``u = [v_n, v_t]`` is the pusher's *absolute* velocity resolved in the slider's body
  frame (the model's sticking mode is v_c = u, and p_y' = v_t - v_c,t).  Every MuJoCo
  step the command is turned into a world velocity with the slider's *current* yaw,
  v_world = R(theta) u, and the pusher's servo reference is advanced by v_world dt.
* Modes, every MuJoCo step: "separate" when the pusher-slider pair has no contact with
  a positive normal force; otherwise the relative tangential velocity at the contact
  point, (pusher velocity - velocity of the slider's material point at the contact)
  on the body y axis, the model's p_y': "stick" when |.| <= ``stick_tol``, "slide_up"
  when > 0, "slide_down" when < 0.  ``StepResult.modes`` counts MuJoCo steps.

The setup, and why (measured on the default slider, SliderParams(); see
``tools/openloop_table.py``, its table in docs/results/openloop.md)
--------------------------------------------------------------------------------
* Pusher on joints, not mocap: two world slide joints (x, y) on a heavy base
  (``pusher_mass`` 10 kg) driven by a velocity actuator (kv) plus a position actuator
  (kp = kv^2 / 4 m, critically damped) tracking the integrated reference, so the
  pusher follows the commanded velocity without drift (steady error F/kp ~ 1 um)
  and the constraint solver sees its true velocity.  A velocity servo alone lagged by
  F/kv (2 mm in 1 s at kv = 2000); a light pusher with a stiff servo chattered.
* Pusher free in z: the sphere sits on a third, vertical slide joint of a 10 g
  gravity-compensated body with a weak centring spring.  With the pusher held rigidly
  in z the vertical friction at the pusher is statically indeterminate and took up to
  25 % of the pusher's friction cone (table normal force 1.087 m g with corner support);
  free in z, the table carries exactly m g (1.000) and the pusher force is planar, as
  in the model.  The pusher has no table contact (it only collides through its pair).
* Pusher height: ``pusher_height`` (fraction of the box height, default 0.1 = 5 mm).
  Pushing at height z_p tips the pressure forward: at steady sliding the centre of
  pressure moves mu_g z_p towards the front (8.75 mm at mid height of a 5 cm box),
  which the planar model ignores; at mid height the slider turned 21 deg where the
  model turns 24 (push at v_t = 0.03), at 5 mm 23 deg (measured during the design,
  with stiffer contacts than the final ones).
* Contacts: explicit <pair> pusher-slider (condim 3, friction mu_p), table contacts
  condim 3 with friction mu_g on both geoms (so any friction mixing gives mu_g),
  elliptic cones, impratio 10, 10 noslip iterations (no creep in stick), MuJoCo's
  default solimp (0.9, 0.95, 1 mm) and solref time constants of 10 ms for both the
  pair and the table (the slider lags the pusher by ~0.7 mm in a 1 s push).  MuJoCo's
  convex contact model lets sliding contacts separate a little (the Anitescu relaxation: separation speed ~ mu |slip|); with 2 ms time constants the
  slider hopped (vertical speed ~1 cm/s, free-sliding deceleration 0.86 mu_g g instead
  of mu_g g) and a pusher sliding along the face lost contact for up to 7 ms at a
  time; with a near-hard solimp (0.99, 0.999, 0.1 mm) a fast slide (v_t = 0.1) started
  from rest popped the slider off the pusher at once; with the settings chosen the
  slide at v_t = 0.1 runs off the face after 28 periods, as in the model (28).  The
  push force still rings from one MuJoCo step to the next (std ~0.9 N about 3.6 N);
  its mean over a 30 ms period varies by ~2 %.
* Support: "uniform", a grid x grid of 2 mm spheres at the cell centres of the a x b
  footprint under a box used only for the pusher contact (near-uniform pressure, the
  model's assumption; c of a 5 x 5 grid is 2 % below the continuous c); "corners", one
  box geom, whose box-plane contact rests on its 4 corners (c = half the diagonal).
  The slider is a free body with the box's mass and inertia; its rest height is found
  once by letting it settle.
* Coulomb check: at steady sliding the mean pusher force is mu_g m g (3.605 N) within
  ~1 %, and the table friction / normal force ratio is mu_g.
* Remaining differences from the model are physics the model leaves out: the step
  start (pusher from 0 to 0.05 m/s in ~2 ms: a dynamic transient that can slip briefly),
  the pressure tipping above, the pusher's radius; near a motion-cone edge (p_y = 0.02,
  v_t = 0: gamma_b = -0.048) MuJoCo slides a few mm where the model just sticks.

State handling in ``step(x, u, h)``: on the first call, after ``reset``, or when ``x``
differs from the plant's own last measured state by more than ``resync_tol`` (the caller
edited it: a push, a scripted perturbation), the slider is re-placed at pose x[:3] (at
its settled height, level) and the pusher just touching the face at p_y = x[3] (with
``preload`` penetration); the slider keeps its planar body-frame twist (zero on the first
call), the pusher its body-frame velocity.  Otherwise the simulation continues from its
own state.  ``substeps`` is accepted for interface compatibility and ignored: a period
is round(h / timestep) MuJoCo steps.  ``xdot`` raises NotImplementedError.
"""
from __future__ import annotations

import math
import time
from collections import Counter
from dataclasses import dataclass

import numpy as np

from ..dynamics.model import NX
from ..dynamics.params import SliderParams, check_finite, check_positive, check_vector
from ..user_input import check_choice
from .plant import StepResult, check_step
from .plants import MUJOCO_MISSING

try:  # optional dependency
    import mujoco as _mujoco
except ImportError:  # pragma: no cover - exercised by monkeypatching in the tests
    _mujoco = None

__all__ = ["MuJoCoSettings", "MuJoCoPlant", "scene_xml", "SUPPORTS", "CONES", "MISSING_MESSAGE"]

SUPPORTS = ("uniform", "corners")
CONES = ("elliptic", "pyramidal")
CONDIMS = (1, 3, 4, 6)
MISSING_MESSAGE = MUJOCO_MISSING


def _check_int(name: str, value, lo: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < lo:
        raise ValueError(f"{name} must be an integer >= {lo}, got {value!r}")
    return int(value)


@dataclass(frozen=True)
class MuJoCoSettings:
    """Settings of the MuJoCo scene (SI units).  Frozen; ValueError naming the field.

    * support: "uniform" (grid x grid support spheres of radius support_radius) or
      "corners" (one box geom resting on its corners);
    * height: box height [m]; pusher_radius [m]; pusher_height: the pusher centre's
      height as a fraction of the box height, in (0, 1);
    * timestep [s]; impratio (>= 1); cone: "elliptic" | "pyramidal"; noslip_iterations;
      solref_timeconst [s] of the pusher-slider pair and table_solref_timeconst [s] of the
      table contacts (>= 2 timesteps, damping ratio 1), solimp (5 numbers) of both; condim of the pusher-slider pair (1, 3, 4 or 6);
    * pusher_mass [kg] of the servoed base; servo_kv [N s/m] (kp = kv^2 / (4 mass));
      pusher_z_free: the pusher sphere on a free vertical joint (see module docstring);
    * preload [m]: penetration of the pusher when placed; stick_tol [m/s]: |relative
      tangential velocity| counted as stick; contact loss (left_face): the pusher more than
      gap_max [m] off the face, or no contact for longer than contact_loss_s [s].  A gap of
      microns with no force is what the model calls separation (v_n = 0 while the pusher slides
      along the face to move the contact), not a loss: MuJoCo's convex contacts open such a gap
      whenever the pusher slides with no normal push; resync_tol: caller-state difference (m, rad)
      that makes ``step`` re-place the bodies.
    """

    support: str = "uniform"
    grid: int = 5
    support_radius: float = 0.002
    height: float = 0.05
    pusher_radius: float = 0.005
    pusher_height: float = 0.1
    timestep: float = 0.001
    impratio: float = 10.0
    cone: str = "elliptic"
    noslip_iterations: int = 10
    solref_timeconst: float = 0.01
    table_solref_timeconst: float = 0.01
    solimp: tuple = (0.9, 0.95, 0.001, 0.5, 2.0)
    condim: int = 3
    pusher_mass: float = 10.0
    servo_kv: float = 1.0e4
    pusher_z_free: bool = True
    preload: float = 2.0e-6
    stick_tol: float = 1.0e-3
    contact_loss_s: float = 0.2
    gap_max: float = 0.003
    resync_tol: float = 1.0e-6

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        check_choice("support", self.support, SUPPORTS)
        check_choice("cone", self.cone, CONES)
        set_("grid", _check_int("grid", self.grid, 2))
        set_("noslip_iterations", _check_int("noslip_iterations", self.noslip_iterations, 0))
        if isinstance(self.condim, bool) or self.condim not in CONDIMS:
            raise ValueError(f"condim must be one of {', '.join(map(str, CONDIMS))}, got {self.condim!r}")
        set_("condim", int(self.condim))
        for k in ("support_radius", "height", "pusher_radius", "timestep", "solref_timeconst", "table_solref_timeconst", "pusher_mass",
                  "servo_kv", "stick_tol", "resync_tol"):
            set_(k, check_positive(k, getattr(self, k)))
        for k in ("preload", "contact_loss_s", "gap_max"):
            v = check_finite(k, getattr(self, k))
            if v < 0:
                raise ValueError(f"{k} must be >= 0, got {v!r}")
            set_(k, v)
        ph = check_finite("pusher_height", self.pusher_height)
        if not 0.0 < ph < 1.0:
            raise ValueError(f"pusher_height must be a fraction of the box height in (0, 1), got {ph!r}")
        set_("pusher_height", ph)
        ir = check_finite("impratio", self.impratio)
        if ir < 1.0:
            raise ValueError(f"impratio must be >= 1, got {ir!r}")
        set_("impratio", ir)
        for k in ("solref_timeconst", "table_solref_timeconst"):
            if getattr(self, k) < 2.0 * self.timestep:
                raise ValueError(f"{k} must be >= 2 timesteps ({2 * self.timestep:g} s), got {getattr(self, k)!r}")
        try:
            si = tuple(float(v) for v in self.solimp)
        except (TypeError, ValueError):
            raise ValueError(f"solimp must be 5 numbers, got {self.solimp!r}") from None
        if len(si) != 5 or not all(math.isfinite(v) for v in si) or not (0 < si[0] <= si[1] < 1) or si[2] <= 0:
            raise ValueError(f"solimp must be 5 finite numbers (dmin <= dmax in (0, 1), width > 0), got {self.solimp!r}")
        set_("solimp", si)
        if not isinstance(self.pusher_z_free, (bool, np.bool_)):
            raise ValueError(f"pusher_z_free must be true or false, got {self.pusher_z_free!r}")


def _f(v: float) -> str:
    return f"{float(v):.10g}"


def scene_xml(params: SliderParams, settings: MuJoCoSettings | None = None) -> str:
    """The MJCF of the scene: table plane, slider (free body "slider", box geom "slider_box"),
    pusher (slide joints "pusher_x", "pusher_y" [, "pusher_z"], sphere geom "pusher")."""
    s = settings or MuJoCoSettings()
    a, b, H, m = params.a, params.b, s.height, params.m
    mu_g, mu_p = params.mu_g, params.mu_p
    solimp = f'solimp="{" ".join(_f(v) for v in s.solimp)}"'
    solref = f'solref="{_f(s.solref_timeconst)} 1" {solimp}'
    table_fr = f'friction="{_f(mu_g)} 0.005 0.0001" condim="3" solref="{_f(s.table_solref_timeconst)} 1" {solimp}'
    inertia = (m * (b * b + H * H) / 12, m * (a * a + H * H) / 12, m * (a * a + b * b) / 12)
    if s.support == "corners":
        geoms = (f'<geom name="slider_box" type="box" size="{_f(a / 2)} {_f(b / 2)} {_f(H / 2)}" '
                 f'contype="1" conaffinity="1" {table_fr} rgba="0.8 0.5 0.2 1"/>')
    else:
        geoms = (f'<geom name="slider_box" type="box" size="{_f(a / 2)} {_f(b / 2)} {_f(H / 2)}" '
                 f'contype="0" conaffinity="0" rgba="0.8 0.5 0.2 1"/>')
        n, rs = s.grid, s.support_radius
        for i in range(n):
            for j in range(n):
                px, py = -a / 2 + a * (i + 0.5) / n, -b / 2 + b * (j + 0.5) / n
                geoms += (f'\n      <geom name="support_{i}_{j}" type="sphere" size="{_f(rs)}" '
                          f'pos="{_f(px)} {_f(py)} {_f(-H / 2 + rs)}" contype="1" conaffinity="1" '
                          f'{table_fr} group="3"/>')
    zp = s.pusher_height * H
    zjoint = (f'<joint name="pusher_z" type="slide" axis="0 0 1" stiffness="1" damping="0.1"/>'
              if s.pusher_z_free else "")
    kv = s.servo_kv
    kp = kv * kv / (4.0 * s.pusher_mass)
    r = s.pusher_radius
    return f"""<mujoco model="pushslider">
  <option timestep="{_f(s.timestep)}" gravity="0 0 {_f(-params.g)}" integrator="implicitfast"
          cone="{s.cone}" impratio="{_f(s.impratio)}" noslip_iterations="{s.noslip_iterations}"/>
  <worldbody>
    <light pos="0 0 1"/>
    <geom name="table" type="plane" size="2 2 0.1" {table_fr} rgba="0.9 0.9 0.9 1"/>
    <body name="slider" pos="0 0 {_f(H / 2)}">
      <freejoint name="slider_free"/>
      <inertial pos="0 0 0" mass="{_f(m)}" diaginertia="{" ".join(_f(v) for v in inertia)}"/>
      {geoms}
    </body>
    <body name="pusher_base" pos="0 0 {_f(zp)}">
      <joint name="pusher_x" type="slide" axis="1 0 0"/>
      <joint name="pusher_y" type="slide" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="{_f(s.pusher_mass)}" diaginertia="0.01 0.01 0.01"/>
      <body name="pusher" gravcomp="1">
        {zjoint}
        <geom name="pusher" type="sphere" size="{_f(r)}" mass="0.01" contype="0" conaffinity="0" rgba="0.2 0.2 0.8 1"/>
      </body>
    </body>
  </worldbody>
  <contact>
    <pair geom1="pusher" geom2="slider_box" condim="{s.condim}"
          friction="{_f(mu_p)} {_f(mu_p)} 0.005 0.0001 0.0001" {solref}/>
  </contact>
  <actuator>
    <velocity name="pusher_vx" joint="pusher_x" kv="{_f(kv)}"/>
    <velocity name="pusher_vy" joint="pusher_y" kv="{_f(kv)}"/>
    <position name="pusher_qx" joint="pusher_x" kp="{_f(kp)}"/>
    <position name="pusher_qy" joint="pusher_y" kp="{_f(kp)}"/>
  </actuator>
</mujoco>
"""


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class MuJoCoPlant:
    """The pusher-slider simulated by MuJoCo, with the interface of ``plant.Plant``.

    ``MuJoCoPlant(params=SliderParams(), settings=MuJoCoSettings())``; ``reset(x)``;
    ``step(x, u, h, substeps=10) -> StepResult`` (see the module docstring for when the
    bodies are re-placed to x); ``measure() -> x (4,)``; ``contact_force() -> (3,)`` the
    pusher's force on the slider (world frame, N); ``last_mean_force`` its mean over the
    last step; ``step_time_s`` (wall time in mj_step) and ``steps`` (MuJoCo steps), both
    cumulative; ``model`` / ``data`` the MuJoCo objects.  One instance per thread.
    """

    def __init__(self, params: SliderParams | None = None, settings: MuJoCoSettings | None = None):
        if _mujoco is None:
            raise ImportError(MISSING_MESSAGE)
        self.params = params or SliderParams()
        self.settings = settings or MuJoCoSettings()
        mj = _mujoco
        self.xml = scene_xml(self.params, self.settings)
        self.model = mj.MjModel.from_xml_string(self.xml)
        self.data = mj.MjData(self.model)
        M = self.model
        name = lambda obj, n: mj.mj_name2id(M, obj, n)  # noqa: E731
        self._g_pusher = name(mj.mjtObj.mjOBJ_GEOM, "pusher")
        self._g_box = name(mj.mjtObj.mjOBJ_GEOM, "slider_box")
        self._b_slider = name(mj.mjtObj.mjOBJ_BODY, "slider")
        self._b_pusher = name(mj.mjtObj.mjOBJ_BODY, "pusher")
        jadr = lambda n: (M.jnt_qposadr[name(mj.mjtObj.mjOBJ_JOINT, n)], M.jnt_dofadr[name(mj.mjtObj.mjOBJ_JOINT, n)])  # noqa: E731
        self._q_free, self._v_free = jadr("slider_free")
        self._q_px, self._v_px = jadr("pusher_x")
        self._q_py, self._v_py = jadr("pusher_y")
        self._q_pz, self._v_pz = jadr("pusher_z") if self.settings.pusher_z_free else (None, None)
        self._f6 = np.zeros(6)
        self._R = np.zeros(9)
        self._ref = np.zeros(2)
        self.step_time_s = 0.0
        self.steps = 0
        self.last_mean_force = np.zeros(3)
        self._z_rest = self._settle()
        self._synced = False
        self._x_meas = None
        self._no_contact_s = 0.0

    # ------------------------------------------------------------------ setup
    def _settle(self) -> float:
        """Let the slider settle on the table (pusher far away); its rest height."""
        mj, d = _mujoco, self.data
        mj.mj_resetData(self.model, d)
        d.qpos[self._q_px] = -10.0 * max(self.params.a, self.params.b)
        self._ref[:] = d.qpos[[self._q_px, self._q_py]]
        d.ctrl[:] = [0.0, 0.0, *self._ref]
        for _ in range(int(round(0.3 / self.settings.timestep))):
            mj.mj_step(self.model, d)
        return float(d.qpos[self._q_free + 2])

    def _pose(self):
        """(centre (3,), yaw, rotation matrix 3x3) of the slider."""
        _mujoco.mju_quat2Mat(self._R, self.data.qpos[self._q_free + 3:self._q_free + 7])
        R = self._R.reshape(3, 3)
        return self.data.qpos[self._q_free:self._q_free + 3], math.atan2(R[1, 0], R[0, 0]), R

    def _place(self, x, keep_velocity: bool) -> None:
        """Slider at pose x[:3] (rest height, level), pusher touching the face at p_y = x[3]."""
        mj, d, s = _mujoco, self.data, self.settings
        twist = None
        if keep_velocity and self._synced:
            _, th_old, _ = self._pose()
            c, sn = math.cos(th_old), math.sin(th_old)
            vw = d.qvel[self._v_free:self._v_free + 2]
            v_body = np.array([c * vw[0] + sn * vw[1], -sn * vw[0] + c * vw[1]])
            pw = np.array([d.qvel[self._v_px], d.qvel[self._v_py]])
            p_body = np.array([c * pw[0] + sn * pw[1], -sn * pw[0] + c * pw[1]])
            twist = (v_body, float(d.qvel[self._v_free + 5]), p_body)
        d.qvel[:] = 0.0
        d.qacc_warmstart[:] = 0.0
        th = float(x[2])
        c, sn = math.cos(th), math.sin(th)
        d.qpos[self._q_free:self._q_free + 3] = [x[0], x[1], self._z_rest]
        d.qpos[self._q_free + 3:self._q_free + 7] = [math.cos(th / 2), 0.0, 0.0, math.sin(th / 2)]
        bx = -0.5 * self.params.a - s.pusher_radius + s.preload
        by = float(x[3])
        d.qpos[self._q_px] = x[0] + c * bx - sn * by
        d.qpos[self._q_py] = x[1] + sn * bx + c * by
        if self._q_pz is not None:
            d.qpos[self._q_pz] = 0.0
        if twist is not None:
            (vb, w, pb) = twist
            d.qvel[self._v_free:self._v_free + 2] = [c * vb[0] - sn * vb[1], sn * vb[0] + c * vb[1]]
            d.qvel[self._v_free + 5] = w
            d.qvel[self._v_px] = c * pb[0] - sn * pb[1]
            d.qvel[self._v_py] = sn * pb[0] + c * pb[1]
        self._ref[:] = [d.qpos[self._q_px], d.qpos[self._q_py]]
        d.ctrl[:] = [d.qvel[self._v_px], d.qvel[self._v_py], *self._ref]
        mj.mj_forward(self.model, d)
        self._synced = True
        self._no_contact_s = 0.0
        self._x_meas = np.array(x, float)

    def reset(self, x) -> None:
        """Place the slider at pose x[:3] at rest, the pusher touching the face at p_y = x[3]."""
        x = check_vector("x", x, NX)
        self._synced = False
        self._place(x, keep_velocity=False)

    # ---------------------------------------------------------------- readout
    def _contact(self):
        """(index, normal force) of the pusher-slider contact with the largest normal force, or (None, 0)."""
        d = self.data
        best, fn = None, 0.0
        for i in range(d.ncon):
            con = d.contact[i]
            if {con.geom1, con.geom2} == {self._g_pusher, self._g_box} and con.efc_address >= 0:
                _mujoco.mj_contactForce(self.model, d, i, self._f6)
                if self._f6[0] > fn:
                    best, fn = i, float(self._f6[0])
        return best, fn

    def contact_force(self) -> np.ndarray:
        """The pusher's force on the slider now, world frame [N] (zeros without contact)."""
        i, _ = self._contact()
        if i is None:
            return np.zeros(3)
        con = self.data.contact[i]
        _mujoco.mj_contactForce(self.model, self.data, i, self._f6)
        f = con.frame.reshape(3, 3).T @ self._f6[:3]  # on geom2, in world frame; the normal points geom1 -> geom2
        return f if con.geom2 == self._g_box else -f

    def _slip(self, i: int, R) -> float:
        """Relative tangential velocity at contact i: pusher minus slider material point, on body y."""
        d = self.data
        p = d.contact[i].pos
        v = np.zeros(6)
        _mujoco.mj_objectVelocity(self.model, d, _mujoco.mjtObj.mjOBJ_BODY, self._b_slider, v, 0)
        w, vlin = v[:3], v[3:]
        v_slider = vlin + np.cross(w, p - d.xipos[self._b_slider])
        _mujoco.mj_objectVelocity(self.model, d, _mujoco.mjtObj.mjOBJ_BODY, self._b_pusher, v, 0)
        return float(np.dot(v[3:] - v_slider, R[:, 1]))

    def measure(self, theta_near: float | None = None) -> np.ndarray:
        """The state [x, y, theta, p_y] now; theta unwrapped towards theta_near."""
        c, yaw, R = self._pose()
        pp = self.data.xpos[self._b_pusher]
        yb = np.array([-math.sin(yaw), math.cos(yaw)])
        p_y = float(np.dot(pp[:2] - c[:2], yb))
        th = yaw if theta_near is None else theta_near + _wrap(yaw - theta_near)
        return np.array([c[0], c[1], th, p_y])

    def gap(self) -> float:
        """The pusher's distance from the pushed face now [m] (negative: the soft contact's penetration)."""
        c, yaw, _ = self._pose()
        pp = self.data.xpos[self._b_pusher]
        along_x = (pp[0] - c[0]) * math.cos(yaw) + (pp[1] - c[1]) * math.sin(yaw)
        return (-0.5 * self.params.a - self.settings.pusher_radius) - float(along_x)

    def xdot(self, x, u):
        raise NotImplementedError("MuJoCoPlant has no vector field x_dot(x, u): MuJoCo integrates a 3-D "
                                  "contact simulation; use step(), or plant.Plant.xdot for the model's")

    # ------------------------------------------------------------------- step
    expect_separation = False  # set by the caller while it moves the pusher off the face on purpose

    def step(self, x, u, h: float, substeps: int = 10) -> StepResult:
        """Advance over h seconds with u held (round(h / timestep) MuJoCo steps).  Contact loss (no
        contact for ``contact_loss_s``, a gap over ``gap_max``) ends the step with ``left_face``,
        except while ``expect_separation`` is set."""
        x, u, h, _ = check_step(x, u, h, substeps)
        s, d, mj = self.settings, self.data, _mujoco
        if (not self._synced or self._x_meas is None
                or np.max(np.abs(x - self._x_meas)) > s.resync_tol):
            self._place(x, keep_velocity=False)  # moved by hand (a push, a perturbation): at rest there
        n = max(1, int(round(h / s.timestep)))
        dt = s.timestep
        modes: Counter = Counter()
        theta_ref = float(x[2])
        force = np.zeros(3)
        half_b = 0.5 * self.params.b
        left = diverged = False
        why = ""
        nbad0 = d.warning[mj.mjtWarning.mjWARN_BADQACC].number
        k = 0
        for k in range(n):
            _, yaw, _ = self._pose()
            c, sn = math.cos(yaw), math.sin(yaw)
            vw = (c * u[0] - sn * u[1], sn * u[0] + c * u[1])
            self._ref += np.array(vw) * dt
            d.ctrl[:] = [vw[0], vw[1], self._ref[0], self._ref[1]]
            t0 = time.perf_counter()
            mj.mj_step(self.model, d)
            self.step_time_s += time.perf_counter() - t0
            self.steps += 1
            if not np.all(np.isfinite(d.qpos)) or d.warning[mj.mjtWarning.mjWARN_BADQACC].number > nbad0:
                diverged = True
                break
            _, _, R = self._pose()
            i, fn = self._contact()
            if i is None:
                modes["separate"] += 1
                # a separation the caller commands (the pusher moving to a new contact, v_n = 0) is no loss
                self._no_contact_s = 0.0 if self.expect_separation else self._no_contact_s + dt
            else:
                self._no_contact_s = 0.0
                force += self.contact_force()
                v = self._slip(i, R)
                modes["stick" if abs(v) <= s.stick_tol else ("slide_up" if v > 0 else "slide_down")] += 1
            xm = self.measure(theta_ref)
            theta_ref = xm[2]
            if self._no_contact_s > s.contact_loss_s + 1e-12:
                why = f"no contact for {self._no_contact_s:.2f} s (contact_loss_s {s.contact_loss_s:g} s)"
            elif not self.expect_separation and (gap := self.gap()) > s.gap_max:
                why = f"the pusher {gap * 1e3:.1f} mm off the face (gap_max {s.gap_max * 1e3:g} mm)"
            if abs(xm[3]) > half_b or why:
                left = True
                break
        self.last_mean_force = force / (k + 1)
        if diverged:
            xm = np.full(NX, np.nan)
            self._synced = False
            return StepResult(xm, modes, left_face=False, diverged=True)
        self._x_meas = xm.copy()
        return StepResult(xm, modes, left_face=left, why_left=why)
