"""The join's math: characteristic deviations, their Jacobian (finite differences), the
zone confidence (Monte Carlo of the non-linear deviation), and the fit to tolerance
against an independent formulation of the same program (the exact non-linear minimax,
epigraph form, scipy's SLSQP) and the weighted least squares against scipy's
least_squares."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import least_squares, minimize

from wingalign.core.rotations import rotvec_to_matrix
from wingalign.metrology.joinfit import dof_fixed, fit_least_squares, fit_to_tolerance, mapped_nominal
from wingalign.metrology.zones import (characteristic_deviation, deviation_covariance, deviation_jacobian, judge_zones, normalised,
                                       zone_confidence)


def _case(seed=0, K=5, inconsistent=2e-4):
    """A join: wing points near the root, mating points 0.3 m further, offsets that do
    not all agree with one rigid placement (so the optimum is not zero)."""
    rng = np.random.default_rng(seed)
    P = np.column_stack([rng.uniform(-0.7, 0.7, K), rng.uniform(-1.9, -0.9, K), rng.uniform(1.0, 1.3, K)])
    R_J = rotvec_to_matrix(rng.normal(0, 2e-3, 3))
    X_J = np.array([0.0, -2.2, 0.0]) + rng.normal(0, 2e-3, 3)
    Mp = P - np.array([0.0, -2.5, 0.0]) + rng.normal(0, 1e-3, (K, 3))
    R_W = rotvec_to_matrix(rng.normal(0, 1e-3, 3))
    X_W = rng.normal(0, 1e-3, 3)
    offset = characteristic_deviation(R_W, X_W, R_J, X_J, P, Mp, np.zeros((K, 3))) + rng.normal(0, inconsistent, (K, 3))
    t = np.column_stack([rng.uniform(1e-4, 3e-4, K), rng.uniform(1e-4, 3e-4, K), rng.uniform(3e-5, 8e-5, K)])
    return P, Mp, offset, t, R_J, X_J, R_W, X_W


def test_jacobian_against_finite_differences():
    P, Mp, offset, t, R_J, X_J, R_W, X_W = _case(1)
    J = deviation_jacobian(R_W, X_W, R_J, X_J, P)
    h = 1e-7
    for j in range(12):
        e = np.zeros(12)
        e[j] = h
        dev = []
        for s in (1, -1):
            d = s * e
            dev.append(characteristic_deviation(rotvec_to_matrix(d[3:6]) @ R_W, X_W + d[:3], rotvec_to_matrix(d[9:]) @ R_J,
                                                X_J + d[6:9], P, Mp, offset))
        fd = (dev[0] - dev[1]) / (2 * h)
        np.testing.assert_allclose(J[:, :, j], fd, atol=1e-7, rtol=1e-6)


def _minimax_slsqp(P, Mp, offset, t, R_J, X_J, R0, X0):
    """The same program, not linearised: min s s.t. s >= +-d_k,i(r, x) / t_k,i, posture
    (exp([r]x) R0, X0 + x), SLSQP from scratch (no HiGHS, no linearisation loop)."""
    def dev(z):
        return (characteristic_deviation(rotvec_to_matrix(z[3:6]) @ R0, X0 + z[:3], R_J, X_J, P, Mp, offset) / t).ravel()

    scale = np.array([1e-3] * 3 + [1e-3] * 3 + [1.0])  # work in mm and mrad

    def f(u):
        return u[6]

    cons = [{"type": "ineq", "fun": lambda u: u[6] - dev(u * scale)}, {"type": "ineq", "fun": lambda u: u[6] + dev(u * scale)}]
    u0 = np.zeros(7)
    u0[6] = np.abs(dev(np.zeros(6))).max()
    for _ in range(3):  # restarted from where it stopped, its epigraph value reset to the exact one
        res = minimize(f, u0, constraints=cons, method="SLSQP", options={"ftol": 1e-14, "maxiter": 5000})
        # at the optimum SLSQP's line search often ends with status 8 (no descent left in
        # double precision), and scipy 1.13's (the floor) may end a round at its iteration
        # limit (9) and go on from there in the next: what counts is the exact largest
        # deviation of the posture it found, compared below
        assert res.status in (0, 8, 9), res.message
        u0 = res.x.copy()
        u0[6] = np.abs(dev(u0[:6] * scale[:6])).max()
    z = res.x * scale
    return float(np.abs(dev(z[:6])).max()), z


@pytest.mark.parametrize("seed", range(6))
def test_fit_to_tolerance_matches_the_nonlinear_minimax(seed):
    P, Mp, offset, t, R_J, X_J, R_W, X_W = _case(seed)
    R0, X0 = np.eye(3), np.zeros(3)
    ft = fit_to_tolerance(R_J, X_J, P, Mp, offset, t, R0, X0)
    s_ref, z = _minimax_slsqp(P, Mp, offset, t, R_J, X_J, R0, X0)
    # the reported objective is the exact (non-linear) largest normalised deviation at the posture
    d = characteristic_deviation(ft.R, ft.X, R_J, X_J, P, Mp, offset)
    assert ft.objective == pytest.approx(normalised(d, t).max(), rel=1e-12)
    assert ft.objective == pytest.approx(s_ref, rel=1e-6, abs=1e-9)
    assert ft.objective <= s_ref * (1 + 1e-9)  # never worse than the independent solution
    assert ft.objective > 0.1  # the case is not trivial: the offsets disagree with any placement
    # both beat the least-squares posture's largest deviation (or tie)
    ls = fit_least_squares(R_J, X_J, P, Mp, offset, t, R0, X0)
    assert ft.objective <= ls.objective + 1e-9
    assert ft.rounds <= 10


@pytest.mark.parametrize("seed", range(4))
def test_least_squares_matches_scipy_least_squares(seed):
    P, Mp, offset, t, R_J, X_J, R_W, X_W = _case(seed)
    R0, X0 = np.eye(3), np.zeros(3)
    ls = fit_least_squares(R_J, X_J, P, Mp, offset, t, R0, X0)

    def res(u):
        z = u * 1e-3
        return (characteristic_deviation(rotvec_to_matrix(z[3:]) @ R0, X0 + z[:3], R_J, X_J, P, Mp, offset) / t).ravel()

    ref = least_squares(res, np.zeros(6), xtol=1e-15, ftol=1e-15, gtol=1e-15)
    z = ref.x * 1e-3
    np.testing.assert_allclose(ls.X, X0 + z[:3], atol=3e-8)  # 30 nm: scipy stops on its own tolerances
    np.testing.assert_allclose(ls.R, rotvec_to_matrix(z[3:]) @ R0, atol=3e-8)
    cost = float((characteristic_deviation(ls.R, ls.X, R_J, X_J, P, Mp, offset) / t).ravel() @
                 (characteristic_deviation(ls.R, ls.X, R_J, X_J, P, Mp, offset) / t).ravel())
    assert cost <= 2 * ref.cost * (1 + 1e-10)  # scipy's cost is half the sum of squares


def test_consistent_offsets_give_the_mapped_nominal():
    """Offsets that agree with the nominal placement: both fits give the wing's nominal
    carried with the mating part (deviation 0), whatever the mating part's error."""
    P, Mp, _, t, _, _, _, _ = _case(3)
    R_Jn, X_Jn = np.eye(3), np.array([0.0, -2.2, 0.0])
    R_Wn, X_Wn = np.eye(3), np.zeros(3)
    offset = characteristic_deviation(R_Wn, X_Wn, R_Jn, X_Jn, P, Mp, np.zeros_like(P))
    R_J, X_J = rotvec_to_matrix([5e-4, 3e-4, -8e-4]) @ R_Jn, X_Jn + [2e-3, 1e-3, -1.5e-3]
    R, X = mapped_nominal(R_J, X_J, R_Jn, X_Jn, R_Wn, X_Wn)
    for fit in (fit_to_tolerance, fit_least_squares):
        ft = fit(R_J, X_J, P, Mp, offset, t, R_Wn, X_Wn)  # started at the nominal, not at the answer
        np.testing.assert_allclose(ft.X, X, atol=1e-10)
        np.testing.assert_allclose(ft.R, R, atol=1e-12)
        assert ft.objective < 1e-5


