"""Loading the compiled model functions (and compiling them once when needed).

The runtime imports only this module, never the generator: ``generated/`` holds
committed C sources, and this module compiles them into a shared library in the
build folder (git-ignored) when the library is missing or out of date, then
loads each function with ``casadi.external``.  Calls go through
``casadi.FunctionBuffer`` on preallocated numpy arrays (about 0.1 us of overhead
instead of ~25 us for a call with numpy arguments).
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from functools import lru_cache
from pathlib import Path

import casadi as ca
import numpy as np

LIB_NAME = "pscg_model"
_REPO = Path(__file__).resolve().parent.parent


class NativeBuildError(RuntimeError):
    """The generated C could not be found, compiled or loaded."""


def generated_dir() -> Path:
    return Path(os.environ.get("PUSHSLIDER_CG_GENERATED", _REPO / "generated"))


def build_dir() -> Path:
    return Path(os.environ.get("PUSHSLIDER_CG_BUILD", _REPO / "build"))


def manifest(gen_dir: Path | None = None) -> dict:
    path = (gen_dir or generated_dir()) / "manifest.json"
    if not path.exists():
        raise NativeBuildError(
            f"{path} not found: the generated model sources are missing "
            "(run `python build_codegen.py` in the repository, or set PUSHSLIDER_CG_GENERATED)")
    return json.loads(path.read_text())


def library_path(bdir: Path | None = None) -> Path:
    return (bdir or build_dir()) / f"lib{LIB_NAME}.so"


def _stamp_path(lib: Path) -> Path:
    return lib.with_suffix(".sha256")


def find_compiler() -> str:
    env_cc = os.environ.get("CC")
    cc = shutil.which(env_cc) if env_cc else (shutil.which("gcc") or shutil.which("cc") or shutil.which("clang"))
    if not cc:
        raise NativeBuildError(
            f"no C compiler found (tried {'$CC=' + env_cc if env_cc else 'gcc, cc, clang'}): install gcc to build the "
            f"model library from {generated_dir()}")
    return cc


def compile_library(gen_dir: Path | None = None, bdir: Path | None = None) -> Path:
    """Compile generated/pscg_model.c into build/libpscg_model.so (atomic replace)."""
    gen_dir, lib = gen_dir or generated_dir(), library_path(bdir)
    src = gen_dir / f"{LIB_NAME}.c"
    if not src.exists():
        raise NativeBuildError(f"{src} not found: run `python build_codegen.py`")
    lib.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=lib.parent, suffix=".so.tmp")
    os.close(fd)
    cmd = [find_compiler(), "-O2", "-fPIC", "-shared", "-std=c99", "-Wall", "-Wextra", "-Werror",
           str(src), "-o", tmp, "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        os.unlink(tmp)
        raise NativeBuildError(f"compiling {src} failed ({' '.join(cmd)}):\n{proc.stderr}")
    os.replace(tmp, lib)
    _stamp_path(lib).write_text(manifest(gen_dir)["model_sha256"] + "\n")
    return lib


def library_is_current(gen_dir: Path | None = None, bdir: Path | None = None) -> bool:
    gen_dir, lib = gen_dir or generated_dir(), library_path(bdir)
    stamp = _stamp_path(lib)
    if not lib.exists() or not stamp.exists():
        return False
    if stamp.read_text().strip() != manifest(gen_dir)["model_sha256"]:
        return False
    return lib.stat().st_mtime >= (gen_dir / f"{LIB_NAME}.c").stat().st_mtime


def ensure_library() -> Path:
    """Path of a library built from the current generated sources (compiling if needed)."""
    if not library_is_current():
        compile_library()
    return library_path()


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


@lru_cache(maxsize=1)
def load() -> NativeModel:
    """The process-wide compiled model (built on first use if needed)."""
    return NativeModel()
