"""The records on a real PostgreSQL 15 server (the ``pg`` fixture, tests/pgserver.py): the
same models and migrations as SQLite, the files' bytes in the database, several stations
on one database at once, one running session per cell, kill -9 and --resume, verify."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from paths import REPO
from sqlalchemy import text

from wingalign.model.errors import InputError
from wingalign.session.connect import parse_db
from wingalign.session.records import RecordsError, open_records

CELL = REPO / "cells" / "paper-2009-limits.toml"
NOM = REPO / "examples" / "wing-nominal.csv"
EXE = [sys.executable, "-c", "from wingalign.cli import main; main()"]
SIM = ["--sim-start-posture", "3,-2,2.5,0.2 deg,-0.15 deg,0.1 deg", "--duration", "2"]


def run(*args, timeout=300):
    return subprocess.run([*EXE, *map(str, args)], capture_output=True, text=True, timeout=timeout)


def align_args(cell, db, *extra, duration="2"):
    sim = [*SIM[:-1], duration]  # SIM ends with the move's duration
    return [*EXE, "align", str(cell), "--nominal", str(NOM), "--target-posture", "0,0,0,0,0,0", "--db", db, *sim, *extra]


def sessions(db, *args):
    r = run("sessions", *args, "--db", db)
    return r, (json.loads(r.stdout) if "--json" in args and r.stdout.strip() else None)


def other_cell(tmp_path, name):
    """The paper's cell under another name (another cell of the plant)."""
    p = tmp_path / f"{name}.toml"
    p.write_text(CELL.read_text().replace('name = "paper-2009-limits"', f'name = "{name}"', 1))
    return p


@pytest.mark.parametrize("given, backend, shown", [
    ("w.db", "sqlite", "w.db"), ("sqlite:///rel/w.db", "sqlite", "rel/w.db"), ("sqlite:////abs/w.db", "sqlite", "/abs/w.db"),
    ("postgresql://ann@db.plant:5432/records", "postgresql", "postgresql://ann@db.plant:5432/records"),
    ("postgres://ann:secret@db/records", "postgresql", "postgresql://ann:***@db/records"),
    ("postgresql+psycopg://ann@db/records", "postgresql", "postgresql://ann@db/records")])
def test_db_urls_and_paths(given, backend, shown):
    t = parse_db(given)
    assert (t.backend, t.shown) == (backend, shown)
    assert (t.path is None) == (backend == "postgresql")
    if backend == "postgresql":
        assert t.url.startswith("postgresql+psycopg://")


@pytest.mark.parametrize("given, words", [("sqlite://", "not in memory"), ("sqlite:///:memory:", "not in memory"),
                                          ("mysql://x@h/db", "'mysql' is not supported"), ("postgresql://ann@h", "name the database"),
                                          ("postgresql://u@h:port/db", "not a database URL")])
def test_bad_db_values_are_refused_by_name(given, words):
    with pytest.raises(InputError, match=words):
        parse_db(given)


def test_a_sqlite_url_opens_the_file_it_names(tmp_path):
    r = run("users", "list", "--db", f"sqlite:///{tmp_path}/u.db", "--json")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "u.db").is_file() and json.loads(r.stdout)["users"] == []


def test_migrations_make_the_models_schema_and_files_live_in_the_database(pg):
    from alembic.autogenerate import compare_metadata
    from alembic.runtime.migration import MigrationContext

    from wingalign.session import models as m

    url = pg.new_database()
    with open_records(url) as rec:
        with rec.engine.connect() as conn:
            assert compare_metadata(MigrationContext.configure(conn), m.Base.metadata) == []
        assert rec.in_database and rec.url == url
        with rec.session() as s, s.begin():
            f = rec.store_bytes(s, b"name,x,y,z\nA,1,2,3\n", "../../etc/raw.csv", kind="raw_measurement", session_id=None)
        assert f.path == "shared/raw.csv"
        rows = rec.verify()
        assert [r["ok"] for r in rows] == [True]
        with rec.engine.begin() as conn:  # a changed byte in the store is found
            conn.execute(text("UPDATE file_blobs SET data = :d"), {"d": b"name,x,y,z\nA,1,2,4\n"})
        assert [r["problem"] for r in rec.verify()] == ["SHA-256 differs (the file was changed)"]
        with rec.engine.begin() as conn:
            conn.execute(text("DELETE FROM file_blobs"))
        assert [r["problem"] for r in rec.verify()] == ["missing"]
    # opened again (a second station): migrated already, opens as it is
    with open_records(url) as rec:
        assert len(rec.verify()) == 1


