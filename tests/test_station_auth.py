"""The station's log-ins: argon2 hashes, cookies, CSRF, rate limit, expiry, users CLI.

Against a real SQLite records file and the real app (FastAPI's TestClient).
"""
from __future__ import annotations

import re
import sqlite3

import pytest
from typer.testing import CliRunner

from station_kit import PASSWORD, ROLES, client, log_in, make_records
from wingalign.cli import app as cli_app
from wingalign.station import security
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

runner = CliRunner()


@pytest.fixture
def records(tmp_path):
    r = make_records(tmp_path)
    yield r
    r.close()


@pytest.fixture
def app(records):
    return create_app(records, StationSettings(login_attempts=3, login_window=60.0))


def _events(records, kind):
    from wingalign.station.users import list_events

    return [e for e in list_events(records) if e["kind"] == kind]


def test_passwords_are_argon2id_hashes_never_plain(records, tmp_path):
    con = sqlite3.connect(tmp_path / "records.db")
    rows = con.execute("SELECT name, password_hash FROM users").fetchall()
    con.close()
    assert {n for n, _ in rows} == set(ROLES)
    for name, h in rows:
        assert h.startswith("$argon2id$"), h
        assert PASSWORD[name] not in h
    raw = b"".join(p.read_bytes() for p in tmp_path.iterdir() if p.name.startswith("records.db"))
    for pw in PASSWORD.values():
        assert pw.encode() not in raw  # not in the database file nor its WAL
    assert security.verify_password(rows[0][1], PASSWORD[rows[0][0]])
    assert not security.verify_password(rows[0][1], PASSWORD[rows[0][0]] + "x")
    assert not security.verify_password(None, "anything")


def test_login_sets_an_httponly_samesite_strict_cookie(app, records):
    c = client(app)
    r = c.post("/api/login", json={"user": "Operator", "password": PASSWORD["operator"]})  # names ignore case
    assert r.status_code == 200 and r.json()["role"] == "operator" and len(r.json()["csrf"]) >= 32
    cookie = r.headers["set-cookie"]
    assert re.search(r"wingalign_session=[\w-]{40,};", cookie)
    assert "HttpOnly" in cookie and "SameSite=strict" in cookie and "Path=/" in cookie
    assert c.get("/api/sessions").status_code == 200
    assert [e["actor"] for e in _events(records, "login")] == ["operator"]


def test_wrong_password_and_unknown_user_are_401_and_recorded(app, records):
    c = client(app)
    assert c.post("/api/login", json={"user": "viewer", "password": "wrong-password"}).status_code == 401
    assert c.post("/api/login", json={"user": "nobody", "password": "wrong-password"}).status_code == 401
    assert [e["actor"] for e in _events(records, "login_failed")] == ["nobody", "viewer"]
    assert "set-cookie" not in c.post("/api/login", json={"user": "viewer", "password": ""}).headers


def test_login_rate_limited_per_user_then_released(records):
    now = [1000.0]
    app = create_app(records, StationSettings(login_attempts=3, login_window=60.0))
    app.state.station.limiter.clock = lambda: now[0]
    c = client(app)
    for _ in range(3):
        assert c.post("/api/login", json={"user": "viewer", "password": "guess-guess"}).status_code == 401
    r = c.post("/api/login", json={"user": "viewer", "password": PASSWORD["viewer"]})
    assert r.status_code == 429 and 0 < int(r.headers["retry-after"]) <= 60  # even the right password
    now[0] += 61
    assert c.post("/api/login", json={"user": "viewer", "password": PASSWORD["viewer"]}).status_code == 200


def test_login_rate_limited_per_client_address(records):
    app = create_app(records, StationSettings(login_attempts=3, login_window=60.0))
    c = client(app)
    for name in ("a1", "a2", "a3"):  # three different (unknown) names from one address
        assert c.post("/api/login", json={"user": name, "password": "guess-guess"}).status_code == 401
    assert c.post("/api/login", json={"user": "admin", "password": PASSWORD["admin"]}).status_code == 429


