"""The whole Family-of-Modes tick in C (controller_codegen + OSQP code generation).

* agreement: the C harness (built here with gcc from the generated folder's Makefile)
  replays every tick of a Python closed-loop `line` and `targets` run; u_0 must equal
  the Python runtime's (FOMController, same OSQP settings) to 1e-5 m/s, same family;
* closed loops: the C controller driven through ctypes around the Python plant, and the
  C plant + C controller of the harness, both complete the `line` scenario;
* fallback, run-time settings, instance isolation, errors, no allocation, valgrind;
* n_threads >= 2 (the families solved in parallel by a pthread pool): every replayed tick
  of `line` and `targets` bit-identical to the serial tick, the pool's lifetime (init /
  pscg_fom_free), valgrind memcheck and helgrind (no race) with worker threads;
* the C tick time next to the Python tick time, measured on the same ticks.
"""
import ctypes
import gc
import json
import re
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from pushslider_cg.embedded import controller_codegen
from pushslider_cg.simulation import plant, scenarios, simulate
from pushslider_cg.bench_c import closed_loop_ticks, python_tick_times, stats_ms
from pushslider_cg.embedded.ccontroller import CFOMController, write_ticks
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.simulation.simulate import RunLog, Tick

REPO = Path(__file__).resolve().parent.parent

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is needed to build the C controller")
needs_make = pytest.mark.skipif(shutil.which("make") is None, reason="make not installed")
needs_valgrind = pytest.mark.skipif(shutil.which("valgrind") is None,
                                    reason="valgrind not installed (CI installs it; apt-get install valgrind)")
U_TOL = 1e-5  # m/s


@pytest.fixture(scope="module")
def folder():
    return controller_codegen.ensure()


class KeepingResults:
    """A controller that keeps what it answered, tick by tick."""

    def __init__(self, inner):
        self.inner, self.settings, self.results = inner, inner.settings, []

    def control(self, x0, Xs, Us):
        self.results.append(self.inner.control(x0, Xs, Us))
        return self.results[-1]


@pytest.fixture(scope="module")
def python_runs():
    """One Python closed-loop run per scenario: {name: (settings, ticks, summary, family names, the
    FOMController's result for each tick)}. The results are those of a fresh FOMController given these
    ticks in order, which is what a replay of them computed again (bit for bit: ~1.5 s saved)."""
    out = {}
    for name in ("line", "targets"):
        settings = MPCSettings(v_t_max=0.3) if name == "targets" else MPCSettings()  # closed_loop_ticks' own
        keep = KeepingResults(FOMController(SliderParams(), settings))
        st, ticks, summary = closed_loop_ticks(name, settings=settings, controller=keep)
        assert len(keep.results) == len(ticks)
        out[name] = (st, ticks, summary, list(keep.inner.families), keep.results)
    return out


@pytest.fixture(scope="module")
def runs(python_runs):
    """The ticks of one Python closed-loop run per scenario: {name: (settings, ticks, summary)}."""
    return {name: r[:3] for name, r in python_runs.items()}


