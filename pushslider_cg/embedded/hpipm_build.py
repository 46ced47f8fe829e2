"""Building the vendored BLASFEO + HPIPM into one shared library, once per user and CPU target.

The sources are third-party code, vendored unchanged: ``third_party/blasfeo`` and
``third_party/hpipm`` in a checkout, ``pushslider_cg/_third_party/`` in an installed wheel
(setup.py copies them there).  ``ensure()`` compiles them with the C compiler alone (no make,
no cmake: the file lists and defines below are read off upstream's Makefiles) into

    <cache root>/hpipm-<target>-<sha256 of sources, flags and target [:16]>/libpscg_hpipm.so

where the cache root is ``native.cache_root()`` ($PUSHSLIDER_CG_BUILD, else
$XDG_CACHE_HOME/pushslider_cg).  The folder sits beside the model folders, not inside one:
the library does not depend on the model, so a model change does not rebuild it.

Targets: ``haswell`` (BLASFEO X64_INTEL_HASWELL, HPIPM AVX: the AVX2 + FMA assembly kernels)
when the CPU has avx2 and fma, else ``generic`` (BLASFEO GENERIC, HPIPM GENERIC: plain C).
``target=`` or $PUSHSLIDER_CG_HPIPM_TARGET forces one; "haswell" is refused on a CPU without
those instructions (the library would die of SIGILL on first use).

Only double precision is built (HPIPM's OCP QP, dense QP, condensing and partial condensing;
BLASFEO's panel-major high-performance routines), with upstream's flags and defines except
two switches turned off: BLASFEO's BLAS_API (a second, column-major dgemm_/dpotrf_ ...
symbol set HPIPM never calls, whose names are those of every other BLAS) and BLASFEO_REF_API
(the reference twins, equally unused).  The library is linked
with ``--no-undefined`` (a missing source is a build error, not a load error) and
``-Bsymbolic`` (its calls stay inside it, whatever other BLASFEO the process has loaded).

The build follows the project's other compiled libraries (``native``, ``controller_codegen``):
trusted folders only (``trusted_build``: 0700 folders, ownership and mode checked from the
cache root down, the library's sha256 in the stamp and compared before use), one process
builds while others wait on a lock, objects are compiled in parallel into a private temporary
folder that is renamed into place when complete, and a current library is never rebuilt.
"""
from __future__ import annotations

import hashlib
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from pathlib import Path

from ..dynamics import native, trusted_build

LIBRARY = "libpscg_hpipm.so"
STAMP = "build.json"
ENV_TARGET = "PUSHSLIDER_CG_HPIPM_TARGET"
TARGETS = ("haswell", "generic")
RECIPE = 1  # bump when the recipe below changes in a way the hashed inputs do not show
_PACKAGE = Path(__file__).resolve().parents[1]  # pushslider_cg/
PACKAGED_SOURCES = _PACKAGE / "_third_party"  # wheel / non-editable install (setup.py copies them here)
CHECKOUT_SOURCES = _PACKAGE.parent / "third_party"  # a source checkout

