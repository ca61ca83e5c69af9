"""Check a planned move against the cell's limits, before the wing moves.

``check_run(run)`` evaluates a :class:`~wingalign.core.run.Run` against every limit the
cell sets (any limit may be missing: it is then *unchecked*, and listed so):

per axis (positioner i, axis x/y/z)
    stroke (joint coordinate in [lo, hi]), speed |j'|, accel |j''|, axial force |F|,
    motor torque |tau| (peak), rms torque sqrt(1/tf int tau^2 dt), motor speed |j'| / k;
per cup (axis "contact"), with f_n = n . f the normal force of the cup on the wing in
{M} (positive pressing into the skin) and f_t = f - f_n n:
    hold:      f_n >= -vacuum_hold / safety_factor
    min_press: f_n >= min_press
    no_slip:   |f_t| <= static_friction (f_n + vacuum_hold) / safety_factor.

Margins. For an upper limit L on a value x: (L - x) / L. For the stroke: distance to the
nearer end over the stroke length. For the cup: (f_n - bound) / scale and (cap - |f_t|) /
scale, with scale the bound (|cap|), but at least 5 % of an equal share of the weight
m_B g0 / N (times mu / sf for no_slip): a pad with no suction has a hold bound of 0.
A limit is broken where its margin is below -1e-9.

Peaks between samples. Joint speeds and accelerations are not exactly quintic in time
when the wing turns, so the samples can miss the true extrema. For every checked series
the (up to) two lowest discrete local minima of the margin are refined on the bracketing
interval [t_(k-1), t_(k+1)] by Brent's method (:mod:`wingalign.check.refine`: parabolic
steps safeguarded by golden sections, all minima at once, one evaluation of the analytic
pipeline (planner, IK, dynamics, distribution, Eq. 22/26) per step at the trial times of
the minima not yet converged), to 1.5e-8 |t| + 1e-7 of the bracket in time or until the
margin is flat to 1e-12; a smooth minimum takes about 6 steps, one pinned at a jump (a
Coulomb term switching at its speed deadband) about 25. ``tests/test_check_refine.py``
checks the result against dense sampling. The rms torque is the trapezoid integral over
the samples.

With the optimal distribution, samples where no admissible forces exist are checked with
the least-violating forces of the relaxed program (they say by how much each conflicting
limit must give); where the minimum-norm forces break a force-dependent limit that the
optimal forces meet, ``redundancy_saved`` says so.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from wingalign.core import actuators, distribution, dynamics, kinematics, trajectory
from wingalign.io.jsonplain import to_plain

__all__ = ["CheckStatus", "CheckResult", "check_run", "check_cell", "QUANTITIES", "TOL", "broken", "evaluate_margins", "run_margins"]

#: quantity -> (cell key, SI unit, per "axis" or per "contact")
QUANTITIES = {
    "stroke": ("stroke", "m", "axis"),
    "speed": ("max_speed", "m/s", "axis"),
    "accel": ("max_accel", "m/s^2", "axis"),
    "force": ("max_force", "N", "axis"),
    "torque": ("max_torque", "N*m", "axis"),
    "rms_torque": ("max_rms_torque", "N*m", "axis"),
    "motor_speed": ("max_motor_speed", "rad/s", "axis"),
    "hold": ("contact.vacuum_hold", "N", "contact"),
    "min_press": ("contact.min_press", "N", "contact"),
    "no_slip": ("contact.static_friction", "N", "contact"),
}
#: force-dependent quantities (the distribution changes them)
FORCE_QUANTITIES = ("force", "torque", "rms_torque", "hold", "min_press", "no_slip")
#: a margin below -TOL (fraction) breaks the limit
TOL = 1e-9
#: cup margins are relative to the bound, but to at least this fraction of an equal share
#: of the weight, m_B g0 / N (a pad without suction has a hold bound of 0)
CONTACT_FLOOR = 0.05


class CheckStatus(IntEnum):
    """Outcome of a check (the values are the exit codes of ``wingalign check``)."""

    WITHIN_LIMITS = 0
    LIMIT_BROKEN = 1


@dataclass
class CheckResult:
    """The check of one move.

    feasible: every checked limit holds. violations: [{"positioner", "axis" (x/y/z or
    "contact"), "quantity", "limit", "worst", "time", "unit", "margin_pct"}], worst first,
    SI units. margins: {positioner: {axis: {quantity: {"value", "limit", "margin_pct",
    "time", "unit"}}}}. unchecked: [{"positioner", "axis", "quantity", "key"}] limits the
    cell does not set. notes: sentences for the report. redundancy_saved: limits the
    minimum-norm forces break and the optimal ones meet (optimal runs only).
    """

    feasible: bool
    status: CheckStatus
    violations: list
    margins: dict
    unchecked: list
    notes: list = field(default_factory=list)
    distribution: str = "min-norm"
    cell: str = ""
    duration: float = float("nan")
    samples: int = 0
    redundancy_saved: list = field(default_factory=list)
    infeasible_samples: int = 0
    tightest: dict | None = None
    required_margin: float = 0.0

    def verdict_findings(self) -> list:
        """This check's part of the command's verdict (:func:`wingalign.check.verdict.from_limits`)."""
        from wingalign.check.verdict import from_limits

        return from_limits(self)

    def to_dict(self) -> dict:
        """Plain-JSON form: feasible, status, violations, margins, unchecked, notes, ..."""
        return to_plain({
            "feasible": self.feasible, "status": self.status.name, "cell": self.cell, "distribution": self.distribution,
            "duration_s": self.duration, "samples": self.samples, "violations": self.violations, "margins": self.margins,
            "tightest": self.tightest, "unchecked": self.unchecked, "redundancy_saved": self.redundancy_saved,
            "infeasible_samples": self.infeasible_samples, "notes": self.notes, "required_margin_pct": 100.0 * self.required_margin,
        })

    def to_json(self, indent: int | None = 1) -> str:
        """:meth:`to_dict` as a JSON string (non-finite numbers as null)."""
        return json.dumps(self.to_dict(), indent=indent, allow_nan=False)


# ---------------------------------------------------------------------------
# Margin series
# ---------------------------------------------------------------------------


def _upper(x, L):
    """value |x|, limit, margin (L - |x|) / L: arrays (T, N, 3); NaN where L is NaN."""
    v = np.abs(x)
    Lb = np.broadcast_to(L, v.shape)
    return v, Lb, (Lb - v) / Lb


def evaluate_margins(cell, joint, velocity, acceleration, force, torque, F_wing) -> dict:
    """Value, limit and margin of every checked quantity at T samples.

    joint, velocity, acceleration: (T, N, 3) m, m/s, m/s^2. force: (T, N, 3) axial N.
    torque: (T, N, 3) N m. F_wing: (T, N, 3) contact forces on the wing in {M}, N.
    Returns {name: (value, limit, margin)}, each (T, N, 3) for axis quantities (names
    "stroke_hi", "stroke_lo", "speed", ...) or (T, N) for cups ("hold", ...); margins as
    fractions. Only quantities with at least one finite limit are present.
    """
    L, ct = cell.limits, cell.contact
    out = {}
    lo, hi = L.stroke[..., 0], L.stroke[..., 1]
    if np.isfinite(hi).any():
        span = hi - lo
        out["stroke_hi"] = (joint, np.broadcast_to(hi, joint.shape), (hi - joint) / span)
        out["stroke_lo"] = (joint, np.broadcast_to(lo, joint.shape), (joint - lo) / span)
    for name, x, lim in (("speed", velocity, L.max_speed), ("accel", acceleration, L.max_accel), ("force", force, L.max_force),
                         ("torque", torque, L.max_torque), ("motor_speed", actuators.motor_speeds(cell, velocity), L.max_motor_speed)):
        if np.isfinite(lim).any():
            out[name] = _upper(x, lim)
    if ct.present.any():
        n = ct.normal
        fn = np.einsum("tnj,nj->tn", F_wing, n)
        ft = np.linalg.norm(F_wing - fn[..., None] * n, axis=-1)
        floor = CONTACT_FLOOR * cell.mass * (cell.gravity if cell.gravity > 0 else 9.81) / cell.n
        sf, H = ct.safety_factor, ct.vacuum_hold
        bound = np.broadcast_to(-H / sf, fn.shape)
        out["hold"] = (fn, bound, (fn - bound) / np.maximum(H / sf, floor))
        if np.isfinite(ct.min_press).any():
            p = np.broadcast_to(ct.min_press, fn.shape)
            out["min_press"] = (fn, p, (fn - p) / np.maximum(p, floor))
        if np.isfinite(ct.static_friction).any():
            mup = ct.static_friction / sf
            cap = mup * (fn + H)
            out["no_slip"] = (ft, cap, (cap - ft) / np.maximum(np.abs(cap), mup * floor))
    return out


def _forces_for_check(run):
    """Contact forces, axial forces and torques to check: the run's, except at infeasible
    optimal samples, where the relaxed (least-violating) forces stand in."""
    F, Fa, tau = run.contact_force_wing, run.force, run.torque
    sol = run.optimal
    if sol is None:
        return F, Fa, tau
    bad = np.isnan(F).any(axis=(1, 2)) & np.isfinite(sol.relaxed).all(axis=(1, 2))
    if not bad.any():
        return F, Fa, tau
    F, Fa, tau = F.copy(), Fa.copy(), tau.copy()
    R = run.motion.R[bad]
    h = kinematics.to_joint(run.cell, np.einsum("tij,tnj->tni", R, sol.relaxed[bad]), vector=True)
    fric = run.friction
    Fa[bad] = actuators.axis_forces(run.cell, h, run.velocity[bad], run.acceleration[bad], friction=fric)
    tau[bad] = actuators.motor_torques(run.cell, Fa[bad], run.acceleration[bad])
    F[bad] = sol.relaxed[bad]
    return F, Fa, tau


def broken(margin, required: float = 0.0):
    """True where a margin (fraction, any shape) breaks its limit: the one definition of
    "broken". required: the margin a check demands (``--margin 10%`` = 0.1), 0 by default."""
    return np.asarray(margin) < required - TOL


def run_margins(run) -> dict:
    """:func:`evaluate_margins` of a run's samples (the relaxed forces at infeasible optimal samples)."""
    F, Fa, tau = _forces_for_check(run)
    return evaluate_margins(run.cell, run.joint, run.velocity, run.acceleration, Fa, tau, F)