def test_an_unreachable_server_is_a_clear_error(pg):
    with pytest.raises(RecordsError, match="not reachable"):
        open_records(f"postgresql://postgres@127.0.0.1:{pg.port}/no_such_db", busy_timeout=3)


def test_one_cell_one_running_session_held_by_the_live_connection(pg):
    from wingalign.session.hold import CellBusy
    from wingalign.session.recorder import DatabaseRecorder

    url = pg.new_database()
    info = _info("left-wing")
    with open_records(url) as a, open_records(url) as b:
        ra, rb = DatabaseRecorder(a), DatabaseRecorder(b)
        sid = ra.begin_session(info)
        with pytest.raises(CellBusy, match=f"session {sid} is running"):
            rb.begin_session(info)
        other = rb.begin_session({**info, "cell_name": "right-wing"})  # another cell runs beside it
        rb.end_session("stopped", "test", 1)
        # the owner's connection is cut (as a killed process's, or a network's): the server frees the cell
        def cut(hold):
            pid = hold.conn.execute(text("SELECT pg_backend_pid()")).scalar()
            with b.engine.connect() as c:
                assert c.execute(text("SELECT pg_terminate_backend(:p)"), {"p": pid}).scalar()

        cut(ra.hold)
        ra.event("reconnected", "ann")  # no one took the cell: the owner takes it again and goes on
        cut(ra.hold)
        sid2 = rb.begin_session(info)  # the cell taken by another station: the stale running row closed as interrupted
        with pytest.raises(RecordsError, match="another process holds the cell now"):
            ra.event("x", "ann")  # the owner that lost its cell records nothing more
        with a.session() as s:
            from wingalign.session.models import Session

            states = {r.id: r.outcome for r in s.query(Session)}
        assert states == {sid: "interrupted", other: "stopped", sid2: "running"}
        with pytest.raises(CellBusy):  # nor can the interrupted one be resumed while the cell runs
            DatabaseRecorder(a).resume_session(sid, "ann")
        rb.end_session("stopped", "test", 1)
        DatabaseRecorder(a).resume_session(sid, "ann")


def test_a_hold_belongs_to_its_database(pg):
    """Two databases on one server (two plants, or tests) each have their own cells: the
    same cell name held in one neither blocks nor keeps alive a session in the other."""
    from wingalign.session.models import Session
    from wingalign.session.records import owner_alive
    from wingalign.session.recorder import DatabaseRecorder

    with open_records(pg.new_database()) as a, open_records(pg.new_database()) as b:
        ra, rb = DatabaseRecorder(a), DatabaseRecorder(b)
        sid = ra.begin_session(_info("left-wing"))
        sidb = rb.begin_session(_info("left-wing"))  # another database: not refused
        ra.hold.release()  # a's owner gone (its lock with it), b's holder of the same key alive
        ra.hold = None
        with a.session() as s:
            assert not owner_alive(a, s.get(Session, sid))
        with b.session() as s:
            assert owner_alive(b, s.get(Session, sidb))
        rb.end_session("stopped", "test", 1)


def _info(cell):
    return dict(cell_name=cell, cell_source=None, cell_text="", cell_sha256="0" * 64, software_version="t", operator="ann",
                target=[0] * 6, tolerance={}, max_iterations=3, nominal={}, tracker="sim", controller="sim", settings={})


def test_a_database_briefly_away_is_waited_for_and_the_cell_held_again(pg):
    import threading

    from wingalign.session.models import Event
    from wingalign.session.records import owner_alive
    from wingalign.session.recorder import DatabaseRecorder

    url = pg.new_database()
    with open_records(url, busy_timeout=5) as rec:
        r = DatabaseRecorder(rec)
        sid = r.begin_session(_info("tail-plane"))
        t = threading.Thread(target=pg.restart, args=(2.0,))
        t.start()
        time.sleep(0.5)  # the server is going down, or down
        r.event("during_outage", "ann")  # waits for the server, takes the cell again, records
        t.join(timeout=120)
        with rec.session() as s:
            assert [e.kind for e in s.query(Event).filter(Event.session_id == sid)] == ["session_start", "during_outage"]
            from wingalign.session.models import Session

            assert owner_alive(rec, s.get(Session, sid))  # held again, by the new connection
        # away longer than the recorder waits: the session stops there, recording nothing more
        r.outage_wait = 1.0
        t = threading.Thread(target=pg.restart, args=(4.0,))
        t.start()
        time.sleep(0.5)
        with pytest.raises(RecordsError, match="unreachable for 1 s"):
            r.event("lost", "ann")
        t.join(timeout=120)
        with rec.session() as s:
            assert "lost" not in [e.kind for e in s.query(Event)]


