"""Timing helpers shared by the benchmark scripts (benchmarks/bench_*.py).

Not a benchmark itself (its name does not match ``bench_*.py``, the glob of ``make bench``).
A script imports it by its own folder, so that it runs standalone from anywhere::

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from _timing import timeit  # noqa: E402

All times are wall clock (time.perf_counter), in seconds.
"""
from __future__ import annotations

import time

import numpy as np

__all__ = ["timeit", "best"]


def timeit(f, repeat: int, warm: int = 1):
    """(median, min) seconds of f() over `repeat` calls after `warm` excluded calls."""
    for _ in range(warm):
        f()
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()  # the result is dropped at once: the next call can reuse its memory
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts)), float(np.min(ts))


def best(f, repeat: int, warm: int = 1):
    """(min seconds, result of the last call) of f() over `repeat` calls after `warm`
    excluded calls (warm-up: imports, caches, JIT)."""
    last = [None]

    def call():
        last[0] = f()

    _, mn = timeit(call, repeat, warm)
    return mn, last[0]
