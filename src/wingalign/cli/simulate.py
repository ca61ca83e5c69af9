"""``wingalign simulate``: plan the cell's move and write the inverse pipeline's results."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from wingalign.cli.common import (out_path, AllowUncheckedOpt, CellArg, DistributionChoice, DistributionOpt, DurationOpt, ForceOpt, JsonOpt, MarginOpt,
                                  PathChoice, PathOpt, RateOpt, app, check_distribution, finish, handles_input_errors, load_cell_arg,
                                  parse_margin_opt)
from wingalign.cli.runs import apply_move_options, move_option_changes, print_peaks, run_and_write  # noqa: F401  (print_peaks: re-exported)

__all__ = ["simulate_cmd", "print_peaks", "apply_move_options", "run_and_write"]


@app.command("simulate")
@handles_input_errors
def simulate_cmd(
    cell: Optional[Path] = CellArg,
    out: Path = typer.Option(Path("out/simulate"), "--out", "-o", parser=out_path, help="Results folder (written atomically)."),
    rate: Optional[float] = RateOpt,
    duration: Optional[str] = DurationOpt,
    path: Optional[PathChoice] = PathOpt,
    distribution: DistributionChoice = DistributionOpt,
    figures: bool = typer.Option(True, help="Write displacement.png and torque.png."),
    report: bool = typer.Option(False, "--report", help="Also write report.html (plots, 3D animation, summary)."),
    margin: Optional[str] = MarginOpt,
    allow_unchecked: bool = AllowUncheckedOpt,
    force: bool = ForceOpt,
    json_out: bool = JsonOpt,
):
    """Plan the move, solve inverse kinematics and dynamics at every sample, check the limits, write the results."""
    distribution = check_distribution(distribution)
    move_option_changes(rate=rate, duration=duration, path=path)  # bad options refused before the cell and the math load
    req = parse_margin_opt(margin)
    c = load_cell_arg(cell)
    c = apply_move_options(c, rate=rate, duration=duration, path=path, distribution=distribution)
    run, verdict, doc = run_and_write(c, out, distribution=distribution, figures=figures, report=report, margin=req,
                                      allow_unchecked=allow_unchecked, force=force, quiet=json_out)
    finish(verdict, doc if json_out else None)
