"""Generated C: deterministic, current, compiles strictly, matches the SX model."""
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pushslider_cg.dynamics import codegen, native

REPO = Path(__file__).resolve().parent.parent
GEN = REPO / "generated"


def test_generation_is_deterministic():
    a, _ = codegen.generate()
    b, _ = codegen.generate()
    assert [f.text for f in a] == [f.text for f in b]
    for f in a:
        if f.name.endswith((".c", ".h")):
            head = f.text.splitlines()[:5]
            assert any("model sha256" in line for line in head), f.name
            assert any("pushslider_cg/dynamics/model.py" in line for line in head), f.name


def test_committed_sources_are_current():
    proc = subprocess.run([sys.executable, str(REPO / "build_codegen.py"), "--check"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_check_fails_naming_an_altered_file(tmp_path):
    out = tmp_path / "gen"
    shutil.copytree(GEN, out)
    c = out / "pscg_model.c"
    c.write_text(c.read_text().replace("a00=", "a00 =", 1))
    proc = subprocess.run([sys.executable, str(REPO / "build_codegen.py"), "--check", "--out", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode != 0
    assert "pscg_model.c: differs" in proc.stderr
    (out / "manifest.json").unlink()
    proc = subprocess.run([sys.executable, str(REPO / "build_codegen.py"), "--check", "--out", str(out)],
                          capture_output=True, text=True)
    assert "manifest.json: missing" in proc.stderr


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
def test_generated_c_compiles_alone_strictly(tmp_path):
    cmd = ["gcc", "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-c", str(GEN / "pscg_model.c"),
           "-o", str(tmp_path / "m.o")]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    # every exported symbol carries the prefix, and nothing writable is global
    nm = subprocess.run(["nm", str(tmp_path / "m.o")], capture_output=True, text=True).stdout.split("\n")
    defined = [line.split() for line in nm if len(line.split()) == 3 and line.split()[1] != "U"]
    assert defined
    assert all(name.startswith("pscg_") for _, kind, name in defined if kind.isupper())
    assert not [name for _, kind, name in defined if kind in "DdBbCc"], "mutable globals in generated code"


def test_header_declares_dimensions_and_work_sizes():
    h = (GEN / "pscg.h").read_text()
    for macro in ("PSCG_NX 4", "PSCG_NU 2", "PSCG_NSLIDER 3", "PSCG_LINEARIZE_SZ_W"):
        assert macro in h


def test_compiled_functions_match_sx(tmp_path):
    rng = np.random.default_rng(7)
    sx = codegen.model_functions()
    nm = native.load()
    for name, f in sx.items():
        ext = nm.fn[name]
        for _ in range(50):
            args = []
            for i in range(f.n_in()):
                shape = f.size_in(i)
                a = rng.uniform(-1, 1, shape)
                if f.name_in(i) == "slider":
                    a = np.array([rng.uniform(0.02, 0.1), rng.uniform(0.1, 0.8), rng.uniform(0.05, 0.2)])
                if f.name_in(i) == "x":
                    a[3] *= 0.04
                args.append(a)
            ref, got = f.call(args), ext.call(args)
            for r, g in zip(ref, got):
                assert np.allclose(np.array(r), np.array(g), rtol=0, atol=1e-12), name


def test_runtime_does_not_import_the_generator():
    code = ("import sys, numpy as np; import pushslider_cg.mpc.fom, pushslider_cg.simulation.plant as p;"
            "p.xdot([0,0,0,0],[0.05,0]); print('pushslider_cg.dynamics.codegen' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"


def test_loader_builds_a_missing_library_once(tmp_path, monkeypatch):
    monkeypatch.setenv("PUSHSLIDER_CG_BUILD", str(tmp_path / "b"))
    assert not native.library_is_current()
    lib = native.ensure_library()
    assert lib.exists() and native.library_is_current()
    mtime = lib.stat().st_mtime_ns
    native.ensure_library()
    assert lib.stat().st_mtime_ns == mtime  # idempotent: no second compile
    m = native.NativeModel(lib)
    F, gamma = m.fn["pscg_dynamics"]([0, 0, 0, 0], [0.05, 0], [0.0344, 0.3, 0.09])
    assert float(gamma[0]) > 0 > float(gamma[1])


def test_loader_rebuilds_a_stale_library(tmp_path, monkeypatch):
    monkeypatch.setenv("PUSHSLIDER_CG_BUILD", str(tmp_path / "b"))
    lib = native.ensure_library()
    native._stamp_path(lib).write_text("0" * 64)
    assert not native.library_is_current()
    native.ensure_library()
    assert native.library_is_current()


def test_missing_compiler_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setenv("PUSHSLIDER_CG_BUILD", str(tmp_path / "b"))
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    with pytest.raises(native.NativeBuildError, match="no C compiler"):
        native.ensure_library()


def test_check_without_casadi_says_what_to_install_in_one_line():
    """`python3 build_codegen.py --check` from an interpreter without the dependencies (a fresh
    machine's python, not the venv's): one line naming casadi and the install, exit 2."""
    block = ("import sys, runpy\n"
             "class NoCasadi:\n"
             "    def find_spec(self, name, path=None, target=None):\n"
             "        if name == 'casadi' or name.startswith('casadi.'):\n"
             "            raise ModuleNotFoundError(\"No module named 'casadi'\", name='casadi')\n"
             "sys.meta_path.insert(0, NoCasadi())\n"
             f"sys.argv = [{str(REPO / 'build_codegen.py')!r}, '--check']\n"
             f"runpy.run_path({str(REPO / 'build_codegen.py')!r}, run_name='__main__')\n")
    proc = subprocess.run([sys.executable, "-c", block], capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: casadi is not installed") and "pip install" in lines[0]
    assert "Traceback" not in proc.stderr and proc.stdout == ""
