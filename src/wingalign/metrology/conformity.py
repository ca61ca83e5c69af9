"""Conformity probability: how likely is it that measured points are within their zones.

JCGM 106:2012 (the role of measurement uncertainty in conformity assessment) states the
decision as a *conformity probability*: given what was measured, the probability that the
measurand lies in its tolerance zone; an item is accepted when that probability is at
least a required value (0.95 by default here). The acceptance zone this implies is the
tolerance zone shrunk by a guard band (ISO 14253-1: the uncertainty eats into the
tolerance for a proof of conformance), computed here from the uncertainty, not fixed.

The measurand. A posture estimate with mean (R, X) and a Gaussian perturbation
``delta = [x, a] ~ N(0, C)`` (``C`` (6, 6), :data:`wingalign.metrology.stats.COVARIANCE_ORDER`:
the posture (exp([a]x) R, X + x), {F}) moves the point p_k of the wing frame by, to first
order, ``J_k delta`` with ``J_k = [I, -[R p_k]x]`` (:func:`point_jacobians`). The deviation
of point k from its target is then Gaussian, ``e_k + J_k delta``, mean e_k (3,) and
covariance ``C_k = J_k C J_k^T`` (:func:`propagate`); the rotational part of C enters
through ``-[R p_k]x`` (a point far from the posture origin is moved most by it).

Zones, each point its own:

- :class:`Sphere` (radius r_k): ``|e_k + n| <= r_k`` with n ~ N(0, C_k). ``|e_k + n|^2`` is
  a weighted sum of non-central chi-square variables (C_k = V diag(l) V^T, b = V^T e_k:
  sum_j l_j (z_j + b_j / sqrt(l_j))^2), whose distribution function is computed by Imhof's
  (1961) inversion formula, by quadrature (:func:`sphere_probability`);
- :class:`Box` (axes A_k (3, 3) rows unit vectors, half widths h_k (3,)): ``|A_k (e_k + n)|_i
  <= h_k,i`` for each axis, the trivariate normal rectangle probability (scipy's Genz
  integration; :func:`box_probability`).

Every point in its zone. The points' deviations are correlated (all are the same six
numbers delta), so the joint probability is not the product. The decision uses the
Bonferroni lower bound ``P(all) >= 1 - sum_k (1 - p_k)`` (:func:`all_within`): it never
overstates the joint probability (a conservative decision: never a false "in tolerance"
from the combination), and for a tolerance that is nearly met only the worst point or two
contribute, where the bound is close to the truth. ``tests/test_conformity.py`` checks
each point's probability against the non-central chi-square (isotropic case) and against
Monte Carlo of the full (non-linear) posture, the bound against a Monte Carlo of the joint
event.

Arrays batch-first: K points lead. SI units (m, rad).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import skew

#: a direction of a point's covariance with less than this fraction of the largest
#: variance is counted by its second moment (see :func:`sphere_probability`)
FLAT = 1e-4

__all__ = ["Sphere", "Box", "Conformity", "point_jacobians", "propagate", "sphere_probability", "box_probability",
           "zone_probabilities", "all_within", "conformity", "smallest_radius"]


@dataclass(frozen=True)
class Sphere:
    """A ball zone about each point's target: radius (m), a float or (K,)."""

    radius: object


@dataclass(frozen=True)
class Box:
    """A box zone about each point's target. axes: (K, 3, 3) or (3, 3), rows unit vectors
    in {F}; half: (K, 3) or (3,) half widths along them, m."""

    axes: object
    half: object


@dataclass(frozen=True)
class Conformity:
    """points: (K,) probability of each point in its zone. probability: the Bonferroni
    lower bound of all of them together (:func:`all_within`). worst: index of the least
    probable point."""

    points: np.ndarray
    probability: float
    worst: int


def point_jacobians(arms) -> np.ndarray:
    """J_k = [I, -[r_k]x] (K, 3, 6): the first-order change of each point for a posture
    perturbation delta (COVARIANCE_ORDER). arms: (K, 3) m, r_k = R p_k (the point less the
    posture origin X, in {F})."""
    r = np.atleast_2d(np.asarray(arms, dtype=float))
    return np.concatenate([np.broadcast_to(np.eye(3), (len(r), 3, 3)), -skew(r)], axis=-1)


