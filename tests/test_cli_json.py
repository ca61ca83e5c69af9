"""``--json`` on every command: stdout holds one JSON document (the servers: JSON Lines),
its values are what the records and the files on disk say, the exit code is the verdict's,
and bad input with ``--json`` is the refusal of every command (exit 2, stdout empty, one
``error:`` line on stderr, no traceback).

Real components: the CLI in subprocesses (align, execute, controller, serve) or typer's
runner, a real SQLite file read back with :mod:`sqlite3`, a real OPC UA controller on a
free loopback port, a real uvicorn server. Every wait is bounded.
"""
from __future__ import annotations

import json
import queue
import signal
import sqlite3
import subprocess
import threading
import urllib.request
from pathlib import Path

import pytest
import typer
from controller_proc import WINGALIGN, env, execute_cmd, run
from paths import REPO
from station_kit import free_port
from typer.testing import CliRunner

from wingalign.cli import app

runner = CliRunner()
CELL = REPO / "cells" / "paper-2009-limits.toml"
NOM = REPO / "examples" / "wing-nominal.csv"
SIM = ["--sim-start-posture", "3,-2,2.5,0.2 deg,-0.15 deg,0.1 deg", "--duration", "2", "--target-posture", "0,0,0,0,0,0"]


def invoke(*args, input=None):
    return runner.invoke(app, [str(a) for a in args], input=input)


def doc_of(r) -> dict:
    """The one JSON document on stdout, its verdict (when it has one) matching the exit code."""
    out = r.stdout
    code = r.exit_code if hasattr(r, "exit_code") else r.returncode
    assert "Traceback" not in (r.stderr or ""), r.stderr
    d = json.loads(out)
    assert isinstance(d, dict)
    if "verdict" in d:
        assert d["verdict"]["exit_code"] == code, (d["verdict"], code)
    return d


def refused(r) -> None:
    """The refusal of every command, --json or not: exit 2, nothing on stdout, one message."""
    code = r.exit_code if hasattr(r, "exit_code") else r.returncode
    assert code == 2, (code, r.stdout, r.stderr)
    assert r.stdout == "" and r.stderr.lstrip().startswith("error:") and "Traceback" not in r.stderr, (r.stdout, r.stderr)


def rows(db, sql, *params):
    with sqlite3.connect(db) as con:
        return con.execute(sql, params).fetchall()


# ---------------------------------------------------------------------------
# every command has it
# ---------------------------------------------------------------------------


def _commands(group, prefix=()):
    for name, cmd in group.commands.items():
        if hasattr(cmd, "commands"):
            yield from _commands(cmd, prefix + (name,))
        else:
            yield prefix + (name,), cmd


def test_every_command_has_a_json_option():
    cmds = dict(_commands(typer.main.get_command(app)))
    assert {("align",), ("execute",), ("study",), ("sessions", "list"), ("users", "add"), ("controller",), ("serve",)} <= set(cmds)
    missing = [" ".join(n) for n, c in cmds.items() if not any("--json" in p.opts for p in c.params)]
    assert not missing, missing


@pytest.mark.parametrize("outcome, code, label", [("in_tolerance", 0, "GO"), ("not_reached", 1, "NO-GO"), ("stopped", 1, "NO-GO"),
                                                 ("stopped", 3, "LINK LOST"), ("stopped", 2, "REFUSED")])
def test_session_and_execution_verdicts_keep_their_exit_codes(outcome, code, label):
    from wingalign.check.verdict import combine, from_execution, session_verdict

    v = session_verdict(outcome, None if code == 0 else "why", code)
    assert (int(v.exit_code), v.label) == (code, label)
    if code == 2:  # the refused session (a tolerance it cannot show): one verdict, its reason in it
        assert v.reasons == ["stopped: why"] or "stopped: why" in v.reasons[0]
        return
    rec = {"completed": code == 0, "stop_reason": None if code == 0 else "P2.z", "state": "idle",
           "link_lost_at": 1.5 if code == 3 else None, "samples": 10, "max_following_error": 1e-6}
    assert int(combine(from_execution(rec)).exit_code) == code


# ---------------------------------------------------------------------------
# users
# ---------------------------------------------------------------------------


