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
FAST = dict(duration=4.0, start_about="start", start_half_range=(2e-3, 2e-3, 1e-3, 1e-3, 1e-3, 1e-3))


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
    done = []
    dist = runner.run_study(paper, spec, 5, range(6), scheduler="local", workers=2, batch=2, progress=lambda d, n: done.append((d, n)))
    _same(serial, dist)
    # the progress bar's feed: once per task, runs done rising to the total
    assert [n for _, n in done] == [6] * 3 and [d for d, _ in done] == [2, 4, 6]
    # a run redone alone, out of its batch, gives its row
    alone = runner.run_study(paper, spec, 5, [4], scheduler="serial")
    _same({k: [v[4]] for k, v in serial.items()}, alone)
    assert len(set(serial["cell_seed"])) == 6


def _start(args, log):
    import subprocess
    import sys

    return subprocess.Popen([sys.executable, "-m", "dask", *args], stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                            start_new_session=True)


def _stop(proc):
    import signal
    import subprocess

    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=30)


def _scheduler_address(path, proc, log, timeout=120.0):
    """The address the scheduler wrote to its scheduler file (waits for it, bounded)."""
    import time

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert proc.poll() is None, f"dask scheduler exited {proc.returncode}: {log.read_text()[-2000:]}"
        try:
            return json.loads(path.read_text())["address"]
        except (OSError, ValueError, KeyError):
            time.sleep(0.2)
    raise AssertionError(f"dask scheduler wrote no scheduler file in {timeout} s: {log.read_text()[-2000:]}")


def test_a_cluster_of_dask_scheduler_and_dask_worker_gives_the_same_rows(paper, tmp_path):
    """--scheduler tcp://HOST:PORT on a real cluster, started as docs/study.md says:
    `dask scheduler` and `dask worker` as processes of their own, on loopback, a free port
    (port 0: the scheduler writes its address to a scheduler file)."""
    from distributed import Client

    spec = StudySpec(**FAST)
    serial = runner.run_study(paper, spec, 9, range(3), scheduler="serial")
    sfile, slog, wlog = tmp_path / "scheduler.json", tmp_path / "scheduler.log", tmp_path / "worker.log"
    with open(slog, "w") as sl, open(wlog, "w") as wl:
        sched = _start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", str(sfile),
                        "--idle-timeout", "600"], sl)  # an orphaned scheduler ends itself
        work = None
        try:
            address = _scheduler_address(sfile, sched, slog)
            assert address.startswith("tcp://127.0.0.1:")
            work = _start(["worker", address, "--nthreads", "1", "--nworkers", "2", "--host", "127.0.0.1", "--no-dashboard",
                           "--death-timeout", "120"], wl)
            with Client(address, timeout=60) as c:
                c.wait_for_workers(2, timeout=240)
            remote = runner.run_study(paper, spec, 9, range(3), scheduler=address, batch=1)
        finally:
            if work is not None:
                _stop(work)
            _stop(sched)
    _same(serial, remote)


def test_zero_errors_reach_tolerance_in_one_move(paper):
    spec = StudySpec(position=0.0, angle=0.0, friction_spread=0.0, gain_spread=0.0, mpe_constant=1e-7, mpe_per_metre=0.0, **FAST)
    t = runner.run_study(paper, spec, 1, range(6), scheduler="serial")
    assert all(t["in_tolerance"]), t["stop_reason"]
    assert t["iterations"] == [1] * 6
    assert max(t["final_deviation_m"]) < 2e-6
    assert not any(t["error"])


def _noise_only_study(paper, n):
    """n runs with only tracker noise: no calibration error, no spread, exactly one move
    (planned from the first measurement alone: the start is millimetres off, the
    tolerance 0.3 mm) and one measurement after it, which ends the run whatever it shows
    (--max-iterations 1): the final posture does not depend on what the last measurement
    concluded."""
    spec = StudySpec(position=0.0, angle=0.0, friction_spread=0.0, gain_spread=0.0, tolerance=3e-4, max_iterations=1, **FAST)
    t = runner.run_study(paper, spec, 3, range(n), scheduler="serial")
    assert t["iterations"] == [1] * n and t["measurements"] == [2] * n, t["stop_reason"]
    return t


def _fit_covariance_at_target(paper):
    """(names, P, C): the default points and the fit's (6, 6) covariance at the target,
    computed apart from the tracker's sigma at each point (COVARIANCE_ORDER, {F})."""
    from wingalign.metrology.fit import fit_points
    from wingalign.study.draw import default_points
    from wingalign.virtual.tracker import TrackerSpec, points_in_cell

    names, P = default_points(paper)
    Q = points_in_cell(P, paper.move.target)
    sig = TrackerSpec().sigma(Q)
    return names, P, fit_points(names, P, Q, np.einsum("k,ij->kij", sig**2, np.eye(3))).covariance


@pytest.fixture(scope="module")
def noise_only(paper):
    return _noise_only_study(paper, 60)


