"""Checks of what a user typed, shared by every command and the Python API.

One module, one message format:

* unknown names (keys of a section, sections, scenarios, modes, solvers) give
  ``[mpc] unknown key 'epsilom' (did you mean 'epsilon'?); known keys: N, Q, ...``
  -- the closest known name is suggested (``difflib``);
* input files (``--config``) are checked to be readable text, output folders
  (``--out``) and files (``--json``) to be writable, *before* any long work starts,
  each failure one ValueError naming the option and the path;
* ``stdout_closed_quietly`` turns a closed pipe (``--print-config | head``) into a
  quiet exit;
* ``PLOT_HINT`` is the one line that says how to get the figures without matplotlib.

The commands print ``error: <message>`` and exit with code 2 on these ValueErrors.
"""
from __future__ import annotations

import difflib
import os
import sys
import tempfile
from pathlib import Path

__all__ = ["closest", "unknown_message", "check_known", "check_choice", "check_output_dir", "check_output_file",
           "read_text_file", "have_matplotlib", "PLOT_HINT", "stdout_closed_quietly", "warn", "check_option"]

PLOT_HINT = "matplotlib is not installed, so no plots were drawn: pip install 'pushslider_cg[plot]' to get them"


# ----------------------------------------------------------------------------
# unknown names
# ----------------------------------------------------------------------------
def closest(name, known) -> str | None:
    """The known name closest to ``name`` (case-insensitive first, then difflib), or None."""
    known = [str(k) for k in known]
    if not isinstance(name, str):
        return None
    for k in known:
        if k.lower() == name.lower():
            return k
    match = difflib.get_close_matches(name, known, n=1, cutoff=0.6)
    if match:
        return match[0]
    lower = {k.lower(): k for k in known}
    match = difflib.get_close_matches(name.lower(), list(lower), n=1, cutoff=0.6)
    return lower[match[0]] if match else None


def unknown_message(where: str, names, known, what: str = "key", context: str = "", hints: dict | None = None) -> str:
    """``[where] unknown key 'x' (did you mean 'y'?); known keys: ...``.

    ``hints`` maps a name to an explanation used instead of the suggestion (e.g. a key
    that belongs to another section)."""
    names = sorted(str(n) for n in names)
    known = [str(k) for k in known]  # in the caller's (meaningful) order
    parts = []
    for n in names:
        if hints and n in hints:
            parts.append(f"{n!r} ({hints[n]})")
            continue
        c = closest(n, known)
        parts.append(f"{n!r}" + (f" (did you mean {c!r}?)" if c else ""))
    plural = "s" if len(names) > 1 else ""
    prefix = f"[{where}] " if where else ""
    return (f"{prefix}unknown {what}{plural} {', '.join(parts)}{context}; "
            f"known {what}s: {', '.join(known) if known else '(none)'}")


def check_finite(name: str, value) -> float:
    """Return ``value`` as a float, or raise ValueError naming ``name``."""
    import math

    if isinstance(value, (bool, str, bytes)) or value is None:
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def check_known(where: str, d, known, what: str = "key", context: str = "", hints: dict | None = None) -> None:
    """ValueError (``unknown_message``) when ``d`` has names outside ``known``."""
    unknown = set(d) - set(known)
    if unknown:
        raise ValueError(unknown_message(where, unknown, known, what, context, hints))


def check_choice(what: str, value, choices) -> str:
    """``value`` when it is one of ``choices``, else ValueError
    ``unknown scenario 'circel' (did you mean 'circle'?); choose one of line, targets``."""
    if isinstance(value, str) and value in choices:
        return value
    c = closest(value, choices) if isinstance(value, str) else None
    hint = f" (did you mean {c!r}?)" if c else ""
    raise ValueError(f"unknown {what} {value!r}{hint}; choose one of {', '.join(map(str, choices))}")


def did_you_mean(value, choices) -> str:
    """`` (did you mean 'x'?)`` or an empty string: for messages that have their own wording."""
    c = closest(value, choices) if isinstance(value, str) else None
    return f" (did you mean {c!r}?)" if c else ""


def check_option(option: str, value, minimum, strict: bool = False):
    """A command's numeric option within its range: ``value`` when it is finite and
    >= ``minimum`` (> with ``strict``), None passed through (the option not given); else
    ValueError ``--duration must be > 0, got -1.0``."""
    if value is None:
        return None
    import math

    bad = not math.isfinite(value) or (value <= minimum if strict else value < minimum)
    if bad:
        raise ValueError(f"{option} must be {'>' if strict else '>='} {minimum:g}, got {value!r}")
    return value


