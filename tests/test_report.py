"""The HTML report (wingalign.report.page, report_figures, mesh, cli/report.py).

Geometry is checked against the kinematics written out here (q_i = R r_i + X from the
Euler-313 matrix of SPEC.md, q_i = b_i + Rz(gamma_i) j_i), meshes against analytic
volumes and areas of hand-written files, and the page in a real headless browser
(Debian's chromium driven by playwright's bundled driver; `make test` installs chromium).
"""
from __future__ import annotations

import hashlib
import io
import json
import os
import re
import shutil
import struct
import tempfile
import tomllib
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import wingalign
from wingalign.model.cell import parse_cell
from wingalign.cli import app
from wingalign.report.mesh import Mesh, MeshError, read_mesh, write_stl
from wingalign.report import page as rp
from wingalign.report import figures as rf

from needs import missing
from paths import PAPER_CELL, REPO

CHROMIUM = "/usr/bin/chromium"
MESH_CELL = REPO / "cells" / "paper-2009-mesh.toml"
runner = CliRunner()


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------


def rot313(phi, theta, psi):
    """R = Rz(psi) Rx(theta) Rz(phi), written out from SPEC.md (independent of rotations.py)."""
    c, s = np.cos, np.sin
    Rz = lambda a: np.array([[c(a), -s(a), 0], [s(a), c(a), 0], [0, 0, 1]])  # noqa: E731
    Rx = np.array([[1, 0, 0], [0, c(theta), -s(theta)], [0, s(theta), c(theta)]])
    return Rz(psi) @ Rx @ Rz(phi)


def paper_text() -> str:
    return PAPER_CELL.read_text()


def with_p3_line(text: str, line: str) -> str:
    """The paper cell with one more key in positioner P3's table."""
    key = 'name = "P3"\n'
    assert text.count(key) == 1
    return text.replace(key, key + line + "\n")


def tight_cell_file(tmp_path, torque_limit_nmm: float) -> Path:
    p = tmp_path / "tight.toml"
    p.write_text(with_p3_line(paper_text(), f'max_torque = ["1 N*m", "1 N*m", "{torque_limit_nmm} N*mm"]'))
    return p


@pytest.fixture(scope="module")
def paper_run():
    return wingalign.simulate(wingalign.load_cell(PAPER_CELL))


# ---------------------------------------------------------------------------
# mesh reader
# ---------------------------------------------------------------------------

CUBE_V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
CUBE_F = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])


def _cube_binary_stl(header=b"binary cube") -> bytes:
    out = header.ljust(80, b"\0") + struct.pack("<I", 12)
    for f in CUBE_F:
        out += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *CUBE_V[k]) for k in f) + b"\0\0"
    return out


def _cube_ascii_stl() -> str:
    lines = ["solid cube"]
    for f in CUBE_F:
        lines += ["facet normal 0 0 0", " outer loop"] + [f"  vertex {x:g} {y:g} {z:g}" for x, y, z in CUBE_V[f]] + [" endloop", "endfacet"]
    return "\n".join(lines + ["endsolid cube", ""])


@pytest.mark.parametrize("kind", ["binary", "binary-solid-header", "ascii"])
def test_stl_unit_cube_volume_area(tmp_path, kind):
    p = tmp_path / "cube.stl"
    if kind == "ascii":
        p.write_text(_cube_ascii_stl())
    else:
        p.write_bytes(_cube_binary_stl(b"solid but binary" if kind == "binary-solid-header" else b"cube"))
    m = read_mesh(p, scale=2.0)  # a cube of 2 m
    assert m.vertices.shape == (8, 3) and m.faces.shape == (12, 3)  # shared corners merged
    assert m.volume() == pytest.approx(8.0, rel=1e-12)
    assert m.area() == pytest.approx(24.0, rel=1e-12)


