#!/usr/bin/env python3
"""Generate the model's C code into generated/ and compile it into build/.

    python build_codegen.py           # (re)generate changed files, then compile
    python build_codegen.py --check   # exit 1, naming the files, if generated/ is stale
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
