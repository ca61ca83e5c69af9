"""The same closed chain in MuJoCo: an independent multibody engine against the servo kernel.

MuJoCo model (MJCF built from the cell): per positioner a chain of three slide joints with
bodies of mass m1, m2, m3 (so MuJoCo's own mass matrix gives x: m1+m2+m3, y: m2+m3, z: m3)
and ``armature`` = J (2 pi / l eta)^2 (the reflected rotor inertia), driven by ``motor``
actuators with gear 1 / k_s (ctrl = motor torque); the wing a free body (mass, full
inertia at its centre of mass) with a site at each attachment point. MuJoCo integrates
the multibody dynamics (semi-implicit Euler, 0.1 ms); the contact spring-dampers are
applied between ``mj_step1`` and ``mj_step2`` from MuJoCo's site positions and
velocities (``mj_objectVelocity``) through ``mj_applyFT``, and so is the axis friction
law (its normal load from those forces). The drives run the same law at the same 1 ms
servo period in python. A jammed axis is held by projection (its joint reset after each
step). Not shared with the kernel: kinematics, mass matrices, the wing's rotation and
gyroscopic terms, the integrator.

Two of the plant's terms barely show in the paper's slow move (the gyroscopic moment
omega x I omega is ~0.03 N m there, the contact damping ~0.1 N): each has its own case
where it matters, and a negative control that runs the same comparison with that term
mutated (the kernel's gyroscopic term off, MuJoCo's contact damping with its sign flipped
or zero) and requires the agreement to break, so the comparison is shown able to see the
term it checks.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from cells import make_cell
import needs

mujoco = needs.try_import("mujoco")


@pytest.fixture(autouse=True, scope="module")
def _needs_mujoco():
    """Every test here needs mujoco: skipped without it, failed under CI."""
    needs.require(mujoco, "mujoco", "pip package mujoco, the engines extra: make venv installs it")

from wingalign.servo import kernel as K  # noqa: E402
from wingalign.core.rotations import matrix_to_quaternion  # noqa: E402
from wingalign.servo.api import build_inputs, run_inputs  # noqa: E402


def _f(v) -> str:
    return repr(float(v))


def mjcf(cell, inp, dt):
    N = cell.n
    ks = cell.lead * cell.reduction / (2 * np.pi)
    arm = cell.rotor_inertia / ks**2
    X0 = inp.position0[3 * N : 3 * N + 3] - inp.rotation0 @ cell.com  # origin of {M}
    q = matrix_to_quaternion(inp.rotation0)  # x y z w
    I, c = cell.inertia, cell.com
    s = [f'<mujoco model="wing"><option timestep="{_f(dt)}" gravity="0 0 {_f(-cell.gravity)}" integrator="Euler"><flag contact="disable"/></option><worldbody>']
    for i, nm in enumerate(cell.names):
        b, g = cell.base_origin[i], cell.base_yaw[i]
        m1, m2, m3 = cell.masses[i]
        s.append(f'<body name="{nm}_base" pos="{_f(b[0])} {_f(b[1])} {_f(b[2])}" euler="0 0 {_f(g)}">')
        for k, (a, m) in enumerate(zip("xyz", (m1, m2, m3))):
            axis = ("1 0 0", "0 1 0", "0 0 1")[k]
            s.append(f'<body name="{nm}_{a}"><inertial pos="0 0 0" mass="{_f(m)}" diaginertia="1 1 1"/><joint name="{nm}_{a}" type="slide" axis="{axis}" armature="{_f(arm[i, k])}"/>')
        s.append(f'<site name="{nm}_ee"/></body></body></body></body>')
    s.append(f'<body name="wing" pos="{_f(X0[0])} {_f(X0[1])} {_f(X0[2])}" quat="{_f(q[3])} {_f(q[0])} {_f(q[1])} {_f(q[2])}"><freejoint/>')
    s.append(f'<inertial pos="{_f(c[0])} {_f(c[1])} {_f(c[2])}" mass="{_f(cell.mass)}" fullinertia="{_f(I[0, 0])} {_f(I[1, 1])} {_f(I[2, 2])} {_f(I[0, 1])} {_f(I[0, 2])} {_f(I[1, 2])}"/>')
    for i, nm in enumerate(cell.names):
        r = cell.attach[i]
        s.append(f'<site name="{nm}_att" pos="{_f(r[0])} {_f(r[1])} {_f(r[2])}"/>')
    s.append("</body></worldbody><actuator>")
    for i, nm in enumerate(cell.names):
        for k, a in enumerate("xyz"):
            s.append(f'<motor name="{nm}_{a}_m" joint="{nm}_{a}" gear="{_f(1 / ks[i, k])}"/>')
    s.append("</actuator></mujoco>")
    return "".join(s)


def run_mujoco(cell, inp, dt, n_ticks, *, contact_damping=None):
    """The servo loop on MuJoCo; honours stall and encoder-offset faults (no supervisor).

    contact_damping: N s/m, default the kernel's (a negative control passes another)."""
    m = mujoco.MjModel.from_xml_string(mjcf(cell, inp, dt))
    d = mujoco.MjData(m)
    N = cell.n
    o = 3 * N
    d.qpos[:o] = inp.position0[:o]
    mujoco.mj_forward(m, d)
    Ts = inp.period
    per = int(round(Ts / dt))
    sid = lambda name: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, name)  # noqa: E731
    bid = lambda name: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)  # noqa: E731
    ee = [sid(f"{nm}_ee") for nm in cell.names]
    att = [sid(f"{nm}_att") for nm in cell.names]
    rod = [bid(f"{nm}_z") for nm in cell.names]
    wing = bid("wing")
    ax, fax = inp.axis_params, inp.axis_faults
    ks, vs, Kc = ax[..., K.AXIS_SCREW], inp.scalars[K.SCALAR_FRICTION_SPEED], inp.scalars[K.SCALAR_CONTACT_STIFFNESS]
    Cc = inp.scalars[K.SCALAR_CONTACT_DAMPING] if contact_damping is None else contact_damping
    pp, g0, G = inp.positioner_params, cell.gravity, inp.base_rotation
    integ = inp.integrator0.copy()
    qprev = None
    locked = np.zeros(o, dtype=bool)
    hold = np.zeros(o)
    res6 = np.zeros(6)
    qfrc = np.zeros(m.nv)
    z3 = np.zeros(3)
    out = {k: [] for k in ("err", "tau", "f", "internal")}
    Tp = inp.plan.shape[0]
    for n in range(n_ticks):
        t = n * Ts
        new = (~locked) & (t >= fax[..., K.FAULT_STALL_AT].ravel() - 1e-12)
        locked |= new
        hold[new] = d.qpos[:o][new]
        d.qvel[:o][new] = 0.0
        P = inp.plan[min(n, Tp - 1)]
        jc, vc, ac = P[..., K.PLAN_JOINT], P[..., K.PLAN_SPEED], P[..., K.PLAN_ACCELERATION]
        tc = P[..., K.PLAN_TORQUE_NO_FRICTION] + ks * ax[..., K.AXIS_VISCOUS] * vc + P[..., K.PLAN_TORQUE_FRICTION] * np.tanh(np.abs(vc) / vs)
        off = np.where(t >= fax[..., K.FAULT_OFFSET_AT] - 1e-12, fax[..., K.FAULT_OFFSET], 0.0)
        res = ax[..., K.AXIS_ENCODER]
        qm = res * np.floor((d.qpos[:o].reshape(N, 3) + off) / res + 0.5)
        qprev = qm if qprev is None else qprev
        e_v = vc + ax[..., K.AXIS_KP] * (jc - qm) - (qm - qprev) / Ts
        tau = ks * (ax[..., K.AXIS_KV] * e_v + integ + tc / ks)
        integ = integ + ax[..., K.AXIS_KI] * e_v * Ts
        qprev = qm
        d.ctrl[:] = tau.ravel()
        for s in range(per):
            mujoco.mj_step1(m, d)
            f = np.empty((N, 3))
            for i in range(N):
                mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_SITE, ee[i], res6, 0)
                vee = res6[3:].copy()
                mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_SITE, att[i], res6, 0)
                f[i] = Kc * (d.site_xpos[ee[i]] - d.site_xpos[att[i]]) + Cc * (vee - res6[3:])
            qfrc[:] = 0.0
            for i in range(N):
                mujoco.mj_applyFT(m, d, f[i], z3, d.site_xpos[att[i]], wing, qfrc)
                mujoco.mj_applyFT(m, d, -f[i], z3, d.site_xpos[ee[i]], rod[i], qfrc)
            h = np.einsum("nji,nj->ni", G, f)
            qv = d.qvel[:o].reshape(N, 3)
            Nl = np.stack([np.abs(pp[:, K.POS_MASS_ON_X] * g0 + h[:, 2] + pp[:, K.POS_MASS_ON_Z] * ac[:, 2]), np.abs(pp[:, K.POS_MASS_ON_Y] * g0 + h[:, 2] + pp[:, K.POS_MASS_ON_Z] * ac[:, 2]), np.hypot(h[:, 0], h[:, 1])], 1)
            qfrc[:o] -= (ax[..., K.AXIS_FRICTION] * Nl * np.tanh(qv / vs) + ax[..., K.AXIS_VISCOUS] * qv).ravel()
            d.qfrc_applied[:] = qfrc
            if s == 0:
                R = d.xmat[wing].reshape(3, 3)
                out["err"].append(jc - qm)
                out["tau"].append(tau)
                out["f"].append(f)
                out["internal"].append(np.linalg.norm((f @ R).ravel() @ inp.null_space))
            mujoco.mj_step2(m, d)
            d.qpos[:o][locked] = hold[locked]
            d.qvel[:o][locked] = 0.0
    return {k: np.array(v) for k, v in out.items()}