# ----------------------------------------------------------------------------
# files
# ----------------------------------------------------------------------------
def read_text_file(path, option: str = "--config") -> str:
    """The UTF-8 text of an input file, or ValueError naming the option and the file
    (missing, a folder, a special file such as a FIFO or a device, unreadable, not text)."""
    p = Path(path)
    name = str(p)
    if not p.exists():
        raise ValueError(f"{option} file {name!r} not found")
    if p.is_dir():
        raise ValueError(f"{option} {name!r} is a folder, not a file")
    if not p.is_file():  # a FIFO, a device (/dev/zero), a socket: reading it could block or never end
        raise ValueError(f"{option} {name!r} is {_special_kind(p)}, not a regular file")
    try:
        data = p.read_bytes()
    except PermissionError:
        raise ValueError(f"{option} file {name!r} cannot be read (permission denied)") from None
    except OSError as e:
        raise ValueError(f"{option} file {name!r} cannot be read ({e.strerror or e})") from None
    if b"\0" in data:
        raise ValueError(f"{option} file {name!r} is not a text file (it holds binary data)")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ValueError(f"{option} file {name!r} is not UTF-8 text (byte {e.start}: {data[e.start:e.start + 1]!r})") \
            from None


def _special_kind(p: Path) -> str:
    """What a path that is not a regular file is, in words (for the refusal)."""
    import stat

    try:
        mode = p.stat().st_mode
    except OSError:
        return "not a regular file"
    for test, what in ((stat.S_ISFIFO, "a named pipe (FIFO)"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return what
    return "a special file"


def _reason(e: OSError) -> str:
    return e.strerror or type(e).__name__


def check_output_dir(path, option: str = "--out") -> Path:
    """Create the output folder (and its parents) and prove it writable with a probe file,
    or ValueError naming the option and the path.  Call it after the configuration is
    validated and before the long work."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ValueError(f"{option} {str(p)!r} is an existing file, not a folder")
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ValueError(f"{option} {str(p)!r}: cannot create the folder ({_reason(e)})") from None
    try:
        fd, probe = tempfile.mkstemp(prefix=".write-test-", dir=p)
        os.close(fd)
        os.unlink(probe)
    except OSError as e:
        raise ValueError(f"{option} {str(p)!r}: the folder is not writable ({_reason(e)})") from None
    return p


def check_output_file(path, option: str = "--json") -> Path:
    """Prove that the output file can be written (its folder exists and is writable; the
    path is not a folder), or ValueError naming the option and the path.  A file that
    did not exist is not left behind."""
    p = Path(path)
    if p.is_dir():
        raise ValueError(f"{option} {str(p)!r} is a folder, not a file")
    if p.exists() and not p.is_file() and os.path.realpath(p) != os.devnull:  # a FIFO blocks until read
        raise ValueError(f"{option} {str(p)!r} is {_special_kind(p)}, not a regular file")
    parent = p.parent
    if parent.exists() and not parent.is_dir():
        raise ValueError(f"{option} {str(p)!r}: {str(parent)!r} is a file, not a folder")
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ValueError(f"{option} {str(p)!r}: cannot create the folder {str(parent)!r} ({_reason(e)})") from None
    existed = p.exists()
    try:
        with open(p, "a"):
            pass
    except OSError as e:
        raise ValueError(f"{option} {str(p)!r}: cannot write the file ({_reason(e)})") from None
    if not existed:
        p.unlink()
    return p


# ----------------------------------------------------------------------------
# optional dependencies, pipes, warnings
# ----------------------------------------------------------------------------
def have_matplotlib() -> bool:
    """Whether matplotlib can be imported (the ``plot`` extra)."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def stdout_closed_quietly() -> int:
    """After a BrokenPipeError on stdout (the reader, e.g. ``head``, went away): point
    stdout at /dev/null so that the interpreter's final flush does not complain; exit 0."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # no real file descriptor (e.g. captured in tests)
        pass
    return 0


def warn(text: str, stream=None) -> None:
    """One ``warning: ...`` line on stderr."""
    print(f"warning: {text}", file=stream or sys.stderr, flush=True)
