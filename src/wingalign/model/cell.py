"""The cell model: an immutable description of the wing, the positioners and the move.

``load_cell(path)`` reads a TOML cell file (see ``cells/paper-2009.toml``), checks it
(pydantic for the structure, pint for units, then the physics: masses, inertia,
attachment geometry) and returns a frozen :class:`Cell` whose arrays are SI and
stacked over positioners, ``(N, 3)`` = (positioner, axis x/y/z).

Every error is a :class:`CellError` whose message names the file, the key path
(``positioner[1].lead[0]``: zero-based indices, the positioner's name in brackets
where known) and the offending value.
"""
from __future__ import annotations

import dataclasses
import hashlib
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError

from wingalign.model.errors import InputError
from wingalign.model.units import UnitError, to_si

__all__ = [
    "Cell",
    "CellError",
    "Contact",
    "Limits",
    "Move",
    "ServoSettings",
    "load_cell",
    "parse_cell",
    "builtin_cell_path",
]

AXES = ("x", "y", "z")


class CellError(InputError):
    """A cell file that cannot be used; the message names file, key and value."""


# ---------------------------------------------------------------------------
# Schema (file side). Values are converted to SI floats by the validators.
# ---------------------------------------------------------------------------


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


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _CellSection(_Strict):
    name: str
    gravity: Accel = 9.81


class _Wing(_Strict):
    mass: Mass
    inertia: tuple[Inertia, Inertia, Inertia] | tuple[
        tuple[Inertia, Inertia, Inertia], tuple[Inertia, Inertia, Inertia], tuple[Inertia, Inertia, Inertia]
    ]
    center_of_mass: tuple[Length, Length, Length] = (0.0, 0.0, 0.0)
    mesh: str | None = None  # optional STL/OBJ path (relative to the cell file), for reports
    mesh_unit: Length = 1.0  # metres per mesh-file unit: "mm" for a mesh drawn in mm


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
    max_internal_force: Force = 5000.0
    stop_time: Time = 0.2


class _CellFile(_Strict):
    cell: _CellSection
    wing: _Wing
    positioner: list[_Positioner]
    move: _Move
    servo: _Servo = _Servo()


# ---------------------------------------------------------------------------
# Model (computation side): frozen dataclasses of SI numpy arrays.
# ---------------------------------------------------------------------------


def _ro(a) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass(frozen=True)
class Move:
    """A planned move of the wing posture.

    start, target: (6,) posture ``[px, py, pz, phi, theta, psi]`` (m, m, m, rad, rad, rad),
      position of {M}'s origin in {F} and Euler-313 angles.
    duration: s. rate: output samples per second, Hz. profile: time law ("quintic").
    path: "euler313" (each angle follows the quintic, the paper) or "geodesic".
    """

    start: np.ndarray
    target: np.ndarray
    duration: float
    rate: float = 100.0
    profile: str = "quintic"
    path: str = "euler313"

    @property
    def samples(self) -> int:
        """Number of samples, duration x rate + 1 (both ends included)."""
        return int(round(self.duration * self.rate)) + 1


@dataclass(frozen=True)
class Limits:
    """Per-axis limits, (N, 3) in SI; NaN where the cell sets no limit (unchecked).

    stroke: (N, 3, 2) joint-coordinate range [lo, hi], m. max_speed m/s, max_accel m/s^2,
    max_force N (axial), max_torque N m (motor peak), max_rms_torque N m,
    max_motor_speed rad/s.
    """

    stroke: np.ndarray
    max_speed: np.ndarray
    max_accel: np.ndarray
    max_force: np.ndarray
    max_torque: np.ndarray
    max_rms_torque: np.ndarray
    max_motor_speed: np.ndarray


