"""Open-loop agreement of the MuJoCo plant with the quasi-static Plant.

u = [0.05, v_t] held for 1 s from x = [0, 0, 0, p_y0], v_t in {0, 0.01, 0.03, -0.03},
p_y0 in {0, 0.02}, both supports; prints the final [x, y, theta_deg, p_y] of each and the
differences, the dominant modes, and the MuJoCo time per step.  Run: python tools/mujoco_openloop.py
"""
from __future__ import annotations

import math
import sys
from collections import Counter
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pushslider_cg.dynamics.params import SliderParams  # noqa: E402
from pushslider_cg.simulation.mujoco_plant import MuJoCoPlant, MuJoCoSettings  # noqa: E402
from pushslider_cg.simulation.plant import Plant  # noqa: E402

H, T = 0.03, 1.0


def run(plant, x0, u):
    x, modes = np.array(x0, float), Counter()
    if hasattr(plant, "reset"):
        plant.reset(x)  # a new experiment: at rest (step alone would keep the last run's twist)
    for _ in range(int(round(T / H))):
        r = plant.step(x, u, H)
        x = r.x
        modes.update(r.modes)
        if r.left_face or r.diverged:
            break
    return x, modes


def fmt(x):
    return f"[{x[0]:+.4f} {x[1]:+.4f} {math.degrees(x[2]):+7.2f} {x[3]:+.4f}]"


def main():
    params = SliderParams()
    model = Plant(params)
    print("final [x m, y m, theta deg, p_y m] after 1 s of u = [0.05, v_t]; d = MuJoCo - model")
    for support in ("uniform", "corners"):
        mj = MuJoCoPlant(params, MuJoCoSettings(support=support))
        print(f"\nsupport = {support}")
        print(f"{'v_t':>6} {'p_y0':>5}  {'model':36} {'MuJoCo':36} {'d':36} modes model / MuJoCo")
        for v_t in (0.0, 0.01, 0.03, -0.03):
            for p_y0 in (0.0, 0.02):
                x0, u = [0, 0, 0, p_y0], [0.05, v_t]
                xm, mm = run(model, x0, u)
                xj, mjm = run(mj, x0, u)
                d = xj - xm
                top = lambda c: ",".join(f"{k} {v / sum(c.values()):.0%}" for k, v in c.most_common(2))  # noqa: E731
                print(f"{v_t:6.2f} {p_y0:5.2f}  {fmt(xm):36} {fmt(xj):36} {fmt(d):36} {top(mm)} / {top(mjm)}")
        print(f"MuJoCo: {mj.step_time_s / mj.steps * 1e6:.1f} us per mj_step, "
              f"{mj.step_time_s / mj.steps * 1e3 * H / mj.settings.timestep:.2f} ms of mj_step per {H * 1e3:g} ms period")


if __name__ == "__main__":
    main()
