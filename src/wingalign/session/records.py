"""The session records database: open (and migrate), store files, verify.

``open_records(url_or_path)`` opens a SQLite file (a plain path or ``sqlite:///PATH``, made
if missing) or a PostgreSQL database (``postgresql://USER@HOST:PORT/DB``, psycopg 3; see
:func:`wingalign.session.connect.parse_db`), applies the packaged Alembic migrations up to
the newest (no alembic.ini needed; on PostgreSQL under an advisory lock, so stations
starting at once migrate one after the other), and returns :class:`Records`. Both run the
same models and migrations (tests/test_records_postgres.py runs a real PostgreSQL 15).

SQLite is opened in WAL mode with ``synchronous=FULL`` and foreign keys on: a committed
step survives ``kill -9`` (and a power cut), readers never block the writer, and several
processes can write one file (SQLite serialises the writes; each waits up to
``busy_timeout`` seconds for its turn).

Files (the raw tracker files, the Parquet feedback of executions) of a SQLite database live in the folder
``<database stem>-files/`` next to the database and are referenced by their path relative
to the database's folder and their SHA-256. A file is written to a temporary name,
flushed to disk and renamed before its row is committed: a referenced file is always
complete (a crash can leave an unreferenced file behind, never a referenced half file).
On PostgreSQL the bytes of every file are in the database itself (table ``file_blobs``,
committed in the same transaction as the file's row): every station of the plant reaches
them, and ``verify`` hashes them there. Only an execution's journal is written on the
station's disk while the move runs (``files_dir``, default ``./wingalign-files``), and
stored in the database with the execution.
"""
from __future__ import annotations

import contextlib
import hashlib
import os
import re
import socket
import tempfile
from dataclasses import dataclass
from pathlib import Path

from sqlalchemy import create_engine, event, select, text
from sqlalchemy.engine import make_url
from sqlalchemy.orm import sessionmaker

from wingalign.model.errors import InputError
from wingalign.session.models import *  # noqa: F401,F403 - the models are part of this module's API
from wingalign.session.models import Base, File, FileBlob, Session, utcnow

__all__ = ["Records", "RecordsError", "open_records", "sha256_file", "is_alive", "MIGRATIONS", "head_revision",
           "upgrade", "effective_outcome", "verify_verdict", "owner_alive", "cell_key"]

#: the packaged Alembic script location
MIGRATIONS = "wingalign.session:migrations"
#: SQLite's ``PRAGMA application_id`` of a wingalign records file ("WNGA")
APPLICATION_ID = 0x574E4741


class RecordsError(InputError):
    """A database that cannot be opened or used (the command line exits 2)."""


