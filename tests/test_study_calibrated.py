"""After calibration the session reaches tolerance in fewer moves (issue 13), measured
with the cell file that ``wingalign calibrate`` writes.

Calibration errors (0.3 mm on every base-origin and ball-centre coordinate, 0.3 mrad on
every base yaw) are planted in virtual cells (``wingalign.virtual.true_cell``). For each
true cell the virtual tracker measures it at the configurations of the calibration plan
(``calibrate --plan``'s D-optimal choice), the measurements go to a measurements file,
``wingalign calibrate CELL -m FILE --nominal ERS -o CAL.toml`` writes the corrected cell
file, and the alignment session (the whole loop, against the virtual cell of that true
geometry) runs from the same starts, with the same tracker noise, friction and gains,
once planning with the cell file and once with the calibrated file.
"""
from __future__ import annotations

import numpy as np
import pytest
from paths import REPO
from typer.testing import CliRunner

from wingalign.cli import app
from wingalign.metrology.pointfile import PointSet, write_points
from wingalign.model.cell import load_cell
from wingalign.study import runner
from wingalign.study.calfile import write_measurements
from wingalign.study.calrun import design, measure_true_cell
from wingalign.study.draw import default_points, study_cell, tracker_station
from wingalign.study.spec import StudySpec

LIMITS_CELL = REPO / "cells" / "paper-2009-limits.toml"
#: true cells, and sessions per true cell (each from its own start, noise, friction, gains)
CELLS, SESSIONS = 6, 3
ERRORS = dict(position=3e-4, angle=3e-4)


def moves_to_tolerance(rows, max_iterations):
    """Correcting moves until in tolerance; a run that never got there counts max + 1."""
    return np.array([r["iterations"] if r["in_tolerance"] else max_iterations + 1 for r in rows], float)


def calibrated_file(tmp_path, cell, true, k, spec, pl, names, P, ers):
    """The true cell measured by the virtual tracker, calibrated by the CLI: the file."""
    from wingalign.virtual import TrackerSpec, VirtualTracker

    tracker = TrackerSpec(station=tracker_station(cell, spec), mpe_constant=spec.mpe_constant, mpe_per_metre=spec.mpe_per_metre)
    meas = measure_true_cell(true, cell, pl, P, names, VirtualTracker(tracker, np.random.default_rng([k, 7])))
    mfile, out = tmp_path / f"meas-{k}.csv", tmp_path / f"cal-{k}.toml"
    write_measurements(meas, mfile, comment=f"virtual tracker, true cell {k}")
    r = CliRunner().invoke(app, ["calibrate", str(LIMITS_CELL), "-m", str(mfile), "--nominal", str(ers), "-o", str(out)])
    assert r.exit_code == 0, r.output
    return load_cell(out)


@pytest.fixture(scope="module")
def sessions(tmp_path_factory):
    from wingalign.virtual import CalibrationErrors, true_cell

    tmp = tmp_path_factory.mktemp("calibrated")
    cell = load_cell(LIMITS_CELL)
    spec = StudySpec(**ERRORS)
    names, P = default_points(cell)
    ers = write_points(tmp / "ers.csv", PointSet(names=names, xyz=P, sigma=None, lines=tuple(range(len(names))), source="ers", unit="m"), "mm")
    pl = design(cell, P, sigma=0.5 * (spec.mpe_constant + spec.mpe_per_metre * 6.0))
    c = study_cell(cell, spec)
    plain, cal, models, trues = [], [], [], []
    for k in range(CELLS):
        true = true_cell(cell, CalibrationErrors(**ERRORS), np.random.default_rng([k, 13]))
        model = calibrated_file(tmp, cell, true, k, spec, pl, names, P, ers)
        trues.append(true), models.append(model)
        for j in range(SESSIONS):
            plain.append(runner.run_one(c, spec, k, j, true=true))
            cal.append(runner.run_one(c, spec, k, j, true=true, model=study_cell(model, spec)))
    return dict(spec=spec, plain=plain, cal=cal, models=models, trues=trues, cell=cell)


def test_the_calibrated_file_is_nearer_the_true_cell(sessions):
    """The file the CLI wrote moves the base origins and yaws towards the planted truth
    (the ball centres are identified only as a set: their placement, docs/study.md): the
    RMS error over the true cells falls below a fifth for the origins, below a half for
    the yaws (their sigma, about 30 urad with this tracker over the plan's 200 mm, is a
    tenth to a third of the planted 0.3 mrad)."""
    cell, trues, models = sessions["cell"], sessions["trues"], sessions["models"]

    def rms(attr, cells):
        return np.sqrt(np.mean([(getattr(m, attr) - getattr(t, attr)) ** 2 for m, t in zip(cells, trues)]))

    assert rms("base_origin", models) < 0.2 * rms("base_origin", [cell] * len(trues))
    assert rms("base_yaw", models) < 0.5 * rms("base_yaw", [cell] * len(trues))


def test_calibrated_cell_file_reaches_tolerance_in_fewer_moves(sessions):
    """Mean moves until in tolerance (max + 1 when never) over the same 18 sessions: lower
    with the calibrated file, by more than half a move; no session does worse with it by
    more than one move, and calibration stops no more sessions."""
    spec = sessions["spec"]
    m_plain = moves_to_tolerance(sessions["plain"], spec.max_iterations)
    m_cal = moves_to_tolerance(sessions["cal"], spec.max_iterations)
    print(f"moves to tolerance: cell file {m_plain.mean():.2f} {m_plain.tolist()}, calibrated {m_cal.mean():.2f} {m_cal.tolist()}")
    for r in sessions["plain"] + sessions["cal"]:
        assert not r["error"], r["error"]
    assert m_cal.mean() < m_plain.mean() - 0.5, (m_plain, m_cal)
    assert (m_cal <= m_plain + 1).all(), (m_plain, m_cal)
    assert sum(r["stopped"] for r in sessions["cal"]) <= sum(r["stopped"] for r in sessions["plain"])
