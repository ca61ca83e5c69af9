"""The orientation people read: fixed-axis angles rx, ry, rz about the cell's axes (no
Euler-313 singularity at a level wing), in one display unit, rounded to what they mean."""
import json

import numpy as np
import pytest
from paths import REPO
from scipy.spatial.transform import Rotation
from typer.testing import CliRunner

from wingalign.cli import app
from wingalign.core.rotations import euler313_to_matrix, matrix_to_euler313, matrix_to_rxyz, rotvec_to_matrix, rxyz_to_matrix
from wingalign.metrology.fit import small_euler313
from wingalign.model.display import format_angle, format_angles

EX = REPO / "examples"


def test_rxyz_is_scipys_extrinsic_xyz_both_ways():
    r = np.random.default_rng(3).uniform(-1.2, 1.2, size=(50, 3))
    R = rxyz_to_matrix(r)
    assert np.abs(R - Rotation.from_euler("xyz", r).as_matrix()).max() < 1e-15
    assert np.abs(matrix_to_rxyz(R) - r).max() < 1e-13
    assert np.abs(matrix_to_rxyz(R) - Rotation.from_matrix(R).as_euler("xyz")).max() < 1e-12


def test_a_tiny_rotation_of_a_level_wing_reads_as_tiny():
    R = rotvec_to_matrix(np.array([1e-5, 1e-5, 0.0]))  # 10 urad about the cell's x and y axes
    r = matrix_to_rxyz(R)
    assert np.abs(r - [1e-5, 1e-5, 0.0]).max() < 1e-9
    phi, theta, psi = small_euler313(R)  # the paper's angles: phi, psi tens of degrees at theta ~ 0
    assert abs(np.degrees(phi)) > 10 and abs(phi + psi) < 1e-9
    assert np.abs(euler313_to_matrix(matrix_to_euler313(R)) - R).max() < 1e-12


def test_measure_shows_rx_ry_rz_and_its_json_has_rxyz(tmp_path):
    nom = (EX / "wing-nominal.csv").read_text().splitlines()
    P = np.array([[float(v) for v in ln.split(",")[1:]] for ln in nom[2:]])
    Q = P @ rotvec_to_matrix(np.array([2e-5, -1e-5, 0.0])).T
    meas = tmp_path / "m.csv"
    meas.write_text("name,x,y,z\n" + "".join(f"ERS{i + 1},{q[0]:.17g},{q[1]:.17g},{q[2]:.17g}\n" for i, q in enumerate(Q)))
    r = CliRunner().invoke(app, ["measure", str(EX / "wing-nominal.csv"), str(meas)])
    assert r.exit_code == 0, r.output
    assert "rx 0.00115, ry -0.00057, rz 0.00000 deg" in r.stdout  # 20 urad, -10 urad
    assert "e-1" not in r.stdout  # no -6.9e-17 anywhere
    d = json.loads(CliRunner().invoke(app, ["measure", str(EX / "wing-nominal.csv"), str(meas), "--json"]).stdout)
    assert np.abs(np.array(d["rxyz"]) - [2e-5, -1e-5, 0.0]).max() < 1e-9  # rad, SI


def test_one_angle_display_setting(monkeypatch):
    assert format_angle(np.radians(0.5)) == "0.50000 deg"
    assert format_angle(-1e-17) == "0.00000 deg"  # never -0.00000
    monkeypatch.setenv("WINGALIGN_ANGLE_UNIT", "arcsec")
    assert format_angles([np.radians(1 / 3600), 0, 0]) == "rx 1.00, ry 0.00, rz 0.00 arcsec"
    monkeypatch.setenv("WINGALIGN_ANGLE_UNIT", "grad")
    with pytest.raises(ValueError, match="WINGALIGN_ANGLE_UNIT='grad'"):
        format_angle(1.0)
