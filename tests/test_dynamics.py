"""Newton-Euler and the force distribution against conservation laws and analytic cases.

Every law is checked at every sample of a run, with the derivatives taken numerically
(fourth-order central differences of positions, momenta and energies sampled along the
planned path), so they test the analytic q'', omega', X_c'' of the code, not repeat them.
"""
from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from cells import cell_dict, make_cell, positioner, square_cell_dict

from wingalign import simulate
from wingalign.core.distribution import distribute, internal_magnitude, internal_part, min_norm_forces, null_space, pseudoinverse
from wingalign.core.dynamics import gravity_vector, required_wrench, wrench_matrix
from wingalign.core.kinematics import inverse_kinematics
from wingalign.core.trajectory import plan

H = 1e-3  # s, step of the numerical derivatives
BIG = dict(start=(100.0, -50.0, 30.0, 0.4, 0.3, -0.5), target=(-20.0, 40.0, -10.0, -0.2, 0.6, 0.3), duration=4.0, rate=25.0)


def d_dt(f, t, h=H):
    """Fourth-order central difference of f(t) (arrays with time leading)."""
    return (-f(t + 2 * h) + 8 * f(t + h) - 8 * f(t - h) + f(t - 2 * h)) / (12 * h)


def d2_dt2(f, t, h=H):
    return (-f(t + 2 * h) + 16 * f(t + h) - 30 * f(t) + 16 * f(t - h) - f(t - 2 * h)) / (12 * h**2)


def motion_at(cell, t):
    m = cell.move
    return plan(m.start, m.target, m.duration, np.asarray(t, dtype=float), path=m.path)


CELLS = {
    # the paper's cell with its centre of mass moved off the origin, a big move
    "paper-com": lambda path: make_cell(cell_dict(name="paper-com", com_mm=(150.0, -200.0, 400.0), path=path, **BIG)),
    # N = 4, yawed and offset bases, centre of mass off the origin, full inertia tensor
    "square-com": lambda path: make_cell(
        square_cell_dict(name="square-com", com_mm=(-100.0, 250.0, 350.0), inertia=[[900, 40, -25], [40, 700, 15], [-25, 15, 1000]], path=path, **BIG)
    ),
}


@pytest.fixture(
    scope="module",
    params=[(c, p, e) for c in CELLS for p in ("euler313", "geodesic") for e in ("numba", "numpy")],
    ids=lambda cpe: "-".join(cpe),
)
def case(request):
    """(cell, run) for each test cell, orientation path and engine (the compiled kernel,
    the default, and the numpy reference pipeline)."""
    name, path, engine = request.param
    cell = CELLS[name](path)
    return cell, simulate(cell, engine=engine)


def test_sum_of_contact_forces_is_mass_times_com_acceleration(case):
    cell, run = case
    c = cell.com

    def Xc(t):
        m = motion_at(cell, t)
        return m.X + m.R @ c

    acc = d2_dt2(Xc, run.t)
    lhs = run.contact_force.sum(axis=1)  # (T, 3) in {F}
    rhs = cell.mass * (acc - gravity_vector(cell))
    err = np.abs(lhs - rhs).max()
    print(f"{cell.name}/{cell.move.path}: max |sum f - m (Xc'' - g)| = {err:.1e} N (weight {cell.mass * cell.gravity:.0f} N)")
    assert err < 1e-5
    # the centre-of-mass acceleration matters here: without it the law is broken
    assert np.abs(lhs - cell.mass * (d2_dt2(lambda t: motion_at(cell, t).X, run.t) - gravity_vector(cell))).max() > 1e-2


