"""``wingalign servo``: the output contract (servo.csv columns and rows, servo.json keys,
figures), bad input (exit 2, nothing written), and the Monte Carlo batch."""
from __future__ import annotations

import json

import numpy as np
import pytest
from cells import cell_dict, make_cell, square_cell_dict, write_cell
from typer.testing import CliRunner

from wingalign.servo import kernel as K
from wingalign.cli import app
from wingalign.servo.api import build_inputs, monte_carlo, run_inputs, simulate_servo, write_servo

runner = CliRunner()
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def expected_columns(names):
    """servo.csv's order as the issue spells it."""
    cols = ["t"]
    for p in names:
        for a in "xyz":
            cols += [f"{p}_{a}_q", f"{p}_{a}_err", f"{p}_{a}_torque"]
    for p in names:
        cols += [f"{p}_fx", f"{p}_fy", f"{p}_fz"]
    return cols + ["internal", "pose_err", "state"]


def read_servo_csv(path):
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    rows = [ln.split(",") for ln in lines[1:]]
    num = np.array([[float(x) for x in r[:-1]] for r in rows])
    return header, num, [r[-1] for r in rows]


def test_cli_writes_the_contract(tmp_path):
    d = cell_dict(duration=2.0)
    d["servo"] = {"max_internal_force": "1000 N", "max_following_error": "0.5 mm"}
    cell_file = write_cell(tmp_path, d)
    out = tmp_path / "res"
    res = runner.invoke(app, ["servo", str(cell_file), "--out", str(out), "--fault", "P2.z:stall@0.5s", "--tail", "0.5"])
    assert res.exit_code == 1, res.output  # the supervisor stopped the move: NO-GO
    assert "NO-GO: the supervisor stopped the move" in res.output
    assert json.loads((out / "servo.json").read_text())["verdict"]["label"] == "NO-GO"
    header, num, state = read_servo_csv(out / "servo.csv")
    assert header == expected_columns(["P1", "P2", "P3"])
    assert num.shape == (2501, len(header) - 1)  # 2.5 s at 1 ms, both ends
    np.testing.assert_allclose(num[:, 0], np.arange(2501) * 1e-3, atol=1e-12)
    assert set(state) == {"run", "stopping", "stopped"} and state[0] == "run" and state[-1] == "stopped"
    s = json.loads((out / "servo.json").read_text())
    for key in ("max_following_error", "max_internal_force", "fault_at", "detected_at", "stopped_at", "cup_limit_broken"):
        assert key in s
    assert s["fault_at"] == 0.5 and s["detected_at"] > 0.5 and s["stopped_at"] > s["detected_at"]
    assert s["detection_reason"] == "following_error" and s["cup_limit_broken"] is False
    # the json's peaks are those of the csv
    iint = header.index("internal")
    assert s["max_internal_force"] == pytest.approx(num[:, iint].max(), rel=1e-9)
    errs = num[:, [header.index(c) for c in header if c.endswith("_err") and c != "pose_err"]]
    assert s["max_following_error"] == pytest.approx(np.abs(errs).max(), rel=1e-9)
    # the csv agrees with the API
    r = simulate_servo(make_cell(d), ["P2.z:stall@0.5s"], tail=0.5)
    np.testing.assert_allclose(num[:, header.index("P2_fz")], r.contact_force[:, 1, 2], rtol=1e-10, atol=1e-8)
    for png in ("servo.png", "servo_errors.png", "servo_torque.png"):
        assert (out / png).read_bytes()[:8] == PNG_MAGIC
    assert "following_error" in res.output and "detected" in res.output


@pytest.mark.parametrize(
    "args, words",
    [
        (["--fault", "P9.z:stall@1s"], "no positioner named 'P9'"),
        (["--fault", "P1.x:lag=5kg"], "is not a length or time"),
        (["--fault", "estop@50s"], "after the end of the simulation"),
        (["--monte-carlo", "-3"], "--monte-carlo = -3"),
        (["--substeps", "0"], "--substeps = 0"),
        (["--duration", "-1"], "--duration"),
        (["--monte-carlo", "2", "--gain-spread", "1.5"], "--gain-spread = 1.5: must be in [0, 1)"),
    ],
)
def test_cli_bad_input_exits_2_and_writes_nothing(tmp_path, args, words):
    out = tmp_path / "res"
    res = runner.invoke(app, ["servo", "--out", str(out), "--duration", "1", *args])
    assert res.exit_code == 2, res.output
    assert words in res.output
    assert not out.exists()


