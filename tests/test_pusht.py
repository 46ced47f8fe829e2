"""The Push-T adapter (pushslider_cg/pusht) against gym-pusht itself: every derived parameter
checked by an experiment in the env, frames and units by a push the model predicts, an episode
that succeeds, and the command's messages.  The env tests skip when gym-pusht is missing.

The experiments move the env's own bodies directly (its kinematic agent at a set velocity, one
pymunk sub-step of 0.01 s at a time) except where the adapter's actions are what is tested."""
import builtins
import csv
import json
import math

import numpy as np
import pytest

from pushslider_cg.pusht import __main__ as cli
from pushslider_cg.pusht import adapter as ad


@pytest.fixture(scope="module")
def env():
    pytest.importorskip("gym_pusht")
    from pushslider_cg.pusht.episode import make_env

    e = make_env()
    e.reset(seed=0)
    yield e
    e.close()


def place(env, origin_px, angle, agent_px):
    """The block at the env's pose (origin, angle), the agent at rest at agent_px; twice, a
    sub-step between, so that no contact of the previous experiment (pymunk warm-starts its
    impulses from the last step's contacts) acts on the new placement."""
    _place(env, origin_px, angle, (-100.0, -100.0))
    env.unwrapped.space.step(ad.DT)
    return _place(env, origin_px, angle, agent_px)


def _place(env, origin_px, angle, agent_px):
    u = env.unwrapped
    u.block.angle = angle  # the angle first: setting it turns the body about its centre of gravity
    u.block.position = tuple(origin_px)
    u.block.velocity, u.block.angular_velocity = (0.0, 0.0), 0.0
    u.agent.position, u.agent.velocity = tuple(agent_px), (0.0, 0.0)
    u.space.reindex_shapes_for_body(u.block)
    u.space.reindex_shapes_for_body(u.agent)
    return u


def drive(u, v_px, substeps):
    for _ in range(substeps):
        u.agent.velocity = tuple(v_px)
        u.space.step(ad.DT)


def cog_px(u):
    return np.array(u.block.local_to_world(u.block.center_of_gravity))


def one_substep_twist(env, origin, agent, v):
    """(velocity px/s, angular velocity rad/s) of the block over one sub-step of a push at
    velocity v, the agent first crept into contact at 1/50 of it."""
    u = place(env, origin, 0.0, agent)
    drive(u, np.array(v) * 0.02, 100)
    p0, a0 = cog_px(u), u.block.angle
    drive(u, v, 1)
    return (cog_px(u) - p0) / ad.DT, (u.block.angle - a0) / ad.DT


# ---- what the source says, read off the env's objects ---------------------------------------
def test_the_env_objects_are_what_the_adapter_assumes(env):
    u = env.unwrapped
    assert u.space.damping == 0.0  # velocity x 0^dt: quasi-static
    assert (u.block.mass, u.block.moment) == (ad.MASS, ad.MOMENT_PX2)
    assert tuple(u.block.center_of_gravity) == (0.0, ad.COG_PX)
    assert all(s.friction == 0.0 for s in u.space.shapes)  # body.friction = 1 is no shape's friction
    assert [s.radius for s in u.agent.shapes] == [ad.AGENT_RADIUS_PX]
    assert (u.k_p, u.k_v, u.dt) == (ad.K_P, ad.K_V, ad.DT)
    np.testing.assert_array_equal(u.goal_pose, ad.GOAL_POSE)
    assert u.success_threshold == ad.SUCCESS_COVERAGE


def test_the_project_T_is_the_env_T(env):
    """The T about its centre of gravity, placed at block_state(obs), has the env's vertices."""
    shape = ad.t_shape()
    rng = np.random.default_rng(1)
    for _ in range(5):
        u = place(env, rng.uniform(150, 350, 2), rng.uniform(0, 2 * math.pi), (20.0, 20.0))
        env_pts = np.array([u.block.local_to_world(v) for s in u.block.shapes for v in s.get_vertices()])
        ours = ad.to_world(ad.block_state(u.get_obs()), shape.vertices) / ad.PX
        # every vertex of ours is a vertex of the env's boxes (the boxes add the two inner stem corners)
        d = np.min(np.linalg.norm(ours[:, None] - env_pts[None], axis=2), axis=1)
        assert d.max() < 1e-6
        assert shape.area / ad.PX ** 2 == pytest.approx(120 * 30 + 30 * 90)


