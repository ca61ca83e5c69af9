"""Plant assembly of the servo simulation: the compiled kernel's input arrays from a cell.

:func:`build_inputs` fills, from a :class:`~wingalign.model.cell.Cell`, its faults and the
drive gains, the parameter tables of :func:`wingalign.servo.kernel.simulate_kernel`
(slot layouts in :mod:`wingalign.servo.kernel`): the axes, the positioners, the cups, the
plan (inverse dynamics at the servo rate), the faults, the supervisor, the scalars and the
initial state (the wing at rest on its contact springs).

Arrays are time-leading, (T, N, 3) = (servo tick, positioner, axis), SI units.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from wingalign.core import distribution, dynamics, kinematics
from wingalign.servo import kernel as K
from wingalign.servo.axes import Gains, ServoError, axis_inertia, check_gains, resolve_gains
from wingalign.servo.faults import parse_faults
from wingalign.servo.supervisor import STANDSTILL_SPEED, VACUUM_SWITCH_DELAY, supervisor_settings

__all__ = ["ServoInputs", "FRICTION_SPEED", "build_inputs", "servo_plan", "initial_wing_pose"]

#: v_s of the friction regularisation tanh(v / v_s), m/s
FRICTION_SPEED = 1e-4


@dataclass
class ServoInputs:
    """Everything the kernel needs, SI; see :func:`wingalign.servo.kernel.simulate_kernel`.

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