def _pipeline_margins(run, times):
    """The run's pipeline (same cell, move, distribution, friction) at arbitrary times (C,):
    ({name: (value, limit, margin)} at the sorted unique times, inverse index (C,))."""
    from wingalign.core.simulate import run_from_forces

    cell, mv = run.cell, run.cell.move
    ts, inv = np.unique(np.clip(times, 0.0, mv.duration), return_inverse=True)
    motion = trajectory.plan(mv.start, mv.target, mv.duration, ts, path=mv.path, angles=False)  # the physics only
    fric = run.friction
    sol = run.optimal
    if run.distribution == "optimal" and sol is not None:
        from wingalign.check.optimal import run_optimal

        # the run's own program: the per-cell constraint setup is built once per check, not per refinement step
        r = run_optimal(cell, motion, friction=fric, faces=sol.faces, cone=sol.cone, solver=sol.solver, on_infeasible="nan",
                        program=sol.qp.program)
    else:
        jm = kinematics.inverse_kinematics(cell, motion)
        P = dynamics.required_wrench(cell, motion)
        W = dynamics.wrench_matrix(cell)
        r = run_from_forces(cell, motion, jm, P, distribution.min_norm_forces(W, P), W=W, friction=fric)
    return run_margins(r), inv


def _candidates(run, series, n_best):
    """The brackets to refine: for every series column, its (up to) n_best lowest discrete
    local minima k, bracket [t_(k-1), t_(k+1)] (clipped at the ends). Returns names (list),
    cols, a, b, k (arrays, one entry per candidate) and the margins at the samples mm."""
    t = run.t
    T = len(t)
    names, cols, ks, vals = [], [], [], []
    for name, (_v, _l, mar) in series.items():
        M = mar.reshape(T, -1)
        for col in range(M.shape[1]):
            m = M[:, col]
            if not np.isfinite(m).any():
                continue
            mm = np.where(np.isfinite(m), m, np.inf)
            left = np.concatenate([[np.inf], mm[:-1]])
            right = np.concatenate([mm[1:], [np.inf]])
            loc = np.flatnonzero((mm <= left) & (mm <= right) & np.isfinite(mm))
            for k in loc[np.argsort(mm[loc], kind="stable")[:n_best]]:
                if T > 1:
                    names.append(name)
                    cols.append(col)
                    ks.append(int(k))
                    vals.append(float(mm[k]))
    k = np.array(ks, dtype=int)
    return names, np.array(cols, dtype=int), t[np.maximum(k - 1, 0)], t[np.minimum(k + 1, T - 1)], k, np.array(vals)


