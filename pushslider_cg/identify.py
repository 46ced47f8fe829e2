"""``python -m pushslider_cg.identify``: estimate the limit-surface length c (and mu_p) from data.

Fits the model's one-step prediction (the quasi-static equations of dynamics/model.py with
c and mu_p free) to observed next states by least squares, and prints each estimate with its
95 % interval (a bootstrap over pushes and the Jacobian's), the residual RMS before and
after; ``--out`` writes a ``[model]`` section that ``run --config`` reads.  The estimation is
``simulation/identification.py``; this module is its command line.

Data, one of:

* CSV: the project's trajectory.csv (``run --out DIR`` writes DIR/trajectory.csv; columns
  t, x, y, theta, p_y, v_n, v_t used, plant_mode "separate" rows dropped), or a robot log
  with columns t [s], x, y [m], theta [rad] (or theta_deg [deg]) of the slider in the world
  frame and pusher_x, pusher_y [m] of the pusher (world frame), optional contact (1/0) and
  push (experiment id).  p_y and the pusher velocity in the slider frame come from finite
  differences.  The slider's geometry (a, b) is the [model]'s (--config / --set model.a=...);
* --probe: scripted pushes u = [v_n, v_t] held for --push-s seconds from each --p-y0, with each
  --v-t, on the plant of the [plant] section (--set plant.engine=mujoco,
  --set plant.limit_surface=exact --set plant.support=corners, --set plant.c=0.047, ...).
"""
from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from . import config as config_mod
from . import user_input

EXAMPLES = """\
examples:
  python -m pushslider_cg.identify --probe --set plant.c=0.047                 # the project's plant, known c
  python -m pushslider_cg.identify --probe --set plant.engine=mujoco --set plant.support=corners --scan
  python -m pushslider_cg.identify --probe --set plant.limit_surface=exact --set plant.support=uniform
  python -m pushslider_cg.identify runs/targets/trajectory.csv --out model.toml
  python -m pushslider_cg.run --scenario targets --config model.toml          # ... the identified model

robot log columns: t, x, y, theta (or theta_deg), pusher_x, pusher_y [, contact, push]
  (SI units, world frame; the pusher's centre or contact point; one row per sample)
exit codes: 0 done; 2 a bad argument, file, column, too few samples or MuJoCo missing.
"""


def _floats(text: str, option: str, n: int | None = None) -> list[float]:
    try:
        vals = [float(v) for v in text.replace(" ", "").strip("[]").split(",") if v != ""]
    except ValueError:
        raise ValueError(f"{option} expects numbers separated by commas, got {text!r}") from None
    if not vals or (n is not None and len(vals) != n):
        raise ValueError(f"{option} expects {n or 'some'} number(s) separated by commas, got {text!r}")
    return vals


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m pushslider_cg.identify", description=__doc__.split("\n\n")[0].split(": ", 1)[1],
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", nargs="?", type=Path, default=None,
                    help="trajectory.csv of a run, or a robot log (columns: see below)")
    ap.add_argument("--probe", action="store_true", help="scripted probe pushes on the [plant] instead of a CSV")
    ap.add_argument("--config", type=Path, default=None,
                    help="TOML with [plant] (the probed plant) and [model] (the prior: geometry, start values)")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="override one setting (repeatable), e.g. --set plant.engine=mujoco --set model.a=0.1")
    ap.add_argument("--fit", default="c,mu_p", help="parameters to fit: c,mu_p (default) or c or mu_p")
    ap.add_argument("--bootstrap", type=int, default=200, metavar="N",
                    help="bootstrap resamples of the pushes (default 200; 0: the Jacobian interval only)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the bootstrap and of --noise-std (default 0)")
    ap.add_argument("--block", type=float, default=1.0, metavar="S",
                    help="a long CSV is cut into groups of S seconds for the bootstrap (default 1)")
    ap.add_argument("--horizon", type=int, default=1, metavar="H",
                    help="fit the H-step prediction (windows of H chained periods; default 1: one-step)")
    ap.add_argument("--scan", action="store_true",
                    help="also scan c against the open-loop prediction error of the pushes (groups)")
    ap.add_argument("--out", type=Path, default=None, help="write the [model] section to this TOML file")
    ap.add_argument("--force", action="store_true", help="overwrite an existing --out / --log file")
    probe = ap.add_argument_group("probe pushes (--probe)")
    probe.add_argument("--p-y0", default="-0.02,0,0.02", metavar="LIST", help="contact points p_y0 [m] (default -0.02,0,0.02)")
    probe.add_argument("--v-t", default="-0.05,-0.025,0,0.025,0.05", metavar="LIST",
                       help="tangential pusher velocities [m/s] (default -0.05,-0.025,0,0.025,0.05)")
    probe.add_argument("--v-n", type=float, default=0.05, help="normal pusher velocity [m/s] (default 0.05)")
    probe.add_argument("--push-s", type=float, default=1.0, help="duration of each push [s] (default 1)")
    probe.add_argument("--noise-std", default=None, metavar="X,Y,THETA_DEG,P_Y",
                       help="measurement noise added to the probed states [m, m, deg, m]")
    probe.add_argument("--log", type=Path, default=None, help="write the probe pushes as a robot log CSV")
    ap.add_argument("--quiet", action="store_true", help="no progress")
    return ap


