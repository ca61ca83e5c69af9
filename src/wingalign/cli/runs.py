"""What several commands share: the move options, simulate-and-write, the peaks table, the report files.

Not a command. ``simulate``, ``plan``, ``report``, ``check``, ``servo``, ``measure``,
``controller`` and ``execute`` import from here (and not from each other), so the command modules form no circle.
"""
from __future__ import annotations

import logging
import math
from pathlib import Path

from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn
from rich.table import Table

from wingalign.model.errors import InputError
from wingalign.cli.common import PATHS, check_distribution, choice, console, err_console, esc, fail, step_progress

__all__ = ["apply_move_options", "duration_value", "run_and_write", "print_peaks", "report_files", "REPORT_STEPS", "parse_value", "parse_posture",
           "read_password", "parse_lock", "move_changes"]

REPORT_STEPS = 6  # the progress callbacks of wingalign.report.page.write_report


def duration_value(text, option: str = "--duration") -> float:
    """A duration option: a plain number of seconds or a string with a time unit ("500 ms", "2 min")."""
    from wingalign.model.units import UnitError, to_si

    if text is None:
        return None
    if isinstance(text, (int, float)):
        v = float(text)
    else:
        try:
            v = float(text)
        except ValueError:
            try:
                v = to_si(text, "time")
            except UnitError as exc:
                fail(f"{option} = {text!r}: {exc}")
    from wingalign.model.bounds import BoundError, bounded

    if not math.isfinite(v) or v <= 0:
        fail(f"{option} = {text!r}: must be a positive number of seconds")
    try:
        return bounded("duration", v, option, shown=text)
    except BoundError as exc:
        fail(str(exc))


def apply_move_options(c, *, rate=None, duration=None, path=None, distribution="min-norm"):
    """Override the cell's move from command-line options, checking each (exit 2), and
    bound the work (samples x positioners against memory) before any is done."""
    from wingalign.model.budget import require_samples_bound

    changes = move_option_changes(rate=rate, duration=duration, path=path)
    mv = c.move
    samples = float(changes.get("duration", mv.duration)) * float(changes.get("rate", mv.rate)) + 1
    require_samples_bound(int(min(samples, 1e18)), c.n, distribution)
    return c.with_move(**changes) if changes else c


def move_option_changes(*, rate=None, duration=None, path=None) -> dict:
    """The move keys that ``--rate``, ``--duration`` and ``--path`` set, each checked (exit 2).
    Needs no cell: commands call it before loading one, so a bad option is refused fast."""
    changes = {}
    if rate is not None:
        from wingalign.model.bounds import BoundError, bounded

        try:
            changes["rate"] = bounded("rate", rate, "--rate")
        except BoundError as exc:
            fail(str(exc))
    if duration is not None:
        changes["duration"] = duration_value(duration)
    path = choice(path)
    if path is not None:
        if path not in PATHS:
            fail(f"--path = {path!r}: must be one of {', '.join(PATHS)}")
        changes["path"] = path
    return changes


def parse_max_rms(text: str, unit: str):
    """``--max-rms``: a positive length (plain number: ``unit``) -> m, or None for 'none' / 'off' (no gate)."""
    if text is None or text.strip().lower() in ("none", "off", ""):
        return None
    v = parse_value(text, "length", unit, "--max-rms")
    if not v > 0:
        raise InputError(f"--max-rms = {text!r}: must be a positive length")
    return v


