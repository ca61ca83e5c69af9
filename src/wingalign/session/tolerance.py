"""Is the wing in tolerance? The deviation of the target points, with a confidence.

A target point is a nominal point p_k of the wing (in {M}). Its deviation is where the
fitted posture puts it minus where the target posture puts it, both in {F}:

    e_k = (R_fit p_k + X_fit) - (R_t p_k + X_t),     d_k = |e_k|,

not the raw tracker reading (which carries the tracker's noise; the fit's residuals are
recorded beside it). The angle deviation is the rotation angle of R_fit R_t^T.

Confidence. The fitted posture is uncertain: to first order the true posture is the fit
perturbed by delta = [x, a] ~ N(0, Sigma) (the fit's (6, 6) covariance, in the order and
frame of :data:`wingalign.metrology.fit.COVARIANCE_ORDER`: the posture (exp([a]x) R,
X + x)). The confidence is the probability, under that distribution, that every target
point is within the position tolerance (and the angle within the angle tolerance, when
one is given), estimated from ``samples`` draws with a fixed seed (its standard error is
at most 0.5 / sqrt(samples), 0.008 at 4000). The wing is in tolerance when that
probability is at least the required confidence (default 0.95): a point estimate inside
the tolerance whose uncertainty reaches outside is not enough.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import euler313_to_matrix, matrix_to_rotvec, rotvec_to_matrix, skew

__all__ = ["Tolerance", "Deviation", "deviation", "SAMPLES"]

SAMPLES = 4000


@dataclass(frozen=True)
class Tolerance:
    """position: m, on every target point; angle: rad on the wing's orientation, or None;
    confidence: the probability required for the verdict "in tolerance"."""

    position: float
    angle: float | None = None
    confidence: float = 0.95

    def to_dict(self) -> dict:
        return {"position": self.position, "angle": self.angle, "confidence": self.confidence}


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


def deviation(names, P, R_fit, X_fit, covariance, target, tol: Tolerance, *, samples: int = SAMPLES,
              seed: int = 0) -> Deviation:
    """The deviation of the fitted posture (R_fit, X_fit) from ``target`` at the points P.

    names: K names. P: (K, 3) nominal points in {M}, m. R_fit: (3, 3). X_fit: (3,) m.
    covariance: (6, 6) of the fit (COVARIANCE_ORDER, {F}). target: (6,) posture (m, rad,
    Euler 313). tol: :class:`Tolerance`. Returns a :class:`Deviation`.
    """
    P = np.asarray(P, dtype=float)
    target = np.asarray(target, dtype=float)
    R_t, X_t = euler313_to_matrix(target[3:]), target[:3]
    at_target = _apply(R_t, X_t, P)
    e = _apply(R_fit, X_fit, P) - at_target
    d = np.linalg.norm(e, axis=-1)
    ang = float(np.linalg.norm(matrix_to_rotvec(R_fit @ R_t.T)))
    C = 0.5 * (np.asarray(covariance, dtype=float) + np.asarray(covariance, dtype=float).T)
    # first-order sigma of d_k: J_k = [I, -[R p_k]x] maps delta to the change of the point
    J = np.concatenate([np.broadcast_to(np.eye(3), (len(P), 3, 3)), -skew(P @ R_fit.T)], axis=-1)  # (K, 3, 6)
    Ck = J @ C @ np.swapaxes(J, -1, -2)
    u = e / np.where(d > 0, d, 1.0)[:, None]
    radial = np.einsum("ki,kij,kj->k", u, Ck, u)
    sig = np.sqrt(np.clip(np.where(d > 0, radial, np.einsum("kii->k", Ck)), 0.0, None))
    conf = _confidence(P, R_fit, X_fit, C, at_target, R_t, tol, samples, seed)
    return Deviation(names=tuple(names), vectors=e, distance=d, max=float(d.max()), angle=ang, sigma=sig,
                     confidence=conf, in_tolerance=bool(conf >= tol.confidence))


def _confidence(P, R, X, C, at_target, R_t, tol, samples, seed) -> float:
    """P(every point within tol.position, and the angle within tol.angle) over delta ~ N(0, C)."""
    w, V = np.linalg.eigh(C)
    L = V * np.sqrt(np.clip(w, 0.0, None))
    z = np.random.default_rng(seed).standard_normal((samples, 6))
    delta = z @ L.T
    Rs = rotvec_to_matrix(delta[:, 3:]) @ R
    Xs = X + delta[:, :3]
    dist = np.linalg.norm(_apply(Rs, Xs, P) - at_target, axis=-1)
    ok = (dist <= tol.position).all(axis=-1)
    if tol.angle is not None:
        ang = np.linalg.norm(matrix_to_rotvec(Rs @ R_t.T), axis=-1)
        ok &= ang <= tol.angle
    return float(ok.mean())
