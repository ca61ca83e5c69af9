"""Plain numpy reference of the servo kernel: the test oracle of :mod:`wingalign.servo.kernel`.

Written apart from the kernel, in vector form: contact forces with einsum, the full
2 nv x 2 nv Rosenbrock stage system ``(I - gamma h A) k = F`` with
``A = [[0, I], [A_x, A_v]]`` solved by ``numpy.linalg.solve`` (the kernel reduces it to nv
unknowns and uses its own LU), the rotation by :func:`wingalign.core.rotations.rotvec_to_matrix`.
Slow (python loop per tick): use it on a few hundred ticks.
"""
from __future__ import annotations

import math

import numpy as np

from wingalign.servo import kernel as K
from wingalign.core.rotations import rotvec_to_matrix, skew

__all__ = ["contact_forces_ref", "accelerations_ref", "stiff_jacobian_ref", "ros2_step_ref", "drive_ref", "simulate_ref"]


def contact_forces_ref(inp, x, v, R, cup_released):
    """f (N, 3) on the wing in {F}, N, and projectors Pi (N, 3, 3)."""
    N = inp.cell.n
    o = 3 * N
    j, jd = x[:o].reshape(N, 3), v[:o].reshape(N, 3)
    Xc, Vc, w = x[o : o + 3], v[o : o + 3], v[o + 3 : o + 6]
    e = inp.base_origin + np.einsum("nij,nj->ni", inp.base_rotation, j)
    ed = np.einsum("nij,nj->ni", inp.base_rotation, jd)
    Rr = inp.attach_offset @ R.T
    p = Xc + Rr
    pd = Vc + np.cross(R @ w, Rr)
    fs = inp.scalars[K.SCALAR_CONTACT_STIFFNESS] * (e - p) + inp.scalars[K.SCALAR_CONTACT_DAMPING] * (ed - pd)
    f = fs.copy()
    Pi = np.broadcast_to(np.eye(3), (N, 3, 3)).copy()
    for i in np.flatnonzero(cup_released):
        n = R @ inp.cup_normal[i]
        fn = fs[i] @ n
        if fn <= 0:
            f[i] = 0.0
            Pi[i] = 0.0
            continue
        ft = fs[i] - fn * n
        cap = inp.positioner_params[i, K.POS_CUP_FRICTION] * fn
        nt = np.linalg.norm(ft)
        if nt > cap:
            ft = ft * (cap / nt if nt > 0 else 0.0)
            Pi[i] = np.outer(n, n)
        f[i] = fn * n + ft
    return f, Pi


def accelerations_ref(inp, x, v, R, tau, z_accel_cmd, locked, cup_released):
    """(acc (nv,), f (N, 3), Pi (N, 3, 3), friction slopes (N, 3))."""
    N = inp.cell.n
    o = 3 * N
    axis, positioner, scalars = inp.axis_params, inp.positioner_params, inp.scalars
    f, Pi = contact_forces_ref(inp, x, v, R, cup_released)
    h = np.einsum("nji,nj->ni", inp.base_rotation, f)
    g0, vs = scalars[K.SCALAR_GRAVITY], scalars[K.SCALAR_FRICTION_SPEED]
    Nl = np.stack([np.abs(positioner[:, K.POS_MASS_ON_X] * g0 + h[:, 2] + positioner[:, K.POS_MASS_ON_Z] * z_accel_cmd), np.abs(positioner[:, K.POS_MASS_ON_Y] * g0 + h[:, 2] + positioner[:, K.POS_MASS_ON_Z] * z_accel_cmd), np.hypot(h[:, 0], h[:, 1])], axis=1)
    jd = v[:o].reshape(N, 3)
    th = np.tanh(jd / vs)
    fr = axis[..., K.AXIS_FRICTION] * Nl * th + axis[..., K.AXIS_VISCOUS] * jd
    frd = axis[..., K.AXIS_FRICTION] * Nl * (1 - th**2) / vs + axis[..., K.AXIS_VISCOUS]
    a_ax = axis[..., K.AXIS_INV_MASS] * (tau / axis[..., K.AXIS_SCREW] - h - axis[..., K.AXIS_WEIGHT] - fr)
    a_ax = np.where(locked, 0.0, a_ax)
    frd = np.where(locked, 0.0, frd)
    acc = np.empty(o + 6)
    acc[:o] = a_ax.ravel()
    acc[o : o + 3] = inp.gravity + f.sum(0) / scalars[K.SCALAR_WING_MASS]
    w = v[o + 3 :]
    mom = np.cross(inp.attach_offset, f @ R).sum(0) - np.cross(w, inp.wing_inertia @ w)
    acc[o + 3 :] = inp.wing_inertia_inv @ mom
    return acc, f, Pi, frd


