"""Figures of the HTML report as plain plotly.js figure dicts (data, layout, frames).

* :func:`scene_figure`: the 3D view of the cell (floor, each positioner as its three
  stacked axes, end-effectors, the wing as the polygon of its attachment points or a
  mesh, the {F} and {M} axes) with plotly frames, a time slider and play/pause.
* :func:`axis_figure`: one quantity (displacement, speed, force, torque) per axis on an
  N x 3 grid (positioner rows, axis columns), the cell's limits as dashed lines and the
  worst point of each broken limit as a red cross.
* :func:`servo_figure`: following errors and internal force of a servo run.

The geometry (:func:`positioner_boxes`, :func:`wing_outline`) is plain numpy: boxes at
the true positions of the axes, from the base origin b_i, yaw gamma_i and the joint
coordinates j_i of SPEC.md (end-effector centre q_i = b_i + Rz(gamma_i) j_i).
Large arrays are embedded as plotly.js typed arrays (base64, float32). Never imported by
the math modules.
"""
from __future__ import annotations

from wingalign.report.escape import plotly as _P

import base64
import math
import re

import numpy as np

from wingalign.core.rotations import rz
from wingalign.report.envelope import envelope_indices

__all__ = [
    "QUANTITIES",
    "Sizes",
    "axis_figure",
    "box_corners",
    "frame_indices",
    "positioner_boxes",
    "rail_boxes",
    "scene_figure",
    "servo_figure",
    "typed",
    "wing_outline",
]

#: per-axis plots: key -> (Run attribute, title, display unit, factor SI -> display, limit name)
QUANTITIES = {
    "displacement": ("displacement", "joint displacement from the start S(t)", "mm", 1e3, "stroke"),
    "speed": ("velocity", "joint speed", "mm/s", 1e3, "max_speed"),
    "force": ("force", "axial actuator force", "N", 1.0, "max_force"),
    "torque": ("torque", "motor torque", "N mm", 1e3, "max_torque"),
}

PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22")
AXIS_COLOURS = ("#d62728", "#2ca02c", "#1f77b4")  # x, y, z

# the 12 triangles of a box whose 8 corners are ordered as in box_corners
BOX_FACES = np.array(
    [[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]]
)


def typed(a, dtype: str = "f4") -> dict:
    """A plotly.js typed-array spec {dtype, bdata} (base64 little-endian) of a 1-D array."""
    a = np.ascontiguousarray(np.asarray(a).ravel(), dtype=np.dtype(dtype).newbyteorder("<"))
    return {"dtype": {"f4": "f4", "f8": "f8", "i4": "i4", "u4": "u4"}[dtype], "bdata": base64.b64encode(a.tobytes()).decode("ascii")}


def frame_indices(T: int, frames: int) -> np.ndarray:
    """Sample indices of the animation frames: ``frames`` evenly spaced over 0 .. T-1, both ends included."""
    if frames < 2 or T < 2:
        return np.arange(min(T, max(frames, 1)))
    return np.unique(np.round(np.linspace(0, T - 1, min(frames, T))).astype(int))


def box_corners(lo, hi) -> np.ndarray:
    """Corners of axis-aligned boxes. lo, hi: (..., 3). Returns (..., 8, 3), bottom face first."""
    lo, hi = np.broadcast_arrays(np.asarray(lo, dtype=float), np.asarray(hi, dtype=float))
    sel = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=bool)
    return np.where(sel, hi[..., None, :], lo[..., None, :])


class Sizes:
    """Drawing sizes of the positioners (m), scaled to the spread of the attachment points."""

    def __init__(self, cell):
        spread = float(np.ptp(cell.attach[:, :2], axis=0).max()) if cell.n > 1 else 1.0
        s = max(spread, 0.3) / 3.0
        self.scale = s
        self.rail_w, self.rail_h = 0.12 * s, 0.06 * s
        self.cx, self.cx_h = 0.26 * s, 0.08 * s  # x carriage (square) and height
        self.yrail_w = 0.10 * s
        self.cy, self.cy_h = 0.22 * s, 0.10 * s  # y carriage
        self.house = 0.14 * s  # z cylinder (square section)
        self.rod = 0.06 * s
        self.ball = 0.04 * s
        self.pad = 0.25 * s