def test_mujoco_mass_matrix_is_the_axis_inertia():
    from wingalign.servo.api import axis_inertia

    cell = make_cell(duration=1.0)
    inp = build_inputs(cell)
    m = mujoco.MjModel.from_xml_string(mjcf(cell, inp, 1e-4))
    d = mujoco.MjData(m)
    d.qpos[:9] = inp.position0[:9]
    mujoco.mj_forward(m, d)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    np.testing.assert_allclose(np.diag(M)[:9], axis_inertia(cell, load=False).ravel(), rtol=1e-12)
    np.testing.assert_allclose(M[:9, :9], np.diag(np.diag(M)[:9]), atol=1e-12)  # orthogonal slides


def test_nominal_move_agrees_with_mujoco():
    """Paper move in 2 s (10x faster than the paper's, so dynamics matter). Stated
    tolerances: following errors within 5 % of their peak (~2.3 um; MuJoCo vs kernel
    measured 1.2 %), contact forces within 0.5 N of ~2300 N (measured 0.13 N), torques
    within 1 % of their peak (measured 0.35 %)."""
    cell = make_cell(duration=2.0)
    inp = build_inputs(cell, supervisor=False)
    T = inp.n_ticks
    mj = run_mujoco(cell, inp, 1e-4, T)
    r = run_inputs(inp)
    epk = np.abs(r.following_error).max()
    assert np.abs(mj["err"] - r.following_error).max() < 0.05 * epk
    assert np.abs(mj["f"] - r.contact_force).max() < 0.5
    assert np.abs(mj["tau"] - r.torque).max() < 0.01 * np.abs(r.torque).max()
    assert np.abs(mj["internal"] - r.internal_force).max() < 0.5


