"""One axis alone, with a known plant: the drive law and the plant against analytic results.

The axis (no wing: contact stiffness 0) is a mass M = carriage + J (2 pi / l eta)^2. With
the velocity integral off, position P + velocity P gives exactly the second-order system
M x'' + kv x' + kv kp x = kv kp x_ref: its step overshoot exp(-pi zeta / sqrt(1 - zeta^2))
and 2 % settling time (from the closed-form response) are known. The simulated drive is
sampled (1 ms, zero-order hold, backward-difference speed), so it may differ a little;
the issue asks for 1 %.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from cells import make_cell
from scipy import signal

from wingalign.servo import api as S
from wingalign.servo.api import Gains, ServoError, axis_inertia, step_response, tune_gains


def _ideal(cell, period=1e-3):
    """No friction, a fine encoder, the given servo period."""
    sv = dataclasses.replace(cell.servo, encoder_resolution=np.full((cell.n, 3), 1e-12), period=period)
    return dataclasses.replace(cell, friction=np.zeros((cell.n, 3)), servo=sv)


def _analytic_second_order(zeta, wn, t):
    wd = wn * np.sqrt(1 - zeta**2)
    return 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / np.sqrt(1 - zeta**2) * np.sin(wd * t))


def _settling(t, y, band=0.02):
    out = np.flatnonzero(np.abs(y - 1) > band)
    return t[out[-1] + 1]


@pytest.mark.parametrize("axis, zeta, fn", [("P1.x", 0.5, 1.0), ("P2.y", 0.3, 1.0), ("P3.z", 0.5, 2.0)])
def test_step_response_matches_second_order(axis, zeta, fn):
    cell = _ideal(make_cell())
    i, k = int(axis[1]) - 1, "xyz".index(axis[-1])
    M = axis_inertia(cell, load=False)[i, k]
    wn = 2 * np.pi * fn
    kv, kp = 2 * zeta * M * wn, wn / (2 * zeta)
    g = Gains(np.full((3, 3), kp), np.full((3, 3), kv), np.zeros((3, 3)))
    step = 1e-3
    t, x, run = step_response(cell, axis, step, 4.0, gains=g)
    y = x / step
    ts = t - cell.servo.period  # the step is commanded at the second tick
    os_sim = y.max() - 1
    os_an = np.exp(-np.pi * zeta / np.sqrt(1 - zeta**2))
    tt = np.linspace(0, 4, 400_001)
    ts_an = _settling(tt, _analytic_second_order(zeta, wn, tt))
    ts_sim = _settling(ts, y)
    assert os_sim == pytest.approx(os_an, rel=0.01)
    assert ts_sim == pytest.approx(ts_an, rel=0.01)
    # the whole response, not only two numbers
    assert np.abs(y[1:] - _analytic_second_order(zeta, wn, ts[1:])).max() < 0.01
    # the other axes were not disturbed (no wing: nothing couples them)
    others = np.delete(run.following_error.reshape(len(t), -1), 3 * i + k, axis=1)
    assert np.abs(others).max() < 1e-9


def _tuned_deviation(period, fb):
    cell = _ideal(make_cell(), period)
    g = tune_gains(cell, fb, load=False)
    M = axis_inertia(cell, load=False)[0, 0]
    kp, kv, ki = g.kp[0, 0], g.kv[0, 0], g.ki[0, 0]
    # M s^3 + kv s^2 + (kv kp + ki) s + ki kp, numerator kv kp s + ki kp (no feed-forward)
    sys = signal.lti([kv * kp, ki * kp], [M, kv, kv * kp + ki, ki * kp])
    t, x, _ = step_response(cell, "P1.x", 1e-3, 2.0, gains=g)
    _, ya = sys.step(T=t[1:] - t[1])
    return np.abs(x[1:] / 1e-3 - ya).max(), x[-1] / 1e-3


def test_tuned_axis_matches_its_closed_loop_transfer_function():
    """The PI drive as tuned follows the continuous third-order loop; what differs is the
    sampling (zero-order hold and backward-difference speed: about one period of delay), so
    the deviation is first order in the period: about 0.2 % x f_b [Hz] x Ts [ms]."""
    d1, final = _tuned_deviation(1e-3, 5.0)
    d2, _ = _tuned_deviation(5e-4, 5.0)
    assert d2 < 0.01
    assert d1 / d2 == pytest.approx(2.0, rel=0.05)
    assert abs(final - 1) < 1e-3  # the integral removes the steady-state error


def test_z_axis_holds_its_weight_and_steps():
    """Gravity on the rod: the drive starts holding it, then follows the step (no sag)."""
    cell = _ideal(make_cell())
    t, x, run = step_response(cell, "P1.z", 1e-3, 2.0, gains=tune_gains(cell, 5.0, load=False))
    assert abs(x[1]) < 1e-8  # at rest before the step acts
    assert abs(x[-1] / 1e-3 - 1) < 2e-3


def test_tune_gains_formulas_and_bandwidth_limit():
    cell = make_cell()
    g = tune_gains(cell, 4.0)
    M = axis_inertia(cell)
    w = 2 * np.pi * 4.0
    np.testing.assert_allclose(g.kv, 2 * M * w)
    np.testing.assert_allclose(g.kp, w / 2)
    np.testing.assert_allclose(g.ki, S.TUNING_INTEGRAL * M * w**2)
    with pytest.raises(ServoError, match=r"too high for the servo period .* largest bandwidth that fits every axis is 15\.\d Hz"):
        tune_gains(cell, 40.0)
    with pytest.raises(ServoError, match="bandwidth"):
        tune_gains(cell, -1.0)


def test_axis_inertia_by_hand():
    cell = make_cell()
    M = axis_inertia(cell, load=False)
    k = 0.005 / (2 * np.pi)
    assert M[0, 0] == pytest.approx(395 + 5e-11 / k**2, rel=1e-12)
    assert M[0, 1] == pytest.approx(285 + 5e-11 / k**2, rel=1e-12)
    assert M[0, 2] == pytest.approx(35 + 1e-9 / (k * 0.02) ** 2, rel=1e-12)
    np.testing.assert_allclose(axis_inertia(cell) - M, 500 / 3)


@pytest.mark.parametrize("zeta, a", [(1.0, 0.1), (0.7, 0.2)])
def test_tuning_robustness_claim(zeta, a):
    """The docstring's Routh bound: with kv = 2 zeta M0 w, kp = w / 2 zeta, ki = a M0 w^2 the
    loop on a true inertia M is stable iff M / M0 < 4 zeta^2 (1 + a) / a."""
    bound = 4 * zeta**2 * (1 + a) / a
    w, M0 = 1.0, 1.0
    kv, kp, ki = 2 * zeta * M0 * w, w / (2 * zeta), a * M0 * w**2
    for ratio, stable in ((0.01, True), (0.98 * bound, True), (1.02 * bound, False)):
        roots = np.roots([ratio * M0, kv, kv * kp + ki, ki * kp])
        assert (roots.real.max() < 0) == stable, (ratio, roots)


def test_default_gains_stable_for_the_paper_cells_coupled_inertia():
    """The inertia the axes see through the rigid wing spans 0.70 .. 16.7 times the tuned one
    (the docstring's figure), inside the stability bound 44 of the default tuning."""
    cell = make_cell()
    from wingalign.core.rotations import euler313_to_matrix, skew

    R = euler313_to_matrix(cell.move.start[3:])
    rho = (cell.attach - cell.com) @ R.T
    J = np.zeros((9, 6))
    for i in range(3):
        J[3 * i : 3 * i + 3, :3] = np.eye(3)
        J[3 * i : 3 * i + 3, 3:] = -skew(rho[i])
    Mw = np.zeros((6, 6))
    Mw[:3, :3] = cell.mass * np.eye(3)
    Mw[3:, 3:] = R @ cell.inertia @ R.T
    A = J.T @ np.diag(axis_inertia(cell, load=False).ravel()) @ J + Mw
    B = J.T @ np.diag(axis_inertia(cell).ravel()) @ J
    lam = np.sort(np.real(np.linalg.eigvals(np.linalg.solve(B, A))))
    assert lam[0] == pytest.approx(0.70, abs=0.01) and lam[-1] == pytest.approx(16.7, abs=0.1)
    assert lam[-1] < 4 * S.TUNING_DAMPING**2 * (1 + S.TUNING_INTEGRAL) / S.TUNING_INTEGRAL
