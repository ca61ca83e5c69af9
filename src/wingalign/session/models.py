"""The records of alignment sessions: SQLAlchemy 2 models (typed ``Mapped[...]``).

One database holds every session: what was measured (every point, the instrument, the
raw file's SHA-256), what was fitted (posture, covariance, residuals, rejected points),
what was planned and checked (parameters, hash, verdict, violations), what was sent to
the controller and what it did (commands, state changes, stop reasons), and the files
(large time series as Parquet next to the database, referenced by path and SHA-256).
The station's ``users`` and ``events`` (the audit trail) live here too.

Units: SI (m, rad, s, N). Arrays are JSON lists: postures (6,) ``[x, y, z, phi, theta,
psi]`` in {F} (Euler 313), covariances (6, 6) in the order and frame of
:data:`wingalign.metrology.fit.COVARIANCE_ORDER`. Times are UTC.

The schema is made and changed only by the Alembic migrations in
``wingalign/session/migrations`` (the initial one creates every table); a change here is
a new migration (``tests/test_session_records.py`` checks that the migrated schema and
these models agree).
"""
from __future__ import annotations

import datetime as dt
from typing import Any, Optional

from sqlalchemy import JSON, CheckConstraint, DateTime, Float, ForeignKey, Index, LargeBinary, MetaData, String, Text, func
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship
from sqlalchemy.types import TypeDecorator

__all__ = ["Base", "Session", "Iteration", "Measurement", "Point", "FitRecord", "Plan", "Execution", "Command",
           "StateChange", "File", "FileBlob", "User", "Event", "Problem", "RecordLink", "MatingFit", "KeyCharacteristic", "ROLES", "OUTCOMES", "utcnow"]

#: roles of station users, least to most privileged
ROLES = ("viewer", "operator", "engineer", "admin")
#: a session's outcome; "running" while a process owns it (shown as "interrupted" once
#: that process is gone, see :mod:`wingalign.session.records`)
OUTCOMES = ("running", "in_tolerance", "not_reached", "stopped", "interrupted")


def utcnow() -> dt.datetime:
    """Now, UTC, timezone-aware."""
    return dt.datetime.now(dt.timezone.utc)


class UTCDateTime(TypeDecorator):
    """A UTC timestamp: stored naive (UTC) on every backend, read back timezone-aware."""

    impl = DateTime
    cache_ok = True

    def process_bind_param(self, value, dialect):
        if value is None:
            return None
        if value.tzinfo is None:
            raise ValueError("naive datetime: records store UTC times (use wingalign.session.models.utcnow())")
        return value.astimezone(dt.timezone.utc).replace(tzinfo=None)

    def process_result_value(self, value, dialect):
        return None if value is None else value.replace(tzinfo=dt.timezone.utc)


class Base(DeclarativeBase):
    metadata = MetaData(naming_convention={"ix": "ix_%(table_name)s_%(column_0_N_name)s", "uq": "uq_%(table_name)s_%(column_0_N_name)s",
                                           "ck": "ck_%(table_name)s_%(constraint_name)s",
                                           "fk": "fk_%(table_name)s_%(column_0_name)s_%(referred_table_name)s",
                                           "pk": "pk_%(table_name)s"})
    type_annotation_map = {dt.datetime: UTCDateTime, dict[str, Any]: JSON, list[Any]: JSON}


def _fk(target: str, nullable: bool = False):
    return mapped_column(ForeignKey(target, ondelete="CASCADE"), index=True, nullable=nullable)


