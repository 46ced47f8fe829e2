"""Build the compiled libraries of an installed package, and say where they are.

    python -m pushslider_cg.build                  # the model library (compiled once per model)
    python -m pushslider_cg.build --controller     # also the C Family-of-Modes controller
    python -m pushslider_cg.build --blocked-miqp   # also the exact blocked MIQP as a C controller
    python -m pushslider_cg.build --controller-hpipm   # also the C controller with the HPIPM engine
    python -m pushslider_cg.build --path controller   # print one folder only (for scripts)

The runtime builds the same on first use; this command does it ahead of time and prints
the folders and the compile / link lines for your own C program (docs/embedding.md).
Sources: the generated C shipped in the package ($PUSHSLIDER_CG_GENERATED overrides);
libraries: the per-user cache ($PUSHSLIDER_CG_BUILD, else $XDG_CACHE_HOME/pushslider_cg or
~/.cache/pushslider_cg, then one folder per model hash).  In a source checkout,
`python build_codegen.py` regenerates the C from the model first (the developer's command).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from .dynamics import native

WHAT = ("generated", "model", "controller", "controller-hpipm", "blocked-miqp")
CONTROLLER_LABELS = {"controller": ("C controller", "libpscg_fom.so, pscg_fom.h"),
                     "controller-hpipm": ("C controller HPIPM", "libpscg_fom.so, pscg_fom.h; links libpscg_hpipm.so"),
                     "blocked-miqp": ("blocked MIQP (C)", "27 families")}
QP_SOLVER = {"controller-hpipm": "hpipm"}  # the others: OSQP's engine


def model_link_line(gen: Path) -> str:
    """Compiling a user's program together with the model sources."""
    return f"cc -std=c99 -O2 -I{gen} my_loop.c {gen / 'pscg_model.c'} -lm"


def controller_link_line(folder: Path) -> str:
    """Linking a user's program against the C controller library (which also exports the
    model functions)."""
    return f"cc -std=c99 -O2 -I{folder} my_ctrl.c -L{folder} -lpscg_fom -Wl,-rpath,{folder} -pthread -lm"


def build_model(force: bool = False) -> tuple[Path, str]:
    """(library path, what happened)."""
    if not force and native.library_is_current():
        return native.library_path(), "up to date"
    t0 = time.perf_counter()
    lib = native.compile_library() if force else native.ensure_library()
    return lib, f"compiled in {time.perf_counter() - t0:.1f} s"


def _controller_config(kind: str):
    """(settings, families, polish_margin) of a C controller this command builds: the
    project's ("controller": the paper's families) or the exact blocked MIQP ("blocked-miqp":
    every schedule of [1, 1, N-2], ``ccontroller.blocked_miqp_controller``'s settings)."""
    from .mpc.families import blocked_families, paper_families
    from .dynamics.params import MPCSettings

    settings = MPCSettings()
    if kind == "blocked-miqp":
        from .embedded.ccontroller import BLOCKED_MIQP_EPS, BLOCKED_MIQP_POLISH_MARGIN

        return (settings.with_(osqp_eps=BLOCKED_MIQP_EPS, osqp_polish=True), blocked_families(settings.N),
                BLOCKED_MIQP_POLISH_MARGIN)
    return settings, dict(paper_families(settings.N)), None


def build_controller(force: bool = False, kind: str = "controller") -> tuple[Path, str]:
    """(folder of the C controller of ``kind`` (``_controller_config``), what happened)."""
    from .embedded import controller_codegen  # imports osqp's code generation: only when asked

    settings, families, margin = _controller_config(kind)
    qs = QP_SOLVER.get(kind, "osqp")
    folder = controller_codegen.default_dir(settings, families, margin, qs)
    if force:
        import shutil

        shutil.rmtree(folder, ignore_errors=True)
    if controller_codegen.is_current(folder, settings, families, margin, qs):
        return folder, "up to date"
    t0 = time.perf_counter()
    folder = controller_codegen.ensure(settings=settings, families=families, polish_margin=margin, qp_solver=qs)
    return folder, f"generated and compiled in {time.perf_counter() - t0:.1f} s"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m pushslider_cg.build", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--controller", action="store_true",
                    help="also generate and compile the C controller (OSQP code generation, the project's settings)")
    ap.add_argument("--blocked-miqp", action="store_true",
                    help="also the exact blocked MIQP as a C controller (every schedule of the blocks [1, 1, N-2] "
                         "as its families; docs/embedding.md)")
    ap.add_argument("--controller-hpipm", action="store_true",
                    help="also the C controller with the HPIPM engine (qp_solver = 'hpipm'; builds HPIPM + BLASFEO "
                         "into the cache once per CPU target)")
    ap.add_argument("--rebuild", action="store_true", help="compile again even when up to date")
    ap.add_argument("--path", choices=WHAT, default=None,
                    help="print only this folder / file (building what it needs) and nothing else")
    args = ap.parse_args(argv)
    try:
        gen = native.generated_dir()
        sha = native.model_hash(gen)
        if args.path == "generated":
            print(gen)
            return 0
        lib, how = build_model(args.rebuild)
        if args.path == "model":
            print(lib)
            return 0
        built = []  # (label, folder, what it is, what happened) of each C controller asked for
        for kind, wanted in (("controller", args.controller), ("controller-hpipm", args.controller_hpipm),
                             ("blocked-miqp", args.blocked_miqp)):
            if wanted or args.path == kind:
                folder, what_happened = build_controller(args.rebuild, kind)
                if args.path == kind:
                    print(folder)
                    return 0
                built.append((CONTROLLER_LABELS[kind], folder, what_happened))
    except native.UnsafeBuildFolder as e:  # a build folder another user could write: nothing built or loaded
        print(f"error: {e}", file=sys.stderr)
        return 2
    except (RuntimeError, OSError) as e:  # NativeBuildError, ControllerBuildError (RuntimeErrors), disk
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(f"generated sources  {gen}  (model sha256 {sha[:16]})")
    print(f"model library      {lib}  ({how})")
    print(f"  your program:    {model_link_line(gen)}")
    for (label, detail), folder, what_happened in built:
        print(f"{label:<18} {folder}  ({detail}; {what_happened})")
        print(f"  your program:    {controller_link_line(folder)}")
    print(f"cache root         {native.cache_root()}  (${native.ENV_BUILD} overrides)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