def _refine(run, series, n_best=2):
    """The margin minima between samples, refined on the analytic pipeline.

    series: {name: (value, limit, margin)} at the run's samples. Every candidate of
    :func:`_candidates` is minimised on its bracket by Brent's method, all at once
    (:func:`wingalign.check.refine.minimize_brackets`: one pipeline evaluation per step, at
    the trial times of the candidates not yet converged). An interior minimum starts from
    its sample (no evaluation). A minimum at an end of the move is first tested for its
    slope, at 1e-6 of the sample interval inside: a margin that rises from the end has its
    minimum there (the sample stands); one that falls is refined on (end, next sample).
    Returns {(name, col): (margin, value, limit, time)} of the refined minima (col: flat index).
    """
    from wingalign.check.refine import minimize_brackets

    names, cols, a, b, k, f0 = _candidates(run, series, n_best)
    if not names:
        return {}
    T, C = len(run.t), len(names)
    by_name = {}
    for c, nm in enumerate(names):
        by_name.setdefault(nm, []).append(c)
    by_name = {nm: np.array(ix) for nm, ix in by_name.items()}

    def evaluate(sel, x):
        """(margin, value, limit) (3, M) of candidates sel (M,) at times x (M,)."""
        ev, inv = _pipeline_margins(run, x)
        out = np.full((3, len(sel)), np.nan)
        pos = np.full(C, -1)
        pos[sel] = np.arange(len(sel))
        for nm, ix in by_name.items():
            ix = ix[pos[ix] >= 0]
            if len(ix):
                j = pos[ix]
                shape = ev[nm][2].shape
                for q, part in enumerate((2, 0, 1)):  # the series hold (value, limit, margin)
                    out[q, j] = np.broadcast_to(ev[nm][part], shape).reshape(shape[0], -1)[inv[j], cols[ix]]
        return out

    x = run.t[k].astype(float)
    F = np.vstack([f0, np.full((2, C), np.nan)])
    for nm, ix in by_name.items():  # the samples' own values and limits
        v, lim, mar = series[nm]
        F[1, ix] = v.reshape(T, -1)[k[ix], cols[ix]]
        F[2, ix] = np.broadcast_to(lim, mar.shape).reshape(T, -1)[k[ix], cols[ix]]
    keep = np.ones(C, dtype=bool)
    ends = np.flatnonzero((k == 0) | (k == T - 1))
    if len(ends):  # the slope at an end: step 1e-6 of the interval inside
        inside = np.where(k[ends] == 0, x[ends] + 1e-6 * (b[ends] - a[ends]), x[ends] - 1e-6 * (b[ends] - a[ends]))
        Fe = evaluate(ends, inside)
        falls = np.isfinite(Fe[0]) & (Fe[0] < F[0, ends])
        keep[ends[~falls]] = False
        x[ends[falls]] = inside[falls]
        F[:, ends[falls]] = Fe[:, falls]
    idx = np.flatnonzero(keep)
    out = {}
    if len(idx):
        sub = lambda sel, u: evaluate(idx[sel], u)  # noqa: E731 - the candidates still refined
        xb, Fb, _steps = minimize_brackets(sub, a[idx], b[idx], x[idx], F[0, idx], F[1:, idx])
        for j, c in enumerate(idx):
            key = (names[c], int(cols[c]))
            if np.isfinite(Fb[0, j]) and (key not in out or Fb[0, j] < out[key][0]):
                out[key] = (float(Fb[0, j]), float(Fb[1, j]), float(Fb[2, j]), float(xb[j]))
    return out


