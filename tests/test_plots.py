"""plots.make_plots: the four PNGs of a short line run and a short targets run."""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from pushslider_cg.simulation import scenarios, simulate  # noqa: E402
from pushslider_cg.mpc.fom import FOMController  # noqa: E402
from pushslider_cg.dynamics.params import MPCSettings, SliderParams  # noqa: E402
from pushslider_cg.simulation.plant import Plant  # noqa: E402
from pushslider_cg.report.plots import make_plots  # noqa: E402

NAMES = ("path.png", "errors.png", "families.png", "timing.png")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _run(scenario, settings=None):
    log = simulate.run_closed_loop(scenario, FOMController(settings=settings), Plant())
    return log, simulate.summarize(log, scenario, "fom", "osqp")


@pytest.fixture(scope="module")
def line_run():
    sc = scenarios.LineScenario(duration=2.5)  # includes the perturbation at ~1.5 s
    log, summary = _run(sc)
    return log, summary, sc


@pytest.fixture(scope="module")
def targets_run():
    sc = scenarios.TargetsScenario(targets=((0.08, 0.0), (0.13, 0.03)), duration=4.0)
    log, summary = _run(sc, MPCSettings(v_t_max=0.3))
    return log, summary, sc


def _check_pngs(paths, out_dir):
    assert [p.name for p in paths] == list(NAMES)
    for p in paths:
        assert p.parent == out_dir and p.is_file(), p
        data = p.read_bytes()
        assert data[:8] == PNG_MAGIC, f"{p.name} is not a PNG"
        assert len(data) > 10_000, f"{p.name} is suspiciously small ({len(data)} bytes)"


def _not_blank(path):
    from matplotlib.image import imread

    img = imread(path)
    assert img.ndim == 3 and img.shape[0] > 300 and img.shape[1] > 500
    rgb = img[..., :3]
    assert float(rgb.var()) > 1e-3, f"{path.name} looks blank"
    # more than a few colours: lines, patches and text were drawn
    q = (rgb[::2, ::2].reshape(-1, 3) * 255).astype(np.uint32)
    assert np.unique((q[:, 0] << 16) | (q[:, 1] << 8) | q[:, 2]).size > 50


def test_line_plots(line_run, tmp_path):
    log, summary, sc = line_run
    assert summary["perturbed_at_s"] is not None
    paths = make_plots(log, summary, sc, SliderParams(), tmp_path)
    _check_pngs(paths, tmp_path)
    for p in paths:
        _not_blank(p)


def test_targets_plots(targets_run, tmp_path):
    log, summary, sc = targets_run
    assert summary["targets_reached"] >= 1  # so the switch markers are exercised
    out = tmp_path / "nested" / "dir"  # created when missing
    paths = make_plots(log, summary, sc, SliderParams(), out)
    _check_pngs(paths, out)
    _not_blank(out / "path.png")


def test_repeated_calls_do_not_leak_figures(line_run, tmp_path):
    """No pyplot state: calling twice gives identical files and never imports pyplot."""
    log, summary, sc = line_run
    a = make_plots(log, summary, sc, SliderParams(), tmp_path / "a")
    b = make_plots(log, summary, sc, SliderParams(), tmp_path / "b")
    for pa, pb in zip(a, b):
        assert pa.read_bytes() == pb.read_bytes(), pa.name
    assert "matplotlib.pyplot" not in sys.modules or _pyplot_imported_elsewhere()


def _pyplot_imported_elsewhere() -> bool:
    """Other tests may import pyplot; check make_plots alone does not, in a fresh interpreter."""
    code = (
        "import sys, pathlib, tempfile\n"
        "from pushslider_cg import scenarios, simulate\n"
        "from pushslider_cg.report.plots import make_plots\n"
        "from pushslider_cg.dynamics.params import SliderParams\n"
        "sc = scenarios.LineScenario(duration=0.3)\n"
        "log = simulate.RunLog('line'); log.final_state = sc.initial_state()\n"
        "s = simulate.summarize(log, sc, 'fom', 'osqp')\n"
        "make_plots(log, s, sc, SliderParams(), pathlib.Path(tempfile.mkdtemp()))\n"
        "sys.exit(1 if 'matplotlib.pyplot' in sys.modules else 0)\n"
    )
    return subprocess.run([sys.executable, "-c", code], capture_output=True).returncode == 0


