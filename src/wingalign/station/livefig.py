"""The live move panel's figures (plotly layouts the page's script fills) and the recorded
history that fills them after the move (or after a reload).

Two figures: the axes, one small plot per axis with its own scale, each the displacement
from its start (mm) on the scale of the planned move, its stroke limits drawn as dashed
lines (in view where near, written at the edge with their value where off the scale:
:mod:`wingalign.report.ranges`; a 7 mm move stays readable; the distance to the stroke
limits is written in each title);
and the safety signals against their limits: the largest following error (µm) with the
controller's limit, the internal force (N) with the supervisor's limit, and the least cup
margin (N, against 0: a cup lets go below it), the last two estimated from each sample's
torques by the link's supervision (:mod:`wingalign.execute.supervision`).

``panel(cell, start)`` gives the layouts and limits (SI, also in the shown units);
``recorded(feedback table, axes)`` the series of a recorded execution, ``backlog(samples)``
those of a move running now (its feed in the server's memory): the same dict, so the
script draws the history the same way whatever its source.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["panel", "recorded", "backlog", "axis_names", "start_vector", "first_joints", "MAX_POINTS"]

MAX_POINTS = 600  # samples of a history sent with the page
RED, DARK = "#c00000", "#2b2f36"


def _limit_line(yref: str, xref: str, y: float) -> dict:
    return {"type": "line", "xref": f"{xref} domain", "x0": 0, "x1": 1, "yref": yref, "y0": y, "y1": y,
            "line": {"color": RED, "dash": "dash", "width": 1.2}}


def axis_names(cell) -> list:
    """The cell's axes as the controller names them: P1.x, P1.y, ... (3N,)."""
    return [f"{n}.{a}" for n in cell.names for a in "xyz"]


def start_vector(axes, start_joint: dict | None) -> np.ndarray:
    """{axis: m} -> (3N,) m in the order of ``axes`` (NaN where unknown)."""
    return np.array([math.nan if (start_joint or {}).get(a) is None else float(start_joint[a]) for a in axes], dtype=float)


def first_joints(table, axes) -> dict | None:
    """The joints of a recorded feedback table's first sample, {axis: m} (None if empty)."""
    if table.num_rows == 0:
        return None
    return {a: float(table.column(f"act_pos_{j}")[0].as_py()) for j, a in enumerate(axes)}


def _stroke_layout(layout: dict, k: str, lo, hi, planned_mm, floor_mm: float = 0.5) -> list:
    """Axis k's range and stroke-limit lines (displacement from the start, mm): the range of
    the planned displacement (0 to its end) by :func:`wingalign.report.ranges.readable_range`,
    the stroke limits drawn as dashed lines where near, written at the edge where off the
    scale. Returns the plotted range [lo, hi] mm."""
    from wingalign.report.ranges import off_scale_note, readable_range

    d = 0.0 if planned_mm is None or not math.isfinite(planned_mm) else float(planned_mm)
    rng, off = readable_range(min(0.0, d), max(0.0, d), (lo, hi), floor=floor_mm)
    layout[f"yaxis{k}"]["range"] = rng
    for b, what in ((lo, "lower stroke limit"), (hi, "upper stroke limit")):
        if b is None:
            continue
        layout["shapes"].append(_limit_line(f"y{k}", f"x{k}", b))
        if b in off:
            up = b > rng[1]
            layout["annotations"].append({"text": off_scale_note(b, rng, what, "mm"), "xref": f"x{k} domain", "yref": f"y{k} domain",
                                          "x": 1, "y": 1 if up else 0, "xanchor": "right", "yanchor": "top" if up else "bottom",
                                          "showarrow": False, "font": {"size": 10, "color": RED}})
    return rng


