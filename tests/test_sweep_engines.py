"""Sweep engines: the same rows on local processes, a LocalCluster and a separately started Dask
cluster; a killed worker costs only its runs in flight; an interrupted sweep resumes to the
same runs.csv.  The Dask cluster of these tests listens on 127.0.0.1 only."""
import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pushslider_cg import sweep
from pushslider_cg.sweeps import engines as sweep_engines
from pushslider_cg.sweeps import rows as sweep_rows

REPO = Path(__file__).resolve().parent.parent
N = 16  # runs of the reference sweep; smaller sweeps are its first runs (run i's conditions do not depend on N)
TINY = ["--seed", "5", "--set", "scenario.duration=2.4", "--perturb-max", "0", "0.01", "15", "0.005",
        "--noise-std", "0", "0.0003", "0.3", "0", "--quiet", "--no-plot"]

pytestmark = pytest.mark.slow  # starts interpreters and Dask clusters: ~50 s



def deterministic(path: Path) -> list[dict]:
    """Every column but the wall times, in file order."""
    rows = list(csv.DictReader(path.open(newline="")))
    return [{k: v for k, v in r.items() if k not in sweep_rows.TIMING_FIELDS} for r in rows]


def sweep_cmd(out: Path, *args) -> list[str]:
    return [sys.executable, "-m", "pushslider_cg.sweep", *TINY, "--out", str(out), *args]


def run_sweep(out: Path, *args, timeout=120) -> subprocess.CompletedProcess:
    p = subprocess.run(sweep_cmd(out, *args), capture_output=True, text=True, cwd=REPO, timeout=timeout)
    assert p.returncode == 0, p.stderr
    return p


def rows_in(path: Path) -> int:
    try:
        return max(0, path.read_bytes().count(b"\n") - 1)
    except FileNotFoundError:
        return 0


def wait_for_rows(path: Path, n: int, proc: subprocess.Popen, timeout=60) -> int:
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end:
        k = rows_in(path)
        if k >= n:
            return k
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.02)
    raise AssertionError(f"fewer than {n} rows in {path} after {timeout} s")


