"""``wingalign sessions list|show|trend|export|verify``: the records of alignment sessions."""
from __future__ import annotations

import datetime as dt
from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape
from rich.table import Table

from wingalign.cli.common import JsonDataOpt, JsonOpt, out_path, app, console, emit_json, err_console, folder_files, finish, handles_input_errors, json_mode

__all__ = ["sessions_app"]

sessions_app = typer.Typer(help="The records of alignment sessions (list, show, trend, export, verify).", no_args_is_help=True)
app.add_typer(sessions_app, name="sessions")

_DB = typer.Option("wingalign.db", "--db", help="Records database: a SQLite file (or sqlite:///PATH) or postgresql://USER@HOST:PORT/DB.")


def _open(db):
    from wingalign.model.errors import InputError
    from wingalign.session.records import open_records

    from wingalign.session.connect import parse_db

    target = parse_db(db)
    if target.path is not None and not target.path.is_file():
        raise InputError(f"--db {target.shown}: no such database file")
    return open_records(db)


_CELL = typer.Option(None, "--cell", help="Only the sessions of this cell (its [cell] name).")
_SINCE = typer.Option(None, "--since", formats=["%Y-%m-%d"], help="Only sessions started on or after this day (YYYY-MM-DD, UTC).")
_UNTIL = typer.Option(None, "--until", formats=["%Y-%m-%d"], help="Only sessions started on or before this day (YYYY-MM-DD, UTC).")


def _day(v: dt.datetime | None) -> dt.date | None:
    return None if v is None else v.date()


def _mm(v) -> str:
    return "-" if v is None else f"{v * 1e3:.3f}"


@sessions_app.command("list")
@handles_input_errors
def list_cmd(db: str = _DB, cell: Optional[str] = _CELL, since: Optional[dt.datetime] = _SINCE,
             until: Optional[dt.datetime] = _UNTIL,
             outcome: Optional[str] = typer.Option(None, "--outcome", help="Only this outcome: in_tolerance, not_reached, stopped, interrupted, running."),
             virtual: bool = typer.Option(False, "--virtual", help="Include the sessions on the virtual tracker or controller (marked 'virtual')."),
             as_json: bool = JsonDataOpt):
    """The real sessions (with --virtual the virtual ones too): id, cell, operator, started, outcome
    (in_tolerance, not_reached, stopped, interrupted, running), real or virtual."""
    from wingalign.session.query import list_sessions

    with _open(db) as rec:
        rows = list_sessions(rec, cell=cell, since=_day(since), until=_day(until), outcome=outcome, virtual=virtual)
    if json_mode(as_json):
        emit_json({"sessions": rows, "db": rec.url})
        return
    t = Table(title=f"sessions in {escape(rec.url)}")
    for c in ("id", "cell", "operator", "started", "outcome", "iterations", "last step", "kind"):
        t.add_column(c)
    from wingalign.station.answer import state_words

    for r in rows:
        t.add_row(*(escape(str(r[k])) for k in ("id", "cell", "operator", "started")), escape(state_words(r["outcome"] or "running")),
                  *(escape(str(r[k])) for k in ("iterations", "last_step")), "virtual" if r["virtual"] else "real")
    console.print(t)


@sessions_app.command("trend")
@handles_input_errors
def trend_cmd(cell: str = typer.Argument(..., help="The cell (its [cell] name in the records)."), db: str = _DB,
              since: Optional[dt.datetime] = _SINCE, until: Optional[dt.datetime] = _UNTIL,
              virtual: bool = typer.Option(False, "--virtual", help="Include the sessions on the virtual tracker or controller."),
              as_json: bool = JsonDataOpt):
    """A cell's history: the deviation each ended session left, its moves and tracker uses, on an
    individuals chart (centre line, limits mean +- 2.66 MR-bar, Western Electric rules flagged)."""
    from wingalign.metrology.spc import RULE_TEXT
    from wingalign.session.query import trend
    from wingalign.station.answer import state_words

    with _open(db) as rec:
        d = trend(rec, cell, since=_day(since), until=_day(until), virtual=virtual)
    if json_mode(as_json):
        emit_json({**d, "db": rec.url})
        return
    lim = d["limits"]
    t = Table(title=f"cell {escape(cell)}: {len(d['sessions'])} sessions" + (" (virtual included)" if virtual else ""))
    for c in ("id", "ended", "deviation after (mm)", "moves", "measurements", "outcome", "rules broken"):
        t.add_column(c)
    for r in d["sessions"]:
        t.add_row(str(r["id"]) + (" (virtual)" if r["virtual"] else ""), escape(str(r["ended"])), _mm(r["deviation_after"]),
                  str(r["moves"]), str(r["measurements"]), escape(state_words(r["outcome"])), "; ".join(RULE_TEXT[k] for k in r["rules"]) or "-")
    console.print(t)
    console.print(f"centre line {_mm(lim['center'])} mm, control limits {_mm(lim['lcl'])} .. {_mm(lim['ucl'])} mm "
                  "(mean +- 2.66 x average moving range)" if lim["ucl"] is not None else
                  "fewer than two sessions: no control limits yet", highlight=False)