def test_moments_about_the_com_are_the_rate_of_angular_momentum(case):
    cell, run = case
    c, r = cell.com, cell.attach
    m = motion_at(cell, run.t)

    def H_F(t):  # angular momentum about the centre of mass, in {F}
        mm = motion_at(cell, t)
        return np.einsum("tij,jk,tk->ti", mm.R, cell.inertia, mm.omega)

    Xc = m.X + m.R @ c
    q = m.X[:, None] + np.einsum("tij,nj->tni", m.R, r)  # end-effector centres in {F}
    moment = np.cross(q - Xc[:, None], run.contact_force).sum(axis=1)
    dH = d_dt(H_F, run.t)
    err = np.abs(moment - dH).max()
    print(f"{cell.name}/{cell.move.path}: max |sum (q_i - Xc) x f_i - dH/dt| = {err:.1e} N m (peak {np.abs(dH).max():.1f})")
    assert err < 1e-7
    # about the origin of {M} instead of the centre of mass, the law does not hold
    wrong = np.cross(q - m.X[:, None], run.contact_force).sum(axis=1)
    assert np.abs(wrong - dH).max() > 10.0


def test_distribution_is_minimum_norm_and_exact(case):
    cell, run = case
    W = wrench_matrix(cell)
    F = run.contact_force_wing.reshape(len(run.t), -1)  # (T, 3N) in {M}
    # W F = P at every sample
    e_wf = np.abs(F @ W.T - run.wrench).max()
    # F in the row space of W: the internal part is ~0 ...
    e_int = np.abs(internal_part(W, run.contact_force_wing)).max()
    # ... and F is the minimum-norm solution of an independent solver (LAPACK gelsd)
    F_ls = scipy.linalg.lstsq(W, run.wrench.T, lapack_driver="gelsd")[0].T
    e_ls = np.abs(F - F_ls).max()
    print(f"{cell.name}/{cell.move.path}: |WF - P| {e_wf:.1e}, internal {e_int:.1e}, |F - lstsq| {e_ls:.1e} N")
    assert e_wf < 1e-9 and e_int < 1e-9 and e_ls < 1e-9
    np.testing.assert_allclose(run.internal_force, 0.0, atol=1e-9)
    # P in {M} about c, built from the planned motion
    np.testing.assert_allclose(required_wrench(cell, run.motion), run.wrench, atol=1e-9)


def test_general_solution_adds_only_internal_forces():
    cell = CELLS["square-com"]("euler313")
    W = wrench_matrix(cell)
    B = null_space(W)
    assert B.shape == (3 * cell.n, 3 * cell.n - 6)
    np.testing.assert_allclose(W @ B, 0.0, atol=1e-12)
    np.testing.assert_allclose(B.T @ B, np.eye(B.shape[1]), atol=1e-12)
    np.testing.assert_allclose(W @ pseudoinverse(W), np.eye(6), atol=1e-12)
    rng = np.random.default_rng(8)
    P = rng.normal(size=(50, 6)) * 1000
    e = rng.normal(size=(50, cell.n, 3)) * 500
    F0, F = min_norm_forces(W, P), distribute(W, P, e)
    np.testing.assert_allclose(F.reshape(50, -1) @ W.T, P, atol=1e-8)  # still balances the wing
    np.testing.assert_allclose(internal_part(W, F), internal_part(W, e), atol=1e-8)
    assert (np.linalg.norm(F.reshape(50, -1), axis=1) >= np.linalg.norm(F0.reshape(50, -1), axis=1) - 1e-9).all()
    np.testing.assert_allclose(internal_magnitude(W, F), np.linalg.norm(internal_part(W, e).reshape(50, -1), axis=1), rtol=1e-10)


def test_collinear_attachments_have_no_distribution():
    W = np.vstack([np.tile(np.eye(3), (1, 3)), np.zeros((3, 9))])
    with pytest.raises(ValueError, match="rank"):
        pseudoinverse(W)


# ---------------------------------------------------------------------------
# Power balance: the whole chain (kinematics, dynamics, distribution, Eq. 22)
# ---------------------------------------------------------------------------


