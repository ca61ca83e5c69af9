"""The station in a real browser: Debian's chromium driven by Playwright's Python API,
the app served by uvicorn on a free loopback port in a thread, a real SQLite records file,
the virtual cell behind the execute link.

Every request the browser makes is recorded; none may leave 127.0.0.1 (the page works
offline). Under CI (CI=true) a missing chromium or playwright fails these tests.
"""
from __future__ import annotations

import re
import time
from urllib.parse import urlparse

import numpy as np
import pytest

from history_kit import add_session
from station_kit import (CELLS, EXAMPLES, PASSWORD, axe_source, axe_violations, browser, make_records, more_cells,
                         record_join_session, serving)
from wingalign.station.app import create_app
from wingalign.station.settings import StationSettings

TIMEOUT = 60_000  # ms, every wait
# the page shown after the move (reloaded at its end): the execution record, no longer moving
ENDED = "document.getElementById('execution') !== null && document.getElementById('state').dataset.state !== 'moving'"
STATE = "document.getElementById('state').dataset.state"
SPEED = 1.0  # simulated seconds per wall second: the paper cell's 20 s correction takes 20 s


@pytest.fixture(scope="module")
def chromium():
    with browser() as b:
        yield b


@pytest.fixture
def station(tmp_path):
    records = make_records(tmp_path)
    app = create_app(records, StationSettings(cells=more_cells(tmp_path, "second-cell"), speed=SPEED, deadman=3.0, start_grace=10.0))
    with serving(app) as base:
        yield base, app, records
    records.close()


class Tab:
    """A browser context (its own cookies) with one page, recording every request."""

    def __init__(self, chromium, base):
        self.base = base
        self.ctx = chromium.new_context(viewport={"width": 1024, "height": 900})  # a tablet on a trolley
        self.ctx.set_default_timeout(TIMEOUT)
        self.page = self.ctx.new_page()
        self.requests: list[str] = []
        self.errors: list[str] = []
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)

    def wait(self, condition: str, timeout: float = TIMEOUT):
        """Poll a JS expression until it is true (Playwright's wait_for_function polls with
        eval inside the page, which the station's Content-Security-Policy forbids)."""
        t_end = time.monotonic() + timeout / 1000
        while True:
            try:
                if self.page.evaluate(f"() => {{ try {{ return Boolean({condition}); }} catch (e) {{ return false; }} }}"):
                    return
            except Exception as exc:  # noqa: BLE001 - a navigation in between: try again
                if "navigat" not in str(exc) and "context was destroyed" not in str(exc):
                    raise
            if time.monotonic() > t_end:
                raise AssertionError(f"timed out waiting for {condition} on {self.page.url}")
            time.sleep(0.1)

    def ready(self):
        self.page.wait_for_load_state("load")
        self.wait("document.body && document.body.getAttribute('data-ready') === '1'")

    def go(self, path: str):
        self.page.goto(self.base + path)
        self.ready()

    def log_in(self, role: str):
        self.go("/login")
        self.page.fill("input[name=user]", role)
        self.page.fill("input[name=password]", PASSWORD[role])
        self.page.click("#login-form button[type=submit]")
        self.page.wait_for_url(re.compile(r".*/sessions$"))
        self.ready()

    def offsite(self) -> list[str]:
        """Requests to anywhere but this server on 127.0.0.1 (data: URLs are local)."""
        return [u for u in self.requests if not u.startswith("data:") and urlparse(u).hostname != "127.0.0.1"]

    def close(self):
        try:
            self.ctx.close()
        except Exception:  # noqa: BLE001 - closed already (the dead-browser test)
            pass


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


def _create_session(t: Tab, tolerance: str = "1.0", cell: str = "paper-2009-limits") -> int:
    """As the engineer on ``t``: the new-session form with the example files; the session id."""
    t.go("/sessions/new")
    t.page.select_option("#cell", cell)
    t.page.set_input_files("#nominal", str(EXAMPLES / "wing-nominal.csv"))
    t.page.set_input_files("#measured", str(EXAMPLES / "wing-measured.csv"))
    t.page.fill("#tolerance", tolerance)
    t.page.click("#create")
    t.page.wait_for_url(re.compile(r".*/sessions/\d+$"), timeout=TIMEOUT)
    t.ready()
    return int(t.page.url.rsplit("/", 1)[1])