def test_users_json_names_the_users_never_the_hash(tmp_path):
    db = tmp_path / "u.db"
    r = invoke("users", "add", "ann", "--role", "engineer", "--db", db, "--password-stdin", "--json", input="correct horse 1\n")
    assert r.exit_code == 0, r.output
    d = doc_of(r)
    (uid, name, role, hashed), = rows(db, "SELECT id, name, role, password_hash FROM users")
    assert d["action"] == "added" and d["user"]["id"] == uid and d["user"]["name"] == name == "ann" and d["user"]["role"] == role
    assert hashed not in r.stdout and "hash" not in r.stdout and "correct horse" not in r.stdout
    invoke("users", "add", "bob", "--role", "viewer", "--db", db, "--password-stdin", input="another pass 2\n")
    r = invoke("users", "list", "--db", db, "--json")
    d = doc_of(r)
    assert [(u["id"], u["name"], u["role"]) for u in d["users"]] == rows(db, "SELECT id, name, role FROM users ORDER BY id")
    assert all(set(u) == {"id", "name", "role", "created_at"} for u in d["users"])
    assert not any(h in r.stdout for (h,) in rows(db, "SELECT password_hash FROM users"))
    r = invoke("users", "remove", "bob", "--db", db, "--json")
    d = doc_of(r)
    assert d["action"] == "removed" and d["user"]["name"] == "bob" and rows(db, "SELECT name FROM users") == [("ann",)]
    refused(invoke("users", "remove", "nobody", "--db", db, "--json"))
    refused(invoke("users", "add", "bad name!", "--role", "viewer", "--db", db, "--password-stdin", "--json", input="whatever 123\n"))
    refused(invoke("users", "add", "carl", "--role", "king", "--db", db, "--password-stdin", "--json", input="whatever 123\n"))


# ---------------------------------------------------------------------------
# align and sessions
# ---------------------------------------------------------------------------


def _align(db, *extra, timeout=300):
    return run([*WINGALIGN, "align", str(CELL), "--nominal", str(NOM), "--db", str(db), *SIM, *map(str, extra), "--json"], timeout=timeout)


@pytest.fixture(scope="module")
def aligned(tmp_path_factory):
    """One session aligned to tolerance on the virtual cell: (db, the align --json document)."""
    db = tmp_path_factory.mktemp("align") / "w.db"
    r = _align(db, "--sim-seed", "5")
    assert r.returncode == 0, r.stderr
    return db, doc_of(r)


def test_align_json_is_the_session_as_recorded(aligned):
    db, d = aligned
    (sid, outcome, code, reason), = rows(db, "SELECT id, outcome, exit_code, stop_reason FROM sessions")
    assert d["id"] == sid and d["outcome"] == outcome == "in_tolerance" and d["exit_code"] == code == 0 and d["stop_reason"] == reason
    assert d["verdict"]["go"] and d["verdict"]["exit_code"] == 0 and d["records"].endswith("w.db")
    its = rows(db, "SELECT i.number, i.deviation_max, i.in_tolerance, "
                   "(SELECT verdict FROM plans p WHERE p.iteration_id = i.id ORDER BY p.id DESC LIMIT 1), "
                   "(SELECT completed FROM executions e WHERE e.iteration_id = i.id ORDER BY e.id DESC LIMIT 1) "
                   "FROM iterations i WHERE i.session_id = ? ORDER BY i.number", sid)
    assert len(its) >= 2
    got = [(it["number"], it["deviation_max"], it["in_tolerance"], it["plan_verdict"], it["execution_completed"]) for it in d["iterations"]]
    assert got == [(n, dev, None if tol is None else bool(tol), pv, None if done is None else bool(done)) for n, dev, tol, pv, done in its]
    for it, (_, _, _, _, done), (_, dev_next, _, _, _) in zip(d["iterations"], its, its[1:]):  # after a move: the next measurement, as recorded
        assert it["deviation_after"] == (dev_next if done is not None else None)
    assert d["iterations"][-1]["deviation_after"] is None
    assert d["iterations"][0]["deviation_after"] < d["iterations"][0]["deviation_max"]
    assert {f["path"] for f in d["files"]} == {p for (p,) in rows(db, "SELECT path FROM files WHERE session_id = ?", sid)}


