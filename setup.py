"""Packaging hook: the wheel carries the committed C sources of generated/ and the vendored
third_party/ libraries as package data.

The top-level generated/ folder stays the one source of truth (written by
`python build_codegen.py`, checked by its --check).  At build time its files are copied
into the build tree as pushslider_cg/_generated/, where the installed runtime finds them
(pushslider_cg.dynamics.native.generated_dir); nothing is copied into the source tree and no
second copy is committed.  The vendored BLASFEO and HPIPM sources (third_party/blasfeo,
third_party/hpipm, see third_party/README.md) go the same way to pushslider_cg/_third_party/,
where pushslider_cg.embedded.hpipm_build finds and compiles them on first use.  Everything
else is configured in pyproject.toml.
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
THIRD_PARTY = ROOT / "third_party"
THIRD_PARTY_LIBS = ("blasfeo", "hpipm")  # each a folder with its LICENSE.txt
THIRD_PARTY_DIR = ("pushslider_cg", "_third_party")


def third_party_files() -> list[Path]:
    """The vendored files, relative to third_party/."""
    return sorted(p.relative_to(THIRD_PARTY) for lib in THIRD_PARTY_LIBS for p in (THIRD_PARTY / lib).rglob("*")
                  if p.is_file())


class BuildPyWithGenerated(build_py):
    """build_py, plus generated/* -> <build_lib>/pushslider_cg/_generated/ and
    third_party/{blasfeo,hpipm} -> <build_lib>/pushslider_cg/_third_party/."""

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
        missing = [lib for lib in THIRD_PARTY_LIBS if not (THIRD_PARTY / lib / "LICENSE.txt").is_file()]
        if missing:
            raise SystemExit(f"{THIRD_PARTY} lacks {', '.join(missing)}: the vendored sources are part of the checkout")
        dest = Path(self.build_lib, *THIRD_PARTY_DIR)
        shutil.rmtree(dest, ignore_errors=True)
        for rel in third_party_files():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(THIRD_PARTY / rel, dest / rel)

    def get_outputs(self, include_bytecode=True):
        extra = [str(Path(self.build_lib, *PACKAGE_DIR, n)) for n in GENERATED_FILES]
        extra += [str(Path(self.build_lib, *THIRD_PARTY_DIR, rel)) for rel in third_party_files()]
        return super().get_outputs(include_bytecode) + extra


setup(cmdclass={"build_py": BuildPyWithGenerated})
