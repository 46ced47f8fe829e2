"""Embedding the generated C: the example program, its builds, threads and valgrind.

The example in examples/embed_c/ is built exactly as a user would (its Makefile, or its
CMakeLists.txt) from a copy of the folder, run, and every number it prints is compared
with the Python runtime (the same generated C, loaded through casadi.external) to 1e-12.
"""
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from pushslider_cg.dynamics import native

REPO = Path(__file__).resolve().parent.parent
EXAMPLE = REPO / "examples" / "embed_c"
GEN = REPO / "generated"
STRICT = "-std=c99 -Wall -Wextra -Werror"

needs_gcc = pytest.mark.skipif(shutil.which("gcc") is None or shutil.which("make") is None,
                               reason="gcc and make are needed to build the C example")
needs_valgrind = pytest.mark.skipif(shutil.which("valgrind") is None,
                                    reason="valgrind not installed (CI installs it; apt-get install valgrind)")

# The C standard library / libm functions the generated code may call.
LIBM = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "log10",
        "pow", "sqrt", "fabs", "floor", "ceil", "fmod", "fmin", "fmax", "copysign", "erf", "hypot", "memcpy",
        "memset"}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """The example folder copied and built with its Makefile: (folder, make's output)."""
    if shutil.which("gcc") is None or shutil.which("make") is None:
        pytest.skip("gcc and make are needed to build the C example")
    d = tmp_path_factory.mktemp("embed") / "embed_c"
    shutil.copytree(EXAMPLE, d, ignore=shutil.ignore_patterns("embed_demo", "embed_threads", "*.o"))
    proc = subprocess.run(["make", "-C", str(d), f"GEN={GEN}", "CC=gcc"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return d, proc.stdout


def parse_demo(text: str) -> list:
    """[(function, case, {name: array}, {name: array})] from embed_demo's output."""
    blocks = []
    for line in text.splitlines():
        m = re.fullmatch(r"== (\w+) #(\d+)", line)
        if m:
            blocks.append((m.group(1), int(m.group(2)), {}, {}))
            continue
        kind, name, shape, *vals = line.split()
        r, c = (int(v) for v in shape.split("x"))
        arr = np.array([float(v) for v in vals]).reshape((r, c), order="F")
        blocks[-1][2 if kind == "in" else 3][name] = arr
    return blocks


@needs_gcc
def test_example_builds_strictly(built):
    d, make_out = built
    assert make_out.count(STRICT) == 2, make_out  # both programs, with the strict flags
    assert (d / "embed_demo").exists() and (d / "embed_threads").exists()


@needs_gcc
def test_example_output_matches_the_python_runtime_to_1e_12(built):
    d, _ = built
    proc = subprocess.run([str(d / "embed_demo")], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    blocks = parse_demo(proc.stdout)
    fns = native.load().fn
    seen = {}
    for name, case, ins, outs in blocks:
        f = fns[name]
        args = [ins[f.name_in(i)] for i in range(f.n_in())]
        ref = f.call(args)
        assert len(outs) == f.n_out()
        for i in range(f.n_out()):
            got, want = outs[f.name_out(i)], np.array(ref[i])
            assert got.shape == want.shape, (name, f.name_out(i))
            assert np.abs(got - want).max() <= 1e-12, (name, case, f.name_out(i), np.abs(got - want).max())
        seen[name] = seen.get(name, 0) + 1
    assert seen == {"pscg_dynamics": 4, "pscg_hybrid": 4, "pscg_linearize": 4, "pscg_linearize_n35": 1}
    # the four states are distinct, and the hybrid plant sees more than one mode
    modes = {float(o["mode"][0, 0]) for n, _, _, o in blocks if n == "pscg_hybrid"}
    assert len(modes) >= 2, modes


@needs_gcc
def test_concurrent_evaluations_in_threads_give_identical_results(built):
    d, _ = built
    proc = subprocess.run([str(d / "embed_threads"), "4", "50"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "OK: concurrent results are identical" in proc.stdout
    assert proc.stdout.count("0 mismatches, 0 errors") == 4


@needs_gcc
def test_generated_code_needs_only_libc_and_libm(tmp_path):
    obj = tmp_path / "m.o"
    # -O0: the calls the source makes (at -O2 gcc may merge sin and cos into glibc's sincos)
    subprocess.run(["gcc", "-std=c99", "-O0", "-c", str(GEN / "pscg_model.c"), "-o", str(obj)], check=True)
    undefined = subprocess.run(["nm", "-u", str(obj)], capture_output=True, text=True).stdout.split()
    undefined = {s for s in undefined if s != "U"}
    assert undefined <= LIBM, undefined - LIBM
    # the header pulls in nothing but the generated declarations
    includes = re.findall(r'#include\s+[<"]([^>"]+)[>"]', (GEN / "pscg.h").read_text() + (GEN / "pscg_model.h").read_text())
    assert includes == ["pscg_model.h"], includes


@pytest.mark.skipif(shutil.which("cmake") is None or shutil.which("gcc") is None, reason="cmake and gcc needed")
def test_cmake_build_gives_the_same_output(built, tmp_path):
    d, _ = built
    b = tmp_path / "cmake-build"
    cfg = subprocess.run(["cmake", "-S", str(d), "-B", str(b), f"-DPSCG_GENERATED={GEN}", "-DCMAKE_C_COMPILER=gcc"],
                         capture_output=True, text=True)
    assert cfg.returncode == 0, cfg.stdout + cfg.stderr
    bld = subprocess.run(["cmake", "--build", str(b)], capture_output=True, text=True)
    assert bld.returncode == 0, bld.stdout + bld.stderr
    ref = subprocess.run([str(d / "embed_demo")], capture_output=True, text=True).stdout
    out = subprocess.run([str(b / "embed_demo")], capture_output=True, text=True).stdout
    assert parse_demo(out) and len(out.splitlines()) == len(ref.splitlines())
    for (na, ca, ia, oa), (nb, cb, ib, ob) in zip(parse_demo(out), parse_demo(ref)):
        assert (na, ca) == (nb, cb)
        for k in oa:
            assert np.abs(oa[k] - ob[k]).max() <= 1e-12


@needs_gcc
@needs_valgrind
def test_valgrind_finds_no_errors_or_leaks_in_the_example(built):
    d, _ = built
    proc = subprocess.run(["valgrind", "--error-exitcode=1", "--leak-check=full", "--errors-for-leak-kinds=all",
                           "-q", str(d / "embed_demo")], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "== pscg_linearize_n35 #0" in proc.stdout


@needs_gcc
@needs_valgrind
def test_helgrind_finds_no_data_race_between_threads(built):
    d, _ = built
    proc = subprocess.run(["valgrind", "--tool=helgrind", "--error-exitcode=1", "-q", str(d / "embed_threads"), "2", "3"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-3000:]


def doc_snippets() -> list:
    return re.findall(r"```c\n(.*?)```", (REPO / "docs" / "embedding.md").read_text(), re.S)


@needs_gcc
def test_the_documented_snippet_compiles_strictly_and_runs(tmp_path):
    snippet = doc_snippets()[0]
    head, body = snippet.split("\n", 1)
    assert head.startswith("#include") and len(snippet.strip().splitlines()) <= 20
    src = tmp_path / "snippet.c"
    src.write_text(head + "\n#include <stdio.h>\nint main(void) {\n" + body
                   + 'printf("%.17g %.17g\\n", F[0], G[0]);\nreturn 0;\n}\n')
    exe = tmp_path / "snippet"
    proc = subprocess.run(["gcc", *STRICT.split(), f"-I{GEN}", str(src), str(GEN / "pscg_model.c"), "-o", str(exe),
                           "-lm"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    F0, G0 = (float(v) for v in subprocess.run([str(exe)], capture_output=True, text=True).stdout.split())
    _, _, F, _, _, G = native.load().fn["pscg_linearize"]([0, 0, 0, 0], [0.05, 0], [0.0344338, 0.3, 0.09], 0.005)
    assert abs(F0 - float(F[0, 0])) <= 1e-12 and abs(G0 - float(G[0])) <= 1e-12
