"""Where the runs of a sweep execute: this process, local worker processes, or a Dask cluster.

Every engine has one interface, ``imap_unordered(fn, tasks, lost_row)``: it calls
``fn(task)`` for every task somewhere, and yields each result (a CSV row) as soon as it
finishes, in finish order.  It keeps only a few tasks in flight (about two per worker), so
the memory it holds does not grow with the number of runs.  ``fn`` is expected not to
raise (``sweep.run_one`` turns an exception into an error row); when a task cannot give a
row at all (``fn`` raised anyway, or the worker running it died ``MAX_ATTEMPTS`` times),
the engine yields ``lost_row(task, message)`` instead, once.

A worker that dies (killed process, lost node) costs only runs in flight: the process
pool notices the broken pool (the executor then stops every worker), restarts it and
resubmits the runs that were in flight; Dask's scheduler reschedules the dead worker's
runs on the remaining workers by itself.  A run whose worker keeps dying is
the run's fault, not the worker's: after ``MAX_ATTEMPTS`` deaths it becomes an error row.

Dask (the ``distributed`` package) is an optional extra: ``pip install 'pushslider_cg[dask]'``.

The link to a Dask cluster carries pickled code both ways, so it must be authenticated:
``tls://`` schedulers with the cluster's certificates (``dask_security``: ``--tls-ca-file``,
``--tls-cert``, ``--tls-key``, Dask's own CLI names, or ``distributed.comm.tls`` in Dask's
configuration), and a local cluster with temporary certificates (``--tls-local``:
``Security.temporary()``, needs ``cryptography``).  A plain ``tcp://`` scheduler that is not
on the loopback is used with a warning naming the risk (``link_warnings``).
"""
from __future__ import annotations

import collections
import contextlib
import ipaddress
import logging
import os
import multiprocessing as mp
import signal
import threading
import time
import uuid
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Callable, Iterable, Iterator

from .. import __version__

ENGINES = ("processes", "dask")
MAX_ATTEMPTS = 3  # a run is tried at most this often when its worker dies under it
DASK_MISSING = "--engine dask needs the distributed package: pip install 'pushslider_cg[dask]'"
TLS_FLAGS = "--tls-ca-file CA.pem --tls-cert CERT.pem [--tls-key KEY.pem]"


class EngineLost(RuntimeError):
    """The engine cannot go on (the Dask scheduler went away); the rows so far are kept."""


Task = object
Row = dict
LostRow = Callable[[Task, str], Row]


def check_worker_versions(local: str, remote: dict) -> None:
    """ValueError naming both versions when a worker runs another pushslider_cg than this process:
    the rows would silently come from other code."""
    bad = {w: v for w, v in remote.items() if v != local}
    if bad:
        worker, version = sorted(bad.items())[0]
        more = f" (and {len(bad) - 1} more workers)" if len(bad) > 1 else ""
        raise ValueError(f"Dask worker {worker} has pushslider_cg {version}, this sweep runs {local}{more}; "
                         f"install the same version on every worker")


def _remote_version() -> Callable[[], str]:
    """A function that reports a worker's pushslider_cg version.  It is nested, so Dask ships it
    by value: a worker without pushslider_cg (or with an older one lacking this module) still
    answers, instead of failing to unpickle it."""
    def version() -> str:
        try:
            import pushslider_cg
        except ImportError as e:
            return f"none ({e})"
        return getattr(pushslider_cg, "__version__", "unknown")
    return version


# ----------------------------------------------------------------------------
class InProcessEngine:
    """One worker: the runs execute in this process, one after the other."""

    name = "processes"

    def __init__(self):
        self.workers, self.resubmitted = 1, 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def describe(self) -> str:
        return "1 worker (this process)"

    def imap_unordered(self, fn, tasks: Iterable, lost_row: LostRow) -> Iterator[Row]:
        for t in tasks:
            try:
                yield fn(t)
            except Exception as e:  # noqa: BLE001 - fn should not raise; if it does, it is this run's row
                yield lost_row(t, f"{type(e).__name__}: {e}")


