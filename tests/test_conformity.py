"""Conformity probability (wingalign.metrology.conformity), checked against what we did not write.

- a sphere around an isotropic Gaussian: scipy's non-central chi-square distribution;
- an anisotropic, offset Gaussian: Monte Carlo (numpy's multivariate normal);
- a box: Monte Carlo;
- all points together: the Bonferroni bound never above a Monte Carlo of the joint event;
- the rotation: the session's confidence against a Monte Carlo of the full, non-linear
  posture (rotation matrices from sampled rotation vectors); the same with the rotational
  part of the covariance dropped is far off, so the test fails if it is dropped.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from wingalign.core.rotations import euler313_to_matrix, rotvec_to_matrix
from wingalign.metrology.conformity import (Box, Sphere, all_within, box_probability, conformity, point_jacobians, propagate,
                                            smallest_radius, sphere_probability)
from wingalign.session.tolerance import Tolerance, deviation


@pytest.mark.parametrize("offset, s, r", [(0.0, 10e-6, 30e-6), (10e-6, 10e-6, 30e-6), (25e-6, 10e-6, 30e-6),
                                          (40e-6, 10e-6, 60e-6), (0.0, 20e-6, 100e-6), (90e-6, 5e-6, 100e-6)])
def test_sphere_matches_the_noncentral_chi_square(offset, s, r):
    p = sphere_probability([[0.0, offset, 0.0]], [s * s * np.eye(3)], r)[0]
    exact = stats.ncx2.cdf(r**2 / s**2, df=3, nc=offset**2 / s**2) if offset else stats.chi2.cdf(r**2 / s**2, df=3)
    assert p == pytest.approx(exact, abs=1e-8)


def test_sphere_of_an_anisotropic_offset_gaussian_matches_monte_carlo():
    rng = np.random.default_rng(5)
    A = rng.normal(size=(4, 3, 3)) * 1e-5
    C = A @ np.swapaxes(A, -1, -2)
    C[3] = np.diag([1e-10, 1e-12, 0.0])  # a flat direction and a zero one
    m = rng.normal(size=(4, 3)) * 1e-5
    p = sphere_probability(m, C, 4e-5)
    n = 400_000
    for k in range(4):
        z = rng.multivariate_normal(m[k], C[k], size=n, method="eigh")
        mc = float((np.linalg.norm(z, axis=1) <= 4e-5).mean())
        assert p[k] == pytest.approx(mc, abs=4 * np.sqrt(mc * (1 - mc) / n) + 1e-4)


def test_box_matches_monte_carlo():
    rng = np.random.default_rng(6)
    A = rng.normal(size=(3, 3)) * 1e-5
    C = A @ A.T
    m = np.array([1e-5, -5e-6, 2e-6])
    axes = euler313_to_matrix([0.3, 0.4, -0.2])
    half = np.array([3e-5, 2e-5, 4e-5])
    p = box_probability([m], [C], axes, half)[0]
    z = rng.multivariate_normal(m, C, size=400_000) @ axes.T
    mc = float((np.abs(z) <= half).all(axis=1).mean())
    assert p == pytest.approx(mc, abs=4 * np.sqrt(mc * (1 - mc) / 400_000) + 1e-4)
    assert conformity([m], [C], Box(axes, half)).probability == pytest.approx(p, abs=1e-5)  # Genz's integration, within its error


def test_the_bound_for_all_points_never_exceeds_the_joint_probability():
    rng = np.random.default_rng(7)
    P = rng.normal(size=(8, 3))
    A = rng.normal(size=(6, 6)) * 1e-5
    C6 = A @ A.T
    J = point_jacobians(P)
    Ck = propagate(J, C6)
    e = rng.normal(size=(8, 3)) * 1e-5
    for r in (4e-5, 6e-5, 1e-4):
        c = conformity(e, Ck, Sphere(r))
        d = rng.multivariate_normal(np.zeros(6), C6, size=200_000)
        pts = e + np.einsum("kij,sj->ski", J, d)
        mc = float((np.linalg.norm(pts, axis=-1) <= r).all(axis=1).mean())
        assert c.probability <= mc + 3 * np.sqrt(max(mc * (1 - mc), 1e-6) / 200_000)
        assert c.probability >= mc - c.points.size * (1 - c.points.min()) - 1e-3  # the bound is not far off
        assert all_within(c.points) == c.probability


def test_smallest_radius_is_where_the_probability_reaches_the_confidence():
    C = np.broadcast_to(np.diag([4e-10, 1e-10, 2.5e-11]), (3, 3, 3))
    r = smallest_radius(C, 0.95)
    assert conformity(np.zeros((3, 3)), C, Sphere(r)).probability >= 0.95
    assert conformity(np.zeros((3, 3)), C, Sphere(0.99 * r)).probability < 0.95


def _nonlinear_confidence(P, R, X, C6, target, tol, n=200_000, seed=8):
    rng = np.random.default_rng(seed)
    d = rng.multivariate_normal(np.zeros(6), C6, size=n)
    Rs = rotvec_to_matrix(d[:, 3:]) @ R
    pts = np.einsum("sij,kj->ski", Rs, P) + X + d[:, None, :3]
    R_t = euler313_to_matrix(target[3:])
    dist = np.linalg.norm(pts - (P @ R_t.T + target[:3]), axis=-1)
    ok = dist <= tol
    return ok.mean(axis=0), float(ok.all(axis=1).mean())


def test_the_rotational_uncertainty_counts():
    """A wing 3 m across whose orientation is known to 20 urad: the rotation moves its tips by
    30 um (1 sigma), six times its 5 um position uncertainty. The session's confidence (each
    point's, and the bound for all) agrees with a Monte Carlo of the full posture; with the
    rotational block of the covariance dropped it would not."""
    P = np.array([[1.5, 0.0, 0.0], [-1.5, 0.0, 0.0], [0.0, 1.5, 0.0], [0.0, -1.5, 0.2]])
    target = np.array([0.1, 0.2, 1.0, 0.3, 0.2, -0.1])
    R = euler313_to_matrix(target[3:])
    X = target[:3] + np.array([5e-6, -5e-6, 0.0])
    C6 = np.diag([5e-6**2] * 3 + [2e-5**2] * 3)
    tol = Tolerance(8e-5)  # the truth: P(all four within) = 0.92, not shown at 95 %
    dev = deviation("ABCD", P, R, X, C6, target, tol)
    per_point, joint = _nonlinear_confidence(P, R, X, C6, target, tol.position)
    J = point_jacobians(P @ R.T)
    e = dev.vectors
    p = sphere_probability(e, propagate(J, C6), tol.position)
    np.testing.assert_allclose(p, per_point, atol=2e-3)
    assert joint - 0.1 <= dev.confidence <= joint + 3e-3 and not dev.in_tolerance
    assert 0.90 < joint < 0.94
    # the teeth: without the rotational part the probabilities are far from the truth
    C_pos = C6.copy()
    C_pos[3:, :] = C_pos[:, 3:] = 0.0
    wrong = sphere_probability(e, propagate(J, C_pos), tol.position)
    assert np.min(np.abs(wrong - per_point)) > 0.02  # ten times the tolerance of the check above
    blind = deviation("ABCD", P, R, X, C_pos, target, tol)
    assert blind.confidence - joint > 0.05 and blind.in_tolerance  # it would be a false "in tolerance"
