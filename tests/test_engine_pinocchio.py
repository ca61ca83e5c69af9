"""Independent engine check: the N-PPPS closed chain in Pinocchio, driven by OUR axis forces.

The mechanism is rebuilt from SPEC.md alone in Pinocchio's own terms (rigid bodies,
joints, constraints; Pinocchio computes its dynamics with its own algorithms):

* the wing: a free-flyer joint carrying a body of mass m_B, centre of mass c and inertia
  I_B about c (all in {M}); gravity from the cell (model.gravity);
* positioner i: three prismatic joints in series along its base-yawed x, y, z axes
  (placement Rz(gamma_i), b_i), bodies m1 (x slide), m2 (y slide + cylinder), m3 (rod);
  so the x joint carries m1 + m2 + m3, the y joint m2 + m3 and the z joint m3, as Eq. 22
  implies (checked below on Pinocchio's mass matrix and gravity torques);
* a 3D point constraint (RigidConstraintModel CONTACT_3D) joins each rod tip to the
  wing's attachment point r_i: the closed chain.

Given the planned state (q, v from our inverse kinematics and the planned wing motion)
and our axial forces F as the joint forces (friction off: Pinocchio has no Coulomb
friction; rotor inertia is not part of F), ``pinocchio.constraintDynamics`` returns the
unique acceleration of the closed chain and the constraint forces. They must be the
planned accelerations (joints, X'', omega') and our contact forces f_i; with one axis
force changed by 10 % they must not be; internal (null-space) forces must change the
constraint forces but not the accelerations. Integrating Pinocchio's dynamics over the
whole move (RK4 on the configuration manifold) must reproduce the planned motion.
"""
from __future__ import annotations

import numpy as np
import pytest
from cells import make_cell, square_cell_dict
import needs

import wingalign
from wingalign.core import distribution, dynamics
from wingalign.core.rotations import rz
from wingalign.core.simulate import simulate

pin = needs.try_import("pinocchio")


@pytest.fixture(autouse=True, scope="module")
def _needs_pinocchio():
    """Every test here needs pinocchio: skipped without it, failed under CI."""
    needs.require(pin, "pinocchio", "pip package pin, the engines extra: make venv installs it")

#: measured (41 instants, both cells): <= 4.5e-14 m/s^2 (joints), 5.6e-15 m/s^2 (X''),
#: 5.5e-15 rad/s^2 (omega'), 7e-16 relative (constraint forces ~2e3 N): the roundoff of a
#: KKT solve with g0 ~ 10 m/s^2 in it. A 10 % change of any one axis force moves the
#: accelerations by >= 3e-5 (in these cells).
ACC_TOL = 1e-12  # m/s^2 and rad/s^2, absolute
FORCE_RTOL = 1e-12  # constraint forces, relative to the largest contact force
#: RK4 over the paper's 20 s move with h = 0.05 s: measured 2.2e-10 m, 1.2e-10 rad
#: (2e-9 with h = 0.1 s: it is RK4's truncation error)
MOTION_TOL = 1e-8  # m and rad


