"""Metrology: the wing posture from measured points (laser tracker), with its uncertainty.

The problem: nominal points p_k in a source frame (the wing frame {M}, or the cell frame
{F} for floor monuments) are measured as q_k in a target frame ({F}, or the tracker
frame {T}). The posture is the rigid transform (R, X), R a proper rotation (det +1), that
minimises the weighted squared residuals

    sum_k e_k^T W_k e_k,   e_k = q_k - (R p_k + X),   W_k = Sigma_k^-1,

with Sigma_k the (3, 3) covariance of point k in the target frame (per-point sigma,
per-axis sigmas ``sx, sy, sz``, or a full matrix after a registration). With isotropic
weights (Sigma_k = s_k^2 I) the solution is closed form (weighted Kabsch, SVD); otherwise
the Kabsch solution starts a Levenberg-Marquardt iteration on SO(3) x R^3. Locked degrees
of freedom make it a constrained fit (see :data:`DOF`).

Perturbation convention (covariances, Monte Carlo, composition): a posture near (R, X)
is ``(exp([a]x) R, X + x)``; the 6-vector ``delta = [x, a]`` = [x, y, z, rx, ry, rz] is
the position change in {F} (m) and a small rotation about the {F} axes (rad). Every 6x6
covariance here is in that order and frame (it stays meaningful at theta = 0, where the
Euler angles are singular).

This module holds the whole fit (:func:`fit_points`: posture, residuals, covariance,
outliers, rejection) and the registration of the tracker to floor monuments, and
re-exports the parts it is built from:

- :mod:`wingalign.metrology.locks`: the lockable degrees of freedom, Euler-313 branches;
- :mod:`wingalign.metrology.solve`: the weighted, locked rigid fit :func:`solve_rigid`;
- :mod:`wingalign.metrology.stats`: covariances (analytic, Monte Carlo), outlier scores.

Arrays: points (K, 3) m, batches lead: (S, K, 3). SI units throughout.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from wingalign.model.errors import InputError
from wingalign.core.kinematics import rigid_fit
from wingalign.metrology.locks import (
    DOF,
    EULER_LOCK_MIN_SIN,
    at_posture,
    closest_euler313,
    lock_model,
    small_euler313,
    wrap_angles,
)
from wingalign.metrology.solve import needs_iteration, refine, solve_rigid, start_posture
from wingalign.metrology.stats import (
    COVARIANCE_ORDER,
    euler313_covariance,
    fit_covariance,
    monte_carlo_covariance,
    outlier_scores,
    perturbation,
    posture_covariance,
    sigma_to_cov,
)
from wingalign.core.rotations import matrix_to_quaternion, matrix_to_rxyz, skew

__all__ = [
    "DOF",
    "COVARIANCE_ORDER",
    "MAX_CONDITION",
    "EULER_LOCK_MIN_SIN",
    "Fit",
    "Registration",
    "condition_number",
    "collinearity_message",
    "sigma_to_cov",
    "solve_rigid",
    "posture_covariance",
    "monte_carlo_covariance",
    "perturbation",
    "fit_points",
    "register",
    "registered_fit",
    "closest_euler313",
    "small_euler313",
    "euler313_covariance",
]

#: nominal point sets with a larger condition number (s1 / s2 of the centred points) are
#: nearly collinear: the rotation about their line is not determined
MAX_CONDITION = 1e3


def condition_number(P) -> float:
    """Collinearity measure of a point set: s1 / s2, singular values of the centred points.

    P: (K, 3) m. Returns a float >= 1 (inf for collinear or coincident points).
    """
    P = np.asarray(P, dtype=float)
    s = np.linalg.svd(P - P.mean(axis=0), compute_uv=False)
    if s.size < 2 or s[1] <= 1e-15 * max(s[0], 1e-300) or s[0] == 0:
        return float("inf")
    return float(s[0] / s[1])


def collinearity_message(names, cn: float, max_condition: float) -> str:
    """The error text for points ``names`` whose condition number ``cn`` exceeds the limit."""
    return (
        f"points {', '.join(names)} are {'collinear' if not np.isfinite(cn) else 'nearly collinear'} "
        f"(condition number {cn:.3g} > {max_condition:.3g}): the rotation about their line is not determined"
    )


# ---------------------------------------------------------------------------
# The whole fit: posture, residuals, covariance, outliers, rejection
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Fit:
    """A fitted posture and its quality. Source frame -> target frame.

    names: K point names used in the fit (paired by name).
    nominal: (K, 3) points in the source frame, m. measured: (K, 3) in the target frame, m.
    R: (3, 3) rotation, det +1. X: (3,) origin of the source frame in the target frame, m.
    residual: (K, 3) measured - fitted, target frame, m. distance: (K,) |residual|, m.
    rms, max: of distance, m. covariance: (6, 6), :data:`COVARIANCE_ORDER`, target frame.
    sigma_source: "file" (point sigmas given) or "residuals" (estimated, s0).
    variance_factor: e^T W e / dof (about 1 when the file sigmas are right; s0^2 in m^2
      when sigma_source is "residuals"). dof: 3K - free parameters.
    normalized: (K,) each point's residual as a sigma-equivalent score (two-sided normal
      quantile of its Mahalanobis distance; NaN where it cannot be tested).
    flagged: names with normalized > k. rejected: names dropped by rejection, in order;
      rejected_at: {name: (distance m, score)} of each in the fit that dropped it.
    lock: {dof: value}. condition: condition number of the nominal points.
    notes: messages for the user (e.g. why rejection stopped).
    """

    names: tuple
    nominal: np.ndarray
    measured: np.ndarray
    R: np.ndarray
    X: np.ndarray
    residual: np.ndarray
    distance: np.ndarray
    rms: float
    max: float
    covariance: np.ndarray
    sigma_source: str
    variance_factor: float
    dof: int
    normalized: np.ndarray
    flagged: tuple
    rejected: tuple
    k: float
    lock: dict
    condition: float
    point_cov: np.ndarray | None = field(default=None, repr=False)
    notes: tuple = ()
    angles: np.ndarray | None = None
    rejected_at: dict = field(default_factory=dict)
    thermal: object | None = None  # metrology.thermal.Thermal of a temperature-compensated fit

    @property
    def free(self) -> int:
        """Number of fitted (unlocked) parameters."""
        return 3 * len(self.names) - self.dof

    @property
    def quaternion(self) -> np.ndarray:
        """(4,) unit quaternion (x, y, z, w) of R, w >= 0."""
        return matrix_to_quaternion(self.R)

    @property
    def euler313(self) -> np.ndarray:
        """(3,) rad (phi, theta, psi): the fitted angles of an Euler-locked fit, else the
        branch with the smallest phi, psi."""
        return small_euler313(self.R) if self.angles is None else self.angles

    @property
    def rxyz(self) -> np.ndarray:
        """(3,) rad: fixed-axis angles about {F} x, y, z (core.rotations.matrix_to_rxyz), as people read them."""
        return matrix_to_rxyz(self.R)

    @property
    def U(self) -> np.ndarray:
        """(6,) posture [X (m), phi, theta, psi (rad)]."""
        return np.concatenate([self.X, self.euler313])


def fit_points(names, P, Q, cov=None, *, nominal_cov=None, lock=None, k: float = 3.0, reject: bool = False,
               max_reject: int = 1, max_condition: float = MAX_CONDITION, reference=None) -> Fit:
    """Fit the posture mapping nominal points P onto measured points Q, with diagnostics.

    names: K names. P: (K, 3) source frame, m. Q: (K, 3) target frame, m.
    cov: None (unknown: equal weights, variance from the residuals) or (K, 3, 3)
      covariance of each measured point in the target frame, m^2.
    nominal_cov: optional (K, 3, 3) covariance of the nominal points in the source frame;
      added as R0 C R0^T at the Kabsch rotation R0 (exact when isotropic).
    lock: {dof: value}. k: outlier threshold in sigmas. reject: drop the worst point with
      a score above k and refit, up to ``max_reject`` times (never below 3 points).
    Raises InputError for too few or (nearly) collinear points.
    """
    names = tuple(names)
    P = np.asarray(P, dtype=float)
    Q = np.asarray(Q, dtype=float)
    if not k > 0:
        raise InputError(f"k = {k!r}: the outlier threshold must be a positive number of sigmas")
    keep = np.ones(len(names), dtype=bool)
    rejected, notes, at_rejection = [], [], {}
    while True:
        fit = _fit_once([n for n, m in zip(names, keep) if m], P[keep], Q[keep],
                        None if cov is None else np.asarray(cov)[keep],
                        None if nominal_cov is None else np.asarray(nominal_cov)[keep],
                        lock, k, max_condition, reference)
        if not (reject and fit.flagged) or len(rejected) >= max_reject:
            break
        worst, trial, note = _drop_worst(fit, names, P, keep, max_condition)
        if note:
            notes.append(note)
            break
        name = names[np.flatnonzero(keep)[worst]]
        rejected.append(name)
        at_rejection[name] = (float(fit.distance[worst]), float(fit.normalized[worst]))
        keep = trial
    return replace(fit, rejected=tuple(rejected), notes=tuple(notes), rejected_at=at_rejection)


def _drop_worst(fit, names, P, keep, max_condition):
    """The worst-scoring point of ``fit`` and whether it may be dropped.

    keep: (K,) bool, the points of ``fit`` among ``names``. Returns (its index in the
    fit, the keep mask without it, None), or a note (str) in place of None saying why
    it cannot be dropped (fewer than 3 points, or nearly collinear ones, would remain).
    """
    worst = int(np.nanargmax(np.where(np.isfinite(fit.normalized), fit.normalized, -np.inf)))
    idx = np.flatnonzero(keep)[worst]
    trial = keep.copy()
    trial[idx] = False
    if trial.sum() < 3:
        return worst, trial, f"not rejecting {names[idx]!r}: fewer than 3 points would remain"
    cn = condition_number(P[trial])
    if not cn <= max_condition:
        return worst, trial, (f"not rejecting {names[idx]!r}: the remaining points would be nearly collinear "
                              f"(condition number {cn:.3g})")
    return worst, trial, None


def _check_points(names, P, max_condition) -> float:
    """InputError unless the nominal points P (K, 3) determine a rigid fit; returns their condition number."""
    K = len(names)
    if K < 3:
        raise InputError(f"only {K} points ({', '.join(names) or 'none'}): a rigid fit needs at least 3 common points")
    cn = condition_number(P)
    if not cn <= max_condition:
        raise InputError(collinearity_message(names, cn, max_condition))
    return cn


def _information(P, Q, cov, nominal_cov):
    """Information matrices W (K, 3, 3), 1/m^2, of the residuals: identity when cov is None,
    else (cov + R0 nominal_cov R0^T)^-1 at the Kabsch rotation R0."""
    if cov is None:
        return np.broadcast_to(np.eye(3), (len(P), 3, 3))
    C = np.array(cov, dtype=float)
    if nominal_cov is not None:
        R0, _ = rigid_fit(P, Q, 1.0 / np.einsum("kii->k", C))
        C = C + R0 @ nominal_cov @ R0.T
    return np.linalg.inv(C)


def _fit_once(names, P, Q, cov, nominal_cov, lock, k, max_condition, reference) -> Fit:
    """One fit of the points given, with its residuals, covariance and scores (no rejection)."""
    cn = _check_points(names, P, max_condition)
    K = len(names)
    model = lock_model(lock)
    W = _information(P, Q, cov, nominal_cov)
    R, X = start_posture(P, Q[None], W, model, None)
    prot = None
    if needs_iteration(model, W):
        ref = reference
        if model.kind == "euler" and ref is None:
            ref = small_euler313(R[0])
        model, R, X, prot = refine(P, Q[None], W, model, R, X, ref)
        prot = prot[0]
    R, X = R[0], X[0]
    e = Q - (P @ R.T + X)
    dist = np.linalg.norm(e, axis=-1)
    dof = 3 * K - model.n_free
    ssr = float(np.einsum("ki,kij,kj->", e, W, e))
    vf = ssr / dof if dof > 0 else float("nan")
    scale = 1.0 if cov is not None else (vf if dof > 0 else 0.0)
    cov6, Cf, Jf, _ = fit_covariance(P, R, X, W, model, prot, 1.0)
    z = outlier_scores(e, W, Jf, Cf, ssr, dof, relative=cov is None)
    return Fit(
        names=tuple(names), nominal=P, measured=Q, R=R, X=X, residual=e, distance=dist,
        rms=float(np.sqrt(np.mean(dist**2))), max=float(dist.max()), covariance=cov6 * scale,
        sigma_source="residuals" if cov is None else "file", variance_factor=vf, dof=dof,
        normalized=z, flagged=tuple(n for n, s in zip(names, z) if np.isfinite(s) and s > k), rejected=(),
        k=float(k), lock={n: float(v) for n, v in (lock or {}).items()}, condition=cn,
        point_cov=None if cov is None else np.linalg.inv(W),
        angles=None if model.kind != "euler" else wrap_angles(prot),
    )


# ---------------------------------------------------------------------------
# Tracker registration to floor monuments
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Registration:
    """The tracker frame {T} located in the cell frame {F} from floor monuments.

    monuments: the :class:`Fit` of the monuments' nominal {F} coordinates onto their
      tracker readings ({F} -> {T}; its residuals are in {T}).
    R: (3, 3) rotation {T} -> {F}. X: (3,) tracker origin in {F}, m.
    covariance: (6, 6) of the tracker pose, :data:`COVARIANCE_ORDER`, {F}.
    """

    monuments: Fit
    R: np.ndarray
    X: np.ndarray
    covariance: np.ndarray

    def to_cell(self, q):
        """Tracker readings (..., 3) m in {T} -> {F}."""
        return np.asarray(q) @ self.R.T + self.X

    def cov_to_cell(self, cov):
        """Point covariances (..., 3, 3) in {T} axes -> {F} axes."""
        return self.R @ np.asarray(cov) @ self.R.T


def _inverse_cov(R_FT, X_FT, cov_FT):
    """Covariance of T^-1 from that of T = (R_FT, X_FT) (both in COVARIANCE_ORDER)."""
    R_TF = R_FT.T
    X_TF = -R_TF @ X_FT
    C = np.zeros((6, 6))
    C[:3, :3] = -R_TF
    C[:3, 3:] = skew(X_TF) @ R_TF
    C[3:, 3:] = -R_TF
    return R_TF, X_TF, C @ cov_FT @ C.T


def register(mon_names, mon_nominal, mon_measured, mon_cov=None, *, k: float = 3.0, reject: bool = False,
             max_reject: int = 1) -> Registration:
    """Fit the tracker frame to floor monuments.

    mon_nominal: (M, 3) monuments in {F}, m; mon_measured: (M, 3) their readings in {T};
    mon_cov: optional (M, 3, 3) covariance of the readings in {T}, m^2.
    """
    f = fit_points(mon_names, mon_nominal, mon_measured, mon_cov, k=k, reject=reject, max_reject=max_reject)
    R_TF, X_TF, cov_TF = _inverse_cov(f.R, f.X, f.covariance)
    return Registration(monuments=f, R=R_TF, X=X_TF, covariance=cov_TF)


def registered_fit(reg: Registration, names, P, Q_tracker, cov_tracker=None, **kw) -> Fit:
    """The wing posture in {F} from tracker readings, with the registration's uncertainty.

    P: (K, 3) nominal points in {M}; Q_tracker: (K, 3) readings in {T}; cov_tracker:
    optional (K, 3, 3) in {T} axes. Keywords as :func:`fit_points`. The points are taken
    to {F} by the registration (their covariances rotated), fitted there, and the
    covariance of the registration is propagated into the posture's:
    cov = cov_fit + G cov_TF G^T with G = d(posture)/d(registration) to first order.
    """
    Q = reg.to_cell(Q_tracker)
    cov = None if cov_tracker is None else reg.cov_to_cell(cov_tracker)
    f = fit_points(names, P, Q, cov, **kw)
    G = _registration_gain(f)
    return replace(f, covariance=f.covariance + G @ reg.covariance @ G.T)


def _registration_gain(f: Fit):
    """G (6, 6) = d(posture delta)/d(registration delta), first order, at the fit ``f``."""
    model, prot = at_posture(lock_model(f.lock), f.R, f.X)
    K = len(f.names)
    W = np.broadcast_to(np.eye(3), (K, 3, 3)) if f.point_cov is None else np.linalg.inv(f.point_cov)
    _, Cf, Jf, T = fit_covariance(f.nominal, f.R, f.X, W, model, prot, 1.0)
    if not Jf.shape[-1]:
        return np.zeros((6, 6))
    # the data move with the registration: dq_k = x2 - [q_k]x a2 (delta2 of T -> F)
    M = np.zeros((K, 3, 6))
    M[:, :, :3] = np.eye(3)
    M[:, :, 3:] = -skew(f.measured)
    dp = -Cf @ np.einsum("kia,kij,kjb->ab", Jf, W, M)  # (n, 6)
    return T[:, model.free] @ dp
