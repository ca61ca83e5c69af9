"""The virtual controller's logic: a loaded program, its states, the servo, the watchdog.

:class:`Controller` is what the OPC UA server (:mod:`wingalign.execute.opcua_server`)
serves and what :class:`~wingalign.execute.link.SimLink` drives in process: a positioners'
CNC over a :class:`~wingalign.virtual.cell.VirtualCell`. States (the ``State`` variable):

* ``idle``: no move; a program may be loaded and started.
* ``running``: the program is being interpolated (simulated time runs ``speed`` times
  real time; ``speed = inf``: as fast as the computer allows).
* ``stopping``: a controlled stop along the path (IEC 60204-1 category 1: decelerate
  within ``servo.stop_time``, then the brakes hold and the drives are off).
* ``stopped``: after a commanded stop (the ``Stop`` method, or the watchdog).
* ``fault``: after the servo supervisor tripped (following error, internal force, cup
  vacuum lost, e-stop, simulation diverged).

``reset`` takes ``stopped``/``fault`` back to ``idle`` (the program is unloaded).
A completed move goes back to ``idle`` with :attr:`Controller.completed` set.

The watchdog: while running, if no heartbeat came for longer than ``watchdog`` seconds
of wall time, the controller stops the axes itself (reason "watchdog"). The heartbeat
belongs to whoever started the move: :meth:`Controller.start` takes an ``owner`` (the
OPC UA server passes the token the starting session chose), and only that owner's
heartbeats count; :meth:`Controller.stop` is anyone's. The clock is injected (``clock``,
default :func:`time.monotonic`) so tests can drive it.

Software limits, as a real CNC has: :meth:`Controller.load` refuses a program that
leaves an axis's stroke or exceeds its speed limit (the cell's ``stroke`` and
``max_speed``, where it sets them), naming the axis, the sample and the value.
"""
from __future__ import annotations

import math
import time

import numpy as np

from wingalign.execute.program import MAX_START_OFFSET, ProgramError, SetpointProgram, axis_names

__all__ = ["Controller", "STATES", "MAX_SAMPLES", "FEEDBACK_PERIOD", "WATCHDOG", "software_limits"]

STATES = ("idle", "running", "stopping", "stopped", "fault")
#: longest program the controller accepts, samples per axis (200 s at 1 kHz)
MAX_SAMPLES = 200_001
#: controller time between feedback samples, s
FEEDBACK_PERIOD = 0.01
#: default heartbeat watchdog, s of wall time
WATCHDOG = 0.5


def software_limits(program: SetpointProgram, limits) -> None:
    """Refuse (ProgramError) a program whose position set-points leave an axis's stroke or
    whose speed set-points exceed its max_speed (``limits``: the cell's
    :class:`~wingalign.model.hardware.Limits`; NaN ends are not set, not checked). The
    message names the axis, the first sample and time beyond, the value and the limit."""
    lo = limits.stroke[..., 0].ravel()
    hi = limits.stroke[..., 1].ravel()
    vmax = limits.max_speed.ravel()
    pos, vel = program.position, np.abs(program.velocity)
    with np.errstate(invalid="ignore"):
        checks = (("below the stroke's lower end", pos < lo[None, :] - 1e-9, pos, lo, "mm", 1e3),
                  ("above the stroke's upper end", pos > hi[None, :] + 1e-9, pos, hi, "mm", 1e3),
                  ("faster than the axis's max_speed", vel > vmax[None, :] * (1 + 1e-9), vel, vmax, "mm/s", 1e3))
    for what, bad, val, lim, unit, scale in checks:
        if bad.any():
            k, j = divmod(int(np.flatnonzero(bad)[0]), bad.shape[1])
            n = int(bad[:, j].sum())
            raise ProgramError(f"software limit: {program.axes[j]} at sample {k} (t = {program.t[k]:.4g} s) is {what}: "
                               f"{val[k, j] * scale:.6g} {unit} against {lim[j] * scale:.6g} {unit} ({n} samples beyond); "
                               "the controller refuses the program")


