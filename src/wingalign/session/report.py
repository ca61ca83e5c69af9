"""The HTML report of one session (``wingalign sessions export``): self-contained, no scripts.

Sections: the session (cell, operator, outcome, tolerance), the iterations (largest
deviation before the move, verdict, confidence, plan verdict, execution), the deviation
of every target point before and after each move, the plans (hash, parameters,
violations, approver), the executions (commands, state changes, stop reasons), the
problems and the audit events. Every recorded text is escaped.
"""
from __future__ import annotations

import html
import math

__all__ = ["session_page"]


def _e(x) -> str:
    return html.escape("" if x is None else str(x), quote=True)


def _mm(x, digits=4) -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x * 1e3:.{digits}f}"


def _table(head, rows) -> str:
    h = "".join(f"<th>{_e(c)}</th>" for c in head)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>"


def _chart(its) -> str:
    """An inline SVG of the largest deviation (mm) per iteration, log scale."""
    vals = [(it["number"], it["deviation_max"]) for it in its if it.get("deviation_max")]
    if not vals:
        return ""
    W, H, pad = 480, 200, 40
    lo = math.log10(min(v for _, v in vals)) - 0.2
    hi = math.log10(max(v for _, v in vals)) + 0.2
    n0, n1 = vals[0][0], max(vals[-1][0], vals[0][0] + 1)
    def xy(n, v):
        x = pad + (W - 2 * pad) * (n - n0) / (n1 - n0)
        y = H - pad - (H - 2 * pad) * (math.log10(v) - lo) / (hi - lo)
        return x, y
    pts = " ".join(f"{x:.1f},{y:.1f}" for x, y in (xy(n, v) for n, v in vals))
    dots = "".join(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3"><title>iteration {n}: {_mm(v)} mm</title></circle>'
                   for (n, v), (x, y) in zip(vals, (xy(n, v) for n, v in vals)))
    return (f'<svg width="{W}" height="{H}" role="img" aria-label="largest deviation per iteration">'
            f'<polyline fill="none" stroke="#1f77b4" stroke-width="2" points="{pts}"/>{dots}'
            f'<text x="{pad}" y="15">largest deviation (mm, log scale) per iteration</text></svg>')


def _angle(v) -> str:
    from wingalign.model.display import format_angle

    return format_angle(v)


def _iterations(its) -> str:
    from wingalign.model.display import angle_unit, format_angle

    rows = [[_e(it["number"]), _mm(it["deviation_max"]), _e("-" if it["angle_deviation"] is None else format_angle(it["angle_deviation"], with_unit=False)),
             _e("-" if it["confidence"] is None else f"{it['confidence']:.3f}"), _e(it["in_tolerance"]), _e(it["plan_verdict"] or "-"),
             _e("-" if it["execution_completed"] is None else it["execution_completed"]), _e(it["step"])] for it in its]
    return _table(["iteration", "largest deviation (mm)", f"angle ({angle_unit()})", "confidence", "in tolerance", "plan", "executed", "step"], rows)


def _deviations(its) -> str:
    out = []
    for a, b in zip(its, its[1:] + [None]):
        fa = a["fits"][-1] if a["fits"] else None
        if fa is None or not a["executions"]:
            continue
        fb = b["fits"][-1] if b is not None and b["fits"] else None
        rows = [[_e(n), _mm(d), _mm(None if fb is None else fb["deviations"].get(n))] for n, d in fa["deviations"].items()]
        out.append(f"<h3>move of iteration {_e(a['number'])}</h3>" + _table(["point", "before (mm)", "after (mm)"], rows))
    return "".join(out) or "<p>no moves</p>"


def _plans(its) -> str:
    rows = []
    for it in its:
        for p in it["plans"]:
            d = p.get("decision") or {}
            if d:  # the one verdict's reasons (wingalign.check.verdict), or what a go checked
                viol = "; ".join(d.get("reasons") or []) or f"{', '.join(d.get('checked') or [])} checked, all passed"
            else:  # a plan recorded before migration 0003
                viol = "; ".join(f"{v['positioner']} {v['axis']} {v['quantity']} {v['worst']:.4g} {v['unit']} (limit {v['limit']:.4g})"
                                 for v in p["violations"]) or "none"
            rows.append([_e(it["number"]), _e(p["verdict"]), f"<code>{_e(p['plan_hash'][:16])}</code>",
                         _e(f"{p['parameters'].get('duration')} s, {p['parameters'].get('path')}, {p['parameters'].get('distribution')}"),
                         _e(viol), _e(p["approved_by"] or "-"), _e(p["approved_at"] or "-")])
    return _table(["iteration", "verdict", "set-point hash", "parameters", "reasons", "approved by", "at"], rows)


def _executions(its) -> str:
    out = []
    for it in its:
        for x in it["executions"]:
            cmds = ", ".join(f"{c['name']} (t={c['controller_time']})" for c in x["commands"]) or "-"
            states = " → ".join(c["to"] for c in x["state_changes"]) or "-"
            out.append([_e(it["number"]), _e(x["controller"]), _e(x["completed"]), _e(x["stop_reason"] or "-"),
                        _e(x["link_lost_at"] if x["link_lost_at"] is not None else "-"), _mm(x["max_following_error"]),
                        _e(cmds), _e(states)])
    return _table(["iteration", "controller", "completed", "stop reason", "link lost at (s)", "max following error (mm)",
                   "commands", "states"], out)


def session_page(d: dict) -> str:
    """The report of :func:`wingalign.session.query.show_session`'s dict, as HTML text."""
    its = d["iterations"]
    tol = d["tolerance"] or {}
    head = _table(["", ""], [[_e(k), _e(v)] for k, v in (
        ("session", d["id"]), ("cell", f"{d['cell']} ({d['cell_source']}, SHA-256 {d['cell_sha256']})"),
        ("software", d["software_version"]), ("operator", d["operator"]), ("started", d["started"]), ("ended", d["ended"]),
        ("outcome", d["outcome"]), ("reason", d["stop_reason"] or "-"),
        ("tolerance", f"{_mm(tol.get('position'))} mm on every target point"
                      + (f", {_angle(tol['angle'])}" if tol.get("angle") else "") + f", confidence {tol.get('confidence')}"),
        ("tracker", d["tracker"]), ("controller", d["controller"]), ("resumed", d["resumed"]))])
    probs = _table(["at", "kind", "message"], [[_e(p["at"]), _e(p["kind"]), _e(p["message"])] for p in d["problems"]])
    events = _table(["at", "actor", "kind", "detail"], [[_e(e["at"]), _e(e["actor"]), _e(e["kind"]), _e(e["detail"])] for e in d["events"]])
    style = ("body{font-family:sans-serif;margin:2em;max-width:75em}table{border-collapse:collapse;margin:1em 0}"
             "td,th{border:1px solid #ccc;padding:.25em .5em;text-align:right}th{background:#eee}")
    return (f"<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Alignment session {_e(d['id'])}: "
            f"{_e(d['cell'])}</title><style>{style}</style></head><body>"
            f"<h1>Alignment session {_e(d['id'])}: {_e(d['outcome'])}</h1>{head}"
            f"<h2>Iterations</h2>{_chart(its)}{_iterations(its)}"
            f"<h2>Deviation of the target points before and after each move</h2>{_deviations(its)}"
            f"<h2>Plans</h2>{_plans(its)}<h2>Executions</h2>{_executions(its)}"
            f"<h2>Problems</h2>{probs}<h2>Audit events</h2>{events}</body></html>")
