"""Clean refusals, never a traceback (issue 14): each case exits 2 with a message naming the
file, key or option and the value, and writes nothing; results folders keep one run."""
from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from cells import cell_dict, positioner, write_cell
from typer.testing import CliRunner

from wingalign.cli import app

runner = CliRunner()
REPO = Path(__file__).resolve().parents[1]
LIMITS = REPO / "cells" / "paper-2009-limits.toml"
PAPER = REPO / "src" / "wingalign" / "data" / "paper-2009.toml"
EX = REPO / "examples"


def refused(args, *needles, cwd_out=None):
    r = runner.invoke(app, [str(a) for a in args])
    assert r.exit_code == 2, (args, r.exit_code, r.output, r.exception)
    assert "Traceback" not in r.output and r.stdout == "", r.output
    for n in needles:
        assert n in r.stderr, (n, r.stderr)
    return r


# ---------------------------------------------------------------------------
# options bounded before the work
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("args, needle", [
    (["check", LIMITS, "--rate", "1e9"], "reduce --rate or --duration"),
    (["check", LIMITS, "--duration", "1e7"], "reduce --rate or --duration"),
    (["check", LIMITS, "--duration", "1e-300"], "too few to check"),
    (["check", LIMITS, "--duration", "9 ** 9 ** 9 s"], "cannot read '9 ** 9 ** 9 s' as a quantity"),
    (["check", LIMITS, "--duration", "-3 s"], "must be a positive number of seconds"),
    (["check", LIMITS, "--margin", "0.1"], "write a percentage"),
    (["servo", PAPER, "--monte-carlo", "100000000"], "--monte-carlo = 100000000: must be between 0 and 100000"),
    (["servo", PAPER, "--substeps", "100000"], "--substeps = 100000"),
    (["servo", PAPER, "--substeps", "64", "--monte-carlo", "100000"], "reduce --monte-carlo, --substeps or --duration"),
    (["report", PAPER, "--frames", "100000000"], "--frames"),
])
def test_options_refused_before_any_work(args, needle, tmp_path):
    refused([*args, "--out", tmp_path / "o"] if args[0] != "check" else args, needle)
    assert not (tmp_path / "o").exists()


def test_duration_accepts_units(tmp_path):
    a = json.loads(runner.invoke(app, ["check", str(LIMITS), "--duration", "0.5 min", "--json"]).stdout)
    b = json.loads(runner.invoke(app, ["check", str(LIMITS), "--duration", "30", "--json"]).stdout)
    assert a["duration_s"] == b["duration_s"] == 30.0


