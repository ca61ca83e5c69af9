"""The study file: what each run of a study draws from (TOML, every key optional).

A plain number is SI; a string carries its unit (as in the cell file). An angle always
carries its unit (``"0.1 mrad"``, ``"0.005 deg"``): a bare non-zero number is refused
showing both readings (model.units.angle_value), here and in ``--sweep``::

    [study]
    max_iterations = 3          # correcting moves a run may take
    max_measurements = 8        # tracker uses a run may take (every measurement counts)
    tolerance = "0.1 mm"        # deviation of every target point for "in tolerance"

    [tracker]                   # the virtual tracker (wingalign.virtual.TrackerSpec)
    station = ["0 m", "-6 m", "1.5 m"]
    mpe_constant = "15 um"      # MPE = constant + per_metre * range, taken as 2 sigma
    mpe_per_metre = 6e-6
    dropout = 0.0

    [calibration]               # 1-sigma of the true cell about the cell file
    position = "0.1 mm"         # each base-origin and ball-centre coordinate
    angle = "0.1 mrad"          # each base yaw
    calibrate = false           # true: each run first calibrates the cell (12 planned
                                # configurations measured by the tracker) and the
                                # session plans with the calibrated cell

    [friction]
    spread = 0.2                # log-normal sigma of each axis' friction coefficient

    [gains]
    spread = 0.1                # log-normal sigma of each axis' kp, kv and ki

    [start]                     # start posture: uniform within +- these of ...
    about = "target"            # ... move.target (the wing where its planned move left
                                # it, off by what the cell's errors made of it), or
                                # "start": move.start
    half_range = ["2 mm", "2 mm", "1 mm", "1 mrad", "1 mrad", "1 mrad"]

    [part]                      # the wing's temperature (the nominal points are at 20 degC)
    temperature = "20 degC"     # mean; away from 20 degC the cell file needs [wing] cte
    temperature_spread = "0 K"  # 1-sigma of each run's draw (normal); the virtual tracker
                                # reports it with its thermometer's error, the session
                                # compensates with the cell's cte (metrology.thermal)

    [move]
    duration = "2 s"            # of each correcting move (corrections are millimetres;
                                # the cell's own move.duration is for the big move)

    [points]                    # the wing's reference points measured by the tracker
    file = "ers.csv"            # point file in {M} (relative to the study file), unit mm;
                                # default: a point 150 mm above each ball centre and one
                                # above their centroid

    [join]                      # align each run to the part the wing joins (docs/join.md)
    file = "join.toml"          # the join file (relative to the study file); its wing
                                # points must be among [points]' (required with [join])
    error = ["1 mm", "1 mm", "1 mm", "0.5 mrad", "0.5 mrad", "0.5 mrad"]  # 1-sigma of
                                # each component of the mating part's error (translation,
                                # rotation vector), drawn per run (default 0)
    drift = ["0 mm", "0 mm", "0 mm", "0 mrad", "0 mrad", "0 mrad"]  # per measurement

Sweep keys (``--sweep KEY=V1,V2,...``): every number above (``calibration.position``,
``friction.spread``, ``tracker.mpe_constant``, ``study.tolerance``, ...) and three cell
parameters: ``tracker.distance`` (m, the station moved along its line of sight to this
range from the ball centres' centroid), ``layout.spacing`` (factor on the ball centres'
and base origins' distances from their centroids), ``move.duration`` (s, of every
correction move).
"""
from __future__ import annotations

import dataclasses
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError
from wingalign.model.units import UnitError, angle_value, to_si

__all__ = ["StudySpec", "StudyFileError", "load_spec", "parse_spec", "SWEEP_KEYS", "with_value", "parse_sweep"]


class StudyFileError(InputError):
    """A study file or sweep that cannot be used; names file, key and value."""


@dataclass(frozen=True)
class StudySpec:
    """Distributions of a study, SI (see the module text for the meaning of each).

    station: (3,) m. start_about: "target" or "start" (the cell's move posture the start
    is drawn about). start_half_range: (6,) m, m, m, rad, rad, rad. points: (E, 3) m in
    {M} or None (the default points); point_names: E names. duration: s or None (the
    session's default move duration). distance, spacing: None or the swept cell parameter.
    """

    max_iterations: int = 3
    tolerance: float = 1e-4
    max_measurements: int = 8
    station: tuple = (0.0, -6.0, 1.5)
    mpe_constant: float = 15e-6
    mpe_per_metre: float = 6e-6
    dropout: float = 0.0
    position: float = 1e-4
    angle: float = 1e-4
    calibrate: bool = False
    friction_spread: float = 0.2
    gain_spread: float = 0.1
    start_about: str = "target"
    start_half_range: tuple = (0.002, 0.002, 0.001, 0.001, 0.001, 0.001)
    points: np.ndarray | None = field(default=None, compare=False)
    point_names: tuple = ()
    duration: float | None = 2.0
    part_temperature: float = 293.15
    part_temperature_spread: float = 0.0
    distance: float | None = None
    spacing: float | None = None
    source: str = "<defaults>"
    join_file: Path | None = None
    mating_error: tuple = (0.0,) * 6
    mating_drift: tuple = (0.0,) * 6


