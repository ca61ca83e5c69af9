"""Run driver of the servo simulation and its result, :class:`ServoRun`.

:func:`simulate_servo` builds the kernel's inputs (:mod:`wingalign.servo.inputs`), runs
the compiled kernel (:func:`run_inputs`) and shapes its records into a :class:`ServoRun`,
whose :meth:`ServoRun.summary` is the content of servo.json. :func:`step_response` runs
one axis alone.

Arrays are time-leading, (T, N, 3) = (servo tick, positioner, axis), SI units.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from wingalign.core import compiled
from wingalign.servo import kernel as K
from wingalign.servo.axes import Gains, ServoError, axis_inertia, resolve_gains
from wingalign.servo.inputs import ServoInputs, build_inputs
from wingalign.servo.supervisor import STATES, cup_report, decode_events, internal_force_limit

__all__ = ["ServoRun", "ServoDiverged", "run_inputs", "kernel_outputs", "simulate_servo", "step_response", "warm_up"]


class ServoDiverged(RuntimeError):
    """The servo simulation's state became non-finite at ``t`` s: there is no result to judge
    (a RuntimeError, as before; the CLI turns it into a refusal, never a pass)."""

    def __init__(self, message: str, t: float):
        super().__init__(message)
        self.t = t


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
        T = self.t.shape[0]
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
        return {**_summary_settings(self), **_summary_peaks(self), **_summary_stop(self), "cup_limit_broken": bool(self.cup["broken"]), "cup_check": self.cup}


def _axis_name(names, i, k) -> str:
    return f"{names[i]}.{'xyz'[k]}"


def _summary_settings(run: ServoRun) -> dict:
    """servo.json: the run's settings, gains, faults and limits."""
    cell, inp = run.cell, run.inputs
    names = cell.names
    mt = cell.limits.max_torque
    return {
        "cell": cell.name,
        "duration_s": float(run.t[-1]),
        "period_s": inp.period,
        "rows": int(len(run.t)),
        "integrator": f"ROS2 Rosenbrock-W (L-stable, order 2), {inp.substeps} steps per servo period, stiff contact/friction part linearly implicit, rotation on SO(3) by the exponential map",
        "feedforward": bool(inp.options["feedforward"]),
        "supervisor": bool(inp.options["supervisor"]),
        "bandwidth_Hz": cell.servo.bandwidth,
        "contact_stiffness_N_m": cell.servo.contact_stiffness,
        "contact_damping_N_s_m": cell.servo.contact_damping,
        "friction_speed_m_s": inp.options["friction_speed"],
        "torque_saturation": ("none: the cell gives no max_torque" if np.isnan(mt).all() else "at limits.max_torque" + (" (axes without a limit: none)" if np.isnan(mt).any() else "")),
        "saturated_samples": int(run.stats.get("saturated", 0)),
        "gains": _gains_table(cell, inp.gains),
        "faults": [{"spec": f.spec, "kind": f.kind, "target": f.target(names), "at_s": f.at, "value": f.value, "value_unit": f.value_unit} for f in inp.faults],
        "limits": {"max_following_error_m": cell.servo.max_following_error, "max_internal_force_N": float(inp.supervisor[K.SUP_MAX_INTERNAL_FORCE]) if inp.options["supervisor"] else internal_force_limit(cell), "stop_time_s": cell.servo.stop_time, "vacuum_switch_delay_s": inp.options["vacuum_delay"], "standstill_speed_m_s": inp.options["standstill_speed"]},
    }


def _gains_table(cell, g: Gains) -> dict:
    """servo.json "gains": per axis the gains, the axis's own inertia and its torque limit."""
    mt = cell.limits.max_torque
    Mx = axis_inertia(cell, load=False)
    return {
        _axis_name(cell.names, i, k): {"kp_1_s": g.kp[i, k], "kv_N_s_m": g.kv[i, k], "ki_N_m": g.ki[i, k], "axis_inertia_kg": Mx[i, k], "max_torque_Nm": (None if np.isnan(mt[i, k]) else mt[i, k])}
        for i in range(cell.n)
        for k in range(3)
    }


