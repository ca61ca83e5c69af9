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
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from wingalign.core import actuators, distribution, dynamics, kinematics, trajectory
from wingalign.core.simulate import register_distribution, run_from_forces
from wingalign.model.errors import InputError
from wingalign.core.rotations import rz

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
    "run_optimal",
    "simulate_optimal",
    "SOLVERS",
]

SOLVERS = ("daqp", "clarabel")
#: a solved row may exceed its bound by this much (N, rows scaled to unit gradient)
ROW_TOL = 1e-7
#: polygon of the rod side load |h_xy| in the z-axis limits (with rod friction)
ROD_FACES = 16
_INF = 1e30


class QPStatus(IntEnum):
    """Outcome of one sample's program (values follow DAQP's exit flags)."""

    SOLVED = 1
    INFEASIBLE = -1  # no contact forces meet every limit: the wrench is impossible here
    CYCLING = -2
    UNBOUNDED = -3
    ITERATION_LIMIT = -4
    NOT_CONVEX = -5
    NUMERICAL = -6  # the solver's answer broke a row on re-check: rejected
    SOLVER_ERROR = -7


_DAQP_STATUS = {1: QPStatus.SOLVED, 2: QPStatus.SOLVED, -1: QPStatus.INFEASIBLE, -2: QPStatus.CYCLING,
                -3: QPStatus.UNBOUNDED, -4: QPStatus.ITERATION_LIMIT, -5: QPStatus.NOT_CONVEX}


class InfeasibleMove(InputError):
    """The optimal distribution finds no admissible contact forces at some samples."""


@dataclass(frozen=True)
class RowInfo:
    """Labels of the m constraint rows (constant for a cell), each (m,).

    positioner: index i. axis: "x", "y", "z" or "contact". quantity: "hold", "min_press",
    "no_slip", "force" or "torque". limit: the bound in the quantity's unit (hold: the
    pull the cup may take, vacuum_hold / sf, N; min_press N; no_slip: the coefficient
    mu / sf; force N; torque N m).
    """

    positioner: np.ndarray
    axis: tuple
    quantity: tuple
    limit: np.ndarray

    def groups(self):
        """Distinct (positioner, axis, quantity) triples, in row order."""
        seen = {}
        for r in range(len(self.positioner)):
            seen.setdefault((int(self.positioner[r]), self.axis[r], self.quantity[r]), r)
        return list(seen)


@dataclass(frozen=True)
class ForceProgram:
    """The time-invariant part of the program of a cell.

    W: (6, 3N). F0map: (3N, 6) W+. B: (3N, nz) orthonormal null-space basis, nz = 3N - 6.
    Bi: (N, 3, nz) its rows per positioner. contact_coef: (mc, 3) gradient of each
    contact row on f_i (unit norm), contact_pos: (mc,), contact_bound: (mc,) N.
    force_ik, torque_ik: (mf, 2), (mt, 2) axes with a limit; force_lim (mf,) N,
    torque_lim (mt,) N m. socs: per cup with friction in exact mode: (i, mu', hold, t1, t2).
    """

    W: np.ndarray
    F0map: np.ndarray
    B: np.ndarray
    Bi: np.ndarray
    contact_coef: np.ndarray
    contact_pos: np.ndarray
    contact_bound: np.ndarray
    contact_label: tuple
    contact_limit: np.ndarray
    force_ik: np.ndarray
    force_lim: np.ndarray
    torque_ik: np.ndarray
    torque_lim: np.ndarray
    socs: tuple
    faces: int
    cone: str
    rows: RowInfo
    rod: np.ndarray
    friction: bool


