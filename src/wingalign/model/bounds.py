"""The bounds of every value a user gives: one set of rules for the command line, the
study file, the station's forms and its API.

A value is refused (:class:`BoundError`, an :class:`~wingalign.model.errors.InputError`:
exit 2 on the command line, 422 naming the field at the station) when it is not a
finite number, or lies outside its rule's range. Each rule names a quantity (SI inside:
m, rad, s, Hz; counts are integers) and its closed or open ends; :func:`bounded` checks
one value against the rule of that name and returns it (a float, or an int for counts).

The ranges are what a wing-alignment cell can mean, with room to spare, not what the
code happens to survive: a tolerance is more than 0 and at most 100 mm (a wing 146 mm off
"in tolerance" is no alignment); a heartbeat watchdog or a link timeout at most 60 s (a
controller that cannot tell for a minute that its client is gone does not fail safe);
a study at most a million runs. ``inf`` and ``nan`` are never in range.

Layer 0: imports nothing of wingalign but :mod:`wingalign.model.errors`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from wingalign.model.errors import InputError, shown

__all__ = ["Rule", "RULES", "BoundError", "bounded", "bounded_or_none", "describe"]


class BoundError(InputError):
    """A value out of its rule's range or not finite. ``field`` names the option, key or
    form field; ``value`` is the value as given."""

    def __init__(self, field: str, value, message: str):
        super().__init__(message)
        self.field, self.value = field, value


@dataclass(frozen=True)
class Rule:
    """lo/hi: the range's ends (SI); lo_open/hi_open: whether the end itself is excluded;
    unit: the SI unit shown; show: (scale, unit) to show the ends in (mm for lengths);
    integer: a count (a whole number)."""

    lo: float
    hi: float
    unit: str = ""
    lo_open: bool = False
    hi_open: bool = False
    integer: bool = False
    show: tuple = (1.0, "")

    def holds(self, v: float) -> bool:
        if not math.isfinite(v):
            return False
        if v < self.lo or (self.lo_open and v == self.lo) or v > self.hi or (self.hi_open and v == self.hi):
            return False
        return not self.integer or float(v).is_integer()

    def range_text(self) -> str:
        scale, unit = self.show if self.show[1] else (1.0, self.unit)
        lo, hi = "(" if self.lo_open else "[", ")" if self.hi_open else "]"
        u = f" {unit}" if unit else ""
        kind = "a whole number in " if self.integer else ""
        return f"{kind}{lo}{self.lo * scale:g}, {self.hi * scale:g}{hi}{u}"


_MM = (1e3, "mm")
_DEG = (180.0 / math.pi, "deg")

#: every bounded value by name (SI)
RULES: dict[str, Rule] = {
    # tolerances of the wing's position and orientation
    "tolerance.position": Rule(0.0, 0.1, "m", lo_open=True, show=_MM),
    "tolerance.angle": Rule(0.0, 0.1, "rad", lo_open=True, show=_DEG),
    "confidence": Rule(0.0, 1.0, lo_open=True, hi_open=True),
    # a posture's coordinates (lengths in {F}, Euler angles)
    "posture.position": Rule(-100.0, 100.0, "m", show=_MM),
    "posture.angle": Rule(-2 * math.pi, 2 * math.pi, "rad", show=_DEG),
    # times
    "duration": Rule(0.0, 1e9, "s", lo_open=True),  # the work budget refuses what is too long to sample
    "period": Rule(0.0, 3600.0, "s", lo_open=True),
    "watchdog": Rule(0.0, 60.0, "s", lo_open=True),
    "link_timeout": Rule(0.0, 60.0, "s", lo_open=True),
    "timeout": Rule(0.0, 86400.0, "s", lo_open=True),
    # rates
    "rate": Rule(0.0, 1e10, "Hz", lo_open=True),  # the work budget (model.budget) refuses what is too much for the machine
    "speed": Rule(0.0, 1e6, "", lo_open=True),
    "sim_speed": Rule(0.0, 1e6, ""),
    # lengths
    "start_offset": Rule(0.0, 0.1, "m", show=_MM),
    "sigma.length": Rule(0.0, 0.1, "m", show=_MM),
    "sigmas": Rule(0.0, 100.0, ""),
    # counts
    "runs": Rule(1, 1_000_000, integer=True),
    "max_samples": Rule(2, 100_000_000, integer=True),
    "max_iterations": Rule(0, 100, integer=True),
    "max_reject": Rule(0, 100_000, integer=True),
    "workers": Rule(1, 4096, integer=True),
    "batch": Rule(1, 1_000_000, integer=True),
    "configs": Rule(1, 100_000, integer=True),
}


def _number(field: str, value) -> float:
    if isinstance(value, bool):
        raise BoundError(field, value, f"{field} = {value!r}: not a number")
    try:
        return float(value)
    except (TypeError, ValueError, OverflowError):
        raise BoundError(field, value, f"{field} = {_shown(value)}: not a number") from None


def _shown(value) -> str:
    return shown(value)


def describe(rule: str) -> str:
    """The range of rule ``rule`` as text: "(0, 100] mm"."""
    return RULES[rule].range_text()


def bounded(rule: str, value, field: str | None = None, shown=None):
    """``value`` (SI) checked against rule ``rule``: returned as a float (an int for a
    count), or :class:`BoundError` naming ``field`` (default: the rule's name) and the
    value (``shown``: as the user wrote it, e.g. '1e308 mm'; default ``value``)."""
    field = field or rule
    r = RULES[rule]
    v = _number(field, value)
    if not r.holds(v):
        what = "not finite" if not math.isfinite(v) else "out of range"
        raise BoundError(field, value, f"{field} = {_shown(value if shown is None else shown)}: {what}; it must be {r.range_text()}")
    return int(v) if r.integer else v


def bounded_or_none(rule: str, value, field: str | None = None, shown=None):
    """:func:`bounded`, or None for None."""
    return None if value is None else bounded(rule, value, field, shown)
