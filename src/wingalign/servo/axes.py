"""Axis model and drive gains of the servo simulation.

Each of the 3N axes is a motor (rotor inertia J) driving a carriage through a ball screw
(lead l, reduction eta); the drive is a cascaded position P + velocity PI loop. This
module gives the inertia each axis sees and the drive gains: the cell's, or tuned from
the inertia for a stated bandwidth (:func:`tune_gains`).

Arrays are (N, 3) = (positioner, axis), SI units.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.actuators import screw_ratio
from wingalign.model.errors import InputError

__all__ = ["ServoError", "Gains", "axis_inertia", "tune_gains", "resolve_gains", "check_gains", "TUNING_DAMPING", "TUNING_INTEGRAL"]

#: damping ratio zeta of the tuned axis (position P + velocity P part)
TUNING_DAMPING = 1.0
#: integral gain of :func:`tune_gains` as a fraction of M w^2
TUNING_INTEGRAL = 0.1


class ServoError(InputError):
    """Servo settings that cannot be simulated (names the setting and the value)."""


def axis_inertia(cell, *, load: bool = True) -> np.ndarray:
    """Inertia seen by each axis, as a mass along the axis: (N, 3) kg.

    M = carriage mass (x: m1+m2+m3, y: m2+m3, z: m3) + J (2 pi / (l eta))^2 (the rotor),
    plus, with ``load``, the wing's share m_B / N (the wing moves with every axis).
    """
    m = cell.masses
    carriage = np.stack([m.sum(1), m[:, 1] + m[:, 2], m[:, 2]], axis=1)
    k = screw_ratio(cell)
    M = carriage + cell.rotor_inertia / k**2
    if load:
        M = M + cell.mass / cell.n
    return M


@dataclass(frozen=True)
class Gains:
    """Drive gains, (N, 3) each: kp position loop 1/s, kv velocity loop N s/m, ki
    velocity-loop integral N/m (force per metre of integrated speed error)."""

    kp: np.ndarray
    kv: np.ndarray
    ki: np.ndarray

    def scaled(self, fkp, fkv, fki) -> "Gains":
        return Gains(self.kp * fkp, self.kv * fkv, self.ki * fki)


def tune_gains(
    cell,
    bandwidth: float | None = None,
    *,
    load: bool = True,
    damping: float = TUNING_DAMPING,
    integral: float = TUNING_INTEGRAL,
    period: float | None = None,
) -> Gains:
    """Gains from the axis inertia for a stated bandwidth.

    bandwidth: f_b in Hz (default the cell's ``servo.bandwidth``). With M from
    :func:`axis_inertia` (``load``: with the wing's share), w = 2 pi f_b, zeta = damping
    and a = integral:

        kv = 2 zeta M w,   kp = w / (2 zeta),   ki = a M w^2

    so that without the integral the axis is the second-order M x'' + kv x' + kv kp x =
    kv kp x_ref with natural frequency w and damping ratio zeta (zeta = 1: critically
    damped). Position P + velocity P is passive: the coupled axes stay stable whatever the
    wing's inertia looks like from each axis; the slow integral keeps them stable while
    the true inertia along any motion is below 4 zeta^2 (1 + a) / a times M (Routh; 44
    for the defaults; the paper cell's coupled inertia spans 0.70 .. 16.7 M).
    The sampled velocity loop needs kv Ts / m_axis <= 1 (m_axis the axis's own inertia,
    Ts the servo period; a free mass under backward-difference speed feedback is unstable
    beyond 2): a bandwidth that breaks it raises ServoError naming the axis and the largest
    bandwidth that fits. Returns :class:`Gains`.
    """
    fb = cell.servo.bandwidth if bandwidth is None else float(bandwidth)
    if not np.isfinite(fb) or fb <= 0:
        raise ServoError(f"tune_gains: bandwidth = {bandwidth!r} Hz must be positive")
    if not damping > 0 or not integral >= 0:
        raise ServoError(f"tune_gains: damping = {damping!r} must be > 0 and integral = {integral!r} >= 0")
    M = axis_inertia(cell, load=load)
    w = 2 * np.pi * fb
    kv = 2 * damping * M * w
    Ts = cell.servo.period if period is None else float(period)
    _check_sampled_velocity_loop(cell, fb, kv, M, damping, Ts)
    return Gains(kp=np.full_like(M, w / (2 * damping)), kv=kv, ki=integral * M * w**2)


def _check_sampled_velocity_loop(cell, fb, kv, M, damping, Ts) -> None:
    """Raise ServoError if kv Ts / m_axis > 1 on any axis (see :func:`tune_gains`)."""
    own = axis_inertia(cell, load=False)
    g = kv * Ts / own
    if (g > 1.0).any():
        i, k = np.unravel_index(np.argmax(g), g.shape)
        fmax = (own / (2 * damping * M * Ts) / (2 * np.pi)).min()
        raise ServoError(
            f"servo.bandwidth = {fb:g} Hz is too high for the servo period {Ts:g} s: axis {cell.names[i]}.{'xyz'[k]} "
            f"would get kv Ts / m = {g[i, k]:.2f} > 1 (the sampled velocity loop goes unstable near 2); "
            f"the largest bandwidth that fits every axis is {fmax:.3g} Hz"
        )


def resolve_gains(cell, gains: Gains | None = None) -> Gains:
    """The gains used: ``gains`` if given, else the cell's, each NaN one tuned."""
    if gains is not None:
        return Gains(*(np.broadcast_to(np.asarray(g, dtype=float), (cell.n, 3)).copy() for g in (gains.kp, gains.kv, gains.ki)))
    tuned = tune_gains(cell)
    s = cell.servo
    pick = lambda c, t: np.where(np.isnan(c), t, c)  # noqa: E731
    return Gains(pick(s.kp, tuned.kp), pick(s.kv, tuned.kv), pick(s.ki, tuned.ki))


def check_gains(g: Gains) -> None:
    """Raise ServoError naming the gain if any of ``g`` is not finite and >= 0."""
    for nm, arr in (("kp", g.kp), ("kv", g.kv), ("ki", g.ki)):
        if not (np.isfinite(arr).all() and (arr >= 0).all()):
            raise ServoError(f"gain {nm} = {arr.tolist()}: must be finite and >= 0")
