"""Tests that kill the mutants a mutation audit of the suite left alive (issue 21).

Each test names the mutant it kills; each was checked by mutating the code by hand once,
seeing the test fail, and restoring it:

- the OPC UA client's heartbeat task never writing;
- the station's own supervision (the client side of run_program) never tripping;
- a controller that answers but sends no feedback never declared lost;
- the tracker folder reading ``.part`` files;
- an operator executing a plan nobody approved;
- a session judging or planning toward the zero posture instead of the target;
- ``align --margin`` parsed and ignored;
- a sign error in one component of the gyroscopic term omega x I omega of the required
  wrench (a conservation check: the gyroscopic moment does no work and is normal to the
  angular momentum).
"""
from __future__ import annotations

import math
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from paths import REPO

CELL = REPO / "cells" / "paper-2009-limits.toml"
EXAMPLES = REPO / "examples"


# -- the heartbeat task writes -----------------------------------------------------------

def test_the_clients_heartbeat_task_writes_while_polled_and_stops_after(controller):
    """Mutant: OpcUaLink._heartbeats never sending its heartbeat. The heartbeat is the
    KeepAlive method with the token Start gave (the server counts only the starting
    session's, opcua_server); a spy on the client's method calls counts them: they come
    while the client is alive (heartbeat() renewed), then stop."""
    from wingalign.execute.opcua_link import OpcUaLink

    ctl = controller("--speed", 1)
    a = OpcUaLink(ctl.endpoint)
    calls = []
    try:
        a._token = "0123456789abcdef" * 2  # as after Start: the task sends KeepAlive with this session's token
        keep_alive, send = a.m["KeepAlive"], a.iface.call_method

        async def spy(method, *args):
            if method == keep_alive:
                calls.append(time.monotonic())
            return await send(method, *args)

        a.iface.call_method = spy
        t_end = time.monotonic() + 1.0
        while time.monotonic() < t_end:
            a.heartbeat()
            time.sleep(0.05)
        n1 = len(calls)
        assert n1 >= 5, n1  # 0.1 s apart over 1 s (some slack for a loaded machine)
        time.sleep(a.heartbeat_period * 10 + 1.5)  # the liveness a heartbeat() gives is over: the task stops sending
        n2 = len(calls)
        time.sleep(0.5)
        assert len(calls) == n2, (n2, len(calls))
    finally:
        a.close()


# -- run_program's own supervision and the lost link -------------------------------------

def test_the_stations_own_supervision_trips_and_stops(limits_cell, limits_program):
    """Mutant: the client's ``sup.check`` never tripping. A following-error limit tighter
    than the controller's: the station trips first, sends stop, names itself."""
    from wingalign.execute.link import SimLink
    from wingalign.execute.supervision import Supervision
    from wingalign.virtual import VirtualCell

    link = SimLink(VirtualCell(limits_cell, faults=["P2.z:stall@2s"]))
    sup = Supervision(limits_cell, max_following_error=limits_cell.servo.max_following_error / 20)
    rec = link.execute(limits_program, supervision=sup)
    assert not rec.completed and rec.stop_reason.startswith("client: following_error"), rec.stop_reason
    assert any(c["command"] == "stop" and str(c.get("reason", "")).startswith("client:") for c in rec.commands), rec.commands
    assert rec.stopped_by == "station"
    assert any("supervision tripped" in n for n in rec.notes)


class _Mute:
    """A controller that answers every request but never sends feedback."""

    def __init__(self, program):
        from wingalign.execute.link import LinkStatus

        self.endpoint = "mute"
        self.status_ = LinkStatus("idle", program.axes, program.position[0].copy(), None)
        self.polls = 0
        self.now = 0.0

    def status(self):
        return self.status_

    def load(self, prog):
        pass

    def start(self):
        pass

    def stop(self):
        pass

    def heartbeat(self):
        pass

    def poll(self):
        self.polls += 1
        # a bounded test even for a mutant that never declares the link lost: idle after 2000 polls
        return ("running" if self.polls < 2000 else "idle"), None, [], {"t": 0.0}

    def wait(self, seconds):
        self.now += seconds


def test_a_controller_that_answers_without_feedback_is_declared_lost(limits_cell, limits_program):
    """Mutant: run_program never declaring a lost link when polls are answered but no
    sample comes. With a 0.5 s link timeout on a driven clock: lost after 0.5 s."""
    from wingalign.execute.link import run_program

    port = _Mute(limits_program)
    lost = []
    rec = run_program(port, limits_program, limits_cell, link_timeout=0.5, poll_period=0.01, clock=lambda: port.now,
                      on_link_lost=lost.append)
    assert rec.link_lost_at is not None and not rec.completed, rec.notes
    assert lost and "no feedback" in lost[0]
    assert 0.5 <= port.now <= 0.6, port.now  # declared at the timeout, not later