def sha256_file(path) -> str:
    """Hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def is_alive(pid: int | None, host: str | None) -> bool:
    """Whether process ``pid`` runs on this host (a process of another host is taken as alive)."""
    if pid is None:
        return False
    if host and host != socket.gethostname():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def cell_key(name: str) -> int:
    """The advisory-lock key of a cell: a signed 64-bit integer from the SHA-256 of its
    name (two cells sharing a key would only refuse each other: fail-safe)."""
    return int.from_bytes(hashlib.sha256(b"wingalign cell\0" + name.encode("utf-8")).digest()[:8], "big", signed=True)


def lock_ids(key: int) -> dict:
    """pg_locks shows a bigint advisory key as classid (high 32 bits), objid (low 32 bits)."""
    u = key & 0xFFFFFFFFFFFFFFFF
    return {"hi": u >> 32, "lo": u & 0xFFFFFFFF}


def owner_alive(records, row) -> bool:
    """Whether the process of a running session ``row`` is alive (PostgreSQL, a session
    holding its cell: the cell's advisory lock is held by some connection; else its pid on
    its host)."""
    if row.outcome != "running":
        return False
    if records.engine.dialect.name != "postgresql" or row.cell_hold is None:  # a session not holding its cell: its pid
        return is_alive(row.owner_pid, row.owner_host)
    with records.engine.connect() as conn:
        # an advisory lock belongs to its database: another database of the server (another
        # plant's records, a test's) may hold the same cell name's key
        n = conn.execute(text("SELECT COUNT(*) FROM pg_locks WHERE locktype = 'advisory' AND granted "
                              "AND objid = :lo AND classid = :hi "
                              "AND database = (SELECT oid FROM pg_database WHERE datname = current_database())"),
                         lock_ids(cell_key(row.cell_name))).scalar()
    return bool(n)


def effective_outcome(s: Session, records=None) -> str:
    """A session's outcome as shown: "running" whose owner process is gone is "interrupted"
    (with ``records``, asked of the database where it knows: :func:`owner_alive`)."""
    if s.outcome != "running":
        return s.outcome
    if records is not None:
        return "running" if owner_alive(records, s) else "interrupted"
    return "running" if is_alive(s.owner_pid, s.owner_host) else "interrupted"


def _alembic_config(connection):
    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", MIGRATIONS)
    cfg.attributes["connection"] = connection
    return cfg


def head_revision() -> str:
    """The newest migration's revision id."""
    from alembic.script import ScriptDirectory

    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", MIGRATIONS)
    return ScriptDirectory.from_config(cfg).get_current_head()


#: the advisory-lock key migrations run under on PostgreSQL ("wingalig" as a big-endian int)
MIGRATION_LOCK_KEY = int.from_bytes(b"wingalig", "big")


def upgrade(engine, revision: str = "head") -> None:
    """Apply the packaged migrations to ``engine`` up to ``revision``, all in one
    transaction: a failure (a full disk, a crash) leaves the database as it was. SQLite:
    its driver would commit each CREATE by itself, so the transaction is begun by hand
    (BEGIN IMMEDIATE) and the file is marked ours (``PRAGMA application_id``) inside it."""
    from alembic import command

    if engine.dialect.name != "sqlite":  # PostgreSQL: under a transaction-level advisory lock (one migrator at a time)
        with engine.begin() as conn:
            if conn.dialect.name == "postgresql":
                conn.execute(text("SELECT pg_advisory_xact_lock(:k)"), {"k": MIGRATION_LOCK_KEY})
            command.upgrade(_alembic_config(conn), revision)
        return
    with engine.connect() as conn:
        raw = conn.connection.dbapi_connection
        saved = raw.isolation_level
        raw.isolation_level = None  # the driver's own implicit transactions off: ours only
        # foreign keys off while migrating (outside the transaction: a no-op inside one): a
        # migration that rebuilds a table (Alembic's batch mode: copy, DROP, rename) would
        # otherwise cascade the DROP to every row that refers to it (0008 rebuilds
        # iterations: their measurements, fits, plans gone); checked before the commit
        raw.execute("PRAGMA foreign_keys=OFF")
        try:
            with conn.begin():
                conn.exec_driver_sql("BEGIN IMMEDIATE")
                command.upgrade(_alembic_config(conn), revision)
                broken = conn.exec_driver_sql("PRAGMA foreign_key_check").fetchall()
                if broken:
                    raise RuntimeError(f"migrating to {revision} left {len(broken)} rows referring to no row "
                                       f"(first: {broken[0][0]} row {broken[0][1]}): nothing changed")
                conn.exec_driver_sql(f"PRAGMA application_id = {APPLICATION_ID}")
        finally:
            raw.execute("PRAGMA foreign_keys=ON")
            raw.isolation_level = saved


@contextlib.contextmanager
def _migration_lock(db_path: Path | None):
    """An exclusive lock (a ``.lock`` file beside a SQLite database) while migrating, so two
    processes opening a new database at once do not both create it."""
    if db_path is None:
        yield
        return
    import fcntl

    with open(db_path.with_name(db_path.name + ".lock"), "a+") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def _sqlite_pragmas(dbapi_conn, _record):
    cur = dbapi_conn.cursor()
    cur.execute("PRAGMA journal_mode=WAL")
    cur.execute("PRAGMA synchronous=FULL")
    cur.execute("PRAGMA foreign_keys=ON")
    cur.close()


