"""Rotations against scipy.spatial.transform and against finite differences.

Property tests over batch shapes and near the Euler-313 singularity (theta = 0, and
theta = pi), in the style of jaxlie / manif.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.spatial.transform import Rotation

from wingalign.core.rotations import (
    euler313_body_omega_dot,
    euler313_rate_matrix,
    euler313_rates_to_body_omega,
    euler313_to_matrix,
    matrix_to_euler313,
    matrix_to_quaternion,
    matrix_to_rotvec,
    quaternion_to_matrix,
    rotvec_to_matrix,
    rz,
    skew,
)

SETTINGS = settings(max_examples=60, deadline=None)
shapes = hnp.array_shapes(min_dims=0, max_dims=3, min_side=1, max_side=4)
angle = st.floats(-np.pi, np.pi, allow_nan=False)
# theta near the singularities: exactly 0 / pi, and tiny offsets of either sign
theta_special = st.sampled_from([0.0, 1e-15, -1e-15, 1e-12, -1e-12, 1e-9, -1e-8, 1e-6, -1e-6, 1e-3, np.pi, np.pi - 1e-9, np.pi - 1e-6, -np.pi + 1e-7])


def _wrap(a):
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def _angles(shape, theta=None):
    """Strategy of (..., 3) Euler angles; theta from ``theta`` if given."""
    base = hnp.arrays(float, shape + (3,), elements=angle)
    if theta is None:
        return base
    return st.tuples(base, theta).map(lambda at: np.concatenate([at[0][..., :1], np.full(shape + (1,), at[1]), at[0][..., 2:]], -1))


@st.composite
def batched_angles(draw, theta=None):
    shape = draw(shapes)
    return draw(_angles(shape, theta))


def _scipy_matrix(a):
    """R = Rz(psi) Rx(theta) Rz(phi): scipy's intrinsic "ZXZ" with angles (psi, theta, phi)."""
    a = np.asarray(a, dtype=float).reshape(-1, 3)
    return Rotation.from_euler("ZXZ", a[:, ::-1]).as_matrix()


# ---------------------------------------------------------------------------
# Euler 313 <-> matrix
# ---------------------------------------------------------------------------


@SETTINGS
@given(batched_angles())
def test_euler313_to_matrix_matches_scipy_zxz(a):
    R = euler313_to_matrix(a)
    assert R.shape == a.shape[:-1] + (3, 3)
    np.testing.assert_allclose(R.reshape(-1, 3, 3), _scipy_matrix(a), atol=1e-14)


def test_euler313_spec_entries():
    # SPEC.md: R[0,0] = c(psi)c(phi) - s(psi)c(theta)s(phi), R[2] = [s(th)s(phi), s(th)c(phi), c(th)]
    phi, th, psi = 0.3, -0.7, 1.1
    R = euler313_to_matrix([phi, th, psi])
    c, s = np.cos, np.sin
    assert R[0, 0] == pytest.approx(c(psi) * c(phi) - s(psi) * c(th) * s(phi), abs=1e-15)
    np.testing.assert_allclose(R[2], [s(th) * s(phi), s(th) * c(phi), c(th)], atol=1e-15)
    # and the product of elementary rotations, built by hand
    Rx = np.array([[1, 0, 0], [0, c(th), -s(th)], [0, s(th), c(th)]])
    np.testing.assert_allclose(R, rz(psi) @ Rx @ rz(phi), atol=1e-15)


@SETTINGS
@given(batched_angles())
def test_matrix_to_euler313_round_trip(a):
    R = euler313_to_matrix(a)
    b = matrix_to_euler313(R)
    assert b.shape == a.shape
    assert np.isfinite(b).all()
    assert ((b[..., 1] >= 0) & (b[..., 1] <= np.pi)).all()  # without reference: theta in [0, pi]
    np.testing.assert_allclose(euler313_to_matrix(b), R, atol=1e-12)


