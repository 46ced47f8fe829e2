"""Issue 27, item 11: a longer horizon does worse on the line.  It is the tuning, not a defect
(docs/tuning.md); the user is told before a run whose horizon is beyond the tested range."""
import numpy as np
import pytest

from pushslider_cg import run
from pushslider_cg.run import TESTED_HORIZON_S, long_horizon_warning


@pytest.mark.parametrize("N, h", [(35, 0.03), (50, 0.03), (15, 0.1)])
def test_no_warning_within_the_tested_horizon(N, h):
    assert long_horizon_warning(N, h) is None


@pytest.mark.parametrize("N, h", [(51, 0.03), (80, 0.03), (200, 0.03), (16, 0.1)])
def test_warning_beyond_the_tested_horizon(N, h):
    w = long_horizon_warning(N, h)
    assert w is not None and "docs/tuning.md" in w and f"{N * h:.2f} s" in w
    assert N * h > TESTED_HORIZON_S


def test_run_warns_before_a_long_horizon(tmp_path, capsys):
    args = ["--set", "scenario.duration=0.09", "--no-plots", "--quiet"]
    assert run.main([*args, "--set", "mpc.N=80", "--out", str(tmp_path / "a")]) in (0, 1)
    assert "tested 1.5 s" in capsys.readouterr().err
    assert run.main([*args, "--set", "mpc.N=35", "--out", str(tmp_path / "b")]) in (0, 1)
    assert "tested 1.5 s" not in capsys.readouterr().err


def test_long_horizon_is_slow_not_unstable():
    """The finding of docs/tuning.md: at N = 200 the line's lateral error decays with the
    infinite-horizon time constant of the stage cost, 1 / (v sqrt(Q_y / Q_theta)) = 3.65 s."""
    from pushslider_cg.dynamics.params import MPCSettings, SliderParams
    from pushslider_cg.mpc.fom import FOMController
    from pushslider_cg.simulation.plant import Plant
    from pushslider_cg.simulation.scenarios import make_scenario
    from pushslider_cg.simulation.simulate import run_closed_loop

    settings = MPCSettings(N=200)
    # 130 ticks (3.9 s), not the line's 200: the decay after tick 60 is already the exponential one
    # (tau within 0.5 % of the one from 200 ticks), and it saves ~2 s of the default run
    log = run_closed_loop(make_scenario("line", duration=3.9), FOMController(SliderParams(), settings),
                          Plant(SliderParams()))
    y = log.array("x")[:, 1]
    assert len(y) == 130
    tau = (129 - 60) * settings.h / np.log(y[60] / y[129])
    expected = 1.0 / (0.05 * np.sqrt(settings.Q[1] / settings.Q[2]))
    assert 0.0 < y[129] < y[110] < y[85] < y[60]  # monotone, stable, slow
    assert tau == pytest.approx(expected, rel=0.15)
