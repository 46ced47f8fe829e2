"""The range of a numeric setting: what a user could mean, checked before any work starts.

Every settings class keeps a ``RANGES`` table next to its validation (``MPCSettings.RANGES``,
``DisturbanceSettings.RANGES``, the scenarios' ``RANGES`` ...): key -> ``Range`` (a number),
or a tuple of ``Range`` (a vector, one per entry).  ``config.setting_ranges`` collects them
all, with the rules that need two sections, for the documentation.

A value outside its range is a user mistake, not a run: ``Range.check`` raises ValueError with
one line naming the key, the value and the range.  The ranges are generous on purpose (a
slider a metre wide, an hour's run) and exist so that no value reaches the code that would
overflow, divide by zero, allocate without bound or loop without end on it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Range", "check_entries", "check_count", "describe"]


def _fmt(v: float) -> str:
    return str(v) if isinstance(v, int) else f"{v:g}"  # an int bound (a seed) exactly


@dataclass(frozen=True)
class Range:
    """lo <= value <= hi (``lo_open`` / ``hi_open``: strict), in ``unit``; ``integer``: an
    integer (not a bool, not a float that happens to be whole)."""

    lo: float
    hi: float
    unit: str = ""
    lo_open: bool = False
    hi_open: bool = False
    integer: bool = False

    def interval(self) -> str:
        """"(0, 3600] s": the bounds and the unit."""
        body = f"{'(' if self.lo_open else '['}{_fmt(self.lo)}, {_fmt(self.hi)}{')' if self.hi_open else ']'}"
        return body + (f" {self.unit}" if self.unit else "")

    def text(self) -> str:
        """The range as written in messages and docs: "in (0, 3600] s", "an integer in [1, 500]"."""
        return f"{'an integer ' if self.integer else ''}in {self.interval()}"

    def contains(self, v) -> bool:
        if self.integer and (isinstance(v, bool) or not isinstance(v, (int, np.integer))):
            return False
        try:
            x = float(v)
        except (TypeError, ValueError, OverflowError):
            return False
        if not math.isfinite(x):
            return False
        above = x > self.lo if self.lo_open else x >= self.lo
        below = x < self.hi if self.hi_open else x <= self.hi
        return above and below

    def check(self, name: str, value):
        """``value`` (a float, or an int for an integer range) when it lies in the range, else
        ValueError naming ``name``.  The messages begin as the checks before the ranges did
        ("must be positive, got 0"), and every one ends with the range."""
        where = f" (range: {self.text()})"
        if self.integer:
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < self.lo:
                raise ValueError(f"{name} must be an integer >= {_fmt(self.lo)}, got {value!r}{where}")
            if not self.contains(value):
                raise ValueError(f"{name} must be {self.text()}, got {value!r}")
            return int(value)
        if isinstance(value, (bool, str, bytes)) or value is None:
            raise ValueError(f"{name} must be a number, got {value!r}{where}")
        try:
            x = float(value)
        except (TypeError, ValueError, OverflowError):
            raise ValueError(f"{name} must be a number, got {value!r}{where}") from None
        if not math.isfinite(x):
            raise ValueError(f"{name} must be finite, got {value!r}{where}")
        if self.contains(x):
            return x
        if x <= 0.0 < self.lo or (self.lo == 0.0 and self.lo_open and x <= 0.0):
            raise ValueError(f"{name} must be positive, got {value!r}{where}")
        if x < 0.0 == self.lo:
            raise ValueError(f"{name} must be >= 0, got {value!r}{where}")
        raise ValueError(f"{name} must be {self.text()}, got {value!r}")


def check_entries(name: str, values, ranges: tuple) -> tuple:
    """Each entry of a vector already checked for its length and finiteness against its own
    range: ``name[i]`` in the message."""
    return tuple(r.check(f"{name}[{i}]", v) for i, (v, r) in enumerate(zip(values, ranges)))


def check_count(name: str, items, most: int) -> None:
    """At most ``most`` entries in the list ``items``: ValueError naming ``name``."""
    if len(items) > most:
        raise ValueError(f"{name} must have at most {most} entries, got {len(items)}")


def describe(entry) -> str:
    """A RANGES table entry as text: one Range, or a vector's ranges entry by entry."""
    if isinstance(entry, Range):
        return entry.text()
    return "entries " + "; ".join(f"[{i}] {r.text()}" for i, r in enumerate(entry))


# Building blocks the scenarios share (their RANGES tables name them): a table-top workspace of
# 20 m x 20 m, headings within 100 turns either way, a contact offset within half a metre (the face
# bounds it further), a scripted jump of up to a metre, a run of up to an hour.
POSITION = Range(-10.0, 10.0, "m")
HEADING_DEG = Range(-36000.0, 36000.0, "deg")  # headings wrap: any of 100 turns either way (a sensor may count turns)
CONTACT = Range(-0.5, 0.5, "m")
STATE = (POSITION, POSITION, HEADING_DEG, CONTACT)  # x0 [x m, y m, theta deg, p_y m]
JUMP = (Range(-1.0, 1.0, "m"), Range(-1.0, 1.0, "m"), HEADING_DEG, CONTACT)  # a perturbation
DURATION = Range(0.0, 3600.0, "s", lo_open=True)
START_TIME = Range(0.0, 3600.0, "s")  # a moment within the run (perturb_at_s)
OBSTACLE = (POSITION, POSITION, Range(0.0, 10.0, "m", lo_open=True))  # [x m, y m, r m]
MARGIN = Range(0.0, 1.0, "m")
MAX_OBSTACLES = 100  # obstacles per scenario: each one is checked against every planned sample
MAX_GOALS = 100  # goals per scenario: the planner's search grows with their number
