"""The light ticks of the figure grids (report.ticks) against matplotlib's own ticks.

The grids switch matplotlib's tick objects off and draw grid lines and labels as a few
plain artists. Their values must be those matplotlib's locator puts inside the view, and
their labels read as matplotlib's formatter writes them (up to its minus sign).
"""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from wingalign.report import plots, ticks  # noqa: E402

VIEWS = [(-1.0, 21.0), (-101.3, 4.9), (15.5, 16.2), (36.98, 37.14), (-2.2e-3, 3.1e-3), (0.0, 1.0), (-7.5, -2.5), (1e6, 3e6), (-0.4, 0.4)]


@pytest.mark.parametrize("lo, hi", VIEWS)
def test_values_and_labels_are_matplotlibs(lo, hi):
    fig, ax = plt.subplots()
    ax.yaxis.set_major_locator(MaxNLocator(nbins=ticks.NBINS, steps=list(ticks.STEPS)))
    ax.set_ylim(lo, hi)
    fig.canvas.draw()
    ref = [(t.get_loc(), t.label1.get_text()) for t in ax.yaxis.get_major_ticks() if lo <= t.get_loc() <= hi]
    plt.close(fig)
    vals = ticks.tick_values(lo, hi)
    np.testing.assert_allclose(vals, [v for v, _ in ref], rtol=0, atol=1e-12 * (hi - lo))
    labels = ticks.tick_labels(vals)
    for (v, txt), mine in zip(ref, labels):
        assert float(mine) == pytest.approx(v, rel=1e-9, abs=1e-12 * (hi - lo))
        if "e" not in mine and "×" not in txt and not ax.yaxis.get_major_formatter().get_offset():
            assert mine == txt.replace("\N{MINUS SIGN}", "-"), (lo, hi, labels, [t for _, t in ref])


def test_labels_of_a_step_keep_its_decimals_and_no_negative_zero():
    assert ticks.tick_labels([-5.0, -2.5, 0.0, 2.5]) == ["-5.0", "-2.5", "0.0", "2.5"]
    assert ticks.tick_labels([-0.0000000001, 1.0]) == ["0", "1"]
    assert ticks.tick_labels([]) == []
    assert len(ticks.tick_values(1.0, 1.0)) == 0 and len(ticks.tick_values(0.0, np.nan)) == 0


def test_grid_figure_draws_no_tick_objects_and_its_labels(tmp_path):
    """Every axes of the grid: no matplotlib tick located, the labels drawn as texts at the
    locator's values, removed with the page (the grid is reused by the next figure)."""
    t = np.linspace(0, 20, 2001)
    values = np.stack([np.sin(t * (1 + k)) * 10 ** k for k in range(6)], axis=1).reshape(-1, 2, 3)
    plots.axis_grid(t, values, ["A", "B"], title="x", ylabel="y", path=tmp_path / "a.png")
    fig, axs = plots._names_grid(["A", "B"], 110)
    for ax in axs.flat:
        assert len(ax.yaxis.get_majorticklocs()) == 0 and len(ax.xaxis.get_majorticklocs()) == 0
        assert not ax.texts and not ax.collections  # the page's ticks went with its lines
    assert (tmp_path / "a.png").stat().st_size > 10_000
    ax = axs[1, 2]
    drawn = ticks.draw_ticks(ax, xlabels=True)
    lo, hi = ax.get_ylim()
    ys = [a.get_position()[1] for a in drawn if hasattr(a, "get_text") and a.get_ha() == "right"]
    np.testing.assert_allclose(ys, ticks.tick_values(lo, hi))
    for a in drawn:
        a.remove()
