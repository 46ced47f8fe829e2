"""The track scenario: user references, made feasible, tracked in time.

Independent checks: the nominal is re-integrated here with RK4 of the compiled sticking
dynamics (not the planner's closed-form flow nor the optimisation's); the cone margin is
read from the compiled linearisation's cone rows; the curves are checked on their own
samples (closure, width, curvature by finite differences); the reported deviation against a
distance computed here; the lag against a log shifted by a known time.
"""
import math

import numpy as np
import pytest

from pushslider_cg import config as config_mod
from pushslider_cg.dynamics import native
from pushslider_cg.planning import references as refs
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.simulation.plant import Plant
from pushslider_cg.simulation.simulate import RunLog, Tick, run_closed_loop, summarize

from independent import stick_rk4 as _stick_rk4  # noqa: E402
from in_process import main_in_process  # noqa: E402

MPC = MPCSettings(v_t_max=0.3)




def _curvature(xy):
    d1 = np.gradient(xy, axis=1)
    d2 = np.gradient(d1, axis=1)
    return np.abs(d1[0] * d2[1] - d1[1] * d2[0]) / np.hypot(*d1) ** 3


def test_eight_is_the_peers_lemniscate_with_its_size_speed_and_radius():
    ref = refs.analytic_reference("eight", 0.3, 0.05, 1)
    assert np.hypot(*(ref.xy[:, -1] - ref.xy[:, 0])) < 1e-9  # closed
    # sliding_pack's generate_traj_eight(0.3): x = 0.3 sin s, y = 0.3 sin s cos s
    assert np.ptp(ref.xy[0]) == pytest.approx(0.6, rel=1e-6) and np.ptp(ref.xy[1]) == pytest.approx(0.3, rel=1e-5)
    np.testing.assert_allclose(ref.xy[1] ** 2, ref.xy[0] ** 2 * (1 - (ref.xy[0] / 0.3) ** 2), atol=1e-12)  # y^2 = x^2 (1 - x^2/a^2)
    # the tightest bend, from the samples, against the closed form of the parametric curve
    u = np.linspace(0, 2 * math.pi, 400001)
    k = np.abs(0.3 * np.cos(u) * -0.6 * np.sin(2 * u) - 0.3 * np.cos(2 * u) * -0.3 * np.sin(u)) \
        / np.hypot(0.3 * np.cos(u), 0.3 * np.cos(2 * u)) ** 3
    assert 1 / _curvature(ref.xy).max() == pytest.approx(1 / k.max(), rel=2e-3)
    assert 1 / k.max() == pytest.approx(0.0626, abs=2e-4)  # as the module says
    # a figure-eight: it crosses itself at the origin half way round, heading the other diagonal
    mid = ref.xy.shape[1] // 2
    assert np.hypot(*ref.xy[:, mid]) < 1e-6
    assert ref.tangent_heading(ref.t[mid]) == pytest.approx(3 * math.pi / 4, abs=1e-3)
    assert ref.tangent_heading(0.0) == pytest.approx(math.pi / 4, abs=1e-3)
    # constant speed: equal arc length per unit time
    np.testing.assert_allclose(np.diff(ref.s) / np.diff(ref.t), 0.05, rtol=1e-9)
    assert ref.duration == pytest.approx(ref.length / 0.05)


def test_circle_and_ellipse_shapes():
    c = refs.analytic_reference("circle", 0.3, 0.05, 2)
    np.testing.assert_allclose(np.hypot(c.xy[0], c.xy[1] - 0.15), 0.15, atol=1e-12)
    assert c.length == pytest.approx(2 * math.pi * 0.3, rel=1e-6)  # two laps
    e = refs.analytic_reference("ellipse", [0.36, 0.3], 0.05, 1)
    assert np.ptp(e.xy[0]) == pytest.approx(0.36) and np.ptp(e.xy[1]) == pytest.approx(0.3)


@pytest.fixture(scope="module")
def circle_plan():
    ref = refs.analytic_reference("circle", 0.3, 0.08, 1)
    return ref, refs.feasible_plan(ref, SliderParams(), MPC, 0.8)


