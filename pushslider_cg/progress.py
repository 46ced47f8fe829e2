"""A one-line progress bar on stderr, shared by the commands (run, sweep)."""
from __future__ import annotations

import sys
import time


class ProgressBar:
    """Redraws ``label [####....] text`` in place, at most every ``every_s`` seconds
    (and always at the end); silent when disabled."""

    def __init__(self, label: str, enabled: bool = True, stream=None, every_s: float = 0.05):
        self.label, self.enabled, self.every_s = label, enabled, every_s
        self.stream = stream if stream is not None else sys.stderr
        self.t0 = time.perf_counter()
        self._last = 0.0

    @property
    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    def draw(self, done: int, total: int, text: str) -> None:
        now = time.perf_counter()
        if not self.enabled or (now - self._last < self.every_s and done < total):
            return
        self._last = now
        frac = done / max(total, 1)
        bar = "#" * int(30 * frac) + "." * (30 - int(30 * frac))
        self.stream.write(f"\r{self.label} [{bar}] {text}")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()
