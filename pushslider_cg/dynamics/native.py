"""Loading the compiled model functions (and compiling them once when needed).

The runtime imports only this module, never the generator.  The C sources come from
the committed top-level ``generated/`` folder: a wheel or a non-editable install carries
a copy as package data (``pushslider_cg/_generated/``, copied there at build time by
``setup.py``), a source checkout (editable install) uses ``generated/`` itself.  They are
compiled on first use into a per-user cache folder keyed by the model hash,

    $XDG_CACHE_HOME/pushslider_cg/<model sha256[:16]>/libpscg_model.so   (~/.cache/... by default)

and each function is loaded with ``casadi.external``.  Environment variables override the
folders: ``PUSHSLIDER_CG_GENERATED`` (the sources), ``PUSHSLIDER_CG_BUILD`` (the cache root;
the per-model folder is created below it).  Builds are safe when several processes start
at once: a file lock serialises them and the library is compiled to a temporary name and
renamed into place, so every process loads a complete library.  Only libraries we built are
loaded (``trusted_build``): the build folders are created 0700, the folders from the cache
root down to the library and the library must be yours and writable by you only, and the
stamp holds the library's sha256 (different bytes: rebuilt, not loaded).  Calls go through
``casadi.FunctionBuffer`` on preallocated numpy arrays (about 0.1 us of overhead instead of
~25 us for a call with numpy arguments).
"""
from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import subprocess
import tempfile
from functools import lru_cache
from pathlib import Path

import casadi as ca
import numpy as np

from . import trusted_build
from .trusted_build import UnsafeBuildFolder  # noqa: F401 - re-exported: the commands' exit-2 error

LIB_NAME = "pscg_model"
ENV_GENERATED = "PUSHSLIDER_CG_GENERATED"
ENV_BUILD = "PUSHSLIDER_CG_BUILD"
_PACKAGE = Path(__file__).resolve().parents[1]  # pushslider_cg/ (this file is in dynamics/)
PACKAGED_GENERATED = _PACKAGE / "_generated"  # wheel / non-editable install (setup.py copies generated/ here)
CHECKOUT_GENERATED = _PACKAGE.parent / "generated"  # a source checkout (editable install)
CFLAGS = ["-O2", "-fPIC", "-shared", "-std=c99", "-Wall", "-Wextra", "-Werror"]


class NativeBuildError(RuntimeError):
    """The generated C could not be found, compiled or loaded."""


def generated_dir() -> Path:
    """The folder of the generated C sources: $PUSHSLIDER_CG_GENERATED, else the installed
    package data, else the checkout's generated/."""
    env = os.environ.get(ENV_GENERATED)
    if env:
        return Path(env).expanduser().absolute()
    for d in (PACKAGED_GENERATED, CHECKOUT_GENERATED):
        if (d / "manifest.json").is_file():
            return d
    # missing (manifest() says so): name the folder this layout should have
    return CHECKOUT_GENERATED if (_PACKAGE.parent / "build_codegen.py").is_file() else PACKAGED_GENERATED


def cache_root() -> Path:
    """$PUSHSLIDER_CG_BUILD, else $XDG_CACHE_HOME/pushslider_cg (~/.cache/pushslider_cg)."""
    env = os.environ.get(ENV_BUILD)
    if env:
        return Path(env).expanduser().absolute()
    xdg = os.environ.get("XDG_CACHE_HOME")
    if xdg and Path(xdg).is_absolute():  # the XDG spec: relative values are ignored
        return Path(xdg) / "pushslider_cg"
    try:
        return Path.home() / ".cache" / "pushslider_cg"
    except RuntimeError:  # no home directory (some service accounts)
        return Path(tempfile.gettempdir()) / f"pushslider_cg-{os.getuid() if hasattr(os, 'getuid') else 'user'}"


def model_hash(gen_dir: Path | None = None) -> str:
    return manifest(gen_dir)["model_sha256"]


def build_dir(gen_dir: Path | None = None) -> Path:
    """The build folder of this model: <cache root>/<model sha256[:16]>/ (the C controller
    builds go below it too, see controller_codegen.default_dir)."""
    return cache_root() / model_hash(gen_dir)[:16]


def manifest(gen_dir: Path | None = None) -> dict:
    path = (gen_dir or generated_dir()) / "manifest.json"
    if not path.is_file():
        raise NativeBuildError(
            f"{path} not found: the generated model sources are missing (in a checkout run "
            f"`python build_codegen.py`; or set {ENV_GENERATED} to a folder holding them)")
    try:
        return json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise NativeBuildError(f"{path}: cannot be read ({e})") from None


