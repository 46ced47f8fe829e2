"""HPIPM + BLASFEO: vendored, built on first use into the per-user cache, and one OCP QP
solved from Python (pushslider_cg.embedded.hpipm_build, hpipm_qp).

The reference solutions come from OSQP and Clarabel on the same QP, assembled sparse here
from the stage-wise data (its own variable ordering, x_0 eliminated by hand): nothing of
hpipm_qp's buffers or elimination is reused.  Every build goes to a temporary
$PUSHSLIDER_CG_BUILD; the default target's library is built once for the module.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import clarabel
import numpy as np
import osqp
import pytest
import scipy.sparse as sp

from pushslider_cg.dynamics import trusted_build
from pushslider_cg.dynamics.trusted_build import UnsafeBuildFolder
from pushslider_cg.embedded import hpipm_build, hpipm_qp

REPO = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None,
                                reason="a C compiler is needed")
U_MAX, G_MAX, X_MIN = 0.8, 0.45, 0.5
# u_0 against the references: speed_abs stops on complementarity (tol_comp 1e-8) alone, which
# leaves ~1e-5 in u_0 where two constraints are active at stage 0 (u_0 sits on the box and on
# the general row); the relative formulation ("speed") stops on every residual: ~1e-9.
U0_TOL = {"speed_abs": 1e-4, "speed": 1e-6}


# --------------------------------------------------------------------------- the QPs
def curved_qp(N: int, seed: int = 0, x_bounds: bool = False) -> hpipm_qp.OCPQP:
    """nx = 4 (position, velocity in a frame turning with the heading), nu = 2, linearised
    along a nominal whose heading turns by 1.5 pi over the horizon: A_k, B_k vary with k, are
    not the identity, B_k is 4 x 2.  The input box becomes active, and one general row per
    stage (v_1 + v_2 + 0.1 (u_1 + u_2) <= G_MAX, no lower side) too."""
    rng = np.random.default_rng(seed)
    nx, nu, h = 4, 2, 0.1
    A, B = np.zeros((N, nx, nx)), np.zeros((N, nx, nu))
    for k, t in enumerate(np.linspace(0.0, 1.5 * np.pi, N)):
        c, s = np.cos(t), np.sin(t)
        A[k] = np.eye(nx) + 0.01 * rng.standard_normal((nx, nx))
        A[k, :2, 2:] += h * np.array([[c, -s], [s, c]])
        A[k, 2, 3] += 0.05 * np.sin(2 * t)
        A[k, 3, 2] -= 0.05 * np.sin(2 * t)
        B[k] = [[0.5 * h * h * c, -0.5 * h * h * s], [0.5 * h * h * s, 0.5 * h * h * c], [h, 0.1 * h * c],
                [0.2 * h * s, h]]
    Q = np.array([np.diag(rng.uniform(0.5, 2.0, nx)) for _ in range(N + 1)])
    Q[-1] *= 10
    R = np.array([np.diag(rng.uniform(0.05, 0.2, nu)) for _ in range(N)])
    M = rng.standard_normal((N, nu, nu))
    R += 0.02 * np.einsum("kij,klj->kil", M, M)  # not diagonal
    Cg = np.zeros((N, 1, nx))
    Cg[:, 0, 2:] = 1.0
    kw = {}
    if x_bounds:  # a lower bound on the first position, active along the turn; the rest unbounded
        lbx, ubx = np.full((N, nx), -np.inf), np.full((N, nx), np.inf)
        lbx[:, 0] = X_MIN
        kw = dict(lbx=lbx, ubx=ubx)
    return hpipm_qp.OCPQP(
        A=A, B=B, b=0.01 * rng.standard_normal((N, nx)), Q=Q, S=0.05 * rng.standard_normal((N, nu, nx)), R=R,
        q=0.5 * rng.standard_normal((N + 1, nx)), r=0.1 * rng.standard_normal((N, nu)),
        x0=np.array([1.0, -0.5, 0.3, 0.2]), lbu=np.full((N, nu), -U_MAX), ubu=np.full((N, nu), U_MAX),
        C=Cg, D=np.full((N, 1, nu), 0.1), lg=np.full((N, 1), -np.inf), ug=np.full((N, 1), G_MAX), **kw)


def sparse_qp(qp: hpipm_qp.OCPQP):
    """min 1/2 z'Pz + c'z + const over z = [x_1 .. x_N, u_0 .. u_{N-1}], l <= Az <= u (the
    first N nx rows the dynamics, as equalities)."""
    N, nx, nu = qp.B.shape
    x0 = qp.x0
    nX = N * nx
    Pxx = sp.block_diag(list(qp.Q[1:]))
    Puu = sp.block_diag(list(qp.R))
    # u_k'S_k x_k couples u_k with x_k for k >= 1 (S_0 x0 is linear in u_0)
    Pux = sp.lil_matrix((N * nu, nX))
    for k in range(1, N):
        Pux[k * nu:(k + 1) * nu, (k - 1) * nx:k * nx] = qp.S[k]
    P = sp.bmat([[Pxx, Pux.T], [Pux, Puu]], format="csc")
    c = np.concatenate([qp.q[1:].ravel(), (qp.r + np.vstack([qp.S[0] @ x0, np.zeros((N - 1, nu))])).ravel()])
    const = 0.5 * x0 @ qp.Q[0] @ x0 + qp.q[0] @ x0
    # x_{k+1} - A_k x_k - B_k u_k = b_k  (x_1 - B_0 u_0 = b_0 + A_0 x0)
    Ax = sp.eye(nX, format="lil")
    for k in range(1, N):
        Ax[k * nx:(k + 1) * nx, (k - 1) * nx:k * nx] = -qp.A[k]
    Aeq = sp.hstack([Ax, -sp.block_diag(list(qp.B))])
    beq = qp.b.ravel().copy()
    beq[:nx] += qp.A[0] @ x0
    rows, lo, hi = [Aeq], [beq], [beq]
    rows.append(sp.hstack([sp.csc_matrix((N * nu, nX)), sp.eye(N * nu)]))
    lo.append(qp.lbu.ravel())
    hi.append(qp.ubu.ravel())
    if qp.lbx is not None:
        rows.append(sp.hstack([sp.eye(nX), sp.csc_matrix((nX, N * nu))]))
        lo.append(qp.lbx.ravel())
        hi.append(qp.ubx.ravel())
    if qp.lg is not None:
        ng = qp.lg.shape[1]
        Cx = sp.lil_matrix((N * ng, nX))
        for k in range(1, N):
            Cx[k * ng:(k + 1) * ng, (k - 1) * nx:k * nx] = qp.C[k]
        rows.append(sp.hstack([Cx, sp.block_diag(list(qp.D))]))
        shift = np.concatenate([qp.C[0] @ x0, np.zeros((N - 1) * ng)])
        lo.append(qp.lg.ravel() - shift)
        hi.append(qp.ug.ravel() - shift)
    return P, c, const, sp.vstack(rows, format="csc"), np.concatenate(lo), np.concatenate(hi), N * nx, nX


def clarabel_ref(qp):
    """(objective, u_0) at Clarabel's tight tolerances; the finite sides of l <= Az <= u as cones."""
    P, c, const, A, lo, hi, neq, nX = sparse_qp(qp)
    ineq = np.arange(neq, A.shape[0])
    up, down = ineq[np.isfinite(hi[ineq])], ineq[np.isfinite(lo[ineq])]
    Acl = sp.vstack([A[:neq], A[up], -A[down]], format="csc")
    bcl = np.concatenate([hi[:neq], hi[up], -lo[down]])
    s = clarabel.DefaultSettings()
    s.verbose = False
    s.tol_gap_abs = s.tol_gap_rel = s.tol_feas = 1e-11
    sol = clarabel.DefaultSolver(sp.triu(P, format="csc"), c, Acl, bcl,
                                 [clarabel.ZeroConeT(neq), clarabel.NonnegativeConeT(len(up) + len(down))], s).solve()
    assert str(sol.status) == "Solved", sol.status
    z = np.asarray(sol.x)
    return sol.obj_val + const, z[nX:nX + qp.B.shape[2]]


