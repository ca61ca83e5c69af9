"""The deviation picture of a session (plotly figure dicts, drawn by the page's plotly.js).

Where the wing is off: each target point drawn where the target posture puts it, and its
deviation vector e_k (recorded with the fit, :mod:`wingalign.session.tolerance`, cell
frame {F}) as an arrow from there, scaled up by a stated factor, on the wing's outline
(the convex hull of the target points), seen from above (x-y) and from the side (x-z);
and a bar per point of |e_k| against the tolerance. Both before the first move (the first
measurement) and after the last one (the last measurement).

Colour means out of tolerance (red), with a shape beside it (a cross instead of a dot, the
word "over" on the bar): never colour alone. Every point name is HTML-escaped before it
enters a figure (plotly renders a subset of HTML in its text).
"""
from __future__ import annotations

import html
import math

import numpy as np

__all__ = ["deviation_figures", "exaggeration", "target_points"]

GREY, DARK, RED = "#8a8f98", "#2b2f36", "#c00000"


def target_points(nominal_xyz, target) -> np.ndarray:
    """Where the target posture (6,) [X m, Euler 313 rad] puts the nominal points (K, 3)
    of {M}: (K, 3) m in {F}."""
    from wingalign.core.rotations import euler313_to_matrix

    t = np.asarray(target, dtype=float)
    return np.asarray(nominal_xyz, dtype=float) @ euler313_to_matrix(t[3:]).T + t[:3]


def exaggeration(span: float, largest: float, fraction: float = 0.15) -> float:
    """The arrows' scale factor: a round number (1, 2 or 5 times a power of ten) that
    draws the ``largest`` deviation (m) at most ``fraction`` of the outline's ``span`` (m)."""
    if not (largest > 0 and span > 0):
        return 1.0
    raw = fraction * span / largest
    p = 10.0 ** math.floor(math.log10(raw))
    return max(m * p for m in (1.0, 2.0, 5.0) if m * p <= raw)


def _hull(P2: np.ndarray) -> np.ndarray:
    """The closed outline (M+1, 2) of 2-D points (the convex hull; the points if degenerate)."""
    if len(P2) < 3:
        return np.vstack([P2, P2[:1]])
    from scipy.spatial import ConvexHull, QhullError

    try:
        v = ConvexHull(P2).vertices
    except QhullError:  # collinear in this view
        v = np.argsort(P2[:, 0])
    return np.vstack([P2[v], P2[v[:1]]])


def _sets(names, before: dict | None, after: dict | None) -> list:
    """[(label, {name: (3,) m}, dash)] of the measurements to draw."""
    out = []
    for label, vec in (("before the move", before), ("after the move", after)):
        if vec:
            out.append((label, {n: np.asarray(vec[n], dtype=float) for n in names if n in vec}))
    return out


def deviation_figures(names, nominal_xyz, target, tolerance: float, before: dict | None, after: dict | None) -> dict:
    """{"deviation-views": top and side views, "deviation-bars": the bars} as plotly dicts.

    names (K,); nominal_xyz (K, 3) m in {M}; target (6,); tolerance m; before / after:
    {name: (3,) m} deviation vectors in {F} (or None). {} without any vectors. Each
    measurement (before, after) is a row of the views with its own stated factor (a
    correction shrinks the deviations a thousandfold: one factor would hide the after);
    the views' layout.meta.scales lists them, row by row."""
    sets = _sets(list(names), before, after)
    if not sets:
        return {}
    P = target_points(nominal_xyz, target)
    idx = {n: i for i, n in enumerate(names)}
    span = float(np.max(np.ptp(P, axis=0))) if len(P) > 1 else 1.0
    scales = [exaggeration(span, max((float(np.linalg.norm(v)) for v in vec.values()), default=0.0)) for _, vec in sets]
    return {"deviation-views": _views(names, P, idx, sets, scales, tolerance),
            "deviation-bars": _bars(names, sets, tolerance)}


def _axis(row: int, col: int, n_cols: int = 2) -> str:
    k = (row - 1) * n_cols + col
    return "" if k == 1 else str(k)


