"""Regenerate docs/results.md, the measured results: ``python tools/results.py``.

Runs the project's own commands and writes what they print into docs/results.md, each
section with the date and the machine it was measured on (``platform``, CPU model, cores,
load). Nothing is typed by hand: a number on that page is a line a command printed.

    python tools/results.py                 # the default sections, ~2-3 min on 2 cores
    python tools/results.py --quick         # a few runs only, ~30 s
    python tools/results.py --all           # also the long ones: 200-run sweeps, the full bench,
                                            # Bonmin, the mutants (an hour or more)
    python tools/results.py --only the-miqp --only benchmark
    python tools/results.py --list          # the sections and what each runs

The page is split into sections between ``<!-- section: ID -->`` and ``<!-- end: ID -->``
markers; a run replaces the sections it measures and keeps every other one as it was (with
its own date), so a quick run does not throw away the long sweeps. Each run of a command
writes to a temporary folder (``--out``), never into runs/.
"""
from __future__ import annotations

import argparse
import datetime as dt
import os
import platform
import re
import shlex
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "docs" / "results.md"
RUN = "python -m pushslider_cg.run"
OBSTACLE_FIELD = ("--scenario poses --set 'scenario.poses=[[0.6, 0, 0], [0.3, 0.35, 180]]' "
                  "--set 'scenario.obstacles=[[0.3, -0.1, 0.03], [0.3, 0, 0.03], [0.3, 0.1, 0.03]]' "
                  "--set scenario.margin=0.01")


@dataclass
class Command:
    shell: str                # as a user types it (python = this interpreter)
    out: bool = True          # takes --out (a temporary folder is passed)
    keep: str | None = None   # a regex: keep only the printed lines that match (None: all)


@dataclass
class Section:
    id: str                   # the anchor of its heading on the page
    title: str
    about: str                # what the section measures, in a sentence or two
    commands: list[Command]
    tier: str = "default"     # "quick" (also in --quick), "default", or "long" (--all only)
    quick_commands: list[Command] = field(default_factory=list)  # replaces commands under --quick


SECTIONS = [
    Section("line", "line", "The paper's straight-line experiment with each QP backend and the exact MIQP.",
            [Command(f"{RUN} --scenario line --no-plots --quiet"),
             Command(f"{RUN} --scenario line --solver clarabel --no-plots --quiet"),
             Command(f"{RUN} --scenario line --mode miqp --no-plots --quiet")],
            tier="quick", quick_commands=[Command(f"{RUN} --scenario line --no-plots --quiet")]),
    Section("targets-and-poses", "targets and poses",
            "The goals reached along the planned path (default), and the paper's straight lines with its "
            "1 cm rule; the planner's time per plan and replan.",
            [Command(f"{RUN} --scenario targets --no-plots --quiet"),
             Command(f"{RUN} --scenario targets --set scenario.reference=paper --set scenario.tolerance=0.01 "
                     "--no-plots --quiet"),
             Command(f"{RUN} --scenario poses --no-plots --quiet"),
             Command("python -m pushslider_cg.bench_planner --sets 100", out=False)],
            tier="quick", quick_commands=[Command(f"{RUN} --scenario targets --no-plots --quiet"),
                                          Command("python -m pushslider_cg.bench_planner --sets 20", out=False)]),
    Section("track-and-obstacles", "track and obstacles",
            "A reference made feasible and tracked in time (the figure-eight, with the contact at the face's "
            "centre and free to move off it and slide; the circle), and two poses through a field of three "
            "obstacles.",
            [Command(f"{RUN} --scenario track --no-plots --quiet"),
             Command(f"{RUN} --scenario track --set scenario.contact='\"free\"' --no-plots --quiet"),
             Command(f"{RUN} --scenario track --set scenario.reference='\"circle\"' --no-plots --quiet"),
             Command(f"{RUN} {OBSTACLE_FIELD} --no-plots --quiet")]),
    Section("the-miqp", "the MIQP",
            "The exact hybrid MPC (branch and bound) in closed loop, and FOM against it in closed loop.",
            [Command(f"{RUN} --scenario targets --mode miqp --no-plots --quiet"),
             Command("python -m pushslider_cg.compare --scenario line --closed-loop --quiet", out=False)]),
    Section("benchmark", "benchmark",
            "The generated C tick against the Python tick on the same ticks (docs/benchmarks.md says what "
            "the columns mean).",
            [Command("python -m pushslider_cg.bench_c --scenario line", out=False)]),
    Section("sweeps", "sweeps", "Monte Carlo sweeps of 200 runs (docs/sweeps.md).",
            [Command("python -m pushslider_cg.sweep --scenario line --runs 200 --workers 2 --seed 1 --no-plots --quiet"),
             Command("python -m pushslider_cg.sweep --scenario targets --runs 200 --workers 2 --seed 1 --no-plots --quiet"),
             Command("python -m pushslider_cg.sweep --scenario poses --runs 200 --workers 2 --seed 1 --no-plots --quiet")],
            tier="long"),
    Section("full-benchmark", "the full benchmark",
            "Every part of a tick, every backend, the C controller and the MIQP (docs/benchmarks.md).",
            [Command("python -m pushslider_cg.bench", out=False)], tier="long"),
    Section("miqp-agreement", "the MIQP against Bonmin",
            "bnb's optimum against Bonmin's on the same sampled ticks (needs CasADi's Bonmin plugin).",
            [Command("python -m pushslider_cg.compare --scenario both --every 4 --check-against bonmin --quiet",
                     out=False)], tier="long"),
    Section("mutants", "mutants", "Plausible bugs put in one at a time, and the test that catches each.",
            [Command("python tools/mutants.py", out=False)], tier="long"),
]


