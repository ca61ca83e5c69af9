"""An alignment session against a real OPC UA controller process on loopback, whose
process is killed (SIGKILL) in the middle of a move.

``wingalign controller`` (a virtual cell served over asyncua) and ``wingalign align
--controller opc.tcp://... --tracker DIR`` are subprocesses; the test plays the tracker's
software: when the session asks for a measurement (its iteration row is there and it says
what it waits for), the test drops a point file of where the controller's wing is (the
ideal cell, no noise: the start posture, then the target once the move is done). Every
wait is on a condition, bounded.
"""
from __future__ import annotations

import json
import math
import sqlite3
import subprocess
import time

import numpy as np
from controller_proc import LIMITS, WINGALIGN, ControllerProc, env
from paths import REPO

from wingalign.metrology.pointfile import PointSet, read_points, write_points
from wingalign.virtual.tracker import points_in_cell

NOM = REPO / "examples" / "wing-nominal.csv"
START = (3e-3, -2e-3, 2.5e-3, math.radians(0.2), math.radians(-0.15), math.radians(0.1))
START_MM = ",".join([f"{v:.12g}" for v in np.array(START[:3]) * 1e3] + [f"{v:.12g} rad" for v in START[3:]])


def _query(db, sql, default=None):
    if not db.exists():
        return default
    try:
        with sqlite3.connect(db, timeout=5) as conn:
            return conn.execute(sql).fetchall()
    except sqlite3.OperationalError:  # the tables are being made
        return default


def _wait(cond, what, proc=None, timeout=180.0, poll=0.1):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        v = cond()
        if v:
            return v
        if proc is not None and proc.poll() is not None:
            raise AssertionError(f"the session ended ({proc.returncode}) while the test waited for {what}: {proc.stderr.read()}")
        time.sleep(poll)
    raise AssertionError(f"not within {timeout} s: {what}")


def _measurement_asked(db, n):
    """The session has begun iteration n and has no measurement for it yet."""
    rows = _query(db, "SELECT i.number, count(m.id) FROM iterations i LEFT JOIN measurements m ON m.iteration_id = i.id "
                      "GROUP BY i.id ORDER BY i.number", [])
    return any(num == n and k == 0 for num, k in rows)


def _drop(folder, posture, name):
    nom = read_points(NOM)
    xyz = points_in_cell(nom.xyz, np.asarray(posture, dtype=float))
    tmp = folder / f"{name}.part"  # the tracker software writes, then renames (a .part file is not read)
    write_points(tmp, PointSet(names=nom.names, xyz=xyz, sigma=None, lines=nom.lines, source="", unit="m"), "mm",
                 comment="instrument: test tracker")
    tmp.rename(folder / name)


def _journal_has(db, text):
    for p in (db.parent / f"{db.stem}-files").glob("session-*/execution-*-journal.jsonl"):
        if text in p.read_text():
            return True
    return False


def _align(*args):
    return subprocess.Popen([*WINGALIGN, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env())


def test_controller_killed_mid_move_exit_3_recorded_and_resumed_against_a_restarted_server(tmp_path):
    db, folder = tmp_path / "w.db", tmp_path / "tracker"
    folder.mkdir()
    ctl = ControllerProc(tmp_path, "--speed", 1, "--watchdog", 1.0, "--start-posture", START_MM)
    ctl2 = None
    try:
        p = _align("align", LIMITS, "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", db, "--tracker", folder,
                   "--controller", ctl.endpoint, "--yes", "--duration", "5", "--tracker-timeout", "120")
        _wait(lambda: _measurement_asked(db, 0), "the first measurement request", p)
        _drop(folder, START, "m0.csv")
        # mid-move: the controller took the program and started it (journaled), and the 5 s move runs at real time
        _wait(lambda: _journal_has(db, '"start"') and _journal_has(db, '"running"'), "the move to start", p)
        ctl.kill()  # SIGKILL to the controller's process group
        out, err = p.communicate(timeout=120)
        assert p.returncode == 3, (out, err)
        assert "link lost" in err and "Traceback" not in err
        # on record: the session stopped with the link loss, the execution says when, a problem says why
        (outcome, reason, code), = _query(db, "SELECT outcome, stop_reason, exit_code FROM sessions")
        assert outcome == "stopped" and code == 3 and "link lost" in reason
        (lost, completed), = _query(db, "SELECT link_lost_at, completed FROM executions")
        assert lost is not None and 0.0 <= lost < 5.0 and completed == 0
        assert ("link_lost",) in _query(db, "SELECT kind FROM problems")
        r = subprocess.run([*WINGALIGN, "sessions", "verify", "--db", db, "--json"], capture_output=True, text=True, timeout=120, env=env())
        assert r.returncode == 0 and json.loads(r.stdout)["ok"]

        # the server restarted on the same endpoint (the recorded one); its wing where the test says it is
        ctl2 = ControllerProc(tmp_path, "--endpoint", ctl.endpoint, "--speed", 20, "--watchdog", 2.0, "--start-posture", START_MM)
        assert ctl2.endpoint == ctl.endpoint
        p = _align("align", "--db", db, "--resume", "1", "--yes", "--tracker-timeout", "120")
        _wait(lambda: _measurement_asked(db, 1), "the re-measurement of the resumed session", p)
        _drop(folder, START, "m1.csv")
        _wait(lambda: _query(db, "SELECT count(*) FROM executions WHERE completed = 1", [(0,)])[0][0] == 1, "the move to end", p)
        _wait(lambda: _measurement_asked(db, 2), "the measurement after the move", p)
        _drop(folder, np.zeros(6), "m2.csv")
        out, err = p.communicate(timeout=120)
        assert p.returncode == 0, (out, err)
        assert "resuming session 1" in out and "measuring first" in out
        assert "waiting for a new point file in" in out and "ERS1" in out  # what it waits for, said clearly
        (outcome, resumed), = _query(db, "SELECT outcome, resumed_count FROM sessions")
        assert outcome == "in_tolerance" and resumed == 1
        assert [n for (n,) in _query(db, "SELECT number FROM iterations ORDER BY number")] == [0, 1, 2]
    finally:
        ctl.close()
        if ctl2 is not None:
            ctl2.close()