class ProcessPoolEngine:
    """``workers`` spawned processes (a clean interpreter each: nothing heavy is inherited).

    Exactly ``workers`` tasks are in flight, so when the pool breaks (a worker process died
    and the executor stopped all of them) the runs to resubmit are known.  Which of them
    killed it is not: if more than one was in flight they are retried one at a time, without
    blame, and a run that breaks the pool while it is alone in flight counts one attempt."""

    name = "processes"

    def __init__(self, workers: int, max_attempts: int = MAX_ATTEMPTS):
        self.workers, self.max_attempts = workers, max_attempts
        self.resubmitted = 0  # runs resubmitted after a worker died
        self._pool = None

    def __enter__(self):
        self._pool = self._new_pool()
        return self

    def __exit__(self, exc_type=None, *exc):
        self._shutdown(kill=exc_type is not None)
        return False

    def describe(self) -> str:
        return f"{self.workers} worker processes"

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"))

    def _shutdown(self, kill: bool = True) -> None:
        if self._pool is not None:
            if kill:  # an interrupted sweep or a broken pool must not wait for the runs in flight
                for p in list((self._pool._processes or {}).values()):
                    if p.is_alive():
                        p.terminate()
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def imap_unordered(self, fn, tasks: Iterable, lost_row: LostRow) -> Iterator[Row]:
        fresh = iter(tasks)
        suspects: collections.deque = collections.deque()  # in flight when the pool broke
        attempts: dict[int, int] = {}  # task number -> times its worker died under it, alone in flight
        pending: dict = {}  # future -> (task number, task)
        isolating = False  # a suspect runs alone
        counter = iter(range(1 << 62))

        def submit(item):
            pending[self._pool.submit(fn, item[1])] = item

        def fill():
            nonlocal isolating
            if isolating:
                return
            if suspects:
                if not pending:  # wait until the others are done, then try one suspect alone
                    submit(suspects.popleft())
                    isolating = True
                return
            while len(pending) < self.workers:
                t = next(fresh, _END)
                if t is _END:
                    return
                submit((next(counter), t))

        fill()
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            broken = False
            for fut in done:
                item = pending.pop(fut)
                try:
                    row = fut.result()
                except BrokenProcessPool:
                    pending[fut] = item  # handled with the rest of the in-flight runs below
                    broken = True
                    continue
                except Exception as e:  # noqa: BLE001 - fn raised or its row did not pickle: this run's row
                    row = lost_row(item[1], f"{type(e).__name__}: {e}")
                yield row
            if broken:
                in_flight = self._drain_broken(pending)
                for fut_row in in_flight["rows"]:
                    yield fut_row
                items = in_flight["items"]
                if len(items) == 1:  # it broke the pool on its own: one attempt
                    n, t = items[0]
                    attempts[n] = attempts.get(n, 0) + 1
                    if attempts[n] >= self.max_attempts:
                        yield lost_row(t, f"WorkerDied: the worker process died {attempts[n]} times "
                                          f"while running this run")
                        items = []
                suspects.extendleft(reversed(items))
                self.resubmitted += len(items)
                self._shutdown()
                self._pool = self._new_pool()
                isolating = False
            elif isolating and not pending:  # the suspect ran alone and gave its row: innocent
                isolating = False
            fill()

    def _drain_broken(self, pending: dict) -> dict:
        """Split the futures in flight when the pool broke into finished rows and runs to redo."""
        out = {"rows": [], "items": []}
        for fut, item in list(pending.items()):
            if fut.done() and not fut.cancelled() and fut.exception() is None:
                out["rows"].append(fut.result())
            else:
                out["items"].append(item)
        pending.clear()
        return out


_END = object()