class Session(Base):
    """One alignment session: a cell, a target, iterations until in tolerance (or not).

    cell_text: the cell file's content; cell_sha256 its hash. target: (6,) posture.
    tolerance: {"position": m, "angle": rad or null, "confidence": probability}.
    settings: the options of the run (tracker, controller, simulation settings...).
    nominal: {"names": [...], "xyz": (K, 3) m, "sigma": (K, 3) m or null}: the points.
    owner_pid, owner_host: the process running it (while outcome is "running").
    cell_hold: the cell's name while the session's process holds the cell (null otherwise;
    unique: one cell, one holding session; wingalign.session.hold).
    last_step: the last step committed (e.g. "iteration 2: executed").
    """

    __tablename__ = "sessions"
    __table_args__ = (CheckConstraint("outcome IN ('running', 'in_tolerance', 'not_reached', 'stopped', 'interrupted')",
                                      name="outcome"),
                      # one cell, at most one session holding it (wingalign.session.hold); NULLs do not collide
                      Index("ux_sessions_cell_hold", "cell_hold", unique=True))

    id: Mapped[int] = mapped_column(primary_key=True)
    cell_name: Mapped[str] = mapped_column(String(200))
    cell_source: Mapped[Optional[str]] = mapped_column(Text)
    cell_text: Mapped[str] = mapped_column(Text)
    cell_sha256: Mapped[str] = mapped_column(String(64))
    software_version: Mapped[str] = mapped_column(String(40))
    operator: Mapped[str] = mapped_column(String(200))
    started_at: Mapped[dt.datetime]
    ended_at: Mapped[Optional[dt.datetime]]
    outcome: Mapped[str] = mapped_column(String(20), default="running", index=True)
    stop_reason: Mapped[Optional[str]] = mapped_column(Text)
    exit_code: Mapped[Optional[int]]
    last_step: Mapped[Optional[str]] = mapped_column(Text)
    target: Mapped[list[Any]]
    tolerance: Mapped[dict[str, Any]]
    max_iterations: Mapped[int]
    nominal: Mapped[dict[str, Any]]
    tracker: Mapped[str] = mapped_column(Text)
    controller: Mapped[str] = mapped_column(Text)
    settings: Mapped[dict[str, Any]]
    owner_pid: Mapped[Optional[int]]
    owner_host: Mapped[Optional[str]] = mapped_column(String(255))
    resumed_count: Mapped[int] = mapped_column(default=0)
    #: the cell's name while this session's process holds the cell (align, from start to end), else null
    cell_hold: Mapped[Optional[str]] = mapped_column(String(200))

    iterations: Mapped[list["Iteration"]] = relationship(back_populates="session", order_by="Iteration.number",
                                                         cascade="all, delete-orphan")


class Iteration(Base):
    """One pass of the loop: measure, fit, (plan, check, execute).

    number: 0, 1, ... within the session (a resumed session continues the count).
    joint_before: {"P1.x": m, ...} the encoder positions when it began (or null).
    deviation_max: m, the largest target-point deviation measured before the move.
    in_tolerance: the verdict of that measurement; confidence its probability.
    step: the last step committed: started, measured, fitted, planned, approved,
      executing, executed, done.
    """

    __tablename__ = "iterations"
    __table_args__ = (Index("ix_iterations_session_number", "session_id", "number", unique=True),)

    id: Mapped[int] = mapped_column(primary_key=True)
    session_id: Mapped[int] = mapped_column(ForeignKey("sessions.id", ondelete="CASCADE"))
    number: Mapped[int]
    started_at: Mapped[dt.datetime]
    ended_at: Mapped[Optional[dt.datetime]]
    step: Mapped[str] = mapped_column(Text)  # Text since 0008: "interrupted (executing)" is longer than 20
    joint_before: Mapped[Optional[dict[str, Any]]]
    deviation_max: Mapped[Optional[float]] = mapped_column(Float)
    angle_deviation: Mapped[Optional[float]] = mapped_column(Float)
    in_tolerance: Mapped[Optional[bool]]
    confidence: Mapped[Optional[float]] = mapped_column(Float)

    session: Mapped[Session] = relationship(back_populates="iterations")
    measurements: Mapped[list["Measurement"]] = relationship(order_by="Measurement.id", cascade="all, delete-orphan")
    fits: Mapped[list["FitRecord"]] = relationship(order_by="FitRecord.id", cascade="all, delete-orphan")
    plans: Mapped[list["Plan"]] = relationship(order_by="Plan.id", cascade="all, delete-orphan")
    executions: Mapped[list["Execution"]] = relationship(order_by="Execution.id", cascade="all, delete-orphan")
    mating_fits: Mapped[list["MatingFit"]] = relationship(order_by="MatingFit.id", cascade="all, delete-orphan")


class File(Base):
    """A file next to the database: path relative to the database's folder, SHA-256, size."""

    __tablename__ = "files"

    id: Mapped[int] = mapped_column(primary_key=True)
    session_id: Mapped[Optional[int]] = _fk("sessions.id", nullable=True)
    kind: Mapped[str] = mapped_column(String(40))
    path: Mapped[str] = mapped_column(Text)
    sha256: Mapped[str] = mapped_column(String(64))
    size: Mapped[int]
    created_at: Mapped[dt.datetime]