def _tangents(n):
    """Two unit vectors completing the unit normal n (3,) to a right-handed basis."""
    ref = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    t1 = np.cross(n, ref)
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def force_program(cell, *, faces: int = 16, cone: str = "pyramid", friction: bool = True) -> ForceProgram:
    """The constant structure of the program for ``cell`` (null space, contact rows).

    friction: whether the Coulomb terms are modelled; with rod friction (mu_z > 0) each
    limit on a z axis takes ROD_FACES rows (see :func:`build_qp`).
    """
    if cone not in ("pyramid", "exact"):
        raise ValueError(f"force_program: cone must be 'pyramid' or 'exact', got {cone!r}")
    if int(faces) < 8:
        raise ValueError(f"force_program: the friction pyramid needs at least 8 faces, got {faces!r}")
    faces = int(faces)
    W = dynamics.wrench_matrix(cell)
    F0map = distribution.pseudoinverse(W)
    B = distribution.null_space(W)
    N = cell.n
    Bi = B.reshape(N, 3, -1)
    ct = cell.contact
    coef, pos, bound, label, lim, socs = [], [], [], [], [], []
    c = np.cos(np.pi / faces)
    for i in range(N):
        if not ct.present[i]:
            continue
        n = ct.normal[i]
        sf, hold, press, mu = ct.safety_factor[i], ct.vacuum_hold[i], ct.min_press[i], ct.static_friction[i]
        # -n.f <= hold/sf, or <= -min_press where that is set (it is the tighter one, >= 0)
        if np.isfinite(press):
            coef.append(-n), pos.append(i), bound.append(-press), label.append("min_press"), lim.append(press)
        else:
            coef.append(-n), pos.append(i), bound.append(hold / sf), label.append("hold"), lim.append(hold / sf)
        if np.isfinite(mu):
            mup = mu / sf
            t1, t2 = _tangents(n)
            if cone == "exact":
                socs.append((i, mup, hold, t1, t2))
                continue
            for k in range(faces):
                th = 2 * np.pi * k / faces
                u = np.cos(th) * t1 + np.sin(th) * t2
                g = u - c * mup * n  # u . f_t <= c mu' (n . f + hold)
                s = np.linalg.norm(g)
                coef.append(g / s), pos.append(i), bound.append(c * mup * hold / s), label.append("no_slip"), lim.append(mup)
    L = cell.limits
    force_ik = np.argwhere(np.isfinite(L.max_force))
    torque_ik = np.argwhere(np.isfinite(L.max_torque))
    rows_pos = list(pos)
    rows_axis = ["contact"] * len(pos)
    rows_q = list(label)
    rows_lim = list(lim)
    rod = np.asarray(cell.friction[:, 2] > 0) & bool(friction)
    for ik, lims, q in ((force_ik, L.max_force, "force"), (torque_ik, L.max_torque, "torque")):
        for _sign in (1, -1):
            for i, k in ik:
                for _ in range(ROD_FACES if (k == 2 and rod[i]) else 1):
                    rows_pos.append(int(i)), rows_axis.append("xyz"[k]), rows_q.append(q), rows_lim.append(lims[i, k])
    rows = RowInfo(positioner=np.array(rows_pos, dtype=int), axis=tuple(rows_axis), quantity=tuple(rows_q), limit=np.array(rows_lim, dtype=float))
    return ForceProgram(
        W=W, F0map=F0map, B=B, Bi=Bi,
        contact_coef=np.array(coef, dtype=float).reshape(-1, 3), contact_pos=np.array(pos, dtype=int),
        contact_bound=np.array(bound, dtype=float), contact_label=tuple(label), contact_limit=np.array(lim, dtype=float),
        force_ik=force_ik, force_lim=L.max_force[tuple(force_ik.T)] if len(force_ik) else np.zeros(0),
        torque_ik=torque_ik, torque_lim=L.max_torque[tuple(torque_ik.T)] if len(torque_ik) else np.zeros(0),
        socs=tuple(socs), faces=faces, cone=cone, rows=rows, rod=rod, friction=bool(friction),
    )


def _sign(v):
    return np.where(np.abs(v) > actuators.SPEED_DEADBAND, np.sign(v), 0.0)


