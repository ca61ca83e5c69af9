"""Names reach four renderers: the terminal (rich markup), the figures (matplotlib mathtext),
plotly's labels (HTML) and the page's inline JSON. The cell loader refuses such names; these
tests give them to the renderers directly (a Cell built in Python), so each renderer's
escaping is tested on its own."""
from __future__ import annotations

import dataclasses
import json
import re

import pytest
from rich.console import Console

import wingalign
from wingalign.report import escape, plots

EVIL_CELL = "<!--<script>[/x]$x^$"
EVIL_NAMES = ("[/x]", "$x^$", "<a href='https://evil.example/'>P1</a>")


@pytest.fixture(scope="module")
def evil_run():
    cell = wingalign.load_cell(None)
    cell = dataclasses.replace(cell, name=EVIL_CELL, names=EVIL_NAMES)
    return wingalign.simulate(cell.with_move(rate=2.0))


def test_terminal_tables_and_verdict_do_not_take_names_for_markup(evil_run, monkeypatch):
    from wingalign.check.limits import check_run
    from wingalign.check.verdict import combine
    from wingalign.cli import check as cli_check, common, runs as cli_sim

    rec = Console(record=True, width=200)
    monkeypatch.setattr(common, "console", rec)
    monkeypatch.setattr(cli_sim, "console", rec)
    monkeypatch.setattr(cli_check, "console", rec)
    cli_sim.print_peaks(evil_run)  # "[/x]" used to raise rich's MarkupError after the folder was written
    res = check_run(evil_run, refine=False)
    cli_check.print_check(res)
    common.print_verdict(combine(res.verdict_findings(), allow_unchecked=True))
    text = rec.export_text()
    for n in EVIL_NAMES:
        assert f"{n}.x" in text
    assert EVIL_CELL in text


def test_figures_do_not_take_dollars_for_mathtext(evil_run, tmp_path):
    plots.displacement_figure(evil_run, tmp_path / "d.png")
    plots.torque_figure(evil_run, tmp_path / "t.png")
    assert (tmp_path / "d.png").stat().st_size > 1000 and (tmp_path / "t.png").stat().st_size > 1000
    assert escape.mpl("$x^$") == r"\$x^\$"


def test_page_inline_json_and_plotly_labels_are_escaped(evil_run):
    from wingalign.report.page import build_report

    page = build_report(evil_run, check=None, mesh=None, frames=2)
    # the only </script> and <!-- are the page's own: one per script element, no comment opened by a name
    assert page.count("</script>") == page.count("<script") and "<!--" not in page
    assert "<a href='https://evil.example/'>" not in page and "evil.example" in page
    blob = re.search(r'<script type="application/json" id="wa-figures">(.*?)</script>', page, re.S).group(1)
    figs = json.loads(blob)  # still valid JSON
    names = {t.get("name") for f in figs.values() for t in f.get("data", []) if isinstance(t, dict)}
    assert "&lt;a href='https://evil.example/'&gt;P1&lt;/a&gt;.x" in names  # plotly shows the text, makes no link
    titles = json.dumps([f.get("layout", {}).get("title") for f in figs.values()])
    assert "&lt;!--&lt;script&gt;" in titles


def test_script_json_round_trips():
    obj = {"a": "</script><!-- & \u2028", "b": [1.5, None]}
    s = escape.script_json(obj)
    assert "<" not in s and ">" not in s and "&" not in s and json.loads(s) == obj
    assert escape.plotly("<b>%{y}</b>") == "&lt;b&gt;%\u200b{y}&lt;/b&gt;"
