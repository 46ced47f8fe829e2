"""The GIF's frames: the env's own rendering (the goal in green, the block, the agent, the red
cross of the last action's target) with the controller's plan drawn over it (pillow).

Drawn in the env's pixels by ``adapter.render_pixels`` (no y flip; 680 / 512 render px per world
px): the current route's planned path of the block's centre of gravity (orange, a dot where it
starts), the agent's planned moves between faces (purple, dashed) and the path it walks now
(purple, thin), the active face on the block as it is (pink), and a caption line: seed, step,
coverage, phase and face, with the colours' legend.
"""
from __future__ import annotations

import numpy as np

from . import adapter as ad

ROUTE = (255, 140, 0)
MOVES = (138, 43, 226)
FACE = (255, 20, 147)
TEXT = (0, 0, 0)


def _font(size: int = 13):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # pillow < 10.1: the fixed bitmap font
        return ImageFont.load_default()


def _dashed(draw, pts, fill, width: int = 2, dash: float = 7.0, gap: float = 5.0) -> None:
    """A dashed polyline through pixel points ``pts`` (n, 2)."""
    on, left = True, dash
    for a, b in zip(pts[:-1], pts[1:]):
        a, b = np.asarray(a, float), np.asarray(b, float)
        L = float(np.hypot(*(b - a)))
        t = 0.0
        while t < L:
            step = min(left, L - t)
            if on:
                p, q = a + (b - a) * (t / L), a + (b - a) * ((t + step) / L)
                draw.line([tuple(p), tuple(q)], fill=fill, width=width)
            t += step
            left -= step
            if left <= 1e-9:
                on = not on
                left = dash if on else gap


def overlay(frame, view, seed: int, step: int, coverage: float):
    """The env's frame (H x W x 3 uint8) with ``view`` (``controller.PlanView``) drawn over it,
    as a pillow RGB image."""
    from PIL import Image, ImageDraw

    img = Image.fromarray(np.asarray(frame, np.uint8)).convert("RGB")
    w, h = img.size
    d = ImageDraw.Draw(img)
    px = lambda P: [tuple(p) for p in ad.render_pixels(P, w, h)]  # noqa: E731
    for move in view.agent_moves:
        _dashed(d, px(move), MOVES)
    if view.agent_path is not None and len(view.agent_path) > 1:
        d.line(px(view.agent_path), fill=MOVES, width=1)
    if len(view.route) > 1:
        d.line(px(view.route), fill=ROUTE, width=2)
    if len(view.route):
        c = px(view.route[:1])[0]
        d.ellipse([c[0] - 3, c[1] - 3, c[0] + 3, c[1] + 3], fill=ROUTE)
    if view.face is not None:
        d.line(px(view.face[1]), fill=FACE, width=5)
    # the caption: what and when, then the legend
    font = _font()
    phase = view.phase or "-"
    where = f" face {view.face[0]}" if view.face is not None else ""
    line = f"seed {seed}  step {step}  coverage {coverage:.3f}  {phase}{where}"
    strip = Image.new("RGBA", (w, 36), (255, 255, 255, 190))  # translucent: the arena's top shows through
    img.paste(strip, (0, 0), strip)
    d.text((6, 2), line, fill=TEXT, font=font)
    x = 6
    for label, colour, style in (("block's route", ROUTE, 2), ("agent's planned moves", MOVES, "dashed"),
                                 ("agent's path now", MOVES, 1), ("active face", FACE, 4)):
        y = 26
        if style == "dashed":
            _dashed(d, [(x, y), (x + 24, y)], colour)
        else:
            d.line([(x, y), (x + 24, y)], fill=colour, width=style)
        d.text((x + 30, 19), label, fill=TEXT, font=font)
        x += 30 + int(d.textlength(label, font=font)) + 14
    return img


def frame_for_gif(img):
    """A frame kept for the GIF: palette-quantised (a third of the memory of RGB)."""
    return img.quantize(colors=128)


__all__ = ["overlay", "frame_for_gif", "ROUTE", "MOVES", "FACE"]
