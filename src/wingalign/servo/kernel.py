"""Compiled (numba) kernel of the servo simulation: plant, integrator, drives, supervisor.

The plant (SPEC.md symbols; N positioners, nv = 3N + 6 velocity coordinates):

* axis k of positioner i, joint coordinate j (m): ``M j'' = tau / k_s - h - G - F_c - c_v j'``
  with M = carriage mass + J / k_s^2 (x: m1+m2+m3, y: m2+m3, z: m3), k_s = l eta / 2 pi,
  h the force of the end-effector on the wing in the positioner's axes, G = m3 g0 on z,
  F_c = mu |N| tanh(j' / v_s) the regularised Coulomb friction (N the rail normal load of
  SPEC.md, or the rod's side load on z), c_v the viscous coefficient.
* the wing, a rigid body: centre of mass Xc (m, {F}), rotation R ({M} -> {F}), body rate
  omega (rad/s, {M}):  m_B Xc'' = m_B g + sum f_i,  I omega' + omega x I omega =
  sum rho_i x R^T f_i, with rho_i = r_i - c.
* contact i, a 3D spring-damper between the end-effector centre e_i and the wing point
  p_i = Xc + R rho_i: f_i = K (e_i - p_i) + C (e_i' - p_i'), the force on the wing in {F}.
  A released cup (vacuum lost) only pushes along its normal n (f_i . R n >= 0, else no
  force), its tangential force capped at mu_cup times the normal force.

Integrator: ROS2, the two-stage linearly implicit Rosenbrock-W method of Verwer et al.
(1999) with gamma = 1 + 1/sqrt(2): L-stable and of order 2 for *any* matrix A in place of
the Jacobian (a W-method), so A holds only the stiff part (contact springs and dampers
with R frozen over the step, friction slopes); the rest (gyroscopic terms, gravity,
normal-load changes) is explicit. The rotation is advanced on SO(3) in local exponential
coordinates R = R_n exp([xi]x) (Runge-Kutta-Munthe-Kaas), xi reset to 0 every step. The
linear stage systems (I - gamma h A) k = F are reduced exactly to the nv velocity unknowns
(kx = Fx + gamma h kv) and solved by LU with partial pivoting.

Everything here is plain loops over small arrays; :mod:`wingalign.servo.reference` is the
numpy oracle of the step and of the drive law, :mod:`wingalign.servo.inputs` builds the
inputs. The servo loop (:func:`simulate_kernel`) is a sequence of named per-tick steps,
inlined at the Numba IR level (``inline="always"``): as separate calls they measured
~10 % slower at one integrator step per servo period.

The kernel stays in this one file on purpose: Numba's on-disk cache (``cache=True``) does
not see changes in functions or constants defined in other files, so a kernel split over
several modules could silently run stale compiled code after an edit.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

GAMMA = 1.0 + 1.0 / math.sqrt(2.0)

# per-axis parameter slots of ``ax`` (N, 3, NAX)
A_MINV, A_KS, A_MU, A_VISC, A_GRAV, A_ENC, A_KP, A_KV, A_KI, A_TMAX = range(10)
NAX = 10
# per-positioner slots of ``pp`` (N, NPP)
P_M123, P_M23, P_M3, P_MUCUP = range(4)
NPP = 4
# scalar slots of ``sc``
S_MB, S_K, S_C, S_VS, S_G0, S_TS = range(6)
NSC = 6
# per-axis fault slots of ``fax`` (N, 3, NFA); times are inf when the fault is absent
F_STALL_T, F_OFF_T, F_OFF_V, F_LAG_T, F_LAG_N, F_BRAKE_DT = range(6)
NFA = 6
# supervisor / run slots of ``sup``
U_MAXERR, U_MAXINT, U_STOPT, U_VACDELAY, U_VSTAND, U_FF, U_ESTOP_T = range(7)
NSUP = 7
# cup slots of ``cup`` (N, NCUP); the check flags are 0/1
C_HOLD, C_PRESS, C_SF, C_MUS, C_CHK_HOLD, C_CHK_PRESS, C_CHK_SLIP = range(7)
NCUP = 7
# plan slots (Tp, N, 3, NPL)
L_J, L_V, L_A, L_TNF, L_TFR, L_P = range(6)
NPL = 6
# scalar record slots of ``rec_s`` (T, NRS)
R_INT, R_POSE, R_STATE, R_TAU_P, R_X = 0, 1, 2, 3, 4  # R_X..R_X+2: the wing's centre of mass Xc in {F}, m
R_R = 7  # R_R..R_R+8: the wing rotation R, row-major
NRS = 16
# event / statistics slots of ``ev`` (NEV,)
E_DET, E_STOP, E_REASON, E_REASON_I, E_REASON_K, E_MAXINT, E_MAXINT_T, E_SAT, E_VAC, E_MAXPOSE, E_BAD, E_TIMEOUT = range(12)
NEV = 12
# reason codes
REASON_NONE, REASON_FERR, REASON_INT, REASON_VAC, REASON_ESTOP = 0, 1, 2, 3, 4
# supervisor states
RUN, STOPPING, STOPPED = 0, 1, 2
#: after an axis locks, a cup releases, an e-stop freezes the command or an encoder offset or
#: a lag starts (a jump of the plant or of the torque), the step is divided by
#: REFINE_FACTOR for REFINE_TIME seconds: the contact rings at ~200 Hz after the jump
REFINE_FACTOR = 8
REFINE_TIME = 0.05


@njit(cache=True)
def expso3(xi, out):
    """Rodrigues: out (3, 3) = exp([xi]x), xi (3,) rad."""
    th2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]
    if th2 < 1e-12:
        a = 1.0 - th2 / 6.0
        b = 0.5 - th2 / 24.0
    else:
        th = math.sqrt(th2)
        a = math.sin(th) / th
        b = (1.0 - math.cos(th)) / th2
    x, y, z = xi[0], xi[1], xi[2]
    # K = skew(xi); K^2 = xi xi^T - th2 I
    out[0, 0] = 1.0 + b * (x * x - th2)
    out[0, 1] = -a * z + b * x * y
    out[0, 2] = a * y + b * x * z
    out[1, 0] = a * z + b * x * y
    out[1, 1] = 1.0 + b * (y * y - th2)
    out[1, 2] = -a * x + b * y * z
    out[2, 0] = -a * y + b * x * z
    out[2, 1] = a * x + b * y * z
    out[2, 2] = 1.0 + b * (z * z - th2)


@njit(cache=True)
def _matmul3(A, B, out):
    """out (3, 3) = A B, A and B (3, 3)."""
    for i in range(3):
        for j in range(3):
            s = 0.0
            for k in range(3):
                s += A[i, k] * B[k, j]
            out[i, j] = s


@njit(cache=True)
def contact_forces(x, v, R, G, borig, rho, normal, pp, sc, mode, f, Pi):
    """Contact forces f (N, 3) on the wing in {F}, N, and their Jacobian projectors Pi (N, 3, 3).

    x, v: (nv,) positions [j (3N), Xc, xi] and velocities [j', Xc', omega]; R: (3, 3) the
    wing rotation (already including exp(xi)). mode: (N,) 0 held cup, 1 released cup.
    """
    N = G.shape[0]
    o = 3 * N
    K = sc[S_K]
    C = sc[S_C]
    w = v[o + 3 : o + 6]
    wF = np.empty(3)
    for a in range(3):
        wF[a] = R[a, 0] * w[0] + R[a, 1] * w[1] + R[a, 2] * w[2]
    fs = np.empty(3)
    Rr = np.empty(3)
    for i in range(N):
        for a in range(3):
            Rr[a] = R[a, 0] * rho[i, 0] + R[a, 1] * rho[i, 1] + R[a, 2] * rho[i, 2]
        # velocity of the wing point: Xc' + wF x (R rho)
        c0 = wF[1] * Rr[2] - wF[2] * Rr[1]
        c1 = wF[2] * Rr[0] - wF[0] * Rr[2]
        c2 = wF[0] * Rr[1] - wF[1] * Rr[0]
        for a in range(3):
            e = borig[i, a] + G[i, a, 0] * x[3 * i] + G[i, a, 1] * x[3 * i + 1] + G[i, a, 2] * x[3 * i + 2]
            ed = G[i, a, 0] * v[3 * i] + G[i, a, 1] * v[3 * i + 1] + G[i, a, 2] * v[3 * i + 2]
            cw = c0 if a == 0 else (c1 if a == 1 else c2)
            fs[a] = K * (e - x[o + a] - Rr[a]) + C * (ed - v[o + a] - cw)
        if mode[i] == 0:
            for a in range(3):
                f[i, a] = fs[a]
                for b in range(3):
                    Pi[i, a, b] = 1.0 if a == b else 0.0
        else:
            n0 = R[0, 0] * normal[i, 0] + R[0, 1] * normal[i, 1] + R[0, 2] * normal[i, 2]
            n1 = R[1, 0] * normal[i, 0] + R[1, 1] * normal[i, 1] + R[1, 2] * normal[i, 2]
            n2 = R[2, 0] * normal[i, 0] + R[2, 1] * normal[i, 1] + R[2, 2] * normal[i, 2]
            fn = fs[0] * n0 + fs[1] * n1 + fs[2] * n2
            if fn <= 0.0:
                for a in range(3):
                    f[i, a] = 0.0
                    for b in range(3):
                        Pi[i, a, b] = 0.0
            else:
                t0, t1, t2 = fs[0] - fn * n0, fs[1] - fn * n1, fs[2] - fn * n2
                nt = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
                cap = pp[i, P_MUCUP] * fn
                sc_t = 1.0
                stick = True
                if nt > cap:
                    sc_t = cap / nt if nt > 0.0 else 0.0
                    stick = False
                f[i, 0] = fn * n0 + sc_t * t0
                f[i, 1] = fn * n1 + sc_t * t1
                f[i, 2] = fn * n2 + sc_t * t2
                nn = (n0, n1, n2)
                for a in range(3):
                    for b in range(3):
                        Pi[i, a, b] = (1.0 if a == b else 0.0) if stick else nn[a] * nn[b]


@njit(cache=True)
def accelerations(x, v, R, tau, azc, locked, ax, pp, G, borig, rho, normal, Iw, Iinv, gvec, sc, mode, f, Pi, acc, frd):
    """Right-hand side of the velocity equations.

    tau: (N, 3) motor torques, N m (zero-order hold); azc: (N,) commanded z acceleration
    (m/s^2) in the normal loads; locked: (N, 3) 0/1 (a locked axis does not move).
    Writes acc (nv,) (m/s^2, rad/s^2), f (N, 3) N, Pi (N, 3, 3), frd (N, 3) friction slope
    dF/dj' (N s/m).
    """
    N = G.shape[0]
    o = 3 * N
    contact_forces(x, v, R, G, borig, rho, normal, pp, sc, mode, f, Pi)
    g0 = sc[S_G0]
    vs = sc[S_VS]
    h = np.empty(3)
    for i in range(N):
        for a in range(3):
            h[a] = G[i, 0, a] * f[i, 0] + G[i, 1, a] * f[i, 1] + G[i, 2, a] * f[i, 2]
        nx = abs(pp[i, P_M123] * g0 + h[2] + pp[i, P_M3] * azc[i])
        ny = abs(pp[i, P_M23] * g0 + h[2] + pp[i, P_M3] * azc[i])
        nz = math.sqrt(h[0] * h[0] + h[1] * h[1])
        for k in range(3):
            idx = 3 * i + k
            if locked[i, k] != 0:
                acc[idx] = 0.0
                frd[i, k] = 0.0
                continue
            nl = nx if k == 0 else (ny if k == 1 else nz)
            th = math.tanh(v[idx] / vs)
            mu = ax[i, k, A_MU]
            fr = mu * nl * th + ax[i, k, A_VISC] * v[idx]
            frd[i, k] = mu * nl * (1.0 - th * th) / vs + ax[i, k, A_VISC]
            acc[idx] = ax[i, k, A_MINV] * (tau[i, k] / ax[i, k, A_KS] - h[k] - ax[i, k, A_GRAV] - fr)
    mb = sc[S_MB]
    for a in range(3):
        s = 0.0
        for i in range(N):
            s += f[i, a]
        acc[o + a] = gvec[a] + s / mb
    # moments in {M}: sum rho_i x (R^T f_i) - omega x I omega
    mom = np.zeros(3)
    fm = np.empty(3)
    for i in range(N):
        for a in range(3):
            fm[a] = R[0, a] * f[i, 0] + R[1, a] * f[i, 1] + R[2, a] * f[i, 2]
        mom[0] += rho[i, 1] * fm[2] - rho[i, 2] * fm[1]
        mom[1] += rho[i, 2] * fm[0] - rho[i, 0] * fm[2]
        mom[2] += rho[i, 0] * fm[1] - rho[i, 1] * fm[0]
    w = v[o + 3 : o + 6]
    Iwv = np.empty(3)
    for a in range(3):
        Iwv[a] = Iw[a, 0] * w[0] + Iw[a, 1] * w[1] + Iw[a, 2] * w[2]
    mom[0] -= w[1] * Iwv[2] - w[2] * Iwv[1]
    mom[1] -= w[2] * Iwv[0] - w[0] * Iwv[2]
    mom[2] -= w[0] * Iwv[1] - w[1] * Iwv[0]
    for a in range(3):
        acc[o + 3 + a] = Iinv[a, 0] * mom[0] + Iinv[a, 1] * mom[1] + Iinv[a, 2] * mom[2]


@njit(cache=True)
def position_rates(x, v, locked, out):
    """x' = [j' (0 when locked), Xc', dexp^-1(xi) omega] : (nv,)."""
    N = locked.shape[0]
    o = 3 * N
    for i in range(N):
        for k in range(3):
            out[3 * i + k] = 0.0 if locked[i, k] != 0 else v[3 * i + k]
    for a in range(3):
        out[o + a] = v[o + a]
    xi = x[o + 3 : o + 6]
    w = v[o + 3 : o + 6]
    c0 = xi[1] * w[2] - xi[2] * w[1]
    c1 = xi[2] * w[0] - xi[0] * w[2]
    c2 = xi[0] * w[1] - xi[1] * w[0]
    d0 = xi[1] * c2 - xi[2] * c1
    d1 = xi[2] * c0 - xi[0] * c2
    d2 = xi[0] * c1 - xi[1] * c0
    out[o + 3] = w[0] + 0.5 * c0 + d0 / 12.0
    out[o + 4] = w[1] + 0.5 * c1 + d1 / 12.0
    out[o + 5] = w[2] + 0.5 * c2 + d2 / 12.0


