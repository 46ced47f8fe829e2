"""Packaging and the native build: what a wheel carries, how an installed package finds its
C sources and where it compiles them, builds that race or go stale, the environment
overrides, and a user's own C program compiled with the documented lines.

The wheel is built from a copy of the sources (decoy build products and a stale build
tree planted in it), so nothing is written into the shared checkout.  The installed
layout is the wheel unzipped onto PYTHONPATH in a subprocess: the same files an install
puts in site-packages, without downloading the dependencies again.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import line_nominal
from pushslider_cg.dynamics import native

REPO = Path(__file__).resolve().parent.parent
GEN = REPO / "generated"
CSRC = REPO / "pushslider_cg" / "embedded" / "csrc"
DOC = REPO / "docs" / "embedding.md"
TOP_FILES = ("pyproject.toml", "setup.py", "MANIFEST.in", "README.md", "LICENSE")
BUILD_PRODUCTS = (".so", ".o", ".a", ".pyc", ".tmp", ".lock", ".sha256", ".stamp")
PEDANTIC = ["-std=c99", "-pedantic-errors", "-Wall", "-Wextra", "-Werror"]

needs_gcc = pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None,
                               reason="a C compiler is needed")


def _clean_env(**extra) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("PUSHSLIDER_CG_")}
    env.pop("XDG_CACHE_HOME", None)
    env.update({k: str(v) for k, v in extra.items()})
    return env


def _setuptools_can_build() -> bool:
    """This environment's setuptools builds the wheel offline (pyproject needs >= 77)."""
    try:
        import setuptools
    except ImportError:
        return False
    return int(setuptools.__version__.split(".")[0]) >= 77


