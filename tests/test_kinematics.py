"""Kinematics against finite differences, base frames, forward kinematics and rigid fits."""
from __future__ import annotations

import numpy as np
import pytest
from cells import make_cell, square_cell_dict
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from scipy.spatial.transform import Rotation

from wingalign import simulate
from wingalign.core.kinematics import (
    forward_kinematics,
    from_joint,
    inverse_kinematics,
    jacobian,
    joint_positions,
    rigid_fit,
    to_joint,
)
from wingalign.core.rotations import euler313_to_matrix, matrix_to_rotvec, rz
from wingalign.core.trajectory import plan

# a move with large rotations, so every term of q' and q'' matters
BIG_START = np.array([0.10, -0.05, 0.03, 0.4, 0.3, -0.5])
BIG_TARGET = np.array([-0.02, 0.04, -0.01, -0.2, 0.6, 0.3])
TF = 4.0
T_IN = np.linspace(0.05, TF - 0.05, 97)  # interior sample times, s


@pytest.fixture(scope="module")
def paper():
    return make_cell()


@pytest.fixture(scope="module")
def square():
    """N = 4, bases offset and yawed, centre of mass off the origin."""
    return make_cell(square_cell_dict(com_mm=(120.0, -80.0, 300.0)))


def _joints_at(cell, t, path):
    m = plan(BIG_START, BIG_TARGET, TF, t, path=path)
    return m, inverse_kinematics(cell, m)


@pytest.mark.parametrize("path", ["euler313", "geodesic"])
@pytest.mark.parametrize("which", ["paper", "square"])
def test_joint_velocity_and_acceleration_against_finite_differences(which, path, request):
    cell = request.getfixturevalue(which)
    _, jm = _joints_at(cell, T_IN, path)
    # fourth-order central stencils, h = 1 ms: truncation ~1e-13, rounding ~1e-12 / 1e-9
    h = 1e-3
    j = {k: _joints_at(cell, T_IN + k * h, path)[1].joint for k in (-2, -1, 1, 2)}
    v_fd = (-j[2] + 8 * j[1] - 8 * j[-1] + j[-2]) / (12 * h)
    a_fd = (-j[2] + 16 * j[1] - 30 * jm.joint + 16 * j[-1] - j[-2]) / (12 * h**2)
    ev = np.abs(v_fd - jm.velocity).max()
    ea = np.abs(a_fd - jm.acceleration).max()
    print(f"{which}/{path}: max |q' - FD| = {ev:.2e} m/s (peak {np.abs(jm.velocity).max():.2f}), "
          f"max |q'' - FD| = {ea:.2e} m/s^2 (peak {np.abs(jm.acceleration).max():.2f})")
    assert ev < 1e-11
    assert ea < 2e-8
    np.testing.assert_allclose(jm.displacement, jm.joint - jm.joint[:1], atol=0)


def test_geodesic_turns_about_one_fixed_axis():
    m = plan(BIG_START, BIG_TARGET, TF, np.linspace(0, TF, 41), path="geodesic")
    R0, Rf = euler313_to_matrix(BIG_START[3:]), euler313_to_matrix(BIG_TARGET[3:])
    np.testing.assert_allclose(m.R[0], R0, atol=1e-14)
    np.testing.assert_allclose(m.R[-1], Rf, atol=1e-12)
    v = matrix_to_rotvec(np.swapaxes(R0, -1, -2)[None] @ m.R)[1:]  # body-frame rotation so far
    w = matrix_to_rotvec(R0.T @ Rf)
    np.testing.assert_allclose(np.cross(v, w), 0.0, atol=1e-12)  # parallel to the whole turn
    # and shorter than (or equal to) the euler313 path's total turning angle
    e = plan(BIG_START, BIG_TARGET, TF, np.linspace(0, TF, 4001))
    speed = np.linalg.norm(e.omega, axis=1)
    assert np.linalg.norm(w) <= np.sum((speed[1:] + speed[:-1]) / 2 * np.diff(e.t)) + 1e-9


@pytest.mark.parametrize("which", ["paper", "square"])
@pytest.mark.parametrize("joint_axes", [True, False])
def test_jacobian_against_finite_differences(which, joint_axes, request):
    cell = request.getfixturevalue(which)
    rng = np.random.default_rng(3)
    U = np.column_stack([rng.uniform(-0.2, 0.2, (20, 3)), rng.uniform(-1.0, 1.0, (20, 3))])
    J = jacobian(cell, U, joint_axes=joint_axes)
    assert J.shape == (20, 3 * cell.n, 6)
    h = 1e-6

    def q(Ui):
        j = joint_positions(cell, Ui)
        return (j if joint_axes else from_joint(cell, j)).reshape(Ui.shape[:-1] + (-1,))

    fd = np.stack([(q(U + h * e) - q(U - h * e)) / (2 * h) for e in np.eye(6)], axis=-1)
    err = np.abs(fd - J).max()
    print(f"{which}: max |J - FD| = {err:.2e}")
    assert err < 1e-8
    assert jacobian(cell, U[0]).shape == (3 * cell.n, 6)  # one sample too