def _engine_for(url_or_path, busy_timeout: float):
    """(engine, database path or None, the URL as shown) for a path or a URL."""
    from wingalign.session.connect import parse_db

    target = parse_db(url_or_path)
    db = target.path
    if target.backend == "sqlite":
        if db.exists() and db.is_dir():
            raise RecordsError(f"--db {target.shown}: is a folder, not a database file")
        if not db.parent.exists():
            raise RecordsError(f"--db {target.shown}: the folder {db.parent} does not exist")
        engine = create_engine(make_url(target.url), connect_args={"timeout": busy_timeout})
        event.listen(engine, "connect", _sqlite_pragmas)
    else:
        # connect_timeout: a station waits this long for the server, then says so; keepalives:
        # the server notices a station whose host died and frees its cell (wingalign.session.hold)
        engine = create_engine(make_url(target.url), pool_pre_ping=True,
                               connect_args={"connect_timeout": max(1, int(busy_timeout)), "keepalives": 1,
                                             "keepalives_idle": 30, "keepalives_interval": 10, "keepalives_count": 3})
    return engine, db, target.shown


@dataclass
class Records:
    """An open records database.

    engine: the SQLAlchemy engine; session(): a new ORM session (``with rec.session() as
    s, s.begin(): ...`` commits at the end of the block); path: the SQLite file (None for
    PostgreSQL); files_dir: the folder of the referenced files (SQLite) or of the journals
    being written (PostgreSQL, whose files are in the database); url: the database as shown
    (a password masked).
    """

    engine: object
    factory: sessionmaker
    path: Path | None
    files_dir: Path
    url: str

    def session(self):
        """A new ORM session (expire_on_commit off: objects stay readable after commit)."""
        return self.factory()

    def close(self) -> None:
        self.engine.dispose()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # -- files ---------------------------------------------------------------------

    @property
    def in_database(self) -> bool:
        """The files' bytes are kept in the database (every backend but SQLite)."""
        return self.path is None

    def _base(self) -> Path:
        return self.path.parent if self.path is not None else self.files_dir.parent

    def resolve(self, rel: str) -> Path:
        """The absolute path of a referenced file (its path is relative to the database's folder)."""
        return self._base() / rel

    def store_bytes(self, s, data: bytes, name: str, *, kind: str, session_id: int | None) -> File:
        """Write ``data`` as a new file under files_dir (temporary name, fsync, rename) and
        add its :class:`File` row to ORM session ``s`` (committed by the caller). In the
        database (:attr:`in_database`): the row and its bytes, in that same transaction."""
        if self.in_database:
            return self._store_blob(s, data, f"{_folder_name(session_id)}/{safe_file_name(name)}",
                                    kind=kind, session_id=session_id)
        folder = self.session_folder(session_id)
        fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
                fh.flush()
                os.fsync(fh.fileno())
            dest = _free_name(folder, name)
            os.replace(tmp, dest)
        except BaseException:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)
            raise
        _fsync_dir(folder)
        row = File(session_id=session_id, kind=kind, path=os.path.relpath(dest, self._base()),
                   sha256=hashlib.sha256(data).hexdigest(), size=len(data), created_at=utcnow())
        s.add(row)
        s.flush()
        return row

    def register_file(self, s, path, *, kind: str, session_id: int | None) -> File:
        """Add the :class:`File` row of an existing file (written completely and closed) to
        ORM session ``s``; it is flushed to disk first."""
        p = Path(path)
        if self.in_database:
            return self._store_blob(s, p.read_bytes(), f"{_folder_name(session_id)}/{p.name}",
                                    kind=kind, session_id=session_id)
        with open(p, "rb") as fh:
            os.fsync(fh.fileno())
        row = File(session_id=session_id, kind=kind, path=os.path.relpath(p, self._base()), sha256=sha256_file(p),
                   size=p.stat().st_size, created_at=utcnow())
        s.add(row)
        s.flush()
        return row

    def _store_blob(self, s, data: bytes, path: str, *, kind: str, session_id: int | None) -> File:
        row = File(session_id=session_id, kind=kind, path=path, sha256=hashlib.sha256(data).hexdigest(), size=len(data),
                   created_at=utcnow())
        s.add(row)
        s.flush()
        s.add(FileBlob(file_id=row.id, data=data))
        s.flush()
        return row

    def read_bytes(self, s, f: File) -> bytes | None:
        """The bytes of file row ``f`` (None when they are missing), read in ORM session ``s``."""
        if self.in_database:
            blob = s.get(FileBlob, f.id)
            return None if blob is None else bytes(blob.data)
        p = self.resolve(f.path)
        return p.read_bytes() if p.is_file() else None

    def session_folder(self, session_id: int | None) -> Path:
        """The folder of a session's files (made if missing)."""
        folder = self.files_dir / _folder_name(session_id)
        folder.mkdir(parents=True, exist_ok=True)
        return folder

    def verify(self, session_id: int | None = None) -> list[dict]:
        """Check every referenced file (of one session, or all): exists and matches its
        SHA-256. Returns [{"id", "path", "kind", "session_id", "ok", "problem"}]."""
        out = []
        with self.session() as s:
            q = select(File).order_by(File.id)
            if session_id is not None:
                q = q.where(File.session_id == session_id)
            for f in s.scalars(q):
                problem = None
                if self.in_database:
                    p = f"{self.url}#{f.path}"
                    data = self.read_bytes(s, f)
                    if data is None:
                        problem = "missing"
                    elif len(data) != f.size or hashlib.sha256(data).hexdigest() != f.sha256:
                        problem = "SHA-256 differs (the file was changed)"
                else:
                    p = self.resolve(f.path)
                    if not p.is_file():
                        problem = "missing"
                    elif p.stat().st_size != f.size or sha256_file(p) != f.sha256:
                        problem = "SHA-256 differs (the file was changed)"
                out.append({"id": f.id, "path": str(p), "kind": f.kind, "session_id": f.session_id, "ok": problem is None,
                            "problem": problem})
        return out

    def verify_chains(self, session_id: int | None = None) -> list[dict]:
        """Recompute the hash chain of one session (RecordsError if there is no such
        session), or of every session and chain 0 (the rows of no session); see
        :func:`wingalign.session.chain.verify_chain` for each dict."""
        from wingalign.session import chain

        tables = Base.metadata.tables
        with self.engine.connect() as conn:
            ids = list(conn.execute(select(Session.id).order_by(Session.id)).scalars())
            if session_id is not None:
                if session_id not in ids:
                    raise RecordsError(f"--session {session_id}: no such session in --db {self.url}"
                                       f" ({'sessions ' + str(ids[0]) + ' to ' + str(ids[-1]) if ids else 'no sessions'})")
                return [chain.verify_chain(conn, tables, session_id)]
            links = tables[chain.LINKS]
            linked = set(conn.execute(select(links.c.chain).distinct()).scalars())
            return [chain.verify_chain(conn, tables, c) for c in sorted({0, *ids, *linked})]