# --------------------------------------------------------------------------- the wheel
@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """(wheel path, {name: bytes}) built by `pip wheel --no-deps` from a planted copy."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    src.mkdir()
    for name in TOP_FILES:
        shutil.copy2(REPO / name, src / name)
    shutil.copytree(REPO / "pushslider_cg", src / "pushslider_cg",
                    ignore=shutil.ignore_patterns("__pycache__", "_generated"))
    shutil.copytree(GEN, src / "generated")
    shutil.copytree(REPO / "third_party", src / "third_party")
    # decoys: build products lying in the package folders must not reach the wheel
    (src / "pushslider_cg" / "libstray.so").write_bytes(b"\x7fELF")
    (src / "pushslider_cg" / "embedded" / "csrc" / "pscg_fom.o").write_bytes(b"\0")
    (src / "pushslider_cg" / "embedded" / "csrc" / "pscg_fom_harness").write_bytes(b"\0")
    (src / "pushslider_cg" / "__pycache__").mkdir()
    (src / "pushslider_cg" / "__pycache__" / "run.cpython-311.pyc").write_bytes(b"\0")
    # a stale build tree of an earlier build (setuptools reuses build/lib)
    stale = src / "build" / "lib" / "pushslider_cg"
    (stale / "_generated").mkdir(parents=True)
    (stale / "_generated" / "old_model.c").write_text("/* stale */\n")
    (stale / "removed_module.py").write_text("")
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "-v", "-w", str(tmp / "dist"), str(src)]
    if _setuptools_can_build():
        cmd.insert(5, "--no-build-isolation")  # offline and fast; else pip fetches setuptools
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    log = proc.stdout + proc.stderr  # -v: setuptools' own warnings are in it
    assert "running bdist_wheel" in log and "absent from" not in log  # no "csrc is absent from packages" warning
    print(f"\nwheel built in {time.perf_counter() - t0:.1f} s")
    whl, = (tmp / "dist").glob("pushslider_cg-*.whl")
    with zipfile.ZipFile(whl) as z:
        return whl, {n: z.read(n) for n in z.namelist() if not n.endswith("/")}


def test_wheel_carries_the_generated_sources_byte_for_byte(wheel):
    _, files = wheel
    gen_files = sorted(p.name for p in GEN.iterdir() if p.is_file())
    assert {"pscg_model.c", "pscg_model.h", "pscg.h", "manifest.json"} <= set(gen_files)
    packaged = sorted(n.split("/")[-1] for n in files if n.startswith("pushslider_cg/_generated/"))
    assert packaged == gen_files  # exactly generated/: no stale file of an earlier build
    for name in gen_files:
        assert files[f"pushslider_cg/_generated/{name}"] == (GEN / name).read_bytes(), name


def test_wheel_carries_the_c_controller_sources_and_every_module(wheel):
    _, files = wheel
    csrc = sorted(p.name for p in CSRC.iterdir() if p.suffix in (".c", ".h"))
    assert csrc and sorted(n.split("/")[-1] for n in files if n.startswith("pushslider_cg/embedded/csrc/")) == csrc
    modules = sorted(str(p.relative_to(REPO)) for p in (REPO / "pushslider_cg").rglob("*.py")
                     if "__pycache__" not in p.parts)
    assert [m for m in modules if m not in files] == []
    assert "pushslider_cg/removed_module.py" not in files  # the stale build tree did not leak


def test_wheel_has_no_build_products(wheel):
    _, files = wheel
    bad = [n for n in files if n.endswith(BUILD_PRODUCTS) or "__pycache__" in n or n.endswith("harness")
           or "/obj/" in n]
    assert bad == []
    assert {n.split("/")[0] for n in files} == {"pushslider_cg", "pushslider_cg-0.1.0.dist-info"}


def test_wheel_metadata_license_and_commands(wheel):
    _, files = wheel
    meta = files["pushslider_cg-0.1.0.dist-info/METADATA"].decode()
    assert "License-Expression: Apache-2.0" in meta
    assert files["pushslider_cg-0.1.0.dist-info/licenses/LICENSE"] == (REPO / "LICENSE").read_bytes()
    assert "Apache License\n                           Version 2.0, January 2004" in (REPO / "LICENSE").read_text()
    entry = files["pushslider_cg-0.1.0.dist-info/entry_points.txt"].decode()
    for script, target in (("pushslider-run", "pushslider_cg.run:main"), ("pushslider-build", "pushslider_cg.build:main")):
        assert f"{script} = {target}" in entry
        module, func = target.split(":")
        assert f"def {func}(" in files[module.replace(".", "/") + ".py"].decode()


# --------------------------------------------------------------------------- installed layout
def test_installed_package_reads_its_package_data_and_builds_in_the_user_cache(wheel, tmp_path, sx):
    whl, _ = wheel
    site = tmp_path / "site"
    with zipfile.ZipFile(whl) as z:
        z.extractall(site)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = (
        "import json, pushslider_cg, pushslider_cg.dynamics.native as n, pushslider_cg.embedded.controller_codegen as cc\n"
        "m = n.load()\n"
        "F, g = m.fn['pscg_dynamics']([0.01, 0.02, 0.3, 0.01], [0.05, 0.01], [0.0344, 0.3, 0.09])\n"
        "print(json.dumps({'pkg': pushslider_cg.__file__, 'gen': str(n.generated_dir()), 'lib': str(m.library),"
        " 'ctrl': str(cc.default_dir()), 'F': F.full().ravel(order='F').tolist()}))\n")
    env = _clean_env(PYTHONPATH=site, XDG_CACHE_HOME=tmp_path / "cache", HOME=tmp_path / "home",
                     PYTHONDONTWRITEBYTECODE=1)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=elsewhere, env=env,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    sha = json.loads((GEN / "manifest.json").read_text())["model_sha256"][:16]
    folder = tmp_path / "cache" / "pushslider_cg" / sha
    assert Path(out["pkg"]).is_relative_to(site)  # the unpacked wheel, not the checkout
    assert Path(out["gen"]) == site / "pushslider_cg" / "_generated"
    assert Path(out["lib"]) == folder / "libpscg_model.so" and Path(out["lib"]).is_file()
    assert Path(out["ctrl"]) == folder / "controller"
    assert not [p for p in site.rglob("*") if p.suffix in BUILD_PRODUCTS]  # nothing built into the package
    assert not list(elsewhere.iterdir())  # nor into the working folder
    F_ref = sx["pscg_dynamics"]([0.01, 0.02, 0.3, 0.01], [0.05, 0.01], [0.0344, 0.3, 0.09])[0]
    assert np.allclose(out["F"], np.array(F_ref).ravel(order="F"), rtol=0, atol=1e-12)
    # the build command finds the same library and builds nothing more
    proc = subprocess.run([sys.executable, "-m", "pushslider_cg.build", "--path", "model"], capture_output=True,
                          text=True, cwd=elsewhere, env=env, timeout=60)
    assert proc.returncode == 0 and proc.stdout.strip() == out["lib"], proc.stderr


# --------------------------------------------------------------------------- the build cache
_RACER = """
import contextlib, json, os, sys, time
from pushslider_cg.dynamics import native
compiled = []
_compile = native._compile
native._compile = lambda *a: (compiled.append(os.getpid()), _compile(*a))[1]
if sys.argv[2] == "nolock":
    native.build_lock = lambda *a, **k: contextlib.nullcontext()