def test_cli_bad_cell_servo_table_exits_2(tmp_path):
    d = cell_dict(duration=1.0)
    d["servo"] = {"bandwidth": "60 Hz"}
    res = runner.invoke(app, ["servo", str(write_cell(tmp_path, d)), "--out", str(tmp_path / "r")])
    assert res.exit_code == 2 and "servo.bandwidth = 60 Hz is too high" in res.output
    d["servo"] = {"period": "0.7 ms"}
    res = runner.invoke(app, ["servo", str(write_cell(tmp_path, d)), "--out", str(tmp_path / "r")])
    assert res.exit_code == 2 and "does not divide move.duration" in res.output
    assert not (tmp_path / "r").exists()


def test_four_yawed_positioners(tmp_path):
    """N = 4 with turned and offset bases: the same machinery, nominal and faulted. The move
    is 10x faster than the paper's (2 s), so the forces follow the plan within 2 N of
    ~1250 N (measured 1.3 N; 0.11 N for the 20 s move)."""
    cell = make_cell(square_cell_dict(duration=2.0))
    r = simulate_servo(cell)
    assert np.abs(r.following_error).max() < 5e-6 and r.internal_force.max() < 2.5
    assert np.abs(r.contact_force - r.inputs.plan_run.contact_force).max() < 2.0
    f = simulate_servo(cell, ["Q3.y:stall@0.5s"], supervisor=False)
    assert f.internal_force.max() > 100 * r.internal_force.max()
    write_servo(r, tmp_path / "sq", figures=False)
    header = (tmp_path / "sq" / "servo.csv").read_text().splitlines()[0].split(",")
    assert header == expected_columns(["Q1", "Q2", "Q3", "Q4"])


def test_monte_carlo_batch_equals_single_runs_and_is_reproducible(tmp_path):
    """The threaded batch gives, for each run, what a single run gives with that run's
    gains, friction and offsets; the same seed gives the same draws, on 1 or 2 threads."""
    cell = make_cell(duration=1.0)
    calls = []
    mc = monte_carlo(cell, 5, seed=7, progress=lambda d, t: calls.append((d, t)), workers=2)
    assert calls == [(k, 5) for k in range(6)]
    base = build_inputs(cell)
    for m in (0, 3):
        inp = build_inputs(cell)
        inp.axis_params[..., K.AXIS_KP] *= mc.factors["kp"][m]
        inp.axis_params[..., K.AXIS_KV] *= mc.factors["kv"][m]
        inp.axis_params[..., K.AXIS_KI] *= mc.factors["ki"][m]
        inp.axis_params[..., K.AXIS_FRICTION] *= mc.factors["friction"][m]
        inp.axis_faults[..., K.FAULT_OFFSET_AT] = 0.0
        inp.axis_faults[..., K.FAULT_OFFSET] = mc.offset[m]
        r = run_inputs(inp)
        np.testing.assert_allclose(mc.max_following_error[m], np.abs(r.following_error).max(0), rtol=1e-12)
        assert mc.max_internal_force[m] == pytest.approx(r.internal_force.max(), rel=1e-12)
    again = monte_carlo(cell, 5, seed=7, workers=1)
    np.testing.assert_array_equal(again.max_internal_force, mc.max_internal_force)
    # offsets of a few um make the drives fight: internal forces far above the nominal run's
    assert mc.max_internal_force.min() > 10 * run_inputs(base).internal_force.max()
    s = mc.summary()
    assert s["runs"] == 5 and s["max_internal_force_N"]["max"] == pytest.approx(mc.max_internal_force.max())


def test_cli_monte_carlo(tmp_path):
    out = tmp_path / "mc"
    res = runner.invoke(app, ["servo", "--out", str(out), "--duration", "1", "--monte-carlo", "3", "--no-figures"])
    assert res.exit_code == 0, res.output
    s = json.loads((out / "monte_carlo.json").read_text())
    assert s["runs"] == 3
    lines = (out / "monte_carlo.csv").read_text().splitlines()
    assert len(lines) == 4 and lines[0].startswith("run,P1_x_kp_factor")
    assert (out / "servo.json").exists() and not (out / "servo.png").exists()
    assert "Monte Carlo" in res.output
