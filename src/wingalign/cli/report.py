"""``wingalign report``: simulate the cell's move and write DIR/report.html with the results.

The page is written in the same atomic folder write as ``simulate``'s files (via
:func:`~wingalign.cli.runs.run_and_write`); ``simulate --report`` and ``plan --report``
do the same through :func:`~wingalign.cli.runs.report_files`.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Optional

import typer

from wingalign.cli.common import (out_path, AllowUncheckedOpt, CellArg, DistributionChoice, DistributionOpt, DurationOpt, ForceOpt, JsonOpt, MarginOpt,
                                  PathChoice, PathOpt, RateOpt, app, check_distribution, console, esc, fail, finish, handles_input_errors,
                                  load_cell_arg, parse_margin_opt)
from wingalign.cli.runs import apply_move_options, report_files, run_and_write  # noqa: F401  (report_files: re-exported)

__all__ = ["report_cmd", "report_files"]


@app.command("report")
@handles_input_errors
def report_cmd(
    cell: Optional[Path] = CellArg,
    out: Path = typer.Option(Path("out/report"), "--out", "-o", parser=out_path, help="Results folder (written atomically); gets report.html and simulate's files."),
    rate: Optional[float] = RateOpt,
    duration: Optional[str] = DurationOpt,
    path: Optional[PathChoice] = PathOpt,
    distribution: DistributionChoice = DistributionOpt,
    figures: bool = typer.Option(True, help="Write displacement.png and torque.png too."),
    frames: int = typer.Option(100, help="Frames of the 3D animation (the samples are subsampled evenly)."),
    exaggerate: float = typer.Option(1.0, help="Display factor on the wing's motion in the 3D view (1 = true motion)."),
    margin: Optional[str] = MarginOpt,
    allow_unchecked: bool = AllowUncheckedOpt,
    force: bool = ForceOpt,
    json_out: bool = JsonOpt,
):
    """Simulate the move and write report.html: verdict, 3D animation, per-axis plots with limits, summary, provenance."""
    if not 2 <= frames <= 2000:
        fail(f"--frames = {frames!r}: must be between 2 and 2000")
    if not (math.isfinite(exaggerate) and 0 < exaggerate <= 1e6):
        fail(f"--exaggerate = {exaggerate!r}: must be a positive factor (at most 1e6)")
    from wingalign.io.results import claim

    distribution = check_distribution(distribution)
    req = parse_margin_opt(margin)
    claim(out, force=force)
    c = load_cell_arg(cell)
    c = apply_move_options(c, rate=rate, duration=duration, path=path, distribution=distribution)
    run, verdict, doc = run_and_write(c, out, distribution=distribution, figures=figures, report=True, margin=req, allow_unchecked=allow_unchecked,
                                      force=force, quiet=json_out, report_options={"frames": frames, "exaggerate": exaggerate})
    if not json_out:
        console.print(f"report: {esc(str(out / 'report.html'))}", highlight=False)
    finish(verdict, {**doc, "report": str(out / "report.html")} if json_out else None)
