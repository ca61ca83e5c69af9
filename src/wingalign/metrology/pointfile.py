"""Point files (laser-tracker exports): reading, checking and pairing by name.

One reader for every point file the tools take (measure, plan, align, calibrate, the
station's uploads, the tracker folder). The canonical format is CSV text (UTF-8)::

    # comments and blank lines are ignored
    name,x,y,z,sigma
    ERS1,512.301,1102.118,1201.560,0.025

and the layouts metrologists bring read the same way (the text is split by
:mod:`wingalign.metrology.pointtable`: csv's sniffer, no parser per format):

* a header in any column order, case-insensitive, with units in it (``x [mm]``, ``X (in)``);
  the name column is ``name`` (or ``point``, ``target``, ``label``, ``id``); ``sigma`` (or
  ``uncertainty``, taken as 1-sigma) or ``sx,sy,sz`` (``ux,uy,uz``) give the point's
  sigma; any other column (tolerance, time stamp, deviation, ...) is ignored and named in
  the file's description;
* semicolons with decimal commas (``ERS1;512,301;1102,118;1201,560``), tabs, runs of spaces;
* no header: ``name x y z`` or SpatialAnalyzer's ``Collection Group Target x y z`` (extra
  columns after z ignored); a name ``Collection::Group::Target`` is SA's and the point's
  name is its target; ``//`` comments (SA) as well as ``#``;
* PolyWorks text export (``#`` comments, tab-separated, header ``Name X Y Z ...``).

Units: per file. A ``# Units: mm`` / ``// Units: Millimeters`` comment or the header's
units state the file's unit; else the option (``--nominal-unit``, ``--measured-unit``),
else ``--unit`` (default mm). A file that states a unit another than its option's is
refused. A ``# part temperature: 25 degC`` comment gives the part temperature
(:attr:`PointSet.part_temperature`, K). Values are converted to metres
(wingalign.model.units). :attr:`PointSet.description` says how the file was read
("SA ASCII export (tab-separated, no header), mm ('units:' line 2), 8 points").

Points are paired by name, never by order (:func:`pair_points`). Every problem raises
:class:`PointFileError` (an InputError: the command line exits 2) naming the file, the
line or point, and the value.
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError
from wingalign.metrology.fit import MAX_CONDITION, collinearity_message, condition_number, sigma_to_cov
from wingalign.model.textfile import plain_number, read_user_bytes
from wingalign.model.units import UnitError, to_si

__all__ = ["PointFileError", "PointSet", "PointPairs", "JointRows", "read_points", "read_layout", "layout_words", "file_unit", "split_name", "coordinate", "column_scale", "write_points", "pair_points", "read_joint_rows", "length_unit", "FORMAT_HELP"]

FORMAT_HELP = ("expected a header line name,x,y,z (any order, units as x [mm]) with optional sigma or sx,sy,sz, "
               "or rows name x y z / Collection Group Target x y z without a header")
#: coordinates beyond 1000 km are no laser-tracker reading (and overflow the fit's squares)
MAX_COORDINATE = 1e6
#: a rigid move keeps the points' spread: measured / nominal spread outside this range is
#: a unit mistake (or the wrong file)
SCALE_RANGE = (0.5, 2.0)


class PointFileError(InputError):
    """A point file that cannot be used; the message names file, line/point and value."""


@dataclass(frozen=True)
class PointSet:
    """Points of one file, SI.

    names: K names, file order. xyz: (K, 3) m, the file's frame.
    sigma: (K, 3) 1-sigma per axis, m, or None when the file has no sigma column.
    lines: K line numbers (1-based). source: file path. unit: the unit the file was read in.
    description: how the file was read, in words. ignored: the columns not used.
    part_temperature: K, from the file's comment, or None. unit_source: where the unit
    came from (a comment line, the header, the option, the default). option: the unit's
    command-line option, for advice.
    """

    names: tuple
    xyz: np.ndarray
    sigma: np.ndarray | None
    lines: tuple
    source: str
    unit: str
    description: str = ""
    ignored: tuple = ()
    part_temperature: float | None = None
    unit_source: str = ""
    option: str = "--unit"

    def __len__(self) -> int:
        return len(self.names)


@dataclass(frozen=True)
class PointPairs:
    """Nominal and measured points paired by name (nominal file order).

    names: K common names. nominal: (K, 3) m (source frame). measured: (K, 3) m.
    cov: (K, 3, 3) covariance of the measured points (target-frame axes), m^2, or None.
    nominal_cov: (K, 3, 3) covariance of the nominal points (source frame), or None.
    nominal_only, measured_only: names found in one file only. condition: of the nominal points.
    read: ((source, description) of the nominal file, of the measured file): how each was read.
    part_temperature: K, the measured file's (its comment), or None.
    """

    names: tuple
    nominal: np.ndarray
    measured: np.ndarray
    cov: np.ndarray | None
    nominal_cov: np.ndarray | None
    nominal_only: tuple
    measured_only: tuple
    condition: float
    read: tuple = ()
    part_temperature: float | None = None


def length_unit(unit: str) -> float:
    """Metres per ``unit`` (e.g. "mm" -> 0.001); PointFileError if it is not a length."""
    try:
        scale = to_si(f"1 {unit}", "length")
    except UnitError as exc:
        raise PointFileError(f"--unit {unit!r}: not a unit of length ({exc})") from None
    if not scale > 0:
        raise PointFileError(f"--unit {unit!r}: not a unit of length")
    return scale


def _err(path, msg) -> PointFileError:
    return PointFileError(f"{path}: {msg}")


def _number(path, where: str, label: str, text: str, scale: float) -> float:
    """``float(text) * scale``; PointFileError "<path>: <where>: <label> = 'text' is not a number"
    (or "is not finite")."""
    x = plain_number(text)
    if x is None:
        if text.strip().lower() in ("nan", "inf", "+inf", "-inf", "infinity", "-infinity"):
            raise _err(path, f"{where}: {label} = {text!r} is not finite")
        raise _err(path, f"{where}: {label} = {text!r} is not a number (ASCII digits, e.g. 617.07 or 6.1707e2)")
    if not math.isfinite(x) or not math.isfinite(x * scale) or abs(x * scale) > MAX_COORDINATE:
        raise _err(path, f"{where}: {label} = {text!r} is not a plausible coordinate (|value| above {MAX_COORDINATE:g} m)")
    return x * scale


def coordinate(path, where: str, label: str, text: str, scale: float) -> float:
    """A coordinate field -> m (``text`` in the unit of ``scale`` m per unit): a plain
    number, finite and within :data:`MAX_COORDINATE`, else PointFileError naming
    ``path``, ``where`` (line, point) and ``label = 'text'``."""
    return _number(path, where, label, text, scale)


def column_scale(path, table, index: int, unit: str) -> float:
    """Metres per ``unit``, the unit of the header's column ``index`` (its own or the
    file's); PointFileError naming the line and the column when it is not a length."""
    try:
        return length_unit(unit)
    except PointFileError:
        if table.header is None or table.header_line is None:
            raise
        raise _err(path, f"line {table.header_line}: column {table.header[index]!r}: {unit!r} is not a unit of length") from None


