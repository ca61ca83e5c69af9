"""The link to a positioners' controller: the :class:`Link` protocol and :class:`SimLink`.

A link is what the planning station (the ``execute`` command, the alignment session, the
studies) drives: :meth:`Link.status`, :meth:`Link.execute` (program -> record),
:meth:`Link.stop`, :meth:`Link.close`. :func:`run_program` is the execution both links
share, written against a small :class:`Port` (load, start, stop, heartbeat, poll):

1. read the actual joints and apply the start-offset rule
   (:meth:`~wingalign.execute.program.SetpointProgram.start_at`), recorded;
2. load, start (each command recorded before it is sent);
3. until the controller is idle, stopped or in fault: heartbeat, poll the new feedback
   samples, estimate the internal force from the torques, run the station's own
   supervision (:class:`~wingalign.execute.supervision.Supervision`; a trip sends stop),
   each sample given the estimated internal force and least cup margin (``internal_force``,
   ``cup_margin``, N),
   call ``on_feedback(sample)``, and send stop when ``should_stop()`` says so (True, or the reason as a string, which is recorded);
4. a port that fails (:class:`LinkLost`), or no new feedback for longer than
   ``link_timeout`` of wall time while moving, ends it with ``link_lost_at`` set.

:class:`SimLink` runs a :class:`~wingalign.execute.controller.Controller` in process (no
network): the same controller logic the OPC UA server serves.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable, Protocol

import numpy as np

from wingalign.execute.controller import WATCHDOG, Controller
from wingalign.execute.program import MAX_START_OFFSET, SetpointProgram
from wingalign.execute.record import ExecutionRecord
from wingalign.execute.supervision import Supervision

__all__ = ["Link", "LinkStatus", "LinkLost", "Port", "SimLink", "StopAsked", "run_program", "POLL_PERIOD"]

#: wall time between polls of the controller (heartbeat and feedback), s
POLL_PERIOD = 0.05
#: states in which the controller moves
MOVING = ("running", "stopping")


class LinkLost(Exception):
    """The controller cannot be reached (or stopped answering)."""


@dataclass(frozen=True)
class LinkStatus:
    """state: the controller's State. axes: 3N names. joint: (3N,) m, the actual
    positions (ActPos). stop_reason: StopReason ("" / None if none)."""

    state: str
    axes: tuple
    joint: np.ndarray
    stop_reason: str | None = None

    def joint_dict(self) -> dict:
        return {a: float(v) for a, v in zip(self.axes, self.joint)}


class Link(Protocol):
    """What the planning station drives (see the module docstring)."""

    def status(self) -> LinkStatus: ...

    def execute(self, program: SetpointProgram, *, on_feedback: Callable | None = None, should_stop: Callable | None = None) -> ExecutionRecord: ...

    def stop(self) -> None: ...

    def close(self) -> None: ...


class Port(Protocol):
    """The controller as :func:`run_program` talks to it (raise LinkLost on failure)."""

    endpoint: str

    def status(self) -> LinkStatus: ...

    def load(self, program: SetpointProgram) -> None: ...

    def start(self) -> None: ...

    def stop(self) -> None: ...

    def heartbeat(self) -> None: ...

    def poll(self) -> tuple[str, str | None, list, dict]:
        """(state, stop_reason, new feedback samples, info: t, stopped_at, min_cup_margin, completed)"""
        ...

    def wait(self, seconds: float) -> None: ...


def run_program(port: Port, program: SetpointProgram, cell, *, on_feedback=None, should_stop=None, supervision: Supervision | None = None,
                max_start_offset: float = MAX_START_OFFSET, link_timeout: float = WATCHDOG * 4, poll_period: float = POLL_PERIOD,
                record: ExecutionRecord | None = None, clock=time.monotonic, on_link_lost=None) -> ExecutionRecord:
    """Execute ``program`` through ``port`` (see the module docstring); returns the record.

    cell: the nominal cell (axis names, the supervision's model). supervision: None = the
    cell's limits. on_link_lost(message): called as soon as the link is declared lost
    (before the caller writes anything). link_timeout: s of wall time without new feedback while moving that
    count as a lost link. record: an :class:`ExecutionRecord` to fill (e.g. with a journal).
    A :class:`~wingalign.execute.program.ProgramError` (start offset, axes, refused by the
    controller) propagates before anything moves.
    """
    sup = Supervision(cell) if supervision is None else supervision
    rec = record if record is not None else ExecutionRecord(axes=program.axes, plan_hash=program.plan_hash, endpoint=port.endpoint)
    program.check_axes(rec.axes)
    try:
        st = port.status()
    except LinkLost as exc:
        rec.link_lost_at = 0.0
        rec.note(f"link lost before the start: {exc}")
        if on_link_lost is not None:
            on_link_lost(str(exc))
        return rec
    rec.state_change(st.state, None)
    prog = program.start_at(st.joint, max_start_offset)
    rec.shift = {a: float(v) for a, v in zip(prog.axes, prog.shift)}
    try:
        if _stopped_before_start(rec, should_stop):
            return rec
        rec.command("load", None, samples=prog.n_samples, plan_hash=prog.plan_hash, max_shift_m=float(np.abs(prog.shift).max()))
        port.load(prog)
        if _stopped_before_start(rec, should_stop):  # a stop asked while the program loaded: never started
            return rec
        rec.command("start", 0.0)
        port.start()
        _follow(port, rec, cell, sup, on_feedback, should_stop, link_timeout, poll_period, clock)
    except LinkLost as exc:
        rec.link_lost_at = rec.last_t if rec.last_t is not None else 0.0
        rec.note(f"link lost: {exc}")
        if on_link_lost is not None:
            on_link_lost(str(exc))
    return rec


class StopAsked(str):
    """A reason to stop (what ``should_stop()`` returns) that names who asked: ``actor``
    (a user's name, or "station" for its dead-man); recorded as the stop's actor."""

    def __new__(cls, reason: str, actor: str):
        obj = super().__new__(cls, reason)
        obj.actor = actor
        return obj


def _stopped_by(own: bool, client_trip) -> str:
    """Who stopped a move that did not complete (see ExecutionRecord.stopped_by)."""
    if own:
        return "controller"
    if client_trip is None:
        return "controller"  # stopped with no reason of ours: the controller's doing
    actor = getattr(client_trip, "actor", None)
    if actor:
        return actor
    return "station" if str(client_trip).startswith("client: ") else "operator"


def _stopped_before_start(rec, should_stop) -> bool:
    """A stop asked before the move started (the STOP pressed while the move was being
    prepared: the controller, idle, had nothing to stop then): nothing is started, the
    record says why and who."""
    why = _asked_stop(should_stop)
    if why is None:
        return False
    rec.completed = False
    rec.stop_reason = why
    rec.stopped_by = _stopped_by(False, why)
    rec.note(f"stop asked before the start ({why}): the move was not started")
    return True


def _asked_stop(should_stop) -> str | None:
    """What the caller's ``should_stop()`` says: None (go on) or why to stop. It may return
    a reason (a string, e.g. the station's dead-man) or True (recorded as "operator")."""
    if should_stop is None:
        return None
    why = should_stop()
    if not why:
        return None
    return why if isinstance(why, str) else "operator"


def _follow(port, rec, cell, sup, on_feedback, should_stop, link_timeout, poll_period, clock) -> None:
    """The loop of :func:`run_program` from the start to the end of the move."""
    last_new = clock()
    stop_sent = False
    drained = False
    client_trip = None
    state = "running"
    while True:
        port.heartbeat()
        state, reason, samples, info = port.poll()
        now = clock()
        if samples:
            last_new = now
        forces, cups = sup.estimates(samples)
        for s, fi, cm in zip(samples, forces, cups):
            s = dict(s, internal_force=float(fi), cup_margin=float(cm))
            rec.add_feedback(s)
            rec.state_change(s["state"], s["t"], reason if s["state"] != "running" else None)
            trip = sup.check(s) if (not stop_sent and s["state"] == "running") else None
            if trip is not None:
                rec.command("stop", s["t"], reason=f"client: {trip}")
                rec.note(f"the station's supervision tripped at t = {s['t']:.3f} s: {trip}")
                port.stop()
                stop_sent = True
                client_trip = f"client: {trip}"
            if on_feedback is not None:
                on_feedback(s)
        rec.state_change(state, info.get("t"), reason)
        why = _asked_stop(should_stop) if not stop_sent and state == "running" else None
        if why is not None:
            rec.command("stop", info.get("t"), reason=why)
            port.stop()
            stop_sent = True
            client_trip = why
        if state not in MOVING:
            if drained:
                break
            drained = True  # one more poll: the samples written between this poll's two reads
            continue
        if now - last_new > link_timeout:
            raise LinkLost(f"no feedback for {now - last_new:.2f} s (limit {link_timeout:g} s)")
        port.wait(poll_period)
    # the move has ended
    rec.completed = bool(info.get("completed")) and state == "idle"
    if not rec.completed:
        # the controller's own reason when it stopped by itself (its supervisor, its
        # watchdog), else the station's (its trip, the operator)
        own = reason not in (None, "stop_command")
        if not own and client_trip is None:  # a stop sent around this loop (the caller's stop() at once): ask why
            client_trip = _asked_stop(should_stop)
        rec.stop_reason = reason if own else (client_trip or reason)
        rec.stopped_by = _stopped_by(own, client_trip)
    rec.controller["stop_reason"] = reason
    rec.controller["station_stop"] = client_trip
    rec.stopped_at = info.get("stopped_at")
    rec.min_cup_margin = info.get("min_cup_margin")


class _ControllerPort:
    """A :class:`Port` onto an in-process :class:`Controller`."""

    def __init__(self, ctl: Controller, sleep, chunk_ticks: int):
        self.ctl = ctl
        self.endpoint = "in-process"
        self._sent = 0
        self._sleep = sleep
        self._chunk = chunk_ticks

    def status(self) -> LinkStatus:
        return LinkStatus(self.ctl.state, self.ctl.axes, self.ctl.actual(), self.ctl.stop_reason)

    def load(self, program) -> None:
        self.ctl.load(program)

    def start(self) -> None:
        self._sent = 0
        self.ctl.start()

    def stop(self) -> None:
        self.ctl.stop("stop_command")

    def heartbeat(self) -> None:
        self.ctl.heartbeat()

    def poll(self):
        c = self.ctl
        c.step(None if math.isfinite(c.speed) else self._chunk)
        new = c.samples[self._sent :]
        self._sent = len(c.samples)
        info = {"t": c.t, "stopped_at": c.stopped_at, "min_cup_margin": c.min_cup_margin(), "completed": c.completed}
        return c.state, c.stop_reason, new, info

    def wait(self, seconds: float) -> None:
        if math.isfinite(self.ctl.speed):
            self._sleep(seconds)


class SimLink:
    """A :class:`Link` to a virtual controller in this process (no network).

    virtual_cell: a :class:`~wingalign.virtual.cell.VirtualCell`. speed: simulated seconds
    per wall second (default inf: as fast as the computer allows, for studies; 1: real
    time). The other options are :class:`Controller`'s. ``execute`` takes ``supervision``,
    ``max_start_offset``, ``record`` as :func:`run_program` does.
    """

    def __init__(self, virtual_cell, speed: float = math.inf, *, watchdog: float = WATCHDOG, clock=time.monotonic, sleep=time.sleep, **controller_options):
        self.vcell = virtual_cell
        self.controller = Controller(virtual_cell, speed=speed, watchdog=watchdog, clock=clock, **controller_options)
        self._port = _ControllerPort(self.controller, sleep, chunk_ticks=int(round(0.1 / self.controller.period)))
        self._clock = clock

    def status(self) -> LinkStatus:
        return self._port.status()

    def execute(self, program, *, on_feedback=None, should_stop=None, **options) -> ExecutionRecord:
        if self.controller.state in ("stopped", "fault"):
            self.controller.reset()
        poll = options.pop("poll_period", POLL_PERIOD)
        timeout = options.pop("link_timeout", math.inf)  # in process the link cannot be lost
        return run_program(self._port, program, self.vcell.cell, on_feedback=on_feedback, should_stop=should_stop,
                           poll_period=poll, link_timeout=timeout, clock=self._clock, **options)

    def stop(self) -> None:
        self.controller.stop("stop_command")

    def close(self) -> None:
        if self.controller.state in MOVING:
            self.controller.stop("stop_command")
            while self.controller.state in MOVING:
                self.controller.step(1000)