def _energy(cell, t, *, rotors=False):
    """Kinetic + potential energy of wing and carriages (+ rotors) along the plan, J."""
    m = motion_at(cell, t)
    jm = inverse_kinematics(cell, m)
    c, g0 = cell.com, cell.gravity
    vc = m.Xd + np.einsum("tij,tj->ti", m.R, np.cross(m.omega, c))
    zc = (m.X + m.R @ c)[:, 2]
    E = 0.5 * cell.mass * (vc**2).sum(1) + 0.5 * np.einsum("ti,ij,tj->t", m.omega, cell.inertia, m.omega) + cell.mass * g0 * zc
    m1, m2, m3 = cell.masses.T
    v = jm.velocity
    E = E + (0.5 * ((m1 + m2 + m3) * v[..., 0] ** 2 + (m2 + m3) * v[..., 1] ** 2 + m3 * v[..., 2] ** 2) + m3 * g0 * jm.joint[..., 2]).sum(1)
    if rotors:
        k = cell.lead * cell.reduction / (2 * np.pi)
        E = E + (0.5 * cell.rotor_inertia * (v / k) ** 2).sum((1, 2))
    return E


@pytest.mark.parametrize("name", list(CELLS))
def test_power_of_the_axes_is_the_rate_of_energy(name):
    """sum over axes of F v (friction off) = d/dt (kinetic + potential energy)."""
    cell = CELLS[name]("euler313")
    # servo rotors of 20, 20, 0.5 kg mm^2 (SPEC erratum 4: real ones are 1e1..1e3), so they matter
    cell = cell.replace(rotor_inertia=np.tile([2e-5, 2e-5, 5e-7], (cell.n, 1)))
    run = simulate(cell, friction=False)
    power = (run.force * run.velocity).sum((1, 2))
    dE = d_dt(lambda t: _energy(cell, t), run.t)
    inner = slice(1, -1)
    err = np.abs(power - dE)[inner].max()
    print(f"{name}: max |sum F v - dE/dt| = {err:.1e} W (peak power {np.abs(power).max():.2f} W)")
    assert err < 1e-8
    # with rotor inertia: the motor shafts' power feeds the rotors too
    k = cell.lead * cell.reduction / (2 * np.pi)
    shaft = (run.torque * run.velocity / k).sum((1, 2))
    dE_r = d_dt(lambda t: _energy(cell, t, rotors=True), run.t)
    err_r = np.abs(shaft - dE_r)[inner].max()
    print(f"{name}: max |sum tau w - dE/dt (rotors incl.)| = {err_r:.1e} W")
    assert err_r < 1e-8
    assert np.abs(shaft - dE)[inner].max() > 1.0  # the rotors' share is not negligible
    # with friction: the axes put in more than the energy gained, never less
    fr = simulate(cell, friction=True)
    loss = (fr.force * fr.velocity).sum((1, 2)) - dE
    assert loss[inner].min() > -1e-8 and loss[inner].max() > 1.0


def test_power_balance_catches_a_wrong_force():
    """The check can fail: drop the carriage inertia of one axis and it is broken."""
    cell = CELLS["paper-com"]("euler313")
    run = simulate(cell, friction=False)
    F = run.force.copy()
    F[:, 0, 0] -= cell.masses[0].sum() * run.acceleration[:, 0, 0]
    dE = d_dt(lambda t: _energy(cell, t), run.t)
    assert np.abs((F * run.velocity).sum((1, 2)) - dE)[1:-1].max() > 1e-4


# ---------------------------------------------------------------------------
# Analytic cases
# ---------------------------------------------------------------------------


