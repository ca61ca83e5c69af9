"""Takes docs/report-screenshot.png: the report of cells/paper-2009-mesh.toml, in Debian's
headless chromium (via playwright's bundled driver), the 3D view at mid-move.

Run from the repository root: .venv/bin/python docs/report_screenshot.py
"""
import shutil
import tempfile
from pathlib import Path

from playwright.sync_api import sync_playwright

import wingalign
from wingalign.report.page import write_report

ROOT = Path(__file__).resolve().parents[1]
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"]

if __name__ == "__main__":
    tmp = Path(tempfile.mkdtemp())
    cell = wingalign.load_cell(ROOT / "cells" / "paper-2009-mesh.toml")
    page_path = write_report(wingalign.simulate(cell), tmp)
    with sync_playwright() as pw:
        ctx = pw.chromium.launch_persistent_context(str(tmp / "profile"), executable_path="/usr/bin/chromium", headless=True, args=FLAGS,
                                                    viewport={"width": 1280, "height": 1080})
        page = ctx.new_page()
        page.goto(page_path.as_uri())
        page.wait_for_function("document.body.getAttribute('data-ready') === '1'", timeout=60_000)
        page.evaluate("() => Plotly.animate('wa-scene', ['50'], {mode: 'immediate', frame: {duration: 0, redraw: true}, transition: {duration: 0}})")
        page.wait_for_timeout(1500)
        out = ROOT / "docs" / "report-screenshot.png"
        page.screenshot(path=str(out))
        ctx.close()
    shutil.rmtree(tmp, ignore_errors=True)
    print(f"wrote {out} ({out.stat().st_size / 1e3:.0f} kB)")