@dataclass(frozen=True)
class Contact:
    """End-effector cups, (N,) or (N, 3); NaN where the cell sets nothing.

    normal: (N, 3) unit skin normal at the cup in {M}, pointing into the wing.
    static_friction: (N,) coefficient (NaN: no-slip unchecked). vacuum_hold: (N,) N,
    pull force of the cup (0 when the table omits it: a pad that only pushes).
    min_press: (N,) N, least compression wanted (NaN: none). safety_factor: (N,), >= 1,
    default 2. present: (N,) bool, whether the positioner has a contact table (all NaN
    where it has none: the cup is unchecked).
    """

    normal: np.ndarray
    static_friction: np.ndarray
    vacuum_hold: np.ndarray
    min_press: np.ndarray
    safety_factor: np.ndarray
    present: np.ndarray


@dataclass(frozen=True)
class ServoSettings:
    """Servo-simulation settings of the cell (SI), used by :mod:`wingalign.servo.api`.

    period: servo period, s. contact_stiffness N/m, contact_damping N s/m: the 3D
    spring-damper joining each end-effector to the wing. bandwidth: Hz, of the gains
    tuned by ``wingalign.servo.api.tune_gains``. feedforward: velocity and torque
    feed-forward on. max_following_error m, max_internal_force N: supervisor limits.
    stop_time: s, duration of the supervisor's controlled stop.
    kp (1/s), kv (N s/m), ki (N/m): (N, 3) drive gains, NaN = tuned. viscous: (N, 3)
    N s/m. encoder_resolution: (N, 3) m (default lead * reduction / 2^20).
    """

    period: float
    contact_stiffness: float
    contact_damping: float
    bandwidth: float
    feedforward: bool
    max_following_error: float
    max_internal_force: float
    stop_time: float
    kp: np.ndarray
    kv: np.ndarray
    ki: np.ndarray
    viscous: np.ndarray
    encoder_resolution: np.ndarray


