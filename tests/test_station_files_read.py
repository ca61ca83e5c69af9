"""The station says how each uploaded point file was read ("SA ASCII export (tab-separated),
mm ('units:' comment, line 2), 8 points, ..."), in the create answer and on the session's
page, from the records (so after a reload, in another server process too), escaped.

FastAPI's TestClient over the real app, a real SQLite records file, the virtual cell."""
from __future__ import annotations

from pathlib import Path

import pytest
from markupsafe import escape

from station_kit import CELLS, client, log_in, make_records
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

DATA = Path(__file__).parent / "data" / "pointfiles"
FORM = {"cell": "paper-2009-limits", "x": "0", "y": "0", "z": "0", "phi": "0", "theta": "0", "psi": "0", "tolerance": "0.2"}
NOMINAL_READ = "SA ASCII export (tab-separated, no header), mm ('units:' comment, line 2), 8 points"
MEASURED_READ = ("SA ASCII export (tab-separated), mm ('units:' comment, line 2), 8 points, 2 columns ignored "
                 "(Tolerance, Time Stamp), sigma from 'Uncertainty' (read as 1-sigma), part temperature 20 degC")


@pytest.fixture
def records(tmp_path):
    r = make_records(tmp_path)
    yield r
    r.close()


def _app(records):
    return create_app(records, StationSettings(cells=CELLS, speed=50.0, deadman=30.0, start_grace=30.0))


def _create(app, files):
    c = client(app)
    csrf = log_in(c, "engineer")
    return c, c.post("/api/sessions", headers={"X-CSRF-Token": csrf}, data=FORM, files=files)


def test_the_create_answer_and_the_page_say_how_each_file_was_read_also_after_a_reload(records):
    assert (DATA / "nominal-sa.txt").read_text().startswith("//")  # the fixture's layouts are SA's
    files = {"nominal": ("nominal-sa.txt", (DATA / "nominal-sa.txt").read_bytes()),
             "measured": ("sa-ascii-options.txt", (DATA / "sa-ascii-options.txt").read_bytes())}
    app = _app(records)
    try:
        c, r = _create(app, files)
        assert r.status_code == 201, r.text
        sid = r.json()["id"]
        assert r.json()["files"] == [{"what": "nominal", "file": "nominal-sa.txt", "read": NOMINAL_READ},
                                     {"what": "measured (iteration 0)", "file": "sa-ascii-options.txt", "read": MEASURED_READ}]
    finally:
        app.state.station.moves.shutdown()
    again = _app(records)  # a new server on the same records: what the page shows comes from them
    try:
        c = client(again)
        log_in(c, "viewer")
        page = c.get(f"/sessions/{sid}").text
        assert f"nominal-sa.txt</span>: {escape(NOMINAL_READ)}" in page
        assert f"sa-ascii-options.txt</span>: {escape(MEASURED_READ)}" in page
        assert c.get(f"/api/sessions/{sid}").json()["files"][1]["read"] == MEASURED_READ
    finally:
        again.state.station.moves.shutdown()


def test_a_hostile_file_name_and_column_name_are_escaped(records):
    evil = "<img src=x onerror=alert(1)>"
    nominal = (Path(__file__).parents[1] / "examples" / "wing-nominal.csv").read_text()
    measured = (Path(__file__).parents[1] / "examples" / "wing-measured.csv").read_text().splitlines()
    head = next(i for i, ln in enumerate(measured) if not ln.startswith("#"))
    measured[head] += f",{evil}"
    measured[head + 1:] = [ln + ",1" if ln.strip() and not ln.startswith("#") else ln for ln in measured[head + 1:]]
    files = {"nominal": ("../<b>nominal</b>.csv", nominal.encode()), "measured": (f"{evil}.csv", ("\n".join(measured) + "\n").encode())}
    app = _app(records)
    try:
        c, r = _create(app, files)
        assert r.status_code == 201, r.text
        sid = r.json()["id"]
        read = r.json()["files"][1]["read"]
        assert f"1 column ignored ({evil})" in read  # kept as data
        page = c.get(f"/sessions/{sid}").text
        assert evil not in page and "<b>nominal" not in page
        assert str(escape(f"1 column ignored ({evil})")) in page
    finally:
        app.state.station.moves.shutdown()
