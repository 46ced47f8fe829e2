"""The public Python API (docs/api.md): exports, docstrings, names as in TOML, the example,
and a project that is self-contained (no reference to background material outside it)."""
from __future__ import annotations

import inspect
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pushslider_cg as ps

REPO = Path(__file__).resolve().parent.parent


def test_import_is_lazy_and_never_imports_matplotlib():
    code = ("import sys, pushslider_cg as ps\n"
            "heavy = [m for m in ('pushslider_cg.mpc.fom', 'pushslider_cg.dynamics.native', 'casadi', 'matplotlib') if m in sys.modules]\n"
            "assert not heavy, heavy\n"
            "ps.FOMController, ps.Plant, ps.run_closed_loop, ps.straight_nominal, ps.summarize\n"
            "assert 'matplotlib' not in sys.modules\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 0, p.stderr


def test_every_export_resolves_and_has_a_docstring():
    for name in ps.__all__:
        obj = getattr(ps, name)
        if inspect.isclass(obj) or inspect.isfunction(obj):
            assert (obj.__doc__ or "").strip(), f"{name} has no docstring"
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        ps.nope  # noqa: B018


@pytest.mark.parametrize("name,words", [
    ("FOMController", ["x0", "(4,)", "(4, N+1)", "(2, N)", "rad", "m/s", "fallback"]),
    ("ControlResult", ["(2,)", "m/s", "(4, N)", "rad"]),
    ("SliderParams", ["[kg]", "[m]", "c_override", "c:"]),
    ("MPCSettings", ["[s]", "m/s", "rad"]),
    ("Plant", ["(4,)", "(2,)", "rad", "m/s"]),
    ("straight_nominal", ["(4, N+1)", "(2, N)", "[rad]", "[m/s]"]),
    ("run_closed_loop", ["(4,)", "rad", "m/s"]),
    ("make_scenario", ["deg", "radians"]),
    ("summarize", ["success_rule", "ms"]),
])
def test_docstrings_state_units_and_shapes(name, words):
    doc = getattr(ps, name).__doc__
    for w in words:
        assert w in doc, (name, w)
    assert "degrees" in ps.__doc__ and "radians" in ps.__doc__  # the package says which is which


def test_slider_takes_c_as_in_toml_and_c_override_as_before():
    a, b = ps.SliderParams(c=0.03), ps.SliderParams(c_override=0.03)
    assert a == b and hash(a) == hash(b) and a.c == 0.03 and a.c_override == 0.03
    assert ps.SliderParams.from_dict({"c": 0.03}) == a
    assert ps.SliderParams(c=None).c == pytest.approx(0.0344338, abs=1e-7)  # computed from a, b
    with pytest.raises(ValueError, match="c or c_override"):
        ps.SliderParams(c=0.03, c_override=0.04)
    with pytest.raises(ValueError, match="c must be positive"):
        ps.SliderParams(c=-1)
    # the same keys as [plant] / [model]
    from pushslider_cg.dynamics.params import SLIDER_KEYS

    assert set(inspect.signature(ps.SliderParams).parameters) - {"c_override"} == set(SLIDER_KEYS)


def test_mpc_settings_fields_are_the_mpc_keys():
    from pushslider_cg.config import section_keys

    assert set(section_keys()["mpc"]) == set(ps.MPCSettings().to_dict())


def test_straight_nominal_against_the_line_it_describes():
    N, h, v, heading = 5, 0.03, 0.05, math.radians(30)
    Xs, Us = ps.straight_nominal((0.1, -0.2), heading, v, N, h, t0=0.3)
    assert Xs.shape == (4, N + 1) and Us.shape == (2, N)
    t = 0.3 + h * np.arange(N + 1)
    np.testing.assert_allclose(Xs[0], 0.1 + v * t * math.cos(heading), rtol=0, atol=1e-15)
    np.testing.assert_allclose(Xs[1], -0.2 + v * t * math.sin(heading), rtol=0, atol=1e-15)
    assert np.all(Xs[2] == heading) and np.all(Xs[3] == 0) and np.all(Us == [[v], [0]])
    # a nominal from the helper is consistent with the plant: pushing straight on it sticks
    x = Xs[:, 0]
    step = ps.Plant().step(x, Us[:, 0], h)
    np.testing.assert_allclose(step.x, Xs[:, 1], atol=1e-12)
    from pushslider_cg.simulation.scenarios import _straight_nominal

    assert _straight_nominal is ps.straight_nominal  # the former private name still works
    for bad, needle in [((N, 0.0), "h must be positive"), ((0, h), "N must be an integer >= 1")]:
        with pytest.raises(ValueError, match=needle):
            ps.straight_nominal((0, 0), 0.0, v, *bad)


def test_the_example_runs_and_recovers(tmp_path):
    """examples/api_example.py from another folder (as CI runs it)."""
    p = subprocess.run([sys.executable, str(REPO / "examples" / "api_example.py")], capture_output=True, text=True,
                       cwd=tmp_path, timeout=600)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.strip().splitlines()
    pat = re.compile(r"final error x ([-+\d.]+) mm, y ([-+\d.]+) mm, theta ([-+\d.]+) deg")
    py = pat.search(lines[0])
    assert lines[0].startswith("FOMController (Python, OSQP)") and py, p.stdout
    # from 5 mm and 10 deg off, with a mismatched plant: back within the line run's success band
    assert abs(float(py.group(2))) < 1.0 and abs(float(py.group(3))) < 1.0, lines[0]
    assert len(lines) == 2, p.stdout
    if lines[1].startswith("CFOMController (generated C)"):
        c = pat.search(lines[1])
        assert c and all(abs(float(c.group(i)) - float(py.group(i))) <= 0.02 for i in (1, 2, 3)), p.stdout
    else:
        assert "not available on this machine" in lines[1] and "pushslider_cg.build --controller" in lines[1]


def test_api_doc_mentions_every_export():
    doc = (REPO / "docs" / "api.md").read_text()
    for name in ps.__all__:
        assert f"`{name}" in doc or f"{name}(" in doc or f"-> {name}`" in doc, name


# ---------------------------------------------------------------------------------------------
# the project is self-contained
# ---------------------------------------------------------------------------------------------
OUTSIDE = ("../" + "shared", "MODEL" + "_NOTES")  # spelled so that this file does not contain them


def _project_files():
    try:
        listed = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=REPO,
                                capture_output=True, text=True, check=True).stdout.split()
        files = [REPO / f for f in listed]
    except (OSError, subprocess.CalledProcessError):
        files = [f for d in ("pushslider_cg", "docs", "tests", "examples", "generated") for f in (REPO / d).rglob("*")]
        files += [REPO / "README.md", REPO / "pyproject.toml", REPO / "build_codegen.py"]
    return [f for f in files if f.is_file()]