def test_feasible_nominal_satisfies_the_sticking_dynamics_and_bounds(circle_plan):
    ref, fr = circle_plan
    plan = fr.plan
    x1 = _stick_rk4(plan.Xs[:, :-1], plan.Us, plan.h)
    assert float(np.max(np.abs(x1 - plan.Xs[:, 1:]))) < 1e-9
    U, X = plan.Us, plan.Xs
    assert np.all(U[0] >= MPC.v_n_min - 1e-12) and np.all(U[0] <= 0.9 * MPC.v_n_max + 1e-12)
    assert np.all(np.abs(U[1]) <= MPC.v_t_max + 1e-12) and np.all(X[3] == 0.0)
    K = U.shape[1]
    lin = native.load().fn["pscg_linearize"].map(K)
    dyn = native.load().fn["pscg_dynamics"].map(K)
    s = np.tile(SliderParams().vector()[:, None], (1, K))
    G = np.asarray(lin(X[:, :-1], U, s, np.zeros((1, K)))[5])  # -h: >= 0 where a cone row holds
    margin = (1 - 0.8) * np.asarray(dyn(X[:, :-1], U, s)[1])[0] * U[0]
    assert np.all(G[0] >= margin - 1e-7) and np.all(G[1] >= margin - 1e-7)


def test_feasible_circle_stays_on_the_reference(circle_plan):
    ref, fr = circle_plan
    tk = fr.plan.t[:fr.deviation_m.size]
    d = np.hypot(*(fr.plan.Xs[:2, :tk.size] - ref.position(tk)))
    np.testing.assert_allclose(fr.deviation_m, d, atol=1e-12)
    assert fr.max_deviation_m < 1e-3 and fr.deviations == []


def test_a_sharp_corner_is_reported_where_and_how_much(tmp_path):
    p = tmp_path / "corner.csv"
    p.write_text("x,y\n0,0\n0.3,0\n0.3,0.3\n")
    ref = refs.load_waypoints(p, 0.05)
    fr = refs.feasible_plan(ref, SliderParams(), MPC, 0.8)
    assert len(fr.deviations) == 1
    d = fr.deviations[0]
    assert math.dist(d.xy, (0.3, 0.0)) < 0.01 and d.t_peak == pytest.approx(6.0, abs=0.2)
    assert d.arc_length == pytest.approx(0.3, abs=0.01)
    # the reported amount is the plan's distance from the reference at that time, measured here
    k = int(round(d.t_peak / fr.plan.h))
    assert d.max_m == pytest.approx(math.dist(fr.plan.Xs[:2, k], ref.position([d.t_peak])[:, 0]), rel=1e-9)
    assert d.max_m > 0.005  # a 90 deg corner is far beyond the turning radius
    # away from the corner the plan is back on the reference
    assert fr.deviation_m[int(1.0 / fr.plan.h)] < 1e-3 and fr.deviation_m[int(11.0 / fr.plan.h)] < 1e-3


def test_waypoint_timing_and_heading(tmp_path):
    p = tmp_path / "w.csv"
    p.write_text("x,y,theta_deg,t\n0,0,0,0\n0.1,0,0,1\n0.2,0,0,3\n")
    ref = refs.load_waypoints(p, 0.05)
    np.testing.assert_allclose(ref.position([0.5, 2.0]), [[0.05, 0.15], [0.0, 0.0]])
    assert ref.heading([1.0])[0] == 0.0
    q = tmp_path / "v.csv"
    q.write_text("x,y\n0,0\n0.1,0\n0.1,0.1\n")  # without t: the speed sets the timing
    assert refs.load_waypoints(q, 0.05).t[-1] == pytest.approx(4.0)


@pytest.mark.parametrize("text, needle", [
    ("x,z\n0,0\n1,1\n", "missing column 'y'"),
    ("x,y\n0,0\n0.1,nan\n", "row 3, column y is not a finite number ('nan')"),
    ("x,y\n0,0\n0.1,abc\n", "row 3, column y is not a finite number ('abc')"),
    ("x,y,t\n0,0,0\n0.1,0,2\n0.2,0,1\n", "t must increase strictly, but row 4 has t = 1 after t = 2"),
    ("x,y\n0,0\n", "needs at least 2 waypoints"),
    ("x,y,speed\n0,0,1\n1,0,1\n", "unknown column 'speed'"),
])
def test_bad_waypoint_files(tmp_path, text, needle):
    p = tmp_path / "w.csv"
    p.write_text(text)
    with pytest.raises(ValueError, match=None) as e:
        config_mod.RunConfig(scenario_name="track", scenario={"reference": "file", "path": str(p)}).validate()
    assert needle in str(e.value) and "\n" not in str(e.value)


