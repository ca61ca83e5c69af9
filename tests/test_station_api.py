"""The station's routes against every role: the full table route x role -> status, then
the JSON API's errors (401, 403, 404, 409, 413, 422 naming the field) and the security
cases (script in point names, path traversal in file names, uploads too large).

FastAPI's TestClient over the real app, a real SQLite records file, the virtual cell.
"""
from __future__ import annotations

import html
import re
import time

import pytest

from station_kit import CELLS, EXAMPLES as EXAMPLES_DIR, ROLES, client, example_files, log_in, make_records, more_cells
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

ANON = "anonymous"
WHO = (ANON,) + ROLES
FORM = {"cell": "paper-2009-limits", "x": "0", "y": "0", "z": "0", "phi": "0", "theta": "0", "psi": "0", "tolerance": "0.2"}


@pytest.fixture
def records(tmp_path):
    r = make_records(tmp_path)
    yield r
    r.close()


def _settings(**kw):
    return StationSettings(**{"cells": CELLS, "speed": 50.0, "deadman": 30.0, "start_grace": 30.0, **kw})


@pytest.fixture
def station(records, tmp_path):
    app = create_app(records, _settings(cells=more_cells(tmp_path, *TABLE_CELLS.values())))
    yield app
    app.state.station.moves.shutdown()


def _clients(app):
    """A client per role (logged in, with its CSRF token) and one anonymous."""
    out = {ANON: (client(app), "")}
    for r in ROLES:
        c = client(app)
        out[r] = (c, log_in(c, r))
    return out


def _create(c, csrf, files=None, **form):
    files = files or example_files()
    return c.post("/api/sessions", headers={"X-CSRF-Token": csrf}, data={**FORM, **form}, files=files)


def _wait_idle(app, timeout=120.0):
    t_end = time.monotonic() + timeout
    while app.state.station.moves.running() is not None:
        assert time.monotonic() < t_end, "the move did not end"
        time.sleep(0.05)


# ---------------------------------------------------------------------------
# route x role -> status, in full
# ---------------------------------------------------------------------------

# (method, path, kind, {who: status}); the kind says what the request carries. Paths use
# {s}, {w} and {e} (sessions awaiting approval; {e} is ended), {a} (an approved session), {n} (a session
# that does not exist). Rows run in this order: state changes only by the allowed roles, after
# every forbidden role has been refused.
R = dict(zip(WHO, (401,) * 5))


def row(method, path, kind, anon, viewer, operator, engineer, admin):
    return (method, path, kind, dict(zip(WHO, (anon, viewer, operator, engineer, admin))))


