"""The live move panel's figures (plotly layouts the page's script fills) and the recorded
history that fills them after the move (or after a reload).

Two figures: the axes, one small plot per axis with its own scale, each the displacement
from its start (mm) with its stroke limits drawn where they fall inside the plotted range
(a 7 mm move stays readable; the distance to the stroke limits is written in each title);
and the safety signals against their limits: the largest following error (µm) with the
controller's limit, the internal force (N) with the supervisor's limit. The least cup
margin (N, against 0: a cup lets go below it) comes with the execution record.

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


def panel(cell, start_joint: dict | None) -> dict:
    """{"axes": names (3N,), "limits": {"stroke_mm": {axis: [lo, hi] mm from the start},
    "following_error_um", "internal_force_n"}, "layout_axes", "layout_safety"}."""
    from wingalign.servo.supervisor import internal_force_limit

    axes = axis_names(cell)
    stroke = np.asarray(cell.limits.stroke, dtype=float).reshape(-1, 2)
    start = start_vector(axes, start_joint)
    rel = {a: [None if not np.isfinite(v) else float(v) for v in (stroke[i] - start[i]) * 1e3] for i, a in enumerate(axes)}
    ferr = float(cell.servo.max_following_error) * 1e6
    force = float(internal_force_limit(cell))
    n = len(axes)
    cols = 3
    rows = math.ceil(n / cols)
    layout = {"grid": {"rows": rows, "columns": cols, "pattern": "independent", "xgap": 0.12, "ygap": 0.35},
              "showlegend": False, "margin": {"l": 55, "r": 10, "t": 30, "b": 35}, "height": 170 * rows + 40,
              "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff", "annotations": []}
    for i, a in enumerate(axes):
        k = "" if i == 0 else str(i + 1)
        layout[f"xaxis{k}"] = {"title": {"text": "t (s)", "standoff": 2}, "anchor": f"y{k}"}
        layout[f"yaxis{k}"] = {"title": {"text": "mm"}, "anchor": f"x{k}", "zeroline": True}
        lo, hi = rel[a]
        room = ", ".join(t for t in ((f"{-lo:.0f} mm to the lower stroke limit" if lo is not None else ""),
                                     (f"{hi:.0f} mm to the upper" if hi is not None else "")) if t)
        layout["annotations"].append({"text": f"{a}: displacement from start" + (f"<br><sub>{room}</sub>" if room else ""),
                                      "xref": f"x{k} domain", "yref": f"y{k} domain", "x": 0, "y": 1.02, "xanchor": "left",
                                      "yanchor": "bottom", "showarrow": False, "font": {"size": 11}})
    safety = {"grid": {"rows": 1, "columns": 2, "pattern": "independent", "xgap": 0.12},
              "margin": {"l": 60, "r": 10, "t": 40, "b": 40}, "height": 280, "legend": {"orientation": "h", "y": 1.12, "x": 0},
              "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff",
              "xaxis": {"title": {"text": "t (s)"}, "anchor": "y"}, "yaxis": {"title": {"text": "largest following error (µm)"},
                                                                             "anchor": "x", "range": [0, 1.1 * ferr]},
              "xaxis2": {"title": {"text": "t (s)"}, "anchor": "y2"}, "yaxis2": {"title": {"text": "internal force (N)"},
                                                                                "anchor": "x2", "range": [0, 1.1 * force]},
              "shapes": [_limit_line("y", "x", ferr), _limit_line("y2", "x2", force)],
              "annotations": [
                  {"text": f"limit {ferr:.0f} µm", "xref": "x domain", "yref": "y", "x": 1, "y": ferr, "xanchor": "right",
                   "yanchor": "bottom", "showarrow": False, "font": {"color": RED, "size": 11}},
                  {"text": f"limit {force:.0f} N", "xref": "x2 domain", "yref": "y2", "x": 1, "y": force, "xanchor": "right",
                   "yanchor": "bottom", "showarrow": False, "font": {"color": RED, "size": 11}}]}
    return {"axes": axes, "start_m": [None if not np.isfinite(v) else float(v) for v in start], "limits": {"stroke_mm": rel, "following_error_um": ferr, "internal_force_n": force},
            "layout_axes": layout, "layout_safety": safety,
            "traces_safety": [{"name": "largest following error (µm)", "xaxis": "x", "yaxis": "y", "line": {"color": DARK}},
                              {"name": "internal force (N)", "xaxis": "x2", "yaxis": "y2", "line": {"color": DARK}},
                              {"name": "limit (dashed)", "xaxis": "x", "yaxis": "y", "line": {"color": RED, "dash": "dash"}}]}


def _thin(n: int) -> np.ndarray:
    return np.unique(np.linspace(0, n - 1, min(n, MAX_POINTS)).round().astype(int)) if n else np.zeros(0, int)


def _series(t, joint, ferr, force, start=None) -> dict:
    """t (K,) s; joint (K, 3N) m; ferr (K, 3N) m; force (K,) N; start (3N,) m the joints at
    the move's start (None or NaN: the first sample) -> the page's history (mm from the
    start, µm, N), thinned to MAX_POINTS."""
    t, joint, ferr, force = (np.asarray(a, dtype=float) for a in (t, joint, ferr, force))
    if t.size == 0:
        return {"t": [], "disp_mm": [], "ferr_um": [], "force_n": []}
    keep = _thin(t.size)
    clean = lambda a: [None if not np.isfinite(v) else round(float(v), 4) for v in a]  # noqa: E731
    s0 = joint[0] if start is None else np.where(np.isfinite(np.asarray(start, float)), np.asarray(start, float), joint[0])
    disp = (joint - s0) * 1e3
    return {"t": clean(t[keep]), "disp_mm": [clean(disp[keep, j]) for j in range(disp.shape[1])],
            "ferr_um": clean(np.nanmax(np.abs(ferr[keep]), axis=1) * 1e6) if ferr.size else [],
            "force_n": clean(force[keep])}


def recorded(table, n_axes: int, start=None) -> dict:
    """The history of a recorded execution from its feedback table (pyarrow Table of
    :func:`wingalign.session.recorder.feedback_parquet`: t, act_pos_j, following_error_j,
    internal_force)."""
    cols = set(table.column_names)
    col = lambda k: np.asarray(table.column(k).to_numpy(zero_copy_only=False), dtype=float)  # noqa: E731
    t = col("t")
    joint = np.stack([col(f"act_pos_{j}") for j in range(n_axes)], axis=1)
    ferr = np.stack([col(f"following_error_{j}") for j in range(n_axes)], axis=1)
    force = col("internal_force") if "internal_force" in cols else np.full(t.shape, np.nan)
    return _series(t, joint, ferr, force, start)


def backlog(samples: list, axes, start=None) -> dict:
    """The history of a move running now, from its feed (live stream samples)."""
    if not samples:
        return _series([], [], [], [])
    val = lambda d, a: math.nan if d.get(a) is None else d[a]  # noqa: E731
    t = [s["t"] for s in samples]
    joint = [[val(s["joint"], a) for a in axes] for s in samples]
    ferr = [[val(s["following_error"], a) for a in axes] for s in samples]
    force = [math.nan if s.get("internal_force") is None else s["internal_force"] for s in samples]
    return _series(t, joint, ferr, force, start)
