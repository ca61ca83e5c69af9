"""``wingalign check``: exit codes, the JSON contract, --distribution optimal, --fastest
(against hand-solved durations), and ``simulate --distribution optimal``."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from cells import cell_dict, positioner, write_cell
from paths import REPO
from typer.testing import CliRunner

from wingalign.model.cell import load_cell
from wingalign.check.limits import check_cell
from wingalign.cli import app

runner = CliRunner()
LIMITS = str(REPO / "cells" / "paper-2009-limits.toml")
TIGHT = str(REPO / "cells" / "paper-2009-tight.toml")
VIOLATION_KEYS = {"positioner", "axis", "quantity", "limit", "worst", "time"}


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_shipped_examples_load_and_exit_codes():
    for p in (LIMITS, TIGHT):
        c = load_cell(p)
        assert np.isfinite(c.limits.max_speed).all() and c.contact.present.all()
    r = invoke("check", LIMITS)
    assert r.exit_code == 0, r.output
    assert "FEASIBLE" in r.output and "margin %" in r.output
    r = invoke("check", TIGHT)
    assert r.exit_code == 1 and "LIMITS BROKEN" in r.output
    r = invoke("check", "does-not-exist.toml")
    assert r.exit_code == 2 and "does-not-exist.toml" in r.output
    r = invoke("check", LIMITS, "--distribution", "best")
    assert r.exit_code == 2 and "--distribution" in r.output


def test_bad_limit_names_key_and_value(tmp_path):
    P = [positioner(f"P{i + 1}", r, max_speed=["10 mm/s", "-1 mm/s", "10 mm/s"]) for i, r in enumerate(((500, 1100, 1200), (-450, 1320, 1250), (250, -1500, 1100)))]
    path = write_cell(tmp_path, cell_dict(P))
    r = invoke("check", path)
    assert r.exit_code == 2
    assert "positioner[0] (P1).max_speed[1]" in r.output and "-1 mm/s" in r.output


def test_json_of_the_tight_cell():
    r = invoke("check", TIGHT, "--json")
    assert r.exit_code == 1
    d = json.loads(r.output)
    assert d["feasible"] is False
    got = {(v["positioner"], v["axis"], v["quantity"]) for v in d["violations"]}
    assert got == {("P1", "y", "accel"), ("P1", "z", "motor_speed"), ("P2", "z", "motor_speed"), ("P3", "contact", "no_slip")}
    for v in d["violations"]:
        assert VIOLATION_KEYS <= set(v) and v["margin_pct"] < 0
    # the z motor of P2: 3605 rpm at about mid-move, against 3000 rpm
    v = next(v for v in d["violations"] if v["quantity"] == "motor_speed" and v["positioner"] == "P2")
    assert v["limit"] == pytest.approx(3000 * 2 * math.pi / 60) and 3600 < v["worst"] * 60 / (2 * math.pi) < 3610 and 9 < v["time"] < 11
    m = d["margins"]["P2"]["z"]["motor_speed"]
    assert m["margin_pct"] == pytest.approx(100 * (1 - v["worst"] / v["limit"]))
    assert d["unchecked"] == []
    # one display unit per quantity: the verdict says rpm, as the table does (not rad/s)
    reasons = " ".join(d["verdict"]["reasons"])
    assert "P2.z motor_speed: 360" in reasons and "rpm against a limit of 3000 rpm" in reasons and "rad/s" not in reasons
    table = invoke("check", TIGHT).output
    assert "rpm" in table and "rad/s" not in table


def test_optimal_saves_the_pad():
    r = invoke("check", TIGHT, "--distribution", "optimal", "--json")
    assert r.exit_code == 1  # the kinematic limits remain
    d = json.loads(r.output)
    assert {v["quantity"] for v in d["violations"]} == {"accel", "motor_speed"}
    assert [(s["positioner"], s["quantity"]) for s in d["redundancy_saved"]] == [("P3", "no_slip")]
    assert any("redundancy saved" in n for n in d["notes"])
    r = invoke("check", TIGHT, "--distribution", "optimal")
    assert "redundancy saved" in r.output


def hand_cell(tmp_path, **limits):
    """Pure translation of 100 mm along x in 2 s; attachments centred on the centre of mass."""
    attach = ((1000.0, 0.0, 0.0), (-500.0, 866.0254, 0.0), (-500.0, -866.0254, 0.0))
    P = [positioner(f"P{i + 1}", r, **limits) for i, r in enumerate(attach)]
    return write_cell(tmp_path, cell_dict(P, start=(0, 0, 0, 0, 0, 0), target=(100, 0, 0, 0, 0, 0), duration=2.0, rate=20.0))


def fastest(path, *extra):
    r = invoke("check", path, "--fastest", "--json", *extra)
    return r, json.loads(r.output)


def test_fastest_speed_limit_is_15_8_d_over_v(tmp_path):
    path = hand_cell(tmp_path, max_speed=["20 mm/s", "1 m/s", "1 m/s"])
    r, d = fastest(path)
    assert r.exit_code == 0
    T = 15 / 8 * 0.1 / 0.02  # 9.375 s
    f = d["fastest"]
    assert f["status"] == "FOUND" and f["exact"] == pytest.approx(T, rel=1e-9)
    assert T <= f["duration"] < T + 2e-6  # rounded up to the microsecond
    assert d["duration_s"] == pytest.approx(f["duration"]) and d["feasible"]
    assert f"--duration {f['duration']:.6f}" in f["command"]


def test_fastest_force_limit_static_plus_dynamic(tmp_path):
    # F_x = m (a + mu g0) with m = m123 + m_B/N, peak a = 10/sqrt(3) d/T^2: T = sqrt(m 10/sqrt(3) d / (L - m mu g0))
    L = 1200.0
    path = hand_cell(tmp_path, max_force=[f"{L} N", "1e5 N", "1e5 N"])
    r, d = fastest(path)
    m = 110 + 250 + 35 + 500 / 3
    T = math.sqrt(m * 10 / math.sqrt(3) * 0.1 / (L - m * 0.02 * 9.81))
    assert r.exit_code == 0 and d["fastest"]["exact"] == pytest.approx(T, rel=1e-8)
    # at the returned duration the tightest margin is 0; 5 % faster breaks the force limit
    c = load_cell(path)
    root = check_cell(c.with_move(duration=d["fastest"]["exact"]))[0]
    assert abs(root.tightest["margin_pct"]) < 1e-6 and root.tightest["quantity"] == "force"
    at = check_cell(c.with_move(duration=d["fastest"]["duration"]))[0]  # rounded up to 1 us: 2.5e-6 of 0.8 s
    assert at.feasible and 0 <= at.tightest["margin_pct"] < 1e-3
    faster = check_cell(c.with_move(duration=d["fastest"]["duration"] / 1.05))[0]
    assert not faster.feasible and {v["quantity"] for v in faster.violations} == {"force"}


def test_fastest_of_the_limits_cell_and_out(tmp_path):
    out = tmp_path / "fast"
    r = invoke("check", LIMITS, "--fastest", "--out", out, "--rate", "20")
    assert r.exit_code == 0, r.output
    assert "fastest duration:" in r.output and "wingalign simulate" in r.output
    doc = json.loads((out / "check.json").read_text())
    T = doc["fastest"]["duration"]
    assert doc["fastest"]["tightest"]["quantity"] == "motor_speed"  # the z motors bind, at 6000 rpm
    t = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1, usecols=0)
    assert t[-1] == pytest.approx(T)
    r = invoke("check", LIMITS, "--duration", T, "--json")
    d = json.loads(r.output)
    assert r.exit_code == 0 and abs(d["tightest"]["margin_pct"]) < 1e-4
    r = invoke("check", LIMITS, "--duration", T / 1.05, "--json")
    assert r.exit_code == 1 and json.loads(r.output)["violations"][0]["quantity"] == "motor_speed"


def test_fastest_when_no_duration_helps():
    r = invoke("check", TIGHT, "--fastest")
    assert r.exit_code == 1
    assert "no duration meets the limits" in r.output and "P3 contact no_slip" in r.output and "--distribution optimal" in r.output
    r = invoke("check", TIGHT, "--fastest", "--distribution", "optimal", "--rate", "5", "--json")
    d = json.loads(r.output)
    assert r.exit_code == 0 and d["feasible"] and d["fastest"]["status"] == "FOUND"
    # the P2 z motor: 3605 rpm at 20 s -> 3000 rpm at 20 x 3605/3000 s
    assert d["fastest"]["duration"] == pytest.approx(20 * 3604.9 / 3000, rel=1e-4)


def test_simulate_optimal_writes_the_qp_forces(tmp_path):
    out = tmp_path / "opt"
    r = invoke("simulate", TIGHT, "--distribution", "optimal", "--out", out, "--rate", "10", "--no-figures")
    # simulate checks too (one verdict): this move breaks the accel and motor-speed limits, whatever the forces
    assert r.exit_code == 1, r.output
    v = json.loads((out / "summary.json").read_text())["verdict"]
    assert v["label"] == "NO-GO" and {f["data"]["quantity"] for f in v["findings"] if not f["ok"]} == {"accel", "motor_speed"}
    header = (out / "trajectory.csv").read_text().splitlines()[0].split(",")
    data = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)
    internal = data[:, header.index("internal")]
    assert internal.min() > 1.0  # the QP squeezes the wing: internal forces of its own
    s = json.loads((out / "summary.json").read_text())
    assert s["distribution"] == "optimal" and s["optimal"]["status"] == {"SOLVED": 201}
    mn = tmp_path / "mn"
    invoke("simulate", TIGHT, "--out", mn, "--rate", "10", "--no-figures")
    d2 = np.loadtxt(mn / "trajectory.csv", delimiter=",", skiprows=1)
    assert d2[:, header.index("internal")].max() < 1e-6
    # an impossible move: exit 2 naming the time and the limits, nothing written
    bad = tmp_path / "bad"
    d = cell_dict()
    for p in d["positioner"]:
        p["contact"] = {"normal": [0, 0, 1], "static_friction": 0.02}
    r = invoke("simulate", write_cell(tmp_path, d), "--distribution", "optimal", "--out", bad)
    assert r.exit_code == 2 and "no_slip" in r.output and "t = 0 s" in r.output and not bad.exists()
