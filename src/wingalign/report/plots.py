"""Static figures (matplotlib, Agg): the paper's Fig. 4 (displacements) and Fig. 5 (torques).

Drawn from what the eye can see: each line is thinned to the min/max envelope of its
samples per pixel column (:mod:`wingalign.report.envelope`, no peak lost), so a figure
costs about the same for 2,000 samples as for 200,000. The rest of a figure's cost is its
artists: the grid has fixed margins in inches (no ``tight_layout`` pass, which lays every
tick label out once more), the subplot titles sit at a fixed height, the N x 3 grids draw
their ticks as a few plain artists (:mod:`wingalign.report.ticks`: at most six per axis,
no tick objects), and the N x 3 grid of one cell is made once and reused by the next
figure (torque.png after displacement.png).

Never imported by the math modules.
"""
from __future__ import annotations

import sys
from pathlib import Path

from wingalign.report.escape import mpl as _M

import numpy as np

from wingalign.report.envelope import envelope
from wingalign.report.ticks import draw_ticks, null_ticks, place_axis_labels

__all__ = ["axis_grid", "axis_grids", "figure_grid", "draw_series", "save", "displacement_figure", "torque_figure", "run_figure_calls", "prepare_grid", "prepare_figure", "RUN_DPI"]

#: margins of a figure grid, inches: room for the tick labels, the axis labels and the titles
_LEFT, _RIGHT, _BOTTOM, _TOP = 0.75, 0.2, 0.5, 0.55
#: the resolution of displacement.png and torque.png, dots per inch
RUN_DPI = 110
#: PNG compression: zlib level 3 writes the figures about twice as fast as matplotlib's 6
#: for files a few percent larger
_PNG = {"compress_level": 3}


def _mpl():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import wingalign.report as report

    if report.batch_process and "matplotlib.pyplot" not in sys.modules:
        _import_pyplot_without_set_docstrings()
    import matplotlib.pyplot as plt

    return plt


def _import_pyplot_without_set_docstrings() -> None:
    """Import pyplot as matplotlib does, less the docstring it builds for each artist class's
    ``set`` method (``matplotlib.artist.kwdoc``: every setter inspected, about 0.1 s of CPU,
    a fifth of the import). Only in a command's or the drawing process's own process
    (:data:`wingalign.report.batch_process`); the function is put back after the import,
    so only the classes made during it lack the list. The figures are the same bytes."""
    import matplotlib.artist as artist

    kwdoc = artist.kwdoc
    artist.kwdoc = lambda _artist: ""
    try:
        import matplotlib.pyplot  # noqa: F401
    finally:
        artist.kwdoc = kwdoc


#: figures made ahead by :func:`prepare_figure`, each taken by the next :func:`figure_grid` of its shape
_PREPARED: dict = {}


def figure_grid(rows: int, cols: int, *, width: float = 11.0, row_height: float = 2.3, sharex: bool = True, dpi: int = RUN_DPI):
    """A figure of rows x cols axes with fixed margins (inches): (fig, axes (rows, cols)).

    dpi: the resolution it will be saved at (the lines are thinned to its pixel columns).
    The figure :func:`prepare_figure` made ahead with the same arguments, if there is one."""
    made = _PREPARED.pop((rows, cols, width, row_height, sharex, dpi), None)
    if made is not None:
        return made
    plt = _mpl()
    height = row_height * rows + 0.8
    fig, axs = plt.subplots(rows, cols, figsize=(width, height), sharex=sharex, squeeze=False, dpi=dpi)
    fig.subplots_adjust(left=_LEFT / width, right=1 - _RIGHT / width, bottom=_BOTTOM / height, top=1 - _TOP / height,
                        wspace=0.22 if cols > 1 else 0.2, hspace=0.32)
    from matplotlib.ticker import MaxNLocator

    for ax in axs.flat:  # at most 6 ticks, at matplotlib's usual steps: ticks are the costliest artists
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_locator(MaxNLocator(nbins=5, steps=[1, 2, 2.5, 5, 10]))
    return fig, axs


