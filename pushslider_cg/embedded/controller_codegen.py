"""The Family-of-Modes tick as self-contained C: OSQP code generation plus gather tables.

``generate(out_dir)`` writes a folder that compiles on its own (C99, libm):

* ``osqp/``: OSQP's code generation (its solver sources, copied by OSQP, and one workspace
  per family, prefixed ``pscg_fom_f<i>_``, embedded mode 2 = vector and matrix updates),
  set up from the Python :class:`~pushslider_cg.mpc.qp.QPTemplate` of each family with the
  settings of :class:`~pushslider_cg.mpc.solvers.osqp_backend.OSQPSolver`;
* ``pscg_fom_config.h`` / ``pscg_fom_tables.c``: dimensions, buffer layout, defaults and,
  per family, the index / coefficient arrays of the gathers (``QPTemplate._Aval``,
  ``_lo``, ``_up``) and the permuted KKT pattern of the polish, as static const tables;
* ``pscg_fom.{h,c}``, ``pscg_fom_bench.{h,c}``, ``pscg_fom_harness.c`` (hand-written, from
  ``pushslider_cg/embedded/csrc/``) and copies of ``generated/pscg.h``, ``pscg_model.{h,c}``;
* a ``Makefile`` (``make`` builds ``libpscg_fom.so`` and ``pscg_fom_harness``).

With ``qp_solver="hpipm"`` the folder holds HPIPM's engine instead of OSQP's: no ``osqp/``,
the stage-wise gather tables of :mod:`~pushslider_cg.embedded.hpipm_codegen` in
``pscg_fom_tables.c``, ``pscg_fom_hpipm.c`` and the BLASFEO / HPIPM headers in
``hpipm_include/``; the library links the per-user ``libpscg_hpipm.so``
(``hpipm_build.ensure()``, run path to its folder), in its own folder
``controller-hpipm-<target>[-<hash>]/``.

The output folder belongs in a build folder, never in the sources (OSQP's sources are
third-party code): the default is ``<build dir>/controller/`` for the project's configuration
and ``<build dir>/controller-<hash>/`` for another one (``default_dir``), where the build dir
is the model's per-user cache folder (``native.build_dir()``: $PUSHSLIDER_CG_BUILD or
$XDG_CACHE_HOME/pushslider_cg, then the model hash).  ``build(out_dir)`` compiles
it (gcc, no make needed); ``ensure()`` generates and compiles once per configuration.

What is fixed at generation and what stays a run-time input of the C controller:
the horizon N, the families, the cost weights Q, Q_N, R and the OSQP settings are
generated in; h, the input bounds, p_y_max, epsilon and the slider vector are run-time
settings (``pscg_fom_settings``).  The tables are checked here, before anything is
written, to reproduce ``QPTemplate.update`` exactly for the settings in force and to be
independent of the run-time settings.
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import osqp
import scipy.sparse as sp
from scipy.sparse.csgraph import reverse_cuthill_mckee

from ..dynamics import native, trusted_build
from ..mpc import qp
from ..mpc.families import paper_families, schedule_label
from ..mpc.fom import FOMController, osqp_options
from ..dynamics.model import NU, NX
from ..dynamics.params import MPCSettings, SliderParams
from ..mpc.solvers.osqp_backend import OSQPSolver
from ..mpc.solvers.scaled import ScaledSolver

CSRC = Path(__file__).resolve().parent / "csrc"
HAND_WRITTEN = ("pscg_fom.h", "pscg_fom_internal.h", "pscg_fom.c", "pscg_fom_bench.h", "pscg_fom_bench.c",
                "pscg_fom_harness.c")
HPIPM_SOURCE = "pscg_fom_hpipm.c"  # the HPIPM engine's family solve (qp_solver = "hpipm" only)
QP_SOLVERS = ("osqp", "hpipm")
HPIPM_INCLUDE = "hpipm_include"  # BLASFEO's and HPIPM's headers, copied (only pscg_fom_hpipm.c includes them)
MODEL_FILES = ("pscg.h", "pscg_model.h", "pscg_model.c")
LIBRARY = "libpscg_fom.so"
RUNTIME_DEFAULTS = MPCSettings()  # what pscg_fom_default_settings gives in every build (_config_header)
STAMP_SHA = "library_sha256"  # build.stamp: the generation key and the library's sha256 as built
HARNESS = "pscg_fom_harness"
TERMS = 3  # terms per bound gather (qp.py: _Builder(z, 3))
OSQP_INFTY = 1e30  # OSQP's infinity (the Python interface clips l, u to it)
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror"]
# OSQP's own generated sources trip these (third-party code; everything else is strict).
OSQP_RELAXED = STRICT + ["-Wno-empty-body", "-Wno-missing-field-initializers", "-Wno-parentheses",
                         "-Wno-unused-function", "-Wno-unused-parameter"]
INCLUDES = ["-I.", "-Iosqp", "-Iosqp/inc/public", "-Iosqp/inc/private"]
PTHREAD = ["-pthread"]  # the worker pool of pscg_fom.c (n_threads >= 2): compile and link
# The library exports the model functions (pscg_hybrid, pscg_linearize, ...) beside pscg_fom_*:
# CasADi's CASADI_SYMBOL_EXPORT is default visibility under this switch (else -fvisibility=hidden
# hides them and `-lpscg_fom` leaves a user's pscg_hybrid undefined).
EXPORT_MODEL = "-DGCC_HASCLASSVISIBILITY"
# -O3: about 10 % off the tick against -O2, bit-identical results (no -ffast-math; ISO C
# mode keeps -ffp-contract=off, so no FMA contraction either).
OPT = ["-O3"]


class ControllerBuildError(RuntimeError):
    """The C controller could not be generated or compiled."""


def default_dir(settings: MPCSettings | None = None, families: dict | None = None,
                polish_margin: float | None = None, qp_solver: str = "osqp", hpipm_options: dict | None = None) -> Path:
    """<build dir>/controller/ for the project's configuration (MPCSettings() and the paper's
    families); another generation-time configuration (OSQP settings, N, weights,
    families) gets its own folder <build dir>/controller-<hash of the configuration>/, so
    that variants do not overwrite each other.  The build dir is native.build_dir(): the
    model's folder in the per-user cache ($PUSHSLIDER_CG_BUILD overrides its root)."""
    qp_solver = check_qp_solver(qp_solver)
    if qp_solver == "hpipm":
        return _hpipm_dir(settings, families, polish_margin, hpipm_options)
    base = native.build_dir() / "controller"
    if settings is None and families is None and polish_margin is None:
        return base
    settings = settings or MPCSettings()
    fam = dict(families or paper_families(settings.N))
    default = MPCSettings()
    cid = _config_id(settings, fam, polish_margin)
    if cid == _config_id(default, dict(paper_families(default.N))):
        return base
    return base.parent / f"controller-{cid[:10]}"


def check_qp_solver(qp_solver) -> str:
    """"osqp" or "hpipm" (ValueError naming qp_solver otherwise)."""
    if qp_solver not in QP_SOLVERS:
        raise ValueError(f"qp_solver must be one of {', '.join(map(repr, QP_SOLVERS))}, got {qp_solver!r}")
    return qp_solver


