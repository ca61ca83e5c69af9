"""The CSV writer (io.results.write_csv: one string format per block of rows) against numpy's savetxt:
servo.csv (%.12g and a text column) and trajectory.csv / the export (%.17g)."""
from __future__ import annotations

import io
from types import SimpleNamespace

import numpy as np
import pytest

from wingalign.io import results, servo_output


@pytest.mark.parametrize("T", [1, 7, results.CSV_BLOCK_ROWS, results.CSV_BLOCK_ROWS + 3])
def test_servo_csv_is_savetxt_text(tmp_path, T):
    rng = np.random.default_rng(T)
    tab = rng.normal(size=(T, 5)) * 10.0 ** rng.integers(-12, 12, size=(T, 5))
    tab.ravel()[rng.choice(tab.size, size=min(tab.size, 4), replace=False)] = [np.nan, np.inf, -np.inf, -0.0][: min(tab.size, 4)]
    states = np.array(["run", "stopping", "stopped"], dtype=object)[rng.integers(0, 3, T)]
    run = SimpleNamespace(numeric_table=lambda: tab, state_names=lambda: states, columns=["a", "b", "c", "d", "e", "state"])
    servo_output._write_servo_csv(tmp_path / "servo.csv", run)
    buf = io.StringIO()
    np.savetxt(buf, tab, delimiter=",", fmt="%.12g")
    expected = "a,b,c,d,e,state\n" + "".join(f"{ln},{s}\n" for ln, s in zip(buf.getvalue().splitlines(), states))
    assert (tmp_path / "servo.csv").read_text() == expected


@pytest.mark.parametrize("T", [1, 5, results.CSV_BLOCK_ROWS - 1, 2 * results.CSV_BLOCK_ROWS + 1])
def test_numeric_csv_is_savetxt_text_and_round_trips(tmp_path, T):
    rng = np.random.default_rng(T + 1)
    tab = rng.normal(size=(T, 4)) * 10.0 ** rng.integers(-300, 300, size=(T, 4))
    tab[0, 0] = -0.0
    results.write_csv(tmp_path / "t.csv", ["a", "b", "c", "d"], tab)
    buf = io.StringIO()
    np.savetxt(buf, tab, delimiter=",", fmt="%.17g")
    text = (tmp_path / "t.csv").read_text()
    assert text == "a,b,c,d\n" + buf.getvalue()
    back = np.loadtxt(tmp_path / "t.csv", delimiter=",", skiprows=1, ndmin=2)
    assert np.array_equal(back, tab)  # 17 digits: exact


def test_an_empty_table_is_the_header_alone_and_one_column_is_a_column(tmp_path):
    results.write_csv(tmp_path / "e.csv", ["a", "b"], np.empty((0, 2)))
    buf = io.StringIO()
    np.savetxt(buf, np.empty((0, 2)), delimiter=",", header="a,b", comments="")
    assert (tmp_path / "e.csv").read_text() == buf.getvalue() == "a,b\n"
    results.write_csv(tmp_path / "one.csv", ["x"], np.array([1.5, -2.0]))
    assert (tmp_path / "one.csv").read_text() == "x\n1.5\n-2\n"
