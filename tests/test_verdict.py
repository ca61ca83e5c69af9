"""One verdict for every command (wingalign.check.verdict): limits, measurement, servo,
"nothing was checked", the margin, the refusals (too few samples, non-finite results), and
how each command prints it, writes it into its JSON and maps it to its exit code."""
from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from cells import cell_dict, write_cell
from typer.testing import CliRunner

from wingalign.check.verdict import Exit, Finding, MIN_SAMPLES, combine, from_servo, parse_margin
from wingalign.cli import app
from wingalign.model.errors import InputError

runner = CliRunner()
REPO = Path(__file__).resolve().parents[1]
EX = REPO / "examples"
LIMITS = REPO / "cells" / "paper-2009-limits.toml"


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


# ---------------------------------------------------------------------------
# The combination rules
# ---------------------------------------------------------------------------


def test_combine_go_nogo_unchecked_and_link():
    ok = [Finding("limits", True, "27 limits hold")]
    bad = [Finding("measurement", False, "point 'A' is a 14.8-sigma outlier")]
    assert combine(ok).exit_code == Exit.GO and combine(ok).headline().startswith("GO: limits checked")
    v = combine(ok, bad)
    assert v.exit_code == Exit.NO_GO and v.reasons == ["point 'A' is a 14.8-sigma outlier"] and v.checked == ("limits", "measurement")
    # nothing checked: a no-go unless allowed
    v = combine([])
    assert v.exit_code == Exit.NO_GO and "nothing was checked" in v.headline() and "--allow-unchecked" in v.headline()
    v = combine([], allow_unchecked=True)
    assert v.exit_code == Exit.GO and "allowed by --allow-unchecked" in v.headline()
    # a lost link outranks everything
    v = combine(ok, [Finding("link", False, "controller link lost at 3.2 s; axes told to stop")])
    assert v.exit_code == Exit.LINK_LOST == 3 and v.to_dict()["exit_code"] == 3
    assert json.loads(json.dumps(v.to_dict()))["label"] == "LINK LOST"


@pytest.mark.parametrize("text, value", [("10%", 0.10), (" 2.5 % ", 0.025), ("0%", 0.0), (None, 0.0), ("", 0.0)])
def test_parse_margin(text, value):
    assert parse_margin(text) == pytest.approx(value)


@pytest.mark.parametrize("text", ["0.1", "10", "-5%", "100%", "1e1%", "ten%", "10%%", "٣%"])
def test_parse_margin_refuses(text):
    with pytest.raises(InputError, match="--margin"):
        parse_margin(text)


def test_servo_findings_from_a_summary():
    base = {"limits": {"max_following_error_m": 1e-3, "max_internal_force_N": 5000.0}, "max_following_error": 1e-5,
            "max_internal_force": 10.0, "detected_at": None, "cup_check": {"checked": True, "broken": False}, "saturated_samples": 0}
    assert [f.ok for f in from_servo(base)] == [True]
    # each outcome alone is a no-go: a supervisor stop, a broken cup, a peak over its limit, saturation, Monte Carlo runs
    cases = [{"detected_at": 2.0, "detection_reason": "following_error", "detection_target": "P2.z"},
             {"cup_check": {"checked": True, "broken": True, "first_break": {"positioner": "P1", "condition": "hold", "time_s": 1.0}}},
             {"max_internal_force": 6000.0}, {"max_following_error": 2e-3}, {"saturated_samples": 4}]
    for change in cases:
        fs = from_servo({**base, **change})
        assert not all(f.ok for f in fs), change
    fs = from_servo(base, {"runs": 10, "runs_stopped_by_supervisor": 1, "runs_with_cup_limit_broken": 0})
    assert not fs[0].ok and "1 of 10 runs" in fs[0].message
    # a NaN peak never passes
    assert not all(f.ok for f in from_servo({**base, "max_internal_force": math.nan}))


# ---------------------------------------------------------------------------
# Through the commands: printed, in the JSON, as the exit code
# ---------------------------------------------------------------------------