def test_empty_log_still_plots(tmp_path):
    """A run that stopped before its first tick (e.g. already at the target) still gives figures."""
    sc = scenarios.TargetsScenario(targets=((0.0, 0.0),))
    log, summary = _run(sc)
    assert summary["ticks"] == 0
    paths = make_plots(log, summary, sc, SliderParams(), tmp_path)
    assert all(p.read_bytes()[:8] == PNG_MAGIC for p in paths)


# ----------------------------------------------------------------------------
# issue 23: wrapped headings, family names and colours, outlines, plot_run
# ----------------------------------------------------------------------------
def _spinning_poses_run():
    """A poses "run" whose heading turns steadily through 480 deg (as the default poses run does),
    built tick by tick so that the test is quick; goal 1 is the current goal until t = 4 s."""
    sc = scenarios.PosesScenario(poses=((0.1, 0.0, 120.0), (0.0, 0.1, -100.0)))
    log = simulate.RunLog("poses")
    ts = np.arange(0.0, 8.0, 0.03)
    theta = np.radians(480.0) * ts / ts[-1]
    for t, th in zip(ts, theta):
        log.ticks.append(simulate.Tick(t=float(t), x=np.array([0.01 * t, 0.0, th, 0.0]), u=np.array([0.05, 0.0]),
                                       family="M3", plant_mode="stick", tick_s=1e-3, costs={}))
    log.final_state, log.final_t = log.ticks[-1].x, float(ts[-1])
    summary = {"scenario": "poses", "h_s": 0.03, "tolerance_m": 0.002, "angle_tolerance_deg": 2.0,
               "goals": [{"goal": [0.1, 0.0, 120.0], "reached": True, "t_s": 4.0},
                         {"goal": [0.0, 0.1, -100.0], "reached": False}]}
    return log, summary, sc, theta


def _line(ax, prefix):
    found = [ln for ln in ax.get_lines() if ln.get_label().startswith(prefix)]
    assert found, f"no line labelled {prefix!r}: {[ln.get_label() for ln in ax.get_lines()]}"
    return found


def test_poses_heading_is_wrapped_and_has_its_error_and_band():
    from pushslider_cg.report.plots import figures

    log, summary, sc, theta = _spinning_poses_run()
    assert np.degrees(theta).max() > 479  # the unwrapped heading the panel must not show
    axes = figures(log, summary, sc, SliderParams())["errors.png"].axes
    ax_th, ax_err = axes[1], axes[2]
    (trace,) = _line(ax_th, "θ")
    t, deg = (np.asarray(v, float) for v in trace.get_data())
    ok = ~np.isnan(deg)
    assert np.all((deg[ok] > -180) & (deg[ok] <= 180))
    # the same heading: whole turns from the logged one
    raw = np.degrees(np.interp(t[ok], [k.t for k in log.ticks], theta))
    turns = (raw - deg[ok]) / 360.0
    np.testing.assert_allclose(turns, np.round(turns), atol=1e-6)
    # each goal's heading: one flat line over its own time span only (goal 1 until 4 s)
    g1, g2 = _line(ax_th, "goal 1 heading")[0], _line(ax_th, "goal 2 heading")[0]
    np.testing.assert_allclose(g1.get_ydata(), [120.0, 120.0])
    np.testing.assert_allclose(g2.get_ydata(), [-100.0, -100.0])
    assert g1.get_xdata()[0] == 0.0 and abs(g1.get_xdata()[1] - 4.02) < 0.031
    assert g2.get_xdata()[0] > 4.0
    # the heading error to the current goal, on the circle, against its +-2 deg band
    assert "heading error" in ax_err.get_ylabel()
    (e1,) = _line(ax_err, "to goal 1")
    te, err = (np.asarray(v, float) for v in e1.get_data())
    keep = ~np.isnan(err)
    want = np.degrees(np.angle(np.exp(1j * (np.interp(te[keep], [k.t for k in log.ticks], theta)
                                            - np.radians(120.0)))))
    np.testing.assert_allclose(err[keep], want, atol=1e-6)
    bands = [p for p in ax_err.patches if "tolerance ±2" in p.get_label()]
    assert len(bands) == 1
    band = bands[0]  # axhspan: a rectangle in data y
    assert (band.get_y(), band.get_y() + band.get_height()) == (-2.0, 2.0)


