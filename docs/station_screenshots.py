"""Takes the screenshots of docs/station.md: the station served on a free loopback port
over a new records file, driven in Debian's headless chromium (playwright's driver) at a
tablet's 1024 px: a session made from examples/ against the virtual cell (the answer and
the deviation picture), its move (the live panel, mid-move), the page after it, the form
coming back with an error beside the field, the floor's cells and one cell's trend (over
sessions written with tests/history_kit.py, a made-up history of known numbers), and a
join session's key characteristics in their zones (tests/station_kit.py's
record_join_session: the virtual cell with its mating part 2 mm and 1 mrad off).

Run from the repository root: .venv/bin/python docs/station_screenshots.py
"""
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from playwright.sync_api import sync_playwright  # noqa: E402

from history_kit import add_session  # noqa: E402
from station_kit import CELLS, CHROMIUM, EXAMPLES, FLAGS, PASSWORD, make_records, record_join_session, serving  # noqa: E402
from wingalign.station.app import create_app  # noqa: E402
from wingalign.station.settings import StationSettings  # noqa: E402

OUT = ROOT / "docs"
VIEW = {"width": 1024, "height": 1200}


def shoot(page, name: str, selector: str | None = None):
    path = OUT / f"station-{name}.png"
    if selector:
        page.locator(selector).screenshot(path=str(path))
    else:
        page.screenshot(path=str(path), full_page=False)
    print(f"wrote {path} ({path.stat().st_size / 1e3:.0f} kB)")


def ready(page):
    page.wait_for_load_state("load")
    t_end = time.monotonic() + 60
    while not page.evaluate("() => document.body.getAttribute('data-ready') === '1'"):
        if time.monotonic() > t_end:
            raise RuntimeError("the page did not get ready")
        time.sleep(0.1)
    page.wait_for_timeout(800)  # plotly's first draw


def log_in(ctx, base, role):
    page = ctx.new_page()
    page.goto(base + "/login")
    page.fill("input[name=user]", role)
    page.fill("input[name=password]", PASSWORD[role])
    page.click("#login-form button[type=submit]")
    page.wait_for_url("**/sessions")
    return page


def main():
    tmp = Path(tempfile.mkdtemp())
    records = make_records(tmp)
    for day, v in enumerate([0.052, 0.061, 0.048, 0.057, 0.05, 0.066, 0.054, 0.049, 0.058, 0.12, 0.055]):
        add_session(records, "paper-2009-limits", day, [0.6, 0.2, v] if day % 3 == 0 else [0.5, v])
    add_session(records, "paper-2009-limits", 12, [0.9, 0.4], virtual=True)
    jid = record_join_session(records, tmp)
    app = create_app(records, StationSettings(cells=CELLS, speed=1.0, deadman=5.0, start_grace=15.0))
    with serving(app) as base, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)
        eng = browser.new_context(viewport=VIEW)
        page = log_in(eng, base, "engineer")
        page.goto(base + "/sessions/new")
        page.fill("#tolerance", "0.25")
        page.set_input_files("#nominal", str(EXAMPLES / "wing-nominal.csv"))
        page.set_input_files("#measured", str(EXAMPLES / "wing-nominal.csv"))  # the wrong file: refused, in words
        page.fill("#unit", "kg")
        page.click("#create")
        ready(page)
        shoot(page, "error")
        page.select_option("#cell", "paper-2009-limits")
        page.fill("#unit", "mm")
        page.set_input_files("#nominal", str(EXAMPLES / "wing-nominal.csv"))
        page.set_input_files("#measured", str(EXAMPLES / "wing-measured.csv"))
        page.click("#create")
        page.wait_for_url("**/sessions/*")
        ready(page)
        sid = page.url.rsplit("/", 1)[1]
        shoot(page, "answer")
        page.click("#approve")
        ready(page)
        op = browser.new_context(viewport=VIEW)
        opage = log_in(op, base, "operator")
        opage.goto(f"{base}/sessions/{sid}")
        ready(opage)
        opage.click("#execute")
        ready(opage)
        opage.wait_for_timeout(9000)  # mid-move
        opage.locator("#live").scroll_into_view_if_needed()
        shoot(opage, "live", "#live")
        t_end = time.monotonic() + 120
        while app.state.station.moves.get(int(sid)).running and time.monotonic() < t_end:
            time.sleep(0.5)
        opage.wait_for_timeout(3000)
        opage.goto(f"{base}/sessions/{sid}")
        ready(opage)
        shoot(opage, "after")
        opage.locator("#picture").scroll_into_view_if_needed()
        shoot(opage, "picture", "#picture")
        opage.goto(f"{base}/sessions/{jid}")
        ready(opage)
        opage.locator("#key-characteristics").scroll_into_view_if_needed()
        shoot(opage, "zones", "#key-characteristics")
        opage.goto(base + "/cells")
        ready(opage)
        shoot(opage, "cells")
        opage.goto(base + "/cells/paper-2009-limits")
        ready(opage)
        shoot(opage, "trend")
        browser.close()
    records.close()


if __name__ == "__main__":
    main()