def _plotted(t: Tab, div: str) -> int:
    return t.page.evaluate(f"() => {{ const d = document.getElementById('{div}'); return d && d.data ? d.data.length : 0; }}")


def _approve(t: Tab, sid: int):
    t.go(f"/sessions/{sid}")
    t.page.click("#approve")
    t.wait(STATE + " === 'approved'")


def _start(t: Tab, sid: int):
    t.go(f"/sessions/{sid}")
    t.page.click("#execute")
    t.ready()
    t.wait("window.waLive && window.waLive.samples > 0")


def test_engineer_prepares_operator_executes_and_sees_the_verdict(tabs, station):
    _, app, records = station
    eng = tabs()
    eng.log_in("engineer")
    sid = _create_session(eng)
    assert eng.page.get_attribute("#state", "data-state") == "awaiting_approval"
    assert eng.page.text_content("#state") == "Waiting for approval"
    assert eng.page.get_attribute("#plan-verdict", "data-verdict") == "go"
    assert eng.page.text_content("#plan-verdict") == "Go: every limit holds"
    eng.page.click("#plan-figures summary")  # the plan's plots are one click away (the answer comes first)
    eng.wait("document.getElementById('fig-displacement').data")
    assert _plotted(eng, "fig-scene") > 3 and _plotted(eng, "fig-displacement") >= 9  # 3D view, 9 axes
    assert eng.page.locator("#execute").count() == 0  # an engineer approves, never starts
    rows = eng.page.locator("#deviations tbody tr")
    assert rows.count() >= 3
    _sees_the_answer_first(eng, "Not in tolerance", "beyond the 1.000 mm tolerance", "approves it")
    _sees_the_picture(eng, rows.count(), sets=1)
    assert eng.page.locator("#live").count() == 0  # no live panel before a move
    eng.page.click("#approve")
    eng.wait(STATE + " === 'approved'")
    assert "Approved by engineer" in eng.page.text_content("#approved-note")

    op = tabs()
    op.log_in("operator")
    op.go(f"/sessions/{sid}")
    assert op.page.locator("#approve").count() == 0
    op.page.click("#execute")
    op.ready()
    op.wait("window.waLive && window.waLive.samples >= 5")
    assert "µm" in op.page.text_content("#live-ferr") and " N" in op.page.text_content("#live-force")
    _sees_the_live_panel(op)
    assert op.page.text_content("#live-title") == "Moving now" and op.page.is_visible("#stop-session")
    # the view moved on as samples came: the plotted times grow, over more than a second of the move
    op.wait("(x => x.length >= 10 && x[x.length - 1] - x[0] > 1.0)(document.getElementById('live-axes').data[0].x)")
    xs = op.page.evaluate("() => Array.from(document.getElementById('live-axes').data[0].x)")
    assert all(b > a for a, b in zip(xs, xs[1:])), xs
    # the move ends, the wing is measured again, the page shows the verdict
    op.wait(ENDED, timeout=120_000)
    op.wait("document.body.getAttribute('data-ready') === '1'")
    verdict = op.page.text_content("#verdict").strip()
    assert "tolerance" in verdict, verdict
    # after the move (the page reloaded): the answer, both pictures, the move's record drawn from the records
    ok = "not in" not in verdict
    _sees_the_answer_first(op, "In tolerance" if ok else "Not in tolerance", "inside the" if ok else "beyond the",
                           "Nothing more to do" if ok else "Next")
    _sees_the_picture(op, rows.count(), sets=2)
    assert op.page.text_content("#live-title") == "The last move" and op.page.locator("#stop-session").count() == 0
    assert "recorded feedback" in op.page.text_content("#live")
    _sees_the_live_panel(op)
    assert op.page.evaluate("() => document.getElementById('live-axes').data[0].x.length") > 50
    assert op.page.text_content("#move-words") == "Completed"
    assert axe_violations(op.page, axe_source()) == []
    d = app.state.station.service.detail(sid)
    # the exact outcome: the virtual cell (seed 0) is in tolerance after the one move, and
    # the page says so in the verdict's own words, with the recorded numbers
    fit, tol = d["fit"], d["tolerance"]["position"]
    assert fit["in_tolerance"] is True and d["outcome"] == "in_tolerance", (fit, d["outcome"])
    dev = fit["deviation_max"]
    assert verdict == (f"In tolerance after the move: largest deviation {dev * 1e3:.3f} mm, {(tol - dev) * 1e3:.3f} mm inside "
                       f"the {tol * 1e3:.3f} mm tolerance."), verdict
    assert d["execution"]["completed"] is True and d["execution"]["commands"] >= 2
    assert [it["number"] for it in d["iterations"]][:2] == [0, 1]
    assert all(row["after"] is not None for row in d["deviations"])
    kinds = [(e["kind"], e["actor"]) for e in reversed(d["events"])]
    assert ("approve", "engineer") in kinds and ("execute", "operator") in kinds
    for t in (eng, op):
        assert t.offsite() == [], t.offsite()
        assert t.errors == [], t.errors


