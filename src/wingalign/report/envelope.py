"""Thinning time series to what the eye can see: the min/max envelope of equal buckets.

A line of T samples drawn a few hundred pixels wide shows, in each pixel column, only
the span between the smallest and the largest sample that falls in it. Keeping, for each
of ``buckets`` equal runs of consecutive samples, the sample of its minimum and the
sample of its maximum (in time order), plus the first and the last sample, draws the same
picture from at most ``2 * buckets + 2`` points per line, and loses no peak: the kept
values' minimum and maximum over each bucket are the bucket's own, exactly.

One vectorised pass over every column at once (no Python loop over buckets or lines).
Used by the static figures (:mod:`wingalign.report.plots`, :mod:`wingalign.report.servo_plots`)
and the report's plotly figures (:mod:`wingalign.report.figures`).
"""
from __future__ import annotations

import numpy as np

__all__ = ["envelope_indices", "envelope"]


def envelope_indices(y, buckets: int) -> np.ndarray:
    """Sample indices of the min/max envelope of each column of ``y``.

    y: (T,) or (T, K) samples, time leading (NaN propagates as in ``np.argmin``: a bucket
    holding a NaN keeps it, so gaps stay gaps). buckets: how many equal runs of samples.
    Returns (M,) or (M, K) int indices, non-decreasing down each column, M = 2 * buckets + 2
    (first sample, then each bucket's min and max in time order, then the last sample);
    when T <= M every sample is kept (M = T). Repeated indices draw nothing extra.
    """
    y = np.asarray(y)
    flat = y.ndim == 1
    Y = y[:, None] if flat else y.reshape(y.shape[0], -1)
    T, K = Y.shape
    buckets = max(int(buckets), 1)
    if T <= 2 * buckets + 2:
        idx = np.broadcast_to(np.arange(T)[:, None], (T, K))
        return np.ascontiguousarray(idx[:, 0] if flat else idx.reshape((T,) + y.shape[1:]))
    size = -(-T // buckets)  # samples per bucket (the last bucket is padded with the last sample)
    nb = -(-T // size)
    pad = nb * size - T
    if pad:
        Y = np.concatenate([Y, np.broadcast_to(Y[-1:], (pad, K))], axis=0)
    blocks = Y.reshape(nb, size, K)
    base = (np.arange(nb) * size)[:, None]
    lo = np.minimum(base + blocks.argmin(axis=1), T - 1)  # (nb, K): a padded copy maps to T - 1, the same value
    hi = np.minimum(base + blocks.argmax(axis=1), T - 1)
    pair = np.sort(np.stack([lo, hi], axis=1), axis=1).reshape(2 * nb, K)  # time order inside each bucket
    first = np.zeros((1, K), dtype=pair.dtype)
    last = np.full((1, K), T - 1, dtype=pair.dtype)
    idx = np.concatenate([first, pair, last], axis=0)
    return idx[:, 0] if flat else idx.reshape((idx.shape[0],) + y.shape[1:])


def envelope(t, y, buckets: int):
    """(t_kept, y_kept): the envelope of each column of ``y`` against the times ``t``.

    t: (T,). y: (T,) or (T, ...) with time leading. Returns arrays of shape (M,) or
    (M, ...) (the times per column: each column keeps its own samples), see
    :func:`envelope_indices`.
    """
    t = np.asarray(t)
    y = np.asarray(y)
    idx = envelope_indices(y, buckets)
    if y.ndim == 1:
        return t[idx], y[idx]
    return t[idx], np.take_along_axis(y, idx, axis=0)