def torque_map(cell, R, velocity, acceleration, *, friction: bool = True, side=None):
    """Axial forces and motor torques as affine maps of the contact forces in {M}.

    R: (T, 3, 3) {M} -> {F}. velocity, acceleration: (T, N, 3) planned joint speeds m/s
    (they fix the friction signs) and accelerations m/s^2. side: (T, N, 2) unit direction
    of the side load h_xy used to linearise the rod friction (None: from nothing, i.e.
    no rod friction term; exact when mu_z = 0).
    Returns M (T, N, 3, 3), e (T, N, 3) with F_axis = M f + e (N), and G (T, N, 3, 3) N m/N,
    d (T, N, 3) N m with tau = G f + d, f (T, N, 3) the contact forces in {M}.
    """
    a, v = np.asarray(acceleration, float), np.asarray(velocity, float)
    T, N = a.shape[:2]
    Ai = np.einsum("nji,tjk->tnik", rz(cell.base_yaw), np.asarray(R, float))  # Rz^T R
    m1, m2, m3 = cell.masses[:, 0], cell.masses[:, 1], cell.masses[:, 2]
    m123, m23, g0 = m1 + m2 + m3, m2 + m3, cell.gravity
    E = np.broadcast_to(np.eye(3), (T, N, 3, 3)).copy()
    e = np.empty((T, N, 3))
    e[..., 0] = m123 * a[..., 0]
    e[..., 1] = m23 * a[..., 1]
    e[..., 2] = m3 * (a[..., 2] + g0)
    if friction:
        mu = cell.friction
        s = _sign(v)
        E[..., 0, 2] = mu[:, 0] * s[..., 0]
        E[..., 1, 2] = mu[:, 1] * s[..., 1]
        e[..., 0] += mu[:, 0] * s[..., 0] * (m123 * g0 + m3 * a[..., 2])
        e[..., 1] += mu[:, 1] * s[..., 1] * (m23 * g0 + m3 * a[..., 2])
        if side is not None:
            E[..., 2, :2] = (mu[:, 2] * s[..., 2])[..., None] * side
    M = E @ Ai
    k = actuators.screw_ratio(cell)
    G = k[..., None] * M
    d = k * e + cell.rotor_inertia / k * a
    return M, e, G, d


@dataclass(frozen=True)
class QPBatch:
    """The scaled programs of T samples: minimise 1/2 z'H z + f'z s.t. A z <= b (+ cones).

    H: (T, nz, nz), f: (T, nz) (objective / scale). A: (T, m, nz), b: (T, m) N (rows of unit
    gradient in F). rownorm: (T, m) the gradient norms (row value x rownorm = the quantity
    in its unit). F0: (T, N, 3) min-norm forces, N. scale: (T,) objective scale.
    soc_C: (ns, 3, nz), soc_c: (T, ns, 3): exact cones C z + c in SOC (cone="exact").
    G, d: the torque map (T, N, 3, 3), (T, N, 3); M, e: the axial-force map.
    """

    program: ForceProgram
    H: np.ndarray
    f: np.ndarray
    A: np.ndarray
    b: np.ndarray
    rownorm: np.ndarray
    F0: np.ndarray
    scale: np.ndarray
    soc_C: np.ndarray
    soc_c: np.ndarray
    G: np.ndarray
    d: np.ndarray
    M: np.ndarray
    e: np.ndarray
    weight: np.ndarray

    def forces(self, z) -> np.ndarray:
        """Contact forces in {M} of internal coordinates z (T, nz): (T, N, 3), N."""
        return self.F0 + np.einsum("nia,ta->tni", self.program.Bi, z)

    def objective(self, z) -> np.ndarray:
        """sum w tau^2 of the forces of z (T, nz): (T,) N^2 m^2."""
        f = self.forces(z)
        tau = np.einsum("tnij,tnj->tni", self.G, f) + self.d
        return np.einsum("nk,tnk->t", self.weight, tau**2)


