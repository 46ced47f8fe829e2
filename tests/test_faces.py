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


@pytest.mark.parametrize("goals", [[[0.1645, -0.0603], [0.3551, -0.0392], [0.4359, 0.019]], DEFAULT_POSES])
def test_a_plan_made_again_from_its_own_push_starts_has_no_empty_push(goals):
    """A run plans again with the slider on its plan (a push's start, the adapted c moved): the
    Dubins word's first arc is then ~0 long. Every push of every such plan is at least 0.1 mm
    long (a turn of 0.1 deg or more) and every relocation leads to a push: an empty push's nominal never leaves its start, the
    MPC holds v_n ~ 0 and a physics engine sees the contact lost (a MuJoCo sweep's failure)."""
    from pushslider_cg.planning.faces import Relocate

    sp = SliderParams()
    planner = FacePlanner(shape_of(sp), sp, MPC)
    first = planner.plan([0, 0, 0, 0], 0, goals)
    starts = [(p.start, p.face) for p in first.phases if isinstance(p, Push)]
    assert len(starts) >= 4
    for c in (sp.c, 1.07 * sp.c):  # the same c, and c adapted by 7 %
        again = planner.with_slider(SliderParams(c=c)) if c != sp.c else planner
        for x, face in starts:
            sched = again.plan(np.r_[x[:3], x[3]], face, goals)
            ph = sched.phases
            assert all(p.length >= 1e-4 for p in ph if isinstance(p, Push)), \
                min(p.length for p in ph if isinstance(p, Push))
            assert not any(isinstance(a, Relocate) and isinstance(b, Relocate) for a, b in zip(ph, ph[1:]))


@pytest.mark.parametrize("start,goals", [
    ([0.227, 0.0366, 0.3, 0.0], [[0.23, 0.04]]),  # 4.5 mm short of a point goal, beside it: a goal missed
    ([0.2171, 0.0167, 0.5821, 0.0], [[0.2324, 0.0371], [0.2062, 0.2244], [0.304, 0.2211]]),  # a MuJoCo run's replan
])
def test_a_detour_first_leg_backs_off_and_the_route_stays_one_flow(start, goals):
    """Near its next goal the run-in needs a loop (6.9 s instead of 15.6 s with c = 50 mm): the plan
    backs off with a straight push first. Its pushes, integrated here (RK4 on the world-frame
    twist, not the planner's closed-form flow), chain start to start and end on each goal."""
    from pushslider_cg.planning.faces import Relocate

    sp = SliderParams(c=0.05)
    planner = FacePlanner(shape_of(sp), sp, MPC)
    direct = planner.plan(start, 0, goals, back_off=False)
    sched = planner.plan(start, 0, goals)
    assert sched.total_time < 0.8 * direct.total_time, (sched.total_time, direct.total_time)
    first_push = next(p for p in sched.phases if isinstance(p, Push))
    assert first_push.kind == "S"
    x = np.array(start[:3], float)
    ends = []
    for ph in sched.phases:
        if isinstance(ph, Relocate):
            ends.append(x.copy())
            continue
        assert np.allclose(ph.start[:2], x[:2], atol=1e-9) and abs(math.remainder(ph.start[2] - x[2], 2 * math.pi)) < 1e-9
        V, n = ph.twist, 400
        dt = ph.duration / n

        def f(z):
            c, s_ = math.cos(z[2]), math.sin(z[2])
            return np.array([c * V[0] - s_ * V[1], s_ * V[0] + c * V[1], V[2]])
        for _ in range(n):
            k1 = f(x)
            k2 = f(x + 0.5 * dt * k1)
            k3 = f(x + 0.5 * dt * k2)
            k4 = f(x + dt * k3)
            x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        ends.append(x.copy())
    from pushslider_cg.planning.planner import check_goals
    for gp, g in zip(sched.goal_phases, check_goals(goals)):
        assert math.hypot(ends[gp][0] - g.xy[0], ends[gp][1] - g.xy[1]) < 1e-6


def test_an_adapted_c_never_plans_a_loop_back_to_a_goals_run_in(tmp_path):
    """The paper's targets on the exact limit surface (the model keeps the ellipsoid): the adapted c
    moves by more than 3 % while the slider starts a goal's straight run-in on its plan. Planning
    again there (c does not change a straight push at the face's centre) gives a loop back to the
    same run-in: measured 25.9 s and 5.8 rad of heading travelled, against 22.4 s and 2.5 rad."""
    import csv
    import json

    from in_process import main_in_process

    out = tmp_path / "r"
    p = main_in_process("run", "--scenario", "targets", "--set", 'scenario.planner="faces"', "--set",
                        'plant.limit_surface="exact"', "--no-plots", "--quiet", "--out", str(out))
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["success"], s["success_unmet"]
    assert any("adapted c" in e["why"] for e in s["replan_events"])  # the case this is about happened
    with open(out / "trajectory.csv", newline="") as f:
        theta = [float(r["theta"]) for r in csv.DictReader(f)]
    assert max(theta) - min(theta) < 4.0 and s["completion_time_s"] < 24.0, (max(theta) - min(theta), s)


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


def test_the_plans_c_is_the_most_certain_estimate_whichever_face_is_pushed():
    """Two faces' estimates of c, both confident and 13 % apart (a MuJoCo sweep's run): the plan's
    c must not follow the active face, or each switch makes a plan that switches back (83 replans,
    goal 1 never reached). The most certain estimate wins, then the configured c if none is sure."""
    from types import SimpleNamespace

    from pushslider_cg.simulation.face_switching import FaceContact, FaceController

    def ctrl(c, std, confident=True):
        est = SimpleNamespace(std=np.array([std, 1.0]), active=np.array([True, False]), confident=confident)
        return SimpleNamespace(estimator=est, settings=MPC, model_now=lambda: SliderParams(c=c))

    slider = SliderParams()
    contact = FaceContact({0: 0.0, 1: math.pi / 2}, face=0)
    fc = FaceController(contact, {0: ctrl(0.0394, 0.02), 1: ctrl(0.0345, 0.04)}, slider)
    for face in (0, 1, 0):
        contact.face = face
        assert fc.model_now().c == pytest.approx(0.0394)
    fc = FaceController(contact, {0: ctrl(0.0394, 0.02, False), 1: ctrl(0.0345, 0.04, False)}, slider)
    assert fc.model_now().c == slider.c


def test_a_last_goal_missed_at_rest_is_planned_again(tmp_path):
    """A 5 mm sideways push just before the last push ends leaves the slider 3.6 mm off its
    last pose, at rest: the FOM cannot push it sideways, so it would rest there to the end (a
    sweep's run waited 90 s). After LAST_GOAL_SETTLE_S the route is planned again and reaches it."""
    import json

    from in_process import main_in_process

    out = tmp_path / "r"
    p = main_in_process("run", "--scenario", "poses", "--set", 'scenario.planner="faces"', "--set",
                        "scenario.poses=[[0.1,0,0]]", "--set", "scenario.perturbation=[0,0.005,0,0]", "--set",
                        "scenario.perturb_at_s=1.8", "--set", "scenario.duration=20", "--no-plots", "--quiet",
                        "--out", str(out))
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["success"] and s["completion_time_s"] < 8.0, (s["success_unmet"], s["completion_time_s"])
    why = [e["why"] for e in s["replan_events"]]
    assert len(why) == 1 and why[0].startswith("goal 1 missed at rest after its push"), why
