"""The big-M MIQP (Bonmin): its rows, its optimum against the FOM families, its closed loop.

The Bonmin-dependent tests are skipped when CasADi has no Bonmin plugin.  The closed-loop
test takes ~10 s.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import line_nominal
import pushslider_cg.miqp as miqp_mod
from pushslider_cg.mpc.families import (family_set, k_step_families, paper_families, parse_label, schedule_label,
                                    two_phase_families)
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.miqp import MIQPController, MIQPSettings, bonmin_available
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.mpc.solvers import make_solver

needs_bonmin = pytest.mark.skipif(
    not bonmin_available(), reason="CasADi's Bonmin plugin is not available (casadi.has_nlpsol('bonmin') is False)")
H = 0.03


def _clarabel():
    return make_solver("clarabel")


def _states(seed: int, n: int, N: int):
    """Random measured states near a line nominal at random times (and the nominal)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        Xs, Us = line_nominal(rng.uniform(0.0, 4.0), N, H)
        d = np.array([rng.normal(0, 2e-3), rng.normal(0, 5e-3), rng.normal(0, math.radians(6)),
                      np.clip(rng.normal(0, 4e-3), -0.012, 0.012)])
        out.append((Xs[:, 0] + d, Xs, Us))
    return out


# Unblocked N = 4 (81 schedules) and blocked N = 6 (blocks 1, 1, 4: 27 schedules). No FOM
# cutoff, so the MIQP is solved without knowing the families' costs.
CONFIGS = {"N4": dict(N=4, blocks="none"), "N6_blocked": dict(N=6, blocks=[1, 1, 4])}


@pytest.fixture(scope="module", params=list(CONFIGS))
def setup(request):
    if not bonmin_available():
        pytest.skip("CasADi's Bonmin plugin is not available (casadi.has_nlpsol('bonmin') is False)")
    cfg = CONFIGS[request.param]
    ctl = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(solver="bonmin", fom_cutoff=False, time_limit_s=60, **cfg))
    N = ctl.settings.N
    fams = {k: s for k, s in two_phase_families(N, N).items() if ctl.problem.representable(s)}
    ref = FOMController(settings=ctl.settings, families=fams, solver_factory=_clarabel)
    return request.param, ctl, ref


# ---------------------------------------------------------------- settings (no Bonmin needed)
@pytest.mark.parametrize("field,value", [
    ("N", 0), ("N", 2.5), ("blocks", [1, 2]), ("blocks", []), ("blocks", "often"), ("blocks", [1, 0, 34]),
    ("time_limit_s", 0), ("time_limit_s", float("nan")), ("algorithm", "B-XX"), ("fom_cutoff", "yes"),
    ("polish", 1), ("cutoff_rel", -1e-3), ("formulation", "hull"), ("options", ["a"])])
def test_settings_reject_bad_values_naming_the_field(field, value):
    d = {field: value} if field == "N" else {"N": 35, field: value}
    with pytest.raises(ValueError) as e:
        MIQPSettings(**d)
    assert field in str(e.value)
    with pytest.raises(ValueError, match=rf"miqp\.{field}"):
        MIQPSettings.from_dict(d)


def test_settings_defaults_and_from_dict():
    s = MIQPSettings()
    assert (s.N, s.algorithm, s.time_limit_s, s.blocks) == (None, "B-BB", 10.0, "auto")
    assert s.block_lengths(35) == (1, 1, 33)
    assert MIQPSettings(blocks="none").block_lengths(5) == (1,) * 5
    assert MIQPSettings.from_dict({"N": 10, "blocks": [1, 2, 3, 4]}).block_lengths(10) == (1, 2, 3, 4)
    with pytest.raises(ValueError, match=r"\[miqp\] unknown key 'horizon'"):
        MIQPSettings.from_dict({"horizon": 10})
    with pytest.raises(ValueError, match="blocks"):
        MIQPSettings(N=None, blocks=[2, 2]).block_lengths(5)


