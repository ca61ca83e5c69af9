"""``wingalign simulate``: plan the cell's move and write the inverse pipeline's results."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import numpy as np
import typer
from rich.table import Table

from wingalign.cli.common import CellArg, DistributionOpt, DurationOpt, PathOpt, RateOpt, app, console, fail, handles_input_errors, load_cell_arg

__all__ = ["simulate_cmd", "print_peaks"]


def print_peaks(run) -> None:
    """A rich table of peaks per axis (stroke, speed, force, torque)."""
    tab = Table(title=f"{run.cell.name}: peaks per axis ({run.distribution} distribution)")
    for col in ("axis", "stroke used (mm)", "final S (mm)", "peak speed (mm/s)", "peak accel (mm/s²)", "peak force (N)", "peak torque (N mm)"):
        tab.add_column(col, justify="right")
    used = run.joint.max(0) - run.joint.min(0)
    for i, name in enumerate(run.cell.names):
        for k, ax in enumerate("xyz"):
            tab.add_row(
                f"{name}.{ax}",
                f"{used[i, k] * 1e3:.3f}",
                f"{run.displacement[-1, i, k] * 1e3:.3f}",
                f"{np.abs(run.velocity[:, i, k]).max() * 1e3:.4f}",
                f"{np.abs(run.acceleration[:, i, k]).max() * 1e3:.4f}",
                f"{np.abs(run.force[:, i, k]).max():.2f}",
                f"{np.abs(run.torque[:, i, k]).max() * 1e3:.3f}",
            )
    console.print(tab)
    console.print(f"peak internal force: {run.internal_force.max():.3g} N")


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
    c = load_cell_arg(cell)
    c = apply_move_options(c, rate=rate, duration=duration, path=path)
    run_and_write(c, out, distribution=distribution, figures=figures, report=report)


def run_and_write(c, out: Path, *, distribution: str = "min-norm", figures: bool = True, extra_files=None, extra_summary=None, report=False, report_options=None):
    """Simulate cell ``c`` and write its results folder atomically; print the peaks.

    Shared by ``simulate`` and ``plan``. extra_files: callable(tmp_folder) that writes
    more files into the same atomic folder. extra_summary: dict merged into summary.json.
    report: also write report.html (after extra_files, so it shows what they wrote);
    report_options: keyword options of :func:`wingalign.report.page.build_report`.
    Returns the :class:`~wingalign.core.simulate.Run`.
    """
    from wingalign.io.results import write_run
    from wingalign.core.simulate import simulate

    if distribution not in ("min-norm", "optimal"):
        fail(f"--distribution = {distribution!r}: must be 'min-norm' or 'optimal'")
    run = simulate(c, distribution=distribution)
    if extra_summary:
        run.extra.setdefault("summary", {}).update(extra_summary)
    if report:
        from wingalign.cli.report import report_files

        extra_files = report_files(run, out, extra_files, **(report_options or {}))
    write_run(run, out, figures=figures, extra_files=extra_files)
    print_peaks(run)
    console.print(f"wrote {out}/")
    return run


def apply_move_options(c, *, rate=None, duration=None, path=None):
    """Override the cell's move from command-line options, checking each (exit 2)."""
    changes = {}
    if rate is not None:
        if not np.isfinite(rate) or rate <= 0:
            fail(f"--rate = {rate!r}: must be a positive number of Hz")
        changes["rate"] = float(rate)
    if duration is not None:
        if not np.isfinite(duration) or duration <= 0:
            fail(f"--duration = {duration!r}: must be a positive number of seconds")
        changes["duration"] = float(duration)
    if path is not None:
        if path not in ("euler313", "geodesic"):
            fail(f"--path = {path!r}: must be 'euler313' or 'geodesic'")
        changes["path"] = path
    return c.with_move(**changes) if changes else c