def _sees_the_answer_first(t: Tab, headline: str, by: str, next_words: str):
    """The answer at the top: in tolerance or not, by how much, with what confidence, the next step."""
    first = t.page.evaluate("() => document.querySelector('main section').id")
    assert first == "answer", first  # the first thing under the title
    assert headline in t.page.text_content("#answer-headline")
    assert by in t.page.text_content("#answer-by") and " mm" in t.page.text_content("#answer-by")
    assert "% confidence that every point is within (95 % required)" in t.page.text_content("#answer-confidence")
    assert next_words in t.page.text_content("#next-step")
    assert "_" not in t.page.text_content("#state")  # a state in words, never its internal name


def _sees_the_picture(t: Tab, n_points: int, sets: int):
    """The deviation arrows on the outline (top and side), the stated factor, the bars against the tolerance."""
    t.wait("document.getElementById('fig-deviation-views').data && document.getElementById('fig-deviation-bars').data")
    layout = t.page.evaluate("() => document.getElementById('fig-deviation-views').layout")
    scales, labels = layout["meta"]["scales"], layout["meta"]["labels"]
    assert labels == ["before the move", "after the move"][:sets]
    stated = t.page.text_content("#deviation-scale")
    for label, scale in zip(labels, scales):  # each factor stated on the page and in the figure
        assert "exaggerated" in stated and f"{scale:g} times {label}" in stated
        assert f"{label} × {scale:g}" in layout["title"]["text"]
    assert len([a for a in layout["annotations"] if a.get("showarrow")]) == 2 * sets * n_points  # two views
    assert layout["xaxis"]["title"]["text"] == "x (mm)" and layout["yaxis2"]["title"]["text"] == "z (mm)"
    bars = t.page.evaluate("() => document.getElementById('fig-deviation-bars').data.map(d => [d.name, d.y.length])")
    assert [b[0] for b in bars[:-1]] == ["before the move", "after the move"][:sets] and all(b[1] == n_points for b in bars[:-1])
    assert bars[-1][0].startswith("tolerance ") and bars[-1][0].endswith(" mm")


