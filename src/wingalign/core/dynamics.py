"""Newton-Euler inverse dynamics of the wing (the paper's Eq. 18, 23).

With f_i the force of end-effector i on the wing in {M} and the centre of mass c in {M}:

    m_B (X_c'' - g)                 = R sum_i f_i
    I_B omega' + omega x I_B omega  = sum_i (r_i - c) x f_i

In matrix form P = W F with F = [f_1; ...; f_N] (3N), P (6) the required wrench in
{M} about the centre of mass, W = [I3 ... I3; [r_1 - c]x ... [r_N - c]x] (6 x 3N).
W is constant while the wing is held, so everything depending on it is computed once.
"""
from __future__ import annotations

import numpy as np

from wingalign.core.rotations import skew

__all__ = ["wrench_matrix", "com_acceleration", "required_wrench", "gravity_vector"]


def gravity_vector(cell) -> np.ndarray:
    """g in {F}: (3,) m/s^2, ``[0, 0, -g0]``."""
    return np.array([0.0, 0.0, -cell.gravity])


def wrench_matrix(cell) -> np.ndarray:
    """W: (6, 3N), maps contact forces in {M} (N/m... N) to the wrench about the centre of
    mass in {M} (N; N m)."""
    rc = cell.attach - cell.com  # (N, 3)
    top = np.tile(np.eye(3), (1, cell.n))
    bottom = np.concatenate(list(skew(rc)), axis=1)
    return np.vstack([top, bottom])


def com_acceleration(cell, motion) -> np.ndarray:
    """X_c'': (T, 3) acceleration of the centre of mass in {F}, m/s^2.

    X_c = X + R c, so X_c'' = X'' + R (omega' x c + omega x (omega x c)).
    """
    c = cell.com[None]
    w, wd = motion.omega, motion.omegad
    body = np.cross(wd, c) + np.cross(w, np.cross(w, c))
    return motion.Xdd + np.einsum("tij,tj->ti", motion.R, body)


def required_wrench(cell, motion) -> np.ndarray:
    """P: (T, 6) the wrench the end-effectors must apply to the wing, in {M} about c.

    P[:, :3] = m_B R^T (X_c'' - g) (N), P[:, 3:] = I omega' + omega x I omega (N m).
    """
    acc = com_acceleration(cell, motion) - gravity_vector(cell)
    force = cell.mass * np.einsum("tji,tj->ti", motion.R, acc)
    Iw = motion.omega @ cell.inertia.T
    moment = motion.omegad @ cell.inertia.T + np.cross(motion.omega, Iw)
    return np.concatenate([force, moment], axis=1)