def _summary_peaks(run: ServoRun) -> dict:
    """servo.json: the peaks of following error, internal force, pose error, force deviation, torque."""
    cell = run.cell
    names = cell.names
    ferr = np.abs(run.following_error)
    kt, ki, kk = np.unravel_index(np.nanargmax(ferr), ferr.shape) if np.isfinite(ferr).any() else (0, 0, 0)
    it = int(np.nanargmax(run.internal_force)) if np.isfinite(run.internal_force).any() else 0
    fdev = np.linalg.norm(run.contact_force - run.plan_contact_force(), axis=-1)
    return {
        "max_following_error": float(ferr[kt, ki, kk]),
        "max_following_error_axis": _axis_name(names, ki, kk),
        "max_following_error_time": float(run.t[kt]),
        "max_following_error_per_axis": {_axis_name(names, i, k): float(np.nanmax(ferr[:, i, k])) for i in range(cell.n) for k in range(3)},
        "max_internal_force": float(run.internal_force[it]),
        "max_internal_force_time": float(run.t[it]),
        "max_pose_error": float(np.nanmax(run.pose_error)),
        "max_contact_force_deviation_N": float(np.nanmax(fdev)),
        "max_contact_force_deviation_note": "largest |f - f_inverse_dynamics| over the run, the plan's forces taken at the command's path time",
        "max_torque": {_axis_name(names, i, k): float(np.nanmax(np.abs(run.torque[:, i, k]))) for i in range(cell.n) for k in range(3)},
    }


def _summary_stop(run: ServoRun) -> dict:
    """servo.json: the fault, its detection and the stop."""
    ev = run.events
    return {
        "fault_at": ev["fault_at"],
        "detected_at": ev["detected_at"],
        "stopped_at": ev["stopped_at"],
        "detection_reason": ev["reason"],
        "detection_target": ev["reason_target"],
        "detection_delay_s": (None if ev["detected_at"] is None or ev["fault_at"] is None else ev["detected_at"] - ev["fault_at"]),
        "stop_duration_s": (None if ev["stopped_at"] is None or ev["detected_at"] is None else ev["stopped_at"] - ev["detected_at"]),
        "stopped_by": ev["stopped_by"],
        "stop_note": "stopped_at: all axes slower than standstill_speed after the stop ramp ('standstill'), or stop_time after the ramp at the latest ('timeout', the drives still creeping against each other); then the brakes hold and the drives are off",
        "final_state": STATES[int(run.state[-1])],
        "diverged_at": ev.get("diverged_at"),
    }


def run_inputs(inp: ServoInputs, *, record: bool = True) -> ServoRun:
    """Run the kernel on prepared inputs and shape a :class:`ServoRun`."""
    outputs = kernel_outputs(inp, record=record)
    # its ahead-of-time build where there is one: no numba to start (wingalign.core.compiled)
    compiled.call(K.simulate_kernel, *inp.kernel_args(), inp.substeps, inp.n_ticks, record, *outputs)
    return _shape_run(inp, *outputs)


def kernel_outputs(inp: ServoInputs, *, record: bool = True) -> tuple:
    """The output arrays of :func:`~wingalign.servo.kernel.simulate_kernel` for ``inp``, in its
    order: rec_axes (T, N, 3, AXIS_REC_SLOTS), rec_force (T, N, 3), rec_scalars (T, REC_SLOTS)
    (NaN until written; one row when not ``record``), max_error (N, 3), cup_min
    (N, MARGIN_SLOTS), events (EV_SLOTS)."""
    N = inp.cell.n
    rows = inp.n_ticks if record else 1
    return (np.full((rows, N, 3, K.AXIS_REC_SLOTS), np.nan), np.full((rows, N, 3), np.nan), np.full((rows, K.REC_SLOTS), np.nan),
            np.zeros((N, 3)), np.zeros((N, K.MARGIN_SLOTS)), np.zeros(K.EV_SLOTS))


