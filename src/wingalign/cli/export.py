"""``wingalign export``: the checked set-points as files for controllers loaded offline."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
from rich.markup import escape

from wingalign.cli.common import out_path, JsonOpt, PathChoice, CellArg, DurationOpt, PathOpt, app, console, emit_json, err_console, fail, finish, handles_input_errors, json_mode, load_cell_arg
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
    force: bool = typer.Option(False, "--force", help="Export even if the check finds a broken limit."),
    json_out: bool = JsonOpt,
):
    """Write the set-points of the checked move as CSV, Parquet or G-code files."""
    from wingalign.execute.export import FORMATS, export_program
    from wingalign.execute.runner import prepare
    from wingalign.io.results import atomic_folder, write_json

    if fmt not in FORMATS:
        fail(f"--format {fmt!r}: choose one of {', '.join(FORMATS)}")
    c = apply_move_options(load_cell_arg(cell), duration=duration, path=path)
    prep = prepare(c, plan)
    json_mode(json_out)
    if not prep.check.feasible and not force:
        if json_out:  # the refusal as a document: the check and its no-go verdict (exit 1)
            from wingalign.check.verdict import combine

            finish(combine(prep.check.verdict_findings()), {"out": None, "format": fmt, "files": [], "plan_hash": prep.program.plan_hash,
                                                            "check": prep.check.to_dict()})
        worst = prep.check.violations[0]
        fail(f"the move breaks a limit ({worst['positioner']} {worst['axis']} {worst['quantity']}, margin {worst['margin_pct']:.3g} %; wingalign check lists all): "
             "nothing was exported; --force exports it anyway", code=1)
    with atomic_folder(out) as tmp:
        files = export_program(prep.program, tmp, fmt, period=period)
        write_json(tmp / "check.json", prep.check.to_dict())
    if not prep.check.feasible:
        err_console.print("[bold yellow]--force[/]: the exported move breaks a limit", highlight=False)
    if json_out:
        emit_json({"out": str(out), "format": fmt, "files": [str(Path(f).name) for f in files], "plan_hash": prep.program.plan_hash,
                   "check": prep.check.to_dict()})
        return
    console.print(f"{len(files)} {fmt} files in {escape(str(out))} (plan {prep.program.plan_hash[:16]})", highlight=False)
