"""Axis forces and motor torques (Eq. 22, 26): hand calculations, friction at rest, the
torque jump at the start (SPEC.md erratum 5), the speed deadband of sign(v)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from cells import cell_dict, make_cell, positioner

from wingalign import simulate
from wingalign.core.actuators import SPEED_DEADBAND, axis_forces, motor_speeds, motor_torques, screw_ratio
from wingalign.core.distribution import min_norm_forces
from wingalign.core.dynamics import required_wrench, wrench_matrix
from wingalign.core.kinematics import inverse_kinematics
from wingalign.core.simulate import run_from_forces
from wingalign.core.trajectory import plan


@pytest.fixture(scope="module")
def hand_cell():
    """Three positioners; P1 has its own numbers: masses 110/250/35 kg, friction 0.02,
    0.03, 0.1 (rod friction on), leads 5, 10, 4 mm, z reduction 0.02, rotors 30, 40,
    2 kg mm^2; gravity 9.81."""
    P = [
        positioner("P1", (500.0, 1100.0, 1200.0), lead_mm=(5.0, 10.0, 4.0), friction=(0.02, 0.03, 0.1), rotor_inertia_kg_mm2=(30.0, 40.0, 2.0)),
        positioner("P2", (-450.0, 1320.0, 1250.0)),
        positioner("P3", (250.0, -1500.0, 1100.0)),
    ]
    return make_cell(cell_dict(P))


def test_axis_forces_and_torques_by_hand(hand_cell):
    h = np.zeros((1, 3, 3))
    v = np.zeros((1, 3, 3))
    a = np.zeros((1, 3, 3))
    h[0, 0] = [12.0, -30.0, 900.0]  # N, force of P1's end-effector on the wing
    v[0, 0] = [2e-3, -1e-3, 5e-4]  # m/s
    a[0, 0] = [0.01, 0.02, -0.03]  # m/s^2
    F = axis_forces(hand_cell, h, v, a)[0, 0]
    g = 9.81
    Nx = (110 + 250 + 35) * g + 900.0 + 35 * (-0.03)  # 4773.9 N on the x rails
    Ny = (250 + 35) * g + 900.0 + 35 * (-0.03)  # 3694.8 N on the y rails
    Fx = 395 * 0.01 + 12.0 + 0.02 * (+1) * Nx
    Fy = 285 * 0.02 + (-30.0) + 0.03 * (-1) * Ny
    Fz = 35 * (-0.03) + 900.0 + 35 * g + 0.1 * (+1) * math.hypot(12.0, -30.0)
    assert F == pytest.approx([Fx, Fy, Fz], rel=1e-14)
    assert Fx == pytest.approx(111.428, abs=1e-9) and Fy == pytest.approx(-135.144, abs=1e-9)
    # tau = (l eta / 2 pi) F + (2 pi / (l eta)) J a
    tau = motor_torques(hand_cell, axis_forces(hand_cell, h, v, a), a)[0, 0]
    kx, ky, kz = 0.005 / (2 * math.pi), 0.010 / (2 * math.pi), 0.004 * 0.02 / (2 * math.pi)
    expect = [kx * Fx + 30e-6 * 0.01 / kx, ky * Fy + 40e-6 * 0.02 / ky, kz * Fz + 2e-6 * (-0.03) / kz]
    assert tau == pytest.approx(expect, rel=1e-14)
    # the rotor term of z: 2e-6 * 0.03 / 1.273e-5 = 4.71e-3 N m, a tenth of the load term
    assert abs(2e-6 * 0.03 / kz) == pytest.approx(4.712e-3, rel=1e-3)
    np.testing.assert_allclose(screw_ratio(hand_cell)[0], [kx, ky, kz], rtol=1e-15)
    np.testing.assert_allclose(motor_speeds(hand_cell, v)[0, 0], [2e-3 / kx, -1e-3 / ky, 5e-4 / kz], rtol=1e-15)
    # friction off: only the inertia, load and weight terms
    F0 = axis_forces(hand_cell, h, v, a, friction=False)[0, 0]
    assert F0 == pytest.approx([395 * 0.01 + 12.0, 285 * 0.02 - 30.0, 35 * (-0.03) + 900.0 + 35 * g], rel=1e-14)


def test_sign_of_zero_speed_is_zero_with_a_deadband(hand_cell):
    h = np.zeros((4, 3, 3))
    h[:, 0] = [12.0, -30.0, 900.0]
    a = np.zeros((4, 3, 3))
    v = np.zeros((4, 3, 3))
    v[:, 0, 0] = [0.0, 0.9 * SPEED_DEADBAND, 10 * SPEED_DEADBAND, -10 * SPEED_DEADBAND]
    F = axis_forces(hand_cell, h, v, a)[:, 0, 0]
    Nx = 395 * 9.81 + 900.0
    assert SPEED_DEADBAND == 1e-12
    assert F == pytest.approx([12.0, 12.0, 12.0 + 0.02 * Nx, 12.0 - 0.02 * Nx], rel=1e-14)


def test_no_friction_at_rest_at_both_ends_of_the_move():
    cell = make_cell()  # the paper's case
    on, off = simulate(cell), simulate(cell, friction=False)
    for k in (0, -1):
        np.testing.assert_array_equal(on.velocity[k], 0.0)
        np.testing.assert_array_equal(on.force[k], off.force[k])
        np.testing.assert_array_equal(on.torque[k], off.torque[k])
    # in between, friction is on for the moving rail axes
    assert np.abs(on.force[1:-1, :, :2] - off.force[1:-1, :, :2]).min() > 1.0


def test_torque_jumps_when_an_axis_starts_to_move():
    """Erratum 5: at t = 0 the axes stand still (no friction); 1 ms later they move at
    ~1e-10 m/s and the full Coulomb force mu N acts, so tau jumps by (l eta / 2 pi) mu N."""
    cell = make_cell()
    m = cell.move
    t = np.array([0.0, 1e-3, 2e-3, m.duration - 1e-3, m.duration])
    motion = plan(m.start, m.target, m.duration, t)
    jm = inverse_kinematics(cell, motion)
    W = wrench_matrix(cell)
    P = required_wrench(cell, motion)
    run = run_from_forces(cell, motion, jm, P, min_norm_forces(W, P), W=W)
    v = jm.velocity
    assert (np.abs(v[1, :, :2]) > SPEED_DEADBAND).all() and (np.abs(v[1, :, :2]) < 1e-9).all()
    h = run.contact_force  # {F}; bases not turned in the paper's case
    m123, m23 = cell.masses.sum(1), cell.masses[:, 1:].sum(1)
    Nx = m123 * cell.gravity + h[0, :, 2]
    Ny = m23 * cell.gravity + h[0, :, 2]
    k = screw_ratio(cell)
    jump = np.stack([k[:, 0] * 0.02 * np.sign(v[1, :, 0]) * Nx, k[:, 1] * 0.02 * np.sign(v[1, :, 1]) * Ny], -1)
    np.testing.assert_allclose(run.torque[1, :, :2] - run.torque[0, :, :2], jump, rtol=1e-5)
    # the next millisecond changes the torque by almost nothing: the jump is a step
    assert np.abs(run.torque[2] - run.torque[1]).max() < 1e-5 * np.abs(jump).min()
    # and it drops off again at the end, when the axes come to rest
    assert np.abs(run.torque[-1, :, :2] - run.torque[-2, :, :2]).min() > 0.9 * np.abs(jump).min()
    # z has no rod friction in the paper (mu_z = 0): no jump there
    assert np.abs(run.torque[1, :, 2] - run.torque[0, :, 2]).max() < 1e-6


def test_rotor_inertia_and_friction_terms_along_a_run(hand_cell):
    """Changing only J or only mu changes tau by exactly the Eq. 26 / Eq. 22 term."""
    base = hand_cell.replace(rotor_inertia=np.zeros((3, 3)))
    run_j, run_0 = simulate(hand_cell), simulate(base)
    k = screw_ratio(hand_cell)
    np.testing.assert_allclose(run_j.torque - run_0.torque, hand_cell.rotor_inertia / k * run_j.acceleration, rtol=1e-9, atol=1e-15)
    np.testing.assert_array_equal(run_j.force, run_0.force)  # J is on the motor side only
    # rod friction of P1 (mu_z = 0.1) acts on the side load sqrt(hx^2 + hy^2)
    off = simulate(hand_cell, friction=False)
    h = run_j.contact_force[:, 0]
    side = 0.1 * np.sign(run_j.velocity[:, 0, 2]) * np.hypot(h[:, 0], h[:, 1])
    side[np.abs(run_j.velocity[:, 0, 2]) <= SPEED_DEADBAND] = 0.0
    np.testing.assert_allclose(run_j.force[:, 0, 2] - off.force[:, 0, 2], side, atol=1e-9)
    assert np.abs(side).max() > 1.0
