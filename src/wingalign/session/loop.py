"""The whole alignment loop: measure, estimate, (in tolerance? stop) measure again or move, again.

:func:`align` runs the steps of :mod:`wingalign.session.steps` until the wing is shown in
tolerance, or no measurement (``max_measurements``: every tracker use counts) or useful
step is left. Every step is recorded (through the recorder) before the next.

Each measurement is joined to the session's posture estimate
(:mod:`wingalign.session.estimate`: the readings of a still wing averaged, what was known
before a move carried across it, a reading that disagrees with the prediction starting
the estimate afresh); the estimate is judged (its conformity probability,
:mod:`wingalign.session.tolerance`), and :func:`wingalign.session.decide.next_step`
decides: done, move (the estimated offset is real and a move leaves less than now), or
measure again (to confirm, to average). After the first measurement (before anything
moves) the session asks whether the tolerance can be shown at all
(:func:`wingalign.session.decide.feasibility`): if not, it is refused (exit 2), saying
what can be shown and what would help.

Outcomes and exit codes (the ``wingalign align`` command's):

- ``in_tolerance`` (0): the estimate shows the wing in tolerance with the required
  confidence;
- ``not_reached`` (1): still not shown in tolerance when no measurement, or no move where
  one is needed, is left;
- ``refused`` (2): the tolerance cannot be shown with this tracker, points and
  ``max_measurements`` (recorded as stopped with exit code 2; nothing moved);
- ``stopped`` (1): a step could not go on (no usable measurement in time, a plan whose
  verdict is not "go": a broken limit, nothing checked, a measurement outlier, a check
  that refused the move; a declined approval, a move the controller or the supervision stopped,
  a start offset beyond the limit); the reason is recorded; ``stopped`` (3): the link to
  the controller was lost.

An iteration is one measurement and then one of: done, a correcting move, a measurement
again. The correction's go/no-go is the one verdict of every command
(:mod:`wingalign.check.verdict`, computed by
:func:`~wingalign.session.steps.plan_correction`); when its only failing part is the
measurement (an outlier score above k sigma that was not rejected: about 4 % of the
virtual tracker's readings of the paper's eight points at k = 3, or the rms above
``--max-rms``), nothing moves and the next iteration measures again, at most
:data:`REMEASURE` times in a row, then the session stops.

With a join (``setup.join``, :mod:`wingalign.session.join`) each measurement reads the
mating part too; the wing's and the mating part's readings are carried as one estimate
each (the mating part's kept across the wing's moves, restarted when its consistency
test says it moved: recorded as the problem ``mating_moved``), the mating part's estimate
sets the target; in tolerance is every key characteristic in its zone with the required
confidence, and :func:`wingalign.session.decide.join_step` decides measure or move by
the same rule; when no posture of the wing can bring every characteristic into its zone
(the fit to tolerance's objective above 1) the session stops (nothing moves).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from wingalign.model.errors import InputError
from wingalign.session import rule
from wingalign.session.join import combined_nominal
from wingalign.session.rule import REMEASURE
from wingalign.session.steps import Setup, execute_plan, plan_correction

__all__ = ["Outcome", "align", "EXIT_CODES", "REMEASURE"]

EXIT_CODES = {"in_tolerance": 0, "not_reached": 1, "stopped": 1, "refused": 2, "link_lost": 3}
#: a correction whose only no-go is the measurement (an outlier not rejected, the rms above
#: --max-rms) is not sent and the wing is measured again, at most this many times in a row
#: (:data:`wingalign.session.rule.REMEASURE`)


@dataclass
class Outcome:
    """outcome: in_tolerance, not_reached, refused or stopped; exit_code 0/1/2/3; reason
    (None when in tolerance); moves: correcting moves made in this run; measurements:
    tracker uses of this run; iterations: [{"number", "measurement_reason",
    "deviation_max" (m), "angle", "confidence", "in_tolerance", "next" (the next step in
    words), "plan_verdict", "execution_completed"}] of this run; last: the last
    :class:`Measured`; feasibility: the :class:`~wingalign.session.decide.Feasibility`
    found after the first measurement."""

    outcome: str
    exit_code: int
    reason: str | None
    moves: int = 0
    measurements: int = 0
    iterations: list = field(default_factory=list)
    last: object = None
    feasibility: object = None


def _joints(link):
    st = link.status()
    return st.joint_dict() if hasattr(st, "joint_dict") else None


def align(setup: Setup, source, link, recorder, *, approve, controller: str = "", first_number: int = 0, moves_done: int = 0,
          measurements_done: int = 0, on_event=None, on_feedback=None, should_stop=None) -> Outcome:
    """Iterate until in tolerance (see the module text); returns an :class:`Outcome`.

    source: measurement source; link: :class:`wingalign.execute.Link`; recorder: a
    :class:`~wingalign.session.recorder.Recorder` whose session has begun.
    approve(planned, measured) -> the approver's name, or None to decline the move.
    first_number, moves_done, measurements_done: where a resumed session goes on (its
    iteration count; the moves and measurements already made count towards
    ``max_iterations`` and ``max_measurements``; the estimate starts afresh: the wing
    may have moved).
    on_event(kind, info): "measuring" (info "waiting_for": what a tracker folder waits
    for, or None; "reason"), "measured" (info "measured", "step": the
    :class:`~wingalign.session.decide.Step`), "feasibility", "planned", "executing",
    "executed", "refused" for a live display. on_feedback(sample) and should_stop() go to the link.
    """
    from wingalign.execute.link import LinkLost
    from wingalign.execute.program import ProgramError
    from wingalign.session.tracker import MeasurementTimeout

    tell = on_event or (lambda kind, info: None)
    out = Outcome("stopped", 1, None)
    number = first_number
    prog = rule.Progress(measurements=measurements_done, moves=moves_done)

    def finish(outcome, reason, code, it=None, step=None, kind="stopped"):
        if it is not None:
            recorder.end_iteration(it, step or outcome)
        if reason is not None and kind is not None and outcome != "not_reached":
            recorder.problem(it, kind, reason)
        recorder.end_session("stopped" if outcome == "refused" else outcome, reason, code)
        out.outcome, out.reason, out.exit_code = outcome, reason, code
        out.moves, out.measurements = prog.moves - moves_done, prog.measurements - measurements_done
        return out

    while True:
        if hasattr(source, "arm"):  # a tracker folder: the measurement is asked from the iteration's record on
            source.arm()
        try:
            it = recorder.begin_iteration(number, _joints(link))
        except LinkLost as exc:
            return finish("stopped", f"link lost: {exc}", 3, kind="link_lost")
        row = {"number": number, "measurement_reason": prog.reason, "plan_verdict": None, "execution_completed": None}
        out.iterations.append(row)
        wait = getattr(source, "waiting_for", None)
        asked = setup.nominal if setup.join is None else combined_nominal(setup)  # a join: both parts in one reading
        tell("measuring", {"number": number, "reason": prog.reason, "waiting_for": wait(asked) if wait is not None else None})
        refused = lambda k, msg, p: tell("refused", {"kind": k, "message": msg})  # noqa: E731
        try:
            meas = rule.measure(setup, source, recorder, it, prog, on_refused=refused)
        except MeasurementTimeout as exc:
            return finish("stopped", str(exc), 1, it, "no measurement", kind="timeout")
        except InputError as exc:
            return finish("stopped", f"measurement not usable: {exc}", 1, it, "measurement not usable", kind="measurement")
        dev = meas.deviation
        out.last = meas
        had_feasibility = prog.feasibility is not None
        step = rule.decide(setup, meas, recorder, it, prog, number=number)
        if prog.feasibility is not None and not had_feasibility:
            out.feasibility = prog.feasibility
            tell("feasibility", {"feasibility": prog.feasibility})
        if step.action == "refused":
            row.update(deviation_max=dev.max, angle=dev.angle, confidence=dev.confidence, in_tolerance=False, next="refused")
            return finish("refused", step.reason, 2, it, "refused: floor", kind="tolerance_floor")
        row.update(deviation_max=dev.max, angle=dev.angle, confidence=dev.confidence, in_tolerance=dev.in_tolerance,
                   next=step.words)
        tell("measured", {"number": number, "measured": meas, "step": step})
        if step.action == "done":
            return finish("in_tolerance", None, 0, it, "done: in tolerance")
        if step.action == "stop" and meas.joined is not None and meas.joined.target.objective > 1:
            return finish("stopped", step.reason, 1, it, "zones unreachable", kind="zones_unreachable")
        if step.action == "stop":
            return finish("not_reached", step.reason, 1, it, "done: not reached")
        if step.action == "measure":
            recorder.end_iteration(it, "measure: " + step.measure.split()[-1])  # at most 20 characters
            number += 1
            continue
        planned = plan_correction(setup, meas, recorder, it)
        row["plan_verdict"] = planned.verdict
        tell("planned", {"number": number, "planned": planned})
        if rule.remeasure_after_no_go(setup, planned, prog):
            recorder.end_iteration(it, "no-go: re-measure")
            number += 1
            continue
        if planned.verdict != "go":  # the one verdict (wingalign.check.verdict) says no-go, or refused the check
            return finish("stopped", f"the correction was not sent: {planned.decision.headline()}", 1, it,
                          planned.verdict, kind=None)  # plan_correction recorded the problem
        who = approve(planned, meas)
        if not who:
            return finish("stopped", "the move was not approved", 1, it, "declined", kind="declined")
        recorder.approval(planned.plan_id, who)
        tell("executing", {"number": number, "planned": planned})
        try:
            rec = execute_plan(link, planned, recorder, it, approved_by=who, controller=controller, on_feedback=on_feedback,
                               should_stop=should_stop)
        except ProgramError as exc:
            return finish("stopped", f"the controller did not take the move: {exc}", 1, it, "refused", kind="refused")
        except LinkLost as exc:
            return finish("stopped", f"link lost: {exc}", 3, it, "link lost", kind="link_lost")
        rule.moved(setup, planned, prog)  # counted, and what was known carried across it
        out.moves = prog.moves - moves_done
        row["execution_completed"] = bool(rec.completed)
        tell("executed", {"number": number, "record": rec})
        if rec.link_lost_at is not None:
            return finish("stopped", f"link lost at t = {rec.link_lost_at:.3f} s of the move: the controller stops the axes "
                                     "itself (watchdog); re-measure before going on", 3, it, "link lost", kind="link_lost")
        if not rec.completed:
            return finish("stopped", f"the move stopped: {rec.stop_reason}", 1, it, "move stopped", kind="move_stopped")
        recorder.end_iteration(it, "executed")
        number += 1
