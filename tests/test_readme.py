"""The documentation stays true: README.md and docs/*.md against what the code does.

* Checked examples: a ```sh block preceded by ``<!-- checked -->`` (``<!-- checked: slow -->``
  for the slow ones) is run in an empty folder, and the ```text block after it must appear in
  what it printed (stdout and stderr, in the order printed). A ``...`` line stands for any
  lines; a line ending in `` ...`` matches any printed line that starts with the text before
  it; the lines of a group between ``...`` lines must be printed one after another.
* Links: every relative link and ``#anchor`` in README.md and docs/*.md resolves.
* docs/configuration.md has a row for every key of every section and scenario, with the
  default ``--print-config`` prints; docs/outputs.md names every trajectory.csv column and
  every summary.json key a run writes.
* The README keeps its two commands (install and run, install and test), .ci/run runs the
  README's test command, and the README is an introduction of at most 150 lines.
"""
from __future__ import annotations

import csv
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOC_FILES = [README] + sorted((ROOT / "docs").glob("*.md"))
RUN_COMMAND = ("python3 -m venv .venv && . .venv/bin/activate && pip install -e '.[plot]' && "
               "python -m pushslider_cg.run --mode fom --scenario line")
TEST_COMMAND = "pip install -e '.[test]' && python -m pytest"
README_MAX_LINES = 150

FENCE_RE = re.compile(r"^```.*?^```[ \t]*$", re.S | re.M)


# ---------------------------------------------------------------------------------------------
# checked examples
# ---------------------------------------------------------------------------------------------
CHECKED_RE = re.compile(
    r"<!-- checked(?P<slow>: slow)? -->\s*\n```sh\n(?P<cmd>.*?)^```\s*\n\s*```text\n(?P<out>.*?)^```",
    re.S | re.M)


def checked_examples(path: Path) -> list[dict]:
    text = path.read_text()
    found = []
    for i, m in enumerate(CHECKED_RE.finditer(text), 1):
        line = text[:m.start()].count("\n") + 1
        found.append({"id": f"{path.relative_to(ROOT)}:{line}", "slow": bool(m["slow"]),
                      "commands": m["cmd"], "expected": m["out"].splitlines()})
    markers = re.sub(r"`[^`\n]*`", "", FENCE_RE.sub("", text)).count("<!-- checked")  # not the ones quoted as code
    assert markers == len(found), f"{path.name}: {markers} checked markers but {len(found)} sh + text block pairs after them"
    return found


EXAMPLES = [e for p in DOC_FILES for e in checked_examples(p)]


def _line_matches(expected: str, printed: str) -> bool:
    if expected.endswith(" ..."):
        return printed.startswith(expected[:-4])
    return printed == expected


def quoted_lines_missing(expected: list[str], printed: list[str]) -> str | None:
    """None when the quoted lines appear in what was printed (groups between ``...`` lines
    consecutive, the groups in order), else a message naming the first group not found."""
    groups, group = [], []
    for line in (ln.rstrip() for ln in expected):
        if line.strip() == "...":
            groups.append(group)
            group = []
        elif line:
            group.append(line)
    groups.append(group)
    pos = 0
    for group in (g for g in groups if g):
        for start in range(pos, len(printed) - len(group) + 1):
            if all(_line_matches(e, p) for e, p in zip(group, printed[start:start + len(group)])):
                pos = start + len(group)
                break
        else:
            return "not printed (in this order, after the lines matched before):\n  " + "\n  ".join(group)
    return None


