"""Solving the optimal distribution's programs: DAQP (default) or clarabel, re-checked row by row.

:func:`solve_qp` solves the T programs of a :class:`~wingalign.check.qp_program.QPBatch`
and returns :class:`OptimalForces` with a named :class:`QPStatus` per sample and, at the
infeasible ones, the limits that conflict; :func:`kkt_residuals` measures the solution.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from wingalign.check.qp_program import INF, QPBatch, RowInfo

__all__ = ["QPStatus", "OptimalForces", "solve_qp", "kkt_residuals", "SOLVERS", "ROW_TOL"]

SOLVERS = ("daqp", "clarabel")
#: a solved row may exceed its bound by this much (N, rows scaled to unit gradient)
ROW_TOL = 1e-7


class QPStatus(IntEnum):
    """Outcome of one sample's program (values follow DAQP's exit flags)."""

    SOLVED = 1
    INFEASIBLE = -1  # no contact forces meet every limit: the wrench is impossible here
    CYCLING = -2
    UNBOUNDED = -3
    ITERATION_LIMIT = -4
    NOT_CONVEX = -5
    NUMERICAL = -6  # the solver's answer broke a row on re-check: rejected
    SOLVER_ERROR = -7


_DAQP_STATUS = {1: QPStatus.SOLVED, 2: QPStatus.SOLVED, -1: QPStatus.INFEASIBLE, -2: QPStatus.CYCLING,
                -3: QPStatus.UNBOUNDED, -4: QPStatus.ITERATION_LIMIT, -5: QPStatus.NOT_CONVEX}


@dataclass(frozen=True)
class OptimalForces:
    """Solution of T programs.

    F: (T, N, 3) contact forces on the wing in {M}, N (NaN where status is not SOLVED).
    z: (T, nz) internal-force coordinates on the null-space basis, N. min_norm: (T, N, 3).
    status: (T,) int8 :class:`QPStatus` values. lam: (T, m) multipliers of the scaled rows.
    conflicts: {sample index: [dict(positioner, axis, quantity, limit, excess, unit)]} for
    infeasible samples: the limits the least-violating forces still break.
    relaxed: (T, N, 3) those least-violating forces in {M}, N (NaN where solved); they
    satisfy W F = P and serve the diagnosis only, never as a distribution.
    """

    F: np.ndarray
    z: np.ndarray
    min_norm: np.ndarray
    status: np.ndarray
    lam: np.ndarray
    iterations: np.ndarray
    conflicts: dict
    relaxed: np.ndarray
    rows: RowInfo
    solver: str
    cone: str
    faces: int
    passes: int = 1
    qp: QPBatch | None = field(default=None, repr=False)

    @property
    def ok(self) -> bool:
        """True if every sample is SOLVED."""
        return bool((self.status == QPStatus.SOLVED).all())

    def status_names(self) -> list[str]:
        """The status of every sample by name, (T,)."""
        return [QPStatus(int(s)).name for s in self.status]

    def counts(self) -> dict:
        """{status name: number of samples}."""
        vals, cnt = np.unique(self.status, return_counts=True)
        return {QPStatus(int(v)).name: int(c) for v, c in zip(vals, cnt)}

    def info(self) -> dict:
        """How it was solved (summary.json's "optimal"): solver, cone, faces, passes, status counts."""
        return {"solver": self.solver, "cone": self.cone, "faces": self.faces if self.cone == "pyramid" else None,
                "passes": self.passes, "status": self.counts()}


def _row_violation(qp, z):
    """Largest excess over the rows (and cones) of z (T, nz): (T,) N; NaN z gives NaN."""
    T = z.shape[0]
    v = np.zeros(T)
    if qp.A.shape[1]:
        v = (np.einsum("tra,ta->tr", qp.A, z) - qp.b).max(axis=1)
    if qp.soc_C.shape[0]:
        u = np.einsum("sja,ta->tsj", qp.soc_C, z) + qp.soc_c
        v = np.maximum(v, (np.linalg.norm(u[..., 1:], axis=-1) - u[..., 0]).max(axis=1))
    return v


def _solve_daqp(qp, warm=False):
    import daqp

    T, m, nz = qp.A.shape
    z = np.zeros((T, nz))
    lam = np.zeros((T, m))
    st = np.empty(T, dtype=np.int8)
    its = np.zeros(T, dtype=np.int32)
    if m == 0:  # no limits: the unconstrained minimiser
        z[:] = -np.linalg.solve(qp.H, qp.f[..., None])[..., 0]
        st[:] = QPStatus.SOLVED
        return z, lam, st, its
    blower = np.full(m, -INF)
    sense = np.zeros(m, dtype=np.int32)
    prev = None
    for t in range(T):
        kw = {"primal_start": prev} if (warm and prev is not None) else {}
        x, _fv, flag, info = daqp.solve(qp.H[t], qp.f[t], qp.A[t], qp.b[t], blower, sense, **kw)
        status = _DAQP_STATUS.get(int(flag), QPStatus.SOLVER_ERROR)
        if status == QPStatus.SOLVED:
            z[t] = x
            lam[t] = info["lam"]
            its[t] = info["iterations"]
            prev = z[t]
        st[t] = status
    return z, lam, st, its


def _solve_clarabel(qp):
    import clarabel
    from scipy import sparse

    T, m, nz = qp.A.shape
    ns = qp.soc_C.shape[0]

    def settings(tol):
        st_ = clarabel.DefaultSettings()
        st_.verbose = False
        st_.tol_gap_abs = st_.tol_gap_rel = st_.tol_feas = tol
        st_.tol_ktratio = 1e-8
        return st_

    # tight first; a few samples stall (InsufficientProgress) at 1e-12: retry looser
    ladder = [settings(tol) for tol in (1e-12, 1e-11, 1e-10)]
    z = np.zeros((T, nz))
    lam = np.zeros((T, m))
    st = np.empty(T, dtype=np.int8)
    its = np.zeros(T, dtype=np.int32)
    cones = ([clarabel.NonnegativeConeT(m)] if m else []) + [clarabel.SecondOrderConeT(3)] * ns
    S = clarabel.SolverStatus
    for t in range(T):
        Acl = sparse.csc_matrix(np.vstack([qp.A[t]] + ([-qp.soc_C.reshape(-1, nz)] if ns else [])))
        bcl = np.concatenate([qp.b[t]] + ([qp.soc_c[t].reshape(-1)] if ns else []))
        Pcl = sparse.csc_matrix(np.triu(qp.H[t]))
        for sett in ladder:
            sol = clarabel.DefaultSolver(Pcl, qp.f[t], Acl, bcl, cones, sett).solve()
            if sol.status not in (S.InsufficientProgress, S.NumericalError, S.AlmostSolved):
                break
        if sol.status in (S.Solved, S.AlmostSolved):
            z[t] = np.asarray(sol.x)
            lam[t] = np.asarray(sol.z)[:m]
            st[t] = QPStatus.SOLVED
        elif sol.status in (S.PrimalInfeasible, S.AlmostPrimalInfeasible):
            st[t] = QPStatus.INFEASIBLE
        elif sol.status in (S.DualInfeasible, S.AlmostDualInfeasible):
            st[t] = QPStatus.UNBOUNDED
        elif sol.status in (S.MaxIterations, S.MaxTime):
            st[t] = QPStatus.ITERATION_LIMIT
        else:
            st[t] = QPStatus.NUMERICAL
        its[t] = sol.iterations
    return z, lam, st, its


def _conflicts(qp, t, names):
    """Limits in conflict at sample t: least-squares relaxation A z - s <= b, min |s|^2."""
    import daqp

    A, b = qp.A[t], qp.b[t]
    m, nz = A.shape
    ns = qp.soc_C.shape[0]
    if ns:  # linearise nothing: relax the cones as 16-face pyramids for the diagnosis
        rows, bs = [], []
        for s in range(ns):
            C, c = qp.soc_C[s], qp.soc_c[t, s]
            for k in range(16):
                th = 2 * np.pi * k / 16
                g = np.cos(th) * C[1] + np.sin(th) * C[2] - np.cos(np.pi / 16) * C[0]
                rows.append(g), bs.append(np.cos(np.pi / 16) * c[0] - np.cos(th) * c[1] - np.sin(th) * c[2])
        A = np.vstack([A, rows])
        b = np.concatenate([b, bs])
    mm = A.shape[0]
    He = np.eye(nz + mm)
    He[:nz, :nz] *= 1e-12
    Ae = np.hstack([A, -np.eye(mm)])
    x, _fv, flag, _info = daqp.solve(He, np.zeros(nz + mm), Ae, b, np.full(mm, -INF), np.zeros(mm, dtype=np.int32))
    s = np.maximum(A @ x[:nz] - b, 0.0)
    relaxed = qp.F0[t] + qp.program.Bi @ x[:nz]  # (N, 3) the least-violating forces
    rn = np.concatenate([qp.rownorm[t], np.ones(mm - m)])
    rows = qp.program.rows
    out = {}
    for r in np.flatnonzero(s > 1e-6):
        if r < m:
            key = (int(rows.positioner[r]), rows.axis[r], rows.quantity[r], float(rows.limit[r]))
        else:
            i, mup = qp.program.socs[(r - m) // 16][:2]
            key = (int(i), "contact", "no_slip", float(mup))
        out[key] = max(out.get(key, 0.0), float(s[r] * rn[r]))
    unit = {"hold": "N", "min_press": "N", "no_slip": "N", "force": "N", "torque": "N*m"}
    listed = [
        {"positioner": names[i], "axis": ax, "quantity": q, "limit": lim, "excess": ex, "unit": unit[q]}
        for (i, ax, q, lim), ex in sorted(out.items(), key=lambda kv: -kv[1])
    ]
    return listed, relaxed


def solve_qp(qp: QPBatch, *, solver: str = "daqp", names=None, warm: bool = False) -> OptimalForces:
    """Solve the T programs of ``qp``; re-check every row; diagnose infeasible samples.

    warm: start DAQP from the previous sample's solution (slower than cold on these
    3-variable programs: see benchmarks/bench_optimal.py).
    """
    if solver not in SOLVERS:
        raise ValueError(f"solve_qp: solver must be one of {SOLVERS}, got {solver!r}")
    if qp.soc_C.shape[0] and solver == "daqp":
        raise ValueError("solve_qp: the exact friction cone needs solver='clarabel' (daqp takes the pyramid)")
    z, lam, st, its = _solve_daqp(qp, warm=warm) if solver == "daqp" else _solve_clarabel(qp)
    st[(st == QPStatus.SOLVED) & (_row_violation(qp, z) > ROW_TOL)] = QPStatus.NUMERICAL
    bad = st != QPStatus.SOLVED
    z[bad] = np.nan
    lam[bad] = np.nan
    F = qp.forces(z)
    names = names if names is not None else [str(i) for i in range(qp.F0.shape[1])]
    conflicts = {}
    relaxed = np.full_like(F, np.nan)
    for t in np.flatnonzero(st == QPStatus.INFEASIBLE):
        conflicts[int(t)], relaxed[t] = _conflicts(qp, t, names)
    return OptimalForces(F=F, z=z, min_norm=qp.F0, status=st, lam=lam, iterations=its, conflicts=conflicts, relaxed=relaxed,
                         rows=qp.program.rows, solver=solver, cone=qp.program.cone, faces=qp.program.faces, qp=qp)


def kkt_residuals(sol: OptimalForces) -> dict:
    """KKT residuals of the scaled programs at the solution (pyramid, daqp multipliers).

    Returns {"stationarity", "primal", "dual", "complementarity"}: each (T,), in the scaled
    units (N for rows); NaN at unsolved samples.
    """
    qp = sol.qp
    z, lam = sol.z, sol.lam
    g = np.einsum("tab,tb->ta", qp.H, z) + qp.f + np.einsum("tra,tr->ta", qp.A, lam)
    slack = qp.b - np.einsum("tra,ta->tr", qp.A, z)
    ref = np.maximum(1.0, np.abs(qp.f).max(axis=1))
    return {
        "stationarity": np.abs(g).max(axis=1) / ref,
        "primal": np.maximum(-slack, 0).max(axis=1, initial=0.0),
        "dual": np.maximum(-lam, 0).max(axis=1, initial=0.0),
        "complementarity": np.abs(lam * slack).max(axis=1, initial=0.0),
    }
