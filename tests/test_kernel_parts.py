"""Parts of the compiled inverse kernel checked on their own: its sin/cos (a series on
|x| <= pi/4, the C library beyond) against the C library's, and its reuse of a cell's
constants (only for the same, unchangeable cell object). The whole kernel against the
numpy reference is tests/test_kernel.py."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
from numba import njit

import wingalign
from wingalign.core import kernel
from wingalign.core.simulate import simulate_numpy

_cos_sin = kernel._cos_sin


@njit
def _cos_sin_many(x):
    c = np.empty_like(x)
    s = np.empty_like(x)
    for i in range(x.size):
        c[i], s[i] = _cos_sin(x[i])
    return c, s


def test_cos_sin_within_an_ulp_of_the_c_library():
    rng = np.random.default_rng(7)
    reach = math.pi / 4
    x = np.concatenate([
        np.linspace(-1.0, 1.0, 200_001),  # across the series' reach (pi/4) and beyond
        rng.uniform(-reach, reach, 100_000),
        rng.uniform(-40.0, 40.0, 10_000),  # the library's range reduction
        [0.0, -0.0, 1e-300, -1e-300, 1e-8, reach, -reach, np.nextafter(reach, 1.0), np.nextafter(-reach, -1.0)],
    ])
    c, s = _cos_sin_many(x)
    want_c = np.array([math.cos(v) for v in x])
    want_s = np.array([math.sin(v) for v in x])
    ulp_c = np.spacing(np.abs(want_c))
    ulp_s = np.maximum(np.spacing(np.abs(want_s)), 5e-324)
    assert np.all(np.abs(c - want_c) <= ulp_c), np.max(np.abs(c - want_c) / ulp_c)
    assert np.all(np.abs(s - want_s) <= ulp_s), np.max(np.abs(s - want_s) / ulp_s)
    c_nan, s_nan = _cos_sin(math.nan)
    assert math.isnan(c_nan) and math.isnan(s_nan)


def test_cell_constants_reused_only_for_the_same_frozen_cell():
    cell = wingalign.load_cell(None).with_move(rate=20.0)
    first = kernel._constants_of(cell)
    assert kernel._constants_of(cell) is first  # the same object: kept
    # a cell built with a writeable array is not kept: the array could change under it
    loose = dataclasses.replace(cell, attach=np.array(cell.attach) * 1.01)
    assert not kernel._frozen(loose)
    got = kernel._constants_of(loose)
    for a, b in zip(got, kernel._cell_constants(loose)):
        np.testing.assert_array_equal(a, b)
    loose.attach[0, 0] += 0.05  # changed in place: the next run must see it
    run = kernel.run_kernel(loose)
    ref = simulate_numpy(loose)
    assert np.max(np.abs(run.force - ref.force)) <= 1e-12 * np.max(np.abs(ref.force))
    # another cell object with the same content is computed afresh, to the same constants
    other = cell.with_move(rate=20.0)
    assert other is not cell
    for a, b in zip(kernel._constants_of(other), first):
        np.testing.assert_array_equal(a, b)
