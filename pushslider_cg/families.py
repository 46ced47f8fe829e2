"""Families of mode schedules (lists of N contact modes, one per horizon step)."""
from __future__ import annotations


def paper_families(N: int) -> dict[str, tuple]:
    """The paper's three: M1 slide up at n = 0 then stick; M2 slide down at n = 0 then
    stick; M3 stick throughout."""
    stick = ("stick",) * (N - 1)
    return {"M1": ("slide_up",) + stick, "M2": ("slide_down",) + stick, "M3": ("stick",) + stick}