# key -> (field, kind); kind None: plain number
_SCALARS = {
    "study.max_iterations": ("max_iterations", "count"),
    "study.max_measurements": ("max_measurements", "count"),
    "study.tolerance": ("tolerance", "length"),
    "tracker.mpe_constant": ("mpe_constant", "length"),
    "tracker.mpe_per_metre": ("mpe_per_metre", "dimensionless"),
    "tracker.dropout": ("dropout", "dimensionless"),
    "calibration.position": ("position", "length"),
    "calibration.angle": ("angle", "angle"),
    "friction.spread": ("friction_spread", "dimensionless"),
    "gains.spread": ("gain_spread", "dimensionless"),
    "part.temperature": ("part_temperature", "temperature"),
    "part.temperature_spread": ("part_temperature_spread", "temperature_difference"),
}
SWEEP_KEYS = tuple(_SCALARS) + ("tracker.distance", "layout.spacing", "move.duration")
_SWEEP_FIELDS = {"tracker.distance": ("distance", "length"), "layout.spacing": ("spacing", "dimensionless"),
                 "move.duration": ("duration", "time")}
_TABLES = {"study": {"max_iterations", "max_measurements", "tolerance"}, "tracker": {"station", "mpe_constant", "mpe_per_metre", "dropout"},
           "calibration": {"position", "angle", "calibrate"}, "friction": {"spread"}, "gains": {"spread"}, "start": {"about", "half_range"},
           "points": {"file"}, "move": {"duration"}, "join": {"file", "error", "drift"},
           "part": {"temperature", "temperature_spread"}}


def _si(source, key, v, kind):
    if kind == "count":
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise StudyFileError(f"{source}: {key} = {v!r}: must be a whole number >= 1")
        return v
    try:
        x = angle_value(v) if kind == "angle" else to_si(v, kind)  # an angle carries its unit (both readings shown if not)
    except UnitError as exc:
        raise StudyFileError(f"{source}: {key} = {v!r}: {exc}") from None
    if not np.isfinite(x):
        raise StudyFileError(f"{source}: {key} = {v!r}: not finite")
    return x


#: the shared bounds (wingalign.model.bounds) of the study's keys that have one
_BOUNDED = {"max_iterations": "max_iterations", "tolerance": "tolerance.position", "duration": "duration"}


def _check(spec: StudySpec) -> StudySpec:
    from wingalign.model.bounds import BoundError, bounded

    s = spec.source
    for key, (f, _) in list(_SCALARS.items()) + list(_SWEEP_FIELDS.items()):
        if f in _BOUNDED and getattr(spec, f) is not None:
            try:
                bounded(_BOUNDED[f], getattr(spec, f), f"{s}: {key}")
            except BoundError as exc:
                raise StudyFileError(str(exc)) from None
    for key, (f, kind) in list(_SCALARS.items()) + list(_SWEEP_FIELDS.items()):
        v = getattr(spec, f)
        if v is None:
            continue
        positive = f in ("tolerance", "distance", "spacing", "duration", "part_temperature")
        if (positive and not v > 0) or v < 0:
            raise StudyFileError(f"{s}: {key} = {v!r}: must be {'positive' if positive else '>= 0'}")
    if not spec.dropout < 1:
        raise StudyFileError(f"{s}: tracker.dropout = {spec.dropout!r}: must be below 1")
    if any(not e >= 0 for e in spec.mating_error):
        raise StudyFileError(f"{s}: join.error = {list(spec.mating_error)!r}: every sigma must be >= 0")
    if any(not h >= 0 for h in spec.start_half_range):
        raise StudyFileError(f"{s}: start.half_range = {list(spec.start_half_range)!r}: every half range must be >= 0")
    return spec


