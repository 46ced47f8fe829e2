"""An animation of a run: the slider's outline (its real shape), the pusher as a disc on its
active face (at p_y, or backed away while separated; along its dashed path round the resting
slider while it moves to another face, the switch marked with the new face's number), the nominal, the goals with their tolerance rings and heading
arrows (green once reached), the obstacles, the path so far and the time.

``animate`` writes a GIF (Pillow, which matplotlib depends on) or an MP4 (matplotlib's
FFMpegWriter; only where ffmpeg is installed).  Frames are taken every 1/fps s of simulated
time, at most ``max_frames`` of them (a longer run plays faster, and the time stamp says how
much).  The GIF's frames share one palette made of the scene's colours and their blends with
white (antialiased edges, transparency), so each frame is a small indexed image as soon as it
is drawn (matplotlib's PillowWriter keeps every RGBA frame until the end: ten times the
memory) and no colour is lost to an adaptive palette that never saw it.
"""
from __future__ import annotations

import argparse
import math
import pathlib
import shutil
import sys

import numpy as np

from ..dynamics.params import SliderParams
from .palette import GOAL_PENDING_COLOR, GOAL_REACHED_COLOR, PUSHER_COLOR
from .run_files import record_of, require_matplotlib
from .scene import (ARROW_FRACTION, RunArrays, body_to_world, draw_goal, draw_relocation, goals_of, outward_normal,
                    pusher_centre, pusher_radius, recolor, relocations, scene_span, slider_geometry, slider_reach,
                    slider_size)

__all__ = ["animate", "check_target", "frame_times", "AnimateOption", "animate_run", "FORMATS"]

FORMATS = (".gif", ".mp4")
DEFAULT_NAME = "animation.gif"  # --animate without a path: into the run folder
FPS = 10  # frames per second of simulated time (and of playback: a GIF counts in 1/100 s, so 10 is exact)
MAX_FRAMES = 300
WIDTH_IN, DPI = 6.4, 80  # 512 pixels wide, the height from the scene's shape: the default poses run's GIF ~1 MB
SHADES = 10  # blends of each scene colour with white in the GIF's palette
SHAFT_A = 0.6  # the pusher's shaft drawn behind the disc, in slider lengths (so the pusher reads at any scale)


def check_target(path) -> pathlib.Path:
    """The animation's file, checked before any work: a .gif or .mp4 name, matplotlib present,
    ffmpeg on the PATH for an MP4.  ValueError (one line) otherwise."""
    path = pathlib.Path(path)
    if path.suffix.lower() not in FORMATS:
        raise ValueError(f"--animate {str(path)!r}: the file must end in .gif or .mp4")
    try:
        require_matplotlib()
    except ModuleNotFoundError as e:
        raise ValueError(f"--animate: {e}") from None
    if path.suffix.lower() == ".mp4" and shutil.which("ffmpeg") is None:
        raise ValueError(f"--animate {str(path)!r}: an MP4 needs ffmpeg, which is not on the PATH; "
                         f"write a .gif instead, or install ffmpeg")
    return path


def frame_times(t_end: float, fps: float = FPS, max_frames: int = MAX_FRAMES) -> np.ndarray:
    """Simulated times of the frames: every 1/fps s from 0, and t_end (the run's last state);
    when that makes more than max_frames, max_frames of them spread evenly from 0 to t_end."""
    if not (fps > 0 and max_frames >= 1):
        raise ValueError(f"animate needs fps > 0 and max_frames >= 1, got fps = {fps!r}, max_frames = {max_frames!r}")
    t_end = max(float(t_end), 0.0)
    times = np.arange(int(math.floor(t_end * fps + 1e-9)) + 1) / fps
    if t_end - times[-1] > 1e-9:
        times = np.r_[times, t_end]
    return times if len(times) <= max_frames else np.linspace(0.0, t_end, int(max_frames))


def animate(run, path, *, scenario=None, slider: SliderParams | None = None, summary: dict | None = None,
            fps: float = FPS, max_frames: int = MAX_FRAMES) -> pathlib.Path:
    """Write an animation of a run to ``path`` (.gif, or .mp4 with ffmpeg); return the path.

    ``run``: a ``RunLog`` (then ``scenario=`` the scenario it ran, ``slider=`` the plant's
    SliderParams) or a run folder (summary.json + trajectory.csv), as ``plot_run`` takes.
    ValueError on a bad name or folder, ModuleNotFoundError (one line) without matplotlib."""
    path = pathlib.Path(path)
    if path.suffix.lower() not in FORMATS:
        raise ValueError(f"animate: {str(path)!r} must end in .gif or .mp4")
    require_matplotlib()
    if path.suffix.lower() == ".mp4" and shutil.which("ffmpeg") is None:
        raise ValueError("animate: an MP4 needs ffmpeg, which is not on the PATH: write a .gif instead")
    rec = record_of(run, scenario, slider, summary)
    arrays = RunArrays.from_log(rec.log, rec.summary)
    times = frame_times(float(arrays.t[-1]) if len(arrays.t) else 0.0, fps, max_frames)
    scene = _Scene(arrays, rec.summary, rec.scenario, rec.slider, fps, times)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix.lower() == ".gif":
        _write_gif(scene, times, path, fps)
    else:
        _write_mp4(scene, times, path, fps)
    return path


