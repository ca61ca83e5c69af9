"""Where the session's measurements come from.

- :class:`VirtualSource`: the virtual tracker of a :class:`wingalign.virtual.VirtualCell`
  (the point file it would export is kept as the raw file);
- :class:`FolderSource`: a folder into which a real tracker's software drops point
  files. The session asks for a measurement and waits (up to ``timeout`` s) for a *new*
  file: files already in the folder when it starts waiting are not new; a file that
  appears but was written before the request ("an old file"), a file that does not
  parse, or one that holds other points than the nominal ones, is refused with a message
  naming the file and why (the session records it and keeps waiting); past the timeout
  :class:`MeasurementTimeout` says what it waited for.

A point file may carry the conditions of the measurement in comment lines, ``# key:
value`` or ``// key: value`` (case-insensitive keys): ``instrument``, ``station`` (x, y, z
of the tracker in {F}, in the file's unit), ``temperature`` (the air's, deg C, or with a
unit such as "293.1 K"), ``pressure`` (Pa, or with a unit such as "1013 hPa"). They are
recorded with the measurement. ``part temperature`` (the wing's, with its unit: "25 degC")
is the point file's own (metrology.pointfile) and compensates the fit (metrology.thermal).
"""
from __future__ import annotations

import re
import time
from dataclasses import dataclass
from pathlib import Path

from wingalign.metrology.pointfile import PointFileError, PointSet, length_unit, pair_points, read_points, write_points
from wingalign.model.errors import InputError

__all__ = ["Reading", "VirtualSource", "FolderSource", "MeasurementTimeout", "RefusedFile", "conditions"]


@dataclass(frozen=True)
class Reading:
    """One measurement of the wing points.

    points: the measured :class:`PointSet` ({F}, m). source: the file (or "virtual
    tracker"). raw: the raw file's bytes (kept next to the database) and raw_name its
    name. instrument, station ((3,) m), temperature (deg C), pressure (Pa): None when
    not given.
    """

    points: PointSet
    source: str
    raw: bytes | None
    raw_name: str | None
    instrument: str | None = None
    station: tuple | None = None
    temperature: float | None = None
    pressure: float | None = None


class MeasurementTimeout(InputError):
    """No usable measurement arrived in time."""


class RefusedFile(Exception):
    """A tracker file that cannot be used; ``kind`` (malformed, other_points, old) and the message."""

    def __init__(self, kind: str, message: str):
        super().__init__(message)
        self.kind = kind


def conditions(path, unit: str) -> dict:
    """The ``# key: value`` (or ``// key: value``) lines of a tracker's point file ->
    instrument, station (m, three coordinates in the file's length unit ``unit``),
    temperature (the air's, deg C; a bare number is deg C, as trackers write it) and
    pressure (Pa; a bare number is Pa), read from the one point-file reader's metadata
    (:func:`wingalign.metrology.pointfile.read_layout`: the same comment marks, decimal
    commas and delimiters as the points). Unknown keys are ignored; a known key whose value
    cannot be read is a :class:`RefusedFile` naming the file, the line and the value (the
    record would otherwise hold nothing where the file said something)."""
    from wingalign.metrology.pointfile import read_layout
    from wingalign.model.units import registry

    table = read_layout(path)
    comma = bool(table.decimal_comma)

    def number(text: str) -> float:
        return float(text.replace(",", ".") if comma else text)

    def read(key, convert):
        if key not in table.meta:
            return None
        val, line = table.meta[key]
        try:
            return convert(val.strip())
        except Exception as exc:  # noqa: BLE001 - float, the unit registry (pint raises its own kinds)
            raise RefusedFile("malformed", f"{path}: line {line}: {key}: {val!r} cannot be read ({exc}); "
                                           "file not used") from None

    def station(val):
        parts = [v for v in re.split(r"[;\s]+" if comma else r"[,;\s]+", val) if v]
        if len(parts) != 3:
            raise ValueError(f"{len(parts)} coordinates, not 3 (x, y, z in {unit})")
        return tuple(number(v) * length_unit(unit) for v in parts)

    def temperature(val):
        num, _, u = val.partition(" ")
        t = number(num)
        return t if not u.strip() else float(registry().Quantity(t, u.strip()).to("degC").magnitude)

    def pressure(val):
        num, _, u = val.partition(" ")
        p = number(num)
        return p if not u.strip() else float(registry().Quantity(p, u.strip()).to("Pa").magnitude)

    out = {"instrument": read("instrument", str), "station": read("station", station),
           "temperature": read("temperature", temperature), "pressure": read("pressure", pressure)}
    return {k: v for k, v in out.items() if v is not None}