def test_frames_and_coverage_match_the_env(env):
    shape = ad.t_shape()
    for seed in range(6):
        obs, _ = env.reset(seed=seed)
        x = ad.block_state(obs)
        np.testing.assert_allclose(ad.env_pose(x), [obs[2], obs[3], obs[4] % (2 * math.pi)], atol=1e-9)
        assert ad.coverage(x, ad.goal_state(), shape) == pytest.approx(env.unwrapped._get_coverage(), abs=1e-9)


# ---- each derived parameter, by experiment ---------------------------------------------------
def test_quasi_static_the_block_stops_when_the_agent_leaves(env):
    u = place(env, (256, 300), 0.0, (276, 300 - 16))
    drive(u, (0, 50), 20)  # a push at 20 px off-centre: it moves and turns
    drive(u, (0, -50), 3)  # the agent leaves
    p0, a0 = cog_px(u), u.block.angle
    drive(u, (0, -50), 10)
    assert np.linalg.norm(cog_px(u) - p0) < 1e-3 and abs(u.block.angle - a0) < 1e-6


def test_centre_of_gravity_45_px_by_pushes_on_the_stem(env):
    """A push along -x on the stem's side at height y turns the block at (y - y_c) v / c^2: the
    centre of gravity's height y_c is 45 px (the area centroid would give 40.7)."""
    for y in (50, 60, 80):
        V, w = one_substep_twist(env, (256, 300), (256 + 30.005, 300 + y), (-50, 0))
        y_c = y - ad.C_PX ** 2 * w / (-V[0])
        assert y_c == pytest.approx(ad.COG_PX, abs=0.3)


def test_limit_surface_c_by_off_centre_pushes_on_the_bar(env):
    """A push along +y on the bar at offset q turns the block at q v / c^2: c^2 = q v / omega.
    The source's 3000 px^2 (I / m) and what pymunk's solver does (C_PX^2 = 3045) within 1 %."""
    for q in (-40, -20, 20, 40):
        V, w = one_substep_twist(env, (256, 300), (256 + q, 300 - 15 - 0.005), (0, 50))
        c2 = q * V[1] / w
        assert c2 == pytest.approx(ad.C_PX ** 2, rel=0.01)
        assert c2 == pytest.approx(ad.MOMENT_PX2 / ad.MASS, rel=0.025)


def test_the_contact_is_frictionless(env):
    """The agent moving obliquely at the bar's centre: a frictional contact would drag the block
    sideways; it moves along the normal only."""
    u = place(env, (256, 300), 0.0, (256, 300 - 16))
    drive(u, (0, 50), 20)
    p0, a0 = cog_px(u), u.block.angle
    drive(u, (40, 50), 10)  # 4 px sideways for every 5 px along the normal
    d = cog_px(u) - p0
    assert d[1] > 4.0 and abs(d[0]) < 0.01 * d[1] and abs(u.block.angle - a0) < 0.005


def test_agent_radius_15_px(env):
    u = place(env, (256, 300), 0.0, (256, 300 - 20))
    for _ in range(200):
        y0 = u.block.position[1]
        drive(u, (0, 5), 1)
        if u.block.position[1] - y0 > 1e-6:
            break
    assert 300 - u.agent.position[1] == pytest.approx(ad.AGENT_RADIUS_PX, abs=0.1)


def test_walls_stop_the_block_at_7_px(env):
    u = place(env, (150, 256), 0.0, (150 + 60 + 16, 256 + 15))
    drive(u, (-60, 0), 400)  # 240 px of push towards x = 0
    xs = [u.block.local_to_world(v).x for s in u.block.shapes for v in s.get_vertices()]
    assert min(xs) == pytest.approx(ad.WALL_INNER_PX[0], abs=0.2)


# ---- the adapter's actions -------------------------------------------------------------------
def test_the_servo_puts_the_agent_where_asked(env):
    obs, _ = env.reset(seed=3)
    servo = ad.AgentServo()
    servo.observe(obs[:2])
    for k in range(8):
        end = obs[:2] + np.array([7.0, -3.0 + k])
        obs, *_ = env.step(servo.action_to_reach(end))
        servo.observe(obs[:2])
        np.testing.assert_allclose(obs[:2], end, atol=1e-4)  # the action is float32


