"""Temperature compensation of the nominal points (ISO 1: nominal at 20 degC).

A wing at temperature T is larger than its drawing by the factor
``s = 1 + cte (T - 20 degC)`` (``cte`` the material's linear expansion coefficient,
aluminium 23.1e-6 /K): its points are ``s P`` about the wing frame's origin {M}. The fit
then maps ``s P`` (not P) onto the measured points, as SpatialAnalyzer's temperature
compensation does: :func:`scaled_fit`.

:func:`fit_scale` fits the scale as well (a similarity: rotation, translation, scale),
with its standard uncertainty from the same weighted least squares; the temperature it
implies (:func:`implied_temperature`) checks the part's thermometer.

Temperatures are K inside (20 degC = 293.15 K); cte is 1/K.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from wingalign.core.rotations import skew
from wingalign.metrology.fit import _information, fit_points
from wingalign.model.errors import InputError

__all__ = ["REFERENCE_TEMPERATURE", "Thermal", "thermal_request", "thermal_fit", "thermal_scale", "implied_temperature", "scaled_fit", "fit_scale", "ScaleFit"]

#: ISO 1 reference temperature of the nominal points, K (20 degC)
REFERENCE_TEMPERATURE = 293.15
#: a scale this far from 1 is no thermal expansion (1e-2: 430 K of aluminium)
MAX_SCALE_DEVIATION = 1e-2


@dataclass(frozen=True)
class Thermal:
    """The compensation used for one fit (what the records keep).

    cte: 1/K or None. part_temperature: K or None, and where it came from (source).
    scale: the factor applied to the nominal points. fitted: the scale was fitted (then
    scale_sigma its 1-sigma and implied_temperature, implied_sigma, K, when cte is known).
    """

    cte: float | None = None
    part_temperature: float | None = None
    source: str = ""
    scale: float = 1.0
    fitted: bool = False
    scale_sigma: float | None = None
    implied_temperature: float | None = None
    implied_sigma: float | None = None

    def as_dict(self) -> dict:
        return {"cte": self.cte, "part_temperature": self.part_temperature, "source": self.source, "scale": self.scale,
                "fitted": self.fitted, "scale_sigma": self.scale_sigma, "implied_temperature": self.implied_temperature,
                "implied_sigma": self.implied_sigma, "reference_temperature": REFERENCE_TEMPERATURE}

    def describe(self) -> str:
        """In words, for the terminal: "scale 1.0001155 (cte 2.31e-05 /K, part 25 degC from --part-temperature)"."""
        if self.fitted:
            text = f"fitted scale {self.scale:.8f} ± {self.scale_sigma:.2g}"
            if self.implied_temperature is not None:
                text += f": the part is at {self.implied_temperature - 273.15:.2f} ± {self.implied_sigma:.2f} degC (cte {self.cte:g} /K)"
                if self.part_temperature is not None:
                    text += f"; the thermometer says {self.part_temperature - 273.15:.2f} degC ({self.source})"
            return text
        if self.cte is None or self.part_temperature is None:
            return "no temperature compensation (nominal points used at their 20 degC size)"
        return (f"nominal points scaled by {self.scale:.8f} (cte {self.cte:g} /K, part at {self.part_temperature - 273.15:.2f} degC "
                f"from {self.source}; nominal at 20 degC)")


def thermal_scale(cte: float, temperature: float) -> float:
    """1 + cte (T - 20 degC). cte: 1/K. temperature: K."""
    s = 1.0 + float(cte) * (float(temperature) - REFERENCE_TEMPERATURE)
    if not math.isfinite(s) or abs(s - 1.0) > MAX_SCALE_DEVIATION:
        raise InputError(f"cte {cte!r} /K at {temperature - 273.15:.4g} degC gives a scale of {s!r}: not a thermal expansion "
                         f"(more than {MAX_SCALE_DEVIATION:g} from 1)")
    return s


def implied_temperature(scale: float, cte: float) -> float:
    """The part temperature (K) at which the nominal points grow by ``scale``."""
    return REFERENCE_TEMPERATURE + (float(scale) - 1.0) / float(cte)


def scaled_fit(names, P, Q, cov=None, *, scale: float = 1.0, nominal_cov=None, **kw):
    """:func:`~wingalign.metrology.fit.fit_points` of ``scale * P`` (about the {M} origin)
    onto Q; nominal_cov is scaled by scale^2. The Fit's ``nominal`` is the scaled points."""
    s = float(scale)
    return fit_points(names, s * np.asarray(P, dtype=float), Q, cov,
                      nominal_cov=None if nominal_cov is None else s * s * np.asarray(nominal_cov, dtype=float), **kw)


@dataclass(frozen=True)
class ScaleFit:
    """fit: the rigid fit of scale * P. scale: the fitted scale; sigma: its 1-sigma
    (from the 7-parameter information matrix, the variance factor applied as the fit's);
    iterations: of the alternation."""

    fit: object
    scale: float
    sigma: float
    iterations: int