def run_and_write(c, out: Path, *, distribution: str = "min-norm", figures: bool = True, extra_files=None, extra_summary=None, report=False,
                  report_options=None, margin: float = 0.0, findings=(), allow_unchecked: bool = False, force: bool = False, quiet: bool = False):
    """Simulate cell ``c``, check it, and write its results folder atomically; print the peaks.

    Shared by ``simulate``, ``report`` and ``plan``. extra_files: callable(tmp_folder) that
    writes more files into the same atomic folder. extra_summary: dict merged into
    summary.json. report: also write report.html (after extra_files, so it shows what they
    wrote); report_options: keyword options of :func:`wingalign.report.page.build_report`.
    margin: required limit margin (fraction). findings: the verdict findings of parts the
    caller ran (e.g. the plan's measurement). Returns (Run, Verdict, JSON document); the
    verdict is also in summary.json and at the top of the report.
    """
    from wingalign.check.limits import check_run
    from wingalign.check.verdict import combine
    from wingalign.core.simulate import simulate
    from wingalign.io.results import claim, write_run

    distribution = check_distribution(distribution)
    claim(out, force=force)
    with step_progress("simulate") as tell:
        tell(f"{c.move.samples} samples x {c.n} positioners, {distribution} distribution")
        run = simulate(c, distribution=distribution, engine="auto")  # numpy for small runs: no kernel to load
        tell("checking the limits")
        res = check_run(run, margin=margin)
    verdict = combine(list(findings), res.verdict_findings(), allow_unchecked=allow_unchecked, require=("limits",))  # a move's verdict needs its limits checked
    summary_extra = {**(extra_summary or {}), "verdict": verdict.to_dict(), "check": res.to_dict()}
    if report:
        opts = {**(report_options or {}), "check": res, "verdict": verdict}
        extra_files = report_files(run, out, extra_files, **opts)
    write_run(run, out, figures=figures, extra_files=extra_files, extra_summary=summary_extra, force=force)
    if not quiet:
        print_peaks(run)
        console.print(f"wrote {esc(str(out))}/", highlight=False)
    doc = {"out": str(out), "summary": {k: v for k, v in summary_extra.items() if k != "verdict"}}
    return run, verdict, doc


def print_peaks(run) -> None:
    """A rich table of peaks per axis (stroke, speed, force, torque)."""
    import numpy as np

    tab = Table(title=f"{esc(run.cell.name)}: peaks per axis ({run.distribution} distribution)")
    for col in ("axis", "stroke used (mm)", "final S (mm)", "peak speed (mm/s)", "peak accel (mm/s²)", "peak force (N)", "peak torque (N mm)"):
        tab.add_column(col, justify="right")
    used = run.joint.max(0) - run.joint.min(0)
    for i, name in enumerate(run.cell.names):
        for k, ax in enumerate("xyz"):
            tab.add_row(
                esc(f"{name}.{ax}"),
                f"{used[i, k] * 1e3:.3f}",
                f"{run.displacement[-1, i, k] * 1e3:.3f}",
                f"{np.abs(run.velocity[:, i, k]).max() * 1e3:.4f}",
                f"{np.abs(run.acceleration[:, i, k]).max() * 1e3:.4f}",
                f"{np.abs(run.force[:, i, k]).max():.2f}",
                f"{np.abs(run.torque[:, i, k]).max() * 1e3:.3f}",
            )
    console.print(tab)
    console.print(f"peak internal force: {run.internal_force.max():.3g} N")


def report_files(run, out, extra_files=None, **options):
    """A callable(tmp_folder) for :func:`~wingalign.io.results.write_run`: runs ``extra_files`` first
    (e.g. the plan's measurement.json), then writes report.html with a rich progress bar.

    options: keyword options of :func:`wingalign.report.page.build_report` (frames, exaggerate...).
    """
    from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    from wingalign.report.page import load_cell_mesh, write_report

    if "mesh" not in options:
        options["mesh"] = load_cell_mesh(run.cell)  # a bad mesh fails before anything is written

    def write(tmp: Path) -> None:
        if extra_files is not None:
            extra_files(tmp)
        with Progress(SpinnerColumn(), TextColumn("report: {task.description}"), BarColumn(), TimeElapsedColumn(), console=err_console,
                      transient=True, disable=not err_console.is_terminal) as prog:
            task = prog.add_task("starting", total=REPORT_STEPS)

            def step(description: str) -> None:
                prog.update(task, description=description, advance=1)
                if not err_console.is_terminal:  # no bar drawn: the step goes to the log (-v shows it)
                    logging.getLogger("wingalign").info("report: %s", description)

            write_report(run, tmp, out=out, progress=step, **options)  # reads only this run's files (tmp)
            prog.update(task, description="done", completed=REPORT_STEPS)

    return write