def hpipm_config(hpipm_options: dict | None = None) -> dict:
    """hpipm_codegen.DEFAULTS with the options given (unknown names refused)."""
    from . import hpipm_codegen

    opts = dict(hpipm_codegen.DEFAULTS)
    bad = set(hpipm_options or {}) - set(opts)
    if bad:
        raise ValueError(f"hpipm_options: unknown {sorted(bad)}; known: {sorted(opts)}")
    opts.update(hpipm_options or {})
    return opts


def _hpipm_dir(settings, families, polish_margin, hpipm_options) -> Path:
    """<build dir>/controller-hpipm-<target>/ for the project's configuration, else with the
    configuration's hash appended (the target in the name: a generic and a haswell build keep
    apart)."""
    from . import hpipm_build

    settings = settings or MPCSettings()
    fam = dict(families or paper_families(settings.N))
    base = native.build_dir() / f"controller-hpipm-{hpipm_build.resolve_target()}"
    cid = _config_id(settings, fam, polish_margin, hpipm_config(hpipm_options))
    if cid == _config_id(MPCSettings(), dict(paper_families(MPCSettings().N)), None, hpipm_config()):
        return base
    return base.parent / f"{base.name}-{cid[:10]}"


def check_polish_margin(polish_margin):
    """None (polish every family, as the Python runtime) or a finite margin >= 0."""
    if polish_margin is None:
        return None
    m = float(polish_margin)
    if not (np.isfinite(m) and m >= 0):
        raise ValueError(f"polish_margin must be None or a finite number >= 0, got {polish_margin!r}")
    return m


def _config_id(settings: MPCSettings, families: dict, polish_margin: float | None = None,
               hpipm: dict | None = None) -> str:
    """A digest of the generation-time configuration (not of the sources or the model);
    hpipm: the HPIPM engine's options (hpipm_config), None for OSQP's."""
    cfg = {"N": settings.N, "Q": list(settings.Q), "Q_N": list(settings.Q_N), "R": list(settings.R),
           "osqp": osqp_settings(settings), "osqp_scaling": _units_key(settings),
           "families": {k: schedule_label(v) for k, v in families.items()}}
    if hpipm is not None:  # the OSQP settings do not matter to the HPIPM engine, the units do
        cfg.pop("osqp")
        cfg["hpipm"] = hpipm
    if polish_margin is not None:  # absent by default: the folders of earlier builds keep their names
        cfg["polish_margin"] = polish_margin
    return hashlib.sha256(json.dumps(cfg, sort_keys=True, default=str).encode()).hexdigest()


def osqp_settings(settings: MPCSettings) -> dict:
    """The OSQP settings of the Python runtime (fom.family_solver for these MPC settings)."""
    return dict(OSQPSolver(**osqp_options(settings)).settings)


def _units_key(settings: MPCSettings):
    """What the unit scaling of the QPs depends on (qp.py's units), or "ruiz"."""
    if settings.osqp_scaling != "units":
        return settings.osqp_scaling
    return {"length": qp.LENGTH_UNIT, "angle": qp.ANGLE_UNIT, "velocity": qp.VELOCITY_UNIT}


def _units(t, settings: MPCSettings):
    """The Python runtime's units of template t (None: OSQP sees SI units, scales itself)."""
    return t.units() if settings.osqp_scaling == "units" else None


def generation_key(settings: MPCSettings, families: dict, polish_margin: float | None = None,
                   qp_solver: str = "osqp", hpipm_options: dict | None = None) -> dict:
    """Everything the generated C depends on (the run-time settings excluded).

    Besides the settings and the sources, the key holds a digest of what the generator
    writes from the Python QP (``tables_sha256``): the cost matrix, the constraint
    pattern, the gathers, the units, the first-step tables and the buffer layout, as
    computed now.  A change in qp.py, fom.py or the families that alters any of them
    makes the build stale, whichever file it is in."""
    src = hashlib.sha256()
    for name in HAND_WRITTEN:
        src.update((CSRC / name).read_bytes())
    src.update(Path(__file__).read_bytes())
    if check_qp_solver(qp_solver) == "hpipm":
        from . import hpipm_build, hpipm_codegen

        src.update((CSRC / HPIPM_SOURCE).read_bytes())
        src.update(Path(hpipm_codegen.__file__).read_bytes())
        lib = hpipm_build.ensure()
        return {
            "qp_solver": "hpipm", "hpipm": hpipm_config(hpipm_options), "hpipm_target": lib["target"],
            "hpipm_library_sha256": lib["library_sha256"],
            "N": settings.N, "Q": list(settings.Q), "Q_N": list(settings.Q_N), "R": list(settings.R),
            "osqp_scaling": _units_key(settings), "families": {k: schedule_label(v) for k, v in families.items()},
            "polish_margin": polish_margin, "model_sha256": native.manifest()["model_sha256"],
            "sources_sha256": src.hexdigest(), "tables_sha256": _tables_digest(settings, families),
        }
    return {
        "N": settings.N, "Q": list(settings.Q), "Q_N": list(settings.Q_N), "R": list(settings.R),
        "osqp": osqp_settings(settings), "osqp_scaling": _units_key(settings), "osqp_version": osqp.__version__,
        "families": {k: schedule_label(v) for k, v in families.items()}, "polish_margin": polish_margin,
        "model_sha256": native.manifest()["model_sha256"], "sources_sha256": src.hexdigest(),
        "tables_sha256": _tables_digest(settings, families),
    }


def _tables_digest(settings: MPCSettings, families: dict) -> str:
    """sha256 of the numbers the generated tables and workspaces are made from."""
    ctrl = FOMController(SliderParams(), settings, families)  # the slider is a run-time input
    d = hashlib.sha256()

    def put(*arrays):
        for a in arrays:
            a = np.ascontiguousarray(a)
            d.update(f"{a.dtype.str}{a.shape}".encode())
            d.update(a.tobytes())

    d.update(json.dumps(ctrl.data.offset, sort_keys=True).encode())
    put(np.array([qp.FIRST_STEP_ROWS, qp.FIRST_STEP_TOL, TERMS]))
    for name, t in ctrl.templates.items():
        d.update(f"{name}:{schedule_label(t.schedule)}:{t.m}:{t.nz}".encode())
        P = t.P.tocsc()
        put(P.indptr, P.indices, P.data, t.A_indices, t.A_indptr)
        tb = _Tables(t, ctrl.data, settings)
        put(tb.a_c0, tb.a_c, tb.a_i, tb.a_s, tb.r, np.array([tb.set_off, tb.buf_n]))
        for side in "lu":
            put(*tb.bounds[side])
        put(*qp.first_step_table(t).values())
        units = _units(t, settings)
        if units is not None:
            put(units.col, np.array([units.cost]))
    return d.hexdigest()


# --------------------------------------------------------------------------- tables
def _nominal(settings: MPCSettings):
    """A straight push at a speed within the bounds: the data the workspaces are set up with."""
    N, h = settings.N, settings.h
    v = min(max(0.05, settings.v_n_min), settings.v_n_max)
    Xs = np.zeros((NX, N + 1))
    Xs[0] = v * h * np.arange(N + 1)
    Us = np.zeros((NU, N))
    Us[0] = v
    return Xs[:, 0].copy(), Xs, Us


