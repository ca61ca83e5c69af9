"""Shared pieces of the station tests: a records file with one user per role, a client
logged in as a role, a server on a free loopback port, the browser."""
from __future__ import annotations

import os
import socket
import threading
import time
from contextlib import contextmanager

import pytest

from paths import REPO

ROLES = ("viewer", "operator", "engineer", "admin")
PASSWORD = {r: f"pw-{r}-2026!" for r in ROLES}
EXAMPLES = REPO / "examples"
#: the cells the test stations offer: the paper case with limits (a cell without limits
#: is never sent: the session steps make its plans no-go)
CELLS = {"paper-2009-limits": REPO / "cells" / "paper-2009-limits.toml", "paper-2009": REPO / "cells" / "paper-2009.toml"}


def more_cells(folder, *names) -> dict:
    """CELLS and the paper's cell with limits under each of ``names`` (written in
    ``folder``): a cell runs one session at a time (session.hold), so a test holding several
    sessions open at once gives each its own cell."""
    out = dict(CELLS)
    text = CELLS["paper-2009-limits"].read_text()
    for name in names:
        p = folder / f"{name}.toml"
        p.write_text(text.replace('name = "paper-2009-limits"', f'name = "{name}"', 1))
        out[name] = p
    return out
CHROMIUM = "/usr/bin/chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--disable-quic", "--disable-dev-shm-usage"]


def make_records(tmp_path):
    """A new records database with the users viewer, operator, engineer, admin (one of each role)."""
    from wingalign.session.records import open_records
    from wingalign.station import users as us

    records = open_records(tmp_path / "records.db")
    for r in ROLES:
        us.add_user(records, r, r, PASSWORD[r], actor="test")
    return records


def client(app):
    from fastapi.testclient import TestClient

    return TestClient(app, base_url="http://127.0.0.1")


def log_in(c, role: str) -> str:
    """Log ``c`` in as the user of ``role``; returns the CSRF token."""
    r = c.post("/api/login", json={"user": role, "password": PASSWORD[role]})
    assert r.status_code == 200, r.text
    return r.json()["csrf"]


def example_files():
    """The example point files as (name, bytes): nominal, measured."""
    return {"nominal": ("wing-nominal.csv", (EXAMPLES / "wing-nominal.csv").read_bytes()),
            "measured": ("wing-measured.csv", (EXAMPLES / "wing-measured.csv").read_bytes())}


#: the wing 25 um off the target along x: with 25 um (1 sigma) points, m^T P^-1 m = 8.0 from
#: one measurement (below the chi-square 0.95 quantile 12.6 at 6 dof: within the noise), and
#: outside a 0.02 mm tolerance (shown at 0.95 from 6 measurements at best: floor 0.0153 mm)
OFF = (25e-6, 0.0, 0.0, 0.0, 0.0, 0.0)


def points_at(posture, sigma_mm: float = 0.025, name: str = "tracker.csv") -> tuple[str, bytes]:
    """The example wing's points at ``posture`` (x, y, z m, Euler 313 rad), exactly, in
    {F} mm, each with the stated 1-sigma ``sigma_mm`` (the tracker's uncertainty)."""
    import numpy as np

    from wingalign.core.rotations import euler313_to_matrix
    from wingalign.metrology.pointfile import read_points

    nom = read_points(EXAMPLES / "wing-nominal.csv", "mm")
    xyz = nom.xyz @ euler313_to_matrix(np.asarray(posture[3:])).T + np.asarray(posture[:3])
    rows = ["name,x,y,z,sigma"] + [f"{n},{x * 1e3:.6f},{y * 1e3:.6f},{z * 1e3:.6f},{sigma_mm:g}"
                                   for n, (x, y, z) in zip(nom.names, xyz)]
    return name, ("\n".join(rows) + "\n").encode()


def files_at(posture, sigma_mm: float = 0.025) -> dict:
    return {"nominal": ("wing-nominal.csv", (EXAMPLES / "wing-nominal.csv").read_bytes()),
            "measured": points_at(posture, sigma_mm)}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextmanager
def serving(app, timeout: float = 30.0):
    """Run ``app`` with uvicorn on a free loopback port in a thread; yields the base URL."""
    import uvicorn

    port = free_port()
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning",
                                           timeout_graceful_shutdown=2, lifespan="on"))
    th = threading.Thread(target=server.run, daemon=True)
    th.start()
    t_end = time.monotonic() + timeout
    while not server.started:
        if time.monotonic() > t_end or not th.is_alive():
            raise RuntimeError("uvicorn did not start")
        time.sleep(0.05)
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        server.should_exit = True
        th.join(timeout)


