"""The cell file's schema (pydantic): which keys a cell file has, and their units.

Each value is converted to an SI float by its validator (pint, :mod:`wingalign.model.units`);
:func:`format_validation` turns pydantic's errors into lines naming the file, the key
path (``positioner[1] (P2).lead[0]``) and the value. The physics checks of the built
cell are :mod:`wingalign.model.validate`'s.
"""
from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError

from wingalign.model.errors import shown
from wingalign.model.units import UnitError, to_si

__all__ = ["CellFile", "format_validation"]


def _unit(kind: str):
    def conv(v: Any) -> float:
        try:
            return to_si(v, kind)
        except UnitError as exc:
            raise ValueError(str(exc)) from None

    return BeforeValidator(conv)


Length = Annotated[float, _unit("length")]
Angle = Annotated[float, _unit("angle")]
Mass = Annotated[float, _unit("mass")]
Inertia = Annotated[float, _unit("inertia")]
Time = Annotated[float, _unit("time")]
Frequency = Annotated[float, _unit("frequency")]
Speed = Annotated[float, _unit("speed")]
Accel = Annotated[float, _unit("acceleration")]
Force = Annotated[float, _unit("force")]
Torque = Annotated[float, _unit("torque")]
AngSpeed = Annotated[float, _unit("angular_speed")]
Stiffness = Annotated[float, _unit("stiffness")]
Damping = Annotated[float, _unit("damping")]
Plain = Annotated[float, _unit("dimensionless")]
Rate = Annotated[float, _unit("rate")]
Expansion = Annotated[float, _unit("expansion")]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _CellSection(_Strict):
    name: str
    gravity: Accel = 9.81
    allow_implausible: tuple[str, ...] = ()  # keys whose plausibility range is lifted (wingalign.model.plausible)


class _Wing(_Strict):
    mass: Mass
    inertia: tuple[Inertia, Inertia, Inertia] | tuple[
        tuple[Inertia, Inertia, Inertia], tuple[Inertia, Inertia, Inertia], tuple[Inertia, Inertia, Inertia]
    ]
    center_of_mass: tuple[Length, Length, Length] = (0.0, 0.0, 0.0)
    mesh: str | None = None  # optional STL/OBJ path (relative to the cell file), for reports
    mesh_unit: Length = 1.0  # metres per mesh-file unit: "mm" for a mesh drawn in mm
    cte: Expansion | None = None  # linear expansion coefficient, "23.1e-6 1/K": nominal points are at 20 degC (metrology.thermal)


class _Base(_Strict):
    origin: tuple[Length, Length, Length] = (0.0, 0.0, 0.0)
    yaw: Angle = 0.0


class _Contact(_Strict):
    normal: tuple[Plain, Plain, Plain] = (0.0, 0.0, 1.0)
    static_friction: Plain | None = None  # missing: no-slip unchecked
    vacuum_hold: Force = 0.0  # missing: a pad without suction (it can only push)
    min_press: Force | None = None  # missing: no least compression required
    safety_factor: Plain = 2.0  # on the cup's hold and friction (vendor practice: >= 2)


class _PositionerServo(_Strict):
    kp: tuple[Rate, Rate, Rate] | None = None  # position loop gain, 1/s (P of cascade)
    kv: tuple[Damping, Damping, Damping] | None = None  # velocity loop gain, N*s/m
    ki: tuple[Stiffness, Stiffness, Stiffness] | None = None  # velocity loop integral, N/m (0: no integral)
    viscous: tuple[Damping, Damping, Damping] = (0.0, 0.0, 0.0)
    # missing: a motor encoder of 2^20 counts per motor turn, lead * reduction / 2^20
    encoder_resolution: tuple[Length, Length, Length] | None = None


Pair = tuple[Length, Length]


class _Positioner(_Strict):
    name: str
    attach: tuple[Length, Length, Length]
    base: _Base = _Base()
    masses: tuple[Mass, Mass, Mass]
    lead: tuple[Length, Length, Length]
    reduction: tuple[Plain, Plain, Plain] = (1.0, 1.0, 1.0)
    rotor_inertia: tuple[Inertia, Inertia, Inertia] = (0.0, 0.0, 0.0)
    friction: tuple[Plain, Plain, Plain] = (0.0, 0.0, 0.0)
    # limits (issue: check before moving); any may be missing = unchecked
    stroke: tuple[Pair, Pair, Pair] | None = None
    max_speed: tuple[Speed, Speed, Speed] | None = None
    max_accel: tuple[Accel, Accel, Accel] | None = None
    max_force: tuple[Force, Force, Force] | None = None
    max_torque: tuple[Torque, Torque, Torque] | None = None
    max_rms_torque: tuple[Torque, Torque, Torque] | None = None
    max_motor_speed: tuple[AngSpeed, AngSpeed, AngSpeed] | None = None
    torque_weight: tuple[Plain, Plain, Plain] = (1.0, 1.0, 1.0)
    contact: _Contact | None = None
    servo: _PositionerServo = _PositionerServo()


class _Move(_Strict):
    from_: tuple[Length, Length, Length, Angle, Angle, Angle] = Field(alias="from")
    to: tuple[Length, Length, Length, Angle, Angle, Angle]
    duration: Time
    profile: Literal["quintic"] = "quintic"
    rate: Frequency = 100.0
    path: Literal["euler313", "geodesic"] = "euler313"


class _Servo(_Strict):
    period: Time = 1e-3
    contact_stiffness: Stiffness = 5e7
    contact_damping: Damping = 2e4
    bandwidth: Frequency = 10.0  # of the tuned axes (wingalign.servo.api.tune_gains)
    feedforward: bool = True
    max_following_error: Length = 1e-3
    max_internal_force: Force | None = None  # missing: derived from the cups' no-slip capacity (wingalign.servo.supervisor.internal_force_limit)
    stop_time: Time = 0.2


class CellFile(_Strict):
    cell: _CellSection
    wing: _Wing
    positioner: list[_Positioner]
    move: _Move
    servo: _Servo = _Servo()


def _loc(loc: tuple, data: dict, named: tuple = ("positioner",)) -> str:
    out = ""
    for i, part in enumerate(loc):
        if isinstance(part, int):
            out += f"[{part}]"
            if i == 1 and loc[0] in named:  # a named table of an array (positioner[1] (P2))
                try:
                    out += f" ({data[loc[0]][part]['name']})"
                except (KeyError, IndexError, TypeError):
                    pass
        else:
            if str(part).startswith(("tuple[", "function-", "float")):
                continue  # pydantic union-branch markers
            out += ("." if out else "") + ("from" if part == "from_" else str(part))
    return out


def format_validation(exc: ValidationError, data: dict, source: str, named: tuple = ("positioner",)) -> str:
    """pydantic's errors as lines "<source>: <key> = <value>: <why>"; the entries of the
    arrays of tables ``named`` carry their ``name`` in brackets (``positioner[1] (P2)``)."""
    lines = []
    seen = set()
    for err in exc.errors():
        key = _loc(err["loc"], data, named)
        if key in seen:
            continue
        seen.add(key)
        msg = err["msg"].removeprefix("Value error, ")
        if err["type"] == "missing":
            lines.append(f"{source}: {key}: missing key")
        elif err["type"] == "extra_forbidden":
            lines.append(f"{source}: {key}: unknown key (value {shown(err['input'])})")
        else:
            lines.append(f"{source}: {key} = {shown(err['input'])}: {msg}")
    return "\n".join(lines)
