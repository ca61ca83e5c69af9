"""Exceptions of wingalign. Every bad-input error derives from :class:`InputError`;
the command line prints its message and exits with code 2, writing nothing."""
from __future__ import annotations

__all__ = ["InputError", "CellError", "shown"]


class InputError(ValueError):
    """Bad input from a user file or argument; the message names the file, key or point
    and the value."""


class CellError(InputError):
    """A cell (file, or one built through the API) that cannot be used; the message
    names the file or cell, the key and the value."""


#: the longest value a message quotes whole (a 2.5 MB array is cut, with its length)
SHOWN_CHARS = 80


def shown(value, limit: int = SHOWN_CHARS) -> str:
    """``repr(value)`` for a message, cut to about ``limit`` characters with the total
    length said ("[1.0, 2.0, ... (2500012 characters)")."""
    text = repr(value)
    if len(text) <= limit:
        return text
    return f"{text[:limit - 20]}... ({len(text)} characters)"
