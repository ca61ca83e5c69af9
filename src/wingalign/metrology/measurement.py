"""A laser-tracker measurement from its point files: read, pair, (register,) fit, and its record.

:func:`measure_files` is what ``wingalign measure`` and ``wingalign plan`` compute;
:func:`measurement_dict` its record (measurement.json, ``measure --json``), plain values
in SI (m, rad); :func:`plan_start` the start posture and the move's record of ``plan``.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from wingalign.core.rotations import matrix_to_quaternion
from wingalign.metrology import fit as fit_mod
from wingalign.metrology.fit import COVARIANCE_ORDER, euler313_covariance, small_euler313
from wingalign.metrology.pointfile import pair_points, read_points

__all__ = ["measure_files", "read_pair", "fit_pairs", "measurement_dict", "input_files", "fit_target", "PlannedStart", "plan_start", "TARGET_RIGID_TOL"]

#: a target point file whose fit leaves a larger residual (m) is not a rigid image of the nominal points
TARGET_RIGID_TOL = 1e-3


def read_pair(nominal, measured, *, unit="mm", nominal_unit=None, measured_unit=None):
    """The nominal and measured point sets: each file in its own unit (``nominal_unit``,
    ``measured_unit``: --nominal-unit, --measured-unit; None: the file's own, else ``unit``)."""
    return (read_points(nominal, nominal_unit, default=unit, option="--nominal-unit"),
            read_points(measured, measured_unit, default=unit, option="--measured-unit"))


def measure_files(nominal, measured, *, unit="mm", lock=None, k=3.0, reject=False, max_reject=1, frame=None,
                  allow_missing=False, reference=None, nominal_unit=None, measured_unit=None, thermal=None):
    """Read the point files and fit the posture. Returns (fit, registration or None, pairs, mon_pairs).

    nominal, measured: point files (names, {M} and {F}, or the tracker frame with ``frame``
    = (monuments nominal, monuments measured) to register first). unit: the length unit of
    files that do not state theirs; nominal_unit, measured_unit: of :func:`read_pair`.
    lock, k, reject, max_reject, reference: of :func:`~wingalign.metrology.fit.fit_points`.
    thermal: a function (pairs -> metrology.thermal.Thermal request or None) deciding the
    temperature compensation once the measured file (and its part temperature) is read.
    """
    nom, meas = read_pair(nominal, measured, unit=unit, nominal_unit=nominal_unit, measured_unit=measured_unit)
    pairs = pair_points(nom, meas, allow_missing=allow_missing)
    request = thermal(pairs) if thermal is not None else None
    if frame is None:
        return fit_pairs(pairs, lock=lock, k=k, reject=reject, max_reject=max_reject, reference=reference, thermal=request), None, pairs, None
    if request is not None and request.fitted:
        from wingalign.model.errors import InputError

        raise InputError("--fit-scale cannot be combined with --frame (give the part temperature instead)")
    if request is not None:
        pairs = replace(pairs, nominal=request.scale * pairs.nominal,
                        nominal_cov=None if pairs.nominal_cov is None else request.scale**2 * pairs.nominal_cov)
    kw = dict(nominal_cov=pairs.nominal_cov, lock=lock, k=k, reject=reject, max_reject=max_reject, reference=reference)
    mn = read_points(frame[0], default=unit)
    mm = read_points(frame[1], measured_unit, default=unit, option="--measured-unit")
    mpairs = pair_points(mn, mm, allow_missing=allow_missing)
    reg = fit_mod.register(mpairs.names, mpairs.nominal, mpairs.measured, mpairs.cov, k=k, reject=reject, max_reject=max_reject)
    fit = fit_mod.registered_fit(reg, pairs.names, pairs.nominal, pairs.measured, pairs.cov, **kw)
    return (fit if request is None else replace(fit, thermal=request)), reg, pairs, mpairs


def fit_pairs(pairs, *, lock=None, k=3.0, reject=False, max_reject=1, reference=None, thermal=None):
    """The posture fit of paired points (:class:`~wingalign.metrology.pointfile.PointPairs`),
    weighted by their sigmas (measured and nominal), with locks and outlier rejection:
    what ``measure`` fits (also the alignment session's fit). thermal: a
    :class:`~wingalign.metrology.thermal.Thermal` request (metrology.thermal.thermal_request) or None."""
    from wingalign.metrology.thermal import thermal_fit

    return thermal_fit(pairs.names, pairs.nominal, pairs.measured, pairs.cov, thermal, nominal_cov=pairs.nominal_cov, lock=lock,
                       k=k, reject=reject, max_reject=max_reject, reference=reference)


def _fit_block(fit) -> dict:
    return {
        "rms": fit.rms,
        "max": fit.max,
        "residuals": {n: float(d) for n, d in zip(fit.names, fit.distance)},
        "residual_vectors": {n: e for n, e in zip(fit.names, fit.residual)},
        "normalized": {n: (None if not np.isfinite(z) else float(z)) for n, z in zip(fit.names, fit.normalized)},
        "flagged": list(fit.flagged),
        "rejected": list(fit.rejected),
        "rejected_residuals": {n: d for n, (d, _) in fit.rejected_at.items()},
        "rejected_scores": {n: z for n, (_, z) in fit.rejected_at.items()},
        "points": list(fit.names),
        "sigma_source": fit.sigma_source,
        "variance_factor": fit.variance_factor,
        "dof": fit.dof,
        "condition": fit.condition,
        "notes": list(fit.notes),
    }


def measurement_dict(fit, reg=None, pairs=None, mpairs=None, *, files=None, unit="mm") -> dict:
    """The JSON object of ``measure --json`` (SI: m, rad)."""
    d = {
        "position": fit.X,
        "euler313": fit.euler313,
        "rxyz": fit.rxyz,
        "quaternion": fit.quaternion,
        "posture": fit.U,
        **_fit_block(fit),
        "k": fit.k,
        "covariance": fit.covariance,
        "covariance_order": list(COVARIANCE_ORDER),
        "covariance_frame": "{F}: x, y, z the position of the {M} origin (m); rx, ry, rz a small rotation about "
                            "the {F} axes (rad), R = exp([r]x) R_fit",
        "covariance_euler313": euler313_covariance(fit.R, fit.covariance),
        "std": np.sqrt(np.clip(np.diag(fit.covariance), 0, None)),
        "locked": fit.lock,
        "missing": {"nominal_only": list(pairs.nominal_only) if pairs else [], "measured_only": list(pairs.measured_only) if pairs else []},
        "unit": unit,
        "files": files or {},
        "registration": None,
        "thermal": None if fit.thermal is None else fit.thermal.as_dict(),
    }
    if reg is not None:
        mf = reg.monuments
        d["registration"] = {
            "position": reg.X,
            "euler313": small_euler313(reg.R),
            "quaternion": matrix_to_quaternion(reg.R),
            "covariance": reg.covariance,
            "frame": "the tracker frame {T} in {F}: position of its origin, rotation {T} -> {F}; residuals in {T}",
            **_fit_block(mf),
            "missing": {"nominal_only": list(mpairs.nominal_only), "measured_only": list(mpairs.measured_only)} if mpairs else {},
        }
    return d


def input_files(nominal, measured, frame) -> dict:
    """The "files" entry of the measurement JSON: the point files given, as str."""
    files = {"nominal": str(nominal), "measured": str(measured)}
    if frame:
        files.update(monuments_nominal=str(frame[0]), monuments_measured=str(frame[1]))
    return files


def fit_target(nominal, target, *, unit="mm", allow_missing=False):
    """The posture that puts the nominal points on the target points: (fit, target record).

    The record: {"source", "posture" (6,), "rms", "max" (m), "residuals" {name: m}}.
    """
    tp = pair_points(read_points(nominal, default=unit), read_points(target, default=unit), allow_missing=allow_missing)
    tfit = fit_mod.fit_points(tp.names, tp.nominal, tp.measured, tp.cov)
    info = {"source": str(target), "posture": tfit.U, "rms": tfit.rms, "max": tfit.max,
            "residuals": {n: float(d) for n, d in zip(tfit.names, tfit.distance)}}
    return tfit, info


@dataclass(frozen=True)
class PlannedStart:
    """The move ``plan`` makes from a measurement.

    start, target: (6,) postures (m, rad), read-only; the start's angles on the Euler-313
    branch nearest the target's (an euler313 path then turns the short way).
    record: measurement.json's object. summary: summary.json's "measurement" entry.
    """

    start: np.ndarray
    target: np.ndarray
    record: dict
    summary: dict


def plan_start(fit, reg, pairs, mpairs, target_info: dict, *, files=None, unit="mm") -> PlannedStart:
    """The start posture of the measured ``fit`` towards ``target_info["posture"]``, and the records."""
    Uf = np.array(target_info["posture"], dtype=float)
    U0 = np.concatenate([fit.X, fit_mod.closest_euler313(fit.R, Uf[3:])])
    for arr in (U0, Uf):
        arr.setflags(write=False)
    record = measurement_dict(fit, reg, pairs, mpairs, files=files, unit=unit)
    record["start"] = U0
    record["target"] = target_info
    summary = {
        "file": "measurement.json",
        "points": len(fit.names),
        "rms_m": fit.rms,
        "max_m": fit.max,
        "flagged": list(fit.flagged),
        "rejected": list(fit.rejected),
        "start": U0,
        "target": Uf,
        "target_source": target_info["source"],
        "std": np.sqrt(np.clip(np.diag(fit.covariance), 0, None)),
        "registered": reg is not None,
    }
    return PlannedStart(start=U0, target=Uf, record=record, summary=summary)
