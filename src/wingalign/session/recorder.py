"""Where the loop's steps go: the :class:`Recorder` protocol and two recorders.

- :class:`DatabaseRecorder`: every call is one committed transaction of the records
  database (``align`` and the station): a step is on disk before the next begins, so a
  ``kill -9`` leaves the session at its last committed step.
- :class:`MemoryRecorder`: keeps the same calls as plain dicts in lists (the study; no
  database).

The loop (:mod:`wingalign.session.loop`) calls, in order: ``begin_session`` (or
``resume_session``), then per iteration ``begin_iteration``, ``measurement``, ``fit``,
``plan``, ``approval``, ``begin_execution``, ``end_execution``, ``end_iteration``;
``problem`` whenever a step is held or stopped, ``event`` for the audit trail, and
``end_session`` last. Arguments are the loop's own objects (duck-typed; see each
method); arrays are SI.
"""
from __future__ import annotations

import contextlib
import io
import os
import socket
from typing import Any, Protocol

import numpy as np

from wingalign.io.jsonplain import to_plain
from wingalign.session import models as m
from wingalign.session.models import utcnow

__all__ = ["Recorder", "DatabaseRecorder", "MemoryRecorder", "feedback_parquet"]


class Recorder(Protocol):
    """What the loop records. Ids returned are ints (database rows, or list positions)."""

    def begin_session(self, info: dict) -> int: ...
    def begin_iteration(self, number: int, joint_before: dict | None) -> int: ...
    def measurement(self, iteration: int, reading) -> int: ...
    def fit(self, iteration: int, measurement: int, fit, deviation, estimate: dict | None = None) -> int: ...
    # a session with a join file also calls join(iteration, measurement, fit, joined) -> int
    def plan(self, iteration: int, fit: int | None, planned) -> int: ...
    def approval(self, plan: int, actor: str) -> None: ...
    def begin_execution(self, iteration: int, plan: int, controller: str, approved_by: str | None) -> int: ...
    def end_execution(self, execution: int, record) -> None: ...
    def end_iteration(self, iteration: int, step: str) -> None: ...
    def problem(self, iteration: int | None, kind: str, message: str, detail: dict | None = None) -> None: ...
    def event(self, kind: str, actor: str, detail: dict | None = None) -> None: ...
    def end_session(self, outcome: str, reason: str | None, exit_code: int) -> None: ...


def _plain(x):
    return to_plain(x)


def _fit_detail(fit) -> dict:
    return _plain({"rms": fit.rms, "max": fit.max, "variance_factor": fit.variance_factor, "sigma_source": fit.sigma_source,
                   "dof": fit.dof, "notes": list(fit.notes), "k": fit.k, "condition": fit.condition,
                   "normalized": {n: (float(z) if np.isfinite(z) else None) for n, z in zip(fit.names, fit.normalized)},
                   "rejected_at": {n: list(v) for n, v in fit.rejected_at.items()}, "points": list(fit.names),
                   "thermal": None if getattr(fit, "thermal", None) is None else fit.thermal.as_dict()})