def test_missing_bonmin_is_reported(monkeypatch):
    monkeypatch.setattr(miqp_mod.bonmin.ca, "has_nlpsol", lambda name: False)
    with pytest.raises(RuntimeError, match="Bonmin"):
        miqp_mod.require_bonmin()
    with pytest.raises(RuntimeError, match="Bonmin"):
        MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=4, solver="bonmin"))


def test_family_sets():
    assert family_set("paper", 7) == paper_families(7)
    k5 = family_set("k5", 10)
    assert len(k5) == 11 and k5["up3"] == ("slide_up",) * 3 + ("stick",) * 7 and k5["stick"] == ("stick",) * 10
    assert set(paper_families(10).values()) <= set(k5.values())
    assert set(k_step_families(3, 5)) == {"up1", "up2", "up3", "down1", "down2", "down3", "stick"}
    ud = family_set("ud3", 6)
    assert ud["up1-down2-stick3"] == ("slide_up",) + ("slide_down",) * 2 + ("stick",) * 3
    lab = schedule_label(("slide_down",) * 2 + ("stick",) * 8)
    assert lab == "down2-stick8" and parse_label(lab) == ("slide_down",) * 2 + ("stick",) * 8
    with pytest.raises(ValueError, match="unknown family set"):
        family_set("k", 5)


# ---------------------------------------------------------------- the MIQP
@needs_bonmin
def test_blocked_schedules_are_checked():
    ctl = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=6, blocks=[1, 2, 3], solver="bonmin"))
    assert ctl.problem.nd == 9
    assert ctl.problem.representable(k_step_families(6)["up3"])
    with pytest.raises(ValueError, match="not constant over the blocks"):
        ctl.problem.binaries(k_step_families(6)["up2"])
    assert ctl.settings.N == 6  # the run loop reads N (and h) from the controller
    assert MIQPController(settings=MPCSettings(N=5)).settings.N == 5  # N = None: the MPC horizon


@needs_bonmin
def test_fixing_the_binaries_reproduces_the_family_qp(setup):
    name, ctl, ref = setup
    N = ctl.settings.N
    for x0, Xs, Us in _states(11, 3, N):
        rr = ref.control(x0, Xs, Us)
        for fam, sched in ref.families.items():
            sol = ctl.solve_fixed(x0, Xs, Us, sched)
            assert sol.ok, (name, fam, sol.status)
            assert sol.schedule == tuple(("stick", "slide_up", "slide_down").index(m) for m in sched)
            assert sol.cost == pytest.approx(rr.costs[fam], rel=1e-6, abs=1e-12), (name, fam)


@needs_bonmin
def test_big_m_rows_are_valid(setup):
    """Every family's QP optimum is a point of the MIQP (its switched-off rows hold), and
    every point of the variable box satisfies every row whose mode is switched off."""
    name, ctl, ref = setup
    P = ctl.problem
    rng = np.random.default_rng(5)
    for x0, Xs, Us in _states(12, 3, ctl.settings.N):
        rr = ref.control(x0, Xs, Us)
        ctl.prepare(x0, Xs, Us)
        for fam, sched in ref.families.items():
            if rr.costs.get(fam) is None or not np.isfinite(rr.costs[fam]):
                continue
            z = _family_z(ref, fam)
            w = P.point(z, sched)
            ok, viol, integ = P.check(w, tol=1e-7)
            assert ok, (name, fam, viol, integ)
        A, rows = P.matrix(), P.switched_rows
        for _ in range(200):
            w = np.zeros(P.nw)
            w[: P.nc] = rng.uniform(P.lbx[: P.nc], P.ubx[: P.nc])  # all binaries 0: every mode off
            g = (A @ w)[rows]
            assert np.all(g <= P.ubg[rows] + 1e-9) and np.all(g >= P.lbg[rows] - 1e-9), name
        # and the M's are per row, not one constant
        m = P.big_m()["slide_up"]["upper"]
        assert np.ptp(m) > 0 and np.all(np.isfinite(m))


def _family_z(ref: FOMController, fam: str):
    """The QP solution z of one family (re-solved; FOMController keeps only the winner)."""
    r = ref.solve_family(fam)
    assert r.ok
    return r.z