def build_qp(cell, R, velocity, acceleration, P, *, friction: bool = True, faces: int = 16, cone: str = "pyramid", side=None, program=None) -> QPBatch:
    """The programs of T samples (see the module docstring for the derivation).

    R: (T, 3, 3). velocity, acceleration: (T, N, 3) planned joint motion. P: (T, 6) required
    wrench in {M}. side: (T, N, 2) rod side-load directions (None: none).
    """
    prog = force_program(cell, faces=faces, cone=cone, friction=friction) if program is None else program
    P = np.asarray(P, float)
    T, N = P.shape[0], cell.n
    M, e, G, d = torque_map(cell, R, velocity, acceleration, friction=friction, side=side)
    w = np.asarray(cell.torque_weight, float)
    F0 = (P @ prog.F0map.T).reshape(T, N, 3)
    Bi = prog.Bi
    nz = Bi.shape[2]
    Hb = np.swapaxes(G, -1, -2) @ (w[..., None] * G)  # (T, N, 3, 3): G^T diag(w) G
    gb = (np.swapaxes(G, -1, -2) @ (w * d)[..., None])[..., 0]
    HbB = Hb @ Bi  # (T, N, 3, nz)
    BiT = np.swapaxes(Bi, -1, -2)
    Hz = (BiT @ HbB).sum(axis=1)
    fz = (BiT @ ((Hb @ F0[..., None])[..., 0] + gb)[..., None])[..., 0].sum(axis=1)
    scale = np.trace(Hz, axis1=1, axis2=2) / nz
    H = Hz / scale[:, None, None]
    f = fz / scale[:, None]
    mc = len(prog.contact_pos)
    m = len(prog.rows.positioner)
    A = np.empty((T, m, nz))
    b = np.empty((T, m))
    rn = np.ones((T, m))
    if mc:
        A[:, :mc] = np.einsum("rj,rja->ra", prog.contact_coef, Bi[prog.contact_pos])  # constant rows
        b[:, :mc] = prog.contact_bound[None] - np.einsum("rj,trj->tr", prog.contact_coef, F0[:, prog.contact_pos])
    r0 = mc
    Mc, ec, Gc, dc = M, e, G, d
    if prog.rod.any():  # the limit rows take no linearised rod term: it enters as a polygon below
        Mc, ec, Gc, dc = torque_map(cell, R, velocity, acceleration, friction=friction, side=None)
        Ai = np.einsum("nji,tjk->tnik", rz(cell.base_yaw), np.asarray(R, float))
        rho = cell.friction[:, 2] * _sign(np.asarray(velocity, float)[..., 2])  # (T, N) mu_z sign(v_z)
        th = 2 * np.pi * np.arange(ROD_FACES) / ROD_FACES
        U = np.stack([np.cos(th), np.sin(th)], axis=1) / np.cos(np.pi / ROD_FACES)  # |x| <= max_k U_k . x
    for ik, lim, Mx, ex, q in ((prog.force_ik, prog.force_lim, Mc, ec, "force"), (prog.torque_ik, prog.torque_lim, Gc, dc, "torque")):
        for sgn in (1.0, -1.0):
            for (i, k), L in zip(ik, lim):
                g = Mx[:, i, k, :]  # (T, 3) gradient on f_i
                val0 = np.einsum("tj,tj->t", g, F0[:, i]) + ex[:, i, k]  # the quantity at z = 0
                if k == 2 and prog.rod[i]:
                    # sgn x = sgn (lin + rho |h_xy|) <= L is implied by the ROD_FACES rows
                    # sgn lin + max(sgn rho, 0) U_k . h_xy <= L (the other sign drops the term: conservative)
                    c = np.maximum(sgn * rho[:, i], 0.0) * (1.0 if q == "force" else actuators.screw_ratio(cell)[i, 2])
                    rg = np.einsum("kc,tcj->tkj", U, Ai[:, i, :2, :]) * c[:, None, None]  # (T, K, 3)
                    grad = sgn * g[:, None, :] + rg
                    val = sgn * val0[:, None] + np.einsum("tkj,tj->tk", rg, F0[:, i])
                    bound = L - val
                    bound[:, 1:] = np.where(c[:, None] > 0, bound[:, 1:], _INF)  # identical rows when no term
                    nr = ROD_FACES
                else:
                    grad, bound, nr = (sgn * g)[:, None, :], (L - sgn * val0)[:, None], 1
                nrm = np.linalg.norm(grad, axis=-1)
                A[:, r0:r0 + nr] = (grad[:, :, None, :] @ Bi[i])[:, :, 0, :] / nrm[..., None]
                b[:, r0:r0 + nr] = np.where(bound >= _INF, _INF, bound / nrm)
                rn[:, r0:r0 + nr] = nrm
                r0 += nr
    assert r0 == m, (r0, m)
    ns = len(prog.socs)
    soc_C = np.zeros((ns, 3, nz))
    soc_c = np.zeros((T, ns, 3))
    for s, (i, mup, hold, t1, t2) in enumerate(prog.socs):
        n = cell.contact.normal[i]
        rows = np.stack([mup * n, t1, t2])  # (3, 3) on f_i
        soc_C[s] = rows @ Bi[i]
        soc_c[:, s] = F0[:, i] @ rows.T + np.array([mup * hold, 0.0, 0.0])
    return QPBatch(program=prog, H=np.ascontiguousarray(H), f=np.ascontiguousarray(f), A=A, b=b, rownorm=rn,
                   F0=F0, scale=scale, soc_C=soc_C, soc_c=soc_c, G=G, d=d, M=M, e=e, weight=w)


