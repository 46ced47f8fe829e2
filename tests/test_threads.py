"""One controller used from two threads at once (issue 27, item 10): refused with a
RuntimeError, never a wrong input."""
import shutil
import threading

import numpy as np
import pytest

from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.simulation.scenarios import straight_nominal

N, H = 35, 0.03
TICKS = [(np.array([0.001 * k, 0.004 - 0.0005 * k, 0.05 - 0.01 * k, 0.0]),) + straight_nominal((0.0, 0.0), 0.0, 0.05, N, H, t0=0.001 * k / 0.05)
         for k in range(6)]


def _hammer(make):
    """Two threads calling control on one controller; every returned u against a fresh
    single-thread controller fed the same tick (u of a tick does not depend on the warm start
    to this tolerance)."""
    ref = [np.array(make().control(*t).u) for t in TICKS]
    c = make()
    got, refused, other = [], [], []
    start = threading.Barrier(2)

    def work():
        start.wait()
        for i in range(60):
            k = i % len(TICKS)
            try:
                got.append((k, np.array(c.control(*TICKS[k]).u)))
            except RuntimeError as e:
                refused.append(str(e))
            except Exception as e:  # noqa: BLE001
                other.append(e)

    th = [threading.Thread(target=work) for _ in range(2)]
    for t in th:
        t.start()
    for t in th:
        t.join()
    assert not other, other
    bad = [(k, u, ref[k]) for k, u in got if not np.allclose(u, ref[k], atol=1e-5)]
    assert not bad, bad[:3]
    assert got
    return refused


def test_fom_controller_refuses_concurrent_use():
    refused = _hammer(FOMController)
    assert refused, "two threads never overlapped"
    assert all("two threads at once" in m for m in refused)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is needed to build the C controller")
def test_c_controller_refuses_concurrent_use():
    from pushslider_cg.embedded.ccontroller import CFOMController

    refused = _hammer(CFOMController)
    assert refused, "two threads never overlapped"
    assert all("two threads at once" in m for m in refused)


def test_one_thread_is_not_refused():
    c = FOMController()
    for t in TICKS:
        c.control(*t)
