"""The OSQP range pyproject admits is the one tested: the C tick includes OSQP's private headers
(its workspace layout, to re-run the polish), so a release outside the range may break every
user's first build of the C controller. .ci/run runs this file (and the C controller's tests)
again with the range's oldest OSQP; the default run has the newest."""
import re
import sys
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pyproject's tomli
    import tomli as tomllib

import osqp

ROOT = Path(__file__).resolve().parent.parent


def _range():
    deps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    spec = next(d for d in deps if d.startswith("osqp"))
    lo = re.search(r">=([0-9.]+)", spec).group(1)
    hi = re.search(r"<([0-9.]+)", spec).group(1)
    return tuple(int(v) for v in lo.split(".")), tuple(int(v) for v in hi.split("."))


def test_the_installed_osqp_is_in_the_tested_range_and_the_range_is_closed():
    lo, hi = _range()  # an upper bound exists (a new release cannot arrive untested)
    have = tuple(int(v) for v in re.match(r"[0-9.]+", osqp.__version__).group(0).rstrip(".").split("."))
    assert lo <= have < hi, (osqp.__version__, lo, hi)

