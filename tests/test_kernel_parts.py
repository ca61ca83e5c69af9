"""Parts of the compiled inverse kernel checked on their own: its sin/cos (quarter turns
and a series, no call) against the C library's, its refusal of angles beyond that sin/cos'
reach, and its reuse of a cell's constants (only for the same, unchangeable cell object).
The whole kernel against the numpy reference is tests/test_kernel.py."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from numba import njit

import wingalign
from wingalign.core import kernel
from wingalign.core.simulate import simulate_numpy
from wingalign.model.errors import InputError

_cos_sin = kernel._cos_sin


@njit
def _cos_sin_many(x):
    c = np.empty_like(x)
    s = np.empty_like(x)
    for i in range(x.size):
        c[i], s[i] = _cos_sin(x[i])
    return c, s


def test_cos_sin_within_two_ulp_of_the_c_library():
    rng = np.random.default_rng(7)
    quarter = math.pi / 4
    reach = kernel.TRIG_REACH
    k = np.arange(-3000.0, 3000.0)
    x = np.concatenate([
        np.linspace(-1.0, 1.0, 200_001),  # the plain series (|x| <= pi/4) and the first quarter turns
        rng.uniform(-quarter, quarter, 100_000),
        rng.uniform(-40.0, 40.0, 100_000),
        rng.uniform(-reach, reach, 100_000),  # the reduction by quarter turns, to TRIG_REACH
        k * (math.pi / 2), np.nextafter(k * (math.pi / 2), np.inf),  # next to multiples of pi/2: r near 0
        (k + 0.5) * (math.pi / 2),  # halfway: |r| near pi/4, the quadrant decided by rounding
        [0.0, -0.0, 1e-300, -1e-300, 1e-8, quarter, -quarter, reach, -reach],
    ])
    c, s = _cos_sin_many(x)
    want_c = np.array([math.cos(v) for v in x])
    want_s = np.array([math.sin(v) for v in x])
    # 2 ulp of the value, or of 1e-16 where the value itself is near 0 (next to k pi/2)
    tol_c = 2 * np.maximum(np.spacing(np.abs(want_c)), 1e-32)
    tol_s = 2 * np.maximum(np.spacing(np.abs(want_s)), 1e-32)
    assert np.all(np.abs(c - want_c) <= tol_c), x[np.argmax(np.abs(c - want_c) / tol_c)]
    assert np.all(np.abs(s - want_s) <= tol_s), x[np.argmax(np.abs(s - want_s) / tol_s)]
    # within pi/4 it is the series itself, within an ulp
    inner = np.abs(x) <= quarter
    assert np.all(np.abs(c - want_c)[inner] <= np.spacing(np.abs(want_c))[inner])
    assert np.all(np.abs(s - want_s)[inner] <= np.maximum(np.spacing(np.abs(want_s)), 5e-324)[inner])
    c_nan, s_nan = _cos_sin(math.nan)
    assert math.isnan(c_nan) and math.isnan(s_nan)


def test_angles_beyond_the_kernels_sin_cos_are_refused():
    cell = wingalign.load_cell(None).with_move(rate=20.0)
    far = np.array(cell.move.start)
    far[4] = 2 * kernel.TRIG_REACH
    with pytest.raises(InputError, match="an Euler angle beyond"):
        kernel.run_kernel(cell.with_move(start=far))
    kernel.run_kernel(cell.with_move(start=far, path="geodesic"))  # the geodesic path has no Euler sin/cos
    starts = np.zeros((2, 6))
    targets = np.zeros((2, 6))
    targets[1, 5] = -2 * kernel.TRIG_REACH
    with pytest.raises(InputError, match=r"targets\[1, 5\]"):
        kernel.simulate_many(cell, starts, targets, [1.0, 1.0], 3)
    kernel.simulate_many(cell, starts, targets, [1.0, 1.0], 3, path="geodesic")


def test_cell_constants_reused_only_for_the_same_frozen_cell():
    cell = wingalign.load_cell(None).with_move(rate=20.0)
    first = kernel._constants_of(cell)
    assert kernel._constants_of(cell) is first  # the same object: kept
    # a cell built with a writeable array is not kept: the array could change under it
    loose = dataclasses.replace(cell, attach=np.array(cell.attach) * 1.01)
    assert not kernel._frozen(loose)
    got = kernel._constants_of(loose)
    assert got is not first and kernel._last_constants[0] is not loose  # computed, not kept
    for a, b in zip(got, kernel._cell_constants(loose)):
        np.testing.assert_array_equal(a, b)
    loose.attach[0, 0] += 0.05  # changed in place: the next run must see it
    run = kernel.run_kernel(loose)
    ref = simulate_numpy(loose)
    assert np.max(np.abs(run.force - ref.force)) <= 1e-12 * np.max(np.abs(ref.force))
    # another cell object with the same content is computed afresh, to the same constants
    other = cell.with_move(rate=20.0)
    assert other is not cell
    again = kernel._constants_of(other)
    assert again is not first and kernel._last_constants[0] is other  # computed for it, and kept for it
    for a, b in zip(again, first):
        np.testing.assert_array_equal(a, b)