def run_example(commands: str, cwd: Path) -> tuple[list[str], int]:
    """The commands in bash from cwd, `python` being this interpreter: the printed lines."""
    env = dict(os.environ, PYTHONUNBUFFERED="1",
               PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    proc = subprocess.run(["bash", "-e", "-c", commands], cwd=cwd, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, timeout=600)
    return [ln.rstrip() for ln in re.split(r"[\r\n]+", proc.stdout) if ln.strip()], proc.returncode


_RAN: dict = {}


@pytest.fixture(scope="session")
def ran(tmp_path_factory):
    """Each checked example run once per session: id -> (printed lines, exit code, its folder)."""
    def get(example):
        if example["id"] not in _RAN:
            cwd = tmp_path_factory.mktemp("example")
            lines, rc = run_example(example["commands"], cwd)
            _RAN[example["id"]] = (lines, rc, cwd)
        return _RAN[example["id"]]
    return get


@pytest.mark.parametrize("example", [pytest.param(e, id=e["id"], marks=[pytest.mark.slow] if e["slow"] else [])
                                     for e in EXAMPLES])
def test_checked_example_prints_what_the_docs_quote(example, ran):
    lines, rc, _ = ran(example)
    assert rc == 0, f"{example['id']}: exit code {rc}:\n" + "\n".join(lines[-20:])
    missing = quoted_lines_missing(example["expected"], lines)
    assert missing is None, f"{example['id']}: {missing}\nprinted:\n" + "\n".join(lines)


def test_the_docs_have_checked_examples():
    assert any(e["id"].startswith("README.md") and not e["slow"] for e in EXAMPLES)
    assert any("corner.csv" in e["commands"] for e in EXAMPLES)  # the example that went stale once


def test_a_changed_quoted_line_is_caught():
    printed = ["header", "  success        True", "  final error    x -0.15 mm", "tail line 1", "tail line 2"]
    assert quoted_lines_missing(["  success        True", "  final error    x -0.15 mm"], printed) is None
    assert quoted_lines_missing(["header", "...", "tail line 2"], printed) is None
    assert quoted_lines_missing(["tail ...", "tail line 2"], printed) is None
    assert quoted_lines_missing(["  final error    x -0.16 mm"], printed) is not None   # a changed number
    assert quoted_lines_missing(["header", "  final error    x -0.15 mm"], printed) is not None  # not adjacent
    assert quoted_lines_missing(["tail line 1", "...", "header"], printed) is not None  # out of order
    assert quoted_lines_missing(["header", "...", "gone"], printed) is not None


# ---------------------------------------------------------------------------------------------
# links
# ---------------------------------------------------------------------------------------------
LINK_RE = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def _without_code(text: str) -> str:
    return re.sub(r"`[^`]*`", "", FENCE_RE.sub("", text))  # an inline code span may wrap a line


def github_anchors(path: Path) -> set[str]:
    """The #anchors GitHub makes of a page's headings: lower case, punctuation dropped (not
    - and _), spaces to -, a repeated heading gets -1, -2, ..."""
    seen: dict[str, int] = {}
    anchors = set()
    for m in re.finditer(r"^#{1,6}[ \t]+(.+?)[ \t]*#*[ \t]*$", FENCE_RE.sub("", path.read_text()), re.M):
        slug = re.sub(r"[^\w\- ]", "", m[1].strip().lower()).replace(" ", "-")
        n = seen.get(slug, 0)
        anchors.add(slug if n == 0 else f"{slug}-{n}")
        seen[slug] = n + 1
    return anchors


def broken_links(path: Path) -> list[str]:
    broken = []
    for target in LINK_RE.findall(_without_code(path.read_text())):
        if re.match(r"[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto: - not checked here
            continue
        file_part, _, anchor = target.partition("#")
        dest = (path.parent / file_part).resolve() if file_part else path
        if not dest.exists():
            broken.append(f"{target}: no file {dest.relative_to(ROOT) if dest.is_relative_to(ROOT) else dest}")
        elif anchor and dest.suffix == ".md" and anchor not in github_anchors(dest):
            broken.append(f"{target}: no heading #{anchor} in {dest.name}")
    return broken


@pytest.mark.parametrize("path", DOC_FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_relative_link_and_anchor_resolves(path):
    assert broken_links(path) == []


def test_the_link_check_sees_a_broken_anchor_and_file(tmp_path):
    (tmp_path / "other.md").write_text("# Other page\n\n## Compile and link lines\n\n```c\n#include <x.h>\n```\n")
    page = tmp_path / "page.md"
    page.write_text("[ok](other.md#compile-and-link-lines) [bad](other.md#linking-your-program) "
                    "[gone](missing.md) [code](other.md#include-xh) `[not a link](nowhere.md)` [web](https://x.org/#a)\n")
    problems = broken_links(page)
    assert len(problems) == 3 and "linking-your-program" in problems[0] and "missing.md" in problems[1]
    assert "include-xh" in problems[2]  # a line of a code block is no heading


# ---------------------------------------------------------------------------------------------
# docs/configuration.md against --print-config and the checked ranges
# ---------------------------------------------------------------------------------------------
sys.path.insert(0, str(ROOT / "tools"))
import config_doc  # noqa: E402  (tools/config_doc.py: the tables rewritten from the code)


def test_configuration_page_is_what_the_code_says():
    """Every key of every section and scenario has a row, with the default --print-config
    prints and the range the code checks (tools/config_doc.py rewrites them), and a unit and a
    description written by a person."""
    text = (ROOT / "docs" / "configuration.md").read_text()
    _, changes = config_doc.render(text)
    assert not changes, "run python tools/config_doc.py:\n" + "\n".join(changes)
    undescribed = [f"{t['name']}.{k}" for t in config_doc.parse_tables(text) for k, cells in t["rows"].items()
                   if not cells[4] or not cells[2]]
    assert not undescribed, "rows without a unit or a description: " + ", ".join(undescribed)
    from pushslider_cg.simulation.scenarios import SCENARIOS

    names = {t["name"] for t in config_doc.parse_tables(text)}
    assert names >= {f"scenario:{s}" for s in SCENARIOS} | {"[run]", "[plant]", "[mpc]", "[adapt]", "[disturbance]", "[miqp]"}


def test_the_configuration_check_sees_a_wrong_default_and_a_missing_key():
    text = (ROOT / "docs" / "configuration.md").read_text()
    wrong = text.replace("| `N` | `35` |", "| `N` | `36` |", 1).replace("| `epsilon` |", "| `epsilon_gone` |", 1)
    _, changes = config_doc.render(wrong)
    assert any("[mpc].N" in c for c in changes) and any("new row epsilon" in c for c in changes)
    assert any("epsilon_gone" in c and "dropped" in c for c in changes)


# ---------------------------------------------------------------------------------------------
# docs/outputs.md against what a run writes
# ---------------------------------------------------------------------------------------------
OUTPUTS = ROOT / "docs" / "outputs.md"
# values that are names, not keys with a meaning of their own: families, modes, settings
NAMES_NOT_KEYS = {"config", "family_counts", "plant_mode_counts", "settings_changed"}


def documented_names() -> set[str]:
    return set(re.findall(r"`([\w.\[\]]+)`", OUTPUTS.read_text()))


def trajectory_table() -> list[str]:
    text = OUTPUTS.read_text().split("### trajectory.csv", 1)[1].split("###", 1)[0]
    return re.findall(r"^\| `(\w+)` \|", text, re.M)


def undocumented_keys(summary: dict) -> list[str]:
    names, missing = documented_names(), []

    def walk(d: dict, where: str):
        for k, v in d.items():
            if k not in names:
                missing.append(f"{where}{k}")
            if k in NAMES_NOT_KEYS:
                continue
            if isinstance(v, dict):
                walk(v, f"{where}{k}.")
            elif isinstance(v, list) and v and isinstance(v[0], dict):
                walk(v[0], f"{where}{k}[].")
    walk(summary, "")
    return missing


def _example_folder(ran, word: str) -> Path:
    example = next(e for e in EXAMPLES if word in e["commands"] and not e["slow"])
    lines, rc, cwd = ran(example)
    assert rc == 0, "\n".join(lines[-10:])
    folders = [p.parent for p in cwd.glob("runs/*/summary.json")]
    assert len(folders) == 1, folders
    return folders[0]


@pytest.mark.parametrize("word", ["--scenario line", "corner.csv"])
def test_outputs_page_names_every_column_and_key(word, ran):
    folder = _example_folder(ran, word)
    with (folder / "trajectory.csv").open() as f:
        header = next(csv.reader(f))
    assert trajectory_table() == header  # every column, in the file's order, and nothing else
    assert undocumented_keys(json.loads((folder / "summary.json").read_text())) == []


@pytest.mark.slow
@pytest.mark.parametrize("args", [["--scenario", "targets"], ["--scenario", "poses"], ["--mode", "miqp"],
                                  ["--set", "disturbance.pushes_rate_hz=0.5"]], ids=" ".join)
def test_outputs_page_names_every_key_of_the_other_runs(args, tmp_path):
    subprocess.run([sys.executable, "-m", "pushslider_cg.run", *args, "--no-plots", "--quiet", "--out",
                    str(tmp_path / "run")], check=True, capture_output=True)
    assert undocumented_keys(json.loads((tmp_path / "run" / "summary.json").read_text())) == []


def test_the_outputs_check_sees_an_undocumented_key():
    assert undocumented_keys({"ticks": 1, "tick_ms": {"median": 1.0, "p42": 2.0}}) == ["tick_ms.p42"]
    assert undocumented_keys({"a_key_nobody_wrote_down": 1}) == ["a_key_nobody_wrote_down"]


# ---------------------------------------------------------------------------------------------
# the README: an introduction with its two commands
# ---------------------------------------------------------------------------------------------
def test_readme_is_an_introduction_with_its_two_commands():
    text = README.read_text()
    assert len(text.splitlines()) <= README_MAX_LINES
    blocks = FENCE_RE.findall(text)
    assert any(RUN_COMMAND in b for b in blocks), "the install-and-run command"
    tests_section = text.split("\n## Tests\n", 1)[1].split("\n## ", 1)[0]
    assert any(line.strip().endswith(TEST_COMMAND) for b in FENCE_RE.findall(tests_section)
               for line in b.splitlines()), "the install-and-test command in the Tests section"
    ci = (ROOT / ".ci" / "run").read_text()
    assert any(line.strip() == TEST_COMMAND for line in ci.splitlines()), ".ci/run runs the README's test command"
    assert "README" in ci and '"Tests"' in ci  # its comment says where the command comes from
