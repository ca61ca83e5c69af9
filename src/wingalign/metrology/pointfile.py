"""Point files (laser-tracker exports): reading, checking and pairing by name.

Format: CSV text (UTF-8), a header line, one point per line::

    # comments and blank lines are ignored
    name,x,y,z,sigma
    ERS1,512.301,1102.118,1201.560,0.025

Columns: ``name,x,y,z`` (any order, case-insensitive) and optionally ``sigma`` (1-sigma
per coordinate, isotropic) or ``sx,sy,sz`` (1-sigma per axis of the file's frame).
Coordinates and sigmas are in the unit given to :func:`read_points` (default mm, as
trackers export) and are converted to metres (wingalign.model.units).

Points are paired by name, never by order (:func:`pair_points`). Every problem raises
:class:`PointFileError` (an InputError: the command line exits 2) naming the file, the
line or point, and the value.
"""
from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError
from wingalign.metrology.fit import MAX_CONDITION, collinearity_message, condition_number, sigma_to_cov
from wingalign.model.textfile import plain_number, read_user_bytes
from wingalign.model.units import UnitError, to_si

__all__ = ["PointFileError", "PointSet", "PointPairs", "JointRows", "read_points", "write_points", "pair_points", "read_joint_rows", "length_unit", "FORMAT_HELP"]

