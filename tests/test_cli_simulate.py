"""``wingalign simulate`` and the Python API: the output contract (trajectory.csv columns
and rows, summary.json, the figures), atomic writing, options, an N = 4 yawed cell."""
from __future__ import annotations

import json
import struct

import numpy as np
import pytest
from cells import cell_dict, square_cell_dict, write_cell
from typer.testing import CliRunner

import wingalign
from wingalign.report import plots
from wingalign.io import results
from wingalign.cli import app

runner = CliRunner()
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
QUANTITIES = ("q", "s", "v", "a", "force", "torque")


def expected_columns(names):
    """The column order of issue 2, spelled out independently of the code."""
    cols = ["t", "px", "py", "pz", "phi", "theta", "psi"]
    for p in names:
        for a in "xyz":
            cols += [f"{p}_{a}_{q}" for q in QUANTITIES]
    for p in names:
        cols += [f"{p}_fx", f"{p}_fy", f"{p}_fz"]
    return cols + ["internal"]


def read_csv(path):
    with open(path) as fh:
        header = fh.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def _simulate(args):
    res = runner.invoke(app, ["simulate", "--allow-unchecked", *map(str, args)])  # these cells set no limits
    assert res.exit_code == 0, (res.output, res.stderr, res.exception)
    return res


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """A 2 s move of the paper's cell at 50 Hz, written by the command line."""
    tmp = tmp_path_factory.mktemp("small")
    path = write_cell(tmp, cell_dict(name="small", duration=2.0, rate=50.0))
    out = tmp / "out"
    res = _simulate([path, "--out", out])
    return path, out, res


def test_trajectory_csv_contract(small):
    path, out, _ = small
    header, data = read_csv(out / "trajectory.csv")
    assert header == expected_columns(["P1", "P2", "P3"])
    assert header[-1] == "internal"
    assert data.shape == (2 * 50 + 1, len(header))
    col = {c: data[:, k] for k, c in enumerate(header)}
    np.testing.assert_allclose(col["t"], np.linspace(0.0, 2.0, 101), atol=1e-15)
    # the same numbers as the Python API with the commands' engine ("auto"), round-trip exact (17 digits)
    run = wingalign.simulate(wingalign.load_cell(path), engine="auto")
    for i, p in enumerate(run.cell.names):
        for k, a in enumerate("xyz"):
            np.testing.assert_array_equal(col[f"{p}_{a}_q"], run.joint[:, i, k])
            np.testing.assert_array_equal(col[f"{p}_{a}_torque"], run.torque[:, i, k])
            np.testing.assert_array_equal(col[f"{p}_f{a}"], run.contact_force[:, i, k])
            np.testing.assert_allclose(col[f"{p}_{a}_s"], col[f"{p}_{a}_q"] - col[f"{p}_{a}_q"][0], atol=1e-15)
    np.testing.assert_array_equal(data[:, 1:7], run.U)
    # SI: the start posture is the cell's 50 mm, 60 mm, -35 mm, 0.025, -0.022, 0.005 rad
    np.testing.assert_allclose(data[0, 1:7], [0.05, 0.06, -0.035, 0.025, -0.022, 0.005], rtol=1e-15)


def test_summary_json_is_consistent_with_the_csv(small):
    _, out, _ = small
    s = json.loads((out / "summary.json").read_text())
    header, data = read_csv(out / "trajectory.csv")
    col = {c: data[:, k] for k, c in enumerate(header)}
    t = col["t"]
    assert s["samples"] == len(t)
    assert set(s["axes"]) == {f"{p}.{a}" for p in ("P1", "P2", "P3") for a in "xyz"}
    for key, e in s["axes"].items():
        p, a = key.split(".")
        for name, c in (("force", "force"), ("torque", "torque"), ("speed", "v"), ("accel", "a")):
            x = np.abs(col[f"{p}_{a}_{c}"])
            unit = {"force": "N", "torque": "Nm", "speed": "m_s", "accel": "m_s2"}[name]
            assert e[f"peak_{name}_{unit}"] == pytest.approx(x.max(), rel=1e-15)
            assert e[f"peak_{name}_time_s"] == pytest.approx(t[np.argmax(x)], abs=1e-15)
        q = col[f"{p}_{a}_q"]
        assert e["stroke_used_m"] == pytest.approx(q.max() - q.min(), rel=1e-12)
    for p, e in s["positioners"].items():
        mag = np.linalg.norm(np.column_stack([col[f"{p}_f{a}"] for a in "xyz"]), axis=1)
        assert e["peak_contact_force_N"] == pytest.approx(mag.max(), rel=1e-14)


