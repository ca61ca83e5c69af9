"""The web forms' input as typed, and their errors in words for a person at a browser.

:func:`read_new_session` turns the new-session form's fields (strings, as typed) into an
:class:`~wingalign.station.actions.NewSession` or a message per field; the page then
comes back with each message beside its field and every typed value kept.
:func:`web_message` rewrites a message written for the command line (a temporary server
path, "fix --unit", "pass --allow-missing") into one for the page.
"""
from __future__ import annotations

import math
import re

__all__ = ["NEW_FIELDS", "read_new_session", "web_message", "errors_of"]

#: the new-session form's fields besides the files, with their labels and defaults
NEW_FIELDS = {"cell": "cell", "unit": "unit", "x": "x", "y": "y", "z": "z", "phi": "phi", "theta": "theta", "psi": "psi",
              "tolerance": "tolerance", "angle_tolerance": "angle tolerance"}

_FLAG_WORDS = [
    (re.compile(r"--unit\s+'([^']*)'\s*:"), r"the unit '\1':"),
    (re.compile(r"(convert one file or )fix --unit"), r"\1choose the right unit"),
    (re.compile(r"both read in --unit (\S+?)\)"), r"both read in \1)"),
    (re.compile(r"fix the names or pass --allow-missing to fit the (\d+) common points"),
     r"fix the names (the station fits only when every nominal point was measured; \1 are in both files)"),
    (re.compile(r"\s*\((?:wingalign|run) [^)]*\)"), ""),
]
_PATH = re.compile(r"(?<![\w.:])(?:/[\w.\-+@]+){2,}")
_FLAG = re.compile(r"(?<![\w-])--([a-z][a-z-]*)")


def web_message(text: str) -> str:
    """A message for the page: server paths cut to their file name, command-line advice
    said in words of the form."""
    out = str(text)
    for pat, repl in _FLAG_WORDS:
        out = pat.sub(repl, out)
    out = _PATH.sub(lambda m: m.group(0).rsplit("/", 1)[-1], out)
    return _FLAG.sub(lambda m: "the " + m.group(1).replace("-", " ") + " setting", out)


def _number(errors: dict, field: str, text: str | None, *, positive: bool = False, optional: bool = False):
    t = (text or "").strip()
    if not t:
        if optional:
            return None
        errors[field] = "enter a number"
        return None
    try:
        v = float(t)
    except ValueError:
        errors[field] = f"'{t}' is not a number"
        return None
    if not math.isfinite(v):
        errors[field] = f"'{t}' is not a finite number"
    elif positive and not v > 0:
        errors[field] = f"must be more than 0 (got {t})"
    return v


def _angle(errors: dict, field: str, text: str | None, *, positive: bool = False):
    """An angle typed with its unit, in degrees (None when empty); a bare non-zero number is
    refused with both readings (:func:`wingalign.station.actions.angle_field`)."""
    from fastapi import HTTPException

    from wingalign.station.actions import angle_field

    try:
        return angle_field(field, text, positive=positive)
    except HTTPException as exc:
        errors.update(errors_of(exc.detail))
        return None


def read_new_session(values: dict):
    """(NewSession or None, {field: message}) from the typed values (strings)."""
    from wingalign.station.actions import NewSession

    errors: dict[str, str] = {}
    target = [_number(errors, k, values.get(k)) for k in ("x", "y", "z")]
    target += [_angle(errors, k, values.get(k)) or 0.0 for k in ("phi", "theta", "psi")]
    tol = _number(errors, "tolerance", values.get("tolerance"), positive=True)
    angle = _angle(errors, "angle_tolerance", values.get("angle_tolerance"), positive=True)
    if not (values.get("cell") or "").strip():
        errors["cell"] = "choose a cell"
    if errors:
        return None, errors
    return NewSession(cell=values["cell"], target_mm_deg=tuple(target), tolerance_mm=tol, angle_tolerance_deg=angle,
                      unit=(values.get("unit") or "mm").strip()), {}


def errors_of(detail) -> dict:
    """{field: message in words} of an HTTP 422 detail (the API's [{loc, msg}] list or a text)."""
    if isinstance(detail, list):
        out = {}
        for e in detail:
            loc = e.get("loc") or ["", "input"]
            out.setdefault(str(loc[-1]), web_message(e.get("msg", "")))
        return out
    return {"input": web_message(str(detail))}
