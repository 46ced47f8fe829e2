"""The face planner (planning/faces.py) and the closed loop across face switches
(simulation/face_switching.py): checked against the compiled model re-integrated, an
independent ellipsoidal limit-surface formula, the polygon's own geometry and closed loops."""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from pushslider_cg.dynamics import native
from pushslider_cg.dynamics.geometry import make_shape, shape_of
from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.planning.faces import FacePlanner, FacePlannerSettings, Push, reachable_half_width, relocation_path

MPC = MPCSettings()
DEFAULT_POSES = [[0.3, 0.0, 120.0], [0.0, 0.2, -100.0], [0.25, 0.3, 45.0]]


def _params(kind, **kw):
    return SliderParams(shape=kind, **kw) if kind != "rectangle" else SliderParams(**kw)


def _rk4(f, x, u, s, T, n=200):
    dt = T / n
    modes = set()
    for _ in range(n):
        def xd(z):
            r = f(z, u, s)
            modes.add(int(np.asarray(r[1]).ravel()[0]))
            return np.asarray(r[0]).ravel()
        k1 = xd(x)
        k2 = xd(x + 0.5 * dt * k1)
        k3 = xd(x + 0.5 * dt * k2)
        k4 = xd(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x, modes


@pytest.mark.parametrize("kind,kw", [("rectangle", {"a": 0.12, "b": 0.07}),
                                     pytest.param("T", {}, marks=pytest.mark.slow),
                                     pytest.param("triangle", {}, marks=pytest.mark.slow)])
def test_plan_reintegrated_with_the_compiled_hybrid_model_sticks_and_meets_its_goals(kind, kw):
    """Every push of the plan, integrated by the compiled hybrid dynamics (RK4) in its face's
    frame with its face's slider vector, sticks, stays inside the input bounds and the motion
    cone, ends where the plan's next phase starts, and the route ends on each goal."""
    sp = _params(kind, **kw)
    shape = shape_of(sp)
    planner = FacePlanner(shape, sp, MPC)
    sched = planner.plan([0.0, 0.0, 0.0, 0.0], 0, DEFAULT_POSES)
    fn = native.load().fn
    hyb, dyn = fn["pscg_hybrid"], fn["pscg_dynamics"]
    faces = {f.index: f for f in shape.faces}
    phases = sched.phases
    for i, ph in enumerate(phases):
        if not isinstance(ph, Push):
            continue
        face = faces[ph.face]
        s = face.slider(sp).vector()
        x0 = ph.start.copy()
        x0[2] += face.psi  # the face frame's heading
        _, gamma = dyn(list(x0), list(ph.u), list(s))
        g_t, g_b = np.asarray(gamma).ravel()
        v_n, v_t = ph.u
        assert 0 < v_n <= MPC.v_n_max and abs(v_t) <= MPC.v_t_max
        assert g_b * v_n + 1e-12 < v_t < g_t * v_n - 1e-12  # strictly inside the cone: sticking
        xe, modes = _rk4(hyb, x0, np.asarray(ph.u), s, ph.duration)
        assert modes == {1}  # stick throughout
        xe[2] -= face.psi
        nxt = next((p for p in phases[i + 1:]), None)
        if nxt is not None:
            np.testing.assert_allclose(xe[:3], nxt.start[:3], atol=1e-7)
    # the route ends each leg on its goal (the last after its straight run-in)
    ends = []
    for gi in sched.goal_phases:
        ph = phases[gi]
        x0 = ph.start.copy()
        x0[2] += faces[ph.face].psi
        xe, _ = _rk4(hyb, x0, np.asarray(ph.u), faces[ph.face].slider(sp).vector(), ph.duration)
        ends.append(xe)
        xe[2] -= faces[ph.face].psi
    for g, xe in zip(DEFAULT_POSES, ends):
        assert math.dist(xe[:2], g[:2]) < 1e-6
        assert abs(math.remainder(xe[2] - math.radians(g[2]), 2 * math.pi)) < 1e-6


def test_off_centre_normal_push_turns_as_the_ellipsoid_predicts_on_every_face():
    """The planner's pushes (from the compiled model) against the ellipsoidal limit surface
    written here in the body frame: a force along face k's inward normal at offset p_y gives
    the body twist L w with w the wrench of that force at the contact point."""
    sp = SliderParams(a=0.12, b=0.07)
    shape = shape_of(sp)
    planner = FacePlanner(shape, sp, MPC)
    c = sp.c
    for m in planner.motions:
        face = next(f for f in shape.faces if f.index == m.face)
        for p, V in zip(m.p_y, m.V):
            r = face.contact_point(p)
            n = np.array([math.cos(face.psi), math.sin(face.psi)])
            w = np.array([n[0], n[1], r[0] * n[1] - r[1] * n[0]])
            V_ls = w * np.array([1.0, 1.0, 1.0 / c**2])
            np.testing.assert_allclose(V / np.linalg.norm(V[:2]), V_ls / np.linalg.norm(V_ls[:2]), atol=1e-10)


def _dist_to_polygon(P, V):
    """Distances (n,) of points P (n, 2) to the polygon's edges."""
    a, b = V[None, :, :], np.roll(V, -1, axis=0)[None, :, :]
    ab = b - a
    f = np.clip(np.sum((P[:, None, :] - a) * ab, -1) / np.sum(ab * ab, -1), 0.0, 1.0)
    return np.min(np.hypot(*np.moveaxis(a + f[..., None] * ab - P[:, None, :], -1, 0)), axis=1)


def _inside(P, V):
    """Whether points P (n, 2) lie inside the polygon V (even-odd ray casting)."""
    x, y = P[:, :1], P[:, 1:]
    x1, y1 = V[None, :, 0], V[None, :, 1]
    x2, y2 = np.roll(V, -1, axis=0)[None, :, 0], np.roll(V, -1, axis=0)[None, :, 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = ((y1 > y) != (y2 > y)) & (x < x1 + (y - y1) * (x2 - x1) / (y2 - y1))
    return np.sum(cross, axis=1) % 2 == 1


@pytest.mark.parametrize("shape", [make_shape("rectangle", a=0.12, b=0.05), make_shape("triangle"),
                                   make_shape("hexagon"), make_shape("T"),
                                   make_shape("polygon", vertices=[[0, 0], [0.1, 0], [0.1, 0.03], [0.03, 0.03],
                                                                   [0.03, 0.08], [0, 0.08]])])
def test_relocation_paths_never_touch_the_slider(shape):
    """Every move between two faces keeps the pusher disc clear of the polygon: sampled every
    0.2 mm, the centre is outside it and at least the pusher radius from its edges (the end
    points touch: exactly the radius)."""
    st = FacePlannerSettings()
    w = {f.index: reachable_half_width(shape, f, st.pusher_radius) for f in shape.faces}
    faces = [f for f in shape.faces if w[f.index] > 0]
    assert len(faces) >= 3
    for fa in faces:
        for fb in faces:
            if fa.index == fb.index:
                continue
            for pa in (-w[fa.index], 0.0, w[fa.index]):
                path = relocation_path(shape, fa, pa, fb, 0.3 * w[fb.index], st)
                Q = np.vstack([a + np.linspace(0, 1, max(int(np.hypot(*(b - a)) / 2e-4), 1) + 1)[:, None] * (b - a)
                               for a, b in zip(path[:-1], path[1:])])
                assert not _inside(Q, shape.vertices).any()
                assert _dist_to_polygon(Q, shape.vertices).min() >= st.pusher_radius - 1e-9


def test_face_switch_beats_a_loop_for_a_sideways_shift():
    """A sideways shift is one switch to the side face and a straight push; the planner's
    schedule and its time."""
    sp = SliderParams()
    sched = FacePlanner(shape_of(sp), sp, MPC).plan([0, 0, 0, 0], 0, [[0.0, 0.15, 0.0]])
    kinds = [(type(p).__name__, getattr(p, "kind", None)) for p in sched.phases]
    assert kinds[0] == ("Relocate", "switch") and all(k == ("Push", "S") for k in kinds[1:])
    assert sched.total_time < 5.0


def test_closed_loop_sideways_shift_with_a_face_switch(tmp_path):
    import json

    r = subprocess.run(
        [sys.executable, "-m", "pushslider_cg.run", "--scenario", "poses", "--no-plots", "--quiet", "--out",
         str(tmp_path / "r"), "--set", 'scenario.planner="faces"', "--set", "scenario.poses=[[0,0.15,0]]"],
        capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert s["success"], s["success_unmet"]
    assert s["completion_time_s"] <= 8.0
    assert s["face_switches"] == 1


@pytest.mark.slow
@pytest.mark.parametrize("poses,limit", [(None, 30.0), ([[0, 0, 180]], 15.0)])
def test_closed_loop_default_poses_and_rotation_in_place(tmp_path, poses, limit):
    import json

    cmd = [sys.executable, "-m", "pushslider_cg.run", "--scenario", "poses", "--no-plots", "--quiet", "--out",
           str(tmp_path / "r"), "--set", 'scenario.planner="faces"']
    if poses:
        cmd += ["--set", f"scenario.poses={poses}"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert s["success"], s["success_unmet"]
    assert s["completion_time_s"] <= limit


@pytest.mark.parametrize("sets,needle", [
    (['scenario.planner="fces"'], "scenario.planner"),
    (['scenario.planner="faces"', "scenario.obstacles=[[0.3,0.3,0.02]]", 'model.shape="T"', 'plant.shape="T"'],
     "obstacles"),
    (['scenario.planner="faces"', 'plant.shape="T"'], "same shape"),
    (['scenario.planner="faces"', 'scenario.reference="paper"'], "reference"),
])
def test_bad_face_planner_settings_give_one_line_and_exit_2(sets, needle):
    r = subprocess.run([sys.executable, "-m", "pushslider_cg.run", "--scenario", "poses", "--no-plots", "--quiet",
                        *sum((["--set", s] for s in sets), [])], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = [ln for ln in r.stderr.strip().splitlines() if ln.strip()]
    assert len(lines) == 1 and needle in lines[0], r.stderr


def _poses_run(tmp_path, *sets, timeout=900):
    import json

    cmd = [sys.executable, "-m", "pushslider_cg.run", "--scenario", "poses", "--no-plots", "--quiet", "--out",
           str(tmp_path / "r"), "--set", 'scenario.planner="faces"']
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, r.stderr
    return json.loads((tmp_path / "r" / "summary.json").read_text())


@pytest.mark.slow
@pytest.mark.parametrize("poses,obstacles", [
    ([[0.3, 0, 0]], [[0.15, -0.045, 0.045], [0.15, 0.045, 0.045]]),  # behind a wall of two
    ([[0.25, 0, 90]], [[0.25, -0.085, 0.02], [0.25, 0.085, 0.02]]),  # between two, 1.44 widths apart
])
def test_face_routes_round_obstacles_where_the_dubins_planner_finds_none(tmp_path, poses, obstacles):
    """The Dubins planner refuses these layouts before the run; the face planner's route keeps
    the footprint and the pusher's moves clear, and the closed loop reaches the pose."""
    d = subprocess.run([sys.executable, "-m", "pushslider_cg.run", "--scenario", "poses", "--no-plots", "--quiet",
                        "--out", str(tmp_path / "d"), "--set", f"scenario.poses={poses}",
                        "--set", f"scenario.obstacles={obstacles}"], capture_output=True, text=True, timeout=600)
    assert d.returncode == 2 and "no collision-free route" in d.stderr, d.stderr
    s = _poses_run(tmp_path, f"scenario.poses={poses}", f"scenario.obstacles={obstacles}")
    assert s["success"], s["success_unmet"]
    assert s["min_clearance_m"] > 0 and not s["collided"]


@pytest.mark.slow
def test_face_switch_on_mujoco(tmp_path):
    """The sideways shift on MuJoCo, an engine nobody here wrote: one switch, the pose reached."""
    pytest.importorskip("mujoco")
    s = _poses_run(tmp_path, "scenario.poses=[[0,0.15,0]]", 'plant.engine="mujoco"')
    assert s["success"], s["success_unmet"]
    assert s["face_switches"] == 1 and s["completion_time_s"] <= 8.0


@pytest.mark.slow
def test_default_poses_on_the_exact_limit_surface(tmp_path):
    """A plant the controller was not derived from: the pushes off the face's centre turn faster
    than the ellipsoid says; the estimate of c adapts and the face plan is made again with it."""
    s = _poses_run(tmp_path, 'plant.limit_surface="exact"')
    assert s["success"], s["success_unmet"]
    assert s["completion_time_s"] <= 40.0
