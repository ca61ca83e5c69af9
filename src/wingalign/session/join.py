"""A session aligned to the part the wing joins (``wingalign align --join JOIN.toml``).

Each iteration measures the mating part's points with the wing's (one reading: the
virtual tracker, or one file of the tracker folder holding both), fits the wing's
posture and the mating part's (:func:`wingalign.metrology.measurement.fit_pairs`, each
with its covariance), computes the wing's target posture from the key characteristics
(:mod:`wingalign.metrology.joinfit`: the fit to tolerance, or weighted least squares,
started from the wing's nominal carried with the mating part) and judges every
characteristic in its zone (:func:`wingalign.metrology.zones.judge_zones`, the mating
part's fit uncertainty included). The wing is in tolerance when every zone's confidence
reaches the required one; the session's deviation shows how far the wing is from the
target of this measurement (so a mating part that moved moves the target: it is
measured again every iteration, and how far it moved since the last is recorded).

:func:`load_join` reads the join file and checks its names against the point files;
:func:`measure_join` is the loop's measure-and-fit step for a setup with a join.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from wingalign.core.rotations import euler313_to_matrix, matrix_to_rotvec, skew
from wingalign.metrology.fit import closest_euler313
from wingalign.metrology.joinfit import METHODS, dof_fixed, mapped_nominal, target_posture
from wingalign.metrology.measurement import fit_pairs
from wingalign.metrology.stats import perturbation
from wingalign.metrology.pointfile import PointFileError, PointSet, pair_points, read_points
from wingalign.metrology.zones import judge_zones
from wingalign.model.errors import InputError
from wingalign.model.joinfile import JoinError, JoinSpec, from_dict as spec_from_dict, load_join as read_join_file
from wingalign.session.estimate import Estimate, first, update
from wingalign.session.steps import Measured, Setup
from wingalign.session.tolerance import deviation
from wingalign.session.tracker import VirtualSource

__all__ = ["Join", "Joined", "load_join", "join_from_dict", "measure_join", "combined_nominal", "VirtualJoinSource",
           "join_source", "attach_mating", "unreachable_zones", "judge_join", "relative_estimate"]


@dataclass(frozen=True)
class Join:
    """A join file checked against the wing's nominal points. spec: the
    :class:`~wingalign.model.joinfile.JoinSpec`; mating: the mating part's nominal points
    ({J}, m); method: "tolerance" or "least-squares"; P, Mp, offset, zone: (K, 3) m,
    each characteristic's wing point ({M}), mating point ({J}), offset and half-widths.
    history: the mating part's fitted poses so far (R, X), to say how far it moved."""

    spec: JoinSpec
    mating: PointSet
    method: str
    P: np.ndarray
    Mp: np.ndarray
    offset: np.ndarray
    zone: np.ndarray
    history: list = field(default_factory=list, compare=False, repr=False)

    @property
    def names(self) -> tuple:
        return tuple(c.name for c in self.spec.characteristics)

    def to_dict(self) -> dict:
        """What a session records to rebuild it (:func:`join_from_dict`)."""
        m = self.mating
        return {**self.spec.to_dict(), "method": self.method,
                "mating_points": {"names": list(m.names), "xyz": m.xyz.tolist(),
                                  "sigma": None if m.sigma is None else m.sigma.tolist(), "source": m.source, "unit": m.unit}}


@dataclass(frozen=True)
class Joined:
    """One measurement of the join. name: the mating part's; fit: its
    :class:`~wingalign.metrology.fit.Fit`; target: the
    :class:`~wingalign.metrology.joinfit.JoinTarget`; posture: (6,) the wing's target
    posture (Euler branch nearest the nominal's); zones: the
    :class:`~wingalign.metrology.zones.Zones`; moved: {"translation": m, "rotation": rad}
    since the previous measurement of the mating part, or None; estimate: the mating
    part's :class:`~wingalign.session.estimate.Estimate` (about its nominal posture; its
    ``reset``: the part moved); relative: the wing's estimate as a perturbation from this
    target, the target's uncertainty included (:func:`relative_estimate`)."""

    name: str
    fit: object
    target: object
    posture: np.ndarray
    zones: object
    moved: dict | None
    estimate: Estimate | None = None
    relative: Estimate | None = None