def test_sessions_json_list_show_verify_export(aligned, tmp_path):
    db, d = aligned
    assert doc_of(run([*WINGALIGN, "sessions", "list", "--db", str(db), "--json"]))["sessions"] == []  # virtual: kept out
    r = run([*WINGALIGN, "sessions", "list", "--db", str(db), "--json", "--virtual"])
    lst = doc_of(r)
    assert [(s["id"], s["outcome"], s["cell"]) for s in lst["sessions"]] == rows(db, "SELECT id, outcome, cell_name FROM sessions ORDER BY id")
    assert all(s["virtual"] for s in lst["sessions"])
    r = run([*WINGALIGN, "sessions", "show", str(d["id"]), "--db", str(db), "--json"])
    show = doc_of(r)
    assert [(i["number"], i["deviation_max"], i["deviation_after"]) for i in show["iterations"]] == [
        (i["number"], i["deviation_max"], i["deviation_after"]) for i in d["iterations"]]
    assert show["iterations"][0]["measurements"] and show["cell_text"]  # show --json is the full record
    r = run([*WINGALIGN, "sessions", "verify", "--db", str(db), "--json"])
    v = doc_of(r)
    n_files = rows(db, "SELECT count(*) FROM files")[0][0]
    assert r.returncode == 0 and v["ok"] and v["files"] == n_files == len(v["checked"]) and v["verdict"]["go"]
    out = tmp_path / "export"
    r = run([*WINGALIGN, "sessions", "export", str(d["id"]), "--db", str(db), "--out", str(out), "--json"])
    e = doc_of(r)
    assert r.returncode == 0 and e["out"] == str(out) and e["session"] == d["id"]
    on_disk = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    assert e["files"] == on_disk and {"session.json", "report.html", "manifest.json"} <= set(on_disk)
    assert json.loads((out / "session.json").read_text())["id"] == d["id"]
    # a file changed: verify's verdict is a no-go, exit 1, naming it
    raw = next(f for f in d["files"] if f["kind"] == "raw_measurement")
    p = db.parent / raw["path"]
    p.write_text(p.read_text() + "\n")
    try:
        r = run([*WINGALIGN, "sessions", "verify", "--db", str(db), "--json"])
        v = doc_of(r)
        assert r.returncode == 1 and not v["ok"] and v["verdict"]["label"] == "NO-GO"
        assert [x["path"] for x in v["problems"]] == [str(p)] and str(p) in v["verdict"]["reasons"][0]
    finally:
        p.write_text(p.read_text()[:-1])
    # bad input
    refused(run([*WINGALIGN, "sessions", "show", "99", "--db", str(db), "--json"]))
    refused(run([*WINGALIGN, "sessions", "list", "--db", str(tmp_path / "none.db"), "--json"]))
    refused(run([*WINGALIGN, "sessions", "export", str(d["id"]), "--db", str(db), "--out", str(out), "--json"]))  # a folder of another run


def test_align_json_not_reached_and_link_lost_and_refusals(tmp_path):
    db = tmp_path / "w.db"
    r = _align(db, "--max-iterations", "0")  # one measurement, no move: not reached
    d = doc_of(r)
    assert r.returncode == 1 and d["outcome"] == "not_reached" == rows(db, "SELECT outcome FROM sessions")[0][0]
    assert d["verdict"]["label"] == "NO-GO" and d["iterations"][0]["execution_completed"] is None
    assert rows(db, "SELECT exit_code FROM sessions") == [(1,)]
    # --resume --json: the same session, one more measurement, still not reached (no move allowed)
    r = run([*WINGALIGN, "align", "--resume", str(d["id"]), "--db", str(db), "--json"], timeout=300)
    d2 = doc_of(r)
    assert r.returncode == 1 and d2["id"] == d["id"] and d2["outcome"] == "not_reached"
    assert d2["resumed"] == rows(db, "SELECT resumed_count FROM sessions")[0][0] == 1
    assert [i["number"] for i in d2["iterations"]] == [n for (n,) in rows(db, "SELECT number FROM iterations ORDER BY number")]
    assert len(d2["iterations"]) == len(d["iterations"]) + 1
    # a controller nobody serves: the link is lost before a session begins
    tracker = tmp_path / "tracker"
    tracker.mkdir()
    db2 = tmp_path / "w2.db"
    r = run([*WINGALIGN, "align", str(CELL), "--nominal", str(NOM), "--db", str(db2), "--controller", f"opc.tcp://127.0.0.1:{free_port()}",
             "--tracker", str(tracker), "--yes", "--json"], timeout=120)
    d = doc_of(r)
    assert r.returncode == 3 and d["verdict"]["label"] == "LINK LOST" and d["id"] is None
    refused(_align(tmp_path / "w3.db", "--tolerance", "fast"))
    refused(run([*WINGALIGN, "align", str(CELL), "--nominal", str(tmp_path / "missing.csv"), "--db", str(tmp_path / "w4.db"), "--json"]))
    assert not (tmp_path / "w3.db").exists() and not (tmp_path / "w4.db").exists()


# ---------------------------------------------------------------------------
# execute (a real controller on loopback)
# ---------------------------------------------------------------------------