# -- the tracker folder skips .part files ------------------------------------------------

def test_the_tracker_folder_never_reads_a_part_file(tmp_path):
    """Mutant: FolderSource reading ``*.part`` (a file the tracker software is still
    writing). A complete-looking .part arrives first; the reading is the real file's."""
    from wingalign.metrology.pointfile import read_points
    from wingalign.session.tracker import FolderSource

    nominal = read_points(EXAMPLES / "wing-nominal.csv")
    measured = (EXAMPLES / "wing-measured.csv").read_bytes()
    src = FolderSource(tmp_path, timeout=20.0, poll=0.05, settle=0.1)
    refused = []

    def tracker():
        time.sleep(0.3)
        (tmp_path / "scan-1.csv.part").write_bytes(measured)
        time.sleep(1.0)  # well past the settle time: a .part file read would be read by now
        (tmp_path / "scan-1.csv").write_bytes(measured)

    th = threading.Thread(target=tracker)
    th.start()
    reading = src.measure(nominal, on_refused=lambda *a: refused.append(a))
    th.join()
    assert reading.source == str(tmp_path / "scan-1.csv") and refused == []


# -- the station never executes a plan nobody approved ------------------------------------

def test_an_operator_cannot_execute_a_plan_nobody_approved(tmp_path):
    """Mutant: Alignments.execution not requiring the approval. The operator's execute of a
    session awaiting approval is 409, nothing moves, and the plan stays unapproved."""
    from station_kit import CELLS, client, example_files, log_in, make_records
    from wingalign.station.app import create_app
    from wingalign.station.settings import StationSettings

    records = make_records(tmp_path)
    app = create_app(records, StationSettings(cells=CELLS, speed=50.0, deadman=30.0, start_grace=30.0))
    try:
        eng, op = client(app), client(app)
        csrf_e, csrf_o = log_in(eng, "engineer"), log_in(op, "operator")
        r = eng.post("/api/sessions", headers={"X-CSRF-Token": csrf_e}, data={"cell": "paper-2009-limits", "tolerance": "0.05"},
                     files=example_files())
        assert r.status_code == 201, r.text
        sid = r.json()["id"]
        assert r.json()["state"] == "awaiting_approval"
        r = op.post(f"/api/sessions/{sid}/execute", headers={"X-CSRF-Token": csrf_o})
        assert r.status_code == 409 and "no approved plan" in r.json()["detail"], r.text
        assert app.state.station.moves.get(sid) is None and app.state.station.moves.running() is None
        d = op.get(f"/api/sessions/{sid}").json()
        assert d["state"] == "awaiting_approval" and d["plan"]["approved_by"] is None and d["execution"] is None
        # approved, the same request is taken
        assert eng.post(f"/api/sessions/{sid}/approve", headers={"X-CSRF-Token": csrf_e}).status_code == 200
        assert op.post(f"/api/sessions/{sid}/execute", headers={"X-CSRF-Token": csrf_o}).status_code == 202
    finally:
        app.state.station.moves.shutdown()
        records.close()


# -- a non-zero target ------------------------------------------------------------------

TARGET = (1.5e-3, -1.0e-3, 0.8e-3, math.radians(0.05), math.radians(-0.04), math.radians(0.03))


def test_a_session_aligns_to_a_non_zero_target(limits_cell):
    """Mutant: judging or planning toward the zero posture instead of the target. From a
    start a few mm off, to a target 2 mm from zero: one move (no errors, no noise), the
    true wing (which the session never sees) at the target, not at zero."""
    from test_session_loop import NOMINAL, START, _run, _true_deviation

    from wingalign.session.connect import SimSettings
    from wingalign.session.recorder import MemoryRecorder
    from wingalign.session.steps import PlanOptions, Setup
    from wingalign.session.tolerance import Tolerance

    setup = Setup(cell=limits_cell, nominal=NOMINAL, target=np.array(TARGET), tolerance=Tolerance(5e-6),
                  plan=PlanOptions(duration=3.0))
    sim = SimSettings(seed=1, errors=(0.0, 0.0), noise=(0.0, 0.0), start_posture=START)
    out, vc = _run(limits_cell, sim, MemoryRecorder(), setup=setup)
    assert (out.outcome, out.exit_code, out.moves) == ("in_tolerance", 0, 1), out.reason
    # judged against the target: the first measurement's deviation is START's distance to it
    # (to 1 %: the virtual wing settles on its cups a little off START before the first measurement)
    first = out.iterations[0]["deviation_max"]
    to_target, to_zero = _true_deviation_from(START, TARGET, NOMINAL), _true_deviation_from(START, np.zeros(6), NOMINAL)
    assert first == pytest.approx(to_target, rel=1e-2) and abs(to_zero - to_target) > 0.05 * to_target, (first, to_target, to_zero)
    assert _true_deviation(vc, target=np.array(TARGET)) < 2e-6
    assert _true_deviation(vc, target=np.zeros(6)) > 1e-3  # and not at zero


