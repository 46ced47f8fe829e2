"""Plan a nominal through two poses and track it with the FOM controller, from Python.

    python examples/arrive_example.py

Angles: radians in Python (the goal list below uses degrees, as the TOML does, in its
third entry; Goal(xy, theta) objects take radians).
"""
import math

import numpy as np

import pushslider_cg as ps

slider, mpc = ps.SliderParams(), ps.MPCSettings(v_t_max=0.3, Q=(30, 30, 3, 0), Q_N=(600, 600, 60, 0))
x = np.zeros(4)  # [x m, y m, theta rad, p_y m]
plan = ps.plan_path(x, [[0.30, 0.15, 90.0], [0.05, 0.35, 180.0]], slider, mpc)
print(f"planned {plan.t_end:.2f} s of pushing in {plan.plan_time_s * 1e3:.1f} ms: "
      + ", ".join(f"{k} {L * 100:.1f} cm" for k, L, _ in plan.segments))
print(f"turning radius {plan.primitives.radius * 100:.1f} cm (turn_fraction {ps.PlannerSettings().turn_fraction})")

ctrl, plant = ps.FOMController(slider, mpc), ps.Plant(slider.with_(mu_p=0.25))  # a plant with less friction
tracker = ps.PathTracker(plan)
for k in range(int(plan.t[-1] / mpc.h)):
    tracker.project(x)  # the nominal time nearest the slider (it may lag the clock)
    if tracker.at_end:
        break
    Xs, Us = tracker.window(mpc.N, mpc.h)  # (4, N+1), (2, N)
    x = plant.step(x, ctrl.control(x, Xs, Us).u, mpc.h).x
goal = plan.Xs[:, -1]
print(f"at rest after {k * mpc.h:.2f} s: {math.dist(x[:2], goal[:2]) * 1e3:.2f} mm and "
      f"{abs(math.degrees(x[2] - goal[2])):.2f} deg from the last pose")
