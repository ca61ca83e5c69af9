"""Unit conversion at the file boundary (pint). Everything inside the package is SI.

A plain number in a file is taken as SI; a string carries its own unit
(``"1200 mm"``, ``"0.5 deg"``, ``"780 kg*m^2"``, ``"3000 rpm"``) and is converted to
the SI unit of the expected kind. A unit of the wrong kind is an error.

The common units of cell files ("1200 mm", "35 kg", "0.5 deg", "3000 rpm", ...) are read
from :data:`FACTORS`, pint's own conversion factors written out (a test checks each
against pint, to the last bit), so that reading a cell does not import pint (about 0.6 s
of CPU with its registry); any other string goes to pint, which also words every error.
"""
from __future__ import annotations

import math
import re
from functools import lru_cache

__all__ = ["KINDS", "FACTORS", "to_si", "UnitError", "registry", "ANGLE_UNITS", "angle_value", "bare_angle_message"]


class UnitError(ValueError):
    """A value that is not a finite quantity of the expected kind."""


# kind -> SI unit it converts to
KINDS: dict[str, str] = {
    "length": "m",
    "angle": "rad",
    "mass": "kg",
    "inertia": "kg*m^2",
    "time": "s",
    "frequency": "Hz",
    "rate": "1/s",
    "speed": "m/s",
    "acceleration": "m/s^2",
    "force": "N",
    "torque": "N*m",
    "angular_speed": "rad/s",
    "stiffness": "N/m",
    "damping": "N*s/m",
    "dimensionless": "",
    "temperature": "K",
    "temperature_difference": "K",
    "expansion": "1/K",
}


#: kind -> {unit as written: factor to the kind's SI unit}: value = number * factor, exactly
#: as pint converts it (tests/test_units.py compares every entry with pint)
FACTORS: dict[str, dict[str, float]] = {
    "length": {"m": 1.0, "mm": 0.001, "cm": 0.01, "um": 1e-06, "µm": 1e-06, "km": 1000.0},
    "angle": {"rad": 1.0, "mrad": 0.001, "urad": 1e-06, "µrad": 1e-06, "deg": 0.017453292519943295, "degree": 0.017453292519943295,
              "arcsec": 4.84813681109536e-06},
    "mass": {"kg": 1.0, "g": 0.001, "t": 1000.0},
    "inertia": {"kg*m^2": 1.0, "kg*mm^2": 1e-06, "kg*cm^2": 0.0001, "g*mm^2": 1e-09},
    "time": {"s": 1.0, "ms": 0.001, "min": 60.0},
    "frequency": {"Hz": 1.0, "kHz": 1000.0},
    "rate": {"1/s": 1.0, "Hz": 1.0},
    "speed": {"m/s": 1.0, "mm/s": 0.001, "mm/min": 1.6666666666666667e-05, "m/min": 0.016666666666666666},
    "acceleration": {"m/s^2": 1.0, "mm/s^2": 0.001},
    "force": {"N": 1.0, "kN": 1000.0},
    "torque": {"N*m": 1.0, "N*mm": 0.001, "kN*m": 1000.0},
    "angular_speed": {"rad/s": 1.0, "rpm": 0.10471975511965977, "deg/s": 0.017453292519943295},
    "stiffness": {"N/m": 1.0, "N/mm": 1000.0, "kN/mm": 1000000.0},
    "damping": {"N*s/m": 1.0, "N*s/mm": 1000.0},
    "dimensionless": {},
    "temperature": {"K": 1.0},  # degC is an offset: pint converts it
    "temperature_difference": {"K": 1.0, "mK": 0.001},
    "expansion": {"1/K": 1.0},
}

#: a plain decimal number, then (optionally) a unit
_NUMBER_UNIT = re.compile(r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S*)")


@lru_cache(maxsize=1)
def registry():
    """pint's unit registry (imported and built on first use)."""
    import pint

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    return ureg


def _known(text: str, kind: str) -> float | None:
    """``text`` in SI if it is a number with a unit of :data:`FACTORS` for ``kind``, else None."""
    m = _NUMBER_UNIT.fullmatch(text)
    if m is None:
        return None
    number, unit = m.groups()
    if not unit:  # a bare number string: pint decides (dimensionless; an angle takes it, a length does not)
        return None
    factor = FACTORS[kind].get(unit)
    return None if factor is None else float(number) * factor


# The grammar a quantity string must have before pint sees it: pint's parser evaluates
# arithmetic ("9 ** 9 ** 9 kg" never returns), so only a number and a product of unit
# names with small integer exponents are let through.
_NUM = r"[+-]?(?:(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]{1,3})?|(?i:inf|infinity|nan))"
_NAME = r"(?:[A-Za-z_\u00b0\u00b5\u03bc\u03a9\u2126][A-Za-z0-9_\u00b0\u00b5\u03bc\u03a9\u2126]*|1)"
_FACTOR = rf"{_NAME}(?:\s*(?:\^|\*\*)\s*[+-]?[0-9](?:\.5)?)?"
_UNIT = rf"{_FACTOR}(?:\s*[*/]\s*{_FACTOR}|\s+{_FACTOR})*"
_QUANTITY = re.compile(rf"\s*(?:{_NUM})?\s*(?:{_UNIT}|\(\s*{_UNIT}\s*\))?\s*")
MAX_TEXT = 80


