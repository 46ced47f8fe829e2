"""The exact hybrid MPC as a controller with the FOMController's interface: branch and bound over
mode schedules (bnb) or the big-M MIQP through Bonmin (bonmin), the FOM its seed and fallback."""
from __future__ import annotations

import time

import numpy as np

from ..dynamics import native
from ..mpc.families import paper_families, schedule_label
from ..mpc.fom import ControlResult, FOMController, check_nominal, check_state
from ..dynamics.params import MPCSettings, SliderParams
from ..mpc.qp import QPTemplate, parse_schedule, unpack
from ..mpc.solvers import make_solver

from .bonmin import MIQPProblem, MIQPSolution, require_bonmin
from .settings import MIQPSettings

TRIVIAL_COST = 1e-12  # a FOM cost this small is optimal to this absolute tolerance (J >= 0)
# bnb: the search stops this long before the tick's deadline, for the bookkeeping after it (the
# result, the plan's unpacking, outside the search: 0.6-0.7 ms measured on N = 35) and one QP's last iteration
BOOKKEEPING_S = 1.5e-3


class MIQPController:
    """MPC by the MIQP: the same interface as FOMController.

    ``settings`` is the MPCSettings in force, with N = the MIQP horizon (the run loop
    builds nominals of that length).  solver "bnb" (default): each tick is the branch and
    bound of ``bnb.BnBSolver`` seeded with the FOM families (paper, same N) and the previous
    optimum shifted; ``miqp_proven`` / ``miqp_limited`` count the ticks proven optimal and
    those stopped by the node or time limit (the incumbent applied).  solver "bonmin": the
    internal FOM is solved first (its cost is the cutoff and its solution the fallback),
    then Bonmin.  ``fallbacks`` (= ``miqp_fallbacks``) counts ticks where the solver gave no
    feasible point and the FOM solution was applied.
    """

    def __init__(self, slider: SliderParams | None = None, settings: MPCSettings | None = None,
                 miqp: MIQPSettings | None = None, families: dict | None = None,
                 model: native.NativeModel | None = None):
        self.slider = slider or SliderParams()
        self.miqp = miqp or MIQPSettings()
        if self.miqp.solver == "bonmin":
            require_bonmin()
        base = settings or MPCSettings()
        N = self.miqp.N or base.N
        self.settings = base.with_(N=N)
        # The FOM with the same settings (and QP solver); its cost is the cutoff: cutoff_rel
        # covers the solver's tolerance (OSQP at eps 1e-5 is ~1e-6 relative after polishing).
        self.fom = FOMController(self.slider, self.settings, families=families or paper_families(N), model=model)
        self.data = self.fom.data  # one linearisation per tick, shared
        self.blocks = self.miqp.block_lengths(N)
        self._problem = MIQPProblem(self.settings, self.data, self.miqp) if self.miqp.solver == "bonmin" else None
        self._cut_families = [k for k, s in self.fom.families.items() if self.representable(s)]
        self.bnb = None
        if self.miqp.solver == "bnb":
            from .bnb import BnBSolver

            self.bnb = BnBSolver(self.settings, self.data, self.blocks, time_limit_s=self.miqp.time_limit_s,
                                 node_limit=self.miqp.node_limit, gap_rel=self.miqp.gap_rel)
        self.miqp_proven = 0  # bnb: ticks proven optimal (to gap_rel)
        self.miqp_limited = 0  # bnb: ticks stopped by the node / time limit (incumbent applied)
        self.last_bnb = None
        self._polish: dict = {}  # schedule -> (QPTemplate, solver, set up?)
        self.miqp_fallbacks = 0
        self.cutoff_confirmations = 0  # ticks where nothing beat the FOM cutoff (FOM schedule optimal)
        self.trivial_ticks = 0  # ticks where a FOM family had J <= TRIVIAL_COST (optimal, no Bonmin call)
        self.ticks = 0
        self.last: MIQPSolution | None = None

    @property
    def fallbacks(self) -> int:
        return self.miqp_fallbacks

    @property
    def problem(self) -> MIQPProblem:
        """The big-M MIQP through Bonmin (built on first use with solver "bnb")."""
        if self._problem is None:
            self._problem = MIQPProblem(self.settings, self.data, self.miqp)
        return self._problem

    def representable(self, schedule) -> bool:
        """Is the schedule constant over the blocks (a point of the blocked MIQP)?"""
        from .bnb import representable

        return representable(parse_schedule(schedule, self.settings.N), self.blocks)

    # ------------------------------------------------------------------
    def _check(self, x0, Xs, Us):
        N = self.settings.N
        x0 = check_state("x0 (measured state)", x0)
        Xs, Us = check_nominal(Xs, Us, N)
        return x0, Xs, Us

    def prepare(self, x0, Xs, Us) -> None:
        """Fill this tick's numbers (linearisation, FOM QPs and the MIQP) without solving."""
        x0, Xs, Us = self._check(x0, Xs, Us)
        self.fom.prepare(x0, Xs, Us)
        if self._problem is not None:
            self._problem.update()

    def _ref_cost(self) -> float:
        xb = self.data.block("xbar0")
        s = self.settings
        return float(xb @ ((np.array(s.Q) + np.array(s.Q_N)) * xb)) + 1e-12

    def solve_miqp(self, fom_res: ControlResult | None = None) -> MIQPSolution:
        """Fill the MIQP numbers of the prepared tick (``fom.prepare`` or ``fom.control`` done)
        and solve it; with ``fom_res`` (and fom_cutoff) its best representable family's cost
        J_F gives Bonmin's cutoff J_F (1 + cutoff_rel) and the box of J <= that level."""
        cands = {}
        if fom_res is not None and self.miqp.fom_cutoff:
            cands = {k: fom_res.costs[k] for k in self._cut_families if np.isfinite(fom_res.costs.get(k, np.nan))}
        if not cands:
            self.problem.update()
            return self.problem.solve(scale=1.0 / max(self._ref_cost(), 1e-14))
        best = min(cands, key=cands.get)
        if cands[best] <= TRIVIAL_COST:
            # J >= 0 everywhere: a family at J ~ 0 (the slider on its nominal) is optimal.
            sol = self._fom_point(best, fom_res)
            if sol is not None:
                self.trivial_ticks += 1
                return sol
        Jc = max(cands[best], 1e-14)
        self.problem.update(level=Jc * (1.0 + self.miqp.cutoff_rel))
        sol = self.problem.solve(scale=1.0 / Jc, cutoff=True)
        if not sol.ok and sol.status == "INFEASIBLE":
            # Nothing beats the FOM family by cutoff_rel: that family's schedule is optimal
            # (to cutoff_rel).  Solve the MIQP with its binaries fixed for the exact point.
            fixed = self.problem.solve(scale=1.0 / Jc, fixed=self.fom.families[best])
            fixed.solve_time_s += sol.solve_time_s
            fixed.status = f"cutoff not beaten ({best} optimal); fixed: {fixed.status}"
            fixed.cutoff = sol.cutoff
            if fixed.ok:
                self.cutoff_confirmations += 1
            return fixed
        return sol

    def _fom_point(self, fam: str, fom_res: ControlResult) -> MIQPSolution | None:
        """The MIQP point of the FOM family ``fam`` (winner of fom_res), verified."""
        if fom_res.family != fam or fom_res.x_bar is None:
            return None
        self.problem.update()
        z = np.concatenate([fom_res.x_bar.T.ravel(), fom_res.u_bar.T.ravel()])
        w = self.problem.point(z, self.fom.families[fam])
        ok, viol, integ = self.problem.check(w)
        if not ok:
            return None
        J = float(0.5 * np.dot(self.problem.P_diag * z, z))
        return MIQPSolution(True, f"trivial: FOM {fam} cost {J:.1e} <= {TRIVIAL_COST:g} (J >= 0)", J, z,
                            self.problem.schedule_of(w[self.problem.nc:]), 0.0, viol, integ, None, w)

    def solve_fixed(self, x0, Xs, Us, schedule) -> MIQPSolution:
        """The MIQP with its binaries fixed to ``schedule`` (must be constant over the
        blocks): equals that schedule's FOM QP."""
        self.prepare(x0, Xs, Us)
        self.problem.update()
        return self.problem.solve(scale=1.0 / max(self._ref_cost(), 1e-14), fixed=schedule, accurate=True)

    def polish(self, schedule) -> tuple:
        """(QPResult, template) of the FOM QP of ``schedule`` on this tick's data (Clarabel)."""
        key = tuple(schedule)
        if key not in self._polish:
            if len(self._polish) > 256:
                self._polish.clear()
            self._polish[key] = [QPTemplate(key, self.settings, self.data), make_solver("clarabel"), False]
        entry = self._polish[key]
        t, solver, ready = entry
        t.update(self.data)
        if not ready:
            solver.setup(t.P, t.q, t.A(), t.l, t.u)
            entry[2] = True
        else:
            solver.update(t.Ax, t.l, t.u)
        return solver.solve(), t

    def control(self, x0, Xs, Us) -> ControlResult:
        """One tick: measured state x0, nominal states Xs (4, N+1), nominal inputs Us (2, N).
        With bnb, ``time_limit_s`` is the tick's deadline, counted from this call (the checks, the
        linearisation, the search and its QPs, the bookkeeping)."""
        t_start = time.perf_counter()
        N = self.settings.N
        x0, Xs, Us = self._check(x0, Xs, Us)
        self.ticks += 1
        if self.bnb is not None:
            return self._control_bnb(x0, Xs, Us, t_start + self.miqp.time_limit_s - BOOKKEEPING_S)
        fom_res = self.fom.control(x0, Xs, Us)  # fills self.data
        sol = self.solve_miqp(fom_res)
        self.last = sol
        costs = {"miqp": sol.cost, **{f"fom:{k}": v for k, v in fom_res.costs.items()}}
        statuses = {"miqp": sol.status, **{f"fom:{k}": v for k, v in fom_res.statuses.items()}}
        times = {"miqp": sol.solve_time_s, **{f"fom:{k}": v for k, v in fom_res.solve_times_s.items()}}
        iters = {f"fom:{k}": v for k, v in fom_res.iterations.items()}
        if not sol.ok:
            self.miqp_fallbacks += 1
            why = f"FOM {fom_res.family or fom_res.fallback} (MIQP: {sol.status}, no feasible point)"
            fam = f"fom:{fom_res.family}" if fom_res.family else None
            return ControlResult(u=fom_res.u, family=fam, costs=costs, statuses=statuses,
                                 solve_times_s=times, iterations=iters, fallback=why, x_bar=fom_res.x_bar,
                                 u_bar=fom_res.u_bar, u_plan=fom_res.u_plan, failed=["miqp"])
        z = sol.z
        if self.miqp.polish:
            qp, _ = self.polish(sol.schedule)
            times["polish"] = qp.solve_time_s
            statuses["polish"] = qp.status
            if qp.ok:
                costs["miqp_bonmin"] = sol.cost
                costs["miqp"] = qp.cost
                z = qp.z
        x_bar, u_bar = unpack(z, N)
        u_plan = np.clip(Us + u_bar, self.settings.u_lower[:, None], self.settings.u_upper[:, None])
        return ControlResult(u=u_plan[:, 0].copy(), family=schedule_label(sol.schedule), costs=costs,
                             statuses=statuses, solve_times_s=times, iterations=iters,
                             x_bar=x_bar, u_bar=u_bar, u_plan=u_plan)

    def _control_bnb(self, x0, Xs, Us, deadline: float) -> ControlResult:
        """One tick by branch and bound (``bnb.py``) by ``deadline`` (``time.perf_counter()``); the FOM
        only when it finds no point."""
        N = self.settings.N
        self.fom.prepare(x0, Xs, Us)
        res = self.bnb.solve(self.fom.families, deadline=deadline)
        self.last_bnb = res
        if res.status == "optimal":
            self.miqp_proven += 1
            status = "optimal"
        elif res.status == "limit":
            self.miqp_limited += 1
            status = f"limit (gap {res.gap:.2e}, {res.nodes} QPs, {res.solve_time_s * 1e3:.1f} ms)"
        else:
            status = res.status
        self.last = MIQPSolution(res.ok, status, res.cost, res.z, res.schedule, res.solve_time_s)
        costs = {"miqp": res.cost, **{f"fom:{k}": v for k, v in res.seed_costs.items() if k in self.fom.families}}
        statuses, times, iters = {"miqp": status}, {"miqp": res.solve_time_s}, {"miqp": res.nodes}
        if not res.ok:
            self.miqp_fallbacks += 1
            fr = self.fom.control(x0, Xs, Us)
            why = f"FOM {fr.family or fr.fallback} (MIQP: {status}, no feasible point)"
            return ControlResult(u=fr.u, family=f"fom:{fr.family}" if fr.family else None, costs=costs,
                                 statuses=statuses, solve_times_s=times, iterations=iters, fallback=why,
                                 x_bar=fr.x_bar, u_bar=fr.u_bar, u_plan=fr.u_plan, failed=["miqp"])
        x_bar, u_bar = unpack(res.z, N)
        u_plan = np.clip(Us + u_bar, self.settings.u_lower[:, None], self.settings.u_upper[:, None])
        return ControlResult(u=u_plan[:, 0].copy(), family=schedule_label(res.schedule), costs=costs,
                             statuses=statuses, solve_times_s=times, iterations=iters,
                             x_bar=x_bar, u_bar=u_bar, u_plan=u_plan)
