"""The tamper-evident history of the records: a hash chain over every recorded row.

Every row of a session (the session itself, its iterations, measurements, points,
fits, the mating part's fits and their key characteristics (a join), plans, executions,
commands, state changes, problems, events and file hashes)
enters the chain of that session when it is written, and again whenever it is changed:
a link holds the row's hash and the hash of the previous link. Rows of no session (the
users, events and files of no session) are in chain 0. ``sessions verify`` recomputes
every link and every row and names the first broken link.

What it catches: a row edited (or deleted, or added) outside wingalign, a link edited or
removed, a Parquet/series file rewritten with its stored hash updated too (the ``files``
row is in the chain). What it cannot catch alone: someone who rewrites the whole chain
from the edited row on with this same code; keep the head hash (``sessions verify``
prints it) elsewhere to catch that too.

Canonical serialisation of a row (independent of the database backend and of Python's
float formatting): the row as read back from the database, every column that is not
NULL, each value tagged by its type: ``["s", text]``, ``["i", "decimal"]``, ``["f",
float.hex()]`` (IEEE-754 binary64, exact: no decimal rounding), ``["b", true]``, ``["t",
"YYYY-MM-DDTHH:MM:SS.ffffff"]`` (UTC), ``["l", [...]]``, ``["d", [[key, value], ...]]``
(keys sorted), ``["n"]`` for a null inside JSON; columns of a Float type always as
floats, of an Integer type as integers. Then JSON with sorted keys, no spaces, ASCII
only; its SHA-256 is the row hash. A link's hash is the SHA-256 of
``previous link hash \\n chain \\n seq \\n table \\n row id \\n operation \\n row hash``
(operation "write" or "delete"; the first link's previous hash is 64 zeros).

Written with portable SQLAlchemy Core (an ``after_flush`` hook of the ORM sessions of
:class:`~wingalign.session.records.Records`): the same on SQLite and PostgreSQL.
"""
from __future__ import annotations

import datetime as dt
import hashlib
import json
from collections import defaultdict

from sqlalchemy import Float, Integer, event, insert, select

__all__ = ["TABLES", "GENESIS", "canonical", "row_hash", "link_hash", "install", "verify_chain", "backfill", "head"]

#: the chained tables, in the order a backfill links them
TABLES = ("sessions", "iterations", "measurements", "points", "fits", "mating_fits", "key_characteristics", "plans",
          "executions", "commands", "state_changes", "problems", "files", "events", "users")
GENESIS = "0" * 64
LINKS = "record_links"


# -- canonical serialisation ------------------------------------------------------------

def _tag(v):
    if v is None:
        return ["n"]
    if isinstance(v, bool):
        return ["b", v]
    if isinstance(v, int):
        return ["i", str(v)]
    if isinstance(v, float):
        return ["f", v.hex()]
    if isinstance(v, str):
        return ["s", v]
    if isinstance(v, dt.datetime):
        if v.tzinfo is not None:
            v = v.astimezone(dt.timezone.utc).replace(tzinfo=None)
        return ["t", v.isoformat(timespec="microseconds")]
    if isinstance(v, (list, tuple)):
        return ["l", [_tag(x) for x in v]]
    if isinstance(v, dict):
        return ["d", [[str(k), _tag(v[k])] for k in sorted(v, key=str)]]
    raise TypeError(f"no canonical form for a {type(v).__name__} in the records")


def canonical(table, row) -> bytes:
    """The canonical bytes of ``row`` (a mapping column -> value as read) of ``table``."""
    cols = {}
    for c in table.columns:
        v = row.get(c.name)
        if v is None:
            continue
        if isinstance(c.type, Float) and isinstance(v, int) and not isinstance(v, bool):
            v = float(v)
        elif isinstance(c.type, Integer) and isinstance(v, float) and v.is_integer():
            v = int(v)
        cols[c.name] = _tag(v)
    return json.dumps({"table": table.name, "row": cols}, sort_keys=True, separators=(",", ":"), ensure_ascii=True).encode()


def row_hash(table, row) -> str:
    return hashlib.sha256(canonical(table, row)).hexdigest()


def link_hash(prev: str, chain: int, seq: int, table: str, row_id: int, op: str, rhash: str) -> str:
    return hashlib.sha256(f"{prev}\n{chain}\n{seq}\n{table}\n{row_id}\n{op}\n{rhash}".encode()).hexdigest()


# -- which chain a row belongs to --------------------------------------------------------

