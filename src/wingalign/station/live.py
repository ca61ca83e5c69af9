"""The live stream of a move: server-sent events from the move's feed.

Events: ``sample`` (JSON: t s, ``joint`` {axis: m}, ``following_error`` {axis: m},
``internal_force`` N, ``state``), at most ``RATE`` per second; ``done`` (JSON: completed,
stop_reason, verdict) at the end of the move, and the stream ends. With no move of the
session the stream sends one ``idle`` and ends (a browser's EventSource reconnects after
the ``retry`` time, so a view left open picks up a move started elsewhere; a page shown
while moving reloads on ``idle``, the move having ended meanwhile). While the
stream is open it tells the move it is watched (the dead-man).
"""
from __future__ import annotations

import asyncio
import json
import time

from fastapi.responses import StreamingResponse

__all__ = ["live_stream", "RATE"]

RATE = 20.0  # samples per second sent to the browser at most
POLL = 0.05  # s


def _event(kind: str, data) -> str:
    return f"event: {kind}\ndata: {json.dumps(data, allow_nan=False, default=str)}\n\n"


async def _events(st, session_id: int, request, max_seconds: float):
    seq, last_sent, t_end = 0, 0.0, time.monotonic() + max_seconds
    yield "retry: 2000\n\n"
    job = st.moves.get(session_id)
    if job is None or not job.running:
        yield _event("idle", {"moving": False})
        return
    while time.monotonic() < t_end:
        if await request.is_disconnected():
            return
        job.watched()
        entries = job.since(seq)
        if entries:
            seq = entries[-1][0]
            now = time.monotonic()
            if now - last_sent >= 1.0 / RATE or not job.running:
                last_sent = now
                yield _event("sample", entries[-1][1])
        if not job.running and not job.since(seq):
            yield _event("done", st.service.outcome_of(session_id, job))
            return
        await asyncio.sleep(POLL)


def live_stream(st, session_id: int, request, *, max_seconds: float = 3600.0) -> StreamingResponse:
    return StreamingResponse(_events(st, session_id, request, max_seconds), media_type="text/event-stream",
                             headers={"Cache-Control": "no-store", "X-Accel-Buffering": "no"})
