"""The alignment steps the station drives, over :mod:`wingalign.session` (the records
and the loop) and :mod:`wingalign.execute` (the link to the controller).

Reading: :meth:`Service.list_sessions`, :meth:`Service.detail` (plain dicts, SI, the
same for the pages and the JSON API). Acting: :meth:`Service.create` (fit, plan, check:
the plan then waits), :meth:`Service.approve`, :meth:`Service.execution` (the move to
run in the background), :meth:`Service.stop_cell`.
"""
from __future__ import annotations

import copy
import datetime as dt
import math
import threading
import time
from collections import OrderedDict
from pathlib import Path

from typing import Any

import numpy as np
from pydantic import TypeAdapter
from sqlalchemy import func, select

from wingalign.session import records as rec
from wingalign.station.actions import Conflict, FieldError
from wingalign.station.state import session_state

__all__ = ["Service", "STAMP_TTL"]

#: s a session's chain length is trusted before it is asked again (see Service._stamp)
STAMP_TTL = 0.1

_JSON = TypeAdapter(dict[str, Any])  # what FastAPI's response_model=dict[str, Any] encodes with


def _sigma(cov) -> list | None:
    if cov is None:
        return None
    d = np.diag(np.asarray(cov, dtype=float))
    return [float(math.sqrt(v)) if v >= 0 else None for v in d]


def _fit(f) -> dict | None:
    if f is None:
        return None
    from wingalign.core.rotations import euler313_to_matrix, matrix_to_rxyz

    rxyz = [float(v) for v in matrix_to_rxyz(euler313_to_matrix(np.asarray(f.posture[3:], dtype=float)))]
    return {"posture": list(f.posture), "rxyz": rxyz, "sigma": _sigma(f.covariance), "rms": f.rms, "deviations": dict(f.deviations),
            "deviation_max": f.deviation_max, "angle_deviation": f.angle_deviation, "in_tolerance": f.in_tolerance,
            "confidence": f.confidence, "rejected": list(f.rejected), "flagged": list(f.flagged), "at": f.at}


def _plan(p) -> dict | None:
    if p is None:
        return None
    decision = p.decision or {}  # the verdict in full, as every command computes it (check.verdict)
    return {"id": p.id, "verdict": p.verdict, "checked": list(decision.get("checked", [])), "reasons": list(decision.get("reasons", [])),
            "violations": [_violation_text(v) for v in p.violations],
            "parameters": dict(p.parameters), "plan_hash": p.plan_hash, "start": list(p.start), "target": list(p.target),
            "approved_by": p.approved_by, "approved_at": p.approved_at, "at": p.at}


def _violation_text(v) -> str:
    if isinstance(v, dict):
        return v.get("message") or ", ".join(f"{k}={v[k]}" for k in v)
    return str(v)


def _execution(e) -> dict | None:
    if e is None:
        return None
    return {"id": e.id, "started_at": e.started_at, "ended_at": e.ended_at, "controller": e.controller,
            "approved_by": e.approved_by, "completed": e.completed, "state": e.state, "stop_reason": e.stop_reason,
            "stopped_at": e.stopped_at, "link_lost_at": e.link_lost_at, "max_following_error": e.max_following_error,
            "peak_internal_force": e.peak_internal_force, "min_cup_margin": e.min_cup_margin,
            "final_joint": e.final_joint, "commands": len(e.commands),
            "state_changes": [{"from_state": c.from_state, "to_state": c.to_state, "reason": c.reason,
                               "controller_time": c.controller_time} for c in e.state_changes]}


def _iteration(it) -> dict:
    return {"number": it.number, "step": it.step, "started_at": it.started_at, "ended_at": it.ended_at,
            "fit": _fit(it.fits[-1] if it.fits else None), "plan": _plan(it.plans[-1] if it.plans else None),
            "execution": _execution(it.executions[-1] if it.executions else None)}


def _characteristics(rows) -> tuple:
    """(mating part's name, [{"name", "deviation", "zone", "in_zone", "confidence"}]) of the
    last measurement of a session with a join (issue 25), else (None, [])."""
    fits = [mf for it in rows for mf in it.mating_fits]
    if not fits:
        return None, []
    mf = fits[-1]
    return mf.name, [{"name": c.name, "deviation": list(c.deviation), "zone": list(c.zone), "in_zone": c.in_zone,
                      "confidence": c.confidence} for c in mf.characteristics]


