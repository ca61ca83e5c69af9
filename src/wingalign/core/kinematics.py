"""Kinematics of the N-PPPS mechanism: inverse (posture -> joints), Jacobian, forward.

Symbols (SPEC.md): r_i end-effector centre in {M}; q_i = R r_i + X its position in {F};
joint vector of positioner i: j_i = Rz(gamma_i)^T (q_i - b_i), along the positioner's own
x, y, z axes. Arrays are time-leading: (T, N, 3) = (time, positioner, axis).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import euler313_rate_matrix, euler313_to_matrix, matrix_to_euler313, rz, skew

__all__ = [
    "JointMotion",
    "attachment_motion",
    "to_joint",
    "from_joint",
    "inverse_kinematics",
    "joint_positions",
    "jacobian",
    "rigid_fit",
    "forward_kinematics",
    "ForwardResult",
]


@dataclass(frozen=True)
class JointMotion:
    """Joint coordinates of every axis. Each array (T, N, 3): time, positioner, axis.

    joint: j, m (positioner axes). displacement: S = j(t) - j(0), m.
    velocity: j', m/s. acceleration: j'', m/s^2.
    """

    joint: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


def attachment_motion(attach, X, Xd, Xdd, R, omega, omegad):
    """Position, velocity and acceleration of the end-effector centres in {F}.

    attach: (N, 3) r_i in {M}, m. X, Xd, Xdd: (T, 3) in {F}. R: (T, 3, 3).
    omega, omegad: (T, 3) body rates in {M}.
    Returns q, q', q'': each (T, N, 3) in {F}, m, m/s, m/s^2.
    """
    r = np.asarray(attach, dtype=float)[None]  # (1, N, 3)
    w = omega[:, None, :]
    wd = omegad[:, None, :]
    wxr = np.cross(w, r)
    body_v = wxr
    body_a = np.cross(wd, r) + np.cross(w, wxr)
    q = np.einsum("tij,tnj->tni", R, np.broadcast_to(r, body_v.shape)) + X[:, None, :]
    qd = np.einsum("tij,tnj->tni", R, body_v) + Xd[:, None, :]
    qdd = np.einsum("tij,tnj->tni", R, body_a) + Xdd[:, None, :]
    return q, qd, qdd


def to_joint(cell, q, *, vector: bool = False):
    """Cell-frame points (or vectors) in each positioner's joint axes.

    q: (..., N, 3) in {F}. vector: True for velocities/forces (no base offset).
    Returns (..., N, 3) along each positioner's x, y, z axes.
    """
    Rg = rz(cell.base_yaw)  # (N, 3, 3)
    d = q if vector else q - cell.base_origin
    return np.einsum("nji,...nj->...ni", Rg, d)


def from_joint(cell, j, *, vector: bool = False):
    """Inverse of :func:`to_joint`: joint-axis components (..., N, 3) to {F}."""
    Rg = rz(cell.base_yaw)
    q = np.einsum("nij,...nj->...ni", Rg, j)
    return q if vector else q + cell.base_origin


def inverse_kinematics(cell, motion) -> JointMotion:
    """Joint trajectories of every axis for a planned :class:`WingMotion`."""
    q, qd, qdd = attachment_motion(cell.attach, motion.X, motion.Xd, motion.Xdd, motion.R, motion.omega, motion.omegad)
    j = to_joint(cell, q)
    return JointMotion(
        joint=j,
        displacement=j - j[:1],
        velocity=to_joint(cell, qd, vector=True),
        acceleration=to_joint(cell, qdd, vector=True),
    )


def joint_positions(cell, U):
    """Joint coordinates of postures. U: (..., 6) (m, rad). Returns (..., N, 3), m."""
    U = np.asarray(U, dtype=float)
    R = euler313_to_matrix(U[..., 3:])
    q = np.einsum("...ij,nj->...ni", R, cell.attach) + U[..., None, :3]
    return to_joint(cell, q)


def jacobian(cell, U, *, joint_axes: bool = True):
    """Jacobian J with q' = J U' (3N x 6), U' = [X', phi', theta', psi'].

    U: (..., 6) postures. joint_axes: rows along each positioner's joint axes (True,
    default) or along {F} (False). Returns (..., 3N, 6); rows ordered positioner-major
    (P1 x, y, z, P2 x, ...), units m/m and m/rad.

    From q_i' = X' + R (omega x r_i) = X' - R [r_i]x E(angles) U'_ang.
    """
    U = np.asarray(U, dtype=float)
    R = euler313_to_matrix(U[..., 3:])
    E = euler313_rate_matrix(U[..., 3:])
    N = cell.n
    S = skew(cell.attach)  # (N, 3, 3)
    rot = -np.einsum("...ij,njk,...kl->...nil", R, S, E)  # (..., N, 3, 3)
    lin = np.broadcast_to(np.eye(3), rot.shape)
    J = np.concatenate([lin, rot], axis=-1)  # (..., N, 3, 6)
    if joint_axes:
        Rg = rz(cell.base_yaw)
        J = np.einsum("nji,...njk->...nik", Rg, J)
    return J.reshape(U.shape[:-1] + (3 * N, 6))


def rigid_fit(P, Q, weights=None):
    """Best rigid transform (proper rotation) with Q ~ R P + X, weighted least squares.

    P: (..., K, 3) points in the source frame; Q: (..., K, 3) in the target frame.
    weights: (..., K) non-negative point weights (default equal).
    Returns R (..., 3, 3) with det +1 and X (..., 3), by the SVD (Kabsch) solution.
    """
    P = np.asarray(P, dtype=float)
    Q = np.asarray(Q, dtype=float)
    w = np.ones(P.shape[:-1]) if weights is None else np.broadcast_to(np.asarray(weights, dtype=float), P.shape[:-1])
    ws = w.sum(-1, keepdims=True)
    pc = (w[..., None] * P).sum(-2) / ws
    qc = (w[..., None] * Q).sum(-2) / ws
    H = np.einsum("...k,...ki,...kj->...ij", w, P - pc[..., None, :], Q - qc[..., None, :])
    Uh, _, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(np.swapaxes(Vt, -1, -2) @ np.swapaxes(Uh, -1, -2)))
    d = np.where(d == 0, 1.0, d)
    D = np.zeros(H.shape)
    D[..., 0, 0] = 1.0
    D[..., 1, 1] = 1.0
    D[..., 2, 2] = d
    R = np.swapaxes(Vt, -1, -2) @ D @ np.swapaxes(Uh, -1, -2)
    X = qc - np.einsum("...ij,...j->...i", R, pc)
    return R, X


@dataclass(frozen=True)
class ForwardResult:
    """Posture from joint readings.

    U: (T, 6) posture (m, rad), Euler 313. R: (T, 3, 3). X: (T, 3) m in {F}.
    residual: (T, N) distance of each end-effector from the fitted rigid wing, m.
    rms: (T,) RMS of the residuals, m.
    """

    U: np.ndarray
    R: np.ndarray
    X: np.ndarray
    residual: np.ndarray
    rms: np.ndarray


def forward_kinematics(cell, joint, *, reference=None) -> ForwardResult:
    """Posture of the wing from the 3N joint readings: best rigid fit of r_i onto q_i.

    joint: (..., N, 3) joint coordinates, m. reference: optional (..., 3) Euler angles
    to pick phi at theta = 0 (see :func:`matrix_to_euler313`).
    """
    j = np.asarray(joint, dtype=float)
    q = from_joint(cell, j)
    R, X = rigid_fit(np.broadcast_to(cell.attach, q.shape), q)
    fit = np.einsum("...ij,nj->...ni", R, cell.attach) + X[..., None, :]
    res = np.linalg.norm(fit - q, axis=-1)
    ang = matrix_to_euler313(R, reference=reference)
    U = np.concatenate([X, ang], axis=-1)
    return ForwardResult(U=U, R=R, X=X, residual=res, rms=np.sqrt((res**2).mean(-1)))
