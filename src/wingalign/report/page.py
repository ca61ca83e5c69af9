"""The HTML report: one self-contained page per plan, with plots and a 3D animation.

``write_report(run, folder)`` writes ``folder/report.html``: plotly.js (the copy bundled
with the plotly package) inlined once, the figures of :mod:`wingalign.report.figures`
as JSON, and the summary as HTML tables. Nothing is fetched when the page opens.

What the page shows, besides the figures: the peaks of every axis against the cell's
limits (sampled values, margins), the verdict of :func:`wingalign.check.limits.check_run` when
that module is there ("limits not checked" otherwise), the contact and internal forces,
and, when the folder holds them, the laser-tracker fit (``measurement.json``) and the
servo simulation (``servo.json``, ``servo.csv``); then the provenance (tool version, git
revision, the cell file's sha256 and path, the date).

Never imported by the math modules.
"""
from __future__ import annotations

import csv
import datetime as _dt
import html
import json
import os
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError
from wingalign.report import figures as rf
from wingalign.io.jsonplain import to_plain

__all__ = [
    "REPORT_NAME",
    "ReportError",
    "LimitRow",
    "add_report",
    "build_report",
    "limit_rows",
    "load_cell_mesh",
    "provenance",
    "read_measurement",
    "read_servo",
    "run_checks",
    "write_report",
]

REPORT_NAME = "report.html"
_PLOTLY_CONFIG = {"displaylogo": False, "responsive": True, "modeBarButtonsToRemove": ["sendDataToCloud"]}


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


# ---------------------------------------------------------------------------
# Sampled peaks against the cell's limits
# ---------------------------------------------------------------------------

#: quantity -> (Run attribute, cell limit, display unit, factor SI -> display)
_LIMITED = {
    "speed": ("velocity", "max_speed", "mm/s", 1e3),
    "accel": ("acceleration", "max_accel", "mm/s²", 1e3),
    "force": ("force", "max_force", "N", 1.0),
    "torque": ("torque", "max_torque", "N mm", 1e3),
}


@dataclass(frozen=True)
class LimitRow:
    """One axis and quantity: the sampled peak against the cell's limit (display units).

    value: peak |x| (or for stroke, the joint range [min, max]). limit: the limit (or
    [lo, hi]); None where the cell sets none. margin: (limit - peak) / limit in % (for
    stroke, the least distance to an end of the stroke, mm; negative beyond it).
    """

    positioner: str
    axis: str
    quantity: str
    unit: str
    value: object
    time: float | None
    limit: object = None
    margin: float | None = None
    broken: bool = False
    extra: dict = field(default_factory=dict)


def limit_rows(run) -> list[LimitRow]:
    """Sampled peaks of every axis against the cell's limits (stroke, speed, accel, force, torque)."""
    cell, t = run.cell, run.t
    rows = []
    lo_j, hi_j = run.joint.min(0), run.joint.max(0)
    st = cell.limits.stroke
    for i, name in enumerate(cell.names):
        for k, ax in enumerate("xyz"):
            s_lo, s_hi = st[i, k]
            if np.isfinite(s_lo) and np.isfinite(s_hi):
                m = min(s_hi - hi_j[i, k], lo_j[i, k] - s_lo) * 1e3
                kt = int(np.argmax(run.joint[:, i, k])) if s_hi - hi_j[i, k] < lo_j[i, k] - s_lo else int(np.argmin(run.joint[:, i, k]))
                rows.append(LimitRow(name, ax, "stroke", "mm", (lo_j[i, k] * 1e3, hi_j[i, k] * 1e3), float(t[kt]), (s_lo * 1e3, s_hi * 1e3), m, m < 0))
            else:
                rows.append(LimitRow(name, ax, "stroke", "mm", (lo_j[i, k] * 1e3, hi_j[i, k] * 1e3), None))
            for q, (attr, lim, unit, f) in _LIMITED.items():
                a = np.abs(getattr(run, attr)[:, i, k])
                kt = int(np.argmax(np.where(np.isnan(a), -np.inf, a)))  # NaN: a sample without admissible forces
                peak = float(a[kt]) * f
                L = float(getattr(cell.limits, lim)[i, k]) * f
                if np.isfinite(L):
                    rows.append(LimitRow(name, ax, q, unit, peak, float(t[kt]), L, 100.0 * (L - peak) / L, peak > L))
                else:
                    rows.append(LimitRow(name, ax, q, unit, peak, float(t[kt])))
    return rows


