"""The servo simulation run forward in slices: what a (virtual) controller steps in real time.

:class:`ServoStepper` holds the state of the servo loop of
:func:`wingalign.servo.kernel.simulate_kernel` between calls of
:func:`wingalign.servo.kernel.advance_kernel`, so the same plant, drives, faults and
supervisor run tick by tick: a caller advances it by as many servo periods as real time
allows, reads the last row, and may command a controlled stop (IEC 60204-1 category 1:
the path decelerates to standstill within ``servo.stop_time``, then the brakes hold)
between slices. Run to the end without a stop it gives the rows of
:func:`wingalign.servo.run.run_inputs` exactly.

Arrays are time-leading, (T, N, 3) = (servo tick, positioner, axis), SI units.
"""
from __future__ import annotations

import numpy as np

from wingalign.servo import kernel as K
from wingalign.servo.inputs import ServoInputs
from wingalign.servo.run import ServoRun, _shape_run
from wingalign.servo.supervisor import REASONS, STATES

__all__ = ["ServoStepper", "Row"]


class Row(dict):
    """One tick of the servo loop (a dict): t s, path_time s, state (str), act_pos (N, 3) m
    the encoders, cmd_pos (N, 3) m, following_error (N, 3) m, act_speed (N, 3) m/s (encoder
    difference), act_torque (N, 3) N m, contact_force (N, 3) N on the wing in {F},
    internal_force N, wing_com (3,) m, wing_rotation (3, 3)."""


