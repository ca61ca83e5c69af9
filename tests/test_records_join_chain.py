"""The join's records in the hash chain (issue 25): the mating part's fits and their key
characteristics are linked like every other recorded row, so ``sessions verify`` names a
key characteristic edited with raw SQL in a real SQLite file; migration 0010 links the
join rows recorded before it; and an old database (0003, with records) upgrades through
head with every chain verifying (each migration links the tables it was written for,
from its own frozen list)."""
from __future__ import annotations

import contextlib
import json
import os
import shutil
import sqlite3
import subprocess
import sys

import pytest
from paths import REPO

from test_join_session import _session
from wingalign.session import chain
from wingalign.session.models import Base
from wingalign.session.recorder import DatabaseRecorder
from wingalign.session.records import _alembic_config, head_revision, open_records

JOIN_TABLES = ("mating_fits", "key_characteristics")


def _cli(*args):
    env = {**os.environ, "PYTHONPATH": str(REPO / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")}
    return subprocess.run([sys.executable, "-m", "wingalign", *map(str, args)], capture_output=True, text=True, timeout=120,
                          env=env)


def _verify(db):
    r = _cli("sessions", "verify", "--db", db, "--json")
    return r, (json.loads(r.stdout) if r.stdout.strip() else None)


def _sql(db, *statements):
    with contextlib.closing(sqlite3.connect(db)) as c:
        rows = [c.execute(st).fetchall() for st in statements]
        c.commit()
    return rows


def _count(db, sql):
    return _sql(db, sql)[0][0][0]


def _downgrade(db, revision):
    from alembic import command

    from sqlalchemy import create_engine

    engine = create_engine(f"sqlite:///{db}")  # foreign keys off: a table rebuilt by a downgrade cascades nothing
    with engine.begin() as conn:
        command.downgrade(_alembic_config(conn), revision)
    engine.dispose()


@pytest.fixture(scope="module")
def joined_db(limits_cell, tmp_path_factory):
    db = tmp_path_factory.mktemp("join-chain") / "w.db"
    rec = open_records(db)
    out, *_ = _session(limits_cell, DatabaseRecorder(rec))
    rec.close()
    assert out.outcome == "in_tolerance"
    return db


@pytest.fixture
def db(joined_db, tmp_path):
    shutil.copytree(joined_db.parent, tmp_path / "r")  # the database and its files folder
    return tmp_path / "r" / joined_db.name


def test_the_join_tables_are_in_the_chain(db):
    assert set(JOIN_TABLES) <= set(chain.TABLES)
    for t in JOIN_TABLES:
        rows = _count(db, f"SELECT count(*) FROM {t}")
        linked = _count(db, f"SELECT count(DISTINCT row_id) FROM record_links WHERE table_name = '{t}' AND chain = 1")
        assert linked == rows > 0, t
    r, v = _verify(db)
    assert r.returncode == 0 and v["ok"], r.stdout + r.stderr


@pytest.mark.parametrize("edit, table", [
    ("UPDATE key_characteristics SET in_zone = 1, confidence = 0.999 WHERE id = 1", "key_characteristics"),
    ("UPDATE key_characteristics SET deviation = '[0.0, 0.0, 0.0]' WHERE id = 2", "key_characteristics"),
    ("DELETE FROM key_characteristics WHERE id = 3", "key_characteristics"),
    ("UPDATE mating_fits SET objective = 0.1, moved = NULL WHERE id = 1", "mating_fits"),
])
def test_a_tampered_key_characteristic_or_mating_fit_is_named(db, edit, table):
    _sql(db, edit)
    r, v = _verify(db)
    assert r.returncode == 1 and not v["ok"], r.stdout
    broken = next(c for c in v["chains"] if not c["ok"])
    assert broken["chain"] == 1 and broken["problems"][0]["table"] == table
    r = _cli("sessions", "verify", "--db", db)
    assert r.returncode == 1 and "hash chain broken" in r.stderr and f"{table} row" in r.stderr, r.stderr


def test_0010_links_the_join_rows_recorded_before_it(db):
    """A database at 0009 written by the wingalign before the chain covered the join (its
    join rows in no link): verify names them; upgraded (0010), every chain verifies."""
    _downgrade(db, "0009")
    _sql(db, "DELETE FROM record_links")  # the chain as that wingalign made it: without the join's rows
    old = tuple(t for t in chain.TABLES if t not in JOIN_TABLES)
    rec = open_records(db, migrate=False)
    with rec.engine.begin() as conn:
        chain.backfill(conn, Base.metadata.tables, old)
    rec.close()
    assert _count(db, "SELECT count(*) FROM record_links WHERE table_name = 'key_characteristics'") == 0
    r, v = _verify(db)  # the command upgrades first: 0010 links them
    assert r.returncode == 0 and v["ok"], r.stdout + r.stderr
    assert _sql(db, "SELECT version_num FROM alembic_version")[0][0][0] == head_revision()
    n = _count(db, "SELECT count(*) FROM key_characteristics")
    assert _count(db, "SELECT count(*) FROM record_links WHERE table_name = 'key_characteristics'") == n > 0
    _sql(db, "UPDATE key_characteristics SET confidence = 1.0 WHERE id = 1")  # and they are guarded from now on
    r, v = _verify(db)
    assert r.returncode == 1 and next(c for c in v["chains"] if not c["ok"])["problems"][0]["table"] == "key_characteristics"


def test_an_old_database_with_records_upgrades_from_0003_through_head(db):
    """The records taken back to 0003 (no chain, no join tables yet): upgrading runs 0005
    on the tables of its own time (the chain's list of today names tables 0003 has not got)
    and 0010 on the join's; every chain verifies and the old rows are linked."""
    _downgrade(db, "0003")
    tables = {r[0] for r in _sql(db, "SELECT name FROM sqlite_master WHERE type = 'table'")[0]}
    assert "record_links" not in tables and "mating_fits" not in tables
    counts = {t: _count(db, f"SELECT count(*) FROM {t}") for t in ("sessions", "iterations", "measurements", "points", "fits")}
    assert min(counts.values()) > 0, counts
    rec = open_records(db)  # 0005, 0008, 0009, 0010
    chains = rec.verify_chains()
    rec.close()
    assert chains and all(c["ok"] for c in chains), [c["first"] for c in chains if not c["ok"]]
    for t, n in counts.items():
        assert _count(db, f"SELECT count(DISTINCT row_id) FROM record_links WHERE table_name = '{t}'") == n, t
    r, v = _verify(db)
    assert r.returncode == 0 and v["ok"]


def test_on_postgresql_a_tampered_key_characteristic_is_named(limits_cell, pg, tmp_path, monkeypatch):
    """The same chain on a real PostgreSQL server: a join session recorded, a key
    characteristic edited with raw SQL, verify fails naming it."""
    from sqlalchemy import text

    monkeypatch.chdir(tmp_path)  # the session's files folder (wingalign-files) is made here
    url = pg.new_database()
    rec = open_records(url)
    out, *_ = _session(limits_cell, DatabaseRecorder(rec))
    assert out.outcome == "in_tolerance"
    assert all(c["ok"] for c in rec.verify_chains())
    with rec.engine.begin() as conn:
        n = conn.execute(text("SELECT count(*) FROM record_links WHERE table_name = 'key_characteristics'")).scalar()
        assert n == conn.execute(text("SELECT count(*) FROM key_characteristics")).scalar() > 0
        conn.execute(text("UPDATE key_characteristics SET in_zone = true, confidence = 0.999 WHERE id = 1"))
    rec.close()
    r, v = _verify(url)
    assert r.returncode == 1 and not v["ok"], r.stdout + r.stderr
    broken = next(c for c in v["chains"] if not c["ok"])
    assert broken["problems"][0]["table"] == "key_characteristics" and broken["problems"][0]["row_id"] == 1
