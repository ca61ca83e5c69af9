"""The ``wingalign`` command line (typer + rich).

Each command lives in a module of this package that registers itself on :data:`app`
(see :mod:`wingalign.cli.common`); they are imported here, so adding a command is adding
a module. Bad input prints a message naming the file, key or point and exits with 2.
"""
from __future__ import annotations

import importlib
import pkgutil

from wingalign.cli.common import app

__all__ = ["app", "main", "run"]

for _mod in sorted(m.name for m in pkgutil.iter_modules(__path__)):
    if _mod != "common":
        importlib.import_module(f"{__name__}.{_mod}")


def main() -> None:  # console-script entry point
    """Run the app; an exception that escapes a command (a bug) ends in one line and exit 70."""
    import sys

    from wingalign.cli.common import PASSTHROUGH, internal_error

    try:
        app()
    except PASSTHROUGH:
        raise
    except Exception as exc:  # noqa: BLE001
        try:
            internal_error(exc)
        except PASSTHROUGH as e:
            sys.exit(getattr(e, "exit_code", 70))


#: commands whose figures are their last step's critical path: their drawing process starts
#: before the command line is even parsed (cli.common.figures_beside starts it otherwise)
DRAW_EARLY = ("servo",)


def _draw_early(argv) -> None:
    """Start the drawing process (report.worker) of a :data:`DRAW_EARLY` command at once: its
    matplotlib import then runs while this process loads the command line (about 0.2 s) and
    computes. A refused command ends it with itself (it was sent nothing: killed at exit)."""
    command = next((a for a in argv if not a.startswith("-")), None)  # after the global options (-v, -q)
    if command in DRAW_EARLY and not {"--no-figures", "--help", "-h"} & set(argv):
        from wingalign.report import worker

        worker.start()


def run() -> None:  # the console script and ``python -m wingalign``
    """:func:`main`, then end the process without the interpreter's teardown.

    Tearing down the modules of a command that loaded numpy, scipy, matplotlib, pydantic and
    typer costs 0.15-0.25 s of CPU after the command is done (every module's namespace
    emptied, a full garbage collection), nearly a fifth of a whole ``simulate``. Here the
    command's exit code is taken, the ``atexit`` handlers run (logging's flush, the drawing
    process's stop, ...), stdout and stderr are flushed, and the process ends with
    :func:`os._exit`. Every file a command writes is closed by then (results folders are
    committed inside the command; the records commit each step). Only when the main thread
    is the last one: with other threads alive the interpreter's own exit waits for them.
    """
    import os
    import sys
    import threading

    import wingalign.report

    wingalign.report.batch_process = True  # matplotlib without its artists' set() docstrings (report.plots._mpl)
    _draw_early(sys.argv[1:])
    try:
        main()
        code = 0
    except SystemExit as exc:
        code = exc.code
    if threading.active_count() > 1:
        sys.exit(code)
    if code is None:
        code = 0
    elif not isinstance(code, int):  # sys.exit("message"): printed, exit 1 (what the interpreter does)
        print(code, file=sys.stderr)
        code = 1
    import atexit

    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe (``wingalign ... | head``): nothing more to say
            pass
    os._exit(code)
