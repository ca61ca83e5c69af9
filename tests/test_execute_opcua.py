"""End to end over a real OPC UA socket on loopback: `wingalign controller` and
`wingalign execute` as subprocesses (free ports, killed in teardown, every wait bounded).

Independent references: the plan (final joints), ``wingalign servo``'s simulation of the
same cell and seed (following error), the controller's state read by a second OPC UA
client (the watchdog), the exit codes and the files on disk.
"""
from __future__ import annotations

import json
import signal
import subprocess
import time

import numpy as np
import pytest
from controller_proc import WINGALIGN, connect, env, execute_cmd, run

from wingalign.execute.opcua_link import OpcUaLink


def _record(out):
    return json.loads((out / "execution.json").read_text())


def _table(out):
    import csv

    with open(out / "execution.csv") as fh:
        rows = list(csv.reader(fh))
    head = rows[0]
    data = np.array([[float(x) for x in r[:-1]] for r in rows[1:]])
    return head, data, [r[-1] for r in rows[1:]]


def test_loopback_end_to_end_at_speed_20(controller, tmp_path, limits_cell, limits_program):
    from wingalign.servo.api import simulate_servo

    ctl = controller("--speed", 20, "--watchdog", 2.0)
    out = tmp_path / "run"
    r = run(execute_cmd(ctl.endpoint, out))
    assert r.returncode == 0, r.stderr + r.stdout
    d = _record(out)
    assert d["completed"] and d["state"] == "idle" and d["link_lost_at"] is None and d["plan_hash"] == limits_program.plan_hash
    ref = simulate_servo(limits_cell)  # same cell, seed 0, no errors
    residual = np.abs(ref.following_error[-1]).ravel()
    final = np.array([d["final_joint"][a] for a in limits_program.axes])
    assert np.all(np.abs(final - limits_program.position[-1]) <= 1e-5 + residual)
    head, data, states = _table(out)
    t = data[:, 0]
    idx = np.rint(t / limits_cell.servo.period).astype(int)
    fe_cols = [head.index(f"{a}.FollowingError") for a in limits_program.axes]
    res = limits_cell.servo.encoder_resolution.max()
    assert len(t) == 2001 and states[-1] == "idle"
    assert np.abs(data[:, fe_cols] - ref.following_error[idx].reshape(len(idx), -1)).max() <= 2.5 * res
    j = json.loads((out / "check.json").read_text())
    assert j["feasible"]
    assert [x["event"] for x in map(json.loads, (out / "journal.jsonl").read_text().splitlines())].count("command") == 2


def test_stall_is_stopped_with_the_axis_named(controller, tmp_path):
    ctl = controller("--speed", 20, "--watchdog", 2.0, "--fault", "P2.z:stall@5s")
    out = tmp_path / "stall"
    r = run(execute_cmd(ctl.endpoint, out))
    assert r.returncode == 1, r.stderr + r.stdout
    d = _record(out)
    assert not d["completed"] and d["state"] == "fault" and "P2.z" in d["stop_reason"]
    assert "P2.z" in r.stderr