def servo_plan(cell, Ts: float):
    """Inverse-dynamics runs (with and without Coulomb friction) at the servo rate."""
    from wingalign.core.simulate import simulate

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
    from wingalign.core.rotations import rotvec_to_matrix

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
    _check_options(substeps, tail, friction_speed)
    run, run_nf = plan if plan is not None else servo_plan(cell, Ts)
    n_ticks = len(run.t) + int(round(tail / Ts))
    faults = parse_faults(faults, cell.names, duration=(n_ticks - 1) * Ts)
    g = resolve_gains(cell, gains)
    check_gains(g)
    ff = s.feedforward if feedforward is None else bool(feedforward)
    ax = axis_table(cell, g)
    fax, frel, estop_t = fault_tables(cell, faults, run, Ts, seed)
    sup = supervisor_settings(s, supervisor=supervisor, vacuum_delay=vacuum_delay, standstill_speed=standstill_speed, feedforward=ff, estop_at=estop_t)
    x0, R0, integ0 = initial_state(cell, run, run_nf, ff)
    W = dynamics.wrench_matrix(cell)
    return ServoInputs(
        cell=cell,
        ax=ax,
        pp=positioner_table(cell),
        G=np.ascontiguousarray(kinematics.rz(cell.base_yaw)),
        borig=np.ascontiguousarray(cell.base_origin, dtype=float),
        rho=np.ascontiguousarray(cell.attach - cell.com),
        normal=np.ascontiguousarray(cell.contact.normal, dtype=float),
        Iw=np.ascontiguousarray(cell.inertia, dtype=float),
        Iinv=np.linalg.inv(cell.inertia),
        gvec=dynamics.gravity_vector(cell),
        sc=scalar_table(cell, friction_speed),
        cup=cup_table(cell),
        B=np.ascontiguousarray(distribution.null_space(W)),
        plan=plan_table(cell, run, run_nf),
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


def _check_options(substeps, tail, friction_speed) -> None:
    if int(substeps) != substeps or substeps < 1:
        raise ServoError(f"substeps = {substeps!r} must be a positive integer")
    if not np.isfinite(tail) or tail < 0:
        raise ServoError(f"tail = {tail!r} s must be >= 0")
    if not friction_speed > 0:
        raise ServoError(f"friction_speed = {friction_speed!r} m/s must be positive")


def screw_ratio(cell) -> np.ndarray:
    """k_s = l eta / 2 pi, metres of axis travel per radian of motor: (N, 3) m."""
    return cell.lead * cell.reduction / (2 * np.pi)


def axis_table(cell, g: Gains) -> np.ndarray:
    """``ax`` (N, 3, NAX): inverse inertia, screw ratio, friction, encoder, gains, torque limit."""
    s = cell.servo
    ax = np.zeros((cell.n, 3, K.NAX))
    ax[..., K.A_MINV] = 1.0 / axis_inertia(cell, load=False)
    ax[..., K.A_KS] = screw_ratio(cell)
    ax[..., K.A_MU] = cell.friction
    ax[..., K.A_VISC] = s.viscous
    ax[:, 2, K.A_GRAV] = cell.masses[:, 2] * cell.gravity
    ax[..., K.A_ENC] = s.encoder_resolution
    ax[..., K.A_KP] = g.kp
    ax[..., K.A_KV] = g.kv
    ax[..., K.A_KI] = g.ki
    tmax = cell.limits.max_torque
    ax[..., K.A_TMAX] = np.where(np.isnan(tmax), np.inf, tmax)
    return ax


def positioner_table(cell) -> np.ndarray:
    """``pp`` (N, NPP): the masses each slide carries (normal loads), the cup's friction."""
    m = cell.masses
    c = cell.contact
    pp = np.zeros((cell.n, K.NPP))
    pp[:, K.P_M123] = m.sum(1)
    pp[:, K.P_M23] = m[:, 1] + m[:, 2]
    pp[:, K.P_M3] = m[:, 2]
    pp[:, K.P_MUCUP] = np.where(np.isfinite(c.static_friction), c.static_friction, 0.0)
    return pp


def cup_table(cell) -> np.ndarray:
    """``cup`` (N, NCUP): the cups' limits (unset: neutral values) and which are checked."""
    c = cell.contact
    cup = np.zeros((cell.n, K.NCUP))
    cup[:, K.C_HOLD] = np.where(np.isfinite(c.vacuum_hold), c.vacuum_hold, 0.0)
    cup[:, K.C_PRESS] = np.where(np.isfinite(c.min_press), c.min_press, 0.0)
    cup[:, K.C_SF] = np.where(np.isfinite(c.safety_factor), c.safety_factor, 1.0)
    cup[:, K.C_MUS] = np.where(np.isfinite(c.static_friction), c.static_friction, 0.0)
    cup[:, K.C_CHK_HOLD] = c.present & np.isfinite(c.vacuum_hold)
    cup[:, K.C_CHK_PRESS] = c.present & np.isfinite(c.min_press)
    cup[:, K.C_CHK_SLIP] = c.present & np.isfinite(c.static_friction)
    return cup


def plan_table(cell, run, run_nf) -> np.ndarray:
    """``plan`` (Tp, N, 3, NPL): joint position, speed, acceleration, torque without and
    friction part of the torque, end-effector centres in {F}, at each servo tick."""
    plan = np.zeros((len(run.t), cell.n, 3, K.NPL))
    plan[..., K.L_J] = run.joint
    plan[..., K.L_V] = run.velocity
    plan[..., K.L_A] = run.acceleration
    plan[..., K.L_TNF] = run_nf.torque
    plan[..., K.L_TFR] = run.torque - run_nf.torque
    plan[..., K.L_P] = kinematics.from_joint(cell, run.joint)
    return plan


def fault_tables(cell, faults, run, Ts: float, seed: int):
    """The faults as the kernel sees them: (``fax`` (N, 3, NFA), ``frel`` (N,) cup release
    times s, the e-stop time s); absent faults at time inf."""
    N = cell.n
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
            fax[i, k, K.F_LAG_T] = f.at
            fax[i, k, K.F_LAG_N] = max(1, int(round(_lag_delay(cell, f, run) / Ts)))
        elif f.kind == "release":
            frel[i] = f.at
        elif f.kind == "estop":
            estop_t = f.at
            fax[..., K.F_BRAKE_DT] = _brake_delays(N, f.value, seed)
    return fax, frel, estop_t


def _lag_delay(cell, f, run) -> float:
    """Delay of a lag fault, s: its time, or its length over the axis's peak planned speed."""
    if f.value_unit == "time":
        return f.value
    i, k = f.positioner, f.axis
    vpk = np.abs(run.velocity[:, i, k]).max()
    if not vpk > 0:
        raise ServoError(f"--fault {f.spec!r}: {f.target(cell.names)} does not move in this plan, so a lag length means nothing; give the lag as a time (lag=0.3s)")
    return f.value / vpk


def _brake_delays(N: int, spread: float, seed: int) -> np.ndarray:
    """(N, 3) delays of the brakes after an e-stop, s: evenly over ``spread`` in a seeded random order."""
    order = np.random.default_rng(seed).permutation(3 * N)
    dt = np.zeros(3 * N)
    dt[order] = spread * np.arange(3 * N) / max(1, 3 * N - 1)
    return dt.reshape(N, 3)


def scalar_table(cell, friction_speed: float) -> np.ndarray:
    """``sc`` (NSC,): wing mass, contact stiffness and damping, v_s, g0, servo period."""
    s = cell.servo
    sc = np.zeros(K.NSC)
    sc[K.S_MB] = cell.mass
    sc[K.S_K] = s.contact_stiffness
    sc[K.S_C] = s.contact_damping
    sc[K.S_VS] = friction_speed
    sc[K.S_G0] = cell.gravity
    sc[K.S_TS] = float(s.period)
    return sc


def initial_state(cell, run, run_nf, feedforward: bool):
    """(x0 (nv,), R0 (3, 3), integ0 (N, 3) N): the plan's first joints, the wing at rest
    on the springs, and without feed-forward drives already holding the load."""
    N = cell.n
    R0, Xc0 = initial_wing_pose(cell, run.joint[0], run.contact_force[0], cell.servo.contact_stiffness)
    x0 = np.zeros(3 * N + 6)
    x0[: 3 * N] = run.joint[0].ravel()
    x0[3 * N : 3 * N + 3] = Xc0
    integ0 = np.zeros((N, 3)) if feedforward else run_nf.torque[0] / screw_ratio(cell)  # a drive already holding the load
    return x0, R0, integ0