def test_figures_are_pngs_and_the_terminal_shows_peaks(small):
    _, out, res = small
    for name in ("displacement.png", "torque.png"):
        w, h = png_size(out / name)
        assert w > 300 and h > 200
    assert "P3.z" in res.stdout and "peak" in res.stdout
    assert sorted(p.name for p in out.parent.iterdir()) == ["cell.toml", "out"]  # no temporary folder left


def test_rate_option_overrides_the_cell(small, tmp_path):
    path, _, _ = small
    _simulate([path, "--out", tmp_path / "r", "--rate", "20", "--no-figures"])
    _, data = read_csv(tmp_path / "r" / "trajectory.csv")
    assert data.shape[0] == 2 * 20 + 1
    assert not (tmp_path / "r" / "torque.png").exists()


def test_builtin_case_without_a_cell_argument(tmp_path):
    _simulate(["--out", tmp_path / "paper", "--rate", "10", "--no-figures"])
    header, data = read_csv(tmp_path / "paper" / "trajectory.csv")
    assert data.shape == (20 * 10 + 1, 71) and header == expected_columns(["P1", "P2", "P3"])


def test_four_positioners_with_yawed_bases_end_to_end(small, tmp_path):
    path = write_cell(tmp_path, square_cell_dict(duration=2.0, rate=25.0))
    out = tmp_path / "out4"
    _simulate([path, "--out", out])
    header, data = read_csv(out / "trajectory.csv")
    names = ["Q1", "Q2", "Q3", "Q4"]
    assert header == expected_columns(names) and data.shape == (51, 7 + 4 * 18 + 4 * 3 + 1)
    col = {c: data[:, k] for k, c in enumerate(header)}
    # at t = 0 the wing stands still: the four contact forces carry its weight, in {F}
    f0 = np.array([[col[f"{p}_f{a}"][0] for a in "xyz"] for p in names])
    np.testing.assert_allclose(f0.sum(0), [0.0, 0.0, 500.0 * 9.81], atol=1e-8)
    # a grid of N rows: the N = 4 figure is taller than the N = 3 one
    assert png_size(out / "torque.png")[1] > png_size(small[1] / "torque.png")[1]


# ---------------------------------------------------------------------------
# Atomic writing
# ---------------------------------------------------------------------------


def _tree(folder):
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _leftovers(parent, name):
    return [p.name for p in parent.iterdir() if p.name.startswith(f".{name}.")]


@pytest.fixture(scope="module")
def tiny_run():
    return wingalign.simulate(wingalign.load_cell(None), rate=5)


def _broken_figure(*args, **kwargs):
    raise RuntimeError("disk full while drawing")


def test_failure_while_writing_leaves_no_folder(tmp_path, monkeypatch, tiny_run):
    # fails on the last file: trajectory.csv, summary.json, displacement.png are written
    draw = plots.axis_grids

    def torque_breaks(t, names, pages, **kw):
        draw(t, names, pages[:1], **kw)
        assert pages[1]["path"].name == "torque.png"
        _broken_figure()

    monkeypatch.setattr(plots, "axis_grids", torque_breaks)
    out = tmp_path / "res"
    with pytest.raises(RuntimeError, match="disk full"):
        results.write_run(tiny_run, out)
    assert not out.exists()
    assert _leftovers(tmp_path, "res") == []