def _sees_the_live_panel(t: Tab):
    """Each axis on its own scale (mm from the start), the safety signals with their units,
    legend and limit lines (the limits of the cell)."""
    from wingalign.model.cell import load_cell
    from wingalign.servo.supervisor import internal_force_limit

    cell = load_cell(CELLS["paper-2009-limits"])
    axes = t.page.evaluate("() => { const d = document.getElementById('live-axes'); return [d.data.length, "
                           "Object.keys(d.layout).filter(k => k.startsWith('yaxis')).map(k => [d.layout[k].title.text, d.layout[k].matches || null])]; }")
    assert axes[0] == 9 + 1 and len(axes[1]) == 9 and all(title == "mm" and m is None for title, m in axes[1])  # + the stroke legend
    notes = t.page.evaluate("() => document.getElementById('live-axes').layout.annotations.map(a => a.text)")
    titles = [n for n in notes if "displacement from start" in n]
    assert len(titles) == 9 and "to the lower stroke limit" in titles[0]
    # the stroke limits as dashed lines on each axis's own y axis (displacement from the start), in the legend;
    # those off the axis's scale written at its edge with their value
    ax = t.page.evaluate("() => { const d = document.getElementById('live-axes'); return {shapes: d.layout.shapes.map(s => [s.yref, s.y0]), "
                         "names: d.data.map(x => x.name), legend: d.layout.showlegend, "
                         "ranges: Object.keys(d.layout).filter(k => k.startsWith('yaxis')).map(k => d.layout[k].range)}; }")
    stroke = np.asarray(cell.limits.stroke).reshape(-1, 2)
    assert len(ax["shapes"]) == 2 * 9 and ax["legend"] and "stroke limit (dashed)" in ax["names"]
    assert {r for r, _ in ax["shapes"]} == {"y", *(f"y{k}" for k in range(2, 10))}
    spans = [lo_hi[1] - lo_hi[0] for lo_hi in ax["ranges"]]
    assert all(sp < (hi - lo) * 1e3 for sp, (lo, hi) in zip(spans, stroke))  # each axis on the move's scale, not its stroke's
    for j, (lo_hi, rng) in enumerate(zip(stroke, ax["ranges"])):  # a limit off the scale is written at the edge
        for y in ax["shapes"][2 * j : 2 * j + 2]:
            if not rng[0] <= y[1] <= rng[1]:
                assert any(f"{y[1]:+.0f} mm (off the scale)" in n for n in notes), (y, notes)
    safety = t.page.evaluate("() => { const d = document.getElementById('live-safety'); return {names: d.data.map(x => x.name), "
                             "legend: d.layout.showlegend !== false, y: [d.layout.yaxis.title.text, d.layout.yaxis2.title.text, "
                             "d.layout.yaxis3.title.text], limits: d.layout.shapes.map(s => s.y0), "
                             "ranges: [d.layout.yaxis.range, d.layout.yaxis2.range, d.layout.yaxis3.range], cup: d.data[2].y.length}; }")
    assert safety["names"] == ["largest following error (µm)", "internal force (N)", "least cup margin (N)", "limit (dashed)"] and safety["legend"]
    assert safety["y"] == ["largest following error (µm)", "internal force (N)", "least cup margin (N)"]
    want = [cell.servo.max_following_error * 1e6, internal_force_limit(cell), 0.0]
    assert safety["limits"] == pytest.approx(want)
    assert all(r[0] <= lim <= r[1] for r, lim in zip(safety["ranges"], want))  # the limit lines are in view
    assert safety["cup"] > 0  # the cup margin is drawn (live, or from the records after a reload)
    line = t.page.text_content("#live")
    assert f"(limit {want[0]:.0f} µm)" in line and f"(limit {want[1]:.0f} N)" in line and "least cup margin" in line
    assert "(limit 0 N: a cup lets go below it)" in line
    cup_now = t.page.text_content("#live-cup-now")
    assert cup_now.endswith(" N") and float(cup_now.split()[0]) > 0, cup_now


def test_a_bad_upload_comes_back_beside_the_field_with_the_inputs_kept(tabs, tmp_path):
    eng = tabs()
    eng.log_in("engineer")
    eng.go("/sessions/new")
    eng.page.select_option("#cell", "paper-2009-limits")
    eng.page.fill("#tolerance", "0.25")
    eng.page.fill("#target-x", "12.5")
    eng.page.fill("#unit", "kg")
    eng.page.set_input_files("#nominal", str(EXAMPLES / "wing-nominal.csv"))
    eng.page.set_input_files("#measured", str(EXAMPLES / "wing-measured.csv"))
    eng.page.click("#create")
    eng.ready()
    assert eng.page.url.endswith("/sessions/new")
    msg = eng.page.text_content("#error-unit")
    assert "'kg'" in msg and "not a unit of length" in msg and "--" not in msg
    assert eng.page.get_attribute("#unit", "aria-invalid") == "true"
    assert eng.page.input_value("#tolerance") == "0.25" and eng.page.input_value("#target-x") == "12.5"
    assert eng.page.input_value("#unit") == "kg" and eng.page.input_value("#cell") == "paper-2009-limits"
    bad = tmp_path / "tracker-run.csv"
    bad.write_text("name,x,y,z\nERS1,1,2\n")
    eng.page.fill("#unit", "mm")
    eng.page.set_input_files("#nominal", str(EXAMPLES / "wing-nominal.csv"))
    eng.page.set_input_files("#measured", str(bad))
    eng.page.fill("#tolerance", "-1")
    eng.page.click("#create")
    eng.ready()
    assert "must be more than 0" in eng.page.text_content("#error-tolerance")
    eng.page.fill("#tolerance", "0.25")
    eng.page.set_input_files("#nominal", str(EXAMPLES / "wing-nominal.csv"))
    eng.page.set_input_files("#measured", str(bad))
    eng.page.click("#create")
    eng.ready()
    msg = eng.page.text_content("#error-measured")
    assert msg.startswith("tracker-run.csv: line 2") and str(tmp_path) not in msg and "/tmp" not in msg and "--" not in msg
    main = eng.page.text_content("main")
    assert "{'loc'" not in main and "Traceback" not in main and "wingalign-upload" not in main
    assert axe_violations(eng.page, axe_source()) == []
    assert eng.errors == ["Failed to load resource: the server responded with a status of 422 (Unprocessable Entity)"] * 3


