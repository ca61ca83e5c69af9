"""The station's hands on the alignment loop (:mod:`wingalign.session.steps`).

A new session: the uploaded point files are read and fitted first (bad input is a 422
naming the field, and nothing is recorded), then the session is begun in the records,
measured (the upload is its first measurement, its raw file kept next to the records),
fitted, judged, planned and checked by the session steps. A "go" plan then waits, in
this server's memory (:class:`Pending`), for an engineer's approval
(``DatabaseRecorder.approval``) and then for an operator to start it
(``execute_plan`` through the link, in a background thread). After a completed move the
wing is measured again (the virtual tracker of the virtual cell; on a real controller the
session waits, "awaiting_measurement", for the tracker's new file to be uploaded), judged,
and either the session ends in tolerance or the next correction is planned and waits again.

A session waiting in a server that stopped shows as "interrupted" (its owner process is
gone): it cannot be approved or started from another process; ``wingalign align
--resume`` continues it.
"""
from __future__ import annotations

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


def _read_upload(field: str, name: str, data: bytes, unit: str):
    """The PointSet of an uploaded file (FieldError naming ``field`` if it is not one)."""
    from wingalign.metrology.pointfile import read_points

    with tempfile.TemporaryDirectory(prefix="wingalign-upload-") as tmp:
        path = Path(tmp) / name
        path.write_bytes(data)
        try:
            ps = read_points(path, default=unit)  # a file that states its unit is read in it
        except InputError as exc:
            raise FieldError(field, str(exc).replace(str(path), name)) from None
    return ps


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
        return Setup(cell=cell, nominal=nominal, target=target, tolerance=Tolerance(position=form.tolerance_mm * 1e-3, angle=angle))

    def create(self, actor: str, cell, form, files: dict) -> int:
        """Begin, measure, fit, judge, plan and check a session; its id."""
        from wingalign.metrology.pointfile import length_unit
        from wingalign.session.connect import make_link
        from wingalign.session.recorder import DatabaseRecorder
        from wingalign.session.resume import session_info
        from wingalign.session.steps import fit_and_judge, measure_and_fit, plan_correction

        try:
            length_unit(form.unit)
        except InputError as exc:
            raise FieldError("unit", str(exc)) from None
        nominal = _read_upload("nominal", *files["nominal"], form.unit)
        measured = _read_upload("measured", *files["measured"], form.unit)
        setup = self._setup(cell, nominal, form)
        try:
            fit, _ = fit_and_judge(setup, measured)  # refuse unusable files before anything is recorded
        except InputError as exc:
            raise FieldError("measured", str(exc)) from None
        controller = "sim" if self.settings.controller == "virtual" else self.settings.controller
        sim = self._sim(np.concatenate([fit.X, fit.euler313]))
        rec = DatabaseRecorder(self.records, hold_cell=False)  # step by step: its moves are serialised by the station's lock
        sid = rec.begin_session(session_info(setup, operator=actor, tracker="sim" if controller == "sim" else "upload",
                                             controller=controller, settings={"station": True, "sim": sim.to_dict()}))
        it = rec.begin_iteration(0, None)
        meas = measure_and_fit(setup, UploadSource(measured, files["measured"][0], files["measured"][1]), rec, it)
        link, vc = make_link(controller, cell, sim, user=self.settings.controller_user,
                             password=self.settings.controller_password)
        self._judge_and_plan(Pending(setup, rec, it, 0, meas, None, link, vc, controller), sid)
        return sid

    def _judge_and_plan(self, p: Pending, sid: int) -> None:
        """In tolerance: end. Else plan and check: go -> wait for approval; no-go -> end."""
        from wingalign.session.steps import plan_correction

        from wingalign.session.decide import step_after

        dev = p.measured.deviation
        step = step_after(p.setup, p.measured, measurements=p.number + 1, moves=p.number)  # the next step, in words
        p.recorder.event("next_step", "station", {"iteration": p.number, "action": step.action, "words": step.words})
        if dev.in_tolerance:
            p.recorder.end_iteration(p.iteration, "done: in tolerance")
            p.recorder.end_session("in_tolerance", None, 0)
            self._drop(sid, p)
            return
        if p.number >= p.setup.max_iterations:
            reason = f"not in tolerance after {p.number} correcting moves: largest deviation {dev.max * 1e3:.4f} mm"
            p.recorder.end_iteration(p.iteration, "done: not reached")
            p.recorder.end_session("not_reached", reason, 1)
            self._drop(sid, p)
            return
        p.planned = plan_correction(p.setup, p.measured, p.recorder, p.iteration)
        p.approved_by = None
        if p.planned.verdict != "go":
            reason = f"the correction is {p.planned.verdict} and was not sent: {p.planned.describe_violations()}"
            p.recorder.end_iteration(p.iteration, "no-go")
            p.recorder.end_session("stopped", reason, 1)
            self._drop(sid, p)
            return
        with self._lock:
            self._pending[sid] = p

    def _drop(self, sid: int, p: Pending) -> None:
        with self._lock:
            self._pending.pop(sid, None)
        try:
            p.link.close()
        except Exception:  # noqa: BLE001 - closing an idle link; nothing moves
            pass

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

    def execution(self, actor: str, session_id: int):
        """(run(on_feedback, should_stop), on_stop, plan id) of the approved plan's move."""
        p = self.pending(session_id)
        if p is None or p.planned is None or p.approved_by is None:
            raise Conflict(f"session {session_id} has no approved plan to execute")
        axes = p.planned.program.axes

        def run(on_feedback, should_stop):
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
        p.recorder.end_iteration(p.iteration, "executed")
        nxt = Pending(p.setup, p.recorder, p.recorder.begin_iteration(p.number + 1, joints), p.number + 1, None, None, p.link,
                      p.virtual_cell, p.controller)
        with self._lock:
            self._pending[sid] = nxt  # a real cell: awaiting the tracker's next file (see measure)
        if p.virtual_cell is None:
            return {"completed": True, "in_tolerance": None}
        return self._measured(sid, nxt, VirtualSource(p.virtual_cell))

    def _measured(self, sid: int, p: Pending, source) -> dict:
        from wingalign.session.steps import measure_and_fit

        p.measured = measure_and_fit(p.setup, source, p.recorder, p.iteration)
        self._judge_and_plan(p, sid)
        return {"completed": True, "in_tolerance": bool(p.measured.deviation.in_tolerance)}

    def measure(self, actor: str, session_id: int, files: dict, unit: str) -> None:
        """The wing measured again after a move on a real cell: ``files["measured"]`` (safe
        name, bytes) is read (FieldError naming the field), recorded, fitted and judged; then
        the session ends in tolerance, or the next correction is planned and waits."""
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
        p.recorder.end_iteration(p.iteration, step)
        p.recorder.problem(p.iteration, "stopped" if code != 3 else "link_lost", reason)
        p.recorder.end_session(outcome, reason, code)
        self._drop(sid, p)
        return {"completed": False, "reason": reason}

    def stop_all(self) -> None:
        """Tell every link of this server to stop (the stop button with nothing of ours moving)."""
        with self._lock:
            links = [p.link for p in self._pending.values()]
        for link in links:
            link.stop()
