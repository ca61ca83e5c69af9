"""The value range of a plot with limit lines: readable for the data, honest about the limits.

A plot whose range spans its limits makes a small move a flat line (a 7 mm correction on a
stroke of +-500 mm); a plot cut to its data hides how far the limits are. The rule here,
one home for the station's live panel and the plan's per-axis plots: the range is the
data's own span (padded 10 %, at least ``floor``), widened to take in every limit lying
within ``NEAR`` data spans of the data (so a limit that is close is drawn where it is);
a limit farther out is off the scale and is written at the plot's edge in words with its
value and an arrow (never dropped silently).
"""
from __future__ import annotations

import math

__all__ = ["readable_range", "off_scale_note", "NEAR"]

#: a limit within this many spans of the data is brought into the range
NEAR = 1.0


def readable_range(vmin: float, vmax: float, limits, *, floor: float, near: float = NEAR) -> tuple[list, list]:
    """([lo, hi] the plot's range, [the limits outside it]) for values in [vmin, vmax]
    (NaN: no data: the range is centred on 0) and ``limits`` (an iterable of values,
    NaN/None: none), in the plot's unit; ``floor``: the least half-height of the range."""
    lims = [float(v) for v in limits if v is not None and math.isfinite(float(v))]
    if not (math.isfinite(vmin) and math.isfinite(vmax)):
        vmin = vmax = 0.0
    span = max(vmax - vmin, 2.0 * floor)
    mid = 0.5 * (vmin + vmax)
    lo, hi = min(vmin, mid - floor), max(vmax, mid + floor)
    reach = near * span
    for v in lims:
        if lo - reach <= v < lo:
            lo = v
        elif hi < v <= hi + reach:
            hi = v
    pad = 0.1 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    return [lo, hi], [v for v in lims if not lo <= v <= hi]


def off_scale_note(value: float, rng, what: str, unit: str, digits: int = 0) -> str:
    """The words at the plot's edge for a limit off its scale: "↑ upper stroke limit at +412 mm"."""
    arrow = "↑" if value > rng[1] else "↓"
    return f"{arrow} {what} at {value:+.{digits}f} {unit} (off the scale)"
