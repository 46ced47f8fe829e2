"""Checks added for the survivors of tools/mutants.py's one-mutant-per-module probe (issue 23):
each test names the mutant it kills; the expected values are computed here, independently."""
import math

import numpy as np
import pytest
from scipy import integrate

from pushslider_cg.dynamics import codegen
from pushslider_cg.dynamics.params import SliderParams, mean_radius_rectangle


def test_write_rewrites_a_changed_file_and_only_it(tmp_path):
    """Kills codegen_no_rewrite: a generated file edited (or stale) is written again."""
    files = [codegen.GeneratedFile("a.c", "int a;\n"), codegen.GeneratedFile("b.c", "int b;\n")]
    assert codegen.write(tmp_path, files) == ["a.c", "b.c"]
    (tmp_path / "b.c").write_text("int stale;\n")
    assert codegen.write(tmp_path, files) == ["b.c"] and (tmp_path / "b.c").read_text() == "int b;\n"
    assert codegen.write(tmp_path, files) == []  # idempotent
    assert codegen.stale(tmp_path, files) == []


def test_mean_radius_of_a_12_x_5_rectangle_is_the_integral():
    """Kills params_mean_radius_unit: the mean |r| over the rectangle by numerical quadrature."""
    a, b = 0.12, 0.05
    val, _ = integrate.dblquad(lambda y, x: math.hypot(x, y), -a / 2, a / 2, -b / 2, b / 2, epsabs=1e-12)
    assert abs(mean_radius_rectangle(a, b) - val / (a * b)) < 1e-9
    assert abs(SliderParams(a=a, b=b).c - val / (a * b)) < 1e-9


# ---- survivors of the second per-module run (each test names its mutant) -----------------------
def test_clarabel_refuses_a_solve_it_did_not_finish():
    """Kills clarabel_any_status_ok. min x^2/2 + y^2 - x + 3y s.t. x + y = 1, -2 <= x - y <= 0.5:
    on the line the cost is 1.5 x^2 - 6 x + 4 (minimum at x = 2, x - y = 3, outside), so the
    upper row binds: x = 0.75, y = 0.25, cost 0.34375. Stopped after one iteration, or on an
    infeasible problem, there is no answer: not ok, no z, cost nan."""
    pytest.importorskip("clarabel")
    import scipy.sparse as sp

    from pushslider_cg.mpc.solvers import make_solver

    P, q = sp.csc_matrix(np.diag([1.0, 2.0])), np.array([-1.0, 3.0])
    A, lo, hi = sp.csc_matrix(np.array([[1.0, 1.0], [1.0, -1.0]])), np.array([1.0, -2.0]), np.array([1.0, 0.5])
    solver = make_solver("clarabel")
    solver.setup(P, q, A, lo, hi)
    r = solver.solve()
    assert r.ok and np.allclose(r.z, [0.75, 0.25], atol=1e-6) and abs(r.cost - 0.34375) < 1e-6
    stopped = make_solver("clarabel", max_iter=1)
    stopped.setup(P, q, A, lo, hi)
    r = stopped.solve()
    assert not r.ok and r.z is None and math.isnan(r.cost) and r.iterations <= 1, r
    # x >= 1 and x <= 0: no point at all
    infeasible = make_solver("clarabel")
    infeasible.setup(P, q, sp.csc_matrix(np.array([[1.0, 0.0], [1.0, 0.0]])), np.array([1.0, -np.inf]),
                     np.array([np.inf, 0.0]))
    r = infeasible.solve()
    assert not r.ok and r.z is None and math.isnan(r.cost), r