def test_failure_while_writing_leaves_an_old_folder_untouched(tmp_path, monkeypatch, tiny_run):
    out = tmp_path / "res"
    results.write_run(tiny_run, out)  # an earlier run, with its manifest
    before = _tree(out)
    monkeypatch.setattr(plots, "axis_grids", _broken_figure)
    with pytest.raises(RuntimeError):
        results.write_run(tiny_run, out, force=True)
    assert _tree(out) == before
    assert _leftovers(tmp_path, "res") == []


def test_interrupt_inside_the_atomic_folder(tmp_path):
    out = tmp_path / "res"
    with pytest.raises(KeyboardInterrupt):
        with results.atomic_folder(out) as tmp:
            (tmp / "trajectory.csv").write_text("half")
            raise KeyboardInterrupt
    assert not out.exists() and _leftovers(tmp_path, "res") == []


def test_one_run_per_folder_refused_or_replaced_whole(tmp_path, tiny_run):
    from wingalign.model.errors import InputError

    out = tmp_path / "res"
    results.write_run(tiny_run, out, figures=False)
    (out / "report.html").write_text("an old report saying FEASIBLE\n")  # e.g. written by an earlier run
    with pytest.raises(InputError, match="holds the results of another run.*--force"):
        results.write_run(tiny_run, out, figures=False)
    results.write_run(tiny_run, out, figures=False, force=True)
    assert not (out / "report.html").exists()  # replaced together: no old file beside the new ones
    man = json.loads((out / "manifest.json").read_text())
    assert {f["path"] for f in man["files"]} == {"trajectory.csv", "summary.json"}
    assert _leftovers(tmp_path, "res") == []


def test_a_folder_that_is_not_a_results_folder_is_never_replaced(tmp_path, tiny_run):
    from wingalign.model.errors import InputError

    out = tmp_path / "res"
    out.mkdir()
    (out / "notes.txt").write_text("mine\n")
    for force in (False, True):
        with pytest.raises(InputError, match="not a wingalign results folder"):
            results.write_run(tiny_run, out, figures=False, force=force)
    assert (out / "notes.txt").read_text() == "mine\n" and sorted(p.name for p in out.iterdir()) == ["notes.txt"]


def test_command_line_failure_while_writing_leaves_no_folder(tmp_path, monkeypatch):
    monkeypatch.setattr(plots, "axis_grids", _broken_figure)
    out = tmp_path / "res"
    res = runner.invoke(app, ["simulate", "--out", str(out), "--rate", "5", "--allow-unchecked"])
    # an unexpected exception is an internal error: one line, the details in a file, exit 70
    assert res.exit_code == 70 and "internal error (RuntimeError: disk full while drawing); details in" in res.stderr
    assert "Traceback" not in res.stderr
    assert not out.exists() and _leftovers(tmp_path, "res") == []


# ---------------------------------------------------------------------------
# Python API
# ---------------------------------------------------------------------------


def test_python_api_shapes_and_tables():
    cell = wingalign.load_cell(None)
    assert isinstance(cell, wingalign.Cell) and cell.name == "paper-2009"
    run = wingalign.simulate(cell, rate=1000)
    T = 20 * 1000 + 1
    assert run.t.shape == (T,) and run.U.shape == (T, 6)
    for name in ("joint", "displacement", "velocity", "acceleration", "force", "torque", "contact_force"):
        a = getattr(run, name)
        assert a.shape == (T, 3, 3) and a.dtype == np.float64 and np.isfinite(a).all(), name
    assert wingalign.simulate(cell).t.shape == (2001,)  # rate=None: the cell's 100 Hz
    cols, data = run.to_table()
    assert cols == expected_columns(cell.names) and data.shape == (T, len(cols))
    frame = run.to_frame()
    assert list(frame.columns) == cols and frame.shape == data.shape
    np.testing.assert_array_equal(frame["P2_y_torque"].to_numpy(), run.torque[:, 1, 1])
    np.testing.assert_array_equal(frame.to_numpy(), data)
