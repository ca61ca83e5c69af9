"""The quadratic programs of the optimal force distribution (derivation: :mod:`wingalign.check.optimal`).

:func:`force_program` builds the time-invariant part for a cell (null-space basis,
contact rows, axis-limit rows), :func:`torque_map` the affine map from contact forces to
axial forces and motor torques, :func:`build_qp` the scaled programs of T samples.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core import actuators, distribution, dynamics
from wingalign.core.actuators import friction_sign
from wingalign.core.rotations import rz

__all__ = ["RowInfo", "ForceProgram", "QPBatch", "force_program", "torque_map", "build_qp", "ROD_FACES", "INF"]

#: polygon of the rod side load |h_xy| in the z-axis limits (with rod friction)
ROD_FACES = 16
#: a bound that binds nothing (daqp takes no infinities)
INF = 1e30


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
        s = friction_sign(v)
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


def _limit_rows(A, b, rn, r0, sgn, ik, lim, Mx, ex, F0, Bi, rod, rod_terms, unit):
    """Fill the rows ``sgn * quantity <= limit`` of the axes ``ik`` (m, 2) from row r0 on, all
    axes and samples at once; returns the next free row. Row order as in :func:`force_program`
    (one row per axis, ROD_FACES for a z axis with rod friction).

    Mx (T, N, 3, 3), ex (T, N, 3): the quantity's affine map of f (without the rod term);
    lim (m,); rod (N,) bool; rod_terms (Ai (T, N, 3, 3), rho (T, N), U (ROD_FACES, 2)) or
    None; unit: k_s (N, 3) for torques (the rod term's scale), None for forces.
    A (T, m_all, nz), b, rn (T, m_all): written in place.
    """
    m = len(ik)
    if m == 0:
        return r0
    I, K = ik[:, 0], ik[:, 1]
    g = Mx[:, I, K, :]  # (T, m, 3) gradient on f_i
    val0 = np.einsum("tmj,tmj->tm", g, F0[:, I]) + ex[:, I, K]  # the quantity at z = 0
    on_rod = (K == 2) & rod[I]
    nr = np.where(on_rod, ROD_FACES, 1)
    first = r0 + np.concatenate([[0], np.cumsum(nr)[:-1]])  # each axis's first row
    plain = ~on_rod
    if plain.any():
        grad = sgn * g[:, plain]  # (T, mp, 3)
        _put_rows(A, b, rn, first[plain], grad, lim[plain] - sgn * val0[:, plain], Bi[I[plain]])
    if on_rod.any():
        # sgn x = sgn (lin + rho |h_xy|) <= L is implied by the ROD_FACES rows
        # sgn lin + max(sgn rho, 0) U_k . h_xy <= L (the other sign drops the term: conservative)
        Ai, rho, U = rod_terms
        Ir = I[on_rod]
        c = np.maximum(sgn * rho[:, Ir], 0.0) * (1.0 if unit is None else unit[Ir, 2])  # (T, mr)
        rg = np.einsum("kc,tmcj->tmkj", U, Ai[:, Ir, :2, :]) * c[:, :, None, None]  # (T, mr, K, 3)
        grad = sgn * g[:, on_rod, None, :] + rg
        bound = lim[on_rod][:, None] - (sgn * val0[:, on_rod, None] + np.einsum("tmkj,tmj->tmk", rg, F0[:, Ir]))
        bound[:, :, 1:] = np.where(c[:, :, None] > 0, bound[:, :, 1:], INF)  # identical rows when no term
        rows = (first[on_rod][:, None] + np.arange(ROD_FACES)).reshape(-1)
        T = grad.shape[0]
        _put_rows(A, b, rn, rows, grad.reshape(T, -1, 3), bound.reshape(T, -1), np.repeat(Bi[Ir], ROD_FACES, axis=0))
    return r0 + int(nr.sum())


def _put_rows(A, b, rn, rows, grad, bound, Bi_rows):
    """Rows ``rows`` (r,) of A, b, rn from gradients on f (T, r, 3), bounds (T, r) and each
    row's null-space block Bi_rows (r, 3, nz): scaled to unit gradient norm in F."""
    nrm = np.linalg.norm(grad, axis=-1)
    A[:, rows] = np.einsum("trj,rja->tra", grad, Bi_rows) / nrm[..., None]
    b[:, rows] = np.where(bound >= INF, INF, bound / nrm)
    rn[:, rows] = nrm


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
    rod_terms = None
    if prog.rod.any():  # the limit rows take no linearised rod term: it enters as a polygon below
        Mc, ec, Gc, dc = torque_map(cell, R, velocity, acceleration, friction=friction, side=None)
        Ai = np.einsum("nji,tjk->tnik", rz(cell.base_yaw), np.asarray(R, float))
        rho = cell.friction[:, 2] * friction_sign(np.asarray(velocity, float)[..., 2])  # (T, N) mu_z sign(v_z)
        th = 2 * np.pi * np.arange(ROD_FACES) / ROD_FACES
        U = np.stack([np.cos(th), np.sin(th)], axis=1) / np.cos(np.pi / ROD_FACES)  # |x| <= max_k U_k . x
        rod_terms = (Ai, rho, U)
    k_s = actuators.screw_ratio(cell)
    for ik, lim, Mx, ex, unit in ((prog.force_ik, prog.force_lim, Mc, ec, None), (prog.torque_ik, prog.torque_lim, Gc, dc, k_s)):
        for sgn in (1.0, -1.0):
            r0 = _limit_rows(A, b, rn, r0, sgn, ik, lim, Mx, ex, F0, Bi, prog.rod, rod_terms, unit)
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
