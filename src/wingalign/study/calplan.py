"""Joint configurations that make the calibration well conditioned (``calibrate --plan``).

Candidates, all within the strokes:

* *ball* configurations (the wing off, each ball centre measured): the corners of each
  axis' range and uniform draws inside it, the same draw for every positioner;
* *wing* configurations (the wing on the balls, its reference points measured): the
  nominal inverse kinematics of postures drawn about the move's target within
  ``shift`` (m) and ``tilt`` (rad), kept only when every axis stays in its stroke.

Greedy D-optimal choice: starting from nothing, add the candidate that most increases
log det(I + eps D^2) of the information matrix I = J^T J of the whitened measurement
Jacobian (the model of :mod:`wingalign.study.calibration`, tracker sigma as given; eps a
tiny ridge so that the always-unidentifiable directions do not stall the criterion).
The result gives the predicted sigma of every parameter and what stays unidentified.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.kinematics import joint_positions
from wingalign.model.errors import InputError
from wingalign.study import calibration as cal

__all__ = ["CalibrationPlan", "joint_ranges", "plan"]


@dataclass(frozen=True)
class CalibrationPlan:
    """Chosen configurations.

    joint: (K, N, 3) m. kind: K strings "ball" or "wing". posture: (K, 6) the nominal
    posture of a wing configuration (NaN rows for ball ones). sigma: (7N,) predicted
    1-sigma (NaN: unidentified). identified: (7N,) bool. labels: parameter labels.
    singular: relative singular values. ranges: (N, 3, 2) the joint ranges used, m.
    range_source: "stroke" or "span".
    """

    joint: np.ndarray
    kind: tuple
    posture: np.ndarray
    sigma: np.ndarray
    identified: np.ndarray
    labels: list
    singular: np.ndarray
    ranges: np.ndarray
    range_source: str


def joint_ranges(cell, span: float | None = None):
    """(N, 3, 2) joint ranges, m: the strokes, or the move target's joints +- span / 2 where
    a stroke is missing (span None: an error naming the positioner)."""
    st = np.array(cell.limits.stroke, dtype=float)
    missing = np.isnan(st).any(axis=-1)
    if missing.any():
        if span is None:
            i, k = np.argwhere(missing)[0]
            raise InputError(f"{cell.source}: positioner[{i}] ({cell.names[i]}) has no stroke for axis {'xyz'[k]}: "
                             "give the strokes in the cell file or --span (a range about the move target's joints)")
        if not span > 0:
            raise InputError(f"--span = {span!r}: must be a positive length")
        home = joint_positions(cell, cell.move.target)
        st = np.where(missing[..., None], np.stack([home - span / 2, home + span / 2], -1), st)
    return st, ("span" if missing.any() else "stroke")


def _ball_candidates(ranges, count, rng):
    lo, hi = ranges[..., 0], ranges[..., 1]
    corners = np.array([[a, b, c] for a in (0, 1) for b in (0, 1) for c in (0, 1)], dtype=float)
    u = np.concatenate([corners, rng.random((count, 3)), [[0.5, 0.5, 0.5]]])
    return lo[None] + u[:, None, :] * (hi - lo)[None]  # (C, N, 3), same fraction per positioner


def _wing_candidates(cell, ranges, count, shift, tilt, rng):
    d = rng.uniform(-1, 1, (count, 6)) * np.array([shift] * 3 + [tilt] * 3)
    U = np.asarray(cell.move.target, float)[None] + np.concatenate([np.zeros((1, 6)), d])
    J = joint_positions(cell, U)
    ok = ((J >= ranges[None, ..., 0]) & (J <= ranges[None, ..., 1])).all(axis=(1, 2))
    return J[ok], U[ok]


def plan(cell, *, configs: int = 12, ball: bool = True, wing_points=None, sigma: float = 1e-5,
         span: float | None = None, shift: float = 0.05, tilt: float = 0.03, candidates: int = 400, seed: int = 0) -> CalibrationPlan:
    """Choose ``configs`` configurations (ball ones if ``ball``, wing ones if the wing's
    reference points ``wing_points`` ((E, 3) m in {M}) are given). sigma: tracker 1-sigma
    per coordinate, m. span, shift, tilt: see :func:`joint_ranges` and the module text."""
    if configs < 1:
        raise InputError(f"--configs = {configs}: must be at least 1")
    if not ball and wing_points is None:
        raise InputError("calibrate --plan: nothing to plan (no ball configurations and no wing points)")
    rng = np.random.default_rng(seed)
    ranges, source = joint_ranges(cell, span)
    joints, kinds, postures = [], [], []
    if ball:
        jb = _ball_candidates(ranges, candidates, rng)
        joints.append(jb)
        kinds += ["ball"] * len(jb)
        postures.append(np.full((len(jb), 6), np.nan))
    if wing_points is not None:
        jw, uw = _wing_candidates(cell, ranges, candidates, shift, tilt, rng)
        if len(jw) == 0:
            from wingalign.model.display import format_angle, format_mm

            raise InputError(f"calibrate --plan: no posture within shift {format_mm(shift)}, tilt {format_angle(tilt)} of the move target "
                             "keeps every axis in its stroke")
        joints.append(jw)
        kinds += ["wing"] * len(jw)
        postures.append(uw)
    J_all = np.concatenate(joints)
    U_all = np.concatenate(postures)
    kinds = np.array(kinds)
    blocks = _information_blocks(cell, J_all, kinds, wing_points, sigma)
    chosen = _greedy(blocks, configs)
    K = [int(c) for c in chosen]
    meas = _design(cell, J_all[K], kinds[K], wing_points, sigma)
    Jac = cal._jacobian(cal.pack(cell.base_origin, cell.base_yaw, cell.attach), meas)
    ident = cal.identifiability(Jac)
    return CalibrationPlan(
        joint=J_all[K], kind=tuple(kinds[K]), posture=U_all[K], sigma=np.where(ident.identified, np.sqrt(np.diag(ident.cov)), np.nan),
        identified=ident.identified, labels=cal.parameter_labels(cell.names), singular=ident.singular, ranges=ranges, range_source=source,
    )


def _design(cell, joint, kinds, wing_points, sigma):
    wing = [k for k, kd in enumerate(kinds) if kd == "wing"]
    return cal.synthetic(cell, joint, ers_nominal=wing_points, wing_configs=wing, sigma=sigma, rng=None)


def _information_blocks(cell, joint, kinds, wing_points, sigma):
    """(C, P, P) information matrix J_c^T J_c of each candidate alone."""
    meas = _design(cell, joint, kinds, wing_points, sigma)
    J = cal._jacobian(cal.pack(cell.base_origin, cell.base_yaw, cell.attach), meas)
    row_cfg = np.concatenate([np.repeat(meas.ball_config, 3), np.repeat(meas.ers_config, 3)])
    P = J.shape[1]
    out = np.zeros((len(joint), P, P))
    np.add.at(out, row_cfg, J[:, :, None] * J[:, None, :])
    return out


def _greedy(blocks, count):
    C, P, _ = blocks.shape
    D2 = np.maximum(np.einsum("cii->i", blocks) / C, 1e-30)
    info = 1e-9 * np.diag(D2)
    chosen = []
    for _ in range(min(count, C)):
        best, score = None, -np.inf
        for c in range(C):
            if c in chosen:
                continue
            s = np.linalg.slogdet(info + blocks[c])[1]
            if s > score:
                best, score = c, s
        chosen.append(best)
        info = info + blocks[best]
    return chosen