def _ranges(cell, joint):
    """Per positioner and axis, the range the drawing must cover: (N, 3, 2), m (motion and stroke)."""
    lo, hi = joint.min(0), joint.max(0)
    st = cell.limits.stroke
    lo = np.where(np.isfinite(st[..., 0]), np.minimum(lo, st[..., 0]), lo)
    hi = np.where(np.isfinite(st[..., 1]), np.maximum(hi, st[..., 1]), hi)
    return np.stack([lo, hi], -1)


def _to_cell(cell, local):
    """Points in positioner axes (..., N, P, 3) (relative to the base) to {F}."""
    Rg = rz(cell.base_yaw)  # (N, 3, 3)
    return np.einsum("nij,...npj->...npi", Rg, local) + cell.base_origin[:, None, :]


def rail_boxes(cell, joint, sz: Sizes) -> np.ndarray:
    """The fixed x rails: (N, 8, 3) corners in {F}, m. joint: (T, N, 3) over the whole move."""
    rg = _ranges(cell, joint)
    lo = np.stack([rg[:, 0, 0] - sz.cx / 2 - sz.pad, np.full(cell.n, -sz.rail_w / 2), np.zeros(cell.n)], -1)
    hi = np.stack([rg[:, 0, 1] + sz.cx / 2 + sz.pad, np.full(cell.n, sz.rail_w / 2), np.full(cell.n, sz.rail_h)], -1)
    return _to_cell(cell, box_corners(lo, hi)[None])[0]


def positioner_boxes(cell, joint, sz: Sizes, ranges=None) -> np.ndarray:
    """The moving parts of each positioner at the joint coordinates ``joint``.

    joint: (K, N, 3) m, positioner axes. ranges: (N, 3, 2) the motion's range (default:
    that of ``joint``), which fixes the y rail's length and the z cylinder's height.
    Returns (K, N, 5, 8, 3) corners in {F}, m, of: x carriage, y rail, y carriage,
    z cylinder, z rod (the rod's top at the end-effector ball's bottom).
    """
    joint = np.asarray(joint, dtype=float)
    K, N, _ = joint.shape
    rg = _ranges(cell, joint) if ranges is None else ranges
    jx, jy, jz = joint[..., 0], joint[..., 1], joint[..., 2]
    z1 = sz.rail_h
    z2 = z1 + sz.cx_h
    z3 = z2 + sz.rail_h
    z4 = z3 + sz.cy_h
    z_house = np.maximum(z4 + 0.05 * sz.scale, rg[:, 2, 0] - sz.ball - 0.15 * sz.scale)  # (N,)
    one = np.ones((K, N))
    boxes = [
        ((jx - sz.cx / 2, -sz.cx / 2 * one, z1 * one), (jx + sz.cx / 2, sz.cx / 2 * one, z2 * one)),
        (
            (jx - sz.yrail_w / 2, np.minimum(0.0, rg[:, 1, 0]) - sz.cy / 2 - sz.pad * one, z2 * one),
            (jx + sz.yrail_w / 2, np.maximum(0.0, rg[:, 1, 1]) + sz.cy / 2 + sz.pad * one, z3 * one),
        ),
        ((jx - sz.cy / 2, jy - sz.cy / 2, z3 * one), (jx + sz.cy / 2, jy + sz.cy / 2, z4 * one)),
        ((jx - sz.house / 2, jy - sz.house / 2, z4 * one), (jx + sz.house / 2, jy + sz.house / 2, z_house * one)),
        ((jx - sz.rod / 2, jy - sz.rod / 2, z_house - 0.1 * sz.scale * one), (jx + sz.rod / 2, jy + sz.rod / 2, jz - sz.ball)),
    ]
    lo = np.stack([np.stack(b[0], -1) for b in boxes], 2)  # (K, N, 5, 3)
    hi = np.stack([np.stack(b[1], -1) for b in boxes], 2)
    local = box_corners(lo, hi).reshape(K, N, 40, 3)
    return _to_cell(cell, local).reshape(K, N, 5, 8, 3)