def test_faulted_chain_agrees_with_mujoco():
    """A jammed z axis and an encoder offset load the wing with kN of internal force: the two
    engines agree on the contact forces within 1 % of their peak (measured 0.5 %, at the
    offset's torque jump; MuJoCo's first-order Euler needs 50 us steps there, it converges
    onto the kernel as its step halves), on the internal force within 1 %, on the
    following errors within 2 % of their peak (measured 0.002 %)."""
    cell = make_cell(duration=2.0)
    inp = build_inputs(cell, ["P2.z:stall@0.3s", "P3.y:offset=50um@0.1s"], supervisor=False)
    T = 800
    mj = run_mujoco(cell, inp, 5e-5, T)
    r = run_inputs(inp)
    fpk = np.abs(r.contact_force[:T]).max()
    ipk = r.internal_force[:T].max()
    assert ipk > 2000  # the faults did load the wing
    assert np.abs(mj["f"] - r.contact_force[:T]).max() < 0.01 * fpk
    assert np.abs(mj["internal"] - r.internal_force[:T]).max() < 0.01 * ipk
    assert np.abs(mj["err"] - r.following_error[:T]).max() < 0.02 * np.abs(r.following_error[:T]).max()


def _gyroscopic_case():
    """A fast two-axis turn (phi and theta 0.3 rad in 1.5 s, |omega| up to ~0.5 rad/s) of a
    wing with unequal principal inertias (200, 1500, 1600 kg m^2): omega has parts along two
    principal axes, so omega x I omega is ~10^2 N m."""
    return make_cell(inertia=(200.0, 1500.0, 1600.0), start=(0.0, 0.0, 0.0, 0.3, 0.3, 0.0), duration=1.5)