@SETTINGS
@given(batched_angles(theta_special))
def test_matrix_to_euler313_near_singularity(a):
    """At and near theta = 0 (and pi): finite angles that reproduce R; phi + psi (phi - psi)."""
    R = euler313_to_matrix(a)
    for ref in (None, a):
        b = matrix_to_euler313(R, reference=ref)
        assert np.isfinite(b).all()
        np.testing.assert_allclose(euler313_to_matrix(b), R, atol=1e-11)
    # with the true angles as reference: the well-defined combination equals the truth
    b = matrix_to_euler313(R, reference=a)
    near0 = np.abs(a[..., 1]) < 1e-3
    np.testing.assert_allclose(_wrap((b[..., 0] + b[..., 2]) - (a[..., 0] + a[..., 2]))[near0], 0.0, atol=1e-11)
    np.testing.assert_allclose(b[..., 1], a[..., 1], atol=1e-11)


def test_theta_exactly_zero_gives_defined_sum_and_reference_phi():
    a = np.array([0.4, 0.0, -1.3])
    R = euler313_to_matrix(a)
    b = matrix_to_euler313(R)
    assert np.isfinite(b).all() and b[1] == 0.0
    assert b[0] == 0.0  # no reference: phi = 0 by convention
    assert _wrap(b[0] + b[2] - (a[0] + a[2])) == pytest.approx(0.0, abs=1e-15)
    b = matrix_to_euler313(R, reference=[0.25, 0.0, 0.0])
    assert b[0] == pytest.approx(0.25, abs=0) and _wrap(b[0] + b[2] - (a[0] + a[2])) == pytest.approx(0.0, abs=1e-15)


def test_no_jump_along_a_path_into_the_singularity():
    """The paper's move: theta -0.022 -> 0 while phi, psi -> 0. Reading the angles back
    from R, sample by sample with the previous sample as reference, gives a continuous
    path that equals the planned one (phi + psi at theta = 0 exactly)."""
    s = np.linspace(0.0, 1.0, 2001)
    sig = s**3 * (10 - 15 * s + 6 * s**2)
    a0 = np.array([0.025, -0.022, 0.005])
    a = a0 * (1 - sig)[:, None]
    R = euler313_to_matrix(a)
    out = np.empty_like(a)
    ref = a0
    for k in range(len(s)):
        out[k] = matrix_to_euler313(R[k], reference=ref)
        ref = out[k]
    assert np.isfinite(out).all()
    err = np.abs(out - a)
    err[-1, [0, 2]] = 0.0  # at theta = 0 only phi + psi is defined
    assert err.max() < 1e-9, err.max()
    assert abs(out[-1, 0] + out[-1, 2]) < 1e-15 and out[-1, 1] == 0.0
    assert np.abs(np.diff(out, axis=0)).max() < 1e-4  # steps of the planned path are ~3e-5


@SETTINGS
@given(batched_angles())
def test_negative_theta_with_reference_is_recovered(a):
    a = a.copy()
    a[..., 1] = -np.clip(np.abs(a[..., 1]), 1e-3, np.pi - 1e-3)  # theta in (-pi, 0)
    b = matrix_to_euler313(euler313_to_matrix(a), reference=a)
    np.testing.assert_allclose(_wrap(b - a), 0.0, atol=1e-9)


# ---------------------------------------------------------------------------
# Angular velocity (Eq. 19, 20) against finite differences
# ---------------------------------------------------------------------------


def _vee(S):
    return np.stack([S[..., 2, 1] - S[..., 1, 2], S[..., 0, 2] - S[..., 2, 0], S[..., 1, 0] - S[..., 0, 1]], -1) / 2


def _curve(c, t):
    """Angles a(t) = c0 + c1 t + c2 t^2 + c3 t^3, their rates and accelerations. c: (K, 4, 3)."""
    t = np.asarray(t)[..., None]
    a = c[:, 0] + c[:, 1] * t + c[:, 2] * t**2 + c[:, 3] * t**3
    d = c[:, 1] + 2 * c[:, 2] * t + 3 * c[:, 3] * t**2
    dd = 2 * c[:, 2] + 6 * c[:, 3] * t
    return a, d, dd