# ---------------------------------------------------------------------------
# The check
# ---------------------------------------------------------------------------


def _unchecked(cell) -> list:
    L, ct = cell.limits, cell.contact
    out = []
    for i, name in enumerate(cell.names):
        for q in ("stroke", "speed", "accel", "force", "torque", "rms_torque", "motor_speed"):
            arr = getattr(L, QUANTITIES[q][0])
            for k, ax in enumerate("xyz"):
                if not np.isfinite(arr[i, k]).all():
                    out.append({"positioner": name, "axis": ax, "quantity": q, "key": QUANTITIES[q][0]})
        for q in ("hold", "min_press", "no_slip"):
            miss = not ct.present[i] or (q == "min_press" and not np.isfinite(ct.min_press[i])) or (
                q == "no_slip" and not np.isfinite(ct.static_friction[i]))
            if miss:
                key = "contact" if not ct.present[i] else QUANTITIES[q][0]
                out.append({"positioner": name, "axis": "contact", "quantity": q, "key": key})
    return out


def _rms(run, tau):
    t = run.t
    if len(t) < 2:
        return np.abs(tau[0])
    return np.sqrt(np.trapezoid(tau**2, t, axis=0) / (t[-1] - t[0]))


def _collect(run, series, refined, tau):
    """{(pos, axis, quantity): (margin, value, limit, time)} worst over samples and refinement."""
    cell, t = run.cell, run.t
    T, N = len(t), cell.n
    best = {}

    def put(key, cand):  # a refined minimum must beat the sample by more than roundoff (ties keep the sample)
        if np.isfinite(cand[0]) and (key not in best or cand[0] < best[key][0] - 1e-13 * (1 + abs(best[key][0]))):
            best[key] = cand

    for name, (val, lim, mar) in series.items():
        q = "stroke" if name.startswith("stroke") else name
        M = mar.reshape(T, -1)
        V, Lm = val.reshape(T, -1), np.broadcast_to(lim, val.shape).reshape(T, -1)
        for col in range(M.shape[1]):
            m = np.where(np.isfinite(M[:, col]), M[:, col], np.inf)
            if not np.isfinite(m).any():
                continue
            k = int(np.argmin(m))
            axis = "contact" if mar.ndim == 2 else "xyz"[col % 3]
            i = col if mar.ndim == 2 else col // 3
            key = (cell.names[i], axis, q)
            put(key, (float(m[k]), float(V[k, col]), float(Lm[k, col]), float(t[k])))
            if (name, col) in refined:
                put(key, refined[(name, col)])
    Lr = cell.limits.max_rms_torque
    if np.isfinite(Lr).any():
        rms = _rms(run, tau)
        for i in range(N):
            for k in range(3):
                if np.isfinite(Lr[i, k]) and np.isfinite(rms[i, k]):
                    best[(cell.names[i], "xyz"[k], "rms_torque")] = ((Lr[i, k] - rms[i, k]) / Lr[i, k], rms[i, k], Lr[i, k], None)
    return best


