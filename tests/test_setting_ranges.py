"""Every numeric setting has a range, checked before any work starts (issue 23, item 13).

The rule, for any value of any key of any section and scenario: the run command either starts
a run that will end (its tick count, horizon, delay FIFO, pushes and plan bounded) or exits 2
with one line naming the key; never a traceback.  The property test holds it on the layer the
command runs before its work (``config.load``: every section built and cross-checked); a few
real command runs show the exit code and the one line for the classes issue 23 found.

Examples per key: 4 in the default profile, 50 with ``HYPOTHESIS_PROFILE=ci`` (CI's slow run).  The counts and the time are
printed at the end of the module (``pytest -s``).
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

from in_process import main_in_process  # noqa: E402
from pushslider_cg import config  # noqa: E402
from pushslider_cg.dynamics.ranges import Range  # noqa: E402
from pushslider_cg.simulation.scenarios import MAX_PLAN_SAMPLES  # noqa: E402
from pushslider_cg.simulation.simulate import tick_count  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
SCENARIOS = ("line", "targets", "poses", "track")

settings.register_profile("default", max_examples=4, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("ci", max_examples=50, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "default")
settings.load_profile(PROFILE)

# What "a run that will end" means, in numbers stated here rather than read from the code's tables
MOST_TICKS = 1_000_000
MOST_HORIZON = 500
MOST_DELAY = 1000
MOST_SUBSTEPS = 1000
LONGEST_RUN_S = 3600.0


# ---------------------------------------------------------------------------
# Range itself
@pytest.mark.parametrize("r,inside,outside", [
    (Range(0.0, 3600.0, "s", lo_open=True), [1e-300, 1.0, 3600.0], [0.0, -1.0, 3600.0001, math.nan, math.inf]),
    (Range(0.001, 1.0, "s"), [0.001, 0.5, 1.0], [0.000999, 1.000001, -0.0]),
    (Range(0.0, 1.0, hi_open=True), [0.0, 0.999999], [1.0, -1e-12]),
    (Range(1, 500, integer=True), [1, 500], [0, 501, 2.0, True, 10**30, "3"]),
])
def test_a_range_holds_its_bounds(r, inside, outside):
    for v in inside:
        assert r.contains(v) and r.check("k", v) == v
    for v in outside:
        assert not r.contains(v)
        with pytest.raises(ValueError) as e:
            r.check("sec.key", v)
        msg = str(e.value)
        assert msg.startswith("sec.key ") and "\n" not in msg and repr(v) in msg and r.interval() in msg


def test_the_messages_keep_their_earlier_openings():
    """Earlier checks' wording (which users and tests know) begins each message; the range follows."""
    cases = [(Range(0.001, 1.0, "s"), 0, "h must be positive, got 0 (range: in [0.001, 1] s)"),
             (Range(0.0, 1.0, "m"), -1.0, "h must be >= 0, got -1.0 (range: in [0, 1] m)"),
             (Range(1, 9, integer=True), 0, "h must be an integer >= 1, got 0 (range: an integer in [1, 9])"),
             (Range(0.0, 1.0), "x", "h must be a number, got 'x' (range: in [0, 1])"),
             (Range(0.0, 1.0), math.nan, "h must be finite, got nan (range: in [0, 1])"),
             (Range(0.0, 3600.0, "s", lo_open=True), 1e308, "h must be in (0, 3600] s, got 1e+308")]
    for r, v, want in cases:
        with pytest.raises(ValueError) as e:
            r.check("h", v)
        assert str(e.value) == want


def test_every_key_of_every_section_has_a_range_or_is_not_a_number():
    """The one table (config.setting_ranges) lists every numeric key a user can set."""
    not_numbers = {"run": {"scenario", "mode"}, "scenario": {"reference", "path", "planner", "targets", "poses",
                                                              "obstacles", "contact"},
                   "plant": {"engine", "limit_surface", "support", "shape", "vertices"}, "model": {"shape", "vertices"},
                   "mpc": {"solver", "osqp_polish", "osqp_scaling"}, "adapt": {"estimate_c", "estimate_mu_p", "estimate_rate"},
                   "miqp": {"blocks", "solver", "algorithm", "fom_cutoff", "polish", "formulation", "options"}}
    for name in SCENARIOS:
        table = config.setting_ranges(name)
        for sec, keys in config.section_keys(name, with_miqp=True).items():
            missing = set(keys) - set(table.get(sec, {})) - not_numbers.get(sec, set())
            assert not missing, (name, sec, missing)
        for body in table.values():
            assert all(isinstance(text, str) and text for text in body.values())