def _true_deviation_from(U, T, nominal):
    from wingalign.core.rotations import euler313_to_matrix

    U, T = np.asarray(U), np.asarray(T)
    a = nominal.xyz @ euler313_to_matrix(U[3:]).T + U[:3]
    b = nominal.xyz @ euler313_to_matrix(T[3:]).T + T[:3]
    return np.linalg.norm(a - b, axis=1).max()


# -- align --margin ---------------------------------------------------------------------

def test_align_margin_is_applied(tmp_path):
    """Mutant: ``align --margin`` parsed and ignored. A 95 % margin no limit of the
    correction keeps: the plan is a no-go, nothing moves, exit 1; the margin on record."""
    import sqlite3

    db = tmp_path / "w.db"
    r = subprocess.run([sys.executable, "-m", "wingalign", "align", str(CELL), "--nominal", str(EXAMPLES / "wing-nominal.csv"),
                        "--target-posture", "0,0,0,0,0,0", "--db", str(db), "--sim-start-posture", "3,-2,2.5,0.2 deg,-0.15 deg,0.1 deg",
                        "--duration", "2", "--margin", "95%"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 1, (r.returncode, r.stdout, r.stderr)
    with sqlite3.connect(db) as c:
        plans = c.execute("SELECT verdict, json_extract(parameters, '$.margin') FROM plans").fetchall()
        moved = c.execute("SELECT count(*) FROM executions").fetchone()[0]
    assert plans and all(v == "no-go" and m == pytest.approx(0.95) for v, m in plans), plans
    assert moved == 0


# -- the gyroscopic term ----------------------------------------------------------------

@pytest.mark.parametrize("engine", ["numba", "numpy"])
def test_the_gyroscopic_moment_does_no_work_and_is_normal_to_the_momentum(engine):
    """Mutant: a sign error in one component of omega x I omega (core kernel, core
    dynamics). Of the required wrench's moment P_rot = I omega' + omega x I omega, the
    gyroscopic part g = P_rot - I omega' must satisfy omega . g = 0 (it does no work: the
    kinetic energy changes only by I omega') and (I omega) . g = 0 (|L| changes only by
    it), at every sample of a rotating move with a non-diagonal inertia."""
    from cells import make_cell

    from wingalign.core import kernel
    from wingalign.core.simulate import simulate_numpy

    cell = make_cell(inertia=[[780.0, 30.0, -20.0], [30.0, 750.0, 10.0], [-20.0, 10.0, 830.0]])
    cell = cell.with_move(start=[0.0, 0.0, 0.0, math.radians(2.0), math.radians(-1.5), math.radians(1.0)],
                          target=[0.0, 0.0, 0.0, math.radians(-1.0), math.radians(1.0), math.radians(-2.0)], duration=2.0)
    run = kernel.run_kernel(cell) if engine == "numba" else simulate_numpy(cell)
    I = np.asarray(cell.inertia, dtype=float)
    w, wd = run.motion.omega, run.motion.omegad
    g = run.wrench[:, 3:] - wd @ I.T
    Iw = w @ I.T
    scale = np.linalg.norm(w, axis=1) * np.linalg.norm(Iw, axis=1) * np.linalg.norm(w, axis=1)
    moving = scale > 1e-3 * scale.max()
    assert moving.sum() > 10 and np.abs(g[moving]).max() > 1e-6  # not vacuous: the wing turns, g is not nil
    assert np.abs(np.einsum("ij,ij->i", w, g)[moving] / scale[moving]).max() < 1e-9
    assert np.abs(np.einsum("ij,ij->i", Iw, g)[moving] / (scale[moving] * np.linalg.norm(Iw[moving], axis=1) + 1e-300)).max() < 1e-9


def test_a_stop_asked_before_the_move_starts_sends_no_start(limits_cell, limits_program):
    """A STOP pressed while the move is being prepared (the controller still idle: its
    stop then does nothing) must not let the move start afterwards."""
    from wingalign.execute.link import SimLink, StopAsked
    from wingalign.virtual import VirtualCell

    link = SimLink(VirtualCell(limits_cell))
    rec = link.execute(limits_program, should_stop=lambda: StopAsked("stop pressed by ann", "ann"))
    assert [c["command"] for c in rec.commands] == [] and not rec.completed
    assert rec.stop_reason == "stop pressed by ann" and rec.stopped_by == "ann" and link.controller.state == "idle"
    assert link.controller.samples == [] or len(link.controller.samples) == 0
