"""The Python API in one closed loop (docs/api.md).

A slider starts 5 mm beside and 10 degrees off a straight line along x; the
Family-of-Modes controller pushes it back onto the line while a plant with a different
pusher friction (model mismatch) is simulated.  Then the same loop with the generated C
controller, when it can be built on this machine.

    python examples/api_example.py
"""
import math

import numpy as np

import pushslider_cg as ps

H, N, SPEED, SECONDS = 0.03, 35, 0.05, 4.0  # period s, horizon steps, m/s, s


def closed_loop(controller, plant: ps.Plant, x0) -> np.ndarray:
    """Push along the x axis from the origin; return the state after SECONDS."""
    x = np.array(x0, float)
    for k in range(ps.tick_count(SECONDS, H)):
        t = k * H
        # the nominal from now on: straight along x at SPEED (Xs (4, N+1), Us (2, N))
        Xs, Us = ps.straight_nominal((0.0, 0.0), 0.0, SPEED, N, H, t0=t)
        u = controller.control(x, Xs, Us).u  # [v_n, v_t] m/s, held for one period
        x = plant.step(x, u, H).x  # [x m, y m, theta rad, p_y m]
    return x


def report(name: str, x: np.ndarray) -> None:
    ref = np.array([SPEED * ps.tick_count(SECONDS, H) * H, 0.0, 0.0, 0.0])  # where the nominal is then
    e = x - ref
    print(f"{name}: final error x {e[0] * 1e3:+.2f} mm, y {e[1] * 1e3:+.2f} mm, "
          f"theta {math.degrees(e[2]):+.2f} deg, contact p_y {x[3] * 1e3:+.2f} mm")


def main() -> None:
    model = ps.SliderParams()  # Table 1 of the paper; c computed from the footprint
    plant = ps.Plant(model.with_(mu_p=0.25))  # the real slider: less pusher friction
    settings = ps.MPCSettings(N=N, h=H)
    x0 = [0.0, 0.005, math.radians(10.0), 0.0]  # radians in Python

    report("FOMController (Python, OSQP)", closed_loop(ps.FOMController(model, settings), plant, x0))

    try:
        from pushslider_cg.embedded.ccontroller import CFOMController

        c_controller = CFOMController(model, settings)  # generated and compiled on first use
    except (RuntimeError, OSError, ImportError) as e:  # no C compiler, no OSQP code generation, ...
        print(f"CFOMController: not available on this machine ({str(e).splitlines()[0]}); "
              f"try: python -m pushslider_cg.build --controller")
        return
    with c_controller:
        report("CFOMController (generated C)", closed_loop(c_controller, plant, x0))


if __name__ == "__main__":
    main()