def kill_group(proc: subprocess.Popen) -> None:
    """SIGKILL a process started with start_new_session and everything it started."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait(timeout=10)


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> list[dict]:
    """The rows of an N-run sweep on the default engine (two local worker processes)."""
    out = tmp_path_factory.mktemp("reference")
    run_sweep(out, "--runs", str(N), "--workers", "2")
    rows = deterministic(out / "runs.csv")
    assert [int(r["run"]) for r in rows] == list(range(N)) and all(r["error"] == "" for r in rows)
    assert len({r["final_error_y_mm"] for r in rows}) > N // 2  # the runs differ: a real comparison
    return rows


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """A Dask scheduler and two single-threaded workers, each its own process (group) on 127.0.0.1."""
    distributed = pytest.importorskip("distributed")
    d = tmp_path_factory.mktemp("cluster")
    cli = [sys.executable, "-m"]
    procs = [subprocess.Popen([*cli, "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
                               # its HTTP routes would otherwise listen on 0.0.0.0
                               "--no-dashboard", "--dashboard-address", "127.0.0.1:0",
                               "--scheduler-file", str(d / "scheduler.json")],
                              stdout=subprocess.DEVNULL, stderr=(d / "scheduler.log").open("w"),
                              start_new_session=True, cwd=REPO)]
    try:
        t_end, address = time.monotonic() + 30, None
        while address is None:  # the scheduler writes its address once it listens
            try:
                address = json.loads((d / "scheduler.json").read_text())["address"]
            except (FileNotFoundError, json.JSONDecodeError, KeyError):
                assert time.monotonic() < t_end and procs[0].poll() is None, (d / "scheduler.log").read_text()
                time.sleep(0.05)
        assert address.startswith("tcp://127.0.0.1:")
        workers = [subprocess.Popen([*cli, "distributed.cli.dask_worker", address, "--host", "127.0.0.1",
                                     "--nthreads", "1", "--no-dashboard", "--dashboard-address", "127.0.0.1:0",
                                     "--name", f"w{i}"],
                                    stdout=subprocess.DEVNULL, stderr=(d / f"worker{i}.log").open("w"),
                                    start_new_session=True, cwd=REPO) for i in range(2)]
        procs += workers
        with distributed.Client(address, timeout=20) as c:
            c.wait_for_workers(2, timeout=60)
        yield address, workers
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in reversed(procs):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                kill_group(p)


# ----------------------------------------------------------------------------
def test_same_rows_on_processes_a_local_cluster_and_a_separate_dask_cluster(tmp_path, reference, cluster):
    address, _ = cluster
    n = 8
    local = run_sweep(tmp_path / "local", "--runs", str(n), "--engine", "dask", "--workers", "2")
    assert "2 workers (2 threads) of a local Dask cluster" in local.stderr
    remote = run_sweep(tmp_path / "remote", "--runs", str(n), "--engine", "dask", "--scheduler", address)
    assert f"2 workers (2 threads) of the Dask cluster at {address}" in remote.stderr
    for out in ("local", "remote"):
        assert deterministic(tmp_path / out / "runs.csv") == reference[:n], out
        agg = json.loads((tmp_path / out / "aggregate.json").read_text())
        assert agg["runs"] == n and agg["options"]["engine"] == "dask"
        assert agg["success"]["count"] == sum(r["success"] == "True" for r in reference[:n])


def test_a_run_that_raises_on_dask_is_one_error_row(cluster):
    address, _ = cluster
    tasks = [[("run", 0)], [("run", 1)], 2, [("run", 3)]]  # dict(2) raises TypeError on the worker
    with sweep_engines.DaskEngine(2, scheduler=address) as engine:
        rows = list(engine.imap_unordered(dict, tasks, _lost))
    assert sorted(r["run"] for r in rows) == [0, 1, 2, 3]
    assert [r for r in rows if r["run"] == 2] == [{"run": 2, "lost": "TypeError: 'int' object is not iterable"}]


def test_a_killed_dask_worker_costs_only_its_runs_in_flight(tmp_path, reference, cluster):
    address, workers = cluster  # this test kills a worker of the module's cluster: keep it the last Dask test
    out = tmp_path / "kill"
    p = subprocess.Popen(sweep_cmd(out, "--runs", str(N), "--engine", "dask", "--scheduler", address),
                         cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        at_kill = wait_for_rows(out / "runs.csv", 3, p)
        kill_group(workers[0])  # the worker and its nanny: a lost node
        _, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    assert at_kill < N - 4  # it died mid-sweep, with runs left for it
    rows = deterministic(out / "runs.csv")
    assert rows == reference  # every row once, nothing lost, no error rows, the same values


def test_a_killed_pool_worker_costs_only_its_runs_in_flight(tmp_path, reference):
    psutil = pytest.importorskip("psutil")
    out = tmp_path / "kill"
    p = subprocess.Popen(sweep_cmd(out, "--runs", str(N), "--workers", "2"), cwd=REPO,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        at_kill = wait_for_rows(out / "runs.csv", 3, p)
        pool = [c for c in psutil.Process(p.pid).children() if "spawn_main" in " ".join(c.cmdline())]
        assert len(pool) == 2
        pool[0].kill()
        _, err = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    assert at_kill < N - 4
    assert "runs resubmitted after a worker process died" in err
    assert deterministic(out / "runs.csv") == reference


def test_an_interrupted_sweep_resumes_to_the_same_runs_csv(tmp_path, reference):
    out = tmp_path / "resumed"
    p = subprocess.Popen(sweep_cmd(out, "--runs", str(N), "--workers", "2"), cwd=REPO, start_new_session=True,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wait_for_rows(out / "runs.csv", 5, p)
    finally:
        kill_group(p)  # SIGKILL: no clean-up of any kind
    first = (out / "runs.csv").read_bytes()
    kept = first.splitlines(keepends=True)[1:]
    assert 5 <= len(kept) < N
    with (out / "runs.csv").open("ab") as f:  # as if killed while writing a row
        f.write(b"15,123,0,0.00")
    again = run_sweep(out, "--runs", str(N), "--workers", "2", "--resume")
    assert f"{N} runs ({len(kept)} already in runs.csv)" in again.stderr
    final = (out / "runs.csv").read_bytes()
    assert all(line in final for line in kept)  # the first session's rows, wall times included: not rerun
    assert deterministic(out / "runs.csv") == reference
    agg = json.loads((out / "aggregate.json").read_text())
    assert agg["runs"] == N and agg["success"]["count"] == sum(r["success"] == "True" for r in reference)


# ----------------------------------------------------------------------------
def test_resume_refuses_another_design_or_a_folder_without_a_sweep(tmp_path, capsys):
    args = [*TINY, "--runs", "1", "--workers", "1", "--out", str(tmp_path / "s")]
    assert sweep.main(args) == 0
    capsys.readouterr()
    assert sweep.main([*args, "--resume", "--seed", "6"]) == 2
    err = capsys.readouterr().err
    assert "seed 6 (the sweep has 5)" in err and err.count("\n") == 1, err
    assert sweep.main([*args, "--resume", "--set", "scenario.duration=2"]) == 2
    assert "base_config.scenario.duration 2.0 (the sweep has 2.4)" in capsys.readouterr().err
    assert sweep.main([*TINY, "--runs", "1", "--resume", "--out", str(tmp_path / "none")]) == 2
    assert "holds no sweep to continue" in capsys.readouterr().err
    assert sweep.main([*args, "--resume"]) == 0  # same design, nothing left to run: just the aggregate


def test_dask_engine_without_distributed_says_what_to_install(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed -> ImportError
    assert sweep.main([*TINY, "--runs", "1", "--engine", "dask", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err == f"error: {sweep_engines.DASK_MISSING}\n"
    assert "pip install 'pushslider_cg[dask]'" in err and not (tmp_path / "o").exists()


@pytest.mark.parametrize("args,needle", [
    (["--engine", "ray"], "--engine must be one of processes, dask, got 'ray'"),
    (["--scheduler", "tcp://127.0.0.1:8786"], "--scheduler tcp://127.0.0.1:8786 needs --engine dask"),
])
def test_bad_engine_options_exit_2(args, needle, tmp_path, capsys):
    assert sweep.main([*TINY, "--runs", "1", *args, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1


def test_a_worker_version_mismatch_names_both_versions():
    sweep_engines.check_worker_versions("0.1.0", {"tcp://127.0.0.1:1": "0.1.0"})
    with pytest.raises(ValueError, match=r"tcp://127.0.0.1:2 has pushslider_cg 0.0.9, this sweep runs 0.1.0"):
        sweep_engines.check_worker_versions("0.1.0", {"tcp://127.0.0.1:1": "0.1.0", "tcp://127.0.0.1:2": "0.0.9"})
    assert sweep_engines._remote_version()() == sweep_engines.__version__


# ----------------------------------------------------------------------------
# the process pool's recovery, with run functions that kill their worker
def _lost(task, message):
    return {"run": task if isinstance(task, int) else task[0], "lost": message}


def _die_on_2(task):
    if task == 2:
        os._exit(9)
    time.sleep(0.02)
    return {"run": task}


def _die_once_on_1(task):
    run, marker = task
    if run == 1 and not os.path.exists(marker):
        open(marker, "w").close()
        os._exit(9)
    time.sleep(0.02)
    return {"run": run}


def test_pool_reruns_the_runs_of_a_dead_worker_once_and_gives_up_on_a_run_that_always_kills_it(tmp_path):
    with sweep_engines.ProcessPoolEngine(2) as engine:
        rows = list(engine.imap_unordered(_die_once_on_1, [(i, str(tmp_path / "died")) for i in range(6)], _lost))
    assert sorted(r["run"] for r in rows) == list(range(6)) and not any("lost" in r for r in rows)
    assert engine.resubmitted >= 1

    with sweep_engines.ProcessPoolEngine(2, max_attempts=2) as engine:
        rows = list(engine.imap_unordered(_die_on_2, range(6), _lost))
    assert sorted(r["run"] for r in rows) == list(range(6))  # every run once, the killer too
    assert [r for r in rows if "lost" in r] == [
        {"run": 2, "lost": "WorkerDied: the worker process died 2 times while running this run"}]


def test_runs_csv_is_cut_at_its_last_full_line_checked_and_sorted_with_one_row_per_run(tmp_path):
    path = tmp_path / "runs.csv"
    with sweep_rows.RowWriter(path) as w:
        for run, ok in ((2, True), (0, False), (2, False), (1, True)):  # finish order, run 2 twice
            w.write({"run": run, "success": ok, "stop_reason": "line one\nline two", "wall_s": 0.5 + run})
    whole = path.read_bytes()
    with path.open("ab") as f:
        f.write(b"3,99,0")  # killed mid-row
    assert sweep_rows.finished_runs(path, 3) == ({0, 1, 2}, 1)  # run 2 counted once, as first written (succeeded)
    assert path.read_bytes() == whole
    with pytest.raises(ValueError, match=r"line 2 of .* is not a row of this sweep \(2 runs\)"):
        sweep_rows.finished_runs(path, 2)
    sweep_rows.sort_rows(path)
    rows = sweep_rows.read_rows(path)
    assert [(r["run"], r["success"], r["wall_s"]) for r in rows] == [(0, False, 0.5), (1, True, 1.5), (2, True, 2.5)]
    assert rows[0]["stop_reason"] == "line one line two" and rows[0]["error"] is None


def test_a_run_that_keeps_killing_its_dask_worker_is_one_error_row_not_retried_forever():
    pytest.importorskip("distributed")
    tasks = [signal.SIGCHLD] * 5 + [signal.SIGKILL]  # raise_signal(SIGCHLD) is harmless, SIGKILL kills the worker
    with sweep_engines.DaskEngine(2) as engine:  # LocalCluster: a task may see max_attempts worker deaths
        rows = list(engine.imap_unordered(signal.raise_signal, tasks, lambda t, m: {"task": int(t), "lost": m}))
    assert rows.count(None) == 5 and len(rows) == 6
    (lost,) = [r for r in rows if r is not None]
    assert lost["task"] == signal.SIGKILL and lost["lost"].startswith("WorkerDied: the Dask workers running this run")
    assert "KilledWorker" in lost["lost"] and f"on {sweep_engines.MAX_ATTEMPTS} different workers" in lost["lost"], lost



def test_a_mujoco_sweep_gives_the_same_rows_on_dask_as_on_local_processes(tmp_path):
    """Issue 20: the MuJoCo plant's sweeps run on the Dask engine too, run for run as on the
    default engine (both supports drawn, mu_p and m mismatched)."""
    pytest.importorskip("distributed")
    pytest.importorskip("mujoco")
    args = ["--runs", "4", "--workers", "2", "--set", "plant.engine=mujoco", "--supports", "corners,uniform",
            "--mu-p-mismatch", "0.3", "--m-mismatch", "0.3", "--set", "scenario.duration=1.5"]
    run_sweep(tmp_path / "procs", *args, timeout=300)
    run_sweep(tmp_path / "dask", *args, "--engine", "dask", timeout=300)
    a, b = deterministic(tmp_path / "procs" / "runs.csv"), deterministic(tmp_path / "dask" / "runs.csv")
    assert a == b and len(a) == 4 and all(r["error"] == "" for r in a)
    assert all(r["plant"].startswith("mujoco") for r in a), {r["plant"] for r in a}
    assert len({r["plant_mu_p"] for r in a}) == 4  # the mismatches drawn per run: a real comparison
