"""The package's layers (docs/architecture.md): every import, at module level or inside a function,
runs from a higher layer to a lower one or within one folder, and no two folders import each other."""
import ast
import functools
from pathlib import Path

PKG = Path(__file__).resolve().parent.parent / "pushslider_cg"

# lowest first; one number a folder (a top-level module: its own name)
LAYERS = {
    "user_input": 0,  # validation of what a user gives: imports nothing of the package
    "dynamics": 1,  # the model: settings, equations, generated code, loading
    "mpc": 2,  # the Family-of-Modes MPC
    "miqp": 3, "planning": 3,  # the exact hybrid MPC; nominal trajectories
    "embedded": 4,  # the FOM tick as generated C
    "simulation": 5,  # plants, scenarios, the closed loop
    "config": 6,  # a run's configuration file
    "report": 7,  # figures and progress
    "sweeps": 8,  # many closed loops
    # the commands, at the top
    "run": 9, "sweep": 9, "compare": 9, "bench": 9, "bench_c": 9, "bench_planner": 9, "build": 9,
    "identify": 9, "__main__": 9, "pusht": 9,  # pusht: gym-pusht's Push-T, a command with its own modules
    "__init__": 10,
}


def unit(path: Path) -> str:
    rel = path.relative_to(PKG)
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


def imported_units(path: Path):
    """(line, unit) of every package module this file imports."""
    rel = path.relative_to(PKG)
    return _imported_units(path.read_text(), tuple(rel.parts[:-1]))


@functools.lru_cache(maxsize=None)
def _imported_units(text: str, package: tuple) -> tuple:
    # keyed on the file's text: each test still reads every file as it is now, but a text already
    # parsed is not parsed again (three tests walked the whole package's ASTs, ~1.3 s each)
    return tuple(_walk_imports(text, list(package)))


def _walk_imports(text: str, package: list):
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - (node.level - 1)]
                target = base + (node.module.split(".") if node.module else [])
            elif node.module and node.module.split(".")[0] == "pushslider_cg":
                target = node.module.split(".")[1:]
            else:
                continue
            names = [a.name for a in node.names]
            if not target:  # from . import x
                for n in names:
                    yield node.lineno, n
            else:
                yield node.lineno, target[0]
        elif isinstance(node, ast.Import):
            for a in node.names:
                parts = a.name.split(".")
                if parts[0] == "pushslider_cg" and len(parts) > 1:
                    yield node.lineno, parts[1]


def arrows():
    for path in sorted(PKG.rglob("*.py")):
        src = unit(path)
        for line, dst in imported_units(path):
            if dst != src and dst in LAYERS:
                yield path, line, src, dst


def test_every_unit_has_a_layer():
    units = {unit(p) for p in PKG.rglob("*.py")}
    assert units <= set(LAYERS), f"give these a layer in LAYERS and docs/architecture.md: {units - set(LAYERS)}"


def test_imports_run_down_the_layers():
    up = [f"{p.relative_to(PKG)}:{line} ({src}, layer {LAYERS[src]}) imports {dst} (layer {LAYERS[dst]})"
          for p, line, src, dst in arrows() if LAYERS[dst] >= LAYERS[src] and src != "__init__"]
    assert not up, "\n".join(up)


def test_no_two_folders_import_each_other():
    pairs = {(src, dst) for _, _, src, dst in arrows()}
    circles = sorted((a, b) for a, b in pairs if (b, a) in pairs and a < b)
    assert not circles, circles


def test_the_checker_sees_an_upward_import(tmp_path):
    """The check can fail: a function-level import from a higher layer is found."""
    bad = PKG / "dynamics" / "_probe_upward.py"
    bad.write_text("def f():\n    from ..simulation import plant\n    return plant\n")
    try:
        found = [(src, dst) for p, _, src, dst in arrows() if p == bad]
    finally:
        bad.unlink()
    assert found == [("dynamics", "simulation")]


def test_no_folder_holds_more_than_a_quarter_of_the_package():
    lines: dict = {}
    for p in PKG.rglob("*"):
        if p.suffix in (".py", ".c", ".h"):
            u = unit(p) if len(p.relative_to(PKG).parts) > 1 else "(top level)"
            lines[u] = lines.get(u, 0) + len(p.read_text().splitlines())
    total = sum(lines.values())
    big = {u: round(n / total, 3) for u, n in lines.items() if n > 0.25 * total}
    assert not big, big
