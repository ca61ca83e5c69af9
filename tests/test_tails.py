"""The outlier test's tail probabilities (metrology.tails) against scipy.special.

They replace scipy.special's chdtrc, fdtrc and ndtri in a command (its import costs more
than the fit); the oracle here is scipy itself, over the degrees of freedom and the range of
statistics the outlier test uses, far tails included (relative error, where p > 1e-300).
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy import special

from wingalign.metrology.tails import betainc, chi2_sf, f_sf, norm_isf

X = np.concatenate([[0.0, 1e-12, 1e-6], np.logspace(-4, 3.1, 400)])  # chi2 up to 1259: p down to ~1e-273


def _rel(a, b):
    a, b = np.asarray(a), np.asarray(b)
    ok = b > 1e-300
    return np.max(np.abs(a[ok] - b[ok]) / b[ok]) if ok.any() else 0.0


@pytest.mark.parametrize("r", [1, 2, 3, 4, 5, 6, 9])
def test_chi2_sf_equals_scipy(r):
    assert _rel(chi2_sf(r, X), special.chdtrc(r, X)) < 1e-12


def test_chi2_sf_zero_dof_and_broadcasting():
    r = np.array([0, 1, 2, 3])
    np.testing.assert_array_equal(chi2_sf(r, np.zeros(4)), [1, 1, 1, 1])
    np.testing.assert_allclose(chi2_sf(r[1:, None], X[None, :50]), special.chdtrc(r[1:, None], X[None, :50]), rtol=1e-12)
    with pytest.raises(ValueError, match="integers"):
        chi2_sf(1.5, 2.0)


@pytest.mark.parametrize("d1", [1, 2, 3])
@pytest.mark.parametrize("d2", [1, 2, 3, 5, 10, 27, 100, 997])
def test_f_sf_equals_scipy(d1, d2):
    f = np.concatenate([[0.0, 1e-9], np.logspace(-6, 8, 300)])
    ref = special.fdtrc(d1, d2, f)
    got = f_sf(d1, d2, f)
    # the oracle's own error: scipy 1.13.1 (the floor) is 4.2e-10 off at (1, 997, f = 1e-9)
    # against mpmath at 40 digits (scipy 1.17.1: 1.4e-13; f_sf: 4.0e-12 on both)
    tol = 1e-9 if (d1, d2) == (1, 997) else 1e-10
    assert _rel(got, ref) < tol, (d1, d2)


def test_f_sf_nan_and_nonpositive():
    np.testing.assert_array_equal(f_sf(3, 10, np.array([-1.0, 0.0])), [1.0, 1.0])
    assert np.isnan(f_sf(3, 10, np.nan))


def test_betainc_equals_scipy_on_both_sides_of_the_symmetry():
    rng = np.random.default_rng(5)
    a, b, x = rng.uniform(0.5, 300, 500), rng.choice([0.5, 1.0, 1.5], 500), rng.uniform(0, 1, 500)
    assert _rel(betainc(a, b, x), special.betainc(a, b, x)) < 1e-10
    np.testing.assert_array_equal(betainc(2.0, 1.5, np.array([0.0, 1.0])), [0.0, 1.0])


def test_norm_isf_equals_scipy_down_to_1e300():
    p = np.concatenate([np.logspace(-300, np.log10(0.5), 600), [0.25, 0.5, 0.75]])
    np.testing.assert_allclose(norm_isf(p), -special.ndtri(p), rtol=1e-13, atol=1e-15)
    assert np.isnan(norm_isf(np.array([0.0, 1.0, np.nan]))).all()


def test_outlier_scores_import_no_scipy_special():
    """A fresh process fitting points loads neither scipy.special nor scipy.spatial (the point of this module)."""
    import subprocess
    import sys

    code = ("import sys, numpy as np; from wingalign.metrology import fit, stats; from wingalign.core import rotations, trajectory; "
            "print(sorted(m for m in sys.modules if m.startswith(('scipy.special', 'scipy.spatial'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]", out
