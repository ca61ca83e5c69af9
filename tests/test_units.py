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
