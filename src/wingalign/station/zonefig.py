"""The deviation picture per zone of a session with a join (issue 25): each key
characteristic's deviation inside its box zone, before and after each move.

A key characteristic's zone is a box of half-widths (z_x, z_y, z_z) along the mating
part's frame {J} (:mod:`wingalign.metrology.zones`); its deviation d (3,) m in {J} is in
the zone when |d_i| <= z_i on every axis. The picture: one column per axis of {J}, one
row per characteristic, the zone drawn as the box [-1, 1] of the deviation normalised by
its half-width (d_i / z_i: the zone's edge is at +-1 whatever its size, so a +-0.05 mm
zone and a +-0.2 mm one read alike), and a point per measurement: the first (before the
first move) and the one after each move, grey before, dark for the last; red with a
cross where the point is out of its zone along that axis (ISA-101: colour only for the
abnormal, never alone). The axis range grows to show a point beyond the zone (never
clipped); the hover gives the deviation and the half-width in mm.

Every characteristic's name is HTML-escaped before it enters the figure (plotly renders a
subset of HTML).
"""
from __future__ import annotations

import html

import numpy as np

__all__ = ["zone_figure", "measurement_label"]

GREY, DARK, RED, ZONE = "#8a8f98", "#2b2f36", "#c00000", "#e6e8eb"


def measurement_label(iteration: int) -> str:
    """The words of a measurement by its iteration number (0: before the first move)."""
    return "before the first move" if iteration == 0 else f"after move {iteration}"


def zone_figure(sets: list) -> dict:
    """The plotly figure dict of the key characteristics in their zones ({} without any).

    sets: [(iteration number, [{"name", "deviation" (3,) m in {J}, "zone" (3,) m
    half-widths, "in_zone"}])] in measurement order (the records' mating fits). Its
    layout.meta: {"labels": the measurements' words, "names": the characteristics
    (escaped), "normalised": [[d_i / z_i, ...] per set per characteristic]}.
    """
    sets = [(n, kcs) for n, kcs in sets if kcs]
    if not sets:
        return {}
    names = list(dict.fromkeys(c["name"] for _, kcs in sets for c in kcs))
    row = {n: i for i, n in enumerate(names)}
    shown = [html.escape(n) for n in names]
    last_in = {c["name"]: bool(c["in_zone"]) for c in sets[-1][1]}
    k = len(sets)
    offsets = np.linspace(-0.25, 0.25, k) if k > 1 else np.zeros(1)
    data, shapes, annotations, layout = [], [], [], {}
    widest = 1.0
    normalised = []
    for s, (number, kcs) in enumerate(sets):
        label = measurement_label(number)
        color = DARK if s == k - 1 else GREY
        norm_set = []
        for axis in range(3):
            xs, ys, colors, symbols, hover = [], [], [], [], []
            for c in kcs:
                d, z = float(c["deviation"][axis]), float(c["zone"][axis])
                u = d / z if z > 0 else None  # a zone has positive half-widths (the join file's check)
                out = abs(d) > z
                xs.append(u)
                ys.append(row[c["name"]] + offsets[s])
                colors.append(RED if out else color)
                symbols.append("x" if out else "circle")
                used = "" if u is None else f" ({100 * abs(u):.0f} % of the half-width)"
                hover.append(f"{html.escape(c['name'])}, {'xyz'[axis]} of {{J}}: {d * 1e3:+.3f} mm of ± {z * 1e3:.3f} mm"
                             f"{used}, {label}" + (" (out of zone)" if out else ""))
                if u is not None:
                    widest = max(widest, abs(u))
            norm_set.append(xs)
            ax = "" if axis == 0 else str(axis + 1)
            data.append({"type": "scatter", "mode": "markers", "name": label, "legendgroup": label, "showlegend": axis == 0,
                         "x": xs, "y": ys, "xaxis": "x" + ax, "yaxis": "y" + ax,
                         "marker": {"color": colors, "symbol": symbols, "size": 10, "line": {"width": 1, "color": color}},
                         "hovertext": hover, "hoverinfo": "text"})
        normalised.append([[norm_set[a][i] for a in range(3)] for i in range(len(kcs))])
    lim = 1.1 * widest
    for axis in range(3):
        ax = "" if axis == 0 else str(axis + 1)
        for i in range(len(names)):
            shapes.append({"type": "rect", "xref": "x" + ax, "yref": "y" + ax, "x0": -1, "x1": 1, "y0": i - 0.4, "y1": i + 0.4,
                           "fillcolor": ZONE, "line": {"color": GREY, "width": 1}, "layer": "below"})
        layout["xaxis" + ax] = {"title": {"text": f"deviation along {'xyz'[axis]} of {{J}} / half-width"}, "anchor": "y" + ax,
                                "range": [-lim, lim], "zeroline": True, "tickvals": [-1, -0.5, 0, 0.5, 1]}
        layout["yaxis" + ax] = {"anchor": "x" + ax, "tickvals": list(range(len(names))),
                                "ticktext": [t + ("" if last_in.get(n, True) else " ✖ out of zone") for t, n in zip(shown, names)]
                                if axis == 0 else [""] * len(names), "range": [len(names) - 0.5, -0.5]}
    data.append({"type": "scatter", "mode": "lines", "name": "zone (± half-width)", "x": [None], "y": [None],
                 "line": {"color": GREY, "width": 6}, "hoverinfo": "skip"})
    labels = [measurement_label(n) for n, _ in sets]
    layout.update({"title": {"text": "Key characteristics in their zones (deviation / half-width, along the axes of {J})",
                             "font": {"size": 14}},
                   "grid": {"rows": 1, "columns": 3, "pattern": "independent", "xgap": 0.06},
                   "height": 120 + 60 * len(names), "shapes": shapes, "annotations": annotations,
                   "legend": {"orientation": "h", "y": -0.25 if len(names) > 2 else -0.6},
                   "margin": {"l": 130, "r": 10, "t": 50, "b": 60}, "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff",
                   "meta": {"labels": labels, "names": shown, "normalised": normalised}})
    return {"data": data, "layout": layout}
