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
  force), its tangential force capped at mu_cup times the cup_normal force.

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

The kernel's inputs are a few flat float tables (per axis, per positioner, per cup, the
plan, the faults, the supervisor's limits, scalars) and its outputs a few record tables;
their slots are named by the module-level integer constants below (``AXIS_SCREW``,
``PLAN_JOINT``, ``EV_DETECTED_AT``, ...), which Numba freezes into the compiled code as
constants. :mod:`wingalign.servo.inputs` fills the tables by these names and
:class:`~wingalign.servo.inputs.ServoInputs` holds them under worded fields. Inside the
kernel the physics keeps the paper's symbols (G, rho, R, K, C, tau, x, v).

The kernel stays in this one file on purpose, slot constants included: Numba's on-disk
cache (``cache=True``) keys on this file and does not see changes in functions or
constants defined in other files, so a kernel split over several modules could silently
run stale compiled code after an edit (the ahead-of-time build of :func:`simulate_kernel`,
:mod:`wingalign.core.compiled`, keys on this file's whole source too). The functions are
decorated by ``wingalign.core.compiled.njit``: importing this module starts no numba.
"""
from __future__ import annotations

import math

import numpy as np
from wingalign.core.compiled import njit

GAMMA = 1.0 + 1.0 / math.sqrt(2.0)

# ---------------------------------------------------------------------------
# Slot layouts of the kernel's tables. Numba freezes these module-level integers into
# the compiled code as constants (no lookup at run time); the tables are filled by
# :mod:`wingalign.servo.inputs` and read back by :mod:`wingalign.servo.run`.
# ---------------------------------------------------------------------------

# ``axis_params`` (N, 3, AXIS_SLOTS): one row per axis (positioner i, axis k = x, y, z)
AXIS_INV_MASS = 0  # 1 / M, M = carriage masses + J / k_s^2, 1/kg
AXIS_SCREW = 1  # k_s = l eta / 2 pi, m of travel per rad of motor
AXIS_FRICTION = 2  # mu, Coulomb friction coefficient of the slide
AXIS_VISCOUS = 3  # c_v, viscous friction, N s/m
AXIS_WEIGHT = 4  # G = m3 g0 on z (0 on x, y), N
AXIS_ENCODER = 5  # encoder resolution, m
AXIS_KP = 6  # position-loop gain, 1/s
AXIS_KV = 7  # velocity-loop gain, N s/m
AXIS_KI = 8  # velocity-loop integral gain, N/m
AXIS_MAX_TORQUE = 9  # motor peak torque, N m (inf: none)
AXIS_SLOTS = 10

# ``positioner_params`` (N, POS_SLOTS)
POS_MASS_ON_X = 0  # m1 + m2 + m3, the mass the x rail carries, kg
POS_MASS_ON_Y = 1  # m2 + m3, kg
POS_MASS_ON_Z = 2  # m3, kg
POS_CUP_FRICTION = 3  # mu_cup, the released cup's tangential force cap over its normal force
POS_SLOTS = 4

# ``scalars`` (SCALAR_SLOTS,)
SCALAR_WING_MASS = 0  # m_B, kg
SCALAR_CONTACT_STIFFNESS = 1  # K, N/m
SCALAR_CONTACT_DAMPING = 2  # C, N s/m
SCALAR_FRICTION_SPEED = 3  # v_s of tanh(v / v_s), m/s
SCALAR_GRAVITY = 4  # g0, m/s^2
SCALAR_PERIOD = 5  # Ts, the servo period, s
SCALAR_SLOTS = 6

# ``axis_faults`` (N, 3, FAULT_SLOTS); times are inf when the fault is absent
FAULT_STALL_AT = 0  # the axis jams, s
FAULT_OFFSET_AT = 1  # the encoder starts reading FAULT_OFFSET more, s
FAULT_OFFSET = 2  # m
FAULT_LAG_AT = 3  # the drive starts seeing the command FAULT_LAG_TICKS ticks late, s
FAULT_LAG_TICKS = 4  # servo ticks
FAULT_BRAKE_DELAY = 5  # after an e-stop, the brake of this axis closes this much later, s
FAULT_SLOTS = 6

# ``supervisor`` (SUP_SLOTS,): the supervisor's limits and the run's switches
SUP_MAX_FOLLOWING_ERROR = 0  # m (inf: unchecked)
SUP_MAX_INTERNAL_FORCE = 1  # N (inf: unchecked)
SUP_STOP_TIME = 2  # length of the controlled stop's ramp, s
SUP_VACUUM_DELAY = 3  # a released cup is seen this long after, s (inf: unchecked)
SUP_STANDSTILL_SPEED = 4  # all axes slower: standstill, m/s
SUP_FEEDFORWARD = 5  # 1: velocity and torque feed-forward on, 0: off
SUP_ESTOP_AT = 6  # e-stop time, s (inf: none)
SUP_CUP_MARGIN = 7  # 1: trip when a held cup's margin (hold, press, slip, with its safety factor) goes below 0
SUP_SLOTS = 8

# ``cup_limits`` (N, CUP_SLOTS); the check flags are 0/1
CUP_HOLD = 0  # vacuum hold force, N
CUP_MIN_PRESS = 1  # least pressing force, N
CUP_SAFETY_FACTOR = 2  # sf
CUP_STATIC_FRICTION = 3  # mu_s of the slip condition
CUP_CHECK_HOLD = 4
CUP_CHECK_PRESS = 5
CUP_CHECK_SLIP = 6
CUP_SLOTS = 7

# ``plan`` (Tp, N, 3, PLAN_SLOTS): the inverse dynamics at each servo tick
PLAN_JOINT = 0  # joint position, m
PLAN_SPEED = 1  # joint speed, m/s
PLAN_ACCELERATION = 2  # joint acceleration, m/s^2
PLAN_TORQUE_NO_FRICTION = 3  # motor torque without Coulomb friction, N m
PLAN_TORQUE_FRICTION = 4  # the Coulomb friction part of the motor torque, N m
PLAN_EFFECTOR = 5  # end-effector centre coordinate in {F}, m (axis slot k = coordinate k)
PLAN_SLOTS = 6

# ``rec_axes`` (T, N, 3, AXIS_REC_SLOTS): per axis and tick
AXIS_REC_ENCODER = 0  # encoder reading, m
AXIS_REC_FOLLOWING_ERROR = 1  # command - reading, m
AXIS_REC_TORQUE = 2  # motor torque, N m
AXIS_REC_SLOTS = 3

# ``rec_scalars`` (T, REC_SLOTS): per tick
REC_INTERNAL_FORCE = 0  # |B^T F_M|, N
REC_POSE_ERROR = 1  # largest attachment-point distance from the plan, m
REC_STATE = 2  # supervisor state code (STATE_*)
REC_PATH_TIME = 3  # plan time of the command, s
REC_WING_COM = 4  # 4..6: the wing's centre of mass Xc in {F}, m
REC_WING_ROTATION = 7  # 7..15: the wing rotation R ({M} -> {F}), row-major
REC_SLOTS = 16

# ``command_history`` (T, N, 3, HIST_SLOTS): the CNC commands, for lagging drives
HIST_JOINT = 0  # m
HIST_SPEED = 1  # m/s
HIST_TORQUE = 2  # torque feed-forward, N m
HIST_SLOTS = 3

# ``cup_min`` (N, MARGIN_SLOTS): least cup margins so far, N (NaN: unchecked)
MARGIN_HOLD = 0
MARGIN_PRESS = 1
MARGIN_SLIP = 2
MARGIN_SLOTS = 3

# ``events`` (EV_SLOTS,): events and peaks of a run
EV_DETECTED_AT = 0  # the supervisor tripped, s (inf: never)
EV_STOPPED_AT = 1  # standstill reached and brakes closed, s (inf: never)
EV_REASON = 2  # REASON_* code
EV_REASON_POSITIONER = 3  # the culprit positioner index (following error, vacuum)
EV_REASON_AXIS = 4  # the culprit axis index (following error)
EV_MAX_INTERNAL_FORCE = 5  # N
EV_MAX_INTERNAL_FORCE_AT = 6  # s
EV_SATURATED = 7  # count of saturated drive samples
EV_VACUUM_POSITIONER = 8  # the first cup released
EV_MAX_POSE_ERROR = 9  # m
EV_DIVERGED_AT = 10  # s; 0: finite throughout
EV_TIMED_OUT = 11  # 1: the stop ended by the timeout, not at standstill
EV_SLOTS = 12

# reason codes (:data:`wingalign.servo.supervisor.REASONS` names them)
REASON_NONE = 0
REASON_FOLLOWING_ERROR = 1
REASON_INTERNAL_FORCE = 2
REASON_VACUUM = 3
REASON_ESTOP = 4
REASON_CUP_MARGIN = 5
# supervisor states (:data:`wingalign.servo.supervisor.STATES` names them)
STATE_RUN = 0
STATE_STOPPING = 1
STATE_STOPPED = 2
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
def contact_forces(x, v, R, G, base_origin, rho, cup_normal, positioner_params, scalars, cup_released, f, Pi):
    """Contact forces f (N, 3) on the wing in {F}, N, and their Jacobian projectors Pi (N, 3, 3).

    x, v: (nv,) positions [j (3N), Xc, xi] and velocities [j', Xc', omega]; R: (3, 3) the
    wing rotation (already including exp(xi)). cup_released: (N,) 0 held cup, 1 released cup.
    """
    N = G.shape[0]
    o = 3 * N
    K = scalars[SCALAR_CONTACT_STIFFNESS]
    C = scalars[SCALAR_CONTACT_DAMPING]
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
            e = base_origin[i, a] + G[i, a, 0] * x[3 * i] + G[i, a, 1] * x[3 * i + 1] + G[i, a, 2] * x[3 * i + 2]
            ed = G[i, a, 0] * v[3 * i] + G[i, a, 1] * v[3 * i + 1] + G[i, a, 2] * v[3 * i + 2]
            cw = c0 if a == 0 else (c1 if a == 1 else c2)
            fs[a] = K * (e - x[o + a] - Rr[a]) + C * (ed - v[o + a] - cw)
        if cup_released[i] == 0:
            for a in range(3):
                f[i, a] = fs[a]
                for b in range(3):
                    Pi[i, a, b] = 1.0 if a == b else 0.0
        else:
            n0 = R[0, 0] * cup_normal[i, 0] + R[0, 1] * cup_normal[i, 1] + R[0, 2] * cup_normal[i, 2]
            n1 = R[1, 0] * cup_normal[i, 0] + R[1, 1] * cup_normal[i, 1] + R[1, 2] * cup_normal[i, 2]
            n2 = R[2, 0] * cup_normal[i, 0] + R[2, 1] * cup_normal[i, 1] + R[2, 2] * cup_normal[i, 2]
            fn = fs[0] * n0 + fs[1] * n1 + fs[2] * n2
            if fn <= 0.0:
                for a in range(3):
                    f[i, a] = 0.0
                    for b in range(3):
                        Pi[i, a, b] = 0.0
            else:
                t0, t1, t2 = fs[0] - fn * n0, fs[1] - fn * n1, fs[2] - fn * n2
                nt = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
                cap = positioner_params[i, POS_CUP_FRICTION] * fn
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
def accelerations(x, v, R, tau, z_accel_cmd, locked, axis_params, positioner_params, G, base_origin, rho, cup_normal, inertia, inertia_inv, gravity, scalars, cup_released, f, Pi, acc, friction_slope):
    """Right-hand side of the velocity equations.

    tau: (N, 3) motor torques, N m (zero-order hold); z_accel_cmd: (N,) commanded z acceleration
    (m/s^2) in the normal loads; locked: (N, 3) 0/1 (a locked axis does not move).
    Writes acc (nv,) (m/s^2, rad/s^2), f (N, 3) N, Pi (N, 3, 3), friction_slope (N, 3) friction slope
    dF/dj' (N s/m).
    """
    N = G.shape[0]
    o = 3 * N
    contact_forces(x, v, R, G, base_origin, rho, cup_normal, positioner_params, scalars, cup_released, f, Pi)
    g0 = scalars[SCALAR_GRAVITY]
    vs = scalars[SCALAR_FRICTION_SPEED]
    h = np.empty(3)
    for i in range(N):
        for a in range(3):
            h[a] = G[i, 0, a] * f[i, 0] + G[i, 1, a] * f[i, 1] + G[i, 2, a] * f[i, 2]
        nx = abs(positioner_params[i, POS_MASS_ON_X] * g0 + h[2] + positioner_params[i, POS_MASS_ON_Z] * z_accel_cmd[i])
        ny = abs(positioner_params[i, POS_MASS_ON_Y] * g0 + h[2] + positioner_params[i, POS_MASS_ON_Z] * z_accel_cmd[i])
        nz = math.sqrt(h[0] * h[0] + h[1] * h[1])
        for k in range(3):
            idx = 3 * i + k
            if locked[i, k] != 0:
                acc[idx] = 0.0
                friction_slope[i, k] = 0.0
                continue
            nl = nx if k == 0 else (ny if k == 1 else nz)
            th = math.tanh(v[idx] / vs)
            mu = axis_params[i, k, AXIS_FRICTION]
            fr = mu * nl * th + axis_params[i, k, AXIS_VISCOUS] * v[idx]
            friction_slope[i, k] = mu * nl * (1.0 - th * th) / vs + axis_params[i, k, AXIS_VISCOUS]
            acc[idx] = axis_params[i, k, AXIS_INV_MASS] * (tau[i, k] / axis_params[i, k, AXIS_SCREW] - h[k] - axis_params[i, k, AXIS_WEIGHT] - fr)
    mb = scalars[SCALAR_WING_MASS]
    for a in range(3):
        s = 0.0
        for i in range(N):
            s += f[i, a]
        acc[o + a] = gravity[a] + s / mb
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
        Iwv[a] = inertia[a, 0] * w[0] + inertia[a, 1] * w[1] + inertia[a, 2] * w[2]
    mom[0] -= w[1] * Iwv[2] - w[2] * Iwv[1]
    mom[1] -= w[2] * Iwv[0] - w[0] * Iwv[2]
    mom[2] -= w[0] * Iwv[1] - w[1] * Iwv[0]
    for a in range(3):
        acc[o + 3 + a] = inertia_inv[a, 0] * mom[0] + inertia_inv[a, 1] * mom[1] + inertia_inv[a, 2] * mom[2]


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
def coupling_blocks(R, Pi, locked, axis_params, G, rho, inertia_inv, scalars, L9, PE9):
    """Per-contact blocks of the stiff Jacobian: A_x = K sum L_i Pi_i E_i, A_v = C sum L_i Pi_i E_i.

    E_i (3 x 9) maps the 9 coordinates (axes of positioner i, wing translation, wing rotation)
    to the contact displacement; L_i (9 x 3) maps a contact force to their accelerations.
    Writes L9 (N, 9, 3) and PE9 = Pi_i E_i (N, 3, 9).
    """
    N = G.shape[0]
    mb = scalars[SCALAR_WING_MASS]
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
        # L rows: axes of i: -diag(Minv) G^T ; wing translation: I/mb ; rotation: inertia_inv [rho]x R^T
        for k in range(3):
            for b in range(3):
                L9[i, k, b] = 0.0 if locked[i, k] != 0 else -axis_params[i, k, AXIS_INV_MASS] * G[i, b, k]
        for a in range(3):
            for b in range(3):
                L9[i, 3 + a, b] = (1.0 / mb) if a == b else 0.0
        # inertia_inv S R^T, with S R^T = -(R S)^T as S is skew
        for a in range(3):
            for b in range(3):
                SRt[a, b] = -RS[b, a]
        _matmul3(inertia_inv, SRt, ISRt)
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
def stiff_matrix(L9, PE9, friction_slope, locked, axis_params, scalars, h, S):
    """S = I - gamma h A_v - (gamma h)^2 A_x (nv x nv), the reduced stage matrix."""
    N = L9.shape[0]
    nv = S.shape[0]
    gh = GAMMA * h
    alpha = gh * scalars[SCALAR_CONTACT_DAMPING] + gh * gh * scalars[SCALAR_CONTACT_STIFFNESS]
    for p in range(nv):
        for q in range(nv):
            S[p, q] = 1.0 if p == q else 0.0
    for i in range(N):
        for k in range(3):
            if locked[i, k] == 0:
                S[3 * i + k, 3 * i + k] += gh * axis_params[i, k, AXIS_INV_MASS] * friction_slope[i, k]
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
def add_ax_times(L9, PE9, scalars, scale, bx, out):
    """out += scale * A_x bx, with A_x = K sum L_i Pi_i E_i (bx, out: (nv,))."""
    N = L9.shape[0]
    K = scalars[SCALAR_CONTACT_STIFFNESS]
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
def ros2_step(x, v, R, h, tau, z_accel_cmd, locked, axis_params, positioner_params, G, base_origin, rho, cup_normal, inertia, inertia_inv, gravity, scalars, cup_released):
    """One ROS2 step of length h (s); updates x, v, R in place (x's xi part is 0 on entry/exit)."""
    N = G.shape[0]
    nv = x.shape[0]
    o = 3 * N
    f = np.empty((N, 3))
    Pi = np.empty((N, 3, 3))
    friction_slope = np.empty((N, 3))
    acc = np.empty(nv)
    Fx = np.empty(nv)
    L9 = np.empty((N, 9, 3))
    PE9 = np.empty((N, 3, 9))
    S = np.empty((nv, nv))
    piv = np.empty(nv, dtype=np.int64)
    gh = GAMMA * h
    # stage 1 at y_n
    accelerations(x, v, R, tau, z_accel_cmd, locked, axis_params, positioner_params, G, base_origin, rho, cup_normal, inertia, inertia_inv, gravity, scalars, cup_released, f, Pi, acc, friction_slope)
    position_rates(x, v, locked, Fx)
    coupling_blocks(R, Pi, locked, axis_params, G, rho, inertia_inv, scalars, L9, PE9)
    stiff_matrix(L9, PE9, friction_slope, locked, axis_params, scalars, h, S)
    lu_factor(S, piv)
    k1v = acc.copy()
    add_ax_times(L9, PE9, scalars, gh, Fx, k1v)
    lu_solve(S, piv, k1v)
    k1x = Fx + gh * k1v
    # stage 2 at y_n + h k1
    x1 = x + h * k1x
    v1 = v + h * k1v
    E1 = np.empty((3, 3))
    expso3(x1[o + 3 : o + 6], E1)
    R1 = np.empty((3, 3))
    _matmul3(R, E1, R1)
    accelerations(x1, v1, R1, tau, z_accel_cmd, locked, axis_params, positioner_params, G, base_origin, rho, cup_normal, inertia, inertia_inv, gravity, scalars, cup_released, f, Pi, acc, friction_slope)
    position_rates(x1, v1, locked, Fx)
    bx = Fx - 2.0 * k1x
    k2v = acc - 2.0 * k1v
    add_ax_times(L9, PE9, scalars, gh, bx, k2v)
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


# inlined (Numba IR): its callers pass the slot as a module constant, which Numba types as
# a literal, so a called _interp compiled once per slot (six specialisations, 0.2-0.4 s of
# CPU each on a cold cache); explicit signatures avoid that but compile eagerly at import
@njit(cache=True, inline="always")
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
def drive_torque(jr, vr, tr, encoder, vm, integrator, ff, kp, kv, ki, ks, tmax, Ts):
    """Cascaded position-P / velocity-PI drive law of one axis.

    jr, vr: reference position (m) and speed (m/s); tr: torque feed-forward (N m);
    encoder, vm: measured position and speed; integrator: velocity-loop integrator (N); ff: 0/1.
    Returns (tau (N m), new integrator (N), saturated 0/1). Conditional integration: the
    integrator does not move while the torque is saturated in the direction of the error.
    """
    vref = ff * vr + kp * (jr - encoder)
    speed_error = vref - vm
    Fc = kv * speed_error + integrator + ff * tr / ks
    tau = ks * Fc
    sat = 0
    if tau > tmax:
        tau = tmax
        sat = 1
    elif tau < -tmax:
        tau = -tmax
        sat = 1
    if sat == 0 or (speed_error * tau < 0.0):
        integrator = integrator + ki * speed_error * Ts
    return tau, integrator, sat


@njit(cache=True)
def cup_margin(fM, n, cup_one, released):
    """Cup margins of one end-effector (N): (hold, press, slip); NaN where unchecked.

    fM: (3,) force of the cup on the wing in {M}; n: (3,) unit normal into the wing;
    cup_one: (CUP_SLOTS,) the limits of the cup; released: the cup has lost its vacuum (hold = 0).
    hold: f_n + hold / sf >= 0; press: f_n - min_press >= 0;
    slip: mu (f_n + hold) / sf - |f_t| >= 0 (hold taken as 0 when unset).
    """
    fn = fM[0] * n[0] + fM[1] * n[1] + fM[2] * n[2]
    t0, t1, t2 = fM[0] - fn * n[0], fM[1] - fn * n[1], fM[2] - fn * n[2]
    ft = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
    hold = cup_one[CUP_HOLD]
    if released or not cup_one[CUP_CHECK_HOLD] > 0:
        hold = 0.0
    sf = cup_one[CUP_SAFETY_FACTOR]
    mh = fn + hold / sf if (cup_one[CUP_CHECK_HOLD] > 0 or released) else np.nan
    mp = fn - cup_one[CUP_MIN_PRESS] if cup_one[CUP_CHECK_PRESS] > 0 else np.nan
    ms = cup_one[CUP_STATIC_FRICTION] * (fn + hold) / sf - ft if cup_one[CUP_CHECK_SLIP] > 0 else np.nan
    return mh, mp, ms


# ---------------------------------------------------------------------------
# The servo loop: one tick = faults, CNC command, encoders, observation,
# supervisor, drives, standstill, record, path time, plant integration.
# The steps are inlined into simulate_kernel (inline="always", see the module docstring).
# ---------------------------------------------------------------------------


@njit(cache=True, inline="always")
def _reset_outputs(events, max_error, cup_min):
    """Events NaN but the counters and peaks (0) and the reason (none); max_error 0, cup_min NaN."""
    for a in range(EV_SLOTS):
        events[a] = np.nan
    events[EV_MAX_INTERNAL_FORCE] = 0.0
    events[EV_MAX_POSE_ERROR] = 0.0
    events[EV_SATURATED] = 0.0
    events[EV_DIVERGED_AT] = 0.0
    events[EV_TIMED_OUT] = 0.0
    events[EV_REASON] = REASON_NONE
    for i in range(max_error.shape[0]):
        for k in range(3):
            max_error[i, k] = 0.0
            cup_min[i, k] = np.nan


@njit(cache=True, inline="always")
def _start_faults(t, Ts, eps, axis_faults, release_at, locked, v, cup_released, refine_until, vac_t, events):
    """Axis and cup faults that start at tick time t (s): a stall locks its axis (speed 0),
    a release frees its cup (the first one sets vac_t and events[EV_VACUUM_POSITIONER]); a stall, a release,
    an encoder offset or a lag that starts refines the steps. Returns (refine_until, vac_t)."""
    N = locked.shape[0]
    for i in range(N):
        for k in range(3):
            if locked[i, k] == 0 and t >= axis_faults[i, k, FAULT_STALL_AT] - eps:
                locked[i, k] = 1
                v[3 * i + k] = 0.0
                refine_until = t + REFINE_TIME
            for slot in (FAULT_OFFSET_AT, FAULT_LAG_AT):  # an encoder offset or a lag starts: a torque jump
                if axis_faults[i, k, slot] - eps <= t < axis_faults[i, k, slot] + Ts - eps:
                    refine_until = t + REFINE_TIME
        if cup_released[i] == 0 and t >= release_at[i] - eps:
            cup_released[i] = 1
            refine_until = t + REFINE_TIME
            if t < vac_t:
                vac_t = t
                events[EV_VACUUM_POSITIONER] = i
    return refine_until, vac_t


@njit(cache=True, inline="always")
def _apply_brakes(t, estop_t, eps, axis_faults, braked, locked, v):
    """After an e-stop at estop_t (s), lock each axis whose brake delay has passed at t (s).
    Returns True if a brake closed now."""
    closed = False
    for i in range(braked.shape[0]):
        for k in range(3):
            if braked[i, k] == 0 and t >= estop_t + axis_faults[i, k, FAULT_BRAKE_DELAY] - eps:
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
def _cnc_command(n, tp, r, rd, plan, axis_params, scalars, joint_cmd, speed_cmd, torque_ff, z_accel_cmd, command_history):
    """CNC command of tick n at the path time tp (s), the path advancing at the rate r
    (1: as planned, 0: stopped) changing at rd (1/s).

    Writes joint_cmd (N, 3) m, speed_cmd (N, 3) m/s, the torque feed-forward torque_ff (N, 3) N m (inverse
    dynamics, corrected for the path rate, plus the plan's Coulomb part shaped like the
    plant's tanh(v / v_s)), z_accel_cmd (N,) the commanded z acceleration m/s^2, and command_history[n].
    """
    Ts = scalars[SCALAR_PERIOD]
    for i in range(joint_cmd.shape[0]):
        for k in range(3):
            jp = _interp(plan, tp, Ts, i, k, PLAN_JOINT)
            vp = _interp(plan, tp, Ts, i, k, PLAN_SPEED)
            ap = _interp(plan, tp, Ts, i, k, PLAN_ACCELERATION)
            joint_cmd[i, k] = jp
            speed_cmd[i, k] = vp * r
            acmd = ap * r * r + vp * rd
            m_eff_ks = axis_params[i, k, AXIS_SCREW] / axis_params[i, k, AXIS_INV_MASS]
            tff = _interp(plan, tp, Ts, i, k, PLAN_TORQUE_NO_FRICTION) + m_eff_ks * (acmd - ap) + axis_params[i, k, AXIS_SCREW] * axis_params[i, k, AXIS_VISCOUS] * speed_cmd[i, k]
            # Coulomb part of the plan's torque (mu N sign(v)), shaped like the plant's
            # tanh(v / v_s); 0 once the command stands still
            tff += _interp(plan, tp, Ts, i, k, PLAN_TORQUE_FRICTION) * math.tanh(abs(speed_cmd[i, k]) / scalars[SCALAR_FRICTION_SPEED])
            torque_ff[i, k] = tff
            if k == 2:
                z_accel_cmd[i] = acmd
            command_history[n, i, k, HIST_JOINT] = joint_cmd[i, k]
            command_history[n, i, k, HIST_SPEED] = speed_cmd[i, k]
            command_history[n, i, k, HIST_TORQUE] = torque_ff[i, k]


@njit(cache=True, inline="always")
def _encoders(t, eps, x, axis_faults, axis_params, encoder):
    """Encoder readings: encoder (N, 3) m at t (s): the joint plus any offset fault, quantised."""
    for i in range(encoder.shape[0]):
        for k in range(3):
            off = 0.0
            if t >= axis_faults[i, k, FAULT_OFFSET_AT] - eps:
                off = axis_faults[i, k, FAULT_OFFSET]
            res = axis_params[i, k, AXIS_ENCODER]
            encoder[i, k] = res * math.floor((x[3 * i + k] + off) / res + 0.5)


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
            dd = pa - _interp(plan, tp, Ts, i, a, PLAN_EFFECTOR)
            d2 += dd * dd
        if d2 > pose * pose:
            pose = math.sqrt(d2)
    return pose


@njit(cache=True, inline="always")
def _update_cup_minima(FM, cup_normal, cup_limits, cup_released, fm, nrm, cup_one, cup_min):
    """cup_min (N, 3) = the least cup margins (hold, press, slip) so far, N, given the
    forces FM (3N,) on the wing in {M}; unchecked margins leave NaN. fm (3,), nrm (3,),
    cup_one (CUP_SLOTS,): scratch. Returns (the least margin now of a held cup, N (inf:
    none checked), its positioner): a released cup is the vacuum switch's to report."""
    least = np.inf
    least_i = -1
    for i in range(cup_min.shape[0]):
        for a in range(3):
            fm[a] = FM[3 * i + a]
            nrm[a] = cup_normal[i, a]
        for c in range(CUP_SLOTS):
            cup_one[c] = cup_limits[i, c]
        mm = cup_margin(fm, nrm, cup_one, cup_released[i] != 0)
        for c in range(MARGIN_SLOTS):
            if not math.isnan(mm[c]) and (math.isnan(cup_min[i, c]) or mm[c] < cup_min[i, c]):
                cup_min[i, c] = mm[c]
            if cup_released[i] == 0 and not math.isnan(mm[c]) and mm[c] < least:
                least = mm[c]
                least_i = i
    return least, least_i


@njit(cache=True, inline="always")
def _following_errors(joint_cmd, encoder, max_error):
    """Update the peaks max_error (N, 3) m of |joint_cmd - encoder|; returns (worst m, its i, its k)."""
    worst = 0.0
    wi, wk = -1, -1
    for i in range(joint_cmd.shape[0]):
        for k in range(3):
            e = abs(joint_cmd[i, k] - encoder[i, k])
            if e > max_error[i, k]:
                max_error[i, k] = e
            if e > worst:
                worst = e
                wi, wk = i, k
    return worst, wi, wk


@njit(cache=True, inline="always")
def _trip(t, eps, worst, wi, wk, fint, vac_t, cup_least, cup_i, supervisor, events):
    """The supervisor's check in state run: the reason code that trips now (REASON_NONE if
    none), in order following error, internal force, vacuum switch, cup margin (a held
    cup's least margin cup_least N below 0, with the safety factor of the check: the cup
    has not slipped yet); writes the culprit to events[EV_REASON_POSITIONER],
    events[EV_REASON_AXIS]."""
    trig = REASON_NONE
    if worst > supervisor[SUP_MAX_FOLLOWING_ERROR]:
        trig = REASON_FOLLOWING_ERROR
        events[EV_REASON_POSITIONER] = wi
        events[EV_REASON_AXIS] = wk
    elif fint > supervisor[SUP_MAX_INTERNAL_FORCE]:
        trig = REASON_INTERNAL_FORCE
    elif t >= vac_t + supervisor[SUP_VACUUM_DELAY] - eps:
        trig = REASON_VACUUM
        events[EV_REASON_POSITIONER] = events[EV_VACUUM_POSITIONER]
    elif supervisor[SUP_CUP_MARGIN] > 0.0 and cup_least < 0.0:
        trig = REASON_CUP_MARGIN
        events[EV_REASON_POSITIONER] = cup_i
    return trig


@njit(cache=True, inline="always")
def _lagged_command(n, Ts, axis_faults, command_history, i, k):
    """The command (j m, v m/s, tau_ff N m) a lagging drive (i, k) sees at tick n: that of
    FAULT_LAG_TICKS ticks earlier, not before the lag started."""
    kl = int(math.floor(axis_faults[i, k, FAULT_LAG_AT] / Ts + 0.5))
    if kl < 0:
        kl = 0
    m = n - int(axis_faults[i, k, FAULT_LAG_TICKS])
    if m < kl:
        m = kl
    if m > n:
        m = n
    return command_history[m, i, k, HIST_JOINT], command_history[m, i, k, HIST_SPEED], command_history[m, i, k, HIST_TORQUE]


@njit(cache=True, inline="always")
def _drives(n, t, Ts, eps, ff, axis_params, axis_faults, command_history, braked, joint_cmd, speed_cmd, torque_ff, encoder, encoder_prev, integrator, tau):
    """Drive torques tau (N, 3) N m of tick n at t (s), 0 on a braked axis; the integrators
    integrator (N, 3) N updated; the measured speed is the backward difference of the encoder
    (encoder_prev: the previous reading). Returns the number of saturated drives."""
    nsat = 0
    for i in range(joint_cmd.shape[0]):
        for k in range(3):
            res_v = (encoder[i, k] - encoder_prev[i, k]) / Ts
            if braked[i, k] != 0:
                tau[i, k] = 0.0
                continue
            jr, vr, tr = joint_cmd[i, k], speed_cmd[i, k], torque_ff[i, k]
            if t >= axis_faults[i, k, FAULT_LAG_AT] - eps:
                jr, vr, tr = _lagged_command(n, Ts, axis_faults, command_history, i, k)
            tq, integrator[i, k], sat = drive_torque(
                jr, vr, tr, encoder[i, k], res_v, integrator[i, k], ff, axis_params[i, k, AXIS_KP], axis_params[i, k, AXIS_KV], axis_params[i, k, AXIS_KI], axis_params[i, k, AXIS_SCREW], axis_params[i, k, AXIS_MAX_TORQUE], Ts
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
def _record(n, encoder, joint_cmd, tau, f, fint, pose, state, tp, x, R, rec_axes, rec_force, rec_scalars):
    """Row n of the records (see :func:`simulate_kernel`)."""
    N = encoder.shape[0]
    o = 3 * N
    for i in range(N):
        for k in range(3):
            rec_axes[n, i, k, AXIS_REC_ENCODER] = encoder[i, k]
            rec_axes[n, i, k, AXIS_REC_FOLLOWING_ERROR] = joint_cmd[i, k] - encoder[i, k]
            rec_axes[n, i, k, AXIS_REC_TORQUE] = tau[i, k]
            rec_force[n, i, k] = f[i, k]
    rec_scalars[n, REC_INTERNAL_FORCE] = fint
    rec_scalars[n, REC_POSE_ERROR] = pose
    rec_scalars[n, REC_STATE] = state
    rec_scalars[n, REC_PATH_TIME] = tp
    for a in range(3):
        rec_scalars[n, REC_WING_COM + a] = x[o + a]
        for b in range(3):
            rec_scalars[n, REC_WING_ROTATION + 3 * a + b] = R[a, b]


@njit(cache=True, inline="always")
def _blank_records(first, n_ticks, rec_axes, rec_force, rec_scalars):
    """Rows first .. n_ticks - 1 of the records NaN (after a divergence)."""
    for m in range(first, n_ticks):
        for i in range(rec_axes.shape[1]):
            for k in range(3):
                for c in range(AXIS_REC_SLOTS):
                    rec_axes[m, i, k, c] = np.nan
                rec_force[m, i, k] = np.nan
        for c in range(REC_SLOTS):
            rec_scalars[m, c] = np.nan


@njit(cache=True, inline="always")
def _path_rate(state, estopped, t, Ts, t_det, stop_time):
    """Rate (r, dr/dt 1/s) of the path time at the next tick t + Ts: 1 while running, 0 after
    an e-stop; in a controlled stop detected at t_det (s) it falls smoothly (smoothstep)
    from 1 to 0 over stop_time (s)."""
    if state == STATE_RUN:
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


# ``step_state`` (STEP_SLOTS,): the scalars of the servo loop kept between calls of
# advance_kernel (the arrays of its state are arguments of their own)
STEP_NEXT_TICK = 0  # index of the next tick to run
STEP_STATE = 1  # supervisor state code (STATE_*)
STEP_PATH_TIME = 2  # plan time of the next command, s
STEP_PATH_RATE = 3  # rate r of the path time (1 as planned, 0 stopped)
STEP_PATH_RATE_SLOPE = 4  # dr/dt, 1/s
STEP_DETECTED_AT = 5  # the stop began (supervisor trip or commanded), s (inf: not yet)
STEP_STOPPED_AT = 6  # standstill reached, s (inf: not yet)
STEP_ESTOPPED = 7  # 1 after an e-stop
STEP_VACUUM_LOST_AT = 8  # first cup release, s (inf: none)
STEP_REFINE_UNTIL = 9  # finer integration steps until then, s
STEP_SLOTS = 10


@njit(cache=True, nogil=True, ahead=True)
def simulate_kernel(axis_params, positioner_params, G, base_origin, rho, cup_normal, inertia, inertia_inv, gravity, scalars, cup_limits, B, plan, axis_faults, release_at, supervisor, position0, rotation0, integrator0, substeps, n_ticks, record, rec_axes, rec_force, rec_scalars, max_error, cup_min, events):
    """Run the servo loop for n_ticks servo periods (rows t = 0, Ts, ..., (n_ticks - 1) Ts).

    Inputs (built by :func:`wingalign.servo.inputs.build_inputs`, slot layouts at the top
    of this module; N positioners, nv = 3N + 6):

    * axis_params (N, 3, AXIS_SLOTS), positioner_params (N, POS_SLOTS), scalars
      (SCALAR_SLOTS,), cup_limits (N, CUP_SLOTS), supervisor (SUP_SLOTS,);
    * G (N, 3, 3) base rotations {B_i} -> {F}; base_origin (N, 3) m in {F}; rho (N, 3) m,
      the attachment points from the centre of mass in {M}; cup_normal (N, 3) unit, {M};
      inertia, inertia_inv (3, 3) kg m^2 about the centre of mass in {M}; gravity (3,)
      m/s^2 in {F}; B (3N, 3N - 6) an orthonormal null-space basis of W;
    * plan (Tp, N, 3, PLAN_SLOTS); axis_faults (N, 3, FAULT_SLOTS); release_at (N,) cup
      release times, s (inf: none);
    * position0 (nv,) [j m, Xc m, xi = 0], rotation0 (3, 3), integrator0 (N, 3) N the
      drives' velocity-loop integrators; substeps ROS2 steps per servo period.

    Outputs, written when record: rec_axes (T, N, 3, AXIS_REC_SLOTS), rec_force (T, N, 3)
    contact forces on the wing in {F}, N, rec_scalars (T, REC_SLOTS). Always: max_error
    (N, 3) peak |following error|, m; cup_min (N, MARGIN_SLOTS) least cup margins, N (NaN:
    unchecked); events (EV_SLOTS,).

    The loop itself is :func:`advance_kernel`, run here from the initial state (at rest)
    over every tick in one call.
    """
    N = G.shape[0]
    nv = 3 * N + 6
    x = position0.copy()
    v = np.zeros(nv)
    R = rotation0.copy()
    integrator = integrator0.copy()
    locked = np.zeros((N, 3), dtype=np.int64)
    braked = np.zeros((N, 3), dtype=np.int64)
    cup_released = np.zeros(N, dtype=np.int64)
    tau = np.zeros((N, 3))
    z_accel_cmd = np.zeros(N)
    encoder_prev = np.empty((N, 3))
    command_history = np.empty((n_ticks, N, 3, HIST_SLOTS))  # CNC commands (j, v, tau_ff) for lagging drives
    step_state = np.empty(STEP_SLOTS)
    initial_step_state(step_state)
    _reset_outputs(events, max_error, cup_min)
    n_next = advance_kernel(axis_params, positioner_params, G, base_origin, rho, cup_normal, inertia, inertia_inv, gravity, scalars, cup_limits, B, plan,
                            axis_faults, release_at, supervisor, substeps, n_ticks, record, rec_axes, rec_force, rec_scalars, max_error, cup_min, events,
                            x, v, R, integrator, locked, braked, cup_released, tau, z_accel_cmd, encoder_prev, command_history, step_state)
    if record and n_next < n_ticks:  # diverged: the rows after it are NaN
        _blank_records(n_next, n_ticks, rec_axes, rec_force, rec_scalars)


@njit(cache=True)
def initial_step_state(step_state):
    """step_state (STEP_SLOTS,) of a loop that has not started: tick 0, running, path time 0
    at rate 1, nothing detected, stopped, e-stopped, released or refined."""
    step_state[STEP_NEXT_TICK] = 0.0
    step_state[STEP_STATE] = STATE_RUN
    step_state[STEP_PATH_TIME] = 0.0
    step_state[STEP_PATH_RATE] = 1.0
    step_state[STEP_PATH_RATE_SLOPE] = 0.0
    step_state[STEP_DETECTED_AT] = np.inf
    step_state[STEP_STOPPED_AT] = np.inf
    step_state[STEP_ESTOPPED] = 0.0
    step_state[STEP_VACUUM_LOST_AT] = np.inf
    step_state[STEP_REFINE_UNTIL] = -1.0


@njit(cache=True, nogil=True)
def advance_kernel(axis_params, positioner_params, G, base_origin, rho, cup_normal, inertia, inertia_inv, gravity, scalars, cup_limits, B, plan,
                   axis_faults, release_at, supervisor, substeps, n_end, record, rec_axes, rec_force, rec_scalars, max_error, cup_min, events,
                   x, v, R, integrator, locked, braked, cup_released, tau, z_accel_cmd, encoder_prev, command_history, step_state):
    """Run ticks step_state[STEP_NEXT_TICK] .. n_end - 1 of the servo loop; returns the next tick.

    The inputs and outputs are those of :func:`simulate_kernel` (the records and the
    events are written at the global tick index, so successive calls fill them as one
    call would). The loop's state is read on entry and written back on exit: x, v (nv,)
    the plant's positions and velocities, R (3, 3), integrator (N, 3) N, locked, braked
    (N, 3) and cup_released (N,) 0/1 int64, tau (N, 3) N m, z_accel_cmd (N,) m/s^2,
    encoder_prev (N, 3) m, command_history (n_ticks, N, 3, HIST_SLOTS), step_state
    (STEP_SLOTS,). Between calls a caller may command a controlled stop: step_state
    STATE_STOPPING with STEP_DETECTED_AT the next tick's time (the path then decelerates
    as after a supervisor trip, with EV_REASON left as it was). Stops early (returning the
    tick after it) if the state stops being finite.
    """
    N = G.shape[0]
    Ts = scalars[SCALAR_PERIOD]
    encoder = np.empty((N, 3))
    joint_cmd = np.empty((N, 3))
    speed_cmd = np.empty((N, 3))
    torque_ff = np.empty((N, 3))
    f = np.empty((N, 3))
    Pi = np.empty((N, 3, 3))
    FM = np.empty(3 * N)
    fm = np.empty(3)
    nrm = np.empty(3)
    cup_one = np.empty(CUP_SLOTS)
    # supervisor and path state: the path time tp advances at the rate r (changing at rd)
    n0 = int(step_state[STEP_NEXT_TICK])
    state = int(step_state[STEP_STATE])
    tp = step_state[STEP_PATH_TIME]
    r = step_state[STEP_PATH_RATE]
    rd = step_state[STEP_PATH_RATE_SLOPE]
    t_det = step_state[STEP_DETECTED_AT]
    t_stop = step_state[STEP_STOPPED_AT]
    estopped = step_state[STEP_ESTOPPED] > 0.0
    vac_t = step_state[STEP_VACUUM_LOST_AT]
    refine_until = step_state[STEP_REFINE_UNTIL]  # finer steps until then, after a jump of the plant (lock, release)
    estop_t = supervisor[SUP_ESTOP_AT]
    ff = supervisor[SUP_FEEDFORWARD]
    eps = 1e-9 * Ts
    n_next = n_end
    for n in range(n0, n_end):
        t = n * Ts
        # --- faults that start now
        refine_until, vac_t = _start_faults(t, Ts, eps, axis_faults, release_at, locked, v, cup_released, refine_until, vac_t, events)
        if not estopped and t >= estop_t - eps:
            estopped = True
            refine_until = t + REFINE_TIME  # the command stops dead: a torque jump
            if state == STATE_RUN:
                state = STATE_STOPPING
                t_det = t
                events[EV_REASON] = REASON_ESTOP
            r = 0.0
            rd = 0.0
        if estopped and _apply_brakes(t, estop_t, eps, axis_faults, braked, locked, v):
            refine_until = t + REFINE_TIME
        # --- CNC command at the path time tp, measurement
        _cnc_command(n, tp, r, rd, plan, axis_params, scalars, joint_cmd, speed_cmd, torque_ff, z_accel_cmd, command_history)
        _encoders(t, eps, x, axis_faults, axis_params, encoder)
        if n == 0:
            for i in range(N):
                for k in range(3):
                    encoder_prev[i, k] = encoder[i, k]
        # --- contact forces, internal force, pose error, cup margins
        contact_forces(x, v, R, G, base_origin, rho, cup_normal, positioner_params, scalars, cup_released, f, Pi)
        fint = _internal_force(R, f, B, FM)
        pose = _pose_error(tp, Ts, x, R, rho, plan)
        cup_least, cup_i = _update_cup_minima(FM, cup_normal, cup_limits, cup_released, fm, nrm, cup_one, cup_min)
        # --- supervisor
        worst, wi, wk = _following_errors(joint_cmd, encoder, max_error)
        if fint > events[EV_MAX_INTERNAL_FORCE]:
            events[EV_MAX_INTERNAL_FORCE] = fint
            events[EV_MAX_INTERNAL_FORCE_AT] = t
        if pose > events[EV_MAX_POSE_ERROR]:
            events[EV_MAX_POSE_ERROR] = pose
        if state == STATE_RUN:
            trig = _trip(t, eps, worst, wi, wk, fint, vac_t, cup_least, cup_i, supervisor, events)
            if trig != REASON_NONE:
                state = STATE_STOPPING
                t_det = t
                events[EV_REASON] = trig
        # --- drives
        events[EV_SATURATED] += _drives(n, t, Ts, eps, ff, axis_params, axis_faults, command_history, braked, joint_cmd, speed_cmd, torque_ff, encoder, encoder_prev, integrator, tau)
        # --- standstill
        if state == STATE_STOPPING and r == 0.0 and t_stop == np.inf:
            still = _at_standstill(v, N, supervisor[SUP_STANDSTILL_SPEED])
            # at the latest stop_time after the ramp ended (2 stop_time after detection) the
            # power goes anyway: drives that still fight each other (a jammed axis) creep
            timeout = (not estopped) and t >= t_det + 2.0 * supervisor[SUP_STOP_TIME] - eps
            if timeout and not still:
                events[EV_TIMED_OUT] = 1.0
            if still or timeout:
                # stop category 1: at standstill the drives are switched off and the brakes hold
                state = STATE_STOPPED
                t_stop = t
                _lock_all(braked, locked, v)
                refine_until = t + REFINE_TIME
        # --- record
        if record:
            _record(n, encoder, joint_cmd, tau, f, fint, pose, state, tp, x, R, rec_axes, rec_force, rec_scalars)
        for i in range(N):
            for k in range(3):
                encoder_prev[i, k] = encoder[i, k]
        # --- path time for the next tick
        rn, rdn = _path_rate(state, estopped, t, Ts, t_det, supervisor[SUP_STOP_TIME])
        tp += 0.5 * (r + rn) * Ts
        r = rn
        rd = rdn
        # --- integrate the plant over the servo period
        ns = substeps * REFINE_FACTOR if t < refine_until else substeps
        hs = Ts / ns
        for s in range(ns):
            ros2_step(x, v, R, hs, tau, z_accel_cmd, locked, axis_params, positioner_params, G, base_origin, rho, cup_normal, inertia, inertia_inv, gravity, scalars, cup_released)
        if not _is_finite(x, v):
            events[EV_DIVERGED_AT] = t + Ts
            n_next = n + 1
            break
    step_state[STEP_NEXT_TICK] = n_next
    step_state[STEP_STATE] = state
    step_state[STEP_PATH_TIME] = tp
    step_state[STEP_PATH_RATE] = r
    step_state[STEP_PATH_RATE_SLOPE] = rd
    step_state[STEP_DETECTED_AT] = t_det
    step_state[STEP_STOPPED_AT] = t_stop
    step_state[STEP_ESTOPPED] = 1.0 if estopped else 0.0
    step_state[STEP_VACUUM_LOST_AT] = vac_t
    step_state[STEP_REFINE_UNTIL] = refine_until
    events[EV_DETECTED_AT] = t_det
    events[EV_STOPPED_AT] = t_stop
    return n_next