class VirtualSource:
    """The virtual tracker of a virtual cell (:class:`wingalign.virtual.VirtualCell`). The
    measurement is written as the point file a tracker would export (mm, 17 digits) and
    read back: the recorded points are exactly the raw file's."""

    def __init__(self, virtual_cell, instrument: str = "virtual laser tracker (ASME B89.4.19 MPE as 2 sigma)"):
        self.vc = virtual_cell
        self.instrument = instrument

    def describe(self) -> str:
        return "sim"

    def measure(self, nominal: PointSet, *, allow_missing: bool = False, on_refused=None) -> Reading:
        return self.read_back(self.points(nominal), nominal, allow_missing=allow_missing)

    def points(self, nominal: PointSet) -> PointSet:
        """The virtual tracker's measurement of the points ``nominal`` names (m)."""
        ps = self.vc.measure(nominal)
        if ps.sigma is not None and not (ps.sigma > 0).all():  # a noiseless tracker: no sigmas to write
            ps = PointSet(names=ps.names, xyz=ps.xyz, sigma=None, lines=ps.lines, source=ps.source, unit=ps.unit,
                          part_temperature=ps.part_temperature)
        return ps

    def read_back(self, ps: PointSet, nominal: PointSet, *, allow_missing: bool = False) -> Reading:
        """The :class:`Reading` of the measured points ``ps``: written as the tracker's file
        (mm, 17 digits), read back and paired with ``nominal``."""
        import tempfile
        from dataclasses import replace

        comment = f"instrument: {self.instrument}"
        if ps.part_temperature is not None:  # as a tracker's software writes its probe's reading
            spec = self.vc.tracker.spec
            comment += (f"\npart temperature: {ps.part_temperature - 273.15:.3f} degC"
                        f"\npart thermometer: 1-sigma {spec.thermometer_sigma:g} K")
        with tempfile.TemporaryDirectory() as tmp:
            path = write_points(Path(tmp) / "virtual-tracker.csv", ps, "mm", comment=comment)
            raw = path.read_bytes()
            back = read_points(path, "mm")
        back = replace(back, source="virtual tracker")
        pair_points(nominal, back, allow_missing=allow_missing)
        station = getattr(getattr(self.vc.tracker, "spec", None), "station", None)
        return Reading(points=back, source="virtual tracker", raw=raw, raw_name="virtual-tracker.csv", instrument=self.instrument,
                       station=None if station is None else tuple(float(v) for v in station))


class FolderSource:
    """A folder watched for new point files (see the module text).

    folder: Path. unit: the files' length unit. timeout: s to wait for a usable file.
    poll: s between looks. settle: s a file's size and time must stay unchanged before it
    is read (the tracker software may still be writing it). slack: s of clock difference
    tolerated before a file counts as written before the request.
    """

    def __init__(self, folder, *, unit: str = "mm", timeout: float = 600.0, poll: float = 0.2, settle: float = 0.3,
                 slack: float = 2.0):
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise InputError(f"--tracker {folder}: not a folder (give 'sim' or the folder the tracker writes its files into)")
        self.unit, self.timeout, self.poll, self.settle, self.slack = unit, float(timeout), float(poll), float(settle), float(slack)
        self.seen: set = set()
        self._armed = None

    def describe(self) -> str:
        return str(self.folder)

    def arm(self) -> None:
        """The next measurement is asked from now: the loop calls this before it records the
        iteration that asks for it, so a file that appears from then on is new (one that
        came between the record and :meth:`measure`'s first look is not taken for an old one)."""
        self._armed = (time.time(), self._listing())

    def waiting_for(self, nominal: PointSet) -> str:
        """What :meth:`measure` waits for, in words (the session prints it)."""
        return (f"a new point file in {self.folder} with the points {', '.join(nominal.names)} "
                f"(up to {self.timeout:g} s; files there before are not new)")

    def _listing(self) -> dict:
        out = {}
        for p in self.folder.iterdir():
            if p.name.startswith(".") or p.name.endswith(("~", ".tmp", ".part")) or not p.is_file():
                continue
            try:
                st = p.stat()
            except FileNotFoundError:
                continue
            out[p.name] = (st.st_size, st.st_mtime)
        return out

    def measure(self, nominal: PointSet, *, allow_missing: bool = False, on_refused=None) -> Reading:
        """Wait for the next usable file. on_refused(kind, message, path) is called for each
        refused file (then the wait goes on). Raises :class:`MeasurementTimeout`."""
        armed, self._armed = self._armed, None
        asked, before = armed if armed is not None else (time.time(), self._listing())
        self.seen |= {(n, st) for n, st in before.items()}
        deadline = time.monotonic() + self.timeout
        pending: dict = {}
        while True:
            now = self._listing()
            for name, st in now.items():
                if (name, st) in self.seen:
                    continue
                if pending.get(name, (None, 0.0))[0] != st:
                    pending[name] = (st, time.monotonic())
                    continue
                if time.monotonic() - pending[name][1] < self.settle:
                    continue
                self.seen.add((name, st))
                pending.pop(name, None)
                try:
                    return self._read(self.folder / name, st, asked, nominal, allow_missing)
                except RefusedFile as exc:
                    if on_refused is not None:
                        on_refused(exc.kind, str(exc), str(self.folder / name))
            if time.monotonic() >= deadline:
                names = ", ".join(nominal.names)
                raise MeasurementTimeout(
                    f"--tracker {self.folder}: no new point file with the points {names} arrived within "
                    f"{self.timeout:g} s (waiting since {time.strftime('%H:%M:%S', time.localtime(asked))}; "
                    f"files there before are not new)")
            time.sleep(self.poll)

    def _read(self, path: Path, st, asked: float, nominal: PointSet, allow_missing: bool) -> Reading:
        if st[1] < asked - self.slack:
            raise RefusedFile("old", f"{path}: written at {time.strftime('%Y-%m-%d %H:%M:%S', time.localtime(st[1]))}, "
                                     f"before the measurement was asked for ({time.strftime('%H:%M:%S', time.localtime(asked))}): "
                                     "an old measurement, not used")
        try:
            raw = path.read_bytes()
            ps = read_points(path, default=self.unit)
        except PointFileError as exc:
            raise RefusedFile("malformed", f"{exc}; file not used") from None
        except OSError as exc:
            raise RefusedFile("malformed", f"{path}: cannot read ({exc}); file not used") from None
        try:
            pair_points(nominal, ps, allow_missing=allow_missing)
        except PointFileError as exc:
            raise RefusedFile("other_points", f"{exc}; file not used") from None
        cond = conditions(path, self.unit)
        return Reading(points=ps, source=str(path), raw=raw, raw_name=path.name, **cond)