def test_every_page_passes_axe_fits_a_tablet_and_stop_is_one_key_away(tabs, station, tmp_path):
    _, app, records = station
    jid = record_join_session(records, tmp_path, rename={"KC1": "KC<b>1</b>"})  # a join: the picture per zone
    for day, v in enumerate([0.05, 0.06, 0.05, 0.07, 0.3]):  # a cell's history: the last one breaks rule 1
        add_session(records, "paper-2009-limits", day, [0.5, v])
    add_session(records, "paper-2009-limits", 6, [0.9, 0.8], virtual=True)
    src = axe_source()
    eng = tabs()
    eng.go("/login")
    assert axe_violations(eng.page, src) == []
    eng.log_in("engineer")
    sid = _create_session(eng)
    adm = tabs()
    adm.log_in("admin")
    pages = [(eng, "/sessions"), (eng, "/sessions/new"), (eng, f"/sessions/{sid}"), (eng, "/cells"),
             (eng, "/cells/paper-2009-limits"), (eng, "/cells/paper-2009-limits?virtual=true"), (eng, "/docs"),
             (eng, "/sessions/999999"), (adm, "/users"), (eng, f"/sessions/{jid}")]
    for t, path in pages:
        t.go(path)
        assert axe_violations(t.page, src) == [], path
        width = t.page.evaluate("() => document.documentElement.scrollWidth")
        assert width <= 1024, (path, width)  # nothing wider than the tablet
        t.page.evaluate("() => { document.activeElement && document.activeElement.blur(); window.scrollTo(0, 0); }")
        t.page.keyboard.press("Tab")
        assert t.page.evaluate("() => document.activeElement.id") == "stop-button", path
    # the join session: each characteristic in its zone, before and after each move, its name shown as typed (escaped)
    eng.go(f"/sessions/{jid}")
    eng.wait("document.getElementById('fig-zones').data")
    z = eng.page.evaluate("() => { const d = document.getElementById('fig-zones'); return {n: d.data.filter(t => t.mode === 'markers+text').length, "
                          "labels: d.layout.meta.labels, ticks: Array.from(d.querySelectorAll('.ytick text')).map(e => e.textContent), "
                          "bold: d.querySelectorAll('.ytick text b, .ytick text tspan[style*=bold]').length}; }")
    assert z["n"] == 3 * len(z["labels"]) and z["labels"][0] == "before the first move" and z["labels"][-1].startswith("after move")
    assert "KC<b>1</b>" in z["ticks"] and z["bold"] == 0, z
    assert "grey before, dark for the last measurement" in eng.page.text_content("#zones-note")
    # the cell's page: the chart with its limits, the broken rule marked, the virtual session kept out
    eng.go("/cells/paper-2009-limits")
    assert "5 real sessions" in eng.page.text_content("#trend-answer")
    assert "1 session breaks a Western Electric rule" in eng.page.text_content("#trend-flags")
    eng.wait("document.getElementById('fig-trend-chart').data")
    chart = eng.page.evaluate("() => { const d = document.getElementById('fig-trend-chart'); return {x: d.data[0].x, "
                              "symbols: d.data[0].marker.symbol, lines: d.layout.shapes.map(s => s.y0)}; }")
    assert len(chart["x"]) == 5 and chart["symbols"] == ["circle"] * 4 + ["x"] and len(chart["lines"]) == 3
    assert "one point beyond 3 sigma" in eng.page.text_content("#trend")
    eng.page.click("#toggle-virtual")
    eng.ready()
    assert "7 virtual and real sessions" in eng.page.text_content("#trend-answer")  # + the join session (virtual)
    assert eng.page.locator("#trend .tag").count() == 2
    # the floor: every cell and what it is doing, in words
    eng.go("/cells")
    assert "Waiting for approval" in eng.page.text_content("#cells")
    eng.go("/sessions")
    assert eng.page.locator("#sessions .tag").count() >= 2  # the virtual sessions are marked
    # STOP by keyboard at once: Tab, Enter
    eng.page.evaluate("() => document.activeElement && document.activeElement.blur()")
    eng.page.keyboard.press("Tab")
    with eng.page.expect_response(lambda r: r.url.endswith("/stop") and r.request.method == "POST") as pressed:
        eng.page.keyboard.press("Enter")
    assert pressed.value.status == 303
    eng.ready()
    assert eng.offsite() == [] and adm.offsite() == []
    from wingalign.station.users import list_events

    assert any(e["kind"] == "stop" and e["actor"] == "engineer" for e in list_events(records, limit=50))