def test_bad_files_on_the_command_line(tmp_path):
    p = tmp_path / "w.csv"
    p.write_text("x,y,t\n0,0,0\n0.1,0,0\n")
    for path, needle in ((p, "t must increase strictly"), (tmp_path / "missing.csv", "not found")):
        # run.main in-process: the message of `python -m` without an interpreter start (~0.6 s) each
        r = main_in_process("run", "--scenario", "track", "--set", 'scenario.reference="file"',
                            "--set", f'scenario.path="{path}"', "--out", str(tmp_path / "o"), "--quiet")
        lines = r.stderr.strip().splitlines()
        assert r.returncode == 2 and len(lines) == 1 and needle in lines[0], r.stderr


@pytest.mark.parametrize("kw, needle", [
    ({"reference": "square"}, "unknown scenario.reference 'square'"),
    ({"size": -0.1}, "scenario.size must be positive"),
    ({"size": [0.3, 0.2]}, "scenario.size must be a number"),
    ({"reference": "file"}, "scenario.path must name a waypoints CSV"),
    ({"path": "w.csv"}, "scenario.path applies to reference = \"file\" only"),
    ({"laps": 0}, "scenario.laps must be an integer >= 1"),
    ({"speed": 0.095}, "scenario.speed (0.095 m/s) must lie within"),
    ({"turn_fraction": 1.0}, "scenario.turn_fraction must lie in (0, 1)"),
    ({"tolerance": 0}, "scenario.tolerance must be positive"),
    ({"contact": "edge"}, "unknown scenario.contact 'edge'"),
])
def test_bad_track_settings(kw, needle):
    with pytest.raises(ValueError) as e:
        config_mod.RunConfig(scenario_name="track", scenario=kw).validate()
    assert needle in str(e.value)


def test_time_lag_is_measured():
    """A driven path that runs exactly 0.3 s behind the reference has a lag of 0.3 s."""
    from pushslider_cg.simulation.track import _lag

    ref = refs.analytic_reference("circle", 0.3, 0.05, 1)
    ts = np.arange(2.0, 15.0, 0.03)
    xy = ref.position(ts - 0.3)
    lag = _lag(ref, ts, np.vstack([xy, np.zeros((2, ts.size))]).T)
    assert lag["median_s"] == pytest.approx(0.3, abs=0.006) and lag["max_abs_s"] == pytest.approx(0.3, abs=0.006)


def test_circle_tracked_in_closed_loop_within_2mm():
    cfg = config_mod.RunConfig(scenario_name="track", scenario={"reference": "circle", "size": 0.3}).validate()
    sc = cfg.make_scenario()
    log = run_closed_loop(sc, FOMController(cfg.model_params(), cfg.mpc_settings()), Plant(cfg.plant_params()))
    s = summarize(log, sc, "fom", "osqp")
    assert s["success"] and s["stop_code"] == "duration" and not s["contact_lost"], s["success_unmet"]
    e = s["error_vs_reference"]
    assert e["rms_m"] < 0.002 and e["max_m"] < 0.005
    # the summary's errors, recomputed here from the ticks against the reference
    ts = np.array([k.t for k in log.ticks])
    xs = np.array([k.x for k in log.ticks])
    late = ts >= 2.0
    d = np.hypot(*(xs[late, :2].T - sc.ref.position(ts[late])))
    assert e["max_m"] >= d.max() - 1e-12 and abs(s["time_lag_s"]["median_s"]) < 0.05
    # the slider really went round: its heading turned through a full turn
    assert np.ptp(np.unwrap(xs[:, 2])) > 2 * math.pi * 0.95


