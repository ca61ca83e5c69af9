"""Unit conversion at the file boundary: pint's dimensionless radian must not let a
frequency pass for an angular speed (50 Hz is not 50 rad/s)."""
import math

import pytest

from wingalign.model.units import UnitError, to_si


@pytest.mark.parametrize(
    "text, kind, si",
    [
        ("3000 rpm", "angular_speed", 3000 * 2 * math.pi / 60),
        ("314 rad/s", "angular_speed", 314.0),
        ("90 deg/s", "angular_speed", math.pi / 2),
        ("0.5 deg", "angle", 0.5 * math.pi / 180),
        ("1200 mm", "length", 1.2),
        ("5e-5 kg*mm^2", "inertia", 5e-11),
        ("100 Hz", "frequency", 100.0),
    ],
)
def test_converts_to_si(text, kind, si):
    assert to_si(text, kind) == pytest.approx(si, rel=1e-12)


@pytest.mark.parametrize("text, kind", [("50 Hz", "angular_speed"), ("3 1/s", "angular_speed"), ("5 mm", "angle"), ("5 kg", "length"), ("nan mm", "length"), ("inf s", "time")])
def test_rejects_wrong_kind_or_angle_free_units(text, kind):
    with pytest.raises(UnitError, match=repr(text).replace("*", r"\*")):
        to_si(text, kind)


def test_known_units_equal_pint_to_the_last_bit():
    """The table of common units (read without pint) against pint's own conversion:
    the same float for plain, signed, exponent and many random magnitudes."""
    import random

    import pint

    from wingalign.model.units import FACTORS, KINDS, _known

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    rnd = random.Random(5)
    numbers = ["0", "1", "-3", "+2.5", "1200", ".5", "5.", "1e-6", "2E3", "-0.035", "1.5e3"]
    numbers += [repr(rnd.uniform(-1, 1) * 10 ** rnd.randint(-8, 8)) for _ in range(200)]
    for kind in KINDS:  # a bare number string is left to pint (dimensionless there: an angle takes it, a length not)
        for x in numbers[:11]:
            assert _known(x, kind) is None
    for kind, table in FACTORS.items():
        for unit in table:
            for x in numbers:
                text = f"{x} {unit}"
                want = float(ureg.Quantity(text).to(KINDS[kind]).magnitude)
                assert _known(text, kind) == want, (text, kind)
            if unit[0].isalpha():  # written without the space
                assert _known(f"7{unit}", kind) == float(ureg.Quantity(f"7{unit}").to(KINDS[kind]).magnitude)


@pytest.mark.parametrize("text, kind, si", [("2 ft", "length", 0.6096), ("1 kg m^2", "inertia", 1.0), ("10 kgf", "force", 98.0665),
                                            ("3 mN*m", "torque", 0.003), ("1 deg", "angle", math.pi / 180)])
def test_other_units_still_go_to_pint(text, kind, si):
    assert to_si(text, kind) == pytest.approx(si, rel=1e-12)


def test_reading_the_paper_cell_does_not_import_pint():
    import subprocess
    import sys

    code = "import sys, wingalign; wingalign.load_cell(None); print('pint' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True).stdout
    assert out.strip() == "False"


def test_angles_need_their_unit_and_take_each_common_one():
    import math

    from wingalign.model.units import UnitError, angle_value

    for text, rad in (("0.02 deg", math.radians(0.02)), ("2 mrad", 2e-3), ("35 urad", 35e-6), ("3600 arcsec", math.radians(1.0)),
                      ("0.01 rad", 0.01), ("0", 0.0), (0, 0.0), ("-0", 0.0)):
        assert angle_value(text) == pytest.approx(rad, rel=1e-13, abs=0)
    for bare in ("0.02", 0.02, "-1e-3", 1):
        with pytest.raises(UnitError, match=r"has no unit: .* deg' is .* rad, .* rad' is .* deg"):
            angle_value(bare)
    with pytest.raises(UnitError):
        angle_value("2 mm")
    with pytest.raises(UnitError, match="not finite"):
        angle_value("nan")


def test_station_angle_fields_are_degrees_or_refused_naming_the_field():
    from fastapi import HTTPException

    from wingalign.station.actions import angle_field

    assert angle_field("phi", "36 arcsec") == pytest.approx(0.01, rel=1e-13)
    assert angle_field("phi", "") is None and angle_field("phi", "0") == 0.0
    with pytest.raises(HTTPException) as ei:
        angle_field("psi", "0.5")
    assert ei.value.status_code == 422 and ei.value.detail[0]["loc"] == ["body", "psi"]
    with pytest.raises(HTTPException):
        angle_field("angle_tolerance", "0 deg", positive=True)
