"""Reading the records: the session list, one session in full, its export.

Plain-JSON dicts (SI units: m, rad; times ISO 8601 UTC) for ``wingalign sessions``
(``list``, ``show``, ``export``) and the station.
"""
from __future__ import annotations

import datetime as dt
import shutil
from pathlib import Path

from sqlalchemy import func, select
from sqlalchemy.orm import selectinload

from wingalign.io.jsonplain import to_plain
from wingalign.model.errors import InputError
from wingalign.session import models as m
from wingalign.session.records import effective_outcome

__all__ = ["list_sessions", "show_session", "export_session", "get_session", "is_virtual", "filtered", "trend",
           "OUTCOMES"]

OUTCOMES = ("running", "in_tolerance", "not_reached", "stopped", "interrupted")


def _iso(t):
    return None if t is None else t.isoformat()


def get_session(s, session_id: int) -> m.Session:
    """The session row with its iterations loaded; InputError if there is none."""
    row = s.scalars(select(m.Session).where(m.Session.id == session_id).options(
        selectinload(m.Session.iterations).selectinload(m.Iteration.measurements).selectinload(m.Measurement.points),
        selectinload(m.Session.iterations).selectinload(m.Iteration.fits),
        selectinload(m.Session.iterations).selectinload(m.Iteration.plans),
        selectinload(m.Session.iterations).selectinload(m.Iteration.executions).selectinload(m.Execution.commands),
        selectinload(m.Session.iterations).selectinload(m.Iteration.executions).selectinload(m.Execution.state_changes),
        selectinload(m.Session.iterations).selectinload(m.Iteration.mating_fits).selectinload(m.MatingFit.characteristics),
    )).one_or_none()
    if row is None:
        raise InputError(f"session {session_id}: no such session in this database")
    return row


def is_virtual(row: m.Session) -> bool:
    """The session ran on the virtual tracker or the virtual controller (the one
    definition: the pages, ``sessions list`` and ``trend`` all mark it so)."""
    return row.tracker == "sim" or row.controller == "sim"


def _day_start(d: dt.date) -> dt.datetime:
    return dt.datetime.combine(d, dt.time(), dt.timezone.utc)


def filtered(q, *, cell: str | None = None, since: dt.date | None = None, until: dt.date | None = None):
    """``q`` (a select of sessions) narrowed to a cell and to sessions started on or after
    ``since`` and on or before ``until`` (UTC dates, inclusive)."""
    if cell:
        q = q.where(m.Session.cell_name == cell)
    if since:
        q = q.where(m.Session.started_at >= _day_start(since))
    if until:
        q = q.where(m.Session.started_at < _day_start(until + dt.timedelta(days=1)))
    return q


def _keep(row, outcome, virtual, rec=None) -> bool:
    if outcome and effective_outcome(row, rec) != outcome:
        return False
    return virtual or not is_virtual(row)


def list_sessions(rec, *, cell=None, since=None, until=None, outcome: str | None = None, virtual: bool = False) -> list[dict]:
    """[{"id", "cell", "operator", "started", "ended", "outcome", "iterations", "last_step",
    "virtual"}], oldest first; narrowed by :func:`filtered`, by ``outcome`` (one of
    :data:`OUTCOMES`; InputError else), and without the virtual sessions unless ``virtual``."""
    if outcome is not None and outcome not in OUTCOMES:
        raise InputError(f"--outcome {outcome!r}: not one of {', '.join(OUTCOMES)}")
    with rec.session() as s:
        counts = dict(s.execute(select(m.Iteration.session_id, func.count()).group_by(m.Iteration.session_id)).all())
        rows = s.scalars(filtered(select(m.Session), cell=cell, since=since, until=until).order_by(m.Session.id))
        return [{"id": r.id, "cell": r.cell_name, "operator": r.operator, "started": _iso(r.started_at), "ended": _iso(r.ended_at),
                 "outcome": effective_outcome(r, rec), "iterations": counts.get(r.id, 0), "last_step": r.last_step,
                 "virtual": is_virtual(r)}
                for r in rows if _keep(r, outcome, virtual, rec)]


def _history_row(r: m.Session, rec=None) -> dict:
    """One ended session for the trend: the deviation its last measurement left (m), its
    moves (executions sent) and tracker uses (measurements), its duration (s)."""
    measured = [it for it in r.iterations if it.deviation_max is not None]
    return {"id": r.id, "started": _iso(r.started_at), "ended": _iso(r.ended_at), "outcome": effective_outcome(r, rec),
            "deviation_after": measured[-1].deviation_max if measured else None,
            "moves": sum(len(it.executions) for it in r.iterations),
            "measurements": sum(len(it.measurements) for it in r.iterations),
            "duration": (r.ended_at - r.started_at).total_seconds() if r.ended_at else None,
            "virtual": is_virtual(r)}


