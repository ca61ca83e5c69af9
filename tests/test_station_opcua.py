"""The station driving a real OPC UA controller: a ``wingalign controller`` process on
loopback (its virtual cell behind asyncua), a real SQLite records file, FastAPI's
TestClient for the people. A real cell has no virtual tracker: after the move the session
waits for the tracker's new file to be uploaded, which is fitted and judged.
"""
from __future__ import annotations

import numpy as np
import pytest
from controller_proc import LIMITS, ControllerProc
from station_kit import CELLS, EXAMPLES, client, log_in, make_records

import wingalign
from wingalign.core.rotations import euler313_to_matrix
from wingalign.metrology.pointfile import read_points
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

FORM = {"cell": "paper-2009-limits", "x": "0", "y": "0", "z": "0", "phi": "0", "theta": "0", "psi": "0", "tolerance": "0.2"}


def _measured_at(posture) -> tuple[str, bytes]:
    """The example wing's points seen by an exact tracker with the wing at ``posture``
    (x, y, z m, Euler 313 rad): a point file in {F}, mm."""
    nom = read_points(EXAMPLES / "wing-nominal.csv", "mm")
    xyz = nom.xyz @ euler313_to_matrix(np.asarray(posture[3:])).T + np.asarray(posture[:3])
    rows = ["name,x,y,z"] + [f"{n},{x * 1e3:.6f},{y * 1e3:.6f},{z * 1e3:.6f}" for n, (x, y, z) in zip(nom.names, xyz)]
    return "tracker.csv", ("\n".join(rows) + "\n").encode()


@pytest.fixture
def opcua_station(tmp_path):
    ctl = ControllerProc(tmp_path, "--speed", 20, "--watchdog", 2.0, cell=LIMITS)
    records = make_records(tmp_path)
    app = create_app(records, StationSettings(cells=CELLS, controller=ctl.endpoint, deadman=60.0, start_grace=60.0))
    try:
        yield app, ctl
    finally:
        app.state.station.moves.shutdown()
        records.close()
        ctl.close()


def test_a_session_over_opc_ua_moves_then_waits_for_the_new_measurement(opcua_station):
    app, ctl = opcua_station
    start = np.asarray(wingalign.load_cell(LIMITS).move.start, dtype=float)  # where the controller's wing is
    eng, op, view = client(app), client(app), client(app)
    eng_csrf, op_csrf, view_csrf = log_in(eng, "engineer"), log_in(op, "operator"), log_in(view, "viewer")
    files = {"nominal": ("wing-nominal.csv", (EXAMPLES / "wing-nominal.csv").read_bytes()), "measured": _measured_at(start)}
    r = eng.post("/api/sessions", headers={"X-CSRF-Token": eng_csrf}, data=FORM, files=files)
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert r.json()["state"] == "awaiting_approval"
    assert eng.post(f"/api/sessions/{sid}/approve", headers={"X-CSRF-Token": eng_csrf}).status_code == 200
    r = op.post(f"/api/sessions/{sid}/execute", headers={"X-CSRF-Token": op_csrf})
    assert r.status_code == 202, r.text
    job = app.state.station.moves.get(sid)
    assert job.done.wait(180), "the move over OPC UA did not end"
    assert job.error is None, getattr(job, "traceback", job.error)

    d = op.get(f"/api/sessions/{sid}").json()
    ex = d["execution"]
    assert ex["completed"] is True and ex["controller"] == ctl.endpoint, ex
    assert d["state"] == "awaiting_measurement" and d["outcome"] not in ("stopped", "in_tolerance"), d["state"]
    # nobody may measure but the people at the cell; a bad file names its field; nothing changes
    target = np.zeros(6)
    up = {"measured": _measured_at(target)}
    assert view.post(f"/api/sessions/{sid}/measure", headers={"X-CSRF-Token": view_csrf}, files=up).status_code == 403
    bad = op.post(f"/api/sessions/{sid}/measure", headers={"X-CSRF-Token": op_csrf},
                  files={"measured": ("x.csv", b"name,x,y,z\nERS1,1,2\n")})
    assert bad.status_code == 422 and "measured" in bad.text, bad.text
    assert op.get(f"/api/sessions/{sid}").json()["state"] == "awaiting_measurement"
    # the wing measured at the target: in tolerance, the session ends so
    r = op.post(f"/api/sessions/{sid}/measure", headers={"X-CSRF-Token": op_csrf}, files=up, data={"unit": "mm"})
    assert r.status_code == 200, r.text
    assert r.json()["state"] == "in_tolerance"
    read = r.json()["files"]  # how each upload was read: the nominal, the first measurement, this one
    assert [f["what"] for f in read] == ["nominal", "measured (iteration 0)", "measured (iteration 1)"], read
    assert read[2]["file"] == up["measured"][0] and read[2]["read"].startswith("CSV, mm") and "8 points" in read[2]["read"]
    assert f"{read[2]['file']}</span>: {read[2]['read']}" in op.get(f"/sessions/{sid}").text
    d = op.get(f"/api/sessions/{sid}").json()
    assert d["outcome"] == "in_tolerance" and [it["number"] for it in d["iterations"]] == [0, 1]
    assert d["iterations"][1]["fit"]["deviation_max"] < 1e-6
    assert op.post(f"/api/sessions/{sid}/measure", headers={"X-CSRF-Token": op_csrf}, files=up).status_code == 409
    kinds = [(e["kind"], e["actor"]) for e in d["events"]]
    assert ("measure", "operator") in kinds and ("execute", "operator") in kinds


