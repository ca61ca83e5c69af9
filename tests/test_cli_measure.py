"""``wingalign measure``, ``fk`` and ``plan`` on the shipped examples (the paper's start
posture U0 plus tracker noise): outputs, JSON contract, exit codes, atomic results."""
from __future__ import annotations

import json
import shutil
import sys

import numpy as np
import pytest
from cells import cell_dict, positioner, write_cell
from paths import REPO
from typer.testing import CliRunner

from wingalign.cli import app
from wingalign.core.kinematics import joint_positions

runner = CliRunner()
EX = REPO / "examples"
U0 = np.array([0.050, 0.060, -0.035, 0.025, -0.022, 0.005])
PAPER = REPO / "src" / "wingalign" / "data" / "paper-2009.toml"
KEYS = ("position", "euler313", "quaternion", "rms", "max", "residuals", "covariance", "rejected")


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def measure_json(*args, code=0):
    r = run("measure", *args, "--json")
    assert r.exit_code == code, r.output
    d = json.loads(r.stdout)
    assert d["verdict"]["exit_code"] == code
    return d


def test_examples_are_reproducible(tmp_path):
    sys.path.insert(0, str(EX))
    try:
        import make_examples
    finally:
        sys.path.pop(0)
    make_examples.main(tmp_path)
    for f in tmp_path.iterdir():
        assert f.read_text() == (EX / f.name).read_text(), f.name


def test_measure_json_contract_and_consistency_with_the_paper_posture():
    d = measure_json(EX / "wing-nominal.csv", EX / "wing-measured.csv")
    for k in KEYS:
        assert k in d
    assert len(d["position"]) == 3 and len(d["euler313"]) == 3 and len(d["quaternion"]) == 4
    C = np.array(d["covariance"])
    assert C.shape == (6, 6) and np.allclose(C, C.T) and np.all(np.linalg.eigvalsh(C) > 0)
    assert d["covariance_order"] == ["x", "y", "z", "rx", "ry", "rz"]
    assert sorted(d["residuals"]) == [f"ERS{i}" for i in range(1, 9)]
    assert d["rejected"] == [] and d["sigma_source"] == "file"
    # the examples are U0 plus 0.025 mm noise: the fit is within a few sigma of U0
    from wingalign.metrology.fit import perturbation
    from wingalign.core.rotations import euler313_to_matrix, quaternion_to_matrix

    R = quaternion_to_matrix(np.array(d["quaternion"]))
    assert np.allclose(euler313_to_matrix(np.array(d["euler313"])), R, atol=1e-12)
    delta = perturbation(R, np.array(d["position"]), euler313_to_matrix(U0[3:]), U0[:3])
    assert delta @ np.linalg.solve(C, delta) < 22.5  # chi2(6) 99.9 %
    assert np.allclose(d["euler313"], U0[3:], atol=5e-4)
    assert 0.01e-3 < d["rms"] < 0.06e-3 and d["max"] >= d["rms"]


def test_measure_table_output():
    r = run("measure", EX / "wing-nominal.csv", EX / "wing-measured.csv")
    assert r.exit_code == 0
    assert "ERS8" in r.stdout and "position X" in r.stdout and "rms" in r.stdout


def test_outlier_warning_and_rejection():
    r = run("measure", EX / "wing-nominal.csv", EX / "wing-measured-outlier.csv", "--json")
    assert r.exit_code == 1  # an outlier that is not rejected: NO-GO
    d = json.loads(r.stdout)
    assert d["verdict"]["label"] == "NO-GO" and any("'ERS5' is a" in r and "--reject" in r for r in d["verdict"]["reasons"])
    assert "ERS5" in d["flagged"] and d["rejected"] == []
    assert max(d["normalized"], key=lambda n: d["normalized"][n] or 0) == "ERS5"
    assert "ERS5" in r.stderr and "warning" in r.stderr
    d = measure_json(EX / "wing-nominal.csv", EX / "wing-measured-outlier.csv", "--reject")
    assert d["rejected"] == ["ERS5"] and "ERS5" not in d["residuals"] and d["flagged"] == []
    assert d["max"] < 0.1e-3


def test_tracker_registration_to_monuments():
    d = measure_json(EX / "wing-nominal.csv", EX / "wing-measured-tracker.csv",
                     "--frame", EX / "monuments-nominal.csv", EX / "monuments-measured.csv")
    reg = d["registration"]
    assert reg is not None and sorted(reg["residuals"]) == [f"MON{i}" for i in range(1, 7)]
    assert np.allclose(reg["position"], [3.5, -2.5, 1.2], atol=1e-4)  # the tracker as placed
    from wingalign.metrology.fit import perturbation
    from wingalign.core.rotations import euler313_to_matrix, quaternion_to_matrix

    delta = perturbation(quaternion_to_matrix(np.array(d["quaternion"])), np.array(d["position"]),
                         euler313_to_matrix(U0[3:]), U0[:3])
    assert delta @ np.linalg.solve(np.array(d["covariance"]), delta) < 22.5  # chi2(6) 99.9 %
    assert np.abs(delta[:3]).max() < 1e-4
    # the registration's uncertainty is part of the wing posture's
    plain = measure_json(EX / "wing-nominal.csv", EX / "wing-measured.csv")
    assert np.array(d["covariance"]).shape == (6, 6)
    assert np.trace(np.array(d["covariance"])[:3, :3]) > 0
    assert plain["registration"] is None


