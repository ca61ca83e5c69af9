"""Uncertainty of a fitted posture: analytic covariance, Monte Carlo check, outlier scores.

Perturbation convention: a posture near (R, X) is ``(exp([a]x) R, X + x)``; the 6-vector
``delta = [x, a]`` = [x, y, z, rx, ry, rz] is the position change in {F} (m) and a small
rotation about the {F} axes (rad). Every 6x6 covariance here is in that order
(:data:`COVARIANCE_ORDER`) and frame. SI units throughout.
"""
from __future__ import annotations

import numpy as np

from wingalign.metrology.tails import chi2_sf, f_sf, norm_isf

from wingalign.metrology.locks import at_posture, lock_model, small_euler313
from wingalign.metrology.solve import information_matrices, solve_rigid
from wingalign.core.rotations import euler313_rate_matrix, matrix_to_rotvec, skew

__all__ = [
    "COVARIANCE_ORDER",
    "sigma_to_cov",
    "perturbation",
    "euler313_covariance",
    "posture_covariance",
    "fit_covariance",
    "monte_carlo_covariance",
    "outlier_scores",
]

#: parameter order (and frame) of every 6x6 posture covariance
COVARIANCE_ORDER = ("x", "y", "z", "rx", "ry", "rz")


def sigma_to_cov(sigma):
    """Point covariances from 1-sigma values.

    sigma: (K,) isotropic or (K, 3) per axis, m. Returns (K, 3, 3) m^2, diagonal.
    """
    s = np.asarray(sigma, dtype=float)
    if s.ndim == 1:
        s = np.repeat(s[:, None], 3, axis=1)
    return np.einsum("ki,ij->kij", s**2, np.eye(3))


def perturbation(R, X, R_ref, X_ref):
    """The 6-vector delta = [X - X_ref, log(R R_ref^T)] of a posture from a reference.

    R: (..., 3, 3); X: (..., 3) m; R_ref (3, 3), X_ref (3,) (or broadcastable).
    Returns (..., 6): m in {F}, then rad about the {F} axes.
    """
    dR = np.asarray(R) @ np.swapaxes(np.asarray(R_ref), -1, -2)
    return np.concatenate([np.asarray(X) - X_ref, matrix_to_rotvec(dR)], axis=-1)


def euler313_covariance(R, cov):
    """The posture covariance in Euler-313 coordinates [x, y, z, phi, theta, psi].

    R: (3, 3); cov: (6, 6) in :data:`COVARIANCE_ORDER`. Returns (6, 6) (m, rad), or None
    where |sin(theta)| < 1e-6 (the angles are singular there, only phi + psi is defined).
    """
    ang = small_euler313(R)
    if abs(np.sin(ang[1])) < 1e-6:
        return None
    # a small rotation a about {F}: a = R E(angles) d(angles)  =>  d(angles) = (R E)^-1 a
    Jr = np.linalg.inv(R @ euler313_rate_matrix(ang))
    J = np.zeros((6, 6))
    J[:3, :3] = np.eye(3)
    J[3:, 3:] = Jr
    return J @ cov @ J.T


# ---------------------------------------------------------------------------
# Analytic covariance
# ---------------------------------------------------------------------------


def _jacobian_free(P, R, X, model, prot):
    """Residual Jacobians per point in the free parameters: (K, 3, n_free), and T (6, 6)."""
    u = R @ P.T  # (3, K)
    J = np.zeros((P.shape[0], 3, 6))
    J[:, :, :3] = -np.eye(3)
    J[:, :, 3:] = skew(u.T)
    pr = np.zeros(3) if prot is None else prot
    T = model.tangent(pr, R)
    return (J @ T)[:, :, model.free], T


def posture_covariance(P, R, X, weights=None, *, lock=None, scale: float = 1.0, prot=None):
    """Analytic 6x6 covariance of a fitted posture (first order, Gauss-Markov).

    P: (K, 3) source points; R (3, 3), X (3,) the fit; weights as in
    :func:`~wingalign.metrology.solve.solve_rigid` (the inverse point covariances,
    1/m^2); scale: variance factor (s0^2 when the weights are relative). Returns (6, 6)
    in :data:`COVARIANCE_ORDER` ({F} frame, m and rad); locked directions have zero
    variance.
    """
    P = np.asarray(P, dtype=float)
    model, prot_fit = at_posture(lock_model(lock), R, X)
    prot = prot_fit if prot is None else prot
    W = information_matrices(weights, P.shape[0])
    return fit_covariance(P, R, X, W, model, prot, scale)[0]