def _check_new_file(path: Path | None, option: str, force: bool) -> None:
    if path is None:
        return
    if path.exists() and not path.is_dir() and not force:
        raise ValueError(f"{option} {str(path)!r} exists; give --force to overwrite it")
    user_input.check_output_file(path, option)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    args = build_parser().parse_args(argv)
    from .simulation import identification as idf

    try:
        if (args.csv is None) == (not args.probe):
            raise ValueError("give a CSV file or --probe (one of them)")
        fit = tuple(k.strip() for k in args.fit.split(",") if k.strip())
        bad = [k for k in fit if k not in idf.PARAMS]
        if bad or not fit:
            raise ValueError(f"--fit takes c, mu_p or c,mu_p, got {args.fit!r}")
        if args.horizon < 1:
            raise ValueError(f"--horizon must be >= 1, got {args.horizon}")
        if args.bootstrap < 0:
            raise ValueError(f"--bootstrap must be >= 0, got {args.bootstrap}")
        if not args.block > 0:
            raise ValueError(f"--block must be positive, got {args.block}")
        cfg = config_mod.load(args.config, args.overrides)
        prior = cfg.model_params()
        _check_new_file(args.out, "--out", args.force)
        _check_new_file(args.log, "--log", args.force)
        if args.probe:
            samples, logs = _probe(args, cfg, idf)
        else:
            text = user_input.read_text_file(args.csv, "CSV")
            samples = idf.samples_from_csv(text, prior, args.block, where=str(args.csv))
            logs = None
        result = idf.identify(samples, prior, fit, bootstrap=args.bootstrap, seed=args.seed,
                              progress=_bar("bootstrap", args.quiet), horizon=args.horizon)
    except (ValueError, ImportError) as e:  # IdentificationError is a ValueError
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted (Ctrl-C); nothing written", file=sys.stderr)
        return 130
    if not args.quiet:
        print(file=sys.stderr)
    for line in result.lines():
        print(line)
    if args.scan:
        for line in scan_lines(samples, result, idf):
            print(line)
    if args.log is not None and logs is not None:
        args.log.write_text(idf.robot_log_csv(logs, cfg.plant_params()))
        print(f"wrote the probe pushes to {args.log}")
    if args.out is not None:
        command = "python -m pushslider_cg.identify " + " ".join(shlex.quote(a) for a in argv)
        args.out.write_text(idf.to_toml(result, command))
        print(f"wrote [model] to {args.out} (python -m pushslider_cg.run --config {args.out})")
    return 0


def _bar(label: str, quiet: bool):
    if quiet:
        return None
    from .report.progress import ProgressBar

    bar = ProgressBar(label)
    return lambda k, n: bar.draw(k, n, f"{k} / {n}")