def propagate(J, C) -> np.ndarray:
    """C_k = J_k C J_k^T: J (K, 3, 6), C (6, 6) -> (K, 3, 3), symmetrised."""
    Ck = np.asarray(J) @ np.asarray(C, dtype=float) @ np.swapaxes(J, -1, -2)
    return 0.5 * (Ck + np.swapaxes(Ck, -1, -2))


def _imhof_cdf(lam, nc, x) -> float:
    """P(sum_j lam_j chi'^2_1(nc_j) <= x) for lam > 0 (J,), nc (J,) non-centralities.

    Imhof's (1961) inversion integral P(Q <= x) = 1/2 - (1/pi) int_0^inf sin(theta(u)) /
    (u rho(u)) du, by the midpoint rule as Davies (1980) does it: a step h = 2 pi / L puts
    the rule's aliasing error below P(Q > L - x) (L: the mean of Q plus 12 standard
    deviations plus x), and the sum stops where the envelope 1 / (u rho(u)) has fallen
    below 1e-8 (its tail below about 1e-8)."""
    s = lam.max()
    lam, x = lam / s, x / s  # scale-free
    mu = float(np.sum(lam * (1.0 + nc)))
    sd = float(np.sqrt(np.sum(2.0 * lam**2 * (1.0 + 2.0 * nc))))
    h = 2.0 * np.pi / (x + mu + 12.0 * sd + 12.0)

    def envelope(u):
        lu2 = (lam * u) ** 2
        return 0.25 * np.sum(np.log1p(lu2)) + 0.5 * np.sum(nc * lu2 / (1.0 + lu2)) + np.log(u)

    U = 1.0
    while envelope(U) < np.log(1e8) and U < 1e7:
        U *= 1.5
    n = int(min(np.ceil(U / h), 2_000_000))
    u = (np.arange(n) + 0.5) * h
    lu = lam[:, None] * u
    lu2 = lu * lu
    theta = 0.5 * np.sum(np.arctan(lu) + nc[:, None] * lu / (1.0 + lu2), axis=0) - 0.5 * x * u
    logrho = 0.25 * np.sum(np.log1p(lu2), axis=0) + 0.5 * np.sum(nc[:, None] * lu2 / (1.0 + lu2), axis=0)
    total = h * np.sum(np.sin(theta) * np.exp(-logrho) / u)
    return float(np.clip(0.5 - total / np.pi, 0.0, 1.0))


def sphere_probability(mean, cov, radius) -> np.ndarray:
    """P(|mean_k + n_k| <= radius_k), n_k ~ N(0, cov_k), for each point (see the module text).

    mean: (K, 3) m; cov: (K, 3, 3) m^2; radius: float or (K,) m. Returns (K,). Directions
    whose variance is below :data:`FLAT` of the largest (locked degrees of freedom, a point
    near the rotation's axis) count by their mean square plus their variance (their
    second moment): exact at zero variance, and otherwise off by far less than the
    probability's own uncertainty, while the quadrature stays short.
    """
    mean = np.atleast_2d(np.asarray(mean, dtype=float))
    cov = np.asarray(cov, dtype=float).reshape(-1, 3, 3)
    r = np.broadcast_to(np.asarray(radius, dtype=float), (len(mean),))
    out = np.empty(len(mean))
    for k in range(len(mean)):
        w, V = np.linalg.eigh(cov[k])
        b = V.T @ mean[k]
        live = w > FLAT * max(w.max(), 1e-300) if w.max() > 0 else np.zeros(3, bool)
        x = r[k] ** 2 - float(np.sum(b[~live] ** 2 + np.clip(w[~live], 0.0, None)))
        far = 13.0 * np.sqrt(w.max()) if live.any() else 0.0  # P(|n| > 13 sigma_max) < 1e-35
        bl = float(np.sqrt(np.sum(b[live] ** 2)))
        if x <= 0 or (live.any() and np.sqrt(x) < bl - far):
            out[k] = 0.0
        elif not live.any() or np.sqrt(x) > bl + far:
            out[k] = 1.0
        else:
            out[k] = _imhof_cdf(w[live], b[live] ** 2 / w[live], x)
    return out


