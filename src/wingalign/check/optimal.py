"""Optimal force distribution: per sample, the internal forces that minimise motor torques.

W F = P fixes 6 of the 3N contact-force components; the other 3N - 6 (internal forces,
the null space of W) are free. Per sample this module solves the quadratic program

    minimise    sum_ik w_ik tau_ik(F)^2            (w = cell.torque_weight)
    subject to  W F = P
                cup holding:  n_i . f_i >= -vacuum_hold_i / sf_i  (and >= min_press_i)
                no slip:      |f_t,i| <= mu_i (n_i . f_i + vacuum_hold_i) / sf_i
                axial force:  |F_axis,ik| <= max_force_ik
                motor torque: |tau_ik| <= max_torque_ik

Derivation (SPEC.md, Eq. 22/26). With A_i = Rz(gamma_i)^T R the map from {M} to the axes of
positioner i, h_i = A_i f_i. With the friction signs s = sign(j') of the *planned* joint
speeds (fixed per sample), Eq. 22 is affine in h:

    F_axis,i = E_i h_i + e_i,   E_i = [[1, 0, mu_x s_x], [0, 1, mu_y s_y], [mu_z s_z u_x, mu_z s_z u_y, 1]]
    e_i = [m123 a_x + mu_x s_x (m123 g0 + m3 a_z),  m23 a_y + mu_y s_y (m23 g0 + m3 a_z),  m3 (a_z + g0)]

(u: the unit direction of the side load h_xy, see below), and Eq. 26 adds
tau_i = K_i F_axis,i + (J_i / k_i) a_i with K_i = diag(k_i), k = l eta / 2 pi. So

    tau_i = G_i f_i + d_i,   G_i = K_i E_i A_i,   d_i = K_i e_i + (J_i / k_i) a_i.

G_i is invertible (E_i unit-triangular when mu_z = 0, A_i orthonormal, k > 0), so the
objective is strictly convex. The rod friction mu_z |h_xy| is not affine. In the
objective it is linearised as mu_z s_z u . h_xy (exact when h_xy is along u; |h| is
1-homogeneous) and u is updated from the solution (a few passes; none when
mu_z s_z = 0, as in the paper). In the limits of a z axis it is bounded instead, so that
they hold exactly: |h_xy| <= max_k (u_k . h_xy) / cos(pi/K) over K = 16 directions, so
the K rows lin + mu_z s_z (u_k . h_xy) / cos(pi/K) <= L imply lin + mu_z s_z |h_xy| <= L;
on the side where the term lowers the load it is dropped (conservative). The equality is eliminated once: F = W+ P + B z with B an orthonormal basis
of null(W) (constant while the wing is held), leaving 3N - 6 variables z per sample
(3 for N = 3). The friction cone is an inscribed pyramid of ``faces`` planes (its
incircle radius is cos(pi/faces) times the cone's: any pyramid force holds in the
exact cone), or, with ``cone="exact"`` and the clarabel solver, the second-order cone.

Solver: DAQP (dual active set, dense; exact on the active set) by default, clarabel
(interior point, conic) for the exact cone and as the independent check; see
``benchmarks/bench_optimal.py`` for the comparison. Each constraint row is scaled to a
unit-norm gradient in F (so its value is in newtons) and the objective to a unit mean
Hessian diagonal; the solution is re-checked against every row afterwards. A sample with
no admissible forces gets a named status (:class:`QPStatus`), NaN forces, and the list
of limits that conflict (from the least-squares relaxation: the limits the closest
forces must still break, and by how much).
"""
from __future__ import annotations

import dataclasses

import numpy as np

from wingalign.check.qp_program import ROD_FACES, ForceProgram, QPBatch, RowInfo, build_qp, force_program, torque_map
from wingalign.check.qp_solve import ROW_TOL, SOLVERS, OptimalForces, QPStatus, kkt_residuals, solve_qp
from wingalign.core import dynamics, kinematics, trajectory
from wingalign.core.actuators import friction_sign
from wingalign.core.simulate import register_distribution, run_from_forces
from wingalign.model.errors import InputError

__all__ = [
    "QPStatus",
    "InfeasibleMove",
    "ForceProgram",
    "RowInfo",
    "QPBatch",
    "OptimalForces",
    "force_program",
    "torque_map",
    "build_qp",
    "solve_qp",
    "distribute_optimal",
    "kkt_residuals",
    "describe_infeasible",
    "run_optimal",
    "simulate_optimal",
    "SOLVERS",
    "ROW_TOL",
    "ROD_FACES",
]


class InfeasibleMove(InputError):
    """The optimal distribution finds no admissible contact forces at some samples."""


def _side_direction(cell, R, F):
    """Unit direction (T, N, 2) of the side load h_xy of contact forces F (T, N, 3) in {M}."""
    h = kinematics.to_joint(cell, np.einsum("tij,tnj->tni", R, F), vector=True)[..., :2]
    n = np.linalg.norm(h, axis=-1, keepdims=True)
    return np.where(n > 1e-12, h / np.where(n > 0, n, 1.0), 0.0)


