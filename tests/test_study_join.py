"""A study aligned to the part the wing joins: the study file's [join] table spreads the
mating part's error; each run's rows say where the characteristics truly ended."""
from __future__ import annotations

import numpy as np
import pytest
from paths import REPO

from wingalign.study.draw import draw
from wingalign.study.runner import MATING_COLUMNS, run_one
from wingalign.study.spec import StudyFileError, parse_spec

POINTS = str(REPO / "examples" / "wing-nominal.csv")
JOIN = str(REPO / "examples" / "join.toml")
STUDY = {"points": {"file": POINTS}, "join": {"file": JOIN, "error": ["1 mm", "1 mm", "1 mm", "0.5 mrad", "0.5 mrad", "0.5 mrad"]},
         "study": {"max_iterations": 3}}


def test_runs_spread_the_mating_error_and_end_in_the_zones(limits_cell):
    spec = parse_spec(STUDY)
    rows = [run_one(limits_cell.with_move(duration=2.0), spec, 11, i) for i in range(2)]
    errs = np.array([[r[c] for c in MATING_COLUMNS] for r in rows])
    assert (np.abs(errs[:, :3]) > 1e-5).all() and (np.abs(errs[:, :3]) < 5e-3).all()  # drawn, millimetres
    for r in rows:
        assert r["error"] == "", r["error"]
        if r["outcome"] == "in_tolerance":
            assert r["final_zone_fraction"] <= 1.0  # from the TRUE postures
        assert np.isfinite(r["final_zone_fraction"])
    assert any(r["outcome"] == "in_tolerance" for r in rows)
    # a run is redone alone with the same draw
    again = draw(limits_cell, spec, 11, 1).mating_error
    np.testing.assert_array_equal(again, errs[1])


def test_a_study_without_a_join_draws_as_before(limits_cell):
    spec = parse_spec({"study": {"max_iterations": 1}})
    a = draw(limits_cell, spec, 5, 3)
    assert a.mating_error is None
    assert spec.join_file is None


@pytest.mark.parametrize("data, message", [
    ({"join": {"error": ["1 mm"] * 3 + ["0.5 mrad"] * 3}}, "need join.file"),
    ({"join": {"file": JOIN}}, "a join needs [points] file"),
    ({"points": {"file": POINTS}, "join": {"file": JOIN, "error": ["1 mm"] * 3}}, "join.error = ['1 mm', '1 mm', '1 mm']: expected 6 values"),
    ({"points": {"file": POINTS}, "join": {"file": JOIN, "spread": 1}}, "join.spread: unknown key"),
    ({"points": {"file": POINTS}, "join": {"file": JOIN, "error": ["-1 mm"] + ["1 mm"] * 2 + ["0.5 mrad"] * 3}}, "every sigma must be >= 0"),
])
def test_the_join_table_is_checked(data, message):
    with pytest.raises(StudyFileError) as e:
        parse_spec(data, source="s.toml")
    assert message in str(e.value) and str(e.value).startswith("s.toml: ")
