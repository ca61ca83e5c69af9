"""`wingalign study`: the whole alignment session on virtual cells, on Dask.

* A study on a real distributed.LocalCluster of 2 worker processes equals the same study
  run serially, result for result; a run redone alone equals its row.
* Closed-form cases: zero errors -> every run in tolerance after one correcting move;
  only tracker noise -> the true final posture is the target (the moves are exact) and
  the last measurement's deviation is distributed as the fit's covariance says.
* Calibrating first (the virtual cell measured by the tracker at planned configurations)
  takes fewer moves than planning with the cell file.
"""
from __future__ import annotations

import json
import os

import numpy as np
import pytest
from paths import REPO
from typer.testing import CliRunner

from wingalign.cli import app
from wingalign.model.cell import load_cell
from wingalign.study import runner
from wingalign.study.spec import StudySpec


#: a short correction move keeps a run cheap; the physics are the same. The wing starts a
#: few millimetres from its target (see the fixture), so that such moves keep the limits
FAST = dict(duration=4.0, start_half_range=(2e-3, 2e-3, 1e-3, 1e-3, 1e-3, 1e-3))


#: the paper's cell with its limits: a session sends no move that nothing checked
LIMITS_CELL = REPO / "cells" / "paper-2009-limits.toml"


@pytest.fixture(scope="module")
def paper():
    return load_cell(LIMITS_CELL).with_move(start=np.array([3e-3, -2e-3, 2e-3, 1e-3, -1e-3, 5e-4]))


def _same(a: dict, b: dict):
    assert a.keys() == b.keys()
    for k in a:
        x, y = a[k], b[k]
        if k in ("outcome", "stop_reason", "error"):
            assert x == y, k
        else:
            np.testing.assert_array_equal(np.asarray(x, float), np.asarray(y, float), err_msg=k)


def test_local_cluster_equals_serial_result_for_result(paper):
    spec = StudySpec(**FAST)
    serial = runner.run_study(paper, spec, 5, range(6), scheduler="serial")
    dist = runner.run_study(paper, spec, 5, range(6), scheduler="local", workers=2, batch=2)
    _same(serial, dist)
    # a run redone alone, out of its batch, gives its row
    alone = runner.run_study(paper, spec, 5, [4], scheduler="serial")
    _same({k: [v[4]] for k, v in serial.items()}, alone)
    assert len(set(serial["cell_seed"])) == 6


def test_a_running_cluster_by_its_address_gives_the_same_rows(paper):
    """--scheduler tcp://HOST:PORT: a cluster started apart (here a LocalCluster on a free
    port, as `dask scheduler` / `dask worker` would be) runs the same rows."""
    from distributed import LocalCluster

    spec = StudySpec(**FAST)
    serial = runner.run_study(paper, spec, 9, range(3), scheduler="serial")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, scheduler_port=0, dashboard_address=":0", silence_logs=40) as cl:
        assert cl.scheduler_address.startswith("tcp://")
        remote = runner.run_study(paper, spec, 9, range(3), scheduler=cl.scheduler_address, batch=1)
    _same(serial, remote)


def test_zero_errors_reach_tolerance_in_one_move(paper):
    spec = StudySpec(position=0.0, angle=0.0, friction_spread=0.0, gain_spread=0.0, mpe_constant=1e-7, mpe_per_metre=0.0, **FAST)
    t = runner.run_study(paper, spec, 1, range(6), scheduler="serial")
    assert all(t["in_tolerance"]), t["stop_reason"]
    assert t["iterations"] == [1] * 6
    assert max(t["final_deviation_m"]) < 2e-6
    assert not any(t["error"])