def test_angles_carry_their_unit_on_the_command_line():
    for text, rad in (("0.02 deg", np.radians(0.02)), ("0.35 mrad", 3.5e-4), ("20 urad", 2e-5), ("36 arcsec", np.radians(0.01)), ("0", 0.0)):
        from wingalign.cli.runs import parse_value

        assert parse_value(text, "angle", "mm", "--x") == pytest.approx(rad, rel=1e-12, abs=0)
    r = run("measure", EX / "wing-nominal.csv", EX / "wing-measured.csv", "--lock", "theta=-0.022")
    assert r.exit_code == 2 and "--lock theta = '-0.022'" in r.stderr and "Traceback" not in r.output


def test_locks_on_the_command_line():
    d = measure_json(EX / "wing-nominal.csv", EX / "wing-measured.csv", "--lock", "z=-35,theta=-0.022 rad")
    assert d["position"][2] == pytest.approx(-0.035, abs=1e-15)
    assert d["euler313"][1] == pytest.approx(-0.022, abs=1e-15)
    assert d["locked"] == {"z": -0.035, "theta": -0.022}
    C = np.array(d["covariance"])
    assert C[2, 2] == 0.0
    # rz locked 1.5 mrad away from the wing's: points metres from the axis move by mm, every one an outlier: NO-GO
    d = measure_json(EX / "wing-nominal.csv", EX / "wing-measured.csv", "--lock", "rz=1.5 mrad", code=1)
    assert set(d["flagged"]) == {f"ERS{i}" for i in range(1, 9)}
    assert d["locked"]["rz"] == pytest.approx(1.5e-3)


@pytest.mark.parametrize(
    "extra, match",
    [
        (["--unit", "kg"], "not a unit of length"),
        (["--lock", "w"], "unknown degree of freedom"),
        (["--lock", "phi"], "near theta = 0"),
        (["--lock", "rx,phi"], "cannot be mixed"),
        (["--lock", "z=abc"], "--lock z"),
        (["--k", "0"], "outlier threshold"),
    ],
)
def test_measure_bad_options_exit_2(extra, match):
    nom = EX / "wing-nominal.csv"
    meas = EX / "wing-measured.csv"
    if extra[:2] == ["--lock", "phi"]:
        meas = EX / "wing-target.csv"  # the wing level: phi alone is ill-defined
    r = run("measure", nom, meas, *extra)
    assert r.exit_code == 2, r.output
    assert match in r.stderr


def test_measure_bad_files_exit_2(tmp_path):
    nom = EX / "wing-nominal.csv"
    lines = (EX / "wing-measured.csv").read_text().splitlines()
    cases = {
        "missing.csv": None,
        "nan.csv": "\n".join(lines[:3] + [lines[3].replace("1218", "nan")] + lines[4:]),
        "dup.csv": "\n".join(lines + [lines[2]]),
        "fewer.csv": "\n".join(lines[:-2]),
        "empty.csv": "",
        "binary.csv": None,
    }
    (tmp_path / "binary.csv").write_bytes(b"PK\x03\x04\x00\x00zip")
    for name, text in cases.items():
        if text is not None:
            (tmp_path / name).write_text(text + "\n")
        r = run("measure", nom, tmp_path / name)
        assert r.exit_code == 2, (name, r.output)
        assert name in r.stderr, (name, r.stderr)
    r = run("measure", nom, tmp_path / "fewer.csv")
    assert "ERS7, ERS8" in r.stderr and "--allow-missing" in r.stderr
    d = measure_json(nom, tmp_path / "fewer.csv", "--allow-missing")
    assert d["missing"]["nominal_only"] == ["ERS7", "ERS8"] and len(d["residuals"]) == 6


def test_fk_flags_the_corrupted_row():
    r = run("fk", PAPER, EX / "joints.csv", "--json")
    assert r.exit_code == 1, r.output  # a fault was flagged
    d = json.loads(r.stdout)
    faults = [row for row in d["rows"] if row["fault"]]
    assert [row["t"] for row in faults] == [15.0]
    good = [row for row in d["rows"] if not row["fault"]]
    from wingalign.core.rotations import euler313_to_matrix

    first = np.array(good[0]["posture"])
    assert np.abs(first[:3] - U0[:3]).max() < 1e-5  # 1 um encoder noise
    assert np.abs(euler313_to_matrix(first[3:]) - euler313_to_matrix(U0[3:])).max() < 1e-5
    assert np.allclose(good[-1]["posture"][:3], 0, atol=1e-5)
    assert "probable positioner fault" in r.stderr


