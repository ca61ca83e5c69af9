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

from station_kit import ROLES, client, example_files, log_in, make_records
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

ANON = "anonymous"
WHO = (ANON,) + ROLES
FORM = {"cell": "paper-2009", "x": "0", "y": "0", "z": "0", "phi": "0", "theta": "0", "psi": "0", "tolerance": "0.2"}


@pytest.fixture
def records(tmp_path):
    r = make_records(tmp_path)
    yield r
    r.close()


def _settings(**kw):
    return StationSettings(**{"speed": 50.0, "deadman": 30.0, "start_grace": 30.0, **kw})


@pytest.fixture
def station(records):
    app = create_app(records, _settings())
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
# {s} (a session awaiting approval), {a} (an approved session), {n} (a session that
# does not exist). Rows run in this order: state changes only by the allowed roles, after
# every forbidden role has been refused.
R = dict(zip(WHO, (401,) * 5))


def row(method, path, kind, anon, viewer, operator, engineer, admin):
    return (method, path, kind, dict(zip(WHO, (anon, viewer, operator, engineer, admin))))


TABLE = [
    row("GET", "/", "page", 303, 303, 303, 303, 303),
    row("GET", "/login", "page", 200, 200, 200, 200, 200),
    row("GET", "/sessions", "page", 303, 200, 200, 200, 200),
    row("GET", "/sessions?cell=paper-2009&since=2020-01-01&until=2999-12-31", "page", 303, 200, 200, 200, 200),
    row("GET", "/sessions/{s}", "page", 303, 200, 200, 200, 200),
    row("GET", "/sessions/{n}", "page", 303, 404, 404, 404, 404),
    row("GET", "/sessions/{s}/report", "page", 303, 200, 200, 200, 200),
    row("GET", "/sessions/new", "page", 303, 403, 403, 200, 403),
    row("GET", "/users", "page", 303, 403, 403, 403, 200),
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
    row("POST", "/api/sessions/{a}/approve", "api", 401, 403, 403, 200, 403),
    row("POST", "/api/sessions/{n}/approve", "api", 401, 403, 403, 404, 403),
    row("POST", "/api/sessions/{s}/approve", "api", 401, 403, 403, 409, 403),  # approved already (row above)
    row("POST", "/api/sessions/{n}/execute", "api", 401, 403, 404, 403, 403),
    row("POST", "/api/sessions/{a}/execute", "api", 401, 403, 202, 403, 403),
    row("POST", "/sessions/{s}/execute", "form", 401, 403, 409, 403, 403),  # a move is running (row above)
    row("POST", "/api/sessions/{a}/stop", "api", 401, 200, 200, 200, 200),
    row("POST", "/sessions/{a}/stop", "form", 401, 303, 303, 303, 303),
    row("POST", "/api/stop", "api", 401, 200, 200, 200, 200),
    row("POST", "/stop", "form", 401, 303, 303, 303, 303),
    row("POST", "/users/add", "form-user", 401, 403, 403, 403, 303),
    row("POST", "/users/remove", "form-user", 401, 403, 403, 403, 303),
    row("POST", "/api/logout", "api", 401, 204, 204, 204, 204),
]


def _request(c, csrf, method, path, kind, who):
    if method == "GET":
        return c.get(path, follow_redirects=False)
    if kind == "api":
        return c.post(path, headers={"X-CSRF-Token": csrf}, follow_redirects=False)
    if kind == "api-files":
        return _create(c, csrf)
    if kind == "form-files":
        return c.post(path, data={**FORM, "csrf": csrf}, files=example_files(), follow_redirects=False)
    if kind == "form-user":
        return c.post(path, data={"csrf": csrf, "name": f"new-{who}", "role": "viewer", "password": "long-enough-1"},
                      follow_redirects=False)
    return c.post(path, data={"csrf": csrf}, follow_redirects=False)


def test_route_role_table_in_full(station):
    clients = _clients(station)
    eng, eng_csrf = clients["engineer"]
    s = _create(eng, eng_csrf).json()["id"]
    a = _create(eng, eng_csrf).json()["id"]
    assert eng.post(f"/api/sessions/{a}/approve", headers={"X-CSRF-Token": eng_csrf}).status_code == 200
    ids = {"s": s, "a": a, "n": 999}
    got, want = {}, {}
    for method, path, kind, expected in TABLE:
        p = path.format(**ids)
        for who in WHO:
            c, csrf = clients[who]
            r = _request(c, csrf, method, p, kind, who)
            got[(method, path, who)] = r.status_code
            want[(method, path, who)] = expected[who]
    wrong = {k: (got[k], want[k]) for k in want if got[k] != want[k]}
    assert wrong == {}, "\n".join(f"{m} {p} as {w}: got {g}, want {e}" for (m, p, w), (g, e) in wrong.items())
    # every route of the app is in the table (nothing unlisted slips through)
    listed = {(m, re.sub(r"\{[san]\}", "{session_id}", p.split("?")[0])) for m, p, _, _ in TABLE}
    routes = {(m, r.path) for r in station.routes for m in getattr(r, "methods", ()) if m in ("GET", "POST")}
    routes.discard(("GET", "/login"))
    assert routes - listed - {("POST", "/login"), ("POST", "/api/login")} == set()
    _wait_idle(station)
