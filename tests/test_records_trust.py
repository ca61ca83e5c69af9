"""Records you can trust (issue 21): our database recognised and another program's
refused untouched, migrations in one transaction, a full disk and a read-only database
named (exit 2), and the hash chain of every recorded row, which ``sessions verify``
recomputes, naming the first broken link.

A full disk is made two ways: a small tmpfs really filled (as root, the suite's machine)
and SQLite's ``max_page_count`` (anywhere). A read-only database: a tmpfs remounted
read-only (root), else a file without write permission.
"""
from __future__ import annotations

import contextlib
import hashlib
import json
import os
import sqlite3
import subprocess
import sys

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from paths import REPO
from test_session_recorder import _steps
from wingalign.session import chain
from wingalign.session import records as R
from wingalign.session.recorder import DatabaseRecorder
from wingalign.session.records import APPLICATION_ID, RecordsError, open_records

WINGALIGN = [sys.executable, "-m", "wingalign"]


def _env():
    return {**os.environ, "PYTHONPATH": str(REPO / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")}


def _cli(*args, stdin=None):
    return subprocess.run([*WINGALIGN, *map(str, args)], capture_output=True, text=True, timeout=120, env=_env(), input=stdin)


@pytest.fixture
def recorded(tmp_path):
    db = tmp_path / "w.db"
    rec = open_records(db)
    sid, _ = _steps(DatabaseRecorder(rec))
    rec.close()
    return db, sid


def _verify(db, *extra):
    r = _cli("sessions", "verify", "--db", db, "--json", *extra)
    return r, (json.loads(r.stdout) if r.stdout.strip() else None)


def _sql(db, *statements):
    with contextlib.closing(sqlite3.connect(db)) as c:
        for st in statements:
            c.execute(st)
        c.commit()


# -- the chain ---------------------------------------------------------------------------

def test_a_recorded_session_is_chained_row_by_row_and_verifies(recorded):
    db, sid = recorded
    r, v = _verify(db)
    assert r.returncode == 0 and v["ok"], r.stdout + r.stderr
    ch = {c["chain"]: c for c in v["chains"]}
    with contextlib.closing(sqlite3.connect(db)) as c:
        tables = {t: c.execute(f"SELECT count(*) FROM {t}").fetchone()[0] for t in chain.TABLES}
        linked = dict(c.execute("SELECT table_name, count(DISTINCT row_id) FROM record_links WHERE chain = ? GROUP BY table_name",
                                (sid,)).fetchall())
    # every row of the session is in its chain: sessions, iterations, measurements, points,
    # fits, plans, executions, commands, state changes, problems, files, events
    for t in ("sessions", "iterations", "measurements", "points", "fits", "plans", "executions", "commands", "state_changes",
              "problems", "files", "events"):
        assert linked.get(t) == tables[t] > 0, (t, linked, tables)
    assert ch[sid]["links"] > sum(tables[t] for t in linked)  # a changed row (the session's steps) is linked again
    r = _cli("sessions", "verify", "--db", db, "--session", sid)
    assert r.returncode == 0 and f"chain {sid}: " in r.stdout and ch[sid]["head"] in r.stdout


@pytest.mark.parametrize("edit, table", [
    ("UPDATE sessions SET outcome = 'in_tolerance', exit_code = 0 WHERE outcome = 'in_tolerance'", None),  # no change: passes
    ("UPDATE sessions SET outcome = 'not_reached'", "sessions"),
    ("UPDATE fits SET deviation_max = deviation_max / 2", "fits"),
    ("UPDATE iterations SET deviation_max = 1e-6", "iterations"),
    ("UPDATE points SET x = x + 1e-9 WHERE id = 3", "points"),
    ("UPDATE events SET actor = 'mallory' WHERE kind = 'approve'", "events"),
    ("UPDATE plans SET verdict = 'go', approved_by = 'bob'", "plans"),
    ("DELETE FROM problems", "problems"),
    ("INSERT INTO events (at, actor, kind, session_id, detail) VALUES ('2026-01-01 00:00:00', 'x', 'approve', 1, '{}')", "events"),
])
def test_an_edited_row_breaks_the_chain_at_its_link(recorded, edit, table):
    db, sid = recorded
    _sql(db, edit)
    r, v = _verify(db)
    if table is None:
        assert r.returncode == 0 and v["ok"]
        return
    assert r.returncode == 1 and not v["ok"] and v["verdict"]["label"] == "NO-GO", r.stdout
    broken = next(c for c in v["chains"] if not c["ok"])
    assert broken["chain"] == sid and broken["problems"][0]["table"] == table
    assert f"broken at link {broken['problems'][0]['seq']}" in broken["first"] or "broken at no link" in broken["first"]
    assert broken["first"] in v["verdict"]["reasons"][0]
    r = _cli("sessions", "verify", "--db", db)
    assert r.returncode == 1 and "hash chain broken" in r.stderr and f"{table} row" in r.stderr


def test_a_rewritten_series_file_with_its_hash_updated_is_caught(recorded):
    db, sid = recorded
    with contextlib.closing(sqlite3.connect(db)) as c:
        fid, rel = c.execute("SELECT id, path FROM files WHERE kind = 'feedback'").fetchone()
    p = db.parent / rel
    t = pq.read_table(p)
    pq.write_table(t.set_column(0, t.column_names[0], pa.array([0.0] * t.num_rows)), p)  # the series rewritten
    data = p.read_bytes()
    _sql(db, f"UPDATE files SET sha256 = '{hashlib.sha256(data).hexdigest()}', size = {len(data)} WHERE id = {fid}")
    r, v = _verify(db)
    assert v["files"] and not v["problems"]  # the file matches its (updated) hash row...
    assert r.returncode == 1 and not v["ok"]  # ...but that row is in the chain
    broken = next(c for c in v["chains"] if not c["ok"])
    assert broken["problems"][0]["table"] == "files" and broken["problems"][0]["row_id"] == fid


def test_an_edited_or_removed_link_is_named(recorded):
    db, sid = recorded
    # the edited row's link made to match it: the link's own hash no longer does
    _sql(db, "UPDATE sessions SET outcome = 'not_reached'")
    with contextlib.closing(sqlite3.connect(db)) as c:
        c.row_factory = sqlite3.Row
        row = {k: v for k, v in dict(c.execute("SELECT * FROM sessions").fetchone()).items()}
    rec = open_records(db)
    with rec.engine.connect() as conn:
        from sqlalchemy import select

        t = R.Base.metadata.tables["sessions"]
        row = dict(conn.execute(select(t)).mappings().one())
        new = chain.row_hash(t, row)
    rec.close()
    with contextlib.closing(sqlite3.connect(db)) as c:
        seq = c.execute("SELECT max(seq) FROM record_links WHERE table_name = 'sessions' AND chain = ?", (sid,)).fetchone()[0]
    _sql(db, f"UPDATE record_links SET row_hash = '{new}' WHERE chain = {sid} AND seq = {seq}")
    r, v = _verify(db)
    broken = next(c for c in v["chains"] if not c["ok"])
    assert r.returncode == 1 and broken["problems"][0]["seq"] == seq and "link was edited" in broken["first"]
    # a link removed from the middle
    _sql(db, f"DELETE FROM record_links WHERE chain = {sid} AND seq = 5")
    r, v = _verify(db)
    broken = next(c for c in v["chains"] if not c["ok"])
    assert broken["problems"][0]["seq"] == 6 and "link 5 is missing" in broken["first"]


def test_verify_of_an_unknown_session_is_exit_2(recorded):
    db, sid = recorded
    r = _cli("sessions", "verify", "--db", db, "--session", 999)
    assert r.returncode == 2 and "999" in r.stderr and "no such session" in r.stderr and "Traceback" not in r.stderr


def test_the_canonical_form_is_defined_not_a_float_repr():
    from sqlalchemy import JSON, Column, Float, Integer, MetaData, Table

    t = Table("x", MetaData(), Column("id", Integer, primary_key=True), Column("v", Float), Column("j", JSON))
    a = chain.canonical(t, {"id": 1, "v": 3, "j": {"b": [0.1, 2], "a": None}})
    b = chain.canonical(t, {"id": 1.0, "v": 3.0, "j": {"a": None, "b": [0.1, 2]}})
    assert a == b  # a Float column's integer is a float; key order does not matter
    doc = json.loads(a)
    assert doc["row"]["v"] == ["f", "0x1.8000000000000p+1"] and ["f", (0.1).hex()] in doc["row"]["j"][1][1][1][1]
    assert chain.canonical(t, {"id": 1, "v": 0.1 + 2e-17}) != chain.canonical(t, {"id": 1, "v": 0.1 + 3e-17}) or 0.1 + 2e-17 == 0.1 + 3e-17
    assert chain.canonical(t, {"id": 1, "j": ["1"]}) != chain.canonical(t, {"id": 1, "j": [1]})  # types tagged
    assert chain.canonical(t, {"id": 1, "v": None}) == chain.canonical(t, {"id": 1})  # NULL columns left out


def test_rows_recorded_before_the_chain_are_linked_by_the_migration(tmp_path):
    from wingalign.session.records import upgrade

    db = tmp_path / "old.db"
    rec = open_records(db, migrate=False)
    upgrade(rec.engine, "0003")
    rec.close()
    rec = open_records(db, migrate=False)  # the chain hook is on, but the table is not there yet: write raw
    _sql(db, "INSERT INTO users (name, role, password_hash, created_at) VALUES ('ann', 'admin', 'h', '2026-01-01 00:00:00')")
    rec.close()
    rec = open_records(db)  # 0005 links the old row
    chains = rec.verify_chains()
    rec.close()
    assert all(c["ok"] for c in chains) and {c["chain"]: c["links"] for c in chains}[0] == 1


# -- recognised, refused untouched ----------------------------------------------------------

def test_our_database_carries_the_application_id(tmp_path):
    db = tmp_path / "w.db"
    open_records(db).close()
    with contextlib.closing(sqlite3.connect(db)) as c:
        assert c.execute("PRAGMA application_id").fetchone()[0] == APPLICATION_ID
        assert c.execute("SELECT version_num FROM alembic_version").fetchone()[0] == R.head_revision()


def test_another_programs_sqlite_file_is_refused_untouched(tmp_path):
    db = tmp_path / "other.db"
    _sql(db, "CREATE TABLE notes (id INTEGER PRIMARY KEY, body TEXT)", "INSERT INTO notes VALUES (1, 'mine')")
    before = db.read_bytes()
    listing = sorted(os.listdir(tmp_path))
    for cmd in (["sessions", "list", "--db", db], ["sessions", "verify", "--db", db],
                ["users", "add", "ann", "--role", "admin", "--db", db, "--password-stdin"]):
        r = _cli(*cmd, stdin="pw-good-long-2026!\n")
        assert r.returncode == 2 and str(db) in r.stderr and "another program's SQLite file" in r.stderr, (cmd, r.stderr)
        assert "Traceback" not in r.stderr
    assert db.read_bytes() == before and sorted(os.listdir(tmp_path)) == listing  # no table, no WAL, nothing added
    # an Alembic database of another program (its own revision) and another application id
    _sql(tmp_path / "alembic.db", "CREATE TABLE alembic_version (version_num VARCHAR(32))", "INSERT INTO alembic_version VALUES ('abc1')",
         "CREATE TABLE sessions (id INTEGER)")
    _sql(tmp_path / "app.db", "PRAGMA application_id = 1234", "CREATE TABLE t (a)")
    for name in ("alembic.db", "app.db"):
        with pytest.raises(RecordsError, match="another program"):
            open_records(tmp_path / name)


# -- one transaction; full disk, read-only ------------------------------------------------

def test_a_first_open_that_fails_on_a_full_disk_leaves_no_file(tmp_path, monkeypatch):
    orig = R._sqlite_pragmas

    def small(conn, record):  # SQLite refuses to grow the file past 12 pages: SQLITE_FULL
        orig(conn, record)
        conn.execute("PRAGMA max_page_count = 12")

    monkeypatch.setattr(R, "_sqlite_pragmas", small)
    db = tmp_path / "w.db"
    with pytest.raises(RecordsError, match=r"w\.db: the disk is full"):
        open_records(db)
    assert not db.exists() and not (tmp_path / "w.db-wal").exists()
    monkeypatch.setattr(R, "_sqlite_pragmas", orig)
    open_records(db).close()  # the next open makes it whole
    assert sqlite3.connect(db).execute("PRAGMA application_id").fetchone()[0] == APPLICATION_ID


def test_a_migration_that_fails_midway_leaves_the_database_as_it_was(tmp_path, monkeypatch):
    """One transaction for every migration: the schema of 0001 stays whole, no 0002 table."""
    from wingalign.session.records import upgrade

    db = tmp_path / "w.db"
    rec = open_records(db, migrate=False)
    upgrade(rec.engine, "0001")
    rec.close()
    before = sorted(r[0] for r in sqlite3.connect(db).execute("SELECT name FROM sqlite_master"))
    from alembic.operations import Operations

    real = Operations.batch_alter_table

    def boom(self, name, *a, **k):
        if name == "plans":  # 0003, after 0002 made its table
            raise OSError("simulated crash in migration 0003")
        return real(self, name, *a, **k)

    monkeypatch.setattr(Operations, "batch_alter_table", boom)
    with pytest.raises(OSError, match="simulated"):
        open_records(db)
    with contextlib.closing(sqlite3.connect(db)) as c:
        assert sorted(r[0] for r in c.execute("SELECT name FROM sqlite_master")) == before
        assert c.execute("SELECT version_num FROM alembic_version").fetchone()[0] == "0001"


def _tmpfs(path, size: str):
    if os.geteuid() != 0:
        return False
    path.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)], capture_output=True)
    return r.returncode == 0