def _wait_for(db, sql, timeout=120.0):
    import psycopg

    dsn = db
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            with psycopg.connect(dsn) as c:
                if c.execute(sql).fetchone()[0]:
                    return
        except psycopg.Error:  # the tables are being made
            pass
        time.sleep(0.1)
    raise AssertionError(f"{db}: {sql} never true within {timeout} s")


def test_two_stations_at_once_a_killed_one_resumes_and_verify_passes(pg, tmp_path):
    db = pg.new_database()
    left, right = other_cell(tmp_path, "left-wing"), other_cell(tmp_path, "right-wing")
    # station 1 (left wing) runs at the pace of the real move; station 2 (right wing) beside it
    # (its moves take 8 s of wall time: the kill below lands inside one, however loaded the machine)
    p1 = subprocess.Popen(align_args(left, db, "--sim-speed", "1", "--sim-seed", "1", duration="8"), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, cwd=tmp_path)
    try:
        _wait_for(db, "SELECT count(*) FROM sessions")
        # station 1 frozen while the refusal is checked (its connection, and with it its hold,
        # alive; PostgreSQL's readers never wait for a writer): no race with its session's end
        p1.send_signal(signal.SIGSTOP)
        p2 = subprocess.Popen(align_args(right, db, "--sim-seed", "2"), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, cwd=tmp_path)
        # the left wing's cell is taken: a second session of it is refused, by the database
        r = subprocess.run(align_args(left, db, "--sim-seed", "3"), capture_output=True, text=True, timeout=300, cwd=tmp_path)
        assert r.returncode == 2 and "session 1 is running" in r.stderr and "Traceback" not in r.stderr, r.stderr
        p1.send_signal(signal.SIGCONT)
        # kill -9 station 1 in the middle of its move
        _wait_for(db, "SELECT count(*) FROM executions e JOIN iterations i ON i.id = e.iteration_id "
                      "JOIN sessions s ON s.id = i.session_id WHERE e.ended_at IS NULL AND s.cell_name = 'left-wing'")
        p1.send_signal(signal.SIGKILL)
        p1.wait(timeout=30)
        out2, err2 = p2.communicate(timeout=300)
        assert p2.returncode == 0, err2
    finally:
        p1.kill()
    _, lst = sessions(db, "list", "--virtual", "--json")
    assert {(s["cell"], s["outcome"]) for s in lst["sessions"]} == {("left-wing", "interrupted"), ("right-wing", "in_tolerance")}
    r, v = sessions(db, "verify", "--json")
    assert r.returncode == 0 and v["ok"], v
    sid = next(s["id"] for s in lst["sessions"] if s["cell"] == "left-wing")
    r = subprocess.run([*EXE, "align", "--db", db, "--resume", str(sid)], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    _, d = sessions(db, "show", str(sid), "--json")
    assert d["outcome"] == "in_tolerance" and d["resumed"] == 1
    kinds = sorted(f["kind"] for f in d["files"])
    assert "feedback" in kinds and "raw_measurement" in kinds and "journal" in kinds, kinds
    r, v = sessions(db, "verify", "--json")
    assert r.returncode == 0 and v["ok"] and v["files"] >= 6, v
    out = tmp_path / "export"
    r = run("sessions", "export", sid, "--out", out, "--db", db)
    assert r.returncode == 0, r.stderr
    assert len(list((out / "files").iterdir())) == len(d["files"])


def test_users_and_the_station_on_postgresql(pg):
    import http.cookiejar
    import urllib.request

    db = pg.new_database()
    r = subprocess.run([*EXE, "users", "add", "anna", "--role", "operator", "--db", db, "--password-stdin"], input="s3cret-pass\n",
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    r = run("users", "list", "--db", db, "--json")
    assert [u["name"] for u in json.loads(r.stdout)["users"]] == ["anna"] and json.loads(r.stdout)["db"] == db
    p = subprocess.Popen([*EXE, "serve", "--db", db, "--port", "0", "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        listening = json.loads(p.stdout.readline())
        assert listening["event"] == "listening" and listening["db"] == db
        base = listening["url"]
        opener = urllib.request.build_opener(urllib.request.HTTPCookieProcessor(http.cookiejar.CookieJar()))
        req = urllib.request.Request(base + "api/login", data=json.dumps({"user": "anna", "password": "s3cret-pass"}).encode(),
                                     headers={"content-type": "application/json"})
        with opener.open(req, timeout=30) as resp:
            assert resp.status == 200
        with opener.open(base + "api/sessions", timeout=30) as resp:
            assert resp.status == 200 and json.loads(resp.read()) is not None
    finally:
        p.send_signal(signal.SIGINT)
        p.communicate(timeout=30)
    assert p.returncode == 0


def test_bad_or_unreachable_db_on_the_command_line_exits_2_naming_it(pg, tmp_path):
    r = run("sessions", "list", "--db", f"postgresql://postgres:hunter2@127.0.0.1:{pg.port}/no_such_db")
    assert r.returncode == 2 and "not reachable" in r.stderr and "no_such_db" in r.stderr, r.stderr
    assert "hunter2" not in r.stderr and "Traceback" not in r.stderr  # the password masked
    r = subprocess.run(align_args(CELL, "mysql://u@h/db"), capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert r.returncode == 2 and "'mysql' is not supported" in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert list(tmp_path.iterdir()) == []  # nothing written


# ---------------------------------------------------------------------------
# two stations on one PostgreSQL server
# ---------------------------------------------------------------------------

def _station(url, cells, seed):
    """A station app on its own records connection to ``url`` (as a second station host
    would open it), offering ``cells``; the virtual cell fast and watched generously."""
    from wingalign.station.app import create_app
    from wingalign.station.settings import StationSettings

    records = open_records(url)
    return records, create_app(records, StationSettings(cells=cells, speed=50.0, deadman=60.0, start_grace=60.0,
                                                        virtual_seed=seed))


def _logged_in(base, role):
    import httpx
    from station_kit import PASSWORD

    c = httpx.Client(base_url=base, timeout=120)
    r = c.post("/api/login", json={"user": role, "password": PASSWORD[role]})
    assert r.status_code == 200, r.text
    return c, {"X-CSRF-Token": r.json()["csrf"]}


def _new(c, h, cell):
    from station_kit import example_files

    form = {"cell": cell, "x": "0", "y": "0", "z": "0", "phi": "0", "theta": "0", "psi": "0", "tolerance": "0.2"}
    return c.post("/api/sessions", headers=h, data=form, files=example_files())


def _add_users(url):
    from station_kit import PASSWORD, ROLES

    from wingalign.station import users as us

    with open_records(url) as rec:
        for role in ROLES:
            us.add_user(rec, role, role, PASSWORD[role], actor="test")


def test_two_station_servers_run_sessions_at_once_one_cell_one_session(pg, tmp_path, monkeypatch):
    """Two stations (each its app on its own port, its own connections) on one PostgreSQL
    database: a session on each cell at once, moves running side by side; a second session
    of a cell held by the other station is refused naming it; both end in tolerance, the
    holds released; `sessions verify` passes on the server."""
    import threading

    from station_kit import serving

    monkeypatch.chdir(tmp_path)  # the stations' journals of moves in progress: ./wingalign-files
    db = pg.new_database()
    _add_users(db)
    left, right = other_cell(tmp_path, "left-wing"), other_cell(tmp_path, "right-wing")
    rec1, app1 = _station(db, {"left-wing": left}, 1)
    rec2, app2 = _station(db, {"right-wing": right, "left-wing": left}, 2)
    try:
        with serving(app1) as base1, serving(app2) as base2:
            (e1, h1), (e2, h2) = _logged_in(base1, "engineer"), _logged_in(base2, "engineer")
            (o1, g1), (o2, g2) = _logged_in(base1, "operator"), _logged_in(base2, "operator")
            r = _new(e1, h1, "left-wing")
            assert r.status_code == 201, r.text
            s1 = r.json()["id"]
            r = _new(e2, h2, "left-wing")  # station 2, the cell station 1 runs: refused by the database
            assert r.status_code == 409 and f"cell 'left-wing': session {s1} is running" in r.json()["detail"], r.text
            r = _new(e2, h2, "right-wing")
            assert r.status_code == 201, r.text
            s2 = r.json()["id"]
            _, lst = sessions(db, "list", "--virtual", "--json")
            assert {(s["id"], s["outcome"]) for s in lst["sessions"]} == {(s1, "running"), (s2, "running")}

            def drive(e, h, o, g, sid, out):
                for _ in range(6):  # approve, execute (watched live to its end), until the session ends
                    if e.get(f"/api/sessions/{sid}").json()["state"] != "awaiting_approval":
                        break
                    assert e.post(f"/api/sessions/{sid}/approve", headers=h).status_code == 200
                    assert o.post(f"/api/sessions/{sid}/execute", headers=g).status_code == 202
                    with o.stream("GET", f"/api/sessions/{sid}/live") as live:
                        for line in live.iter_lines():
                            if line.startswith("event: done"):
                                break
                    deadline = time.monotonic() + 120
                    while e.get(f"/api/sessions/{sid}").json()["state"] in ("moving", "approved"):
                        assert time.monotonic() < deadline, "the move did not end"
                        time.sleep(0.1)
                out[sid] = e.get(f"/api/sessions/{sid}").json()["outcome"]

            done: dict = {}
            threads = [threading.Thread(target=drive, args=(e1, h1, o1, g1, s1, done)),
                       threading.Thread(target=drive, args=(e2, h2, o2, g2, s2, done))]
            for t in threads:
                t.start()
            for t in threads:
                t.join(timeout=600)
            assert done == {s1: "in_tolerance", s2: "in_tolerance"}, done
            with rec1.session() as s:
                from wingalign.session.models import Session

                assert [r.cell_hold for r in s.query(Session)] == [None, None]  # released at their ends
            r = _new(e2, h2, "left-wing")  # the cell is free again, for any station
            assert r.status_code == 201, r.text
    finally:
        for app in (app1, app2):
            app.state.station.moves.shutdown()
        rec1.close()
        rec2.close()
    r, v = sessions(db, "verify", "--json")
    assert r.returncode == 0 and v["ok"], v


def test_a_station_killed_with_its_session_waiting_leaves_it_to_resume(pg, tmp_path):
    """`wingalign serve` on PostgreSQL, a session waiting for approval, the station killed
    with kill -9: the database let its hold go with its connection, the session shows as
    interrupted, `align --resume` takes the cell and continues it to its end."""
    db = pg.new_database()
    _add_users(db)
    left = other_cell(tmp_path, "left-wing")
    p = subprocess.Popen([*EXE, "serve", "--db", db, "--port", "0", "--json", "--cell", f"left-wing={left}", "--seed", "1"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=tmp_path)
    try:
        base = json.loads(p.stdout.readline())["url"]
        e, h = _logged_in(base, "engineer")
        r = _new(e, h, "left-wing")
        assert r.status_code == 201, r.text
        sid = r.json()["id"]
        r = subprocess.run(align_args(left, db, "--sim-seed", "3"), capture_output=True, text=True, timeout=300, cwd=tmp_path)
        assert r.returncode == 2 and f"cell 'left-wing': session {sid} is running" in r.stderr, r.stderr  # the station holds it
        p.send_signal(signal.SIGKILL)
        p.wait(timeout=30)
    finally:
        p.kill()
    # the server ends the dead station's connections as it reads their end of file: its hold goes with them
    _wait_for(db, "SELECT count(*) = 0 FROM pg_locks WHERE locktype = 'advisory' AND database = "
              "(SELECT oid FROM pg_database WHERE datname = current_database())", timeout=60)
    _, lst = sessions(db, "list", "--virtual", "--json")
    assert [(s["id"], s["outcome"]) for s in lst["sessions"]] == [(sid, "interrupted")]
    r = subprocess.run([*EXE, "align", "--db", db, "--resume", str(sid)], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    _, d = sessions(db, "show", str(sid), "--json")
    assert d["outcome"] == "in_tolerance" and d["resumed"] == 1
    r, v = sessions(db, "verify", "--json")
    assert r.returncode == 0 and v["ok"], v