def test_tracker_never_jumps_past_its_look_ahead():
    """Kills tracking_projection_unclipped. A slider far ahead of the nominal: each call moves tau
    on by at most the look-ahead (ceil(0.4 / h) samples of h), until it reaches the slider's own
    time, on a straight push and on a turn."""
    from pushslider_cg.dynamics.params import MPCSettings
    from pushslider_cg.planning.planner import plan_path
    from pushslider_cg.planning.tracking import PathTracker

    mpc = MPCSettings(v_t_max=0.3)
    for goals, t_slider in (([[0.5, 0.0]], 1.0), ([[0.2, 0.12, 90.0]], 1.3)):
        plan = plan_path([0, 0, 0, 0], goals, mpc=mpc)
        step = math.ceil(0.4 / plan.h - 1e-9) * plan.h  # the look-ahead in whole samples
        assert plan.t_end > t_slider > 2 * step
        x = plan.state_at([t_slider])[:, 0]
        tr = PathTracker(plan, look_ahead_s=0.4)
        taus = [tr.project(x) for _ in range(4)]
        want = [min(k * step, t_slider) for k in (1, 2, 3, 4)]
        np.testing.assert_allclose(taus, want, atol=1e-6)


def test_family_colours_start_each_hue_with_its_tab10_colour():
    """Kills palette_off_by_one. The paper's families (and up1 / down1, the same schedules) take
    the tab10 colour of their hue; up<k> takes the k-th shade of orange: five different oranges."""
    import colorsys

    from matplotlib.colors import to_hex, to_rgb

    from pushslider_cg.report.palette import family_color

    assert family_color("M1") == family_color("up1") == to_hex("tab:orange")
    assert family_color("M2") == family_color("down1") == to_hex("tab:green")
    assert family_color("M3") == family_color("stick") == to_hex("tab:blue")
    ups = [family_color(f"up{k}") for k in range(1, 6)]
    downs = [family_color(f"down{k}") for k in range(1, 6)]
    assert len(set(ups)) == 5 and len(set(downs)) == 5
    hue = lambda c: 360 * colorsys.rgb_to_hsv(*to_rgb(c))[0]  # noqa: E731
    assert all(10 <= hue(c) <= 40 for c in ups), [hue(c) for c in ups]  # orange
    assert all(90 <= hue(c) <= 150 for c in downs), [hue(c) for c in downs]  # green


