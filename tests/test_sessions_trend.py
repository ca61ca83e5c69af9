"""`wingalign sessions trend` and `sessions list`'s filters, on recorded sessions (a real
SQLite file) whose numbers are known, against limits computed by hand."""
from __future__ import annotations

import json

import pytest

from history_kit import add_session
from paths import REPO
from wingalign.session.records import open_records

import subprocess
import sys
import os

ENV = {**os.environ, "PYTHONPATH": str(REPO / "src"), "COLUMNS": "200"}


def cli(*args):
    return subprocess.run([sys.executable, "-m", "wingalign", *args], capture_output=True, text=True, env=ENV, timeout=120)


@pytest.fixture(scope="module")
def db(tmp_path_factory):
    path = tmp_path_factory.mktemp("history") / "records.db"
    rec = open_records(path)
    ids = {
        "a": add_session(rec, "cell-7", 0, [0.9, 0.05]),            # one move, two measurements
        "b": add_session(rec, "cell-7", 1, [0.8, 0.3, 0.07]),       # two moves, three measurements
        "v": add_session(rec, "cell-7", 2, [0.9, 1.0], virtual=True),  # virtual: out of the trend unless asked
        "c": add_session(rec, "cell-7", 3, [0.06], moves=0),         # in tolerance at once
        "d": add_session(rec, "cell-7", 4, [0.7, 0.08], outcome="not_reached"),
        "o": add_session(rec, "cell-9", 4, [0.5, 0.02]),
    }
    rec.close()
    return path, ids


def test_trend_json_limits_by_hand_and_virtual_kept_out(db):
    path, ids = db
    r = cli("sessions", "trend", "cell-7", "--db", str(path), "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert [s["id"] for s in d["sessions"]] == [ids["a"], ids["b"], ids["c"], ids["d"]]
    assert [s["deviation_after"] for s in d["sessions"]] == pytest.approx([0.05e-3, 0.07e-3, 0.06e-3, 0.08e-3])
    assert [s["moves"] for s in d["sessions"]] == [1, 2, 0, 1]
    assert [s["measurements"] for s in d["sessions"]] == [2, 3, 1, 2]
    assert all(s["ended"].startswith("2026-12-0") for s in d["sessions"])
    # x = .05 .07 .06 .08 mm: MR = .02 .01 .02, MR-bar = .05/3; mean .065; limits mean +- 2.66 MR-bar
    mr_bar = 0.05e-3 / 3
    assert d["limits"]["center"] == pytest.approx(0.065e-3)
    assert d["limits"]["ucl"] == pytest.approx(0.065e-3 + 2.66 * mr_bar)
    assert d["limits"]["lcl"] == pytest.approx(0.065e-3 - 2.66 * mr_bar)
    assert all(s["rules"] == [] and not s["virtual"] for s in d["sessions"])
    both = json.loads(cli("sessions", "trend", "cell-7", "--db", str(path), "--json", "--virtual").stdout)
    assert [s["id"] for s in both["sessions"]] == [ids["a"], ids["b"], ids["v"], ids["c"], ids["d"]]
    assert [s["virtual"] for s in both["sessions"]] == [False, False, True, False, False]
    assert both["limits"]["ucl"] != d["limits"]["ucl"]


def test_trend_flags_a_shift_by_the_western_electric_rules(tmp_path):
    path = tmp_path / "r.db"
    rec = open_records(path)
    for day, v in enumerate([0.05, 0.055, 0.05, 0.045, 0.05, 0.055, 0.05, 0.045, 0.05, 0.3]):
        add_session(rec, "cell-3", day, [0.5, v])
    rec.close()
    d = json.loads(cli("sessions", "trend", "cell-3", "--db", str(path), "--json").stdout)
    assert 1 in d["sessions"][-1]["rules"] and d["sessions"][-1]["deviation_after"] > d["limits"]["ucl"]
    # the jump lifts the mean (0.075 mm) above the nine before it: the 8th and 9th below it break rule 4
    assert [s["rules"] for s in d["sessions"][:-1]] == [[]] * 7 + [[4], [4]]
    text = cli("sessions", "trend", "cell-3", "--db", str(path))
    assert text.returncode == 0 and "one point beyond 3 sigma" in text.stdout and "control limits" in text.stdout


def test_list_filters_cell_dates_outcome_and_virtual(db):
    path, ids = db

    def listed(*args):
        r = cli("sessions", "list", "--db", str(path), "--json", *args)
        assert r.returncode == 0, r.stderr
        return [s["id"] for s in json.loads(r.stdout)["sessions"]]

    assert listed() == [ids[k] for k in "abcdo"]
    assert listed("--virtual") == [ids[k] for k in "abvcdo"]
    assert listed("--cell", "cell-9") == [ids["o"]]
    assert listed("--cell", "cell-7", "--since", "2026-12-02", "--until", "2026-12-04", "--virtual") == [ids["b"], ids["v"], ids["c"]]
    assert listed("--outcome", "not_reached") == [ids["d"]]
    r = cli("sessions", "list", "--db", str(path), "--outcome", "finished")
    assert r.returncode == 2 and "--outcome 'finished'" in r.stderr and "Traceback" not in r.stderr
    r = cli("sessions", "list", "--db", str(path), "--since", "yesterday")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    table = cli("sessions", "list", "--db", str(path), "--virtual").stdout
    assert "virtual" in table and "real" in table
