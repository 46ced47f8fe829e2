"""A command's main() run in the test's interpreter, seen as a test sees a process.

For checks about a command's message (exit code 2, one "error: " line, nothing on stdout), not about
the process: an interpreter start that imports the package costs ~0.6 s, and one per case added up to
tens of seconds of the default run."""
import contextlib
import importlib
import io
import os
import subprocess
import warnings
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def main_in_process(module: str, *args, cwd=None):
    """``pushslider_cg.<module>.main(args)`` in this interpreter (``module`` as in ``python -m
    pushslider_cg.<module>``): a CompletedProcess with its exit code, stdout and stderr (and the
    warnings a plain interpreter would print there), run in cwd (REPO unless given).

    An uncaught exception fails the calling test as a traceback would; what only a process shows
    (the exit code reaching the shell, a closed pipe, a missing optional package) stays with tests
    that start one."""
    out, err = io.StringIO(), io.StringIO()
    here = os.getcwd()
    os.chdir(cwd or REPO)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
                warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("default")  # a plain interpreter's filters: these ignored, the rest shown
            for quiet in (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning):
                warnings.simplefilter("ignore", quiet)
            try:
                code = importlib.import_module(f"pushslider_cg.{module}").main(list(args))
            except SystemExit as e:  # argparse: --help, a bad option
                code = e.code
    finally:
        os.chdir(here)
    text = err.getvalue() + "".join(warnings.formatwarning(w.message, w.category, w.filename, w.lineno)
                                    for w in caught)
    return subprocess.CompletedProcess([module, *args], 0 if code is None else code, out.getvalue(), text)
