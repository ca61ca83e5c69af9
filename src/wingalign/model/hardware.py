"""The cell as the computation sees it: frozen dataclasses of SI numpy arrays.

:class:`Hardware` is the physical cell: the wing, the N positioners (geometry, masses,
screws, friction), their limits, the cups and the servo settings. :class:`Cell` is the
hardware with a :class:`Move` beside it: the one object the pipeline takes
(``cell.move`` is the move, ``cell.hardware`` the hardware alone). Both are immutable;
``replace`` and ``with_move`` return checked copies (:meth:`Hardware.validate`, the same
checks as the file loader, :mod:`wingalign.model.validate`).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from wingalign.model.errors import CellError
from wingalign.model.validate import move_problems, problems

__all__ = ["Cell", "CellError", "Contact", "Hardware", "Limits", "Move", "ServoSettings", "AXES"]

AXES = ("x", "y", "z")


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
    feed-forward on. max_following_error m, max_internal_force N: supervisor limits
    (max_internal_force NaN: not set, the servo derives it from the cups' no-slip capacity,
    ``wingalign.servo.supervisor.internal_force_limit``).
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


def _raise_first(where: str, found) -> None:
    """Raise a CellError for the first :class:`Problem` in ``found`` (SI values quoted)."""
    for p in found:
        raise CellError(f"{where}: {p.message}" if p.message else f"{where}: {p.key} = {p.value!r} (SI): {p.why}")


@dataclass(frozen=True)
class Hardware:
    """The physical cell: wing, N positioners, limits, cups, servo settings. Immutable; SI.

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
    limits, contact, servo: :class:`Limits`, :class:`Contact`, :class:`ServoSettings`.
    mesh, mesh_unit: the wing's drawing (path, metres per file unit), for reports.
    cte: the wing's linear expansion coefficient, 1/K, or None (no temperature compensation).
    source, sha256, raw: the cell file's path, hash and parsed contents (provenance).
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
    servo: ServoSettings
    mesh: str | None = None
    mesh_unit: float = 1.0
    cte: float | None = None
    source: str | None = None
    sha256: str | None = None
    raw: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def n(self) -> int:
        """Number of positioners N."""
        return len(self.names)

    def validate(self):
        """Check every rule of a cell file (:mod:`wingalign.model.validate`); returns self.

        Raises :class:`CellError` naming the cell, the key and the (SI) value.
        """
        _raise_first(self.source or f"cell {self.name!r}", problems(self))
        return self

    def replace(self, **changes):
        """A checked copy with top-level fields replaced (arrays are copied read-only)."""
        fixed = {k: (_ro(v) if isinstance(v, np.ndarray) else v) for k, v in changes.items()}
        return dataclasses.replace(self, **fixed).validate()


@dataclass(frozen=True)
class Cell(Hardware):
    """An alignment cell: the :class:`Hardware` and the :class:`Move` it is to make.

    Every field of :class:`Hardware`, plus ``move``. ``with_move`` changes the move,
    ``replace`` any field, both checked; ``hardware`` drops the move.
    """

    move: Move = field(kw_only=True)

    @classmethod
    def of(cls, hardware: Hardware, move: Move) -> "Cell":
        """The cell of ``hardware`` making ``move`` (checked)."""
        fields = {f.name: getattr(hardware, f.name) for f in dataclasses.fields(Hardware)}
        return cls(**fields, move=move).validate()

    @property
    def hardware(self) -> Hardware:
        """The hardware alone (no move)."""
        return Hardware(**{f.name: getattr(self, f.name) for f in dataclasses.fields(Hardware)})

    def with_move(self, **changes) -> "Cell":
        """A copy with the move's fields replaced (start, target, duration, rate, path...),
        checked like a cell file's move."""
        fixed = {k: (_ro(v) if k in ("start", "target") else v) for k, v in changes.items()}
        move = dataclasses.replace(self.move, **fixed)
        _raise_first(self.source or f"cell {self.name!r}", move_problems(move))
        return dataclasses.replace(self, move=move)