@sessions_app.command("show")
@handles_input_errors
def show_cmd(session: int = typer.Argument(..., help="Session id."), db: str = _DB, as_json: bool = JsonDataOpt):
    """One session: its iterations (deviation before the move, plan verdict, execution), problems, events, files."""
    from wingalign.session.query import show_session

    with _open(db) as rec:
        d = show_session(rec, session, full=as_json)
    if json_mode(as_json):
        emit_json(d)
        return
    from wingalign.station.answer import state_words

    console.print(f"session {d['id']}: cell {escape(d['cell'])}, operator {escape(d['operator'])}, {d['started']} - "
                  f"{d['ended'] or '...'}: [bold]{escape(state_words(d['outcome'] or 'running', d['stop_reason']))}[/]"
                  + (f" ({escape(d['stop_reason'])})" if d["stop_reason"] and d["outcome"] != "stopped" else ""),
                  highlight=False, soft_wrap=True)
    t = Table(title="iterations")
    for c in ("iteration", "largest deviation (mm)", "confidence", "in tolerance", "plan", "executed", "step"):
        t.add_column(c, justify="right")
    for it in d["iterations"]:
        dm = it["deviation_max"]
        t.add_row(str(it["number"]), "-" if dm is None else f"{dm * 1e3:.4f}",
                  "-" if it["confidence"] is None else f"{it['confidence']:.3f}", str(it["in_tolerance"]),
                  str(it["plan_verdict"] or "-"), str(it["execution_completed"] if it["execution_completed"] is not None else "-"),
                  escape(str(it["step"])))
    console.print(t)
    if d.get("key_characteristics"):
        _zones(d)
    for p in d["problems"]:
        console.print(f"[yellow]{escape(p['kind'])}:[/] {escape(p['message'])}", highlight=False, soft_wrap=True)


def _zones(d: dict) -> None:
    """The last measurement's key characteristics, each in its zone (a session with a join)."""
    t = Table(title="key characteristics, last measurement (mm, in the mating part's frame {J})")
    for c in ("characteristic", "dx", "dy", "dz", "zone +-x, y, z", "in zone", "confidence"):
        t.add_column(c, justify="right")
    for c in d["key_characteristics"]:
        t.add_row(escape(str(c["name"])), *(f"{v * 1e3:.4f}" for v in c["deviation"]), ", ".join(f"{v * 1e3:g}" for v in c["zone"]),
                  "yes" if c["in_zone"] else "no", f"{c['confidence']:.3f}")
    console.print(t)


@sessions_app.command("export")
@handles_input_errors
def export_cmd(session: int = typer.Argument(..., help="Session id."), out: Path = typer.Option(..., "--out", "-o", parser=out_path, help="Folder to write (atomically)."),
               db: str = _DB, as_json: bool = JsonDataOpt):
    """session.json, the referenced files (checked against their SHA-256) and report.html."""
    from wingalign.session.query import export_session

    with _open(db) as rec:
        folder = export_session(rec, session, out)
    if json_mode(as_json):
        emit_json({"session": session, "out": str(folder), "files": folder_files(folder),
                   "db": rec.url})
        return
    console.print(f"wrote {escape(str(folder))}: session.json, files/, report.html", highlight=False)


@sessions_app.command("verify")
@handles_input_errors
def verify_cmd(db: str = _DB, session: Optional[int] = typer.Option(None, "--session", help="Only this session (exit 2 if there is none)."),
               as_json: bool = JsonOpt):
    """Every referenced file exists and matches its SHA-256, and every hash chain holds
    (each recorded row as written, each link as made): exit 1 naming the first broken link if not."""
    from wingalign.session.records import verify_verdict

    with _open(db) as rec:
        chains = rec.verify_chains(session)
        rows = rec.verify(session)
    bad = [r for r in rows if not r["ok"]]
    broken = [c for c in chains if not c["ok"]]
    verdict = verify_verdict(rows, chains)
    if json_mode(as_json):
        finish(verdict, {"ok": not bad and not broken, "files": len(rows), "problems": bad, "checked": rows, "session": session,
                         "chains": [{**{k: c[k] for k in ("chain", "links", "head", "ok", "first")}, "problems": c["problems"][:20]}
                                    for c in chains],
                         "db": rec.url})
    for r in bad:
        err_console.print(f"[bold red]{escape(r['problem'])}:[/] {escape(r['path'])} (session {r['session_id']}, {escape(r['kind'])})",
                          highlight=False, soft_wrap=True)
    for c in broken:
        err_console.print(f"[bold red]hash chain broken:[/] {escape(c['first'])}"
                          + (f" (and {len(c['problems']) - 1} more)" if len(c["problems"]) > 1 else ""), highlight=False, soft_wrap=True)
    console.print(f"{len(rows) - len(bad)} of {len(rows)} referenced files present and matching their SHA-256; "
                  f"{len(chains) - len(broken)} of {len(chains)} hash chains hold", highlight=False)
    for c in chains:
        if c["chain"] == session or (session is None and c["ok"] and c["links"]):
            console.print(f"chain {c['chain']}: {c['links']} links, head {c['head']}", highlight=False)
    raise typer.Exit(int(verdict.exit_code))