def test_a_straight_push_moves_the_block_as_the_model_predicts(env):
    """Each of the planner's pushes (both faces, straight and both turns) for 1 s through
    env.step, open loop, from the adapter's actions, against the planner's flow of the model:
    the block's centre within 6 % of the distance pushed (5-7 cm) and its heading within 2 deg
    (measured: 0.03 % straight, 0.7 % on the stem's turns, 4.5 % and 1.4 deg on the bar's
    sharpest turns, of 70 mm radius, where the contact point drifts most)."""
    from pushslider_cg.planning.planner import flow
    from pushslider_cg.pusht.controller import PushTController

    ctrl = PushTController()
    u = env.unwrapped
    for m in ctrl.planner.motions:
        face = ctrl.faces[m.face]
        for level in range(3):
            x0, p = np.array([0.256, 0.256, 0.3]), m.p_y[level]
            agent = ad.to_world(x0, [face.contact_point(p) - face.normal * ad.AGENT_RADIUS_PX * ad.PX])[0]
            pose = ad.env_pose(x0)
            place(env, pose[:2], pose[2], agent / ad.PX)
            obs = u.get_obs()
            servo = ad.AgentServo()
            servo.observe(obs[:2])
            for _ in range(10):
                th = ad.block_state(obs)[2] + face.psi  # the face frame's input, resolved in the world
                v = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]]) @ m.u[level]
                obs, *_ = env.step(servo.action_to_reach((ad.agent_position(obs) + ad.STEP_S * v) / ad.PX))
                servo.observe(obs[:2])
            x = ad.block_state(obs)
            pred = flow(np.r_[x0, p][:, None], m.V[level][:, None], 1.0)[:, 0]
            pushed = math.hypot(*(pred[:2] - x0[:2]))
            assert math.hypot(*(x[:2] - pred[:2])) < 0.06 * pushed
            assert abs(math.degrees(math.remainder(x[2] - pred[2], 2 * math.pi))) < 2.0


def test_an_episode_succeeds(env):
    from pushslider_cg.pusht.controller import PushTController
    from pushslider_cg.pusht.episode import run_episode

    ep = run_episode(env, PushTController(), seed=4)
    assert ep.success and ep.max_coverage > 0.95 and ep.steps < 200 and ep.why_failed == ""


def test_an_episode_does_not_depend_on_the_episodes_before_it(env):
    """reset() starts the FOMs afresh: their QP solvers warm-start from their last solution, and
    kept across episodes seed 75 failed in a run of seeds 0-99 that succeeds alone."""
    from pushslider_cg.pusht.controller import PushTController
    from pushslider_cg.pusht.episode import run_episode

    alone = run_episode(env, PushTController(), seed=4)
    ctrl = PushTController()
    run_episode(env, ctrl, seed=9)
    after = run_episode(env, ctrl, seed=4)
    assert (after.steps, after.max_coverage, after.final_error) == (alone.steps, alone.max_coverage, alone.final_error)


# ---- the 95 % coverage and the route's end ---------------------------------------------------------
def _pose_off_goal(env, ex, ey, eth_deg):
    """The block at the goal moved by (ex, ey) m in its own frame and turned by eth_deg; the
    env's own coverage there."""
    g = ad.goal_state()
    c, s = math.cos(g[2]), math.sin(g[2])
    x = g + np.array([c * ex - s * ey, s * ex + c * ey, math.radians(eth_deg)])
    pose = ad.env_pose(x)
    u = place(env, pose[:2], pose[2], (-100.0, -100.0))
    return x, u._get_coverage()