def _zone_history(rows) -> list[dict]:
    """Every measurement's key characteristics of a session with a join, in order: [{"iteration"
    (0: before the first move), "characteristics": [{"name", "deviation" (3,) m in {J}, "zone"
    (3,) m, "in_zone", "confidence"}]}] (the last mating fit of each iteration); [] without a join."""
    out = []
    for it in rows:
        if it.mating_fits:
            mf = it.mating_fits[-1]
            out.append({"iteration": it.number, "characteristics": [
                {"name": c.name, "deviation": list(c.deviation), "zone": list(c.zone), "in_zone": c.in_zone,
                 "confidence": c.confidence} for c in mf.characteristics]})
    return out


def _deviation_rows(iterations: list[dict], names) -> list[dict]:
    """Per target point: the deviation measured first (before any move) and last (after)."""
    fits = [it["fit"] for it in iterations if it["fit"] is not None]
    first = fits[0]["deviations"] if fits else {}
    moved = any(it["execution"] is not None for it in iterations)
    last = fits[-1]["deviations"] if fits and moved and len(fits) > 1 else {}
    return [{"name": n, "before": first.get(n), "after": last.get(n)} for n in names]


def _files_read(nominal: dict, events: list) -> list[dict]:
    """How each point file of a session was read: [{"what", "file", "read"}], the nominal
    file first, then each measured file in order (the records' "file_read" events)."""
    out = []
    if nominal.get("read"):
        out.append({"what": "nominal", "file": Path(str(nominal.get("source", "nominal"))).name, "read": nominal["read"]})
    for e in sorted((e for e in events if e["kind"] == "file_read"), key=lambda e: e["id"]):
        it = e["detail"].get("iteration")
        out.append({"what": "measured" + (f" (iteration {it})" if it is not None else ""), "file": str(e["detail"].get("file", "")),
                    "read": str(e["detail"].get("read", ""))})
    return out