def _chains(conn, tables, table: str, rows: list[dict]) -> list[int]:
    """The chain (session id, 0 for none) of each row of ``table``."""
    if table == "sessions":
        return [r["id"] for r in rows]
    if table in ("iterations", "files", "problems", "events"):
        return [r["session_id"] or 0 for r in rows]
    if table == "users":
        return [0] * len(rows)
    up = {"measurements": ("iteration_id", "iterations"), "fits": ("iteration_id", "iterations"),
          "plans": ("iteration_id", "iterations"), "executions": ("iteration_id", "iterations"),
          "points": ("measurement_id", "measurements"), "commands": ("execution_id", "executions"),
          "mating_fits": ("iteration_id", "iterations"), "key_characteristics": ("mating_fit_id", "mating_fits"),
          "state_changes": ("execution_id", "executions")}
    key, parent = up[table]
    ids = sorted({r[key] for r in rows})
    t = tables[parent]
    prow = [dict(m) for m in conn.execute(select(t).where(t.c.id.in_(ids))).mappings()]
    pch = dict(zip([p["id"] for p in prow], _chains(conn, tables, parent, prow)))
    return [pch[r[key]] for r in rows]


# -- writing links ------------------------------------------------------------------------

def _append(conn, tables, entries: list[tuple[str, int, str, str | None]]) -> None:
    """Add links for ``entries`` [(table, row id, op, chain or None)] (rows read back now)."""
    links = tables[LINKS]
    by_table = defaultdict(list)
    for table, rid, op, chain in entries:
        by_table[table].append((rid, op, chain))
    todo = []  # (chain, table, row id, op, row hash)
    for table, items in by_table.items():
        t = tables[table]
        writes = sorted({rid for rid, op, _ in items if op == "write"})
        rows = [dict(m) for m in conn.execute(select(t).where(t.c.id.in_(writes))).mappings()] if writes else []
        chains = dict(zip([r["id"] for r in rows], _chains(conn, tables, table, rows)))
        hashes = {r["id"]: row_hash(t, r) for r in rows}
        for rid, op, chain in items:
            if op == "write" and rid in hashes:
                todo.append((chains[rid], table, rid, op, hashes[rid]))
            elif op == "delete":
                todo.append((chain or 0, table, rid, op, hashlib.sha256(b"deleted").hexdigest()))
    heads: dict[int, tuple[int, str]] = {}
    out = []
    for chain, table, rid, op, rh in todo:
        if chain not in heads:
            if chain:  # one writer at a time per chain where the backend locks rows (PostgreSQL; SQLite has one writer)
                st = tables["sessions"]
                conn.execute(select(st.c.id).where(st.c.id == chain).with_for_update())
            last = conn.execute(select(links.c.seq, links.c.link_hash).where(links.c.chain == chain)
                                .order_by(links.c.seq.desc()).limit(1)).first()
            heads[chain] = (last[0], last[1]) if last else (0, GENESIS)
        seq, prev = heads[chain]
        seq += 1
        lh = link_hash(prev, chain, seq, table, rid, op, rh)
        out.append({"chain": chain, "seq": seq, "table_name": table, "row_id": rid, "op": op, "row_hash": rh,
                    "prev_hash": prev, "link_hash": lh})
        heads[chain] = (seq, lh)
    if out:
        conn.execute(insert(links), out)


def _session_chain(obj) -> int | None:
    """The chain of a deleted ORM object when it can be told from its own columns."""
    if obj.__tablename__ == "sessions":
        return obj.id
    sid = getattr(obj, "session_id", None)
    return sid if sid is not None else (0 if obj.__tablename__ in ("users", "events", "files") else None)


def install(factory, metadata) -> None:
    """Chain every row the ORM sessions of ``factory`` write (an ``after_flush`` hook)."""
    tables = metadata.tables

    @event.listens_for(factory, "after_flush")
    def _after_flush(session, _ctx):
        entries = []
        for obj in list(session.new) + [o for o in session.dirty if session.is_modified(o, include_collections=False)]:
            name = getattr(obj, "__tablename__", None)
            if name in TABLES:
                entries.append((name, obj.id, "write", None))
        for obj in session.deleted:
            name = getattr(obj, "__tablename__", None)
            if name in TABLES:
                entries.append((name, obj.id, "delete", _session_chain(obj)))
        if entries:
            _append(session.connection(), tables, entries)


def backfill(conn, tables, names=TABLES) -> int:
    """Link every row of the tables ``names`` not yet in a chain (rows written before the
    chain covered them: migrations 0005 and 0010, each with the frozen list of the tables
    it was written for), table by table in that order, by id. Returns how many."""
    links = tables[LINKS]
    have = {(r[0], r[1]) for r in conn.execute(select(links.c.table_name, links.c.row_id))}
    entries = []
    for name in names:
        t = tables[name]
        entries += [(name, rid, "write", None) for (rid,) in conn.execute(select(t.c.id).order_by(t.c.id))
                    if (name, rid) not in have]
    for i in range(0, len(entries), 500):
        _append(conn, tables, entries[i:i + 500])
    return len(entries)