@njit(cache=True)
def coupling_blocks(R, Pi, locked, ax, G, rho, Iinv, sc, L9, PE9):
    """Per-contact blocks of the stiff Jacobian: A_x = K sum L_i Pi_i E_i, A_v = C sum L_i Pi_i E_i.

    E_i (3 x 9) maps the 9 coordinates (axes of positioner i, wing translation, wing rotation)
    to the contact displacement; L_i (9 x 3) maps a contact force to their accelerations.
    Writes L9 (N, 9, 3) and PE9 = Pi_i E_i (N, 3, 9).
    """
    N = G.shape[0]
    mb = sc[S_MB]
    E = np.zeros((3, 9))
    S = np.zeros((3, 3))  # [rho_i]x (its diagonal stays 0)
    RS = np.empty((3, 3))
    SRt = np.empty((3, 3))
    ISRt = np.empty((3, 3))
    for i in range(N):
        # Rrho_x = R [rho]x
        r = rho[i]
        S[0, 1], S[0, 2] = -r[2], r[1]
        S[1, 0], S[1, 2] = r[2], -r[0]
        S[2, 0], S[2, 1] = -r[1], r[0]
        _matmul3(R, S, RS)
        for a in range(3):
            for b in range(3):
                E[a, b] = G[i, a, b]
                E[a, 3 + b] = -1.0 if a == b else 0.0
                E[a, 6 + b] = RS[a, b]
        for a in range(3):
            for c in range(9):
                s = 0.0
                for b in range(3):
                    s += Pi[i, a, b] * E[b, c]
                PE9[i, a, c] = s
        # L rows: axes of i: -diag(Minv) G^T ; wing translation: I/mb ; rotation: Iinv [rho]x R^T
        for k in range(3):
            for b in range(3):
                L9[i, k, b] = 0.0 if locked[i, k] != 0 else -ax[i, k, A_MINV] * G[i, b, k]
        for a in range(3):
            for b in range(3):
                L9[i, 3 + a, b] = (1.0 / mb) if a == b else 0.0
        # Iinv S R^T, with S R^T = -(R S)^T as S is skew
        for a in range(3):
            for b in range(3):
                SRt[a, b] = -RS[b, a]
        _matmul3(Iinv, SRt, ISRt)
        for a in range(3):
            for b in range(3):
                L9[i, 6 + a, b] = ISRt[a, b]