def machine() -> str:
    """platform, CPU model, cores and load: what a reader needs to compare times."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = ", ".join(f"{v:.1f}" for v in os.getloadavg()) if hasattr(os, "getloadavg") else "n/a"
    return (f"{platform.platform()}, {cpu}, {os.cpu_count()} cores, load {load}; "
            f"Python {platform.python_version()}")


def run_command(cmd: Command, tmp: Path, index: int) -> tuple[str, float, int]:
    """Run one command from the repository root; its printed lines (stdout and stderr, in the
    order printed), its wall time and its exit code."""
    shell = cmd.shell
    if cmd.out:
        shell += f" --out {shlex.quote(str(tmp / f'out{index}'))}"
    # `python` in the commands is this interpreter; unbuffered so stdout and stderr keep their order
    env = dict(os.environ, PYTHONUNBUFFERED="1", PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    t0 = time.perf_counter()
    proc = subprocess.run(["bash", "-c", shell], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    wall = time.perf_counter() - t0
    text = proc.stdout.replace(str(tmp), "<tmp>")
    lines = [ln.rstrip() for ln in re.split(r"[\r\n]+", text) if ln.strip()]
    if cmd.keep:
        lines = [ln for ln in lines if re.search(cmd.keep, ln)]
    return "\n".join(lines), wall, proc.returncode


def measure(section: Section, quick: bool) -> str:
    commands = section.quick_commands if quick and section.quick_commands else section.commands
    when = dt.date.today().isoformat()
    parts = [f"## {section.title}", "", section.about, "",
             f"Measured {when} on {machine()} by `python tools/results.py"
             f"{' --quick' if quick and section.quick_commands else ''} --only {section.id}`.", ""]
    with tempfile.TemporaryDirectory(prefix="results-") as tmp:
        for i, cmd in enumerate(commands):
            print(f"[{section.id}] {cmd.shell}", file=sys.stderr, flush=True)
            text, wall, rc = run_command(cmd, Path(tmp), i)
            status = "" if rc == 0 else f", exit code {rc}"
            parts += ["```sh", cmd.shell, "```", "", f"({wall:.0f} s{status})", "", "```text", text, "```", ""]
    return "\n".join(parts).rstrip() + "\n"


SECTION_RE = re.compile(r"<!-- section: (?P<id>[\w-]+) -->\n(?P<body>.*?)<!-- end: (?P=id) -->\n", re.S)


def read_sections(path: Path) -> dict[str, str]:
    return {m["id"]: m["body"] for m in SECTION_RE.finditer(path.read_text())} if path.exists() else {}


HEADER = """<!-- generated by `python tools/results.py`: do not edit by hand -->
# Measured results

Every number on this page is a line printed by the command above it, measured on the machine
named in its section; `python tools/results.py` regenerates the default sections (~3 min),
`--quick` a few runs, `--all` the long ones as well (sweeps of 200 runs, the full benchmark,
Bonmin, the mutants), `--only ID` one section; the others are kept as they were, with their
dates. Times depend on the machine and its load.

Generated pages of their own: [results/outside_the_model.md](results/outside_the_model.md)
(closed loops on plants the controller was not derived from, `python tools/results_outside.py`),
[results/openloop.md](results/openloop.md) (the open-loop agreement of the three plants,
`python tools/openloop_table.py`) and [results/faces.md](results/faces.md) (the face planner beside
the Dubins planner, on the model, the exact limit surface and MuJoCo, `python tools/faces_results.py`).

"""


def not_measured(section: Section) -> str:
    return (f"## {section.title}\n\n{section.about}\n\nNot measured yet: "
            f"`python tools/results.py --only {section.id}`.\n")


def write_page(path: Path, bodies: dict[str, str]) -> None:
    parts = [HEADER]
    for s in SECTIONS:
        body = bodies.get(s.id) or not_measured(s)
        parts.append(f"<!-- section: {s.id} -->\n{body.rstrip()}\n\n<!-- end: {s.id} -->\n\n")
    path.write_text("".join(parts).rstrip() + "\n")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Regenerate docs/results.md from the project's own commands.")
    tier = ap.add_mutually_exclusive_group()
    tier.add_argument("--quick", action="store_true", help="a few runs only (~30 s)")
    tier.add_argument("--all", action="store_true", help="also the long sections (an hour or more)")
    ap.add_argument("--only", action="append", default=[], metavar="ID", help="measure only this section (repeatable)")
    ap.add_argument("--list", action="store_true", help="list the sections and their commands, run nothing")
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help="the page to write (default docs/results.md)")
    args = ap.parse_args(argv)
    ids = [s.id for s in SECTIONS]
    if args.list:
        for s in SECTIONS:
            print(f"{s.id} ({s.tier}): " + "; ".join(c.shell for c in s.commands))
        return 0
    unknown = [i for i in args.only if i not in ids]
    if unknown:
        print(f"error: unknown section {unknown[0]!r}; the sections: {', '.join(ids)}", file=sys.stderr)
        return 2
    if args.only:
        chosen = [s for s in SECTIONS if s.id in args.only]
    elif args.all:
        chosen = SECTIONS
    elif args.quick:
        chosen = [s for s in SECTIONS if s.tier == "quick"]
    else:
        chosen = [s for s in SECTIONS if s.tier in ("quick", "default")]
    bodies = read_sections(args.out)
    t0 = time.perf_counter()
    for s in chosen:
        bodies[s.id] = measure(s, args.quick)
        write_page(args.out, bodies)  # after each section: an interrupted run keeps what it measured
    print(f"wrote {args.out} ({', '.join(s.id for s in chosen)}) in {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