def _require_finite(run, F, Fa, tau) -> None:
    """Refuse (exit 2) a run whose checked series hold a NaN or an infinity: such rows would
    otherwise drop out of the margins silently. Samples where the optimal program failed
    (its forces NaN, reported as a qp_status violation) are the only exception."""
    from wingalign.check.verdict import require_finite

    what = f"the check of {run.cell.name!r}"
    require_finite(what, run.t, joint=run.joint, speed=run.velocity, acceleration=run.acceleration)
    rows = np.ones(len(run.t), bool)
    if run.optimal is not None:
        rows = np.isfinite(F).all(axis=(1, 2))
    require_finite(what, run.t[rows], axial_force=Fa[rows], torque=tau[rows], contact_force=F[rows])


def check_run(run, *, refine: bool = True, margin: float = 0.0) -> CheckResult:
    """Check a :class:`~wingalign.core.run.Run` against the limits of ``run.cell``.

    refine: search the peaks between samples on the analytic pipeline (needs the run's
    planned move; keyword only). margin: the margin every limit must keep, a fraction
    (``--margin 10%`` = 0.1): a limit is broken where its margin is below ``margin``
    (minus roundoff, TOL). Returns a :class:`CheckResult`. Raises InputError (a refusal)
    for fewer than :data:`wingalign.check.verdict.MIN_SAMPLES` samples or a non-finite
    value in the checked series.
    """
    from wingalign.check.verdict import require_samples

    cell = run.cell
    require_samples(len(run.t), f"the move of {cell.name!r}")
    F, Fa, tau = _forces_for_check(run)
    _require_finite(run, F, Fa, tau)
    series = evaluate_margins(cell, run.joint, run.velocity, run.acceleration, Fa, tau, F)
    refined = _refine(run, series) if (refine and run.motion is not None and len(run.t) > 1) else {}
    best = _collect(run, series, refined, tau)
    notes = []
    margins, violations = {}, []
    for (pos, axis, q), (m, v, lim, tm) in best.items():
        unit = QUANTITIES[q][1]
        margins.setdefault(pos, {}).setdefault(axis, {})[q] = {"value": v, "limit": lim, "margin_pct": 100.0 * m, "time": tm, "unit": unit}
        if broken(m, margin):
            violations.append({"positioner": pos, "axis": axis, "quantity": q, "limit": lim, "worst": v, "time": tm, "unit": unit, "margin_pct": 100.0 * m})
    violations.sort(key=lambda d: d["margin_pct"])
    infeasible = 0
    saved = []
    sol = run.optimal
    if run.distribution == "optimal" and sol is not None:
        from wingalign.check.optimal import QPStatus

        bad = np.flatnonzero(sol.status != QPStatus.SOLVED)
        infeasible = len(bad)
        if infeasible:
            k = int(bad[0])
            notes.append(f"the optimal program has no admissible forces at {infeasible} of {len(run.t)} samples "
                         f"(first at t = {run.t[k]:.6g} s); there the values are those of the least-violating forces")
            other = [s for s in bad if sol.status[s] != QPStatus.INFEASIBLE]
            for s in other[:1]:
                violations.append({"positioner": "*", "axis": "contact", "quantity": "qp_status", "limit": QPStatus.SOLVED.name,
                                   "worst": QPStatus(int(sol.status[s])).name, "time": float(run.t[s]), "unit": "", "margin_pct": -100.0})
        saved = _redundancy(run, sol, best, margin)
        if saved:
            what = ", ".join(f"{d['positioner']} {d['quantity']}" + ("" if d["axis"] == "contact" else f" ({d['axis']})") for d in saved)
            still = [v for v in violations if v["quantity"] in FORCE_QUANTITIES]
            if not violations:
                notes.append(f"redundancy saved the move: the minimum-norm forces break {what}; the optimal distribution meets every limit")
            elif not still:
                notes.append(f"redundancy saved the cup and force limits ({what} broken by the minimum-norm forces); "
                             "the limits still broken do not depend on the distribution")
            else:
                notes.append(f"the optimal distribution meets {what}, which the minimum-norm forces break")
    unchecked = _unchecked(cell)
    if not best:
        notes.append("the cell sets no limits: nothing was checked")
    tight = None
    if best:
        (pos, axis, q), (m, v, lim, tm) = min(best.items(), key=lambda kv: kv[1][0])
        tight = {"positioner": pos, "axis": axis, "quantity": q, "margin_pct": 100.0 * m, "time": tm}
    feasible = not violations
    return CheckResult(
        feasible=feasible, status=CheckStatus.WITHIN_LIMITS if feasible else CheckStatus.LIMIT_BROKEN, violations=violations,
        margins=margins, unchecked=unchecked, notes=notes, distribution=run.distribution, cell=cell.name,
        duration=float(run.t[-1] - run.t[0]), samples=len(run.t), redundancy_saved=saved, infeasible_samples=infeasible, tightest=tight,
        required_margin=margin,
    )