@njit(cache=True)
def _cols(i, N, c):
    """Global index of local coordinate c (0..8) of contact i."""
    if c < 3:
        return 3 * i + c
    return 3 * N + (c - 3)


@njit(cache=True)
def stiff_matrix(L9, PE9, frd, locked, ax, sc, h, S):
    """S = I - gamma h A_v - (gamma h)^2 A_x (nv x nv), the reduced stage matrix."""
    N = L9.shape[0]
    nv = S.shape[0]
    gh = GAMMA * h
    alpha = gh * sc[S_C] + gh * gh * sc[S_K]
    for p in range(nv):
        for q in range(nv):
            S[p, q] = 1.0 if p == q else 0.0
    for i in range(N):
        for k in range(3):
            if locked[i, k] == 0:
                S[3 * i + k, 3 * i + k] += gh * ax[i, k, A_MINV] * frd[i, k]
    for i in range(N):
        for r in range(9):
            p = _cols(i, N, r)
            for c in range(9):
                q = _cols(i, N, c)
                s = 0.0
                for b in range(3):
                    s += L9[i, r, b] * PE9[i, b, c]
                S[p, q] -= alpha * s


@njit(cache=True)
def add_ax_times(L9, PE9, sc, scale, bx, out):
    """out += scale * A_x bx, with A_x = K sum L_i Pi_i E_i (bx, out: (nv,))."""
    N = L9.shape[0]
    K = sc[S_K]
    t = np.empty(3)
    for i in range(N):
        for b in range(3):
            s = 0.0
            for c in range(9):
                s += PE9[i, b, c] * bx[_cols(i, N, c)]
            t[b] = s
        for r in range(9):
            s = 0.0
            for b in range(3):
                s += L9[i, r, b] * t[b]
            out[_cols(i, N, r)] += scale * K * s