class Service:
    """The station's view of the records and its hands on the loop."""

    def __init__(self, records, settings):
        from wingalign.station.plots import PlanRuns

        from wingalign.station.alignment import Alignments

        self.records, self.settings = records, settings
        self._cache: OrderedDict = OrderedDict()  # session id -> (chain length, recorded detail)
        self._cache_lock = threading.Lock()
        self._stamps: dict = {}  # session id -> (when asked, chain length, local writes then)
        self._writes = [0]  # commits of this process (the kept stamps are then stale)

        def _wrote(_session):
            self._writes[0] += 1

        from sqlalchemy import event

        event.listen(records.factory, "after_commit", _wrote)
        self.runs = PlanRuns()
        self.alignments = Alignments(records, settings)

    # -- reading ----------------------------------------------------------------------

    def list_sessions(self, *, cell=None, since: dt.date | None = None, until: dt.date | None = None) -> list[dict]:
        """Sessions, newest first; ``cell`` by name, ``since``/``until`` dates (UTC, inclusive);
        each marked ``virtual`` (the virtual tracker or controller) or not."""
        from wingalign.session.query import filtered, is_virtual

        q = filtered(select(rec.Session), cell=cell, since=since, until=until).order_by(rec.Session.id.desc())
        with self.records.session() as s:
            out = []
            for row in s.scalars(q.limit(1000)):
                last = row.iterations[-1] if row.iterations else None
                out.append({"id": row.id, "cell": row.cell_name, "started_at": row.started_at, "operator": row.operator,
                            "outcome": rec.effective_outcome(row, self.records), "step": row.last_step,
                            "deviation_max": last.deviation_max if last else None,
                            "in_tolerance": last.in_tolerance if last else None, "virtual": is_virtual(row)})
            return out

    def detail(self, session_id: int) -> dict | None:
        """Everything about one session, or None.

        What the records hold is read once per change and kept (:meth:`_recorded`): a
        change to any row of the session adds a link to its hash chain
        (:mod:`wingalign.session.chain`), whatever process wrote it, so the chain's length
        tells whether the kept copy is current. What lives in this process (the move, the
        plan waiting here) and whether the owner process still runs are added on every call."""
        base = self._recorded(session_id)
        if base is None:
            return None
        return self._live(copy.deepcopy(base["detail"]), base, session_id)

    def detail_json(self, session_id: int) -> bytes | None:
        """:meth:`detail` as the JSON API sends it (pydantic's encoding of a dict), or None;
        the bytes are kept until the session's records or its live state change, so a
        room of viewers reading it costs one encoding per change, not one per read."""
        base = self._recorded(session_id)
        if base is None:
            return None
        d = self._live(dict(base["detail"]), base, session_id)  # top-level keys only: the kept copy is not changed
        key = (base["stamp"], d["outcome"], d["state"], repr(d["verdict"]), d["report"])
        hit = base.get("json")
        if hit is not None and hit[0] == key:
            return hit[1]
        body = _JSON.dump_json(d)
        base["json"] = (key, body)
        return body

    def _live(self, d: dict, base: dict, session_id: int) -> dict:
        """``d`` with what lives in this process: outcome (owner alive?), state, verdict."""
        d["outcome"] = rec.effective_outcome(base["row"], self.records)
        job = self.moves_job(session_id)
        p = self.alignments.pending(session_id)
        waiting = None if p is None else ("awaiting_measurement" if p.measured is None else
                                          "approved" if p.approved_by else "awaiting_approval")
        d["state"] = session_state(d, job, waiting)
        d["verdict"] = _verdict(d)
        d["report"] = d["plan"] is not None
        return d

    def _stamp(self, session_id: int):
        """How many links the session's hash chain has now (one more on every change).
        Asked of the database at most every STAMP_TTL s while this process writes
        nothing (its own commits count at once; another process's show within STAMP_TTL)."""
        from wingalign.session.models import RecordLink

        now = time.monotonic()
        seen = self._stamps.get(session_id)
        if seen is not None and now - seen[0] < STAMP_TTL and seen[2] == self._writes[0]:
            return seen[1]
        writes = self._writes[0]
        t = RecordLink.__table__
        with self.records.engine.connect() as conn:
            stamp = conn.execute(select(func.max(t.c.seq)).where(t.c.chain == session_id)).scalar()
        self._stamps[session_id] = (now, stamp, writes)
        return stamp

    def _recorded(self, session_id: int) -> dict | None:
        """{"detail": the recorded part of :meth:`detail`, "row": the session's outcome and
        owner}, read again only when the session's chain grew; None for no session."""
        stamp = self._stamp(session_id)
        with self._cache_lock:
            hit = self._cache.get(session_id)
            if hit is not None and stamp is not None and hit[0] == stamp:
                self._cache.move_to_end(session_id)
                return hit[1]
        base = self._read_detail(session_id)
        if base is None:
            return None
        base["stamp"] = stamp
        with self._cache_lock:
            self._cache[session_id] = (stamp, base)
            self._cache.move_to_end(session_id)
            while len(self._cache) > 64:
                self._cache.popitem(last=False)
        return base

    def _read_detail(self, session_id: int) -> dict | None:
        from types import SimpleNamespace

        from wingalign.session.query import is_virtual
        from wingalign.station.users import list_events

        with self.records.session() as s:
            row = s.get(rec.Session, session_id)
            if row is None:
                return None
            its = [_iteration(it) for it in row.iterations]
            nominal = dict(row.nominal or {})
            names = list(nominal.get("names", []))
            with_plan = [it for it in its if it["plan"] is not None]
            with_exec = [it for it in its if it["execution"] is not None]
            fits = [it["fit"] for it in its if it["fit"] is not None]
            d = {"id": row.id, "cell": row.cell_name, "started_at": row.started_at, "ended_at": row.ended_at,
                 "operator": row.operator, "outcome": row.outcome, "stop_reason": row.stop_reason,
                 "last_step": row.last_step, "target": list(row.target), "tolerance": dict(row.tolerance),
                 "controller": row.controller, "virtual": is_virtual(row), "points": names, "iterations": its,
                 "deviations": _deviation_rows(its, names), "fit": fits[-1] if fits else None,
                 "plan": with_plan[-1]["plan"] if with_plan else None,
                 "execution": with_exec[-1]["execution"] if with_exec else None}
            d["mating_name"], d["key_characteristics"] = _characteristics(row.iterations)
            d["zones"] = _zone_history(row.iterations)
            owner = SimpleNamespace(outcome=row.outcome, owner_pid=row.owner_pid, owner_host=row.owner_host,
                                    cell_hold=row.cell_hold, cell_name=row.cell_name)
        d["events"] = list_events(self.records, session_id=session_id, limit=200)
        d["files"] = _files_read(nominal, d["events"])
        d["rule"] = next((dict(e["detail"]) for e in d["events"] if e["kind"] == "next_step"), None)  # the rule's last step
        d["next_step"] = None if d["rule"] is None else d["rule"].get("words")
        return {"detail": d, "row": owner}

    def cell_names(self) -> list[str]:
        """The cells offered for new sessions."""
        return list(self.settings.cells) or ["paper-2009"]

    def recorded_cells(self) -> list[str]:
        """Every cell name in the records and the cells offered (the list page's filter)."""
        with self.records.session() as s:
            names = set(s.scalars(select(rec.Session.cell_name).distinct()))
        return sorted(names | set(self.cell_names()))

    def load_cell(self, name: str):
        """The cell offered under ``name`` (FieldError "cell" if none)."""
        from wingalign.model.cell import load_cell

        if name not in self.cell_names():
            raise FieldError("cell", f"{name!r} is not a cell of this station ({', '.join(self.cell_names())})")
        return load_cell(self.settings.cells.get(name))

    def defaults(self) -> dict:
        """The new-session form's defaults: the first cell's move target (mm, deg) and 0.1 mm."""
        cell = self.load_cell(self.cell_names()[0])
        U = np.asarray(cell.move.target, dtype=float)
        return {"target": [round(v, 6) for v in [*(U[:3] * 1e3), *np.degrees(U[3:])]], "tolerance": 0.1}

    def files_read(self, session_id: int) -> list[dict]:
        """How each point file of the session was read (see :func:`_files_read`)."""
        d = self.detail(session_id)
        return d["files"] if d else []

    def state(self, session_id: int) -> str:
        d = self.detail(session_id)
        return d["state"] if d else "unknown"

    def _plan_run(self, session_id: int):
        """(run, plan dict) of the session's last plan, or (None, None)."""
        d = self.detail(session_id)
        if d is None or d["plan"] is None:
            return None, None
        with self.records.session() as s:
            row = s.get(rec.Session, session_id)
            text, source = row.cell_text, row.cell_source or row.cell_name
        return self.runs.run(d["plan"], text, source), d["plan"]

    def figures(self, session_id: int) -> dict:
        """The plan's figures (3D view, per-axis plots) as plotly dicts; {} without a plan."""
        from wingalign.station.plots import figures_of

        run, _ = self._plan_run(session_id)
        return {} if run is None else figures_of(run)

    def report_html(self, session_id: int) -> str | None:
        """The plan's self-contained HTML report (plotly inlined), or None without a plan."""
        from wingalign.report.page import build_report

        run, plan = self._plan_run(session_id)
        if run is None:
            return None
        return build_report(run, mesh=None, title=f"session {session_id}: plan {plan['id']} ({plan['verdict']})")

    def outcome_of(self, session_id: int, job) -> dict:
        """The ``done`` event of the live stream: how the move ended and the verdict."""
        d = self.detail(session_id) or {}
        v = d.get("verdict") or {}
        ex = d.get("execution") or {}
        return {"completed": bool(ex.get("completed")), "stop_reason": job.stop_reason or ex.get("stop_reason"),
                "error": job.error, "verdict": v.get("text") or (job.error or "no verdict"),
                "in_tolerance": v.get("kind") == "ok", "state": d.get("state")}

    def moves_job(self, session_id: int):
        return None if self.moves is None else self.moves.get(session_id)

    moves = None  # set by create_app (the station's Moves)

    # -- acting -----------------------------------------------------------------------

    def create(self, actor: str, form, files: dict) -> int:
        """A new session from the uploaded files (``files``: field -> (safe name, bytes)):
        fitted, planned, checked; its id. FieldError naming the field on bad input."""
        return self.alignments.create(actor, self.load_cell(form.cell), form, files)

    def approve(self, actor: str, session_id: int) -> int:
        return self.alignments.approve(actor, session_id)

    def end(self, actor: str, session_id: int) -> None:
        self.alignments.end(actor, session_id)

    def execution(self, actor: str, session_id: int):
        return self.alignments.execution(actor, session_id)

    def measure(self, actor: str, session_id: int, files: dict, unit: str) -> None:
        """The wing's new measurement after a move on a real cell (see Alignments.measure)."""
        self.alignments.measure(actor, session_id, files, unit)

    def stop_cell(self) -> None:
        """Tell the controller to stop (the stop button with no move of ours running)."""
        self.alignments.stop_all()


def _verdict(d: dict) -> dict | None:
    """The verdict after the last move, in words (:func:`wingalign.station.answer.move_verdict`)."""
    from wingalign.station.answer import move_verdict

    return move_verdict(d)