def test_dof_fixed():
    P, Mp, offset, t, R_J, X_J, _, _ = _case(0)
    assert dof_fixed(R_J, np.eye(3), P[:3], t[:3]) == 6
    assert dof_fixed(R_J, np.eye(3), P[:1], t[:1]) == 3
    two = dof_fixed(R_J, np.eye(3), P[:2], t[:2])
    assert two == 5  # the rotation about the line through the two points is free


def test_zone_confidence_against_monte_carlo():
    """The box probability from the propagated covariance vs Monte Carlo of the non-linear
    deviation with both postures drawn from their covariances."""
    P, Mp, offset, t, R_J, X_J, R_W, X_W = _case(4, inconsistent=0.0)
    rng = np.random.default_rng(7)
    # a deviation near the edge of the zones so the probabilities are neither 0 nor 1
    offset = offset - t * rng.uniform(-0.6, 0.6, t.shape)
    S6 = np.diag([1.0, 1.0, 1.0, 0.1, 0.1, 0.1])  # rotations about 1/10 of the translations (m vs rad at 1 m)
    A = S6 @ rng.normal(size=(6, 6))
    cW = A @ A.T * 1e-10
    B = S6 @ rng.normal(size=(6, 6))
    cJ = B @ B.T * 1e-10
    d = characteristic_deviation(R_W, X_W, R_J, X_J, P, Mp, offset)
    C = deviation_covariance(R_W, X_W, R_J, X_J, P, cW, cJ)
    conf = zone_confidence(d, C, t)
    S = 200_000
    dW = rng.multivariate_normal(np.zeros(6), cW, S)
    dJ = rng.multivariate_normal(np.zeros(6), cJ, S)
    Ds = characteristic_deviation(rotvec_to_matrix(dW[:, 3:]) @ R_W, X_W + dW[:, :3], rotvec_to_matrix(dJ[:, 3:]) @ R_J,
                                  X_J + dJ[:, :3], P, Mp, offset)  # (S, K, 3)
    mc = np.all(np.abs(Ds) <= t, axis=-1).mean(axis=0)
    assert ((conf > 0.05) & (conf < 0.95)).sum() >= 2, conf
    np.testing.assert_allclose(conf, mc, atol=5 * np.sqrt(0.25 / S) + 2e-3)