@njit(cache=True)
def lu_factor(A, piv):
    """In-place LU with partial pivoting (Doolittle), A (n, n); piv (n,) int."""
    n = A.shape[0]
    for k in range(n):
        p = k
        m = abs(A[k, k])
        for r in range(k + 1, n):
            if abs(A[r, k]) > m:
                m = abs(A[r, k])
                p = r
        piv[k] = p
        if p != k:
            for c in range(n):
                tmp = A[k, c]
                A[k, c] = A[p, c]
                A[p, c] = tmp
        d = A[k, k]
        for r in range(k + 1, n):
            A[r, k] /= d
            l = A[r, k]
            if l != 0.0:
                for c in range(k + 1, n):
                    A[r, c] -= l * A[k, c]


@njit(cache=True)
def lu_solve(A, piv, b):
    """Solve in place with the factors of :func:`lu_factor`; b (n,)."""
    n = A.shape[0]
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for r in range(n):
        s = b[r]
        for c in range(r):
            s -= A[r, c] * b[c]
        b[r] = s
    for r in range(n - 1, -1, -1):
        s = b[r]
        for c in range(r + 1, n):
            s -= A[r, c] * b[c]
        b[r] = s / A[r, r]


@njit(cache=True)
def ros2_step(x, v, R, h, tau, azc, locked, ax, pp, G, borig, rho, normal, Iw, Iinv, gvec, sc, mode):
    """One ROS2 step of length h (s); updates x, v, R in place (x's xi part is 0 on entry/exit)."""
    N = G.shape[0]
    nv = x.shape[0]
    o = 3 * N
    f = np.empty((N, 3))
    Pi = np.empty((N, 3, 3))
    frd = np.empty((N, 3))
    acc = np.empty(nv)
    Fx = np.empty(nv)
    L9 = np.empty((N, 9, 3))
    PE9 = np.empty((N, 3, 9))
    S = np.empty((nv, nv))
    piv = np.empty(nv, dtype=np.int64)
    gh = GAMMA * h
    # stage 1 at y_n
    accelerations(x, v, R, tau, azc, locked, ax, pp, G, borig, rho, normal, Iw, Iinv, gvec, sc, mode, f, Pi, acc, frd)
    position_rates(x, v, locked, Fx)
    coupling_blocks(R, Pi, locked, ax, G, rho, Iinv, sc, L9, PE9)
    stiff_matrix(L9, PE9, frd, locked, ax, sc, h, S)
    lu_factor(S, piv)
    k1v = acc.copy()
    add_ax_times(L9, PE9, sc, gh, Fx, k1v)
    lu_solve(S, piv, k1v)
    k1x = Fx + gh * k1v
    # stage 2 at y_n + h k1
    x1 = x + h * k1x
    v1 = v + h * k1v
    E1 = np.empty((3, 3))
    expso3(x1[o + 3 : o + 6], E1)
    R1 = np.empty((3, 3))
    _matmul3(R, E1, R1)
    accelerations(x1, v1, R1, tau, azc, locked, ax, pp, G, borig, rho, normal, Iw, Iinv, gvec, sc, mode, f, Pi, acc, frd)
    position_rates(x1, v1, locked, Fx)
    bx = Fx - 2.0 * k1x
    k2v = acc - 2.0 * k1v
    add_ax_times(L9, PE9, sc, gh, bx, k2v)
    lu_solve(S, piv, k2v)
    k2x = bx + gh * k2v
    for p in range(nv):
        x[p] += h * (1.5 * k1x[p] + 0.5 * k2x[p])
        v[p] += h * (1.5 * k1v[p] + 0.5 * k2v[p])
    expso3(x[o + 3 : o + 6], E1)
    _matmul3(R, E1, R1)
    for a in range(3):
        for b in range(3):
            R[a, b] = R1[a, b]
    x[o + 3] = 0.0
    x[o + 4] = 0.0
    x[o + 5] = 0.0