def _settings_block(settings: MPCSettings) -> np.ndarray:
    """The values of the buffer's settings block, in the order pscg_fom.c writes them."""
    lo, hi = settings.u_lower, settings.u_upper
    return np.array([lo[0], lo[1], hi[0], hi[1], -settings.p_y_max, settings.p_y_max])


class _Tables:
    """The C form of one family's gathers, with h and the bounds taken out."""

    def __init__(self, t, data, settings: MPCSettings):
        off, N = data.offset, settings.N
        self.set_off = data.buf.size  # the settings block follows the Python buffer
        self.buf_n = self.set_off + 6
        scaled = (off["A"], off["E"])  # A, B, F: multiplied by h in the C buffer
        if not (off["A"] < off["B"] < off["F"] < off["E"]):
            raise ControllerBuildError(f"unexpected buffer layout {off}")
        h = settings.h

        def unscale(c, idx, what):
            c = c.copy()
            in_hblock = (idx >= scaled[0]) & (idx < scaled[1])
            if not np.all(np.isin(c[in_hblock], (-h, h))):
                raise ControllerBuildError(f"{what}: a coefficient on the A/B/F blocks is not +-h")
            c[in_hblock] = np.sign(c[in_hblock])
            return c

        a = t._Aval
        self.a_c0, self.a_i = a.c0.copy(), a.idx[:, 0].astype(int)
        self.a_c = unscale(a.c[:, 0], self.a_i, "A")
        self.bounds = {}
        rows = range(t.rows_bounds.start, t.rows_bounds.stop)
        for side, aff in (("l", t._lo), ("u", t._up)):
            c0, c, idx = aff.c0.copy(), aff.c.copy(), aff.idx.astype(int).copy()
            for k in range(TERMS):
                c[:, k] = unscale(c[:, k], idx[:, k], side)
            lower = side == "l"
            for i, r in enumerate(rows):  # the bound rows: their c0 becomes a settings term
                if i < NU * N:
                    k = i % NU
                    slot, value = (k if lower else NU + k), (settings.u_lower[k] if lower else settings.u_upper[k])
                else:
                    slot, value = (4 if lower else 5), (-settings.p_y_max if lower else settings.p_y_max)
                free = np.where(c[r] == 0.0)[0]
                if c0[r] != value or free.size == 0 or free[0] == 0:
                    raise ControllerBuildError(f"bound row {r}: unexpected gather {c0[r]}, {c[r]}")
                c0[r], c[r, free[0]], idx[r, free[0]] = 0.0, 1.0, self.set_off + slot
            c0[np.isneginf(c0)] = -OSQP_INFTY
            c0[np.isposinf(c0)] = OSQP_INFTY
            if not np.all(np.isfinite(c0)) or not np.all(np.isfinite(c)):
                raise ControllerBuildError(f"{side}: non-finite coefficients remain")
            self.bounds[side] = (c0, c, idx)
        # the unit scaling of the QP (ScaledSolver's factors; ones when OSQP scales itself)
        units = _units(t, settings)
        if units is None:
            self.a_s, self.r = np.ones(len(self.a_c0)), np.ones(t.m)
        else:
            self.a_s, self.r = units.a_factors(t.A()), units.row_factors()

    def evaluate(self, cbuf: np.ndarray):
        """What pscg_fom.c computes from its buffer (same operations, same order)."""
        Ax = (self.a_c * cbuf[self.a_i] + self.a_c0) * self.a_s
        out = {}
        for side, (c0, c, idx) in self.bounds.items():
            p = c * cbuf[idx]
            s = (p[:, 0] + p[:, 2]) + p[:, 1]  # the order of pscg_fom.c (numpy einsum's)
            out[side] = np.clip((s + c0) * self.r, -OSQP_INFTY, OSQP_INFTY)
        return Ax, out["l"], out["u"]


def c_buffer(data, settings: MPCSettings) -> np.ndarray:
    """The C controller's buffer for the Python buffer ``data.buf`` (after ``fill``)."""
    off = data.offset
    cbuf = np.concatenate([data.buf, _settings_block(settings)])
    cbuf[off["A"]:off["E"]] *= settings.h
    return cbuf


def _check_tables(tables: dict, ctrl: FOMController, settings: MPCSettings, rng) -> dict:
    """The C gathers reproduce QPTemplate.update exactly, on the setup data and on
    random buffers (every entry of the buffer exercised)."""
    data = ctrl.data
    saved = data.buf.copy()
    stats = {"max_abs_diff": 0.0}
    try:
        for trial in range(3):
            if trial:
                data.buf[:] = rng.uniform(-1, 1, data.buf.size)
                data.buf[data.zero] = 0.0
            for name, t in ctrl.templates.items():
                t.update(data)
                Ax, l, u = tables[name].evaluate(c_buffer(data, settings))
                tb = tables[name]
                want_l = np.clip(t.l * tb.r, -OSQP_INFTY, OSQP_INFTY)
                want_u = np.clip(t.u * tb.r, -OSQP_INFTY, OSQP_INFTY)
                # bit-identical with this numpy; a few ulp allowed (einsum's order is numpy's business)
                for got, want in ((Ax, t.Ax * tb.a_s), (l, want_l), (u, want_u)):
                    if not np.allclose(got, want, rtol=4e-16, atol=4e-16 * max(1.0, np.abs(data.buf).max())):
                        raise ControllerBuildError(f"{name}: C gathers differ from QPTemplate.update by "
                                                   f"{np.abs(got - want).max():g}")
                    stats["max_abs_diff"] = max(stats["max_abs_diff"], float(np.abs(got - want).max()))
    finally:
        data.buf[:] = saved
        for t in ctrl.templates.values():
            t.update(data)
    return stats


def _kkt_pattern(t):
    """The full KKT [P + sI, A'; A, -sI] permuted by reverse Cuthill-McKee, upper triangle:
    (perm, iperm, Kp, Ki, src, lnz) with src as in pscg_fom_internal.h."""
    n, m = t.nz, t.m
    P = sp.triu(t.P, format="csc")
    P.sort_indices()
    A = t.A()
    # entry values: the index of their source (+1 so 0 stays "no source")
    Psrc = sp.csc_matrix((np.arange(P.nnz) + 1.0, P.indices, P.indptr), shape=(n, n))
    Psrc = (Psrc + sp.triu(Psrc, 1).T).tocsc()  # symmetric: any permutation keeps one copy in the triangle
    Asrc = sp.csc_matrix((np.arange(A.nnz) + 1.0 + 1_000_000, A.indices, A.indptr), shape=(m, n))
    full = sp.bmat([[Psrc, Asrc.T], [Asrc, None]], format="csc")
    diag = sp.diags(np.full(n + m, 0.5), format="csc")  # keeps every diagonal in the pattern
    graph = (full + full.T + diag).tocsr()
    perm = reverse_cuthill_mckee(graph, symmetric_mode=True).astype(int)
    iperm = np.empty_like(perm)
    iperm[perm] = np.arange(n + m)
    # upper triangle of the permuted matrix, sources carried along
    K = sp.triu(sp.csc_matrix(full + diag)[perm][:, perm], format="csc")
    K.sort_indices()
    src = np.empty(K.nnz, dtype=int)
    for col in range(n + m):
        for e in range(K.indptr[col], K.indptr[col + 1]):
            v = K.data[e]
            if K.indices[e] == col:
                v -= 0.5
            src[e] = int(round(v)) - 1 if v > 0.25 else -1
    return perm, iperm, K.indptr.astype(int), K.indices.astype(int), src, _etree_count(K.indptr, K.indices)


