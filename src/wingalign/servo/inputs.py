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
from wingalign.core.actuators import screw_ratio  # k_s = l eta / 2 pi (one home)
from wingalign.servo import kernel as K
from wingalign.servo.axes import Gains, ServoError, axis_inertia, check_gains, resolve_gains
from wingalign.servo.faults import parse_faults
from wingalign.servo.supervisor import STANDSTILL_SPEED, VACUUM_SWITCH_DELAY, internal_force_limit, supervisor_settings

__all__ = ["ServoInputs", "FRICTION_SPEED", "build_inputs", "servo_plan", "initial_wing_pose"]

#: v_s of the friction regularisation tanh(v / v_s), m/s
FRICTION_SPEED = 1e-4


@dataclass
class ServoInputs:
    """Everything the kernel needs, SI; the arguments of
    :func:`wingalign.servo.kernel.simulate_kernel` in that order (:meth:`kernel_args`).

    N positioners, nv = 3N + 6; the slot layouts of the tables are the constants of
    :mod:`wingalign.servo.kernel`.

    * cell: the :class:`~wingalign.model.cell.Cell` simulated.
    * axis_params (N, 3, AXIS_SLOTS): per axis inverse mass, screw ratio, friction,
      encoder resolution, drive gains, torque limit.
    * positioner_params (N, POS_SLOTS): the masses each slide carries, the cup friction.
    * base_rotation (N, 3, 3): the rotation of each base {B_i} -> {F} (the kernel's G).
    * base_origin (N, 3): base origins in {F}, m.
    * attach_offset (N, 3): attachment points from the wing's centre of mass, r_i - c, in
      {M}, m (the kernel's rho).
    * cup_normal (N, 3): unit cup normals into the wing, {M}.
    * wing_inertia, wing_inertia_inv (3, 3): about the centre of mass in {M}, kg m^2.
    * gravity (3,): gravity in {F}, m/s^2.
    * scalars (SCALAR_SLOTS,): wing mass, contact stiffness and damping, friction speed,
      g0, servo period.
    * cup_limits (N, CUP_SLOTS): the cups' limits and which are checked.
    * null_space (3N, 3N - 6): orthonormal basis of null(W) (the kernel's B).
    * plan (Tp, N, 3, PLAN_SLOTS): the inverse dynamics at each servo tick.
    * axis_faults (N, 3, FAULT_SLOTS); release_at (N,): cup release times, s (inf: none).
    * supervisor (SUP_SLOTS,): the supervisor's limits and the run's switches.
    * position0 (nv,): initial [joints m, wing centre of mass Xc m in {F}, 0 0 0];
      rotation0 (3, 3): initial wing rotation {M} -> {F}; integrator0 (N, 3): the drives'
      velocity-loop integrators at t = 0, N.
    * substeps: ROS2 steps per servo period. n_ticks: rows of the output.
    * gains: :class:`Gains`. faults: the parsed faults. plan_run / plan_run_nofriction:
      the inverse-dynamics runs at the servo rate. wrench_matrix: W (6, 3N).
      options: the keyword options of :func:`build_inputs`.
    """

    cell: object
    axis_params: np.ndarray
    positioner_params: np.ndarray
    base_rotation: np.ndarray
    base_origin: np.ndarray
    attach_offset: np.ndarray
    cup_normal: np.ndarray
    wing_inertia: np.ndarray
    wing_inertia_inv: np.ndarray
    gravity: np.ndarray
    scalars: np.ndarray
    cup_limits: np.ndarray
    null_space: np.ndarray
    plan: np.ndarray
    axis_faults: np.ndarray
    release_at: np.ndarray
    supervisor: np.ndarray
    position0: np.ndarray
    rotation0: np.ndarray
    integrator0: np.ndarray
    substeps: int
    n_ticks: int
    gains: Gains
    faults: tuple = ()
    plan_run: object = None
    plan_run_nofriction: object = None
    wrench_matrix: np.ndarray | None = None
    options: dict = field(default_factory=dict)

    @property
    def period(self) -> float:
        """The servo period Ts, s."""
        return float(self.scalars[K.SCALAR_PERIOD])

    def kernel_args(self) -> tuple:
        """The kernel's input arrays, in the order of :func:`~wingalign.servo.kernel.simulate_kernel`."""
        return tuple(getattr(self, name) for name in KERNEL_INPUTS)


#: the fields of :class:`ServoInputs` that are the kernel's first arguments, in order
KERNEL_INPUTS = (
    "axis_params",
    "positioner_params",
    "base_rotation",
    "base_origin",
    "attach_offset",
    "cup_normal",
    "wing_inertia",
    "wing_inertia_inv",
    "gravity",
    "scalars",
    "cup_limits",
    "null_space",
    "plan",
    "axis_faults",
    "release_at",
    "supervisor",
    "position0",
    "rotation0",
    "integrator0",
)


