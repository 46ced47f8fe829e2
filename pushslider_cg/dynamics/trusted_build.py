"""Trusting what we compile before we load it (``native`` and the C controllers share this).

A shared library is code: loading it (``casadi.external``, ``ctypes.CDLL``) runs it as the
current user.  So a library is loaded only from a folder nobody else could have written:

* build folders are created ``0700`` (``make_private_dirs``: ``mkdir`` with the mode and an
  explicit ``chmod``, so the umask cannot widen it);
* before a library is built into or loaded from a folder, every folder from the cache root
  down to the library, and the library itself, must be owned by the current user and not
  writable by group or others (``check_chain``), else ``UnsafeBuildFolder`` (a ValueError:
  the commands print its one line and exit 2) and nothing is loaded;
* the stamp beside a library records the sha256 of the library as built (``file_sha256``);
  a library whose bytes differ is rebuilt, not loaded (the callers compare).

The folders above the cache root are not checked (a ``$PUSHSLIDER_CG_BUILD`` under a folder
another user may rename is the user's choice; docs/security.md says so).
"""
from __future__ import annotations

import hashlib
import os
import stat
from pathlib import Path

PRIVATE_DIR = 0o700
ENV_BUILD = "PUSHSLIDER_CG_BUILD"  # the same variable as native.ENV_BUILD (named here for the messages)


class UnsafeBuildFolder(ValueError):
    """A build folder or library another user could have written: nothing is loaded from it."""


def make_private_dirs(folder: Path) -> None:
    """Create ``folder`` and its missing parents with mode 0700, whatever the umask.

    Folders that exist already are left as they are (``check_chain`` judges them); a folder
    another process creates at the same moment is fine too."""
    folder = Path(folder).absolute()
    missing = []
    p = folder
    while not os.path.lexists(p) and p != p.parent:
        missing.append(p)
        p = p.parent
    for d in reversed(missing):
        try:
            os.mkdir(d, PRIVATE_DIR)
        except FileExistsError:
            continue
        os.chmod(d, PRIVATE_DIR)  # mkdir's mode is masked by the umask; the chmod is not


def file_sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def chain(target: Path, root: Path) -> list[Path]:
    """The paths to check for ``target``: root and every path below it down to target; a
    target outside root is judged by its own folder and itself."""
    target, root = Path(target).absolute(), Path(root).absolute()
    try:
        rel = target.relative_to(root)
    except ValueError:
        return [target.parent, target]
    out = [root]
    for part in rel.parts:
        out.append(out[-1] / part)
    return out


def _problem(path: Path) -> str | None:
    """Why path cannot be trusted, or None (a missing path is judged when it exists)."""
    try:
        lst = os.lstat(path)
        st = os.stat(path) if stat.S_ISLNK(lst.st_mode) else lst
    except FileNotFoundError:
        return None
    uid = os.getuid() if hasattr(os, "getuid") else None
    if uid is not None:
        for s, what in (((lst, "the symlink"),) if lst is not st else ()) + ((st, "it"),):
            if s.st_uid != uid:
                return f"{what} is owned by uid {s.st_uid}, not by you (uid {uid})"
    if st.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
        who = "group and others" if st.st_mode & stat.S_IWGRP and st.st_mode & stat.S_IWOTH else (
            "its group" if st.st_mode & stat.S_IWGRP else "others")
        return f"it is writable by {who} (mode {stat.S_IMODE(st.st_mode):04o})"
    return None


def check_chain(target: Path, root: Path) -> None:
    """UnsafeBuildFolder (one line: the path, why, the fix) unless every existing path of
    ``chain(target, root)`` is owned by the current user and writable by nobody else."""
    for p in chain(target, root):
        why = _problem(p)
        if why is None:
            continue
        is_dir = p.is_dir()
        kind = "build folder" if is_dir else "compiled library"
        owned = why.startswith(("it is owned", "the symlink is owned"))
        if owned:
            fix = (f"use a folder of your own: set {ENV_BUILD} to one" if is_dir
                   else f"delete it (it is rebuilt) or set {ENV_BUILD} to a folder of your own")
        else:
            fix = (f"run `chmod {'700' if is_dir else 'go-w'} {p}` or set {ENV_BUILD} to a folder of your own")
        raise UnsafeBuildFolder(f"refusing to load compiled code: {kind} {p}: {why}, so another user could "
                                f"have planted a library there; {fix}")


__all__ = ["UnsafeBuildFolder", "make_private_dirs", "check_chain", "chain", "file_sha256", "PRIVATE_DIR"]