@pytest.mark.slow
@needs_bonmin
def test_miqp_is_at_most_the_best_family(setup):
    """Each representable family is a feasible point of the MIQP, so the MIQP optimum is
    <= the best of them (B-BB is exact); and its cost is its schedule's QP cost."""
    name, ctl, ref = setup
    N = ctl.settings.N
    n = 6 if name == "N4" else 5
    gaps = []
    for x0, Xs, Us in _states(13, n, N):
        r = ctl.control(x0, Xs, Us)
        assert r.fallback is None, (name, r.statuses)
        rr = ref.control(x0, Xs, Us)
        best = rr.costs[rr.family]
        J = r.costs["miqp"]
        assert J <= best * (1 + 1e-6) + 1e-12, (name, r.family, J, rr.family, best)
        assert r.costs["miqp_bonmin"] == pytest.approx(J, rel=1e-4)
        sched = parse_label(r.family)
        one = FOMController(settings=ctl.settings, families={"s": sched}, solver_factory=_clarabel)
        assert one.control(x0, Xs, Us).costs["s"] == pytest.approx(J, rel=1e-7)
        assert np.all(r.u >= ctl.settings.u_lower) and np.all(r.u <= ctl.settings.u_upper)
        gaps.append((best - J) / J)
    # The two-phase families with K = N hold the optimum on these states (measured; the
    # independent enumeration of every schedule is test_miqp_independent.py): the MIQP
    # finds exactly their best, not a cheaper point that no schedule's QP reaches.
    assert max(abs(g) for g in gaps) <= 1e-5, gaps


@pytest.mark.slow
@needs_bonmin
def test_cutoff_keeps_the_optimum():
    """With the FOM cutoff (the default) the MIQP finds the same optimum as without."""
    N = 4
    a = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=N, blocks="none", fom_cutoff=True, solver="bonmin"))
    b = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=N, blocks="none", fom_cutoff=False, solver="bonmin"))
    for x0, Xs, Us in _states(14, 3, N):
        ra, rb = a.control(x0, Xs, Us), b.control(x0, Xs, Us)
        assert ra.costs["miqp"] == pytest.approx(rb.costs["miqp"], rel=1e-6, abs=1e-12)
        assert ra.costs["miqp"] <= min(v for k, v in ra.costs.items() if k.startswith("fom:")) * (1 + 1e-6)


@needs_bonmin
def test_time_out_falls_back_to_fom():
    """A time limit too short for any feasible point: the tick applies the FOM solution."""
    ctl = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=8, blocks="none", fom_cutoff=False, solver="bonmin",
                                                                   time_limit_s=1e-3))
    x0, Xs, Us = _states(15, 1, 8)[0]
    r = ctl.control(x0, Xs, Us)
    if r.fallback is None:  # Bonmin found a point before noticing the limit: nothing to check
        pytest.skip(f"Bonmin returned a feasible point within 1 ms ({r.statuses['miqp']})")
    assert ctl.miqp_fallbacks == ctl.fallbacks == 1
    assert "MIQP" in r.fallback and r.family in ("fom:M1", "fom:M2", "fom:M3")
    fom = FOMController(settings=ctl.settings, solver_factory=_clarabel).control(x0, Xs, Us)
    np.testing.assert_allclose(r.u, fom.u, atol=1e-7)


def test_default_miqp_closed_loop_recovers_from_the_papers_perturbation():
    """The MIQP controller as `--mode miqp` runs it (the default solver), N = 15, blocks
    1, 1, 13, on the paper's line with its perturbation: |y| < 2 mm, |theta| < 2 deg at the end."""
    from pushslider_cg.simulation.plant import Plant
    from pushslider_cg.simulation.scenarios import LineScenario
    from pushslider_cg.simulation.simulate import run_closed_loop

    sc = LineScenario(duration=3.5)
    ctl = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=15, blocks=[1, 1, 13]))
    log = run_closed_loop(sc, ctl, Plant())
    assert sc.perturbed_at is not None and not log.contact_lost and len(log.ticks) == 117
    assert max(abs(k.x[1]) for k in log.ticks) > 0.008  # the perturbation happened
    x = log.final_state
    assert abs(x[1]) < 2e-3 and abs(math.degrees(x[2])) < 2.0, x
    assert ctl.miqp_fallbacks == 0