# ---------------------------------------------------------------------------
# HTML
# ---------------------------------------------------------------------------

_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:0;color:#1a1a1a;background:#fafafa}
header{background:#0b3d66;color:#fff;padding:14px 24px}header h1{margin:0;font-size:22px}header p{margin:4px 0 0;opacity:.85}
main{padding:8px 24px 40px;max-width:1400px;margin:auto}section{background:#fff;border:1px solid #ddd;border-radius:6px;margin:16px 0;padding:8px 16px}
h2{font-size:18px;border-bottom:1px solid #eee;padding-bottom:4px}table{border-collapse:collapse;font-size:13px;margin:8px 0}
th,td{border:1px solid #ddd;padding:3px 8px;text-align:right}th{background:#f0f3f6}td.l,th.l{text-align:left}
.broken{background:#fde0e0;color:#a00000;font-weight:600}.ok{color:#137333}.muted{color:#777}
.verdict{display:inline-block;padding:6px 14px;border-radius:4px;font-weight:700;font-size:16px;margin:6px 0}
.verdict.feasible{background:#d7f5dd;color:#0b6b23}.verdict.broken{background:#fde0e0;color:#a00000}.verdict.unchecked{background:#eee;color:#444}
.fig{width:100%}nav a{margin-right:14px;color:#cfe3f5}code{font-size:12px}
"""


def _e(x) -> str:
    return html.escape(str(x), quote=True)


def _num(v, digits=4) -> str:
    if v is None:
        return "–"
    if isinstance(v, (tuple, list)):
        return " … ".join(_num(a, digits) for a in v)
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float, np.floating, np.integer)):
        v = float(v)
        return "–" if not np.isfinite(v) else f"{v:.{digits}g}"
    return _e(v)


def _table(head, rows, *, cls=None, left=1) -> str:
    """rows: lists of (html, class) or plain strings (already escaped)."""
    h = "".join(f'<th class="l">{_e(c)}</th>' if n < left else f"<th>{_e(c)}</th>" for n, c in enumerate(head))
    body = []
    for r in rows:
        cells = []
        for n, c in enumerate(r):
            txt, klass = c if isinstance(c, tuple) else (c, "")
            klass = (klass + (" l" if n < left else "")).strip()
            cells.append(f'<td class="{klass}">{txt}</td>' if klass else f"<td>{txt}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f'<table{f" id={cls!r}" if cls else ""}><thead><tr>{h}</tr></thead><tbody>{"".join(body)}</tbody></table>'


def _verdict_html(check, rows) -> tuple[str, str]:
    """(html, state) with state 'feasible', 'broken' or 'unchecked'."""
    sampled = [r for r in rows if r.broken]
    if check is not None:
        nv = len(check.violations)
        if not check.feasible:
            return f'<div id="verdict" class="verdict broken" data-state="broken">NOT FEASIBLE: {nv} limit(s) broken</div>', "broken"
        if not check.margins:
            return '<div id="verdict" class="verdict unchecked" data-state="unchecked">limits not checked: the cell sets none</div>', "unchecked"
        return '<div id="verdict" class="verdict feasible" data-state="feasible">FEASIBLE: every checked limit holds</div>', "feasible"
    msg = '<div id="verdict" class="verdict unchecked" data-state="unchecked">limits not checked (wingalign.check.limits is not available)</div>'
    if sampled:
        msg += f'<div id="sampled-verdict" class="verdict broken" data-state="broken">the sampled peaks break {len(sampled)} limit(s) of the cell</div>'
        return msg, "broken"
    return msg, "unchecked"


def _limits_html(rows) -> str:
    """One row per axis: the joint range and each quantity's sampled peak, with limit and margin."""
    order = ("stroke",) + tuple(_LIMITED)
    by_axis = {}
    for r in rows:
        by_axis.setdefault((r.positioner, r.axis), {})[r.quantity] = r
    out = []
    for (pos, ax), qs in by_axis.items():
        cells = [f"{_e(pos)}.{ax}"]
        for q in order:
            r = qs[q]
            cls = "broken" if r.broken else ""
            attrs = f'data-axis="{_e(pos)}.{ax}" data-quantity="{q}"'
            if r.limit is None:
                lim = '<span class=muted>none</span>'
            elif q == "stroke":
                lim = f"{_num(r.limit)} ({r.margin:+.3g} mm)"
            else:
                lim = f"{_num(r.limit)} ({r.margin:.3g} %)"
            mark = " BROKEN" if r.broken else ""
            cells.append((f'<span {attrs}>{_num(r.value)}</span>', cls))
            cells.append((lim + mark, cls))
        out.append(cells)
    head = ["axis"]
    for q in order:
        unit = "mm" if q == "stroke" else _LIMITED[q][2]
        head += ["joint range (mm)" if q == "stroke" else f"peak {q} ({unit})", "stroke (margin)" if q == "stroke" else "limit (margin)"]
    return _table(head, out, cls="limits", left=1)


_SI_DISPLAY = {"m": ("mm", 1e3), "m/s": ("mm/s", 1e3), "m/s^2": ("mm/s²", 1e3), "N": ("N", 1.0), "N*m": ("N mm", 1e3), "rad/s": ("rpm", 60 / (2 * np.pi))}


def _si(v, unit) -> str:
    """A value of the check (SI) in display units."""
    if not isinstance(v, (int, float)) or isinstance(v, bool):
        return _e(v)
    u, f = _SI_DISPLAY.get(unit, (unit, 1.0))
    return f"{_num(v * f)} {_e(u)}"


def _check_html(check) -> str:
    if check is None:
        return "<p class=muted>limits not checked: the check module (wingalign.check.limits) is not available in this installation; the table above compares the sampled peaks with the cell's limits.</p>"
    parts = [f"<p>wingalign.check.limits ({_e(getattr(check, 'distribution', ''))} distribution): extrema refined between samples; "
             f"<b>{len(check.violations)}</b> limit(s) broken.</p>"]
    for note in getattr(check, "notes", None) or []:
        parts.append(f"<p class=note>{_e(note)}</p>")
    if check.violations:
        rows = [[_e(v.get("positioner")), (_e(v.get("axis")), "l"), (_e(v.get("quantity")), "l"), _si(v.get("limit"), v.get("unit")),
                 (_si(v.get("worst"), v.get("unit")), "broken"), (_num(v.get("margin_pct")) + " %", "broken"), _num(v.get("time"))]
                for v in check.violations]
        parts.append(_table(["positioner", "axis", "quantity", "limit", "worst", "margin", "at t (s)"], rows, cls="violations", left=3))
    margins = getattr(check, "margins", None) or {}
    flat = []
    for pos, axes in margins.items():
        for ax, qs in (axes or {}).items():
            for q, d in (qs or {}).items():
                if isinstance(d, dict):
                    m = d.get("margin_pct")
                    cls = "broken" if isinstance(m, (int, float)) and m < 0 else ""
                    flat.append((m if isinstance(m, (int, float)) else np.inf, [_e(pos), (_e(ax), "l"), (_e(q), "l"), _si(d.get("value"), d.get("unit")),
                                 _si(d.get("limit"), d.get("unit")), (_num(m) + " %", cls), _num(d.get("time"))]))
    if flat:
        flat.sort(key=lambda x: x[0])
        head = ["positioner", "axis", "quantity", "worst value", "limit", "margin", "at t (s)"]
        parts.append(f"<p>The {min(len(flat), 8)} tightest of {len(flat)} checked limits:</p>" + _table(head, [r for _, r in flat[:8]], cls="margins", left=3))
        if len(flat) > 8:
            parts.append("<details><summary>all checked limits, tightest first</summary>" + _table(head, [r for _, r in flat], cls="margins-all", left=3) + "</details>")
    unchecked = getattr(check, "unchecked", None) or []
    if unchecked:
        by_q = {}
        for u in unchecked:
            if isinstance(u, dict):
                by_q.setdefault(str(u.get("quantity")), []).append(f"{u.get('positioner')}.{u.get('axis')}")
            else:
                by_q.setdefault("", []).append(str(u))
        items = "; ".join(f"{_e(q)}: {_e(', '.join(v))}" for q, v in by_q.items())
        parts.append(f"<p class=muted id=unchecked>unchecked (the cell sets no limit): {items}</p>")
    return "".join(parts)


def _forces_html(run, s) -> str:
    cell = run.cell
    rows = []
    for i, name in enumerate(cell.names):
        p = s["positioners"][name]
        f0 = run.contact_force[0, i]
        rows.append([_e(name), *(f"{v:.2f}" for v in f0), f"{p['peak_contact_force_N']:.2f}", f"{p['peak_contact_force_time_s']:.3f}"])
    tab = _table(["positioner", "f_x at t=0 (N)", "f_y at t=0 (N)", "f_z at t=0 (N)", "peak |f| (N)", "at t (s)"], rows, cls="contact")
    return (tab + f"<p>Peak internal force (the null-space part of the contact forces, {run.distribution} distribution): "
            f"<b id=internal>{s['peak_internal_force_N']:.4g} N</b> at t = {s['peak_internal_force_time_s']:.3f} s. "
            "Contact forces: of each end-effector on the wing, in {F}.</p>")


def _measurement_html(m) -> str:
    if m is None:
        return "<p class=muted>No measurement in the folder (measurement.json): the move was not planned from laser-tracker points.</p>"
    res = sorted(m.get("residuals", {}).items(), key=lambda kv: -abs(kv[1]))
    rej = [str(n) for n in (m.get("rejected") or [])]
    flagged = set(map(str, m.get("flagged") or []))
    z = m.get("normalized") or {}
    rows = []
    for n, v in res:
        st = "rejected" if n in rej else ("flagged" if n in flagged else "")
        zn = z.get(n) if isinstance(z, dict) else None
        rows.append([(_e(n), "l"), (f"{v * 1e3:.4f}", "broken" if st else ""), _num(zn, 3), (st, "broken" if st else "")])
    rows += [[(_e(n), "l"), "–", "–", ("rejected", "broken")] for n in rej if n not in dict(res)]
    head = f"<p>From <code>{_e(m['_path'])}</code> (written {_e(m['_mtime'])}). RMS {_num(_mm(m.get('rms')))} mm, max {_num(_mm(m.get('max')))} mm"
    head += f"; rejected: {_e(', '.join(rej))}.</p>" if rej else ".</p>"
    pos, ang = m.get("position"), m.get("euler313")
    if isinstance(pos, list) and isinstance(ang, list) and len(pos) == 3 and len(ang) == 3:
        head += (f"<p>Measured posture: X = [{', '.join(_num(_mm(v), 6) for v in pos)}] mm, Euler 313 = [{', '.join(_num(v, 6) for v in ang)}] rad"
                 + (f" (1-sigma {', '.join(_num(v, 2) for v in m['std'])}, SI)" if isinstance(m.get("std"), list) else "") + ".</p>")
    reg = m.get("registration")
    if isinstance(reg, dict):
        head += f"<p>Tracker registered to the floor monuments: RMS {_num(_mm(reg.get('rms')))} mm, max {_num(_mm(reg.get('max')))} mm.</p>"
    return head + _table(["point", "residual (mm)", "normalised (sigma)", ""], rows, cls="residuals")


def _mm(v):
    return None if not isinstance(v, (int, float)) else 1e3 * v


_SERVO_KEYS = (("max_following_error", "max following error", "mm", 1e3), ("max_following_error_axis", "  on axis", "", None),
               ("max_internal_force", "max internal force", "N", 1.0), ("max_pose_error", "max wing position error", "mm", 1e3),
               ("max_contact_force_deviation_N", "max contact-force deviation from the plan", "N", 1.0),
               ("fault_at", "fault at", "s", 1.0), ("detected_at", "detected at", "s", 1.0), ("detection_reason", "  by", "", None),
               ("detection_target", "  on", "", None), ("stopped_at", "stopped at", "s", 1.0), ("final_state", "final state", "", None),
               ("cup_limit_broken", "cup limit broken", "", bool))


def _servo_html(sv, cell) -> str:
    if sv is None:
        return "<p class=muted>No servo simulation in the folder (servo.json / servo.csv).</p>"
    out = [f"<p>From <code>{_e(', '.join(sv['_paths']))}</code>" + (f" (written {_e(sv['_mtime'])})" if sv.get("_mtime") else "") + ".</p>"]
    s = sv.get("summary")
    if s is not None:
        if s.get("cell") not in (None, cell.name):
            out.append(f"<p class=broken>servo.json is of the cell {_e(s.get('cell'))}, not of {_e(cell.name)}: it was not run for this plan.</p>")
        faults = [f.get("spec") for f in s.get("faults") or [] if isinstance(f, dict)]
        out.append(f"<p>Faults injected: {_e(', '.join(map(str, faults))) if faults else 'none'}.</p>")
        rows = []
        for key, label, unit, f in _SERVO_KEYS:
            if key not in s:
                continue
            v = s[key]
            if f is bool:
                rows.append([(label, "l"), ("yes" if v else "no", "broken" if v else "ok")])
            elif f is None or not isinstance(v, (int, float)) or isinstance(v, bool):
                rows.append([(label, "l"), "–" if v is None else _e(v)])
            else:
                rows.append([(label, "l"), f"{_num(v * f)} {unit}"])
        out.append(_table(["quantity", "value"], rows, cls="servo"))
    return "".join(out)


def _fig_div(div_id: str) -> str:
    return f'<div id="{div_id}" class="fig"></div>'


_JS = """
(function(){
  // plotly.js rejects the promise of an animation that a newer one interrupts (Pause, or the
  // slider while playing) with no reason, and its own buttons and slider leave it uncaught:
  // that one rejection is expected; any other still reaches the console.
  window.addEventListener('unhandledrejection', function(e){ if (e.reason === undefined) e.preventDefault(); });
  var figs = JSON.parse(document.getElementById('wa-figures').textContent);
  var cfg = JSON.parse(document.getElementById('wa-config').textContent);
  var jobs = Object.keys(figs).map(function(id){
    var f = figs[id];
    return Plotly.newPlot(id, f.data, f.layout, cfg).then(function(gd){
      return f.frames ? Plotly.addFrames(gd, f.frames).then(function(){ return gd; }) : gd;
    });
  });
  window.wingalignReady = Promise.all(jobs).then(function(){ document.body.setAttribute('data-ready', '1'); });
})();
"""


def _json_script(el_id: str, obj) -> str:
    text = json.dumps(obj, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    return f'<script type="application/json" id="{el_id}">{text}</script>'


def build_report(run, *, folders=(), frames: int = 100, exaggerate: float = 1.0, check="auto", mesh="cell", progress=None, title=None) -> str:
    """The report page of ``run`` as one HTML string (self-contained, offline).

    folders: where to look for measurement.json, servo.json, servo.csv (first match).
    frames: animation frames of the 3D view. exaggerate: display factor on the motion
    (1 = true). check: "auto" (use wingalign.check.limits when installed), None (do not
    check) or a CheckResult. mesh: "cell" (read the cell's wing.mesh), None (draw no mesh)
    or a :class:`~wingalign.report.mesh.Mesh` in {M}, m. progress: optional callable(step: str)
    told of each step.
    """
    from plotly.offline import get_plotlyjs

    from wingalign.core.run import summary

    step = progress or (lambda _s: None)
    cell = run.cell
    step("reading the mesh and the folder's results")
    mesh = load_cell_mesh(cell) if isinstance(mesh, str) and mesh == "cell" else mesh
    measurement = read_measurement(folders)
    servo = read_servo(folders)
    step("checking limits")
    chk = run_checks(run) if check == "auto" else check
    rows = limit_rows(run)
    s = summary(run)
    step("building the 3D view")
    figs = {"wa-scene": rf.scene_figure(run, frames=frames, mesh=mesh, exaggerate=exaggerate)}
    step("building the per-axis plots")
    viol_by_q = {}
    if chk is not None:
        for v in chk.violations:
            viol_by_q.setdefault(str(v.get("quantity", "")), []).append(v)
    else:
        for r in rows:
            if r.broken:
                viol_by_q.setdefault(r.quantity, []).append({"positioner": r.positioner, "axis": r.axis, "time": r.time})
    aliases = {"displacement": ("stroke",), "speed": ("speed",), "force": ("force",), "torque": ("torque",)}
    for q in rf.QUANTITIES:
        viol = [v for a in aliases[q] for v in viol_by_q.get(a, [])]
        figs[f"wa-plot-{q}"] = rf.axis_figure(run, q, violations=viol)
    if servo is not None and servo.get("table") is not None:
        ev = {k: (servo.get("summary") or {}).get(k) for k in ("fault_at", "detected_at", "stopped_at")}
        figs["wa-plot-servo"] = rf.servo_figure(servo["table"], events={k.replace("_at", ""): v for k, v in ev.items() if isinstance(v, (int, float))})
    step("assembling the page")
    scene_meta = figs["wa-scene"].pop("meta")
    verdict, state = _verdict_html(chk, rows)
    prov = provenance(cell)
    prov_rows = [[(_e(k), "l"), ("<code>" + _e(v) + "</code>" if v else "none", "l")] for k, v in prov.items()]
    title = title or f"wingalign report: {cell.name}"
    mv = cell.move
    u0 = ", ".join(f"{v:.6g}" for v in run.U[0])
    uf = ", ".join(f"{v:.6g}" for v in run.U[-1])
    body = f"""
<header><h1>{_e(title)}</h1><p>{cell.n} positioners · move {mv.duration:g} s ({mv.profile}, path {_e(mv.path)}), {len(run.t)} samples ·
{_e(run.distribution)} force distribution</p>
<nav><a href="#scene-sec">3D view</a><a href="#plots-sec">plots</a><a href="#summary-sec">summary</a><a href="#measure-sec">measurement</a><a href="#servo-sec">servo</a><a href="#prov-sec">provenance</a></nav></header>
<main>
<section id="verdict-sec">{verdict}<p>U from [{u0}] to [{uf}] (m, m, m, rad, rad, rad; Euler 313).</p></section>
<section id="scene-sec"><h2>3D view</h2>{_fig_div("wa-scene")}
<p class=muted>Floor, the x rails, and each positioner's x carriage, y rail, y carriage, z cylinder and rod at their true positions
(b_i, yaw, joint coordinates); the wing as the polygon of its attachment points{" and its mesh" if scene_meta["mesh"] else ""}; {{F}} (solid) and {{M}} (dashed) axes.
{len(scene_meta["frame_times"])} frames of the {len(run.t)} samples. Drag to rotate; the slider and ▶ move everything along the planned motion.</p></section>
<section id="plots-sec"><h2>Per-axis plots</h2>
{"".join(_fig_div(f"wa-plot-{q}") for q in rf.QUANTITIES)}
<p class=muted>Dashed red: the cell's limits (the stroke relative to the start position); red crosses: the worst point of a broken limit.</p></section>
<section id="summary-sec"><h2>Summary</h2>
<h3>Peaks and limits</h3>{_limits_html(rows)}
<h3>Check</h3>{_check_html(chk)}
<h3>Contact and internal forces</h3>{_forces_html(run, s)}</section>
<section id="measure-sec"><h2>Measurement (laser-tracker fit)</h2>{_measurement_html(measurement)}</section>
<section id="servo-sec"><h2>Servo simulation</h2>{_servo_html(servo, cell)}{_fig_div("wa-plot-servo") if "wa-plot-servo" in figs else ""}</section>
<section id="prov-sec"><h2>Provenance</h2>{_table(["item", "value"], prov_rows, cls="provenance", left=2)}</section>
</main>"""
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="{_e(prov['tool'])}"><title>{_e(title)}</title><style>{_CSS}</style>
<script type="text/javascript">{get_plotlyjs()}</script></head>
<body data-state="{state}">{body}
{_json_script("wa-figures", to_plain(figs))}{_json_script("wa-config", _PLOTLY_CONFIG)}{_json_script("wa-meta", to_plain({"scene": scene_meta, "state": state}))}
<script type="text/javascript">{_JS}</script>
</body></html>
"""
    return page


def write_report(run, folder, *, out=None, progress=None, **options) -> Path:
    """Write ``folder/report.html`` for ``run``; returns its path.

    Other tools' results (measurement.json, servo.json, servo.csv) are looked for in
    ``folder`` and then in ``out`` (the final folder when ``folder`` is the temporary one
    of an atomic write). options: see :func:`build_report`.
    """
    folder = Path(folder)
    page = build_report(run, folders=(folder, out), progress=progress, **options)
    path = folder / REPORT_NAME
    if progress:
        progress("writing report.html")
    path.write_text(page, encoding="utf-8")
    return path


def add_report(run, folder, **context) -> Path:
    """Hook for commands that write a results folder (``simulate``, ``plan``): writes the report
    into ``folder`` (the atomic write's temporary folder). context: options of :func:`write_report`."""
    return write_report(run, folder, **context)
