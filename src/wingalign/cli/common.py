"""Shared pieces of the command line: the typer app, the consoles, input-error handling."""
from __future__ import annotations

import contextlib
import functools
import json
import logging
import os
import sys
import tempfile
import time
import traceback
from pathlib import Path
from typing import Optional

import enum

import typer
from rich.console import Console
from rich.markup import escape

from wingalign.model.errors import InputError

__all__ = ["app", "console", "err_console", "fail", "handles_input_errors", "load_cell_arg", "CellArg",
           "RateOpt", "DurationOpt", "PathOpt", "DistributionOpt", "MarginOpt", "AllowUncheckedOpt", "JsonOpt", "JsonDataOpt", "ForceOpt", "PATHS", "DISTRIBUTIONS", "PathChoice", "DistributionChoice", "choice", "check_distribution", "step_progress",
           "finish", "emit_json", "json_mode", "folder_files", "print_verdict", "internal_error", "esc", "out_path"]

#: escape a user-supplied name (cell, positioner, point, file) for rich markup
esc = escape

app = typer.Typer(
    name="wingalign",
    help="Plan, check and simulate the posture alignment of a wing held by N three-axis positioners.",
    no_args_is_help=True,
    add_completion=True,  # --install-completion / --show-completion (bash, zsh, fish, PowerShell)
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)
console = Console()
err_console = Console(stderr=True)

CellArg = typer.Argument(None, help="Cell file (TOML). Default: the built-in paper-2009 case.", show_default=False)
# the move overrides of the commands that simulate the cell's move (see cli/simulate.apply_move_options)
#: the orientation paths and force distributions the options accept
PATHS = ("euler313", "geodesic")
DISTRIBUTIONS = ("min-norm", "optimal")
PathChoice = enum.Enum("PathChoice", {p.replace("-", "_"): p for p in PATHS}, type=str)
DistributionChoice = enum.Enum("DistributionChoice", {p.replace("-", "_"): p for p in DISTRIBUTIONS}, type=str)
#: exceptions a command lets through (typer/click's own: exit codes, usage errors)
PASSTHROUGH = (typer.Exit, typer.Abort, KeyboardInterrupt, SystemExit,
               next(c for c in typer.BadParameter.__mro__ if c.__name__ == "ClickException"))


def choice(value) -> Optional[str]:
    """The plain string of a choice option (an Enum member) or None."""
    return None if value is None else getattr(value, "value", value)
RateOpt = typer.Option(None, help="Samples per second (Hz); default the cell's move.rate.")
DurationOpt = typer.Option(None, help="Move duration: seconds or a time with its unit ('90 s', '1.5 min'); default the cell's move.duration.")
PathOpt = typer.Option(None, help="Orientation path: euler313 (the paper) or geodesic.")
DistributionOpt = typer.Option("min-norm", "--distribution", help="Force distribution: min-norm (the paper) or optimal (QP).")
MarginOpt = typer.Option(None, "--margin", help="Margin every limit must keep, as a percentage, e.g. '10%' (default 0 %).", show_default=False)
AllowUncheckedOpt = typer.Option(False, "--allow-unchecked", help="Accept a run in which nothing could be checked (exit 0, not 1).")
ForceOpt = typer.Option(False, "--force", help="Replace a results folder that holds another run's files (all of them go).")
JsonOpt = typer.Option(False, "--json", help="Print one JSON object (SI units, with the verdict) on stdout instead of the tables.")
#: the --json of a command that judges nothing (records, users, studies): no verdict key
JsonDataOpt = typer.Option(False, "--json", help="Print one JSON object on stdout instead of the tables (SI units, ISO 8601 UTC times).")


def fail(message: str, code: int = 2):
    """Print ``message`` on stderr and exit with ``code`` (2: bad input)."""
    # escape: a message quotes user values such as "[inf, 1.0]" or a path "cells/[draft]/",
    # which rich would otherwise take for markup tags and silently drop
    err_console.print(f"[bold red]error:[/] {escape(message)}", highlight=False, soft_wrap=True)
    raise typer.Exit(code)


