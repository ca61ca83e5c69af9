"""Point files and joint files: reading, units, pairing by name, and every input error."""
from __future__ import annotations

import numpy as np
import pytest

from wingalign.model.errors import InputError
from wingalign.metrology.pointfile import PointFileError, pair_points, read_joint_rows, read_points


def _write(tmp_path, name, text, mode="w"):
    p = tmp_path / name
    if mode == "wb":
        p.write_bytes(text)
    else:
        p.write_text(text)
    return p


GOOD = "# tracker export\nname,x,y,z,sigma\nA,1000,0,0,0.02\nB,0,1000,0,0.02\n\nC,0,0,1000,0.03\nD,500,500,500,0.02\n"


def test_reads_points_in_mm_with_sigma(tmp_path):
    ps = read_points(_write(tmp_path, "a.csv", GOOD))
    assert ps.names == ("A", "B", "C", "D")
    assert np.allclose(ps.xyz[0], [1.0, 0.0, 0.0])
    assert np.allclose(ps.sigma[2], [3e-5] * 3)
    assert ps.lines == (3, 4, 6, 7)


def test_per_axis_sigma_units_column_order_bom_and_quotes(tmp_path):
    text = "\ufeffZ, x ,Y,Name,sx,sy,sz\n3,1,2,\"P, one\",0.1,0.2,0.3\n6,4,5,P2,0.1,0.1,0.1\n9,7,8,P3,1,1,1\n"
    ps = read_points(_write(tmp_path, "b.csv", text), unit="m")
    assert ps.names == ("P, one", "P2", "P3")
    assert np.allclose(ps.xyz[0], [1, 2, 3]) and np.allclose(ps.sigma[0], [0.1, 0.2, 0.3])
    ps_in = read_points(_write(tmp_path, "c.csv", "name,x,y,z\nA,1,2,3\n"), unit="inch")
    assert np.allclose(ps_in.xyz[0], [0.0254, 0.0508, 0.0762])
    assert ps_in.sigma is None


@pytest.mark.parametrize(
    "text, match",
    [
        ("", "empty point file"),
        ("# only a comment\n\n", "empty point file"),
        ("name,x,y,z\n", "no points"),
        ('{"points": [1, 2, 3]}\n', "not a point header"),
        ("name,x,y\nA,1,2\n", "not a point header"),
        ("x,y,z\n1,2,3\n", "names no point-name column"),
        ("1,2,3\n4,5,6\n", "not a point header"),
        ("A,1,2,3\nB,1,2\n", "line 2: 3 fields, expected at least 4"),
        ("// Units: kg\nA 1 2 3\n", "line 1: units: 'kg' is not a unit of length"),
        ("# units: m\nname,x [mm],y [mm],z [mm]\nA,1,2,3\n", "line 2: the header says mm, the 'units:' comment, line 1 says m"),
        ("# part temperature: 25\nA 1 2 3\n", "line 1: part temperature: '25'.*'25 degC'"),
        ("name,x [mm],y [m],z [mm]\nA,1,2,3\n", "different units"),
        ("name,x,y,z,x\nA,1,2,3,4\n", "column 'x' appears twice"),
        ("name,x,y,z,sigma,sx,sy,sz\nA,1,2,3,1,1,1,1\n", "either sigma .*or sx,sy,sz"),
        ("name,x,y,z,sx\nA,1,2,3,1\n", "need all of sx, sy, sz"),
        ("name,x,y,z\nA,1,2\n", "line 2: 3 fields, the header has 4"),
        ("name,x,y,z\nA,1,2,abc\n", "line 2, point 'A': z = 'abc' is not a number"),
        ("name,x,y,z\nA,1,nan,3\n", "line 2, point 'A': y = 'nan' is not finite"),
        ("name,x,y,z\nA,1,inf,3\n", "y = 'inf' is not finite"),
        ("name,x,y,z\n,1,2,3\n", "line 2: empty point name"),
        ("name,x,y,z\nA,1,2,3\nB,1,2,3\nA,4,5,6\n", "line 4: duplicate point name 'A' \\(first on line 2\\)"),
        ("name,x,y,z,sigma\nA,1,2,3,0\n", "point 'A': sigma = '0' must be positive"),
        ("name,x,y,z,sigma\nA,1,2,3,-1\n", "sigma = '-1' must be positive"),
        ("P1\rname,x,y,z\nA,1,2,3\n", "line 1: not a CSV line \\(a carriage return inside the line"),  # found by tests/test_fuzz_cli.py
        ("name,x,y,z\nA,1,2\r,3\n", "line 2: not a CSV line \\(a carriage return inside the line"),
    ],
)
def test_bad_point_files_name_file_line_and_value(tmp_path, text, match):
    p = _write(tmp_path, "bad.csv", text)
    with pytest.raises(PointFileError, match=match) as ei:
        read_points(p)
    assert str(p) in str(ei.value)
    assert isinstance(ei.value, InputError)


def test_binary_missing_and_folder_are_errors(tmp_path):
    with pytest.raises(PointFileError, match="not a CSV text file"):
        read_points(_write(tmp_path, "x.csv", b"\x89PNG\r\n\x1a\n\x00\x00", mode="wb"))
    with pytest.raises(PointFileError, match="not a CSV text file"):
        read_points(_write(tmp_path, "y.csv", b"name,x,y,z\n\xff\xfe,1,2,3\n", mode="wb"))
    with pytest.raises(PointFileError, match="cannot read"):
        read_points(tmp_path / "nope.csv")
    with pytest.raises(PointFileError, match="folder"):
        read_points(tmp_path)


