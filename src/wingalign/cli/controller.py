"""``wingalign controller``: the virtual positioners' controller, an OPC UA server.

``--json``: JSON Lines on stdout, one object a line: ``{"event": "listening", "endpoint",
"port", ...}`` once it listens, ``{"event": "stopped", "steps", "overruns"}`` when it
stops (SIGTERM or Ctrl-C); with ``--make-certificates``, one object naming the files.
"""
from __future__ import annotations

import logging
import sys
from pathlib import Path
from typing import List, Optional

import typer

from wingalign.cli.common import CellArg, app, console, emit_json, err_console, fail, handles_input_errors, json_mode, load_cell_arg
from wingalign.cli.runs import parse_posture, read_password

__all__ = ["controller_cmd"]


@app.command("controller")
@handles_input_errors
def controller_cmd(
    cell: Optional[Path] = CellArg,
    endpoint: str = typer.Option("opc.tcp://127.0.0.1:4840", help="Where to listen (loopback by default; port 0: a free port, printed)."),
    speed: float = typer.Option(1.0, help="Simulated seconds per second of wall time (20: a 20 s move in 1 s)."),
    fault: List[str] = typer.Option([], "--fault", "-f", help="Servo fault of every move, repeatable, times from the move's start: P2.z:stall@5s, P1:release@8s, ..."),
    seed: int = typer.Option(0, help="Seed of the calibration errors, the tracker noise and the e-stop brake order."),
    errors: Optional[str] = typer.Option(None, help="Sigmas of the true geometry POSITION,ANGLE, e.g. 0.2mm,0.002deg (default: the ideal cell)."),
    start_posture: Optional[str] = typer.Option(None, help="The wing's true starting posture x,y,z,phi,theta,psi (mm; angles with their unit, e.g. '0.2 deg'); default the cell's move start."),
    watchdog: float = typer.Option(0.5, help="Seconds without a heartbeat after which a running move is stopped."),
    max_samples: int = typer.Option(200_001, help="Longest program accepted, samples per axis."),
    secure: Optional[Path] = typer.Option(None, help="Folder of --make-certificates: Basic256Sha256 Sign & Encrypt and user/password required."),
    make_certificates: Optional[Path] = typer.Option(None, "--make-certificates", help="Create the certificates (and users.json) in this folder and exit."),
    user: Optional[str] = typer.Option(None, help="With --make-certificates: add this user (password: WINGALIGN_PASSWORD or a prompt)."),
    allow_remote_insecure: bool = typer.Option(False, help="Allow an unsecured endpoint on a non-loopback address (never on a network you do not own)."),
    port_file: Optional[Path] = typer.Option(None, help="Write the bound port to this file once listening."),
    as_json: bool = typer.Option(False, "--json", help="JSON Lines on stdout: one object when listening (endpoint, port), one when stopped."),
):
    """Serve a virtual cell as an OPC UA controller (OPC 40502 names where the spec has them)."""
    from wingalign.execute.opcua_server import ServerSecurity, make_certificates as make_certs
    from wingalign.execute.serve import check_endpoint, is_loopback
    from wingalign.virtual.geometry import parse_calibration_errors

    logging.getLogger("asyncua").setLevel(logging.ERROR)
    json_mode(as_json)
    if make_certificates is not None:
        files = make_certs(make_certificates, user=user, password=(read_password(user) if user else None))
        if as_json:
            emit_json({"certificates": {what: str(p) for what, p in files.items()}})
            return
        for what, p in files.items():
            console.print(f"{what}: {p}", highlight=False)
        return
    from wingalign.model.bounds import bounded

    host, _ = check_endpoint(endpoint, listen=True)
    watchdog = bounded("watchdog", watchdog, "--watchdog")
    max_samples = bounded("max_samples", max_samples, "--max-samples")
    speed = bounded("speed", speed, "--speed")
    if secure is None and not is_loopback(host) and not allow_remote_insecure:
        fail(f"--endpoint {endpoint}: an unsecured controller listens on loopback only; give --secure DIR (or --allow-remote-insecure)")
    c = load_cell_arg(cell)
    ctl = _controller(c, speed=speed, fault=fault, seed=seed, errors=parse_calibration_errors(errors), start_posture=start_posture, watchdog=watchdog, max_samples=max_samples)
    security = ServerSecurity(secure) if secure is not None else None
    if security is not None:
        security.users()  # refuse a bad users file before listening

    def ready(srv):
        url = f"opc.tcp://{host}:{srv.port}"
        if port_file is not None:
            port_file.write_text(f"{srv.port}\n")
        if as_json:
            emit_json({"event": "listening", "endpoint": url, "host": host, "port": srv.port, "cell": c.name,
                       "security": "Basic256Sha256 SignAndEncrypt" if security else None, "speed": speed, "watchdog_s": watchdog,
                       "max_samples": max_samples}, line=True)
            return
        console.print(f"listening on {url} ({'Basic256Sha256 Sign & Encrypt, user and password' if security else 'no security: the virtual cell on loopback only'}); "
                      f"speed x{speed:g}, watchdog {watchdog:g} s; Ctrl-C stops", highlight=False)
        sys.stdout.flush()

    from wingalign.execute.serve import serve

    stats = serve(ctl, endpoint, security=security, on_ready=ready)
    if as_json:
        emit_json({"event": "stopped", "steps": stats["steps"], "busy_s": stats.get("busy_s"), "overruns": stats["overruns"]}, line=True)
        return
    err_console.print(f"controller stopped after {stats['steps']} loop turns ({stats['overruns']} overran their {5:g} ms)", highlight=False)


def _controller(c, *, speed, fault, seed, errors, start_posture, watchdog, max_samples):
    from wingalign.execute.controller import Controller
    from wingalign.virtual.cell import VirtualCell

    U0 = None
    if start_posture is not None:
        U0 = parse_posture(start_posture, option="--start-posture").copy()
    vc = VirtualCell(c, seed=seed, errors=errors, start_posture=U0, faults=fault)
    return Controller(vc, speed=speed, watchdog=watchdog, max_samples=max_samples)
