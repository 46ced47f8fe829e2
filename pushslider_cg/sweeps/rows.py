"""A sweep's rows on disk: one CSV row per run (appended as runs finish), read back, sorted, and
what a resumed sweep has already done."""
from __future__ import annotations
import csv
import json
import os
from pathlib import Path
from .design import MISMATCH_KEYS, NOMINAL_VECTOR_NAMES, design_differences


# ----------------------------------------------------------------------------
# one run (in a worker process)
# ----------------------------------------------------------------------------
ROW_FIELDS = (
    "run", "seed", "perturb_x", "perturb_y", "perturb_theta_deg", "perturb_p_y", "perturb_at_s",
    "x0_x", "x0_y", "x0_theta_deg", "x0_p_y", "mu_p_mismatch", "mu_g_mismatch", "c_mismatch", "plant_mu_p",
    "targets", "success", "stop_code", "stop_reason", "contact_lost", "time_s", "settle_time_s",
    "final_error_x_mm", "final_error_y_mm", "final_error_theta_deg", "targets_reached", "n_targets",
    "completion_time_s", "final_distance_mm", "max_abs_p_y_mm", "fallbacks", "family_failures",
    "pushes_applied", "reference", "goal_errors_mm", "replans", "failed_goal", "tick_ms_median", "tick_ms_max",
    "plan_ms", "replan_ms_max", "tick_nominal_ms_max", "ticks_over_period", "wall_s", "error",
    "track_rms_mm", "track_max_mm", "track_heading_max_deg", "track_lag_ms", "min_clearance_mm",
    "perturbation_applied", "m_mismatch", "plant_support", "plant", "c_final_mm")


TIMING_FIELDS = ("tick_ms_median", "tick_ms_max", "plan_ms", "replan_ms_max", "tick_nominal_ms_max",
                 "ticks_over_period", "wall_s")  # the only columns that vary between reruns


def condition_row(cond: dict) -> dict:
    """The columns of a row that the run's conditions alone fix."""
    row = {f"perturb_{c}": v for c, v in zip(NOMINAL_VECTOR_NAMES, cond["perturb"])}
    row.update({f"x0_{c}": v for c, v in zip(NOMINAL_VECTOR_NAMES, cond["x0"])})
    row.update(run=cond["run"], seed=cond["seed"], perturb_at_s=cond.get("perturb_at_s"),
               plant_support=cond.get("plant_support"), **{opt: cond.get(opt, 0.0) for _, opt in MISMATCH_KEYS})
    return row


def error_row(task, message: str) -> dict:
    """The row of a run that gave no result: it raised, or the workers running it kept dying."""
    row = condition_row(task[2])
    row.update(success=False, stop_code="error", stop_reason=message, error=message)
    return row


class RowWriter:
    """runs.csv written as runs finish, one flushed line per row: a killed sweep keeps every
    finished run.  ``append`` continues an existing file (--resume)."""

    def __init__(self, path: Path, append: bool = False):
        fresh = not append or not path.exists() or path.stat().st_size == 0
        self.file = path.open("w" if fresh else "a", newline="")
        self.writer = csv.DictWriter(self.file, fieldnames=ROW_FIELDS)
        if fresh:
            self.writer.writeheader()
            self.file.flush()

    def write(self, row: dict) -> None:
        self.writer.writerow({k: _cell(row.get(k)) for k in ROW_FIELDS})
        self.file.flush()

    def close(self) -> None:
        self.file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def write_rows(path: Path, rows) -> None:
    with RowWriter(path) as w:
        for r in rows:
            w.write(r)


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, list):
        return json.dumps(v)
    if isinstance(v, str):  # one row, one line: a resumed runs.csv is cut at its last complete line
        return v.replace("\r", " ").replace("\n", " ")
    return v


def _value(text: str):
    """A runs.csv cell back as the value it was written from (floats at 6 significant digits)."""
    if text == "":
        return None
    if text in ("True", "False"):
        return text == "True"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def read_rows(path: Path) -> list[dict]:
    """The rows of runs.csv, typed, for the aggregate and the figure."""
    with path.open(newline="") as f:
        return [{k: _value(v) for k, v in r.items()} for r in csv.DictReader(f)]


def drop_partial_line(path: Path) -> None:
    """Cut runs.csv after its last complete line (a sweep killed while writing a row)."""
    with path.open("r+b") as f:
        end = f.seek(0, 2)
        pos = end
        while pos > 0:
            start = max(0, pos - 65536)
            f.seek(start)
            chunk = f.read(pos - start)
            i = chunk.rfind(b"\n")
            if i >= 0:
                pos = start + i + 1
                break
            pos = start
        if pos < end:
            f.truncate(pos)


def finished_runs(path: Path, n_runs: int) -> tuple[set, int]:
    """Run ids already in runs.csv and how many of them failed (--resume); ValueError when the
    file is not rows of this sweep."""
    if not path.exists():
        return set(), 0
    drop_partial_line(path)
    done, failed = set(), 0
    with path.open(newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            return done, failed
        if header != list(ROW_FIELDS):
            raise ValueError(f"--resume: {path} has other columns than this version writes; "
                             f"start the sweep in a new --out folder")
        ok_col = ROW_FIELDS.index("success")
        for rec in reader:
            if len(rec) != len(ROW_FIELDS) or not rec[0].isdigit() or int(rec[0]) >= n_runs:
                raise ValueError(f"--resume: line {reader.line_num} of {path} is not a row of this sweep "
                                 f"({n_runs} runs): {','.join(rec)[:60]!r}")
            if int(rec[0]) not in done:
                done.add(int(rec[0]))
                failed += rec[ok_col] != "True"
    return done, failed


def sort_rows(path: Path) -> None:
    """Rewrite runs.csv in run order (rows arrive in finish order), one row per run id; it
    holds only each row's offset, not the rows."""
    index: dict[int, tuple[int, int]] = {}
    rows = 0
    with path.open("rb") as f:
        header = f.readline()
        while True:
            offset, line = f.tell(), f.readline()
            if not line:
                break
            rows += 1
            index.setdefault(int(line.split(b",", 1)[0]), (offset, len(line)))
        order = sorted(index)
        if rows == len(index) and order == list(index):
            return
        tmp = path.with_name(path.name + ".tmp")
        with tmp.open("wb") as g:
            g.write(header)
            for run in order:
                offset, size = index[run]
                f.seek(offset)
                g.write(f.read(size))
    os.replace(tmp, path)


def resume_state(out: Path, design: dict, n_runs: int) -> tuple[set, int]:
    """The runs already done in ``out`` and how many failed; ValueError when ``out`` holds no
    sweep or another design."""
    path = out / "design.json"
    if not path.exists():
        raise ValueError(f"--resume: {out} holds no sweep to continue (no design.json)")
    try:
        stored = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ValueError(f"--resume: {path} is not JSON ({e})") from None
    diffs = design_differences(stored, design)
    if diffs:
        more = f"; and {len(diffs) - 2} more" if len(diffs) > 2 else ""
        raise ValueError(f"--resume: the options differ from the sweep in {out}: {'; '.join(diffs[:2])}{more}")
    return finished_runs(out / "runs.csv", n_runs)
