"""The set-points as files, for controllers loaded offline: ``wingalign export``.

* ``csv`` / ``parquet``: a position-velocity-time (PVT) table per axis, ``P1.x.csv`` (or
  ``.parquet``): columns ``t_s``, ``position_m``, ``velocity_m_s`` (SI), one row per
  sample at ``period`` (the servo period by default). Between rows, the cubic Hermite
  of (position, velocity) at both ends is the interpolation a PVT controller does.
* ``gcode``: a part program per positioner, ``P1.nc``: ``G21`` (mm), ``G90`` (absolute),
  ``G94`` (feed per minute), then one ``G01 X Y Z F`` block per interpolation period: X,
  Y, Z are the positioner's own axes (its joint coordinates, mm), F the block's path
  feed (mm/min) so that each block lasts one period; a block in which the positioner
  does not move is a dwell ``G04 P<seconds>``.

Every file starts with the move's verdict (``verdict``: its headline, "GO: ..." or, for
a move exported with ``--force``, "NO-GO: ..."): a ``#`` comment line before the CSV
header, a ``( ... )`` comment in the G-code, the ``verdict`` key of the Parquet schema's
metadata. Names in a G-code comment (the cell's is free text) are made comment-safe by
:func:`gcode_comment`: a parenthesis, a semicolon or a control character there would
end the comment and put the rest of the name on the line as code.

:func:`read_pvt`, :func:`read_gcode` read the files back and :func:`reinterpolate` gives
their positions at any time (the test: within 1 um of the plan at every servo tick).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from wingalign.execute.program import ProgramError, SetpointProgram
from wingalign.io.results import write_csv

__all__ = ["FORMATS", "export_program", "gcode_comment", "decimate", "read_pvt", "read_gcode", "reinterpolate_pvt", "reinterpolate_gcode"]

FORMATS = ("csv", "parquet", "gcode")
#: decimals of mm in the G-code coordinates (1 nm) and significant digits of the feeds
GCODE_DECIMALS = 6
FEED_DIGITS = 10


def decimate(program: SetpointProgram, period: float | None):
    """(t (T,), position (T, 3N), velocity (T, 3N)) every ``period`` s (a whole multiple of
    the program's; None: every sample); the last sample is always kept."""
    step = 1 if period is None else period / program.period
    k = int(round(step))
    if period is not None and (k < 1 or abs(step - k) > 1e-9 * max(1.0, step)):
        raise ProgramError(f"--period {period:g} s is not a whole multiple of the servo period {program.period:g} s")
    idx = np.arange(0, program.n_samples, k)
    if idx[-1] != program.n_samples - 1:
        idx = np.append(idx, program.n_samples - 1)
    return program.t[idx], program.position[idx], program.velocity[idx]


def gcode_comment(text) -> str:
    """``text`` safe inside a G-code comment ``( ... )``: printable ASCII only, parentheses
    as brackets, a semicolon as a comma, any other character that could end the comment
    (or the line: a control character, non-ASCII) as '?'."""
    text = str(text).translate(_GCODE_SAFE)
    return "".join(ch if " " <= ch <= "~" else "?" for ch in text)


_GCODE_SAFE = str.maketrans({"(": "[", ")": "]", ";": ","})


def _one_line(text) -> str:
    """``text`` on one line (a CSV comment line)."""
    return " ".join(str(text).split())


def export_program(program: SetpointProgram, folder, fmt: str, *, period: float | None = None, verdict: str = "") -> list[Path]:
    """Write the program's files of format ``fmt`` (see the module docstring) into
    ``folder`` (existing), each headed by ``verdict`` (the move's verdict headline).
    Returns the paths written."""
    if fmt not in FORMATS:
        raise ProgramError(f"--format {fmt!r}: choose one of {', '.join(FORMATS)}")
    folder = Path(folder)
    t, pos, vel = decimate(program, period)
    if fmt == "gcode":
        return [_write_gcode(folder, program, name, t, pos[:, 3 * i : 3 * i + 3], verdict) for i, name in enumerate(_positioners(program))]
    out = []
    for j, axis in enumerate(program.axes):
        cols = {"t_s": t, "position_m": pos[:, j], "velocity_m_s": vel[:, j]}
        out.append(_write_csv(folder / f"{axis}.csv", cols, program, axis, verdict) if fmt == "csv"
                   else _write_parquet(folder / f"{axis}.parquet", cols, program, axis, verdict))
    return out


def _positioners(program) -> list[str]:
    return [program.axes[3 * i].rpartition(".")[0] for i in range(len(program.axes) // 3)]


def _write_csv(path: Path, cols: dict, program, axis: str, verdict: str) -> Path:
    write_csv(path, list(cols), np.column_stack(list(cols.values())))
    head = (f"# wingalign: axis {axis} of {_one_line(program.cell_name)}, plan {program.plan_hash[:16]}\n"
            f"# verdict: {_one_line(verdict)}\n")
    path.write_text(head + path.read_text())
    return path


def _write_parquet(path: Path, cols: dict, program, axis: str, verdict: str) -> Path:
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.table(cols).replace_schema_metadata({"axis": axis, "plan_hash": program.plan_hash, "units": "SI: s, m, m/s",
                                                    "verdict": verdict})
    pq.write_table(table, path)
    return path


def _write_gcode(folder: Path, program, name: str, t, xyz, verdict: str) -> Path:
    """One positioner's part program (see the module docstring)."""
    d = GCODE_DECIMALS
    mm = np.round(xyz * 1e3, d)  # the coordinates as written: the feeds are computed from them
    lines = [f"( wingalign: positioner {gcode_comment(name)} of {gcode_comment(program.cell_name)}, plan {gcode_comment(program.plan_hash[:16])} )",
             f"( verdict: {gcode_comment(verdict)} )",
             f"( {len(t) - 1} blocks; X Y Z: the positioner's joint axes in mm; F: mm/min; G04 P: dwell, s )",
             "G21 G90 G94",
             f"G00 X{mm[0, 0]:.{d}f} Y{mm[0, 1]:.{d}f} Z{mm[0, 2]:.{d}f}"]
    for k in range(1, len(t)):
        dt = t[k] - t[k - 1]
        step = np.linalg.norm(mm[k] - mm[k - 1])
        if step == 0.0:
            lines.append(f"G04 P{dt:.9g}")
            continue
        feed = step / dt * 60.0
        lines.append(f"G01 X{mm[k, 0]:.{d}f} Y{mm[k, 1]:.{d}f} Z{mm[k, 2]:.{d}f} F{feed:.{FEED_DIGITS}g}")
    lines.append("M30")
    path = folder / f"{name}.nc"
    path.write_text("\n".join(lines) + "\n")
    return path


# ---------------------------------------------------------------------------
# reading back
# ---------------------------------------------------------------------------


def read_pvt(path) -> dict:
    """{"t_s", "position_m", "velocity_m_s"} arrays of a PVT file (.csv or .parquet)."""
    path = Path(path)
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        tab = pq.read_table(path)
        return {c: tab.column(c).to_numpy() for c in ("t_s", "position_m", "velocity_m_s")}
    rows = [ln for ln in path.read_text().splitlines() if not ln.startswith("#")][1:]  # the comment lines, then the header
    data = np.loadtxt(rows, delimiter=",", ndmin=2)
    return {"t_s": data[:, 0], "position_m": data[:, 1], "velocity_m_s": data[:, 2]}


def reinterpolate_pvt(pvt: dict, t) -> np.ndarray:
    """Positions (m) at times ``t`` (s) by cubic Hermite between the PVT rows."""
    T, P, V = pvt["t_s"], pvt["position_m"], pvt["velocity_m_s"]
    t = np.asarray(t, dtype=float)
    k = np.clip(np.searchsorted(T, t, side="right") - 1, 0, len(T) - 2)
    h = T[k + 1] - T[k]
    s = (t - T[k]) / h
    h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
    return h00 * P[k] + h10 * h * V[k] + h01 * P[k + 1] + h11 * h * V[k + 1]


def read_gcode(path) -> tuple[np.ndarray, np.ndarray]:
    """(t (K,) s, xyz (K, 3) m) of the block end points of a part program written by
    :func:`export_program`: times from each block's length over its feed (or its dwell)."""
    t, pts = [], []
    now = 0.0
    for raw in Path(path).read_text().splitlines():
        line = raw.split("(")[0].strip()
        if not line:
            continue
        words = {w[0]: w[1:] for w in line.split()}
        if line.startswith("G00") or line.startswith("G01"):
            p = np.array([float(words[a]) for a in "XYZ"]) * 1e-3
            if line.startswith("G01"):
                now += np.linalg.norm(p - pts[-1]) * 1e3 / float(words["F"]) * 60.0
            pts.append(p)
            t.append(now)
        elif line.startswith("G04"):
            now += float(words["P"])
            pts.append(pts[-1])
            t.append(now)
    return np.array(t), np.array(pts)


def reinterpolate_gcode(t_blocks, xyz, t) -> np.ndarray:
    """Positions (len(t), 3) m at times ``t`` along the G01 blocks (linear in each block)."""
    return np.column_stack([np.interp(t, t_blocks, xyz[:, a]) for a in range(3)])
