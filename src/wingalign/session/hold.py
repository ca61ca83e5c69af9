"""One cell, at most one running session: enforced by the database, whatever killed whom.

Two things hold it, both in the records database (no lock file on a station's disk):

- **The constraint.** A partial unique index on ``sessions.cell_name`` where
  ``outcome = 'running'`` (migration 0008): a second running row of a cell cannot be
  committed, by any process on any station. It survives every crash, so a killed
  process's row stays "running" until someone closes it.
- **The hold: who is alive.** Deciding that a running row's process is gone (to close it
  as interrupted and start or resume the cell) is what the hold answers:

  * PostgreSQL: the running process holds a session-level advisory lock keyed on the
    cell, on a connection of its own (:class:`Hold`). The server releases it the moment
    that connection ends: a clean exit, ``kill -9`` (the kernel closes the socket), a
    station whose host died (TCP keepalive, see docs/factory.md). Whoever obtains the lock
    knows no live process owns the cell, on any station.
  * SQLite (one host's file): the owner's process id and host name recorded on the row
    (:func:`wingalign.session.records.is_alive`); the operating system answers.

A process that loses its hold (the database restarted, the network went away) finds out
at its next recorded step (:meth:`Hold.check` raises :class:`HoldLost`): the session stops
there rather than go on unguarded; ``--resume`` continues it once the database is back.
"""
from __future__ import annotations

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
    ``release()`` when the session ends (or the process does)."""

    def __init__(self, records, cell_name: str, conn=None):
        self.records, self.cell_name, self.conn = records, cell_name, conn

    def check(self) -> None:
        if self.conn is None:
            return
        try:
            ok = self.conn.execute(text("SELECT COUNT(*) FROM pg_locks WHERE locktype = 'advisory' AND granted "
                                        "AND pid = pg_backend_pid() AND objid = :lo AND classid = :hi"),
                                   lock_ids(cell_key(self.cell_name))).scalar()
        except Exception as exc:  # the connection is gone: so is the lock
            raise HoldLost(f"cell {self.cell_name!r}: the hold on the cell was lost with its database connection ({exc.__class__.__name__}); "
                           "the session stops here (wingalign align --resume continues it)") from None
        if not ok:
            raise HoldLost(f"cell {self.cell_name!r}: the hold on the cell was lost; the session stops here "
                           "(wingalign align --resume continues it)")

    def release(self) -> None:
        if self.conn is None:
            return
        conn, self.conn = self.conn, None
        try:
            conn.execute(text("SELECT pg_advisory_unlock(:k)"), {"k": cell_key(self.cell_name)})
            conn.commit()
        except Exception:  # the connection died: the server released the lock with it
            pass
        finally:
            conn.close()


def _running(s, cell_name: str):
    return list(s.scalars(select(m.Session).where(m.Session.cell_name == cell_name, m.Session.outcome == "running")))


def _busy(row) -> CellBusy:
    return CellBusy(f"cell {row.cell_name!r}: session {row.id} is running (process {row.owner_pid} on {row.owner_host}); "
                    "one cell runs one session at a time")


def take(records, cell_name: str) -> Hold:
    """Take the hold on ``cell_name``, or raise :class:`CellBusy` naming the running
    session whose process is alive."""
    if not _advisory(records):
        with records.session() as s:
            for row in _running(s, cell_name):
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
            rows = _running(s, cell_name)
        if rows:
            raise _busy(rows[0])
        raise CellBusy(f"cell {cell_name!r}: another process holds the cell (starting or resuming a session)")
    return Hold(records, cell_name, conn)


def close_stale(s, cell_name: str, *, keep: int | None = None) -> list[int]:
    """In ORM session ``s`` (the caller holds the cell): mark the cell's running rows
    (but ``keep``) interrupted, their process being gone; returns their ids. On SQLite a
    row whose process is alive stays (the unique index then refuses the caller)."""
    closed = []
    for row in _running(s, cell_name):
        if row.id == keep or (s.get_bind().dialect.name != "postgresql" and is_alive(row.owner_pid, row.owner_host)):
            continue
        row.outcome, row.owner_pid = "interrupted", None
        row.stop_reason = row.stop_reason or "interrupted: the process ended without closing the session"
        row.last_step = f"interrupted ({row.last_step})"
        s.add(m.Event(at=utcnow(), actor="", kind="session_interrupted", session_id=row.id,
                      detail={"reason": "its process was gone when the cell was taken again"}))
        closed.append(row.id)
    s.flush()
    return closed