def test_check_of_a_cell_without_limits_is_no_go_unless_allowed():
    r = invoke("check", "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 1 and d["verdict"]["label"] == "NO-GO" and d["verdict"]["checked"] == []
    r = invoke("check", "--allow-unchecked")
    assert r.exit_code == 0 and "GO: nothing was checked (allowed by --allow-unchecked)" in r.stdout


def test_check_margin_turns_a_thin_pass_into_a_no_go():
    r = invoke("check", LIMITS, "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 0 and d["verdict"]["go"]
    tight = d["tightest"]["margin_pct"]
    assert 0 < tight < 100
    above, below = math.floor(tight) + 1, max(math.floor(tight) - 1, 0)
    r = invoke("check", LIMITS, "--margin", f"{above}%", "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 1 and d["required_margin_pct"] == pytest.approx(above)
    assert d["violations"] and all(v["margin_pct"] < above for v in d["violations"]) and all(v["margin_pct"] >= 0 for v in d["violations"])
    assert f"{above} % required" in d["verdict"]["reasons"][0]
    assert invoke("check", LIMITS, "--margin", f"{below}%").exit_code == 0


def test_fastest_with_a_margin_keeps_it(tmp_path):
    r = invoke("check", LIMITS, "--fastest", "--margin", "10%", "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 0 and d["fastest"]["status"] == "FOUND"
    # at the proposed duration the tightest limit keeps 10 % (to the microsecond's rounding), not 2e-7 %
    assert 10.0 <= d["tightest"]["margin_pct"] < 10.01
    assert "--margin 10%" in d["fastest"]["command"]
    plain = json.loads(invoke("check", LIMITS, "--fastest", "--json").stdout)
    assert plain["fastest"]["duration"] < d["fastest"]["duration"]


@pytest.mark.parametrize("opts", [["--duration", "1e-3"], ["--duration", "5", "--rate", "0.1"], ["--rate", "0.45"]])
def test_too_few_samples_to_check_is_a_refusal(opts, tmp_path):
    out = tmp_path / "o"
    for cmd in (["check", LIMITS], ["simulate", LIMITS, "--out", out]):
        r = invoke(*cmd, *opts)
        assert r.exit_code == 2 and "too few to check" in r.stderr and f"at least {MIN_SAMPLES}" in r.stderr, (cmd, opts, r.output)
        assert not out.exists()


def test_a_non_finite_result_is_a_refusal_never_a_pass():
    import dataclasses

    import numpy as np

    from wingalign.check.limits import check_run
    from wingalign.check.verdict import NonFiniteResult
    from wingalign.core.simulate import simulate_numpy
    from wingalign.model.cell import load_cell

    run = simulate_numpy(load_cell(LIMITS))
    assert check_run(run, refine=False).feasible
    for name in ("force", "torque", "velocity", "contact_force_wing"):
        a = getattr(run, name).copy()
        a[7, 1, 2] = np.nan  # one NaN sample used to drop out of the margins silently
        with pytest.raises(NonFiniteResult, match="not finite at 1 sample"):
            check_run(dataclasses.replace(run, **{name: a}), refine=False)


def test_plan_runs_the_check_and_the_measurement_counts(tmp_path):
    out = tmp_path / "plan"
    base = ["plan", LIMITS, "--measured", EX / "wing-nominal.csv"]
    r = invoke(*base, EX / "wing-measured.csv", "--target", EX / "wing-target.csv", "--out", out, "--json")
    d = json.loads(r.stdout)
    assert d["verdict"]["checked"] == ["measurement", "limits"]
    assert r.exit_code == d["verdict"]["exit_code"]
    s = json.loads((out / "summary.json").read_text())
    assert s["verdict"] == d["verdict"] and "check" in s
    # an outlier that is not rejected makes the plan a no-go, whatever the limits say
    r = invoke(*base, EX / "wing-measured-outlier.csv", "--target", EX / "wing-target.csv", "--out", tmp_path / "p2", "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 1 and any("'ERS5' is a" in x for x in d["verdict"]["reasons"])
    # --max-rms gates the fit
    r = invoke(*base, EX / "wing-measured.csv", "--out", tmp_path / "p3", "--max-rms", "0.001 mm", "--json")
    d = json.loads(r.stdout)
    assert r.exit_code == 1 and any("above --max-rms" in x for x in d["verdict"]["reasons"])


def test_report_top_verdict_is_the_commands(tmp_path):
    out = tmp_path / "rep"
    r = invoke("report", LIMITS, "--out", out, "--frames", "2", "--no-figures", "--margin", "99%")
    assert r.exit_code == 1
    html = (out / "report.html").read_text()
    assert 'id="verdict" class="verdict broken" data-state="broken" data-exit="1">NO-GO' in html
    assert "99 % required" in html


def test_servo_exit_code_is_the_verdict(tmp_path):
    d = cell_dict(duration=1.0)
    path = write_cell(tmp_path, d)
    r = invoke("servo", path, "--out", tmp_path / "s", "--fault", "P1:release@0.2s", "--no-figures", "--json")
    doc = json.loads(r.stdout)
    assert r.exit_code == 1 and doc["verdict"]["label"] == "NO-GO"
    r = invoke("servo", path, "--out", tmp_path / "s2", "--no-figures", "--json")
    doc = json.loads(r.stdout)
    assert r.exit_code == doc["verdict"]["exit_code"] == 0, doc["verdict"]


def test_python_m_wingalign_and_help():
    import subprocess
    import sys

    p = subprocess.run([sys.executable, "-m", "wingalign", "check", "-h"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and "--margin" in p.stdout and "--allow-unchecked" in p.stdout
    assert "min-norm" in p.stdout and "optimal" in p.stdout  # the choices are shown
