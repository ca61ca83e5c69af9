"""The join's decision is measure-or-move (issue 25 with issue 20's rule, per zone): the
wing's and the mating part's readings carried as estimates, a noisy reading at a tight
zone measured again rather than chased, a drifting mating part seen and re-estimated,
and no false accept against the virtual truth (the true postures the session never sees).
"""
from __future__ import annotations

import re

import numpy as np
import pytest
from paths import REPO

from test_join_session import ERROR, NOMINAL, START, _true_characteristics
from wingalign.core.rotations import euler313_to_matrix
from wingalign.metrology.fit import closest_euler313
from wingalign.metrology.joinfit import mapped_nominal
from wingalign.session.connect import SimSettings, make_link, make_source
from wingalign.session.join import attach_mating, load_join
from wingalign.session.loop import align
from wingalign.session.recorder import MemoryRecorder
from wingalign.session.resume import session_info
from wingalign.session.steps import PlanOptions, Setup
from wingalign.session.tolerance import Tolerance


def _tight_join(tmp_path, scale):
    """examples/join.toml with every zone scaled by ``scale`` (0.25: 0.05 mm, 0.025 mm across)."""
    (tmp_path / "mating-nominal.csv").write_bytes((REPO / "examples" / "mating-nominal.csv").read_bytes())
    text = re.sub(r"tolerance = \[(.*)\]", lambda m: "tolerance = [" + ", ".join(
        f'"{float(v.strip().strip(chr(34)).split()[0]) * scale:g} mm"' for v in m.group(1).split(",")) + "]",
        (REPO / "examples" / "join.toml").read_text())
    (tmp_path / "join.toml").write_text(text)
    return tmp_path / "join.toml"


def _run(cell, path, *, seed, start=START, drift=None, max_iterations=4, max_measurements=10):
    join = load_join(path, NOMINAL)
    setup = Setup(cell=cell, nominal=NOMINAL, target=np.zeros(6), tolerance=Tolerance(1e-4), plan=PlanOptions(duration=3.0),
                  max_iterations=max_iterations, max_measurements=max_measurements, join=join)
    sim = SimSettings(seed=seed, start_posture=tuple(start), mating_error=tuple(ERROR),
                      mating_drift=None if drift is None else tuple(drift))
    link, vc = make_link("sim", cell, sim)
    attach_mating(vc, join, sim.mating_error, sim.mating_drift)
    rec = MemoryRecorder()
    rec.begin_session(session_info(setup, operator="t", tracker="sim", controller="sim", settings={"sim": sim.to_dict()}))
    out = align(setup, make_source("sim", vc), link, rec, approve=lambda p, m: "t", controller="sim")
    return out, vc, join, rec


def test_a_noisy_join_at_a_tight_zone_measures_again_rather_than_chasing_noise(limits_cell, tmp_path):
    """Zones of 0.05 mm (0.025 mm across) are tighter than one reading shows at the stop
    level: after the correcting move the session measures again and averages (both parts'
    readings: their estimates shrink as 1/n) instead of moving on each noisy reading; a
    move is made only when the offset is more than the uncertainty explains."""
    path = _tight_join(tmp_path, 0.25)
    for seed in (0, 1, 2):
        out, vc, join, rec = _run(limits_cell, path, seed=seed)
        steps = [r["next"] for r in out.iterations]
        assert out.outcome == "in_tolerance" and out.moves <= 3, steps
        assert any(s.startswith("measure again") for s in steps), steps
        moves = [kw for name, kw in rec.log if name == "event" and kw["kind"] == "next_step" and kw["detail"]["action"] == "move"]
        assert len(moves) == out.moves and all("more than the uncertainty explains" in e["detail"]["reason"] for e in moves)
        est, mest = out.last.estimate, out.last.joined.estimate
        assert mest.still == out.measurements >= 3  # the mating part's readings are one estimate
        single = np.trace(np.asarray(out.last.joined.fit.covariance))
        assert np.trace(mest.covariance) == pytest.approx(single / out.measurements, rel=0.25)
        assert est.still >= 2
        assert (np.abs(_true_characteristics(vc, join)) <= join.zone).all()


def test_a_drifting_mating_part_is_seen_and_re_measured(limits_cell, tmp_path):
    """0.15 mm per reading along x: each reading disagrees with the mating part's estimate
    (its consistency test): recorded as moved, its estimate starts again from that reading
    (not averaged with where it was), and the session measures it again every iteration."""
    out, vc, join, rec = _run(limits_cell, REPO / "examples" / "join.toml", seed=3, drift=(0.15e-3, 0, 0, 0, 0, 0),
                              max_iterations=5)
    moved = [p for p in rec.problems if p["kind"] == "mating_moved"]
    assert len(moved) == out.measurements - 1 >= 1, [p["kind"] for p in rec.problems]
    assert "center-box" in moved[0]["message"] and "moved" in moved[0]["message"]
    assert out.last.joined.estimate.reset and out.last.joined.estimate.still == 1
    # the target the session used is where the part is now, not an average of where it was
    R_J, X_J = vc.mating.pose(vc.mating.measurements - 1)
    est_X = out.last.joined.estimate.posture(join.spec.mating_posture)[1]
    assert np.linalg.norm(est_X - X_J) < 0.05e-3


def test_a_still_mating_part_is_not_reported_moved(limits_cell, tmp_path):
    out, _, _, rec = _run(limits_cell, _tight_join(tmp_path, 0.25), seed=1)
    assert out.measurements >= 3
    assert not [p for p in rec.problems if p["kind"] in ("mating_moved", "inconsistent")]


def test_no_false_accept_at_a_tight_zone_against_the_truth(limits_cell, tmp_path):
    """A small study (12 runs) at zones of 0.05 / 0.025 mm: every session shown in
    tolerance has its TRUE characteristics in their zones; and most are shown in."""
    path = _tight_join(tmp_path, 0.25)
    shown = false = 0
    for seed in range(12):
        out, vc, join, _ = _run(limits_cell, path, seed=seed)
        truly = bool((np.abs(_true_characteristics(vc, join)) <= join.zone).all())
        shown += out.outcome == "in_tolerance"
        false += out.outcome == "in_tolerance" and not truly
    assert false == 0
    assert shown >= 10
