"""``wingalign export``: the checked set-points as files for controllers loaded offline."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape

from wingalign.cli.common import out_path, AllowUncheckedOpt, JsonOpt, PathChoice, CellArg, DurationOpt, PathOpt, app, console, err_console, fail, finish, handles_input_errors, json_mode, load_cell_arg
from wingalign.cli.runs import apply_move_options

__all__ = ["export_cmd"]


@app.command("export")
@handles_input_errors
def export_cmd(
    cell: Optional[Path] = CellArg,
    out: Path = typer.Option(..., "--out", "-o", parser=out_path, help="Folder for the files (written atomically), with check.json."),
    fmt: str = typer.Option("csv", "--format", help="csv or parquet (a position-velocity-time table per axis), gcode (a part program per positioner)."),
    plan: Optional[Path] = typer.Option(None, "--plan", help="A results folder of simulate or plan (default: plan the cell's move)."),
    period: Optional[float] = typer.Option(None, help="Seconds between rows / G01 blocks (a multiple of the servo period; default the servo period)."),
    duration: Optional[str] = DurationOpt,
    path: Optional[PathChoice] = PathOpt,
    force: bool = typer.Option(False, "--force", help="Export even if the check finds a broken limit (exit 1; NO-GO in manifest.json and in every file's header)."),
    allow_unchecked: bool = AllowUncheckedOpt,
    json_out: bool = JsonOpt,
):
    """Write the set-points of the checked move as CSV, Parquet or G-code files.

    Exit 0 GO (every limit checked and held); 1 NO-GO: nothing written, or with --force
    the files written with NO-GO in manifest.json and in each file's header; 2 bad input."""
    from wingalign.execute.export import FORMATS, export_program
    from wingalign.execute.runner import prepare
    from wingalign.io.results import atomic_folder, write_json

    from wingalign.check.verdict import combine
    from wingalign.model.bounds import bounded_or_none

    if fmt not in FORMATS:
        fail(f"--format {fmt!r}: choose one of {', '.join(FORMATS)}")
    period = bounded_or_none("period", period, "--period")
    c = apply_move_options(load_cell_arg(cell), duration=duration, path=path)
    prep = prepare(c, plan)
    json_mode(json_out)
    # the one verdict: the move's limits required (nothing checked is a no-go unless --allow-unchecked)
    verdict = combine(prep.check.verdict_findings(), require=("limits",), allow_unchecked=allow_unchecked)
    doc = {"format": fmt, "plan_hash": prep.program.plan_hash, "check": prep.check.to_dict()}
    if not verdict.go and not force:
        if json_out:  # the refusal as a document: the check and its no-go verdict (exit 1)
            finish(verdict, {"out": None, "files": [], **doc})
        fail(f"{verdict.headline()}: nothing was exported; --force exports it anyway (exit 1, NO-GO in every file)"
             + ("" if prep.check.feasible else " (wingalign check lists every broken limit)"), code=1)
    with atomic_folder(out, manifest={"verdict": verdict.to_dict()}) as tmp:
        files = export_program(prep.program, tmp, fmt, period=period, verdict=verdict.headline())
        write_json(tmp / "check.json", {**prep.check.to_dict(), "verdict": verdict.to_dict()})
    if not verdict.go:
        err_console.print(f"[bold yellow]--force[/]: exported a move that is {escape(verdict.label)} (marked so in every file)", highlight=False)
    if json_out:
        finish(verdict, {"out": str(out), "files": [str(Path(f).name) for f in files], **doc})
    console.print(f"{len(files)} {fmt} files in {escape(str(out))} (plan {prep.program.plan_hash[:16]})", highlight=False)
    finish(verdict)
