"""Fused compiled kernel of the inverse pipeline (numba): plan -> IK -> dynamics -> F = W+ P
-> axis forces -> motor torques, one pass over the samples.

The same mathematics as the numpy reference (:func:`wingalign.core.simulate.simulate_numpy`,
the test oracle of this module), but written per sample on scalar components, so that
nothing but the outputs and a 21 kB scratch block (in L1) touches memory:

* the time law (quintic, Eq. 14) and the orientation path ("euler313": R, omega, omega'
  from Eq. 19/20; "geodesic": R = R0 exp(sigma [w]x), omega = sigma' w);
* inverse kinematics q_i = R r_i + X and its derivatives, in each positioner's yawed
  axes (j_i = Rz(gamma_i)^T (q_i - b_i));
* the required wrench P about the centre of mass (Eq. 18/23, com anywhere, full 3x3
  inertia) and the minimum-norm distribution F = W+ P (Eq. 25); W+ is constant for a
  cell and computed once in numpy;
* the axis forces (Eq. 22, with rail and rod friction) and the motor torques (Eq. 26).

Cost is linear in the number of positioners N: every per-sample step is O(1) or O(N).
The internal (null-space) part of the contact forces, F - W+ W F, is not computed here:
F = W+ P lies in the row space of W, so its internal part is zero by construction (the
numpy reference computes it and finds round-off); the kernel writes 0. Where the
distribution is not the minimum-norm one, :func:`wingalign.core.distribution.internal_magnitude`
computes it in O(N).

All outputs of one run are views into a single preallocated float64 block (memory
linear in samples, one allocation per call). The serial path is one call of the
per-sample loop :func:`_samples`; the ``parallel=True`` driver splits the samples into one
range per thread (numba ``prange``) and runs the same loop on each. Compiled
functions are cached on disk (``cache=True``, in ``__pycache__`` next to this file); each
compiles for exactly one signature (the integer arguments are always int64, the flags
bool), so the first run compiles each function once. The functions are decorated by
``wingalign.core.compiled.njit`` (numba's, applied on first use: importing this module
starts no numba), and the serial path runs :func:`_samples` from its ahead-of-time build
where there is one (:func:`wingalign.core.compiled.call`; the same bits).

The constant inputs travel as three float64 rows whose slots are named below
(``MOVE_*``, ``BODY_*``, ``POS_*``): numba freezes module constants at compile time, so
the names cost nothing in the loop.

Public functions: :func:`run_kernel` (one move, returns a :class:`~wingalign.core.run.Run`)
and :func:`simulate_many` (many different moves at once, returns a :class:`MoveBatch`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from wingalign.core import distribution, dynamics, trajectory
from wingalign.core.actuators import SPEED_DEADBAND
from wingalign.core.compiled import call, njit, num_threads, prange
from wingalign.core.run import Run
from wingalign.model.errors import InputError
from wingalign.core.rotations import euler313_to_matrix, matrix_to_rotvec

__all__ = ["run_kernel", "simulate_many", "MoveBatch", "BATCH_OUTPUTS", "warm_up"]

#: quantities :func:`simulate_many` can return, each (M, T, N, 3)
BATCH_OUTPUTS = ("joint", "displacement", "velocity", "acceleration", "force", "torque", "contact_force")

# Slots of the move row (float64, one per move)
MOVE_DURATION = 0  # tf, s
MOVE_START = 1  # 6 slots: U0 = [X0 (m), phi, theta, psi (rad)]
MOVE_DELTA = 7  # 6 slots: Uf - U0
MOVE_R0 = 13  # 9 slots: R(U0), row-major (geodesic path only)
MOVE_AXIS_ANGLE = 22  # 3 slots: w, the geodesic's rotation vector in {M} (axis * angle, rad)
MOVE_LEN = 25

# Slots of the body row (float64)
BODY_MASS = 0  # m_B, kg
BODY_GRAVITY = 1  # g0, m/s^2
BODY_COM = 2  # 3 slots: c, the centre of mass in {M}, m
BODY_INERTIA = 5  # 9 slots: I_B about the com in {M}, row-major, kg m^2
# the friction speed deadband, m/s (an argument, not a global: numba freezes globals into
# the on-disk cache, which only notices edits of this file)
BODY_DEADBAND = 14
BODY_LEN = 15

# Slots of the positioner rows (N, POS_LEN) float64
POS_ATTACH = 0  # 3 slots: r_i, the attachment point in {M}, m
POS_BASE = 3  # 3 slots: b_i, the base origin in {F}, m
POS_COS_YAW = 6  # cos(gamma_i)
POS_SIN_YAW = 7  # sin(gamma_i)
POS_MASS_X = 8  # m1 + m2 + m3: the mass the x axis moves, kg
POS_MASS_Y = 9  # m2 + m3: the mass the y axis moves, kg
POS_MASS_Z = 10  # m3: the mass the z axis moves, kg
POS_FRICTION = 11  # 3 slots: mu of the x, y rails and of the z rod
POS_SCREW = 14  # 3 slots: k = l eta / 2 pi, the screw ratio, m/rad
POS_ROTOR_OVER_SCREW = 17  # 3 slots: J / k, rotor inertia over the screw ratio, kg m
POS_LEN = 20

# Slots of the scratch block H of _samples' pass 1: quantity `slot` of the block's sample j is
# H[slot, j] (each quantity contiguous over the block's samples)
HEAD_U = 0  # 6 slots: U, m and rad
HEAD_UD = 6  # 6 slots: U'
HEAD_UDD = 12  # 6 slots: U''
HEAD_SIGMA = 18  # 3 slots: sigma, sigma', sigma'' (the time law)
HEAD_R = 21  # 9 slots: R, row-major
HEAD_OMEGA = 30  # 3 slots: omega in {M}, rad/s
HEAD_OMEGAD = 33  # 3 slots: omega' in {M}, rad/s^2
HEAD_P = 36  # 6 slots: P, the required wrench in {M} (N, N m)
HEAD_LEN = 42
_BLOCK = 64  # samples per block: H (HEAD_LEN x _BLOCK float64) is 21 kB, in L1; 16-64 measured alike, 256 slower
#: rad: the largest Euler angle the kernel takes (its sin/cos, :func:`_cos_sin`, measured within 2 ulp to 1e7)
TRIG_REACH = 1.0e6

# numpy's error model: no zero-division checks in the loop; "contract": a * b + c may be one
# fused multiply-add (one rounding instead of two; about a tenth of the run time)
_JIT = dict(cache=True, error_model="numpy", fastmath={"contract"})


# ---------------------------------------------------------------------------
# Per-sample code
# ---------------------------------------------------------------------------


@njit(**_JIT)
def _sgn(v, deadband):
    """sign(v) with a deadband: 0 for |v| <= deadband (as actuators._sign, SPEED_DEADBAND)."""
    if v > deadband:
        return 1.0
    if v < -deadband:
        return -1.0
    return 0.0


@njit(**_JIT)
def _cos_sin(x):
    """(cos x, sin x) within 2 ulp for |x| <= TRIG_REACH, with no branch and no call, so
    that a loop of it vectorises (the C library's sincos does not): x = k pi/2 + r with
    |r| <= pi/4 (pi/2 in three parts, k pi/2 exact to far beyond TRIG_REACH), the Taylor
    series of cos r and sin r through r^16 and r^15 (truncation below 1e-17 there), then
    k mod 4 quarter turns. For |x| <= pi/4, k = 0 and r = x."""
    k = math.floor(x * 0.6366197723675814 + 0.5)  # the nearest multiple of pi/2 (int): x 2/pi
    kf = float(k)
    r = ((x - kf * 1.5707963267341256) - kf * 6.077100506303966e-11) - kf * 2.0222662487959506e-21
    z = r * r
    c = z * (1.0 / 20922789888000.0) - 1.0 / 87178291200.0  # 1/16!, 1/14!
    c = c * z + 1.0 / 479001600.0
    c = c * z - 1.0 / 3628800.0
    c = c * z + 1.0 / 40320.0
    c = c * z - 1.0 / 720.0
    c = c * z + 1.0 / 24.0
    c = c * z - 0.5
    s = z * (-1.0 / 1307674368000.0) + 1.0 / 6227020800.0  # 1/15!, 1/13!
    s = s * z - 1.0 / 39916800.0
    s = s * z + 1.0 / 362880.0
    s = s * z - 1.0 / 5040.0
    s = s * z + 1.0 / 120.0
    s = s * z - 1.0 / 6.0
    c = 1.0 + z * c
    s = r + r * z * s
    odd = (k & 1) != 0  # k mod 4 quarter turns (two's complement: also for k < 0)
    cq = s if odd else c
    sq = c if odd else s
    cq = -cq if ((k + 1) & 2) != 0 else cq  # k mod 4 = 1, 2
    sq = -sq if (k & 2) != 0 else sq  # k mod 4 = 2, 3
    return cq, sq


@njit(ahead=True, **_JIT)
def _samples(lo, hi, t, move, body, pos, Wp, geodesic, friction,
             U, Ud, Udd, R, omega, omegad, P, joint, disp, vel, acc, force, torque, hF, fM, internal):
    """Evaluate the whole pipeline at samples lo..hi-1 (times t, s) and write those rows of
    every output. The displacement reads joint[0]: sample 0 must be done first (or be in
    this range). The per-sample code is written inline in the loops on purpose: a called
    (or numba-inlined) function taking the arrays costs an atomic reference-count update
    per array per sample, which doubled the run time.

    Blocks of _BLOCK samples, in two passes. Pass 1 computes the wing's motion and the
    required wrench of the block's samples into the scratch block H (the HEAD_* slots), in
    loops that read and write nothing but t and H and have no branch and no call, so that
    LLVM vectorises them across samples (4 at a time); only the geodesic path's
    orientation (sqrt, sin, cos of the angle so far) stays one sample at a time. Pass 2
    copies each sample's values to the outputs and does the positioners, from H (still
    in L1).

    Symbols as in the paper: X (position of {M}), R (its rotation), omega and omega' (its
    angular velocity and acceleration in {M}), P the required wrench, f_n = (W+ P)_n the
    contact forces in {M}, h_n the same in {F}, j_n the joint coordinates.
    """
    deadband = body[BODY_DEADBAND]
    tf = move[MOVE_DURATION]
    inv_tf = 1.0 / tf  # (no division in the loop)
    inv_tf2 = inv_tf * inv_tf
    m_B, g0 = body[BODY_MASS], body[BODY_GRAVITY]
    c0, c1, c2 = body[BODY_COM], body[BODY_COM + 1], body[BODY_COM + 2]
    I00, I01, I02 = body[BODY_INERTIA], body[BODY_INERTIA + 1], body[BODY_INERTIA + 2]
    I10, I11, I12 = body[BODY_INERTIA + 3], body[BODY_INERTIA + 4], body[BODY_INERTIA + 5]
    I20, I21, I22 = body[BODY_INERTIA + 6], body[BODY_INERTIA + 7], body[BODY_INERTIA + 8]
    w_0, w_1, w_2 = move[MOVE_AXIS_ANGLE], move[MOVE_AXIS_ANGLE + 1], move[MOVE_AXIS_ANGLE + 2]
    Q00, Q01, Q02 = move[MOVE_R0], move[MOVE_R0 + 1], move[MOVE_R0 + 2]  # R0 (geodesic path)
    Q10, Q11, Q12 = move[MOVE_R0 + 3], move[MOVE_R0 + 4], move[MOVE_R0 + 5]
    Q20, Q21, Q22 = move[MOVE_R0 + 6], move[MOVE_R0 + 7], move[MOVE_R0 + 8]
    N = pos.shape[0]
    H = np.empty((HEAD_LEN, _BLOCK))
    for blo in range(lo, hi, _BLOCK):
        nb = min(_BLOCK, hi - blo)
        # --- pass 1a: time law (trajectory.quintic): sigma(s), s = t / tf, its time derivatives, U ---
        for j in range(nb):
            s = t[blo + j] * inv_tf
            s2 = s * s
            sigma = s2 * s * (10.0 - 15.0 * s + 6.0 * s2)
            sigma_t = 30.0 * s2 * (1.0 - 2.0 * s + s2) * inv_tf
            sigma_tt = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2) * inv_tf2
            H[HEAD_SIGMA, j] = sigma
            H[HEAD_SIGMA + 1, j] = sigma_t
            H[HEAD_SIGMA + 2, j] = sigma_tt
            for k in range(6):
                delta = move[MOVE_DELTA + k]
                H[HEAD_U + k, j] = move[MOVE_START + k] + sigma * delta
                H[HEAD_UD + k, j] = sigma_t * delta
                H[HEAD_UDD + k, j] = sigma_tt * delta
        # --- pass 1b: orientation: R, omega, omega' (in {M}) ---
        if not geodesic:
            for j in range(nb):
                phi, theta, psi = H[HEAD_U + 3, j], H[HEAD_U + 4, j], H[HEAD_U + 5, j]
                phi_d, theta_d, psi_d = H[HEAD_UD + 3, j], H[HEAD_UD + 4, j], H[HEAD_UD + 5, j]
                phi_dd, theta_dd, psi_dd = H[HEAD_UDD + 3, j], H[HEAD_UDD + 4, j], H[HEAD_UDD + 5, j]
                cos_phi, sin_phi = _cos_sin(phi)
                cos_th, sin_th = _cos_sin(theta)
                cos_psi, sin_psi = _cos_sin(psi)
                H[HEAD_R, j] = cos_psi * cos_phi - sin_psi * cos_th * sin_phi
                H[HEAD_R + 1, j] = -cos_psi * sin_phi - sin_psi * cos_th * cos_phi
                H[HEAD_R + 2, j] = sin_psi * sin_th
                H[HEAD_R + 3, j] = sin_psi * cos_phi + cos_psi * cos_th * sin_phi
                H[HEAD_R + 4, j] = -sin_psi * sin_phi + cos_psi * cos_th * cos_phi
                H[HEAD_R + 5, j] = -cos_psi * sin_th
                H[HEAD_R + 6, j] = sin_th * sin_phi
                H[HEAD_R + 7, j] = sin_th * cos_phi
                H[HEAD_R + 8, j] = cos_th
                H[HEAD_OMEGA, j] = psi_d * sin_th * sin_phi + theta_d * cos_phi
                H[HEAD_OMEGA + 1, j] = psi_d * sin_th * cos_phi - theta_d * sin_phi
                H[HEAD_OMEGA + 2, j] = psi_d * cos_th + phi_d
                H[HEAD_OMEGAD, j] = (psi_dd * sin_th * sin_phi
                                     + psi_d * (theta_d * cos_th * sin_phi + phi_d * sin_th * cos_phi)
                                     + theta_dd * cos_phi - theta_d * phi_d * sin_phi)
                H[HEAD_OMEGAD + 1, j] = (psi_dd * sin_th * cos_phi
                                         + psi_d * (theta_d * cos_th * cos_phi - phi_d * sin_th * sin_phi)
                                         - theta_dd * sin_phi - theta_d * phi_d * cos_phi)
                H[HEAD_OMEGAD + 2, j] = psi_dd * cos_th - psi_d * theta_d * sin_th + phi_dd
        else:
            for j in range(nb):
                sigma, sigma_t, sigma_tt = H[HEAD_SIGMA, j], H[HEAD_SIGMA + 1, j], H[HEAD_SIGMA + 2, j]
                a0, a1, a2 = sigma * w_0, sigma * w_1, sigma * w_2  # the rotation vector so far
                angle = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
                if angle < 1e-8:
                    sin_over = 1.0 - angle**2 / 6  # sin(a) / a
                    vers_over = 0.5 - angle**2 / 24  # (1 - cos a) / a^2
                else:
                    sin_over = math.sin(angle) / angle
                    vers_over = (1 - math.cos(angle)) / angle**2
                # exp([a]x) = I + sin_over [a]x + vers_over [a]x^2, with [a]x^2 = a a^T - |a|^2 I
                K00 = -(a1 * a1 + a2 * a2)
                K11 = -(a0 * a0 + a2 * a2)
                K22 = -(a0 * a0 + a1 * a1)
                K01 = a0 * a1
                K02 = a0 * a2
                K12 = a1 * a2
                E00 = 1.0 + vers_over * K00
                E01 = -sin_over * a2 + vers_over * K01
                E02 = sin_over * a1 + vers_over * K02
                E10 = sin_over * a2 + vers_over * K01
                E11 = 1.0 + vers_over * K11
                E12 = -sin_over * a0 + vers_over * K12
                E20 = -sin_over * a1 + vers_over * K02
                E21 = sin_over * a0 + vers_over * K12
                E22 = 1.0 + vers_over * K22
                H[HEAD_R, j] = Q00 * E00 + Q01 * E10 + Q02 * E20
                H[HEAD_R + 1, j] = Q00 * E01 + Q01 * E11 + Q02 * E21
                H[HEAD_R + 2, j] = Q00 * E02 + Q01 * E12 + Q02 * E22
                H[HEAD_R + 3, j] = Q10 * E00 + Q11 * E10 + Q12 * E20
                H[HEAD_R + 4, j] = Q10 * E01 + Q11 * E11 + Q12 * E21
                H[HEAD_R + 5, j] = Q10 * E02 + Q11 * E12 + Q12 * E22
                H[HEAD_R + 6, j] = Q20 * E00 + Q21 * E10 + Q22 * E20
                H[HEAD_R + 7, j] = Q20 * E01 + Q21 * E11 + Q22 * E21
                H[HEAD_R + 8, j] = Q20 * E02 + Q21 * E12 + Q22 * E22
                H[HEAD_OMEGA, j], H[HEAD_OMEGA + 1, j], H[HEAD_OMEGA + 2, j] = sigma_t * w_0, sigma_t * w_1, sigma_t * w_2
                H[HEAD_OMEGAD, j], H[HEAD_OMEGAD + 1, j] = sigma_tt * w_0, sigma_tt * w_1
                H[HEAD_OMEGAD + 2, j] = sigma_tt * w_2
        # --- pass 1c: required wrench P about the centre of mass, in {M} (dynamics.required_wrench) ---
        for j in range(nb):
            R00, R01, R02 = H[HEAD_R, j], H[HEAD_R + 1, j], H[HEAD_R + 2, j]
            R10, R11, R12 = H[HEAD_R + 3, j], H[HEAD_R + 4, j], H[HEAD_R + 5, j]
            R20, R21, R22 = H[HEAD_R + 6, j], H[HEAD_R + 7, j], H[HEAD_R + 8, j]
            w0, w1, w2 = H[HEAD_OMEGA, j], H[HEAD_OMEGA + 1, j], H[HEAD_OMEGA + 2, j]
            wd0, wd1, wd2 = H[HEAD_OMEGAD, j], H[HEAD_OMEGAD + 1, j], H[HEAD_OMEGAD + 2, j]
            wc0 = w1 * c2 - w2 * c1  # omega x c
            wc1 = w2 * c0 - w0 * c2
            wc2 = w0 * c1 - w1 * c0
            b0 = (wd1 * c2 - wd2 * c1) + (w1 * wc2 - w2 * wc1)  # omega' x c + omega x (omega x c)
            b1 = (wd2 * c0 - wd0 * c2) + (w2 * wc0 - w0 * wc2)
            b2 = (wd0 * c1 - wd1 * c0) + (w0 * wc1 - w1 * wc0)
            ac0 = H[HEAD_UDD, j] + (R00 * b0 + R01 * b1 + R02 * b2)  # acceleration of the com plus g, in {F}
            ac1 = H[HEAD_UDD + 1, j] + (R10 * b0 + R11 * b1 + R12 * b2)
            ac2 = H[HEAD_UDD + 2, j] + (R20 * b0 + R21 * b1 + R22 * b2) + g0
            H[HEAD_P, j] = m_B * (R00 * ac0 + R10 * ac1 + R20 * ac2)
            H[HEAD_P + 1, j] = m_B * (R01 * ac0 + R11 * ac1 + R21 * ac2)
            H[HEAD_P + 2, j] = m_B * (R02 * ac0 + R12 * ac1 + R22 * ac2)
            Iw0 = I00 * w0 + I01 * w1 + I02 * w2
            Iw1 = I10 * w0 + I11 * w1 + I12 * w2
            Iw2 = I20 * w0 + I21 * w1 + I22 * w2
            H[HEAD_P + 3, j] = (I00 * wd0 + I01 * wd1 + I02 * wd2) + (w1 * Iw2 - w2 * Iw1)
            H[HEAD_P + 4, j] = (I10 * wd0 + I11 * wd1 + I12 * wd2) + (w2 * Iw0 - w0 * Iw2)
            H[HEAD_P + 5, j] = (I20 * wd0 + I21 * wd1 + I22 * wd2) + (w0 * Iw1 - w1 * Iw0)
        # --- pass 2: each sample's row to the outputs, then the positioners ---
        for j in range(nb):
            i = blo + j
            for k in range(6):
                U[i, k] = H[HEAD_U + k, j]
                Ud[i, k] = H[HEAD_UD + k, j]
                Udd[i, k] = H[HEAD_UDD + k, j]
                P[i, k] = H[HEAD_P + k, j]
            for k in range(3):
                R[i, 0, k] = H[HEAD_R + k, j]
                R[i, 1, k] = H[HEAD_R + 3 + k, j]
                R[i, 2, k] = H[HEAD_R + 6 + k, j]
                omega[i, k] = H[HEAD_OMEGA + k, j]
                omegad[i, k] = H[HEAD_OMEGAD + k, j]
            X0, X1, X2 = H[HEAD_U, j], H[HEAD_U + 1, j], H[HEAD_U + 2, j]
            Xd0, Xd1, Xd2 = H[HEAD_UD, j], H[HEAD_UD + 1, j], H[HEAD_UD + 2, j]
            Xdd0, Xdd1, Xdd2 = H[HEAD_UDD, j], H[HEAD_UDD + 1, j], H[HEAD_UDD + 2, j]
            R00, R01, R02 = H[HEAD_R, j], H[HEAD_R + 1, j], H[HEAD_R + 2, j]
            R10, R11, R12 = H[HEAD_R + 3, j], H[HEAD_R + 4, j], H[HEAD_R + 5, j]
            R20, R21, R22 = H[HEAD_R + 6, j], H[HEAD_R + 7, j], H[HEAD_R + 8, j]
            w0, w1, w2 = H[HEAD_OMEGA, j], H[HEAD_OMEGA + 1, j], H[HEAD_OMEGA + 2, j]
            wd0, wd1, wd2 = H[HEAD_OMEGAD, j], H[HEAD_OMEGAD + 1, j], H[HEAD_OMEGAD + 2, j]
            P0, P1, P2 = H[HEAD_P, j], H[HEAD_P + 1, j], H[HEAD_P + 2, j]
            P3, P4, P5 = H[HEAD_P + 3, j], H[HEAD_P + 4, j], H[HEAD_P + 5, j]
            # omega and omega' in {F}, for the attachment points' velocities and accelerations
            wF0 = R00 * w0 + R01 * w1 + R02 * w2
            wF1 = R10 * w0 + R11 * w1 + R12 * w2
            wF2 = R20 * w0 + R21 * w1 + R22 * w2
            wdF0 = R00 * wd0 + R01 * wd1 + R02 * wd2
            wdF1 = R10 * wd0 + R11 * wd1 + R12 * wd2
            wdF2 = R20 * wd0 + R21 * wd1 + R22 * wd2
            # --- per positioner: kinematics, f = (W+ P)_n, axis forces, torques ---
            for n in range(N):
                rx, ry, rz = pos[n, POS_ATTACH], pos[n, POS_ATTACH + 1], pos[n, POS_ATTACH + 2]
                cos_yaw, sin_yaw = pos[n, POS_COS_YAW], pos[n, POS_SIN_YAW]
                # rho = R r_n, the attachment point relative to X in {F}, its velocity
                # omega x rho and acceleration omega' x rho + omega x (omega x rho)
                rho_x = R00 * rx + R01 * ry + R02 * rz
                rho_y = R10 * rx + R11 * ry + R12 * rz
                rho_z = R20 * rx + R21 * ry + R22 * rz
                ux = wF1 * rho_z - wF2 * rho_y
                uy = wF2 * rho_x - wF0 * rho_z
                uz = wF0 * rho_y - wF1 * rho_x
                # q_n - b_n and its time derivatives, in {F}
                qx = rho_x + X0 - pos[n, POS_BASE]
                qy = rho_y + X1 - pos[n, POS_BASE + 1]
                qz = rho_z + X2 - pos[n, POS_BASE + 2]
                qdx = ux + Xd0
                qdy = uy + Xd1
                qdz = uz + Xd2
                qddx = (wdF1 * rho_z - wdF2 * rho_y) + (wF1 * uz - wF2 * uy) + Xdd0
                qddy = (wdF2 * rho_x - wdF0 * rho_z) + (wF2 * ux - wF0 * uz) + Xdd1
                qddz = (wdF0 * rho_y - wdF1 * rho_x) + (wF0 * uy - wF1 * ux) + Xdd2
                # in the positioner's yawed axes
                jx = cos_yaw * qx + sin_yaw * qy
                jy = -sin_yaw * qx + cos_yaw * qy
                joint[i, n, 0], joint[i, n, 1], joint[i, n, 2] = jx, jy, qz
                disp[i, n, 0] = jx - joint[0, n, 0]
                disp[i, n, 1] = jy - joint[0, n, 1]
                disp[i, n, 2] = qz - joint[0, n, 2]
                jvx = cos_yaw * qdx + sin_yaw * qdy
                jvy = -sin_yaw * qdx + cos_yaw * qdy
                jvz = qdz
                vel[i, n, 0], vel[i, n, 1], vel[i, n, 2] = jvx, jvy, jvz
                jax = cos_yaw * qddx + sin_yaw * qddy
                jay = -sin_yaw * qddx + cos_yaw * qddy
                jaz = qddz
                acc[i, n, 0], acc[i, n, 1], acc[i, n, 2] = jax, jay, jaz
                # contact force f_n = (W+ P)[3n:3n+3] in {M}, then h_n in {F} and in the positioner's axes
                r0, r1, r2 = 3 * n, 3 * n + 1, 3 * n + 2
                f0 = Wp[r0, 0] * P0 + Wp[r0, 1] * P1 + Wp[r0, 2] * P2 + Wp[r0, 3] * P3 + Wp[r0, 4] * P4 + Wp[r0, 5] * P5
                f1 = Wp[r1, 0] * P0 + Wp[r1, 1] * P1 + Wp[r1, 2] * P2 + Wp[r1, 3] * P3 + Wp[r1, 4] * P4 + Wp[r1, 5] * P5
                f2 = Wp[r2, 0] * P0 + Wp[r2, 1] * P1 + Wp[r2, 2] * P2 + Wp[r2, 3] * P3 + Wp[r2, 4] * P4 + Wp[r2, 5] * P5
                fM[i, n, 0], fM[i, n, 1], fM[i, n, 2] = f0, f1, f2
                h0 = R00 * f0 + R01 * f1 + R02 * f2
                h1 = R10 * f0 + R11 * f1 + R12 * f2
                h2 = R20 * f0 + R21 * f1 + R22 * f2
                hF[i, n, 0], hF[i, n, 1], hF[i, n, 2] = h0, h1, h2
                hx = cos_yaw * h0 + sin_yaw * h1
                hy = -sin_yaw * h0 + cos_yaw * h1
                hz = h2
                # axis forces (Eq. 22)
                m_x, m_y, m_z = pos[n, POS_MASS_X], pos[n, POS_MASS_Y], pos[n, POS_MASS_Z]
                Fx = m_x * jax + hx
                Fy = m_y * jay + hy
                Fz = m_z * jaz + hz + m_z * g0
                if friction:
                    normal_x = m_x * g0 + hz + m_z * jaz
                    normal_y = m_y * g0 + hz + m_z * jaz
                    Fx += pos[n, POS_FRICTION] * _sgn(jvx, deadband) * normal_x
                    Fy += pos[n, POS_FRICTION + 1] * _sgn(jvy, deadband) * normal_y
                    mu_z = pos[n, POS_FRICTION + 2] * _sgn(jvz, deadband)
                    if mu_z != 0.0:  # (the side load's sqrt is the costliest term; 0 * it adds nothing)
                        Fz += mu_z * math.sqrt(hx * hx + hy * hy)
                force[i, n, 0], force[i, n, 1], force[i, n, 2] = Fx, Fy, Fz
                # motor torques (Eq. 26)
                torque[i, n, 0] = pos[n, POS_SCREW] * Fx + pos[n, POS_ROTOR_OVER_SCREW] * jax
                torque[i, n, 1] = pos[n, POS_SCREW + 1] * Fy + pos[n, POS_ROTOR_OVER_SCREW + 1] * jay
                torque[i, n, 2] = pos[n, POS_SCREW + 2] * Fz + pos[n, POS_ROTOR_OVER_SCREW + 2] * jaz
            # --- internal (null-space) part of F = W+ P: zero by construction (see the module doc) ---
            internal[i] = 0.0


# ---------------------------------------------------------------------------
# Drivers: one move over T samples (serial / parallel), many moves
# ---------------------------------------------------------------------------


@njit(cache=True, error_model="numpy", parallel=True)
def _drive_parallel(nchunks, t, move, body, pos, Wp, geodesic, friction,
                    U, Ud, Udd, R, omega, omegad, P, joint, disp, vel, acc, force, torque, hF, fM, internal):
    T = t.shape[0]
    # sample 0 first: every other sample's displacement reads joint[0]. (np.int64: a
    # literal 0 would compile one more specialization of _samples)
    _samples(np.int64(0), np.int64(1), t, move, body, pos, Wp, geodesic, friction,
             U, Ud, Udd, R, omega, omegad, P, joint, disp, vel, acc, force, torque, hF, fM, internal)
    for c in prange(nchunks):
        lo = 1 + (c * (T - 1)) // nchunks
        hi = 1 + ((c + 1) * (T - 1)) // nchunks
        _samples(lo, hi, t, move, body, pos, Wp, geodesic, friction,
                 U, Ud, Udd, R, omega, omegad, P, joint, disp, vel, acc, force, torque, hF, fM, internal)


@njit(**_JIT)
def _batch_chunk(lo, hi, T, moves, body, pos, Wp, geodesic, friction,
                 want, o_joint, o_disp, o_vel, o_acc, o_force, o_torque, o_hF):
    """Moves lo..hi-1 of a batch; requested outputs (``want``, in BATCH_OUTPUTS order) are
    written in place, the others go to scratch rows reused from move to move."""
    N = pos.shape[0]
    U = np.empty((T, 6))
    Ud = np.empty((T, 6))
    Udd = np.empty((T, 6))
    R = np.empty((T, 3, 3))
    omega = np.empty((T, 3))
    omegad = np.empty((T, 3))
    P = np.empty((T, 6))
    s_joint = np.empty((T, N, 3))
    s_disp = np.empty((T, N, 3))
    s_vel = np.empty((T, N, 3))
    s_acc = np.empty((T, N, 3))
    s_force = np.empty((T, N, 3))
    s_torque = np.empty((T, N, 3))
    s_hF = np.empty((T, N, 3))
    fM = np.empty((T, N, 3))
    internal = np.empty(T)
    t = np.empty(T)
    for m in range(lo, hi):
        move = moves[m]
        joint = o_joint[m] if want[0] else s_joint
        disp = o_disp[m] if want[1] else s_disp
        vel = o_vel[m] if want[2] else s_vel
        acc = o_acc[m] if want[3] else s_acc
        force = o_force[m] if want[4] else s_force
        torque = o_torque[m] if want[5] else s_torque
        hF = o_hF[m] if want[6] else s_hF
        # t = linspace(0, tf, T), as numpy computes it
        step = move[MOVE_DURATION] / (T - 1)
        for k in range(T - 1):
            t[k] = k * step
        t[T - 1] = move[MOVE_DURATION]
        _samples(np.int64(0), T, t, move, body, pos, Wp, geodesic, friction,
                 U, Ud, Udd, R, omega, omegad, P, joint, disp, vel, acc, force, torque, hF, fM, internal)


@njit(cache=True, error_model="numpy", parallel=True)
def _batch_parallel(nchunks, T, moves, body, pos, Wp, geodesic, friction,
                    want, o_joint, o_disp, o_vel, o_acc, o_force, o_torque, o_hF):
    M = moves.shape[0]
    for c in prange(nchunks):
        lo = (c * M) // nchunks
        hi = ((c + 1) * M) // nchunks
        _batch_chunk(lo, hi, T, moves, body, pos, Wp, geodesic, friction,
                     want, o_joint, o_disp, o_vel, o_acc, o_force, o_torque, o_hF)


# ---------------------------------------------------------------------------
# Constants of a cell (numpy, once per call)
# ---------------------------------------------------------------------------


def _body_row(cell) -> np.ndarray:
    body = np.empty(BODY_LEN)
    body[BODY_MASS] = cell.mass
    body[BODY_GRAVITY] = cell.gravity
    body[BODY_COM:BODY_COM + 3] = cell.com
    body[BODY_INERTIA:BODY_INERTIA + 9] = np.asarray(cell.inertia, dtype=float).reshape(9)
    body[BODY_DEADBAND] = SPEED_DEADBAND
    return body


def _pos_rows(cell) -> np.ndarray:
    pos = np.empty((cell.n, POS_LEN))
    m = np.asarray(cell.masses, dtype=float)
    k = np.asarray(cell.lead, dtype=float) * np.asarray(cell.reduction, dtype=float) / (2.0 * np.pi)
    pos[:, POS_ATTACH:POS_ATTACH + 3] = cell.attach
    pos[:, POS_BASE:POS_BASE + 3] = cell.base_origin
    pos[:, POS_COS_YAW] = np.cos(cell.base_yaw)
    pos[:, POS_SIN_YAW] = np.sin(cell.base_yaw)
    pos[:, POS_MASS_X] = m[:, 0] + m[:, 1] + m[:, 2]
    pos[:, POS_MASS_Y] = m[:, 1] + m[:, 2]
    pos[:, POS_MASS_Z] = m[:, 2]
    pos[:, POS_FRICTION:POS_FRICTION + 3] = cell.friction
    pos[:, POS_SCREW:POS_SCREW + 3] = k
    pos[:, POS_ROTOR_OVER_SCREW:POS_ROTOR_OVER_SCREW + 3] = np.asarray(cell.rotor_inertia, dtype=float) / k
    return pos


def _move_rows(starts, targets, durations, geodesic: bool) -> np.ndarray:
    """(M, MOVE_LEN) move rows: duration, start, target - start, R0, w (the MOVE_* slots)."""
    starts = np.asarray(starts, dtype=float)
    targets = np.asarray(targets, dtype=float)
    M = starts.shape[0]
    rows = np.zeros((M, MOVE_LEN))
    rows[:, MOVE_DURATION] = durations
    rows[:, MOVE_START:MOVE_START + 6] = starts
    rows[:, MOVE_DELTA:MOVE_DELTA + 6] = targets - starts
    if geodesic:
        R0 = euler313_to_matrix(starts[:, 3:])
        Rf = euler313_to_matrix(targets[:, 3:])
        rows[:, MOVE_R0:MOVE_R0 + 9] = R0.reshape(M, 9)
        rows[:, MOVE_AXIS_ANGLE:MOVE_AXIS_ANGLE + 3] = matrix_to_rotvec(np.swapaxes(R0, -1, -2) @ Rf)
    return rows


def _refuse_far_angles(where: str, **postures) -> None:
    """InputError naming the first Euler angle beyond :data:`TRIG_REACH` (the kernel's sin/cos
    reach) in ``postures``: name -> (M, 6) postures, angles in columns 3..5, rad."""
    for name, a in postures.items():
        bad = np.argwhere(np.abs(a[:, 3:]) > TRIG_REACH)
        if bad.size:
            m, k = int(bad[0, 0]), 3 + int(bad[0, 1])
            raise InputError(f"{where}: {name}[{m}, {k}] = {float(a[m, k])!r}: an Euler angle beyond {TRIG_REACH:g} rad, "
                             "outside the kernel's sin/cos (simulate_numpy takes it)")


def _cell_constants(cell):
    """(W (6, 3N), W+ (3N, 6), body row, positioner rows): O(N) to build."""
    W = dynamics.wrench_matrix(cell)
    Wp = np.ascontiguousarray(distribution.pseudoinverse(W))
    return W, Wp, _body_row(cell), _pos_rows(cell)


_last_constants = (None, None)  # (the cell, its constants): the last cell's, reused while it is the same object


def _frozen(cell) -> bool:
    """True if none of the cell's arrays can change: a Cell is a frozen dataclass, and its
    arrays are read-only copies that own their data (``hardware._ro``). Every array field is
    checked, not a list of those the constants read, which could fall behind them."""
    return not any(isinstance(a, np.ndarray) and (a.flags.writeable or not a.flags.owndata) for a in vars(cell).values())


def _constants_of(cell):
    """:func:`_cell_constants` of ``cell``, kept for the next call with the same cell object
    (repeated runs of one cell skip the 40-80 us of the pseudoinverse and the rows) when its
    arrays cannot change; any other cell is computed afresh."""
    global _last_constants
    last_cell, constants = _last_constants
    if last_cell is cell:
        return constants
    constants = _cell_constants(cell)
    if _frozen(cell):
        _last_constants = (cell, constants)
    return constants


# ---------------------------------------------------------------------------
# One move -> Run
# ---------------------------------------------------------------------------


#: the kernel's outputs in argument order, with each one's shape after the sample axis
_OUTPUTS = {"U": (6,), "Ud": (6,), "Udd": (6,), "R": (3, 3), "omega": (3,), "omegad": (3,), "P": (6,),
            "joint": None, "disp": None, "vel": None, "acc": None, "force": None, "torque": None, "hF": None, "fM": None,
            "internal": ()}


def _output_views(T: int, N: int) -> dict:
    """Every output of one run as a C-contiguous (T, ...) view into one float64 block
    (None in :data:`_OUTPUTS`: per positioner and axis, (T, N, 3))."""
    shapes = [(name, (T, N, 3) if tail is None else (T, *tail)) for name, tail in _OUTPUTS.items()]
    block = np.empty(sum(math.prod(shape) for _, shape in shapes))
    views, off = {}, 0
    for name, shape in shapes:
        size = math.prod(shape)
        views[name] = block[off:off + size].reshape(shape)
        off += size
    return views


def run_kernel(cell, rate: float | None = None, *, friction: bool = True, parallel: bool = False):
    """The min-norm inverse pipeline of ``cell``'s move through the compiled kernel.

    cell: a :class:`~wingalign.model.cell.Cell`. rate: samples per second, Hz (default the
    cell's move.rate). friction: include Coulomb friction (keyword only).
    parallel: split the samples over numba's threads (keyword only; default False: on a
    quiet 2-core machine it saves about a third, but when another process holds a core
    the threaded run waits for it and is several times slower than the serial one, see
    docs/sections/performance.md).
    Returns a :class:`~wingalign.core.run.Run` equal (to roundoff) to
    :func:`~wingalign.core.simulate.simulate_numpy`; every array is a view into one block.
    """
    move = cell.move
    r = move.rate if rate is None else float(rate)
    if not r > 0:
        raise ValueError(f"run_kernel: rate must be positive (Hz), got {rate!r}")
    if move.path not in ("euler313", "geodesic"):
        raise ValueError(f"plan: path must be 'euler313' or 'geodesic', got {move.path!r}")
    geodesic = move.path == "geodesic"
    if not geodesic:
        _refuse_far_angles("run_kernel", start=move.start[None], target=move.target[None])
    t = trajectory.sample_times(move.duration, r)
    T, N = t.shape[0], cell.n
    _, Wp, body, pos = _constants_of(cell)
    move_row = _move_rows(move.start[None], move.target[None], np.array([move.duration]), geodesic)[0]
    v = _output_views(T, N)
    args = (t, move_row, body, pos, Wp, geodesic, bool(friction), *(v[name] for name in _OUTPUTS))
    if parallel and T > 1:
        _drive_parallel(num_threads(), *args)
    else:
        call(_samples, 0, T, *args)  # its ahead-of-time build where there is one (core.compiled)
    U, Ud, Udd = v["U"], v["Ud"], v["Udd"]
    if geodesic:
        # the Euler-313 output (I/O only) of the kernel's R, exactly as trajectory.plan makes it;
        # on entry U's angle columns hold the quintic's angles
        U[:, 3:], Ud[:, 3:], Udd[:, 3:] = trajectory._geodesic_euler313(v["R"], t, move.start[3:], move.target[3:])
    motion = trajectory.WingMotion(t, U, Ud, Udd, U[:, :3], Ud[:, :3], Udd[:, :3], v["R"], v["omega"], v["omegad"])
    return Run(
        cell=cell,
        t=t,
        U=U,
        joint=v["joint"],
        displacement=v["disp"],
        velocity=v["vel"],
        acceleration=v["acc"],
        force=v["force"],
        torque=v["torque"],
        contact_force=v["hF"],
        contact_force_wing=v["fM"],
        internal_force=v["internal"],
        wrench=v["P"],
        distribution="min-norm",
        motion=motion,
        friction=bool(friction),
        engine="numba",
    )


# ---------------------------------------------------------------------------
# Many moves
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class MoveBatch:
    """Results of M different moves of the same cell, T samples each (time leading per move).

    t: (M, T) s, sample times of each move (0 .. its duration).
    joint, displacement: (M, T, N, 3) m, positioner axes. velocity: m/s.
    acceleration: m/s^2. force: axial actuator force, N. torque: motor torque, N m.
    contact_force: force of each end-effector on the wing in {F}, N.
    A quantity not asked for in ``outputs`` is None.
    """

    t: np.ndarray
    joint: np.ndarray | None = None
    displacement: np.ndarray | None = None
    velocity: np.ndarray | None = None
    acceleration: np.ndarray | None = None
    force: np.ndarray | None = None
    torque: np.ndarray | None = None
    contact_force: np.ndarray | None = None


def simulate_many(cell, starts, targets, durations, samples: int, *, path: str | None = None, friction: bool = True,
                  outputs=("joint", "force", "torque"), parallel: bool = False) -> MoveBatch:
    """The min-norm inverse pipeline for M different moves of one cell, vectorised across moves.

    starts, targets: (M, 6) postures [px, py, pz (m), phi, theta, psi (rad)], Euler 313.
    durations: (M,) s, each > 0. samples: T >= 2 samples per move, both ends included
    (t = linspace(0, duration, T)). path: "euler313" or "geodesic" (default the cell's).
    outputs: which of BATCH_OUTPUTS to return (each (M, T, N, 3)); memory is
    8 x 3N x M x T bytes per output. parallel: as in :func:`run_kernel` (threads over moves).
    Move m equals ``run_kernel(cell.with_move(start=starts[m], target=targets[m],
    duration=durations[m], rate=(T-1)/durations[m]))`` to roundoff.
    """
    starts = np.asarray(starts, dtype=float)
    targets = np.asarray(targets, dtype=float)
    durations = np.asarray(durations, dtype=float)
    if starts.ndim != 2 or starts.shape[1] != 6:
        raise InputError(f"simulate_many: starts must have shape (M, 6), got {starts.shape}")
    M = starts.shape[0]
    if targets.shape != starts.shape:
        raise InputError(f"simulate_many: targets must have shape {starts.shape} like starts, got {targets.shape}")
    if durations.shape != (M,):
        raise InputError(f"simulate_many: durations must have shape ({M},), got {durations.shape}")
    for name, a in (("starts", starts), ("targets", targets), ("durations", durations)):
        bad = np.argwhere(~np.isfinite(a))
        if bad.size:
            idx = tuple(int(x) for x in bad[0])
            raise InputError(f"simulate_many: {name}[{', '.join(map(str, idx))}] = {float(a[idx])!r}: must be finite")
    bad = np.flatnonzero(~(durations > 0))
    if bad.size:
        raise InputError(f"simulate_many: durations[{bad[0]}] = {float(durations[bad[0]])!r}: must be positive (s)")
    if isinstance(samples, bool) or int(samples) != samples or samples < 2:
        raise InputError(f"simulate_many: samples = {samples!r}: must be an integer >= 2")
    T = int(samples)
    unknown = [o for o in outputs if o not in BATCH_OUTPUTS]
    if unknown:
        raise InputError(f"simulate_many: outputs {unknown!r} unknown; choose from {BATCH_OUTPUTS}")
    path = cell.move.path if path is None else path
    if path not in ("euler313", "geodesic"):
        raise InputError(f"simulate_many: path = {path!r}: must be 'euler313' or 'geodesic'")
    if path == "euler313":
        _refuse_far_angles("simulate_many", starts=starts, targets=targets)
    N = cell.n
    _, Wp, body, pos = _constants_of(cell)
    moves = _move_rows(starts, targets, durations, path == "geodesic")
    want = np.array([o in outputs for o in BATCH_OUTPUTS])
    dummy = np.empty((0, T, N, 3))
    arrays = [np.empty((M, T, N, 3)) if w else dummy for w in want]
    if M:
        if parallel:
            nchunks = min(M, 8 * num_threads())
            _batch_parallel(nchunks, T, moves, body, pos, Wp, path == "geodesic", bool(friction), want, *arrays)
        else:
            _batch_chunk(0, M, T, moves, body, pos, Wp, path == "geodesic", bool(friction), want, *arrays)
    t = np.linspace(0.0, durations, T, axis=1) if M else np.empty((0, T))
    return MoveBatch(t=t, **{name: (a if w else None) for name, a, w in zip(BATCH_OUTPUTS, arrays, want)})


def warm_up() -> float:
    """Compile (or load from the on-disk cache) every kernel signature; returns seconds."""
    import time

    from wingalign.model.cell import load_cell

    t0 = time.perf_counter()
    cell = load_cell(None).with_move(rate=10.0)
    for par in (False, True):
        run_kernel(cell, parallel=par)
        run_kernel(cell.with_move(path="geodesic"), parallel=par)
        simulate_many(cell, cell.move.start[None], cell.move.target[None], [cell.move.duration], 3, parallel=par)
    return time.perf_counter() - t0
