"""The part the wing joins, in the virtual cell: placed at its nominal with its own error,
optionally drifting between measurements, measured by the cell's virtual tracker.

The mating part's true posture at its n-th measurement (n = 0, 1, ...) is its nominal
posture (R_n, X_n) with the error e = [t, r] (translation in {F}, m; rotation vector
about {F}'s axes, rad) and n times the drift per measurement q = [t_q, r_q]:

    R = exp([r + n r_q]x) R_n,     X = X_n + t + n t_q

(the perturbation convention of :data:`wingalign.metrology.fit.COVARIANCE_ORDER`). Its
points ({J}) are read by the same :class:`~wingalign.virtual.tracker.VirtualTracker` as
the wing's (the same noise model and random stream: nothing of the tracker changes).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from wingalign.core.rotations import euler313_to_matrix, matrix_to_euler313, rotvec_to_matrix
from wingalign.metrology.pointfile import PointSet
from wingalign.model.errors import InputError

__all__ = ["MatingPart"]


def _six(v, what: str) -> np.ndarray:
    a = np.zeros(6) if v is None else np.asarray(v, dtype=float)
    if a.shape != (6,) or not np.isfinite(a).all():
        raise InputError(f"mating part {what} = {v!r}: expected 6 finite numbers (translation m, then a rotation vector rad)")
    return a


@dataclass
class MatingPart:
    """names: its point names; points: (K, 3) m in {J}; nominal: (6,) its nominal posture
    in {F} (m, rad, Euler 313); error: (6,) [t (m), r (rad)]; drift: (6,) the same per
    measurement. measurements: how many times it was measured."""

    names: tuple
    points: np.ndarray
    nominal: np.ndarray
    error: np.ndarray = field(default_factory=lambda: np.zeros(6))
    drift: np.ndarray = field(default_factory=lambda: np.zeros(6))
    measurements: int = 0

    def __post_init__(self):
        self.nominal = _six(self.nominal, "nominal posture")
        self.error = _six(self.error, "error")
        self.drift = _six(self.drift, "drift")
        self.points = np.asarray(self.points, dtype=float).reshape(len(self.names), 3)

    def pose(self, n: int | None = None):
        """(R (3, 3), X (3,) m): the true posture at measurement ``n`` (default the next)."""
        n = self.measurements if n is None else int(n)
        e = self.error + n * self.drift
        R = rotvec_to_matrix(e[3:]) @ euler313_to_matrix(self.nominal[3:])
        return R, self.nominal[:3] + e[:3]

    def posture(self, n: int | None = None) -> np.ndarray:
        """(6,) the true posture at measurement ``n`` (m, rad, Euler 313 nearest the nominal's)."""
        R, X = self.pose(n)
        return np.concatenate([X, matrix_to_euler313(R, reference=self.nominal[3:])])

    def measure(self, tracker) -> PointSet:
        """The tracker's reading of the points now ({F}, m, with sigmas); then it drifts."""
        ps = tracker.measure(self.names, self.points, self.posture())
        self.measurements += 1
        return ps