def _folder_name(session_id: int | None) -> str:
    return f"session-{session_id}" if session_id is not None else "shared"


def verify_verdict(rows: list[dict], chains: list[dict] = ()):
    """The verdict (:mod:`wingalign.check.verdict`) of :meth:`Records.verify`'s rows and
    :meth:`Records.verify_chains`' chains: a no-go when any referenced file is missing or
    changed, or a hash chain is broken (its first broken link named); nothing to check
    passes."""
    from wingalign.check.verdict import Finding, combine

    bad = [r for r in rows if not r["ok"]]
    findings = [Finding("records", False, f"{r['path']}: {r['problem']} (session {r['session_id']}, {r['kind']})",
                        {"id": r["id"], "session_id": r["session_id"]}) for r in bad]
    findings += [Finding("records", False, c["first"], {"chain": c["chain"], "problems": len(c["problems"])})
                 for c in chains if not c["ok"]]
    if not bad:
        findings.append(Finding("records", True, f"{len(rows)} referenced file(s) present and matching their SHA-256"))
    if chains and all(c["ok"] for c in chains):
        findings.append(Finding("records", True, f"{len(chains)} hash chain(s), {sum(c['links'] for c in chains)} link(s), "
                                                 "every link and row as recorded"))
    return combine(findings)