class _Scene:
    """The figure: what stays (nominal, goals, obstacles) drawn once; ``show(t)`` moves the rest."""

    def __init__(self, run: RunArrays, summary: dict, scenario, slider: SliderParams, fps: float, times):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from matplotlib.lines import Line2D
        from matplotlib.patches import Circle

        from .plots import draw_nominal, relocation_handles, shape_label

        self.run, self.slider, self.summary = run, slider, summary
        self.fig = Figure(figsize=(WIDTH_IN, 4.8), dpi=DPI, layout="constrained")
        FigureCanvasAgg(self.fig)
        ax = self.ax = self.fig.subplots()
        goals = goals_of(summary, scenario)
        obstacles = getattr(scenario, "obstacles", ()) or ()
        handles = draw_nominal(ax, run, summary, scenario)
        if obstacles:
            from .track_plots import draw_obstacles

            handles += draw_obstacles(ax, scenario, summary, slider)[:1]
        span = scene_span(run.x[:, :2], goals, obstacles, slider)
        tol = float(summary.get("tolerance_m", getattr(scenario, "tolerance", 0.01)))
        # goals turn green at the time they were reached (the summary's t_s)
        # (no later than the last state: a folder's CSV ends one period before the run did)
        t_last = float(run.t[-1]) if len(run.t) else 0.0
        self.goals = [(min(float(g["t_s"]), t_last) if g.get("reached") and g.get("t_s") is not None else math.inf,
                       draw_goal(ax, i + 1, g["goal"], tol, GOAL_PENDING_COLOR, ARROW_FRACTION * span))
                      for i, g in enumerate(goals)]
        self.reached = [False] * len(self.goals)
        # each move between faces: its path from its start on, its switch marker from the switch on
        self.relocs = relocations(run, scenario)
        self.reloc_arts = []
        for r in self.relocs:
            arts = draw_relocation(ax, r, slider, pusher_radius(summary))
            path_arts = arts[:1] if r.world_path is not None else []
            for a in arts:
                a.set_visible(False)
            self.reloc_arts.append((r, path_arts, arts[len(path_arts):]))
        self.trail, = ax.plot([], [], color="black", lw=1.2, zorder=4)
        self.outline, = ax.plot([], [], color="tab:blue", lw=1.6, zorder=5)
        self.face, = ax.plot([], [], color="tab:blue", lw=3.5, solid_capstyle="butt", zorder=5)
        self.centre, = ax.plot([], [], marker="+", ms=8, mew=1.4, color="tab:blue", zorder=6)
        self.radius = pusher_radius(summary)
        self.shaft, = ax.plot([], [], color=PUSHER_COLOR, lw=3, alpha=0.5, solid_capstyle="round", zorder=6)
        self.pusher = ax.add_patch(Circle((0, 0), self.radius, fc=PUSHER_COLOR, ec="black", lw=0.6, zorder=7))
        self.clock = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", fontsize=10, family="monospace",
                             bbox=dict(fc="white", ec="0.7", alpha=0.9))
        if goals:
            handles += [Line2D([], [], ls="none", marker="o", ms=10, mfc="none", mec=GOAL_PENDING_COLOR, mew=1.4,
                               label="goal (numbered)"),
                        Line2D([], [], ls="none", marker="o", ms=10, mfc="none", mec=GOAL_REACHED_COLOR, mew=1.4,
                               label="goal reached")]
        handles += [Line2D([], [], color="tab:blue", lw=1.6, label=f"slider {shape_label(slider)}\n(face bold)"),
                    Line2D([], [], ls="none", marker="o", ms=7, mfc=PUSHER_COLOR, mec="black",
                           label=f"pusher r = {self.radius * 1e3:g} mm"),
                    Line2D([], [], color="black", lw=1.2, label="path so far")]
        handles += relocation_handles(self.relocs)
        (x0, x1), (y0, y1) = self._limits(span)
        if (y1 - y0) / (x1 - x0) > 0.6:  # a tall scene: the legend beside it
            ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, framealpha=0.9)
        else:  # a wide one (the line): under it, and the figure only as tall as it needs
            ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.18), fontsize=7, ncol=3)
            self.fig.set_size_inches(WIDTH_IN, min(4.8, max(2.8, 0.85 * WIDTH_IN * (y1 - y0) / (x1 - x0) + 1.6)))
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.grid(True, alpha=0.3)
        ax.set_title(f"scenario '{summary.get('scenario', '?')}'"
                     + (f", {summary['mode']}" if summary.get("mode") else ""), fontsize=10)
        self.moving = [self.trail, self.outline, self.face, self.centre, self.shaft, self.pusher, self.clock]
        self._background = None
        step = float(times[1] - times[0]) if len(times) > 1 else 1.0 / fps
        self.speed = step * fps  # simulated seconds per second of playback

    def _limits(self, span: float) -> None:
        """The whole run in view: the path with a slider around it, and what is drawn already
        (the nominal, goals, obstacles)."""
        lim = self.ax.dataLim
        pts = [self.run.x[:, :2].reshape(-1, 2)]
        if np.all(np.isfinite([lim.x0, lim.y0, lim.x1, lim.y1])):
            pts.append(np.array([[lim.x0, lim.y0], [lim.x1, lim.y1]]))
        p = np.vstack(pts)
        margin = slider_reach(self.slider) + 0.03 * span
        lims = [(p[:, i].min() - margin, p[:, i].max() + margin) for i in (0, 1)]
        self.ax.set_xlim(*lims[0])
        self.ax.set_ylim(*lims[1])
        return lims

    def freeze_layout(self) -> None:
        """Lay the figure out once (the first frame): the rest only move artists, and the
        constrained layout would otherwise be solved again for every frame.  A legend beside the
        axes that runs past the figure's right edge (a scene whose equal-aspect axes take the
        whole width) widens the figure by as much, and the layout is solved again."""
        self.fig.canvas.draw()
        legend = self.ax.get_legend()
        for _ in range(3):
            over = 0.0 if legend is None else legend.get_window_extent().x1 - self.fig.bbox.x1
            if over <= 0.5:
                break
            # twice the overrun: the layout centres the axes in the wider figure (half of it goes left);
            # an even width: an MP4's yuv420p needs one
            px = 2 * math.ceil((self.fig.bbox.width + 2.0 * over + 6.0) / 2)
            self.fig.set_size_inches(px / self.fig.dpi, self.fig.get_size_inches()[1])
            self.fig.canvas.draw()
        self.fig.set_layout_engine("none")

    def render(self, t: float) -> np.ndarray:
        """The frame at time t as an (h, w, 3) array.  What does not move (axes, text, legend,
        nominal: nine tenths of the drawing time) is drawn once and copied back each frame
        (blitting), and drawn again only when a goal changes colour or a face switch's path or
        marker appears."""
        canvas = self.fig.canvas
        changed = self.show(t)
        if self._background is None or changed:
            for a in self.moving:
                a.set_animated(True)
            canvas.draw()
            self._background = canvas.copy_from_bbox(self.fig.bbox)
        else:
            canvas.restore_region(self._background)
        for a in self.moving:
            self.ax.draw_artist(a)
        return np.asarray(canvas.buffer_rgba())[..., :3]

    def show(self, t: float) -> bool:
        """Move the slider, the pusher, the trail and the clock to time t; True when a goal
        was reached or a relocation path or switch marker appeared since the last call."""
        run, slider = self.run, self.slider
        if len(run.t) == 0:
            return False
        state = np.array([np.interp(t, run.t, run.x[:, i]) for i in range(4)])
        k = max(int(np.searchsorted(run.t, t, side="right")) - 1, 0)
        face = int(run.face[k])
        if k + 1 < len(run.t) and run.face[k + 1] != face:  # p_y of the next state is on another face
            state[3] = run.x[k, 3]
        outline, face_ends = slider_geometry(slider, face)
        self.outline.set_data(*body_to_world(state, outline).T)
        self.face.set_data(*body_to_world(state, face_ends).T)
        self.centre.set_data([state[0]], [state[1]])
        moving = next((r for r in self.relocs if r.t_start <= t < r.t_switch - 1e-9), None)
        centre = moving.pusher_at(t) if moving is not None else None
        if centre is None:  # on its face
            centre = pusher_centre(state, slider, self.radius, float(run.gap[k]), face)
            out = body_to_world([0.0, 0.0, state[2]], [outward_normal(slider, face)])[0]
        else:  # round the slider: the shaft points away from the slider's centre
            out = (centre - state[:2]) / (np.linalg.norm(centre - state[:2]) or 1.0)
        self.pusher.set_center(centre)
        back = centre + SHAFT_A * slider_size(slider)[0] * out
        self.shaft.set_data([centre[0], back[0]], [centre[1], back[1]])
        done = run.t <= t
        self.trail.set_data(np.r_[run.x[done, 0], state[0]], np.r_[run.x[done, 1], state[1]])
        changed = False
        for r, path_arts, switch_arts in self.reloc_arts:  # appear when they happen (the background is redrawn)
            for arts, t_on in ((path_arts, r.t_start), (switch_arts, r.t_switch)):
                if arts and not arts[0].get_visible() and t >= t_on - 1e-9:
                    for a in arts:
                        a.set_visible(True)
                    changed = True
        for i, (t_reached, artists) in enumerate(self.goals):
            if not self.reached[i] and t >= t_reached - 1e-9:
                recolor(artists, GOAL_REACHED_COLOR)
                self.reached[i] = changed = True
        speed = f"  (×{self.speed:.1f} speed)" if self.speed > 1.05 else ""
        self.clock.set_text(f"t = {t:6.2f} s{speed}")
        return changed