def test_execute_json_is_the_record_on_disk(controller, tmp_path, limits_program):
    ctl = controller("--speed", 20, "--watchdog", 2.0)
    out = tmp_path / "run"
    r = run([*execute_cmd(ctl.endpoint, out), "--json"])
    d = doc_of(r)
    assert r.returncode == 0, r.stderr
    rec = json.loads((out / "execution.json").read_text())
    assert d["execution"] == rec and d["record"] == str(out / "execution.json") and d["sent"] and d["out"] == str(out)
    assert rec["completed"] and d["verdict"]["go"] and d["verdict"]["checked"] == ["limits", "execution"]
    assert d["program"]["samples"] == len(limits_program.t) and d["program"]["plan_hash"] == limits_program.plan_hash == rec["plan_hash"]
    with open(out / "execution.csv") as fh:
        assert rec["samples"] == sum(1 for _ in fh) - 1
    assert d["check"] == json.loads((out / "check.json").read_text())


def test_execute_json_stopped_refused_and_link_lost(controller, tmp_path):
    ctl = controller("--speed", 20, "--watchdog", 2.0, "--fault", "P2.z:stall@5s")
    out = tmp_path / "stall"
    r = run([*execute_cmd(ctl.endpoint, out), "--json"])
    d = doc_of(r)
    rec = json.loads((out / "execution.json").read_text())
    assert r.returncode == 1 and d["verdict"]["label"] == "NO-GO" and not rec["completed"]
    assert d["execution"]["stop_reason"] == rec["stop_reason"] and "P2.z" in rec["stop_reason"] and rec["stop_reason"] in d["verdict"]["reasons"][0]
    # a move that breaks a limit: nothing sent, the check's violations are the verdict's reasons
    ctl2 = controller()
    fast = tmp_path / "fast"
    r = run([*execute_cmd(ctl2.endpoint, fast, "--duration", 4), "--json"])
    d = doc_of(r)
    chk = doc_of(invoke("check", CELL, "--duration", 4, "--json"))
    assert r.returncode == 1 and not d["sent"] and d["out"] is None and not fast.exists()
    assert len(d["verdict"]["reasons"]) == len(chk["violations"]) == len(d["check"]["violations"]) > 0
    # nobody listening: link lost, exit 3
    r = run([*execute_cmd(f"opc.tcp://127.0.0.1:{free_port()}", tmp_path / "none"), "--json"])
    d = doc_of(r)
    assert r.returncode == 3 and d["verdict"]["label"] == "LINK LOST" and not d["sent"] and not (tmp_path / "none").exists()
    refused(run([*execute_cmd("http://example.org", tmp_path / "none"), "--json"]))
    refused(run([*execute_cmd(ctl2.endpoint, tmp_path / "none", "--duration", "2 kg"), "--json"]))


def test_a_nul_in_out_is_a_refusal(tmp_path):
    refused(invoke("simulate", CELL, "--out", f"{tmp_path}/x\x00", "--no-figures", "--json"))  # found by test_fuzz_cli (was exit 70)
    refused(invoke("check", CELL, "--out", "\x00", "--json"))


def test_export_json_files_and_refusal(tmp_path):
    out = tmp_path / "csv"
    r = invoke("export", CELL, "--out", out, "--format", "csv", "--period", "0.01", "--json")
    assert r.exit_code == 0, r.output
    d = doc_of(r)
    assert d["out"] == str(out) and set(d["files"]) | {"check.json", "manifest.json"} == {p.name for p in out.iterdir()}
    written = json.loads((out / "check.json").read_text())
    assert d["check"] == {k: v for k, v in written.items() if k != "verdict"} and written["verdict"] == d["verdict"]  # check.json says the verdict too
    fast = tmp_path / "fast"
    r = invoke("export", CELL, "--out", fast, "--duration", 4, "--json")  # breaks a limit: refused, as a document
    d = doc_of(r)
    assert r.exit_code == 1 and d["out"] is None and d["files"] == [] and not fast.exists()
    assert d["verdict"]["label"] == "NO-GO" and len(d["verdict"]["reasons"]) == len(d["check"]["violations"]) > 0
    refused(invoke("export", CELL, "--out", tmp_path / "x", "--format", "dxf", "--json"))


# ---------------------------------------------------------------------------
# study
# ---------------------------------------------------------------------------


