#!/usr/bin/env python3
"""The developer's command: generate the model's C code into generated/ and compile it.

    python build_codegen.py           # (re)generate changed files, then compile
    python build_codegen.py --check   # exit 1, naming the files, if generated/ is stale
    python build_codegen.py --controller   # also emit + compile the C FOM controller

generated/ (next to this script, or $PUSHSLIDER_CG_GENERATED) is committed and is what a
wheel packages; the compiled libraries go to the per-user cache folder
($PUSHSLIDER_CG_BUILD, else $XDG_CACHE_HOME/pushslider_cg or ~/.cache/pushslider_cg, then
one folder per model hash).  An installed package builds the same with
`python -m pushslider_cg.build`.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

try:
    from pushslider_cg.dynamics import codegen, native
except ModuleNotFoundError as e:  # run by an interpreter without the package's dependencies
    print(f"error: {e.name} is not installed for {sys.executable}: pip install -e . (in this checkout's venv), "
          f"then run this script with that venv's python", file=sys.stderr)
    sys.exit(2)

CHECKOUT_GENERATED = Path(__file__).resolve().parent / "generated"


def default_out() -> Path:
    env = os.environ.get(native.ENV_GENERATED)
    return Path(env).expanduser() if env else CHECKOUT_GENERATED


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="only check that generated/ is current")
    ap.add_argument("--out", type=Path, default=default_out(),
                    help="output folder (default: generated/ of the checkout, or $PUSHSLIDER_CG_GENERATED)")
    ap.add_argument("--no-compile", action="store_true", help="generate only")
    ap.add_argument("--controller", action="store_true",
                    help="also emit the self-contained C Family-of-Modes controller (OSQP code generation, "
                         "default settings) into <build dir>/controller/ and compile it (unless --no-compile)")
    args = ap.parse_args(argv)

    files, manifest = codegen.generate()
    if args.check:
        bad = codegen.stale(args.out, files)
        if bad:
            print(f"{args.out} is stale (run `python build_codegen.py`):", file=sys.stderr)
            for name, why in bad:
                print(f"  {args.out / name}: {why}", file=sys.stderr)
            return 1
        print(f"{args.out}: up to date (model sha256 {manifest['model_sha256'][:16]})")
        return 0

    written = codegen.write(args.out, files)
    print(f"{args.out}: {'wrote ' + ', '.join(written) if written else 'unchanged'}")
    if not args.no_compile:
        lib = native.compile_library(args.out)
        print(f"compiled {lib}")
    if args.controller:
        from pushslider_cg.embedded import controller_codegen

        # the controller copies the model sources from native.generated_dir(): point it at --out
        os.environ[native.ENV_GENERATED] = str(args.out.resolve())
        out = controller_codegen.default_dir()
        controller_codegen.generate(out)
        print(f"{out}: wrote the C controller (pscg_fom.h, pscg_fom.c, tables, OSQP workspaces, Makefile)")
        if not args.no_compile:
            for what, path in controller_codegen.build(out).items():
                print(f"compiled {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