class ServoStepper:
    """The servo loop of ``inputs`` (:func:`wingalign.servo.inputs.build_inputs`), stepped.

    v0: optional (3N + 6,) initial velocities (joint m/s, wing m/s, body rate rad/s; the
    one-shot kernel starts at rest). Rows are recorded for every tick of ``inputs.n_ticks``.
    """

    def __init__(self, inputs: ServoInputs, *, v0=None):
        self.inputs = inp = inputs
        N, T = inp.cell.n, inp.n_ticks
        self.n_ticks = T
        self.rec_axes = np.full((T, N, 3, K.AXIS_REC_SLOTS), np.nan)
        self.rec_force = np.full((T, N, 3), np.nan)
        self.rec_scalars = np.full((T, K.REC_SLOTS), np.nan)
        self.max_error = np.zeros((N, 3))
        self.cup_min = np.zeros((N, K.MARGIN_SLOTS))
        self.events = np.zeros(K.EV_SLOTS)
        K._reset_outputs(self.events, self.max_error, self.cup_min)
        nv = 3 * N + 6
        # the loop's state (see wingalign.servo.kernel.advance_kernel)
        self.x = inp.position0.astype(float).copy()
        self.v = np.zeros(nv) if v0 is None else np.asarray(v0, dtype=float).copy()
        self.R = inp.rotation0.astype(float).copy()
        self.integrator = inp.integrator0.astype(float).copy()
        self.locked = np.zeros((N, 3), dtype=np.int64)
        self.braked = np.zeros((N, 3), dtype=np.int64)
        self.cup_released = np.zeros(N, dtype=np.int64)
        self.tau = np.zeros((N, 3))
        self.z_accel_cmd = np.zeros(N)
        self.encoder_prev = np.zeros((N, 3))
        self.command_history = np.zeros((T, N, 3, K.HIST_SLOTS))
        self.step_state = np.empty(K.STEP_SLOTS)
        K.initial_step_state(self.step_state)
        self.stop_reason: str | None = None  # a commanded stop's reason (set by request_stop)
        self.stop_requested_at: float | None = None

    # --- time and state -------------------------------------------------------------
    @property
    def period(self) -> float:
        return self.inputs.period

    @property
    def tick(self) -> int:
        """Next tick to run (= rows recorded)."""
        return int(self.step_state[K.STEP_NEXT_TICK])

    @property
    def t(self) -> float:
        """Time of the last recorded row, s (-period before the first)."""
        return (self.tick - 1) * self.period

    @property
    def state(self) -> str:
        """Supervisor state: "run", "stopping" or "stopped"."""
        return STATES[int(self.step_state[K.STEP_STATE])]

    @property
    def program_end(self) -> float:
        """Plan time of the last set-point, s."""
        return (self.inputs.plan.shape[0] - 1) * self.period

    @property
    def completed(self) -> bool:
        """The last set-point has been commanded and the supervisor never tripped."""
        return self.tick > 0 and self.state == "run" and self.rec_scalars[self.tick - 1, K.REC_PATH_TIME] >= self.program_end - 1e-9 * self.period

    @property
    def diverged(self) -> bool:
        return self.events[K.EV_DIVERGED_AT] > 0

    @property
    def finished(self) -> bool:
        """Nothing more to run: completed, stopped, diverged or out of ticks."""
        return self.completed or self.state == "stopped" or self.diverged or self.tick >= self.n_ticks

    def reason(self) -> str | None:
        """Why the move stopped: the commanded stop's reason, or the supervisor's (REASONS)."""
        if self.stop_reason is not None:
            return self.stop_reason
        code = self.events[K.EV_REASON]
        return REASONS[int(code)] if np.isfinite(code) and int(code) != K.REASON_NONE else None

    def reason_target(self) -> str | None:
        """The axis ("P1.x") or positioner the supervisor's reason names, "cell", or None."""
        from wingalign.servo.supervisor import decode_events

        return None if self.stop_reason is not None else decode_events(self.inputs, self.events)["reason_target"]

    # --- stepping -------------------------------------------------------------------
    def advance(self, ticks: int) -> int:
        """Run up to ``ticks`` more servo periods (fewer at the end); returns the ticks run."""
        if self.finished or ticks <= 0:
            return 0
        n0 = self.tick
        n_end = min(self.n_ticks, n0 + int(ticks))
        # stop at the tick that completes the program (the controller then goes idle)
        last_plan = self.inputs.plan.shape[0] - 1
        if self.state == "run" and n0 <= last_plan < n_end:
            n_end = last_plan + 1
        inp = self.inputs
        K.advance_kernel(*inp.kernel_args()[:16], inp.substeps, n_end, True, self.rec_axes, self.rec_force, self.rec_scalars, self.max_error, self.cup_min,
                         self.events, self.x, self.v, self.R, self.integrator, self.locked, self.braked, self.cup_released, self.tau, self.z_accel_cmd,
                         self.encoder_prev, self.command_history, self.step_state)
        return self.tick - n0

    def run_to_end(self, slice_ticks: int = 100) -> None:
        """Advance in slices of ``slice_ticks`` until :attr:`finished`."""
        while not self.finished:
            self.advance(slice_ticks)

    def request_stop(self, reason: str = "stop_command") -> bool:
        """Command a controlled stop from the next tick (as a supervisor trip would).

        reason: recorded as :meth:`reason`. Returns False (and does nothing) if the
        supervisor is already stopping or stopped, or the move has completed.
        """
        if self.state != "run" or self.completed:
            return False
        self.step_state[K.STEP_STATE] = K.STATE_STOPPING
        self.step_state[K.STEP_DETECTED_AT] = self.tick * self.period
        self.stop_reason = reason
        self.stop_requested_at = self.tick * self.period
        return True

    # --- reading ------------------------------------------------------------------
    def row(self, n: int | None = None) -> Row:
        """Row n (default the last recorded) as a :class:`Row`."""
        n = self.tick - 1 if n is None else int(n)
        if not 0 <= n < self.tick:
            raise IndexError(f"row {n}: {self.tick} rows recorded")
        a = self.rec_axes[n]
        prev = self.rec_axes[max(n - 1, 0), ..., K.AXIS_REC_ENCODER]
        enc, err, trq = a[..., K.AXIS_REC_ENCODER], a[..., K.AXIS_REC_FOLLOWING_ERROR], a[..., K.AXIS_REC_TORQUE]
        sc = self.rec_scalars[n]
        return Row(
            t=n * self.period,
            path_time=float(sc[K.REC_PATH_TIME]),
            state=STATES[int(sc[K.REC_STATE])],
            act_pos=enc.copy(),
            cmd_pos=enc + err,
            following_error=err.copy(),
            act_speed=(enc - prev) / self.period,
            act_torque=trq.copy(),
            contact_force=self.rec_force[n].copy(),
            internal_force=float(sc[K.REC_INTERNAL_FORCE]),
            wing_com=sc[K.REC_WING_COM : K.REC_WING_COM + 3].copy(),
            wing_rotation=sc[K.REC_WING_ROTATION : K.REC_WING_ROTATION + 9].reshape(3, 3).copy(),
        )

    def run_view(self) -> ServoRun:
        """The rows so far as a :class:`~wingalign.servo.run.ServoRun` (events decoded as
        the supervisor's; a commanded stop shows as a detection without a reason)."""
        n = self.tick
        return _shape_run(self.inputs, self.rec_axes[:n], self.rec_force[:n], self.rec_scalars[:n], self.max_error, self.cup_min, self.events.copy())
