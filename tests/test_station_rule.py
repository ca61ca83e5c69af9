"""The station follows the measure-or-move rule of ``wingalign align`` (issue 20, item 7):
the session's posture estimate across its measurements, measure again when what is left
is within the noise (the virtual cell measures again itself; a real cell waits for
another upload, the page saying the rule's words), the move planned from the averaged
estimate, the tolerance floor refused on the form before anything is recorded.

FastAPI's TestClient over the real app, a real SQLite records file, the virtual cell
(the real-cell case, over OPC UA, is in tests/test_station_opcua.py).
"""
from __future__ import annotations

import html

import numpy as np
import pytest

from station_kit import CELLS, OFF, client, files_at, log_in, make_records
from wingalign.core.rotations import euler313_to_matrix
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

FORM = {"cell": "paper-2009-limits", "x": "0", "y": "0", "z": "0", "phi": "0", "theta": "0", "psi": "0"}
@pytest.fixture
def records(tmp_path):
    r = make_records(tmp_path)
    yield r
    r.close()


@pytest.fixture
def station(records):
    app = create_app(records, StationSettings(cells=CELLS, speed=50.0, deadman=30.0, start_grace=30.0))
    yield app
    app.state.station.moves.shutdown()


def _eng(app):
    c = client(app)
    return c, log_in(c, "engineer")


def _fits(records, sid):
    """[(iteration number, its step, the single fit's posture (6,), the estimate's record)] of a session."""
    from wingalign.session import models as m

    with records.session() as s:
        row = s.get(m.Session, sid)
        return [(it.number, it.step, np.asarray(f.posture, dtype=float), dict(f.detail["estimate"]))
                for it in row.iterations for f in it.fits]


def test_a_virtual_session_within_the_noise_measures_again_and_moves_from_the_average(station, records):
    c, csrf = _eng(station)
    r = c.post("/api/sessions", headers={"X-CSRF-Token": csrf}, data={**FORM, "tolerance": "0.02"}, files=files_at(OFF))
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    d = c.get(f"/api/sessions/{sid}").json()
    fits = _fits(records, sid)
    # the upload alone was within the noise: the station measured again itself (its virtual tracker)
    assert len(fits) >= 2, fits
    assert fits[0][1] == "measure: average" and fits[0][3]["reason"] == "first"
    assert fits[1][3]["reason"] == "to average"
    assert [it["number"] for it in d["iterations"]] == list(range(len(fits)))
    with records.session() as s:  # a measurement again begins where the axes are, read from the controller
        from wingalign.session import models as m

        befores = [it.joint_before for it in sorted(s.get(m.Session, sid).iterations, key=lambda it: it.number)]
    assert befores[0] is None and all(b is not None and len(b) == 9 for b in befores[1:]), befores
    assert d["state"] == "awaiting_approval", (d["state"], d["stop_reason"])
    # the move is planned from the estimate of every measurement before it, not from the last reading
    n, _, single, est = fits[-1]
    assert est["made_of"] == [f"measurement {k + 1}" for k in range(len(fits))] and est["still"] == len(fits)
    plan = d["iterations"][-1]["plan"]
    assert plan is not None and plan["verdict"] == "go"
    start = np.asarray(plan["start"], dtype=float)
    assert start[:3] == pytest.approx(np.asarray(est["mean"][:3]), abs=1e-9)  # target 0: the posture is the mean
    # the averaged estimate is the information-weighted mean of the single fits (a still wing):
    # m = (sum C_i^-1)^-1 sum C_i^-1 z_i, from the recorded fits' own postures and covariances
    from wingalign.session import models as m

    from scipy.spatial.transform import Rotation

    with records.session() as s:
        rows = [f for it in s.get(m.Session, sid).iterations for f in it.fits]
        Ci = [np.linalg.inv(np.asarray(f.covariance, dtype=float)) for f in rows]  # order x, y, z, rx, ry, rz
        z = [np.r_[np.asarray(f.posture[:3], dtype=float),
                   Rotation.from_matrix(euler313_to_matrix(np.asarray(f.posture[3:], dtype=float))).as_rotvec()] for f in rows]
    mean = np.linalg.solve(sum(Ci), sum(C @ zi for C, zi in zip(Ci, z)))
    assert start[:3] == pytest.approx(mean[:3], abs=1e-8)
    assert np.linalg.norm(start[:3] - single[:3]) > 0.5e-6, "the plan starts from the last reading alone"
    # every measurement's reason, and the rule's step, recorded as the command line records them
    steps = [e["detail"] for e in d["events"] if e["kind"] == "next_step"][::-1]
    assert [s["action"] for s in steps] == ["measure"] * (len(fits) - 1) + ["move"]
    assert steps[0]["words"].startswith("measure again: 2 of ") and "to average" in steps[0]["words"]
    page = c.get(f"/sessions/{sid}").text
    assert 'id="rule-step"' in page and "Move: correct the estimated" in page


def test_the_tolerance_floor_is_refused_on_the_form_before_anything_is_recorded(station):
    c, csrf = _eng(station)
    r = c.post("/api/sessions", headers={"X-CSRF-Token": csrf}, data={**FORM, "tolerance": "0.01"}, files=files_at(OFF))
    assert r.status_code == 422, r.text
    detail = r.json()["detail"]
    assert [e["loc"][-1] for e in detail] == ["tolerance"]
    msg = detail[0]["msg"]
    assert "a tolerance of 0.01 mm cannot be shown at 0.95 confidence" in msg and "10 measurements show at best 0.015" in msg
    assert "more or more widely spread points" in msg
    # the web form: the words beside the tolerance field, the typed values kept, nothing recorded
    page = c.get("/sessions/new")
    token = page.text.split('name="csrf" value="')[1].split('"')[0]
    r = c.post("/sessions/new", data={**FORM, "tolerance": "0.01", "csrf": token}, files=files_at(OFF), follow_redirects=False)
    assert r.status_code == 422, r.status_code
    err = r.text.split('id="error-tolerance"')[1].split("</span>")[0]
    assert "cannot be shown at 0.95 confidence" in html.unescape(err)
    assert c.get("/api/sessions").json() == []
    # just above the floor it is not refused (it needs more measurements: the rule says how many)
    r = c.post("/api/sessions", headers={"X-CSRF-Token": csrf}, data={**FORM, "tolerance": "0.016"}, files=files_at(OFF))
    assert r.status_code == 201, r.text


def test_a_measurement_budget_ends_the_session_with_the_reason_in_words(records):
    app = create_app(records, StationSettings(cells=CELLS, speed=50.0, deadman=30.0, start_grace=30.0, max_measurements=1))
    try:
        c, csrf = _eng(app)
        # 0.05 mm: shown at 0.95 by one measurement at best, yet this one is within the noise, not shown in
        r = c.post("/api/sessions", headers={"X-CSRF-Token": csrf}, data={**FORM, "tolerance": "0.05"},
                   files=files_at(np.array([20e-6, 0, 0, 0, 0, 0])))
        assert r.status_code == 201, r.text
        d = c.get(f"/api/sessions/{r.json()['id']}").json()
        assert d["outcome"] == "not_reached" and [it["number"] for it in d["iterations"]] == [0]
        assert "with 1 measurements (--max-measurements 1)" in d["stop_reason"]
        page = c.get(f"/sessions/{d['id']}").text
        assert "Not reached: not in tolerance with 1 measurements" in html.unescape(page)
    finally:
        app.state.station.moves.shutdown()