class FileBlob(Base):
    """The bytes of a :class:`File` kept inside the database (every backend but SQLite,
    whose files are next to the database file): the store every station of one database
    reaches. file_id: the file's row; data: its bytes (their SHA-256 is the file's)."""

    __tablename__ = "file_blobs"

    file_id: Mapped[int] = mapped_column(ForeignKey("files.id", ondelete="CASCADE"), primary_key=True)
    data: Mapped[bytes] = mapped_column(LargeBinary)


class Measurement(Base):
    """One measurement of the wing points (a tracker file, or the virtual tracker).

    source: the file read (or "virtual tracker"); raw_file_id: the copy kept next to the
    database (its SHA-256 is the raw file's). instrument, station ((3,) m in {F}),
    temperature (deg C), pressure (Pa) where given. unit: the unit the file was read in.
    """

    __tablename__ = "measurements"

    id: Mapped[int] = mapped_column(primary_key=True)
    iteration_id: Mapped[int] = _fk("iterations.id")
    at: Mapped[dt.datetime]
    source: Mapped[str] = mapped_column(Text)
    instrument: Mapped[Optional[str]] = mapped_column(Text)
    station: Mapped[Optional[list[Any]]]
    temperature: Mapped[Optional[float]] = mapped_column(Float)
    pressure: Mapped[Optional[float]] = mapped_column(Float)
    unit: Mapped[str] = mapped_column(String(20))
    raw_sha256: Mapped[Optional[str]] = mapped_column(String(64))
    raw_file_id: Mapped[Optional[int]] = mapped_column(ForeignKey("files.id"), nullable=True)

    points: Mapped[list["Point"]] = relationship(order_by="Point.id", cascade="all, delete-orphan")


class Point(Base):
    """One measured point: name, coordinates (m, the measurement's frame), 1-sigma per axis (m)."""

    __tablename__ = "points"

    id: Mapped[int] = mapped_column(primary_key=True)
    measurement_id: Mapped[int] = _fk("measurements.id")
    name: Mapped[str] = mapped_column(String(200))
    x: Mapped[float] = mapped_column(Float)
    y: Mapped[float] = mapped_column(Float)
    z: Mapped[float] = mapped_column(Float)
    sx: Mapped[Optional[float]] = mapped_column(Float)
    sy: Mapped[Optional[float]] = mapped_column(Float)
    sz: Mapped[Optional[float]] = mapped_column(Float)


class FitRecord(Base):
    """The posture fitted to a measurement, and the deviation from the target.

    posture (6,); covariance (6, 6); residuals {name: [dx, dy, dz] m}; rejected [names];
    flagged [names]; lock {dof: value}; deviations {name: m} of every target point;
    deviation_max m; angle_deviation rad; in_tolerance, confidence; detail: the rest of
    the fit (rms, max, variance factor, sigma source, dof, notes, scores).
    """

    __tablename__ = "fits"

    id: Mapped[int] = mapped_column(primary_key=True)
    iteration_id: Mapped[int] = _fk("iterations.id")
    measurement_id: Mapped[int] = _fk("measurements.id")
    at: Mapped[dt.datetime]
    posture: Mapped[list[Any]]
    covariance: Mapped[list[Any]]
    residuals: Mapped[dict[str, Any]]
    rejected: Mapped[list[Any]]
    flagged: Mapped[list[Any]]
    lock: Mapped[dict[str, Any]]
    rms: Mapped[float] = mapped_column(Float)
    deviations: Mapped[dict[str, Any]]
    deviation_max: Mapped[float] = mapped_column(Float)
    angle_deviation: Mapped[float] = mapped_column(Float)
    in_tolerance: Mapped[bool]
    confidence: Mapped[float] = mapped_column(Float)
    detail: Mapped[dict[str, Any]]


class MatingFit(Base):
    """The part the wing joins, measured with the wing (a session with a join file;
    migration 0009): its fitted posture and covariance, and the wing's target posture
    computed from the key characteristics.

    name: the mating part's; posture (6,) in {F}; covariance (6, 6); residuals {name: [dx,
    dy, dz] m}; rejected [names]; rms m; target (6,) the wing's target posture; method
    "tolerance" or "least-squares"; objective: the largest normalised deviation at the
    target (<= 1: every zone can be met); moved: {"translation" m, "rotation" rad} since
    the previous iteration's measurement of it (null for the first); detail: the rest.
    """

    __tablename__ = "mating_fits"

    id: Mapped[int] = mapped_column(primary_key=True)
    iteration_id: Mapped[int] = _fk("iterations.id")
    measurement_id: Mapped[int] = _fk("measurements.id")
    fit_id: Mapped[Optional[int]] = mapped_column(ForeignKey("fits.id"), nullable=True)
    at: Mapped[dt.datetime]
    name: Mapped[str] = mapped_column(String(200))
    posture: Mapped[list[Any]]
    covariance: Mapped[list[Any]]
    residuals: Mapped[dict[str, Any]]
    rejected: Mapped[list[Any]]
    rms: Mapped[float] = mapped_column(Float)
    target: Mapped[list[Any]]
    method: Mapped[str] = mapped_column(String(20))
    objective: Mapped[float] = mapped_column(Float)
    moved: Mapped[Optional[dict[str, Any]]]
    detail: Mapped[dict[str, Any]]

    characteristics: Mapped[list["KeyCharacteristic"]] = relationship(order_by="KeyCharacteristic.id", cascade="all, delete-orphan")