def test_jacobian_maps_posture_rates_to_joint_speeds(square):
    m, jm = _joints_at(square, T_IN, "euler313")
    J = jacobian(square, m.U)
    v = np.einsum("tij,tj->ti", J, m.Ud).reshape(jm.velocity.shape)
    np.testing.assert_allclose(v, jm.velocity, atol=1e-13)


def test_turning_a_base_changes_joints_not_cartesian_forces():
    d0 = square_cell_dict(com_mm=(50, 20, 100), duration=4.0, rate=25)
    for p in d0["positioner"]:
        p["base"] = {"origin": ["0 m", "0 m", "0 m"], "yaw": "0 deg"}
    plain = make_cell(d0)
    d = square_cell_dict(com_mm=(50, 20, 100), duration=4.0, rate=25)
    gam = np.array([35.0, -60.0, 120.0, 10.0])
    b = np.array([[0.3, -0.2, 0.1], [-0.5, 0.4, 0.0], [1.0, 0.0, -0.2], [0.0, 0.7, 0.05]])
    for p, g, o in zip(d["positioner"], gam, b):
        p["base"] = {"origin": [f"{x} m" for x in o], "yaw": f"{g} deg"}
    turned = make_cell(d)
    a, c = simulate(plain), simulate(turned)
    # Cartesian quantities: the same
    np.testing.assert_allclose(c.contact_force, a.contact_force, atol=1e-9)
    np.testing.assert_allclose(c.contact_force_wing, a.contact_force_wing, atol=1e-9)
    # joint coordinates: j = Rz(gamma)^T (q - b), with q the plain cell's joints
    Rg = rz(np.deg2rad(gam))
    expect = np.einsum("nji,tnj->tni", Rg, a.joint - b)
    np.testing.assert_allclose(c.joint, expect, atol=1e-12)
    np.testing.assert_allclose(c.velocity, np.einsum("nji,tnj->tni", Rg, a.velocity), atol=1e-15)
    assert np.abs(c.joint - a.joint).max() > 0.1
    # the z axis is vertical whatever the yaw: z coordinates move the same
    np.testing.assert_allclose(c.displacement[..., 2], a.displacement[..., 2], atol=1e-15)
    # to_joint / from_joint are inverse
    np.testing.assert_allclose(from_joint(turned, to_joint(turned, a.joint)), a.joint, atol=1e-14)


# ---------------------------------------------------------------------------
# Forward kinematics
# ---------------------------------------------------------------------------


def _random_postures(rng, n, theta):
    U = np.column_stack([rng.uniform(-0.5, 0.5, (n, 3)), rng.uniform(-np.pi, np.pi, n), theta, rng.uniform(-np.pi, np.pi, n)])
    return U


def _wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


@pytest.mark.parametrize("which", ["paper", "square"])
def test_forward_of_inverse_kinematics_is_identity(which, request):
    cell = request.getfixturevalue(which)
    rng = np.random.default_rng(4)
    n = 500
    # away from theta = 0: angles are unique (theta > 0 without reference)
    U = _random_postures(rng, n, rng.uniform(0.02, np.pi - 0.02, n))
    fk = forward_kinematics(cell, joint_positions(cell, U))
    e = np.abs(np.concatenate([fk.U[:, :3] - U[:, :3], _wrap(fk.U[:, 3:] - U[:, 3:])], 1)).max()
    # theta < 0 is recovered with the posture as reference
    Un = U * [1, 1, 1, 1, -1, 1]
    fkn = forward_kinematics(cell, joint_positions(cell, Un), reference=Un[:, 3:])
    en = np.abs(np.concatenate([fkn.U[:, :3] - Un[:, :3], _wrap(fkn.U[:, 3:] - Un[:, 3:])], 1)).max()
    # at theta = 0: compare rotation matrices
    U0 = _random_postures(rng, n, np.zeros(n))
    fk0 = forward_kinematics(cell, joint_positions(cell, U0))
    eR = np.abs(fk0.R - euler313_to_matrix(U0[:, 3:])).max()
    eX = np.abs(fk0.X - U0[:, :3]).max()
    print(f"{which}: FK(IK(U)) - U max {e:.1e} (theta>0), {en:.1e} (theta<0), at theta=0: R {eR:.1e}, X {eX:.1e} m; rms {fk.rms.max():.1e} m")
    assert max(e, en, eR, eX) < 1e-9
    assert fk.rms.max() < 1e-12 and fk0.rms.max() < 1e-12
    assert np.all(np.abs(np.linalg.det(fk.R) - 1) < 1e-12)


