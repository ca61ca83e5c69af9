"""Shared pieces of the command line: the typer app, the consoles, input-error handling."""
from __future__ import annotations

import functools
import sys
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.markup import escape

from wingalign.model.errors import InputError

__all__ = ["app", "console", "err_console", "fail", "handles_input_errors", "load_cell_arg", "CellArg",
           "RateOpt", "DurationOpt", "PathOpt", "DistributionOpt"]

app = typer.Typer(
    name="wingalign",
    help="Plan, check and simulate the posture alignment of a wing held by N three-axis positioners.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
console = Console()
err_console = Console(stderr=True)

CellArg = typer.Argument(None, help="Cell file (TOML). Default: the built-in paper-2009 case.", show_default=False)
# the move overrides of the commands that simulate the cell's move (see cli/simulate.apply_move_options)
RateOpt = typer.Option(None, help="Samples per second (Hz); default the cell's move.rate.")
DurationOpt = typer.Option(None, help="Move duration (s); default the cell's move.duration.")
PathOpt = typer.Option(None, help="Orientation path: euler313 (the paper) or geodesic.")
DistributionOpt = typer.Option("min-norm", help="Force distribution: min-norm (the paper) or optimal.")


def fail(message: str, code: int = 2):
    """Print ``message`` on stderr and exit with ``code`` (2: bad input)."""
    # escape: a message quotes user values such as "[inf, 1.0]" or a path "cells/[draft]/",
    # which rich would otherwise take for markup tags and silently drop
    err_console.print(f"[bold red]error:[/] {escape(message)}", highlight=False, soft_wrap=True)
    raise typer.Exit(code)


def handles_input_errors(fn):
    """Decorator: an InputError (or a ValueError raised while reading input) -> exit 2."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except InputError as exc:
            fail(str(exc))

    return wrapper


def load_cell_arg(path: Optional[Path]):
    """Load the cell named on the command line (None: built-in), exit 2 if bad."""
    from wingalign.model.cell import load_cell

    return load_cell(path)


def is_tty() -> bool:
    return sys.stdout.isatty()


def _version(value: bool):
    if value:
        from wingalign._version import __version__

        console.print(f"wingalign {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version and exit.")):
    """Plan, check and simulate the posture alignment of a wing held by N three-axis positioners."""