def _etree_count(Ap, Ai) -> int:
    """QDLDL_etree's total count of L's nonzeros for an upper-triangular CSC pattern."""
    n = len(Ap) - 1
    work, lnz, etree = np.zeros(n, int), np.zeros(n, int), -np.ones(n, int)
    for j in range(n):
        work[j] = j
        for p in range(Ap[j], Ap[j + 1]):
            i = Ai[p]
            while work[i] != j:
                if etree[i] == -1:
                    etree[i] = j
                lnz[i] += 1
                work[i] = j
                i = etree[i]
    return int(lnz.sum())


# --------------------------------------------------------------------------- C text
def _fmt(values, kind: str, per_line: int) -> str:
    if kind == "double":
        items = [repr(float(v)) for v in values]
    else:
        items = [str(int(v)) for v in values]
    if not items:
        items = ["0"]
    lines = [", ".join(items[i:i + per_line]) for i in range(0, len(items), per_line)]
    return "{\n  " + ",\n  ".join(lines) + "\n}"


def _array(ctype: str, name: str, values, per_line: int = 8) -> str:
    kind = "double" if ctype == "double" else "int"
    n = max(len(values), 1)
    return f"static const {ctype} {name}[{n}] = {_fmt(values, kind, per_line)};\n"


def _config_header(settings, slider, families, dims, osqp_set, key, polish_margin=None, hpipm=None) -> str:
    """hpipm: None (the OSQP engine) or the HPIPM engine's options (hpipm_config)."""
    N = settings.N
    batch = f"pscg_linearize_n{N}" in native.manifest()["functions"]
    lin = f"pscg_linearize_n{N}" if batch else "pscg_linearize"
    names = ", ".join(f"{k} = {schedule_label(v)}" for k, v in families.items())
    d = dims
    if hpipm is None:
        engine = [f" * OSQP {osqp.__version__}; model sha256 {key['model_sha256']}"]
        fixed = [f" *   and the OSQP settings eps_abs = eps_rel = {osqp_set['eps_abs']:g}, max_iter = {osqp_set['max_iter']},",
                 f" *   polishing = {int(osqp_set['polishing'])}, warm starting = {int(osqp_set['warm_starting'])}."]
        sizes = [
            "#define PSCG_FOM_HPIPM 0  /* the OSQP engine */",
            f"#define PSCG_FOM_M_MAX {d['m_max']}",
            f"#define PSCG_FOM_NNZA_MAX {d['nnza_max']}",
            f"#define PSCG_FOM_KKT_MAX {d['nz'] + d['m_max']}",
            f"#define PSCG_FOM_KKTNZ_MAX {d['kktnz_max']}",
            f"#define PSCG_FOM_LNZ_MAX {d['lnz_max']}"]
        solver = [
            "#define PSCG_FOM_INT int  /* OSQPInt / QDLDL_int of the generated OSQP (checked in pscg_fom.c) */",
            "#define PSCG_FOM_BOOL int /* QDLDL_bool */",
            f"#define PSCG_FOM_INFTY {OSQP_INFTY!r}",
            f"#define PSCG_FOM_OSQP_RHO {float(osqp_set.get('rho', 0.1))!r}",
            f"#define PSCG_FOM_OSQP_EPS {float(osqp_set['eps_abs'])!r}",
            f"#define PSCG_FOM_POLISHING {int(bool(osqp_set['polishing']))}",
            "/* < 0: polish every solved family; >= 0: only those of cost <= J_min (1 + margin) */",
            f"#define PSCG_FOM_POLISH_MARGIN {-1.0 if polish_margin is None else float(polish_margin)!r}"]
    else:
        engine = [f" * HPIPM 0.1.4 + BLASFEO ({key['hpipm_target']}); model sha256 {key['model_sha256']}"]
        fixed = [f" *   and HPIPM's: partial condensing to {hpipm['n_blocks']} blocks (0: none), mode {hpipm['mode']} "
                 "(0 SPEED_ABS),",
                 f" *   iter_max = {hpipm['iter_max']}, tol_comp = {hpipm['tol_comp']:g}, residual check "
                 f"{hpipm['tol_res']:g}, warm start {int(hpipm['warm_start'])}."]
        sizes = [
            "#define PSCG_FOM_HPIPM 1  /* the HPIPM engine (pscg_fom_hpipm.c) */",
            f"#define PSCG_FOM_SD_MAX {d['sd_max']}    /* stage-data entries of the largest family */",
            f"#define PSCG_FOM_HPIPM_MEM {d['hpipm_mem']}  /* bytes of HPIPM's objects per family (hpipm_codegen) */"]
        solver = [
            f"#define PSCG_FOM_HPIPM_BLOCKS {int(hpipm['n_blocks'] or 0)}  /* partial condensing (0: none) */",
            f"#define PSCG_FOM_HPIPM_MODE {int(hpipm['mode'])}",
            f"#define PSCG_FOM_HPIPM_ITER_MAX {int(hpipm['iter_max'])}",
            f"#define PSCG_FOM_HPIPM_TOL_COMP {float(hpipm['tol_comp'])!r}",
            f"#define PSCG_FOM_HPIPM_TOL_RES {float(hpipm['tol_res'])!r}  /* violation / (1 + max |z_hat|) */",
            f"#define PSCG_FOM_HPIPM_WARM_START {int(hpipm['warm_start'])}  /* 1: from the last tick's solution */",
            "#define PSCG_FOM_POLISHING 0",
            "#define PSCG_FOM_POLISH_MARGIN -1.0"]
    lines = [
        "/* pscg_fom_config.h: generated by pushslider_cg.embedded.controller_codegen -- do not edit.",
        *engine,
        f" * Families ({len(families)}): {names}",
        " * Fixed at generation: the horizon, the families, the cost weights",
        f" *   Q = {list(settings.Q)}, Q_N = {list(settings.Q_N)}, R = {list(settings.R)},",
        *fixed,
        " * Run-time settings (pscg_fom_settings) default to the values below. */",
        "#ifndef PSCG_FOM_CONFIG_H",
        "#define PSCG_FOM_CONFIG_H",
        "",
        f"#define PSCG_FOM_N {N}                 /* horizon */",
        f"#define PSCG_FOM_NZ {d['nz']}               /* QP variables: x_bar_1..N, u_bar_0..N-1 */",
        f"#define PSCG_FOM_NFAM {len(families)}",
        f"#define PSCG_FOM_TERMS {TERMS}",
        *sizes,
        "",
        "/* The data buffer (qp.py HorizonData, then the settings block of pscg_fom.c). */",
    ]
    for k, v in d["offset"].items():
        lines.append(f"#define PSCG_FOM_OFF_{k.upper()} {v}")
    lines += [
        f"#define PSCG_FOM_OFF_SET {d['set_off']}",
        f"#define PSCG_FOM_BUF_N {d['buf_n']}",
        "",
        f"#define PSCG_FOM_LIN_BATCH {int(batch)}",
        f"#define PSCG_FOM_LINEARIZE {lin}",
        f"#define PSCG_FOM_LIN_SZ_ARG {lin.upper()}_SZ_ARG",
        f"#define PSCG_FOM_LIN_SZ_RES {lin.upper()}_SZ_RES",
        f"#define PSCG_FOM_LIN_SZ_W {lin.upper()}_SZ_W",
        "",
        *solver,
        f"#define PSCG_FOM_FS_ROWS {qp.FIRST_STEP_ROWS}  /* first-step half-planes per family (qp.py) */",
        f"#define PSCG_FOM_FS_TOL {qp.FIRST_STEP_TOL!r}",
        "",
        # the run-time defaults are the project's (MPCSettings(), SliderParams()), not the caller's: they
        # are not in the generation key, so a folder generated first by a caller with other bounds
        # (the targets scenario's v_t_max = 0.3) would hand those to every later pscg_fom_default_settings
        "/* pscg_fom_default_settings: the project's run-time defaults, MPCSettings() and SliderParams() */",
        f"#define PSCG_FOM_DEFAULT_H {RUNTIME_DEFAULTS.h!r}",
        f"#define PSCG_FOM_DEFAULT_V_N_MIN {RUNTIME_DEFAULTS.v_n_min!r}",
        f"#define PSCG_FOM_DEFAULT_V_N_MAX {RUNTIME_DEFAULTS.v_n_max!r}",
        f"#define PSCG_FOM_DEFAULT_V_T_MAX {RUNTIME_DEFAULTS.v_t_max!r}",
        f"#define PSCG_FOM_DEFAULT_P_Y_MAX {RUNTIME_DEFAULTS.p_y_max!r}",
        f"#define PSCG_FOM_DEFAULT_EPSILON {RUNTIME_DEFAULTS.epsilon!r}",
        "#define PSCG_FOM_DEFAULT_SLIDER {" + ", ".join(repr(float(v)) for v in SliderParams().vector()) + "}",
        "",
        "#endif /* PSCG_FOM_CONFIG_H */",
        "",
    ]
    return "\n".join(lines)


