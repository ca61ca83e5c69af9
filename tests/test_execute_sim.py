"""The execution layer in process: set-point programs, the controller's logic, SimLink.

Independent references: ``wingalign servo`` (the one-shot servo simulation) for the
feedback, the plan for the final joints, the plant's own internal force for the estimate
from the torques, a driven clock for the watchdog.
"""
from __future__ import annotations

import json

import numpy as np
import pytest
from paths import REPO

from wingalign.execute.controller import Controller
from wingalign.execute.link import SimLink
from wingalign.execute.program import ProgramError, SetpointProgram, StartOffsetError
from wingalign.execute.record import ExecutionRecord, feedback_columns
from wingalign.execute.supervision import Supervision
from wingalign.model.cell import load_cell
from wingalign.servo.api import simulate_servo
from wingalign.virtual import CalibrationErrors, VirtualCell

# the paper's cell with limits and cups, and its program: conftest's limits_cell / limits_program
cell = pytest.fixture(lambda limits_cell: limits_cell, name="cell", scope="session")
program = pytest.fixture(lambda limits_program: limits_program, name="program", scope="session")


@pytest.fixture(scope="module")
def reference(cell):
    return simulate_servo(cell)


def test_program_from_run_and_its_hash(cell, program):
    from wingalign.core.simulate import simulate

    run = simulate(cell)  # 100 Hz: the program is its move at the servo rate
    p = SetpointProgram.from_run(run)
    assert p.plan_hash == program.plan_hash and p.n_samples == 20001 and p.axes[:3] == ("P1.x", "P1.y", "P1.z")
    assert np.allclose(p.position[::10], run.joint.reshape(len(run.t), -1), atol=1e-12)
    moved = p.shifted(np.full(9, 1e-4))
    assert moved.plan_hash == p.plan_hash and moved.content_hash() != p.content_hash()
    assert np.allclose(moved.shift, 1e-4)
    bad = np.array(p.position)
    bad[5, 4] = np.nan
    with pytest.raises(ProgramError, match=r"position of P2.y at sample 5"):
        SetpointProgram(p.axes, p.period, p.t, bad, p.velocity, p.acceleration, p.torque, p.friction_torque)


def test_start_offset_rule(cell, program):
    actual = program.position[0] + np.linspace(-4e-4, 6e-4, 9)
    p = program.start_at(actual)
    assert np.allclose(p.position[0], actual) and np.allclose(p.shift, actual - program.position[0])
    actual[7] += 1e-3
    with pytest.raises(StartOffsetError, match=r"P3.y"):
        program.start_at(actual)


def test_simlink_executes_the_paper_move_like_the_servo(cell, program, reference):
    link = SimLink(VirtualCell(cell))
    seen = []
    rec = link.execute(program, on_feedback=seen.append)
    assert rec.completed and rec.state == "idle" and rec.stop_reason is None and rec.link_lost_at is None
    fb = rec.feedback
    assert len(seen) == len(fb["t"]) == 2001  # every 10 ms of controller time
    idx = np.rint(fb["t"] / cell.servo.period).astype(int)
    res = cell.servo.encoder_resolution.max()
    assert np.abs(fb["following_error"] - reference.following_error[idx].reshape(len(idx), -1)).max() <= 2.5 * res
    final = np.array([rec.final_joint[a] for a in program.axes])
    assert np.abs(final - reference.joint_measured[-1].ravel()).max() <= 2.5 * res
    assert np.abs(final - program.position[-1]).max() < 1e-5 + np.abs(reference.following_error[-1]).max()
    # the internal force estimated from the torques against the plant's own (ideal cell: ~0)
    assert rec.peak_internal_force < 20.0
    assert [c["command"] for c in rec.commands] == ["load", "start"]
    assert [s["state"] for s in rec.state_changes] == ["idle", "running", "idle"]


def test_internal_force_estimate_follows_the_plant(cell, program):
    vc = VirtualCell(cell, errors=CalibrationErrors(2e-4, np.deg2rad(0.002)), seed=0)  # peak ~360 N, below the derived 501 N limit
    link = SimLink(vc)
    rec = link.execute(program)
    truth = link.controller.stepper.run_view()
    fb = rec.feedback
    idx = np.rint(fb["t"] / cell.servo.period).astype(int)
    est, true = fb["internal_force"], truth.internal_force[idx]
    assert true.max() > 300  # the calibration errors load the cups
    assert np.abs(est - true).max() < 0.05 * true.max() + 15.0
    assert rec.completed and abs(max(rec.shift.values(), key=abs)) > 1e-5  # the program was shifted to the encoders


def test_cup_margin_estimate_follows_the_plant(cell, program):
    """Each sample's least cup margin, estimated from the torques (the station's reading),
    against the plant's own: the cup conditions on its true contact forces, at the
    sample's tick (servo.supervisor.cup_margins), and the controller's least of the move."""
    from wingalign.servo.supervisor import cup_margins

    vc = VirtualCell(cell, errors=CalibrationErrors(2e-4, np.deg2rad(0.002)), seed=0)
    link = SimLink(vc)
    rec = link.execute(program)
    truth = link.controller.stepper.run_view()
    fb = rec.feedback
    idx = np.rint(fb["t"] / cell.servo.period).astype(int)
    true = np.nanmin(np.stack(cup_margins(vc.true_cell, truth.contact_force_wing[idx]), axis=-1).reshape(len(idx), -1), axis=1)
    est = fb["cup_margin"]
    assert np.isfinite(est).all() and est.shape == (len(fb["t"]),)
    assert np.ptp(true) > 50.0  # the margin moves during the move: the comparison can fail
    assert np.abs(est - true).max() < 0.05 * np.abs(true).max() + 15.0
    assert abs(est.min() - rec.min_cup_margin) < 0.05 * abs(rec.min_cup_margin) + 15.0
    # the record keeps it: a column of execution.csv
    cols, data, _ = rec.table()
    assert cols[-2] == "cup_margin_est" and np.allclose(data[:, -1], est)


