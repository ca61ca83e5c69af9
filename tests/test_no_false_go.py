"""Issue 21 ("never a false go, second pass"), as an adversary: every case the issue lists,
through the real command line, the station's API and forms, and the controller.

Every refusal: the documented exit code (2 bad input; 1 no-go), a message naming the
option, key or field and the value, no traceback, nothing on stdout, nothing written,
nothing sent. The bounds are one set of rules (wingalign.model.bounds) for all of them."""
from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from controller_proc import connect
from typer.testing import CliRunner

from wingalign.cli import app

runner = CliRunner()
REPO = Path(__file__).resolve().parents[1]
LIMITS = REPO / "cells" / "paper-2009-limits.toml"
PAPER = REPO / "src" / "wingalign" / "data" / "paper-2009.toml"
EX = REPO / "examples"


def invoke(*args, env=None):
    r = runner.invoke(app, [str(a) for a in args], env=env)
    assert "Traceback" not in r.output and "internal error" not in r.output, r.output
    return r


def refused(*args, needles=(), code=2, env=None):
    r = invoke(*args, env=env)
    assert r.exit_code == code, (args, r.exit_code, r.output)
    assert r.stdout == "" and r.stderr.lstrip().startswith("error:"), r.output  # (distributed 2024.8 leaves a blank line first)
    for n in needles:
        assert n in r.stderr, (n, r.stderr)
    return r


# ---------------------------------------------------------------------------
# the shared bounds
# ---------------------------------------------------------------------------


def test_the_bounds_refuse_non_finite_and_out_of_range_by_name():
    from wingalign.model.bounds import BoundError, RULES, bounded

    for rule in RULES:
        for bad in (math.inf, -math.inf, math.nan, "nan", None, True):
            with pytest.raises(BoundError) as e:
                bounded(rule, bad, f"--{rule}")
            assert f"--{rule} = " in str(e.value)
    assert bounded("watchdog", 0.5) == 0.5
    for bad in (0, -1, 60.5):
        with pytest.raises(BoundError, match=r"--watchdog = .*: out of range; it must be \(0, 60\] s"):
            bounded("watchdog", bad, "--watchdog")
    assert bounded("runs", 10.0) == 10 and isinstance(bounded("runs", 10.0), int)
    with pytest.raises(BoundError, match="a whole number"):
        bounded("runs", 2.5)
    with pytest.raises(BoundError, match=r"'1e308 mm': out of range; it must be \(0, 100\] mm"):
        bounded("tolerance.position", 1e305, "--tolerance", shown="1e308 mm")
    with pytest.raises(BoundError, match=r"\.\.\. \(203 characters\): not a number$"):  # a long value is shown cut
        bounded("runs", "9" * 200 + "x", "--runs")