def library_path(bdir: Path | None = None) -> Path:
    return (bdir or build_dir()) / f"lib{LIB_NAME}.so"


def _stamp_path(lib: Path) -> Path:
    return lib.with_suffix(".sha256")


def _expected_stamp(gen_dir: Path) -> str:
    """What the stamp of a current library says: the model hash and the sha256 of the exact
    source bytes and flags it was compiled from (a hand-edited source rebuilds too)."""
    src = hashlib.sha256((gen_dir / f"{LIB_NAME}.c").read_bytes())
    src.update(" ".join(CFLAGS).encode())
    return f"{model_hash(gen_dir)} {src.hexdigest()}"


def find_compiler() -> str:
    env_cc = os.environ.get("CC")
    cc = shutil.which(env_cc) if env_cc else (shutil.which("gcc") or shutil.which("cc") or shutil.which("clang"))
    if not cc:
        raise NativeBuildError(
            f"no C compiler found (tried {'$CC=' + env_cc if env_cc else 'gcc, cc, clang'}): install gcc to build the "
            f"model library from {generated_dir()}")
    return cc


def _make_folder(folder: Path) -> None:
    try:
        trusted_build.make_private_dirs(folder)  # 0700 whatever the umask
    except OSError as e:
        raise NativeBuildError(f"cannot create the build folder {folder} ({e.strerror}): set {ENV_BUILD} to a "
                               "writable folder") from None