class KeyCharacteristic(Base):
    """A key characteristic judged at one measurement (migration 0009): deviation (3,) m in
    the mating part's frame {J}, zone (3,) m half-widths, sigma (3,) m, normalised (the
    largest fraction of the zone used), in_zone (the estimate), confidence (the
    probability that the true deviation is in the zone)."""

    __tablename__ = "key_characteristics"

    id: Mapped[int] = mapped_column(primary_key=True)
    mating_fit_id: Mapped[int] = _fk("mating_fits.id")
    name: Mapped[str] = mapped_column(String(200))
    deviation: Mapped[list[Any]]
    zone: Mapped[list[Any]]
    sigma: Mapped[list[Any]]
    normalised: Mapped[float] = mapped_column(Float)
    in_zone: Mapped[bool]
    confidence: Mapped[float] = mapped_column(Float)


class Plan(Base):
    """A planned, checked correction: start and target postures, parameters, hash, verdict.

    parameters: {"duration", "rate", "path", "distribution", "margin", ...}; plan_hash:
    SHA-256 of the set-points; verdict: "go", "no-go" or "refused" (the correction could
    not be checked); decision: that verdict in full, as every command computes it
    (:meth:`wingalign.check.verdict.Verdict.to_dict`: exit code, label, the parts checked,
    the reasons, every finding; migration 0003, None on older rows); violations: the
    check's list (SI); check: the rest of the check (tightest margin, notes).
    approved_by / approved_at: who let it go.
    """

    __tablename__ = "plans"

    id: Mapped[int] = mapped_column(primary_key=True)
    iteration_id: Mapped[int] = _fk("iterations.id")
    fit_id: Mapped[Optional[int]] = mapped_column(ForeignKey("fits.id"), nullable=True)
    at: Mapped[dt.datetime]
    start: Mapped[list[Any]]
    target: Mapped[list[Any]]
    parameters: Mapped[dict[str, Any]]
    plan_hash: Mapped[str] = mapped_column(String(64))
    verdict: Mapped[str] = mapped_column(String(10))
    decision: Mapped[Optional[dict[str, Any]]]
    violations: Mapped[list[Any]]
    check: Mapped[dict[str, Any]]
    approved_by: Mapped[Optional[str]] = mapped_column(String(200))
    approved_at: Mapped[Optional[dt.datetime]]


class Execution(Base):
    """A plan sent to the controller, and what happened.

    state: the controller state at the end; completed; stop_reason; stopped_at (s,
    controller time); link_lost_at; max_following_error m; peak_internal_force N;
    min_cup_margin; final_joint {"P1.x": m}; detail (start shift, ...);
    feedback_file_id: the Parquet file of the feedback series.
    """

    __tablename__ = "executions"

    id: Mapped[int] = mapped_column(primary_key=True)
    iteration_id: Mapped[int] = _fk("iterations.id")
    plan_id: Mapped[int] = _fk("plans.id")
    started_at: Mapped[dt.datetime]
    ended_at: Mapped[Optional[dt.datetime]]
    controller: Mapped[str] = mapped_column(Text)
    approved_by: Mapped[Optional[str]] = mapped_column(String(200))
    completed: Mapped[Optional[bool]]
    state: Mapped[Optional[str]] = mapped_column(String(40))
    stop_reason: Mapped[Optional[str]] = mapped_column(Text)
    stopped_at: Mapped[Optional[float]] = mapped_column(Float)
    link_lost_at: Mapped[Optional[float]] = mapped_column(Float)
    max_following_error: Mapped[Optional[float]] = mapped_column(Float)
    peak_internal_force: Mapped[Optional[float]] = mapped_column(Float)
    min_cup_margin: Mapped[Optional[float]] = mapped_column(Float)
    final_joint: Mapped[Optional[dict[str, Any]]]
    detail: Mapped[dict[str, Any]]
    feedback_file_id: Mapped[Optional[int]] = mapped_column(ForeignKey("files.id"), nullable=True)

    commands: Mapped[list["Command"]] = relationship(order_by="Command.seq", cascade="all, delete-orphan")
    state_changes: Mapped[list["StateChange"]] = relationship(order_by="StateChange.seq", cascade="all, delete-orphan")


