"""STOP first, at any load: the stop's own worker, and a bound on what one log-in may load.

- :class:`StopWorker`: one dedicated thread that runs the stops (the link's stop call,
  then the stop's audit event), so a stop never waits for a free thread of the shared
  pool that serves the reads. The stop routes are ``async`` (no thread needed to take
  them): the request sets the move's stop flag on the event loop and hands the
  controller call to this worker.
- :class:`LoadLimit` (pure ASGI middleware): per log-in (its session cookie), at most
  ``streams`` live streams open, ``inflight`` other requests at once and ``rate``
  requests per second (a token bucket of ``burst``); beyond that 429 with
  ``Retry-After``. The stop routes and the static files are never limited.
- The reads' thread pool is kept small (``read_threads``, set by the app at start): each
  runnable Python thread takes its turn at the interpreter lock, so forty busy reader
  threads would make the event loop (where a stop is taken) wait for forty turns.
"""
from __future__ import annotations

import json
import queue
import re
import threading
import time
from concurrent.futures import Future

__all__ = ["StopWorker", "LoadLimit", "is_stop_path"]

_STOP = re.compile(r"^(/api)?(/sessions/\d+)?/stop/?$")


def is_stop_path(path: str) -> bool:
    """A stop route (``/stop``, ``/api/stop``, ``[/api]/sessions/{id}/stop``)."""
    return bool(_STOP.match(path))


class StopWorker:
    """A dedicated daemon thread running stop work in the order given."""

    def __init__(self):
        self._q: queue.SimpleQueue = queue.SimpleQueue()
        self._thread = threading.Thread(target=self._run, name="wingalign-stop", daemon=True)
        self._thread.start()

    def submit(self, fn, *args) -> Future:
        fut: Future = Future()
        self._q.put((fut, fn, args))
        return fut

    def _run(self) -> None:
        while True:
            fut, fn, args = self._q.get()
            if fut is None:
                return
            try:
                fut.set_result(fn(*args))
            except BaseException as exc:  # noqa: BLE001 - handed to whoever waits
                fut.set_exception(exc)

    def close(self) -> None:
        self._q.put((None, None, None))


class _Bucket:
    __slots__ = ("tokens", "at", "inflight", "streams")

    def __init__(self, burst: float, now: float):
        self.tokens, self.at, self.inflight, self.streams = float(burst), now, 0, 0


class LoadLimit:
    """429 beyond what one log-in may load (see the module's docstring)."""

    def __init__(self, app, *, cookie: str, rate: float = 25.0, burst: float = 100.0, inflight: int = 6, streams: int = 4,
                 clock=time.monotonic):
        self.app, self.cookie = app, cookie.encode()
        self.rate, self.burst, self.max_inflight, self.max_streams = float(rate), float(burst), int(inflight), int(streams)
        self.clock = clock
        self._buckets: dict[bytes, _Bucket] = {}
        self._lock = threading.Lock()
        self.refused = 0  # 429s sent (the load test reads it)

    def _token(self, scope) -> bytes | None:
        for k, v in scope.get("headers") or ():
            if k == b"cookie":
                for part in v.split(b";"):
                    name, _, value = part.strip().partition(b"=")
                    if name == self.cookie and value:
                        return value
        return None

    def _admit(self, token: bytes, stream: bool) -> float:
        """0 and counted in, or the s to wait (refused)."""
        now = self.clock()
        with self._lock:
            b = self._buckets.get(token)
            if b is None:
                if len(self._buckets) > 10_000:  # forget idle log-ins
                    self._buckets = {k: v for k, v in self._buckets.items() if v.inflight or v.streams}
                b = self._buckets[token] = _Bucket(self.burst, now)
            b.tokens = min(self.burst, b.tokens + (now - b.at) * self.rate)
            b.at = now
            if stream and b.streams >= self.max_streams:
                return 1.0
            if not stream and b.inflight >= self.max_inflight:
                return 0.5
            if b.tokens < 1.0:
                return (1.0 - b.tokens) / self.rate
            b.tokens -= 1.0
            if stream:
                b.streams += 1
            else:
                b.inflight += 1
            return 0.0

    def _release(self, token: bytes, stream: bool) -> None:
        with self._lock:
            b = self._buckets.get(token)
            if b is not None:
                if stream:
                    b.streams -= 1
                else:
                    b.inflight -= 1

    async def __call__(self, scope, receive, send):
        path = scope.get("path", "") if scope["type"] == "http" else ""
        if scope["type"] != "http" or is_stop_path(path) or path.startswith(("/static/", "/vendor/")):
            return await self.app(scope, receive, send)
        token = self._token(scope)
        if token is None:  # not logged in: the app answers 401 / the log-in page (log-ins have their own limit)
            return await self.app(scope, receive, send)
        stream = scope.get("path", "").endswith("/live")
        wait = self._admit(token, stream)
        if wait > 0:
            self.refused += 1
            what = "live streams open" if stream else "requests"
            body = json.dumps({"detail": f"too many {what} for one log-in: try again in {wait:.1f} s"}).encode()
            await send({"type": "http.response.start", "status": 429,
                        "headers": [(b"content-type", b"application/json"), (b"retry-after", str(max(1, round(wait))).encode()),
                                    (b"content-length", str(len(body)).encode())]})
            await send({"type": "http.response.body", "body": body})
            return
        try:
            return await self.app(scope, receive, send)
        finally:
            self._release(token, stream)
