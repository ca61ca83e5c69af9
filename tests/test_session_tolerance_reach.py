"""Which tolerance one measurement can show: the numbers docs/session.md gives.

A wing exactly on its target, measured by the virtual tracker (the paper's eight points,
independent noise per reading, fixed seeds): the share of readings whose fitted posture
shows it in tolerance with 95 % confidence. The reference is the wing's true posture (the
target itself): every reading of it should pass, and the share that fails is what the
tracker's noise costs.
"""
from __future__ import annotations

import numpy as np
import pytest
from paths import REPO

from wingalign.metrology.measurement import fit_pairs
from wingalign.metrology.pointfile import pair_points, read_points
from wingalign.session.tolerance import Tolerance, deviation
from wingalign.virtual.tracker import TrackerSpec, VirtualTracker

NOMINAL = read_points(REPO / "examples" / "wing-nominal.csv")
DRAWS = 100


def _shown(spec, tol, confidence=0.95, seed=0):
    """(share of readings shown in tolerance, median confidence, median fitted max deviation m)."""
    tracker = VirtualTracker(spec, np.random.default_rng(seed))
    conf, dmax = [], []
    for _ in range(DRAWS):
        ps = tracker.measure(NOMINAL.names, NOMINAL.xyz, np.zeros(6))
        fit = fit_pairs(pair_points(NOMINAL, ps), reference=np.zeros(3))
        d = deviation(NOMINAL.names, NOMINAL.xyz, fit.R, fit.X, fit.covariance, np.zeros(6), Tolerance(tol, confidence=confidence))
        conf.append(d.confidence)
        dmax.append(d.max)
    conf = np.array(conf)
    return float(np.mean(conf >= confidence)), float(np.median(conf)), float(np.median(dmax))


def test_default_tracker_shows_0_1_mm_but_not_0_05_mm_at_95_percent():
    shown, med, dmax = _shown(TrackerSpec(), 1e-4)
    assert shown >= 0.97 and 20e-6 < dmax < 40e-6  # an exact wing reads ~29 um off (median)
    shown, med, _ = _shown(TrackerSpec(), 5e-5)
    assert shown <= 0.03 and 0.6 < med < 0.9  # 0.05 mm: the confidence stalls near 0.76


@pytest.mark.parametrize("spec", [TrackerSpec(station=(0.0, -3.0, 1.5)),  # the tracker 3 m closer
                                  TrackerSpec(mpe_constant=7.5e-6, mpe_per_metre=3e-6)])  # a tracker twice as good
def test_0_05_mm_is_reachable_with_a_closer_or_better_tracker(spec):
    shown, _, _ = _shown(spec, 5e-5)
    assert shown >= 0.75
