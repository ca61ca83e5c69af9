"""Test-cell factory: cells as plain dicts (the parsed-TOML form), built in code.

Build a dict with :func:`cell_dict` (or take the paper's with :func:`paper_dict`), change
what a test needs, then ``parse_cell(d)`` (:func:`make_cell`) or write it to a file with
:func:`write_cell` for the loader and the command line. Values are strings with units,
as a user would write them, so the unit conversion is exercised too.

    from cells import cell_dict, make_cell, positioner, write_cell
    cell = make_cell(cell_dict(com_mm=(30, -20, 50), duration=2.0, rate=50))
"""
from __future__ import annotations

import copy
import json
import math
import tomllib
from pathlib import Path

from paths import PAPER_CELL

from wingalign.model.cell import parse_cell

__all__ = [
    "PAPER_ATTACH_MM",
    "positioner",
    "cell_dict",
    "paper_dict",
    "square_cell_dict",
    "make_cell",
    "to_toml",
    "write_cell",
]

#: the paper's r_1, r_2, r_3 in {M}, mm
PAPER_ATTACH_MM = ((500.0, 1100.0, 1200.0), (-450.0, 1320.0, 1250.0), (250.0, -1500.0, 1100.0))


def _mm(v) -> list[str]:
    return [f"{float(x)!r} mm" for x in v]


def positioner(
    name: str,
    attach_mm,
    *,
    origin_mm=(0.0, 0.0, 0.0),
    yaw_deg: float = 0.0,
    masses_kg=(110.0, 250.0, 35.0),
    lead_mm=(5.0, 5.0, 5.0),
    reduction=(1.0, 1.0, 0.02),
    rotor_inertia_kg_mm2=(5e-5, 5e-5, 1e-3),
    friction=(0.02, 0.02, 0.0),
    **extra,
) -> dict:
    """One ``[[positioner]]`` table (defaults: the paper's Table 1)."""
    d = {
        "name": name,
        "attach": _mm(attach_mm),
        "base": {"origin": _mm(origin_mm), "yaw": f"{float(yaw_deg)!r} deg"},
        "masses": [f"{float(m)!r} kg" for m in masses_kg],
        "lead": _mm(lead_mm),
        "reduction": [float(x) for x in reduction],
        "rotor_inertia": [f"{float(j)!r} kg*mm^2" for j in rotor_inertia_kg_mm2],
        "friction": [float(x) for x in friction],
    }
    d.update(extra)
    return d


def cell_dict(
    positioners=None,
    *,
    name: str = "test-cell",
    gravity: float = 9.81,
    mass_kg: float = 500.0,
    inertia=(780.0, 750.0, 830.0),
    com_mm=(0.0, 0.0, 0.0),
    start=(50.0, 60.0, -35.0, 0.025, -0.022, 0.005),
    target=(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    duration: float = 20.0,
    rate: float = 100.0,
    path: str = "euler313",
) -> dict:
    """A whole cell as a dict. Default: the paper's geometry, masses and move.

    positioners: list of :func:`positioner` dicts (default the paper's three).
    inertia: three numbers (diagonal) or a 3x3 nested list, kg m^2.
    start, target: postures [px, py, pz (mm), phi, theta, psi (rad)].
    """
    if positioners is None:
        positioners = [positioner(f"P{i + 1}", r) for i, r in enumerate(PAPER_ATTACH_MM)]
    if len(inertia) == 3 and not isinstance(inertia[0], (list, tuple)):
        inertia_v = [f"{float(x)!r} kg*m^2" for x in inertia]
    else:
        inertia_v = [[f"{float(x)!r} kg*m^2" for x in row] for row in inertia]

    def posture(u):
        return _mm(u[:3]) + [f"{float(a)!r} rad" for a in u[3:]]

    return {
        "cell": {"name": name, "gravity": f"{float(gravity)!r} m/s^2"},
        "wing": {"mass": f"{float(mass_kg)!r} kg", "inertia": inertia_v, "center_of_mass": _mm(com_mm)},
        "positioner": [copy.deepcopy(p) for p in positioners],
        "move": {
            "from": posture(start),
            "to": posture(target),
            "duration": f"{float(duration)!r} s",
            "profile": "quintic",
            "rate": f"{float(rate)!r} Hz",
            "path": path,
        },
    }


def paper_dict() -> dict:
    """The paper-2009 cell file copied into tests/data, parsed (a fresh copy each call)."""
    with open(PAPER_CELL, "rb") as fh:
        return tomllib.load(fh)


def square_cell_dict(*, yaws_deg=(0.0, 30.0, -45.0, 90.0), **kw) -> dict:
    """N = 4: a wing held at four corners, each positioner base offset and yawed."""
    attach = ((1500.0, 2000.0, 900.0), (-1400.0, 1800.0, 950.0), (-1600.0, -1900.0, 1000.0), (1450.0, -2100.0, 1100.0))
    origins = ((1000.0, 1500.0, 0.0), (-900.0, 1400.0, 20.0), (-1100.0, -1500.0, -10.0), (950.0, -1600.0, 5.0))
    P = [positioner(f"Q{i + 1}", r, origin_mm=o, yaw_deg=y) for i, (r, o, y) in enumerate(zip(attach, origins, yaws_deg))]
    kw.setdefault("name", "square-4")
    return cell_dict(P, **kw)


def make_cell(d: dict | None = None, **kw):
    """parse_cell of ``d`` (default :func:`cell_dict` of ``kw``)."""
    return parse_cell(cell_dict(**kw) if d is None else d, source="<test>")


# ---------------------------------------------------------------------------
# A minimal TOML writer for these dicts (tomllib only reads)
# ---------------------------------------------------------------------------


def _key(k: str) -> str:
    return k if k and all(c.isalnum() or c in "-_" for c in k) else json.dumps(k)


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"cannot write {v!r} as TOML")


def _is_table_array(v) -> bool:
    return isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v)


def to_toml(d: dict) -> str:
    """TOML text of a cell dict: top-level tables and arrays of tables, inline below."""
    lines = []
    for k, v in d.items():
        if not isinstance(v, (dict, list)) or (isinstance(v, list) and not _is_table_array(v)):
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in d.items():
        if isinstance(v, dict):
            lines.append(f"\n[{_key(k)}]")
            lines += [f"{_key(kk)} = {_value(vv)}" for kk, vv in v.items()]
        elif _is_table_array(v):
            for item in v:
                lines.append(f"\n[[{_key(k)}]]")
                lines += [f"{_key(kk)} = {_value(vv)}" for kk, vv in item.items()]
    return "\n".join(lines) + "\n"


def write_cell(folder: Path, d: dict, name: str = "cell.toml") -> Path:
    """Write ``d`` as TOML into ``folder`` and return the file's path."""
    p = Path(folder) / name
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(to_toml(d))
    return p