def parse_value(text: str, kind: str, unit: str, what: str) -> float:
    """A number (in ``unit`` for lengths) or a string with its own unit. An angle needs its
    unit (model.units.angle_value): a bare non-zero angle is refused showing both readings."""
    import numpy as np

    from wingalign.model.units import UnitError, angle_value, to_si

    s = text.strip()
    if kind == "angle":
        try:
            return angle_value(s)
        except UnitError as exc:
            raise InputError(f"{what} = {text!r}: {exc}") from None
    try:
        x = float(s)
    except ValueError:
        try:
            return to_si(s, kind)
        except UnitError as exc:
            raise InputError(f"{what} = {text!r}: {exc}") from None
    if not np.isfinite(x):
        raise InputError(f"{what} = {text!r}: not a finite number")
    if kind == "length":
        from wingalign.metrology.pointfile import length_unit

        return x * length_unit(unit)
    return x


def parse_posture(text: str, unit: str = "mm", option: str = "--target-posture") -> np.ndarray:
    """``"x,y,z,phi,theta,psi"`` (lengths in ``unit``, angles with their unit, e.g. "0.02 deg") -> (6,) SI posture.
    option: the option's name in error messages."""
    import numpy as np

    parts = [p for p in text.split(",")]
    if len(parts) != 6:
        raise InputError(f"{option} {text!r}: expected 6 comma-separated values x,y,z,phi,theta,psi, got {len(parts)}")
    names = ("x", "y", "z", "phi", "theta", "psi")
    return np.array([parse_value(p, "length" if i < 3 else "angle", unit, f"{option} {names[i]}") for i, p in enumerate(parts)])


def read_password(user: str) -> str:
    """The password of ``user``: the WINGALIGN_PASSWORD environment variable, else a prompt
    (never a command-line argument: it would show in the process list)."""
    import os
    import sys

    import typer

    pw = os.environ.get("WINGALIGN_PASSWORD")
    if pw is None:
        if not sys.stdin.isatty():
            fail(f"--user {user}: no password (set WINGALIGN_PASSWORD or run on a terminal to be asked)")
        pw = typer.prompt(f"password of {user}", hide_input=True)
    return pw


def parse_lock(text: "str | None", unit: str = "mm") -> dict:
    """``"z,theta"`` or ``"z=0.5,theta=-0.022"`` -> {dof: SI value} (unlisted value: 0)."""
    from wingalign.metrology.fit import DOF

    if not text:
        return {}
    out = {}
    for item in text.split(","):
        item = item.strip()
        if not item:
            continue
        name, _, val = item.partition("=")
        name = name.strip().lower()
        if name not in DOF:
            raise InputError(f"--lock {item!r}: unknown degree of freedom {name!r} (choose from {', '.join(DOF)})")
        if name in out:
            raise InputError(f"--lock: {name!r} given twice")
        kind = "length" if name in ("x", "y", "z") else "angle"
        out[name] = parse_value(val, kind, unit, f"--lock {name}") if val.strip() else 0.0
    return out


def move_changes(*, rate=None, duration=None, path=None) -> dict:
    """The move overrides given on the command line, each checked (exit 2): a dict for
    ``Cell.with_move``. Plain Python: commands call it before the cell (and numpy) loads."""
    changes = {}
    if rate is not None:
        from wingalign.model.bounds import BoundError, bounded

        try:
            changes["rate"] = bounded("rate", rate, "--rate")
        except BoundError as exc:
            fail(str(exc))
    if duration is not None:
        if not math.isfinite(duration) or duration <= 0:
            fail(f"--duration = {duration!r}: must be a positive number of seconds")
        changes["duration"] = float(duration)
    if path is not None:
        if path not in ("euler313", "geodesic"):
            fail(f"--path = {path!r}: must be 'euler313' or 'geodesic'")
        changes["path"] = path
    return changes