def test_the_coverage_budget_of_the_95_percent_rule(env):
    """The env's coverage of the goal: 2.62 mm along either of the block's axes, or 2.48 deg,
    leave exactly 95 %; the shifts' losses add, a turn's adds at most its own (docs/pusht.md,
    finish.py): coverage >= 1 - (|e_x| + |e_y| + 1.06 mm/deg |e_theta|) / 52.5 mm."""
    for ex, ey, eth in ((2.625e-3, 0, 0), (0, -2.625e-3, 0), (0, 0, 2.484), (0, 0, -2.484)):
        assert _pose_off_goal(env, ex, ey, eth)[1] == pytest.approx(0.95, abs=5e-4)
    for ex, ey, eth in ((1.0e-3, 1.0e-3, 0.3), (-1.2e-3, 0.5e-3, -0.5), (0.3e-3, -2.0e-3, 0.0), (1.2e-3, 1.2e-3, 0)):
        bound = 1 - (abs(ex) + abs(ey) + 1.06e-3 * abs(eth)) / 52.5e-3
        cov = _pose_off_goal(env, ex, ey, eth)[1]
        assert cov >= bound - 5e-4
        if eth == 0:
            assert cov == pytest.approx(bound, abs=1e-3)


def test_a_push_nominal_ends_exactly_at_its_planned_end(env):
    """PushNominal is the push's exact flow at every time (the sampled Plan of push_plan holds a
    step's averaged input within it and falls short where a push ends inside a step: that end
    put the route's last point 1-1.75 mm short of the goal, and the FOM pushed on past it)."""
    from pushslider_cg.planning.faces import Push
    from pushslider_cg.pusht.controller import PushNominal, PushTController

    ctrl = PushTController()
    obs, _ = env.reset(seed=86)
    ctrl.act(obs)
    sched = ctrl.schedule
    pushes = [i for i, ph in enumerate(sched.phases) if isinstance(ph, Push)]
    ends = [sched.phases[j].start for j in pushes[1:]] + [np.r_[ctrl.goal, 0.0]]
    short = []
    for i, end in zip(pushes, ends):
        ph = sched.phases[i]
        for ramp in (0.0, 0.5):
            nom = PushNominal(ph, ramp_s=ramp)
            d = nom.state_at([nom.t_end])[:3, 0] - end[:3]
            d[2] = math.remainder(d[2], 2 * math.pi)
            np.testing.assert_allclose(d, 0.0, atol=1e-9)
            Xs, Us = nom.window(0.0, int(nom.t_end / nom.h) + 2)
            assert Us[0].sum() * nom.h == pytest.approx(ph.duration * ph.u[0], rel=1e-9)  # all of the push
        plan = sched.push_plan(i, 0.1, 13)
        short.append(math.hypot(*(plan.state_at([plan.t_end])[:2, 0] - end[:2])))
    assert max(short) > 1e-3  # what the sampled Plan's end misses by


def test_the_servo_does_not_run_past_a_stop_into_the_block(env):
    """A push at 40 mm/s stopped at a point: the servo's run past it (and back) within the step
    pushes the quasi-static block on, 0.24 mm; with no_overshoot the agent stays short of the
    point in every sub-step and the block ends within 0.1 mm of where it was sent."""
    def push_and_stop(rule):
        u = place(env, (256, 300), 0.0, (256, 300 - 15.0 - 0.01))
        obs = u.get_obs()
        servo = ad.AgentServo()
        servo.observe(obs[:2])
        n = np.array([0.0, 1.0])
        c0 = cog_px(u).copy()
        for _ in range(5):
            obs, *_ = env.step(servo.action_to_reach(obs[:2] + 4.0 * n, no_overshoot=n if rule else None))
            servo.observe(obs[:2])
        obs, *_ = env.step(servo.action_to_reach((256, 300 - 15.01 + 20.5), no_overshoot=n if rule else None))
        servo.observe(obs[:2])
        for _ in range(3):
            obs, *_ = env.step(servo.action_to_reach(obs[:2]))
            servo.observe(obs[:2])
        return (cog_px(u) - c0)[1] - 20.49

    assert push_and_stop(False) > 0.15
    assert abs(push_and_stop(True)) < 0.1
    sub = ad.servo_substeps()
    r = ad.servo_response()
    np.testing.assert_allclose(sub[-1], [r.ax, r.bx, r.cx], rtol=1e-12)


