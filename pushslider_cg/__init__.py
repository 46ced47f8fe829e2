"""pushslider_cg: the pusher-slider of Hogan & Rodriguez (WAFR 2016) as generated C and
real-time Family-of-Modes MPC.

The public Python API (documented in docs/api.md)::

    import pushslider_cg as ps

    ctrl = ps.FOMController(ps.SliderParams(), ps.MPCSettings())
    plant = ps.Plant(ps.SliderParams(mu_p=0.25))
    Xs, Us = ps.straight_nominal((0.0, 0.0), 0.0, 0.05, N=35, h=0.03)
    u = ctrl.control(x, Xs, Us).u        # x = [x m, y m, theta rad, p_y m]
    x = plant.step(x, u, 0.03).x

Units are SI and angles are radians in Python (and in the generated C); only the TOML
configuration and the command line give angles in degrees (``theta deg`` entries of
``perturbation``, ``noise_std``, ``push_max``).  Names match the TOML keys
(``SliderParams(c=...)`` is the ``c`` of ``[plant]`` / ``[model]``; ``MPCSettings``
fields are the ``[mpc]`` keys).

Everything but the settings classes is imported on first use, so ``import
pushslider_cg`` stays cheap and never imports matplotlib.
"""

from .dynamics.params import MPCSettings, SliderParams

__version__ = "0.1.0"

# name -> module that defines it (imported on first access, PEP 562)
_LAZY = {
    # the controller and the plant
    "FOMController": "mpc.fom", "ControlResult": "mpc.fom",
    "Plant": "simulation.plant", "StepResult": "simulation.plant",
    # plants the controller was not derived from, and the online estimate of c
    "make_plant": "simulation.plants", "PlantSettings": "simulation.plants",
    "ExactPlant": "simulation.limit_surface", "MuJoCoPlant": "simulation.mujoco_plant",
    "MuJoCoSettings": "simulation.mujoco_plant",
    "AdaptiveController": "mpc.adaptation", "AdaptSettings": "mpc.adaptation",
    # the exact hybrid MPC (branch and bound over mode schedules, or Bonmin)
    "MIQPController": "miqp", "MIQPSettings": "miqp",
    # closed loop and metrics
    "run_closed_loop": "simulation.simulate", "summarize": "simulation.simulate", "RunLog": "simulation.simulate",
    "Tick": "simulation.simulate", "tick_count": "simulation.simulate",
    # scenarios and nominal trajectories
    "make_scenario": "simulation.scenarios", "straight_nominal": "simulation.scenarios",
    "SCENARIOS": "simulation.scenarios",
    # disturbances and the configuration files of the commands
    "DisturbanceSettings": "simulation.disturbances",
    "RunConfig": "config", "load_config": "config",
    # the generated C controller through ctypes (compiled on first use), and the blocked MIQP as one
    "CFOMController": "embedded.ccontroller", "blocked_miqp_controller": "embedded.ccontroller",
    # the reference planner (targets / poses: reference = "path") and its tracker
    "plan_path": "planning.planner", "Plan": "planning.planner", "PlannerSettings": "planning.planner",
    "Goal": "planning.planner", "PlanningError": "planning.planner", "PathTracker": "planning.tracking",
    # a run's figures and its animation, from a RunLog and its scenario or a run folder (matplotlib)
    "plot_run": "report.run_files", "animate": "report.animation",
}
_RENAMED = {"load_config": "load"}  # public name -> name in its module

__all__ = ["SliderParams", "MPCSettings", *_LAZY]


def __getattr__(name):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'pushslider_cg' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f".{module}", __name__), _RENAMED.get(name, name))
    globals()[name] = value  # next time without __getattr__
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