def test_a_second_measurement_off_target_plans_the_next_correction(opcua_station):
    app, _ = opcua_station
    start = np.asarray(wingalign.load_cell(LIMITS).move.start, dtype=float)
    eng, op = client(app), client(app)
    eng_csrf, op_csrf = log_in(eng, "engineer"), log_in(op, "operator")
    files = {"nominal": ("wing-nominal.csv", (EXAMPLES / "wing-nominal.csv").read_bytes()), "measured": _measured_at(start)}
    sid = eng.post("/api/sessions", headers={"X-CSRF-Token": eng_csrf}, data=FORM, files=files).json()["id"]
    eng.post(f"/api/sessions/{sid}/approve", headers={"X-CSRF-Token": eng_csrf})
    op.post(f"/api/sessions/{sid}/execute", headers={"X-CSRF-Token": op_csrf})
    job = app.state.station.moves.get(sid)
    assert job.done.wait(180) and job.error is None, getattr(job, "traceback", job.error)
    off = np.array([2e-3, -1e-3, 0.5e-3, 0.0, 0.0, 1e-3])  # the wing 2 mm and 0.06 deg from the target
    r = op.post(f"/api/sessions/{sid}/measure", headers={"X-CSRF-Token": op_csrf}, files={"measured": _measured_at(off)})
    assert r.status_code == 200, r.text
    d = op.get(f"/api/sessions/{sid}").json()
    assert d["state"] == "awaiting_approval" and [it["number"] for it in d["iterations"]] == [0, 1]
    assert d["iterations"][1]["fit"]["deviation_max"] > 1e-3 and d["iterations"][1]["plan"]["verdict"] == "go"


def test_a_real_cell_asks_for_another_upload_when_the_rule_says_measure_again(opcua_station):
    """The measure-or-move rule on a real cell (issue 20): nothing moves and the station
    waits for another upload, the page saying the rule's words; the next correction is
    planned from the averaged estimate; a wing shown at 0.95 but not yet 0.99 is confirmed
    by another measurement before the session ends in tolerance."""
    import html

    from station_kit import OFF, files_at, points_at

    app, _ = opcua_station
    eng, op = client(app), client(app)
    eng_csrf, op_csrf = log_in(eng, "engineer"), log_in(op, "operator")
    form = {**FORM, "tolerance": "0.02"}
    r = eng.post("/api/sessions", headers={"X-CSRF-Token": eng_csrf}, data=form, files=files_at(OFF))
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert r.json()["state"] == "awaiting_measurement"
    d = op.get(f"/api/sessions/{sid}").json()
    assert d["execution"] is None and d["plan"] is None and [it["number"] for it in d["iterations"]] == [0, 1]
    page = html.unescape(op.get(f"/sessions/{sid}").text)
    words = "Measure again: 2 of 6 to average (9 measurements left)"
    assert f'id="next-step">Next: {words}.' in page and words in page.split('id="rule-step"')[1].split("</p>")[0]
    assert 'id="measure-form"' in page
    r = op.post(f"/api/sessions/{sid}/measure", headers={"X-CSRF-Token": op_csrf}, files={"measured": points_at(OFF)},
                data={"unit": "mm"})
    assert r.status_code == 200, r.text
    d = op.get(f"/api/sessions/{sid}").json()
    assert d["state"] == "awaiting_approval" and [it["number"] for it in d["iterations"]] == [0, 1]
    assert d["iterations"][0]["step"] == "measure: average" and d["iterations"][0]["plan"] is None
    plan = d["iterations"][1]["plan"]
    assert plan["verdict"] == "go" and plan["start"][:3] == pytest.approx(list(OFF[:3]), abs=1e-9)
    assert 'id="rule-step"' in op.get(f"/sessions/{sid}").text  # "Move: ...", while it waits for approval
    assert eng.post(f"/api/sessions/{sid}/end", headers={"X-CSRF-Token": eng_csrf}).status_code == 200  # the cell freed

    # 0.05 mm, the wing on target: shown at 0.966 by one measurement (>= 0.95, < the stop level 0.99): confirm first
    r = eng.post("/api/sessions", headers={"X-CSRF-Token": eng_csrf}, data={**FORM, "tolerance": "0.05"},
                 files=files_at(np.zeros(6)))
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert r.json()["state"] == "awaiting_measurement"
    page = html.unescape(op.get(f"/sessions/{sid}").text)
    assert 'id="answer-headline">In tolerance, to be confirmed' in page
    assert "Next: Measure again: 2 of 2 to confirm (9 measurements left)." in page
    r = op.post(f"/api/sessions/{sid}/measure", headers={"X-CSRF-Token": op_csrf}, files={"measured": points_at(np.zeros(6))},
                data={"unit": "mm"})
    assert r.status_code == 200 and r.json()["state"] == "in_tolerance", r.text
    d = op.get(f"/api/sessions/{sid}").json()
    assert d["outcome"] == "in_tolerance" and d["iterations"][-1]["fit"]["confidence"] >= 0.99