def osqp_ref(qp):
    P, c, const, A, lo, hi, _, nX = sparse_qp(qp)
    m = osqp.OSQP()
    m.setup(sp.triu(P, format="csc"), c, A, lo, hi, eps_abs=1e-9, eps_rel=1e-9, polishing=True, max_iter=200000,
            verbose=False)
    r = m.solve(raise_error=False)
    assert r.info.status == "solved", r.info.status
    return r.info.obj_val + const, r.x[nX:nX + qp.B.shape[2]]


def rel(a, b):
    return abs(a - b) / max(1.0, abs(b))


# --------------------------------------------------------------------------- the build
@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """A private cache root as $PUSHSLIDER_CG_BUILD and the default target's build in it."""
    root = tmp_path_factory.mktemp("hpipm") / "cache"
    trusted_build.make_private_dirs(root)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("PUSHSLIDER_CG_BUILD", str(root))
        mp.delenv(hpipm_build.ENV_TARGET, raising=False)
        info = hpipm_build.ensure()
        print(f"\nHPIPM {info['target']} built in {info['build_seconds']:.1f} s")
        yield root, info


def test_first_build_lands_in_the_cache_with_a_stamp(cache):
    root, info = cache
    assert info["built"] and info["build_seconds"] > 0
    assert info["target"] == ("haswell" if hpipm_build.cpu_has_avx2_fma() else "generic")
    folder = info["folder"]
    assert folder.parent == root and folder.name.startswith(f"hpipm-{info['target']}-")
    assert info["library"] == folder / hpipm_build.LIBRARY and info["library"].is_file()
    assert sorted(p.name for p in folder.iterdir()) == sorted([hpipm_build.LIBRARY, hpipm_build.STAMP, "include"])
    assert oct(folder.stat().st_mode & 0o777) == "0o700"
    assert info["library_sha256"] == trusted_build.file_sha256(info["library"])
    assert not [p for p in root.iterdir() if p.name.startswith(".hpipm-") and p.is_dir()]  # no temporary left


