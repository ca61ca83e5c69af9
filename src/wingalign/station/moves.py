"""Moves in a background thread, their live feed, and the dead-man.

One move at a time per station (one cell). A move is a callable ``run(on_feedback,
should_stop) -> result`` (the service's execution of an approved plan over the execute
``Link``); it runs in a thread; ``on_feedback`` puts samples in the job's feed (read by
the live event stream); ``should_stop`` returns the reason to stop when someone pressed stop, the
station shuts down, or nobody has watched the move for ``deadman`` seconds (a live view
refreshes :meth:`MoveJob.watched` while its stream is open; a closed or dead browser
stops refreshing). The link's own supervision (its watchdog, the controller's) stays on
underneath: this is one more layer, not the only one.
"""
from __future__ import annotations

import threading
import time
import traceback
from collections import deque
from dataclasses import dataclass, field

__all__ = ["MoveJob", "Moves", "MoveBusy"]


class MoveBusy(Exception):
    """A move is already running on this station."""


@dataclass
class MoveJob:
    """One move. ``feed`` holds (seq, sample dict) pairs, newest last; ``result`` the
    service's result when done, ``error`` its message if it failed."""

    session_id: int
    started_by: str
    deadman: float
    started: float = field(default_factory=time.monotonic)
    stop_reason: str | None = None
    stopped_by: str | None = None
    stop_asked_at: float | None = None  # time.monotonic() of the first stop request
    result: object = None
    error: str | None = None
    done: threading.Event = field(default_factory=threading.Event)
    feed: deque = field(default_factory=lambda: deque(maxlen=2000))
    seq: int = 0
    last_watch: float = 0.0
    _stop: threading.Event = field(default_factory=threading.Event)
    _lock: threading.Lock = field(default_factory=threading.Lock)
    _on_stop: object = None

    def watched(self) -> None:
        """A live view is watching now (called by the stream while it is open)."""
        self.last_watch = max(self.last_watch, time.monotonic())

    def on_feedback(self, sample: dict) -> None:
        with self._lock:
            self.seq += 1
            self.feed.append((self.seq, sample))

    def since(self, seq: int) -> list:
        """Feed entries after ``seq``."""
        with self._lock:
            return [e for e in self.feed if e[0] > seq]

    def should_stop(self) -> str | None:
        """None while the move may go on, else why it must stop (the execute link records it)."""
        if not self._stop.is_set() and time.monotonic() - self.last_watch > self.deadman:
            self.request_stop(f"no live view watched the move for {self.deadman:g} s", actor="station")
        if not self._stop.is_set():
            return None
        from wingalign.execute.link import StopAsked

        return StopAsked(self.stop_reason, self.stopped_by or "station")

    def request_stop(self, reason: str, actor: str = "station", dispatch=None) -> None:
        """Ask the move to stop (first reason and its ``actor`` kept: the user who pressed
        STOP, "station" for the dead-man or the shutdown); also tells the link at once,
        on this thread or through ``dispatch(fn)`` (the station's stop worker: the flag is
        set here, the controller call made there)."""
        with self._lock:
            first = not self._stop.is_set()
            if first:
                self.stop_reason, self.stopped_by = reason, actor
                self.stop_asked_at = time.monotonic()
                self._stop.set()
        if first and self._on_stop is not None:
            if dispatch is not None:
                dispatch(self._call_on_stop)
            else:
                self._call_on_stop()

    def _call_on_stop(self) -> None:
        try:
            self._on_stop()
        except Exception:  # noqa: BLE001 - the stop flag is set; the link's watchdog stays on
            pass

    @property
    def running(self) -> bool:
        return not self.done.is_set()


class Moves:
    """The station's moves (at most one running)."""

    def __init__(self, *, deadman: float, start_grace: float):
        self.deadman, self.start_grace = float(deadman), float(start_grace)
        self._jobs: dict[int, MoveJob] = {}
        self._lock = threading.Lock()

    def running(self) -> MoveJob | None:
        with self._lock:
            return next((j for j in self._jobs.values() if j.running), None)

    def get(self, session_id: int) -> MoveJob | None:
        with self._lock:
            return self._jobs.get(session_id)

    def start(self, session_id: int, actor: str, run, *, on_stop=None, on_end=None) -> MoveJob:
        """Start ``run(on_feedback, should_stop)`` in a thread; MoveBusy if one is running.
        on_stop(): called once when a stop is asked; on_end(job): when the move has ended."""
        with self._lock:
            busy = next((j for j in self._jobs.values() if j.running), None)
            if busy is not None:
                raise MoveBusy(f"session {busy.session_id} is moving the cell")
            job = MoveJob(session_id, actor, self.deadman, _on_stop=on_stop)
            job.last_watch = time.monotonic() + self.start_grace - self.deadman
            self._jobs[session_id] = job

        def body():
            try:
                job.result = run(job.on_feedback, job.should_stop)
            except Exception as exc:  # noqa: BLE001 - shown on the page; the service recorded what it could
                job.error = f"{type(exc).__name__}: {exc}"
                job.traceback = traceback.format_exc()
            finally:
                if on_end is not None:
                    try:
                        on_end(job)
                    except Exception as exc:  # noqa: BLE001 - the move is over; say why the record failed
                        job.error = job.error or f"recording the end failed: {exc}"
                job.done.set()

        threading.Thread(target=body, name=f"wingalign-move-{session_id}", daemon=True).start()
        return job

    def shutdown(self, timeout: float = 30.0) -> None:
        """Stop every running move and wait for it (the server is going away)."""
        with self._lock:
            jobs = [j for j in self._jobs.values() if j.running]
        for j in jobs:
            j.request_stop("the station shut down")
        for j in jobs:
            j.done.wait(timeout)