def test_viewer_sees_no_controls_and_a_forged_request_is_403(tabs, station):
    eng = tabs()
    eng.log_in("engineer")
    waiting = _create_session(eng)
    approved = _create_session(eng, cell="second-cell")  # a cell runs one session at a time
    _approve(eng, approved)
    v = tabs()
    v.log_in("viewer")
    for sid in (waiting, approved):
        v.go(f"/sessions/{sid}")
        assert v.page.locator("#approve").count() == 0 and v.page.locator("#execute").count() == 0
        assert v.page.is_visible("#stop-button")
    v.go(f"/sessions/{approved}")
    forged = v.page.evaluate("""async (sid) => {
        const csrf = document.querySelector('input[name=csrf]').value;
        const a = await fetch('/api/sessions/' + sid + '/execute', {method: 'POST', headers: {'X-CSRF-Token': csrf}});
        const b = await fetch('/api/sessions/' + sid + '/approve', {method: 'POST', headers: {'X-CSRF-Token': csrf}});
        const f = new FormData(); f.append('csrf', csrf);
        const c = await fetch('/sessions/' + sid + '/execute', {method: 'POST', body: f, redirect: 'manual'});
        const d = await fetch('/api/sessions/' + sid + '/execute', {method: 'POST'});
        return [a.status, b.status, c.status, d.status]; }""", approved)
    assert forged == [403, 403, 403, 403]
    v.go(f"/sessions/{approved}")
    assert v.page.get_attribute("#state", "data-state") == "approved"  # nothing moved
    assert v.offsite() == []


def _slow(app, speed: float = 0.25):
    """Moves of the sessions made from here on run at ``speed`` (a long move to stop)."""
    import dataclasses

    al = app.state.station.service.alignments
    al.settings = dataclasses.replace(al.settings, speed=speed)


def test_the_stop_button_stops_a_running_move(tabs, station):
    _, app, _ = station
    _slow(app, 0.1)  # the 20 s correction would take 200 s: it is surely running when stopped
    eng = tabs()
    eng.log_in("engineer")
    sid = _create_session(eng)
    _approve(eng, sid)
    v = tabs()
    v.log_in("viewer")  # every role may stop; the viewer presses the bar's button (logged in before the move)
    op = tabs()
    op.log_in("operator")
    _start(op, sid)
    op.wait("window.waLive.last.t > 0.5")
    v.go("/sessions")
    job = app.state.station.moves.get(sid)
    assert "moving" in v.page.text_content("#stop-button"), (f"the move ended before the stop: {job.stop_reason} {job.error} {job.result}",
                                                            op.errors, op.page.evaluate("() => window.waLive && window.waLive.events"))
    v.page.click("#stop-button")
    v.page.wait_for_url(re.compile(rf".*/sessions/{sid}#live$"))
    op.wait(ENDED, timeout=60_000)
    d = app.state.station.service.detail(sid)
    ex = d["execution"]
    assert ex["completed"] is False and ex["stopped_at"] is not None and ex["stopped_at"] < 19.0, ex
    assert ex["stop_reason"] == "stop pressed by viewer", ex
    assert d["outcome"] == "stopped" and op.page.text_content("#verdict").strip() == "Stopped by the operator (viewer)."
    # in words: the state, the answer, how the move ended
    assert op.page.text_content("#state") == "Stopped by the operator (viewer)"
    assert op.page.get_attribute("#answer", "data-kind") == "bad"
    assert op.page.text_content("#move-words") == "Stopped by the operator (viewer)"
    assert "check the cell" in op.page.text_content("#next-step")
    assert any(e["kind"] == "stop" and e["actor"] == "viewer" and e["detail"].get("moving") for e in d["events"])
    assert all(e["actor"] == "viewer" for e in d["events"] if e["kind"] == "stop"), d["events"]  # the recorder's too
    assert op.offsite() == [] and v.offsite() == []


