"""``wingalign simulate``: plan the cell's move and write the inverse pipeline's results."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from wingalign.cli.common import CellArg, DistributionOpt, DurationOpt, PathOpt, RateOpt, app, handles_input_errors, load_cell_arg
from wingalign.cli.runs import apply_move_options, check_distribution, move_changes, print_peaks, run_and_write  # noqa: F401  (re-exported)

__all__ = ["simulate_cmd", "print_peaks", "apply_move_options", "run_and_write"]


@app.command("simulate")
@handles_input_errors
def simulate_cmd(
    cell: Optional[Path] = CellArg,
    out: Path = typer.Option(Path("out/simulate"), "--out", "-o", help="Results folder (written atomically)."),
    rate: Optional[float] = RateOpt,
    duration: Optional[float] = DurationOpt,
    path: Optional[str] = PathOpt,
    distribution: str = DistributionOpt,
    figures: bool = typer.Option(True, help="Write displacement.png and torque.png."),
    report: bool = typer.Option(False, "--report", help="Also write report.html (plots, 3D animation, summary)."),
):
    """Plan the move, solve inverse kinematics and dynamics at every sample, write the results."""
    changes = move_changes(rate=rate, duration=duration, path=path)  # bad options refused before the math loads
    check_distribution(distribution)
    c = load_cell_arg(cell)
    run_and_write(c.with_move(**changes) if changes else c, out, distribution=distribution, figures=figures, report=report)
