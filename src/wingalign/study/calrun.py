"""Calibrating a virtual cell inside a study run (the study file's ``calibration.calibrate
= true``): the tracker measures the true cell at a planned set of configurations, the
calibration identifies the geometry, and the session plans with the calibrated cell.

The measurements come from the virtual cell's physics, not from the calibration's own
model: a ball row is the true ball centre b_i + Rz(gamma_i) j measured by the
:class:`~wingalign.virtual.VirtualTracker`; a wing row is a reference point of the wing
resting at the contact springs' static equilibrium on the true cell (gravity included,
``wingalign.servo.inputs.initial_wing_pose``) at the nominal inverse kinematics of the
planned posture, measured by the same tracker.
"""
from __future__ import annotations

import numpy as np

from wingalign.core.kinematics import from_joint
from wingalign.study import calibration as cal
from wingalign.study.calplan import plan

__all__ = ["design", "measure_true_cell", "calibrated_cell"]


def design(cell, points, sigma: float, configs: int = 12, span: float = 0.2, seed: int = 0):
    """The calibration plan of a study (computed once): ball and wing configurations."""
    return plan(cell, configs=configs, wing_points=points, sigma=sigma, span=span, seed=seed)


def _wing_posture(true, joint):
    from wingalign.servo.inputs import initial_wing_pose
    from wingalign.virtual.cell import static_contact_forces

    # the forces that hold the wing still at (about) this posture, then the springs' equilibrium
    R0, Xc0 = initial_wing_pose(true, joint, np.zeros_like(joint), 0.0)
    from wingalign.core.rotations import matrix_to_euler313

    U = np.concatenate([Xc0 - R0 @ true.com, matrix_to_euler313(R0)])
    R, Xc = initial_wing_pose(true, joint, static_contact_forces(true, U), true.servo.contact_stiffness)
    return R, Xc - R @ true.com


def measure_true_cell(true, nominal, pl, points, names, tracker) -> cal.Measurements:
    """Measurements of the true cell at the plan's configurations (see the module text).

    true: the true Cell. nominal: the cell file's (names). pl: a CalibrationPlan. points:
    (E, 3) m in {M}, names: E names. tracker: a VirtualTracker (its noise stream).
    """
    ball_c, ball_p, ball_x, ball_s, ers_c, ers_n, ers_p, ers_x, ers_s = ([] for _ in range(9))
    N = nominal.n
    for k, (j, kind) in enumerate(zip(pl.joint, pl.kind)):
        if kind == "ball":
            q = from_joint(true, j)  # (N, 3) true ball centres in {F}
            ps = tracker.measure([f"B{i}" for i in range(N)], q, np.zeros(6))
            for nm, x, s in zip(ps.names, ps.xyz, ps.sigma):
                i = int(nm[1:])
                ball_c.append(k), ball_p.append(i), ball_x.append(x), ball_s.append(s)
        else:
            R, X = _wing_posture(true, j)
            F = points @ R.T + X
            ps = tracker.measure(list(names), F, np.zeros(6))
            idx = {n: e for e, n in enumerate(names)}
            for nm, x, s in zip(ps.names, ps.xyz, ps.sigma):
                ers_c.append(k), ers_n.append(nm), ers_p.append(points[idx[nm]]), ers_x.append(x), ers_s.append(s)

    def a(v):
        return np.array(v, dtype=float).reshape(-1, 3)

    return cal.Measurements(
        names=tuple(nominal.names), configs=tuple(f"C{k + 1}" for k in range(len(pl.kind))), joint=np.asarray(pl.joint, float),
        ball_config=np.array(ball_c, dtype=int), ball_pos=np.array(ball_p, dtype=int), ball_xyz=a(ball_x), ball_sigma=a(ball_s),
        ers_config=np.array(ers_c, dtype=int), ers_names=tuple(ers_n), ers_nominal=a(ers_p), ers_xyz=a(ers_x), ers_sigma=a(ers_s),
        source="<virtual cell>")


def calibrated_cell(nominal, true, pl, points, names, tracker):
    """The nominal cell calibrated from measurements of ``true``; returns (Cell, result)."""
    res = cal.calibrate(nominal, measure_true_cell(true, nominal, pl, points, names, tracker))
    return res.cell, res
