"""The measure-or-move rule after each measurement: the one home of the per-step decision.

Both the command-line loop (:func:`wingalign.session.loop.align`) and the station
(:mod:`wingalign.station.alignment`, step by step across web requests) call these
functions, so both judge the same estimate with the same confidence and stop level,
refuse the same tolerance floor and keep the same budgets:

- :func:`measure`: a measurement joined to the session's posture estimate
  (:mod:`wingalign.session.estimate`), counted against ``max_measurements``, recorded with
  why it was taken (first, after a move, to confirm, to average, after an outlier); an
  estimate started afresh (a measurement that disagrees with the prediction) is recorded
  as a problem "inconsistent";
- :func:`floor_check`: after the first measurement, before anything moves, can the
  tolerance be shown at all (:func:`wingalign.session.decide.feasibility`), and is the
  session refused (the floor above the tolerance and the first measurement not already
  showing it in);
- :func:`decide`: the next step (:func:`wingalign.session.decide.next_step`, or
  :func:`~wingalign.session.decide.join_step` with a join), recorded as a "next_step" event
  with its words ("measure again: 2 of 3 to average") before it is returned; "refused" when
  the floor check refuses;
- :func:`remeasure_after_no_go`: a correction whose only no-go is the measurement (an
  outlier not rejected, the rms above its gate) is not sent and the wing is measured again,
  at most :data:`REMEASURE` times in a row;
- :func:`moved`: a completed correcting move counted, and the estimate carried across it
  (:func:`~wingalign.session.estimate.predict_move`).

:class:`Progress` holds what a session has done so far; it is the only state these
functions keep.
"""
from __future__ import annotations

from dataclasses import dataclass

from wingalign.session.decide import Feasibility, Step, feasibility, join_step, next_step
from wingalign.session.estimate import Estimate, predict_move

__all__ = ["Progress", "REMEASURE", "measure", "floor_check", "decide", "remeasure_after_no_go", "moved", "measurement_only"]

#: a correction whose only no-go is the measurement is not sent and the wing measured
#: again, at most this many times in a row
REMEASURE = 2


@dataclass
class Progress:
    """What a session has done: measurements (tracker uses) and moves (correcting moves)
    so far, counted against ``max_measurements`` and ``max_iterations``; estimate: the
    wing's posture estimate carried (None before the first measurement; with a join,
    about the wing's nominal target); mating: with a join, the mating part's posture
    estimate, kept across the wing's moves until a reading disagrees with it; reason:
    why the next measurement is taken; feasibility: found after the first measurement;
    remeasured: measurements again in a row after a measurement-only no-go."""

    measurements: int = 0
    moves: int = 0
    estimate: Estimate | None = None
    mating: Estimate | None = None
    reason: str = "first"
    feasibility: Feasibility | None = None
    remeasured: int = 0


def measure(setup, source, recorder, iteration, progress: Progress, *, on_refused=None):
    """Measure (see the module text): the :class:`~wingalign.session.steps.Measured`,
    with ``progress`` counted and its estimate the new one. Raises as
    :func:`~wingalign.session.steps.measure_and_fit` does (nothing counted then)."""
    from wingalign.session.join import measure_join
    from wingalign.session.steps import measure_and_fit

    if setup.join is None:
        meas = measure_and_fit(setup, source, recorder, iteration, prior=progress.estimate, reason=progress.reason,
                               label=f"measurement {progress.measurements + 1}", on_refused=on_refused)
    else:  # a join: the wing's and the mating part's estimates carried (the target moves with the part)
        meas = measure_join(setup, source, recorder, iteration, prior=progress.estimate, mating_prior=progress.mating,
                            reason=progress.reason, label=f"measurement {progress.measurements + 1}", on_refused=on_refused)
        progress.mating = meas.joined.estimate
    progress.measurements += 1
    progress.estimate = est = meas.estimate
    if est is not None and est.reset:
        recorder.problem(iteration, "inconsistent", est.notes[0], {"nis": est.nis, "dof": est.dof})
    mest = progress.mating  # set by a join's measurement only
    if mest is not None and mest.reset:  # a mating part that drifts or settles is seen
        recorder.problem(iteration, "mating_moved", mest.notes[0], {"nis": mest.nis, "dof": mest.dof, "moved": meas.joined.moved})
    return meas