def test_second_call_does_not_compile(cache, monkeypatch):
    _, info = cache

    def no_compile(*a, **k):
        raise AssertionError("compiled again")

    monkeypatch.setattr(hpipm_build, "_build", no_compile)
    mtime = info["library"].stat().st_mtime_ns
    again = hpipm_build.ensure()
    assert not again["built"] and again["build_seconds"] == 0.0
    assert again["library"] == info["library"] and again["library_sha256"] == info["library_sha256"]
    assert info["library"].stat().st_mtime_ns == mtime


def test_a_library_whose_bytes_differ_is_not_current(cache, tmp_path):
    _, info = cache
    copy = tmp_path / info["folder"].name
    shutil.copytree(info["folder"], copy)
    key = hpipm_build.build_key(info["target"])
    assert hpipm_build._is_current(copy, key)
    data = bytearray((copy / hpipm_build.LIBRARY).read_bytes())
    data[-1] ^= 0xFF
    (copy / hpipm_build.LIBRARY).write_bytes(bytes(data))
    assert not hpipm_build._is_current(copy, key)


@pytest.mark.parametrize("which", ["root", "folder"])
def test_a_folder_writable_by_others_is_refused(cache, which):
    root, info = cache
    path = root if which == "root" else info["folder"]
    os.chmod(path, 0o777)
    try:
        with pytest.raises(UnsafeBuildFolder, match="writable by"):
            hpipm_build.ensure()
    finally:
        os.chmod(path, 0o700)
    assert not hpipm_build.ensure()["built"]


def test_target_choice(monkeypatch):
    monkeypatch.setenv(hpipm_build.ENV_TARGET, "generic")
    assert hpipm_build.resolve_target() == "generic"
    assert hpipm_build.resolve_target("GENERIC") == "generic"
    monkeypatch.setenv(hpipm_build.ENV_TARGET, "skylake")
    with pytest.raises(hpipm_build.HPIPMBuildError, match="unknown"):
        hpipm_build.resolve_target()
    monkeypatch.delenv(hpipm_build.ENV_TARGET)
    monkeypatch.setattr(hpipm_build, "cpu_has_avx2_fma", lambda: False)
    assert hpipm_build.resolve_target() == "generic"
    with pytest.raises(hpipm_build.HPIPMBuildError, match="avx2 and fma"):
        hpipm_build.resolve_target("haswell")
    assert "TARGET_X64_INTEL_HASWELL" in hpipm_build.target_header("haswell")
    assert "TARGET_GENERIC" in hpipm_build.target_header("generic")