# ---------------------------------------------------------------------------
# options of every command: exit 2, named, nothing written or sent
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("args, needles", [
    (["controller", PAPER, "--watchdog", "inf"], ["--watchdog = inf: not finite"]),
    (["controller", PAPER, "--watchdog", "0"], ["--watchdog = 0.0: out of range"]),
    (["controller", PAPER, "--watchdog", "-1"], ["--watchdog = -1.0: out of range"]),
    (["controller", PAPER, "--watchdog", "nan"], ["--watchdog = nan: not finite"]),
    (["controller", PAPER, "--max-samples", "0"], ["--max-samples = 0: out of range"]),
    (["controller", PAPER, "--speed", "inf"], ["--speed = inf"]),
    (["controller", PAPER, "--endpoint", "opc.tcp://[::1:4840"], ["--endpoint 'opc.tcp://[::1:4840'", "not a valid address"]),
    (["study", PAPER, "--runs", "1000000000000", "--scheduler", "serial"], ["--runs = 1000000000000: out of range"]),
    (["study", PAPER, "--runs", "0", "--scheduler", "serial"], ["--runs = 0"]),
    (["study", PAPER, "--connect-timeout", "nan", "--scheduler", "tcp://127.0.0.1:1"], ["--connect-timeout = nan"]),
    (["export", PAPER, "--period", "nan", "--allow-unchecked"], ["--period = nan: not finite"]),
    (["export", PAPER, "--period", "-1", "--allow-unchecked"], ["--period = -1.0"]),
    (["execute", LIMITS, "--link-timeout", "nan", "--endpoint", "opc.tcp://127.0.0.1:4840"], ["--link-timeout = nan: not finite"]),
    (["execute", LIMITS, "--link-timeout", "inf", "--endpoint", "opc.tcp://127.0.0.1:4840"], ["--link-timeout = inf"]),
    (["execute", LIMITS, "--max-start-offset", "nan", "--endpoint", "opc.tcp://127.0.0.1:4840"], ["--max-start-offset = nan"]),
    (["execute", LIMITS, "--endpoint", "opc.tcp://[::1:4840"], ["not a valid address"]),
    (["execute", LIMITS, "--endpoint", "opc.tcp://127.0.0.1:"], ["the port is empty"]),  # was exit 3
    (["execute", LIMITS, "--endpoint", "opc.tcp://127.0.0.1:0"], ["port 0 names no controller"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--tolerance", "1e308 mm"], ["--tolerance = '1e308 mm': out of range"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--tolerance", "inf mm"], ["--tolerance"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--tolerance", "0.1 mm, 1e9 deg"], ["--tolerance angle"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--confidence", "nan"], ["--confidence = nan"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--max-iterations", "100000000"], ["--max-iterations = 100000000"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--tracker-timeout", "nan"], ["--tracker-timeout = nan"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--sim-speed", "nan"], ["--sim-speed = nan"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--rate", "inf"], ["--rate = inf"]),
    (["align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--controller", "opc.tcp://[::1:4840", "--tracker", "."],
     ["not a valid address"]),
])
def test_option_values_refused_with_their_name(args, needles, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    extra = {"export": ["--out", tmp_path / "o"], "execute": ["--out", tmp_path / "o"], "study": ["--out", tmp_path / "o"],
             "align": ["--db", tmp_path / "r.db"]}.get(args[0], [])
    refused(*args, *extra, needles=needles)
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no folder, no records file


def test_unset_password_env_is_bad_input_not_a_lost_link(tmp_path):
    refused("align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--db", tmp_path / "r.db", "--controller", "opc.tcp://127.0.0.1:4840",
            "--tracker", tmp_path, "--user", "op", "--password-env", "WINGALIGN_TEST_UNSET_21",
            needles=["--password-env WINGALIGN_TEST_UNSET_21: the environment variable is not set"])
    assert not (tmp_path / "r.db").exists()


def test_study_file_bounds(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text("[study]\nmax_iterations = 100000000\n")
    refused("study", PAPER, "--study", f, "--scheduler", "serial", "--out", tmp_path / "o",
            needles=[f"{f}: study.max_iterations = 100000000: out of range; it must be a whole number in [0, 100]"])
    f.write_text('[study]\ntolerance = "1e308 mm"\n')
    refused("study", PAPER, "--study", f, "--scheduler", "serial", "--out", tmp_path / "o", needles=["study.tolerance", "out of range"])
    assert not (tmp_path / "o").exists()


# ---------------------------------------------------------------------------
# the one verdict on every path that sends or writes a move
# ---------------------------------------------------------------------------


def test_export_of_an_unchecked_move_is_no_go_and_writes_nothing(tmp_path):
    r = refused("export", PAPER, "--out", tmp_path / "o", "--format", "gcode", code=1, needles=["NO-GO: nothing was checked", "nothing was exported"])
    assert not (tmp_path / "o").exists()
    r = invoke("export", PAPER, "--out", tmp_path / "o", "--json")
    assert r.exit_code == 1 and json.loads(r.stdout)["verdict"]["label"] == "NO-GO" and json.loads(r.stdout)["out"] is None
    assert not (tmp_path / "o").exists()
    r = invoke("export", PAPER, "--out", tmp_path / "o", "--format", "gcode", "--allow-unchecked")
    assert r.exit_code == 0 and "GO: nothing was checked (allowed by --allow-unchecked)" in r.stdout
    man = json.loads((tmp_path / "o" / "manifest.json").read_text())
    assert man["verdict"]["go"] and man["verdict"]["allow_unchecked"]


@pytest.mark.parametrize("fmt, ext", [("csv", "csv"), ("gcode", "nc"), ("parquet", "parquet")])
def test_forced_export_exits_1_and_says_no_go_in_every_file(fmt, ext, tmp_path):
    out = tmp_path / "o"
    r = invoke("export", LIMITS, "--duration", "2", "--out", out, "--format", fmt, "--force")
    assert r.exit_code == 1 and "\nNO-GO: " in r.stdout, r.output
    man = json.loads((out / "manifest.json").read_text())
    assert man["verdict"]["label"] == "NO-GO" and not man["verdict"]["go"]
    assert json.loads((out / "check.json").read_text())["verdict"]["label"] == "NO-GO"
    files = sorted(out.glob(f"*.{ext}"))
    assert len(files) == (9 if fmt != "gcode" else 3)
    for f in files:
        if fmt == "parquet":
            import pyarrow.parquet as pq

            assert pq.read_schema(f).metadata[b"verdict"].startswith(b"NO-GO: ")
        else:
            head = f.read_text().splitlines()[:2]
            assert any(("verdict: NO-GO: " in h) for h in head), (f, head)
    if fmt == "csv":  # still read back as a PVT table
        from wingalign.execute.export import read_pvt

        assert len(read_pvt(files[0])["t_s"]) > 10


def test_a_cell_name_cannot_leave_its_gcode_comment(tmp_path):
    cell = tmp_path / "evil.toml"
    text = LIMITS.read_text()
    cell.write_text(text.replace('name = "paper-2009-limits"', 'name = "w ) M98 P9999 ("', 1))
    assert cell.read_text() != text
    r = invoke("export", cell, "--out", tmp_path / "o", "--format", "gcode")
    assert r.exit_code == 0, r.output
    for f in (tmp_path / "o").glob("*.nc"):
        for line in f.read_text().splitlines():
            if line.startswith("("):  # a comment line holds one comment and nothing after it
                assert line.endswith(")") and line.count("(") == 1 and line.count(")") == 1, line
            else:
                assert "M98" not in line and "P9999" not in line, line
    from wingalign.execute.export import gcode_comment

    assert gcode_comment("a(b)c;d\ne\x00é") == "a[b]c,d?e??"


def test_execute_of_an_unchecked_move_sends_nothing(tmp_path):
    """The built-in paper case sets no limit: before, execute sent it and printed GO. Now
    a no-go before any connection (the endpoint is never dialled: nothing listens there)."""
    r = refused("execute", PAPER, "--endpoint", "opc.tcp://127.0.0.1:9", "--out", tmp_path / "o", code=1,
                needles=["NO-GO: nothing was checked", "nothing was sent"])
    assert not (tmp_path / "o").exists()
    r = invoke("execute", PAPER, "--endpoint", "opc.tcp://127.0.0.1:9", "--out", tmp_path / "o", "--json")
    doc = json.loads(r.stdout)
    assert r.exit_code == 1 and doc["sent"] is False and doc["verdict"]["label"] == "NO-GO" and not (tmp_path / "o").exists()
    # --allow-unchecked lets it through to the link (here: nothing listens, exit 3)
    r = invoke("execute", PAPER, "--endpoint", "opc.tcp://127.0.0.1:9", "--out", tmp_path / "o", "--allow-unchecked")
    assert r.exit_code == 3, r.output


def test_execution_verdict_requires_the_limits():
    from types import SimpleNamespace

    from wingalign.execute.runner import execution_verdict

    nothing = SimpleNamespace(verdict_findings=lambda: [])
    done = {"completed": True, "samples": 10, "max_following_error": 1e-6}
    v = execution_verdict(nothing, done)
    assert v.exit_code == 1 and "nothing was checked of the move's limits" in v.headline()
    assert execution_verdict(nothing, done, allow_unchecked=True).exit_code == 0


@pytest.mark.parametrize("quiet", [False, True])
def test_align_ends_with_the_one_verdict_line(quiet, tmp_path):
    """align had no verdict line; -q keeps it (the paper case: no limits, the correction is not sent)."""
    r = invoke(*(["-q"] if quiet else []), "align", PAPER, "--nominal", EX / "wing-nominal.csv", "--db", tmp_path / "r.db")
    assert r.exit_code == 1, r.output
    last = r.stdout.strip().splitlines()[-1]
    assert last.startswith("NO-GO: ") and "nothing was checked of the move's limits" in last, r.stdout
    if quiet:
        assert r.stdout.strip().splitlines() == [last]


# ---------------------------------------------------------------------------
# the station: the same bounds, 422 naming the field, never a 500, nothing recorded
# ---------------------------------------------------------------------------


@pytest.fixture
def station(tmp_path):
    from station_kit import CELLS, make_records
    from wingalign.station.app import create_app
    from wingalign.station.settings import StationSettings

    records = make_records(tmp_path)
    app = create_app(records, StationSettings(cells=CELLS, speed=50.0, deadman=30.0, start_grace=30.0))
    yield app
    app.state.station.moves.shutdown()
    records.close()


FORM = {"cell": "paper-2009-limits", "x": "0", "y": "0", "z": "0", "phi": "0", "theta": "0", "psi": "0", "tolerance": "0.2"}


@pytest.mark.parametrize("field, value", [("tolerance", "inf"), ("tolerance", "1e308"), ("tolerance", "nan"), ("phi", "nan"),
                                          ("x", "inf"), ("psi", "1e9 deg"), ("angle_tolerance", "inf deg"), ("angle_tolerance", "nan")])
def test_station_values_bounded_by_the_same_rules(station, field, value):
    from station_kit import client, example_files, log_in

    c = client(station)
    csrf = log_in(c, "engineer")
    for path, headers, extra in (("/api/sessions", {"X-CSRF-Token": csrf}, {}), ("/sessions/new", {}, {"csrf": csrf})):
        r = c.post(path, headers=headers, data={**FORM, **extra, field: value}, files=example_files(), follow_redirects=False)
        assert r.status_code == 422, (path, r.status_code, r.text[:300])
        if path.startswith("/api"):
            detail = r.json()["detail"]
            assert [e["loc"][-1] for e in detail] == [field], detail
            assert f"{field} = " in detail[0]["msg"] and ("not finite" in detail[0]["msg"] or "out of range" in detail[0]["msg"])
    assert c.get("/api/sessions").json() == []  # nothing recorded


# ---------------------------------------------------------------------------
# the virtual controller as a real CNC
# ---------------------------------------------------------------------------


def _beyond_z(program, metres):
    """The program with P1.z ramped smoothly to ``metres`` beyond its plan at the end (the
    first set-point unchanged: the start-offset check passes, the software limit must not)."""
    import numpy as np
    from dataclasses import replace

    j = program.axes.index("P1.z")
    s = np.linspace(0.0, 1.0, program.n_samples)
    pos = program.position.copy()
    pos[:, j] += metres * (3 * s**2 - 2 * s**3)
    return replace(program, position=pos), j


def test_software_limits_refuse_a_program_beyond_the_stroke(limits_cell, limits_program):
    from dataclasses import replace

    from wingalign.execute.controller import Controller
    from wingalign.execute.program import ProgramError
    from wingalign.virtual.cell import VirtualCell

    ctl = Controller(VirtualCell(limits_cell), speed=float("inf"))
    far, j = _beyond_z(limits_program, 0.6)
    with pytest.raises(ProgramError, match=r"software limit: P1\.z at sample \d+ \(t = .* s\) is above the stroke's upper end"):
        ctl.load(far)
    with pytest.raises(ProgramError, match=r"software limit: P\d\.[xyz] at sample \d+ .* faster than the axis's max_speed"):
        ctl.load(replace(limits_program, velocity=limits_program.velocity * 10))
    assert ctl.program is None and ctl.state == "idle"
    assert ctl.load(limits_program) == limits_program.n_samples  # the planned move is inside every limit


def _wait(link, states, timeout):
    import time

    deadline = time.monotonic() + timeout
    while link.status().state not in states:
        assert time.monotonic() < deadline, f"the controller did not reach {states}"
        time.sleep(0.02)


def test_loadprogram_over_opc_ua_refuses_beyond_the_stroke(controller, limits_program):
    from wingalign.execute.program import ProgramError

    ctl = controller("--speed", 20)
    link = connect(ctl.endpoint)
    try:
        far, _ = _beyond_z(limits_program.start_at(link.status().joint), 0.6)
        with pytest.raises(ProgramError, match=r"refused LoadProgram: software limit: P1\.z at sample"):
            link.load(far)
        assert link.status().state == "idle"
        with pytest.raises(ProgramError, match="no program loaded"):  # nothing was loaded: nothing can start
            link.start()
    finally:
        link.close()


def test_another_clients_heartbeats_do_not_keep_a_dead_clients_move_alive(controller, tmp_path):
    """The executing client is killed mid-move; a second client keeps calling Heartbeat
    (KeepAlive with its own token) and writing the Heartbeat variable: the watchdog stops the move all
    the same (before, those writes kept it alive)."""
    import signal
    import subprocess
    import time

    from asyncua import ua
    from controller_proc import env, execute_cmd

    ctl = controller("--speed", 1, "--watchdog", 0.5)
    proc = subprocess.Popen(execute_cmd(ctl.endpoint, tmp_path / "o"), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env())
    other = None
    try:
        other = connect(ctl.endpoint)
        _wait(other, ("running",), 120)
        time.sleep(0.5)
        assert other.status().state == "running"  # the move runs at the kill
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
        answers, t_end = set(), time.monotonic() + 8.0
        while other.status().state == "running" and time.monotonic() < t_end:
            try:
                r = other._io.run(other.iface.call_method(other.m["KeepAlive"], ua.Variant("f" * 32, ua.VariantType.String)), 5)
                answers.add(r)
            except Exception:  # noqa: BLE001
                pass
            try:
                other._io.run(other.v["Heartbeat"].write_value(ua.Variant(int(time.monotonic() * 1000) % 2**32, ua.VariantType.UInt32)), 5)
                answers.add("written")
            except Exception:  # noqa: BLE001 - read-only: refused
                answers.add("write refused")
            time.sleep(0.05)
        _wait(other, ("stopped", "fault", "idle"), 30)
        st = other.status()
    finally:
        if other is not None:
            other.close()
        if proc.poll() is None:
            proc.kill()
    assert st.state == "stopped" and st.stop_reason == "watchdog", st
    assert "write refused" in answers and "written" not in answers
    assert any(isinstance(a, str) and a.startswith("not the session that started the move") for a in answers), answers


def test_stop_from_any_client(controller, tmp_path):
    import subprocess

    from controller_proc import env, execute_cmd

    ctl = controller("--speed", 1, "--watchdog", 2.0)
    proc = subprocess.Popen(execute_cmd(ctl.endpoint, tmp_path / "o"), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env())
    other = None
    try:
        other = connect(ctl.endpoint)
        _wait(other, ("running",), 120)
        other.stop()  # not the client that started it
        _wait(other, ("stopped",), 30)
        assert other.status().stop_reason == "stop_command"
        assert proc.wait(timeout=60) == 1
    finally:
        if other is not None:
            other.close()
        if proc.poll() is None:
            proc.kill()
    assert json.loads((tmp_path / "o" / "execution.json").read_text())["stop_reason"] == "stop_command"


def test_the_starting_clients_heartbeat_keeps_its_move_alive(controller, tmp_path):
    """The counterpart: a move 8 times longer than the watchdog (4 s of wall time, watchdog
    0.5 s) completes on its own client's KeepAlive calls."""
    from controller_proc import execute_cmd, run

    ctl = controller("--speed", 5, "--watchdog", 0.5)
    r = run(execute_cmd(ctl.endpoint, tmp_path / "o"))
    assert r.returncode == 0, r.stdout + r.stderr
    assert json.loads((tmp_path / "o" / "execution.json").read_text())["completed"]


# ---------------------------------------------------------------------------
# security: passwords (NIST SP 800-63B), forwarded headers, certificates
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("password, needle", [
    (" " * 8, "white space only"), (" " * 40, "white space only"), ("\t \u3000  \n  ", "white space only"),
    ("short", "at least 8 characters"), ("password123", "most common"), ("PassWord123", "most common"),
    ("qwertyuiop", "most common"), ("12345678", "most common"), ("aaaaaaaaaaa", "repeated or consecutive"),
    ("mnopqrstu", "repeated or consecutive"), ("x" * 1025, "at most 1024"),
])
def test_passwords_refused_as_nist_says(password, needle):
    from wingalign.model.passwords import PasswordError, check_password

    with pytest.raises(PasswordError, match=needle):
        check_password(password)


def test_passwords_accepted_without_composition_rules():
    from wingalign.model.passwords import check_password, common_passwords

    for ok in ("correct horse battery staple", "alllowercaseletters", "ünïcödé-wörter", ("a long pass phrase " * 60)[:1024], "  padded but real  "):
        assert check_password(ok) == ok
    assert len(common_passwords()) > 100 and all(len(p) >= 8 for p in common_passwords())
    from wingalign.model.passwords import PasswordError

    with pytest.raises(PasswordError, match="own name"):
        check_password("operator-jane", user="Operator-Jane")


def test_station_user_of_eight_spaces_refused(tmp_path):
    r = runner.invoke(app, ["users", "add", "--db", str(tmp_path / "r.db"), "op", "--role", "operator", "--password-stdin"], input=" " * 8 + "\n")
    assert r.exit_code == 2 and "white space only" in r.stderr, r.output
    r = runner.invoke(app, ["users", "add", "--db", str(tmp_path / "r.db"), "op", "--role", "operator", "--password-stdin"], input="password1\n")
    assert r.exit_code == 2 and "most common" in r.stderr, r.output


@pytest.mark.parametrize("password, needle", [(" " * 8, "white space only"), ("password1", "most common"), ("", "needs a password")])
def test_opc_ua_user_password_refused_before_any_certificate(password, needle, tmp_path):
    d = tmp_path / "certs"
    r = invoke("controller", "--make-certificates", d, "--user", "op", env={"WINGALIGN_PASSWORD": password})
    assert r.exit_code == 2 and needle in r.stderr, r.output
    assert not d.exists() or not any(d.rglob("*")), sorted(d.rglob("*"))  # no certificate, no key, no users file


def test_forwarded_for_from_loopback_does_not_bypass_the_login_limit(tmp_path):
    """Five failed log-ins from one address, each claiming another X-Forwarded-For: the
    sixth is refused (429) by the per-address limit. With the proxy configured
    (--forwarded-allow-ips 127.0.0.1) the header is believed, as it should be then."""
    import threading
    import time

    import httpx
    import uvicorn

    from station_kit import CELLS, free_port, make_records
    from wingalign.station.app import create_app
    from wingalign.station.server import parse_forwarded_allow_ips, server_config
    from wingalign.station.settings import StationSettings

    records = make_records(tmp_path)
    try:
        for proxies, expect in ((None, 429), ("127.0.0.1", 401)):
            app_ = create_app(records, StationSettings(cells=CELLS, login_attempts=5, login_window=300.0))
            port = free_port()
            server = uvicorn.Server(server_config(app_, host="127.0.0.1", port=port, forwarded_allow_ips=parse_forwarded_allow_ips(proxies),
                                                  log_level="warning"))
            th = threading.Thread(target=server.run, daemon=True)
            th.start()
            t_end = time.monotonic() + 30
            while not server.started:
                assert time.monotonic() < t_end and th.is_alive()
                time.sleep(0.05)
            try:
                codes = []
                for i in range(6):  # a different user name each time: only the address limit can apply
                    r = httpx.post(f"http://127.0.0.1:{port}/api/login", json={"user": f"nobody{i}", "password": "wrong-password"},
                                   headers={"X-Forwarded-For": f"203.0.113.{i + 1}"})
                    codes.append(r.status_code)
                assert codes[:5] == [401] * 5 and codes[5] == expect, (proxies, codes)
            finally:
                server.should_exit = True
                th.join(10)
                app_.state.station.moves.shutdown()
    finally:
        records.close()


def test_forwarded_allow_ips_is_checked(tmp_path):
    refused("serve", "--db", tmp_path / "r.db", "--forwarded-allow-ips", "10.0.0.1, proxy.example", needles=["'proxy.example' is not an IP address"])
    assert not (tmp_path / "r.db").exists()


# ---------------------------------------------------------------------------
# from before: a huge value is not echoed, a duplicated joint column is refused by name
# ---------------------------------------------------------------------------


def test_unknown_key_error_does_not_echo_a_huge_array(tmp_path):
    cell = tmp_path / "big.toml"
    big = ", ".join(["0.123456789"] * 200_000)  # 2.6 MB
    cell.write_text(LIMITS.read_text().replace('name = "paper-2009-limits"', f'name = "paper-2009-limits"\nbogus = [{big}]', 1))
    assert cell.stat().st_size > 2_500_000
    r = refused("check", cell, needles=["cell.bogus: unknown key (value [0.123456789", "characters)"])
    assert len(r.stderr) < 1000, len(r.stderr)


def test_a_duplicated_joint_column_is_refused_by_name(tmp_path):
    from wingalign.core.kinematics import joint_positions
    from wingalign.model.cell import load_cell

    c = load_cell(PAPER)
    q = joint_positions(c, c.move.start).ravel() * 1e3
    head = [f"{n}_{a}" for n in c.names for a in "xyz"]
    f = tmp_path / "j.csv"
    f.write_text(",".join(head + ["P2_y_q"]) + "\n" + ",".join(f"{v:.6f}" for v in list(q) + [0.0]) + "\n")
    refused("fk", PAPER, f, needles=[f"{f}: line 1: the joint column P2_y appears 2 times ('P2_y', 'P2_y_q'); keep one"])
    f.write_text(",".join(head + ["P3_z"]) + "\n" + ",".join(f"{v:.6f}" for v in list(q) + [q[-1]]) + "\n")
    refused("fk", PAPER, f, needles=["the joint column P3_z appears 2 times"])


def test_calibrate_on_under_determined_data_is_bad_input(tmp_path):
    import numpy as np

    from test_calibration import ERS, SIGMA, planted
    from wingalign.model.cell import load_cell
    from wingalign.study import calfile, calplan
    from wingalign.study import calibration as cal

    paper = load_cell(PAPER)
    p = calplan.plan(paper, configs=12, wing_points=ERS, span=0.2, sigma=SIGMA)
    true = planted(paper, np.random.default_rng(1))
    m = cal.synthetic(true, p.joint[:1], sigma=SIGMA, rng=np.random.default_rng(2))  # one configuration of the balls: 9 coordinates
    meas = tmp_path / "m.csv"
    calfile.write_measurements(m, meas)
    refused("calibrate", PAPER, "-m", meas, "-o", tmp_path / "o.toml",
            needles=[f"{meas}: 3 points (9 coordinates) in 1 configuration(s) are too few for the 21 parameters", "--plan"])
    assert not (tmp_path / "o.toml").exists()


# ---------------------------------------------------------------------------
# Dask: an unreachable scheduler, a worker lost, a scheduler lost
# ---------------------------------------------------------------------------

STUDY_FAST = '[move]\nduration = "4 s"\n[start]\nabout = "start"\nhalf_range = ["2 mm", "2 mm", "1 mm", "1 mrad", "1 mrad", "1 mrad"]\n'


def test_unreachable_scheduler_exit_2_naming_it_within_the_connect_timeout(tmp_path):
    import socket
    import time

    with socket.socket() as s:  # a port nothing listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    t0 = time.monotonic()
    refused("study", PAPER, "--scheduler", f"tcp://127.0.0.1:{port}", "--connect-timeout", "2", "--runs", "2", "--out", tmp_path / "o",
            needles=[f"--scheduler tcp://127.0.0.1:{port}: no Dask scheduler answered within 2 s"])
    assert time.monotonic() - t0 < 20 and not (tmp_path / "o").exists()


class _Cluster:
    """`dask scheduler` and `dask worker` processes of their own on loopback (as test_study)."""

    def __init__(self, tmp_path, workers=2):
        from test_study import _scheduler_address, _start

        self.logs = [open(tmp_path / f"dask-{i}.log", "w") for i in range(workers + 1)]
        self.sched = _start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file",
                             str(tmp_path / "s.json"), "--idle-timeout", "600"], self.logs[0])
        self.workers = []
        self.address = _scheduler_address(tmp_path / "s.json", self.sched, tmp_path / "dask-0.log")
        for i in range(workers):
            self.workers.append(_start(["worker", self.address, "--nthreads", "1", "--nworkers", "1", "--host", "127.0.0.1",
                                        "--no-dashboard", "--death-timeout", "60"], self.logs[i + 1]))
        from distributed import Client

        with Client(self.address, timeout=60) as c:
            c.wait_for_workers(workers, timeout=240)

    def kill(self, proc):
        import os
        import signal

        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)

    def close(self):
        from test_study import _stop

        for p in self.workers + [self.sched]:
            _stop(p)
        for f in self.logs:
            f.close()


