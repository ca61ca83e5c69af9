"""``wingalign execute``: carry a planned, checked move out on a controller over OPC UA.

Exit codes (the verdict's, :func:`wingalign.execute.runner.execution_verdict`): 0
completed; 1 stopped (a limit refused it before anything was sent, a fault the controller
reported, the station's own trip, or Ctrl-C) or executed with ``--force`` although it
breaks a limit; 2 bad input; 3 the link was lost (the controller unreachable, or no
feedback for longer than the watchdog). ``--json``: one JSON object on stdout (the
execution record, the program sent, the check, the verdict).
"""
from __future__ import annotations

import logging
import signal
from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

from wingalign.cli.common import (out_path, PathChoice, AllowUncheckedOpt, CellArg, DurationOpt, JsonOpt, PathOpt, app, console, err_console, fail, finish,
                                  handles_input_errors, json_mode, load_cell_arg)

__all__ = ["execute_cmd"]


@app.command("execute")
@handles_input_errors
def execute_cmd(
    cell: Optional[Path] = CellArg,
    endpoint: str = typer.Option("opc.tcp://127.0.0.1:4840", help="The controller's OPC UA endpoint."),
    out: Path = typer.Option(..., "--out", "-o", parser=out_path, help="Results folder: execution.csv, execution.json, check.json, journal.jsonl."),
    plan: Optional[Path] = typer.Option(None, "--plan", help="A results folder of simulate or plan to execute (default: plan the cell's move)."),
    duration: Optional[str] = DurationOpt,
    path: Optional[PathChoice] = PathOpt,
    force: bool = typer.Option(False, "--force", help="Execute even if the check finds a broken limit."),
    user: Optional[str] = typer.Option(None, help="User name of the session (password: WINGALIGN_PASSWORD or a prompt)."),
    secure: Optional[Path] = typer.Option(None, help="Folder with client-cert.der, client-key.pem, server-cert.der: Basic256Sha256 Sign & Encrypt."),
    max_start_offset: float = typer.Option(1.0, help="Largest shift (mm) of the program to the actual joint positions."),
    link_timeout: Optional[float] = typer.Option(None, help="Seconds without new feedback while moving that count as a lost link (default: the controller's watchdog time)."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
    allow_unchecked: bool = AllowUncheckedOpt,
    as_json: bool = JsonOpt,
):
    """Check the move, load it, start it, heartbeat, record the feedback; stop on a trip."""
    from wingalign.cli.runs import apply_move_options, read_password
    from wingalign.execute.link import LinkLost
    from wingalign.execute.opcua_link import OpcUaLink
    from wingalign.execute.runner import execute_to_folder, execution_verdict, prepare
    from wingalign.execute.serve import check_endpoint

    from wingalign.model.bounds import bounded, bounded_or_none

    json_mode(as_json)
    logging.getLogger("asyncua").setLevel(logging.ERROR)  # its warnings are not the operator's business
    check_endpoint(endpoint)
    link_timeout = bounded_or_none("link_timeout", link_timeout, "--link-timeout")
    max_start_offset = bounded("start_offset", max_start_offset * 1e-3, "--max-start-offset", shown=max_start_offset) * 1e3
    c = apply_move_options(load_cell_arg(cell), duration=duration, path=path)
    prep = prepare(c, plan)
    unchecked = execution_verdict(prep.check, None, allow_unchecked=allow_unchecked)
    if prep.check.feasible and not unchecked.go:  # nothing checked: never sent as a go (--force does not cover it)
        if as_json:
            finish(unchecked, _doc(prep, None, None))
        fail(f"{unchecked.headline()}: nothing was sent", code=1)
    if not prep.check.feasible:
        _print_violations(prep.check)
        if not force:
            if as_json:
                finish(execution_verdict(prep.check, None, allow_unchecked=allow_unchecked), _doc(prep, None, None))
            fail("the move breaks a limit (above): nothing was sent; --force executes it anyway", code=1)
        err_console.print("[bold yellow]--force[/]: executing a move that breaks a limit", highlight=False)
    password = read_password(user) if user else None
    try:
        link = OpcUaLink(endpoint, user=user, password=password, security=secure, cell=c)
    except LinkLost as exc:
        if as_json:
            from wingalign.check.verdict import combine, link_lost

            err_console.print(f"[bold red]link lost:[/] {escape(str(exc))}", highlight=False, soft_wrap=True)
            finish(combine(prep.check.verdict_findings(), link_lost(str(exc))), _doc(prep, None, None))
        fail(str(exc), code=3)
    stop_flag = {"asked": False}

    def on_sigint(signum, frame):
        if stop_flag["asked"]:
            raise KeyboardInterrupt
        stop_flag["asked"] = True
        err_console.print("Ctrl-C: stopping the axes (again to abort)", highlight=False)

    old = signal.signal(signal.SIGINT, on_sigint)
    try:
        with _progress(progress, prep.program.duration) as bar:
            rec = execute_to_folder(link, prep, out, endpoint=endpoint, on_feedback=bar, should_stop=lambda: stop_flag["asked"],
                                    max_start_offset=max_start_offset * 1e-3, link_timeout=link_timeout, on_link_lost=bar.link_lost)
    except KeyboardInterrupt:
        err_console.print(f"interrupted: the record is in {escape(str(out))}", highlight=False)
        if as_json and (out / "execution.json").is_file():
            import json

            record = json.loads((out / "execution.json").read_text(encoding="utf-8"))
            finish(execution_verdict(prep.check, record, allow_unchecked=allow_unchecked), _doc(prep, out, record))
        raise typer.Exit(1)
    finally:
        signal.signal(signal.SIGINT, old)
        link.close()
    if stop_flag["asked"] and not rec.stop_reason:
        rec.stop_reason = "operator"
    record = rec.to_dict()
    verdict = execution_verdict(prep.check, record, allow_unchecked=allow_unchecked)
    if as_json:
        if rec.link_lost_at is not None:
            err_console.print(f"the last feedback before the link was lost: t = {rec.link_lost_at:.3f} s", highlight=False)
        finish(verdict, _doc(prep, out, record))
    _report(rec, out)
    finish(verdict)


def _doc(prep, out, record) -> dict:
    """The --json document: the results folder (None: nothing was sent, nothing written),
    the program sent, the execution record (execution.json's content) and the check."""
    prog = prep.program
    return {"out": None if out is None else str(out), "record": None if out is None else str(out / "execution.json"),
            "sent": record is not None, "program": {"samples": len(prog.t), "axes": list(prog.axes), "duration_s": prog.duration,
                                                    "period_s": prog.period, "plan_hash": prog.plan_hash},
            "execution": record, "check": prep.check.to_dict()}


def _print_violations(res) -> None:
    """The broken limits of a CheckResult, worst first (SI units; wingalign check shows all)."""
    for v in res.violations[:10]:
        where = v["positioner"] + ("" if v["axis"] == "contact" else f".{v['axis']}")
        t = "" if v["time"] is None else f" at t = {v['time']:.3f} s"
        err_console.print(f"limit broken: {escape(where)} {v['quantity']} = {v['worst']:.5g} {v['unit']} (limit {v['limit']:.5g}, margin {v['margin_pct']:.3g} %){t}", highlight=False)
    if len(res.violations) > 10:
        err_console.print(f"... {len(res.violations) - 10} more (wingalign check lists them)", highlight=False)


class _progress:
    """A rich progress bar over the controller's time (a no-op when disabled)."""

    def __init__(self, enabled: bool, duration: float):
        self.enabled = enabled
        self.duration = duration
        self.p = None

    def __enter__(self):
        if self.enabled:
            self.p = Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.completed:.1f}/{task.total:.1f} s"), TimeElapsedColumn(),
                              console=err_console, transient=True)
            self.p.start()
            self.task = self.p.add_task("moving", total=self.duration)
        return self

    def __call__(self, sample) -> None:
        if self.p is not None:
            self.p.update(self.task, completed=min(sample["t"], self.duration), description=sample["state"])

    def link_lost(self, message: str) -> None:
        """Say it at once (the record is written after)."""
        if self.p is not None:
            self.p.stop()
            self.p = None
        err_console.print(f"[bold red]link lost[/]: {escape(message)}", highlight=False)
        err_console.file.flush()

    def __exit__(self, *exc):
        if self.p is not None:
            self.p.stop()
        return False


def _report(rec, out: Path) -> None:
    if rec.link_lost_at is not None:
        err_console.print(f"the last feedback before the link was lost: t = {rec.link_lost_at:.3f} s", highlight=False)
    elif rec.completed:
        console.print(f"completed: peak following error {rec.max_following_error * 1e6:.3f} µm ({rec.max_following_error_axis}), "
                      f"peak internal force {rec.peak_internal_force:.4g} N (estimated from the torques)", highlight=False)
    else:
        from wingalign.station.answer import controller_words

        err_console.print(f"[bold red]stopped[/]: {escape(str(rec.stop_reason))} (controller: {escape(controller_words(rec.state))}"
                          + (f", at standstill at t = {rec.stopped_at:.3f} s" if rec.stopped_at is not None else "") + ")", highlight=False)
    console.print(f"record: {escape(str(out))}/execution.json", highlight=False)