def wing_outline(cell) -> np.ndarray:
    """Attachment points in polygon order: (N + 1,) indices, closed (sorted by angle about
    the centroid in their best-fit plane, so the polygon does not cross itself)."""
    r = cell.attach
    c = r.mean(0)
    _, _, Vt = np.linalg.svd(r - c)
    u, v = (r - c) @ Vt[0], (r - c) @ Vt[1]
    order = np.argsort(np.arctan2(v, u))
    return np.append(order, order[0])


def _mesh3d(name, corners, faces, colour, *, opacity=1.0, facecolor=None, showlegend=True):
    tr = {
        "type": "mesh3d",
        "name": name,
        "x": corners[:, 0].round(6).tolist(),
        "y": corners[:, 1].round(6).tolist(),
        "z": corners[:, 2].round(6).tolist(),
        "i": faces[:, 0].tolist(),
        "j": faces[:, 1].tolist(),
        "k": faces[:, 2].tolist(),
        "opacity": opacity,
        "flatshading": True,
        "lighting": {"ambient": 0.55, "diffuse": 0.7, "specular": 0.1},
        "hoverinfo": "name",
        "showlegend": showlegend,
        "showscale": False,
    }
    if facecolor is not None:
        tr["facecolor"] = facecolor
    else:
        tr["color"] = colour
    return tr


def _xyz(points, big: bool = False) -> dict:
    """x, y, z of (P, 3) points (NaN = a break in a line): typed arrays if big, else rounded lists."""
    if big:
        return {"x": typed(points[:, 0]), "y": typed(points[:, 1]), "z": typed(points[:, 2])}
    return {k: [None if not np.isfinite(v) else round(float(v), 6) for v in points[:, n]] for n, k in enumerate("xyz")}


def _axes_points(origin, R, length):
    """Three axis segments from origin along R's columns: 3 arrays (2, 3)."""
    return [np.stack([origin, origin + length * R[:, k]]) for k in range(3)]