@dataclass(frozen=True)
class OptimalForces:
    """Solution of T programs.

    F: (T, N, 3) contact forces on the wing in {M}, N (NaN where status is not SOLVED).
    z: (T, nz) internal-force coordinates on the null-space basis, N. min_norm: (T, N, 3).
    status: (T,) int8 :class:`QPStatus` values. lam: (T, m) multipliers of the scaled rows.
    conflicts: {sample index: [dict(positioner, axis, quantity, limit, excess, unit)]} for
    infeasible samples: the limits the least-violating forces still break.
    relaxed: (T, N, 3) those least-violating forces in {M}, N (NaN where solved); they
    satisfy W F = P and serve the diagnosis only, never as a distribution.
    """

    F: np.ndarray
    z: np.ndarray
    min_norm: np.ndarray
    status: np.ndarray
    lam: np.ndarray
    iterations: np.ndarray
    conflicts: dict
    relaxed: np.ndarray
    rows: RowInfo
    solver: str
    cone: str
    faces: int
    passes: int = 1
    qp: QPBatch | None = field(default=None, repr=False)

    @property
    def ok(self) -> bool:
        """True if every sample is SOLVED."""
        return bool((self.status == QPStatus.SOLVED).all())

    def status_names(self) -> list[str]:
        """The status of every sample by name, (T,)."""
        return [QPStatus(int(s)).name for s in self.status]

    def counts(self) -> dict:
        """{status name: number of samples}."""
        vals, cnt = np.unique(self.status, return_counts=True)
        return {QPStatus(int(v)).name: int(c) for v, c in zip(vals, cnt)}

    def info(self) -> dict:
        """How it was solved (summary.json's "optimal"): solver, cone, faces, passes, status counts."""
        return {"solver": self.solver, "cone": self.cone, "faces": self.faces if self.cone == "pyramid" else None,
                "passes": self.passes, "status": self.counts()}


def _row_violation(qp, z):
    """Largest excess over the rows (and cones) of z (T, nz): (T,) N; NaN z gives NaN."""
    T = z.shape[0]
    v = np.zeros(T)
    if qp.A.shape[1]:
        v = (np.einsum("tra,ta->tr", qp.A, z) - qp.b).max(axis=1)
    if qp.soc_C.shape[0]:
        u = np.einsum("sja,ta->tsj", qp.soc_C, z) + qp.soc_c
        v = np.maximum(v, (np.linalg.norm(u[..., 1:], axis=-1) - u[..., 0]).max(axis=1))
    return v


def _solve_daqp(qp, warm=False):
    import daqp

    T, m, nz = qp.A.shape
    z = np.zeros((T, nz))
    lam = np.zeros((T, m))
    st = np.empty(T, dtype=np.int8)
    its = np.zeros(T, dtype=np.int32)
    if m == 0:  # no limits: the unconstrained minimiser
        z[:] = -np.linalg.solve(qp.H, qp.f[..., None])[..., 0]
        st[:] = QPStatus.SOLVED
        return z, lam, st, its
    blower = np.full(m, -_INF)
    sense = np.zeros(m, dtype=np.int32)
    prev = None
    for t in range(T):
        kw = {"primal_start": prev} if (warm and prev is not None) else {}
        x, _fv, flag, info = daqp.solve(qp.H[t], qp.f[t], qp.A[t], qp.b[t], blower, sense, **kw)
        status = _DAQP_STATUS.get(int(flag), QPStatus.SOLVER_ERROR)
        if status == QPStatus.SOLVED:
            z[t] = x
            lam[t] = info["lam"]
            its[t] = info["iterations"]
            prev = z[t]
        st[t] = status
    return z, lam, st, its