TABLE = [
    row("GET", "/", "page", 303, 303, 303, 303, 303),
    row("GET", "/login", "page", 200, 200, 200, 200, 200),
    row("GET", "/sessions", "page", 303, 200, 200, 200, 200),
    row("GET", "/sessions?cell=paper-2009-limits&since=2020-01-01&until=2999-12-31", "page", 303, 200, 200, 200, 200),
    row("GET", "/sessions/{s}", "page", 303, 200, 200, 200, 200),
    row("GET", "/sessions/{n}", "page", 303, 404, 404, 404, 404),
    row("GET", "/sessions/{s}/report", "page", 303, 200, 200, 200, 200),
    row("GET", "/sessions/new", "page", 303, 403, 403, 200, 403),
    row("GET", "/users", "page", 303, 403, 403, 403, 200),
    row("GET", "/cells", "page", 303, 200, 200, 200, 200),
    row("GET", "/cells/paper-2009-limits", "page", 303, 200, 200, 200, 200),
    row("GET", "/cells/no-such-cell", "page", 303, 404, 404, 404, 404),
    row("GET", "/docs", "page", 303, 200, 200, 200, 200),
    row("GET", "/static/station.js", "page", 200, 200, 200, 200, 200),
    row("GET", "/vendor/plotly.min.js", "page", 200, 200, 200, 200, 200),
    row("GET", "/api/openapi.json", "api", 401, 200, 200, 200, 200),
    row("GET", "/api/sessions", "api", 401, 200, 200, 200, 200),
    row("GET", "/api/sessions/{s}", "api", 401, 200, 200, 200, 200),
    row("GET", "/api/sessions/{n}", "api", 401, 404, 404, 404, 404),
    row("GET", "/api/sessions/{s}/live", "api", 401, 200, 200, 200, 200),
    row("POST", "/sessions/new", "form-files", 401, 403, 403, 303, 403),
    row("POST", "/api/sessions", "api-files", 401, 403, 403, 201, 403),
    row("POST", "/sessions/{s}/approve", "form", 401, 403, 403, 303, 403),
    row("POST", "/api/sessions/{w}/approve", "api", 401, 403, 403, 200, 403),
    row("POST", "/api/sessions/{n}/approve", "api", 401, 403, 403, 404, 403),
    row("POST", "/api/sessions/{s}/approve", "api", 401, 403, 403, 409, 403),  # approved already (row above)
    row("POST", "/api/sessions/{n}/execute", "api", 401, 403, 404, 403, 403),
    row("POST", "/api/sessions/{a}/execute", "api", 401, 403, 202, 403, 403),
    row("POST", "/sessions/{s}/execute", "form", 401, 403, 409, 403, 403),  # a move is running (row above)
    row("POST", "/api/sessions/{a}/end", "api", 401, 403, 403, 409, 403),  # its move runs: STOP, not end
    row("POST", "/api/sessions/{n}/end", "api", 401, 403, 403, 404, 403),
    row("POST", "/api/sessions/{e}/end", "api", 401, 403, 403, 200, 403),
    row("POST", "/sessions/{e}/end", "form", 401, 403, 403, 409, 403),  # ended already (row above)
    row("POST", "/api/sessions/{a}/stop", "api", 401, 200, 200, 200, 200),
    row("POST", "/sessions/{a}/stop", "form", 401, 303, 303, 303, 303),
    row("POST", "/api/stop", "api", 401, 200, 200, 200, 200),
    row("POST", "/stop", "form", 401, 303, 303, 303, 303),
    row("POST", "/api/sessions/{s}/measure", "api-measure", 401, 403, 409, 409, 403),  # not awaiting a measurement
    row("POST", "/sessions/{s}/measure", "form-measure", 401, 403, 409, 409, 403),
    row("POST", "/users/add", "form-user", 401, 403, 403, 403, 303),
    row("POST", "/users/remove", "form-user", 401, 403, 403, 403, 303),
    row("POST", "/logout", "form-logout", 401, 303, 303, 303, 303),  # each role logs in again after it
    row("POST", "/api/logout", "api", 401, 204, 204, 204, 204),
]


#: the cells of the sessions the table test keeps open at once ({s} on FORM's cell)
TABLE_CELLS = {"w": "cell-w", "a": "cell-a", "e": "cell-e", "api": "cell-api", "form": "cell-form"}


def _request(c, csrf, method, path, kind, who):
    if method == "GET":
        return c.get(path, follow_redirects=False)
    if kind == "api":
        return c.post(path, headers={"X-CSRF-Token": csrf}, follow_redirects=False)
    if kind == "api-files":
        return _create(c, csrf, cell=TABLE_CELLS["api"])
    if kind == "form-files":
        return c.post(path, data={**FORM, "cell": TABLE_CELLS["form"], "csrf": csrf}, files=example_files(), follow_redirects=False)
    if kind in ("api-measure", "form-measure"):
        files = {"measured": example_files()["measured"]}
        headers = {"X-CSRF-Token": csrf} if kind == "api-measure" else {}
        data = {"unit": "mm"} if kind == "api-measure" else {"unit": "mm", "csrf": csrf}
        return c.post(path, headers=headers, data=data, files=files, follow_redirects=False)
    if kind == "form-user":
        return c.post(path, data={"csrf": csrf, "name": f"new-{who}", "role": "viewer", "password": "long-enough-1"},
                      follow_redirects=False)
    return c.post(path, data={"csrf": csrf}, follow_redirects=False)