def split_name(name: str) -> tuple[str | None, str]:
    """SpatialAnalyzer's ``Collection::Group::Target`` -> ("Collection::Group", "Target");
    any other name -> (None, name)."""
    parts = name.split("::")
    if len(parts) == 3 and all(x.strip() for x in parts):
        return "::".join(x.strip() for x in parts[:2]), parts[2].strip()
    return None, name


def _text(path: Path) -> str:
    raw = read_user_bytes(path, "point file", error=PointFileError)
    nul = raw.find(b"\x00")
    if nul >= 0:
        raise _err(path, f"not a CSV text file (binary data at byte {nul}); {FORMAT_HELP}")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise _err(path, f"not a CSV text file (not UTF-8 text at byte {exc.start}); {FORMAT_HELP}") from None


def _fields(path: Path, lineno: int, line: str, error=PointFileError, **fmt) -> list[str]:
    """The CSV fields of one line (``fmt``: csv format parameters, e.g. ``delimiter=";"``);
    a line the csv module cannot split (a carriage return inside it, an unclosed quote) is
    refused naming the file and the line, as ``error`` (the measurements files of
    study.calfile read their lines with this too)."""
    try:
        return next(csv.reader([line], **fmt))
    except csv.Error as exc:
        why = "a carriage return inside the line" if "\r" in line.rstrip("\r\n") else str(exc)
        raise error(f"{path}: line {lineno}: not a CSV line ({why}: {line.strip()[:80]!r})") from None
    except StopIteration:
        return []