def test_wing_at_rest_carries_a_third_of_its_weight_on_each_z():
    r = np.array([[1.3, 0.4, 0.9], [-0.7, 1.6, 0.9], [-0.2, -1.1, 0.9]])  # m, a scalene triangle, equal height
    com = r.mean(0)
    P = [positioner(f"P{i + 1}", ri * 1e3, yaw_deg=y) for i, (ri, y) in enumerate(zip(r, (0.0, 40.0, -75.0)))]
    pose = (20.0, -30.0, 15.0, 0.0, 0.0, 0.0)
    cell = make_cell(cell_dict(P, com_mm=com * 1e3, start=pose, target=pose, gravity=9.80665, mass_kg=731.0, duration=2.0, rate=10))
    run = simulate(cell)
    w3 = 731.0 * 9.80665 / 3
    np.testing.assert_allclose(run.contact_force[..., 2], w3, rtol=1e-12)
    np.testing.assert_allclose(run.contact_force[..., :2], 0.0, atol=1e-9)
    np.testing.assert_array_equal(run.velocity, 0.0)
    # axial forces: the rod carries its share of the wing and its own weight; no friction at rest
    m3 = cell.masses[:, 2]
    np.testing.assert_allclose(run.force[..., 2], np.broadcast_to(w3 + m3 * 9.80665, (len(run.t), 3)), rtol=1e-12)
    np.testing.assert_allclose(run.force[..., :2], 0.0, atol=1e-9)
    k = cell.lead * cell.reduction / (2 * np.pi)
    np.testing.assert_allclose(run.torque[..., 2], np.broadcast_to(k[:, 2] * (w3 + m3 * 9.80665), (len(run.t), 3)), rtol=1e-12)


@pytest.mark.parametrize("path", ["euler313", "geodesic"])
def test_mirror_symmetric_cell_gives_mirror_symmetric_forces(path):
    """Layout and move symmetric about the x-z plane: forces of the mirrored pair mirror."""
    P = [
        positioner("A", (1200.0, 900.0, 1000.0), origin_mm=(300.0, 200.0, 0.0)),
        positioner("B", (1200.0, -900.0, 1000.0), origin_mm=(300.0, -200.0, 0.0)),
        positioner("C", (-1500.0, 0.0, 1100.0), origin_mm=(-400.0, 0.0, 0.0)),
    ]
    # translation in x and z, rotation about y only: R = Rz(-pi/2) Rx(theta) Rz(pi/2)
    start = (40.0, 0.0, -30.0, np.pi / 2, 0.0, -np.pi / 2)
    target = (-10.0, 0.0, 25.0, np.pi / 2, 0.3, -np.pi / 2)
    cell = make_cell(cell_dict(P, com_mm=(100.0, 0.0, 200.0), start=start, target=target, duration=5.0, rate=20, path=path))
    run = simulate(cell)
    M = np.array([1.0, -1.0, 1.0])
    assert np.abs(run.contact_force).max() > 100.0
    np.testing.assert_allclose(run.contact_force[:, 1], M * run.contact_force[:, 0], atol=1e-8)
    np.testing.assert_allclose(run.contact_force[:, 2, 1], 0.0, atol=1e-8)
    np.testing.assert_allclose(run.joint[:, 1], M * run.joint[:, 0], atol=1e-12)
    np.testing.assert_allclose(run.force[:, 1], M * run.force[:, 0], atol=1e-8)
    np.testing.assert_allclose(run.torque[:, 1], M * run.torque[:, 0], atol=1e-10)


def test_internal_part_equals_the_null_space_projection():
    """The O(N) form F - W+ (W F) against the projector onto an orthonormal basis of
    null(W) from the SVD (B B^T F), for forces with a large internal part, N = 3..40."""
    rng = np.random.default_rng(11)
    for n in (3, 7, 40):
        W = np.vstack([np.tile(np.eye(3), (1, n)), np.zeros((3, 3 * n))])
        r = rng.normal(size=(n, 3)) * 2.0
        for i in range(n):  # moment rows: r_i x f_i
            x, y, z = r[i]
            W[3:, 3 * i:3 * i + 3] = [[0, -z, y], [z, 0, -x], [-y, x, 0]]
        B = null_space(W)
        F = rng.normal(size=(20, n, 3)) * 300
        ref = (F.reshape(20, -1) @ B @ B.T).reshape(F.shape)
        scale = np.abs(F).max()
        np.testing.assert_allclose(internal_part(W, F), ref, atol=1e-12 * scale * n)
        np.testing.assert_allclose(internal_magnitude(W, F), np.linalg.norm(ref.reshape(20, -1), axis=1), rtol=1e-10)
        F0 = min_norm_forces(W, rng.normal(size=(20, 6)))
        assert internal_magnitude(W, F0).max() <= 1e-12 * np.abs(F0).max() * n