def test_study_json_is_the_summary_written(tmp_path):
    import pyarrow.parquet as pq

    out = tmp_path / "study"
    r = invoke("study", CELL, "--runs", 4, "--scheduler", "serial", "--no-figures", "--out", out, "--json")
    assert r.exit_code == 0, r.output
    d = doc_of(r)
    on_disk = json.loads((out / "study.json").read_text())
    assert {k: v for k, v in d.items() if k not in ("out", "files")} == on_disk
    assert d["out"] == str(out) and d["files"] == sorted(p.name for p in out.iterdir()) and "study.parquet" in d["files"]
    t = pq.read_table(out / "study.parquet").to_pydict()
    assert d["runs"] == len(t["index"]) == 4
    for p in d["tolerance_probability"]:
        hits = sum(1 for ok, n in zip(t["in_tolerance"], t["iterations"]) if ok and n <= p["iterations"])
        assert p["runs_in_tolerance"] == hits and p["probability"] == hits / 4 and p["ci_low"] <= p["probability"] <= p["ci_high"]
    assert d["stopped_runs"] == sum(map(bool, t["stopped"]))
    refused(invoke("study", CELL, "--runs", 0, "--out", tmp_path / "s0", "--json"))
    refused(invoke("study", CELL, "--scheduler", "cloud", "--out", tmp_path / "s1", "--json"))
    assert not (tmp_path / "s0").exists() and not (tmp_path / "s1").exists()


# ---------------------------------------------------------------------------
# the servers: one JSON line when listening, one when stopped
# ---------------------------------------------------------------------------


class _Lines:
    """A subprocess's stdout lines, read by a thread (every wait bounded)."""

    def __init__(self, proc):
        self.q = queue.Queue()
        self.thread = threading.Thread(target=lambda: [self.q.put(line) for line in proc.stdout], daemon=True)
        self.thread.start()

    def get(self, timeout=120.0) -> dict:
        return json.loads(self.q.get(timeout=timeout))

    def rest(self, timeout=30.0) -> list:
        """Every line left once stdout closed (the process ended), each parsed as JSON."""
        self.thread.join(timeout)
        assert not self.thread.is_alive(), "stdout did not close"
        out = []
        while not self.q.empty():
            out.append(json.loads(self.q.get_nowait()))
        return out


def _stop(proc, sig):
    proc.send_signal(sig)
    try:
        return proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=10)
        raise


def test_controller_json_lines(tmp_path):
    from wingalign.execute.opcua_link import OpcUaLink

    p = subprocess.Popen([*WINGALIGN, "controller", str(CELL), "--endpoint", "opc.tcp://127.0.0.1:0", "--json"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env())
    try:
        lines = _Lines(p)
        up = lines.get()
        assert up["event"] == "listening" and up["endpoint"] == f"opc.tcp://127.0.0.1:{up['port']}" and up["cell"] == "paper-2009-limits"
        link = OpcUaLink(up["endpoint"])
        try:
            assert link.status().state == "idle"
        finally:
            link.close()
        assert _stop(p, signal.SIGTERM) == 0
        (down,) = lines.rest()  # exactly one more line: stdout holds the JSON lines only
        assert down["event"] == "stopped" and down["steps"] > 0 and down["overruns"] >= 0
    finally:
        if p.poll() is None:
            p.kill()
            p.wait(timeout=10)
    refused(run([*WINGALIGN, "controller", "--speed", "0", "--json"]))
    certs = tmp_path / "certs"
    d = doc_of(invoke("controller", "--make-certificates", certs, "--json"))
    written = [Path(p) for p in d["certificates"].values()]
    assert set(d) == {"certificates"} and written and all(p.parent == certs and p.is_file() for p in written)
    assert {"server-cert.der", "client-cert.der", "users.json"} <= {p.name for p in written}


def test_serve_json_lines(tmp_path):
    db = tmp_path / "r.db"
    p = subprocess.Popen([*WINGALIGN, "serve", "--db", str(db), "--port", "0", "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=env())
    try:
        lines = _Lines(p)
        up = lines.get()
        assert up["event"] == "listening" and up["url"] == f"http://127.0.0.1:{up['port']}/" and up["db"] == str(db)
        with urllib.request.urlopen(up["url"] + "login", timeout=10) as resp:  # it is listening
            assert resp.status == 200
        assert _stop(p, signal.SIGINT) == 0
        (down,) = lines.rest()  # exactly one more line: uvicorn's log (the access log too) is on stderr
        assert down == {"event": "stopped", "port": up["port"]}
    finally:
        if p.poll() is None:
            p.kill()
            p.wait(timeout=10)
    refused(run([*WINGALIGN, "serve", "--db", str(db), "--port", "70000", "--json"]))
