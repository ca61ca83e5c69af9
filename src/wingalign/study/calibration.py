"""Calibration of a cell: each positioner's base origin b_i and yaw gamma_i and each ball
centre r_i (the end-effector centre in the wing frame {M}, ``attach``) from tracker
measurements at several joint configurations.

Measurement model (the kinematics of :mod:`wingalign.core.kinematics`):

* a *ball row*: the tracker measures positioner i's ball centre (a reflector seated in
  the ball's nest, the wing off) at joint reading j_ik::

      m = b_i + Rz(gamma_i) j_ik                                   ({F}, m)

* an *ERS row*: the wing rests on the balls at configuration k and the tracker measures
  one of its reference points p (nominal coordinates in {M}); the wing sits where the
  ball centres q_ik = b_i + Rz(gamma_i) j_ik fit it best (equal contact springs: the
  least-squares rigid fit of the r_i onto the q_ik, ``rigid_fit``)::

      (R_k, X_k) = rigid_fit(r, q_k),   m = R_k p + X_k

Parameters, 7 per positioner in cell order: ``b_x, b_y, b_z`` (m, {F}), ``gamma`` (rad),
``r_x, r_y, r_z`` (m, {M}). Weighted nonlinear least squares (scipy ``least_squares``,
Levenberg-Marquardt) from the nominal cell, residuals whitened by the measurement sigmas.

Identifiability: the whitened Jacobian of the design (at the nominal geometry), columns
scaled to unit norm, is decomposed by SVD; singular values below ``RCOND`` times the
largest span the null space
(what the data cannot tell apart, e.g. b_i against r_i when the wing only translates, or
r_i when the wing never rests on the balls, or always: the deformations of the ball set
in {M}, which move no posture, only the internal forces). A parameter whose squared
share of the null space exceeds ``NULL_SHARE`` is *unidentified*: no number is returned
for it (NaN) and it is listed. The corrected cell carries the minimum-norm correction:
the identified combinations applied, nothing along the design's null directions (rows
``GAUGE_WEIGHT`` strong pin them to the nominal values); for an unidentified parameter
this is not a measurement, it reproduces the data as well as any other value.
The covariance of the others is the pseudo-inverse of the information matrix at the
solution on the identified subspace (the design's rank) (measurement sigmas as given; without sigmas, unit weights scaled by
chi^2 / dof).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from wingalign.core.kinematics import rigid_fit
from wingalign.core.rotations import rz

__all__ = [
    "RCOND", "NULL_SHARE", "FD_STEP", "PARAMS", "Measurements", "Identifiability", "CalibrationResult",
    "parameter_labels", "pack", "unpack", "predict", "calibrate", "identifiability", "apply", "synthetic",
]

#: relative singular value (of the column-scaled whitened Jacobian) below which a direction
#: is unidentifiable: its variance would exceed 1e8 times the best-determined one's. (The
#: finite-difference noise floor is ~1e-10; second-order effects of a null direction,
#: e.g. r_i deforming the ball triangle, show at ~1e-6; a well-planned design's weakest
#: direction is ~1e-2.)
RCOND = 1e-4
#: squared share of a parameter in the null space above which it is flagged
NULL_SHARE = 1e-4
#: weight of the rows that pin the null directions to the nominal values (relative to the
#: unit-norm data columns: as strong as the best-determined data direction)
GAUGE_WEIGHT = 1.0
#: central-difference step, m and rad
FD_STEP = 1e-6
#: the 7 parameters of a positioner, in order
PARAMS = ("base.origin.x", "base.origin.y", "base.origin.z", "base.yaw", "attach.x", "attach.y", "attach.z")


@dataclass(frozen=True)
class Measurements:
    """Tracker measurements at K joint configurations (SI).

    names: the N positioner names (cell order). configs: K configuration labels.
    joint: (K, N, 3) joint readings, m (positioner axes).
    ball_config, ball_pos: (Mb,) int, configuration and positioner of each ball row.
    ball_xyz, ball_sigma: (Mb, 3) measured ball centre in {F} and its 1-sigma, m.
    ers_config: (Me,) int. ers_names: Me point names. ers_nominal: (Me, 3) p in {M}, m.
    ers_xyz, ers_sigma: (Me, 3) measured in {F}, 1-sigma, m.
    sigma_given: whether the sigmas come from the file (else ones: unit weights).
    lines: source line of each row, ball rows then ERS rows. source: file path.
    description: how the file was read, in words (metrology.pointfile's reader).
    """

    names: tuple
    configs: tuple
    joint: np.ndarray
    ball_config: np.ndarray
    ball_pos: np.ndarray
    ball_xyz: np.ndarray
    ball_sigma: np.ndarray
    ers_config: np.ndarray
    ers_names: tuple
    ers_nominal: np.ndarray
    ers_xyz: np.ndarray
    ers_sigma: np.ndarray
    sigma_given: bool = True
    lines: tuple = ()
    source: str = "<measurements>"
    description: str = ""

    @property
    def rows(self) -> int:
        return len(self.ball_pos) + len(self.ers_config)


def parameter_labels(names) -> list[str]:
    """``"P1.base.origin.x"``, ... : 7N labels in the parameter order."""
    return [f"{n}.{p}" for n in names for p in PARAMS]


def pack(base_origin, base_yaw, attach) -> np.ndarray:
    """(N, 3) m, (N,) rad, (N, 3) m -> theta (7N,)."""
    return np.concatenate([np.asarray(base_origin, float), np.asarray(base_yaw, float)[:, None], np.asarray(attach, float)], axis=1).ravel()


def unpack(theta):
    """theta (..., 7N) -> base_origin (..., N, 3) m, base_yaw (..., N) rad, attach (..., N, 3) m."""
    t = np.asarray(theta, float)
    t = t.reshape(t.shape[:-1] + (-1, 7))
    return t[..., :3], t[..., 3], t[..., 4:]


def _wing_configs(meas: Measurements) -> np.ndarray:
    return np.unique(meas.ers_config)


def predict(theta, meas: Measurements):
    """Predicted ball rows (..., Mb, 3) and ERS rows (..., Me, 3) in {F}, m, for parameters
    theta (..., 7N) (a leading batch of parameter vectors is evaluated at once)."""
    b, g, r = unpack(theta)
    Rg = rz(g)  # (..., N, 3, 3)
    jb = meas.joint[meas.ball_config, meas.ball_pos]  # (Mb, 3)
    ball = b[..., meas.ball_pos, :] + np.einsum("...mij,mj->...mi", Rg[..., meas.ball_pos, :, :], jb)
    if len(meas.ers_config) == 0:
        return ball, np.zeros(b.shape[:-2] + (0, 3))
    wk = _wing_configs(meas)
    q = b[..., None, :, :] + np.einsum("...nij,knj->...kni", Rg, meas.joint[wk])  # (..., Kw, N, 3)
    R, X = rigid_fit(np.broadcast_to(r[..., None, :, :], q.shape), q)
    k = np.searchsorted(wk, meas.ers_config)
    ers = np.einsum("...mij,mj->...mi", R[..., k, :, :], meas.ers_nominal) + X[..., k, :]
    return ball, ers


def _residual(theta, meas):
    """Whitened residuals (..., 3M): ball rows then ERS rows."""
    ball, ers = predict(theta, meas)
    lead = ball.shape[:-2]
    return np.concatenate([((meas.ball_xyz - ball) / meas.ball_sigma).reshape(lead + (-1,)),
                           ((meas.ers_xyz - ers) / meas.ers_sigma).reshape(lead + (-1,))], axis=-1)


def _jacobian(theta, meas):
    """Whitened Jacobian d residual / d theta by central differences, (3M, 7N)."""
    E = np.eye(theta.size) * FD_STEP
    r = _residual(np.concatenate([theta + E, theta - E]), meas)  # (2P, 3M), one batched call
    return ((r[: theta.size] - r[theta.size:]) / (2 * FD_STEP)).T


@dataclass(frozen=True)
class Identifiability:
    """SVD of a whitened Jacobian (M, P) with unit-norm columns.

    identified: (P,) bool. cov: (P, P) pseudo-inverse covariance, NaN rows/columns for the
    unidentified. singular: (P,) relative singular values. rank: int. scale: (P,) the
    column norms D. row_space: (P, rank) and null_space (P, P - rank): orthonormal bases of
    the identified and unidentified directions in scaled coordinates (theta * D).
    """

    identified: np.ndarray
    cov: np.ndarray
    singular: np.ndarray
    rank: int
    scale: np.ndarray
    row_space: np.ndarray
    null_space: np.ndarray


def identifiability(J, *, rcond: float = RCOND, null_share: float = NULL_SHARE, rank: int | None = None) -> Identifiability:
    """Null space and covariance of a whitened Jacobian J (M, P): see :class:`Identifiability`.

    rank: keep this many singular values instead of those above ``rcond`` (the rank of the
    design, found at the nominal geometry: see :func:`calibrate`)."""
    D = np.linalg.norm(J, axis=0)
    D = np.where(D > 0, D, 1.0)
    U, s, Vt = np.linalg.svd(J / D, full_matrices=False)
    rel = s / s[0] if s[0] > 0 else np.zeros_like(s)
    keep = rel > rcond if rank is None else np.arange(s.size) < rank
    V = Vt.T
    share = (V[:, ~keep] ** 2).sum(axis=1)
    identified = share <= null_share
    Cs = (V[:, keep] / s[keep] ** 2) @ V[:, keep].T
    cov = Cs / np.outer(D, D)
    cov[~identified, :] = np.nan
    cov[:, ~identified] = np.nan
    return Identifiability(identified, cov, rel, int(keep.sum()), D, V[:, keep], V[:, ~keep])


@dataclass(frozen=True)
class CalibrationResult:
    """An identified cell geometry.

    labels: 7N parameter labels. nominal, estimate: (7N,) (m, rad); estimate is NaN where
    unidentified. sigma: (7N,) 1-sigma (NaN where unidentified). cov: (7N, 7N).
    identified: (7N,) bool. singular: (7N,) relative singular values. rank: int.
    residual_ball: (Mb, 3) m, measured - predicted; residual_ers: (Me, 3) m.
    chi2: sum of squared whitened residuals; dof: 3M - rank. scale: the factor applied to
    the covariance (1 with file sigmas, chi2/dof without). cell: the corrected Cell
    (minimum-norm: nothing changed along the null space). converged: the solver's status > 0.
    """

    labels: list
    nominal: np.ndarray
    estimate: np.ndarray
    sigma: np.ndarray
    cov: np.ndarray
    identified: np.ndarray
    singular: np.ndarray
    rank: int
    residual_ball: np.ndarray
    residual_ers: np.ndarray
    chi2: float
    dof: int
    scale: float
    cell: object
    converged: bool

    @property
    def unidentified(self) -> list[str]:
        return [lab for lab, ok in zip(self.labels, self.identified) if not ok]


def apply(cell, theta):
    """The cell with base origins, yaws and ball centres of theta (7N,)."""
    b, g, r = unpack(theta)
    return cell.replace(base_origin=b, base_yaw=g, attach=r)


def calibrate(cell, meas: Measurements, *, rcond: float = RCOND, null_share: float = NULL_SHARE) -> CalibrationResult:
    """Identify base origins, yaws and ball centres of ``cell`` from ``meas``."""
    if tuple(meas.names) != tuple(cell.names):
        raise ValueError(f"measurements name positioners {list(meas.names)}, the cell has {list(cell.names)}")
    theta0 = pack(cell.base_origin, cell.base_yaw, cell.attach)
    # what the design can identify is decided at the nominal geometry, where a structural
    # null direction is exactly null; at the solution the geometry errors make some of them
    # (e.g. the ball set's deformations) faintly visible through second-order terms: fitting
    # those would chase the noise metres away, and a covariance from them would be a
    # linearisation far outside its validity. So the solution is pinned to the nominal
    # values along the design's null directions (GAUGE_WEIGHT rows, column-scaled units).
    design = identifiability(_jacobian(theta0, meas), rcond=rcond, null_share=null_share)
    D0, Vn = design.scale, design.null_space

    def fun(th):
        return np.concatenate([_residual(th, meas), GAUGE_WEIGHT * (Vn.T @ (D0 * (th - theta0)))])

    def jac(th):
        return np.concatenate([_jacobian(th, meas), GAUGE_WEIGHT * Vn.T * D0])

    rows = fun(theta0).size
    if rows < theta0.size:  # Levenberg-Marquardt needs at least as many equations as unknowns
        from wingalign.model.errors import InputError

        n_pts = len(meas.ball_xyz) + len(meas.ers_xyz)
        raise InputError(f"{meas.source or 'the measurements'}: {n_pts} points ({3 * n_pts} coordinates) in {len(meas.configs)} "
                         f"configuration(s) are too few for the {theta0.size} parameters (rank {design.rank}): under-determined; "
                         "measure more configurations (wingalign calibrate --plan proposes them)")
    sol = least_squares(fun, theta0, jac=jac, method="lm", xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=400)
    theta = sol.x
    ident = identifiability(_jacobian(theta, meas), null_share=null_share, rank=design.rank)
    identified = ident.identified & design.identified
    rank = ident.rank
    ident.cov[~identified, :] = np.nan
    ident.cov[:, ~identified] = np.nan
    res = _residual(theta, meas)
    chi2 = float(res @ res)
    dof = max(res.size - rank, 0)
    scale = 1.0 if meas.sigma_given else (chi2 / dof if dof > 0 else np.nan)
    cov = ident.cov * scale
    ball, ers = predict(theta, meas)
    est = np.where(identified, theta, np.nan)
    return CalibrationResult(
        labels=parameter_labels(cell.names),
        nominal=theta0,
        estimate=est,
        sigma=np.sqrt(np.diag(cov)),
        cov=cov,
        identified=identified,
        singular=ident.singular,
        rank=rank,
        residual_ball=meas.ball_xyz - ball,
        residual_ers=meas.ers_xyz - ers,
        chi2=chi2,
        dof=dof,
        scale=float(scale),
        cell=apply(cell, theta),
        converged=bool(sol.status > 0),
    )


def synthetic(cell_true, joint, *, ers_nominal=None, wing_configs=(), names=None, sigma=1e-5, rng=None,
              ball_configs=None, source="<synthetic>") -> Measurements:
    """Measurements of a known geometry (tests, ``calibrate --plan`` predictions).

    cell_true: the true geometry. joint: (K, N, 3) m. ball_configs: configurations whose
    ball centres are measured (default: those not in ``wing_configs``). wing_configs:
    configurations where the wing rests on the balls and its points ``ers_nominal`` ((E, 3)
    m in {M}, ``names``) are measured. sigma: 1-sigma per coordinate, m (0 with rng None:
    exact). The wing sits at the rigid fit of the true r_i onto the true ball centres.
    """
    joint = np.asarray(joint, float)
    K, N, _ = joint.shape
    wing_configs = np.asarray(sorted(wing_configs), dtype=int)
    if ball_configs is None:
        ball_configs = [k for k in range(K) if k not in set(wing_configs.tolist())]
    bc = np.repeat(np.asarray(ball_configs, dtype=int), N)
    bp = np.tile(np.arange(N), len(ball_configs))
    E = 0 if ers_nominal is None else len(ers_nominal)
    ec = np.repeat(wing_configs, E)
    en = np.tile(np.arange(E), len(wing_configs))
    p = np.zeros((0, 3)) if E == 0 else np.asarray(ers_nominal, float)[en]
    meas = Measurements(
        names=tuple(cell_true.names), configs=tuple(f"C{k + 1}" for k in range(K)), joint=joint,
        ball_config=bc, ball_pos=bp, ball_xyz=np.zeros((bc.size, 3)), ball_sigma=np.full((bc.size, 3), sigma or 1.0),
        ers_config=ec, ers_names=tuple((names or [f"E{i + 1}" for i in range(E)])[i] for i in en) if E else (),
        ers_nominal=p, ers_xyz=np.zeros((ec.size, 3)), ers_sigma=np.full((ec.size, 3), sigma or 1.0), source=source,
    )
    ball, ers = predict(pack(cell_true.base_origin, cell_true.base_yaw, cell_true.attach), meas)
    if rng is not None and sigma:
        ball = ball + rng.normal(0.0, sigma, ball.shape)
        ers = ers + rng.normal(0.0, sigma, ers.shape)
    return dataclasses.replace(meas, ball_xyz=ball, ers_xyz=ers)
