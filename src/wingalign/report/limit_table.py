"""The report's table of sampled peaks against the cell's limits (display units).

What breaks a limit is the checks' definition (:mod:`wingalign.check.limits`), not this
module's: the rows carry the check's verdict beside the displayed peak and margin.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from wingalign.model.display import DISPLAY_UNITS

__all__ = ["LimitRow", "limit_rows", "LIMITED"]

#: quantity -> (Run attribute, cell limit, display unit, factor SI -> display): model.display's units
LIMITED = {q: (attr, lim, *DISPLAY_UNITS[si]) for q, (attr, lim, si) in {
    "speed": ("velocity", "max_speed", "m/s"),
    "accel": ("acceleration", "max_accel", "m/s^2"),
    "force": ("force", "max_force", "N"),
    "torque": ("torque", "max_torque", "N*m"),
}.items()}


@dataclass(frozen=True)
class LimitRow:
    """One axis and quantity: the sampled peak against the cell's limit (display units).

    value: peak |x| (or for stroke, the joint range [min, max]). limit: the limit (or
    [lo, hi]); None where the cell sets none. margin: (limit - peak) / limit in % (for
    stroke, the least distance to an end of the stroke, mm; negative beyond it).
    """

    positioner: str
    axis: str
    quantity: str
    unit: str
    value: object
    time: float | None
    limit: object = None
    margin: float | None = None
    broken: bool = False
    extra: dict = field(default_factory=dict)


def limit_rows(run) -> list[LimitRow]:
    """Sampled peaks of every axis against the cell's limits (stroke, speed, accel, force, torque).

    ``broken`` is the checks' verdict on the samples (:func:`wingalign.check.limits.broken`
    of the margins :func:`~wingalign.check.limits.run_margins` gives), so that the table
    and the check never disagree on what breaks a limit; value and margin are for display.
    """
    from wingalign.check.limits import broken, run_margins

    cell, t = run.cell, run.t
    series = run_margins(run)

    def worst(*names):  # least margin over the samples, (N, 3); +inf where unchecked
        ms = [np.where(np.isnan(series[n][2]), np.inf, series[n][2]).min(axis=0) for n in names if n in series]
        return np.minimum.reduce(ms) if ms else np.full((cell.n, 3), np.inf)

    stroke_m = worst("stroke_hi", "stroke_lo")
    rows = []
    lo_j, hi_j = run.joint.min(0), run.joint.max(0)
    st = cell.limits.stroke
    for i, name in enumerate(cell.names):
        for k, ax in enumerate("xyz"):
            s_lo, s_hi = st[i, k]
            if np.isfinite(s_lo) and np.isfinite(s_hi):
                m = min(s_hi - hi_j[i, k], lo_j[i, k] - s_lo) * 1e3
                kt = int(np.argmax(run.joint[:, i, k])) if s_hi - hi_j[i, k] < lo_j[i, k] - s_lo else int(np.argmin(run.joint[:, i, k]))
                rows.append(LimitRow(name, ax, "stroke", "mm", (lo_j[i, k] * 1e3, hi_j[i, k] * 1e3), float(t[kt]), (s_lo * 1e3, s_hi * 1e3), m,
                                         bool(broken(stroke_m[i, k]))))
            else:
                rows.append(LimitRow(name, ax, "stroke", "mm", (lo_j[i, k] * 1e3, hi_j[i, k] * 1e3), None))
            for q, (attr, lim, unit, f) in LIMITED.items():
                a = np.abs(getattr(run, attr)[:, i, k])
                kt = int(np.argmax(np.where(np.isnan(a), -np.inf, a)))  # NaN: a sample without admissible forces
                peak = float(a[kt]) * f
                L = float(getattr(cell.limits, lim)[i, k]) * f
                if np.isfinite(L):
                    rows.append(LimitRow(name, ax, q, unit, peak, float(t[kt]), L, 100.0 * (L - peak) / L, bool(broken(worst(q)[i, k]))))
                else:
                    rows.append(LimitRow(name, ax, q, unit, peak, float(t[kt])))
    return rows