barrier, me = sys.argv[1], sys.argv[3]  # start together: both imported, then both build
open(os.path.join(barrier, me), "w").close()
while len(os.listdir(barrier)) < 2:
    time.sleep(0.001)
lib = native.ensure_library()
m = native.NativeModel(lib)
F, g = m.fn["pscg_dynamics"]([0.01, 0.02, 0.3, 0.01], [0.05, 0.01], [0.0344, 0.3, 0.09])
print(json.dumps({"lib": str(lib), "ino": lib.stat().st_ino, "compiled": len(compiled),
                  "current": native.library_is_current(), "F": F.full().ravel().tolist()}))
"""


@needs_gcc
@pytest.mark.parametrize("locking", ["lock", "nolock"])
def test_two_processes_building_into_an_empty_cache_both_load_a_complete_library(tmp_path, locking):
    """Two processes start the build at the same instant.  With the lock one compiles and the
    other waits and loads its library; without it (a system with no fcntl) both compile, and
    the atomic rename still leaves each loading a complete library."""
    env = _clean_env(PUSHSLIDER_CG_BUILD=tmp_path / "cache")
    barrier = tmp_path / "barrier"
    barrier.mkdir()
    procs = [subprocess.Popen([sys.executable, "-c", _RACER, str(barrier), locking, name], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, env=env, cwd=tmp_path) for name in "ab"]
    outs = []
    for p in procs:
        stdout, stderr = p.communicate(timeout=120)
        assert p.returncode == 0, stderr
        outs.append(json.loads(stdout))
    a, b = outs
    assert a["lib"] == b["lib"] and a["current"] and b["current"]
    assert a["F"] == b["F"] and np.all(np.isfinite(a["F"]))
    if locking == "lock":
        assert a["compiled"] + b["compiled"] == 1  # the second waited and found the work done
        assert a["ino"] == b["ino"]  # one and the same file
    assert not [p.name for p in Path(a["lib"]).parent.iterdir() if p.name.endswith(".tmp")]  # no debris


@needs_gcc
def test_a_stale_stamp_or_a_changed_source_rebuilds(tmp_path, monkeypatch):
    gen = tmp_path / "gen"
    shutil.copytree(GEN, gen)
    monkeypatch.setenv(native.ENV_GENERATED, str(gen))
    monkeypatch.setenv(native.ENV_BUILD, str(tmp_path / "cache"))
    lib = native.ensure_library()
    first = lib.stat().st_ino
    assert native.ensure_library() == lib and lib.stat().st_ino == first  # current: not rebuilt
    native._stamp_path(lib).write_text("0" * 64 + "\n")  # a stale stamp
    assert not native.library_is_current()
    native.ensure_library()
    second = lib.stat().st_ino
    assert second != first and native.library_is_current()
    with (gen / "pscg_model.c").open("a") as f:  # the source changed under the same model hash
        f.write("/* edited */\n")
    assert not native.library_is_current()
    assert native.ensure_library() == lib and lib.stat().st_ino != second and native.library_is_current()
    # another model hash gets its own folder: both libraries coexist
    man = json.loads((gen / "manifest.json").read_text())
    man["model_sha256"] = "f" * 64
    (gen / "manifest.json").write_text(json.dumps(man))
    assert native.build_dir() == tmp_path / "cache" / ("f" * 16) and not native.library_is_current()
    assert native.ensure_library().parent.name == "f" * 16 and lib.is_file()


def test_environment_variables_choose_the_folders(tmp_path, monkeypatch):
    from pushslider_cg.embedded import controller_codegen

    for var in (native.ENV_BUILD, native.ENV_GENERATED, "XDG_CACHE_HOME"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    sha = json.loads((GEN / "manifest.json").read_text())["model_sha256"][:16]
    assert native.cache_root() == tmp_path / "home" / ".cache" / "pushslider_cg"
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/cache")  # not absolute: ignored (XDG spec)
    assert native.cache_root() == tmp_path / "home" / ".cache" / "pushslider_cg"
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert native.cache_root() == tmp_path / "xdg" / "pushslider_cg"
    monkeypatch.setenv(native.ENV_BUILD, str(tmp_path / "b"))  # wins over XDG
    assert native.build_dir() == tmp_path / "b" / sha
    assert native.library_path() == tmp_path / "b" / sha / "libpscg_model.so"
    assert controller_codegen.default_dir() == tmp_path / "b" / sha / "controller"
    # sources: the checkout's generated/ (nothing is copied into the source tree) ...
    assert native.generated_dir() == GEN and not (REPO / "pushslider_cg" / "_generated").exists()
    gen = tmp_path / "gen"
    shutil.copytree(GEN, gen)
    monkeypatch.setenv(native.ENV_GENERATED, str(gen))  # ... unless overridden
    assert native.generated_dir() == gen and native.manifest()["model_sha256"][:16] == sha
    monkeypatch.setenv(native.ENV_GENERATED, str(tmp_path / "nowhere"))
    with pytest.raises(native.NativeBuildError, match=r"nowhere/manifest.json not found.*PUSHSLIDER_CG_GENERATED"):
        native.manifest()
    monkeypatch.setenv(native.ENV_GENERATED, str(gen))
    monkeypatch.setenv(native.ENV_BUILD, "/proc/no-such-cache")  # not creatable, even for root
    with pytest.raises(native.NativeBuildError, match="PUSHSLIDER_CG_BUILD"):
        native.ensure_library()


# --------------------------------------------------------------------------- C: sizes, link lines
def test_header_work_sizes_are_at_least_one_and_match_the_manifest():
    header = (GEN / "pscg.h").read_text()
    macros = dict(re.findall(r"#define (PSCG_\w+_SZ_(?:ARG|RES|IW|W)) (\d+)", header))
    functions = json.loads((GEN / "manifest.json").read_text())["functions"]
    assert len(macros) == 4 * len(functions)
    for name, sig in functions.items():
        for key, size in sig["work"].items():
            assert int(macros[f"{name.upper()}_{key.upper()}"]) == max(size, 1), (name, key)
    assert any(sig["work"]["sz_w"] == 0 for sig in functions.values())  # the case the rule is for


def _doc_line(marker: str) -> str:
    """The one documented `cc ...` line of docs/embedding.md containing marker."""
    lines = [line.strip() for block in re.findall(r"```sh\n(.*?)```", DOC.read_text(), re.S)
             for line in block.splitlines() if line.strip().startswith("cc ") and marker in line]
    assert len(lines) == 1, lines
    return lines[0]


def _run_doc_line(line: str, cwd: Path, env_var: str, folder: Path, strict: bool) -> None:
    if strict:  # the same line, and the program is strict ISO C99
        line = line.replace("cc -std=c99", "cc " + " ".join(PEDANTIC), 1)
    proc = subprocess.run(["bash", "-c", line], cwd=cwd, capture_output=True, text=True,
                          env={**os.environ, env_var: str(folder)})
    assert proc.returncode == 0, f"{line}\n{proc.stderr}"


@needs_gcc
@pytest.mark.parametrize("strict", [False, True])
def test_documented_model_line_builds_a_program_outside_the_build_folder(tmp_path, strict):
    snippet = re.findall(r"```c\n(.*?)```", DOC.read_text(), re.S)[0]
    head, body = snippet.split("\n", 1)
    assert "double w[PSCG_LINEARIZE_SZ_W];" in body
    (tmp_path / "my_loop.c").write_text(head + "\n#include <stdio.h>\nint main(void) {\n" + body
                                        + 'printf("%.17g %.17g\\n", F[0], G[0]);\nreturn 0;\n}\n')
    _run_doc_line(_doc_line("pscg_model.c"), tmp_path, "G", native.generated_dir(), strict)
    F0, G0 = (float(v) for v in subprocess.run([str(tmp_path / "a.out")], capture_output=True, text=True,
                                               check=True).stdout.split())
    _, _, F, _, _, G = native.load().fn["pscg_linearize"]([0, 0, 0, 0], [0.05, 0], [0.0344338, 0.3, 0.09], 0.005)
    assert abs(F0 - float(F[0, 0])) <= 1e-12 and abs(G0 - float(G[0])) <= 1e-12


@pytest.fixture(scope="module")
def controller_folder():
    if shutil.which("gcc") is None:
        pytest.skip("gcc is needed")
    from pushslider_cg.embedded import controller_codegen

    return controller_codegen.ensure()


@pytest.mark.parametrize("strict", [False, True])
def test_documented_controller_line_links_a_program_outside_the_build_folder(controller_folder, tmp_path, sx,
                                                                             strict):
    """examples/embed_c/ctrl_demo.c linked with the documented line against libpscg_fom.so
    (which must export the model's pscg_hybrid too): its first input agrees with the Python
    FOMController, its plant with the symbolic model, and the closed loop meets the line
    task's success rule."""
    from pushslider_cg.mpc.fom import FOMController
    from pushslider_cg.dynamics.params import MPCSettings, SliderParams

    shutil.copy(REPO / "examples" / "embed_c" / "ctrl_demo.c", tmp_path / "my_ctrl.c")
    line = _doc_line("-lpscg_fom")
    assert "pscg_model.c" not in line
    _run_doc_line(line, tmp_path, "D", controller_folder, strict)
    proc = subprocess.run([str(tmp_path / "a.out"), "200"], capture_output=True, text=True, cwd="/", timeout=60)
    assert proc.returncode == 0, proc.stderr
    rows = {r.split()[0]: r.split()[1:] for r in proc.stdout.splitlines()}
    x0, u_c, family = np.array(rows["first"][:4], float), np.array(rows["first"][4:6], float), rows["first"][6]
    settings = MPCSettings()
    Xs, Us = line_nominal(0.0, settings.N, settings.h)
    py = FOMController(settings=settings).control(x0, Xs, Us)
    assert np.max(np.abs(u_c - py.u)) <= 1e-5 and family == py.family, (u_c, py.u, family, py.family)
    xdot, mode = sx["pscg_hybrid"](x0, u_c, SliderParams().vector())  # the controller's default slider
    assert np.allclose(np.array(rows["hybrid"][:4], float), np.array(xdot).ravel(), rtol=0, atol=1e-12)
    assert float(rows["hybrid"][4]) == float(mode)
    final = np.array(rows["final"][:4], float)
    assert abs(final[1]) < 1e-3 and abs(np.degrees(final[2])) < 1.0 and rows["final"][5] == "0", final