def test_gyroscopic_term_agrees_with_mujoco_and_the_comparison_sees_it():
    """The kernel's omega x I omega (the only use of ServoInputs.wing_inertia; the angular
    acceleration uses wing_inertia_inv) against MuJoCo's own free-body dynamics. Dropping
    the term (wing_inertia = 0, exactly the mutation of deleting it from the kernel) moves
    the contact forces by ~220 N (and the torques by 0.08 N m); the engines must agree
    within 5 % of that: 10 N (measured 4.1 N) and 0.004 N m (measured 7e-4 N m), and MuJoCo
    must disagree with the mutated kernel by more than 100 N (measured 218 N)."""
    cell = _gyroscopic_case()
    inp = build_inputs(cell, supervisor=False)
    r = run_inputs(inp)
    no_gyro = run_inputs(dataclasses.replace(inp, wing_inertia=np.zeros((3, 3))))
    mj = run_mujoco(cell, inp, 1e-4, inp.n_ticks)
    assert np.abs(mj["f"] - r.contact_force).max() < 10.0  # N; 5 % of the term's effect
    assert np.abs(mj["tau"] - r.torque).max() < 0.004  # N m; measured 7e-4, the term's effect 0.079
    effect = np.abs(no_gyro.contact_force - r.contact_force).max()
    assert effect > 200.0  # the case does exercise the term (measured 219 N)
    assert np.abs(mj["f"] - no_gyro.contact_force).max() > 100.0  # negative control (measured 218 N)


def test_contact_damping_agrees_with_mujoco_and_the_comparison_sees_it():
    """The wing at rest; a 20 um encoder offset on P1.x at 20 ms kicks the drive and the
    contacts ring (~190 Hz, damping ratio ~0.24, a transient of ~230 N). Over the 80 ms
    after it the contact forces of the two engines agree within 7 N, 3 % of the transient's
    peak (measured 1.6 N, MuJoCo at 20 us). Negative controls: MuJoCo with the contact
    damping's sign flipped (the ringing grows) or with no damping must disagree with the
    kernel by more than 50 N within 40 ms."""
    still = (0.0,) * 6
    cell = make_cell(start=still, target=still, duration=0.1)
    inp = build_inputs(cell, ["P1.x:offset=20um@0.02s"], supervisor=False)
    r = run_inputs(inp)
    dt = 2e-5
    mj = run_mujoco(cell, inp, dt, inp.n_ticks)
    assert np.abs(mj["f"] - r.contact_force).max() < 7.0  # N, 3 % of the transient
    jump = 20  # the tick of the offset
    transient = np.abs(r.contact_force - r.contact_force[jump - 1]).max()
    assert transient > 200.0  # the case does ring the contacts (measured 227 N)
    C = inp.scalars[K.SCALAR_CONTACT_DAMPING]
    assert C > 0
    window = 60  # 40 ms after the jump: the flipped run has grown far off but is still finite
    for label, damping in (("sign flipped", -C), ("zero", 0.0)):
        bad = run_mujoco(cell, inp, dt, window, contact_damping=damping)
        assert np.isfinite(bad["f"]).all(), label
        assert np.abs(bad["f"] - r.contact_force[:window]).max() > 50.0, label  # negative control