def _solve_clarabel(qp):
    import clarabel
    from scipy import sparse

    T, m, nz = qp.A.shape
    ns = qp.soc_C.shape[0]

    def settings(tol):
        st_ = clarabel.DefaultSettings()
        st_.verbose = False
        st_.tol_gap_abs = st_.tol_gap_rel = st_.tol_feas = tol
        st_.tol_ktratio = 1e-8
        return st_

    # tight first; a few samples stall (InsufficientProgress) at 1e-12: retry looser
    ladder = [settings(tol) for tol in (1e-12, 1e-11, 1e-10)]
    z = np.zeros((T, nz))
    lam = np.zeros((T, m))
    st = np.empty(T, dtype=np.int8)
    its = np.zeros(T, dtype=np.int32)
    cones = ([clarabel.NonnegativeConeT(m)] if m else []) + [clarabel.SecondOrderConeT(3)] * ns
    S = clarabel.SolverStatus
    for t in range(T):
        Acl = sparse.csc_matrix(np.vstack([qp.A[t]] + ([-qp.soc_C.reshape(-1, nz)] if ns else [])))
        bcl = np.concatenate([qp.b[t]] + ([qp.soc_c[t].reshape(-1)] if ns else []))
        Pcl = sparse.csc_matrix(np.triu(qp.H[t]))
        for sett in ladder:
            sol = clarabel.DefaultSolver(Pcl, qp.f[t], Acl, bcl, cones, sett).solve()
            if sol.status not in (S.InsufficientProgress, S.NumericalError, S.AlmostSolved):
                break
        if sol.status in (S.Solved, S.AlmostSolved):
            z[t] = np.asarray(sol.x)
            lam[t] = np.asarray(sol.z)[:m]
            st[t] = QPStatus.SOLVED
        elif sol.status in (S.PrimalInfeasible, S.AlmostPrimalInfeasible):
            st[t] = QPStatus.INFEASIBLE
        elif sol.status in (S.DualInfeasible, S.AlmostDualInfeasible):
            st[t] = QPStatus.UNBOUNDED
        elif sol.status in (S.MaxIterations, S.MaxTime):
            st[t] = QPStatus.ITERATION_LIMIT
        else:
            st[t] = QPStatus.NUMERICAL
        its[t] = sol.iterations
    return z, lam, st, its


