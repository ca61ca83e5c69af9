"""The station in a real browser: Debian's chromium driven by Playwright's Python API,
the app served by uvicorn on a free loopback port in a thread, a real SQLite records file,
the virtual cell behind the execute link.

Every request the browser makes is recorded; none may leave 127.0.0.1 (the page works
offline). Under CI (CI=true) a missing chromium or playwright fails these tests.
"""
from __future__ import annotations

import re
from urllib.parse import urlparse

import pytest

from station_kit import EXAMPLES, PASSWORD, browser, make_records, serving
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

TIMEOUT = 60_000  # ms, every wait


@pytest.fixture(scope="module")
def chromium():
    with browser() as b:
        yield b


@pytest.fixture
def station(tmp_path):
    records = make_records(tmp_path)
    app = create_app(records, StationSettings(speed=1.0, deadman=3.0, start_grace=10.0))
    with serving(app) as base:
        yield base, app, records
    records.close()


class Tab:
    """A browser context (its own cookies) with one page, recording every request."""

    def __init__(self, chromium, base):
        self.base = base
        self.ctx = chromium.new_context(viewport={"width": 1300, "height": 900})
        self.ctx.set_default_timeout(TIMEOUT)
        self.page = self.ctx.new_page()
        self.requests: list[str] = []
        self.errors: list[str] = []
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)

    def go(self, path: str):
        self.page.goto(self.base + path)
        self.page.wait_for_function("document.body.getAttribute('data-ready') === '1'", timeout=TIMEOUT)

    def log_in(self, role: str):
        self.go("/login")
        self.page.fill("input[name=user]", role)
        self.page.fill("input[name=password]", PASSWORD[role])
        self.page.click("#login-form button[type=submit]")
        self.page.wait_for_url(re.compile(r".*/sessions$"))
        self.page.wait_for_function("document.body.getAttribute('data-ready') === '1'")

    def offsite(self) -> list[str]:
        """Requests to anywhere but this server on 127.0.0.1 (data: URLs are local)."""
        return [u for u in self.requests if not u.startswith("data:") and urlparse(u).hostname != "127.0.0.1"]

    def close(self):
        self.ctx.close()


@pytest.fixture
def tabs(chromium, station):
    base = station[0]
    made = []

    def tab():
        t = Tab(chromium, base)
        made.append(t)
        return t

    yield tab
    for t in made:
        t.close()


def test_login_page_and_stop_button_everywhere_offline(tabs):
    t = tabs()
    t.go("/sessions")  # not logged in: the log-in page
    assert t.page.url.endswith("/login?next=/sessions")
    t.page.fill("input[name=user]", "viewer")
    t.page.fill("input[name=password]", "wrong password")
    t.page.click("#login-form button[type=submit]")
    assert "wrong user name or password" in t.page.text_content("#login-error")
    assert t.errors == ["Failed to load resource: the server responded with a status of 401 (Unauthorized)"]
    t.errors.clear()
    t.log_in("viewer")
    for path in ("/sessions", "/docs"):
        t.go(path)
        assert t.page.is_visible("#stop-button")
    assert t.page.locator("#nav-new").count() == 0  # a viewer may not create
    assert "POST /api/sessions/{session_id}/approve" in t.page.text_content("main")
    assert t.offsite() == [], t.offsite()
    assert t.errors == []