def out_path(value) -> Path:
    """The parser of every ``--out``: a Path, but '' is refused by name first (pathlib reads
    '' as '.', so a refusal after it would quote the wrong value)."""
    if isinstance(value, Path):  # a default
        return value
    if str(value).strip() == "":
        fail(f"--out = {value!r}: give a folder (or file) name")
    if "\x00" in str(value):  # the OS refuses it deep inside path resolution (ValueError): name it here
        fail(f"--out = {value!r}: a file name cannot hold a NUL character")
    return Path(value)


def check_distribution(distribution) -> str:
    """The distribution option as a plain string (exit 2 if unknown)."""
    distribution = choice(distribution)
    if distribution not in DISTRIBUTIONS:
        fail(f"--distribution = {distribution!r}: must be one of {', '.join(DISTRIBUTIONS)}")
    return distribution


@contextlib.contextmanager
def step_progress(title: str):
    """A spinner line on stderr for a long step; yields tell(description). Quiet (-q) or
    not a terminal: nothing is drawn, the steps are logged at INFO level."""
    log = logging.getLogger("wingalign")
    if not err_console.is_terminal or log.getEffectiveLevel() > logging.INFO:
        yield lambda what: log.info("%s: %s", title, what)
        return
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    with Progress(SpinnerColumn(), TextColumn(f"{escape(title)}: {{task.description}}"), TimeElapsedColumn(), console=err_console,
                  transient=True) as prog:
        task = prog.add_task("starting", total=None)
        yield lambda what: prog.update(task, description=escape(what))


def internal_error(exc: BaseException) -> None:
    """An unexpected exception: the traceback into a file, one line on stderr, exit 70."""
    try:
        fd, path = tempfile.mkstemp(prefix=f"wingalign-internal-error-{time.strftime('%Y%m%dT%H%M%S')}-", suffix=".txt")
        with os.fdopen(fd, "w") as fh:
            fh.write(f"wingalign internal error\ncommand line: {sys.argv!r}\n\n")
            fh.write("".join(traceback.format_exception(exc)))
        where = path
    except OSError as e2:  # nowhere to write: the traceback goes to stderr after all
        where = f"(could not write the details: {e2}); traceback:\n" + "".join(traceback.format_exception(exc))
    err_console.print(f"[bold red]internal error[/] ({escape(type(exc).__name__)}: {escape(str(exc)[:200])}); details in {escape(where)}",
                      highlight=False, soft_wrap=True)
    raise typer.Exit(70)


def handles_input_errors(fn):
    """Decorator of every command: an InputError -> its message and exit 2 (nothing
    written); any other unexpected exception -> one line and exit 70 (:func:`internal_error`)."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except InputError as exc:
            fail(str(exc))
        except PASSTHROUGH:
            raise
        except Exception as exc:  # noqa: BLE001  the last line of defence: a bug, not bad input
            internal_error(exc)
        finally:
            from wingalign.io.folder import release_all

            release_all()
            if "wingalign.report.worker" in sys.modules:
                sys.modules["wingalign.report.worker"].stop()

    return wrapper


def figures_beside(figures: bool) -> None:
    """Start the drawing process (:mod:`wingalign.report.worker`) of a command that will
    write figures, once its options are valid (``cli.run`` has usually started it already,
    before parsing: :data:`wingalign.cli.DRAW_EARLY`); it imports matplotlib while the
    command computes. The command's ``handles_input_errors`` ends it.

    Worth it where the command computes for longer than the process needs to start and
    import matplotlib: ``servo``. ``simulate``, ``check``, ``plan`` and ``report`` are
    ready to draw sooner, and drawing in their own process is faster for them: they do not
    call this (docs/performance.md has the figures)."""
    if figures:
        from wingalign.report import worker

        if worker.start():  # (already running when cli.run started it early)
            logging.getLogger("wingalign.figures").info("figures: drawn by process %d beside the command", worker.pid())


def print_verdict(verdict) -> None:
    """The verdict's headline (and each reason) on stdout (also with -q)."""
    style = "bold green" if verdict.go else "bold red"
    head, _, rest = verdict.headline().partition(": ")
    quiet, console.quiet = console.quiet, False
    try:
        _print_verdict(verdict, style, head, rest)
    finally:
        console.quiet = quiet