def test_progress_bar_stays_inside_its_brackets():
    """Kills progress_unclamped: more done than the total (a run that outlives its estimate) fills
    the bar, never more; less than nothing leaves it empty; half is half."""
    import io

    from pushslider_cg.report.progress import WIDTH, ProgressBar

    def bar(done, total):
        s = io.StringIO()
        p = ProgressBar("run", stream=s, tty=False)
        p.draw(done, total, "t")
        p.close()
        inside = s.getvalue().splitlines()[0].split("[", 1)[1].split("]", 1)[0]
        return inside

    assert bar(13, 10) == "#" * WIDTH
    assert bar(-4, 10) == "." * WIDTH
    assert bar(5, 10) == "#" * (WIDTH // 2) + "." * (WIDTH - WIDTH // 2)


def _run_folder(tmp_path, faces):
    import csv
    import json

    folder = tmp_path / "run"
    folder.mkdir(parents=True)
    (folder / "summary.json").write_text(json.dumps({"scenario": "line"}))
    with (folder / "trajectory.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "x", "y", "theta", "p_y", "face", "v_n", "v_t", "family", "plant_mode", "tick_ms", "fallback"])
        for k, face in enumerate(faces):
            w.writerow([f"{0.03 * k:.4f}", 0.0015 * k, 0.0, 0.0, 0.01, face, 0.05, 0.0, "M3", "stick", "1.0", ""])
    return folder


def test_faces_read_back_from_a_run_folder_count_from_0(tmp_path):
    """Kills run_files_face_from_1. trajectory.csv numbers faces from 1 (as printed), a Tick from
    0: a round trip through run.write_trajectory keeps every tick's face; the file's face 1 is
    face 0; a face 0 in the file is no face."""
    from pushslider_cg.report.run_files import record_of
    from pushslider_cg.run import write_trajectory
    from pushslider_cg.simulation.simulate import RunLog, Tick

    faces = [0, 1, 2, 3, 3, 0]
    log = RunLog("line")
    log.ticks = [Tick(t=0.03 * k, x=np.array([0.0015 * k, 0.0, 0.0, 0.01]), u=np.array([0.05, 0.0]), family="M3",
                      plant_mode="stick", tick_s=1e-3, costs={}, face=f) for k, f in enumerate(faces)]
    folder = _run_folder(tmp_path, [1])
    write_trajectory(folder / "trajectory.csv", log)
    assert [k.face for k in record_of(folder).log.ticks] == faces
    assert [k.face for k in record_of(_run_folder(tmp_path / "a", [1, 1, 2])).log.ticks] == [0, 0, 1]
    with pytest.raises(ValueError, match="face 0 in row 3"):
        record_of(_run_folder(tmp_path / "b", [1, 0]))


@pytest.mark.filterwarnings("ignore:No artists with labels")  # the heading panel: empty without a plan
def test_track_distance_to_the_reference_is_drawn_in_mm():
    """Kills track_plots_metres. A slider held a known distance e(t) = 2 + sin 3t mm off the circle
    reference (in a turning direction): the "vs reference" line is e(t) in mm, below the 5 mm
    tolerance line."""
    from matplotlib.figure import Figure

    from pushslider_cg.report.scene import RunArrays
    from pushslider_cg.report.track_plots import plot_track_errors
    from pushslider_cg.simulation.scenarios import make_scenario

    sc = make_scenario("track", reference="circle")
    h = 0.03
    t = np.arange(0.0, 4.0, h)
    e_mm = 2.0 + np.sin(3 * t)
    xy = sc.ref.position(t) + 1e-3 * e_mm * np.array([np.cos(5 * t), np.sin(5 * t)])
    x = np.column_stack([xy.T, 0.3 * t, np.zeros_like(t)])
    ax_d, ax_th = Figure().subplots(2)
    plot_track_errors(ax_d, ax_th, RunArrays(t, x, np.zeros((len(t), 2)), t, h), {"tolerance_m": 0.005}, sc)
    lines = {ln.get_label(): ln for ln in ax_d.get_lines()}
    np.testing.assert_allclose(lines["vs reference"].get_ydata(), e_mm, atol=1e-9)
    assert list(lines["tolerance 5 mm"].get_ydata()) == [5.0, 5.0]
    assert ax_d.get_ylabel() == "position error [mm]"


def test_line_success_band_is_the_success_rule_in_mm_and_deg():
    """Kills plots_success_band_m. summarize's rule: a final |y| < 1 mm and |theta| < 1 deg. The
    errors figure's success bands are +-1 mm and +-1 deg; a final error of 0.9 mm / 0.8 deg (the
    rule passes it) is drawn inside, 1.1 mm (the rule fails it) outside."""
    from pushslider_cg.dynamics.params import SliderParams
    from pushslider_cg.report.plots import figures
    from pushslider_cg.simulation.scenarios import make_scenario
    from pushslider_cg.simulation.simulate import RunLog, Tick, summarize

    sc, h = make_scenario("line", duration=3.0), 0.03
    for y_mm, inside in ((0.9, True), (1.1, False)):
        th = math.radians(0.8)
        log = RunLog("line")
        log.ticks = [Tick(t=h * k, x=np.array([0.05 * h * k, 1e-3 * y_mm, th, 0.0]), u=np.array([0.05, 0.0]),
                          family="M3", plant_mode="stick", tick_s=1e-3, costs={}) for k in range(100)]
        log.final_state, log.final_t = np.array([0.15, 1e-3 * y_mm, th, 0.0]), 3.0
        summary = summarize(log, sc, "", "")
        summary["h_s"] = h
        assert any("final |y|" in m for m in summary["success_unmet"]) is not inside  # the rule
        ax_y, ax_th = figures(log, summary, sc, SliderParams())["errors.png"].axes[:2]
        for ax, want, v in ((ax_y, (-1.0, 1.0), y_mm), (ax_th, (-1.0, 1.0), 0.8)):
            band, = [p for p in ax.patches if p.get_label().startswith("success band")]
            assert (band.get_y(), band.get_y() + band.get_height()) == pytest.approx(want, abs=1e-12)
            final, = [ln.get_label() for ln in ax.get_lines() if ln.get_label().startswith("final error")]
            assert ("(inside)" in final) is (abs(v) < 1.0), final


def test_a_face_slide_moves_the_pusher_at_the_slide_speed_and_lands_exactly():
    """Kills face_switch_move_unclipped. A slide of 60 mm along the face at v_slide = 0.05 m/s with
    h = 0.03 s: 1.5 mm a tick, never more, so ceil(60 / 1.5) = 40 ticks, ending on p_to."""
    from types import SimpleNamespace

    from pushslider_cg.planning.faces import FaceSchedule, Relocate
    from pushslider_cg.simulation.face_switching import FaceContact, FaceRoute

    h, v = 0.03, 0.05
    contact = FaceContact()
    route = FaceRoute(SimpleNamespace(v_slide=v), contact, h, 10)
    slide = Relocate(face_from=0, p_from=-0.03, face_to=0, p_to=0.03, duration=1.2, kind="slide")
    x = np.array([0.1, 0.2, 0.3, -0.03])
    route.follow(0.0, x, FaceSchedule([slide], [0], [0.3], 1.2))
    ticks, t = 0, 0.0
    while True:
        x, _, _ = route.advance(t, x)
        if contact.command is None:
            break
        assert contact.command[0] == 0.0 and abs(contact.command[1]) <= v + 1e-12, contact.command
        x = x + np.array([0.0, 0.0, 0.0, h * contact.command[1]])
        ticks, t = ticks + 1, t + h
        assert ticks < 100
    assert ticks == math.ceil(0.06 / (v * h) - 1e-9) == 40 and abs(x[3] - 0.03) < 1e-7


def test_run_csv_samples_across_a_time_gap_are_dropped():
    """Kills ident_gap_rule. A run's trajectory.csv at h = 0.03 s with rows missing (gaps of 2, 4
    and 10 periods): the samples that span a gap (more than 1.5 periods) are not one-step samples;
    a jitter of a third of a period is kept."""
    from pushslider_cg.simulation.identification import samples_from_csv

    t = list(0.03 * np.arange(60))
    t[20] += 0.01  # jitter: 0.04 and 0.02 s
    for gone in (range(10, 11), range(30, 33), range(45, 54)):  # gaps of 2, 4 and 10 periods
        for k in gone:
            t[k] = None
    t = [v for v in t if v is not None]
    rows = ["t,x,y,theta,p_y,v_n,v_t,plant_mode"] + [f"{v:.4f},{0.05 * v:.6f},0,0,0.01,0.05,0,stick" for v in t]
    s = samples_from_csv("\n".join(rows) + "\n")
    assert len(s) == len(t) - 1 - 3  # every pair of consecutive rows but the three across a gap
    assert np.all(s.h < 0.045) and np.isclose(s.h.max(), 0.04) and np.isclose(s.h.min(), 0.02)


def test_mujoco_solimp_needs_dmin_at_most_dmax_below_1():
    """Kills mujoco_solimp_order. solimp = (dmin, dmax, width, midpoint, power): MuJoCo's impedance
    runs from dmin to dmax within (0, 1); dmin above dmax, or dmax of 1, is refused; dmin = dmax (a
    constant impedance) is allowed."""
    from pushslider_cg.simulation.mujoco_plant import MuJoCoSettings

    for bad in ((0.95, 0.9, 0.001, 0.5, 2.0), (0.9, 1.0, 0.001, 0.5, 2.0), (0.5, 1.5, 0.001, 0.5, 2.0)):
        with pytest.raises(ValueError, match="solimp"):
            MuJoCoSettings(solimp=bad)
    assert MuJoCoSettings(solimp=(0.9, 0.9, 0.001, 0.5, 2.0)).solimp == (0.9, 0.9, 0.001, 0.5, 2.0)
    assert MuJoCoSettings(solimp=[0.2, 0.99, 0.01, 0.5, 2]).solimp == (0.2, 0.99, 0.01, 0.5, 2.0)


def test_a_resumed_runs_csv_is_cut_after_its_last_whole_row(tmp_path):
    """Kills rows_resume_cut. A sweep killed while writing a row (here a 70 kB one, longer than the
    64 kB chunks the cut reads backwards in) leaves a partial line: the cut leaves exactly the
    bytes of the whole rows, newline included, a file with no partial line is left as it is, and
    the resumed sweep's rows are each a line of their own."""
    from pushslider_cg.sweeps.rows import ROW_FIELDS, RowWriter, drop_partial_line, finished_runs, read_rows, write_rows

    path = tmp_path / "runs.csv"
    write_rows(path, [{"run": k, "seed": 10 + k, "success": k != 1, "stop_reason": "duration"} for k in range(3)])
    whole = path.read_bytes()
    assert whole.endswith(b"\n") and whole.count(b"\n") == 4
    with path.open("ab") as f:
        f.write(b"3,13," + b"x" * 70_000)  # killed mid-row
    drop_partial_line(path)
    assert path.read_bytes() == whole
    drop_partial_line(path)
    assert path.read_bytes() == whole  # nothing partial: nothing cut
    assert finished_runs(path, 5) == ({0, 1, 2}, 1)
    with RowWriter(path, append=True) as w:
        w.write({"run": 3, "seed": 13, "success": True})
    rows = read_rows(path)
    assert [(r["run"], r["seed"], r["success"]) for r in rows] == [(0, 10, True), (1, 11, False), (2, 12, True),
                                                                    (3, 13, True)]
    assert path.read_bytes().count(b"\n") == 5 and all(len(r) == len(ROW_FIELDS) for r in rows)


def test_bench_drops_the_warm_up_ticks_of_the_first_pass_only():
    """Kills bench_warmup_kept. 5 ticks replayed twice with 3 warm-up ticks: every part (and the
    whole tick, timed in its own pass) has 2 x 5 - 3 = 7 samples."""
    from conftest import line_nominal

    from pushslider_cg.bench import bench_fom
    from pushslider_cg.dynamics.params import MPCSettings
    from pushslider_cg.mpc.fom import FOMController

    settings = MPCSettings()
    states = []
    for k in range(5):
        Xs, Us = line_nominal(0.03 * k, settings.N, 0.03)
        states.append((Xs[:, 0] + np.array([0.0, 0.002 * k, 0.01 * k, 0.0]), Xs, Us))
    rows, u0 = bench_fom("fom", lambda: FOMController(settings=settings), states, reps=2, warmup=3)
    counts = {r["part"]: r["n"] for r in rows}
    assert {"linearize", "update", "solve", "tick"} <= set(counts) and len(u0) == 5
    assert set(counts.values()) == {7}, counts


def test_no_node_is_bounded_once_its_parents_bound_reaches_the_incumbent(monkeypatch):
    """Kills bnb_prune_strict (tests/test_bnb.py::test_bounds_prune_the_tree does not: its trees are
    the same without the test at the pop). bnb's rule: a node whose bound is >= J_inc (1 - gap_rel)
    - GAP_ABS cannot hold a better schedule. A node waiting in the queue with its parent's bound is
    pruned when it comes out if a better incumbent has been found meanwhile: here (N = 8, a state 12
    mm and 1.6 deg off a line, the contact 10 mm off the centre) that happens to 8 nodes, and none of them is bounded (a relaxation)
    or solved (a leaf QP) after it leaves the queue. The incumbent is read from the relaxation
    calls (its cost T is passed to each): it only falls, so the threshold used here is never
    below the search's own at that moment."""
    import heapq
    from types import SimpleNamespace

    from conftest import line_nominal

    from pushslider_cg.dynamics.params import MPCSettings
    from pushslider_cg.miqp import bnb
    from pushslider_cg.mpc.families import paper_families
    from pushslider_cg.mpc.fom import FOMController

    N = 8
    settings = MPCSettings().with_(N=N)
    fom = FOMController(settings=settings)
    solver = bnb.BnBSolver(settings, fom.data, (1,) * N, engine="universal")
    assert solver._persp is not None  # the default relaxation: perspective
    events = []

    def pop(heap):
        e = heapq.heappop(heap)
        events.append(("pop", e[0], e[3]))
        return e

    monkeypatch.setattr(bnb, "heapq", SimpleNamespace(heappop=pop, heappush=heapq.heappush))
    relax, qp = solver._persp.solve, solver._qp

    def spy_relax(key, lo, hi, T, *a, **kw):
        events.append(("relax", key, T))
        return relax(key, lo, hi, T, *a, **kw)

    def spy_qp(bm, *a, **kw):
        events.append(("qp", bm, None))
        return qp(bm, *a, **kw)

    monkeypatch.setattr(solver._persp, "solve", spy_relax)
    monkeypatch.setattr(solver, "_qp", spy_qp)
    Xs, Us = line_nominal(1.2, N, 0.03)
    fom.prepare(Xs[:, 0] + np.array([-0.0007, 0.012, 0.0275, -0.01]), Xs, Us)
    r = solver.solve(paper_families(N))
    assert r.status == "optimal"

    def threshold(T):
        return T * (1 - solver.gap_rel) - bnb.GAP_ABS

    T, prunable = math.inf, 0
    for (kind, a, b), nxt in zip(events, events[1:] + [("end", None, None)]):
        if kind == "relax":
            T = b
        elif kind == "pop" and a >= threshold(T):
            prunable += 1
            assert nxt[0] not in ("relax", "qp"), (a, T, nxt)
    assert prunable >= 3, prunable  # the case this is about happened


def test_c_bench_statistics_are_in_milliseconds():
    """Kills bench_c_units. Tick times of 1, 2, 3 and 4 ms (given in s): median 2.5 ms, p95 by linear
    interpolation 3 + 0.85 = 3.85 ms, max 4 ms."""
    from pushslider_cg.bench_c import stats_ms

    st = stats_ms(np.array([[0.003, 0.001], [0.004, 0.002]]))
    assert st["samples"] == 4
    assert st["median"] == pytest.approx(2.5) and st["max"] == pytest.approx(4.0)
    assert st["p95"] == pytest.approx(3.85) and st["p99"] == pytest.approx(3.97)


def test_planner_bench_prints_and_writes_milliseconds(tmp_path, monkeypatch, capsys):
    """Kills bench_planner_units. The command's table and --json from planning times of 10, 20 and
    30 ms (initial) and 4 ms (replan): median 20, p95 29 (20 + 0.9 x 10), max 30 ms."""
    import json

    from pushslider_cg import bench_planner

    times = {"initial": [0.010, 0.030, 0.020], "replan": [0.004]}
    monkeypatch.setattr(bench_planner, "measure", lambda *a, **k: {"targets": times, "poses": times})
    out = tmp_path / "p.json"
    assert bench_planner.main(["--sets", "1", "--json", str(out)]) == 0
    table = json.loads(out.read_text())["planning"]
    for kind in ("targets", "poses"):
        assert table[kind]["initial"] == pytest.approx({"median_ms": 20.0, "p95_ms": 29.0, "max_ms": 30.0, "n": 3})
        assert table[kind]["replan"] == pytest.approx({"median_ms": 4.0, "p95_ms": 4.0, "max_ms": 4.0, "n": 1})
    assert "   20.00    29.00    30.00" in capsys.readouterr().out


def test_build_path_prints_the_folder_or_the_file_asked_for(capsys):
    """Kills build_path_swapped. --path generated: only the folder of the generated C sources (it
    holds pscg_model.c); --path model: only the compiled library, a file."""
    from pathlib import Path

    from pushslider_cg import build
    from pushslider_cg.dynamics import native

    assert build.main(["--path", "generated"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 1 and Path(out[0]) == Path(native.generated_dir())
    assert Path(out[0]).is_dir() and (Path(out[0]) / "pscg_model.c").is_file()
    assert build.main(["--path", "model"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 1 and Path(out[0]).is_file() and Path(out[0]) == Path(native.library_path())


def test_compare_worst_gap_is_the_largest():
    """Kills compare_worst_min. Gaps 2 %, 10 %, 0 and a tick at the optimum to -1e-9 (None and nan:
    not proven, left out): worst 10 %, median 1 %, mean 3 %."""
    from pushslider_cg.compare import _stats

    st = _stats([0.02, None, 0.10, float("nan"), 0.0, -1e-9])
    assert st["n"] == 4 and st["worst"] == pytest.approx(0.10)
    assert st["median"] == pytest.approx(0.01) and st["mean"] == pytest.approx(0.03, abs=1e-9)
    assert _stats([None])["worst"] is None


def test_planned_references_get_the_path_tracking_weights():
    """Kills config_track_not_planned. docs/configuration.md: tracking a planned path (targets and
    poses with reference "path", and track) uses Q = [30, 30, 3, 0], Q_N = [600, 600, 60, 0]; the
    line, and the paper's reference, keep the paper's [10, 30, 1, 0], [200, 600, 20, 0]; [mpc] on
    top wins."""
    from pushslider_cg.config import RunConfig

    path, paper = ((30, 30, 3, 0), (600, 600, 60, 0)), ((10, 30, 1, 0), (200, 600, 20, 0))
    for name, scenario, want in (("track", {}, path), ("targets", {}, path), ("poses", {}, path),
                                 ("line", {}, paper), ("targets", {"reference": "paper"}, paper)):
        s = RunConfig(scenario_name=name, scenario=scenario).mpc_settings()
        assert (tuple(s.Q), tuple(s.Q_N)) == want, (name, scenario, s.Q, s.Q_N)
    s = RunConfig(scenario_name="track", mpc={"Q": [1, 2, 3, 0]}).mpc_settings()
    assert tuple(s.Q) == (1, 2, 3, 0) and tuple(s.Q_N) == path[1]


def test_identify_noise_std_takes_theta_in_degrees(monkeypatch):
    """Kills identify_noise_deg. --noise-std 0.5 mm, 0, 2 deg, 0 on probe pushes: the samples the fit
    gets differ from the noise-free pushes by a noise of std 0.5 mm in x and 2 deg = 0.0349 rad in
    theta (62 states: within 25 %). The fit itself is not run (it is replaced by a stop)."""
    from pushslider_cg import identify
    from pushslider_cg.simulation import identification as idf
    from pushslider_cg.simulation.plant import Plant

    got = {}

    def stop(samples, *a, **kw):
        got["samples"] = samples
        raise idf.IdentificationError("stopped by the test")

    monkeypatch.setattr(idf, "identify", stop)
    args = ["--probe", "--quiet", "--p-y0=-0.02,0.02", "--v-t=0.05", "--push-s", "0.9", "--noise-std", "0.0005,0,2,0"]
    assert identify.main(args) == 2
    clean, _ = idf.probe_pushes(Plant(), p_y0s=(-0.02, 0.02), v_ts=(0.05,), duration=0.9)
    noisy = got["samples"]
    assert len(noisy) == len(clean) >= 50
    d = np.vstack([noisy.x0 - clean.x0, noisy.x1[-1:] - clean.x1[-1:]])
    assert 0.75 * 0.0005 < d[:, 0].std() < 1.25 * 0.0005
    assert 0.75 * math.radians(2) < d[:, 2].std() < 1.25 * math.radians(2)
    assert np.all(d[:, 1] == 0) and np.all(d[:, 3] == 0)


def test_sweep_refuses_a_mismatch_of_100_percent(tmp_path):
    """Kills sweep_mismatch_one. A mismatch F draws the plant's parameter in (1 - F, 1 + F) times the
    nominal: F = 1 reaches a zero friction, limit-surface length or mass. Refused in one line,
    exit 2, before any run; just below 1 is a valid option."""
    from in_process import main_in_process

    from pushslider_cg import sweep

    for opt in ("--mu-p-mismatch", "--mu-g-mismatch", "--c-mismatch", "--m-mismatch"):
        with pytest.raises(ValueError, match=r"must be a fraction in \[0, 1\), got 1.0"):
            sweep._check_options(sweep.build_parser().parse_args([opt, "1"]))
        out = tmp_path / opt.strip("-")
        p = main_in_process("sweep", "--runs", "1", "--workers", "1", "--quiet", "--no-plots", "--out", str(out),
                            opt, "1")
        lines = p.stderr.strip().splitlines()
        assert p.returncode == 2 and len(lines) == 1 and opt in lines[0] and "[0, 1)" in lines[0], p.stderr
        assert not out.exists()
        sweep._check_options(sweep.build_parser().parse_args([opt, "0.999"]))


def test_a_strict_minimum_refuses_the_minimum_itself():
    """Kills user_input_strict_ignored (compare's --duration > 0): 0 is refused, the smallest
    positive number is not; without strict the minimum is allowed."""
    from pushslider_cg.user_input import check_option

    with pytest.raises(ValueError, match=r"--duration must be > 0, got 0.0"):
        check_option("--duration", 0.0, 0, strict=True)
    assert check_option("--duration", 5e-324, 0, strict=True) == 5e-324
    assert check_option("--every", 1, 1) == 1
    with pytest.raises(ValueError, match=r"--every must be >= 1, got 0"):
        check_option("--every", 0, 1)
    with pytest.raises(ValueError, match=r"--duration must be > 0"):
        check_option("--duration", -1.0, 0, strict=True)


def test_an_unknown_command_exits_2_in_one_line():
    """Kills main_unknown_exit_1 (tests/test_user_errors.py::test_package_main_lists_the_commands
    checks it through a process, outside the mutant's mapped files)."""
    import contextlib
    import io

    from pushslider_cg.__main__ import main

    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert main(["rnu", "--help"]) == 2
    lines = err.getvalue().strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: unknown command 'rnu' (did you mean 'run'?)")


def test_the_c_harness_plant_steps_as_the_python_plant():
    """Kills harness_rk4_half_step. The harness's line experiment in C (plant: RK4, 10 sub-steps):
    every printed state, stepped by the Python Plant (plant.py, the same RK4) with the printed
    input over h, gives the next printed state to 1e-12 (measured: bit for bit), through the
    perturbation and the turn after it. The perturbation's own tick adds its [0, 10 mm, 15 deg, 0]."""
    import shutil
    import subprocess

    from pushslider_cg.embedded import controller_codegen
    from pushslider_cg.simulation.plant import Plant

    if shutil.which("gcc") is None and shutil.which("cc") is None:
        pytest.skip("no C compiler")
    exe = controller_codegen.ensure() / controller_codegen.HARNESS
    p = subprocess.run([str(exe), "line", "2.4"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    X, U, t, event = [], [], [], None
    for line in p.stdout.splitlines():
        w = line.split()
        if w[0] == "step":
            t.append(float(w[3]))
            X.append([float(v) for v in w[5:9]])
            U.append([float(v) for v in w[10:12]])
        elif w[0] == "event":
            event = float(w[3])
        elif w[0] == "final":
            X.append([float(v) for v in w[4:8]])
    X, U = np.array(X), np.array(U)
    assert len(U) == 80 and event is not None and 1.0 < event < 2.0
    delta = np.array([0.0, 0.01, math.radians(15.0), 0.0])
    plant, worst = Plant(), 0.0
    for k in range(len(U)):
        want = X[k + 1] - (delta if k + 1 < len(t) and t[k + 1] == event else 0.0)
        worst = max(worst, float(np.max(np.abs(plant.step(X[k], U[k], 0.03, 10).x - want))))
    assert worst <= 1e-12, worst
    assert np.ptp(X[:, 2]) > 0.2  # it turned: RK4's stages differ
