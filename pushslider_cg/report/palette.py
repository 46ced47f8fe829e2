"""One colour, one meaning, in every figure (and the animation).

A family's colour is a function of its mode schedule only (``mpc/families.runs``), never of
which families a run happened to use, so "slide up 1 step, then stick" has the same colour
in every figure of every run: blue shades start sticking, orange shades start sliding up,
green shades start sliding down (darker = a longer first run or more runs).  The plant's
contact modes have their own palette, which no family uses (grey, magenta, brown, cyan), so a
colour never means a family in one panel and a plant mode in the next.
"""
from __future__ import annotations

from ..mpc.families import runs

PUSHER_COLOR = "tab:red"
# a face switch is the pusher's move (round the slider onto another face): the pusher's colour, in
# the plane (its dashed path, the landing diamond) and over time (errors.png's switch lines, beside
# which nothing of a face run is red)
FACE_SWITCH_COLOR = PUSHER_COLOR
EVENT_COLOR = "tab:purple"  # scripted events: perturbation, goal switches
GOAL_REACHED_COLOR = "tab:green"
GOAL_PENDING_COLOR = "tab:orange"
FALLBACK_COLOR = "black"
# the plant's contact modes (the plant's side of the loop): none of these is a family's hue
PLANT_MODE_COLORS = {"stick": "#555555", "slide_up": "#c51b7d", "slide_down": "#8c510a", "separate": "#17becf"}
_OTHER_MODE_COLOR = "#bbbbbb"

# by the first run's mode: shades of one hue, the first the tab10 colour of that hue
_FAMILY_SHADES = {
    "stick": ("#1f77b4", "#6baed6", "#08519c", "#9ecae1", "#08306b"),
    "slide_up": ("#ff7f0e", "#fdae6b", "#d94801", "#fdd0a2", "#8c2d04"),
    "slide_down": ("#2ca02c", "#74c476", "#006d2c", "#a1d99b", "#00441b"),
}


def family_color(family: str) -> str:
    """The colour of a family (by name or schedule), the same in every figure."""
    if family == "fallback":
        return FALLBACK_COLOR
    try:
        parts = runs(family)
    except (ValueError, KeyError, IndexError, TypeError):  # a name that is no schedule: grey
        return _OTHER_MODE_COLOR
    mode, steps = parts[0]
    shades = _FAMILY_SHADES[mode]
    if len(parts) == 1:  # the mode throughout
        return shades[0]
    # the first shade for a one-step first run then one other mode (the paper's M1 / M2; up<k> gets
    # the k-th); a schedule that starts sticking and then slides never takes "stick throughout"'s
    k = (steps or 1) - 1 + 2 * (len(parts) - 2)
    return shades[1 + k % (len(shades) - 1)] if mode == "stick" else shades[k % len(shades)]


# goals by their number over time (errors.png): neither a family's nor a plant mode's hue, nor the
# measured traces' tab:blue
_GOAL_INDEX_COLORS = ("#7570b3", "#e6ab02", "#1b9e77", "#a6761d", "#e7298a", "#666666")


def goal_index_color(j: int) -> str:
    """The colour of goal j (0-based) in the panels over time."""
    return _GOAL_INDEX_COLORS[j % len(_GOAL_INDEX_COLORS)]


def plant_mode_color(mode: str) -> str:
    return PLANT_MODE_COLORS.get(mode, _OTHER_MODE_COLOR)
