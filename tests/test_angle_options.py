"""Every option that takes an angle (or a posture with angles) carries the angle's unit:
a bare non-zero angle is refused (exit 2, nothing written) showing both readings, an
angle with its unit is taken. One home for the rule: model.units.angle_value."""
import math
import re

import numpy as np
import pytest
from paths import PAPER_CELL, REPO
from typer.testing import CliRunner

from wingalign.cli import app

NOM, MEAS = REPO / "examples" / "wing-nominal.csv", REPO / "examples" / "wing-measured.csv"
BOTH = ("has no unit", "deg' is", "rad' is")  # the refusal shows both readings
ALIGN = ["align", PAPER_CELL, "--nominal", NOM]


def _refused(args, tmp_path, *needles):
    r = CliRunner().invoke(app, [str(a) for a in args])
    assert r.exit_code == 2, (args, r.output)
    text = " ".join(r.output.split())
    assert "Traceback" not in r.output
    for n in BOTH + needles:
        assert n in text, (n, text)
    assert not any(tmp_path.iterdir()), list(tmp_path.iterdir())  # nothing written


@pytest.mark.parametrize("extra, option", [
    (["--target-posture", "0,0,0,0.02,0,0"], "--target-posture phi"),
    (["--sim-start-posture", "0,0,0,0,0.02,0"], "--target-posture theta"),
    (["--sim-errors", "0.2 mm, 0.002"], "--sim-errors angle"),
    (["--tolerance", "0.1 mm, 0.01"], "--tolerance angle"),
    (["--move-sigma", "3 um, 3e-6, 0.2 %"], "--move-sigma angle"),
    (["--lock", "theta=-0.022"], "--lock theta"),
])
def test_align_options_refuse_a_bare_angle(tmp_path, extra, option):
    _refused(ALIGN + ["--db", tmp_path / "s.db"] + extra, tmp_path, option)


def test_measure_plan_calibrate_and_controller_refuse_a_bare_angle(tmp_path):
    _refused(["measure", NOM, MEAS, "--lock", "z=-35,theta=-0.022"], tmp_path, "--lock theta")
    _refused(["plan", "--measured", NOM, MEAS, "--target-posture", "0,0,0,0,0,1", "-o", tmp_path / "p"], tmp_path, "--target-posture psi")
    _refused(["calibrate", PAPER_CELL, "--plan", "--span", "200mm", "--tilt", "0.03", "-o", tmp_path / "c.csv"], tmp_path, "--tilt")
    _refused(["controller", PAPER_CELL, "--errors", "0.2mm,0.002", "--endpoint", "opc.tcp://127.0.0.1:0"], tmp_path, "--errors")
    _refused(["controller", PAPER_CELL, "--start-posture", "0,0,0,0,0.5,0", "--endpoint", "opc.tcp://127.0.0.1:0"], tmp_path,
             "--start-posture theta")


def test_the_cli_parsers_take_an_angle_with_its_unit():
    from wingalign.cli.align import parse_errors, parse_move_sigma, parse_six, parse_tolerance
    from wingalign.cli.calibrate import _angle
    from wingalign.cli.runs import parse_lock, parse_posture
    from wingalign.virtual.geometry import parse_calibration_errors

    U = parse_posture("1,2,3,0.02 deg,2 mrad,36 arcsec")
    assert np.allclose(U, [1e-3, 2e-3, 3e-3, math.radians(0.02), 2e-3, math.radians(0.01)], rtol=1e-13, atol=0)
    assert parse_errors("0.2 mm, 0.002 deg", "mm")[1] == pytest.approx(math.radians(0.002), rel=1e-13)
    assert parse_tolerance("0.1 mm, 50 urad", "mm", 0.95).angle == pytest.approx(50e-6, rel=1e-13)
    assert parse_move_sigma("3 um, 3 urad, 0.2 %", "mm").angle == pytest.approx(3e-6, rel=1e-13)
    assert parse_lock("z=0,theta=-0.022 rad") == {"z": 0.0, "theta": -0.022}
    assert parse_lock("theta=0") == {"theta": 0.0}  # zero needs no unit
    assert np.allclose(parse_six("1 mm,0,0,0.5 mrad,0,-1 arcsec", "mm", "--sim-mating-error"),
                       [1e-3, 0, 0, 5e-4, 0, -math.radians(1 / 3600)], rtol=1e-13, atol=0)
    assert _angle("1.7 deg") == pytest.approx(math.radians(1.7), rel=1e-13)
    assert parse_calibration_errors("0.2mm,0.002deg").angle == pytest.approx(math.radians(0.002), rel=1e-13)


def test_the_mating_error_and_drift_refuse_a_bare_angle():
    from wingalign.cli.align import parse_six
    from wingalign.model.errors import InputError

    with pytest.raises(InputError, match=r"--sim-mating-drift = '0.5': '0.5' has no unit: .*deg' is .* rad, .*rad' is .* deg"):
        parse_six("0,0,0,0.5,0,0", "mm", "--sim-mating-drift")


def test_study_file_angles_and_sweeps_carry_their_unit(tmp_path):
    from wingalign.study.spec import StudyFileError, parse_spec, parse_sweep

    spec = parse_spec({"calibration": {"angle": "0.1 mrad"}, "start": {"half_range": ["2 mm", "2 mm", "1 mm", "1 mrad", "0", "0.01 deg"]}})
    assert spec.angle == pytest.approx(1e-4, rel=1e-13)
    assert spec.start_half_range[3:] == pytest.approx((1e-3, 0.0, math.radians(0.01)), rel=1e-13)
    for data, key in (({"calibration": {"angle": 1e-4}}, "calibration.angle"),
                      ({"start": {"half_range": ["2 mm", "2 mm", "1 mm", "1 mrad", 0.001, "1 mrad"]}}, "start.half_range[4]")):
        with pytest.raises(StudyFileError, match=re.escape(key) + r" = .*has no unit.*deg' is .* rad"):
            parse_spec(data)
    assert parse_sweep("calibration.angle=0.1 mrad,0.2 mrad")[1] == pytest.approx([1e-4, 2e-4], rel=1e-13)
    with pytest.raises(StudyFileError, match="has no unit"):
        parse_sweep("calibration.angle=0.0001,0.0002")