# ---------------------------------------------------------------------------------- file lists
# BLASFEO (commit 6041d4f, see third_party/README.md), Makefile with LA=HIGH_PERFORMANCE
# MF=PANELMAJ DP_ROUTINES=1 SP_ROUTINES=0 (upstream's switch for a double-precision-only build).
_BLASFEO_COMMON = (
    "auxiliary/blasfeo_processor_features.c", "auxiliary/blasfeo_stdlib.c", "auxiliary/memory.c",
    "auxiliary/d_aux_common.c",  # AUX_COMMON_OBJS, AUX_COMMON_DP_OBJS
    "auxiliary/v_aux_ext_dep_lib.c", "auxiliary/i_aux_ext_dep_lib.c", "auxiliary/timing.c",
    "auxiliary/d_aux_ext_dep_common.c", "auxiliary/d_aux_ext_dep.c",  # AUX_EXT_DEP(_DP)_OBJS (EXT_DEP=1)
    "auxiliary/d_aux_lib4.c",  # AUX_HP_PM_DP_OBJS
    "blasfeo_hp_pm/d_blas1_lib4.c", "blasfeo_hp_pm/d_blas2_lib4.c", "blasfeo_hp_pm/d_blas2_diag_lib.c",
    "blasfeo_hp_pm/d_blas3_lib4.c", "blasfeo_hp_pm/d_blas3_diag_lib4.c", "blasfeo_hp_pm/d_lapack_lib4.c",
)
_BLASFEO_KERNELS = {  # KERNEL_DP_OBJS + KERNEL_ALIGN_OBJS of the target
    "haswell": (
        "kernel/avx2/kernel_dgemm_12x4_lib4.S", "kernel/avx2/kernel_dgemm_8x8_lib4.S",
        "kernel/avx2/kernel_dgemm_8x4_lib4.S", "kernel/avx2/kernel_dgemm_4x4_lib4.S",
        "kernel/avx2/kernel_dgemv_8_lib4.S", "kernel/avx2/kernel_dgemv_4_lib4.S",
        "kernel/avx2/kernel_dsymv_6_lib4.S", "kernel/avx2/kernel_dger_lib4.S",
        "kernel/avx2/kernel_dgetrf_pivot_lib4.c", "kernel/avx2/kernel_dgebp_lib4.S",
        "kernel/avx2/kernel_dgelqf_4_lib4.S", "kernel/avx2/kernel_dgetr_lib4.c",
        "kernel/avx/kernel_dgeqrf_4_lib4.c", "kernel/avx/kernel_dgemm_diag_lib4.c",
        "kernel/avx/kernel_dgecp_lib4.c", "kernel/avx/kernel_dpack_lib4.S", "kernel/avx/kernel_dgetr_lib.S",
        "kernel/avx/kernel_d_aux_lib.S",
        "kernel/generic/kernel_dgemv_4_lib4.c", "kernel/generic/kernel_dsymv_4_lib4.c",
        "kernel/generic/kernel_dpack_buffer_lib4.c", "kernel/generic/kernel_dger_lib4.c",
        "kernel/generic/kernel_ddot_lib.c", "kernel/generic/kernel_daxpy_lib.c",
        "kernel/sse3/kernel_align_x64.S",
    ),
    "generic": (
        "kernel/generic/kernel_dgemm_4x4_lib4.c", "kernel/generic/kernel_dgemm_diag_lib4.c",
        "kernel/generic/kernel_dgemv_4_lib4.c", "kernel/generic/kernel_dsymv_4_lib4.c",
        "kernel/generic/kernel_dgecp_lib4.c", "kernel/generic/kernel_dgetr_lib4.c",
        "kernel/generic/kernel_dgetrf_pivot_lib4.c", "kernel/generic/kernel_dgeqrf_4_lib4.c",
        "kernel/generic/kernel_dpack_lib4.c", "kernel/generic/kernel_dpack_buffer_lib4.c",
        "kernel/generic/kernel_dger_lib4.c", "kernel/generic/kernel_ddot_lib.c",
        "kernel/generic/kernel_daxpy_lib.c", "kernel/generic/kernel_dgetr_lib.c",
        "kernel/generic/kernel_d_aux_lib.c", "kernel/generic/kernel_align_generic.c",
    ),
}
# HPIPM 0.1.4, Makefile: the double-precision OCP QP, dense QP and (partial) condensing objects.
_HPIPM_COMMON = (
    "auxiliary/aux_mem.c", "auxiliary/aux_string.c", "auxiliary/timing.c",
    "ipm_core/d_core_qp_ipm.c",
    "cond/d_cond_aux.c", "cond/d_cond.c", "cond/d_part_cond.c",
    "dense_qp/d_dense_qp_dim.c", "dense_qp/d_dense_qp.c", "dense_qp/d_dense_qp_sol.c",
    "dense_qp/d_dense_qp_res.c", "dense_qp/d_dense_qp_kkt.c", "dense_qp/d_dense_qp_ipm.c",
    "dense_qp/d_dense_qp_utils.c", "dense_qp/d_dense_qp_seed.c",
    "ocp_qp/d_ocp_qp_dim.c", "ocp_qp/d_ocp_qp.c", "ocp_qp/d_ocp_qp_sol.c", "ocp_qp/d_ocp_qp_res.c",
    "ocp_qp/d_ocp_qp_kkt.c", "ocp_qp/d_ocp_qp_ipm.c", "ocp_qp/d_ocp_qp_utils.c", "ocp_qp/d_ocp_qp_red.c",
    "ocp_qp/d_ocp_qp_seed.c",
)
_HPIPM_CORE_AUX = {"haswell": "ipm_core/d_core_qp_ipm_aux_avx.c", "generic": "ipm_core/d_core_qp_ipm_aux.c"}