@pytest.mark.parametrize("off", [(1.0e-3, 0.0), (-2.0e-3, 0.0), (0.0, 1.0e-3), (0.0, -1.0e-3), (1.5e-3, -1.0e-3)])
def test_the_finish_nudges_the_block_onto_the_goal(env, off):
    """A block a few mm off the goal (coverage 0.93-0.98): the nudges (the stem's sides below
    the shoulder along the bar, the bar's top or the stem's end along the stem) bring it within
    0.3 mm on each axis, coverage > 0.99, in a few nudges."""
    from pushslider_cg.pusht.controller import PushTController
    from pushslider_cg.pusht.finish import Finisher, goal_error

    ctrl = PushTController()
    g = ad.goal_state()
    x, cov0 = _pose_off_goal(env, *off, 0.0)
    agent = ad.to_world(x, [[0.0, 0.045 + 0.015 + 0.003]])[0]  # behind the bar, where the route's last push leaves it
    pose = ad.env_pose(x)
    u = place(env, pose[:2], pose[2], agent / ad.PX)
    obs = u.get_obs()
    servo = ad.AgentServo()
    servo.observe(obs[:2])
    fin = Finisher(ctrl.shape, ctrl.hull, g, ctrl.settings.clearance, ctrl.settings.relocation_speed)
    for _ in range(150):
        end, along = fin.step(ad.block_state(obs), ad.agent_position(obs))
        obs, *_ = env.step(servo.action_to_reach(end / ad.PX, no_overshoot=along))
        servo.observe(obs[:2])
        if fin.done or fin.gave_up:
            break
    e, eth = goal_error(ad.block_state(obs), g)
    assert fin.done and not fin.gave_up and len(fin.nudges) <= 4
    assert np.all(np.abs(e) <= 0.3e-3) and abs(math.degrees(eth)) < 0.2
    assert u._get_coverage() > 0.99 > cov0


@pytest.mark.parametrize("seed", [50, 105])
def test_a_route_from_near_a_wall_keeps_inside_it(env, seed):
    """Seed 50 starts the block 33 px from the wall at y = 506 and no direct or via route keeps
    it inside: a first push (here a turn off the bar, then the stem) takes it away; seed 105
    starts it pressed into that wall with the bar's top facing it, where the agent cannot reach
    the bar's middle (its action stops at 512 px): the route keeps the agent within reach."""
    from pushslider_cg.pusht.controller import PushTController

    ctrl = PushTController()
    obs, _ = env.reset(seed=seed)
    ctrl.act(obs)
    assert ctrl._wall_violation(ctrl.schedule) == 0.0


@pytest.mark.slow
@pytest.mark.parametrize("seed", [50, 75, 86])
def test_the_first_versions_failures_succeed(env, seed):
    """Seeds 50 (near a wall), 75 and 86 (the route ended 2.9 mm off the goal) failed before the
    exact push nominal, the stop ramp, the finish and the wall-aware first push."""
    from pushslider_cg.pusht.controller import PushTController
    from pushslider_cg.pusht.episode import run_episode

    ep = run_episode(env, PushTController(), seed=seed)
    assert ep.success and ep.steps < 260


# ---- the GIF's overlay -----------------------------------------------------------------------------
def test_the_render_transform_puts_the_agent_where_the_env_paints_it(env):
    """adapter.render_pixels against the picture itself: the centroid of the agent's disc as the
    env paints it (RoyalBlue, its inner disc 1.2 x lighter) is the agent's position converted
    (no y flip, 680 / 512 px per px); a flip would move it by |512 - 2 y| px."""
    for seed in (1, 4, 9):
        obs, _ = env.reset(seed=seed)
        env.unwrapped._last_action = None  # no action cross over the disc
        frame = env.render().astype(int)
        h, w = frame.shape[:2]
        assert (w, h) == (680, 680)
        blue = np.zeros((h, w), bool)
        for rgb in ((65, 105, 225), (78, 126, 255)):
            blue |= np.all(np.abs(frame - rgb) <= 12, axis=2)
        rows, cols = np.nonzero(blue)
        ours = ad.render_pixels(ad.agent_position(obs), w, h)[0]
        np.testing.assert_allclose([cols.mean(), rows.mean()], ours, atol=1.0)


