"""A short face-switching run shared by test_plots.py and test_animation.py: the 9 cm square
pushed from the origin to (0, 0.15) at heading 0 by the face planner (docs/faces.md), which
moves the pusher from face 1 (x = -a/2) round the slider to face 2 (y = -b/2) and pushes there.
In process, about 2 s."""
from __future__ import annotations

from functools import lru_cache

from pushslider_cg.dynamics.geometry import shape_of
from pushslider_cg.dynamics.params import MPCSettings, SliderParams
from pushslider_cg.mpc.fom import FOMController
from pushslider_cg.simulation import scenarios, simulate
from pushslider_cg.simulation.face_switching import face_loop
from pushslider_cg.simulation.plant import Plant
from pushslider_cg.simulation.track import plan_before_run

POSE = [0.0, 0.15, 0.0]


@lru_cache(maxsize=1)
def face_run():
    """(log, summary, scenario, slider) of the run; the same objects on every call."""
    slider, mpc = SliderParams(), MPCSettings()
    sc = scenarios.make_scenario("poses", planner="faces", poses=[POSE])
    plan_before_run(sc, slider, mpc)
    controller, plant = face_loop(sc, lambda s, m: FOMController(s, m), lambda p: Plant(p), slider, slider, mpc,
                                  shape_of)
    log = simulate.run_closed_loop(sc, controller, plant)
    summary = simulate.summarize(log, sc, "fom", "osqp")
    return log, summary, sc, slider
