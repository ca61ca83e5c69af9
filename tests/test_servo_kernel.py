"""The compiled servo kernel: against its numpy oracle, conservation laws, convergence order."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from cells import make_cell
from scipy.spatial.transform import Rotation

from wingalign.servo import kernel as K
from wingalign.servo import reference as ref
from wingalign.core.distribution import min_norm_forces
from wingalign.core.dynamics import required_wrench, wrench_matrix
from wingalign.servo.api import build_inputs, run_inputs
from wingalign.core.trajectory import plan_move


@pytest.fixture(scope="module")
def cell2():
    return make_cell(duration=2.0)


def test_kernel_matches_numpy_reference_with_faults(cell2):
    """Every recorded quantity of the numba loop equals the python/numpy loop's, with a stall,
    a cup release, an encoder offset and a lagging drive active in the same run."""
    faults = ["P2.z:stall@0.05s", "P1:release@0.1s", "P3.y:offset=20um@0.02s", "P1.x:lag=5ms@0.03s"]
    inp = build_inputs(cell2, faults, supervisor=False)
    T = 140
    r = ref.simulate_ref(inp, T)
    run = run_inputs(inp)
    for key, a in (("q", run.joint_measured), ("err", run.following_error), ("tau", run.torque), ("f", run.contact_force), ("internal", run.internal_force), ("R", run.wing_rotation), ("Xc", run.wing_com)):
        # the internal force is a projection of ~2 kN forces: its round-off scales with them
        scale = max(np.abs(r["f" if key == "internal" else key]).max(), 1e-12)
        assert np.abs(a[:T] - r[key]).max() <= 1e-9 * scale + 1e-15, key
    # the faults did something in that window
    assert r["internal"][-1] > 50 * r["internal"][0]


def test_second_order_convergence_by_step_halving(cell2):
    """Substeps 2, 4, 8 against 16 on a stall (a jump in the plant, then kN forces). With
    e(h) = c h^p the differences d(n) = e(h/n) - e(h/16) have the ratios d2/d4, d4/d8 =
    4.2, 5.0 for p = 2 and 2.33, 3.0 for p = 1: the test asks for more than halfway."""
    runs = {ns: run_inputs(build_inputs(cell2, ["P2.z:stall@0.5s"], substeps=ns, supervisor=False)) for ns in (2, 4, 8, 16)}
    refr = runs[16]
    d = {ns: np.abs(runs[ns].contact_force - refr.contact_force).max() for ns in (2, 4, 8)}

    def ratios(p):
        e = {n: (1 / n) ** p - (1 / 16) ** p for n in (2, 4, 8)}
        return e[2] / e[4], e[4] / e[8]

    (a2, a1), (b2, b1) = ratios(2), ratios(1)
    assert d[2] / d[4] > (a2 + b2) / 2 and d[4] / d[8] > (a1 + b1) / 2, d
    assert refr.internal_force.max() > 1000  # the stall loads the wing
    # with the default 2 substeps the peak internal force is converged to 0.1 %
    assert abs(runs[2].internal_force.max() - refr.internal_force.max()) < 1e-3 * refr.internal_force.max()


def _free_body_inputs():
    cell = make_cell(gravity=0.0, inertia=[[780.0, 30.0, -20.0], [30.0, 750.0, 10.0], [-20.0, 10.0, 830.0]])
    sv = dataclasses.replace(cell.servo, contact_stiffness=0.0, contact_damping=0.0)
    return build_inputs(dataclasses.replace(cell, servo=sv).with_move(duration=0.1), supervisor=False)


def test_free_wing_conserves_momentum_and_energy_on_so3():
    """No contacts, no gravity: the wing spins freely (about a non-principal axis). Angular
    momentum R I omega in {F} and kinetic energy are invariants of the exact motion; the
    rotation must stay orthonormal. 4000 steps of 1 ms."""
    inp = _free_body_inputs()
    N = 3
    nv = 3 * N + 6
    x = inp.position0.copy()
    v = np.zeros(nv)
    v[3 * N : 3 * N + 3] = [0.01, -0.02, 0.03]
    v[3 * N + 3 :] = [0.3, -0.5, 0.8]  # rad/s, body frame
    R = inp.rotation0.copy()
    I = inp.wing_inertia
    L0 = R @ I @ v[3 * N + 3 :]
    E0 = 0.5 * v[3 * N + 3 :] @ I @ v[3 * N + 3 :]
    X0 = x[3 * N : 3 * N + 3].copy()
    tau = np.zeros((N, 3))
    az = np.zeros(N)
    locked = np.ones((N, 3), dtype=np.int64)  # keep the axes still
    mode = np.zeros(N, dtype=np.int64)
    h = 1e-3
    for _ in range(4000):
        K.ros2_step(x, v, R, h, tau, az, locked, inp.axis_params, inp.positioner_params, inp.base_rotation, inp.base_origin, inp.attach_offset, inp.cup_normal, inp.wing_inertia, inp.wing_inertia_inv, inp.gravity, inp.scalars, mode)
    w = v[3 * N + 3 :]
    L = R @ I @ w
    E = 0.5 * w @ I @ w
    assert np.linalg.norm(L - L0) / np.linalg.norm(L0) < 1e-6
    assert abs(E - E0) / E0 < 1e-6
    assert np.abs(R.T @ R - np.eye(3)).max() < 1e-12 and np.linalg.det(R) == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(x[3 * N : 3 * N + 3], X0 + 4.0 * np.array([0.01, -0.02, 0.03]), rtol=0, atol=1e-12)


def test_free_wing_second_order_in_time():
    """The SO(3) update (RKMK with dexp^-1 to second order) converges at order 2: halving
    the step cuts the rotation error 4x (reference: 64 x finer)."""
    inp = _free_body_inputs()
    N = 3

    def spin(h, T=2.0):
        x, v, R = inp.position0.copy(), np.zeros(3 * N + 6), inp.rotation0.copy()
        v[3 * N + 3 :] = [0.3, -0.5, 0.8]
        args = (np.zeros((N, 3)), np.zeros(N), np.ones((N, 3), dtype=np.int64), inp.axis_params, inp.positioner_params, inp.base_rotation, inp.base_origin, inp.attach_offset, inp.cup_normal, inp.wing_inertia, inp.wing_inertia_inv, inp.gravity, inp.scalars, np.zeros(N, dtype=np.int64))
        for _ in range(int(round(T / h))):
            K.ros2_step(x, v, R, h, *args)
        return R

    Rref = spin(0.02 / 64)
    e = [np.linalg.norm(Rotation.from_matrix(spin(h) @ Rref.T).as_rotvec()) for h in (0.02, 0.01, 0.005)]
    assert e[0] / e[1] == pytest.approx(4, rel=0.15) and e[1] / e[2] == pytest.approx(4, rel=0.15), e


@pytest.mark.parametrize("friction", [False, True])
def test_stiff_jacobian_is_the_contact_jacobian(cell2, friction):
    """The W-method's A holds the contact springs' and dampers' exact derivatives (and the
    friction's speed slope): compare it with central differences of the accelerations.
    Left explicit: gyroscopic terms and, with friction, the normal-load slope
    mu dN/dq = mu K (2 % of the spring terms), checked here to be all that differs."""
    c = cell2 if friction else dataclasses.replace(cell2, friction=np.zeros((3, 3)))
    inp = build_inputs(c, supervisor=False)
    N = 3
    nv = 3 * N + 6
    rng = np.random.default_rng(1)
    x = inp.position0.copy()
    x[: 3 * N] += rng.normal(0, 1e-5, 3 * N)
    v = rng.normal(0, 1e-3, nv)
    R = inp.rotation0.copy()
    tau = rng.normal(0, 0.1, (N, 3))
    az = np.zeros(N)
    locked = np.zeros((N, 3), dtype=bool)
    mode = np.zeros(N, dtype=bool)
    acc, f, Pi, frd = ref.accelerations_ref(inp, x, v, R, tau, az, locked, mode)
    A = ref.stiff_jacobian_ref(inp, R, Pi, frd, locked)

    def acc_at(dx, dv):
        xx, vv = x + dx, v + dv
        xi = xx[3 * N + 3 :].copy()
        xx[3 * N + 3 :] = 0
        from wingalign.core.rotations import rotvec_to_matrix

        return ref.accelerations_ref(inp, xx, vv, R @ rotvec_to_matrix(xi), tau, az, locked, mode)[0]

    Jx = np.empty((nv, nv))
    Jv = np.empty((nv, nv))
    for c in range(nv):
        e = np.zeros(nv)
        e[c] = 1e-7
        Jx[:, c] = (acc_at(e, 0) - acc_at(-e, 0)) / 2e-7
        Jv[:, c] = (acc_at(0, e) - acc_at(0, -e)) / 2e-7
    Ax, Av = A[nv:, :nv], A[nv:, nv:]
    if friction:
        # the true Jacobian also has the rails' normal-load slope: a_x = -Minv mu |N_x| tanh(v/vs)
        # with N_x = m g0 + h_z + ..., and dh_z = A's z-axis row / (-Minv_z) (mu_z = 0 here)
        th = np.tanh(v[: 3 * N].reshape(N, 3) / inp.scalars[K.SCALAR_FRICTION_SPEED])
        for i in range(N):
            dhz_x = Ax[3 * i + 2] / -inp.axis_params[i, 2, K.AXIS_INV_MASS]
            dhz_v = Av[3 * i + 2] / -inp.axis_params[i, 2, K.AXIS_INV_MASS]
            for k in (0, 1):
                s_k = inp.axis_params[i, k, K.AXIS_INV_MASS] * inp.axis_params[i, k, K.AXIS_FRICTION] * th[i, k]  # N_x, N_y > 0 here
                Jx[3 * i + k] += s_k * dhz_x
                Jv[3 * i + k] += s_k * dhz_v
    # what is left (gyroscopic terms, the rotation's effect on R^T f) is tiny against
    # K / m ~ 1e6 1/s^2 and C / m ~ 500 1/s
    assert np.abs(Jx - Ax).max() < 1e-4 * np.abs(Ax).max()
    assert np.abs(Jv - Av).max() < 1e-3 * np.abs(Av).max()


def test_lu_and_exp_map():
    rng = np.random.default_rng(0)
    for n in (3, 15, 21):
        A = rng.normal(size=(n, n)) + n * np.eye(n) * rng.uniform(0, 1)
        b = rng.normal(size=n)
        LU = A.copy()
        piv = np.zeros(n, dtype=np.int64)
        K.lu_factor(LU, piv)
        x = b.copy()
        K.lu_solve(LU, piv, x)
        np.testing.assert_allclose(x, np.linalg.solve(A, b), rtol=1e-10, atol=1e-12)
    for xi in (np.zeros(3), np.array([1e-9, -2e-9, 3e-9]), np.array([0.3, -1.2, 2.0]), np.array([0, 0, np.pi - 1e-6])):
        out = np.empty((3, 3))
        K.expso3(xi, out)
        np.testing.assert_allclose(out, Rotation.from_rotvec(xi).as_matrix(), atol=1e-14)


def test_initial_state_is_the_static_equilibrium(cell2):
    """At t = 0 the wing rests on the springs: nothing on it accelerates, and the spring
    forces are the minimum-norm distribution W+ P of its weight (equal isotropic springs on
    a rigid body carry exactly the minimum-norm forces). The sag turns the wing by ~3e-5
    rad, so P is taken at the wing's actual rotation; against the plan's P(0) the forces
    differ by that turn of the weight (< 0.3 N of 2300 N)."""
    inp = build_inputs(cell2, supervisor=False)
    run = run_inputs(inp)
    N = 3
    acc, *_ = ref.accelerations_ref(inp, inp.position0, np.zeros(3 * N + 6), inp.rotation0, run.torque[0], np.zeros(N), np.zeros((N, 3), bool), np.zeros(N, bool))
    assert np.abs(acc[3 * N :]).max() < 1e-9
    W = wrench_matrix(cell2)
    R = run.wing_rotation[0]
    P = np.concatenate([cell2.mass * R.T @ np.array([0.0, 0.0, cell2.gravity]), np.zeros(3)])
    # to the second order of that 3e-5 rad turn (|b|^2 |rho| K ~ 0.05 N): the exact elastic
    # equilibrium has a ~0.01 N internal part
    np.testing.assert_allclose(run.contact_force_wing[0], min_norm_forces(W, P), rtol=0, atol=0.02)
    assert run.internal_force[0] < 0.02
    plan0 = min_norm_forces(W, required_wrench(cell2, plan_move(cell2.move, 1000.0)))[0]
    np.testing.assert_allclose(run.contact_force_wing[0], plan0, rtol=0, atol=0.3)


def test_released_cup_only_pushes():
    """A released cup: no force when pulled, the normal force when pushed, its tangential
    force capped at static_friction times the normal force."""
    d = None
    from cells import cell_dict

    d = cell_dict()
    for p in d["positioner"]:
        p["contact"] = {"normal": [0.0, 0.0, 1.0], "static_friction": 0.25, "vacuum_hold": "1000 N"}
    cell = make_cell(d)
    inp = build_inputs(cell, supervisor=False)
    N = 3
    nv = 3 * N + 6
    R = np.eye(3)
    mode = np.array([1, 0, 0])
    f = np.empty((N, 3))
    Pi = np.empty((N, 3, 3))
    Kc = inp.scalars[K.SCALAR_CONTACT_STIFFNESS]
    for push, tang in ((+1e-5, 0.0), (-1e-5, 0.0), (+1e-5, 2e-6), (+1e-5, 8e-6)):
        x = np.zeros(nv)
        v = np.zeros(nv)
        # put the wing so that p_1 = e_1 - (tang, 0, push): the spring pushes up by K push
        e1 = inp.base_origin[0] + inp.base_rotation[0] @ x[:3]
        x[3 * N : 3 * N + 3] = e1 - inp.attach_offset[0] - np.array([tang, 0.0, push])
        K.contact_forces(x, v, R, inp.base_rotation, inp.base_origin, inp.attach_offset, inp.cup_normal, inp.positioner_params, inp.scalars, mode, f, Pi)
        if push < 0:
            assert np.all(f[0] == 0.0)
        else:
            assert f[0, 2] == pytest.approx(Kc * push)
            assert abs(f[0, 0]) == pytest.approx(min(Kc * tang, 0.25 * Kc * push))
