"""The vectorised limit rows of ``build_qp`` against the per-axis loop they replaced (issue 15).

The loop below is the former ``build_qp`` limit-row code, one axis and one sign at a time,
kept here as the oracle: on random cells (random subsets of axis-force and motor-torque
limits, rod friction on some z axes or none, random friction signs that switch the rod
term on and off, side-load directions) the vectorised build must give the same A, b and
row norms to roundoff, row for row in the order of ``force_program``'s labels.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from cells import paper_dict

from wingalign.check.qp_program import INF, ROD_FACES, build_qp, force_program, torque_map
from wingalign.core import actuators
from wingalign.core.actuators import friction_sign
from wingalign.core.rotations import rotvec_to_matrix, rz
from wingalign.model.cell import parse_cell


def loop_limit_rows(cell, prog, R, velocity, acceleration, F0, friction):
    """(A, b, rn) of the limit rows, built one axis and sign at a time (the former code)."""
    T = F0.shape[0]
    Bi = prog.Bi
    nz = Bi.shape[2]
    rows = []
    Mc, ec, Gc, dc = torque_map(cell, R, velocity, acceleration, friction=friction, side=None)
    if prog.rod.any():
        Ai = np.einsum("nji,tjk->tnik", rz(cell.base_yaw), np.asarray(R, float))
        rho = cell.friction[:, 2] * friction_sign(np.asarray(velocity, float)[..., 2])
        th = 2 * np.pi * np.arange(ROD_FACES) / ROD_FACES
        U = np.stack([np.cos(th), np.sin(th)], axis=1) / np.cos(np.pi / ROD_FACES)
    for ik, lim, Mx, ex, q in ((prog.force_ik, prog.force_lim, Mc, ec, "force"), (prog.torque_ik, prog.torque_lim, Gc, dc, "torque")):
        for sgn in (1.0, -1.0):
            for (i, k), L in zip(ik, lim):
                g = Mx[:, i, k, :]
                val0 = np.einsum("tj,tj->t", g, F0[:, i]) + ex[:, i, k]
                if k == 2 and prog.rod[i]:
                    c = np.maximum(sgn * rho[:, i], 0.0) * (1.0 if q == "force" else actuators.screw_ratio(cell)[i, 2])
                    rg = np.einsum("kc,tcj->tkj", U, Ai[:, i, :2, :]) * c[:, None, None]
                    grad = sgn * g[:, None, :] + rg
                    val = sgn * val0[:, None] + np.einsum("tkj,tj->tk", rg, F0[:, i])
                    bound = L - val
                    bound[:, 1:] = np.where(c[:, None] > 0, bound[:, 1:], INF)
                else:
                    grad, bound = (sgn * g)[:, None, :], (L - sgn * val0)[:, None]
                nrm = np.linalg.norm(grad, axis=-1)
                A = (grad[:, :, None, :] @ Bi[i])[:, :, 0, :] / nrm[..., None]
                rows.append((A, np.where(bound >= INF, INF, bound / nrm), nrm))
    if not rows:
        return np.zeros((T, 0, nz)), np.zeros((T, 0)), np.zeros((T, 0))
    return tuple(np.concatenate([r[j] for r in rows], axis=1) for j in range(3))


def random_case(rng):
    d = paper_dict()
    N = len(d["positioner"])
    for p in d["positioner"]:
        n = np.array([0.0, 0.0, 1.0]) + rng.normal(scale=0.1, size=3)
        p["contact"] = {"normal": n.tolist(), "static_friction": 0.3, "vacuum_hold": "300 N", "safety_factor": 2.0}
        p["max_force"] = [f"{v:.6g} N" for v in rng.uniform(300, 4000, 3)]
        p["max_torque"] = [f"{v:.6g} N*m" for v in rng.uniform(0.03, 0.5, 3)]
        p["friction"] = [float(rng.uniform(0, 0.05)), float(rng.uniform(0, 0.05)), float(rng.uniform(0.05, 0.3)) if rng.random() < 0.5 else 0.0]
    cell = parse_cell(d)
    # a random subset of the axes keeps each limit (the cell file sets all three or none)
    lim = cell.limits
    cell = dataclasses.replace(cell, limits=dataclasses.replace(
        lim, max_force=np.where(rng.random((N, 3)) < 0.6, lim.max_force, np.inf),
        max_torque=np.where(rng.random((N, 3)) < 0.5, lim.max_torque, np.inf)))
    T = int(rng.integers(1, 40))
    R = rotvec_to_matrix(rng.normal(scale=0.05, size=(T, 3)))
    v = rng.normal(size=(T, N, 3)) * 0.01
    v[rng.random((T, N, 3)) < 0.2] = 0.0  # standstill: no friction sign, no rod term
    a = rng.normal(size=(T, N, 3)) * 0.01
    acc = rng.normal(size=(T, 3)) * 0.15 + np.array([0.0, 0.0, cell.gravity])
    P = np.concatenate([cell.mass * np.einsum("tji,tj->ti", R, acc), rng.normal(size=(T, 3)) * 30], axis=1)
    side = rng.normal(size=(T, N, 2))
    side /= np.linalg.norm(side, axis=-1, keepdims=True)
    return cell, R, v, a, P, side


@pytest.mark.parametrize("seed", range(40))
def test_vectorised_limit_rows_equal_the_loop(seed):
    rng = np.random.default_rng(seed)
    cell, R, v, a, P, side = random_case(rng)
    friction = bool(seed % 5)  # every fifth case without the Coulomb terms
    prog = force_program(cell, friction=friction)
    qp = build_qp(cell, R, v, a, P, friction=friction, side=side if friction else None, program=prog)
    mc = len(prog.contact_pos)
    A, b, rn = loop_limit_rows(cell, prog, R, v, a, qp.F0, friction)
    assert qp.A.shape[1] == mc + A.shape[1] == len(prog.rows.positioner)
    scale = max(1.0, np.abs(A).max())
    np.testing.assert_allclose(qp.A[:, mc:], A, rtol=0, atol=1e-13 * scale)
    big = b >= INF
    assert (qp.b[:, mc:] >= INF)[big].all() and not (qp.b[:, mc:] >= INF)[~big].any()
    np.testing.assert_allclose(qp.b[:, mc:][~big], b[~big], rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(qp.rownorm[:, mc:], rn, rtol=1e-14)
    if friction and prog.rod.any():
        assert prog.rod.sum() and (qp.A.shape[1] - mc) > 2 * len(prog.force_ik)  # the rod rows were exercised


def test_some_cases_have_rod_rows_and_no_limits():
    """The random cases cover rod polygons, cells without any axis limit and single samples."""
    kinds = set()
    for seed in range(40):
        cell, R, *_ = random_case(np.random.default_rng(seed))
        prog = force_program(cell)
        kinds.add("rod" if (prog.rod[prog.force_ik[:, 0]] & (prog.force_ik[:, 1] == 2)).any() else "plain")
        kinds.add("T=1" if len(R) == 1 else "T>1")
    assert {"rod", "plain", "T>1"} <= kinds
