"""The session records database: migrations, WAL, files and their hashes, concurrency.

Real SQLite files in tmp_path; the migrated schema is compared with the models by
Alembic's own autogenerate comparison (an independent reading of both).
"""
from __future__ import annotations

import json
import multiprocessing as mp
import sqlite3
import warnings
from pathlib import Path

import pytest
from sqlalchemy import create_engine, select, text
from sqlalchemy.exc import IntegrityError

from wingalign.session import models as m
from wingalign.session.records import RecordsError, head_revision, open_records, upgrade


def _schema_diff(engine):
    from alembic.autogenerate import compare_metadata
    from alembic.migration import MigrationContext

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the expression index lower(name) cannot be reflected by SQLite
        with engine.connect() as conn:
            return compare_metadata(MigrationContext.configure(conn), m.Base.metadata)


def test_open_creates_every_table_in_wal_mode(tmp_path):
    rec = open_records(tmp_path / "w.db")
    with rec.engine.connect() as conn:
        assert conn.exec_driver_sql("PRAGMA journal_mode").scalar() == "wal"
        assert conn.exec_driver_sql("PRAGMA foreign_keys").scalar() == 1
        tables = {r[0] for r in conn.exec_driver_sql("SELECT name FROM sqlite_master WHERE type='table'")}
        version = conn.exec_driver_sql("SELECT version_num FROM alembic_version").scalar()
    assert {"sessions", "iterations", "measurements", "points", "fits", "plans", "executions", "commands",
            "state_changes", "files", "users", "events", "problems"} <= tables
    assert version == head_revision()
    assert _schema_diff(rec.engine) == []  # migrations and models agree
    rec.close()
    rec2 = open_records(tmp_path / "w.db")  # reopening an up-to-date database changes nothing
    assert _schema_diff(rec2.engine) == []


def test_a_database_of_the_first_migration_opens_and_upgrades(tmp_path):
    db = tmp_path / "old.db"
    engine = create_engine(f"sqlite:///{db}")
    upgrade(engine, "0001")  # the database as the first version made it
    with engine.begin() as conn:
        assert "problems" not in {r[0] for r in conn.exec_driver_sql("SELECT name FROM sqlite_master WHERE type='table'")}
        conn.execute(text(
            "INSERT INTO sessions (cell_name, cell_text, cell_sha256, software_version, operator, started_at, outcome, "
            "target, tolerance, max_iterations, nominal, tracker, controller, settings, resumed_count) VALUES "
            "('paper', 'x = 1', 'ab', '0.1.0', 'ann', '2026-01-01 10:00:00', 'in_tolerance', '[0,0,0,0,0,0]', "
            "'{\"position\": 5e-05}', 5, '{}', 'sim', 'sim', '{}', 0)"))
    engine.dispose()
    rec = open_records(db)
    with rec.session() as s:
        row = s.scalars(select(m.Session)).one()
        assert row.operator == "ann" and row.tolerance == {"position": 5e-05}
        assert row.started_at.tzinfo is not None and row.started_at.hour == 10
        s.add(m.Problem(session_id=row.id, at=m.utcnow(), kind="old", message="m", detail={}))
        s.commit()
    with rec.engine.connect() as conn:
        assert conn.exec_driver_sql("SELECT version_num FROM alembic_version").scalar() == head_revision() != "0001"
    assert _schema_diff(rec.engine) == []


def test_a_newer_schema_or_a_foreign_file_is_refused(tmp_path):
    db = tmp_path / "new.db"
    open_records(db).close()
    with sqlite3.connect(db) as conn:
        conn.execute("UPDATE alembic_version SET version_num = '9999'")
    with pytest.raises(RecordsError, match="newer wingalign.*9999"):
        open_records(db)
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"this is not sqlite" * 100)
    with pytest.raises(RecordsError, match="not a wingalign records database"):
        open_records(junk)
    with pytest.raises(RecordsError, match="is a folder"):
        open_records(tmp_path)
    with pytest.raises(RecordsError, match="does not exist"):
        open_records(tmp_path / "nowhere" / "x.db")


