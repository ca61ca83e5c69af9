"""Knowing when the wing is done (issue 20): the measure-or-move rule, the tolerance floor,
--max-measurements and its recorded reasons, and the false accepts of the rule measured on
a small study against the virtual cell's truth (which the session never sees)."""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from paths import REPO

from wingalign.metrology.pointfile import read_points
from wingalign.session.connect import SimSettings, make_link, make_source
from wingalign.session.decide import MEASURE_REASONS, expected_covariance, feasibility, floor
from wingalign.session.loop import align
from wingalign.session.recorder import MemoryRecorder
from wingalign.session.steps import PlanOptions, Setup
from wingalign.session.tolerance import Tolerance
from wingalign.virtual.tracker import TrackerSpec, points_in_cell

START = (3e-3, -2e-3, 2.5e-3, math.radians(0.2), math.radians(-0.15), math.radians(0.1))
NOMINAL = read_points(REPO / "examples" / "wing-nominal.csv")
CELL = REPO / "cells" / "paper-2009-limits.toml"


def _setup(cell, tol=1e-4, **kw):
    return Setup(cell=cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(tol), plan=PlanOptions(duration=3.0), **kw)


def _run(cell, setup, seed=1):
    link, vc = make_link("sim", cell, SimSettings(seed=seed, start_posture=START))
    rec = MemoryRecorder()
    rec.begin_session({})
    before = vc.joint.copy()
    out = align(setup, make_source("sim", vc), link, rec, approve=lambda p, mm: "tester")
    return out, rec, vc, before


def _sigma(setup):
    return TrackerSpec().sigma(points_in_cell(setup.nominal.xyz, setup.target))


def test_the_floor_falls_as_one_over_root_n_and_grows_with_the_range(limits_cell):
    """With a still wing n readings average: the floor of n readings is that of one over
    sqrt(n) (the Gaussian's scale); a tracker twice as far (sigma about 1.9x at the wing)
    raises it."""
    setup = _setup(limits_cell)
    C1 = expected_covariance(setup, _sigma(setup))
    f1, f4 = floor(setup, C1, 1, rtol=1e-4), floor(setup, C1, 4, rtol=1e-4)
    assert f4 == pytest.approx(f1 / 2, rel=1e-3)
    far = TrackerSpec(station=(0.0, -12.0, 1.5)).sigma(points_in_cell(setup.nominal.xyz, setup.target))
    assert floor(setup, expected_covariance(setup, far), 1) > 1.5 * f1


def test_an_unshowable_tolerance_is_refused_before_anything_moves(limits_cell):
    setup = _setup(limits_cell, tol=1e-5, max_measurements=3)
    out, rec, vc, before = _run(limits_cell, setup)
    assert (out.outcome, out.exit_code, out.moves, out.measurements) == ("refused", 2, 0, 1)
    assert np.array_equal(vc.joint, before)  # nothing moved
    assert "cannot be shown" in out.reason and "--max-measurements" in out.reason and "closer station" in out.reason
    assert rec.outcome == ("stopped", out.reason, 2)
    assert [p["kind"] for p in rec.problems] == ["tolerance_floor"]
    # the floor it names is the one feasibility computes, and it is above the tolerance
    C1 = rec.iterations[0]["fit"].covariance
    assert out.feasibility.floor == pytest.approx(floor(setup, C1, 3), rel=1e-9) and out.feasibility.floor > 1e-5