def _views(names, P, idx, sets, scales, tol) -> dict:
    data, annotations, layout = [], [], {}
    rows = len(sets)
    for r, ((label, vec), scale) in enumerate(zip(sets, scales), start=1):
        color = GREY if label.startswith("before") else DARK
        for col, j in ((1, 1), (2, 2)):
            k = _axis(r, col)
            xa, ya = "x" + k, "y" + k
            H = _hull(P[:, [0, j]]) * 1e3
            data.append({"type": "scatter", "x": H[:, 0].tolist(), "y": H[:, 1].tolist(), "mode": "lines", "xaxis": xa,
                         "yaxis": ya, "line": {"color": GREY, "width": 1}, "name": "wing outline (target posture)",
                         "showlegend": r == 1 and col == 1, "hoverinfo": "skip", "legendgroup": "outline"})
            heads = []
            for n, e in vec.items():
                p = P[idx[n]]
                tail = np.array([p[0], p[j]]) * 1e3
                head = tail + scale * np.array([e[0], e[j]]) * 1e3
                over = float(np.linalg.norm(e)) > tol
                annotations.append({"x": float(head[0]), "y": float(head[1]), "ax": float(tail[0]), "ay": float(tail[1]),
                                    "xref": xa, "yref": ya, "axref": xa, "ayref": ya, "showarrow": True, "arrowhead": 2,
                                    "arrowwidth": 1.5, "arrowcolor": RED if over else color, "text": ""})
                heads.append((n, tail, e, over))
            data.append({"type": "scatter", "mode": "markers", "xaxis": xa, "yaxis": ya, "name": f"points, {label}",
                         "legendgroup": label, "showlegend": col == 1,
                         "x": [float(t[0]) for _, t, _, _ in heads], "y": [float(t[1]) for _, t, _, _ in heads],
                         "marker": {"color": [RED if o else color for *_, o in heads],
                                    "symbol": ["x" if o else "circle" for *_, o in heads], "size": 8},
                         "hovertext": [f"{html.escape(n)}: {np.linalg.norm(e) * 1e3:.3f} mm {label}"
                                       + (" (over the tolerance)" if o else "") for n, _, e, o in heads],
                         "hoverinfo": "text"})
            view = "top view (x-y)" if col == 1 else "side view (x-z)"
            layout["xaxis" + k] = {"title": {"text": "x (mm)"}, "anchor": ya}
            layout["yaxis" + k] = {"title": {"text": "y (mm)" if col == 1 else "z (mm)"}, "anchor": xa, "scaleanchor": xa}
            annotations.append({"text": f"{label}, {view}: arrows × {scale:g}", "xref": f"{xa} domain", "yref": f"{ya} domain",
                                "x": 0, "y": 1.04, "xanchor": "left", "yanchor": "bottom", "showarrow": False,
                                "font": {"size": 12}})
    text = "; ".join(f"{label} × {scale:g}" for (label, _), scale in zip(sets, scales))
    layout.update({"title": {"text": f"Deviation of every target point: arrows exaggerated ({text})", "font": {"size": 14}},
                   "grid": {"rows": rows, "columns": 2, "pattern": "independent", "ygap": 0.3},
                   "height": 330 * rows + 80, "annotations": annotations, "legend": {"orientation": "h", "y": -0.24 / rows},
                   "margin": {"l": 60, "r": 10, "t": 70, "b": 40}, "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff",
                   "meta": {"scales": scales, "labels": [label for label, _ in sets]}})
    return {"data": data, "layout": layout}


def _bars(names, sets, tol) -> dict:
    shown = [html.escape(n) for n in names]
    data, values = [], []
    for label, vec in sets:
        color = GREY if label.startswith("before") else DARK
        d = [float(np.linalg.norm(vec[n])) * 1e3 if n in vec else None for n in names]
        values += [v for v in d if v]
        data.append({"type": "bar", "name": label, "x": shown, "y": d,
                     "marker": {"color": [RED if v is not None and v > tol * 1e3 else color for v in d]},
                     "text": ["over" if v is not None and v > tol * 1e3 else "" for v in d], "textposition": "outside",
                     "hovertemplate": "%{x}: %{y:.3f} mm " + label + "<extra></extra>"})
    data.append({"type": "scatter", "mode": "lines", "name": f"tolerance {tol * 1e3:.3f} mm", "x": [shown[0], shown[-1]],
                 "y": [tol * 1e3, tol * 1e3], "line": {"color": RED, "dash": "dash", "width": 1.5}, "hoverinfo": "skip"})
    # deviations a thousandfold apart (before and after a correction) on one axis: a log scale, said so
    log = bool(values) and max(values + [tol * 1e3]) / min(values + [tol * 1e3]) > 50
    yaxis = {"title": {"text": "deviation (mm, log scale)" if log else "deviation (mm)"}}
    yaxis.update({"type": "log"} if log else {"rangemode": "tozero"})
    layout = {"title": {"text": "Deviation of every point against the tolerance", "font": {"size": 14}}, "barmode": "group",
              "xaxis": {"title": {"text": "point"}, "type": "category"}, "yaxis": yaxis,
              "legend": {"orientation": "h", "y": -0.3}, "margin": {"l": 60, "r": 10, "t": 40, "b": 60},
              "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff"}
    return {"data": data, "layout": layout}
