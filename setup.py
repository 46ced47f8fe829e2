"""Packaging hook: the wheel carries the committed C sources of generated/ as package data.

The top-level generated/ folder stays the one source of truth (written by
`python build_codegen.py`, checked by its --check).  At build time its files are copied
into the build tree as pushslider_cg/_generated/, where the installed runtime finds them
(pushslider_cg.dynamics.native.generated_dir); nothing is copied into the source tree and no
second copy is committed.  Everything else is configured in pyproject.toml.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
GENERATED = ROOT / "generated"
GENERATED_FILES = ("manifest.json", "pscg.h", "pscg_model.h", "pscg_model.c")
PACKAGE_DIR = ("pushslider_cg", "_generated")


class BuildPyWithGenerated(build_py):
    """build_py, plus generated/* -> <build_lib>/pushslider_cg/_generated/."""

    def run(self):
        editable = getattr(self, "editable_mode", False)
        if not editable:  # the build tree is reused between builds: start from the sources alone
            shutil.rmtree(Path(self.build_lib, PACKAGE_DIR[0]), ignore_errors=True)
        super().run()
        if editable:
            return  # an editable install reads the checkout's generated/ directly
        missing = [n for n in GENERATED_FILES if not (GENERATED / n).is_file()]
        if missing:
            raise SystemExit(f"{GENERATED} lacks {', '.join(missing)}: run `python build_codegen.py` first")
        dest = Path(self.build_lib, *PACKAGE_DIR)
        shutil.rmtree(dest, ignore_errors=True)  # no stale file of an earlier build survives
        dest.mkdir(parents=True)
        for name in GENERATED_FILES:
            shutil.copyfile(GENERATED / name, dest / name)

    def get_outputs(self, include_bytecode=True):
        extra = [str(Path(self.build_lib, *PACKAGE_DIR, n)) for n in GENERATED_FILES]
        return super().get_outputs(include_bytecode) + extra


setup(cmdclass={"build_py": BuildPyWithGenerated})