class ClosedChain:
    """Pinocchio model + data of a cell's wing, positioners and point constraints."""

    def __init__(self, cell):
        self.cell = cell
        m = pin.Model()
        m.gravity = pin.Motion(np.array([0.0, 0.0, -cell.gravity]), np.zeros(3))
        self.wing = m.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "wing")
        m.appendBodyToJoint(self.wing, pin.Inertia(cell.mass, np.array(cell.com, dtype=float), np.array(cell.inertia, dtype=float)), pin.SE3.Identity())
        self.axes = []
        for i, name in enumerate(cell.names):
            parent, ids = 0, []
            base = pin.SE3(rz(cell.base_yaw[i]), np.array(cell.base_origin[i], dtype=float))
            for k, joint in enumerate((pin.JointModelPX(), pin.JointModelPY(), pin.JointModelPZ())):
                jid = m.addJoint(parent, joint, base if k == 0 else pin.SE3.Identity(), f"{name}_{'xyz'[k]}")
                # a slide of some size: its rotational inertia never acts (it only translates)
                m.appendBodyToJoint(jid, pin.Inertia.FromBox(float(cell.masses[i, k]), 0.3, 0.3, 0.3), pin.SE3.Identity())
                ids.append(jid)
                parent = jid
            self.axes.append(ids)
        self.model = m
        self.data = m.createData()
        self.constraints = [
            pin.RigidConstraintModel(
                pin.ContactType.CONTACT_3D, m, self.wing, pin.SE3(np.eye(3), np.array(cell.attach[i], dtype=float)), self.axes[i][2], pin.SE3.Identity(), pin.ReferenceFrame.LOCAL
            )
            for i in range(cell.n)
        ]
        self.cdata = [c.createData() for c in self.constraints]
        pin.initConstraintDynamics(m, self.data, self.constraints, self.cdata)
        self.prox = pin.ProximalSettings(1e-14, 0.0, 1)  # mu = 0: the exact KKT solution
        w = m.joints[self.wing]
        self.wq, self.wv = w.idx_q, w.idx_v
        self.qidx = np.array([[m.joints[j].idx_q for j in ids] for ids in self.axes])
        self.vidx = np.array([[m.joints[j].idx_v for j in ids] for ids in self.axes])

    def state(self, run, k):
        """(q, v) of the planned motion at sample k: wing pose/twist, joints from our IK."""
        mo = run.motion
        R = mo.R[k]
        q = np.zeros(self.model.nq)
        v = np.zeros(self.model.nv)
        q[self.wq:self.wq + 3] = mo.X[k]
        q[self.wq + 3:self.wq + 7] = pin.Quaternion(R).coeffs()
        v[self.wv:self.wv + 3] = R.T @ mo.Xd[k]  # free-flyer velocity: body frame
        v[self.wv + 3:self.wv + 6] = mo.omega[k]
        q[self.qidx] = run.joint[k]
        v[self.vidx] = run.velocity[k]
        return q, v

    def tau(self, F):
        """Joint forces: our axial forces F (N, 3) on the prismatic joints, 0 on the wing."""
        tau = np.zeros(self.model.nv)
        tau[self.vidx] = F
        return tau

    def solve(self, q, v, tau):
        """Pinocchio's constrained accelerations. Returns (X'' (3,) in {F}, omega' (3,) in
        {M}, joint accelerations (N, 3), constraint forces (N, 3) on the wing in {M})."""
        ddq = pin.constraintDynamics(self.model, self.data, q, v, tau, self.constraints, self.cdata, self.prox).copy()
        return self.split(q, v, ddq) + (np.array([cd.contact_force.linear for cd in self.cdata]),)

    def split(self, q, v, ddq):
        R = pin.Quaternion(q[self.wq + 3:self.wq + 7]).matrix()
        vl, w = v[self.wv:self.wv + 3], v[self.wv + 3:self.wv + 6]
        # body-frame derivative of the body-frame velocity -> classical acceleration in {F}
        Xdd = R @ (ddq[self.wv:self.wv + 3] + np.cross(w, vl))
        return Xdd, ddq[self.wv + 3:self.wv + 6], ddq[self.vidx]


def _dynamic_cell():
    """N = 4, yawed and offset bases, com off the origin, a full (rotated) inertia, a
    quicker bigger move on the geodesic path."""
    c, s = np.cos(0.45), np.sin(0.45)
    Q = rz(0.4) @ np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    I = Q @ np.diag([900.0, 700.0, 1400.0]) @ Q.T
    d = square_cell_dict(
        com_mm=(120.0, -80.0, 300.0),
        inertia=(0.5 * (I + I.T)).tolist(),
        mass_kg=800.0,
        start=(80.0, -60.0, 40.0, 0.05, 0.04, -0.06),
        target=(-20.0, 10.0, 0.0, -0.01, 0.0, 0.02),
        duration=4.0,
        rate=50.0,
        path="geodesic",
    )
    return make_cell(d)


CELLS = {"paper": lambda: wingalign.load_cell(None), "yawed-4": _dynamic_cell}


@pytest.fixture(scope="module", params=sorted(CELLS))
def setup(request):
    cell = CELLS[request.param]()
    run = simulate(cell, friction=False)
    return cell, run, ClosedChain(cell)


def _instants(run, n=9):
    return np.unique(np.linspace(0, len(run.t) - 1, n).round().astype(int))


