"""Trajectory planning of the wing posture: the paper's quintic (Eq. 14) and a geodesic path.

The planner's output is a :class:`WingMotion`: the motion of the wing frame {M} in {F}
(origin X and rotation R, with body angular velocity omega and its derivative), plus the
posture U (Euler-313) as an output format. Kinematics and dynamics use X, R, omega only.

Paths of the orientation:

* ``"euler313"`` (the paper): each Euler angle follows the quintic; omega from Eq. 19/20.
* ``"geodesic"``: R(t) = R0 exp(sigma(t) [w]x) with w = log(R0^T Rf) in {M}: the rotation
  turns about one fixed axis by the shortest arc, sigma the quintic time law; then
  omega = sigma' w and omega' = sigma'' w (constant axis).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import (
    euler313_body_omega_dot,
    euler313_rates_to_body_omega,
    euler313_to_matrix,
    matrix_to_euler313,
    matrix_to_rotvec,
    rotvec_to_matrix,
    wrap_angle,
)

__all__ = [
    "WingMotion",
    "quintic",
    "sample_times",
    "plan_move",
    "plan",
    "continuous_euler313",
    "QUINTIC_PEAK_SPEED",
    "QUINTIC_PEAK_ACCEL",
    "QUINTIC_PEAK_ACCEL_S",
    "QUINTIC_PEAK_JERK",
]

#: max |sigma'(s)| of the quintic time law, at s = 1/2 (per unit dU and 1/tf)
QUINTIC_PEAK_SPEED = 15.0 / 8.0
#: max |sigma''(s)|, at s = 1/2 -+ sqrt(3)/6 (per unit dU and 1/tf^2)
QUINTIC_PEAK_ACCEL = 10.0 / np.sqrt(3.0)
QUINTIC_PEAK_ACCEL_S = (0.5 - np.sqrt(3.0) / 6.0, 0.5 + np.sqrt(3.0) / 6.0)
#: max |sigma'''(s)|, at s = 0 and 1
QUINTIC_PEAK_JERK = 60.0


@dataclass(frozen=True)
class WingMotion:
    """Planned motion of the wing frame {M} in {F}, T samples (time leading).

    t: (T,) s. U: (T, 6) posture [px, py, pz (m), phi, theta, psi (rad)], Euler 313.
    X, Xd, Xdd: (T, 3) origin of {M} in {F}: m, m/s, m/s^2.
    R: (T, 3, 3) rotation {M} -> {F}.
    omega, omegad: (T, 3) body angular velocity and its derivative, in {M}: rad/s, rad/s^2.
    Ud, Udd: (T, 6) posture rates (Euler-angle rates for the euler313 path; for a
      geodesic path, the derivatives of the output Euler angles, undefined at theta = 0).
    """

    t: np.ndarray
    U: np.ndarray
    Ud: np.ndarray
    Udd: np.ndarray
    X: np.ndarray
    Xd: np.ndarray
    Xdd: np.ndarray
    R: np.ndarray
    omega: np.ndarray
    omegad: np.ndarray


def quintic(s):
    """The quintic time law and its derivatives in s.

    s: (...,) normalised time t / tf in [0, 1].
    Returns sigma, dsigma/ds, d2sigma/ds2: each (...,), dimensionless.
    """
    s = np.asarray(s, dtype=float)
    s2 = s * s
    sig = s2 * s * (10.0 - 15.0 * s + 6.0 * s2)
    d1 = 30.0 * s2 * (1.0 - 2.0 * s + s2)
    d2 = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2)
    return sig, d1, d2


def sample_times(duration: float, rate: float) -> np.ndarray:
    """Sample times 0 .. duration inclusive at ``rate`` Hz: (duration x rate + 1,) s."""
    n = int(round(duration * rate))
    return np.linspace(0.0, duration, n + 1)


def plan(start, target, duration: float, t, *, path: str = "euler313", angles: bool = True) -> WingMotion:
    """Quintic move of the posture from ``start`` to ``target``.

    start, target: (6,) postures (m, rad). duration: tf, s. t: (T,) s in [0, tf].
    path: "euler313" or "geodesic" (keyword only). angles=False: on the geodesic path the
    Euler-313 angles and their rates (U[:, 3:], Ud[:, 3:], Udd[:, 3:], an output format
    only: the physics uses R, omega) are not computed but NaN (the check's evaluations
    between samples use this; it saves a third of their time).
    """
    if not duration > 0:
        raise ValueError(f"plan: duration must be positive, got {duration!r}")
    U0 = np.asarray(start, dtype=float)
    Uf = np.asarray(target, dtype=float)
    t = np.asarray(t, dtype=float)
    s = t / duration
    sig, d1, d2 = quintic(s)
    dU = Uf - U0
    U = U0 + sig[:, None] * dU
    Ud = (d1 / duration)[:, None] * dU
    Udd = (d2 / duration**2)[:, None] * dU
    X, Xd, Xdd = U[:, :3], Ud[:, :3], Udd[:, :3]
    if path == "euler313":
        ang, rate, acc = U[:, 3:], Ud[:, 3:], Udd[:, 3:]
        R = euler313_to_matrix(ang)
        omega = euler313_rates_to_body_omega(ang, rate)
        omegad = euler313_body_omega_dot(ang, rate, acc)
        return WingMotion(t, U, Ud, Udd, X, Xd, Xdd, R, omega, omegad)
    if path == "geodesic":
        R0 = euler313_to_matrix(U0[3:])
        Rf = euler313_to_matrix(Uf[3:])
        w = matrix_to_rotvec(R0.T @ Rf)  # body-frame rotation vector, rad
        R = R0 @ rotvec_to_matrix(sig[:, None] * w)
        omega = (d1 / duration)[:, None] * w
        omegad = (d2 / duration**2)[:, None] * w
        if angles:
            ang, ang_d, ang_dd = _geodesic_euler313(R, t, U0[3:], Uf[3:])
        else:
            ang = ang_d = ang_dd = np.full((len(t), 3), np.nan)
        U = np.concatenate([X, ang], axis=1)
        Ud = np.concatenate([Xd, ang_d], axis=1)
        Udd = np.concatenate([Xdd, ang_dd], axis=1)
        return WingMotion(t, U, Ud, Udd, X, Xd, Xdd, R, omega, omegad)
    raise ValueError(f"plan: path must be 'euler313' or 'geodesic', got {path!r}")


def _geodesic_euler313(R, t, first, last):
    """The Euler-313 output of a sampled geodesic path (an I/O format only: the physics
    uses R, omega), shared by :func:`plan` and the compiled kernel's ``run_kernel``.

    R: (T, 3, 3) rotation {M} -> {F}. t: (T,) s. first, last: (3,) rad, the start's and
    the target's angles: ``first`` chooses the branch (see :func:`_euler_along`); the
    last sample takes ``last`` itself where it gives R[-1] (to 1e-12).
    Returns ang, ang_d, ang_dd: each (T, 3): rad, rad/s, rad/s^2 (the rates by finite
    differences, np.gradient over t; zero for a single sample).
    """
    ang = _euler_along(R, first)
    last = np.asarray(last, dtype=float)
    if np.allclose(euler313_to_matrix(last), R[-1], atol=1e-12):
        ang[-1] = last
    if len(t) > 1:
        ang_d = np.gradient(ang, t, axis=0)
        ang_dd = np.gradient(ang_d, t, axis=0)
    else:
        ang_d = np.zeros_like(ang)
        ang_dd = np.zeros_like(ang)
    return ang, ang_d, ang_dd


def _euler_along(R, first):
    """Euler angles along a sampled rotation path, continuous in time.

    R: (T, 3, 3); first: (3,) rad, the start's angles (they choose the first sample's
    branch of theta's sign and phi at a singular sample). Returns (T, 3) rad, see
    :func:`continuous_euler313`.
    """
    ref = np.broadcast_to(np.asarray(first, dtype=float), (len(R), 3))
    return continuous_euler313(matrix_to_euler313(R, reference=ref))


def continuous_euler313(angles):
    """The representation of a sampled Euler-313 path that is continuous in time.

    angles: (T, 3) rad, (phi, theta, psi) of each sample on any branch. Every rotation
    has two Euler-313 branches, (phi, theta, psi) and (phi + pi, -theta, psi + pi), plus
    2 pi turns of phi and psi. Between consecutive samples the branch is switched where
    that brings them closer (this happens where the path crosses theta = 0, where the
    branches meet: without it phi and psi would jump by pi there), then phi and psi are
    unwrapped. At a singular sample (sin(theta) = 0 to rounding) phi is arbitrary: it is
    taken from the previous sample and psi keeps phi + psi (phi - psi near theta = pi),
    so the rotation is unchanged. The first sample keeps its angles. Returns (T, 3) rad.
    """
    a = np.array(angles, dtype=float)
    if len(a) < 2:
        return a
    sing = np.abs(np.sin(a[:, 1])) < 1e-12
    sing[0] = False
    ok = np.flatnonzero(~sing)
    b = a[ok]
    if len(b) > 1:
        flipped = b[1:] + np.array([np.pi, 0.0, np.pi])
        flipped[:, 1] = -b[1:, 1]
        # the gap between samples i and i+1 does not depend on whether both are flipped,
        # so the switches are independent: a sample is flipped after an odd number of them
        odd = (np.cumsum(_branch_gap(b[:-1], flipped) < _branch_gap(b[:-1], b[1:])) % 2).astype(bool)
        b[1:][odd] = flipped[odd]
    b[:, 0] = np.unwrap(b[:, 0])
    b[:, 2] = np.unwrap(b[:, 2])
    a[ok] = b
    if sing.any():
        prev = np.maximum.accumulate(np.where(~sing, np.arange(len(a)), 0))[sing]
        i = np.flatnonzero(sing)
        up = np.cos(a[i, 1]) > 0
        keep = np.where(up, a[i, 0] + a[i, 2], a[i, 2] - a[i, 0])  # the defined combination
        phi = a[prev, 0]
        psi = np.where(up, keep - phi, keep + phi)
        a[i, 0] = phi
        a[i, 2] = a[prev, 2] + wrap_angle(psi - a[prev, 2])
    return a


def _branch_gap(a, b):
    """Squared distance of Euler angles (..., 3) with phi, psi differences wrapped."""
    d = b - a
    d[..., 0] = wrap_angle(d[..., 0])
    d[..., 2] = wrap_angle(d[..., 2])
    return (d**2).sum(-1)


def plan_move(move, rate: float | None = None) -> WingMotion:
    """Sample a cell's :class:`~wingalign.model.cell.Move` at ``rate`` Hz (default the move's)."""
    r = move.rate if rate is None else float(rate)
    if not r > 0:
        raise ValueError(f"plan_move: rate must be positive, got {rate!r}")
    t = sample_times(move.duration, r)
    return plan(move.start, move.target, move.duration, t, path=move.path)