def test_obj_quads_slashes_negative_indices(tmp_path):
    p = tmp_path / "cube.obj"
    v = "\n".join(f"v {x:g} {y:g} {z:g}" for x, y, z in CUBE_V)
    quads = [[1, 4, 3, 2], [5, 6, 7, 8], [1, 2, 6, 5], [2, 3, 7, 6], [3, 4, 8, 7], [4, 1, 5, 8]]
    f = "\n".join("f " + " ".join(f"{k - 9}/1/1" if n % 2 else f"{k}//2" for n, k in enumerate(q)) for q in quads)
    p.write_text(f"# a cube\no cube\n{v}\nvn 0 0 1\nvt 0 0\n{f}\n")
    m = read_mesh(p, scale=1e-3)
    assert m.faces.shape == (12, 3)
    assert m.volume() == pytest.approx(1e-9, rel=1e-12)
    assert m.area() == pytest.approx(6e-6, rel=1e-12)


@pytest.mark.parametrize(
    "name,content,match",
    [
        ("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n", r"line 3: face index 7 refers to no vertex"),
        ("bad.obj", "v 0 0 zero\n", r"line 1: cannot read"),
        ("bad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n", r"line 5: .* has 2 coordinates"),
        ("bad.stl", b"\x00\x01" * 60, r"not an STL file: as binary STL its 16777472 triangles need 838873684 bytes, the file has 120"),
        ("bad.stl", _cube_binary_stl()[:-7], r"its 12 triangles need 684 bytes, the file has 677"),
        ("bad.stl", b"\xff" * 30, r"neither a binary STL \(30 bytes, shorter than a binary STL header\) nor ASCII"),
        ("bad.ply", "ply\n", r"unknown mesh format '.ply'"),
    ],
)
def test_mesh_errors_name_file_and_line(tmp_path, name, content, match):
    p = tmp_path / name
    p.write_bytes(content) if isinstance(content, bytes) else p.write_text(content)
    with pytest.raises(MeshError, match=match) as exc:
        read_mesh(p)
    assert str(p) in str(exc.value)
    assert isinstance(exc.value, wingalign.InputError)


def test_write_stl_read_back_both_formats(tmp_path):
    m = Mesh(CUBE_V * 3.0, CUBE_F)
    for binary in (True, False):
        p = tmp_path / f"c{binary}.stl"
        write_stl(p, m, binary=binary, scale=1e-3)  # written in mm
        back = read_mesh(p, scale=1e-3)
        assert back.volume() == pytest.approx(27.0, rel=1e-6)