@pytest.mark.slow
def test_the_peers_eight_is_cut_at_its_four_tight_bends_and_tracked_within_the_issue_bounds():
    """The issue's figure-eight (0.3 m, 5 cm/s, square slider): its bends of 6.26 cm radius are
    tighter than the slider turns, so the plan reports four stretches, one per bend, each
    centred where the reference's curvature peaks; closed loop RMS <= 2 mm, max <= 5 mm."""
    cfg = config_mod.RunConfig(scenario_name="track", scenario={"reference": "eight"}).validate()
    sc = cfg.make_scenario()
    log = run_closed_loop(sc, FOMController(cfg.model_params(), cfg.mpc_settings()), Plant(cfg.plant_params()))
    s = summarize(log, sc, "fom", "osqp")
    assert s["success"] and not s["contact_lost"], s["success_unmet"]
    e = s["error_vs_reference"]
    assert e["rms_m"] <= 0.002 and e["max_m"] <= 0.005
    devs = sc.feasible.deviations
    assert len(devs) == 4 and 0.002 < sc.feasible.max_deviation_m < 0.005
    kappa = _curvature(sc.ref.xy)
    for d in devs:  # each stretch holds one of the curvature peaks of the reference
        i0, i1 = np.searchsorted(sc.ref.t, [d.t_start, d.t_end])
        assert 1 / kappa[i0:i1].max() < 0.07


def _hybrid_rk45(x0, Us, h, slider):
    """The symbolic hybrid model (CasADi's SX, not the compiled C the plan used) integrated by
    scipy's adaptive RK45 with a tight tolerance, one period at a time."""
    from scipy.integrate import solve_ivp

    from independent import sx_functions

    hyb = sx_functions()["pscg_hybrid"]
    s = slider.vector()
    xs = [np.array(x0, float)]
    for k in range(Us.shape[1]):
        u = Us[:, k]
        r = solve_ivp(lambda t, x: np.asarray(hyb(x, u, s)[0]).ravel(), (0.0, h), xs[-1], rtol=1e-10, atol=1e-12)
        xs.append(r.y[:, -1])
    return np.array(xs).T


def test_a_free_contact_follows_a_circle_that_the_centred_contact_cannot():
    """c = 50 mm (MuJoCo's box on its corners): the centred push turns on 19 cm at the least, the
    circle of 0.3 m has 15 cm; over 8 s the centred plan leaves it by more than 2 cm, the free contact's
    plan (off the centre) stays within 0.5 mm. Its nominal is the hybrid model's motion (checked
    with the symbolic model and an adaptive integrator) and keeps |p_y| within 0.9 p_y_max."""
    slider = SliderParams(c=0.05)
    ref = refs.analytic_reference("circle", 0.3, 0.05, 1).until(8.0)  # 0.4 m of it: the same bend, a shorter solve
    centred = refs.feasible_plan(ref, slider, MPC, 0.95)
    free = refs.feasible_plan(ref, slider, MPC, 0.95, contact="free")
    assert centred.max_deviation_m > 0.02 and free.max_deviation_m < 0.0005, (centred.max_deviation_m,
                                                                               free.max_deviation_m)
    Xs, Us = free.plan.Xs, free.plan.Us
    assert np.abs(Xs[3]).max() <= 0.9 * MPC.p_y_max + 1e-12 and np.abs(Xs[3]).min() > 0.002  # off the centre
    K = free.deviation_m.size - 1
    idx = np.linspace(0, K - 10, 3).astype(int)  # three stretches, each integrated from the plan's own state
    for k in idx:
        got = _hybrid_rk45(Xs[:, k], Us[:, k:k + 10], MPC.h, slider)
        np.testing.assert_allclose(got, Xs[:, k:k + 11], atol=1e-6)
    assert np.all(Us[0, :K] > 0) and np.abs(Us[1]).max() <= MPC.v_t_max + 1e-12