def test_families_named_by_their_schedules_everywhere():
    from pushslider_cg.mpc.families import label, paper_families, parse_label, schedule_label
    from pushslider_cg.report.palette import PLANT_MODE_COLORS, family_color

    assert label("M1") == "slide up 1 step, then stick"
    assert label("M2") == "slide down 1 step, then stick"
    assert label("M3") == "stick throughout"
    assert label("down1-stick34") == label("M2") and label("stick35") == label("M3")  # compare's names
    assert label("up1-down2-stick32") == "slide up 1 step, slide down 2 steps, then stick"
    assert label("fallback") == "fallback"
    for name, schedule in paper_families(35).items():  # a name and its schedule: the same words, colour
        assert label(name) == label(schedule) == label(schedule_label(schedule))
        assert family_color(name) == family_color(schedule_label(schedule))
        assert parse_label(schedule_label(schedule)) == schedule
    paper = {family_color(n) for n in ("M1", "M2", "M3", "fallback")}
    assert len(paper) == 4 and not paper & set(PLANT_MODE_COLORS.values())


def test_families_figure_labels_and_colours(line_run):
    from matplotlib.colors import to_hex

    from pushslider_cg.report.palette import family_color, plant_mode_color
    from pushslider_cg.report.plots import figures

    log, summary, sc = line_run
    ax_f, ax_m = figures(log, summary, sc, SliderParams())["families.png"].axes
    texts = [t.get_text() for t in ax_f.get_yticklabels()]
    assert any(t.startswith("slide up 1 step, then stick [M1]") for t in texts), texts
    assert any(t.startswith("stick throughout [M3]") for t in texts), texts
    assert not any(t.startswith("M") for t in texts)
    # each dot's colour is its value's, whatever the panel: families and plant modes never share one
    fam_colors = {to_hex(c) for coll in ax_f.collections for c in coll.get_facecolors()}
    mode_colors = {to_hex(c) for coll in ax_m.collections for c in coll.get_facecolors()}
    assert fam_colors == {to_hex(family_color(f)) for f in {k.family for k in log.ticks}}
    assert mode_colors == {to_hex(plant_mode_color(m)) for m in {k.plant_mode for k in log.ticks}}
    assert not fam_colors & mode_colors


def test_line_outlines_do_not_pile_up_and_show_the_pusher(line_run):
    from matplotlib.patches import Circle

    from pushslider_cg.report.plots import figures

    log, summary, sc = line_run
    slider = SliderParams()
    ax = figures(log, summary, sc, slider)["path.png"].axes[0]
    # each outline is a closed 5-point polygon of the a x b box; their centres lie along the way
    outlines = [ln for ln in ax.get_lines() if len(ln.get_xdata()) == 5]
    centres = np.array([np.mean(np.c_[ln.get_xdata(), ln.get_ydata()][:4], axis=0) for ln in outlines])
    travelled = log.final_state[0] - log.ticks[0].x[0]
    assert 2 <= len(outlines) <= travelled / slider.a + 4  # + the two around the perturbation
    gaps = np.sort(np.diff(np.sort(centres[:, 0])))
    assert np.sum(gaps < 0.5 * slider.a) <= 2, centres  # only the perturbation's own pair may overlap
    discs = [p for p in ax.patches if isinstance(p, Circle) and abs(p.get_radius() - 0.005) < 1e-12]
    assert len(discs) == len(outlines)  # a pusher disc of the plant's radius with every outline
    for d, c in zip(discs, centres):  # touching its outline's face: r + a/2 from its centre, at p_y
        dist = math.hypot(*(np.asarray(d.center) - c))
        assert slider.a / 2 + 0.005 - 1e-9 <= dist <= np.hypot(slider.a / 2 + 0.005, slider.b / 2)


