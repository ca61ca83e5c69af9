"""Plausibility ranges per cell-file key: unit mistakes caught before anything is computed.

A plain number in a cell file is SI, so a cell written in mm as plain numbers
(``from = [50, 60, -35, ...]``) describes a 50 m move: valid, and absurd. Each key has a
range a real alignment cell lies in; a value outside it is refused with the key, the
value in SI and, when the value read in mm (or degrees) would be plausible, the fix:
``move.from[0] = 50 m: a move of 50 m; did you mean '50 mm'?``. A cell that really is
unusual says so in the file: ``[cell] allow_implausible = ["move.from", "cell.gravity"]``
(key paths without indices) lifts the range of those keys, and nothing else.

Names: positioner names are identifiers (a letter, then letters, digits or '-', at most
32 characters: they become CSV columns ``P1_x_q``, axes ``P1.x`` and labels), unique
ignoring case; the cell name is printable text of at most 80 characters.
Imports numpy and the errors module only.
"""
from __future__ import annotations

import math
import re

import numpy as np

from wingalign.model.errors import InputError

__all__ = ["check_cell", "RANGES", "NAME", "check_names"]

#: positioner names: they become CSV columns, axis labels ("P1.x") and fault targets
NAME = re.compile(r"[A-Za-z][A-Za-z0-9-]{0,31}")

#: key -> (kind, low, high, what the value is); |value| for signed quantities (kind "abs-length", "abs-angle")
RANGES = {
    "cell.gravity": ("acceleration", 0.0, 30.0, "gravity"),
    "wing.mass": ("mass", 0.1, 1e6, "a wing mass"),
    "wing.inertia": ("inertia", 1e-6, 1e10, "a principal moment of inertia"),
    "wing.center_of_mass": ("abs-length", 0.0, 100.0, "a centre-of-mass coordinate"),
    "wing.mesh_unit": ("length", 1e-7, 1.0, "metres per mesh unit"),
    "positioner.attach": ("abs-length", 0.0, 100.0, "an attachment coordinate"),
    "positioner.base.origin": ("abs-length", 0.0, 200.0, "a base coordinate"),
    "positioner.masses": ("mass", 0.0, 1e5, "a carriage mass"),
    "positioner.lead": ("length", 1e-5, 1.0, "a screw lead per motor turn"),
    "positioner.reduction": ("plain", 1e-3, 1e4, "a gear ratio"),
    "positioner.rotor_inertia": ("inertia", 0.0, 10.0, "a rotor inertia"),
    "positioner.friction": ("plain", 0.0, 1.0, "a friction coefficient"),
    "positioner.stroke": ("abs-length", 0.0, 50.0, "a stroke end"),
    "positioner.max_speed": ("speed", 1e-6, 10.0, "an axis speed limit"),
    "positioner.max_accel": ("acceleration", 1e-6, 1e3, "an axis acceleration limit"),
    "positioner.max_force": ("force", 1e-3, 1e7, "an axial force limit"),
    "positioner.max_torque": ("torque", 1e-6, 1e5, "a motor torque limit"),
    "positioner.max_rms_torque": ("torque", 1e-6, 1e5, "an rms torque limit"),
    "positioner.max_motor_speed": ("angular_speed", 1e-3, 1e4, "a motor speed limit"),
    "move.from": ("posture", 0.0, 5.0, "a move"),
    "move.to": ("posture", 0.0, 5.0, "a move"),
    "move.duration": ("time", 1e-2, 1e5, "a move duration"),
    "move.rate": ("frequency", 0.1, 1e5, "a sample rate"),
    "servo.period": ("time", 1e-5, 0.1, "a servo period"),
    "servo.contact_stiffness": ("stiffness", 1e2, 1e12, "a contact stiffness"),
    "servo.contact_damping": ("damping", 0.0, 1e9, "a contact damping"),
    "servo.bandwidth": ("frequency", 1e-2, 1e4, "a servo bandwidth"),
    "servo.max_following_error": ("length", 1e-8, 1.0, "a following-error limit"),
    "servo.max_internal_force": ("force", 1e-3, 1e8, "an internal-force limit"),
    "servo.stop_time": ("time", 1e-3, 100.0, "a stop time"),
}
#: |angle| of a move's Euler angles: at most a full turn (phi and psi may be large while their sum is small)
MAX_MOVE_ANGLE = 2 * math.pi
#: smallest ratio of the second to the first singular value of the attachment points
#: (their spread across the line through them): below it W is nearly rank-deficient
MIN_SPREAD = 1e-3
_UNIT = {"length": "m", "abs-length": "m", "posture": "m", "mass": "kg", "inertia": "kg m^2", "acceleration": "m/s^2", "speed": "m/s",
         "force": "N", "torque": "N m", "angular_speed": "rad/s", "time": "s", "frequency": "Hz", "stiffness": "N/m",
         "damping": "N s/m", "plain": ""}