def test_body_omega_equals_vee_of_RT_Rdot():
    rng = np.random.default_rng(1)
    c = rng.uniform(-1.0, 1.0, (400, 4, 3))
    c[:5, 0, 1] = [0.0, 1e-9, -1e-6, 1e-3, np.pi - 1e-4]  # start on / near the singularity
    h = 1e-5
    a, d, _ = _curve(c, 0.0)
    Rdot = (euler313_to_matrix(_curve(c, h)[0]) - euler313_to_matrix(_curve(c, -h)[0])) / (2 * h)
    S = np.swapaxes(euler313_to_matrix(a), -1, -2) @ Rdot
    # R^T R' is skew-symmetric, and its vector is the body angular velocity (Eq. 19)
    np.testing.assert_allclose(S + np.swapaxes(S, -1, -2), 0.0, atol=1e-9)
    w = euler313_rates_to_body_omega(a, d)
    err = np.abs(_vee(S) - w).max()
    print(f"max |vee(R^T R') - omega(Eq. 19)| = {err:.1e} rad/s")
    assert err < 1e-9, err
    np.testing.assert_allclose(np.einsum("kij,kj->ki", euler313_rate_matrix(a), d), w, atol=1e-15)


def test_body_omega_dot_equals_derivative_of_omega():
    rng = np.random.default_rng(2)
    c = rng.uniform(-1.0, 1.0, (400, 4, 3))
    c[:3, 0, 1] = [0.0, 1e-9, -1e-6]
    h = 1e-5
    w = [euler313_rates_to_body_omega(*_curve(c, s)[:2]) for s in (-h, h)]
    fd = (w[1] - w[0]) / (2 * h)
    wd = euler313_body_omega_dot(*_curve(c, 0.0))
    err = np.abs(fd - wd).max()
    print(f"max |d omega/dt (FD) - omega'(Eq. 20)| = {err:.1e} rad/s^2")
    assert err < 1e-8, err


# ---------------------------------------------------------------------------
# Quaternions, rotation vectors, skew, rz
# ---------------------------------------------------------------------------


@SETTINGS
@given(batched_angles())
def test_quaternion_round_trip_and_scipy_convention(a):
    R = euler313_to_matrix(a)
    q = matrix_to_quaternion(R)
    assert q.shape == a.shape[:-1] + (4,)
    assert (q[..., 3] >= 0).all()
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1.0, atol=1e-14)
    # (x, y, z, w) as scipy, up to the sign of the double cover
    qs = Rotation.from_matrix(R.reshape(-1, 3, 3)).as_quat()
    qs = np.where(qs[:, 3:] < 0, -qs, qs)
    np.testing.assert_allclose(q.reshape(-1, 4), qs, atol=1e-12)
    np.testing.assert_allclose(quaternion_to_matrix(q), R, atol=1e-12)
    np.testing.assert_allclose(quaternion_to_matrix(3.0 * q), R, atol=1e-12)  # normalised first


def test_quaternion_of_a_known_rotation():
    q = matrix_to_quaternion(rz(np.pi / 2))
    np.testing.assert_allclose(q, [0, 0, np.sqrt(0.5), np.sqrt(0.5)], atol=1e-15)


def test_numpy_quaternion_and_rotvec_equal_scipys_on_every_branch():
    """matrix_to_quaternion / _rotvec / quaternion_to_matrix are numpy (no scipy.spatial import
    in a command): equal to scipy's on random rotations and on every branch of Shepperd's
    method (largest of w, x, y, z), angles 0, tiny, 1e-3 (the series' edge) and pi included."""
    rs = Rotation.random(2000, random_state=7)
    special = [Rotation.from_rotvec(np.asarray(ax, float) * ang)
               for ax in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -2, 3])
               for ang in (0.0, 1e-12, 1e-6, 1e-3 - 1e-12, 1e-3 + 1e-12, 0.3, np.pi / 2, 3.0, np.pi - 1e-9, np.pi)]
    R = np.concatenate([rs.as_matrix(), np.stack([r.as_matrix() for r in special])])
    q = matrix_to_quaternion(R)
    branch = np.stack([R[:, 0, 0], R[:, 1, 1], R[:, 2, 2], np.trace(R, axis1=1, axis2=2)], -1).argmax(-1)
    assert set(branch) == {0, 1, 2, 3}  # every branch is exercised
    qs = Rotation.from_matrix(R).as_quat()
    qs = np.where(qs[:, 3:] < 0, -qs, qs)
    near_pi = np.abs(qs[:, 3]) < 1e-8  # w = 0: q and -q both have w >= 0; compare the rotation
    np.testing.assert_allclose(q[~near_pi], qs[~near_pi], atol=2e-15)
    np.testing.assert_allclose(quaternion_to_matrix(q), R, atol=2e-15)
    np.testing.assert_allclose(quaternion_to_matrix(qs), Rotation.from_quat(qs).as_matrix(), atol=2e-15)
    v, vs = matrix_to_rotvec(R), Rotation.from_matrix(R).as_rotvec()
    np.testing.assert_allclose(v[~near_pi], vs[~near_pi], atol=5e-15)
    np.testing.assert_allclose(np.linalg.norm(v[near_pi], axis=-1), np.linalg.norm(vs[near_pi], axis=-1), atol=5e-15)
    np.testing.assert_allclose(rotvec_to_matrix(v), R, atol=5e-15)
    # a nearly orthogonal matrix (a fit's round-off) gives scipy's quaternion too
    noisy = R[:50] + 1e-9 * np.random.default_rng(3).standard_normal((50, 3, 3))
    qn, qns = matrix_to_quaternion(noisy), Rotation.from_matrix(noisy).as_quat()
    qns = np.where(qns[:, 3:] < 0, -qns, qns)
    np.testing.assert_allclose(qn, qns, atol=1e-8)