# ----------------------------------------------------------------------------
class DaskEngine:
    """The runs as Dask tasks: on an existing cluster (``scheduler`` = its address) or on a
    ``distributed.LocalCluster`` of ``workers`` single-threaded worker processes on 127.0.0.1."""

    name = "dask"

    def __init__(self, workers: int, scheduler: str | None = None, connect_timeout_s: float = 10.0,
                 workers_timeout_s: float = 60.0, max_attempts: int = MAX_ATTEMPTS, security=None):
        """security: a ``distributed.Security`` (``dask_security``) for the scheduler's link, or
        for the local cluster (then it runs over tls:// with those certificates); None: none."""
        try:
            import distributed  # noqa: F401
        except ImportError:
            raise ValueError(DASK_MISSING) from None
        self.workers, self.scheduler, self.max_attempts = workers, scheduler, max_attempts
        self.security = security
        self.link_warnings = link_warnings(scheduler)  # said before connecting (sweep.main)
        self.connect_timeout_s, self.workers_timeout_s = connect_timeout_s, workers_timeout_s
        # Dask reschedules a run whose worker dies under it itself (unseen here); counted: the runs
        # sent again because their finished result was lost with its worker (future status "lost")
        self.resubmitted = 0
        self.cluster = self.client = None

    def __enter__(self):
        import dask
        import distributed

        # for our own cluster only: the worker deaths a task may see before it is declared bad
        # (KilledWorker), and no statistical profiler sampling the runs every 10 ms (~5 % of their CPU)
        with dask.config.set({"distributed.scheduler.allowed-failures": self.max_attempts - 1,
                              "distributed.worker.profile.enabled": False}):
            try:
                if self.scheduler is None:
                    with _sigint_ignored():  # Ctrl-C stops the sweep, which stops its workers quietly
                        tls = {} if self.security is None else {"security": self.security, "protocol": "tls://"}
                        self.cluster = distributed.LocalCluster(
                            n_workers=self.workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                            scheduler_port=0, dashboard_address=None, silence_logs=logging.ERROR,
                            # its HTTP routes (health, metrics) on a free loopback port, not 8787
                            scheduler_kwargs={"dashboard_address": "127.0.0.1:0"}, **tls)
                    self.client = distributed.Client(self.cluster, security=self.security)
                else:
                    self.client = distributed.Client(self.scheduler, timeout=self.connect_timeout_s,
                                                     security=self.security)
            except (OSError, TimeoutError, RuntimeError, ValueError) as e:
                self.__exit__()
                if self.scheduler is None:  # e.g. "Nanny failed to start": the reason is in the log above
                    raise ValueError(f"could not start a local Dask cluster of {self.workers} workers: {e}") from None
                raise ValueError(f"cannot connect to the Dask scheduler at {self.scheduler}: {e}") from None
        try:
            self.client.wait_for_workers(1, timeout=self.workers_timeout_s)
            check_worker_versions(__version__, self.client.run(_remote_version()))
        except (OSError, TimeoutError):
            self.__exit__()
            raise ValueError(f"no Dask worker joined the scheduler at {self.scheduler} within "
                             f"{self.workers_timeout_s:g} s; start some with: dask worker {self.scheduler} "
                             f"--nthreads 1") from None
        except ValueError:
            self.__exit__()
            raise
        return self

    def __exit__(self, exc_type=None, *exc):
        if exc_type is not None and self.cluster is not None:
            # killed workers make distributed log their closed connections with a traceback (at
            # INFO, from its background threads, after the sweep has said it was interrupted):
            # nothing a user can act on, so its logs are silenced from here on
            for name in ["distributed"] + [n for n in logging.root.manager.loggerDict if n.startswith("distributed.")]:
                logging.getLogger(name).setLevel(logging.CRITICAL)
            # an interrupted sweep must not wait for the runs in flight (a LocalCluster closes
            # gracefully: seconds): its own worker processes are stopped first
            for nanny in list(getattr(self.cluster, "workers", {}).values()):
                pid = getattr(getattr(nanny, "process", None), "pid", None)
                if pid:
                    with contextlib.suppress(OSError):
                        os.kill(pid, signal.SIGKILL)
        for thing in (self.client, self.cluster):
            if thing is not None:
                try:
                    thing.close()
                except Exception:  # noqa: BLE001 - closing after a failure must not hide the failure
                    pass
        self.client = self.cluster = None
        return False

    def describe(self) -> str:
        nthreads = self.client.nthreads()
        where = "a local Dask cluster" if self.scheduler is None else f"the Dask cluster at {self.scheduler}"
        tls = " over TLS" if self.client.scheduler.address.startswith("tls://") else ""
        return f"{len(nthreads)} workers ({sum(nthreads.values())} threads) of {where}{tls}"

    def warnings(self) -> list[str]:
        """Workers with several threads run these CPU-bound Python runs no faster than one."""
        many = {w: n for w, n in self.client.nthreads().items() if n > 1}
        if not many:
            return []
        w, n = sorted(many.items())[0]
        return [f"Dask worker {w} has {n} threads; runs hold the GIL: start workers with --nthreads 1 "
                f"--nworkers N for N parallel runs"]

    def _window(self) -> int:
        return max(2, 2 * sum(self.client.nthreads().values()))

    def imap_unordered(self, fn, tasks: Iterable, lost_row: LostRow) -> Iterator[Row]:
        from distributed import as_completed

        fresh, token, numbers = iter(tasks), uuid.uuid4().hex[:12], iter(range(1 << 62))
        by_key: dict = {}
        running = as_completed()
        window, window_t = self._window(), time.monotonic()

        def send(t, tries: int) -> None:
            fut = self.client.submit(fn, t, key=f"pscg-sweep-{token}-{next(numbers)}", pure=False, retries=0)
            by_key[fut.key] = (t, tries)
            running.add(fut)

        def submit(n: int) -> None:
            for _ in range(n):
                t = next(fresh, _END)
                if t is _END:
                    return
                send(t, 0)

        submit(window)
        try:
            for fut in running:
                t, tries = by_key.pop(fut.key)
                if fut.cancelled():  # not the run's fault: leave it to --resume, do not write a row
                    raise EngineLost(f"the Dask scheduler cancelled the runs in flight (status {fut.status}); "
                                     f"is the scheduler at {self.scheduler or 'the local cluster'} still up?")
                if fut.status == "finished":
                    row = fut.result()
                elif fut.status != "error":  # "lost": the run finished, its result died with its worker
                    fut.release()
                    if tries + 1 < self.max_attempts:  # nothing failed but the worker: run it again
                        self.resubmitted += 1
                        send(t, tries + 1)
                        continue
                    row = lost_row(t, f"WorkerDied: the result of this run was lost with its Dask worker "
                                      f"{tries + 1} times (future status {fut.status!r})")
                else:
                    e = fut.exception()
                    if type(e).__name__ == "KilledWorker":  # after the scheduler's allowed-failures
                        msg = f"WorkerDied: the Dask workers running this run kept dying (KilledWorker: {e})"
                    else:
                        msg = f"{type(e).__name__}: {e}"
                    row = lost_row(t, msg)
                fut.release()
                yield row
                if time.monotonic() - window_t > 2.0:  # the cluster may have grown or shrunk
                    window, window_t = self._window(), time.monotonic()
                submit(max(0, window - running.count()))
        finally:
            leftover = list(running.futures) if hasattr(running, "futures") else []
            if leftover:
                self.client.cancel(leftover)


