"""What the session does next: stop, move, or measure again; and can the tolerance be shown.

Given the posture estimate (:class:`~wingalign.session.estimate.Estimate`: mean m,
covariance P of delta from the target) and its judgement (the conformity probability of
:func:`wingalign.session.tolerance.deviation`):

1. **done** when the probability p that every target point (and the angle) is within
   tolerance is at least the stop level (``Tolerance.stop``, 0.99), or at least the
   required confidence (``Tolerance.confidence``, 0.95) with no measurement left;
   **measure again "to confirm"** when p is between the two and measurements are left.
   Why two levels: the session looks after every measurement and stops at the first look
   that passes; over many sessions, stopping at the first p >= 0.95 accepts about 1.7 %
   wings that are truly out at 0.06 mm (the posterior probability is right at each look,
   but a session stops where it has just crossed 0.95, so up to 5 % of those stopped so
   are out). Asking 0.99 while measurements are left spends about one more reading when it
   matters and accepts none of them (docs/session.md, "Measure or move");
2. otherwise **move** when both
   - the expected squared deviation of the worst point after the move is smaller than
     now: ``max_k tr(J_k (P + Q) J_k^T) < max_k (|e_k|^2 + tr(J_k P J_k^T))`` (e_k the
     estimated deviation of point k, Q the move's stated uncertainty), and
   - what is left is more than the uncertainty explains: ``m^T P^+ m`` above the
     chi-square 0.95 quantile at rank(P) degrees of freedom (the target is outside the
     95 % region of the estimate: a move corrects something real, not the tracker's
     noise);
   and a move and a measurement after it are left;
3. otherwise **measure again** (while measurements are left): "to confirm" when the
   estimate is inside the tolerance but not yet shown with the confidence, "to average"
   when what is left is within the noise, so that the next move, if any, is planned from
   an averaged posture;
4. otherwise **stop** (not reached), saying what was reached; also when no move is left
   and the estimate is significantly off and outside the tolerance (averaging would not
   bring it in).

:func:`join_step`: the same rule for a session with a join, per zone (docs/join.md).

:func:`floor`: the smallest tolerance the session can show, from the covariance of one
measurement (tracker model, station, points) and the number of measurements that may
average it: the sphere radius whose conformity probability at the required confidence is
reached by an estimate exactly on target with covariance C1 / n (the best case: every
measurement at the final posture; a move's own uncertainty fades as the measurements after
it accumulate).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.metrology.conformity import point_jacobians, propagate, smallest_radius

__all__ = ["Step", "next_step", "floor", "Feasibility", "feasibility", "expected_covariance", "MEASURE_REASONS", "SIGNIFICANCE"]

#: why a measurement is taken (recorded with it)
MEASURE_REASONS = ("first", "after a move", "to confirm", "to average", "after an outlier")
#: the quantile of chi-square above which the estimated offset is more than noise
SIGNIFICANCE = 0.95


@dataclass(frozen=True)
class Step:
    """action: "done", "move", "measure" or "stop". reason: why (a sentence). measure:
    the reason of the next measurement (one of :data:`MEASURE_REASONS`) for "move" ("after
    a move") and "measure"; words: the next step as the operator reads it."""

    action: str
    reason: str
    measure: str | None
    words: str


def _arms(setup, est):
    R, X = est.posture(setup.target)
    return np.asarray(setup.nominal.xyz, dtype=float) @ R.T


def expected_squares(setup, est, dev, move_uncertainty) -> tuple[float, float]:
    """(now, after a move): the expected squared deviation of the worst point, m^2."""
    J = point_jacobians(_arms(setup, est))
    now = np.einsum("ki,ki->k", dev.vectors, dev.vectors) + np.einsum("kii->k", propagate(J, est.covariance))
    Q = move_uncertainty.covariance(-est.mean)
    after = np.einsum("kii->k", propagate(J, est.covariance + Q))
    return float(now.max()), float(after.max())


def significance(est) -> tuple[float, float, int]:
    """(m^T P^+ m, its chi-square quantile at SIGNIFICANCE, rank)."""
    from scipy.stats import chi2

    P = est.covariance
    dof = int(np.linalg.matrix_rank(P, hermitian=True, rtol=1e-12))
    s = float(est.mean @ np.linalg.pinv(P, hermitian=True, rcond=1e-12) @ est.mean)
    return s, float(chi2.ppf(SIGNIFICANCE, max(dof, 1))), dof


def next_step(setup, est, dev, *, measurements: int, moves: int, max_measurements: int, max_moves: int,
              move_uncertainty, needed: int | None = None, inside: bool | None = None) -> Step:
    """The next step (see the module text). measurements, moves: made so far in the
    session; max_measurements, max_moves: the budgets; needed: the measurements expected
    at the final posture (:func:`feasibility`), for the words only; inside: the estimate
    is inside the tolerance (None: every point within the sphere and the angle within its
    limit; a join gives every characteristic within its zone)."""
    tol = setup.tolerance
    left = max_measurements - measurements
    if dev.in_tolerance and (dev.confidence >= tol.stop or left <= 0):
        level = f">= {tol.stop:g}" if dev.confidence >= tol.stop else f">= {tol.confidence:g}, no measurement left"
        return Step("done", f"in tolerance with probability {dev.confidence:.3f} ({level})", None, "done: the wing is in tolerance")
    now, after = expected_squares(setup, est, dev, move_uncertainty)
    s, q, dof = significance(est)
    real = s > q
    if real and after < now and moves < max_moves and left >= 1:
        return Step("move", f"the estimated offset is more than the uncertainty explains (m^T P^-1 m = {s:.1f} > {q:.1f}) and "
                            f"the worst point is expected {np.sqrt(after) * 1e3:.4f} mm off after the move against "
                            f"{np.sqrt(now) * 1e3:.4f} mm now", "after a move",
                    f"move: correct the estimated {dev.max * 1e3:.3f} mm, then measure")
    if inside is None:
        inside = dev.max <= tol.position and (tol.angle is None or dev.angle <= tol.angle)
    if real and not inside and moves >= max_moves:
        return Step("stop", f"not in tolerance after {moves} correcting moves (--max-iterations {max_moves}): the estimate is "
                            f"off by more than the uncertainty explains, largest deviation {dev.max * 1e3:.4f} mm, confidence "
                            f"{dev.confidence:.3f}; measuring again would not bring it in", None, "stop: no correcting move left")
    if left >= 1:
        why = "to confirm" if inside or dev.in_tolerance else "to average"
        n = est.still + 1
        if dev.in_tolerance:
            reason = (f"shown in tolerance with probability {dev.confidence:.3f} (>= {tol.confidence:g}) but not {tol.stop:g}: "
                      "measuring again to confirm")
        elif real and moves >= max_moves:
            reason = f"no correcting move left (--max-iterations {max_moves}): measuring again to average"
        elif inside:
            reason = (f"the estimate is inside the tolerance but shown with probability {dev.confidence:.3f} only "
                      f"(< {tol.confidence:g})")
        else:
            reason = f"what is left is within what the uncertainty explains (m^T P^-1 m = {s:.1f} <= {q:.1f})"
        of = max(n, needed or n)
        return Step("measure", reason, why, f"measure again: {n} of {of} {why} ({left} measurement{'s' if left > 1 else ''} left)")
    return Step("stop", f"not in tolerance with {measurements} measurements (--max-measurements {max_measurements}): "
                        f"largest deviation {dev.max * 1e3:.4f} mm, confidence {dev.confidence:.3f}", None,
                "stop: no measurement left")


def join_step(setup, dev, joined, *, measurements: int, moves: int, max_measurements: int, max_moves: int,
              move_uncertainty) -> Step:
    """The next step of a session with a join (:mod:`wingalign.session.join`): the rule of
    :func:`next_step` (same stop level, budgets, significance and expected-deviation
    tests) applied to the wing's estimate relative to this measurement's target (the
    target's uncertainty from the mating part's estimate included: ``joined.relative``),
    "inside" meaning every key characteristic within its zone, and the judgement ``dev``
    the zones' (in tolerance when every zone reaches the required confidence). Before it:
    stop when no posture of the wing meets every zone (the fit to tolerance's objective
    above 1: neither moving nor measuring again can help)."""
    from dataclasses import replace

    from wingalign.session.join import unreachable_zones

    tol = setup.tolerance
    if not (dev.in_tolerance and (dev.confidence >= tol.stop or measurements >= max_measurements)) and joined.target.objective > 1:
        return Step("stop", unreachable_zones(joined), None, "stop: the zones cannot all be met")
    inside = bool((np.asarray(joined.zones.normalised) <= 1).all())
    return next_step(replace(setup, target=np.asarray(joined.posture, dtype=float)), joined.relative, dev,
                     measurements=measurements, moves=moves, max_measurements=max_measurements, max_moves=max_moves,
                     move_uncertainty=move_uncertainty, inside=inside)


def _point_cov(setup, cov1, n, move_uncertainty):
    C = np.asarray(cov1, dtype=float) / max(int(n), 1)
    if move_uncertainty is not None:
        C = C + move_uncertainty.covariance(np.zeros(6))
    J = point_jacobians(np.asarray(setup.nominal.xyz, dtype=float) @ _target_rotation(setup.target).T)
    return propagate(J, C)


def floor(setup, cov1, n: int, move_uncertainty=None, rtol: float = 0.01) -> float:
    """The smallest position tolerance (m, to ``rtol``) an estimate from ``n`` measurements
    of covariance ``cov1`` (6, 6) each can show at the setup's confidence (estimate exactly
    on target; with ``move_uncertainty``, one move's Q added, the moves being millimetres)."""
    return smallest_radius(_point_cov(setup, cov1, n, move_uncertainty), setup.tolerance.confidence, rtol=rtol)


def _shown(setup, cov1, n, move_uncertainty) -> bool:
    """An estimate exactly on target from n measurements shows the tolerance."""
    from wingalign.metrology.conformity import Sphere, conformity

    Ck = _point_cov(setup, cov1, n, move_uncertainty)
    return conformity(np.zeros((len(Ck), 3)), Ck, Sphere(setup.tolerance.position)).probability >= setup.tolerance.confidence


def _target_rotation(target):
    from wingalign.core.rotations import euler313_to_matrix

    return euler313_to_matrix(np.asarray(target, dtype=float)[3:])


@dataclass(frozen=True)
class Feasibility:
    """ok: the tolerance can be shown within the budget. floor: m, the smallest tolerance
    showable with max_measurements; needed: the fewest measurements whose floor is below
    the tolerance (None if none within the budget); words: the sentence to print."""

    ok: bool
    floor: float
    needed: int | None
    max_measurements: int
    words: str

    def to_dict(self) -> dict:
        return {"ok": self.ok, "floor": self.floor, "needed": self.needed, "max_measurements": self.max_measurements,
                "words": self.words}


def feasibility(setup, cov1, max_measurements: int, move_uncertainty, *, points: int | None = None) -> Feasibility:
    """Can the setup's tolerance be shown with at most ``max_measurements`` measurements of
    covariance ``cov1`` each (see :func:`floor`)? The words say what can be shown and what
    would help, or how many measurements are expected."""
    tol = setup.tolerance.position
    conf = setup.tolerance.confidence
    move_uncertainty = None  # the best case: every measurement at the final posture, no move's error left in it
    fl = floor(setup, cov1, max_measurements, move_uncertainty)
    needed = None  # the floor is to 1 %; whether the tolerance itself is shown, exactly
    if _shown(setup, cov1, max_measurements, move_uncertainty):  # the fewest n that show it: bisection
        lo, needed = 0, max_measurements
        while needed - lo > 1:
            mid = (lo + needed) // 2
            lo, needed = (lo, mid) if _shown(setup, cov1, mid, move_uncertainty) else (mid, needed)
    if needed is None:
        more = floor(setup, cov1, 4 * max_measurements, move_uncertainty)
        k = points if points is not None else len(setup.nominal.names)
        words = (f"a tolerance of {tol * 1e3:g} mm cannot be shown at {conf:g} confidence: with this tracker, its station "
                 f"and these {k} points, {max_measurements} measurements show at best {fl * 1e3:.4f} mm (the estimate "
                 f"exactly on target). What would help: more or more widely spread points, a closer station or a better "
                 f"tracker, or more measurements (--max-measurements {4 * max_measurements} would show {more * 1e3:.4f} mm)")
        return Feasibility(False, fl, None, max_measurements, words)
    words = (f"a tolerance of {tol * 1e3:g} mm can be shown at {conf:g} confidence (at best {fl * 1e3:.4f} mm with "
             f"{max_measurements} measurements); expected: at least {needed} measurement{'s' if needed > 1 else ''} at the "
             f"final posture, one more before each correcting move")
    return Feasibility(True, fl, needed, max_measurements, words)


def expected_covariance(setup, sigma) -> np.ndarray:
    """The (6, 6) covariance one measurement will give, before it is taken: the analytic
    fit covariance (:func:`wingalign.metrology.stats.posture_covariance`) of the nominal
    points at the target posture, each measured with the isotropic 1-sigma ``sigma`` (K,)
    m of the tracker's model (its MPE at the point's range, as 2 sigma)."""
    from wingalign.metrology.stats import posture_covariance

    target = np.asarray(setup.target, dtype=float)
    s = np.asarray(sigma, dtype=float)
    W = np.einsum("k,ij->kij", 1.0 / s**2, np.eye(3))
    return posture_covariance(setup.nominal.xyz, _target_rotation(target), target[:3], W, lock=setup.fit.lock or None)
