"""The station's hands on the alignment loop (:mod:`wingalign.session.steps`).

A new session: the uploaded point files are read and fitted first (bad input is a 422
naming the field, and nothing is recorded), then the session is begun in the records,
measured (the upload is its first measurement, its raw file kept next to the records),
fitted, and the next step decided by the same rule as ``wingalign align``
(:mod:`wingalign.session.rule`): the session's posture estimate (every measurement of a
still wing averaged, what was known carried across each move) judged by its conformity
probability, then done, measure again, move or stop. A tolerance below what the tracker
and points can show is refused on the form (a FieldError naming "tolerance") before
anything is recorded. "Measure again" (to confirm, to average): on the virtual cell the
station measures again itself (its virtual tracker); on a real cell the session waits,
"awaiting_measurement", for another upload, and the page says the rule's words
("measure again: 2 of 3 to average"). "Move": the correction is planned from the
estimate and checked; a "go" plan then waits, in this server's memory (:class:`Pending`),
for an engineer's approval (``DatabaseRecorder.approval``) and then for an operator to
start it (``execute_plan`` through the link, in a background thread). After a completed
move the wing is measured again (the virtual tracker, or an upload), and the rule decides
again. The budgets (``max_measurements``: every tracker use counts; ``max_iterations``
correcting moves) end the session "not reached" with the reason in words.

A session waiting in a server that stopped shows as "interrupted" (its owner process is
gone): it cannot be approved or started from another process; ``wingalign align
--resume`` continues it.
"""
from __future__ import annotations

import contextlib
import math
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wingalign.model.errors import InputError
from wingalign.station.actions import Conflict, FieldError

__all__ = ["Pending", "Alignments", "UploadSource", "sample_of"]


class UploadSource:
    """A measurement source that gives the uploaded file once (a session's first reading)."""

    def __init__(self, points, name: str, raw: bytes):
        self.points, self.name, self.raw = points, name, raw

    def describe(self) -> str:
        return f"upload {self.name}"

    def measure(self, nominal, *, allow_missing: bool = False, on_refused=None):
        from wingalign.session.tracker import Reading

        return Reading(points=self.points, source=f"upload: {self.name}", raw=self.raw, raw_name=self.name,
                       instrument="laser tracker (uploaded file)")


@dataclass
class Pending:
    """A session this server drives: setup, recorder, the current iteration (its record id
    and number), the measurement, the plan (and who approved it), the link and the
    virtual cell (None on a real controller)."""

    setup: object
    recorder: object
    iteration: int
    number: int
    measured: object
    planned: object
    link: object
    virtual_cell: object
    controller: str
    approved_by: str | None = None
    progress: object = None  # wingalign.session.rule.Progress: tracker uses, moves, the estimate carried
    step: object = None  # the rule's step after the last measurement (wingalign.session.decide.Step)
    running: bool = False  # its move was handed to the station's move thread
    ended: bool = False  # ended by an engineer while waiting (Alignments.end)


def sample_of(axes, s: dict) -> dict:
    """A feedback sample of the link as the live stream sends it (SI, by axis name): t s,
    joint and following_error {axis: m}, internal_force N and cup_margin N (the least cup
    margin, both estimated from the sample's torques by the link's supervision; None where
    not known), state."""
    def by_axis(key):
        v = np.ravel(np.asarray(s.get(key, ()), dtype=float))
        return {a: (float(x) if math.isfinite(x) else None) for a, x in zip(axes, v)}

    def scalar(key):
        v = s.get(key)
        return None if v is None or not math.isfinite(float(v)) else float(v)

    return {"t": float(s.get("t", 0.0)), "joint": by_axis("act_pos"), "following_error": by_axis("following_error"),
            "internal_force": scalar("internal_force"), "cup_margin": scalar("cup_margin"), "state": str(s.get("state", ""))}