def parse_spec(data: dict, *, source: str = "<study>", base: Path | None = None) -> StudySpec:
    """A :class:`StudySpec` from a parsed study file (unknown keys are errors)."""
    kw = {}
    for tab, keys in data.items():
        if tab not in _TABLES or not isinstance(keys, dict):
            raise StudyFileError(f"{source}: [{tab}]: unknown table (known: {', '.join(_TABLES)})")
        for k, v in keys.items():
            key = f"{tab}.{k}"
            if k not in _TABLES[tab]:
                raise StudyFileError(f"{source}: {key}: unknown key (known in [{tab}]: {', '.join(sorted(_TABLES[tab]))})")
            if key in _SCALARS:
                f, kind = _SCALARS[key]
                kw[f] = _si(source, key, v, kind)
            elif key == "tracker.station":
                kw["station"] = _vector(source, key, v, ["length"] * 3)
            elif key == "start.half_range":
                kw["start_half_range"] = _vector(source, key, v, ["length"] * 3 + ["angle"] * 3)
            elif key == "start.about":
                if v not in ("target", "start"):
                    raise StudyFileError(f"{source}: {key} = {v!r}: must be \"target\" or \"start\"")
                kw["start_about"] = v
            elif key == "calibration.calibrate":
                if not isinstance(v, bool):
                    raise StudyFileError(f"{source}: {key} = {v!r}: must be true or false")
                kw["calibrate"] = v
            elif key == "move.duration":
                kw["duration"] = _si(source, key, v, "time")
            elif key == "points.file":
                kw.update(_points(source, v, base))
            elif key == "join.file":
                p = Path(str(v))
                kw["join_file"] = p if base is None or p.is_absolute() else base / p
            elif key in ("join.error", "join.drift"):
                kw[f"mating_{k}"] = _vector(source, key, v, ["length"] * 3 + ["angle"] * 3)
    if ("mating_error" in kw or "mating_drift" in kw) and "join_file" not in kw:
        raise StudyFileError(f"{source}: [join]: error and drift need join.file (the join file the runs align to)")
    if "join_file" in kw and "points" not in kw:
        raise StudyFileError(f"{source}: join.file: a join needs [points] file = the wing's points its characteristics name")
    return _check(StudySpec(source=source, **kw))


def _vector(source, key, v, kinds):
    if not isinstance(v, list) or len(v) != len(kinds):
        raise StudyFileError(f"{source}: {key} = {v!r}: expected {len(kinds)} values")
    return tuple(_si(source, f"{key}[{i}]", x, k) for i, (x, k) in enumerate(zip(v, kinds)))


def _points(source, v, base):
    from wingalign.metrology.pointfile import read_points

    p = Path(v)
    if base is not None and not p.is_absolute():
        p = base / p
    ps = read_points(p)
    return {"points": ps.xyz, "point_names": ps.names}


def load_spec(path: str | Path | None) -> StudySpec:
    """Read a study file (None: the defaults)."""
    if path is None:
        return StudySpec()
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8"))
    except OSError as exc:
        raise StudyFileError(f"{p}: cannot read the study file ({exc.strerror or exc})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise StudyFileError(f"{p}: not a valid TOML file ({exc})") from None
    return parse_spec(data, source=str(p), base=p.parent)


def with_value(spec: StudySpec, key: str, value: float) -> StudySpec:
    """The spec with one sweep key set (SI value)."""
    if key in _SCALARS:
        f, kind = _SCALARS[key]
        value = int(value) if kind == "count" else float(value)
    elif key in _SWEEP_FIELDS:
        f = _SWEEP_FIELDS[key][0]
    else:
        raise StudyFileError(f"--sweep {key}: unknown key (choose from {', '.join(SWEEP_KEYS)})")
    return _check(dataclasses.replace(spec, **{f: value}))


def parse_sweep(text: str) -> tuple[str, list[float]]:
    """``"tracker.distance=3 m,6 m,9 m"`` -> (key, SI values)."""
    key, eq, vals = text.partition("=")
    key = key.strip()
    if not eq or not vals.strip():
        raise StudyFileError(f"--sweep {text!r}: expected KEY=V1,V2,... (keys: {', '.join(SWEEP_KEYS)})")
    if key in _SCALARS:
        kind = _SCALARS[key][1]
    elif key in _SWEEP_FIELDS:
        kind = _SWEEP_FIELDS[key][1]
    else:
        raise StudyFileError(f"--sweep {key}: unknown key (choose from {', '.join(SWEEP_KEYS)})")
    out = []
    for item in vals.split(","):
        item = item.strip()
        if kind == "count":
            try:
                out.append(int(item))
            except ValueError:
                raise StudyFileError(f"--sweep {key}: {item!r} is not a whole number") from None
        else:
            try:
                value = float(item) if kind != "angle" else item  # a plain number is SI, as in the files; an angle needs its unit
            except ValueError:
                value = item
            out.append(_si("--sweep", key, value, kind))
    if len(set(out)) != len(out):
        raise StudyFileError(f"--sweep {key}: a value appears twice ({vals.strip()})")
    return key, out
