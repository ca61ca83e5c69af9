"""The calibration measurements file is read by the one point-file reader: the layouts of
tests/data/calibration (a European spreadsheet's semicolons and decimal commas, a
SpatialAnalyzer ASCII layout with ``//`` comments, a ``Units:`` line, the header as the last
comment line, ``Collection::Group::Target`` names and a time-stamp column, aligned
whitespace columns with no unit anywhere) give the measurements, and the calibration, of
the canonical CSV (examples/calibration-measurements.csv), and say how they were read."""
from pathlib import Path

import numpy as np
import pytest
from paths import PAPER_CELL, REPO
from typer.testing import CliRunner

from wingalign.cli import app
from wingalign.metrology.pointfile import read_points
from wingalign.model.cell import load_cell
from wingalign.study import calfile
from wingalign.study.calibration import calibrate

DATA = Path(__file__).parent / "data" / "calibration"
NOMINAL = REPO / "examples" / "wing-nominal.csv"
FORMATS = {
    "semicolon-decimal-comma.csv": "point file (semicolon-separated, decimal commas), mm (header line 1), 56 points in 12 configurations",
    "sa-ascii.txt": "SA ASCII export (tab-separated), mm ('units:' comment, line 2), 56 points in 12 configurations, "
                    "1 column ignored (Time Stamp)",
    "whitespace.txt": "point file (whitespace-separated), mm (the default), 56 points in 12 configurations",
}


@pytest.fixture(scope="module")
def paper():
    return load_cell(PAPER_CELL)


@pytest.fixture(scope="module")
def canonical(paper):
    m = calfile.read_measurements(DATA / "canonical.csv", list(paper.names), nominal=read_points(NOMINAL))
    return m, calibrate(paper, m)


def test_the_canonical_file_is_the_shipped_example():
    assert (DATA / "canonical.csv").read_bytes() == (REPO / "examples" / "calibration-measurements.csv").read_bytes()


@pytest.mark.parametrize("name", sorted(FORMATS))
def test_each_layout_reads_the_canonical_measurements_and_calibration(paper, canonical, name):
    ref, ref_res = canonical
    m = calfile.read_measurements(DATA / name, list(paper.names), nominal=read_points(NOMINAL))
    assert m.description == FORMATS[name]
    assert m.configs == ref.configs and m.ers_names == ref.ers_names and m.sigma_given == ref.sigma_given
    for f in ("joint", "ball_xyz", "ball_sigma", "ers_xyz", "ers_sigma", "ers_nominal"):
        assert np.abs(getattr(m, f) - getattr(ref, f)).max() < 1e-12, f  # m: the same decimal numbers
    res = calibrate(paper, m)
    ok = ref_res.identified
    assert (res.identified == ok).all() and ok.sum() >= 12
    assert np.abs(res.estimate[ok] - ref_res.estimate[ok]).max() < 1e-9  # m and rad
    assert np.abs(ref_res.estimate[ok] - ref_res.nominal[ok]).max() > 1e-5  # a real identification, not the drawing


def test_the_cli_says_how_each_file_was_read(tmp_path):
    out = tmp_path / "cal.toml"
    r = CliRunner().invoke(app, ["calibrate", str(PAPER_CELL), "-m", str(DATA / "sa-ascii.txt"), "--nominal", str(NOMINAL), "-o", str(out)])
    assert r.exit_code == 0, r.output
    text = " ".join(r.output.split())
    assert "sa-ascii.txt: SA ASCII export (tab-separated), mm ('units:' comment, line 2), 56 points in 12 configurations" in text
    assert "wing-nominal.csv: CSV, mm" in text
    assert out.exists()


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("// Units: Millimeters", "// Units: kg"), "line 2: units: 'kg' is not a unit of length"),
    (lambda t: t.replace("\tP3_z\t", "\tTime\t", 1), "header lacks P3_z (columns not used: Time, Time Stamp"),
    (lambda t: t.replace("Calibration::C1::P2\t-350.1", "Calibration::C1::P2\t-35o.1", 1), "line 5, point 'P2': x = '-35o.116845' is not a number"),
])
def test_a_bad_layout_is_refused_naming_the_line(tmp_path, edit, message):
    p = tmp_path / "bad.txt"
    p.write_text(edit((DATA / "sa-ascii.txt").read_text()))
    r = CliRunner().invoke(app, ["calibrate", str(PAPER_CELL), "-m", str(p), "--nominal", str(NOMINAL), "-o", str(tmp_path / "o.toml")])
    assert r.exit_code == 2, r.output
    assert message in " ".join(r.output.split())
    assert not (tmp_path / "o.toml").exists()