def test_plot_run_writes_what_the_run_command_writes(tmp_path):
    import pushslider_cg as ps
    from pushslider_cg import run

    folder = tmp_path / "run"
    assert run.main(["--out", str(folder), "--quiet", "--set", "scenario.duration=1.0"]) == 0
    pngs = sorted(p.name for p in folder.glob("*.png"))
    assert pngs == sorted(NAMES)
    written = ps.plot_run(folder, out_dir=tmp_path / "again")
    assert sorted(p.name for p in written) == pngs
    for p in written:
        _not_blank(p)
    # from Python: a RunLog and its scenario, nothing written unless asked
    sc = ps.make_scenario("line", duration=1.0)
    log = ps.run_closed_loop(sc, ps.FOMController(), ps.Plant())
    figs = ps.plot_run(log, scenario=sc)
    assert sorted(figs) == pngs and not list(tmp_path.glob("*.png"))
    assert sorted(p.name for p in ps.plot_run(log, tmp_path / "py", scenario=sc)) == pngs


def test_plot_run_user_mistakes(tmp_path, line_run):
    import pushslider_cg as ps

    log, _, _ = line_run
    with pytest.raises(ValueError, match="scenario"):
        ps.plot_run(log)
    with pytest.raises(ValueError, match="does not exist"):
        ps.plot_run(tmp_path / "nowhere")
    with pytest.raises(ValueError, match="summary.json is missing"):
        ps.plot_run(tmp_path)


def test_plot_run_without_matplotlib(monkeypatch, line_run):
    import pushslider_cg as ps

    log, _, sc = line_run
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib raises ImportError
    with pytest.raises(ModuleNotFoundError) as e:
        ps.plot_run(log, scenario=sc)
    assert "pip install" in str(e.value) and "\n" not in str(e.value)


def test_plot_run_show_opens_each_figure_in_pyplot(monkeypatch, line_run):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import pushslider_cg as ps

    log, _, sc = line_run
    shown = []
    monkeypatch.setattr(plt, "show", lambda: shown.append(
        {m.canvas.figure.get_label(): m.canvas.figure for m in plt._pylab_helpers.Gcf.get_all_fig_managers()}))
    figs = ps.plot_run(log, scenario=sc, show=True)
    assert len(shown) == 1 and set(shown[0]) >= set(NAMES)
    for name in NAMES:  # the very figures plot_run returns, each in its own window
        assert shown[0][name] is figs[name]
    plt.close("all")


# ----------------------------------------------------------------------------
# issue 21: figures that know faces (the real outline, the pusher on the active face, its
# moves round the slider, the switches)
# ----------------------------------------------------------------------------
RECT_A, RECT_B, DISC_R = 0.12, 0.05, 0.005


def rectangle_disc_centre(face: int, p_y: float) -> tuple[float, float]:
    """Body-frame centre of a disc of radius DISC_R touching face ``face`` (from 0) of the
    12 x 5 cm rectangle at p_y, written out by hand: faces counter-clockwise from x = -a/2;
    p_y runs along the push direction turned by +90 deg (push +x: p_y along +y; push +y: along
    -x; push -x: along -y; push -y: along +x)."""
    a, b, r = RECT_A, RECT_B, DISC_R
    return {0: (-a / 2 - r, p_y), 1: (-p_y, -b / 2 - r), 2: (a / 2 + r, -p_y), 3: (p_y, b / 2 + r)}[face]


def world(pose, pt):
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.array([pose[0] + c * pt[0] - s * pt[1], pose[1] + s * pt[0] + c * pt[1]])


def static_log(state, face: int, ticks: int = 3):
    """A log of a slider at rest at ``state`` with the pusher on face ``face`` (from 0)."""
    log = simulate.RunLog("targets")
    for k in range(ticks):
        log.ticks.append(simulate.Tick(t=0.03 * k, x=np.array(state, float), u=np.zeros(2), family="M1",
                                       plant_mode="stick", tick_s=1e-3, costs={}, face=face))
    log.final_state, log.final_t = np.array(state, float), 0.03 * ticks
    return log