def test_the_overlay_starts_the_route_on_the_block_centre(env):
    """The route's first point (the plan's start: the block's centre of gravity when it planned)
    is drawn where the env draws the block's centre of gravity: the pymunk body's own point,
    converted by the env's render transform (gym_pusht's to_pygame on its 512 px surface, then
    cv2.resize's pixel centres to the render's size), within to_pygame's rounding (0.5 surface
    px = 0.66 render px); and the pixel there has the route's colour."""
    pytest.importorskip("PIL")
    import pygame
    from gym_pusht.envs import pymunk_override

    from pushslider_cg.pusht.controller import PushTController
    from pushslider_cg.pusht.render import ROUTE, overlay

    ctrl = PushTController()
    for seed in (4, 86):
        obs, _ = env.reset(seed=seed)
        ctrl.reset()
        ctrl.act(obs)  # the first plan: from the block as it is
        frame = env.render()
        h, w = frame.shape[:2]
        u = env.unwrapped
        surface_px = pymunk_override.to_pygame(u.block.local_to_world(u.block.center_of_gravity),
                                               pygame.Surface((512, 512)))
        env_px = (np.array(surface_px, float) + 0.5) * np.array([w, h]) / 512 - 0.5
        view = ctrl.plan_view(obs)
        ours = ad.render_pixels(view.route[:1], w, h)[0]
        assert np.linalg.norm(ours - env_px) <= 0.71
        img = np.asarray(overlay(frame, view, seed, 0, 0.0))
        c = np.round(ours).astype(int)
        assert tuple(img[c[1], c[0]]) == ROUTE
        # and the route ends on the goal's centre of gravity, inside the green goal
        end = ad.render_pixels(view.route[-1:], w, h)[0]
        np.testing.assert_allclose(end, ad.render_pixels(ad.goal_state()[:2], w, h)[0], atol=0.05)


# ---- the command -------------------------------------------------------------------------------
def test_the_command_writes_its_files(env, tmp_path, capsys):
    assert cli.main(["--episodes", "1", "--seed", "4", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "success        1 / 1 = 100.0 %" in out and "Wilson interval" in out
    rows = list(csv.DictReader(open(tmp_path / "episodes.csv")))
    assert rows[0]["seed"] == "4" and rows[0]["success"] == "1"
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["episodes"] == 1 and s["success_rate"] == 1.0 and len(s["interval"]) == 2
    assert s["steps_to_success"]["median"] == int(rows[0]["steps"])


def test_the_command_writes_a_gif_with_the_plan_drawn(env, tmp_path, capsys):
    pytest.importorskip("PIL")
    from PIL import Image

    from pushslider_cg.pusht.render import ROUTE

    assert cli.main(["--episodes", "1", "--seed", "4", "--out", str(tmp_path), "--gif", "4"]) == 0
    steps = int(list(csv.DictReader(open(tmp_path / "episodes.csv")))[0]["steps"])
    im = Image.open(tmp_path / "episode-4.gif")
    assert im.size == (680, 680) and im.n_frames == steps + 1
    im.seek(steps // 2)
    rgb = np.asarray(im.convert("RGB")).reshape(-1, 3).astype(int)
    near = lambda img: np.all(np.abs(img - np.array(ROUTE)) <= 30, axis=1)  # noqa: E731 (the GIF's palette)
    assert near(rgb).sum() > 200  # the route is drawn...
    assert not near(env.render().reshape(-1, 3).astype(int)).any()  # ... and the env draws no orange


def test_missing_gym_pusht_is_one_line_and_exit_2(monkeypatch, capsys):
    real = builtins.__import__

    def no_gym_pusht(name, *args, **kwargs):
        if name.split(".")[0] == "gym_pusht":
            raise ImportError("No module named 'gym_pusht'")
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_gym_pusht)
    assert cli.main(["--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "pip install 'pushslider_cg[pusht]'" in err


@pytest.mark.parametrize("args,needle", [
    (["--episodes", "0"], "--episodes must be an integer in [1, 100000], got 0"),
    (["--episodes", "x"], "invalid int value: 'x'"),
    (["--seed", "-1"], "--seed must be >= 0, got -1"),
    (["--gif", "1"], "--gif writes into the --out folder"),
    (["--gif", "a,b", "--out", "x"], "--gif takes comma-separated seeds"),
    (["--frobnicate"], "unrecognized arguments: --frobnicate"),
])
def test_bad_arguments_are_one_line_and_exit_2(args, needle, capsys):
    assert cli.main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err
