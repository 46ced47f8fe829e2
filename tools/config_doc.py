"""Keep docs/configuration.md's tables true to the code: ``python tools/config_doc.py``.

The page's tables (one per section, one per scenario) have the columns key | default | unit |
range | what. This tool rewrites, from the code, the rows' keys (every key of
``config.section_keys``, in the code's order), the **default** (what ``--print-config`` prints,
as TOML) and the **range** (``config.setting_ranges``: the checked range of every numeric
setting); the unit and what columns are prose and kept as written (a new key gets an empty
"what", which tests/test_readme.py refuses until someone describes it). A key that
``--print-config`` leaves unset keeps its prose default ("not set: ..."); a choice (a string
setting) keeps its prose range.

    python tools/config_doc.py            # rewrite the tables in place
    python tools/config_doc.py --check    # exit 1 and name the rows that would change
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "configuration.md"
HEADER = "| key | default | unit | range | what |"
RULE = "| --- | --- | --- | --- | --- |"
# keys whose default is computed from other settings, so the page states the rule, not a number
# (the track's duration: the reference's length over the speed, plus 1 s at rest)
COMPUTED = {("scenario:track", "duration")}


def table_section(name: str) -> tuple[str, str]:
    """A table's name on the page -> (config section, scenario): "scenario:poses" -> ("scenario", "poses")."""
    if name.startswith("scenario:"):
        return "scenario", name.split(":", 1)[1]
    return name.strip("[]"), "line"


def parse_tables(text: str) -> list[dict]:
    """The page's key tables, in order: name, first and last line index, rows {key: cells}."""
    lines = text.splitlines()
    tables, name, fence = [], None, False
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):
            fence = not fence
        elif not fence and (m := re.match(r"^## (\[\w+\])", line)):
            name = m[1]
        elif not fence and (m := re.match(r"^### (\w+)$", line)):
            name = f"scenario:{m[1]}"
        elif not fence and line == HEADER and name:
            j = i + 2
            rows = {}
            while j < len(lines) and lines[j].startswith("| `"):
                cells = [c.strip() for c in lines[j].strip().strip("|").split(" | ")]
                cells += [""] * (5 - len(cells))
                rows[cells[0].strip("`")] = cells
                j += 1
            tables.append({"name": name, "start": i, "end": j, "rows": rows})
            i = j
            continue
        i += 1
    return tables


def code_tables(name: str) -> tuple[list[str], dict, dict]:
    """The keys, the printed defaults and the ranges of one table, from the code."""
    from pushslider_cg import config

    section, scenario = table_section(name)
    printed = tomllib.loads(config.load(None, [], scenario=scenario).to_toml())
    if section == "miqp":
        printed = tomllib.loads(config.load(None, [], scenario=scenario, mode="miqp").to_toml())
    keys = list(config.section_keys(scenario, with_miqp=True)[section]) if section != "run" else list(config.RUN_KEYS)
    ranges = config.setting_ranges(scenario).get(section, {}) if section != "run" else {}
    return keys, printed.get(section, {}), ranges


def render(text: str) -> tuple[str, list[str]]:
    """The page with its tables rewritten from the code, and what changed."""
    from pushslider_cg.config import _toml_value

    lines = text.splitlines()
    changes = []
    for table in reversed(parse_tables(text)):  # from the end: earlier line numbers stay valid
        name, rows = table["name"], table["rows"]
        keys, printed, ranges = code_tables(name)
        out = [HEADER, RULE]
        for key in keys:
            old = rows.get(key, [f"`{key}`", "", "", "", ""])
            default, unit, rng, what = old[1], old[2], old[3], old[4]
            if key in printed and (name, key) not in COMPUTED:
                default = f"`{_toml_value(printed[key])}`"
            elif default.startswith("`") or not default:
                default = "not set"
            if key in ranges:
                rng = ranges[key].replace("|", "\\|")
            row = f"| `{key}` | {default} | {unit} | {rng} | {what} |"
            if key not in rows:
                changes.append(f"{name}: new row {key}")
            elif row != lines[table["start"] + 2 + list(rows).index(key)].rstrip():
                changes.append(f"{name}.{key}: {old[1]} / {old[3]} -> {default} / {rng}")
            out.append(row)
        changes += [f"{name}: row {k} dropped (no such key)" for k in rows if k not in keys]
        if list(rows) != keys and not any(k not in rows for k in keys):
            changes.append(f"{name}: rows in the code's order")
        lines[table["start"]:table["end"]] = out
    text = "\n".join(lines) + "\n"
    between = between_sections()
    m = BETWEEN_RE.search(text)
    if m and m["body"] != between:
        changes.append("the rules between sections")
    if m:
        text = text[:m.start("body")] + between + text[m.end("body"):]
    return text, changes


BETWEEN_RE = re.compile(r"<!-- between sections: generated -->\n(?P<body>.*?)<!-- end between sections -->", re.S)


def between_sections() -> str:
    """The rules that need two sections at once (config.setting_ranges' "between sections")."""
    from pushslider_cg import config

    rules = config.setting_ranges("line")["between sections"]
    rows = "".join(f"| `{k}` | {v.replace('|', chr(92) + '|')} |\n" for k, v in rules.items())
    return "| setting | must be |\n| --- | --- |\n" + rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Rewrite docs/configuration.md's key tables from the code.")
    ap.add_argument("--check", action="store_true", help="change nothing; exit 1 if the page is not up to date")
    args = ap.parse_args(argv)
    new, changes = render(PAGE.read_text())
    if args.check:
        for c in changes:
            print(c)
        return 1 if changes else 0
    PAGE.write_text(new)
    print(f"wrote {PAGE.relative_to(ROOT)}: {len(changes)} rows changed" + "".join(f"\n  {c}" for c in changes))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