def _refuse_floor(setup, fit, dev) -> None:
    """FieldError "tolerance" when the tolerance cannot be shown with this tracker, these
    points and ``max_measurements`` (:func:`wingalign.session.rule.floor_check`): said in
    words, what can be shown and what would help, before anything is recorded."""
    from wingalign.session.rule import floor_check

    feas, refused = floor_check(setup, fit, dev)
    if refused:
        raise FieldError("tolerance", feas.words)


def _read_upload(field: str, name: str, data: bytes, unit: str):
    """The PointSet of an uploaded file (FieldError naming ``field`` if it is not one),
    its source the upload's (safe) name, its ``description`` how it was read ("SA ASCII
    export (tab-separated), mm ('units:' comment, line 2), 8 points"): the records keep it
    (the session's nominal, a measurement's "file_read" event) and the page shows it."""
    from dataclasses import replace

    from wingalign.metrology.pointfile import read_points

    with tempfile.TemporaryDirectory(prefix="wingalign-upload-") as tmp:
        path = Path(tmp) / name
        path.write_bytes(data)
        try:
            ps = read_points(path, default=unit)  # a file that states its unit is read in it
        except InputError as exc:
            raise FieldError(field, str(exc).replace(str(path), name)) from None
    return replace(ps, source=name)  # not the temporary folder's path


