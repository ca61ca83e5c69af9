"""The session's tracker and controller, from their descriptions.

``--db`` is :func:`parse_db`: a SQLite file (a plain path, or ``sqlite:///relative`` /
``sqlite:////absolute``) or a PostgreSQL server (``postgresql://USER[:PASSWORD]@HOST:PORT/DB``,
driven by psycopg 3), as a :class:`DbTarget`.

``--controller sim`` is a :class:`wingalign.virtual.VirtualCell` driven through a
:class:`wingalign.execute.SimLink` in this process, measured by its virtual tracker
(``--tracker sim``); ``opc.tcp://...`` is a controller reached by
:class:`wingalign.execute.OpcUaLink`. ``--tracker DIR`` is a
:class:`~wingalign.session.tracker.FolderSource`.

A virtual cell lives in the process: a resumed ``sim`` session rebuilds it from the
recorded simulation settings (same seed: the same true geometry) with the wing where the
records last saw the encoders (forward kinematics of the true cell), since the
process that held the simulated wing is gone. A real cell's wing is wherever it is, which
is why a resumed session measures first.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError

__all__ = ["DbTarget", "parse_db", "SimSettings", "make_virtual_cell", "make_link", "make_source"]


_DB_HELP = ("give a SQLite file (a path, or sqlite:///PATH) or a PostgreSQL server "
            "(postgresql://USER[:PASSWORD]@HOST:PORT/DATABASE)")
_PG_SCHEMES = ("postgresql", "postgres", "postgresql+psycopg")


@dataclass(frozen=True)
class DbTarget:
    """Where the records are. url: the SQLAlchemy URL the engine opens (PostgreSQL always
    through psycopg 3); backend: "sqlite" or "postgresql"; path: the SQLite file (None for
    PostgreSQL); shown: the URL as printed and recorded (the password masked)."""

    url: str
    backend: str
    path: Path | None
    shown: str

    def __str__(self) -> str:
        return self.shown


def parse_db(text) -> DbTarget:
    """The :class:`DbTarget` of a ``--db`` value (a path, a ``Path``, or a URL).

    A plain path and ``sqlite:///PATH`` (relative; ``sqlite:////PATH`` absolute) are a SQLite
    file; ``postgresql://``, ``postgres://`` and ``postgresql+psycopg://`` a PostgreSQL
    database (which must be named). Raises InputError (naming the value) for anything else:
    an in-memory SQLite database (nothing recorded would survive), another driver or scheme,
    a URL that does not parse.
    """
    from sqlalchemy.engine import make_url
    from sqlalchemy.exc import ArgumentError

    raw = str(text).strip()
    if not raw:
        raise InputError(f"--db {text!r}: empty; {_DB_HELP}")
    if "://" not in raw:
        p = Path(raw)
        return DbTarget(url=str(make_url("sqlite://").set(database=str(p))), backend="sqlite", path=p, shown=str(p))
    try:
        url = make_url(raw)
    except (ArgumentError, ValueError) as exc:
        raise InputError(f"--db {raw!r}: not a database URL ({exc}); {_DB_HELP}") from None
    scheme = url.drivername
    if scheme == "sqlite":
        if url.database in (None, "", ":memory:") or url.host or url.username:
            raise InputError(f"--db {raw!r}: a SQLite records database is a file: sqlite:///relative/path.db or "
                             "sqlite:////absolute/path.db (not in memory, no host)")
        p = Path(url.database)
        return DbTarget(url=str(make_url("sqlite://").set(database=str(p))), backend="sqlite", path=p, shown=str(p))
    if scheme in _PG_SCHEMES:
        if not url.database:
            raise InputError(f"--db {url.render_as_string(hide_password=True)!r}: name the database "
                             "(postgresql://USER@HOST:PORT/DATABASE)")
        url = url.set(drivername="postgresql+psycopg")
        return DbTarget(url=url.render_as_string(hide_password=False), backend="postgresql", path=None,
                        shown=url.set(drivername="postgresql").render_as_string(hide_password=True))
    raise InputError(f"--db {url.render_as_string(hide_password=True)!r}: the scheme {scheme!r} is not supported; {_DB_HELP}")


@dataclass(frozen=True)
class SimSettings:
    """seed; errors: (position m, angle rad) calibration sigmas; noise: (constant m, per
    metre) of the tracker's MPE (0, 0: noiseless); start_posture: (6,) or None (the
    cell's move start); faults: servo fault specs applied to every move; speed: simulated
    seconds per wall second (inf: as fast as possible); dropout: tracker point loss;
    mating_error, mating_drift: (6,) or None, the mating part's error and its drift per
    measurement (translation m, rotation vector rad; :mod:`wingalign.virtual.mating`);
    part_temperature: the virtual wing's temperature, K (None: 20 degC)."""

    seed: int = 0
    errors: tuple = (2e-4, math.radians(0.002))
    noise: tuple = (15e-6, 6e-6)
    start_posture: tuple | None = None
    faults: tuple = ()
    speed: float = math.inf
    dropout: float = 0.0
    mating_error: tuple | None = None
    mating_drift: tuple | None = None
    part_temperature: float | None = None

    def to_dict(self) -> dict:
        return {"seed": self.seed, "errors": list(self.errors), "noise": list(self.noise),
                "start_posture": None if self.start_posture is None else list(self.start_posture), "faults": list(self.faults),
                "speed": None if math.isinf(self.speed) else self.speed, "dropout": self.dropout, "part_temperature": self.part_temperature,
                **{k: list(getattr(self, k)) for k in ("mating_error", "mating_drift") if getattr(self, k) is not None}}

    @classmethod
    def from_dict(cls, d: dict) -> "SimSettings":
        sp = d.get("speed")
        return cls(seed=int(d.get("seed", 0)), errors=tuple(d.get("errors", cls.errors)), noise=tuple(d.get("noise", cls.noise)),
                   start_posture=None if d.get("start_posture") is None else tuple(d["start_posture"]),
                   faults=tuple(d.get("faults", ())), speed=math.inf if sp is None else float(sp), dropout=float(d.get("dropout", 0.0)),
                   part_temperature=None if d.get("part_temperature") is None else float(d["part_temperature"]),
                   **{k: tuple(d[k]) for k in ("mating_error", "mating_drift") if d.get(k) is not None})