def position_rates_ref(x, v, locked):
    N = locked.shape[0]
    o = 3 * N
    out = v.copy()
    out[:o] = np.where(locked.ravel(), 0.0, v[:o])
    xi, w = x[o + 3 :], v[o + 3 :]
    out[o + 3 :] = w + 0.5 * np.cross(xi, w) + np.cross(xi, np.cross(xi, w)) / 12.0
    return out


def stiff_jacobian_ref(inp, R, Pi, frd, locked):
    """A (2 nv, 2 nv) = [[0, I], [A_x, A_v]] (stiff part, R frozen); rows of locked axes 0."""
    N = inp.cell.n
    o = 3 * N
    nv = o + 6
    E = np.zeros((N, 3, nv))
    L = np.zeros((N, nv, 3))
    for i in range(N):
        E[i, :, 3 * i : 3 * i + 3] = inp.base_rotation[i]
        E[i, :, o : o + 3] = -np.eye(3)
        E[i, :, o + 3 :] = R @ skew(inp.attach_offset[i])
        L[i, 3 * i : 3 * i + 3] = -inp.axis_params[i, :, K.AXIS_INV_MASS][:, None] * inp.base_rotation[i].T
        L[i, o : o + 3] = np.eye(3) / inp.scalars[K.SCALAR_WING_MASS]
        L[i, o + 3 :] = inp.wing_inertia_inv @ skew(inp.attach_offset[i]) @ R.T
    lock = locked.ravel().astype(bool)
    L[:, :o][:, lock] = 0.0
    LPE = np.einsum("nva,nab,nbw->vw", L, Pi, E)
    Ax = inp.scalars[K.SCALAR_CONTACT_STIFFNESS] * LPE
    Av = inp.scalars[K.SCALAR_CONTACT_DAMPING] * LPE
    Av[:o, :o] -= np.diag((inp.axis_params[..., K.AXIS_INV_MASS] * frd).ravel())
    A = np.zeros((2 * nv, 2 * nv))
    A[:nv, nv:] = np.eye(nv)
    A[np.flatnonzero(lock), nv + np.flatnonzero(lock)] = 0.0
    A[nv:, :nv] = Ax
    A[nv:, nv:] = Av
    return A


def ros2_step_ref(inp, x, v, R, h, tau, z_accel_cmd, locked, cup_released):
    """One ROS2 step; returns new (x, v, R)."""
    nv = x.size
    o = nv - 6
    gam = K.GAMMA

    def F(xx, vv, RR):
        acc, f, Pi, frd = accelerations_ref(inp, xx, vv, RR, tau, z_accel_cmd, locked, cup_released)
        return np.concatenate([position_rates_ref(xx, vv, locked), acc]), Pi, frd

    F0, Pi, frd = F(x, v, R)
    A = stiff_jacobian_ref(inp, R, Pi, frd, locked)
    S = np.eye(2 * nv) - gam * h * A
    k1 = np.linalg.solve(S, F0)
    y1x, y1v = x + h * k1[:nv], v + h * k1[nv:]
    R1 = R @ rotvec_to_matrix(y1x[o + 3 :])
    F1, _, _ = F(y1x, y1v, R1)
    k2 = np.linalg.solve(S, F1 - 2 * k1)
    y = np.concatenate([x, v]) + h * (1.5 * k1 + 0.5 * k2)
    xn, vn = y[:nv].copy(), y[nv:].copy()
    Rn = R @ rotvec_to_matrix(xn[o + 3 :])
    xn[o + 3 :] = 0.0
    return xn, vn, Rn


def drive_ref(jr, vr, tr, encoder, vm, integrator, ff, kp, kv, ki, ks, tmax, Ts):
    """Vector form of the drive law (arrays (N, 3)); returns tau, integrator, saturated."""
    ev = ff * vr + kp * (jr - encoder) - vm
    tau = ks * (kv * ev + integrator + ff * tr / ks)
    sat = np.abs(tau) > tmax
    tau = np.clip(tau, -tmax, tmax)
    integrator = np.where(~sat | (ev * tau < 0), integrator + ki * ev * Ts, integrator)
    return tau, integrator, sat


def _interp(plan, tp, Ts):
    Tp = plan.shape[0]
    u = tp / Ts
    n = int(math.floor(u))
    if n >= Tp - 1:
        return plan[Tp - 1]
    a = u - n
    return (1 - a) * plan[n] + a * plan[n + 1]


