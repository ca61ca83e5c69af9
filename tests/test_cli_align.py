"""``wingalign align`` and ``wingalign sessions`` as a user runs them (subprocesses, real SQLite).

kill -9 at random moments, a tracker folder fed with bad files, two sessions writing one
database at once. Every wait is bounded.
"""
from __future__ import annotations

import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from paths import REPO

from wingalign.metrology.pointfile import PointSet, read_points, write_points

CELL = REPO / "cells" / "paper-2009-limits.toml"
NOM = REPO / "examples" / "wing-nominal.csv"
EXE = [sys.executable, "-c", "from wingalign.cli import main; main()"]
SIM = ["--sim-start-posture", "3,-2,2.5,0.2 deg,-0.15 deg,0.1 deg", "--duration", "2"]


def run(*args, timeout=300, **kw):
    return subprocess.run([*EXE, *map(str, args)], capture_output=True, text=True, timeout=timeout, **kw)


def align(db, *extra, **kw):
    return run("align", CELL, "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", db, *SIM, *extra, **kw)


def sessions(db, *args):
    r = run("sessions", *args, "--db", db)
    return r, (json.loads(r.stdout) if "--json" in args and r.stdout.strip() else None)


def test_align_records_a_session_that_lists_shows_exports_and_verifies(tmp_path):
    db = tmp_path / "w.db"
    r = align(db, "--sim-seed", "5", "--operator", "Ann <b>[bold]x[/]")
    assert r.returncode == 0, r.stderr
    assert "session result: In tolerance" in r.stdout and "in_tolerance" not in r.stdout and "Traceback" not in r.stderr
    _, lst = sessions(db, "list", "--virtual", "--json")
    assert [(s["id"], s["outcome"], s["cell"]) for s in lst["sessions"]] == [(1, "in_tolerance", "paper-2009-limits")]
    _, d = sessions(db, "show", "1", "--json")
    its = d["iterations"]
    assert its[0]["deviation_max"] > 5e-3 and its[0]["plan_verdict"] == "go" and its[0]["execution_completed"] is True
    assert its[-1]["deviation_max"] < 1e-4 and its[-1]["plan_verdict"] is None and its[-1]["execution_completed"] is None
    assert d["operator"] == "Ann <b>[bold]x[/]" and d["cell_sha256"] and "[cell]" in d["cell_text"]
    m0 = its[0]["measurements"][0]
    assert len(m0["points"]) == 8 and m0["raw_sha256"] and m0["instrument"].startswith("virtual")
    assert its[0]["executions"][0]["commands"][0]["name"] == "load"
    r, v = sessions(db, "verify", "--json")
    assert r.returncode == 0 and v["ok"] and v["files"] >= 4
    out = tmp_path / "export"
    r, _ = sessions(db, "export", "1", "--out", out)
    assert r.returncode == 0, r.stderr
    page = (out / "report.html").read_text()
    assert "Ann &lt;b&gt;[bold]x[/]" in page and "<b>[bold]" not in page and "before (mm)" in page
    exported = json.loads((out / "session.json").read_text())
    assert all((out / f["export_path"]).is_file() for f in exported["files"])
    # a changed file is found
    raw = next(f for f in d["files"] if f["kind"] == "raw_measurement")
    p = db.parent / raw["path"]
    p.write_text(p.read_text().replace("ERS1", "ERSX"))
    r, v = sessions(db, "verify", "--json")
    assert r.returncode == 1 and not v["ok"] and "SHA-256" in v["problems"][0]["problem"]
    r, _ = sessions(db, "export", "1", "--out", tmp_path / "export2")
    assert r.returncode == 2 and not (tmp_path / "export2").exists()


@pytest.mark.parametrize("args, words", [
    (["--tolerance", "fast"], "--tolerance"),
    (["--sim-errors", "0.2 mm"], "--sim-errors"),
    (["--target-posture", "0,0,0"], "expected 6"),
    (["--controller", "ftp://x"], "--controller"),
    (["--sim-fault", "P9.x:stall@1s"], "P9"),
    (["--duration", "0.05"], "too few to check"),
    (["--margin", "10"], "--margin"),
    (["--max-rms", "-1"], "--max-rms"),
])
def test_bad_input_exits_2_with_a_message_and_writes_nothing(tmp_path, args, words):
    db = tmp_path / "w.db"
    r = align(db, *args)
    assert r.returncode == 2 and words in r.stderr and "Traceback" not in r.stderr
    assert not db.exists()


