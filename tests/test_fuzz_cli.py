"""Property-based fuzzing of the command line (issue 14): random mutations of cell files, point
files, fault specs and option values go through the real CLI (in process, typer's CliRunner).

Every outcome must be a verdict or a refusal: exit 0 or 1 with the verdict in the JSON, or
exit 2 with a one-line ``error:`` message and nothing on stdout and no results folder. Exit 70
(an internal error) and a traceback are failures. The examples are bounded so the suite stays
fast; under CI the draws are deterministic (conftest.py).
"""
from __future__ import annotations

import copy
import json
import tempfile
from pathlib import Path

from cells import cell_dict, to_toml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from wingalign.cli import app

runner = CliRunner()
REPO = Path(__file__).resolve().parents[1]
EX = REPO / "examples"
FUZZ = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


def outcome(args, out: Path | None = None):
    """Run the CLI and check the contract of its outcome; returns the exit code."""
    r = runner.invoke(app, [str(a) for a in args])
    text = (r.stdout or "") + (r.stderr or "")
    assert r.exit_code in (0, 1, 2), (args, r.exit_code, text[-2000:], r.exception)
    assert "Traceback" not in text and "internal error" not in text, (args, text[-2000:])
    if r.exit_code == 2:
        assert r.stdout == "" and r.stderr.startswith("error:") or r.stderr.lstrip().startswith(("Usage:", "╭")), (args, text[-1000:])
        assert out is None or not out.exists(), (args, "exit 2 left output")
    elif "--json" in [str(a) for a in args]:
        doc = json.loads(r.stdout)
        assert doc["verdict"]["exit_code"] == r.exit_code, (args, doc["verdict"])
    return r.exit_code


# ---------------------------------------------------------------------------
# values a user (or an adversary) might type
# ---------------------------------------------------------------------------

NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**450, 10**450), st.sampled_from([0, -1, 1e-300, 1e300, 5e-324]))
UNITS = st.sampled_from(["mm", "m", "kg", "s", "deg", "rad", "N", "N*m", "rpm", "Hz", "kg*m^2", "m/s", "m/s^2", "µm", "", "banana", "m**9", "1/s"])
QUANTITY = st.builds(lambda x, u: f"{x!r} {u}".strip(), st.floats(allow_nan=True, allow_infinity=True), UNITS)
NASTY = st.sampled_from(["9 ** 9 ** 9 kg", "__import__('os')", "[/x]", "$x^$", "</script><!--", "P1\r", "P\t2", "٦١٧ mm", "6_17.07 mm",
                         "1e999 m", "", " ", "nan", "inf mm", "1 mm + 1 m", "(((((m)))))", "m" * 200])
SCALAR = st.one_of(NUMBERS, QUANTITY, NASTY, st.text(max_size=20), st.booleans())
VALUE = st.one_of(SCALAR, st.lists(SCALAR, max_size=7), st.dictionaries(st.text(max_size=8), SCALAR, max_size=3))


def _leaves(d, path=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield from _leaves(v, path + (k,))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield from _leaves(v, path + (i,))
    yield path


BASE = cell_dict(name="fuzz", duration=2.0, rate=20.0)
PATHS = [p for p in _leaves(BASE) if p]


def _set(d, path, value):
    """Set the leaf at ``path``; nothing when an earlier mutation replaced a parent by a scalar."""
    cur = d
    for p in path[:-1]:
        if isinstance(cur, dict) and p in cur or isinstance(cur, list) and isinstance(p, int) and p < len(cur):
            cur = cur[p]
        else:
            return
    if isinstance(cur, list) and isinstance(path[-1], int) and path[-1] < len(cur):
        cur[path[-1]] = value
    elif isinstance(cur, dict):
        cur[path[-1]] = value


def _toml(d) -> str | None:
    try:
        return to_toml(d)
    except (TypeError, ValueError, OverflowError):
        return None


@FUZZ
@given(muts=st.lists(st.tuples(st.sampled_from(PATHS), VALUE), min_size=1, max_size=3))
def test_mutated_cell_files_get_a_verdict_or_a_refusal(muts):
    d = copy.deepcopy(BASE)
    for path, value in muts:
        _set(d, path, value)
    text = _toml(d)
    if text is None:  # not representable as TOML (e.g. a NaN key): nothing to feed the loader
        return
    with tempfile.TemporaryDirectory() as tmp:
        cell = Path(tmp) / "cell.toml"
        cell.write_text(text)
        outcome(["check", cell, "--json"])


@FUZZ
@given(raw=st.binary(max_size=300) | st.text(max_size=300))
def test_arbitrary_bytes_as_a_cell_file(raw):
    with tempfile.TemporaryDirectory() as tmp:
        cell = Path(tmp) / "cell.toml"
        (cell.write_bytes if isinstance(raw, bytes) else cell.write_text)(raw)
        assert outcome(["check", cell, "--json"]) == 2


MEASURED = (EX / "wing-measured.csv").read_text().splitlines()
FIELD = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), NASTY, st.text(max_size=12), st.integers(-10**30, 10**30).map(str))


