"""Readers of a station, for the load test (tests/test_station_load.py) and
docs/performance.md: run as its own process (as a room of viewers would be).

    python tests/load_readers.py BASE_URL SESSION_ID READERS SECONDS USER PASSWORD

Each reader logs in (its own log-in), holds the session's live stream open and reads
the session 5 times a second. Prints "ready" once every reader has logged in and
opened its stream (the caller starts them once the move feeds samples), then, after SECONDS from then, one JSON line: reads (count, p50, p99 s), the
statuses seen, the samples the streams received.
"""
from __future__ import annotations

import asyncio
import json
import sys
import time

import httpx


async def reader(base, sid, user, password, t_end, lat, statuses, samples, ready, i, failed):
    async with httpx.AsyncClient(base_url=base, timeout=120.0) as c:
        try:
            r = await c.post("/api/login", json={"user": user, "password": password})
            r.raise_for_status()
        except httpx.HTTPError as exc:  # counted and reported, never a hang
            failed[i] = f"log-in: {type(exc).__name__}: {exc}"
            ready.add(i)
            return

        async def stream():
            try:
                async with c.stream("GET", f"/api/sessions/{sid}/live", timeout=None) as s:
                    ready.add(i)
                    async for line in s.aiter_lines():
                        if line.startswith("event: sample"):
                            samples[i] = samples.get(i, 0) + 1
                        if time.monotonic() > t_end:
                            return
            except (httpx.HTTPError, asyncio.CancelledError):
                ready.add(i)

        task = asyncio.create_task(stream())
        while len(ready) < READERS and time.monotonic() < t_end:
            await asyncio.sleep(0.05)
        while time.monotonic() < t_end:
            t0 = time.monotonic()
            try:
                r = await c.get(f"/api/sessions/{sid}")
                statuses[r.status_code] = statuses.get(r.status_code, 0) + 1
                if r.status_code == 200:
                    lat.append(time.monotonic() - t0)
            except httpx.HTTPError as exc:
                statuses[type(exc).__name__] = statuses.get(type(exc).__name__, 0) + 1
            await asyncio.sleep(max(0.0, 0.2 - (time.monotonic() - t0)))
        task.cancel()


async def main(base, sid, n, seconds, user, password):
    lat, statuses, samples, ready, failed = [], {}, {}, set(), {}
    t_end = time.monotonic() + 300.0
    tasks = [asyncio.create_task(reader(base, sid, user, password, t_end, lat, statuses, samples, ready, i, failed)) for i in range(n)]
    t_ready = time.monotonic() + 180.0  # bounded: the log-ins (argon2) of every reader on a loaded machine
    while len(ready) < n and time.monotonic() < t_ready:
        await asyncio.sleep(0.05)
    print("ready" if len(ready) == n and not failed else f"not ready: {len(ready)} of {n}; {list(failed.values())[:3]}", flush=True)
    t_end_real = time.monotonic() + seconds
    # every reader stops at the same end
    while time.monotonic() < t_end_real:
        await asyncio.sleep(0.05)
    for t in tasks:
        t.cancel()
    await asyncio.gather(*tasks, return_exceptions=True)
    lat.sort()
    q = (lambda p: lat[min(len(lat) - 1, int(p * len(lat)))] if lat else None)
    print(json.dumps({"reads": len(lat), "p50": q(0.5), "p99": q(0.99), "statuses": {str(k): v for k, v in statuses.items()},
                      "samples": sum(samples.values()), "streams_with_samples": len(samples), "failed": len(failed)}), flush=True)


if __name__ == "__main__":
    base, sid, READERS, seconds, user, password = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), sys.argv[5], sys.argv[6]
    asyncio.run(main(base, sid, READERS, seconds, user, password))