def test_route_role_table_in_full(station):
    clients = _clients(station)
    eng, eng_csrf = clients["engineer"]
    s = _create(eng, eng_csrf).json()["id"]  # each on its own cell: a cell runs one session at a time
    w = _create(eng, eng_csrf, cell=TABLE_CELLS["w"]).json()["id"]
    a = _create(eng, eng_csrf, cell=TABLE_CELLS["a"]).json()["id"]
    e = _create(eng, eng_csrf, cell=TABLE_CELLS["e"]).json()["id"]
    assert eng.post(f"/api/sessions/{a}/approve", headers={"X-CSRF-Token": eng_csrf}).status_code == 200
    ids = {"s": s, "w": w, "a": a, "e": e, "n": 999}
    got, want = {}, {}
    for method, path, kind, expected in TABLE:
        p = path.format(**ids)
        for who in WHO:
            c, csrf = clients[who]
            r = _request(c, csrf, method, p, kind, who)
            got[(method, path, who)] = r.status_code
            want[(method, path, who)] = expected[who]
            if kind == "form-logout" and who != ANON:
                assert c.get("/sessions", follow_redirects=False).status_code == 303  # logged out
                c = client(station)
                clients[who] = (c, log_in(c, who))
    wrong = {k: (got[k], want[k]) for k in want if got[k] != want[k]}
    assert wrong == {}, "\n".join(f"{m} {p} as {w}: got {g}, want {e}" for (m, p, w), (g, e) in wrong.items())
    # every route of the app is in the table (nothing unlisted slips through)
    listed = {(m, re.sub(r"\{[sawne]\}", "{session_id}", p.split("?")[0])) for m, p, _, _ in TABLE}
    listed.add(("GET", "/cells/{cell_name}"))  # the rows /cells/paper-2009-limits and /cells/no-such-cell
    # the included routers' own routes: FastAPI 0.110 lists them in app.routes, newer releases
    # keep them inside an included-router object there
    from wingalign.station import api, pages

    every = [*station.routes, *api.router.routes, *pages.router.routes]
    routes = {(m, r.path) for r in every for m in getattr(r, "methods", ()) if m in ("GET", "POST")}
    routes.discard(("GET", "/login"))
    assert routes - listed - {("POST", "/login"), ("POST", "/api/login")} == set()
    _wait_idle(station)


# ---------------------------------------------------------------------------
# the API's answers
# ---------------------------------------------------------------------------


def _eng(app):
    c = client(app)
    return c, log_in(c, "engineer")


def test_create_fits_plans_checks_and_waits_for_approval(station, records):
    c, csrf = _eng(station)
    r = _create(c, csrf)
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert r.json()["state"] == "awaiting_approval"
    d = c.get(f"/api/sessions/{sid}").json()
    assert d["cell"] == "paper-2009-limits" and d["operator"] == "engineer" and d["outcome"] == "running"
    assert [it["number"] for it in d["iterations"]] == [0]
    fit, plan = d["fit"], d["plan"]
    assert plan["verdict"] == "go" and plan["approved_by"] is None and len(plan["plan_hash"]) == 64
    # the verdict in full, as the session recorded it (plans.decision) and `wingalign plan` computes it
    assert "limits" in plan["checked"] and "measurement" in plan["checked"] and plan["reasons"] == []
    page = c.get(f"/sessions/{sid}").text
    assert 'id="plan-decision">checked: ' in page and "limits" in page.split('id="plan-decision">')[1].split("</p>")[0]
    # the example files: the wing at the paper's U0, target U = 0 (SPEC's move start)
    from wingalign.model.cell import load_cell

    U0 = load_cell(None).move.start
    assert fit["posture"][:3] == pytest.approx(list(U0[:3]), abs=2e-4)
    assert all(s > 0 for s in fit["sigma"])
    # the orientation shown as rx, ry, rz about the cell's axes (no Euler-313 phi/psi on the page), in the display unit
    from wingalign.core.rotations import euler313_to_matrix, matrix_to_rxyz

    assert fit["rxyz"] == pytest.approx(list(matrix_to_rxyz(euler313_to_matrix(U0[3:]))), abs=1e-4)
    posture_card = page.split('id="posture"')[1].split("</section>")[0]
    assert '<th scope="row">rx</th>' in posture_card and "phi" not in posture_card and " deg" in posture_card
    assert '<th scope="row">target</th><td>X [0.0000, 0.0000, 0.0000] mm, rx 0.00000, ry 0.00000, rz 0.00000 deg</td>' in page
    names = [row["name"] for row in d["deviations"]]
    assert names == d["points"] and len(names) >= 3
    assert all(row["before"] > 0.2e-3 and row["after"] is None for row in d["deviations"])  # far from the target
    listed = c.get("/api/sessions").json()
    assert [s["id"] for s in listed] == [sid] and listed[0]["outcome"] == "running"
    assert c.get("/api/sessions", params={"cell": "paper-2009"}).json() == []
    assert c.get("/api/sessions", params={"since": "2999-01-01"}).json() == []


