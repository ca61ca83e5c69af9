"""The optimal force distribution (per-sample QP) against independent references.

- the torque map G f + d of the program against actuators.py (Eq. 22/26 written apart);
- W F = P at every sample, KKT residuals, and no sample whose forces break a limit
  (re-checked by checks.py, with the exact friction cone);
- a second, unrelated solver (clarabel, interior point) on random instances;
- optimality against the objective computed through actuators.py: no feasible step in
  the null space lowers it;
- the exact reduction: with w = 1/k^2 and no rail friction the objective is
  sum |f_i - g_i|^2 (A_i orthonormal), whose minimiser is W+ P + (I - W+ W) g in closed
  form; with no carriage masses and rotor inertia g = 0: the minimum-norm forces;
- an impossible wrench gives the named INFEASIBLE status, NaN forces and the conflicts.
"""
from __future__ import annotations

import math
import tomllib

import numpy as np
import pytest
from cells import paper_dict, square_cell_dict

from wingalign.core import actuators, distribution, dynamics, kinematics, trajectory
from wingalign.model.cell import load_cell, parse_cell
from wingalign.check.limits import check_run
from wingalign.check.optimal import (
    InfeasibleMove,
    QPStatus,
    build_qp,
    distribute_optimal,
    kkt_residuals,
    simulate_optimal,
    torque_map,
)
from wingalign.core.rotations import rotvec_to_matrix
from wingalign.core.simulate import simulate_numpy

from paths import REPO

LIMITS = REPO / "cells" / "paper-2009-limits.toml"
TIGHT = REPO / "cells" / "paper-2009-tight.toml"


def random_cell(rng, *, tilt=0.1, mu=0.3, hold="300 N"):
    d = paper_dict()
    for p in d["positioner"]:
        n = np.array([0.0, 0.0, 1.0]) + rng.normal(scale=tilt, size=3)
        p["contact"] = {"normal": n.tolist(), "static_friction": mu, "vacuum_hold": hold, "safety_factor": 2.0}
        p["max_force"] = ["400 N", "400 N", "3000 N"]
        p["max_torque"] = ["0.3 N*m", "0.3 N*m", "0.05 N*m"]
    return parse_cell(d)


def random_samples(rng, cell, T):
    """R (T,3,3), joint v, a (T,N,3) and wrenches P (T,6) of a 500 kg wing."""
    R = rotvec_to_matrix(rng.normal(scale=0.05, size=(T, 3)))
    v = rng.normal(size=(T, cell.n, 3)) * 0.01
    a = rng.normal(size=(T, cell.n, 3)) * 0.01
    acc = rng.normal(size=(T, 3)) * 0.15 - np.array([0.0, 0.0, -cell.gravity])
    P = np.concatenate([cell.mass * np.einsum("tji,tj->ti", R, acc), rng.normal(size=(T, 3)) * 30], axis=1)
    return R, v, a, P


