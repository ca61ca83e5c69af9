"""Key characteristics of a join: their deviations in the mating part's frame, and the
probability that each lies in its box zone.

A key characteristic k pairs a wing point p_k ({M}) with a mating-part point m_k ({J}),
a nominal offset o_k ({J}) and half-widths t_k ({J}'s x, y, z). With the wing at (R_W,
X_W) and the mating part at (R_J, X_J), both in {F}, its deviation is, in {J}::

    d_k = R_J^T ((R_W p_k + X_W) - (R_J m_k + X_J)) - o_k,

and it is in its zone when |d_k,i| <= t_k,i for i = x, y, z. Its normalised deviation is
max_i |d_k,i| / t_k,i (<= 1 in the zone).

Uncertainty. Both postures are fitted (each with a (6, 6) covariance in the order and
frame of :data:`wingalign.metrology.fit.COVARIANCE_ORDER`: the posture (exp([a]x) R, X +
x)); the fits are of independent readings, so delta = [delta_W, delta_J] (12,) has the
block-diagonal covariance. To first order

    dd_k = R_J^T [ I, -[R_W p_k]x, -I, [w_k - X_J]x ] delta,    w_k = R_W p_k + X_W,

(:func:`deviation_jacobian`; checked against finite differences in the tests), so d_k is
Gaussian with mean the fitted d_k and covariance J_k C J_k^T. The confidence of a
characteristic is the probability of its box zone under that Gaussian
(:func:`zone_confidence`, through the one home of a box zone's probability,
:func:`wingalign.metrology.conformity.box_probability`; checked against Monte Carlo of
the non-linear deviation in the tests). A join is in
tolerance when every characteristic's confidence reaches the required one (per zone).

Arrays: K characteristics lead; SI (m, rad).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import skew

__all__ = ["characteristic_deviation", "deviation_jacobian", "deviation_covariance", "zone_confidence", "normalised",
           "Zones", "judge_zones"]


def characteristic_deviation(R_W, X_W, R_J, X_J, P, Mp, offset) -> np.ndarray:
    """d_k (K, 3) m in {J} (see the module text). R_W, R_J: (..., 3, 3); X_W, X_J: (..., 3)
    m in {F}; P: (K, 3) wing points in {M}; Mp: (K, 3) mating points in {J}; offset: (K, 3)
    m in {J}. A batch of postures (S, 3, 3) gives (S, K, 3)."""
    R_W, R_J = np.asarray(R_W, dtype=float), np.asarray(R_J, dtype=float)
    X_W, X_J = np.asarray(X_W, dtype=float), np.asarray(X_J, dtype=float)
    w = np.asarray(P, dtype=float) @ np.swapaxes(R_W, -1, -2) + X_W[..., None, :]
    g = np.asarray(Mp, dtype=float) @ np.swapaxes(R_J, -1, -2) + X_J[..., None, :]
    return (w - g) @ R_J - np.asarray(offset, dtype=float)


def deviation_jacobian(R_W, X_W, R_J, X_J, P) -> np.ndarray:
    """(K, 3, 12): d(d_k)/d[delta_W, delta_J] (COVARIANCE_ORDER each; see the module text)."""
    R_W, R_J = np.asarray(R_W, dtype=float), np.asarray(R_J, dtype=float)
    rp = np.asarray(P, dtype=float) @ R_W.T                      # R_W p_k, (K, 3)
    w = rp + np.asarray(X_W, dtype=float)
    K = len(rp)
    eye = np.broadcast_to(np.eye(3), (K, 3, 3))
    A = np.concatenate([eye, -skew(rp), -eye, skew(w - np.asarray(X_J, dtype=float))], axis=-1)  # (K, 3, 12) in {F}
    return R_J.T @ A


def deviation_covariance(R_W, X_W, R_J, X_J, P, cov_W, cov_J) -> np.ndarray:
    """(K, 3, 3) m^2: covariance of d_k in {J} from the wing's and the mating part's fit
    covariances (6, 6) each, taken independent."""
    C = np.zeros((12, 12))
    C[:6, :6], C[6:, 6:] = np.asarray(cov_W, dtype=float), np.asarray(cov_J, dtype=float)
    C = 0.5 * (C + C.T)
    Jk = deviation_jacobian(R_W, X_W, R_J, X_J, P)
    return Jk @ C @ np.swapaxes(Jk, -1, -2)


def zone_confidence(mean, cov, half_width) -> np.ndarray:
    """The probability that each characteristic's true deviation lies in its box zone.

    mean: (K, 3) m, the estimated deviations d_k in {J}; cov: (K, 3, 3) m^2 their
    covariance; half_width: (K, 3) m, the zone's half-widths along {J}'s axes. Returns
    (K,) probabilities in [0, 1]: P(|d_k,i| <= t_k,i, i = x, y, z) for d_k ~ N(mean_k,
    cov_k). The one home of a box zone's probability is
    :func:`wingalign.metrology.conformity.box_probability` (Genz's algorithm of scipy's
    multivariate normal, seeded; a direction with no uncertainty counts at its mean): the
    zones here are boxes along {J}'s own axes.
    """
    from wingalign.metrology.conformity import box_probability

    return box_probability(mean, cov, np.eye(3), half_width)


def normalised(d, half_width) -> np.ndarray:
    """(K,) max_i |d_k,i| / t_k,i: the largest fraction of its zone a characteristic uses."""
    return np.max(np.abs(np.asarray(d, dtype=float)) / np.asarray(half_width, dtype=float), axis=-1)


@dataclass(frozen=True)
class Zones:
    """The key characteristics judged. names: K; deviation: (K, 3) m in {J}; zone: (K,
    3) m half-widths; sigma: (K, 3) m 1-sigma of each deviation component; normalised:
    (K,); in_zone: (K,) bool (the estimate inside its zone); confidence: (K,) the zone's
    probability; required: the confidence required; in_tolerance: every confidence >=
    required."""

    names: tuple
    deviation: np.ndarray
    zone: np.ndarray
    sigma: np.ndarray
    normalised: np.ndarray
    in_zone: np.ndarray
    confidence: np.ndarray
    required: float
    in_tolerance: bool

    def to_list(self) -> list:
        """[{"name", "deviation" (m, {J}), "zone" (m), "sigma" (m), "normalised", "in_zone", "confidence"}]."""
        return [{"name": n, "deviation": [float(v) for v in d], "zone": [float(v) for v in z], "sigma": [float(v) for v in s],
                 "normalised": float(q), "in_zone": bool(i), "confidence": float(c)}
                for n, d, z, s, q, i, c in zip(self.names, self.deviation, self.zone, self.sigma, self.normalised, self.in_zone,
                                               self.confidence)]


def judge_zones(names, R_W, X_W, cov_W, R_J, X_J, cov_J, P, Mp, offset, half_width, required: float) -> Zones:
    """The :class:`Zones` of the wing at (R_W, X_W) against the mating part at (R_J, X_J),
    both fitted with their covariances (6, 6). P, Mp, offset, half_width: (K, 3) as
    :func:`characteristic_deviation`; required: the confidence each zone needs."""
    d = characteristic_deviation(R_W, X_W, R_J, X_J, P, Mp, offset)
    C = deviation_covariance(R_W, X_W, R_J, X_J, P, cov_W, cov_J)
    t = np.asarray(half_width, dtype=float)
    conf = zone_confidence(d, C, t)
    return Zones(names=tuple(names), deviation=d, zone=t, sigma=np.sqrt(np.clip(np.einsum("kii->ki", C), 0, None)),
                 normalised=normalised(d, t), in_zone=np.all(np.abs(d) <= t, axis=-1), confidence=conf,
                 required=float(required), in_tolerance=bool((conf >= required).all()))