def feedback_parquet(feedback) -> bytes:
    """The feedback series of an execution as Parquet bytes.

    feedback: a mapping of arrays, time-leading (t (K,), act_pos (K, 3N), ...): 1-D
    arrays become columns; 2-D arrays (K, M) become M columns ``name_0 ... name_(M-1)``.
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = {}
    for name, arr in (feedback or {}).items():
        a = np.asarray(arr)
        if a.ndim == 1:
            cols[name] = a
        elif a.ndim == 2:
            for j in range(a.shape[1]):
                cols[f"{name}_{j}"] = a[:, j]
    buf = io.BytesIO()
    pq.write_table(pa.table(cols), buf)
    return buf.getvalue()


def _joint_dict(x) -> dict | None:
    return None if x is None else {str(k): float(v) for k, v in dict(x).items()}


class DatabaseRecorder:
    """A :class:`Recorder` writing to an open :class:`~wingalign.session.records.Records`;
    each call commits. ``session_id`` is set by ``begin_session``/``resume_session``."""

    def __init__(self, records, *, hold_cell: bool = True):
        self.records = records
        #: take the cell for the whole session (align and the station's sessions alike; False: tests of the records only)
        self.hold_cell = hold_cell
        self.session_id: int | None = None
        self.hold = None  # wingalign.session.hold.Hold while the session runs
        #: s a step waits for a database that went away (PostgreSQL) before the session stops
        self.outage_wait = 60.0

    @contextlib.contextmanager
    def _tx(self):
        if self.hold is not None:
            self.hold.check(self.outage_wait)  # a process that lost its cell records nothing more
        with self.records.session() as s, s.begin():
            yield s

    @contextlib.contextmanager
    def _taking(self, cell_name: str):
        """Take the cell's hold (:mod:`wingalign.session.hold`) around the block that makes
        this process the owner of its running session; a running row of a live process
        refuses (CellBusy), and so does the unique index when two start at once."""
        from sqlalchemy.exc import IntegrityError

        from wingalign.session.hold import CellBusy, take

        if not self.hold_cell:
            yield
            return
        hold = take(self.records, cell_name)
        try:
            yield
        except IntegrityError as exc:
            hold.release()
            if "cell_hold" in str(exc.orig):
                raise CellBusy(f"cell {cell_name!r}: another session of the cell is running (one cell runs one session at a time)") from None
            raise
        except BaseException:
            hold.release()
            raise
        hold.session_id = self.session_id
        self.hold = hold

    def begin_session(self, info: dict) -> int:
        from wingalign.session.hold import close_stale

        with self._taking(str(info.get("cell_name"))), self._tx() as s:
            if self.hold_cell:
                close_stale(s, str(info.get("cell_name")))
            row = m.Session(started_at=utcnow(), outcome="running", owner_pid=os.getpid(), owner_host=socket.gethostname(),
                            last_step="started", cell_hold=str(info.get("cell_name")) if self.hold_cell else None, **_plain(info))
            s.add(row)
            s.flush()
            self.session_id = row.id
            s.add(m.Event(at=utcnow(), actor=info.get("operator", ""), kind="session_start", session_id=row.id,
                          detail={"cell": info.get("cell_name"), "controller": info.get("controller")}))
        return self.session_id

    def resume_session(self, session_id: int, actor: str) -> m.Session:
        """Take over session ``session_id`` (this process becomes its owner); returns its row."""
        from wingalign.session.hold import close_stale

        with self.records.session() as s:
            cell_name = s.get(m.Session, session_id).cell_name
        with self._taking(cell_name), self._tx() as s:
            row = s.get(m.Session, session_id)
            if self.hold_cell:
                close_stale(s, cell_name, keep=session_id)
                row.cell_hold = cell_name
            row.outcome, row.ended_at, row.exit_code, row.stop_reason = "running", None, None, None
            row.owner_pid, row.owner_host = os.getpid(), socket.gethostname()
            row.resumed_count = (row.resumed_count or 0) + 1
            row.last_step = f"resumed ({row.resumed_count})"
            self.session_id = session_id
            self._close_interrupted(s, row)
            s.add(m.Event(at=utcnow(), actor=actor, kind="session_resume", session_id=session_id, detail={}))
        self.session_id = session_id
        return row

    def _close_interrupted(self, s, row) -> None:
        """Iterations and executions a killed process left open: closed as interrupted; an
        execution's commands and state changes are taken from its journal."""
        import json

        for it in row.iterations:
            for ex in it.executions:
                if ex.ended_at is not None:
                    continue
                journal = (ex.detail or {}).get("journal")
                events = []
                if journal and self.records.resolve(journal).is_file():
                    for line in self.records.resolve(journal).read_text(encoding="utf-8", errors="replace").splitlines():
                        try:
                            events.append(json.loads(line))
                        except ValueError:  # a line torn by the kill
                            continue
                    self.records.register_file(s, self.records.resolve(journal), kind="journal", session_id=self.session_id)
                cmds = [e for e in events if e.get("event") == "command"]
                ex.commands = [m.Command(seq=i, **_timed(c), name=str(c.get("command", "?")),
                                         arguments=_plain({k: v for k, v in c.items() if k not in _TIME_KEYS | {"command", "event"}}))
                               for i, c in enumerate(cmds)]
                ex.state_changes = _state_changes([e for e in events if e.get("event") == "state"])
                ex.ended_at, ex.completed = utcnow(), False
                ex.stop_reason = "interrupted: the process ended during the execution (resumed later)"
            if it.ended_at is None:
                it.ended_at, it.step = utcnow(), f"interrupted ({it.step})"

    def _step(self, s, text: str) -> None:
        s.get(m.Session, self.session_id).last_step = text

    def begin_iteration(self, number: int, joint_before: dict | None) -> int:
        with self._tx() as s:
            it = m.Iteration(session_id=self.session_id, number=number, started_at=utcnow(), step="started",
                             joint_before=_joint_dict(joint_before))
            s.add(it)
            s.flush()
            self._step(s, f"iteration {number}: started")
            return it.id

    def measurement(self, iteration: int, reading) -> int:
        """reading: .points (PointSet, m), .source, .instrument, .station, .temperature,
        .pressure, .raw (bytes of the raw file, or None), .raw_name."""
        with self._tx() as s:
            raw = None
            if reading.raw is not None:
                raw = self.records.store_bytes(s, reading.raw, reading.raw_name or "measurement.csv", kind="raw_measurement",
                                               session_id=self.session_id)
            ps = reading.points
            row = m.Measurement(iteration_id=iteration, at=utcnow(), source=str(reading.source), instrument=reading.instrument,
                                station=None if reading.station is None else _plain(reading.station),
                                temperature=reading.temperature, pressure=reading.pressure, unit=ps.unit,
                                raw_sha256=None if raw is None else raw.sha256, raw_file_id=None if raw is None else raw.id)
            sig = ps.sigma
            row.points = [m.Point(name=n, x=float(p[0]), y=float(p[1]), z=float(p[2]),
                                  **({} if sig is None else dict(sx=float(sig[i, 0]), sy=float(sig[i, 1]), sz=float(sig[i, 2]))))
                          for i, (n, p) in enumerate(zip(ps.names, ps.xyz))]
            s.add(row)
            it = s.get(m.Iteration, iteration)
            it.step = "measured"
            s.flush()
            if ps.description and reading.source != "virtual tracker":  # how the file brought in was read, for the page
                s.add(m.Event(at=utcnow(), actor=s.get(m.Session, self.session_id).operator, kind="file_read", session_id=self.session_id,
                              detail={"measurement": row.id, "iteration": it.number, "file": reading.raw_name or str(reading.source),
                                      "read": ps.description}))
            self._step(s, f"iteration {it.number}: measured")
            return row.id

    def fit(self, iteration: int, measurement: int, fit, deviation, estimate: dict | None = None) -> int:
        """fit: a :class:`wingalign.metrology.fit.Fit`; deviation: a
        :class:`wingalign.session.tolerance.Deviation` (of the session's estimate);
        estimate: why the measurement was taken and what the estimate is made of
        (kept in ``detail["estimate"]``)."""
        with self._tx() as s:
            row = m.FitRecord(iteration_id=iteration, measurement_id=measurement, at=utcnow(), posture=_plain(fit.U),
                              covariance=_plain(fit.covariance), residuals={n: _plain(e) for n, e in zip(fit.names, fit.residual)},
                              rejected=list(fit.rejected), flagged=list(fit.flagged), lock=_plain(fit.lock), rms=float(fit.rms),
                              deviations={n: float(d) for n, d in zip(deviation.names, deviation.distance)},
                              deviation_max=deviation.max, angle_deviation=deviation.angle,
                              in_tolerance=deviation.in_tolerance, confidence=deviation.confidence,
                              detail={**_fit_detail(fit), "deviation": _plain(deviation.to_dict()),
                                      **({} if estimate is None else {"estimate": _plain(estimate)})})
            s.add(row)
            it = s.get(m.Iteration, iteration)
            it.step, it.deviation_max, it.angle_deviation = "fitted", deviation.max, deviation.angle
            it.in_tolerance, it.confidence = deviation.in_tolerance, deviation.confidence
            s.flush()
            self._step(s, f"iteration {it.number}: fitted")
            return row.id

    def join(self, iteration: int, measurement: int, fit: int | None, joined) -> int:
        """The mating part's fit and the key characteristics (a session with a join file).
        joined: a :class:`wingalign.session.join.Joined` (.name, .fit, .target, .posture,
        .zones, .moved)."""
        with self._tx() as s:
            f, z = joined.fit, joined.zones
            row = m.MatingFit(iteration_id=iteration, measurement_id=measurement, fit_id=fit, at=utcnow(), name=joined.name,
                              posture=_plain(f.U), covariance=_plain(f.covariance),
                              residuals={n: _plain(e) for n, e in zip(f.names, f.residual)}, rejected=list(f.rejected),
                              rms=float(f.rms), target=_plain(joined.posture), method=joined.target.method,
                              objective=float(joined.target.objective), moved=_plain(joined.moved),
                              detail={**_fit_detail(f), "rounds": joined.target.rounds, "solver": joined.target.status,
                                      "required": z.required, "in_tolerance": z.in_tolerance,
                                      "estimate": None if joined.estimate is None else _plain(joined.estimate.to_dict())})
            row.characteristics = [m.KeyCharacteristic(name=c["name"], deviation=c["deviation"], zone=c["zone"], sigma=c["sigma"],
                                                       normalised=c["normalised"], in_zone=c["in_zone"], confidence=c["confidence"])
                                   for c in z.to_list()]
            s.add(row)
            s.flush()
            it = s.get(m.Iteration, iteration)
            self._step(s, f"iteration {it.number}: joined")
            return row.id

    def plan(self, iteration: int, fit: int | None, planned) -> int:
        """planned: .start, .target (6,), .parameters (dict), .plan_hash, .verdict ("go"/"no-go"/"refused"),
        .decision (the :class:`~wingalign.check.verdict.Verdict`), .violations (list), .check_summary (dict)."""
        with self._tx() as s:
            row = m.Plan(iteration_id=iteration, fit_id=fit, at=utcnow(), start=_plain(planned.start),
                         target=_plain(planned.target), parameters=_plain(planned.parameters), plan_hash=planned.plan_hash,
                         verdict=planned.verdict, decision=_plain(planned.decision.to_dict()), violations=_plain(planned.violations),
                         check=_plain(planned.check_summary))
            s.add(row)
            it = s.get(m.Iteration, iteration)
            it.step = "planned"
            s.flush()
            self._step(s, f"iteration {it.number}: planned ({planned.verdict})")
            return row.id

    def approval(self, plan: int, actor: str) -> None:
        with self._tx() as s:
            row = s.get(m.Plan, plan)
            row.approved_by, row.approved_at = actor, utcnow()
            it = s.get(m.Iteration, row.iteration_id)
            it.step = "approved"
            s.add(m.Event(at=utcnow(), actor=actor, kind="approve", session_id=self.session_id,
                          detail={"plan": plan, "plan_hash": row.plan_hash}))
            self._step(s, f"iteration {it.number}: approved by {actor}")

    def begin_execution(self, iteration: int, plan: int, controller: str, approved_by: str | None) -> int:
        with self._tx() as s:
            row = m.Execution(iteration_id=iteration, plan_id=plan, started_at=utcnow(), controller=controller,
                              approved_by=approved_by, detail={})
            s.add(row)
            it = s.get(m.Iteration, iteration)
            it.step = "executing"
            s.flush()
            s.add(m.Event(at=utcnow(), actor=approved_by or "", kind="start", session_id=self.session_id,
                          detail={"plan": plan, "execution": row.id}))
            self._step(s, f"iteration {it.number}: executing")
            return row.id

    def journal_path(self, execution: int):
        """The journal file of an execution (every command and state change, fsync'ed as
        they happen); its path is committed with the execution before anything is sent."""
        p = self.records.session_folder(self.session_id) / f"execution-{execution}-journal.jsonl"
        with self._tx() as s:
            row = s.get(m.Execution, execution)
            row.detail = {**(row.detail or {}), "journal": os.path.relpath(p, self.records.resolve("."))}
        return p

    def end_execution(self, execution: int, record) -> None:
        """record: a :class:`wingalign.execute.ExecutionRecord` (duck-typed)."""
        with self._tx() as s:
            row = s.get(m.Execution, execution)
            journal = (row.detail or {}).get("journal")
            fb = getattr(record, "feedback", None)
            if fb is not None and len(fb):
                f = self.records.store_bytes(s, feedback_parquet(fb), f"execution-{execution}-feedback.parquet",
                                             kind="feedback", session_id=self.session_id)
                row.feedback_file_id = f.id
            row.ended_at = utcnow()
            for attr in ("completed", "state", "stop_reason", "stopped_at", "link_lost_at", "max_following_error",
                         "peak_internal_force", "min_cup_margin"):
                val = getattr(record, attr, None)
                setattr(row, attr, None if val is None else (str(val) if attr in ("state", "stop_reason") else _plain(val)))
            row.final_joint = _joint_dict(getattr(record, "final_joint", None))
            row.detail = _plain({**_execution_detail(record), **({"journal": journal} if journal else {})})
            if journal and self.records.resolve(journal).is_file():
                self.records.register_file(s, self.records.resolve(journal), kind="journal", session_id=self.session_id)
            row.commands = [m.Command(seq=i, **_timed(c), name=str(c.get("name", c.get("command", "?"))),
                                      arguments=_plain({k: v for k, v in c.items() if k not in _TIME_KEYS | {"name", "command"}}))
                            for i, c in enumerate(_dicts(getattr(record, "commands", ())))]
            row.state_changes = _state_changes(_dicts(getattr(record, "state_changes", ())))
            it = s.get(m.Iteration, row.iteration_id)
            it.step = "executed"
            # a stop names who stopped (the user who pressed STOP, "station", "controller"),
            # a completed move whoever approved it
            actor = (getattr(record, "stopped_by", None) if not row.completed else None) or row.approved_by or ""
            s.add(m.Event(at=utcnow(), actor=actor, kind="stop" if not row.completed else "complete",
                          session_id=self.session_id, detail={"execution": execution, "stop_reason": row.stop_reason}))
            self._step(s, f"iteration {it.number}: executed ({'completed' if row.completed else 'stopped'})")

    def end_iteration(self, iteration: int, step: str) -> None:
        with self._tx() as s:
            it = s.get(m.Iteration, iteration)
            it.step, it.ended_at = step, utcnow()
            self._step(s, f"iteration {it.number}: {step}")

    def problem(self, iteration: int | None, kind: str, message: str, detail: dict | None = None) -> None:
        with self._tx() as s:
            s.add(m.Problem(session_id=self.session_id, iteration_id=iteration, at=utcnow(), kind=kind, message=message,
                            detail=_plain(detail or {})))

    def event(self, kind: str, actor: str, detail: dict | None = None) -> None:
        with self._tx() as s:
            s.add(m.Event(at=utcnow(), actor=actor, kind=kind, session_id=self.session_id, detail=_plain(detail or {})))

    def end_session(self, outcome: str, reason: str | None, exit_code: int) -> None:
        with self._tx() as s:
            row = s.get(m.Session, self.session_id)
            row.outcome, row.stop_reason, row.exit_code, row.ended_at = outcome, reason, exit_code, utcnow()
            row.owner_pid, row.cell_hold = None, None
            row.last_step = f"ended: {outcome}"
            s.add(m.Event(at=utcnow(), actor=row.operator, kind="session_end", session_id=row.id,
                          detail={"outcome": outcome, "reason": reason}))
        if self.hold is not None:
            self.hold.release()
            self.hold = None


