"""Is the wing in tolerance? The deviation of the target points, with a confidence.

A target point is a nominal point p_k of the wing (in {M}). Its deviation is where the
fitted posture puts it minus where the target posture puts it, both in {F}:

    e_k = (R_fit p_k + X_fit) - (R_t p_k + X_t),     d_k = |e_k|,

not the raw tracker reading (which carries the tracker's noise; the fit's residuals are
recorded beside it). The angle deviation is the rotation angle of R_fit R_t^T.

Confidence. The fitted posture is uncertain: to first order the true posture is the fit
perturbed by delta = [x, a] ~ N(0, Sigma) (the fit's, or the session's estimate's,
(6, 6) covariance, in the order and frame of
:data:`wingalign.metrology.fit.COVARIANCE_ORDER`: the posture (exp([a]x) R, X + x)),
rotations included: a point p_k moves by J_k delta, J_k = [I, -[R p_k]x]. The confidence
is the conformity probability (JCGM 106:2012) that every target point is within the
position tolerance (and the orientation within the angle tolerance, when one is given),
computed by :func:`wingalign.metrology.conformity.conformity` (each point's probability
exactly, by Imhof's formula; all of them together by the Bonferroni lower bound, which
never overstates it). The wing is in tolerance when that probability is at least the
required confidence (default 0.95): a point estimate inside the tolerance whose
uncertainty reaches outside is not enough (the guard band of ISO 14253-1, here sized by
the uncertainty of this estimate).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import euler313_to_matrix, matrix_to_rotvec

__all__ = ["Tolerance", "Deviation", "deviation"]


@dataclass(frozen=True)
class Tolerance:
    """position: m, on every target point; angle: rad on the wing's orientation, or None;
    confidence: the probability required for the verdict "in tolerance"; stop: the
    probability at which a session that still has measurements left stops at once
    (between ``confidence`` and ``stop`` it measures again to confirm: see
    :mod:`wingalign.session.decide`)."""

    position: float
    angle: float | None = None
    confidence: float = 0.95
    stop: float = 0.99

    def to_dict(self) -> dict:
        return {"position": self.position, "angle": self.angle, "confidence": self.confidence, "stop": self.stop}


@dataclass(frozen=True)
class Deviation:
    """The deviation of a fitted posture from the target.

    names: K target points. vectors: (K, 3) e_k in {F}, m. distance: (K,) d_k, m.
    max: max d_k, m. angle: rad. sigma: (K,) 1-sigma of d_k along e_k from the fit's
    covariance (m; the radial sigma where e_k = 0). confidence: probability in [0, 1].
    in_tolerance: confidence >= tolerance.confidence.
    """

    names: tuple
    vectors: np.ndarray
    distance: np.ndarray
    max: float
    angle: float
    sigma: np.ndarray
    confidence: float
    in_tolerance: bool

    def to_dict(self) -> dict:
        return {"points": {n: float(d) for n, d in zip(self.names, self.distance)},
                "vectors": {n: v.tolist() for n, v in zip(self.names, self.vectors)},
                "sigma": {n: float(s) for n, s in zip(self.names, self.sigma)},
                "max": self.max, "angle": self.angle, "confidence": self.confidence, "in_tolerance": self.in_tolerance}


def _apply(R, X, P):
    return P @ np.swapaxes(R, -1, -2) + X[..., None, :]


def deviation(names, P, R_fit, X_fit, covariance, target, tol: Tolerance) -> Deviation:
    """The deviation of the fitted posture (R_fit, X_fit) from ``target`` at the points P.

    names: K names. P: (K, 3) nominal points in {M}, m. R_fit: (3, 3). X_fit: (3,) m.
    covariance: (6, 6) of the fit (COVARIANCE_ORDER, {F}). target: (6,) posture (m, rad,
    Euler 313). tol: :class:`Tolerance`. Returns a :class:`Deviation`.
    """
    from wingalign.metrology.conformity import Sphere, conformity, point_jacobians, propagate, sphere_probability

    P = np.asarray(P, dtype=float)
    target = np.asarray(target, dtype=float)
    R_t, X_t = euler313_to_matrix(target[3:]), target[:3]
    e = _apply(R_fit, X_fit, P) - _apply(R_t, X_t, P)
    d = np.linalg.norm(e, axis=-1)
    rot = matrix_to_rotvec(R_fit @ R_t.T)
    ang = float(np.linalg.norm(rot))
    C = 0.5 * (np.asarray(covariance, dtype=float) + np.asarray(covariance, dtype=float).T)
    Ck = propagate(point_jacobians(P @ R_fit.T), C)  # (K, 3, 3), the rotation's part included
    u = e / np.where(d > 0, d, 1.0)[:, None]
    radial = np.einsum("ki,kij,kj->k", u, Ck, u)
    sig = np.sqrt(np.clip(np.where(d > 0, radial, np.einsum("kii->k", Ck)), 0.0, None))
    extra = () if tol.angle is None else tuple(sphere_probability(rot[None], C[None, 3:, 3:], tol.angle))
    conf = conformity(e, Ck, Sphere(tol.position), extra=extra).probability
    return Deviation(names=tuple(names), vectors=e, distance=d, max=float(d.max()), angle=ang, sigma=sig,
                     confidence=conf, in_tolerance=bool(conf >= tol.confidence))