#: header names (lower-case, single spaces: pointtable.split_header) of each column's role;
#: the first name of _NAME_COLS present is the name, other columns are ignored (and named)
_NAME_COLS = ("name", "point", "point name", "point id", "target", "label", "id")
_SIGMA_COLS = ("sigma", "uncertainty", "unc", "u", "std", "std dev", "1 sigma")
_AXIS_COLS = {f"{pre}{a}": f"s{a}" for a in "xyz" for pre in ("s", "u", "sigma ", "unc ", "uncertainty ", "std ")}
_UNIT_KEYS = ("units", "unit", "length unit", "length units", "linear units")
_TEMPERATURE_KEYS = ("part temperature", "part temp", "wing temperature")


def _roles(p: Path, table) -> tuple[dict, list]:
    """Header column index -> (role, unit or None); and the ignored columns' names."""
    from wingalign.metrology.pointtable import split_header

    heads = [split_header(f) for f in table.header]
    names = [h[0] for h in heads]
    roles, ignored, seen = {}, [], {}
    name_col = next((names.index(n) for n in _NAME_COLS if n in names), None)
    if name_col is None:
        raise _err(p, f"line {table.header_line}: the header names no point-name column ({', '.join(table.header)}); {FORMAT_HELP}")
    for i, (n, u) in enumerate(heads):
        role = ("name" if i == name_col else n if n in ("x", "y", "z", "collection", "group") else
                "sigma" if n in _SIGMA_COLS else _AXIS_COLS.get(n))
        if role is None:
            ignored.append(table.header[i] or f"column {i + 1}")
            continue
        if role in seen:
            raise _err(p, f"line {table.header_line}: column {n!r} appears twice (columns {seen[role] + 1} and {i + 1})")
        seen[role] = i
        roles[i] = (role, u)
    per_axis = [r for r in ("sx", "sy", "sz") if r in seen]
    if "sigma" in seen and per_axis:
        raise _err(p, f"line {table.header_line}: give either sigma (or uncertainty) or sx,sy,sz, not both")
    if per_axis and len(per_axis) != 3:
        raise _err(p, f"line {table.header_line}: per-axis sigmas need all of sx, sy, sz (found {', '.join(per_axis)})")
    return roles, ignored


def _plain_layout(p: Path, table) -> tuple[dict, list]:
    """The roles of a file without a header, from its first row: ``name x y z`` or SA's
    ``collection group target x y z`` (a first column of numbers is the point number);
    columns after z are ignored (no header names them)."""
    from wingalign.metrology.pointtable import is_number_text

    lineno, first = table.rows[0]
    lead = next((i for i, f in enumerate(first) if is_number_text(f)), len(first))
    if lead == 0 and len(first) >= 4:
        lead = 1  # numbered points: "12 512.3 1102.1 1201.5"
    if lead not in (1, 3) or len(first) < lead + 3:
        raise _err(p, f"line {lineno}: not a point header nor a point row ({first!r} read as {len(first)} fields, "
                      f"{table.layout}); {FORMAT_HELP}")
    names = ["name"] if lead == 1 else ["collection", "group", "name"]
    roles = {i: (r, None) for i, r in enumerate(names + ["x", "y", "z"])}
    extra = len(first) - lead - 3
    return roles, [f"column {lead + 4 + j}" for j in range(extra)]


def _unit_word(text: str) -> str:
    """A unit as exports write it ("Millimeters", "MM", "inch") -> a unit text length_unit takes."""
    t = text.strip().lower()
    return {"millimeters": "mm", "millimetres": "mm", "millimeter": "mm", "millimetre": "mm", "meters": "m", "metres": "m",
            "meter": "m", "metre": "m", "inches": "inch", "microns": "um", "micrometers": "um"}.get(t, t)