def trend(rec, cell: str, *, since=None, until=None, virtual: bool = False) -> dict:
    """A cell's history: {"cell", "sessions": [{"id", "started", "ended", "outcome",
    "deviation_after" m, "moves", "measurements", "duration" s, "virtual", "rules"}] in
    the order they ended, "limits": {"center", "ucl", "lcl"} (m) of the individuals
    chart of deviation_after (:mod:`wingalign.metrology.spc`), "mr_bar", "sigma"}.

    Only ended sessions with a measurement count; the virtual ones only with ``virtual``.
    ``rules``: the Western Electric rules the session's point breaks."""
    from wingalign.metrology.spc import individuals

    with rec.session() as s:
        q = filtered(select(m.Session), cell=cell, since=since, until=until).where(m.Session.ended_at.is_not(None))
        q = q.options(selectinload(m.Session.iterations).selectinload(m.Iteration.executions),
                      selectinload(m.Session.iterations).selectinload(m.Iteration.measurements))
        rows = [_history_row(r, rec) for r in s.scalars(q) if virtual or not is_virtual(r)]
    rows = sorted((r for r in rows if r["deviation_after"] is not None), key=lambda r: (r["ended"], r["id"]))
    ch = individuals([r["deviation_after"] for r in rows])
    for r, f in zip(rows, ch.flags):
        r["rules"] = list(f)
    return {"cell": cell, "virtual": virtual, "sessions": rows, "limits": ch.limits(), "mr_bar": ch.mr_bar,
            "sigma": ch.sigma}


def _measurement(mm: m.Measurement) -> dict:
    return {"id": mm.id, "at": _iso(mm.at), "source": mm.source, "instrument": mm.instrument, "station": mm.station,
            "temperature": mm.temperature, "pressure": mm.pressure, "unit": mm.unit, "raw_sha256": mm.raw_sha256,
            "points": {p.name: [p.x, p.y, p.z] for p in mm.points},
            "sigma": {p.name: [p.sx, p.sy, p.sz] for p in mm.points if p.sx is not None}}


def _fit(f: m.FitRecord) -> dict:
    return {"id": f.id, "posture": f.posture, "covariance": f.covariance, "residuals": f.residuals, "rms": f.rms,
            "rejected": f.rejected, "flagged": f.flagged, "lock": f.lock, "deviations": f.deviations,
            "deviation_max": f.deviation_max, "angle_deviation": f.angle_deviation, "in_tolerance": f.in_tolerance,
            "confidence": f.confidence, "detail": f.detail}


def _plan(p: m.Plan) -> dict:
    return {"id": p.id, "at": _iso(p.at), "start": p.start, "target": p.target, "parameters": p.parameters,
            "plan_hash": p.plan_hash, "verdict": p.verdict, "decision": p.decision, "violations": p.violations, "check": p.check,
            "approved_by": p.approved_by, "approved_at": _iso(p.approved_at)}


def _execution(e: m.Execution) -> dict:
    return {"id": e.id, "plan_id": e.plan_id, "started_at": _iso(e.started_at), "ended_at": _iso(e.ended_at),
            "controller": e.controller, "approved_by": e.approved_by, "completed": e.completed, "state": e.state,
            "stop_reason": e.stop_reason, "stopped_at": e.stopped_at, "link_lost_at": e.link_lost_at,
            "max_following_error": e.max_following_error, "peak_internal_force": e.peak_internal_force,
            "min_cup_margin": e.min_cup_margin, "final_joint": e.final_joint, "detail": e.detail,
            "feedback_file_id": e.feedback_file_id,
            "commands": [{"seq": c.seq, "name": c.name, "wall_time": _iso(c.wall_time), "controller_time": c.controller_time,
                          "arguments": c.arguments} for c in e.commands],
            "state_changes": [{"seq": c.seq, "from": c.from_state, "to": c.to_state, "wall_time": _iso(c.wall_time),
                               "controller_time": c.controller_time, "reason": c.reason} for c in e.state_changes]}


def _characteristics(mf: m.MatingFit | None) -> list | None:
    """[{"name", "deviation" (m, {J}), "zone" (m), "sigma" (m), "normalised", "in_zone", "confidence"}] or None."""
    if mf is None:
        return None
    return [{"name": c.name, "deviation": c.deviation, "zone": c.zone, "sigma": c.sigma, "normalised": c.normalised,
             "in_zone": c.in_zone, "confidence": c.confidence} for c in mf.characteristics]


def _mating(mf: m.MatingFit | None) -> dict | None:
    if mf is None:
        return None
    return {"name": mf.name, "posture": mf.posture, "covariance": mf.covariance, "rms": mf.rms, "residuals": mf.residuals,
            "rejected": mf.rejected, "target": mf.target, "method": mf.method, "objective": mf.objective, "moved": mf.moved}


