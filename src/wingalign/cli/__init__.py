"""The ``wingalign`` command line (typer + rich).

Each command lives in a module of this package that registers itself on :data:`app`
(see :mod:`wingalign.cli.common`); they are imported here, so adding a command is adding
a module. Bad input prints a message naming the file, key or point and exits with 2.
"""
from __future__ import annotations

import importlib
import pkgutil

from wingalign.cli.common import app

__all__ = ["app", "main"]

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
