"""The tolerance verdict: deviations of the target points and their confidence.

Checked against closed forms: with a translation-only covariance s^2 I the deviation of
every point is |e + x|, x ~ N(0, s^2 I), whose probability of staying within tol is the
non-central chi-square CDF; the first-order sigma against finite differences.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from wingalign.core.rotations import euler313_to_matrix, rotvec_to_matrix
from wingalign.session.tolerance import Tolerance, deviation

P = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.5], [-1.0, -1.0, 0.3]])


def test_deviation_is_the_distance_between_fitted_and_target_points():
    target = np.array([0.1, 0.2, 1.0, 0.3, 0.2, -0.1])
    R_t = euler313_to_matrix(target[3:])
    dR = rotvec_to_matrix(np.array([1e-4, -2e-4, 5e-5]))
    R, X = dR @ R_t, target[:3] + np.array([3e-5, 0.0, -1e-5])
    dev = deviation("ABCD", P, R, X, np.zeros((6, 6)), target, Tolerance(1e-3))
    expect = np.linalg.norm(P @ R.T + X - (P @ R_t.T + target[:3]), axis=1)
    np.testing.assert_allclose(dev.distance, expect, rtol=1e-12)
    assert dev.max == pytest.approx(expect.max())
    assert dev.angle == pytest.approx(np.linalg.norm([1e-4, -2e-4, 5e-5]), rel=1e-9)
    assert dev.confidence == 1.0 and dev.in_tolerance  # no uncertainty, inside
    assert not deviation("ABCD", P, R, X, np.zeros((6, 6)), target, Tolerance(expect.max() * 0.99)).in_tolerance
    # the angle tolerance is applied when given
    assert not deviation("ABCD", P, R, X, np.zeros((6, 6)), target, Tolerance(1e-3, angle=1e-4)).in_tolerance


@pytest.mark.parametrize("offset, s, tol", [(10e-6, 10e-6, 30e-6), (25e-6, 10e-6, 30e-6), (0.0, 20e-6, 30e-6)])
def test_confidence_matches_the_noncentral_chi_square(offset, s, tol):
    target = np.zeros(6)
    Pone = P[:1]
    cov = np.zeros((6, 6))
    cov[:3, :3] = s**2 * np.eye(3)
    dev = deviation("A", Pone, np.eye(3), np.array([offset, 0, 0]), cov, target, Tolerance(tol))
    exact = stats.ncx2.cdf(tol**2 / s**2, df=3, nc=offset**2 / s**2) if offset else stats.chi2.cdf(tol**2 / s**2, df=3)
    assert dev.confidence == pytest.approx(exact, abs=1e-8)
    assert dev.in_tolerance == (dev.confidence >= 0.95)


def test_first_order_sigma_matches_sampled_spread():
    rng = np.random.default_rng(3)
    A = rng.normal(size=(6, 6))
    cov = (A @ A.T) * 1e-11
    R, X = euler313_to_matrix([0.2, 0.1, -0.3]), np.array([0.3, 0.1, 0.9])
    target = np.concatenate([X - [2e-4, 1e-4, 0], [0.2, 0.1, -0.3]])
    dev = deviation("ABCD", P, R, X, cov, target, Tolerance(1e-3))
    d = rng.multivariate_normal(np.zeros(6), cov, size=20000)
    Rs = rotvec_to_matrix(d[:, 3:]) @ R
    pts = np.einsum("sij,kj->ski", Rs, P) + X + d[:, None, :3]
    R_t = euler313_to_matrix(target[3:])
    dist = np.linalg.norm(pts - (P @ R_t.T + target[:3]), axis=-1)
    np.testing.assert_allclose(dev.sigma, dist.std(axis=0), rtol=0.05)