_TIME_KEYS = {"wall_time", "wall", "controller_time", "t", "time"}


def _dicts(items):
    out = []
    for c in items or ():
        if isinstance(c, dict):
            out.append(c)
        elif hasattr(c, "_asdict"):
            out.append(c._asdict())
        elif hasattr(c, "__dataclass_fields__"):
            import dataclasses

            out.append(dataclasses.asdict(c))
        else:
            out.append({"name": str(c)})
    return out


def _state_changes(items) -> list:
    """StateChange rows of {"state" (or "to"), "from" (default: the previous state), "t", "wall", "reason"}."""
    out, prev = [], None
    for i, c in enumerate(items):
        to = str(c.get("to", c.get("to_state", c.get("state", "?"))))
        out.append(m.StateChange(seq=i, **_timed(c), from_state=_str(c.get("from", c.get("from_state", prev))), to_state=to,
                                 reason=_str(c.get("reason"))))
        prev = to
    return out


def _str(x):
    return None if x is None else str(x)


def _timed(c: dict) -> dict:
    import datetime as dt

    wall = c.get("wall_time", c.get("wall"))
    if isinstance(wall, (int, float)):
        wall = dt.datetime.fromtimestamp(float(wall), dt.timezone.utc)
    elif isinstance(wall, dt.datetime) and wall.tzinfo is None:
        wall = wall.replace(tzinfo=dt.timezone.utc)
    elif not isinstance(wall, dt.datetime):
        wall = None
    ct = c.get("controller_time", c.get("t", c.get("time")))
    return {"wall_time": wall, "controller_time": None if ct is None else float(ct)}


