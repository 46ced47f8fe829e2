"""report/animation.py: ps.animate and the run command's --animate (issue 23, item 12)."""
from __future__ import annotations

import math
import sys

import numpy as np
import pytest

pytest.importorskip("matplotlib")
Image = pytest.importorskip("PIL.Image")

import pushslider_cg as ps  # noqa: E402
from pushslider_cg import run  # noqa: E402
from pushslider_cg.simulation import scenarios, simulate  # noqa: E402

FPS = 10
PUSHER_RGB = np.array([214, 39, 40])  # tab:red, the pusher disc
SLIDER_RGB = np.array([31, 119, 180])  # tab:blue, the slider outline


@pytest.fixture(scope="module")
def line_run():
    sc = scenarios.LineScenario(duration=2.5)
    log = simulate.run_closed_loop(sc, ps.FOMController(), ps.Plant())
    return log, sc


def _frames(path):
    with Image.open(path) as im:
        out = []
        for k in range(im.n_frames):
            im.seek(k)
            out.append(np.asarray(im.convert("RGB")).astype(int))
        return out


def _pixels_near(frame, rgb, tol=30):
    return int(np.sum(np.all(np.abs(frame - rgb) <= tol, axis=-1)))


def test_gif_frames_every_tenth_of_a_second(line_run, tmp_path):
    log, sc = line_run
    path = ps.animate(log, tmp_path / "line.gif", scenario=sc)
    assert path.is_file() and path.read_bytes()[:6] in (b"GIF89a", b"GIF87a")
    frames = _frames(path)
    t_end = log.final_t
    # a frame at 0, 0.1, 0.2, ... s up to the end, and one at the end itself
    expected = sum(1 for k in range(1000) if k / FPS <= t_end + 1e-9) + (0 if math.isclose(t_end * FPS, round(t_end * FPS)) else 1)
    assert len(frames) == expected
    with Image.open(path) as im:
        assert im.info["duration"] == round(1000 / FPS)
    first, last = frames[0], frames[-1]
    for f in (first, last):  # an image, not a blank: the pusher disc and the slider are drawn
        assert f.std() > 10 and _pixels_near(f, PUSHER_RGB) > 5 and _pixels_near(f, SLIDER_RGB) > 50
    assert np.abs(first - last).sum() > 0  # the slider moved
    # the pusher moved with it, to the right (the line runs along +x)
    cols = [np.nonzero(np.all(np.abs(f - PUSHER_RGB) <= 30, axis=-1))[1].mean() for f in (first, last)]
    assert cols[1] > cols[0] + 50


def test_long_runs_are_spread_over_max_frames(line_run, tmp_path):
    log, sc = line_run
    frames = _frames(ps.animate(log, tmp_path / "few.gif", scenario=sc, max_frames=10))
    assert len(frames) == 10


def test_animate_from_a_run_folder(tmp_path):
    folder = tmp_path / "run"
    assert run.main(["--out", str(folder), "--quiet", "--no-plots", "--set", "scenario.duration=1.0",
                     "--animate"]) == 0
    frames = _frames(folder / "animation.gif")  # the bare option: into the run folder
    assert len(frames) == 12  # 0, 0.1, ..., 1 s and the end, 1.02 s (34 periods of 30 ms)
    again = ps.animate(folder, tmp_path / "again.gif")  # what the folder holds is enough
    assert len(_frames(again)) == 11  # its CSV ends one period before the run did: 0, ..., 0.9 s, 0.99 s


def test_bad_names_and_missing_tools_stop_before_the_run(tmp_path, monkeypatch, capsys):
    out = tmp_path / "never"
    for argv, text in ((["--animate", str(tmp_path / "a.avi")], ".gif or .mp4"),):
        with pytest.raises(SystemExit) as e:
            run.main(["--out", str(out), "--quiet", *argv])
        assert e.value.code == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and text in err
    # an MP4 without ffmpeg
    import shutil

    monkeypatch.setattr(shutil, "which", lambda name: None)
    with pytest.raises(SystemExit) as e:
        run.main(["--out", str(out), "--quiet", "--animate", str(tmp_path / "a.mp4")])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and "ffmpeg" in err
    with pytest.raises(ValueError, match="ffmpeg"):
        ps.animate(tmp_path, tmp_path / "a.mp4")
    assert not out.exists()  # nothing was run


def test_without_matplotlib_one_line_exit_2(tmp_path, monkeypatch, capsys, line_run):
    log, sc = line_run
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib raises ImportError
    with pytest.raises(SystemExit) as e:
        run.main(["--out", str(tmp_path / "never"), "--quiet", "--animate"])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and "matplotlib" in err and "pip install" in err
    with pytest.raises(ModuleNotFoundError, match="pip install"):
        ps.animate(log, tmp_path / "x.gif", scenario=sc)
    assert not (tmp_path / "never").exists()


@pytest.mark.slow
def test_default_poses_run_gif_is_small(tmp_path):
    """The default poses run (51 s, its heading through ~480 deg): a GIF under 3 MB, at most 300
    frames, the heading panel wrapped."""
    folder = tmp_path / "poses"
    assert run.main(["--scenario", "poses", "--out", str(folder), "--quiet", "--animate"]) == 0
    gif = folder / "animation.gif"
    assert gif.stat().st_size < 3e6
    with Image.open(gif) as im:
        assert im.n_frames == 300
    rows = np.loadtxt(folder / "trajectory.csv", delimiter=",", skiprows=1, usecols=3)
    assert np.degrees(rows).max() > 400  # the heading the wrapped panel must bring into (-180, 180]