def test_example_wing_mesh_is_closed_and_above_the_cups():
    cell = wingalign.load_cell(MESH_CELL)
    m = rp.load_cell_mesh(cell)
    assert cell.mesh_unit == pytest.approx(1e-3)
    edges = np.sort(np.concatenate([m.faces[:, [0, 1]], m.faces[:, [1, 2]], m.faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert (counts == 2).all()  # watertight: every edge shared by exactly two triangles
    assert m.volume() > 0  # outward orientation
    # each cup centre lies under the panel: the vertical through r_i crosses the mesh
    for r in cell.attach:
        near = np.linalg.norm(m.vertices[:, :2] - r[:2], axis=1) < 0.2
        assert near.any() and m.vertices[near, 2].min() > r[2]


# ---------------------------------------------------------------------------
# geometry of the 3D view
# ---------------------------------------------------------------------------


def _yawed_cell():
    data = tomllib.loads(paper_text())
    for p, (o, yaw) in zip(data["positioner"], [(["2 m", "0.5 m", "0.1 m"], "30 deg"), (["-1 m", "2 m", "0 m"], "-70 deg"), (["0.3 m", "-2 m", "0.05 m"], "180 deg")]):
        p["base"] = {"origin": o, "yaw": yaw}
    return parse_cell(data, source="<yawed>")


def test_positioner_stack_ends_at_the_end_effector_of_the_rigid_wing():
    cell = _yawed_cell()
    run = wingalign.simulate(cell, rate=5)
    fig = rf.scene_figure(run, frames=7)
    idx = rf.frame_indices(len(run.t), 7)
    sz = rf.Sizes(cell)
    bodies = rf.positioner_boxes(cell, run.joint[idx], sz)  # (K, N, 5, 8, 3)
    for n, k in enumerate(idx):
        R = rot313(*run.U[k, 3:])
        q = cell.attach @ R.T + run.U[k, :3]  # end-effector centres of the rigid wing, {F}
        rod_top = bodies[n, :, 4, 4:].mean(1)  # centre of the rod's top face
        yaw = cell.base_yaw
        up = np.array([0.0, 0.0, sz.ball])
        np.testing.assert_allclose(rod_top + up, q, atol=1e-9)
        # the x carriage sits on the base's x axis: its centre is b + jx * (cos yaw, sin yaw, 0)
        cx = bodies[n, :, 0, :4].mean(1)
        j = run.joint[k]
        np.testing.assert_allclose(cx[:, :2], cell.base_origin[:, :2] + j[:, :1] * np.stack([np.cos(yaw), np.sin(yaw)], -1), atol=1e-9)
        # the figure's frames carry the same wing: polygon of R r_i + X
        wing = fig["frames"][n]["data"][cell.n + 1]
        order = rf.wing_outline(cell)
        np.testing.assert_allclose(np.array([wing["x"], wing["y"], wing["z"]]).T, q[order], atol=1e-6)


def test_wing_outline_does_not_cross_itself():
    data = tomllib.loads(paper_text())
    extra = dict(data["positioner"][0], name="P4", attach=["-500 mm", "-1300 mm", "1150 mm"])
    data["positioner"] = [data["positioner"][0], data["positioner"][2], data["positioner"][1], extra]  # scrambled order
    cell = parse_cell(data, source="<4>")
    poly = cell.attach[rf.wing_outline(cell)][:, :2]
    # a simple polygon: the signed area equals the convex hull's area for these convex-position points
    area = 0.5 * np.sum(poly[:-1, 0] * poly[1:, 1] - poly[1:, 0] * poly[:-1, 1])
    from scipy.spatial import ConvexHull

    assert abs(area) == pytest.approx(ConvexHull(cell.attach[:, :2]).volume, rel=1e-12)


def test_exaggerated_display_and_mesh_frame_budget(paper_run):
    fig = rf.scene_figure(paper_run, frames=10, exaggerate=3.0)
    mv = paper_run.cell.move
    U = mv.target + 3.0 * (mv.start - mv.target)  # frame 0, departure from the target x3
    q = paper_run.cell.attach @ rot313(*U[3:]).T + U[:3]
    wing = fig["data"][fig["meta"]["wing"]]
    np.testing.assert_allclose(np.array([wing["x"], wing["y"], wing["z"]]).T, q[rf.wing_outline(paper_run.cell)], atol=1e-6)
    assert "exaggerated x3" in fig["layout"]["title"]["text"]
    big = Mesh(np.random.default_rng(0).normal(size=(10_000, 3)), np.zeros((1, 3), dtype=int))
    fig = rf.scene_figure(paper_run, frames=100, mesh=big)
    assert len(fig["frames"]) == 25  # 250,000 vertex-frames / 10,000 vertices


def test_frames_subsampled_with_both_ends():
    idx = rf.frame_indices(2001, 100)
    assert len(idx) == 100 and idx[0] == 0 and idx[-1] == 2000 and (np.diff(idx) > 0).all()
    assert list(rf.frame_indices(5, 100)) == [0, 1, 2, 3, 4]


def test_typed_array_roundtrip():
    a = np.array([0.1, -2.5, 3e3])
    spec = rf.typed(a)
    import base64

    back = np.frombuffer(base64.b64decode(spec["bdata"]), "<f4")
    assert spec["dtype"] == "f4" and np.allclose(back, a, rtol=1e-7)


def test_decimation_keeps_the_peaks():
    t = np.linspace(0, 1, 100_001)
    y = np.sin(40 * t)
    y[31_337] = 5.0  # a spike
    keep = rf._decimate(t, y, 1000)
    assert len(keep) <= 1002 and 31_337 in keep and y[keep].min() == y.min()


# ---------------------------------------------------------------------------
# limits, the page's content, provenance
# ---------------------------------------------------------------------------


def test_limit_rows_flag_exactly_the_broken_axis(tmp_path, paper_run):
    peak = np.abs(paper_run.torque[:, 2, 2]).max() * 1e3  # P3.z, N mm
    for factor, broken in ((0.95, True), (1.05, False)):
        cell = wingalign.load_cell(tight_cell_file(tmp_path, peak * factor))
        rows = [r for r in rp.limit_rows(wingalign.simulate(cell)) if r.limit is not None]
        assert {(r.positioner, r.axis, r.quantity) for r in rows} == {("P3", a, "torque") for a in "xyz"}
        z = next(r for r in rows if r.axis == "z")
        assert z.broken is broken and z.value == pytest.approx(peak) and z.limit == pytest.approx(peak * factor)
        assert z.margin == pytest.approx(100 * (1 - 1 / factor))
        assert not any(r.broken for r in rows if r.axis != "z")  # 1 N m is far above the x, y torques


def test_stroke_margin_is_distance_to_the_stroke_end(tmp_path):
    cell = wingalign.load_cell(PAPER_CELL)
    run = wingalign.simulate(cell)
    lo, hi = run.joint[:, 0, 0].min(), run.joint[:, 0, 0].max()  # P1.x
    p = tmp_path / "stroke.toml"
    stroke = f'stroke = [["{lo * 1e3 - 3} mm", "{hi * 1e3 + 2} mm"], ["0 m", "2 m"], ["0 m", "2 m"]]'
    p.write_text(paper_text().replace('name = "P1"\n', 'name = "P1"\n' + stroke + "\n"))
    rows = rp.limit_rows(wingalign.simulate(wingalign.load_cell(p)))
    r = next(r for r in rows if (r.positioner, r.axis, r.quantity) == ("P1", "x", "stroke"))
    assert r.margin == pytest.approx(2.0, abs=1e-6) and not r.broken


def test_page_offline_once_plotly_and_provenance(tmp_path, paper_run):
    page = rp.build_report(paper_run)
    # nothing fetched: no external script, stylesheet or import
    assert not re.search(r"<script[^>]*\bsrc\s*=", page, re.I)
    assert not re.search(r"<link[^>]*\bhref\s*=\s*[\"']?(https?:)?//", page, re.I)
    assert not re.search(r"@import|url\(\s*[\"']?(https?:)?//", page[: page.index("<script")], re.I)
    from plotly.offline import get_plotlyjs

    js = get_plotlyjs()
    assert page.count(js[:200]) == 1 and len(js) > 1_000_000  # the bundled plotly.js, inlined once
    size = len(page.encode())
    assert size < len(js) + 2_500_000, f"report is {size / 1e6:.1f} MB"
    digest = hashlib.sha256(PAPER_CELL.read_bytes()).hexdigest()
    assert digest in page and str(PAPER_CELL) in page and f"wingalign {wingalign.__version__}" in page


def test_measurement_and_servo_files_are_shown(tmp_path, paper_run):
    (tmp_path / "measurement.json").write_text(json.dumps({"residuals": {"ERS1": 0.00012, "ERS7": 0.0031}, "rms": 0.0021, "max": 0.0031, "rejected": ["ERS7"]}))
    (tmp_path / "servo.json").write_text(json.dumps({"max_following_error": 4.2e-5, "max_internal_force": 812.0, "fault_at": 5.0, "detected_at": 5.012, "stopped_at": 5.2, "cup_limit_broken": True}))
    t = np.linspace(0, 6, 61)
    cols = ["t"] + [f"{n}_{a}_err" for n in ("P1", "P2", "P3") for a in "xyz"] + ["internal", "pose_err", "state"]
    with open(tmp_path / "servo.csv", "w") as fh:
        fh.write(",".join(cols) + "\n")
        for tk in t:
            fh.write(",".join([f"{tk}"] + [f"{1e-5 * tk}"] * 9 + [f"{100 * tk}", f"{2e-5 * tk}", "run"]) + "\n")
    path = rp.write_report(paper_run, tmp_path)
    page = path.read_text()
    assert "ERS7" in page and "3.1000" in page and "rejected" in page  # residual in mm
    assert "812 N" in page and "0.042 mm" in page and "5.012 s" in page
    figs = json.loads(re.search(r'id="wa-figures">(.*?)</script>', page, re.S).group(1))
    names = [d["name"] for d in figs["wa-plot-servo"]["data"]]
    assert sorted(names) == sorted([f"{n}.{a}" for n in ("P1", "P2", "P3") for a in "xyz"] + ["internal force", "wing position error"])


def test_shipped_tight_cell_report_lists_the_checks_violations(tmp_path):
    from wingalign.check.limits import check_run

    cell = wingalign.load_cell(REPO / "cells" / "paper-2009-tight.toml")
    run = wingalign.simulate(cell)
    chk = check_run(run)
    assert not chk.feasible
    page = rp.build_report(run, check=chk)
    assert '<body data-state="broken">' in page and "NOT FEASIBLE" in page
    table = re.search(r"<table id='violations'>(.*?)</table>", page, re.S).group(1)
    assert table.count("<tr>") == len(chk.violations) + 1  # the header and one row per violation
    rows = [re.findall(r"<td[^>]*>(.*?)</td>", r)[:3] for r in re.findall(r"<tr>(.*?)</tr>", table)[1:]]
    assert rows == [[v["positioner"], v["axis"], v["quantity"]] for v in chk.violations]  # worst first, as the check orders them


def test_bad_servo_csv_names_file_line_and_column(tmp_path, paper_run):
    (tmp_path / "servo.csv").write_text("t,P1_x_err\n0,0\n0.1,abc\n")
    with pytest.raises(rp.ReportError, match=r"servo.csv: line 3, column 'P1_x_err'"):
        rp.write_report(paper_run, tmp_path)


# ---------------------------------------------------------------------------
# command line
# ---------------------------------------------------------------------------


def test_cli_report_writes_everything_in_one_folder(tmp_path):
    out = tmp_path / "out"
    res = runner.invoke(app, ["report", str(PAPER_CELL), "--out", str(out), "--no-figures", "--frames", "20", "--allow-unchecked"])
    assert res.exit_code == 0, res.output
    assert {p.name for p in out.iterdir()} == {"report.html", "trajectory.csv", "summary.json", "manifest.json"}
    res = runner.invoke(app, ["simulate", str(PAPER_CELL), "--out", str(tmp_path / "sim"), "--no-figures", "--report", "--allow-unchecked"])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "sim" / "report.html").stat().st_size > 1_000_000


def test_cli_plan_report_shows_the_fit_residuals(tmp_path):
    U0 = np.array([0.05, 0.06, -0.035, 0.025, -0.022, 0.005])
    P = np.array([[0, 0, 1.3], [1, 0.5, 1.25], [-0.8, 1.2, 1.3], [0.4, -1.6, 1.2], [-0.5, -1.0, 1.22], [0.9, 1.5, 1.3]])
    Q = P @ rot313(*U0[3:]).T + U0[:3]
    Q[2, 0] += 2e-4  # a 0.2 mm error on ERS2
    for name, pts in (("nom.csv", P), ("meas.csv", Q)):
        (tmp_path / name).write_text("name,x,y,z\n" + "".join(f"ERS{i},{x * 1e3:.12g},{y * 1e3:.12g},{z * 1e3:.12g}\n" for i, (x, y, z) in enumerate(pts)))
    out = tmp_path / "plan"
    res = runner.invoke(app, ["plan", "--measured", str(tmp_path / "nom.csv"), str(tmp_path / "meas.csv"), "--out", str(out), "--no-figures", "--report", "--allow-unchecked"])
    # ERS2 is a 14.7-sigma outlier and was not rejected: the plan is a NO-GO, on the page too
    assert res.exit_code == 1, res.output
    m = json.loads((out / "measurement.json").read_text())
    page = (out / "report.html").read_text()
    assert re.search(r'id="verdict" class="verdict broken"[^>]*>NO-GO: point &#x27;ERS2&#x27; is a 14\.\d-sigma outlier', page)
    table = re.search(r'<table id=.residuals.>(.*?)</table>', page, re.S).group(1)
    for name, r in m["residuals"].items():  # each point's residual, in mm
        assert re.search(rf">{name}</td><td[^>]*>{r * 1e3:.4f}<", table)
    worst = max(m["residuals"], key=m["residuals"].get)
    assert worst == "ERS2" and table.index("ERS2") < min(table.index(f"ERS{i}") for i in (0, 1, 3, 4, 5))  # worst first


def test_cli_bad_mesh_exits_2_and_writes_nothing(tmp_path):
    p = tmp_path / "cell.toml"
    p.write_text(paper_text().replace('center_of_mass = ["0 mm", "0 mm", "0 mm"]', 'center_of_mass = ["0 mm", "0 mm", "0 mm"]\nmesh = "missing.stl"'))
    out = tmp_path / "out"
    res = runner.invoke(app, ["report", str(p), "--out", str(out)])
    assert res.exit_code == 2
    assert "wing.mesh = 'missing.stl'" in res.output and not out.exists()
    res = runner.invoke(app, ["report", "--frames", "1", "--out", str(out)])
    assert res.exit_code == 2 and "--frames" in res.output and not out.exists()


# ---------------------------------------------------------------------------
# in a real browser
# ---------------------------------------------------------------------------

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage"]


def _browser_or_skip():
    missing_parts = []
    if not os.access(CHROMIUM, os.X_OK):
        missing_parts.append(f"{CHROMIUM} (Debian package chromium; `make test` installs it)")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        missing_parts.append("playwright (pip, the test extra)")
    if missing_parts:
        missing("the browser: " + " and ".join(missing_parts))  # fails under CI: the browser tests must run


@pytest.fixture(scope="module")
def browser():
    _browser_or_skip()
    from playwright.sync_api import sync_playwright

    profile = tempfile.mkdtemp(prefix="wingalign-chromium-")
    with sync_playwright() as pw:
        ctx = pw.chromium.launch_persistent_context(profile, executable_path=CHROMIUM, headless=True, args=FLAGS, viewport={"width": 1400, "height": 900})
        try:
            yield ctx
        finally:
            ctx.close()
            shutil.rmtree(profile, ignore_errors=True)


def _open(ctx, path: Path):
    page = ctx.new_page()
    log = {"errors": [], "requests": []}
    page.on("console", lambda m: log["errors"].append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: log["errors"].append(str(e)))
    page.on("request", lambda r: log["requests"].append(r.url))
    page.goto(path.as_uri())
    page.wait_for_function("document.body.getAttribute('data-ready') === '1'", timeout=60_000)
    return page, log


WING_XYZ = """() => { const gd = document.getElementById('wa-scene');
  const m = JSON.parse(document.getElementById('wa-meta').textContent).scene;
  const tr = gd.data[m.wing];
  return {name: tr.name, active: gd.layout.sliders[0].active, x: Array.from(tr.x), y: Array.from(tr.y), z: Array.from(tr.z)}; }"""


EVENT_LOG = """() => { window.waAnimated = 0; window.waFrames = 0; window.waEvents = []; const gd = document.getElementById('wa-scene');
  gd.on('plotly_animated', () => window.waAnimated++);
  gd.on('plotly_animatingframe', () => window.waFrames++);
  ['plotly_buttonclicked', 'plotly_sliderchange', 'plotly_animatingframe', 'plotly_animated', 'plotly_animationinterrupted'].forEach(
    n => gd.on(n, e => window.waEvents.push(n.slice(7) + '@' + (performance.now() | 0) + (e && e.name ? ':' + e.name : '')))); }"""


def _wait(page, condition: str, timeout: float = 60_000):
    """Wait for a JS condition; on a timeout, fail with the 3D view's event log (slider, frames, buttons)."""
    from playwright.sync_api import TimeoutError as PWTimeout

    try:
        page.wait_for_function(f"() => {condition}", timeout=timeout)
    except PWTimeout:
        state = page.evaluate("() => [document.getElementById('wa-scene').layout.sliders[0].active, (window.waEvents || []).join(' ')]")
        pytest.fail(f"timed out waiting for {condition}; slider at {state[0]}; events: {state[1]}")


PLAYED = """() => { const gd = document.getElementById('wa-scene');
  const m = JSON.parse(document.getElementById('wa-meta').textContent).scene; const tr = gd.data[m.wing];
  return {frames: window.waFrames, frame: gd._fullLayout._currentFrame, x: Array.from(tr.x), y: Array.from(tr.y), z: Array.from(tr.z)}; }"""


def _expected_wing(run, time):
    """Polygon of the attachment points at ``time``, from the planned posture (SPEC's quintic)."""
    mv = run.cell.move
    s = time / mv.duration
    U = mv.start + (mv.target - mv.start) * (10 * s**3 - 15 * s**4 + 6 * s**5)
    q = run.cell.attach @ rot313(*U[3:]).T + U[:3]
    return q[rf.wing_outline(run.cell)]


def _nonblank(png: bytes) -> tuple[float, int]:
    """Pixel spread and number of distinct colours of the middle of a screenshot (away from the legend)."""
    import matplotlib.image as mpimg

    im = mpimg.imread(io.BytesIO(png))[..., :3]
    h, w = im.shape[:2]
    im = im[h // 5 : 4 * h // 5, w // 3 : 2 * w // 3]
    colours = np.unique((im.reshape(-1, 3)[::5] * 255).astype(np.uint8), axis=0)
    return float(im.std()), len(colours)


def test_browser_paper_report_renders_and_animates(browser, tmp_path, paper_run):
    path = rp.write_report(paper_run, tmp_path)
    page, log = _open(browser, path)
    N = paper_run.cell.n
    # 3D view: floor, 3 {F} axes, per positioner its rail and moving stack, end-effectors, wing outline and surface, 3 {M} axes
    n3d = page.evaluate("() => document.getElementById('wa-scene').data.length")
    assert n3d == 1 + 3 + 2 * N + 1 + 2 + 3
    assert page.evaluate("() => document.querySelectorAll('#wa-scene canvas').length") >= 1
    canvas = page.locator("#wa-scene canvas").first
    canvas.scroll_into_view_if_needed()
    std, ncol = _nonblank(canvas.screenshot())
    assert std > 0.05 and ncol > 50, (std, ncol)  # a rendered WebGL scene, not an empty canvas
    # per-axis plots: 3N curves each (the paper's cell has no limits), drawn as SVG paths
    for q in ("displacement", "speed", "force", "torque"):
        sel = f"#wa-plot-{q}"
        assert page.evaluate(f"() => document.querySelector('{sel}').data.length") == 3 * N
        drawn = page.evaluate(f"() => Array.from(document.querySelectorAll('{sel} .scatterlayer path.js-line')).filter(p => ((p.getAttribute('d') || '').match(/L/g) || []).length >= 3).length")
        assert drawn == 3 * N
    # the slider: a real mouse click at 3/4 of its rail moves the wing to that frame's posture
    before = page.evaluate(WING_XYZ)
    assert before["name"] == "wing" and before["active"] == 0
    np.testing.assert_allclose(np.array([before["x"], before["y"], before["z"]]).T, _expected_wing(paper_run, 0.0), atol=2e-6)
    rail = page.locator("#wa-scene .slider-rail-touch-rect")
    rail.scroll_into_view_if_needed()
    bb = rail.bounding_box()
    page.evaluate(EVENT_LOG)
    page.mouse.click(bb["x"] + 0.75 * bb["width"], bb["y"] + bb["height"] / 2)
    _wait(page, "window.waAnimated > 0 && document.getElementById('wa-scene').layout.sliders[0].active > 0")
    after = page.evaluate(WING_XYZ)
    times = json.loads(page.evaluate("() => document.getElementById('wa-meta').textContent"))["scene"]["frame_times"]
    assert 60 <= after["active"] <= 90
    got = np.array([after["x"], after["y"], after["z"]]).T
    np.testing.assert_allclose(got, _expected_wing(paper_run, times[after["active"]]), atol=2e-6)
    assert np.abs(got - np.array([before["x"], before["y"], before["z"]]).T).max() > 0.02  # moved by centimetres
    # play moves it on by itself; pause stops it
    buttons = page.locator("#wa-scene .updatemenu-button")
    assert buttons.count() == 2
    frames_before = page.evaluate("() => window.waFrames")
    buttons.nth(0).click()  # ▶ Play
    _wait(page, f"window.waFrames >= {frames_before + 3}")  # three frames played by themselves
    buttons.nth(1).click()  # ❚❚ Pause
    page.wait_for_timeout(500)
    still = page.evaluate(PLAYED)
    page.wait_for_timeout(800)
    again = page.evaluate(PLAYED)
    assert again == still  # paused: no more frames, the wing stays
    k = int(still["frame"])
    assert k > after["active"]  # played on from where the slider was
    got = np.array([still["x"], still["y"], still["z"]]).T
    np.testing.assert_allclose(got, _expected_wing(paper_run, times[k]), atol=2e-6)  # along the planned motion
    assert log["errors"] == []
    assert all(u.startswith("file://") or u.startswith("data:") for u in log["requests"]), log["requests"]
    assert page.evaluate("() => document.body.dataset.state") == "unchecked"
    page.close()


def test_browser_report_of_a_broken_limit_shows_it_broken(browser, tmp_path):
    cell = wingalign.load_cell(tight_cell_file(tmp_path, 30.0))  # P3.z motor needs ~42 N mm
    run = wingalign.simulate(cell)
    peak = np.abs(run.torque[:, 2, 2]).max() * 1e3
    assert peak > 30.0
    out = tmp_path / "tight"
    res = runner.invoke(app, ["report", str(cell.source), "--out", str(out), "--no-figures", "--frames", "30"])
    assert res.exit_code == 1, res.output  # the report's verdict is the command's: NO-GO
    page, log = _open(browser, out / "report.html")
    assert page.evaluate("() => document.body.dataset.state") == "broken"
    assert page.locator("#verdict").inner_text().startswith("NO-GO: P3.z torque")
    cell_txt = page.locator('#limits td.broken [data-axis="P3.z"][data-quantity="torque"]').inner_text()
    assert float(cell_txt) == pytest.approx(peak, rel=1e-3)
    # torque plot: 9 curves + the limit lines (+-1 N m on x and y, +-30 N mm on z) + the red cross
    traces = page.evaluate("() => document.getElementById('wa-plot-torque').data.map(t => t.name)")
    assert traces.count("limit") == 6 and traces.count("broken limit") >= 1 and len(traces) == 9 + 6 + traces.count("broken limit")
    assert page.evaluate("() => document.getElementById('wa-scene').data.length") == 16
    assert log["errors"] == []
    page.close()


def test_browser_mesh_cell_report(browser, tmp_path):
    cell = wingalign.load_cell(MESH_CELL)
    run = wingalign.simulate(cell)
    path = rp.write_report(run, tmp_path, frames=40)
    page, log = _open(browser, path)
    names = page.evaluate("() => document.getElementById('wa-scene').data.map(t => t.name)")
    assert "wing mesh" in names and len(names) == 17
    nv = page.evaluate("() => { const gd = document.getElementById('wa-scene'); const t = gd._fullData.find(t => t.name === 'wing mesh'); return [t.x.length, t.i.length]; }")
    m = rp.load_cell_mesh(cell)
    assert nv == [len(m.vertices), len(m.faces)]
    assert log["errors"] == []
    page.close()