def test_sessions_expire_idle_and_absolute():
    now = [0.0]
    s = security.LoginSessions(lifetime=100.0, idle=10.0, clock=lambda: now[0])
    a = s.create(1, "u", "viewer")
    now[0] = 9.0
    assert s.get(a.token) is a
    now[0] = 18.5  # 9.5 s after the last request
    assert s.get(a.token) is a
    now[0] = 29.0  # 10.5 s idle
    assert s.get(a.token) is None and s.get(a.token) is None
    b = s.create(1, "u", "viewer")
    for k in range(1, 11):
        now[0] = 29.0 + 9.9 * k  # never idle, but 99 s old at k = 10
        assert s.get(b.token) is b
    now[0] = 29.0 + 101
    assert s.get(b.token) is None


def test_expired_session_is_401_over_http(records):
    app = create_app(records, StationSettings(session_idle=60.0))
    now = [0.0]
    app.state.station.logins._clock = lambda: now[0]
    c = client(app)
    log_in(c, "viewer")
    assert c.get("/api/sessions").status_code == 200
    now[0] = 61.0
    assert c.get("/api/sessions").status_code == 401
    r = c.get("/sessions", follow_redirects=False)
    assert r.status_code == 303 and r.headers["location"] == "/login?next=/sessions"


def test_csrf_required_on_every_state_change(app):
    c = client(app)
    csrf = log_in(c, "viewer")
    assert c.post("/api/stop").status_code == 403
    assert c.post("/api/stop", headers={"X-CSRF-Token": "x" * 43}).status_code == 403
    assert c.post("/api/stop", headers={"X-CSRF-Token": csrf}).status_code == 200
    # a form post (what a cross-site page could send) without the token
    assert c.post("/stop", data={}, follow_redirects=False).status_code == 403
    assert c.post("/logout", data={"csrf": "wrong"}, follow_redirects=False).status_code == 403
    assert c.get("/api/sessions").status_code == 200  # still logged in
    assert c.post("/logout", data={"csrf": csrf}, follow_redirects=False).status_code == 303
    assert c.get("/api/sessions").status_code == 401


def test_login_form_has_its_own_csrf_token(app):
    c = client(app)
    page = c.get("/login")
    token = re.search(r'name="csrf" value="([^"]+)"', page.text).group(1)
    form = {"user": "viewer", "password": PASSWORD["viewer"], "next": "/sessions"}
    assert c.post("/login", data={**form, "csrf": "forged"}, follow_redirects=False).status_code == 403
    c2 = client(app)  # a browser without the log-in page's cookie (a cross-site form)
    assert c2.post("/login", data={**form, "csrf": token}, follow_redirects=False).status_code == 403
    r = c.post("/login", data={**form, "csrf": token}, follow_redirects=False)
    assert r.status_code == 303 and r.headers["location"] == "/sessions"


def test_login_next_never_leaves_the_site(app):
    c = client(app)
    for target in ("//evil.example/x", "https://evil.example/", "/\\evil.example"):
        page = c.get("/login", params={"next": target})
        token = re.search(r'name="csrf" value="([^"]+)"', page.text).group(1)
        r = c.post("/login", data={"user": "viewer", "password": PASSWORD["viewer"], "csrf": token, "next": target},
                   follow_redirects=False)
        assert r.headers["location"] == "/sessions", target


def test_another_users_cookie_and_forged_cookies(app):
    viewer, operator = client(app), client(app)
    v_csrf, o_csrf = log_in(viewer, "viewer"), log_in(operator, "operator")
    # the viewer's cookie with the operator's CSRF token: the token belongs to another session
    assert viewer.post("/api/stop", headers={"X-CSRF-Token": o_csrf}).status_code == 403
    # the viewer's cookie acts as the viewer, whatever else is sent
    assert viewer.post("/api/sessions/1/execute", headers={"X-CSRF-Token": v_csrf}).status_code == 403
    forged = client(app)
    forged.cookies.set("wingalign_session", "A" * 43)
    assert forged.get("/api/sessions").status_code == 401
    old = viewer.cookies.get("wingalign_session")
    assert viewer.post("/api/logout", headers={"X-CSRF-Token": v_csrf}).status_code == 204
    replay = client(app)
    replay.cookies.set("wingalign_session", old)
    assert replay.get("/api/sessions").status_code == 401  # a logged-out cookie is dead on the server


