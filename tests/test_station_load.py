"""STOP first, at any load (issue 21): a bounded load test on loopback.

The station is served by uvicorn on a free loopback port (in this process, so the test
sees when the stop reaches the virtual controller); the readers run in another process
(tests/load_readers.py): each logs in, holds the live stream of the moving session open
and reads the session 5 times a second. While they read, the operator presses STOP:
the answer must come within 100 ms and the stop reach the controller within 200 ms.
Also: one log-in loading too much is refused with 429, and its STOP is still taken.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time

import httpx
import pytest

from paths import REPO
from station_kit import CELLS, PASSWORD, client, example_files, log_in, make_records, serving
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

FORM = {"cell": "paper-2009-limits", "tolerance": "0.05"}
READERS = int(os.environ.get("WINGALIGN_LOAD_READERS", "60"))


@pytest.fixture
def records(tmp_path):
    r = make_records(tmp_path)
    yield r
    r.close()


class _ControllerStops:
    """When the virtual controller is first told to stop (monotonic s), per test."""

    def __init__(self, monkeypatch):
        from wingalign.execute.controller import Controller

        self.first: float | None = None
        real = Controller.stop

        def stop(ctl, reason="stop_command"):
            if self.first is None and ctl.state == "running":
                self.first = time.monotonic()
            return real(ctl, reason)

        monkeypatch.setattr(Controller, "stop", stop)


def _moving_session(base):
    """(operator client, its csrf, session id) of a session whose move runs now."""
    eng = httpx.Client(base_url=base, timeout=60.0)
    r = eng.post("/api/login", json={"user": "engineer", "password": PASSWORD["engineer"]})
    csrf_e = r.json()["csrf"]
    files = {k: (n, b, "text/csv") for k, (n, b) in example_files().items()}
    r = eng.post("/api/sessions", headers={"X-CSRF-Token": csrf_e}, data=FORM, files=files)
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert eng.post(f"/api/sessions/{sid}/approve", headers={"X-CSRF-Token": csrf_e}).status_code == 200
    op = httpx.Client(base_url=base, timeout=60.0)
    csrf = op.post("/api/login", json={"user": "operator", "password": PASSWORD["operator"]}).json()["csrf"]
    assert op.post(f"/api/sessions/{sid}/execute", headers={"X-CSRF-Token": csrf}).status_code == 202
    return op, csrf, sid


def _stop_under_load(records, monkeypatch, readers: int, seconds: float = 8.0):
    stops = _ControllerStops(monkeypatch)
    # a slow move (the 20 s correction at 0.05: 400 s) surely running when stopped; a
    # dead-man long enough that only the readers' streams matter
    app = create_app(records, StationSettings(cells=CELLS, speed=0.05, deadman=300.0, start_grace=300.0))
    with serving(app) as base:
        op, csrf, sid = _moving_session(base)
        # the readers' clock starts only once the controller is moving (its first samples) and
        # every reader is connected: on a busy machine the move's preparation, or 100 argon2
        # log-ins, once outlasted the readers' window, and no stream had a sample to count
        _wait_sampling(app, sid)
        proc = None
        if readers:
            proc = subprocess.Popen([sys.executable, str(REPO / "tests" / "load_readers.py"), base, str(sid), str(readers),
                                     str(seconds), "viewer", PASSWORD["viewer"]], stdout=subprocess.PIPE, text=True,
                                    env={**os.environ, "PYTHONPATH": str(REPO / "src")})
            first = proc.stdout.readline().strip()  # the readers bound their own wait (180 s)
            if first != "ready":
                proc.kill()
            assert first == "ready", first
            time.sleep(seconds / 2)  # the readers at full pace
        try:
            return _press_stop(app, op, csrf, sid, stops, proc, readers)
        finally:
            if proc is not None and proc.poll() is None:
                proc.kill()


def _wait_sampling(app, sid):
    """Wait until the session's move feeds samples (the controller moving, not the move being prepared)."""
    job = app.state.station.moves.get(sid)
    t_end = time.monotonic() + 120
    while job.seq == 0 and job.running:
        assert time.monotonic() < t_end, "the move did not start"
        time.sleep(0.02)
    return job