def _build(spec: JoinSpec, wing: PointSet, mating: PointSet, method: str) -> Join:
    src = spec.source
    if method not in METHODS:
        raise InputError(f"--join-fit {method!r}: one of {', '.join(METHODS)}")
    wing_i = {n: i for i, n in enumerate(wing.names)}
    mat_i = {n: i for i, n in enumerate(mating.names)}
    clash = sorted(set(wing_i) & set(mat_i))
    if clash:
        raise JoinError(f"{src}: mating.points: {mating.source} has points named as the wing's in {wing.source} "
                        f"({', '.join(clash)}): one tracker file holds both, so the names must differ")
    rows = []
    for k, c in enumerate(spec.characteristics):
        key = f"characteristic[{k}] ({c.name})"
        if c.wing_point not in wing_i:
            raise JoinError(f"{src}: {key}.wing_point = {c.wing_point!r}: not a point of the wing's nominal file {wing.source} "
                            f"(its points: {', '.join(wing.names)})")
        if c.mating_point not in mat_i:
            raise JoinError(f"{src}: {key}.mating_point = {c.mating_point!r}: not a point of the mating part's file "
                            f"{mating.source} (its points: {', '.join(mating.names)})")
        rows.append((wing_i[c.wing_point], mat_i[c.mating_point]))
    wi, mi = (np.array(r, dtype=int) for r in zip(*rows))
    P, Mp = wing.xyz[wi], mating.xyz[mi]
    offset = np.array([c.offset for c in spec.characteristics], dtype=float)
    zone = np.array([c.tolerance for c in spec.characteristics], dtype=float)
    n = dof_fixed(euler313_to_matrix(spec.mating_posture[3:]), np.eye(3), P, zone)
    if n < 6:
        raise JoinError(f"{src}: characteristic: the {len(P)} key characteristics fix only {n} of the wing's 6 degrees of "
                        "freedom (give at least three whose wing points are not on one line)")
    return Join(spec=spec, mating=mating, method=method, P=P, Mp=Mp, offset=offset, zone=zone)


def load_join(path, wing: PointSet, *, unit: str = "mm", method: str = "tolerance") -> Join:
    """Read the join file at ``path`` and its mating points (the file's ``unit`` or ``unit``),
    checked against the wing's nominal points ``wing``. Raises InputError (JoinError,
    PointFileError) naming the file, key and value."""
    spec = read_join_file(path)
    if not spec.mating_points.is_file():
        raise JoinError(f"{spec.source}: mating.points = {str(spec.mating_points)!r}: no such point file "
                        "(a path relative to the join file)")
    mating = read_points(spec.mating_points, spec.mating_unit or unit)
    if len(mating) < 3:
        raise JoinError(f"{spec.source}: mating.points: {mating.source} has {len(mating)} points; the mating part's posture "
                        "needs at least 3")
    return _build(spec, wing, mating, method)


def join_from_dict(d: dict, wing: PointSet) -> Join:
    """The :class:`Join` a session recorded (:meth:`Join.to_dict`)."""
    mp = d["mating_points"]
    mating = PointSet(names=tuple(mp["names"]), xyz=np.array(mp["xyz"], dtype=float),
                      sigma=None if mp.get("sigma") is None else np.array(mp["sigma"], dtype=float),
                      lines=tuple(range(2, 2 + len(mp["names"]))), source=mp.get("source", "mating"), unit=mp.get("unit", "mm"))
    return _build(spec_from_dict(d), wing, mating, d.get("method", "tolerance"))


def _in_cell(ps: PointSet, U) -> np.ndarray:
    U = np.asarray(U, dtype=float)
    return ps.xyz @ euler313_to_matrix(U[3:]).T + U[:3]


def combined_nominal(setup: Setup) -> PointSet:
    """The wing's and the mating part's points where they are expected in {F} (the wing at
    its nominal target, the mating part at its nominal posture): what one reading of both
    is paired with (names, and a spread to check the units against)."""
    j, w = setup.join, setup.nominal
    xyz = np.concatenate([_in_cell(w, setup.target), _in_cell(j.mating, j.spec.mating_posture)])
    sig = None
    names = w.names + j.mating.names
    return PointSet(names=names, xyz=xyz, sigma=sig, lines=tuple(range(2, 2 + len(names))),
                    source=f"{w.source} + {j.mating.source}", unit=w.unit)


def _subset(ps: PointSet, names) -> PointSet:
    """The points of ``ps`` named in ``names`` (in ps's order)."""
    wanted = set(names)
    keep = [i for i, n in enumerate(ps.names) if n in wanted]
    return PointSet(names=tuple(ps.names[i] for i in keep), xyz=ps.xyz[keep],
                    sigma=None if ps.sigma is None else ps.sigma[keep], lines=tuple(ps.lines[i] for i in keep),
                    source=ps.source, unit=ps.unit)