def test_bad_input_is_422_with_the_field_named(station):
    c, csrf = _eng(station)
    files = example_files()

    def field_of(r):
        assert r.status_code == 422, r.text
        return [e["loc"][-1] for e in r.json()["detail"]], " ".join(e["msg"] for e in r.json()["detail"])

    assert field_of(_create(c, csrf, tolerance="-1"))[0] == ["tolerance"]
    assert field_of(_create(c, csrf, x="abc"))[0] == ["x"]
    fields, msg = field_of(_create(c, csrf, phi="0.02"))  # a bare angle: degrees or radians? refused, both readings shown
    assert fields == ["phi"] and "'0.02 deg' is 0.000349066 rad, '0.02 rad' is 1.14592 deg" in msg
    fields, msg = field_of(_create(c, csrf, angle_tolerance="0.01"))
    assert fields == ["angle_tolerance"] and "has no unit" in msg
    assert field_of(_create(c, csrf, theta="3 kg"))[0] == ["theta"]
    fields, msg = field_of(_create(c, csrf, cell="../../etc/passwd"))
    assert fields == ["cell"] and "not a cell of this station" in msg
    fields, msg = field_of(_create(c, csrf, unit="kg"))
    assert fields == ["unit"] and "not a unit of length" in msg
    bad = {"nominal": files["nominal"], "measured": ("m.csv", b"name,x,y\nA,1,2\n")}
    fields, msg = field_of(_create(c, csrf, files=bad))
    assert fields == ["measured"] and "m.csv" in msg and "header" in msg
    two = b"name,x,y,z\nERS1,1,2,3\nERS2,4,5,6\n"
    fields, msg = field_of(_create(c, csrf, files={"nominal": ("n.csv", two), "measured": files["measured"]}))
    assert fields == ["measured"]
    r = c.post("/api/sessions", headers={"X-CSRF-Token": csrf}, data=FORM, files={"nominal": files["nominal"]})
    assert field_of(r)[0] == ["measured"]
    assert c.get("/api/sessions").json() == []  # nothing recorded for any of them


def test_uploads_too_large_are_413_with_or_without_a_length(records):
    app = create_app(records, _settings(max_upload=50_000))
    c, csrf = _eng(app)
    big = b"name,x,y,z\n" + b"P,1,2,3\n" * 40_000
    r = _create(c, csrf, files={"nominal": ("n.csv", big), "measured": ("m.csv", big)})
    assert r.status_code == 413
    medium = b"name,x,y,z\n" + b"P,1,2,3\n" * 7_000  # under the body limit, over the file limit
    r = _create(c, csrf, files={"nominal": ("n.csv", medium), "measured": example_files()["measured"]})
    assert r.status_code == 413 and "nominal" in r.json()["detail"]

    def chunks():  # a body with no Content-Length (chunked)
        yield b'--b\r\nContent-Disposition: form-data; name="nominal"; filename="n.csv"\r\n\r\n'
        for _ in range(50):
            yield b"P,1,2,3\n" * 1000
        yield b"\r\n--b--\r\n"

    r = c.post("/api/sessions", headers={"X-CSRF-Token": csrf, "content-type": "multipart/form-data; boundary=b"},
               content=chunks())
    assert r.request.headers.get("transfer-encoding") == "chunked" and r.status_code == 413
    assert c.get("/api/sessions").json() == []


