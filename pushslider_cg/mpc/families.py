"""Families of mode schedules (lists of N contact modes, one per horizon step)."""
from __future__ import annotations

import itertools
import re


def paper_families(N: int) -> dict[str, tuple]:
    """The paper's three: M1 slide up at n = 0 then stick; M2 slide down at n = 0 then
    stick; M3 stick throughout."""
    stick = ("stick",) * (N - 1)
    return {"M1": ("slide_up",) + stick, "M2": ("slide_down",) + stick, "M3": ("stick",) + stick}


_SHORT = {"stick": "stick", "slide_up": "up", "slide_down": "down"}
_LONG = {v: k for k, v in _SHORT.items()}
_MODE_NAMES = ("stick", "slide_up", "slide_down")


def schedule_label(schedule) -> str:
    """Run-length label of a schedule, e.g. ("slide_up", "stick", "stick") -> "up1-stick2".

    Accepts mode names or indices (0 stick, 1 slide up, 2 slide down)."""
    names = [_MODE_NAMES[m] if not isinstance(m, str) else m for m in schedule]
    out, i = [], 0
    while i < len(names):
        j = i
        while j < len(names) and names[j] == names[i]:
            j += 1
        out.append(f"{_SHORT[names[i]]}{j - i}")
        i = j
    return "-".join(out)


def parse_label(label: str) -> tuple:
    """Inverse of schedule_label: "up1-stick9" -> ("slide_up", "stick", ..., "stick")."""
    out = []
    for part in label.split("-"):
        m = re.fullmatch(r"(stick|up|down)(\d+)", part)
        if not m:
            raise ValueError(f"bad schedule label part {part!r} in {label!r} (expected e.g. up1-stick9)")
        out += [_LONG[m.group(1)]] * int(m.group(2))
    return tuple(out)


_WORDS = {"stick": "stick", "slide_up": "slide up", "slide_down": "slide down"}


def runs(family) -> list[tuple[str, int | None]]:
    """The mode runs of a family, [(mode, steps), ...]; the last run's steps is None when the
    name does not fix it (it lasts to the horizon's end: "M1" is slide up 1, then stick to N).

    ``family`` is a schedule (modes or indices) or a name of the built-in sets: M1 / M2 / M3,
    up<k> / down<k> / stick, or a run-length label ("down1-stick34").  ValueError otherwise."""
    if not isinstance(family, str):
        names = [_MODE_NAMES[m] if not isinstance(m, str) else m for m in family]
        return [(m, len(list(g))) for m, g in itertools.groupby(names)]
    if family in ("M1", "M2", "M3"):
        *first, (last, _) = runs(paper_families(2)[family])  # its last run lasts to N, whatever N
        return first + [(last, None)]
    if family == "stick":
        return [("stick", None)]
    m = re.fullmatch(r"(up|down)(\d+)", family)
    if m:
        return [(_LONG[m.group(1)], int(m.group(2))), ("stick", None)]
    return runs(parse_label(family))


def label(family) -> str:
    """A family in words, by its mode schedule: "M1" -> "slide up 1 step, then stick",
    "M3" / "stick35" -> "stick throughout", "down2-up1-stick32" -> "slide down 2 steps, slide up
    1 step, then stick".  The figures and the compare command name families with this; a name
    that is no schedule ("fallback", a user's own) is returned as it is."""
    try:
        parts = runs(family)
    except (ValueError, KeyError, IndexError, TypeError):
        return str(family)
    if len(parts) == 1:
        return f"{_WORDS[parts[0][0]]} throughout"
    words = [f"{_WORDS[m]} {n} step{'s' if n != 1 else ''}" for m, n in parts[:-1]]
    return ", ".join(words) + f", then {_WORDS[parts[-1][0]]}"


def k_step_families(N: int, kmax: int = 5) -> dict[str, tuple]:
    """Slide up (or down) for the first k steps, then stick, for k = 1..kmax; plus stick
    throughout.  k = 1 and "stick" are the paper's three families."""
    if N < 1 or kmax < 1:
        raise ValueError(f"k_step_families needs N >= 1 and kmax >= 1, got N = {N}, kmax = {kmax}")
    fam = {}
    for k in range(1, min(kmax, N) + 1):
        fam[f"up{k}"] = ("slide_up",) * k + ("stick",) * (N - k)
        fam[f"down{k}"] = ("slide_down",) * k + ("stick",) * (N - k)
    fam["stick"] = ("stick",) * N
    return fam


def two_phase_families(N: int, kmax: int = 5) -> dict[str, tuple]:
    """k_step_families plus the paper's intuition of a correction and a counter-correction:
    slide one way for a steps, the other way for b steps (a + b <= kmax), then stick."""
    fam = k_step_families(N, kmax)
    for first, second in (("slide_up", "slide_down"), ("slide_down", "slide_up")):
        for a in range(1, kmax):
            for b in range(1, kmax - a + 1):
                if a + b <= N:
                    s = (first,) * a + (second,) * b + ("stick",) * (N - a - b)
                    fam[schedule_label(s)] = s
    return fam


def blocked_families(N: int, blocks=None) -> dict[str, tuple]:
    """Every schedule that holds one mode per block, 3^len(blocks) of them, by label; blocks
    default to the MIQP's [1, 1, N - 2] (27 schedules).  As the C controller's family set
    (ccontroller.CFOMController(..., families=blocked_families(N))) the Family-of-Modes tick
    is the exact blocked MIQP: the least cost over all of its schedules."""
    blocks = (1, 1, N - 2) if blocks is None else tuple(int(b) for b in blocks)
    if not blocks or min(blocks) < 1 or sum(blocks) != N:
        raise ValueError(f"blocks must be positive lengths summing to N = {N}, got {list(blocks)}")
    fam = {}
    for modes in itertools.product(_MODE_NAMES, repeat=len(blocks)):
        s = tuple(m for m, L in zip(modes, blocks) for _ in range(L))
        fam[schedule_label(s)] = s
    return fam


FAMILY_SETS = ("paper", "k<K> (e.g. k5: slide up/down for the first 1..K steps, then stick)",
               "ud<K> (k<K> plus slide one way then the other, a + b <= K steps)")


def family_set(name: str, N: int) -> dict[str, tuple]:
    """A built-in family set by name: "paper" (M1, M2, M3), "k<K>" (k_step_families with
    kmax = K, e.g. "k5"), "ud<K>" (two_phase_families with kmax = K)."""
    if name == "paper":
        return paper_families(N)
    m = re.fullmatch(r"(k|ud)(\d+)", name)
    if m and int(m.group(2)) >= 1:
        k = int(m.group(2))
        return k_step_families(N, k) if m.group(1) == "k" else two_phase_families(N, k)
    raise ValueError(f"unknown family set {name!r}; known: {list(FAMILY_SETS)}")
