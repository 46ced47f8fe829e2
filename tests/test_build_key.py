"""The C controller's build key: everything that shapes its generated tables and workspaces.

A change anywhere upstream of the generated tables (here: the cost matrix of qp.py, patched
without touching any setting or file the key used to list) must make the build stale, and
the rebuilt controller must solve the new QP, not last version's.
"""
import shutil

import numpy as np
import pytest

from conftest import line_nominal
from pushslider_cg.embedded import controller_codegen
from pushslider_cg.mpc import qp
from pushslider_cg.embedded.ccontroller import CFOMController
from pushslider_cg.mpc.families import paper_families
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.dynamics.params import MPCSettings

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is needed to build the C controller")

N = 8


def perturbed_tick(settings):
    Xs, Us = line_nominal(0.6, settings.N, settings.h)
    return Xs[:, 0] + np.array([0.0, 0.006, np.radians(8.0), 0.003]), Xs, Us


@pytest.mark.slow
def test_a_changed_cost_makes_the_build_stale_and_the_rebuild_solves_the_new_qp(tmp_path, monkeypatch):
    settings = MPCSettings()
    fam = paper_families(settings.N)
    out = tmp_path / "controller"  # a copy of the project's build (the other C tests use it too)
    shutil.copytree(controller_codegen.ensure(), out, symlinks=True)
    assert controller_codegen.is_current(out, settings, fam)
    tick = perturbed_tick(settings)
    with CFOMController(settings=settings, build_dir=out) as c:
        u_old = c.control(*tick).u
    stamp = (out / "build.stamp").read_text()

    # The same settings, another cost matrix (input weights 10x): as if qp.py had changed.
    original = qp.cost_matrix
    monkeypatch.setattr(qp, "cost_matrix", lambda s: original(s.with_(R=[5.0, 5.0])))
    assert not controller_codegen.is_current(out, settings, fam)
    py = FOMController(settings=settings).control(*tick)
    with CFOMController(settings=settings, build_dir=out) as c:  # rebuilds
        new = c.control(*tick)
    assert (out / "build.stamp").read_text() != stamp
    assert new.family == py.family and np.abs(new.u - py.u).max() <= 1e-5
    assert np.abs(new.u - u_old).max() > 1e-3  # the cost change matters at this tick
    assert controller_codegen.is_current(out, settings, fam)
    monkeypatch.setattr(qp, "cost_matrix", original)
    assert not controller_codegen.is_current(out, settings, fam)  # and back again


def test_the_key_ignores_run_time_settings():
    """h, bounds, epsilon are run-time inputs of the C controller: no rebuild for them."""
    s = MPCSettings(N=N)
    fam = paper_families(N)
    a = controller_codegen.generation_key(s, fam)
    b = controller_codegen.generation_key(s.with_(h=0.02, v_n_max=0.2, v_t_max=0.05, p_y_max=0.02, epsilon=0.003),
                                          fam)
    assert a == b
    assert controller_codegen.generation_key(s.with_(Q=[10, 31, 1, 0]), fam) != a