def servo_plan(cell, Ts: float):
    """Inverse-dynamics runs (with and without Coulomb friction) at the servo rate."""
    from wingalign.core.simulate import simulate

    ticks = cell.move.duration / Ts
    if abs(ticks - round(ticks)) > 1e-6 * max(1.0, ticks):
        raise ServoError(f"servo.period = {Ts:g} s does not divide move.duration = {cell.move.duration:g} s into whole servo periods")
    rate = 1.0 / Ts
    # the compiled kernel: the servo loads numba anyway (its one-time start, ~0.35 s of CPU,
    # is most of a first call), after which the inverse kernel loads from the cache in ~0.03 s
    # where the numpy pipeline takes ~0.17 s for both runs (docs/performance.md)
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
    axis_params = axis_table(cell, g)
    axis_faults, release_at, estop_t = fault_tables(cell, faults, run, Ts, seed)
    supervisor_params = supervisor_settings(s, supervisor=supervisor, vacuum_delay=vacuum_delay, standstill_speed=standstill_speed, feedforward=ff, estop_at=estop_t,
                                            max_internal_force=internal_force_limit(cell))
    position0, rotation0, integrator0 = initial_state(cell, run, run_nf, ff)
    W = dynamics.wrench_matrix(cell)
    return ServoInputs(
        cell=cell,
        axis_params=axis_params,
        positioner_params=positioner_table(cell),
        base_rotation=np.ascontiguousarray(kinematics.rz(cell.base_yaw)),
        base_origin=np.ascontiguousarray(cell.base_origin, dtype=float),
        attach_offset=np.ascontiguousarray(cell.attach - cell.com),
        cup_normal=np.ascontiguousarray(cell.contact.normal, dtype=float),
        wing_inertia=np.ascontiguousarray(cell.inertia, dtype=float),
        wing_inertia_inv=np.linalg.inv(cell.inertia),
        gravity=dynamics.gravity_vector(cell),
        scalars=scalar_table(cell, friction_speed),
        cup_limits=cup_table(cell),
        null_space=np.ascontiguousarray(distribution.null_space(W)),
        plan=plan_table(cell, run, run_nf),
        axis_faults=axis_faults,
        release_at=release_at,
        supervisor=supervisor_params,
        position0=position0,
        rotation0=np.ascontiguousarray(rotation0),
        integrator0=integrator0,
        substeps=int(substeps),
        n_ticks=n_ticks,
        gains=g,
        faults=faults,
        plan_run=run,
        plan_run_nofriction=run_nf,
        wrench_matrix=W,
        options=dict(feedforward=ff, substeps=int(substeps), tail=tail, seed=seed, friction_speed=friction_speed, vacuum_delay=vacuum_delay, standstill_speed=standstill_speed, supervisor=supervisor),
    )


def _check_options(substeps, tail, friction_speed) -> None:
    if int(substeps) != substeps or substeps < 1:
        raise ServoError(f"substeps = {substeps!r} must be a positive integer")
    if not np.isfinite(tail) or tail < 0:
        raise ServoError(f"tail = {tail!r} s must be >= 0")
    if not friction_speed > 0:
        raise ServoError(f"friction_speed = {friction_speed!r} m/s must be positive")


def axis_table(cell, g: Gains) -> np.ndarray:
    """``axis_params`` (N, 3, AXIS_SLOTS): inverse mass, screw ratio, friction, weight, encoder
    resolution, drive gains, torque limit (inf where the cell gives none)."""
    s = cell.servo
    params = np.zeros((cell.n, 3, K.AXIS_SLOTS))
    params[..., K.AXIS_INV_MASS] = 1.0 / axis_inertia(cell, load=False)
    params[..., K.AXIS_SCREW] = screw_ratio(cell)
    params[..., K.AXIS_FRICTION] = cell.friction
    params[..., K.AXIS_VISCOUS] = s.viscous
    params[:, 2, K.AXIS_WEIGHT] = cell.masses[:, 2] * cell.gravity
    params[..., K.AXIS_ENCODER] = s.encoder_resolution
    params[..., K.AXIS_KP] = g.kp
    params[..., K.AXIS_KV] = g.kv
    params[..., K.AXIS_KI] = g.ki
    tmax = cell.limits.max_torque
    params[..., K.AXIS_MAX_TORQUE] = np.where(np.isnan(tmax), np.inf, tmax)
    return params


def positioner_table(cell) -> np.ndarray:
    """``positioner_params`` (N, POS_SLOTS): the masses each slide carries (normal loads), the cup's friction."""
    m = cell.masses
    c = cell.contact
    params = np.zeros((cell.n, K.POS_SLOTS))
    params[:, K.POS_MASS_ON_X] = m.sum(1)
    params[:, K.POS_MASS_ON_Y] = m[:, 1] + m[:, 2]
    params[:, K.POS_MASS_ON_Z] = m[:, 2]
    params[:, K.POS_CUP_FRICTION] = np.where(np.isfinite(c.static_friction), c.static_friction, 0.0)
    return params


