"""The measuring conditions of a tracker folder's file (``# station: ...``, temperature,
pressure, instrument) are read by the one point-file reader, decimal commas and comment
marks included, and a condition the file states but that cannot be read refuses the file
(naming the line and the value) instead of being dropped from the record."""
import threading
import time

import pytest

from wingalign.metrology.pointfile import read_points
from wingalign.session.tracker import FolderSource, RefusedFile, conditions

POINTS_SEMI = """// SpatialAnalyzer export
// Units: mm
// Instrument: AT960 #1234
// Station: 0,5; -6000,25; 1500
// Temperature: 20,5 degC
// Pressure: 1013,2 hPa
name;x;y;z
P1;1000,0;0,0;0,0
P2;0,0;1000,0;0,0
P3;0,0;0,0;1000,0
"""

POINTS_COMMA = """# instrument: tracker B
# station: 100, -6000, 1500
# temperature: 21.0
# pressure: 101000
name,x,y,z
P1,1000,0,0
P2,0,1000,0
P3,0,0,1000
"""


def test_conditions_with_decimal_commas_and_units(tmp_path):
    p = tmp_path / "semi.txt"
    p.write_text(POINTS_SEMI)
    c = conditions(p, "mm")
    assert c["instrument"] == "AT960 #1234"
    assert c["station"] == pytest.approx((0.5e-3, -6.00025, 1.5), abs=1e-12)
    assert c["temperature"] == pytest.approx(20.5, abs=1e-12)
    assert c["pressure"] == pytest.approx(101320.0, rel=1e-12)
    q = tmp_path / "comma.csv"
    q.write_text(POINTS_COMMA)
    c = conditions(q, "mm")
    assert c == {"instrument": "tracker B", "station": pytest.approx((0.1, -6.0, 1.5)), "temperature": 21.0,
                 "pressure": 101000.0}
    assert len(read_points(p)) == 3 and len(read_points(q)) == 3  # the points of the same files, the same reader


@pytest.mark.parametrize("line, says", [("// Station: 0,5; -6000", "2 coordinates, not 3"),
                                        ("// Temperature: warm", "'warm'"),
                                        ("// Pressure: 1013,2 furlongs", "'1013,2 furlongs'")])
def test_a_condition_that_cannot_be_read_refuses_the_file_naming_its_line(tmp_path, line, says):
    text = POINTS_SEMI.replace({"S": "// Station: 0,5; -6000,25; 1500", "T": "// Temperature: 20,5 degC",
                                "P": "// Pressure: 1013,2 hPa"}[line[3]], line)
    p = tmp_path / "bad.txt"
    p.write_text(text)
    lineno = text.splitlines().index(line) + 1
    with pytest.raises(RefusedFile) as e:
        conditions(p, "mm")
    assert e.value.kind == "malformed" and f"line {lineno}" in str(e.value) and says in str(e.value), str(e.value)
    assert str(p) in str(e.value) and "file not used" in str(e.value)


def test_the_folder_source_records_the_conditions_and_refuses_an_unreadable_one(tmp_path):
    nominal_file = tmp_path / "nominal.csv"
    nominal_file.write_text("name,x,y,z\nP1,1000,0,0\nP2,0,1000,0\nP3,0,0,1000\n")
    nominal = read_points(nominal_file)
    folder = tmp_path / "tracker"
    folder.mkdir()
    src = FolderSource(folder, timeout=30.0, poll=0.05, settle=0.1)
    refused = []

    def write_later():
        time.sleep(0.4)
        (folder / "m1.txt").write_text(POINTS_SEMI.replace("// Temperature: 20,5 degC", "// Temperature: warm"))
        time.sleep(0.6)
        (folder / "m2.txt").write_text(POINTS_SEMI)

    t = threading.Thread(target=write_later)
    t.start()
    reading = src.measure(nominal, on_refused=lambda kind, msg, path: refused.append((kind, msg)))
    t.join()
    assert [k for k, _ in refused] == ["malformed"] and "temperature: 'warm'" in refused[0][1], refused
    assert reading.raw_name == "m2.txt" and reading.temperature == pytest.approx(20.5)
    assert reading.station == pytest.approx((0.5e-3, -6.00025, 1.5)) and reading.instrument == "AT960 #1234"


def test_a_file_written_between_the_request_and_the_first_look_is_new(tmp_path):
    """The loop arms the folder before it records the iteration that asks for a
    measurement; a file that arrives after that (a quick tracker, a script watching the
    records) is the measurement, not an old file."""
    nominal_file = tmp_path / "nominal.csv"
    nominal_file.write_text("name,x,y,z\nP1,1000,0,0\nP2,0,1000,0\nP3,0,0,1000\n")
    folder = tmp_path / "tracker"
    folder.mkdir()
    (folder / "old.csv").write_text(POINTS_COMMA)  # there before: never taken
    src = FolderSource(folder, timeout=3.0, poll=0.05, settle=0.1)
    src.arm()
    (folder / "quick.csv").write_text(POINTS_COMMA)  # before measure() first looks
    reading = src.measure(read_points(nominal_file))
    assert reading.raw_name == "quick.csv"