def scene_figure(run, *, frames: int = 100, mesh=None, exaggerate: float = 1.0, max_mesh_points: int = 250_000) -> dict:
    """The 3D view with its animation, as a plotly.js figure dict.

    run: a :class:`~wingalign.core.run.Run`. frames: number of animation frames (the
    samples are subsampled evenly, both ends kept). mesh: optional
    :class:`~wingalign.report.mesh.Mesh` of the wing in {M}, m. exaggerate: factor on the
    posture's departure from the target, for display only (1 = true motion); the joints
    are then recomputed by inverse kinematics. max_mesh_points: budget of mesh vertices
    x frames; a large mesh gets fewer frames.
    """
    from wingalign.core.kinematics import joint_positions
    from wingalign.core.rotations import euler313_to_matrix

    cell = run.cell
    N = cell.n
    if mesh is not None:
        frames = max(2, min(frames, max_mesh_points // max(len(mesh.vertices), 1)))
    idx = frame_indices(len(run.t), frames)
    if exaggerate != 1.0:
        U = run.U[-1] + exaggerate * (run.U - run.U[-1])
        R_all = euler313_to_matrix(U[:, 3:])
        X_all = U[:, :3]
        joint_all = joint_positions(cell, U)
    else:
        R_all = run.motion.R if run.motion is not None else euler313_to_matrix(run.U[:, 3:])
        X_all = run.U[:, :3]
        joint_all = run.joint
    R, X, joint = R_all[idx], X_all[idx], joint_all[idx]
    sz = Sizes(cell)
    ranges = _ranges(cell, joint_all)
    rails = rail_boxes(cell, joint_all, sz)  # (N, 8, 3)
    bodies = positioner_boxes(cell, joint, sz, ranges)  # (K, N, 5, 8, 3)
    q = np.einsum("nij,knj->kni", rz(cell.base_yaw), joint) + cell.base_origin  # (K, N, 3) end-effectors in {F}
    outline = wing_outline(cell)
    wing_pts = np.einsum("kij,nj->kni", R, cell.attach) + X[:, None, :]  # (K, N, 3)
    mesh_pts = mesh.transformed(R, X) if mesh is not None else None  # (K, V, 3)
    L = 0.35 * sz.scale * 3

    # bounds of everything over the move -> fixed ranges, true proportions
    pts = [rails.reshape(-1, 3), bodies.reshape(-1, 3), wing_pts.reshape(-1, 3), cell.base_origin, np.zeros((1, 3))]
    if mesh_pts is not None:
        pts.append(mesh_pts.reshape(-1, 3))
    allp = np.concatenate(pts)
    lo, hi = allp.min(0), allp.max(0)
    margin = 0.15 * max(np.ptp(allp[:, :2], axis=0).max(), 0.5)
    lo[:2] -= margin
    hi[:2] += margin
    hi[2] += 0.1 * margin
    zfloor = float(cell.base_origin[:, 2].min())
    lo[2] = min(lo[2], zfloor) - 0.01 * margin

    box_faces = (BOX_FACES[None] + 8 * np.arange(5)[:, None, None]).reshape(-1, 3)
    data, moving = [], []
    floor = np.array([[lo[0], lo[1], zfloor], [hi[0], lo[1], zfloor], [hi[0], hi[1], zfloor], [lo[0], hi[1], zfloor]])
    data.append(_mesh3d("floor", floor, np.array([[0, 1, 2], [0, 2, 3]]), "#d9d9d9", showlegend=False))
    for k, ax in enumerate("xyz"):
        seg = _axes_points(np.zeros(3), np.eye(3), L)[k]
        data.append({"type": "scatter3d", "mode": "lines+text", "name": f"{{F}} {ax}", "legendgroup": "F", "showlegend": k == 0,
                     **_xyz(seg), "text": ["", f"F{ax}"], "line": {"color": AXIS_COLOURS[k], "width": 6}, "hoverinfo": "name"})

    def body_trace(i, corners):
        colour = PALETTE[i % len(PALETTE)]
        fc = [colour] * 12 + ["#7f7f7f"] * 12 + [colour] * 12 + ["#4d4d4d"] * 12 + ["#c7c7c7"] * 12
        return _mesh3d(_P(cell.names[i]), corners, box_faces, colour, facecolor=fc)

    for i in range(N):
        data.append(_mesh3d(_P(f"{cell.names[i]} x rail"), rails[i], BOX_FACES, "#8c8c8c", showlegend=False))
        moving.append(len(data))
        data.append(body_trace(i, bodies[0, i].reshape(-1, 3)))
    ee = lambda k: {"type": "scatter3d", "mode": "markers+text", "name": "end-effectors", **_xyz(q[k])}  # noqa: E731
    moving.append(len(data))
    data.append({**ee(0), "text": [_P(n) for n in cell.names], "textposition": "top center",
                 "marker": {"size": 5, "color": "#222222", "symbol": "circle"}, "hoverinfo": "name+text"})
    poly = lambda k: wing_pts[k][outline]  # noqa: E731
    moving.append(len(data))
    data.append({"type": "scatter3d", "mode": "lines", "name": "wing", **_xyz(poly(0)), "line": {"color": "#08306b", "width": 5}, "hoverinfo": "name"})
    fan = np.array([[0, a, a % N + 1] for a in range(1, N + 1)])  # centroid + polygon ring
    surf = lambda k: np.concatenate([wing_pts[k].mean(0, keepdims=True), wing_pts[k][outline[:-1]]])  # noqa: E731
    moving.append(len(data))
    data.append(_mesh3d("wing (attachment polygon)", surf(0), fan, "#6baed6", opacity=0.35))
    if mesh_pts is not None:
        moving.append(len(data))
        tr = _mesh3d("wing mesh", mesh_pts[0], mesh.faces, "#9ecae1", opacity=0.8)
        tr.update(_xyz(mesh_pts[0], big=True))
        tr.update({"i": typed(mesh.faces[:, 0], "i4"), "j": typed(mesh.faces[:, 1], "i4"), "k": typed(mesh.faces[:, 2], "i4")})
        data.append(tr)
    m_axes = []
    for k, ax in enumerate("xyz"):
        moving.append(len(data))
        m_axes.append(len(data))
        seg = _axes_points(X[0], R[0], L)[k]
        data.append({"type": "scatter3d", "mode": "lines+text", "name": f"{{M}} {ax}", "legendgroup": "M", "showlegend": k == 0,
                     **_xyz(seg), "text": ["", f"M{ax}"], "line": {"color": AXIS_COLOURS[k], "width": 4, "dash": "dash"}, "hoverinfo": "name"})

    fr = []
    for n in range(len(idx)):
        d = [_xyz(bodies[n, i].reshape(-1, 3)) for i in range(N)] + [_xyz(q[n]), _xyz(poly(n)), _xyz(surf(n))]
        if mesh_pts is not None:
            d.append(_xyz(mesh_pts[n], big=True))
        d += [_xyz(s) for s in _axes_points(X[n], R[n], L)]
        fr.append({"name": str(n), "data": d, "traces": moving})

    t = run.t[idx]
    tf = float(run.t[-1] - run.t[0]) if len(run.t) > 1 else 1.0
    step_ms = int(np.clip(1000.0 * tf / max(len(idx) - 1, 1), 40, 200))
    anim = lambda ms, redraw=True: {"mode": "immediate", "frame": {"duration": ms, "redraw": redraw}, "transition": {"duration": 0}}  # noqa: E731
    ext = hi - lo
    title = _P(f"{cell.name}: the cell along the planned move")
    if exaggerate != 1.0:
        title += f" (motion exaggerated x{exaggerate:g} for display)"
    layout = {
        "title": {"text": title},
        "height": 640,
        "margin": {"l": 0, "r": 0, "t": 40, "b": 0},
        "uirevision": "scene",
        "legend": {"x": 0.01, "y": 0.98},
        "scene": {
            "xaxis": {"range": [lo[0], hi[0]], "title": {"text": "x (m)"}},
            "yaxis": {"range": [lo[1], hi[1]], "title": {"text": "y (m)"}},
            "zaxis": {"range": [lo[2], hi[2]], "title": {"text": "z (m)"}},
            "aspectmode": "manual",
            "aspectratio": {a: float(e / ext.max()) for a, e in zip("xyz", ext)},
            "camera": {"eye": {"x": 0.75, "y": -1.0, "z": 0.6}},
        },
        "updatemenus": [{
            "type": "buttons", "direction": "left", "x": 0.0, "y": 0.0, "xanchor": "left", "yanchor": "top", "pad": {"t": 40, "r": 10},
            "buttons": [
                {"label": "\u25b6 Play", "method": "animate", "args": [None, {**anim(step_ms), "fromcurrent": True}]},
                {"label": "\u275a\u275a Pause", "method": "animate", "args": [[None], anim(0, False)]},
            ],
        }],
        "sliders": [{
            "active": 0, "x": 0.16, "y": 0.0, "len": 0.82, "xanchor": "left", "yanchor": "top", "pad": {"t": 30, "b": 10},
            "currentvalue": {"prefix": "t = ", "suffix": " s", "visible": True},
            "steps": [{"label": f"{tk:.2f}", "method": "animate", "args": [[str(n)], anim(0)]} for n, tk in enumerate(t)],
        }],
    }
    meta = {"moving": moving, "wing": moving[N + 1], "frame_times": t.round(6).tolist(), "mesh": mesh is not None, "m_axes": m_axes}
    return {"data": data, "layout": layout, "frames": fr, "meta": meta}


def _decimate(t, y, max_points: int):
    """Indices keeping at most about ``max_points`` samples of y(t): each bucket's min and
    max (so no peak is lost), see :mod:`wingalign.report.envelope`. t: (T,); y: (T,) or
    (T, K) (one pass over every column). Returns sorted indices, (M,) or (M, K)."""
    idx = envelope_indices(y, max(max_points // 2 - 1, 1))
    return np.unique(idx) if idx.ndim == 1 else idx


def _time_axis(t, keep) -> dict:
    """x of a time series: x0/dx when the kept samples are evenly spaced (half the bytes), else the times."""
    tk = t[keep]
    if len(tk) > 2 and np.allclose(np.diff(tk), (tk[-1] - tk[0]) / (len(tk) - 1), rtol=1e-9, atol=1e-12 * max(1.0, abs(tk[-1]))):
        return {"x0": float(tk[0]), "dx": float((tk[-1] - tk[0]) / (len(tk) - 1))}
    return {"x": typed(tk)}


def _grid_layout(N, titles, ylabel, height_per_row=210):
    """Layout of an N x 3 grid of 2D subplots sharing the time axis."""
    gap_x, gap_y = 0.05, 0.09 / max(N, 1) + 0.03
    lay = {"height": int(height_per_row * N + 110), "margin": {"l": 60, "r": 20, "t": 60, "b": 50}, "showlegend": True,
           "legend": {"orientation": "h", "x": 1, "xanchor": "right", "y": 1.06}, "annotations": [], "hovermode": "closest"}
    for i in range(N):
        for k in range(3):
            n = i * 3 + k + 1
            sfx = "" if n == 1 else str(n)
            x0, x1 = k / 3 + gap_x / 2, (k + 1) / 3 - gap_x / 2
            y1 = 1 - i / N - (gap_y / 2 if i else 0)
            y0 = 1 - (i + 1) / N + (gap_y / 2 if i < N - 1 else 0)
            lay[f"xaxis{sfx}"] = {"domain": [x0, x1], "anchor": f"y{sfx}", "matches": "x" if n > 1 else None,
                                  "title": {"text": "time (s)"} if i == N - 1 else None, "showgrid": True}
            lay[f"yaxis{sfx}"] = {"domain": [y0, y1], "anchor": f"x{sfx}", "title": {"text": ylabel} if k == 0 else None, "showgrid": True}
            lay["annotations"].append({"text": titles[i][k], "x": (x0 + x1) / 2, "y": y1, "xref": "paper", "yref": "paper",
                                       "xanchor": "center", "yanchor": "bottom", "showarrow": False, "font": {"size": 12}})
    for key in list(lay):
        if key.startswith(("xaxis", "yaxis")):
            lay[key] = {a: b for a, b in lay[key].items() if b is not None}
    return lay


def axis_limits(run, quantity: str) -> np.ndarray:
    """The cell's limit lines of ``quantity`` in display units: (N, 3, 2) [lower, upper], NaN = none.

    The stroke (a range of the joint coordinate) is shown relative to the start, like S(t).
    """
    attr, _, _, factor, lim = QUANTITIES[quantity]
    L = run.cell.limits
    if lim == "stroke":
        return (L.stroke - run.joint[0][..., None]) * factor
    m = getattr(L, lim)
    return np.stack([-m, m], -1) * factor


#: the least half-height of a per-axis plot on its data's scale, in the display unit
_FLOOR = {"displacement": 0.5, "speed": 0.05, "force": 1.0, "torque": 10.0}


def axis_figure(run, quantity: str, *, violations=(), max_points: int = 4000, scale: str = "limits") -> dict:
    """Per-axis time series of one quantity as a plotly.js figure dict.

    quantity: a key of :data:`QUANTITIES`. violations: dicts {positioner, axis, time,
    worst} (SI) of broken limits of this quantity, marked with a red cross. scale:
    "limits" (each plot's range takes in its limit lines) or "data" (each plot on its own
    data's scale, a limit drawn where it is near and written at the edge when it is off the
    scale: :func:`wingalign.report.ranges.readable_range`; the station's plan plots).
    """
    attr, title, unit, factor, _ = QUANTITIES[quantity]
    cell, t = run.cell, run.t
    vals = getattr(run, attr) * factor
    N = cell.n
    titles = [[_P(f"{cell.names[i]} {ax} axis") for ax in "xyz"] for i in range(N)]
    layout = _grid_layout(N, titles, f"{quantity} ({unit})")
    layout["title"] = {"text": _P(f"{cell.name}: {title} ({unit})")}
    lims = axis_limits(run, quantity)
    data = []
    shown = set()
    kept = _decimate(t, vals.reshape(len(t), -1), max_points)  # (M, 3N): every line in one pass
    for i in range(N):
        for k in range(3):
            n = i * 3 + k + 1
            ref = {"xaxis": "x" if n == 1 else f"x{n}", "yaxis": "y" if n == 1 else f"y{n}"}
            keep = _decimate(t, vals[:, i, k], max_points)
            data.append({"type": "scatter", "mode": "lines", "name": _P(f"{cell.names[i]}.{'xyz'[k]}"), **_time_axis(t, keep), "y": typed(vals[keep, i, k]),
                         "line": {"color": PALETTE[i % len(PALETTE)], "width": 1.6, "simplify": False}, "showlegend": False,
                         "hovertemplate": f"%{{y:.4g}} {unit} at %{{x:.3f}} s<extra>{_P(cell.names[i])}.{'xyz'[k]}</extra>", **ref})
            for b in lims[i, k]:
                if np.isfinite(b):
                    data.append({"type": "scatter", "mode": "lines", "name": "limit", "legendgroup": "limit", "showlegend": "limit" not in shown,
                                 "x": [float(t[0]), float(t[-1])], "y": [float(b), float(b)], "line": {"color": "#d62728", "dash": "dash", "width": 1.2},
                                 "hovertemplate": f"limit %{{y:.4g}} {unit}<extra></extra>", **ref})
                    shown.add("limit")
    if scale == "data":
        _data_scale(layout, vals, lims, quantity, unit)
    for v in violations:
        try:
            i, k = cell.names.index(v["positioner"]), "xyz".index(v["axis"])
        except (KeyError, ValueError, TypeError):
            continue
        n = i * 3 + k + 1
        tv = float(v.get("time") if v.get("time") is not None else t[np.argmax(np.abs(vals[:, i, k]))])
        yv = float(np.interp(tv, t, vals[:, i, k]))
        data.append({"type": "scatter", "mode": "markers", "name": "broken limit", "legendgroup": "broken", "showlegend": "broken" not in shown,
                     "x": [tv], "y": [yv], "marker": {"symbol": "x", "size": 11, "color": "#d62728"},
                     "hovertemplate": f"broken: %{{y:.4g}} {unit} at %{{x:.3f}} s<extra></extra>",
                     "xaxis": "x" if n == 1 else f"x{n}", "yaxis": "y" if n == 1 else f"y{n}"})
        shown.add("broken")
    return {"data": data, "layout": layout}


def _data_scale(layout: dict, vals, lims, quantity: str, unit: str) -> None:
    """Each subplot of an axis figure on its own data's scale (see :func:`axis_figure`)."""
    from wingalign.report.ranges import off_scale_note, readable_range

    N = vals.shape[1]
    what = {"displacement": "stroke limit"}.get(quantity, "limit")
    for i in range(N):
        for k in range(3):
            n = i * 3 + k + 1
            sfx = "" if n == 1 else str(n)
            v = vals[:, i, k]
            fin = v[np.isfinite(v)]
            rng, off = readable_range(float(fin.min()) if fin.size else math.nan, float(fin.max()) if fin.size else math.nan,
                                      lims[i, k], floor=_FLOOR.get(quantity, 1.0))
            layout[f"yaxis{sfx}"]["range"] = rng
            for b in off:
                up = b > rng[1]
                layout["annotations"].append({"text": off_scale_note(b, rng, ("upper " if up else "lower ") + what, unit),
                                              "xref": f"x{sfx} domain", "yref": f"y{sfx} domain", "x": 1, "y": 1 if up else 0,
                                              "xanchor": "right", "yanchor": "top" if up else "bottom", "showarrow": False,
                                              "font": {"size": 10, "color": "#d62728"}})


def servo_figure(table: dict, *, names=(), events=None, max_points: int = 3000) -> dict:
    """Following error per axis (mm) and internal force (N) of a servo run.

    table: {column: (T,) array} from servo.csv (SI), with ``t``, ``P_A_err`` and ``internal``.
    events: {label: time s} drawn as vertical lines (fault, detection, standstill).
    """
    t = np.asarray(table["t"], dtype=float)
    errs = [c for c in table if re.fullmatch(r".+_[xyz]_err", c)]
    data = []
    if "pose_err" in table:
        y = np.asarray(table["pose_err"], dtype=float) * 1e3
        keep = _decimate(t, y, max_points)
        data.append({"type": "scatter", "mode": "lines", "name": "wing position error", **_time_axis(t, keep), "y": typed(y[keep]),
                     "line": {"width": 2, "color": "#222222"}, "xaxis": "x", "yaxis": "y"})
    err = np.stack([np.asarray(table[c], dtype=float) * 1e3 for c in errs], axis=1) if errs else np.empty((len(t), 0))
    kept = _decimate(t, np.abs(err), max_points)  # every error line in one pass
    for n, c in enumerate(errs):
        y = np.asarray(table[c], dtype=float) * 1e3
        keep = _decimate(t, np.abs(y), max_points)
        data.append({"type": "scatter", "mode": "lines", "name": _P(c.removesuffix("_err").replace("_", ".")), **_time_axis(t, keep), "y": typed(y[keep]),
                     "line": {"width": 1.2, "color": PALETTE[(n // 3) % len(PALETTE)], "dash": ("solid", "dot", "dash")[n % 3]}, "xaxis": "x", "yaxis": "y"})
    if "internal" in table:
        y = np.asarray(table["internal"], dtype=float)
        keep = _decimate(t, y, max_points)
        data.append({"type": "scatter", "mode": "lines", "name": "internal force", **_time_axis(t, keep), "y": typed(y[keep]),
                     "line": {"color": "#d62728", "width": 1.6}, "xaxis": "x2", "yaxis": "y2"})
    shapes = []
    for label, tv in (events or {}).items():
        if tv is not None and np.isfinite(tv):
            for ax in ("x", "x2"):
                shapes.append({"type": "line", "xref": ax, "yref": "paper", "x0": tv, "x1": tv, "y0": 0, "y1": 1, "line": {"dash": "dot", "color": "#555"}})
    layout = {
        "title": {"text": "servo simulation: following error and internal force"},
        "height": 520, "margin": {"l": 60, "r": 20, "t": 60, "b": 50},
        "xaxis": {"domain": [0, 1], "anchor": "y", "matches": "x2", "showticklabels": False},
        "yaxis": {"domain": [0.55, 1], "title": {"text": "following error (mm)"}},
        "xaxis2": {"domain": [0, 1], "anchor": "y2", "title": {"text": "time (s)"}},
        "yaxis2": {"domain": [0, 0.45], "title": {"text": "internal force (N)"}},
        "shapes": shapes,
        "annotations": [{"text": f"{label} {tv:.4g} s", "x": tv, "xref": "x2", "xanchor": "left", "y": 0.99 - 0.05 * n, "yref": "paper",
                         "showarrow": False, "font": {"size": 10}, "bgcolor": "rgba(255,255,255,0.8)"}
                        for n, (label, tv) in enumerate((k, v) for k, v in (events or {}).items() if v is not None and np.isfinite(v))],
    }
    return {"data": data, "layout": layout}