_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")


def safe_file_name(name: str | None, default: str = "file") -> str:
    """A name to store a file under, from a name a user or a tool gave: its last path
    component only (no folders, no '..'), characters outside [A-Za-z0-9._-] replaced by
    '_', no leading dot, its last 100 characters (the suffix kept); ``default`` when
    nothing is left."""
    base = re.split(r"[/\\]", str(name or ""))[-1]
    base = _UNSAFE.sub("_", base).lstrip(".")[-100:]
    return base if base.strip("._-") else default


def _free_name(folder: Path, name: str) -> Path:
    dest = folder / safe_file_name(name)
    stem, suffix, i = dest.stem, dest.suffix, 1
    while dest.exists():
        dest = folder / f"{stem}-{i}{suffix}"
        i += 1
    return dest


def _fsync_dir(folder: Path) -> None:
    with contextlib.suppress(OSError):
        fd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def _probe_sqlite(db: Path, where) -> bool:
    """Whether the existing SQLite file ``db`` is ours (True), new/empty (False); a
    RecordsError (nothing written: it is opened read-only) for another program's file."""
    import sqlite3

    if not db.exists() or db.stat().st_size == 0:
        return False
    try:
        conn = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
        try:
            app_id = conn.execute("PRAGMA application_id").fetchone()[0]
            tables = sorted(r[0] for r in conn.execute("SELECT name FROM sqlite_master WHERE type = 'table'"))
            rev = conn.execute("SELECT version_num FROM alembic_version").fetchall() if "alembic_version" in tables else []
        finally:
            conn.close()
    except sqlite3.OperationalError as exc:  # cannot be read here: say why when the storage tells
        why = _storage_problem(db)
        raise RecordsError(f"--db {where}: {why or 'cannot be opened'} ({exc})") from None
    except sqlite3.DatabaseError as exc:
        raise RecordsError(f"--db {where}: not a wingalign records database ({exc}); left untouched") from None
    if app_id == APPLICATION_ID:
        return True
    if app_id == 0 and not tables:
        return False
    known = _known_revisions()
    if app_id == 0 and "sessions" in tables and rev and all(r[0] in known for r in rev):
        return True  # ours, written before the application id (migration 0005 sets it)
    shown = ", ".join(tables[:8]) + (", ..." if len(tables) > 8 else "")
    raise RecordsError(f"--db {where}: not a wingalign records database (another program's SQLite file: application_id "
                       f"{app_id:#x}, tables {shown or 'none'}); refused, left untouched")


def _known_revisions() -> set[str]:
    from alembic.config import Config
    from alembic.script import ScriptDirectory

    cfg = Config()
    cfg.set_main_option("script_location", MIGRATIONS)
    return {r.revision for r in ScriptDirectory.from_config(cfg).walk_revisions()}


#: SQLite's messages of a write that the disk or the file refused
_WRITE_REFUSED = {"database or disk is full": "the disk is full", "readonly database": "the database is read-only",
                  "disk I/O error": "a disk I/O error", "unable to open database file": "the file cannot be opened for writing"}


