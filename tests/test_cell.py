"""Bad cell files: every error names the file, the key path and the value; the command
line exits with 2 and creates no output folder. Key paths are zero-based, with the
positioner's name in brackets where it is known: ``positioner[1] (P2).lead[1]``."""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from cells import cell_dict, paper_dict, positioner, write_cell
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import wingalign
from wingalign.model.cell import CellError, load_cell, parse_cell
from wingalign.cli import app
from wingalign.model.errors import InputError

runner = CliRunner()


def _set(d, path, value):
    for p in path[:-1]:
        d = d[p]
    d[path[-1]] = value


def _pop(d, path):
    for p in path[:-1]:
        d = d[p]
    del d[path[-1]]


def _mut(path, value):
    return lambda d: _set(d, path, value)


def _collinear(d):
    for i, p in enumerate(d["positioner"]):
        p["attach"] = [f"{100 * i} mm", f"{200 * i} mm", f"{-50 * i} mm"]


# (id, change of the paper's dict, key path the message must name, value it must quote)
CASES = [
    ("unknown-top-key", lambda d: d.update(extra=1), "extra: unknown key", "1"),
    ("unknown-positioner-key", _mut(("positioner", 1, "colour"), "red"), "positioner[1] (P2).colour: unknown key", "'red'"),
    ("unknown-base-key", _mut(("positioner", 2, "base", "pitch"), "1 deg"), "positioner[2] (P3).base.pitch: unknown key", "'1 deg'"),
    ("unknown-move-key", _mut(("move", "speed"), "1 mm/s"), "move.speed: unknown key", "'1 mm/s'"),
    ("missing-wing-mass", lambda d: _pop(d, ("wing", "mass")), "wing.mass: missing key", None),
    ("missing-lead", lambda d: _pop(d, ("positioner", 2, "lead")), "positioner[2] (P3).lead: missing key", None),
    ("missing-move", lambda d: _pop(d, ("move",)), "move: missing key", None),
    ("missing-duration", lambda d: _pop(d, ("move", "duration")), "move.duration: missing key", None),
    ("two-positioners", lambda d: d["positioner"].pop(), "positioner = ['P1', 'P2']", "at least 3 positioners, got 2"),
    ("no-positioner", lambda d: d.update(positioner=[]), "positioner = []", "at least 3 positioners, got 0"),
    ("duplicate-name", _mut(("positioner", 2, "name"), "P1"), "positioner[2] (P1).name = 'P1'", "the same name as positioner[0] (P1) ignoring case"),
    ("zero-wing-mass", _mut(("wing", "mass"), "0 kg"), "wing.mass = '0 kg'", "positive"),
    ("negative-wing-mass", _mut(("wing", "mass"), -500), "wing.mass = -500", "positive"),
    ("negative-slide-mass", _mut(("positioner", 1, "masses", 2), "-35 kg"), "positioner[1] (P2).masses[2] = '-35 kg'", "positive"),
    ("zero-lead", _mut(("positioner", 1, "lead", 1), "0 mm"), "positioner[1] (P2).lead[1] = '0 mm'", "positive"),
    ("negative-lead", _mut(("positioner", 0, "lead", 2), -0.005), "positioner[0] (P1).lead[2] = -0.005", "positive"),
    ("zero-reduction", _mut(("positioner", 2, "reduction", 2), 0.0), "positioner[2] (P3).reduction[2] = 0.0", "positive"),
    ("inertia-asymmetric", _mut(("wing", "inertia"), [[780, 10, 0], [0, 750, 0], [0, 0, 830]]), "wing.inertia = [[780, 10, 0], [0, 750, 0], [0, 0, 830]]", "symmetric"),
    ("inertia-negative", _mut(("wing", "inertia", 1), "-750 kg*m^2"), "wing.inertia = ['780 kg*m^2', '-750 kg*m^2', '830 kg*m^2']", "positive definite"),
    ("inertia-zero", _mut(("wing", "inertia", 2), 0), "wing.inertia = ['780 kg*m^2', '750 kg*m^2', 0]", "positive definite"),
    ("inertia-indefinite", _mut(("wing", "inertia"), [[700, 800, 0], [800, 700, 0], [0, 0, 830]]), "wing.inertia = [[700, 800, 0], [800, 700, 0], [0, 0, 830]]", "positive definite"),
    ("inertia-no-rigid-body", _mut(("wing", "inertia"), [100, 100, 830]), "wing.inertia = [100, 100, 830]", "triangle inequality"),
    ("collinear", _collinear, "positioner[*].attach = [[0.0, 0.0, 0.0], [100.0, 200.0, -50.0], [200.0, 400.0, -100.0]] mm", "collinear"),
    ("nan-attach", _mut(("positioner", 0, "attach", 0), math.nan), "positioner[0] (P1).attach[0] = nan", "not finite"),
    ("inf-mass", _mut(("wing", "mass"), math.inf), "wing.mass = inf", "not finite"),
    ("nan-string", _mut(("move", "from", 4), "nan rad"), "move.from[4] = 'nan rad'", "not finite"),
    ("inf-duration", _mut(("move", "duration"), "inf s"), "move.duration = 'inf s'", "not finite"),
    ("mass-as-length", _mut(("positioner", 1, "lead", 1), "5 kg"), "positioner[1] (P2).lead[1] = '5 kg'", "not a length"),
    ("length-as-mass", _mut(("wing", "mass"), "500 mm"), "wing.mass = '500 mm'", "not a mass"),
    ("length-as-angle", _mut(("move", "to", 3), "2 mm"), "move.to[3] = '2 mm'", "not an angle"),
    ("mass-as-inertia", _mut(("wing", "inertia", 0), "780 kg"), "wing.inertia[0] = '780 kg'", "not an inertia"),
    ("zero-duration", _mut(("move", "duration"), "0 s"), "move.duration = '0 s'", "positive"),
    ("negative-duration", _mut(("move", "duration"), -20), "move.duration = -20", "positive"),
    ("zero-rate", _mut(("move", "rate"), "0 Hz"), "move.rate = '0 Hz'", "positive"),
    ("negative-rate", _mut(("move", "rate"), "-100 Hz"), "move.rate = '-100 Hz'", "positive"),
    ("rate-as-time", _mut(("move", "rate"), "100 s"), "move.rate = '100 s'", "not a frequency"),
    ("unreadable-unit", _mut(("move", "rate"), "fast"), "move.rate = 'fast'", "cannot read"),
    ("boolean-number", _mut(("wing", "mass"), True), "wing.mass = True", "boolean"),
]