def test_forward_kinematics_along_the_paper_move(paper):
    run = simulate(paper)
    fk = forward_kinematics(paper, run.joint, reference=run.U[:, 3:])
    # theta -> 0 at the end: phi and psi alone become ill-conditioned (a 1e-15 error in R
    # moves phi by 1e-15 / sin(theta)), R and phi + psi stay exact
    regular = np.abs(run.U[:, 4]) > 1e-6
    err = np.abs(fk.U - run.U)[regular].max()
    eR = np.abs(fk.R - euler313_to_matrix(run.U[:, 3:])).max()
    esum = np.abs((fk.U[:, 3] + fk.U[:, 5]) - (run.U[:, 3] + run.U[:, 5])).max()
    eX = np.abs(fk.X - run.U[:, :3]).max()
    print(f"paper move: FK(joints) - U max {err:.1e} (|theta| > 1e-6), R {eR:.1e}, phi+psi {esum:.1e}, X {eX:.1e} m")
    assert err < 1e-9 and eR < 1e-13 and esum < 1e-13 and eX < 1e-13
    assert np.abs(fk.U[-1] - run.U[-1]).max() < 1e-13  # theta = 0 exactly: phi from the reference


@pytest.mark.parametrize("which", ["paper", "square"])
def test_corrupted_joint_reading_is_flagged(which, request):
    cell = request.getfixturevalue(which)
    rng = np.random.default_rng(5)
    U = _random_postures(rng, 200, rng.uniform(0.05, 1.0, 200)) * [1, 1, 1, 0.3, 1, 0.3]
    j = joint_positions(cell, U)
    clean = forward_kinematics(cell, j)
    bad = j.copy()
    i = rng.integers(0, cell.n, 200)
    k = rng.integers(0, 3, 200)
    bad[np.arange(200), i, k] += 1e-3  # one axis of one positioner reads 1 mm off
    faulty = forward_kinematics(cell, bad)
    threshold = 1e-5  # m, a rigidity tolerance far above rounding, far below the fault
    print(f"{which}: clean rms max {clean.rms.max():.1e} m, corrupted rms min {faulty.rms.min():.1e} m")
    assert (clean.rms < 1e-12).all()
    assert (faulty.rms > threshold).all()
    assert (faulty.residual.max(-1) < 1e-3 + 1e-9).all()  # never more than the fault itself


@settings(max_examples=60, deadline=None)
@given(
    hnp.arrays(float, st.tuples(st.integers(3, 8), st.just(3)), elements=st.floats(-2, 2)),
    hnp.arrays(float, 3, elements=st.floats(-np.pi, np.pi)),
    hnp.arrays(float, 3, elements=st.floats(-5, 5)),
    st.sampled_from([np.diag([1.0, 1.0, -1.0]), np.diag([-1.0, 1.0, 1.0]), -np.eye(3), np.eye(3)]),
)
def test_rigid_fit_is_a_proper_rotation(P, rv, X, mirror):
    """det R = +1 even for reflected point sets; exact for a rigid map of spread points."""
    Rt = Rotation.from_rotvec(rv).as_matrix()
    Q = (P @ mirror.T) @ Rt.T + X
    R, Xf = rigid_fit(P, Q)
    assert np.isfinite(R).all()
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-9)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-9)
    spread = np.linalg.svd(P - P.mean(0), compute_uv=False)
    if np.linalg.det(mirror) > 0 and spread[1] > 0.3:
        # a proper rigid map is recovered: exactly when the points span a plane
        np.testing.assert_allclose(R @ mirror, Rt, atol=1e-9)
        np.testing.assert_allclose(Xf, X, atol=1e-8)


def test_rigid_fit_batch_and_weights():
    rng = np.random.default_rng(6)
    P = rng.normal(size=(7, 5, 3))
    Rt = Rotation.random(7, random_state=7).as_matrix()
    X = rng.normal(size=(7, 3))
    Q = np.einsum("bij,bkj->bki", Rt, P) + X[:, None]
    R, Xf = rigid_fit(P, Q)
    assert R.shape == (7, 3, 3) and Xf.shape == (7, 3)
    np.testing.assert_allclose(R, Rt, atol=1e-12)
    # an outlier with zero weight does not disturb the fit
    Q2 = Q.copy()
    Q2[:, 0] += 10.0
    w = np.ones(5)
    w[0] = 0.0
    R2, X2 = rigid_fit(P, Q2, weights=w)
    np.testing.assert_allclose(R2, Rt, atol=1e-12)
    np.testing.assert_allclose(X2, X, atol=1e-12)