def _redundancy(run, sol, best_opt, margin=0.0):
    """Force-dependent limits broken by the min-norm forces (at the samples) but met by the run."""
    cell = run.cell
    F0 = sol.min_norm
    h = kinematics.to_joint(cell, np.einsum("tij,tnj->tni", run.motion.R, F0), vector=True)
    Fa = actuators.axis_forces(cell, h, run.velocity, run.acceleration, friction=run.friction)
    tau = actuators.motor_torques(cell, Fa, run.acceleration)
    series = {k: v for k, v in evaluate_margins(cell, run.joint, run.velocity, run.acceleration, Fa, tau, F0).items() if k in FORCE_QUANTITIES}
    best_mn = _collect(run, series, {}, tau)
    out = []
    for key, (m, v, lim, tm) in sorted(best_mn.items(), key=lambda kv: kv[1][0]):
        if key[2] in FORCE_QUANTITIES and broken(m, margin) and key in best_opt and not broken(best_opt[key][0], margin):
            out.append({"positioner": key[0], "axis": key[1], "quantity": key[2], "min_norm_worst": v, "limit": lim, "time": tm,
                        "min_norm_margin_pct": 100.0 * m, "optimal_margin_pct": 100.0 * best_opt[key][0]})
    return out


def check_cell(cell, *, distribution: str = "min-norm", rate: float | None = None, friction: bool = True, refine: bool = True,
               margin: float = 0.0, **optimal_options):
    """Simulate the cell's move with ``distribution`` and check it; returns (CheckResult, Run).

    With "optimal", infeasible samples do not raise: they are reported. margin: see
    :func:`check_run`. Too few samples are refused before the simulation.
    """
    from wingalign.core.simulate import simulate_numpy
    from wingalign.check.verdict import require_samples

    require_samples(int(round(cell.move.duration * (cell.move.rate if rate is None else rate))) + 1, f"the move of {cell.name!r}")

    if distribution == "min-norm":
        run = simulate_numpy(cell, rate, friction=friction)
    elif distribution == "optimal":
        from wingalign.check.optimal import simulate_optimal

        run = simulate_optimal(cell, rate, friction=friction, on_infeasible="nan", **optimal_options)
    else:
        raise ValueError(f"check_cell: distribution must be 'min-norm' or 'optimal', got {distribution!r}")
    return check_run(run, refine=refine, margin=margin), run