@njit(cache=True)
def _interp(plan, tp, Ts, i, k, slot):
    """Plan value at plan time tp (s), linear between servo ticks; held after the end."""
    Tp = plan.shape[0]
    u = tp / Ts
    n = int(math.floor(u))
    if n >= Tp - 1:
        return plan[Tp - 1, i, k, slot]
    if n < 0:
        return plan[0, i, k, slot]
    a = u - n
    return (1.0 - a) * plan[n, i, k, slot] + a * plan[n + 1, i, k, slot]


@njit(cache=True)
def drive_torque(jr, vr, tr, qm, vm, integ, ff, kp, kv, ki, ks, tmax, Ts):
    """Cascaded position-P / velocity-PI drive law of one axis.

    jr, vr: reference position (m) and speed (m/s); tr: torque feed-forward (N m);
    qm, vm: measured position and speed; integ: velocity-loop integrator (N); ff: 0/1.
    Returns (tau (N m), new integ (N), saturated 0/1). Conditional integration: the
    integrator does not move while the torque is saturated in the direction of the error.
    """
    vref = ff * vr + kp * (jr - qm)
    ev = vref - vm
    Fc = kv * ev + integ + ff * tr / ks
    tau = ks * Fc
    sat = 0
    if tau > tmax:
        tau = tmax
        sat = 1
    elif tau < -tmax:
        tau = -tmax
        sat = 1
    if sat == 0 or (ev * tau < 0.0):
        integ = integ + ki * ev * Ts
    return tau, integ, sat


@njit(cache=True)
def cup_margin(fM, n, cupi, released):
    """Cup margins of one end-effector (N): (hold, press, slip); NaN where unchecked.

    fM: (3,) force of the cup on the wing in {M}; n: (3,) unit normal into the wing;
    cupi: (NCUP,) the cup's limits; released: the cup has lost its vacuum (hold = 0).
    hold: f_n + hold / sf >= 0; press: f_n - min_press >= 0;
    slip: mu (f_n + hold) / sf - |f_t| >= 0 (hold taken as 0 when unset).
    """
    fn = fM[0] * n[0] + fM[1] * n[1] + fM[2] * n[2]
    t0, t1, t2 = fM[0] - fn * n[0], fM[1] - fn * n[1], fM[2] - fn * n[2]
    ft = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
    hold = cupi[C_HOLD]
    if released or not cupi[C_CHK_HOLD] > 0:
        hold = 0.0
    sf = cupi[C_SF]
    mh = fn + hold / sf if (cupi[C_CHK_HOLD] > 0 or released) else np.nan
    mp = fn - cupi[C_PRESS] if cupi[C_CHK_PRESS] > 0 else np.nan
    ms = cupi[C_MUS] * (fn + hold) / sf - ft if cupi[C_CHK_SLIP] > 0 else np.nan
    return mh, mp, ms


# ---------------------------------------------------------------------------
# The servo loop: one tick = faults, CNC command, encoders, observation,
# supervisor, drives, standstill, record, path time, plant integration.
# The steps are inlined into simulate_kernel (inline="always", see the module docstring).
# ---------------------------------------------------------------------------


@njit(cache=True, inline="always")
def _reset_outputs(ev, maxerr, cupmin):
    """Events NaN but the counters and peaks (0) and the reason (none); maxerr 0, cupmin NaN."""
    for a in range(NEV):
        ev[a] = np.nan
    ev[E_MAXINT] = 0.0
    ev[E_MAXPOSE] = 0.0
    ev[E_SAT] = 0.0
    ev[E_BAD] = 0.0
    ev[E_TIMEOUT] = 0.0
    ev[E_REASON] = REASON_NONE
    for i in range(maxerr.shape[0]):
        for k in range(3):
            maxerr[i, k] = 0.0
            cupmin[i, k] = np.nan


@njit(cache=True, inline="always")
def _start_faults(t, Ts, eps, fax, frel, locked, v, mode, refine_until, vac_t, ev):
    """Axis and cup faults that start at tick time t (s): a stall locks its axis (speed 0),
    a release frees its cup (the first one sets vac_t and ev[E_VAC]); a stall, a release,
    an encoder offset or a lag that starts refines the steps. Returns (refine_until, vac_t)."""
    N = locked.shape[0]
    for i in range(N):
        for k in range(3):
            if locked[i, k] == 0 and t >= fax[i, k, F_STALL_T] - eps:
                locked[i, k] = 1
                v[3 * i + k] = 0.0
                refine_until = t + REFINE_TIME
            for slot in (F_OFF_T, F_LAG_T):  # an encoder offset or a lag starts: a torque jump
                if fax[i, k, slot] - eps <= t < fax[i, k, slot] + Ts - eps:
                    refine_until = t + REFINE_TIME
        if mode[i] == 0 and t >= frel[i] - eps:
            mode[i] = 1
            refine_until = t + REFINE_TIME
            if t < vac_t:
                vac_t = t
                ev[E_VAC] = i
    return refine_until, vac_t


@njit(cache=True, inline="always")
def _apply_brakes(t, estop_t, eps, fax, braked, locked, v):
    """After an e-stop at estop_t (s), lock each axis whose brake delay has passed at t (s).
    Returns True if a brake closed now."""
    closed = False
    for i in range(braked.shape[0]):
        for k in range(3):
            if braked[i, k] == 0 and t >= estop_t + fax[i, k, F_BRAKE_DT] - eps:
                braked[i, k] = 1
                locked[i, k] = 1
                v[3 * i + k] = 0.0
                closed = True
    return closed


@njit(cache=True, inline="always")
def _lock_all(braked, locked, v):
    """Stop category 1: every brake that is still open closes (its axis locks, speed 0)."""
    for i in range(braked.shape[0]):
        for k in range(3):
            if braked[i, k] == 0:
                braked[i, k] = 1
                locked[i, k] = 1
                v[3 * i + k] = 0.0