def panel(cell, start_joint: dict | None, planned_end: dict | None = None) -> dict:
    """{"axes": names (3N,), "limits": {"stroke_mm": {axis: [lo, hi] mm from the start},
    "following_error_um", "internal_force_n", "cup_margin_n" (0: a cup lets go below it)},
    "ranges_mm": {axis: [lo, hi]} the plotted range of each axis, "layout_axes",
    "layout_safety", "traces_safety"}. planned_end: {axis: m} where the plan ends the axes
    (its range sets each axis's scale; None: the stroke limits' neighbourhood of 0)."""
    from wingalign.servo.supervisor import internal_force_limit

    axes = axis_names(cell)
    stroke = np.asarray(cell.limits.stroke, dtype=float).reshape(-1, 2)
    start = start_vector(axes, start_joint)
    end = start_vector(axes, planned_end)
    rel = {a: [None if not np.isfinite(v) else float(v) for v in (stroke[i] - start[i]) * 1e3] for i, a in enumerate(axes)}
    ferr = float(cell.servo.max_following_error) * 1e6
    force = float(internal_force_limit(cell))
    n = len(axes)
    cols = 3
    rows = math.ceil(n / cols)
    layout = {"grid": {"rows": rows, "columns": cols, "pattern": "independent", "xgap": 0.12, "ygap": 0.35},
              "showlegend": True, "legend": {"orientation": "h", "x": 0, "y": 1.0, "yanchor": "bottom", "yref": "container"},
              "margin": {"l": 55, "r": 10, "t": 50, "b": 35}, "height": 170 * rows + 60,
              "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff", "annotations": [], "shapes": []}
    ranges = {}
    for i, a in enumerate(axes):
        k = "" if i == 0 else str(i + 1)
        layout[f"xaxis{k}"] = {"title": {"text": "t (s)", "standoff": 2}, "anchor": f"y{k}"}
        layout[f"yaxis{k}"] = {"title": {"text": "mm"}, "anchor": f"x{k}", "zeroline": True}
        lo, hi = rel[a]
        planned_mm = (end[i] - start[i]) * 1e3 if np.isfinite(end[i]) and np.isfinite(start[i]) else None
        ranges[a] = _stroke_layout(layout, k, lo, hi, planned_mm)
        room = ", ".join(t for t in ((f"{-lo:.0f} mm to the lower stroke limit" if lo is not None else ""),
                                     (f"{hi:.0f} mm to the upper" if hi is not None else "")) if t)
        layout["annotations"].append({"text": f"{a}: displacement from start" + (f"<br><sub>{room}</sub>" if room else ""),
                                      "xref": f"x{k} domain", "yref": f"y{k} domain", "x": 0, "y": 1.02, "xanchor": "left",
                                      "yanchor": "bottom", "showarrow": False, "font": {"size": 11}})
    safety = {"grid": {"rows": 1, "columns": 3, "pattern": "independent", "xgap": 0.1},
              "margin": {"l": 60, "r": 10, "t": 40, "b": 40}, "height": 280, "legend": {"orientation": "h", "y": 1.12, "x": 0},
              "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff",
              "xaxis": {"title": {"text": "t (s)"}, "anchor": "y"}, "yaxis": {"title": {"text": "largest following error (µm)"},
                                                                             "anchor": "x", "range": [0, 1.1 * ferr]},
              "xaxis2": {"title": {"text": "t (s)"}, "anchor": "y2"}, "yaxis2": {"title": {"text": "internal force (N)"},
                                                                                "anchor": "x2", "range": [0, 1.1 * force]},
              "xaxis3": {"title": {"text": "t (s)"}, "anchor": "y3"}, "yaxis3": {"title": {"text": "least cup margin (N)"},
                                                                                "anchor": "x3", "range": [-0.1 * force, force]},
              "shapes": [_limit_line("y", "x", ferr), _limit_line("y2", "x2", force), _limit_line("y3", "x3", 0.0)],
              "annotations": [
                  {"text": f"limit {ferr:.0f} µm", "xref": "x domain", "yref": "y", "x": 1, "y": ferr, "xanchor": "right",
                   "yanchor": "bottom", "showarrow": False, "font": {"color": RED, "size": 11}},
                  {"text": f"limit {force:.0f} N", "xref": "x2 domain", "yref": "y2", "x": 1, "y": force, "xanchor": "right",
                   "yanchor": "bottom", "showarrow": False, "font": {"color": RED, "size": 11}},
                  {"text": "limit 0 N (a cup lets go below)", "xref": "x3 domain", "yref": "y3", "x": 1, "y": 0.0, "xanchor": "right",
                   "yanchor": "bottom", "showarrow": False, "font": {"color": RED, "size": 11}}]}
    axis_traces = [{"name": f"{a} (mm from start)", "line": {"color": DARK, "width": 1.5}, "showlegend": i == 0,
                    "legendgroup": "disp"} for i, a in enumerate(axes)]
    if axis_traces:
        axis_traces[0]["name"] = "axis displacement from the start (mm)"
    return {"axes": axes, "start_m": [None if not np.isfinite(v) else float(v) for v in start],
            "limits": {"stroke_mm": rel, "following_error_um": ferr, "internal_force_n": force, "cup_margin_n": 0.0},
            "ranges_mm": ranges, "layout_axes": layout, "layout_safety": safety, "traces_axes": axis_traces,
            "trace_stroke_legend": {"name": "stroke limit (dashed)", "line": {"color": RED, "dash": "dash"}},
            "traces_safety": [{"name": "largest following error (µm)", "xaxis": "x", "yaxis": "y", "line": {"color": DARK}},
                              {"name": "internal force (N)", "xaxis": "x2", "yaxis": "y2", "line": {"color": DARK}},
                              {"name": "least cup margin (N)", "xaxis": "x3", "yaxis": "y3", "line": {"color": DARK, "dash": "dot"}},
                              {"name": "limit (dashed)", "xaxis": "x", "yaxis": "y", "line": {"color": RED, "dash": "dash"}}]}


