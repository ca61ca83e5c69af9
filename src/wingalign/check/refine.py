"""Many one-dimensional minimisations at once: Brent's method, vectorised.

:func:`minimize_brackets` finds, for C brackets [a_c, b_c] at once, the minimum of a
function f_c on each, by Brent's method (R. P. Brent, *Algorithms for Minimization without
Derivatives*, 1973, ch. 5: parabolic interpolation through the three best points,
safeguarded by golden-section steps; the bounded form, as scipy's ``fminbound``). Each
step calls the caller's ``f`` once, for every bracket not yet converged, so a caller whose
evaluation is vectorised (the check's pipeline at many times) pays one evaluation per step
instead of one per bracket and step.

A bracket stops when its abscissa is known to ``sqrt(eps) |x| + xtol`` (Brent's test), or
when the last two trial values agree with the best to ``ftol (1 + |f|)`` (the function is
flat to that level around the minimum: nothing more is to be gained), or after
``max_steps``. The function is assumed to have one minimum in each bracket (as the golden
section does); trial values that are not finite count as +inf (never the minimum).

Imports only numpy.
"""
from __future__ import annotations

import numpy as np

__all__ = ["minimize_brackets", "CGOLD"]

#: the golden-section fraction (3 - sqrt 5) / 2
CGOLD = 0.5 * (3.0 - np.sqrt(5.0))
_SQRT_EPS = float(np.sqrt(np.finfo(float).eps))


def _trial(a, b, x, w, v, fx, fw, fv, e, rat, tol1):
    """Brent's next trial abscissa u for every bracket, and the updated step memories e, rat."""
    xm = 0.5 * (a + b)
    tol2 = 2.0 * tol1
    para = np.abs(e) > tol1
    r = (x - w) * (fx - fv)
    q = (x - v) * (fx - fw)
    p = (x - v) * q - (x - w) * r
    q = 2.0 * (q - r)
    p = np.where(q > 0.0, -p, p)
    q = np.abs(q)
    accept = para & (np.abs(p) < np.abs(0.5 * q * e)) & (p > q * (a - x)) & (p < q * (b - x))
    step = np.where(accept, p / np.where(accept, q, 1.0), 0.0)
    near_end = ((x + step - a) < tol2) | ((b - x - step) < tol2)
    toward_mid = np.sign(xm - x) + ((xm - x) == 0)
    step = np.where(accept & near_end, tol1 * toward_mid, step)
    e_gold = np.where(x >= xm, a - x, b - x)
    e_new = np.where(accept, np.where(para, rat, e), e_gold)
    rat_new = np.where(accept, step, CGOLD * e_gold)
    sgn = np.sign(rat_new) + (rat_new == 0)
    return x + sgn * np.maximum(np.abs(rat_new), tol1), e_new, rat_new


def minimize_brackets(f, a, b, x, fx, extra=None, *, xtol=None, ftol: float = 1e-12, max_steps: int = 60):
    """Minimise C functions at once, each on its bracket.

    f(idx, u) -> array (m, M): row 0 the values f_c(u) of the brackets ``idx`` (M,) at
    the abscissae ``u`` (M,); further rows (optional) are carried along with the best point
    (e.g. what the value is made of). a, b: (C,) bracket ends, a < b. x: (C,) start
    abscissae strictly inside or at an end, fx: (C,) their values (known: no evaluation).
    extra: (m - 1, C) the carried rows at x (NaN if unknown). xtol: (C,) absolute abscissa
    tolerance (default 1e-7 of the bracket). Returns (x, F, steps): x (C,) the best
    abscissae, F (m, C) the best values (row 0) and their carried rows, steps the calls of f.
    """
    a, b, x = (np.array(z, dtype=float) for z in (a, b, x))
    fx = np.where(np.isfinite(fx), np.asarray(fx, dtype=float), np.inf)
    C = len(a)
    xtol = 1e-7 * (b - a) if xtol is None else np.broadcast_to(np.asarray(xtol, dtype=float), (C,))
    F = np.vstack([fx[None, :], np.full((0, C), np.nan) if extra is None else np.atleast_2d(np.array(extra, dtype=float))])
    w, v, fw, fv = x.copy(), x.copy(), fx.copy(), fx.copy()
    e, rat = np.zeros(C), np.zeros(C)
    tried = np.zeros(C, dtype=int)
    steps = 0
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for _ in range(max_steps):
            tol1 = _SQRT_EPS * np.abs(x) + xtol / 3.0
            open_ = np.abs(x - 0.5 * (a + b)) > 2.0 * tol1 - 0.5 * (b - a)
            flat = (tried >= 2) & (np.maximum(np.abs(fw - fx), np.abs(fv - fx)) <= ftol * (1.0 + np.abs(fx)))
            active = open_ & ~flat
            sel = np.flatnonzero(active)
            if not len(sel):
                break
            u, e_new, rat_new = _trial(a, b, x, w, v, fx, fw, fv, e, rat, tol1)
            e, rat = np.where(active, e_new, e), np.where(active, rat_new, rat)
            got = np.atleast_2d(np.asarray(f(sel, u[sel]), dtype=float))
            steps += 1
            Fu = np.full((F.shape[0], C), np.nan)
            Fu[:, sel] = got[: F.shape[0]]
            fu = np.where(active & np.isfinite(Fu[0]), Fu[0], np.inf)
            tried += active
            x, w, v, fx, fw, fv, a, b, F = _update(active, u, fu, Fu, x, w, v, fx, fw, fv, a, b, F)
    return x, F, steps


def _update(active, u, fu, Fu, x, w, v, fx, fw, fv, a, b, F):
    """Brent's bookkeeping after the trial u (value fu): the bracket shrinks, x is the best
    point, w the second best, v the previous w."""
    better = active & (fu <= fx)
    worse = active & ~better
    a = np.where(better & (u >= x), x, np.where(worse & (u < x), u, a))
    b = np.where(better & (u < x), x, np.where(worse & (u >= x), u, b))
    to_w = worse & ((fu <= fw) | (w == x))
    to_v = worse & ~to_w & ((fu <= fv) | (v == x) | (v == w))
    v_new = np.where(better | to_w, w, np.where(to_v, u, v))
    fv_new = np.where(better | to_w, fw, np.where(to_v, fu, fv))
    w_new = np.where(better, x, np.where(to_w, u, w))
    fw_new = np.where(better, fx, np.where(to_w, fu, fw))
    F = np.where(better[None, :], Fu, F)
    F[0] = np.where(better, fu, F[0])
    return np.where(better, u, x), w_new, v_new, np.where(better, fu, fx), fw_new, fv_new, a, b, F