def test_a_full_disk_is_exit_2_naming_the_database(tmp_path):
    mnt = tmp_path / "small"
    if not _tmpfs(mnt, "2m"):
        pytest.skip("a real full disk needs a tmpfs (root); max_page_count is tested above")
    try:
        db = mnt / "w.db"
        assert _cli("users", "add", "ann", "--role", "admin", "--db", db, "--password-stdin", stdin="pw-good-long-2026!\n").returncode == 0
        with open(mnt / "fill", "wb") as fh:  # the disk filled, for real
            with contextlib.suppress(OSError):
                while True:
                    fh.write(b"\0" * 65536)
        r = _cli("users", "add", "bob", "--role", "admin", "--db", db, "--password-stdin", stdin="pw-good-long-2026!\n")
        assert r.returncode == 2 and f"--db {db}: the disk is full" in r.stderr and "Traceback" not in r.stderr, r.stderr
        # on an open database, mid-work: the write refused by name, not an internal error
        (mnt / "fill").unlink()
        rec = open_records(db)
        with open(mnt / "fill", "wb") as fh:
            with contextlib.suppress(OSError):
                while True:
                    fh.write(b"\0" * 65536)
        from wingalign.station import users as us

        with pytest.raises(RecordsError, match="the disk is full"):
            for i in range(200):
                with rec.session() as s, s.begin():
                    us.record_event(s, "test", "note", None, blob="x" * 100_000)
        rec.close()
    finally:
        subprocess.run(["umount", "-l", str(mnt)], capture_output=True)


def test_a_read_only_database_is_exit_2_naming_it(tmp_path):
    mnt = tmp_path / "ro"
    rooted = _tmpfs(mnt, "4m")
    folder = mnt if rooted else tmp_path
    db = folder / "w.db"
    try:
        assert _cli("users", "add", "ann", "--role", "admin", "--db", db, "--password-stdin", stdin="pw-good-long-2026!\n").returncode == 0
        if rooted:
            subprocess.run(["mount", "-o", "remount,ro", str(mnt)], check=True)
        else:
            os.chmod(db, 0o444)
            os.chmod(folder, 0o555)
        for cmd in (["users", "add", "bob", "--role", "admin", "--db", db, "--password-stdin"], ["sessions", "list", "--db", db]):
            r = _cli(*cmd, stdin="pw-good-long-2026!\n")
            assert r.returncode == 2 and f"--db {db}: the database is read-only" in r.stderr and "Traceback" not in r.stderr, r.stderr
    finally:
        if rooted:
            subprocess.run(["umount", "-l", str(mnt)], capture_output=True)
        else:
            os.chmod(folder, 0o755)