@dataclass(frozen=True)
class Cell:
    """An alignment cell: wing, N positioners, the move. Immutable; SI units.

    Arrays over positioners are (N, 3): (positioner, axis x/y/z of the positioner).

    name: str. gravity: g0, m/s^2 (gravity is ``[0, 0, -g0]`` in {F}).
    mass: wing mass m_B, kg. inertia: (3, 3) about the centre of mass, {M} axes, kg m^2.
    com: (3,) centre of mass c in {M}, m.
    names: N positioner names. attach: (N, 3) r_i, end-effector centres in {M}, m.
    base_origin: (N, 3) b_i in {F}, m. base_yaw: (N,) gamma_i, rad.
    masses: (N, 3) m1 (x slide), m2 (y slide + cylinder), m3 (rod), kg.
    lead: (N, 3) screw lead l, m per turn. reduction: (N, 3) eta, screw turns per motor turn.
    rotor_inertia: (N, 3) J at the motor, kg m^2. friction: (N, 3) mu_x, mu_y, mu_z.
    torque_weight: (N, 3) weights of squared motor torques for the optimal distribution.
    """

    name: str
    gravity: float
    mass: float
    inertia: np.ndarray
    com: np.ndarray
    names: tuple[str, ...]
    attach: np.ndarray
    base_origin: np.ndarray
    base_yaw: np.ndarray
    masses: np.ndarray
    lead: np.ndarray
    reduction: np.ndarray
    rotor_inertia: np.ndarray
    friction: np.ndarray
    torque_weight: np.ndarray
    limits: Limits
    contact: Contact
    move: Move
    servo: ServoSettings
    mesh: str | None = None
    mesh_unit: float = 1.0
    source: str | None = None
    sha256: str | None = None
    raw: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def n(self) -> int:
        """Number of positioners N."""
        return len(self.names)

    def with_move(self, **changes) -> "Cell":
        """A copy with the move's fields replaced (start, target, duration, rate, path...)."""
        return dataclasses.replace(self, move=dataclasses.replace(self.move, **changes))

    def replace(self, **changes) -> "Cell":
        """A copy with top-level fields replaced (arrays are copied read-only)."""
        fixed = {k: (_ro(v) if isinstance(v, np.ndarray) else v) for k, v in changes.items()}
        return dataclasses.replace(self, **fixed)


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
    p = builtin_cell_path() if path is None else Path(path)
    try:
        raw_bytes = p.read_bytes()
    except OSError as exc:
        raise CellError(f"{p}: cannot read the cell file ({exc.strerror or exc})") from None
    try:
        data = tomllib.loads(raw_bytes.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise CellError(f"{p}: not a valid TOML file ({exc})") from None
    cell = parse_cell(data, source=str(p))
    return dataclasses.replace(cell, sha256=hashlib.sha256(raw_bytes).hexdigest())


def _loc(loc: tuple, data: dict) -> str:
    out = ""
    for i, part in enumerate(loc):
        if isinstance(part, int):
            out += f"[{part}]"
            if i > 0 and loc[i - 1] == "positioner":
                try:
                    out += f" ({data['positioner'][part]['name']})"
                except (KeyError, IndexError, TypeError):
                    pass
        else:
            if str(part).startswith(("tuple[", "function-", "float")):
                continue  # pydantic union-branch markers
            out += ("." if out else "") + ("from" if part == "from_" else str(part))
    return out


def _format_validation(exc: ValidationError, data: dict, source: str) -> str:
    lines = []
    seen = set()
    for err in exc.errors():
        key = _loc(err["loc"], data)
        if key in seen:
            continue
        seen.add(key)
        msg = err["msg"].removeprefix("Value error, ")
        if err["type"] == "missing":
            lines.append(f"{source}: {key}: missing key")
        elif err["type"] == "extra_forbidden":
            lines.append(f"{source}: {key}: unknown key (value {err['input']!r})")
        else:
            lines.append(f"{source}: {key} = {err['input']!r}: {msg}")
    return "\n".join(lines)


def parse_cell(data: dict, *, source: str = "<cell>") -> Cell:
    """Check a cell given as a dict (parsed TOML) and build the :class:`Cell`."""
    try:
        f = _CellFile.model_validate(data)
    except ValidationError as exc:
        raise CellError(_format_validation(exc, data, source)) from None
    return _build(f, data, source)


def _err(source: str, key: str, value, why: str) -> CellError:
    return CellError(f"{source}: {key} = {value!r}: {why}")


def _build(f: _CellFile, data: dict, source: str) -> Cell:
    P = f.positioner
    N = len(P)
    if N < 3:
        raise _err(source, "positioner", [p.name for p in P], f"a cell needs at least 3 positioners, got {N}")
    names = [p.name for p in P]
    for i, nm in enumerate(names):
        if not nm.strip() or any(c in nm for c in ",\n\"") or "_" in nm:
            raise _err(source, f"positioner[{i}].name", nm, "a name must be non-empty, without commas, quotes or underscores")
        if names.index(nm) != i:
            raise _err(source, f"positioner[{i}] ({nm}).name", nm, f"duplicate name (also positioner[{names.index(nm)}])")
    if f.cell.gravity < 0:
        raise _err(source, "cell.gravity", data["cell"].get("gravity"), "gravity g0 must be >= 0")
    if f.wing.mass <= 0:
        raise _err(source, "wing.mass", data["wing"]["mass"], "mass must be positive")
    I = np.array(f.wing.inertia, dtype=float)
    I = np.diag(I) if I.ndim == 1 else I
    if not np.allclose(I, I.T, rtol=1e-9, atol=1e-12 * max(1.0, np.abs(I).max())):
        raise _err(source, "wing.inertia", data["wing"]["inertia"], "inertia must be symmetric")
    ev = np.linalg.eigvalsh(I)
    # relative: a zero principal moment in turned axes comes out of eigvalsh as +-1e-14
    if ev.min() <= 1e-9 * np.abs(ev).max():
        raise _err(source, "wing.inertia", data["wing"]["inertia"], f"inertia must be positive definite (eigenvalues {ev.tolist()})")
    if ev[0] + ev[1] < ev[2] * (1 - 1e-9):
        raise _err(source, "wing.inertia", data["wing"]["inertia"], f"principal moments {ev.tolist()} break the triangle inequality: no rigid body has them")

    def arr(attr):
        return np.array([getattr(p, attr) for p in P], dtype=float)

    def positive(attr, a):
        bad = np.argwhere(~(a > 0))
        if bad.size:
            i, k = bad[0]
            raise _err(source, f"positioner[{i}] ({names[i]}).{attr}[{k}]", data["positioner"][i][attr][k], f"{attr} must be positive")

    def nonneg(attr, a):
        bad = np.argwhere(~(a >= 0))
        if bad.size:
            i, k = bad[0]
            raise _err(source, f"positioner[{i}] ({names[i]}).{attr}[{k}]", data["positioner"][i][attr][k], f"{attr} must be >= 0")

    masses, lead, red = arr("masses"), arr("lead"), arr("reduction")
    positive("masses", masses)
    positive("lead", lead)
    positive("reduction", red)
    rot, fric, wts = arr("rotor_inertia"), arr("friction"), arr("torque_weight")
    nonneg("rotor_inertia", rot)
    nonneg("friction", fric)
    positive("torque_weight", wts)

    attach = arr("attach")
    com = np.array(f.wing.center_of_mass)
    _check_attachments(attach - com, source)

    limits = _limits(P, data, source, names)
    contact = _contact(P, data, source, names)
    servo = _servo(f, P, data, source, names)

    m = f.move
    if m.duration <= 0:
        raise _err(source, "move.duration", data["move"]["duration"], "duration must be positive")
    if m.rate <= 0:
        raise _err(source, "move.rate", data["move"].get("rate"), "rate must be positive")
    move = Move(start=_ro(m.from_), target=_ro(m.to), duration=m.duration, rate=m.rate, profile=m.profile, path=m.path)

    return Cell(
        name=f.cell.name,
        gravity=f.cell.gravity,
        mass=f.wing.mass,
        inertia=_ro(I),
        com=_ro(com),
        names=tuple(names),
        attach=_ro(attach),
        base_origin=_ro(arr_base(P, "origin")),
        base_yaw=_ro([p.base.yaw for p in P]),
        masses=_ro(masses),
        lead=_ro(lead),
        reduction=_ro(red),
        rotor_inertia=_ro(rot),
        friction=_ro(fric),
        torque_weight=_ro(wts),
        limits=limits,
        contact=contact,
        move=move,
        servo=servo,
        mesh=f.wing.mesh,
        mesh_unit=f.wing.mesh_unit,
        source=source,
        raw=data,
    )


def arr_base(P, attr):
    return np.array([getattr(p.base, attr) for p in P], dtype=float)


def _check_attachments(r: np.ndarray, source: str) -> None:
    """W = [I..I; [r_i]x..] has rank 6 iff the points r_i are not collinear."""
    centred = r - r.mean(axis=0)
    s = np.linalg.svd(centred, compute_uv=False)
    scale = max(s[0], 1e-12)
    if s[1] <= 1e-6 * scale:
        raise CellError(
            f"{source}: positioner[*].attach = {np.round(r * 1e3, 3).tolist()} mm: the attachment points are collinear "
            f"(singular values {s.tolist()} m); W loses rank and the cell cannot hold a wing"
        )


def _limits(P, data, source, names) -> Limits:
    N = len(P)
    out = {}
    for key in ("max_speed", "max_accel", "max_force", "max_torque", "max_rms_torque", "max_motor_speed"):
        a = np.full((N, 3), np.nan)
        for i, p in enumerate(P):
            v = getattr(p, key)
            if v is not None:
                for k in range(3):
                    if not v[k] > 0:
                        raise _err(source, f"positioner[{i}] ({names[i]}).{key}[{k}]", data["positioner"][i][key][k], "a limit must be positive")
                a[i] = v
        out[key] = _ro(a)
    st = np.full((N, 3, 2), np.nan)
    for i, p in enumerate(P):
        if p.stroke is not None:
            for k in range(3):
                lo, hi = p.stroke[k]
                if not lo < hi:
                    raise _err(source, f"positioner[{i}] ({names[i]}).stroke[{k}]", data["positioner"][i]["stroke"][k], "stroke must be [lo, hi] with lo < hi")
            st[i] = p.stroke
    return Limits(stroke=_ro(st), **out)


def _contact(P, data, source, names) -> Contact:
    N = len(P)
    normal = np.tile([0.0, 0.0, 1.0], (N, 1))
    mu, hold, press, sf = (np.full(N, np.nan) for _ in range(4))
    present = np.zeros(N, dtype=bool)
    for i, p in enumerate(P):
        c = p.contact
        if c is None:
            continue
        key = f"positioner[{i}] ({names[i]}).contact"
        raw = data["positioner"][i]["contact"]
        present[i] = True
        nv = np.array(c.normal)
        if np.linalg.norm(nv) < 1e-9:
            raise _err(source, key + ".normal", raw.get("normal"), "the normal must be a non-zero vector")
        normal[i] = nv / np.linalg.norm(nv)
        if c.static_friction is not None and not c.static_friction >= 0:
            raise _err(source, key + ".static_friction", raw["static_friction"], "must be >= 0")
        if not c.vacuum_hold >= 0:
            raise _err(source, key + ".vacuum_hold", raw["vacuum_hold"], "must be >= 0 (the force the cup can pull with)")
        if c.min_press is not None and not c.min_press >= 0:
            raise _err(source, key + ".min_press", raw["min_press"], "must be >= 0 (the least compression wanted)")
        if not c.safety_factor >= 1:
            raise _err(source, key + ".safety_factor", raw["safety_factor"], "must be >= 1 (below 1 credits the cup with more than it holds)")
        mu[i] = np.nan if c.static_friction is None else c.static_friction
        hold[i] = c.vacuum_hold
        press[i] = np.nan if c.min_press is None else c.min_press
        sf[i] = c.safety_factor
    return Contact(normal=_ro(normal), static_friction=_ro(mu), vacuum_hold=_ro(hold), min_press=_ro(press), safety_factor=_ro(sf), present=_ro(present).astype(bool))


def _servo(f, P, data, source, names) -> ServoSettings:
    s = f.servo
    for key in ("period", "contact_stiffness", "bandwidth", "max_following_error", "max_internal_force", "stop_time"):
        v = getattr(s, key)
        if not v > 0:
            raise _err(source, f"servo.{key}", data.get("servo", {}).get(key), "must be positive")
    if not s.contact_damping >= 0:
        raise _err(source, "servo.contact_damping", data["servo"]["contact_damping"], "must be >= 0")
    N = len(P)

    def gains(attr, zero_ok=False):
        a = np.full((N, 3), np.nan)
        for i, p in enumerate(P):
            v = getattr(p.servo, attr)
            if v is not None:
                for k in range(3):
                    if not (v[k] >= 0 if zero_ok else v[k] > 0):
                        raise _err(source, f"positioner[{i}] ({names[i]}).servo.{attr}[{k}]", data["positioner"][i]["servo"][attr][k], "must be >= 0" if zero_ok else "must be positive")
                a[i] = v
        return _ro(a)

    visc = np.array([p.servo.viscous for p in P], dtype=float)
    if (visc < 0).any():
        i, k = np.argwhere(visc < 0)[0]
        raise _err(source, f"positioner[{i}] ({names[i]}).servo.viscous[{k}]", data["positioner"][i]["servo"]["viscous"][k], "must be >= 0")
    enc = np.array(
        [p.servo.encoder_resolution if p.servo.encoder_resolution is not None else tuple(np.multiply(p.lead, p.reduction) / 2**20) for p in P], dtype=float
    )
    if not (enc > 0).all():
        i, k = np.argwhere(~(enc > 0))[0]
        raise _err(source, f"positioner[{i}] ({names[i]}).servo.encoder_resolution[{k}]", data["positioner"][i]["servo"]["encoder_resolution"][k], "must be positive")
    return ServoSettings(
        period=s.period,
        contact_stiffness=s.contact_stiffness,
        contact_damping=s.contact_damping,
        bandwidth=s.bandwidth,
        feedforward=s.feedforward,
        max_following_error=s.max_following_error,
        max_internal_force=s.max_internal_force,
        stop_time=s.stop_time,
        kp=gains("kp"),
        kv=gains("kv"),
        ki=gains("ki", zero_ok=True),
        viscous=_ro(visc),
        encoder_resolution=_ro(enc),
    )