def _execution_detail(record) -> dict:
    skip = {"feedback", "commands", "state_changes", "final_joint", "completed", "state", "stop_reason", "stopped_at",
            "link_lost_at", "max_following_error", "peak_internal_force", "min_cup_margin"}
    fields = getattr(record, "__dataclass_fields__", None) or {}
    return {k: getattr(record, k) for k in fields if k not in skip and not k.startswith("_")}


class MemoryRecorder:
    """A :class:`Recorder` that keeps everything in memory (the study: no database).

    ``log``: [(call name, dict)] in order; ``iterations``: per iteration a dict with the
    measurement, fit, deviation, plan and execution objects themselves.
    """

    def __init__(self):
        self.log: list[tuple[str, dict]] = []
        self.iterations: list[dict[str, Any]] = []
        self.outcome: tuple | None = None
        self.problems: list[dict] = []

    def _add(self, name, **kw) -> int:
        self.log.append((name, kw))
        return len(self.log) - 1

    def begin_session(self, info: dict) -> int:
        self.info = info
        return self._add("begin_session", info=info)

    def begin_iteration(self, number, joint_before):
        self.iterations.append({"number": number, "joint_before": joint_before, "step": "started"})
        return len(self.iterations) - 1

    def measurement(self, iteration, reading):
        self.iterations[iteration].update(reading=reading, step="measured")
        return self._add("measurement", iteration=iteration)

    def fit(self, iteration, measurement, fit, deviation, estimate=None):
        self.iterations[iteration].update(fit=fit, deviation=deviation, estimate=estimate, step="fitted")
        return self._add("fit", iteration=iteration)

    def join(self, iteration, measurement, fit, joined):
        self.iterations[iteration].update(joined=joined)
        return self._add("join", iteration=iteration)

    def plan(self, iteration, fit, planned):
        self.iterations[iteration].update(plan=planned, step="planned")
        return self._add("plan", iteration=iteration)

    def approval(self, plan, actor):
        self._add("approval", plan=plan, actor=actor)

    def begin_execution(self, iteration, plan, controller, approved_by):
        self.iterations[iteration].update(step="executing")
        return iteration

    def end_execution(self, execution, record):
        self.iterations[execution].update(execution=record, step="executed")

    def end_iteration(self, iteration, step):
        self.iterations[iteration]["step"] = step

    def problem(self, iteration, kind, message, detail=None):
        self.problems.append({"iteration": iteration, "kind": kind, "message": message, "detail": detail or {}})

    def event(self, kind, actor, detail=None):
        self._add("event", kind=kind, actor=actor, detail=detail or {})

    def end_session(self, outcome, reason, exit_code):
        self.outcome = (outcome, reason, exit_code)