def cup_table(cell) -> np.ndarray:
    """``cup_limits`` (N, CUP_SLOTS): the cups' limits (unset: neutral values) and which are checked."""
    c = cell.contact
    limits = np.zeros((cell.n, K.CUP_SLOTS))
    limits[:, K.CUP_HOLD] = np.where(np.isfinite(c.vacuum_hold), c.vacuum_hold, 0.0)
    limits[:, K.CUP_MIN_PRESS] = np.where(np.isfinite(c.min_press), c.min_press, 0.0)
    limits[:, K.CUP_SAFETY_FACTOR] = np.where(np.isfinite(c.safety_factor), c.safety_factor, 1.0)
    limits[:, K.CUP_STATIC_FRICTION] = np.where(np.isfinite(c.static_friction), c.static_friction, 0.0)
    limits[:, K.CUP_CHECK_HOLD] = c.present & np.isfinite(c.vacuum_hold)
    limits[:, K.CUP_CHECK_PRESS] = c.present & np.isfinite(c.min_press)
    limits[:, K.CUP_CHECK_SLIP] = c.present & np.isfinite(c.static_friction)
    return limits


def plan_table(cell, run, run_nf) -> np.ndarray:
    """``plan`` (Tp, N, 3, PLAN_SLOTS): joint position, speed, acceleration, torque without and
    friction part of the torque, end-effector centres in {F}, at each servo tick."""
    plan = np.zeros((len(run.t), cell.n, 3, K.PLAN_SLOTS))
    plan[..., K.PLAN_JOINT] = run.joint
    plan[..., K.PLAN_SPEED] = run.velocity
    plan[..., K.PLAN_ACCELERATION] = run.acceleration
    plan[..., K.PLAN_TORQUE_NO_FRICTION] = run_nf.torque
    plan[..., K.PLAN_TORQUE_FRICTION] = run.torque - run_nf.torque
    plan[..., K.PLAN_EFFECTOR] = kinematics.from_joint(cell, run.joint)
    return plan


def fault_tables(cell, faults, run, Ts: float, seed: int):
    """The faults as the kernel sees them: (``axis_faults`` (N, 3, FAULT_SLOTS), ``release_at`` (N,) cup release
    times s, the e-stop time s); absent faults at time inf."""
    N = cell.n
    axis_faults = np.zeros((N, 3, K.FAULT_SLOTS))
    axis_faults[..., K.FAULT_STALL_AT] = np.inf
    axis_faults[..., K.FAULT_OFFSET_AT] = np.inf
    axis_faults[..., K.FAULT_LAG_AT] = np.inf
    release_at = np.full(N, np.inf)
    estop_at = np.inf
    for f in faults:
        i, k = f.positioner, f.axis
        if f.kind == "stall":
            axis_faults[i, k, K.FAULT_STALL_AT] = f.at
        elif f.kind == "offset":
            axis_faults[i, k, K.FAULT_OFFSET_AT] = f.at
            axis_faults[i, k, K.FAULT_OFFSET] = f.value
        elif f.kind == "lag":
            axis_faults[i, k, K.FAULT_LAG_AT] = f.at
            axis_faults[i, k, K.FAULT_LAG_TICKS] = max(1, int(round(_lag_delay(cell, f, run) / Ts)))
        elif f.kind == "release":
            release_at[i] = f.at
        elif f.kind == "estop":
            estop_at = f.at
            axis_faults[..., K.FAULT_BRAKE_DELAY] = _brake_delays(N, f.value, seed)
    return axis_faults, release_at, estop_at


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
    """``scalars`` (SCALAR_SLOTS,): wing mass, contact stiffness and damping, v_s, g0, servo period."""
    s = cell.servo
    scalars = np.zeros(K.SCALAR_SLOTS)
    scalars[K.SCALAR_WING_MASS] = cell.mass
    scalars[K.SCALAR_CONTACT_STIFFNESS] = s.contact_stiffness
    scalars[K.SCALAR_CONTACT_DAMPING] = s.contact_damping
    scalars[K.SCALAR_FRICTION_SPEED] = friction_speed
    scalars[K.SCALAR_GRAVITY] = cell.gravity
    scalars[K.SCALAR_PERIOD] = float(s.period)
    return scalars


def initial_state(cell, run, run_nf, feedforward: bool):
    """(position0 (nv,), rotation0 (3, 3), integrator0 (N, 3) N): the plan's first joints, the wing at rest
    on the springs, and without feed-forward drives already holding the load."""
    N = cell.n
    rotation0, com0 = initial_wing_pose(cell, run.joint[0], run.contact_force[0], cell.servo.contact_stiffness)
    position0 = np.zeros(3 * N + 6)
    position0[: 3 * N] = run.joint[0].ravel()
    position0[3 * N : 3 * N + 3] = com0
    integrator0 = np.zeros((N, 3)) if feedforward else run_nf.torque[0] / screw_ratio(cell)  # a drive already holding the load
    return position0, rotation0, integrator0
