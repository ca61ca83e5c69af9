"""The cell file: ``load_cell(path)`` reads a TOML cell file into a :class:`Cell`.

(See ``cells/paper-2009.toml``.) The file is checked in three steps: its structure and
units by the schema (:mod:`wingalign.model.schema`, pydantic and pint), then the
physics (masses, inertia, attachment geometry, limits, cups, servo, move) by the checks
every cell goes through (:mod:`wingalign.model.validate`, also run by
``Cell.replace`` / ``Cell.with_move``). The result is a frozen :class:`Cell` whose
arrays are SI and stacked over positioners, ``(N, 3)`` = (positioner, axis x/y/z);
the dataclasses themselves are in :mod:`wingalign.model.hardware` and importable here.

Every error is a :class:`CellError` whose message names the file, the key path
(``positioner[1].lead[0]``: zero-based indices, the positioner's name in brackets
where known) and the offending value as the file spells it.
"""
from __future__ import annotations

import dataclasses
import hashlib
from importlib import resources
from pathlib import Path

import numpy as np
from pydantic import ValidationError

from wingalign.model.errors import CellError, InputError
from wingalign.model.hardware import AXES, Cell, Contact, Hardware, Limits, Move, ServoSettings, _ro
from wingalign.model.schema import CellFile, format_validation
from wingalign.model.validate import problems

__all__ = [
    "Cell",
    "CellError",
    "Contact",
    "Hardware",
    "Limits",
    "Move",
    "ServoSettings",
    "AXES",
    "load_cell",
    "parse_cell",
    "builtin_cell_path",
]


# ---------------------------------------------------------------------------
# Loading
# ---------------------------------------------------------------------------


def builtin_cell_path() -> Path:
    """Path of the packaged paper-2009 cell file."""
    return Path(str(resources.files("wingalign") / "data" / "paper-2009.toml"))


def load_cell(path: str | Path | None = None) -> Cell:
    """Read and check a cell file. ``None`` gives the built-in paper case.

    Raises CellError naming the file, key and value.
    """
    from wingalign.model.textfile import read_user_toml

    p = builtin_cell_path() if path is None else Path(path)
    data, raw_bytes = read_user_toml(p, "cell file", error=CellError)
    cell = parse_cell(data, source=str(p))
    return dataclasses.replace(cell, sha256=hashlib.sha256(raw_bytes).hexdigest())


def parse_cell(data: dict, *, source: str = "<cell>") -> Cell:
    """Check a cell given as a dict (parsed TOML) and build the :class:`Cell`."""
    try:
        f = CellFile.model_validate(data)
    except ValidationError as exc:
        raise CellError(format_validation(exc, data, source)) from None
    cell = _build(f, data, source)
    for p in problems(cell):  # the physics: the checks every Cell goes through
        raise CellError(f"{source}: {p.message}" if p.message else f"{source}: {p.key} = {_file_value(data, p)!r}: {p.why}")
    from wingalign.model import plausible

    try:  # a file's values must also be plausible (unit mistakes), unless the file says otherwise
        plausible.check_names(source, cell.name, cell.names)
        plausible.check_cell(cell, data, source, allow=f.cell.allow_implausible)
    except InputError as exc:
        raise CellError(str(exc)) from None
    return cell


def _file_value(data: dict, p) -> object:
    """The value of problem ``p`` as the file spells it ("5 mm"), else the SI value."""
    if not p.quote_file:
        return p.value
    d = data
    for part in p.path:
        try:
            d = d[part]
        except (KeyError, IndexError, TypeError):
            return p.value
    return d