@pytest.mark.parametrize("face", [0, 1, 2, 3])
def test_pusher_disc_touches_the_active_face_of_a_12_by_5_rectangle(face):
    import pushslider_cg as ps
    from matplotlib.patches import Circle
    from matplotlib.colors import to_hex

    from pushslider_cg.report.palette import PUSHER_COLOR

    state = (0.10, -0.05, 0.7, 0.013)
    sc = scenarios.TargetsScenario(targets=((0.3, 0.0),))
    figs = ps.plot_run(static_log(state, face), scenario=sc, slider=SliderParams(a=RECT_A, b=RECT_B))
    ax = figs["path.png"].axes[0]
    discs = [p for p in ax.patches if isinstance(p, Circle) and to_hex(p.get_facecolor()) == to_hex(PUSHER_COLOR)]
    assert len(discs) == 1 and discs[0].get_radius() == pytest.approx(DISC_R)
    assert np.allclose(discs[0].center, world(state, rectangle_disc_centre(face, state[3])), atol=1e-12)
    # the outline is the 12 x 5 box (closed), and the bold line is the active face: the disc
    # touches it, R from its line, between its ends
    corners = {tuple(np.round(world(state, (sx * RECT_A / 2, sy * RECT_B / 2)), 12)) for sx in (-1, 1) for sy in (-1, 1)}
    outline = [ln for ln in ax.get_lines() if len(ln.get_xdata()) == 5]
    assert len(outline) == 1
    pts = np.c_[outline[0].get_xdata(), outline[0].get_ydata()]
    assert np.allclose(pts[0], pts[-1]) and {tuple(np.round(p, 12)) for p in pts[:4]} == corners
    bold = [ln for ln in ax.get_lines() if ln.get_linewidth() > 2.5 and len(ln.get_xdata()) == 2]
    assert len(bold) == 1
    (p, q), c = np.c_[bold[0].get_xdata(), bold[0].get_ydata()], np.asarray(discs[0].center)
    u = (q - p) / np.linalg.norm(q - p)
    assert abs((c - p)[0] * u[1] - (c - p)[1] * u[0]) == pytest.approx(DISC_R)
    assert 0 < (c - p) @ u < np.linalg.norm(q - p)


def _face_run():
    from face_run import face_run

    return face_run()


def test_a_face_run_draws_the_pusher_path_and_marks_the_switch():
    from matplotlib.colors import to_hex

    from pushslider_cg.report.palette import PUSHER_COLOR
    from pushslider_cg.report.plots import figures

    log, summary, sc, slider = _face_run()
    assert [(f, g) for _, f, g in sc.route.switches] == [(0, 1)]  # face 1 -> face 2 (from 0: 0 -> 1)
    t_switch = sc.route.switches[0][0]
    k = next(i for i, tick in enumerate(log.ticks) if tick.t >= t_switch - 1e-9)
    before, after = log.ticks[k - 1].x, log.ticks[k].x
    assert (log.ticks[k - 1].face, log.ticks[k].face) == (0, 1)
    figs = figures(log, summary, sc, slider)
    ax = figs["path.png"].axes[0]
    red = to_hex(PUSHER_COLOR)
    diamonds = [ln for ln in ax.get_lines() if ln.get_marker() == "D" and len(ln.get_xdata()) == 1]
    assert len(diamonds) == 1 and to_hex(diamonds[0].get_markeredgecolor()) == red
    a, b = slider.a, slider.b
    landing = world(after, (-after[3], -b / 2 - DISC_R))  # touching y = -b/2 at p_y, by hand
    assert np.allclose([diamonds[0].get_xdata()[0], diamonds[0].get_ydata()[0]], landing, atol=1e-12)
    assert "face 2" in [t.get_text() for t in ax.texts]
    dashed = [ln for ln in ax.get_lines() if ln.get_linestyle() == "--" and to_hex(ln.get_color()) == red]
    assert len(dashed) == 1
    path = np.c_[dashed[0].get_xdata(), dashed[0].get_ydata()]
    assert np.allclose(path[0], world(before, (-a / 2 - DISC_R, before[3])), atol=1e-9)  # from face 1 ...
    assert np.allclose(path[-1], landing, atol=1e-9)  # ... to face 2
    c, s = math.cos(after[2]), math.sin(after[2])
    body = (path - after[:2]) @ np.array([[c, -s], [s, c]])
    assert np.all(np.maximum(np.abs(body[:, 0]) - a / 2, np.abs(body[:, 1]) - b / 2) >= DISC_R - 1e-9)  # round it
    # errors.png: the face over time (numbered from 1) and the switch marked in every panel
    err = figs["errors.png"]
    face_ax = next(x for x in err.axes if x.get_ylabel().startswith("face"))
    step = next(ln for ln in face_ax.get_lines() if len(ln.get_xdata()) > 2)
    t, f = np.asarray(step.get_xdata()), np.asarray(step.get_ydata())
    assert set(f) == {1, 2} and np.all(f[t < t_switch - 1e-9] == 1) and np.all(f[t >= t_switch - 1e-9] == 2)
    for panel in err.axes:
        marks = [ln for ln in panel.get_lines() if ln.get_linestyle() == "-." and to_hex(ln.get_color()) == red
                 and len(ln.get_xdata()) == 2 and np.allclose(ln.get_xdata(), t_switch)]
        assert len(marks) == 1, panel.get_ylabel()
    assert any(x.get_text() == f"→ face 2 ({t_switch:.2f} s)" for x in face_ax.texts)
    # p_y is broken at the switch (no line joins two faces' coordinates)
    contact = next(x for x in err.axes if x.get_ylabel().startswith("contact p_y"))
    py = np.asarray(contact.get_lines()[0].get_xdata())
    assert np.isnan(py).sum() == 1


