"""Ctrl-C (issue 27, item 2): OSQP's own SIGINT handler must not swallow an interrupt, an
interrupted solve is never used, and every long command exits 130 within about a second,
with one line and no traceback."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import osqp
import pytest
import scipy.sparse as sp

from pushslider_cg.mpc.solvers import osqp_backend
from pushslider_cg.mpc.solvers.osqp_backend import OSQPSolver, interrupted, raise_if_interrupted


def test_interrupted_status_raises():
    with pytest.raises(KeyboardInterrupt):
        raise_if_interrupted(int(osqp.SolverStatus.OSQP_SIGINT))
    raise_if_interrupted(int(osqp.SolverStatus.OSQP_SOLVED))  # no error


def test_interrupted_solve_is_never_a_result(monkeypatch):
    """An interrupted OSQP solve raises KeyboardInterrupt from OSQPSolver.solve (not a cost)."""
    s = OSQPSolver()
    s.setup(sp.eye(2, format="csc"), np.ones(2), sp.eye(2, format="csc"), -np.ones(2), np.ones(2))

    class Info:
        status_val, status, obj_val, iter, run_time = int(osqp.SolverStatus.OSQP_SIGINT), "interrupted", -1.0, 3, 0.0

    class Res:
        info, x = Info(), np.zeros(2)

    monkeypatch.setattr(s._solver, "solve", lambda **kw: Res())
    with pytest.raises(KeyboardInterrupt):
        s.solve()


@pytest.mark.slow  # a real SIGINT to a subprocess: seconds each
def test_a_sigint_caught_by_osqp_becomes_keyboard_interrupt():
    """A real SIGINT during a long OSQP solve: KeyboardInterrupt, whether OSQP saw it in its
    iterations or not (its flag, osqp_is_interrupted)."""
    assert osqp_backend._OSQP_INTERRUPTED is not None
    code = r'''
import os, signal, threading, numpy as np, scipy.sparse as sp
from pushslider_cg.mpc.solvers.osqp_backend import OSQPSolver
n = 3000
P = sp.random(n, n, density=0.01, random_state=1); P = (P @ P.T + sp.eye(n)).tocsc()
A = sp.random(n, n, density=0.01, random_state=2).tocsc()
s = OSQPSolver(eps=1e-12, max_iter=10**7, polish=False)
s.setup(P, np.random.default_rng(0).standard_normal(n), A, -np.ones(n), np.ones(n))
threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    r = s.solve()
    print("RESULT", r.status, r.cost)
except KeyboardInterrupt:
    print("INTERRUPTED")
'''
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert "INTERRUPTED" in p.stdout, (p.stdout, p.stderr)


def test_ignored_sigint_solves_again(monkeypatch):
    """In a process that ignores SIGINT (a sweep's worker) an interrupted solve is solved again."""
    monkeypatch.setattr(signal, "getsignal", lambda s: signal.SIG_IGN)
    assert interrupted(int(osqp.SolverStatus.OSQP_SIGINT)) is True


M = [sys.executable, "-m"]
COMMANDS = {
    "run": M + ["pushslider_cg.run", "--set", "scenario.duration=200", "--no-plots", "--quiet", "--out", "{out}"],
    "sweep-processes": M + ["pushslider_cg.sweep", "--runs", "400", "--workers", "2", "--no-plots", "--quiet",
                            "--out", "{out}"],
    "sweep-in-process": M + ["pushslider_cg.sweep", "--runs", "400", "--workers", "1", "--no-plots", "--quiet",
                             "--out", "{out}"],
    "compare": M + ["pushslider_cg.compare", "--scenario", "both", "--every", "1", "--quiet"],
    "bench": M + ["pushslider_cg.bench", "--scenarios", "line", "--solvers", "osqp,clarabel", "--reps", "50"],
}
SLOW = {"sweep-dask": M + ["pushslider_cg.sweep", "--runs", "400", "--workers", "2", "--engine", "dask",
                           "--no-plots", "--quiet", "--out", "{out}"]}


def _interrupt(cmd, tmp_path, after_s, group):
    cmd = [c.replace("{out}", str(tmp_path / "out")) for c in cmd]
    # SIGINT at its default in the child, as from a terminal: a test run started in the background
    # (no job control) inherits SIGINT ignored, and Python then never raises KeyboardInterrupt
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(after_s)  # well into the work loop
    assert p.poll() is None, p.communicate()
    t0 = time.monotonic()
    if group:  # as a terminal's Ctrl-C: the whole process group
        os.killpg(p.pid, signal.SIGINT)
    else:
        p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=10)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
    return p.returncode, time.monotonic() - t0, out, err


def _check(rc, dt, out, err):
    assert rc == 130, (rc, out[-500:], err[-2000:])
    assert "Traceback" not in err, err[-3000:]
    assert dt < 2.0, dt
    assert "interrupted" in err.splitlines()[-1], err


@pytest.mark.slow  # a real SIGINT to a subprocess: seconds each
@pytest.mark.parametrize("name", list(COMMANDS))
def test_sigint_exits_130(name, tmp_path):
    _check(*_interrupt(COMMANDS[name], tmp_path, 6.0, group=name.startswith("sweep")))


@pytest.mark.slow  # a real SIGINT to a subprocess: seconds each
def test_interrupted_sweep_resumes(tmp_path):
    _check(*_interrupt(COMMANDS["sweep-in-process"], tmp_path, 6.0, group=True))
    rows = (tmp_path / "out" / "runs.csv").read_text().splitlines()
    assert len(rows) > 1  # a header and the runs finished so far


@pytest.mark.slow
@pytest.mark.parametrize("group", [True, False])
def test_sigint_exits_130_dask(tmp_path, group):
    pytest.importorskip("distributed")
    _check(*_interrupt(SLOW["sweep-dask"], tmp_path, 12.0, group=group))