def test_the_refusal_on_the_command_line_is_exit_2_with_nothing_written(tmp_path):
    db = tmp_path / "s.db"
    r = subprocess.run([sys.executable, "-c", "from wingalign.cli import main; main()", "align", str(CELL), "--nominal",
                        str(REPO / "examples" / "wing-nominal.csv"), "--target-posture", "0,0,0,0,0,0", "--db", str(db),
                        "--tolerance", "0.02 mm", "--max-measurements", "2"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 2, r.stderr
    assert "cannot be shown" in r.stderr and "--max-measurements 8 would show" in r.stderr and "Traceback" not in r.stderr
    assert not db.exists()


def test_measurements_are_budgeted_and_each_says_why(limits_cell):
    """0.06 mm with the default tracker: the estimate is built over several readings; every
    tracker use counts towards --max-measurements and records why it was taken and what
    the estimate is made of."""
    for seed, budget in ((1, 6), (2, 2)):
        out, rec, vc, _ = _run(limits_cell, _setup(limits_cell, tol=6e-5, max_measurements=budget), seed=seed)
        assert out.measurements <= budget and out.outcome in ("in_tolerance", "not_reached"), out.reason
        reasons = [it["estimate"]["reason"] for it in rec.iterations if it.get("estimate")]
        assert len(reasons) == out.measurements and reasons[0] == "first" and set(reasons) <= set(MEASURE_REASONS)
        made = [it["estimate"]["made_of"] for it in rec.iterations if it.get("estimate")]
        assert made[0] == ["measurement 1"]
        if out.moves:
            assert reasons[1] == "after a move" and made[1] == ["measurement 1", "move 1", "measurement 2"]
        if out.outcome == "not_reached":
            assert out.measurements == budget and f"--max-measurements {budget}" in out.reason
        for it in rec.iterations:  # the next step in words, for the operator
            if it.get("estimate") and it["step"].startswith("measure:"):
                assert it["estimate"]["still"] >= 1


def test_the_next_step_in_words(limits_cell):
    from wingalign.session.decide import next_step
    from wingalign.session.estimate import MoveUncertainty, first
    from wingalign.session.steps import judge_estimate

    setup = _setup(limits_cell, tol=4e-5)  # one reading exactly on target shows 0.06 mm, not 0.04 mm
    C1 = expected_covariance(setup, _sigma(setup))

    class F:  # a fit exactly on target with the covariance of one reading
        R, X, covariance = np.eye(3), np.zeros(3), C1

    est = first(F, setup.target, "measurement 1")
    dev = judge_estimate(setup, est)
    step = next_step(setup, est, dev, measurements=1, moves=1, max_measurements=5, max_moves=3, move_uncertainty=MoveUncertainty(),
                     needed=3)
    assert step.action == "measure" and step.measure == "to confirm"
    assert step.words == "measure again: 2 of 3 to confirm (4 measurements left)"
    step = next_step(setup, est, dev, measurements=5, moves=1, max_measurements=5, max_moves=3, move_uncertainty=MoveUncertainty())
    assert step.action == "stop"


def test_false_accepts_of_the_rule_on_a_small_study(paper_study):
    """The suite's own small study (0.06 mm, the default tracker, 16 runs): how often the
    session says "in tolerance" for a wing that truly is not, from the virtual truth."""
    from wingalign.study.summary import decisions

    t = paper_study
    n = len(t["index"])
    d = decisions(t)
    shown, truly = np.array(t["in_tolerance"]), np.array(t["true_in_tolerance"])
    np.testing.assert_array_equal(truly, np.array(t["final_deviation_m"]) <= 6e-5)
    assert d["false_accepts"]["runs"] == int((shown & ~truly).sum())
    assert d["false_accepts"]["runs"] <= 1 and d["false_accepts"]["ci_high"] < 0.35
    assert d["shown_in_tolerance"]["runs"] >= n - 2
    assert 2 <= d["measurements_per_run"] <= 5 and all(m >= 1 for m in t["measurements"])
    print(f"{n} runs at 0.06 mm: {d['shown_in_tolerance']['runs']} shown, {d['truly_in_tolerance']['runs']} truly in, "
          f"{d['false_accepts']['runs']} false accepts, {d['measurements_per_run']:.2f} tracker uses per run")


@pytest.fixture(scope="module")
def paper_study():
    from wingalign import load_cell
    from wingalign.study import runner
    from wingalign.study.spec import StudySpec

    return runner.run_study(load_cell(CELL), StudySpec(tolerance=6e-5), 0, range(16), scheduler="serial")


def test_the_study_headline_counts_false_accepts_and_rejects_against_the_truth():
    from wingalign.study.summary import decisions, headline, wilson

    t = {"index": list(range(10)), "in_tolerance": [True] * 8 + [False] * 2, "true_in_tolerance": [True] * 7 + [False, True, False],
         "iterations": [1] * 10, "measurements": [2] * 9 + [5]}
    d = decisions(t)
    assert (d["shown_in_tolerance"]["runs"], d["truly_in_tolerance"]["runs"]) == (8, 8)
    assert (d["false_accepts"]["runs"], d["false_rejects"]["runs"]) == (1, 1)  # run 7 shown but out; run 8 in, not shown
    assert (d["false_accepts"]["ci_low"], d["false_accepts"]["ci_high"]) == wilson(1, 10)
    assert d["false_accepts_of_shown"]["of"] == 8 and d["measurements_per_run"] == pytest.approx(2.3)
    line = headline(d)
    assert "false accepts 1 (10.0 %" in line and "2.30 tracker uses" in line and "shown in tolerance 80.0 %" in line