def _tables_source(families, tables, kkts, templates, key, settings) -> str:
    out = [
        "/* pscg_fom_tables.c: generated by pushslider_cg.embedded.controller_codegen -- do not edit.",
        " * The gathers of each family's QP (qp.py QPTemplate, with h and the bounds as buffer",
        " * terms) and the permuted KKT pattern of its polish. */",
        '#include "pscg_fom_internal.h"',
    ]
    out += [f'#include "pscg_fom_f{i}_workspace.h"' for i in range(len(families))]
    out.append("")
    entries = []
    for i, (name, sched) in enumerate(families.items()):
        tb, (perm, iperm, Kp, Ki, src, _), t = tables[name], kkts[name], templates[name]
        p = f"f{i}_"
        out.append(f"/* {name}: {schedule_label(sched)}; m = {t.m}, nnz(A) = {len(tb.a_c0)} */")
        out.append(_array("double", p + "a_c0", tb.a_c0))
        out.append(_array("double", p + "a_c", tb.a_c))
        out.append(_array("int", p + "a_i", tb.a_i, 12))
        out.append(_array("double", p + "a_s", tb.a_s))
        out.append(_array("double", p + "r", tb.r))
        fs = {k: v.ravel() for k, v in qp.first_step_table(t).items()}
        for key_, kind in (("gpos", "int"), ("sign", "double"), ("hidx", "int"), ("hcoef", "double"), ("hpad", "double")):
            out.append(_array(kind, f"{p}fs_{key_}", fs[key_], 12 if kind == "int" else 8))
        for side in ("l", "u"):
            c0, c, idx = tb.bounds[side]
            out.append(_array("double", f"{p}{side}_c0", c0))
            out.append(_array("double", f"{p}{side}_c", c.reshape(-1), 9))
            out.append(_array("int", f"{p}{side}_i", idx.reshape(-1), 12))
        out.append(_array("int", p + "k_p", Kp, 12))
        out.append(_array("int", p + "k_i", Ki, 12))
        out.append(_array("int", p + "k_src", src, 12))
        out.append(_array("int", p + "perm", perm, 12))
        out.append(_array("int", p + "iperm", iperm, 12))
        entries.append(
            f'  {{"{name}", "{schedule_label(sched)}", {t.m}, {len(tb.a_c0)}, {p}a_c0, {p}a_c, {p}a_i, {p}a_s, {p}r,\n'
            f"   {p}fs_gpos, {p}fs_sign, {p}fs_hidx, {p}fs_hcoef, {p}fs_hpad,\n"
            f"   {p}l_c0, {p}l_c, {p}u_c0, {p}u_c, {p}l_i, {p}u_i,\n"
            f"   {len(perm)}, {len(Ki)}, {p}k_p, {p}k_i, {p}k_src, {p}perm, {p}iperm, &pscg_fom_f{i}_solver}}")
    out.append("const pscg_fom_family pscg_fom_families[PSCG_FOM_NFAM] = {\n" + ",\n".join(entries) + "\n};\n")
    t0 = next(iter(templates.values()))
    units = _units(t0, settings)
    col = np.ones(t0.nz) if units is None else units.col
    cost = 1.0 if units is None else units.cost
    out.append("/* the solution in SI units: z = col_unit z_hat, cost = cost_unit cost_hat */")
    out.append(_array("double", "pscg_fom_col_unit", col).replace("static const", "const"))
    out.append(f"const double pscg_fom_cost_unit = {float(cost)!r};\n")
    return "\n".join(out)


def _hpipm_tables_source(families, stables, templates) -> str:
    """pscg_fom_tables.c of the HPIPM engine: per family the stage dims and gathers
    (hpipm_codegen.StageTables), and the units."""
    out = [
        "/* pscg_fom_tables.c: generated by pushslider_cg.embedded.controller_codegen -- do not edit.",
        " * The stage-wise gathers of each family's QP for HPIPM (hpipm_codegen.py). */",
        '#include "pscg_fom_internal.h"',
        "",
    ]
    entries = []
    for i, (name, sched) in enumerate(families.items()):
        st, t, p = stables[name], templates[name], f"f{i}_"
        fs = qp.first_step_table(t)
        out.append(f"/* {name}: {schedule_label(sched)}; {st.n} stage-data entries */")
        for k in ("nx", "nu", "nbx", "nbu", "ng"):
            out.append(_array("int", p + k, st.dims[k], 18))
        out.append(_array("int", p + "off", st.offsets.ravel(), 10))
        out.append(_array("double", p + "c0", st.c0))
        out.append(_array("double", p + "c", st.c.ravel(), 9))
        out.append(_array("int", p + "i", st.idx.ravel(), 12))
        out.append(_array("double", p + "s", st.s))
        out.append(_array("double", p + "qdiag", st.qdiag.ravel()))
        out.append(_array("double", p + "rdiag", st.rdiag.ravel()))
        (g0, gc, gi), (b0, bc, bi) = st.fs_g, st.fs_b
        out.append(_array("double", p + "fsg_c0", g0))
        out.append(_array("double", p + "fsg_c", gc.ravel()))
        out.append(_array("int", p + "fsg_i", gi.ravel(), 12))
        out.append(_array("double", p + "fsb_c0", b0))
        out.append(_array("double", p + "fsb_c", bc.ravel(), 9))
        out.append(_array("int", p + "fsb_i", bi.ravel(), 12))
        out.append(_array("double", p + "fs_sign", fs["sign"]))
        out.append(_array("double", p + "fs_hcoef", fs["hcoef"].ravel()))
        out.append(_array("double", p + "fs_hpad", fs["hpad"]))
        entries.append(
            f'  {{"{name}", "{schedule_label(sched)}", {st.n}, {p}nx, {p}nu, {p}nbx, {p}nbu, {p}ng, {p}off,\n'
            f"   {p}c0, {p}c, {p}s, {p}i, {p}qdiag, {p}rdiag, {p}fsg_c0, {p}fsg_c, {p}fsb_c0, {p}fsb_c, {p}fsg_i, {p}fsb_i,\n"
            f"   {p}fs_sign, {p}fs_hcoef, {p}fs_hpad}}")
    out.append("const pscg_fom_family pscg_fom_families[PSCG_FOM_NFAM] = {\n" + ",\n".join(entries) + "\n};\n")
    t0 = next(iter(templates.values()))
    units = t0.units()
    out.append("/* the solution in SI units: z = col_unit z_hat, cost = cost_unit cost_hat */")
    out.append(_array("double", "pscg_fom_col_unit", units.col).replace("static const", "const"))
    out.append(f"const double pscg_fom_cost_unit = {float(units.cost)!r};\n")
    return "\n".join(out)