@contextlib.contextmanager
def build_lock(folder: Path, name: str = ".lock"):
    """Hold an exclusive lock on folder/name (created with the folder) while building in it.

    Another process building the same folder waits here, then finds the work done.  On a
    system without fcntl (Windows) there is no lock: the atomic renames alone keep every
    library complete, only the work may be done twice."""
    _make_folder(folder)
    check_folder(folder)  # never build into (or wait on) a folder someone else could write
    try:
        fd = os.open(folder / name, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as e:
        raise NativeBuildError(f"cannot write into the build folder {folder} ({e.strerror}): set {ENV_BUILD} to "
                               "a writable folder") from None
    try:
        try:
            import fcntl
        except ImportError:  # pragma: no cover - not POSIX
            fcntl = None
        if fcntl is not None:
            fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock


def _atomic_write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _compile(gen_dir: Path, lib: Path) -> Path:
    src = gen_dir / f"{LIB_NAME}.c"
    if not src.is_file():
        raise NativeBuildError(f"{src} not found: in a checkout run `python build_codegen.py`")
    stamp = _expected_stamp(gen_dir)
    _make_folder(lib.parent)
    fd, tmp = tempfile.mkstemp(dir=lib.parent, prefix=f".{lib.name}.", suffix=".tmp")
    os.close(fd)
    cmd = [find_compiler(), *CFLAGS, str(src), "-o", tmp, "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        os.unlink(tmp)
        raise NativeBuildError(f"compiling {src} failed ({' '.join(cmd)}):\n{proc.stderr}")
    os.chmod(tmp, 0o755)
    stamp += f" {trusted_build.file_sha256(tmp)}"  # the library as built: other bytes are rebuilt
    os.replace(tmp, lib)  # atomic: a reader sees the old or the new library, never half of one
    _atomic_write(_stamp_path(lib), stamp + "\n")  # after the library: a current stamp implies a complete library
    return lib


def compile_library(gen_dir: Path | None = None, bdir: Path | None = None) -> Path:
    """Compile <generated>/pscg_model.c into <build dir>/libpscg_model.so (always; under the
    folder's lock, atomic replace)."""
    gen_dir = gen_dir or generated_dir()
    lib = library_path(bdir or build_dir(gen_dir))
    with build_lock(lib.parent):
        return _compile(gen_dir, lib)


def library_is_current(gen_dir: Path | None = None, bdir: Path | None = None) -> bool:
    gen_dir = gen_dir or generated_dir()
    lib = library_path(bdir or build_dir(gen_dir))
    stamp = _stamp_path(lib)
    if not lib.is_file() or not stamp.is_file():
        return False
    words = stamp.read_text().split()  # model hash, source hash, library sha256
    return words[:2] == _expected_stamp(gen_dir).split() and len(words) == 3 and \
        words[2] == trusted_build.file_sha256(lib)


def check_folder(path: Path) -> None:
    """UnsafeBuildFolder unless path (a build folder or library) and every folder from the cache
    root down to it are yours and writable by you only (trusted_build.check_chain)."""
    trusted_build.check_chain(path, cache_root())


def check_cache() -> None:
    """check_folder on this model's library (as far as it exists): a command calls it before
    its work starts, so an unsafe cache is one line and exit 2 up front."""
    try:
        target = library_path()
    except NativeBuildError:  # no generated sources: that error comes when they are needed
        target = cache_root()
    check_folder(target)


def ensure_library(gen_dir: Path | None = None, bdir: Path | None = None) -> Path:
    """Path of a library built from the current generated sources (compiling if needed;
    another process building it at the same time is waited for, not raced)."""
    gen_dir = gen_dir or generated_dir()
    lib = library_path(bdir or build_dir(gen_dir))
    check_folder(lib)  # before reading anything from the folder
    if library_is_current(gen_dir, lib.parent):
        return lib
    with build_lock(lib.parent):
        if not library_is_current(gen_dir, lib.parent):  # another process may have built it meanwhile
            _compile(gen_dir, lib)
    check_folder(lib)
    return lib


class Buffered:
    """A Function bound to preallocated, dense, column-major numpy buffers.

    Write inputs into ``args[i]`` (in place, e.g. ``args[0][:] = x``), call, then
    read ``res[i]``; ``arg_mat``/``res_mat`` are matrix-shaped views of the same memory.
    """

    def __init__(self, f: ca.Function, res: list[np.ndarray] | None = None):
        """``res`` optionally supplies the output arrays (1-D contiguous, e.g. slices of one
        caller-owned buffer)."""
        self.function = f
        self.args = [np.zeros(f.nnz_in(i)) for i in range(f.n_in())]
        self.res = res if res is not None else [np.zeros(f.nnz_out(i)) for i in range(f.n_out())]
        for i, r in enumerate(self.res):
            if r.shape != (f.nnz_out(i),) or not r.flags.c_contiguous:
                raise ValueError(f"{f.name()}: output {i} needs a contiguous array of {f.nnz_out(i)}")
        for i in range(f.n_in()):
            if f.nnz_in(i) != f.numel_in(i):
                raise NativeBuildError(f"{f.name()}: input {i} is not dense")
        self.arg_mat = [a.reshape(f.size_in(i), order="F") for i, a in enumerate(self.args)]
        self.res_mat = [r.reshape(f.size_out(i), order="F") for i, r in enumerate(self.res)]
        self._buffer, self._eval = f.buffer()
        for i, a in enumerate(self.args):
            self._buffer.set_arg(i, memoryview(a))
        for i, r in enumerate(self.res):
            self._buffer.set_res(i, memoryview(r))

    def __call__(self):
        self._eval()
        if self._buffer.ret() != 0:
            raise RuntimeError(f"{self.function.name()} returned {self._buffer.ret()}")
        return self.res_mat


class NativeModel:
    """The compiled model: ``fn[name]`` is a casadi Function backed by the shared library."""

    def __init__(self, lib: Path | None = None):
        self.library = Path(lib) if lib else ensure_library()
        self.manifest = manifest()
        check_folder(self.library)  # (again for a library passed in): nothing is loaded from an unsafe folder
        try:
            self.fn = {name: ca.external(name, str(self.library)) for name in self.manifest["functions"]}
        except RuntimeError as e:
            raise NativeBuildError(f"loading {self.library} failed: {e}") from None

    def buffered(self, name: str) -> Buffered:
        return Buffered(self.fn[name])

    def linearize_horizon(self, n: int) -> ca.Function:
        """Linearisation over n steps: the compiled batch when it exists, else a serial map
        of the compiled per-step function (still C, no Python loop)."""
        name = f"pscg_linearize_n{n}"
        if name in self.fn:
            return self.fn[name]
        return self.fn["pscg_linearize"].map(name, "serial", n, [2, 3], [])

    def push_error_horizon(self, n: int) -> ca.Function:
        """The model's error per push and its Jacobians over n steps (``model.push_error``): the
        compiled batch when it exists, else a serial map of the per-step function."""
        name = f"pscg_push_error_n{n}"
        if name in self.fn:
            return self.fn[name]
        return self.fn["pscg_push_error"].map(name, "serial", n, [2], [])


@lru_cache(maxsize=1)
def load() -> NativeModel:
    """The process-wide compiled model (built on first use if needed)."""
    return NativeModel()