class Alignments:
    """The sessions this server drives (see the module text)."""

    def __init__(self, records, settings):
        self.records, self.settings = records, settings
        self._pending: dict[int, Pending] = {}
        self._lock = threading.Lock()

    def pending(self, session_id: int) -> Pending | None:
        with self._lock:
            return self._pending.get(session_id)

    def _sim(self, start_posture):
        from wingalign.session.connect import SimSettings

        return SimSettings(seed=self.settings.virtual_seed, start_posture=tuple(float(v) for v in start_posture),
                           speed=self.settings.speed)

    def _setup(self, cell, nominal, form):
        from wingalign.session.steps import Setup
        from wingalign.session.tolerance import Tolerance

        t = form.target_mm_deg
        target = np.array([t[0] * 1e-3, t[1] * 1e-3, t[2] * 1e-3, *np.radians(t[3:])], dtype=float)
        angle = None if form.angle_tolerance_deg is None else math.radians(form.angle_tolerance_deg)
        return Setup(cell=cell, nominal=nominal, target=target, tolerance=Tolerance(position=form.tolerance_mm * 1e-3, angle=angle),
                     max_measurements=self.settings.max_measurements, max_iterations=self.settings.max_iterations)

    def create(self, actor: str, cell, form, files: dict) -> int:
        """Begin, measure, fit, judge, plan and check a session; its id."""
        from wingalign.execute.link import LinkLost
        from wingalign.metrology.pointfile import length_unit
        from wingalign.session.connect import make_link
        from wingalign.session.hold import CellBusy
        from wingalign.session.recorder import DatabaseRecorder
        from wingalign.session.resume import session_info
        from wingalign.session.rule import Progress, measure
        from wingalign.session.steps import fit_and_judge

        try:
            length_unit(form.unit)
        except InputError as exc:
            raise FieldError("unit", str(exc)) from None
        nominal = _read_upload("nominal", *files["nominal"], form.unit)
        measured = _read_upload("measured", *files["measured"], form.unit)
        setup = self._setup(cell, nominal, form)
        try:
            fit, dev = fit_and_judge(setup, measured)  # refuse unusable files before anything is recorded
        except InputError as exc:
            raise FieldError("measured", str(exc)) from None
        _refuse_floor(setup, fit, dev)
        controller = "sim" if self.settings.controller == "virtual" else self.settings.controller
        sim = self._sim(np.concatenate([fit.X, fit.euler313]))
        # the session holds its cell in the database from begin to end (session.hold), as align
        # does: a second session of the cell, from this station, another or align, is refused
        rec = DatabaseRecorder(self.records)
        try:
            sid = rec.begin_session(session_info(setup, operator=actor, tracker="sim" if controller == "sim" else "upload",
                                                 controller=controller, settings={"station": True, "sim": sim.to_dict()}))
        except CellBusy as exc:
            raise Conflict(str(exc)) from None
        link = None
        try:
            it = rec.begin_iteration(0, None)
            progress = Progress()
            meas = measure(setup, UploadSource(measured, files["measured"][0], files["measured"][1]), rec, it, progress)
            link, vc = make_link(controller, cell, sim, user=self.settings.controller_user,
                                 password=self.settings.controller_password)
            self._follow(sid, Pending(setup, rec, it, 0, meas, None, link, vc, controller, progress=progress))
        except BaseException as exc:  # the session could not be begun in full: ended, its cell released
            with self._lock:
                self._pending.pop(sid, None)
            with contextlib.suppress(Exception):
                if rec.hold is not None:
                    rec.end_session("stopped", f"the station could not begin the session: {exc}", 1)
            self._drop(sid, Pending(setup, rec, 0, 0, None, None, link, None, controller))
            if isinstance(exc, (LinkLost, InputError)):  # the controller unreachable, refusing or unlike the cell
                raise Conflict(f"session {sid} stopped before its plan: {exc}") from None
            raise
        return sid

    def _follow(self, sid: int, p: Pending) -> Pending:
        """Decide after ``p``'s measurement; on the virtual cell, measure again as long as
        the rule says so (its virtual tracker). The session's last :class:`Pending`."""
        from wingalign.session.rule import measure
        from wingalign.session.tracker import VirtualSource

        nxt = self._judge_and_plan(p, sid)
        while nxt is not None and p.virtual_cell is not None:  # measure again: the station's own tracker
            p = nxt
            try:
                p.measured = measure(p.setup, VirtualSource(p.virtual_cell), p.recorder, p.iteration, p.progress)
            except InputError as exc:  # too few points seen (dropouts): as the loop, the session stops (nothing moves)
                self._end(sid, p, "stopped", f"measurement not usable: {exc}", 1, "measurement not usable")
                return p
            nxt = self._judge_and_plan(p, sid)
        return p

    def _judge_and_plan(self, p: Pending, sid: int) -> Pending | None:
        """The rule's next step (:func:`wingalign.session.rule.decide`, recorded): done,
        stop, refused -> end; measure again -> the next iteration, waiting for its
        measurement (returned); move -> plan and check from the estimate: go -> wait for
        approval; a measurement-only no-go -> measure again; another no-go -> end."""
        from wingalign.session.rule import decide, remeasure_after_no_go
        from wingalign.session.steps import plan_correction

        p.step = step = decide(p.setup, p.measured, p.recorder, p.iteration, p.progress, number=p.number, actor="station")
        if step.action in ("done", "stop", "refused"):
            self._conclude(sid, p, step)
            return None
        if step.action == "measure":
            return self._again(sid, p, "measure: " + step.measure.split()[-1])
        p.planned = plan_correction(p.setup, p.measured, p.recorder, p.iteration)
        p.approved_by = None
        if remeasure_after_no_go(p.setup, p.planned, p.progress):
            return self._again(sid, p, "no-go: re-measure")
        if p.planned.verdict != "go":
            reason = f"the correction is {p.planned.verdict} and was not sent: {p.planned.describe_violations()}"
            p.recorder.end_iteration(p.iteration, "no-go")
            p.recorder.end_session("stopped", reason, 1)
            self._drop(sid, p)
            return None
        with self._lock:
            self._pending[sid] = p
        return None

    def _conclude(self, sid: int, p: Pending, step) -> None:
        """End the session as the rule's step says: in tolerance, not reached (a budget
        spent, the reason in words) or refused (the tolerance cannot be shown)."""
        if step.action == "done":
            p.recorder.end_iteration(p.iteration, "done: in tolerance")
            p.recorder.end_session("in_tolerance", None, 0)
        elif step.action == "stop":
            p.recorder.end_iteration(p.iteration, "done: not reached")
            p.recorder.end_session("not_reached", step.reason, 1)
        else:
            p.recorder.end_iteration(p.iteration, "refused: floor")
            p.recorder.problem(p.iteration, "tolerance_floor", step.reason)
            p.recorder.end_session("stopped", step.reason, 2)
        self._drop(sid, p)

    def _again(self, sid: int, p: Pending, end_step: str) -> Pending:
        """The wing to be measured again (nothing moved): this iteration ends, the next
        begins and waits for its measurement (an upload on a real cell); returned."""
        from wingalign.execute.link import LinkLost

        p.recorder.end_iteration(p.iteration, end_step)
        try:
            joints = p.link.status().joint_dict()  # where the axes are (nothing moved), as the loop records it
        except LinkLost:
            joints = None  # the next move's own status read will say the link is lost
        nxt = Pending(p.setup, p.recorder, p.recorder.begin_iteration(p.number + 1, joints), p.number + 1, None, None, p.link,
                      p.virtual_cell, p.controller, progress=p.progress, step=p.step)
        with self._lock:
            self._pending[sid] = nxt
        return nxt

    def _drop(self, sid: int, p: Pending) -> None:
        """The session ended (or could not go on): forgotten here, its link closed and its
        hold on the cell released (end_session released it already unless it failed)."""
        with self._lock:
            self._pending.pop(sid, None)
        try:
            if p.link is not None:
                p.link.close()
        except Exception:  # noqa: BLE001 - closing an idle link; nothing moves
            pass
        hold, p.recorder.hold = p.recorder.hold, None
        if hold is not None:
            hold.release()

    def approve(self, actor: str, session_id: int) -> int:
        """Approve the waiting plan (recorded with who and when); its plan id."""
        p = self.pending(session_id)
        if p is None or p.planned is None:
            raise Conflict(f"session {session_id} has no plan waiting for approval")
        if p.approved_by is not None:
            raise Conflict(f"session {session_id}: the plan was approved already by {p.approved_by}")
        p.recorder.approval(p.planned.plan_id, actor)
        p.approved_by = actor
        return p.planned.plan_id

    def end(self, actor: str, session_id: int) -> None:
        """End a session that waits (for approval, for its move to be started, for a
        measurement) without going on: recorded as stopped, ended by ``actor``, and its
        cell released for the next session. Conflict when it is not waiting here (a move
        running is stopped with STOP, not ended)."""
        with self._lock:
            p = self._pending.get(session_id)
            if p is None:
                raise Conflict(f"session {session_id} is not waiting at this station: nothing to end")
            if p.running:
                raise Conflict(f"session {session_id}: its move is running; press STOP to stop it")
            p.ended = True  # execution() refuses it from now on
        waiting = ("a measurement" if p.measured is None else "its move to be started" if p.approved_by
                   else "approval")
        self._end(session_id, p, "stopped", f"ended by {actor} while waiting for {waiting}", 1, "ended")

    def execution(self, actor: str, session_id: int):
        """(run(on_feedback, should_stop), on_stop, plan id) of the approved plan's move."""
        p = self.pending(session_id)
        if p is None or p.planned is None or p.approved_by is None or p.ended:
            raise Conflict(f"session {session_id} has no approved plan to execute")
        axes = p.planned.program.axes

        def run(on_feedback, should_stop):
            with self._lock:
                if p.ended:  # ended by an engineer between the request and the move's start: nothing is sent
                    return {"completed": False, "reason": f"session {session_id} was ended before its move started"}
                p.running = True  # end() refuses it from now on
            return self._run(session_id, p, actor, lambda s: on_feedback(sample_of(axes, s)), should_stop)

        return run, p.link.stop, p.planned.plan_id

    def _run(self, sid: int, p: Pending, actor: str, on_feedback, should_stop) -> dict:
        from wingalign.execute.link import LinkLost
        from wingalign.execute.program import ProgramError
        from wingalign.session.steps import execute_plan
        from wingalign.session.tracker import VirtualSource

        try:
            record = execute_plan(p.link, p.planned, p.recorder, p.iteration, approved_by=p.approved_by,
                                  controller=p.controller, on_feedback=on_feedback, should_stop=should_stop)
        except (ProgramError, LinkLost) as exc:
            code = 3 if isinstance(exc, LinkLost) else 1
            return self._end(sid, p, "stopped", f"the controller did not take the move: {exc}", code, "refused")
        if record.link_lost_at is not None:
            return self._end(sid, p, "stopped", f"link lost at t = {record.link_lost_at:.3f} s of the move", 3, "link lost")
        if not record.completed:
            return self._end(sid, p, "stopped", f"the move stopped: {record.stop_reason}", 1, "move stopped")
        try:
            joints = p.link.status().joint_dict()  # where the move left the axes: the next iteration's start
        except LinkLost as exc:
            return self._end(sid, p, "stopped", f"the move completed, then the link was lost reading the axes: {exc}", 3,
                             "link lost")
        self._moved(p)
        p.recorder.end_iteration(p.iteration, "executed")
        nxt = Pending(p.setup, p.recorder, p.recorder.begin_iteration(p.number + 1, joints), p.number + 1, None, None, p.link,
                      p.virtual_cell, p.controller, progress=p.progress, step=p.step)
        with self._lock:
            self._pending[sid] = nxt  # a real cell: awaiting the tracker's next file (see measure)
        if p.virtual_cell is None:
            return {"completed": True, "in_tolerance": None}
        return self._measured(sid, nxt, VirtualSource(p.virtual_cell))

    @staticmethod
    def _moved(p: Pending) -> None:
        """A completed move: counted, the estimate carried across it (the rule's)."""
        from wingalign.session.rule import moved

        moved(p.setup, p.planned, p.progress)

    def _measured(self, sid: int, p: Pending, source) -> dict:
        from wingalign.session.rule import measure

        p.measured = measure(p.setup, source, p.recorder, p.iteration, p.progress)
        last = self._follow(sid, p)
        return {"completed": True, "in_tolerance": bool(last.measured is not None and last.step.action == "done")}

    def measure(self, actor: str, session_id: int, files: dict, unit: str) -> None:
        """The wing measured again on a real cell (after a move, or because the rule asked
        to measure again): ``files["measured"]`` (safe name, bytes) is read (FieldError
        naming the field), recorded, joined to the estimate and judged; then the rule's next
        step (the session ends, waits for another upload, or the next correction waits)."""
        p = self.pending(session_id)
        if p is None or p.measured is not None:
            raise Conflict(f"session {session_id} is not waiting for a measurement")
        from wingalign.metrology.pointfile import length_unit
        from wingalign.session.steps import fit_and_judge

        try:
            length_unit(unit)
        except InputError as exc:
            raise FieldError("unit", str(exc)) from None
        measured = _read_upload("measured", *files["measured"], unit)
        try:
            fit_and_judge(p.setup, measured)  # refuse an unusable file before it is recorded
        except InputError as exc:
            raise FieldError("measured", str(exc)) from None
        self._measured(session_id, p, UploadSource(measured, *files["measured"]))

    def _end(self, sid, p, outcome, reason, code, step) -> dict:
        try:
            p.recorder.end_iteration(p.iteration, step)
            p.recorder.problem(p.iteration, "stopped" if code != 3 else "link_lost", reason)
            p.recorder.end_session(outcome, reason, code)
        finally:  # the records away (HoldLost): the cell released all the same
            self._drop(sid, p)
        return {"completed": False, "reason": reason}

    def stop_all(self) -> None:
        """Tell every link of this server to stop (the stop button with nothing of ours moving)."""
        with self._lock:
            links = [p.link for p in self._pending.values()]
        for link in links:
            link.stop()