def test_no_project_file_refers_to_background_material_outside_it():
    files = _project_files()
    assert any(f.name == "README.md" for f in files) and any(f.name == "model.py" for f in files)
    bad = []
    for f in files:
        try:
            text = f.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue  # binary files
        bad += [f"{f.relative_to(REPO)}: {w}" for w in OUTSIDE if w in text]
    assert not bad, bad


def test_model_doc_derives_and_lists_the_corrections():
    doc = (REPO / "docs" / "model.md").read_text()
    for needle in ("limit surface", "c = m_max / f_max", "b_1 = [-p_y, p_x] / D", "c_2 = [-gamma_t, 1]",
                   "[I + h A_j]", "epsilon = 0.005", "p_y_max = 0.0225", "0.382598 a", "radians"):
        assert needle in doc, needle
    # the figures it quotes are what this code computes
    from pushslider_cg.dynamics import native

    g = np.asarray(native.load().fn["pscg_dynamics"](np.zeros(4), [0.05, 0], ps.SliderParams().vector())[1]).ravel()
    assert f"+{g[0]:.4f}, {g[1]:.4f}" in doc
    g2 = np.asarray(native.load().fn["pscg_dynamics"](np.array([0, 0, 0, 0.0225]), [0.05, 0],
                                                       ps.SliderParams().vector())[1]).ravel()
    assert f"{g2[0]:.4f}, {g2[1]:.4f}" in doc


def test_the_example_says_how_to_build_the_c_controller_when_it_cannot(monkeypatch, capsys):
    import importlib.util

    from pushslider_cg.embedded import ccontroller, controller_codegen

    spec = importlib.util.spec_from_file_location("api_example", REPO / "examples" / "api_example.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    monkeypatch.setattr(example, "SECONDS", 0.3)  # the Python loop is not what this checks

    def no_compiler(*a, **k):
        raise controller_codegen.ControllerBuildError("compiling pscg_fom.c failed (cc: not found)\ndetails")

    monkeypatch.setattr(ccontroller, "CFOMController", no_compiler)
    example.main()
    out = capsys.readouterr().out.splitlines()
    assert out[-1] == ("CFOMController: not available on this machine (compiling pscg_fom.c failed (cc: not found)); "
                       "try: python -m pushslider_cg.build --controller")


@pytest.mark.parametrize("name", ["line", "targets"])
def test_configured_angles_are_degrees_and_states_radians(name):
    """x0 and perturbation take theta in degrees, as every other configuration vector."""
    sc = ps.make_scenario(name, x0=[0.0, 0.0, 30.0, 0.0])
    assert sc.initial_state()[2] == pytest.approx(math.radians(30.0), rel=1e-15)
    sc = ps.make_scenario(name, perturbation=[0.0, 0.0, 15.0, 0.0])
    assert sc.delta()[2] == pytest.approx(math.radians(15.0), rel=1e-15)