def test_chain_has_eq22_masses_and_gravity(setup):
    """Pinocchio's mass matrix and gravity forces of a positioner are Eq. 22's."""
    cell, run, ch = setup
    q, _ = ch.state(run, len(run.t) // 3)
    M = pin.crba(ch.model, ch.data, q)
    M = np.triu(M) + np.triu(M, 1).T
    g = pin.computeGeneralizedGravity(ch.model, ch.data, q)
    for i in range(cell.n):
        m1, m2, m3 = cell.masses[i]
        idx = ch.vidx[i]
        np.testing.assert_allclose(M[np.ix_(idx, idx)], np.diag([m1 + m2 + m3, m2 + m3, m3]), rtol=1e-14, atol=1e-9)
        np.testing.assert_allclose(g[idx], [0.0, 0.0, m3 * cell.gravity], rtol=1e-14, atol=1e-9)


def test_planned_state_closes_the_chain(setup):
    """Our IK puts every rod tip on its attachment point, with the same velocity."""
    cell, run, ch = setup
    for k in _instants(run):
        q, v = ch.state(run, k)
        pin.forwardKinematics(ch.model, ch.data, q, v)
        oMw, vw = ch.data.oMi[ch.wing], ch.data.v[ch.wing]
        for i in range(cell.n):
            r = np.array(cell.attach[i], dtype=float)
            oMt, vt = ch.data.oMi[ch.axes[i][2]], ch.data.v[ch.axes[i][2]]
            assert np.abs(oMw.act(r) - oMt.translation).max() <= 1e-12
            v_point = oMw.rotation @ (vw.linear + np.cross(vw.angular, r))
            assert np.abs(v_point - oMt.rotation @ vt.linear).max() <= 1e-14


@pytest.mark.parametrize("engine", ["numba", "numpy"])
def test_our_forces_give_the_planned_accelerations(setup, engine):
    cell, run, ch = setup
    if engine == "numpy":
        run = simulate(cell, friction=False, engine="numpy")
    fscale = np.abs(run.contact_force_wing).max()
    worst = np.zeros(4)
    for k in _instants(run):
        q, v = ch.state(run, k)
        Xdd, wd, jdd, lam = ch.solve(q, v, ch.tau(run.force[k]))
        err = np.array([
            np.abs(Xdd - run.motion.Xdd[k]).max(),
            np.abs(wd - run.motion.omegad[k]).max(),
            np.abs(jdd - run.acceleration[k]).max(),
            np.abs(lam - run.contact_force_wing[k]).max() / fscale,  # Pinocchio's force on the wing, {M}
        ])
        worst = np.maximum(worst, err)
    assert worst[0] <= ACC_TOL and worst[1] <= ACC_TOL and worst[2] <= ACC_TOL, worst
    assert worst[3] <= FORCE_RTOL, worst
    # the check is not vacuous: the accelerations are not tiny against the tolerance
    assert np.abs(run.acceleration).max() > 1e6 * ACC_TOL


def test_one_axis_force_off_by_10_percent_is_detected(setup):
    """Each actuator alone, its force scaled by 1.1 at mid-move: the accelerations move."""
    cell, run, ch = setup
    k = len(run.t) // 2
    q, v = ch.state(run, k)
    checked = 0
    for i in range(cell.n):
        for a in range(3):
            F = run.force[k].copy()
            if abs(F[i, a]) < 1.0:
                continue
            F[i, a] *= 1.1
            Xdd, wd, jdd, _ = ch.solve(q, v, ch.tau(F))
            dev = max(np.abs(Xdd - run.motion.Xdd[k]).max(), np.abs(wd - run.motion.omegad[k]).max(), np.abs(jdd - run.acceleration[k]).max())
            assert dev > 1e4 * ACC_TOL, (i, a, dev)
            checked += 1
    assert checked >= 2 * cell.n


def test_internal_forces_do_not_change_the_accelerations(setup):
    """Null-space contact forces (W e = 0), mapped to axis forces, squeeze the wing: the
    constraint forces change by exactly them, the accelerations do not. A force of the
    same size along W's row space does change the accelerations."""
    cell, run, ch = setup
    W = dynamics.wrench_matrix(cell)
    B = distribution.null_space(W)  # (3N, 3N - 6)
    rng = np.random.default_rng(3)
    k = len(run.t) // 3
    q, v = ch.state(run, k)
    R = run.motion.R[k]
    Rg = rz(cell.base_yaw)  # (N, 3, 3)
    for trial in range(3):
        e = B @ rng.normal(size=B.shape[1])
        e *= 2000.0 / np.linalg.norm(e)  # N
        df = e.reshape(cell.n, 3)  # extra force on the wing, {M}
        dF = np.einsum("nji,nj->ni", Rg, df @ R.T)  # the same in each positioner's axes
        Xdd, wd, jdd, lam = ch.solve(q, v, ch.tau(run.force[k] + dF))
        assert np.abs(Xdd - run.motion.Xdd[k]).max() <= ACC_TOL
        assert np.abs(wd - run.motion.omegad[k]).max() <= ACC_TOL
        assert np.abs(jdd - run.acceleration[k]).max() <= ACC_TOL
        np.testing.assert_allclose(lam, run.contact_force_wing[k] + df, rtol=0, atol=FORCE_RTOL * 2000.0 * 10)
        # the control: a force of the same size that is not internal
        row = W.T @ rng.normal(size=6)
        row *= 2000.0 / np.linalg.norm(row)
        dF2 = np.einsum("nji,nj->ni", Rg, row.reshape(cell.n, 3) @ R.T)
        Xdd2, wd2, _, _ = ch.solve(q, v, ch.tau(run.force[k] + dF2))
        assert max(np.abs(Xdd2 - run.motion.Xdd[k]).max(), np.abs(wd2 - run.motion.omegad[k]).max()) > 1e4 * ACC_TOL


def _integrate(ch, run, h, scale=None):
    """RK4 of Pinocchio's closed-chain dynamics driven by our forces; run sampled at 2/h.

    scale: optional (positioner, axis, factor) applied to that axis force all along.
    Returns the worst deviation from the planned motion: (wing position m, wing rotation
    rad, joint positions m) over the step times.
    """

    def acc(q, v, k):
        F = run.force[k].copy()
        if scale is not None:
            F[scale[0], scale[1]] *= scale[2]
        ddq = pin.constraintDynamics(ch.model, ch.data, q, v, ch.tau(F), ch.constraints, ch.cdata, ch.prox)
        return ddq.copy()

    m = ch.model
    q, v = ch.state(run, 0)
    worst = np.zeros(3)
    for s in range((len(run.t) - 1) // 2):
        k = 2 * s
        a1 = acc(q, v, k)
        q2, v2 = pin.integrate(m, q, v * h / 2), v + a1 * h / 2
        a2 = acc(q2, v2, k + 1)
        q3, v3 = pin.integrate(m, q, v2 * h / 2), v + a2 * h / 2
        a3 = acc(q3, v3, k + 1)
        q4, v4 = pin.integrate(m, q, v3 * h), v + a3 * h
        a4 = acc(q4, v4, k + 2)
        q = pin.integrate(m, q, h / 6 * (v + 2 * v2 + 2 * v3 + v4))
        v = v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        qp, _ = ch.state(run, k + 2)
        d = pin.difference(m, qp, q)
        worst = np.maximum(worst, [np.abs(q[ch.wq:ch.wq + 3] - qp[ch.wq:ch.wq + 3]).max(), np.abs(d[ch.wv + 3:ch.wv + 6]).max(), np.abs(q[ch.qidx] - qp[ch.qidx]).max()])
    return worst


def test_open_loop_motion_follows_the_plan():
    """Integrating Pinocchio's dynamics over the paper's whole move with our forces ends
    where the plan does (within RK4's error); one force 10 % off drifts far away."""
    cell = wingalign.load_cell(None)
    h = 0.05
    run = simulate(cell, 2.0 / h, friction=False)
    ch = ClosedChain(cell)
    ok = _integrate(ch, run, h)
    assert ok.max() <= MOTION_TOL, ok
    bad = _integrate(ch, run, h, scale=(1, 0, 1.1))  # P2's x axis, 10 % more
    assert bad.max() > 1e-3, bad
