"""A cell's history as figures (plotly dicts): the individuals chart of the deviation each
session left (centre line, control limits mean +- 2.66 MR-bar, points breaking a
Western Electric rule marked red with a cross and the rule named), and beside it the
moves and the tracker uses of every session. Input: :func:`wingalign.session.query.trend`.
"""
from __future__ import annotations

import html

__all__ = ["trend_figures"]

RED, DARK, GREY = "#c00000", "#2b2f36", "#8a8f98"


def _hline(y: float, dash: str, color: str) -> dict:
    return {"type": "line", "xref": "x domain", "x0": 0, "x1": 1, "yref": "y", "y0": y, "y1": y,
            "line": {"color": color, "dash": dash, "width": 1.2}}


def trend_figures(t: dict) -> dict:
    """{"trend-chart", "trend-counts"} of a trend (SI inside; mm shown). {} without sessions."""
    from wingalign.metrology.spc import RULE_TEXT

    rows = t["sessions"]
    if not rows:
        return {}
    x = [f"#{r['id']}" + (" (virtual)" if r["virtual"] else "") for r in rows]
    y = [r["deviation_after"] * 1e3 for r in rows]
    flagged = [bool(r["rules"]) for r in rows]
    hover = [f"session {r['id']}, ended {html.escape(str(r['ended']))}: {v:.3f} mm"
             + ("; " + "; ".join(RULE_TEXT[k] for k in r["rules"]) if r["rules"] else "") for r, v in zip(rows, y)]
    data = [{"type": "scatter", "mode": "lines+markers", "name": "deviation after alignment (mm)", "x": x, "y": y,
             "line": {"color": GREY, "width": 1}, "hovertext": hover, "hoverinfo": "text",
             "marker": {"color": [RED if f else DARK for f in flagged], "symbol": ["x" if f else "circle" for f in flagged],
                        "size": [11 if f else 7 for f in flagged]}}]
    lim = t["limits"]
    shapes, notes = [], []
    for key, label, dash, color in (("center", "centre line", "solid", DARK), ("ucl", "UCL", "dash", RED), ("lcl", "LCL", "dash", RED)):
        v = lim.get(key)
        if v is None:
            continue
        shapes.append(_hline(v * 1e3, dash, color))
        notes.append({"text": f"{label} {v * 1e3:.3f} mm", "xref": "x domain", "x": 1, "y": v * 1e3, "yref": "y",
                      "xanchor": "left", "showarrow": False, "font": {"size": 11, "color": color}})
        data.append({"type": "scatter", "mode": "lines", "x": [None], "y": [None], "name": label + (" (mean)" if key == "center" else
                     " / LCL: mean ± 2.66 × average moving range" if key == "ucl" else ""),
                     "line": {"color": color, "dash": dash}, "showlegend": key != "lcl", "hoverinfo": "skip"})
    if any(flagged):
        data.append({"type": "scatter", "mode": "markers", "x": [None], "y": [None], "name": "breaks a Western Electric rule",
                     "marker": {"color": RED, "symbol": "x", "size": 11}})
    chart = {"data": data, "layout": {
        "title": {"text": f"{html.escape(t['cell'])}: deviation after alignment, one point per session", "font": {"size": 14}},
        "xaxis": {"title": {"text": "session (in the order they ended)"}, "type": "category"},
        "yaxis": {"title": {"text": "largest deviation after alignment (mm)"}, "rangemode": "tozero"},
        "shapes": shapes, "annotations": notes, "legend": {"orientation": "h", "y": -0.3},
        "margin": {"l": 60, "r": 110, "t": 40, "b": 60}, "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff"}}
    counts = {"data": [{"type": "bar", "name": "moves", "x": x, "y": [r["moves"] for r in rows], "marker": {"color": DARK}},
                       {"type": "bar", "name": "tracker uses (measurements)", "x": x, "y": [r["measurements"] for r in rows],
                        "marker": {"color": GREY}}],
              "layout": {"title": {"text": "moves and tracker uses per session", "font": {"size": 14}}, "barmode": "group",
                         "xaxis": {"title": {"text": "session"}, "type": "category"}, "yaxis": {"title": {"text": "count"}, "dtick": 1},
                         "legend": {"orientation": "h", "y": -0.3}, "margin": {"l": 60, "r": 10, "t": 40, "b": 60},
                         "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff"}}
    return {"trend-chart": chart, "trend-counts": counts}
