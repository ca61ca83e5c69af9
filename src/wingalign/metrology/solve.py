"""The weighted least-squares rigid fit Q ~ R P + X (batched), with optional locks.

Minimises sum_k e_k^T W_k e_k, e_k = q_k - (R p_k + X), R a proper rotation. Isotropic
weights and no lock: closed form (weighted Kabsch, :func:`wingalign.core.kinematics.rigid_fit`).
Otherwise the Kabsch solution starts a Levenberg-Marquardt iteration over the free
parameters of the lock parametrisation (:mod:`wingalign.metrology.locks`); large batches
with shared per-axis weights use a moment-based Gauss-Newton whose iterations cost O(S)
whatever the number of points.

Arrays: points (K, 3) m, batches lead: (S, K, 3). SI units throughout.
"""
from __future__ import annotations

import numpy as np

from wingalign.core.kinematics import rigid_fit
from wingalign.metrology.locks import LockModel, check_euler, constrain, lock_model

__all__ = ["solve_rigid", "information_matrices", "needs_iteration", "start_posture", "refine", "levenberg_marquardt"]


# ---------------------------------------------------------------------------
# Weights
# ---------------------------------------------------------------------------


def information_matrices(weights, K):
    """Weights -> information matrices W_k (..., K, 3, 3), 1/m^2. None: identity.

    weights: (K,) per point, (K, 3) per axis or (K, 3, 3), optionally leading with S.
    """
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


def needs_iteration(model: LockModel, W) -> bool:
    """False when the weighted Kabsch solution is the answer (no lock, isotropic W (..., K, 3, 3))."""
    return model.kind != "local" or bool(model.fixed.any()) or _isotropic(W) is None


# ---------------------------------------------------------------------------
# Iterations (batched over S)
# ---------------------------------------------------------------------------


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


def _moment_normal(w, m, M, c, N, R, X):
    """Normal equations H (S, 6, 6), g (S, 6) in delta from the data moments of :func:`_gn_batch`."""
    S_ = R.shape[0]
    Wsum = w.sum(0)  # (3,)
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
    return H, g


def _gn_batch(P, Q, w, model: LockModel, R, X, prot, *, max_iter: int = 20):
    """Gauss-Newton for a large batch with shared per-axis weights, O(S) per iteration.

    P (K, 3); Q (S, K, 3); w (K, 3) per-axis weights; start R (S, 3, 3), X (S, 3), prot.
    The normal equations depend on the data only through moments that are computed once
    (u_k = R p_k, so sum_k w_kj u_k u_k^T = R (sum_k w_kj p_k p_k^T) R^T, and so on);
    each iteration then costs O(S), whatever K. For Monte Carlo batches near a known
    solution; returns R, X, prot, converged (S,) bool (non-converged samples are refit by
    the caller with :func:`levenberg_marquardt`).
    """
    free = model.free
    S_ = Q.shape[0]
    if model.n_free == 0:
        return R, X, prot, np.ones(S_, dtype=bool)
    m = np.einsum("kj,kb->jb", w, P)  # m_j = sum_k w_kj p_k
    M = np.einsum("kj,kb,kd->jbd", w, P, P)  # M_j = sum_k w_kj p_k p_k^T
    c = np.einsum("kj,skj->sj", w, Q)  # sum_k w_kj q_kj
    N = np.einsum("kd,kc,skc->sdc", P, w, Q)  # N_dc = sum_k p_kd w_kc q_kc
    done = np.zeros(S_, dtype=bool)
    for _ in range(max_iter):
        H, g = _moment_normal(w, m, M, c, N, R, X)
        Hf, gf = model.reduce(H, g, R, prot)
        step_f = -np.linalg.solve(Hf, gf[..., None])[..., 0]
        step = np.zeros((S_, 6))
        step[:, free] = np.where(done[:, None], 0.0, step_f)
        R, X, prot = model.retract(R, X, prot, step)
        done |= np.abs(step_f).max(-1) < 1e-13
        if done.all():
            break
    return R, X, prot, done