def test_a_unit_the_file_states_wins_over_the_default_and_each_column_may_carry_its_own(tmp_path, paper, canonical):
    ref, _ = canonical
    text = (DATA / "sa-ascii.txt").read_text().replace("// Units: Millimeters", "// Units: m")
    lines = text.splitlines()
    rows = [ln.split("\t") for ln in lines[3:]]
    for f in rows:
        f[2:-1] = [repr(float(v) / 1e3) for v in f[2:-1]]
    p = tmp_path / "metres.txt"
    p.write_text("\n".join(lines[:3] + ["\t".join(f) for f in rows]) + "\n")
    m = calfile.read_measurements(p, list(paper.names), nominal=read_points(NOMINAL))
    assert "m ('units:' comment, line 2)" in m.description
    assert np.abs(m.joint - ref.joint).max() < 1e-12 and np.abs(m.ball_xyz - ref.ball_xyz).max() < 1e-12


def test_a_joint_file_is_read_by_the_same_reader(tmp_path):
    from wingalign.metrology.pointfile import read_joint_rows

    a, b = tmp_path / "joints.csv", tmp_path / "joints-eu.txt"
    a.write_text("# joints\nt,P1_x,P1_y,P1_z,P2_x,P2_y,P2_z\n0,1.5,2,3,4,5,6\n1,1.25,2,3,4,5,6.5\n")
    b.write_text("// joints\nt;P1_x;P1_y;P1_z;P2_x;P2_y;P2_z\n0;1,5;2;3;4;5;6\n1;1,25;2;3;4;5;6,5\n")
    ja, jb = read_joint_rows(a, ["P1", "P2"]), read_joint_rows(b, ["P1", "P2"])
    assert np.array_equal(ja.joint, jb.joint) and np.array_equal(ja.t, jb.t)
    assert ja.joint[1, 0, 0] == pytest.approx(1.25e-3) and jb.lines == (3, 4)


def test_align_takes_a_unit_per_file(tmp_path):
    """align's --nominal-unit (and --measured-unit, the tracker folder's files) as measure's."""
    from wingalign.cli.align import _new_setup

    nom_mm = read_points(NOMINAL)
    metres = tmp_path / "nominal-m.csv"
    metres.write_text("name,x,y,z\n" + "".join(f"{n},{x!r},{y!r},{z!r}\n" for n, (x, y, z) in zip(nom_mm.names, nom_mm.xyz.tolist())))

    def setup(nominal_unit):
        s, _ = _new_setup(str(REPO / "cells" / "paper-2009-limits.toml"), metres, None, "0.1 mm", 0.95, 3, None, None, "geodesic",
                          "min-norm", "mm", None, False, 1, 3.0, False, "sim", None, 0, "0", "0", None, 0.0, nominal_unit=nominal_unit)
        return s.nominal

    nom = setup("m")
    assert np.abs(nom.xyz - nom_mm.xyz).max() < 1e-15 and "m (--nominal-unit)" in nom.description
    assert np.abs(setup(None).xyz - nom_mm.xyz * 1e-3).max() < 1e-15  # --unit mm: read as mm (the spread check then says so)
    r = CliRunner().invoke(app, ["align", str(REPO / "cells" / "paper-2009-limits.toml"), "--nominal", str(metres), "--measured-unit", "kg",
                                 "--db", str(tmp_path / "s.db")])
    assert r.exit_code == 2 and "'kg': not a unit of length" in r.output and not (tmp_path / "s.db").exists()
