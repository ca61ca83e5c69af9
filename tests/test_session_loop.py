"""The alignment loop against the virtual cell (real servo simulation, real SQLite records).

Independent references: the virtual cell's own true posture (which the session never
sees) for the deviation after the moves; the check's violations for a no-go plan; the
fault the virtual cell was given for a stopped move.
"""
from __future__ import annotations

import math
import os
import time

import numpy as np
import pytest
from paths import REPO
from sqlalchemy import select

from wingalign.core.rotations import euler313_to_matrix
from wingalign.metrology.pointfile import read_points
from wingalign.session import models as m
from wingalign.session.connect import SimSettings, make_link, make_source, make_virtual_cell
from wingalign.session.loop import align
from wingalign.session.recorder import DatabaseRecorder, MemoryRecorder
from wingalign.session.records import open_records
from wingalign.session.resume import resume_point, session_info, setup_from_session
from wingalign.session.steps import NotGo, PlanOptions, Setup, execute_plan, measure_and_fit, plan_correction
from wingalign.session.tolerance import Tolerance

START = (3e-3, -2e-3, 2.5e-3, math.radians(0.2), math.radians(-0.15), math.radians(0.1))
NOMINAL = read_points(REPO / "examples" / "wing-nominal.csv")


def _setup(cell, tol=1e-4, **kw):
    return Setup(cell=cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(tol), plan=PlanOptions(duration=3.0), **kw)


def _true_deviation(vc, nominal=NOMINAL, target=np.zeros(6)):
    U = vc.posture
    P = nominal.xyz
    a = P @ euler313_to_matrix(U[3:]).T + U[:3]
    b = P @ euler313_to_matrix(target[3:]).T + target[:3]
    return np.linalg.norm(a - b, axis=1).max()


def _run(cell, sim, recorder, setup=None, **kw):
    setup = setup or _setup(cell)
    link, vc = make_link("sim", cell, sim)
    recorder.begin_session(session_info(setup, operator="tester", tracker="sim", controller="sim", settings={"sim": sim.to_dict()}))
    out = align(setup, make_source("sim", vc), link, recorder, approve=lambda p, mm: "tester", controller="sim", **kw)
    return out, vc


def test_zero_errors_and_noise_need_exactly_one_move(limits_cell):
    sim = SimSettings(seed=1, errors=(0.0, 0.0), noise=(0.0, 0.0), start_posture=START)
    rec = MemoryRecorder()
    out, vc = _run(limits_cell, sim, rec, setup=_setup(limits_cell, tol=5e-6))
    assert (out.outcome, out.exit_code, out.moves) == ("in_tolerance", 0, 1)
    assert out.iterations[0]["deviation_max"] > 5e-3  # a few mm off at the start
    # what the session measured agrees with the virtual wing's true posture (which it never saw)
    assert out.iterations[-1]["deviation_max"] == pytest.approx(_true_deviation(vc), abs=1e-8)
    assert _true_deviation(vc) < 2e-6


SEEDS = int(os.environ.get("WINGALIGN_SEEDS", "10"))


def test_calibration_errors_and_noise_converge_within_three_moves(limits_cell):
    """Over SEEDS seeds (calibration errors 0.2 mm / 0.002 deg, B89.4.19 tracker noise), each
    from a start drawn a few mm and tenths of a degree off: in tolerance (0.1 mm at 95 %)
    within 3 moves, and the true wing (which the session never sees) in tolerance too."""
    rng = np.random.default_rng(2026)
    moves, devs = [], []
    for seed in range(SEEDS):
        start = tuple(np.concatenate([rng.uniform(-4e-3, 4e-3, 3), np.radians(rng.uniform(-0.3, 0.3, 3))]))
        sim = SimSettings(seed=100 + seed, start_posture=start)  # defaults: 0.2 mm, 0.002 deg; B89.4.19 tracker
        out, vc = _run(limits_cell, sim, MemoryRecorder())
        assert out.outcome == "in_tolerance" and 1 <= out.moves <= 3, (seed, out.reason)
        assert _true_deviation(vc) < 1e-4
        moves.append(out.moves)
        devs.append(_true_deviation(vc))
    print(f"{SEEDS} seeds: moves {dict(zip(*(a.tolist() for a in np.unique(moves, return_counts=True))))}, worst {max(moves)}; "
          f"largest true deviation at the end {max(devs) * 1e3:.4f} mm")


