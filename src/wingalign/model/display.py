"""How values are shown to people: one display unit per quantity, rounded to what the
instrument means. JSON and files stay SI; this is for the terminal, the station and the
reports.

The angle unit is one setting, ``WINGALIGN_ANGLE_UNIT`` (deg by default; rad, mrad, urad,
arcsec), read when a value is shown, so the terminal, the station and the reports agree.
Each unit is shown to about 0.2 urad (the fit's angles are good to a few urad); a value
that rounds to zero is shown as 0, never ``-0.00000`` or ``-6.93889e-17``.

Every other quantity has one display unit (:data:`DISPLAY_UNITS`, by its SI unit): the
check's table, its verdict, the report's tables and figures and the study's figures agree
(a motor speed is rpm, a motor torque N mm as in the paper's Fig. 5, in all of them). A
value below half the display unit's :data:`RESOLUTION` (what an instrument or a servo
means by it: 0.1 um, 1 mN, ...) is shown as 0, never ``1.137e-13 N``.
"""
from __future__ import annotations

import math
import os

from wingalign.model.units import ANGLE_UNITS, FACTORS

__all__ = ["ANGLE_ENV", "angle_unit", "format_angle", "format_angles", "format_number", "format_mm", "ANGLE_DECIMALS", "MM_DECIMALS",
           "DISPLAY_UNITS", "RESOLUTION", "display_unit", "format_display", "format_si"]

ANGLE_ENV = "WINGALIGN_ANGLE_UNIT"
#: decimals of each angle unit: about 0.2 urad
ANGLE_DECIMALS = {"deg": 5, "rad": 7, "mrad": 4, "urad": 1, "arcsec": 2}
_FACTOR = {u: FACTORS["angle"][u] for u in ANGLE_UNITS}
#: lengths people read are in mm to 0.1 um (a laser tracker's best is a few um)
MM_DECIMALS = 4
#: SI unit -> (display unit, factor from SI): what people read of each quantity
DISPLAY_UNITS = {"m": ("mm", 1e3), "m/s": ("mm/s", 1e3), "m/s^2": ("mm/s²", 1e3), "N": ("N", 1.0), "N*m": ("N mm", 1e3),
                 "rad/s": ("rpm", 60 / (2 * math.pi)), "s": ("s", 1.0), "": ("", 1.0)}
#: display unit -> the smallest step it means (below half of it a value shows as 0)
RESOLUTION = {"mm": 1e-4, "mm/s": 1e-4, "mm/s²": 1e-3, "N": 1e-3, "N mm": 1e-3, "rpm": 1e-3, "s": 1e-4, "": 0.0}


def angle_unit() -> str:
    """The angle display unit: ``WINGALIGN_ANGLE_UNIT`` or deg. An unknown value is an
    error naming it (a report in the wrong unit is worse than none)."""
    u = os.environ.get(ANGLE_ENV, "deg").strip() or "deg"
    if u not in _FACTOR:
        raise ValueError(f"{ANGLE_ENV}={u!r}: the angle display unit is one of {', '.join(ANGLE_UNITS)}")
    return u


def format_number(value: float, decimals: int) -> str:
    """``value`` with ``decimals`` decimals; a value that rounds to zero is "0"-signless."""
    if not math.isfinite(value):
        return "-"
    text = f"{value:.{decimals}f}"
    return text.lstrip("-") if float(text) == 0 else text


def format_angle(rad: float, *, unit: str | None = None, decimals: int | None = None, with_unit: bool = True) -> str:
    """An angle in rad as people read it: "0.01146 deg" (the display unit, its decimals)."""
    u = unit or angle_unit()
    text = format_number(float(rad) / _FACTOR[u], ANGLE_DECIMALS[u] if decimals is None else decimals)
    return f"{text} {u}" if with_unit else text


def format_angles(rads, names=("rx", "ry", "rz"), *, unit: str | None = None) -> str:
    """"rx 0.01146, ry -0.00021, rz 0 deg": named angles in rad, one unit shown once."""
    u = unit or angle_unit()
    return ", ".join(f"{n} {format_angle(v, unit=u, with_unit=False)}" for n, v in zip(names, rads)) + f" {u}"


def format_mm(metres, *, decimals: int = MM_DECIMALS) -> str:
    """Lengths in m as "[50.0133, 60.0024, -34.9951] mm" (one value: "50.0133 mm")."""
    vals = [float(v) * 1e3 for v in (metres if hasattr(metres, "__len__") else [metres])]
    body = ", ".join(format_number(v, decimals) for v in vals)
    return (f"[{body}]" if hasattr(metres, "__len__") else body) + " mm"


def display_unit(si_unit: str) -> tuple[str, float]:
    """(display unit, factor from SI) of a quantity in ``si_unit`` ("rad": the angle setting)."""
    if si_unit == "rad":
        u = angle_unit()
        return u, 1.0 / _FACTOR[u]
    return DISPLAY_UNITS.get(si_unit, (si_unit, 1.0))


def format_display(x: float, unit: str, digits: int = 5) -> str:
    """A value already in display ``unit``, ``digits`` significant digits; "0" below half
    the unit's :data:`RESOLUTION` (a numerical zero such as 1.1e-13 N is not a reading)."""
    if not math.isfinite(x):
        return f"{x}"
    text = f"{x:.{digits}g}"
    return "0" if float(text) == 0 or abs(x) < 0.5 * RESOLUTION.get(unit, 0.0) else text


def format_si(value: float, si_unit: str, digits: int = 5, *, with_unit: bool = True) -> str:
    """An SI value in its display unit with ``digits`` significant digits: "3605.2 rpm"."""
    u, f = display_unit(si_unit)
    text = format_display(float(value) * f, u, digits) if math.isfinite(value) else f"{value}"
    return f"{text} {u}".strip() if with_unit else text
