"""What the report reads besides the run: the wing mesh, other tools' results in the
folder (measurement.json, servo.json, servo.csv), the limit check, and the provenance."""
from __future__ import annotations

import csv
import datetime as _dt
import json
import os
import subprocess
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError

__all__ = ["ReportError", "load_cell_mesh", "read_measurement", "read_servo", "run_checks", "provenance"]


class ReportError(InputError):
    """An input of the report that cannot be used (a mesh, measurement.json, servo.json...)."""


# ---------------------------------------------------------------------------
# Inputs: the mesh, other tools' results, the checks, provenance
# ---------------------------------------------------------------------------


def load_cell_mesh(cell):
    """The wing mesh named by the cell (``wing.mesh``, relative to the cell file), or None."""
    if not cell.mesh:
        return None
    from wingalign.report.mesh import read_mesh

    base = Path(cell.source).parent if cell.source and not str(cell.source).startswith("<") else Path.cwd()
    path = Path(cell.mesh) if Path(cell.mesh).is_absolute() else base / cell.mesh
    if not cell.mesh_unit > 0:
        raise ReportError(f"{cell.source}: wing.mesh_unit = {cell.mesh_unit!r} m: must be positive")
    if not path.is_file():
        raise ReportError(f"{cell.source}: wing.mesh = {cell.mesh!r}: no such file {path}")
    return read_mesh(path, cell.mesh_unit)


def _find(name: str, folders) -> Path | None:
    for f in folders:
        if f is not None and (Path(f) / name).is_file():
            return Path(f) / name
    return None


def _read_json(path: Path) -> dict:
    try:
        obj = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ReportError(f"{path}: cannot read as JSON ({exc})") from None
    if not isinstance(obj, dict):
        raise ReportError(f"{path}: expected a JSON object, got {type(obj).__name__}")
    return obj


def _mtime(path: Path) -> str:
    return _dt.datetime.fromtimestamp(path.stat().st_mtime, _dt.timezone.utc).isoformat(timespec="seconds")


def read_measurement(folders) -> dict | None:
    """measurement.json of the first folder that has one: {residuals {name: m}, rms, max, rejected, ...}."""
    path = _find("measurement.json", folders)
    if path is None:
        return None
    m = _read_json(path)
    res = m.get("residuals", {})
    if not isinstance(res, dict):
        raise ReportError(f"{path}: residuals = {res!r}: expected an object {{point name: residual in m}}")
    for name, v in res.items():
        if not isinstance(v, (int, float)) or isinstance(v, bool):
            raise ReportError(f"{path}: residuals.{name} = {v!r}: expected a number of metres")
    return {**m, "_path": str(path), "_mtime": _mtime(path)}


def read_servo(folders) -> dict | None:
    """servo.json and servo.csv of the first folder that has them: {"summary": dict|None, "table": {col: array}|None}."""
    jpath, cpath = _find("servo.json", folders), _find("servo.csv", folders)
    if jpath is None and cpath is None:
        return None
    out = {"summary": None, "table": None, "_paths": [str(p) for p in (jpath, cpath) if p]}
    if jpath is not None:
        out["summary"] = _read_json(jpath)
        out["_mtime"] = _mtime(jpath)
    if cpath is not None:
        out["table"] = _read_servo_csv(cpath)
    return out


def _read_servo_csv(path: Path) -> dict:
    """servo.csv as {column: (T,) array}, SI; the text column ``state`` is skipped."""
    try:
        with open(path, newline="") as fh:
            head = next(csv.reader(fh), [])
    except (OSError, UnicodeDecodeError) as exc:
        raise ReportError(f"{path}: cannot read ({exc})") from None
    if "t" not in head:
        raise ReportError(f"{path}: expected a header with a 't' column, got {head[:5]!r}")
    cols = [c for c, name in enumerate(head) if name != "state"]
    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=cols, ndmin=2)
    except ValueError:
        with open(path, newline="") as fh:
            for lineno, row in enumerate(csv.reader(fh), 1):
                if lineno == 1:
                    continue
                for c in cols:
                    if c >= len(row) or not _isfloat(row[c]):
                        raise ReportError(f"{path}: line {lineno}, column {head[c]!r}: {row[c] if c < len(row) else 'missing'!r} is not a number") from None
        raise ReportError(f"{path}: cannot read the numbers") from None
    if len(data) == 0:
        raise ReportError(f"{path}: no rows under the header")
    return {head[c]: data[:, n] for n, c in enumerate(cols)}


def _isfloat(s) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False


def run_checks(run):
    """:func:`wingalign.check.limits.check_run` of the run, or None when that module is not installed."""
    try:
        from wingalign.check.limits import check_run
    except ModuleNotFoundError as exc:
        if exc.name in ("wingalign.check.limits",):
            return None
        raise
    return check_run(run)


def _git_revision() -> str | None:
    """git describe of the package's own source tree (None when not in a git checkout of wingalign)."""
    here = Path(__file__).resolve().parent
    try:
        top = subprocess.run(["git", "-C", str(here), "rev-parse", "--show-toplevel"], capture_output=True, text=True, timeout=5)
        if top.returncode != 0 or not (Path(top.stdout.strip()) / "src" / "wingalign" / "__init__.py").resolve() == here / "__init__.py":
            return None
        rev = subprocess.run(["git", "-C", str(here), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5)
        dirty = subprocess.run(["git", "-C", str(here), "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    if rev.returncode != 0:
        return None
    return rev.stdout.strip() + (" (with uncommitted changes)" if dirty.stdout.strip() else "")


def provenance(cell) -> dict:
    """Tool version, git revision (or None), cell file path and sha256, date (UTC; SOURCE_DATE_EPOCH if set)."""
    import platform

    import plotly

    from wingalign._version import __version__

    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    now = _dt.datetime.fromtimestamp(int(epoch), _dt.timezone.utc) if epoch and epoch.isdigit() else _dt.datetime.now(_dt.timezone.utc)
    return {
        "tool": f"wingalign {__version__}",
        "git revision": _git_revision(),
        "cell file": cell.source,
        "cell sha256": cell.sha256,
        "date": now.isoformat(timespec="seconds"),
        "python": platform.python_version(),
        "plotly.js": f"bundled with plotly {plotly.__version__}",
    }
