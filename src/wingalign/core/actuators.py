"""Axis forces and motor torques of the positioners (the paper's Eq. 22, 26; SPEC.md).

For positioner i, with h the force of its end-effector on the wing in the positioner's
axes, a = j'' and v = j' its joint accelerations and speeds (all (T, N, 3)):

    N_x = (m1 + m2 + m3) g0 + h_z + m3 a_z          normal load on the x rails
    N_y = (m2 + m3) g0 + h_z + m3 a_z               normal load on the y rails
    F_x = (m1 + m2 + m3) a_x + h_x + mu_x sign(v_x) N_x
    F_y = (m2 + m3) a_y + h_y + mu_y sign(v_y) N_y
    F_z = m3 a_z + h_z + m3 g0 + mu_z sign(v_z) sqrt(h_x^2 + h_y^2)

    tau = (l eta / 2 pi) F + (2 pi / (l eta)) J a        (motor torque, N m)

sign(v) is 0 for |v| <= SPEED_DEADBAND (so there is no friction at rest).
"""
from __future__ import annotations

import numpy as np

__all__ = ["SPEED_DEADBAND", "axis_forces", "friction_sign", "motor_torques", "motor_speeds", "screw_ratio"]

#: speeds at or below this (m/s) count as standstill for Coulomb friction
SPEED_DEADBAND = 1e-12


def friction_sign(v):
    """sign(v) of the Coulomb terms, 0 at standstill (|v| <= SPEED_DEADBAND); v any shape, m/s."""
    return np.where(np.abs(v) > SPEED_DEADBAND, np.sign(v), 0.0)


def axis_forces(cell, h, velocity, acceleration, *, friction: bool = True) -> np.ndarray:
    """Axial force F of every axis, (T, N, 3), N.

    h: (T, N, 3) force of each end-effector on the wing, positioner axes, N.
    velocity, acceleration: (T, N, 3) joint speeds m/s and accelerations m/s^2.
    friction: include the Coulomb terms (keyword only).
    """
    m1, m2, m3 = cell.masses[:, 0], cell.masses[:, 1], cell.masses[:, 2]
    g0 = cell.gravity
    a, v = acceleration, velocity
    hx, hy, hz = h[..., 0], h[..., 1], h[..., 2]
    m123, m23 = m1 + m2 + m3, m2 + m3
    F = np.empty(np.broadcast_shapes(h.shape, a.shape))
    F[..., 0] = m123 * a[..., 0] + hx
    F[..., 1] = m23 * a[..., 1] + hy
    F[..., 2] = m3 * a[..., 2] + hz + m3 * g0
    if friction:
        mu = cell.friction
        Nx = m123 * g0 + hz + m3 * a[..., 2]
        Ny = m23 * g0 + hz + m3 * a[..., 2]
        F[..., 0] += mu[:, 0] * friction_sign(v[..., 0]) * Nx
        F[..., 1] += mu[:, 1] * friction_sign(v[..., 1]) * Ny
        F[..., 2] += mu[:, 2] * friction_sign(v[..., 2]) * np.hypot(hx, hy)
    return F


def screw_ratio(cell) -> np.ndarray:
    """l eta / 2 pi: (N, 3) metres of axis travel per radian of motor, m/rad."""
    return cell.lead * cell.reduction / (2.0 * np.pi)


def motor_torques(cell, F, acceleration) -> np.ndarray:
    """Motor torque tau = (l eta / 2 pi) F + (2 pi / (l eta)) J a: (T, N, 3), N m.

    F: (T, N, 3) axial forces, N. acceleration: (T, N, 3) joint accelerations, m/s^2.
    """
    k = screw_ratio(cell)
    return k * F + cell.rotor_inertia / k * acceleration


def motor_speeds(cell, velocity) -> np.ndarray:
    """Motor shaft speed of joint speeds: (T, N, 3) rad/s from (T, N, 3) m/s."""
    return velocity / screw_ratio(cell)
