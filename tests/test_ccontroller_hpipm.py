"""The C controller with the HPIPM engine (``CFOMController(..., qp_solver="hpipm")``).

* replayed curved nominals (the targets scenario's ticks, a 0.3 m circle track's): every
  family's cost within 1e-6 (relative) of a tight reference (the Python FOM, OSQP at eps 1e-9
  with polish), the same families failing, the same winner as the reference and as the OSQP
  C tick, u0 within 1e-5 m/s;
* failures are reported, never returned: a QP infeasible beyond its first step (HPIPM's
  MIN_STEP), a point failing the residual check (forced by a zero tolerance), an unfinished
  solve (MAX_ITER, forced by iter_max = 2);
* n_threads = 2 gives bit-identical results; qp_solver is validated;
* the library exports only ``pscg_`` symbols, allocates nothing and links HPIPM's library;
  its own files compile with ``-std=c99 -Wall -Wextra -Werror`` (the generated Makefile);
* slow: the whole chain (model, HPIPM, controller) builds from an empty cache; the harness is
  clean under valgrind memcheck.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from pushslider_cg.bench_c import closed_loop_ticks
from pushslider_cg.dynamics import trusted_build
from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.embedded import controller_codegen
from pushslider_cg.embedded.ccontroller import HPIPM_STATUS, CFOMController, write_ticks
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.simulation import plant, scenarios, simulate

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is needed to build the C controller")
needs_valgrind = pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind not installed")
REL_COST = 1e-6  # the accuracy rule: relative to the tight reference's cost ...
COST_FLOOR = 1e-9  # ... or to this (SI) where the optimum is ~0 (a slider at rest on its nominal: 1e-33)
U_TOL = 1e-5  # m/s
TIGHT = {"osqp_eps": 1e-9, "osqp_polish": True}


def circle_ticks():
    """The ticks of a closed-loop run on a 0.3 m circle (the track scenario, 4 s)."""
    settings = MPCSettings()
    sc = scenarios.make_scenario("track", reference="circle", size=0.3, speed=0.05, duration=4.0)
    rec = simulate.RecordingController(FOMController(SliderParams(), settings))
    simulate.run_closed_loop(sc, rec, plant.Plant(SliderParams()))
    return settings, rec.calls


@pytest.fixture(scope="module")
def runs():
    """{name: (settings, ticks)}: the targets scenario's and the circle's closed-loop ticks."""
    st, ticks, _ = closed_loop_ticks("targets")
    return {"targets": (st, ticks), "circle": circle_ticks()}


@pytest.fixture(scope="module")
def replays(runs):
    """{name: (reference (costs, family, u), OSQP C replay, HPIPM C replay, family names)}."""
    out = {}
    for name, (st, ticks) in runs.items():
        ref = FOMController(SliderParams(), st.with_(**TIGHT))
        rows = [ref.control(*t) for t in ticks]
        costs = np.array([[r.costs[k] for k in ref.families] for r in rows])
        fam = np.array([list(ref.families).index(r.family) if r.family in ref.families else -1 for r in rows])
        u = np.array([r.u for r in rows])
        with CFOMController(SliderParams(), st) as o, CFOMController(SliderParams(), st, qp_solver="hpipm") as h:
            out[name] = ((costs, fam, u), o.replay(ticks), h.replay(ticks), h.families)
    return out


def test_hpipm_tick_matches_the_osqp_tick_and_a_tight_reference(replays):
    for name, ((costs, fam, u), osqp_c, hp, families) in replays.items():
        assert families == ["M1", "M2", "M3"]
        solved = hp["status"] == 1
        assert set(np.unique(hp["status"])) <= {1, -3}, name  # solved, or first step infeasible (not solved)
        assert np.array_equal(solved, np.isfinite(costs)), name  # the same families fail, every family
        assert np.all(np.isnan(hp["cost"][~solved]))
        rel = np.abs(hp["cost"][solved] - costs[solved]) / np.maximum(np.abs(costs[solved]), COST_FLOOR)
        assert rel.max() <= REL_COST, (name, rel.max())
        same_ref, same_osqp = np.mean(hp["family"] == fam), np.mean(hp["family"] == osqp_c["family"])
        assert same_ref >= 0.999 and same_osqp >= 0.999, (name, same_ref, same_osqp)
        assert np.abs(hp["u"] - u).max() <= U_TOL, name
        assert np.abs(hp["u"] - osqp_c["u"]).max() <= U_TOL, name
        assert np.all(hp["fallback"] == 0) and np.all(hp["polish"] == 0)
        assert 1 <= hp["iterations"][solved].max() <= controller_codegen.hpipm_config()["iter_max"]
        print(f"\n{name}: {len(fam)} ticks, relative cost error max {rel.max():.1e}, "
              f"|du0| max {np.abs(hp['u'] - u).max():.1e} m/s, IPM iterations median "
              f"{np.median(hp['iterations'][solved]):.0f}, max {hp['iterations'][solved].max()}")


def infeasible_setup(settings):
    """Two families; "U1" slides at step 1, which an epsilon above v_t_max makes infeasible
    (its first step sticks: the first-step check passes it, the IPM must find out)."""
    N = settings.N
    fams = {"S": ("stick",) * N, "U1": ("stick", "slide_up") + ("stick",) * (N - 2)}
    return fams, settings.with_(epsilon=2 * settings.v_t_max)


def test_an_infeasible_family_is_reported_not_returned(runs):
    st, ticks = runs["targets"]
    fams, bad = infeasible_setup(st)
    for solver in ("osqp", "hpipm"):
        with CFOMController(SliderParams(), bad, families=fams, qp_solver=solver) as c:
            r = c.replay(ticks[:40])
            res = c.control(*ticks[0])
        assert np.all(r["status"][:, 0] == 1) and np.all(r["family"] == 0), solver
        assert np.all(r["status"][:, 1] != 1) and np.all(np.isnan(r["cost"][:, 1])), solver
        assert "U1" in res.failed and res.family == "S"
        if solver == "hpipm":
            assert set(np.unique(r["status"][:, 1])) <= set(HPIPM_STATUS), np.unique(r["status"][:, 1])
            assert res.statuses["U1"].startswith("HPIPM: ")


@pytest.mark.parametrize("options, status", [({"tol_res": 0.0}, -15), ({"iter_max": 2}, -11)],
                         ids=["residual-check", "max-iter"])
def test_unfinished_or_unchecked_points_are_not_solutions(runs, options, status):
    """A zero residual tolerance rejects every SUCCESS (PSCG_FOM_STATUS_HPIPM_RESIDUAL); two
    iterations finish none (MAX_ITER): all families fail, the tick falls back."""
    st, ticks = runs["targets"]
    with CFOMController(SliderParams(), st, qp_solver="hpipm", hpipm_options=options) as c:
        r = c.replay(ticks[:10])
    assert np.all((r["status"] == status) | (r["status"] == -3)) and np.any(r["status"] == status)
    assert np.all(np.isnan(r["cost"])) and np.all(r["family"] == -1) and np.all(r["fallback"] > 0)


def test_two_threads_give_the_same_results(runs):
    st, ticks = runs["circle"]
    with CFOMController(SliderParams(), st, qp_solver="hpipm") as one, \
            CFOMController(SliderParams(), st, qp_solver="hpipm", n_threads=2) as two:
        a, b = one.replay(ticks), two.replay(ticks)
    for k in ("u", "family", "fallback", "cost", "status", "iterations"):
        assert np.array_equal(a[k], b[k], equal_nan=(k == "cost")), k


def test_qp_solver_and_its_options_are_validated():
    with pytest.raises(ValueError, match="qp_solver"):
        CFOMController(qp_solver="qpoases")
    with pytest.raises(ValueError, match="hpipm_options"):
        CFOMController(qp_solver="hpipm", hpipm_options={"n_block": 5})
    with pytest.raises(ValueError, match="polish_margin"):
        CFOMController(qp_solver="hpipm", polish_margin=0.01)


@pytest.fixture(scope="module")
def folder():
    return controller_codegen.ensure(qp_solver="hpipm")


def test_library_exports_one_prefix_allocates_nothing_and_links_hpipm(folder):
    lib = folder / controller_codegen.LIBRARY
    if shutil.which("nm") is None:
        pytest.skip("nm not installed")
    defined = subprocess.run(["nm", "-D", "--defined-only", str(lib)], capture_output=True, text=True).stdout.split()
    exported = defined[2::3]
    assert exported and all(s.startswith("pscg_") for s in exported), [s for s in exported if not s.startswith("pscg_")]
    assert {"pscg_fom_tick", "pscg_fom_init", "pscg_hybrid"} <= set(exported)
    undefined = subprocess.run(["nm", "-D", "--undefined-only", str(lib)], capture_output=True, text=True).stdout
    assert not re.search(r"\b(malloc|calloc|realloc|free)\b", undefined), undefined
    assert "d_ocp_qp_ipm_solve" in undefined  # from libpscg_hpipm.so, through the run path
    assert not (folder / "osqp").exists()


@pytest.fixture(scope="module")
def harness(folder, tmp_path_factory):
    """The harness built by the generated folder's own Makefile (in a copy), strict flags checked."""
    if shutil.which("make") is None:
        return folder / controller_codegen.HARNESS
    d = tmp_path_factory.mktemp("ctrl") / "controller"
    shutil.copytree(folder, d, ignore=shutil.ignore_patterns("obj", "*.so", controller_codegen.HARNESS))
    proc = subprocess.run(["make", "-C", str(d), "-j2", "CC=gcc"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-4000:]
    own = [line for line in proc.stdout.splitlines() if re.search(r"pscg_fom(_hpipm|_tables|_harness|_bench)?\.c", line)]
    assert len(own) >= 5 and all("-std=c99 -Wall -Wextra -Werror" in line for line in own)
    return d / controller_codegen.HARNESS


def test_the_harness_replays_like_the_library(runs, harness, folder, tmp_path):
    st, ticks = runs["circle"]
    path = write_ticks(tmp_path / "c.ticks", ticks[:30], SliderParams(), st)
    proc = subprocess.run([str(harness), "replay", str(path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    fams = [int(line.split()[3]) for line in proc.stdout.splitlines() if line.startswith("tick ")]
    with CFOMController(SliderParams(), st, qp_solver="hpipm") as c:
        assert fams == c.replay(ticks[:30])["family"].tolist()


USER_PROGRAM = r"""
#include <stdio.h>
#include "pscg_fom.h"
static pscg_fom ctrl; /* HPIPM's memory inside: static, no allocation */
int main(void) {
  double x0[PSCG_NX] = {0, 0.005, 0.1, 0}, Xs[PSCG_NX * (PSCG_FOM_N + 1)] = {0}, Us[PSCG_NU * PSCG_FOM_N] = {0};
  pscg_fom_result r;
  int n, rc;
  for (n = 0; n <= PSCG_FOM_N; ++n) Xs[PSCG_NX * n] = 0.05 * 0.03 * n;
  for (n = 0; n < PSCG_FOM_N; ++n) Us[PSCG_NU * n] = 0.05;
  if ((rc = pscg_fom_init(&ctrl, NULL)) != PSCG_FOM_OK) return 10 - rc;
  if ((rc = pscg_fom_tick(&ctrl, x0, Xs, Us, &r)) != PSCG_FOM_OK) return 20 - rc;
  printf("family %d status %d %d %d u %.6f %.6f\n", r.family, r.status[0], r.status[1], r.status[2], r.u[0], r.u[1]);
  pscg_fom_free(&ctrl);
  return r.family >= 0 ? 0 : 3;
}
"""


def test_a_users_program_links_it_with_the_documented_line(tmp_path, capsys):
    """`python -m pushslider_cg.build --path controller-hpipm`, then the link line of
    docs/embedding.md: libpscg_hpipm.so is found through the controller library's run path."""
    from pushslider_cg import build

    assert build.main(["--path", "controller-hpipm"]) == 0
    folder = Path(capsys.readouterr().out.strip())
    (tmp_path / "my_ctrl.c").write_text(USER_PROGRAM)
    cmd = build.controller_link_line(folder).split() + ["-Wall", "-Wextra", "-Werror", "-o", "my_ctrl"]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    run = subprocess.run([str(tmp_path / "my_ctrl")], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0 and run.stdout.startswith("family "), (run.returncode, run.stdout, run.stderr)


@pytest.mark.slow
def test_the_chain_builds_from_an_empty_cache(tmp_path, monkeypatch):
    root = tmp_path / "cache"
    trusted_build.make_private_dirs(root)
    monkeypatch.setenv("PUSHSLIDER_CG_BUILD", str(root))
    with CFOMController(qp_solver="hpipm") as c:
        assert c.folder.parent.parent == root and c.folder.name.startswith("controller-hpipm-")
        st, ticks, _ = closed_loop_ticks("line", settings=MPCSettings())
        r = c.replay(ticks[:20])
    assert np.all(r["status"] == 1)
    assert any(p.name.startswith("hpipm-") for p in root.iterdir())
    assert oct(c.folder.stat().st_mode & 0o777) == "0o700"
    again = controller_codegen.ensure(qp_solver="hpipm")  # idempotent: current, not rebuilt
    assert again == c.folder and controller_codegen.is_current(again, MPCSettings(), dict(
        FOMController(SliderParams(), MPCSettings()).families), None, "hpipm")


@pytest.mark.slow
@needs_valgrind
def test_valgrind_finds_no_errors_or_leaks_in_the_harness(runs, harness, tmp_path):
    st, ticks = runs["targets"]
    path = write_ticks(tmp_path / "v.ticks", ticks[40:60], SliderParams(), st)
    for args in (["replay", str(path)], ["--threads", "2", "line", "0.3"]):
        proc = subprocess.run(["valgrind", "--error-exitcode=1", "--leak-check=full", "--errors-for-leak-kinds=all",
                               "--fair-sched=yes", "-q", str(harness), *args], capture_output=True, text=True,
                              timeout=600, env={**os.environ})
        assert proc.returncode == 0, (args, proc.stderr[-3000:])
        assert "tick " in proc.stdout or "final " in proc.stdout