def test_only_tracker_noise_final_deviation_matches_the_fit_covariance(paper):
    """No calibration error, no spread: a correction moves the wing by target - measured,
    exactly (the model is the truth), so the wing ends off its target by the error of the
    measurement the last move was planned from: the true final deviation is distributed as
    the fit's covariance says (N(0, C), drawn independently here), and the last
    measurement's deviation adds one more such error (N(0, 2C)). One move and an
    unreachable tolerance: stopping when a measurement says "in tolerance" would select
    the runs whose error happened to be small."""
    from scipy.stats import ks_2samp

    from wingalign.core.rotations import rotvec_to_matrix
    from wingalign.metrology.fit import fit_points
    from wingalign.study.draw import default_points
    from wingalign.virtual.tracker import TrackerSpec, points_in_cell

    spec = StudySpec(position=0.0, angle=0.0, friction_spread=0.0, gain_spread=0.0, tolerance=1e-9, max_iterations=1, **FAST)
    n = 40
    t = runner.run_study(paper, spec, 3, range(n), scheduler="serial")
    assert t["iterations"] == [1] * n and set(t["outcome"]) == {"not_reached"}, t["stop_reason"]
    final = np.array(t["final_deviation_m"])
    measured = np.array(t["measured_deviation_m"])
    # the fit's covariance at the target, from the tracker's sigma at each point
    names, P = default_points(paper)
    Q = points_in_cell(P, paper.move.target)
    sig = TrackerSpec().sigma(Q)
    C = fit_points(names, P, Q, np.einsum("k,ij->kij", sig**2, np.eye(3))).covariance
    rng = np.random.default_rng(0)

    def deviation(d):  # delta = [x, a]: (exp([a]x) R, X + x), at the target (R = I, X = 0)
        return np.linalg.norm(P @ rotvec_to_matrix(d[3:]).T + d[:3] - P, axis=1).max()

    one = np.array([deviation(d) for d in rng.multivariate_normal(np.zeros(6), C, 4000)])
    two = np.array([deviation(d) for d in rng.multivariate_normal(np.zeros(6), 2 * C, 4000)])
    assert ks_2samp(final, one).pvalue > 0.01, (np.median(final), np.median(one))
    assert 0.75 < np.median(final) / np.median(one) < 1.33
    assert ks_2samp(measured, two).pvalue > 0.01, (np.median(measured), np.median(two))


def moves_to_tolerance(t, max_iterations):
    """Correcting moves until in tolerance; a run that never got there counts max + 1."""
    it = np.array(t["iterations"], float)
    return np.where(np.array(t["in_tolerance"], bool), it, max_iterations + 1)


def test_calibrating_first_takes_fewer_moves(paper):
    """The same true cells (0.3 mm, 0.3 mrad), planned with the cell file or with the cell
    calibrated from the virtual tracker's measurements of each: calibrated, the runs need
    fewer moves (a cell-file plan may not even start: its first set-point is more than
    1 mm from the actual joints, which the link refuses)."""
    base = dict(position=3e-4, angle=3e-4, friction_spread=0.0, gain_spread=0.0, max_iterations=3, **FAST)
    n = 10
    plain = runner.run_study(paper, StudySpec(**base), 2, range(n), scheduler="serial")
    cal = runner.run_study(paper, StudySpec(calibrate=True, **base), 2, range(n), scheduler="serial")
    assert plain["cell_seed"] == cal["cell_seed"]  # the same true cells
    m_plain, m_cal = moves_to_tolerance(plain, 3), moves_to_tolerance(cal, 3)
    assert m_cal.mean() < m_plain.mean() and (m_cal <= m_plain).all(), (m_plain, m_cal)  # measured: 2.5 -> 2.0
    assert sum(cal["stopped"]) <= sum(plain["stopped"])
    assert set(cal["calibration_rank"]) == {18}  # b, gamma (12) and the ball set's placement (6)


def test_cli_study_and_sweep(tmp_path):
    out = tmp_path / "s"
    st = tmp_path / "study.toml"
    st.write_text('[study]\nmax_iterations = 2\n[calibration]\nposition = "0.2 mm"\n')
    r = CliRunner().invoke(app, ["study", str(LIMITS_CELL), "--runs", "3", "--out", str(out), "--study", str(st), "--scheduler", "serial",
                                 "--seed", "4", "--sweep", "move.duration=3,5"])
    assert r.exit_code == 0, r.output
    d = json.loads((out / "sweep.json").read_text())
    assert [p["values"]["move.duration"] for p in d["points"]] == [3.0, 5.0]
    import pyarrow.parquet as pq

    t = pq.read_table(out / "sweep.parquet").to_pydict()
    assert len(t["index"]) == 6 and set(t["grid_move.duration"]) == {3.0, 5.0}
    one = json.loads((out / "point-000" / "study.json").read_text())
    assert len(one["tolerance_probability"]) == 3 and one["study"]["max_iterations"] == 2
    assert (out / "point-001" / "histograms.png").exists() and (out / "sweep.png").exists()
    r = CliRunner().invoke(app, ["study", "--runs", "2", "--out", str(tmp_path / "bad"), "--sweep", "nothing=1"])
    assert r.exit_code == 2 and not (tmp_path / "bad").exists()
    # one run redone alone prints the row of the study
    r = CliRunner().invoke(app, ["study", str(LIMITS_CELL), "--study", str(st), "--seed", "4", "--only", "2", "--scheduler", "serial"])
    assert r.exit_code == 0, r.output
    row = json.loads(r.output)
    assert row["index"] == 2 and row["cell_seed"] == t["cell_seed"][2]  # the draws do not depend on the grid