def _makefile(hpipm: dict | None = None) -> str:
    """hpipm: None (OSQP engine) or {"folder": the libpscg_hpipm.so folder} (HPIPM engine)."""
    if hpipm is not None:
        return _hpipm_makefile(hpipm["folder"])
    return f"""# Generated by pushslider_cg.embedded.controller_codegen: the C Family-of-Modes controller.
#   make            libpscg_fom.so (the controller, for bindings) and pscg_fom_harness
#   make CC=clang   any C99 compiler; -std=c99 -Wall -Wextra -Werror (and -pthread) always apply
# OSQP's generated sources (osqp/) get the same flags minus the warnings they trip.
CC ?= cc
CFLAGS ?= {' '.join(OPT)} -g
STRICT := {' '.join(STRICT)}
OSQP_FLAGS := {' '.join(OSQP_RELAXED)}
INC := {' '.join(INCLUDES)}
OSQP_SRC := $(wildcard osqp/src/*.c) $(wildcard osqp/pscg_fom_f*_workspace.c)
OWN_SRC := pscg_model.c pscg_fom.c pscg_fom_tables.c pscg_fom_bench.c
OBJ := $(patsubst %.c,obj/%.o,$(notdir $(OSQP_SRC) $(OWN_SRC)))
vpath %.c . osqp osqp/src

all: {LIBRARY} {HARNESS}

obj/%.o: %.c pscg_fom_config.h | obj
	$(CC) $(if $(filter $(notdir $(OSQP_SRC)),$(notdir $<)),$(OSQP_FLAGS),$(STRICT)) $(CFLAGS) {' '.join(PTHREAD)} -fPIC -fvisibility=hidden -DPSCG_FOM_SHARED {EXPORT_MODEL} $(INC) -c $< -o $@

obj:
	mkdir -p obj

{LIBRARY}: $(OBJ)
	$(CC) -shared $(CFLAGS) {' '.join(PTHREAD)} $^ -o $@ -lm

{HARNESS}: pscg_fom_harness.c $(OBJ)
	$(CC) $(STRICT) $(CFLAGS) {' '.join(PTHREAD)} $(INC) $^ -o $@ -lm

clean:
	rm -rf obj {LIBRARY} {HARNESS}

.PHONY: all clean
"""


def _hpipm_makefile(hpipm_folder) -> str:
    link = f"-L{hpipm_folder} -lpscg_hpipm -Wl,-rpath,{hpipm_folder}"
    return f"""# Generated by pushslider_cg.embedded.controller_codegen: the C Family-of-Modes controller, HPIPM engine.
#   make            libpscg_fom.so (the controller, for bindings) and pscg_fom_harness
#   make CC=clang   any C99 compiler; -std=c99 -Wall -Wextra -Werror (and -pthread) always apply
# Links HPIPM + BLASFEO's per-user library {hpipm_folder}/libpscg_hpipm.so (run path to it);
# their headers ({HPIPM_INCLUDE}/) are included as system headers (third-party code).
CC ?= cc
CFLAGS ?= {' '.join(OPT)} -g
STRICT := {' '.join(STRICT)}
INC := -I. -isystem {HPIPM_INCLUDE}
HPIPM := {link}
OWN_SRC := pscg_model.c pscg_fom.c {HPIPM_SOURCE} pscg_fom_tables.c pscg_fom_bench.c
OBJ := $(patsubst %.c,obj/%.o,$(OWN_SRC))

all: {LIBRARY} {HARNESS}

obj/%.o: %.c pscg_fom_config.h | obj
	$(CC) $(STRICT) $(CFLAGS) {' '.join(PTHREAD)} -fPIC -fvisibility=hidden -DPSCG_FOM_SHARED {EXPORT_MODEL} $(INC) -c $< -o $@

obj:
	mkdir -p obj

{LIBRARY}: $(OBJ)
	$(CC) -shared $(CFLAGS) {' '.join(PTHREAD)} $^ -o $@ $(HPIPM) -lm

{HARNESS}: pscg_fom_harness.c $(OBJ)
	$(CC) $(STRICT) $(CFLAGS) {' '.join(PTHREAD)} $(INC) $^ -o $@ $(HPIPM) -lm

clean:
	rm -rf obj {LIBRARY} {HARNESS}

.PHONY: all clean
"""


def _copy_hpipm_headers(lib: dict, dest: Path) -> None:
    """BLASFEO's and HPIPM's headers and the generated blasfeo_target.h, flat in dest."""
    trusted_build.make_private_dirs(dest)
    for inc in lib["include"]:
        for h in sorted(Path(inc).glob("*.h")):
            shutil.copy2(h, dest / h.name)