def simulate_ref(inp, n_ticks: int):
    """The servo loop in python for n_ticks ticks, without the supervisor's limits and
    e-stop (stall, offset, release and lag faults are honoured, with the kernel's finer
    steps for REFINE_TIME after a lock, a release, or the start of an offset or a lag).

    Returns dict of arrays: q (T, N, 3), err (T, N, 3), tau (T, N, 3), f (T, N, 3),
    internal (T,), R (T, 3, 3), Xc (T, 3).
    """
    N = inp.cell.n
    o = 3 * N
    Ts = inp.period
    refine_until = -1.0
    axis, faults, supervisor = inp.axis_params, inp.axis_faults, inp.supervisor
    vs = inp.scalars[K.SCALAR_FRICTION_SPEED]
    x, v, R = inp.position0.copy(), np.zeros(o + 6), inp.rotation0.copy()
    integrator = inp.integrator0.copy()
    locked = np.zeros((N, 3), dtype=bool)
    cup_released = np.zeros(N, dtype=bool)
    encoder_prev = None
    hist = []
    out = {k: [] for k in ("q", "err", "tau", "f", "internal", "R", "Xc")}
    ks = axis[..., K.AXIS_SCREW]
    eps = 1e-9 * Ts
    for n in range(n_ticks):
        t = n * Ts
        newly = (~locked) & (t >= faults[..., K.FAULT_STALL_AT] - eps)
        locked |= newly
        v[:o][newly.ravel()] = 0.0
        newly_released = (~cup_released) & (t >= inp.release_at - eps)
        cup_released |= newly_released
        starts = ((faults[..., K.FAULT_OFFSET_AT] - eps <= t) & (t < faults[..., K.FAULT_OFFSET_AT] + Ts - eps)) | ((faults[..., K.FAULT_LAG_AT] - eps <= t) & (t < faults[..., K.FAULT_LAG_AT] + Ts - eps))
        if newly.any() or newly_released.any() or starts.any():
            refine_until = t + K.REFINE_TIME
        P = _interp(inp.plan, t, Ts)  # (N, 3, NPL); no stop: plan time = t
        jc, vc, ac = P[..., K.PLAN_JOINT], P[..., K.PLAN_SPEED], P[..., K.PLAN_ACCELERATION]
        tc = P[..., K.PLAN_TORQUE_NO_FRICTION] + ks * axis[..., K.AXIS_VISCOUS] * vc + P[..., K.PLAN_TORQUE_FRICTION] * np.tanh(np.abs(vc) / vs)
        z_accel_cmd = ac[:, 2]
        hist.append((jc, vc, tc))
        off = np.where(t >= faults[..., K.FAULT_OFFSET_AT] - eps, faults[..., K.FAULT_OFFSET], 0.0)
        res = axis[..., K.AXIS_ENCODER]
        encoder = res * np.floor((x[:o].reshape(N, 3) + off) / res + 0.5)
        if encoder_prev is None:
            encoder_prev = encoder
        vm = (encoder - encoder_prev) / Ts
        f, _ = contact_forces_ref(inp, x, v, R, cup_released)
        FM = (f @ R).ravel()
        jr, vr, tr = jc.copy(), vc.copy(), tc.copy()
        lag = t >= faults[..., K.FAULT_LAG_AT] - eps
        for i, k in zip(*np.nonzero(lag)):
            kl = max(0, int(math.floor(faults[i, k, K.FAULT_LAG_AT] / Ts + 0.5)))
            m = min(n, max(kl, n - int(faults[i, k, K.FAULT_LAG_TICKS])))
            jr[i, k], vr[i, k], tr[i, k] = hist[m][0][i, k], hist[m][1][i, k], hist[m][2][i, k]
        tau, integrator, _ = drive_ref(jr, vr, tr, encoder, vm, integrator, supervisor[K.SUP_FEEDFORWARD], axis[..., K.AXIS_KP], axis[..., K.AXIS_KV], axis[..., K.AXIS_KI], ks, axis[..., K.AXIS_MAX_TORQUE], Ts)
        out["q"].append(encoder)
        out["err"].append(jc - encoder)
        out["tau"].append(tau)
        out["f"].append(f)
        out["internal"].append(np.linalg.norm(FM @ inp.null_space))
        out["R"].append(R.copy())
        out["Xc"].append(x[o : o + 3].copy())
        encoder_prev = encoder
        ns = inp.substeps * K.REFINE_FACTOR if t < refine_until else inp.substeps
        for _ in range(ns):
            x, v, R = ros2_step_ref(inp, x, v, R, Ts / ns, tau, z_accel_cmd, locked, cup_released)
    return {k: np.array(val) for k, val in out.items()}
