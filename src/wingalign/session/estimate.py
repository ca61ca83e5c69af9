"""The posture of the wing estimated across the whole session (a Kalman filter).

State: the perturbation of the wing's true posture from the target, ``delta = [x, a]``
(:data:`wingalign.metrology.fit.COVARIANCE_ORDER`: the posture (exp([a]x) R_t, X_t + x),
{F}, m and rad), with mean ``m`` (6,) and covariance ``P`` (6, 6).

- **A measurement** (one fit of one tracker reading) observes delta directly:
  ``z = [X_fit - X_t, log(R_fit R_t^T)]`` with the fit's covariance ``Rm`` (from the
  tracker's stated point sigmas). The update is the textbook one: ``S = P + Rm``,
  ``K = P S^+``, ``m' = m + K (z - m)``, ``P' = (I - K) P (I - K)^T + K Rm K^T``. For a wing
  that has not moved this is, to first order, the joint weighted fit of all the points of
  all its readings (``tests/test_session_estimate.py`` checks it against that fit).
- **A commanded move** planned from the posture ``s`` (delta (6,), the estimate's mean)
  to ``t`` (the target: zero) shifts the wing by ``t - s`` and adds the move's own
  uncertainty ``Q`` (:class:`MoveUncertainty`): ``m' = m + (t - s)``, ``P' = P + Q``.
  Everything known before the move still counts after it.
- **Consistency.** Before an update the normalised innovation squared
  ``NIS = (z - m)^T S^+ (z - m)`` is compared with the chi-square quantile of
  :data:`GATE` at rank(S) degrees of freedom: a measurement that disagrees with the
  prediction (a bumped wing, a moved tracker, a move that did not go as commanded) resets
  the estimate to that measurement alone, and says so.

Arrays SI, {F}.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from wingalign.core.rotations import euler313_to_matrix, rotvec_to_matrix
from wingalign.metrology.stats import perturbation

__all__ = ["MoveUncertainty", "Estimate", "observe", "first", "update", "predict_move", "GATE"]

#: probability of the chi-square quantile above which a measurement is inconsistent with
#: the prediction (a false alarm in 1 of 1000 consistent measurements)
GATE = 0.999


@dataclass(frozen=True)
class MoveUncertainty:
    """The stated 1-sigma error of a commanded correction, per axis of delta.

    position: m, of each position coordinate whatever the move's size (the servo's
    positioning accuracy: the following error left at the end, friction). angle: rad,
    likewise of each small rotation. fraction: of the move's own size, per coordinate (the
    cell's calibration errors: a base yaw off by 0.1 mrad turns a 2 mm move by 0.2 um).
    The defaults hold with margin what the virtual cell does on
    ``cells/paper-2009-limits.toml`` with the default study's calibration errors (0.1 mm,
    0.1 mrad) and spreads: measured with a near-noiseless tracker, 1.8 um, 1.6 um, 0.2 um
    and 0.4, 1.4, 0.8 urad (1 sigma over 40 corrections of about 1 mm; docs/session.md).
    """

    position: float = 3e-6
    angle: float = 3e-6
    fraction: float = 2e-3

    def covariance(self, move) -> np.ndarray:
        """Q (6, 6) of a move ``move`` (6,) delta (m, rad): diagonal, (base + fraction |move_i|)^2."""
        u = np.abs(np.asarray(move, dtype=float))
        base = np.array([self.position] * 3 + [self.angle] * 3)
        return np.diag((base + self.fraction * u) ** 2)

    def to_dict(self) -> dict:
        return {"position": self.position, "angle": self.angle, "fraction": self.fraction}


@dataclass(frozen=True)
class Estimate:
    """mean (6,) delta of the posture from the target; covariance (6, 6); made_of: what
    went into it since it was last started afresh (labels such as "measurement 3", "move
    1"); still: measurements since the last move (of the same still wing); nis, dof: the
    last consistency test (None for a first measurement); reset: that test failed and the
    estimate is the last measurement alone."""

    mean: np.ndarray
    covariance: np.ndarray
    made_of: tuple = ()
    still: int = 0
    nis: float | None = None
    dof: int | None = None
    reset: bool = False
    notes: tuple = field(default=())

    def posture(self, target):
        """(R (3, 3), X (3,) m) of the estimated posture; target (6,) (m, rad, Euler 313)."""
        target = np.asarray(target, dtype=float)
        return rotvec_to_matrix(self.mean[3:]) @ euler313_to_matrix(target[3:]), target[:3] + self.mean[:3]

    def to_dict(self) -> dict:
        return {"mean": self.mean.tolist(), "covariance": self.covariance.tolist(), "made_of": list(self.made_of),
                "still": self.still, "nis": self.nis, "dof": self.dof, "reset": self.reset, "notes": list(self.notes)}


def observe(fit, target):
    """(z (6,), Rm (6, 6)): what the fit ``fit`` says of delta, and its covariance."""
    target = np.asarray(target, dtype=float)
    z = perturbation(fit.R, fit.X, euler313_to_matrix(target[3:]), target[:3])
    C = np.asarray(fit.covariance, dtype=float)
    return z, 0.5 * (C + C.T)


def first(fit, target, label: str) -> Estimate:
    """The estimate of one measurement alone."""
    z, C = observe(fit, target)
    return Estimate(mean=z, covariance=C, made_of=(label,), still=1)


def update(prior: Estimate, fit, target, label: str, *, gate: float = GATE) -> Estimate:
    """The prior joined with the measurement ``fit`` (see the module text); a measurement
    inconsistent with the prior (NIS above the chi-square quantile ``gate``) replaces it."""
    from scipy.stats import chi2

    z, Rm = observe(fit, target)
    P, m = prior.covariance, prior.mean
    S = P + Rm
    Si = np.linalg.pinv(S, hermitian=True, rcond=1e-12)
    r = z - m
    nis = float(r @ Si @ r)
    dof = int(np.linalg.matrix_rank(S, hermitian=True, rtol=1e-12))
    if dof and nis > chi2.ppf(gate, dof):
        note = (f"{label} disagrees with the estimate carried so far (normalised innovation {nis:.1f} > "
                f"{chi2.ppf(gate, dof):.1f}, the chi-square {gate:g} quantile at {dof} degrees of freedom): "
                "the wing or the tracker moved; the estimate starts again from this measurement alone")
        return Estimate(mean=z, covariance=Rm, made_of=(label,), still=1, nis=nis, dof=dof, reset=True, notes=(note,))
    K = P @ Si
    I_K = np.eye(6) - K
    Pn = I_K @ P @ I_K.T + K @ Rm @ K.T
    return Estimate(mean=m + K @ r, covariance=0.5 * (Pn + Pn.T), made_of=prior.made_of + (label,), still=prior.still + 1,
                    nis=nis, dof=dof)


def predict_move(est: Estimate, start, end, uncertainty: MoveUncertainty, label: str) -> Estimate:
    """The estimate after a move commanded from ``start`` to ``end`` ((6,) delta each, from
    the target: the plan's start posture and its target as perturbations)."""
    start, end = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    Q = uncertainty.covariance(end - start)
    return Estimate(mean=est.mean + (end - start), covariance=est.covariance + Q, made_of=est.made_of + (label,), still=0)
