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


def contact_forces_ref(inp, x, v, R, mode):
    """f (N, 3) on the wing in {F}, N, and projectors Pi (N, 3, 3)."""
    N = inp.cell.n
    o = 3 * N
    j, jd = x[:o].reshape(N, 3), v[:o].reshape(N, 3)
    Xc, Vc, w = x[o : o + 3], v[o : o + 3], v[o + 3 : o + 6]
    e = inp.borig + np.einsum("nij,nj->ni", inp.G, j)
    ed = np.einsum("nij,nj->ni", inp.G, jd)
    Rr = inp.rho @ R.T
    p = Xc + Rr
    pd = Vc + np.cross(R @ w, Rr)
    fs = inp.sc[K.S_K] * (e - p) + inp.sc[K.S_C] * (ed - pd)
    f = fs.copy()
    Pi = np.broadcast_to(np.eye(3), (N, 3, 3)).copy()
    for i in np.flatnonzero(mode):
        n = R @ inp.normal[i]
        fn = fs[i] @ n
        if fn <= 0:
            f[i] = 0.0
            Pi[i] = 0.0
            continue
        ft = fs[i] - fn * n
        cap = inp.pp[i, K.P_MUCUP] * fn
        nt = np.linalg.norm(ft)
        if nt > cap:
            ft = ft * (cap / nt if nt > 0 else 0.0)
            Pi[i] = np.outer(n, n)
        f[i] = fn * n + ft
    return f, Pi


def accelerations_ref(inp, x, v, R, tau, azc, locked, mode):
    """(acc (nv,), f (N, 3), Pi (N, 3, 3), friction slopes (N, 3))."""
    N = inp.cell.n
    o = 3 * N
    ax, pp, sc = inp.ax, inp.pp, inp.sc
    f, Pi = contact_forces_ref(inp, x, v, R, mode)
    h = np.einsum("nji,nj->ni", inp.G, f)
    g0, vs = sc[K.S_G0], sc[K.S_VS]
    Nl = np.stack([np.abs(pp[:, K.P_M123] * g0 + h[:, 2] + pp[:, K.P_M3] * azc), np.abs(pp[:, K.P_M23] * g0 + h[:, 2] + pp[:, K.P_M3] * azc), np.hypot(h[:, 0], h[:, 1])], axis=1)
    jd = v[:o].reshape(N, 3)
    th = np.tanh(jd / vs)
    fr = ax[..., K.A_MU] * Nl * th + ax[..., K.A_VISC] * jd
    frd = ax[..., K.A_MU] * Nl * (1 - th**2) / vs + ax[..., K.A_VISC]
    a_ax = ax[..., K.A_MINV] * (tau / ax[..., K.A_KS] - h - ax[..., K.A_GRAV] - fr)
    a_ax = np.where(locked, 0.0, a_ax)
    frd = np.where(locked, 0.0, frd)
    acc = np.empty(o + 6)
    acc[:o] = a_ax.ravel()
    acc[o : o + 3] = inp.gvec + f.sum(0) / sc[K.S_MB]
    w = v[o + 3 :]
    mom = np.cross(inp.rho, f @ R).sum(0) - np.cross(w, inp.Iw @ w)
    acc[o + 3 :] = inp.Iinv @ mom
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
        E[i, :, 3 * i : 3 * i + 3] = inp.G[i]
        E[i, :, o : o + 3] = -np.eye(3)
        E[i, :, o + 3 :] = R @ skew(inp.rho[i])
        L[i, 3 * i : 3 * i + 3] = -inp.ax[i, :, K.A_MINV][:, None] * inp.G[i].T
        L[i, o : o + 3] = np.eye(3) / inp.sc[K.S_MB]
        L[i, o + 3 :] = inp.Iinv @ skew(inp.rho[i]) @ R.T
    lock = locked.ravel().astype(bool)
    L[:, :o][:, lock] = 0.0
    LPE = np.einsum("nva,nab,nbw->vw", L, Pi, E)
    Ax = inp.sc[K.S_K] * LPE
    Av = inp.sc[K.S_C] * LPE
    Av[:o, :o] -= np.diag((inp.ax[..., K.A_MINV] * frd).ravel())
    A = np.zeros((2 * nv, 2 * nv))
    A[:nv, nv:] = np.eye(nv)
    A[np.flatnonzero(lock), nv + np.flatnonzero(lock)] = 0.0
    A[nv:, :nv] = Ax
    A[nv:, nv:] = Av
    return A


