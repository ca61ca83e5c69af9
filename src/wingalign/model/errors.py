"""Exceptions of wingalign. Every bad-input error derives from :class:`InputError`;
the command line prints its message and exits with code 2, writing nothing."""
from __future__ import annotations

__all__ = ["InputError", "CellError"]


class InputError(ValueError):
    """Bad input from a user file or argument; the message names the file, key or point
    and the value."""


class CellError(InputError):
    """A cell (file, or one built through the API) that cannot be used; the message
    names the file or cell, the key and the value."""
