"""The MIQP's optimum against an independent formulation: every mode schedule enumerated,
each schedule's QP built from scratch from the SX model (tests/independent.py, not from
QPTemplate rows) and solved with Clarabel called directly; the MIQP (Bonmin, both
formulations) must find the minimum.  And `--mode miqp` on the command line."""
import itertools
import json

import numpy as np
import pytest

from independent import curved_nominal, family_qp, solve_qp
from pushslider_cg.miqp import MIQPController, MIQPSettings, bonmin_available
from pushslider_cg.dynamics.params import MPCSettings

pytestmark = pytest.mark.skipif(not bonmin_available(), reason="CasADi's Bonmin plugin is not available")
N = 3
MODES = ("stick", "slide_up", "slide_down")


def ticks(seed, n):
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        Xs, Us, _ = curved_nominal(rng, N, 0.03, sliding=i % 2 == 0)
        d = np.array([rng.normal(0, 2e-3), rng.normal(0, 5e-3), rng.normal(0, np.radians(8)), rng.normal(0, 3e-3)])
        out.append((Xs[:, 0] + d, Xs, Us))
    return out


def enumerated_optimum(x0, Xs, Us, settings):
    """min over all 3^N schedules of the from-scratch QP: (cost, schedule, all costs)."""
    costs = {}
    for sched in itertools.product(MODES, repeat=N):
        r = solve_qp(*family_qp(sched, x0, Xs, Us, settings))
        costs[sched] = np.inf if r is None else r[1]
    best = min(costs, key=costs.get)
    return costs[best], best, costs


@pytest.mark.parametrize("formulation", ["offset", "paper"])
def test_miqp_optimum_is_the_best_enumerated_schedule(formulation):
    ctl = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=N, blocks="none", fom_cutoff=False, solver="bonmin",
                                                                   formulation=formulation, time_limit_s=60))
    settled = 0
    for x0, Xs, Us in ticks(21, 5):
        J, best, costs = enumerated_optimum(x0, Xs, Us, ctl.settings)
        assert np.isfinite(J)
        ctl.prepare(x0, Xs, Us)
        sol = ctl.problem.solve(scale=1.0 / max(J, 1e-14))
        assert sol.ok, sol.status
        assert sol.cost == pytest.approx(J, rel=1e-4, abs=1e-10), (formulation, sol.schedule, best)
        chosen = tuple(MODES[m] for m in sol.schedule)
        assert costs[chosen] == pytest.approx(J, rel=1e-4, abs=1e-10)  # its schedule is optimal too
        runner_up = min(v for k, v in costs.items() if k != best)
        settled += runner_up > J * (1 + 1e-3)  # a clear optimum, not a tie
    assert settled >= 3


def test_default_miqp_controller_finds_the_best_enumerated_schedule():
    """The default MIQP solver (whichever MIQPSettings() picks) against the same enumeration."""
    ctl = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=N, blocks="none"))
    for x0, Xs, Us in ticks(22, 5):
        J, best, costs = enumerated_optimum(x0, Xs, Us, ctl.settings)
        r = ctl.control(x0, Xs, Us)
        assert r.fallback is None, r.statuses
        assert r.costs["miqp"] == pytest.approx(J, rel=1e-4, abs=1e-10), (r.family, best)


def test_miqp_on_the_command_line(tmp_path):
    from pushslider_cg import run

    out = tmp_path / "m"
    rc = run.main(["--mode", "miqp", "--scenario", "line", "--no-plots", "--quiet", "--set", "scenario.duration=0.15",
                   "--set", "scenario.perturb_at_x=0.0", "--set", "miqp.N=3", "--set", "miqp.blocks='none'",
                   "--out", str(out)])
    assert rc == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["mode"] == "miqp" and s["ticks"] == 5 and s["miqp_fallbacks"] == 0 and not s["contact_lost"]
    assert s["perturbed_at_s"] == 0.0
    assert set(s["family_counts"]) - {"fallback"}  # schedule labels of the MIQP's choices
    assert all(set(k.split("-")) <= {f"{m}{i}" for m in ("stick", "up", "down") for i in range(1, 5)}
               for k in s["family_counts"])
