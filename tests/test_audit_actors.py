"""The audit trail names who did each thing (issue 21): the operator who pressed STOP
(tests/test_station_load.py), ``station`` for the station's dead-man and its own
supervision, ``controller`` when the controller stopped by itself; and the dead-man
stops an unwatched move on time (its 2 s, not three times that).
"""
from __future__ import annotations

import time

import httpx
import pytest
from sqlalchemy import select

from station_kit import CELLS, PASSWORD, make_records, serving
from test_station_load import _ControllerStops, _moving_session
from wingalign.session import models as m
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings


@pytest.fixture
def records(tmp_path):
    r = make_records(tmp_path)
    yield r
    r.close()


def _stop_events(records, sid):
    with records.session() as s:
        return [(e.actor, e.detail) for e in s.scalars(select(m.Event).where(m.Event.session_id == sid, m.Event.kind == "stop"))]


def test_the_dead_man_stops_an_unwatched_move_on_time_and_names_the_station(records, monkeypatch):
    stops = _ControllerStops(monkeypatch)
    deadman = 2.0
    app = create_app(records, StationSettings(cells=CELLS, speed=0.05, deadman=deadman, start_grace=4.0))
    with serving(app) as base:
        op, csrf, sid = _moving_session(base)
        job = app.state.station.moves.get(sid)
        watcher = httpx.Client(base_url=base, timeout=30.0)
        watcher.post("/api/login", json={"user": "viewer", "password": PASSWORD["viewer"]})
        samples = 0
        with watcher.stream("GET", f"/api/sessions/{sid}/live") as s:
            for line in s.iter_lines():
                samples += line.startswith("event: sample")
                if samples >= 10 and time.monotonic() - job.started > 5.0:  # watched past the start's grace
                    break
        t_closed = time.monotonic()  # the only view is gone
        assert job.running and job.stop_reason is None, "the move ended before its view closed"
        assert job.done.wait(60), "the move went on unwatched"
        asked = job.stop_asked_at - t_closed
        # the dead-man's time after the last look, not three times that (a loaded machine: 0.5 s slack)
        assert deadman - 0.1 <= asked <= deadman + 0.5, asked
        assert stops.first is not None and stops.first - job.stop_asked_at < 0.2
        assert "no live view watched the move" in job.stop_reason and job.stopped_by == "station"
        d = app.state.station.service.detail(sid)
        assert d["execution"]["completed"] is False and d["outcome"] == "stopped"
    events = _stop_events(records, sid)
    assert events and all(actor == "station" for actor, _ in events), events


def test_a_stop_by_the_controller_itself_names_the_controller(limits_cell, tmp_path):
    """The virtual controller's own supervision stops a stalled axis: the stop's event
    names "controller", not whoever approved the move."""
    from test_session_loop import START, _run, _setup

    from wingalign.session.connect import SimSettings
    from wingalign.session.recorder import DatabaseRecorder
    from wingalign.session.records import open_records

    rec = open_records(tmp_path / "w.db")
    sim = SimSettings(seed=3, start_posture=START, faults=("P2.z:stall@1s",))
    out, _ = _run(limits_cell, sim, DatabaseRecorder(rec), setup=_setup(limits_cell))
    assert out.outcome == "stopped", out.reason
    with rec.session() as s:
        ev = s.scalars(select(m.Event).where(m.Event.kind == "stop")).all()
        ex = s.scalars(select(m.Execution).order_by(m.Execution.id)).all()
    stopped = [e for e in ex if not e.completed]
    assert stopped and stopped[-1].stop_reason and not stopped[-1].stop_reason.startswith("client:"), [(e.stop_reason, e.completed) for e in ex]
    assert ev and [e.actor for e in ev] == ["controller"] * len(ev), [(e.actor, e.detail) for e in ev]
    rec.close()