def test_no_compiler_is_one_clear_error(tmp_path, monkeypatch):
    root = tmp_path / "cache"
    trusted_build.make_private_dirs(root)
    monkeypatch.setenv("PUSHSLIDER_CG_BUILD", str(root))
    monkeypatch.setenv("CC", "no-such-compiler-pscg")
    with pytest.raises(hpipm_build.HPIPMBuildError, match="no C compiler found.*HPIPM"):
        hpipm_build.ensure()


def test_a_compile_error_names_the_file_and_leaves_nothing(tmp_path, monkeypatch):
    """(The first file compiled: the queued compiles are dropped, so this is quick.)"""
    src = tmp_path / "src"
    shutil.copytree(REPO / "third_party", src)
    with open(src / "blasfeo" / "auxiliary" / "blasfeo_processor_features.c", "a") as f:
        f.write("\n#error planted by the test\n")
    monkeypatch.setattr(hpipm_build, "PACKAGED_SOURCES", src)
    root = tmp_path / "cache"
    trusted_build.make_private_dirs(root)
    monkeypatch.setenv("PUSHSLIDER_CG_BUILD", str(root))
    planted = r"compiling blasfeo_processor_features\.c .*failed(.|\n)*planted by the test"
    with pytest.raises(hpipm_build.HPIPMBuildError, match=planted):
        hpipm_build.ensure()
    assert [p.name for p in root.iterdir()] == [p.name for p in root.iterdir() if p.name.endswith(".lock")]


def test_the_vendored_tree_holds_only_what_the_build_reads():
    """Every vendored file is compiled, #included (transitively) by a compiled one, or a
    license; every compiled file is there."""
    src = hpipm_build.sources_dir()
    assert src == REPO / "third_party"
    incs = [src / "blasfeo" / "include", src / "hpipm" / "include"]
    pat = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
    seen: set[Path] = set()

    def visit(p: Path):
        if p in seen:
            return
        seen.add(p)
        for kind, name in pat.findall(p.read_text(errors="replace")):
            for cand in ([p.parent / name] if kind == '"' else []) + [d / name for d in incs]:
                if cand.is_file():
                    visit(cand.resolve())
                    break

    for target in hpipm_build.TARGETS:
        for rel_path in hpipm_build.source_files(target):
            assert (src / rel_path).is_file(), rel_path
            visit((src / rel_path).resolve())
    vendored = {p.resolve() for lib in ("blasfeo", "hpipm") for p in (src / lib).rglob("*") if p.is_file()}
    licenses = {(src / lib / "LICENSE.txt").resolve() for lib in ("blasfeo", "hpipm")}
    assert sorted(map(str, vendored - seen - licenses)) == []
    assert licenses <= vendored


# --------------------------------------------------------------------------- the solves
@pytest.mark.parametrize("N", [10, 35])
@pytest.mark.parametrize("n_blocks", [None, 4])
@pytest.mark.parametrize("mode", ["speed_abs", "speed"])
def test_curved_qp_matches_osqp_and_clarabel(cache, N, n_blocks, mode):
    qp = curved_qp(N, seed=N)
    sol = hpipm_qp.solve(qp, n_blocks=n_blocks, mode=mode)
    assert sol.ok and sol.status == "SUCCESS" and 0 < sol.iterations < 50
    assert sol.u.shape == (N, 2) and sol.x.shape == (N + 1, 4) and np.array_equal(sol.x[0], qp.x0)
    # the premise: the input box and the general row are active somewhere
    assert np.sum(np.abs(sol.u) > U_MAX - 1e-6) >= 2
    g = np.einsum("kij,kj->ki", qp.C, sol.x[:-1]) + np.einsum("kij,kj->ki", qp.D, sol.u)
    assert np.sum(g > G_MAX - 1e-6) >= 1 and np.all(g <= G_MAX + 1e-7)
    J_c, u0_c = clarabel_ref(qp)
    J_o, u0_o = osqp_ref(qp)
    assert rel(sol.objective, J_c) < 1e-6 and rel(sol.objective, J_o) < 1e-6, (sol.objective, J_c, J_o)
    tol = U0_TOL[mode]
    assert np.abs(sol.u[0] - u0_c).max() < tol and np.abs(sol.u[0] - u0_o).max() < tol, (sol.u[0], u0_c, u0_o)
    assert abs(qp.objective(sol.x, sol.u) - sol.objective) < 1e-12