def test_controller_killed_mid_move(controller, tmp_path):
    import selectors

    ctl = controller("--speed", 1, "--watchdog", 2.0)
    out = tmp_path / "killed"
    proc = subprocess.Popen(execute_cmd(ctl.endpoint, out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env())
    said = None
    err = ""
    try:
        _wait_state(ctl.endpoint, "running", 120)
        time.sleep(1.0)
        ctl.kill()
        t_kill = time.monotonic()
        sel = selectors.DefaultSelector()
        sel.register(proc.stderr, selectors.EVENT_READ)
        while time.monotonic() - t_kill < 30 and said is None:
            if sel.select(timeout=0.05):
                line = proc.stderr.readline()
                err += line
                if "link lost" in line:
                    said = time.monotonic() - t_kill
                if not line:
                    break
        rc = proc.wait(timeout=60)
        err += proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
    assert rc == 3, err
    # the one wall-clock bound, a documented promise (README, `wingalign execute`: "said within
    # 2 s"): the operator learns at once that the axes are out of the station's supervision.
    # asyncua >= 2.0 fails the pending request when the socket closes (said ~0 s); 1.x only at
    # the request's own timeout (REQUEST_TIMEOUT + 0.5 s = 1.5 s). The process's exit after it is
    # no safety matter (the record is written first, checked below): the bounded wait above keeps
    # the test from hanging (interpreter shut-down alone took 0.4 s to 2.5 s on a loaded machine).
    assert said is not None and said < 2.0, err
    d = _record(out)
    assert d["link_lost_at"] is not None and not d["completed"] and d["samples"] > 0
    assert 0.5 < d["link_lost_at"] < 10.0


def test_client_killed_mid_move_the_watchdog_stops_the_axes(controller, tmp_path, limits_cell):
    ctl = controller("--speed", 1, "--watchdog", 0.5)
    out = tmp_path / "client"
    proc = subprocess.Popen(execute_cmd(ctl.endpoint, out), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env())
    other = None
    try:
        _wait_state(ctl.endpoint, "running", 120)
        other = connect(ctl.endpoint, 60)  # the observer, connected before the kill
        time.sleep(1.0)
        at_kill = other.status().state  # the move runs when its client dies (else the watchdog had nothing to stop)
        proc.send_signal(signal.SIGKILL)
        t_kill = time.monotonic()
        t_ctl_kill = other._call(other.v["ControllerTime"].read_value(), "read")  # a bit after the kill
        proc.wait(timeout=10)
        deadline = t_kill + 60
        while other.status().state in ("running", "stopping") and time.monotonic() < deadline:
            time.sleep(0.02)
        t_stopped = time.monotonic() - t_kill
        st = other.status()
        stopped_at = other._call(other.v["StoppedAt"].read_value(), "read")
    finally:
        if other is not None:
            other.close()
        if proc.poll() is None:
            proc.kill()
    assert at_kill == "running", at_kill
    assert st.state == "stopped" and st.stop_reason == "watchdog"
    # in the controller's time: no heartbeat for the watchdog time (0.5 s; the heartbeat
    # ran 0.1 s apart), then the controlled stop, at most 2 stop_time to standstill
    assert stopped_at - t_ctl_kill <= 0.5 + 0.1 + 2 * limits_cell.servo.stop_time + 0.05
    # and on the wall clock (a loaded machine may lag the simulation: generous)
    assert t_stopped < 0.5 + 0.1 + 2 * limits_cell.servo.stop_time + 3.0


def _wait_state(endpoint, state, timeout):
    """Wait (bounded) until a second client reads ``state`` from the controller."""
    deadline = time.monotonic() + timeout
    link = connect(endpoint, timeout)
    try:
        while link.status().state != state:
            if time.monotonic() > deadline:
                raise TimeoutError(f"the controller did not reach {state}")
            time.sleep(0.05)
    finally:
        link.close()


def test_unreachable_endpoint(tmp_path):
    import socket

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()  # a port nobody listens on
    out = tmp_path / "none"
    r = run(execute_cmd(f"opc.tcp://127.0.0.1:{port}", out))
    assert r.returncode == 3 and "cannot reach the controller" in r.stderr and not out.exists()
    r = run(execute_cmd("http://example.org", out))
    assert r.returncode == 2 and "opc.tcp://" in r.stderr and not out.exists()


def test_plan_for_another_cell_and_program_too_long(controller, tmp_path):
    from cells import paper_dict, write_cell

    d = paper_dict()
    for k, p in enumerate(d["positioner"]):
        p["name"] = f"Q{k + 1}"
    other = write_cell(tmp_path, d, "other.toml")
    plan = tmp_path / "plan"
    r = run([*WINGALIGN, "simulate", str(other), "--out", str(plan), "--no-figures", "--allow-unchecked"])  # the paper cell sets no limits
    assert r.returncode == 0, r.stderr
    ctl = controller("--max-samples", 1000)
    out = tmp_path / "out"
    r = run(execute_cmd(ctl.endpoint, out, "--plan", plan))
    assert r.returncode == 2 and "Q1.x" in r.stderr and "another cell" in r.stderr and not out.exists()
    r = run(execute_cmd(ctl.endpoint, out))
    assert r.returncode == 2 and "at most 1000" in r.stderr and not out.exists()


def test_check_refuses_a_move_that_breaks_a_limit(controller, tmp_path):
    ctl = controller()
    out = tmp_path / "fast"
    r = run(execute_cmd(ctl.endpoint, out, "--duration", 4))
    assert r.returncode == 1 and "nothing was sent" in r.stderr and not out.exists()
    link = OpcUaLink(ctl.endpoint)
    try:
        st = link.status()
        samples = link._call(link.v["ProgramSamples"].read_value(), "read")
    finally:
        link.close()
    assert st.state == "idle" and samples == 0


def test_ctrl_c_sends_stop(controller, tmp_path):
    ctl = controller("--speed", 1, "--watchdog", 2.0)
    out = tmp_path / "int"
    proc = subprocess.Popen(execute_cmd(ctl.endpoint, out), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env())
    try:
        _wait_state(ctl.endpoint, "running", 120)
        time.sleep(1.0)
        proc.send_signal(signal.SIGINT)
        rc = proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert rc == 1
    d = _record(out)
    assert d["state"] == "stopped" and d["stop_reason"] == "operator" and not d["completed"]
    assert any(c["command"] == "stop" for c in d["commands"])


def test_credentials_refused_and_accepted(controller, tmp_path):
    from wingalign.execute.opcua_link import AccessRefused

    certs = tmp_path / "certs"
    e = dict(env(), WINGALIGN_PASSWORD="correct horse")
    r = run([*WINGALIGN, "controller", "--make-certificates", str(certs), "--user", "alice"], env=e)
    assert r.returncode == 0, r.stderr
    users = json.loads((certs / "users.json").read_text())
    assert users["alice"].startswith("$argon2") and "correct horse" not in (certs / "users.json").read_text()
    ctl = controller("--secure", certs, "--speed", 20, "--watchdog", 2.0)
    with pytest.raises(AccessRefused):  # anonymous, no security: the server offers only Sign & Encrypt
        OpcUaLink(ctl.endpoint)
    with pytest.raises(AccessRefused):  # encrypted but anonymous
        OpcUaLink(ctl.endpoint, security=certs)
    with pytest.raises(AccessRefused):  # a wrong password
        OpcUaLink(ctl.endpoint, user="alice", password="wrong", security=certs)
    link = OpcUaLink(ctl.endpoint, user="alice", password="correct horse", security=certs)
    try:
        assert link.status().state == "idle"
    finally:
        link.close()
    out = tmp_path / "secure"
    r = run(execute_cmd(ctl.endpoint, out, "--secure", certs, "--user", "alice"), env=e)
    assert r.returncode == 0, r.stderr
    assert _record(out)["completed"]
    r = run(execute_cmd(ctl.endpoint, tmp_path / "anon"))
    assert r.returncode == 2 and "refused" in r.stderr and not (tmp_path / "anon").exists()