def test_a_session_on_record_verifies(limits_cell, tmp_path):
    sim = SimSettings(seed=11, start_posture=START)
    rec = open_records(tmp_path / "w.db")
    out, vc = _run(limits_cell, sim, DatabaseRecorder(rec))
    assert out.outcome == "in_tolerance" and all(r["ok"] for r in rec.verify())


def test_steps_one_by_one_and_a_no_go_plan_is_never_sent(limits_cell, tmp_path):
    sim = SimSettings(seed=2, start_posture=START)
    link, vc = make_link("sim", limits_cell, sim)
    rec = open_records(tmp_path / "w.db")
    r = DatabaseRecorder(rec)
    setup = _setup(limits_cell).__class__(**{**_setup(limits_cell).__dict__, "plan": PlanOptions(duration=0.1)})  # 11 samples at 100 Hz: enough to check (issue 14), far too fast to pass
    r.begin_session(session_info(setup, operator="t", tracker="sim", controller="sim", settings={}))
    it = r.begin_iteration(0, link.status().joint_dict())
    meas = measure_and_fit(setup, make_source("sim", vc), r, it)
    planned = plan_correction(setup, meas, r, it)  # 15 mm in 50 ms breaks the speed limits
    assert planned.verdict == "no-go" and planned.program is None
    assert any(v["quantity"] in ("speed", "accel") for v in planned.violations)
    before = vc.joint.copy()
    with pytest.raises(NotGo):
        execute_plan(link, planned, r, it, approved_by="t")
    assert np.array_equal(vc.joint, before)
    with rec.session() as s:
        assert s.scalars(select(m.Execution)).all() == []
        assert s.scalars(select(m.Plan)).one().verdict == "no-go"
        assert s.scalars(select(m.Problem)).one().kind == "no_go"


# the supervisors' reason: a stalled axis trips the internal force (the cups' no-slip capacity) or its following error
@pytest.mark.parametrize("fault, words", [("P3.x:stall@0.5s", ("internal_force", "following_error: P3.x")),
                                          ("P1:release@1s", ("vacuum_lost: P1", "cup"))])
def test_a_fault_stops_the_session_records_why_and_it_resumes(limits_cell, tmp_path, fault, words):
    sim = SimSettings(seed=4, start_posture=START, faults=(fault,))
    rec = open_records(tmp_path / "w.db")
    r = DatabaseRecorder(rec)
    out, vc = _run(limits_cell, sim, r)
    assert out.outcome == "stopped" and out.exit_code == 1 and any(w in out.reason for w in words), out.reason
    assert out.iterations[0]["execution_completed"] is False
    with rec.session() as s:
        row = s.get(m.Session, r.session_id)
        assert row.outcome == "stopped" and row.stop_reason == out.reason
        ex = s.scalars(select(m.Execution)).one()
        assert ex.completed is False and ex.stop_reason and [c.name for c in ex.commands][:2] == ["load", "start"]
        assert "stopped" in [c.to_state for c in ex.state_changes] or "fault" in [c.to_state for c in ex.state_changes]
        assert [(p.kind, p.message) for p in s.scalars(select(m.Problem))] == [("move_stopped", out.reason)]
    # resume, the fault repaired: it measures first, then finishes
    r2 = DatabaseRecorder(rec)
    r2.resume_session(r.session_id, "tester")
    with rec.session() as s:
        from wingalign.session.query import get_session

        row = get_session(s, r.session_id)
        setup = setup_from_session(row)
        point = resume_point(row)
    assert point["first_number"] == 1 and point["moves_done"] == 1
    sim2 = SimSettings(seed=4, start_posture=START)
    vc2 = make_virtual_cell(limits_cell, sim2, last_joint=point["last_joint"])
    last = np.array([point["last_joint"][f"{n}.{a}"] for n in limits_cell.names for a in "xyz"])
    # the rebuilt virtual wing sits where the encoders were (up to the strain the fault left: a rigid wing cannot keep it)
    assert np.abs(vc2.encoders().ravel() - last).max() < 1e-4
    link2, _ = make_link("sim", limits_cell, sim2, virtual_cell=vc2)
    out2 = align(setup, make_source("sim", vc2), link2, r2, approve=lambda p, mm: "tester", first_number=point["first_number"],
                 moves_done=point["moves_done"])
    assert out2.outcome == "in_tolerance"
    with rec.session() as s:
        assert s.get(m.Session, r.session_id).outcome == "in_tolerance"
        assert [i.number for i in s.get(m.Session, r.session_id).iterations] == list(range(1 + len(out2.iterations)))