def prepare_figure(rows: int, cols: int, *, width: float = 11.0, row_height: float = 2.3, sharex: bool = True, dpi: int = RUN_DPI) -> None:
    """Make the next :func:`figure_grid` of these arguments now (the drawing process does this
    while the command computes: :func:`wingalign.report.worker.prepare`); one is kept per shape."""
    key = (rows, cols, width, row_height, sharex, dpi)
    if key not in _PREPARED:
        _PREPARED[key] = figure_grid(rows, cols, width=width, row_height=row_height, sharex=sharex, dpi=dpi)


def _columns(ax) -> int:
    """Pixel columns of an axes at the figure's dpi (its data span is at most that wide)."""
    return max(int(ax.get_window_extent().width), 16)


def draw_series(ax, t, y, **style):
    """Plot y(t) on ``ax`` thinned to its min/max envelope per pixel column. t, y: (T,)."""
    tt, yy = envelope(t, y, _columns(ax))
    return ax.plot(tt, yy, **style)


def save(fig, path: Path) -> None:
    """Write ``fig`` as PNG at its own dpi and close it."""
    plt = _mpl()
    fig.savefig(path, dpi=fig.dpi, pil_kwargs=_PNG)
    plt.close(fig)


def axis_grid(t, values, names, *, title: str, ylabel: str, path: Path, limits=None, color="C0", reference=None, dpi: int = RUN_DPI):
    """An N x 3 grid (positioner rows, axis columns) of time series.

    t: (T,) s. values: (T, N, 3) in display units. limits: optional (N, 3, 2) lines to
    draw (NaN = none). reference: optional (T, N, 3) in the same units, drawn dashed
    black over the values (e.g. the inverse dynamics' torque).
    """
    axis_grids(t, names, [dict(values=values, title=title, ylabel=ylabel, path=path, limits=limits, color=color, reference=reference)], dpi=dpi)


#: the last N x 3 grid drawn, kept for the next figure of the same shape: {(names, dpi): (fig, axes)}
_LAST_GRID: dict = {}


def _names_grid(names, dpi: int):
    """The N x 3 axes grid of ``names`` (titles, labels, ticks set up), made once and reused
    by the next figure of the same names and dpi (e.g. torque.png after displacement.png):
    the axes, their ticks and labels are the larger part of a figure's cost."""
    key = (tuple(names), int(dpi))
    if key in _LAST_GRID:
        return _LAST_GRID[key]
    for fig, _ in _LAST_GRID.values():
        _mpl().close(fig)
    _LAST_GRID.clear()
    N = len(names)
    fig, axs = figure_grid(N, 3, dpi=dpi)
    for i in range(N):
        for k, ax_name in enumerate("xyz"):
            ax = axs[i, k]
            ax.set_title(_M(f"{names[i]} {ax_name} axis"), fontsize=9, y=1.0, pad=4)  # fixed y: no title placement pass
            null_ticks(ax)  # the grid lines and labels are drawn per page (report.ticks): matplotlib's ticks cost half a figure
            if i == N - 1:
                ax.set_xlabel("time (s)", fontsize=8)
            place_axis_labels(ax)
    _LAST_GRID[key] = (fig, axs)
    return fig, axs


def prepare_grid(names, dpi: int) -> None:
    """Make the N x 3 grid of ``names`` at ``dpi`` now (:func:`_names_grid`), so that the next
    :func:`axis_grids` of those names only draws its lines (the drawing process does this
    while the command computes: :func:`wingalign.report.worker.prepare`)."""
    _names_grid(list(names), dpi)


#: the view's margin on each side, as a fraction of the data span (matplotlib's default)
_MARGIN = 0.05


