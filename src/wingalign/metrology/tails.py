"""Tail probabilities of the outlier test: chi-square, F and the normal quantile.

The outlier scores (:func:`wingalign.metrology.stats.outlier_scores`) need three
functions that scipy.special has (``chdtrc``, ``fdtrc``, ``ndtri``); importing
scipy.special costs a command about 0.15 s of CPU (its array-API layer loads numpy.testing,
numpy.f2py and numpy.random), more than the whole fit. These are the textbook forms, for the
degrees of freedom the test uses (integers), computed in the tail directly so that a
10-sigma outlier keeps its digits. ``tests/test_tails.py`` checks them against scipy.special
over the whole range the test uses.

* ``chi2_sf(r, x)`` = P(chi2_r > x) = Q(r/2, x/2), r = 0, 1, 2, ... by the recurrence
  Q(s + 1, y) = Q(s, y) + y^s e^-y / Gamma(s + 1) from Q(1/2, y) = erfc(sqrt y) and
  Q(1, y) = e^-y (Abramowitz & Stegun 6.5.21 with 26.4).
* ``f_sf(d1, d2, f)`` = P(F(d1, d2) > f) = I_x(d2/2, d1/2), x = d2 / (d2 + d1 f): the
  regularized incomplete beta function by its continued fraction (A&S 26.5.8, evaluated
  with Lentz's method), on the side of the symmetry I_x(a, b) = 1 - I_1-x(b, a) where
  it converges fast.
* ``norm_isf(p)`` = the z with P(Z > z) = p: :meth:`statistics.NormalDist.inv_cdf`
  (Wichura's AS 241, full precision down to p = 1e-300).
"""
from __future__ import annotations

import math
from statistics import NormalDist

import numpy as np

__all__ = ["chi2_sf", "f_sf", "betainc", "norm_isf"]

_EPS = 1e-16
_TINY = 1e-300
_MAX_TERMS = 2000


_erfc = np.vectorize(math.erfc, otypes=[float])
_lgamma = np.vectorize(math.lgamma, otypes=[float])


def chi2_sf(r, x):
    """P(chi2_r > x) for integer degrees of freedom r >= 0 (1 where r = 0). Broadcasts; (...) arrays."""
    r = np.asarray(r)
    y = np.maximum(np.asarray(x, dtype=float), 0.0) / 2.0
    r, y = np.broadcast_arrays(r, y)
    if r.size and (np.any(r < 0) or np.any(r != np.round(r))):
        raise ValueError("chi2_sf: the degrees of freedom must be integers >= 0")
    odd = r % 2 == 1
    e = np.exp(-y)
    q = np.where(odd, _erfc(np.sqrt(y)) if y.size else y, e)
    s = np.where(odd, 0.5, 1.0)
    term = np.where(odd, np.sqrt(y / math.pi) * 2.0, y) * e  # y^s e^-y / Gamma(s + 1) for s = 1/2 or 1
    # q holds Q(s, y) with s = 1/2 or 1; step s -> s + 1 until s = r / 2
    top = int(r.max()) if r.size else 0
    for _ in range(top // 2):
        step = s < r / 2.0
        q = np.where(step, q + term, q)
        s = np.where(step, s + 1.0, s)
        term = np.where(step, term * y / s, term)
    return np.where(r == 0, 1.0, np.minimum(q, 1.0))


def _betacf(a, b, x):
    """The continued fraction of I_x(a, b) (A&S 26.5.8) by Lentz's method; arrays, x < (a + 1) / (a + b + 2)."""
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c = np.ones_like(x)
    d = 1.0 - qab * x / qap
    d = np.where(np.abs(d) < _TINY, _TINY, d)
    d = 1.0 / d
    h = d.copy()
    done = np.zeros(x.shape, bool)
    for m in range(1, _MAX_TERMS + 1):
        m2 = 2 * m
        for aa in (m * (b - m) * x / ((qam + m2) * (a + m2)), -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))):
            d = 1.0 + aa * d
            d = np.where(np.abs(d) < _TINY, _TINY, d)
            c = 1.0 + aa / c
            c = np.where(np.abs(c) < _TINY, _TINY, c)
            d = 1.0 / d
            delta = d * c
            h = np.where(done, h, h * delta)
        done |= np.abs(delta - 1.0) < _EPS
        if done.all():
            break
    return h


def _lbeta(a, b):
    return _lgamma(a) + _lgamma(b) - _lgamma(a + b)


def betainc(a, b, x, xc=None):
    """The regularized incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1. Broadcasts.

    xc: 1 - x when the caller has it to more digits than ``1 - x`` (near x = 1)."""
    xc = 1.0 - np.asarray(x, float) if xc is None else xc
    a, b, x, xc = np.broadcast_arrays(np.asarray(a, float), np.asarray(b, float), np.asarray(x, float), np.asarray(xc, float))
    out = np.where(x <= 0.0, 0.0, 1.0)
    inner = (x > 0.0) & (xc > 0.0)
    if not inner.any():
        return out
    a, b, x, xc = a[inner], b[inner], x[inner], xc[inner]
    flip = x > (a + 1.0) / (a + b + 2.0)  # the fraction converges fast below this point
    aa, bb, xx, xxc = np.where(flip, b, a), np.where(flip, a, b), np.where(flip, xc, x), np.where(flip, x, xc)
    front = np.exp(aa * np.log(xx) + bb * np.log(xxc) - _lbeta(aa, bb)) / aa
    v = front * _betacf(aa, bb, xx)
    out[inner] = np.where(flip, 1.0 - v, v)
    return out


def f_sf(d1, d2, f):
    """P(F(d1, d2) > f), d1, d2 > 0 (1 where f <= 0). Broadcasts."""
    d1, d2, f = np.broadcast_arrays(np.asarray(d1, float), np.asarray(d2, float), np.asarray(f, float))
    with np.errstate(divide="ignore", invalid="ignore"):
        fp = np.where(f > 0, f, 1.0)
        x = np.where(f > 0, d2 / (d2 + d1 * fp), 1.0)
        xc = np.where(f > 0, d1 * fp / (d2 + d1 * fp), 0.0)  # 1 - x without the cancellation near f = 0
    return np.where(np.isnan(f), np.nan, np.where(f > 0, betainc(d2 / 2.0, d1 / 2.0, x, xc), 1.0))


_N = NormalDist()


def norm_isf(p):
    """The z with P(Z > z) = p for 0 < p < 1 (a standard normal Z); NaN elsewhere. (...) arrays."""
    p = np.asarray(p, dtype=float)
    out = np.full(p.shape, np.nan)
    ok = (p > 0) & (p < 1)
    out[ok] = [-_N.inv_cdf(v) for v in p[ok].tolist()]
    return out