def test_a_free_contact_keeps_its_sticking_pushes_off_the_cone_edges():
    """The free contact's first solve rides the cone's edge (the smallest offset that makes the
    turn), where a real contact creeps; its second keeps the sticking periods within turn_fraction
    of the cone, softly. By the symbolic model's cone at each period of the nominal, against the
    band (1 - 0.6) / 2 of the cone's width inside each edge: at 0.6 every sticking period keeps
    at least 2 / 3 of the band, at 0.99 most keep less than half of it; both stay on the circle."""
    from independent import sx_functions

    slider = SliderParams(c=0.05)
    ref = refs.analytic_reference("circle", 0.3, 0.05, 1).until(8.0)
    dyn = sx_functions()["pscg_dynamics"]

    def clearances(fr, k):
        Xs, Us = fr.plan.Xs, fr.plan.Us
        K = fr.deviation_m.size - 1
        out = []
        for i in range(K):
            if abs(Xs[3, i + 1] - Xs[3, i]) > 1e-7:
                continue  # a slip: on an edge by definition
            _, gamma = dyn(Xs[:, i], Us[:, i], slider.vector())
            g_t, g_b = float(gamma[0]), float(gamma[1])
            v_n, v_t = Us[:, i]
            band = 0.5 * (1 - k) * (g_t - g_b) * v_n
            out.append(min(g_t * v_n - v_t, v_t - g_b * v_n) / band)  # 1: the band kept, 0: on the edge
        return np.array(out)

    kept = refs.feasible_plan(ref, slider, MPC, 0.6, contact="free")
    ridden = refs.feasible_plan(ref, slider, MPC, 0.99, contact="free")
    c_kept, c_ridden = clearances(kept, 0.6), clearances(ridden, 0.6)
    assert c_kept.size > 200 and c_kept.min() > 2 / 3, c_kept.min()
    assert np.mean(c_ridden < 0.5) > 0.5, np.mean(c_ridden < 0.5)
    assert kept.max_deviation_m < 0.0005 and ridden.max_deviation_m < 0.0005
    assert np.abs(kept.plan.Xs[3]).max() > np.abs(ridden.plan.Xs[3]).max() + 0.002  # the turn bought by more offset


@pytest.mark.slow
def test_the_eight_with_a_free_contact_slides_to_the_other_side_and_stays_within_half_a_millimetre():
    """The lemniscate's bends of 6.26 cm turn both ways: the plan moves the contact across the
    face by sliding where the curvature changes sign, and stays within 0.5 mm of the reference
    (the centred plan cuts the bends by 4 mm). Where p_y changes, the pusher's v_t lies outside
    the motion cone (sliding), by the symbolic model's cone; where it sticks, inside."""
    from independent import sx_functions

    slider = SliderParams()
    ref = refs.analytic_reference("eight", 0.3, 0.05, 1)
    fr = refs.feasible_plan(ref, slider, MPC, 0.95, contact="free")
    assert fr.max_deviation_m < 0.0005, fr.max_deviation_m
    Xs, Us = fr.plan.Xs, fr.plan.Us
    K = fr.deviation_m.size - 1
    assert Xs[3, :K].max() > 0.002 and Xs[3, :K].min() < -0.002  # both sides of the centre
    dyn = sx_functions()["pscg_dynamics"]
    moved = np.abs(np.diff(Xs[3, :K + 1])) > 1e-6
    assert 0 < moved.sum() < 0.3 * K
    for k in range(K):
        _, gamma = dyn(Xs[:, k], Us[:, k], slider.vector())
        g_t, g_b = float(gamma[0]), float(gamma[1])
        v_n, v_t = Us[:, k]
        if moved[k]:
            assert v_t > g_t * v_n - 1e-6 or v_t < g_b * v_n + 1e-6, k


@pytest.mark.slow
def test_a_free_contact_closes_the_loop_on_an_off_centre_circle(tmp_path):
    """The plant and the model at c = 50 mm: the circle is tracked with the contact off the
    centre, RMS below 1 mm after 2 s."""
    import json

    out = tmp_path / "r"
    p = main_in_process("run", "--scenario", "track", "--set", 'scenario.reference="circle"', "--set",
                        'scenario.contact="free"', "--set", "plant.c=0.05", "--set", "model.c=0.05", "--no-plots",
                        "--quiet", "--out", str(out))
    assert p.returncode == 0, p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["success"] and s["error_vs_reference"]["rms_m"] < 0.001, s["error_vs_reference"]
    assert "the contact free: p_y from" in p.stderr


def test_track_summary_fails_a_run_off_the_reference():
    """The success rule: a log that stays at the start is far off the reference after 2 s."""
    cfg = config_mod.RunConfig(scenario_name="track", scenario={"reference": "circle", "duration": 3.0}).validate()
    sc = cfg.make_scenario()
    sc.attach(cfg.model_params(), cfg.mpc_settings())
    x0 = sc.initial_state()
    sc.prepare(x0)
    log = RunLog("track")
    for k in range(100):
        log.ticks.append(Tick(0.03 * k, x0.copy(), np.zeros(2), "M3", "stick", 1e-3, {}))
    log.final_state, log.final_t = x0, 3.0
    s = summarize(log, sc, "fom", "osqp")
    assert not s["success"] and "max position error" in s["success_unmet"][0]