def _probe(args, cfg, idf):
    import math

    from .simulation.plants import make_plant

    p_y0 = _floats(args.p_y0, "--p-y0")
    v_t = _floats(args.v_t, "--v-t")
    noise = None
    if args.noise_std is not None:
        n = _floats(args.noise_std, "--noise-std", 4)
        noise = [n[0], n[1], math.radians(n[2]), n[3]]
    params, settings = cfg.plant_params(), cfg.plant_settings()
    half = 0.5 * params.b
    if any(abs(p) >= half for p in p_y0):
        raise ValueError(f"--p-y0 must lie on the face, |p_y0| < b / 2 = {half} m, got {args.p_y0!r}")
    if not args.v_n > 0 or not args.push_s > 0:
        raise ValueError("--v-n and --push-s must be positive")
    plant = make_plant(params, settings)
    h = cfg.mpc_settings().h
    if not args.quiet:
        print(f"probing {settings.label} (c = {params.c:.4g} m, mu_p = {params.mu_p:g}): "
              f"{len(p_y0) * len(v_t)} pushes of {args.push_s:g} s, h = {h:g} s", file=sys.stderr)
    return idf.probe_pushes(plant, p_y0, v_t, args.v_n, args.push_s, h, settings.substeps, noise, args.seed,
                            progress=_bar("probe", args.quiet))


def scan_lines(samples, result, idf, n: int = 41) -> list[str]:
    """The 1-D scan of c against the open-loop error of the groups (mu_p at its estimate), the c
    that minimises the position and the heading error, and whether the interval covers them."""
    import math

    import numpy as np

    est = result.estimates.get("c")
    c0 = est.value if est is not None else result.prior.c
    mu_p = result.params().mu_p
    cs = np.linspace(0.6 * c0, 1.5 * c0, n)
    err = idf.open_loop_error(samples, result.prior, cs, mu_p)
    lines = [f"open-loop scan (each group from its first state, the recorded inputs; mu_p = {mu_p:.4g}):",
             "      c [m]   position RMS [mm]   heading RMS [deg]   final position [mm]   final heading [deg]"]
    for i in range(0, n, 4):
        lines.append(f"  {cs[i]:9.5f}   {err[i, 0] * 1e3:17.3f}   {math.degrees(err[i, 1]):17.3f}   "
                     f"{err[i, 2] * 1e3:19.3f}   {math.degrees(err[i, 3]):19.3f}")
    ci = est.ci if est is not None else None
    for j, what in ((0, "position"), (1, "heading")):
        f = lambda c: idf.open_loop_error(samples, result.prior, [c], mu_p)[0, j]  # noqa: E731
        best = _argmin_refined(cs, err[:, j], f)
        tol = 1e-5 * best  # the refinement's resolution
        cover = "" if ci is None else (" (inside the 95 % interval)" if ci[0] - tol <= best <= ci[1] + tol
                                       else " (OUTSIDE the 95 % interval)")
        lines.append(f"best open-loop {what}: c = {best:.5g} m, RMS {f(best) * (1e3 if j == 0 else 180 / math.pi):.3f} "
                     f"{'mm' if j == 0 else 'deg'}{cover}")
    at_est = idf.open_loop_error(samples, result.prior, [c0], mu_p)[0]
    at_prior = idf.open_loop_error(samples, result.prior, [result.prior.c], result.prior.mu_p)[0]
    lines.append(f"open-loop RMS at the estimate: {at_est[0] * 1e3:.3f} mm, {math.degrees(at_est[1]):.3f} deg; "
                 f"at the prior (c = {result.prior.c:.4g}, mu_p = {result.prior.mu_p:g}): "
                 f"{at_prior[0] * 1e3:.3f} mm, {math.degrees(at_prior[1]):.3f} deg")
    return lines


def _argmin_refined(x, y, f) -> float:
    """The minimiser of f: the grid's best point, refined within its two neighbours (Brent)."""
    import numpy as np
    from scipy.optimize import minimize_scalar

    i = int(np.argmin(y))
    lo, hi = x[max(i - 1, 0)], x[min(i + 1, len(x) - 1)]
    r = minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": 1e-7 * abs(x[i])})
    return float(r.x) if r.fun <= y[i] else float(x[i])


if __name__ == "__main__":
    sys.exit(main())
