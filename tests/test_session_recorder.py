"""The database recorder: every step committed, read back from a fresh connection."""
from __future__ import annotations

import sqlite3
from types import SimpleNamespace

import numpy as np
import pyarrow.parquet as pq
from sqlalchemy import select

from wingalign.check.verdict import Finding, combine
from wingalign.metrology.fit import fit_points
from wingalign.metrology.pointfile import PointSet
from wingalign.session import models as m
from wingalign.session.recorder import DatabaseRecorder, MemoryRecorder
from wingalign.session.records import effective_outcome, open_records
from wingalign.session.tolerance import Tolerance, deviation

NOM = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.2]])


def _info():
    return dict(cell_name="paper", cell_source="cells/p.toml", cell_text="[cell]\n", cell_sha256="0" * 64,
                software_version="0.1.0", operator="ann", target=np.zeros(6), tolerance={"position": 5e-5},
                max_iterations=5, nominal={"names": list("ABCD"), "xyz": NOM}, tracker="sim", controller="sim", settings={})


def _steps(rec):
    sid = rec.begin_session(_info())
    it = rec.begin_iteration(0, {"P1.x": 0.1, "P1.y": 0.2})
    meas = NOM + [1e-3, 0, 0] + np.random.default_rng(0).normal(0, 1e-5, NOM.shape)
    ps = PointSet(names=tuple("ABCD"), xyz=meas, sigma=np.full((4, 3), 1e-5), lines=(2, 3, 4, 5), source="x", unit="mm")
    reading = SimpleNamespace(points=ps, source="virtual tracker", raw=b"name,x,y,z\n", raw_name="r.csv", instrument="AT960",
                              station=(1.0, 2.0, 3.0), temperature=20.5, pressure=101325.0)
    mid = rec.measurement(it, reading)
    fit = fit_points("ABCD", NOM, meas, np.broadcast_to(np.eye(3) * 1e-10, (4, 3, 3)))
    dev = deviation(fit.names, NOM, fit.R, fit.X, fit.covariance, np.zeros(6), Tolerance(5e-5))
    fid = rec.fit(it, mid, fit, dev)
    decision = combine([Finding("limits", True, "12 limits hold")], require=("limits",))
    planned = SimpleNamespace(start=fit.U, target=np.zeros(6), parameters={"duration": 5.0}, plan_hash="ab" * 32, verdict="go",
                              decision=decision, violations=[], check_summary={"tightest": None})
    pid = rec.plan(it, fid, planned)
    if hasattr(rec, "records"):  # the database: the one verdict, in full, on the plan's row
        with rec.records.session() as s:
            assert s.get(m.Plan, pid).decision == decision.to_dict() and s.get(m.Plan, pid).decision["go"] is True
    rec.approval(pid, "ann")
    eid = rec.begin_execution(it, pid, "sim", "ann")
    record = SimpleNamespace(completed=True, state="IDLE", stop_reason=None, stopped_at=None, max_following_error=1e-5,
                             final_joint={"P1.x": 0.11}, link_lost_at=None, peak_internal_force=3.0, min_cup_margin=0.5,
                             commands=[{"name": "load", "wall_time": 1.7e9, "controller_time": 0.0, "plan_hash": "ab"},
                                       {"name": "start", "wall_time": 1.7e9 + 1, "controller_time": 0.1}],
                             state_changes=[{"from": "IDLE", "to": "RUNNING", "controller_time": 0.1},
                                            {"from": "RUNNING", "to": "IDLE", "controller_time": 5.1, "reason": "done"}],
                             feedback={"t": np.linspace(0, 1, 11), "act_pos": np.ones((11, 9))})
    rec.end_execution(eid, record)
    rec.end_iteration(it, "done")
    rec.problem(it, "old", "an old file")
    rec.end_session("in_tolerance", None, 0)
    return sid, dev


def test_database_recorder_commits_every_step(tmp_path):
    db = tmp_path / "w.db"
    rec = open_records(db)
    sid, dev = _steps(DatabaseRecorder(rec))
    rec.close()
    with sqlite3.connect(db) as conn:  # a fresh reader sees it all
        assert conn.execute("SELECT outcome, exit_code FROM sessions").fetchall() == [("in_tolerance", 0)]
    rec = open_records(db)
    with rec.session() as s:
        sess = s.get(m.Session, sid)
        assert effective_outcome(sess) == "in_tolerance" and sess.last_step == "ended: in_tolerance"
        it = sess.iterations[0]
        assert it.step == "done" and it.deviation_max == dev.max and it.joint_before == {"P1.x": 0.1, "P1.y": 0.2}
        meas = it.measurements[0]
        assert [p.name for p in meas.points] == list("ABCD") and meas.instrument == "AT960" and meas.temperature == 20.5
        ex = it.executions[0]
        assert [c.name for c in ex.commands] == ["load", "start"] and ex.commands[0].arguments == {"plan_hash": "ab"}
        assert [(c.from_state, c.to_state) for c in ex.state_changes] == [("IDLE", "RUNNING"), ("RUNNING", "IDLE")]
        assert ex.completed and ex.final_joint == {"P1.x": 0.11}
        fb = s.get(m.File, ex.feedback_file_id)
        table = pq.read_table(rec.resolve(fb.path))
        assert table.num_rows == 11 and "act_pos_8" in table.column_names
        assert it.plans[0].approved_by == "ann"
        kinds = [e.kind for e in s.scalars(select(m.Event).order_by(m.Event.id))]
        assert kinds == ["session_start", "approve", "start", "complete", "session_end"]
        assert s.scalars(select(m.Problem)).one().kind == "old"
    assert all(r["ok"] for r in rec.verify()) and len(rec.verify()) == 2


def test_a_running_session_whose_process_died_is_interrupted(tmp_path):
    rec = open_records(tmp_path / "w.db")
    r = DatabaseRecorder(rec)
    sid = r.begin_session(_info())
    with rec.session() as s:
        assert effective_outcome(s.get(m.Session, sid)) == "running"  # this process owns it
    with rec.session() as s, s.begin():
        s.get(m.Session, sid).owner_pid = 2**22 + 12345  # no such process
    with rec.session() as s:
        assert effective_outcome(s.get(m.Session, sid)) == "interrupted"


def test_memory_recorder_keeps_the_same_steps():
    rec = MemoryRecorder()
    _steps(rec)
    assert rec.iterations[0]["step"] == "done" and rec.outcome == ("in_tolerance", None, 0)
    assert rec.iterations[0]["execution"].completed and rec.problems[0]["kind"] == "old"
