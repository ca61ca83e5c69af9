"""Passwords as NIST SP 800-63B (rev. 3, section 5.1.1.2, "memorized secrets") says, for
the station's users and the OPC UA controller's users alike.

:func:`check_password` accepts a password of at least :data:`MIN_LENGTH` characters
(after Unicode NFKC normalization, counted as characters, not bytes) and up to
:data:`MAX_LENGTH` (long pass phrases welcome: NIST asks for at least 64), with no
composition rules (no "a digit and a symbol"), and refuses:

* one made of white space only (eight spaces are not a secret);
* one in the list of common passwords shipped in the package
  (``wingalign/data/common-passwords.txt``, made from public lists of breached passwords:
  its header says which), compared case-insensitively;
* one character repeated (``aaaaaaaa``) or a run of consecutive characters
  (``12345678``, ``abcdefgh``, ``87654321``);
* the user's own name, or the name of the tool (context-specific words).

The refusal says why, never which list entry matched beyond the rule. Layer 0: imports
nothing of wingalign but :mod:`wingalign.model.errors`.
"""
from __future__ import annotations

import functools
import unicodedata
from importlib import resources

from wingalign.model.errors import InputError

__all__ = ["PasswordError", "check_password", "common_passwords", "MIN_LENGTH", "MAX_LENGTH"]

MIN_LENGTH = 8
MAX_LENGTH = 1024


class PasswordError(InputError):
    """A password that cannot be used (exit 2; the station shows it at the field)."""


@functools.lru_cache(maxsize=1)
def common_passwords() -> frozenset:
    """The shipped list of common passwords, normalized and case-folded."""
    text = resources.files("wingalign").joinpath("data/common-passwords.txt").read_text(encoding="utf-8")
    return frozenset(_fold(ln.strip()) for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#"))


def _fold(s: str) -> str:
    return unicodedata.normalize("NFKC", s).casefold()


def _sequential(s: str) -> bool:
    """One character repeated, or every next character one code point up (or down)."""
    steps = {ord(b) - ord(a) for a, b in zip(s, s[1:])}
    return len(steps) == 1 and steps <= {-1, 0, 1}


def check_password(password, *, user: str | None = None, what: str = "password") -> str:
    """``password`` if it may be used (see the module text), else :class:`PasswordError`
    naming ``what`` and the rule broken (not the password)."""
    if not isinstance(password, str):
        raise PasswordError(f"{what}: not a text")
    p = unicodedata.normalize("NFKC", password)
    if len(p) < MIN_LENGTH:
        raise PasswordError(f"{what}: at least {MIN_LENGTH} characters ({len(p)} given)")
    if len(p) > MAX_LENGTH:
        raise PasswordError(f"{what}: at most {MAX_LENGTH} characters")
    if not p.strip():
        raise PasswordError(f"{what}: white space only; choose a pass phrase with words in it")
    f = p.casefold()
    if f in common_passwords() or f.strip() in common_passwords():
        raise PasswordError(f"{what}: one of the most common passwords (breached and guessed first); choose another, "
                            "a few unrelated words make a good one")
    if _sequential(f):
        raise PasswordError(f"{what}: a repeated or consecutive run of characters; choose another")
    if user and f in (_fold(user), _fold(user) * 2):
        raise PasswordError(f"{what}: the user's own name; choose another")
    return password