# ---------------------------------------------------------------------------------- flags
# Upstream's Makefile.rule values (BLASFEO: CFLAGS / ASFLAGS; HPIPM: CFLAGS), -O2 as upstream.
_BLASFEO_TARGET = {"haswell": "X64_INTEL_HASWELL", "generic": "GENERIC"}
_BLASFEO_ISA = {"haswell": ["-m64", "-mavx2", "-mfma"], "generic": []}
_BLASFEO_NEEDS = {"haswell": ["AVX2", "FMA"], "generic": []}  # TARGET_NEED_FEATURE_* of blasfeo_target.h
_HPIPM_TARGET = {"haswell": ["-m64", "-mavx", "-DTARGET_AVX"], "generic": ["-DTARGET_GENERIC"]}
_BLASFEO_DEFS = ["-DLA_HIGH_PERFORMANCE", "-DMF_PANELMAJ", "-DDP_ROUTINES", "-DK_MAX_STACK=300", "-DUSE_C99_MATH",
                 "-DEXT_DEP", "-DEXT_DEP_MALLOC", "-DEXTERNAL_BLAS_NONE"]
_ASM_DEFS = ["-DLA_HIGH_PERFORMANCE", "-DMF_PANELMAJ", "-DMACRO_LEVEL=1"]
_HPIPM_DEFS = ["-DUSE_C99_MATH", "-DEXT_DEP"]
_OPT = ["-O2", "-fPIC"]
# Ours, not upstream's: --no-undefined turns a missing source into a build error (not a load
# error), -Bsymbolic binds the library's calls to its own BLASFEO / HPIPM even when another
# copy (another version: CasADi's, acados') is already loaded in the process.
_LINK = {"Linux": ["-shared", "-Wl,--no-undefined", "-Wl,-Bsymbolic"], "Darwin": ["-shared", "-Wl,-undefined,error"]}


class HPIPMBuildError(RuntimeError):
    """The vendored BLASFEO / HPIPM sources could not be found or compiled."""


# ---------------------------------------------------------------------------------- where, what
def sources_dir() -> Path:
    """The folder holding blasfeo/ and hpipm/: the installed package data, else the checkout's
    third_party/ (HPIPMBuildError when neither has them)."""
    for d in (PACKAGED_SOURCES, CHECKOUT_SOURCES):
        if (d / "blasfeo" / "LICENSE.txt").is_file() and (d / "hpipm" / "LICENSE.txt").is_file():
            return d
    raise HPIPMBuildError(f"the vendored BLASFEO / HPIPM sources are missing: neither {PACKAGED_SOURCES} nor "
                          f"{CHECKOUT_SOURCES} holds blasfeo/ and hpipm/ (reinstall the package)")


def _os_define() -> str:
    system = platform.system()
    if system == "Linux":
        return "OS_LINUX"
    if system == "Darwin":
        return "OS_MAC"
    raise HPIPMBuildError(f"building HPIPM on {system} is not supported (Linux and macOS are)")


@lru_cache(maxsize=1)
def cpu_has_avx2_fma() -> bool:
    """True on an x86-64 CPU with avx2 and fma: /proc/cpuinfo's flags, else (no procfs, e.g.
    macOS) what the compiler's -march=native enables.  Asked once per process."""
    if platform.machine().lower() not in ("x86_64", "amd64"):
        return False
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        text = None
    if text is not None:
        for line in text.splitlines():
            if line.startswith("flags"):
                flags = set(line.split(":", 1)[1].split())
                return {"avx2", "fma"} <= flags
        return False
    try:
        proc = subprocess.run([find_compiler(), "-march=native", "-dM", "-E", "-x", "c", os.devnull],
                              capture_output=True, text=True)
    except OSError:
        return False
    return proc.returncode == 0 and "__AVX2__" in proc.stdout and "__FMA__" in proc.stdout


def resolve_target(target: str | None = None) -> str:
    """target, else $PUSHSLIDER_CG_HPIPM_TARGET, else the CPU's: "haswell" or "generic"."""
    want = (target or os.environ.get(ENV_TARGET) or "auto").strip().lower()
    if want == "auto":
        return "haswell" if cpu_has_avx2_fma() else "generic"
    if want not in TARGETS:
        raise HPIPMBuildError(f"HPIPM target {want!r} is unknown: use one of {', '.join(TARGETS)} or auto "
                              f"(argument target= or ${ENV_TARGET})")
    if want == "haswell" and not cpu_has_avx2_fma():
        raise HPIPMBuildError("HPIPM target 'haswell' needs a CPU with avx2 and fma, which this one lacks: use "
                              f"'generic' (or unset ${ENV_TARGET})")
    return want