# ---------------------------------------------------------------------------
# The property: any value of any key
def _toml(v) -> str:
    """A drawn value as the text a user types after --set KEY= (TOML)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v == math.inf else "-inf" if v == -math.inf else repr(v))
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)
    return "[" + ", ".join(_toml(e) for e in v) + "]"


SPECIAL = [0.0, -0.0, -1.0, 5e-324, 1e-300, 1e-9, 1e-4, 0.5, 1.0, 3.0, 1e3, 1e9, 1e308, -1e308,
           math.nan, math.inf, -math.inf]
numbers = st.one_of(st.sampled_from(SPECIAL), st.floats(allow_nan=True, allow_infinity=True),
                    st.integers(-3, 2000), st.sampled_from([10**20, -10**20, 2**63 - 1]))


def values_for(default):
    """Hostile values: numbers (0, negatives, subnormals, 1e308, nan, inf, huge ints), booleans,
    strings, lists of the wrong length, and lists of the right length with hostile entries."""
    anything = st.one_of(numbers, st.booleans(), st.text(alphabet="abc.x/ 0", max_size=4),
                         st.lists(numbers, max_size=6), st.lists(st.lists(numbers, max_size=4), max_size=3))
    if isinstance(default, list) and default and isinstance(default[0], list):  # goals, obstacles
        n = len(default[0])
        return st.one_of(anything, st.lists(st.lists(numbers, min_size=n, max_size=n), min_size=1, max_size=4))
    if isinstance(default, list):  # vectors
        return st.one_of(anything, st.lists(numbers, min_size=len(default), max_size=len(default)))
    return anything


def _defaults(name: str) -> dict:
    cfg = config.load(None, [], scenario=name, mode="miqp")
    return cfg.resolved()


CASES = []
for _name in SCENARIOS:
    _res = _defaults(_name)
    for _sec, _keys in config.section_keys(_name, with_miqp=True).items():
        if _sec == "run":
            continue
        for _key in _keys:
            CASES.append((_name, _sec, _key, _res.get(_sec, {}).get(_key)))

EXAMPLES: Counter = Counter()
OUTCOMES: Counter = Counter()
_T0 = time.perf_counter()


@pytest.fixture(scope="module", autouse=True)
def _report_counts():
    yield
    per_key = sorted(EXAMPLES.values())
    if per_key:
        print(f"\n[hypothesis profile {PROFILE}] {len(per_key)} keys, {sum(per_key)} examples "
              f"(per key min {per_key[0]}, median {per_key[len(per_key) // 2]}, max {per_key[-1]}); "
              f"outcomes {dict(OUTCOMES)}; {time.perf_counter() - _T0:.1f} s")


def _within_what_ends(cfg: config.RunConfig) -> None:
    """A configuration that validated: the run it starts is bounded."""
    sc, mpc, dist = cfg.make_scenario(), cfg.mpc_settings(), cfg.disturbance_settings()
    assert 1 <= mpc.N <= MOST_HORIZON and 0.001 <= mpc.h <= 1.0
    assert 0 < sc.duration and tick_count(sc.duration, mpc.h) <= MOST_TICKS
    if sc.name != "track":  # a track's duration is the reference's: bounded by the planned periods
        assert sc.duration <= LONGEST_RUN_S
    assert dist.delay_ticks <= MOST_DELAY and dist.pushes_rate_hz <= 1.0 / mpc.h + 1e-9
    assert 1 <= cfg.plant_settings().substeps <= MOST_SUBSTEPS
    for v in mpc.Q + mpc.Q_N + mpc.R + (mpc.v_n_max, mpc.v_t_max, mpc.osqp_eps):
        assert math.isfinite(v)
    if sc.name in ("targets", "poses") and sc.reference == "path":
        t, _ = sc.plan_duration_bound(cfg.model_params(), mpc)
        assert t / mpc.h <= MAX_PLAN_SAMPLES


def _one_value(name, sec, key, value) -> None:
    """The rule for one --set value: exit 2 with one line naming a key, or a run that ends."""
    EXAMPLES[(name, sec, key)] += 1
    text = f"{sec}.{key}={_toml(value)}"
    try:
        cfg = config.load(None, [text], scenario=name, mode="miqp" if sec == "miqp" else None)
    except ValueError as e:  # run.main prints it as "error: ..." and exits 2
        msg = str(e)
        OUTCOMES["exit 2"] += 1
        assert msg and "\n" not in msg, (text, msg)
        assert key in msg or any(f"{s}." in msg or f"[{s}]" in msg for s in config.SECTIONS), (text, msg)
        return
    OUTCOMES["runs"] += 1
    _within_what_ends(cfg)


# The slider's shape keys are another change's, still in progress (SliderParams): tested apart so
# that what they do is visible on its own
SHAPE_KEYS = {("plant", "shape"), ("model", "shape"), ("plant", "vertices"), ("model", "vertices")}


@pytest.mark.parametrize("name", SCENARIOS)
def test_any_value_of_any_key_exits_2_with_one_line_or_starts_a_run_that_ends(name):
    """Each example draws one hostile value for every key of the scenario (so every key gets the
    profile's number of examples) and holds the rule for each."""
    cases = [c for c in CASES if c[0] == name and (c[1], c[2]) not in SHAPE_KEYS]

    @given(data=st.data())
    def check(data):
        for _, sec, key, default in cases:
            _one_value(name, sec, key, data.draw(values_for(default), label=f"{sec}.{key}"))

    check()


@pytest.mark.parametrize("sec,key", sorted(SHAPE_KEYS))
def test_any_value_of_a_shape_key_exits_2_with_one_line(sec, key):
    default = next((c[3] for c in CASES if c[1:3] == (sec, key)), None)

    @given(value=values_for(default))
    def check(value):
        _one_value("line", sec, key, value)

    check()


def test_the_plan_bound_holds_for_plans_the_planner_makes():
    """plan_duration_bound (what refuses a plan too large to sample) is an upper bound of real plans,
    for goals far apart, near, behind, and with a tight turn."""
    from pushslider_cg.dynamics.params import MPCSettings, SliderParams
    from pushslider_cg.simulation.scenarios import make_scenario

    mpc, slider = MPCSettings(v_t_max=0.3), SliderParams()
    for kw in ({}, {"targets": [[-0.3, 0.0]]}, {"targets": [[0.01, 0.01], [0.0, 0.02]]},
               {"targets": [[1.0, 1.0], [-1.0, 0.5]], "turn_fraction": 0.1},
               {"poses": [[0.0, 0.1, 180.0], [0.2, -0.2, -90.0]]}):
        sc = make_scenario("poses" if "poses" in kw else "targets", **kw)
        bound, _ = sc.plan_duration_bound(slider, mpc)
        sc.attach(slider, mpc)
        sc.prepare(sc.initial_state())
        assert sc.plan.t_end <= bound, (kw, sc.plan.t_end, bound)


# ---------------------------------------------------------------------------
# The command itself, for the classes issue 23 found
def _run(out, *args):
    return subprocess.run([sys.executable, "-m", "pushslider_cg.run", *args, "--no-plots", "--quiet",
                           "--out", str(out)], capture_output=True, text=True, cwd=REPO, timeout=120)


@pytest.mark.parametrize("args,needle", [
    (["--set", "scenario.duration=1e308"], "scenario.duration must be in (0, 3600] s, got 1e+308"),
    (["--set", "scenario.velocity=5e-324"], "scenario.velocity must be in [0.0001, 1] m/s, got 5e-324"),
    (["--scenario", "targets", "--set", "scenario.turn_fraction=1e-9"], "scenario.turn_fraction must be in [0.05, 0.99]"),
    (["--scenario", "targets", "--set", "scenario.approach_length=1e9"], "scenario.approach_length must be in [0, 1] m"),
    (["--set", "disturbance.pushes_rate_hz=1e308"], "disturbance.pushes_rate_hz must be in [0, 1000] Hz"),
    pytest.param(["--set", "disturbance.pushes_rate_hz=100"], "disturbance.pushes_rate_hz must be in [0, 1 / mpc.h]",
                 marks=pytest.mark.slow),  # the rules between sections: shown in-process above, here end to end
    pytest.param(["--scenario", "targets", "--set", "scenario.velocity=0.001", "--set",
                  "scenario.targets=[[9, 9], [-9, -9]]"], "more than the 1,000,000 periods a plan may hold",
                 marks=pytest.mark.slow),
])
def test_the_command_refuses_them_in_one_line(args, needle, tmp_path, request):
    # the default run's cases through run.main in-process (an interpreter start each was ~0.6 s): the
    # message is the same; the slow cases (end to end) start a real process, and test_config checks for
    # one case that `python -m` hands the 2 to the shell
    if request.node.get_closest_marker("slow"):
        p = _run(tmp_path / "out", *args)
    else:
        p = main_in_process("run", *args, "--no-plots", "--quiet", "--out", str(tmp_path / "out"))
    assert p.returncode == 2, (p.returncode, p.stderr[-2000:])
    assert p.stderr.count("\n") == 1 and p.stderr.startswith("error: ") and needle in p.stderr, p.stderr
    assert "Traceback" not in p.stderr and p.stdout == ""
    assert not (tmp_path / "out").exists()  # refused before anything was made