def floor_check(setup, fit, deviation) -> tuple[Feasibility, bool]:
    """(feasibility, refused) from the first measurement's ``fit`` (its covariance: the
    tracker model, station, points) and its ``deviation``: refused when the tolerance
    cannot be shown within ``max_measurements`` and the measurement does not show it in."""
    feas = feasibility(setup, fit.covariance, setup.max_measurements, setup.move, points=len(fit.names))
    return feas, (not feas.ok and not deviation.in_tolerance)


def decide(setup, meas, recorder, iteration, progress: Progress, *, number: int, actor: str = "session") -> Step:
    """The next step after ``meas`` (see the module text), recorded (a "feasibility" event
    after the first measurement, then the "next_step" event) before it is returned."""
    dev = meas.deviation
    if setup.join is None and progress.feasibility is None:  # before anything moves: can this tolerance be shown at all?
        progress.feasibility, refused = floor_check(setup, meas.fit, dev)
        recorder.event("feasibility", actor, progress.feasibility.to_dict())
        if refused:
            step = Step("refused", progress.feasibility.words, None, "refused: the tolerance cannot be shown")
            recorder.event("next_step", actor, {"iteration": number, "action": step.action, "words": step.words,
                                                "reason": step.reason})
            return step
    if setup.join is None:
        step = next_step(setup, progress.estimate, dev, measurements=progress.measurements, moves=progress.moves,
                         max_measurements=setup.max_measurements, max_moves=setup.max_iterations,
                         move_uncertainty=setup.move, needed=getattr(progress.feasibility, "needed", None))
    else:
        step = join_step(setup, dev, meas.joined, measurements=progress.measurements, moves=progress.moves,
                         max_measurements=setup.max_measurements, max_moves=setup.max_iterations, move_uncertainty=setup.move)
    recorder.event("next_step", actor, {"iteration": number, "action": step.action, "words": step.words, "reason": step.reason})
    if step.action == "measure":
        progress.reason = step.measure
    return step


def measurement_only(decision) -> bool:
    """True when a no-go's only failing findings are the measurement's (an outlier not
    rejected, the rms above its gate): every limit of the correction held."""
    bad = [f for f in decision.findings if not f.ok]
    return bool(bad) and all(f.part == "measurement" for f in bad) and "limits" in decision.checked


def remeasure_after_no_go(setup, planned, progress: Progress) -> bool:
    """After a plan: True when its no-go is the measurement's only and the wing is to be
    measured again (``progress.reason`` set to "after an outlier"); a go resets the count."""
    if planned.verdict == "go":
        progress.remeasured = 0
        return False
    if measurement_only(planned.decision) and progress.remeasured < REMEASURE and progress.measurements < setup.max_measurements:
        progress.remeasured += 1  # what the verdict advises for an outlier: re-measure (nothing moved)
        progress.reason = "after an outlier"
        return True
    return False


def _delta(U, target):
    """The posture U (6,) (m, rad Euler 313) as a perturbation (6,) of the target."""
    from wingalign.core.rotations import euler313_to_matrix
    from wingalign.metrology.stats import perturbation

    return perturbation(euler313_to_matrix(U[3:]), U[:3], euler313_to_matrix(target[3:]), target[:3])


def moved(setup, planned, progress: Progress) -> None:
    """A completed correcting move: counted; the estimate shifted by it and widened by its
    stated uncertainty (``setup.move``); the next measurement "after a move"."""
    progress.moves += 1
    if progress.estimate is not None:
        target = setup.target
        progress.estimate = predict_move(progress.estimate, _delta(planned.start, target), _delta(planned.target, target),
                                         setup.move, f"move {progress.moves}")
    progress.reason = "after a move"
