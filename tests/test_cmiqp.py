"""The blocked MIQP as a C tick (ccontroller.blocked_miqp_controller): every schedule of the
MIQP's blocks as the C Family-of-Modes controller's family set.  Checked against the Python
branch and bound (miqp.MIQPController, solver "bnb", its proven optimum) on replayed ticks
of the paper's runs, and against the paper's three families (which must lose on some ticks)."""
import numpy as np
import pytest

from pushslider_cg import bench
from pushslider_cg.embedded import ccontroller, controller_codegen
from pushslider_cg.miqp import bnb
from pushslider_cg.mpc.families import blocked_families, paper_families, parse_label, schedule_label
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.miqp import MIQPController, MIQPSettings
from pushslider_cg.dynamics.params import MPCSettings
from pushslider_cg.mpc.qp import parse_schedule

N = 35
# |J_C - J_bnb| / J_bnb allowed.  The C answer is OSQP at eps 1e-4, polished (the exact
# solution of the active set OSQP identified); bnb's is re-solved at eps 1e-9.  Measured on
# every tick of both runs: at most 2e-4 (one tick whose polish failed keeps its ADMM
# cost), 8e-7 otherwise.  A missing schedule costs far more on the ticks checked below.
REL_TOL = 1e-3
PAPER = {schedule_label(s) for s in paper_families(N).values()}


def _settings(scenario):
    return MPCSettings(v_t_max=0.3 if scenario == "targets" else 0.1)  # as bench.run_benchmark


def test_blocked_families_are_the_schedules_of_the_blocks():
    fam = blocked_families(N)
    want = set(bnb.block_schedules((1, 1, N - 2)))
    got = {parse_schedule(s, N) for s in fam.values()}
    assert len(fam) == 27 and got == want
    assert all(schedule_label(s) == k and parse_label(k) == s for k, s in fam.items())
    assert PAPER <= set(fam)  # a first block of length 1: the paper's families are points of the MIQP
    assert {parse_schedule(s, 10) for s in blocked_families(10, [2, 8]).values()} == set(bnb.block_schedules((2, 8)))
    for bad in ([1, 1, 30], [0, 35], []):
        with pytest.raises(ValueError, match="blocks"):
            blocked_families(N, bad)


def test_polish_margin_is_checked():
    for bad in (-0.1, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="polish_margin"):
            controller_codegen.check_polish_margin(bad)


@pytest.fixture(scope="module")
def sampled():
    """Per scenario: ~10 replayed ticks spread over the run, half of them (where there are
    any) ticks whose bnb optimum is not a paper family; with bnb's (cost, schedule)."""
    out = {}
    for scenario in ("line", "targets"):
        st = _settings(scenario)
        states = bench.replay_states(scenario, st)
        py = MIQPController(settings=st, miqp=MIQPSettings(solver="bnb"))
        cand = np.arange(0, len(states), 7)
        opt = {}
        for i in cand:
            py.control(*states[i])
            opt[int(i)] = (py.last_bnb.cost, schedule_label(py.last_bnb.schedule))
        other = [i for i in opt if opt[i][1] not in PAPER]
        pick = other[:: max(1, len(other) // 5)][:5]
        rest = [i for i in opt if i not in pick]
        pick += rest[:: max(1, len(rest) // (10 - len(pick)))][: 10 - len(pick)]
        pick.sort()
        out[scenario] = (st, [states[i] for i in pick], [opt[i] for i in pick])
    return out


@pytest.mark.parametrize("scenario", ["line", "targets"])
def test_c_blocked_tick_finds_the_bnb_optimum(sampled, scenario):
    st, ticks, optima = sampled[scenario]
    schedules = set(bnb.block_schedules((1, 1, N - 2)))
    paper = FOMController(settings=st)  # the paper's three families, Python runtime
    with ccontroller.blocked_miqp_controller(settings=st, n_threads=2) as c:
        assert c.nfam == 27
        rep = c.replay(ticks)
    beaten = 0
    for k, ((J_opt, sched_opt), tick) in enumerate(zip(optima, ticks)):
        f = rep["family"][k]
        assert f >= 0 and rep["fallback"][k] == 0
        label = c.families[f]
        assert parse_schedule(parse_label(c.schedules[label]), N) in schedules
        J = rep["cost"][k, f]
        assert abs(J - J_opt) <= REL_TOL * J_opt + 1e-12, (k, label, sched_opt, J, J_opt)
        assert rep["polish"][k, f] in (1, -1)  # the winner went through the polish
        J_paper = np.nanmin(list(paper.control(*tick).costs.values()))
        if sched_opt not in PAPER and J_paper > J_opt * (1 + 3 * REL_TOL):
            beaten += 1  # the paper's families alone would fail the cost check here
            assert label not in PAPER
    # the check could fail: on some ticks a family set without the non-paper schedules misses
    assert beaten >= 1
    # the margin polishes the near-best families only: most families are left unpolished
    assert (rep["polish"] == 0).mean() > 0.5


def test_threads_do_not_change_the_blocked_tick(sampled):
    st, ticks, _ = sampled["targets"]
    out = []
    for nt in (1, 2):
        with ccontroller.blocked_miqp_controller(settings=st, n_threads=nt) as c:
            out.append(c.replay(ticks))
    for key in ("u", "family", "cost", "polish", "iterations"):
        np.testing.assert_array_equal(out[0][key], out[1][key])


@pytest.mark.slow
def test_a_c_program_runs_the_blocked_miqp_built_by_the_build_command(tmp_path, capsys):
    """The C tick without Python at run time: `python -m pushslider_cg.build --path
    blocked-miqp` builds the 27-family controller and prints its folder; the project's C
    example, compiled strict against it, runs the line task.  Its first input and schedule
    are the Python bnb optimum's; the loop meets the line task's success rule."""
    import shutil
    import subprocess
    from pathlib import Path

    from conftest import line_nominal
    from pushslider_cg import build

    assert build.main(["--path", "blocked-miqp"]) == 0
    folder = Path(capsys.readouterr().out.strip())
    assert "#define PSCG_FOM_NFAM 27" in (folder / "pscg_fom_config.h").read_text()
    repo = Path(__file__).resolve().parents[1]
    shutil.copy(repo / "examples" / "embed_c" / "ctrl_demo.c", tmp_path / "my_ctrl.c")
    cc = shutil.which("cc") or shutil.which("gcc")
    subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", f"-I{folder}", "my_ctrl.c",
                    f"-L{folder}", "-lpscg_fom", f"-Wl,-rpath,{folder}", "-pthread", "-lm"], cwd=tmp_path, check=True)
    out = subprocess.run([str(tmp_path / "a.out"), "200"], capture_output=True, text=True, timeout=120, check=True).stdout
    rows = {r.split()[0]: r.split()[1:] for r in out.splitlines()}
    x0, u_c, label = np.array(rows["first"][:4], float), np.array(rows["first"][4:6], float), rows["first"][6]
    s = MPCSettings()
    Xs, Us = line_nominal(0.0, N, s.h)
    mc = MIQPController(settings=s, miqp=MIQPSettings(solver="bnb"))
    r = mc.control(x0, Xs, Us)
    assert label == r.family and np.max(np.abs(u_c - r.u)) <= 1e-5, (label, r.family, u_c, r.u)
    final = np.array(rows["final"][:4], float)
    assert abs(final[1]) < 1e-3 and abs(np.degrees(final[2])) < 1.0 and rows["final"][5] == "0", final
