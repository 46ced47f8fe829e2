"""Progress on stderr, shared by the commands (run, sweep).

On a terminal: one line redrawn in place, ``label [####....] text``.  Into a file or a
pipe (a log): no carriage returns, one plain line each time another tenth of the work
is done.  ``close(note)`` always shows the last state reached (a run that ends early
ends the bar where it stopped, not at the last redraw) and why it ended.
"""
from __future__ import annotations

import sys
import time

WIDTH = 30  # characters of the bar


class ProgressBar:
    """``draw(done, total, text)`` as often as convenient; it redraws at most every
    ``every_s`` seconds on a terminal and once per tenth of ``total`` otherwise; silent
    when disabled.  ``close(note=None)`` ends it with the last state and the note."""

    def __init__(self, label: str, enabled: bool = True, stream=None, every_s: float = 0.05,
                 tty: bool | None = None):
        self.label, self.enabled, self.every_s = label, enabled, every_s
        self.stream = stream if stream is not None else sys.stderr
        self.tty = _isatty(self.stream) if tty is None else tty
        self.t0 = time.perf_counter()
        self._last = 0.0
        self._state: tuple | None = None  # (done, total, text) of the last draw call
        self._shown: tuple | None = None  # what was last written
        self._tenth = -1  # non-terminal: the last tenth written

    @property
    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    def draw(self, done: int, total: int, text: str) -> None:
        if not self.enabled:
            return
        self._state = (done, total, text)
        if self.tty:
            now = time.perf_counter()
            if now - self._last < self.every_s and done < total:
                return
            self._last = now
            self._write_frame()
        else:
            tenth = int(10 * done / max(total, 1))
            if tenth > self._tenth:
                self._tenth = tenth
                self._write_line()

    def _line(self) -> str:
        done, total, text = self._state
        frac = min(max(done / max(total, 1), 0.0), 1.0)
        n = int(WIDTH * frac)
        return f"{self.label} [{'#' * n}{'.' * (WIDTH - n)}] {text}"

    def _write_frame(self) -> None:
        self.stream.write("\r" + self._line())
        self.stream.flush()
        self._shown = self._state

    def _write_line(self) -> None:
        self.stream.write(self._line() + "\n")
        self.stream.flush()
        self._shown = self._state

    def close(self, note: str | None = None) -> None:
        """End the progress output: the last state reached (if not on screen yet) and
        ``note`` (e.g. why a run ended early) on the same line."""
        if not self.enabled:
            return
        suffix = f"  -- {note}" if note else ""
        if self._state is None:
            if note:
                self.stream.write(f"{self.label}: {note}\n")
        elif self.tty:
            if self._shown != self._state or note:
                self.stream.write("\r" + self._line() + suffix)
            self.stream.write("\n")
        elif self._shown != self._state or note:
            self.stream.write(self._line() + suffix + "\n")
        self.stream.flush()


def _isatty(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False
