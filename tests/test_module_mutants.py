"""Checks added for the survivors of tools/mutants.py's one-mutant-per-module probe (issue 23):
each test names the mutant it kills; the expected values are computed here, independently."""
import math

from scipy import integrate

from pushslider_cg.dynamics import codegen
from pushslider_cg.dynamics.params import SliderParams, mean_radius_rectangle


def test_write_rewrites_a_changed_file_and_only_it(tmp_path):
    """Kills codegen_no_rewrite: a generated file edited (or stale) is written again."""
    files = [codegen.GeneratedFile("a.c", "int a;\n"), codegen.GeneratedFile("b.c", "int b;\n")]
    assert codegen.write(tmp_path, files) == ["a.c", "b.c"]
    (tmp_path / "b.c").write_text("int stale;\n")
    assert codegen.write(tmp_path, files) == ["b.c"] and (tmp_path / "b.c").read_text() == "int b;\n"
    assert codegen.write(tmp_path, files) == []  # idempotent
    assert codegen.stale(tmp_path, files) == []


def test_mean_radius_of_a_12_x_5_rectangle_is_the_integral():
    """Kills params_mean_radius_unit: the mean |r| over the rectangle by numerical quadrature."""
    a, b = 0.12, 0.05
    val, _ = integrate.dblquad(lambda y, x: math.hypot(x, y), -a / 2, a / 2, -b / 2, b / 2, epsabs=1e-12)
    assert abs(mean_radius_rectangle(a, b) - val / (a * b)) < 1e-9
    assert abs(SliderParams(a=a, b=b).c - val / (a * b)) < 1e-9