def _palette_image(fig):
    """A "P" image whose palette holds every colour the figure uses (its artists' colours, as
    drawn at their alpha on white) with SHADES blends of each towards white, and greys."""
    from matplotlib.colors import to_rgba
    from PIL import Image

    colors = {(0.0, 0.0, 0.0), (1.0, 1.0, 1.0)}
    for artist in fig.findobj():
        for getter in ("get_color", "get_facecolor", "get_edgecolor", "get_markerfacecolor", "get_markeredgecolor"):
            try:
                value = getattr(artist, getter)()
                rgba = to_rgba(value)
            except (AttributeError, TypeError, ValueError):
                continue
            alpha = rgba[3] if artist.get_alpha() is None else artist.get_alpha()
            if alpha > 0:
                colors.add(tuple(alpha * c + (1 - alpha) for c in rgba[:3]))
    entries = [tuple(int(round(255 * (w + (1 - w) * c))) for c in rgb)
               for rgb in sorted(colors) for w in np.linspace(0.0, 0.9, SHADES)]
    entries += [(v, v, v) for v in range(0, 256, 8)]
    entries = list(dict.fromkeys(entries))[:256]
    img = Image.new("P", (1, 1))
    img.putpalette([c for rgb in entries for c in rgb] + [0, 0, 0] * (256 - len(entries)))
    return img