def test_a_lost_workers_tasks_rerun_on_the_other(tmp_path):
    """A worker killed (SIGKILL, its nanny too) after the first runs finished: the scheduler
    re-runs its tasks on the other worker, and the study equals the serial one row for row."""
    from test_study import FAST, _same

    from wingalign.model.cell import load_cell
    from wingalign.study import runner
    from wingalign.study.spec import StudySpec

    paper, spec = load_cell(PAPER), StudySpec(**FAST)
    serial = runner.run_study(paper, spec, 3, range(6), scheduler="serial")
    cl = _Cluster(tmp_path)
    killed = []
    try:
        def progress(done, total):
            if done >= 1 and not killed:
                cl.kill(cl.workers[0])
                killed.append(done)

        remote = runner.run_study(paper, spec, 3, range(6), scheduler=cl.address, batch=1, progress=progress)
    finally:
        cl.close()
    assert killed and killed[0] < 6  # killed while runs were left
    _same(serial, remote)


def test_a_study_whose_scheduler_dies_writes_the_runs_done_marked_partial(tmp_path):
    """The scheduler killed mid-study: exit 1, the runs done written (study.parquet,
    study.json with partial = true), a message saying how many."""
    import subprocess
    import sys
    import threading
    import time

    import pyarrow.parquet as pq
    from controller_proc import env

    study = tmp_path / "fast.toml"
    study.write_text(STUDY_FAST)
    cl = _Cluster(tmp_path, workers=1)
    out = tmp_path / "o"
    try:
        proc = subprocess.Popen([sys.executable, "-m", "wingalign", "study", str(PAPER), "--study", str(study), "--runs", "40", "--batch", "1",
                                 "--scheduler", cl.address, "--out", str(out), "--no-figures"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, env=env())

        def done_tasks():
            from distributed import Client

            with Client(cl.address, timeout=30) as c:
                return c.run_on_scheduler(lambda dask_scheduler: sum(ts.state == "memory" and ts.key[0].startswith("run_batch")
                                                                     if isinstance(ts.key, tuple) else str(ts.key).startswith("run_batch")
                                                                     and ts.state == "memory" for ts in dask_scheduler.tasks.values()))

        t_end = time.monotonic() + 300
        while done_tasks() < 3:
            assert time.monotonic() < t_end and proc.poll() is None, proc.stderr.read() if proc.poll() is not None else "slow"
            time.sleep(0.3)
        cl.kill(cl.sched)
        stdout, stderr = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
        cl.close()
    assert proc.returncode == 1, stderr
    assert "Traceback" not in stderr and "partial:" in stderr and "of 40 runs done" in stderr, stderr
    d = json.loads((out / "study.json").read_text())
    rows = pq.read_table(out / "study.parquet").num_rows
    # the scheduler held 3 finished batches when it was killed; how many reached the client
    # before the kill is a race (seen: 2): what counts is that those are written, marked partial
    assert d["partial"] is True and d["runs_done"] == rows and 1 <= rows < 40 and d["runs_asked"] == 40
    assert json.loads((out / "manifest.json").read_text())["files"]


# ---------------------------------------------------------------------------
# exit 3 only for a lost controller link
# ---------------------------------------------------------------------------


@pytest.fixture
def taken_port():
    import socket

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen()
    yield s.getsockname()[1]
    s.close()


def test_controller_on_a_port_in_use_is_bad_input(taken_port):
    refused("controller", LIMITS, "--endpoint", f"opc.tcp://127.0.0.1:{taken_port}",
            needles=[f"--endpoint opc.tcp://127.0.0.1:{taken_port}: cannot listen there", "choose another port"])


def test_station_on_a_port_in_use_is_bad_input_and_opens_no_records(taken_port, tmp_path):
    refused("serve", "--db", tmp_path / "r.db", "--port", taken_port, needles=[f"--port {taken_port}: cannot listen there"])
    refused("serve", "--db", tmp_path / "r.db", "--controller", "opc.tcp://127.0.0.1:", needles=["the port is empty"])
    assert not (tmp_path / "r.db").exists()


# ---------------------------------------------------------------------------
# fuzzing: the bounds never let a value through outside its range, never raise otherwise
# ---------------------------------------------------------------------------

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

ANY = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**400, 10**400), st.text(max_size=30), st.none(),
                st.booleans(), st.sampled_from(["inf", "-inf", "nan", "1e308", "1e-320", " 5 ", "0x10", "1_000"]))


