"""Reading user files safely: regular files of a sane size only, numbers of a plain grammar.

A named pipe would block a read forever and ``/dev/zero`` never ends, so
:func:`read_user_bytes` refuses anything but a regular file, and files above a size
bound. :func:`plain_number` accepts ASCII decimal numbers only: Python's ``float`` also
takes ``6_17.07`` and Arabic-Indic digits, which no tracker export means.
"""
from __future__ import annotations

import os
import re
import stat
from pathlib import Path

from wingalign.model.errors import InputError

__all__ = ["read_user_bytes", "plain_number", "NUMBER", "MAX_FILE_BYTES"]

#: the largest user file read (cell files, point files, joint files, meshes are bounded by their readers)
MAX_FILE_BYTES = 64 << 20
#: an ASCII decimal number: sign, digits with an optional point, optional exponent
NUMBER = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]{1,4})?", re.ASCII)


def read_user_bytes(path, what: str, error=InputError, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a user file; ``error(message)`` if it is not a regular file of at most ``limit`` bytes."""
    p = Path(path)
    try:
        st = os.stat(p)
    except FileNotFoundError:
        raise error(f"{p}: cannot read the {what}: no such file") from None
    except OSError as exc:
        raise error(f"{p}: cannot read the {what} ({exc.strerror or exc})") from None
    if stat.S_ISDIR(st.st_mode):
        raise error(f"{p}: is a folder, not a {what}")
    if not stat.S_ISREG(st.st_mode):
        raise error(f"{p}: is not a regular file (a pipe, device or socket): give a {what} on disk")
    if st.st_size > limit:
        raise error(f"{p}: {st.st_size} bytes is too large for a {what} (at most {limit} bytes)")
    try:
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as fh:
            if not stat.S_ISREG(os.fstat(fh.fileno()).st_mode):  # swapped between stat and open
                raise error(f"{p}: is not a regular file: give a {what} on disk")
            data = fh.read(limit + 1)
    except OSError as exc:
        raise error(f"{p}: cannot read the {what} ({exc.strerror or exc})") from None
    if len(data) > limit:
        raise error(f"{p}: too large for a {what} (at most {limit} bytes)")
    return data


def read_user_toml(path, what: str, error=InputError, limit: int = 4 << 20) -> tuple[dict, bytes]:
    """(the parsed TOML, its bytes) of the user's file ``path`` (``what``: "cell file",
    "join file", for the messages); not TOML, not UTF-8 or nested too deep: ``error``
    naming the file."""
    import tomllib

    p = Path(path)
    raw = read_user_bytes(p, what, error=error, limit=limit)  # no FIFO, no /dev/zero
    try:
        return tomllib.loads(raw.decode("utf-8")), raw
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise error(f"{p}: not a valid TOML file ({exc})") from None
    except RecursionError:
        raise error(f"{p}: not a usable TOML file (nested too deep)") from None


def plain_number(text: str) -> float | None:
    """float(text) if ``text`` is an ASCII decimal number (no '_', no other digits), else None."""
    s = text.strip()
    if not NUMBER.fullmatch(s):
        return None
    return float(s)