class Command(Base):
    """A command sent to the controller: its name and arguments, wall and controller time."""

    __tablename__ = "commands"

    id: Mapped[int] = mapped_column(primary_key=True)
    execution_id: Mapped[int] = _fk("executions.id")
    seq: Mapped[int]
    wall_time: Mapped[Optional[dt.datetime]]
    controller_time: Mapped[Optional[float]] = mapped_column(Float)
    name: Mapped[str] = mapped_column(String(100))
    arguments: Mapped[dict[str, Any]]


class StateChange(Base):
    """A change of the controller's state (e.g. RUNNING -> STOPPED), with why."""

    __tablename__ = "state_changes"

    id: Mapped[int] = mapped_column(primary_key=True)
    execution_id: Mapped[int] = _fk("executions.id")
    seq: Mapped[int]
    wall_time: Mapped[Optional[dt.datetime]]
    controller_time: Mapped[Optional[float]] = mapped_column(Float)
    from_state: Mapped[Optional[str]] = mapped_column(String(40))
    to_state: Mapped[str] = mapped_column(String(40))
    reason: Mapped[Optional[str]] = mapped_column(Text)


class Problem(Base):
    """Something that stopped or held a step (a malformed tracker file, a limit broken,
    a timeout...): recorded with the message shown to the operator."""

    __tablename__ = "problems"

    id: Mapped[int] = mapped_column(primary_key=True)
    session_id: Mapped[int] = _fk("sessions.id")
    iteration_id: Mapped[Optional[int]] = _fk("iterations.id", nullable=True)
    at: Mapped[dt.datetime]
    kind: Mapped[str] = mapped_column(String(40))
    message: Mapped[str] = mapped_column(Text)
    detail: Mapped[dict[str, Any]]


class User(Base):
    """A station user: name unique ignoring case, role, argon2 password hash."""

    __tablename__ = "users"
    __table_args__ = (CheckConstraint("role IN ('viewer', 'operator', 'engineer', 'admin')", name="role"),)

    id: Mapped[int] = mapped_column(primary_key=True)
    name: Mapped[str] = mapped_column(String(200))
    role: Mapped[str] = mapped_column(String(20))
    password_hash: Mapped[str] = mapped_column(Text)
    created_at: Mapped[dt.datetime]


Index("ix_users_name_lower", func.lower(User.name), unique=True)


class Event(Base):
    """The audit trail: approvals, starts, stops, user changes (actor, kind, detail)."""

    __tablename__ = "events"

    id: Mapped[int] = mapped_column(primary_key=True)
    at: Mapped[dt.datetime] = mapped_column(index=True)
    actor: Mapped[str] = mapped_column(String(200))
    kind: Mapped[str] = mapped_column(String(40), index=True)
    session_id: Mapped[Optional[int]] = mapped_column(ForeignKey("sessions.id", ondelete="SET NULL"), index=True, nullable=True)
    detail: Mapped[dict[str, Any]]


class RecordLink(Base):
    """One link of the records' hash chain (:mod:`wingalign.session.chain`; migration
    0005): chain (a session's id, 0 for rows of no session), seq 1, 2, ... within it, the
    row (table_name, row_id) as written ("write") or deleted ("delete"), its canonical
    hash, the previous link's hash and this link's."""

    __tablename__ = "record_links"
    __table_args__ = (Index("ix_record_links_chain_seq", "chain", "seq", unique=True),
                      Index("ix_record_links_row", "table_name", "row_id"))

    id: Mapped[int] = mapped_column(primary_key=True)
    chain: Mapped[int]
    seq: Mapped[int]
    table_name: Mapped[str] = mapped_column(String(40))
    row_id: Mapped[int]
    op: Mapped[str] = mapped_column(String(10))
    row_hash: Mapped[str] = mapped_column(String(64))
    prev_hash: Mapped[str] = mapped_column(String(64))
    link_hash: Mapped[str] = mapped_column(String(64))