def test_files_are_stored_by_path_and_hash_and_verified(tmp_path):
    import hashlib

    rec = open_records(tmp_path / "w.db")
    with rec.session() as s, s.begin():
        f = rec.store_bytes(s, b"name,x,y,z\nA,1,2,3\n", "m.csv", kind="raw_measurement", session_id=None)
        g = rec.store_bytes(s, b"other", "m.csv", kind="raw_measurement", session_id=None)  # same name: not overwritten
    assert f.path != g.path and not f.path.startswith("/")
    assert f.sha256 == hashlib.sha256(b"name,x,y,z\nA,1,2,3\n").hexdigest()
    assert rec.resolve(f.path).read_bytes() == b"name,x,y,z\nA,1,2,3\n"
    assert all(r["ok"] for r in rec.verify())
    rec.resolve(f.path).write_bytes(b"name,x,y,z\nA,1,2,4\n")  # same size, other bytes
    rec.resolve(g.path).unlink()
    bad = {r["id"]: r["problem"] for r in rec.verify() if not r["ok"]}
    assert "SHA-256" in bad[f.id] and bad[g.id] == "missing"


def test_user_names_are_unique_ignoring_case_and_roles_are_checked(tmp_path):
    rec = open_records(tmp_path / "w.db")
    with rec.session() as s, s.begin():
        s.add(m.User(name="Ann", role="operator", password_hash="h", created_at=m.utcnow()))
    with pytest.raises(IntegrityError):
        with rec.session() as s, s.begin():
            s.add(m.User(name="aNN", role="viewer", password_hash="h", created_at=m.utcnow()))
    with pytest.raises(IntegrityError):
        with rec.session() as s, s.begin():
            s.add(m.User(name="bob", role="superuser", password_hash="h", created_at=m.utcnow()))
    with rec.session() as s, s.begin():
        s.add(m.Event(at=m.utcnow(), actor="Ann", kind="user_add", session_id=None, detail={"name": "bob"}))
    with rec.session() as s:
        assert [e.detail for e in s.scalars(select(m.Event))] == [{"name": "bob"}]


def test_naive_times_are_refused(tmp_path):
    import datetime as dt

    rec = open_records(tmp_path / "w.db")
    with pytest.raises(Exception, match="naive datetime"):
        with rec.session() as s, s.begin():
            s.add(m.Event(at=dt.datetime.now(), actor="a", kind="k", detail={}))


def _open_and_write(db, n, q):
    try:
        from wingalign.session.records import open_records as o

        rec = o(db)
        for i in range(n):
            with rec.session() as s, s.begin():
                s.add(m.Event(at=m.utcnow(), actor=f"p{mp.current_process().pid}", kind="tick", detail={"i": i}))
        q.put("ok")
    except Exception as exc:  # pragma: no cover - reported to the parent
        q.put(repr(exc))


def test_processes_opening_and_writing_a_new_database_at_once(tmp_path):
    db = str(tmp_path / "shared.db")
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    procs = [ctx.Process(target=_open_and_write, args=(db, 40, q)) for _ in range(3)]
    for p in procs:
        p.start()
    results = [q.get(timeout=120) for _ in procs]
    for p in procs:
        p.join(timeout=30)
    assert results == ["ok"] * 3
    with sqlite3.connect(db) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        rows = conn.execute("SELECT actor, detail FROM events").fetchall()
    assert len(rows) == 120
    by = {}
    for actor, detail in rows:
        by.setdefault(actor, []).append(json.loads(detail)["i"])
    assert sorted(map(sorted, by.values())) == [list(range(40))] * 3


@pytest.mark.parametrize("name, stored", [
    ("../../etc/passwd", "passwd"), ("..", "file"), ("", "file"), ("/abs/x.csv", "x.csv"), ("a\\b\\..\\c.csv", "c.csv"),
    (".hidden", "hidden"), ("m <script>.csv", "m_script_.csv"), ("x" * 300 + ".csv", "x" * 96 + ".csv"),
])
def test_a_stored_file_stays_in_the_records_folder_whatever_its_given_name(tmp_path, name, stored):
    rec = open_records(tmp_path / "w.db")
    with rec.session() as s, s.begin():
        f = rec.store_bytes(s, b"data", name, kind="raw_measurement", session_id=None)
    path = rec.resolve(f.path).resolve()
    assert path.name == stored and path.read_bytes() == b"data"
    assert path.is_relative_to((tmp_path).resolve()) and ".." not in Path(f.path).parts
    assert not (tmp_path.parent / "etc").exists()