@njit(cache=True, inline="always")
def _cnc_command(n, tp, r, rd, plan, ax, sc, jc, vc, tc, azc, hist):
    """CNC command of tick n at the path time tp (s), the path advancing at the rate r
    (1: as planned, 0: stopped) changing at rd (1/s).

    Writes jc (N, 3) m, vc (N, 3) m/s, the torque feed-forward tc (N, 3) N m (inverse
    dynamics, corrected for the path rate, plus the plan's Coulomb part shaped like the
    plant's tanh(v / v_s)), azc (N,) the commanded z acceleration m/s^2, and hist[n].
    """
    Ts = sc[S_TS]
    for i in range(jc.shape[0]):
        for k in range(3):
            jp = _interp(plan, tp, Ts, i, k, L_J)
            vp = _interp(plan, tp, Ts, i, k, L_V)
            ap = _interp(plan, tp, Ts, i, k, L_A)
            jc[i, k] = jp
            vc[i, k] = vp * r
            acmd = ap * r * r + vp * rd
            m_eff_ks = ax[i, k, A_KS] / ax[i, k, A_MINV]
            tff = _interp(plan, tp, Ts, i, k, L_TNF) + m_eff_ks * (acmd - ap) + ax[i, k, A_KS] * ax[i, k, A_VISC] * vc[i, k]
            # Coulomb part of the plan's torque (mu N sign(v)), shaped like the plant's
            # tanh(v / v_s); 0 once the command stands still
            tff += _interp(plan, tp, Ts, i, k, L_TFR) * math.tanh(abs(vc[i, k]) / sc[S_VS])
            tc[i, k] = tff
            if k == 2:
                azc[i] = acmd
            hist[n, i, k, 0] = jc[i, k]
            hist[n, i, k, 1] = vc[i, k]
            hist[n, i, k, 2] = tc[i, k]


@njit(cache=True, inline="always")
def _encoders(t, eps, x, fax, ax, qm):
    """Encoder readings qm (N, 3) m at t (s): the joint plus any offset fault, quantised."""
    for i in range(qm.shape[0]):
        for k in range(3):
            off = 0.0
            if t >= fax[i, k, F_OFF_T] - eps:
                off = fax[i, k, F_OFF_V]
            res = ax[i, k, A_ENC]
            qm[i, k] = res * math.floor((x[3 * i + k] + off) / res + 0.5)


@njit(cache=True, inline="always")
def _internal_force(R, f, B, FM):
    """|B^T F_M|, N: the null-space part of the contact forces f (N, 3) {F} taken in {M}
    (written to FM (3N,))."""
    N = f.shape[0]
    for i in range(N):
        for a in range(3):
            FM[3 * i + a] = R[0, a] * f[i, 0] + R[1, a] * f[i, 1] + R[2, a] * f[i, 2]
    s2 = 0.0
    for c in range(B.shape[1]):
        s = 0.0
        for p in range(3 * N):
            s += B[p, c] * FM[p]
        s2 += s * s
    return math.sqrt(s2)


@njit(cache=True, inline="always")
def _pose_error(tp, Ts, x, R, rho, plan):
    """Largest distance (m) of a wing attachment point Xc + R rho_i from the plan's at tp (s)."""
    o = 3 * rho.shape[0]
    pose = 0.0
    for i in range(rho.shape[0]):
        d2 = 0.0
        for a in range(3):
            pa = x[o + a] + R[a, 0] * rho[i, 0] + R[a, 1] * rho[i, 1] + R[a, 2] * rho[i, 2]
            dd = pa - _interp(plan, tp, Ts, i, a, L_P)
            d2 += dd * dd
        if d2 > pose * pose:
            pose = math.sqrt(d2)
    return pose


@njit(cache=True, inline="always")
def _update_cup_minima(FM, normal, cup, mode, fm, nrm, cupi, cupmin):
    """cupmin (N, 3) = the least cup margins (hold, press, slip) so far, N, given the
    forces FM (3N,) on the wing in {M}; unchecked margins leave NaN. fm (3,), nrm (3,),
    cupi (NCUP,): scratch."""
    for i in range(cupmin.shape[0]):
        for a in range(3):
            fm[a] = FM[3 * i + a]
            nrm[a] = normal[i, a]
        for c in range(NCUP):
            cupi[c] = cup[i, c]
        mm = cup_margin(fm, nrm, cupi, mode[i] != 0)
        for c in range(3):
            if not math.isnan(mm[c]) and (math.isnan(cupmin[i, c]) or mm[c] < cupmin[i, c]):
                cupmin[i, c] = mm[c]


@njit(cache=True, inline="always")
def _following_errors(jc, qm, maxerr):
    """Update the peaks maxerr (N, 3) m of |jc - qm|; returns (worst m, its i, its k)."""
    worst = 0.0
    wi, wk = -1, -1
    for i in range(jc.shape[0]):
        for k in range(3):
            e = abs(jc[i, k] - qm[i, k])
            if e > maxerr[i, k]:
                maxerr[i, k] = e
            if e > worst:
                worst = e
                wi, wk = i, k
    return worst, wi, wk


@njit(cache=True, inline="always")
def _trip(t, eps, worst, wi, wk, fint, vac_t, sup, ev):
    """The supervisor's check in state run: the reason code that trips now (REASON_NONE if
    none), in order following error, internal force, vacuum switch; writes the culprit to
    ev[E_REASON_I], ev[E_REASON_K]."""
    trig = REASON_NONE
    if worst > sup[U_MAXERR]:
        trig = REASON_FERR
        ev[E_REASON_I] = wi
        ev[E_REASON_K] = wk
    elif fint > sup[U_MAXINT]:
        trig = REASON_INT
    elif t >= vac_t + sup[U_VACDELAY] - eps:
        trig = REASON_VAC
        ev[E_REASON_I] = ev[E_VAC]
    return trig