def _generate_hpipm(tmp: Path, ctrl, settings, slider, families, key, hpipm: dict) -> tuple[dict, dict]:
    """The HPIPM engine's tables, config header and headers into tmp; (dims, check record)."""
    from . import hpipm_build, hpipm_codegen

    lib = hpipm_build.ensure()
    data = ctrl.data
    zero = data.zero
    tables, stables = {}, {}
    for name, t in ctrl.templates.items():
        tables[name] = tb = _Tables(t, data, settings)
        stables[name] = hpipm_codegen.build(t, tb, zero, _units(t, settings))
    # the stage data re-assembled into the OSQP-form QP equals the C gathers: on the setup
    # buffer and on random ones (every entry of the buffer exercised)
    rng, saved, worst = np.random.default_rng(1), data.buf.copy(), 0.0
    try:
        for trial in range(3):
            if trial:
                data.buf[:] = rng.uniform(-1, 1, data.buf.size)
                data.buf[data.zero] = 0.0
            cbuf = c_buffer(data, settings)
            for name, t in ctrl.templates.items():
                d = hpipm_codegen.check_against_template(stables[name], t, tables[name], cbuf)
                scale = max(1.0, float(np.abs(cbuf).max()))
                if not d <= 1e-14 * scale:
                    raise ControllerBuildError(f"{name}: the HPIPM stage data differ from the QP by {d:g}")
                worst = max(worst, d)
    finally:
        data.buf[:] = saved
    mem = max(hpipm_codegen.memory_bytes(st.dims, hpipm["n_blocks"], hpipm["mode"], hpipm["iter_max"], lib["target"])
              for st in stables.values())
    dims = {"nz": ctrl.templates[next(iter(families))].nz, "sd_max": max(st.n for st in stables.values()),
            "hpipm_mem": mem, "offset": dict(data.offset), "set_off": data.buf.size, "buf_n": data.buf.size + 6}
    (tmp / "pscg_fom_config.h").write_text(_config_header(settings, slider, families, dims, None, key, None, hpipm))
    (tmp / "pscg_fom_tables.c").write_text(_hpipm_tables_source(families, stables, ctrl.templates))
    shutil.copy2(CSRC / HPIPM_SOURCE, tmp / HPIPM_SOURCE)
    _copy_hpipm_headers(lib, tmp / HPIPM_INCLUDE)
    (tmp / "Makefile").write_text(_makefile({"folder": lib["folder"]}))
    return dims, {"max_abs_diff": worst, "hpipm_folder": str(lib["folder"])}


# --------------------------------------------------------------------------- generate
def generate(out_dir: Path | None = None, slider: SliderParams | None = None, settings: MPCSettings | None = None,
             families: dict | None = None, polish_margin: float | None = None, qp_solver: str = "osqp",
             hpipm_options: dict | None = None) -> dict:
    """Write the controller's sources into out_dir (default default_dir(settings, families):
    <build dir>/controller/ for the project's configuration); returns
    the generation record (also written as controller.json).  polish_margin: None (default)
    polishes every solved family, as the Python runtime; a margin >= 0 polishes only the
    families whose ADMM cost is <= J_min (1 + margin) (pscg_fom.c polish_near_best).
    qp_solver: "osqp" (OSQP code generation) or "hpipm" (HPIPM's stage-wise IPM with the
    options hpipm_config(hpipm_options); no polish, so polish_margin must be None)."""
    slider, settings = slider or SliderParams(), settings or MPCSettings()
    polish_margin = check_polish_margin(polish_margin)
    qp_solver = check_qp_solver(qp_solver)
    hpipm = hpipm_config(hpipm_options) if qp_solver == "hpipm" else None
    if hpipm is not None and polish_margin is not None:
        raise ValueError("polish_margin applies to the OSQP engine only (HPIPM's interior point is not polished)")
    ctrl = FOMController(slider, settings, families)
    families = ctrl.families
    out = Path(out_dir or default_dir(settings, dict(families), polish_margin, qp_solver, hpipm_options))
    key = generation_key(settings, families, polish_margin, qp_solver, hpipm_options)
    x0, Xs, Us = _nominal(settings)
    ctrl.prepare(x0, Xs, Us)
    rng = np.random.default_rng(0)
    tables = {k: _Tables(t, ctrl.data, settings) for k, t in ctrl.templates.items()}
    check = _check_tables(tables, ctrl, settings, rng)
    # The tables must not depend on the run-time settings: rebuild them for other values.
    other = settings.with_(h=settings.h * 0.7, v_n_min=0.3 * settings.v_n_max, v_n_max=settings.v_n_max * 1.3,
                           v_t_max=settings.v_t_max * 0.6, p_y_max=settings.p_y_max * 0.8)
    ctrl2 = FOMController(slider, other, families)
    ctrl2.prepare(*_nominal(other))
    for k, t in ctrl2.templates.items():
        tb = _Tables(t, ctrl2.data, other)
        same = np.array_equal(tb.a_c, tables[k].a_c) and np.array_equal(tb.a_c0, tables[k].a_c0) and all(
            np.array_equal(x, y) for s in "lu" for x, y in zip(tb.bounds[s], tables[k].bounds[s]))
        if not same:
            raise ControllerBuildError(f"{k}: the gather tables depend on a run-time setting")

    trusted_build.make_private_dirs(out.parent)  # 0700 (the controller folder itself: mkdtemp's 0700)
    native.check_folder(out.parent)
    tmp = Path(tempfile.mkdtemp(prefix=".controller-", dir=out.parent))
    try:
        if hpipm is not None:
            dims, hcheck = _generate_hpipm(tmp, ctrl, settings, slider, families, key, hpipm)
            check["hpipm_stage_max_abs_diff"] = hcheck["max_abs_diff"]
            return _finish(tmp, out, key, families, check, dims, settings, slider,
                           {"qp_solver": "hpipm", "hpipm_folder": hcheck["hpipm_folder"]})
        osqp_dir = tmp / "osqp"
        oset = osqp_settings(settings)
        kkts, dims = {}, {"nz": ctrl.templates[next(iter(families))].nz}
        for i, (name, t) in enumerate(ctrl.templates.items()):
            solver = osqp.OSQP()
            units = _units(t, settings)
            data = (t.P, t.q, t.A(), t.l, t.u)
            if units is not None:  # the QP exactly as the Python runtime hands it to OSQP
                data = ScaledSolver(OSQPSolver(), units).scaled_problem(*data)
            solver.setup(P=data[0], q=data[1], A=data[2], l=data[3], u=data[4], **oset)
            solver.codegen(str(osqp_dir), parameters="matrices", prefix=f"pscg_fom_f{i}_", extension_name=None,
                           force_rewrite=True)
            kkts[name] = _kkt_pattern(t)
            _check_workspace(osqp_dir / f"pscg_fom_f{i}_workspace.c", t)
        for junk in ("emosqp.c", "Makefile", "CMakeLists.txt"):
            (osqp_dir / junk).unlink(missing_ok=True)
        dims.update(
            m_max=max(t.m for t in ctrl.templates.values()),
            nnza_max=max(len(t.Ax) for t in ctrl.templates.values()),
            kktnz_max=max(len(k[3]) for k in kkts.values()),
            lnz_max=max(k[5] for k in kkts.values()),
            offset=dict(ctrl.data.offset), set_off=ctrl.data.buf.size, buf_n=ctrl.data.buf.size + 6)
        (tmp / "pscg_fom_config.h").write_text(_config_header(settings, slider, families, dims, oset, key,
                                                                       polish_margin))
        (tmp / "pscg_fom_tables.c").write_text(_tables_source(families, tables, kkts, ctrl.templates, key, settings))
        (tmp / "Makefile").write_text(_makefile())
        return _finish(tmp, out, key, families, check, dims, settings, slider, {"qp_solver": "osqp"})
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _finish(tmp: Path, out: Path, key, families, check, dims, settings, slider, engine: dict) -> dict:
    """The hand-written and model sources and controller.json into tmp, then tmp renamed to out."""
    for name in HAND_WRITTEN:
        shutil.copy2(CSRC / name, tmp / name)
    gen = native.generated_dir()
    for name in MODEL_FILES:
        shutil.copy2(gen / name, tmp / name)
    record = {"key": key, "families": list(families), "gather_check": check, **engine,
              "dims": {k: v for k, v in dims.items() if k != "offset"},
              "runtime_defaults": {"h": settings.h, "v_n_min": settings.v_n_min, "v_n_max": settings.v_n_max,
                                   "v_t_max": settings.v_t_max, "p_y_max": settings.p_y_max,
                                   "epsilon": settings.epsilon, "slider": slider.vector().tolist()}}
    (tmp / "controller.json").write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    if out.exists():
        shutil.rmtree(out)
    trusted_build.make_private_dirs(out.parent)
    os.replace(tmp, out)
    return record