SCRIPT_NAMES = ['<script>alert("n1")</script>', "<img src=x onerror=alert(2)>", "ERS3</td><td>x"]


def _script_files():
    nominal = (EXAMPLES_DIR / "wing-nominal.csv").read_text().splitlines()
    measured = (EXAMPLES_DIR / "wing-measured.csv").read_text().splitlines()

    def rename(lines):
        out, k = [], 0
        for line in lines:
            if line.startswith("ERS") and k < len(SCRIPT_NAMES):
                name = SCRIPT_NAMES[k].replace('"', '""')
                line = f'"{name}",' + line.split(",", 1)[1]
                k += 1
            out.append(line)
        return ("\n".join(out) + "\n").encode()

    return {"nominal": ("../../../../tmp/evil<b>.csv", rename(nominal)), "measured": ("..\\..\\x/../measured.csv", rename(measured))}


def test_script_in_point_names_is_escaped_on_every_page(station, records):
    c, csrf = _eng(station)
    r = _create(c, csrf, files=_script_files())
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    assert set(SCRIPT_NAMES) <= set(c.get(f"/api/sessions/{sid}").json()["points"])  # kept as data
    pages = [f"/sessions/{sid}", "/sessions", "/users", f"/sessions/{sid}/report"]
    admin = client(station)
    log_in(admin, "admin")
    for path in pages:
        text = (admin if path == "/users" else c).get(path).text
        for name in SCRIPT_NAMES:
            assert name not in text, (path, name)
    page = c.get(f"/sessions/{sid}").text
    assert html.escape(SCRIPT_NAMES[0], quote=False) in page or "&lt;script&gt;" in page


def test_file_names_never_reach_the_disk_as_paths(station, records, tmp_path):
    c, csrf = _eng(station)
    r = _create(c, csrf, files=_script_files())
    assert r.status_code == 201, r.text
    files_dir = records.files_dir.resolve()
    stored = [p for p in records.files_dir.rglob("*") if p.is_file()]
    assert stored, "the raw measurement is kept next to the records"
    for p in stored:
        assert files_dir in p.resolve().parents
        assert re.fullmatch(r"[A-Za-z0-9._-]+", p.name), p.name
    assert not any(p.name.startswith("evil") for p in (tmp_path.parent).glob("*"))
    from wingalign.station.actions import safe_filename

    assert safe_filename("../../etc/passwd", "d") == "passwd"
    assert safe_filename("..\\..\\boot.ini", "d") == "boot.ini"
    assert safe_filename("....", "d") == "d" and safe_filename("", "d") == "d"
    assert safe_filename("a b<c>.csv", "d") == "a_b_c_.csv"


def test_one_cell_one_session_refused_by_name_until_it_ends(station, records, tmp_path):
    """A station session holds its cell from begin to end (session.hold): a second one of
    the cell (the API, the form, `wingalign align` on the same records) is refused naming
    the running session; once the session ends the cell is free again."""
    import subprocess
    import sys

    from paths import REPO

    c, csrf = _eng(station)
    op = client(station)
    op_csrf = log_in(op, "operator")
    sid = _create(c, csrf).json()["id"]
    r = _create(c, csrf)
    assert r.status_code == 409 and f"cell 'paper-2009-limits': session {sid} is running" in r.json()["detail"], r.text
    r = c.post("/sessions/new", data={**FORM, "csrf": csrf}, files=example_files(), follow_redirects=False)
    assert r.status_code == 409 and 'id="error-cell"' in r.text and html.escape(f"session {sid} is running") in r.text
    other = _create(c, csrf, cell="paper-2009")  # another cell runs beside it
    assert other.status_code in (201, 422), other.text
    r = subprocess.run([sys.executable, "-c", "from wingalign.cli import main; main()", "align", str(CELLS["paper-2009-limits"]),
                        "--nominal", str(REPO / "examples" / "wing-nominal.csv"), "--target-posture", "0,0,0,0,0,0",
                        "--db", str(records.path), "--duration", "2"], capture_output=True, text=True, timeout=300,
                       cwd=tmp_path)
    assert r.returncode == 2 and f"session {sid} is running" in r.stderr and "Traceback" not in r.stderr, r.stderr
    for _ in range(6):  # approve, execute, re-measure until the session ends
        state = c.get(f"/api/sessions/{sid}").json()["state"]
        if state != "awaiting_approval":
            break
        assert c.post(f"/api/sessions/{sid}/approve", headers={"X-CSRF-Token": csrf}).status_code == 200
        assert op.post(f"/api/sessions/{sid}/execute", headers={"X-CSRF-Token": op_csrf}).status_code == 202
        _wait_idle(station)
    d = c.get(f"/api/sessions/{sid}").json()
    assert d["outcome"] == "in_tolerance", d["outcome"]
    with records.session() as s:
        from wingalign.session.models import Session

        assert s.get(Session, sid).cell_hold is None  # released
    r = _create(c, csrf)
    assert r.status_code == 201, r.text


