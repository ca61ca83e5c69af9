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

from wingalign.cli.common import CellArg, DistributionOpt, DurationOpt, PathOpt, RateOpt, app, console, fail, handles_input_errors, load_cell_arg
from wingalign.cli.runs import check_distribution, move_changes, report_files, run_and_write  # noqa: F401  (report_files: re-exported)

__all__ = ["report_cmd", "report_files"]


@app.command("report")
@handles_input_errors
def report_cmd(
    cell: Optional[Path] = CellArg,
    out: Path = typer.Option(Path("out/report"), "--out", "-o", help="Results folder (written atomically); gets report.html and simulate's files."),
    rate: Optional[float] = RateOpt,
    duration: Optional[float] = DurationOpt,
    path: Optional[str] = PathOpt,
    distribution: str = DistributionOpt,
    figures: bool = typer.Option(True, help="Write displacement.png and torque.png too."),
    frames: int = typer.Option(100, help="Frames of the 3D animation (the samples are subsampled evenly)."),
    exaggerate: float = typer.Option(1.0, help="Display factor on the wing's motion in the 3D view (1 = true motion)."),
):
    """Simulate the move and write report.html: 3D animation, per-axis plots with limits, summary, provenance."""
    if frames < 2:
        fail(f"--frames = {frames!r}: need at least 2 frames")
    if not (math.isfinite(exaggerate) and exaggerate > 0):
        fail(f"--exaggerate = {exaggerate!r}: must be a positive factor")
    changes = move_changes(rate=rate, duration=duration, path=path)
    check_distribution(distribution)
    c = load_cell_arg(cell)
    run_and_write(c.with_move(**changes) if changes else c, out, distribution=distribution, figures=figures, report=True, report_options={"frames": frames, "exaggerate": exaggerate})
    console.print(f"report: {out / 'report.html'}")