def _check_workspace(path: Path, t) -> None:
    """The generated workspace holds A in the template's pattern (the updates rely on it)."""
    text = path.read_text()
    prefix = path.name[: -len("workspace.c")]
    P = sp.triu(t.P, format="csc")
    P.sort_indices()
    for arr, want in ((f"{prefix}data_A_csc_i", t.A_indices), (f"{prefix}data_A_csc_p", t.A_indptr),
                      (f"{prefix}data_P_csc_i", P.indices), (f"{prefix}data_P_csc_p", P.indptr)):
        start = text.index(arr + "[")
        body = text[text.index("{", start) + 1: text.index("}", start)]
        got = np.array([int(v) for v in body.replace("\n", " ").split(",") if v.strip()])
        if not np.array_equal(got, want):
            raise ControllerBuildError(f"{path.name}: {arr} differs from the QP template's pattern")


# --------------------------------------------------------------------------- compile
def build(out_dir: Path | None = None, cc: str | None = None, harness: bool = True) -> dict:
    """Compile out_dir into libpscg_fom.so (and the harness); returns their paths."""
    out = Path(out_dir or default_dir())
    cc = cc or native.find_compiler()
    objdir = out / "obj"
    trusted_build.make_private_dirs(objdir)
    record = json.loads((out / "controller.json").read_text())
    own = [out / n for n in ("pscg_model.c", "pscg_fom.c", "pscg_fom_tables.c", "pscg_fom_bench.c")]
    cflags = [*OPT, *PTHREAD, "-fPIC", "-fvisibility=hidden", "-DPSCG_FOM_SHARED", EXPORT_MODEL]
    if record.get("qp_solver", "osqp") == "hpipm":
        # HPIPM's own library, checked (trusted folder, its bytes as built) before we link it
        from . import hpipm_build

        hlib = hpipm_build.ensure()
        if str(hlib["folder"]) != record["hpipm_folder"]:
            raise ControllerBuildError(f"{out} was generated for {record['hpipm_folder']}, not {hlib['folder']}")
        osqp_src, includes = [], ["-I.", "-isystem", HPIPM_INCLUDE]
        own.insert(2, out / HPIPM_SOURCE)
        libs = [f"-L{hlib['folder']}", "-lpscg_hpipm", f"-Wl,-rpath,{hlib['folder']}", "-lm"]
    else:
        osqp_src = sorted((out / "osqp" / "src").glob("*.c")) + sorted((out / "osqp").glob("pscg_fom_f*_workspace.c"))
        includes, libs = INCLUDES, ["-lm"]

    def compile_one(src: Path):
        flags = OSQP_RELAXED if src in osqp_src else STRICT
        obj = objdir / (src.stem + ".o")
        cmd = [cc, *flags, *cflags, *includes, "-c", str(src), "-o", str(obj)]
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=out)
        if proc.returncode != 0:
            raise ControllerBuildError(f"compiling {src.name} failed ({' '.join(cmd)}):\n{proc.stderr}")
        return obj

    with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as ex:
        objs = list(ex.map(compile_one, osqp_src + own))
    lib = out / LIBRARY
    tmp = out / (LIBRARY + ".tmp")
    _run([cc, "-shared", *OPT, *PTHREAD, *map(str, objs), "-o", str(tmp), *libs], out)
    lib_sha = trusted_build.file_sha256(tmp)  # the library as built: other bytes are rebuilt, not loaded
    os.replace(tmp, lib)
    paths = {"library": lib}
    if harness:
        exe = out / HARNESS
        _run([cc, *STRICT, *OPT, "-g", *PTHREAD, *includes, "pscg_fom_harness.c", *map(str, objs), "-o", str(exe),
              *libs], out)
        paths["harness"] = exe
    (out / "build.stamp").write_text(json.dumps({**generation_key_of(out), STAMP_SHA: lib_sha}, sort_keys=True))
    return paths


def generation_key_of(out: Path) -> dict:
    return json.loads((out / "controller.json").read_text())["key"]


def _run(cmd, cwd):
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    if proc.returncode != 0:
        raise ControllerBuildError(f"{' '.join(cmd)} failed:\n{proc.stderr}")


def is_current(out: Path, settings: MPCSettings, families: dict, polish_margin: float | None = None,
               qp_solver: str = "osqp", hpipm_options: dict | None = None) -> bool:
    stamp = out / "build.stamp"
    if not stamp.exists() or not (out / LIBRARY).exists() or not (out / HARNESS).exists():
        return False
    native.check_folder(out / LIBRARY)  # before reading anything from the folder
    want = json.loads(json.dumps(generation_key(settings, families, polish_margin, qp_solver, hpipm_options),
                                 sort_keys=True))
    have = json.loads(stamp.read_text())
    lib_sha = have.pop(STAMP_SHA, None)
    return have == want and lib_sha == trusted_build.file_sha256(out / LIBRARY)


def library_sha256(out: Path) -> str | None:
    """The sha256 of out's library as built (its build.stamp), None without one."""
    try:
        return json.loads((out / "build.stamp").read_text()).get(STAMP_SHA)
    except (OSError, ValueError):
        return None


def ensure(slider: SliderParams | None = None, settings: MPCSettings | None = None, families: dict | None = None,
           out_dir: Path | None = None, polish_margin: float | None = None, qp_solver: str = "osqp",
           hpipm_options: dict | None = None) -> Path:
    """The folder of a compiled controller for these generation-time settings (generated
    and compiled when missing or out of date); by default default_dir(settings, families,
    polish_margin, qp_solver, hpipm_options).  The run-time settings (h, bounds, epsilon,
    slider, n_threads) do not matter here.  qp_solver "hpipm" builds HPIPM's library first
    (hpipm_build.ensure: once per user and CPU target)."""
    settings = settings or MPCSettings()
    fam = dict(families or paper_families(settings.N))
    polish_margin = check_polish_margin(polish_margin)
    qp_solver = check_qp_solver(qp_solver)
    if qp_solver == "hpipm":
        hpipm_config(hpipm_options)  # unknown options refused before anything is built
        if polish_margin is not None:
            raise ValueError("polish_margin applies to the OSQP engine only (HPIPM's interior point is not polished)")
    opts = (polish_margin, qp_solver, hpipm_options)
    out = Path(out_dir or default_dir(settings, fam, *opts))
    if not is_current(out, settings, fam, *opts):
        # one build per folder at a time: another process building it is waited for
        with native.build_lock(out.parent, f".{out.name}.lock"):
            if not is_current(out, settings, fam, *opts):
                generate(out, slider, settings, fam, *opts)
                build(out)
    return out


__all__ = ["generate", "build", "ensure", "default_dir", "ControllerBuildError", "osqp_settings", "c_buffer",
           "check_qp_solver", "hpipm_config", "QP_SOLVERS"]