def test_an_engineer_ends_a_waiting_session_and_its_cell_is_free(station, records):
    """A session waiting for approval that nobody wants is ended by an engineer (the form
    and the API): recorded as stopped with who ended it and while waiting for what, its
    cell released (the next session of the cell is accepted); an operator may not end it;
    a session ended cannot be approved or executed afterwards."""
    from wingalign.session.models import Session

    c, csrf = _eng(station)
    op = client(station)
    op_csrf = log_in(op, "operator")
    sid = _create(c, csrf).json()["id"]
    assert _create(c, csrf).status_code == 409  # the cell is held
    page = c.get(f"/sessions/{sid}").text
    assert 'id="end-session"' in page and f'action="/sessions/{sid}/end"' in page
    assert 'id="end-session"' not in op.get(f"/sessions/{sid}").text  # not the operator's to end
    assert op.post(f"/api/sessions/{sid}/end", headers={"X-CSRF-Token": op_csrf}).status_code == 403
    r = c.post(f"/sessions/{sid}/end", data={"csrf": csrf}, follow_redirects=False)
    assert r.status_code == 303, r.text
    d = c.get(f"/api/sessions/{sid}").json()
    assert d["outcome"] == "stopped" and d["state"] == "stopped"
    with records.session() as s:
        row = s.get(Session, sid)
        assert row.cell_hold is None and row.stop_reason == "ended by engineer while waiting for approval"
    assert c.post(f"/api/sessions/{sid}/approve", headers={"X-CSRF-Token": csrf}).status_code == 409
    assert c.post(f"/api/sessions/{sid}/end", headers={"X-CSRF-Token": csrf}).status_code == 409
    assert "ended by engineer" in c.get(f"/sessions/{sid}").text
    r = _create(c, csrf)  # the cell is free again
    assert r.status_code == 201, r.text


def test_a_session_that_cannot_reach_its_controller_ends_and_releases_its_cell(records, tmp_path):
    """The files read and recorded, then the controller unreachable: 409 naming it, the
    session ended as stopped with the reason, its cell free for the next session (which
    meets the same controller, not the first session's hold)."""
    from station_kit import free_port

    from wingalign.session.models import Session

    app = create_app(records, _settings(controller=f"opc.tcp://127.0.0.1:{free_port()}"))
    try:
        c, csrf = _eng(app)
        for _ in range(2):
            r = _create(c, csrf)
            assert r.status_code == 409 and "cannot reach the controller" in r.json()["detail"], r.text
            assert "is running" not in r.json()["detail"]
        with records.session() as s:
            rows = [(x.outcome, x.cell_hold, x.stop_reason) for x in s.query(Session).order_by(Session.id)]
        assert [(o, h) for o, h, _ in rows] == [("stopped", None), ("stopped", None)]
        assert all("cannot reach the controller" in why for *_, why in rows)
    finally:
        app.state.station.moves.shutdown()