@njit(cache=True, inline="always")
def _lagged_command(n, Ts, fax, hist, i, k):
    """The command (j m, v m/s, tau_ff N m) a lagging drive (i, k) sees at tick n: that of
    F_LAG_N ticks earlier, not before the lag started."""
    kl = int(math.floor(fax[i, k, F_LAG_T] / Ts + 0.5))
    if kl < 0:
        kl = 0
    m = n - int(fax[i, k, F_LAG_N])
    if m < kl:
        m = kl
    if m > n:
        m = n
    return hist[m, i, k, 0], hist[m, i, k, 1], hist[m, i, k, 2]


@njit(cache=True, inline="always")
def _drives(n, t, Ts, eps, ff, ax, fax, hist, braked, jc, vc, tc, qm, qprev, integ, tau):
    """Drive torques tau (N, 3) N m of tick n at t (s), 0 on a braked axis; the integrators
    integ (N, 3) N updated; the measured speed is the backward difference of the encoder
    (qprev: the previous reading). Returns the number of saturated drives."""
    nsat = 0
    for i in range(jc.shape[0]):
        for k in range(3):
            res_v = (qm[i, k] - qprev[i, k]) / Ts
            if braked[i, k] != 0:
                tau[i, k] = 0.0
                continue
            jr, vr, tr = jc[i, k], vc[i, k], tc[i, k]
            if t >= fax[i, k, F_LAG_T] - eps:
                jr, vr, tr = _lagged_command(n, Ts, fax, hist, i, k)
            tq, integ[i, k], sat = drive_torque(
                jr, vr, tr, qm[i, k], res_v, integ[i, k], ff, ax[i, k, A_KP], ax[i, k, A_KV], ax[i, k, A_KI], ax[i, k, A_KS], ax[i, k, A_TMAX], Ts
            )
            tau[i, k] = tq
            nsat += sat
    return nsat


@njit(cache=True, inline="always")
def _at_standstill(v, N, vstand):
    """All axes slower than vstand (m/s)."""
    still = True
    for p in range(3 * N):
        if abs(v[p]) > vstand:
            still = False
    return still


@njit(cache=True, inline="always")
def _record(n, qm, jc, tau, f, fint, pose, state, tp, x, R, rec_ax, rec_f, rec_s):
    """Row n of the records (see :func:`simulate_kernel`)."""
    N = qm.shape[0]
    o = 3 * N
    for i in range(N):
        for k in range(3):
            rec_ax[n, i, k, 0] = qm[i, k]
            rec_ax[n, i, k, 1] = jc[i, k] - qm[i, k]
            rec_ax[n, i, k, 2] = tau[i, k]
            rec_f[n, i, k] = f[i, k]
    rec_s[n, R_INT] = fint
    rec_s[n, R_POSE] = pose
    rec_s[n, R_STATE] = state
    rec_s[n, R_TAU_P] = tp
    for a in range(3):
        rec_s[n, R_X + a] = x[o + a]
        for b in range(3):
            rec_s[n, R_R + 3 * a + b] = R[a, b]


@njit(cache=True, inline="always")
def _blank_records(first, n_ticks, rec_ax, rec_f, rec_s):
    """Rows first .. n_ticks - 1 of the records NaN (after a divergence)."""
    for m in range(first, n_ticks):
        for i in range(rec_ax.shape[1]):
            for k in range(3):
                for c in range(3):
                    rec_ax[m, i, k, c] = np.nan
                rec_f[m, i, k] = np.nan
        for c in range(NRS):
            rec_s[m, c] = np.nan


@njit(cache=True, inline="always")
def _path_rate(state, estopped, t, Ts, t_det, stop_time):
    """Rate (r, dr/dt 1/s) of the path time at the next tick t + Ts: 1 while running, 0 after
    an e-stop; in a controlled stop detected at t_det (s) it falls smoothly (smoothstep)
    from 1 to 0 over stop_time (s)."""
    if state == RUN:
        return 1.0, 0.0
    if estopped:
        return 0.0, 0.0
    u = (t + Ts - t_det) / stop_time
    if u >= 1.0:
        return 0.0, 0.0
    return 1.0 - u * u * (3.0 - 2.0 * u), -6.0 * u * (1.0 - u) / stop_time


@njit(cache=True, inline="always")
def _is_finite(x, v):
    """Every position and velocity coordinate is finite."""
    ok = True
    for p in range(x.shape[0]):
        if not math.isfinite(x[p]) or not math.isfinite(v[p]):
            ok = False
    return ok


