"""``wingalign sessions list|show|export|verify``: the records of alignment sessions."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape
from rich.table import Table

from wingalign.cli.common import JsonDataOpt, JsonOpt, out_path, app, console, emit_json, err_console, folder_files, finish, handles_input_errors, json_mode

__all__ = ["sessions_app"]

sessions_app = typer.Typer(help="The records of alignment sessions (list, show, export, verify).", no_args_is_help=True)
app.add_typer(sessions_app, name="sessions")

_DB = typer.Option(Path("wingalign.db"), "--db", help="Records database (SQLite file or SQLAlchemy URL).")


def _open(db):
    from wingalign.model.errors import InputError
    from wingalign.session.records import open_records

    if "://" not in str(db) and not Path(db).is_file():
        raise InputError(f"--db {db}: no such database file")
    return open_records(db)


@sessions_app.command("list")
@handles_input_errors
def list_cmd(db: Path = _DB, as_json: bool = JsonDataOpt):
    """Every session: id, cell, operator, started, outcome (in_tolerance, not_reached, stopped, interrupted, running)."""
    from wingalign.session.query import list_sessions

    with _open(db) as rec:
        rows = list_sessions(rec)
    if json_mode(as_json):
        emit_json({"sessions": rows, "db": str(db)})
        return
    t = Table(title=f"sessions in {escape(str(db))}")
    for c in ("id", "cell", "operator", "started", "outcome", "iterations", "last step"):
        t.add_column(c)
    for r in rows:
        t.add_row(*(escape(str(r[k])) for k in ("id", "cell", "operator", "started", "outcome", "iterations", "last_step")))
    console.print(t)


@sessions_app.command("show")
@handles_input_errors
def show_cmd(session: int = typer.Argument(..., help="Session id."), db: Path = _DB, as_json: bool = JsonDataOpt):
    """One session: its iterations (deviation before the move, plan verdict, execution), problems, events, files."""
    from wingalign.session.query import show_session

    with _open(db) as rec:
        d = show_session(rec, session, full=as_json)
    if json_mode(as_json):
        emit_json(d)
        return
    console.print(f"session {d['id']}: cell {escape(d['cell'])}, operator {escape(d['operator'])}, {d['started']} - "
                  f"{d['ended'] or '...'}: [bold]{escape(d['outcome'])}[/]" + (f" ({escape(d['stop_reason'])})" if d["stop_reason"] else ""),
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
    for p in d["problems"]:
        console.print(f"[yellow]{escape(p['kind'])}:[/] {escape(p['message'])}", highlight=False, soft_wrap=True)


@sessions_app.command("export")
@handles_input_errors
def export_cmd(session: int = typer.Argument(..., help="Session id."), out: Path = typer.Option(..., "--out", "-o", parser=out_path, help="Folder to write (atomically)."),
               db: Path = _DB, as_json: bool = JsonDataOpt):
    """session.json, the referenced files (checked against their SHA-256) and report.html."""
    from wingalign.session.query import export_session

    with _open(db) as rec:
        folder = export_session(rec, session, out)
    if json_mode(as_json):
        emit_json({"session": session, "out": str(folder), "files": folder_files(folder),
                   "db": str(db)})
        return
    console.print(f"wrote {escape(str(folder))}: session.json, files/, report.html", highlight=False)


@sessions_app.command("verify")
@handles_input_errors
def verify_cmd(db: Path = _DB, session: Optional[int] = typer.Option(None, "--session", help="Only this session (exit 2 if there is none)."),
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
                         "db": str(db)})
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