def _storage_problem(db: Path | None) -> str | None:
    """Why the storage of SQLite file ``db`` refuses writes, if it visibly does: a
    read-only file system, file or folder, or a full disk (under 64 kB free)."""
    if db is None:
        return None
    folder = db.parent if str(db.parent) else Path(".")
    try:
        st = os.statvfs(folder)
    except OSError:
        return None
    if st.f_flag & os.ST_RDONLY:
        return "the database is read-only (its file system is mounted read-only)"
    if (db.exists() and not os.access(db, os.W_OK)) or not os.access(folder, os.W_OK):
        return "the database is read-only (no write permission)"
    if st.f_bavail * st.f_frsize < 65536:
        return "the disk is full"
    return None


def _storage_errors(engine, where, db: Path | None = None) -> None:
    """A full disk, a read-only file, an I/O error on ``engine`` -> RecordsError naming
    the database (the command line's exit 2), never an internal error."""

    @event.listens_for(engine, "handle_error")
    def _named(ctx):
        text = str(ctx.original_exception)
        for key, what in _WRITE_REFUSED.items():
            if key in text:
                what = _storage_problem(db) or what
                raise RecordsError(f"--db {where}: {what} ({text}); nothing more was recorded") from ctx.original_exception


def _remove_new(db: Path) -> None:
    """Remove a database file this process created and failed to migrate (and its WAL,
    shared-memory files): nothing half-made is left behind (the failed migration's
    transaction left it empty; a file another process has meanwhile made is kept)."""
    try:
        if _probe_sqlite(db, db):
            return
    except RecordsError:
        return
    for suffix in ("", "-wal", "-shm", "-journal"):
        with contextlib.suppress(OSError):
            os.unlink(db.with_name(db.name + suffix))


def open_records(url_or_path, *, migrate: bool = True, busy_timeout: float = 60.0) -> Records:
    """Open (create) the records database and bring its schema to the newest migration.

    url_or_path: a file path (SQLite) or an SQLAlchemy URL. busy_timeout: s a writer waits
    for another's transaction (SQLite). Raises RecordsError for a file that is not a
    database or a schema newer than this version knows.
    """
    from sqlalchemy.exc import DatabaseError

    from wingalign.session import chain

    engine, db, shown = _engine_for(url_or_path, busy_timeout)
    _storage_errors(engine, shown, db)
    created = db is not None and not db.exists()
    try:
        if db is not None:
            _probe_sqlite(db, url_or_path)
        if migrate:
            with _migration_lock(db):
                _check_not_newer(engine, shown)
                upgrade(engine)
    except DatabaseError as exc:
        engine.dispose()
        if created:
            _remove_new(db)
        raise RecordsError(f"--db {shown}: not a wingalign records database, or not reachable ({_first_line(exc.orig)})") from None
    except BaseException:
        engine.dispose()
        if created:
            _remove_new(db)
        raise
    files_dir = (db.with_name(db.stem + "-files") if db is not None else Path.cwd() / "wingalign-files")
    factory = sessionmaker(engine, expire_on_commit=False)
    chain.install(factory, Base.metadata)
    return Records(engine=engine, factory=factory, path=db, files_dir=files_dir, url=shown)


def _first_line(exc) -> str:
    return (str(exc).strip().splitlines() or [exc.__class__.__name__])[0]


def _check_not_newer(engine, where) -> None:
    """RecordsError if the database carries a revision this version does not know."""
    from alembic.runtime.migration import MigrationContext
    from alembic.script import ScriptDirectory
    from alembic.config import Config

    with engine.connect() as conn:
        current = MigrationContext.configure(conn).get_current_heads()
    known = _known_revisions()
    unknown = [r for r in current if r not in known]
    if unknown:
        raise RecordsError(f"--db {where}: made by a newer wingalign (schema revision {', '.join(unknown)}); upgrade wingalign")


# keep Base importable from here (tests compare the migrated schema with it)
metadata = Base.metadata
