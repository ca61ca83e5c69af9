"""The min/max envelope that thins the figures' lines (wingalign.report.envelope).

Against a plain Python loop over the buckets (the definition): each bucket's min and max
are kept exactly, in time order, with the first and last samples; nothing is lost in
spikes, NaN gaps stay gaps, and the drawn matplotlib line holds the series' extremes.
"""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from wingalign.report.envelope import envelope, envelope_indices


def bucket_extremes(y, buckets):
    """(min, max) of each bucket, by a loop: buckets of ceil(T / buckets) samples."""
    size = -(-len(y) // buckets)
    return [(y[a:a + size].min(), y[a:a + size].max()) for a in range(0, len(y), size)]


@settings(max_examples=200, deadline=None)
@given(hnp.arrays(np.float64, st.integers(1, 3000), elements=st.floats(-1e9, 1e9, allow_nan=False)), st.integers(1, 400))
def test_envelope_keeps_each_buckets_min_and_max_exactly(y, buckets):
    idx = envelope_indices(y, buckets)
    T = len(y)
    assert idx[0] == 0 and idx[-1] == T - 1
    assert np.all(np.diff(idx) >= 0)  # time order
    assert y[idx].min() == y.min() and y[idx].max() == y.max()
    if T <= 2 * buckets + 2:
        np.testing.assert_array_equal(idx, np.arange(T))
        return
    assert len(idx) <= 2 * buckets + 2
    size = -(-T // buckets)
    for b, (lo, hi) in enumerate(bucket_extremes(y, buckets)):
        inside = idx[(idx >= b * size) & (idx < (b + 1) * size)]
        assert y[inside].min() == lo and y[inside].max() == hi


def test_spike_and_columns():
    t = np.linspace(0.0, 1.0, 200_001)
    y = np.stack([np.sin(40 * t), np.cos(7 * t), t**2], axis=1)
    y[31_337, 0] = 5.0
    y[120_000, 1] = -9.0
    tk, yk = envelope(t, y, 350)
    assert yk.shape == tk.shape == (702, 3)
    for k in range(3):  # the same as the column alone, and the extremes survive
        idx = envelope_indices(y[:, k], 350)
        np.testing.assert_array_equal(yk[:, k], y[idx, k])
        np.testing.assert_array_equal(tk[:, k], t[idx])
        assert yk[:, k].max() == y[:, k].max() and yk[:, k].min() == y[:, k].min()
    assert 31_337 in envelope_indices(y[:, 0], 350)


def test_nan_gap_is_kept():
    y = np.sin(np.linspace(0, 20, 10_000))
    y[5_000:5_100] = np.nan
    _, yk = envelope(np.arange(10_000.0), y, 100)
    assert np.isnan(yk).any()
    assert np.nanmax(yk) == np.nanmax(y) and np.nanmin(yk) == np.nanmin(y)


def test_drawn_line_holds_the_extremes(tmp_path):
    from wingalign.report import plots

    t = np.linspace(0.0, 20.0, 100_001)
    y = np.sin(3 * t) + 1e-3 * np.random.default_rng(1).normal(size=t.size)
    y[77_777] = 4.0
    fig, axs = plots.figure_grid(1, 3)
    (line,) = plots.draw_series(axs[0, 0], t, y)
    yd = np.asarray(line.get_ydata())
    assert len(yd) <= 2 * axs[0, 0].get_window_extent().width + 2
    assert yd.max() == 4.0 and yd.min() == y.min()
    plots.save(fig, tmp_path / "f.png")
    assert (tmp_path / "f.png").stat().st_size > 1000
