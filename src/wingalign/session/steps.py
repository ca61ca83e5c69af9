"""The steps of the alignment loop, each usable on its own (the station drives them so).

1. :func:`measure_and_fit`: a measurement from the source (virtual tracker or a tracker
   folder), the posture fitted with the weights, locks, outlier rejection and covariance
   of ``wingalign measure`` (:func:`wingalign.metrology.measurement.fit_pairs`), the deviation of
   every target point from the target and the verdict with its confidence
   (:func:`wingalign.session.tolerance.deviation`).
2. :func:`plan_correction`: the move from the measured to the target posture
   (``cell.with_move(start=measured, target=target)``), simulated and checked against
   every limit (:func:`wingalign.check.limits.check_cell`, peaks between samples refined,
   with the plan's margin), and judged by the one verdict of every command
   (:mod:`wingalign.check.verdict`, as ``wingalign plan`` judges it: the measurement's
   outliers and rms, every limit; the limits must have been checked, so a cell without
   limits is a no-go; a correction that cannot be checked, too few samples or a
   non-finite value, is "refused"). Only a "go" gets its set-point program
   (:class:`wingalign.execute.SetpointProgram`) and hash.
3. :func:`execute_plan`: a "go" plan, approved by someone, sent through a
   :class:`wingalign.execute.Link`; a "no-go" plan is never sent (:class:`NotGo`).

Each step records itself through a :class:`~wingalign.session.recorder.Recorder` before it
returns. Arrays SI: postures (6,) m and rad (Euler 313) in {F}.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from wingalign.metrology.fit import closest_euler313
from wingalign.metrology.measurement import fit_pairs
from wingalign.metrology.pointfile import PointSet, pair_points
from wingalign.model.errors import InputError
from wingalign.session.estimate import Estimate, MoveUncertainty, first, update
from wingalign.session.tolerance import Deviation, Tolerance, deviation

__all__ = ["Setup", "FitOptions", "PlanOptions", "Measured", "Planned", "NotGo", "measure_and_fit", "plan_correction",
           "judge_correction", "execute_plan", "judge_estimate"]


class NotGo(Exception):
    """A plan whose verdict is not "go" was asked to be executed (nothing was sent)."""


@dataclass(frozen=True)
class FitOptions:
    """As ``wingalign measure``: lock {dof: value}, k (sigmas), reject, max_reject,
    allow_missing; max_rms: m, the fit rms above which a correction is a no-go (as
    ``plan --max-rms``; None: no gate)."""

    lock: dict = field(default_factory=dict)
    k: float = 3.0
    reject: bool = False
    max_reject: int = 1
    allow_missing: bool = False
    max_rms: float | None = 1e-3
    part_temperature: float | None = None  # K, the operator's; None: each measurement's own (its file's line)
    fit_scale: bool = False

    def to_dict(self) -> dict:
        return {"lock": dict(self.lock), "k": self.k, "reject": self.reject, "max_reject": self.max_reject,
                "allow_missing": self.allow_missing, "max_rms": self.max_rms, "part_temperature": self.part_temperature,
                "fit_scale": self.fit_scale}


@dataclass(frozen=True)
class PlanOptions:
    """duration: s of a correcting move (None: the cell's move.duration); rate: Hz of the
    check's samples (None: the cell's); path: geodesic or euler313; distribution:
    min-norm or optimal; max_start_offset: m the link may shift the program by; margin:
    the fraction every limit must keep (as ``check --margin``; 0.1 = 10 %)."""

    duration: float | None = None
    rate: float | None = None
    path: str = "geodesic"
    distribution: str = "min-norm"
    max_start_offset: float = 1e-3
    margin: float = 0.0

    def to_dict(self) -> dict:
        return {"duration": self.duration, "rate": self.rate, "path": self.path, "distribution": self.distribution,
                "max_start_offset": self.max_start_offset, "margin": self.margin}


@dataclass(frozen=True)
class Setup:
    """What a session aligns: the (nominal) cell, the nominal points ({M}, m), the target
    posture (6,), the tolerance, the fit and plan options, the most correcting moves, the
    most tracker uses (every measurement counts), the stated uncertainty of a correcting
    move (:class:`~wingalign.session.estimate.MoveUncertainty`);
    join: a :class:`wingalign.session.join.Join` (the target then comes from the mating
    part, measured each iteration, and ``target`` is the wing's nominal posture)."""

    cell: object
    nominal: PointSet
    target: np.ndarray
    tolerance: Tolerance
    fit: FitOptions = FitOptions()
    plan: PlanOptions = PlanOptions()
    max_iterations: int = 5
    join: object = None
    max_measurements: int = 10
    move: MoveUncertainty = MoveUncertainty()


@dataclass(frozen=True)
class Measured:
    """reading (:class:`~wingalign.session.tracker.Reading`), fit
    (:class:`~wingalign.metrology.fit.Fit`) of this reading; estimate: the session's
    posture estimate with this reading joined (:mod:`wingalign.session.estimate`; this
    reading alone when it is the first; with a join, the wing's, about the nominal target); deviation (:class:`Deviation`): the estimate's,
    what the decision uses; single: this reading's alone; posture (6,): the estimate's, on
    the Euler branch nearest the target's; reason: why it was taken; measurement_id,
    fit_id: the records. target: (6,) the target of this measurement when it is not the
    setup's (a join: from the mating part, :mod:`wingalign.session.join`); joined: that
    join's :class:`~wingalign.session.join.Joined`."""

    reading: object
    fit: object
    deviation: Deviation
    posture: np.ndarray
    measurement_id: int | None = None
    fit_id: int | None = None
    target: np.ndarray | None = None
    joined: object = None
    estimate: Estimate | None = None
    single: Deviation | None = None
    reason: str = "first"


@dataclass
class Planned:
    """A planned, checked correction.

    cell: the cell with the move (start = measured, target); run: its
    :class:`~wingalign.core.simulate.Run` and check: its
    :class:`~wingalign.check.limits.CheckResult` (both None when the check refused the
    move); decision: the :class:`~wingalign.check.verdict.Verdict`; verdict: "go",
    "no-go" or "refused" (from it); program: the
    :class:`~wingalign.execute.SetpointProgram` (None unless "go"); violations; plan_hash
    (SHA-256 of the set-points, or of the move for a plan that is not sent); plan_id: its record.
    """

    cell: object
    run: object
    check: object
    program: object
    decision: object
    start: np.ndarray
    target: np.ndarray
    parameters: dict
    plan_hash: str
    plan_id: int | None = None

    @property
    def verdict(self) -> str:
        from wingalign.check.verdict import Exit

        return {Exit.GO: "go", Exit.NO_GO: "no-go"}.get(self.decision.exit_code, "refused")

    @property
    def violations(self) -> list:
        return [] if self.check is None else list(self.check.violations)

    @property
    def check_summary(self) -> dict:
        if self.check is None:
            return {"feasible": None, "status": "REFUSED"}
        d = self.check.to_dict()
        return {k: d[k] for k in ("feasible", "status", "tightest", "notes", "unchecked", "duration_s", "samples", "distribution",
                                  "required_margin_pct")}

    def describe_violations(self, limit: int = 3) -> str:
        """The verdict's reasons (the first ``limit``), or its headline for a go."""
        r = self.decision.reasons
        if not r:
            return self.decision.headline()
        more = len(r) - limit
        return "; ".join(r[:limit]) + (f"; and {more} more" if more > 0 else "")


def measure_and_fit(setup: Setup, source, recorder=None, iteration: int | None = None, *, on_refused=None,
                    prior: Estimate | None = None, reason: str = "first", label: str = "measurement 1") -> Measured:
    """Measure the wing, fit its posture, join it to the estimate ``prior`` (None: start
    one), and judge the estimate against the target.

    source: a measurement source (``.measure(nominal, allow_missing=, on_refused=)``).
    on_refused(kind, message, path): told of every refused tracker file (also recorded as
    a problem). reason: why this measurement is taken (recorded with the fit, as is what
    the estimate is made of); label: its name in the estimate. Raises
    :class:`~wingalign.session.tracker.MeasurementTimeout` or an InputError (too few
    points, collinear) before anything is fitted.
    """
    def refused(kind, message, path):
        if recorder is not None:
            recorder.problem(iteration, kind, message, {"file": path})
        if on_refused is not None:
            on_refused(kind, message, path)

    reading = source.measure(setup.nominal, allow_missing=setup.fit.allow_missing, on_refused=refused)
    mid = recorder.measurement(iteration, reading) if recorder is not None else None
    fit, single = fit_and_judge(setup, reading.points)
    est = first(fit, setup.target, label) if prior is None else update(prior, fit, setup.target, label)
    dev = judge_estimate(setup, est)
    info = {"reason": reason, "label": label, **est.to_dict(), "single": single.to_dict()}
    fid = recorder.fit(iteration, mid, fit, dev, estimate=info) if recorder is not None else None
    R, X = est.posture(setup.target)
    U = np.concatenate([X, closest_euler313(R, setup.target[3:])])
    return Measured(reading=reading, fit=fit, deviation=dev, posture=U, measurement_id=mid, fit_id=fid, estimate=est,
                    single=single, reason=reason)


def judge_estimate(setup: Setup, est: Estimate) -> Deviation:
    """The deviation of the estimated posture from the target, with its conformity probability."""
    R, X = est.posture(setup.target)
    return deviation(setup.nominal.names, setup.nominal.xyz, R, X, est.covariance, setup.target, setup.tolerance)


def fit_and_judge(setup: Setup, measured: PointSet):
    """(Fit, Deviation) of measured points against the setup's nominal points and target."""
    from dataclasses import replace

    from wingalign.metrology.thermal import thermal_request

    o = setup.fit
    pairs = pair_points(setup.nominal, measured, allow_missing=o.allow_missing)
    request, notes = thermal_request(cte=getattr(setup.cell, "cte", None), cte_source="the cell file", temperature=o.part_temperature,
                                     temperature_source="--part-temperature", file_temperature=measured.part_temperature,
                                     file_source=f"{measured.source}'s part temperature line", fit=o.fit_scale)
    fit = fit_pairs(pairs, lock=o.lock, k=o.k, reject=o.reject, max_reject=o.max_reject, reference=setup.target[3:], thermal=request)
    if notes:
        fit = replace(fit, notes=fit.notes + tuple(notes))
    s = 1.0 if fit.thermal is None else fit.thermal.scale  # the wing's points as they are now (a warm wing is larger)
    dev = deviation(setup.nominal.names, s * setup.nominal.xyz, fit.R, fit.X, fit.covariance, setup.target, setup.tolerance)
    return fit, dev


def plan_correction(setup: Setup, measured: Measured, recorder=None, iteration: int | None = None) -> Planned:
    """Plan the move from the measured posture to the target and check it (see the module text)."""
    import hashlib

    from wingalign.execute.program import SetpointProgram

    o = setup.plan
    start = np.asarray(measured.posture, dtype=float)
    target = np.asarray(setup.target if measured.target is None else measured.target, dtype=float)
    changes = {"start": start, "target": target, "path": o.path}
    if o.duration is not None:
        changes["duration"] = float(o.duration)
    if o.rate is not None:
        changes["rate"] = float(o.rate)
    cell = setup.cell.with_move(**changes)
    check, run, decision = judge_correction(cell, measured.fit, setup)
    go = decision.go
    program = SetpointProgram.from_cell(cell) if go else None
    plan_hash = program.plan_hash if go else hashlib.sha256(np.concatenate([start, target, [cell.move.duration]]).tobytes()).hexdigest()
    params = {**o.to_dict(), "duration": cell.move.duration, "rate": cell.move.rate, "servo_period": cell.servo.period}
    planned = Planned(cell=cell, run=run, check=check, program=program, decision=decision, start=start,
                      target=target, parameters=params, plan_hash=plan_hash)
    if recorder is not None:
        planned.plan_id = recorder.plan(iteration, measured.fit_id, planned)
        if not go:
            kind = "no_go" if planned.verdict == "no-go" else "plan_refused"
            recorder.problem(iteration, kind, f"the correction is not sent: {decision.headline()}",
                             {"verdict": decision.to_dict(), "violations": planned.violations})
    return planned


def judge_correction(cell, fit, setup: Setup):
    """(CheckResult or None, Run or None, Verdict) of the correcting move ``cell.move``
    planned from the measurement ``fit``: the one verdict (:func:`wingalign.check.verdict.combine`)
    of the measurement's findings (outliers not rejected, rms above ``setup.fit.max_rms``)
    and the check's (every limit, ``setup.plan.margin`` required), the limits required
    (never a go for a move whose limits nobody checked; the session offers no
    ``--allow-unchecked``). A check that refuses (too few samples, a non-finite value:
    :class:`~wingalign.model.errors.InputError`) gives the verdict "refused" (exit 2)."""
    from wingalign.check.limits import check_cell
    from wingalign.check.verdict import combine, from_measurement, refused

    measurement = from_measurement(fit, max_rms=setup.fit.max_rms)
    try:
        check, run = check_cell(cell, distribution=setup.plan.distribution, margin=setup.plan.margin)
    except InputError as exc:
        return None, None, refused(f"the correction cannot be checked: {exc}")
    return check, run, combine(measurement, check.verdict_findings(), require=("limits",), offer=False)


def execute_plan(link, planned: Planned, recorder=None, iteration: int | None = None, *, approved_by: str, controller: str = "",
                 on_feedback=None, should_stop=None):
    """Send a "go" plan through ``link`` (approved by ``approved_by``); returns the
    :class:`~wingalign.execute.ExecutionRecord`. Raises :class:`NotGo` for any other
    verdict (nothing is sent). Every command and state change goes to a journal file
    (fsync'ed as it happens) when the recorder gives one; the whole record is recorded
    when the execution ends. A :class:`~wingalign.execute.program.ProgramError` (start
    offset beyond the limit, refused program) is recorded and raised; nothing moved."""
    from wingalign.execute.program import ProgramError
    from wingalign.execute.record import ExecutionRecord

    if planned.verdict != "go" or planned.program is None:
        raise NotGo(f"plan verdict is {planned.verdict!r}: not sent ({planned.describe_violations()})")
    if not approved_by:
        raise InputError("a move needs the name of whoever approved it")
    eid = recorder.begin_execution(iteration, planned.plan_id, controller, approved_by) if recorder is not None else None
    record = ExecutionRecord(axes=planned.program.axes, plan_hash=planned.plan_hash, endpoint=controller)
    journal = recorder.journal_path(eid) if recorder is not None and hasattr(recorder, "journal_path") else None
    if journal is not None:
        record.open_journal(journal)
    try:
        record = link.execute(planned.program, on_feedback=on_feedback, should_stop=should_stop, record=record,
                              max_start_offset=planned.parameters.get("max_start_offset", 1e-3))
    except ProgramError as exc:
        record.note(f"refused before anything moved: {exc}")
        record.stop_reason = f"refused: {exc}"
        _finish(recorder, eid, record, journal)
        raise
    _finish(recorder, eid, record, journal)
    return record


def _finish(recorder, eid, record, journal) -> None:
    record.close_journal()
    if recorder is not None:
        recorder.end_execution(eid, record)
