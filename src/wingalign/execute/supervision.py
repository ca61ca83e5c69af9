"""The planning station's own supervision of an execution, on the controller's feedback.

Independent of the controller's supervisor (which may be another vendor's): the
following error of every axis against ``servo.max_following_error``, and the internal
force of the contacts estimated from the motor torques against the supervisor's
internal-force limit. A trip sends stop.

Internal force from torques (:func:`contact_forces_from_torques`): each axis's screw force
is tau / k_s (k_s = l eta / 2 pi); the force of the end-effector on the wing along the
positioner's axes is what is left after the carriage's weight (z) and its rail friction
(the model of :mod:`wingalign.core.actuators`, with the plant's regularised sign
tanh(v / v_s) of the measured speed); inertia is neglected (the alignment moves
accelerate at mm/s^2: a few N). The forces are taken into {M} with the rotation of the
wing fitted to the joint readings (forward kinematics) and the internal part is the
null-space part |B^T F_M| of :mod:`wingalign.core.distribution`.

The least cup margin of a sample (:func:`least_cup_margin`, N) is computed from the same
estimated forces with the cup conditions of the servo supervisor and the check
(:func:`wingalign.servo.supervisor.cup_margins`: hold, press, slip, each >= 0 holds): the
smallest over every cup and condition the cell sets. It is the station's reading of the
measured state (joints, torques, speeds), not the controller's: a real controller has no
force sensor at the cups, and the plant's own least margin (``min_cup_margin``, which the
virtual controller reports) comes only at the end of the move.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core import distribution, dynamics, kinematics
from wingalign.core.actuators import screw_ratio
from wingalign.core.rotations import rz

__all__ = ["Supervision", "contact_forces_from_torques", "wing_forces_from_feedback", "internal_force_from_feedback", "least_cup_margin"]


def contact_forces_from_torques(cell, torque, speed, *, friction_speed: float = 1e-4) -> np.ndarray:
    """Estimated forces of the end-effectors on the wing, positioner axes: (..., N, 3) N.

    torque: (..., N, 3) motor torques, N m. speed: (..., N, 3) joint speeds, m/s.
    Inverts F_x = h_x + mu_x s_x N_x, F_y = h_y + mu_y s_y N_y, F_z = h_z + m3 g0 +
    mu_z s_z |h_xy| (N_x = (m1+m2+m3) g0 + h_z, N_y = (m2+m3) g0 + h_z, s = tanh(v / v_s))
    by three fixed-point sweeps (mu <= 0.1: converged to < 1e-3 of the friction).
    """
    F = np.asarray(torque, dtype=float) / screw_ratio(cell)
    s = np.tanh(np.asarray(speed, dtype=float) / friction_speed)
    m = cell.masses
    g0 = cell.gravity
    mu = cell.friction
    m123, m23, m3 = m.sum(1), m[:, 1] + m[:, 2], m[:, 2]
    h = F.copy()
    h[..., 2] = F[..., 2] - m3 * g0
    for _ in range(3):
        hz = h[..., 2]
        hx = F[..., 0] - mu[:, 0] * s[..., 0] * np.abs(m123 * g0 + hz)
        hy = F[..., 1] - mu[:, 1] * s[..., 1] * np.abs(m23 * g0 + hz)
        hz = F[..., 2] - m3 * g0 - mu[:, 2] * s[..., 2] * np.hypot(hx, hy)
        h = np.stack([hx, hy, hz], axis=-1)
    return h


def wing_forces_from_feedback(cell, joint, torque, speed) -> np.ndarray:
    """Estimated forces of the end-effectors on the wing in {M}, (..., N, 3) N, from feedback
    samples: joint (..., N, 3) m, torque (..., N, 3) N m, speed (..., N, 3) m/s (see the
    module docstring)."""
    h = contact_forces_from_torques(cell, torque, speed)
    h_F = np.einsum("nij,...nj->...ni", rz(cell.base_yaw), h)
    R = kinematics.forward_kinematics(cell, np.asarray(joint, dtype=float)).R
    return np.einsum("...ji,...nj->...ni", R, h_F)


def internal_force_from_feedback(cell, joint, torque, speed, *, B=None) -> np.ndarray:
    """Internal force (N) estimated from feedback samples: joint (..., N, 3) m, torque
    (..., N, 3) N m, speed (..., N, 3) m/s (see the module docstring); B: the null-space
    basis of the cell's W (computed if not given). Returns (...,) N."""
    F_M = wing_forces_from_feedback(cell, joint, torque, speed)
    B = distribution.null_space(dynamics.wrench_matrix(cell)) if B is None else B
    return np.linalg.norm(F_M.reshape(F_M.shape[:-2] + (-1,)) @ B, axis=-1)