def fit_covariance(P, R, X, W, model, prot, scale):
    """Covariance of a fit in its free parameters and in delta.

    P (K, 3) m; R (3, 3), X (3,) the fit; W (K, 3, 3) information matrices, 1/m^2;
    model, prot (3,) or None: its parametrisation; scale: variance factor.
    Returns (cov6 (6, 6), cov_free (n, n), J (K, 3, n), T (6, 6)).
    """
    Jf, T = _jacobian_free(P, R, X, model, prot)
    nf = Jf.shape[-1]
    if nf == 0:
        return np.zeros((6, 6)), np.zeros((0, 0)), Jf, T
    H = np.einsum("kia,kij,kjb->ab", Jf, W, Jf)
    Cf = scale * _inv_psd(H)
    Tf = T[:, model.free]
    return Tf @ Cf @ Tf.T, Cf, Jf, T


def _inv_psd(H):
    try:
        L = np.linalg.cholesky(H)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(H, hermitian=True)
    Li = np.linalg.inv(L)
    return Li.T @ Li


# ---------------------------------------------------------------------------
# Monte Carlo
# ---------------------------------------------------------------------------


def monte_carlo_covariance(P, R, X, cov, *, samples: int = 10000, lock=None, rng=None, chunk: int = 2500):
    """Covariance of the posture by Monte Carlo (vectorised), to check the analytic one.

    P: (K, 3) source points; (R, X) the fitted posture; cov: (K, 3, 3) covariance of each
    measured point in the target frame, m^2 (or (K,) / (K, 3) sigmas: see sigma_to_cov
    -- pass ``sigma_to_cov(sigma)``). Simulates measured points R p + X + noise, refits
    each sample with weights cov^-1 (same locks) and returns the sample covariance (6, 6)
    of delta (:func:`perturbation`) in :data:`COVARIANCE_ORDER`.
    """
    P = np.asarray(P, dtype=float)
    cov = np.asarray(cov, dtype=float)
    rng = np.random.default_rng() if rng is None else rng
    K = P.shape[0]
    L = np.linalg.cholesky(cov)  # (K, 3, 3)
    W = np.linalg.inv(cov)
    clean = P @ R.T + X
    deltas = []
    model = lock_model(lock)
    ref = small_euler313(R) if model.kind == "euler" else None
    for lo in range(0, samples, chunk):
        n = min(chunk, samples - lo)
        z = rng.standard_normal((n, K, 3))
        Q = clean + np.einsum("kij,skj->ski", L, z)
        Rs, Xs = solve_rigid(P, Q, W, lock=lock, start=(R, X) if lock else None, reference=ref)
        deltas.append(perturbation(Rs, Xs, R, X))
    d = np.concatenate(deltas)
    d = d - d.mean(0)
    return d.T @ d / (len(d) - 1)


# ---------------------------------------------------------------------------
# Outlier scores
# ---------------------------------------------------------------------------


def outlier_scores(e, W, Jf, Cf, ssr, dof, *, relative):
    """Sigma-equivalent outlier scores of each point's residual (leverage accounted for).

    e (K, 3) residuals; W (K, 3, 3) weights (unit when relative); Jf (K, 3, n), Cf (n, n)
    = (J^T W J)^-1. The residual's covariance is C_k = W_k^-1 - J_k Cf J_k^T (times s0^2).
    Known sigmas: t^2 = e^T C^+ e ~ chi2(r). Relative weights: s0 from the other points,
    t^2 / (r s_(k)^2) ~ F(r, dof - r). The score is the normal quantile with the same
    two-sided tail probability (a "3 sigma" score is as unlikely as a 3-sigma deviation).
    Returns (K,), NaN where a point cannot be tested.
    """
    Ck = np.linalg.inv(W) - np.einsum("kia,ab,kjb->kij", Jf, Cf, Jf)
    ev, V = np.linalg.eigh(Ck)  # (K, 3), (K, 3, 3)
    good = ev > 1e-9 * np.maximum(ev.max(-1, keepdims=True), 1e-300)
    r = good.sum(-1)
    proj = np.einsum("kji,kj->ki", V, e)  # residual in the eigenbasis of C_k
    t2 = np.where(good, proj**2 / np.where(good, ev, 1.0), 0.0).sum(-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        if not relative:
            p = chi2_sf(r, t2)
        else:
            d2 = dof - r
            rest = (ssr - t2) / d2
            F = (t2 / np.maximum(r, 1)) / rest
            p = np.where(rest > 1e-30 * max(ssr, 1e-300), f_sf(r, np.maximum(d2, 1), F),
                         np.where(t2 <= 1e-30, 1.0, 0.0))
            p = np.where(d2 > 0, p, np.nan)
    z = np.where(p < 1.0, norm_isf(np.maximum(p / 2.0, 1e-300)), 0.0)
    return np.where((r > 0) & np.isfinite(p), z, np.nan)