@pytest.fixture(scope="module")
def harness(folder, tmp_path_factory):
    """The harness, built with gcc by the generated folder's own Makefile (in a copy)."""
    if shutil.which("make") is None:
        return folder / controller_codegen.HARNESS  # built by controller_codegen.build (gcc)
    d = tmp_path_factory.mktemp("ctrl") / "controller"
    shutil.copytree(folder, d, ignore=shutil.ignore_patterns("obj", "*.so", controller_codegen.HARNESS))
    proc = subprocess.run(["make", "-C", str(d), "-j2", "CC=gcc"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-4000:]
    own = [line for line in proc.stdout.splitlines() if re.search(r"pscg_fom(_tables|_harness|_bench)?\.c|pscg_model\.c", line)]
    assert own and all("-std=c99 -Wall -Wextra -Werror" in line and "-pthread" in line for line in own)
    return d / controller_codegen.HARNESS


def parse_harness(text: str) -> list:
    out = []
    for line in text.splitlines():
        if not line.startswith("tick "):
            continue
        t = line.split()
        i = t.index("cost")
        nf = t.index("status") - i - 1
        out.append({"family": int(t[3]), "fallback": int(t[5]), "u": np.array([float(t[7]), float(t[8])]),
                    "cost": [float(v) for v in t[i + 1:i + 1 + nf]],
                    "status": [int(v) for v in t[i + 2 + nf:i + 2 + 2 * nf]]})
    return out


def test_generated_folder_is_self_contained_and_ignored(folder):
    rec = json.loads((folder / "controller.json").read_text())
    assert rec["families"] == ["M1", "M2", "M3"]
    assert rec["gather_check"]["max_abs_diff"] <= 1e-15
    for f in ("pscg_fom.h", "pscg_fom.c", "pscg_fom_config.h", "pscg_fom_tables.c", "pscg_model.c", "pscg.h",
              "Makefile", "osqp/osqp_configure.h", "osqp/src/osqp_api.c"):
        assert (folder / f).exists(), f
    for i in range(3):
        assert (folder / "osqp" / f"pscg_fom_f{i}_workspace.c").exists()
    # OSQP's generated sources live in the git-ignored build folder, not in generated/
    assert not list((REPO / "generated").glob("*workspace*")) and not (REPO / "generated" / "osqp").exists()
    if shutil.which("git") and (REPO / ".git").exists():
        rel = folder.resolve().relative_to(REPO) if folder.resolve().is_relative_to(REPO) else None
        if rel is not None:
            assert subprocess.run(["git", "-C", str(REPO), "check-ignore", "-q", str(rel)]).returncode == 0


def test_library_exports_one_prefix_and_allocates_nothing(folder):
    lib = folder / controller_codegen.LIBRARY
    if shutil.which("nm") is None:
        pytest.skip("nm not installed")
    defined = subprocess.run(["nm", "-D", "--defined-only", str(lib)], capture_output=True, text=True).stdout.split()
    exported = [s for s in defined[2::3]]
    assert exported and all(s.startswith("pscg_") for s in exported), exported
    # the controller's API and the model functions of pscg.h (a user's program links only -lpscg_fom)
    assert {"pscg_fom_tick", "pscg_hybrid", "pscg_linearize"} <= set(exported)
    undefined = subprocess.run(["nm", "-D", "--undefined-only", str(lib)], capture_output=True, text=True).stdout
    assert not re.search(r"\b(malloc|calloc|realloc|free)\b", undefined), undefined


def test_harness_agrees_with_the_python_runtime_on_line_and_targets(python_runs, harness, tmp_path):
    slider = SliderParams()
    for name, (settings, ticks, summary, names, want) in python_runs.items():
        assert summary["success"], (name, summary)
        path = write_ticks(tmp_path / f"{name}.ticks", ticks, slider, settings)
        proc = subprocess.run([str(harness), "replay", str(path)], capture_output=True, text=True, timeout=60)
        assert proc.returncode == 0, proc.stderr
        got = parse_harness(proc.stdout)
        assert len(got) == len(want) == len(ticks) > 100
        worst = 0.0
        for k, (g, w) in enumerate(zip(got, want)):
            fam = names[g["family"]] if g["family"] >= 0 else None
            assert fam == w.family, (name, k, fam, w.family, g["cost"], w.costs)
            worst = max(worst, np.abs(g["u"] - w.u).max())
            assert np.abs(g["u"] - w.u).max() <= U_TOL, (name, k, g["u"], w.u)
            solved = [g["status"][i] == 1 for i in range(len(names))]
            assert solved == [w.statuses[n] == "solved" for n in names], (name, k)
            for i, n in enumerate(names):
                if solved[i]:
                    assert g["cost"][i] == pytest.approx(w.costs[n], rel=1e-4, abs=1e-9)
        print(f"\n{name}: {len(ticks)} ticks, max |u_C - u_Python| = {worst:.2e} m/s")


def test_c_closed_loop_through_ctypes_completes_line(runs):
    settings = runs["line"][0]
    c = CFOMController(settings=settings)
    sc = scenarios.make_scenario("line")
    log = simulate.run_closed_loop(sc, c, plant.Plant())
    s = simulate.summarize(log, sc, "fom-c", "osqp-codegen")
    assert s["success"], s
    assert s["fallbacks"] == 0
    py = runs["line"][2]  # the Python controller's run of the same scenario
    assert s["final_error"]["y"] == pytest.approx(py["final_error"]["y"], abs=1e-5)
    assert s["ticks"] == py["ticks"]


def test_c_plant_and_c_controller_complete_line(harness):
    proc = subprocess.run([str(harness), "line", "6"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    sc = scenarios.make_scenario("line")
    log = RunLog("line")
    for line in proc.stdout.splitlines():
        t = line.split()
        if t[0] == "step":
            x = np.array([float(v) for v in t[5:9]])
            u = np.array([float(v) for v in t[10:12]])
            fam = int(t[13])
            log.ticks.append(Tick(float(t[3]), x, u, f"M{fam + 1}" if fam >= 0 else "fallback", "?", 0.0, {}))
        elif t[0] == "event":
            log.events.append((float(t[3]), "perturbation"))
        elif t[0] == "final":
            log.final_t = float(t[2])
            log.final_state = np.array([float(v) for v in t[4:8]])
            sc.perturbed_at = float(t[9]) if float(t[9]) >= 0 else None
            log.contact_lost = t[11] == "1"
    assert len(log.ticks) == 200 and sc.perturbed_at is not None
    s = simulate.summarize(log, sc, "fom-c", "osqp-codegen")
    assert s["success"], s


def test_fallback_matches_fom_py():
    """No family can keep |p_y| <= p_y_max from this contact: both fall back the same way."""
    settings = MPCSettings(p_y_max=0.001)
    c, py = CFOMController(settings=settings), FOMController(settings=settings)
    N, h = settings.N, settings.h
    Xs = np.zeros((4, N + 1))
    Xs[0] = 0.05 * h * np.arange(N + 1)
    Us = np.zeros((2, N))
    Us[0] = 0.05
    good, bad = np.array([0.0, 0.003, np.radians(4.0), 0.0003]), np.array([0.0, 0.0, 0.0, 0.02])
    for x0, expect in ((bad, "v_n_min straight"), (good, None), (bad, "previous plan"), (bad, "previous plan")):
        a, b = py.control(x0, Xs, Us), c.control(x0, Xs, Us)
        assert b.fallback == a.fallback == expect
        assert b.family == a.family
        assert np.abs(a.u - b.u).max() <= U_TOL
    assert np.allclose(c.plan(), py._last_plan, atol=U_TOL)
    # the plan changes from step to step, so replaying the wrong step would show
    assert np.abs(np.diff(py._last_plan[:, :3], axis=1)).min() > 10 * U_TOL


def test_run_time_settings_are_honoured(runs):
    """h, bounds, epsilon and the slider are inputs of the C controller, not generated in."""
    slider = SliderParams(mu_p=0.2)
    settings = MPCSettings(h=0.025, v_n_min=0.01, v_n_max=0.08, v_t_max=0.05, p_y_max=0.02, epsilon=0.003)
    c, py = CFOMController(slider, settings), FOMController(slider, settings)
    _, ticks, _ = runs["line"]
    assert c.folder == controller_codegen.default_dir()  # the same build serves every run-time setting
    for x0, Xs, Us in ticks[40:70]:
        a, b = py.control(x0, Xs, Us), c.control(x0, Xs, Us)
        assert a.family == b.family
        assert np.abs(a.u - b.u).max() <= U_TOL


def test_instances_are_independent(runs):
    settings, ticks, _ = runs["line"]
    a, b = CFOMController(settings=settings), CFOMController(settings=settings)
    alone = CFOMController(settings=settings)
    ref = [alone.control(*t).u for t in ticks[40:60]]
    for k, t in enumerate(ticks[40:60]):
        ra = a.control(*t)
        b.control(*ticks[0])  # interleaved ticks of another controller
        assert np.array_equal(ra.u, ref[k])


def test_errors_are_reported(runs):
    c = CFOMController()
    _, ticks, _ = runs["line"]
    x0, Xs, Us = ticks[0]
    with pytest.raises(ValueError, match="finite"):
        c.control([0, 0, np.nan, 0], Xs, Us)
    lib, P = c._lib, ctypes.POINTER(ctypes.c_double)
    bad = np.array([0, 0, np.nan, 0.0])
    Xf, Uf = np.ascontiguousarray(Xs.ravel(order="F")), np.ascontiguousarray(Us.ravel(order="F"))
    r = c._Result()
    assert lib.pscg_fom_tick(c._mem, bad.ctypes.data_as(P), Xf.ctypes.data_as(P), Uf.ctypes.data_as(P),
                             ctypes.byref(r)) == -2
    s = c._csettings.__class__.from_buffer_copy(c._csettings)
    s.v_n_min = 0.5  # > v_n_max
    assert lib.pscg_fom_set_settings(c._mem, ctypes.byref(s)) == -3
    other = ctypes.create_string_buffer(c.struct_bytes)  # a second struct claims the workspaces
    assert lib.pscg_fom_init(other, ctypes.byref(c._csettings)) == 0
    assert lib.pscg_fom_tick(c._mem, x0.ctypes.data_as(P), Xf.ctypes.data_as(P), Uf.ctypes.data_as(P),
                             ctypes.byref(r)) == -6


@pytest.mark.slow
@needs_valgrind
def test_valgrind_finds_no_errors_or_leaks_in_the_harness(runs, harness, tmp_path):
    settings, ticks, _ = runs["line"]
    path = write_ticks(tmp_path / "v.ticks", ticks[40:70], SliderParams(), settings)  # the perturbation
    for args in (["replay", str(path)], ["line", "0.3"], ["--threads", "2", "replay", str(path)],
                 ["--threads", "2", "line", "0.3"]):
        proc = subprocess.run(["valgrind", "--error-exitcode=1", "--leak-check=full", "--errors-for-leak-kinds=all",
                               "--fair-sched=yes", "-q", str(harness), *args], capture_output=True, text=True,
                              timeout=300)
        assert proc.returncode == 0, (args, proc.stderr[-3000:])
        assert "tick " in proc.stdout or "final " in proc.stdout


def worker_solves(text: str) -> int:
    m = re.search(r"worker_solves (\d+)", text)
    assert m, text[-500:]
    return int(m.group(1))


@pytest.mark.slow
@needs_valgrind
def test_helgrind_finds_no_race_with_worker_threads(runs, harness, tmp_path):
    """The families solved concurrently: helgrind (happens-before) reports no race, and the
    workers did solve families (--fair-sched makes valgrind interleave the threads)."""
    settings, ticks, _ = runs["line"]
    path = write_ticks(tmp_path / "h.ticks", ticks[40:70], SliderParams(), settings)
    for args in (["--threads", "2", "replay", str(path)], ["--threads", "3", "line", "0.3"]):
        proc = subprocess.run(["valgrind", "--tool=helgrind", "--fair-sched=yes", "--error-exitcode=1", "-q",
                               str(harness), *args], capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, (args, proc.stderr[-3000:])
        assert "Possible data race" not in proc.stderr
        assert worker_solves(proc.stdout) > 0, args


def as_bits(a):
    a = np.ascontiguousarray(a)
    return a.view(np.int64) if a.dtype == np.float64 else a


@pytest.mark.slow
def test_parallel_ticks_are_bit_identical_to_serial(runs, harness, tmp_path):
    """n_threads 2 and 3 reproduce every replayed tick of the serial controller bit for bit
    (u, costs, statuses, iterations, polish, the final plan), through ctypes and through the
    harness, and in closed loop."""
    slider = SliderParams()
    for name, (settings, ticks, _) in runs.items():
        # Fresh controllers (each a private copy of the library), then a second replay of each
        # after pscg_fom_init, the pool kept running.  (A re-initialised controller is compared
        # with an equally re-initialised one: init restarts OSQP's iterates and rho, not the
        # rounding its unscale / rescale of the data has accumulated, so a second replay
        # differs from the first by rounding.)
        ctrls = {nt: CFOMController(slider, settings, n_threads=nt) for nt in (1, 2, 3)}
        for rep in range(2):
            ref = ctrls[1].replay(ticks)
            for nt in (2, 3):
                got = ctrls[nt].replay(ticks)
                for key, want in ref.items():
                    assert np.array_equal(as_bits(got[key]), as_bits(want)), (name, nt, rep, key)
        for c in ctrls.values():
            c.close()
        path = write_ticks(tmp_path / f"{name}.ticks", ticks, slider, settings)
        out = {}
        for nt in (1, 2):
            proc = subprocess.run([str(harness), "--threads", str(nt), "replay", str(path)], capture_output=True,
                                  text=True, timeout=60)
            assert proc.returncode == 0, proc.stderr
            out[nt] = [line for line in proc.stdout.splitlines() if line.startswith("tick ")]
            print(f"\n{name}: n_threads {nt}: worker threads solved {worker_solves(proc.stdout)} family QPs")
        assert out[1] == out[2] and len(out[1]) == len(ticks)
    sc, logs = scenarios.make_scenario("line"), {}
    for nt in (1, 2):
        with CFOMController(slider, runs["line"][0], n_threads=nt) as c:
            logs[nt] = simulate.run_closed_loop(sc, c, plant.Plant(slider))
    assert len(logs[1].ticks) == len(logs[2].ticks) == runs["line"][2]["ticks"]
    for a, b in zip(logs[1].ticks, logs[2].ticks):
        assert np.array_equal(as_bits(a.u), as_bits(b.u)) and np.array_equal(as_bits(a.x), as_bits(b.x))


def test_thread_count_is_validated_and_the_pool_is_released(runs):
    for bad in (0, 4, 1.5):
        with pytest.raises(ValueError, match="n_threads"):
            CFOMController(n_threads=bad)
    # Other tests' controllers (and their worker threads) must not be collected while we
    # count threads: collect them now and keep the collector off until the end.
    gc.collect()
    gc.disable()
    try:
        tasks = Path("/proc/self/task")
        count = (lambda: len(list(tasks.iterdir()))) if tasks.exists() else (lambda: 0)
        before = count()
        c = CFOMController(n_threads=3)
        assert count() - before == (2 if tasks.exists() else 0)  # two workers, started at init
        lib = c._lib
        s = c._csettings.__class__.from_buffer_copy(c._csettings)
        s.n_threads = 2
        assert lib.pscg_fom_set_settings(c._mem, ctypes.byref(s)) == -3  # n_threads is for init only
        s.n_threads = 4
        assert lib.pscg_fom_init(c._mem, ctypes.byref(s)) == -3
        x0, Xs, Us = runs["line"][1][45]
        u = c.control(x0, Xs, Us).u
        c.reset()  # same n_threads: the running pool is kept
        assert count() - before == (2 if tasks.exists() else 0)
        other = ctypes.create_string_buffer(c.struct_bytes)
        assert lib.pscg_fom_free(other) == -6  # not the owner: nothing done
        assert lib.pscg_fom_free(None) == -1
        c.close()
        assert count() == before  # joined
        with pytest.raises(RuntimeError, match="closed"):
            c.control(x0, Xs, Us)
        c.close()  # idempotent
        c.reset()  # reopens, restarts the pool
        assert count() - before == (2 if tasks.exists() else 0)
        assert np.array_equal(c.control(x0, Xs, Us).u, u)
        del c
        assert count() == before  # __del__ joins the workers
    finally:
        gc.enable()


@pytest.mark.slow
def test_c_tick_time_next_to_the_python_tick_time(runs, harness, tmp_path):
    """Same ticks, same run: the C tick (in C, clock_gettime; n_threads 1 and 2) and
    FOMController.control.  Recorded, not asserted (machine-dependent)."""
    report = {}
    for name, (settings, ticks, _) in runs.items():
        c_t = {}
        for nt in (1, 2):
            with CFOMController(settings=settings, n_threads=nt) as c:
                t0 = time.perf_counter()
                c_t[nt] = c.time_ticks(ticks, repeats=3)
                wall = time.perf_counter() - t0
            assert c_t[nt].shape == (3, len(ticks)) and np.all(np.isfinite(c_t[nt]))
            # the C clock is in seconds and times the ticks: together they are most of the
            # call's wall time (the rest: re-initialising the controller per replay), never more
            assert 0.5 * wall <= c_t[nt].sum() <= wall, (nt, c_t[nt].sum(), wall)
            assert np.all(c_t[nt] > 1e-6)  # a tick solves up to three QPs: not under a microsecond
        py_t = python_tick_times(ticks, SliderParams(), settings, repeats=1)
        report[name] = {"c_ms": stats_ms(c_t[1]), "c_2_threads_ms": stats_ms(c_t[2]), "python_ms": stats_ms(py_t)}
    out = controller_codegen.default_dir() / "tick_times.json"
    out.write_text(json.dumps(report, indent=2) + "\n")
    for name, r in report.items():
        print(f"\n{name}: C tick median {r['c_ms']['median']:.3f} ms, p99 {r['c_ms']['p99']:.3f} ms; "
              f"2 threads median {r['c_2_threads_ms']['median']:.3f} ms, p99 {r['c_2_threads_ms']['p99']:.3f} ms; "
              f"Python tick median {r['python_ms']['median']:.3f} ms, p99 {r['python_ms']['p99']:.3f} ms")


def test_the_documented_controller_snippet_compiles_strictly(folder, tmp_path):
    import re as _re

    snippets = _re.findall(r"```c\n(.*?)```", (REPO / "docs" / "embedding.md").read_text(), _re.S)
    snippet = next(s for s in snippets if "pscg_fom_tick" in s)
    head, body = snippet.split("\n", 1)
    statics = "\n".join(line for line in body.splitlines() if line.startswith("static "))
    rest = "\n".join(line for line in body.splitlines() if not line.startswith("static "))
    src = tmp_path / "ctrl_snippet.c"
    src.write_text(head + "\nstatic double x0[PSCG_NX], Xs[PSCG_NX * (PSCG_FOM_N + 1)], Us[PSCG_NU * PSCG_FOM_N];\n"
                   "static void apply(const double *u) { (void)u; }\n" + statics + "\nint main(void) {\n" + rest + "\n}\n")
    proc = subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", f"-I{folder}", "-c", str(src), "-o",
                           str(tmp_path / "s.o")], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_the_default_settings_are_the_projects_whoever_generated_the_folder(tmp_path):
    """The run-time settings are not part of a build's key, so the folder of the project's
    configuration is shared by callers with other bounds (the targets scenario's v_t_max = 0.3,
    another slider): pscg_fom_default_settings must not hand out the first caller's (it did: the
    documented C demo then pushed at v_t = 0.3 where the Python controller pushes at 0.1)."""
    out = tmp_path / "c"
    controller_codegen.generate(out, slider=SliderParams(c=0.05, mu_p=0.5), settings=MPCSettings(v_t_max=0.3, h=0.02))
    header = (out / "pscg_fom_config.h").read_text()
    d, s = MPCSettings(), SliderParams()
    for name, v in (("H", d.h), ("V_T_MAX", d.v_t_max), ("V_N_MAX", d.v_n_max), ("P_Y_MAX", d.p_y_max)):
        assert re.search(rf"#define PSCG_FOM_DEFAULT_{name} {re.escape(repr(v))}\n", header), name
    assert "#define PSCG_FOM_DEFAULT_SLIDER {" + ", ".join(repr(float(v)) for v in s.vector()) + "}" in header
