"""The session's posture estimate (wingalign.session.estimate), checked against what we did not write.

- two readings of a still wing joined = the joint weighted fit of all their points
  (metrology.fit.fit_points on the stacked points: an independent path, iterative on SO(3));
- the normalised innovation squared of consistent measurements is chi-square with 6
  degrees of freedom (its mean and the false-alarm rate at the gate against scipy's
  chi-square), and a bumped wing is noticed: the estimate restarts from the new reading;
- a commanded move shifts the mean by the move and widens the covariance by its stated
  uncertainty.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest
from scipy import stats

from wingalign.core.rotations import euler313_to_matrix, rotvec_to_matrix
from wingalign.metrology.fit import fit_points
from wingalign.session.estimate import GATE, MoveUncertainty, first, predict_move, update
from wingalign.virtual.tracker import TrackerSpec, points_in_cell

P = np.array([[0.5, 1.1, 1.2], [-0.45, 1.32, 1.25], [0.25, -1.5, 1.1], [0.1, 0.3, 1.4], [0.6, -0.4, 1.0], [-0.5, -0.2, 1.3]])
TARGET = np.array([0.0, 0.0, 0.0, 0.02, 0.01, -0.03])


def _reading(rng, posture):
    Q = points_in_cell(P, posture)
    sig = TrackerSpec().sigma(Q)
    return Q + rng.standard_normal(Q.shape) * sig[:, None], np.einsum("k,ij->kij", sig**2, np.eye(3))


def _fit(Q, cov):
    return fit_points([f"p{i}" for i in range(len(P))], P, Q, cov)


def test_two_readings_of_a_still_wing_are_their_joint_fit():
    rng = np.random.default_rng(1)
    true = TARGET + np.array([3e-4, -2e-4, 1e-4, 2e-4, -1e-4, 3e-4])
    (Q1, C1), (Q2, C2) = _reading(rng, true), _reading(rng, true)
    est = update(first(_fit(Q1, C1), TARGET, "m1"), _fit(Q2, C2), TARGET, "m2")
    names = [f"p{i}#{j}" for j in (1, 2) for i in range(len(P))]
    joint = fit_points(names, np.concatenate([P, P]), np.concatenate([Q1, Q2]), np.concatenate([C1, C2]))
    R, X = est.posture(TARGET)
    np.testing.assert_allclose(X, joint.X, atol=2e-8)  # metres: 0.02 um, against a 10 um sigma
    dR = R @ joint.R.T
    assert np.linalg.norm(dR - np.eye(3)) < 2e-8
    np.testing.assert_allclose(est.covariance, joint.covariance, rtol=1e-3, atol=1e-3 * np.abs(joint.covariance).max())
    assert est.made_of == ("m1", "m2") and est.still == 2 and not est.reset
    # and the covariance of one reading halves
    np.testing.assert_allclose(est.covariance, _fit(Q1, C1).covariance / 2, rtol=0.05, atol=0.05 * np.abs(joint.covariance).max())


@dataclass
class _Fit:
    R: np.ndarray
    X: np.ndarray
    covariance: np.ndarray


def _draw_fit(rng, delta, C):
    d = delta + rng.multivariate_normal(np.zeros(6), C)
    R_t = euler313_to_matrix(TARGET[3:])
    return _Fit(rotvec_to_matrix(d[3:]) @ R_t, TARGET[:3] + d[:3], C)


def test_the_consistency_test_is_chi_square_and_notices_a_bumped_wing():
    rng = np.random.default_rng(2)
    A = rng.normal(size=(6, 6))
    C = (A @ A.T + 6 * np.eye(6)) * 1e-11
    truth = np.array([1e-5, -2e-5, 0.0, 1e-5, 0.0, -1e-5])
    nis, resets, n = [], 0, 1500
    for _ in range(n):
        est = update(first(_draw_fit(rng, truth, C), TARGET, "a"), _draw_fit(rng, truth, C), TARGET, "b")
        nis.append(est.nis)
        resets += est.reset
    assert np.mean(nis) == pytest.approx(6.0, rel=0.05)  # E chi2(6) = 6
    assert stats.kstest(nis, stats.chi2(6).cdf).pvalue > 0.001
    rate = resets / n
    assert rate <= (1 - GATE) + 4 * np.sqrt((1 - GATE) / n)
    # a wing bumped by 1 mm between two readings: the estimate restarts from the second
    bumped = _draw_fit(rng, truth + np.array([1e-3, 0, 0, 0, 0, 0]), C)
    est = update(first(_draw_fit(rng, truth, C), TARGET, "a"), bumped, TARGET, "b")
    assert est.reset and est.made_of == ("b",) and est.nis > stats.chi2.ppf(GATE, 6)
    np.testing.assert_allclose(est.covariance, C)
    assert "disagrees" in est.notes[0]


def test_a_move_shifts_the_estimate_and_adds_its_own_uncertainty():
    rng = np.random.default_rng(3)
    C = np.diag([1e-10] * 3 + [4e-11] * 3)
    est = first(_draw_fit(rng, np.array([2e-3, -1e-3, 5e-4, 1e-3, 0.0, -5e-4]), C), TARGET, "m1")
    mu = MoveUncertainty(position=3e-6, angle=2e-6, fraction=1e-3)
    after = predict_move(est, est.mean, np.zeros(6), mu, "move 1")
    np.testing.assert_allclose(after.mean, 0.0, atol=1e-15)
    expect = np.diag((np.array([3e-6] * 3 + [2e-6] * 3) + 1e-3 * np.abs(est.mean)) ** 2)
    np.testing.assert_allclose(after.covariance - est.covariance, expect, rtol=1e-12, atol=1e-30)
    assert after.made_of == ("m1", "move 1") and after.still == 0
