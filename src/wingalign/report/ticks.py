"""Light ticks for the N x 3 figure grids: grid lines and tick labels as a few plain artists.

matplotlib's own ticks are its costliest artists: every tick is an object of five
(two marks, a grid line, two labels) made and laid out at each draw, about half the
cost of a figure grid. Here the tick values come from the same locator
(:class:`matplotlib.ticker.MaxNLocator`, at most six at the usual 1-2-2.5-5 steps),
the grid lines of an axes are one :class:`~matplotlib.collections.LineCollection` and
each label one text; the axes' own locators are :class:`~matplotlib.ticker.NullLocator`.

Never imported by the math modules.
"""
from __future__ import annotations

import numpy as np

__all__ = ["tick_values", "tick_labels", "null_ticks", "draw_ticks", "place_axis_labels"]

#: gap between a tick label and its axes, inches
LABEL_GAP = 0.04

#: the tick steps of the grids (matplotlib's MaxNLocator steps)
STEPS = (1, 2, 2.5, 5, 10)
#: at most this many intervals between ticks
NBINS = 5


def tick_values(lo: float, hi: float) -> np.ndarray:
    """Tick values (k,) inside [lo, hi] at the locator's nice steps."""
    from matplotlib.ticker import MaxNLocator

    if not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo:
        return np.zeros(0)
    v = MaxNLocator(nbins=NBINS, steps=list(STEPS)).tick_values(lo, hi)
    span = hi - lo
    return v[(v >= lo - 1e-9 * span) & (v <= hi + 1e-9 * span)]


def tick_labels(values) -> list[str]:
    """Labels of equally spaced tick values (k,): as many decimals as their step needs, no "-0"."""
    v = np.asarray(values, dtype=float)
    if len(v) == 0:
        return []
    step = float(np.min(np.diff(v))) if len(v) > 1 else abs(float(v[0])) or 1.0
    big = float(np.max(np.abs(v)))
    if big and (big >= 1e6 or big < 1e-4):  # far from 1: powers of ten, as "%g" writes them
        return [f"{x:.4g}" for x in v]
    decimals = 0
    while decimals < 10 and abs(round(step * 10**decimals) - step * 10**decimals) > 1e-6 * step * 10**decimals:
        decimals += 1
    return [f"{0.0 if abs(x) < 0.5 * 10**-decimals else x:.{decimals}f}" for x in v]


def null_ticks(ax) -> None:
    """Switch off matplotlib's own ticks and grid of ``ax`` (:func:`draw_ticks` draws them)."""
    from matplotlib.ticker import NullLocator

    ax.xaxis.set_major_locator(NullLocator())
    ax.yaxis.set_major_locator(NullLocator())
    ax.xaxis.set_minor_locator(NullLocator())
    ax.yaxis.set_minor_locator(NullLocator())
    ax.grid(False)


def draw_ticks(ax, *, xlabels: bool, fontsize: float = 7, grid_alpha: float = 0.3) -> list:
    """Grid lines at the tick values of ``ax``'s current view, y labels on the left and
    (xlabels) x labels below. Returns the artists (remove them before the next page)."""
    from matplotlib.collections import LineCollection

    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    xt, yt = tick_values(min(x0, x1), max(x0, x1)), tick_values(min(y0, y1), max(y0, y1))
    segs = [((x, y0), (x, y1)) for x in xt] + [((x0, y), (x1, y)) for y in yt]
    drawn = []
    if segs:
        lc = LineCollection(segs, colors="#b0b0b0", linewidths=0.8, alpha=grid_alpha, zorder=0.5)
        ax.add_collection(lc, autolim=False)
        drawn.append(lc)
    w_in, h_in = _size_inches(ax)
    tr_y = ax.get_yaxis_transform()  # x in axes units, y in data
    for y, s in zip(yt, tick_labels(yt)):
        drawn.append(ax.text(-LABEL_GAP / w_in, y, s, transform=tr_y, ha="right", va="center", fontsize=fontsize, clip_on=False))
    if xlabels:
        tr_x = ax.get_xaxis_transform()  # x in data, y in axes units
        for x, s in zip(xt, tick_labels(xt)):
            drawn.append(ax.text(x, -LABEL_GAP / h_in, s, transform=tr_x, ha="center", va="top", fontsize=fontsize, clip_on=False))
    return drawn



def _size_inches(ax) -> tuple[float, float]:
    """Width and height of ``ax`` in inches (from its position in the figure)."""
    pos, fig = ax.get_position(), ax.figure
    return max(pos.width * fig.get_figwidth(), 1e-3), max(pos.height * fig.get_figheight(), 1e-3)


def place_axis_labels(ax, *, ylabel_in: float = 0.5, xlabel_in: float = 0.3) -> None:
    """Put the axis labels of ``ax`` at fixed distances (inches) from it, clear of the labels
    :func:`draw_ticks` writes (matplotlib would place them against the bare spine)."""
    w_in, h_in = _size_inches(ax)
    ax.yaxis.set_label_coords(-ylabel_in / w_in, 0.5)
    ax.xaxis.set_label_coords(0.5, -xlabel_in / h_in)
