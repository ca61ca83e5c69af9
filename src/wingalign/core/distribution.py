"""Force distribution over the redundant end-effectors (the paper's Eq. 24, 25).

General solution of W F = P:  F = W+ P + (I - W+ W) e, with the minimum-norm right
inverse W+ = W^T (W W^T)^-1 (erratum 1 of SPEC.md: the paper's (W^T W)^-1 W^T does not
exist). The second term lies in the null space of W: internal forces that squeeze or
stretch the wing without moving it. The paper takes e = 0.

Shapes: W (6, 3N); P (T, 6); F (T, N, 3) or flat (T, 3N), positioner-major, in {M}.
"""
from __future__ import annotations

import numpy as np

__all__ = ["pseudoinverse", "null_space", "min_norm_forces", "internal_part", "internal_magnitude", "distribute"]


def pseudoinverse(W) -> np.ndarray:
    """W+ = W^T (W W^T)^-1: (3N, 6). Raises ValueError if W has rank < 6."""
    W = np.asarray(W, dtype=float)
    G = W @ W.T
    if np.linalg.matrix_rank(G) < 6:
        raise ValueError("W has rank < 6 (collinear attachment points): no force distribution exists")
    return np.linalg.solve(G, W).T


def null_space(W) -> np.ndarray:
    """Orthonormal basis of the internal-force directions, null(W): (3N, 3N - 6)."""
    W = np.asarray(W, dtype=float)
    _, s, Vt = np.linalg.svd(W)
    return Vt[6:].T


def min_norm_forces(W, P) -> np.ndarray:
    """F = W+ P, the least-norm contact forces. P: (..., 6). Returns (..., N, 3) in {M}, N."""
    Wp = pseudoinverse(W)
    P = np.asarray(P, dtype=float)
    F = P @ Wp.T
    return F.reshape(P.shape[:-1] + (-1, 3))


def internal_part(W, F) -> np.ndarray:
    """(I - W+ W) F = F - W+ (W F): the null-space (internal) part of contact forces.

    F: (..., N, 3) in {M}. Returns the same shape, N. O(N) per sample (two products with
    6 x 3N matrices, never the 3N x 3N projector or the null-space basis).
    """
    F = np.asarray(F, dtype=float)
    W = np.asarray(W, dtype=float)
    flat = F.reshape(F.shape[:-2] + (-1,))
    return (flat - (flat @ W.T) @ pseudoinverse(W).T).reshape(F.shape)


def internal_magnitude(W, F) -> np.ndarray:
    """|(I - W+ W) F|: (...,) Euclidean norm of the internal part over all 3N components, N.

    O(N) per sample (see :func:`internal_part`). For the minimum-norm forces F = W+ P it
    is zero up to round-off.
    """
    F = np.asarray(F, dtype=float)
    part = internal_part(W, F)
    return np.linalg.norm(part.reshape(F.shape[:-2] + (-1,)), axis=-1)


def distribute(W, P, e=None) -> np.ndarray:
    """The general solution F = W+ P + (I - W+ W) e.

    P: (..., 6). e: None (0, the paper's choice) or (..., 3N) / (..., N, 3) free vector.
    Returns (..., N, 3) in {M}, N.
    """
    F = min_norm_forces(W, P)
    if e is None:
        return F
    e = np.asarray(e, dtype=float)
    if e.ndim >= 2 and e.shape[-2:] == F.shape[-2:]:
        e = e.reshape(e.shape[:-2] + (-1,))
    return F + internal_part(W, e.reshape(F.shape))