def warm_up() -> dict:
    """Make the servo loop ready in both forms: its ahead-of-time build (what a run uses, built
    when missing) and numba's JIT of it (Monte Carlo's threads and the station's stepper; the
    JIT releases the GIL, the build does not). Returns the seconds of each, and whether a
    build is there (``ahead``: False where it could not be made, see core.compiled)."""
    import time

    from wingalign.model.cell import load_cell

    inp = build_inputs(load_cell(None).with_move(duration=0.2), [])
    t0 = time.perf_counter()
    run_inputs(inp)
    t1 = time.perf_counter()
    K.simulate_kernel(*inp.kernel_args(), inp.substeps, inp.n_ticks, True, *kernel_outputs(inp))  # the JIT
    return {"ahead_s": t1 - t0, "jit_s": time.perf_counter() - t1, "ahead": compiled.built(K.simulate_kernel)}


def _shape_run(inp, rec_axes, rec_force, rec_scalars, max_error, cup_min, events) -> ServoRun:
    """The kernel's records as a :class:`ServoRun`; RuntimeError if the run diverged."""
    cell = inp.cell
    T = rec_axes.shape[0]
    t = np.arange(T) * inp.period
    R = rec_scalars[:, K.REC_WING_ROTATION : K.REC_WING_ROTATION + 9].reshape(T, 3, 3)
    FM = np.einsum("tji,tnj->tni", R, rec_force)
    decoded = decode_events(inp, events)
    if decoded["diverged_at"] is not None:
        raise ServoDiverged(f"servo simulation diverged at t = {decoded['diverged_at']:g} s (non-finite state); reduce the servo period or gains, "
                            "or add substeps", decoded["diverged_at"])
    cup = cup_report(cell, t, FM, inp.release_at)
    return ServoRun(
        cell=cell,
        t=t,
        joint_measured=rec_axes[..., K.AXIS_REC_ENCODER],
        following_error=rec_axes[..., K.AXIS_REC_FOLLOWING_ERROR],
        torque=rec_axes[..., K.AXIS_REC_TORQUE],
        contact_force=rec_force,
        contact_force_wing=FM,
        internal_force=rec_scalars[:, K.REC_INTERNAL_FORCE],
        pose_error=rec_scalars[:, K.REC_POSE_ERROR],
        state=rec_scalars[:, K.REC_STATE].astype(int),
        wing_com=rec_scalars[:, K.REC_WING_COM : K.REC_WING_COM + 3],
        wing_rotation=R,
        path_time=rec_scalars[:, K.REC_PATH_TIME],
        events=decoded,
        cup=cup,
        inputs=inp,
        stats={"saturated": int(events[K.EV_SATURATED]), "maxerr": max_error, "cupmin": cup_min, "max_internal": float(events[K.EV_MAX_INTERNAL_FORCE])},
    )


def simulate_servo(cell, faults=(), **options) -> ServoRun:
    """Simulate the cell's move through its servo drives, with optional faults.

    faults: specs such as ``"P2.z:stall@5s"`` (see :mod:`wingalign.servo.faults`) or
    :class:`Fault` objects. options: those of :func:`build_inputs` (gains, feedforward,
    substeps, tail, seed, friction_speed, vacuum_delay, standstill_speed, supervisor, plan).
    Returns a :class:`ServoRun` with one row per servo period.
    """
    return run_inputs(build_inputs(cell, faults, **options))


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
    _hold_still_then_step(inp, cell, i, k, step, feedforward)
    run = run_inputs(inp)
    return run.t, run.joint_measured[:, i, k] - run.joint_measured[0, i, k], run


def _hold_still_then_step(inp: ServoInputs, cell, i: int, k: int, step: float, feedforward: bool) -> None:
    """Rewrite the plan of ``inp`` in place: every axis at rest (z holding its rod's
    weight), axis (i, k) commanded ``step`` m from the second tick."""
    plan = inp.plan
    screw = inp.axis_params[..., K.AXIS_SCREW]
    plan[..., K.PLAN_SPEED] = 0.0
    plan[..., K.PLAN_ACCELERATION] = 0.0
    plan[..., K.PLAN_TORQUE_FRICTION] = 0.0
    plan[..., K.PLAN_TORQUE_NO_FRICTION] = 0.0
    plan[:, :, 2, K.PLAN_TORQUE_NO_FRICTION] = (cell.masses[:, 2] * cell.gravity * screw[:, 2])[None]  # the rod's own weight
    plan[1:, i, k, K.PLAN_JOINT] += step
    inp.integrator0[:] = 0.0 if feedforward else plan[0, ..., K.PLAN_TORQUE_NO_FRICTION] / screw