def _conflicts(qp, t, names):
    """Limits in conflict at sample t: least-squares relaxation A z - s <= b, min |s|^2."""
    import daqp

    A, b = qp.A[t], qp.b[t]
    m, nz = A.shape
    ns = qp.soc_C.shape[0]
    if ns:  # linearise nothing: relax the cones as 16-face pyramids for the diagnosis
        rows, bs = [], []
        for s in range(ns):
            C, c = qp.soc_C[s], qp.soc_c[t, s]
            for k in range(16):
                th = 2 * np.pi * k / 16
                g = np.cos(th) * C[1] + np.sin(th) * C[2] - np.cos(np.pi / 16) * C[0]
                rows.append(g), bs.append(np.cos(np.pi / 16) * c[0] - np.cos(th) * c[1] - np.sin(th) * c[2])
        A = np.vstack([A, rows])
        b = np.concatenate([b, bs])
    mm = A.shape[0]
    He = np.eye(nz + mm)
    He[:nz, :nz] *= 1e-12
    Ae = np.hstack([A, -np.eye(mm)])
    x, _fv, flag, _info = daqp.solve(He, np.zeros(nz + mm), Ae, b, np.full(mm, -_INF), np.zeros(mm, dtype=np.int32))
    s = np.maximum(A @ x[:nz] - b, 0.0)
    relaxed = qp.F0[t] + qp.program.Bi @ x[:nz]  # (N, 3) the least-violating forces
    rn = np.concatenate([qp.rownorm[t], np.ones(mm - m)])
    rows = qp.program.rows
    out = {}
    for r in np.flatnonzero(s > 1e-6):
        if r < m:
            key = (int(rows.positioner[r]), rows.axis[r], rows.quantity[r], float(rows.limit[r]))
        else:
            i, mup = qp.program.socs[(r - m) // 16][:2]
            key = (int(i), "contact", "no_slip", float(mup))
        out[key] = max(out.get(key, 0.0), float(s[r] * rn[r]))
    unit = {"hold": "N", "min_press": "N", "no_slip": "N", "force": "N", "torque": "N*m"}
    listed = [
        {"positioner": names[i], "axis": ax, "quantity": q, "limit": lim, "excess": ex, "unit": unit[q]}
        for (i, ax, q, lim), ex in sorted(out.items(), key=lambda kv: -kv[1])
    ]
    return listed, relaxed


def solve_qp(qp: QPBatch, *, solver: str = "daqp", names=None, warm: bool = False) -> OptimalForces:
    """Solve the T programs of ``qp``; re-check every row; diagnose infeasible samples.

    warm: start DAQP from the previous sample's solution (slower than cold on these
    3-variable programs: see benchmarks/bench_optimal.py).
    """
    if solver not in SOLVERS:
        raise ValueError(f"solve_qp: solver must be one of {SOLVERS}, got {solver!r}")
    if qp.soc_C.shape[0] and solver == "daqp":
        raise ValueError("solve_qp: the exact friction cone needs solver='clarabel' (daqp takes the pyramid)")
    z, lam, st, its = _solve_daqp(qp, warm=warm) if solver == "daqp" else _solve_clarabel(qp)
    st[(st == QPStatus.SOLVED) & (_row_violation(qp, z) > ROW_TOL)] = QPStatus.NUMERICAL
    bad = st != QPStatus.SOLVED
    z[bad] = np.nan
    lam[bad] = np.nan
    F = qp.forces(z)
    names = names if names is not None else [str(i) for i in range(qp.F0.shape[1])]
    conflicts = {}
    relaxed = np.full_like(F, np.nan)
    for t in np.flatnonzero(st == QPStatus.INFEASIBLE):
        conflicts[int(t)], relaxed[t] = _conflicts(qp, t, names)
    return OptimalForces(F=F, z=z, min_norm=qp.F0, status=st, lam=lam, iterations=its, conflicts=conflicts, relaxed=relaxed,
                         rows=qp.program.rows, solver=solver, cone=qp.program.cone, faces=qp.program.faces, qp=qp)


def _side_direction(cell, R, F):
    """Unit direction (T, N, 2) of the side load h_xy of contact forces F (T, N, 3) in {M}."""
    h = kinematics.to_joint(cell, np.einsum("tij,tnj->tni", R, F), vector=True)[..., :2]
    n = np.linalg.norm(h, axis=-1, keepdims=True)
    return np.where(n > 1e-12, h / np.where(n > 0, n, 1.0), 0.0)


def distribute_optimal(cell, R, velocity, acceleration, P, *, friction: bool = True, faces: int = 16, cone: str = "pyramid",
                       solver: str = "daqp", max_passes: int = 4) -> OptimalForces:
    """Torque-optimal contact forces for T samples (or one: unbatched inputs).

    R: (T, 3, 3) {M} -> {F}. velocity, acceleration: (T, N, 3) planned joint speeds (m/s)
    and accelerations (m/s^2). P: (T, 6) required wrench in {M} (N, N m).
    Returns :class:`OptimalForces` (F in {M}, N). With rod friction (mu_z s_z != 0) the
    side-load direction is re-linearised until it moves less than 1e-12 (``max_passes``).
    """
    R = np.asarray(R, float)
    if R.ndim == 2:
        sol = distribute_optimal(cell, R[None], np.asarray(velocity)[None], np.asarray(acceleration)[None], np.asarray(P)[None],
                                 friction=friction, faces=faces, cone=cone, solver=solver, max_passes=max_passes)
        return sol
    prog = force_program(cell, faces=faces, cone=cone, friction=friction)
    rod = friction and bool(np.any(cell.friction[:, 2] > 0)) and bool(np.any(_sign(velocity[..., 2]) != 0))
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


def kkt_residuals(sol: OptimalForces) -> dict:
    """KKT residuals of the scaled programs at the solution (pyramid, daqp multipliers).

    Returns {"stationarity", "primal", "dual", "complementarity"}: each (T,), in the scaled
    units (N for rows); NaN at unsolved samples.
    """
    qp = sol.qp
    z, lam = sol.z, sol.lam
    g = np.einsum("tab,tb->ta", qp.H, z) + qp.f + np.einsum("tra,tr->ta", qp.A, lam)
    slack = qp.b - np.einsum("tra,ta->tr", qp.A, z)
    ref = np.maximum(1.0, np.abs(qp.f).max(axis=1))
    return {
        "stationarity": np.abs(g).max(axis=1) / ref,
        "primal": np.maximum(-slack, 0).max(axis=1, initial=0.0),
        "dual": np.maximum(-lam, 0).max(axis=1, initial=0.0),
        "complementarity": np.abs(lam * slack).max(axis=1, initial=0.0),
    }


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
                on_infeasible: str = "raise"):
    """The inverse pipeline with the optimal distribution over a planned ``motion``.

    on_infeasible: "raise" (:class:`InfeasibleMove`, naming the first infeasible time and
    the conflicting limits) or "nan" (NaN forces and torques at those samples).
    Returns a :class:`~wingalign.core.run.Run` with ``optimal`` the solution.
    """
    if on_infeasible not in ("raise", "nan"):
        raise ValueError(f"run_optimal: on_infeasible must be 'raise' or 'nan', got {on_infeasible!r}")
    jm = kinematics.inverse_kinematics(cell, motion)
    P = dynamics.required_wrench(cell, motion)
    sol = distribute_optimal(cell, motion.R, jm.velocity, jm.acceleration, P, friction=friction, faces=faces, cone=cone, solver=solver)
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