@pytest.mark.parametrize("unit", ["kg", "s", "banana", "5", ""])
def test_unit_that_is_not_a_length(tmp_path, unit):
    with pytest.raises(PointFileError, match="not a unit of length"):
        read_points(_write(tmp_path, "a.csv", GOOD), unit=unit)


def test_pairing_is_by_name_not_order(tmp_path):
    nom = read_points(_write(tmp_path, "n.csv", "name,x,y,z\nA,0,0,0\nB,1000,0,0\nC,0,1000,0\nD,0,0,1000\n"))
    meas = read_points(_write(tmp_path, "m.csv", "name,x,y,z\nD,0,0,1001\nB,1001,0,0\nA,0,0,1\nC,0,1001,0\n"))
    pp = pair_points(nom, meas)
    assert pp.names == ("A", "B", "C", "D")
    assert np.allclose(pp.measured[0], [0, 0, 1e-3]) and np.allclose(pp.measured[3], [0, 0, 1.001])


def test_names_in_one_file_only_are_listed_and_allowed_on_request(tmp_path):
    nom = read_points(_write(tmp_path, "n.csv", "name,x,y,z\nA,0,0,0\nB,1000,0,0\nC,0,1000,0\nD,0,0,1000\nE,1,1,1\n"))
    meas = read_points(_write(tmp_path, "m.csv", "name,x,y,z\nA,0,0,0\nB,1000,0,0\nC,0,1000,0\nD,0,0,1000\nX,5,5,5\n"))
    with pytest.raises(PointFileError, match=r"n.csv only: E; .*m.csv only: X.*--allow-missing") as ei:
        pair_points(nom, meas)
    assert "4 common points" in str(ei.value)
    pp = pair_points(nom, meas, allow_missing=True)
    assert pp.names == ("A", "B", "C", "D") and pp.nominal_only == ("E",) and pp.measured_only == ("X",)


def test_too_few_common_points_and_collinear_points(tmp_path):
    nom = read_points(_write(tmp_path, "n.csv", "name,x,y,z\nA,0,0,0\nB,1000,0,0\nC,0,1000,0\n"))
    meas = read_points(_write(tmp_path, "m.csv", "name,x,y,z\nA,0,0,0\nB,1000,0,0\nZ,0,1000,0\n"))
    with pytest.raises(PointFileError, match="only 2 common point names \\(A, B\\); a rigid fit needs at least 3"):
        pair_points(nom, meas, allow_missing=True)
    line = read_points(_write(tmp_path, "l.csv", "name,x,y,z\nA,0,0,0\nB,1000,0,0\nC,2000,0,0\nD,3000,0,0\n"))
    with pytest.raises(PointFileError, match="are collinear"):
        pair_points(line, line)
    near = read_points(_write(tmp_path, "k.csv", "name,x,y,z\nA,0,0,0\nB,1000,0.1,0\nC,2000,0,0\nD,3000,0,0\n"))
    with pytest.raises(PointFileError, match=r"nearly collinear \(condition number [0-9.e+]+ > 1e\+03\)"):
        pair_points(near, near)


def test_joint_rows_with_and_without_header(tmp_path):
    names = ("P1", "P2", "P3")
    raw = _write(tmp_path, "j.csv", "1,2,3,4,5,6,7,8,9\n# comment\n10,20,30,40,50,60,70,80,90\n")
    jr = read_joint_rows(raw, names)
    assert jr.joint.shape == (2, 3, 3) and jr.t is None and jr.lines == (1, 3)
    assert np.allclose(jr.joint[1, 2], [0.07, 0.08, 0.09])
    # simulate's trajectory.csv layout: t, posture, then P1_x_q, ... in SI
    head = "t,px,py,pz,phi,theta,psi," + ",".join(f"{n}_{a}_{k}" for n in names for a in "xyz" for k in ("q", "s"))
    row = "0.5,0,0,0,0,0,0," + ",".join(str(i) for i in range(18))
    jr = read_joint_rows(_write(tmp_path, "t.csv", head + "\n" + row + "\n"), names, unit="m")
    assert jr.t.tolist() == [0.5] and np.allclose(jr.joint[0, 0], [0, 2, 4])
    with pytest.raises(PointFileError, match="lacks the joint columns P3_x, P3_y, P3_z"):
        read_joint_rows(_write(tmp_path, "h.csv", "t,P1_x,P1_y,P1_z,P2_x,P2_y,P2_z\n0,1,2,3,4,5,6\n"), names)
    with pytest.raises(PointFileError, match="line 1: 8 values, expected 9 \\(3 x 3 positioners\\)"):
        read_joint_rows(_write(tmp_path, "s.csv", "1,2,3,4,5,6,7,8\n"), names)
    with pytest.raises(PointFileError, match="line 2: P2_y = 'nan' is not finite"):
        read_joint_rows(_write(tmp_path, "n.csv", "P1_x,P1_y,P1_z,P2_x,P2_y,P2_z,P3_x,P3_y,P3_z\n1,2,3,4,nan,6,7,8,9\n"), names)
    with pytest.raises(PointFileError, match="empty joint file"):
        read_joint_rows(_write(tmp_path, "e.csv", ""), names)
    with pytest.raises(PointFileError, match="line 2: t = 'nan' is not finite"):
        read_joint_rows(_write(tmp_path, "tn.csv", "t,P1_x,P1_y,P1_z,P2_x,P2_y,P2_z,P3_x,P3_y,P3_z\nnan,1,2,3,4,5,6,7,8,9\n"), names)
