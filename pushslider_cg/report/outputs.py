"""Where a command writes its run folder, and what it records about how it was asked.

* ``claim_output_dir``: runs never overwrite each other.  Without ``--out`` a command
  writes to its default folder (``runs/line-fom-osqp``) or, when that already holds
  anything, to the first free of ``runs/line-fom-osqp-2``, ``-3``, ...; an explicit
  ``--out DIR`` that holds anything is refused (one ValueError naming it) unless the
  user passed ``--overwrite``.
* ``command_record`` and ``settings_changed``: the command line (as a list and as one
  shell-quoted string) and every setting the ``--config`` / ``--set`` layers changed from
  the defaults, for summary.json and the sweep's aggregate.json.

Claiming is race-safe: two commands started at the same moment never get the same folder.
A folder is claimed by creating a marker file in it with O_EXCL (the one atomic test-and-set
a file system offers); the marker also makes a just-claimed folder non-empty, so a second
command passes it by even before the first has written anything.  ``OutputDir.release``
removes the marker when the command ends (and the folder, if the command created it and
wrote nothing), so the finished folder holds only the command's outputs.
"""
from __future__ import annotations

import os
import shlex
import sys
from dataclasses import dataclass
from pathlib import Path

from ..user_input import check_output_dir

__all__ = ["OutputDir", "claim_output_dir", "command_record", "settings_changed", "MAX_SUFFIX"]

MARKER = ".claimed-by-pushslider_cg"  # present only while a command writes into the folder
MAX_SUFFIX = 10_000  # runs/x-2 ... runs/x-10000: beyond that something is wrong, say so


@dataclass
class OutputDir:
    """A claimed output folder: ``path``; ``created`` (this command made it); ``note``
    (why it is not the default name, for the "writing to" line, or "")."""
    path: Path
    created: bool = False
    note: str = ""

    def release(self) -> None:
        """The command is done with the folder: drop the marker; a folder this command
        created and left empty (a mistake found after the claim, Ctrl-C) goes too."""
        try:
            (self.path / MARKER).unlink()
        except FileNotFoundError:
            pass
        if self.created:
            try:
                self.path.rmdir()  # only succeeds when empty
            except OSError:
                pass


def _holds_anything(p: Path) -> bool:
    try:
        return any(p.iterdir())
    except OSError:
        return True  # unreadable: not ours to write into


def _try_claim(p: Path) -> OutputDir | None:
    """Claim ``p`` if it is free (missing, or an empty folder): the OutputDir, else None."""
    created = False
    try:
        os.makedirs(p, exist_ok=False)
        created = True
    except FileExistsError:
        if not p.is_dir() or _holds_anything(p):
            return None
    except OSError:
        return None  # e.g. a parent that is a file: check_output_dir names the problem below
    try:
        fd = os.open(p / MARKER, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
    except FileExistsError:  # another command claimed it between our two steps
        return None
    except OSError:
        return None
    os.close(fd)
    if any(e.name != MARKER for e in os.scandir(p)):  # someone wrote into it without a marker
        os.unlink(p / MARKER)
        return None
    return OutputDir(p, created)


def claim_output_dir(out: Path | None, default: Path, overwrite: bool = False, option: str = "--out",
                     holds_hint: str = "") -> OutputDir:
    """The folder a command writes to (created, proven writable), or ValueError in one line.

    ``out`` None: ``default``, or the first free of default-2, -3, ... (a folder is free when it
    does not exist or is empty).  ``out`` given: that folder; when it holds anything, refused
    unless ``overwrite`` (``holds_hint`` adds e.g. "continue it with --resume")."""
    if out is not None:
        p = Path(out)
        if p.is_dir() and _holds_anything(p) and not overwrite:
            hint = f"; {holds_hint}" if holds_hint else ""
            raise ValueError(f"{option} {str(p)!r} already holds files{hint}; pass --overwrite to write into it "
                             f"anyway, or choose another folder")
        existed = p.exists()
        check_output_dir(p, option)  # names a file in the way, an unwritable parent
        claimed = _try_claim(p)
        if claimed is None:
            if not overwrite:
                raise ValueError(f"{option} {str(p)!r} is being written by another run; pass --overwrite to "
                                 f"write into it anyway, or choose another folder")
            return OutputDir(p, created=False)
        claimed.created = not existed
        return claimed
    default = Path(default)
    for i in range(1, MAX_SUFFIX + 1):
        p = default if i == 1 else default.with_name(f"{default.name}-{i}")
        claimed = _try_claim(p)
        if claimed is not None:  # the marker was written: the folder is writable
            if i > 1:
                claimed.note = f"{default}/ holds an earlier run"
            return claimed
        if i == 1:
            check_output_dir(default.parent, option)  # e.g. runs/ is a file: say so, do not loop on
    raise ValueError(f"{option}: {default}/ and {default}-2/ ... {default}-{MAX_SUFFIX}/ all hold runs; "
                     f"pass --out to choose a folder")


def command_record(argv: list[str] | None, module: str) -> dict:
    """The command line that made a run: ``argv`` (a list, as ``python -m <module> ...``) and
    ``shell`` (the same, quoted so a shell runs it again), and the folder it ran in."""
    args = list(sys.argv[1:] if argv is None else argv)
    words = ["python", "-m", module, *map(str, args)]
    return {"argv": words, "shell": shlex.join(words), "cwd": os.getcwd()}


def settings_changed(cfg, defaults=None, given: dict | None = None) -> dict:
    """Every setting the --config and --set layers (and --solver / --scenario / --mode) set to
    a value other than the default, as ``{"section.key": value}`` in the units of the TOML
    file.  ``defaults``: the RunConfig to compare with (default: the defaults of the same
    scenario and mode, so ``[run]`` entries differ from line / fom); ``given``: the keys the
    user set, per section (default: ``cfg``'s own sections, which hold exactly the layers).
    Keys nobody set are left out even when they derive from one that was (plant.c from plant.a)."""
    from ..config import RunConfig, SECTIONS

    base = defaults if defaults is not None else RunConfig(scenario_name=cfg.scenario_name, mode=cfg.mode)
    changed: dict = {}
    first = defaults if defaults is not None else RunConfig()  # line / fom
    if cfg.scenario_name != first.scenario_name:
        changed["run.scenario"] = cfg.scenario_name
    if cfg.mode != first.mode:
        changed["run.mode"] = cfg.mode
    if given is None:
        given = {sec: getattr(cfg, sec) for sec in SECTIONS}
    given = {sec: keys for sec, keys in given.items() if keys}
    if not given:
        return changed
    ours, theirs = cfg.resolved(), base.resolved()
    for sec, keys in given.items():
        for k in keys:
            value = ours.get(sec, {}).get(k, keys[k] if isinstance(keys, dict) else None)
            if sec not in theirs or k not in theirs[sec] or theirs[sec][k] != value:
                changed[f"{sec}.{k}"] = value
    return changed