def test_a_track_sweep_perturbs_in_time_and_aggregates_the_errors(tmp_path):
    """The sweep's track branches: a perturbation at a drawn time, the track columns of the
    rows, and the track part of the aggregate (from the rows)."""
    import csv
    import json

    from pushslider_cg import sweep

    out = tmp_path / "s"
    args = ["--scenario", "track", "--runs", "2", "--seed", "4", "--workers", "1",
            "--set", 'scenario.reference="circle"', "--set", "scenario.speed=0.08", "--set", "scenario.duration=5",
            "--perturb-max", "0", "0.003", "3", "0", "--perturb-window", "3", "4",
            "--mu-p-mismatch", "0.2", "--quiet", "--no-plot", "--out", str(out)]
    assert sweep.main(args) == 0
    conds = sweep.make_conditions(sweep.build_parser().parse_args(args))
    sc = sweep.run_config({"scenario": {"reference": "circle"}, "plant": {}, "model": {}, "mpc": {}, "disturbance": {}},
                          "track", conds[0], {}).make_scenario()
    assert sc.perturb_at_s == conds[0]["perturb_at_s"] and 3.0 <= sc.perturb_at_s <= 4.0
    assert list(sc.perturbation) == conds[0]["perturb"]
    rows = list(csv.DictReader((out / "runs.csv").open()))
    assert len(rows) == 2 and all(r["error"] == "" for r in rows)
    for r in rows:
        assert float(r["track_rms_mm"]) <= float(r["track_max_mm"])
        assert (r["success"] == "True") == (float(r["track_max_mm"]) < 5.0 and r["contact_lost"] == "False")
    agg = json.loads((out / "aggregate.json").read_text())
    assert agg["track"]["max_mm"]["max"] == pytest.approx(max(float(r["track_max_mm"]) for r in rows), rel=1e-5)


def test_file_heading_is_followed_where_feasible_and_reported_where_not(tmp_path):
    """A straight push keeps the heading along the path: theta_deg = 0 along +x is followed;
    theta_deg = 20 along +x is not possible while sticking and shows as a heading deviation."""
    for theta, feasible in ((0.0, True), (20.0, False)):
        p = tmp_path / f"h{theta:g}.csv"
        p.write_text("x,y,theta_deg\n" + "".join(f"{0.02 * i:.3f},0,{theta}\n" for i in range(11)))
        fr = refs.feasible_plan(refs.load_waypoints(p, 0.05), SliderParams(), MPC, 0.8)
        hd = np.degrees(np.abs(fr.plan.Xs[2, :fr.deviation_m.size] - math.radians(theta)))  # measured here
        np.testing.assert_allclose(fr.heading_deviation_deg, hd, atol=1e-9)
        if feasible:
            assert hd.max() < 0.1 and fr.max_deviation_m < 5e-4  # (the stop falls between two samples)
        else:
            assert hd.max() > 5.0 or fr.max_deviation_m > 0.005


def test_the_errors_figure_draws_the_plans_contact_only_when_it_leaves_the_centre():
    """contact = "free": the p_y panel shows the plan's p_y in mm beside the run's (where the plan
    slides); a centred plan adds nothing."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from types import SimpleNamespace

    from pushslider_cg.planning.planner import Plan
    from pushslider_cg.report.track_plots import draw_planned_contact

    h, n = 0.03, 50
    t = h * np.arange(n)
    for p_y, drawn in ((np.linspace(0.001, -0.003, n), True), (np.zeros(n), False)):
        Xs = np.vstack([0.05 * t, np.zeros(n), np.zeros(n), p_y])
        plan = Plan(t=t, Xs=Xs, Us=np.zeros((2, n - 1)), h=h, t_end=t[-1], goal_times=[], segments=[],
                    primitives=SimpleNamespace(twist=lambda U: np.zeros((3, U.shape[1]))))
        fig, ax = plt.subplots()
        run = SimpleNamespace(t=t[:-1:2] + 0.5 * h)  # mid-period: the plan's p_y is that period's
        assert draw_planned_contact(ax, run, SimpleNamespace(plans=[(0.0, plan)])) is drawn
        lines = [ln for ln in ax.get_lines() if ln.get_label() == "p_y of the plan"]
        assert len(lines) == int(drawn)
        if drawn:
            np.testing.assert_allclose(lines[0].get_ydata(), 1e3 * p_y[:-1:2], atol=1e-9)
        plt.close(fig)
