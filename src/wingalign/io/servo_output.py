"""Files of the servo simulation: servo.csv, servo.json, monte_carlo.json, monte_carlo.csv and the figures.

Folders are written atomically (:func:`wingalign.io.results.atomic_folder`): a failure
leaves no partial output. The figures come from :mod:`wingalign.report.servo_plots`.
"""
from __future__ import annotations

from pathlib import Path

from wingalign.io.results import atomic_folder, write_csv, write_json

__all__ = ["write_servo", "write_monte_carlo", "write_servo_files", "write_monte_carlo_files"]


def _write_servo_csv(path: Path, run) -> None:
    """servo.csv: the numeric columns of ``run`` (``%.12g``) and the state as text, SI."""
    write_csv(path, run.columns, run.numeric_table(), fmt="%.12g", text=run.state_names())


def write_servo_files(folder: Path, run, *, figures: bool = True, verdict: dict | None = None) -> None:
    """servo.csv, servo.json (with the verdict, if given) and (figures) servo.png, servo_errors.png, servo_torque.png into folder."""
    folder = Path(folder)
    calls = ()
    if figures:
        from wingalign.report import servo_plots

        calls = servo_plots.servo_figure_calls(run, folder)
    from wingalign.report.worker import drawing

    with drawing(calls):  # drawn beside servo.csv (report.worker)
        _write_servo_csv(folder / "servo.csv", run)
        write_json(folder / "servo.json", {**run.summary(), **({"verdict": verdict} if verdict else {})})


def write_monte_carlo_files(folder: Path, mc, *, figures: bool = True) -> None:
    """monte_carlo.json, monte_carlo.csv and (figures) monte_carlo.png into folder."""
    folder = Path(folder)
    write_json(folder / "monte_carlo.json", mc.summary())
    cols, data = mc.table()
    write_csv(folder / "monte_carlo.csv", cols, data)
    if figures:
        from wingalign.report import servo_plots

        servo_plots.monte_carlo_figure(mc, folder / "monte_carlo.png")


def write_servo(run, out, *, figures: bool = True, monte_carlo=None, verdict: dict | None = None, force: bool = False) -> Path:
    """Write the servo results folder atomically (results.atomic_folder). Returns it.

    run: a :class:`~wingalign.servo.run.ServoRun`; monte_carlo: an optional
    :class:`~wingalign.servo.montecarlo.MonteCarlo` whose files go into the same folder.
    verdict: the command's verdict (plain dict), written into servo.json and the manifest.
    force: replace a folder holding another run.
    """
    out = Path(out)
    with atomic_folder(out, force=force, manifest={"verdict": verdict} if verdict else None) as tmp:
        write_servo_files(tmp, run, figures=figures, verdict=verdict)
        if monte_carlo is not None:
            write_monte_carlo_files(tmp, monte_carlo, figures=figures)
    return out


def write_monte_carlo(mc, out, *, figures: bool = True, force: bool = False) -> Path:
    """Write the Monte Carlo files as a results folder of their own, atomically."""
    out = Path(out)
    with atomic_folder(out, force=force) as tmp:
        write_monte_carlo_files(tmp, mc, figures=figures)
    return out