def test_fk_names_the_suspect_with_four_positioners(tmp_path):
    d = cell_dict()
    d["positioner"].append(positioner("P4", (-300, -1200, 1150)))
    cell = write_cell(tmp_path, d, "four.toml")
    from wingalign.model.cell import load_cell

    c = load_cell(cell)
    j = joint_positions(c, np.vstack([U0, U0 * 0.5]))
    j[1, 2, 1] += 0.5e-3  # P3's y reading, second row
    rows = "\n".join(",".join(f"{v * 1e3:.6f}" for v in jj.ravel()) for jj in j)
    (tmp_path / "j.csv").write_text(rows + "\n")
    r = run("fk", cell, tmp_path / "j.csv", "--json")
    assert r.exit_code == 1
    out = json.loads(r.stdout)
    assert [row["fault"] for row in out["rows"]] == [False, True]
    assert out["rows"][1]["suspect"] == "P3"
    assert run("fk", cell, tmp_path / "j.csv", "--threshold", "1 mm").exit_code == 0


def test_plan_from_measurement_writes_results_and_measurement(tmp_path):
    out = tmp_path / "plan"
    args = ["plan", "--measured", EX / "wing-nominal.csv", EX / "wing-measured.csv", "--target", EX / "wing-target.csv",
            "--out", out, "--rate", "5", "--no-figures"]
    r = run(*args)  # the built-in cell sets no limits: a good measurement does not make the move a go
    assert r.exit_code == 1 and "NO-GO: nothing was checked of the move's limits" in r.output, r.output
    r = run(*args, "--allow-unchecked", "--force")
    assert r.exit_code == 0, r.output
    meas = json.loads((out / "measurement.json").read_text())
    same = measure_json(EX / "wing-nominal.csv", EX / "wing-measured.csv")
    for k in KEYS:
        assert k in meas
    assert np.allclose(meas["position"], same["position"], atol=1e-15)
    assert meas["residuals"].keys() == same["residuals"].keys()
    summ = json.loads((out / "summary.json").read_text())
    assert summ["measurement"]["file"] == "measurement.json"
    assert summ["path"] == "geodesic"  # plans from measurements default to geodesic
    cols = (out / "trajectory.csv").read_text().splitlines()[0].split(",")
    data = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)
    U = data[:, [cols.index(c) for c in ("px", "py", "pz", "phi", "theta", "psi")]]
    assert np.allclose(U[0], meas["start"], atol=1e-15)
    assert np.abs(U[-1]).max() < 1e-12  # the target points are the design posture U = 0
    assert np.allclose(U[0, :3], U0[:3], atol=1e-4)


def test_plan_with_target_posture_and_euler_path(tmp_path):
    out = tmp_path / "p2"
    r = run("plan", "--measured", EX / "wing-nominal.csv", EX / "wing-measured.csv",
            "--target-posture", "10,20,-5,0.01 rad,0,0", "--path", "euler313", "--out", out, "--rate", "5", "--no-figures", "--allow-unchecked")
    assert r.exit_code == 0, r.output
    summ = json.loads((out / "summary.json").read_text())
    assert summ["path"] == "euler313"
    assert np.allclose(summ["target"], [0.01, 0.02, -0.005, 0.01, 0.0, 0.0], atol=1e-15)
    # the start angles are on the target's branch: the euler313 path turns the short way
    assert np.abs(np.array(summ["start"][3:]) - U0[3:]).max() < 1e-3


def test_plan_errors_exit_2_and_write_nothing(tmp_path):
    out = tmp_path / "p3"
    base = ["plan", "--measured", EX / "wing-nominal.csv", EX / "wing-measured.csv", "--out", out]
    for extra, match in ((["--target-posture", "1,2,3"], "expected 6"),
                         (["--target-posture", "1,2,3,4,5,6", "--target", EX / "wing-target.csv"], "not both"),
                         (["--target-posture", "1,2,3,4 deg,5 deg,kg"], "psi = 'kg'"),
                         # a bare angle: 0.02 deg or 0.02 rad (a wing moved 57 times too far); both readings shown
                         (["--target-posture", "0,0,0,0.02,0,0"], "'0.02 deg' is 0.000349066 rad, '0.02 rad' is 1.14592 deg"),
                         (["--path", "spline"], "--path")):
        r = run(*base, *extra)
        assert r.exit_code == 2, (extra, r.output)
        assert match in r.stderr, (extra, r.stderr)
    assert not out.exists()
    # the cell's own [move] path is honoured when it sets one
    d = cell_dict()
    d["move"]["path"] = "euler313"
    cell = write_cell(tmp_path, d, "c.toml")
    r = run(*base[:1], cell, *base[1:], "--rate", "5", "--no-figures", "--allow-unchecked")
    assert r.exit_code == 0, r.output
    assert json.loads((out / "summary.json").read_text())["path"] == "euler313"
    shutil.rmtree(out)