def least_cup_margin(cell, F_wing) -> np.ndarray:
    """The least cup margin, N, of contact forces F_wing (..., N, 3) on the wing in {M}: the
    smallest over the cups and the conditions (hold, press, slip) of
    :func:`wingalign.servo.supervisor.cup_margins`; (...,), NaN where the cell sets no cup limit."""
    from wingalign.servo.supervisor import cup_margins

    m = np.stack(cup_margins(cell, F_wing), axis=-1)  # (..., N, 3)
    flat = m.reshape(m.shape[:-2] + (-1,))
    out = np.full(flat.shape[:-1], np.nan)
    ok = np.isfinite(flat).any(axis=-1)
    out[ok] = np.nanmin(flat[ok], axis=-1)
    return out


@dataclass
class Supervision:
    """Limits of the station's own supervision: max_following_error m, max_internal_force N
    (None: the cell's ``servo`` limits). ``check(sample)`` returns a trip reason or None."""

    cell: object
    max_following_error: float | None = None
    max_internal_force: float | None = None

    def __post_init__(self):
        s = self.cell.servo
        if self.max_following_error is None:
            self.max_following_error = float(s.max_following_error)
        if self.max_internal_force is None:
            from wingalign.servo.supervisor import internal_force_limit

            self.max_internal_force = internal_force_limit(self.cell)
        self._axes = [f"{n}.{a}" for n in self.cell.names for a in "xyz"]
        self._B = None

    def internal_forces(self, samples) -> np.ndarray:
        """Internal force estimated for each of ``samples`` (dicts with act_pos, act_torque,
        act_speed (3N,)): (K,) N."""
        return self.estimates(samples)[0]

    def estimates(self, samples) -> tuple[np.ndarray, np.ndarray]:
        """(internal force (K,) N, least cup margin (K,) N, NaN where the cell sets no cup
        limit) estimated for each of ``samples`` (dicts with act_pos, act_torque, act_speed (3N,))."""
        if not samples:
            return np.zeros(0), np.zeros(0)
        N = self.cell.n
        if self._B is None:
            self._B = distribution.null_space(dynamics.wrench_matrix(self.cell))
        get = lambda k: np.array([np.zeros(3 * N) if s.get(k) is None else s[k] for s in samples], dtype=float).reshape(-1, N, 3)  # noqa: E731
        F_M = wing_forces_from_feedback(self.cell, get("act_pos"), get("act_torque"), get("act_speed"))
        internal = np.linalg.norm(F_M.reshape(len(samples), -1) @ self._B, axis=-1)
        return internal, least_cup_margin(self.cell, F_M)

    def check(self, sample: dict) -> str | None:
        """"following_error: P1.x" or "internal_force" if a limit is broken, else None."""
        fe = np.abs(np.asarray(sample["following_error"], dtype=float))
        j = int(np.argmax(fe))
        if fe[j] > self.max_following_error:
            return f"following_error: {self._axes[j]}"
        fi = sample.get("internal_force")
        if fi is not None and np.isfinite(fi) and fi > self.max_internal_force:
            return "internal_force"
        return None