@pytest.mark.parametrize("n_blocks", [None, 5])
def test_state_bounds(cache, n_blocks):
    qp = curved_qp(35, seed=3, x_bounds=True)
    sol = hpipm_qp.solve(qp, n_blocks=n_blocks)
    assert sol.ok
    assert np.sum(sol.x[1:, 0] < X_MIN + 1e-6) >= 1 and np.all(sol.x[1:, 0] >= X_MIN - 1e-7)
    J_c, u0_c = clarabel_ref(qp)
    assert rel(sol.objective, J_c) < 1e-6 and np.abs(sol.u[0] - u0_c).max() < U0_TOL["speed_abs"]


def test_one_solver_many_qps_with_changing_infinite_bounds(cache):
    """The masks of infinite sides persist in HPIPM's qp between solves: a reused solver must
    agree with the reference whichever sides are infinite this time."""
    solver = hpipm_qp.HPIPMSolver(*curved_qp(20).dims, n_blocks=5)
    one_sided = curved_qp(20, seed=7)
    two_sided = curved_qp(20, seed=8)
    two_sided.lg[:] = -1.0  # finite lower side, active at some stages
    lower_only = curved_qp(20, seed=9)
    lower_only.ubu[5:9, 1] = np.inf
    for qp in (one_sided, two_sided, lower_only, one_sided, two_sided):
        sol = solver.solve(qp)
        J_c, u0_c = clarabel_ref(qp)
        assert sol.ok and rel(sol.objective, J_c) < 1e-6 and np.abs(sol.u[0] - u0_c).max() < U0_TOL["speed_abs"]


@pytest.mark.parametrize("n_blocks", [None, 4])
@pytest.mark.parametrize("mode", ["speed_abs", "speed", "robust"])
def test_infeasible_qp_is_reported_not_solved(cache, n_blocks, mode):
    qp = curved_qp(20, seed=1)
    qp.lbu[6, 0], qp.ubu[6, 0] = 0.5, 0.2  # contradicting bounds
    sol = hpipm_qp.solve(qp, n_blocks=n_blocks, mode=mode)
    assert not sol.ok and sol.status in ("MAX_ITER", "MIN_STEP", "NAN_SOL", "INCONSISTENT_EQ", "INFEASIBLE_POINT")
    assert sol.u is None and sol.x is None and np.isnan(sol.objective)


def test_infeasible_general_rows_are_reported(cache):
    qp = curved_qp(20, seed=2)
    qp.lg[:] = G_MAX + 1.0  # lower side above the upper one on every row
    sol = hpipm_qp.solve(qp)
    assert not sol.ok and sol.u is None


def test_iteration_limit_is_reported(cache):
    sol = hpipm_qp.solve(curved_qp(35), iter_max=2, mode="speed")
    assert sol.status == "MAX_ITER" and sol.iterations == 2 and sol.u is None


def test_wrong_shapes_and_sizes_are_refused(cache):
    qp = curved_qp(10)
    with pytest.raises(ValueError, match=r"A has shape \(10, 3, 3\), expected \(10, 4, 4\)"):
        hpipm_qp.OCPQP(**{**qp.__dict__, "A": qp.A[:, :3, :3]})
    with pytest.raises(ValueError, match="lbx and ubx"):
        hpipm_qp.OCPQP(**{**qp.__dict__, "lbx": np.zeros((10, 4))})
    with pytest.raises(ValueError, match="dims"):
        hpipm_qp.HPIPMSolver(11, 4, 2, 1).solve(qp)
    with pytest.raises(ValueError, match="mode"):
        hpipm_qp.HPIPMSolver(10, 4, 2, 1, mode="fast")


# --------------------------------------------------------------------------- slow: other builds
@pytest.mark.slow
def test_generic_target_builds_and_solves(cache, monkeypatch):
    root, info = cache
    monkeypatch.setenv(hpipm_build.ENV_TARGET, "generic")
    gen = hpipm_build.ensure()
    print(f"\nHPIPM generic built in {gen['build_seconds']:.1f} s")
    assert gen["target"] == "generic" and gen["folder"].parent == root
    assert gen["folder"] != info["folder"] or info["target"] == "generic"
    qp = curved_qp(35, seed=35)
    J_c, u0_c = clarabel_ref(qp)
    for n_blocks in (None, 4):
        sol = hpipm_qp.solve(qp, n_blocks=n_blocks, target="generic")
        assert sol.ok and rel(sol.objective, J_c) < 1e-6 and np.abs(sol.u[0] - u0_c).max() < U0_TOL["speed_abs"]


