#!/usr/bin/env python3
"""Generate the model's C code into generated/ and compile it into build/.

    python build_codegen.py           # (re)generate changed files, then compile
    python build_codegen.py --check   # exit 1, naming the files, if generated/ is stale
    python build_codegen.py --controller   # also emit + compile the C FOM controller into build/controller/
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pushslider_cg import codegen, native


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="only check that generated/ is current")
    ap.add_argument("--out", type=Path, default=native.generated_dir(), help="output folder (default generated/)")
    ap.add_argument("--no-compile", action="store_true", help="generate only")
    ap.add_argument("--controller", action="store_true",
                    help="also emit the self-contained C Family-of-Modes controller (OSQP code generation, "
                         "default settings) into build/controller/ and compile it (unless --no-compile)")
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
        from pushslider_cg import controller_codegen

        out = controller_codegen.default_dir()
        controller_codegen.generate(out)
        print(f"{out}: wrote the C controller (pscg_fom.h, pscg_fom.c, tables, OSQP workspaces, Makefile)")
        if not args.no_compile:
            for what, path in controller_codegen.build(out).items():
                print(f"compiled {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