def _wait_for_iteration(db, timeout=120.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if db.exists():
            try:
                with sqlite3.connect(db, timeout=5) as conn:
                    if conn.execute("SELECT count(*) FROM iterations").fetchone()[0]:
                        time.sleep(0.5)
                        return
            except sqlite3.OperationalError:  # the tables are being made
                pass
        time.sleep(0.2)
    raise AssertionError(f"{db}: no iteration began within {timeout} s")


def _wait_for_sql(db, sql, timeout=120.0):
    """Until ``sql`` (a count) is non-zero in the SQLite file ``db``."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if db.exists():
            try:
                with sqlite3.connect(db, timeout=5) as conn:
                    if conn.execute(sql).fetchone()[0]:
                        return
            except sqlite3.OperationalError:  # the tables are being made
                pass
        time.sleep(0.05)
    raise AssertionError(f"{db}: {sql} never true within {timeout} s")


def test_tracker_folder_refuses_bad_old_and_foreign_files_and_nothing_moves(tmp_path):
    db, folder = tmp_path / "w.db", tmp_path / "tracker"
    folder.mkdir()
    (folder / "before.csv").write_text("name,x,y,z\nERS1,1,2,3\n")  # there before: not new, silently not used
    p = subprocess.Popen([*EXE, "align", CELL, "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", db, "--tracker", folder,
                          "--controller", "sim", "--tracker-timeout", "8", *SIM], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        _wait_for_iteration(db)  # the session is waiting for its first measurement
        (folder / "broken.csv").write_text("name,x,y,z\nERS1,1,2\n")
        nom = read_points(NOM)
        other = PointSet(names=tuple(f"MON{i}" for i in range(8)), xyz=nom.xyz, sigma=None, lines=tuple(range(8)), source="", unit="m")
        write_points(folder / "other.csv", other)
        write_points(folder / "old.csv", nom)
        os.utime(folder / "old.csv", (time.time() - 3600, time.time() - 3600))
        out, err = p.communicate(timeout=120)
    finally:
        p.kill()
    assert p.returncode == 1, err
    assert "broken.csv" in err and "other.csv" in err and "old.csv" in err and "no new point file" in err
    with sqlite3.connect(db) as conn:
        kinds = sorted(k for (k,) in conn.execute("SELECT kind FROM problems"))
        assert conn.execute("SELECT count(*) FROM executions").fetchone()[0] == 0
        assert conn.execute("SELECT count(*) FROM plans").fetchone()[0] == 0
        assert conn.execute("SELECT outcome FROM sessions").fetchone()[0] == "stopped"
    assert kinds == ["malformed", "old", "other_points", "timeout"]


def test_two_sessions_write_one_database_at_once(tmp_path):
    db = tmp_path / "w.db"
    cells = [CELL, tmp_path / "right.toml"]  # two cells: one cell runs one session at a time (session.hold)
    cells[1].write_text(CELL.read_text().replace('name = "paper-2009-limits"', 'name = "right-wing"', 1))
    procs = [subprocess.Popen([*EXE, "align", c, "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", db, *SIM,
                               "--sim-seed", str(s)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for s, c in ((1, cells[0]), (2, cells[1]))]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], [o[1] for o in outs]
    with sqlite3.connect(db) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        rows = conn.execute("SELECT s.id, s.outcome, count(i.id) FROM sessions s JOIN iterations i ON i.session_id = s.id GROUP BY s.id").fetchall()
    assert [(sid, o) for sid, o, _ in rows] == [(1, "in_tolerance"), (2, "in_tolerance")] and all(n >= 2 for *_, n in rows)
    r, v = sessions(db, "verify", "--json")
    assert r.returncode == 0 and v["ok"]


def test_one_cell_runs_one_session_at_a_time(tmp_path):
    db = tmp_path / "w.db"
    # session 1's move takes 120 s of wall time (the kill below ends it): the second session
    # starts while it runs however loaded the machine, once the move is seen to have begun
    p = subprocess.Popen([*EXE, "align", CELL, "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", db, *SIM[:-1], "120",
                          "--sim-speed", "1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        _wait_for_sql(db, "SELECT count(*) FROM executions WHERE ended_at IS NULL")  # session 1 is in its move
        r = align(db, "--sim-seed", "4")
        assert r.returncode == 2 and "session 1 is running" in r.stderr and "Traceback" not in r.stderr, r.stderr
        p.send_signal(signal.SIGKILL)  # its process gone, the cell is free again: the killed session is closed as interrupted
        p.wait(timeout=30)
    finally:
        p.kill()
    r = align(db, "--sim-seed", "4")
    assert r.returncode == 0, r.stderr
    _, lst = sessions(db, "list", "--virtual", "--json")
    assert [(s["id"], s["outcome"]) for s in lst["sessions"]] == [(1, "interrupted"), (2, "in_tolerance")]
    with sqlite3.connect(db) as conn:
        assert conn.execute("SELECT outcome FROM sessions WHERE id = 1").fetchone()[0] == "interrupted"


KILL_TRIALS = int(os.environ.get("WINGALIGN_KILL_TRIALS", "3"))


def _session_span(db, extra) -> float:
    """Wall seconds from the database's creation to the end of one uninterrupted session
    (the window the kills are drawn from: it follows this machine's speed)."""
    p = subprocess.Popen([*EXE, "align", CELL, "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", db, *SIM, *extra],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 300
    while not db.exists() and p.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    t0 = time.monotonic()
    assert p.wait(timeout=300) == 0
    return time.monotonic() - t0


def test_kill_9_at_random_moments_then_verify_and_resume(tmp_path):
    rng = random.Random(int(os.environ.get("WINGALIGN_KILL_SEED", "7")))
    pace = ["--sim-speed", "1"]  # the 2 s move takes 2 s of wall time: a window wide enough to land in
    span = _session_span(tmp_path / "ref.db", [*pace, "--sim-seed", "0"])
    # the kill moments: spread over the session's span, the first in its middle (so one trial surely interrupts)
    moments = [0.5 * span] + [rng.uniform(0.0, span) for _ in range(KILL_TRIALS - 1)]
    outcomes = []
    for trial, moment in enumerate(moments):
        db = tmp_path / f"k{trial}.db"
        p = subprocess.Popen([*EXE, "align", CELL, "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", db, *SIM,
                              *pace, "--sim-seed", str(trial)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 120
        while not db.exists() and p.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        time.sleep(moment)
        p.send_signal(signal.SIGKILL)
        p.wait(timeout=30)
        if not db.exists():
            outcomes.append("before the database")
            continue
        r, lst = sessions(db, "list", "--virtual", "--json")
        assert r.returncode == 0, r.stderr  # the database opens
        r, v = sessions(db, "verify", "--json")
        assert r.returncode == 0 and v["ok"], v
        if not lst["sessions"]:
            outcomes.append("before the session")
            continue
        state = lst["sessions"][0]["outcome"]
        outcomes.append(state)
        if state == "in_tolerance":
            continue
        assert state == "interrupted"
        r = run("align", "--db", db, "--resume", "1")
        assert r.returncode == 0, r.stderr
        _, d = sessions(db, "show", "1", "--json")
        assert d["outcome"] == "in_tolerance" and d["resumed"] == 1
        assert [it["number"] for it in d["iterations"]] == list(range(len(d["iterations"])))
        r, v = sessions(db, "verify", "--json")
        assert r.returncode == 0 and v["ok"]
    print(f"kill -9 trials over a {span:.1f} s session:", [f"{m:.2f} s: {o}" for m, o in zip(moments, outcomes)])
    assert "interrupted" in outcomes, outcomes  # the middle of a session is past its first commit and before its end


@pytest.mark.parametrize("fault, words", [("P3.x:stall@0.5s", ("internal_force", "following_error")),  # a stalled axis
                                          ("P1:release@1s", ("vacuum_lost", "cup"))])  # a cup that slips off: its vacuum lost
def test_sim_fault_stops_the_session_records_why_and_resume_finishes(tmp_path, fault, words):
    db = tmp_path / "w.db"
    r = align(db, "--sim-seed", "4", "--sim-fault", fault)
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr
    _, d = sessions(db, "show", "1", "--json")
    assert d["outcome"] == "stopped" and any(w in d["stop_reason"] for w in words), d["stop_reason"]
    ex = d["iterations"][0]["executions"][0]
    assert ex["completed"] is False and any(w in ex["stop_reason"] for w in words)
    assert [p["kind"] for p in d["problems"]] == ["move_stopped"]
    r = run("align", "--db", db, "--resume", "1", "--sim-fault", "none")  # the fault repaired
    assert r.returncode == 0, r.stderr
    _, d = sessions(db, "show", "1", "--json")
    assert d["outcome"] == "in_tolerance" and d["resumed"] == 1 and d["iterations"][1]["deviation_max"] is not None


def test_a_cell_without_limits_is_never_a_go(tmp_path):
    db = tmp_path / "w.db"
    r = run("align", "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", db, *SIM)  # the built-in case: no limits
    assert r.returncode == 1 and "nothing was checked" in r.stderr
    with sqlite3.connect(db) as conn:
        assert conn.execute("SELECT verdict FROM plans").fetchall() == [("no-go",)]
        assert conn.execute("SELECT count(*) FROM executions").fetchone()[0] == 0


def test_an_unreachable_controller_is_a_lost_link_exit_3(tmp_path):
    import socket

    with socket.socket() as s:  # a free port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    folder = tmp_path / "tracker"
    folder.mkdir()
    r = run("align", CELL, "--nominal", NOM, "--target-posture", "0,0,0,0,0,0", "--db", tmp_path / "w.db", "--tracker", folder,
            "--controller", f"opc.tcp://127.0.0.1:{port}", "--yes")
    assert r.returncode == 3 and "link lost" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "w.db").exists()