def test_torque_map_matches_actuators():
    rng = np.random.default_rng(0)
    d = square_cell_dict()  # N = 4, yawed and offset bases
    for p in d["positioner"]:
        p["friction"] = [0.03, 0.05, 0.1]  # rod friction too
    c = parse_cell(d)
    T = 50
    R, v, a, _ = random_samples(rng, c, T)
    f = rng.normal(size=(T, c.n, 3)) * 300
    h = kinematics.to_joint(c, np.einsum("tij,tnj->tni", R, f), vector=True)
    side = h[..., :2] / np.linalg.norm(h[..., :2], axis=-1, keepdims=True)  # the exact side-load direction
    M, e, G, dd = torque_map(c, R, v, a, side=side)
    Fa = actuators.axis_forces(c, h, v, a)
    np.testing.assert_allclose(np.einsum("tnij,tnj->tni", M, f) + e, Fa, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(np.einsum("tnij,tnj->tni", G, f) + dd, actuators.motor_torques(c, Fa, a), rtol=1e-12, atol=1e-12)
    M0, e0, _, _ = torque_map(c, R, v, a, friction=False)
    np.testing.assert_allclose(np.einsum("tnij,tnj->tni", M0, f) + e0, actuators.axis_forces(c, h, v, a, friction=False), atol=1e-9)


@pytest.fixture(scope="module")
def tight_run():
    return simulate_optimal(load_cell(TIGHT), on_infeasible="nan")


def test_equality_kkt_and_limits_on_the_tight_cell(tight_run):
    run, sol = tight_run, tight_run.optimal
    assert sol.ok and sol.counts() == {"SOLVED": len(run.t)}
    W = dynamics.wrench_matrix(run.cell)
    WF = run.contact_force_wing.reshape(len(run.t), -1) @ W.T
    rel = np.linalg.norm(WF - run.wrench, axis=1) / np.linalg.norm(run.wrench, axis=1)
    assert rel.max() < 1e-9
    res = check_run(run)  # exact cone, torques from actuators.py
    assert {v["quantity"] for v in res.violations} == {"accel", "motor_speed"}  # the kinematic ones only
    assert [(d["positioner"], d["quantity"]) for d in res.redundancy_saved] == [("P3", "no_slip")]
    assert any("redundancy saved" in n for n in res.notes)
    mn = check_run(simulate_numpy(run.cell))
    assert ("P3", "contact", "no_slip") in {(v["positioner"], v["axis"], v["quantity"]) for v in mn.violations}


def active_cell():
    """The tight cell with P3's pad at mu = 0.01 (11 N sideways): the QP must unload it."""
    d = tomllib.loads(TIGHT.read_text())
    d["positioner"][2]["contact"]["static_friction"] = 0.01
    return parse_cell(d)


def test_kkt_with_active_cup_limits():
    c = active_cell()
    run = simulate_optimal(c, 20.0)
    sol = run.optimal
    assert sol.ok
    active = (sol.lam > 1e-12).sum(axis=1)
    assert (active > 0).sum() > 200  # P3 at its friction limit for most of the move
    k = kkt_residuals(sol)
    assert k["stationarity"].max() < 1e-9 and k["primal"].max() < 1e-7
    assert k["dual"].max() == 0 and k["complementarity"].max() < 1e-9
    W = dynamics.wrench_matrix(c)
    rel = np.linalg.norm(run.contact_force_wing.reshape(len(run.t), -1) @ W.T - run.wrench, axis=1) / np.linalg.norm(run.wrench, axis=1)
    assert rel.max() < 1e-9
    res = check_run(run, refine=False)  # the exact cone holds where the pyramid is active
    assert "no_slip" not in {v["quantity"] for v in res.violations}
    assert res.margins["P3"]["contact"]["no_slip"]["margin_pct"] == pytest.approx(0.0, abs=1e-5)


def test_agrees_with_clarabel_on_random_instances():
    rng = np.random.default_rng(1)
    c = random_cell(rng)
    R, v, a, P = random_samples(rng, c, 300)
    s1 = distribute_optimal(c, R, v, a, P)
    s2 = distribute_optimal(c, R, v, a, P, solver="clarabel")
    assert (s1.status == s2.status).all()
    ok = s1.status == QPStatus.SOLVED
    assert 50 < ok.sum() < 300  # both kinds present
    assert ((s1.lam[ok] > 1e-12).sum(axis=1) > 0).sum() > 40  # with active limits
    assert np.abs(s1.F[ok] - s2.F[ok]).max() < 1e-6  # N
    assert np.isnan(s1.F[~ok]).all()


def test_no_admissible_step_lowers_the_actuator_objective():
    rng = np.random.default_rng(2)
    c = random_cell(rng)
    R, v, a, P = random_samples(rng, c, 60)
    sol = distribute_optimal(c, R, v, a, P, cone="exact", solver="clarabel")  # the exact cone, checked below as such
    B = distribution.null_space(dynamics.wrench_matrix(c))

    def objective(F, t):
        h = kinematics.to_joint(c, np.einsum("ij,nj->ni", R[t], F), vector=True)[None]
        tau = actuators.motor_torques(c, actuators.axis_forces(c, h, v[t:t + 1], a[t:t + 1]), a[t:t + 1])
        return float((c.torque_weight * tau**2).sum()), h[0], tau[0]

    def admissible(F, t):
        _, h, tau = objective(F, t)
        Fa = actuators.axis_forces(c, h[None], v[t:t + 1], a[t:t + 1])[0]
        ct = c.contact
        fn = (F * ct.normal).sum(1)
        ft = np.linalg.norm(F - fn[:, None] * ct.normal, axis=1)
        cap = ct.static_friction / ct.safety_factor * (fn + ct.vacuum_hold)
        return (np.all(fn >= -ct.vacuum_hold / ct.safety_factor) and np.all(ft <= cap) and np.all(np.abs(Fa) <= c.limits.max_force)
                and np.all(np.abs(tau) <= c.limits.max_torque))

    tried = 0
    for t in np.flatnonzero(sol.status == QPStatus.SOLVED):
        J0 = objective(sol.F[t], t)[0]
        for _ in range(40):
            step = (B @ rng.normal(size=B.shape[1])).reshape(-1, 3) * 10 ** rng.uniform(-4, 0.5)
            F = sol.F[t] + step
            if admissible(F, t):
                tried += 1
                assert objective(F, t)[0] >= J0 * (1 - 1e-12)
    assert tried > 100


def _free_cell(**kw):
    d = paper_dict()
    for p in d["positioner"]:
        p["friction"] = [0.0, 0.0, 0.0]
        p.update(kw)
    return parse_cell(d)


def test_reduces_to_min_norm_without_carriages():
    c = _free_cell()
    k = actuators.screw_ratio(c)
    c0 = c.replace(masses=np.zeros((3, 3)), rotor_inertia=np.zeros((3, 3)), torque_weight=1 / k**2)
    run = simulate_optimal(c0)
    ref = simulate_numpy(c0)
    scale = np.abs(ref.contact_force_wing).max()
    np.testing.assert_allclose(run.contact_force_wing, ref.contact_force_wing, atol=1e-9 * scale, rtol=0)
    assert run.internal_force.max() < 1e-9 * scale


def test_exact_reduction_with_carriages():
    # w = 1/k^2, no rail friction: sum w tau^2 = sum_i |A_i f_i + c_i|^2 = sum_i |f_i - g_i|^2,
    # c = [m123 a_x, m23 a_y, m3 (a_z + g0)] + J a / k^2, g_i = -A_i^T c_i
    c = _free_cell()
    k = actuators.screw_ratio(c)
    masses = np.array([[110.0, 250.0, 35.0], [60.0, 120.0, 90.0], [200.0, 300.0, 10.0]])  # unequal rods: unequal static loads
    c = c.replace(torque_weight=1 / k**2, masses=masses)
    run = simulate_optimal(c)
    m = c.masses
    a = run.acceleration
    cvec = np.stack([m.sum(1) * a[..., 0], m[:, 1:].sum(1) * a[..., 1], m[:, 2] * (a[..., 2] + c.gravity)], axis=-1) + c.rotor_inertia / k**2 * a
    gF = -kinematics.from_joint(c, cvec, vector=True)  # -Rz c, in {F}
    g = np.einsum("tji,tnj->tni", run.motion.R, gF).reshape(len(run.t), -1)  # to {M}
    W = dynamics.wrench_matrix(c)
    Wp = distribution.pseudoinverse(W)
    expect = run.wrench @ Wp.T + g - (g @ W.T) @ Wp.T
    np.testing.assert_allclose(run.contact_force_wing.reshape(len(run.t), -1), expect, atol=1e-9 * np.abs(expect).max())
    assert run.internal_force.min() > 10.0  # the carriages' loads do shift the optimum away from min-norm


def test_impossible_wrench_is_named_infeasible():
    rng = np.random.default_rng(3)
    c = random_cell(rng, tilt=0.0, mu=0.1, hold="0 N")
    R = np.eye(3)
    v = np.zeros((c.n, 3))
    a = np.zeros((c.n, 3))
    P = np.array([400.0, 0.0, c.mass * c.gravity, 0.0, 0.0, 0.0])  # 400 N sideways on pads holding 0.05 x 4905 N
    sol = distribute_optimal(c, R, v, a, P)
    assert sol.status_names() == ["INFEASIBLE"] and np.isnan(sol.F).all()
    conf = sol.conflicts[0]
    assert {(d["positioner"], d["quantity"]) for d in conf} == {("P1", "no_slip"), ("P2", "no_slip"), ("P3", "no_slip")}
    # the least-violating forces are short by 400 N less the side capacity of the 16-face pyramids,
    # cos(pi/16) 0.1/2 x 4905 N, spread over the three cups
    short = 400.0 - math.cos(math.pi / 16) * 0.05 * c.mass * c.gravity
    assert sum(d["excess"] for d in conf) == pytest.approx(short, rel=0.01)
    np.testing.assert_allclose(sol.relaxed[0].reshape(-1) @ dynamics.wrench_matrix(c).T, P, atol=1e-9 * np.abs(P).max())
    # a feasible one next to it
    ok = distribute_optimal(c, R, v, a, P * np.array([0.1, 1, 1, 1, 1, 1]))
    assert ok.status_names() == ["SOLVED"]


def test_simulate_optimal_raises_naming_time_and_limits():
    d = paper_dict()
    for p in d["positioner"]:
        p["contact"] = {"normal": [0, 0, 1], "static_friction": 0.02, "safety_factor": 2.0}
    c = parse_cell(d)
    with pytest.raises(InfeasibleMove, match=r"first at t = 0 s \(INFEASIBLE: P\d no_slip short by"):
        simulate_optimal(c)
    run = simulate_optimal(c, on_infeasible="nan")
    bad = run.optimal.status != QPStatus.SOLVED
    assert bad.any() and np.isnan(run.torque[bad]).all() and np.isfinite(run.torque[~bad]).all()
    res = check_run(run)
    assert not res.feasible and res.infeasible_samples == bad.sum()
    assert {v["quantity"] for v in res.violations} == {"no_slip"}


def test_rod_friction_limits_hold_exactly():
    # mu_z |h_xy| is not affine: the z limits bound it by a 16-gon, so the exact forces hold
    d = paper_dict()
    for p in d["positioner"]:
        p["friction"] = [0.02, 0.02, 0.2]
        p["max_force"] = ["3000 N", "3000 N", "2636 N"]  # the min-norm P3 z force peaks at 2637.8 N
    c = parse_cell(d)
    assert np.abs(simulate_numpy(c).force[..., 2]).max() > 2637
    run = simulate_optimal(c)
    sol = run.optimal
    assert sol.ok and sol.passes > 1 and (sol.lam > 1e-12).any(axis=1).sum() > 50
    # the run's axial forces come from actuators.py with the exact |h_xy|: the limit holds on them
    assert np.abs(run.force[..., 2]).max() <= 2636 * (1 + 1e-12)
    assert check_run(run, refine=False).feasible


def test_pyramid_tends_to_the_exact_cone():
    c = active_cell()
    motion = trajectory.plan_move(c.move, 2.0)  # 41 samples
    jm = kinematics.inverse_kinematics(c, motion)
    P = dynamics.required_wrench(c, motion)
    args = (c, motion.R, jm.velocity, jm.acceleration, P)
    J = {}
    for faces in (8, 16, 64):
        s = distribute_optimal(*args, faces=faces)
        J[faces] = s.qp.objective(s.z)
    s = distribute_optimal(*args, cone="exact", solver="clarabel")
    Jx = s.qp.objective(s.z)
    assert s.ok
    # inscribed pyramids are inside the cone: their optimum costs more, less so with more faces
    # (pyramids of different face counts are not nested, so only the gap to the cone shrinks)
    for f in (8, 16, 64):
        assert np.all(J[f] >= Jx * (1 - 1e-7))
    gap = {f: np.max((J[f] - Jx) / Jx) for f in J}
    assert gap[8] > 1e-5 and gap[16] < 0.7 * gap[8] and gap[64] < 0.2 * gap[16]
    with pytest.raises(ValueError, match="at least 8 faces"):
        distribute_optimal(*args, faces=4)
    with pytest.raises(ValueError, match="exact friction cone needs solver='clarabel'"):
        distribute_optimal(*args, cone="exact")


def test_qp_rows_are_the_physical_quantities():
    # each row, scaled back (x rownorm, + its bound), is the quantity of actuators.py / the cup
    c = load_cell(LIMITS)
    motion = trajectory.plan_move(c.move, 1.0)
    jm = kinematics.inverse_kinematics(c, motion)
    qp = build_qp(c, motion.R, jm.velocity, jm.acceleration, dynamics.required_wrench(c, motion))
    assert qp.A.shape[1] == 3 * (1 + 16 + 2 * 3 + 2 * 3)
    z = np.random.default_rng(4).normal(size=(len(motion.t), qp.A.shape[2])) * 200
    F = qp.forces(z)
    h = kinematics.to_joint(c, np.einsum("tij,tnj->tni", motion.R, F), vector=True)
    Fa = actuators.axis_forces(c, h, jm.velocity, jm.acceleration)
    tau = actuators.motor_torques(c, Fa, jm.acceleration)
    rows = qp.program.rows
    lhs = (np.einsum("tra,ta->tr", qp.A, z) - qp.b) * qp.rownorm  # quantity - bound, in its unit
    fn = np.einsum("tnj,nj->tn", F, c.contact.normal)
    for r in range(len(rows.positioner)):
        i, ax, q, L = rows.positioner[r], rows.axis[r], rows.quantity[r], rows.limit[r]
        if q in ("force", "torque"):
            x = (Fa if q == "force" else tau)[:, i, "xyz".index(ax)]
            tol = dict(rtol=1e-9, atol=1e-9 * max(1.0, L))
            assert np.allclose(lhs[:, r] + L, x, **tol) or np.allclose(lhs[:, r] + L, -x, **tol)  # the + and - rows
        elif q == "min_press":
            np.testing.assert_allclose(lhs[:, r] - L, -fn[:, i], rtol=1e-12, atol=1e-9)
    # F = F0 + B z keeps the wrench
    W = dynamics.wrench_matrix(c)
    np.testing.assert_allclose(F.reshape(len(motion.t), -1) @ W.T, dynamics.required_wrench(c, motion), atol=1e-9)


def test_four_positioners_yawed_bases():
    # N = 4: six internal-force directions; yawed, offset bases; cups tilted
    d = square_cell_dict(duration=4.0, rate=5.0)
    for p, n in zip(d["positioner"], ([0, 0, 1], [0.1, 0, 1], [0, -0.1, 1], [0.05, 0.05, 1])):
        p["contact"] = {"normal": n, "static_friction": 0.1, "vacuum_hold": "200 N"}
        p["max_force"] = ["800 N", "800 N", "4000 N"]
    c = parse_cell(d)
    run = simulate_optimal(c)
    sol = run.optimal
    assert sol.ok and sol.z.shape[1] == 6
    W = dynamics.wrench_matrix(c)
    np.testing.assert_allclose(run.contact_force_wing.reshape(len(run.t), -1) @ W.T, run.wrench, atol=1e-9 * np.abs(run.wrench).max())
    jm = kinematics.inverse_kinematics(c, run.motion)
    ref = distribute_optimal(c, run.motion.R, jm.velocity, jm.acceleration, run.wrench, solver="clarabel")
    # the objective is flat along internal forces that load the z axes (k_z is 1/50 of k_x): the
    # interior-point answer wanders there by ~1 mN at equal cost, so compare the cost, and loosely F
    J, Jref = sol.qp.objective(sol.z), sol.qp.objective(ref.z)
    np.testing.assert_allclose(J, Jref, rtol=1e-9)
    assert np.all(J <= Jref * (1 + 1e-12)) and np.abs(ref.F - sol.F).max() < 1e-2
    assert check_run(run).feasible
