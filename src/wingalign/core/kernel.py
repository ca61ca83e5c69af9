"""Fused compiled kernel of the inverse pipeline (numba): plan -> IK -> dynamics -> F = W+ P
-> axis forces -> motor torques, one pass over the samples.

The same mathematics as the numpy reference (:func:`wingalign.core.simulate.simulate_numpy`,
the test oracle of this module), but written per sample on scalar components, so that
nothing but the outputs touches memory:

* the time law (quintic, Eq. 14) and the orientation path ("euler313": R, omega, omega'
  from Eq. 19/20; "geodesic": R = R0 exp(sigma [w]x), omega = sigma' w);
* inverse kinematics q_i = R r_i + X and its derivatives, in each positioner's yawed
  axes (j_i = Rz(gamma_i)^T (q_i - b_i));
* the required wrench P about the centre of mass (Eq. 18/23, com anywhere, full 3x3
  inertia) and the minimum-norm distribution F = W+ P (Eq. 25); W+ and the null-space
  basis of W are constant for a cell and computed once in numpy;
* the axis forces (Eq. 22, with rail and rod friction) and the motor torques (Eq. 26).

All outputs of one run are views into a single preallocated float64 block (memory
linear in samples, one allocation per call). The serial path is one call of the
per-sample loop :func:`_samples`; the ``parallel=True`` driver splits the samples into one
range per thread (numba ``prange``) and runs the same loop on each. Compiled
functions are cached on disk (``cache=True``, in ``__pycache__`` next to this file).

Public functions: :func:`run_kernel` (one move, returns a :class:`~wingalign.core.run.Run`)
and :func:`simulate_many` (many different moves at once, returns a :class:`MoveBatch`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from numba import njit, prange

from wingalign.core import distribution, dynamics, trajectory
from wingalign.core.actuators import SPEED_DEADBAND
from wingalign.core.run import Run
from wingalign.model.errors import InputError
from wingalign.core.rotations import euler313_to_matrix, matrix_to_rotvec

__all__ = ["run_kernel", "simulate_many", "MoveBatch", "BATCH_OUTPUTS", "warm_up"]

#: quantities :func:`simulate_many` can return, each (M, T, N, 3)
BATCH_OUTPUTS = ("joint", "displacement", "velocity", "acceleration", "force", "torque", "contact_force")

# Layout of the per-move parameter row ``mv`` (float64):
#   0: tf, 1..6: U0, 7..12: dU = Uf - U0, 13..21: R0 (row-major), 22..24: w (geodesic axis*angle, {M})
_MV_LEN = 25
# Layout of the body row ``body``: 0: m_B, 1: g0, 2..4: c (com in {M}), 5..13: I_B row-major,
#   14: the friction speed deadband (an argument, not a global: numba freezes globals into
#   the on-disk cache, which only notices edits of this file)
_BODY_LEN = 15
# Layout of the per-positioner rows ``pos`` (N, 20):
#   0..2 r_i (attach in {M}), 3..5 b_i, 6 cos(gamma), 7 sin(gamma), 8 m1+m2+m3, 9 m2+m3,
#   10 m3, 11..13 mu, 14..16 k = l eta / 2 pi, 17..19 J / k
_POS_LEN = 20


# ---------------------------------------------------------------------------
# Per-sample code
# ---------------------------------------------------------------------------


@njit(cache=True)
def _sgn(v, db):
    """sign(v) with a deadband: 0 for |v| <= db (as actuators._sign, db = SPEED_DEADBAND)."""
    if v > db:
        return 1.0
    if v < -db:
        return -1.0
    return 0.0


@njit(cache=True)
def _samples(lo, hi, t, mv, body, pos, Wp, B, geodesic, friction,
             U, Ud, Udd, R, om, omd, P, joint, disp, vel, acc, force, torque, hF, fM, internal):
    """Evaluate the whole pipeline at samples lo..hi-1 (times t, s) and write those rows of
    every output. The displacement reads joint[0]: sample 0 must be done first (or be in
    this range). The per-sample code is written inline in the loop on purpose: a called
    (or numba-inlined) function taking the arrays costs an atomic reference-count update
    per array per sample, which doubled the run time.
    """
    db = body[14]
    for i in range(lo, hi):
        tk = t[i]
        tf = mv[0]
        # --- time law (trajectory.quintic) ---
        s = tk / tf
        s2 = s * s
        sig = s2 * s * (10.0 - 15.0 * s + 6.0 * s2)
        d1 = 30.0 * s2 * (1.0 - 2.0 * s + s2)
        d2 = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2)
        v1 = d1 / tf
        v2 = d2 / tf**2
        for k in range(6):
            dUk = mv[7 + k]
            U[i, k] = mv[1 + k] + sig * dUk
            Ud[i, k] = v1 * dUk
            Udd[i, k] = v2 * dUk
        X0, X1, X2 = U[i, 0], U[i, 1], U[i, 2]
        Xd0, Xd1, Xd2 = Ud[i, 0], Ud[i, 1], Ud[i, 2]
        Xdd0, Xdd1, Xdd2 = Udd[i, 0], Udd[i, 1], Udd[i, 2]
        # --- orientation ---
        if not geodesic:
            ph, th, ps = U[i, 3], U[i, 4], U[i, 5]
            fd, td, pd = Ud[i, 3], Ud[i, 4], Ud[i, 5]
            fdd, tdd, pdd = Udd[i, 3], Udd[i, 4], Udd[i, 5]
            cf, sf = math.cos(ph), math.sin(ph)
            ct, st = math.cos(th), math.sin(th)
            cp, sp = math.cos(ps), math.sin(ps)
            R00 = cp * cf - sp * ct * sf
            R01 = -cp * sf - sp * ct * cf
            R02 = sp * st
            R10 = sp * cf + cp * ct * sf
            R11 = -sp * sf + cp * ct * cf
            R12 = -cp * st
            R20 = st * sf
            R21 = st * cf
            R22 = ct
            w0 = pd * st * sf + td * cf
            w1 = pd * st * cf - td * sf
            w2 = pd * ct + fd
            wd0 = pdd * st * sf + pd * (td * ct * sf + fd * st * cf) + tdd * cf - td * fd * sf
            wd1 = pdd * st * cf + pd * (td * ct * cf - fd * st * sf) - tdd * sf - td * fd * cf
            wd2 = pdd * ct - pd * td * st + fdd
        else:
            g0_, g1_, g2_ = mv[22], mv[23], mv[24]
            a0, a1, a2 = sig * g0_, sig * g1_, sig * g2_
            ang = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
            if ang < 1e-8:
                ca = 1.0 - ang**2 / 6
                cb = 0.5 - ang**2 / 24
            else:
                ca = math.sin(ang) / ang
                cb = (1 - math.cos(ang)) / ang**2
            # K = [a]x ; K^2 = a a^T - |a|^2 I
            KK00 = -(a1 * a1 + a2 * a2)
            KK11 = -(a0 * a0 + a2 * a2)
            KK22 = -(a0 * a0 + a1 * a1)
            KK01 = a0 * a1
            KK02 = a0 * a2
            KK12 = a1 * a2
            E00 = 1.0 + cb * KK00
            E01 = -ca * a2 + cb * KK01
            E02 = ca * a1 + cb * KK02
            E10 = ca * a2 + cb * KK01
            E11 = 1.0 + cb * KK11
            E12 = -ca * a0 + cb * KK12
            E20 = -ca * a1 + cb * KK02
            E21 = ca * a0 + cb * KK12
            E22 = 1.0 + cb * KK22
            Q00, Q01, Q02 = mv[13], mv[14], mv[15]
            Q10, Q11, Q12 = mv[16], mv[17], mv[18]
            Q20, Q21, Q22 = mv[19], mv[20], mv[21]
            R00 = Q00 * E00 + Q01 * E10 + Q02 * E20
            R01 = Q00 * E01 + Q01 * E11 + Q02 * E21
            R02 = Q00 * E02 + Q01 * E12 + Q02 * E22
            R10 = Q10 * E00 + Q11 * E10 + Q12 * E20
            R11 = Q10 * E01 + Q11 * E11 + Q12 * E21
            R12 = Q10 * E02 + Q11 * E12 + Q12 * E22
            R20 = Q20 * E00 + Q21 * E10 + Q22 * E20
            R21 = Q20 * E01 + Q21 * E11 + Q22 * E21
            R22 = Q20 * E02 + Q21 * E12 + Q22 * E22
            w0, w1, w2 = v1 * g0_, v1 * g1_, v1 * g2_
            wd0, wd1, wd2 = v2 * g0_, v2 * g1_, v2 * g2_
        R[i, 0, 0], R[i, 0, 1], R[i, 0, 2] = R00, R01, R02
        R[i, 1, 0], R[i, 1, 1], R[i, 1, 2] = R10, R11, R12
        R[i, 2, 0], R[i, 2, 1], R[i, 2, 2] = R20, R21, R22
        om[i, 0], om[i, 1], om[i, 2] = w0, w1, w2
        omd[i, 0], omd[i, 1], omd[i, 2] = wd0, wd1, wd2
        # --- required wrench P about the centre of mass, in {M} (dynamics.required_wrench) ---
        mB, g0 = body[0], body[1]
        c0, c1, c2 = body[2], body[3], body[4]
        wc0 = w1 * c2 - w2 * c1
        wc1 = w2 * c0 - w0 * c2
        wc2 = w0 * c1 - w1 * c0
        b0 = (wd1 * c2 - wd2 * c1) + (w1 * wc2 - w2 * wc1)
        b1 = (wd2 * c0 - wd0 * c2) + (w2 * wc0 - w0 * wc2)
        b2 = (wd0 * c1 - wd1 * c0) + (w0 * wc1 - w1 * wc0)
        ac0 = Xdd0 + (R00 * b0 + R01 * b1 + R02 * b2)
        ac1 = Xdd1 + (R10 * b0 + R11 * b1 + R12 * b2)
        ac2 = Xdd2 + (R20 * b0 + R21 * b1 + R22 * b2) + g0
        P0 = mB * (R00 * ac0 + R10 * ac1 + R20 * ac2)
        P1 = mB * (R01 * ac0 + R11 * ac1 + R21 * ac2)
        P2 = mB * (R02 * ac0 + R12 * ac1 + R22 * ac2)
        I00, I01, I02 = body[5], body[6], body[7]
        I10, I11, I12 = body[8], body[9], body[10]
        I20, I21, I22 = body[11], body[12], body[13]
        Iw0 = I00 * w0 + I01 * w1 + I02 * w2
        Iw1 = I10 * w0 + I11 * w1 + I12 * w2
        Iw2 = I20 * w0 + I21 * w1 + I22 * w2
        P3 = (I00 * wd0 + I01 * wd1 + I02 * wd2) + (w1 * Iw2 - w2 * Iw1)
        P4 = (I10 * wd0 + I11 * wd1 + I12 * wd2) + (w2 * Iw0 - w0 * Iw2)
        P5 = (I20 * wd0 + I21 * wd1 + I22 * wd2) + (w0 * Iw1 - w1 * Iw0)
        P[i, 0], P[i, 1], P[i, 2], P[i, 3], P[i, 4], P[i, 5] = P0, P1, P2, P3, P4, P5
        # --- per positioner: kinematics, F = W+ P, axis forces, torques ---
        N = pos.shape[0]
        for n in range(N):
            rx, ry, rz = pos[n, 0], pos[n, 1], pos[n, 2]
            cg, sg = pos[n, 6], pos[n, 7]
            # body-frame velocity and acceleration of the attachment point
            vx = w1 * rz - w2 * ry
            vy = w2 * rx - w0 * rz
            vz = w0 * ry - w1 * rx
            ax_ = (wd1 * rz - wd2 * ry) + (w1 * vz - w2 * vy)
            ay_ = (wd2 * rx - wd0 * rz) + (w2 * vx - w0 * vz)
            az_ = (wd0 * ry - wd1 * rx) + (w0 * vy - w1 * vx)
            qx = R00 * rx + R01 * ry + R02 * rz + X0 - pos[n, 3]
            qy = R10 * rx + R11 * ry + R12 * rz + X1 - pos[n, 4]
            qz = R20 * rx + R21 * ry + R22 * rz + X2 - pos[n, 5]
            qdx = R00 * vx + R01 * vy + R02 * vz + Xd0
            qdy = R10 * vx + R11 * vy + R12 * vz + Xd1
            qdz = R20 * vx + R21 * vy + R22 * vz + Xd2
            qax = R00 * ax_ + R01 * ay_ + R02 * az_ + Xdd0
            qay = R10 * ax_ + R11 * ay_ + R12 * az_ + Xdd1
            qaz = R20 * ax_ + R21 * ay_ + R22 * az_ + Xdd2
            jx = cg * qx + sg * qy
            jy = -sg * qx + cg * qy
            joint[i, n, 0], joint[i, n, 1], joint[i, n, 2] = jx, jy, qz
            disp[i, n, 0] = jx - joint[0, n, 0]
            disp[i, n, 1] = jy - joint[0, n, 1]
            disp[i, n, 2] = qz - joint[0, n, 2]
            jvx = cg * qdx + sg * qdy
            jvy = -sg * qdx + cg * qdy
            jvz = qdz
            vel[i, n, 0], vel[i, n, 1], vel[i, n, 2] = jvx, jvy, jvz
            jax = cg * qax + sg * qay
            jay = -sg * qax + cg * qay
            jaz = qaz
            acc[i, n, 0], acc[i, n, 1], acc[i, n, 2] = jax, jay, jaz
            # contact force f_n = (W+ P)[3n:3n+3] in {M}, then in {F} and in the positioner's axes
            r0 = 3 * n
            f0 = Wp[r0, 0] * P0 + Wp[r0, 1] * P1 + Wp[r0, 2] * P2 + Wp[r0, 3] * P3 + Wp[r0, 4] * P4 + Wp[r0, 5] * P5
            f1 = Wp[r0 + 1, 0] * P0 + Wp[r0 + 1, 1] * P1 + Wp[r0 + 1, 2] * P2 + Wp[r0 + 1, 3] * P3 + Wp[r0 + 1, 4] * P4 + Wp[r0 + 1, 5] * P5
            f2 = Wp[r0 + 2, 0] * P0 + Wp[r0 + 2, 1] * P1 + Wp[r0 + 2, 2] * P2 + Wp[r0 + 2, 3] * P3 + Wp[r0 + 2, 4] * P4 + Wp[r0 + 2, 5] * P5
            fM[i, n, 0], fM[i, n, 1], fM[i, n, 2] = f0, f1, f2
            h0 = R00 * f0 + R01 * f1 + R02 * f2
            h1 = R10 * f0 + R11 * f1 + R12 * f2
            h2 = R20 * f0 + R21 * f1 + R22 * f2
            hF[i, n, 0], hF[i, n, 1], hF[i, n, 2] = h0, h1, h2
            hx = cg * h0 + sg * h1
            hy = -sg * h0 + cg * h1
            hz = h2
            # axis forces (Eq. 22)
            m123, m23, m3 = pos[n, 8], pos[n, 9], pos[n, 10]
            Fx = m123 * jax + hx
            Fy = m23 * jay + hy
            Fz = m3 * jaz + hz + m3 * g0
            if friction:
                Nx = m123 * g0 + hz + m3 * jaz
                Ny = m23 * g0 + hz + m3 * jaz
                Fx += pos[n, 11] * _sgn(jvx, db) * Nx
                Fy += pos[n, 12] * _sgn(jvy, db) * Ny
                muz = pos[n, 13] * _sgn(jvz, db)
                if muz != 0.0:  # (the side load's sqrt is the costliest term; 0 * it adds nothing)
                    Fz += muz * math.sqrt(hx * hx + hy * hy)
            force[i, n, 0], force[i, n, 1], force[i, n, 2] = Fx, Fy, Fz
            # motor torques (Eq. 26)
            torque[i, n, 0] = pos[n, 14] * Fx + pos[n, 17] * jax
            torque[i, n, 1] = pos[n, 15] * Fy + pos[n, 18] * jay
            torque[i, n, 2] = pos[n, 16] * Fz + pos[n, 19] * jaz
        # --- internal (null-space) part of F: |B^T F| (roundoff for the min-norm solution) ---
        nb = B.shape[1]
        ss = 0.0
        for c in range(nb):
            acc_c = 0.0
            for n in range(N):
                acc_c += B[3 * n, c] * fM[i, n, 0] + B[3 * n + 1, c] * fM[i, n, 1] + B[3 * n + 2, c] * fM[i, n, 2]
            ss += acc_c * acc_c
        internal[i] = math.sqrt(ss)


# ---------------------------------------------------------------------------
# Drivers: one move over T samples (serial / parallel), many moves
# ---------------------------------------------------------------------------


@njit(cache=True, parallel=True)
def _drive_parallel(nchunks, t, mv, body, pos, Wp, B, geodesic, friction,
                    U, Ud, Udd, R, om, omd, P, joint, disp, vel, acc, force, torque, hF, fM, internal):
    T = t.shape[0]
    # sample 0 first: every other sample's displacement reads joint[0]. (np.int64: a
    # literal 0 would compile one more specialization of _samples)
    _samples(np.int64(0), np.int64(1), t, mv, body, pos, Wp, B, geodesic, friction,
             U, Ud, Udd, R, om, omd, P, joint, disp, vel, acc, force, torque, hF, fM, internal)
    for c in prange(nchunks):
        lo = 1 + (c * (T - 1)) // nchunks
        hi = 1 + ((c + 1) * (T - 1)) // nchunks
        _samples(lo, hi, t, mv, body, pos, Wp, B, geodesic, friction,
                 U, Ud, Udd, R, om, omd, P, joint, disp, vel, acc, force, torque, hF, fM, internal)


@njit(cache=True)
def _batch_chunk(lo, hi, T, mvs, body, pos, Wp, B, geodesic, friction,
                 want, o_joint, o_disp, o_vel, o_acc, o_force, o_torque, o_hF):
    """Moves lo..hi-1 of a batch; requested outputs are written in place, the others go
    to scratch rows reused from move to move."""
    N = pos.shape[0]
    U = np.empty((T, 6))
    Ud = np.empty((T, 6))
    Udd = np.empty((T, 6))
    R = np.empty((T, 3, 3))
    om = np.empty((T, 3))
    omd = np.empty((T, 3))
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
        mv = mvs[m]
        joint = o_joint[m] if want[0] else s_joint
        disp = o_disp[m] if want[1] else s_disp
        vel = o_vel[m] if want[2] else s_vel
        acc = o_acc[m] if want[3] else s_acc
        force = o_force[m] if want[4] else s_force
        torque = o_torque[m] if want[5] else s_torque
        hF = o_hF[m] if want[6] else s_hF
        # t = linspace(0, tf, T), as numpy computes it
        step = mv[0] / (T - 1)
        for k in range(T - 1):
            t[k] = k * step
        t[T - 1] = mv[0]
        _samples(np.int64(0), T, t, mv, body, pos, Wp, B, geodesic, friction,
                 U, Ud, Udd, R, om, omd, P, joint, disp, vel, acc, force, torque, hF, fM, internal)


@njit(cache=True, parallel=True)
def _batch_parallel(nchunks, T, mvs, body, pos, Wp, B, geodesic, friction,
                    want, o_joint, o_disp, o_vel, o_acc, o_force, o_torque, o_hF):
    M = mvs.shape[0]
    for c in prange(nchunks):
        lo = (c * M) // nchunks
        hi = ((c + 1) * M) // nchunks
        _batch_chunk(lo, hi, T, mvs, body, pos, Wp, B, geodesic, friction,
                     want, o_joint, o_disp, o_vel, o_acc, o_force, o_torque, o_hF)


# ---------------------------------------------------------------------------
# Constants of a cell (numpy, once per call)
# ---------------------------------------------------------------------------


def _body_row(cell) -> np.ndarray:
    body = np.empty(_BODY_LEN)
    body[0] = cell.mass
    body[1] = cell.gravity
    body[2:5] = cell.com
    body[5:14] = np.asarray(cell.inertia, dtype=float).reshape(9)
    body[14] = SPEED_DEADBAND
    return body


def _pos_rows(cell) -> np.ndarray:
    N = cell.n
    pos = np.empty((N, _POS_LEN))
    m = np.asarray(cell.masses, dtype=float)
    k = np.asarray(cell.lead, dtype=float) * np.asarray(cell.reduction, dtype=float) / (2.0 * np.pi)
    pos[:, 0:3] = cell.attach
    pos[:, 3:6] = cell.base_origin
    pos[:, 6] = np.cos(cell.base_yaw)
    pos[:, 7] = np.sin(cell.base_yaw)
    pos[:, 8] = m[:, 0] + m[:, 1] + m[:, 2]
    pos[:, 9] = m[:, 1] + m[:, 2]
    pos[:, 10] = m[:, 2]
    pos[:, 11:14] = cell.friction
    pos[:, 14:17] = k
    pos[:, 17:20] = np.asarray(cell.rotor_inertia, dtype=float) / k
    return pos


def _move_rows(starts, targets, durations, geodesic: bool) -> np.ndarray:
    """(M, 25) parameter rows: tf, U0, dU, R0, w (see the layout above)."""
    starts = np.asarray(starts, dtype=float)
    targets = np.asarray(targets, dtype=float)
    M = starts.shape[0]
    mv = np.zeros((M, _MV_LEN))
    mv[:, 0] = durations
    mv[:, 1:7] = starts
    mv[:, 7:13] = targets - starts
    if geodesic:
        R0 = euler313_to_matrix(starts[:, 3:])
        Rf = euler313_to_matrix(targets[:, 3:])
        mv[:, 13:22] = R0.reshape(M, 9)
        mv[:, 22:25] = matrix_to_rotvec(np.swapaxes(R0, -1, -2) @ Rf)
    return mv


def _cell_constants(cell):
    """(W (6, 3N), W+ (3N, 6), null-space basis B (3N, 3N-6), body row, positioner rows)."""
    W = dynamics.wrench_matrix(cell)
    Wp = np.ascontiguousarray(distribution.pseudoinverse(W))
    B = np.ascontiguousarray(distribution.null_space(W))
    return W, Wp, B, _body_row(cell), _pos_rows(cell)


# ---------------------------------------------------------------------------
# One move -> Run
# ---------------------------------------------------------------------------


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
    t = trajectory.sample_times(move.duration, r)
    T, N = t.shape[0], cell.n
    W, Wp, B, body, pos = _cell_constants(cell)
    mv = _move_rows(move.start[None], move.target[None], np.array([move.duration]), geodesic)[0]

    # one block for every output: (T,) + 4 x (T, 6) + (T, 3, 3) + 2 x (T, 3) + 8 x (T, N, 3) + (T,)
    sizes = {"U": 6, "Ud": 6, "Udd": 6, "P": 6, "R": 9, "om": 3, "omd": 3, "internal": 1}
    per_axis = ("joint", "disp", "vel", "acc", "force", "torque", "hF", "fM")
    width = sum(sizes.values()) + 3 * N * len(per_axis)
    block = np.empty(width * T)
    views, off = {}, 0
    for name, w in sizes.items():
        views[name] = block[off:off + w * T].reshape((T, w))
        off += w * T
    for name in per_axis:
        views[name] = block[off:off + 3 * N * T].reshape((T, N, 3))
        off += 3 * N * T
    views["R"] = views["R"].reshape((T, 3, 3))
    internal = views["internal"].reshape(T)
    v = views
    args = (t, mv, body, pos, Wp, B, geodesic, bool(friction),
            v["U"], v["Ud"], v["Udd"], v["R"], v["om"], v["omd"], v["P"],
            v["joint"], v["disp"], v["vel"], v["acc"], v["force"], v["torque"], v["hF"], v["fM"], internal)
    if parallel and T > 1:
        _drive_parallel(numba.get_num_threads(), *args)
    else:
        _samples(0, T, *args)
    U, Ud, Udd = v["U"], v["Ud"], v["Udd"]
    if geodesic:
        # the Euler-313 output (I/O only) of the kernel's R, exactly as trajectory.plan makes it;
        # on entry U's angle columns hold the quintic's angles
        U[:, 3:], Ud[:, 3:], Udd[:, 3:] = trajectory._geodesic_euler313(v["R"], t, move.start[3:], move.target[3:])
    motion = trajectory.WingMotion(t, U, Ud, Udd, U[:, :3], Ud[:, :3], Udd[:, :3], v["R"], v["om"], v["omd"])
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
        internal_force=internal,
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
    N = cell.n
    _, Wp, B, body, pos = _cell_constants(cell)
    mvs = _move_rows(starts, targets, durations, path == "geodesic")
    want = np.array([o in outputs for o in BATCH_OUTPUTS])
    dummy = np.empty((0, T, N, 3))
    arrays = [np.empty((M, T, N, 3)) if w else dummy for w in want]
    if M:
        if parallel:
            nchunks = min(M, 8 * numba.get_num_threads())
            _batch_parallel(nchunks, T, mvs, body, pos, Wp, B, path == "geodesic", bool(friction), want, *arrays)
        else:
            _batch_chunk(0, M, T, mvs, body, pos, Wp, B, path == "geodesic", bool(friction), want, *arrays)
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