AXE = REPO / "tests" / "js" / "node_modules" / "axe-core" / "axe.min.js"


def axe_source() -> str:
    """axe-core's script (npm, tests/js/package.json; `make js` installs it): skip, or under
    CI fail, when it is missing."""
    if not AXE.is_file():
        msg = f"the accessibility checks need {AXE} (cd tests/js && npm ci; `make test` does it)"
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)
    return AXE.read_text(encoding="utf-8")


def axe_violations(page, source: str, impacts=("serious", "critical")) -> list:
    """axe-core run on ``page`` (injected by evaluate: the page's CSP allows no inline script):
    its violations of the given impacts, as [(id, impact, help, [target...])]."""
    if not page.evaluate("() => Boolean(window.axe)"):
        page.evaluate(source + "\n;true")  # a devtools evaluation, which the page's CSP does not govern
    res = page.evaluate("async () => { const r = await axe.run(document, {resultTypes: ['violations']});"
                        " return r.violations.map(v => [v.id, v.impact, v.help, v.nodes.map(n => n.target.join(' '))]); }")
    return [v for v in res if v[1] in impacts]


def browser_or_fail():
    """Skip (or, under CI, fail) when chromium or playwright is missing."""
    missing = []
    if not os.access(CHROMIUM, os.X_OK):
        missing.append(f"{CHROMIUM} (Debian package chromium; `make test` installs it)")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        missing.append("playwright (pip, the test extra)")
    if missing:
        msg = "browser tests need " + " and ".join(missing)
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)


@contextmanager
def browser():
    """A headless chromium (Debian's, via playwright's driver)."""
    browser_or_fail()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)
        try:
            yield b
        finally:
            b.close()


def record_join_session(records, tmp_path, *, rename: dict | None = None) -> int:
    """A session with a join (issue 25) recorded in ``records``: the virtual cell with its
    mating part 2 mm and 1 mrad off its nominal, aligned to it by the session loop (every
    measurement's key characteristics on record); ``rename``: {old: new} characteristic
    names (a user's names, e.g. with markup). Its id."""
    import numpy as np

    from wingalign.metrology.pointfile import read_points
    from wingalign.model.cell import load_cell
    from wingalign.session.connect import SimSettings, make_link, make_source
    from wingalign.session.join import attach_mating, load_join
    from wingalign.session.loop import align
    from wingalign.session.recorder import DatabaseRecorder
    from wingalign.session.resume import session_info
    from wingalign.session.steps import PlanOptions, Setup
    from wingalign.session.tolerance import Tolerance

    join_file = EXAMPLES / "join.toml"
    if rename:
        text = join_file.read_text()
        for old, new in rename.items():
            text = text.replace(f'name = "{old}"', f"name = {new!r}".replace("'", '"'))
        (tmp_path / "mating-nominal.csv").write_bytes((EXAMPLES / "mating-nominal.csv").read_bytes())
        join_file = tmp_path / "join.toml"
        join_file.write_text(text)
    cell = load_cell(CELLS["paper-2009-limits"])
    nominal = read_points(EXAMPLES / "wing-nominal.csv")
    join = load_join(join_file, nominal)
    setup = Setup(cell=cell, nominal=nominal, target=np.zeros(6), tolerance=Tolerance(1e-4), plan=PlanOptions(duration=3.0),
                  max_iterations=4, join=join)
    sim = SimSettings(seed=3, start_posture=(3e-3, -2e-3, 2.5e-3, 0.0035, -0.0026, 0.0017),
                      mating_error=(2e-3, 1e-3, -1.5e-3, 0.5e-3, 0.3e-3, -0.8e-3))
    link, vc = make_link("sim", cell, sim)
    attach_mating(vc, join, sim.mating_error, sim.mating_drift)
    rec = DatabaseRecorder(records)
    sid = rec.begin_session(session_info(setup, operator="tester", tracker="sim", controller="sim", settings={"sim": sim.to_dict()}))
    align(setup, make_source("sim", vc), link, rec, approve=lambda p, mm: "tester", controller="sim")
    link.close()
    return sid