def _thin(n: int) -> np.ndarray:
    return np.unique(np.linspace(0, n - 1, min(n, MAX_POINTS)).round().astype(int)) if n else np.zeros(0, int)


def _series(t, joint, ferr, force, start=None, cup=None) -> dict:
    """t (K,) s; joint (K, 3N) m; ferr (K, 3N) m; force (K,) N; cup (K,) N the least cup
    margin (None: not known); start (3N,) m the joints at the move's start (None or NaN:
    the first sample) -> the page's history (mm from the start, µm, N), thinned to MAX_POINTS."""
    t, joint, ferr, force = (np.asarray(a, dtype=float) for a in (t, joint, ferr, force))
    cup = np.full(t.shape, np.nan) if cup is None else np.asarray(cup, dtype=float)
    if t.size == 0:
        return {"t": [], "disp_mm": [], "ferr_um": [], "force_n": [], "cup_n": []}
    keep = _thin(t.size)
    clean = lambda a: [None if not np.isfinite(v) else round(float(v), 4) for v in a]  # noqa: E731
    s0 = joint[0] if start is None else np.where(np.isfinite(np.asarray(start, float)), np.asarray(start, float), joint[0])
    disp = (joint - s0) * 1e3
    return {"t": clean(t[keep]), "disp_mm": [clean(disp[keep, j]) for j in range(disp.shape[1])],
            "ferr_um": clean(np.nanmax(np.abs(ferr[keep]), axis=1) * 1e6) if ferr.size else [],
            "force_n": clean(force[keep]), "cup_n": clean(_least_kept(cup, keep))}


def _least_kept(v, keep):
    """The least of ``v`` over each thinned sample's stretch (a thinned cup margin never
    hides the least one): (len(keep),)."""
    if v.size == 0 or keep.size == v.size:
        return v[keep]
    edges = np.append(keep, v.size)
    out = np.full(keep.size, np.nan)
    for j in range(keep.size):
        seg = v[edges[j]:max(edges[j + 1], edges[j] + 1)]
        if np.isfinite(seg).any():
            out[j] = np.nanmin(seg)
    return out


def recorded(table, n_axes: int, start=None) -> dict:
    """The history of a recorded execution from its feedback table (pyarrow Table of
    :func:`wingalign.session.recorder.feedback_parquet`: t, act_pos_j, following_error_j,
    internal_force, cup_margin; the last two absent from older records: NaN)."""
    cols = set(table.column_names)
    col = lambda k: np.asarray(table.column(k).to_numpy(zero_copy_only=False), dtype=float)  # noqa: E731
    t = col("t")
    joint = np.stack([col(f"act_pos_{j}") for j in range(n_axes)], axis=1)
    ferr = np.stack([col(f"following_error_{j}") for j in range(n_axes)], axis=1)
    force = col("internal_force") if "internal_force" in cols else np.full(t.shape, np.nan)
    cup = col("cup_margin") if "cup_margin" in cols else np.full(t.shape, np.nan)
    return _series(t, joint, ferr, force, start, cup)


def backlog(samples: list, axes, start=None) -> dict:
    """The history of a move running now, from its feed (live stream samples)."""
    if not samples:
        return _series([], [], [], [])
    val = lambda d, a: math.nan if d.get(a) is None else d[a]  # noqa: E731
    t = [s["t"] for s in samples]
    joint = [[val(s["joint"], a) for a in axes] for s in samples]
    ferr = [[val(s["following_error"], a) for a in axes] for s in samples]
    force = [math.nan if s.get("internal_force") is None else s["internal_force"] for s in samples]
    cup = [math.nan if s.get("cup_margin") is None else s["cup_margin"] for s in samples]
    return _series(t, joint, ferr, force, start, cup)