def test_removed_user_is_logged_out_everywhere(app, records):
    admin, viewer = client(app), client(app)
    a_csrf = log_in(admin, "admin")
    log_in(viewer, "viewer")
    r = admin.post("/users/remove", data={"csrf": a_csrf, "name": "viewer"}, follow_redirects=False)
    assert r.status_code == 303
    assert viewer.get("/api/sessions").status_code == 401
    assert [e["detail"]["user"] for e in _events(records, "user_removed")] == ["viewer"]


def test_admin_adds_users_on_the_page_with_the_field_named(app, records):
    admin = client(app)
    csrf = log_in(admin, "admin")
    r = admin.post("/users/add", data={"csrf": csrf, "name": "q1", "role": "viewer", "password": "long-enough-1"},
                   follow_redirects=False)
    assert r.status_code == 303
    bad = admin.post("/users/add", data={"csrf": csrf, "name": "Q1", "role": "viewer", "password": "long-enough-1"})
    assert bad.status_code == 422 and "exists already" in bad.text
    bad = admin.post("/users/add", data={"csrf": csrf, "name": "q2", "role": "root", "password": "long-enough-1"})
    assert bad.status_code == 422 and "role" in bad.text
    added = _events(records, "user_added")
    assert added[0]["actor"] == "admin" and added[0]["detail"] == {"user": "q1", "role": "viewer"}


# ---------------------------------------------------------------------------
# wingalign users
# ---------------------------------------------------------------------------


def test_users_cli_add_list_remove(tmp_path):
    db = tmp_path / "r.db"
    r = runner.invoke(cli_app, ["users", "add", "alice", "--role", "engineer", "--db", str(db), "--password-stdin"],
                      input="correct horse battery\n")
    assert r.exit_code == 0, r.output
    r = runner.invoke(cli_app, ["users", "add", "bob", "--role", "viewer", "--db", str(db)],
                      input="secret-secret\nsecret-secret\n")
    assert r.exit_code == 0, r.output
    r = runner.invoke(cli_app, ["users", "list", "--db", str(db)])
    assert r.exit_code == 0 and "alice" in r.output and "engineer" in r.output and "bob" in r.output
    assert "correct horse" not in r.output
    from wingalign.session.records import open_records
    from wingalign.station.users import authenticate, list_events

    with open_records(db) as rec:
        assert authenticate(rec, "alice", "correct horse battery").role == "engineer"
        assert authenticate(rec, "alice", "correct horse batter") is None
    r = runner.invoke(cli_app, ["users", "remove", "alice", "--db", str(db)])
    assert r.exit_code == 0, r.output
    with open_records(db) as rec:
        ev = list_events(rec)
        assert [(e["kind"], e["detail"]["user"]) for e in reversed(ev)] == [("user_added", "alice"), ("user_added", "bob"),
                                                                             ("user_removed", "alice")]
        assert all(e["actor"].startswith("cli") and e["at"] is not None for e in ev)


@pytest.mark.parametrize("args, stdin, message", [
    (["users", "add", "x1", "--role", "root"], "long-enough\n", "role 'root': must be one of viewer"),
    (["users", "add", "bad name", "--role", "viewer"], "long-enough\n", "user name 'bad name'"),
    (["users", "add", "x1", "--role", "viewer"], "short\n", "at least 8 characters"),
    (["users", "remove", "ghost"], "", "no user 'ghost'"),
])
def test_users_cli_bad_input_exit_2(tmp_path, args, stdin, message):
    r = runner.invoke(cli_app, args + ["--db", str(tmp_path / "r.db"), *(["--password-stdin"] if "add" in args else [])],
                      input=stdin)
    assert r.exit_code == 2, r.output
    assert message in r.output.replace("\n", " ")


def test_users_cli_passwords_must_match_and_names_are_unique(tmp_path):
    db = str(tmp_path / "r.db")
    r = runner.invoke(cli_app, ["users", "add", "carol", "--role", "admin", "--db", db], input="first-one-1\nother-one-1\n")
    assert r.exit_code == 2 and "differ" in r.output
    ok = runner.invoke(cli_app, ["users", "add", "carol", "--role", "admin", "--db", db, "--password-stdin"], input="first-one-1\n")
    assert ok.exit_code == 0
    dup = runner.invoke(cli_app, ["users", "add", "CAROL", "--role", "viewer", "--db", db, "--password-stdin"], input="first-one-1\n")
    assert dup.exit_code == 2 and "exists already" in dup.output