def _iteration(it: m.Iteration) -> dict:
    plan = it.plans[-1] if it.plans else None
    ex = it.executions[-1] if it.executions else None
    mf = it.mating_fits[-1] if it.mating_fits else None
    return {"number": it.number, "started_at": _iso(it.started_at), "ended_at": _iso(it.ended_at), "step": it.step,
            "joint_before": it.joint_before, "deviation_max": it.deviation_max, "angle_deviation": it.angle_deviation,
            "in_tolerance": it.in_tolerance, "confidence": it.confidence,
            "plan_verdict": None if plan is None else plan.verdict,
            "plan_reasons": None if plan is None else list((plan.decision or {}).get("reasons", [])),
            "execution_completed": None if ex is None else ex.completed,
            "stop_reason": None if ex is None else ex.stop_reason,
            "posture": it.fits[-1].posture if it.fits else None,
            "mating": _mating(mf), "key_characteristics": _characteristics(mf),
            "measurements": [_measurement(x) for x in it.measurements], "fits": [_fit(x) for x in it.fits],
            "plans": [_plan(x) for x in it.plans], "executions": [_execution(x) for x in it.executions]}


def _final(its: list) -> dict:
    """final_posture: the wing's last fitted posture (6,) (None before any fit);
    key_characteristics: the last measurement's (None without a join)."""
    fitted = [it for it in its if it.get("posture") is not None]
    last = fitted[-1] if fitted else None
    return {"final_posture": None if last is None else last["posture"],
            "key_characteristics": None if last is None else last.get("key_characteristics")}


def show_session(rec, session_id: int, *, full: bool = True) -> dict:
    """One session: its row, iterations (each with deviation_max before the move,
    deviation_after it (the next iteration's measurement; None without a move or a next
    measurement), plan_verdict, execution_completed, and with ``full`` the measurements, fits, plans
    and executions), problems, events and files."""
    with rec.session() as s:
        r = get_session(s, session_id)
        its = [_iteration(it) for it in r.iterations]
        for it, nxt in zip(its, its[1:] + [None]):  # the deviation the move left: the next iteration measured it
            it["deviation_after"] = None if nxt is None or it["execution_completed"] is None else nxt["deviation_max"]
        if not full:
            for it in its:
                for k in ("measurements", "fits", "plans", "executions"):
                    it.pop(k)
        problems = [{"at": _iso(p.at), "iteration": p.iteration_id, "kind": p.kind, "message": p.message, "detail": p.detail}
                    for p in s.scalars(select(m.Problem).where(m.Problem.session_id == r.id).order_by(m.Problem.id))]
        events = [{"at": _iso(e.at), "actor": e.actor, "kind": e.kind, "detail": e.detail}
                  for e in s.scalars(select(m.Event).where(m.Event.session_id == r.id).order_by(m.Event.id))]
        files = [{"id": f.id, "kind": f.kind, "path": f.path, "sha256": f.sha256, "size": f.size}
                 for f in s.scalars(select(m.File).where(m.File.session_id == r.id).order_by(m.File.id))]
        return to_plain({
            "id": r.id, "cell": r.cell_name, "cell_source": r.cell_source, "cell_sha256": r.cell_sha256,
            "software_version": r.software_version, "operator": r.operator, "started": _iso(r.started_at),
            "ended": _iso(r.ended_at), "outcome": effective_outcome(r, rec), "stop_reason": r.stop_reason, "exit_code": r.exit_code,
            "last_step": r.last_step, "target": r.target, "tolerance": r.tolerance, "max_iterations": r.max_iterations,
            "tracker": r.tracker, "controller": r.controller, "virtual": is_virtual(r), "settings": r.settings, "resumed": r.resumed_count,
            "nominal": r.nominal, "iterations": its, "problems": problems, "events": events, "files": files,
            **_final(its),
            **({"cell_text": r.cell_text} if full else {}),
        })


def export_session(rec, session_id: int, out) -> Path:
    """Write ``out``: session.json (:func:`show_session`), files/ (copies of the referenced
    files, each checked against its SHA-256 first) and report.html. Atomic (all or nothing)."""
    from wingalign.io.results import atomic_folder, write_json
    from wingalign.session.report import session_page

    data = show_session(rec, session_id)
    bad = [r for r in rec.verify(session_id) if not r["ok"]]
    if bad:
        raise InputError(f"session {session_id}: {bad[0]['path']}: {bad[0]['problem']}; "
                         f"{len(bad)} referenced file(s) fail the check (wingalign sessions verify)")
    out = Path(out)
    with atomic_folder(out) as tmp:
        (tmp / "files").mkdir()
        with rec.session() as s:
            for f in data["files"]:
                dst = tmp / "files" / f"{f['id']}-{Path(f['path']).name}"
                if rec.in_database:
                    dst.write_bytes(rec.read_bytes(s, s.get(m.File, f["id"])))
                else:
                    shutil.copy2(rec.resolve(f["path"]), dst)
                f["export_path"] = f"files/{dst.name}"
        write_json(tmp / "session.json", data)
        (tmp / "report.html").write_text(session_page(data), encoding="utf-8")
    return out
