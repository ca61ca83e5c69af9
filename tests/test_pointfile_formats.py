"""The point files metrologists bring (tests/data/pointfiles: the layouts of SpatialAnalyzer's
ASCII export, PolyWorks' text export, a European spreadsheet's CSV, ...) read to the same
points and the same posture as the canonical CSV."""
from pathlib import Path

import numpy as np
import pytest

from wingalign.metrology.measurement import measure_files
from wingalign.metrology.pointfile import PointFileError, pair_points, read_points

DATA = Path(__file__).parent / "data" / "pointfiles"
FORMATS = {
    "semicolon-decimal-comma.csv": "point file (semicolon-separated, decimal commas), mm (header line 1), 8 points",
    "sa-ascii-colons-tab.txt": "SA ASCII export (tab-separated, no header), mm ('units:' comment, line 2), 8 points",
    "sa-ascii-three-fields.txt": "SA ASCII export (whitespace-separated, no header), mm ('units:' comment, line 2), 8 points",
    "sa-ascii-options.txt": "SA ASCII export (tab-separated), mm ('units:' comment, line 2), 8 points, 2 columns ignored "
                            "(Tolerance, Time Stamp), sigma from 'Uncertainty' (read as 1-sigma), part temperature 20 degC",
    "polyworks-text.txt": "PolyWorks text export (tab-separated), mm ('units:' comment, line 3), 8 points, 3 columns ignored (Dev X, Dev Y, Dev Z)",
    "whitespace-no-header.txt": "point file (whitespace-separated, no header), mm (the default), 8 points",
    "metres-reordered.csv": "CSV, m (header line 1), 8 points, 1 column ignored (time)",
}


@pytest.mark.parametrize("name", sorted(FORMATS))
def test_each_format_reads_the_canonical_points_and_says_how(name):
    canon = read_points(DATA / "canonical.csv")
    ps = read_points(DATA / name)
    assert ps.description == FORMATS[name]
    assert ps.names == canon.names
    assert np.abs(ps.xyz - canon.xyz).max() < 1e-12  # metres: the same decimal numbers


@pytest.mark.parametrize("name", sorted(FORMATS))
@pytest.mark.parametrize("nominal", ["nominal.csv", "nominal-sa.txt"])
def test_each_format_gives_the_canonical_posture(name, nominal):
    ref, *_ = measure_files(DATA / "nominal.csv", DATA / "canonical.csv")
    fit, *_ = measure_files(DATA / nominal, DATA / name)
    assert np.abs(fit.X - ref.X).max() < 1e-9
    assert np.abs(fit.R - ref.R).max() < 1e-9  # rad, about: R's entries
    assert ref.rms > 1e-6  # a real fit with residuals, not a copy


def test_an_uncertainty_column_is_the_points_sigma():
    ps = read_points(DATA / "sa-ascii-options.txt")
    assert np.allclose(ps.sigma, 0.025e-3)
    assert ps.part_temperature == pytest.approx(293.15)


def test_sa_target_names_pair_with_plain_names_and_groups_are_named(tmp_path):
    nom = read_points(DATA / "nominal-sa.txt")
    assert nom.names[0] == "ERS1"
    p = tmp_path / "two-groups.txt"
    p.write_text("A::G1::P1\t0\t0\t0\nA::G1::P2\t1\t0\t0\nA::G2::P3\t0\t1\t0\n")
    assert "groups A::G1, A::G2" in read_points(p).description
    p.write_text("A::G1::P1\t0\t0\t0\nA::G2::P1\t1\t0\t0\n")
    with pytest.raises(PointFileError, match="line 2: duplicate point name 'P1'"):
        read_points(p)


def test_a_unit_per_file_and_a_conflict_refused(tmp_path):
    m = read_points(DATA / "canonical.csv", option="--measured-unit")
    assert m.unit_source == "the default; --measured-unit sets it"
    assert read_points(DATA / "canonical.csv", "m").xyz[0, 0] == pytest.approx(617.0706)
    with pytest.raises(PointFileError, match=r"--measured-unit m but the file says mm \('units:' comment, line 2\)"):
        read_points(DATA / "sa-ascii-colons-tab.txt", "m", option="--measured-unit")
    assert read_points(DATA / "sa-ascii-colons-tab.txt", "mm").names[0] == "ERS1"  # the same unit: no conflict


def test_the_spread_check_advises_the_option_of_the_file_that_can_be_fixed(tmp_path):
    nom = read_points(DATA / "nominal.csv", option="--nominal-unit")
    meas_m = tmp_path / "m.csv"
    meas_m.write_text("".join(f"{n} {float(x) / 1000!r} {float(y) / 1000!r} {float(z) / 1000!r}\n" for n, (x, y, z) in
                              zip(nom.names, read_points(DATA / "canonical.csv").xyz * 1000)))
    meas = read_points(meas_m, option="--measured-unit")
    with pytest.raises(PointFileError, match=r"if .*m.csv is in m, pass --measured-unit m; if .*nominal.csv is in um, pass --nominal-unit um"):
        pair_points(nom, meas)
    with pytest.raises(PointFileError, match=r"is in um, fix its units line \('units:' comment, line 2\)"):
        pair_points(read_points(DATA / "nominal-sa.txt"), meas)
    pair_points(nom, read_points(meas_m, "m"))  # the advice works


def test_measure_says_how_each_file_was_read_and_refuses_a_unit_conflict():
    from typer.testing import CliRunner

    from wingalign.cli import app

    r = CliRunner().invoke(app, ["measure", str(DATA / "nominal-sa.txt"), str(DATA / "polyworks-text.txt"), "--json"])
    assert r.exit_code == 0, r.output
    assert "read " + str(DATA / "polyworks-text.txt") + ": PolyWorks text export" in r.stderr
    r = CliRunner().invoke(app, ["measure", str(DATA / "nominal.csv"), str(DATA / "sa-ascii-colons-tab.txt"), "--measured-unit", "m"])
    assert r.exit_code == 2 and "--measured-unit m but the file says mm" in r.output and "Traceback" not in r.output
    r = CliRunner().invoke(app, ["measure", str(DATA / "nominal.csv"), str(DATA / "metres-reordered.csv"), "--json"])
    assert r.exit_code == 0, r.output