def _span(*arrays) -> tuple[float, float]:
    """View limits of the finite values of ``arrays`` (None skipped) with :data:`_MARGIN` on each
    side: set directly, instead of matplotlib's autoscaling over the artists (and, with a
    shared x axis, over all the grid's axes at every call)."""
    vals = [np.asarray(a, dtype=float).ravel() for a in arrays if a is not None]
    v = np.concatenate(vals) if vals else np.zeros(0)
    v = v[np.isfinite(v)]
    if not len(v):
        return 0.0, 1.0
    lo, hi = float(v.min()), float(v.max())
    if hi - lo <= 1e-12 * max(1.0, abs(hi)):  # a flat line: a span around it
        d = 0.05 * abs(hi) if hi else 1.0
        return lo - d, hi + d
    m = _MARGIN * (hi - lo)
    return lo - m, hi + m


def axis_grids(t, names, pages, *, dpi: int = RUN_DPI) -> None:
    """N x 3 grids of time series on the same times, drawn in turn on one reused figure.

    pages: dicts with the keyword arguments of :func:`axis_grid` (values, title, ylabel,
    path, and optionally limits, color, reference). Each page's lines are removed once it
    is saved; the axes stay for the next page or call (see :func:`_names_grid`).
    """
    N = len(names)
    fig, axs = _names_grid(names, dpi)
    axs[0, 0].set_xlim(*_span(t))  # shared by the whole grid
    for page in pages:
        values, reference, limits = page["values"], page.get("reference"), page.get("limits")
        color = page.get("color", "C0")
        drawn = []
        try:
            for i in range(N):
                for k in range(3):
                    ax = axs[i, k]
                    drawn += draw_series(ax, t, values[:, i, k], color=color, lw=1.4 if reference is None else 1.2)
                    if reference is not None:
                        drawn += draw_series(ax, t, reference[:, i, k], color="k", lw=0.7, ls="--")
                    if limits is not None:
                        drawn += [ax.axhline(b, color="C3", ls="--", lw=1) for b in limits[i, k] if np.isfinite(b)]
                    if k == 0:
                        ax.set_ylabel(page["ylabel"], fontsize=8)
                    ax.set_ylim(*_span(values[:, i, k], None if reference is None else reference[:, i, k], None if limits is None else limits[i, k]))
                    drawn += draw_ticks(ax, xlabels=i == N - 1)
            fig.suptitle(_M(page["title"]))
            fig.savefig(page["path"], dpi=fig.dpi, pil_kwargs=_PNG)
        finally:
            for artist in drawn:
                artist.remove()


def _limit_lines(max_values) -> np.ndarray | None:
    """(N, 3, 2) [-m, m] lines of per-axis limits ``max_values`` (N, 3), or None if none is finite."""
    m = np.asarray(max_values, dtype=float)
    return np.stack([-m, m], axis=-1) if np.isfinite(m).any() else None


def _displacement_page(run, path: Path) -> dict:
    return dict(values=run.displacement * 1e3, title=f"{run.cell.name}: joint displacement from the start", ylabel="displacement (mm)", path=path)


def _torque_page(run, path: Path) -> dict:
    limits = _limit_lines(run.cell.limits.max_torque)
    return dict(values=run.torque * 1e3, title=f"{run.cell.name}: motor torque ({run.distribution} distribution)", ylabel="torque (N mm)",
                path=path, limits=None if limits is None else limits * 1e3, color="C1")


def displacement_figure(run, path: Path) -> None:
    """Joint displacements S(t) in mm, like the paper's Fig. 4."""
    axis_grids(run.t, run.cell.names, [_displacement_page(run, path)])


def torque_figure(run, path: Path) -> None:
    """Motor torques in N mm, like the paper's Fig. 5."""
    axis_grids(run.t, run.cell.names, [_torque_page(run, path)])


def run_figure_calls(run, folder: Path) -> list:
    """displacement.png and torque.png of ``run`` into ``folder`` as drawing calls of
    :mod:`wingalign.report.worker` (plain data: no matplotlib is needed to make them)."""
    folder = Path(folder)
    pages = [_displacement_page(run, folder / "displacement.png"), _torque_page(run, folder / "torque.png")]
    return [("axis_grids", (run.t, list(run.cell.names), pages), {"dpi": RUN_DPI})]