def test_a_run_without_faces_has_no_switches_nor_face_panel(targets_run):
    from pushslider_cg.report.plots import figures

    log, summary, sc = targets_run
    figs = figures(log, summary, sc, SliderParams())
    ax = figs["path.png"].axes[0]
    assert not [ln for ln in ax.get_lines() if ln.get_marker() == "D"]
    assert not [x for x in figs["errors.png"].axes if x.get_ylabel().startswith("face")]


def test_the_face_column_round_trips_through_a_run_folder(tmp_path):
    import csv
    import json

    import pushslider_cg as ps
    from face_run import POSE
    from pushslider_cg.report.plots import figures
    from pushslider_cg.report.run_files import record_of
    from pushslider_cg.run import write_trajectory

    log, summary, sc, slider = _face_run()
    folder = tmp_path / "faces"
    folder.mkdir()
    write_trajectory(folder / "trajectory.csv", log)
    config = {"run": {"scenario": "poses"}, "scenario": {"planner": "faces", "poses": [POSE]}}
    (folder / "summary.json").write_text(json.dumps({**summary, "config": config}))
    rows = list(csv.DictReader((folder / "trajectory.csv").open()))
    assert [int(r["face"]) for r in rows] == [k.face + 1 for k in log.ticks]  # numbered from 1
    assert {r["face"] for r in rows} == {"1", "2"}
    assert [k.face for k in record_of(folder).log.ticks] == [k.face for k in log.ticks]
    # the figures from the folder: the plan made again, its move drawn and the switch marked
    rec = record_of(folder)
    path_ax = figures(rec.log, rec.summary, rec.scenario, rec.slider)["path.png"].axes[0]
    assert len([ln for ln in path_ax.get_lines() if ln.get_marker() == "D"]) == 1
    assert len([ln for ln in path_ax.get_lines() if ln.get_linestyle() == "--"]) == 1
    assert sorted(q.name for q in ps.plot_run(folder, out_dir=tmp_path / "figs")) == sorted(NAMES)
    # a folder written before the column existed: face 1 throughout
    old = tmp_path / "old"
    old.mkdir()
    (old / "summary.json").write_text((folder / "summary.json").read_text())
    with (old / "trajectory.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, [c for c in rows[0] if c != "face"], extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    assert {k.face for k in record_of(old).log.ticks} == {0}
    # a face the slider does not have: one line naming it
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "summary.json").write_text((folder / "summary.json").read_text())
    rows[-1]["face"] = "9"
    with (bad / "trajectory.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    with pytest.raises(ValueError, match=r"face 9 in row \d+, but the slider has 4 faces") as e:
        record_of(bad)
    assert "\n" not in str(e.value)