def file_unit(p: Path, table, roles: dict, unit, default: str, option: str) -> tuple[str, str]:
    """The file's length unit and where it comes from: a ``Units:`` comment or the header's
    x, y, z units, else ``unit`` (the option), else ``default``. A unit stated by the file
    and an option that says otherwise is an error naming both."""
    stated = None
    for key in _UNIT_KEYS:
        if key in table.meta:
            val, line = table.meta[key]
            word = _unit_word(val.split()[0] if val.split() else val)
            try:
                length_unit(word)
            except PointFileError:
                raise _err(p, f"line {line}: {key}: {val!r} is not a unit of length (e.g. '// Units: mm')") from None
            stated = (word, f"'{key}:' comment, line {line}")
            break
    for i, (r, u) in roles.items():  # every column's own unit is a length, named if not
        if u and r not in ("name", "config", "point", "collection", "group"):
            column_scale(p, table, i, u)
    head = {u for r, u in roles.values() if r in ("x", "y", "z") and u}
    if len(head) > 1:
        raise _err(p, f"line {table.header_line}: the x, y, z columns have different units ({', '.join(sorted(head))})")
    if head:
        hu = head.pop()
        if stated is not None and length_unit(hu) != length_unit(stated[0]):
            raise _err(p, f"line {table.header_line}: the header says {hu}, the {stated[1]} says {stated[0]}")
        stated = (hu, f"header line {table.header_line}")
    if stated is not None:
        if unit is not None and length_unit(unit) != length_unit(stated[0]):
            raise _err(p, f"{option} {unit} but the file says {stated[0]} ({stated[1]}): drop {option} or fix the file")
        return stated
    if unit is not None:
        return unit, option
    return default, "the default" if option == "--unit" else f"the default; {option} sets it"


def part_temperature(p, table) -> float | None:
    """The part temperature (K) of a ``# part temperature: 25 degC`` comment, or None.
    A value without a unit, or not a temperature, is an error naming the line."""
    from wingalign.model.units import to_si

    for key in _TEMPERATURE_KEYS:
        if key in table.meta:
            val, line = table.meta[key]
            try:
                return to_si(val, "temperature")
            except UnitError as exc:
                raise _err(p, f"line {line}: {key}: {val!r}: {exc} (write it with its unit, e.g. '25 degC')") from None
    return None


def _family(table, three_part: bool) -> str:
    if "polyworks" in table.text:
        return "PolyWorks text export"
    if "//" in table.comments or three_part or "spatialanalyzer" in table.text:
        return "SA ASCII export"
    return "CSV" if table.delimiter == "," and table.header is not None else "point file"


def read_layout(path) -> "Table":
    """The split text of a point-like file (a point file, a calibration measurements
    file, a joint file): :func:`wingalign.metrology.pointtable.read_table` on the file's
    UTF-8 text, a line the csv module cannot split refused naming the file and line.
    One reader for every such file: the delimiter, decimal commas, ``#``/``//`` comments,
    a header written as a comment and the ``key: value`` comment lines are found here."""
    from wingalign.metrology.pointtable import read_table

    p = Path(path)
    return read_table(_text(p), lambda lineno, line, **fmt: _fields(p, lineno, line, **fmt))


def layout_words(table, family: str | None = None) -> str:
    """How a file's text was laid out, in words: "SA ASCII export (tab-separated, no header)"."""
    fam = family or _family(table, False)
    how = [table.layout] if (table.delimiter, table.decimal_comma) != (",", False) else []
    how += [] if table.header is not None else ["no header"]
    return fam + (f" ({', '.join(how)})" if how else "")