def test_optimal_distribution_of_many_positioners_is_bounded(tmp_path, monkeypatch):
    monkeypatch.setenv("WINGALIGN_MAX_MEMORY", str(2 << 30))  # as on a small machine
    P = [positioner(f"P{i + 1}", (3000.0 * (i % 20) / 19, 1500.0 * (i // 20), 0.0)) for i in range(200)]
    path = write_cell(tmp_path, cell_dict(P, duration=20.0, rate=100.0))
    refused(["check", path, "--distribution", "optimal"], "200 positioners with the optimal distribution", "--distribution min-norm")


# ---------------------------------------------------------------------------
# --out
# ---------------------------------------------------------------------------


def test_out_that_is_no_folder_to_replace(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("x")
    refused(["simulate", LIMITS, "--out", "afile"], "exists and is not a folder")
    refused(["simulate", LIMITS, "--out", "."], "is the current folder")
    refused(["simulate", LIMITS, "--out", ""], "--out = '': give a folder")
    refused(["simulate", LIMITS, "--out", tmp_path / "afile" / "sub"], "cannot create")
    assert sorted(os.listdir(tmp_path)) == ["afile"]


def test_out_folders_with_fifos_and_dangling_links(tmp_path):
    odd = tmp_path / "odd"
    odd.mkdir()
    os.mkfifo(odd / "pipe")
    os.symlink(tmp_path / "nowhere", odd / "dangling")
    for force in ([], ["--force"]):  # not a results folder: never replaced
        refused(["simulate", LIMITS, "--out", odd, "--rate", "5", *force], "not a wingalign results folder")
    assert sorted(os.listdir(odd)) == ["dangling", "pipe"]
    # a results folder that gained a FIFO and a dangling link is replaced whole with --force
    run = tmp_path / "run"
    args = ["simulate", LIMITS, "--out", run, "--rate", "5", "--no-figures"]
    assert runner.invoke(app, [str(a) for a in args]).exit_code == 0
    os.mkfifo(run / "pipe")
    os.symlink(tmp_path / "nowhere", run / "dangling")
    refused(args, "holds the results of another run", "--force")
    assert runner.invoke(app, [str(a) for a in args + ["--force"]]).exit_code == 0
    assert sorted(os.listdir(run)) == ["manifest.json", "summary.json", "trajectory.csv"]


def test_read_only_parent(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    os.chmod(ro, 0o500)
    try:
        if os.access(ro, os.W_OK) and os.geteuid() == 0:
            # root writes anyway; a read-only bind is what stops it: use /proc, which nobody may write
            refused(["simulate", LIMITS, "--out", "/proc/wingalign-out"], "cannot")
        else:
            refused(["simulate", LIMITS, "--out", ro / "out"], "cannot write")
    finally:
        os.chmod(ro, 0o700)


def test_symlinked_out_is_followed_not_replaced(tmp_path):
    target = tmp_path / "real"
    link = tmp_path / "link"
    os.symlink(target, link)
    r = runner.invoke(app, ["simulate", str(LIMITS), "--out", str(link), "--rate", "5", "--no-figures"])
    assert r.exit_code == 0, r.output
    assert link.is_symlink() and (target / "trajectory.csv").is_file()


def test_manifest_names_inputs_and_outputs_with_sha256(tmp_path):
    import hashlib

    out = tmp_path / "plan"
    args = ["plan", LIMITS, "--measured", EX / "wing-nominal.csv", EX / "wing-measured.csv", "--target", EX / "wing-target.csv",
            "--out", out, "--no-figures"]
    r = runner.invoke(app, [str(a) for a in args])
    assert r.exit_code in (0, 1), r.output
    m = json.loads((out / "manifest.json").read_text())
    assert m["tool"] == "wingalign" and m["version"] and isinstance(m["command"], list) and m["created_utc"]
    ins = {Path(i["path"]).name: i["sha256"] for i in m["inputs"]}
    for f in (LIMITS, EX / "wing-nominal.csv", EX / "wing-measured.csv", EX / "wing-target.csv"):
        assert ins[f.name] == hashlib.sha256(f.read_bytes()).hexdigest()
    outs = {i["path"]: i["sha256"] for i in m["files"]}
    assert set(outs) == {"trajectory.csv", "summary.json", "measurement.json"}
    for name, h in outs.items():
        assert hashlib.sha256((out / name).read_bytes()).hexdigest() == h
    assert m["verdict"]["exit_code"] == r.exit_code


def test_two_writers_on_one_folder(tmp_path):
    """The second writer is refused while the first holds the folder: no run lost silently."""
    import subprocess
    import sys

    out = tmp_path / "res"
    code = "import sys, time\nfrom wingalign.io import folder\nfolder.claim(sys.argv[1])\nprint('held', flush=True)\ntime.sleep(120)"
    holder = subprocess.Popen([sys.executable, "-c", code, str(out)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        refused(["simulate", LIMITS, "--out", out, "--rate", "5"], "another wingalign command is writing this folder")
    finally:
        holder.kill()
        holder.wait(timeout=30)
    assert not out.exists()
    r = runner.invoke(app, ["simulate", str(LIMITS), "--out", str(out), "--rate", "5", "--no-figures"])  # the lock died with its holder
    assert r.exit_code == 0, r.output


def test_a_crash_between_the_renames_is_repaired(tmp_path):
    """Where the atomic exchange is unavailable the old run may sit in .NAME.old-*: the next writer puts it back."""
    out = tmp_path / "res"
    args = ["simulate", str(LIMITS), "--out", str(out), "--rate", "5", "--no-figures"]
    assert runner.invoke(app, args).exit_code == 0
    old = tmp_path / ".res.old-crashed"
    old.mkdir()
    os.replace(out, old / "res")  # the state a kill between the two renames leaves
    (tmp_path / ".res.tmp-killed").mkdir()  # and a killed writer's temporary folder
    r = runner.invoke(app, args)
    assert r.exit_code == 2 and "holds the results of another run" in r.stderr  # the old run is back, and protected
    assert (out / "manifest.json").is_file() and sorted(p.name for p in tmp_path.iterdir()) == ["res"]


# ---------------------------------------------------------------------------
# user files
# ---------------------------------------------------------------------------


def test_cell_files_that_are_not_regular_or_not_sane(tmp_path):
    fifo = tmp_path / "cell.toml"
    os.mkfifo(fifo)
    refused(["check", fifo], "is not a regular file")
    refused(["check", "/dev/zero"], "is not a regular file")
    deep = tmp_path / "deep.toml"
    deep.write_text("a = " + "[" * 500 + "]" * 500 + "\n")
    refused(["check", deep], "nested too deep")
    big = tmp_path / "big.toml"
    big.write_text(PAPER.read_text().replace('mass = "500 kg"', "mass = " + "9" * 401))
    r = refused(["check", big], "401 digits")
    pint_bomb = tmp_path / "bomb.toml"
    pint_bomb.write_text(PAPER.read_text().replace('mass = "500 kg"', 'mass = "9 ** 9 ** 9 kg"'))
    refused(["check", pint_bomb], "wing.mass", "cannot read '9 ** 9 ** 9 kg' as a quantity")
    assert r


@pytest.mark.parametrize("change, needles", [
    (lambda d: d["move"].__setitem__("from", [50, 60, -35, 0.025, -0.022, 0.005]), ["move.from[0] = 50 m", "did you mean '50 mm'?"]),
    (lambda d: d["move"].__setitem__("from", ["1e300 mm", 0, 0, 0, 0, 0]), ["move.from[0] = 1e+297 m"]),
    (lambda d: d["move"].__setitem__("to", [0, 0, 0, 25, 0, 0]), ["move.to[3] = 25 rad", "did you mean '25 deg'?"]),
    (lambda d: d["move"].__setitem__("duration", 1e-300), ["move.duration = 1e-300 s"]),
    (lambda d: d["cell"].__setitem__("gravity", 1e308), ["cell.gravity = 1e+308 m/s^2"]),
    (lambda d: d["wing"].__setitem__("mass", "1e-300 kg"), ["wing.mass = 1e-300 kg"]),
    (lambda d: d["wing"].__setitem__("mass", "1e300 kg"), ["wing.mass = 1e+300 kg"]),
    (lambda d: d["positioner"][1].__setitem__("lead", ["1e300 mm"] * 3), ["positioner[1] (P2).lead[0] = 1e+297 m"]),
    (lambda d: d["positioner"][1].__setitem__("lead", ["1e-300 mm"] * 3), ["positioner[1] (P2).lead[0]"]),
    (lambda d: d["positioner"][0].__setitem__("masses", ["1e300 kg"] * 3), ["positioner[0] (P1).masses[0]"]),
    (lambda d: d["wing"].update(mesh="m.stl", mesh_unit=-0.001), ["wing.mesh_unit = -0.001 m"]),
    (lambda d: d["positioner"][1].__setitem__("name", "p1"), ["the same name as positioner[0] (P1) ignoring case"]),
    (lambda d: d["positioner"][1].__setitem__("name", "P 1"), ["positioner[1].name = 'P 1'"]),
    (lambda d: d["positioner"][1].__setitem__("name", "P2\r"), ["positioner[1].name = 'P2\\r'"]),
    (lambda d: d["positioner"][1].__setitem__("name", "[/x]"), ["positioner[1].name = '[/x]'"]),
    (lambda d: d["positioner"][1].__setitem__("name", "<a href='x'>P1</a>"), ["a letter followed by letters"]),
    (lambda d: d["cell"].__setitem__("name", "cell\tname"), ["cell.name = 'cell\\tname'"]),
])
def test_implausible_or_ill_named_cells(change, needles, tmp_path):
    d = cell_dict()
    change(d)
    refused(["check", write_cell(tmp_path, d)], *needles)


def test_an_implausible_value_can_be_declared(tmp_path):
    d = cell_dict()
    d["cell"]["gravity"] = 40.0  # a centrifuge test rig
    refused(["check", write_cell(tmp_path, d)], "cell.gravity = 40 m/s^2", 'list "cell.gravity" in cell.allow_implausible')
    d["cell"]["allow_implausible"] = ["cell.gravity"]
    r = runner.invoke(app, ["check", str(write_cell(tmp_path, d)), "--allow-unchecked"])
    assert r.exit_code == 0, r.output
    d["cell"]["allow_implausible"] = ["cell.gravty"]
    refused(["check", write_cell(tmp_path, d)], "unknown keys")


def test_nearly_collinear_layout(tmp_path):
    P = [positioner("P1", (0.0, 0.0, 0.0)), positioner("P2", (1500.0, 0.1, 0.0)), positioner("P3", (3000.0, 0.0, 0.0))]
    refused(["check", write_cell(tmp_path, cell_dict(P))], "nearly collinear")


@pytest.mark.parametrize("text, needle", [
    ("ERS1,٦١٧,1,2\n", "'٦١٧' is not a number"),
    ("ERS1,6_17.07,1,2\n", "'6_17.07' is not a number"),
    ("ERS1,1e300,1,2\n", "not a plausible coordinate"),
])
def test_point_files_take_plain_ascii_numbers(text, needle, tmp_path):
    good = (EX / "wing-measured.csv").read_text().splitlines(keepends=True)
    head = [ln for ln in good if ln.startswith("name")][0]
    body = [ln for ln in good if ln.startswith("ERS") and not ln.startswith("ERS1,")]
    bad = tmp_path / "m.csv"
    bad.write_text(head.split(",sigma")[0].strip() + "\n" + text + "".join(",".join(ln.split(",")[:4]).strip() + "\n" for ln in body))
    refused(["measure", EX / "wing-nominal.csv", bad], needle)


def test_point_file_that_is_a_fifo_and_one_in_the_wrong_unit(tmp_path):
    fifo = tmp_path / "m.csv"
    os.mkfifo(fifo)
    refused(["measure", EX / "wing-nominal.csv", fifo], "is not a regular file")
    metres = []
    for ln in (EX / "wing-measured.csv").read_text().splitlines():
        p = ln.split(",")
        if ln.startswith("ERS"):  # the coordinates in m, the file still read as mm
            ln = ",".join([p[0]] + [f"{float(x) / 1000:.9g}" for x in p[1:4]] + p[4:])
        metres.append(ln)
    mfile = tmp_path / "metres.csv"
    mfile.write_text("\n".join(metres) + "\n")
    refused(["measure", EX / "wing-nominal.csv", mfile], "a factor of about 1e-3", "is in m, pass --measured-unit m")
