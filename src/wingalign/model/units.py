"""Unit conversion at the file boundary (pint). Everything inside the package is SI.

A plain number in a file is taken as SI; a string carries its own unit
(``"1200 mm"``, ``"0.5 deg"``, ``"780 kg*m^2"``, ``"3000 rpm"``) and is converted to
the SI unit of the expected kind. A unit of the wrong kind is an error.
"""
from __future__ import annotations

import math
from functools import lru_cache

import pint

__all__ = ["KINDS", "to_si", "UnitError", "registry"]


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
}


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    return ureg


@lru_cache(maxsize=4096)
def _parse(text: str, kind: str) -> float:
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
        v = float(value)
    elif isinstance(value, str):
        v = _parse(value.strip(), kind)
    else:
        raise UnitError(f"{value!r} is not a number or a string with a unit")
    if not math.isfinite(v):
        raise UnitError(f"{value!r} is not finite")
    return v