def read_points(path, unit: str | None = None, *, default: str = "mm", option: str = "--unit") -> PointSet:
    """Read a point file in any of the layouts of the module text. path: str or Path.

    unit: the length unit the caller was told (e.g. ``--measured-unit``; a file that states
    another unit is refused); None: the file's own (a ``Units:`` comment, the header's
    ``x [mm]``), else ``default``. option: the option's name, in messages.
    Returns a :class:`PointSet` in metres whose ``description`` says how the file was read.
    Raises PointFileError (bad file, header, value, NaN, duplicate name, non-positive
    sigma, empty file, unit that is not a length).
    """
    if unit is not None:
        length_unit(unit)
    p = Path(path)
    table = read_layout(p)
    if not table.rows and table.header is None:
        raise _err(p, f"empty point file (no header, no points); {FORMAT_HELP}")
    if not table.rows:
        raise _err(p, f"no points (only the header on line {table.header_line}); {FORMAT_HELP}")
    roles, ignored = _roles(p, table) if table.header is not None else _plain_layout(p, table)
    fu, source = file_unit(p, table, roles, unit, default, option)
    col = {r: i for i, (r, _) in roles.items()}
    scale = {r: column_scale(p, table, i, u or fu) for i, (r, u) in roles.items()}
    sig_cols = ["sigma"] if "sigma" in col else [c for c in ("sx", "sy", "sz") if c in col]
    width = len(table.header) if table.header is not None else None
    need = max(col.values()) + 1
    names, xyz, sig, lines, first, groups = [], [], [], [], {}, set()
    for lineno, fields in table.rows:
        if width is not None and len(fields) > width and table.delimiter == " " and width - 1 not in roles:
            fields = fields[:width - 1] + [" ".join(fields[width - 1:])]  # a time stamp with a space, in the last (ignored) column
        if width is not None and len(fields) != width or len(fields) < need:
            expect = f"the header has {width}" if width is not None else f"expected at least {need} ({table.layout})"
            raise _err(p, f"line {lineno}: {len(fields)} fields, {expect} ({fields!r})"[:300])
        group, name = split_name(fields[col["name"]])
        if group is not None:
            groups.add(group)
        elif "collection" in col:
            groups.add(f"{fields[col['collection']]}::{fields[col['group']]}" if "group" in col else fields[col["collection"]])
        if not name:
            raise _err(p, f"line {lineno}: empty point name")
        if name in first:
            raise _err(p, f"line {lineno}: duplicate point name {name!r} (first on line {first[name]})")
        first[name] = lineno

        def num(c):
            return _number(p, f"line {lineno}, point {name!r}", c, fields[col[c]], scale[c])

        xyz.append([num("x"), num("y"), num("z")])
        if sig_cols:
            s = [num(c) for c in sig_cols]
            for c, v in zip(sig_cols, s):
                if not v > 0:
                    raise _err(p, f"line {lineno}, point {name!r}: {c} = {fields[col[c]]!r} must be positive")
            sig.append(s * 3 if len(s) == 1 else s)
        names.append(name)
        lines.append(lineno)
    temp = part_temperature(p, table)
    desc = [layout_words(table, _family(table, bool(groups))), f"{fu} ({source})", f"{len(names)} points"]
    if ignored:
        desc.append(f"{len(ignored)} column{'s' if len(ignored) > 1 else ''} ignored ({', '.join(ignored)})")
    if sig_cols:
        sname = table.header[col[sig_cols[0]]] if table.header is not None else sig_cols[0]
        desc.append(f"sigma from {sname!r}" + ("" if sname.lower().startswith(("sigma", "s")) else " (read as 1-sigma)"))
    if len(groups) > 1:
        desc.append(f"groups {', '.join(sorted(groups))}")
    if temp is not None:
        desc.append(f"part temperature {temp - 273.15:.4g} degC")
    return PointSet(
        names=tuple(names),
        xyz=np.array(xyz, dtype=float),
        sigma=np.array(sig, dtype=float) if sig_cols else None,
        lines=tuple(lines),
        source=str(p),
        unit=fu,
        description=", ".join(desc),
        ignored=tuple(ignored),
        part_temperature=temp,
        unit_source=source,
        option=option,
    )


def write_points(path, points: PointSet, unit: str = "mm", *, comment: str | None = None) -> Path:
    """Write ``points`` as a point file that :func:`read_points` reads back (same ``unit``).

    Columns ``name,x,y,z`` and, when the set has sigmas, ``sx,sy,sz`` (1-sigma per axis);
    numbers with 17 significant digits (a round trip is exact to the unit conversion).
    comment: optional text written as ``#`` lines first. Names with a comma, a quote or a
    leading ``#`` are quoted (CSV rules); an empty or space-padded name or one with a line
    break is refused (PointFileError).
    Returns the path written.
    """
    scale = length_unit(unit)
    p = Path(path)
    lines = [f"# {line}" for line in (comment or "").splitlines()]
    sig = points.sigma
    lines.append("name,x,y,z" + (",sx,sy,sz" if sig is not None else ""))
    for k, nm in enumerate(points.names):
        nm = str(nm)
        if not nm.strip() or nm != nm.strip() or "\n" in nm or "\r" in nm:
            raise PointFileError(f"{p}: point name {nm!r} cannot be written (empty, padded with spaces or with a line break)")
        if nm.startswith("#") or any(c in nm for c in ',"'):  # a leading # would read as a comment
            nm = '"' + nm.replace('"', '""') + '"'
        vals = list(points.xyz[k]) + (list(sig[k]) if sig is not None else [])
        lines.append(",".join([nm] + [f"{v / scale:.17g}" for v in vals]))
    p.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return p


