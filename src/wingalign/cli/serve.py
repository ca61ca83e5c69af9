"""``wingalign serve --db FILE``: the operator station (a web page) over the records.

Listens on 127.0.0.1:8000 unless told otherwise (``--port 0``: a free port, printed). TLS:
pass uvicorn's certificate options (``--ssl-certfile``, ``--ssl-keyfile``); cookies are
then marked Secure. ``--json``: JSON Lines on stdout, ``{"event": "listening", "url",
"port", ...}`` once it listens and ``{"event": "stopped", ...}`` when it stops; uvicorn's
log is on stderr.
"""
from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from wingalign.cli.common import app, console, emit_json, fail, handles_input_errors, json_mode

__all__ = ["serve_cmd", "parse_cells"]


def parse_cells(items: list[str]) -> dict[str, Path]:
    """``--cell NAME=FILE`` or ``--cell FILE`` (named by the cell's own name) -> {name: path};
    a cell file that cannot be read is an InputError (exit 2)."""
    from wingalign.model.cell import load_cell

    out: dict[str, Path] = {}
    for item in items:
        name, _, path = item.rpartition("=") if "=" in item else ("", "", item)
        p = Path(path)
        cell = load_cell(p)  # a bad cell file fails now, with its message, not when a session is made
        out[name or cell.name] = p
    return out


@app.command("serve")
@handles_input_errors
def serve_cmd(db: str = typer.Option(..., "--db", help="The records database: a SQLite file (made if missing; or sqlite:///PATH) or postgresql://USER@HOST:PORT/DB."),
              host: str = typer.Option("127.0.0.1", help="Address to listen on (default loopback only)."),
              port: int = typer.Option(8000, help="TCP port (0: a free port, printed once listening)."),
              cell: List[str] = typer.Option([], "--cell", help="A cell offered for new sessions: NAME=FILE or FILE (named by its [cell] name; repeat). "
                                                                "Default: the built-in paper-2009 case."),
              controller: str = typer.Option("virtual", help="'virtual' (the virtual cell) or an OPC UA endpoint opc.tcp://..."),
              seed: int = typer.Option(0, help="Seed of the virtual cell (its calibration errors and tracker noise)."),
              max_measurements: int = typer.Option(10, "--max-measurements", min=1, help="Most tracker uses a session may make (as wingalign align's)."),
              max_iterations: int = typer.Option(5, "--max-iterations", min=0, help="Most correcting moves a session may make (as wingalign align's)."),
              ssl_certfile: Optional[Path] = typer.Option(None, "--ssl-certfile", help="TLS certificate (PEM), passed to uvicorn."),
              ssl_keyfile: Optional[Path] = typer.Option(None, "--ssl-keyfile", help="TLS private key (PEM), passed to uvicorn."),
              forwarded_allow_ips: Optional[str] = typer.Option(None, "--forwarded-allow-ips", help="Proxies (IP addresses or networks, comma-separated) whose X-Forwarded-For / -Proto headers are trusted. Default: none, not even loopback."),
              as_json: bool = typer.Option(False, "--json", help="JSON Lines on stdout: one object when listening (url, port), one when stopped.")):
    """Serve the operator station: log-ins, sessions, approvals, moves with a live view."""
    from wingalign.session.records import open_records
    from wingalign.station.app import create_app
    from wingalign.station.server import check_can_listen, parse_forwarded_allow_ips, run_server
    from wingalign.station.settings import StationSettings

    json_mode(as_json)
    if (ssl_certfile is None) != (ssl_keyfile is None):
        fail("--ssl-certfile and --ssl-keyfile go together")
    for opt, p in (("--ssl-certfile", ssl_certfile), ("--ssl-keyfile", ssl_keyfile)):
        if p is not None and not p.is_file():
            fail(f"{opt} {p}: no such file")
    if not (0 <= port < 65536):
        fail(f"--port {port}: must be 0 (a free port) to 65535")
    proxies = parse_forwarded_allow_ips(forwarded_allow_ips)
    if controller != "virtual":  # a malformed endpoint is bad input now, not a lost link at the first move
        from wingalign.execute.serve import check_endpoint

        check_endpoint(controller, option="--controller")
    settings = StationSettings(cells=parse_cells(cell), controller=controller, virtual_seed=seed,
                               max_measurements=max_measurements, max_iterations=max_iterations,
                               secure_cookies=ssl_certfile is not None)
    check_can_listen(host, port)  # a port in use is bad input (exit 2), said before the records open
    records = open_records(db)
    scheme = "https" if ssl_certfile else "http"
    remote = host not in ("127.0.0.1", "localhost", "::1")

    def ready(bound: int) -> None:
        url = f"{scheme}://{host}:{bound}/"
        if as_json:
            emit_json({"event": "listening", "url": url, "host": host, "port": bound, "db": records.url, "tls": ssl_certfile is not None,
                       "cells": sorted(settings.cells), "controller": controller}, line=True)
            return
        console.print(f"wingalign station on {url} (records {records.url})", highlight=False)
        if remote:
            console.print(f"[yellow]note:[/] listening on {host}: reachable from other machines", highlight=False)

    try:
        res = run_server(create_app(records, settings), host=host, port=port, ssl_certfile=ssl_certfile, ssl_keyfile=ssl_keyfile,
                         on_ready=ready, forwarded_allow_ips=proxies)
    finally:
        records.close()
    if as_json:
        emit_json({"event": "stopped", "port": res["port"]}, line=True)