rotvec_norm = st.sampled_from([0.0, 1e-12, 1e-9, 1e-8, 2e-8, 1e-4, 0.5, 2.0, np.pi - 1e-6])


@SETTINGS
@given(st.data())
def test_rotvec_round_trip_and_scipy(data):
    shape = data.draw(shapes)
    axis = data.draw(hnp.arrays(float, shape + (3,), elements=st.floats(-1, 1)))
    n = np.linalg.norm(axis, axis=-1, keepdims=True)
    axis = np.where(n > 1e-3, axis / np.where(n > 1e-3, n, 1.0), [0.0, 0.0, 1.0])
    v = axis * data.draw(rotvec_norm)
    R = rotvec_to_matrix(v)
    assert R.shape == shape + (3, 3)
    np.testing.assert_allclose(R.reshape(-1, 3, 3), Rotation.from_rotvec(v.reshape(-1, 3)).as_matrix(), atol=1e-14)
    np.testing.assert_allclose(matrix_to_rotvec(R), v, atol=1e-8)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-13)


@SETTINGS
@given(batched_angles())
def test_batch_equals_per_sample(a):
    """One function serves one sample and a batch: the batch is the per-sample result."""
    R = euler313_to_matrix(a)
    flat = a.reshape(-1, 3)
    per = np.array([euler313_to_matrix(x) for x in flat]).reshape(R.shape)
    np.testing.assert_array_equal(R, per)
    b = matrix_to_euler313(R)
    np.testing.assert_array_equal(b, np.array([matrix_to_euler313(x) for x in R.reshape(-1, 3, 3)]).reshape(b.shape))
    w = euler313_rates_to_body_omega(a, a)
    assert w.shape == a.shape and euler313_body_omega_dot(a, a, a).shape == a.shape
    assert euler313_rate_matrix(a).shape == a.shape + (3,)


@SETTINGS
@given(hnp.arrays(float, st.tuples(st.integers(1, 5), st.just(3)), elements=st.floats(-10, 10)), hnp.arrays(float, 3, elements=st.floats(-10, 10)))
def test_skew_is_cross_product(a, b):
    np.testing.assert_allclose(skew(a) @ b, np.cross(a, b), atol=1e-12)
    np.testing.assert_array_equal(skew(a), -np.swapaxes(skew(a), -1, -2))


@SETTINGS
@given(hnp.arrays(float, shapes, elements=angle))
def test_rz_matches_scipy(g):
    R = rz(g)
    assert R.shape == np.shape(g) + (3, 3)
    np.testing.assert_allclose(R.reshape(-1, 3, 3), Rotation.from_rotvec(np.ravel(g)[:, None] * [0.0, 0.0, 1.0]).as_matrix(), atol=1e-15)


def test_bad_shape_is_rejected():
    with pytest.raises(ValueError, match="shape"):
        euler313_to_matrix(np.zeros((4, 2)))
