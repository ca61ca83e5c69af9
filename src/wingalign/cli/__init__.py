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
    app()
