"""A sweep of ``study.tolerance`` shows the tolerance floor (issue 20, item 6): per
tolerance, shown in tolerance against truly in tolerance (from the virtual truth), and
below the floor of the tracker and point layout every run refused by the session's own
floor test (before anything moves), counted and said in study.json, sweep.json and the
printed headline; above it none.

The real ``wingalign study`` command (typer's CliRunner), the serial scheduler, the
paper's cell with limits, the default study (virtual tracker 15 um + 6 um/m as 2 sigma,
its four default points, 8 measurements at most: a floor of about 0.024 mm).
"""
from __future__ import annotations

import json

import numpy as np
from typer.testing import CliRunner

from paths import REPO
from wingalign.cli import app

LIMITS_CELL = REPO / "cells" / "paper-2009-limits.toml"
TOLERANCES = (0.01e-3, 0.02e-3, 0.06e-3, 0.1e-3)  # m: two below the floor, two above it


def test_a_tolerance_sweep_refuses_below_the_floor_and_not_above(tmp_path):
    import pyarrow.parquet as pq

    out = tmp_path / "floor"
    r = CliRunner().invoke(app, ["study", str(LIMITS_CELL), "--runs", "2", "--out", str(out), "--scheduler", "serial", "--seed", "3",
                                 "--sweep", "study.tolerance=" + ",".join(f"{t * 1e3:g}mm" for t in TOLERANCES), "--no-figures"])
    assert r.exit_code == 0, r.output
    t = pq.read_table(out / "sweep.parquet").to_pydict()
    tol, floor = np.array(t["grid_study.tolerance"]), np.array(t["tolerance_floor_m"])
    assert sorted(set(tol)) == sorted(TOLERANCES) and len(tol) == 2 * len(TOLERANCES)
    assert np.all((floor > 0.02e-3) & (floor < 0.06e-3)), floor  # the floor of this tracker and layout lies between
    refused = np.array([o == "refused" for o in t["outcome"]])
    # every run refused exactly when its tolerance is below its own floor, and then nothing moved
    np.testing.assert_array_equal(refused, tol < floor)
    assert refused[tol < 0.02e-3 + 1e-12].all() and not refused[tol > 0.05e-3].any()
    assert all(m == 1 and k == 0 for m, k, rf in zip(t["measurements"], t["iterations"], refused) if rf)
    assert all("cannot be shown at 0.95 confidence" in s for s, rf in zip(t["stop_reason"], refused) if rf)
    sweep = json.loads((out / "sweep.json").read_text())
    for p in sweep["points"]:
        d = p["summary"]["decisions"]
        below = p["values"]["study.tolerance"] < 0.024e-3
        assert d["refused"]["runs"] == (2 if below else 0), (p["values"], d["refused"])
        assert d["tolerance_floor_m"] == np.median(floor[tol == p["values"]["study.tolerance"]])
        if below:  # nothing shown in tolerance; the truth still counted (a wing may be truly in, never shown)
            assert d["shown_in_tolerance"]["runs"] == 0 and d["false_accepts"]["runs"] == 0
        else:  # the session's conclusion against the truth, per tolerance
            assert d["shown_in_tolerance"]["runs"] >= 1 and d["false_accepts"]["runs"] == 0
            assert d["truly_in_tolerance"]["runs"] >= d["shown_in_tolerance"]["runs"]
    one = json.loads((out / "point-000" / "study.json").read_text())
    assert one["decisions"]["refused"]["runs"] == 2 and one["quantiles"]["tolerance_floor_m"] is not None
    printed = " ".join(r.output.split())  # the console wraps its lines
    assert printed.count("refused 2 of 2: the tolerance cannot be shown (floor 0.02") == 2
    assert printed.count("refused") == 2
    for p in sweep["points"]:
        d = p["summary"]["decisions"]
        print(p["values"], {k: d[k]["runs"] for k in ("shown_in_tolerance", "truly_in_tolerance", "false_accepts", "refused")},
              f"floor {d['tolerance_floor_m'] * 1e3:.4f} mm, {d['measurements_per_run']:.1f} tracker uses")
