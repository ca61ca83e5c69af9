"""The true geometry of a virtual cell: the cell file's, with calibration errors drawn.

A real cell is never exactly its drawing: each positioner's base origin b_i and yaw
gamma_i, and each ball centre r_i (the end-effector centre in the wing frame {M}) differ
from the cell file by what the calibration left. :func:`true_cell` draws those errors
from stated sigmas (normal, independent per coordinate), reproducibly from a numpy
``Generator``. Zero sigmas give the cell file's geometry exactly.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wingalign.model.errors import InputError
from wingalign.model.units import UnitError, angle_value, to_si

__all__ = ["CalibrationErrors", "parse_calibration_errors", "true_cell", "geometry_deviation"]


@dataclass(frozen=True)
class CalibrationErrors:
    """Sigmas of the true geometry about the cell file's.

    position: m, 1-sigma of each coordinate of each base origin b_i ({F}) and of each ball
    centre r_i ({M}). angle: rad, 1-sigma of each base yaw gamma_i.
    """

    position: float = 0.0
    angle: float = 0.0

    def __post_init__(self):
        for nm in ("position", "angle"):
            v = getattr(self, nm)
            if not (np.isfinite(v) and v >= 0):
                raise InputError(f"calibration errors: {nm} = {v!r} must be a finite sigma >= 0")

    @property
    def zero(self) -> bool:
        return self.position == 0 and self.angle == 0


def true_cell(cell, errors: CalibrationErrors, rng: np.random.Generator):
    """The cell with drawn calibration errors (a new :class:`~wingalign.model.cell.Cell`).

    Draws, in this order: base origins (N, 3) and ball centres (N, 3) with sigma
    ``errors.position`` (m), base yaws (N,) with sigma ``errors.angle`` (rad). The wing's
    mass properties, the drives, the limits and the move are the cell file's. The draw
    is made even when a sigma is 0, so that a seed gives the same errors whatever the
    other sigma is. The name gets a " (true)" suffix when anything changed.
    """
    N = cell.n
    d_origin = rng.standard_normal((N, 3)) * errors.position
    d_attach = rng.standard_normal((N, 3)) * errors.position
    d_yaw = rng.standard_normal(N) * errors.angle
    if errors.zero:
        return cell
    return cell.replace(
        base_origin=cell.base_origin + d_origin,
        attach=cell.attach + d_attach,
        base_yaw=cell.base_yaw + d_yaw,
        name=f"{cell.name} (true)",
    )


def warm_wing(cell, scale: float):
    """The cell with its wing grown by ``scale`` about the wing frame's origin {M}
    (metrology.thermal.thermal_scale: a wing warmer than the 20 degC of its drawing): the
    ball centres and the centre of mass scaled by it, the inertia by its square. The
    positioners (on the floor) are unchanged. ``scale`` 1: the cell itself."""
    if scale == 1.0:
        return cell
    s = float(scale)
    return cell.replace(attach=cell.attach * s, com=cell.com * s, inertia=cell.inertia * s * s, name=f"{cell.name} (warm)")


def geometry_deviation(nominal, true) -> dict:
    """What :func:`true_cell` changed, SI: per positioner the base-origin, ball-centre (m)
    and yaw (rad) deviations, and the largest of each."""
    do = true.base_origin - nominal.base_origin
    da = true.attach - nominal.attach
    dy = true.base_yaw - nominal.base_yaw
    return {
        "positioners": {nm: {"base_origin_m": do[i], "ball_centre_m": da[i], "base_yaw_rad": float(dy[i])} for i, nm in enumerate(nominal.names)},
        "max_base_origin_m": float(np.abs(do).max()),
        "max_ball_centre_m": float(np.abs(da).max()),
        "max_base_yaw_rad": float(np.abs(dy).max()),
    }


def parse_calibration_errors(text: str | None) -> CalibrationErrors:
    """``"0.2mm,0.002deg"`` (position sigma, angle sigma; units required) -> CalibrationErrors."""
    if not text:
        return CalibrationErrors()
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 2:
        raise InputError(f"--errors {text!r}: expected two sigmas POSITION,ANGLE with units, e.g. 0.2mm,0.002deg")
    try:
        return CalibrationErrors(position=to_si(parts[0], "length"), angle=angle_value(parts[1]))  # a bare angle: both readings
    except UnitError as exc:
        raise InputError(f"--errors {text!r}: {exc}") from None