def test_only_tracker_noise_final_deviation_matches_the_fit_covariance(paper, noise_only):
    """A correction moves the wing by target - measured, exactly (the model is the truth),
    so the wing ends off its target by the error of the measurement the move was planned
    from: the true final deviation is distributed as the fit's covariance says (N(0, C),
    drawn independently here). The session's estimate after the move joins what it knew
    (the first measurement, carried across the move) with the second: its mean is half
    the difference of the two readings' errors, N(0, C / 2) (the Kalman update of
    wingalign.session.estimate, checked here against the truth it never saw)."""
    from scipy.stats import ks_2samp

    from wingalign.core.rotations import rotvec_to_matrix

    t = noise_only
    final = np.array(t["final_deviation_m"])
    measured = np.array(t["measured_deviation_m"])
    names, P, C = _fit_covariance_at_target(paper)
    rng = np.random.default_rng(0)

    def deviation(d):  # delta = [x, a]: (exp([a]x) R, X + x), at the target (R = I, X = 0)
        return np.linalg.norm(P @ rotvec_to_matrix(d[3:]).T + d[:3] - P, axis=1).max()

    one = np.array([deviation(d) for d in rng.multivariate_normal(np.zeros(6), C, 4000)])
    two = np.array([deviation(d) for d in rng.multivariate_normal(np.zeros(6), C / 2, 4000)])
    assert ks_2samp(final, one).pvalue > 0.01, (np.median(final), np.median(one))
    assert 0.75 < np.median(final) / np.median(one) < 1.33
    assert ks_2samp(measured, two).pvalue > 0.01, (np.median(measured), np.median(two))


def test_only_tracker_noise_final_posture_error_has_the_fit_covariance(paper, noise_only):
    """The same runs, the whole posture: the true final posture error delta_i (6,) of run i
    (position of the {M} origin, rotation vector of R_final R_target^T: the fit's
    covariance order and frame) must be N(0, C), C the fit's covariance.

    Two statistics, each at a stated 99.9 % confidence (a correct covariance fails each
    one time in a thousand; the seed is fixed, so the test is deterministic):

    * scale: sum_i delta_i^T C^-1 delta_i is chi^2 with 6 n degrees of freedom (n = 60:
      the sum over 6 n = 360 must lie within the two-sided 99.9 % interval, about 0.77 to
      1.26 of its mean: a covariance 30 % too small or too large fails);
    * shape: the likelihood-ratio statistic of "the covariance is C" (mean known, zero),
      n (tr W - log det W - 6) with W = C^-1/2 S C^-1/2 the whitened sample covariance,
      below its 99.9 % quantile under the hypothesis, found by drawing the statistic for
      20000 samples of n standard normal 6-vectors (exact, no asymptotics): a covariance
      right in scale but wrong in shape (a direction with twice or half the variance)
      fails.

    C is checked to be the covariance the session's own fit states (one measurement of a
    virtual cell at a run's start posture, within 5 %: the point ranges differ by
    millimetres)."""
    from scipy.stats import chi2

    from wingalign.core.rotations import euler313_to_matrix, matrix_to_rotvec
    from wingalign.session.steps import Setup, fit_and_judge
    from wingalign.session.tolerance import Tolerance
    from wingalign.session.tracker import VirtualSource
    from wingalign.study.runner import FINAL_COLUMNS, START_COLUMNS, _nominal_points
    from wingalign.virtual import VirtualCell

    t = noise_only
    n = len(t["index"])
    names, P, C = _fit_covariance_at_target(paper)
    # the session's fit states this covariance
    start = np.array([t[c][0] for c in START_COLUMNS])
    nominal = _nominal_points(paper, StudySpec())
    vc = VirtualCell(paper, seed=1, start_posture=start)
    fit, _ = fit_and_judge(Setup(cell=paper, nominal=nominal, target=paper.move.target, tolerance=Tolerance(position=1e-4)),
                           VirtualSource(vc).measure(nominal).points)
    np.testing.assert_allclose(fit.covariance, C, rtol=0.05, atol=0.05 * np.abs(C).max())
    # the true final posture errors
    U = np.array([[t[c][i] for c in FINAL_COLUMNS] for i in range(n)])
    tgt = np.asarray(paper.move.target, float)
    Rt = euler313_to_matrix(tgt[3:])
    delta = np.array([np.concatenate([u[:3] - tgt[:3], matrix_to_rotvec(euler313_to_matrix(u[3:]) @ Rt.T)]) for u in U])
    w, V = np.linalg.eigh(C)
    z = delta @ V / np.sqrt(w)  # whitened: N(0, I) if C is right
    m2 = float((z**2).sum())
    lo, hi = chi2.ppf([0.0005, 0.9995], 6 * n)
    assert lo < m2 < hi, (m2 / (6 * n), lo / (6 * n), hi / (6 * n))

    def lr(zz):  # (..., n, 6) -> likelihood-ratio statistic of cov = I, mean 0
        W = np.swapaxes(zz, -1, -2) @ zz / zz.shape[-2]
        return zz.shape[-2] * (np.trace(W, axis1=-2, axis2=-1) - np.linalg.slogdet(W)[1] - 6)

    null = lr(np.random.default_rng(1).standard_normal((20000, n, 6)))
    assert lr(z) < np.quantile(null, 0.999), (lr(z), np.quantile(null, 0.999), np.linalg.eigvalsh(z.T @ z / n))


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