def _suggest(kind: str, raw, si: float, lo: float, hi: float) -> str:
    """'; did you mean ...' when a plain number read as mm (lengths) would be in range."""
    if isinstance(raw, bool) or not isinstance(raw, (int, float)) or kind not in ("length", "abs-length", "posture"):
        return ""
    mm = abs(si) * 1e-3
    return f"; did you mean '{raw} mm'?" if lo <= mm <= hi else ""


def _raw(data, path):
    """The file's value at a key path like ("positioner", 2, "lead", 0), or None."""
    cur = data
    for p in path:
        try:
            cur = cur[p]
        except (KeyError, IndexError, TypeError):
            return None
    return cur


def _fmt(v: float, unit: str) -> str:
    return f"{v:.6g} {unit}".strip()


def check_names(source: str, cell_name: str, names) -> None:
    """Positioner names: identifiers unique ignoring case; the cell name printable."""
    if not (0 < len(cell_name) <= 80 and cell_name.isprintable() and cell_name.strip() == cell_name):
        raise InputError(f"{source}: cell.name = {cell_name!r}: a cell name is printable text of 1 to 80 characters "
                         "(no tabs, line breaks or control characters, no leading or trailing spaces)")
    seen = {}
    for i, nm in enumerate(names):
        if not NAME.fullmatch(nm):
            raise InputError(f"{source}: positioner[{i}].name = {nm!r}: a positioner name is a letter followed by letters, digits "
                             "or '-', at most 32 characters (it becomes CSV columns, axis labels and fault targets)")
        key = nm.casefold()
        if key in seen:
            raise InputError(f"{source}: positioner[{i}] ({nm}).name = {nm!r}: the same name as positioner[{seen[key]}] "
                             f"({names[seen[key]]}) ignoring case")
        seen[key] = i


def _values(cell, key: str):
    """[(key path tuple, SI value)] of a RANGES key in a built cell."""
    P = cell.names
    L = cell.limits
    out = []
    if key == "cell.gravity":
        out.append((("cell", "gravity"), cell.gravity))
    elif key == "wing.mass":
        out.append((("wing", "mass"), cell.mass))
    elif key == "wing.inertia":
        out += [(("wing", "inertia"), float(e)) for e in np.linalg.eigvalsh(cell.inertia)]
    elif key == "wing.center_of_mass":
        out += [(("wing", "center_of_mass", k), float(cell.com[k])) for k in range(3)]
    elif key == "wing.mesh_unit":
        if cell.mesh or cell.mesh_unit != 1.0:
            out.append((("wing", "mesh_unit"), cell.mesh_unit))
    elif key.startswith("positioner."):
        attr = key.split(".", 1)[1]
        src = {"attach": cell.attach, "base.origin": cell.base_origin, "masses": cell.masses, "lead": cell.lead,
               "reduction": cell.reduction, "rotor_inertia": cell.rotor_inertia, "friction": cell.friction}.get(attr)
        if src is None:
            src = getattr(L, attr)
        for i in range(len(P)):
            for k in range(3):
                vals = np.atleast_1d(src[i, k])
                for j, v in enumerate(vals):
                    if np.isfinite(v):
                        path = ("positioner", i, *attr.split("."), k) + ((j,) if len(vals) > 1 else ())
                        out.append((path, float(v)))
    elif key in ("move.from", "move.to"):
        arr = cell.move.start if key == "move.from" else cell.move.target
        out += [(("move", key.split(".")[1], k), float(arr[k])) for k in range(6)]
    elif key.startswith("move."):
        out.append((("move", key.split(".")[1]), float(getattr(cell.move, key.split(".")[1]))))
    elif key.startswith("servo."):
        v = float(getattr(cell.servo, key.split(".")[1]))
        if not math.isnan(v):  # NaN: not set (unchecked)
            out.append((("servo", key.split(".")[1]), v))
    return out