def test_zone_confidence_noiseless_and_judge():
    t = np.array([[1e-4, 1e-4, 5e-5], [1e-4, 1e-4, 5e-5]])
    d = np.array([[0.0, 0.0, 4.9e-5], [0.0, 0.0, 5.1e-5]])
    conf = zone_confidence(d, np.zeros((2, 3, 3)), t)
    np.testing.assert_allclose(conf, [1.0, 0.0], atol=1e-6)
    # one axis's sigma alone: the probability is the 1-D normal's
    from scipy.stats import norm

    C = np.zeros((1, 3, 3))
    C[0, 2, 2] = (2e-5) ** 2
    p = zone_confidence([[0.0, 0.0, 1e-5]], C, [[1e-4, 1e-4, 5e-5]])
    assert p[0] == pytest.approx(norm.cdf(5e-5, 1e-5, 2e-5) - norm.cdf(-5e-5, 1e-5, 2e-5), abs=1e-5)
    P, Mp, offset, t, R_J, X_J, R_W, X_W = _case(2, inconsistent=0.0)
    z = judge_zones([f"KC{i}" for i in range(len(P))], R_W, X_W, np.eye(6) * 1e-14, R_J, X_J, np.eye(6) * 1e-14, P, Mp, offset,
                    t, 0.95)
    assert z.in_tolerance and z.in_zone.all() and (z.confidence > 0.99).all()
    assert z.to_list()[0]["name"] == "KC0"


def test_in_tolerance_needs_every_zone():
    """One characteristic out of its zone (the others well inside) is not in tolerance."""
    P, Mp, offset, t, R_J, X_J, R_W, X_W = _case(2, inconsistent=0.0)
    off = offset.copy()
    off[1, 2] += 3 * t[1, 2]  # characteristic 1 three half-widths off across
    z = judge_zones([f"KC{i}" for i in range(len(P))], R_W, X_W, np.eye(6) * 1e-14, R_J, X_J, np.eye(6) * 1e-14, P, Mp, off, t, 0.95)
    assert not z.in_tolerance and list(z.in_zone) == [i != 1 for i in range(len(P))]
    assert z.confidence[1] < 1e-6 and np.delete(z.confidence, 1).min() > 0.99


def _clarabel_step(d0, G):
    """The linear program of one round, min s s.t. |d0 + G delta| <= s, as Clarabel's cone
    program (a different solver and formulation: interior point, A x + slack = b, slack >= 0)."""
    import clarabel
    from scipy import sparse

    n = len(d0)
    ones = np.ones((n, 1))
    A = sparse.csc_matrix(np.block([[G, -ones], [-G, -ones]]))
    b = np.concatenate([-d0, d0])
    q = np.zeros(7)
    q[6] = 1.0
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = settings.tol_gap_rel = settings.tol_feas = 1e-12
    sol = clarabel.DefaultSolver(sparse.csc_matrix((7, 7)), q, A, b, [clarabel.NonnegativeConeT(2 * n)], settings).solve()
    assert "Solved" in str(sol.status), sol.status
    return np.array(sol.x)[:6], str(sol.status)


@pytest.mark.parametrize("seed", range(4))
def test_fit_to_tolerance_highs_against_clarabel(seed):
    """The same rounds solved by Clarabel instead of HiGHS reach the same optimum."""
    from wingalign.metrology import joinfit

    P, Mp, offset, t, R_J, X_J, _, _ = _case(seed)
    a = fit_to_tolerance(R_J, X_J, P, Mp, offset, t, np.eye(3), np.zeros(3))
    b = joinfit._iterate(_clarabel_step, R_J, X_J, P, Mp, offset, t, np.eye(3), np.zeros(3), "tolerance")
    assert a.objective == pytest.approx(b.objective, rel=1e-7)