def fit_scale(names, P, Q, cov=None, *, nominal_cov=None, lock=None, tol: float = 1e-13, max_iter: int = 50, **kw) -> ScaleFit:
    """Fit a similarity: Q ~ R (s P) + X, weighted as :func:`fit_points` weighs.

    Alternates the rigid fit of s P with the scale's closed form at the fitted pose,
    s = sum (R P)^T W (Q - X) / sum (R P)^T W (R P), until s changes by less than ``tol``
    (the two are nearly independent: a few iterations). The scale's 1-sigma comes from
    the inverse of the information matrix of all 7 parameters (X, a small rotation about
    {F}, s), times the variance factor chi^2 / (3K - 7) when the points have no sigmas.
    locks are not allowed (a locked posture and a fitted scale: give one or the other).
    Returns :class:`ScaleFit`.
    """
    if lock:
        raise InputError("--fit-scale fits all six posture parameters and the scale: it cannot be combined with --lock")
    P = np.asarray(P, dtype=float)
    Q = np.asarray(Q, dtype=float)
    s = 1.0
    for it in range(1, max_iter + 1):
        fit = scaled_fit(names, P, Q, cov, scale=s, nominal_cov=nominal_cov, **kw)
        keep = [list(names).index(n) for n in fit.names]
        Pk, Qk = P[keep], Q[keep]
        W = _information(s * Pk, Qk, None if cov is None else np.asarray(cov)[keep],
                         None if nominal_cov is None else s * s * np.asarray(nominal_cov)[keep])
        RP = Pk @ fit.R.T
        s_new = float(np.einsum("ki,kij,kj->", RP, W, Qk - fit.X) / np.einsum("ki,kij,kj->", RP, W, RP))
        if abs(s_new - 1.0) > MAX_SCALE_DEVIATION:
            raise InputError(f"the fitted scale is {s_new:.6g}: the measured points are not a thermally grown image of the nominal "
                             f"ones (more than {MAX_SCALE_DEVIATION:g} from 1: a unit or the wrong file?)")
        done = abs(s_new - s) < tol
        s = s_new
        if done:
            break
    fit = scaled_fit(names, P, Q, cov, scale=s, nominal_cov=nominal_cov, **kw)
    keep = [list(names).index(n) for n in fit.names]
    Pk = P[keep]
    W = _information(s * Pk, Q[keep], None if cov is None else np.asarray(cov)[keep],
                     None if nominal_cov is None else s * s * np.asarray(nominal_cov)[keep])
    RP = Pk @ fit.R.T
    K = len(fit.names)
    # Jacobian of the model R (s P) + X: d/dX = I, d/dr = -[R s P]x (a rotation r about {F}), d/ds = R P
    J = np.zeros((K, 3, 7))
    J[:, :, :3] = np.eye(3)
    J[:, :, 3:6] = -skew(s * RP)
    J[:, :, 6] = RP
    info = np.einsum("kai,kab,kbj->ij", J, W, J)
    C = np.linalg.inv(info)
    dof = 3 * K - 7
    if cov is None:
        e = fit.residual
        vf = float(np.einsum("ki,kij,kj->", e, W, e)) / dof if dof > 0 else float("nan")
        C = C * vf
    return ScaleFit(fit=fit, scale=s, sigma=float(math.sqrt(C[6, 6])) if np.isfinite(C[6, 6]) else float("nan"), iterations=it)


def thermal_request(*, cte=None, cte_source: str = "--cte", temperature=None, temperature_source: str = "--part-temperature",
                    file_temperature=None, file_source: str = "", fit: bool = False) -> tuple[Thermal | None, list]:
    """The compensation to apply, and notes for the operator.

    cte: 1/K (from ``cte_source``: "--cte" or the cell file). temperature: K given by the
    operator (``temperature_source``), else file_temperature (K) from the measured file's
    comment (``file_source``). fit: fit the scale (--fit-scale).
    A temperature the operator gave without a cte, or a --cte without any temperature,
    is an InputError; a cell's cte without a temperature, or a file's temperature
    without a cte, is a note (no compensation).
    """
    notes = []
    if temperature is not None and file_temperature is not None and abs(temperature - file_temperature) > 1e-9:
        notes.append(f"{temperature_source} {temperature - 273.15:.4g} degC is used, not the {file_temperature - 273.15:.4g} degC of {file_source}")
    T, src = (temperature, temperature_source) if temperature is not None else (file_temperature, file_source)
    if fit:
        return Thermal(cte=cte, part_temperature=T, source=src if T is not None else "", fitted=True), notes
    if T is None:
        if cte is not None and cte_source == "--cte":
            raise InputError("--cte needs the part temperature: --part-temperature '25 degC' or a '# part temperature: 25 degC' line "
                             "in the measured file (or --fit-scale to fit it)")
        if cte is not None:
            notes.append(f"no part temperature (--part-temperature, or a '# part temperature:' line): the nominal points are used at "
                         f"their 20 degC size although {cte_source} gives the wing's cte")
        return None, notes
    if cte is None:
        if temperature is not None:
            raise InputError(f"{temperature_source} {T - 273.15:.4g} degC: the wing's expansion coefficient is needed too "
                             "(--cte '23.1e-6 1/K', or cte in the cell file's [wing])")
        notes.append(f"{file_source}: part temperature {T - 273.15:.4g} degC not used: no cte (--cte, or the cell file's [wing] cte)")
        return None, notes
    return Thermal(cte=cte, part_temperature=T, source=src, scale=thermal_scale(cte, T)), notes


def thermal_fit(names, P, Q, cov, request: Thermal | None, *, nominal_cov=None, **kw):
    """The fit of P onto Q under ``request`` (:func:`thermal_request`): rigid (None), of
    the scaled points, or with the scale fitted. Returns the Fit with ``thermal`` set."""
    from dataclasses import replace

    if request is None:
        return fit_points(names, P, Q, cov, nominal_cov=nominal_cov, **kw)
    if not request.fitted:
        f = scaled_fit(names, P, Q, cov, scale=request.scale, nominal_cov=nominal_cov, **kw)
        return replace(f, thermal=request)
    sf = fit_scale(names, P, Q, cov, nominal_cov=nominal_cov, **kw)
    th = replace(request, scale=sf.scale, scale_sigma=sf.sigma)
    if request.cte:
        th = replace(th, implied_temperature=implied_temperature(sf.scale, request.cte), implied_sigma=sf.sigma / abs(request.cte))
    return replace(sf.fit, thermal=th)
