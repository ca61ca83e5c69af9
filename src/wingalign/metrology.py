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

Arrays: points (K, 3) m, batches lead: (S, K, 3). SI units throughout.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import special

from .errors import InputError
from .kinematics import rigid_fit
from .rotations import (
    euler313_rate_matrix,
    euler313_to_matrix,
    matrix_to_euler313,
    matrix_to_quaternion,
    matrix_to_rotvec,
    rotvec_to_matrix,
    skew,
)

__all__ = [
    "DOF",
    "COVARIANCE_ORDER",
    "MAX_CONDITION",
    "EULER_LOCK_MIN_SIN",
    "Fit",
    "Registration",
    "condition_number",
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

#: names of the lockable degrees of freedom. x, y, z: the origin of the source frame in
#: the target frame. rx, ry, rz: components of the rotation vector of R (axis * angle,
#: {F} axes; for a small rotation, the rotation about each {F} axis). phi, theta, psi:
#: the Euler-313 angles. Rotation locks of the two kinds cannot be mixed.
DOF = ("x", "y", "z", "rx", "ry", "rz", "phi", "theta", "psi")
#: parameter order (and frame) of every 6x6 posture covariance
COVARIANCE_ORDER = ("x", "y", "z", "rx", "ry", "rz")
#: nominal point sets with a larger condition number (s1 / s2 of the centred points) are
#: nearly collinear: the rotation about their line is not determined
MAX_CONDITION = 1e3
#: locking phi or psi needs |sin(theta)| above this (near theta = 0 only phi + psi exists)
EULER_LOCK_MIN_SIN = 1e-3

_ROTVEC = ("rx", "ry", "rz")
_EULER = ("phi", "theta", "psi")


# ---------------------------------------------------------------------------
# Small helpers
# ---------------------------------------------------------------------------


def condition_number(P) -> float:
    """Collinearity measure of a point set: s1 / s2, singular values of the centred points.

    P: (K, 3) m. Returns a float >= 1 (inf for collinear or coincident points).
    """
    P = np.asarray(P, dtype=float)
    s = np.linalg.svd(P - P.mean(axis=0), compute_uv=False)
    if s.size < 2 or s[1] <= 1e-15 * max(s[0], 1e-300) or s[0] == 0:
        return float("inf")
    return float(s[0] / s[1])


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


def _left_jacobian(r):
    """Left Jacobian of SO(3): exp(r + dr) = exp([J_l(r) dr]x) exp(r). r (..., 3) -> (..., 3, 3)."""
    th = np.linalg.norm(r, axis=-1)[..., None, None]
    K = skew(r)
    small = th < 1e-5
    ths = np.where(small, 1.0, th)
    b = np.where(small, 0.5 - th**2 / 24, (1 - np.cos(ths)) / ths**2)
    c = np.where(small, 1.0 / 6 - th**2 / 120, (ths - np.sin(ths)) / ths**3)
    return np.eye(3) + b * K + c * (K @ K)


def closest_euler313(R, reference):
    """Euler-313 angles of R on the branch (sign of theta, 2 pi turns) closest to a reference.

    R: (..., 3, 3); reference: (..., 3) rad. At theta = 0 exactly, phi = reference phi.
    Returns (..., 3) rad. (Use this to start an euler313 path near its target.)
    """
    ref = np.asarray(reference, dtype=float)
    a = matrix_to_euler313(R, reference=ref)  # theta sign from the reference's sign
    b = a + np.array([np.pi, 0.0, np.pi])
    b[..., 1] = -a[..., 1]
    b[..., 0] = ref[..., 0] + _wrap(b[..., 0] - ref[..., 0])
    b[..., 2] = ref[..., 2] + _wrap(b[..., 2] - ref[..., 2])
    da = ((a - ref) ** 2).sum(-1)
    db = ((b - ref) ** 2).sum(-1)
    singular = np.hypot(np.asarray(R)[..., 0, 2], np.asarray(R)[..., 1, 2]) < 1e-12
    use_b = (db < da) & ~singular
    return np.where(use_b[..., None], b, a)


def small_euler313(R):
    """Euler-313 angles of R with phi^2 + psi^2 smallest (the readable branch for a
    near-level wing: U0 of the paper comes out as typed). R (..., 3, 3) -> (..., 3) rad."""
    return closest_euler313(R, np.zeros(np.shape(R)[:-2] + (3,)))


def _wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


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
# Parametrisations for locked fits
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class _Model:
    """How the 6 fit parameters map to (R, X).

    kind: "local" (no rotation lock: rotation updated on SO(3), position free or locked),
      "rotvec" (p = [X, r], R = exp([r]x)) or "euler" (p = [X, phi, theta, psi]).
    fixed: (6,) bool, parameters held. values: (6,) their values (SI).
    """

    kind: str
    fixed: np.ndarray
    values: np.ndarray
    user_phi_psi: bool = False  # phi or psi locked by the user (needs theta away from 0)

    @property
    def free(self) -> np.ndarray:
        return ~self.fixed

    @property
    def n_free(self) -> int:
        return int(self.free.sum())

    def rotation(self, prot):
        if self.kind == "rotvec":
            return rotvec_to_matrix(prot)
        return euler313_to_matrix(prot)

    def tangent(self, prot, R):
        """T (..., 6, 6): delta = T dp (delta in COVARIANCE_ORDER)."""
        shape = R.shape[:-2]
        T = np.zeros(shape + (6, 6))
        T[..., :3, :3] = np.eye(3)
        if self.kind == "local":
            T[..., 3:, 3:] = np.eye(3)
        elif self.kind == "rotvec":
            T[..., 3:, 3:] = _left_jacobian(prot)
        else:  # euler: omega in {F} = R E rates
            T[..., 3:, 3:] = R @ euler313_rate_matrix(prot)
        return T

    def params(self, R, reference):
        """Rotation parameters of R (..., 3): rotation vector or Euler angles near reference."""
        if self.kind == "rotvec":
            # r and its equivalent r (1 - 2 pi / |r|) (the same rotation the long way
            # round): start from the one nearer the locked components
            r = matrix_to_rotvec(R)
            th = np.linalg.norm(r, axis=-1, keepdims=True)
            alt = r * (1.0 - 2.0 * np.pi / np.where(th > 0, th, 1.0))
            mask = self.fixed[3:]
            gap = lambda v: (((v - self.values[3:]) * mask) ** 2).sum(-1, keepdims=True)  # noqa: E731
            return np.where((th > 0) & (gap(alt) < gap(r)), alt, r)
        if self.kind == "euler":
            return closest_euler313(R, np.broadcast_to(reference, R.shape[:-2] + (3,)))
        return np.zeros(R.shape[:-2] + (3,))


def _model(lock) -> _Model:
    """Build the parametrisation of a lock dict {dof name: value (m or rad)}."""
    lock = dict(lock or {})
    for name in lock:
        if name not in DOF:
            raise InputError(f"lock {name!r}: unknown degree of freedom (choose from {', '.join(DOF)})")
        v = lock[name]
        if not np.isfinite(v):
            raise InputError(f"lock {name} = {v!r}: must be a finite number")
    rv = [n for n in lock if n in _ROTVEC]
    eu = [n for n in lock if n in _EULER]
    if rv and eu:
        raise InputError(
            f"lock {','.join(rv + eu)}: rotation-vector locks (rx, ry, rz) and Euler-angle locks "
            f"(phi, theta, psi) cannot be mixed"
        )
    kind = "rotvec" if rv else "euler" if eu else "local"
    names = ("x", "y", "z") + (_ROTVEC if kind != "euler" else _EULER)
    fixed = np.array([n in lock for n in names])
    values = np.array([float(lock.get(n, 0.0)) for n in names])
    return _Model(kind, fixed, values, kind == "euler" and bool(fixed[3] or fixed[5]))


# ---------------------------------------------------------------------------
# The solver (batched)
# ---------------------------------------------------------------------------


def _as_info(weights, K):
    """Weights -> information matrices W_k (..., K, 3, 3). None: identity."""
    if weights is None:
        return np.broadcast_to(np.eye(3), (K, 3, 3))
    w = np.asarray(weights, dtype=float)
    if w.shape[-1:] == (K,) and w.ndim >= 1 and (w.ndim == 1 or w.shape[-2:] != (K, 3)):
        return w[..., None, None] * np.eye(3)
    if w.shape[-2:] == (K, 3):
        return np.einsum("...ki,ij->...kij", w, np.eye(3))
    if w.shape[-3:] == (K, 3, 3):
        return w
    raise ValueError(f"weights: expected shape (K,), (K, 3) or (K, 3, 3) with K = {K}, got {w.shape}")


def _isotropic(W):
    """Per-point scalar weights if every W_k is a multiple of I (else None). W (..., K, 3, 3)."""
    d = np.einsum("...kii->...k", W) / 3.0
    if np.allclose(W, d[..., None, None] * np.eye(3), rtol=1e-12, atol=0.0):
        return d
    return None


def _whitener(W):
    """L with W = L^T L (upper Cholesky factor), (..., K, 3, 3)."""
    return np.swapaxes(np.linalg.cholesky(W), -1, -2)


def _diagonal(W):
    """Per-axis weights (K, 3) if W (K, 3, 3) is shared and diagonal, else None."""
    if W.ndim != 3:
        return None
    d = np.einsum("kii->ki", W)
    if np.array_equal(W, np.einsum("ki,ij->kij", d, np.eye(3))):
        return d
    return None


def _normal(P, Q, L, R, X):
    """Gauss-Newton normal equations in delta coordinates, from whitened residuals.

    L: (K, 3, 3) or (S, K, 3, 3) whitener. Returns H (S, 6, 6), g (S, 6) with the step
    delta = -H^-1 g, and cost (S,) = sum e^T W e.
    """
    u = np.einsum("sij,kj->ski", R, P)  # R p_k, (S, K, 3)
    e = Q - u - X[:, None, :]
    S_, K = Q.shape[:2]
    Lb = np.broadcast_to(L, (S_, K, 3, 3))
    we = np.einsum("skij,skj->ski", Lb, e).reshape(S_, 3 * K)
    J = np.empty((S_, K, 3, 6))
    J[..., :3] = -Lb
    J[..., 3:] = np.cross(Lb, u[:, :, None, :])  # row r of L [u]x is L[r] x u
    J = J.reshape(S_, 3 * K, 6)
    Jt = np.swapaxes(J, -1, -2)
    H = Jt @ J
    g = (Jt @ we[..., None])[..., 0]
    return H, g, np.einsum("si,si->s", we, we)


def _cost(P, Q, L, R, X):
    e = Q - np.einsum("sij,kj->ski", R, P) - X[:, None, :]
    we = np.einsum("...kij,skj->ski", L, e)
    return np.einsum("ski,ski->s", we, we)


_EPS = np.zeros((3, 3, 3))
_EPS[0, 1, 2] = _EPS[1, 2, 0] = _EPS[2, 0, 1] = 1.0
_EPS[0, 2, 1] = _EPS[2, 1, 0] = _EPS[1, 0, 2] = -1.0


def _gn_batch(P, Q, w, model: _Model, R, X, prot, *, max_iter: int = 20):
    """Gauss-Newton for a large batch with shared per-axis weights, O(S) per iteration.

    P (K, 3); Q (S, K, 3); w (K, 3) per-axis weights; start R (S, 3, 3), X (S, 3), prot.
    The normal equations depend on the data only through moments that are computed once
    (u_k = R p_k, so sum_k w_kj u_k u_k^T = R (sum_k w_kj p_k p_k^T) R^T, and so on);
    each iteration then costs O(S), whatever K. For Monte Carlo batches near a known
    solution; returns R, X, prot, converged (S,) bool (non-converged samples are refit by
    the caller with :func:`_lm`).
    """
    free = model.free
    nf = int(free.sum())
    S_ = Q.shape[0]
    if nf == 0:
        return R, X, prot, np.ones(S_, dtype=bool)
    Wsum = w.sum(0)  # (3,)
    m = np.einsum("kj,kb->jb", w, P)  # m_j = sum_k w_kj p_k
    M = np.einsum("kj,kb,kd->jbd", w, P, P)  # M_j = sum_k w_kj p_k p_k^T
    c = np.einsum("kj,skj->sj", w, Q)  # sum_k w_kj q_kj
    N = np.einsum("kd,kc,skc->sdc", P, w, Q)  # N_dc = sum_k p_kd w_kc q_kc
    done = np.zeros(S_, dtype=bool)
    for _ in range(max_iter):
        Rm = np.einsum("sab,jb->sja", R, m)  # sum_k w_kj (R p_k)_a
        G = np.einsum("sbe,jef,sdf->sjbd", R, M, R)  # R M_j R^T
        Gd = np.einsum("sjjd->sjd", G)  # Gd[s, c, b] = (R M_c R^T)[c, b]
        We = c - np.einsum("sjj->sj", Rm) - Wsum * X  # sum_k W_k e_k
        RN = np.einsum("sbd,sdc->sbc", R, N)
        B = RN - np.swapaxes(Gd, -1, -2) - np.einsum("scb,sc->sbc", Rm, X)
        H = np.zeros((S_, 6, 6))
        H[:, :3, :3] = np.diag(Wsum)
        H[:, :3, 3:] = -np.einsum("jbl,sjb->sjl", _EPS, Rm)
        H[:, 3:, :3] = np.swapaxes(H[:, :3, 3:], -1, -2)
        H[:, 3:, 3:] = np.einsum("jbi,jdl,sjbd->sil", _EPS, _EPS, G)
        g = np.empty((S_, 6))
        g[:, :3] = -We
        g[:, 3:] = -np.einsum("abc,sbc->sa", _EPS, B)
        T = model.tangent(prot, R)
        Hf = (np.swapaxes(T, -1, -2) @ H @ T)[:, free][:, :, free]
        gf = np.einsum("sji,sj->si", T, g)[:, free]
        step_f = -np.linalg.solve(Hf, gf[..., None])[..., 0]
        step = np.zeros((S_, 6))
        step[:, free] = np.where(done[:, None], 0.0, step_f)
        X = X + step[:, :3]
        if model.kind == "local":
            R = rotvec_to_matrix(step[:, 3:]) @ R
        else:
            prot = prot + step[:, 3:]
            R = model.rotation(prot)
        done |= np.abs(step_f).max(-1) < 1e-13
        if done.all():
            break
    return R, X, prot, done


def _lm(P, Q, W, model: _Model, R, X, prot, *, max_iter: int = 100):
    """Levenberg-Marquardt over the free parameters of ``model``, batched over S.

    P (K, 3); Q (S, K, 3); W (K, 3, 3) or (S, K, 3, 3); R (S, 3, 3), X (S, 3), prot (S, 3).
    Returns R, X, prot, converged (S,) bool.
    """
    free = model.free
    nf = int(free.sum())
    S_ = Q.shape[0]
    if nf == 0:
        return R, X, prot, np.ones(S_, dtype=bool)
    lam = np.full(S_, 1e-9)
    done = np.zeros(S_, dtype=bool)
    L = _whitener(W)
    for _ in range(max_iter):
        H, g, cost = _normal(P, Q, L, R, X)
        T = model.tangent(prot, R)
        Hp = np.swapaxes(T, -1, -2) @ H @ T
        gp = np.einsum("sji,sj->si", T, g)
        Hf = Hp[:, free][:, :, free]
        gf = gp[:, free]
        diag = np.einsum("sii->si", Hf)
        A = Hf + (lam[:, None] * np.maximum(diag, 1e-30))[..., None] * np.eye(nf)
        step_f = -np.linalg.solve(A, gf[..., None])[..., 0]
        step = np.zeros((S_, 6))
        step[:, free] = step_f
        if model.kind == "local":
            Xn = X + step[:, :3]
            Rn = rotvec_to_matrix(step[:, 3:]) @ R
            pn = prot
        else:
            Xn = X + step[:, :3]
            pn = prot + step[:, 3:]
            Rn = model.rotation(pn)
        cn = _cost(P, Q, L, Rn, Xn)
        # converged: the step is below rounding (m, rad) or would lower the cost by a
        # negligible fraction (predicted decrease -g^T step of the quadratic model)
        pred = -np.einsum("si,si->s", gf, step_f)
        small = (np.abs(step).max(-1) < 1e-12) | (pred <= 1e-15 * cost) | ((cn >= cost) & (pred <= 1e-9 * cost))
        accept = ((cn <= cost) | small) & ~done
        R = np.where(accept[:, None, None], Rn, R)
        X = np.where(accept[:, None], Xn, X)
        prot = np.where(accept[:, None], pn, prot)
        lam = np.where(accept, np.maximum(lam / 10, 1e-12), lam * 10)
        done |= (accept & small) | (lam > 1e12)
        if done.all():
            break
    if model.kind == "local":  # re-orthonormalise after many small updates
        U_, _, Vt = np.linalg.svd(R)
        R = U_ @ Vt
    return R, X, prot, done


def solve_rigid(P, Q, weights=None, *, lock=None, start=None, reference=None):
    """Weighted least-squares rigid transform Q ~ R P + X, proper rotation, optional locks.

    P: (K, 3) source points; Q: (..., K, 3) target points (one set or a batch S).
    weights: None (equal), (K,) per point, (K, 3) per axis (target-frame axes) or
      (K, 3, 3) information matrices (inverse point covariances), 1/m^2; may lead with S.
    lock: {dof: value} (see :data:`DOF`; m, rad). start: optional (R, X) to start from
      (else weighted Kabsch). reference: (3,) Euler angles choosing the branch of an
      Euler-locked fit (default the locked values, then 0).
    Returns R (..., 3, 3) with det +1 and X (..., 3) m.

    Isotropic weights and no lock: closed form (weighted Kabsch). Otherwise Kabsch then
    Levenberg-Marquardt on the weighted problem.
    """
    P = np.asarray(P, dtype=float)
    Q = np.asarray(Q, dtype=float)
    single = Q.ndim == 2
    Qb = Q[None] if single else Q.reshape(-1, *Q.shape[-2:])
    K = P.shape[0]
    W = _as_info(weights, K)
    if W.ndim == 4 and not single:
        W = W.reshape(-1, K, 3, 3)
    model = _model(lock)
    R, X = _start(P, Qb, W, model, start)
    prot = None
    if model.kind != "local" or model.fixed.any() or _isotropic(W) is None:
        model, R, X, prot = _constrain(model, R, X, reference)
        w = _diagonal(W)
        if Qb.shape[0] >= 64 and w is not None:  # a large batch: moment-based Gauss-Newton
            R, X, prot, ok = _gn_batch(P, Qb, w, model, R, X, prot)
            if not ok.all():
                bad = ~ok
                R[bad], X[bad], prot[bad], _ = _lm(P, Qb[bad], W, model, R[bad], X[bad], prot[bad])
        else:
            R, X, prot, _ = _lm(P, Qb, W, model, R, X, prot)
        _check_euler(model, prot)
    if single:
        return R[0], X[0]
    return R.reshape(Q.shape[:-2] + (3, 3)), X.reshape(Q.shape[:-2] + (3,))


def _start(P, Qb, W, model, start):
    if start is not None:
        R0, X0 = (np.asarray(a, dtype=float) for a in start)
        S_ = Qb.shape[0]
        return np.broadcast_to(R0, (S_, 3, 3)).copy(), np.broadcast_to(X0, (S_, 3)).copy()
    w_iso = np.einsum("...kii->...k", W) / 3.0
    return rigid_fit(np.broadcast_to(P, Qb.shape), Qb, np.broadcast_to(w_iso, Qb.shape[:-1]))


def _constrain(model, R, X, reference):
    """Impose the locked values on a start (R, X) (S leading).

    Returns (model, R, X, prot): the model may hold phi as well when theta is locked near
    0 (only phi + psi is determined there: phi is held at the start's value, psi fitted).
    """
    ref = np.zeros(3) if reference is None else np.asarray(reference, dtype=float).copy()
    if model.kind == "euler":
        ref = np.where(model.fixed[3:], model.values[3:], ref)
    prot = model.params(R, ref)
    X = np.where(model.fixed[:3], model.values[:3], X)
    if model.kind != "local":
        prot = np.where(model.fixed[3:], model.values[3:], prot)
        if model.kind == "euler" and model.fixed[4] and abs(np.sin(model.values[4])) < EULER_LOCK_MIN_SIN:
            if model.user_phi_psi:
                raise InputError(
                    f"lock theta = {model.values[4]:.3g} with phi/psi: ill-defined, near theta = 0 only "
                    f"phi + psi exists; lock rz (rotation about the {{F}} z axis) instead"
                )
            fixed = model.fixed.copy()
            values = model.values.copy()
            fixed[3] = True
            values[3] = float(np.mean(prot[..., 0]))
            prot = prot.copy()
            prot[..., 0] = values[3]
            model = _Model(model.kind, fixed, values, False)
        R = model.rotation(prot)
    return model, R, X, prot


def _check_euler(model, prot):
    """A user lock of phi or psi is only meaningful away from theta = 0."""
    if not model.user_phi_psi or prot is None:
        return
    th = np.asarray(prot)[..., 1]
    if np.any(np.abs(np.sin(th)) < EULER_LOCK_MIN_SIN):
        raise InputError(
            f"lock phi/psi: ill-defined near theta = 0 (fitted theta = {float(np.min(np.abs(th))):.3g} rad, "
            f"|sin(theta)| < {EULER_LOCK_MIN_SIN}): only phi + psi exists there; lock rz (rotation "
            f"about the {{F}} z axis) instead, or lock theta"
        )


# ---------------------------------------------------------------------------
# Covariance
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

    P: (K, 3) source points; R (3, 3), X (3,) the fit; weights as in :func:`solve_rigid`
    (the inverse point covariances, 1/m^2); scale: variance factor (s0^2 when the weights
    are relative). Returns (6, 6) in :data:`COVARIANCE_ORDER` ({F} frame, m and rad);
    locked directions have zero variance.
    """
    P = np.asarray(P, dtype=float)
    model = _model(lock)
    if model.kind != "local":
        ref = small_euler313(R) if model.kind == "euler" else None
        model, _, _, pr = _constrain(model, R[None], X[None], ref)
        prot = pr[0] if prot is None else prot
    W = _as_info(weights, P.shape[0])
    return _covariance(P, R, X, W, model, prot, scale)[0]


def _covariance(P, R, X, W, model, prot, scale):
    """Returns (cov6 (6, 6), cov_free (n, n), J (K, 3, n), T (6, 6))."""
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
    model = _model(lock)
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
        worst = int(np.nanargmax(np.where(np.isfinite(fit.normalized), fit.normalized, -np.inf)))
        idx = np.flatnonzero(keep)[worst]
        trial = keep.copy()
        trial[idx] = False
        if trial.sum() < 3:
            notes.append(f"not rejecting {names[idx]!r}: fewer than 3 points would remain")
            break
        cn = condition_number(P[trial])
        if not cn <= max_condition:
            notes.append(f"not rejecting {names[idx]!r}: the remaining points would be nearly collinear (condition number {cn:.3g})")
            break
        rejected.append(names[idx])
        at_rejection[names[idx]] = (float(fit.distance[worst]), float(fit.normalized[worst]))
        keep = trial
    return _replace(fit, rejected=tuple(rejected), notes=tuple(notes), rejected_at=at_rejection)


def _replace(fit, **kw):
    import dataclasses

    return dataclasses.replace(fit, **kw)


def _fit_once(names, P, Q, cov, nominal_cov, lock, k, max_condition, reference) -> Fit:
    K = len(names)
    if K < 3:
        raise InputError(f"only {K} points ({', '.join(names) or 'none'}): a rigid fit needs at least 3 common points")
    cn = condition_number(P)
    if not cn <= max_condition:
        raise InputError(
            f"points {', '.join(names)} are {'collinear' if not np.isfinite(cn) else 'nearly collinear'} "
            f"(condition number {cn:.3g} > {max_condition:.3g}): the rotation about their line is not determined"
        )
    model = _model(lock)
    if cov is None:
        W = np.broadcast_to(np.eye(3), (K, 3, 3))
    else:
        C = np.array(cov, dtype=float)
        if nominal_cov is not None:
            R0, _ = rigid_fit(P, Q, 1.0 / np.einsum("kii->k", C))
            C = C + R0 @ nominal_cov @ R0.T
        W = np.linalg.inv(C)
    R, X = _start(P, Q[None], W, model, None)
    prot = None
    if model.kind != "local" or model.fixed.any() or _isotropic(W) is None:
        ref = reference
        if model.kind == "euler" and ref is None:
            ref = small_euler313(R[0])
        model, R, X, prot = _constrain(model, R, X, ref)
        R, X, prot, _ = _lm(P, Q[None], W, model, R, X, prot)
        _check_euler(model, prot)
        prot = prot[0]
    R, X = R[0], X[0]
    fitted = P @ R.T + X
    e = Q - fitted
    dist = np.linalg.norm(e, axis=-1)
    dof = 3 * K - model.n_free
    ssr = float(np.einsum("ki,kij,kj->", e, W, e))
    if cov is None:
        s02 = ssr / dof if dof > 0 else float("nan")
        scale = s02 if dof > 0 else 0.0
        vf = s02
    else:
        scale = 1.0
        vf = ssr / dof if dof > 0 else float("nan")
    cov6, Cf, Jf, _ = _covariance(P, R, X, W, model, prot, 1.0)
    z = _scores(e, W, Jf, Cf, ssr, dof, relative=cov is None)
    cov6 = cov6 * scale
    flagged = tuple(n for n, s in zip(names, z) if np.isfinite(s) and s > k)
    return Fit(
        names=tuple(names), nominal=P, measured=Q, R=R, X=X, residual=e, distance=dist,
        rms=float(np.sqrt(np.mean(dist**2))), max=float(dist.max()), covariance=cov6,
        sigma_source="residuals" if cov is None else "file", variance_factor=vf, dof=dof,
        normalized=z, flagged=flagged, rejected=(), k=float(k),
        lock={n: float(v) for n, v in (lock or {}).items()}, condition=cn,
        point_cov=None if cov is None else np.linalg.inv(W),
        angles=None if model.kind != "euler" else _wrap_angles(prot),
    )


def _wrap_angles(a):
    a = np.array(a, dtype=float)
    a[0], a[2] = _wrap(a[0]), _wrap(a[2])
    return a


def _scores(e, W, Jf, Cf, ssr, dof, *, relative):
    """Sigma-equivalent outlier scores of each point's residual (leverage accounted for).

    e (K, 3) residuals; W (K, 3, 3) weights (unit when relative); Jf (K, 3, n), Cf (n, n)
    = (J^T W J)^-1. The residual's covariance is C_k = W_k^-1 - J_k Cf J_k^T (times s0^2).
    Known sigmas: t^2 = e^T C^+ e ~ chi2(r). Relative weights: s0 from the other points,
    t^2 / (r s_(k)^2) ~ F(r, dof - r). The score is the normal quantile with the same
    two-sided tail probability (a "3 sigma" score is as unlikely as a 3-sigma deviation).
    """
    Ck = np.linalg.inv(W) - np.einsum("kia,ab,kjb->kij", Jf, Cf, Jf)
    ev, V = np.linalg.eigh(Ck)  # (K, 3), (K, 3, 3)
    good = ev > 1e-9 * np.maximum(ev.max(-1, keepdims=True), 1e-300)
    r = good.sum(-1)
    proj = np.einsum("kji,kj->ki", V, e)  # residual in the eigenbasis of C_k
    t2 = np.where(good, proj**2 / np.where(good, ev, 1.0), 0.0).sum(-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        if not relative:
            p = special.chdtrc(r, t2)
        else:
            d2 = dof - r
            rest = (ssr - t2) / d2
            F = (t2 / np.maximum(r, 1)) / rest
            p = np.where(rest > 1e-30 * max(ssr, 1e-300), special.fdtrc(r, np.maximum(d2, 1), F),
                         np.where(t2 <= 1e-30, 1.0, 0.0))
            p = np.where(d2 > 0, p, np.nan)
    z = np.where(p < 1.0, -special.ndtri(np.maximum(p / 2.0, 1e-300)), 0.0)
    return np.where((r > 0) & np.isfinite(p), z, np.nan)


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
    model = _model(f.lock)
    K = len(f.names)
    W = np.broadcast_to(np.eye(3), (K, 3, 3)) if f.point_cov is None else np.linalg.inv(f.point_cov)
    prot = None
    if model.kind != "local":
        ref = small_euler313(f.R) if model.kind == "euler" else None
        model, _, _, pr = _constrain(model, f.R[None], f.X[None], ref)
        prot = pr[0]
    _, Cf, Jf, T = _covariance(f.nominal, f.R, f.X, W, model, prot, 1.0)
    # the data move with the registration: dq_k = x2 - [q_k]x a2 (delta2 of T -> F)
    M = np.zeros((K, 3, 6))
    M[:, :, :3] = np.eye(3)
    M[:, :, 3:] = -skew(f.measured)
    if Jf.shape[-1]:
        dp = -Cf @ np.einsum("kia,kij,kjb->ab", Jf, W, M)  # (n, 6)
        G = T[:, model.free] @ dp
    else:
        G = np.zeros((6, 6))
    return _replace(f, covariance=f.covariance + G @ reg.covariance @ G.T)