def pair_points(nominal: PointSet, measured: PointSet, *, allow_missing: bool = False,
                max_condition: float = MAX_CONDITION) -> PointPairs:
    """Pair two point sets by name (nominal order) and check the geometry.

    Names present in one file only are an error listing them, unless ``allow_missing``.
    Fewer than 3 common points, or nearly collinear nominal points (condition number
    above ``max_condition``), are errors. Sigmas: the measured file's give ``cov``; the
    nominal file's (if any) give ``nominal_cov``.
    """
    mset = {n: i for i, n in enumerate(measured.names)}
    nset = set(nominal.names)
    common = [n for n in nominal.names if n in mset]
    nom_only = tuple(n for n in nominal.names if n not in mset)
    meas_only = tuple(n for n in measured.names if n not in nset)
    if (nom_only or meas_only) and not allow_missing:
        parts = []
        if nom_only:
            parts.append(f"in {nominal.source} only: {', '.join(nom_only)}")
        if meas_only:
            parts.append(f"in {measured.source} only: {', '.join(meas_only)}")
        raise PointFileError(
            f"{nominal.source} vs {measured.source}: points present in one file only ({'; '.join(parts)}); points are paired by name: "
            f"fix the names or pass --allow-missing to fit the {len(common)} common points"
        )
    if len(common) < 3:
        raise PointFileError(
            f"{nominal.source} and {measured.source}: only {len(common)} common point names "
            f"({', '.join(common) or 'none'}); a rigid fit needs at least 3"
        )
    ni = [nominal.names.index(n) for n in common]
    mi = [mset[n] for n in common]
    P = nominal.xyz[ni]
    cn = condition_number(P)
    if not cn <= max_condition:
        raise PointFileError(f"{nominal.source}: {collinearity_message(common, cn, max_condition)}")
    check_scale(P, measured.xyz[mi], nominal, measured)
    return PointPairs(
        names=tuple(common),
        nominal=P,
        measured=measured.xyz[mi],
        cov=None if measured.sigma is None else sigma_to_cov(measured.sigma[mi]),
        nominal_cov=None if nominal.sigma is None else sigma_to_cov(nominal.sigma[ni]),
        nominal_only=nom_only,
        measured_only=meas_only,
        condition=cn,
        read=((nominal.source, nominal.description), (measured.source, measured.description)),
        part_temperature=measured.part_temperature,
    )


def check_scale(nominal: np.ndarray, measured: np.ndarray, nom: PointSet, meas: PointSet) -> None:
    """Refuse a pairing whose spreads differ: a rigid move keeps the rms distance of the
    points from their centroid, so a ratio outside :data:`SCALE_RANGE` is a unit mistake.
    The advice names the option (or the file's units line) of each file that can fix it.

    nominal, measured: (K, 3) m, paired points. nom, meas: their point sets."""
    rn = float(np.sqrt(((nominal - nominal.mean(0)) ** 2).sum(1).mean()))
    rm = float(np.sqrt(((measured - measured.mean(0)) ** 2).sum(1).mean()))
    if rn <= 0 or SCALE_RANGE[0] <= rm / rn <= SCALE_RANGE[1]:
        return
    ratio = rm / rn
    k = round(math.log10(ratio))
    advice = []
    if k != 0 and abs(ratio / 10.0**k - 1) < 0.25:
        for ps, f in ((meas, ratio), (nom, 1.0 / ratio)):  # the unit that makes this file's spread match the other's
            u = _unit_for(length_unit(ps.unit) / f)
            if u is None:
                continue
            fix = (f"fix its units line ({ps.unit_source})" if "line" in ps.unit_source else f"pass {ps.option} {u}")
            advice.append(f"if {ps.source} is in {u}, {fix}")
    hint = f" (a factor of about 1e{k:+d})" if k != 0 else ""
    raise PointFileError(
        f"{meas.source} vs {nom.source}: the measured points spread {ratio:.4g} times as far as the nominal ones "
        f"(rms from their centroid {rm * 1e3:.6g} mm vs {rn * 1e3:.6g} mm; measured read in {meas.unit} ({meas.unit_source}), "
        f"nominal in {nom.unit} ({nom.unit_source})){hint}: a rigid move keeps the spread, so the units (or the files) do not match"
        + (": " + "; ".join(advice) if advice else "; convert one file or give its unit"))