def ros2_step_ref(inp, x, v, R, h, tau, azc, locked, mode):
    """One ROS2 step; returns new (x, v, R)."""
    nv = x.size
    o = nv - 6
    gam = K.GAMMA

    def F(xx, vv, RR):
        acc, f, Pi, frd = accelerations_ref(inp, xx, vv, RR, tau, azc, locked, mode)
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


def drive_ref(jr, vr, tr, qm, vm, integ, ff, kp, kv, ki, ks, tmax, Ts):
    """Vector form of the drive law (arrays (N, 3)); returns tau, integ, saturated."""
    ev = ff * vr + kp * (jr - qm) - vm
    tau = ks * (kv * ev + integ + ff * tr / ks)
    sat = np.abs(tau) > tmax
    tau = np.clip(tau, -tmax, tmax)
    integ = np.where(~sat | (ev * tau < 0), integ + ki * ev * Ts, integ)
    return tau, integ, sat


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
    ax, fax, sup = inp.ax, inp.fax, inp.sup
    vs = inp.sc[K.S_VS]
    x, v, R = inp.x0.copy(), np.zeros(o + 6), inp.R0.copy()
    integ = inp.integ0.copy()
    locked = np.zeros((N, 3), dtype=bool)
    mode = np.zeros(N, dtype=bool)
    qprev = None
    hist = []
    out = {k: [] for k in ("q", "err", "tau", "f", "internal", "R", "Xc")}
    ks = ax[..., K.A_KS]
    eps = 1e-9 * Ts
    for n in range(n_ticks):
        t = n * Ts
        newly = (~locked) & (t >= fax[..., K.F_STALL_T] - eps)
        locked |= newly
        v[:o][newly.ravel()] = 0.0
        released = (~mode) & (t >= inp.frel - eps)
        mode |= released
        starts = ((fax[..., K.F_OFF_T] - eps <= t) & (t < fax[..., K.F_OFF_T] + Ts - eps)) | ((fax[..., K.F_LAG_T] - eps <= t) & (t < fax[..., K.F_LAG_T] + Ts - eps))
        if newly.any() or released.any() or starts.any():
            refine_until = t + K.REFINE_TIME
        P = _interp(inp.plan, t, Ts)  # (N, 3, NPL); no stop: plan time = t
        jc, vc, ac = P[..., K.L_J], P[..., K.L_V], P[..., K.L_A]
        tc = P[..., K.L_TNF] + ks * ax[..., K.A_VISC] * vc + P[..., K.L_TFR] * np.tanh(np.abs(vc) / vs)
        azc = ac[:, 2]
        hist.append((jc, vc, tc))
        off = np.where(t >= fax[..., K.F_OFF_T] - eps, fax[..., K.F_OFF_V], 0.0)
        res = ax[..., K.A_ENC]
        qm = res * np.floor((x[:o].reshape(N, 3) + off) / res + 0.5)
        if qprev is None:
            qprev = qm
        vm = (qm - qprev) / Ts
        f, _ = contact_forces_ref(inp, x, v, R, mode)
        FM = (f @ R).ravel()
        jr, vr, tr = jc.copy(), vc.copy(), tc.copy()
        lag = t >= fax[..., K.F_LAG_T] - eps
        for i, k in zip(*np.nonzero(lag)):
            kl = max(0, int(math.floor(fax[i, k, K.F_LAG_T] / Ts + 0.5)))
            m = min(n, max(kl, n - int(fax[i, k, K.F_LAG_N])))
            jr[i, k], vr[i, k], tr[i, k] = hist[m][0][i, k], hist[m][1][i, k], hist[m][2][i, k]
        tau, integ, _ = drive_ref(jr, vr, tr, qm, vm, integ, sup[K.U_FF], ax[..., K.A_KP], ax[..., K.A_KV], ax[..., K.A_KI], ks, ax[..., K.A_TMAX], Ts)
        out["q"].append(qm)
        out["err"].append(jc - qm)
        out["tau"].append(tau)
        out["f"].append(f)
        out["internal"].append(np.linalg.norm(FM @ inp.B))
        out["R"].append(R.copy())
        out["Xc"].append(x[o : o + 3].copy())
        qprev = qm
        ns = inp.nsub * K.REFINE_FACTOR if t < refine_until else inp.nsub
        for _ in range(ns):
            x, v, R = ros2_step_ref(inp, x, v, R, Ts / ns, tau, azc, locked, mode)
    return {k: np.array(val) for k, val in out.items()}