@pytest.mark.slow
@needs_bonmin
def test_closed_loop_line_stabilises():
    """MIQP MPC (N = 10, blocks 1, 9: 9 schedules) in closed loop: the perturbation (early, so
    the run is short: 26 perturbed ticks, ~10 s CPU) decays steadily, without a FOM fallback."""
    from pushslider_cg.simulation.plant import Plant
    from pushslider_cg.simulation.scenarios import LineScenario
    from pushslider_cg.simulation.simulate import run_closed_loop

    sc = LineScenario(duration=0.9, perturb_at_x=0.005, perturbation=(0.0, 0.005, 8.0, 0.0))
    ctl = MIQPController(settings=MPCSettings(), miqp=MIQPSettings(N=10, blocks=[1, 9], solver="bonmin"))
    log = run_closed_loop(sc, ctl, Plant())
    assert sc.perturbed_at is not None and not log.contact_lost and ctl.miqp_fallbacks == 0
    xs = np.array([k.x for k in log.ticks] + [log.final_state])
    ys = np.abs(xs[:, 1])
    assert ys.max() > 0.007  # the perturbation happened (5 mm, and the slider drifts on at first)
    k = int(np.argmax(ys))
    assert abs(xs[-1, 1]) < 0.6 * ys.max() and np.all(np.diff(ys[k:]) <= 1e-5)  # y decays steadily
    assert abs(math.degrees(xs[-1, 2])) < 1.0  # from 8 deg
    # Bonmin on the paper's 3.5 s run (the test above with solver "bonmin"): |y| < 2 mm and
    # |theta| < 2 deg at the end, no fallback, but 58 s: too long for the default run


@needs_bonmin
def test_compare_command_writes_gaps(tmp_path, capsys):
    from pushslider_cg import compare

    out = tmp_path / "gap.json"
    rc = compare.main(["--scenario", "line", "--duration", "1.95", "--every", "16", "--N", "4", "--blocks", "none",
                       "--solver", "bonmin",
                       "--families", "paper,k3", "--json", str(out), "--quiet"])
    assert rc == 0
    printed = capsys.readouterr().out
    assert "gap median" in printed and "MIQP solve time" in printed
    import json

    res = json.loads(out.read_text())["line"]
    # every schedule the table names is spelled out in words, as the figures name it (families.label)
    legend = next(ln for ln in printed.splitlines() if ln.startswith("schedules: "))
    from pushslider_cg.mpc.families import label
    for r in res["ticks"]:
        for n in [r["miqp"]["schedule"], r["paper"]["schedule"], r["k3"]["schedule"]]:
            if n:
                assert f"{n} = {label(n)}" in legend
    s = res["summary"]
    assert s["sampled_ticks"] == len(res["ticks"]) == 5 and s["miqp_failures"] == 0
    assert s["trivial_ticks"] >= 1  # before the perturbation the slider is on its nominal
    for name in ("paper", "k3"):
        assert s["sets"][name]["all_representable_in_miqp"]
        for r in res["ticks"]:
            g = r[name]["gap"]
            assert g is None or g >= -1e-6, (name, r)
    assert s["sets"]["k3"]["gap"]["worst"] <= s["sets"]["paper"]["gap"]["worst"] + 1e-9  # k3 contains paper


def test_compare_rejects_bad_arguments(capsys):
    from pushslider_cg import compare

    if not bonmin_available():
        assert compare.main(["--scenario", "line", "--solver", "bonmin"]) == 1
        return
    assert compare.main(["--families", "paper,nope"]) == 2
    assert "unknown family set" in capsys.readouterr().err
    assert compare.main(["--blocks", "1,x"]) == 2