def _write_gif(scene: _Scene, times, path: pathlib.Path, fps: float) -> None:
    from PIL import Image

    scene.freeze_layout()
    palette, frames = _palette_image(scene.fig), []
    for t in times:
        rgb = Image.fromarray(scene.render(float(t)))
        frames.append(rgb.quantize(palette=palette, dither=Image.Dither.NONE))
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=int(round(1000 / fps)), loop=0,
                   optimize=False)


def _write_mp4(scene: _Scene, times, path: pathlib.Path, fps: float) -> None:
    from matplotlib.animation import FFMpegWriter

    scene.freeze_layout()  # the writer draws whole figures (no blitting): every artist drawn each frame
    writer = FFMpegWriter(fps=fps, codec="h264", extra_args=["-pix_fmt", "yuv420p"])
    with writer.saving(scene.fig, str(path), DPI):
        for t in times:
            scene.show(float(t))
            writer.grab_frame()


# ----------------------------------------------------------------------------
# the run command's --animate
# ----------------------------------------------------------------------------
class AnimateOption(argparse.Action):
    """``--animate [PATH.gif|PATH.mp4]``: checked when the command line is read, before the
    run (one line, exit 2: a bad name, no matplotlib, an MP4 without ffmpeg); without a path
    animation.gif in the run folder."""

    def __init__(self, option_strings, dest, **kw):
        kw.setdefault("nargs", "?")
        kw.setdefault("const", DEFAULT_NAME)
        kw.setdefault("metavar", "PATH.gif|PATH.mp4")
        kw.setdefault("help", f"also write an animation of the run (default {DEFAULT_NAME} in the run folder; "
                              f"an .mp4 needs ffmpeg)")
        super().__init__(option_strings, dest, **kw)

    def __call__(self, parser, namespace, value, option_string=None):
        try:
            check_target(value)
        except ValueError as e:
            parser.exit(2, f"error: {e}\n")
        setattr(namespace, self.dest, value)


def animate_run(value: str, out: pathlib.Path, log, summary: dict, scenario, slider: SliderParams) -> str:
    """The run command's animation, written after its figures; returns the name it reports
    (relative to the run folder when inside it).  The bare option writes into the run folder."""
    path = pathlib.Path(out) / DEFAULT_NAME if value == DEFAULT_NAME else pathlib.Path(value)
    print(f"drawing the animation {path} ...", file=sys.stderr)
    animate(log, path, scenario=scenario, slider=slider, summary=summary)
    try:
        return str(path.resolve().relative_to(pathlib.Path(out).resolve()))
    except ValueError:
        return str(path)

