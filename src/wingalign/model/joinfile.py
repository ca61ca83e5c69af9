"""The join file: the part the wing joins, and the key characteristics of the join.

A join file (TOML, see docs/join.md) says which part the wing is aligned to (the
*mating part*, with its reference points in its own frame {J}) and what must hold at
the interface: each key characteristic pairs a wing point (a point of the wing's nominal
file, {M}) with a mating point ({J}), the nominal offset between them (wing point minus
mating point, in {J}) and a box zone (half-widths along {J}'s x, y, z)::

    [mating]
    name = "center-box"
    points = "mating-nominal.csv"   # relative to the join file
    posture = ["0 mm", "-2200 mm", "0 mm", "0 rad", "0 rad", "0 rad"]   # nominal {J} in {F}
    [[characteristic]]
    name = "KC1"
    wing_point = "ERS5"
    mating_point = "J1"
    offset = ["0 mm", "0 mm", "0 mm"]
    tolerance = ["0.2 mm", "0.2 mm", "0.05 mm"]

It is checked as the cell file is: the structure and units by a pydantic schema (the
units of :mod:`wingalign.model.units`: a plain number is SI, a string carries its unit),
every error a :class:`JoinError` naming the file, the key path (``characteristic[1]
(KC2).tolerance[2]``) and the value as the file spells it. The point names are checked
against the point files by :mod:`wingalign.session.join` (this layer reads no point file).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, ValidationError, field_validator

from wingalign.model.errors import InputError
from wingalign.model.schema import Angle, Length, format_validation

__all__ = ["JoinError", "Characteristic", "JoinSpec", "load_join", "parse_join", "from_dict"]


class JoinError(InputError):
    """A join file that cannot be used; the message names the file, the key and the value."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _Mating(_Strict):
    name: str
    points: str
    unit: str | None = None  # the point file's length unit (default: --unit)
    posture: tuple[Length, Length, Length, Angle, Angle, Angle] = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)

    @field_validator("name", "points")
    @classmethod
    def _nonempty(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("must not be empty")
        return v


class _Characteristic(_Strict):
    name: str
    wing_point: str
    mating_point: str
    offset: tuple[Length, Length, Length] = (0.0, 0.0, 0.0)
    tolerance: tuple[Length, Length, Length]

    @field_validator("name", "wing_point", "mating_point")
    @classmethod
    def _nonempty(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("must not be empty")
        return v

    @field_validator("tolerance")
    @classmethod
    def _positive(cls, v):
        bad = [i for i, t in enumerate(v) if not t > 0]
        if bad:
            raise ValueError(f"every half-width must be positive (entry {bad[0]} is {v[bad[0]]!r} m)")
        return v


class _JoinFile(_Strict):
    mating: _Mating
    characteristic: list[_Characteristic]


@dataclass(frozen=True)
class Characteristic:
    """One key characteristic. wing_point: name in the wing's nominal file ({M});
    mating_point: name in the mating part's point file ({J}); offset: (3,) m, the nominal
    wing_point - mating_point in {J}; tolerance: (3,) m, half-widths of the zone along
    {J}'s x, y, z."""

    name: str
    wing_point: str
    mating_point: str
    offset: np.ndarray
    tolerance: np.ndarray

    def to_dict(self) -> dict:
        return {"name": self.name, "wing_point": self.wing_point, "mating_point": self.mating_point,
                "offset": [float(v) for v in self.offset], "tolerance": [float(v) for v in self.tolerance]}


@dataclass(frozen=True)
class JoinSpec:
    """A join file, read. mating_name; mating_points: the point file's path (resolved
    against the join file's folder); mating_unit: its length unit or None (the command's
    --unit); mating_posture: (6,) the mating part's nominal posture in {F} (m, rad, Euler
    313); characteristics: the key characteristics, in file order; source: the file."""

    mating_name: str
    mating_points: Path
    mating_unit: str | None
    mating_posture: np.ndarray
    characteristics: tuple
    source: str

    def to_dict(self) -> dict:
        return {"mating": {"name": self.mating_name, "points": str(self.mating_points), "unit": self.mating_unit,
                           "posture": [float(v) for v in self.mating_posture]},
                "characteristic": [c.to_dict() for c in self.characteristics], "source": self.source}


def load_join(path) -> JoinSpec:
    """Read and check a join file (see the module text). Raises :class:`JoinError`."""
    from wingalign.model.textfile import read_user_toml

    p = Path(path)
    data, _ = read_user_toml(p, "join file", error=JoinError)
    return parse_join(data, source=str(p), folder=p.resolve().parent)


def parse_join(data: dict, *, source: str = "<join>", folder: Path | None = None) -> JoinSpec:
    """Check a join file given as a dict (parsed TOML); ``folder``: where relative paths start."""
    try:
        f = _JoinFile.model_validate(data)
    except ValidationError as exc:
        raise JoinError(format_validation(exc, data, source, named=("characteristic",))) from None
    if not f.characteristic:
        raise JoinError(f"{source}: characteristic: no key characteristic (give at least one [[characteristic]] table)")
    seen: dict = {}
    for i, c in enumerate(f.characteristic):
        key = c.name.casefold()
        if key in seen:
            j = seen[key]
            raise JoinError(f"{source}: characteristic[{i}].name = {c.name!r}: the same name as characteristic[{j}] "
                            f"({f.characteristic[j].name}) ignoring case")
        seen[key] = i
    pts = Path(f.mating.points)
    if not pts.is_absolute() and folder is not None:
        pts = folder / pts
    chars = tuple(Characteristic(name=c.name, wing_point=c.wing_point, mating_point=c.mating_point,
                                 offset=np.array(c.offset, dtype=float), tolerance=np.array(c.tolerance, dtype=float))
                  for c in f.characteristic)
    return JoinSpec(mating_name=f.mating.name, mating_points=pts, mating_unit=f.mating.unit,
                    mating_posture=np.array(f.mating.posture, dtype=float), characteristics=chars, source=source)


def from_dict(d: dict) -> JoinSpec:
    """The :class:`JoinSpec` of :meth:`JoinSpec.to_dict` (a recorded session)."""
    spec = parse_join({"mating": {k: v for k, v in d["mating"].items() if v is not None},
                       "characteristic": d["characteristic"]}, source=d.get("source", "<recorded join>"))
    return spec
