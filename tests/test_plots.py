"""plots.make_plots: the four PNGs of a short line run and a short targets run."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from pushslider_cg.simulation import scenarios, simulate  # noqa: E402
from pushslider_cg.mpc.fom import FOMController  # noqa: E402
from pushslider_cg.dynamics.params import MPCSettings, SliderParams  # noqa: E402
from pushslider_cg.simulation.plant import Plant  # noqa: E402
from pushslider_cg.report.plots import make_plots  # noqa: E402

NAMES = ("path.png", "errors.png", "families.png", "timing.png")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _run(scenario, settings=None):
    log = simulate.run_closed_loop(scenario, FOMController(settings=settings), Plant())
    return log, simulate.summarize(log, scenario, "fom", "osqp")


@pytest.fixture(scope="module")
def line_run():
    sc = scenarios.LineScenario(duration=2.5)  # includes the perturbation at ~1.5 s
    log, summary = _run(sc)
    return log, summary, sc


@pytest.fixture(scope="module")
def targets_run():
    sc = scenarios.TargetsScenario(targets=((0.08, 0.0), (0.13, 0.03)), duration=4.0)
    log, summary = _run(sc, MPCSettings(v_t_max=0.3))
    return log, summary, sc


def _check_pngs(paths, out_dir):
    assert [p.name for p in paths] == list(NAMES)
    for p in paths:
        assert p.parent == out_dir and p.is_file(), p
        data = p.read_bytes()
        assert data[:8] == PNG_MAGIC, f"{p.name} is not a PNG"
        assert len(data) > 10_000, f"{p.name} is suspiciously small ({len(data)} bytes)"


def _not_blank(path):
    from matplotlib.image import imread

    img = imread(path)
    assert img.ndim == 3 and img.shape[0] > 300 and img.shape[1] > 500
    rgb = img[..., :3]
    assert float(rgb.var()) > 1e-3, f"{path.name} looks blank"
    # more than a few colours: lines, patches and text were drawn
    q = (rgb[::2, ::2].reshape(-1, 3) * 255).astype(np.uint32)
    assert np.unique((q[:, 0] << 16) | (q[:, 1] << 8) | q[:, 2]).size > 50


def test_line_plots(line_run, tmp_path):
    log, summary, sc = line_run
    assert summary["perturbed_at_s"] is not None
    paths = make_plots(log, summary, sc, SliderParams(), tmp_path)
    _check_pngs(paths, tmp_path)
    for p in paths:
        _not_blank(p)


def test_targets_plots(targets_run, tmp_path):
    log, summary, sc = targets_run
    assert summary["targets_reached"] >= 1  # so the switch markers are exercised
    out = tmp_path / "nested" / "dir"  # created when missing
    paths = make_plots(log, summary, sc, SliderParams(), out)
    _check_pngs(paths, out)
    _not_blank(out / "path.png")


def test_repeated_calls_do_not_leak_figures(line_run, tmp_path):
    """No pyplot state: calling twice gives identical files and never imports pyplot."""
    log, summary, sc = line_run
    a = make_plots(log, summary, sc, SliderParams(), tmp_path / "a")
    b = make_plots(log, summary, sc, SliderParams(), tmp_path / "b")
    for pa, pb in zip(a, b):
        assert pa.read_bytes() == pb.read_bytes(), pa.name
    assert "matplotlib.pyplot" not in sys.modules or _pyplot_imported_elsewhere()


def _pyplot_imported_elsewhere() -> bool:
    """Other tests may import pyplot; check make_plots alone does not, in a fresh interpreter."""
    code = (
        "import sys, pathlib, tempfile\n"
        "from pushslider_cg import scenarios, simulate\n"
        "from pushslider_cg.report.plots import make_plots\n"
        "from pushslider_cg.dynamics.params import SliderParams\n"
        "sc = scenarios.LineScenario(duration=0.3)\n"
        "log = simulate.RunLog('line'); log.final_state = sc.initial_state()\n"
        "s = simulate.summarize(log, sc, 'fom', 'osqp')\n"
        "make_plots(log, s, sc, SliderParams(), pathlib.Path(tempfile.mkdtemp()))\n"
        "sys.exit(1 if 'matplotlib.pyplot' in sys.modules else 0)\n"
    )
    return subprocess.run([sys.executable, "-c", code], capture_output=True).returncode == 0


def test_empty_log_still_plots(tmp_path):
    """A run that stopped before its first tick (e.g. already at the target) still gives figures."""
    sc = scenarios.TargetsScenario(targets=((0.0, 0.0),))
    log, summary = _run(sc)
    assert summary["ticks"] == 0
    paths = make_plots(log, summary, sc, SliderParams(), tmp_path)
    assert all(p.read_bytes()[:8] == PNG_MAGIC for p in paths)