# ----------------------------------------------------------------------------
# issue 21: the real outline, the pusher on the active face, its moves between faces
# ----------------------------------------------------------------------------
def _scene(log, sc, slider, summary=None):
    from pushslider_cg.report.animation import _Scene, frame_times
    from pushslider_cg.report.run_files import record_of
    from pushslider_cg.report.scene import RunArrays

    rec = record_of(log, sc, slider, summary)
    arrays = RunArrays.from_log(rec.log, rec.summary)
    return _Scene(arrays, rec.summary, rec.scenario, rec.slider, FPS, frame_times(float(arrays.t[-1])))


def test_animation_pusher_on_face_2_of_a_12_by_5_rectangle():
    """The disc at the contact on the active face (here the second, y = -b/2: p_y runs along -x),
    by hand: body (-p_y, -b/2 - r), then the slider's pose."""
    a, b, r = 0.12, 0.05, 0.005
    x, y, th, p = 0.10, -0.05, 0.7, 0.013
    log = simulate.RunLog("targets")
    for k in range(3):
        log.ticks.append(simulate.Tick(t=0.03 * k, x=np.array([x, y, th, p]), u=np.zeros(2), family="M1",
                                       plant_mode="stick", tick_s=1e-3, costs={}, face=1))
    log.final_state, log.final_t = np.array([x, y, th, p]), 0.09
    scene = _scene(log, scenarios.TargetsScenario(targets=((0.3, 0.0),)), ps.SliderParams(a=a, b=b))
    scene.show(0.03)
    bx, by = -p, -b / 2 - r
    expected = (x + math.cos(th) * bx - math.sin(th) * by, y + math.sin(th) * bx + math.cos(th) * by)
    assert np.allclose(scene.pusher.center, expected, atol=1e-12)
    ends = np.c_[scene.face.get_data()]  # the bold face: y = -b/2 from x = -a/2 to +a/2 (either way)
    body = (ends - [x, y]) @ np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    assert np.allclose(sorted(body[:, 0]), [-a / 2, a / 2]) and np.allclose(body[:, 1], -b / 2)
    assert len(scene.outline.get_xdata()) == 5  # the closed 12 x 5 box


def test_animation_moves_the_pusher_along_its_path_round_the_slider(tmp_path):
    from face_run import face_run

    log, summary, sc, slider = face_run()
    scene = _scene(log, sc, slider, summary)
    (reloc,) = scene.relocs
    (_, path_arts, switch_arts), = scene.reloc_arts
    path = np.c_[path_arts[0].get_data()]
    t_mid = 0.5 * (reloc.t_start + reloc.t_switch)
    scene.show(t_mid)
    c = np.asarray(scene.pusher.center)
    # on the dashed polyline (distance to its nearest segment ~0), away from both its ends
    d = min(np.linalg.norm(c - (p + np.clip((c - p) @ (q - p) / ((q - p) @ (q - p)), 0, 1) * (q - p)))
            for p, q in zip(path[:-1], path[1:]))
    assert d < 1e-9 and np.linalg.norm(c - path[0]) > 0.01 and np.linalg.norm(c - path[-1]) > 0.01
    assert path_arts[0].get_visible() and not any(a.get_visible() for a in switch_arts)  # not switched yet
    scene.show(reloc.t_switch + 0.1)
    assert all(a.get_visible() for a in switch_arts)
    assert any(getattr(a, "get_text", lambda: "")() == "face 2" for a in switch_arts)
    # the GIF: drawn, the pusher's colour in the frame halfway through the move
    gif = ps.animate(log, tmp_path / "faces.gif", scenario=sc, slider=slider, summary=summary)
    frames = _frames(gif)
    k = int(round(t_mid * FPS))
    assert _pixels_near(frames[k], PUSHER_RGB) > 20 and np.abs(frames[k] - frames[0]).sum() > 0


def test_a_legend_beside_a_square_scene_is_not_cut():
    """A T slider and a goal as far up as right: the equal-aspect axes take the figure's width and
    the legend beside them ran past its edge; the figure is widened (to an even width)."""
    log = simulate.RunLog("targets")
    for k in range(3):
        log.ticks.append(simulate.Tick(t=0.03 * k, x=np.zeros(4), u=np.zeros(2), family="M1", plant_mode="stick",
                                       tick_s=1e-3, costs={}))
    log.final_state, log.final_t = np.zeros(4), 0.09
    scene = _scene(log, scenarios.TargetsScenario(targets=((0.4, 0.4),)), ps.SliderParams(shape="T"))
    scene.freeze_layout()
    legend = scene.ax.get_legend().get_window_extent()
    assert legend.x1 <= scene.fig.bbox.x1 - 1 and scene.ax.yaxis.label.get_window_extent().x0 >= 0
    assert round(scene.fig.bbox.width) % 2 == 0 and scene.fig.bbox.width >= 512
