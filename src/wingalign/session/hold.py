"""One cell, at most one running session: enforced by the database, whatever killed whom.

Two things hold it, both in the records database (no lock file on a station's disk):

- **The constraint.** ``sessions.cell_hold`` is the cell's name while the session's
  process holds the cell (``wingalign align`` from its start to its end, and a station's
  session from its creation to its end, waiting for approval or a measurement included),
  null otherwise, under a unique index (migration 0008): a second session holding a cell
  cannot be committed, by any process on any station. It survives every crash, so a
  killed process's row keeps the cell until someone takes it again (and closes that row as
  interrupted).
- **The hold: who is alive.** Deciding that a running row's process is gone (to close it
  as interrupted and start or resume the cell) is what the hold answers:

  * PostgreSQL: the running process holds a session-level advisory lock keyed on the
    cell, on a connection of its own (:class:`Hold`). The server releases it the moment
    that connection ends: a clean exit, ``kill -9`` (the kernel closes the socket), a
    station whose host died (TCP keepalive, see docs/factory.md). Whoever obtains the lock
    knows no live process owns the cell, on any station.
  * SQLite (one host's file): the owner's process id and host name recorded on the row
    (:func:`wingalign.session.records.is_alive`); the operating system answers.

A database briefly away (restarted, the network down): the lock went with the connection.
The process finds out at its next recorded step (:meth:`Hold.check`, before each
transaction of the recorder), waits for the database (up to
``DatabaseRecorder.outage_wait``, 60 s), takes the lock again on a new connection and
goes on, if no one took the cell and its session is still its own; otherwise, or when the
database stays away longer, it raises :class:`HoldLost` and the session stops there
rather than go on unguarded (``--resume`` continues it once the database is back).
"""
from __future__ import annotations

import contextlib
import os
import socket
import time

from sqlalchemy import select, text

from wingalign.session import models as m
from wingalign.session.models import utcnow
from wingalign.session.records import RecordsError, cell_key, is_alive, lock_ids, owner_alive

__all__ = ["CellBusy", "HoldLost", "Hold", "take", "close_stale", "cell_key", "owner_alive"]


class CellBusy(RecordsError):
    """The cell has a running session whose process is alive."""


class HoldLost(RecordsError):
    """This process no longer holds its cell (its database connection ended)."""


def _advisory(records) -> bool:
    return records.engine.dialect.name == "postgresql"


class Hold:
    """This process's hold on a cell (PostgreSQL: an advisory lock on its own connection;
    SQLite: nothing beyond the recorded pid). ``check()`` before each recorded step;
    ``release()`` when the session ends (or the process does). session_id: the session
    it runs (set by the recorder once known)."""

    def __init__(self, records, cell_name: str, conn=None):
        self.records, self.cell_name, self.conn = records, cell_name, conn
        self.session_id: int | None = None
        self.advisory = conn is not None

    def _verify(self) -> bool:
        return bool(self.conn.execute(text("SELECT COUNT(*) FROM pg_locks WHERE locktype = 'advisory' AND granted "
                                           "AND pid = pg_backend_pid() AND objid = :lo AND classid = :hi"),
                                      lock_ids(cell_key(self.cell_name))).scalar())

    def _retake(self) -> None:
        """A new connection and the lock again, if no one took the cell meanwhile and the
        session is still this process's running session."""
        conn = self.records.engine.connect()
        try:
            got = conn.execute(text("SELECT pg_try_advisory_lock(:k)"), {"k": cell_key(self.cell_name)}).scalar()
            conn.commit()
            row = None
            if got and self.session_id is not None:
                row = conn.execute(text("SELECT outcome, owner_pid, owner_host FROM sessions WHERE id = :i"),
                                   {"i": self.session_id}).one_or_none()
                conn.commit()
        except BaseException:
            conn.close()
            raise
        if not got:
            conn.close()
            raise HoldLost(f"cell {self.cell_name!r}: the hold on the cell was lost while the database was away and another "
                           "process holds the cell now; this session stops here")
        if self.session_id is not None and (row is None or row[0] != "running" or row[1] != os.getpid() or row[2] != socket.gethostname()):
            conn.close()
            raise HoldLost(f"cell {self.cell_name!r}: session {self.session_id} was closed or taken over while the database was "
                           "away; this process stops here")
        self.conn = conn

    def check(self, wait: float = 0.0) -> None:
        """Raise :class:`HoldLost` unless this process still holds its cell. A database
        away (the connection gone) is waited for up to ``wait`` seconds, polling with
        back-off; back, the lock is taken again (HoldLost if another process took the cell,
        or closed or took over the session, meanwhile)."""
        if not self.advisory:
            return
        deadline = time.monotonic() + wait
        pause = 0.2
        while True:
            try:
                if self.conn is None:
                    self._retake()
                if self._verify():
                    return
                raise HoldLost(f"cell {self.cell_name!r}: the hold on the cell was lost; the session stops here "
                               "(wingalign align --resume continues it)")
            except HoldLost:
                raise
            except Exception as exc:  # noqa: BLE001 - the connection is gone: so is the lock
                self._drop()
                if time.monotonic() + pause > deadline:
                    raise HoldLost(f"cell {self.cell_name!r}: the database was unreachable for {wait:g} s "
                                   f"({exc.__class__.__name__}); the hold on the cell is lost and the session stops here "
                                   "(wingalign align --resume continues it)") from None
                time.sleep(pause)
                pause = min(2 * pause, 5.0)

    def _drop(self) -> None:
        if self.conn is not None:
            with contextlib.suppress(Exception):
                self.conn.invalidate()
            with contextlib.suppress(Exception):
                self.conn.close()
            self.conn = None

    def release(self) -> None:
        if self.conn is None:
            self.advisory = False
            return
        conn, self.conn, self.advisory = self.conn, None, False
        try:
            conn.execute(text("SELECT pg_advisory_unlock(:k)"), {"k": cell_key(self.cell_name)})
            conn.commit()
        except Exception:  # noqa: BLE001 - the connection died: the server released the lock with it
            pass
        finally:
            conn.close()