def test_stall_is_stopped_and_named(cell, program):
    link = SimLink(VirtualCell(cell, faults=["P2.z:stall@5s"]))
    rec = link.execute(program)
    assert not rec.completed and rec.state == "fault"
    assert rec.stop_reason == "following_error: P2.z"
    stopping = next(c for c in rec.state_changes if c["state"] == "stopping")
    assert 5.0 < stopping["t"] < 5.5 and stopping["reason"] == "following_error: P2.z"
    assert stopping["t"] < rec.stopped_at <= stopping["t"] + 2 * cell.servo.stop_time + 0.011  # the jammed axis: the timeout


def test_operator_stop_and_the_next_move(cell, program):
    link = SimLink(VirtualCell(cell))
    rec = link.execute(program, should_stop=lambda: link.controller.t >= 3.0)
    assert rec.state == "stopped" and rec.stop_reason == "operator" and not rec.completed
    assert 3.0 <= rec.stopped_at <= 3.2 + 2 * cell.servo.stop_time
    assert [c["command"] for c in rec.commands] == ["load", "start", "stop"]
    # the cell is where it stopped: the same program is refused (too far), the rest of the move is not
    with pytest.raises(StartOffsetError):
        link.execute(program)
    here = link.status().joint
    rest = SetpointProgram.from_cell(cell.with_move(start=link.vcell.posture))
    rec2 = link.execute(rest)
    assert rec2.completed and np.abs(rest.position[0] - here).max() < 1e-3


def test_controller_refuses_bad_programs(cell, program):
    ctl = Controller(VirtualCell(cell), max_samples=1000)
    with pytest.raises(ProgramError, match="at most 1000"):
        ctl.load(program)
    other = load_cell(REPO / "tests" / "data" / "paper-2009.toml")
    renamed = SetpointProgram(tuple(a.replace("P1", "Q1") for a in program.axes), program.period, program.t, program.position,
                              program.velocity, program.acceleration, program.torque, program.friction_torque)
    ctl = Controller(VirtualCell(other))
    with pytest.raises(ProgramError, match="Q1.x"):
        ctl.load(renamed)
    with pytest.raises(ProgramError, match="from the actual position"):
        ctl.load(program.shifted(np.full(9, 5e-3)))
    with pytest.raises(ProgramError, match="no program"):
        ctl.start()


def test_watchdog_stops_a_move_without_heartbeat(cell, program):
    now = [0.0]
    ctl = Controller(VirtualCell(cell), speed=1.0, watchdog=0.5, clock=lambda: now[0])
    ctl.load(program)
    ctl.start()
    for _ in range(10):  # 1 s with heartbeats every 0.1 s
        now[0] += 0.1
        ctl.heartbeat()
        ctl.step()
    assert ctl.state == "running"
    now[0] += 0.6  # the client dies
    ctl.step()
    assert ctl.state == "stopping" and ctl.stop_reason == "watchdog"
    for _ in range(20):
        now[0] += 0.1
        ctl.step()
    assert ctl.state == "stopped" and ctl.stop_reason == "watchdog"
    assert ctl.stopped_at < 1.7 + 2 * cell.servo.stop_time


def test_supervision_trips_on_following_error(cell):
    sup = Supervision(cell)
    ok = {"following_error": np.zeros(9), "internal_force": 10.0}
    assert sup.check(ok) is None
    bad = dict(ok, following_error=np.where(np.arange(9) == 4, 2e-3, 0.0))
    assert sup.check(bad) == "following_error: P2.y"
    assert sup.check(dict(ok, internal_force=1e6)) == "internal_force"


def test_record_files_and_journal(tmp_path, cell, program):
    rec = ExecutionRecord(axes=program.axes, plan_hash=program.plan_hash, endpoint="in-process")
    rec.open_journal(tmp_path / "journal.jsonl")
    link = SimLink(VirtualCell(cell))
    link.execute(program, record=rec)
    rec.close_journal()
    lines = [json.loads(x) for x in (tmp_path / "journal.jsonl").read_text().splitlines()]
    assert [x["event"] for x in lines][:3] == ["open", "state", "command"] and lines[-1]["state"] == "idle"
    out = tmp_path / "run"
    out.mkdir()
    rec.write(out)
    d = json.loads((out / "execution.json").read_text())
    assert d["completed"] and set(d["final_joint"]) == set(program.axes) and d["plan_hash"] == program.plan_hash
    head = (out / "execution.csv").read_text().splitlines()
    assert head[0].split(",") == feedback_columns(program.axes) and len(head) == 2002
    assert head[0].split(",")[1:5] == ["P1.x.ActPos", "P1.x.CmdPos", "P1.x.FollowingError", "P1.x.ActTorque"]
