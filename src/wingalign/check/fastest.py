"""The shortest duration for which the cell's quintic move meets every limit.

The path does not depend on the duration T; only its time law does. With s = t / T,
every joint coordinate is a function of s, so at a given s

    speed, motor speed  ~ 1/T,     acceleration ~ 1/T^2,

and with u = 1/T^2 the required wrench is P(s) = P_static(s) + P_dyn(s) u (gravity plus
inertia), so with the minimum-norm forces every axial force, torque and contact force is
affine in u: x(s, u) = A(s) + B(s) u (the Coulomb signs depend on the direction of
motion only, not on T). Each limit then gives its own largest u analytically:

    |A + B u| <= L            ->  u <= (L - sign(B) A) / |B|
    f_n(u) >= bound           ->  u <= (A - bound) / -B  where B < 0
    |a + b u| <= c + d u      ->  the first positive root of |a + b u|^2 - (c + d u)^2
    rms^2 = int (A + B u)^2 ds <= L^2   ->  the positive root of a quadratic

(A and B from the pipeline at two durations on the same grid of s), and the stroke does
not depend on T at all. The per-limit durations T_q = 1 / sqrt(u_q) (T_ref v/L and
T_ref sqrt(a/L) for speed and acceleration) are reported; the largest is the estimate.

Every constraint is convex in u, so the set of admissible u is an interval [0, u*] (if
the move is admissible at standstill, u = 0): the tightest margin is monotone in T. The
estimate is then polished by Brent's bracketed root find on the tightest margin of the
full check (with its refinement between samples), which also covers what the affine
model does not: the optimal distribution (its admissible set in (F, u) is convex too)
and rod friction. The result is rounded up to the microsecond and verified at the cell's
own sample rate, so ``wingalign simulate --duration T`` with it meets every limit.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from wingalign.check import limits as checks
from wingalign.io.jsonplain import to_plain

__all__ = ["FastestResult", "fastest_duration", "per_limit_durations"]


@dataclass
class FastestResult:
    """Outcome of :func:`fastest_duration`.

    status: "FOUND", "NO_DURATION" (a limit breaks even at standstill: ``broken_at_rest``)
    or "UNBOUNDED" (no checked limit depends on the duration). duration: s, rounded up to
    1 us, meets every limit at the cell's rate. exact: the root of the tightest margin, s.
    tightest: the binding limit at ``duration``. per_limit: [{"positioner", "axis",
    "quantity", "duration_s"}] the duration each limit alone allows (from the samples).
    """

    status: str
    duration: float | None
    exact: float | None
    tightest: dict | None
    per_limit: list = field(default_factory=list)
    broken_at_rest: list = field(default_factory=list)
    evaluations: int = 0
    distribution: str = "min-norm"
    required_margin: float = 0.0

    def to_dict(self) -> dict:
        return to_plain(self.__dict__)


def _first_positive_root(a, b, c):
    """Smallest u > 0 with a u^2 + b u + c = 0 (elementwise; inf where none)."""
    a, b, c = np.broadcast_arrays(*(np.asarray(x, float) for x in (a, b, c)))
    out = np.full(a.shape, np.inf)
    lin = np.abs(a) <= 1e-14 * (np.abs(b) + np.abs(c) + 1e-300)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = -c / b
        out = np.where(lin & (r > 0) & np.isfinite(r), r, out)
        disc = b * b - 4 * a * c
        sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
        r1, r2 = (-b - sq) / (2 * a), (-b + sq) / (2 * a)
        for r in (r1, r2):
            ok = ~lin & np.isfinite(r) & (r > 0)
            out = np.where(ok, np.minimum(out, r), out)
    return out


def _umax_abs(A, B, L):
    with np.errstate(divide="ignore", invalid="ignore"):
        u = np.where(B > 0, (L - A) / B, np.where(B < 0, (L + A) / -B, np.inf))
    return np.where(np.abs(A) > L, -np.inf, u)


def per_limit_durations(cell, res_ref=None, *, friction: bool = True, margin: float = 0.0) -> list:
    """The duration each limit alone allows, from the minimum-norm pipeline at the samples.

    res_ref: a :class:`~wingalign.check.limits.CheckResult` of the cell's move (refined peaks for
    speed, acceleration and motor speed; computed if None). Returns a list of dicts
    {"positioner", "axis", "quantity", "duration_s"} (0: the limit does not bound the
    duration; inf: it breaks at any duration), largest first. margin: the fraction every
    limit must keep (upper limits L are met as L (1 - margin), cup bounds raised by margin
    times their scale; the no-slip estimate ignores it: the root find is exact).
    """
    from wingalign.core.simulate import simulate_numpy

    T0, n = cell.move.duration, cell.move.samples - 1
    if res_ref is None:
        res_ref = checks.check_cell(cell, friction=friction)[0]
    out = []
    for pos, axes in res_ref.margins.items():
        for axis, qs in axes.items():
            for q, e in qs.items():
                if q in ("speed", "motor_speed") and e["value"] > 0:
                    out.append((pos, axis, q, T0 * e["value"] / (e["limit"] * (1 - margin))))
                elif q == "accel" and e["value"] > 0:
                    out.append((pos, axis, q, T0 * math.sqrt(e["value"] / (e["limit"] * (1 - margin)))))
    # force-dependent limits: x = A + B u at every sample, from two durations on one grid of s
    r0 = simulate_numpy(cell.with_move(rate=n / T0), friction=friction)
    r1 = simulate_numpy(cell.with_move(duration=2 * T0, rate=n / (2 * T0)), friction=friction)
    u0, u1 = 1 / T0**2, 1 / (2 * T0) ** 2

    def split(x0, x1):
        B = (x0 - x1) / (u0 - u1)
        return x0 - B * u0, B

    L, ct, names = cell.limits, cell.contact, cell.names
    umax = {}
    for q, attr, lim in (("force", "force", L.max_force * (1 - margin)), ("torque", "torque", L.max_torque * (1 - margin))):
        if np.isfinite(lim).any():
            A, B = split(getattr(r0, attr), getattr(r1, attr))
            umax[q] = _umax_abs(A, B, lim).min(axis=0)  # (N, 3)
    if np.isfinite(L.max_rms_torque).any():
        A, B = split(r0.torque, r1.torque)
        w = np.gradient(np.linspace(0, 1, n + 1)) if n > 0 else np.ones(1)  # trapezoid weights in s
        w[0] = w[-1] = 0.5 / n if n > 0 else 1.0
        a, b, c = (np.einsum("t,tnk->nk", w, X) for X in (B * B, 2 * A * B, A * A))
        Lr2 = (L.max_rms_torque * (1 - margin)) ** 2
        u = _first_positive_root(a, b, c - Lr2)
        umax["rms_torque"] = np.where(c > Lr2, -np.inf, u)
    if ct.present.any():
        nrm = ct.normal
        F0, F1 = r0.contact_force_wing, r1.contact_force_wing
        fn0, fn1 = np.einsum("tnj,nj->tn", F0, nrm), np.einsum("tnj,nj->tn", F1, nrm)
        An, Bn = split(fn0, fn1)
        floor = checks.CONTACT_FLOOR * cell.mass * (cell.gravity if cell.gravity > 0 else 9.81) / cell.n
        hb = -ct.vacuum_hold / ct.safety_factor
        for q, bound in (("hold", hb + margin * np.maximum(-hb, floor)), ("min_press", ct.min_press + margin * np.maximum(ct.min_press, floor))):
            with np.errstate(divide="ignore", invalid="ignore"):
                u = np.where(Bn < 0, (An - bound) / -Bn, np.inf)
            u = np.where(An < bound, -np.inf, u)
            umax[q] = np.where(np.isfinite(bound), u.min(axis=0), np.nan)
        if np.isfinite(ct.static_friction).any():
            mup = ct.static_friction / ct.safety_factor
            At, Bt = split(F0 - fn0[..., None] * nrm, F1 - fn1[..., None] * nrm)
            c0, d0 = mup * (An + ct.vacuum_hold), mup * Bn
            qa = (Bt * Bt).sum(-1) - d0 * d0
            qb = 2 * ((At * Bt).sum(-1) - c0 * d0)
            qc = (At * At).sum(-1) - c0 * c0
            u = _first_positive_root(qa, qb, qc)
            with np.errstate(divide="ignore", invalid="ignore"):
                u = np.minimum(u, np.where(d0 < 0, c0 / -d0, np.inf))
            u = np.where(qc > 0, -np.inf, u)
            umax["no_slip"] = np.where(np.isfinite(mup), u.min(axis=0), np.nan)
    for q, u in umax.items():
        for i in range(cell.n):
            cols = [("contact", u[i])] if u.ndim == 1 else [("xyz"[k], u[i, k]) for k in range(3)]
            for axis, uq in cols:
                if np.isnan(uq):
                    continue
                T = math.inf if uq < 0 else (0.0 if uq == math.inf else 1 / math.sqrt(uq))
                out.append((names[i], axis, q, T))
    out.sort(key=lambda r: -r[3])
    return [{"positioner": p, "axis": a, "quantity": q, "duration_s": T} for p, a, q, T in out]


def fastest_duration(cell, *, distribution: str = "min-norm", friction: bool = True, rtol: float = 1e-10, margin: float = 0.0,
                     progress=None, **optimal_options) -> FastestResult:
    """Shortest duration of the cell's move that meets every limit with ``margin`` to spare
    (a fraction; see :func:`wingalign.check.limits.check_run`, and the module docstring).

    The search keeps the cell's number of samples; the answer is verified at its rate.
    progress: optional callable(evaluations: int, what: str) told of each check run.
    """
    T0, n = cell.move.duration, max(cell.move.samples - 1, 1)
    required = margin
    count = [0]

    def check_at(T, rate=None):
        count[0] += 1
        if progress is not None:
            progress(count[0], f"checking T = {T:.6g} s")
        c = cell.with_move(duration=float(T), rate=float(n / T if rate is None else rate))
        return checks.check_cell(c, distribution=distribution, friction=friction, margin=required, **optimal_options)[0]

    def slack(T):  # the tightest margin minus the required one: >= 0 admissible
        res = check_at(T)
        return -math.inf if res.tightest is None else res.tightest["margin_pct"] / 100.0 - required

    rest = check_at(T0 * 1e6)
    if rest.tightest is None:
        return FastestResult("UNBOUNDED", None, None, None, evaluations=count[0], distribution=distribution, required_margin=required)
    if not rest.feasible:
        return FastestResult("NO_DURATION", None, None, rest.tightest, broken_at_rest=rest.violations, evaluations=count[0], distribution=distribution, required_margin=required)
    ref = check_at(T0)
    per = per_limit_durations(cell, ref, friction=friction, margin=required)
    if distribution != "min-norm":  # the force-dependent estimates are the minimum-norm forces'
        per = [d for d in per if d["quantity"] not in checks.FORCE_QUANTITIES]
    est = max([d["duration_s"] for d in per if math.isfinite(d["duration_s"])], default=0.0)
    T_hi = est * (1 + 1e-9) if est > 0 else T0
    m_hi = slack(T_hi)
    while m_hi < 0:
        T_hi *= 2.0
        m_hi = slack(T_hi)
        if T_hi > T0 * 1e6:  # cannot happen when standstill is admissible; guard anyway
            return FastestResult("NO_DURATION", None, None, rest.tightest, broken_at_rest=rest.violations, evaluations=count[0], distribution=distribution, required_margin=required)
    T_lo = T_hi * (1 - 1e-3)  # the estimate is close: bracket tightly, widen while still admissible
    m_lo = slack(T_lo)
    while m_lo >= 0:
        T_lo /= 2.0
        if T_lo < T0 * 1e-9:
            return FastestResult("UNBOUNDED", None, None, None, per_limit=per, evaluations=count[0], distribution=distribution, required_margin=required)
        m_lo = slack(T_lo)
    if m_hi == 0:
        root = T_hi
    else:
        root = brentq(slack, T_lo, T_hi, xtol=rtol * T_hi, rtol=4 * np.finfo(float).eps, maxiter=100)
    # the smallest duration, on a 1 us grid, that meets every limit at the cell's own rate
    step = 1e-6
    T = math.ceil(root / step) * step
    res = check_at(T, rate=cell.move.rate)
    for _ in range(60):
        if res.feasible:
            break
        T = math.ceil(T * (1 + max(1e-9, required - res.tightest["margin_pct"] / 100.0)) / step) * step + step
        res = check_at(T, rate=cell.move.rate)
    return FastestResult("FOUND", T, root, res.tightest, per_limit=per, evaluations=count[0], distribution=distribution, required_margin=required)