def find_compiler() -> str:
    env_cc = os.environ.get("CC")
    cc = shutil.which(env_cc) if env_cc else (shutil.which("gcc") or shutil.which("cc"))
    if not cc:
        raise HPIPMBuildError(f"no C compiler found (tried {'$CC=' + env_cc if env_cc else 'gcc, cc'}): install "
                              "gcc to build HPIPM from its vendored sources")
    return cc


def target_header(target: str) -> str:
    """blasfeo_target.h as BLASFEO's Makefile writes it for this configuration (upstream
    generates it at build time; it is written into the build folder, never into the sources)."""
    names = [f"TARGET_{_BLASFEO_TARGET[target]}", *(f"TARGET_NEED_FEATURE_{f}" for f in _BLASFEO_NEEDS[target]),
             "LA_HIGH_PERFORMANCE", "MF_PANELMAJ", "EXT_DEP", "EXT_DEP_MALLOC", _os_define()]
    return "".join(f"#ifndef {n}\n#define {n}\n#endif\n" for n in names)


def _jobs(target: str, src: Path, inc: Path) -> list[tuple[Path, list[str]]]:
    """(source, flags) of every object, in link order."""
    bf, hp = src / "blasfeo", src / "hpipm"
    osdef = f"-D{_os_define()}"
    c_bf = [*_OPT, f"-I{inc}", f"-I{bf / 'include'}", *_BLASFEO_DEFS, osdef, *_BLASFEO_ISA[target],
            f"-DTARGET_{_BLASFEO_TARGET[target]}"]
    s_bf = [*_ASM_DEFS, osdef]  # make's implicit .S rule: $(CC) $(ASFLAGS) -c (no CFLAGS)
    c_hp = [*_OPT, f"-I{inc}", f"-I{bf / 'include'}", f"-I{hp / 'include'}", *_HPIPM_DEFS, *_HPIPM_TARGET[target]]
    jobs = [(bf / f, s_bf if f.endswith(".S") else c_bf) for f in _BLASFEO_COMMON + _BLASFEO_KERNELS[target]]
    jobs += [(hp / f, c_hp) for f in _HPIPM_COMMON + (_HPIPM_CORE_AUX[target],)]
    return jobs


def source_files(target: str) -> list[str]:
    """The compiled sources of a target, relative to sources_dir() (the vendoring lists them)."""
    return [f"blasfeo/{f}" for f in _BLASFEO_COMMON + _BLASFEO_KERNELS[target]] + \
        [f"hpipm/{f}" for f in _HPIPM_COMMON + (_HPIPM_CORE_AUX[target],)]


def build_key(target: str, src: Path | None = None) -> str:
    """sha256 of everything the library is made from: every vendored file (the compiled ones,
    the templates and headers they include), the flags with the folders stripped, the target
    header and the recipe version."""
    src = src or sources_dir()
    h = hashlib.sha256(f"pscg-hpipm recipe {RECIPE} {target}\n".encode())
    h.update(target_header(target).encode())
    for path, flags in _jobs(target, Path("<src>"), Path("<inc>")):
        h.update(f"{path} {' '.join(flags)}\n".encode())
    h.update(" ".join(_LINK[platform.system()]).encode())
    for sub in ("blasfeo", "hpipm"):
        for p in sorted((src / sub).rglob("*")):
            if p.is_file():
                h.update(f"{p.relative_to(src).as_posix()} {p.stat().st_size}\n".encode())
                h.update(p.read_bytes())
    return h.hexdigest()


def build_folder(target: str, key: str) -> Path:
    return native.cache_root() / f"hpipm-{target}-{key[:16]}"


# ---------------------------------------------------------------------------------- build
def _read_stamp(folder: Path) -> dict | None:
    try:
        return json.loads((folder / STAMP).read_text())
    except (OSError, ValueError):
        return None


def _is_current(folder: Path, key: str) -> bool:
    stamp = _read_stamp(folder)
    lib = folder / LIBRARY
    return bool(stamp) and stamp.get("key") == key and lib.is_file() and \
        stamp.get("library_sha256") == trusted_build.file_sha256(lib)