def make_virtual_cell(cell, sim: SimSettings, *, last_joint: dict | None = None):
    """The virtual cell of ``sim``; with ``last_joint`` ({"P1.x": m}) the wing starts where
    those encoder positions put it on the true cell (a resumed session)."""
    from wingalign.core.kinematics import forward_kinematics
    from wingalign.virtual import CalibrationErrors, TrackerSpec, VirtualCell, true_cell
    from wingalign.virtual.cell import wing_scale
    from wingalign.virtual.geometry import warm_wing

    errors = CalibrationErrors(*sim.errors)
    start = None if sim.start_posture is None else np.asarray(sim.start_posture, dtype=float)
    if last_joint:
        tc = warm_wing(true_cell(cell, errors, np.random.default_rng(int(sim.seed))), wing_scale(cell, sim.part_temperature))  # VirtualCell's geometry
        j = np.array([[last_joint[f"{n}.{a}"] for a in "xyz"] for n in cell.names], dtype=float)
        ref = cell.move.start[3:] if start is None else start[3:]
        start = forward_kinematics(tc, j, reference=ref).U
    spec = TrackerSpec(mpe_constant=float(sim.noise[0]), mpe_per_metre=float(sim.noise[1]), dropout=float(sim.dropout))
    return VirtualCell(cell, seed=int(sim.seed), errors=errors, start_posture=start, faults=tuple(sim.faults), tracker=spec,
                       part_temperature=sim.part_temperature)


def make_link(controller: str, cell, sim: SimSettings | None = None, *, virtual_cell=None, user=None, password=None, security=None):
    """(link, virtual cell or None) for ``controller`` ("sim" or an opc.tcp:// endpoint;
    user, password, security: of :class:`wingalign.execute.OpcUaLink`, which raises
    LinkLost when the controller cannot be reached)."""
    if controller == "sim":
        from wingalign.execute.link import SimLink

        vc = virtual_cell if virtual_cell is not None else make_virtual_cell(cell, sim or SimSettings())
        return SimLink(vc, speed=(sim or SimSettings()).speed), vc
    if controller.startswith("opc.tcp://"):
        from wingalign.execute.opcua_link import OpcUaLink

        return OpcUaLink(controller, user=user, password=password, security=security, cell=cell), None
    raise InputError(f"--controller {controller!r}: give 'sim' (the virtual cell) or an endpoint opc.tcp://host:port")


def make_source(tracker: str, virtual_cell, *, unit: str = "mm", timeout: float = 600.0):
    """The measurement source of ``tracker`` ("sim" or a folder)."""
    from wingalign.session.tracker import FolderSource, VirtualSource

    if tracker == "sim":
        if virtual_cell is None:
            raise InputError("--tracker sim measures the virtual cell: it needs --controller sim (give the folder a real tracker writes into)")
        return VirtualSource(virtual_cell)
    return FolderSource(tracker, unit=unit, timeout=timeout)