def _build(f: CellFile, data: dict, source: str) -> Cell:
    """The :class:`Cell` of a schema-checked file (its physics not yet checked)."""
    P = f.positioner
    N = len(P)

    def arr(attr):
        return np.array([getattr(p, attr) for p in P], dtype=float).reshape(N, 3)

    I = np.array(f.wing.inertia, dtype=float)
    I = np.diag(I) if I.ndim == 1 else I
    m = f.move
    return Cell(
        name=f.cell.name,
        gravity=f.cell.gravity,
        mass=f.wing.mass,
        inertia=_ro(I),
        com=_ro(f.wing.center_of_mass),
        names=tuple(p.name for p in P),
        attach=_ro(arr("attach")),
        base_origin=_ro(np.array([p.base.origin for p in P], dtype=float).reshape(N, 3)),
        base_yaw=_ro([p.base.yaw for p in P]),
        masses=_ro(arr("masses")),
        lead=_ro(arr("lead")),
        reduction=_ro(arr("reduction")),
        rotor_inertia=_ro(arr("rotor_inertia")),
        friction=_ro(arr("friction")),
        torque_weight=_ro(arr("torque_weight")),
        limits=_limits(P),
        contact=_contact(P),
        servo=_servo(f.servo, P),
        mesh=f.wing.mesh,
        mesh_unit=f.wing.mesh_unit,
        cte=f.wing.cte,
        source=source,
        raw=data,
        move=Move(start=_ro(m.from_), target=_ro(m.to), duration=m.duration, rate=m.rate, profile=m.profile, path=m.path),
    )


def _per_axis(P, get, shape=(3,)) -> np.ndarray:
    """(N, *shape) of ``get(p)`` per positioner; NaN where it is None (unset)."""
    a = np.full((len(P), *shape), np.nan)
    for i, p in enumerate(P):
        v = get(p)
        if v is not None:
            a[i] = v
    return _ro(a)


def _limits(P) -> Limits:
    keys = ("max_speed", "max_accel", "max_force", "max_torque", "max_rms_torque", "max_motor_speed")
    return Limits(stroke=_per_axis(P, lambda p: p.stroke, (3, 2)), **{k: _per_axis(P, lambda p, k=k: getattr(p, k)) for k in keys})


def _contact(P) -> Contact:
    N = len(P)
    normal = np.tile([0.0, 0.0, 1.0], (N, 1))
    present = np.array([p.contact is not None for p in P], dtype=bool)
    for i, p in enumerate(P):
        if p.contact is not None:
            nv = np.array(p.contact.normal, dtype=float)
            norm = np.linalg.norm(nv)
            normal[i] = nv / norm if norm >= 1e-9 else nv  # a zero normal stays zero: the checks name it

    def col(get):
        return _per_axis(P, lambda p: None if p.contact is None else get(p.contact), ())

    return Contact(normal=_ro(normal), static_friction=col(lambda c: c.static_friction), vacuum_hold=col(lambda c: c.vacuum_hold),
                   min_press=col(lambda c: c.min_press), safety_factor=col(lambda c: c.safety_factor), present=_ro(present).astype(bool))


def _servo(s, P) -> ServoSettings:
    # missing encoder resolution: a motor encoder of 2^20 counts per motor turn
    enc = [p.servo.encoder_resolution if p.servo.encoder_resolution is not None else tuple(np.multiply(p.lead, p.reduction) / 2**20) for p in P]
    return ServoSettings(
        period=s.period,
        contact_stiffness=s.contact_stiffness,
        contact_damping=s.contact_damping,
        bandwidth=s.bandwidth,
        feedforward=s.feedforward,
        max_following_error=s.max_following_error,
        max_internal_force=(float("nan") if s.max_internal_force is None else s.max_internal_force),
        stop_time=s.stop_time,
        kp=_per_axis(P, lambda p: p.servo.kp),
        kv=_per_axis(P, lambda p: p.servo.kv),
        ki=_per_axis(P, lambda p: p.servo.ki),
        viscous=_ro(np.array([p.servo.viscous for p in P], dtype=float).reshape(len(P), 3)),
        encoder_resolution=_ro(np.array(enc, dtype=float).reshape(len(P), 3)),
    )