FORMAT_HELP = "expected a header line name,x,y,z with optional sigma or sx,sy,sz"
_ALLOWED = ("name", "x", "y", "z", "sigma", "sx", "sy", "sz")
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
    """

    names: tuple
    xyz: np.ndarray
    sigma: np.ndarray | None
    lines: tuple
    source: str
    unit: str

    def __len__(self) -> int:
        return len(self.names)


@dataclass(frozen=True)
class PointPairs:
    """Nominal and measured points paired by name (nominal file order).

    names: K common names. nominal: (K, 3) m (source frame). measured: (K, 3) m.
    cov: (K, 3, 3) covariance of the measured points (target-frame axes), m^2, or None.
    nominal_cov: (K, 3, 3) covariance of the nominal points (source frame), or None.
    nominal_only, measured_only: names found in one file only. condition: of the nominal points.
    """

    names: tuple
    nominal: np.ndarray
    measured: np.ndarray
    cov: np.ndarray | None
    nominal_cov: np.ndarray | None
    nominal_only: tuple
    measured_only: tuple
    condition: float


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


def _text(path: Path) -> str:
    raw = read_user_bytes(path, "point file", error=PointFileError)
    nul = raw.find(b"\x00")
    if nul >= 0:
        raise _err(path, f"not a CSV text file (binary data at byte {nul}); {FORMAT_HELP}")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise _err(path, f"not a CSV text file (not UTF-8 text at byte {exc.start}); {FORMAT_HELP}") from None


def _fields(path: Path, lineno: int, line: str, error=PointFileError) -> list[str]:
    """The CSV fields of one line; a line the csv module cannot split (a carriage return
    inside it, an unclosed quote) is refused naming the file and the line, as ``error``
    (the measurements files of study.calfile read their lines with this too)."""
    try:
        return next(csv.reader([line]))
    except csv.Error as exc:
        why = "a carriage return inside the line" if "\r" in line.rstrip("\r\n") else str(exc)
        raise error(f"{path}: line {lineno}: not a CSV line ({why}: {line.strip()[:80]!r})") from None


def read_points(path, unit: str = "mm") -> PointSet:
    """Read a point file. path: str or Path. unit: length unit of the numbers (default mm).

    Returns a :class:`PointSet` in metres. Raises PointFileError (bad file, header, value,
    NaN, duplicate name, non-positive sigma, empty file, unit that is not a length).
    """
    scale = length_unit(unit)
    p = Path(path)
    text = _text(p)
    rows = []
    for lineno, line in enumerate(io.StringIO(text), start=1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        rows.append((lineno, line))
    if not rows:
        raise _err(p, f"empty point file (no header, no points); {FORMAT_HELP}")
    head_line, head = rows[0]
    cols = [c.strip().lower() for c in _fields(p, head_line, head)]
    if "," not in head or not {"name", "x", "y", "z"} <= set(cols):
        shown = head.strip()[:80]
        raise _err(p, f"line {head_line}: not a point CSV header ({shown!r}); {FORMAT_HELP}")
    for i, c in enumerate(cols):
        if c not in _ALLOWED:
            raise _err(p, f"line {head_line}: unknown column {c!r} (allowed: {', '.join(_ALLOWED)})")
        if cols.index(c) != i:
            raise _err(p, f"line {head_line}: column {c!r} appears twice")
    per_axis = [c for c in ("sx", "sy", "sz") if c in cols]
    if "sigma" in cols and per_axis:
        raise _err(p, f"line {head_line}: give either sigma or sx,sy,sz, not both")
    if per_axis and len(per_axis) != 3:
        raise _err(p, f"line {head_line}: per-axis sigmas need all of sx, sy, sz (found {', '.join(per_axis)})")
    sig_cols = ["sigma"] if "sigma" in cols else per_axis
    names, xyz, sig, lines, first = [], [], [], [], {}
    for lineno, line in rows[1:]:
        fields = _fields(p, lineno, line)
        if len(fields) != len(cols):
            raise _err(p, f"line {lineno}: {len(fields)} fields, the header has {len(cols)} ({line.strip()[:80]!r})")
        rec = dict(zip(cols, (f.strip() for f in fields)))
        name = rec["name"]
        if not name:
            raise _err(p, f"line {lineno}: empty point name")
        if name in first:
            raise _err(p, f"line {lineno}: duplicate point name {name!r} (first on line {first[name]})")
        first[name] = lineno

        def num(col):
            return _number(p, f"line {lineno}, point {name!r}", col, rec[col], scale)

        xyz.append([num("x"), num("y"), num("z")])
        if sig_cols:
            s = [num(c) for c in sig_cols]
            for c, v in zip(sig_cols, s):
                if not v > 0:
                    raise _err(p, f"line {lineno}, point {name!r}: {c} = {rec[c]!r} must be positive")
            sig.append(s * 3 if len(s) == 1 else s)
        names.append(name)
        lines.append(lineno)
    if not names:
        raise _err(p, f"no points (only the header on line {head_line}); {FORMAT_HELP}")
    return PointSet(
        names=tuple(names),
        xyz=np.array(xyz, dtype=float),
        sigma=np.array(sig, dtype=float) if sig_cols else None,
        lines=tuple(lines),
        source=str(p),
        unit=unit,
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
    check_scale(P, measured.xyz[mi], nominal.source, measured.source, nominal.unit)
    return PointPairs(
        names=tuple(common),
        nominal=P,
        measured=measured.xyz[mi],
        cov=None if measured.sigma is None else sigma_to_cov(measured.sigma[mi]),
        nominal_cov=None if nominal.sigma is None else sigma_to_cov(nominal.sigma[ni]),
        nominal_only=nom_only,
        measured_only=meas_only,
        condition=cn,
    )


def check_scale(nominal: np.ndarray, measured: np.ndarray, nominal_src: str, measured_src: str, unit: str) -> None:
    """Refuse a pairing whose spreads differ: a rigid move keeps the rms distance of the
    points from their centroid, so a ratio outside :data:`SCALE_RANGE` is a unit mistake.

    nominal, measured: (K, 3) m, paired points."""
    rn = float(np.sqrt(((nominal - nominal.mean(0)) ** 2).sum(1).mean()))
    rm = float(np.sqrt(((measured - measured.mean(0)) ** 2).sum(1).mean()))
    if rn <= 0 or SCALE_RANGE[0] <= rm / rn <= SCALE_RANGE[1]:
        return
    ratio = rm / rn
    k = round(math.log10(ratio))
    hint = ""
    if k != 0 and abs(ratio / 10.0**k - 1) < 0.25:
        hint = (f" (a factor of 1e{k:+d}: one file looks like it is in {'m' if k < 0 else 'µm'} and the other in mm)" if abs(k) == 3
                else f" (a factor of about 1e{k:+d})")
    raise PointFileError(
        f"{measured_src} vs {nominal_src}: the measured points spread {ratio:.4g} times as far as the nominal ones "
        f"(rms from their centroid {rm * 1e3:.6g} mm vs {rn * 1e3:.6g} mm, both read in --unit {unit}){hint}: a rigid move "
        "keeps the spread, so the units (or the files) do not match; convert one file or fix --unit")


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
    text = _text(p)
    N = len(names)
    rows = [(i, ln) for i, ln in enumerate(io.StringIO(text), start=1) if ln.strip() and not ln.strip().startswith("#")]
    if not rows:
        raise _err(p, f"empty joint file (expected rows of {3 * N} joint values: " + ", ".join(f"{n}_{a}" for n in names for a in "xyz") + ")")
    first = [f.strip() for f in _fields(p, rows[0][0], rows[0][1])]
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
    for lineno, line in body:
        fields = [f.strip() for f in _fields(p, lineno, line)]
        if len(fields) != width:
            raise _err(p, f"line {lineno}: {len(fields)} values, expected {width}" + ("" if t_col is not None or width != 3 * N else f" (3 x {N} positioners)"))
        vals = [_number(p, f"line {lineno}", lab, fields[c], k) for c, lab, k in zip(cols, labels, scales)]
        if t_col is not None:
            T.append(_number(p, f"line {lineno}", "t", fields[t_col], 1.0))
        J.append(vals)
        lines.append(lineno)
    return JointRows(joint=np.array(J).reshape(-1, N, 3), t=np.array(T) if t_col is not None else None, lines=tuple(lines), source=str(p))