def box_probability(mean, cov, axes, half) -> np.ndarray:
    """P(|A_k (mean_k + n_k)| <= half_k on each axis), n_k ~ N(0, cov_k), for each point.

    mean: (K, 3) m; cov: (K, 3, 3); axes: (K, 3, 3) or (3, 3) rows unit vectors; half:
    (K, 3) or (3,) m. Returns (K,) (scipy.stats.multivariate_normal rectangle probability;
    a degenerate direction counts at its mean)."""
    from scipy.stats import multivariate_normal

    mean = np.atleast_2d(np.asarray(mean, dtype=float))
    K = len(mean)
    A = np.broadcast_to(np.asarray(axes, dtype=float), (K, 3, 3))
    h = np.broadcast_to(np.asarray(half, dtype=float), (K, 3))
    cov = np.asarray(cov, dtype=float).reshape(-1, 3, 3)
    out = np.empty(K)
    for k in range(K):
        m = A[k] @ mean[k]
        S = A[k] @ cov[k] @ A[k].T
        sd = np.sqrt(np.clip(np.diag(S), 0.0, None))
        live = sd > 1e-9 * max(sd.max(), 1e-300) if sd.max() > 0 else np.zeros(3, bool)
        if np.any(np.abs(m[~live]) > h[k][~live]):
            out[k] = 0.0
            continue
        if not live.any():
            out[k] = 1.0
            continue
        Sl = S[np.ix_(live, live)]
        mvn = multivariate_normal(mean=m[live], cov=Sl, allow_singular=True, seed=0)  # Genz: randomised, seeded
        out[k] = float(np.clip(mvn.cdf(h[k][live], lower_limit=-h[k][live]), 0.0, 1.0))
    return out


def zone_probabilities(mean, cov, zone) -> np.ndarray:
    """(K,) probability of each point in its zone (a :class:`Sphere` or :class:`Box`)."""
    if isinstance(zone, Sphere):
        return sphere_probability(mean, cov, zone.radius)
    if isinstance(zone, Box):
        return box_probability(mean, cov, zone.axes, zone.half)
    raise TypeError(f"zone {zone!r}: a Sphere or a Box")


def all_within(p) -> float:
    """Bonferroni lower bound of P(every event) from the events' probabilities p (K,)."""
    p = np.asarray(p, dtype=float)
    return float(max(0.0, 1.0 - np.sum(1.0 - p)))


def conformity(mean, cov, zone, *, extra=()) -> Conformity:
    """The probability that every point is in its zone (see the module text).

    mean: (K, 3) m, the estimated deviations; cov: (K, 3, 3) their covariances (from
    :func:`propagate`); zone: :class:`Sphere` or :class:`Box`. extra: further
    probabilities (e.g. the orientation within an angle tolerance) joined into the bound.
    """
    p = zone_probabilities(mean, cov, zone)
    allp = np.concatenate([p, np.asarray(list(extra), dtype=float)])
    return Conformity(points=p, probability=all_within(allp), worst=int(np.argmin(p)) if len(p) else -1)


def smallest_radius(cov, confidence: float, *, mean=None, extra=(), rtol: float = 1e-3) -> float:
    """The smallest sphere radius r (m) with conformity(mean, cov, Sphere(r)) >= confidence.

    cov: (K, 3, 3); mean: (K, 3) (default zero: each point estimated exactly on target).
    The tolerance floor of a measurement: asked for less, no estimate this uncertain can
    show conformity. Bisection to ``rtol`` of r."""
    cov = np.asarray(cov, dtype=float).reshape(-1, 3, 3)
    mean = np.zeros((len(cov), 3)) if mean is None else np.asarray(mean, dtype=float)
    sd = float(np.sqrt(np.max(np.einsum("kii->k", cov))))
    base = float(np.max(np.linalg.norm(mean, axis=-1))) if len(mean) else 0.0
    if sd == 0.0:
        return base

    def ok(r):
        return conformity(mean, cov, Sphere(r), extra=extra).probability >= confidence

    lo, hi = base, base + sd
    while not ok(hi):
        lo, hi = hi, hi * 2.0
        if hi > base + 1e3 * sd:
            return float("inf")
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi
