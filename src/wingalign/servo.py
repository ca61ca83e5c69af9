"""Servo simulation: 3N PID-driven axes holding one rigid wing through stiff contacts.

The plant, the drives and the supervisor are simulated at the cell's servo period (1 ms
by default) by the compiled kernel :mod:`wingalign.servo_kernel`; this module builds its
inputs from a :class:`~wingalign.cell.Cell`, runs it and shapes the results.

* Axes: motor rotor inertia J, ball screw (lead l, reduction eta), the carriage masses of
  SPEC.md (x moves m1+m2+m3, y moves m2+m3, z moves m3), regularised Coulomb friction
  ``mu |N| tanh(v / v_s)`` (v_s = ``friction_speed``, 0.1 mm/s by default) plus viscous
  friction, torque saturation at the motor's peak torque (``limits.max_torque``; none if
  the cell gives none, said in the summary), an encoder of the cell's resolution.
* Drives: cascaded position P + velocity PI per axis, with velocity and torque
  feed-forward from the inverse dynamics (:func:`wingalign.simulate.simulate` at the
  servo rate; switchable). Gains from the cell, NaN ones tuned by :func:`tune_gains`.
* Wing: rigid 6-DOF body joined to each end-effector by a 3D spring-damper
  (``servo.contact_stiffness``, ``servo.contact_damping``).
* Supervisor: following-error and internal-force limits (``servo.max_following_error``,
  ``servo.max_internal_force``) and the cups' vacuum switches; when one trips, a
  controlled stop of all axes along the planned path within ``servo.stop_time``
  (state run -> stopping -> stopped).
* Faults: :mod:`wingalign.servo_faults`.

Arrays are time-leading, (T, N, 3) = (servo tick, positioner, axis), SI units.
"""
from __future__ import annotations

import dataclasses
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import distribution, dynamics, kinematics
from . import servo_kernel as K
from .errors import InputError
from .servo_faults import Fault, parse_faults

__all__ = [
    "Fault",
    "Gains",
    "ServoInputs",
    "ServoRun",
    "MonteCarlo",
    "axis_inertia",
    "tune_gains",
    "resolve_gains",
    "build_inputs",
    "simulate_servo",
    "step_response",
    "run_inputs",
    "cup_margins",
    "monte_carlo",
    "write_servo",
    "write_monte_carlo",
    "STATES",
    "REASONS",
    "FRICTION_SPEED",
    "VACUUM_SWITCH_DELAY",
    "STANDSTILL_SPEED",
    "TUNING_DAMPING",
    "TUNING_INTEGRAL",
]

#: supervisor states, by code
STATES = ("run", "stopping", "stopped")
#: why the supervisor stopped the cell, by code
REASONS = (None, "following_error", "internal_force", "vacuum_lost", "estop")
#: v_s of the friction regularisation tanh(v / v_s), m/s
FRICTION_SPEED = 1e-4
#: delay of a cup's vacuum switch, s (a released cup is seen this long after)
VACUUM_SWITCH_DELAY = 0.02
#: all axes slower than this: standstill, m/s
STANDSTILL_SPEED = 1e-5
#: damping ratio zeta of the tuned axis (position P + velocity P part)
TUNING_DAMPING = 1.0
#: integral gain of :func:`tune_gains` as a fraction of M w^2
TUNING_INTEGRAL = 0.1


class ServoError(InputError):
    """Servo settings that cannot be simulated (names the setting and the value)."""


# ---------------------------------------------------------------------------
# Axis model and tuning
# ---------------------------------------------------------------------------


def axis_inertia(cell, *, load: bool = True) -> np.ndarray:
    """Inertia seen by each axis, as a mass along the axis: (N, 3) kg.

    M = carriage mass (x: m1+m2+m3, y: m2+m3, z: m3) + J (2 pi / (l eta))^2 (the rotor),
    plus, with ``load``, the wing's share m_B / N (the wing moves with every axis).
    """
    m = cell.masses
    carriage = np.stack([m.sum(1), m[:, 1] + m[:, 2], m[:, 2]], axis=1)
    k = cell.lead * cell.reduction / (2 * np.pi)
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
    return Gains(kp=np.full_like(M, w / (2 * damping)), kv=kv, ki=integral * M * w**2)


def resolve_gains(cell, gains: Gains | None = None) -> Gains:
    """The gains used: ``gains`` if given, else the cell's, each NaN one tuned."""
    if gains is not None:
        return Gains(*(np.broadcast_to(np.asarray(g, dtype=float), (cell.n, 3)).copy() for g in (gains.kp, gains.kv, gains.ki)))
    tuned = tune_gains(cell)
    s = cell.servo
    pick = lambda c, t: np.where(np.isnan(c), t, c)  # noqa: E731
    return Gains(pick(s.kp, tuned.kp), pick(s.kv, tuned.kv), pick(s.ki, tuned.ki))


# ---------------------------------------------------------------------------
# Inputs of the kernel
# ---------------------------------------------------------------------------


@dataclass
class ServoInputs:
    """Everything the kernel needs, SI; see :func:`wingalign.servo_kernel.simulate_kernel`.

    plan_run / plan_run_nofriction: the inverse-dynamics runs at the servo rate.
    faults: the parsed faults. gains: :class:`Gains`. n_ticks: rows of the output.
    """

    cell: object
    ax: np.ndarray
    pp: np.ndarray
    G: np.ndarray
    borig: np.ndarray
    rho: np.ndarray
    normal: np.ndarray
    Iw: np.ndarray
    Iinv: np.ndarray
    gvec: np.ndarray
    sc: np.ndarray
    cup: np.ndarray
    B: np.ndarray
    plan: np.ndarray
    fax: np.ndarray
    frel: np.ndarray
    sup: np.ndarray
    x0: np.ndarray
    R0: np.ndarray
    integ0: np.ndarray
    nsub: int
    n_ticks: int
    gains: Gains
    faults: tuple = ()
    plan_run: object = None
    plan_run_nofriction: object = None
    W: np.ndarray | None = None
    options: dict = field(default_factory=dict)

    @property
    def period(self) -> float:
        return float(self.sc[K.S_TS])

    def kernel_args(self):
        return (self.ax, self.pp, self.G, self.borig, self.rho, self.normal, self.Iw, self.Iinv, self.gvec, self.sc, self.cup, self.B, self.plan, self.fax, self.frel, self.sup, self.x0, self.R0, self.integ0)


def _servo_plan(cell, Ts: float):
    """Inverse-dynamics runs (with and without Coulomb friction) at the servo rate."""
    from .simulate import simulate

    ticks = cell.move.duration / Ts
    if abs(ticks - round(ticks)) > 1e-6 * max(1.0, ticks):
        raise ServoError(f"servo.period = {Ts:g} s does not divide move.duration = {cell.move.duration:g} s into whole servo periods")
    rate = 1.0 / Ts
    run = simulate(cell, rate=rate)
    run_nf = simulate(cell, rate=rate, friction=False)
    return run, run_nf


def initial_wing_pose(cell, joint0, h0, stiffness):
    """Wing pose at rest on the contact springs carrying the forces h0.

    joint0: (N, 3) joint coordinates, m. h0: (N, 3) forces on the wing in {F}, N (e.g. the
    inverse dynamics' at t = 0). The springs stretch by h0 / K, so the wing points sit at
    e_i - h0_i / K; the rigid fit of r_i - c onto them gives (R0 (3, 3), Xc0 (3,) m).
    For forces in the range of W^T (any min-norm distribution) the fit is exact to first
    order: the equal springs of a rigid body carry exactly the min-norm forces. A few
    Newton steps on the 6 pose coordinates then make it the springs' exact static
    equilibrium (forces and moments balance the weight; valid for a move starting at rest).
    """
    e = kinematics.from_joint(cell, joint0)
    p = e - h0 / stiffness if stiffness > 0 else e
    rho = cell.attach - cell.com
    R0, Xc0 = kinematics.rigid_fit(rho, p)
    if stiffness <= 0:
        return R0, Xc0
    # polish to the exact static equilibrium of the springs (the fit is exact to first order
    # in the sag rotation, ~3e-5 rad: its residual is ~1e-9 m, ~0.05 N): Newton on (Xc, phi)
    from .rotations import rotvec_to_matrix

    g = dynamics.gravity_vector(cell)

    def residual(y):
        R = R0 @ rotvec_to_matrix(y[3:])
        f = stiffness * (e - y[:3] - rho @ R.T)
        return np.concatenate([f.sum(0) + cell.mass * g, np.cross(rho, f @ R).sum(0)]) / stiffness

    y = np.concatenate([Xc0, np.zeros(3)])
    for _ in range(4):
        r = residual(y)
        J = np.empty((6, 6))
        for c in range(6):
            d = np.zeros(6)
            d[c] = 1e-7
            J[:, c] = (residual(y + d) - residual(y - d)) / 2e-7
        y = y - np.linalg.solve(J, r)
    return R0 @ rotvec_to_matrix(y[3:]), y[:3]


def build_inputs(
    cell,
    faults=(),
    *,
    gains: Gains | None = None,
    feedforward: bool | None = None,
    substeps: int = 2,
    tail: float = 0.0,
    seed: int = 0,
    friction_speed: float = FRICTION_SPEED,
    vacuum_delay: float = VACUUM_SWITCH_DELAY,
    standstill_speed: float = STANDSTILL_SPEED,
    supervisor: bool = True,
    plan=None,
) -> ServoInputs:
    """Arrays of the kernel for ``cell`` with ``faults`` (specs or :class:`Fault`).

    feedforward: None = the cell's ``servo.feedforward``. substeps: ROS2 steps per servo
    period. tail: seconds simulated after the move's end. seed: the e-stop brake order.
    supervisor: False disables the limit checks (the plant and faults still run).
    plan: optional (run, run_nofriction) from a previous call, to skip the inverse dynamics.
    """
    s = cell.servo
    Ts = float(s.period)
    N = cell.n
    if int(substeps) != substeps or substeps < 1:
        raise ServoError(f"substeps = {substeps!r} must be a positive integer")
    if not np.isfinite(tail) or tail < 0:
        raise ServoError(f"tail = {tail!r} s must be >= 0")
    if not friction_speed > 0:
        raise ServoError(f"friction_speed = {friction_speed!r} m/s must be positive")
    run, run_nf = plan if plan is not None else _servo_plan(cell, Ts)
    Tp = len(run.t)
    n_ticks = Tp + int(round(tail / Ts))
    duration = (n_ticks - 1) * Ts
    faults = parse_faults(faults, cell.names, duration=duration)
    g = resolve_gains(cell, gains)
    for nm, arr in (("kp", g.kp), ("kv", g.kv), ("ki", g.ki)):
        if not (np.isfinite(arr).all() and (arr >= 0).all()):
            raise ServoError(f"gain {nm} = {arr.tolist()}: must be finite and >= 0")

    ks = cell.lead * cell.reduction / (2 * np.pi)
    M = axis_inertia(cell, load=False)
    ax = np.zeros((N, 3, K.NAX))
    ax[..., K.A_MINV] = 1.0 / M
    ax[..., K.A_KS] = ks
    ax[..., K.A_MU] = cell.friction
    ax[..., K.A_VISC] = s.viscous
    ax[:, 2, K.A_GRAV] = cell.masses[:, 2] * cell.gravity
    ax[..., K.A_ENC] = s.encoder_resolution
    ax[..., K.A_KP] = g.kp
    ax[..., K.A_KV] = g.kv
    ax[..., K.A_KI] = g.ki
    tmax = cell.limits.max_torque
    ax[..., K.A_TMAX] = np.where(np.isnan(tmax), np.inf, tmax)

    m = cell.masses
    c = cell.contact
    pp = np.zeros((N, K.NPP))
    pp[:, K.P_M123] = m.sum(1)
    pp[:, K.P_M23] = m[:, 1] + m[:, 2]
    pp[:, K.P_M3] = m[:, 2]
    pp[:, K.P_MUCUP] = np.where(np.isfinite(c.static_friction), c.static_friction, 0.0)

    cup = np.zeros((N, K.NCUP))
    cup[:, K.C_HOLD] = np.where(np.isfinite(c.vacuum_hold), c.vacuum_hold, 0.0)
    cup[:, K.C_PRESS] = np.where(np.isfinite(c.min_press), c.min_press, 0.0)
    cup[:, K.C_SF] = np.where(np.isfinite(c.safety_factor), c.safety_factor, 1.0)
    cup[:, K.C_MUS] = np.where(np.isfinite(c.static_friction), c.static_friction, 0.0)
    cup[:, K.C_CHK_HOLD] = c.present & np.isfinite(c.vacuum_hold)
    cup[:, K.C_CHK_PRESS] = c.present & np.isfinite(c.min_press)
    cup[:, K.C_CHK_SLIP] = c.present & np.isfinite(c.static_friction)

    W = dynamics.wrench_matrix(cell)
    B = distribution.null_space(W)

    plan_arr = np.zeros((Tp, N, 3, K.NPL))
    plan_arr[..., K.L_J] = run.joint
    plan_arr[..., K.L_V] = run.velocity
    plan_arr[..., K.L_A] = run.acceleration
    plan_arr[..., K.L_TNF] = run_nf.torque
    plan_arr[..., K.L_TFR] = run.torque - run_nf.torque
    plan_arr[..., K.L_P] = kinematics.from_joint(cell, run.joint)

    ff = s.feedforward if feedforward is None else bool(feedforward)

    fax = np.zeros((N, 3, K.NFA))
    fax[..., K.F_STALL_T] = np.inf
    fax[..., K.F_OFF_T] = np.inf
    fax[..., K.F_LAG_T] = np.inf
    frel = np.full(N, np.inf)
    estop_t = np.inf
    for f in faults:
        i, k = f.positioner, f.axis
        if f.kind == "stall":
            fax[i, k, K.F_STALL_T] = f.at
        elif f.kind == "offset":
            fax[i, k, K.F_OFF_T] = f.at
            fax[i, k, K.F_OFF_V] = f.value
        elif f.kind == "lag":
            if f.value_unit == "time":
                delay = f.value
            else:
                vpk = np.abs(run.velocity[:, i, k]).max()
                if not vpk > 0:
                    raise ServoError(f"--fault {f.spec!r}: {f.target(cell.names)} does not move in this plan, so a lag length means nothing; give the lag as a time (lag=0.3s)")
                delay = f.value / vpk
            fax[i, k, K.F_LAG_T] = f.at
            fax[i, k, K.F_LAG_N] = max(1, int(round(delay / Ts)))
        elif f.kind == "release":
            frel[i] = f.at
        elif f.kind == "estop":
            estop_t = f.at
            order = np.random.default_rng(seed).permutation(3 * N)
            spread = f.value
            dt = np.zeros(3 * N)
            dt[order] = spread * np.arange(3 * N) / max(1, 3 * N - 1)
            fax[..., K.F_BRAKE_DT] = dt.reshape(N, 3)

    sup = np.zeros(K.NSUP)
    sup[K.U_MAXERR] = s.max_following_error if supervisor else np.inf
    sup[K.U_MAXINT] = s.max_internal_force if supervisor else np.inf
    sup[K.U_STOPT] = s.stop_time
    sup[K.U_VACDELAY] = vacuum_delay if supervisor else np.inf
    sup[K.U_VSTAND] = standstill_speed
    sup[K.U_FF] = 1.0 if ff else 0.0
    sup[K.U_ESTOP_T] = estop_t

    sc = np.zeros(K.NSC)
    sc[K.S_MB] = cell.mass
    sc[K.S_K] = s.contact_stiffness
    sc[K.S_C] = s.contact_damping
    sc[K.S_VS] = friction_speed
    sc[K.S_G0] = cell.gravity
    sc[K.S_TS] = Ts

    R0, Xc0 = initial_wing_pose(cell, run.joint[0], run.contact_force[0], s.contact_stiffness)
    nv = 3 * N + 6
    x0 = np.zeros(nv)
    x0[: 3 * N] = run.joint[0].ravel()
    x0[3 * N : 3 * N + 3] = Xc0
    integ0 = np.zeros((N, 3)) if ff else run_nf.torque[0] / ks  # a drive already holding the load

    return ServoInputs(
        cell=cell,
        ax=ax,
        pp=pp,
        G=np.ascontiguousarray(kinematics.rz(cell.base_yaw)),
        borig=np.ascontiguousarray(cell.base_origin, dtype=float),
        rho=np.ascontiguousarray(cell.attach - cell.com),
        normal=np.ascontiguousarray(cell.contact.normal, dtype=float),
        Iw=np.ascontiguousarray(cell.inertia, dtype=float),
        Iinv=np.linalg.inv(cell.inertia),
        gvec=dynamics.gravity_vector(cell),
        sc=sc,
        cup=cup,
        B=np.ascontiguousarray(B),
        plan=plan_arr,
        fax=fax,
        frel=frel,
        sup=sup,
        x0=x0,
        R0=np.ascontiguousarray(R0),
        integ0=integ0,
        nsub=int(substeps),
        n_ticks=n_ticks,
        gains=g,
        faults=faults,
        plan_run=run,
        plan_run_nofriction=run_nf,
        W=W,
        options=dict(feedforward=ff, substeps=int(substeps), tail=tail, seed=seed, friction_speed=friction_speed, vacuum_delay=vacuum_delay, standstill_speed=standstill_speed, supervisor=supervisor),
    )


# ---------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------


def _time_or_none(v):
    return None if v is None or not np.isfinite(v) else float(v)


@dataclass(frozen=True)
class ServoRun:
    """One servo simulation over T servo ticks.

    t: (T,) s. joint_measured: (T, N, 3) encoder readings, m. following_error: (T, N, 3)
    command - reading, m. torque: (T, N, 3) motor torque, N m. contact_force: (T, N, 3)
    force of each end-effector on the wing in {F}, N; contact_force_wing: the same in {M}.
    internal_force: (T,) |null-space part| of the contact forces in {M}, N. pose_error:
    (T,) largest distance of a wing attachment point from the commanded one, m.
    state: (T,) int codes of :data:`STATES`. wing_com: (T, 3) centre of mass in {F}, m;
    wing_rotation: (T, 3, 3). path_time: (T,) s, plan time of the command (it stops
    advancing in a controlled stop). events: dict (fault_at, detected_at, stopped_at,
    reason, ...). cup: dict, the cup checks. inputs: the :class:`ServoInputs`.
    """

    cell: object
    t: np.ndarray
    joint_measured: np.ndarray
    following_error: np.ndarray
    torque: np.ndarray
    contact_force: np.ndarray
    contact_force_wing: np.ndarray
    internal_force: np.ndarray
    pose_error: np.ndarray
    state: np.ndarray
    wing_com: np.ndarray
    wing_rotation: np.ndarray
    path_time: np.ndarray
    events: dict
    cup: dict
    inputs: ServoInputs = field(repr=False)
    stats: dict = field(default_factory=dict, repr=False)

    @property
    def columns(self) -> list[str]:
        """Column names of servo.csv."""
        cols = ["t"]
        for name in self.cell.names:
            for ax in "xyz":
                cols += [f"{name}_{ax}_q", f"{name}_{ax}_err", f"{name}_{ax}_torque"]
        for name in self.cell.names:
            cols += [f"{name}_fx", f"{name}_fy", f"{name}_fz"]
        return cols + ["internal", "pose_err", "state"]

    def numeric_table(self) -> np.ndarray:
        """(T, C - 1) numbers of servo.csv (all columns but ``state``), SI."""
        T, N = self.t.shape[0], self.cell.n
        per_axis = np.stack([self.joint_measured, self.following_error, self.torque], axis=-1).reshape(T, -1)
        return np.concatenate([self.t[:, None], per_axis, self.contact_force.reshape(T, -1), self.internal_force[:, None], self.pose_error[:, None]], axis=1)

    def state_names(self) -> np.ndarray:
        """(T,) the supervisor state of each row as text."""
        return np.array(STATES, dtype=object)[self.state]

    def plan_contact_force(self) -> np.ndarray:
        """Inverse-dynamics contact forces at each row's path time: (T, N, 3) {F}, N."""
        run = self.inputs.plan_run
        Ts = self.inputs.period
        u = np.clip(self.path_time / Ts, 0, len(run.t) - 1)
        n = np.minimum(np.floor(u).astype(int), len(run.t) - 2)
        a = (u - n)[:, None, None]
        return (1 - a) * run.contact_force[n] + a * run.contact_force[n + 1]

    def summary(self) -> dict:
        """The content of servo.json (SI units)."""
        cell, inp = self.cell, self.inputs
        names = cell.names
        ferr = np.abs(self.following_error)
        kt, ki, kk = np.unravel_index(np.nanargmax(ferr), ferr.shape) if np.isfinite(ferr).any() else (0, 0, 0)
        it = int(np.nanargmax(self.internal_force)) if np.isfinite(self.internal_force).any() else 0
        ev = self.events
        fdev = np.linalg.norm(self.contact_force - self.plan_contact_force(), axis=-1)
        mt = cell.limits.max_torque
        g = inp.gains
        Mx = axis_inertia(cell, load=False)
        gains = {
            f"{names[i]}.{'xyz'[k]}": {"kp_1_s": g.kp[i, k], "kv_N_s_m": g.kv[i, k], "ki_N_m": g.ki[i, k], "axis_inertia_kg": Mx[i, k], "max_torque_Nm": (None if np.isnan(mt[i, k]) else mt[i, k])}
            for i in range(cell.n)
            for k in range(3)
        }
        out = {
            "cell": cell.name,
            "duration_s": float(self.t[-1]),
            "period_s": inp.period,
            "rows": int(len(self.t)),
            "integrator": f"ROS2 Rosenbrock-W (L-stable, order 2), {inp.nsub} steps per servo period, stiff contact/friction part linearly implicit, rotation on SO(3) by the exponential map",
            "feedforward": bool(inp.options["feedforward"]),
            "supervisor": bool(inp.options["supervisor"]),
            "bandwidth_Hz": cell.servo.bandwidth,
            "contact_stiffness_N_m": cell.servo.contact_stiffness,
            "contact_damping_N_s_m": cell.servo.contact_damping,
            "friction_speed_m_s": inp.options["friction_speed"],
            "torque_saturation": ("none: the cell gives no max_torque" if np.isnan(mt).all() else "at limits.max_torque" + (" (axes without a limit: none)" if np.isnan(mt).any() else "")),
            "saturated_samples": int(self.stats.get("saturated", 0)),
            "gains": gains,
            "faults": [{"spec": f.spec, "kind": f.kind, "target": f.target(names), "at_s": f.at, "value": f.value, "value_unit": f.value_unit} for f in inp.faults],
            "limits": {"max_following_error_m": cell.servo.max_following_error, "max_internal_force_N": cell.servo.max_internal_force, "stop_time_s": cell.servo.stop_time, "vacuum_switch_delay_s": inp.options["vacuum_delay"], "standstill_speed_m_s": inp.options["standstill_speed"]},
            "max_following_error": float(ferr[kt, ki, kk]),
            "max_following_error_axis": f"{names[ki]}.{'xyz'[kk]}",
            "max_following_error_time": float(self.t[kt]),
            "max_following_error_per_axis": {f"{names[i]}.{'xyz'[k]}": float(np.nanmax(ferr[:, i, k])) for i in range(cell.n) for k in range(3)},
            "max_internal_force": float(self.internal_force[it]),
            "max_internal_force_time": float(self.t[it]),
            "max_pose_error": float(np.nanmax(self.pose_error)),
            "max_contact_force_deviation_N": float(np.nanmax(fdev)),
            "max_contact_force_deviation_note": "largest |f - f_inverse_dynamics| over the run, the plan's forces taken at the command's path time",
            "max_torque": {f"{names[i]}.{'xyz'[k]}": float(np.nanmax(np.abs(self.torque[:, i, k]))) for i in range(cell.n) for k in range(3)},
            "fault_at": ev["fault_at"],
            "detected_at": ev["detected_at"],
            "stopped_at": ev["stopped_at"],
            "detection_reason": ev["reason"],
            "detection_target": ev["reason_target"],
            "detection_delay_s": (None if ev["detected_at"] is None or ev["fault_at"] is None else ev["detected_at"] - ev["fault_at"]),
            "stop_duration_s": (None if ev["stopped_at"] is None or ev["detected_at"] is None else ev["stopped_at"] - ev["detected_at"]),
            "stopped_by": ev["stopped_by"],
            "stop_note": "stopped_at: all axes slower than standstill_speed after the stop ramp ('standstill'), or stop_time after the ramp at the latest ('timeout', the drives still creeping against each other); then the brakes hold and the drives are off",
            "final_state": STATES[int(self.state[-1])],
            "diverged_at": ev.get("diverged_at"),
            "cup_limit_broken": bool(self.cup["broken"]),
            "cup_check": self.cup,
        }
        return out


def cup_margins(cell, F_wing, released=None):
    """Cup margins of contact forces (the conditions of the check issue), N.

    F_wing: (..., N, 3) forces of the cups on the wing in {M}, N. released: optional
    (..., N) bool, the cup has lost its vacuum (its hold counts as 0).
    With f_n = f . n (n the cup normal into the wing) and f_t the tangential part:
    hold = f_n + vacuum_hold / safety_factor, press = f_n - min_press,
    slip = static_friction (f_n + vacuum_hold) / safety_factor - |f_t|; each >= 0 holds.
    Returns (hold, press, slip), each (..., N), NaN where the cell sets no such limit.
    """
    c = cell.contact
    F = np.asarray(F_wing, dtype=float)
    n = c.normal
    fn = np.einsum("...ni,ni->...n", F, n)
    ft = np.linalg.norm(F - fn[..., None] * n, axis=-1)
    rel = np.zeros(F.shape[:-1], dtype=bool) if released is None else np.broadcast_to(released, F.shape[:-1])
    present = c.present
    chk_hold = present & np.isfinite(c.vacuum_hold)
    hold_val = np.where(chk_hold, np.nan_to_num(c.vacuum_hold), 0.0)
    hold_val = np.where(rel, 0.0, hold_val)
    sf = np.where(np.isfinite(c.safety_factor), c.safety_factor, 1.0)
    hold = np.where(chk_hold | rel, fn + hold_val / sf, np.nan)
    press = np.where(present & np.isfinite(c.min_press), fn - np.nan_to_num(c.min_press), np.nan)
    slip = np.where(present & np.isfinite(c.static_friction), np.nan_to_num(c.static_friction) * (fn + hold_val) / sf - ft, np.nan)
    return hold, press, slip


def _cup_report(cell, t, F_wing, released_at) -> dict:
    """Cup checks over a run: least margins, first breach per positioner."""
    rel = t[:, None] >= released_at[None, :] - 1e-12
    hold, press, slip = cup_margins(cell, F_wing, rel)
    out = {"checked": bool(cell.contact.present.any() or np.isfinite(released_at).any()), "broken": False, "positioners": {}}
    if not out["checked"]:
        out["note"] = "unchecked: the cell gives no contact limits (positioner.contact)"
    first = None
    for i, name in enumerate(cell.names):
        d = {}
        for label, m in (("hold", hold[:, i]), ("press", press[:, i]), ("slip", slip[:, i])):
            if np.isnan(m).all():
                d[label] = None
                continue
            k = int(np.nanargmin(m))
            bad = np.flatnonzero(m < 0)
            d[label] = {"min_margin_N": float(m[k]), "min_margin_time_s": float(t[k]), "broken_at_s": (float(t[bad[0]]) if bad.size else None)}
            if bad.size:
                out["broken"] = True
                if first is None or t[bad[0]] < first[0]:
                    first = (float(t[bad[0]]), name, label)
        out["positioners"][name] = d
    out["first_break"] = None if first is None else {"time_s": first[0], "positioner": first[1], "condition": first[2]}
    return out


def run_inputs(inp: ServoInputs, *, record: bool = True) -> ServoRun:
    """Run the kernel on prepared inputs and shape a :class:`ServoRun`."""
    N, T = inp.cell.n, inp.n_ticks
    shape_T = T if record else 1
    rec_ax = np.full((shape_T, N, 3, 3), np.nan)
    rec_f = np.full((shape_T, N, 3), np.nan)
    rec_s = np.full((shape_T, K.NRS), np.nan)
    maxerr = np.zeros((N, 3))
    cupmin = np.zeros((N, 3))
    ev = np.zeros(K.NEV)
    K.simulate_kernel(*inp.kernel_args(), inp.nsub, T, record, rec_ax, rec_f, rec_s, maxerr, cupmin, ev)
    return _shape_run(inp, rec_ax, rec_f, rec_s, maxerr, cupmin, ev)


def _events(inp, ev) -> dict:
    names = inp.cell.names
    starts = [f.at for f in inp.faults]
    reason = REASONS[int(ev[K.E_REASON])] if np.isfinite(ev[K.E_REASON]) else None
    target = None
    if reason == "following_error":
        target = f"{names[int(ev[K.E_REASON_I])]}.{'xyz'[int(ev[K.E_REASON_K])]}"
    elif reason == "vacuum_lost":
        target = names[int(ev[K.E_REASON_I])]
    elif reason in ("internal_force", "estop"):
        target = "cell"
    return {
        "fault_at": (min(starts) if starts else None),
        "detected_at": _time_or_none(ev[K.E_DET]),
        "stopped_at": _time_or_none(ev[K.E_STOP]),
        "reason": reason,
        "reason_target": target,
        "diverged_at": (float(ev[K.E_BAD]) if ev[K.E_BAD] > 0 else None),
        "stopped_by": (None if not np.isfinite(ev[K.E_STOP]) else ("timeout" if ev[K.E_TIMEOUT] > 0 else ("brakes" if reason == "estop" else "standstill"))),
    }


def _shape_run(inp, rec_ax, rec_f, rec_s, maxerr, cupmin, ev) -> ServoRun:
    cell = inp.cell
    T = rec_ax.shape[0]
    t = np.arange(T) * inp.period
    R = rec_s[:, K.R_R : K.R_R + 9].reshape(T, 3, 3)
    f = rec_f
    FM = np.einsum("tji,tnj->tni", R, f)
    events = _events(inp, ev)
    if events["diverged_at"] is not None:
        raise RuntimeError(f"servo simulation diverged at t = {events['diverged_at']:g} s (non-finite state); reduce the servo period or gains, or add substeps")
    cup = _cup_report(cell, t, FM, inp.frel)
    return ServoRun(
        cell=cell,
        t=t,
        joint_measured=rec_ax[..., 0],
        following_error=rec_ax[..., 1],
        torque=rec_ax[..., 2],
        contact_force=f,
        contact_force_wing=FM,
        internal_force=rec_s[:, K.R_INT],
        pose_error=rec_s[:, K.R_POSE],
        state=rec_s[:, K.R_STATE].astype(int),
        wing_com=rec_s[:, K.R_X : K.R_X + 3],
        wing_rotation=R,
        path_time=rec_s[:, K.R_TAU_P],
        events=events,
        cup=cup,
        inputs=inp,
        stats={"saturated": int(ev[K.E_SAT]), "maxerr": maxerr, "cupmin": cupmin, "max_internal": float(ev[K.E_MAXINT])},
    )


def step_response(cell, axis: str = "P1.x", step: float = 1e-3, duration: float = 2.0, *, gains: Gains | None = None, feedforward: bool = False, substeps: int = 2):
    """Step response of one axis alone (no wing: contact stiffness and damping 0).

    axis: "P1.x" style name. step: position step, m, commanded from the second servo tick.
    duration: s (a whole number of servo periods). The drive is the cell's (gains as
    :func:`resolve_gains`, or ``gains``), friction, encoder and torque limit included;
    the z axis starts holding its rod's weight. Returns (t (T,) s, x (T,) m the encoder
    reading minus its start value, the :class:`ServoRun`).
    """
    name, _, a = axis.rpartition(".")
    if name not in cell.names or a not in ("x", "y", "z"):
        raise ServoError(f"step_response: axis = {axis!r} is not an axis of this cell (e.g. {cell.names[0]}.x)")
    i, k = cell.names.index(name), "xyz".index(a)
    free = dataclasses.replace(cell.servo, contact_stiffness=0.0, contact_damping=0.0)
    c = dataclasses.replace(cell, servo=free).with_move(start=cell.move.start, target=cell.move.start, duration=float(duration))
    inp = build_inputs(c, gains=resolve_gains(cell, gains), feedforward=feedforward, substeps=substeps, supervisor=False)
    pl = inp.plan
    pl[..., K.L_V] = 0.0
    pl[..., K.L_A] = 0.0
    pl[..., K.L_TFR] = 0.0
    pl[..., K.L_TNF] = 0.0
    pl[:, :, 2, K.L_TNF] = (cell.masses[:, 2] * cell.gravity * inp.ax[:, 2, K.A_KS])[None]  # the rod's own weight
    pl[1:, i, k, K.L_J] += step
    inp.integ0[:] = 0.0 if feedforward else pl[0, ..., K.L_TNF] / inp.ax[..., K.A_KS]
    run = run_inputs(inp)
    return run.t, run.joint_measured[:, i, k] - run.joint_measured[0, i, k], run


def simulate_servo(cell, faults=(), **options) -> ServoRun:
    """Simulate the cell's move through its servo drives, with optional faults.

    faults: specs such as ``"P2.z:stall@5s"`` (see :mod:`wingalign.servo_faults`) or
    :class:`Fault` objects. options: those of :func:`build_inputs` (gains, feedforward,
    substeps, tail, seed, friction_speed, vacuum_delay, standstill_speed, supervisor, plan).
    Returns a :class:`ServoRun` with one row per servo period.
    """
    return run_inputs(build_inputs(cell, faults, **options))


# ---------------------------------------------------------------------------
# Monte Carlo
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class MonteCarlo:
    """Monte Carlo runs with random gains, encoder offsets and friction.

    factors: dict of (M, N, 3) arrays: kp, kv, ki gain factors, friction factor;
    offset: (M, N, 3) encoder offsets, m. Results per run: max_following_error (M, N, 3) m,
    max_internal_force (M,) N, detected_at (M,) s (NaN: never), reason (M,) codes,
    cup_min (M, N, 3) least cup margins (hold, press, slip) N (NaN unchecked).
    settings: the spreads and seed.
    """

    factors: dict
    offset: np.ndarray
    max_following_error: np.ndarray
    max_internal_force: np.ndarray
    detected_at: np.ndarray
    stopped_at: np.ndarray
    reason: np.ndarray
    cup_min: np.ndarray
    settings: dict
    cell: object = field(repr=False, default=None)

    @property
    def runs(self) -> int:
        return len(self.max_internal_force)

    def summary(self) -> dict:
        fe = self.max_following_error.reshape(self.runs, -1).max(1)
        fi = self.max_internal_force
        cup_broken = np.nan_to_num(self.cup_min, nan=np.inf).reshape(self.runs, -1).min(1) < 0
        stopped = np.isfinite(self.detected_at)

        def stats(a):
            return {"mean": float(np.mean(a)), "p50": float(np.percentile(a, 50)), "p95": float(np.percentile(a, 95)), "max": float(np.max(a)), "min": float(np.min(a))}

        return {
            "runs": self.runs,
            "settings": self.settings,
            "max_following_error_m": stats(fe),
            "max_internal_force_N": stats(fi),
            "runs_stopped_by_supervisor": int(stopped.sum()),
            "stop_reasons": {str(REASONS[int(r)]): int((self.reason == r).sum()) for r in np.unique(self.reason[stopped])} if stopped.any() else {},
            "runs_with_cup_limit_broken": int(cup_broken.sum()),
            "cup_limits_checked": bool(self.cell.contact.present.any()) if self.cell is not None else None,
        }

    def table(self):
        """(columns, (M, C) array) of monte_carlo.csv, one row per run, SI."""
        names = self.cell.names
        cols, data = ["run"], [np.arange(self.runs)[:, None]]
        for key in ("kp", "kv", "ki", "friction"):
            cols += [f"{n}_{a}_{key}_factor" for n in names for a in "xyz"]
            data.append(self.factors[key].reshape(self.runs, -1))
        cols += [f"{n}_{a}_offset" for n in names for a in "xyz"]
        data.append(self.offset.reshape(self.runs, -1))
        cols += [f"{n}_{a}_max_err" for n in names for a in "xyz"]
        data.append(self.max_following_error.reshape(self.runs, -1))
        cols += ["max_internal", "detected_at", "stopped_at", "reason"]
        data += [self.max_internal_force[:, None], self.detected_at[:, None], self.stopped_at[:, None], self.reason[:, None].astype(float)]
        return cols, np.concatenate(data, axis=1)


def monte_carlo(
    cell,
    runs: int = 100,
    faults=(),
    *,
    seed: int = 0,
    gain_spread: float = 0.3,
    offset_spread: float = 5e-6,
    friction_spread: float = 0.5,
    progress=None,
    workers: int | None = None,
    **options,
) -> MonteCarlo:
    """``runs`` servo simulations with random drive gains, encoder offsets and friction.

    Each gain of each axis is scaled by a factor uniform in [1 - gain_spread, 1 + gain_spread],
    each encoder reads an offset uniform in [-offset_spread, offset_spread] m from t = 0,
    each friction coefficient is scaled by a factor uniform in [1 - friction_spread,
    1 + friction_spread]; numpy's default_rng(seed). The runs go in parallel on ``workers``
    threads (default: the CPU count; the compiled kernel releases the GIL);
    progress(done, total) is called after each run. options: as :func:`build_inputs`.
    """
    if int(runs) != runs or runs < 1:
        raise ServoError(f"monte_carlo: runs = {runs!r} must be a positive integer")
    for nm, v, hi in (("gain_spread", gain_spread, 1.0), ("friction_spread", friction_spread, 1.0), ("offset_spread", offset_spread, np.inf)):
        if not (0 <= v < hi):
            raise ServoError(f"monte_carlo: {nm} = {v!r} must be in [0, {hi})")
    base = build_inputs(cell, faults, seed=seed, **options)
    M, N = int(runs), cell.n
    rng = np.random.default_rng(seed)
    fk = {key: rng.uniform(1 - gain_spread, 1 + gain_spread, (M, N, 3)) for key in ("kp", "kv", "ki")}
    fk["friction"] = rng.uniform(1 - friction_spread, 1 + friction_spread, (M, N, 3))
    offset = rng.uniform(-offset_spread, offset_spread, (M, N, 3))
    axb = np.repeat(base.ax[None], M, axis=0)
    axb[..., K.A_KP] *= fk["kp"]
    axb[..., K.A_KV] *= fk["kv"]
    axb[..., K.A_KI] *= fk["ki"]
    axb[..., K.A_MU] *= fk["friction"]
    faxb = np.repeat(base.fax[None], M, axis=0)
    has_off = np.isfinite(faxb[..., K.F_OFF_T])
    faxb[..., K.F_OFF_V] = np.where(has_off, faxb[..., K.F_OFF_V] + offset, offset)
    faxb[..., K.F_OFF_T] = np.where(has_off, faxb[..., K.F_OFF_T], 0.0)
    integ0b = np.repeat(base.integ0[None], M, axis=0)
    maxerr = np.zeros((M, N, 3))
    cupmin = np.zeros((M, N, 3))
    ev = np.zeros((M, K.NEV))
    if workers is None:
        workers = max(1, os.cpu_count() or 1)
    args = base.kernel_args()
    d_ax, d_f, d_s = np.empty((1, N, 3, 3)), np.empty((1, N, 3)), np.empty((1, K.NRS))

    def one(m):
        a = list(args)
        a[0], a[13], a[18] = axb[m], faxb[m], integ0b[m]
        # the kernel releases the GIL (nogil): the threads run in parallel
        K.simulate_kernel(*a, base.nsub, base.n_ticks, False, d_ax, d_f, d_s, maxerr[m], cupmin[m], ev[m])
        return m

    if progress is not None:
        progress(0, M)
    done = 0
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for _ in pool.map(one, range(M)):
            done += 1
            if progress is not None:
                progress(done, M)
    bad = ev[:, K.E_BAD] > 0
    if bad.any():
        raise RuntimeError(f"monte_carlo: {int(bad.sum())} of {M} runs diverged (first: run {int(np.flatnonzero(bad)[0])})")
    settings = {"seed": seed, "gain_spread": gain_spread, "offset_spread_m": offset_spread, "friction_spread": friction_spread, "faults": [f.spec for f in base.faults], "period_s": base.period, "substeps": base.nsub, "duration_s": (base.n_ticks - 1) * base.period}
    return MonteCarlo(
        factors=fk,
        offset=offset,
        max_following_error=maxerr,
        max_internal_force=ev[:, K.E_MAXINT],
        detected_at=np.where(np.isfinite(ev[:, K.E_DET]), ev[:, K.E_DET], np.nan),
        stopped_at=np.where(np.isfinite(ev[:, K.E_STOP]), ev[:, K.E_STOP], np.nan),
        reason=ev[:, K.E_REASON].astype(int),
        cup_min=cupmin,
        settings=settings,
        cell=cell,
    )


# ---------------------------------------------------------------------------
# Writing
# ---------------------------------------------------------------------------


def _write_servo_csv(path: Path, run: ServoRun) -> None:
    import io

    buf = io.StringIO()
    np.savetxt(buf, run.numeric_table(), delimiter=",", fmt="%.12g")
    states = run.state_names()
    lines = buf.getvalue().splitlines()
    with open(path, "w", newline="") as fh:
        fh.write(",".join(run.columns) + "\n")
        fh.write("\n".join(f"{ln},{s}" for ln, s in zip(lines, states)))
        fh.write("\n")


def write_servo_files(folder: Path, run: ServoRun, *, figures: bool = True) -> None:
    """servo.csv, servo.json and (figures) servo.png, servo_errors.png, servo_torque.png into folder."""
    from .results import write_json

    folder = Path(folder)
    _write_servo_csv(folder / "servo.csv", run)
    write_json(folder / "servo.json", run.summary())
    if figures:
        from . import servo_plots

        servo_plots.overview_figure(run, folder / "servo.png")
        servo_plots.error_figure(run, folder / "servo_errors.png")
        servo_plots.torque_figure(run, folder / "servo_torque.png")


def write_monte_carlo_files(folder: Path, mc: MonteCarlo, *, figures: bool = True) -> None:
    """monte_carlo.json, monte_carlo.csv and (figures) monte_carlo.png into folder."""
    from .results import write_csv, write_json

    folder = Path(folder)
    write_json(folder / "monte_carlo.json", mc.summary())
    cols, data = mc.table()
    write_csv(folder / "monte_carlo.csv", cols, data)
    if figures:
        from . import servo_plots

        servo_plots.monte_carlo_figure(mc, folder / "monte_carlo.png")


def write_servo(run: ServoRun, out, *, figures: bool = True, monte_carlo: MonteCarlo | None = None) -> Path:
    """Write the servo results folder atomically (results.atomic_folder). Returns it."""
    from .results import atomic_folder

    out = Path(out)
    with atomic_folder(out) as tmp:
        write_servo_files(tmp, run, figures=figures)
        if monte_carlo is not None:
            write_monte_carlo_files(tmp, monte_carlo, figures=figures)
    return out


def write_monte_carlo(mc: MonteCarlo, out, *, figures: bool = True) -> Path:
    """Write only the Monte Carlo files into ``out`` atomically."""
    from .results import atomic_folder

    out = Path(out)
    with atomic_folder(out) as tmp:
        write_monte_carlo_files(tmp, mc, figures=figures)
    return out