def _unit_for(metres: float) -> str | None:
    """The common length unit of ``metres`` per unit (within 1 %), or None."""
    for u, f in (("m", 1.0), ("mm", 1e-3), ("um", 1e-6), ("cm", 1e-2), ("inch", 0.0254), ("km", 1e3)):
        if abs(metres / f - 1) < 0.01:
            return u
    return None


@dataclass(frozen=True)
class JointRows:
    """Joint readings, one row per line of a joint file.

    joint: (T, N, 3) joint coordinates, m (positioner, axis x/y/z). t: (T,) s or None.
    lines: T line numbers (1-based). source: file path.
    """

    joint: np.ndarray
    t: np.ndarray | None
    lines: tuple
    source: str


def _is_number(text: str) -> bool:
    return plain_number(text) is not None


def read_joint_rows(path, names, unit: str = "mm") -> JointRows:
    """Read joint readings: one row of 3N values per line (positioner-major: P1 x, y, z, P2 ...).

    names: the cell's N positioner names. An optional header names the columns
    ``<name>_x`` (or ``<name>_x_q``, as in simulate's trajectory.csv) and optionally ``t``
    (s); other columns are then ignored. Without a header each row has exactly 3N numbers.
    Values in ``unit`` (default mm), except the ``_q`` columns: simulate writes them in SI (m),
    so what the tool writes it reads back whatever ``unit`` says. Raises PointFileError
    naming file, line and column.
    """
    scale = length_unit(unit)
    p = Path(path)
    table = read_layout(p)  # the one reader: delimiters, decimal commas, comments as every point file
    N = len(names)
    rows = ([(table.header_line, table.header)] if table.header is not None else []) + list(table.rows)
    if not rows:
        raise _err(p, f"empty joint file (expected rows of {3 * N} joint values: " + ", ".join(f"{n}_{a}" for n in names for a in "xyz") + ")")
    first = rows[0][1]
    t_col = None
    if all(_is_number(f) for f in first):
        cols = list(range(3 * N))
        labels = [f"{n}_{a}" for n in names for a in "xyz"]
        scales = [scale] * (3 * N)
        width = 3 * N
        body = rows
    else:
        head = [f.lower() for f in first]
        cols, labels, scales, missing = [], [], [], []
        for n in names:
            for a in "xyz":
                keys = [f"{n}_{a}".lower(), f"{n}_{a}_q".lower()]
                dup = [first[i] for i, h in enumerate(head) if h in keys]
                if len(dup) > 1:  # which one is the reading? never resolved silently
                    raise _err(p, f"line {rows[0][0]}: the joint column {n}_{a} appears {len(dup)} times ({', '.join(map(repr, dup))}); keep one")
                hit = next((head.index(k) for k in keys if k in head), None)
                if hit is None:
                    missing.append(f"{n}_{a}")
                else:
                    cols.append(hit)
                    labels.append(first[hit])
                    scales.append(1.0 if head[hit].endswith("_q") else scale)  # simulate's columns are SI
        if missing:
            raise _err(p, f"line {rows[0][0]}: header lacks the joint columns {', '.join(missing)} (cell positioners: {', '.join(names)})")
        if head.count("t") > 1:
            raise _err(p, f"line {rows[0][0]}: the column 't' appears {head.count('t')} times; keep one")
        t_col = head.index("t") if "t" in head else None
        width = len(head)
        body = rows[1:]
    if not body:
        raise _err(p, "no joint rows (only a header)")
    J, T, lines = [], [], []
    for lineno, fields in body:
        if len(fields) != width:
            raise _err(p, f"line {lineno}: {len(fields)} values, expected {width}" + ("" if t_col is not None or width != 3 * N else f" (3 x {N} positioners)"))
        vals = [_number(p, f"line {lineno}", lab, fields[c], k) for c, lab, k in zip(cols, labels, scales)]
        if t_col is not None:
            T.append(_number(p, f"line {lineno}", "t", fields[t_col], 1.0))
        J.append(vals)
        lines.append(lineno)
    return JointRows(joint=np.array(J).reshape(-1, N, 3), t=np.array(T) if t_col is not None else None, lines=tuple(lines), source=str(p))
