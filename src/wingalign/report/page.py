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

The page is assembled here from :mod:`~wingalign.report.inputs` (what is read besides the
run), :mod:`~wingalign.report.limit_table` (peaks against limits, the checks' verdict) and
:mod:`~wingalign.report.markup` (the markup).

Never imported by the math modules.
"""
from __future__ import annotations

from pathlib import Path

from wingalign.io.jsonplain import to_plain
from wingalign.report import figures as rf
from wingalign.report.markup import posture_text
from wingalign.report.markup import (
    _CSS,
    _JS,
    _check_html,
    _e,
    _fig_div,
    _forces_html,
    _json_script,
    _limits_html,
    _measurement_html,
    _servo_html,
    _table,
    _verdict_html,
)
from wingalign.report.inputs import ReportError, load_cell_mesh, provenance, read_measurement, read_servo, run_checks
from wingalign.report.limit_table import LimitRow, limit_rows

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


def build_report(run, *, folders=(), frames: int = 100, exaggerate: float = 1.0, check="auto", mesh="cell", progress=None, title=None,
                 verdict=None, cite_as=None) -> str:
    """The report page of ``run`` as one HTML string (self-contained, offline).

    folders: where to look for measurement.json, servo.json, servo.csv (first match).
    frames: animation frames of the 3D view. exaggerate: display factor on the motion
    (1 = true). check: "auto" (use wingalign.check.limits when installed), None (do not
    check) or a CheckResult. mesh: "cell" (read the cell's wing.mesh), None (draw no mesh)
    or a :class:`~wingalign.report.mesh.Mesh` in {M}, m. progress: optional callable(step: str)
    told of each step. verdict: the command's :class:`~wingalign.check.verdict.Verdict`
    (the page's top verdict; default: from the check alone). cite_as: the folder to name
    instead of ``folders[0]`` (the final folder of an atomic write, not its temporary one).
    """
    from plotly.offline import get_plotlyjs

    from wingalign.core.run import summary

    step = progress or (lambda _s: None)
    cell = run.cell
    step("reading the mesh and the folder's results")
    mesh = load_cell_mesh(cell) if isinstance(mesh, str) and mesh == "cell" else mesh
    measurement = read_measurement(folders)
    servo = read_servo(folders)
    if cite_as is not None and folders:
        def fix(p):
            return p.replace(str(folders[0]), str(cite_as), 1)

        if measurement:
            measurement["_path"] = fix(measurement["_path"])
        if servo:
            servo["_paths"] = [fix(p) for p in servo["_paths"]]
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
    verdict, state = _verdict_html(chk, rows, verdict)
    prov = provenance(cell)
    prov_rows = [[(_e(k), "l"), ("<code>" + _e(v) + "</code>" if v else "none", "l")] for k, v in prov.items()]
    title = title or f"wingalign report: {cell.name}"
    mv = cell.move
    u0, uf = posture_text(run.U[0]), posture_text(run.U[-1])
    body = f"""
<header><h1>{_e(title)}</h1><p>{cell.n} positioners · move {mv.duration:g} s ({mv.profile}, path {_e(mv.path)}), {len(run.t)} samples ·
{_e(run.distribution)} force distribution</p>
<nav><a href="#scene-sec">3D view</a><a href="#plots-sec">plots</a><a href="#summary-sec">summary</a><a href="#measure-sec">measurement</a><a href="#servo-sec">servo</a><a href="#prov-sec">provenance</a></nav></header>
<main>
<section id="verdict-sec">{verdict}<p>The wing from {_e(u0)} to {_e(uf)} (orientation about the cell's x, y, z).</p></section>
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

    Other tools' results (measurement.json, servo.json, servo.csv) are read from
    ``folder`` only (this run's files: a results folder is one run); the page names them
    in ``out`` (the final folder when ``folder`` is the temporary one of an atomic write).
    options: see :func:`build_report`.
    """
    folder = Path(folder)
    page = build_report(run, folders=(folder,), progress=progress, cite_as=out, **options)
    path = folder / REPORT_NAME
    if progress:
        progress("writing report.html")
    path.write_text(page, encoding="utf-8")
    return path


def add_report(run, folder, **context) -> Path:
    """Hook for commands that write a results folder (``simulate``, ``plan``): writes the report
    into ``folder`` (the atomic write's temporary folder). context: options of :func:`write_report`."""
    return write_report(run, folder, **context)