def _compile(cc: str, source: Path, flags: list[str], obj: Path, target: str) -> Path:
    cmd = [cc, *flags, "-c", str(source), "-o", str(obj)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=source.parent)
    except OSError as e:
        raise HPIPMBuildError(f"running the C compiler {cc} failed ({e.strerror})") from None
    if proc.returncode != 0:
        raise HPIPMBuildError(f"compiling {source.name} of HPIPM/BLASFEO ({target}) failed:\n{' '.join(cmd)}\n"
                              f"{proc.stderr}")
    return obj


def _build(folder: Path, target: str, key: str, src: Path, cc: str) -> float:
    """Compile into a private temporary folder beside folder and rename it into place."""
    t0 = time.perf_counter()
    root = folder.parent
    tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}-", dir=root))  # 0700
    try:
        inc = tmp / "include"
        objdir = tmp / "obj"
        trusted_build.make_private_dirs(inc)
        trusted_build.make_private_dirs(objdir)
        (inc / "blasfeo_target.h").write_text(target_header(target))
        jobs = _jobs(target, src, inc)
        # objects are named after their path: several folders hold files of the same name
        objs = [objdir / (str(p.relative_to(src)).replace(os.sep, "__") + ".o") for p, _ in jobs]
        with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as ex:
            futures = [ex.submit(_compile, cc, path, flags, obj, target) for (path, flags), obj in zip(jobs, objs)]
            try:
                for fut in futures:
                    fut.result()
            except BaseException:
                for fut in futures:  # the first failure is the answer: the queued compiles are dropped
                    fut.cancel()
                raise
        lib = tmp / LIBRARY
        cmd = [cc, *_LINK[platform.system()], *map(str, objs), "-o", str(lib), "-lm"]
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp)
        if proc.returncode != 0:
            raise HPIPMBuildError(f"linking {LIBRARY} ({target}) with {cc} failed:\n{proc.stderr}")
        os.chmod(lib, 0o755)
        shutil.rmtree(objdir)
        seconds = time.perf_counter() - t0
        stamp = {"key": key, "target": target, "compiler": cc, "build_seconds": round(seconds, 3),
                 "library_sha256": trusted_build.file_sha256(lib)}  # the library as built: other bytes rebuild
        (tmp / STAMP).write_text(json.dumps(stamp, indent=1, sort_keys=True) + "\n")
        if folder.exists():  # a stale or damaged build of the same key (the lock is ours)
            shutil.rmtree(folder)
        os.replace(tmp, folder)  # atomic: a reader sees no folder or a complete one
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return seconds


def ensure(target: str | None = None, verbose: bool = False) -> dict:
    """The compiled library for target (resolve_target), built on first use.

    Returns {"folder", "library", "include" (the folders to compile against it: the generated
    blasfeo_target.h, BLASFEO's and HPIPM's headers), "target", "built" (whether this call
    compiled), "build_seconds" (this call's build time, 0.0 when the library was current),
    "library_sha256"}.  UnsafeBuildFolder when the cache is not yours alone; HPIPMBuildError when
    the sources or the compiler are missing or a file does not compile."""
    target = resolve_target(target)
    src = sources_dir()
    key = build_key(target, src)
    folder = build_folder(target, key)
    lib = folder / LIBRARY
    native.check_folder(lib)  # before reading anything from the folder
    built, seconds = False, 0.0
    if not _is_current(folder, key):
        cc = find_compiler()
        with native.build_lock(folder.parent, f".{folder.name}.lock"):  # another process building it: waited for
            if not _is_current(folder, key):
                if verbose:
                    print(f"building HPIPM + BLASFEO ({target}) into {folder} ...", file=sys.stderr, flush=True)
                seconds, built = _build(folder, target, key, src, cc), True
                if verbose:
                    print(f"built {lib} in {seconds:.1f} s", file=sys.stderr, flush=True)
    native.check_folder(lib)
    return {"folder": folder, "library": lib, "target": target, "built": built, "build_seconds": seconds,
            "include": [folder / "include", src / "blasfeo" / "include", src / "hpipm" / "include"],
            "library_sha256": _read_stamp(folder)["library_sha256"]}


__all__ = ["ensure", "resolve_target", "cpu_has_avx2_fma", "sources_dir", "source_files", "build_key",
           "build_folder", "target_header", "HPIPMBuildError", "LIBRARY", "ENV_TARGET", "TARGETS"]
