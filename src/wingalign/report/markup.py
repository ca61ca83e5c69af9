"""The HTML pieces of the report page: styles, escaped tables, the sections' markup.

Every value that comes from a user (cell and positioner names, file paths, notes) goes
through :func:`_e` (HTML escaping) before it reaches the page.
"""
from __future__ import annotations

import html
import json

import numpy as np

from wingalign.check.limits import broken
from wingalign.report.limit_table import LIMITED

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


def _shown(v, unit, digits) -> str:
    """A value in display ``unit`` as the report shows it (model.display: 0 below its resolution)."""
    from wingalign.model.display import format_display as fd

    if isinstance(v, (tuple, list)):  # a joint range
        return " … ".join(_shown(a, unit, digits) for a in v)
    return fd(float(v), unit, digits)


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


def _verdict_of(verdict) -> tuple[str, str]:
    """(html, state) of a :class:`wingalign.check.verdict.Verdict`: the command's own verdict."""
    state = "feasible" if verdict.go else ("unchecked" if not verdict.checked else "broken")
    word = "GO" if verdict.go else verdict.label
    reasons = verdict.reasons
    body = ("" if len(reasons) < 2 else "<ul class=reasons>" + "".join(f"<li>{_e(r)}</li>" for r in reasons[:30])
            + (f"<li>… and {len(reasons) - 30} more</li>" if len(reasons) > 30 else "") + "</ul>")
    checked = ", ".join(verdict.checked) or "nothing"
    return (f'<div id="verdict" class="verdict {state}" data-state="{state}" data-exit="{int(verdict.exit_code)}">{_e(word)}: '
            f'{_e(verdict.headline().partition(": ")[2])}</div><p class=muted>checked: {_e(checked)}</p>{body}', state)


def _verdict_html(check, rows, verdict=None) -> tuple[str, str]:
    """(html, state) with state 'feasible', 'broken' or 'unchecked'; the command's verdict when given."""
    if verdict is not None:
        return _verdict_of(verdict)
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
    order = ("stroke",) + tuple(LIMITED)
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
            cells.append((f'<span {attrs}>{_e(_shown(r.value, r.unit, 4)) if r.value is not None else _num(None)}</span>', cls))
            cells.append((lim + mark, cls))
        out.append(cells)
    head = ["axis"]
    for q in order:
        unit = "mm" if q == "stroke" else LIMITED[q][2]
        head += ["joint range (mm)" if q == "stroke" else f"peak {q} ({unit})", "stroke (margin)" if q == "stroke" else "limit (margin)"]
    return _table(head, out, cls="limits", left=1)


def posture_text(U) -> str:
    """A posture (6,) (m, rad, Euler 313) as people read it, plain text (escape it for HTML):
    "X [50.0000, 60.0000, -35.0000] mm, rx -1.26011, ry 0.03151, rz 1.71853 deg" (the
    orientation about the cell's axes, in the angle display unit: model.display). The
    report and the station show postures with it."""
    from wingalign.core.rotations import euler313_to_matrix, matrix_to_rxyz
    from wingalign.model.display import format_angles, format_mm

    U = np.asarray(U, dtype=float)
    return f"X {format_mm(U[:3])}, {format_angles(matrix_to_rxyz(euler313_to_matrix(U[3:])))}"


def _si(v, unit) -> str:
    """A value of the check (SI) in display units (model.display: the terminal's)."""
    from wingalign.model.display import display_unit

    if not isinstance(v, (int, float)) or isinstance(v, bool):
        return _e(v)
    u, f = display_unit(unit)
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
                    cls = "broken" if isinstance(m, (int, float)) and broken(m / 100.0) else ""  # margin_pct: the checks' rule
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
    from wingalign.model.display import format_si

    cell = run.cell
    rows = []
    for i, name in enumerate(cell.names):
        p = s["positioners"][name]
        f0 = run.contact_force[0, i]
        rows.append([_e(name), *(f"{v:.2f}" for v in f0), f"{p['peak_contact_force_N']:.2f}", f"{p['peak_contact_force_time_s']:.3f}"])
    tab = _table(["positioner", "f_x at t=0 (N)", "f_y at t=0 (N)", "f_z at t=0 (N)", "peak |f| (N)", "at t (s)"], rows, cls="contact")
    return (tab + f"<p>Peak internal force (the null-space part of the contact forces, {run.distribution} distribution): "
            f"<b id=internal>{_e(format_si(s['peak_internal_force_N'], 'N', 4))}</b> at t = {s['peak_internal_force_time_s']:.3f} s. "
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
        from wingalign.core.rotations import euler313_to_matrix, matrix_to_rxyz
        from wingalign.model.display import format_angles, format_mm

        std = m.get("std") if isinstance(m.get("std"), list) and len(m["std"]) == 6 else None
        rxyz = matrix_to_rxyz(euler313_to_matrix(np.asarray(ang, dtype=float)))  # what people read: about the cell's axes
        head += (f"<p>Measured posture: X = {_e(format_mm(pos))}, orientation about the cell's x, y, z: {_e(format_angles(rxyz))}"
                 + (f" (1-sigma {_e(format_mm(std[:3]))}; {_e(format_angles(std[3:]))})" if std else "") + ".</p>")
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
    from wingalign.report.escape import script_json

    text = script_json(obj)  # a name holding </script> or <!-- cannot end or derail the element
    return f'<script type="application/json" id="{el_id}">{text}</script>'