def _press_stop(app, op, csrf, sid, stops, proc, readers):
    job = _wait_sampling(app, sid)
    assert job is not None and job.running and stops.first is None, "the move was not running when STOP was pressed"
    t0 = time.monotonic()
    r = op.post(f"/api/sessions/{sid}/stop", headers={"X-CSRF-Token": csrf})
    answered = time.monotonic() - t0
    assert r.status_code == 200 and r.json()["state"] == "stopping", r.text
    assert job.done.wait(120), "the move did not end after STOP"
    reached = stops.first - t0
    summary = json.loads(proc.stdout.readline()) if proc else {}
    if proc:
        proc.wait(60)
        assert summary["failed"] == 0, summary
    d = app.state.station.service.detail(sid)
    figures = {"readers": readers, "stop_answer_s": answered, "stop_reached_controller_s": reached, **summary}
    print("\nLOAD", json.dumps(figures))
    return figures, d


def test_stop_answers_and_reaches_the_controller_at_once_under_read_load(records, monkeypatch):
    figures, d = _stop_under_load(records, monkeypatch, READERS)
    assert figures["stop_answer_s"] < 0.100, figures
    assert figures["stop_reached_controller_s"] < 0.200, figures
    # the readers were really reading and watching: reads answered, every stream fed
    assert figures["reads"] > READERS * 5, figures
    assert figures["streams_with_samples"] == READERS and figures["statuses"].get("500") is None, figures
    ex = d["execution"]
    assert ex["completed"] is False and ex["stop_reason"] == "stop pressed by operator", ex
    stops = [e for e in d["events"] if e["kind"] == "stop"]
    assert stops and all(e["actor"] == "operator" for e in stops), stops  # the one who pressed STOP, on every record


def test_one_login_loading_too_much_gets_429_and_its_stop_is_still_taken(records):
    app = create_app(records, StationSettings(cells=CELLS, speed=50.0, deadman=30.0, start_grace=30.0,
                                              load_rate=1.0, load_burst=5.0))
    c = client(app)
    csrf = log_in(c, "viewer")
    codes = [c.get("/api/sessions").status_code for _ in range(8)]
    assert codes[:5] == [200] * 5 and codes[5:] == [429] * 3, codes
    r = c.get("/api/sessions")
    assert r.status_code == 429 and int(r.headers["retry-after"]) >= 1 and "one log-in" in r.json()["detail"]
    other = client(app)  # another log-in is not held back by this one
    log_in(other, "operator")
    assert other.get("/api/sessions").status_code == 200
    r = c.post("/api/stop", headers={"X-CSRF-Token": csrf})  # a stop is never limited
    assert r.status_code == 200 and r.json()["state"] == "not moving"
    t_end = time.monotonic() + 10
    while not any(e["kind"] == "stop" for e in _events(records)):  # the audit, on the stop worker
        assert time.monotonic() < t_end
        time.sleep(0.05)
    assert [e["actor"] for e in _events(records) if e["kind"] == "stop"] == ["viewer"]


def test_live_streams_per_login_are_bounded(records):
    from wingalign.station.load import LoadLimit

    seen = []

    async def app(scope, receive, send):
        seen.append(scope["path"])
        await send({"type": "http.response.start", "status": 200, "headers": []})
        await send({"type": "http.response.body", "body": b""})

    lim = LoadLimit(app, cookie="c", streams=2)
    scope = {"type": "http", "path": "/api/sessions/1/live", "headers": [(b"cookie", b"c=tok")]}
    assert lim._admit(b"tok", True) == 0 and lim._admit(b"tok", True) == 0 and lim._admit(b"tok", True) > 0
    lim._release(b"tok", True)
    assert lim._admit(b"tok", True) == 0
    assert lim._token(scope) == b"tok"


def _events(records):
    from wingalign.station.users import list_events

    return list_events(records, limit=50)