class VirtualJoinSource(VirtualSource):
    """The virtual tracker reading the wing and the mating part of a virtual cell (which
    has a :class:`~wingalign.virtual.mating.MatingPart` as ``mating``) in one file, as a
    tracker would export it and read back (:meth:`VirtualSource.read_back`)."""

    def __init__(self, virtual_cell, wing: PointSet, instrument: str = "virtual laser tracker (ASME B89.4.19 MPE as 2 sigma)"):
        if getattr(virtual_cell, "mating", None) is None:
            raise InputError("the virtual cell has no mating part (attach_mating first)")
        super().__init__(virtual_cell, instrument)
        self.wing = wing

    def points(self, nominal: PointSet) -> PointSet:
        a = self.vc.measure(self.wing)
        b = self.vc.mating.measure(self.vc.tracker)
        sig = None if a.sigma is None or not ((a.sigma > 0).all() and (b.sigma > 0).all()) else np.concatenate([a.sigma, b.sigma])
        return PointSet(names=a.names + b.names, xyz=np.concatenate([a.xyz, b.xyz]), sigma=sig, lines=(), source="virtual tracker",
                        unit="m")


def attach_mating(vc, join: Join, error=None, drift=None):
    """Put the mating part of ``join`` into the virtual cell ``vc`` (at its nominal posture
    with ``error`` (6,), drifting ``drift`` (6,) per measurement). Returns vc."""
    from wingalign.virtual.mating import MatingPart

    vc.mating = MatingPart(names=join.mating.names, points=join.mating.xyz, nominal=join.spec.mating_posture, error=error,
                           drift=drift)
    return vc


def join_source(source, setup: Setup):
    """The source that reads both parts: a virtual tracker's becomes a
    :class:`VirtualJoinSource`; a tracker folder's files must hold both already."""
    if isinstance(source, VirtualJoinSource):
        return source
    if isinstance(source, VirtualSource):
        return VirtualJoinSource(source.vc, setup.nominal, source.instrument)
    return source


def _moved(join: Join, R, X) -> dict | None:
    prev = join.history[-1] if join.history else None
    join.history.append((R, X))
    if prev is None:
        return None
    return {"translation": float(np.linalg.norm(X - prev[1])), "rotation": float(np.linalg.norm(matrix_to_rotvec(R @ prev[0].T))),
            "vector": (X - prev[1]).tolist()}


def _mating_estimate(join: Join, mfit, prior: Estimate | None, label: str) -> Estimate:
    """The mating part's estimate with the fit ``mfit`` joined (about its nominal posture):
    readings of a part that has not moved are one estimate; a reading that disagrees with
    it (the consistency test of :func:`~wingalign.session.estimate.update`) means the part
    moved (drifted, settled): the estimate starts again from that reading, and says so."""
    ref = join.spec.mating_posture
    if prior is None:
        return first(mfit, ref, label)
    est = update(prior, mfit, ref, label)
    if est.reset:
        est = replace(est, notes=(f"{label}: the mating part {join.spec.mating_name} disagrees with its estimate carried so "
                                  f"far (normalised innovation {est.nis:.1f} at {est.dof} degrees of freedom): it moved "
                                  "(drifted or settled); its estimate starts again from this reading alone",))
    return est


def relative_estimate(est: Estimate, target, mest: Estimate, mating_posture, wing_target) -> Estimate:
    """The wing's estimate ``est`` (about ``wing_target``) as a perturbation from the join's
    target posture ``target`` (6,), with the target's own uncertainty from the mating
    part's estimate ``mest`` (about ``mating_posture``) added: the target moves rigidly with
    the mating part, so a perturbation [x, a] of the part moves it by [x - [X_t - X_J]x a,
    a]. What :func:`wingalign.session.decide.join_step` tests the offset against."""
    target = np.asarray(target, dtype=float)
    Rt, Xt = euler313_to_matrix(target[3:]), target[:3]
    R, X = est.posture(wing_target)
    _, XJ = mest.posture(mating_posture)
    T = np.eye(6)
    T[:3, 3:] = -skew(Xt - XJ)
    C = est.covariance + T @ mest.covariance @ T.T
    return replace(est, mean=perturbation(R, X, Rt, Xt), covariance=0.5 * (C + C.T))