def test_a_dead_browser_stops_the_move(tabs, station):
    _, app, _ = station
    _slow(app)
    eng = tabs()
    eng.log_in("engineer")
    sid = _create_session(eng)
    _approve(eng, sid)
    eng.close()  # its session page would pick the move up (EventSource reconnects) and watch it
    op = tabs()
    op.log_in("operator")
    _start(op, sid)
    op.wait("window.waLive.last.t > 0.5")
    op.ctx.close()  # the operator's browser dies; nobody else watches
    job = app.state.station.moves.get(sid)
    t_closed = time.monotonic()
    assert job.done.wait(60), "the move went on unwatched"
    assert "no live view watched the move" in job.stop_reason, (job.stop_reason, job.error)
    # the stop asked at the dead-man's 3 s after the browser died, or at the end of the
    # start's 10 s of grace if that is later (not three times that; 1 s for the server to
    # see the closed stream on a loaded machine), then the ramp
    expected = max(t_closed + 3.0, job.started + 10.0)
    assert -0.1 <= job.stop_asked_at - expected <= 1.0, (job.stop_asked_at - t_closed, job.stop_asked_at - job.started)
    ramp = 2 * app.state.station.service.load_cell("paper-2009-limits").servo.stop_time / 0.25  # simulated s at _slow's speed
    assert time.monotonic() - job.stop_asked_at < ramp + 3.0
    assert job.stopped_by == "station"
    d = app.state.station.service.detail(sid)
    ex = d["execution"]
    assert ex["completed"] is False and ex["stopped_at"] < 19.0, ex
    assert d["outcome"] == "stopped" and "no live view watched the move" in ex["stop_reason"], ex
    stops = [e for e in d["events"] if e["kind"] == "stop"]
    assert stops and all(e["actor"] == "station" for e in stops), stops  # the dead-man, not who started it


def test_a_tolerance_the_tracker_cannot_show_is_refused_beside_the_field(tabs):
    """The tolerance floor (issue 20): 0.01 mm with the example's 25 um points cannot be
    shown at 0.95 confidence within 10 measurements; the form comes back with the words
    beside the tolerance field (what can be shown, what would help), nothing recorded."""
    eng = tabs()
    eng.log_in("engineer")
    eng.go("/sessions/new")
    eng.page.select_option("#cell", "paper-2009-limits")
    eng.page.fill("#tolerance", "0.01")
    eng.page.set_input_files("#nominal", str(EXAMPLES / "wing-nominal.csv"))
    eng.page.set_input_files("#measured", str(EXAMPLES / "wing-measured.csv"))
    eng.page.click("#create")
    eng.ready()
    assert eng.page.url.endswith("/sessions/new")
    msg = eng.page.text_content("#error-tolerance")
    assert "a tolerance of 0.01 mm cannot be shown at 0.95 confidence" in msg and "at best 0.015" in msg, msg
    assert "more or more widely spread points" in msg and "--" not in msg and "the max measurements setting 40" in msg
    assert eng.page.get_attribute("#tolerance", "aria-invalid") == "true" and eng.page.input_value("#tolerance") == "0.01"
    assert eng.page.evaluate("async () => (await (await fetch('/api/sessions')).json()).length") == 0  # nothing recorded
