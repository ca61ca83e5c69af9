"""The geodesic orientation path and the Euler-313 output near theta = 0.

References: finite differences of the sampled rotation (omega = vee(R^T R')), the
boundary conditions of the quintic, the shortest-arc property (the geodesic turns no
more than any other path between the same rotations, here the paper's Euler path), and
the round trip angles -> matrix.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from wingalign.core.rotations import euler313_to_matrix, matrix_to_euler313, matrix_to_rotvec
from wingalign.core.trajectory import continuous_euler313, plan

U0 = np.array([0.050, 0.060, -0.035, 0.025, -0.022, 0.005])
TF = 20.0
SETTINGS = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
angles = st.tuples(st.floats(-np.pi, np.pi), st.floats(-1.2, 1.2), st.floats(-np.pi, np.pi))


def _vee(S):
    return np.stack([S[..., 2, 1] - S[..., 1, 2], S[..., 0, 2] - S[..., 2, 0], S[..., 1, 0] - S[..., 0, 1]], -1) / 2


@SETTINGS
@given(angles, angles)
def test_geodesic_axis_constant_and_boundary_conditions_exact(a0, af):
    Us = np.array([0.05, 0.06, -0.035, *a0])
    Uf = np.array([0.0, 0.0, 0.0, *af])
    t = np.linspace(0.0, TF, 401)
    mo = plan(Us, Uf, TF, t, path="geodesic")
    R0, Rf = euler313_to_matrix(Us[3:]), euler313_to_matrix(Uf[3:])
    assert np.abs(mo.R[0] - R0).max() < 1e-14
    assert np.abs(mo.R[-1] - Rf).max() < 1e-12
    for v in (mo.omega, mo.omegad, mo.Xd, mo.Xdd):
        assert np.abs(v[0]).max() == 0.0 and np.abs(v[-1]).max() < 1e-15
    # one fixed axis: the body rotation from the start is always along w
    w = matrix_to_rotvec(R0.T @ Rf)
    if np.linalg.norm(w) > 1e-6:
        rel = matrix_to_rotvec(np.swapaxes(R0, -1, -2) @ mo.R)
        assert np.abs(np.cross(rel, w)).max() < 1e-9 * max(1.0, np.linalg.norm(w))
        assert np.abs(np.cross(mo.omega, w)).max() < 1e-12
    # the rotation matrices stay orthonormal, det +1
    assert np.abs(mo.R @ np.swapaxes(mo.R, -1, -2) - np.eye(3)).max() < 1e-12


def test_geodesic_omega_matches_finite_differences_and_is_continuous():
    Uf = np.array([0.0, 0.0, 0.0, 0.4, 0.3, -0.2])
    t = np.linspace(0.0, TF, 4001)
    dt = t[1] - t[0]
    mo = plan(U0, Uf, TF, t, path="geodesic")
    # body angular velocity from the sampled R: vee(R_k^T (R_k+1 - R_k-1) / 2 dt)
    Rd = (mo.R[2:] - mo.R[:-2]) / (2 * dt)
    om_fd = _vee(np.swapaxes(mo.R[1:-1], -1, -2) @ Rd)
    scale = np.abs(mo.omega).max()
    assert np.abs(om_fd - mo.omega[1:-1]).max() < 1e-5 * scale
    omd_fd = (mo.omega[2:] - mo.omega[:-2]) / (2 * dt)
    assert np.abs(omd_fd - mo.omegad[1:-1]).max() < 1e-5 * np.abs(mo.omegad).max()
    # continuous: no sample-to-sample step larger than the peak rate allows
    assert np.abs(np.diff(mo.omega, axis=0)).max() <= np.abs(mo.omegad).max() * dt * 1.001


@SETTINGS
@given(angles, angles)
def test_both_paths_end_at_the_same_rotation_and_geodesic_is_shortest(a0, af):
    Us = np.array([0.0, 0.0, 0.0, *a0])
    Uf = np.array([0.0, 0.0, 0.0, *af])
    t = np.linspace(0.0, TF, 2001)
    g = plan(Us, Uf, TF, t, path="geodesic")
    e = plan(Us, Uf, TF, t, path="euler313")
    assert np.abs(g.R[-1] - e.R[-1]).max() < 1e-12
    assert np.abs(g.R[0] - e.R[0]).max() < 1e-14
    # total turning (integral of |omega|): the geodesic's is the shortest arc
    turn = lambda mo: np.trapezoid(np.linalg.norm(mo.omega, axis=-1), t)  # noqa: E731
    assert turn(g) <= turn(e) * (1 + 1e-6) + 1e-9
    assert turn(g) == pytest.approx(np.linalg.norm(matrix_to_rotvec(g.R[0].T @ g.R[-1])), rel=1e-6, abs=1e-9)


def test_paper_geodesic_posture_output_ends_as_typed():
    t = np.linspace(0.0, TF, 2001)
    mo = plan(U0, np.zeros(6), TF, t, path="geodesic")
    assert np.array_equal(mo.U[0], U0) or np.abs(mo.U[0] - U0).max() < 1e-15
    assert np.array_equal(mo.U[-1], np.zeros(6))
    assert np.isfinite(mo.U).all() and np.isfinite(mo.Ud).all()
    # the angles reproduce R everywhere, and phi + psi (defined at theta = 0) is continuous
    assert np.abs(euler313_to_matrix(mo.U[:, 3:]) - mo.R).max() < 1e-12
    total = mo.U[:, 3] + mo.U[:, 5]
    assert np.abs(np.diff(total)).max() < 1e-3
    assert np.abs(np.diff(mo.U[:, 4])).max() < 1e-3


def test_geodesic_through_theta_zero_has_no_branch_jump():
    # theta goes from -0.02 to +0.02 through exactly 0: no pi jump of phi and psi
    t = np.linspace(0.0, TF, 2001)
    mo = plan(np.array([0, 0, 0, 0.3, -0.02, -0.1]), np.array([0, 0, 0, 0.3, 0.02, -0.1]), TF, t, path="geodesic")
    ang = mo.U[:, 3:]
    assert np.abs(np.diff(ang, axis=0)).max() < 1e-4
    assert np.abs(euler313_to_matrix(ang) - mo.R).max() < 1e-12
    assert ang[-1] == pytest.approx([0.3, 0.02, -0.1], abs=1e-15)


def test_continuous_euler313_switches_branch_and_unwraps():
    th = np.linspace(-0.1, 0.1, 201)
    true = np.stack([np.full_like(th, 3.1), th, np.full_like(th, -3.1)], -1)
    raw = matrix_to_euler313(euler313_to_matrix(true))  # theta >= 0 branch: jumps at 0
    assert np.abs(np.diff(raw, axis=0)).max() > 3
    fixed = continuous_euler313(raw)
    assert np.abs(np.diff(fixed, axis=0)).max() < 1.1e-3
    assert np.abs(euler313_to_matrix(fixed) - euler313_to_matrix(true)).max() < 1e-12


@SETTINGS
@given(st.floats(-np.pi, np.pi), st.floats(-np.pi, np.pi), st.floats(0.0, 1e-2), st.integers(-16, -2))
def test_euler_conversion_near_theta_zero_is_finite_and_exact(phi, psi, scale, exp):
    theta = scale * 10.0**exp
    for th in (theta, -theta, 0.0):
        R = euler313_to_matrix([phi, th, psi])
        for ref in (None, np.array([phi, th, psi])):
            a = matrix_to_euler313(R, reference=ref)
            assert np.isfinite(a).all()
            # reproduces R (phi is free below sin(theta) ~ 1e-12: error <= 2 sin(theta))
            assert np.abs(euler313_to_matrix(a) - R).max() < 1e-11
            # phi + psi is what is defined there: recovered to rounding
            d = (a[0] + a[2]) - (phi + psi)
            assert abs((d + np.pi) % (2 * np.pi) - np.pi) < 1e-9
