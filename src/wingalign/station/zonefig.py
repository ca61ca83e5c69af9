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
abnormal, never alone). The axis shows up to ``SHOWN`` half-widths (a deviation 30
half-widths out before the first move would squash the zone to a sliver): a point
beyond is drawn at the edge as a red triangle pointing out, with its value written
beside it ("34×"), never dropped; the hover gives the deviation and the half-width in mm.

Every characteristic's name is HTML-escaped before it enters the figure (plotly renders a
subset of HTML).
"""
from __future__ import annotations

import html
import math

import numpy as np

__all__ = ["zone_figure", "measurement_label"]

GREY, DARK, RED, ZONE = "#8a8f98", "#2b2f36", "#c00000", "#e6e8eb"
#: half-widths shown on each side; farther points sit at the edge, their value written
SHOWN = 3.0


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
            xs, ys, colors, symbols, hover, texts = [], [], [], [], [], []
            for c in kcs:
                d, z = float(c["deviation"][axis]), float(c["zone"][axis])
                u = d / z if z > 0 else None  # a zone has positive half-widths (the join file's check)
                out = abs(d) > z
                far = u is not None and abs(u) > SHOWN
                xs.append(None if u is None else (math.copysign(SHOWN * 1.05, u) if far else u))
                ys.append(row[c["name"]] + offsets[s])
                colors.append(RED if out else color)
                symbols.append(("triangle-right" if u > 0 else "triangle-left") if far else ("x" if out else "circle"))
                texts.append(f"{abs(u):.0f}×" if far else "")
                used = "" if u is None else f" ({100 * abs(u):.0f} % of the half-width)"
                hover.append(f"{html.escape(c['name'])}, {'xyz'[axis]} of {{J}}: {d * 1e3:+.3f} mm of ± {z * 1e3:.3f} mm"
                             f"{used}, {label}" + (" (out of zone)" if out else ""))
                if u is not None:
                    widest = max(widest, min(abs(u), SHOWN * 1.05))
            norm_set.append([None if c["zone"][axis] <= 0 else float(c["deviation"][axis]) / float(c["zone"][axis]) for c in kcs])
            ax = "" if axis == 0 else str(axis + 1)
            data.append({"type": "scatter", "mode": "markers+text", "name": label, "showlegend": False,
                         "x": xs, "y": ys, "xaxis": "x" + ax, "yaxis": "y" + ax, "text": texts,
                         "textposition": ["middle left" if t and x > 0 else "middle right" for t, x in zip(texts, xs)],
                         "textfont": {"color": RED, "size": 11},
                         "marker": {"color": colors, "symbol": symbols, "size": 10, "line": {"width": 1, "color": color}},
                         "hovertext": hover, "hoverinfo": "text", "meta": {"measurement": label}})
        normalised.append([[norm_set[a][i] for a in range(3)] for i in range(len(kcs))])
    lim = 1.1 * widest + (0.35 if widest > SHOWN else 0.0)
    for axis in range(3):
        ax = "" if axis == 0 else str(axis + 1)
        for i in range(len(names)):
            shapes.append({"type": "rect", "xref": "x" + ax, "yref": "y" + ax, "x0": -1, "x1": 1, "y0": i - 0.4, "y1": i + 0.4,
                           "fillcolor": ZONE, "line": {"color": GREY, "width": 1}, "layer": "below"})
        layout["xaxis" + ax] = {"title": {"text": f"deviation along {'xyz'[axis]} of {{J}} / half-width"}, "anchor": "y" + ax,
                                "range": [-lim, lim], "zeroline": True,
                                "tickvals": [v for v in (-3, -2, -1, 0, 1, 2, 3) if abs(v) <= lim]}
        layout["yaxis" + ax] = {"anchor": "x" + ax, "tickvals": list(range(len(names))), "zeroline": False,
                                "ticktext": [t + ("" if last_in.get(n, True) else " ✖ out of zone") for t, n in zip(shown, names)]
                                if axis == 0 else [""] * len(names), "range": [len(names) - 0.5, -0.5]}
    for name, marker in ((measurement_label(sets[0][0]), {"color": GREY, "symbol": "circle"}),
                         *(((measurement_label(sets[-1][0]), {"color": DARK, "symbol": "circle"}),) if k > 1 else ()),
                         ("out of the zone", {"color": RED, "symbol": "x"})):
        data.append({"type": "scatter", "mode": "markers", "name": name, "x": [None], "y": [None], "marker": {**marker, "size": 10},
                     "hoverinfo": "skip"})  # the legend (each measurement's points are grey or dark, red where out)
    data.append({"type": "scatter", "mode": "lines", "name": "zone (± half-width)", "x": [None], "y": [None],
                 "line": {"color": GREY, "width": 6}, "hoverinfo": "skip"})
    labels = [measurement_label(n) for n, _ in sets]
    layout.update({"title": {"text": "Key characteristics in their zones (deviation / half-width, along the axes of {J})",
                             "font": {"size": 14}},
                   "grid": {"rows": 1, "columns": 3, "pattern": "independent", "xgap": 0.06},
                   "height": 200 + 60 * len(names), "shapes": shapes, "annotations": annotations,
                   "legend": {"orientation": "h", "x": 0, "y": 1.02, "yanchor": "bottom", "traceorder": "normal"},
                   "margin": {"l": 130, "r": 10, "t": 90, "b": 60}, "paper_bgcolor": "#ffffff", "plot_bgcolor": "#ffffff",
                   "meta": {"labels": labels, "names": shown, "normalised": normalised}})
    return {"data": data, "layout": layout}