@contextlib.contextmanager
def _sigint_ignored():
    """SIGINT ignored while worker processes start: they inherit it, so a Ctrl-C in the terminal
    reaches only the sweep (which then closes them) instead of printing a traceback per worker."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def is_loopback(address: str) -> bool:
    """Whether a scheduler address (``tcp://host:port``, ``host:port``) is on this machine's loopback."""
    loc = address.split("://", 1)[-1]
    host = loc[1:loc.index("]")] if loc.startswith("[") and "]" in loc else loc.rsplit(":", 1)[0] if ":" in loc else loc
    if host.lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:  # a host name: it may be anywhere
        return False


def link_warnings(scheduler: str | None) -> list[str]:
    """A warning for a scheduler reached without TLS off the loopback (none for tls:// or local)."""
    if scheduler is None or scheduler.startswith("tls://") or is_loopback(scheduler):
        return []
    return [f"the Dask scheduler {scheduler} is reached without TLS: anyone who can reach that port can run "
            f"code in every worker and in this process, or forge rows; use --scheduler tls://HOST:PORT with "
            f"{TLS_FLAGS} (or distributed.comm.tls in Dask's configuration)"]


def dask_security(scheduler: str | None = None, ca_file=None, cert=None, key=None, local: bool = False):
    """The ``distributed.Security`` of the TLS options, or None when none is needed; ValueError
    with one line for a missing file, a certificate that does not load, or options that do not
    go together.  Called before any work starts."""
    files = {"--tls-ca-file": ca_file, "--tls-cert": cert, "--tls-key": key}
    given = {flag: str(v) for flag, v in files.items() if v is not None}
    tls_scheduler = scheduler is not None and scheduler.startswith("tls://")
    if local and scheduler is not None:
        raise ValueError(f"--tls-local starts a local cluster with temporary certificates; for --scheduler "
                         f"{scheduler} give {TLS_FLAGS}")
    if local and given:
        raise ValueError(f"--tls-local makes its own temporary certificates: leave out {', '.join(given)}")
    if given and not tls_scheduler:
        where = f"--scheduler {scheduler}" if scheduler else "the local cluster (use --tls-local)"
        raise ValueError(f"{', '.join(given)} apply to a tls:// scheduler (--scheduler tls://HOST:PORT), "
                         f"not to {where}")
    if not (local or tls_scheduler):
        return None
    try:
        import dask
        from distributed.security import Security
    except ImportError:
        raise ValueError(DASK_MISSING) from None
    if local:
        try:
            return Security.temporary()
        except ImportError:
            raise ValueError("--tls-local needs the cryptography package: pip install 'pushslider_cg[dask]'") from None
    for flag, path in given.items():
        if not os.path.isfile(path):
            raise ValueError(f"{flag} {path}: no such file")
        if not os.access(path, os.R_OK):
            raise ValueError(f"{flag} {path}: not readable")
    if given:
        if ca_file is None or cert is None:
            raise ValueError(f"--scheduler {scheduler} needs both --tls-ca-file and --tls-cert (and --tls-key "
                             f"unless the key is in the certificate file)")
        security = Security(tls_ca_file=str(ca_file), tls_client_cert=str(cert),
                            tls_client_key=None if key is None else str(key), require_encryption=True)
    elif dask.config.get("distributed.comm.tls.ca-file", None):
        security = Security()  # distributed.comm.tls from Dask's configuration
    else:
        raise ValueError(f"--scheduler {scheduler} needs the cluster's certificates: {TLS_FLAGS}, or "
                         f"distributed.comm.tls in Dask's configuration")
    try:
        security.get_connection_args("client")  # loads the files now: a bad one is one line, not a traceback later
    except (OSError, ValueError) as e:  # ssl.SSLError is an OSError
        raise ValueError(f"the TLS files for {scheduler} do not load ({e}); check {', '.join(given) or 'distributed.comm.tls'}") from None
    return security


def make_engine(name: str, workers: int, scheduler: str | None = None, security=None):
    """The engine of ``--engine NAME`` (ValueError with one line when it cannot be made);
    security: ``dask_security(...)`` for the Dask engine."""
    if name not in ENGINES:
        raise ValueError(f"--engine must be one of {', '.join(ENGINES)}, got {name!r}")
    if scheduler is not None and name != "dask":
        raise ValueError(f"--scheduler {scheduler} needs --engine dask")
    if security is not None and name != "dask":
        raise ValueError("the --tls-* options need --engine dask")
    if name == "dask":
        return DaskEngine(workers, scheduler, security=security)
    return InProcessEngine() if workers == 1 else ProcessPoolEngine(workers)
