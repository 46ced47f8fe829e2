"""The Dask engine's reading of its futures, on scripted fakes (no cluster: fast, exact).

A future comes back "finished", "error", "cancelled" or "lost" (the run finished but its result
died with its worker); each has its own row, and none may come back as "NoneType: None"."""
import pytest

from pushslider_cg.sweeps import engines as sweep_engines



class _FakeFuture:
    """A Dask future as the engine reads it: key, status, result(), exception(), release()."""

    def __init__(self, key, status, value):
        self.key, self.status, self.value = key, status, value

    def cancelled(self):
        return self.status == "cancelled"

    def result(self):
        assert self.status == "finished", "the engine read the result of a future that has none"
        return self.value

    def exception(self):
        assert self.status == "error", f"the engine asked a {self.status!r} future for its exception"
        return self.value

    def release(self):
        pass


class _FakeCompleted:
    """distributed.as_completed over fake futures: in the order added."""

    def __init__(self):
        self.queue = []

    def add(self, fut):
        self.queue.append(fut)

    def count(self):
        return len(self.queue)

    def __iter__(self):
        while self.queue:
            yield self.queue.pop(0)


def _engine_with_script(monkeypatch, script):
    """A DaskEngine whose client hands out futures with the scripted statuses, per task, per try."""
    distributed = pytest.importorskip("distributed")
    monkeypatch.setattr(distributed, "as_completed", _FakeCompleted)
    engine = sweep_engines.DaskEngine(2)
    sent = []

    class Client:
        def submit(self, fn, t, key, pure, retries):
            tries = sum(1 for s in sent if s == t)
            sent.append(t)
            status = script[t][min(tries, len(script[t]) - 1)]
            value = {"task": t} if status == "finished" else RuntimeError("boom") if status == "error" else None
            return _FakeFuture(key, status, value)

        def cancel(self, futures):
            pass

    engine.client = Client()
    monkeypatch.setattr(engine, "_window", lambda: 2)
    return engine, sent


def test_a_dask_result_lost_with_its_worker_is_run_again_not_reported_as_none(monkeypatch):
    # the CI run of 2026-12-22 under load: a finished run's result died with a killed worker and came
    # back as a lost row with the reason "NoneType: None"; it is the worker's fault, not the run's
    engine, sent = _engine_with_script(monkeypatch, {"a": ["lost", "finished"], "b": ["finished"],
                                                     "c": ["error"]})
    rows = list(engine.imap_unordered(None, ["a", "b", "c"], lambda t, m: {"task": t, "lost": m}))
    assert sorted(r["task"] for r in rows) == ["a", "b", "c"] and sent.count("a") == 2
    assert {"task": "a"} in rows and engine.resubmitted == 1
    (err,) = [r for r in rows if "lost" in r]
    assert err == {"task": "c", "lost": "RuntimeError: boom"}


def test_a_dask_result_lost_every_time_becomes_one_row_naming_the_worker(monkeypatch):
    engine, sent = _engine_with_script(monkeypatch, {"a": ["lost"]})
    (row,) = list(engine.imap_unordered(None, ["a"], lambda t, m: {"task": t, "lost": m}))
    assert sent.count("a") == engine.max_attempts
    assert row["lost"].startswith("WorkerDied: the result of this run was lost with its Dask worker 3 times")
    assert "None" not in row["lost"].split("(")[0]