class Controller:
    """A virtual CNC over ``vcell`` (:class:`~wingalign.virtual.cell.VirtualCell`).

    speed: simulated seconds per wall second (inf: unthrottled). watchdog: s of wall time
    without heartbeat that stops a running move (finite: there is always one). feedback_period: s of
    controller time between feedback samples (a whole number of servo periods).
    max_samples: longest program accepted. max_start_offset: m, largest distance of a
    program's first set-point from the encoders (the controller refuses a program that
    would jump).
    """

    def __init__(self, vcell, *, speed: float = 1.0, watchdog: float = WATCHDOG, feedback_period: float = FEEDBACK_PERIOD,
                 max_samples: int = MAX_SAMPLES, max_start_offset: float = MAX_START_OFFSET, clock=time.monotonic):
        if not speed > 0:
            raise ValueError(f"speed = {speed!r} must be > 0 (inf: as fast as possible)")
        if not 0 < watchdog < math.inf:  # an infinite watchdog would be none: never (the CLI bounds it, model.bounds)
            raise ValueError(f"watchdog = {watchdog!r} s must be finite and > 0")
        self.vcell = vcell
        self.speed = float(speed)
        self.watchdog = float(watchdog)
        self.period = float(vcell.cell.servo.period)
        self.fb_ticks = max(1, int(round(feedback_period / self.period)))
        self.max_samples = int(max_samples)
        self.max_start_offset = float(max_start_offset)
        self.clock = clock
        self.axes = axis_names(vcell.cell.names)
        self.state = "idle"
        self.stop_reason: str | None = None
        self.stopped_at: float | None = None
        self.completed = False
        self.program: SetpointProgram | None = None
        self._prepared = None
        self.stepper = None
        self.samples: list[dict] = []
        self.events: list[dict] = []
        self.last_heartbeat = -math.inf
        self.heartbeat_count = 0
        self.owner: str | None = None
        self._wall0 = 0.0
        self._set_state("idle")

    def warm_up(self) -> float:
        """Load the compiled servo kernel (numba's cache) on a throwaway two-tick move, so
        that the first real start does not stall the controller. Returns seconds spent."""
        from wingalign.servo.inputs import build_inputs
        from wingalign.servo.stepper import ServoStepper

        t0 = time.perf_counter()
        c = self.vcell.true_cell
        st = ServoStepper(build_inputs(c.with_move(target=c.move.start, duration=2 * self.period)))
        st.advance(2)
        st.row()
        return time.perf_counter() - t0

    # ------------------------------------------------------------------ states
    def _set_state(self, state: str, reason: str | None = None) -> None:
        t = self.stepper.t if self.stepper is not None else None
        if self.events and self.events[-1]["state"] == state:
            return
        self.state = state
        self.events.append({"state": state, "t": t, "reason": reason, "wall": time.time()})

    @property
    def t(self) -> float:
        """Controller time of the move, s (0 before a move)."""
        return max(0.0, self.stepper.t) if self.stepper is not None else 0.0

    # ------------------------------------------------------------------ methods
    def load(self, program: SetpointProgram) -> int:
        """Accept a program (state idle): axes, period, length, first set-point near the
        encoders. Returns its number of samples; ProgramError otherwise."""
        if self.state != "idle":
            raise ProgramError(f"cannot load a program in state {self.state} (reset first)")
        program.check_axes(self.axes)
        if abs(program.period - self.period) > 1e-12 * self.period:
            raise ProgramError(f"the program's period is {program.period:g} s; this controller interpolates at {self.period:g} s")
        if program.n_samples > self.max_samples:
            raise ProgramError(f"the program has {program.n_samples} samples per axis; this controller accepts at most {self.max_samples} "
                               f"({(self.max_samples - 1) * self.period:g} s at {1 / self.period:g} Hz)")
        software_limits(program, self.vcell.cell.limits)
        d = program.start_offset(self.vcell.encoders().ravel())
        j = int(np.argmax(np.abs(d)))
        if abs(d[j]) > self.max_start_offset:
            raise ProgramError(f"the program's first set-point is {d[j] * 1e3:+.3f} mm from the actual position of {self.axes[j]} "
                               f"(the controller accepts {self.max_start_offset * 1e3:g} mm)")
        self._prepared = self.vcell.prepare_move(program)  # the heavy part, so that start is immediate
        self.program = program
        self.completed = False
        return program.n_samples

    def start(self, owner: str | None = None) -> None:
        """Start the loaded program (state idle). owner: whose heartbeats keep the move
        alive (None: any caller's, the in-process link)."""
        if self.state != "idle" or self.program is None:
            raise ProgramError("no program loaded" if self.program is None else f"cannot start in state {self.state}")
        self.stepper = self.vcell.start_move(self.program, prepared=self._prepared)
        self._prepared = None
        self.samples = []
        self.stop_reason = None
        self.stopped_at = None
        self.completed = False
        now = self.clock()
        self._wall0 = now
        self.last_heartbeat = now
        self.owner = owner
        self._set_state("running")

    def stop(self, reason: str = "stop_command") -> bool:
        """Controlled stop along the path (category 1). False if not running."""
        if self.state != "running" or self.stepper is None:
            return False
        if self.stepper.request_stop(reason):
            self.stop_reason = reason
            self._set_state("stopping", reason)
            return True
        return False

    def reset(self) -> None:
        """stopped/fault -> idle (program unloaded); idle stays idle. Not while moving."""
        if self.state in ("running", "stopping"):
            raise ProgramError(f"cannot reset in state {self.state} (stop first)")
        self.program = None
        self._prepared = None
        self.stop_reason = None
        self._set_state("idle")

    def heartbeat(self, owner: str | None = None) -> bool:
        """A heartbeat of ``owner``: it renews the watchdog only if ``owner`` started the
        move (or the move has no owner). Returns whether it counted."""
        if self.owner is not None and owner != self.owner:
            return False
        self.last_heartbeat = self.clock()
        self.heartbeat_count += 1
        return True

    # ------------------------------------------------------------------ time
    def step(self, max_ticks: int | None = None) -> int:
        """Run the servo up to the present (wall time x speed), at most ``max_ticks``
        servo periods; check the watchdog; sample the feedback. Returns ticks run."""
        st = self.stepper
        if self.state not in ("running", "stopping") or st is None:
            return 0
        now = self.clock()
        limit = None if max_ticks is None else st.tick + int(max_ticks)
        ran = 0
        deadline = self.last_heartbeat + self.watchdog
        if self.state == "running" and now > deadline:
            # the heartbeat stopped: run up to the moment it was due, then stop from there
            if math.isfinite(self.speed):
                ran += self._run_to(self._tick_at(deadline), limit)
            self.stop("watchdog")
        target = st.n_ticks if math.isinf(self.speed) else self._tick_at(now)
        ran += self._run_to(target, limit)
        self._follow_stepper()
        return ran

    def _tick_at(self, wall: float) -> int:
        """The servo tick the simulation should have reached at wall time ``wall``."""
        return int((wall - self._wall0) * self.speed / self.period) + 1

    def _run_to(self, target: int, limit: int | None) -> int:
        """Advance the stepper to tick ``target`` (at most ``limit``) in one call, then take
        the feedback samples (every ``fb_ticks``) from the rows it recorded."""
        st = self.stepper
        if limit is not None:
            target = min(target, limit)
        if st.tick >= target or st.finished:
            return 0
        n0 = st.tick
        ran = st.advance(target - n0)
        self._sample_rows(n0, st.tick)
        return ran

    def _sample_rows(self, n0: int, n1: int) -> None:
        """Samples of rows n0 .. n1 - 1 at multiples of fb_ticks, and the last row of a
        finished move; none after the row where the axes came to standstill."""
        st = self.stepper
        first = -(-n0 // self.fb_ticks) * self.fb_ticks
        ticks = list(range(first, n1, self.fb_ticks))
        if st.finished and (not ticks or ticks[-1] != n1 - 1):
            ticks.append(n1 - 1)
        for n in ticks:
            r = st.row(n)
            self._sample(r)
            if r["state"] == "stopped":
                break

    #: the servo's row state as the controller's (stopped/fault is set when the move ends)
    _ROW_STATE = {"run": "running", "stopping": "stopping", "stopped": "stopping"}

    def _sample(self, r) -> None:
        if self.samples and self.samples[-1]["t"] >= r["t"]:
            return
        self.samples.append({
            "t": r["t"], "act_pos": r["act_pos"].ravel(), "cmd_pos": r["cmd_pos"].ravel(), "following_error": r["following_error"].ravel(),
            "act_torque": r["act_torque"].ravel(), "act_speed": r["act_speed"].ravel(), "state": self._ROW_STATE[r["state"]],
        })

    def _follow_stepper(self) -> None:
        st = self.stepper
        if st.state == "stopping" and self.state == "running":
            self.stop_reason = self._reason()
            self._set_state("stopping", self.stop_reason)
        if st.completed:
            self.completed = True
            self.vcell.end_move()
            self._set_state("idle", "completed")
            self.program = None
        elif st.state == "stopped" or st.diverged or st.tick >= st.n_ticks:
            self.stop_reason = self._reason() or ("diverged" if st.diverged else "stop timeout")
            self.stopped_at = st.run_view().events["stopped_at"] if st.state == "stopped" else None
            commanded = st.stop_reason is not None and not st.diverged
            self.vcell.end_move()
            self._set_state("stopped" if commanded else "fault", self.stop_reason)
        if self.samples:
            self.samples[-1]["state"] = self.state

    def _reason(self) -> str | None:
        st = self.stepper
        r = st.reason()
        if r is None:
            return "diverged" if st.diverged else None
        tgt = st.reason_target()
        return f"{r}: {tgt}" if tgt and tgt != "cell" else r

    # ------------------------------------------------------------------ reading
    def min_cup_margin(self) -> float | None:
        """The least cup margin of the move so far, N (the plant's; None if unchecked)."""
        if self.stepper is None:
            return None
        m = self.stepper.cup_min
        return None if np.isnan(m).all() else float(np.nanmin(m))

    def actual(self) -> np.ndarray:
        """(3N,) m: the encoders now."""
        return self.vcell.encoders().ravel()

    def remaining(self) -> np.ndarray:
        """(3N,) m: last set-point minus the command now (RemDist), zeros without a program."""
        if self.program is None or self.stepper is None or self.stepper.tick == 0:
            return np.zeros(len(self.axes))
        return self.program.position[-1] - self.stepper.row()["cmd_pos"].ravel()
