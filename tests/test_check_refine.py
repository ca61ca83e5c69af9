"""The check's refinement between samples against an independent reference: dense sampling.

The reference is the same move simulated at a rate 200-2000 times the check's and checked
at its samples only (no refinement): its minimum margin of each limit is the true one to
within the margin's change between neighbouring dense samples. The refined check at the
coarse rate must reach it (as low, up to roundoff) and not go below it by more than that
change. The unrefined coarse check misses peaks (shown, so the comparison can fail).
Also :func:`wingalign.check.refine.minimize_brackets` against functions with known minima.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from wingalign.check.limits import check_run
from wingalign.check.refine import minimize_brackets
from wingalign.core.simulate import simulate_numpy

START = (3e-3, -2e-3, 2.5e-3, math.radians(0.2), math.radians(-0.15), math.radians(0.1))


def _entries(res):
    return {(p, a, q): e for p, axes in res.margins.items() for a, qs in axes.items() for q, e in qs.items() if q != "rms_torque"}


def _dense_bounds(run, res):
    """{key: (dense minimum margin, its allowance)}: the allowance is twice the largest
    change of that margin between neighbouring dense samples around its minimum."""
    from wingalign.check.limits import run_margins

    series = run_margins(run)
    T = len(run.t)
    out = {}
    names = {q: [n for n in series if n == q or (q == "stroke" and n.startswith("stroke"))] for q in
             ("stroke", "speed", "accel", "force", "torque", "motor_speed", "hold", "min_press", "no_slip")}
    cell = run.cell
    for (pos, axis, q), e in _entries(res).items():
        i = cell.names.index(pos)
        best = None
        for n in names[q]:
            m = series[n][2]
            col = m[:, i] if axis == "contact" else m[:, i, "xyz".index(axis)]
            j = int(np.argmin(col))
            lo, hi = max(j - 2, 0), min(j + 3, T)
            allow = 2.0 * np.abs(np.diff(col[lo:hi])).max() + 1e-12
            if best is None or col[j] < best[0]:
                best = (float(col[j]), float(allow))
        out[(pos, axis, q)] = best
    return out


@pytest.mark.parametrize("move, coarse, dense", [
    ("correction", 10.0, 20000.0),  # the session's correction, 21 samples: peaks between them
    ("correction", 100.0, 20000.0),  # at the cell's own rate
    ("turn", 10.0, 20000.0),  # 4 degrees about a skew axis: the joint speeds are far from quintic
])
def test_refined_margins_reach_the_dense_reference(limits_cell, move, coarse, dense):
    if move == "correction":
        c = limits_cell.with_move(start=np.array(START), target=np.zeros(6), duration=2.0, path="geodesic")
    else:
        c = limits_cell.with_move(start=np.zeros(6), target=np.array([2e-3, 0, 1e-3, *np.radians([2.0, 3.0, -1.5])]), duration=2.0,
                                  path="geodesic")
    refined = _entries(check_run(simulate_numpy(c, coarse)))
    raw = _entries(check_run(simulate_numpy(c, coarse), refine=False))
    dense_run = simulate_numpy(c, dense)
    ref = _dense_bounds(dense_run, check_run(dense_run, refine=False))
    assert set(refined) == set(ref) and len(ref) > 20
    missed = 0
    for key, (m_dense, allow) in ref.items():
        m = refined[key]["margin_pct"] / 100.0
        assert m <= m_dense + 1e-12 * (1 + abs(m_dense)), (key, m, m_dense)  # found at least the dense minimum
        assert m >= m_dense - allow, (key, m, m_dense, allow)  # and not below what lies between dense samples
        missed += raw[key]["margin_pct"] / 100.0 > m_dense + allow
    if coarse == 10.0:
        assert missed >= 5  # the samples alone miss these peaks: the comparison can fail


def test_refined_optimal_margins_reach_the_dense_reference(limits_cell):
    """The optimal distribution (one QP per trial time), without friction: with it, the
    axes' Coulomb terms switch as each speed crosses its 1e-12 m/s deadband in the last
    ~10 us of the move, and the QP's forces jump there (a real extremum, found by the
    refinement, that no practical dense grid samples)."""
    from wingalign.check.optimal import simulate_optimal

    c = limits_cell.with_move(start=np.array(START), target=np.zeros(6), duration=2.0, path="geodesic")
    refined = _entries(check_run(simulate_optimal(c, 10.0, friction=False, on_infeasible="nan")))
    dense_run = simulate_optimal(c, 2000.0, friction=False, on_infeasible="nan")
    ref = _dense_bounds(dense_run, check_run(dense_run, refine=False))
    for key, (m_dense, allow) in ref.items():
        m = refined[key]["margin_pct"] / 100.0
        assert m_dense - allow <= m <= m_dense + 1e-9, (key, m, m_dense, allow)


def test_minimize_brackets_against_known_minima():
    rng = np.random.default_rng(3)
    C = 200
    c0 = rng.uniform(0.1, 0.9, C)  # true minimisers
    kind = np.arange(C) % 4

    def f(idx, u):
        z = u - c0[idx]
        k = kind[idx]
        val = np.select([k == 0, k == 1, k == 2, k == 3],
                        [z**2, np.cosh(3 * z) - 1, np.abs(z), np.where(z < 0, -z, 1.0 + z)])  # smooth, smooth, kink, jump
        return np.vstack([val, u])

    a, b = np.zeros(C), np.ones(C)
    x0 = np.full(C, 0.5)
    f0 = f(np.arange(C), x0)
    x, F, steps = minimize_brackets(f, a, b, x0, f0[0], f0[1:])
    assert np.abs(x - c0).max() < 1e-6 and steps <= 60
    assert np.allclose(F[1], x)  # the carried row belongs to the best point
    smooth = kind < 2
    assert np.abs(x - c0)[smooth].max() < 1e-7 and F[0][smooth].max() < 1e-13
    # a minimum at an end of the bracket: approached to the tolerance
    x, F, _ = minimize_brackets(lambda idx, u: (u - 2.0) ** 2, np.zeros(3), np.ones(3), np.full(3, 0.5), np.full(3, 2.25))
    assert np.all(1 - x < 1e-6)

