"""The benchmark command produces the figures it promises (no timing assertions)."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


@pytest.mark.slow
def test_bench_reports_every_part_as_json(tmp_path):
    out = tmp_path / "b.json"
    p = subprocess.run([sys.executable, "-m", "pushslider_cg.bench", "--scenarios", "line", "--solvers",
                        "osqp,clarabel", "--reps", "1", "--ref-ticks", "3", "--json", str(out)],
                       capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 0, p.stderr
    data = json.loads(out.read_text())
    rows = data["results"]
    names = {r["name"] for r in rows}
    assert {"fom-osqp", "fom-clarabel", "reference"} <= names
    for part in ("linearize", "update", "solve", "tick"):
        assert any(r["name"] == "fom-osqp" and r["part"] == part for r in rows), part
    for r in rows:
        assert r["n"] > 0 and 0 < r["median_us"] <= r["p95_us"] <= r["p99_us"] <= r["max_us"]
    assert data["machine"]["cores"] >= 1 and "load_1_5_15" in data["machine"]
    agree = data["agreement"][0]
    assert agree["a"] == "osqp" and agree["b"] == "clarabel" and agree["max_du0"] < 1e-4
    assert data["ratios"] and "x period" in p.stdout and "faster than the reference" in p.stdout


def test_bench_rejects_unknown_solvers():
    p = subprocess.run([sys.executable, "-m", "pushslider_cg.bench", "--solvers", "gurobi"],
                       capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 2 and "gurobi" in p.stderr


@pytest.mark.slow
def test_bench_miqp_rows_include_the_c_blocked_tick(tmp_path):
    out = tmp_path / "m.json"
    p = subprocess.run([sys.executable, "-m", "pushslider_cg.bench", "--scenarios", "line", "--solvers", "miqp",
                        "--miqp-ticks", "1", "--ref-ticks", "2", "--json", str(out)],
                       capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 0, p.stderr
    rows = {r["name"]: r for r in json.loads(out.read_text())["results"]}
    assert "miqp-bnb" in rows
    c = rows["miqp-c-2t"]  # the C controller builds on the test machines (test_ccontroller)
    assert c["families"] == 27 and c["n_threads"] == 2 and c["n"] == 3 * rows["miqp-bnb"]["n"]
    assert 0 < c["median_us"] <= c["p95_us"] <= c["max_us"]
    # the C tick is the exact blocked MIQP: bnb's schedule, its cost to the QP tolerances
    assert c["same_schedule_share"] >= 0.99 and c["max_abs_rel_cost_diff"] < 1e-3
    assert "miqp-c-2t vs miqp-bnb: same schedule on" in p.stdout