@settings(max_examples=300, deadline=None)
@given(rule=st.sampled_from(sorted(__import__("wingalign.model.bounds", fromlist=["RULES"]).RULES)), value=ANY)
def test_bounds_property(rule, value):
    from wingalign.model.bounds import RULES, BoundError, bounded

    r = RULES[rule]
    try:
        v = bounded(rule, value, "--x")
    except BoundError as exc:
        assert str(exc).startswith("--x = ") and len(str(exc)) < 300
        return
    assert math.isfinite(v) and r.lo <= v <= r.hi and not (r.lo_open and v == r.lo) and not (r.hi_open and v == r.hi)
    assert not r.integer or isinstance(v, int)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(period=st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.sampled_from(["0.001", "0.01", "0.0015", "abc", "1e400"])),
       fmt=st.sampled_from(["csv", "gcode"]))
def test_export_period_gets_a_verdict_or_a_refusal(period, fmt):
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "o"
        r = runner.invoke(app, ["export", str(LIMITS), "--duration", "12", "--out", str(out), "--format", fmt, "--period", period, "--json"])
        text = (r.stdout or "") + (r.stderr or "")
        assert r.exit_code in (0, 1, 2) and "Traceback" not in text and "internal error" not in text, (period, text[-1500:])
        if r.exit_code == 2:
            assert r.stdout == "" and not out.exists(), (period, text[-500:])
        else:
            assert json.loads(r.stdout)["verdict"]["exit_code"] == r.exit_code


def test_station_never_sends_an_unchecked_move(station):
    """The paper case without limits through the API: its plan is NO-GO (nothing checked of
    the move's limits), the session ends without waiting for approval, and neither approve
    nor execute can send it (409)."""
    from station_kit import client, example_files, log_in

    c = client(station)
    csrf = log_in(c, "engineer")
    r = c.post("/api/sessions", headers={"X-CSRF-Token": csrf}, data={**FORM, "cell": "paper-2009"}, files=example_files())
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert r.json()["state"] != "awaiting_approval", r.json()
    d = c.get(f"/api/sessions/{sid}").json()
    assert "nothing was checked" in json.dumps(d), d.get("stop_reason")
    assert c.post(f"/api/sessions/{sid}/approve", headers={"X-CSRF-Token": csrf}).status_code == 409
    op = client(station)
    assert op.post(f"/api/sessions/{sid}/execute", headers={"X-CSRF-Token": log_in(op, "operator")}).status_code == 409
    assert station.state.station.moves.running() is None
