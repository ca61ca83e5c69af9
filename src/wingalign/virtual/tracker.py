"""A virtual laser tracker: the wing's target points, measured with a tracker's noise.

The noise follows an ASME B89.4.19-style specification: a maximum permissible error
``MPE = mpe_constant + mpe_per_metre * range`` (15 um + 6 um/m by default), range being
the distance from the tracker station to the point. We treat the MPE as 2 sigma of each
coordinate, isotropic (a simplification: a real tracker's distance meter is better than
its angle encoders), and write that sigma into the point file so the fit weighs each
point by it. Each point is lost independently with probability ``dropout`` (a beam
break); a lost point is absent from the result.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import euler313_to_matrix
from wingalign.metrology.pointfile import PointSet, write_points
from wingalign.model.errors import InputError

__all__ = ["TrackerSpec", "VirtualTracker", "points_in_cell"]


@dataclass(frozen=True)
class TrackerSpec:
    """station: (3,) tracker position in the cell frame {F}, m. mpe_constant: m.
    mpe_per_metre: m per m of range. dropout: probability that a point is lost, in [0, 1).
    The measured points are reported in {F} (the tracker registered to the cell)."""

    station: tuple = (0.0, -6.0, 1.5)
    mpe_constant: float = 15e-6
    mpe_per_metre: float = 6e-6
    dropout: float = 0.0
    #: 1-sigma, K, of the part-temperature probe the tracker software reads (a contact
    #: probe on aluminium: a few tenths of a kelvin, the wing's own gradients included)
    thermometer_sigma: float = 0.2

    def __post_init__(self):
        st = np.asarray(self.station, dtype=float)
        if st.shape != (3,) or not np.isfinite(st).all():
            raise InputError(f"tracker station = {self.station!r}: expected three finite coordinates (m)")
        for nm in ("mpe_constant", "mpe_per_metre"):
            v = getattr(self, nm)
            if not (np.isfinite(v) and v >= 0):
                raise InputError(f"tracker {nm} = {v!r} must be finite and >= 0")
        if not (np.isfinite(self.thermometer_sigma) and self.thermometer_sigma >= 0):
            raise InputError(f"tracker thermometer_sigma = {self.thermometer_sigma!r} must be finite and >= 0")
        if not (0.0 <= self.dropout < 1.0):
            raise InputError(f"tracker dropout = {self.dropout!r} must be in [0, 1)")

    def sigma(self, points_F) -> np.ndarray:
        """1-sigma per coordinate of points (K, 3) m in {F}: MPE / 2, (K,) m."""
        rng_m = np.linalg.norm(np.asarray(points_F, dtype=float) - np.asarray(self.station, dtype=float), axis=-1)
        return 0.5 * (self.mpe_constant + self.mpe_per_metre * rng_m)


def points_in_cell(points_M, posture) -> np.ndarray:
    """Points (K, 3) m of the wing frame {M} carried by ``posture`` (6,) (m, rad, Euler 313)
    into the cell frame {F}: X + R p, (K, 3) m."""
    U = np.asarray(posture, dtype=float)
    R = euler313_to_matrix(U[3:6])
    return np.asarray(points_M, dtype=float) @ R.T + U[:3]


class VirtualTracker:
    """A tracker of :class:`TrackerSpec` drawing its noise from ``rng`` (numpy Generator)."""

    def __init__(self, spec: TrackerSpec | None = None, rng: np.random.Generator | None = None):
        self.spec = TrackerSpec() if spec is None else spec
        self.rng = np.random.default_rng(0) if rng is None else rng

    def measure(self, names, points_M, posture, *, source: str = "<virtual tracker>") -> PointSet:
        """Measure the points ``points_M`` (K, 3) m in {M}, named ``names`` (K), on a wing at
        ``posture`` (6,). Returns a :class:`PointSet` in {F} (m) with per-axis sigmas (m);
        lost points are absent. The noise and the losses are drawn for every point (lost
        ones too), so a seed gives the same noise on a point whatever the dropout."""
        names = tuple(str(n) for n in names)
        P = np.atleast_2d(np.asarray(points_M, dtype=float))
        if P.shape != (len(names), 3):
            raise InputError(f"tracker: {len(names)} names for points of shape {P.shape}; expected ({len(names)}, 3)")
        true_F = points_in_cell(P, posture)
        sig = self.spec.sigma(true_F)
        noise = self.rng.standard_normal(true_F.shape) * sig[:, None]
        kept = self.rng.random(len(names)) >= self.spec.dropout
        idx = np.flatnonzero(kept)
        return PointSet(
            names=tuple(names[k] for k in idx),
            xyz=(true_F + noise)[idx],
            sigma=np.repeat(sig[idx, None], 3, axis=1),
            lines=tuple(range(2, 2 + len(idx))),
            source=source,
            unit="m",
        )

    def measure_set(self, nominal: PointSet, posture, *, scale: float = 1.0, part_temperature: float | None = None,
                    thermometer: np.random.Generator | None = None) -> PointSet:
        """:meth:`measure` of a nominal point file's points ({M}, m) on a wing grown by
        ``scale`` (a warm wing: its points are ``scale * P``). part_temperature: the wing's
        true temperature, K; the set then reports it as the probe reads it, with the
        spec's ``thermometer_sigma`` (drawn from ``thermometer``, its own stream)."""
        from dataclasses import replace

        ps = self.measure(nominal.names, float(scale) * nominal.xyz, posture)
        if part_temperature is None:
            return ps
        rng = thermometer if thermometer is not None else self.rng
        return replace(ps, part_temperature=float(part_temperature) + float(rng.standard_normal()) * self.spec.thermometer_sigma)

    @staticmethod
    def write(path, points: PointSet, unit: str = "mm", *, comment: str | None = None):
        """Write a measurement as a point file ``read_points(path, unit)`` reads."""
        return write_points(path, points, unit, comment=comment)