def _holding(s, cell_name: str):
    """The sessions recorded as holding the cell (at most one, by the unique index)."""
    return list(s.scalars(select(m.Session).where(m.Session.cell_hold == cell_name)))


def _busy(row) -> CellBusy:
    return CellBusy(f"cell {row.cell_name!r}: session {row.id} is running (process {row.owner_pid} on {row.owner_host}); "
                    "one cell runs one session at a time")


def take(records, cell_name: str) -> Hold:
    """Take the hold on ``cell_name``, or raise :class:`CellBusy` naming the running
    session whose process is alive."""
    if not _advisory(records):
        with records.session() as s:
            for row in _holding(s, cell_name):
                if is_alive(row.owner_pid, row.owner_host):
                    raise _busy(row)
        return Hold(records, cell_name)
    conn = records.engine.connect()
    try:
        got = conn.execute(text("SELECT pg_try_advisory_lock(:k)"), {"k": cell_key(cell_name)}).scalar()
        conn.commit()  # a session-level lock: it outlives the transaction, not the connection
    except BaseException:
        conn.close()
        raise
    if not got:
        conn.close()
        with records.session() as s:
            rows = _holding(s, cell_name)
        if rows:
            raise _busy(rows[0])
        raise CellBusy(f"cell {cell_name!r}: another process holds the cell (starting or resuming a session)")
    return Hold(records, cell_name, conn)


def close_stale(s, cell_name: str, *, keep: int | None = None) -> list[int]:
    """In ORM session ``s`` (the caller holds the cell): release the cell from the rows
    recorded as holding it (but ``keep``), their process being gone, a running one marked
    interrupted; returns their ids. On SQLite a row whose process is alive stays (the
    unique index then refuses the caller)."""
    closed = []
    for row in _holding(s, cell_name):
        if row.id == keep or (s.get_bind().dialect.name != "postgresql" and is_alive(row.owner_pid, row.owner_host)):
            continue
        row.cell_hold = None
        if row.outcome != "running":
            continue
        row.outcome, row.owner_pid = "interrupted", None
        row.stop_reason = row.stop_reason or "interrupted: the process ended without closing the session"
        row.last_step = f"interrupted ({row.last_step})"
        s.add(m.Event(at=utcnow(), actor="", kind="session_interrupted", session_id=row.id,
                      detail={"reason": "its process was gone when the cell was taken again"}))
        closed.append(row.id)
    s.flush()
    return closed
