"""SliderParams: Table 1 defaults, validation, c override, from_dict."""
from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pushslider_cg.dynamics.params import SliderParams  # noqa: E402

FIELDS = ("mu_p", "mu_g", "m", "a", "b", "g")
BAD_VALUES = [0, 0.0, -1, -1e-12, float("nan"), float("inf"), float("-inf"), "abc", None]
BAD_IDS = ["zero", "zero_float", "negative", "tiny_negative", "nan", "inf", "minus_inf",
           "string", "none"]


def _names_field(message: str, name: str) -> bool:
    return re.search(rf"(?<![A-Za-z0-9_]){re.escape(name)}(?![A-Za-z0-9_])", message) is not None


def test_defaults_are_table_1():
    p = SliderParams()
    assert (p.mu_p, p.mu_g, p.m, p.a, p.b, p.g) == (0.3, 0.35, 1.05, 0.09, 0.09, 9.81)
    assert p.c_override is None
    assert p.p_x == -0.045
    assert p.f_max == pytest.approx(0.35 * 1.05 * 9.81, rel=1e-15)
    np.testing.assert_array_equal(p.vector(), [p.c, 0.3, 0.09])


@pytest.mark.parametrize("name", FIELDS)
@pytest.mark.parametrize("value", BAD_VALUES, ids=BAD_IDS)
def test_field_rejects_invalid(name, value):
    if name == "mu_p" and value == 0:
        assert SliderParams(mu_p=value).mu_p == 0.0  # the frictionless contact (test_frictionless.py)
        return
    with pytest.raises(ValueError) as exc:
        SliderParams(**{name: value})
    assert _names_field(str(exc.value), name), str(exc.value)


@pytest.mark.parametrize("value", BAD_VALUES[:-1], ids=BAD_IDS[:-1])
def test_c_override_rejects_invalid(value):
    with pytest.raises(ValueError) as exc:
        SliderParams(c_override=value)
    msg = str(exc.value)
    assert _names_field(msg, "c") or _names_field(msg, "c_override"), msg


@pytest.mark.parametrize("name", FIELDS)
def test_valid_values_accepted(name):
    p = SliderParams(**{name: 0.123})
    assert getattr(p, name) == 0.123
    assert isinstance(getattr(p, name), float)


def test_c_override():
    p = SliderParams(c_override=0.05)
    assert p.c == 0.05
    assert p.m_max == pytest.approx(p.f_max * 0.05, rel=1e-15)
    assert p.vector()[0] == 0.05
    q = SliderParams()
    assert q.m_max == pytest.approx(q.f_max * q.c, rel=1e-15)
    assert q.c != 0.05
    r = q.with_(c=0.05)
    assert r.c == 0.05 and r.c_override == 0.05
    assert r.m_max == pytest.approx(r.f_max * 0.05, rel=1e-15)
    # the override does not depend on geometry; the computed c does
    assert SliderParams(a=0.2, c_override=0.05).c == 0.05
    assert SliderParams(a=0.2).c > q.c


def test_from_dict_valid():
    p = SliderParams.from_dict({"mu_p": 0.5, "a": 0.1, "c": 0.04})
    assert p.mu_p == 0.5 and p.a == 0.1 and p.c == 0.04
    assert SliderParams.from_dict({}) == SliderParams()


def test_from_dict_rejects_unknown_keys():
    with pytest.raises(ValueError) as exc:
        SliderParams.from_dict({"mu_p": 0.3, "frobnicate": 1, "zeta": 2}, where="cfg.slider")
    msg = str(exc.value)
    assert "frobnicate" in msg and "zeta" in msg and "cfg.slider" in msg, msg


def test_from_dict_invalid_value_names_field():
    with pytest.raises(ValueError) as exc:
        SliderParams.from_dict({"mu_g": -0.2}, where="cfg.slider")
    msg = str(exc.value)
    assert _names_field(msg, "mu_g") and "cfg.slider" in msg, msg
    with pytest.raises(ValueError) as exc:
        SliderParams.from_dict({"c": math.nan})
    assert _names_field(str(exc.value), "c"), str(exc.value)