@pytest.mark.slow
def test_two_processes_building_at_once_build_once(tmp_path):
    """The second process waits on the lock and finds the library built by the first."""
    root = tmp_path / "cache"
    trusted_build.make_private_dirs(root)
    env = {**{k: v for k, v in os.environ.items() if not k.startswith("PUSHSLIDER_CG_")},
           "PUSHSLIDER_CG_BUILD": str(root)}
    code = ("import json; from pushslider_cg.embedded import hpipm_build as hb; r = hb.ensure();"
            "print(json.dumps([r['built'], r['library_sha256'], str(r['folder'])]))")
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              env=env, cwd=REPO) for _ in range(2)]
    outs = [p.communicate(timeout=600) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    results = [json.loads(out.strip().splitlines()[-1]) for out, _ in outs]
    assert sorted(r[0] for r in results) == [False, True]
    assert results[0][1:] == results[1][1:]
    assert [p.name for p in root.iterdir() if not p.name.endswith(".lock")] == [Path(results[0][2]).name]


@pytest.mark.slow
def test_the_wheel_carries_the_sources_and_builds_from_an_empty_cache(tmp_path):
    """pip wheel from a copy of the checkout: _third_party/ holds third_party/{blasfeo,hpipm}
    byte for byte, and the unzipped wheel finds them, builds into an empty cache and solves."""
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "setup.py", "MANIFEST.in", "README.md", "LICENSE"):
        shutil.copy2(REPO / name, src / name)
    shutil.copytree(REPO / "pushslider_cg", src / "pushslider_cg",
                    ignore=shutil.ignore_patterns("__pycache__", "_generated", "_third_party"))
    shutil.copytree(REPO / "generated", src / "generated")
    shutil.copytree(REPO / "third_party", src / "third_party")
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "-w", str(tmp_path / "dist"), str(src)]
    try:
        import setuptools
        if int(setuptools.__version__.split(".")[0]) >= 77:  # pyproject's floor: build offline with it
            cmd.insert(5, "--no-build-isolation")
    except ImportError:
        pass
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    whl, = (tmp_path / "dist").glob("pushslider_cg-*.whl")
    with zipfile.ZipFile(whl) as z:
        files = {n: z.read(n) for n in z.namelist() if n.startswith("pushslider_cg/_third_party/")
                 and not n.endswith("/")}
        z.extractall(tmp_path / "site")
    vendored = {str(p.relative_to(REPO / "third_party")): p.read_bytes()
                for lib in ("blasfeo", "hpipm") for p in (REPO / "third_party" / lib).rglob("*") if p.is_file()}
    assert {n[len("pushslider_cg/_third_party/"):]: b for n, b in files.items()} == vendored
    cache_root = tmp_path / "empty-cache"
    trusted_build.make_private_dirs(cache_root)
    env = {k: v for k, v in os.environ.items() if not k.startswith("PUSHSLIDER_CG_")}
    env.update(PYTHONPATH=str(tmp_path / "site"), PUSHSLIDER_CG_BUILD=str(cache_root))
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import numpy as np;"
            "from pushslider_cg.embedded import hpipm_build, hpipm_qp;"
            "assert hpipm_build.sources_dir() == hpipm_build.PACKAGED_SOURCES, hpipm_build.sources_dir();"
            "info = hpipm_build.ensure(); assert info['built'];"
            "s = hpipm_qp.HPIPMSolver(3, 1, 1).solve(hpipm_qp.OCPQP(A=np.ones((3, 1, 1)), B=np.ones((3, 1, 1)),"
            " b=np.zeros((3, 1)), Q=np.ones((4, 1, 1)), S=np.zeros((3, 1, 1)), R=np.ones((3, 1, 1)),"
            " q=np.zeros((4, 1)), r=np.zeros((3, 1)), x0=np.ones(1), lbu=-np.ones((3, 1)), ubu=np.ones((3, 1))));"
            "assert s.ok, s; print(info['folder'], hpipm_qp.__file__)")
    run = subprocess.run([sys.executable, "-c", code, str(tmp_path / "site")], capture_output=True, text=True,
                         env=env, cwd=tmp_path, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    folder, module = run.stdout.split()
    assert Path(folder).parent == cache_root and Path(module).is_relative_to(tmp_path / "site")