@njit(cache=True, nogil=True)
def simulate_kernel(ax, pp, G, borig, rho, normal, Iw, Iinv, gvec, sc, cup, B, plan, fax, frel, sup, x0, R0, integ0, nsub, n_ticks, record, rec_ax, rec_f, rec_s, maxerr, cupmin, ev):
    """Run the servo loop for n_ticks servo periods (rows t = 0, Ts, ..., (n_ticks - 1) Ts).

    Inputs (see :func:`wingalign.servo.api.build_inputs`): ax (N, 3, NAX), pp (N, NPP), G (N, 3, 3)
    base rotations, borig (N, 3) m, rho (N, 3) m, normal (N, 3) cup normals in {M}, Iw, Iinv
    (3, 3), gvec (3,) m/s^2, sc (NSC,), cup (N, NCUP), B (3N, 3N - 6) null-space basis of W,
    plan (Tp, N, 3, NPL), fax (N, 3, NFA), frel (N,) release times (inf: none), sup (NSUP,),
    x0 (nv,), R0 (3, 3), integ0 (N, 3) N, nsub substeps per servo period.
    Outputs, written when record: rec_ax (T, N, 3, 3) [measured q m, following error m,
    torque N m], rec_f (T, N, 3) contact forces on the wing in {F} N, rec_s (T, NRS).
    Always: maxerr (N, 3) peak |following error| m, cupmin (N, 3) least cup margins N
    (NaN: unchecked), ev (NEV,) events and peaks.
    """
    N = G.shape[0]
    nv = 3 * N + 6
    Ts = sc[S_TS]
    # plant state: x = [j (3N), Xc, xi], v = [j', Xc', omega], R; drive integrators
    x = x0.copy()
    v = np.zeros(nv)
    R = R0.copy()
    integ = integ0.copy()
    locked = np.zeros((N, 3), dtype=np.int64)
    braked = np.zeros((N, 3), dtype=np.int64)
    mode = np.zeros(N, dtype=np.int64)
    tau = np.zeros((N, 3))
    azc = np.zeros(N)
    qm = np.empty((N, 3))
    qprev = np.empty((N, 3))
    jc = np.empty((N, 3))
    vc = np.empty((N, 3))
    tc = np.empty((N, 3))
    hist = np.empty((n_ticks, N, 3, 3))  # CNC commands (j, v, tau_ff) for lagging drives
    f = np.empty((N, 3))
    Pi = np.empty((N, 3, 3))
    FM = np.empty(3 * N)
    fm = np.empty(3)
    nrm = np.empty(3)
    cupi = np.empty(NCUP)
    # supervisor and path state: the path time tp advances at the rate r (changing at rd)
    state = RUN
    tp = 0.0
    r = 1.0
    rd = 0.0
    t_det = np.inf
    t_stop = np.inf
    estop_t = sup[U_ESTOP_T]
    estopped = False
    vac_t = np.inf
    ff = sup[U_FF]
    _reset_outputs(ev, maxerr, cupmin)
    eps = 1e-9 * Ts
    refine_until = -1.0  # finer steps until then, after a jump of the plant (lock, release)
    for n in range(n_ticks):
        t = n * Ts
        # --- faults that start now
        refine_until, vac_t = _start_faults(t, Ts, eps, fax, frel, locked, v, mode, refine_until, vac_t, ev)
        if not estopped and t >= estop_t - eps:
            estopped = True
            refine_until = t + REFINE_TIME  # the command stops dead: a torque jump
            if state == RUN:
                state = STOPPING
                t_det = t
                ev[E_REASON] = REASON_ESTOP
            r = 0.0
            rd = 0.0
        if estopped and _apply_brakes(t, estop_t, eps, fax, braked, locked, v):
            refine_until = t + REFINE_TIME
        # --- CNC command at the path time tp, measurement
        _cnc_command(n, tp, r, rd, plan, ax, sc, jc, vc, tc, azc, hist)
        _encoders(t, eps, x, fax, ax, qm)
        if n == 0:
            for i in range(N):
                for k in range(3):
                    qprev[i, k] = qm[i, k]
        # --- contact forces, internal force, pose error, cup margins
        contact_forces(x, v, R, G, borig, rho, normal, pp, sc, mode, f, Pi)
        fint = _internal_force(R, f, B, FM)
        pose = _pose_error(tp, Ts, x, R, rho, plan)
        _update_cup_minima(FM, normal, cup, mode, fm, nrm, cupi, cupmin)
        # --- supervisor
        worst, wi, wk = _following_errors(jc, qm, maxerr)
        if fint > ev[E_MAXINT]:
            ev[E_MAXINT] = fint
            ev[E_MAXINT_T] = t
        if pose > ev[E_MAXPOSE]:
            ev[E_MAXPOSE] = pose
        if state == RUN:
            trig = _trip(t, eps, worst, wi, wk, fint, vac_t, sup, ev)
            if trig != REASON_NONE:
                state = STOPPING
                t_det = t
                ev[E_REASON] = trig
        # --- drives
        ev[E_SAT] += _drives(n, t, Ts, eps, ff, ax, fax, hist, braked, jc, vc, tc, qm, qprev, integ, tau)
        # --- standstill
        if state == STOPPING and r == 0.0 and t_stop == np.inf:
            still = _at_standstill(v, N, sup[U_VSTAND])
            # at the latest stop_time after the ramp ended (2 stop_time after detection) the
            # power goes anyway: drives that still fight each other (a jammed axis) creep
            timeout = (not estopped) and t >= t_det + 2.0 * sup[U_STOPT] - eps
            if timeout and not still:
                ev[E_TIMEOUT] = 1.0
            if still or timeout:
                # stop category 1: at standstill the drives are switched off and the brakes hold
                state = STOPPED
                t_stop = t
                _lock_all(braked, locked, v)
                refine_until = t + REFINE_TIME
        # --- record
        if record:
            _record(n, qm, jc, tau, f, fint, pose, state, tp, x, R, rec_ax, rec_f, rec_s)
        for i in range(N):
            for k in range(3):
                qprev[i, k] = qm[i, k]
        # --- path time for the next tick
        rn, rdn = _path_rate(state, estopped, t, Ts, t_det, sup[U_STOPT])
        tp += 0.5 * (r + rn) * Ts
        r = rn
        rd = rdn
        # --- integrate the plant over the servo period
        ns = nsub * REFINE_FACTOR if t < refine_until else nsub
        hs = Ts / ns
        for s in range(ns):
            ros2_step(x, v, R, hs, tau, azc, locked, ax, pp, G, borig, rho, normal, Iw, Iinv, gvec, sc, mode)
        if not _is_finite(x, v):
            ev[E_BAD] = t + Ts
            if record:
                _blank_records(n + 1, n_ticks, rec_ax, rec_f, rec_s)
            break
    ev[E_DET] = t_det
    ev[E_STOP] = t_stop