def judge_join(setup: Setup, wing_points: PointSet, mating_points: PointSet, *, prior: Estimate | None = None,
               mating_prior: Estimate | None = None, label: str = "measurement 1"):
    """(wing Fit, Deviation, Joined, wing Estimate) of one reading split into the wing's
    and the mating part's points, each fit joined to its estimate (``prior`` about the
    wing's nominal target, ``mating_prior`` about the mating part's nominal posture; None:
    start one). The target comes from the mating part's estimate, the zones are judged
    from both estimates."""
    o, j = setup.fit, setup.join
    pairs = pair_points(setup.nominal, wing_points, allow_missing=o.allow_missing)
    fit = fit_pairs(pairs, lock=o.lock, k=o.k, reject=o.reject, max_reject=o.max_reject, reference=setup.target[3:])
    mpairs = pair_points(j.mating, mating_points, allow_missing=o.allow_missing)
    mfit = fit_pairs(mpairs, k=o.k, reject=o.reject, max_reject=o.max_reject)
    est = first(fit, setup.target, label) if prior is None else update(prior, fit, setup.target, label)
    mest = _mating_estimate(j, mfit, mating_prior, label)
    RW, XW = est.posture(setup.target)
    RJ, XJ = mest.posture(j.spec.mating_posture)
    Rn = euler313_to_matrix(j.spec.mating_posture[3:])
    R0, X0 = mapped_nominal(RJ, XJ, Rn, j.spec.mating_posture[:3], euler313_to_matrix(setup.target[3:]), setup.target[:3])
    jt = target_posture(j.method, RJ, XJ, j.P, j.Mp, j.offset, j.zone, R0, X0)
    U = np.concatenate([jt.X, closest_euler313(jt.R, setup.target[3:])])
    zones = judge_zones(j.names, RW, XW, est.covariance, RJ, XJ, mest.covariance, j.P, j.Mp, j.offset, j.zone,
                        setup.tolerance.confidence)
    dev = deviation(setup.nominal.names, setup.nominal.xyz, RW, XW, est.covariance, U, setup.tolerance)
    dev = replace(dev, confidence=float(zones.confidence.min()), in_tolerance=zones.in_tolerance)
    joined = Joined(name=j.spec.mating_name, fit=mfit, target=jt, posture=U, zones=zones, moved=_moved(j, mfit.R, mfit.X),
                    estimate=mest, relative=relative_estimate(est, U, mest, j.spec.mating_posture, setup.target))
    return fit, dev, joined, est


def unreachable_zones(joined: Joined) -> str:
    """The reason a session stops when no wing posture meets every zone."""
    z = joined.zones
    t = joined.target
    return (f"no posture of the wing brings every key characteristic into its zone against {joined.name} as measured: the "
            f"{t.method} fit leaves the largest at {t.objective:.3f} of its zone (nothing is moved; check the join file's "
            "offsets and zones, or the mating part)" + (f"; now: {', '.join(f'{n} {q:.2f}' for n, q in zip(z.names, z.normalised))}"))


def measure_join(setup: Setup, source, recorder=None, iteration: int | None = None, *, on_refused=None,
                 prior: Estimate | None = None, mating_prior: Estimate | None = None, reason: str = "first",
                 label: str = "measurement 1") -> Measured:
    """The loop's measure-and-fit step with a join (see the module text): one reading of
    both parts, both fits joined to their estimates (``prior``, ``mating_prior``), the
    target from the characteristics, every zone judged; all recorded (the reading, the
    wing's fit and estimate, the mating part's fit and estimate with the characteristics).
    ``Measured.target`` is this measurement's target, ``Measured.posture`` the wing's
    estimated posture."""
    def refused(kind, message, path):
        if recorder is not None:
            recorder.problem(iteration, kind, message, {"file": path})
        if on_refused is not None:
            on_refused(kind, message, path)

    both = combined_nominal(setup)
    reading = join_source(source, setup).measure(both, allow_missing=setup.fit.allow_missing, on_refused=refused)
    mid = recorder.measurement(iteration, reading) if recorder is not None else None
    try:
        fit, dev, joined, est = judge_join(setup, _subset(reading.points, setup.nominal.names),
                                           _subset(reading.points, setup.join.mating.names), prior=prior,
                                           mating_prior=mating_prior, label=label)
    except PointFileError as exc:
        raise InputError(str(exc)) from None
    info = {"reason": reason, "label": label, **est.to_dict()}
    fid = recorder.fit(iteration, mid, fit, dev, estimate=info) if recorder is not None else None
    if recorder is not None and hasattr(recorder, "join"):
        recorder.join(iteration, mid, fid, joined)
    R, X = est.posture(setup.target)
    U = np.concatenate([X, closest_euler313(R, joined.posture[3:])])
    return Measured(reading=reading, fit=fit, deviation=dev, posture=U, measurement_id=mid, fit_id=fid, target=joined.posture,
                    joined=joined, estimate=est, reason=reason)