def distribute_optimal(cell, R, velocity, acceleration, P, *, friction: bool = True, faces: int = 16, cone: str = "pyramid",
                       solver: str = "daqp", max_passes: int = 4, program: ForceProgram | None = None) -> OptimalForces:
    """Torque-optimal contact forces for T samples (or one: unbatched inputs).

    R: (T, 3, 3) {M} -> {F}. velocity, acceleration: (T, N, 3) planned joint speeds (m/s)
    and accelerations (m/s^2). P: (T, 6) required wrench in {M} (N, N m).
    program: the cell's :class:`ForceProgram` for these faces, cone and friction, if it is
    already built (the check's refinement between samples reuses its run's); None: built here.
    Returns :class:`OptimalForces` (F in {M}, N). With rod friction (mu_z s_z != 0) the
    side-load direction is re-linearised until it moves less than 1e-12 (``max_passes``).
    """
    R = np.asarray(R, float)
    if R.ndim == 2:
        sol = distribute_optimal(cell, R[None], np.asarray(velocity)[None], np.asarray(acceleration)[None], np.asarray(P)[None],
                                 friction=friction, faces=faces, cone=cone, solver=solver, max_passes=max_passes, program=program)
        return sol
    prog = force_program(cell, faces=faces, cone=cone, friction=friction) if program is None else program
    rod = friction and bool(np.any(cell.friction[:, 2] > 0)) and bool(np.any(friction_sign(velocity[..., 2]) != 0))
    side = None
    if rod:
        side = _side_direction(cell, R, (np.asarray(P, float) @ prog.F0map.T).reshape(len(P), cell.n, 3))
    passes = 0
    while True:
        passes += 1
        qp = build_qp(cell, R, velocity, acceleration, P, friction=friction, side=side, program=prog)
        sol = solve_qp(qp, solver=solver, names=cell.names)
        if not rod or passes >= max_passes:
            break
        new = _side_direction(cell, R, np.where(np.isnan(sol.F), qp.F0, sol.F))
        if np.abs(new - side).max() < 1e-9:  # the axial force errs by ~ mu_z |h_xy| delta^2
            break
        side = new
    return dataclasses.replace(sol, passes=passes)


def describe_infeasible(cell, t, sol: OptimalForces, limit: int = 3) -> str:
    """A sentence on the infeasible samples of ``sol`` (times t (T,) s)."""
    bad = np.flatnonzero(sol.status != QPStatus.SOLVED)
    if not len(bad):
        return "every sample solved"
    k = int(bad[0])
    parts = [f"{c['positioner']} {c['quantity']}" + (f" ({c['axis']})" if c["axis"] != "contact" else "") + f" short by {c['excess']:.4g} {c['unit']}"
             for c in sol.conflicts.get(k, [])[:limit]]
    why = "; ".join(parts) if parts else QPStatus(int(sol.status[k])).name
    return (f"no contact forces meet the limits at {len(bad)} of {len(t)} samples, first at t = {t[k]:.6g} s "
            f"({QPStatus(int(sol.status[k])).name}: {why})")


def run_optimal(cell, motion, *, friction: bool = True, faces: int = 16, cone: str = "pyramid", solver: str = "daqp",
                on_infeasible: str = "raise", program: ForceProgram | None = None):
    """The inverse pipeline with the optimal distribution over a planned ``motion``.

    on_infeasible: "raise" (:class:`InfeasibleMove`, naming the first infeasible time and
    the conflicting limits) or "nan" (NaN forces and torques at those samples).
    program: the cell's prebuilt :class:`ForceProgram` (see :func:`distribute_optimal`).
    Returns a :class:`~wingalign.core.run.Run` with ``optimal`` the solution.
    """
    if on_infeasible not in ("raise", "nan"):
        raise ValueError(f"run_optimal: on_infeasible must be 'raise' or 'nan', got {on_infeasible!r}")
    jm = kinematics.inverse_kinematics(cell, motion)
    P = dynamics.required_wrench(cell, motion)
    sol = distribute_optimal(cell, motion.R, jm.velocity, jm.acceleration, P, friction=friction, faces=faces, cone=cone, solver=solver,
                             program=program)
    if on_infeasible == "raise" and not sol.ok:
        raise InfeasibleMove(f"{cell.source or cell.name}: optimal distribution: {describe_infeasible(cell, motion.t, sol)}; "
                             "`wingalign check --distribution optimal` reports every limit")
    return run_from_forces(cell, motion, jm, P, sol.F, distribution_name="optimal", W=sol.qp.program.W, friction=friction, optimal=sol)


def simulate_optimal(cell, rate: float | None = None, *, friction: bool = True, faces: int = 16, cone: str = "pyramid",
                     solver: str = "daqp", on_infeasible: str = "raise"):
    """Plan the cell's move and distribute the forces optimally at every sample.

    rate: Hz (default the cell's move.rate). See :func:`run_optimal` for the rest.
    """
    motion = trajectory.plan_move(cell.move, rate)
    return run_optimal(cell, motion, friction=friction, faces=faces, cone=cone, solver=solver, on_infeasible=on_infeasible)


register_distribution("optimal", simulate_optimal)  # simulate(cell, distribution="optimal") calls it
