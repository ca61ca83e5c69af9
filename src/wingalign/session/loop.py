"""The whole alignment loop: measure, fit, (in tolerance? stop) plan, check, execute, again.

:func:`align` runs the steps of :mod:`wingalign.session.steps` until the wing is in
tolerance or ``max_iterations`` correcting moves were made (then one more measurement
judges the last move). Every step is recorded (through the recorder) before the next.

Outcomes and exit codes (the ``wingalign align`` command's):

- ``in_tolerance`` (0): a measurement says the wing is in tolerance with the required
  confidence;
- ``not_reached`` (1): still out of tolerance after ``max_iterations`` moves;
- ``stopped`` (1): a step could not go on (no usable measurement in time, a plan whose
  verdict is not "go": a broken limit, nothing checked, a measurement outlier, a check
  that refused the move; a declined approval, a move the controller or the supervision stopped,
  a start offset beyond the limit); the reason is recorded; ``stopped`` (3): the link to
  the controller was lost.

An iteration is one measurement and, unless it is in tolerance, one correcting move. The
correction's go/no-go is the one verdict of every command (:mod:`wingalign.check.verdict`,
computed by :func:`~wingalign.session.steps.plan_correction`); when its only failing part
is the measurement (an outlier score above k sigma that was not rejected: about 4 % of
the virtual tracker's readings of the paper's eight points at k = 3, or the rms above
``--max-rms``), nothing moves and the next iteration measures again, at most
:data:`REMEASURE` times in a row, then the session stops.

With a join (``setup.join``, :mod:`wingalign.session.join`) each measurement reads the
mating part too and sets that iteration's target; in tolerance is every key
characteristic in its zone with the required confidence; when no posture of the wing
can bring every characteristic into its zone (the fit to tolerance's objective above 1)
the session stops (nothing moves).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from wingalign.model.errors import InputError
from wingalign.session.join import combined_nominal, measure_join, unreachable_zones
from wingalign.session.steps import Setup, execute_plan, measure_and_fit, plan_correction

__all__ = ["Outcome", "align", "EXIT_CODES"]

EXIT_CODES = {"in_tolerance": 0, "not_reached": 1, "stopped": 1, "link_lost": 3}
#: a correction whose only no-go is the measurement (an outlier not rejected, the rms above
#: --max-rms) is not sent and the wing is measured again, at most this many times in a row
REMEASURE = 2


@dataclass
class Outcome:
    """outcome: in_tolerance, not_reached or stopped; exit_code 0/1/3; reason (None when
    in tolerance); moves: correcting moves made in this run; iterations: [{"number",
    "deviation_max" (m), "angle", "confidence", "in_tolerance", "plan_verdict",
    "execution_completed"}] of this run; last: the last :class:`Measured`."""

    outcome: str
    exit_code: int
    reason: str | None
    moves: int = 0
    iterations: list = field(default_factory=list)
    last: object = None


def _measurement_only(decision) -> bool:
    """True when a no-go's only failing findings are the measurement's (an outlier not
    rejected, the rms above its gate): every limit of the correction held."""
    bad = [f for f in decision.findings if not f.ok]
    return bool(bad) and all(f.part == "measurement" for f in bad) and "limits" in decision.checked


def _joints(link):
    st = link.status()
    return st.joint_dict() if hasattr(st, "joint_dict") else None


def align(setup: Setup, source, link, recorder, *, approve, controller: str = "", first_number: int = 0, moves_done: int = 0,
          on_event=None, on_feedback=None, should_stop=None) -> Outcome:
    """Iterate until in tolerance (see the module text); returns an :class:`Outcome`.

    source: measurement source; link: :class:`wingalign.execute.Link`; recorder: a
    :class:`~wingalign.session.recorder.Recorder` whose session has begun.
    approve(planned, measured) -> the approver's name, or None to decline the move.
    first_number, moves_done: where a resumed session goes on (its iteration count and
    the moves already made count towards ``max_iterations``).
    on_event(kind, info): "measuring" (info "waiting_for": what a tracker folder waits
    for, or None), "measured", "planned", "executing", "executed", "refused" for a live display. on_feedback(sample) and should_stop() go to the link.
    """
    from wingalign.execute.link import LinkLost
    from wingalign.execute.program import ProgramError
    from wingalign.session.tracker import MeasurementTimeout

    tell = on_event or (lambda kind, info: None)
    out = Outcome("stopped", 1, None)
    number, moves = first_number, moves_done
    remeasured = 0

    def finish(outcome, reason, code, it=None, step=None, kind="stopped"):
        if it is not None:
            recorder.end_iteration(it, step or outcome)
        if reason is not None and kind is not None and outcome != "not_reached":
            recorder.problem(it, kind, reason)
        recorder.end_session(outcome, reason, code)
        out.outcome, out.reason, out.exit_code = outcome, reason, code
        return out

    while True:
        try:
            it = recorder.begin_iteration(number, _joints(link))
        except LinkLost as exc:
            return finish("stopped", f"link lost: {exc}", 3, kind="link_lost")
        row = {"number": number, "plan_verdict": None, "execution_completed": None}
        out.iterations.append(row)
        wait = getattr(source, "waiting_for", None)
        asked = setup.nominal if setup.join is None else combined_nominal(setup)  # a join: both parts in one reading
        tell("measuring", {"number": number, "waiting_for": wait(asked) if wait is not None else None})
        measure = measure_and_fit if setup.join is None else measure_join
        try:
            meas = measure(setup, source, recorder, it, on_refused=lambda k, msg, p: tell("refused", {"kind": k, "message": msg}))
        except MeasurementTimeout as exc:
            return finish("stopped", str(exc), 1, it, "no measurement", kind="timeout")
        except InputError as exc:
            return finish("stopped", f"measurement not usable: {exc}", 1, it, "measurement not usable", kind="measurement")
        dev = meas.deviation
        out.last = meas
        row.update(deviation_max=dev.max, angle=dev.angle, confidence=dev.confidence, in_tolerance=dev.in_tolerance)
        tell("measured", {"number": number, "measured": meas})
        if dev.in_tolerance:
            out.moves = moves - moves_done
            return finish("in_tolerance", None, 0, it, "done: in tolerance")
        if meas.joined is not None and meas.joined.target.objective > 1:  # no posture meets every zone: moving cannot help
            return finish("stopped", unreachable_zones(meas.joined), 1, it, "zones unreachable", kind="zones_unreachable")
        if moves >= setup.max_iterations:
            out.moves = moves - moves_done
            reason = (f"not in tolerance after {moves} correcting moves (--max-iterations {setup.max_iterations}): largest "
                      f"deviation {dev.max * 1e3:.4f} mm, confidence {dev.confidence:.3f}")
            return finish("not_reached", reason, 1, it, "done: not reached")
        planned = plan_correction(setup, meas, recorder, it)
        row["plan_verdict"] = planned.verdict
        tell("planned", {"number": number, "planned": planned})
        if planned.verdict != "go":  # the one verdict (wingalign.check.verdict) says no-go, or refused the check
            if _measurement_only(planned.decision) and remeasured < REMEASURE:
                remeasured += 1  # what the verdict advises for an outlier: re-measure (nothing moved)
                recorder.end_iteration(it, "no-go: re-measure")
                number += 1
                continue
            return finish("stopped", f"the correction was not sent: {planned.decision.headline()}", 1, it,
                          planned.verdict, kind=None)  # plan_correction recorded the problem
        remeasured = 0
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
        moves += 1
        out.moves = moves - moves_done
        row["execution_completed"] = bool(rec.completed)
        tell("executed", {"number": number, "record": rec})
        if rec.link_lost_at is not None:
            return finish("stopped", f"link lost at t = {rec.link_lost_at:.3f} s of the move: the controller stops the axes "
                                     "itself (watchdog); re-measure before going on", 3, it, "link lost", kind="link_lost")
        if not rec.completed:
            return finish("stopped", f"the move stopped: {rec.stop_reason}", 1, it, "move stopped", kind="move_stopped")
        recorder.end_iteration(it, "executed")
        number += 1