class _LosingPort:
    """The in-process controller port, whose connection drops after ``polls`` polls (the
    controller keeps running without heartbeats until its watchdog stops the axes)."""

    def __init__(self, port, polls):
        self._port, self._left = port, polls
        self.endpoint = "flaky"

    def __getattr__(self, name):
        return getattr(self._port, name)

    def poll(self):
        from wingalign.execute.link import LinkLost

        self._left -= 1
        if self._left < 0:
            raise LinkLost("connection reset by peer")
        return self._port.poll()


def test_a_lost_link_stops_the_session_with_exit_3_and_it_resumes(limits_cell, tmp_path):
    sim = SimSettings(seed=6, start_posture=START)
    link, vc = make_link("sim", limits_cell, sim)
    link._port = _LosingPort(link._port, polls=3)
    rec = open_records(tmp_path / "w.db")
    r = DatabaseRecorder(rec)
    setup = _setup(limits_cell)
    r.begin_session(session_info(setup, operator="t", tracker="sim", controller="sim", settings={"sim": sim.to_dict()}))
    out = align(setup, make_source("sim", vc), link, r, approve=lambda p, mm: "t", controller="flaky")
    assert (out.outcome, out.exit_code) == ("stopped", 3) and "link lost" in out.reason
    with rec.session() as s:
        ex = s.scalars(select(m.Execution)).one()
        assert ex.link_lost_at is not None and ex.completed is False
        assert s.get(m.Session, r.session_id).outcome == "stopped"
        assert {p.kind for p in s.scalars(select(m.Problem))} == {"link_lost"}
    # the controller's watchdog stops the axes: the virtual cell ends not running (its
    # clock is the wall's: wait out the watchdog time first, or the move may simply finish)
    time.sleep(link.controller.watchdog + 0.2)
    for _ in range(200):
        link.controller.step(1000)
    # (stopped by its watchdog, not "idle": a move that ran to its end is no watchdog stop)
    assert link.controller.state == "stopped" and link.controller.stop_reason == "watchdog", (link.controller.state,
                                                                                              link.controller.stop_reason)
    # resumable: a new link, the session measures first and finishes
    r2 = DatabaseRecorder(rec)
    r2.resume_session(r.session_id, "t")
    with rec.session() as s:
        from wingalign.session.query import get_session

        point = resume_point(get_session(s, r.session_id))
    link2, _ = make_link("sim", limits_cell, sim, virtual_cell=vc)
    out2 = align(setup, make_source("sim", vc), link2, r2, approve=lambda p, mm: "t", first_number=point["first_number"],
                 moves_done=point["moves_done"])
    assert out2.outcome == "in_tolerance"