def _label(path, names) -> str:
    parts = []
    for n, p in enumerate(path):
        if isinstance(p, int):
            parts[-1] += f"[{p}]"
            if n == 1 and path[0] == "positioner":
                parts[-1] += f" ({names[p]})"
        else:
            parts.append(str(p))
    return ".".join(parts)


def check_cell(cell, data: dict, source: str, allow=()) -> None:
    """Refuse values outside :data:`RANGES` (keys in ``allow`` excepted) and nearly
    collinear attachment points. Raises InputError naming key, value and the likely fix."""
    allow = set(allow)
    unknown = allow - set(RANGES) - {"positioner.attach.spread"}
    if unknown:
        raise InputError(f"{source}: cell.allow_implausible = {sorted(unknown)!r}: unknown keys (known: {', '.join(sorted(RANGES))})")
    for key, (kind, lo, hi, what) in RANGES.items():
        if key in allow:
            continue
        for path, v in _values(cell, key):
            label = _label(path, cell.names)
            raw = _raw(data, path)
            if kind == "posture":
                k = path[-1]
                if k >= 3:  # an Euler angle
                    if abs(v) > MAX_MOVE_ANGLE:
                        hint = f"; did you mean '{raw} deg'?" if isinstance(raw, (int, float)) and abs(math.radians(v)) <= MAX_MOVE_ANGLE else ""
                        raise InputError(f"{source}: {label} = {v:.6g} rad ({math.degrees(v):.4g} deg): an alignment turns the wing by "
                                         f"at most {MAX_MOVE_ANGLE} rad{hint} (or list \"{key}\" in cell.allow_implausible)")
                    continue
            x = abs(v) if kind in ("abs-length", "posture") else v
            if not (lo <= x <= hi) or not math.isfinite(v):
                unit = _UNIT[kind]
                rng = f"|value| <= {_fmt(hi, unit)}" if kind in ("abs-length", "posture") else f"{_fmt(lo, unit)} to {_fmt(hi, unit)}"
                raise InputError(f"{source}: {label} = {_fmt(v, unit)}: {what} of {_fmt(v, unit)} is not plausible ({rng})"
                                 f"{_suggest(kind, raw, v, lo, hi)} (or list \"{key}\" in cell.allow_implausible)")
    if "positioner.attach.spread" not in allow:
        r = cell.attach - cell.attach.mean(axis=0)
        s = np.linalg.svd(r, compute_uv=False)
        if s[0] > 0 and s[1] < MIN_SPREAD * s[0]:
            raise InputError(f"{source}: positioner[*].attach: the attachment points are nearly collinear (spread across their line "
                             f"{s[1] / s[0]:.3g} of their length, below {MIN_SPREAD:g}): the forces that hold the wing would be "
                             "huge and ill-determined; spread them (or list \"positioner.attach.spread\" in cell.allow_implausible)")
