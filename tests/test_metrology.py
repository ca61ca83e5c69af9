"""Metrology: rigid fits (weighted, locked), covariance, outliers, registration, and the
forward kinematics built on the same fit.

Independent references: exact recovery of planted transforms, scipy's
Rotation.align_vectors (an independent Kabsch/quaternion solver), the statistics of the
estimator over many noisy trials (chi-square coverage of the reported covariance), and
the inverse kinematics (fk(ik(U)) = U).
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation
from scipy.stats import chi2

from cells import cell_dict, make_cell, positioner

from wingalign.metrology import fit as m
from wingalign.model.cell import load_cell
from wingalign.model.errors import InputError
from wingalign.core.kinematics import forward_kinematics, joint_positions, rigid_fit
from wingalign.core.rotations import euler313_to_matrix, matrix_to_rotvec

U0 = np.array([0.050, 0.060, -0.035, 0.025, -0.022, 0.005])  # the paper's start posture
RNG = np.random.default_rng(20090)
#: a wing-like point set in {M}, m (8 ERS points)
P8 = np.array([[0.62, 1.75, 1.235], [-0.54, 1.68, 1.29], [0.70, 0.42, 1.18], [-0.61, 0.38, 1.32],
               [0.65, -0.90, 1.15], [-0.58, -1.02, 1.26], [0.54, -1.85, 1.09], [-0.45, -1.78, 1.205]])
NAMES8 = [f"ERS{i + 1}" for i in range(8)]
SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _rotation(qv):
    q = np.asarray(qv, dtype=float)
    return Rotation.from_quat(q / np.linalg.norm(q)).as_matrix()


quats = st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(lambda v: np.linalg.norm(v) > 0.2)
trans = st.lists(st.floats(-5, 5), min_size=3, max_size=3)
seeds = st.integers(0, 2**31 - 1)


def _points(seed, K):
    r = np.random.default_rng(seed)
    P = r.uniform(-2, 2, (K, 3))
    while m.condition_number(P) > 50:
        P = r.uniform(-2, 2, (K, 3))
    return P


# ---------------------------------------------------------------------------
# Exact recovery, proper rotation, agreement with scipy
# ---------------------------------------------------------------------------


@SETTINGS
@given(quats, trans, seeds, st.integers(3, 12))
def test_noise_free_points_recovered_exactly(qv, X, seed, K):
    R = _rotation(qv)
    X = np.array(X)
    P = _points(seed, K)
    Q = P @ R.T + X
    r = np.random.default_rng(seed)
    for w in (None, r.uniform(0.2, 5, K), r.uniform(0.2, 5, (K, 3))):
        Rf, Xf = m.solve_rigid(P, Q, w)
        assert np.abs(Rf - R).max() < 1e-9
        assert np.abs(Xf - X).max() < 1e-9
        assert np.linalg.det(Rf) == pytest.approx(1.0, abs=1e-12)


@SETTINGS
@given(quats, trans, seeds)
def test_locked_fit_recovers_a_transform_that_satisfies_the_locks(qv, X, seed):
    R = _rotation(qv)
    X = np.array(X)
    P = _points(seed, 6)
    Q = P @ R.T + X
    rv = matrix_to_rotvec(R)
    for lock in ({"z": X[2]}, {"x": X[0], "rz": rv[2]}, {"rx": rv[0], "ry": rv[1]}):
        Rf, Xf = m.solve_rigid(P, Q, np.full((6, 3), 2.0), lock=lock)
        assert np.abs(Rf - R).max() < 1e-9 and np.abs(Xf - X).max() < 1e-9, lock


def test_euler_locks_recover_the_paper_posture():
    R = euler313_to_matrix(U0[3:])
    Q = P8 @ R.T + U0[:3]
    for lock in ({"theta": U0[4]}, {"phi": U0[3], "psi": U0[5]}, {"x": U0[0], "theta": U0[4], "psi": U0[5]}):
        f = m.fit_points(NAMES8, P8, Q, m.sigma_to_cov(np.full(8, 2e-5)), lock=lock)
        assert np.abs(f.R - R).max() < 1e-10 and np.abs(f.X - U0[:3]).max() < 1e-10
        assert np.allclose(f.euler313, U0[3:], atol=1e-10)
        for name, v in lock.items():  # the locked value is held exactly
            assert f.U[("x", "y", "z", "phi", "theta", "psi").index(name)] == pytest.approx(v, abs=1e-15)


def test_locked_value_is_held_when_data_disagree():
    R = euler313_to_matrix(U0[3:])
    Q = P8 @ R.T + U0[:3] + 1e-5 * RNG.standard_normal((8, 3))
    f = m.fit_points(NAMES8, P8, Q, lock={"z": 0.0, "theta": 0.0})
    assert f.X[2] == 0.0 and f.euler313[1] == pytest.approx(0.0, abs=1e-15)
    assert f.rms > 1e-3  # the wing is 35 mm off in z: the residuals say so
    # the free DOF are the constrained optimum: an independent solver over (x, y, angle
    # about z) -- R = Rz(a) when theta = 0 -- finds the same
    from scipy.optimize import least_squares

    def res(p):
        Rz = euler313_to_matrix([0.0, 0.0, p[2]])
        return (Q - P8 @ Rz.T - np.array([p[0], p[1], 0.0])).ravel()

    sol = least_squares(res, [0.0, 0.0, 0.0], xtol=1e-15, ftol=1e-15, gtol=1e-15)
    assert np.abs(f.X[:2] - sol.x[:2]).max() < 1e-9
    assert (f.euler313[0] + f.euler313[2]) == pytest.approx(sol.x[2], abs=1e-9)


@SETTINGS
@given(quats, trans, seeds, st.floats(1e-6, 1e-3))
def test_unweighted_fit_agrees_with_scipy_align_vectors(qv, X, seed, noise):
    R = _rotation(qv)
    P = _points(seed, 10)
    r = np.random.default_rng(seed + 1)
    Q = P @ R.T + np.array(X) + noise * r.standard_normal(P.shape)
    w = r.uniform(0.5, 2.0, 10)
    for weights in (None, w):
        Rf, Xf = m.solve_rigid(P, Q, weights)
        ww = np.ones(10) if weights is None else w
        pc = (ww[:, None] * P).sum(0) / ww.sum()
        qc = (ww[:, None] * Q).sum(0) / ww.sum()
        Rs, _ = Rotation.align_vectors(Q - qc, P - pc, weights=ww)
        assert np.abs(Rf - Rs.as_matrix()).max() < 1e-9
        assert np.abs(Xf - (qc - Rs.as_matrix() @ pc)).max() < 1e-9


@SETTINGS
@given(seeds, st.integers(3, 9))
def test_a_left_handed_fit_is_never_returned(seed, K):
    r = np.random.default_rng(seed)
    P = _points(seed, K)
    mirror = np.diag([1.0, 1.0, -1.0])
    candidates = [P @ mirror, r.standard_normal((K, 3)), P @ mirror @ _rotation(r.standard_normal(4)).T]
    for Q in candidates:
        for w in (None, r.uniform(0.5, 2, (K, 3))):
            Rf, _ = m.solve_rigid(P, Q, w)
            assert np.linalg.det(Rf) == pytest.approx(1.0, abs=1e-9)
            assert np.abs(Rf @ Rf.T - np.eye(3)).max() < 1e-12
    # batched Kabsch too
    Rb, _ = rigid_fit(np.broadcast_to(P, (3, K, 3)), np.stack(candidates))
    assert np.allclose(np.linalg.det(Rb), 1.0)


def test_mirrored_data_fit_is_the_best_proper_rotation():
    # the best proper rotation for mirrored data beats every other proper rotation tried
    P = P8 - P8.mean(0)
    Q = P @ np.diag([1.0, 1.0, -1.0])
    Rf, Xf = m.solve_rigid(P, Q)
    cost = ((Q - P @ Rf.T - Xf) ** 2).sum()
    for R in Rotation.random(300, random_state=1).as_matrix():
        assert ((Q - P @ R.T - (Q.mean(0) - R @ P.mean(0))) ** 2).sum() >= cost - 1e-12


# ---------------------------------------------------------------------------
# Covariance: coverage over many trials, Monte Carlo vs analytic
# ---------------------------------------------------------------------------


def _coverage(deltas, cov, rank=6):
    Ci = np.linalg.pinv(cov, hermitian=True, rtol=1e-10)
    d2 = np.einsum("si,ij,sj->s", deltas, Ci, deltas)
    return float(np.mean(d2 <= chi2.ppf(0.95, rank)))


@pytest.mark.parametrize("kind", ["isotropic", "per-point", "per-axis"])
def test_reported_covariance_has_nominal_coverage(kind):
    R = euler313_to_matrix(U0[3:])
    X = U0[:3]
    r = np.random.default_rng(7)
    sig = {"isotropic": np.full((8, 3), 25e-6),
           "per-point": np.repeat(r.uniform(10e-6, 60e-6, 8)[:, None], 3, 1),
           "per-axis": r.uniform(5e-6, 80e-6, (8, 3))}[kind]
    cov_pts = m.sigma_to_cov(sig)
    cov = m.posture_covariance(P8, R, X, 1.0 / sig**2)
    S = 4000
    Q = P8 @ R.T + X + sig * r.standard_normal((S, 8, 3))
    Rs, Xs = m.solve_rigid(P8, Q, 1.0 / sig**2)
    cover = _coverage(m.perturbation(Rs, Xs, R, X), cov)
    assert abs(cover - 0.95) < 0.015, cover
    # and the Monte Carlo routine agrees with the analytic matrix (correlation units)
    mc = m.monte_carlo_covariance(P8, R, X, cov_pts, samples=10000, rng=r)
    s = np.sqrt(np.diag(cov))
    assert np.abs((mc - cov) / np.outer(s, s)).max() < 0.05


def test_fit_points_covariance_matches_the_spread_of_repeated_fits():
    R = euler313_to_matrix(U0[3:])
    sig = np.full((8, 3), 25e-6)
    r = np.random.default_rng(11)
    deltas = []
    for _ in range(600):
        Q = P8 @ R.T + U0[:3] + sig * r.standard_normal((8, 3))
        f = m.fit_points(NAMES8, P8, Q, m.sigma_to_cov(sig))
        deltas.append(m.perturbation(f.R, f.X, R, U0[:3]))
    cover = _coverage(np.array(deltas), f.covariance)
    assert abs(cover - 0.95) < 0.03, cover


def test_locked_fit_covariance_coverage_and_zero_locked_variance():
    R = euler313_to_matrix(U0[3:])
    lock = {"z": U0[2], "theta": U0[4]}
    r = np.random.default_rng(5)
    sig = r.uniform(10e-6, 50e-6, (8, 3))
    f = m.fit_points(NAMES8, P8, P8 @ R.T + U0[:3], m.sigma_to_cov(sig), lock=lock)
    cov = f.covariance
    assert cov[2, 2] == 0.0  # z locked
    # theta locked: no rotation about the axis whose Euler rate is theta'
    ev = np.linalg.eigvalsh(cov)
    assert (np.abs(ev) < 1e-12 * ev.max()).sum() == 2
    Q = P8 @ R.T + U0[:3] + sig * r.standard_normal((3000, 8, 3))
    Rs, Xs = m.solve_rigid(P8, Q, 1.0 / sig**2, lock=lock, start=(R, U0[:3]), reference=U0[3:])
    cover = _coverage(m.perturbation(Rs, Xs, R, U0[:3]), cov, rank=4)
    assert abs(cover - 0.95) < 0.015, cover
    mc = m.monte_carlo_covariance(P8, R, U0[:3], m.sigma_to_cov(sig), samples=4000, lock=lock, rng=r)
    s = np.sqrt(np.clip(np.diag(cov), 1e-30, None))
    assert np.abs((mc - cov) / np.outer(s, s)).max() < 0.08


def test_variance_from_residuals_is_unbiased():
    R = euler313_to_matrix(U0[3:])
    r = np.random.default_rng(3)
    s2 = [m.fit_points(NAMES8, P8, P8 @ R.T + U0[:3] + 30e-6 * r.standard_normal((8, 3))).variance_factor
          for _ in range(800)]
    # E[s0^2] = sigma^2 (dof = 18): the mean of 800 trials has a relative sd of 1.2 %
    assert np.mean(s2) == pytest.approx((30e-6) ** 2, rel=0.05)


def test_registration_covariance_has_nominal_coverage():
    """Monuments -> tracker pose -> wing in {F}: the composed covariance covers the truth."""
    r = np.random.default_rng(9)
    M = np.array([[-3.0, -3.5, 0.0], [3.2, -3.4, 0.0], [3.1, 3.6, 0.0], [-2.9, 3.5, 0.0], [0.0, -4.2, 1.5], [-4.1, 0.1, 0.8]])
    R_TF = euler313_to_matrix([0.3, 1e-3, 0.6])
    X_TF = np.array([3.5, -2.5, 1.2])
    R = euler313_to_matrix(U0[3:])
    sig_m = np.tile([40e-6, 40e-6, 20e-6], (6, 1))
    sig_w = np.tile([15e-6, 15e-6, 10e-6], (8, 1))
    to_T = lambda q: (q - X_TF) @ R_TF  # noqa: E731
    mon_T, wing_T = to_T(M), to_T(P8 @ R.T + U0[:3])
    reg = m.register([f"M{i}" for i in range(6)], M, mon_T, m.sigma_to_cov(sig_m))
    f = m.registered_fit(reg, NAMES8, P8, wing_T, m.sigma_to_cov(sig_w))
    assert np.abs(f.R - R).max() < 1e-12 and np.abs(f.X - U0[:3]).max() < 1e-12
    S = 3000
    Rm, Xm = m.solve_rigid(M, mon_T + sig_m * r.standard_normal((S, 6, 3)), 1 / sig_m**2)  # {F} -> {T}
    R_tf = np.swapaxes(Rm, -1, -2)
    X_tf = -np.einsum("sij,sj->si", R_tf, Xm)
    QF = np.einsum("sij,skj->ski", R_tf, wing_T + sig_w * r.standard_normal((S, 8, 3))) + X_tf[:, None]
    Wf = np.linalg.inv(reg.cov_to_cell(m.sigma_to_cov(sig_w)))
    Rs, Xs = m.solve_rigid(P8, QF, Wf)
    d = m.perturbation(Rs, Xs, R, U0[:3])
    assert abs(_coverage(d, f.covariance) - 0.95) < 0.015
    # without the registration term the same spread is under-covered (the term matters)
    f0 = m.fit_points(NAMES8, P8, reg.to_cell(wing_T), reg.cov_to_cell(m.sigma_to_cov(sig_w)))
    assert _coverage(d, f0.covariance) < 0.85


def test_nominal_sigma_adds_to_the_measured_sigma():
    R = euler313_to_matrix(U0[3:])
    Q = P8 @ R.T + U0[:3]
    c_meas = m.sigma_to_cov(np.full(8, 20e-6))
    c_nom = m.sigma_to_cov(np.full(8, 15e-6))
    a = m.fit_points(NAMES8, P8, Q, c_meas, nominal_cov=c_nom)
    b = m.fit_points(NAMES8, P8, Q, m.sigma_to_cov(np.full(8, 25e-6)))
    assert np.allclose(a.covariance, b.covariance, rtol=1e-9, atol=0)


# ---------------------------------------------------------------------------
# Outliers
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("with_sigma", [True, False])
def test_planted_outlier_is_found_and_rejected(with_sigma):
    R = euler313_to_matrix(U0[3:])
    r = np.random.default_rng(4)
    sig = 25e-6
    Q = P8 @ R.T + U0[:3] + sig * r.standard_normal((8, 3))
    Q[4] += np.array([0.25e-3, -0.2e-3, 0.25e-3])  # ERS5: 0.4 mm = 16 sigma
    cov = m.sigma_to_cov(np.full(8, sig)) if with_sigma else None
    f = m.fit_points(NAMES8, P8, Q, cov)
    # the outlier scores highest (others may score above k too: it pulls the fit)
    assert "ERS5" in f.flagged
    assert np.nanargmax(f.normalized) == 4
    g = m.fit_points(NAMES8, P8, Q, cov, reject=True)
    assert g.rejected == ("ERS5",) and "ERS5" not in g.names and g.flagged == ()
    assert g.rms < 2.5 * sig
    assert np.abs(g.X - U0[:3]).max() < 1e-4


def test_outlier_scores_are_calibrated_without_outliers():
    R = euler313_to_matrix(U0[3:])
    r = np.random.default_rng(8)
    sig = r.uniform(10e-6, 40e-6, (8, 3))
    cov = m.sigma_to_cov(sig)
    z = np.array([m.fit_points(NAMES8, P8, P8 @ R.T + U0[:3] + sig * r.standard_normal((8, 3)), cov).normalized
                  for _ in range(1500)])
    # a "2-sigma" score should be exceeded 4.55 % of the time (12000 scores: sd 0.19 %)
    assert np.mean(z > 2) == pytest.approx(0.0455, abs=0.008)
    assert np.mean(z > 3) < 0.006


def test_rejection_never_goes_below_three_points():
    P = P8[:4]
    R = euler313_to_matrix(U0[3:])
    Q = P @ R.T + U0[:3]
    Q[0] += 1e-3
    f = m.fit_points(NAMES8[:4], P, Q, m.sigma_to_cov(np.full(4, 1e-5)), reject=True, max_reject=3)
    assert len(f.names) >= 3


# ---------------------------------------------------------------------------
# Input errors
# ---------------------------------------------------------------------------


def test_bad_geometry_and_locks_are_input_errors():
    with pytest.raises(InputError, match="at least 3"):
        m.fit_points(["a", "b"], P8[:2], P8[:2])
    line = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], float)
    with pytest.raises(InputError, match="collinear"):
        m.fit_points(list("abcd"), line, line)
    near = line + np.array([[0, 0, 0], [0, 1e-4, 0], [0, 0, 0], [0, 0, 0]])
    with pytest.raises(InputError, match=r"nearly collinear \(condition number"):
        m.fit_points(list("abcd"), near, near)
    with pytest.raises(InputError, match="unknown degree of freedom"):
        m.fit_points(NAMES8, P8, P8, lock={"w": 0.0})
    with pytest.raises(InputError, match="cannot be mixed"):
        m.fit_points(NAMES8, P8, P8, lock={"rx": 0.0, "theta": 0.0})
    # phi alone is meaningless when the wing is level (theta = 0)
    with pytest.raises(InputError, match="near theta = 0"):
        m.fit_points(NAMES8, P8, P8, lock={"phi": 0.0})
    with pytest.raises(InputError, match="near theta = 0"):
        m.fit_points(NAMES8, P8, P8, lock={"theta": 0.0, "psi": 0.1})


def test_theta_locked_at_zero_fits_phi_plus_psi():
    R = euler313_to_matrix([0.2, 0.0, 0.1])  # level wing turned by 0.3 rad about z
    f = m.fit_points(NAMES8, P8, P8 @ R.T + U0[:3], lock={"theta": 0.0})
    assert np.abs(f.R - R).max() < 1e-10
    assert f.euler313[0] + f.euler313[2] == pytest.approx(0.3, abs=1e-10)
    assert f.dof == 24 - 4


# ---------------------------------------------------------------------------
# Forward kinematics: fk(ik(U)) = U, fault detection
# ---------------------------------------------------------------------------


def _yawed_cell():
    d = cell_dict()
    d["positioner"] = [
        positioner("P1", (500, 1100, 1200), origin_mm=(400, 1000, 0), yaw_deg=10),
        positioner("P2", (-450, 1320, 1250), origin_mm=(-500, 1200, 0), yaw_deg=-20),
        positioner("P3", (250, -1500, 1100), origin_mm=(300, -1400, 0), yaw_deg=90),
        positioner("P4", (-300, -1200, 1150), origin_mm=(-350, -1300, 0), yaw_deg=0),
    ]
    return make_cell(d)


@pytest.mark.parametrize("which", ["paper", "yawed"])
@SETTINGS
@given(st.lists(st.floats(-0.2, 0.2), min_size=3, max_size=3),
       st.lists(st.floats(-np.pi, np.pi), min_size=3, max_size=3), st.floats(0.002, 1.5), st.booleans())
def test_forward_of_inverse_kinematics_is_identity(which, X, ang, theta, neg):
    cell = load_cell(None) if which == "paper" else _yawed_cell()
    U = np.array([*X, ang[0], -theta if neg else theta, ang[2]])
    j = joint_positions(cell, U)
    ref = U[3:] + np.array([0.3, 0.0, -0.3]) * np.sign(theta)  # a nearby guess, not the answer
    ref[1] = U[4] * 0.5
    fk = forward_kinematics(cell, j, reference=ref)
    assert np.abs(fk.U - U).max() < 1e-9
    assert fk.residual.max() < 1e-12


def test_corrupted_joint_reading_is_flagged():
    """A joint error shows as a rigidity residual to the extent that it changes the
    distances between the attachment points (a rigid wing keeps them): errors along the
    triangle's edges are seen, an error normal to the plane of 3 attachments is, to first
    order, a rotation about the other two and cannot be seen (geometry, not the code)."""
    cell = load_cell(None)
    r = np.random.default_rng(2)
    clean = joint_positions(cell, U0) + 1e-6 * r.standard_normal((3, 3))  # 1 um encoder noise
    assert forward_kinematics(cell, clean).residual.max() < 5e-6
    bad = clean.copy()
    bad[1, 0] += 0.5e-3  # the example: P2's x reading 0.5 mm off
    assert forward_kinematics(cell, bad).residual.max() > 0.1e-3
    q = clean  # paper cell: joint axes = {F}
    for i in range(3):
        for ax in range(3):
            bad = clean.copy()
            bad[i, ax] += 1e-3
            stretch = max(abs(np.linalg.norm(bad[i] - q[k]) - np.linalg.norm(q[i] - q[k])) for k in range(3) if k != i)
            res = forward_kinematics(cell, bad).residual.max()
            if stretch > 0.25e-3:
                assert res > 0.1e-3, (i, ax)
            if ax == 2:  # vertical: nearly normal to the attachment triangle
                assert stretch < 0.05e-3 and res < 0.05e-3
