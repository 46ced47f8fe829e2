"""Headings on the circle (issue 27, item 1): a sensor reports yaw in (-pi, pi]; wherever the
measured state meets a nominal the heading error is taken on the circle (dynamics/angles.py,
mirrored in the C tick), in the planner's start and in the success rules."""
import math
import shutil

import numpy as np
import pytest

from pushslider_cg.dynamics.angles import angle_diff, nearest_branch, wrap
from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.miqp import MIQPController, MIQPSettings
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.planning.planner import plan_path
from pushslider_cg.planning.tracking import PathTracker
from pushslider_cg.simulation.plant import Plant
from pushslider_cg.simulation.scenarios import make_scenario, straight_nominal
from pushslider_cg.simulation.simulate import run_closed_loop, summarize

TWO_PI = 2 * math.pi
# the same heading, either side of the cut at pi (the case)
ABOVE, BELOW = 3.1516, 3.1516 - TWO_PI  # -3.1316


def test_nearest_branch_and_wrap():
    assert nearest_branch(0.3, 0.0) == 0.3  # unchanged, bit for bit, within pi
    assert nearest_branch(BELOW, math.pi) == pytest.approx(ABOVE, abs=1e-12)
    assert nearest_branch(0.1, 10 * TWO_PI) == pytest.approx(0.1 + 10 * TWO_PI, abs=1e-12)
    assert nearest_branch(TWO_PI + 0.1, 0.0) == pytest.approx(0.1, abs=1e-12)
    assert wrap(math.pi) == math.pi and wrap(-math.pi) == math.pi
    assert wrap(3 * math.pi + 0.1) == pytest.approx(-math.pi + 0.1)
    assert np.allclose(angle_diff([0.1, -3.1], [TWO_PI, 3.1]), [0.1, TWO_PI - 6.2])


def _nominal_at_pi(N=35, h=0.03):
    return straight_nominal((0.0, 0.0), math.pi, 0.05, N, h)


def _u_both(ctrl_factory):
    Xs, Us = _nominal_at_pi(ctrl_factory().settings.N)
    out = []
    for th in (ABOVE, BELOW):
        c = ctrl_factory()  # a fresh controller each: no warm start in common
        out.append(np.array(c.control(np.array([0.0, 0.0, th, 0.0]), Xs, Us).u))
    return out


def test_fom_heading_on_the_circle():
    a, b = _u_both(FOMController)
    assert np.allclose(a, b, atol=1e-6), (a, b)
    assert not np.allclose(a, [0.0, -0.1])  # the wrong answer for -3.1316


def test_fom_heading_many_turns_ahead():
    """The nominal may be unwrapped (many turns): the measured yaw in (-pi, pi] still meets it."""
    Xs, Us = _nominal_at_pi()
    ref = FOMController().control(np.array([0.0, 0.0, ABOVE, 0.0]), Xs, Us).u
    Xs2 = Xs.copy()
    Xs2[2] += 6 * TWO_PI
    u = FOMController().control(np.array([0.0, 0.0, BELOW, 0.0]), Xs2, Us).u
    assert np.allclose(u, ref, atol=1e-6), (u, ref)


def test_miqp_bnb_heading_on_the_circle():
    s = MPCSettings(N=15)
    a, b = _u_both(lambda: MIQPController(settings=s, miqp=MIQPSettings(N=15, blocks=[1, 1, 13])))
    assert np.allclose(a, b, atol=1e-6), (a, b)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc is needed to build the C controller")
def test_c_controller_heading_on_the_circle():
    from pushslider_cg.embedded.ccontroller import CFOMController

    a, b = _u_both(CFOMController)
    assert np.allclose(a, b, atol=1e-6), (a, b)
    # and the C tick agrees with the Python tick on the wrapped heading
    p = _u_both(FOMController)[1]
    assert np.allclose(b, p, atol=1e-5), (b, p)


def test_planner_start_heading_modulo_2pi():
    goals = [[0.2, 0.05], [0.1, 0.15]]
    a = plan_path([0.0, 0.0, 0.1, 0.0], goals)
    b = plan_path([0.0, 0.0, TWO_PI + 0.1, 0.0], goals)
    assert a.t_end == pytest.approx(b.t_end, abs=1e-9)
    assert np.allclose(a.Xs, b.Xs, atol=1e-9)


def test_tracker_nearest_time_with_wrapped_headings():
    """A plan that turns through pi, projected from states whose heading is wrapped to (-pi, pi]."""
    plan = plan_path([0.0, 0.0, 0.0, 0.0], [[0.1, 0.15, 180.0], [0.0, 0.0, -90.0]])
    assert np.ptp(plan.Xs[2]) > math.pi  # it does cross the cut
    ta, tb = PathTracker(plan), PathTracker(plan)
    for tau in np.arange(0.0, plan.t_end, 0.1):
        x = plan.state_at([tau])[:, 0] + np.array([0.001, -0.001, 0.02, 0.0])
        xw = x.copy()
        xw[2] = wrap(x[2])
        assert tb.project(xw) == pytest.approx(ta.project(x), abs=1e-9)
        assert tb.deviation(xw) == pytest.approx(ta.deviation(x), abs=1e-9)
    assert ta.tau > plan.t_end - 0.5


class WrappedPlant(Plant):
    """A plant whose state (as its sensor reports it) has theta wrapped to (-pi, pi] every step."""

    def step(self, x, u, h, substeps=10):
        r = super().step(x, u, h, substeps)
        r.x = np.array(r.x, float)
        r.x[2] = wrap(r.x[2])
        return r


def _run(name, plant=None, **kw):
    sc = make_scenario(name, **kw)
    s = summarize(run_closed_loop(sc, FOMController(), plant or Plant()), sc, "fom", "osqp")
    return s


@pytest.fixture(scope="module")
def line_from_zero():
    """The line run from x0 = 0, once for both headings below (it was run once per heading)."""
    return _run("line")


@pytest.mark.parametrize("deg", [360.0, -720.0])
def test_line_start_heading_full_turns(deg, line_from_zero):
    """`run --set 'scenario.x0=[0,0,360,0]'` is the default start: it succeeds like x0 = 0."""
    s0 = line_from_zero
    s = _run("line", x0=(0.0, 0.0, deg, 0.0))
    assert s["success"], s["success_unmet"]
    assert abs(s["final_error"]["theta_deg"]) < 1.0
    assert s["final_error"]["y"] == pytest.approx(s0["final_error"]["y"], abs=1e-4)


@pytest.mark.slow
@pytest.mark.parametrize("name,kw", [("line", {"x0": (0.0, 0.0, 360.0, 0.0)}), ("targets", {}), ("poses", {}),
                                     ("poses", {"poses": [[0.0, 0.2, 180.0], [-0.15, 0.2, 180.0]], "duration": 40})])
def test_closed_loop_with_wrapped_heading_succeeds(name, kw):
    s = _run(name, WrappedPlant(), **kw)
    assert s["success"], s.get("success_unmet", s)
    assert s.get("fallbacks", 0) == 0