def levenberg_marquardt(P, Q, W, model: LockModel, R, X, prot, *, max_iter: int = 100):
    """Levenberg-Marquardt over the free parameters of ``model``, batched over S.

    P (K, 3); Q (S, K, 3); W (K, 3, 3) or (S, K, 3, 3); R (S, 3, 3), X (S, 3), prot (S, 3).
    Returns R, X, prot, converged (S,) bool.
    """
    free = model.free
    nf = model.n_free
    S_ = Q.shape[0]
    if nf == 0:
        return R, X, prot, np.ones(S_, dtype=bool)
    lam = np.full(S_, 1e-9)
    done = np.zeros(S_, dtype=bool)
    L = _whitener(W)
    for _ in range(max_iter):
        H, g, cost = _normal(P, Q, L, R, X)
        Hf, gf = model.reduce(H, g, R, prot)
        diag = np.einsum("sii->si", Hf)
        A = Hf + (lam[:, None] * np.maximum(diag, 1e-30))[..., None] * np.eye(nf)
        step_f = -np.linalg.solve(A, gf[..., None])[..., 0]
        step = np.zeros((S_, 6))
        step[:, free] = step_f
        Rn, Xn, pn = model.retract(R, X, prot, step)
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


# ---------------------------------------------------------------------------
# The fit
# ---------------------------------------------------------------------------


def start_posture(P, Qb, W, model, start):
    """The start of the iteration: ``start`` (R0 (3, 3), X0 (3,)) broadcast over the batch,
    or the weighted Kabsch fit with the isotropic part of W. Returns R (S, 3, 3), X (S, 3)."""
    if start is not None:
        R0, X0 = (np.asarray(a, dtype=float) for a in start)
        S_ = Qb.shape[0]
        return np.broadcast_to(R0, (S_, 3, 3)).copy(), np.broadcast_to(X0, (S_, 3)).copy()
    w_iso = np.einsum("...kii->...k", W) / 3.0
    return rigid_fit(np.broadcast_to(P, Qb.shape), Qb, np.broadcast_to(w_iso, Qb.shape[:-1]))


def refine(P, Qb, W, model: LockModel, R, X, reference):
    """Impose the locks on a start and iterate to the weighted least-squares fit.

    P (K, 3); Qb (S, K, 3); W (K, 3, 3) or (S, K, 3, 3); start R (S, 3, 3), X (S, 3);
    reference: (3,) Euler angles choosing the branch of an Euler-locked fit, or None.
    Returns (model, R, X, prot): the model as :func:`~wingalign.metrology.locks.constrain`
    leaves it, prot (S, 3) the rotation parameters. InputError for a phi/psi lock that the
    fitted theta makes ill-defined.
    """
    model, R, X, prot = constrain(model, R, X, reference)
    w = _diagonal(W)
    if Qb.shape[0] >= 64 and w is not None:  # a large batch: moment-based Gauss-Newton
        R, X, prot, ok = _gn_batch(P, Qb, w, model, R, X, prot)
        if not ok.all():
            bad = ~ok
            R[bad], X[bad], prot[bad], _ = levenberg_marquardt(P, Qb[bad], W, model, R[bad], X[bad], prot[bad])
    else:
        R, X, prot, _ = levenberg_marquardt(P, Qb, W, model, R, X, prot)
    check_euler(model, prot)
    return model, R, X, prot


def solve_rigid(P, Q, weights=None, *, lock=None, start=None, reference=None):
    """Weighted least-squares rigid transform Q ~ R P + X, proper rotation, optional locks.

    P: (K, 3) source points; Q: (..., K, 3) target points (one set or a batch S).
    weights: None (equal), (K,) per point, (K, 3) per axis (target-frame axes) or
      (K, 3, 3) information matrices (inverse point covariances), 1/m^2; may lead with S.
    lock: {dof: value} (see :data:`~wingalign.metrology.locks.DOF`; m, rad). start:
      optional (R, X) to start from (else weighted Kabsch). reference: (3,) Euler angles
      choosing the branch of an Euler-locked fit (default the locked values, then 0).
    Returns R (..., 3, 3) with det +1 and X (..., 3) m.

    Isotropic weights and no lock: closed form (weighted Kabsch). Otherwise Kabsch then
    Levenberg-Marquardt on the weighted problem.
    """
    P = np.asarray(P, dtype=float)
    Q = np.asarray(Q, dtype=float)
    single = Q.ndim == 2
    Qb = Q[None] if single else Q.reshape(-1, *Q.shape[-2:])
    K = P.shape[0]
    W = information_matrices(weights, K)
    if W.ndim == 4 and not single:
        W = W.reshape(-1, K, 3, 3)
    model = lock_model(lock)
    R, X = start_posture(P, Qb, W, model, start)
    if needs_iteration(model, W):
        model, R, X, _ = refine(P, Qb, W, model, R, X, reference)
    if single:
        return R[0], X[0]
    return R.reshape(Q.shape[:-2] + (3, 3)), X.reshape(Q.shape[:-2] + (3,))
