"""Statistical process control of a series: the individuals chart and the Western
Electric rules (pure numpy; no I/O).

The individuals (X) chart of values x_1..x_n (one per session, in time order):

    MR_i   = |x_i - x_{i-1}|              (i = 2..n, the moving ranges of two)
    MR-bar = mean(MR_i)
    sigma  = MR-bar / d2,   d2 = 1.128    (the bias constant of a range of two)
    CL = mean(x),  UCL = CL + 2.66 MR-bar,  LCL = CL - 2.66 MR-bar   (2.66 = 3 / d2)

Montgomery, *Introduction to Statistical Quality Control*, the chart for individual
measurements; the Western Electric *Statistical Quality Control Handbook* (1956) for
the rules. A point is flagged by a rule when it completes the pattern (the last point
of the window), on one side of the centre line:

1. one point beyond 3 sigma;
2. two of three consecutive points beyond 2 sigma on the same side;
3. four of five consecutive points beyond 1 sigma on the same side;
4. eight consecutive points on the same side of the centre line.

"Beyond" is strict (a point exactly on a limit is not beyond it): a series with no
spread (sigma 0) breaks no rule.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["D2", "E2", "Individuals", "individuals", "western_electric", "RULES"]

D2 = 1.128  # the mean range of two normal values, in sigma
E2 = 2.66   # 3 / D2, the moving-range multiplier of the individuals chart's limits

#: rule number -> (window, how many in it, zone in sigma): beyond ``zone`` sigma on one side
RULES = {1: (1, 1, 3.0), 2: (3, 2, 2.0), 3: (5, 4, 1.0), 4: (8, 8, 0.0)}
RULE_TEXT = {1: "one point beyond 3 sigma", 2: "2 of 3 beyond 2 sigma on one side",
             3: "4 of 5 beyond 1 sigma on one side", 4: "8 in a row on one side of the centre line"}


@dataclass(frozen=True)
class Individuals:
    """The individuals chart of a series.

    values: (n,) the series (any unit; the limits are in the same). moving_ranges:
    (n-1,). center: mean; mr_bar: mean moving range; sigma: mr_bar / D2; ucl, lcl:
    center +- E2 mr_bar (None when n < 2: no moving range). flags: per point, the
    tuple of the Western Electric rules it breaks (empty when none).
    """

    values: np.ndarray
    moving_ranges: np.ndarray
    center: float | None
    mr_bar: float | None
    sigma: float | None
    ucl: float | None
    lcl: float | None
    flags: tuple

    def limits(self) -> dict:
        return {"center": self.center, "ucl": self.ucl, "lcl": self.lcl}


def individuals(values) -> Individuals:
    """The individuals chart of ``values`` (n,), finite, in time order (ValueError else)."""
    x = np.asarray(values, dtype=float).reshape(-1)
    if not np.all(np.isfinite(x)):
        raise ValueError("the series has a value that is not a finite number")
    n = x.size
    mr = np.abs(np.diff(x))
    if n == 0:
        return Individuals(x, mr, None, None, None, None, None, ())
    center = float(np.mean(x))
    if n < 2:
        return Individuals(x, mr, center, None, None, None, None, ((),))
    mr_bar = float(np.mean(mr))
    sigma = mr_bar / D2
    flags = western_electric(x, center, sigma)
    return Individuals(x, mr, center, mr_bar, sigma, center + E2 * mr_bar, center - E2 * mr_bar, flags)


def western_electric(values, center: float, sigma: float) -> tuple:
    """Per point of ``values`` (n,), the tuple of rules (1-4, :data:`RULES`) it breaks
    against the centre line ``center`` and ``sigma`` (>= 0)."""
    x = np.asarray(values, dtype=float).reshape(-1)
    z = (x - center) / sigma if sigma > 0 else np.zeros_like(x)
    out = [[] for _ in x]
    for rule, (window, need, zone) in RULES.items():
        for side in (1.0, -1.0):
            beyond = side * z > zone
            for i in range(window - 1, x.size):
                if beyond[i] and int(np.count_nonzero(beyond[i - window + 1:i + 1])) >= need:
                    if rule not in out[i]:
                        out[i].append(rule)
    return tuple(tuple(sorted(f)) for f in out)