def _print_verdict(verdict, style, head, rest) -> None:
    console.print(f"[{style}]{escape(head)}[/]" + (f": {escape(rest)}" if rest else ""), highlight=False, soft_wrap=True)
    reasons = verdict.reasons
    if len(reasons) > 1:
        for r in reasons[:20]:
            console.print(f"  - {escape(r)}", highlight=False, soft_wrap=True)
        if len(reasons) > 20:
            console.print(f"  ... and {len(reasons) - 20} more (--json lists them all)", highlight=False)


def emit_json(doc, *, line: bool = False) -> None:
    """The one JSON emitter of every ``--json``: ``doc`` as one JSON document on stdout
    (plain types, SI units, no NaN). line: on one line, flushed (the JSON Lines of the
    long-running servers: one line when listening, one when stopped)."""
    from wingalign.io.jsonplain import to_plain

    typer.echo(json.dumps(to_plain(doc), indent=None if line else 1, allow_nan=False))
    if line:
        sys.stdout.flush()


def folder_files(folder) -> list[str]:
    """The files of a results folder, relative to it, as its manifest.json lists them (with
    the manifest itself): what a --json document names as written."""
    from wingalign.io.folder import MANIFEST, read_manifest

    man = read_manifest(Path(folder)) or {}
    return sorted([f["path"] for f in man.get("files", [])] + ([MANIFEST] if man else []))


def json_mode(on: bool) -> bool:
    """With --json (``on``), stdout holds the JSON document only: the tables and lines a
    command prints on :data:`console` are silenced (stderr, errors and prompts remain).
    Returns ``on``."""
    if on:
        console.quiet = True
    return on


def finish(verdict, json_doc: dict | None = None):
    """End a command: print the verdict (or ``json_doc`` with it, for --json) and exit with its code."""
    if json_doc is not None:
        emit_json({**json_doc, "verdict": verdict.to_dict()})
    else:
        print_verdict(verdict)
    raise typer.Exit(int(verdict.exit_code))


def load_cell_arg(path: Optional[Path]):
    """Load the cell named on the command line (None: built-in), exit 2 if bad."""
    from wingalign.io.folder import note_input
    from wingalign.model.cell import builtin_cell_path, load_cell

    cell = load_cell(path)
    note_input(path if path is not None else builtin_cell_path())
    return cell


def is_tty() -> bool:
    return sys.stdout.isatty()


def _version(value: bool):
    if value:
        from wingalign._version import __version__

        console.print(f"wingalign {__version__}")
        raise typer.Exit(0)


def setup_logging(verbose: int = 0, quiet: bool = False) -> None:
    """-v / -vv / -q: the level of the "wingalign" logger (rich's handler, on stderr);
    -q also silences the tables (the verdict line and errors remain)."""
    from rich.logging import RichHandler

    level = logging.ERROR if quiet else (logging.WARNING, logging.INFO, logging.DEBUG)[min(verbose, 2)]
    log = logging.getLogger("wingalign")
    log.handlers[:] = [RichHandler(console=err_console, show_path=False, markup=False, rich_tracebacks=False)]
    log.setLevel(level)
    log.propagate = False
    console.quiet = quiet
    # numpy's floating-point warnings (an overflow from gravity = 1e308, ...) are not the
    # message: every result is checked for non-finite values and refused with one line.
    # -v shows them through the same handler.
    import warnings

    logging.captureWarnings(True)
    pyw = logging.getLogger("py.warnings")
    pyw.handlers[:] = log.handlers
    pyw.propagate = False
    pyw.setLevel(logging.WARNING if verbose >= 1 else logging.CRITICAL)
    if verbose < 1:
        warnings.filterwarnings("ignore", message="(overflow|invalid value|divide by zero|underflow) encountered", category=RuntimeWarning)


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version and exit."),
    verbose: int = typer.Option(0, "--verbose", "-v", count=True, help="More messages on stderr (-v: steps, -vv: debug)."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Only the verdict line and errors."),
):
    """Plan, check and simulate the posture alignment of a wing held by N three-axis positioners.

    Every command ends with one verdict and its exit code: 0 go, 1 no-go, 2 bad input
    (nothing written), 3 lost controller link, 70 internal error."""
    setup_logging(verbose, quiet)


def parse_margin_opt(text: Optional[str]) -> float:
    """--margin '10%' -> 0.1 (exit 2 if malformed)."""
    from wingalign.check.verdict import parse_margin

    return parse_margin(text)
