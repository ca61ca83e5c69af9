"""The live stream of a move: server-sent events from the move's feed, one broadcast.

Events: ``sample`` (JSON: t s, ``joint`` {axis: m}, ``following_error`` {axis: m}, ``cup_margin`` N,
``internal_force`` N, ``state``), at most ``RATE`` per second; ``done`` (JSON: completed,
stop_reason, verdict) at the end of the move, and the stream ends. With no move of the
session the stream sends one ``idle`` and ends (a browser's EventSource reconnects after
the ``retry`` time, so a view left open picks up a move started elsewhere; a page shown
while moving reloads on ``idle``, the move having ended meanwhile). While the
stream is open it tells the move it is watched (the dead-man).

One :class:`Broadcast` per move, however many watch it: one task reads the feed at
``RATE`` and serialises each sample once; every stream waits for the next one and sends
the same text, at most ``RATE`` a second and ``BUDGET`` a second for all watchers
together (100 watchers: 4 a second each); the ``done`` event is read from the records
once (in a worker thread), not by every watcher.
"""
from __future__ import annotations

import asyncio
import json
import time

from fastapi.responses import StreamingResponse
from starlette.concurrency import run_in_threadpool

__all__ = ["live_stream", "RATE", "Broadcast", "broadcasts"]

RATE = 20.0  # samples per second sent to the browser at most
BUDGET = 400.0  # samples per second sent to all watchers together: many watchers, each fewer
WATCH = 0.5  # s: a stream with nothing new still wakes this often (disconnect, dead-man)


def _event(kind: str, data) -> str:
    return f"event: {kind}\ndata: {json.dumps(data, allow_nan=False, default=str)}\n\n"


class Broadcast:
    """The events of one move, for every watcher: ``version`` counts the samples
    published, ``text`` is the newest (serialised), ``done`` the final event (or None)."""

    def __init__(self, job):
        self.job = job
        self.version = 0
        self.text: str | None = None
        self.done: str | None = None
        self.watchers = 0
        self._changed = asyncio.Event()
        self._task: asyncio.Task | None = None

    def start(self, st, session_id: int) -> None:
        if self._task is None:
            self._task = asyncio.get_running_loop().create_task(self._pump(st, session_id))

    def _publish(self) -> None:
        ev, self._changed = self._changed, asyncio.Event()
        ev.set()

    async def _pump(self, st, session_id: int) -> None:
        seq = 0
        while True:
            entries = self.job.since(seq)
            if entries:
                seq = entries[-1][0]
                self.text = _event("sample", entries[-1][1])
                self.version += 1
                self._publish()
            if not self.job.running and not self.job.since(seq):
                self.done = _event("done", await run_in_threadpool(st.service.outcome_of, session_id, self.job))
                self._publish()
                return
            await asyncio.sleep(1.0 / RATE)

    async def next(self, version: int, timeout: float) -> None:
        """Wait until a sample newer than ``version`` or the end is published (or ``timeout``)."""
        if self.version > version or self.done is not None:
            return
        ev = self._changed
        try:
            await asyncio.wait_for(ev.wait(), timeout)
        except asyncio.TimeoutError:
            pass


#: app -> {session id: Broadcast} (the app's state keeps them; one move at a time)
def broadcasts(st) -> dict:
    b = getattr(st, "_broadcasts", None)
    if b is None:
        b = st._broadcasts = {}
    return b


def _broadcast_of(st, session_id: int, job) -> Broadcast:
    all_ = broadcasts(st)
    b = all_.get(session_id)
    if b is None or b.job is not job:
        b = all_[session_id] = Broadcast(job)
        b.start(st, session_id)
    return b


async def _events(st, session_id: int, request, max_seconds: float):
    t_end = time.monotonic() + max_seconds
    yield "retry: 2000\n\n"
    job = st.moves.get(session_id)
    if job is None or not job.running:
        yield _event("idle", {"moving": False})
        return
    b = _broadcast_of(st, session_id, job)
    b.watchers += 1
    try:
        version, last = 0, 0.0
        while time.monotonic() < t_end:
            job.watched()
            # at most RATE a second, and fewer when many watch (BUDGET in all): the event
            # loop that takes a STOP is never busy sending samples
            gap = max(1.0 / RATE, b.watchers / BUDGET) - (time.monotonic() - last)
            if gap > 0 and b.done is None:
                await asyncio.sleep(min(gap, WATCH))
            await b.next(version, WATCH)
            job.watched()
            if b.version > version and b.text is not None:
                version, last = b.version, time.monotonic()
                yield b.text
            if b.done is not None:
                yield b.done
                return
            if await request.is_disconnected():
                return
    finally:
        b.watchers -= 1


def live_stream(st, session_id: int, request, *, max_seconds: float = 3600.0) -> StreamingResponse:
    return StreamingResponse(_events(st, session_id, request, max_seconds), media_type="text/event-stream",
                             headers={"Cache-Control": "no-store", "X-Accel-Buffering": "no"})
