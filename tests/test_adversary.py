"""The issue-14 re-audit, as an adversary: the cases the issue names that tests/test_refusals.py,
test_fuzz_cli.py and test_escaping.py did not yet cover, each through the real command line.

Every refusal: exit 2, a message naming the file, key or option and the value, no traceback,
nothing on stdout, no results folder. Every verdict: the exit code the verdict says."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from cells import cell_dict, write_cell
from typer.testing import CliRunner

from wingalign.cli import app

runner = CliRunner()
REPO = Path(__file__).resolve().parents[1]
LIMITS = REPO / "cells" / "paper-2009-limits.toml"
PAPER = REPO / "src" / "wingalign" / "data" / "paper-2009.toml"
EX = REPO / "examples"


def invoke(*args):
    r = runner.invoke(app, [str(a) for a in args])
    assert "Traceback" not in r.output and "internal error" not in r.output, r.output
    return r


def refused(*args, needles=()):
    r = invoke(*args)
    assert r.exit_code == 2, (args, r.exit_code, r.output)
    assert r.stdout == "" and r.stderr.startswith("error:"), r.output
    for n in needles:
        assert n in r.stderr, (n, r.stderr)
    return r


# ---------------------------------------------------------------------------
# options
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("args, needles", [
    (["check", LIMITS, "--duration", "1e-3"], ["1 sample(s): too few to check", "raise --rate or --duration"]),  # sampled once
    (["check", LIMITS, "--duration", "5", "--rate", "0.1"], ["1 sample(s): too few to check"]),
    (["check", LIMITS, "--rate", "1" + "0" * 400], ["--rate = inf"]),  # a 401-digit number on the command line
    (["check", LIMITS, "--duration", "1" + "0" * 400], ["--duration", "must be a positive number of seconds"]),
    (["check", LIMITS, "--duration", "2 kg"], ["--duration = '2 kg'"]),
    (["simulate", LIMITS, "--duration", "1e300 s"], ["--duration"]),
    (["export", LIMITS, "--duration", "-1 min"], ["--duration = '-1 min'"]),  # units on every --duration, checked alike
    (["check", LIMITS, "--fastest", "--margin", "100%"], ["--margin"]),
])
def test_option_values_refused_with_their_name(args, needles, tmp_path):
    out = tmp_path / "o"
    refused(*args, *(["--out", out] if args[0] in ("simulate", "export") else []), needles=needles)
    assert not out.exists()


def test_out_empty_is_named_as_given(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for cmd in (["simulate", LIMITS], ["servo", PAPER], ["report", LIMITS], ["check", LIMITS]):
        refused(*cmd, "--out", "", needles=["--out = '': give a folder"])
    assert os.listdir(tmp_path) == []


def test_durations_take_units_on_export_align_and_execute(tmp_path):
    out = tmp_path / "e"
    r = invoke("export", LIMITS, "--duration", "0.5 min", "--out", out, "--period", "0.1")
    assert r.exit_code == 0, r.output
    check = json.loads((out / "check.json").read_text())
    assert check["duration_s"] == pytest.approx(30.0)
    for cmd in ("align", "execute", "export"):  # the choices shown in the help
        help_text = re.sub(r"\s+", " ", runner.invoke(app, [cmd, "--help"], env={"COLUMNS": "240"}).stdout)
        assert "euler313|geodesic" in help_text or "geodesic|euler313" in help_text, (cmd, help_text)
    # a time with its unit is read (a wrong unit is named), not refused as "not a float"
    refused("execute", LIMITS, "--duration", "2 kg", "--out", tmp_path / "x", needles=["--duration = '2 kg'"])
    refused("align", LIMITS, "--nominal", EX / "wing-nominal.csv", "--duration", "2 kg", "--db", tmp_path / "w.db",
            needles=["--duration = '2 kg'"])
    assert not (tmp_path / "x").exists() and not (tmp_path / "w.db").exists()


# ---------------------------------------------------------------------------
# cells and servo
# ---------------------------------------------------------------------------


def test_gravity_1e308_declared_plausible_is_refused_not_passed_and_quiet(tmp_path):
    d = cell_dict()
    d["cell"]["gravity"] = 1e308
    d["cell"]["allow_implausible"] = ["cell.gravity"]
    path = write_cell(tmp_path, d)
    r = refused("check", path, "--json", needles=["is not finite", "nothing was judged"])
    assert "RuntimeWarning" not in r.stderr  # numpy's overflow warnings are not the message (-v shows them)
    refused("simulate", path, "--out", tmp_path / "o", needles=["is not finite"])
    assert not (tmp_path / "o").exists()


def test_servo_with_every_cup_released_is_a_refusal_not_a_crash(tmp_path):
    out = tmp_path / "s"
    faults = [a for p in ("P1", "P2", "P3") for a in ("--fault", f"{p}:release@0s")]
    r = invoke("servo", PAPER, *faults, "--out", out, "--no-figures", "--duration", "2 s", "--tail", "1")
    if r.exit_code == 2:  # the model diverges: refused, naming the faults
        assert "every cup is released" in r.stderr and "--fault P3:release@0s" in r.stderr, r.stderr
        assert not out.exists()
    else:  # or the run ends: a no-go, never a go
        assert r.exit_code == 1, r.output


def test_cell_named_like_markup_reaches_page_terminal_and_figures_escaped(tmp_path):
    name = "<span style=\"position:fixed;inset:0;background:red\">x</span><!--<script>[/x]$x^$"
    d = cell_dict(name=name, duration=2.0, rate=5.0)
    path = write_cell(tmp_path, d)
    out = tmp_path / "r"
    r = invoke("report", path, "--out", out, "--allow-unchecked")  # the factory's cell sets no limits
    assert r.exit_code == 0, r.output
    assert "[/x]$x^$" in r.stdout  # the terminal shows the name as text
    page = (out / "report.html").read_text()
    assert "<span style=\"position:fixed" not in page and "<!--" not in page
    assert page.count("</script>") == page.count("<script")
    assert (out / "displacement.png").stat().st_size > 1000  # mathtext did not take $x^$


# ---------------------------------------------------------------------------
# folders and files
# ---------------------------------------------------------------------------


def test_out_as_a_dangling_link_writes_its_target(tmp_path):
    link = tmp_path / "link"
    os.symlink(tmp_path / "later", link)
    r = invoke("simulate", LIMITS, "--out", link, "--rate", "5", "--no-figures")
    assert r.exit_code == 0, r.output
    assert link.is_symlink() and (tmp_path / "later" / "manifest.json").is_file()


def test_immutable_folder(tmp_path):
    imm = tmp_path / "imm"
    imm.mkdir()
    if subprocess.run(["chattr", "+i", str(imm)], capture_output=True).returncode != 0:
        pytest.skip("chattr +i is not available on this file system")  # a file-system feature, not a test component
    try:
        refused("simulate", LIMITS, "--out", imm / "x", "--rate", "5", needles=["--out", "cannot write", "Operation not permitted"])
        refused("simulate", LIMITS, "--out", imm, "--rate", "5", "--force", needles=["--out", "Operation not permitted"])
    finally:
        subprocess.run(["chattr", "-i", str(imm)], check=True)
    assert os.listdir(imm) == []


def test_report_over_a_plan_folder_replaces_it_whole_and_cites_no_temporary_path(tmp_path):
    out = tmp_path / "p"
    r = invoke("plan", LIMITS, "--measured", EX / "wing-nominal.csv", EX / "wing-measured.csv", "--target", EX / "wing-target.csv",
               "--out", out, "--report", "--no-figures")
    assert r.exit_code in (0, 1), r.output
    page = (out / "report.html").read_text()
    assert ".tmp-" not in page and str(out) in page
    refused("report", LIMITS, "--out", out, "--rate", "5", needles=["holds the results of another run", "--force"])
    assert invoke("report", LIMITS, "--out", out, "--rate", "5", "--force", "--no-figures").exit_code == 0
    assert sorted(os.listdir(out)) == ["manifest.json", "report.html", "summary.json", "trajectory.csv"]


def test_fk_reads_back_the_tools_own_trajectory(tmp_path):
    out = tmp_path / "s"
    assert invoke("simulate", LIMITS, "--out", out, "--rate", "5", "--no-figures").exit_code == 0
    r = invoke("fk", LIMITS, out / "trajectory.csv", "--json")  # written in SI, read back without a --unit
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["verdict"]["go"] is True


@pytest.mark.parametrize("target", ["/dev/zero", "fifo"])
def test_point_files_that_are_devices(target, tmp_path):
    if target == "fifo":
        target = tmp_path / "p.csv"
        os.mkfifo(target)
    refused("measure", EX / "wing-nominal.csv", target, needles=["is not a regular file"])


# ---------------------------------------------------------------------------
# the command line as its users expect
# ---------------------------------------------------------------------------


def test_python_dash_m_quiet_and_verbose(tmp_path):
    env = {**os.environ, "COLUMNS": "120"}
    base = [sys.executable, "-m", "wingalign"]
    q = subprocess.run([*base, "-q", "check", str(LIMITS)], capture_output=True, text=True, env=env, timeout=600)
    assert q.returncode == 0 and q.stdout.strip().splitlines() == [q.stdout.strip()] and q.stdout.startswith("GO"), q.stdout
    v = subprocess.run([*base, "-v", "check", str(LIMITS), "--rate", "5"], capture_output=True, text=True, env=env, timeout=600)
    assert v.returncode == 0 and "INFO" in v.stderr and "check" in v.stderr, v.stderr  # logging through rich's handler
    bad = subprocess.run([*base, "simulate", str(LIMITS), "--out", ""], capture_output=True, text=True, env=env, timeout=600)
    assert bad.returncode == 2 and bad.stdout == "" and "--out = ''" in bad.stderr
    h = subprocess.run([*base, "-h"], capture_output=True, text=True, env=env, timeout=600)
    assert h.returncode == 0 and "--install-completion" in h.stdout