@pytest.mark.parametrize("change, key, value", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_cell_file_names_file_key_and_value(tmp_path, change, key, value):
    d = paper_dict()
    change(d)
    path = write_cell(tmp_path, d, "bad-cell.toml")
    with pytest.raises(CellError) as info:
        load_cell(path)
    assert isinstance(info.value, InputError)
    msg = str(info.value)
    assert msg.startswith(f"{path}: ") and key in msg and (value is None or value in msg), msg
    # the command line: exit 2, the same message on stderr, no output folder
    out = tmp_path / "out"
    res = runner.invoke(app, ["simulate", str(path), "--out", str(out)])
    assert res.exit_code == 2, res.output
    assert key in res.stderr and str(path) in res.stderr and (value is None or value in res.stderr)
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad-cell.toml"]


def test_invalid_toml_names_the_file_and_line(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("[cell]\nname = \"x\"\ngravity = = 9.81\n")
    with pytest.raises(CellError, match="line 3") as info:
        load_cell(path)
    assert str(info.value).startswith(f"{path}: not a valid TOML file")
    res = runner.invoke(app, ["simulate", str(path), "--out", str(tmp_path / "out")])
    assert res.exit_code == 2 and "not a valid TOML file" in res.stderr and not (tmp_path / "out").exists()


def test_missing_file_is_named_even_with_brackets_in_its_path(tmp_path):
    """A path like cells/[draft]/x.toml must reach the terminal whole (no markup eaten)."""
    path = tmp_path / "[draft]" / "nowhere.toml"
    with pytest.raises(CellError, match="cannot read the cell file"):
        load_cell(path)
    res = runner.invoke(app, ["simulate", str(path), "--out", str(tmp_path / "out")])
    assert res.exit_code == 2
    assert f"{path}: cannot read the cell file" in res.stderr
    assert not (tmp_path / "out").exists()


def test_values_in_brackets_reach_the_terminal(tmp_path):
    d = paper_dict()
    d["wing"]["extra"] = [math.inf, 1.0]
    path = write_cell(tmp_path, d)
    res = runner.invoke(app, ["simulate", str(path), "--out", str(tmp_path / "out")])
    assert res.exit_code == 2 and "wing.extra: unknown key (value [inf, 1.0])" in res.stderr, res.stderr


def test_the_installed_command_exits_2(tmp_path):
    """The real console script, in a fresh process (not only the in-process runner)."""
    d = paper_dict()
    d["positioner"][1]["lead"][1] = "5 kg"
    path = write_cell(tmp_path, d)
    exe = [sys.executable, "-c", "from wingalign.cli import main; main()"]
    p = subprocess.run(exe + ["simulate", str(path), "--out", str(tmp_path / "out")], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    assert "positioner[1] (P2).lead[1] = '5 kg'" in p.stderr and str(path) in p.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("opt", [["--rate", "0"], ["--rate", "-10"], ["--rate", "nan"], ["--rate", "inf"], ["--duration", "0"], ["--path", "spiral"]])
def test_bad_command_line_options_exit_2(tmp_path, opt):
    out = tmp_path / "out"
    res = runner.invoke(app, ["simulate", "--out", str(out), *opt])
    assert res.exit_code == 2, res.output
    assert opt[0] in res.stderr and not out.exists()


# ---------------------------------------------------------------------------
# Property tests
# ---------------------------------------------------------------------------

# (path in the dict, key path in the message, kind)
KIND_KEYS = [
    (("wing", "mass"), "wing.mass", "mass"),
    (("wing", "inertia", 1), "wing.inertia[1]", "inertia"),
    (("wing", "center_of_mass", 2), "wing.center_of_mass[2]", "length"),
    (("positioner", 1, "attach", 0), "positioner[1] (P2).attach[0]", "length"),
    (("positioner", 2, "masses", 1), "positioner[2] (P3).masses[1]", "mass"),
    (("positioner", 0, "lead", 2), "positioner[0] (P1).lead[2]", "length"),
    (("positioner", 1, "rotor_inertia", 2), "positioner[1] (P2).rotor_inertia[2]", "inertia"),
    (("positioner", 2, "base", "yaw"), "positioner[2] (P3).base.yaw", "angle"),
    (("positioner", 0, "base", "origin", 1), "positioner[0] (P1).base.origin[1]", "length"),
    (("move", "from", 1), "move.from[1]", "length"),
    (("move", "to", 4), "move.to[4]", "angle"),
    (("move", "duration"), "move.duration", "time"),
    (("move", "rate"), "move.rate", "frequency"),
    (("cell", "gravity"), "cell.gravity", "acceleration"),
]
UNITS = {
    "length": ["mm", "m", "inch", "km"],
    "mass": ["kg", "g", "lb"],
    "inertia": ["kg*m^2", "g*cm^2", "kg*mm^2"],
    "time": ["s", "ms", "min"],
    "frequency": ["Hz", "kHz"],
    "angle": ["deg", "rad"],
    "acceleration": ["m/s^2", "mm/s^2"],
    "force": ["N", "kN"],
    "speed": ["m/s", "mm/s"],
}


@st.composite
def wrong_kind(draw):
    path, key, kind = draw(st.sampled_from(KIND_KEYS))
    other = draw(st.sampled_from(sorted(k for k in UNITS if k != kind)))
    unit = draw(st.sampled_from(UNITS[other]))
    x = draw(st.floats(0.1, 1e4, allow_nan=False).map(lambda v: float(f"{v:.4g}")))
    return path, key, kind, f"{x} {unit}"


@settings(max_examples=60, deadline=None)
@given(wrong_kind())
def test_unit_of_the_wrong_kind_is_named(case):
    path, key, kind, value = case
    d = paper_dict()
    _set(d, path, value)
    with pytest.raises(CellError) as info:
        parse_cell(d, source="wrong-unit.toml")
    msg = str(info.value)
    article = "an" if kind[0] in "aeiou" else "a"
    assert f"wrong-unit.toml: {key} = {value!r}: {value!r} is not {article} {kind}" in msg, msg


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(KIND_KEYS), st.sampled_from([math.nan, math.inf, -math.inf, "nan", "inf", "-inf"]))
def test_nan_and_inf_are_named(entry, bad):
    path, key, kind = entry
    value = bad if not isinstance(bad, str) else f"{bad} {UNITS[kind][0]}"
    d = paper_dict()
    _set(d, path, value)
    with pytest.raises(CellError) as info:
        parse_cell(d, source="nan.toml")
    msg = str(info.value)
    assert f"nan.toml: {key} = {value!r}" in msg and "not finite" in msg, msg


coord = st.floats(-2000, 2000, allow_nan=False)


@settings(max_examples=50, deadline=None)
@given(
    p0=st.tuples(coord, coord, coord),
    direction=st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)),
    t0=st.floats(-3000, 0),
    gaps=st.lists(st.floats(10, 2000), min_size=2, max_size=4),
    com=st.tuples(coord, coord, coord),
)
def test_collinear_attachments_are_rejected(p0, direction, t0, gaps, com):
    u = np.array(direction)
    u = u / np.linalg.norm(u) if np.linalg.norm(u) > 0.2 else np.array([0.6, -0.8, 0.0])
    t = t0 + np.concatenate([[0.0], np.cumsum(gaps)])  # 3 to 5 distinct points, >= 10 mm apart
    pts = np.array(p0) + t[:, None] * u  # mm, on one line
    P = [positioner(f"P{i + 1}", p) for i, p in enumerate(pts)]
    with pytest.raises(CellError, match=r"^line\.toml: positioner\[\*\]\.attach = .* mm: the attachment points are collinear"):
        parse_cell(cell_dict(P, com_mm=com), source="line.toml")
    # the same points with one moved off the line by 25 % of its length hold a wing (nearly collinear ones are refused:
    # tests/test_refusals.py)
    n = np.cross(u, [1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 * np.linalg.norm(u) else np.cross(u, [0.0, 1.0, 0.0])
    P[0] = positioner("P1", pts[0] + 0.25 * (t[-1] - t[0]) * n / np.linalg.norm(n))
    assert parse_cell(cell_dict(P, com_mm=com)).n == len(pts)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(-1000, 1000), min_size=3, max_size=3), st.integers(0, 2), st.floats(-1000, 0))
def test_inertia_that_is_not_positive_definite_is_rejected(diag, k, bad):
    """A symmetric tensor with a non-positive principal moment, in random axes."""
    ev = np.abs(np.array(diag)) + 100.0
    ev[k] = bad
    Q = np.linalg.qr(np.random.default_rng(abs(hash(tuple(diag))) % 2**32).normal(size=(3, 3)))[0]
    I = Q @ np.diag(ev) @ Q.T
    I = (I + I.T) / 2
    d = cell_dict(inertia=I.tolist())
    with pytest.raises(CellError, match=r"^<test>: wing\.inertia = .*positive definite"):
        parse_cell(d, source="<test>")


def test_api_reexports():
    assert wingalign.CellError is CellError and issubclass(CellError, wingalign.InputError)
