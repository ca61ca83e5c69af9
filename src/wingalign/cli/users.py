"""``wingalign users add|list|remove``: the station's users in the records database.

``add NAME --role ROLE --db FILE`` asks for the password twice (or reads one line from
standard input with ``--password-stdin``) and stores its argon2 hash; every change is an
audit event (actor: the login name of whoever ran the command, ``cli:<name>``).
"""
from __future__ import annotations

import getpass
import sys
from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from wingalign.cli.common import JsonDataOpt, app, console, emit_json, fail, handles_input_errors, json_mode

__all__ = ["users_app"]

users_app = typer.Typer(help="Station users (log-ins and roles) in the records database.", no_args_is_help=True)
app.add_typer(users_app, name="users")

DbOpt = typer.Option(..., "--db", help="The records database: a SQLite file (made if missing; or sqlite:///PATH) or postgresql://USER@HOST:PORT/DB.")


def _actor() -> str:
    try:
        return "cli:" + getpass.getuser()
    except Exception:  # noqa: BLE001 - no login name (a container): still an actor
        return "cli"


def _open(db: str):
    from wingalign.session.records import open_records

    return open_records(db)


def _password(from_stdin: bool) -> str:
    if from_stdin:
        line = sys.stdin.readline()
        if not line:
            fail("--password-stdin: standard input is empty")
        return line.rstrip("\r\n")
    first = typer.prompt("Password", hide_input=True)
    if typer.prompt("Password again", hide_input=True) != first:
        fail("the two passwords differ: nothing changed")
    return first


@users_app.command("add")
@handles_input_errors
def add_cmd(name: str = typer.Argument(..., help="The log-in name (letters, digits, . _ - @)."),
            role: str = typer.Option(..., "--role", help="viewer, operator, engineer or admin."),
            db: str = DbOpt,
            password_stdin: bool = typer.Option(False, "--password-stdin", help="Read the password from standard input."),
            as_json: bool = JsonDataOpt):
    """Add a user (the password is stored as an argon2 hash)."""
    from wingalign.station import users as us

    us.check_name(name), us.check_role(role)
    password = _password(password_stdin)
    with _open(db) as records:
        info = us.add_user(records, name, role, password, actor=_actor())
    if json_mode(as_json):
        emit_json({"action": "added", "user": info.to_dict(), "db": records.url})
        return
    console.print(f"added {escape(info.name)} ({info.role})", highlight=False)


@users_app.command("list")
@handles_input_errors
def list_cmd(db: str = DbOpt, as_json: bool = JsonDataOpt):
    """List the users (name, role, since when)."""
    from wingalign.station import users as us

    with _open(db) as records:
        rows = us.list_users(records)
    if json_mode(as_json):
        emit_json({"users": [u.to_dict() for u in rows], "db": records.url})
        return
    t = Table("name", "role", "created (UTC)")
    for u in rows:
        t.add_row(escape(u.name), u.role, u.created_at.strftime("%Y-%m-%d %H:%M:%S"))
    console.print(t)


@users_app.command("remove")
@handles_input_errors
def remove_cmd(name: str = typer.Argument(..., help="The log-in name."), db: str = DbOpt, as_json: bool = JsonDataOpt):
    """Remove a user."""
    from wingalign.station import users as us

    with _open(db) as records:
        info = us.remove_user(records, name, actor=_actor())
    if json_mode(as_json):
        emit_json({"action": "removed", "user": info.to_dict(), "db": records.url})
        return
    console.print(f"removed {escape(info.name)} ({info.role})", highlight=False)