# -- verifying -----------------------------------------------------------------------------

def _rows_of_chain(conn, tables, chain: int) -> dict[str, list[dict]]:
    """Every row now in the database that belongs to ``chain``, by table."""
    t = tables
    out = {}

    def rows(name, cond):
        out[name] = [dict(m) for m in conn.execute(select(t[name]).where(cond).order_by(t[name].c.id)).mappings()]
        return [r["id"] for r in out[name]]

    if chain == 0:
        rows("users", t["users"].c.id.isnot(None))
        for name in ("files", "events"):
            rows(name, t[name].c.session_id.is_(None))
        return out
    rows("sessions", t["sessions"].c.id == chain)
    its = rows("iterations", t["iterations"].c.session_id == chain)
    meas = rows("measurements", t["measurements"].c.iteration_id.in_(its))
    rows("points", t["points"].c.measurement_id.in_(meas))
    for name in ("fits", "plans"):
        rows(name, t[name].c.iteration_id.in_(its))
    mfs = rows("mating_fits", t["mating_fits"].c.iteration_id.in_(its))
    rows("key_characteristics", t["key_characteristics"].c.mating_fit_id.in_(mfs))
    exs = rows("executions", t["executions"].c.iteration_id.in_(its))
    for name in ("commands", "state_changes"):
        rows(name, t[name].c.execution_id.in_(exs))
    for name in ("problems", "files", "events"):
        rows(name, t[name].c.session_id == chain)
    return out


def head(conn, tables, chain: int) -> tuple[int, str]:
    """(links, head hash) of ``chain`` (0, GENESIS when empty)."""
    links = tables[LINKS]
    last = conn.execute(select(links.c.seq, links.c.link_hash).where(links.c.chain == chain)
                        .order_by(links.c.seq.desc()).limit(1)).first()
    return (last[0], last[1]) if last else (0, GENESIS)


def verify_chain(conn, tables, chain: int) -> dict:
    """Recompute ``chain``: {"chain", "links", "head", "ok", "problems": [{"seq", "table",
    "row_id", "problem"}], "first": the first problem's text or None}, problems in link
    order (a row in no link last)."""
    links = tables[LINKS]
    problems = []
    prev, expect, latest = GENESIS, 1, {}
    for ln in conn.execute(select(links).where(links.c.chain == chain).order_by(links.c.seq)).mappings():
        where = {"seq": ln["seq"], "table": ln["table_name"], "row_id": ln["row_id"]}
        if ln["seq"] != expect:
            problems.append({**where, "problem": f"link {expect} is missing (the next is link {ln['seq']})"})
        elif ln["prev_hash"] != prev:
            problems.append({**where, "problem": "its previous-link hash is not the hash of the link before it (a link removed or replaced)"})
        elif link_hash(ln["prev_hash"], chain, ln["seq"], ln["table_name"], ln["row_id"], ln["op"], ln["row_hash"]) != ln["link_hash"]:
            problems.append({**where, "problem": "its hash does not match its content (the link was edited)"})
        prev, expect = ln["link_hash"], ln["seq"] + 1
        latest[(ln["table_name"], ln["row_id"])] = dict(ln)
    now = _rows_of_chain(conn, tables, chain)
    seen = set()
    for name, rows in now.items():
        for r in rows:
            key = (name, r["id"])
            seen.add(key)
            ln = latest.get(key)
            if ln is None:
                problems.append({"seq": None, "table": name, "row_id": r["id"],
                                 "problem": "this row is in no link (added outside wingalign)"})
            elif ln["op"] == "delete":
                problems.append({"seq": ln["seq"], "table": name, "row_id": r["id"], "problem": "recorded as deleted, yet present"})
            elif row_hash(tables[name], r) != ln["row_hash"]:
                problems.append({"seq": ln["seq"], "table": name, "row_id": r["id"],
                                 "problem": "the row differs from what was recorded (edited after it was written)"})
    for key, ln in latest.items():
        if key not in seen and ln["op"] != "delete":
            problems.append({"seq": ln["seq"], "table": key[0], "row_id": key[1], "problem": "the row is gone (deleted outside wingalign)"})
    problems.sort(key=lambda p: (p["seq"] is None, p["seq"] or 0))
    n, h = head(conn, tables, chain)
    first = None
    if problems:
        p = problems[0]
        at = f"link {p['seq']}" if p["seq"] is not None else "no link"
        first = f"chain {'of session ' + str(chain) if chain else '0 (records of no session)'} broken at {at}: {p['table']} row {p['row_id']}: {p['problem']}"
    return {"chain": chain, "links": n, "head": h, "ok": not problems, "problems": problems, "first": first}