@FUZZ
@given(edits=st.lists(st.tuples(st.integers(0, len(MEASURED) - 1), st.integers(0, 4), FIELD), min_size=1, max_size=4),
       drop=st.integers(0, len(MEASURED)), dup=st.booleans())
def test_mutated_point_files_get_a_verdict_or_a_refusal(edits, drop, dup):
    lines = [ln.split(",") for ln in MEASURED]
    for row, col, val in edits:
        if col < len(lines[row]):
            lines[row][col] = val
    if drop < len(lines):
        del lines[drop]
    if dup and len(lines) > 2:
        lines.append(lines[2])
    with tempfile.TemporaryDirectory() as tmp:
        meas = Path(tmp) / "m.csv"
        meas.write_text("\n".join(",".join(r) for r in lines) + "\n")
        outcome(["measure", EX / "wing-nominal.csv", meas, "--json"])


FAULT = st.one_of(
    st.builds(lambda p, a, k, t: f"{p}.{a}:{k}@{t}", st.sampled_from(["P1", "P2", "P3", "P9", "p1", "[/x]"]), st.sampled_from(["x", "y", "z", "w"]),
              st.sampled_from(["stall", "lag=0.5mm", "offset=0.2mm", "offset=1e300mm", "lag=-1mm", "runaway"]), st.sampled_from(["0s", "0.1s", "5s", "-1s", "1e300s", "nan s"])),
    st.builds(lambda p, t: f"{p}:release@{t}", st.sampled_from(["P1", "P2", "P3", "P4"]), st.sampled_from(["0s", "0.1s", "0.3s"])),
    st.sampled_from(["estop@0.1s", "estop@", "@", ":", "P1.x:stall@9 ** 9 ** 9 s"]),
    st.text(max_size=20),
)
SERVO_CELL = None


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(faults=st.lists(FAULT, max_size=3))
def test_fault_specs_get_a_verdict_or_a_refusal(faults):
    global SERVO_CELL
    with tempfile.TemporaryDirectory() as tmp:
        if SERVO_CELL is None or not Path(SERVO_CELL).exists():
            SERVO_CELL = Path(tempfile.mkdtemp()) / "servo.toml"
            SERVO_CELL.write_text(to_toml(cell_dict(name="fuzz-servo", duration=0.3, rate=50.0)))
        out = Path(tmp) / "s"
        args = ["servo", SERVO_CELL, "--out", out, "--no-figures", "--json"]
        for f in faults:
            args += ["--fault", f]
        outcome(args, out)


OPTS = st.fixed_dictionaries({}, optional={
    "--rate": st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.sampled_from(["1e9", "0", "-5", "abc", "10"])),
    "--duration": st.one_of(QUANTITY, NASTY, st.sampled_from(["1e7", "1e-300", "2 s", "0.05 min", "5"])),
    "--margin": st.sampled_from(["10%", "0%", "99.9%", "100%", "-1%", "0.1", "%", "1e3%", "٣%"]),
    "--path": st.sampled_from(["euler313", "geodesic", "quaternion", "", "[/x]"]),
    "--distribution": st.sampled_from(["min-norm", "optimal", "best", ""]),
})


@FUZZ
@given(opts=OPTS, cmd=st.sampled_from(["check", "simulate"]))
def test_option_values_get_a_verdict_or_a_refusal(opts, cmd):
    with tempfile.TemporaryDirectory() as tmp:
        cell = Path(tmp) / "cell.toml"
        cell.write_text(to_toml(BASE))
        out = Path(tmp) / "o"
        args = [cmd, cell, "--json", *(["--out", out, "--no-figures"] if cmd == "simulate" else [])]
        for k, v in opts.items():
            args += [k, v]
        outcome(args, out if cmd == "simulate" else None)


@FUZZ
@given(name=st.one_of(NASTY, st.text(min_size=0, max_size=12)))
def test_out_folder_names(name):
    name = name.replace("/", "_")  # a name, not a path elsewhere on the machine
    with tempfile.TemporaryDirectory() as tmp:
        cell = Path(tmp) / "cell.toml"
        cell.write_text(to_toml(BASE))
        code = outcome(["simulate", cell, "--out", Path(tmp) / "x" / name if name not in ("", ".", "..") else name, "--no-figures", "--json",
                        "--allow-unchecked"])
        assert code in (0, 2)