def check_grammar(text: str) -> None:
    """Raise UnitError unless ``text`` is a number followed by a unit expression (names,
    ``*``, ``/``, small integer exponents), at most 80 characters; nothing is evaluated."""
    if len(text) > MAX_TEXT:
        raise UnitError(f"{text[:40]!r}...: too long for a quantity ({len(text)} characters, at most {MAX_TEXT})")
    if not text.strip() or not _QUANTITY.fullmatch(text) or re.search(r"[^\x00-\x7f\u00b0\u00b5\u03bc\u03a9\u2126\u00b2\u00b3]", text):
        raise UnitError(f"cannot read {text!r} as a quantity: write a number and a unit, e.g. '1200 mm', '0.5 deg', '780 kg*m^2'")


@lru_cache(maxsize=4096)
def _parse(text: str, kind: str) -> float:
    known = _known(text, kind)
    if known is not None:
        return known
    import pint

    if kind == "temperature_difference" and re.search(r"deg|°|celsius|fahrenheit", text, re.IGNORECASE):
        raise UnitError(f"{text!r}: write a temperature difference in kelvin (e.g. '2 K'): pint reads degC as an absolute temperature")
    if kind == "expansion" and re.search(r"deg|°|celsius|fahrenheit", text, re.IGNORECASE):
        # pint reads 1/degC as per absolute temperature (274.15 K): a coefficient 274 times too small
        raise UnitError(f"{text!r}: write an expansion coefficient per kelvin (e.g. '23.1e-6 1/K'), not per degree Celsius or Fahrenheit")
    check_grammar(text)  # pint's parser evaluates arithmetic: nothing but a number and units reaches it
    ureg = registry()
    try:
        q = ureg.Quantity(text)
    except Exception as exc:  # pint raises several exception types
        raise UnitError(f"cannot read {text!r} as a quantity ({exc})") from None
    target = KINDS[kind]
    if not isinstance(q, pint.Quantity):
        value = float(q)
    else:
        try:
            value = float(q.to(target).magnitude) if target else float(q.to("").magnitude)
        except pint.DimensionalityError:
            want = target or "a plain number"
            word = kind.replace("_", " ")
            raise UnitError(f"{text!r} is not {'an' if word[0] in 'aeiou' else 'a'} {word} (expected a unit convertible to {want})") from None
    if kind in ("angular_speed", "angle") and isinstance(q, pint.Quantity) and _angle_free(q):
        # pint counts the radian as dimensionless: "50 Hz" would silently become 50 rad/s
        # (not 2 pi x 50) and "3 1/s" 3 rad/s. Demand an explicit angle unit.
        raise UnitError(f"{text!r} is not an {kind.replace('_', ' ')}: it has no angle unit: write it with rad, deg, rev or rpm (e.g. {_EXAMPLE[kind]})")
    return value


_EXAMPLE = {"angular_speed": "'3000 rpm', '314 rad/s'", "angle": "'0.5 deg', '0.01 rad'"}
_ANGLE_UNITS = ("radian", "degree", "revolution", "turn", "arcminute", "arcsecond", "gradian", "revolutions_per_minute", "revolutions_per_second", "cycle")


def _angle_free(q) -> bool:
    """True when a quantity's units carry a time or other dimension but name no angle."""
    names = [name for name, _ in q.unit_items()]
    if not names:
        return False  # plain number: SI, rad or rad/s
    return not any(any(a in n for a in _ANGLE_UNITS) for n in names)


def to_si(value, kind: str) -> float:
    """Convert one file value to SI.

    value: a number (already SI) or a string with a unit. kind: a key of ``KINDS``.
    Returns a finite float; raises UnitError otherwise.
    """
    if isinstance(value, bool):
        raise UnitError(f"{value!r} is a boolean, not a {kind}")
    if isinstance(value, (int, float)):
        try:
            v = float(value)
        except OverflowError:  # a 401-digit integer
            raise UnitError(f"{str(value)[:20]}... ({len(str(value))} digits) is too large") from None
    elif isinstance(value, str):
        v = _parse(value.strip(), kind)
    else:
        raise UnitError(f"{value!r} is not a number or a string with a unit")
    if not math.isfinite(v):
        raise UnitError(f"{value!r} is not finite")
    return v


#: the angle units people give (command line, forms, API): the bare number is ambiguous
ANGLE_UNITS = ("deg", "rad", "mrad", "urad", "arcsec")


def bare_angle_message(number: float, text: str) -> str:
    """The refusal of a bare non-zero angle, showing both readings."""
    return (f"{text!r} has no unit: an angle needs one ({', '.join(ANGLE_UNITS)}): '{text.strip()} deg' is "
            f"{math.radians(number):.6g} rad, '{text.strip()} rad' is {math.degrees(number):.6g} deg")


def angle_value(value) -> float:
    """An angle people give (command line, station form, API) -> rad.

    value: a string with its unit ("0.02 deg", "0.35 mrad", "12 arcsec") or a number. A
    bare non-zero number, string or not, is refused (UnitError, both readings shown): the
    tool prints degrees and a radian taken for a degree moved a wing 57 times too far.
    Zero needs no unit."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        x, text = float(value), repr(value)
    elif isinstance(value, str):
        text = value.strip()
        try:
            x = float(text)
        except ValueError:
            return to_si(text, "angle")
    else:
        return to_si(value, "angle")
    if not math.isfinite(x):
        raise UnitError(f"{text!r} is not finite")
    if x != 0.0:
        raise UnitError(bare_angle_message(x, text))
    return 0.0
